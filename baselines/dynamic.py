"""Paper 3's dynamic one-on-one allocation: ``lexicographic``, ``fcfs`` and ``bertsekas``.

Paper 3 is Lujak & Mitezović, *On efficiency in dynamic multi-robot task allocation*
(AIRO 2020). It compares three one-on-one allocation rules in a dynamic loop (§3): **every
iteration** each robot (i) exchanges allocation information with the robots of its connected
component of the communication graph, multi-hop, (ii) the component (re-)allocates the tasks,
(iii) each robot moves one step toward its task; repeat until every task is reached. In this
env one iteration is one env step (the ``dynamic_assignment`` preset uses ``decision_interval:
1``), the movement is the env's behaviour (the action only names the task slot), and a
``visit`` task is done when its robot reaches it.

Allocation rules (paper 3 §2), applied by each component to its own robots:

* ``lexicographic`` -- robots and tasks are labelled; the k-th robot in label order gets the
  k-th remaining task in label order.
* ``fcfs`` -- robots in label order (all robots are available from the start, so "the order of
  becoming available" is the label order) each take the closest of the tasks still left.
* ``bertsekas`` -- the linear assignment of robots to tasks minimising the total robot-task
  distance, solved by the Bertsekas forward auction (:func:`baselines.assignment.auction`) or,
  over a comm graph that is not complete, by the synchronous distributed auction of Zavlanos et
  al. 2008 (:func:`baselines.assignment.distributed_auction`; paper 3 §3 "the communicating
  robots in a connected component perform task allocation through the auction algorithm").

With perfect communication (``comm_range: null``) there is one component with a complete graph
and the three rules are their centralised versions, re-run every iteration.

The information state each robot keeps, what a component may read, how stale claims of absent
robots are handled, when a robot is done, and the ``bertsekas`` parameters (ε, the distributed
auction, dummy nodes) are described in docs/dynamic_allocation.md.
"""

from __future__ import annotations

import bisect
from typing import Annotated, Any

import numpy as np
from pydantic import Field
from scipy.sparse.csgraph import connected_components

from baselines.assignment import auction, distributed_auction
from baselines.base import Flag, Number, Policy, register
from mrta_env.actions import KEEP, release, serve

__all__ = ["DynamicAllocation", "Lexicographic", "FCFS", "BertsekasDynamic", "ETA_SLACK"]

#: Ticks added to a robot's expected travel time before its claim on a task counts as stale.
ETA_SLACK = 2


def _records(name: str, doc: str) -> property:
    """The ``(n, n)`` matrix of one record, holder x subject (made from the shared row when
    every holder holds the same records; writable)."""
    return property(lambda self: self._densify()[name], doc=doc)


