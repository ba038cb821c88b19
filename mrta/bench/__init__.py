"""Speed benchmarks (``mrta bench``), each against a reference measured in the same run.

Three figures, described in ``docs/benchmarks.md``:

1. **World ticks/s** in event mode on the ``deadline`` preset at 10, 50 and 200 robots, against
   the *physics floor*: the time the same run spent inside pymunk's ``space.step`` for the same
   bodies (``World.physics_timer``). The ratio world/floor is the share of a tick that is
   physics; 1.0 would mean the kernel, the event loop and the allocation cost nothing. Then
   the same at constant density (:func:`mrta.bench.world.scale_overrides`) at 10, 100 and
   1000 robots: the world's cost per robot-tick, its growth (P7) and where a tick goes.
2. **PettingZoo-API steps/s** of ``mrta_env.parallel_env`` in tick mode with random valid
   actions, against MPE2's ``simple_spread_v4.parallel_env(N=3)`` (``simple_spread_v3``
   before mpe2 1.2), in interleaved rounds.
3. **Wall time of paper 1's §6 workload**: 24 episodes (deadline 900 / 1200 / 1500 x 2
   policies x 4 seeds) of 35000 ticks through the env API in event mode, on 2 worker processes.
4. **Bertsekas' auction** against scipy's ``linear_sum_assignment`` on a 1000 x 1000 matrix.
5. **PPO training env steps/s** (``learning.throughput``) in task mode (MaskablePPO) and bid
   mode (PPO) on the ``deadline`` preset, against the same env stepped with random actions in
   the same run; skipped when the ``train`` extra (torch, stable-baselines3) is missing.
6. **The spawn sampler's cost** per object (candidate draws, counted) at K = 3, 100 and 1000
   objects, at a reset and per respawn (:mod:`mrta.bench.spawn`).
7. **The vector env**: copy-steps/s of ``mrta_env.vector_env(E=8)``, sync and async, against 8
   single envs stepped in a loop, with the same random valid actions (:mod:`mrta.bench.vector`).
8. **Decision cost**, ``policy.act(env)``, of the coalition, CFSTP and consensus policies at
   500 / 1000 / 2000 / 5000 robots and 30 / 300 objects, with its growth against n log n
   (:mod:`mrta.bench.decisions`).
9. **The torchrl backend's frames/s**, collection with 1 and 2 MultiSync workers and 2 Ray
   workers, and MAPPO training, against the raw env (:mod:`mrta.bench.torchrl`); skipped
   without torchrl.

>>> from mrta.bench import run_benchmarks, format_report
>>> print(format_report(run_benchmarks(quick=True)))  # doctest: +SKIP

One module per item (:mod:`mrta.bench.world`, :mod:`~mrta.bench.api`,
:mod:`~mrta.bench.workload`, :mod:`~mrta.bench.assignment`, :mod:`~mrta.bench.training`), each
with its ``KEY`` (the item's entry in the results), ``TITLE``, ``run(quick, progress)`` and
``report_rows(result, quick)`` (and ``report_notes(result)`` where its notes are not the
default); :data:`ITEMS` lists them in order. An item is added as one module and one entry of
:data:`ITEMS`. What they share is in :mod:`mrta.bench.common`.

Every item returns a dict with its figures, ``target`` and ``meets_target`` (``None`` only when
the target was not judged: the reference is missing, or a quick run did not run the workload
the target is stated for). A target not judged is never counted as met: ``skipped`` lists
them, and ``meets_all_targets`` is ``True`` only when every target was judged and met.
"""

from __future__ import annotations

import datetime as _dt
import time
from collections.abc import Sequence
from types import ModuleType
from typing import Any

