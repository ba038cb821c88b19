"""The transport world: a pymunk arena with a depot, objects and robots.

The world knows nothing of agents, actions or rewards. Its allocation interface is tiny:
:meth:`World.assign` tells a robot which task slot to serve (or ``-1`` to release it) and
:meth:`World.run` advances time until an event needs a decision. The low-level behaviour that
carries out the trips (motor schemas) and the robot/task state machine run per tick in
:mod:`mrta_env.kernel`; physics is pymunk, in a fresh :class:`pymunk.Space` for every world
(:mod:`mrta_env.physics`); objects and robots are placed by :mod:`mrta_env.placement`. This
module is the episode: the packed arrays, the records, time, communication and the named
methods the env asks (docs/architecture.md).

One tick is one time unit; robots' speeds are du/tick and physics is stepped ``substeps`` times
per tick with ``dt = 1 / substeps`` (docs/world.md). What the kind of task changes (bodies,
placement, weight, the eq. 2 prediction) comes from :mod:`mrta_env.task_kinds`.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from mrta_env import kernel as kn
from mrta_env import observe as ob
from mrta_env import task_kinds
from mrta_env.config import ScenarioConfig
from mrta_env.geometry import driven_distance
from mrta_env.kernel import Flag, Param, RobotFloat, RobotInt, Status, TaskFloat, TaskInt
from mrta_env.papers import work_capacity
from mrta_env.physics import Physics
from mrta_env.placement import Planned, Spawner, place_robots
from mrta_env.records import TRAP_DISTANCE, TRAP_WINDOW, RobotRecord, TaskRecord, episode_metrics
from mrta_env.streams import EpisodeStreams, seed_from

if TYPE_CHECKING:
    import pymunk


def _compiled_tick(args: tuple) -> Callable[..., Any]:
    """:func:`mrta_env.kernel.tick` compiled for the types of ``args``, to be called without
    numba's dispatcher, which resolves the types of all 15 arguments on every call (about
    0.4 µs of the 11 µs a tick takes at 10 robots, ``mrta bench``). A world's arrays keep
    their types for its whole life, so a world looks its entry up once (numba keeps one
    compiled version per signature, so every world of one process shares it)."""
    import numba

    if not hasattr(kn.tick, "compile"):  # NUMBA_DISABLE_JIT: the kernel runs as Python
        return kn.tick
    return kn.tick.compile(tuple(numba.typeof(a) for a in args))


#: the compiled entry points of the between-tick helpers (:func:`_entry`), by function
_ENTRIES: dict[Callable[..., Any], Callable[..., Any]] = {}


def _entry(fn: Callable[..., Any], args: tuple) -> Callable[..., Any]:
    """``fn`` (a numba function of :mod:`mrta_env.kernel` or :mod:`mrta_env.observe`)
    compiled for the types of ``args``, to be called without numba's dispatcher (about
    0.2 µs a call, where the helpers themselves cost less). Only for helpers the world calls
    with its own arrays, whose types never change (a compiled entry point does not check
    them): one entry per function and process."""
    e = _ENTRIES.get(fn)
    if e is None:
        import numba

        # under NUMBA_DISABLE_JIT the helper runs as Python
        compile_ = getattr(fn, "compile", None)
        e = fn if compile_ is None else compile_(tuple(numba.typeof(a) for a in args))
        _ENTRIES[fn] = e
    return e


__all__ = ["World"]

_WANDER_POOL = 1024
#: motor-noise renewals drawn at once (:meth:`World._renew_noise`)
_NOISE_POOL = 32
#: the physics space is rebuilt from the world's arrays every this many ticks, in every
#: episode, copied or not: a copy taken at any tick replays from the last rebuild, so it
#: leaves the original untouched and continues exactly like it (:meth:`World.__getstate__`)
REBUILD_PERIOD = 500
#: a checkpoint is kept at every this many rebuilds (a copy replays at most
#: REBUILD_PERIOD * CHECKPOINT_EVERY ticks; rarer checkpoints cost a running world less)
CHECKPOINT_EVERY = 4
#: what a checkpoint does not copy
_NOT_CHECKPOINTED = frozenset({"_checkpoint", "_log", "_tick_fn"})
#: at most this many cells in the robots' neighbour grid
_MAX_GRID_CELLS = 1 << 20
# the columns and statuses World.assign reads, as plain ints
_TASK, _STATUS = int(RobotInt.TASK), int(RobotInt.STATUS)
_LOAD, _LOAD_SLOT = int(RobotInt.LOAD), int(RobotInt.LOAD_SLOT)
_IDLE, _TO_TASK = int(Status.IDLE), int(Status.TO_TASK)
_LOADING, _TO_DEPOT = int(Status.LOADING), int(Status.TO_DEPOT)


class World:
    """One episode of the world, built from a validated scenario.

    Parameters
    ----------
    cfg
        The scenario.
    streams
        The episode's random streams (:class:`~mrta_env.streams.EpisodeStreams` of the episode
        seed: the robots' placement, each task slot's objects, the motor noise and the
        exploration waypoints each draw from their own), or a generator to derive them from.
        A seed fixes the whole episode, and the objects and the noise do not depend on what
        the robots do.
    """

    def __init__(self, cfg: ScenarioConfig, streams: EpisodeStreams | np.random.Generator):
        self.cfg = cfg
        if isinstance(streams, np.random.Generator):
            streams = EpisodeStreams(seed_from(streams))
        self.streams = streams
        self._noise_rng = streams.noise()
        self._wander_rng = streams.waypoints()
        #: objects planned for a slot whose place is not clear yet (slot -> plan)
        self.pending: dict[int, Planned] = {}
        w = cfg.world
        self.width, self.height = float(w.arena[0]), float(w.arena[1])
        self.depot = np.array(w.depot.position, dtype=np.float64)
        self.depot_radius = float(w.depot.radius)
        self.collisions = w.collisions
        self.substeps = w.substeps
        self.tick = 0
        self.n = cfg.n_robots
        self.K = cfg.tasks.count
        self.kind = task_kinds.get(cfg.tasks.kind)
        self._next_uid = 0
        self.task_records: list[TaskRecord] = []  # finished tasks, in finishing order
        self._delivered_done = 0  # weight of the finished tasks
        self.had_event = False  # whether the last run() saw an event
        self.current: list[TaskRecord | None] = [None] * self.K
        self.weight_spawned = 0
        self.all_done_tick: int | None = None
        #: benchmarks set this to ``time.perf_counter_ns`` to accumulate the time spent in
        #: ``space.step`` (the physics floor) in :attr:`physics_ns`
        self.physics_timer = None
        self.physics_ns = 0
        #: set to ``time.perf_counter_ns`` (it then times the physics too), this also
        #: accumulates where the rest of a tick goes, at the cost of four clock reads a
        #: tick: the kernel call in :attr:`kernel_ns`, the periodic space rebuild (and
        #: checkpoint) in :attr:`rebuild_ns`, the handling of finished tasks and shared
        #: knowledge in :attr:`events_ns`
        self.parts_timer = None
        self.kernel_ns = 0
        self.rebuild_ns = 0
        self.events_ns = 0

        # --- robots ---
        n = self.n
        self.RF = np.zeros((n, len(RobotFloat)))
        self.RI = np.zeros((n, len(RobotInt)), dtype=np.int64)
        radius, cap, speed = [], [], []
        for g in cfg.robots:
            radius += [g.radius] * g.count
            cap += [g.load_capacity] * g.count
            speed += [g.speed] * g.count
        self.RF[:, RobotFloat.RADIUS] = radius
        self.RF[:, RobotFloat.SPEED] = speed
        self.RI[:, RobotInt.CAPACITY] = cap
        self.RI[:, RobotInt.TASK] = -1
        self.RI[:, RobotInt.LOAD_SLOT] = -1
        self.RI[:, RobotInt.NEEDS_DECISION] = 1
        self.RI[:, RobotInt.STILL_SINCE] = -1
        self.RF[:, RobotFloat.WAYPOINT_X] = -1.0

        # --- tasks ---
        self.TF = np.zeros((self.K, len(TaskFloat)))
        self.TI = np.zeros((self.K, len(TaskInt)), dtype=np.int64)
        self.TF[:, TaskFloat.SIZE] = cfg.tasks.size
        self.known = np.zeros((n, self.K), dtype=np.uint8)

        # --- parameters and switches for the kernel ---
        b = cfg.behaviour
        max_r = float(np.max(self.RF[:, RobotFloat.RADIUS]))
        cell = max(b.avoid_robot_range * max_r, 2.0 * max_r + 0.5, 1e-3)
        # a huge arena with tiny robots would need billions of cells: larger cells find the same
        # neighbours (every cell still spans the avoidance range), only more candidates per cell
        cell = max(cell, math.sqrt(self.width * self.height / _MAX_GRID_CELLS))
        self._wander_margin = min(10.0, 0.05 * min(self.width, self.height))
        P = np.zeros(len(Param))
        P[Param.WIDTH], P[Param.HEIGHT] = self.width, self.height
        P[Param.DEPOT_X], P[Param.DEPOT_Y] = self.depot
        P[Param.DEPOT_RADIUS] = self.depot_radius
        P[Param.REACH] = w.reach
        P[Param.GOAL_GAIN] = b.goal_gain
        P[Param.AVOID_ROBOT_GAIN] = b.avoid_robot_gain
        P[Param.AVOID_ROBOT_RANGE] = b.avoid_robot_range
        P[Param.AVOID_STATIC_GAIN] = b.avoid_static_gain
        P[Param.AVOID_STATIC_RANGE] = b.avoid_static_range
        P[Param.SENSOR_RANGE] = w.sensor_range
        P[Param.GRID_CELL] = cell
        P[Param.WAYPOINT_REACH] = self._wander_margin
        P[Param.TRAP_DISTANCE] = TRAP_DISTANCE
        P[Param.TRAP_WINDOW] = TRAP_WINDOW
        P[Param.ESCAPE_AFTER] = b.escape_after
        P[Param.ESCAPE_GAIN] = b.escape_gain
        P[Param.ESCAPE_TICKS] = b.escape_ticks
        F = np.zeros(len(Flag), dtype=np.bool_)
        F[Flag.COLLISIONS] = self.collisions
        F[Flag.KNOWN_TASKS] = w.known_tasks
        F[Flag.PERFECT_COMM] = w.comm_range is None
        F[Flag.FINISH_ON_REACH] = self.kind.finish_on_reach
        F[Flag.SOLID_TASKS] = self.kind.solid
        # limited communication and tasks found by sensing: knowledge travels every tick
        self._share_each_tick = w.comm_range is not None and not w.known_tasks
        self._explore = not w.known_tasks  # only exploring robots draw waypoints
        self.P, self.F = P, F
        self.grid_head = np.full(
            (max(1, math.ceil(self.width / cell)), max(1, math.ceil(self.height / cell))),
            -1,
            dtype=np.int64,
        )
        self.grid_next = np.full(n, -1, dtype=np.int64)
        self.wander = np.zeros((_WANDER_POOL, 2))
        self.wander_ptr = np.zeros(1, dtype=np.int64)
        self._refill_wander()
        self.physics = Physics(
            radius=self.RF[:, RobotFloat.RADIUS],
            arena=(self.width, self.height),
            depot=self.depot,
            depot_radius=self.depot_radius,
            box=2 * cfg.tasks.size if self.kind.solid else None,
            collisions=self.collisions,
            substeps=self.substeps,
        )

        # --- layout: tasks first (robots avoid them), then robots ---
        self.spawner = Spawner(cfg, self.kind, streams.task)
        for k in range(self.K):
            self._spawn(k, initial=True)
        self.RF[:, RobotFloat.X : RobotFloat.Y + 1] = place_robots(
            streams.placement(),
            self.RF[:, RobotFloat.RADIUS],
            (self.width, self.height),
            self.depot,
            self.depot_radius,
            self.task_positions,
            cfg.tasks.size * math.sqrt(2) if self.kind.solid else 0.0,
            self.collisions,
        )
        self.RF[:, RobotFloat.PREV_X] = self.RF[:, RobotFloat.X]
        self.RF[:, RobotFloat.PREV_Y] = self.RF[:, RobotFloat.Y]
        self._renew_noise()
        self.physics.build(self.positions, self.task_positions, keep_velocity=False)
        self._last_coalition = np.zeros(self.K, dtype=np.int64)
        self._changed = np.zeros(self.K, dtype=np.int64)  # record_coalitions' scratch
        self._log: list[tuple] = []
        self._checkpoint: dict | None = None
        self._rebuilt = 0  # tick of the last rebuild of the space
        self.record_coalitions()
        self._take_checkpoint()

    # ------------------------------------------------------------------ construction

    @property
    def space(self) -> pymunk.Space | None:
        """The episode's :class:`pymunk.Space` (``None`` without collisions)."""
        return self.physics.space

    def __getstate__(self) -> dict:
        """Pickle and ``copy.deepcopy`` support: a copy continues exactly like the original,
        and copying leaves the original exactly as if it had never been copied.

        Chipmunk keeps state that pickling does not carry faithfully: the contact impulses it
        caches between steps to warm-start the solver, and its spatial index, whose shape
        decides the order in which contacts are found and solved (an unpickled space continues
        differently from its original whenever bodies touch). So every world, copied or not,
        rebuilds its space from its arrays at every multiple of :data:`REBUILD_PERIOD` ticks
        and, at every :data:`CHECKPOINT_EVERY`-th rebuild, keeps a checkpoint of its state
        there, with the log of what it was asked since
        (assignments, decision flags taken, ticks run, placements). A copy carries the
        checkpoint and the log, not the present: it builds the same fresh space the original
        built at the checkpoint and replays the log, arriving bit for bit where the original
        is, in this process or another (the replay rebuilds the space where the original
        did). Cost: a copy replays at most ``REBUILD_PERIOD * CHECKPOINT_EVERY`` ticks; every
        world spends one space build per period and one state copy per checkpoint. Without
        collisions there is no space, and a copy is the present state itself.
        """
        if self.physics.space is None or self._checkpoint is None:
            state = self.__dict__.copy()
            state.pop("_tick_fn", None)
            state.pop("_checkpoint", None)
            state["_replay"] = None
            return state  # the physics drops its space (Physics.__getstate__)
        return {"_replay": (self._checkpoint, list(self._log))}

    def __setstate__(self, state: dict) -> None:
        replay = state.pop("_replay", None)
        if replay is None:
            self.__dict__.update(state)
            self._checkpoint = None
            self._log = []
            if self.physics.needs_build:
                self._rebuild_space()
            self._take_checkpoint()
            return
        checkpoint, log = replay
        self.__dict__.update(copy.deepcopy(checkpoint))
        self._rebuild_space()  # the space the original built at the checkpoint
        self._log = []
        self._checkpoint = checkpoint
        for entry in log:
            getattr(self, entry[0])(*entry[1:])

    def _take_checkpoint(self) -> None:
        """Keep a copy of the present state (the space excepted) and start a new log; the
        records of finished tasks and the (frozen) scenario never change, so the copy shares
        them."""
        state = {k: v for k, v in self.__dict__.items() if k not in _NOT_CHECKPOINTED}
        memo: dict[int, object] = {id(r): r for r in self.task_records}
        memo[id(self.cfg)] = self.cfg  # frozen: shared, not copied (a restore copies it)
        self._checkpoint = copy.deepcopy(state, memo)
        self._log = []

    def _rebuild_space(self) -> None:
        """A fresh space with every body where it is now (the behaviour's last velocities
        kept); see :meth:`__getstate__`."""
        self.physics.build(self.positions, self.task_positions, keep_velocity=True)

    def _refill_wander(self) -> None:
        m = self._wander_margin
        self.wander[:, 0] = self._wander_rng.uniform(m, self.width - m, _WANDER_POOL)
        self.wander[:, 1] = self._wander_rng.uniform(m, self.height - m, _WANDER_POOL)
        self.wander_ptr[0] = 0

    def _renew_noise(self) -> None:
        """Every robot's next motor-noise vector: ``noise_gain`` times the unit vector of an
        angle drawn uniformly from the noise stream, ``n`` angles per renewal.

        The angles of :data:`_NOISE_POOL` renewals are drawn, and their vectors computed, in
        one call (a generator's ``uniform`` of ``m * n`` values draws exactly the values of
        ``m`` calls of ``n``, and ``cos`` / ``sin`` act element by element on contiguous
        arrays either way), so the draws and the vectors are those of one renewal at a
        time, bit for bit, at a fraction of the cost."""
        pool, row = self.__dict__.get("_noise_pool"), self.__dict__.get("_noise_row", 0)
        if pool is None or row >= len(pool[0]):
            gain, n = self.cfg.behaviour.noise_gain, self.n
            ang = self._noise_rng.uniform(0.0, 2 * math.pi, _NOISE_POOL * n)
            pool = self._noise_pool = (
                (gain * np.cos(ang)).reshape(_NOISE_POOL, n),
                (gain * np.sin(ang)).reshape(_NOISE_POOL, n),
            )
            row = 0
        self.RF[:, RobotFloat.NOISE_X] = pool[0][row]
        self.RF[:, RobotFloat.NOISE_Y] = pool[1][row]
        self._noise_row = row + 1

    def _others(self, k: int) -> np.ndarray:
        """``(m, 2)``: the positions of the active objects of the slots other than ``k``."""
        active = self.TI[:, TaskInt.ACTIVE] == 1
        active[k] = False
        return self.task_positions[active]

    def _spawn(self, k: int, initial: bool = False) -> None:
        """Slot ``k``'s next object (:meth:`~mrta_env.placement.Spawner.plan`): it appears now
        if its place is clear of the other objects, else it waits (:attr:`pending`) until
        it is (:meth:`_appear_pending`)."""
        planned = self.spawner.plan(k, self._others(k), initial)
        if self.spawner.clear(planned.position, self._others(k)):
            self._appear(k, planned, initial)
        else:
            self.pending[k] = planned
            self.TI[k, TaskInt.ACTIVE] = 0
            self.known[:, k] = 0

    def _appear_pending(self) -> None:
        """Objects that waited for their place appear once it is clear (in slot order)."""
        for k in sorted(self.pending):
            planned = self.pending[k]
            if self.spawner.clear(planned.position, self._others(k)):
                del self.pending[k]
                self._appear(k, planned, initial=False)

    def _appear(self, k: int, planned: Planned, initial: bool) -> None:
        """Slot ``k``'s object appears: its row, its record and, after the start, its solid
        body moved there."""
        t = self.cfg.tasks
        p, weight, prio = planned.position, planned.weight, planned.priority
        self.TF[k, TaskFloat.X], self.TF[k, TaskFloat.Y] = p
        ti = self.TI[k]
        ti[TaskInt.ACTIVE] = 1
        ti[TaskInt.WEIGHT] = weight
        ti[TaskInt.REMAINING] = weight
        ti[TaskInt.DELIVERED] = 0
        ti[TaskInt.IN_TRANSIT] = 0
        ti[TaskInt.PRIORITY] = prio
        ti[TaskInt.DEADLINE] = -1 if t.deadline is None else t.deadline
        ti[TaskInt.APPEAR] = self.tick
        ti[TaskInt.SERVED] = -1
        ti[TaskInt.FINISHED] = 0
        ti[TaskInt.UID] = self._next_uid
        self._next_uid += 1
        self.weight_spawned += weight
        known_all = self.cfg.world.known_tasks
        self.known[:, k] = 1 if known_all else 0
        ti[TaskInt.FOUND] = self.tick if known_all else -1
        self.current[k] = TaskRecord(
            uid=int(ti[TaskInt.UID]),
            slot=k,
            priority=int(prio),
            weight=weight,
            deadline=t.deadline,
            appear=self.tick,
            x=float(p[0]),
            y=float(p[1]),
            depot_distance=float(np.hypot(*(p - self.depot))),
        )
        if not initial:
            self.physics.move_task(k, p)
            if known_all:
                self.RI[:, RobotInt.NEEDS_DECISION] = 1

    # ------------------------------------------------------------------ allocation interface

    def assign(self, robot: int, slot: int) -> None:
        """Make ``robot`` serve task ``slot`` (``-1``: release it; a carried load is still
        delivered first, so no weight is ever dropped)."""
        # plain ints: an IntEnum member costs a class-attribute lookup per use, and this runs
        # for every decision
        self._log.append(("assign", robot, slot))
        ri = self.RI[robot]
        if ri[_TASK] == slot:
            return  # already serving it: nothing to restart
        st = ri[_STATUS]
        ri[_TASK] = slot
        if slot < 0:
            if st == _TO_TASK or (st == _LOADING and ri[_LOAD] == 0):
                ri[_STATUS] = _IDLE
            elif st == _LOADING:
                ri[_STATUS] = _TO_DEPOT
        else:
            if st == _IDLE:
                ri[_STATUS] = _TO_TASK
            elif st == _LOADING and ri[_LOAD_SLOT] != slot:
                ri[_STATUS] = _TO_DEPOT if ri[_LOAD] > 0 else _TO_TASK

    def _assign_many(self, robots: np.ndarray, slots: np.ndarray) -> None:
        """:meth:`assign` ``(robots[j], slots[j])`` for every ``j`` in order, in one call;
        ``robots`` and ``slots`` are int64 arrays already checked (robots in ``0..n-1``,
        slots in ``-1..K-1``): the env's validated actions."""
        self._log.append(("_assign_many", robots, slots))
        _entry(kn.assign_robots, (self.RI, robots, slots))(self.RI, robots, slots)

    def place(
        self,
        robots: dict[int, tuple[float, float]] | None = None,
        objects: dict[int, tuple[float, float]] | None = None,
        loads: dict[int, tuple[int, int]] | None = None,
        remaining: dict[int, int] | None = None,
    ) -> None:
        """Put robots and objects where given: a set-up aid for tests and hand-built
        allocation instances (``env.unwrapped.world.place(...)`` after ``reset``).

        ``robots``: robot -> ``(x, y)``; ``objects``: active slot -> ``(x, y)``; ``loads``:
        robot -> ``(slot, units)``: the robot carries ``units`` of that object towards the
        depot (they leave the object's remaining weight, as a loading would); ``remaining``:
        slot -> the weight still lying at the object. Positions must lie in the arena; the
        physics space is rebuilt with every body where it now is (Chipmunk's contact cache
        starts empty, as at a reset)."""
        self._log.append(
            (
                "place",
                *(None if d is None else dict(d) for d in (robots, objects, loads, remaining)),
            )
        )
        w, h = self.width, self.height

        def inside(what: str, key: int, xy: tuple[float, float]) -> tuple[float, float]:
            x, y = float(xy[0]), float(xy[1])
            if not (0.0 <= x <= w and 0.0 <= y <= h and math.isfinite(x + y)):
                raise ValueError(f"place: {what} {key} at ({x:g}, {y:g}) is outside the arena")
            return x, y

        for i, xy in (robots or {}).items():
            self.RF[i, RobotFloat.X], self.RF[i, RobotFloat.Y] = inside("robot", i, xy)
        self.RF[:, RobotFloat.PREV_X] = self.RF[:, RobotFloat.X]
        self.RF[:, RobotFloat.PREV_Y] = self.RF[:, RobotFloat.Y]
        for k, xy in (objects or {}).items():
            if not self.TI[k, TaskInt.ACTIVE]:
                raise ValueError(f"place: task slot {k} holds no object")
            x, y = inside("object", k, xy)
            self.TF[k, TaskFloat.X], self.TF[k, TaskFloat.Y] = x, y
            rec = self.current[k]
            if rec is not None:
                rec.x, rec.y = x, y
                rec.depot_distance = float(math.hypot(x - self.depot[0], y - self.depot[1]))
        for k, left in (remaining or {}).items():
            ti = self.TI[k]
            if not 0 <= left <= ti[TaskInt.WEIGHT] - ti[TaskInt.DELIVERED] - ti[TaskInt.IN_TRANSIT]:
                raise ValueError(f"place: slot {k} cannot have {left} weight units left")
            ti[TaskInt.REMAINING] = left
        for i, (k, units) in (loads or {}).items():
            ti, ri = self.TI[k], self.RI[i]
            if ri[_LOAD] or not 0 < units <= min(ri[RobotInt.CAPACITY], ti[TaskInt.REMAINING]):
                raise ValueError(f"place: robot {i} cannot carry {units} units of slot {k}")
            ri[_LOAD], ri[_LOAD_SLOT], ri[_TASK], ri[_STATUS] = units, k, k, _TO_DEPOT
            ti[TaskInt.REMAINING] -= units
            ti[TaskInt.IN_TRANSIT] += units
            if ti[TaskInt.SERVED] < 0:
                ti[TaskInt.SERVED] = self.tick
        self.physics.build(self.positions, self.task_positions, keep_velocity=False)
        self.record_coalitions()

    def can_serve(self) -> np.ndarray:
        """``(n, K)`` bool: slot k is active, known to robot i and has work left."""
        open_ = (self.TI[:, TaskInt.ACTIVE] == 1) & (self.TI[:, TaskInt.REMAINING] > 0)
        return (self.known > 0) & open_[None, :]

    def record_coalitions(self) -> None:
        """Log the coalition size of every task whose number of assigned robots changed."""
        self._log.append(("record_coalitions",))
        args = (self.RI, np.empty(self.K, np.int64), self._last_coalition, self._changed)
        m = _entry(kn.count_coalitions, args)(*args)
        sizes = args[1]
        if m:
            for k in self._changed[:m].tolist():
                rec = self.current[k]
                if rec is not None:
                    rec.coalition.append((self.tick, int(sizes[k])))
        self._last_coalition = sizes

    def coalition_sizes(self) -> np.ndarray:
        """``(K,)`` int64: the number of robots assigned to each task slot."""
        sizes = np.empty(self.K, dtype=np.int64)
        args = (self.RI, sizes, sizes, self._changed)
        _entry(kn.count_coalitions, args)(*args)
        return sizes

    # ------------------------------------------------------------------ communication

    def comm_components(self) -> np.ndarray:
        """Connected-component label of every robot in the comm graph (all 0 when perfect)."""
        cr = self.cfg.world.comm_range
        if cr is None:
            return np.zeros(self.n, dtype=np.int64)
        pairs = self.comm_links()
        if len(pairs) == 0:
            return np.arange(self.n, dtype=np.int64)
        g = csr_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(self.n, self.n))
        _, labels = connected_components(g, directed=False)
        return labels.astype(np.int64)

    def comm_links(self) -> np.ndarray:
        """``(m, 2)`` robot index pairs within ``comm_range`` (every pair when perfect)."""
        cr = self.cfg.world.comm_range
        if cr is None:
            i, j = np.triu_indices(self.n, 1)
            return np.stack([i, j], axis=1)
        tree = cKDTree(self.positions)
        return tree.query_pairs(cr, output_type="ndarray")

    def share_knowledge(self) -> bool:
        """Robots in one connected component pool what they know of the tasks (multi-hop);
        a robot that learns of a task this way needs a decision. Returns whether anyone
        learned something. (With perfect communication the kernel shares at discovery.)"""
        if self.cfg.world.known_tasks:
            return False
        labels = self.comm_components()
        pooled = np.zeros((labels.max() + 1, self.K), dtype=np.uint8)
        np.maximum.at(pooled, labels, self.known)
        new = pooled[labels]
        learned = np.any(new != self.known, axis=1)
        if not learned.any():
            return False
        self.known[:] = new
        self.RI[learned, RobotInt.NEEDS_DECISION] = 1
        return True

    # ------------------------------------------------------------------ time

    def run(self, max_ticks: int, stop_on_event: bool = True) -> int:
        """Advance up to ``max_ticks`` ticks (not past the episode's end); with
        ``stop_on_event`` stop after the first tick in which a robot needs a decision.
        Returns the number of ticks advanced."""
        end = min(self.tick + max_ticks, self.cfg.world.ticks)
        start = self.tick
        noise_period = self.cfg.behaviour.noise_period
        physics = self.physics
        RF, RI, TF, TI, known = self.RF, self.RI, self.TF, self.TI, self.known
        P, F = self.P, self.F
        vel, wander, wptr = physics.vel, self.wander, self.wander_ptr
        gh, gn = self.grid_head, self.grid_next
        body_pos = physics.body_pos
        tick_fn = self.__dict__.get("_tick_fn")
        if tick_fn is None:
            tick_fn = self._tick_fn = _compiled_tick(
                (RF, RI, TF, TI, known, P, F, body_pos, 2, vel, wander, wptr, gh, gn, self.tick)
            )
        parts = self.parts_timer
        timer = self.physics_timer if parts is None else parts
        step = physics.step if physics.space is not None else None
        share = self._share_each_tick
        explore = self._explore
        tick = self.tick
        logged = tick  # ticks from here on go into the log (a rebuild starts a new one)
        carried = False  # whether this call had seen an event when its logged part began
        self.had_event = False
        due = tick  # the next tick that rebuilds the space or renews the noise (or later)
        while tick < end:
            if tick >= due:  # no tick before it is a multiple of either period
                if tick % REBUILD_PERIOD == 0 and step is not None and self._rebuilt < tick:
                    t0 = 0 if parts is None else parts()
                    if tick > logged:
                        self._log.append(("_replay_ticks", tick - logged, carried))
                    RF[:, RobotFloat.X] = body_pos[0 : 2 * self.n : 2]
                    RF[:, RobotFloat.Y] = body_pos[1 : 2 * self.n : 2]
                    self._rebuild_space()
                    self._rebuilt = tick
                    if tick % (REBUILD_PERIOD * CHECKPOINT_EVERY) == 0:
                        self._take_checkpoint()
                    logged, carried = tick, self.had_event
                    vel, body_pos, step = physics.vel, physics.body_pos, physics.step
                    if parts is not None:
                        self.rebuild_ns += parts() - t0
                if tick % noise_period == 0:
                    self._renew_noise()
                due = min(
                    tick - tick % REBUILD_PERIOD + REBUILD_PERIOD,
                    tick - tick % noise_period + noise_period,
                )
            if explore and wptr[0] > _WANDER_POOL // 2:
                self._refill_wander()
            if parts is None:
                ev = tick_fn(
                    RF, RI, TF, TI, known, P, F, body_pos, 2, vel, wander, wptr, gh, gn, tick
                )
            else:
                t0 = parts()
                ev = tick_fn(
                    RF, RI, TF, TI, known, P, F, body_pos, 2, vel, wander, wptr, gh, gn, tick
                )
                self.kernel_ns += parts() - t0
            if step is not None:
                if timer is None:
                    step()
                else:
                    self.physics_ns += step(timer)
            tick += 1
            self.tick = tick
            if parts is not None:
                t0 = parts()
            if share and self.share_knowledge():
                ev |= kn.EV_SEEN
            if ev:
                self.had_event = True
                if ev & kn.EV_FINISH:
                    self._finish_tasks()
            if parts is not None:
                self.events_ns += parts() - t0
            if ev and stop_on_event:
                break
        if step is not None:  # positions after the last physics step, for views and checks
            RF[:, RobotFloat.X] = body_pos[0 : 2 * self.n : 2]
            RF[:, RobotFloat.Y] = body_pos[1 : 2 * self.n : 2]
        if self.tick > logged:
            self._log.append(("_replay_ticks", self.tick - logged, carried))
        return self.tick - start

    def _replay_ticks(self, ticks: int, carried: bool) -> None:
        """Run exactly ``ticks`` ticks, as a run that the log recorded did (``carried``: that
        run had seen an event before this part of it)."""
        self.run(ticks, stop_on_event=False)
        self.had_event = self.had_event or carried
        self._log[-1] = ("_replay_ticks", ticks, carried)

    def _finish_tasks(self) -> None:
        for k in map(int, np.flatnonzero(self.TI[:, TaskInt.FINISHED] == 1)):
            rec = self.current[k]
            rec.finish = self.tick
            ti = self.TI[k]
            rec.found = None if ti[TaskInt.FOUND] < 0 else int(ti[TaskInt.FOUND])
            rec.served = None if ti[TaskInt.SERVED] < 0 else int(ti[TaskInt.SERVED])
            self.task_records.append(rec)
            self._delivered_done += rec.weight
            self.current[k] = None
            ti[TaskInt.FINISHED] = 0
            if self.cfg.tasks.respawn:
                self._spawn(k)
            else:
                ti[TaskInt.ACTIVE] = 0
                self.known[:, k] = 0
        if self.pending:
            self._appear_pending()
        if not np.any(self.TI[:, TaskInt.ACTIVE]) and not self.pending:
            self.all_done_tick = self.tick
        self._last_coalition = self.coalition_sizes()

    # ------------------------------------------------------------------ what the env asks

    def take_decision_flags(self) -> np.ndarray:
        """``(n,)`` bool: which robots need a decision (freed, or saw a new task) since the
        flags were last taken; clears them."""
        self._log.append(("take_decision_flags",))
        needs = np.empty(self.n, dtype=np.bool_)
        _entry(kn.take_flags, (self.RI, needs))(self.RI, needs)
        return needs

    def total_distance(self) -> float:
        """Distance travelled by the whole team so far (du)."""
        return float(self.RF[:, RobotFloat.DISTANCE].sum())

    def observe(self, prm: np.ndarray, nearby: int, obs: np.ndarray, mask: np.ndarray) -> None:
        """Fill every robot's observation and action mask in place (:func:`observe.observe`)."""
        ob.observe(
            self.RF, self.RI, self.TF, self.TI, self.known, self.coalition_sizes(), prm,
            nearby, obs, mask,
        )  # fmt: skip

    def observations(self, nearby: int) -> tuple[np.ndarray, np.ndarray, int]:
        """Every robot's observation ``(n, D)`` float32 and action mask ``(n, K + 2)`` int8,
        in fresh arrays, with ``nearby`` robots listed (:func:`observe.observe_counted`: the
        env's observations, the arena normalised as :func:`observe.observe` says), and
        :attr:`weight_delivered`, all in one pass."""
        prm = self.__dict__.get("_obs_prm")
        if prm is None:
            prm = self._obs_prm = np.zeros(ob.N_O)
            prm[[ob.OW, ob.OH, ob.ODX, ob.ODY]] = self.width, self.height, *self.depot
            prm[ob.ODIAG] = float(np.hypot(self.width, self.height))
            prm[ob.OCAPMAX] = max(g.load_capacity for g in self.cfg.robots)
            prm[ob.OSPEEDMAX] = max(g.speed for g in self.cfg.robots)
        prm[ob.OTIME] = self.tick / self.cfg.world.ticks
        prm[ob.ONOW] = self.tick
        M = int(nearby)
        obs = np.empty((self.n, ob.obs_dim(self.K, M)), dtype=np.float32)
        mask = np.empty((self.n, self.K + 2), dtype=np.int8)
        sizes = np.empty(self.K, dtype=np.int64)
        args = (self.RF, self.RI, self.TF, self.TI, self.known, prm, M, obs, mask, sizes)
        delivered = _entry(ob.observe_counted, args)(*args)
        return obs, mask, self._delivered_done + int(delivered)

    def state_vector(self, speed_max: float) -> np.ndarray:
        """The global state for centralised critics (layout: :data:`observe.STATE_ROBOT`,
        :data:`observe.STATE_TASK`)."""
        return ob.state_vector(
            self.RF, self.RI, self.TF, self.TI, self.coalition_sizes(), self.tick,
            self.cfg.world.ticks, self.width, self.height, speed_max,
        )  # fmt: skip

    # ------------------------------------------------------------------ views

    @property
    def positions(self) -> np.ndarray:
        """``(n, 2)`` robot positions (a view)."""
        return self.RF[:, RobotFloat.X : RobotFloat.Y + 1]

    @property
    def task_positions(self) -> np.ndarray:
        """``(K, 2)`` task slot positions (a view)."""
        return self.TF[:, TaskFloat.X : TaskFloat.Y + 1]

    @property
    def done(self) -> bool:
        """Every task finished and none will reappear."""
        return self.all_done_tick is not None

    @property
    def weight_delivered(self) -> int:
        partial = _entry(kn.delivered_at_objects, (self.TI,))(self.TI)
        return self._delivered_done + int(partial)

    @property
    def weight_carried(self) -> int:
        return int(self.RI[:, RobotInt.LOAD].sum())

    @property
    def weight_remaining(self) -> int:
        return int(self.TI[self.TI[:, TaskInt.ACTIVE] == 1, TaskInt.REMAINING].sum())

    def robot_records(self) -> list[RobotRecord]:
        """Each robot's record; spells without progress still open count as if they ended
        now."""
        RI = self.RI.copy()
        kn.close_spells(RI, self.tick, TRAP_WINDOW)
        return [
            RobotRecord(
                distance=float(self.RF[i, RobotFloat.DISTANCE]),
                ticks_loading=int(RI[i, RobotInt.TICKS_LOADING]),
                ticks_unloading=int(RI[i, RobotInt.TICKS_UNLOADING]),
                ticks_moving=int(RI[i, RobotInt.TICKS_MOVING]),
                ticks_blocked=int(RI[i, RobotInt.TICKS_BLOCKED]),
                ticks_idle=int(RI[i, RobotInt.TICKS_IDLE]),
                contacts=int(RI[i, RobotInt.CONTACTS]),
                traps=int(RI[i, RobotInt.TRAPS]),
                trap_ticks=int(RI[i, RobotInt.TRAP_TICKS]),
                trap_longest=int(RI[i, RobotInt.TRAP_LONGEST]),
                jams=int(RI[i, RobotInt.JAMS]),
                jam_ticks=int(RI[i, RobotInt.JAM_TICKS]),
                jam_longest=int(RI[i, RobotInt.JAM_LONGEST]),
            )
            for i in range(self.n)
        ]

    def predicted_delivery(self) -> float:
        """Weight the team would deliver with no interference: every robot at its paper-1
        eq. 2 work capacity for the mean depot distance of the objects it could serve."""
        recs = self.task_records + [r for r in self.current if r is not None]
        if not self.kind.predicts_delivery or not recs:
            return math.nan
        d = float(np.mean([r.depot_distance for r in recs]))
        size, reach = self.cfg.tasks.size, self.cfg.world.reach
        total = sum(
            # paper 1, eq. 2 on the distance each robot drives between loading and unloading
            work_capacity(
                self.RI[i, RobotInt.CAPACITY],
                self.RF[i, RobotFloat.SPEED],
                driven_distance(d, self.depot_radius, size, self.RF[i, RobotFloat.RADIUS], reach),
            )
            for i in range(self.n)
        )
        return float(total) * self.tick

    def all_task_records(self) -> list[TaskRecord]:
        """Every task of the episode so far: the finished ones (:attr:`task_records`, in
        finishing order), then copies of the open ones by slot, their first found and first
        load as they stand now."""
        out = list(self.task_records)
        for k, rec in enumerate(self.current):
            if rec is not None:
                found, served = int(self.TI[k, TaskInt.FOUND]), int(self.TI[k, TaskInt.SERVED])
                out.append(
                    dataclasses.replace(
                        rec,
                        found=None if found < 0 else found,
                        served=None if served < 0 else served,
                        coalition=list(rec.coalition),
                    )
                )
        return out

    def deadlines_passed(self, since: int) -> list[TaskRecord]:
        """The tasks whose deadline passed unfinished after tick ``since`` and by now
        (:meth:`TaskRecord.missed_in`): those still open and those finished late since; the
        env charges ``env.reward.missed_penalty`` for each."""
        out = [r for r in self.current if r is not None and r.missed_in(since, self.tick)]
        for rec in reversed(self.task_records):  # in finishing order: the recent ones last
            if rec.finish is None or rec.finish <= since:
                break
            if rec.missed_in(since, self.tick):
                out.append(rec)
        return out

    def metrics(self) -> dict[str, float]:
        """Metrics of the episode so far (:func:`~mrta_env.records.episode_metrics` of every
        task, finished or open)."""
        return episode_metrics(
            self.all_task_records(),
            self.robot_records(),
            self.weight_delivered,
            self.tick,
            self.all_done_tick,
            self.predicted_delivery(),
        )
