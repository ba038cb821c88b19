"""``rollout_planner``: runs end to end, is deterministic for a seed, and its rollouts on
copies of the world leave the real episode exactly as its actions make it."""

import numpy as np
import pytest
from dists import ensure_project_entry_points

import baselines
import mrta_env
from learning.planner import RolloutPlanner

#: a tiny deadline scenario: 5 robots, 2 objects of weight 12, 2500 ticks
TINY = {"world.ticks": 2500, "robots.0.count": 5, "tasks.count": 2, "tasks.weight": 12,
        "tasks.deadline": 400}  # fmt: skip
PLANNER = {"horizon": 300}


def play(policy, seed=0):
    """Play a whole episode; return the actions of every step, the metrics and the env."""
    env = mrta_env.parallel_env("deadline", **TINY)
    env.reset(seed=seed)
    policy.reset(env)
    actions = []
    while env.agents:
        a = policy.act(env)
        actions.append(a)
        env.step(a)
    return actions, env.unwrapped.metrics(), env


@pytest.fixture
def entry_points(tmp_path, monkeypatch):
    ensure_project_entry_points(tmp_path, monkeypatch, "mrta.policies")
    baselines.load_plugins(refresh=True)
    yield
    monkeypatch.undo()
    baselines.load_plugins(refresh=True)


def test_registered_through_the_entry_point(entry_points):
    planner = RolloutPlanner(**PLANNER)
    assert isinstance(planner, RolloutPlanner) and planner.horizon == 300
    assert "rollout_planner" in baselines.available()
    with pytest.raises(ValueError, match="offsets"):
        baselines.make("rollout_planner", offsets=[1, 2])
    with pytest.raises(ValueError, match="horizon"):
        baselines.make("rollout_planner", horizon=0)


def test_runs_end_to_end_and_plans_every_new_group():
    planner = RolloutPlanner(**PLANNER)
    _, metrics, _ = play(planner)
    assert metrics["tasks_finished"] > 0
    # one planned decision per group formed; each timed
    assert len(planner.decision_ms) >= metrics["tasks_finished"]
    assert all(ms > 0 for ms in planner.decision_ms)


def test_deterministic_for_a_seed():
    a1, m1, _ = play(RolloutPlanner(**PLANNER), seed=3)
    a2, m2, _ = play(RolloutPlanner(**PLANNER), seed=3)
    assert a1 == a2
    assert m1 == pytest.approx(m2, nan_ok=True)


def test_rollouts_do_not_disturb_the_real_episode():
    planner = RolloutPlanner(**PLANNER)
    env = mrta_env.parallel_env("deadline", **TINY)
    env.reset(seed=1)
    planner.reset(env)
    actions, checked = [], 0
    while env.agents:
        state, rng = env.state().copy(), env.unwrapped.np_random.bit_generator.state
        tick, n_planned = env.unwrapped.world.tick, len(planner.decision_ms)
        a = planner.act(env)  # may play many rollouts on copies
        if len(planner.decision_ms) > n_planned:
            checked += 1  # after planning, the real world is exactly as it was
            np.testing.assert_array_equal(env.state(), state)
            assert env.unwrapped.np_random.bit_generator.state == rng
            assert env.unwrapped.world.tick == tick
        actions.append(a)
        env.step(a)
    assert checked > 0
    # replaying the planner's actions without any planning gives the same episode
    replay = mrta_env.parallel_env("deadline", **TINY)
    replay.reset(seed=1)
    for a in actions:
        replay.step(a)
    assert not replay.agents
    assert replay.unwrapped.metrics() == pytest.approx(env.unwrapped.metrics(), nan_ok=True)
    np.testing.assert_array_equal(replay.state(), env.state())


def test_candidates_follow_the_auction_ranking():
    """Fewer robots drop the last ones added; more add the best free bidders (eq. 2)."""
    planner = RolloutPlanner(**PLANNER)
    env = mrta_env.parallel_env("deadline", **{**TINY, "robots.0.count": 8, "tasks.count": 1})
    env.reset(seed=0)
    planner.reset(env)
    planner.planning = False  # the plain auction's choice
    planner.act(env)
    snap = env.unwrapped.snapshot()
    (group,) = planner.groups.values()
    n = len(group.members)
    free = [r for r in snap.robots if r.index not in planner.group_of]
    assert free, "the constructed case leaves free robots"
    task = snap.tasks[group.slot]
    best = sorted(
        free, key=lambda r: (-planner.bid(r, task, snap), planner._task_dist(r, task), r.index)
    )
    cands = planner.candidates(snap, group)
    sizes = [len(c) for c in cands]
    assert sizes[0] == n  # the auction's own choice first
    assert set(sizes) == {k for k in (n - 1, n, n + 1, n + 2) if 1 <= k <= n + len(free)}
    for c in cands:
        assert c[0] == group.leader
        if len(c) < n:
            assert c == group.members[: len(c)]
        if len(c) > n:
            assert c[n:] == [r.index for r in best[: len(c) - n]]


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="offsets"):
        RolloutPlanner(offsets=[1, 2])
    with pytest.raises(ValueError, match="horizon"):
        RolloutPlanner(horizon=0)


def test_compare_planner_cli_refuses_offsets_without_the_auctions_choice():
    from typer.testing import CliRunner

    from mrta.cli import app

    res = CliRunner().invoke(app, ["compare-planner", "--offsets", "1,2"])
    assert res.exit_code == 2 and "must contain 0" in res.output
