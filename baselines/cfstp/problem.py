"""One time step of the CFSTP (:mod:`baselines.cfstp`): the problem (:class:`CFProblem`,
:class:`CFTask`), how long a coalition takes (:func:`completion_time`), the allocation applied
(:func:`with_allocation`), the tasks that cannot be on time any more (:func:`late_tasks`), and
the reading of a snapshot (:func:`build_problem`, :class:`SnapshotValue`)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from itertools import accumulate

import numpy as np

from baselines.guerrero_oliver import GuerreroOliver, work_capacity_table
from mrta_env.snapshot import RobotView, Snapshot, TaskView

INF = math.inf

#: ``value(slot, members) -> workload per tick`` of a coalition at a task (the CFSTP's u(C, v))
CoalitionValue = Callable[[int, Sequence[int]], float]


@dataclass(frozen=True)
class CFTask:
    """One task of a CFSTP time step."""

    slot: int
    workload: float
    """Workload still to do (weight at the object)."""
    deadline: float
    """Tick by which it must be finished (``slack`` already subtracted)."""
    members: tuple[int, ...] = ()
    """Agents already allocated to it."""


@dataclass(frozen=True)
class CFProblem:
    """One time step of the CFSTP: who is free, what is open, how long everything takes.

    ``arrival[a, k]`` = ticks from ``now`` until agent ``a`` can start working at slot ``k``
    (``inf``: it does not know the task); ``from_depot[a, k]`` = the same from the depot;
    ``release[a]`` = ticks from now until busy agent ``a`` should be free (0 for free agents).
    """

    now: float
    free: tuple[int, ...]
    tasks: tuple[CFTask, ...]
    arrival: np.ndarray
    from_depot: np.ndarray
    release: np.ndarray
    value: CoalitionValue

    def task(self, slot: int) -> CFTask:
        """The task of ``slot``."""
        for t in self.tasks:
            if t.slot == slot:
                return t
        raise KeyError(slot)


# ---------------------------------------------------------------------- coalition timing


def completion_time(
    members: Sequence[int] | np.ndarray, arrivals: Sequence[float] | np.ndarray,
    slot: int, workload: float, value: CoalitionValue,
) -> float:  # fmt: skip
    """Ticks from now until ``members`` (arriving after ``arrivals`` ticks) finish ``workload``
    at ``slot``: between consecutive arrivals the agents already there work at their coalition
    value (Ramchurn et al. 2010's model; the sub-coalitions' work of the reference
    implementation); ``inf`` if they never finish."""
    m = np.asarray(members, dtype=np.int64).reshape(-1)
    a = np.asarray(arrivals, dtype=float).reshape(-1)
    order = np.lexsort((m, a))  # by arrival, ties by agent
    if workload > 0 and m.size >= VECTOR_MIN and getattr(value, "prefix_array", None):
        us = value.prefix_array(slot, m[order])  # type: ignore[attr-defined]
        if us is not None:
            return _finish_array(a[order], us, workload)
    return _finish(m[order].tolist(), a[order].tolist(), slot, workload, value)


def _finish(members: Sequence[int], arrivals: Sequence[float], slot: int, workload: float,
            value: CoalitionValue) -> float:  # fmt: skip
    """:func:`completion_time` for members already in order of arrival."""
    if workload <= 0:
        return 0.0
    done = 0.0
    m = len(members)
    if m >= VECTOR_MIN and getattr(value, "prefix_array", None) is not None:
        us_array = value.prefix_array(slot, members)  # type: ignore[attr-defined]
        if us_array is not None:
            return _finish_array(np.asarray(arrivals, dtype=float), us_array, workload)
    prefix = getattr(value, "prefix", None)  # every prefix's value at once, if it can
    us = prefix(slot, members) if prefix is not None else None
    for pos in range(m):
        start = float(arrivals[pos])
        if not math.isfinite(start):
            break
        end = float(arrivals[pos + 1]) if pos + 1 < m else INF
        if end == start:
            continue  # the next agent arrives at the same tick: count them together
        u = us[pos] if us is not None else value(slot, members[: pos + 1])
        u = max(float(u), 0.0)  # u(C, v): workload per tick
        if u > 0:
            finish = start + (workload - done) / u
            if finish <= end:
                return finish
            done += u * (end - start)
    return INF


#: members from which :func:`_finish` walks the arrivals as arrays (same numbers)
VECTOR_MIN = 64


def _finish_array(arrivals: np.ndarray, us: np.ndarray, workload: float) -> float:
    """:func:`_finish`'s walk over all positions at once, the same operations: the work done
    before each position is the running sum of the earlier positions' work (a sequential
    ``cumsum``; positions that add nothing add 0.0), and the answer is the first position whose
    finish comes by the next arrival."""
    m = arrivals.size
    finite = np.isfinite(arrivals)
    stop = m if finite.all() else int(np.argmin(finite))  # the walk ends at the first inf
    start = arrivals[:stop]
    end = np.append(arrivals[1:], INF)[:stop]
    u = np.maximum(np.asarray(us, dtype=float)[:stop], 0.0)  # u(C, v): workload per tick
    active = (end != start) & (u > 0)
    with np.errstate(invalid="ignore", over="ignore"):
        work = np.where(active, u * (end - start), 0.0)
    done = np.concatenate(([0.0], np.cumsum(work)[:-1])) if stop else work
    with np.errstate(divide="ignore", invalid="ignore"):
        finish = start + np.divide(workload - done, u, out=np.full(stop, INF), where=active)
    hit = np.flatnonzero(active & (finish <= end))
    return float(finish[hit[0]]) if hit.size else INF


def with_allocation(p: CFProblem, allocation: Mapping[int, int]) -> CFProblem:
    """``p`` after the free agents of ``allocation`` (``{agent: slot}``) join those tasks:
    members added, no longer free, and every member's ``release`` = its coalition's
    completion time."""
    tasks = []
    release = p.release.copy()
    joining: dict[int, list[int]] = {}
    for a, slot in allocation.items():
        joining.setdefault(slot, []).append(a)
    for t in p.tasks:
        had = set(t.members)
        joined = [a for a in joining.get(t.slot, ()) if a not in had]
        members = tuple(sorted((*t.members, *joined)))
        tasks.append(CFTask(t.slot, t.workload, t.deadline, members))
        if members:
            arrivals = [p.arrival[a, t.slot] for a in members]
            release[list(members)] = completion_time(members, arrivals, t.slot, t.workload, p.value)
    free = tuple(a for a in p.free if a not in allocation)
    return replace(p, free=free, tasks=tuple(tasks), release=release)


def _unallocated(p: CFProblem) -> list[CFTask]:
    return [t for t in p.tasks if not t.members and t.workload > 0]


def late_tasks(p: CFProblem) -> list[CFTask]:
    """The open tasks that cannot be finished on time any more, even by every agent together:
    its members and the free agents from where they are, the agents busy elsewhere from the
    depot once they should be free (the ``serve_late`` targets)."""
    out = []
    n = len(p.release)
    free = np.zeros(n, dtype=bool)
    free[list(p.free)] = True
    everyone = np.arange(n)
    for t in p.tasks:
        if t.workload <= 0:
            continue
        k = t.slot
        here = free.copy()
        here[list(t.members)] = True
        arrivals = np.where(here, p.arrival[:, k], p.release + p.from_depot[:, k])
        finish = completion_time(everyone, arrivals, k, t.workload, p.value)
        if p.now + finish > t.deadline:
            out.append(t)
    return out


# ---------------------------------------------------------------------- from a snapshot


class SnapshotValue:
    """The coalition value of a snapshot's tasks (package docstring, "Coalition value"):
    ``u(C, v)`` = the group capacity ``guerrero_oliver`` computes for ``C`` at ``v``, with each
    robot's work capacity (eq. 2) computed once per task."""

    def __init__(self, snap: Snapshot, capacity: GuerreroOliver):
        self.capacity = capacity
        self.kind = capacity.interference
        self.model = capacity.model
        if capacity.intergroup is not None:
            raise ValueError("the CFSTP coalition value has no inter-group term")
        # paper 1, eq. 2, per task slot and robot (one array operation unless a subclass
        # changes the work capacity)
        if type(capacity).work_capacity is GuerreroOliver.work_capacity:
            self._wc_array = work_capacity_table(snap.robots, snap.tasks, snap).T
            self._wc = self._wc_array.tolist()
        else:
            self._wc = [
                [capacity.work_capacity(r, t, snap) for r in snap.robots] for t in snap.tasks
            ]
            self._wc_array = np.array(self._wc, dtype=float).reshape(len(snap.tasks), -1)
        self._d = [t.depot_distance for t in snap.tasks]
        self._term: dict[tuple[int, int], float] = {}
        #: the value never falls when an agent joins (eq. 2 summed): lets the ECF search prune
        self.monotone = self.kind == "none"

    def __call__(self, slot: int, members: Sequence[int]) -> float:
        col = self._wc[slot]
        return self._group(slot, sum(col[m] for m in members), len(members))

    def prefix(self, slot: int, members: Sequence[int]) -> list[float]:
        """The values of ``members[:1]``, ``members[:2]``, ... at ``slot``."""
        col = self._wc[slot]
        if self.kind == "none":
            return list(accumulate(col[m] for m in members))  # paper 1, eq. 2 summed
        totals = accumulate(col[m] for m in members)
        return [self._group(slot, total, n) for n, total in enumerate(totals, 1)]

    def prefix_array(self, slot: int, members: Sequence[int]) -> np.ndarray | None:
        """:meth:`prefix` as an array, for eq. 2 summed (a sequential ``cumsum``: the same
        sums); ``None`` with an interference term (computed per size by :meth:`prefix`)."""
        if self.kind != "none":
            return None
        return np.cumsum(self._wc_array[slot][np.asarray(members, dtype=np.int64)])

    def _group(self, slot: int, total: float, n: int) -> float:
        if self.kind == "none" or n == 0:
            return total  # paper 1, eq. 2 summed
        key = (slot, n)
        if key not in self._term:
            d = self._d[slot]
            assert self.model is not None, "an interference value needs a model"
            self._term[key] = (
                self.model.interference(n, d)  # I(N), eq. 4
                if self.kind == "polynomial"
                else self.model.exponential_factor(n, d)  # 1 - e^{p(N)}, eq. 7
            )
        if self.kind == "polynomial":
            return total - self._term[key]  # paper 1, eq. 3
        return total * self._term[key]  # paper 1, eq. 7


