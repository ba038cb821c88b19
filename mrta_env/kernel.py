"""The per-tick kernel of the world: robot state machine, sensing and motor schemas.

Everything the world does once per tick that is not physics happens in :func:`tick`, one numba
call over packed arrays, so that a tick costs little more than pymunk's own ``space.step``. The
Python side (:mod:`mrta_env.world`) handles the rare events the kernel reports: a task finished
(records, respawn), a robot freed, a task seen. docs/world.md describes a tick step by step,
the trip cycle and the Arkin motor schemas.

The column tables below (:class:`RobotFloat`, :class:`RobotInt`, :class:`TaskFloat`,
:class:`TaskInt`, :class:`Param`, :class:`Flag`) are the one description of those arrays: the
world sizes them with ``len(table)``, and only :mod:`~mrta_env.kernel`,
:mod:`~mrta_env.world`, :mod:`~mrta_env.observe` and :mod:`~mrta_env.snapshot` index them.
(numba compiles the columns into every module that reads them and its cache checks only each
module's own source for changes: a module that compiles them records
:func:`tables_fingerprint` in its source, so that a changed table changes that file too and its
cached code is rebuilt; see :data:`mrta_env.observe.KERNEL_TABLES`.)
"""

from __future__ import annotations

import hashlib
from enum import IntEnum, auto

import numpy as np
from numba import njit

__all__ = [
    "Status",
    "STATUS_NAMES",
    "RobotFloat",
    "RobotInt",
    "TaskFloat",
    "TaskInt",
    "Param",
    "Flag",
    "EV_FREE",
    "EV_FINISH",
    "EV_SEEN",
    "tick",
    "tables_fingerprint",
    "assign_robots",
    "count_coalitions",
    "take_flags",
    "delivered_at_objects",
]


class Columns(IntEnum):
    """The columns of one packed array, numbered from 0 in the order they are declared."""

    @staticmethod
    def _generate_next_value_(name: str, start: int, count: int, last_values: list) -> int:
        return count


class Status(IntEnum):
    """A robot's place in the trip cycle (column :attr:`RobotInt.STATUS`)."""

    IDLE = 0
    TO_TASK = 1
    LOADING = 2
    TO_DEPOT = 3
    UNLOADING = 4


#: status names as the snapshot spells them (``Status.TO_TASK`` -> ``"to_task"``)
STATUS_NAMES: tuple[str, ...] = tuple(s.name.lower() for s in Status)


class RobotFloat(Columns):
    """Float columns of the robot array ``RF`` (one row per robot)."""

    X = auto()  # position (du)
    Y = auto()
    VX = auto()  # commanded velocity (du/tick)
    VY = auto()
    PREV_X = auto()  # position at the previous tick (odometry, neighbour grid)
    PREV_Y = auto()
    NOISE_X = auto()  # persistent noise vector (units of the top speed)
    NOISE_Y = auto()
    WAYPOINT_X = auto()  # exploration waypoint (x < 0: none yet)
    WAYPOINT_Y = auto()
    RADIUS = auto()
    SPEED = auto()  # top speed V_i (du/tick)
    DISTANCE = auto()  # odometry: distance travelled (du)
    ANCHOR_X = auto()  # where the current spell without progress began (STILL_SINCE)
    ANCHOR_Y = auto()
    ESCAPE_X = auto()  # the escape direction (a unit vector), while ESCAPE_UNTIL lies ahead
    ESCAPE_Y = auto()


class RobotInt(Columns):
    """Integer columns of the robot array ``RI`` (one row per robot)."""

    STATUS = auto()  # a Status
    TASK = auto()  # the task slot it serves (-1: none)
    LOAD = auto()  # weight carried
    LOAD_SLOT = auto()  # the slot the carried weight comes from (-1: none)
    CAPACITY = auto()  # load capacity C_i
    NEEDS_DECISION = auto()  # 1: freed, or saw a new task, since the flags were last taken
    TICKS_LOADING = auto()
    TICKS_UNLOADING = auto()
    TICKS_MOVING = auto()
    TICKS_BLOCKED = auto()  # commanded to move but hardly moved
    CONTACTS = auto()  # number of contacts begun with other robots
    IN_CONTACT = auto()  # 1: touching another robot now
    TICKS_IDLE = auto()
    STILL_SINCE = auto()  # tick a spell without progress began (-1: moving, or no goal)
    STILL_NEAR = auto()  # 1: another robot came within avoidance range during the spell
    TRAPS = auto()  # spells of >= TRAP_WINDOW ticks with no robot near (finished spells)
    TRAP_TICKS = auto()
    TRAP_LONGEST = auto()
    JAMS = auto()  # the same with robots near: a queue or a crowd
    JAM_TICKS = auto()
    JAM_LONGEST = auto()
    ESCAPE_UNTIL = auto()  # the escape schema drives the robot until this tick
    ESCAPES = auto()  # escapes begun


