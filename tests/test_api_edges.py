"""The env's API edges as real clients meet them: the handed-out action mask, the flat-mode info
mask, PettingZoo's TerminateIllegalWrapper on the AEC env, the versioned registry, what counts as
an action, and copies (pickle / deepcopy) that continue exactly like the original mid-contact."""

import copy
import importlib
import pickle
import subprocess
import sys

import numpy as np
import pettingzoo
import pytest
from conftest import SHORT
from pettingzoo.test import max_cycles_test, parallel_api_test
from pettingzoo.utils.wrappers import TerminateIllegalWrapper

import mrta_env
from mrta_env.config import preset_names
from mrta_env.kernel import RobotFloat
from mrta_env.registration import NAMESPACE, PRESET_VERSIONS, versioned_name


def _masked_slot(obs, K):
    """(agent, action) with the action masked now for that agent (priorities: tasks found by
    exploring, so at reset most robots know few tasks)."""
    for a, o in obs.items():
        mask = o["action_mask"] if isinstance(o, dict) else o[-(K + 2) :]
        bad = np.flatnonzero(mask[1:-1] == 0)
        if bad.size:
            return a, 1 + int(bad[0])
    raise AssertionError("no masked slot at reset")


# --------------------------------------------------------------------------- action mask


@pytest.mark.parametrize("observation", ["dict", "flat"])
def test_editing_the_returned_mask_changes_nothing(observation):
    env = mrta_env.parallel_env("priorities", **SHORT, **{"env.observation": observation})
    obs, infos = env.reset(seed=0)
    a, bad = _masked_slot(obs, env.K)
    # a client "unmasks" everything it was handed, in place
    for o in obs.values():
        (o["action_mask"] if observation == "dict" else o)[...] = 1
    for info in infos.values():
        if "action_mask" in info:
            info["action_mask"][...] = 1
    actions = dict.fromkeys(env.agents, 0)
    actions[a] = bad
    _, _, _, _, infos = env.step(actions)
    assert infos[a]["invalid_action"] == 1
    assert env.unwrapped.snapshot().robots[env.agent_index[a]].assignment is None


def test_masks_of_two_agents_and_two_steps_are_independent_copies():
    env = mrta_env.parallel_env("priorities", **SHORT)
    obs, _ = env.reset(seed=0)
    before = obs["robot_1"]["action_mask"].copy()
    obs["robot_0"]["action_mask"][...] = 0
    np.testing.assert_array_equal(obs["robot_1"]["action_mask"], before)
    obs2, *_ = env.step(dict.fromkeys(env.agents, 0))
    obs2["robot_1"]["action_mask"][...] = 0
    np.testing.assert_array_equal(obs["robot_1"]["action_mask"], before)


def test_strict_mode_also_ignores_an_edited_mask():
    env = mrta_env.parallel_env("priorities", **SHORT, **{"env.strict_actions": True})
    obs, _ = env.reset(seed=0)
    a, bad = _masked_slot(obs, env.K)
    obs[a]["action_mask"][...] = 1
    actions = dict.fromkeys(env.agents, 0)
    actions[a] = bad
    with pytest.raises(ValueError, match="masked"):
        env.step(actions)


def test_flat_observations_carry_the_mask_in_infos():
    env = mrta_env.parallel_env("priorities", **SHORT, **{"env.observation": "flat"})
    K = env.K
    mask_space = env.observation_space("robot_0")  # flat Box: the mask is its last K + 2
    obs, infos = env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(30):
        for a in env.agents:
            m = infos[a]["action_mask"]
            assert m.dtype == np.int8 and m.shape == (K + 2,)
            np.testing.assert_array_equal(m, obs[a][-(K + 2) :].astype(np.int8))
            assert mask_space.contains(obs[a])
        actions = {a: int(rng.choice(np.flatnonzero(infos[a]["action_mask"]))) for a in env.agents}
        obs, _, _, _, infos = env.step(actions)
        assert all(i["invalid_action"] == 0 for i in infos.values())
    dict_env = mrta_env.parallel_env("priorities", **SHORT)
    _, dict_infos = dict_env.reset(seed=0)
    assert all("action_mask" not in i for i in dict_infos.values())  # it is in the observation


