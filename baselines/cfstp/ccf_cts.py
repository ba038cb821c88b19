"""CCF and CTS (:mod:`baselines.cfstp`; Capezzuto, Tarapore & Ramchurn, EUMAS 2020): the
cluster-based rules, two phases per time step."""

from __future__ import annotations

import numpy as np

from baselines.cfstp.problem import CFProblem, completion_time


def cluster_allocate(p: CFProblem, order: str = "deadline") -> dict[int, int]:
    """One time step of CTS (``order="deadline"``) or CCF (``order="arrival"``).

    Phase 1: every free agent picks, among the tasks it reaches before their deadline, the
    unallocated ones first, the one of earliest deadline then earliest arrival (CTS) or of
    earliest arrival then earliest deadline (CCF); ties: slot. Phase 2: every picked task takes
    its candidates in order of arrival (ties: index) until its coalition, the agents already
    allocated included, finishes the workload by the deadline; all of them if none suffices.
    Returns ``{agent: slot}`` for the agents allocated now."""
    if order not in ("deadline", "arrival"):
        raise ValueError(f"order={order!r}; allowed: deadline, arrival")
    open_ = [t for t in p.tasks if t.workload > 0]
    picks: dict[int, list[int]] = {}
    free = np.asarray(p.free, dtype=np.int64)
    if open_ and free.size:
        slots = np.array([t.slot for t in open_])
        due = np.array([t.deadline for t in open_], dtype=float)
        allocated = np.array([bool(t.members) for t in open_])
        arr = p.arrival[np.ix_(free, slots)]
        # reachable before the deadline (an unknown task's inf arrival never is)
        cand = p.now + arr <= due[None, :]
        # the least key (allocated?, deadline, arrival, slot) for CTS, (allocated?, arrival,
        # deadline, slot) for CCF, one key at a time over each agent's candidates
        keys = [allocated, due, arr] if order == "deadline" else [allocated, arr, due]
        for key in keys:
            key = np.broadcast_to(key, cand.shape)
            least = np.where(cand, key, np.inf).min(axis=1, keepdims=True)
            cand &= key == least
        has = cand.any(axis=1)
        best = np.where(cand, slots[None, :], np.iinfo(np.int64).max).min(axis=1)
        for a, slot in zip(free[has].tolist(), best[has].tolist(), strict=True):
            picks.setdefault(slot, []).append(a)
    out: dict[int, int] = {}
    for slot, cands in sorted(picks.items()):
        task = p.task(slot)
        cands.sort(key=lambda a: (p.arrival[a, slot], a))
        members = list(task.members)
        taken: list[int] = []
        for a in cands:
            taken.append(a)
            coalition = members + taken
            t = completion_time(
                coalition, [p.arrival[m, slot] for m in coalition], slot, task.workload, p.value
            )
            if p.now + t <= task.deadline:
                break  # this coalition finishes the task by its deadline
        for a in taken:
            out[a] = slot
    return out