class DynamicAllocation(Policy):
    """Paper 3 §3's dynamic loop: per-robot information records, multi-hop merging inside comm
    components, per-component re-allocation every env step. Subclasses give :meth:`allocate`."""

    # paper 3 §3: the information exchanged -- task assigned, distance travelled, task costs
    # of the robots met, period of last update -- one record per (holder i, subject r)
    stamp = _records("stamp", "``(n, n)`` tick of each record (-1: never heard of).")
    belief_task = _records("belief_task", "``(n, n)`` the subject's task slot (-1: none).")
    belief_uid = _records("belief_uid", "``(n, n)`` that task's uid (-1: none).")
    belief_pos = _records("belief_pos", "``(n, n, 2)`` where the subject was then.")
    belief_distance = _records("belief_distance", "``(n, n)`` the subject's odometry.")
    belief_eta = _records("belief_eta", "``(n, n)`` tick by which it should reach its task.")
    belief_done = _records("belief_done", "``(n, n)`` whether it has reached its task.")

    preset = "dynamic_assignment"

    def __init__(self) -> None:
        self.n = self.K = 0
        self.rounds = 0  # synchronous distributed-auction rounds, this episode
        self.last_rounds = 0  # ... in the last iteration
        self._ready = False

    # ------------------------------------------------------------------ episode state

    def reset(self, env: Any) -> None:
        snap = env.unwrapped.snapshot()
        n, K = len(snap.robots), len(snap.tasks)
        self.n, self.K = n, K
        cfg = getattr(env.unwrapped, "config", None)
        self.reach = float(cfg.world.reach) if cfg is not None else 0.0
        # paper 3 §3: the information exchanged -- task assigned, distance travelled, task costs
        # of the robots met, period of last update -- one record per (holder i, subject r).
        # While every holder's records are the same (one component of every robot, perfect
        # communication) they are kept once, ``_shared`` (one row per record); otherwise as
        # ``(n, n)`` matrices, ``_dense``. The matrices (``stamp``, ``belief_task``, ...) read
        # the same either way.
        self._dense: dict[str, np.ndarray] | None = None
        self._shared: dict[str, np.ndarray] | None = {
            "stamp": np.full(n, -1, dtype=np.int64),
            "belief_task": np.full(n, -1, dtype=np.int64),
            "belief_uid": np.full(n, -1, dtype=np.int64),
            "belief_pos": np.zeros((n, 2)),
            "belief_distance": np.zeros(n),
            "belief_eta": np.zeros(n, dtype=np.int64),
            "belief_done": np.zeros(n, dtype=bool),
        }
        # per slot: ticks at which its position changed and the positions (for belief costs)
        self._slot_ticks: list[list[int]] = [[] for _ in range(K)]
        self._slot_xy: list[list[tuple[float, float]]] = [[] for _ in range(K)]
        self._slot_last = np.full((K, 2), np.nan)
        self.done = np.zeros(n, dtype=bool)  # what each robot knows of itself
        self.odometry = np.zeros(n)
        self._last_pos = np.array(snap.positions, dtype=float)
        self._target = np.full(n, -1, dtype=np.int64)
        self.rounds = 0
        self.last_rounds = 0
        self._last_tick = snap.tick
        self._ready = True

    def belief(self, holder: int, subject: int) -> dict[str, Any]:
        """What robot ``holder`` believes of robot ``subject`` (see the module docstring)."""
        row, s = self._rows(holder), subject
        return {
            "stamp": int(row["stamp"][s]),
            "task": int(row["belief_task"][s]),
            "uid": int(row["belief_uid"][s]),
            "costs": self._costs_then(row["belief_pos"][s], int(row["stamp"][s])),
            "distance": float(row["belief_distance"][s]),
            "eta": int(row["belief_eta"][s]),
            "done": bool(row["belief_done"][s]),
        }

    def _rows(self, holder: int) -> dict[str, np.ndarray]:
        """Robot ``holder``'s records, one array per record over the subjects."""
        if self._shared is not None:
            return self._shared
        dense = self._dense
        assert dense is not None, "the records are held shared or dense"
        return {name: arr[holder] for name, arr in dense.items()}

    def _densify(self) -> dict[str, np.ndarray]:
        """The records as ``(n, n)`` matrices (every holder's row a copy of the shared one)."""
        if self._dense is None:
            n, shared = self.n, self._shared
            assert shared is not None, "the records are held shared or dense"
            self._dense = {name: np.repeat(row[None], n, axis=0) for name, row in shared.items()}
            self._shared = None
        return self._dense

    def _costs_then(self, pos: np.ndarray, tick: int) -> np.ndarray:
        """Distances from ``pos`` to every task slot where it was at ``tick`` (an iteration's
        tick; zeros for a record never written), computed as :meth:`act` computes costs."""
        if tick < 0:
            return np.zeros(self.K)
        tpos = np.zeros((self.K, 2))
        for k in range(self.K):
            j = bisect.bisect_right(self._slot_ticks[k], tick) - 1
            tpos[k] = self._slot_xy[k][j]
        return np.hypot(pos[0] - tpos[:, 0], pos[1] - tpos[:, 1])

    def _note_task_positions(self, tpos: np.ndarray, now: int) -> None:
        """Append the slots whose position changed since the last iteration to their history."""
        moved = np.flatnonzero(np.any(tpos != self._slot_last, axis=1))
        for k in moved:
            self._slot_ticks[k].append(now)
            self._slot_xy[k].append((float(tpos[k, 0]), float(tpos[k, 1])))
        self._slot_last[moved] = tpos[moved]

    # ------------------------------------------------------------------ one iteration

    def act(self, env: Any) -> dict[str, int]:
        snap = env.unwrapped.snapshot()
        fresh = snap.tick < getattr(self, "_last_tick", 0)  # a new episode without reset()
        if not self._ready or fresh or len(snap.robots) != self.n or len(snap.tasks) != self.K:
            self.reset(env)
        self._last_tick = snap.tick
        n, K, now = self.n, self.K, snap.tick
        pos = np.asarray(snap.positions, dtype=float)
        tpos = np.asarray(snap.task_positions, dtype=float)
        active = np.array([t.active for t in snap.tasks], dtype=bool)
        open_ = snap.open_tasks
        uid = np.array([t.uid for t in snap.tasks], dtype=np.int64)
        speed = np.array([r.speed for r in snap.robots], dtype=float)
        assign = np.array([-1 if r.assignment is None else r.assignment for r in snap.robots])

        # Each robot's own state: odometry, whether it has reached its task.
        self.odometry += np.hypot(*(pos - self._last_pos).T)
        self._last_pos = pos.copy()
        self._mark_finishers(snap, pos, active, uid)
        if K:
            cost = np.hypot(pos[:, None, 0] - tpos[None, :, 0], pos[:, None, 1] - tpos[None, :, 1])
        else:
            cost = np.zeros((n, 0))

        # Paper 3 §3: each robot refreshes its own record (period of last update = now) ...
        ids = np.arange(n)
        self._note_task_positions(tpos.reshape(K, 2), now)
        comps = np.asarray(snap.components)
        groups, group_links = _split_components(
            comps, None if snap.comm_range is None else snap.links
        )
        everyone = len(groups) == 1  # one component of every robot
        shared = self._shared
        if everyone and shared is not None and bool((shared["stamp"] < now).all()):
            # Every holder held the same records, all older than now: each robot's refreshed
            # own record is the newest of every subject, and the merge (below) is just that.
            self._write_records(slice(None), ids, assign, uid, pos, cost, speed, now)
            shared["belief_distance"][:] = self.odometry
            shared["belief_done"][:] = self.done
        else:
            self._densify()
            self._write_records(ids, ids, assign, uid, pos, cost, speed, now)
            self.belief_distance[ids, ids] = self.odometry
            self.belief_done[ids, ids] = self.done
            # ... and exchanges records multi-hop inside its connected component; for every
            # robot the newest record among the members wins (paper 3 §3, "most up-to-date
            # information").
            for members in groups:
                if members.size > 1:
                    self._merge(members)
            if everyone:  # every holder now holds the same records: keep them once
                dense = self._dense
                assert dense is not None, "densified above"
                self._shared = {name: arr[0].copy() for name, arr in dense.items()}
                self._dense = None
        known = np.asarray(snap.known, dtype=bool)

        target = assign.copy()
        self.last_rounds = 0
        for members, links in zip(groups, group_links, strict=True):
            robots = members[~self.done[members]]
            if not robots.size:
                continue
            reserved = self._claims(members, active, uid, now)
            usable = open_ & known[robots].all(axis=0)
            free = np.flatnonzero(usable & ~reserved)
            held = np.flatnonzero(usable & reserved)
            # Paper 3 §3: the component allocates its own robots on its merged information.
            got = self.allocate(robots, free, held, cost[robots], self._graph(members, links))
            target[robots] = got
            # Every member now knows the component's new assignments (same period).
            if self._shared is not None:
                records, block = self._shared, robots
            else:
                assert self._dense is not None, "the records are held shared or dense"
                records, block = self._dense, np.ix_(members, robots)
            records["belief_task"][block] = got
            records["belief_uid"][block] = np.where(got >= 0, uid[np.maximum(got, 0)], -1)
            records["belief_eta"][block] = self._eta(cost[robots], got, speed[robots], now)

        actions: dict[str, int] = {}
        for agent in env.agents:
            i = env.unwrapped.agent_index[agent]
            t, cur = int(target[i]), int(assign[i])
            if t == cur:
                actions[agent] = KEEP
            elif t >= 0:
                actions[agent] = serve(t)
            else:
                actions[agent] = release(K)  # no task for this robot in its component
        self._target = target
        return actions

    # ------------------------------------------------------------------ information

    def _write_records(self, holders, subjects, task, uid, pos, cost, speed, now) -> None:
        """Write the records of ``subjects`` held by ``holders`` (``slice(None)`` with shared
        records: the one row every robot holds)."""
        if isinstance(holders, slice):
            assert self._shared is not None, "a slice of holders: the records are shared"
            records, at = self._shared, subjects
        else:
            assert self._dense is not None, "holders by index: the records are dense"
            records, at = self._dense, (holders, subjects)
        records["stamp"][at] = now
        records["belief_task"][at] = task
        records["belief_uid"][at] = (
            np.where(task >= 0, uid[np.maximum(task, 0)], -1) if self.K else -1
        )
        records["belief_pos"][at] = pos  # the costs ``cost`` were measured from here
        records["belief_eta"][at] = self._eta(cost, task, speed, now)

    def _eta(self, cost: np.ndarray, task: np.ndarray, speed: np.ndarray, now: int) -> np.ndarray:
        """Tick by which each robot should reach ``task`` from ``cost`` at ``speed``."""
        if not self.K:
            return np.full(len(task), now, dtype=np.int64)
        d = cost[np.arange(len(task)), np.maximum(task, 0)]
        ticks = np.ceil(d / np.maximum(speed, 1e-12))
        return np.where(task >= 0, now + ticks + ETA_SLACK, now).astype(np.int64)

    def _merge(self, members: np.ndarray) -> None:
        """Multi-hop exchange inside a component: per subject, the newest record wins."""
        subjects = np.arange(self.n)
        if members.size == self.n:  # every robot (perfect communication): rows as one slice
            winner = np.argmax(self.stamp, axis=0)  # (n,) newest holder per subject
            rows: np.ndarray | slice = slice(None)
        else:
            rows = members
            winner = members[np.argmax(self.stamp[members], axis=0)]
        for arr in (
            self.stamp,
            self.belief_task,
            self.belief_uid,
            self.belief_distance,
            self.belief_eta,
            self.belief_done,
            self.belief_pos,
        ):
            arr[rows] = arr[winner, subjects]

    def _graph(self, members: np.ndarray, links: np.ndarray | None) -> np.ndarray:
        """Comm graph among the component's robots still to allocate, from its ``links``
        (robot index pairs; ``None``: complete). Done robots relay: two robots joined through
        a chain of done robots are neighbours (the relays forward messages within the round),
        so the graph stays connected."""
        done = self.done[members]
        if links is None:  # complete: so is the graph of its live robots, relays or not
            return ~np.eye(members.size - int(done.sum()), dtype=bool)
        local = np.searchsorted(members, links)  # members ascending, every end a member
        sub = np.zeros((members.size, members.size), dtype=bool)
        sub[local[:, 0], local[:, 1]] = True
        sub[local[:, 1], local[:, 0]] = True
        if not done.any():
            return sub
        live = ~done
        graph = sub[np.ix_(live, live)].copy()
        relay = sub[np.ix_(done, done)]
        _, label = connected_components(relay, directed=False)
        touch = sub[np.ix_(done, live)]  # relay -> live robot links
        for c in np.unique(label):
            ends = touch[label == c].any(axis=0)
            graph[np.ix_(ends, ends)] = True
        np.fill_diagonal(graph, False)
        return graph

    def _claims(self, members: np.ndarray, active, uid, now: int) -> np.ndarray:
        """``(K,)`` bool: tasks validly claimed by robots absent from the component, according
        to the component's merged records (module docstring, "Stale claims")."""
        reserved = np.zeros(self.K, dtype=bool)
        if not self.K:
            return reserved
        row = self._rows(members[0])  # after the merge every member holds the same records
        absent = np.ones(self.n, dtype=bool)
        absent[members] = False
        task = row["belief_task"]
        safe = np.maximum(task, 0)
        valid = (
            absent
            & (row["stamp"] >= 0)
            & ~row["belief_done"]
            & (task >= 0)
            & active[safe]
            & (uid[safe] == row["belief_uid"])
            & (now <= row["belief_eta"])
        )
        reserved[task[valid]] = True
        return reserved

    def _mark_finishers(self, snap, pos, active, uid) -> None:
        """A robot sent to a task that finishes on reach (``visit``) and is now gone is done if it
        is the one that reached it: within ``reach`` of it, lowest index first (as the kernel)."""
        prev = self._target
        for j in np.unique(prev[prev >= 0]):
            task = snap.tasks[j]
            sent = np.flatnonzero(prev == j)  # all sent in the same step: same task uid
            if not task.task_kind.finish_on_reach or active[j]:
                continue  # not reached, or respawned, or carried: its robots stay available
            tx, ty, s = task.x, task.y, task.size
            dx = np.maximum(np.abs(pos[sent, 0] - tx) - s, 0.0)
            dy = np.maximum(np.abs(pos[sent, 1] - ty) - s, 0.0)
            radius = np.array([snap.robots[i].radius for i in sent])
            edge = np.hypot(dx, dy) - radius
            close = sent[edge <= self.reach + 1e-9]
            finisher = close.min() if close.size else sent[np.argmin(edge)]
            self.done[finisher] = True

    # ------------------------------------------------------------------ allocation rule

    def allocate(
        self,
        robots: np.ndarray,
        free: np.ndarray,
        reserved: np.ndarray,
        cost: np.ndarray,
        adjacency: np.ndarray,
    ) -> np.ndarray:
        """Task slot (or -1) for each of the component's ``robots`` (label order).

        ``free`` and ``reserved`` are the slots the component may use (label order), the
        reserved ones being validly claimed by absent robots; ``cost`` is ``(len(robots), K)``
        robot-task distances; ``adjacency`` the component's comm graph among ``robots``.
        """
        raise NotImplementedError


