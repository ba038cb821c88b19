"""The Markdown summary of a sweep: mean ± 95% CI of the main metrics per grid point and policy,
the paired differences, seed by seed, of every policy against a reference policy, and a
diagnosis table of what each policy decided (:func:`diagnosis_table`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from baselines.diagnosis import DECISIONS_COLUMN, MAX_COALITION_COLUMN, SHARE_PREFIX
from mrta.cells import cell
from mrta.experiment import ExperimentConfig
from mrta.grid import SEED_COLUMN, as_experiment
from mrta.labels import grid_value_label, policy_labels
from mrta.results import layout
from mrta_env import task_kinds
from mrta_env.config import ConfigError, load_scenario
from mrta_env.schema import PRIORITIES
from mrta_env.stats import ci95, decimals, diff_ci, fmt_ci, paired_diff_ci

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["DIAGNOSIS_METRICS", "diagnosis_table", "main_metrics", "reference_label", "summarize"]

_PRIORITY_METRICS = tuple(f"mean_time_to_finish_p{p}" for p in PRIORITIES)


#: the diagnosis table's columns after the serve shares: (column, heading, how episodes combine)
DIAGNOSIS_METRICS: tuple[tuple[str, str, str], ...] = (
    ("mean_coalition", "mean coalition", "mean"),
    (MAX_COALITION_COLUMN, "max coalition", "max"),
    ("tasks_finished", "finished", "mean"),
    ("on_time", "on time", "mean"),
    ("missed", "missed", "mean"),
    ("trapped_ticks", "trapped ticks", "mean"),
)


def _scenario_kind(exp: ExperimentConfig) -> str:
    try:
        return load_scenario(exp.scenario, exp.set).tasks.kind
    except ConfigError:
        return task_kinds.DEFAULT


def main_metrics(df: pd.DataFrame, exp: ExperimentConfig | None) -> list[str]:
    """The metrics :func:`summarize` shows: the task kind's main ones defined somewhere in ``df``."""
    kind = task_kinds.get(_scenario_kind(exp) if exp is not None else task_kinds.DEFAULT)
    return [m for m in kind.main_metrics if m in df.columns and df[m].notna().any()]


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
            cells.append(fmt_ci(*ci95(sub[m])))
        lines.append("| " + " | ".join(_md_escape(c) for c in cells) + " |")
    return lines


def _share_columns(df: pd.DataFrame) -> list[str]:
    found = [
        c for c in df.columns if c.startswith(SHARE_PREFIX) and c[len(SHARE_PREFIX) :].isdigit()
    ]
    return sorted(found, key=lambda c: int(c[len(SHARE_PREFIX) :]))


def _share_cell(value: float, floor: float) -> str:
    if value != value:  # NaN: no serve decision in any episode
        return "–"
    text = f"{value:.3f}"
    return f"**{text}** ⚠" if value < floor else text


def _mean_cell(value: float, digits: int = 1) -> str:
    return "–" if value != value else f"{value:.{digits}f}"


def diagnosis_table(
    df: pd.DataFrame, exp: ExperimentConfig | str | Path | Mapping[str, Any] | None = None
) -> str:
    """A Markdown table of what each policy decided, per grid point and policy: the mean per
    episode of its serve decisions to free robots, the mean over episodes of the share of
    them that chose each task slot (``serve_share_k``; an episode without one is left out),
    every share below 1/(2K) in bold with ⚠ (a starved slot), the mean of ``mean_coalition``
    and the largest ``max_coalition`` of any episode, and the means of objects finished, on
    time, missed and trapped ticks (:data:`DIAGNOSIS_METRICS`). Columns missing from ``df``
    (a results.csv from before the decision counts) are left out. Used by :func:`summarize`
    and for the docs (``diagnosis_table(load_results(folder), folder / "experiment.yaml")``)."""
    exp = as_experiment(exp) if exp is not None else None
    if not len(df):
        return "No episodes finished.\n"
    _, gcols, _ = layout(df, exp)
    shares = _share_columns(df)
    floor = 1.0 / (2 * len(shares)) if shares else 0.0
    rest = [(c, h, how) for c, h, how in DIAGNOSIS_METRICS if c in df.columns]
    counts = [DECISIONS_COLUMN] if DECISIONS_COLUMN in df.columns else []
    head = [*gcols, "policy", "n", *(["serve decisions"] if counts else [])]
    head += [f"share {c[len(SHARE_PREFIX) :]}" for c in shares] + [h for _, h, _ in rest]
    n_num = len(head) - len(gcols) - 2
    lines = [
        "| " + " | ".join(_md_escape(h) for h in head) + " |",
        "|" + "|".join(["---"] * (len(gcols) + 2) + ["---:"] * n_num) + "|",
    ]
    frame = df.assign(_policy=policy_labels(df, exp))
    for combo, sub in frame.groupby([*gcols, "_policy"], sort=False, dropna=False):
        cells = [grid_value_label(k, v) for k, v in zip(gcols, combo[:-1], strict=True)]
        cells += [str(combo[-1]), str(len(sub))]
        cells += [_mean_cell(float(sub[c].mean())) for c in counts]
        cells += [_share_cell(float(sub[c].mean()), floor) for c in shares]
        for c, _, how in rest:
            cells.append(
                _mean_cell(float(sub[c].max()), 0)
                if how == "max"
                else _mean_cell(float(sub[c].mean()))
            )
        lines.append("| " + " | ".join(_md_escape(c) for c in cells) + " |")
    return "\n".join(lines) + "\n"