from mrta.bench import (
    api,
    assignment,
    decisions,
    spawn,
    torchrl,
    training,
    vector,
    workload,
    world,
)
from mrta.bench.api import API_TARGET, MPE_MODULES, _measure_api, _simple_spread, bench_api
from mrta.bench.assignment import AUCTION_N, AUCTION_TARGET, bench_assignment
from mrta.bench.common import machine_info
from mrta.bench.training import (
    TRAINING_TARGET,
    TRAINING_TIMESTEPS,
    TRAINING_TIMESTEPS_QUICK,
    bench_training,
)
from mrta.bench.workload import (
    WORKLOAD_DEADLINES,
    WORKLOAD_POLICIES,
    WORKLOAD_SEEDS,
    WORKLOAD_TARGET_S,
    WORKLOAD_TICKS,
    WORKLOAD_WORKERS,
    _measure_workload,
    _run_episode,
    _workload_grid,
    bench_workload,
)
from mrta.bench.world import WORLD_ROBOTS, WORLD_TARGETS, _measure_world, bench_world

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
    "ITEMS",
    "ITEM_NAMES",
    "bench_world",
    "bench_api",
    "bench_workload",
    "bench_assignment",
    "bench_training",
    "WORLD_ROBOTS",
    "WORKLOAD_DEADLINES",
    "WORKLOAD_POLICIES",
    "WORKLOAD_SEEDS",
    "WORKLOAD_TICKS",
    "WORKLOAD_WORKERS",
    "AUCTION_N",
    "AUCTION_TARGET",
    "TRAINING_TIMESTEPS",
    "TRAINING_TIMESTEPS_QUICK",
    # the helpers the tests and docs/benchmarks.md call on tiny sizes
    "_measure_world",
    "_measure_api",
    "_measure_workload",
    "_run_episode",
    "_workload_grid",
    "_simple_spread",
]

#: the bench items, in the order they run and are reported
ITEMS: tuple[ModuleType, ...] = (
    world,
    api,
    workload,
    assignment,
    training,
    spawn,
    vector,
    decisions,
    torchrl,
)
#: how the report names each item
ITEM_NAMES: dict[str, str] = {item.KEY: item.TITLE for item in ITEMS}


def run_benchmarks(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """Run every bench item (:data:`ITEMS`) on this machine and return their figures.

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
        ``machine``, one entry per item (``world``, ``api``, ``workload``, ``assignment``,
        ``training``; each with ``target`` and ``meets_target``), ``meets_all_targets``,
        ``skipped``, ``quick``, ``started`` and ``seconds``.
    """
    started = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    t0 = time.perf_counter()
    machine = machine_info()
    results: dict[str, Any] = {"quick": quick, "started": started, "machine": machine}
    for item in ITEMS:
        results[item.KEY] = item.run(quick=quick, progress=progress)
    keys = [item.KEY for item in ITEMS]
    results["meets_all_targets"], results["skipped"] = overall(keys, results)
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


def _notes(result: dict[str, Any]) -> list[str]:
    """An item's notes in the report: its ``note``, if any."""
    return [f"Note: {result['note']}.", ""] if result.get("note") else []


def format_report(results: dict[str, Any]) -> str:
    """A markdown report of :func:`run_benchmarks`' results: one table (each item's
    ``report_rows``), the items' notes, then the machine and the verdict."""
    from mrta.bench.common import yes

    rows = [
        "| benchmark | ours | reference (same run) | ratio / value | target | met |",
        "|---|---|---|---|---|---|",
    ]
    quick = bool(results.get("quick"))
    notes: list[str] = []
    for item in ITEMS:
        result = results.get(item.KEY)
        if not result:
            continue
        rows += item.report_rows(result, quick)
        notes += getattr(item, "report_notes", _notes)(result)
    out = ["## mrta bench" + (" (quick)" if quick else ""), "", *rows, "", *notes]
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
            verdict = yes(results["meets_all_targets"])
        out += ["", f"All targets met: {verdict}."]
        if skipped:
            out += [
                "",
                "Skipped targets (not counted as met): "
                + "; ".join(f"{ITEM_NAMES.get(k, k)} ({why})" for k, why in skipped.items())
                + ".",
            ]
    return "\n".join(out) + "\n"