def _ticks(distance: float, speed: float) -> float:
    return float(math.ceil(max(distance, 0.0) / max(speed, 1e-12) - 1e-9))


def _approach(robot: RobotView, x: float, y: float, size: float, reach: float) -> float:
    """Distance ``robot`` drives until its edge is within ``reach`` of the square at (x, y)."""
    dx = max(abs(robot.x - x) - size, 0.0)
    dy = max(abs(robot.y - y) - size, 0.0)
    return max(math.hypot(dx, dy) - robot.radius - reach, 0.0)


def _to_depot(robot: RobotView, snap: Snapshot) -> float:
    d = math.hypot(robot.x - snap.depot[0], robot.y - snap.depot[1])
    return max(d - snap.depot_radius - robot.radius - snap.reach, 0.0)


def _arrival(robot: RobotView, task: TaskView, snap: Snapshot) -> float:
    """ρ: ticks until ``robot`` can work at ``task`` (package docstring, "Travel time")."""
    if not snap.known[robot.index, task.slot]:
        return INF
    mine = robot.assignment == task.slot
    if mine and robot.status in ("loading", "to_depot", "unloading"):
        return 0.0  # already working the task
    if robot.load > 0 and not mine:
        # delivers the weight it carries first: to the depot, unload, then to the object
        return (
            _ticks(_to_depot(robot, snap), robot.speed)
            + robot.load
            + _ticks(snap.driven_distance(robot, task), robot.speed)
        )
    return _ticks(_approach(robot, task.x, task.y, task.size, snap.reach), robot.speed)


