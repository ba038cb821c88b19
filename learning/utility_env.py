"""The utility env: each robot's action is its *work capacity* for every task slot, and paper 1's
leader auction reads it wherever it reads eq. 2 — the learned network is the auction's utility
function in the paper's sense, not only its ranking.

| Import             | ``from learning.utility_env import utility_env; env = utility_env("deadline")`` |
|--------------------|-------------------------------------------------------------------------------|
| Actions            | Continuous                                                                    |
| Parallel API       | Yes                                                                           |
| Agents             | ``robot_0 … robot_{n-1}``, as in the base env                                 |
| Action shape       | (K,), K = ``tasks.count``                                                     |
| Action values      | [-1, 1]: the robot's work capacity for each task slot, squashed (below)       |
| Observation shape  | (D + 2 + 3 K,), D = the base env's observation size                           |
| Observation values | [-1, 1] (per-field bounds below)                                              |

At every decision (a step of the base env, event mode by default) every robot sends one value
per task slot. They are mapped to work capacities (:func:`capacity_of`) and handed to
:class:`LearnedCapacityAuction`, which is :class:`baselines.guerrero_oliver.GuerreroOliver`
itself — the same code as the ``guerrero_oliver`` baseline — with its capacity table
(:meth:`~baselines.guerrero_oliver.GuerreroOliver.capacity_table`, the one table every rule
reads) supplied instead of computed from eq. 2. So the network's capacities decide:

* the **election** (the best candidate: highest capacity) and the auction's **ranking**;
* the **eq. 1 stop rule**, ``taskWorkLoad / Σ capacity <= DL``: how many robots a group takes;
* with ``interference="polynomial"`` (off by default), the **admission** rule of eq. 5 and the
  group capacity of eq. 3-4; and the ``need`` aggregation reads, if it is on.

This differs from the bid mode (:mod:`learning.bid_env`), whose bids only rank and leave eq. 2
to decide group sizes. The interference term is off by default: the network carries the group
effect through what it observes of the group being formed (the fields below). The auction's own
options are given as ``auction={...}`` (``deadline_mode``: ``full``, the default, or
``remaining``; ``interference``: ``none`` or ``polynomial``, ...).

### Actions and the squashing

``Box(-1, 1, (K,), float32)`` per robot, value ``a_k`` for slot k; values outside [-1, 1] are
clipped (as SB3 clips). The capacity is log-uniform over ``[CAP_LOW, CAP_HIGH]``:

``capacity = CAP_LOW * (CAP_HIGH / CAP_LOW) ** ((a + 1) / 2)``, ``CAP_LOW = 1e-3``,
``CAP_HIGH = 0.5``

— always > 0; ``CAP_HIGH`` is eq. 2's bound (``C V / (2 (C V + d)) < 1/2``), and ``a = 0``
gives their geometric mean, 0.022, about eq. 2 in the ``deadline`` scenario (0.020–0.023), so
an untrained network starts near the paper's capacities and a factor 22 either side is a
unit of action. :func:`action_of` is the inverse (a robot bidding eq. 2 exactly sends
``action_of(eq. 2)``; eq. 2 values below ``CAP_LOW`` cannot be sent). A wrong shape or a
non-finite value raises ``ValueError`` naming the agent; unknown or missing agent keys raise
as in the base env. A robot already in a group sends values that are not read.

### Observations

One flat ``Box`` per robot: the base env's observation vector (indices ``0 .. D-1``, the action
mask left out), then the auction's state as this robot knows it (same sizes as the bid env,
so :mod:`learning.nets` reads it with the same per-slot layout):

| index              | field                                                              | range  |
|--------------------|--------------------------------------------------------------------|--------|
| 0 .. D-1           | the base env's observation (``mrta_env.environment``, same order)  | [-1, 1] |
| D                  | in a group (the auction will not read this robot's values)          | {0, 1} |
| D + 1              | leads a group                                                      | {0, 1} |
| then per slot k (3 each):                                                            |||
| +0                 | own paper 1 eq. 2 work capacity for the task, × 2 (0 if closed)    | [0, 1] |
| +1                 | the task has a leader                                              | {0, 1} |
| +2                 | the size of its group / the team size (0 if unled)                  | [0, 1] |

### Rewards, termination, truncation, infos

Those of the base env (one shared team reward: on-time bonus, ``missed_penalty``, the weight
term, as the scenario sets them; truncated at ``world.ticks`` or ``max_cycles``).
``infos[agent]`` adds ``task_action``, the task-choice action the auction gave the robot.

### Arguments

``utility_env(scenario="deadline", render_mode=None, max_cycles=None, auction=None,
**overrides)``: the base env's arguments, plus ``auction``, the ``guerrero_oliver``
parameters.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from baselines.base import check_params
from baselines.guerrero_oliver import GuerreroOliver, work_capacity_table
from learning.bid_env import N_SELF_EXTRA, N_SLOT_EXTRA, BidEnv, observation_size
from mrta_env.environment import MRTAParallelEnv
from mrta_env.snapshot import Snapshot

__all__ = [
    "UtilityEnv",
    "utility_env",
    "LearnedCapacityAuction",
    "utility_observations",
    "observation_size",
    "capacity_of",
    "action_of",
    "CAP_LOW",
    "CAP_HIGH",
]

#: the capacity of action -1 and of action +1 (the squashing is log-uniform in between)
CAP_LOW = 1e-3
CAP_HIGH = 0.5
_LOG_SPAN = float(np.log(CAP_HIGH / CAP_LOW))


def capacity_of(actions: np.ndarray) -> np.ndarray:
    """The work capacities of actions in [-1, 1] (clipped first):
    ``CAP_LOW * (CAP_HIGH / CAP_LOW) ** ((a + 1) / 2)``, > 0 (module docstring)."""
    a = np.clip(np.asarray(actions, dtype=float), -1.0, 1.0)
    return CAP_LOW * np.exp(_LOG_SPAN * (a + 1.0) / 2.0)


def action_of(capacities: np.ndarray) -> np.ndarray:
    """The action whose :func:`capacity_of` is ``capacities`` (the inverse, to rounding);
    ``ValueError`` for a capacity outside ``[CAP_LOW, CAP_HIGH]``."""
    c = np.asarray(capacities, dtype=float)
    if not ((c >= CAP_LOW) & (c <= CAP_HIGH)).all():
        raise ValueError(f"capacities must be in [{CAP_LOW:g}, {CAP_HIGH:g}]")
    return 2.0 * np.log(c / CAP_LOW) / _LOG_SPAN - 1.0


class LearnedCapacityAuction(GuerreroOliver):
    """``guerrero_oliver``'s auction whose work capacities are supplied: per decision by
    :meth:`act_with` (an ``(n_robots, K)`` table), or by ``capacity(snap)``, a function of the
    snapshot. Every rule reads them (the election, the ranking, eq. 1, eq. 3-5); the other
    parameters are ``guerrero_oliver``'s, validated as ``baselines.make`` validates them."""

    def __init__(
        self, capacity: Callable[[Snapshot], np.ndarray] | None = None, **params: Any
    ) -> None:
        super().__init__(**check_params("guerrero_oliver", params))
        self.capacity = capacity
        self._supplied: np.ndarray | None = None

    def capacity_table(self, snap: Snapshot) -> np.ndarray:
        """The supplied capacities of this decision (see the class docstring)."""
        if self._supplied is not None:
            return self._supplied
        if self.capacity is None:
            raise RuntimeError("no work capacities supplied: call act_with(env, capacities)")
        return np.asarray(self.capacity(snap), dtype=float)

    def act_with(self, env: Any, capacities: np.ndarray) -> dict[str, int]:
        """One decision of the auction with ``capacities`` ``(n_robots, K)`` as every robot's
        work capacity for every task slot (rows of robots in a group are not read)."""
        self._supplied = np.asarray(capacities, dtype=float)
        self._capacity_table = None  # the table of this decision, not a cached one
        try:
            return self.act(env)
        finally:
            self._supplied = None


