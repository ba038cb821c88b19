"""Observations stay inside their declared spaces; action handling (masks, invalid, strict)."""

import numpy as np
import pytest
from conftest import SHORT

import mrta_env
from mrta_env import observe as ob
from mrta_env.config import preset_names


def _rollout_check(env, steps, rng):
    obs, _ = env.reset(seed=int(rng.integers(1 << 30)))
    seen = 0
    while env.agents and seen < steps:
        for a, o in obs.items():
            assert env.observation_space(a).contains(o), (a, o)
        assert env.state_space.contains(env.state())
        actions = {}
        for a in env.agents:
            mask = obs[a]["action_mask"] if isinstance(obs[a], dict) else obs[a][-(env.K + 2) :]
            actions[a] = int(rng.choice(np.flatnonzero(mask)))
        obs, *_ = env.step(actions)
        seen += 1
    return seen


@pytest.mark.parametrize("preset", preset_names())
@pytest.mark.parametrize("observation", ["dict", "flat"])
def test_observations_inside_space_on_long_random_rollouts(preset, observation):
    rng = np.random.default_rng(0)
    env = mrta_env.parallel_env(
        preset,
        **{"env.observation": observation, "env.nearby_robots": 3, "env.step_mode": "tick"},
        **{"world.ticks": 4000},
    )
    assert _rollout_check(env, 4000, rng) > 1000


def test_flat_observation_is_observation_then_mask():
    d = mrta_env.parallel_env("deadline")
    f = mrta_env.parallel_env("deadline", **{"env.observation": "flat"})
    od, _ = d.reset(seed=4)
    of, _ = f.reset(seed=4)
    a = "robot_3"
    np.testing.assert_array_equal(
        of[a], np.concatenate([od[a]["observation"], od[a]["action_mask"].astype(np.float32)])
    )


def test_observation_fields_match_the_world():
    env = mrta_env.parallel_env("deadline", **SHORT)
    obs, _ = env.reset(seed=1)
    snap = env.unwrapped.snapshot()
    o = obs["robot_2"]["observation"]
    r = snap.robots[2]
    W, H = snap.arena
    assert o[0] == pytest.approx(r.x / W, abs=1e-6) and o[1] == pytest.approx(r.y / H, abs=1e-6)
    K = env.unwrapped.K
    base = ob.N_SELF + ob.N_SELF_PER_K * K
    t = snap.tasks[1]
    f = o[base + ob.N_TASK : base + 2 * ob.N_TASK]
    assert f[ob.T_KNOWN] == 1.0
    assert f[ob.T_POSITION] == pytest.approx((t.x - r.x) / W, abs=1e-6)
    assert f[ob.T_REMAINING] == pytest.approx(1.0)  # nothing loaded yet
    assert f[ob.T_PRIORITY] == pytest.approx(t.priority / 5)


def test_action_mask_marks_servable_tasks():
    env = mrta_env.parallel_env("priorities", **SHORT)  # tasks found by exploring
    obs, _ = env.reset(seed=0)
    snap = env.unwrapped.snapshot()
    for a in env.agents:
        i = env.unwrapped.agent_index[a]
        m = obs[a]["action_mask"]
        assert m[0] == 1 and m[-1] == 1
        np.testing.assert_array_equal(m[1:-1], snap.known[i].astype(np.int8))


def test_invalid_action_is_a_counted_noop():
    env = mrta_env.parallel_env("priorities", **SHORT)
    obs, _ = env.reset(seed=0)
    a = next(a for a in env.agents if not obs[a]["action_mask"][1:-1].all())
    bad = 1 + int(np.flatnonzero(obs[a]["action_mask"][1:-1] == 0)[0])
    actions = {x: 0 for x in env.agents}
    actions[a] = bad
    _, _, _, _, infos = env.step(actions)
    assert infos[a]["invalid_action"] == 1
    assert env.unwrapped.snapshot().robots[env.unwrapped.agent_index[a]].assignment is None
    others = [x for x in env.agents if x != a]
    assert all(infos[x]["invalid_action"] == 0 for x in others)
    actions[a] = 99  # out of range
    _, _, _, _, infos = env.step(actions)
    assert infos[a]["invalid_action"] == 1


@pytest.mark.parametrize("action", [99, -1, 2.5, "1", None])
def test_strict_actions_raise_naming_agent_and_action(action):
    env = mrta_env.parallel_env("priorities", **SHORT, **{"env.strict_actions": True})
    env.reset(seed=0)
    actions = {a: 0 for a in env.agents}
    actions["robot_4"] = action
    with pytest.raises(ValueError, match=r"robot_4") as exc:
        env.step(actions)
    assert repr(action) in str(exc.value)


def test_a_refused_strict_step_changes_nothing():
    env = mrta_env.parallel_env("deadline", **SHORT, **{"env.strict_actions": True})
    env.reset(seed=0)
    before = env.unwrapped.snapshot()
    actions = {a: 1 for a in env.agents}
    actions["robot_9"] = 99  # the last agent's action is bad
    with pytest.raises(ValueError, match="robot_9"):
        env.step(actions)
    after = env.unwrapped.snapshot()
    assert [r.assignment for r in after.robots] == [r.assignment for r in before.robots]
    assert after.tick == before.tick
    # the env is still usable
    _, _, _, _, infos = env.step({a: 1 for a in env.agents})
    assert all(r.assignment == 0 for r in env.unwrapped.snapshot().robots)


def test_strict_masked_action_raises():
    env = mrta_env.parallel_env("priorities", **SHORT, **{"env.strict_actions": True})
    obs, _ = env.reset(seed=0)
    a = next(a for a in env.agents if not obs[a]["action_mask"][1:-1].all())
    bad = 1 + int(np.flatnonzero(obs[a]["action_mask"][1:-1] == 0)[0])
    actions = {x: 0 for x in env.agents}
    actions[a] = bad
    with pytest.raises(ValueError, match="masked"):
        env.step(actions)


