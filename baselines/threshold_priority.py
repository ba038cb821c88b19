"""``threshold_priority``: paper 2's allocation of tasks with priorities (Guerrero & Oliver).

Leaders and auction rounds are those of :mod:`baselines.coalition`, with segregation and
aggregation on. Here:

* ``workCapacity_i`` = the robot's load capacity (paper 2 §4), which is also its bid;
* the group threshold, eq. 1: ``TH_g = priority · taskWorkLoad / Σ workCapacity_i < TH``; the
  leader adds the highest bids until it holds; ``threshold = 0`` means no limit (every free
  robot of the component that bids joins);
* ``preemption=True`` adds the leader-to-leader negotiation of §3.2: a leader whose group
  still fails eq. 1 contracts robots from groups of equal or lower priority in its component.
  Group energy, eq. 2: ``E_g = GroupSize / TH_g``; a candidate bids eq. 3:
  ``B = workCapacity · E'_g2`` (``E'_g2`` = energy of the robot's current group without it);
  the highest bid moves only if eq. 4 holds:
  ``max(E_g1, E_g2) > O · max(E'_g1, E'_g2)`` (``O`` = ``overhead`` = 1.5), where g1 is the
  receiving group and primes are the energies after the move. Rounds go on until eq. 1 holds
  or no robot satisfies eq. 4. Leaders are never moved.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Annotated

import numpy as np
from pydantic import Field

from baselines.base import Flag, Integer, Number, register
from baselines.coalition import Group, LeaderAuction
from mrta_env.snapshot import RobotView, Snapshot, TaskView

__all__ = ["ThresholdPriority", "group_threshold", "group_energy", "transfer_allowed"]


def group_threshold(priority: int, work_load: float, capacities: list[float]) -> float:
    """Paper 2, eq. 1: ``TH_g = priority · taskWorkLoad / Σ workCapacity_i`` (inf if empty)."""
    total = sum(capacities)
    return priority * work_load / total if total > 0 else float("inf")


def group_energy(size: int, th_g: float) -> float:
    """Paper 2, eq. 2: ``E_g = GroupSize / TH_g`` (0 for an empty or capacity-less group;
    inf when nothing is left to do)."""
    if size == 0 or th_g == float("inf"):
        return 0.0
    if th_g == 0:
        return float("inf")
    return size / th_g


def transfer_allowed(
    e_g1: float, e_g2: float, e_g1_new: float, e_g2_new: float, overhead: float
) -> bool:
    """Paper 2, eq. 4: ``max(E_g1, E_g2) > O · max(E'_g1, E'_g2)``."""
    return max(e_g1, e_g2) > overhead * max(e_g1_new, e_g2_new)


@register("threshold_priority")
class ThresholdPriority(LeaderAuction):
    """Paper 2's threshold-limited leader auction with optional preemption."""

    preset = "priorities"

    def __init__(
        self,
        threshold: Annotated[
            Number, Field(ge=0, le=1e6, description="a number 0 .. 1e6 (0 = no limit)")
        ] = 4.0,
        preemption: Flag = False,
        overhead: Annotated[
            Number, Field(ge=1, le=1e3, description="a number 1 .. 1000 (paper 2 uses 1.5)")
        ] = 1.5,
        aggregation_wait: Annotated[Integer, Field(ge=0, le=10**9)] = 300,
        segregation: Flag = True,
    ):
        super().__init__(aggregation_wait=aggregation_wait, segregation=segregation)
        self.threshold = threshold
        self.preemption = preemption
        self.overhead = overhead

    def work_capacity(self, robot: RobotView, task: TaskView, snap: Snapshot) -> float:
        return float(robot.load_capacity)  # paper 2 §4: workCapacity = load capacity (the bid)

    def bid_matrix(self, robots: Sequence[RobotView], snap: Snapshot) -> np.ndarray:
        """Every bid at once: each robot's load capacity for every slot (paper 2 §4); a
        subclass that changes :meth:`bid` or :meth:`work_capacity` is asked pair by pair."""
        cls = type(self)
        if (
            cls.bid is not LeaderAuction.bid
            or cls.work_capacity is not ThresholdPriority.work_capacity
        ):
            return super().bid_matrix(robots, snap)
        caps = np.array([float(r.load_capacity) for r in robots], dtype=float)
        return np.repeat(caps[:, None], len(snap.tasks), axis=1)

    def th_g(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        if type(self).work_capacity is ThresholdPriority.work_capacity:
            robots = snap.robots
            caps = [float(robots[m].load_capacity) for m in members]  # paper 2 §4
        else:
            caps = [self.work_capacity(snap.robots[m], task, snap) for m in members]
        return group_threshold(task.priority, task.remaining, caps)

    def satisfied(self, members: list[int], task: TaskView, snap: Snapshot) -> bool:
        if self.threshold == 0:  # TH = 0: eq. 1 not used, group size not limited
            return False
        return self.th_g(members, task, snap) < self.threshold  # paper 2, eq. 1

    def energy(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        return group_energy(len(members), self.th_g(members, task, snap))  # paper 2, eq. 2

    def need(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        return self.th_g(members, task, snap)

    def _need_is_local(self) -> bool:
        cls = type(self)
        return cls.need is ThresholdPriority.need and cls.th_g is ThresholdPriority.th_g

    def negotiate(self, snap: Snapshot) -> None:
        """Leader-to-leader negotiation with preemption (paper 2 §3.2)."""
        if not self.preemption:
            return
        cls = type(self)
        if (
            cls.work_capacity is ThresholdPriority.work_capacity
            and cls.th_g is ThresholdPriority.th_g
            and cls.energy is ThresholdPriority.energy
        ):
            self._negotiate_by_capacity(snap)
            return
        comps = snap.components
        moved = True
        budget = len(snap.robots) * max(1, len(self.groups))  # a guard; eq. 4 ends it first
        while moved and budget > 0:
            moved = False
            budget -= 1
            for g1 in sorted(
                self.groups.values(), key=lambda g: (-snap.tasks[g.slot].priority, g.slot)
            ):
                t1 = snap.tasks[g1.slot]
                if self.satisfied(g1.members, t1, snap):
                    continue
                e1 = self.energy(g1.members, t1, snap)
                e1_new_cache: dict[int, float] = {}
                best = None
                for g2 in self.groups.values():
                    t2 = snap.tasks[g2.slot]
                    # only from tasks of equal or lower priority, inside g1's component
                    if g2 is g1 or t2.priority > t1.priority:
                        continue
                    e2 = self.energy(g2.members, t2, snap)
                    for robot in g2.members:
                        if robot == g2.leader or comps[robot] != comps[g1.leader]:
                            continue
                        rest = [m for m in g2.members if m != robot]
                        e2_new = self.energy(rest, t2, snap)
                        r = snap.robots[robot]
                        # paper 2, eq. 3: B = workCapacity * E'_g2, "E'_g2 is the energy of the
                        # robot's group if this robot is selected" -- g2 is the robot's own
                        # (giving) group here; eq. 4 below is symmetric in g1 and g2, so the
                        # paper's other naming ("g2 the requesting group") changes nothing there
                        b = self.work_capacity(r, t1, snap) * e2_new
                        e1_new = e1_new_cache.setdefault(
                            r.load_capacity, self.energy(g1.members + [robot], t1, snap)
                        )
                        if not transfer_allowed(e1, e2, e1_new, e2_new, self.overhead):
                            continue  # paper 2, eq. 4
                        key = (b, -robot)
                        if best is None or key > best[0]:
                            best = (key, robot, g2)
                if best is not None:
                    _, robot, g2 = best
                    self._transfer(robot, g2, g1)
                    moved = True

    def _transfer(self, robot: int, giving: Group, requesting: Group) -> None:
        """Move ``robot`` from the ``giving`` group to the ``requesting`` one (paper 2 §3.3)."""
        giving.members.remove(robot)
        requesting.members.append(robot)
        self.group_of[robot] = requesting.uid
        self.stats.transfers += 1

    def _negotiate_by_capacity(self, snap: Snapshot) -> None:
        """:meth:`negotiate` when a work capacity is the robot's load capacity (paper 2 §4):
        the same rounds and the same transfers, with each group's energies from its size and
        its capacity total. Load capacities are integers, so every total is exact in any
        order and a group's total without a robot is its total less that robot's capacity;
        the robots of one group with the same capacity then bid alike (eq. 3) and pass or fail
        eq. 4 alike, and of those only the lowest index can win, so each group offers one
        candidate per capacity and component instead of every member."""
        comps = snap.components
        cap = [float(r.load_capacity) for r in snap.robots]
        totals: dict[int, float] = {}
        offers: dict[int, dict[int, dict[float, int]]] = {}

        def total(g: Group) -> float:
            if g.uid not in totals:
                totals[g.uid] = sum(cap[m] for m in g.members)
            return totals[g.uid]

        def offered(g: Group) -> dict[int, dict[float, int]]:
            # component -> capacity -> lowest index of a member that is not the leader
            if g.uid not in offers:
                out: dict[int, dict[float, int]] = {}
                for m in g.members:
                    if m != g.leader:
                        by_cap = out.setdefault(int(comps[m]), {})
                        if cap[m] not in by_cap or m < by_cap[cap[m]]:
                            by_cap[cap[m]] = m
                offers[g.uid] = out
            return offers[g.uid]

        giving_of: dict[tuple[int, int], tuple[float, list[tuple[float, int, float, float]]]] = {}

        def giving(
            g: Group, comp: int, candidates: dict[float, int]
        ) -> tuple[float, list[tuple[float, int, float, float]]]:
            # the giving group's energy, and per candidate its energy without it and its bid
            key = (g.uid, comp)
            if key not in giving_of:
                t = snap.tasks[g.slot]
                n, tot = len(g.members), total(g)
                bids = []
                for c, robot in candidates.items():
                    e_new = energy(n - 1, tot - c, t)
                    bids.append((c, robot, e_new, c * e_new))  # paper 2, eq. 3
                giving_of[key] = (energy(n, tot, t), bids)
            return giving_of[key]

        def energy(size: int, capacity: float, task: TaskView) -> float:
            # paper 2, eq. 2 with eq. 1 (the group's capacity total given)
            return group_energy(size, group_threshold(task.priority, task.remaining, [capacity]))

        moved = True
        budget = len(snap.robots) * max(1, len(self.groups))  # a guard; eq. 4 ends it first
        while moved and budget > 0:
            moved = False
            budget -= 1
            for g1 in sorted(
                self.groups.values(), key=lambda g: (-snap.tasks[g.slot].priority, g.slot)
            ):
                t1 = snap.tasks[g1.slot]
                if self.satisfied(g1.members, t1, snap):
                    continue
                n1, total1 = len(g1.members), total(g1)
                e1 = energy(n1, total1, t1)
                e1_new_of: dict[float, float] = {}
                c1 = int(comps[g1.leader])
                best = None
                for g2 in self.groups.values():
                    t2 = snap.tasks[g2.slot]
                    # only from tasks of equal or lower priority, inside g1's component
                    if g2 is g1 or t2.priority > t1.priority:
                        continue
                    candidates = offered(g2).get(c1)
                    if not candidates:
                        continue
                    e2, bids = giving(g2, c1, candidates)
                    for c, robot, e2_new, b in bids:
                        if c not in e1_new_of:
                            e1_new_of[c] = energy(n1 + 1, total1 + c, t1)
                        e1_new = e1_new_of[c]
                        if not transfer_allowed(e1, e2, e1_new, e2_new, self.overhead):
                            continue  # paper 2, eq. 4
                        key = (b, -robot)
                        if best is None or key > best[0]:
                            best = (key, robot, g2)
                if best is not None:
                    _, robot, g2 = best
                    self._transfer(robot, g2, g1)
                    moved = True
                    for uid in (g1.uid, g2.uid):
                        totals.pop(uid, None)
                        offers.pop(uid, None)
                        for key in [k for k in giving_of if k[0] == uid]:
                            del giving_of[key]
