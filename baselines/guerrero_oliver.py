"""``guerrero_oliver``: the deadline auction of paper 1 (Guerrero & Oliver), with or without
the physical-interference term in the group utility.

Leaders and auction rounds are those of :mod:`baselines.coalition`. Here:

* a robot's work capacity is paper 1 eq. 2 (:meth:`GuerreroOliver.work_capacity`; every rule
  reads it from one table per snapshot, :meth:`GuerreroOliver.capacity_table`, which a
  subclass may override to supply other capacities, e.g. a learned utility), and by
  default it bids it (:meth:`LeaderAuction.bid`; a learned bid only changes the ranking):
  ``C_i V_i / (2 (C_i V_i + d))`` with ``d`` the distance it drives between loading at the
  object and unloading at the depot (the centre-to-centre distance less where it stops at each
  end: ``Snapshot.driven_distance``; the paper's ``d`` is "the distance between object and
  delivery point" for point robots);
* the leader adds the highest bids until the group can meet the deadline, eq. 1:
  ``DL_g = taskWorkLoad / groupCapacity <= DL`` (``taskWorkLoad`` = weight still at the
  object, "calculated by the leader"; no deadline: no such stop). ``DL`` is read two ways:
  ``deadline_mode="full"`` (default) = the deadline value itself, the paper's literal "DL is
  the deadline of the task"; ``deadline_mode="remaining"`` (this project's reading, not the
  paper's) = ticks left before the deadline, so the group "is able to reach its deadline" also
  for a task that waited for free robots (the two agree when a task is auctioned as it
  appears). A task
  already past its deadline can never meet eq. 1 with ``remaining``: its leader keeps
  recruiting (up to the interference cap, if any), as the paper's robots "continue their
  execution until the object is fully transported";
* ``interference="none"``: ``groupCapacity = Σ workCapacity_i``;
  ``"polynomial"``: eq. 3-4, ``Σ workCapacity_i - I(N)``, and the leader only adds a robot
  that raises group capacity: its marginal utility (eq. 5) is
  ``workCapacity_N - (α (2N - 1) + β)`` (eq. 6 prints ``- β``; the algebra of eq. 4 gives
  ``+ β``, implemented here);
  ``"exponential"``: eq. 7, ``Σ workCapacity_i (1 - e^{p(N)})``, same admission rule.

α, β, γ come from ``model``: ``"default"`` = the model fitted on this world and shipped in
``configs/models/interference_default.yaml``; ``"paper"`` = paper 1's Table 1 (measured in the
authors' simulator); or a path to a model file written by ``mrta fit-interference``. Explicit
``alpha``, ``beta``, ``gamma`` (per 1000 ticks, as in Table 1) override the model for every
distance.

``intergroup`` (optional): ``"default"`` (the model shipped in
``configs/models/intergroup_default.yaml``) or the path of an inter-group model file
(:mod:`baselines.intergroup_model`, written by ``mrta fit-intergroup``): group capacity is
multiplied by the factor the model gives for the other groups formed now, the inter-group
utility of paper 1's framework (its future work).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from baselines.base import Number, Text, register
from baselines.coalition import LeaderAuction
from baselines.interference_model import (
    EXP_BOUND,
    PAPER_TABLE1,
    CoefficientTable,
    InterferenceModel,
    load_model,
)
from baselines.intergroup_model import direction, intergroup_from_spec
from mrta_env.config import shipped_file
from mrta_env.papers import work_capacity
from mrta_env.snapshot import RobotView, Snapshot, TaskView

__all__ = ["GuerreroOliver", "work_capacity", "work_capacity_table", "DEFAULT_MODEL_PATH"]

DEFAULT_MODEL_PATH = shipped_file("models", "interference_default")
#: an explicit interference coefficient (per 1000 ticks for I(N), dimensionless in eq. 7):
#: the bound of an exponential model's coefficients (:data:`EXP_BOUND`), so that both fits
#: take it
Coefficient = Annotated[Number, Field(ge=-EXP_BOUND, le=EXP_BOUND)]
OptionalCoefficient = Annotated[
    Coefficient | None,
    Field(description=f"a number -{EXP_BOUND:g} .. {EXP_BOUND:g}, or null (from the model)"),
]


def work_capacity_table(
    robots: Sequence[RobotView], tasks: Sequence[TaskView], snap: Snapshot
) -> np.ndarray:
    """Paper 1, eq. 2 for every robot of ``robots`` and task of ``tasks``, ``(len(robots),
    len(tasks))``: ``C V / (2 (C V + d))`` with ``d`` = :meth:`Snapshot.driven_distance`,
    computed with the same operations in the same order as :func:`work_capacity`, so each
    entry is the number it gives for that pair."""
    radius = np.array([r.radius for r in robots], dtype=float)[:, None]
    cv = (
        np.array([r.load_capacity for r in robots], dtype=float)
        * np.array([r.speed for r in robots], dtype=float)
    )[:, None]
    depot_distance = np.array([t.depot_distance for t in tasks], dtype=float)[None, :]
    size = np.array([t.size for t in tasks], dtype=float)[None, :]
    # mrta_env.geometry.driven_distance, term for term
    stop_depot = snap.depot_radius + radius + snap.reach
    stop_object = size + radius + snap.reach
    d = depot_distance - stop_depot - stop_object
    d = np.where(d > 0.0, d, 0.0)
    return cv / (2.0 * (cv + d))  # paper 1, eq. 2


@register("guerrero_oliver")
class GuerreroOliver(LeaderAuction):
    """Paper 1's leader auction with work-capacity bids and the deadline stop rule."""

    def __init__(
        self,
        interference: Literal["none", "polynomial", "exponential"] = "none",
        model: Annotated[
            Text, Field(description="'default', 'paper' or the path of a model file")
        ] = "default",
        alpha: OptionalCoefficient = None,
        beta: OptionalCoefficient = None,
        gamma: OptionalCoefficient = None,
        deadline_mode: Literal["full", "remaining"] = "full",
        intergroup: Annotated[
            Text | None,
            Field(description="'default', the path of an inter-group model file, or null"),
        ] = None,
    ):
        super().__init__()
        self.intergroup = None if intergroup is None else intergroup_from_spec(intergroup)
        self.deadline_mode = deadline_mode
        self.interference = interference
        explicit = [alpha, beta, gamma]
        if any(v is not None for v in explicit) and not all(v is not None for v in explicit):
            raise ValueError("give all of alpha, beta, gamma or none of them")
        given = [f"model={model!r}"] if model != "default" else []
        given += [
            f"{k}={v!r}"
            for k, v in zip(("alpha", "beta", "gamma"), explicit, strict=True)
            if v is not None
        ]
        if interference == "none" and given:
            raise ValueError(
                f"{', '.join(given)} has no effect with interference='none' (no interference "
                "term); drop it or use interference=polynomial or exponential"
            )
        if alpha is not None and model != "default":
            raise ValueError(
                f"model={model!r} and alpha, beta, gamma both given: the explicit coefficients "
                "would replace the model; give one of them"
            )
        if interference == "none":
            self.model: InterferenceModel | None = None
        elif alpha is not None:
            table = CoefficientTable(distances=[1.0], alpha=[alpha], beta=[beta], gamma=[gamma])
            self.model = InterferenceModel(
                description="explicit parameters",
                polynomial=table,
                exponential=table if interference == "exponential" else None,
            )
        elif model == "paper":
            self.model = PAPER_TABLE1
        else:
            path = DEFAULT_MODEL_PATH if model == "default" else Path(model)
            if not path.exists():
                raise ValueError(
                    f"model={model!r}: no model file at {path}; use 'default', 'paper' or the "
                    "path of a file written by `mrta fit-interference`"
                )
            self.model = load_model(path)
        if interference == "exponential" and self.model.exponential is None:
            raise ValueError(f"model={model!r} has no exponential fit; use interference=polynomial")

    def capacity_table(self, snap: Snapshot) -> np.ndarray:
        """The work capacity of every robot of ``snap`` for every task slot, ``(n_robots, K)``:
        the one table every rule of the auction reads (election, ranking, the eq. 1 stop rule,
        admission, aggregation), asked once per snapshot. Default: paper 1, eq. 2
        (:func:`work_capacity_table`). A subclass that overrides it supplies its own
        capacities (e.g. a learned utility); they must be finite and > 0."""
        return work_capacity_table(snap.robots, snap.tasks, snap)

    def work_capacity(self, robot: RobotView, task: TaskView, snap: Snapshot) -> float:
        """Paper 1, eq. 2, charged on the distance the robot drives between loading and
        unloading (:meth:`Snapshot.driven_distance`). Robots bid it (paper 1 §2): the default
        :meth:`LeaderAuction.bid`. With a :meth:`capacity_table` of a subclass: that table's
        entry for the pair."""
        if type(self).capacity_table is not GuerreroOliver.capacity_table:
            return float(self._capacities(snap)[robot.index, task.slot])
        return work_capacity(robot.load_capacity, robot.speed, snap.driven_distance(robot, task))

    def bid_matrix(self, robots: Sequence[RobotView], snap: Snapshot) -> np.ndarray:
        """Every bid at once: paper 1, eq. 2 over robots x task slots in one array operation,
        the same numbers :meth:`work_capacity` gives pair by pair (a subclass that changes
        :meth:`bid` or :meth:`work_capacity` is asked pair by pair)."""
        cls = type(self)
        if (
            cls.bid is not LeaderAuction.bid
            or cls.work_capacity is not GuerreroOliver.work_capacity
        ):
            return super().bid_matrix(robots, snap)
        return self._capacities(snap)[[r.index for r in robots]]

    def _capacities(self, snap: Snapshot) -> np.ndarray:
        """:meth:`capacity_table` of ``snap`` (paper 1, eq. 2 by default), asked once per
        snapshot: a snapshot never changes."""
        cached = getattr(self, "_capacity_table", None)
        if cached is None or cached[0] is not snap:
            if type(self).capacity_table is GuerreroOliver.capacity_table:
                table = work_capacity_table(snap.robots, snap.tasks, snap)
            else:
                table = np.asarray(self.capacity_table(snap), dtype=float)
                shape = (len(snap.robots), len(snap.tasks))
                if table.shape != shape:
                    raise ValueError(
                        f"{type(self).__name__}.capacity_table returned shape {table.shape}; "
                        f"expected (n_robots, K) = {shape}"
                    )
                if not (np.isfinite(table).all() and (table > 0).all()):
                    raise ValueError("work capacities must be finite numbers > 0")
            cached = (snap, table)
            self._capacity_table = cached
        return cached[1]

    def _term(self, kind: str, n: int, d: float) -> float:
        """The interference model's I(N) (``"interference"``), marginal I(N) - I(N-1)
        (``"marginal"``) or eq. 7 factor (``"exponential"``) at ``n`` robots and distance
        ``d``, remembered (the model is immutable)."""
        owner, cache = self.__dict__.get("_terms", (None, {}))
        if owner is not self.model or len(cache) > 100_000:
            owner, cache = self.model, {}  # a model set since, or a full cache: start again
            self._terms = (owner, cache)
        key = (kind, n, d)
        value = cache.get(key)
        if value is None:
            assert self.model is not None
            if kind == "interference":
                value = self.model.interference(n, d)
            elif kind == "marginal":
                value = self.model.marginal_interference(n, d)
            else:
                value = self.model.exponential_factor(n, d)
            cache[key] = value
        return value

    def group_capacity(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        """groupCapacity of ``members`` for ``task`` (paper 1, eq. 3 / eq. 7), times the
        inter-group factor with ``intergroup``."""
        cap = self._group_capacity(members, task, snap)
        return cap if self.intergroup is None else cap * self._intergroup_factor(task, snap)

    def _group_capacity(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        d = task.depot_distance
        if type(self).work_capacity is GuerreroOliver.work_capacity:
            # the same eq. 2 numbers, summed in the same order
            total = sum(self._capacities(snap)[members, task.slot].tolist())
        else:
            total = sum(self.work_capacity(snap.robots[m], task, snap) for m in members)
        n = len(members)
        if self.interference == "polynomial":
            return total - self._term("interference", n, d)  # eq. 3-4
        if self.interference == "exponential":
            return total * self._term("exponential", n, d)  # eq. 7
        return total

    # ------------------------------------------------------------------ inter-group utility

    def _intergroup_factor(self, task: TaskView, snap: Snapshot) -> float:
        """The model's factor for ``task``'s group given the other groups formed now."""
        others = [
            (len(g.members), snap.tasks[g.slot].depot_distance,
             direction(snap.tasks[g.slot].x, snap.tasks[g.slot].y, snap.depot))
            for g in self.groups.values() if g.slot != task.slot
        ]  # fmt: skip
        own = direction(task.x, task.y, snap.depot)
        return self.intergroup.factor(task.depot_distance, own, others)

    def satisfied(self, members: list[int], task: TaskView, snap: Snapshot) -> bool:
        # paper 1, eq. 1: DL_g = taskWorkLoad / groupCapacity <= DL
        if task.deadline is None:
            return False
        dl = task.deadline
        if self.deadline_mode == "remaining":
            dl -= snap.tick - task.appear
        if dl <= 0:
            return False  # no group meets it: the group capacity is not needed
        cap = self.group_capacity(members, task, snap)
        return cap > 0 and task.remaining / cap <= dl

    def admits(self, members: list[int], robot: RobotView, task: TaskView, snap: Snapshot) -> bool:
        if self.interference == "none":
            return True
        n = len(members) + 1
        if self.interference == "polynomial":
            # paper 1, eq. 5 with eq. 4: workCapacity_N - (α (2N - 1) + β) > 0
            marginal = self.work_capacity(robot, task, snap) - self._term(
                "marginal", n, task.depot_distance
            )
        else:  # paper 1, eq. 5 with eq. 7: groupCapacity(N) - groupCapacity(N - 1) > 0
            marginal = self.group_capacity(members + [robot.index], task, snap) - (
                self.group_capacity(members, task, snap)
            )
        return marginal > 0

    def need(self, members: list[int], task: TaskView, snap: Snapshot) -> float:
        cap = self.group_capacity(members, task, snap)
        return task.remaining / cap if cap > 0 else float("inf")

    def _need_is_local(self) -> bool:
        # the inter-group factor reads the other groups' sizes
        cls = type(self)
        return (
            self.intergroup is None
            and cls.need is GuerreroOliver.need
            and cls.group_capacity is GuerreroOliver.group_capacity
            and cls._group_capacity is GuerreroOliver._group_capacity
        )
