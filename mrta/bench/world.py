"""Item 1: world ticks/s in event mode on the ``deadline`` preset at 10, 50 and 200 robots,
against the physics floor (the time the same run spent in pymunk's ``space.step``), and the
same at constant density from 10 to 1000 robots (:func:`scale_overrides`): the world's cost
per robot-tick and its growth (P7), and where a tick's time goes."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from mrta.bench.common import fmt, progress_bar, split, yes

__all__ = [
    "KEY",
    "TITLE",
    "WORLD_TARGETS",
    "WORLD_ROBOTS",
    "SCALE_ROBOTS",
    "SCALE_TICKS",
    "SCALE_GROWTH_GOAL",
    "scale_overrides",
    "run",
    "bench_world",
    "report_rows",
    "report_notes",
]

KEY = "world"
TITLE = "world vs physics floor"
#: world/floor ratio targets by robot count (no target is set for the other counts)
WORLD_TARGETS: dict[int, float] = {10: 0.5, 200: 0.7}
#: robot counts of item 1
WORLD_ROBOTS: tuple[int, ...] = (10, 50, 200)
#: robot counts of the constant-density series (:func:`scale_overrides`)
SCALE_ROBOTS: tuple[int, ...] = (10, 100, 1000)
#: timed ticks of the constant-density series by robot count (a quick run: a fifth)
SCALE_TICKS: dict[int, int] = {10: 5000, 100: 2000, 1000: 1000}
#: P7's goal: the world's cost per robot-tick at the largest count over the smallest
SCALE_GROWTH_GOAL = 1.5


def scale_overrides(n_robots: int) -> dict[str, Any]:
    """The constant-density scenario at ``n_robots`` robots: the ``deadline`` preset's 10
    robots and 3 objects on 600 x 400 grown with the team, the arena's sides by
    sqrt(n / 10), the depot in its middle, objects spawned uniformly, 3 per 10 robots (at
    least one)."""
    scale = math.sqrt(n_robots / 10)
    w, h = 600 * scale, 400 * scale
    return {
        "robots.0.count": n_robots,
        "world.arena": [w, h],
        "world.depot.position": [w / 2, h / 2],
        "tasks.count": max(1, 3 * n_robots // 10),
        "tasks.spawn": {"mode": "uniform"},
    }


def _allocate_nearest(world: Any) -> int:
    """The item-1 driver: every robot that needs a decision (``world.take_decision_flags()``,
    which clears the flags) serves its nearest servable task (``world.can_serve()``); a robot
    with none is left as it is. Returns how many robots were assigned."""
    needs = np.flatnonzero(world.take_decision_flags())
    if needs.size == 0:
        return 0
    ok = world.can_serve()[needs]
    robots, tasks = world.positions[needs], world.task_positions
    dx = robots[:, 0][:, None] - tasks[None, :, 0]
    dy = robots[:, 1][:, None] - tasks[None, :, 1]
    d2 = np.where(ok, dx * dx + dy * dy, np.inf)
    best = np.argmin(d2, axis=1)
    has = ok.any(axis=1)
    for i, k in zip(needs[has].tolist(), best[has].tolist(), strict=True):
        world.assign(i, k)
    return int(has.sum())


class _WorldRun:
    """One ``deadline`` world with ``n_robots`` robots (``scale``: in the constant-density
    scenario of :func:`scale_overrides`) in event mode under the allocation driver, timed in
    chunks (:meth:`run`) against the time the same ticks spent in pymunk's ``space.step``.

    The world runs ``warmup`` ticks first (numba compile or cache load, caches warm). The
    world's time is the wall time of the whole event loop (``world.run`` until an event,
    then the allocation driver); the floor is ``world.physics_ns`` accumulated over the same
    ticks; with ``scale`` the world's other timers (:attr:`~mrta_env.world.World.parts_timer`)
    and the driver's time split the rest."""

    def __init__(self, n_robots: int, warmup: int = 200, seed: int = 0, scale: bool = False):
        from mrta_env.config import load_scenario
        from mrta_env.world import World

        self.n_robots, self.warmup, self.scale = n_robots, warmup, scale
        overrides = scale_overrides(n_robots) if scale else {"robots.0.count": n_robots}
        self.cfg = load_scenario("deadline", {**overrides, "world.ticks": 10**9})
        world = self.world = World(self.cfg, np.random.default_rng(seed))
        while world.tick < warmup:
            world.run(warmup - world.tick, stop_on_event=True)
            _allocate_nearest(world)
        world.physics_timer = time.perf_counter_ns
        if scale:  # where a tick's time goes (four clock reads a tick more)
            world.parts_timer = time.perf_counter_ns
        world.physics_ns = world.kernel_ns = world.rebuild_ns = world.events_ns = 0
        self.per_round: list[tuple[int, int, int]] = []  # (ticks, wall ns, physics ns)
        self.events = 0
        self.alloc_ns = 0

    def run(self, ticks: int) -> None:
        """One timed round of ``ticks`` ticks."""
        world, clock = self.world, time.perf_counter_ns
        start_tick, start_phys = world.tick, world.physics_ns
        end = start_tick + ticks
        t0 = clock()
        while world.tick < end:
            world.run(end - world.tick, stop_on_event=True)
            t1 = clock()
            _allocate_nearest(world)
            self.alloc_ns += clock() - t1
            self.events += 1
        wall = clock() - t0
        self.per_round.append((world.tick - start_tick, wall, world.physics_ns - start_phys))

    def result(self) -> dict[str, Any]:
        """The figures of the rounds run so far."""
        world, per_round, n_robots = self.world, self.per_round, self.n_robots
        done = sum(r[0] for r in per_round)
        wall_ns = sum(r[1] for r in per_round)
        phys_ns = sum(r[2] for r in per_round)
        ratios = [r[2] / r[1] for r in per_round if r[1] > 0]
        ratio = phys_ns / wall_ns
        target = None if self.scale else WORLD_TARGETS.get(n_robots)
        parts = {
            "physics": phys_ns,
            "kernel": world.kernel_ns,
            "events": world.events_ns,
            "driver": self.alloc_ns,
            "rebuild": world.rebuild_ns,
        }
        parts["other"] = wall_ns - sum(parts.values())
        return {
            "n_robots": n_robots,
            "scenario": "constant density" if self.scale else "deadline",
            "arena": [world.width, world.height],
            "objects": world.K,
            "ticks": done,
            "warmup_ticks": self.warmup,
            "rounds": len(per_round),
            "events": self.events,
            "substeps": self.cfg.world.substeps,
            "world_s": wall_ns / 1e9,
            "physics_s": phys_ns / 1e9,
            "allocation_s": self.alloc_ns / 1e9,
            "world_ticks_per_s": done / (wall_ns / 1e9),
            "floor_ticks_per_s": done / (phys_ns / 1e9),
            "ratio": ratio,
            "ratio_min": min(ratios),
            "ratio_max": max(ratios),
            "us_per_tick_outside_physics": (wall_ns - phys_ns) / done / 1e3,
            "us_per_robot_tick": wall_ns / done / n_robots / 1e3,
            "us_per_robot_tick_rounds": [r[1] / r[0] / n_robots / 1e3 for r in per_round],
            # where a tick's time goes (timed in the constant-density series only)
            "us_per_tick": {k: v / done / 1e3 for k, v in parts.items()} if self.scale else None,
            "target": target,
            "meets_target": None if target is None else bool(ratio >= target),
        }


