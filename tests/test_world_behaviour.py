"""Behaviour of the world and the env, each checked against what it must produce: respawns,
knowledge pooling inside comm components, event-mode stops on sensing, the reward terms against
the world's records, response-threshold probabilities, and interference growing with N."""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pytest

import baselines
import mrta_env
from baselines.response_threshold import response_probability
from mrta_env.config import load_scenario
from mrta_env.kernel import RobotFloat, RobotInt, TaskFloat, TaskInt
from mrta_env.world import World

# --------------------------------------------------------------------------- respawn


def _serve_all(world: World, slot: int = 0) -> None:
    for i in range(world.n):
        world.assign(i, slot)


def test_finished_object_respawns_in_its_slot_with_a_new_uid_and_place():
    # one object on a ring of radius 138 around the depot; a deadline and a priority to carry
    cfg = load_scenario(
        "interference",
        {
            "robots.0.count": 4,
            "tasks.deadline": 5000,
            "tasks.priority": 3,
            "world.ticks": 20000,
            "tasks.weight": 40,
        },  # fmt: skip
    )
    world = World(cfg, np.random.default_rng(7))
    depot = np.asarray(cfg.world.depot.position, float)
    seen = []
    for _ in range(3):  # three objects in a row through the one slot
        before = world.current[0]
        assert before is not None and before.slot == 0
        uid, pos = int(world.TI[0, TaskInt.UID]), world.TF[0, [TaskFloat.X, TaskFloat.Y]].copy()
        assert uid == before.uid and (before.x, before.y) == tuple(pos)
        assert np.hypot(*(pos - depot)) == pytest.approx(138.0)
        n_done = len(world.task_records)
        _serve_all(world)
        while len(world.task_records) == n_done:
            assert world.tick < cfg.world.ticks, "the object was never finished"
            world.run(500, stop_on_event=True)
            _serve_all(world)  # robots freed by the finish are sent back
        done = world.task_records[-1]
        assert done.uid == uid and done.finish == world.tick  # run stopped at the finish

        # the slot holds a new object: same weight, priority and deadline, new uid and place
        ti, new = world.TI[0], world.current[0]
        assert ti[TaskInt.ACTIVE] == 1
        assert ti[TaskInt.UID] == new.uid != uid
        assert (
            ti[TaskInt.WEIGHT],
            ti[TaskInt.REMAINING],
            ti[TaskInt.DELIVERED],
            ti[TaskInt.IN_TRANSIT],
        ) == (40, 40, 0, 0)
        assert (ti[TaskInt.PRIORITY], ti[TaskInt.DEADLINE]) == (3, 5000)
        assert (new.weight, new.priority, new.deadline) == (40, 3, 5000)
        assert ti[TaskInt.APPEAR] == new.appear == done.finish
        new_pos = world.TF[0, [TaskFloat.X, TaskFloat.Y]]
        assert (new.x, new.y) == tuple(new_pos)
        assert not np.allclose(new_pos, pos)
        assert np.hypot(*(new_pos - depot)) == pytest.approx(138.0)  # ring spawn: same distance
        assert new.depot_distance == pytest.approx(138.0)
        # the physical object moved too: a static box sits at the new place, none at the old
        boxes = [s.body.position for s in world.space.shapes if isinstance(s, pymunk.Poly)]
        assert len(boxes) == 1 and np.allclose(tuple(boxes[0]), new_pos)
        seen.append(uid)
    assert len(set(seen)) == 3
    assert [r.uid for r in world.task_records] == seen


# --------------------------------------------------------------------------- knowledge


def _comm_world(comm_range: float) -> World:
    cfg = load_scenario(
        "priorities",
        {
            "world.comm_range": comm_range,
            "world.collisions": False,
            "tasks.count": 2,
            "tasks.priority": 1,
            "tasks.spawn": {"mode": "fixed", "positions": [[60.0, 60.0], [60.0, 340.0]]},
            "robots": [{"count": 3, "load_capacity": 2, "speed": 3, "radius": 5}],
        },
    )
    world = World(cfg, np.random.default_rng(0))
    world.known[:] = 0
    world.RI[:, RobotInt.NEEDS_DECISION] = 0
    return world


def _place(world: World, i: int, x: float, y: float) -> None:
    world.RF[i, RobotFloat.X], world.RF[i, RobotFloat.Y] = x, y


