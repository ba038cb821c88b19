"""Calibrate the world's open physical parameters to paper 1's Table 1 (``mrta calibrate-world``).

Paper 1 fixes the robots' load capacity (C = 2) and speed (V = 3) but not their size, their
avoidance behaviour, the depot's or the objects' size, nor how close a robot must come to load
or unload. Those decide how much N robots serving one object get in each other's way. This
module searches them (Optuna, TPE) so that our §5.1 group delivery relative to N × one robot,
``delivered(N) / (N delivered(1))``, matches the same ratio computed from Table 1
(:func:`mrta_env.papers.table1_group_ratio`) for N = 2..8 at D1..D7.

The objective is computed from the very runner ``mrta fit-interference`` uses
(:func:`learning.interference.measure`), on the ``interference`` preset with the candidate
parameters as dotted overrides: the world is changed only through its physics and geometry,
never by a scripted slowdown.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from learning import studies
from learning.interference import measure
from mrta_env.papers import PAPER1_DISTANCES, table1_group_ratio

__all__ = [
    "SEARCH_SPACE",
    "CalibrationResult",
    "ratio_table",
    "gap_table",
    "objective",
    "calibrate_world",
]

#: The parameters searched, as (dotted scenario key, low, high). C and V stay the paper's.
SEARCH_SPACE: dict[str, tuple[float, float]] = {
    "robots.0.radius": (3.0, 12.0),
    "behaviour.avoid_robot_gain": (0.25, 6.0),
    "behaviour.avoid_robot_range": (1.2, 5.0),
    "behaviour.avoid_static_gain": (0.1, 3.0),
    "behaviour.avoid_static_range": (1.0, 15.0),
    "world.depot.radius": (2.0, 25.0),
    "tasks.size": (2.0, 8.0),
    "world.reach": (0.2, 3.0),
}

#: Points tried first: the shipped presets' values (the calibration of preset version 0), the
#: world before calibration, the best point of an earlier search and a small-depot, large-robot
#: variant.
STARTS: tuple[dict[str, float], ...] = (
    {
        "robots.0.radius": 8.0,
        "behaviour.avoid_robot_gain": 5.0,
        "behaviour.avoid_robot_range": 3.6,
        "behaviour.avoid_static_gain": 1.4,
        "behaviour.avoid_static_range": 10.1,
        "world.depot.radius": 18.7,
        "tasks.size": 5.5,
        "world.reach": 2.9,
    },
    {
        "robots.0.radius": 5.0,
        "behaviour.avoid_robot_gain": 2.0,
        "behaviour.avoid_robot_range": 3.0,
        "behaviour.avoid_static_gain": 1.0,
        "behaviour.avoid_static_range": 10.0,
        "world.depot.radius": 20.0,
        "tasks.size": 6.0,
        "world.reach": 2.0,
    },
    {
        "robots.0.radius": 6.24,
        "behaviour.avoid_robot_gain": 2.76,
        "behaviour.avoid_robot_range": 3.85,
        "behaviour.avoid_static_gain": 0.27,
        "behaviour.avoid_static_range": 10.33,
        "world.depot.radius": 17.42,
        "tasks.size": 3.26,
        "world.reach": 0.56,
    },
    {
        "robots.0.radius": 10.0,
        "behaviour.avoid_robot_gain": 4.0,
        "behaviour.avoid_robot_range": 3.0,
        "behaviour.avoid_static_gain": 1.0,
        "behaviour.avoid_static_range": 10.0,
        "world.depot.radius": 3.0,
        "tasks.size": 3.0,
        "world.reach": 0.5,
    },
)


def ratio_table(df: pd.DataFrame) -> pd.DataFrame:
    """``delivered(N) / (N delivered(1))`` from §5.1 measurements (rows N, columns distance):
    per seed against that seed's single robot, then the mean over seeds."""
    one = df[df["n"] == 1].set_index(["distance", "seed"])["capacity"]
    if one.empty:
        raise ValueError("the ratio to one robot needs measurements with n = 1")
    rows = df.join(one.rename("one"), on=["distance", "seed"])
    rows["ratio"] = rows["capacity"] / (rows["n"] * rows["one"])
    return rows.pivot_table(index="n", columns="distance", values="ratio", aggfunc="mean")


def gap_table(df: pd.DataFrame) -> pd.DataFrame:
    """Ours minus Table 1's ratio, for every measured N and paper distance."""
    ours = ratio_table(df)
    paper = pd.DataFrame(
        {d: [table1_group_ratio(int(n), d) for n in ours.index] for d in ours.columns},
        index=ours.index,
    )
    return ours - paper


