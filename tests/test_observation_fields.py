"""The observation fields on fixed scales (``team_size``, ``free_robots``,
``task.deadline_left``, ``task.deadline_length``): their values, read back from the snapshot the
baselines see, over an episode with several deadlines and team sizes."""

import numpy as np
import pytest

import mrta_env
from mrta_env import observe as ob


def _at(fields: tuple[ob.Field, ...], name: str, K: int) -> int:
    """Offset of ``name`` inside its block (K-sized fields before it count K each)."""
    at = 0
    for f in fields:
        if f.name == name:
            return at
        at += K if f.size == ob.K_SIZED else int(f.size)
    raise KeyError(name)


@pytest.mark.parametrize(("deadline", "n"), [(600, 5), (1500, 12)])
def test_fixed_scale_fields_match_the_snapshot(deadline, n):
    K = 3
    env = mrta_env.parallel_env(
        "deadline",
        **{"tasks.deadline": deadline, "robots.0.count": n, "env.step_mode": "tick"},
    )
    obs, _ = env.reset(seed=11)
    own = ob.N_SELF + ob.N_SELF_PER_K * K
    team_at = _at(ob.SELF_FIELDS, "team_size", K)
    free_at = _at(ob.SELF_FIELDS, "free_robots", K)
    left_at = _at(ob.TASK_FIELDS, "deadline_left", K)
    length_at = _at(ob.TASK_FIELDS, "deadline_length", K)
    late_seen = known_seen = 0
    for t in range(1600):
        snap = env.unwrapped.snapshot()
        free = sum(r.assignment is None for r in snap.robots)
        for i, agent in enumerate(env.agents):
            v = obs[agent]["observation"]
            assert v[team_at] == pytest.approx(min(n / ob.TEAM_SCALE, 1.0), abs=1e-6)
            assert v[free_at] == pytest.approx(min(free / ob.TEAM_SCALE, 1.0), abs=1e-6)
            for k, task in enumerate(snap.tasks):
                if not (task.active and snap.known[i, k]):
                    continue
                known_seen += 1
                left = task.deadline - (snap.tick - task.appear)
                late_seen += left < 0
                f = own + ob.N_TASK * k
                assert v[f + left_at] == pytest.approx(
                    np.clip(left / ob.DEADLINE_SCALE, -1, 1), abs=1e-6
                )
                assert v[f + length_at] == pytest.approx(deadline / ob.DEADLINE_SCALE, abs=1e-6)
        acts = {a: (1 + (t // 40 + i) % K if t % 40 == 0 else 0) for i, a in enumerate(env.agents)}
        obs, *_ = env.step(acts)
        if not env.agents:
            break
    assert known_seen > 0
    if deadline == 600:
        assert late_seen > 0  # a late task reads a negative time left on the fixed scale


def test_the_fixed_scales_read_one_without_a_deadline():
    env = mrta_env.parallel_env("priorities")
    obs, _ = env.reset(seed=0)
    K = env.unwrapped.K
    own = ob.N_SELF + ob.N_SELF_PER_K * K
    snap = env.unwrapped.snapshot()
    assert all(t.deadline is None for t in snap.tasks)
    v = obs[env.agents[0]]["observation"]
    for k in range(K):
        if snap.known[0, k] and snap.tasks[k].active:
            f = own + ob.N_TASK * k
            assert v[f + _at(ob.TASK_FIELDS, "deadline_left", K)] == 1.0
            assert v[f + _at(ob.TASK_FIELDS, "deadline_length", K)] == 1.0


def test_the_env_docstring_names_the_scales():
    import sys

    doc = sys.modules["mrta_env.environment"].__doc__
    assert f"``DEADLINE_SCALE`` = {ob.DEADLINE_SCALE:g} ticks" in doc
    assert f"``TEAM_SCALE`` = {ob.TEAM_SCALE:g} robots" in doc
