"""The env's step path: the one-call helpers the world uses between ticks
(``mrta_env.kernel``'s ``assign_robots``, ``count_coalitions``, ``take_flags``,
``delivered_at_objects``; ``mrta_env.observe.observe_counted``; ``World.observations``) give
what the general methods give, and avoid-static's object window (``_static_candidates``)
lists every object in range, in slot order. The golden hashes check the whole path bit for
bit on the presets; these tests check the helpers on states the presets do not reach (many
objects, every transition of an assignment)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import mrta_env
from mrta_env import kernel as kn
from mrta_env import observe as ob
from mrta_env.config import load_scenario
from mrta_env.kernel import RobotInt, Status, TaskFloat, TaskInt
from mrta_env.world import World


def _world_mid_episode(seed: int = 0, ticks: int = 400) -> World:
    """A deadline world after ``ticks`` ticks of random assignments (robots in every state)."""
    world = World(load_scenario("deadline", {"robots.0.count": 20}), np.random.default_rng(seed))
    rng = np.random.default_rng(seed + 1)
    while world.tick < ticks:
        ok = world.can_serve()
        for i in np.flatnonzero(world.take_decision_flags()):
            choices = np.flatnonzero(ok[i])
            if len(choices):
                world.assign(int(i), int(rng.choice(choices)))
        world.record_coalitions()
        world.run(ticks - world.tick, stop_on_event=True)
    return world


def test_assign_robots_makes_the_transitions_of_assign_in_order():
    world = _world_mid_episode()
    rng = np.random.default_rng(5)
    K = world.K
    for _ in range(20):
        # every status, with and without a load, towards every slot or a release; one robot
        # named twice, so that the order counts
        RI = world.RI.copy()
        RI[:, RobotInt.STATUS] = rng.integers(0, len(Status), world.n)
        RI[:, RobotInt.LOAD] = rng.integers(0, 3, world.n)
        RI[:, RobotInt.LOAD_SLOT] = rng.integers(-1, K, world.n)
        RI[:, RobotInt.TASK] = rng.integers(-1, K, world.n)
        robots = np.append(rng.permutation(world.n)[:12], 3).astype(np.int64)
        slots = rng.integers(-1, K, robots.size).astype(np.int64)
        world.RI[:] = RI
        for i, s in zip(robots.tolist(), slots.tolist(), strict=True):
            world.assign(i, s)
        expected = world.RI.copy()
        world.RI[:] = RI
        kn.assign_robots(world.RI, robots, slots)
        np.testing.assert_array_equal(world.RI, expected)


def test_coalition_counts_flags_and_delivered_weight_match_numpy():
    world = _world_mid_episode()
    a = world.RI[:, RobotInt.TASK]
    sizes = world.coalition_sizes()
    np.testing.assert_array_equal(sizes, np.bincount(a[a >= 0], minlength=world.K))
    assert sizes.dtype == np.int64
    last = sizes.copy()
    last[1] += 2
    changed = np.zeros(world.K, np.int64)
    out = np.empty(world.K, np.int64)
    m = kn.count_coalitions(world.RI, out, last, changed)
    assert m == 1 and changed[0] == 1
    np.testing.assert_array_equal(out, sizes)
    active = world.TI[:, TaskInt.ACTIVE] == 1
    partial = int(world.TI[active, TaskInt.DELIVERED].sum())
    assert world.weight_delivered == world._delivered_done + partial
    assert world.weight_delivered > 0  # the robots did deliver
    world.RI[::3, RobotInt.NEEDS_DECISION] = 1
    expected = world.RI[:, RobotInt.NEEDS_DECISION].astype(bool)
    np.testing.assert_array_equal(world.take_decision_flags(), expected)
    assert not world.RI[:, RobotInt.NEEDS_DECISION].any()


@pytest.mark.parametrize("nearby", [0, 3])
def test_world_observations_are_observe_with_the_envs_parameters(nearby):
    world = _world_mid_episode(seed=2)
    obs, mask, delivered = world.observations(nearby)
    prm = np.zeros(ob.N_O)
    prm[[ob.OW, ob.OH, ob.ODX, ob.ODY]] = world.width, world.height, *world.depot
    prm[ob.ODIAG] = math.hypot(world.width, world.height)
    prm[ob.OCAPMAX] = max(g.load_capacity for g in world.cfg.robots)
    prm[ob.OSPEEDMAX] = max(g.speed for g in world.cfg.robots)
    prm[ob.OTIME] = world.tick / world.cfg.world.ticks
    prm[ob.ONOW] = world.tick
    ref_obs = np.zeros((world.n, ob.obs_dim(world.K, nearby)), np.float32)
    ref_mask = np.zeros((world.n, world.K + 2), np.int8)
    world.observe(prm, nearby, ref_obs, ref_mask)
    np.testing.assert_array_equal(obs, ref_obs)
    np.testing.assert_array_equal(mask, ref_mask)
    assert obs.dtype == np.float32 and mask.dtype == np.int8
    assert delivered == world.weight_delivered
    # fresh arrays every call: what the env handed out before is never rewritten
    again = world.observations(nearby)[0]
    assert again is not obs and not np.shares_memory(again, obs)


def test_static_candidates_list_every_object_in_range_in_slot_order():
    rng = np.random.default_rng(11)
    K, W, H = 300, 2000.0, 1500.0
    TF = np.zeros((K, len(TaskFloat)))
    TF[:, TaskFloat.X] = rng.uniform(0, W, K)
    TF[:, TaskFloat.Y] = rng.uniform(0, H, K)
    TF[:, TaskFloat.SIZE] = 5.5
    by_x = np.argsort(TF[:, TaskFloat.X], kind="mergesort")
    xs = TF[by_x, TaskFloat.X]
    cand = np.empty(K, np.int64)
    avs_range, r = 40.0, 8.0
    listed_in_range = 0
    for _ in range(2000):
        x, y = rng.uniform(0, W), rng.uniform(0, H)
        if rng.random() < 0.3:  # right by an object: at the edge of its range
            k = int(rng.integers(K))
            ang = rng.uniform(0, 2 * np.pi)
            dist = 5.5 + r + avs_range * rng.uniform(0.9, 1.1)
            x = TF[k, TaskFloat.X] + dist * np.cos(ang)
            y = TF[k, TaskFloat.Y] + dist * np.sin(ang)
        m = kn._static_candidates(x, y, avs_range + r + 5.5 + 1.0, TF, by_x, xs, cand)
        listed = cand[:m].tolist()
        assert listed == sorted(set(listed))
        d = [
            kn._edge_dist_box(x, y, r, TF[k, TaskFloat.X], TF[k, TaskFloat.Y], 5.5)
            for k in range(K)
        ]
        in_range = [k for k in range(K) if d[k] < avs_range]
        assert set(in_range) <= set(listed), (x, y)
        listed_in_range += len(in_range)
        assert m <= 2 * len(in_range) + 10  # a window, not every object
    assert listed_in_range > 200  # the edge cases were reached


def test_random_valid_actions_step_like_the_general_path():
    """Integers take the fast path, numpy integers the general one: the same episode."""
    runs = []
    for as_numpy in (False, True):
        env = mrta_env.parallel_env("deadline", **{"env.step_mode": "tick"})
        obs, _ = env.reset(seed=4)
        rng = np.random.default_rng(9)
        out = []
        for _ in range(300):
            acts = {}
            for a, o in obs.items():
                valid = np.flatnonzero(o["action_mask"])
                v = valid[int(rng.random() * len(valid))]
                acts[a] = np.int64(v) if as_numpy else int(v)
            obs, rew, term, trunc, infos = env.step(acts)
            out.append((np.stack([o["observation"] for o in obs.values()]), rew, infos))
        runs.append((out, env.metrics()))
    (a, ma), (b, mb) = runs
    assert ma == mb
    for (oa, ra, ia), (ob_, rb, ib) in zip(a, b, strict=True):
        np.testing.assert_array_equal(oa, ob_)
        assert ra == rb and ia == ib