def _measure_world(
    n_robots: int,
    ticks: int = 5000,
    warmup: int = 200,
    rounds: int = 10,
    seed: int = 0,
    scale: bool = False,
) -> dict[str, Any]:
    """Event-mode ticks/s of one world (:class:`_WorldRun`): ``ticks`` timed ticks in
    ``rounds`` chunks after ``warmup`` ticks."""
    run_ = _WorldRun(n_robots, warmup=warmup, seed=seed, scale=scale)
    for chunk in split(ticks, rounds):
        run_.run(chunk)
    return run_.result()


def _measure_scale(
    robots: Sequence[int], ticks: dict[int, int], rounds: int = 10, progress: bool = False
) -> list[dict[str, Any]]:
    """The constant-density worlds at every count of ``robots`` (``ticks[n]`` timed ticks
    each), in interleaved rounds (one chunk of each world, then the next), so that load from
    other processes hits every size alike."""
    runs = [_WorldRun(n, scale=True) for n in robots]
    chunks = {r.n_robots: split(ticks.get(r.n_robots, 1000), rounds) for r in runs}
    for j in progress_bar(range(rounds), progress, "world at constant density"):
        for r in runs:
            if j < len(chunks[r.n_robots]):
                r.run(chunks[r.n_robots][j])
    return [r.result() for r in runs]


