"""Observation, action mask and global state of the env, read from the world's arrays.

The layout is written once, in the field tables below (:data:`SELF_FIELDS`, :data:`TASK_FIELDS`,
:data:`NEARBY_FIELDS`; :data:`STATE_ROBOT`, :data:`STATE_TASK` for ``state()``): the offsets
the numba pass writes at, the Box bounds of the env (:func:`bounds`) and the table of the env's
docstring (:func:`docstring_table`) are all derived from them. Only the commanded velocity, the
time to deadline (on both scales) and the counts on the fixed team scale are clipped; every other
field is inside its bounds by construction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from mrta_env.kernel import (
    STATUS_NAMES,
    RobotFloat,
    RobotInt,
    TaskFloat,
    TaskInt,
    tables_fingerprint,
)
from mrta_env.schema import PRIORITIES

#: :func:`mrta_env.kernel.tables_fingerprint` of the tables this module's numba code was
#: written for. numba's cache checks only this file for changes, so a changed table must
#: change this line (the import below refuses a mismatch): then the cached code is rebuilt.
KERNEL_TABLES = "1345b249709ab018"
if tables_fingerprint() != KERNEL_TABLES:  # pragma: no cover - a developer's edit
    raise ImportError(
        "mrta_env.kernel's column tables changed: set mrta_env.observe.KERNEL_TABLES = "
        f"{tables_fingerprint()!r}, so that numba rebuilds this module's cached code"
    )
#: the top of the priority scale (:data:`mrta_env.schema.PRIORITIES`) the observations divide
#: by; written out in this file for the same reason as :data:`KERNEL_TABLES`
_TOP_PRIORITY = 5.0
if PRIORITIES[-1] != _TOP_PRIORITY:  # pragma: no cover - a developer's edit
    raise ImportError(
        f"mrta_env.schema.PRIORITIES ends at {PRIORITIES[-1]}: set "
        "mrta_env.observe._TOP_PRIORITY to it, so that numba rebuilds this module's cached code"
    )

__all__ = [
    "DEADLINE_SCALE",
    "TEAM_SCALE",
    "Field",
    "SELF_FIELDS",
    "TASK_FIELDS",
    "NEARBY_FIELDS",
    "STATE_ROBOT",
    "STATE_TASK",
    "obs_dim",
    "split_observation",
    "bounds",
    "docstring_table",
    "dim_formula",
    "state_dim",
    "state_bounds",
    "state_vector",
    "observe",
    "observe_counted",
]

#: ticks that read 1.0 in the fields on a fixed time scale (``task.deadline_left``,
#: ``task.deadline_length``): the same tick count reads the same value whatever the task's
#: deadline, so one policy can compare tasks across deadlines (600 .. 1500 ticks read 0.3 ..
#: 0.75); written out in this file for the same reason as :data:`KERNEL_TABLES`
DEADLINE_SCALE = 2000.0
#: robots that read 1.0 in ``team_size`` and ``free_robots`` (clipped above)
TEAM_SCALE = 32.0

K_SIZED = "K"
"""The size of a field with one entry per task slot."""


@dataclass(frozen=True)
class Field:
    """One field of an observation block: ``size`` entries in ``[low, high]``."""

    name: str
    size: int | str
    """A number of entries, or :data:`K_SIZED` (one per task slot)."""
    low: float
    high: float
    description: str
    binary: bool = False
    """Values in {0, 1} (a flag or a one-hot)."""


#: the robot's own block, at the start of the vector
SELF_FIELDS: tuple[Field, ...] = (
    Field("position", 2, 0, 1, "own position x / W, y / H"),
    Field("velocity", 2, -1, 1, "own velocity / own speed V_i (clipped)"),
    Field("capacity", 1, 0, 1, "load capacity C_i / the team's largest"),
    Field("speed", 1, 0, 1, "speed V_i / the team's largest"),
    Field("load", 1, 0, 1, "carried load / C_i"),
    Field(
        "status",
        len(STATUS_NAMES),
        0,
        1,
        "status one-hot: " + ", ".join(STATUS_NAMES),
        binary=True,
    ),
    Field("assignment", K_SIZED, 0, 1, "assignment one-hot over the K slots (all 0 = none)", True),
    Field("depot", 2, -1, 1, "depot position relative to the robot, dx / W, dy / H"),
    Field("time", 1, 0, 1, "episode time elapsed, tick / ``world.ticks``"),
    Field("team_size", 1, 0, 1, f"team size n / {TEAM_SCALE:g} (clipped)"),
    Field("free_robots", 1, 0, 1, f"robots without a task / {TEAM_SCALE:g} (clipped)"),
)
#: one block per task slot, after the own block (all 0 if the robot does not know the task)
TASK_FIELDS: tuple[Field, ...] = (
    Field("known", 1, 0, 1, "known (task present and known to this robot)", binary=True),
    Field("position", 2, -1, 1, "task position relative to the robot, dx / W, dy / H"),
    Field("remaining", 1, 0, 1, "remaining weight at the object / its weight"),
    Field("deadline", 1, -1, 1, "time to deadline / deadline (1 without deadline, < 0 late)"),
    Field(
        "deadline_left",
        1,
        -1,
        1,
        f"time to deadline in ticks / {DEADLINE_SCALE:g} (clipped; 1 without deadline)",
    ),
    Field(
        "deadline_length",
        1,
        0,
        1,
        f"the task's deadline in ticks / {DEADLINE_SCALE:g} (clipped; 1 without deadline)",
    ),
    Field("priority", 1, 0, 1, f"priority / {PRIORITIES[-1]}"),
    Field("coalition", 1, 0, 1, "coalition size (robots assigned) / n"),
    Field("depot_distance", 1, 0, 1, "object-depot distance / arena diagonal"),
    Field("distance", 1, 0, 1, "robot-object distance / arena diagonal"),
    Field("assigned", 1, 0, 1, "assigned to this robot", binary=True),
)
#: one block per listed nearby robot (``env.nearby_robots``), nearest first, 0-padded
NEARBY_FIELDS: tuple[Field, ...] = (
    Field("position", 2, -1, 1, "position relative to the robot, dx / W, dy / H"),
    Field("load", 1, 0, 1, "its load / its capacity"),
    Field("same_task", 1, 0, 1, "serves the same task", binary=True),
)


def _offsets(fields: tuple[Field, ...]) -> dict[str, tuple[int, int]]:
    """Offset of every field as ``(c, m)``: ``c + m * K``."""
    out: dict[str, tuple[int, int]] = {}
    c = m = 0
    for f in fields:
        out[f.name] = (c, m)
        if f.size == K_SIZED:
            m += 1
        else:
            c += int(f.size)
    out[""] = (c, m)  # the block's size
    return out


_SELF = _offsets(SELF_FIELDS)
_TASK = _offsets(TASK_FIELDS)
_NEAR = _offsets(NEARBY_FIELDS)
if _TASK[""][1] or _NEAR[""][1]:
    raise ValueError("only the own block may hold a field sized by K")

#: block sizes (the own block also holds ``N_SELF_PER_K`` entries per task slot)
N_SELF, N_SELF_PER_K = _SELF[""]
N_TASK = _TASK[""][0]
N_NEAR = _NEAR[""][0]

# offsets the numba pass writes at (a field after the K-sized one adds ``per_k * K``)
S_POSITION = _SELF["position"][0]
S_VELOCITY = _SELF["velocity"][0]
S_CAPACITY = _SELF["capacity"][0]
S_SPEED = _SELF["speed"][0]
S_LOAD = _SELF["load"][0]
S_STATUS = _SELF["status"][0]
S_ASSIGNMENT = _SELF["assignment"][0]
S_DEPOT, S_DEPOT_PER_K = _SELF["depot"]
S_TIME, S_TIME_PER_K = _SELF["time"]
S_TEAM, S_TEAM_PER_K = _SELF["team_size"]
S_FREE, S_FREE_PER_K = _SELF["free_robots"]
T_KNOWN = _TASK["known"][0]
T_POSITION = _TASK["position"][0]
T_REMAINING = _TASK["remaining"][0]
T_DEADLINE = _TASK["deadline"][0]
T_DEADLINE_LEFT = _TASK["deadline_left"][0]
T_DEADLINE_LENGTH = _TASK["deadline_length"][0]
T_PRIORITY = _TASK["priority"][0]
T_COALITION = _TASK["coalition"][0]
T_DEPOT_DISTANCE = _TASK["depot_distance"][0]
T_DISTANCE = _TASK["distance"][0]
T_ASSIGNED = _TASK["assigned"][0]
NB_POSITION = _NEAR["position"][0]
NB_LOAD = _NEAR["load"][0]
NB_SAME_TASK = _NEAR["same_task"][0]

# indices of the scalar parameter vector ``prm`` of :func:`observe`
OW, OH, ODIAG, ODX, ODY, OTIME, ONOW, OCAPMAX, OSPEEDMAX = range(9)
N_O = 9


def obs_dim(K: int, M: int) -> int:
    """Length of one robot's observation vector (without the mask)."""
    return N_SELF + N_SELF_PER_K * K + N_TASK * K + N_NEAR * M


