"""``mrta_env.vector_env``: E copies batched as (E, n, ...) arrays, equal step for step to E
independent envs (sync and async, through autoresets), subset resets, seeds per copy, one clear
error per bad argument, worker errors with the copy's index; and the gymnasium ``make_vec``
entry point (agents as slots)."""

from __future__ import annotations

import re
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import mrta_env
from mrta_env.config import preset_names
from mrta_env.registration import gymnasium_id
from mrta_env.vector_env import CopyError, VectorEnv

#: a small world whose episodes end (time limit) every dozen steps or so, with deliveries
TINY = {
    "world.arena": [240, 160],
    "world.depot.position": [220, 80],
    "world.depot.radius": 10,
    "robots": [{"count": 3, "load_capacity": 2, "speed": 3}],
    "tasks.count": 2,
    "tasks.weight": 6,
    "tasks.deadline": 150,
    "world.ticks": 600,
    "env.decision_interval": 20,
}
E = 3


def _twins(n: int, **overrides) -> list:
    return [mrta_env.parallel_env("deadline", **{**TINY, **overrides}) for _ in range(n)]


def _stack(d: dict, agents: list[str]) -> np.ndarray:
    return np.stack([np.asarray(d[a]) for a in agents])


def _masks(obs: dict, infos: dict, agents: list[str]) -> np.ndarray:
    first = obs[agents[0]]
    if isinstance(first, dict):
        return np.stack([obs[a]["action_mask"] for a in agents]).astype(bool)
    return np.stack([infos[a]["action_mask"] for a in agents]).astype(bool)


def _run_against_twins(venv, twins, steps: int, seed: int, flat: bool) -> int:
    """Step ``venv`` and the independent ``twins`` with the same random valid actions; assert
    equality of every batched array at every step; returns the number of autoresets seen."""
    agents = venv.possible_agents
    obs, infos = venv.reset(seed=seed)
    pending = [False] * len(twins)
    t_obs, t_infos = zip(*(t.reset(seed=seed + e) for e, t in enumerate(twins)), strict=True)
    t_obs, t_infos = list(t_obs), list(t_infos)
    rng = np.random.default_rng(seed)
    autoresets = rewarded = 0

    def check(obs, infos):
        for e in range(len(twins)):
            if flat:
                np.testing.assert_array_equal(obs[e], _stack(t_obs[e], agents))
            else:
                for k in ("observation", "action_mask"):
                    np.testing.assert_array_equal(
                        obs[k][e], np.stack([t_obs[e][a][k] for a in agents])
                    )
            np.testing.assert_array_equal(
                venv.action_masks()[e], _masks(t_obs[e], t_infos[e], agents)
            )
            np.testing.assert_array_equal(infos["tick"][e], [t_infos[e][a]["tick"] for a in agents])

    check(obs, infos)
    for _ in range(steps):
        masks = venv.action_masks()
        acts = np.array([[rng.choice(np.flatnonzero(m)) for m in row] for row in masks])
        obs, rew, term, trunc, infos = venv.step(acts)
        for e, twin in enumerate(twins):
            if pending[e]:  # next-step autoreset: a fresh episode, nothing else
                t_obs[e], t_infos[e] = twin.reset()
                assert infos["autoreset"][e]
                assert not rew[e].any() and not term[e].any() and not trunc[e].any()
                autoresets += 1
                pending[e] = False
                continue
            assert not infos["autoreset"][e]
            t_obs[e], r, te, tr, t_infos[e] = twin.step(
                {a: int(acts[e, j]) for j, a in enumerate(agents)}
            )
            np.testing.assert_array_equal(rew[e], _stack(r, agents))
            rewarded += bool(rew[e].any())
            np.testing.assert_array_equal(term[e], _stack(te, agents))
            np.testing.assert_array_equal(trunc[e], _stack(tr, agents))
            pending[e] = not twin.agents
        check(obs, infos)
    assert rewarded > steps // 4  # rewards really flow (deliveries, distance)
    return autoresets


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_equal_step_for_step_to_independent_envs_through_autoresets(mode):
    venv = mrta_env.vector_env("deadline", E, mode, **{**TINY, "env.observation": "flat"})
    try:
        assert venv.num_envs == E and venv.n == 3
        assert venv.observation_space.shape == (E, 3, *venv.single_observation_space.shape)
        autoresets = _run_against_twins(venv, _twins(E, **{"env.observation": "flat"}), 200, 11,
                                        flat=True)  # fmt: skip
        assert autoresets >= E * 2  # every copy ended and restarted more than once
    finally:
        venv.close()
    if mode == "async":
        assert all(not p.is_alive() for p in venv._procs)


