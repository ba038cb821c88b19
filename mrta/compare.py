"""Experiment sweeps: run an experiment's grid x policies x seeds, resumably, and summarise it.

``compare(experiment, out_dir)`` is what ``mrta compare EXPERIMENT`` runs. It expands
an :class:`~mrta.experiment.ExperimentConfig` into :class:`Episode` objects (every grid point x
every policy x every seed), runs them on a local process pool or as Ray tasks, and writes into
``out_dir``:

``results.csv``
    One row per finished episode. Columns, in this order: ``experiment``, ``policy``, one column
    per policy parameter (the union over the experiment's policies, in the order they are
    listed; every parameter of the row's policy is filled in, with its default from
    ``baselines.available()`` when the experiment does not set it, so a row says exactly what
    ran; parameters of other policies are empty), one column per grid key (its dotted name),
    ``seed``, then every metric of ``env.unwrapped.metrics()``. A parameter whose name is taken
    by another column (``random``'s ``seed``, say) is called ``policy.<name>``.

    Cells: numbers as Python's shortest round-trip ``repr`` (so a re-read value is bit-identical),
    booleans ``true``/``false``, lists and mappings (a team of robot groups, say) as compact JSON,
    ``None`` and NaN as an empty cell. Read it back with :func:`load_results`.

    The file is crash-safe: the header is written once, atomically (a temporary file linked into
    place), and each finished episode is appended as one complete line by a single ``os.write``
    on a descriptor opened with ``O_APPEND``, then ``fsync``-ed. A run killed at any moment, even
    by SIGKILL, loses at most the episodes in flight and never leaves a duplicate row; a torn last
    line (power loss, full disk) is detected and cut off by the next ``resume``.
``summary.md``
    Mean ± 95% confidence half-width (Student t over seeds) of the main metrics per grid point
    and policy (:func:`summarize`), written atomically.
``figures/*.png``
    The analogues of the papers' figures that the experiment's columns allow
    (:func:`mrta.figures.make_figures`).
``experiment.yaml``
    The experiment as run (with ``overrides`` folded into ``set``): ``mrta compare
    out_dir/experiment.yaml`` runs it again, and ``resume`` refuses to add episodes run under a
    different scenario or ``set``, which the row keys cannot show. A new run writes it before
    the header of ``results.csv``, so results never exist without it.

Resuming (``resume=True``) skips every episode whose key columns (policy, its parameters, the
grid values and the seed) already have a row, so an experiment can also be grown (more seeds,
more grid values) into the same folder. Without ``resume`` an existing, non-empty
``results.csv`` is an error and nothing is touched.

>>> from mrta.compare import compare
>>> df = compare("deadline_auction", "runs/deadline", workers=4)  # doctest: +SKIP
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import csv
import io
import json
import math
import multiprocessing
import os
import sys
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from mrta.experiment import ExperimentConfig, load_experiment
from mrta_env.config import ConfigError, load_scenario
from mrta_env.files import atomic_write_bytes

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "CompareError",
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
    "RESULTS_FILE",
    "SUMMARY_FILE",
    "FIGURES_DIR",
    "SETTINGS_FILE",
]

RESULTS_FILE = "results.csv"
SUMMARY_FILE = "summary.md"
FIGURES_DIR = "figures"
SETTINGS_FILE = "experiment.yaml"

#: the first two columns of results.csv, and the one between the grid keys and the metrics
_FIXED = ("experiment", "policy")
_SEED = "seed"

#: metrics shown by :func:`summarize`, by task kind (those undefined in every row are left out)
_MAIN_METRICS = {
    "transport": (
        "tasks_finished",
        "weight_delivered",
        "deadline_met_rate",
        "mean_time_to_finish",
        "interference_ratio",
        "distance_total",
    ),
    "visit": (
        "tasks_finished",
        "distance_total",
        "distance_mean",
        "distance_min",
        "distance_max",
        "iterations",
    ),
}
_PRIORITY_METRICS = tuple(f"mean_time_to_finish_p{p}" for p in range(1, 6))


class CompareError(RuntimeError):
    """The sweep was refused or stopped: existing results, a damaged results file, a failed
    episode, a missing backend. The message says what to do; nothing was half-written."""


# --------------------------------------------------------------------------- cells and keys


def _cell(value: Any) -> str:
    """The CSV text of a value (see the module docstring); equal values give equal text."""
    if isinstance(value, np.generic):
        value = value.item()
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        # a row is one physical line: a line break inside a value is written JSON-escaped
        return json.dumps(value) if ("\n" in value or "\r" in value) else value
    return json.dumps(_plain(value), sort_keys=True, separators=(",", ":"))


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "model_dump"):
        return _plain(value.model_dump(mode="json"))
    return value


def _key(
    policy: str, params: Iterable[tuple[str, str]], point: Iterable[tuple[str, str]], seed: str
) -> str:
    p = ", ".join(f"{k}={v}" for k, v in params)
    g = ", ".join(f"{k}={v}" for k, v in point)
    return f"{policy}({p}) | {g} | seed={seed}"


@dataclass(frozen=True)
class Episode:
    """One run: a grid point, a policy with all its parameters, and a seed.

    ``key`` is a stable string naming exactly the episode's key columns in ``results.csv``,
    e.g. ``"random(seed=0) | tasks.deadline=900 | seed=3"`` (every parameter of the policy, then
    every grid key, then the seed; an empty value is ``None``); two episodes are the same run
    iff their keys are equal.
    """

    policy: str
    params: tuple[tuple[str, Any], ...]
    """Every parameter of the policy (the experiment's values, else the defaults), in the
    policy's signature order."""
    point: tuple[tuple[str, Any], ...]
    """The grid point: dotted overrides applied after the experiment's ``set``."""
    seed: int
    key: str

    @property
    def param_dict(self) -> dict[str, Any]:
        return dict(self.params)

    @property
    def overrides(self) -> dict[str, Any]:
        return dict(self.point)

    def __hash__(self) -> int:
        return hash(self.key)


# --------------------------------------------------------------------------- the experiment


def _as_experiment(experiment: Any) -> ExperimentConfig:
    if isinstance(experiment, ExperimentConfig):
        return experiment
    return load_experiment(experiment)


def grid_columns(exp: ExperimentConfig) -> list[str]:
    """The dotted grid keys, in order (the union over the grid points)."""
    cols: list[str] = []
    for point in exp.grid_points():
        cols += [k for k in point if k not in cols]
    return cols


def _policy_params(exp: ExperimentConfig) -> list[tuple[str, dict[str, Any]]]:
    """``(name, every parameter with its value)`` per listed policy; unknown names or
    parameters raise :class:`ConfigError` naming ``policies.<i>``."""
    import baselines

    registry = baselines.available()
    out, errors = [], []
    for i, spec in enumerate(exp.policies):
        if spec.name not in registry:
            errors.append(
                (
                    f"policies.{i}.name",
                    spec.name,
                    f"unknown policy; available: {', '.join(registry)}",
                )
            )
            continue
        defaults = registry[spec.name]
        bad = [k for k in spec.params if k not in defaults]
        for k in bad:
            listed = ", ".join(f"{p}={v!r}" for p, v in defaults.items()) or "none"
            errors.append(
                (
                    f"policies.{i}.{k}",
                    spec.params[k],
                    f"{spec.name} has no such parameter; parameters: {listed}",
                )
            )
        if not bad:
            out.append((spec.name, {**defaults, **spec.params}))
    if errors:
        raise ConfigError(f"experiment '{exp.name}'", errors)
    return out


def param_columns(exp: ExperimentConfig, metric_names: Sequence[str] = ()) -> dict[str, str]:
    """``parameter name -> column name`` over the experiment's policies, in listed order;
    a name already used by another column becomes ``policy.<name>``."""
    taken = set(_FIXED) | {_SEED} | set(grid_columns(exp)) | set(metric_names)
    cols: dict[str, str] = {}
    for _, params in _policy_params(exp):
        for name in params:
            if name not in cols:
                cols[name] = f"policy.{name}" if name in taken else name
    return cols


def result_columns(exp: ExperimentConfig, metric_names: Sequence[str]) -> list[str]:
    """The header of ``results.csv`` for ``exp`` (see the module docstring)."""
    return [
        *_FIXED,
        *param_columns(exp, metric_names).values(),
        *grid_columns(exp),
        _SEED,
        *metric_names,
    ]


def episodes(exp: ExperimentConfig | str | Path | Mapping[str, Any]) -> list[Episode]:
    """Every episode of ``exp``: grid points (outer) x policies x seeds (inner).

    An experiment that lists the same run twice (a repeated seed or policy) raises
    :class:`ConfigError`.
    """
    exp = _as_experiment(exp)
    gcols = grid_columns(exp)
    specs = _policy_params(exp)
    out: list[Episode] = []
    seen: dict[str, int] = {}
    for point in exp.grid_points():
        pcells = [(k, _cell(point.get(k))) for k in gcols]
        for i, (name, params) in enumerate(specs):
            kcells = [(k, _cell(v)) for k, v in params.items()]
            for seed in exp.seeds:
                key = _key(name, kcells, pcells, _cell(int(seed)))
                if key in seen:
                    raise ConfigError(
                        f"experiment '{exp.name}'",
                        [
                            (
                                f"policies.{i}",
                                {"name": name, **params},
                                f"the run {key!r} is listed twice (a repeated policy or seed)",
                            )
                        ],
                    )
                seen[key] = len(out)
                out.append(
                    Episode(name, tuple(params.items()), tuple(point.items()), int(seed), key)
                )
    return out


def _row_key(
    row: Mapping[str, str],
    exp_params: Mapping[str, Sequence[str]],
    pcols: Mapping[str, str],
    gcols: Sequence[str],
) -> str | None:
    """The key of a results.csv row (None if its policy is not one of the experiment's)."""
    names = exp_params.get(row["policy"])
    if names is None:
        return None
    return _key(
        row["policy"],
        [(n, row[pcols[n]]) for n in names],
        [(k, row[k]) for k in gcols],
        row[_SEED],
    )


# --------------------------------------------------------------------------- one episode


def run_episode(
    scenario: str | Mapping[str, Any],
    overrides: Mapping[str, Any] | None,
    policy_name: str,
    params: Mapping[str, Any] | None,
    seed: int,
) -> dict[str, float]:
    """Run one whole episode and return ``env.unwrapped.metrics()`` (floats, NaN = undefined).

    A module-level function of plain arguments, so process pools and Ray can ship it:
    ``scenario`` is a preset name, a YAML path or a mapping; ``overrides`` dotted keys applied
    in order (the experiment's ``set``, then the grid point).
    """
    import baselines
    import mrta_env

    env = mrta_env.parallel_env(scenario, **dict(overrides or {}))
    try:
        policy = baselines.make(policy_name, **dict(params or {}))
        env.reset(seed=int(seed))
        policy.reset(env)
        while env.agents:
            env.step(policy.act(env))
        return {k: float(v) for k, v in env.unwrapped.metrics().items()}
    finally:
        env.close()


def _episode_overrides(base: Mapping[str, Any], point: Mapping[str, Any]) -> dict[str, Any]:
    """``set`` then the grid point, in that order (a grid key set in both: the grid's value, last)."""
    out = {k: v for k, v in base.items() if k not in point}
    out.update(point)
    return out


def _metric_names(exp: ExperimentConfig) -> list[str]:
    """The metric names of the experiment's env, from a world reset but not run."""
    import mrta_env

    point = exp.grid_points()[0]
    env = mrta_env.parallel_env(exp.scenario, **_episode_overrides(exp.set, point))
    try:
        env.reset(seed=int(exp.seeds[0]))
        return list(env.unwrapped.metrics())
    finally:
        env.close()


def _check_policies(exp: ExperimentConfig) -> None:
    """Build every policy once, so a bad value (or a missing model file) is refused up front."""
    import baselines

    errors = []
    for i, spec in enumerate(exp.policies):
        try:
            baselines.make(spec.name, **spec.params)
        except ValueError as exc:
            errors.append((f"policies.{i}", {"name": spec.name, **spec.params}, str(exc)))
    if errors:
        raise ConfigError(f"experiment '{exp.name}'", errors)


def _with_overrides(exp: ExperimentConfig, overrides: Mapping[str, Any] | None) -> ExperimentConfig:
    if not overrides:
        return exp
    swept = [k for k in overrides if k in exp.grid]
    if swept:
        warnings.warn(
            f"override(s) {', '.join(swept)} are swept by the experiment's grid; the grid's values win",
            stacklevel=3,
        )
    data = exp.model_dump(mode="json")
    data["set"] = {**data.get("set", {}), **{k: _plain(v) for k, v in overrides.items()}}
    return load_experiment(data)


# --------------------------------------------------------------------------- the results file


def _csv_line(fields: Sequence[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(fields)
    return buf.getvalue()


class _Appender:
    """Appends whole rows to results.csv: one ``os.write`` per row on an ``O_APPEND``
    descriptor, then ``fsync``; a short write is undone."""

    def __init__(self, path: Path):
        self.path = path
        self.fd = os.open(path, os.O_WRONLY | os.O_APPEND)

    def append(self, fields: Sequence[str]) -> None:
        data = _csv_line(fields).encode("utf-8")
        before = os.fstat(self.fd).st_size
        written = os.write(self.fd, data)
        if written != len(data):  # e.g. a full disk: leave no torn line behind
            os.ftruncate(self.fd, before)
            raise CompareError(
                f"could not append a row to {self.path} (wrote {written} of {len(data)} bytes)"
            )
        os.fsync(self.fd)

    def close(self) -> None:
        os.close(self.fd)


def _read_existing(path: Path, header: list[str]) -> list[list[str]]:
    """The data rows of an existing results.csv, after cutting a torn last line off the file."""
    with open(path, "rb+") as f:
        data = f.read()
        if data and not data.endswith(b"\n"):
            cut = data.rfind(b"\n") + 1
            if cut == 0:
                raise CompareError(
                    f"{path} has no complete header line; it was not written by `mrta compare`. "
                    "Move it away or choose another output folder."
                )
            warnings.warn(
                f"{path}: removed a torn last line ({len(data) - cut} bytes) left by an interrupted run",
                stacklevel=3,
            )
            f.truncate(cut)
            f.flush()
            os.fsync(f.fileno())
            data = data[:cut]
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise CompareError(
            f"{path} is not UTF-8 text; it was not written by `mrta compare`"
        ) from None
    lines = text.split("\n")[:-1]
    found = next(csv.reader([lines[0]]))
    if found != header:
        missing = [c for c in header if c not in found]
        extra = [c for c in found if c not in header]
        detail = "; ".join(
            s
            for s in (
                f"missing {', '.join(missing)}" if missing else "",
                f"unexpected {', '.join(extra)}" if extra else "",
                "same columns in another order" if not (missing or extra) else "",
            )
            if s
        )
        raise CompareError(
            f"{path} was written for other columns than this experiment's ({detail}); "
            "it holds another experiment's results. Choose another output folder."
        )
    rows = []
    for lineno, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = next(csv.reader([line]))
        if len(fields) != len(header):
            raise CompareError(
                f"{path}, line {lineno}: {len(fields)} fields where the header has {len(header)}; "
                "the file was edited or damaged. Repair or remove that line, then resume."
            )
        rows.append(fields)
    return rows


def _read_csv(source: Any) -> pd.DataFrame:
    import pandas as pd

    # only an empty cell is missing: 'none' (guerrero_oliver's interference) or 'NA' stay text
    return pd.read_csv(source, keep_default_na=False, na_values=[""], low_memory=False)


def load_results(path: str | Path) -> pd.DataFrame:
    """Read a ``results.csv`` (or the folder holding one) into a DataFrame.

    Numbers and ``true``/``false`` are parsed, empty cells are NaN, JSON cells (teams of robot
    groups) stay text (:func:`grid_value_label` shows them).
    """
    path = Path(path)
    if path.is_dir():
        path = path / RESULTS_FILE
    return _read_csv(path)


def _frame(header: list[str], rows: list[list[str]]) -> pd.DataFrame:
    text = _csv_line(header) + "".join(_csv_line(r) for r in rows)
    return _read_csv(io.StringIO(text))


def _settings_check(path: Path, exp: ExperimentConfig) -> None:
    """On resume: refuse results run under another scenario or ``set`` (invisible in the keys)."""
    import yaml

    if not path.exists():
        return
    try:
        old = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        warnings.warn(
            f"{path} is unreadable; cannot check the earlier run's settings", stacklevel=3
        )
        return
    now = {"scenario": exp.scenario, "set": json.loads(json.dumps(_plain(exp.set)))}
    then = {
        "scenario": old.get("scenario"),
        "set": json.loads(json.dumps(_plain(old.get("set") or {}))),
    }
    diffs = [f"{k}: {then[k]!r} then, {now[k]!r} now" for k in now if then[k] != now[k]]
    if diffs:
        raise CompareError(
            f"the results in {path.parent} were run with other settings ({'; '.join(diffs)}); "
            "resuming would mix them. Choose another output folder."
        )


def _write_settings(path: Path, exp: ExperimentConfig) -> None:
    import yaml

    text = (
        "# The experiment as `mrta compare` ran it (overrides folded into `set`).\n"
        + yaml.safe_dump(_plain(exp.model_dump(mode="json")), sort_keys=False, allow_unicode=True)
    )
    atomic_write_bytes(path, text.encode("utf-8"), durable=True)


# --------------------------------------------------------------------------- backends


OnResult = Callable[[Episode, dict[str, float]], None]


def _failed(ep: Episode, exc: BaseException) -> CompareError:
    return CompareError(
        f"episode {ep.key} failed: {type(exc).__name__}: {exc}. The finished episodes are saved; "
        "fix the cause and run again with resume to do the rest."
    )


def _run_local(
    exp: ExperimentConfig, todo: list[Episode], workers: int, on_result: OnResult
) -> None:
    if workers <= 1 or len(todo) <= 1:
        for ep in todo:
            try:
                metrics = run_episode(*_episode_args(exp, ep))
            except (KeyboardInterrupt, SystemExit):
                raise
            except Exception as exc:
                raise _failed(ep, exc) from exc
            on_result(ep, metrics)
        return
    # the platform's default start method (fork on Linux: workers start at once, and a script
    # calling compare needs no __main__ guard there; with spawn/forkserver it does, as usual)
    ctx = multiprocessing.get_context()
    with cf.ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx) as pool:
        futures = {pool.submit(run_episode, *_episode_args(exp, ep)): ep for ep in todo}
        try:
            for fut in cf.as_completed(futures):
                ep = futures[fut]
                exc = fut.exception()
                if exc is not None:
                    raise _failed(ep, exc) from exc
                on_result(ep, fut.result())
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise


def _episode_args(exp: ExperimentConfig, ep: Episode) -> tuple:
    """The arguments of :func:`run_episode` for ``ep``."""
    return (
        exp.scenario,
        _episode_overrides(exp.set, ep.overrides),
        ep.policy,
        ep.param_dict,
        ep.seed,
    )


def _run_ray(exp: ExperimentConfig, todo: list[Episode], workers: int, on_result: OnResult) -> None:
    try:
        import ray
    except ImportError as exc:
        raise CompareError(
            "backend 'ray' needs Ray, which is not installed: pip install 'mrta-env[ray]' "
            "(or use the local backend)"
        ) from exc
    started = False
    if not ray.is_initialized():
        address = os.environ.get("RAY_ADDRESS")
        if address:  # a cluster: every node needs mrta-env installed
            ray.init(address=address)
        else:
            ray.init(num_cpus=max(1, workers), include_dashboard=False)
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(run_episode)
        refs = {remote.remote(*_episode_args(exp, ep)): ep for ep in todo}
        pending = list(refs)
        try:
            while pending:
                ready, pending = ray.wait(pending, num_returns=1)
                for ref in ready:
                    ep = refs[ref]
                    try:
                        metrics = ray.get(ref)
                    except Exception as exc:
                        cause = getattr(exc, "cause", None) or exc
                        raise _failed(ep, cause) from exc
                    on_result(ep, metrics)
        except BaseException:
            for ref in pending:
                with contextlib.suppress(Exception):  # already finished or gone
                    ray.cancel(ref, force=True)
            raise
    finally:
        if started:  # a local Ray we started is shut down; a cluster is only disconnected
            ray.shutdown()


# --------------------------------------------------------------------------- compare


def _bar_class() -> type:
    from tqdm import tqdm

    class _Bar(tqdm):
        # no monitor thread: the process pool forks workers from this process
        monitor_interval = 0

    return _Bar


def compare(
    experiment: ExperimentConfig | str | Path | Mapping[str, Any],
    out_dir: str | Path,
    workers: int = 2,
    backend: str = "local",
    resume: bool = False,
    progress: bool = True,
    overrides: Mapping[str, Any] | None = None,
) -> pd.DataFrame:
    """Run every episode of ``experiment`` and write ``out_dir/results.csv``, ``summary.md``,
    ``figures/`` and ``experiment.yaml`` (module docstring). Return the experiment's rows,
    in episode order, as :func:`load_results` reads them.

    Parameters
    ----------
    experiment
        A shipped experiment name (``configs/experiments/``), a YAML path, a mapping or an
        :class:`ExperimentConfig`.
    out_dir
        The output folder (created if needed).
    workers
        Episodes run at once. ``local``: a process pool of that size (1 = in this process;
        where the start method is spawn or forkserver, a script calling this needs the usual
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

    Raises
    ------
    ConfigError
        A bad experiment, override or policy (before anything is written).
    CompareError
        Existing results without ``resume``, results of another experiment or settings, a
        damaged file, a failed episode (the finished ones are kept), or Ray missing.
    """
    if backend not in ("local", "ray"):
        raise ValueError(f"backend={backend!r}; allowed: local, ray")
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise ValueError(f"workers={workers!r}; must be a whole number >= 1")
    workers = int(workers)

    exp = _with_overrides(_as_experiment(experiment), overrides)
    eps = episodes(exp)
    _check_policies(exp)
    metric_names = _metric_names(exp)
    header = result_columns(exp, metric_names)
    pcols = param_columns(exp, metric_names)
    gcols = grid_columns(exp)
    exp_params = {name: list(params) for name, params in _policy_params(exp)}

    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise CompareError(f"{out} exists and is not a folder; choose another output folder")
    results = out / RESULTS_FILE
    settings = out / SETTINGS_FILE
    has_results = results.exists() and results.stat().st_size > 0
    if has_results and not resume:
        raise CompareError(
            f"{results} already holds results; pass resume (--resume) to add the missing episodes "
            "to it, or choose another output folder (--out). Nothing was changed."
        )

    done: dict[str, list[str]] = {}
    wanted = {e.key for e in eps}
    extra = 0
    if has_results:
        _settings_check(settings, exp)
        for row in _read_existing(results, header):
            key = _row_key(dict(zip(header, row, strict=True)), exp_params, pcols, gcols)
            if key is None or key not in wanted:
                extra += 1
            elif key in done:
                warnings.warn(
                    f"{results}: episode {key} appears twice; the first row is used", stacklevel=2
                )
            else:
                done[key] = row
        if extra:
            warnings.warn(
                f"{results}: {extra} row(s) belong to no episode of this experiment (kept in the file, "
                "left out of the summary)",
                stacklevel=2,
            )
        _write_settings(settings, exp)  # checked above: the same scenario and `set`
    else:
        out.mkdir(parents=True, exist_ok=True)
        # the settings before the header: results.csv never exists without the experiment.yaml
        # a resume checks it against (a kill in between leaves only the settings: a fresh start)
        _write_settings(settings, exp)
        try:
            # an empty results.csv (no header) is replaced; otherwise the file must not exist
            atomic_write_bytes(
                results,
                _csv_line(header).encode("utf-8"),
                exclusive=not results.exists(),
                durable=True,
            )
        except FileExistsError:
            raise CompareError(
                f"{results} appeared while starting (another run?); choose another output folder"
            ) from None

    todo = [e for e in eps if e.key not in done]
    metric_set = set(metric_names)
    appender = _Appender(results)
    bar = _bar_class()(
        total=len(eps), initial=len(eps) - len(todo), unit="episode", desc=exp.name,
        disable=not progress, file=sys.stderr, dynamic_ncols=True, smoothing=0.1,
    )  # fmt: skip

    def on_result(ep: Episode, metrics: dict[str, float]) -> None:
        if set(metrics) != metric_set:
            raise CompareError(
                f"episode {ep.key} returned metrics {sorted(metrics)}, not the header's {sorted(metric_set)}"
            )
        row = {"experiment": exp.name, "policy": ep.policy, _SEED: _cell(ep.seed)}
        row.update({pcols[k]: _cell(v) for k, v in ep.params})
        row.update({k: _cell(ep.overrides.get(k)) for k in gcols})
        row.update({k: _cell(float(v)) for k, v in metrics.items()})
        fields = [row.get(c, "") for c in header]
        appender.append(fields)
        done[ep.key] = fields
        bar.update(1)
        bar.set_postfix_str(f"{ep.policy} seed {ep.seed}", refresh=False)

    try:
        if todo:
            (_run_ray if backend == "ray" else _run_local)(exp, todo, workers, on_result)
    finally:
        bar.close()
        appender.close()

    df = _frame(header, [done[e.key] for e in eps])
    atomic_write_bytes(out / SUMMARY_FILE, summarize(df, exp).encode("utf-8"), durable=True)
    from mrta.figures import make_figures

    make_figures(df, exp, out / FIGURES_DIR)
    return df


# --------------------------------------------------------------------------- summaries


def ci95(values: Iterable[float]) -> tuple[float, float]:
    """Mean and 95% confidence half-width (Student t, n - 1 degrees of freedom) of the finite
    values; ``(nan, nan)`` without values, half-width NaN with one, 0 when all are equal."""
    from scipy import stats

    a = np.asarray([float(v) for v in values], dtype=float)
    a = a[np.isfinite(a)]
    if a.size == 0:
        return math.nan, math.nan
    mean = float(a.mean())
    if a.size == 1:
        return mean, math.nan
    sem = float(a.std(ddof=1)) / math.sqrt(a.size)
    return mean, float(stats.t.ppf(0.975, a.size - 1) * sem)


def _layout(
    df: pd.DataFrame, exp: ExperimentConfig | None
) -> tuple[list[str], list[str], list[str]]:
    """``(parameter, grid, metric)`` columns of a results frame, from its column order."""
    cols = list(df.columns)
    if _SEED not in cols or "policy" not in cols:
        raise ValueError("not a results frame: it needs 'policy' and 'seed' columns")
    s = cols.index(_SEED)
    gcols = [c for c in grid_columns(exp) if c in cols] if exp is not None else []
    start = cols.index("policy") + 1
    params = [c for c in cols[start:s] if c not in gcols]
    return params, gcols, cols[s + 1 :]


def _is_missing(v: Any) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))


