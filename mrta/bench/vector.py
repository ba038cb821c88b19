"""Item 7: steps/s of ``mrta_env.vector_env(E=8)``, sync and async, against 8 single envs
stepped in a loop, in interleaved rounds of the same run.

All three step the ``deadline`` preset (10 robots) in tick mode with the same random valid
actions: uniform numbers drawn before the timing, each mapped at step time to one of the
robot's valid actions (the ``u``-th quantile of its mask), so that sampling is not timed and
every variant pays the same mapping. Copy ``e`` is seeded ``e`` in all three, so they run the
same episodes. The figure is *copy-steps/s* (E env steps per vector step).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from mrta.bench.common import fmt, progress_bar, split, yes

__all__ = ["KEY", "TITLE", "VECTOR_ENVS", "VECTOR_TARGET", "run", "bench_vector", "report_rows"]

KEY = "vector"
TITLE = "vector env vs a loop of single envs"
#: copies in every variant
VECTOR_ENVS = 8
#: sync vector_env / loop of single envs: the batched API costs (almost) nothing over the loop
VECTOR_TARGET = 0.9
SCENARIO = ("deadline", {"env.step_mode": "tick", "env.observation": "flat"})


def pick(masks: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The valid action at quantile ``u`` (in [0, 1)) of each mask row: ``masks`` ``(..., A)``
    bool, ``u`` ``masks.shape[:-1]``; returns integer actions of shape ``u.shape``."""
    counts = masks.sum(-1)
    k = np.minimum((u * counts).astype(np.int64), counts - 1)
    return np.argmax(np.cumsum(masks, -1) > k[..., None], axis=-1)


class _Loop:
    """E single parallel envs, stepped one after the other (reset when they end)."""

    def __init__(self, envs: int):
        import mrta_env

        name, overrides = SCENARIO
        self.envs = [mrta_env.parallel_env(name, **overrides) for _ in range(envs)]
        self.agents = self.envs[0].possible_agents
        self.infos = [env.reset(seed=e)[1] for e, env in enumerate(self.envs)]

    def run(self, u: np.ndarray) -> float:
        agents = self.agents
        t0 = time.perf_counter()
        for step in range(len(u)):
            for e, env in enumerate(self.envs):
                masks = np.stack([self.infos[e][a]["action_mask"] for a in agents]).astype(bool)
                acts = pick(masks, u[step, e])
                _, _, _, _, self.infos[e] = env.step(
                    {a: int(acts[j]) for j, a in enumerate(agents)}
                )
                if not env.agents:
                    self.infos[e] = env.reset()[1]
        return time.perf_counter() - t0

    def close(self) -> None:
        for env in self.envs:
            env.close()


class _Vector:
    """``mrta_env.vector_env`` with E copies in ``mode``."""

    def __init__(self, envs: int, mode: str):
        import mrta_env

        name, overrides = SCENARIO
        self.venv = mrta_env.vector_env(name, envs, mode, **overrides)
        self.venv.reset(seed=0)

    def run(self, u: np.ndarray) -> float:
        venv = self.venv
        t0 = time.perf_counter()
        for step in range(len(u)):
            venv.step(pick(venv.action_masks(), u[step]))
        return time.perf_counter() - t0

    def close(self) -> None:
        self.venv.close()


def _measure_vector(
    steps: int = 2000,
    rounds: int = 5,
    envs: int = VECTOR_ENVS,
    warmup: int = 20,
    progress: bool = False,
) -> dict[str, Any]:
    """Copy-steps/s of the loop, of ``vector_env`` sync and async, in interleaved rounds."""
    name, overrides = SCENARIO
    agents = len(_Loop(1).agents)
    rng = np.random.default_rng(0)
    u = rng.random((warmup + steps, envs, agents))  # drawn before any timing
    variants = {"loop": _Loop(envs), "sync": _Vector(envs, "sync"), "async": _Vector(envs, "async")}
    try:
        for v in variants.values():
            v.run(u[:warmup])
        seconds = dict.fromkeys(variants, 0.0)
        done = warmup
        for chunk in progress_bar(split(steps, rounds), progress, TITLE):
            for key, v in variants.items():
                seconds[key] += v.run(u[done : done + chunk])
            done += chunk
    finally:
        for v in variants.values():
            v.close()
    rate = {k: steps * envs / s for k, s in seconds.items()}
    ratio_sync = rate["sync"] / rate["loop"]
    return {
        "scenario": f"{name} {overrides}, {agents} robots",
        "envs": envs,
        "steps": steps,
        "rounds": min(rounds, steps),
        "loop_steps_per_s": rate["loop"],
        "sync_steps_per_s": rate["sync"],
        "async_steps_per_s": rate["async"],
        "ratio_sync": ratio_sync,
        "ratio_async": rate["async"] / rate["loop"],
        "target": VECTOR_TARGET,
        "meets_target": bool(ratio_sync >= VECTOR_TARGET),
    }


def bench_vector(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Item 7 (quick: 200 vector steps in 2 rounds, else 2000 in 5)."""
    steps, rounds = (200, 2) if quick else (2000, 5)
    return _measure_vector(steps=steps, rounds=rounds, progress=progress)


run = bench_vector


def report_rows(result: dict[str, Any], quick: bool) -> list[str]:
    """Two rows: sync and async against the loop."""
    loop = f"8 single envs in a loop {fmt(result['loop_steps_per_s'])}"
    return [
        f"| vector_env(E={result['envs']}) {mode}, copy-steps/s, tick mode | "
        f"{fmt(result[f'{mode}_steps_per_s'])} | {loop} | {result[f'ratio_{mode}']:.2f} | "
        + (
            f"≥ {result['target']:g} | {yes(result['meets_target'])} |"
            if mode == "sync"
            else "— | — |"
        )
        for mode in ("sync", "async")
    ]


def report_notes(result: dict[str, Any]) -> list[str]:
    """None."""
    return []