def test_unknown_and_missing_agents_raise():
    env = mrta_env.parallel_env("deadline", **SHORT)
    env.reset(seed=0)
    actions = {a: 0 for a in env.agents}
    with pytest.raises(KeyError, match="robot_99"):
        env.step({**actions, "robot_99": 0})
    del actions["robot_0"]
    with pytest.raises(KeyError, match="robot_0"):
        env.step(actions)


def test_numpy_integer_actions_accepted():
    env = mrta_env.parallel_env("deadline", **SHORT)
    env.reset(seed=0)
    _, _, _, _, infos = env.step({a: np.int64(1) for a in env.agents})
    assert all(i["invalid_action"] == 0 for i in infos.values())
    assert all(r.assignment == 0 for r in env.unwrapped.snapshot().robots)


def test_event_mode_stops_at_decisions_and_tick_mode_steps_one():
    ev = mrta_env.parallel_env("deadline", **SHORT)
    ev.reset(seed=0)
    _, _, _, _, infos = ev.step({a: 1 for a in ev.agents})
    el = infos["robot_0"]["elapsed_ticks"]
    assert 1 <= el <= ev.config.env.decision_interval
    tk = mrta_env.parallel_env("deadline", **SHORT, **{"env.step_mode": "tick"})
    tk.reset(seed=0)
    _, _, _, _, infos = tk.step({a: 1 for a in tk.agents})
    assert infos["robot_0"]["elapsed_ticks"] == 1


def test_needs_decision_reported_when_a_robot_is_freed():
    # an object of 40 (the preset's is never used up): its last load frees the robots
    env = mrta_env.parallel_env(
        "interference", **{"robots.0.count": 2, "world.ticks": 5000, "tasks.weight": 40}
    )
    obs, infos = env.reset(seed=0)
    assert all(i["needs_decision"] for i in infos.values())
    saw = False
    while env.agents:
        obs, _, _, _, infos = env.step({a: 1 for a in env.agents})
        if any(i["needs_decision"] for i in infos.values()):
            saw = True
            snap = env.unwrapped.snapshot()
            freed = [r for r in snap.robots if infos[f"robot_{r.index}"]["needs_decision"]]
            assert all(r.assignment is None for r in freed)
            break
    assert saw


def test_truncation_at_world_ticks():
    env = mrta_env.parallel_env("deadline", **{"world.ticks": 500})
    env.reset(seed=0)
    steps = 0
    while env.agents:
        _, _, term, trunc, infos = env.step({a: 0 for a in env.agents})
        steps += 1
    assert all(trunc.values()) and not any(term.values())
    assert env.unwrapped.world.tick == 500
    assert steps == 10  # 500 ticks / decision_interval 50, nobody ever needs a decision


def test_termination_when_all_visit_tasks_done():
    env = mrta_env.parallel_env("dynamic_assignment")
    obs, _ = env.reset(seed=0)
    while env.agents:
        acts = {a: 1 + int(a.split("_")[1]) for a in env.agents}  # robot i -> task i
        obs, _, term, trunc, _ = env.step(acts)
    assert all(term.values())
    m = env.unwrapped.metrics()
    assert m["tasks_finished"] == 10
    assert m["iterations"] < env.config.world.ticks


def test_reward_counts_delivered_weight_and_on_time_bonus():
    env = mrta_env.parallel_env(
        "interference",
        **{"robots.0.count": 3, "world.ticks": 6000, "tasks.deadline": 100000, "tasks.weight": 40},
        **{"env.reward": {"weight": 1.0, "on_time_bonus": 10.0}},
    )
    env.reset(seed=0)
    total = 0.0
    while env.agents:
        _, rew, *_ = env.step({a: 1 for a in env.agents})
        total += rew["robot_0"]
        assert len(set(rew.values())) == 1  # shared
    m = env.unwrapped.metrics()
    assert total == pytest.approx(m["weight_delivered"] + 10.0 * m["tasks_finished"])
    assert m["tasks_finished"] >= 1


def test_split_observation_gives_the_dict_observations_parts():
    from mrta_env.observe import split_observation

    as_dict = mrta_env.parallel_env("deadline", **SHORT)
    flat = mrta_env.parallel_env("deadline", **{**SHORT, "env.observation": "flat"})
    d, _ = as_dict.reset(seed=3)
    f, _ = flat.reset(seed=3)
    for a in d:
        obs, mask = split_observation(f[a], as_dict.K)
        np.testing.assert_array_equal(obs, d[a]["observation"])
        np.testing.assert_array_equal(mask, d[a]["action_mask"])
        got = split_observation(d[a], as_dict.K)
        np.testing.assert_array_equal(got[0], d[a]["observation"])
        np.testing.assert_array_equal(got[1], d[a]["action_mask"])


def test_servable_is_known_and_open():
    env = mrta_env.parallel_env(
        "deadline", **{**SHORT, "world.known_tasks": False, "tasks.respawn": False}
    )
    env.reset(seed=0)
    seen_closed = seen_unknown = False
    for _ in range(400):
        snap = env.unwrapped.snapshot()
        for i in range(len(snap.robots)):
            for t in snap.tasks:
                want = bool(snap.known[i, t.slot]) and t.active and t.remaining > 0
                assert snap.servable[i, t.slot] == want
                seen_unknown |= not snap.known[i, t.slot]
        seen_closed |= not all(t.open for t in snap.tasks)
        if not env.agents:
            break
        env.step({a: 1 + (env.unwrapped.agent_index[a] % env.K) for a in env.agents})
    assert seen_unknown and seen_closed