class TaskFloat(Columns):
    """Float columns of the task array ``TF`` (one row per task slot)."""

    X = auto()
    Y = auto()
    SIZE = auto()  # half side of the object's square (du)


class TaskInt(Columns):
    """Integer columns of the task array ``TI`` (one row per task slot)."""

    ACTIVE = auto()  # 1: an object is present in the slot
    WEIGHT = auto()
    REMAINING = auto()  # weight still lying at the object
    DELIVERED = auto()  # weight unloaded at the depot
    PRIORITY = auto()
    DEADLINE = auto()  # ticks after appearance (-1: none)
    APPEAR = auto()  # tick it appeared
    FOUND = auto()  # tick the team first saw it (-1: not yet)
    SERVED = auto()  # tick a robot first took from it (-1: not yet)
    FINISHED = auto()  # 1: finished this tick, for the world to record
    UID = auto()  # changes whenever the slot holds a new object
    IN_TRANSIT = auto()  # weight loaded by robots and not yet unloaded


class Param(Columns):
    """The kernel's float parameters ``P``, fixed for an episode."""

    WIDTH = auto()
    HEIGHT = auto()
    DEPOT_X = auto()
    DEPOT_Y = auto()
    DEPOT_RADIUS = auto()
    REACH = auto()  # how close (edge to edge) a robot must be to load or unload
    GOAL_GAIN = auto()
    AVOID_ROBOT_GAIN = auto()
    AVOID_ROBOT_RANGE = auto()  # multiples of the robot's radius
    AVOID_STATIC_GAIN = auto()
    AVOID_STATIC_RANGE = auto()  # du from the robot's edge
    SENSOR_RANGE = auto()
    GRID_CELL = auto()  # side of a neighbour-grid cell (>= the largest avoidance range)
    WAYPOINT_REACH = auto()  # an exploring robot this close to its waypoint draws a new one
    TRAP_DISTANCE = auto()  # a robot with a goal staying this close (du) to where it was ...
    TRAP_WINDOW = auto()  # ... for this many ticks is in a spell without progress
    ESCAPE_AFTER = auto()  # ticks without progress, no robot near, before the escape schema
    ESCAPE_GAIN = auto()  # the escape schema's gain (0: off)
    ESCAPE_TICKS = auto()  # how long an escape lasts


class Flag(Columns):
    """The kernel's boolean switches ``F``, fixed for an episode."""

    COLLISIONS = auto()  # physical robots (pymunk); else points the kernel moves itself
    KNOWN_TASKS = auto()  # every robot knows every task; else robots sense and explore
    PERFECT_COMM = auto()  # a robot that senses a task tells every robot at once
    FINISH_ON_REACH = auto()  # a task is done when its robot reaches it (task kind)
    SOLID_TASKS = auto()  # objects are obstacles robots avoid (task kind)


#: event bits returned by :func:`tick`
EV_FREE, EV_FINISH, EV_SEEN = 1, 2, 4


def tables_fingerprint() -> str:
    """A short hash of every column table and event code: the values numba compiles into the
    modules that read them."""
    parts = [
        table.__name__ + ":" + ",".join(f"{m.name}={int(m.value)}" for m in table)
        for table in (Status, RobotFloat, RobotInt, TaskFloat, TaskInt, Param, Flag)
    ]
    parts.append(f"events:{EV_FREE},{EV_FINISH},{EV_SEEN}")
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:16]


# ------------------------------------------------------------------------------- geometry


@njit(cache=True, fastmath=False)
def _edge_dist_box(x: float, y: float, r: float, ox: float, oy: float, s: float) -> float:
    """Distance from the edge of a disc (x, y, r) to the square of half side s at (ox, oy)."""
    dx = max(abs(x - ox) - s, 0.0)
    dy = max(abs(y - oy) - s, 0.0)
    return np.sqrt(dx * dx + dy * dy) - r


@njit(cache=True)
def _cell_of(x: float, y: float, cell: float, ncx: int, ncy: int) -> tuple[int, int]:
    """The neighbour-grid cell of point (x, y), clamped to the grid."""
    cx = min(max(int(x / cell), 0), ncx - 1)
    cy = min(max(int(y / cell), 0), ncy - 1)
    return cx, cy


# ------------------------------------------------------------------------- 1. positions


@njit(cache=True)
def _clear_grid(RF: np.ndarray, grid_head: np.ndarray, cell: float) -> None:
    """Empty the grid cells filled last tick (from last tick's positions, still in PREV_X/Y)."""
    ncx, ncy = grid_head.shape[0], grid_head.shape[1]
    for i in range(RF.shape[0]):
        cx, cy = _cell_of(RF[i, RobotFloat.PREV_X], RF[i, RobotFloat.PREV_Y], cell, ncx, ncy)
        grid_head[cx, cy] = -1


