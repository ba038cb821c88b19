"""Speed benchmarks (``mrta bench``), each against a reference measured in the same run.

Three figures, described in ``docs/benchmarks.md``:

1. **World ticks/s** in event mode on the ``deadline`` preset at 10, 50 and 200 robots, against
   the *physics floor*: the time the same run spent inside pymunk's ``space.step`` for the same
   bodies (``World.physics_timer``). The ratio world/floor is the share of a tick that is
   physics; 1.0 would mean the kernel, the event loop and the allocation cost nothing.
2. **PettingZoo-API steps/s** of ``mrta_env.parallel_env`` in tick mode, against MPE2's
   ``simple_spread_v4.parallel_env(N=3)`` (``simple_spread_v3`` before mpe2 1.2), in
   interleaved rounds.
3. **Wall time of paper 1's §6 workload**: 24 episodes (deadline 900 / 1200 / 1500 x 2
   policies x 4 seeds) of 35000 ticks through the env API in event mode, on 2 worker processes.
4. **Bertsekas' auction** against scipy's ``linear_sum_assignment`` on a 1000 x 1000 matrix.
5. **PPO training env steps/s** (``learning.throughput``) in task mode (MaskablePPO) and bid
   mode (PPO) on the ``deadline`` preset, against the same env stepped with random actions in
   the same run; skipped when the ``train`` extra (torch, stable-baselines3) is missing.

>>> from mrta.bench import run_benchmarks, format_report
>>> print(format_report(run_benchmarks(quick=True)))  # doctest: +SKIP

Every item returns a dict with its figures, ``target`` and ``meets_target`` (``None`` only when
the target was not judged: the reference is missing, or a quick run did not run the workload
the target is stated for). A target not judged is never counted as met: ``skipped`` lists
them, and ``meets_all_targets`` is ``True`` only when every target was judged and met.
"""

from __future__ import annotations

import datetime as _dt
import importlib
import math
import os
import platform
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from typing import Any

import numpy as np

__all__ = [
    "run_benchmarks",
    "format_report",
    "machine_info",
    "WORLD_TARGETS",
    "API_TARGET",
    "WORKLOAD_TARGET_S",
    "TRAINING_TARGET",
    "MPE_MODULES",
    "overall",
]

#: world/floor ratio targets by robot count (no target is set for the other counts)
WORLD_TARGETS: dict[int, float] = {10: 0.5, 200: 0.7}
#: robot counts of item 1
WORLD_ROBOTS: tuple[int, ...] = (10, 50, 200)
#: ours / MPE2 steps-per-second target of item 2
API_TARGET = 3.0
#: wall-time target (s) of the full item-3 workload
WORKLOAD_TARGET_S = 60.0
#: the item-3 grid (paper 1 §6)
WORKLOAD_DEADLINES: tuple[int, ...] = (900, 1200, 1500)
#: paper 1 §6: the leader auction without and with the interference term
WORKLOAD_POLICIES: tuple[str, ...] = ("none", "polynomial")
AUCTION_N = 1000
AUCTION_TARGET = 20.0
#: PPO training env steps/s over the raw env's, item 5
TRAINING_TARGET = 0.5
#: agent steps trained per mode in item 5 (10 rollouts of 256 steps x 10 robots), and quick
TRAINING_TIMESTEPS = 25_600
TRAINING_TIMESTEPS_QUICK = 2_560
WORKLOAD_SEEDS: tuple[int, ...] = (0, 1, 2, 3)
WORKLOAD_TICKS = 35000
WORKLOAD_WORKERS = 2


# ---------------------------------------------------------------------------------- helpers


def _progress(
    iterable: Iterable[Any], enabled: bool, desc: str, total: int | None = None
) -> Iterator[Any]:
    """``iterable`` wrapped in a tqdm bar on stderr when ``enabled`` (and tqdm is there)."""
    if enabled:
        try:
            from tqdm.auto import tqdm
        except ImportError:  # pragma: no cover - tqdm is a dependency
            pass
        else:
            yield from tqdm(iterable, desc=desc, total=total, leave=False, file=sys.stderr)
            return
    yield from iterable


