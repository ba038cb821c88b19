"""Experiment sweeps: run an experiment's grid x policies x seeds, resumably, and summarise it.

``compare(experiment, out_dir)`` is what ``mrta compare EXPERIMENT`` runs. It expands an
experiment into episodes (every grid point x every policy x every seed; :mod:`mrta.grid`), runs
them on a local process pool or as Ray tasks (:mod:`mrta.backends`), and writes into
``out_dir``:

``results.csv``
    One row per finished episode (:mod:`mrta.results`). Columns, in this order:
    ``experiment``, ``policy``, one column per policy parameter (the union over the
    experiment's policies, in the order they are listed; every parameter of the row's policy
    is filled in, with its default from ``baselines.available()`` when the experiment does not
    set it, so a row says exactly what ran; parameters of other policies are empty),
    ``model_sha256`` (the hash of the files the row's policy read: its model or tuned file's
    SHA-256, :func:`mrta.provenance.model_digest`; empty when it read none), one
    column per grid key (its dotted name), ``seed``, then every metric of
    ``env.unwrapped.metrics()`` and the policy's decision counts (``serve_decisions``,
    ``serve_share_0`` .. ``serve_share_{K-1}``, ``max_coalition``:
    :mod:`baselines.diagnosis`). A parameter whose name is taken by another column
    (``random``'s ``seed``, say) is called ``policy.<name>``. Cells as :mod:`mrta.cells`
    writes them; read the file back with :func:`load_results`. Crash-safe: a run killed at any
    moment, even by SIGKILL, loses at most the episodes in flight and never leaves a duplicate
    row.
``tasks.csv``
    With ``records`` (``--records``): one row per task of every episode, keyed like
    results.csv, appended and resumed with it (:mod:`mrta.task_records`).
``summary.md``
    Mean ± 95% confidence half-width (Student t over seeds) of the main metrics per grid point
    and policy, each policy's paired differences seed by seed against the reference policy
    (the experiment's ``reference``, else the first listed) beside the unpaired half-width,
    and a diagnosis table (serve shares per slot, coalitions, objects finished, on time,
    missed, trapped ticks: :func:`mrta.summary.diagnosis_table`), written atomically.
``figures/*.png``
    The analogues of the papers' figures that the experiment's columns allow
    (:func:`mrta.figures.make_figures`).
``experiment.yaml``, ``inputs.json``
    The experiment as run, the resolved scenario and the hash of every input file by its role
    in the experiment (:mod:`mrta.provenance`), written before the header of ``results.csv``.

The run holds an exclusive lock on ``out_dir`` (:func:`mrta_env.files.folder_lock`): a second
run into the same folder is refused at once, and so is a folder with a symbolic link among its
entries or in ``figures/`` (:func:`mrta_env.files.refuse_links_inside`). Every episode's
scenario is the one resolved at the start (a file edited during the run does not leak into
it); a policy's model file is read by the worker that runs the episode, and one changed
during the run fails the episode after it (its row would not say which model it came from).

Resuming (``resume=True``) skips every episode whose key columns (policy, its parameters, the
grid values and the seed) already have a row, so an experiment can also be grown (more seeds,
more grid values, more policies) into the same folder. A resume is refused, before anything
is written and before any episode runs, when the folder's results are not this experiment's
(other columns, other experiment name, a symbolic link, a cell that is not a number where a
metric is) or were run under another scenario, ``set`` or resolved scenario, an input that
differs in any role (:mod:`mrta.provenance`) or a row whose ``model_sha256`` is not this run's,
or their records were deleted or edited, or an earlier version wrote them. Without ``resume``
an existing, non-empty ``results.csv`` is an error and nothing is touched. A ``results.csv``
written before the decision-count columns (:mod:`baselines.diagnosis`) existed, with every
other column this run's, is resumed in its own layout, with a warning: the new rows leave the
counts out too, and summary.md's diagnosis table shows no serve shares.

>>> from mrta.compare import compare
>>> df = compare("deadline_auction", "runs/deadline", workers=4)  # doctest: +SKIP
"""

from __future__ import annotations

