"""The utility mode: the network's output is the work capacity paper 1's auction reads wherever
it reads eq. 2. A network that returns eq. 2 reproduces the ``guerrero_oliver`` episode step for
step (the env, and the ``learned`` policy's hook); other capacities change the group sizes (the
eq. 1 stop rule reads them, not only the ranking); a short ``mrta train --mode utility`` run
plays through ``learned``."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from pettingzoo.test import parallel_api_test, parallel_seed_test
from typer.testing import CliRunner

import baselines
import mrta_env
from baselines.guerrero_oliver import work_capacity_table
from learning.modes import get_mode
from learning.nets import layout_for, layout_of_size, slot_layout
from learning.run_files import read_model_meta
from learning.utility_env import (
    CAP_HIGH,
    CAP_LOW,
    LearnedCapacityAuction,
    action_of,
    capacity_of,
    utility_env,
)
from mrta.cli import app

SHORT = {"world.ticks": 2500}
#: a short deadline episode in which tasks wait for free robots (so full and remaining differ)
EPISODE = {"world.ticks": 4000, "tasks.deadline": 900}
HETERO = {
    "robots": [
        {"count": 3, "load_capacity": 1, "speed": 2.0},
        {"count": 3, "load_capacity": 2, "speed": 3.0},
        {"count": 2, "load_capacity": 4, "speed": 2.5},
    ],
}


def _eq2(snap):
    return work_capacity_table(snap.robots, snap.tasks, snap)


def test_the_squashing_is_positive_monotone_and_inverted():
    a = np.linspace(-1, 1, 201)
    c = capacity_of(a)
    assert (c > 0).all() and (np.diff(c) > 0).all()
    assert c[0] == pytest.approx(CAP_LOW) and c[-1] == pytest.approx(CAP_HIGH)
    assert capacity_of(np.array([-5.0, 5.0])).tolist() == pytest.approx([CAP_LOW, CAP_HIGH])
    np.testing.assert_allclose(action_of(c), a, atol=1e-12)
    with pytest.raises(ValueError, match="capacities must be in"):
        action_of(np.array([0.6]))


@pytest.mark.parametrize("deadline_mode", ["full", "remaining"])
@pytest.mark.parametrize("team, interference", [({}, "none"), (HETERO, "polynomial")])
def test_a_supplied_eq2_table_is_the_baseline(deadline_mode, team, interference):
    """The seam: guerrero_oliver with its capacity table supplied (here: eq. 2) decides as the
    baseline does."""
    over = {**EPISODE, **team}
    params = {"deadline_mode": deadline_mode, "interference": interference}
    a, b = mrta_env.parallel_env("deadline", **over), mrta_env.parallel_env("deadline", **over)
    go = baselines.make("guerrero_oliver", **params)
    sup = LearnedCapacityAuction(capacity=_eq2, **params)
    a.reset(seed=5), b.reset(seed=5)
    go.reset(a), sup.reset(b)
    steps = 0
    while a.agents:
        expected = go.act(a)
        assert sup.act(b) == expected, f"step {steps}"
        a.step(expected), b.step(expected)
        steps += 1
    assert steps > 30
    assert a.unwrapped.metrics() == pytest.approx(b.unwrapped.metrics(), nan_ok=True, rel=0, abs=0)


def _stub_actions(env):
    """The stub network: every robot sends eq. 2 for every slot, through the squashing."""
    acts = action_of(_eq2(env.snapshot())).astype(np.float32)
    return {a: acts[env.agent_index[a]] for a in env.agents}


@pytest.mark.parametrize("deadline_mode", ["full", "remaining"])
def test_a_network_returning_eq2_reproduces_guerrero_oliver(deadline_mode):
    auction = {"deadline_mode": deadline_mode}
    env = utility_env("deadline", **EPISODE, auction=auction)
    ref = mrta_env.parallel_env("deadline", **EPISODE)
    go = baselines.make("guerrero_oliver", **auction)
    env.reset(seed=3)
    ref.reset(seed=3)
    go.reset(ref)
    steps = 0
    while ref.agents:
        expected = go.act(ref)
        _, r1, t1, u1, infos = env.step(_stub_actions(env))
        _, r2, t2, u2, _ = ref.step(expected)
        assert {a: i["task_action"] for a, i in infos.items()} == expected, f"step {steps}"
        assert r1 == r2 and t1 == t2 and u1 == u2
        np.testing.assert_array_equal(env.snapshot().positions, ref.unwrapped.snapshot().positions)
        steps += 1
    assert not env.agents and steps > 30
    m = env.metrics()
    assert m == pytest.approx(ref.unwrapped.metrics(), nan_ok=True, rel=0, abs=0)
    assert m["tasks_finished"] > 0 and m["on_time"] > 0


def test_the_two_deadline_modes_differ_on_that_episode():
    """So that the reproduction above is checked for two different episodes."""
    traces = []
    for deadline_mode in ("full", "remaining"):
        env = mrta_env.parallel_env("deadline", **EPISODE)
        go = baselines.make("guerrero_oliver", deadline_mode=deadline_mode)
        env.reset(seed=3)
        go.reset(env)
        trace = []
        while env.agents:
            trace.append(go.act(env))
            env.step(trace[-1])
        traces.append(trace)
    assert traces[0] != traces[1]


class _StubLearned:
    """What the ``learned`` policy hands the mode's hooks, with a network returning eq. 2."""

    def __init__(self, auction):
        self.meta = {"auction": auction}
        self.env = None

    def predict(self, x):
        return action_of(_eq2(self.env.unwrapped.snapshot())).astype(np.float32)