def split_observation(o: object, K: int) -> tuple[np.ndarray, np.ndarray]:
    """``(observation, action_mask)`` of one robot's observation as the env hands it out: a
    dict, or a flat vector (``env.observation: flat``) whose last ``K + 2`` values are the
    mask."""
    if isinstance(o, dict):
        return np.asarray(o["observation"]), np.asarray(o["action_mask"])
    o = np.asarray(o)
    return o[: -(K + 2)], o[-(K + 2) :]


def _size(f: Field, K: int) -> int:
    return K if f.size == K_SIZED else int(f.size)


def bounds(K: int, M: int) -> tuple[np.ndarray, np.ndarray]:
    """``(low, high)`` float32 bounds of one observation vector, field by field."""
    low = np.empty(obs_dim(K, M), dtype=np.float32)
    high = np.empty_like(low)
    blocks = [(0, SELF_FIELDS)]
    base = N_SELF + N_SELF_PER_K * K
    blocks += [(base + N_TASK * k, TASK_FIELDS) for k in range(K)]
    base += N_TASK * K
    blocks += [(base + N_NEAR * j, NEARBY_FIELDS) for j in range(M)]
    for start, fields in blocks:
        at = start
        for f in fields:
            n = _size(f, K)
            low[at : at + n] = f.low
            high[at : at + n] = f.high
            at += n
    return low, high