import csv
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from baselines.diagnosis import (
    DECISIONS_COLUMN,
    MAX_COALITION_COLUMN,
    SHARE_PREFIX,
    diagnosis_columns,
)
from mrta.backends import BACKENDS, run_episode
from mrta.cells import plain
from mrta.errors import CompareError
from mrta.experiment import ExperimentConfig, load_experiment
from mrta.grid import (
    MODEL_COLUMN,
    SEED_COLUMN,
    Episode,
    Sweep,
    as_experiment,
    episodes,
    grid_columns,
    param_columns,
    result_columns,
)
from mrta.labels import grid_value_label, policy_labels
from mrta.provenance import check_resume, inputs_record, resolve_inputs, write_records
from mrta.results import (
    FIGURES_DIR,
    INPUTS_FILE,
    RESULTS_FILE,
    SETTINGS_FILE,
    SUMMARY_FILE,
    Appender,
    csv_line,
    cut_torn_line,
    frame,
    load_results,
    read_rows,
    refuse_link,
)
from mrta.summary import main_metrics, summarize
from mrta.task_records import with_task_records
from mrta.teams import PAPER2_TEAMS, team_capacities, team_label
from mrta_env.config import ScenarioConfig
from mrta_env.files import (
    atomic_write_bytes,
    check_output_path,
    folder_lock,
    refuse_links_inside,
    remove_temp_files,
)
from mrta_env.stats import ci95

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "CompareError",
    "OUTPUT_WRITERS",
    "Plan",
    "Episode",
    "episodes",
    "run_episode",
    "compare",
    "summarize",
    "ci95",
    "load_results",
    "result_columns",
    "param_columns",
    "grid_columns",
    "policy_labels",
    "grid_value_label",
    "main_metrics",
    "team_capacities",
    "team_label",
    "PAPER2_TEAMS",
    "RESULTS_FILE",
    "SUMMARY_FILE",
    "FIGURES_DIR",
    "SETTINGS_FILE",
    "INPUTS_FILE",
]


def _metric_names(scenario: ScenarioConfig, exp: ExperimentConfig) -> list[str]:
    """The metric names of the experiment's env, from a world reset but not run."""
    import mrta_env

    env = mrta_env.parallel_env(scenario, **exp.grid_points()[0])
    try:
        env.reset(seed=int(exp.seeds[0]))
        return list(env.unwrapped.metrics()) + diagnosis_columns(env.unwrapped.K)
    finally:
        env.close()


def _with_overrides(exp: ExperimentConfig, overrides: Mapping[str, Any] | None) -> ExperimentConfig:
    if not overrides:
        return exp
    swept = [k for k in overrides if k in exp.grid]
    if swept:
        warnings.warn(
            f"override(s) {', '.join(swept)} are swept by the experiment's grid; the grid's values win",
            stacklevel=4,
        )
    data = exp.model_dump(mode="json")
    data["set"] = {**data.get("set", {}), **{k: plain(v) for k, v in overrides.items()}}
    return load_experiment(data)