def test_dict_observations_are_batched_per_key_and_equal_to_independent_envs():
    venv = mrta_env.vector_env("deadline", E, **TINY)
    assert set(venv.observation_space.spaces) == {"observation", "action_mask"}
    assert venv.observation_space["action_mask"].shape == (E, 3, 4)
    assert _run_against_twins(venv, _twins(E), 130, 3, flat=False) >= E
    venv.close()


def test_seeds_per_copy_an_integer_and_a_list():
    venv = mrta_env.vector_env("deadline", E, **{**TINY, "env.observation": "flat"})
    twin = _twins(1, **{"env.observation": "flat"})[0]
    agents = venv.possible_agents
    obs, _ = venv.reset(seed=40)
    for e in range(E):  # seed + e
        np.testing.assert_array_equal(obs[e], _stack(twin.reset(seed=40 + e)[0], agents))
    assert not np.array_equal(obs[0], obs[1])
    obs, _ = venv.reset(seed=[9, 2, 9])
    for e, s in enumerate([9, 2, 9]):
        np.testing.assert_array_equal(obs[e], _stack(twin.reset(seed=s)[0], agents))
    np.testing.assert_array_equal(obs[0], obs[2])
    # numpy seeds are seeds: an array of them, a numpy integer, a 0-d array
    again, _ = venv.reset(seed=np.array([9, 2, 9]))
    np.testing.assert_array_equal(again, obs)
    for s in (np.int64(40), np.array(40)):
        np.testing.assert_array_equal(venv.reset(seed=s)[0], venv.reset(seed=40)[0])
    venv.close()


def test_reset_of_a_subset_leaves_the_other_copies_alone():
    flat = {**TINY, "env.observation": "flat"}
    venv = mrta_env.vector_env("deadline", E, **flat)
    twins = _twins(E, **{"env.observation": "flat"})
    agents = venv.possible_agents
    venv.reset(seed=0)
    for e, t in enumerate(twins):
        t.reset(seed=e)
    keep = np.zeros((E, 3), np.int64)
    for _ in range(5):
        before, _, _, _, before_infos = venv.step(keep)
        for t in twins:
            t.step(dict.fromkeys(agents, 0))
    obs, infos = venv.reset(seed=[77], indices=[1])
    np.testing.assert_array_equal(obs[0], before[0])
    np.testing.assert_array_equal(obs[2], before[2])
    np.testing.assert_array_equal(obs[1], _stack(twins[1].reset(seed=77)[0], agents))
    assert infos["tick"][1].tolist() == [0, 0, 0]
    np.testing.assert_array_equal(infos["tick"][[0, 2]], before_infos["tick"][[0, 2]])
    assert before_infos["tick"].min() > 0
    assert not infos["autoreset"].any()
    # an integer seed gives copy e the seed s + e, also in a subset; a boolean mask selects
    obs, _ = venv.reset(seed=100, indices=np.array([False, False, True]))
    np.testing.assert_array_equal(obs[2], _stack(twins[2].reset(seed=102)[0], agents))
    # and every copy goes on like its twin
    obs, *_ = venv.step(keep)
    for e, t in enumerate(twins):
        np.testing.assert_array_equal(obs[e], _stack(t.step(dict.fromkeys(agents, 0))[0], agents))
    venv.close()


