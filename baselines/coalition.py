"""Leader-based coalition formation shared by papers 1 and 2 (Guerrero & Oliver).

The protocol, as paper 2 §3.1 describes it (paper 1 §2 extends it with deadlines):

1. **Leader election.** A free robot that finds a task nobody leads tries to lead it (it
   senses the task itself; with known tasks every robot "finds" every task: it requests its
   nearest unled one). "There can only be one leader per task": the candidate
   first checks whether the task is assigned; if several robots request the same task, the
   *best* robot wins (highest bid for that task; ties: nearest, then lowest index). Whether a
   task is led is visible at the object itself, so this check needs no radio link; everything
   else below is a message and only travels inside a connected component of the comm graph.
2. **Auction rounds.** Every leader whose group does not yet satisfy its stop rule announces
   an auction to its component; each free robot there bids (the subclass's bid). The leader
   takes bids from the highest down while the stop rule is not met and the subclass admits
   the bidder. A robot picked by several leaders accepts one (its highest bid; ties: higher
   priority, then lower slot); leaders that lost picks auction again in the next round, until
   a round awards nothing.
3. **Group life.** The group works its task; when the task has no weight left it is dissolved
   at once. Optional *segregation* (a non-leader that finds an unled task by itself leaves to
   lead it) and *aggregation* (a robot free for ``aggregation_wait`` ticks joins the group
   of a leader in its component that needs it most) follow paper 2 §3.1.

Subclasses give the bid, the stop rule and the admission rule (paper 1: eq. 1-7; paper 2:
eq. 1-4), and may add leader-to-leader negotiation (paper 2 §3.2).
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated, Any, cast

import numpy as np
from pydantic import Field

from baselines.base import Flag, Integer, Policy
from mrta_env.actions import KEEP, release, serve
from mrta_env.snapshot import RobotView, Snapshot, TaskView

__all__ = ["Group", "LeaderAuction", "HEAP_KINDS"]

#: aggregation keeps one heap of group needs per kind of waiting robot (component and known
#: tasks) up to this many kinds; beyond, each robot compares the groups it may join
HEAP_KINDS = 16


@dataclass
class Group:
    """A work group: its task, its leader and its members (the leader included)."""

    uid: int
    slot: int
    leader: int
    members: list[int] = field(default_factory=list)


@dataclass
class ProtocolStats:
    """Counters of one episode."""

    transfers: int = 0
    """Robots moved between groups by leader-to-leader negotiation (paper 2 §3.2)."""


class LeaderAuction(Policy):
    """Base class of the leader/auction protocols; see the module docstring."""

    def __init__(
        self,
        aggregation_wait: Annotated[
            Annotated[Integer, Field(ge=0, le=10**9)] | None,
            Field(description="an integer 0 .. 1e9 (ticks), or null (no aggregation)"),
        ] = None,
        segregation: Flag = False,
    ):
        self.aggregation_wait = aggregation_wait
        self.segregation = segregation
        self.groups: dict[int, Group] = {}
        self.group_of: dict[int, int] = {}
        self.stats = ProtocolStats()
        self._bids = np.zeros((0, 0))

    # ------------------------------------------------------------------ subclass hooks

    def work_capacity(self, robot: RobotView, task: TaskView, snap: Snapshot) -> float:
        """What ``robot`` would contribute to ``task``'s group: the quantity the stop rule, the
        admission rule, aggregation and negotiation add up (paper 1 eq. 2, paper 2 §4)."""
        raise NotImplementedError

    def bid(self, robot: RobotView, task: TaskView, snap: Snapshot) -> float:
        """The value ``robot`` sends when ``task``'s leader auctions: it only *ranks* the
        candidates (elections and auctions); default: the robot's work capacity, as in the
        papers. A learned utility replaces it without touching the stop rule."""
        return self.work_capacity(robot, task, snap)

    def bid_matrix(self, robots: Sequence[RobotView], snap: Snapshot) -> np.ndarray:
        """Every bid of one decision at once: ``(len(robots), K)``, row ``i`` = the bids of
        ``robots[i]`` for every task slot. Called once per :meth:`act` with the free robots (so
        a network answers one call per decision); default: :meth:`bid` per pair."""
        out = np.empty((len(robots), len(snap.tasks)))
        for i, r in enumerate(robots):
            for t in snap.tasks:
                out[i, t.slot] = self.bid(r, t, snap)
        return out

    def satisfied(self, members: list[int], task: TaskView, snap: Snapshot) -> bool:
        """Whether a group of ``members`` meets its stop rule for ``task``."""
        raise NotImplementedError

    def admits(self, members: list[int], robot: RobotView, task: TaskView, snap: Snapshot) -> bool:
        """Whether the leader adds ``robot`` to ``members`` (default: always)."""
        return True

    def negotiate(self, snap: Snapshot) -> None:
        """Leader-to-leader negotiation after the auctions (default: none)."""

    # ------------------------------------------------------------------ episode

    def reset(self, env: Any) -> None:
        self.groups = {}
        self.group_of = {}
        self.stats = ProtocolStats()
        snap = env.unwrapped.snapshot()
        self._known = np.array(snap.known, copy=True)
        self._free_since = {r.index: snap.tick for r in snap.robots}

    def act(self, env: Any, bids: np.ndarray | None = None) -> dict[str, int]:
        """One decision: elections, auction rounds, negotiation, aggregation; the env actions.

        ``bids``, if given, is an ``(n_robots, K)`` array of every robot's bid for every task
        slot, used instead of :meth:`bid_matrix` (rows of robots already in a group are not
        read); the stop and admission rules still use :meth:`work_capacity`."""
        snap = env.unwrapped.snapshot()
        self._sync(snap)
        self._prepare(snap)
        if self.segregation:
            self._segregate(snap)
        self._set_bids(snap, bids)
        self._elect(snap)
        self._auction(snap)
        self.negotiate(snap)
        if self.aggregation_wait is not None:
            self._aggregate(snap)
        self._known = np.array(snap.known, copy=True)
        for r in snap.robots:
            if r.index in self.group_of:
                self._free_since.pop(r.index, None)
            else:
                self._free_since.setdefault(r.index, snap.tick)
        return self._actions(env, snap)

    # ------------------------------------------------------------------ steps

    def _set_bids(self, snap: Snapshot, bids: np.ndarray | None) -> None:
        """The bids of this decision: one :meth:`bid_matrix` call for the free robots (a robot
        is only asked while it is free, i.e. in elections and auctions), or the given array."""
        n, K = len(snap.robots), len(snap.tasks)
        if bids is not None:
            table = np.asarray(bids, dtype=float)
            if table.shape != (n, K):
                raise ValueError(f"bids has shape {table.shape}; expected (n_robots, K) = {(n, K)}")
        free = self._free(snap)
        rows_of = [r.index for r in free]
        if bids is None:
            table = np.full((n, K), np.nan)
            if free:
                rows = np.asarray(self.bid_matrix(free, snap), dtype=float)
                if rows.shape != (len(free), K):
                    raise ValueError(
                        f"{type(self).__name__}.bid_matrix returned shape {rows.shape} for "
                        f"{len(free)} robots and {K} task slots; expected {(len(free), K)}"
                    )
                table[rows_of] = rows
        if not np.isfinite(table[rows_of]).all():
            raise ValueError("bids must be finite numbers for every free robot and task slot")
        self._bids = table

    def _bid(self, robot: RobotView, task: TaskView) -> float:
        return float(self._bids[robot.index, task.slot])

    def _open(self, task: TaskView) -> bool:
        return task.open

    def _free(self, snap: Snapshot) -> list[RobotView]:
        return [r for r in snap.robots if r.index not in self.group_of]

    def _dissolve(self, uid: int) -> None:
        g = self.groups.pop(uid)
        for m in g.members:
            self.group_of.pop(m, None)

    def _leave(self, robot: int) -> None:
        uid = self.group_of.pop(robot)
        g = self.groups[uid]
        g.members.remove(robot)
        if robot == g.leader or not g.members:
            self._dissolve(uid)

    def _sync(self, snap: Snapshot) -> None:
        """Dissolve the groups whose task is finished or has no weight left (paper 2 §3.1:
        "when the task is finished, the working group is dissolved immediately")."""
        for uid, g in list(self.groups.items()):
            t = snap.tasks[g.slot]
            if t.uid != uid or not self._open(t):
                self._dissolve(uid)

    def _task_dist(self, robot: RobotView, task: TaskView) -> float:
        return float(np.hypot(robot.x - task.x, robot.y - task.y))

    def _prepare(self, snap: Snapshot) -> None:
        """The tables of one decision: every robot's distance to every task slot (the same
        numbers as :meth:`_task_dist`, one array operation) and which slots are open."""
        rx = np.array([r.x for r in snap.robots], dtype=float)
        ry = np.array([r.y for r in snap.robots], dtype=float)
        tx = np.array([t.x for t in snap.tasks], dtype=float)
        ty = np.array([t.y for t in snap.tasks], dtype=float)
        self._dist = np.hypot(rx[:, None] - tx[None, :], ry[:, None] - ty[None, :])
        self._openv = np.array([self._open(t) for t in snap.tasks], dtype=bool)

    def _free_mask(self, n: int) -> np.ndarray:
        mask = np.ones(n, dtype=bool)
        if self.group_of:
            mask[np.fromiter(self.group_of, dtype=np.int64, count=len(self.group_of))] = False
        return mask

    def _elect(self, snap: Snapshot) -> None:
        """Election rounds: each free robot requests its nearest known unled task; the best
        candidate of each task becomes its leader; the others, seeing the task now assigned,
        request their next task in the following round.

        Each round is one array operation over free robots x task slots: a robot's request is
        the first slot of least distance among those it may lead (:meth:`_may_lead`), a
        task's leader the first candidate by (highest bid, nearest, lowest index)."""
        n, K = len(snap.robots), len(snap.tasks)
        if not n or not K:
            return
        dist = self._dist
        may = self._may_lead_table(snap)
        while True:
            free = np.flatnonzero(self._free_mask(n))
            if not free.size:
                return
            unled = self._openv.copy()
            for g in self.groups.values():
                unled[g.slot] = False
            ok = may[free] & unled[None, :]
            asks = ok.any(axis=1)
            if not asks.any():
                return
            free, ok = free[asks], ok[asks]
            # the nearest unled task, ties to the lowest slot (the first minimum)
            target = np.where(ok, dist[free], np.inf).argmin(axis=1)
            for slot in np.unique(target).tolist():  # in slot order
                task = snap.tasks[slot]
                cands = free[target == slot]
                # "it will be assigned to the 'best' robot" (paper 2 §3.1)
                col = self._bids[cands, slot]
                best = int(cands[np.lexsort((cands, dist[cands, slot], -col))[0]])
                self.groups[task.uid] = Group(task.uid, slot, best, [best])
                self.group_of[best] = task.uid

    def _may_lead_table(self, snap: Snapshot) -> np.ndarray:
        """:meth:`_may_lead` for every robot and task slot, ``(n, K)`` bool."""
        if type(self)._may_lead is not LeaderAuction._may_lead:  # a subclass's own rule
            return np.array(
                [[self._may_lead(r, t, snap) for t in snap.tasks] for r in snap.robots],
                dtype=bool,
            ).reshape(len(snap.robots), len(snap.tasks))
        may = np.array(snap.known, dtype=bool)
        if not snap.known_tasks:
            may &= self._dist <= snap.sensor_range
        return may

    def _may_lead(self, robot: RobotView, task: TaskView, snap: Snapshot) -> bool:
        """ "When a robot finds a new task by itself, it will try to lead it" (paper 2 §3.1):
        with tasks found by sensing, only a robot that senses the task itself (within
        ``sensor_range``) may request it; knowing of it over the radio is not enough. With
        known tasks (paper 1 §6) every free robot knows, and may request, every task."""
        if not snap.known[robot.index, task.slot]:
            return False
        return snap.known_tasks or self._task_dist(robot, task) <= snap.sensor_range

    def _auction(self, snap: Snapshot) -> None:
        """Auction rounds. A group's first bidder (highest bid, nearest, lowest index) is
        found without sorting; a group that takes more ranks its bidders once per decision
        (one sort of the robots free then), and a round reads that ranking, restricted to the
        robots still free in the leader's component, only as far as the stop and admission
        rules take it."""
        comps = np.asarray(snap.components)
        n = len(snap.robots)
        dist = self._dist
        ranking: dict[int, np.ndarray] = {}
        while True:
            open_groups = [
                g for g in self.groups.values()
                if not self.satisfied(g.members, snap.tasks[g.slot], snap)
            ]  # fmt: skip
            if not open_groups:
                return
            offers: dict[int, list[tuple[float, int, int, Group]]] = {}
            free = self._free_mask(n)
            for g in open_groups:
                task = snap.tasks[g.slot]
                # announcement and bids travel only inside the leader's component
                eligible = free & (comps == comps[g.leader])
                if not eligible.any():
                    continue
                tentative = list(g.members)  # not satisfied: open_groups says so
                rest: list[int] | None = None  # the bidders after the first, ranked
                i = first = self._first_bidder(eligible, g.slot)
                taken = 0
                while True:
                    if taken:
                        if self.satisfied(tentative, task, snap):
                            break
                        if rest is None:
                            order = ranking.get(g.slot)
                            if order is None:
                                cands = np.flatnonzero(free)
                                col = self._bids[cands, g.slot]
                                order = cands[np.lexsort((cands, dist[cands, g.slot], -col))]
                                ranking[g.slot] = order
                            bidders = order[eligible[order]]
                            assert bidders[0] == first, "the first bidder heads the ranking"
                            ranked: list[int] = bidders[1:].tolist()
                            rest = ranked
                        if taken > len(rest):
                            break
                        i = rest[taken - 1]
                    if not self.admits(tentative, snap.robots[i], task, snap):
                        break  # bids are sorted: a lower one would not be admitted either
                    tentative.append(i)
                    value = float(self._bids[i, g.slot])
                    offers.setdefault(i, []).append((value, task.priority, -g.slot, g))
                    taken += 1
            if not offers:
                return
            for robot, choices in offers.items():
                _, _, _, g = max(choices, key=lambda c: c[:3])
                g.members.append(robot)
                self.group_of[robot] = g.uid

    def _first_bidder(self, eligible: np.ndarray, slot: int) -> int:
        """The best of the ``eligible`` robots for ``slot``: highest bid, then nearest, then
        lowest index (the head of the auction's ranking, without sorting)."""
        idx = np.flatnonzero(eligible)
        col = self._bids[idx, slot]
        idx = idx[col == col.max()]
        d = self._dist[idx, slot]
        return int(idx[d == d.min()][0])

    def _segregate(self, snap: Snapshot) -> None:
        """A non-leader that finds an unled task by itself leaves its group (paper 2 §3.1)."""
        led = np.zeros(len(snap.tasks), dtype=bool)
        for g in self.groups.values():
            led[g.slot] = True
        # a task it knows now and did not know at the last decision, within sensor range,
        # open and unled
        # (the stubs type a reduction over an axis as a scalar or an array: here an array)
        found = cast(
            np.ndarray,
            (
                np.asarray(snap.known, dtype=bool)
                & ~np.asarray(self._known, dtype=bool)
                & (self._dist <= snap.sensor_range)
                & (self._openv & ~led)[None, :]
            ).any(axis=1),
        )
        for robot, uid in list(self.group_of.items()):
            g = self.groups.get(uid)
            if g is None or robot == g.leader:
                continue
            if found[robot]:
                self._leave(robot)

    def _aggregate(self, snap: Snapshot) -> None:
        """A robot with no task for ``aggregation_wait`` ticks joins a group (paper 2 §3.1):
        it offers itself to the leaders of its component; the one whose group is furthest
        from its stop rule takes it (highest :meth:`need`, ties: lowest slot), robots in index
        order.

        A group's need is computed again only when it gains a robot (every group's, if
        :meth:`_need_is_local` says a need depends on the other groups too); robots that may
        join the same groups (same component, same known tasks) share a heap of the groups'
        needs, so a robot's choice costs a heap operation, not a pass over the groups."""
        groups = list(self.groups.values())
        if not groups:
            return
        waiting = np.array(
            [
                r.index
                for r in self._free(snap)
                if snap.tick - self._free_since.get(r.index, snap.tick) >= self.aggregation_wait
            ],
            dtype=np.int64,
        )
        if not waiting.size:
            return
        comps = np.asarray(snap.components)
        slots = np.array([g.slot for g in groups])
        lead_comp = comps[[g.leader for g in groups]]
        # which groups each waiting robot may join: its component's, of tasks it knows
        may = (comps[waiting][:, None] == lead_comp[None, :]) & np.asarray(snap.known)[waiting][
            :, slots
        ]
        if (may == may[:1]).all():  # one kind (one component, tasks known to all)
            kinds, kind_of = may[:1], np.zeros(len(waiting), dtype=np.int64)
        else:
            kinds, kind_of = np.unique(may, axis=0, return_inverse=True)
            kind_of = kind_of.reshape(-1)
        local = self._need_is_local()
        needs: dict[int, float] = {}  # group position -> its need now

        def need(j: int) -> float:
            if j not in needs:
                g = groups[j]
                needs[j] = self.need(g.members, snap.tasks[g.slot], snap)
            return needs[j]

        # per kind of robot, a heap of (-need, slot, group position, version): the top entry
        # whose version is the group's current one is the group a robot joins
        heaps: dict[int, list[tuple[float, int, int, int]]] = {}
        version = [0] * len(groups)
        use_heaps = local and len(kinds) <= HEAP_KINDS
        for w, r in enumerate(waiting.tolist()):
            kind = int(kind_of[w])
            options = np.flatnonzero(kinds[kind]).tolist()
            if not options:
                continue
            if use_heaps:
                heap = heaps.get(kind)
                if heap is None:
                    heap = [(-need(j), int(slots[j]), j, version[j]) for j in options]
                    heapq.heapify(heap)
                    heaps[kind] = heap
                while heap[0][3] != version[heap[0][2]]:
                    heapq.heappop(heap)  # an entry made before its group last changed
                best = heap[0][2]
            else:
                best = max(options, key=lambda j: (need(j), -int(slots[j])))
            g = groups[best]
            g.members.append(r)
            self.group_of[r] = g.uid
            if local:
                needs.pop(best, None)
            else:
                needs.clear()
            if use_heaps:
                version[best] += 1
                entry = (-need(best), int(slots[best]), best, version[best])
                for k, other in heaps.items():
                    if kinds[k][best]:
                        heapq.heappush(other, entry)

    def need(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        """How much a group still needs robots (for aggregation); default: work per member."""
        return task.remaining / max(1, len(members))

    def _need_is_local(self) -> bool:
        """Whether a group's :meth:`need` depends only on its own members and task (so that
        aggregation recomputes only the need of the group that gained a robot)."""
        return type(self).need is LeaderAuction.need

    def _actions(self, env: Any, snap: Snapshot) -> dict[str, int]:
        K = len(snap.tasks)
        actions = {}
        for agent in env.agents:
            i = env.unwrapped.agent_index[agent]
            uid = self.group_of.get(i)
            current = snap.robots[i].assignment
            if uid is not None:
                slot = self.groups[uid].slot
                actions[agent] = KEEP if current == slot else serve(slot)
            else:
                actions[agent] = KEEP if current is None else release(K)
        return actions