def _split(total: int, rounds: int) -> list[int]:
    """``total`` split into ``rounds`` near-equal positive parts (fewer if total is small)."""
    rounds = max(1, min(rounds, total))
    base, extra = divmod(total, rounds)
    return [base + (1 if r < extra else 0) for r in range(rounds)]


def _version(module: str) -> str | None:
    try:
        mod = importlib.import_module(module)
    except ImportError:
        return None
    return str(getattr(mod, "__version__", getattr(mod, "version", "unknown")))


def _cpu_model() -> str:
    """The CPU model name from ``/proc/cpuinfo`` (Linux), else ``platform.processor()``."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_info() -> dict[str, Any]:
    """Where the benchmark ran: CPU, cores, OS, Python and the versions that matter."""
    uname = platform.uname()
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except (AttributeError, OSError):
        load = None
    return {
        "cpu_model": _cpu_model(),
        "processor": platform.processor(),
        "machine": uname.machine,
        "system": f"{uname.system} {uname.release}",
        "uname": " ".join(str(x) for x in uname),
        "cpu_count": os.cpu_count(),
        "usable_cores": usable,
        "load_average": load,
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "numpy": _version("numpy"),
        "pymunk": _version("pymunk"),
        "numba": _version("numba"),
        "pettingzoo": _version("pettingzoo"),
        "mpe2": _version("mpe2"),
    }


# ------------------------------------------------------------------ 1. world vs physics floor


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


def _measure_world(
    n_robots: int, ticks: int = 5000, warmup: int = 200, rounds: int = 10, seed: int = 0
) -> dict[str, Any]:
    """Event-mode ticks/s of one ``deadline`` world with ``n_robots`` robots, against the time
    the same ticks spent in pymunk's ``space.step``.

    The world runs ``warmup`` ticks first (numba compile or cache load, caches warm), then
    ``ticks`` timed ticks in ``rounds`` chunks. The world's time is the wall time of the whole
    event loop (``world.run`` until an event, then the allocation driver); the floor is
    ``world.physics_ns`` accumulated over the same ticks."""
    from mrta_env.config import load_scenario
    from mrta_env.world import World

    cfg = load_scenario("deadline", {"robots.0.count": n_robots, "world.ticks": 10**9})
    world = World(cfg, np.random.default_rng(seed))
    while world.tick < warmup:
        world.run(warmup - world.tick, stop_on_event=True)
        _allocate_nearest(world)
    world.physics_timer = time.perf_counter_ns
    world.physics_ns = 0
    clock = time.perf_counter_ns
    per_round: list[tuple[int, int, int]] = []  # (ticks, wall ns, physics ns)
    events = 0
    alloc_ns = 0
    for chunk in _split(ticks, rounds):
        start_tick, start_phys = world.tick, world.physics_ns
        end = start_tick + chunk
        t0 = clock()
        while world.tick < end:
            world.run(end - world.tick, stop_on_event=True)
            t1 = clock()
            _allocate_nearest(world)
            alloc_ns += clock() - t1
            events += 1
        wall = clock() - t0
        per_round.append((world.tick - start_tick, wall, world.physics_ns - start_phys))
    done = sum(r[0] for r in per_round)
    wall_ns = sum(r[1] for r in per_round)
    phys_ns = sum(r[2] for r in per_round)
    ratios = [r[2] / r[1] for r in per_round if r[1] > 0]
    ratio = phys_ns / wall_ns
    target = WORLD_TARGETS.get(n_robots)
    return {
        "n_robots": n_robots,
        "ticks": done,
        "warmup_ticks": warmup,
        "rounds": len(per_round),
        "events": events,
        "substeps": cfg.world.substeps,
        "world_s": wall_ns / 1e9,
        "physics_s": phys_ns / 1e9,
        "allocation_s": alloc_ns / 1e9,
        "world_ticks_per_s": done / (wall_ns / 1e9),
        "floor_ticks_per_s": done / (phys_ns / 1e9),
        "ratio": ratio,
        "ratio_min": min(ratios),
        "ratio_max": max(ratios),
        "us_per_tick_outside_physics": (wall_ns - phys_ns) / done / 1e3,
        "target": target,
        "meets_target": None if target is None else bool(ratio >= target),
    }


def bench_world(
    quick: bool = False, progress: bool = True, robots: Sequence[int] = WORLD_ROBOTS
) -> dict[str, Any]:
    """Item 1 at every robot count in ``robots``."""
    ticks, rounds = (1000, 4) if quick else (5000, 10)
    runs = [
        _measure_world(n, ticks=ticks, rounds=rounds)
        for n in _progress(robots, progress, "world vs physics floor")
    ]
    judged = [r["meets_target"] for r in runs if r["meets_target"] is not None]
    return {
        "scenario": "deadline",
        "step_mode": "event",
        "driver": "nearest servable task for every robot needing a decision",
        "runs": runs,
        "target": {str(k): v for k, v in WORLD_TARGETS.items()},
        "meets_target": bool(all(judged)) if judged else None,
    }


# ------------------------------------------------------------------ 2. PettingZoo API vs MPE2


class _OursStepper:
    """``mrta_env.parallel_env("deadline")`` in tick mode, stepped with all-keep actions after
    one ``greedy_nearest`` assignment at every reset."""

    def __init__(self, seed: int = 0):
        import baselines
        import mrta_env

        self.env = mrta_env.parallel_env("deadline", **{"env.step_mode": "tick"})
        self.policy = baselines.make("greedy_nearest")
        self.keep = {a: 0 for a in self.env.possible_agents}
        self.seed = seed
        self.resets = 0
        self._reset()

    def _reset(self) -> None:
        self.env.reset(seed=self.seed + self.resets)
        self.policy.reset(self.env)
        self.env.step(self.policy.act(self.env))
        self.resets += 1

    def run(self, steps: int) -> float:
        """Step ``steps`` times; returns the seconds it took (resets included)."""
        env, keep = self.env, self.keep
        t0 = time.perf_counter()
        for _ in range(steps):
            env.step(keep)
            if not env.agents:
                self._reset()
        return time.perf_counter() - t0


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
    ours = _OursStepper()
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
    chunks = _split(steps, rounds)
    for chunk in _progress(chunks, progress, "PettingZoo API vs MPE2"):
        a = ours.run(chunk)
        t_ours += a
        if mpe is not None:
            b = mpe.run(chunk)
            t_mpe += b
            ratios.append(b / a)
    done = sum(chunks)
    out: dict[str, Any] = {
        "ours": "mrta_env.parallel_env('deadline', env.step_mode='tick'), 10 robots, all-keep actions",
        "reference": f"mpe2 {mpe.name if mpe else 'simple_spread'}.parallel_env(N=3), random "
        "actions sampled up front",
        "mpe_module": mpe.name if mpe else None,
        "steps": done,
        "rounds": len(chunks),
        "ours_steps_per_s": done / t_ours,
        "ours_resets": ours.resets - 1,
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


# ------------------------------------------------------------------ 3. paper-1 §6 workload

_WORKER_ENVS: dict[tuple[int, int], Any] = {}


def _run_episode(deadline: int, policy: str, seed: int, ticks: int) -> dict[str, Any]:
    """One event-mode episode of ``deadline`` through the env API
    (:func:`baselines.rollout.run_episode`). Envs are built once per (deadline, ticks) in each
    worker process."""
    import baselines
    import mrta_env
    from baselines.rollout import run_episode

    t0 = time.perf_counter()
    key = (deadline, ticks)
    env = _WORKER_ENVS.get(key)
    if env is None:
        env = mrta_env.parallel_env(
            "deadline", **{"tasks.deadline": deadline, "world.ticks": ticks}
        )
        _WORKER_ENVS[key] = env
    calls = [0]

    def count(_env: Any) -> None:
        calls[0] += 1

    pol = baselines.make("guerrero_oliver", interference=policy)
    m = run_episode(env, pol, seed, on_step=count)
    return {
        "deadline": deadline,
        "policy": policy,
        "seed": seed,
        "ticks": int(env.unwrapped.world.tick),
        "steps": calls[0] - 1,  # on_step also runs once after the reset
        "seconds": time.perf_counter() - t0,
        "pid": os.getpid(),
        "tasks_finished": _finite(m.get("tasks_finished")),
        "deadline_met_rate": _finite(m.get("deadline_met_rate")),
    }


def _finite(x: float | None) -> float | None:
    """``x``, or ``None`` for a missing or non-finite metric (keeps ``--json`` strict JSON)."""
    return None if x is None or not math.isfinite(x) else float(x)


def _workload_grid(quick: bool) -> tuple[list[tuple[int, str, int]], int]:
    """The episodes (deadline, policy, seed) and their length in ticks."""
    grid = [
        (d, p, s) for d in WORKLOAD_DEADLINES for p in WORKLOAD_POLICIES for s in WORKLOAD_SEEDS
    ]
    if quick:
        grid = [
            (d, p, 0)
            for d in (WORKLOAD_DEADLINES[0], WORKLOAD_DEADLINES[-1])
            for p in WORKLOAD_POLICIES
        ]
        return grid, 5000
    return grid, WORKLOAD_TICKS


def _measure_workload(
    episodes: Sequence[tuple[int, str, int]],
    ticks: int,
    workers: int = WORKLOAD_WORKERS,
    progress: bool = False,
) -> dict[str, Any]:
    """Wall time of ``episodes`` of ``ticks`` ticks on a pool of ``workers`` processes, from
    starting the pool to the last result (process start-up and imports included)."""
    from mrta_env.workers import START_METHOD, run_all

    t0 = time.perf_counter()
    jobs = [(d, p, s, ticks) for d, p, s in episodes]
    results = run_all(_run_episode, jobs, workers, progress=progress, desc="paper-1 §6 workload")
    wall = time.perf_counter() - t0
    results.sort(key=lambda r: (r["deadline"], r["policy"], r["seed"]))
    total_ticks = sum(r["ticks"] for r in results)
    busy = sum(r["seconds"] for r in results)
    return {
        "episodes": len(results),
        "ticks_per_episode": ticks,
        "total_ticks": total_ticks,
        "workers": workers,
        "start_method": START_METHOD,
        "wall_s": wall,
        "episode_s_sum": busy,
        "episode_s_mean": busy / len(results),
        "ticks_per_s": total_ticks / wall,
        "runs": results,
    }


def bench_workload(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Item 3: the full workload (24 x 35000 ticks), or 4 x 5000 ticks with ``quick``."""
    episodes, ticks = _workload_grid(quick)
    out = _measure_workload(episodes, ticks, WORKLOAD_WORKERS, progress)
    full = not quick
    out.update(
        deadlines=sorted({d for d, _, _ in episodes}),
        policies=sorted({p for _, p, _ in episodes}),
        seeds=sorted({s for _, _, s in episodes}),
        step_mode="event",
        full_workload=full,
        target=WORKLOAD_TARGET_S,
        meets_target=bool(out["wall_s"] <= WORKLOAD_TARGET_S) if full else None,
    )
    if not full:
        out["note"] = "quick run: a reduced workload, the target is stated for the full one"
    return out


