"""Episodes for the learning tools: one episode loop and one process pool, shared by
:mod:`learning.tune`, :mod:`learning.intergroup` and :mod:`learning.planner`.

:func:`run_episode` plays one whole episode of a scenario with a registered policy and returns
``env.unwrapped.metrics()``; :func:`run_episodes` runs many of them in worker processes (spawn
context: every worker imports the packages itself, so a policy registered by a ``learning``
module is imported there through ``imports``).
"""

from __future__ import annotations

import importlib
import math
import multiprocessing
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["EpisodeJob", "run_episode", "run_episodes", "ci95", "on_time"]


@dataclass(frozen=True)
class EpisodeJob:
    """One episode: a scenario (preset, YAML path or mapping) with dotted overrides, a
    registered policy with its parameters, and a seed."""

    scenario: Any
    overrides: Mapping[str, Any]
    policy: str
    params: Mapping[str, Any]
    seed: int
    imports: tuple[str, ...] = field(default=())
    """Modules to import first (those that register ``policy``, e.g. ``learning.planner``)."""


def run_episode(job: EpisodeJob) -> dict[str, float]:
    """Play ``job`` to the end and return its metrics (floats, NaN = undefined)."""
    for mod in job.imports:
        importlib.import_module(mod)
    import baselines
    import mrta_env

    env = mrta_env.parallel_env(job.scenario, **dict(job.overrides))
    try:
        policy = baselines.make(job.policy, **dict(job.params))
        env.reset(seed=int(job.seed))
        policy.reset(env)
        while env.agents:
            env.step(policy.act(env))
        return {k: float(v) for k, v in env.unwrapped.metrics().items()}
    finally:
        env.close()


def run_episodes(jobs: Sequence[EpisodeJob], workers: int = 1) -> list[dict[str, float]]:
    """The metrics of every job, in order; ``workers > 1`` runs them in a process pool."""
    if workers <= 1 or len(jobs) <= 1:
        return [run_episode(j) for j in jobs]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(workers, len(jobs)), mp_context=ctx) as pool:
        return list(pool.map(run_episode, jobs))


def ci95(values: Sequence[float]) -> tuple[float, float]:
    """Mean and 95% confidence half-width (Student t) of the finite values; NaN when undefined."""
    from scipy import stats

    a = np.asarray([float(v) for v in values], dtype=float)
    a = a[np.isfinite(a)]
    if a.size == 0:
        return math.nan, math.nan
    if a.size == 1:
        return float(a[0]), math.nan
    sem = float(a.std(ddof=1)) / math.sqrt(a.size)
    return float(a.mean()), float(stats.t.ppf(0.975, a.size - 1) * sem)


def on_time(metrics: Mapping[str, float]) -> float:
    """Tasks finished on time: the lateness bins at or below 0 (paper 1 Fig. 5-6)."""
    return float(metrics["lateness_le_-0.1"] + metrics["lateness_-0.1_0.0"])
