"""Item 2: PettingZoo-API steps/s of ``mrta_env.parallel_env`` in tick mode, against MPE2's
``simple_spread_v4.parallel_env(N=3)`` (``simple_spread_v3`` before mpe2 1.2), in interleaved
rounds."""

from __future__ import annotations

import importlib
import time
from typing import Any

import numpy as np

from mrta.bench.common import fmt, progress_bar, split, yes

__all__ = ["KEY", "TITLE", "API_TARGET", "MPE_MODULES", "run", "bench_api", "report_rows"]

KEY = "api"
TITLE = "PettingZoo API vs MPE2"
#: ours / MPE2 steps-per-second target of item 2
API_TARGET = 3.0


class _OursStepper:
    """``mrta_env.parallel_env("deadline")`` in tick mode, stepped with random valid actions.

    The uniform numbers are drawn up front (``steps`` x n, seeded); at each step robot
    ``i``'s number ``u`` picks action ``valid[floor(u * len(valid))]`` among the values its
    last ``action_mask`` marks valid (keep, release and every open known task). The clock
    runs only while the env steps or resets: drawing and mapping are not timed, as MPE2's
    sampling is not."""

    def __init__(self, steps: int, seed: int = 0):
        import mrta_env

        self.env = mrta_env.parallel_env("deadline", **{"env.step_mode": "tick"})
        self.uniform = np.random.default_rng(seed).random((steps, self.env.n))
        self.ptr = 0
        self.seed = seed
        self.resets = 0
        self.moves = 0  # actions other than keep
        self._reset()

    def _reset(self) -> None:
        self.obs, _ = self.env.reset(seed=self.seed + self.resets)
        self.resets += 1

    def _actions(self) -> dict[str, int]:
        """This step's random valid actions, from the masks of the last observations."""
        u = self.uniform[self.ptr % len(self.uniform)]
        self.ptr += 1
        out = {}
        for j, (agent, o) in enumerate(self.obs.items()):
            valid = np.flatnonzero(o["action_mask"])
            out[agent] = int(valid[int(u[j] * len(valid))])
        self.moves += sum(1 for a in out.values() if a)
        return out

    def run(self, steps: int) -> float:
        """Step ``steps`` times; returns the seconds the env spent stepping (resets
        included)."""
        env, clock = self.env, time.perf_counter
        spent = 0.0
        for _ in range(steps):
            actions = self._actions()
            t0 = clock()
            self.obs = env.step(actions)[0]
            if not env.agents:
                self._reset()
            spent += clock() - t0
        return spent


#: MPE2's simple_spread, newest name first (mpe2 1.2 renamed v3 to v4)
MPE_MODULES: tuple[str, ...] = ("mpe2.simple_spread_v4", "mpe2.simple_spread_v3")


def _simple_spread() -> Any:
    """MPE2's simple_spread module under whichever name the installed mpe2 uses."""
    errors = []
    for name in MPE_MODULES:
        try:
            return importlib.import_module(name)
        except ImportError as exc:
            errors.append(f"{name}: {exc}")
    raise ImportError("; ".join(errors))


class _MPEStepper:
    """MPE2 ``simple_spread_v4.parallel_env(N=3)`` (or ``_v3``) stepped with random valid
    actions drawn up front from its seeded action spaces (sampling is outside the timed loop)."""

    def __init__(self, steps: int, seed: int = 0):
        module = _simple_spread()
        self.name = module.__name__.split(".")[-1]
        self.env = module.parallel_env(N=3)
        self.env.reset(seed=seed)
        spaces = {a: self.env.action_space(a) for a in self.env.possible_agents}
        for j, space in enumerate(spaces.values()):
            space.seed(seed + j)
        self.actions = [{a: s.sample() for a, s in spaces.items()} for _ in range(steps)]
        self.ptr = 0
        self.resets = 0
        self.max_cycles = int(getattr(self.env.unwrapped, "max_cycles", 0)) or None

    def run(self, steps: int) -> float:
        """Step ``steps`` times; returns the seconds it took (resets included)."""
        env, actions = self.env, self.actions
        t0 = time.perf_counter()
        for _ in range(steps):
            env.step(actions[self.ptr % len(actions)])
            self.ptr += 1
            if not env.agents:
                env.reset()
                self.resets += 1
        return time.perf_counter() - t0


def _measure_api(
    steps: int = 5000, rounds: int = 10, warmup: int = 200, progress: bool = False
) -> dict[str, Any]:
    """Steps/s of our ParallelEnv and of MPE2's simple_spread, in interleaved rounds (ours,
    then MPE2, ``rounds`` times) so that load from other processes hits both alike."""
    ours = _OursStepper(steps + warmup)
    ours.run(warmup)
    try:
        mpe: _MPEStepper | None = _MPEStepper(steps + warmup)
    except ImportError as exc:
        mpe, missing = None, f"mpe2 is not installed ({exc}); the ratio is skipped"
    else:
        missing = None
        mpe.run(warmup)
    t_ours = t_mpe = 0.0
    ratios = []
    chunks = split(steps, rounds)
    for chunk in progress_bar(chunks, progress, "PettingZoo API vs MPE2"):
        a = ours.run(chunk)
        t_ours += a
        if mpe is not None:
            b = mpe.run(chunk)
            t_mpe += b
            ratios.append(b / a)
    done = sum(chunks)
    out: dict[str, Any] = {
        "ours": "mrta_env.parallel_env('deadline', env.step_mode='tick'), 10 robots, random "
        "valid actions (uniform numbers drawn up front, mapped to the action mask untimed)",
        "reference": f"mpe2 {mpe.name if mpe else 'simple_spread'}.parallel_env(N=3), random "
        "actions sampled up front",
        "mpe_module": mpe.name if mpe else None,
        "steps": done,
        "rounds": len(chunks),
        "ours_steps_per_s": done / t_ours,
        "ours_resets": ours.resets - 1,
        "ours_moves_per_step": ours.moves / (ours.ptr or 1),
        "target": API_TARGET,
    }
    if mpe is None:
        out.update(mpe_steps_per_s=None, ratio=None, meets_target=None, note=missing)
        return out
    ratio = t_mpe / t_ours
    out.update(
        mpe_steps_per_s=done / t_mpe,
        mpe_resets=mpe.resets,
        mpe_max_cycles=mpe.max_cycles,
        ratio=ratio,
        ratio_min=min(ratios),
        ratio_max=max(ratios),
        meets_target=bool(ratio >= API_TARGET),
    )
    return out


def bench_api(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Item 2."""
    steps, rounds = (1000, 4) if quick else (5000, 10)
    return _measure_api(steps=steps, rounds=rounds, progress=progress)


run = bench_api


def report_rows(result: dict[str, Any], quick: bool) -> list[str]:
    """The report's row of this item."""
    rows = []
    api = result
    if api:
        ref = (
            f"MPE2 {api.get('mpe_module') or 'simple_spread'} N=3 {fmt(api['mpe_steps_per_s'])}"
            if api.get("mpe_steps_per_s") is not None
            else "MPE2 not installed"
        )
        ratio = (
            "—"
            if api.get("ratio") is None
            else (f"{api['ratio']:.2f} (rounds {api['ratio_min']:.2f}–{api['ratio_max']:.2f})")
        )
        rows.append(
            f"| PettingZoo steps/s, tick mode, 10 robots | {fmt(api['ours_steps_per_s'])} | "
            f"{ref} | {ratio} | ≥ {api['target']:g} | {yes(api['meets_target'])} |"
        )
    return rows