def bench_world(
    quick: bool = False,
    progress: bool = True,
    robots: Sequence[int] = WORLD_ROBOTS,
    scale_robots: Sequence[int] = SCALE_ROBOTS,
) -> dict[str, Any]:
    """Item 1 at every robot count in ``robots`` on the preset, then at every count in
    ``scale_robots`` at constant density, with P7: the growth of the world's cost per
    robot-tick from the smallest count to the largest (judged on a full run only)."""
    ticks, rounds = (1000, 4) if quick else (5000, 10)
    preset = [
        _measure_world(n, ticks=ticks, rounds=rounds)
        for n in progress_bar(robots, progress, "world vs physics floor")
    ]
    scale_ticks = {n: SCALE_TICKS.get(n, 1000) // (5 if quick else 1) for n in scale_robots}
    series = _measure_scale(scale_robots, scale_ticks, rounds=rounds, progress=progress)
    judged = [r["meets_target"] for r in preset if r["meets_target"] is not None]
    scale: dict[str, Any] = {"runs": series, "goal": SCALE_GROWTH_GOAL, "growth": None}
    if len(series) >= 2:
        first, last = series[0], series[-1]
        growth = last["us_per_robot_tick"] / first["us_per_robot_tick"]
        per_round = [
            b / a
            for a, b in zip(
                first["us_per_robot_tick_rounds"], last["us_per_robot_tick_rounds"], strict=False
            )
        ]
        scale.update(
            growth=growth,
            growth_min=min(per_round),
            growth_max=max(per_round),
            from_robots=first["n_robots"],
            to_robots=last["n_robots"],
            meets_goal=None if quick else bool(growth <= SCALE_GROWTH_GOAL),
        )
        if not quick:
            judged.append(scale["meets_goal"])
    return {
        "scenario": "deadline",
        "step_mode": "event",
        "driver": "nearest servable task for every robot needing a decision",
        "runs": preset,
        "scale": scale,
        "target": {str(k): v for k, v in WORLD_TARGETS.items()},
        "scale_goal": SCALE_GROWTH_GOAL,
        "meets_target": bool(all(judged)) if judged else None,
    }


run = bench_world


def report_rows(result: dict[str, Any], quick: bool) -> list[str]:
    """The report's rows of this item: one per robot count, then the constant-density
    series and its growth."""
    rows = []
    world = result
    if not world:
        return rows
    for r in world["runs"]:
        target = "—" if r["target"] is None else f"≥ {r['target']:g}"
        rows.append(
            f"| world ticks/s, event mode, {r['n_robots']} robots | "
            f"{fmt(r['world_ticks_per_s'])} | physics floor {fmt(r['floor_ticks_per_s'])} | "
            f"{r['ratio']:.2f} (rounds {r['ratio_min']:.2f}–{r['ratio_max']:.2f}) | "
            f"{target} | {yes(r['meets_target'])} |"
        )
    scale = world.get("scale") or {}
    for r in scale.get("runs", []):
        w, h = r["arena"]
        rows.append(
            f"| world ticks/s, constant density, {r['n_robots']} robots ({w:.0f} x {h:.0f}, "
            f"{r['objects']} objects) | {fmt(r['world_ticks_per_s'])} | physics floor "
            f"{fmt(r['floor_ticks_per_s'])} | {r['ratio']:.2f} "
            f"(rounds {r['ratio_min']:.2f}–{r['ratio_max']:.2f}) | — | n/a |"
        )
    if scale.get("growth") is not None:
        first, last = scale["runs"][0], scale["runs"][-1]
        rows.append(
            f"| world µs per robot-tick, constant density, {first['n_robots']} → "
            f"{last['n_robots']} robots | {last['us_per_robot_tick']:.2f} | "
            f"{first['us_per_robot_tick']:.2f} at {first['n_robots']} robots | "
            f"growth {scale['growth']:.2f} x (rounds {scale['growth_min']:.2f}–"
            f"{scale['growth_max']:.2f}) | ≤ {scale['goal']:g} x | "
            f"{yes(scale.get('meets_goal'))} |"
        )
    return rows


def report_notes(result: dict[str, Any]) -> list[str]:
    """Where a tick's time goes, per run of the constant-density series."""
    runs = (result.get("scale") or {}).get("runs") or []
    if not runs:
        return []
    names = ["physics", "kernel", "events", "driver", "rebuild", "other"]
    out = [
        "Item 1, constant density: µs per tick (physics: `space.step`; kernel: the numba "
        "tick; events: finished tasks and shared knowledge; driver: the allocation driver; "
        "rebuild: the periodic space rebuild and checkpoint; other: the tick loop, batch "
        "I/O, noise):",
        "",
        "| robots | " + " | ".join(names) + " | total |",
        "|---:|" + "---:|" * (len(names) + 1),
    ]
    for r in runs:
        parts = r["us_per_tick"]
        total = sum(parts.values())
        out.append(
            f"| {r['n_robots']} | "
            + " | ".join(f"{parts[k]:,.1f} ({parts[k] / total:.0%})" for k in names)
            + f" | {total:,.1f} |"
        )
    return [*out, ""]
