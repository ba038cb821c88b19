"""What a policy decided over an episode, counted beside the env (which stays untouched).

:class:`DecisionCounter` watches the episode loop (:func:`baselines.rollout.run_episode` with
``diagnosis=True``): before each step it reads, from the env's snapshot, which robots are
*free* (no task: :attr:`~mrta_env.snapshot.RobotView.assignment` is None) and notes every
serve action given to one of them; after the step it drops those the env refused
(``infos[agent]["invalid_action"]``). At the end it reports, as extra metric columns
(:func:`diagnosis_columns`):

``serve_decisions``
    Serve actions the env accepted for free robots: the policy's allocation decisions.
``serve_share_0`` .. ``serve_share_{K-1}``
    The share of those decisions that chose each task slot (NaN when there was none). A
    policy that starves a slot shows a share near 0; one that plays every slot alike shows
    about 1/K each.
``max_coalition``
    The largest group any object had during the episode, finished or not (0 when no object
    was ever served). The env's ``mean_coalition`` is the mean over *finished* objects of
    each one's largest group.

Counting here, not in the world, keeps the env's metrics (and the golden hashes that cover
them) as they are.

>>> import baselines
>>> from baselines.rollout import run_episode
>>> m = run_episode("deadline", baselines.make("greedy_nearest"), seed=0,
...                 overrides={"world.ticks": 500}, diagnosis=True)
>>> round(sum(m[f"serve_share_{k}"] for k in range(3)), 6), m["serve_decisions"] > 0
(1.0, True)
"""

from __future__ import annotations

import math
import operator
from collections.abc import Mapping
from typing import Any

import numpy as np

from mrta_env.actions import slot_of

__all__ = [
    "DECISIONS_COLUMN",
    "MAX_COALITION_COLUMN",
    "SHARE_PREFIX",
    "DecisionCounter",
    "diagnosis_columns",
    "share_column",
]

DECISIONS_COLUMN = "serve_decisions"
MAX_COALITION_COLUMN = "max_coalition"
#: the share columns are this prefix and the slot
SHARE_PREFIX = "serve_share_"


def share_column(slot: int) -> str:
    """The column of the share of serve decisions that chose task ``slot``."""
    return f"{SHARE_PREFIX}{int(slot)}"


def diagnosis_columns(K: int) -> list[str]:
    """The columns :meth:`DecisionCounter.metrics` adds, with ``K`` task slots, in order."""
    return [DECISIONS_COLUMN, *(share_column(k) for k in range(K)), MAX_COALITION_COLUMN]


def _as_int(action: Any) -> int | None:
    try:
        return operator.index(action)
    except TypeError:
        a = np.asarray(action)
        if a.size == 1 and np.issubdtype(a.dtype, np.integer):
            return int(a.reshape(-1)[0])
    return None  # not an integer: the env raises on it


class DecisionCounter:
    """Counts the serve decisions of one episode per task slot (module docstring).

    Call :meth:`before_step` with the env and the actions about to be stepped, then
    :meth:`after_step` with the step's infos; :meth:`metrics` at the end."""

    def __init__(self, K: int):
        self.K = int(K)
        self.counts = np.zeros(self.K, dtype=np.int64)
        self._pending: list[tuple[str, int]] = []

    def before_step(self, env: Any, actions: Mapping[str, Any]) -> None:
        """Note the serve actions in ``actions`` given to robots that have no task now."""
        serves = []
        for agent, action in actions.items():
            a = _as_int(action)
            slot = slot_of(a, self.K) if a is not None else None
            if slot is not None:
                serves.append((agent, slot))
        self._pending = []
        if serves:  # the snapshot only when there is a serve to look at (most steps keep)
            raw = env.unwrapped
            robots, index = raw.snapshot().robots, raw.agent_index
            self._pending = [(a, k) for a, k in serves if robots[index[a]].assignment is None]

    def after_step(self, infos: Mapping[str, Mapping[str, Any]]) -> None:
        """Count the noted serves the env accepted (not flagged ``invalid_action``)."""
        for agent, slot in self._pending:
            if not infos.get(agent, {}).get("invalid_action", 0):
                self.counts[slot] += 1
        self._pending = []

    def metrics(self, env: Any) -> dict[str, float]:
        """The :func:`diagnosis_columns` of the episode so far."""
        total = int(self.counts.sum())
        out: dict[str, float] = {DECISIONS_COLUMN: float(total)}
        for k in range(self.K):
            out[share_column(k)] = float(self.counts[k] / total) if total else math.nan
        tasks = env.unwrapped.world.all_task_records()
        out[MAX_COALITION_COLUMN] = float(max((t.max_coalition for t in tasks), default=0))
        return out