def test_share_knowledge_pools_inside_a_comm_component_and_never_across():
    world = _comm_world(comm_range=50.0)
    _place(world, 0, 300.0, 200.0)
    _place(world, 1, 330.0, 200.0)  # 30 from robot 0: linked
    _place(world, 2, 500.0, 200.0)  # 170 from robot 1: alone
    world.known[0, 0] = 1  # robot 0 knows task 0
    world.known[2, 1] = 1  # robot 2 knows task 1
    assert world.share_knowledge() is True
    labels = world.comm_components()
    assert labels[0] == labels[1] != labels[2]
    np.testing.assert_array_equal(world.known, [[1, 0], [1, 0], [0, 1]])
    np.testing.assert_array_equal(
        world.RI[:, RobotInt.NEEDS_DECISION], [0, 1, 0]
    )  # the learner decides
    world.RI[:, RobotInt.NEEDS_DECISION] = 0
    assert world.share_knowledge() is False  # again: nothing new while nobody moves
    np.testing.assert_array_equal(world.known, [[1, 0], [1, 0], [0, 1]])
    np.testing.assert_array_equal(world.RI[:, RobotInt.NEEDS_DECISION], [0, 0, 0])

    # robot 2 comes within range of robot 1 (but not of robot 0): one component, multi-hop
    _place(world, 2, 370.0, 200.0)
    assert math.dist(world.positions[0], world.positions[2]) > 50.0
    assert world.share_knowledge() is True
    assert len(set(world.comm_components().tolist())) == 1
    np.testing.assert_array_equal(world.known, np.ones((3, 2)))
    np.testing.assert_array_equal(world.RI[:, RobotInt.NEEDS_DECISION], [1, 1, 1])


def test_comm_range_too_small_shares_nothing():
    world = _comm_world(comm_range=10.0)
    for i, x in enumerate((300.0, 330.0, 360.0)):  # 30 apart: no link within 10
        _place(world, i, x, 200.0)
    world.known[1, 0] = 1
    assert world.share_knowledge() is False
    np.testing.assert_array_equal(world.known, [[0, 0], [1, 0], [0, 0]])


# --------------------------------------------------------------------------- event mode


def test_sensing_a_new_task_stops_the_event_step_and_asks_that_robot():
    # tasks found by exploring; comm range 1 (nobody within it): only the finder learns
    env = mrta_env.parallel_env(
        "priorities", **{"world.comm_range": 1.0, "world.ticks": 6000, "env.decision_interval": 200}
    )
    obs, _ = env.reset(seed=4)
    world = env.unwrapped.world
    assert not world.known.any()
    stops = 0
    while env.agents and stops < 3:
        before = world.known.copy()
        tick = world.tick
        obs, _, _, _, infos = env.step({a: 0 for a in env.agents})  # nobody is assigned
        learned = (world.known > before).any(axis=1)
        if not learned.any():
            assert infos["robot_0"]["elapsed_ticks"] == min(200, 6000 - tick)
            assert not any(info["needs_decision"] for info in infos.values())
            continue
        stops += 1
        # the step ended at the tick of the sighting, well before the decision interval
        elapsed = infos["robot_0"]["elapsed_ticks"]
        assert world.tick - tick == elapsed < 200
        # what was learned was sensed: within sensor range at the start of this last tick
        # (physics has moved the robot at most its speed since)
        for i, k in zip(*np.nonzero(world.known > before), strict=True):
            gap = math.dist(world.positions[i], world.TF[k, [TaskFloat.X, TaskFloat.Y]])
            assert gap <= 60.0 + 3.0 + 1e-6, (i, k, gap)
        for i, agent in enumerate(env.possible_agents):
            # asked exactly the robots that sensed a task (idle explorers have no other event)
            assert infos[agent]["needs_decision"] == bool(learned[i]), agent
            if learned[i]:
                k = int(np.flatnonzero(world.known[i] > before[i])[0])
                assert obs[agent]["action_mask"][1 + k] == 1  # it may serve what it saw
    assert stops == 3


# --------------------------------------------------------------------------- rewards


REWARD_SCENARIO = {
    "world.ticks": 5000,
    "tasks.deadline": 500,  # tight: most objects are late, a few are not
    "tasks.weight": 20,
    "tasks.priority": [1, 2, 3],
}


def _episode_rewards(reward: dict[str, float], seed: int = 1):
    env = mrta_env.parallel_env(
        "deadline", **REWARD_SCENARIO, **{f"env.reward.{k}": v for k, v in reward.items()}
    )
    env.reset(seed=seed)
    policy = baselines.make("greedy_nearest")
    policy.reset(env)
    total = 0.0
    while env.agents:
        _, rewards, *_ = env.step(policy.act(env))
        assert len(set(rewards.values())) == 1  # one shared team reward
        total += next(iter(rewards.values()))
    return total, env.unwrapped.world


