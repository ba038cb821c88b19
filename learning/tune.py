"""Black-box tuning of the scripted baselines' parameters (Optuna); ``mrta tune`` runs it.

Paper 1 (Guerrero & Oliver) says that "future learning algorithms only will need to tune α and
β". This module searches them — and the main parameters of the other scripted baselines, so
that learned policies are compared with *tuned* baselines, not defaults.

A :class:`SearchSpace` describes one policy and its parameter space: the :class:`Param` ranges
Optuna samples, the parameters held fixed, and how sampled values become the policy's
parameters (for ``guerrero_oliver`` they become an interference model file,
:class:`baselines.interference_model.InterferenceModel`, which the auction reads with
``model=FILE``). :data:`SPACES` lists them:

| policy               | space   | sampled                                                      |
|----------------------|---------|--------------------------------------------------------------|
| ``guerrero_oliver``  | ``bins`` (default) | α, β, γ of I(N) (paper 1, eq. 4) at ``bins`` distances over D1..D7, linear in between |
| ``guerrero_oliver``  | ``power`` | α(d) = a_α (d/250)^b_α, β(d) = a_β (d/250)^b_β, γ constant  |
| ``threshold_priority`` | ``main`` | TH (paper 2, eq. 1), aggregation wait                     |
| ``response_threshold`` | ``main`` | θ and the steepness n of T_θ(s) = sⁿ / (sⁿ + θⁿ)          |
| ``bertsekas``        | ``main`` | ε of the forward auction (log scale)                         |

Every space starts the study with its default parameters (``guerrero_oliver``: the model fitted
on this world, :data:`baselines.guerrero_oliver.DEFAULT_MODEL_PATH`), so the best trial is never
worse than the default on the training seeds.

**Objective** (:class:`Objective`): the mean over the *training* seeds of ``metric + 1e-4 ×
tiebreak``; on a scenario with deadlines ``deadline_met_rate`` with ``tasks_finished`` as
tie-break (maximised), without deadlines ``weight_delivered`` (maximised), on ``visit`` tasks
``distance_total`` (minimised). ``on_time`` (the number of tasks finished by their deadline)
is also accepted: ``deadline_met_rate`` counts finished tasks only, so parameters that leave
some objects unserved can raise it while meeting fewer deadlines. After each seed the running mean is reported to Optuna, so a
pruner (median by default) stops hopeless trials early.

**Storage**: any Optuna storage URL (``sqlite:///FILE``, a database server URL); a plain path
means an SQLite file. A study is created or loaded (``load_if_exists``), so a run killed at any
moment resumes with its finished trials kept, and several processes (``workers``) or machines
sharing a database URL work on one study. ``trials`` is the number of finished (complete or
pruned) trials the study should hold; a resumed run only adds the missing ones. Trial
heartbeats mark a trial whose process died as failed, and it is run again once. The study
records its settings (space, scenario, overrides, seeds, objective); loading it with other
settings is refused.

**Held-out seeds**: the best parameters, and the defaults for comparison, are evaluated on
held-out seeds that must be disjoint from the training seeds (:func:`check_seeds`).

Files written (atomically, :mod:`mrta_env.files`) into ``out``: ``tuned.yaml`` (the best
parameters as a policy spec, the study, train and held-out figures, the command, the versions)
and, for ``guerrero_oliver``, ``model.yaml`` (the tuned interference model:
``guerrero_oliver:interference=polynomial,model=OUT/model.yaml``).
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import math
import multiprocessing
import os
import sys
import tempfile
import threading
import time
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from learning.episodes import EpisodeJob, on_time, run_episode, run_episodes
from mrta_env.stats import ci95

__all__ = [
    "Param",
    "SearchSpace",
    "Objective",
    "SPACES",
    "space",
    "check_seeds",
    "storage_url",
    "default_objective",
    "tune",
    "TuneError",
    "coefficient_table",
    "RESULT_FILE",
    "MODEL_FILE",
]

RESULT_FILE = "tuned.yaml"
MODEL_FILE = "model.yaml"
RESULT_FORMAT = "mrta-tuned/1"
TIEBREAK_WEIGHT = 1e-4
#: seconds between trial heartbeats; a trial silent for 3 of them is stale (its process died)
HEARTBEAT = 10


class TuneError(ValueError):
    """A tuning run was refused (bad seeds, a study made with other settings, ...)."""


# --------------------------------------------------------------------------- spaces


@dataclass(frozen=True)
class Param:
    """One sampled parameter: a float (``log`` scale optional) or an integer in [low, high]."""

    name: str
    low: float
    high: float
    log: bool = False
    integer: bool = False

    def suggest(self, trial: Any) -> float | int:
        if self.integer:
            return trial.suggest_int(self.name, int(self.low), int(self.high), log=self.log)
        return trial.suggest_float(self.name, self.low, self.high, log=self.log)


@dataclass(frozen=True)
class SearchSpace:
    """A policy and the parameters to search (see the module docstring).

    ``build(values, folder)`` turns the sampled values into the policy's parameters (it may
    write files into ``folder``, e.g. a model file); ``initial`` are the values of the
    policy's defaults, enqueued as the study's first trial.
    """

    policy: str
    name: str
    params: tuple[Param, ...]
    build: Callable[[Mapping[str, float], Path], dict[str, Any]]
    initial: Callable[[], dict[str, float]]
    default_params: Mapping[str, Any] = field(default_factory=dict)
    """The policy parameters the tuned result is compared with on held-out seeds."""
    writes_model: bool = False

    @property
    def key(self) -> str:
        return f"{self.policy}:{self.name}"


def _bin_distances(bins: int) -> list[float]:
    from mrta_env.papers import PAPER1_DISTANCES

    if bins == 1:
        return [float(np.mean(PAPER1_DISTANCES))]
    return [float(d) for d in np.linspace(min(PAPER1_DISTANCES), max(PAPER1_DISTANCES), bins)]


def _default_table():
    from baselines.guerrero_oliver import DEFAULT_MODEL_PATH
    from baselines.interference_model import load_model

    return load_model(DEFAULT_MODEL_PATH).polynomial


#: ranges of α, β, γ (per 1000 ticks, paper 1 Table 1's unit); they hold the fitted model of
#: this world and the paper's Table 1
ALPHA_RANGE, BETA_RANGE, GAMMA_RANGE = (0.0, 3.0), (-10.0, 10.0), (-15.0, 15.0)
#: the reference distance of the power-law space (du)
D_REF = 250.0


def _polynomial_model(distances, alpha, beta, gamma, description: str, source: dict):
    from baselines.interference_model import CoefficientTable, InterferenceModel

    return InterferenceModel(
        description=description,
        polynomial=CoefficientTable(
            distances=[float(d) for d in distances],
            alpha=[float(a) for a in alpha],
            beta=[float(b) for b in beta],
            gamma=[float(g) for g in gamma],
        ),
        source=source,
    )


def _write_model(model, folder: Path) -> dict[str, Any]:
    from baselines.interference_model import save_model

    path = Path(folder) / MODEL_FILE
    save_model(model, path)
    return {"interference": "polynomial", "model": str(path)}


def bins_model(values: Mapping[str, float], bins: int, source: dict | None = None):
    """The interference model of the ``bins`` space: α_i, β_i, γ_i at :func:`_bin_distances`."""
    ds = _bin_distances(bins)
    a = [values[f"alpha_{i}"] for i in range(bins)]
    b = [values[f"beta_{i}"] for i in range(bins)]
    g = [values[f"gamma_{i}"] for i in range(bins)]
    return _polynomial_model(
        ds, a, b, g, f"tuned I(N) at {bins} distances (paper 1, eq. 4)", source or {}
    )


def power_model(values: Mapping[str, float], source: dict | None = None):
    """The ``power`` space's model, α(d) = a_α (d/250)^b_α, β(d) = a_β (d/250)^b_β, γ
    constant, tabulated at D1..D7 (linear in between)."""
    from mrta_env.papers import PAPER1_DISTANCES

    ds = np.asarray(PAPER1_DISTANCES, float)
    a = values["a_alpha"] * (ds / D_REF) ** values["b_alpha"]
    b = values["a_beta"] * (ds / D_REF) ** values["b_beta"]
    g = np.full_like(ds, values["gamma"])
    return _polynomial_model(
        ds, a, b, g, "tuned I(N) with alpha(d), beta(d) power laws (paper 1, eq. 4)", source or {}
    )


def _guerrero_bins(bins: int) -> SearchSpace:
    params = []
    for i in range(bins):
        params += [
            Param(f"alpha_{i}", *ALPHA_RANGE),
            Param(f"beta_{i}", *BETA_RANGE),
            Param(f"gamma_{i}", *GAMMA_RANGE),
        ]

    def initial() -> dict[str, float]:
        table = _default_table()
        out = {}
        for i, d in enumerate(_bin_distances(bins)):
            a, b, g = table.at(d)
            out[f"alpha_{i}"] = float(np.clip(a, *ALPHA_RANGE))
            out[f"beta_{i}"] = float(np.clip(b, *BETA_RANGE))
            out[f"gamma_{i}"] = float(np.clip(g, *GAMMA_RANGE))
        return out

    return SearchSpace(
        policy="guerrero_oliver",
        name="bins",
        params=tuple(params),
        build=lambda v, folder: _write_model(bins_model(v, bins), folder),
        initial=initial,
        default_params={"interference": "polynomial"},
        writes_model=True,
    )


def _power_fit(ds: np.ndarray, ys: np.ndarray) -> tuple[float, float]:
    """(a, b) of y = a (d / D_REF)^b through the end points (b = 0 if the signs differ)."""
    a = float(np.interp(D_REF, ds, ys))
    y0, y1 = float(ys[0]), float(ys[-1])
    b = math.log(y1 / y0) / math.log(ds[-1] / ds[0]) if y0 * y1 > 0 else 0.0
    return a, float(np.clip(b, -4.0, 1.0))


def _guerrero_power() -> SearchSpace:
    def initial() -> dict[str, float]:
        t = _default_table()
        ds = np.asarray(t.distances, float)
        aa, ba = _power_fit(ds, np.asarray(t.alpha))
        ab, bb = _power_fit(ds, np.asarray(t.beta))
        return {
            "a_alpha": float(np.clip(aa, *ALPHA_RANGE)),
            "b_alpha": ba,
            "a_beta": float(np.clip(ab, *BETA_RANGE)),
            "b_beta": bb,
            "gamma": float(np.clip(np.mean(t.gamma), *GAMMA_RANGE)),
        }

    return SearchSpace(
        policy="guerrero_oliver",
        name="power",
        params=(
            Param("a_alpha", *ALPHA_RANGE),
            Param("b_alpha", -4.0, 1.0),
            Param("a_beta", *BETA_RANGE),
            Param("b_beta", -4.0, 1.0),
            Param("gamma", *GAMMA_RANGE),
        ),
        build=lambda v, folder: _write_model(power_model(v), folder),
        initial=initial,
        default_params={"interference": "polynomial"},
        writes_model=True,
    )


def _plain_space(
    policy: str, params: tuple[Param, ...], fixed: Mapping[str, Any] | None = None
) -> SearchSpace:
    import baselines

    defaults = baselines.available()[policy]
    fixed = dict(fixed or {})

    def build(values: Mapping[str, float], folder: Path) -> dict[str, Any]:
        return {**fixed, **{k: v for k, v in values.items()}}

    def initial() -> dict[str, float]:
        out = {}
        for p in params:
            v = defaults[p.name]
            out[p.name] = float(np.clip(v, p.low, p.high)) if v is not None else p.low
            if p.integer:
                out[p.name] = int(out[p.name])
        return out

    return SearchSpace(policy, "main", params, build, initial, default_params=fixed)


def _spaces() -> dict[str, Callable[..., SearchSpace]]:
    return {
        "guerrero_oliver:bins": _guerrero_bins,
        "guerrero_oliver:power": lambda bins=None: _guerrero_power(),
        "threshold_priority:main": lambda bins=None: _plain_space(
            "threshold_priority",
            (
                Param("threshold", 0.25, 32.0, log=True),
                Param("aggregation_wait", 0, 2000, integer=True),
            ),
        ),
        "response_threshold:main": lambda bins=None: _plain_space(
            "response_threshold",
            (Param("threshold", 1.0, 5000.0, log=True), Param("steepness", 0.5, 8.0)),
        ),
        "bertsekas:main": lambda bins=None: _plain_space(
            "bertsekas", (Param("eps", 1e-4, 1.0, log=True),)
        ),
    }


#: the searchable spaces, ``policy:space``
SPACES: tuple[str, ...] = tuple(_spaces())


def space(
    policy: str, name: str | None = None, bins: int = 3, fixed: Mapping[str, Any] | None = None
) -> SearchSpace:
    """The :class:`SearchSpace` ``policy:name`` (``name`` None: the policy's first space);
    ``fixed`` are policy parameters held at the given values in every trial and in the
    default the result is compared with (e.g. ``{"deadline_mode": "remaining"}``)."""
    sp = _space(policy, name, bins)
    fixed = dict(fixed or {})
    if not fixed:
        return sp
    import baselines

    known = baselines.available()[sp.policy]
    searched = {p.name for p in sp.params}
    for k in fixed:
        if k not in known:
            raise TuneError(
                f"fixed parameter {k!r} is not a parameter of {sp.policy}; "
                f"allowed: {', '.join(sorted(known))}"
            )
        if k in searched or (sp.writes_model and k in ("model", "interference")):
            raise TuneError(f"fixed parameter {k!r} is what space {sp.key} searches")
    try:  # a value the policy refuses is refused here, before any episode runs
        baselines.make(sp.policy, **{**sp.default_params, **fixed})
    except (TypeError, ValueError) as exc:
        raise TuneError(f"fixed parameters {fixed}: {exc}") from None
    build = sp.build
    return replace(
        sp,
        build=lambda v, folder: {**build(v, folder), **fixed},
        default_params={**sp.default_params, **fixed},
    )


def _space(policy: str, name: str | None, bins: int) -> SearchSpace:
    table = _spaces()
    if name is None:
        name = next((k.split(":")[1] for k in table if k.split(":")[0] == policy), "")
    key = f"{policy}:{name}"
    if not any(k.startswith(f"{policy}:") for k in table):
        tunable = sorted({k.split(":")[0] for k in table})
        raise TuneError(f"policy {policy!r} has no search space; tunable: {', '.join(tunable)}")
    if key not in table:
        raise TuneError(f"no search space {key!r}; available: {', '.join(table)}")
    if not 1 <= int(bins) <= 7:
        raise TuneError(f"bins={bins}: must be 1..7")
    return table[key](int(bins)) if key == "guerrero_oliver:bins" else table[key]()


def coefficient_table(
    tuned: str | Path, distances: Sequence[float] | None = None
) -> list[dict[str, float]]:
    """α, β, γ of I(N) (paper 1, eq. 4, per 1000 ticks) at ``distances`` (default D1..D7) from
    a tuned model file (``OUT/model.yaml``), beside this world's fit (the shipped model) and
    paper 1's Table 1 (linear in between, as the auction reads them): one row per distance,
    keys ``d``, ``tuned_alpha`` ... ``paper_gamma``."""
    from baselines.guerrero_oliver import DEFAULT_MODEL_PATH
    from baselines.interference_model import PAPER_TABLE1, load_model
    from mrta_env.papers import PAPER1_DISTANCES

    models = {
        "tuned": load_model(tuned),
        "fitted": load_model(DEFAULT_MODEL_PATH),
        "paper": PAPER_TABLE1,
    }
    rows = []
    for d in distances if distances is not None else PAPER1_DISTANCES:
        row = {"d": float(d)}
        for label, m in models.items():
            a, b, g = m.polynomial.at(float(d))
            row.update({f"{label}_alpha": a, f"{label}_beta": b, f"{label}_gamma": g})
        rows.append(row)
    return rows


# --------------------------------------------------------------------------- objective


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
    """Deadline met (tie-break: objects finished) with deadlines; weight delivered without;
    total distance (minimised) on visit tasks."""
    from mrta_env.config import load_scenario

    cfg = load_scenario(scenario, dict(overrides or {}))
    if cfg.tasks.kind == "visit":
        return Objective("distance_total", minimize=True)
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
            "for tuning (e.g. --train-seeds 0-9 --heldout-seeds 100-109)"
        )
    return train, heldout


def storage_url(storage: str | Path) -> str:
    """An Optuna storage URL; a plain path (no ``://``) is an SQLite file."""
    s = str(storage)
    if "://" in s:
        return s
    Path(s).parent.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{Path(s).resolve()}"


def _open_storage(url: str):
    import optuna

    kwargs: dict[str, Any] = {}
    if url.startswith("sqlite"):
        kwargs["engine_kwargs"] = {"connect_args": {"timeout": 60}}
        path = url.split(":///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
    with warnings.catch_warnings():  # heartbeats are marked experimental in Optuna
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        return optuna.storages.RDBStorage(
            url,
            heartbeat_interval=HEARTBEAT,
            grace_period=3 * HEARTBEAT,
            heartbeat_stale_trial_callback=optuna.storages.RetryHeartbeatStaleTrialCallback(
                max_retry=1
            ),
            **kwargs,
        )


# --------------------------------------------------------------------------- the study


@dataclass(frozen=True)
class _Settings:
    """Everything a worker process needs (plain data: it is pickled to spawned workers)."""

    policy: str
    space: str
    bins: int
    scenario: Any
    overrides: tuple[tuple[str, Any], ...]
    train_seeds: tuple[int, ...]
    objective: Objective
    study: str
    storage: str
    trials: int
    pruner: str
    sampler_seed: int
    fixed: tuple[tuple[str, Any], ...] = ()

    def attrs(self) -> dict[str, Any]:
        """What must match when a study is loaded again."""
        fixed = {"fixed": {k: v for k, v in self.fixed}} if self.fixed else {}
        return {
            "space": f"{self.policy}:{self.space}",
            **fixed,
            "bins": self.bins if self.space == "bins" else None,
            "scenario": self.scenario if isinstance(self.scenario, str) else repr(self.scenario),
            "overrides": {k: v for k, v in self.overrides},
            "train_seeds": list(self.train_seeds),
            "objective": self.objective.describe(),
        }


def _pruner(name: str):
    import optuna

    if name == "median":
        return optuna.pruners.MedianPruner(n_startup_trials=4, n_warmup_steps=1)
    if name == "halving":
        return optuna.pruners.SuccessiveHalvingPruner()
    if name == "none":
        return optuna.pruners.NopPruner()
    raise TuneError(f"pruner={name!r}; allowed: median, halving, none")


def _load_study(st: _Settings, worker: int = 0):
    import optuna

    study = optuna.create_study(
        study_name=st.study,
        storage=_open_storage(st.storage),
        direction="minimize" if st.objective.minimize else "maximize",
        sampler=optuna.samplers.TPESampler(seed=st.sampler_seed + worker),
        pruner=_pruner(st.pruner),
        load_if_exists=True,
    )
    return study


_FINISHED = ("COMPLETE", "PRUNED")


def _finished(study) -> int:
    import optuna

    states = tuple(getattr(optuna.trial.TrialState, s) for s in _FINISHED)
    return len(study.get_trials(deepcopy=False, states=states))


def _evaluate_trial(st: _Settings, sp: SearchSpace, trial) -> float:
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
            trial.set_user_attr(f"seed_{seed}", _reported(st.objective, metrics))
            trial.report(total / (i + 1), step=i)
            if i + 1 < len(st.train_seeds) and trial.should_prune():
                raise optuna.TrialPruned()
    return total / len(st.train_seeds)


#: metrics always reported beside the objective's, where the scenario has them
_ALSO = ("deadline_met_rate", "tasks_finished", "on_time")


def _reported(obj: Objective, metrics: Mapping[str, float]) -> dict[str, float]:
    """The objective's metrics and :data:`_ALSO` (those ``metrics`` define)."""
    names = dict.fromkeys([m for m in (obj.metric, obj.tiebreak) if m] + list(_ALSO))
    out = {}
    for m in names:
        if m in metrics or (m in DERIVED and "lateness_le_-0.1" in metrics):
            out[m] = _metric(metrics, m)
    return out


def _optimize(st: _Settings, worker: int, bar: Any = None) -> None:
    """One worker: run trials until the study holds ``st.trials`` finished ones."""
    import optuna
    from optuna.study import MaxTrialsCallback

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sp = space(st.policy, st.space, st.bins, dict(st.fixed))
    study = _load_study(st, worker)
    remaining = st.trials - _finished(study)
    if remaining <= 0:
        return
    states = tuple(getattr(optuna.trial.TrialState, s) for s in _FINISHED)
    callbacks: list[Any] = [MaxTrialsCallback(st.trials, states=states)]
    if bar is not None:

        def progress(study, trial) -> None:
            bar.n = min(st.trials, _finished(study))
            bar.set_postfix_str(_best_text(study), refresh=False)
            bar.refresh()

        callbacks.append(progress)
    study.optimize(
        lambda trial: _evaluate_trial(st, sp, trial),
        n_trials=remaining,
        callbacks=callbacks,
        gc_after_trial=False,
    )


def _best_text(study) -> str:
    try:
        return f"best {study.best_value:.4f}"
    except ValueError:
        return ""


def _worker_main(st: _Settings, worker: int, parent: int) -> None:  # pragma: no cover - child
    """A worker process: it ends at once if its parent dies (its running trial is then
    marked stale by the heartbeat and retried), so no worker outlives the ``tune`` run."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()
    _optimize(st, worker)


def _prepare(st: _Settings, sp: SearchSpace):
    """Create or load the study; refuse other settings; enqueue the defaults in a new study."""
    study = _load_study(st)
    attrs = st.attrs()
    stored = study.user_attrs.get("settings")
    if stored is None:
        study.set_user_attr("settings", attrs)
        if not study.get_trials(deepcopy=False):
            study.enqueue_trial(sp.initial(), user_attrs={"initial": "policy defaults"})
    elif stored != attrs:
        diff = [
            f"{k}: stored {stored.get(k)!r}, given {attrs[k]!r}"
            for k in attrs
            if stored.get(k) != attrs[k]
        ]
        raise TuneError(
            f"study {st.study!r} in {st.storage} was made with other settings ({'; '.join(diff)}); "
            "use another --study name or the same settings"
        )
    return study


def tune(
    policy: str = "guerrero_oliver",
    space_name: str | None = None,
    scenario: Any = "deadline",
    overrides: Mapping[str, Any] | None = None,
    train_seeds: Sequence[int] = tuple(range(10)),
    heldout_seeds: Sequence[int] = tuple(range(100, 110)),
    trials: int = 50,
    storage: str | Path | None = None,
    study: str | None = None,
    out: str | Path = "runs/tune",
    workers: int = 1,
    pruner: str = "median",
    bins: int = 3,
    sampler_seed: int = 0,
    objective: Objective | None = None,
    progress: bool = True,
    command: str | None = None,
    fixed: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Tune ``policy`` (see the module docstring) and return the result written to
    ``out/tuned.yaml``.

    :param policy: a policy with a search space (:data:`SPACES`).
    :param space_name: the space (``bins``/``power`` for ``guerrero_oliver``; None: the first).
    :param scenario: preset name, YAML path or mapping the episodes run on.
    :param overrides: dotted scenario overrides (``{"tasks.deadline": 900}``).
    :param train_seeds: seeds the objective is measured on.
    :param heldout_seeds: seeds the best and the default parameters are evaluated on; disjoint
        from ``train_seeds``.
    :param trials: finished trials the study should hold (a resumed study adds the missing).
    :param storage: Optuna storage URL or SQLite path (default ``out/study.db``).
    :param study: study name (default ``POLICY-SPACE-SCENARIO``).
    :param out: folder of ``tuned.yaml`` (and ``model.yaml``).
    :param workers: processes working on the study at once (and on the held-out episodes).
    :param pruner: ``median``, ``halving`` or ``none``.
    :param bins: distances of the ``bins`` space.
    :param sampler_seed: seed of the TPE sampler (worker i uses ``sampler_seed + i``).
    :param objective: the objective (default :func:`default_objective` of the scenario).
    :param progress: show a progress bar (finished trials of the study, best value).
    :param command: the command line recorded in the result.
    :param fixed: policy parameters held fixed (not searched), in the trials and in the
        default compared with, e.g. ``{"deadline_mode": "remaining"}``.
    """
    import optuna
    from tqdm import tqdm

    from mrta_env.config import load_scenario

    train, heldout = check_seeds(train_seeds, heldout_seeds)
    if trials < 1:
        raise TuneError(f"trials={trials}: must be >= 1")
    if workers < 1:
        raise TuneError(f"workers={workers}: must be >= 1")
    _pruner(pruner)
    sp = space(policy, space_name, bins, fixed)
    overrides = dict(overrides or {})
    cfg = load_scenario(scenario, overrides)  # a bad scenario or override is refused here
    objective = objective or default_objective(scenario, overrides)
    out = Path(out)
    url = storage_url(storage if storage is not None else out / "study.db")
    st = _Settings(
        policy=sp.policy,
        space=sp.name,
        bins=int(bins),
        scenario=scenario if isinstance(scenario, str) else dict(scenario),
        overrides=tuple(overrides.items()),
        train_seeds=tuple(train),
        objective=objective,
        study=study or f"{sp.policy}-{sp.name}-{cfg.name}",
        storage=url,
        trials=int(trials),
        pruner=pruner,
        sampler_seed=int(sampler_seed),
        fixed=tuple(sorted(dict(fixed or {}).items())),
    )
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    st_study = _prepare(st, sp)

    procs = []
    ctx = multiprocessing.get_context("spawn")
    try:
        for w in range(1, workers):
            p = ctx.Process(target=_worker_main, args=(st, w, os.getpid()), daemon=True)
            p.start()
            procs.append(p)
        with tqdm(
            total=st.trials, initial=min(st.trials, _finished(st_study)), unit="trial",
            desc=f"tune {sp.key}", disable=not progress, file=sys.stderr,
        ) as bar:  # fmt: skip
            _optimize(st, 0, bar)
            for p in procs:
                p.join()
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
                p.join()
    failed = [p.exitcode for p in procs if p.exitcode not in (0, None)]
    if failed:
        raise TuneError(f"{len(failed)} tuning worker(s) failed (exit codes {failed})")

    st_study = _load_study(st)
    try:
        best = st_study.best_trial
    except ValueError:
        raise TuneError(f"study {st.study!r} has no complete trial") from None
    return _finish(st, sp, best, heldout, out, workers, command, progress)


def _finish(st, sp, best, heldout, out: Path, workers: int, command, progress) -> dict[str, Any]:
    """Evaluate the best and the default parameters on held-out seeds; write the results."""
    import yaml

    from mrta_env.files import atomic_write_text

    values = {p.name: best.params[p.name] for p in sp.params}
    source = {
        "tuned": {
            "study": st.study,
            "storage": st.storage,
            "trial": best.number,
            "train_seeds": list(st.train_seeds),
            "train_value": float(best.value),
            "objective": st.objective.describe(),
            "scenario": st.attrs()["scenario"],
            "overrides": st.attrs()["overrides"],
            "values": {k: float(v) for k, v in values.items()},
        }
    }
    with tempfile.TemporaryDirectory(prefix="mrta-tune-") as folder:
        tuned_params = sp.build(values, Path(folder))
        jobs = [
            EpisodeJob(st.scenario, dict(st.overrides), sp.policy, params, s)
            for params in (tuned_params, dict(sp.default_params))
            for s in heldout
        ]
        results = run_episodes(jobs, workers)
    n = len(heldout)
    tuned_m, default_m = results[:n], results[n:]

    def summary(rows: list[dict[str, float]]) -> dict[str, Any]:
        out_ = {}
        reported = [_reported(st.objective, r) for r in rows]
        for m in reported[0]:
            mean, half = ci95([r[m] for r in reported])
            out_[m] = {"mean": mean, "ci95": half}
        mean, half = ci95([st.objective.value(r) for r in rows])
        out_["objective"] = {"mean": mean, "ci95": half}
        return out_

    diff_mean, diff_half = ci95(
        [
            st.objective.value(a) - st.objective.value(b)
            for a, b in zip(tuned_m, default_m, strict=True)
        ]
    )
    out.mkdir(parents=True, exist_ok=True)
    policy_params = dict(tuned_params)
    if sp.writes_model:
        from baselines.interference_model import save_model

        model_path = out / MODEL_FILE
        model = (
            bins_model(values, st.bins, source)
            if sp.name == "bins"
            else power_model(values, source)
        )
        save_model(model, model_path)
        policy_params["model"] = str(model_path)
    spec = sp.policy + ":" + ",".join(f"{k}={v}" for k, v in policy_params.items())
    result = {
        "format": RESULT_FORMAT,
        "policy": sp.policy,
        "space": sp.name,
        "spec": spec,
        "params": {k: (float(v) if isinstance(v, float) else v) for k, v in policy_params.items()},
        "default_spec": sp.policy
        + (
            ":" + ",".join(f"{k}={v}" for k, v in sp.default_params.items())
            if sp.default_params
            else ""
        ),
        **source["tuned"],
        "trials_finished": _finished(_load_study(st)),
        "heldout_seeds": list(heldout),
        "heldout": {
            "tuned": summary(tuned_m),
            "default": summary(default_m),
            "difference": {"mean": diff_mean, "ci95": diff_half, "paired": True},
        },
        "command": command,
        "date": _dt.date.today().isoformat(),
        "versions": _versions(),
    }
    atomic_write_text(out / RESULT_FILE, yaml.safe_dump(_finite(result), sort_keys=False))
    return result


def _finite(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_finite(v) for v in x]
    return x


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {}
    for pkg in ("mrta-env", "optuna", "pymunk", "numpy"):
        with contextlib.suppress(PackageNotFoundError):
            out[pkg] = version(pkg)
    return out
