"""The source papers' equations and reported numbers, in one place.

Paper 1 = Guerrero & Oliver, *Physical interference impact in multi-robot task allocation
auction methods*; paper 2 = Guerrero & Oliver, *Multi-robot task allocation method for
heterogeneous tasks with priorities* (DARS 2004); paper 3 = Lujak & Mitezović, *On efficiency in
dynamic multi-robot task allocation* (AIRO 2020).

Every layer that needs a paper's constant or paper 1's individual utility (eq. 2) reads it from
here: the world (its no-interference prediction), the auction (bids), the interference fit and
the reports.
"""

from __future__ import annotations

__all__ = [
    "work_capacity",
    "PAPER1_DISTANCES",
    "PAPER1_LOAD_CAPACITY",
    "PAPER1_SPEED",
    "PAPER1_TABLE1",
    "PAPER1_TICKS_51",
    "PAPER1_TICKS_6",
    "PAPER1_DEADLINES",
    "PAPER1_DEADLINE_MET",
    "PAPER1_OBJECTS",
    "PAPER1_REPETITIONS",
    "PAPER1_EXP_MAX_REL_ERROR",
    "table1_interference",
    "table1_group_ratio",
]


def work_capacity(load_capacity: float, speed: float, distance: float) -> float:
    """Paper 1, eq. 2: weight one robot moves to the depot per tick, ``C V / (2 (C V + d))``.

    ``distance`` is the distance the robot drives between loading and unloading (see
    :func:`mrta_env.geometry.driven_distance` for this world's), the paper's ``d``."""
    cv = load_capacity * speed
    return cv / (2.0 * (cv + distance))


#: Paper 1 §5.1: the object-depot distances D1..D7 (du).
PAPER1_DISTANCES: tuple[float, ...] = (138.0, 184.0, 247.0, 282.0, 329.0, 359.0, 399.0)
#: Paper 1 §5.1 and §6: every robot has load capacity 2 and speed 3 du/tick.
PAPER1_LOAD_CAPACITY = 2
PAPER1_SPEED = 3.0
#: Paper 1 §5.1 episodes last 40000 ticks, §6 episodes 35000, repeated 4 times.
PAPER1_TICKS_51 = 40000
PAPER1_TICKS_6 = 35000
PAPER1_REPETITIONS = 4

#: Paper 1, Table 1: (α, β, γ) of I(N) = α N² + β N + γ per 1000 ticks, at D1..D7.
PAPER1_TABLE1: dict[float, tuple[float, float, float]] = {
    138.0: (0.3589, 7.5029, -12.3571),
    184.0: (0.3476, 2.964, -4.2857),
    247.0: (0.2432, 1.3347, -2.0107),
    282.0: (0.2006, 1.062, -1.6321),
    329.0: (0.1619, 0.4737, -0.6071),
    359.0: (0.1494, 0.37337, -0.5071),
    399.0: (0.1071, 0.405, -0.5),
}

#: Paper 1 §5.1: "the error of the estimated work capacity of the group is lower than 5.3%"
#: for the exponential fit (eq. 7).
PAPER1_EXP_MAX_REL_ERROR = 0.053

#: Paper 1 §6: the deadlines tried (ticks).
PAPER1_DEADLINES: tuple[int, ...] = (900, 1200, 1500)
#: Paper 1 §6 (Fig. 5-6 and text): share of objects finished before their deadline,
#: (without interference, with interference), by deadline; DL 1500 "no significant difference".
PAPER1_DEADLINE_MET: dict[int, tuple[float, float]] = {1200: (0.634, 0.887), 900: (0.24, 0.426)}
#: Paper 1 §6 at DL 1200: objects transported in all 4 runs, (without, with) interference.
PAPER1_OBJECTS: tuple[int, int] = (557, 604)


def table1_interference(n: int, distance: float) -> float:
    """Paper 1's I(N) per tick (Table 1 is per 1000 ticks) at one of D1..D7."""
    a, b, g = PAPER1_TABLE1[float(distance)]
    return (a * n * n + b * n + g) / 1000.0


def table1_group_ratio(n: int, distance: float) -> float:
    """Paper 1's group delivery relative to N × one robot, from Table 1 and eq. 2-4.

    ``(N wc − I(N)) / (N (wc − I(1)))`` with ``wc`` eq. 2 at the paper's ``d`` (C = 2, V = 3):
    the paper's own single robot is ``wc − I(1)``."""
    wc = work_capacity(PAPER1_LOAD_CAPACITY, PAPER1_SPEED, distance)
    one = wc - table1_interference(1, distance)
    return (n * wc - table1_interference(n, distance)) / (n * one)