def _split_components(
    comps: np.ndarray, links: np.ndarray | None
) -> tuple[list[np.ndarray], list[np.ndarray | None]]:
    """The robots of each comm component (ascending label, members ascending) and the links
    inside it (``None`` for every component when ``links`` is: the complete graph), in one
    sort of the labels and one of the links rather than a pass over every robot per
    component."""
    if not comps.size:
        return [], []
    order = np.argsort(comps, kind="stable")
    ordered = comps[order]
    cuts = np.flatnonzero(ordered[1:] != ordered[:-1]) + 1
    groups = np.split(order, cuts)
    if links is None:
        return groups, [None] * len(groups)
    pairs = np.asarray(links, dtype=np.int64).reshape(-1, 2)
    # both ends of a link lie in one component: sort the links by it and cut at the labels
    by = comps[pairs[:, 0]]
    sort = np.argsort(by, kind="stable")
    pairs = pairs[sort]
    bounds = np.searchsorted(by[sort], ordered[np.r_[0, cuts]]).tolist()
    ends = bounds[1:] + [len(pairs)]
    return groups, [pairs[a:b] for a, b in zip(bounds, ends, strict=True)]


@register("lexicographic")
class Lexicographic(DynamicAllocation):
    """Paper 3 §2, lexicographic ordering: robots and tasks are labelled, and the k-th robot in
    label order gets the k-th remaining task in label order (unreserved tasks before reserved
    ones when communication is limited)."""

    def allocate(self, robots, free, reserved, cost, adjacency):
        out = np.full(robots.size, -1, dtype=np.int64)
        # paper 3 §2: "matched ... based on the nondecreasing alphabetical order of their labels"
        order = np.concatenate([free, reserved]).astype(np.int64)
        m = min(robots.size, order.size)
        out[:m] = order[:m]
        return out