def test_the_learned_hook_with_eq2_reproduces_guerrero_oliver():
    mode = get_mode("utility")
    auction = {"deadline_mode": "remaining"}
    a = mrta_env.parallel_env("deadline", **EPISODE)
    b = mrta_env.parallel_env("deadline", **EPISODE)
    go, stub = baselines.make("guerrero_oliver", **auction), _StubLearned(auction)
    stub.env = b
    a.reset(seed=8), b.reset(seed=8)
    go.reset(a)
    mode.reset(stub, b)
    steps = 0
    while a.agents:
        expected = go.act(a)
        assert mode.act(stub, b) == expected, f"step {steps}"
        a.step(expected), b.step(expected)
        steps += 1
    assert steps > 30
    assert a.unwrapped.metrics() == pytest.approx(b.unwrapped.metrics(), nan_ok=True, rel=0, abs=0)


def _group_sizes(value: float) -> list[int]:
    env = utility_env("deadline", **SHORT)
    env.reset(seed=1)
    env.step({a: np.full(env.K, value, np.float32) for a in env.agents})
    return sorted(len(g.members) for g in env.auction.groups.values())


def test_capacities_decide_the_group_sizes():
    """Unlike a bid, the capacity reaches eq. 1: low capacities make large groups, high ones
    groups of one (same ranking: every robot sends the same value)."""
    low, high = _group_sizes(-1.0), _group_sizes(1.0)
    assert sum(low) > sum(high)
    assert max(low) > 1 and high == [1] * len(high)


def test_parallel_api_and_observations_in_space():
    parallel_api_test(utility_env("deadline", **SHORT), num_cycles=100)
    parallel_seed_test(lambda: utility_env("deadline", **SHORT), num_cycles=100)
    env = utility_env("deadline", **SHORT, **HETERO, auction={"interference": "polynomial"})
    obs, _ = env.reset(seed=2)
    rng = np.random.default_rng(0)
    while env.agents:
        for a, o in obs.items():
            assert env.observation_space(a).contains(o), a
        obs, *_ = env.step({a: rng.uniform(-1, 1, env.K).astype(np.float32) for a in env.agents})
    L = layout_for("utility", env.K, env.base.M)
    assert slot_layout(env) == L  # the env names its layout's mode
    assert L.size == env.observation_space("robot_0").shape[0] and L.actions == env.K
    assert layout_of_size("utility", L.size, L.actions) == L


def test_bad_capacities_are_refused():
    env = utility_env("deadline", **SHORT)
    env.reset(seed=0)
    good = {a: np.zeros(env.K, np.float32) for a in env.agents}
    with pytest.raises(ValueError, match=r"robot_0.*shape \(2,\).*expected \(3,\)"):
        env.step({**good, "robot_0": np.zeros(2)})
    with pytest.raises(ValueError, match="robot_1.*finite"):
        env.step({**good, "robot_1": np.array([0.0, np.inf, 0.0])})
    with pytest.raises(KeyError, match="missing"):
        env.step({a: v for a, v in good.items() if a != "robot_3"})
    with pytest.raises(ValueError, match="deadline_mode"):
        utility_env("deadline", auction={"deadline_mode": "later"})
    sup = LearnedCapacityAuction(capacity=lambda snap: -_eq2(snap))
    base = mrta_env.parallel_env("deadline", **SHORT)
    base.reset(seed=0)
    sup.reset(base)
    with pytest.raises(ValueError, match="finite numbers > 0"):
        sup.act(base)


@pytest.mark.parametrize("net", ["mlp", "set"])
def test_mrta_train_mode_utility_plays_through_learned(tiny, tmp_path, entry_points, net):
    out = tmp_path / net
    res = CliRunner().invoke(
        app,
        ["train", tiny, "--mode", "utility", "--net", net, "--timesteps", "2048",
         "--auction", "deadline_mode=remaining", "--out", str(out), "--hp", "n_steps=128",
         "--hp", "batch_size=96", "--eval-seeds", "0", "--no-progress"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["mode"] == "utility" and cfg["algo"] == "ppo" and cfg["num_timesteps"] >= 2048
    meta = read_model_meta(out / "model.zip")
    assert meta["auction"] == {"deadline_mode": "remaining"}
    assert meta["shape"]["mode"] == "utility" and meta["shape"]["actions"] == 3
    env = mrta_env.parallel_env(tiny)
    pol = baselines.make("learned", path=str(out / "model.zip"))
    env.reset(seed=4)
    pol.reset(env)
    steps = 0
    while env.agents:
        actions = pol.act(env)
        assert set(actions) == set(env.agents)
        env.step(actions)
        steps += 1
    assert steps > 0 and env.unwrapped.metrics()["ticks"] > 0
    assert pol.auction.deadline_mode == "remaining"