@njit(cache=True)
def _update_odometry(
    RF: np.ndarray, RI: np.ndarray, body_pos: np.ndarray, body_stride: int, collisions: bool
) -> None:
    """Positions (from physics when robots collide), odometry and the time budget counters."""
    for i in range(RF.shape[0]):
        if collisions:
            RF[i, RobotFloat.X] = body_pos[i * body_stride]
            RF[i, RobotFloat.Y] = body_pos[i * body_stride + 1]
        mx = RF[i, RobotFloat.X] - RF[i, RobotFloat.PREV_X]
        my = RF[i, RobotFloat.Y] - RF[i, RobotFloat.PREV_Y]
        moved = np.sqrt(mx * mx + my * my)
        RF[i, RobotFloat.DISTANCE] += moved
        RF[i, RobotFloat.PREV_X] = RF[i, RobotFloat.X]
        RF[i, RobotFloat.PREV_Y] = RF[i, RobotFloat.Y]
        st = RI[i, RobotInt.STATUS]
        if st == Status.LOADING:
            RI[i, RobotInt.TICKS_LOADING] += 1
        elif st == Status.UNLOADING:
            RI[i, RobotInt.TICKS_UNLOADING] += 1
        elif st == Status.TO_TASK or st == Status.TO_DEPOT:
            cmd = np.sqrt(RF[i, RobotFloat.VX] ** 2 + RF[i, RobotFloat.VY] ** 2)
            if cmd > 0.5 * RF[i, RobotFloat.SPEED] and moved < 0.25 * cmd:
                RI[i, RobotInt.TICKS_BLOCKED] += 1
            else:
                RI[i, RobotInt.TICKS_MOVING] += 1
        else:
            RI[i, RobotInt.TICKS_IDLE] += 1


@njit(cache=True)
def _fill_grid(RF: np.ndarray, grid_head: np.ndarray, grid_next: np.ndarray, cell: float) -> None:
    """Link every robot into the cell of its current position (a linked list per cell)."""
    ncx, ncy = grid_head.shape[0], grid_head.shape[1]
    for i in range(RF.shape[0]):
        cx, cy = _cell_of(RF[i, RobotFloat.X], RF[i, RobotFloat.Y], cell, ncx, ncy)
        grid_next[i] = grid_head[cx, cy]
        grid_head[cx, cy] = i


# --------------------------------------------------------------------------- 2. sensing


@njit(cache=True)
def _sense(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    known: np.ndarray,
    sensor_range: float,
    perfect_comm: bool,
    now: int,
) -> int:
    """Robots within ``sensor_range`` of an active task learn of it (and need a decision);
    with perfect communication the finder tells every robot."""
    n = RF.shape[0]
    ev = 0
    sr2 = sensor_range * sensor_range
    for k in range(TF.shape[0]):
        if TI[k, TaskInt.ACTIVE] == 0:
            continue
        for i in range(n):
            if known[i, k] == 0:
                ddx = RF[i, RobotFloat.X] - TF[k, TaskFloat.X]
                ddy = RF[i, RobotFloat.Y] - TF[k, TaskFloat.Y]
                if ddx * ddx + ddy * ddy <= sr2:
                    known[i, k] = 1
                    RI[i, RobotInt.NEEDS_DECISION] = 1
                    ev |= EV_SEEN
                    if TI[k, TaskInt.FOUND] < 0:
                        TI[k, TaskInt.FOUND] = now
                    if perfect_comm:
                        for j in range(n):
                            if known[j, k] == 0:
                                known[j, k] = 1
                                RI[j, RobotInt.NEEDS_DECISION] = 1
    return ev


# --------------------------------------------------------------------- 3. state machine


@njit(cache=True)
def _free_slot(RI: np.ndarray, k: int) -> int:
    """Task slot ``k`` has nothing left to take: release the robots assigned to it."""
    ev = 0
    for i in range(RI.shape[0]):
        if RI[i, RobotInt.TASK] == k:
            RI[i, RobotInt.TASK] = -1
            st = RI[i, RobotInt.STATUS]
            if RI[i, RobotInt.LOAD] > 0:
                if st == Status.LOADING:
                    RI[i, RobotInt.STATUS] = Status.TO_DEPOT
            elif st == Status.TO_TASK or st == Status.LOADING or st == Status.IDLE:
                RI[i, RobotInt.STATUS] = Status.IDLE
                RI[i, RobotInt.NEEDS_DECISION] = 1
                ev |= EV_FREE
    return ev


@njit(cache=True)
def _release(RI: np.ndarray, i: int) -> int:
    """Robot ``i`` is idle with no task and needs a decision."""
    RI[i, RobotInt.STATUS] = Status.IDLE
    RI[i, RobotInt.TASK] = -1
    RI[i, RobotInt.NEEDS_DECISION] = 1
    return EV_FREE