def compare(
    experiment: ExperimentConfig | str | Path | Mapping[str, Any],
    out_dir: str | Path,
    workers: int = 2,
    backend: str = "local",
    resume: bool = False,
    progress: bool = True,
    overrides: Mapping[str, Any] | None = None,
    records: bool = False,
) -> pd.DataFrame:
    """Run every episode of ``experiment`` and write ``out_dir/results.csv``, ``summary.md``,
    ``figures/``, ``experiment.yaml`` and ``inputs.json`` (module docstring). Return the
    experiment's rows, in episode order, as :func:`load_results` reads them.

    Parameters
    ----------
    experiment
        A shipped experiment name (``configs/experiments/``), a YAML path, a mapping or an
        :class:`ExperimentConfig`.
    out_dir
        The output folder (created if needed).
    workers
        Episodes run at once. ``local``: a process pool of that size (1 = in this process;
        workers are started with ``spawn``, so a script calling this needs the usual
        ``if __name__ == "__main__":`` guard); ``ray``: the CPUs of a local Ray started here
        (ignored on a cluster).
    backend
        ``"local"`` or ``"ray"``: Ray tasks on the cluster named by ``RAY_ADDRESS``, else on a
        local Ray started (and shut down) here; an already initialised Ray is used as it is.
    resume
        Keep the rows already in ``results.csv`` and run only the missing episodes. Without it
        an existing non-empty ``results.csv`` is an error.
    progress
        Show a tqdm bar (episodes done, rate, ETA) on stderr.
    overrides
        Dotted scenario overrides applied after the experiment's ``set`` (the grid still wins),
        e.g. ``{"world.ticks": 2000}`` for a quick pass.
    records
        Also write ``out_dir/tasks.csv``, one row per task of every episode
        (:mod:`mrta.task_records`), appended and resumed like results.csv.

    Raises
    ------
    ConfigError
        A bad experiment, override or policy (before anything is written).
    CompareError
        Existing results without ``resume``, results of another experiment, settings or inputs,
        a damaged file, a failed episode (the finished ones are kept), or Ray missing.
    mrta_env.files.OutputError
        The output folder cannot be written, is in use by another run, or filled up (the rows
        written so far are whole; resume continues).
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend={backend!r}; allowed: {', '.join(BACKENDS)}")
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise ValueError(f"workers={workers!r}; must be a whole number >= 1")

    plan = _plan(experiment, overrides)  # everything validated before anything is written
    out = check_output_path(out_dir, "output folder", kind="folder")
    with folder_lock(out):
        _prepare_folder(out)
        done = _open_results(out, plan, resume)
        _run_missing(plan, done, out, backend, int(workers), progress, records)
        df = frame(plan.sweep.header, [done[e.key] for e in plan.sweep.episodes])
        for write in OUTPUT_WRITERS:
            write(out, plan, df)
    return df


# --------------------------------------------------------------------------- the steps


@dataclass
class Plan:
    """A sweep worked out in full before anything is written: the experiment (overrides
    folded in), its table (:class:`~mrta.grid.Sweep`, with the env's metric columns), the
    resolved scenario and the record of its inputs (:mod:`mrta.provenance`)."""

    exp: ExperimentConfig
    sweep: Sweep
    scenario: dict[str, Any]
    record: dict[str, Any]
    policy_files: dict[str, dict[str, str | None]]
    """policy key -> ``{path: sha256}``: checked after every episode (a file changed during
    the run fails the episode rather than give a row another model's hash)."""


def _plan(
    experiment: ExperimentConfig | str | Path | Mapping[str, Any],
    overrides: Mapping[str, Any] | None,
) -> Plan:
    """Validate the experiment, its policies and every episode; resolve the scenario and
    record the inputs (each policy is built once here, so a bad value or a missing model file
    is refused up front)."""
    exp = _with_overrides(as_experiment(experiment), overrides)
    sweep = Sweep(exp)
    _ = sweep.episodes  # a run listed twice is refused before any policy is built
    inputs = resolve_inputs(sweep)
    sweep = sweep.with_metrics(_metric_names(inputs.scenario, exp))
    scenario = inputs.scenario.model_dump(mode="json")
    return Plan(exp, sweep, scenario, inputs_record(exp, inputs), inputs.policy_files)


def _prepare_folder(out: Path) -> None:
    """Refuse a folder with a symbolic link inside; remove the hidden temporary files a killed
    run left mid-write (the folder lock is held, so no writer is live)."""
    refuse_links_inside(out, (FIGURES_DIR,))  # a write would land in the link's target
    for folder in (out, out / FIGURES_DIR):
        remove_temp_files(folder)


def _open_results(out: Path, plan: Plan, resume: bool) -> dict[str, list[str]]:
    """Make ``results.csv`` ready for appending: a resume's rows checked (returned by episode
    key), or a fresh header. Every check comes before any write."""
    results = out / RESULTS_FILE
    refuse_link(results)
    has_results = results.exists() and results.stat().st_size > 0
    if has_results and not resume:
        raise CompareError(
            f"{results} already holds results; pass resume (--resume) to add the missing "
            "episodes to it, or choose another output folder (--out). Nothing was changed."
        )
    if has_results:
        return _resumed_rows(out, plan)
    # the records before the header: results.csv never exists without the records a resume
    # checks it against (a kill in between leaves only them: a fresh start)
    write_records(out, plan.exp, plan.record)
    try:
        # an empty results.csv (no header) is replaced; otherwise the file must not exist
        atomic_write_bytes(
            results,
            csv_line(plan.sweep.header).encode("utf-8"),
            exclusive=not results.exists(),
            durable=True,
        )
    except FileExistsError:
        raise CompareError(
            f"{results} appeared while starting; choose another output folder"
        ) from None
    return {}


def _resumed_rows(out: Path, plan: Plan) -> dict[str, list[str]]:
    """The rows of the earlier run that are episodes of this one, by key, once the folder's
    records and every row are known to be this experiment's (a file that is not stays
    untouched); then the torn last line is cut and the records are written back."""
    record = check_resume(out, plan.exp, plan.record)
    _older_layout(out, plan)
    results, sweep = out / RESULTS_FILE, plan.sweep
    existing = read_rows(results, sweep.header, plan.exp.name, numeric=sweep.metric_names)
    wanted = {e.key for e in sweep.episodes}
    done: dict[str, list[str]] = {}
    extra = 0
    for lineno, row in enumerate(existing.rows, start=2):
        cells = dict(zip(sweep.header, row, strict=True))
        key = sweep.row_key(cells)
        if key is None or key not in wanted:
            extra += 1
            continue
        model = record["models"][sweep.row_policy_key(cells)]
        if cells[MODEL_COLUMN] != model:
            raise CompareError(
                f"cannot resume in {out}: {results}, row {lineno}, was run with the model hash "
                f"{cells[MODEL_COLUMN] or 'none'} in {MODEL_COLUMN}, but this run's "
                f"{cells['policy']} reads files of hash {model or 'none'}; resuming would mix "
                "rows of two models. Nothing was changed; resume with the model the earlier "
                "rows came from, or choose another output folder (--out)."
            )
        if key in done:
            warnings.warn(
                f"{results}: episode {key} appears twice; the first row is used", stacklevel=4
            )
        else:
            done[key] = row
    if extra:
        warnings.warn(
            f"{results}: {extra} row(s) belong to no episode of this experiment (kept in the "
            "file, left out of the summary)",
            stacklevel=4,
        )
    if existing.torn_bytes:
        warnings.warn(
            f"{results}: removed a torn last line ({existing.torn_bytes} bytes) left by an "
            "interrupted run",
            stacklevel=4,
        )
        cut_torn_line(results, existing)
    write_records(out, plan.exp, record)
    return done


def _older_layout(out: Path, plan: Plan) -> None:
    """Resume a results.csv written before the decision-count columns in its own layout: when
    its header is this run's without them, ``plan.sweep`` drops them (with a warning)."""
    results = out / RESULTS_FILE
    with open(results, "rb") as f:
        first = f.readline().decode("utf-8", errors="replace").rstrip("\r\n")
    found = next(iter(csv.reader([first])), [])
    counts = [c for c in plan.sweep.metric_names if _is_count_column(c)]
    if not counts or found == plan.sweep.header:
        return
    if found == [c for c in plan.sweep.header if c not in counts]:
        warnings.warn(
            f"{results} predates the decision-count columns ({', '.join(counts)}); it is "
            "resumed without them, so summary.md shows no serve shares. Run into a new output "
            "folder (--out) to have them.",
            stacklevel=5,
        )
        plan.sweep = plan.sweep.with_metrics(
            [c for c in plan.sweep.metric_names if c not in counts]
        )


def _is_count_column(name: str) -> bool:
    return name in (DECISIONS_COLUMN, MAX_COALITION_COLUMN) or name.startswith(SHARE_PREFIX)


def _run_missing(
    plan: Plan,
    done: dict[str, list[str]],
    out: Path,
    backend: str,
    workers: int,
    progress: bool,
    records: bool = False,
) -> None:
    """Run the episodes without a row on ``backend``; append each row as it finishes (and
    add it to ``done``); with ``records``, each episode's task rows to ``tasks.csv`` first
    (:func:`mrta.task_records.with_task_records`)."""
    sweep = plan.sweep
    todo = [e for e in sweep.episodes if e.key not in done]
    models = plan.record["models"]
    nkey = sweep.header.index(SEED_COLUMN) + 1
    run = with_task_records(
        records, BACKENDS[backend], out, plan.exp, sweep.header, done,
        key_cells=lambda ep: sweep.row(ep, {}, models[ep.policy_key])[:nkey],
    )  # fmt: skip
    if not todo:
        return
    metric_set = set(sweep.metric_names)
    appender = Appender(out / RESULTS_FILE)

    def on_result(ep: Episode, metrics: dict[str, float]) -> None:
        # an older results.csv resumed without the decision counts (_older_layout)
        metrics = {k: v for k, v in metrics.items() if k in metric_set or not _is_count_column(k)}
        if set(metrics) != metric_set:
            raise CompareError(
                f"episode {ep.key} returned metrics {sorted(metrics)}, not the header's "
                f"{sorted(metric_set)}"
            )
        fields = sweep.row(ep, metrics, models[ep.policy_key])
        appender.append(fields)
        done[ep.key] = fields

    try:
        run(
            plan.scenario, todo, workers, on_result, progress=progress, desc=plan.exp.name,
            initial=len(sweep.episodes) - len(todo), files=plan.policy_files,
        )  # fmt: skip
    finally:
        appender.close()


def write_summary(out: Path, plan: Plan, df: pd.DataFrame) -> None:
    """``summary.md`` (:func:`mrta.summary.summarize`), atomically."""
    atomic_write_bytes(out / SUMMARY_FILE, summarize(df, plan.exp).encode("utf-8"), durable=True)


def write_figures(out: Path, plan: Plan, df: pd.DataFrame) -> None:
    """``figures/*.png`` (:func:`mrta.figures.make_figures`)."""
    from mrta.figures import make_figures

    make_figures(df, plan.exp, out / FIGURES_DIR)


#: what is written from the experiment's rows once every episode has one, in order: each
#: ``write(out, plan, df)``; a new output (another table, say) is one more function here
OUTPUT_WRITERS: list[Callable[[Path, Plan, pd.DataFrame], None]] = [write_summary, write_figures]
