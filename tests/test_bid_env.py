"""The bid env: PettingZoo conformance, multi-step determinism, observations inside their space,
and the auction path: bidding paper 1's eq. 2 reproduces the ``guerrero_oliver`` episode."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

import baselines
import mrta_env
from baselines.guerrero_oliver import GuerreroOliver
from learning.bid_env import N_SELF_EXTRA, N_SLOT_EXTRA, bid_env

SHORT = {"world.ticks": 2500}
HETERO = {
    "robots": [
        {"count": 3, "load_capacity": 1, "speed": 2.0},
        {"count": 3, "load_capacity": 2, "speed": 3.0},
        {"count": 2, "load_capacity": 4, "speed": 2.5},
    ],
}


@pytest.mark.parametrize("observation", ["dict", "flat"])
def test_parallel_api(observation):
    parallel_api_test(
        bid_env("deadline", **SHORT, **{"env.observation": observation}), num_cycles=200
    )


def test_parallel_seed():
    parallel_seed_test(lambda: bid_env("deadline", **SHORT), num_cycles=200)


def test_spaces():
    env = bid_env("deadline", **SHORT)
    base = mrta_env.parallel_env("deadline", **SHORT)
    D = base.observation_space("robot_0")["observation"].shape[0]
    assert env.observation_space("robot_0").shape == (D + N_SELF_EXTRA + N_SLOT_EXTRA * env.K,)
    assert env.action_space("robot_0").shape == (env.K,)
    assert env.observation_space("robot_0") is env.observation_space("robot_9")
    with pytest.raises(KeyError, match="robot_42"):
        env.action_space("robot_42")


def _random_bids(env, rng):
    return {a: rng.uniform(-1, 1, env.K).astype(np.float32) for a in env.agents}


def test_multi_step_determinism_and_observations_in_space():
    runs = []
    for _ in range(2):
        env = bid_env("deadline", **SHORT, **HETERO, auction={"interference": "polynomial"})
        obs, _ = env.reset(seed=7)
        rng = np.random.default_rng(0)
        trace = []
        while env.agents:
            for a, o in obs.items():
                assert env.observation_space(a).contains(o), a
            obs, rew, term, trunc, infos = env.step(_random_bids(env, rng))
            trace.append(
                (
                    {a: o.tobytes() for a, o in obs.items()},
                    rew,
                    term,
                    trunc,
                    {a: i["task_action"] for a, i in infos.items()},
                )
            )
        runs.append((trace, env.metrics()))
    assert len(runs[0][0]) > 20
    assert runs[0][0] == runs[1][0]
    assert runs[0][1] == pytest.approx(runs[1][1], nan_ok=True)


def test_bids_change_who_serves():
    """Different bids give different coalitions (the bids reach the auction)."""
    outcomes = []
    for sign in (1.0, -1.0):
        env = bid_env("deadline", **SHORT, **HETERO)
        env.reset(seed=1)
        snap = env.snapshot()
        acts = {
            a: np.full(env.K, sign * snap.robots[env.agent_index[a]].load_capacity / 4, np.float32)
            for a in env.agents
        }
        _, _, _, _, infos = env.step(acts)
        outcomes.append(sorted((a, i["task_action"]) for a, i in infos.items()))
    assert outcomes[0] != outcomes[1]


@pytest.mark.parametrize(
    "team, auction",
    [
        ({}, {}),
        (HETERO, {"interference": "polynomial"}),
        (HETERO, {"interference": "exponential", "deadline_mode": "full"}),
    ],
)
def test_bidding_eq2_reproduces_guerrero_oliver(team, auction):
    over = {"world.ticks": 4000, **team}
    env = bid_env("deadline", **over, auction=auction)
    ref = mrta_env.parallel_env("deadline", **over)
    go = baselines.make("guerrero_oliver", **auction)
    wc = GuerreroOliver(**auction)
    obs, _ = env.reset(seed=3)
    ref.reset(seed=3)
    go.reset(ref)
    steps = 0
    while ref.agents:
        snap = env.snapshot()
        # the bid policy: every robot bids its eq. 2 work capacity for every task slot
        bids = {
            a: np.array(
                [wc.work_capacity(snap.robots[env.agent_index[a]], t, snap) for t in snap.tasks],
                np.float32,
            )
            for a in env.agents
        }
        expected = go.act(ref)
        _, r1, t1, u1, infos = env.step(bids)
        _, r2, t2, u2, _ = ref.step(expected)
        assert {a: i["task_action"] for a, i in infos.items()} == expected, f"step {steps}"
        assert r1 == r2 and t1 == t2 and u1 == u2
        np.testing.assert_array_equal(env.snapshot().positions, ref.unwrapped.snapshot().positions)
        steps += 1
    assert not env.agents and steps > 30
    assert env.metrics() == pytest.approx(ref.unwrapped.metrics(), nan_ok=True, rel=0, abs=0)
    assert env.metrics()["tasks_finished"] > 0


def test_bad_bids_are_refused():
    env = bid_env("deadline", **SHORT)
    env.reset(seed=0)
    good = {a: np.zeros(env.K, np.float32) for a in env.agents}
    with pytest.raises(ValueError, match=r"robot_0.*shape \(2,\).*expected \(3,\)"):
        env.step({**good, "robot_0": np.zeros(2)})
    with pytest.raises(ValueError, match="robot_1.*finite"):
        env.step({**good, "robot_1": np.array([0.0, np.nan, 0.0])})
    with pytest.raises(KeyError, match="missing"):
        env.step({a: v for a, v in good.items() if a != "robot_3"})
    with pytest.raises(KeyError, match="robot_99"):
        env.step({**good, "robot_99": np.zeros(3)})
    with pytest.raises(ValueError, match="interference"):
        bid_env("deadline", auction={"interference": "cubic"})