def _fmt_value(v: Any) -> str:
    if _is_missing(v):
        return "null"
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return f"{float(v):g}"
    return str(v)


def policy_labels(df: pd.DataFrame, exp: ExperimentConfig | None = None) -> pd.Series:
    """A readable label per row: the policy name and the parameters that vary among the
    experiment's entries of that policy (``threshold_priority threshold=2, preemption=true``)."""
    import pandas as pd

    params, _, _ = _layout(df, exp)
    labels = pd.Series(df["policy"].astype(str).to_numpy(), index=df.index, dtype=object)
    for name, sub in df.groupby("policy", sort=False):
        varying = [c for c in params if sub[c].nunique(dropna=False) > 1]
        if not varying:
            continue
        for idx, row in sub.iterrows():
            labels[idx] = f"{name} " + ", ".join(f"{c}={_fmt_value(row[c])}" for c in varying)
    return labels


#: paper 2, Table 1: the teams' load capacities (configurations 1-4)
PAPER2_TEAMS: dict[tuple[int, ...], int] = {
    (3, 3, 3, 3, 3): 1,
    (1, 1, 1, 1, 11): 2,
    (1, 1, 3, 5, 5): 3,
    (1, 2, 3, 4, 5): 4,
}


def team_capacities(value: Any) -> list[int] | None:
    """The load capacities of a ``robots`` value (groups, or their JSON), expanded in order."""
    if isinstance(value, str):
        try:
            value = json.loads(value)
        except ValueError:
            return None
    if not isinstance(value, list) or not all(isinstance(g, dict) and "count" in g for g in value):
        return None
    return [int(g.get("load_capacity", 2)) for g in value for _ in range(int(g["count"]))]


