"""The per-tick kernel of the world: robot state machine, sensing and motor schemas.

Everything the world does once per tick that is not physics happens in :func:`tick`, one numba
call over packed arrays (column indices below), so that a tick costs little more than pymunk's
own ``space.step``. The Python side (:mod:`mrta_env.world`) handles the rare events the kernel
reports: a task finished (records, respawn), a robot freed, a task seen.

Low-level behaviour is Arkin-style motor schemas, each a vector in units of the
robot's top speed, summed and clipped to ``V_i``:

* move-to-goal: unit vector to the goal (object, depot or exploration waypoint), ``goal_gain``;
* avoid-robots: ``avoid_robot_gain * (R - d) / R`` away from every robot within
  ``R = avoid_robot_range * r_i``;
* avoid-static: ``avoid_static_gain * (R - d) / R`` away from walls, non-goal objects and the
  depot (when not going there) within ``R = avoid_static_range`` of the robot's edge;
* noise: a random vector of length ``noise_gain``, renewed every ``noise_period`` ticks
  (persistent, so robots leave deadlocks).
"""

from __future__ import annotations

import numpy as np
from numba import njit

# robot statuses
IDLE, TO_TASK, LOADING, TO_DEPOT, UNLOADING = 0, 1, 2, 3, 4
STATUS_NAMES = ("idle", "to_task", "loading", "to_depot", "unloading")

# robot float columns
RX, RY, RVX, RVY, RPX, RPY, RNX, RNY, RWX, RWY, RRAD, RSPEED, RDIST = range(13)
N_RF = 13
# robot int columns
(
    RSTATUS,
    RASSIGN,
    RLOAD,
    RLOADSLOT,
    RCAP,
    RNEEDS,
    RT_LOAD,
    RT_UNLOAD,
    RT_MOVE,
    RT_BLOCK,
    RCONTACTS,
    RINCONTACT,
    RT_IDLE,
) = range(13)
N_RI = 13
# task float columns
TX, TY, TSIZE = range(3)
N_TF = 3
# task int columns
(
    TACTIVE,
    TWEIGHT,
    TREMAIN,
    TDELIV,
    TPRIO,
    TDEADLINE,
    TAPPEAR,
    TFOUND,
    TSERVED,
    TFINISHED,
    TUID,
    TDEPART,
) = range(12)
N_TI = 12
# parameters
(
    PW,
    PH,
    PDX,
    PDY,
    PDR,
    PREACH,
    PGOAL,
    PAVR,
    PAVR_RANGE,
    PAVS,
    PAVS_RANGE,
    PSENSE,
    PKNOWN,
    PVISIT,
    PCOLL,
    PCELL,
    PWANDER,
    PPERFECT,
) = range(18)
N_P = 18

EV_FREE, EV_FINISH, EV_SEEN = 1, 2, 4


@njit(cache=True, fastmath=False)
def _edge_dist_box(x: float, y: float, r: float, ox: float, oy: float, s: float) -> float:
    dx = max(abs(x - ox) - s, 0.0)
    dy = max(abs(y - oy) - s, 0.0)
    return np.sqrt(dx * dx + dy * dy) - r


@njit(cache=True)
def _free_slot(RI: np.ndarray, k: int) -> int:
    """Task slot ``k`` has nothing left to take: release the robots assigned to it."""
    ev = 0
    for i in range(RI.shape[0]):
        if RI[i, RASSIGN] == k:
            RI[i, RASSIGN] = -1
            st = RI[i, RSTATUS]
            if RI[i, RLOAD] > 0:
                if st == LOADING:
                    RI[i, RSTATUS] = TO_DEPOT
            elif st == TO_TASK or st == LOADING or st == IDLE:
                RI[i, RSTATUS] = IDLE
                RI[i, RNEEDS] = 1
                ev |= EV_FREE
    return ev