# ------------------------------------------------------------------ entry points


def bench_assignment(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Bertsekas' auction (:func:`baselines.assignment.auction`) against scipy's
    ``linear_sum_assignment`` on an n x n random integer matrix (n = 1000; 200 with quick)."""
    from baselines.assignment import bench_auction

    n = 200 if quick else AUCTION_N
    r = bench_auction(n=n, seed=0, repeat=3)
    note = (
        {"note": f"quick run: n = {n}, the target is stated for n = {AUCTION_N}"} if quick else {}
    )
    return {
        **r,
        **note,
        "target": AUCTION_TARGET,
        "meets_target": (bool(r["ratio"] <= AUCTION_TARGET) and r["same_cost"])
        if not quick
        else None,
    }


def bench_training(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """PPO training env steps/s against the raw env's (:func:`learning.throughput.measure`),
    task mode with MaskablePPO and bid mode with PPO, on the ``deadline`` preset; the target
    holds for both modes. Skipped (``meets_target`` None) without the ``train`` extra."""
    try:
        from learning.throughput import measure
    except ImportError as exc:  # torch / stable-baselines3 / sb3-contrib not installed
        return {"runs": [], "target": TRAINING_TARGET, "meets_target": None,
                "note": f"the train extra is not installed ({exc.name})"}  # fmt: skip
    timesteps = TRAINING_TIMESTEPS_QUICK if quick else TRAINING_TIMESTEPS
    raw_steps = 200 if quick else 1000
    runs = []
    # untimed: the process's first training pays one-off costs (torch's first forward and
    # backward, lazy imports) that the mode measured first would otherwise carry alone
    for mode in ("task", "bid"):
        measure("deadline", mode, timesteps=TRAINING_TIMESTEPS_QUICK, raw_steps=10,
                hyperparams={"n_steps": 256})  # fmt: skip
    for mode in _progress(("task", "bid"), progress, "training", 2):
        r = measure("deadline", mode, timesteps=timesteps, raw_steps=raw_steps,
                    hyperparams={"n_steps": 256})  # fmt: skip
        runs.append(
            {**r, "timesteps": timesteps, "meets_target": bool(r["ratio"] >= TRAINING_TARGET)}
        )
    out: dict[str, Any] = {
        "runs": runs,
        "target": TRAINING_TARGET,
        "meets_target": None if quick else all(r["meets_target"] for r in runs),
    }
    if quick:
        out["note"] = (
            f"quick run: {timesteps} agent steps, the target is stated for {TRAINING_TIMESTEPS}"
        )
    return out


def run_benchmarks(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Run the three benchmarks on this machine and return their figures.

    Parameters
    ----------
    quick
        Small sizes (1000 timed ticks / steps, 4 episodes of 5000 ticks): a smoke run whose
        figures are noisier and whose workload is not the one its target is stated for.
    progress
        Show tqdm progress bars on stderr.

    Returns
    -------
    dict
        ``machine``, ``world``, ``api``, ``workload`` (each with ``target`` and
        ``meets_target``), ``meets_all_targets``, ``quick``, ``started`` and ``seconds``.
    """
    started = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    t0 = time.perf_counter()
    machine = machine_info()
    steps = [
        ("world", bench_world),
        ("api", bench_api),
        ("workload", bench_workload),
        ("assignment", bench_assignment),
        ("training", bench_training),
    ]
    results: dict[str, Any] = {"quick": quick, "started": started, "machine": machine}
    for name, fn in steps:
        results[name] = fn(quick=quick, progress=progress)
    results["meets_all_targets"], results["skipped"] = overall([k for k, _ in steps], results)
    results["seconds"] = time.perf_counter() - t0
    return results


def overall(names: Sequence[str], results: dict[str, Any]) -> tuple[bool | None, dict[str, str]]:
    """``(meets_all_targets, skipped)`` over the items ``names`` of ``results``: ``skipped``
    maps each item whose target was not judged to why; a skipped target is never met, so the
    verdict is ``False`` if a judged target was missed, ``None`` if some were skipped, else
    ``True``."""
    judged = [results[k]["meets_target"] for k in names if results[k]["meets_target"] is not None]
    skipped = {
        k: str(results[k].get("note") or "not judged")
        for k in names
        if results[k]["meets_target"] is None
    }
    if not all(judged):
        return False, skipped
    return (None if skipped else True), skipped


#: how the report names each item
ITEM_NAMES = {
    "world": "world vs physics floor",
    "api": "PettingZoo API vs MPE2",
    "workload": "paper-1 §6 workload",
    "assignment": "Bertsekas auction vs scipy",
    "training": "PPO training vs raw env",
}


def _fmt(x: float | None, digits: int = 0) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:,.{digits}f}"