def _ticks_array(distance: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """:func:`_ticks` elementwise (the same operations; ``+ 0.0`` turns ``ceil``'s -0.0 into
    the 0.0 that ``float(math.ceil(...))`` gives)."""
    d = np.where(distance > 0.0, distance, 0.0)
    return np.ceil(d / np.maximum(speed, 1e-12) - 1e-9) + 0.0


def _near_integer(distance: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Where a distance computed with ``np.hypot`` could round, through :func:`_ticks`, to
    another tick count than ``math.hypot``'s (they may differ in the last bit): the quotient
    within 1e-6 of an integer. Those entries are recomputed pair by pair."""
    x = distance / np.maximum(speed, 1e-12) - 1e-9
    return (distance > -1e-6) & (np.abs(x - np.rint(x)) < 1e-6)


def _arrival_table(snap: Snapshot, slots: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_arrival` and the from-depot ticks of every robot at each of ``slots``, as
    ``(n, len(slots))`` arrays with the numbers the pair-by-pair functions give."""
    robots, tasks = snap.robots, [snap.tasks[k] for k in slots]
    n, m = len(robots), len(tasks)
    if not n or not m:
        return np.full((n, m), INF), np.full((n, m), INF)
    rx = np.array([r.x for r in robots])[:, None]
    ry = np.array([r.y for r in robots])[:, None]
    radius = np.array([r.radius for r in robots])[:, None]
    speed = np.array([r.speed for r in robots])[:, None]
    load = np.array([r.load for r in robots])[:, None]
    assignment = np.array([-1 if r.assignment is None else r.assignment for r in robots])[:, None]
    working = np.array([r.status in ("loading", "to_depot", "unloading") for r in robots])[:, None]
    tx = np.array([t.x for t in tasks])[None, :]
    ty = np.array([t.y for t in tasks])[None, :]
    size = np.array([t.size for t in tasks])[None, :]
    depot_distance = np.array([t.depot_distance for t in tasks])[None, :]
    known = np.asarray(snap.known, dtype=bool)[:, list(slots)]
    # Snapshot.driven_distance (mrta_env.geometry.driven_distance), term for term
    driven = (
        depot_distance - (snap.depot_radius + radius + snap.reach) - (size + radius + snap.reach)
    )
    drive = _ticks_array(driven, speed)
    # _approach
    dx = np.abs(rx - tx) - size
    dy = np.abs(ry - ty) - size
    approach = (
        np.hypot(np.where(dx > 0.0, dx, 0.0), np.where(dy > 0.0, dy, 0.0)) - radius - snap.reach
    )
    to_task = _ticks_array(approach, speed)
    # _to_depot
    depot = (
        np.hypot(rx - snap.depot[0], ry - snap.depot[1]) - snap.depot_radius - radius - snap.reach
    )
    to_depot = _ticks_array(depot, speed)
    mine = assignment == np.asarray(slots)[None, :]
    arrival = np.where((load > 0) & ~mine, (to_depot + load) + drive, to_task)
    arrival = np.where(mine & working, 0.0, arrival)
    arrival = np.where(known, arrival, INF)
    from_depot = np.where(known, drive, INF)
    # the entries where math.hypot and np.hypot could round to another tick: pair by pair
    unsure = _near_integer(approach, speed) | _near_integer(
        depot, np.broadcast_to(speed, depot.shape)
    )
    for i, j in zip(*np.nonzero(unsure & known), strict=True):
        arrival[i, j] = _arrival(robots[i], tasks[j], snap)
    return arrival, from_depot


def build_problem(
    snap: Snapshot,
    allocation: Mapping[int, int],
    value: CoalitionValue,
    slack: float = 0.0,
) -> CFProblem:
    """The CFSTP time step of ``snap``: ``allocation`` = ``{agent: slot}`` of the agents
    allocated already; every other agent is free."""
    n, K = len(snap.robots), len(snap.tasks)
    arrival = np.full((n, K), INF)
    from_depot = np.full((n, K), INF)
    tasks = []
    slots = [t.slot for t in snap.tasks if t.open]
    arrival[:, slots], from_depot[:, slots] = _arrival_table(snap, slots)
    for t in snap.tasks:
        if not t.open:
            continue
        due = snap.ticks if t.deadline is None else t.appear + t.deadline - slack
        tasks.append(CFTask(t.slot, float(t.remaining), float(due)))
    empty = CFProblem(
        now=float(snap.tick),
        free=tuple(range(n)),
        tasks=tuple(tasks),
        arrival=arrival,
        from_depot=from_depot,
        release=np.zeros(n),
        value=value,
    )
    return with_allocation(empty, allocation)
