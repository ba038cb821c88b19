"""The cheap paths of the spawn sampler and the motor noise give what the plain ones gave,
bit for bit: the same candidates, the same accepted place, the same state of the stream where
anything still draws from it, and the same noise vectors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrta_env import task_kinds
from mrta_env.config import load_scenario
from mrta_env.kernel import RobotFloat
from mrta_env.placement import STATIC_ATTEMPTS, Spawner
from mrta_env.streams import EpisodeStreams
from mrta_env.world import World


def _plain_place(sp: Spawner, rng: np.random.Generator) -> np.ndarray:
    """The sequential rule: one ``rng.uniform(lo, hi)`` candidate at a time."""
    for _ in range(STATIC_ATTEMPTS):
        p = sp._candidate(rng)
        if sp._static_ok(p):
            return p
    pts = sp.feasible_points()
    return pts[int(rng.integers(len(pts)))].copy()


def _spawner(overrides: dict) -> Spawner:
    cfg = load_scenario("deadline", overrides)
    return Spawner(cfg, task_kinds.get(cfg.tasks.kind), EpisodeStreams(0).task)


@pytest.mark.parametrize(
    "overrides",
    [
        {},  # the preset's band around the depot: about one candidate in six is kept
        {"tasks.spawn": {"mode": "uniform"}},
        # the arena's corners only: many objects fall back on the lattice
        {"tasks.spawn": {"mode": "uniform"}, "corners": True},
    ],
)
def test_drawn_ahead_candidates_are_the_sequential_ones(overrides):
    corners = overrides.pop("corners", False)
    fast, plain, probe = (_spawner(overrides) for _ in range(3))
    if corners:
        for sp in (fast, plain, probe):
            xs, ys = (sp.lo[0], sp.hi[0]), (sp.lo[1], sp.hi[1])
            far = max(math.hypot(x - sp.depot[0], y - sp.depot[1]) for x in xs for y in ys)
            sp.depot_clear = 0.99 * far
    fell_back = 0
    for i in range(300):
        a, b = EpisodeStreams(i).task(0, 1), EpisodeStreams(i).task(0, 1)
        p = fast._static_place(a, last=True)
        q = _plain_place(plain, b)
        assert p.dtype == q.dtype and p.shape == q.shape == (2,)
        assert np.array_equal(p, q), (i, p, q)
        assert fast.draws == plain.draws  # the candidates examined, counted alike
        if probe._uniform_place(EpisodeStreams(i).task(0, 1)) is None:
            # the lattice drew from a stream standing exactly where the sequential one did
            fell_back += 1
            assert a.bit_generator.state == b.bit_generator.state
    if corners:
        assert fell_back > 0


def test_noise_drawn_in_pools_is_the_noise_drawn_one_renewal_at_a_time():
    cfg = load_scenario("deadline", {"robots.0.count": 7})
    world = World(cfg, EpisodeStreams(5))
    rng = EpisodeStreams(5).noise()
    gain = cfg.behaviour.noise_gain
    for renewal in range(100):  # three pools and more
        if renewal:
            world._renew_noise()
        ang = rng.uniform(0.0, 2 * math.pi, world.n)
        assert np.array_equal(world.RF[:, RobotFloat.NOISE_X], gain * np.cos(ang))
        assert np.array_equal(world.RF[:, RobotFloat.NOISE_Y], gain * np.sin(ang))