@njit(cache=True)
def _finish_on_reach(RI: np.ndarray, TI: np.ndarray, k: int, now: int) -> int:
    """Task ``k`` of a kind done on reach (paper 3's visit) was reached: it is finished and its
    robots are released."""
    TI[k, TaskInt.REMAINING] = 0
    TI[k, TaskInt.DELIVERED] = TI[k, TaskInt.WEIGHT]
    if TI[k, TaskInt.SERVED] < 0:
        TI[k, TaskInt.SERVED] = now
    TI[k, TaskInt.FINISHED] = 1
    return EV_FINISH | _free_slot(RI, k)


@njit(cache=True)
def _advance_states(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    P: np.ndarray,
    finish_on_reach: bool,
    now: int,
) -> int:
    """The robot state machine: idle -> to task -> loading -> to depot -> unloading.

    (The per-tick branches stay in this loop: a helper that takes the arrays costs a call per
    robot and tick; only the rare transitions are helpers.)"""
    ev = 0
    reach = P[Param.REACH]
    dxp, dyp, dr = P[Param.DEPOT_X], P[Param.DEPOT_Y], P[Param.DEPOT_RADIUS]
    for i in range(RF.shape[0]):
        st = RI[i, RobotInt.STATUS]
        k = RI[i, RobotInt.TASK]
        x, y, r = RF[i, RobotFloat.X], RF[i, RobotFloat.Y], RF[i, RobotFloat.RADIUS]
        if (
            st == Status.TO_TASK
            and k >= 0
            and (TI[k, TaskInt.ACTIVE] == 0 or TI[k, TaskInt.REMAINING] == 0)
        ):
            # assigned to a task with nothing left (the world does not queue robots): free
            ev |= _release(RI, i)
        elif (
            st == Status.TO_TASK
            and k >= 0
            and _edge_dist_box(
                x, y, r, TF[k, TaskFloat.X], TF[k, TaskFloat.Y], TF[k, TaskFloat.SIZE]
            )
            <= reach
        ):
            if finish_on_reach:
                ev |= _finish_on_reach(RI, TI, k, now)
            elif TI[k, TaskInt.REMAINING] > 0:
                # loading starts on the tick of arrival: C_i weight units take C_i ticks
                RI[i, RobotInt.STATUS] = Status.LOADING
                st = RI[i, RobotInt.STATUS]
        if st == Status.LOADING:
            # one weight unit per tick; a robot takes min(C_i, remaining) per trip
            load, cap = RI[i, RobotInt.LOAD], RI[i, RobotInt.CAPACITY]
            if k >= 0 and TI[k, TaskInt.REMAINING] > 0 and load < cap:
                if load > 0 and RI[i, RobotInt.LOAD_SLOT] != k:
                    RI[i, RobotInt.STATUS] = Status.TO_DEPOT  # carrying another task's weight
                else:
                    RI[i, RobotInt.LOAD] += 1
                    RI[i, RobotInt.LOAD_SLOT] = k
                    TI[k, TaskInt.REMAINING] -= 1
                    TI[k, TaskInt.IN_TRANSIT] += 1
                    if TI[k, TaskInt.SERVED] < 0:
                        TI[k, TaskInt.SERVED] = now
                    if RI[i, RobotInt.LOAD] >= cap or TI[k, TaskInt.REMAINING] == 0:
                        RI[i, RobotInt.STATUS] = Status.TO_DEPOT
                    if TI[k, TaskInt.REMAINING] == 0:
                        ev |= _free_slot(RI, k)
            elif load > 0:
                RI[i, RobotInt.STATUS] = Status.TO_DEPOT
            else:
                RI[i, RobotInt.STATUS] = Status.IDLE if k < 0 else Status.TO_TASK
        elif st == Status.TO_DEPOT:
            d = np.sqrt((x - dxp) ** 2 + (y - dyp) ** 2) - dr - r
            if d <= reach:
                # unloading starts on the tick of arrival, as loading does
                RI[i, RobotInt.STATUS] = Status.UNLOADING
                st = RI[i, RobotInt.STATUS]
        if st == Status.UNLOADING:
            # one weight unit per tick; empty: back to the task if it has weight, else free
            if RI[i, RobotInt.LOAD] > 0:
                RI[i, RobotInt.LOAD] -= 1
                s = RI[i, RobotInt.LOAD_SLOT]
                TI[s, TaskInt.DELIVERED] += 1
                TI[s, TaskInt.IN_TRANSIT] -= 1
                if (
                    TI[s, TaskInt.DELIVERED] >= TI[s, TaskInt.WEIGHT]
                    and TI[s, TaskInt.FINISHED] == 0
                ):
                    TI[s, TaskInt.FINISHED] = 1
                    ev |= EV_FINISH
            if RI[i, RobotInt.LOAD] == 0:
                RI[i, RobotInt.LOAD_SLOT] = -1
                if k >= 0 and TI[k, TaskInt.ACTIVE] == 1 and TI[k, TaskInt.REMAINING] > 0:
                    RI[i, RobotInt.STATUS] = Status.TO_TASK
                else:
                    ev |= _release(RI, i)
        elif st == Status.IDLE and k >= 0:
            RI[i, RobotInt.STATUS] = Status.TO_TASK
    return ev