@pytest.mark.parametrize(
    "call, key, value, allowed",
    [
        (lambda: mrta_env.vector_env("deadline", 0), "num_envs", "0", "greater than or equal to 1"),
        (
            lambda: mrta_env.vector_env("deadline", 5000),
            "num_envs",
            "5000",
            "less than or equal to 4096",
        ),
        (lambda: mrta_env.vector_env("deadline", 2.5), "num_envs", "2.5", "integer"),
        (lambda: mrta_env.vector_env("deadline", True), "num_envs", "True", "not true/false"),
        (lambda: mrta_env.vector_env("deadline", 2, "threads"), "mode", "'threads'", '"sync"'),
        (
            lambda: mrta_env.vector_env("deadline", 2, autoreset="never"),
            "autoreset",
            "'never'",
            '"next_step"',
        ),
        (
            lambda: mrta_env.vector_env("deadline", 2, **{"tasks.deadline": 0}),
            "tasks.deadline",
            "0",
            "",
        ),  # fmt: skip
    ],
)
def test_a_bad_argument_gives_one_clear_error(call, key, value, allowed):
    with pytest.raises(mrta_env.ConfigError) as err:
        call()
    text = str(err.value)
    assert key in text and value in text and allowed in text, text


def test_bad_reset_and_step_arguments_name_the_argument_and_what_is_allowed():
    venv = mrta_env.vector_env("deadline", E, **TINY)
    with pytest.raises(RuntimeError, match="before reset"):
        venv.step(np.zeros((E, 3), np.int64))
    venv.reset(seed=0)
    cases = [
        (lambda: venv.reset(seed=[1, 2]), "seed", "3 entries"),
        (lambda: venv.reset(seed=-1), "seed", "greater than or equal to 0"),
        (lambda: venv.reset(seed=2**63 - 2), "seed", "exceeds"),
        (lambda: venv.reset(seed=[1, "a", 3]), "seed", "integer"),
        (lambda: venv.reset(indices=[0, 3]), "indices", "0 .. 2"),
        (lambda: venv.reset(indices=[1, 1]), "indices", "twice"),
        (lambda: venv.reset(indices=[True, False]), "indices", "shape \\(3,\\)"),
        (lambda: venv.step(np.zeros((E, 2), np.int64)), "actions", "\\(3, 3\\) expected"),
        (lambda: venv.step(np.zeros((E, 3))), "actions", "float64 given; actions are integers"),
    ]
    for call, key, allowed in cases:
        with pytest.raises(ValueError, match=f"(?s){key}.*{allowed}"):
            call()
    venv.close()


def test_an_error_in_a_worker_is_raised_with_the_copy_index():
    venv = mrta_env.vector_env("deadline", 2, "async", **{**TINY, "env.strict_actions": True})
    try:
        venv.reset(seed=0)
        acts = np.zeros((2, 3), np.int64)
        acts[1, 2] = 7  # outside 0 .. K + 1 = 3
        with pytest.raises(CopyError, match="env copy 1 failed: ValueError: invalid action 7 "
                                            "for agent 'robot_2'") as err:  # fmt: skip
            venv.step(acts)
        assert err.value.index == 1 and isinstance(err.value.error, ValueError)
        assert "Traceback" in str(err.value.__cause__)  # the worker's traceback
        venv.reset(seed=0)  # the pipes are still in step
        venv.step(np.zeros((2, 3), np.int64))
    finally:
        venv.close()
    venv.close()  # idempotent
    assert all(not p.is_alive() for p in venv._procs)
    with pytest.raises(RuntimeError, match="closed"):
        venv.reset()


def test_the_sync_mode_raises_the_same_error():
    venv = mrta_env.vector_env("deadline", 2, **{**TINY, "env.strict_actions": True})
    venv.reset(seed=0)
    acts = np.zeros((2, 3), np.int64)
    acts[0, 0] = 9
    with pytest.raises(CopyError, match="env copy 0 failed: ValueError: invalid action 9") as err:
        venv.step(acts)
    assert isinstance(err.value.__cause__, ValueError)
    venv.close()


def test_copies_must_be_the_same_env():
    with pytest.raises(ValueError, match=r"env_fns\[1\] builds an env with other agents"):
        VectorEnv(
            [
                lambda: mrta_env.parallel_env("deadline", **TINY),
                lambda: mrta_env.parallel_env("deadline"),
            ]
        )


