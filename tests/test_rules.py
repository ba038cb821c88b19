"""Small rules checked by hand: lateness bins (paper 1 Fig. 5-6), the finder leads (paper 2
§3.1), re-choosing a task restarts nothing, and discovery under perfect communication."""

import numpy as np
import pytest

import baselines
import mrta_env
from mrta_env.config import load_scenario
from mrta_env.kernel import RobotInt
from mrta_env.records import LATENESS_BINS, lateness_histogram
from mrta_env.world import World


@pytest.mark.parametrize(
    "ratio, name",
    [
        (-0.5, "le_-0.1"),
        (-0.1, "le_-0.1"),
        (-0.05, "-0.1_0.0"),
        (0.0, "-0.1_0.0"),  # exactly on the deadline: met
        (0.05, "0.0_0.1"),
        (0.55, "0.5_0.6"),  # paper: label 0.5 = "less than 60% and more than 50%"
        (0.6, "0.5_0.6"),
        (0.61, "gt_0.6"),  # paper: label 0.6 = "exceeds a 60%"
        (3.0, "gt_0.6"),
    ],
)
def test_lateness_bins(ratio, name):
    counts = lateness_histogram([ratio])
    assert counts[name] == 1 and sum(counts.values()) == 1


def test_lateness_bins_cover_the_line_and_label_by_lower_edge():
    labels = [label for *_, label in LATENESS_BINS]
    assert labels == ["-0.2", "-0.1", "0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6"]
    for (_, _, high, _), (_, low, _, _) in zip(LATENESS_BINS, LATENESS_BINS[1:], strict=False):
        assert high == low


def test_only_a_robot_that_senses_a_task_may_lead_it():
    env = mrta_env.parallel_env("priorities", **{"world.ticks": 8000})
    pol = baselines.make("threshold_priority", threshold=4)
    env.reset(seed=1)
    pol.reset(env)
    elected = 0
    while env.agents:
        before = {g.uid for g in pol.groups.values()}
        actions = pol.act(env)
        snap = env.unwrapped.snapshot()
        for g in pol.groups.values():
            if g.uid not in before:
                elected += 1
                leader, task = snap.robots[g.leader], snap.tasks[g.slot]
                assert np.hypot(leader.x - task.x, leader.y - task.y) <= snap.sensor_range
        env.step(actions)
    assert elected > 5


def test_rechoosing_the_current_task_restarts_nothing():
    world = World(load_scenario("deadline"), np.random.default_rng(0))
    world.assign(0, 1)
    world.run(30, stop_on_event=False)
    status, ri = world.RI[0, RobotInt.STATUS], world.RI[0].copy()
    world.assign(0, 1)
    assert world.RI[0, RobotInt.STATUS] == status
    np.testing.assert_array_equal(world.RI[0], ri)


def test_discovery_is_shared_at_once_with_perfect_communication():
    cfg = load_scenario("priorities", {"world.ticks": 20000})
    world = World(cfg, np.random.default_rng(3))
    world.RI[:, RobotInt.NEEDS_DECISION] = 0
    while world.tick < 20000 and not world.known.any():
        world.run(100)
    assert world.known.any(), "nobody found a task"
    k = int(np.flatnonzero(world.known.any(axis=0))[0])
    assert world.known[:, k].all()  # everyone knows it, not only the finder
    assert world.RI[:, RobotInt.NEEDS_DECISION].all()  # and everyone is told to decide