@njit(cache=True)
def _close_spell(RI: np.ndarray, i: int, now: int, window: float) -> None:
    """End robot ``i``'s spell without progress; one of ``window`` ticks or more is counted
    as a trap (no robot came near) or a jam (robots near: a queue, a crowd)."""
    since = RI[i, RobotInt.STILL_SINCE]
    if since >= 0:
        length = now - since
        if length >= window:
            if RI[i, RobotInt.STILL_NEAR] == 0:
                RI[i, RobotInt.TRAPS] += 1
                RI[i, RobotInt.TRAP_TICKS] += length
                RI[i, RobotInt.TRAP_LONGEST] = max(RI[i, RobotInt.TRAP_LONGEST], length)
            else:
                RI[i, RobotInt.JAMS] += 1
                RI[i, RobotInt.JAM_TICKS] += length
                RI[i, RobotInt.JAM_LONGEST] = max(RI[i, RobotInt.JAM_LONGEST], length)
    RI[i, RobotInt.STILL_SINCE] = -1
    RI[i, RobotInt.STILL_NEAR] = 0


def close_spells(RI: np.ndarray, now: int, window: float) -> None:
    """End every open spell (the episode's end), counting those long enough."""
    for i in range(RI.shape[0]):
        _close_spell(RI, i, now, window)


# --------------------------------------------------------------------- 4. motor schemas
# (the schemas are scalar helpers; the loops over robots, grid cells and objects stay in
# _motor_schemas, for the same reason as in _advance_states)


@njit(cache=True)
def _toward(dx: float, dy: float, dist: float, gain: float, vx: float, vy: float):
    """Move-to-goal: add ``gain`` times the unit vector (dx, dy) / dist."""
    if dist > 1e-9:
        vx += gain * dx / dist
        vy += gain * dy / dist
    return vx, vy


@njit(cache=True)
def _repel(
    dx: float, dy: float, dn: float, d: float, gain: float, rng: float, vx: float, vy: float
):
    """Avoid-static: ``gain * (R - d) / R`` along (dx, dy) / dn, for an obstacle ``d`` away."""
    w = gain * (rng - max(d, 0.0)) / rng
    vx += w * dx / dn
    vy += w * dy / dn
    return vx, vy


@njit(cache=True)
def _avoid_walls(
    x: float, y: float, r: float, W: float, H: float, gain: float, rng: float, vx: float, vy: float
):
    """Avoid-static for the four walls of the arena."""
    for wd, nx_, ny_ in (
        (x - r, 1.0, 0.0),
        (W - x - r, -1.0, 0.0),
        (y - r, 0.0, 1.0),
        (H - y - r, 0.0, -1.0),
    ):
        if wd < rng:
            w = gain * (rng - max(wd, 0.0)) / rng
            vx += w * nx_
            vy += w * ny_
    return vx, vy


@njit(cache=True)
def _clip(vx: float, vy: float, V: float, vmax: float):
    """Scale the schema sum (units of V) by V and clip its length to ``vmax``."""
    vx *= V
    vy *= V
    sp = np.sqrt(vx * vx + vy * vy)
    if sp > vmax:
        vx *= vmax / sp
        vy *= vmax / sp
    return vx, vy


#: up to this many task slots avoid-static looks at every object; above, only at those in
#: a window around the robot (:func:`_static_candidates`)
STATIC_SCAN = 8


@njit(cache=True)
def _static_candidates(
    x: float,
    y: float,
    reach: float,
    TF: np.ndarray,
    by_x: np.ndarray,
    xs: np.ndarray,
    cand: np.ndarray,
) -> int:
    """The task slots whose object may lie within avoid-static range of a robot at (x, y),
    into ``cand``, in increasing slot order (the order the schema sums them in); returns
    how many. ``reach`` bounds the centre-to-centre distance along either axis of any object
    in range (range + robot radius + the object's half side, plus a margin), so every
    object in range is listed and the sum is the one over all objects, bit for bit.

    The slots whose centre lies within ``reach`` along x (a binary search in ``xs``, the
    centres' x sorted, ``by_x`` their slots) and along y, in slot order."""
    lo = np.searchsorted(xs, x - reach, side="left")
    hi = np.searchsorted(xs, x + reach, side="right")
    m = 0
    for t in range(lo, hi):
        kk = by_x[t]
        if abs(TF[kk, TaskFloat.Y] - y) <= reach:
            # insertion in slot order (a handful of objects lie this near)
            p = m
            while p > 0 and cand[p - 1] > kk:
                cand[p] = cand[p - 1]
                p -= 1
            cand[p] = kk
            m += 1
    return m