def _yes(flag: bool | None) -> str:
    return "n/a" if flag is None else ("yes" if flag else "**no**")


def format_report(results: dict[str, Any]) -> str:
    """A markdown report of :func:`run_benchmarks`' results: one table, then the machine."""
    rows = [
        "| benchmark | ours | reference (same run) | ratio / value | target | met |",
        "|---|---|---|---|---|---|",
    ]
    world = results.get("world")
    if world:
        for r in world["runs"]:
            target = "—" if r["target"] is None else f"≥ {r['target']:g}"
            rows.append(
                f"| world ticks/s, event mode, {r['n_robots']} robots | "
                f"{_fmt(r['world_ticks_per_s'])} | physics floor {_fmt(r['floor_ticks_per_s'])} | "
                f"{r['ratio']:.2f} (rounds {r['ratio_min']:.2f}–{r['ratio_max']:.2f}) | "
                f"{target} | {_yes(r['meets_target'])} |"
            )
    api = results.get("api")
    if api:
        ref = (
            f"MPE2 {api.get('mpe_module') or 'simple_spread'} N=3 {_fmt(api['mpe_steps_per_s'])}"
            if api.get("mpe_steps_per_s") is not None
            else "MPE2 not installed"
        )
        ratio = (
            "—"
            if api.get("ratio") is None
            else (f"{api['ratio']:.2f} (rounds {api['ratio_min']:.2f}–{api['ratio_max']:.2f})")
        )
        rows.append(
            f"| PettingZoo steps/s, tick mode, 10 robots | {_fmt(api['ours_steps_per_s'])} | "
            f"{ref} | {ratio} | ≥ {api['target']:g} | {_yes(api['meets_target'])} |"
        )
    wl = results.get("workload")
    if wl:
        what = (
            f"{wl['episodes']} episodes × {wl['ticks_per_episode']} ticks, "
            f"{wl['workers']} processes"
        )
        rows.append(
            f"| paper-1 §6 workload wall time | {what} | — | {wl['wall_s']:.1f} s | "
            f"≤ {wl['target']:g} s{'' if wl['full_workload'] else ' for the full run'} | "
            f"{_yes(wl['meets_target'])} |"
        )
    asg = results.get("assignment")
    if asg:
        rows.append(
            f"| Bertsekas auction, {asg['n']} x {asg['n']} integer costs | {asg['auction_s']:.3f} s | "
            f"scipy linear_sum_assignment {asg['scipy_s']:.3f} s | {asg['ratio']:.1f} x "
            f"(same optimum: {'yes' if asg['same_cost'] else 'no'}) | ≤ {asg['target']:g} x | "
            f"{_yes(asg['meets_target'])} |"
        )
    tr = results.get("training")
    for r in (tr or {}).get("runs", []):
        rows.append(
            f"| PPO training env steps/s, {r['mode']} mode ({r['algo']}), `deadline`, "
            f"{r['timesteps']:,} agent steps | {_fmt(r['ppo_env_steps_per_s'])} | raw env "
            f"{_fmt(r['raw_env_steps_per_s'])} | {r['ratio']:.2f} | ≥ {tr['target']:g} | "
            f"{_yes(r['meets_target'] if not results.get('quick') else None)} |"
        )
    out = ["## mrta bench" + (" (quick)" if results.get("quick") else ""), "", *rows, ""]
    if api and api.get("note"):
        out += [f"Note: {api['note']}.", ""]
    if wl and wl.get("note"):
        out += [f"Note: {wl['note']}.", ""]
    if tr and tr.get("note"):
        out += [f"Note: {tr['note']}.", ""]
    m = results.get("machine")
    if m:
        load = m.get("load_average")
        out.append(
            f"Machine: {m['cpu_model']} ({m['machine']}), {m['cpu_count']} logical cores "
            f"({m['usable_cores']} usable), {m['system']}; Python {m['python']}, numpy "
            f"{m['numpy']}, pymunk {m['pymunk']}, numba {m['numba']}, pettingzoo "
            f"{m['pettingzoo']}, mpe2 {m['mpe2'] or 'not installed'}"
            + (f"; load average at start {load[0]:.2f}" if load else "")
            + "."
        )
    if "meets_all_targets" in results:
        skipped = results.get("skipped") or {}
        if results["meets_all_targets"] is None:
            verdict = "not judged: some targets were skipped (below), none judged was missed"
        else:
            verdict = _yes(results["meets_all_targets"])
        out += ["", f"All targets met: {verdict}."]
        if skipped:
            out += [
                "",
                "Skipped targets (not counted as met): "
                + "; ".join(f"{ITEM_NAMES.get(k, k)} ({why})" for k, why in skipped.items())
                + ".",
            ]
    return "\n".join(out) + "\n"