def team_label(value: Any) -> str | None:
    """``"team 3 C=[1,1,3,5,5]"`` for paper 2's teams, ``"C=[...]"`` for others, else None."""
    caps = team_capacities(value)
    if caps is None:
        return None
    shown = "[" + ",".join(map(str, caps)) + "]"
    k = PAPER2_TEAMS.get(tuple(sorted(caps)))
    return f"team {k} C={shown}" if k else f"C={shown}"


def grid_value_label(key: str, value: Any) -> str:
    """How a grid value is shown in tables and legends (teams by their capacities)."""
    if key == "robots" or key.endswith(".robots"):
        label = team_label(value)
        if label:
            return label
    return _fmt_value(value)


def _scenario_kind(exp: ExperimentConfig) -> str:
    try:
        return load_scenario(exp.scenario, exp.set).tasks.kind
    except ConfigError:
        return "transport"


def main_metrics(df: pd.DataFrame, exp: ExperimentConfig | None) -> list[str]:
    """The metrics :func:`summarize` shows: the task kind's main ones defined somewhere in ``df``."""
    kind = _scenario_kind(exp) if exp is not None else "transport"
    return [m for m in _MAIN_METRICS[kind] if m in df.columns and df[m].notna().any()]


def _fmt_number(v: float, hw: float | None = None) -> str:
    if not math.isfinite(v):
        return "–" if math.isnan(v) else _fmt_value(v)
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
    _, gcols, _ = _layout(df, exp)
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
    exp = _as_experiment(exp) if exp is not None else None
    out = [f"# {exp.name if exp else 'results'}: summary", ""]
    if exp is not None:
        if exp.description:
            out += [" ".join(exp.description.split()), ""]
        out.append(
            f"Scenario `{exp.scenario}`"
            + (
                ", with " + ", ".join(f"`{k}={_cell(v)}`" for k, v in exp.set.items())
                if exp.set
                else ""
            )
            + "."
        )
    n_seeds = df[_SEED].nunique() if len(df) else 0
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