@njit(cache=True)
def _motor_schemas(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    P: np.ndarray,
    F: np.ndarray,
    vel_out: np.ndarray,
    wander: np.ndarray,
    wander_ptr: np.ndarray,
    grid_head: np.ndarray,
    grid_next: np.ndarray,
    now: int,
) -> None:
    """Sum the motor schemas of every robot (noise or escape, move-to-goal, avoid-robots,
    avoid-static, in that order: the sum is order-sensitive), clip to V_i and write the
    velocity (and, with point robots, the new position: later robots avoid it).

    A robot with a goal to drive to that stays within ``TRAP_DISTANCE`` of one spot is in a
    spell without progress (``STILL_SINCE``). After ``ESCAPE_AFTER`` ticks of it with no robot
    near, it escapes for ``ESCAPE_TICKS`` ticks: its persistent noise, at ``ESCAPE_GAIN``,
    replaces the pull of its goal (Arkin's noise schema raised on lack of progress, to leave
    a local minimum of the schema sum; the avoid schemas still act). A robot held up by other
    robots never escapes: queueing in a crowd is interference, not a trap."""
    coll = F[Flag.COLLISIONS]
    explore = not F[Flag.KNOWN_TASKS]
    solid_tasks = F[Flag.SOLID_TASKS]
    W, H = P[Param.WIDTH], P[Param.HEIGHT]
    dxp, dyp, dr = P[Param.DEPOT_X], P[Param.DEPOT_Y], P[Param.DEPOT_RADIUS]
    goal_gain = P[Param.GOAL_GAIN]
    avr, avr_range = P[Param.AVOID_ROBOT_GAIN], P[Param.AVOID_ROBOT_RANGE]
    avs, avs_range = P[Param.AVOID_STATIC_GAIN], P[Param.AVOID_STATIC_RANGE]
    cell = P[Param.GRID_CELL]
    trap_d, window = P[Param.TRAP_DISTANCE], P[Param.TRAP_WINDOW]
    escape_after, escape_gain = P[Param.ESCAPE_AFTER], P[Param.ESCAPE_GAIN]
    ncx, ncy = grid_head.shape[0], grid_head.shape[1]
    # above STATIC_SCAN slots avoid-static looks at the objects near a robot only
    # (_static_candidates); at or below, at every slot, with nothing allocated
    K = TF.shape[0]
    windowed = solid_tasks and avs > 0.0 and K > STATIC_SCAN
    s_max = 0.0
    if windowed:
        for kk in range(K):
            s_max = max(s_max, TF[kk, TaskFloat.SIZE])
        by_x = np.argsort(TF[:, TaskFloat.X], kind="mergesort")
        xs = TF[by_x, TaskFloat.X]
        cand = np.empty(K, dtype=np.int64)
    else:  # empty views: no allocation
        by_x = grid_next[:0]
        xs = P[:0]
        cand = grid_next[:0]
    for i in range(RF.shape[0]):
        x, y, r = RF[i, RobotFloat.X], RF[i, RobotFloat.Y], RF[i, RobotFloat.RADIUS]
        st = RI[i, RobotInt.STATUS]
        k = RI[i, RobotInt.TASK]
        # the goal: the object, the depot, or (exploring) a waypoint
        has_goal = True
        gx, gy, gain = 0.0, 0.0, goal_gain
        target_task = -1
        to_depot = st == Status.TO_DEPOT or st == Status.UNLOADING
        if st == Status.TO_TASK or (st == Status.LOADING and k >= 0):
            gx, gy = TF[k, TaskFloat.X], TF[k, TaskFloat.Y]
            target_task = k
            if st == Status.LOADING:
                gain *= 0.5
        elif to_depot:
            gx, gy = dxp, dyp
            if st == Status.UNLOADING:
                gain *= 0.5
        elif explore:
            p = wander_ptr[0]
            wr = P[Param.WAYPOINT_REACH]
            wx, wy = RF[i, RobotFloat.WAYPOINT_X], RF[i, RobotFloat.WAYPOINT_Y]
            if (wx - x) ** 2 + (wy - y) ** 2 < wr * wr or wx < 0:
                RF[i, RobotFloat.WAYPOINT_X] = wander[p % wander.shape[0], 0]
                RF[i, RobotFloat.WAYPOINT_Y] = wander[p % wander.shape[0], 1]
                wander_ptr[0] = p + 1
            gx, gy = RF[i, RobotFloat.WAYPOINT_X], RF[i, RobotFloat.WAYPOINT_Y]
        else:
            has_goal = False
        # a spell without progress: a robot driving to a goal (not loading or unloading)
        # that stays within trap_d of where the spell began
        driving = has_goal and st != Status.LOADING and st != Status.UNLOADING
        since = RI[i, RobotInt.STILL_SINCE]
        if since >= 0 and (
            not driving
            or (x - RF[i, RobotFloat.ANCHOR_X]) ** 2 + (y - RF[i, RobotFloat.ANCHOR_Y]) ** 2
            > trap_d * trap_d
        ):
            _close_spell(RI, i, now, window)
            since = -1
        if driving and since < 0:
            RI[i, RobotInt.STILL_SINCE] = now
            RF[i, RobotFloat.ANCHOR_X] = x
            RF[i, RobotFloat.ANCHOR_Y] = y
            since = now
        # noise, then move-to-goal; escaping (after escape_after ticks without progress, no
        # robot near): the persistent noise direction at the escape gain, no goal pull
        vx = RF[i, RobotFloat.NOISE_X]
        vy = RF[i, RobotFloat.NOISE_Y]
        if (
            escape_gain > 0.0
            and driving
            and since >= 0
            and now - since >= escape_after
            and RI[i, RobotInt.STILL_NEAR] == 0
            and RI[i, RobotInt.ESCAPE_UNTIL] <= now
        ):
            nn = np.sqrt(vx * vx + vy * vy)
            if nn > 1e-12:
                RF[i, RobotFloat.ESCAPE_X] = vx / nn
                RF[i, RobotFloat.ESCAPE_Y] = vy / nn
                RI[i, RobotInt.ESCAPE_UNTIL] = now + int(P[Param.ESCAPE_TICKS])
                RI[i, RobotInt.ESCAPES] += 1
        escaping = driving and RI[i, RobotInt.ESCAPE_UNTIL] > now
        if escaping:
            vx = escape_gain * RF[i, RobotFloat.ESCAPE_X]
            vy = escape_gain * RF[i, RobotFloat.ESCAPE_Y]
        dist_goal = 0.0
        if has_goal and not escaping:
            ddx, ddy = gx - x, gy - y
            dist_goal = np.sqrt(ddx * ddx + ddy * ddy)
            vx, vy = _toward(ddx, ddy, dist_goal, gain, vx, vy)
        # avoid-robots over the neighbour grid; counts the contacts robot i begins
        if avr > 0.0 or coll:
            R = avr_range * r
            cx, cy = _cell_of(x, y, cell, ncx, ncy)
            touching = 0
            near = 0
            for a in range(max(cx - 1, 0), min(cx + 2, ncx)):
                for b in range(max(cy - 1, 0), min(cy + 2, ncy)):
                    j = grid_head[a, b]
                    while j >= 0:
                        if j != i:
                            ddx = x - RF[j, RobotFloat.X]
                            ddy = y - RF[j, RobotFloat.Y]
                            d = np.sqrt(ddx * ddx + ddy * ddy)
                            if d < R and d > 1e-9:
                                w = avr * (R - d) / R
                                vx += w * ddx / d
                                vy += w * ddy / d
                            if d < R:
                                near = 1
                            if d < r + RF[j, RobotFloat.RADIUS] + 0.5:
                                touching = 1
                        j = grid_next[j]
            if touching == 1 and RI[i, RobotInt.IN_CONTACT] == 0:
                RI[i, RobotInt.CONTACTS] += 1
            RI[i, RobotInt.IN_CONTACT] = touching
            if near == 1 and since >= 0:
                RI[i, RobotInt.STILL_NEAR] = 1
        # avoid-static: walls, other solid objects (not the one the robot carries from to the
        # depot: it has just left it), the depot when not going there
        if avs > 0.0:
            vx, vy = _avoid_walls(x, y, r, W, H, avs, avs_range, vx, vy)
            if solid_tasks:
                left = RI[i, RobotInt.LOAD_SLOT] if to_depot else -1
                m = K
                if windowed:
                    reach = avs_range + r + s_max + 1.0
                    m = _static_candidates(x, y, reach, TF, by_x, xs, cand)
                for c in range(m):
                    kk = cand[c] if windowed else c
                    if kk == target_task or kk == left or TI[kk, TaskInt.ACTIVE] == 0:
                        continue
                    ox, oy = TF[kk, TaskFloat.X], TF[kk, TaskFloat.Y]
                    d = _edge_dist_box(x, y, r, ox, oy, TF[kk, TaskFloat.SIZE])
                    if d < avs_range:
                        ddx, ddy = x - ox, y - oy
                        dn = np.sqrt(ddx * ddx + ddy * ddy) + 1e-9
                        vx, vy = _repel(ddx, ddy, dn, d, avs, avs_range, vx, vy)
            if not to_depot:
                ddx, ddy = x - dxp, y - dyp
                dn = np.sqrt(ddx * ddx + ddy * ddy) + 1e-9
                d = dn - dr - r
                if d < avs_range:
                    vx, vy = _repel(ddx, ddy, dn, d, avs, avs_range, vx, vy)
        # in units of V_i: scale, clip to V_i, and never overshoot the goal
        V = RF[i, RobotFloat.SPEED]
        vmax = V
        if has_goal and not coll and dist_goal < V:
            vmax = dist_goal
        vx, vy = _clip(vx, vy, V, vmax)
        RF[i, RobotFloat.VX] = vx
        RF[i, RobotFloat.VY] = vy
        vel_out[2 * i] = vx
        vel_out[2 * i + 1] = vy
        if not coll:
            RF[i, RobotFloat.X] = min(max(x + vx, 0.0), W)
            RF[i, RobotFloat.Y] = min(max(y + vy, 0.0), H)