# --------------------------------------------------------------------------- AEC env


def test_aec_unwrapped_is_the_aec_env_and_reads_through():
    aec = mrta_env.env("deadline", **SHORT)
    raw = aec.unwrapped
    assert isinstance(raw, mrta_env.MRTAAECEnv) and raw.unwrapped is raw
    assert isinstance(raw.parallel_env, mrta_env.MRTAParallelEnv)
    aec.reset(seed=0)
    assert raw.snapshot().tick == raw.world.tick == 0
    assert raw.config.name == "deadline" and raw.agent_index["robot_3"] == 3
    assert raw.metrics()["tasks_finished"] == 0
    assert raw.observation_spaces["robot_0"] is aec.observation_space("robot_0")
    clone = pickle.loads(pickle.dumps(aec))
    assert clone.unwrapped.world.tick == 0


def _play_terminate_illegal(observation: str, illegal_at: int | None):
    env = TerminateIllegalWrapper(
        mrta_env.env("priorities", **SHORT, **{"env.observation": observation}),
        illegal_reward=-1.0,
    )
    env.reset(seed=0)
    turns, offender, final = 0, None, {}
    for agent in env.agent_iter(10_000):
        obs, reward, term, trunc, info = env.last()
        if term or trunc:
            final[agent] = reward
            env.step(None)
            continue
        mask = obs["action_mask"] if observation == "dict" else info["action_mask"]
        turns += 1
        if turns == illegal_at:
            offender = agent
            env.step(int(np.flatnonzero(mask == 0)[0]))
        else:
            env.step(int(np.flatnonzero(mask)[-1]))  # a legal one: release
    return env, turns, offender, final


@pytest.mark.parametrize("observation", ["dict", "flat"])
def test_terminate_illegal_wrapper_ends_the_game_on_an_illegal_move(observation):
    env, turns, offender, final = _play_terminate_illegal(observation, illegal_at=23)
    assert offender is not None and turns == 23
    assert final[offender] == -1.0
    assert all(r == 0 for a, r in final.items() if a != offender)
    assert set(final) == set(env.possible_agents)  # every agent saw its end
    assert env.agents == []
    env.reset(seed=1)  # usable again
    assert len(env.agents) == len(env.possible_agents)


@pytest.mark.parametrize("observation", ["dict", "flat"])
def test_terminate_illegal_wrapper_lets_legal_play_run_to_truncation(observation):
    env, turns, offender, final = _play_terminate_illegal(observation, illegal_at=None)
    assert offender is None and turns > 5 * len(env.possible_agents)
    assert env.unwrapped.world.tick == SHORT["world.ticks"]  # truncated, not terminated early


# --------------------------------------------------------------------------- registry


def test_every_preset_has_a_version():
    assert sorted(PRESET_VERSIONS) == preset_names()


@pytest.mark.parametrize("preset", sorted(PRESET_VERSIONS))
def test_versioned_module_and_registry(preset):
    name = versioned_name(preset)
    module = importlib.import_module(f"mrta_env.{name}")
    par = module.parallel_env(**SHORT)
    assert par.metadata["name"] == name and name.startswith(f"{preset}_v")
    assert module.env(**SHORT).metadata["name"] == name
    assert str(module.raw_env(**SHORT)) == name
    made = pettingzoo.make("parallel", f"{NAMESPACE}/{name}", **SHORT)
    assert isinstance(made, mrta_env.MRTAParallelEnv) and made.metadata["name"] == name
    assert made.config == par.config
    aec = pettingzoo.make("aec", f"{NAMESPACE}/{preset}", **SHORT)  # unversioned: the latest
    assert isinstance(aec.unwrapped, mrta_env.MRTAAECEnv) and aec.metadata["name"] == name
    max_cycles_test(module)


def test_registered_env_passes_the_parallel_api_test():
    parallel_api_test(pettingzoo.make("parallel", "mrta/deadline_v2", **SHORT), num_cycles=100)


def test_generic_scenarios_keep_the_generic_name():
    cfg = mrta_env.load_scenario("deadline")
    assert mrta_env.parallel_env(cfg).metadata["name"] == "mrta_env_v0"
    assert mrta_env.parallel_env("deadline").metadata["name"] == "deadline_v2"
    # instance metadata: one env's name does not leak into another's
    assert mrta_env.MRTAParallelEnv.metadata["name"] == "mrta_env_v0"