@njit(cache=True)
def tick(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    known: np.ndarray,
    P: np.ndarray,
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
    n = RF.shape[0]
    K = TF.shape[0]
    ev = 0
    coll = P[PCOLL] > 0.5
    W, H = P[PW], P[PH]
    dxp, dyp, dr = P[PDX], P[PDY], P[PDR]
    reach = P[PREACH]

    # neighbour grid: clear the cells filled last tick (RPX/RPY still hold those positions)
    cell = P[PCELL]
    ncx = grid_head.shape[0]
    ncy = grid_head.shape[1]
    for i in range(n):  # clear the cells filled last tick (from last tick's positions)
        cx = min(max(int(RF[i, RPX] / cell), 0), ncx - 1)
        cy = min(max(int(RF[i, RPY] / cell), 0), ncy - 1)
        grid_head[cx, cy] = -1

    # 1. positions, odometry, blocked and contact counters --------------------------------
    for i in range(n):
        if coll:
            RF[i, RX] = body_pos[i * body_stride]
            RF[i, RY] = body_pos[i * body_stride + 1]
        mx = RF[i, RX] - RF[i, RPX]
        my = RF[i, RY] - RF[i, RPY]
        moved = np.sqrt(mx * mx + my * my)
        RF[i, RDIST] += moved
        RF[i, RPX] = RF[i, RX]
        RF[i, RPY] = RF[i, RY]
        st = RI[i, RSTATUS]
        if st == LOADING:
            RI[i, RT_LOAD] += 1
        elif st == UNLOADING:
            RI[i, RT_UNLOAD] += 1
        elif st == TO_TASK or st == TO_DEPOT:
            cmd = np.sqrt(RF[i, RVX] ** 2 + RF[i, RVY] ** 2)
            if cmd > 0.5 * RF[i, RSPEED] and moved < 0.25 * cmd:
                RI[i, RT_BLOCK] += 1
            else:
                RI[i, RT_MOVE] += 1
        else:
            RI[i, RT_IDLE] += 1

    # neighbour grid (cell >= largest avoidance range), cleared above
    for i in range(n):
        cx = min(max(int(RF[i, RX] / cell), 0), ncx - 1)
        cy = min(max(int(RF[i, RY] / cell), 0), ncy - 1)
        grid_next[i] = grid_head[cx, cy]
        grid_head[cx, cy] = i

    # 2. sensing ---------------------------------------------------------------------------
    if P[PKNOWN] < 0.5:
        sr2 = P[PSENSE] * P[PSENSE]
        for k in range(K):
            if TI[k, TACTIVE] == 0:
                continue
            for i in range(n):
                if known[i, k] == 0:
                    ddx = RF[i, RX] - TF[k, TX]
                    ddy = RF[i, RY] - TF[k, TY]
                    if ddx * ddx + ddy * ddy <= sr2:
                        known[i, k] = 1
                        RI[i, RNEEDS] = 1
                        ev |= EV_SEEN
                        if TI[k, TFOUND] < 0:
                            TI[k, TFOUND] = now
                        if P[PPERFECT] > 0.5:  # perfect communication: the finder tells all
                            for j in range(n):
                                if known[j, k] == 0:
                                    known[j, k] = 1
                                    RI[j, RNEEDS] = 1

    # 3. state machine -----------------------------------------------------------------------
    visit = P[PVISIT] > 0.5
    for i in range(n):
        st = RI[i, RSTATUS]
        k = RI[i, RASSIGN]
        x, y, r = RF[i, RX], RF[i, RY], RF[i, RRAD]
        if st == TO_TASK and k >= 0 and (TI[k, TACTIVE] == 0 or TI[k, TREMAIN] == 0):
            # assigned to a task with nothing left (the world does not queue robots): free
            RI[i, RSTATUS] = IDLE
            RI[i, RASSIGN] = -1
            RI[i, RNEEDS] = 1
            ev |= EV_FREE
        elif (
            st == TO_TASK
            and k >= 0
            and _edge_dist_box(x, y, r, TF[k, TX], TF[k, TY], TF[k, TSIZE]) <= reach
        ):
            if visit:
                # paper 3: a visit task is done when its robot reaches it
                TI[k, TREMAIN] = 0
                TI[k, TDELIV] = TI[k, TWEIGHT]
                if TI[k, TSERVED] < 0:
                    TI[k, TSERVED] = now
                TI[k, TFINISHED] = 1
                ev |= EV_FINISH | _free_slot(RI, k)
            elif TI[k, TREMAIN] > 0:
                # loading starts on the tick of arrival: C_i weight units take C_i ticks
                RI[i, RSTATUS] = LOADING
                st = LOADING
        if st == LOADING:
            # one tick per weight unit; a robot takes min(C_i, remaining) per trip
            if k >= 0 and TI[k, TREMAIN] > 0 and RI[i, RLOAD] < RI[i, RCAP]:
                if RI[i, RLOAD] > 0 and RI[i, RLOADSLOT] != k:
                    RI[i, RSTATUS] = TO_DEPOT
                else:
                    RI[i, RLOAD] += 1
                    RI[i, RLOADSLOT] = k
                    TI[k, TREMAIN] -= 1
                    TI[k, TDEPART] += 1
                    if TI[k, TSERVED] < 0:
                        TI[k, TSERVED] = now
                    if RI[i, RLOAD] >= RI[i, RCAP] or TI[k, TREMAIN] == 0:
                        RI[i, RSTATUS] = TO_DEPOT
                    if TI[k, TREMAIN] == 0:
                        ev |= _free_slot(RI, k)
            elif RI[i, RLOAD] > 0:
                RI[i, RSTATUS] = TO_DEPOT
            else:
                RI[i, RSTATUS] = IDLE if k < 0 else TO_TASK
        elif st == TO_DEPOT:
            d = np.sqrt((x - dxp) ** 2 + (y - dyp) ** 2) - dr - r
            if d <= reach:
                # unloading starts on the tick of arrival, as loading does
                RI[i, RSTATUS] = UNLOADING
                st = UNLOADING
        if st == UNLOADING:
            if RI[i, RLOAD] > 0:
                RI[i, RLOAD] -= 1
                s = RI[i, RLOADSLOT]
                TI[s, TDELIV] += 1
                TI[s, TDEPART] -= 1
                if TI[s, TDELIV] >= TI[s, TWEIGHT] and TI[s, TFINISHED] == 0:
                    TI[s, TFINISHED] = 1
                    ev |= EV_FINISH
            if RI[i, RLOAD] == 0:
                RI[i, RLOADSLOT] = -1
                if k >= 0 and TI[k, TACTIVE] == 1 and TI[k, TREMAIN] > 0:
                    RI[i, RSTATUS] = TO_TASK
                else:
                    RI[i, RSTATUS] = IDLE
                    RI[i, RASSIGN] = -1
                    RI[i, RNEEDS] = 1
                    ev |= EV_FREE
        elif st == IDLE and k >= 0:
            RI[i, RSTATUS] = TO_TASK

    # 4. motor schemas -----------------------------------------------------------------------
    goal_gain = P[PGOAL]
    avr, avr_range = P[PAVR], P[PAVR_RANGE]
    avs, avs_range = P[PAVS], P[PAVS_RANGE]
    explore = P[PKNOWN] < 0.5
    for i in range(n):
        x, y, r = RF[i, RX], RF[i, RY], RF[i, RRAD]
        st = RI[i, RSTATUS]
        k = RI[i, RASSIGN]
        has_goal = True
        gx, gy, gain = 0.0, 0.0, goal_gain
        target_task = -1
        to_depot = st == TO_DEPOT or st == UNLOADING
        if st == TO_TASK or (st == LOADING and k >= 0):
            gx, gy = TF[k, TX], TF[k, TY]
            target_task = k
            if st == LOADING:
                gain *= 0.5
        elif to_depot:
            gx, gy = dxp, dyp
            if st == UNLOADING:
                gain *= 0.5
        elif explore:
            p = wander_ptr[0]
            wr = P[PWANDER]
            if (RF[i, RWX] - x) ** 2 + (RF[i, RWY] - y) ** 2 < wr * wr or RF[i, RWX] < 0:
                RF[i, RWX] = wander[p % wander.shape[0], 0]
                RF[i, RWY] = wander[p % wander.shape[0], 1]
                wander_ptr[0] = p + 1
            gx, gy = RF[i, RWX], RF[i, RWY]
        else:
            has_goal = False
        vx = RF[i, RNX]
        vy = RF[i, RNY]
        dist_goal = 0.0
        if has_goal:
            ddx, ddy = gx - x, gy - y
            dist_goal = np.sqrt(ddx * ddx + ddy * ddy)
            if dist_goal > 1e-9:
                vx += gain * ddx / dist_goal
                vy += gain * ddy / dist_goal
        # avoid-robots, via the grid
        if avr > 0.0 or coll:
            R = avr_range * r
            cx = min(max(int(x / cell), 0), ncx - 1)
            cy = min(max(int(y / cell), 0), ncy - 1)
            touching = 0
            for a in range(max(cx - 1, 0), min(cx + 2, ncx)):
                for b in range(max(cy - 1, 0), min(cy + 2, ncy)):
                    j = grid_head[a, b]
                    while j >= 0:
                        if j != i:
                            ddx = x - RF[j, RX]
                            ddy = y - RF[j, RY]
                            d = np.sqrt(ddx * ddx + ddy * ddy)
                            if d < R and d > 1e-9:
                                w = avr * (R - d) / R
                                vx += w * ddx / d
                                vy += w * ddy / d
                            if d < r + RF[j, RRAD] + 0.5:
                                touching = 1
                        j = grid_next[j]
            if touching == 1 and RI[i, RINCONTACT] == 0:
                RI[i, RCONTACTS] += 1
            RI[i, RINCONTACT] = touching
        # avoid-static: walls, non-goal objects, the depot when not going there
        if avs > 0.0:
            for wd, nx_, ny_ in (
                (x - r, 1.0, 0.0),
                (W - x - r, -1.0, 0.0),
                (y - r, 0.0, 1.0),
                (H - y - r, 0.0, -1.0),
            ):
                if wd < avs_range:
                    w = avs * (avs_range - max(wd, 0.0)) / avs_range
                    vx += w * nx_
                    vy += w * ny_
            if not visit:
                for kk in range(K):
                    if kk == target_task or TI[kk, TACTIVE] == 0:
                        continue
                    d = _edge_dist_box(x, y, r, TF[kk, TX], TF[kk, TY], TF[kk, TSIZE])
                    if d < avs_range:
                        ddx, ddy = x - TF[kk, TX], y - TF[kk, TY]
                        dn = np.sqrt(ddx * ddx + ddy * ddy) + 1e-9
                        w = avs * (avs_range - max(d, 0.0)) / avs_range
                        vx += w * ddx / dn
                        vy += w * ddy / dn
            if not to_depot:
                ddx, ddy = x - dxp, y - dyp
                dn = np.sqrt(ddx * ddx + ddy * ddy) + 1e-9
                d = dn - dr - r
                if d < avs_range:
                    w = avs * (avs_range - max(d, 0.0)) / avs_range
                    vx += w * ddx / dn
                    vy += w * ddy / dn
        # sum in units of V_i, clip to V_i, never overshoot the goal
        V = RF[i, RSPEED]
        vx *= V
        vy *= V
        sp = np.sqrt(vx * vx + vy * vy)
        vmax = V
        if has_goal and not coll and dist_goal < V:
            vmax = dist_goal
        if sp > vmax:
            vx *= vmax / sp
            vy *= vmax / sp
        RF[i, RVX] = vx
        RF[i, RVY] = vy
        vel_out[2 * i] = vx
        vel_out[2 * i + 1] = vy
        if not coll:
            RF[i, RX] = min(max(x + vx, 0.0), W)
            RF[i, RY] = min(max(y + vy, 0.0), H)
    return ev
