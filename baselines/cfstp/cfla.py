"""CFLA and CFLA+ (:mod:`baselines.cfstp`; Ramchurn et al. 2010, Capezzuto et al. 2020):
ECF coalitions allocated in order of their 1-step look-ahead degree."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from baselines.cfstp.ecf import ecf_coalition
from baselines.cfstp.problem import CFProblem, CFTask, _unallocated, with_allocation


def _degree(
    p: CFProblem,
    task: CFTask,
    coalition: tuple[int, ...],
    finish: float,
    free: Sequence[int],
    others: Sequence[CFTask],
    improved: bool,
    max_candidates: int | None,
) -> float:
    """CFLA's 1-step look-ahead: how many of ``others`` an ECF coalition could still finish on
    time after ``coalition`` finishes ``task`` at ``finish`` (package docstring, "Look-ahead");
    CFLA+ counts only later-or-equal deadlines, each weighted ``2 - z(workload)``."""
    n = len(p.release)
    is_free = np.zeros(n, dtype=bool)
    is_free[list(free)] = True
    at_depot = ~is_free & (p.release > 0) & (p.release <= finish)
    at_depot[list(coalition)] = True
    available = np.flatnonzero(at_depot | is_free)
    loads = [t.workload for t in p.tasks if t.workload > 0]
    lo, hi = (min(loads), max(loads)) if loads else (0.0, 0.0)
    degree = 0.0
    for other in others:
        if other.slot == task.slot:
            continue
        if improved and other.deadline < task.deadline:
            continue  # CFLA+: only tasks due no earlier than ``task``
        k = other.slot
        arrival = np.where(at_depot, p.from_depot[:, k], p.arrival[:, k])
        if ecf_coalition(p, other, available, arrival, finish, max_candidates, True) is None:
            continue
        if improved:
            z = (other.workload - lo) / (hi - lo) if hi > lo else 0.0
            degree += 2.0 - z  # CFLA+: lighter tasks weigh more
        else:
            degree += 1.0
    return degree


def cfla_allocate(
    p: CFProblem, improved: bool = False, max_candidates: int | None = 12
) -> dict[int, int]:
    """CFLA (Ramchurn et al. 2010; CFLA+ with ``improved``): while some unallocated task has
    an ECF coalition, allocate the one of highest look-ahead degree (ties: the earliest
    completion, then the earliest deadline, then the slot). Unlike the reference
    implementation, a task of degree 0 is still allocated when it is the best there is (the
    reference requires a degree above 0, which leaves the last task of a run unallocated)."""
    out: dict[int, int] = {}
    memo: dict = {}  # a task whose candidates did not change keeps its coalition
    while p.free:
        todo = _unallocated(p)
        best = None
        for task in todo:
            ecf = ecf_coalition(p, task, max_candidates=max_candidates, memo=memo)
            if ecf is None:
                continue
            coalition, finish = ecf
            deg = _degree(p, task, coalition, finish, p.free, todo, improved, max_candidates)
            key = (-deg, finish, task.deadline, task.slot)
            if best is None or key < best[0]:
                best = (key, task, coalition)
        if best is None:
            break
        _, task, coalition = best
        step = {a: task.slot for a in coalition}
        out.update(step)
        # the coalition is busy now, free again when it should have finished (look-ahead)
        p = with_allocation(p, step)
    return out