# ---------------------------------------------------------------------------------- tick


@njit(cache=True)
def tick(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    known: np.ndarray,
    P: np.ndarray,
    F: np.ndarray,
    body_pos: np.ndarray,
    body_stride: int,
    vel_out: np.ndarray,
    wander: np.ndarray,
    wander_ptr: np.ndarray,
    grid_head: np.ndarray,
    grid_next: np.ndarray,
    now: int,
) -> int:
    """Advance robots and tasks by one tick (before physics); returns an event bit mask.

    ``body_pos`` is pymunk's batch buffer of robot positions (``body_stride`` floats per body)
    when collisions are on; with point robots the kernel integrates positions itself.
    """
    cell = P[Param.GRID_CELL]
    _clear_grid(RF, grid_head, cell)
    _update_odometry(RF, RI, body_pos, body_stride, F[Flag.COLLISIONS])
    _fill_grid(RF, grid_head, grid_next, cell)
    ev = 0
    if not F[Flag.KNOWN_TASKS]:
        ev |= _sense(RF, RI, TF, TI, known, P[Param.SENSOR_RANGE], F[Flag.PERFECT_COMM], now)
    ev |= _advance_states(RF, RI, TF, TI, P, F[Flag.FINISH_ON_REACH], now)
    _motor_schemas(RF, RI, TF, TI, P, F, vel_out, wander, wander_ptr, grid_head, grid_next, now)
    return ev


