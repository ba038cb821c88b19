"""The episode's random streams: common random numbers for paired comparisons.

Every consumer of randomness in an episode draws from a stream of its own, derived from the
episode seed alone (:class:`numpy.random.SeedSequence` with a fixed spawn key per stream), so
that what one consumer draws never shifts what another sees:

=================  =========================================================================
stream             draws
=================  =========================================================================
``placement``      the robots' starting positions
``task(k, i)``     the ``i``-th object of task slot ``k``: its weight, then its candidate
                   positions (a rejected candidate takes the next one from the same stream)
``noise``          the motor noise of every robot, renewed every ``behaviour.noise_period``
                   ticks (a fixed period, so the draws do not depend on what robots do)
``waypoints``      the pool of exploration waypoints
``policy``         a policy's own randomness (``baselines.Policy.episode_rng``)
``randomize``      training across conditions (``mrta train --randomize``): the scenario
                   values an episode is built with, one sub-stream per randomized key
                   (:mod:`learning.randomize`); drawn before the world exists, so neither
                   the world nor the policy shifts them
=================  =========================================================================

Two policies run on one seed therefore face the same sequence of objects in every slot (the
same positions, weights and priorities) and the same noise; only *when* an object appears
depends on the policy (when the previous object of its slot is finished).
"""

from __future__ import annotations

import numpy as np

__all__ = ["STREAMS", "EpisodeStreams", "seed_from"]

#: the spawn key of each stream (part of the project's reproducibility contract: never
#: renumber; add new streams at the end)
STREAMS: dict[str, int] = {
    "placement": 0,
    "noise": 1,
    "waypoints": 2,
    "task": 3,
    "policy": 4,
    "randomize": 5,
}

_MAX_SEED = 2**63


def seed_from(rng: np.random.Generator) -> int:
    """An episode seed drawn from ``rng`` (for a world built from a generator, not a seed)."""
    return int(rng.integers(_MAX_SEED))


class EpisodeStreams:
    """The named random streams of one episode seed (see the module docstring).

    >>> s = EpisodeStreams(3)
    >>> float(s.task(0, 0).random()) == float(EpisodeStreams(3).task(0, 0).random())
    True
    >>> float(s.task(0, 1).random()) == float(s.task(1, 0).random())
    False
    """

    def __init__(self, seed: int):
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"episode seed {seed!r}: a non-negative integer is allowed")
        self.seed = int(seed)

    def _generator(self, *key: int) -> np.random.Generator:
        return np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=key))

    def placement(self) -> np.random.Generator:
        """The robots' starting positions."""
        return self._generator(STREAMS["placement"])

    def noise(self) -> np.random.Generator:
        """The motor noise, renewed on a fixed period."""
        return self._generator(STREAMS["noise"])

    def waypoints(self) -> np.random.Generator:
        """The exploration waypoints."""
        return self._generator(STREAMS["waypoints"])

    def task(self, slot: int, index: int) -> np.random.Generator:
        """The ``index``-th object of task slot ``slot``."""
        return self._generator(STREAMS["task"], int(slot), int(index))

    def policy(self, *key: int) -> np.random.Generator:
        """A policy's own randomness (``key``: e.g. the policy's ``seed`` parameter)."""
        return self._generator(STREAMS["policy"], *(int(k) for k in key))

    def randomize(self, *key: int) -> np.random.Generator:
        """The scenario values of a randomized training episode (``key``: the randomized
        key's id, :func:`learning.randomize.key_id`)."""
        return self._generator(STREAMS["randomize"], *(int(k) for k in key))
