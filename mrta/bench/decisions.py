"""Item 8: the cost of one decision, ``policy.act(env)``, at 500 to 5000 robots.

The scale scenario is the ``deadline`` preset with a 3000 x 2000 arena, the depot in the
middle, objects spawned uniformly (the preset's band of 138-200 du around the depot holds too
few objects for 300) and 30 or 300 objects; ``cbaa`` runs on its own preset,
``dynamic_assignment``, with the arena grown so that the robots' density stays the preset's
(10 robots on 10 x 10). Per policy and size: ``env.reset(seed=0)``, one warm-up call (on the
reset state, then the policy is reset), then :data:`DECISION_CALLS` timed calls, each in the
state the env stops in for a decision (the first on the reset state, where every robot is
free; after each call the env steps on with its actions). Reported: the median, p95 and max of
the timed calls, and the growth ``median(5000) / median(500)`` at fixed objects, against
n log n's 13.7x.

The targets (issue 21, P10) are judged on the leader auctions (:data:`JUDGED`): growth
<= :data:`GROWTH_TARGET` at 30 and at 300 objects, and a median of at most
:data:`MEDIAN_TARGET_S` at 1000 robots and 30 objects. The CFSTP solvers and ``cbaa`` are
reported the same way; their growth is printed, not judged. A quick run (tens of robots)
judges nothing.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from mrta.bench.common import fmt, progress_bar, yes

__all__ = [
    "KEY",
    "TITLE",
    "DECISION_ROBOTS",
    "DECISION_TASKS",
    "DECISION_CALLS",
    "DECISION_POLICIES",
    "JUDGED",
    "GROWTH_TARGET",
    "MEDIAN_TARGET_S",
    "NLOGN_GROWTH",
    "scenario",
    "measure",
    "run",
    "bench_decisions",
    "report_rows",
    "report_notes",
]

KEY = "decisions"
TITLE = "decision cost at scale"
DECISION_ROBOTS = (500, 1000, 2000, 5000)
DECISION_TASKS = (30, 300)
DECISION_CALLS = 7
QUICK_ROBOTS = (20, 50)
QUICK_TASKS = (3, 10)
#: n log n from 500 to 5000 robots
NLOGN_GROWTH = 5000 * math.log(5000) / (500 * math.log(500))
#: time(5000) / time(500) at fixed objects: within 1.3x of n log n
GROWTH_TARGET = 18.0
#: median ``act`` at 1000 robots and 30 objects (seconds)
MEDIAN_TARGET_S = 0.010
MEDIAN_TARGET_AT = (1000, 30)

#: label -> (policy, parameters, preset, objects it runs with (None: all of DECISION_TASKS))
DECISION_POLICIES: dict[str, tuple[str, dict[str, Any], str, tuple[int, ...] | None]] = {
    "guerrero_oliver(polynomial)": (
        "guerrero_oliver",
        {"interference": "polynomial"},
        "deadline",
        None,
    ),
    "guerrero_oliver": ("guerrero_oliver", {}, "deadline", None),
    "threshold_priority": ("threshold_priority", {}, "deadline", None),
    "threshold_priority(preemption)": (
        "threshold_priority",
        {"preemption": True},
        "deadline",
        None,
    ),
    "edf": ("edf", {}, "deadline", None),
    "cts": ("cts", {}, "deadline", None),
    "ccf": ("ccf", {}, "deadline", None),
    # CFLA's look-ahead runs an ECF search per pair of objects at every allocation (K^3 per
    # decision, the algorithm's own cost): 30 objects only
    "cfla": ("cfla", {}, "deadline", (30,)),
    "cfla(improved)": ("cfla", {"improved": True}, "deadline", (30,)),
    "cbaa": ("cbaa", {}, "dynamic_assignment", None),
}
#: the policies the targets are judged on (the leader auctions)
JUDGED = (
    "guerrero_oliver(polynomial)",
    "guerrero_oliver",
    "threshold_priority",
    "threshold_priority(preemption)",
)


def scenario(preset: str, robots: int, tasks: int) -> dict[str, Any]:
    """The overrides of the scale scenario (module docstring) for ``preset``."""
    if preset == "dynamic_assignment":
        side = 10.0 * math.sqrt(robots / 10)  # the preset's 10 robots on 10 x 10
        return {
            "world.arena": [side, side],
            "world.depot.position": [side / 2, side / 2],
            "robots.0.count": robots,
            "tasks.count": tasks,
        }
    return {
        "world.arena": [3000.0, 2000.0],
        "world.depot.position": [1500.0, 1000.0],
        "robots.0.count": robots,
        "tasks.count": tasks,
        "tasks.spawn": {"mode": "uniform"},
    }


def measure(
    policy: str, params: dict[str, Any], preset: str, robots: int, tasks: int, calls: int
) -> dict[str, Any]:
    """Seconds of ``calls`` decisions of ``policy`` at one size (module docstring)."""
    import mrta_env
    from baselines.base import make

    env = mrta_env.parallel_env(preset, **scenario(preset, robots, tasks))
    env.reset(seed=0)
    pol = make(policy, **params)
    pol.reset(env)
    pol.act(env)  # warm-up: imports, caches, the first array allocations
    pol = make(policy, **params)
    pol.reset(env)
    times = []
    for _ in range(calls):
        if not env.agents:
            break
        t0 = time.perf_counter()
        actions = pol.act(env)
        times.append(time.perf_counter() - t0)
        env.step(actions)
    env.close()
    a = np.asarray(times)
    return {
        "robots": robots,
        "tasks": tasks,
        "calls": len(times),
        "median_s": float(np.median(a)),
        "p95_s": float(np.percentile(a, 95)),
        "max_s": float(a.max()),
    }


def bench_decisions(
    quick: bool = False, progress: bool = True, policies: tuple[str, ...] | None = None
) -> dict[str, Any]:
    """Decision cost of every policy of :data:`DECISION_POLICIES` (or ``policies``) at every
    size; growth and the targets (module docstring)."""
    sizes_n = QUICK_ROBOTS if quick else DECISION_ROBOTS
    sizes_k = QUICK_TASKS if quick else DECISION_TASKS
    labels = tuple(DECISION_POLICIES) if policies is None else policies
    jobs = []
    for label in labels:
        policy, params, preset, only = DECISION_POLICIES[label]
        for k in sizes_k if only is None or quick else only:
            for n in sizes_n:
                jobs.append((label, policy, params, preset, n, k))
    rows = []
    for label, policy, params, preset, n, k in progress_bar(jobs, progress, "decisions"):
        rows.append({"policy": label, **measure(policy, params, preset, n, k, DECISION_CALLS)})
    lo, hi = sizes_n[0], sizes_n[-1]
    growth = []
    for label in labels:
        for k in sorted({r["tasks"] for r in rows if r["policy"] == label}):
            at = {r["robots"]: r for r in rows if r["policy"] == label and r["tasks"] == k}
            if lo in at and hi in at:
                g = at[hi]["median_s"] / at[lo]["median_s"]
                growth.append({"policy": label, "tasks": k, "growth": g})
    nlogn = hi * math.log(hi) / (lo * math.log(lo))
    result: dict[str, Any] = {
        "rows": rows,
        "growth": growth,
        "nlogn_growth": nlogn,
        "growth_target": GROWTH_TARGET,
        "median_target_s": MEDIAN_TARGET_S,
        "judged": [p for p in JUDGED if p in labels],
        "target": f"growth <= {GROWTH_TARGET:g} (500 -> 5000 robots) and median <= "
        f"{MEDIAN_TARGET_S * 1e3:g} ms at 1000 robots / 30 objects, for {', '.join(JUDGED)}",
    }
    if quick:
        result["note"] = (
            f"quick run: {sizes_n[0]} and {sizes_n[-1]} robots; the targets are stated for "
            "500 to 5000"
        )
        result["meets_target"] = None
        return result
    judged = [g for g in growth if g["policy"] in JUDGED]
    medians = [
        r["median_s"]
        for r in rows
        if r["policy"] in JUDGED and (r["robots"], r["tasks"]) == MEDIAN_TARGET_AT
    ]
    if not judged or not medians:
        result["note"] = "none of the judged policies ran"
        result["meets_target"] = None
        return result
    result["meets_target"] = bool(
        all(g["growth"] <= GROWTH_TARGET for g in judged)
        and all(m <= MEDIAN_TARGET_S for m in medians)
    )
    return result


run = bench_decisions


def report_rows(result: dict[str, Any], quick: bool) -> list[str]:
    """One row per policy and object count: the medians at each size and the growth."""
    out = []
    judged = set(result.get("judged", ()))
    growth = {(g["policy"], g["tasks"]): g["growth"] for g in result.get("growth", [])}
    keys = []
    for r in result["rows"]:
        if (r["policy"], r["tasks"]) not in keys:
            keys.append((r["policy"], r["tasks"]))
    for label, k in keys:
        rows = [r for r in result["rows"] if r["policy"] == label and r["tasks"] == k]
        cells = ", ".join(
            f"{r['robots']}: {fmt(r['median_s'] * 1e3, 1)} (p95 {fmt(r['p95_s'] * 1e3, 1)}, "
            f"max {fmt(r['max_s'] * 1e3, 1)})"
            for r in rows
        )
        g = growth.get((label, k))
        met = None
        if label in judged and not quick and g is not None:
            met = g <= result["growth_target"]
            if k == MEDIAN_TARGET_AT[1]:
                at = [r for r in rows if r["robots"] == MEDIAN_TARGET_AT[0]]
                met = met and all(r["median_s"] <= result["median_target_s"] for r in at)
        target = (
            f"≤ {result['growth_target']:g} x"
            + (f", ≤ {result['median_target_s'] * 1e3:g} ms at 1000" if k == 30 else "")
            if label in judged
            else "reported"
        )
        out.append(
            f"| act, {label}, {k} objects, ms by robots | {cells} | n log n "
            f"{result['nlogn_growth']:.1f} x | growth {fmt(g, 1)} x | {target} | "
            f"{yes(met) if label in judged else '—'} |"
        )
    return out


def report_notes(result: dict[str, Any]) -> list[str]:
    """The item's note (quick runs), if any."""
    return [f"Note: {result['note']}.", ""] if result.get("note") else []