def test_same_step_autoreset_hands_the_final_observation_in_infos():
    flat = {**TINY, "env.observation": "flat"}
    venv = mrta_env.vector_env("deadline", 2, autoreset="same_step", **flat)
    twin = _twins(1, **{"env.observation": "flat"})[0]
    agents = venv.possible_agents
    venv.reset(seed=4)
    twin.reset(seed=4)
    keep = np.zeros((2, 3), np.int64)
    for _ in range(200):
        obs, _, term, trunc, infos = venv.step(keep)
        t_obs, *_ = twin.step(dict.fromkeys(agents, 0))
        if trunc[0].any():
            break
    assert trunc[0].all() and not term[0].any()
    np.testing.assert_array_equal(infos["final_observation"][0], _stack(t_obs, agents))
    np.testing.assert_array_equal(obs[0], _stack(twin.reset()[0], agents))  # already reset
    assert infos["tick"][0].tolist() == [0, 0, 0]
    venv.close()


# --------------------------------------------------------------------------- gymnasium make_vec


def test_every_preset_is_registered_with_gymnasium_as_a_vector_entry_point():
    for preset in preset_names():
        spec = gymnasium.spec(gymnasium_id(preset))
        assert spec.vector_entry_point == "mrta_env.gymnasium_vector:make_vec"
        assert spec.kwargs == {"scenario": preset}


def test_gymnasium_make_vec_flattens_agents_into_slots():
    flat = {**TINY, "env.observation": "flat"}
    gvenv = gymnasium.make_vec(gymnasium_id("deadline"), num_envs=2, **flat)
    venv = mrta_env.vector_env("deadline", 2, **flat)
    try:
        assert gvenv.num_envs == 6 and gvenv.metadata["autoreset_mode"].name == "NEXT_STEP"
        assert gvenv.action_space.shape == (6,)
        g_obs, g_infos = gvenv.reset(seed=1)
        obs, _ = venv.reset(seed=1)
        np.testing.assert_array_equal(g_obs, obs.reshape(6, -1))
        assert g_infos["_tick"].all() and g_infos["tick"].shape == (6,)
        rng = np.random.default_rng(0)
        for _ in range(80):
            masks = gvenv.action_masks()
            np.testing.assert_array_equal(masks, venv.action_masks().reshape(6, -1))
            acts = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
            g = gvenv.step(acts)
            v = venv.step(acts.reshape(2, 3))
            for a, b in zip(g[:4], v[:4], strict=True):
                np.testing.assert_array_equal(a, b.reshape(6, *b.shape[2:]))
            np.testing.assert_array_equal(g[4]["autoreset"], np.repeat(v[4]["autoreset"], 3))
        with pytest.raises(ValueError, match=r"actions: shape \(2, 3\) given, \(6, ...\)"):
            gvenv.step(np.zeros((2, 3), np.int64))
    finally:
        gvenv.close()
        venv.close()


def test_the_docs_batched_api_example_runs():
    doc = (Path(__file__).resolve().parents[1] / "docs" / "integrations.md").read_text()
    section = doc.split("## Batched API", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.DOTALL)[1]
    exec(compile(code, "integrations.md:batched", "exec"), {"__name__": "batched_api"})


# --------------------------------------------------------------------------- bench item


def test_pick_maps_uniform_numbers_to_valid_actions_only_and_to_each_of_them():
    from mrta.bench.vector import pick

    masks = np.array([[True, False, True, True], [False, False, True, False]])
    u = np.random.default_rng(0).random((2000, 2))
    acts = pick(masks[None], u)  # (2000, 2)
    assert masks[0][acts[:, 0]].all() and (acts[:, 1] == 2).all()
    counts = np.bincount(acts[:, 0], minlength=4)
    assert counts[1] == 0 and min(counts[[0, 2, 3]]) > 600  # uniform over the valid ones
    assert pick(masks, np.array([0.0, 0.999999])).tolist() == [0, 2]


def test_the_vector_bench_item_measures_all_three_variants_in_one_run():
    from mrta.bench import ITEMS, vector

    assert vector in ITEMS and vector.KEY == "vector"
    r = vector._measure_vector(steps=6, rounds=2, envs=2, warmup=2)
    for k in ("loop", "sync", "async"):
        assert r[f"{k}_steps_per_s"] > 0
    assert r["ratio_sync"] == pytest.approx(r["sync_steps_per_s"] / r["loop_steps_per_s"])
    assert r["meets_target"] == (r["ratio_sync"] >= vector.VECTOR_TARGET)
    rows = vector.report_rows(r, True)
    assert len(rows) == 2 and "sync" in rows[0] and "async" in rows[1]