def test_space_dicts():
    env = mrta_env.parallel_env("deadline")
    assert list(env.observation_spaces) == env.possible_agents == list(env.action_spaces)
    for a in env.possible_agents:
        assert env.observation_spaces[a] is env.observation_space(a)
        assert env.action_spaces[a] is env.action_space(a)


# --------------------------------------------------------------------------- actions


def _integer_actions():
    out = [np.int64(1), np.int32(1), np.uint8(1), np.array(1), np.array([1]), np.array([[1]])]
    try:
        import torch as t
    except ImportError:  # pragma: no cover - torch is a train extra
        return out
    return out + [t.tensor(1), t.tensor([1]), t.tensor(1, dtype=t.int32)]


@pytest.mark.parametrize("action", _integer_actions(), ids=repr)
def test_integer_scalars_of_every_kind_are_actions(action):
    env = mrta_env.parallel_env("deadline", **SHORT)
    env.reset(seed=0)
    actions = dict.fromkeys(env.agents, 0)
    actions["robot_2"] = action
    _, _, _, _, infos = env.step(actions)
    assert infos["robot_2"]["invalid_action"] == 0
    assert env.unwrapped.snapshot().robots[2].assignment == 0


def _non_integer_actions():
    out = [1.5, 2.0, float("nan"), "1", None, True, np.float32(1), np.array([1, 2]), [1]]
    try:
        import torch as t
    except ImportError:  # pragma: no cover
        return out
    return out + [t.tensor(1.0), t.tensor(True), t.tensor([1, 2])]


@pytest.mark.parametrize("strict", [False, True])
@pytest.mark.parametrize("action", _non_integer_actions(), ids=repr)
def test_a_non_integer_action_is_refused_naming_agent_value_and_range(action, strict):
    env = mrta_env.parallel_env("deadline", **SHORT, **{"env.strict_actions": strict})
    env.reset(seed=0)
    before = env.unwrapped.snapshot()
    actions = dict.fromkeys(env.agents, 1)
    actions["robot_7"] = action
    with pytest.raises(ValueError) as exc:
        env.step(actions)
    msg = str(exc.value)
    assert "'robot_7'" in msg and "not an integer" in msg
    assert f"0..{env.K + 1}" in msg
    assert repr(action)[:20] in msg
    after = env.unwrapped.snapshot()  # nothing applied: no one took task 0, no time passed
    assert after.tick == before.tick
    assert [r.assignment for r in after.robots] == [r.assignment for r in before.robots]


def test_the_value_shown_is_bounded():
    env = mrta_env.parallel_env("deadline", **SHORT)
    env.reset(seed=0)
    with pytest.raises(ValueError) as exc:
        env.step({**dict.fromkeys(env.agents, 0), "robot_0": "x" * 100_000})
    assert len(str(exc.value)) < 500


# --------------------------------------------------------------------------- copies