def dim_formula() -> str:
    """The observation length as the docstring writes it, e.g. ``15 + K + 10 K + 4 M``."""
    per_k = "" if N_SELF_PER_K == 0 else (" + K" if N_SELF_PER_K == 1 else f" + {N_SELF_PER_K} K")
    return f"{N_SELF}{per_k} + {N_TASK} K + {N_NEAR} M"


def _term(c: int, m: int, relative: bool) -> str:
    if m == 0:
        return f"+{c}" if relative else str(c)
    k = "K" if m == 1 else f"{m}K"
    return f"{c}+{k}"


def _index(c: int, m: int, size: int | str, relative: bool) -> str:
    first = _term(c, m, relative)
    if size == K_SIZED:
        return f"{first} .. {first}+K-1"
    if size == 1:
        return first
    last = _term(c + int(size) - 1, m, relative)
    return f"{first}, {last}" if size == 2 else f"{first} .. {last}"


def docstring_table() -> str:
    """The observation table of the env's docstring (Markdown), written from the field tables."""
    widths = (18, 60, 7)

    def row(*cells: str) -> str:
        return "| " + " | ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)) + " |"

    def span(text: str) -> str:
        return "| " + text.ljust(sum(widths) + 3 * (len(widths) - 1) - 1) + "|||"

    def block(fields: tuple[Field, ...], relative: bool) -> list[str]:
        out, offsets = [], _offsets(fields)
        for f in fields:
            c, m = offsets[f.name]
            rng = "{0, 1}" if f.binary else f"[{f.low:g}, {f.high:g}]"
            out.append(row(_index(c, m, f.size, relative), f.description, rng))
        return out

    lines = [row("index", "field", "range"), "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
    lines += block(SELF_FIELDS, relative=False)
    lines.append(
        span(f"then per slot k ({N_TASK} each; all 0 if the robot does not know the task):")
    )
    lines += block(TASK_FIELDS, relative=True)
    lines.append(span(f"then per nearby robot j ({N_NEAR} each, nearest first, 0-padded):"))
    lines += block(NEARBY_FIELDS, relative=True)
    return "\n".join(lines)


@njit(cache=True)
def observe(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    known: np.ndarray,
    coalition: np.ndarray,
    prm: np.ndarray,
    M: int,
    obs: np.ndarray,
    mask: np.ndarray,
) -> None:
    """Fill ``obs`` (n, D) float32 and ``mask`` (n, K + 2) int8 in place."""
    n = RF.shape[0]
    K = TF.shape[0]
    W, H, diag = prm[OW], prm[OH], prm[ODIAG]
    dpx, dpy = prm[ODX], prm[ODY]
    obs[:, :] = 0.0
    mask[:, :] = 0
    base = N_SELF + N_SELF_PER_K * K
    s_depot = S_DEPOT + S_DEPOT_PER_K * K
    s_time = S_TIME + S_TIME_PER_K * K
    s_team = S_TEAM + S_TEAM_PER_K * K
    s_free = S_FREE + S_FREE_PER_K * K
    team = min(n / TEAM_SCALE, 1.0)
    free_share = min((n - coalition.sum()) / TEAM_SCALE, 1.0)  # robots on no slot
    for i in range(n):
        o = obs[i]
        x, y = RF[i, RobotFloat.X], RF[i, RobotFloat.Y]
        V = RF[i, RobotFloat.SPEED]
        o[S_POSITION] = x / W
        o[S_POSITION + 1] = y / H
        o[S_VELOCITY] = RF[i, RobotFloat.VX] / V
        o[S_VELOCITY + 1] = RF[i, RobotFloat.VY] / V
        o[S_CAPACITY] = RI[i, RobotInt.CAPACITY] / prm[OCAPMAX]
        o[S_SPEED] = V / prm[OSPEEDMAX]
        o[S_LOAD] = RI[i, RobotInt.LOAD] / RI[i, RobotInt.CAPACITY]
        o[S_STATUS + RI[i, RobotInt.STATUS]] = 1.0
        a = RI[i, RobotInt.TASK]
        if a >= 0:
            o[S_ASSIGNMENT + a] = 1.0
        o[s_depot] = (dpx - x) / W
        o[s_depot + 1] = (dpy - y) / H
        o[s_time] = prm[OTIME]
        o[s_team] = team
        o[s_free] = free_share
        mask[i, 0] = 1
        mask[i, K + 1] = 1
        for k in range(K):
            if TI[k, TaskInt.ACTIVE] == 0 or known[i, k] == 0:
                continue
            if TI[k, TaskInt.REMAINING] > 0:
                mask[i, 1 + k] = 1
            f = base + N_TASK * k
            dx = TF[k, TaskFloat.X] - x
            dy = TF[k, TaskFloat.Y] - y
            o[f + T_KNOWN] = 1.0
            o[f + T_POSITION] = dx / W
            o[f + T_POSITION + 1] = dy / H
            o[f + T_REMAINING] = TI[k, TaskInt.REMAINING] / max(TI[k, TaskInt.WEIGHT], 1)
            dl = TI[k, TaskInt.DEADLINE]
            if dl > 0:
                left = dl - (prm[ONOW] - TI[k, TaskInt.APPEAR])
                o[f + T_DEADLINE] = left / dl
                o[f + T_DEADLINE_LEFT] = left / DEADLINE_SCALE
                o[f + T_DEADLINE_LENGTH] = min(dl / DEADLINE_SCALE, 1.0)
            else:
                o[f + T_DEADLINE] = 1.0
                o[f + T_DEADLINE_LEFT] = 1.0
                o[f + T_DEADLINE_LENGTH] = 1.0
            o[f + T_PRIORITY] = TI[k, TaskInt.PRIORITY] / _TOP_PRIORITY
            o[f + T_COALITION] = coalition[k] / n
            o[f + T_DEPOT_DISTANCE] = (
                np.sqrt((TF[k, TaskFloat.X] - dpx) ** 2 + (TF[k, TaskFloat.Y] - dpy) ** 2) / diag
            )
            o[f + T_DISTANCE] = np.sqrt(dx * dx + dy * dy) / diag
            o[f + T_ASSIGNED] = 1.0 if a == k else 0.0
        if M > 0 and n > 1:
            _nearby(RF, RI, i, M, base + N_TASK * K, W, H, o)
        # the fields that are clipped by design (documented in the env docstring): the
        # commanded velocity (rounding), the time to deadline of a late task (both scales) and
        # the counts on the fixed team scale; every other field lies in its bounds by
        # construction, which the tests check
        o[S_VELOCITY] = min(max(o[S_VELOCITY], -1.0), 1.0)
        o[S_VELOCITY + 1] = min(max(o[S_VELOCITY + 1], -1.0), 1.0)
        for k in range(K):
            f = base + N_TASK * k
            o[f + T_DEADLINE] = min(max(o[f + T_DEADLINE], -1.0), 1.0)
            o[f + T_DEADLINE_LEFT] = min(max(o[f + T_DEADLINE_LEFT], -1.0), 1.0)


@njit(cache=True)
def observe_counted(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    known: np.ndarray,
    prm: np.ndarray,
    M: int,
    obs: np.ndarray,
    mask: np.ndarray,
    coalition: np.ndarray,
) -> int:
    """:func:`observe` with the coalition sizes counted first, into ``coalition`` (K,) int64,
    in the same call; returns the weight delivered from the objects present now (what
    ``World.weight_delivered`` adds to the finished tasks' weight)."""
    coalition[:] = 0
    for i in range(RI.shape[0]):
        k = RI[i, RobotInt.TASK]
        if k >= 0:
            coalition[k] += 1
    observe(RF, RI, TF, TI, known, coalition, prm, M, obs, mask)
    delivered = 0
    for k in range(TI.shape[0]):
        if TI[k, TaskInt.ACTIVE] == 1:
            delivered += TI[k, TaskInt.DELIVERED]
    return delivered


@njit(cache=True)
def _nearby(RF, RI, i, M, start, W, H, o) -> None:
    n = RF.shape[0]
    d = np.empty(n)
    for j in range(n):
        if j == i:
            d[j] = np.inf
        else:
            d[j] = (RF[j, RobotFloat.X] - RF[i, RobotFloat.X]) ** 2 + (
                RF[j, RobotFloat.Y] - RF[i, RobotFloat.Y]
            ) ** 2
    order = np.argsort(d, kind="mergesort")
    a = RI[i, RobotInt.TASK]
    for s in range(min(M, n - 1)):
        j = order[s]
        f = start + N_NEAR * s
        o[f + NB_POSITION] = (RF[j, RobotFloat.X] - RF[i, RobotFloat.X]) / W
        o[f + NB_POSITION + 1] = (RF[j, RobotFloat.Y] - RF[i, RobotFloat.Y]) / H
        o[f + NB_LOAD] = RI[j, RobotInt.LOAD] / RI[j, RobotInt.CAPACITY]
        o[f + NB_SAME_TASK] = 1.0 if (a >= 0 and RI[j, RobotInt.TASK] == a) else 0.0


# ------------------------------------------------------------------------- global state

#: ``state()``: one row per robot ``(name, low, high, description)``, in order
STATE_ROBOT: tuple[tuple[str, float, float, str], ...] = (
    ("x", 0, 1, "x / W"),
    ("y", 0, 1, "y / H"),
    ("load", 0, 1, "load / C_i"),
    ("status", 0, 1, "status / 4"),
    ("assignment", 0, 1, "(assignment + 1) / K"),
    ("speed", 0, 1, "V_i / the team's largest"),
)
#: then one row per task slot (declared bounds [-1, 1]), then ``tick / world.ticks``
STATE_TASK: tuple[tuple[str, float, float, str], ...] = (
    ("active", -1, 1, "active"),
    ("x", -1, 1, "x / W"),
    ("y", -1, 1, "y / H"),
    ("remaining", -1, 1, "remaining weight / weight"),
    ("deadline", -1, 1, "time to deadline / deadline (clipped; 1 without deadline)"),
    (
        "deadline_left",
        -1,
        1,
        f"time to deadline in ticks / {DEADLINE_SCALE:g} (clipped; 1 without deadline)",
    ),
    ("priority", -1, 1, f"priority / {PRIORITIES[-1]}"),
    ("coalition", -1, 1, "coalition size / n"),
)
_STATE_TIME_LOW = -1.0


def state_dim(n: int, K: int) -> int:
    """Length of the global state vector."""
    return n * len(STATE_ROBOT) + K * len(STATE_TASK) + 1


def state_bounds(n: int, K: int) -> tuple[np.ndarray, np.ndarray]:
    """``(low, high)`` float32 bounds of the global state vector."""
    low = np.concatenate(
        [
            np.tile([f[1] for f in STATE_ROBOT], n),
            np.tile([f[1] for f in STATE_TASK], K),
            [_STATE_TIME_LOW],
        ]
    ).astype(np.float32)
    high = np.concatenate(
        [np.tile([f[2] for f in STATE_ROBOT], n), np.tile([f[2] for f in STATE_TASK], K), [1.0]]
    ).astype(np.float32)
    return low, high


def state_vector(
    RF: np.ndarray,
    RI: np.ndarray,
    TF: np.ndarray,
    TI: np.ndarray,
    coalition: np.ndarray,
    tick: int,
    ticks: int,
    W: float,
    H: float,
    speed_max: float,
) -> np.ndarray:
    """The global state (:data:`STATE_ROBOT` per robot, :data:`STATE_TASK` per slot, then
    ``tick / ticks``), float32, in bounds by construction."""
    n, K = RF.shape[0], TF.shape[0]
    r = np.stack(
        [
            RF[:, RobotFloat.X] / W,
            RF[:, RobotFloat.Y] / H,
            RI[:, RobotInt.LOAD] / RI[:, RobotInt.CAPACITY],
            RI[:, RobotInt.STATUS] / 4.0,
            (RI[:, RobotInt.TASK] + 1) / K,
            RF[:, RobotFloat.SPEED] / speed_max,
        ],
        axis=1,
    )
    deadline = TI[:, TaskInt.DEADLINE]
    age = tick - TI[:, TaskInt.APPEAR]
    t = np.stack(
        [
            TI[:, TaskInt.ACTIVE].astype(float),
            TF[:, TaskFloat.X] / W,
            TF[:, TaskFloat.Y] / H,
            TI[:, TaskInt.REMAINING] / np.maximum(TI[:, TaskInt.WEIGHT], 1),
            np.clip(np.where(deadline > 0, (deadline - age) / np.maximum(deadline, 1), 1.0), -1, 1),
            np.clip(np.where(deadline > 0, (deadline - age) / DEADLINE_SCALE, 1.0), -1, 1),
            TI[:, TaskInt.PRIORITY] / _TOP_PRIORITY,
            coalition / n,
        ],
        axis=1,
    )
    s = np.concatenate([r.ravel(), t.ravel(), [tick / ticks]])
    return s.astype(np.float32)
