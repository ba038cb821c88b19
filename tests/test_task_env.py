"""The learner's task-choice env: PettingZoo conformance, flat observations, and decision masks
(a robot at work may only keep its task)."""

from __future__ import annotations

import numpy as np
from pettingzoo.test import parallel_api_test, parallel_seed_test

import mrta_env
from learning.task_env import task_env
from mrta_env.actions import KEEP, release, serve

SHORT = {"world.ticks": 2000}


def test_parallel_api_and_seed():
    parallel_api_test(task_env("deadline", **SHORT), num_cycles=200)
    parallel_seed_test(lambda: task_env("deadline", **SHORT), num_cycles=100)


def test_observations_are_the_flat_layout():
    env = task_env("deadline", **SHORT)
    flat = mrta_env.parallel_env("deadline", **SHORT, **{"env.observation": "flat"})
    obs, _ = env.reset(seed=2)
    ref, _ = flat.reset(seed=2)
    for a in env.agents:
        np.testing.assert_array_equal(obs[a], ref[a])
        assert env.observation_space(a).contains(obs[a])


def test_a_robot_at_work_may_only_keep_its_task():
    env = task_env("deadline", **SHORT)
    env.reset(seed=0)
    masks = env.action_masks()
    assert masks.shape == (env.n, env.K + 2) and masks[:, serve(0)].all()  # all free at start
    env.step({a: serve(0) for a in env.agents})
    snap = env.snapshot()
    masks = env.action_masks()
    for r in snap.robots:
        if r.assignment == 0 and snap.tasks[0].remaining > 0:
            assert masks[r.index].tolist() == [True] + [False] * (env.K + 1)
    busy = [a for a in env.agents if not masks[env.agent_index[a], 1:].any()]
    assert busy
    env.step({a: (release(env.K) if a in busy else KEEP) for a in env.agents})
    after = env.snapshot()
    for a in busy:  # the release was replaced by keep
        assert (
            after.robots[env.agent_index[a]].assignment
            == snap.robots[env.agent_index[a]].assignment
        )