def _in_contact(env) -> bool:
    """Some pair of robots touches now (centre distance within the sum of radii + Chipmunk's
    default collision slop)."""
    w = env.unwrapped.world
    p, r = w.positions, w.RF[:, RobotFloat.RADIUS]
    d = np.hypot(*(p[:, None, :] - p[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    return bool(np.any(d <= r[:, None] + r[None, :] + 0.1))


def _env_in_contact(seed: int = 2):
    # weak robot avoidance (the calibrated preset keeps robots apart): they crowd and touch
    env = mrta_env.parallel_env(
        "interference",
        **{"robots.0.count": 8, "env.step_mode": "tick", "world.ticks": 6000,
           "behaviour.avoid_robot_gain": 0.5},
    )  # fmt: skip
    obs, _ = env.reset(seed=seed)
    contacts = 0
    while True:  # all eight serve the one object: they crowd it and touch
        obs, *_ = env.step(dict.fromkeys(env.agents, 1))
        contacts += _in_contact(env)
        if contacts >= 20 and _in_contact(env):
            return env, obs
        assert env.world.tick < 5000, "no contact found"


def _assert_lockstep(a, b, obs, steps: int, seed: int = 0) -> None:
    rng = np.random.default_rng(seed)
    touching = 0
    for _ in range(steps):
        acts = {
            x: int(rng.choice(np.flatnonzero(obs[x]["action_mask"]))) if rng.random() < 0.05 else 0
            for x in a.agents
        }
        o1, r1, t1, u1, i1 = a.step(acts)
        o2, r2, t2, u2, i2 = b.step(acts)
        assert r1 == r2 and t1 == t2 and u1 == u2 and i1 == i2
        for x in o1:
            np.testing.assert_array_equal(o1[x]["observation"], o2[x]["observation"])
        wa, wb = a.unwrapped.world, b.unwrapped.world
        np.testing.assert_array_equal(wa.RF, wb.RF)  # positions, velocities, odometry: bit for bit
        np.testing.assert_array_equal(wa.RI, wb.RI)
        np.testing.assert_array_equal(wa.TI, wb.TI)
        touching += _in_contact(a)
        obs = o1
    assert touching > steps // 10  # the comparison did run through contacts


@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_a_copy_taken_mid_contact_continues_exactly_like_the_original(how):
    env, obs = _env_in_contact()
    clone = copy.deepcopy(env) if how == "deepcopy" else pickle.loads(pickle.dumps(env))
    _assert_lockstep(env, clone, obs, steps=600)
    assert env.unwrapped.metrics() == pytest.approx(clone.unwrapped.metrics(), nan_ok=True)


@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_copying_leaves_the_original_as_if_it_had_never_been_copied(how):
    # against a twin never copied: copies taken at five contact points (and run ahead, as a
    # planner does) change nothing of the original's future, bit for bit
    env, obs = _env_in_contact()
    twin, _ = _env_in_contact()
    rng = np.random.default_rng(4)
    copied = 0
    for step in range(900):
        if step % 150 == 25 and _in_contact(env):
            clone = copy.deepcopy(env) if how == "deepcopy" else pickle.loads(pickle.dumps(env))
            for _ in range(30):
                clone.step(dict.fromkeys(clone.agents, 0))
            copied += 1
        acts = {x: 1 if rng.random() < 0.9 else 0 for x in env.agents}
        env.step(acts)
        twin.step(acts)
        np.testing.assert_array_equal(env.unwrapped.world.RF, twin.unwrapped.world.RF)
        np.testing.assert_array_equal(env.unwrapped.world.RI, twin.unwrapped.world.RI)
    assert copied >= 3, copied


def test_copies_of_copies_stay_in_lockstep():
    """The rollout-planner pattern: copy at every decision, run the copy ahead, drop it."""
    env, obs = _env_in_contact(seed=3)
    for k in range(5):
        probe = copy.deepcopy(env)
        probe2 = copy.deepcopy(probe)
        _assert_lockstep(probe, probe2, obs, 40, k)
        obs, *_ = env.step(dict.fromkeys(env.agents, 0))
    clone = copy.deepcopy(env)
    _assert_lockstep(env, clone, obs, steps=200)


def test_a_world_copy_continues_exactly_like_the_original():
    env, _ = _env_in_contact()
    w = env.unwrapped.world
    c = copy.deepcopy(w)
    for _ in range(300):
        w.run(1)
        c.run(1)
        np.testing.assert_array_equal(w.RF, c.RF)


_CHILD = """
import pickle, sys, numpy as np
sys.path.insert(0, {tests!r})
env = pickle.loads(sys.stdin.buffer.read())
for _ in range(300):
    env.step(dict.fromkeys(env.agents, 0))
sys.stdout.buffer.write(env.unwrapped.world.RF.tobytes())
"""


def test_a_pickled_mid_contact_env_continues_identically_in_another_process():
    import os

    env, _ = _env_in_contact()
    blob = pickle.dumps(env)
    code = _CHILD.format(tests=os.path.dirname(__file__))
    out = subprocess.run(
        [sys.executable, "-c", code], input=blob, capture_output=True, check=True, timeout=300
    ).stdout
    for _ in range(300):
        env.step(dict.fromkeys(env.agents, 0))
    assert out == env.unwrapped.world.RF.tobytes()
