"""The objective of ``mrta tune``: a metric (with a tie-break) averaged over the training
seeds, reported seed by seed so that a pruner can stop a hopeless trial; the seeds' checks."""

from __future__ import annotations

import math
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from learning.episodes import EpisodeJob, on_time, run_episode
from learning.tune.errors import TuneError

if TYPE_CHECKING:
    from learning.tune.spaces import SearchSpace

__all__ = [
    "Objective",
    "DERIVED",
    "TIEBREAK_WEIGHT",
    "default_objective",
    "check_seeds",
    "evaluate_trial",
    "reported",
]

TIEBREAK_WEIGHT = 1e-4


@dataclass(frozen=True)
class Objective:
    """``mean over seeds of (metric + 1e-4 × tiebreak)``, maximised unless ``minimize``."""

    metric: str
    tiebreak: str | None = None
    minimize: bool = False

    def value(self, metrics: Mapping[str, float]) -> float:
        m = _metric(metrics, self.metric)
        if math.isnan(m):  # nothing qualified (no task with a deadline finished): the worst
            m = math.inf if self.minimize else 0.0
        t = _metric(metrics, self.tiebreak) if self.tiebreak else 0.0
        t = 0.0 if math.isnan(t) else t
        return m + (-1.0 if self.minimize else 1.0) * TIEBREAK_WEIGHT * t

    def describe(self) -> str:
        tb = f" + {TIEBREAK_WEIGHT:g} x {self.tiebreak}" if self.tiebreak else ""
        return f"{'minimize' if self.minimize else 'maximize'} {self.metric}{tb}"


#: objective names computed from the metrics rather than read from them
DERIVED = {"on_time": "tasks finished by their deadline (the lateness bins at or below 0)"}


def _metric(metrics: Mapping[str, float], name: str) -> float:
    return on_time(metrics) if name == "on_time" else float(metrics[name])


def default_objective(scenario: Any, overrides: Mapping[str, Any] | None = None) -> Objective:
    """The task kind's ``minimized_metric`` where it has one (visit: total distance); otherwise
    deadline met (tie-break: objects finished) with deadlines, weight delivered without."""
    from mrta_env import task_kinds
    from mrta_env.config import load_scenario

    cfg = load_scenario(scenario, dict(overrides or {}))
    minimized = task_kinds.get(cfg.tasks.kind).minimized_metric
    if minimized is not None:
        return Objective(minimized, minimize=True)
    if cfg.tasks.deadline is not None:
        return Objective("deadline_met_rate", tiebreak="tasks_finished")
    return Objective("weight_delivered")


def check_seeds(train: Sequence[int], heldout: Sequence[int]) -> tuple[list[int], list[int]]:
    """Refuse empty, repeated or overlapping seed lists (held-out seeds are never trained on)."""
    train, heldout = [int(s) for s in train], [int(s) for s in heldout]
    for name, seeds in (("train seeds", train), ("held-out seeds", heldout)):
        if not seeds:
            raise TuneError(f"{name}: empty; give at least one seed")
        dup = sorted({s for s in seeds if seeds.count(s) > 1})
        if dup:
            raise TuneError(f"{name}: {dup} listed more than once")
    both = sorted(set(train) & set(heldout))
    if both:
        raise TuneError(
            f"train seeds and held-out seeds overlap: {both}; held-out seeds must never be used "
            "for tuning (e.g. --train-seeds tuning:0-9 --heldout-seeds selection:0-9)"
        )
    return train, heldout


def evaluate_trial(st: Any, sp: SearchSpace, trial: Any) -> float:
    """One trial: the sampled values of ``sp`` played on every training seed of ``st`` (the
    study's :class:`~learning.tune.study.Settings`); the running mean reported after each
    seed (a pruner may stop the trial there)."""
    import optuna

    values = {p.name: p.suggest(trial) for p in sp.params}
    total = 0.0
    with tempfile.TemporaryDirectory(prefix="mrta-tune-") as folder:
        params = sp.build(values, Path(folder))
        for i, seed in enumerate(st.train_seeds):
            metrics = run_episode(
                EpisodeJob(st.scenario, dict(st.overrides), sp.policy, params, seed)
            )
            total += st.objective.value(metrics)
            trial.set_user_attr(f"seed_{seed}", reported(st.objective, metrics))
            trial.report(total / (i + 1), step=i)
            if i + 1 < len(st.train_seeds) and trial.should_prune():
                raise optuna.TrialPruned()
    return total / len(st.train_seeds)


#: metrics always reported beside the objective's, where the scenario has them
_ALSO = ("deadline_met_rate", "tasks_finished", "on_time")


def reported(obj: Objective, metrics: Mapping[str, float]) -> dict[str, float]:
    """The objective's metrics and :data:`_ALSO` (those ``metrics`` define)."""
    names = dict.fromkeys([m for m in (obj.metric, obj.tiebreak) if m] + list(_ALSO))
    out = {}
    for m in names:
        if m in metrics or (m in DERIVED and "lateness_le_-0.1" in metrics):
            out[m] = _metric(metrics, m)
    return out
