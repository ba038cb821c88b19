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
from baselines.coalition import LeaderAuction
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
                    g2.members.remove(robot)
                    g1.members.append(robot)
                    self.group_of[robot] = g1.uid
                    self.stats.transfers += 1
                    moved = True
