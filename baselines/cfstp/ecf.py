"""The earliest-completion-first coalition (Ramchurn et al. 2010, CFLA's step 2), the
coalition rule of EDF and CFLA (:mod:`baselines.cfstp`)."""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations

import numpy as np

from baselines.cfstp.problem import CFProblem, CFTask, CoalitionValue, _finish


def ecf_coalition(
    p: CFProblem,
    task: CFTask,
    agents: Sequence[int] | np.ndarray | None = None,
    arrival: np.ndarray | None = None,
    start: float = 0.0,
    max_candidates: int | None = None,
    first: bool = False,
    memo: dict | None = None,
) -> tuple[tuple[int, ...], float] | None:
    """The earliest-completion-first coalition for ``task`` (Ramchurn et al. 2010, CFLA's
    step 2): among ``agents`` (default: the free ones) that reach it before its deadline, the
    smallest coalition that finishes its workload by the deadline and, of that size, the one
    finishing first (ties: lowest agent indices). Returns ``(coalition, completion)`` with
    ``completion`` in ticks from ``p.now``, or ``None``.

    ``arrival`` (default ``p.arrival``) gives the agents' arrivals in ticks after ``start``
    (ticks from now at which they set off; the look-ahead's later time step).
    ``max_candidates``: search only the earliest-arriving ones (the search is exponential).
    ``first``: return any coalition that finishes on time (the look-ahead only asks whether
    one exists).
    ``memo``: a dict that remembers searches across calls on one problem's value (the same
    candidates, arrivals, workload and deadline give the same coalition).

    With a value that never falls when an agent joins (``value.monotone``, eq. 2 summed), no
    coalition finishes on time unless all the candidates together do: that is checked first."""
    arrival = p.arrival[:, task.slot] if arrival is None else arrival
    pool = np.asarray(p.free if agents is None else agents, dtype=np.int64).reshape(-1)
    when = start + np.asarray(arrival, dtype=float)[pool]
    # CFLA's step 1: the agents that reach the task before its deadline
    ok = np.isfinite(when) & (p.now + when <= task.deadline)
    pool, when = pool[ok], when[ok]
    if max_candidates is not None and pool.size > max_candidates:
        # the earliest-arriving ones (ties: lowest index): all that arrive before the
        # max_candidates-th arrival, then those at it
        cut = np.partition(when, max_candidates - 1)[max_candidates - 1]
        keep = when <= cut
        pool, when = pool[keep], when[keep]
    order = np.lexsort((pool, when))
    if max_candidates is not None:
        order = order[:max_candidates]
    cands = pool[order].tolist()
    if not cands:
        return None
    times = when[order].tolist()
    absolute = dict(zip(cands, times, strict=True))
    slot, work, due = task.slot, task.workload, task.deadline - p.now
    if memo is not None:
        # the search reads nothing else: the same inputs give the same coalition
        key = (slot, work, due, first, id(p.value), tuple(cands), tuple(times))
        if key not in memo:
            memo[key] = _search(cands, absolute, slot, work, due, p.value, first)
        return memo[key]
    return _search(cands, absolute, slot, work, due, p.value, first)


def _search(
    cands: list[int],
    absolute: dict[int, float],
    slot: int,
    work: float,
    due: float,
    value: CoalitionValue,
    first: bool,
) -> tuple[tuple[int, ...], float] | None:
    """The ECF search over the coalitions of ``cands`` (in order of arrival)."""
    if getattr(value, "monotone", False):
        everyone = _finish(cands, [absolute[a] for a in cands], slot, work, value)
        if everyone > due:
            return None
        if first:
            return tuple(cands), everyone
    for size in range(1, len(cands) + 1):
        best: tuple[float, tuple[int, ...]] | None = None
        for coalition in combinations(cands, size):  # in order of arrival, as ``cands``
            t = _finish(coalition, [absolute[a] for a in coalition], slot, work, value)
            if t <= due and (best is None or (t, coalition) < best):
                best = (t, coalition)
                if first:
                    return coalition, t
        if best is not None:
            return best[1], best[0]
    return None