def objective(df: pd.DataFrame, ns: Sequence[int] = tuple(range(2, 9))) -> float:
    """Root mean square of :func:`gap_table` over N in ``ns`` (N = 1 is 0 by construction)."""
    g = gap_table(df).loc[list(ns)]
    return float(np.sqrt(np.nanmean(g.to_numpy() ** 2)))


@dataclass
class CalibrationResult:
    """The best parameters found, their gap to Table 1 and the study's finished trials."""

    params: dict[str, float]
    rms_gap: float
    trials: int
    gap: pd.DataFrame

    def as_dict(self) -> dict[str, Any]:
        return {
            "params": self.params,
            "rms_gap": self.rms_gap,
            "trials": self.trials,
            "max_abs_gap": float(np.nanmax(np.abs(self.gap.loc[2:].to_numpy()))),
        }


def calibrate_world(
    trials: int = 60,
    seeds: Sequence[int] = (0,),
    ticks: int = 20000,
    workers: int = 2,
    storage: str | None = None,
    study_name: str = "calibrate-world",
    sampler_seed: int = 0,
    distances: Sequence[float] = PAPER1_DISTANCES,
    progress: bool = True,
) -> CalibrationResult:
    """Search :data:`SEARCH_SPACE` for the world closest to Table 1 (see the module docstring).

    ``storage`` (an Optuna URL such as ``sqlite:///calibrate.db``, or an SQLite file's path)
    makes the study resumable: trials already stored count towards ``trials``, and a study
    made with other settings (search space, seeds, ticks, distances) is refused; several
    processes may share it (:mod:`learning.studies`: exact trial counts, trials of dead
    processes failed and retried). Each trial runs N = 1..8 at every distance
    for every seed through :func:`learning.interference.measure`."""
    import optuna

    if trials < 1:
        raise ValueError(f"trials: expected >= 1, got {trials}")
    url = None if storage is None else studies.storage_url(storage, "storage")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = studies.load_study(
        study_name,
        url,
        minimize=True,
        sampler=optuna.samplers.TPESampler(seed=sampler_seed, n_startup_trials=10),
    )
    settings = {
        "search_space": {k: list(v) for k, v in SEARCH_SPACE.items()},
        "seeds": [int(s) for s in seeds],
        "ticks": int(ticks),
        "distances": [float(d) for d in distances],
    }
    where = f"study {study_name!r} in {storage}"
    if studies.check_settings(study, settings, where, hint="--study-name"):
        for start in STARTS:
            study.enqueue_trial(start)
    if url is not None:
        studies.fail_dead_trials(study)

    def world(overrides: dict[str, float]) -> pd.DataFrame:
        # §5.1 on the fit's own runner, N = 1..8 at every distance, with the candidate world
        return measure(
            ns=range(1, 9), distances=distances, seeds=seeds, ticks=ticks, workers=workers,
            progress=False, overrides=overrides,
        )  # fmt: skip

    def run(trial: optuna.Trial) -> float:
        return objective(
            world({k: trial.suggest_float(k, lo, hi) for k, (lo, hi) in SEARCH_SPACE.items()})
        )

    # a candidate the world refuses (e.g. robots too large for the arena) is a failed trial
    studies.optimize(
        study, run, trials, catch=(ValueError,), progress_bar=progress and sys.stderr.isatty()
    )
    best = study.best_trial
    params = {k: float(v) for k, v in best.params.items()}
    df = world(params)
    value = objective(df)
    if not math.isclose(value, best.value, rel_tol=1e-9):
        raise RuntimeError(f"the best trial does not reproduce: {value} != {best.value}")
    return CalibrationResult(
        params=params, rms_gap=value, trials=studies.finished(study), gap=gap_table(df)
    )


def markdown_table(df: pd.DataFrame) -> str:
    """Ours beside Table 1's, ``delivered(N) / (N delivered(1))`` per N (rows) and distance
    (columns) as ``ours / paper``, with the cells more than 0.05 apart in bold."""
    ours = ratio_table(df)
    dists = list(ours.columns)
    lines = [
        "| N | " + " | ".join(f"d = {d:g}" for d in dists) + " |",
        "|---|" + "---:|" * len(dists),
    ]
    for n in ours.index:
        if n < 2:
            continue
        cells = []
        for d in dists:
            o, p = float(ours.loc[n, d]), table1_group_ratio(int(n), d)
            text = f"{o:.3f} / {p:.3f}"
            cells.append(f"**{text}**" if abs(o - p) > 0.05 else text)
        lines.append(f"| {int(n)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