def _diagnosis_section(df: pd.DataFrame, exp: ExperimentConfig | None) -> list[str]:
    shares = _share_columns(df)
    if shares:
        k = len(shares)
        about = (
            f"share k = the share of the serve decisions (a serve action the env accepted for a "
            f"robot with no task) that chose task slot k, averaged over the episodes; **bold** ⚠ "
            f"= below 1/(2K) = {1 / (2 * k):.3f} (K = {k}): a slot the policy starves. "
            "serve decisions = per episode."
        )
    else:
        about = (
            "No serve shares: these results were written before the decision counts "
            "(serve_share_k) existed; run into a new folder to have them."
        )
    return [
        "## Diagnosis",
        "",
        about + " Mean coalition = the mean over episodes of `mean_coalition` (each finished "
        "object's largest group, averaged); max coalition = the largest group on any object in "
        "any episode; finished, on time, missed, trapped ticks = means per episode. A policy "
        "that starves a slot or always forms the same group shows here.",
        "",
        diagnosis_table(df, exp),
    ]


def reference_label(df: pd.DataFrame, exp: ExperimentConfig | None) -> str | None:
    """The :func:`~mrta.labels.policy_labels` label of the experiment's reference policy
    (its ``reference`` key, else the first listed; without ``exp`` the first in ``df``), found
    among the rows of that policy's name in the order they appear (the episode order); None
    when it has no rows."""
    labels = policy_labels(df, exp)
    if exp is None:
        return next(iter(dict.fromkeys(labels)), None)
    i = exp.reference_index() or 0
    name = exp.policies[i].name
    before = sum(1 for p in exp.policies[:i] if p.name == name)
    found = list(dict.fromkeys(labels[df["policy"].astype(str) == name]))
    return found[before] if before < len(found) else None


def _paired_table(
    df: pd.DataFrame, exp: ExperimentConfig | None, metrics: Sequence[str], ref: str
) -> list[str]:
    _, gcols, _ = layout(df, exp)
    frame = df.assign(_policy=policy_labels(df, exp))
    head = [*gcols, "policy", "pairs", *metrics]
    lines = [
        "| " + " | ".join(_md_escape(h) for h in head) + " |",
        "|" + "|".join(["---"] * (len(gcols) + 2) + ["---:"] * len(metrics)) + "|",
    ]
    points = frame.groupby(gcols, sort=False, dropna=False) if gcols else [((), frame)]
    for combo, sub in points:
        combo = combo if isinstance(combo, tuple) else (combo,)
        base = sub[sub["_policy"] == ref].groupby(SEED_COLUMN)[list(metrics)].mean()
        for label, other in sub[sub["_policy"] != ref].groupby("_policy", sort=False):
            theirs = other.groupby(SEED_COLUMN)[list(metrics)].mean()
            seeds = base.index.intersection(theirs.index)
            cells = [grid_value_label(k, v) for k, v in zip(gcols, combo, strict=True)]
            cells += [str(label), str(len(seeds))]
            for m in metrics:
                a, b = base.loc[seeds, m].to_numpy(), theirs.loc[seeds, m].to_numpy()
                d, h, _ = paired_diff_ci(a, b)
                unpaired = diff_ci(a, b)[1]  # NaN with one pair: written "–"
                cells.append(
                    fmt_ci(d, h, signed=True) + f" [{fmt_ci(unpaired, digits=decimals(d, h))}]"
                )
            lines.append("| " + " | ".join(_md_escape(c) for c in cells) + " |")
    return lines


def summarize(
    df: pd.DataFrame, exp: ExperimentConfig | str | Path | Mapping[str, Any] | None
) -> str:
    """A Markdown summary of a results frame: per grid point and policy, the mean ± 95% CI
    (Student t over the seeds) of the main metrics; the paired differences against the
    reference policy; the diagnosis table (:func:`diagnosis_table`); a per-priority table of
    the mean time to finish when tasks of several priorities finished."""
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
    ref = reference_label(df, exp)
    if ref is not None and policy_labels(df, exp).nunique() > 1:
        out += [
            f"## Paired differences against `{_md_escape(ref)}`, seed by seed",
            "",
            "Each cell: the mean over the seeds both ran of (policy − reference) on the same "
            "seed, ± the half-width of the 95% confidence interval of those paired differences "
            "(Student t, n - 1 degrees of freedom); in brackets the half-width of the unpaired "
            "(Welch) interval of the same difference, which ignores the pairing. Pairing "
            "narrows the interval as far as two policies' episodes on one seed share their "
            "randomness. pairs = seeds both ran. The reference is the experiment's "
            "`reference` policy, else the first listed.",
            "",
        ]
        out += _paired_table(df, exp, metrics, ref) + [""]
    out += _diagnosis_section(df, exp)
    prio = [m for m in _PRIORITY_METRICS if m in df.columns and df[m].notna().any()]
    if len(prio) >= 2:
        out += [
            "## Mean time to finish a task, by priority (ticks from first found; paper 2 Fig. 5-6)",
            "",
        ]
        out += _table(df, exp, prio) + [""]
    return "\n".join(out)
