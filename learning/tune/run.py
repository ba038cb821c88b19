"""``tune``: check everything, run the study, evaluate the best and the default parameters on
held-out seeds and write ``tuned.yaml`` (and ``model.yaml``) atomically."""

from __future__ import annotations

import contextlib
import datetime as _dt
import math
import sys
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from learning.episodes import EpisodeJob, run_episodes
from learning.studies import run_workers
from learning.tune.errors import TuneError
from learning.tune.objective import Objective, check_seeds, default_objective, reported
from learning.tune.spaces import MODEL_FILE, space
from learning.tune.study import (
    SAMPLER_SEED_MAX,
    Settings,
    load_study,
    optimize,
    prepare,
    pruner_of,
    show_progress,
    storage_url,
    work,
)
from learning.tune.study import finished as _finished
from mrta_env.seed_sets import seeds_of
from mrta_env.stats import ci95

__all__ = ["tune", "check_sampler_seed", "RESULT_FILE", "RESULT_FORMAT"]

RESULT_FILE = "tuned.yaml"
RESULT_FORMAT = "mrta-tuned/1"


def check_sampler_seed(sampler_seed: Any, workers: int = 1, flag: str = "sampler_seed") -> int:
    """Refuse a sampler seed that is not an integer in ``0 .. 2**32 - workers`` (worker i
    samples with ``sampler_seed + i``, a 32-bit seed of numpy's), naming ``flag``."""
    high = SAMPLER_SEED_MAX - (int(workers) - 1)
    allowed = f"allowed: an integer 0 .. {high}" + (
        f" (2**32 - 1 less {workers - 1}: worker i samples with the seed + i)"
        if workers > 1
        else ""
    )
    if isinstance(sampler_seed, bool) or not isinstance(sampler_seed, int | np.integer):
        raise TuneError(f"{flag} {sampler_seed!r}: not an integer; {allowed}")
    if not 0 <= int(sampler_seed) <= high:
        raise TuneError(f"{flag} {sampler_seed}: out of range; {allowed}")
    return int(sampler_seed)


def tune(
    policy: str = "guerrero_oliver",
    space_name: str | None = None,
    scenario: Any = "deadline",
    overrides: Mapping[str, Any] | None = None,
    train_seeds: Sequence[int] = tuple(seeds_of("tuning", 10)),
    heldout_seeds: Sequence[int] = tuple(seeds_of("selection", 10)),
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
    :param train_seeds: seeds the objective is measured on (default: the first 10 of the
        ``tuning`` set, :mod:`mrta_env.seed_sets`).
    :param heldout_seeds: seeds the best and the default parameters are evaluated on; disjoint
        from ``train_seeds`` (default: the first 10 of the ``selection`` set).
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
    check_sampler_seed(sampler_seed, workers)
    pruner_of(pruner)
    sp = space(policy, space_name, bins, fixed)
    overrides = dict(overrides or {})
    cfg = load_scenario(scenario, overrides)  # a bad scenario or override is refused here
    objective = objective or default_objective(scenario, overrides)
    out = Path(out)
    url = storage_url(storage if storage is not None else out / "study.db")
    st = Settings(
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
    st_study = prepare(st, sp)
    with tqdm(
        total=st.trials, initial=min(st.trials, _finished(st_study)), unit="trial",
        desc=f"tune {sp.key}", disable=not progress, file=sys.stderr,
    ) as bar:  # fmt: skip
        if workers == 1:
            optimize(st, 0, bar)
        else:  # every worker a process of the project's pool; this one shows the progress
            run_workers(
                work,
                [(st, w) for w in range(workers)],
                poll=lambda: show_progress(st_study, st, bar),
            )

    st_study = load_study(st)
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
            "values": {k: v if isinstance(v, bool | str) else float(v) for k, v in values.items()},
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
        shown = [reported(st.objective, r) for r in rows]
        for m in shown[0]:
            mean, half = ci95([r[m] for r in shown])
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
        assert sp.model is not None, f"space {sp.key} writes a model but names no builder"
        save_model(sp.model(values, source), model_path)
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
        "trials_finished": _finished(load_study(st)),
        "heldout_seeds": list(heldout),
        "heldout": {
            "tuned": summary(tuned_m),
            "default": summary(default_m),
            "difference": {"mean": diff_mean, "ci95": diff_half, "paired": True},
        },
        "command": command or "",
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
