"""The Markdown summary of a sweep: mean ± 95% CI of the main metrics per grid point and policy."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mrta.cells import cell
from mrta.experiment import ExperimentConfig
from mrta.grid import SEED_COLUMN, as_experiment
from mrta.labels import fmt_value, grid_value_label, policy_labels
from mrta.results import layout
from mrta_env import task_kinds
from mrta_env.config import ConfigError, load_scenario
from mrta_env.stats import ci95

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["MAIN_METRICS", "main_metrics", "summarize"]

#: metrics shown by :func:`summarize`, by task kind (those undefined in every row are left
#: out); each kind declares them in :mod:`mrta_env.task_kinds`
MAIN_METRICS = {name: kind.main_metrics for name, kind in task_kinds.KINDS.items()}
_PRIORITY_METRICS = tuple(f"mean_time_to_finish_p{p}" for p in range(1, 6))


def _scenario_kind(exp: ExperimentConfig) -> str:
    try:
        return load_scenario(exp.scenario, exp.set).tasks.kind
    except ConfigError:
        return task_kinds.DEFAULT


def main_metrics(df: pd.DataFrame, exp: ExperimentConfig | None) -> list[str]:
    """The metrics :func:`summarize` shows: the task kind's main ones defined somewhere in ``df``."""
    kind = task_kinds.get(_scenario_kind(exp) if exp is not None else task_kinds.DEFAULT)
    return [m for m in kind.main_metrics if m in df.columns and df[m].notna().any()]


def _fmt_number(v: float, hw: float | None = None) -> str:
    if not math.isfinite(v):
        return "–" if math.isnan(v) else fmt_value(v)
    mag = abs(v)
    digits = 0 if mag >= 100 else 2 if mag >= 1 else 3
    if hw is not None and math.isfinite(hw) and hw > 0:
        # enough decimals that the half-width shows two significant digits (at most 4)
        digits = min(4, max(digits, -math.floor(math.log10(hw)) + 1))
    s = f"{v:.{digits}f}"
    if hw is None:
        return s
    if not math.isfinite(hw):
        return f"{s} (n=1)"
    return f"{s} ± {hw:.{digits}f}"


def _md_escape(s: str) -> str:
    return s.replace("|", "\\|")


def _table(df: pd.DataFrame, exp: ExperimentConfig | None, metrics: Sequence[str]) -> list[str]:
    _, gcols, _ = layout(df, exp)
    labels = policy_labels(df, exp)
    frame = df.assign(_policy=labels)
    keys = [*gcols, "_policy"]
    head = [*gcols, "policy", "n", *metrics]
    lines = [
        "| " + " | ".join(_md_escape(h) for h in head) + " |",
        "|" + "|".join(["---"] * (len(gcols) + 2) + ["---:"] * len(metrics)) + "|",
    ]
    for combo, sub in frame.groupby(keys, sort=False, dropna=False):
        cells = [grid_value_label(k, v) for k, v in zip(gcols, combo[:-1], strict=True)]
        cells += [str(combo[-1]), str(len(sub))]
        for m in metrics:
            mean, hw = ci95(sub[m])
            cells.append(_fmt_number(mean, hw))
        lines.append("| " + " | ".join(_md_escape(c) for c in cells) + " |")
    return lines


def summarize(
    df: pd.DataFrame, exp: ExperimentConfig | str | Path | Mapping[str, Any] | None
) -> str:
    """A Markdown summary of a results frame: per grid point and policy, the mean ± 95% CI
    (Student t over the seeds) of the main metrics; a per-priority table of the mean time to
    finish when tasks of several priorities finished."""
    exp = as_experiment(exp) if exp is not None else None
    out = [f"# {exp.name if exp else 'results'}: summary", ""]
    if exp is not None:
        if exp.description:
            out += [" ".join(exp.description.split()), ""]
        out.append(
            f"Scenario `{exp.scenario}`"
            + (
                ", with " + ", ".join(f"`{k}={cell(v)}`" for k, v in exp.set.items())
                if exp.set
                else ""
            )
            + "."
        )
    n_seeds = df[SEED_COLUMN].nunique() if len(df) else 0
    out += [
        f"{len(df)} episodes ({n_seeds} seeds). Each cell: mean ± half-width of the 95% confidence "
        "interval (Student t, n - 1 degrees of freedom) over the episodes of that grid point and "
        "policy; n = episodes; – = undefined in every episode (e.g. no task with a deadline "
        "finished); (n=1) = a single defined value.",
        "",
    ]
    if not len(df):
        return "\n".join(out + ["No episodes finished.", ""])
    metrics = main_metrics(df, exp)
    out += _table(df, exp, metrics) + [""]
    prio = [m for m in _PRIORITY_METRICS if m in df.columns and df[m].notna().any()]
    if len(prio) >= 2:
        out += [
            "## Mean time to finish a task, by priority (ticks from first found; paper 2 Fig. 5-6)",
            "",
        ]
        out += _table(df, exp, prio) + [""]
    return "\n".join(out)