@register("fcfs")
class FCFS(DynamicAllocation):
    """Paper 3 §2, First-Come-First-Served: the first robot in label order takes the task
    closest to it, the second the closest of the remaining tasks, and so on (unreserved tasks
    first when communication is limited)."""

    def allocate(self, robots, free, reserved, cost, adjacency):
        out = np.full(robots.size, -1, dtype=np.int64)
        left_free = list(free)
        left_held = list(reserved)
        for k in range(robots.size):  # paper 3 §2: robots in lexicographic order
            pool = left_free if left_free else left_held
            if not pool:
                break
            # paper 3 §2: "... is assigned to the closest task out of all the remaining tasks"
            best = int(np.argmin(cost[k, pool]))
            out[k] = pool.pop(best)
        return out


@register("bertsekas")
class BertsekasDynamic(DynamicAllocation):
    """Paper 3 §2-3: the Bertsekas auction on robot-task distances (minimum total distance),
    per connected component, distributed over the component's comm graph (Zavlanos et al.
    2008) unless ``distributed=False`` or the graph is complete."""

    def __init__(
        self,
        eps: Annotated[
            Annotated[Number, Field(gt=0, le=1e6)] | None,
            Field(description="a number > 0 .. 1e6, or null (the exact auction's final ε)"),
        ] = None,
        distributed: Flag = True,
    ):
        super().__init__()
        self.eps = eps
        self.distributed = distributed

    def allocate(self, robots, free, reserved, cost, adjacency):
        m = robots.size
        out = np.full(m, -1, dtype=np.int64)
        cols = free.astype(np.int64)
        c = cost[:, cols]
        if cols.size < m and reserved.size:
            # Reserved tasks (valid claims of absent robots) only when the free ones do not
            # suffice: a penalty above any total distance makes the auction use as few as
            # possible, then minimise distance (module docstring, "Stale claims").
            penalty = m * (float(cost.max()) if cost.size else 0.0) + 1.0
            cols = np.concatenate([cols, reserved.astype(np.int64)])
            c = np.hstack([c, cost[:, reserved] + penalty])
        if not cols.size:
            return out
        if m == 1:
            # One bidder: its single bid goes to its best task (the auction's first iteration).
            out[0] = cols[int(np.argmin(c[0]))]
            return out
        complete = bool(adjacency[~np.eye(m, dtype=bool)].all())
        if self.distributed and not complete:
            rows, col = self._distributed(c, adjacency)
        else:
            # paper 3 §2: the Bertsekas auction (forward, ε-scaling; Bertsekas 1998 [4])
            rows, col = auction(c, eps=self.eps)
        out[rows] = cols[col]
        return out

    def _distributed(self, c: np.ndarray, adjacency: np.ndarray):
        """Square the problem with dummy nodes (paper 3 §1) and run the synchronous
        distributed auction over the comm graph (paper 3 §3, ref. [5])."""
        m, t = c.shape
        keep = np.arange(t)
        if t > m:
            # Every robot's optimal task is among its m cheapest (at most m - 1 are taken by
            # the others), so the union of those sets holds an optimal assignment.
            best = np.argpartition(c, m - 1, axis=1)[:, :m]
            keep = np.unique(best)
            c = c[:, keep]
            t = keep.size
        size = max(m, t)
        sq = np.zeros((size, size))  # dummy robots (rows >= m): zero cost (paper 3 §1)
        # Dummy tasks (cols >= t, "no task"): one cost for all, 1 du above the dearest real
        # pair. Any column-constant cost leaves the optimum unchanged (every column is used);
        # zero would make the robots prefer the identical dummies and outbid each other for
        # them ε at a time (a price war of ~max|cost|/ε rounds without ε-scaling).
        sq[:, t:] = (float(c.max()) if c.size else 0.0) + 1.0
        sq[:m, :t] = c
        adj = np.zeros((size, size), dtype=bool)
        adj[:m, :m] = adjacency
        for d in range(m, size):  # dummy robot hosted by a real robot, linked to it only
            host = (d - m) % m
            adj[d, host] = adj[host, d] = True
        _, col, rounds = distributed_auction(sq, adj, eps=self.eps)
        self.rounds += rounds
        self.last_rounds += rounds
        col = col[:m]
        rows = np.flatnonzero(col < t)  # a robot holding a dummy task gets no task
        return rows, keep[col[rows]]