# ------------------------------------------------------------------- 5. between ticks
# what the world does between ticks for the env, in one call each instead of a handful of
# numpy operations on small arrays (each costs about a microsecond at 10 robots)


@njit(cache=True)
def assign_robots(RI: np.ndarray, robots: np.ndarray, slots: np.ndarray) -> None:
    """``World.assign(robots[j], slots[j])`` for every ``j`` in order (the same transitions:
    a robot already serving the slot is left alone; one released while carrying weight
    delivers it first)."""
    for j in range(robots.shape[0]):
        i, slot = robots[j], slots[j]
        if RI[i, RobotInt.TASK] == slot:
            continue
        st = RI[i, RobotInt.STATUS]
        RI[i, RobotInt.TASK] = slot
        if slot < 0:
            if st == Status.TO_TASK or (st == Status.LOADING and RI[i, RobotInt.LOAD] == 0):
                RI[i, RobotInt.STATUS] = Status.IDLE
            elif st == Status.LOADING:
                RI[i, RobotInt.STATUS] = Status.TO_DEPOT
        elif st == Status.IDLE:
            RI[i, RobotInt.STATUS] = Status.TO_TASK
        elif st == Status.LOADING and RI[i, RobotInt.LOAD_SLOT] != slot:
            RI[i, RobotInt.STATUS] = Status.TO_DEPOT if RI[i, RobotInt.LOAD] > 0 else Status.TO_TASK


@njit(cache=True)
def count_coalitions(
    RI: np.ndarray, sizes: np.ndarray, last: np.ndarray, changed: np.ndarray
) -> int:
    """Each slot's number of assigned robots into ``sizes`` (K,), and the slots where it
    differs from ``last`` into ``changed`` (K,), in increasing order; returns how many."""
    sizes[:] = 0
    for i in range(RI.shape[0]):
        k = RI[i, RobotInt.TASK]
        if k >= 0:
            sizes[k] += 1
    m = 0
    for k in range(sizes.shape[0]):
        if sizes[k] != last[k]:
            changed[m] = k
            m += 1
    return m


@njit(cache=True)
def take_flags(RI: np.ndarray, needs: np.ndarray) -> None:
    """The decision flags into ``needs`` (n,) bool, clearing them."""
    for i in range(RI.shape[0]):
        needs[i] = RI[i, RobotInt.NEEDS_DECISION] != 0
        RI[i, RobotInt.NEEDS_DECISION] = 0


@njit(cache=True)
def delivered_at_objects(TI: np.ndarray) -> int:
    """The weight delivered from the objects present now (the finished ones are counted
    apart)."""
    total = 0
    for k in range(TI.shape[0]):
        if TI[k, TaskInt.ACTIVE] == 1:
            total += TI[k, TaskInt.DELIVERED]
    return total
