"""A typed, read-only view of the world for scripted policies (``env.unwrapped.snapshot()``).

Scripted allocation protocols (``baselines``) read only this view: the robots, the task slots,
what each robot knows and the communication graph. Every array is a read-only copy, so a policy
can never change the world except through the env's actions.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from mrta_env import task_kinds
from mrta_env.geometry import driven_distance
from mrta_env.kernel import STATUS_NAMES, RobotFloat, RobotInt, TaskFloat, TaskInt

__all__ = ["RobotView", "TaskView", "Snapshot", "take_snapshot"]


@dataclass(frozen=True)
class RobotView:
    """One robot. ``assignment`` is the task slot it serves, or ``None``."""

    index: int
    x: float
    y: float
    vx: float
    vy: float
    radius: float
    load_capacity: int
    speed: float
    load: int
    status: str
    """One of ``idle``, ``to_task``, ``loading``, ``to_depot``, ``unloading``."""
    assignment: int | None
    component: int
    """Connected component of the comm graph (all 0 with perfect communication)."""
    needs_decision: bool


@dataclass(frozen=True)
class TaskView:
    """One task slot (an object present now). ``active`` is false once a task that does not
    respawn is finished; ``uid`` changes whenever the slot holds a new object."""

    slot: int
    uid: int
    kind: str
    active: bool
    x: float
    y: float
    size: float
    weight: int
    remaining: int
    """Weight still lying at the object."""
    in_transit: int
    """Weight loaded by robots and not yet unloaded."""
    delivered: int
    priority: int
    deadline: int | None
    appear: int
    found: int | None
    """Tick the team first saw it (its appearance when tasks are known)."""
    depot_distance: float
    coalition: tuple[int, ...]
    """Robots assigned to it now."""

    @property
    def open(self) -> bool:
        """The task can be served: present (``active``) with weight still at the object."""
        return self.active and self.remaining > 0

    @property
    def task_kind(self) -> task_kinds.TaskKind:
        """The registered kind of this task (:mod:`mrta_env.task_kinds`)."""
        return task_kinds.get(self.kind)


@dataclass(frozen=True)
class Snapshot:
    """The world at one tick."""

    tick: int
    ticks: int
    """Episode length (``world.ticks``)."""
    arena: tuple[float, float]
    depot: tuple[float, float]
    depot_radius: float
    reach: float
    """How far (du) beyond touching a robot loads at an object or unloads at the depot."""
    known_tasks: bool
    sensor_range: float
    comm_range: float | None
    robots: tuple[RobotView, ...]
    tasks: tuple[TaskView, ...]
    known: np.ndarray
    """``(n_robots, n_slots)`` bool: robot i knows task slot k."""
    positions: np.ndarray
    """``(n_robots, 2)`` robot positions."""
    task_positions: np.ndarray
    """``(n_slots, 2)`` task positions."""
    components: np.ndarray
    """``(n_robots,)`` comm-graph component labels."""
    links: np.ndarray
    """``(m, 2)`` robot index pairs within ``comm_range``."""

    @property
    def open_tasks(self) -> np.ndarray:
        """``(n_slots,)`` bool: :attr:`TaskView.open` of every slot."""
        return np.array([t.open for t in self.tasks], dtype=bool)

    @property
    def servable(self) -> np.ndarray:
        """``(n_robots, n_slots)`` bool: robot i knows task slot k and it is open (the rule
        every allocation protocol serves by)."""
        return self.known & self.open_tasks[None, :]

    def driven_distance(self, robot: RobotView, task: TaskView) -> float:
        """The distance ``robot`` drives between loading at ``task`` and unloading at the
        depot (paper 1 eq. 2's ``d``; :func:`mrta_env.geometry.driven_distance`)."""
        return driven_distance(
            task.depot_distance, self.depot_radius, task.size, robot.radius, self.reach
        )

    def same_component(self, a: int, b: int) -> bool:
        """Whether robots ``a`` and ``b`` can exchange messages (multi-hop)."""
        return bool(self.components[a] == self.components[b])

    def component_members(self, robot: int) -> np.ndarray:
        """Indices of the robots in ``robot``'s connected component."""
        return np.flatnonzero(self.components == self.components[robot])


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.flags.writeable = False
    return a


_new = object.__new__
_ROBOT_FIELDS = tuple(f.name for f in fields(RobotView))
_TASK_FIELDS = tuple(f.name for f in fields(TaskView))


def _views(cls: type, names: tuple[str, ...], columns: list[list[Any]]) -> tuple[Any, ...]:
    """One frozen ``cls`` per row of ``columns`` (one list per field of ``names``, in field
    order), equal field by field to ``cls(*row)``. The generated ``__init__`` of a frozen
    dataclass sets every field through ``object.__setattr__``; filling the instance dict at
    once costs half as much, which is most of a snapshot at a thousand robots."""
    out = []
    append = out.append
    for row in zip(*columns, strict=True):
        view = _new(cls)
        view.__dict__.update(zip(names, row, strict=True))
        append(view)
    return tuple(out)


def _none_below_zero(values: np.ndarray) -> list[int | None]:
    """``values`` as Python ints, ``None`` where negative."""
    return [None if v < 0 else v for v in values.tolist()]


def take_snapshot(world) -> Snapshot:  # world: mrta_env.world.World (kept untyped: no cycle)
    """Build a :class:`Snapshot` of ``world`` now."""
    RF, RI, TF, TI = world.RF, world.RI, world.TF, world.TI
    n, K = world.n, world.K
    comps = world.comm_components()
    # each column as a Python list once (floats and ints already), not one numpy scalar per
    # robot and field
    task_of = RI[:, RobotInt.TASK]
    members: dict[int, list[int]] = {}
    assigned = np.flatnonzero(task_of >= 0)
    for i, a in zip(assigned.tolist(), task_of[assigned].tolist(), strict=True):
        members.setdefault(a, []).append(i)
    robots = _views(
        RobotView,
        _ROBOT_FIELDS,
        [
            list(range(n)),
            RF[:, RobotFloat.X].tolist(),
            RF[:, RobotFloat.Y].tolist(),
            RF[:, RobotFloat.VX].tolist(),
            RF[:, RobotFloat.VY].tolist(),
            RF[:, RobotFloat.RADIUS].tolist(),
            RI[:, RobotInt.CAPACITY].tolist(),
            RF[:, RobotFloat.SPEED].tolist(),
            RI[:, RobotInt.LOAD].tolist(),
            [STATUS_NAMES[s] for s in RI[:, RobotInt.STATUS].tolist()],
            _none_below_zero(task_of),
            np.asarray(comps).tolist(),
            (RI[:, RobotInt.NEEDS_DECISION] != 0).tolist(),
        ],
    )
    depot_distance = np.hypot(
        TF[:, TaskFloat.X] - world.depot[0], TF[:, TaskFloat.Y] - world.depot[1]
    )
    tasks = _views(
        TaskView,
        _TASK_FIELDS,
        [
            list(range(K)),
            TI[:, TaskInt.UID].tolist(),
            [world.kind.name] * K,
            (TI[:, TaskInt.ACTIVE] != 0).tolist(),
            TF[:, TaskFloat.X].tolist(),
            TF[:, TaskFloat.Y].tolist(),
            TF[:, TaskFloat.SIZE].tolist(),
            TI[:, TaskInt.WEIGHT].tolist(),
            TI[:, TaskInt.REMAINING].tolist(),
            TI[:, TaskInt.IN_TRANSIT].tolist(),
            TI[:, TaskInt.DELIVERED].tolist(),
            TI[:, TaskInt.PRIORITY].tolist(),
            _none_below_zero(TI[:, TaskInt.DEADLINE]),
            TI[:, TaskInt.APPEAR].tolist(),
            _none_below_zero(TI[:, TaskInt.FOUND]),
            depot_distance.tolist(),
            [tuple(members.get(k, ())) for k in range(K)],
        ],
    )
    w = world.cfg.world
    return Snapshot(
        tick=world.tick,
        ticks=w.ticks,
        arena=(world.width, world.height),
        depot=(float(world.depot[0]), float(world.depot[1])),
        depot_radius=world.depot_radius,
        reach=float(w.reach),
        known_tasks=w.known_tasks,
        sensor_range=w.sensor_range,
        comm_range=w.comm_range,
        robots=robots,
        tasks=tasks,
        known=_ro(world.known > 0),
        positions=_ro(world.positions),
        task_positions=_ro(world.task_positions),
        components=_ro(comps),
        links=_ro(world.comm_links() if w.comm_range is not None else np.zeros((0, 2), int)),
    )