def _late_and_on_time(world: World) -> tuple[float, float]:
    late = sum(r.priority * r.lateness_ratio for r in world.task_records if r.lateness_ratio > 0)
    on_time = sum(r.priority for r in world.task_records if r.lateness_ratio <= 0)
    return late, on_time


def test_late_penalty_is_priority_times_lateness_of_each_late_task():
    total, world = _episode_rewards(
        {"weight": 0.0, "on_time_bonus": 0.0, "late_penalty": 2.5, "distance": 0.0}
    )
    late, _ = _late_and_on_time(world)
    n_late = sum(r.lateness_ratio > 0 for r in world.task_records)
    assert n_late >= 5 and len({r.priority for r in world.task_records}) == 3
    assert total == pytest.approx(-2.5 * late, rel=1e-9)


def test_distance_term_is_per_du_travelled():
    total, world = _episode_rewards(
        {"weight": 0.0, "on_time_bonus": 0.0, "late_penalty": 0.0, "distance": 0.01}
    )
    travelled = world.metrics()["distance_total"]
    assert travelled > 1000
    assert total == pytest.approx(-0.01 * travelled, rel=1e-9)


def test_all_reward_terms_together_match_the_records():
    weights = {"weight": 1.5, "on_time_bonus": 10.0, "late_penalty": 4.0, "distance": 0.002}
    total, world = _episode_rewards(weights)
    late, on_time = _late_and_on_time(world)
    m = world.metrics()
    assert on_time > 0 and late > 0
    expected = (
        1.5 * m["weight_delivered"] + 10.0 * on_time - 4.0 * late - 0.002 * m["distance_total"]
    )
    assert total == pytest.approx(expected, rel=1e-9)


# --------------------------------------------------------------------------- response thresholds


def test_response_probability_by_hand():
    assert response_probability(200.0, 200.0, 2.0) == pytest.approx(0.5)  # s = θ
    assert response_probability(7.0, 7.0, 5.0) == pytest.approx(0.5)  # for any steepness
    assert response_probability(0.0, 200.0, 2.0) == 0.0  # no stimulus
    assert response_probability(400.0, 200.0, 2.0) == pytest.approx(0.8)  # 4 / (4 + 1)
    assert response_probability(100.0, 200.0, 2.0) == pytest.approx(0.2)  # 1 / (1 + 4)
    assert response_probability(400.0, 200.0, 1.0) == pytest.approx(2 / 3)


# --------------------------------------------------------------------------- interference


def _delivered(n: int, seed: int, ticks: int = 20000, distance: float = 138.0) -> int:
    """Weight delivered by ``n`` robots that all serve the one object at every decision."""
    env = mrta_env.parallel_env(
        "interference",
        **{"robots.0.count": n, "world.ticks": ticks, "tasks.spawn.distance": distance},
    )
    obs, _ = env.reset(seed=seed)
    while env.agents:
        obs, *_ = env.step({a: 1 if obs[a]["action_mask"][1] else 0 for a in env.agents})
    return env.unwrapped.world.weight_delivered


def test_loss_grows_with_group_size_near_the_depot():
    seeds = (0, 1)
    mean = {n: np.mean([_delivered(n, s) for s in seeds]) for n in (1, 2, 4, 8)}
    ratio = {n: mean[n] / (n * mean[1]) for n in (2, 4, 8)}
    # measured over seeds 0-5: N=2 0.90-0.92, N=4 0.81-0.83, N=8 0.64-0.65 (spread ~0.01)
    assert ratio[2] < 1.0
    assert ratio[2] - ratio[4] > 0.03, ratio
    assert ratio[4] - ratio[8] > 0.05, ratio


def test_uniform_spawn_band_keeps_every_object_in_its_distances():
    # the deadline preset's objects appear 138-200 du from the depot, respawns included
    env = mrta_env.parallel_env("deadline", **{"world.ticks": 6000})
    env.reset(seed=3)
    policy = baselines.make("greedy_nearest")
    policy.reset(env)
    while env.agents:
        env.step(policy.act(env))
    world = env.unwrapped.world
    recs = world.task_records + [r for r in world.current if r is not None]
    assert len(recs) > 10
    d = [r.depot_distance for r in recs]
    assert min(d) >= 138.0 and max(d) <= 200.0


def test_neighbour_grid_stays_bounded_in_the_largest_arena():
    # 1e5 du a side (the schema's bound) with paper 3's point-sized robots: at most 2**20 cells
    cfg = load_scenario("dynamic_assignment", {"world.arena": [100000, 100000]})
    world = World(cfg, np.random.default_rng(0))
    assert world.grid_head.size <= 1 << 20
    world.run(20, stop_on_event=False)
    assert world.tick == 20