def utility_observations(
    base_obs: np.ndarray, auction: GuerreroOliver, snap: Snapshot
) -> np.ndarray:
    """The utility env's observations ``(n, D + 2 + 3 K)`` from the base env's ``(n, D)``
    vectors and the auction's state (module docstring); shared with the ``learned`` policy."""
    n, K = len(snap.robots), len(snap.tasks)
    extra = np.zeros((n, N_SELF_EXTRA + N_SLOT_EXTRA * K), np.float32)
    leaders = {g.leader for g in auction.groups.values()}
    for i in auction.group_of:
        extra[i, 0] = 1.0
        extra[i, 1] = float(i in leaders)
    eq2 = work_capacity_table(snap.robots, snap.tasks, snap)  # paper 1, eq. 2
    led = {g.slot: g for g in auction.groups.values()}
    for t in snap.tasks:
        o = N_SELF_EXTRA + N_SLOT_EXTRA * t.slot
        if not t.open:
            continue
        # eq. 2 is < 1/2 by construction: C V / (2 (C V + d))
        extra[:, o] = 2.0 * eq2[:, t.slot]
        g = led.get(t.slot)
        if g is not None and g.uid == t.uid:
            extra[:, o + 1] = 1.0
            extra[:, o + 2] = len(g.members) / n
    return np.concatenate([np.asarray(base_obs, np.float32), extra], axis=1)


class UtilityEnv(BidEnv):
    """PettingZoo ParallelEnv of work capacities over the base env; see the module
    docstring."""

    metadata = dict(MRTAParallelEnv.metadata, name="mrta_utility_v0")
    #: the mode whose set-network layout reads this env's observations (learning.nets)
    layout_mode = "utility"

    def __init__(
        self,
        scenario: Any = "deadline",
        render_mode: str | None = None,
        max_cycles: int | None = None,
        auction: dict[str, Any] | None = None,
        **overrides: Any,
    ):
        # the bid env checks the auction parameters (ValueError naming the bad one)
        super().__init__(scenario, render_mode, max_cycles, auction, **overrides)
        self.auction: LearnedCapacityAuction = LearnedCapacityAuction(**self.auction_params)

    def _observations(self, base_obs: dict[str, Any]) -> dict[str, np.ndarray]:
        if not base_obs:
            return {}
        rows = np.zeros((self.n, self.base_dim), np.float32)
        for a, o in base_obs.items():
            rows[self.agent_index[a]] = self._base_vector(o)
        obs = utility_observations(rows, self.auction, self.base.snapshot())
        return {a: obs[self.agent_index[a]] for a in base_obs}

    def capacities(self, actions: dict[str, Any]) -> np.ndarray:
        """The ``(n, K)`` work capacities of one step's ``actions`` (checked: every live agent,
        shape ``(K,)``, finite values; module docstring)."""
        values = self.slot_values(actions, "capacities", "sends its capacities")
        return capacity_of(values)

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        return self._play(self.auction.act_with(self.base, self.capacities(actions)))


def utility_env(
    scenario: Any = "deadline",
    render_mode: str | None = None,
    max_cycles: int | None = None,
    auction: dict[str, Any] | None = None,
    **overrides: Any,
) -> UtilityEnv:
    """The utility ParallelEnv; see the module docstring."""
    return UtilityEnv(
        scenario, render_mode=render_mode, max_cycles=max_cycles, auction=auction, **overrides
    )
