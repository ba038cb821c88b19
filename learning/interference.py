"""Fit the interference model of paper 1 (Guerrero & Oliver, *Physical interference impact in
MRTA auction methods*) §5 from this world; ``mrta fit-interference`` runs it.

Paper 1 measures how much weight N identical robots (C = 2, V = 3) deliver in 40000 ticks when
they all serve one object that keeps reappearing at the same distance d from the depot
(D1..D7 = 138 ... 399), and models the gap to the no-interference prediction of eq. 2 in two
ways. This module repeats that experiment on the ``interference`` preset and writes a model
file (:class:`baselines.interference_model.InterferenceModel`) the ``guerrero_oliver`` auction
reads.

Pipeline (one entry point, :func:`fit_interference`, behind ``mrta fit-interference``):

1. :func:`measure` — one episode per (N, d, seed), every robot always serving the one object,
   run in a process pool. Each row holds the delivered weight, the measured group capacity
   ``delivered / ticks`` and eq. 2's prediction ``Σ workCapacity_i = N C V / (2 (C V + d))``;
   the interference is ``I = prediction − measured`` (eq. 3), per tick and per 1000 ticks.
2. :func:`fit` — per distance, on the seed means:

   * **polynomial** (eq. 3-4, the Table 1 analogue): ordinary least squares of
     ``1000 I(N) = α N² + β N + γ`` over every measured N (N = 1 included, as in the paper,
     whose γ < 0 only makes sense with N = 1 in the fit);
   * **exponential** (eq. 7): ``groupCapacity = Σ wc (1 − e^{p(N)})``, ``p = α N² + β N + γ``,
     for N > 1 only. The direct linearisation ``p(N) = log(1 − measured / Σ wc)`` is undefined
     wherever robots beat eq. 2 (ratio ≥ 1 — in this world a robot's real path is shorter than
     the centre-to-centre distance d, so small groups do) and it weights the points badly
     (a ratio near 1 becomes a huge negative log). So p is fitted with
     :func:`scipy.optimize.least_squares` on the **relative error of the capacity itself**,
     ``(Σ wc (1 − e^{p(N)}) − measured) / measured``, started from the log-linear fit on the
     points where it is defined; the better of the two (smaller max relative error) is kept and
     its method recorded. The max relative error is reported (paper 1: < 5.3 %).
   * **distance model** (the paper's "under study"): α(d), β(d) (and γ(d)) fitted by a power
     law ``a d^b``, an exponential decay ``a e^{b d}`` and a straight line ``a + b d``; the one
     with the smallest RMSE is marked ``best``. It is stored in the model's ``source`` under
     ``distance_model`` (the schema forbids unknown top-level keys) and evaluated by
     :func:`distance_model_coefficients`.
3. :func:`fit_interference` — measure, fit, write the model (atomically, with the scenario,
   seeds, ticks, the reproducing command and the date in ``source``), and optionally the
   measurements CSV and the Fig. 2-4 analogues, all-or-nothing: if any write fails, nothing
   new is left on disk (files are staged to temporary names and renamed at the end).

Columns of :func:`measure` (:data:`COLUMNS`):

| column              | meaning                                                              |
|---------------------|----------------------------------------------------------------------|
| ``n``               | robots, all serving the one object                                   |
| ``distance``        | object-depot distance d (centre to centre, du)                       |
| ``seed``            | episode seed                                                         |
| ``ticks``           | episode length                                                       |
| ``delivered``       | weight delivered to the depot in the episode                         |
| ``capacity``        | measured group capacity, ``delivered / ticks`` (weight per tick)     |
| ``predicted``       | eq. 2, ``Σ_i C_i V_i / (2 (C_i V_i + d))`` (weight per tick)          |
| ``predicted_delivered`` | ``predicted × ticks``                                            |
| ``interference``    | ``predicted − capacity`` (per tick, eq. 3)                           |
| ``interference_1000`` | ``1000 × interference`` (per 1000 ticks, Table 1's unit)           |
| ``ratio``           | ``capacity / predicted``                                             |
| ``tasks_finished``, ``contacts``, ``blocked_fraction`` | from ``env.unwrapped.metrics()``  |
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import math
import os
import sys
import tempfile
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from baselines.interference_model import (
    PAPER_TABLE1,
    CoefficientTable,
    InterferenceModel,
    save_model,
)
from mrta_env.files import atomic_write, usual_mode
from mrta_env.geometry import driven_distance
from mrta_env.papers import work_capacity

__all__ = [
    "COLUMNS",
    "DEFAULT_DISTANCES",
    "DEFAULT_NS",
    "DEFAULT_SEEDS",
    "DEFAULT_TICKS",
    "command_line",
    "distance_model_coefficients",
    "fit",
    "fit_distance_model",
    "fit_exponential",
    "fit_interference",
    "fit_polynomial",
    "diagnose_contacts",
    "markdown_report",
    "measurements_frame",
    "NO_CONTACT_OVERRIDES",
    "write_decomposition_figure",
    "measure",
    "parse_int_list",
    "run_one",
    "work_capacity",
    "write_figures",
]

DEFAULT_NS: tuple[int, ...] = tuple(range(1, 9))
DEFAULT_DISTANCES: tuple[float, ...] = (138, 184, 247, 282, 329, 359, 399)
DEFAULT_SEEDS: tuple[int, ...] = (0, 1, 2)
DEFAULT_TICKS = 40000
DEFAULT_OUT = "configs/models/interference_default.yaml"

COLUMNS = [
    "n",
    "distance",
    "seed",
    "ticks",
    "delivered",
    "capacity",
    "predicted",
    "predicted_delivered",
    "interference",
    "interference_1000",
    "ratio",
    "tasks_finished",
    "contacts",
    "blocked_fraction",
]


# --------------------------------------------------------------------------- measurement


def run_one(
    n: int,
    distance: float,
    seed: int,
    ticks: int,
    scenario: str = "interference",
    overrides: dict[str, Any] | None = None,
) -> dict:
    """One episode: ``n`` robots all serving the one object at ``distance``; one result row.

    ``overrides`` are extra dotted scenario keys (e.g. ``{"world.collisions": False}``); the
    grid keys ``robots.0.count``, ``tasks.spawn.distance`` and ``world.ticks`` are set from the
    arguments. A module-level function of plain arguments, so it runs in any worker process
    (nothing is shared; the episode is fixed by ``seed`` alone)."""
    import mrta_env

    keys = {
        **(overrides or {}),
        "robots.0.count": int(n),
        "tasks.spawn.distance": float(distance),
        "world.ticks": int(ticks),
    }
    env = mrta_env.parallel_env(scenario, **keys)
    try:
        cfg = env.unwrapped.config
        if cfg.tasks.count != 1:
            raise ValueError(
                f"scenario {scenario!r}: the interference experiment needs tasks.count = 1, "
                f"got {cfg.tasks.count}"
            )

        def driven(radius: float) -> float:
            w = cfg.world
            return driven_distance(float(distance), w.depot.radius, cfg.tasks.size, radius, w.reach)

        env.reset(seed=int(seed))
        serve = {a: 1 for a in env.agents}  # action 1 = serve task slot 0, the one object
        while env.agents:
            env.step(serve)
        m = env.unwrapped.metrics()
        predicted = sum(
            g.count * work_capacity(g.load_capacity, g.speed, driven(g.radius)) for g in cfg.robots
        )
    finally:
        env.close()
    delivered = float(m["weight_delivered"])
    capacity = delivered / ticks
    return {
        "n": int(n),
        "distance": float(distance),
        "seed": int(seed),
        "ticks": int(ticks),
        "delivered": delivered,
        "capacity": capacity,
        "predicted": predicted,
        "predicted_delivered": predicted * ticks,
        "interference": predicted - capacity,
        "interference_1000": 1000.0 * (predicted - capacity),
        "ratio": capacity / predicted,
        "tasks_finished": float(m["tasks_finished"]),
        "contacts": float(m["contacts"]),
        "blocked_fraction": float(m["blocked_fraction"]),
    }


def _check_grid(ns: Iterable[int], distances: Iterable[float], seeds: Iterable[int], ticks: int):
    ns = sorted({int(n) for n in ns})
    distances = sorted({float(d) for d in distances})
    seeds = sorted({int(s) for s in seeds})
    if not ns or ns[0] < 1:
        raise ValueError(f"ns: expected robot counts >= 1, got {ns}")
    if not distances or distances[0] <= 0:
        raise ValueError(f"distances: expected positive distances, got {distances}")
    if not seeds:
        raise ValueError("seeds: expected at least one seed")
    if int(ticks) < 1:
        raise ValueError(f"ticks: expected >= 1, got {ticks}")
    return ns, distances, seeds, int(ticks)


def measure(
    ns: Iterable[int] = DEFAULT_NS,
    distances: Iterable[float] = DEFAULT_DISTANCES,
    seeds: Iterable[int] = DEFAULT_SEEDS,
    ticks: int = DEFAULT_TICKS,
    workers: int = 2,
    progress: bool = True,
    scenario: str = "interference",
    overrides: dict[str, Any] | None = None,
) -> pd.DataFrame:
    """Run paper 1's §5.1 experiment; one row per (n, distance, seed), columns :data:`COLUMNS`.

    ``scenario`` (a preset or YAML file with ``tasks.count: 1``) and ``overrides`` (extra
    dotted keys for every episode, e.g. ``{"world.collisions": False}`` for a diagnostic run
    without contacts) are passed to :func:`run_one`.

    ``workers`` processes (``spawn`` start method, so nothing of the parent — threads, numba
    state, open figures — leaks in); ``workers <= 1`` runs in this process. Rows are sorted by
    (n, distance, seed) whatever the completion order, so the frame is deterministic."""
    ns, distances, seeds, ticks = _check_grid(ns, distances, seeds, ticks)
    jobs = [(n, d, s) for n in ns for d in distances for s in seeds]
    # big groups first: the longest episodes do not end up alone at the tail of the pool
    jobs.sort(key=lambda j: (-j[0], j[1], j[2]))
    from tqdm import tqdm

    rows: list[dict] = []
    bar = tqdm(
        total=len(jobs),
        unit="episode",
        desc="fit-interference",
        disable=not progress,
        file=sys.stderr,
    )
    try:
        if workers <= 1:
            for n, d, s in jobs:
                rows.append(run_one(n, d, s, ticks, scenario, overrides))
                bar.update()
        else:
            import multiprocessing

            ctx = multiprocessing.get_context("spawn")
            with ProcessPoolExecutor(max_workers=int(workers), mp_context=ctx) as pool:
                futures = [
                    pool.submit(run_one, n, d, s, ticks, scenario, overrides) for n, d, s in jobs
                ]
                try:
                    for fut in as_completed(futures):
                        rows.append(fut.result())
                        bar.update()
                except BaseException:
                    for f in futures:
                        f.cancel()
                    raise
    finally:
        bar.close()
    df = pd.DataFrame(rows, columns=COLUMNS)
    return df.sort_values(["n", "distance", "seed"], ignore_index=True)


# --------------------------------------------------------------------------- fitting


def _means(df: pd.DataFrame) -> pd.DataFrame:
    missing = [c for c in ("n", "distance", "capacity", "predicted") if c not in df.columns]
    if missing:
        raise ValueError(f"fit: the measurements lack the columns {missing}")
    g = df.groupby(["distance", "n"], as_index=False)[["capacity", "predicted"]].mean()
    # framework stage 1, the individual utility: N x what one robot measured at this distance
    # (eq. 2's prediction where N = 1 was not measured)
    one = g[g["n"] == 1].set_index("distance")["capacity"]
    single = g["distance"].map(one)
    g["individual"] = np.where(single.notna(), g["n"] * single, g["predicted"])
    # paper 1, eq. 3: I(N) = N x one robot - groupCapacity, per 1000 ticks
    g["interference_1000"] = 1000.0 * (g["individual"] - g["capacity"])
    g["ratio"] = g["capacity"] / g["individual"]
    return g.sort_values(["distance", "n"], ignore_index=True)


def fit_polynomial(n: Sequence[float], i1000: Sequence[float]) -> dict[str, Any]:
    """Least squares ``1000 I(N) = α N² + β N + γ`` (paper 1, eq. 4); with fit statistics."""
    n = np.asarray(n, float)
    y = np.asarray(i1000, float)
    if len(np.unique(n)) < 3:
        raise ValueError(f"the polynomial I(N) needs at least 3 distinct N, got {sorted(set(n))}")
    A = np.stack([n * n, n, np.ones_like(n)], axis=1)
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    res = A @ coef - y
    ss = float(np.sum((y - y.mean()) ** 2))
    return {
        "alpha": float(coef[0]),
        "beta": float(coef[1]),
        "gamma": float(coef[2]),
        "rmse": float(np.sqrt(np.mean(res**2))),
        "max_abs_error": float(np.max(np.abs(res))),
        "r2": float(1.0 - np.sum(res**2) / ss) if ss > 0 else 1.0,
    }


def _exp_model(coef: np.ndarray, n: np.ndarray, s: np.ndarray) -> np.ndarray:
    # paper 1, eq. 7: groupCapacity = Σ workCapacity_i (1 - e^{p(N)}), p quadratic in N
    p = coef[0] * n * n + coef[1] * n + coef[2]
    return s * (1.0 - np.exp(np.minimum(p, 50.0)))


def fit_exponential(
    n: Sequence[float], capacity: Sequence[float], predicted: Sequence[float]
) -> dict[str, Any]:
    """Fit eq. 7, ``capacity = Σwc (1 − e^{p(N)})``, ``p = α N² + β N + γ``, on N > 1.

    Two estimates: ``loglinear`` (least squares of ``log(1 − capacity/Σwc)`` on the points
    where it is defined, i.e. capacity < Σwc) and ``capacity`` (least squares of the relative
    capacity error, started from the log-linear one or from a constant p). The one with the
    smaller max relative error of the capacity is returned, with both errors."""
    from scipy.optimize import least_squares

    n = np.asarray(n, float)
    y = np.asarray(capacity, float)
    s = np.asarray(predicted, float)
    keep = n > 1
    n, y, s = n[keep], y[keep], s[keep]
    if len(np.unique(n)) < 3:
        raise ValueError(
            f"the exponential fit needs at least 3 distinct N > 1, got {sorted(set(n))}"
        )
    if np.any(y <= 0):
        raise ValueError("the exponential fit needs a positive measured capacity at every N")

    def max_rel(coef) -> float:
        return float(np.max(np.abs(_exp_model(np.asarray(coef), n, s) - y) / y))

    candidates: dict[str, np.ndarray] = {}
    ratio = y / s
    ok = ratio < 1.0
    if len(np.unique(n[ok])) >= 3:
        A = np.stack([n[ok] ** 2, n[ok], np.ones(ok.sum())], axis=1)
        candidates["loglinear"], *_ = np.linalg.lstsq(A, np.log(1.0 - ratio[ok]), rcond=None)
    starts = list(candidates.values())
    starts.append(np.array([0.0, 0.0, math.log(max(1.0 - float(np.mean(ratio)), 1e-3))]))
    best = None
    for x0 in starts:
        sol = least_squares(
            lambda c: (_exp_model(c, n, s) - y) / y, x0, method="lm", x_scale="jac", max_nfev=20000
        )
        if best is None or sol.cost < best.cost:
            best = sol
    candidates["capacity"] = best.x
    errors = {k: max_rel(v) for k, v in candidates.items()}
    method = min(errors, key=errors.get)
    coef = candidates[method]
    rel = (_exp_model(coef, n, s) - y) / y
    return {
        "alpha": float(coef[0]),
        "beta": float(coef[1]),
        "gamma": float(coef[2]),
        "method": method,
        "max_rel_error": float(np.max(np.abs(rel))),
        "rms_rel_error": float(np.sqrt(np.mean(rel**2))),
        "max_rel_error_by_method": {k: float(v) for k, v in errors.items()},
        "points_with_ratio_ge_1": int(np.sum(~ok)),
    }


_FORMS: dict[str, tuple[str, Callable]] = {
    "power": ("a * d**b", lambda d, a, b: a * np.power(d, b)),
    "exponential": ("a * exp(b * d)", lambda d, a, b: a * np.exp(b * d)),
    "linear": ("a + b * d", lambda d, a, b: a + b * d),
}


def _fit_form(form: str, d: np.ndarray, y: np.ndarray) -> dict[str, Any] | None:
    from scipy.optimize import curve_fit

    _, f = _FORMS[form]
    if form == "linear":
        b, a = np.polyfit(d, y, 1)
        p0 = (a, b)
    else:
        sign = 1.0 if np.mean(y) >= 0 else -1.0
        if np.all(sign * y > 0):  # log-linear start
            x = np.log(d) if form == "power" else d
            b, la = np.polyfit(x, np.log(sign * y), 1)
            p0 = (sign * math.exp(la), b)
        else:
            p0 = (float(np.mean(y)), -1.0 if form == "power" else -1.0 / float(np.mean(d)))
    import warnings

    from scipy.optimize import OptimizeWarning

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OptimizeWarning)
            with np.errstate(over="ignore", invalid="ignore"):
                popt, _ = curve_fit(f, d, y, p0=p0, maxfev=20000)
    except (RuntimeError, ValueError):
        return None
    res = f(d, *popt) - y
    if not np.all(np.isfinite(res)):
        return None
    # refuse degenerate fits (a spike through one point): within [d_min / 2, 1.5 d_max] the
    # curve must stay within 10 times the largest |coefficient| measured
    span = np.linspace(0.5 * d.min(), 1.5 * d.max(), 50)
    with np.errstate(over="ignore", invalid="ignore"):
        reach = np.abs(f(span, *popt))
    if not np.all(np.isfinite(reach)) or reach.max() > 10 * max(np.abs(y).max(), 1e-12):
        return None
    ss = float(np.sum((y - y.mean()) ** 2))
    return {
        "a": float(popt[0]),
        "b": float(popt[1]),
        "rmse": float(np.sqrt(np.mean(res**2))),
        "max_abs_error": float(np.max(np.abs(res))),
        "r2": float(1.0 - np.sum(res**2) / ss) if ss > 0 else 1.0,
    }


def fit_distance_model(distances: Sequence[float], table: dict[str, Sequence[float]]) -> dict:
    """Fit each coefficient of ``table`` (``alpha``, ``beta``, ``gamma``) as a function of d.

    Returns ``{coef: {"best": form, "forms": {form: {"expr", "a", "b", "rmse", "r2", ...}}}}``;
    ``best`` has the smallest RMSE (all forms have 2 parameters, so RMSE compares fairly). A
    form whose fit is degenerate (it leaves ten times the measured range between d_min / 2 and
    1.5 d_max — a spike through one point) is left out and listed under ``rejected``.
    Needs at least 3 distances."""
    d = np.asarray(distances, float)
    if len(d) < 3:
        raise ValueError(f"the distance model needs at least 3 distances, got {list(d)}")
    out: dict[str, Any] = {}
    for key, values in table.items():
        y = np.asarray(values, float)
        forms, rejected = {}, []
        for form, (expr, _) in _FORMS.items():
            r = _fit_form(form, d, y)
            if r is None:
                rejected.append(form)
            else:
                forms[form] = {"expr": expr, **r}
        best = min(forms, key=lambda k: forms[k]["rmse"])  # linear always succeeds
        out[key] = {"best": best, "forms": forms, "rejected": rejected}
    return out


def distance_model_coefficients(model: InterferenceModel, d: float, form: str | None = None):
    """(α, β, γ) per 1000 ticks at distance ``d`` from the fitted distance model in
    ``model.source["distance_model"]`` (``form`` = ``power`` | ``exponential`` | ``linear``;
    default: each coefficient's best form). Unlike ``model.polynomial.at(d)`` it extrapolates."""
    dm = model.source.get("distance_model")
    if not dm:
        raise ValueError("this interference model has no distance model in its source")
    out = []
    for key in ("alpha", "beta", "gamma"):
        entry = dm["polynomial"][key]
        f = entry["forms"][form or entry["best"]]
        out.append(float(_FORMS[form or entry["best"]][1](float(d), f["a"], f["b"])))
    return tuple(out)


def fit(df: pd.DataFrame) -> InterferenceModel:
    """Fit the polynomial, exponential and distance models on the seed means of ``df``.

    ``df`` has at least the columns ``n``, ``distance``, ``capacity``, ``predicted`` (as from
    :func:`measure`). The polynomial needs ≥ 3 distinct N per distance; the exponential fit
    needs ≥ 3 distinct N > 1 (otherwise ``exponential`` is ``None``); the distance model needs
    ≥ 3 distances (otherwise absent). Fit statistics go to ``source["fit"]``."""
    g = _means(df)
    dists = sorted(g["distance"].unique())
    poly: dict[str, list[float]] = {"alpha": [], "beta": [], "gamma": []}
    expo: dict[str, list[float]] = {"alpha": [], "beta": [], "gamma": []}
    poly_stats, expo_stats = [], []
    exp_ok = True
    for d in dists:
        gd = g[g["distance"] == d]
        p = fit_polynomial(gd["n"], gd["interference_1000"])
        for k in poly:
            poly[k].append(p[k])
        # relative error of the capacity implied by the polynomial (eq. 3)
        cap_hat = gd["individual"] - np.polyval([p["alpha"], p["beta"], p["gamma"]], gd["n"]) / 1000
        p["max_rel_error_capacity"] = float(
            np.max(np.abs(cap_hat - gd["capacity"]) / gd["capacity"])
        )
        poly_stats.append({"distance": float(d), **p})
        if exp_ok:
            try:
                e = fit_exponential(gd["n"], gd["capacity"], gd["individual"])
            except ValueError as exc:
                exp_ok, exp_reason = False, str(exc)
            else:
                for k in expo:
                    expo[k].append(e[k])
                expo_stats.append({"distance": float(d), **e})
    fit_info: dict[str, Any] = {
        "polynomial": {
            "unit": "per 1000 ticks",
            "on": "seed means, every measured N",
            "per_distance": poly_stats,
            "max_rel_error_capacity": max(s["max_rel_error_capacity"] for s in poly_stats),
        }
    }
    exponential = None
    if exp_ok:
        exponential = CoefficientTable(distances=[float(d) for d in dists], **expo)
        fit_info["exponential"] = {
            "on": "seed means, N > 1",
            "method": "least squares of the relative capacity error (scipy least_squares, lm), "
            "started from the log-linear fit of log(1 - capacity/sum wc) where defined; the "
            "estimate with the smaller max relative error is kept per distance",
            "per_distance": expo_stats,
            "max_rel_error": max(s["max_rel_error"] for s in expo_stats),
        }
    else:
        fit_info["exponential"] = {"skipped": exp_reason}
    sd = df.groupby(["distance", "n"])["delivered"].agg(["mean", "std", "count"]).reset_index()
    sd = sd.sort_values(["distance", "n"], ignore_index=True)
    source: dict[str, Any] = {
        "fit": fit_info,
        "measurements": {
            "note": "seed means per (n, distance); capacity and predicted in weight per tick",
            "columns": [
                "n",
                "distance",
                "episodes",
                "delivered_mean",
                "delivered_std",
                "capacity",
                "predicted",
            ],
            "rows": [
                [
                    int(n),
                    float(d),
                    int(c),
                    float(m),
                    0.0 if not np.isfinite(v) else float(v),
                    float(cap),
                    float(pr),
                ]
                for (d, n, m, v, c), cap, pr in zip(
                    sd[["distance", "n", "mean", "std", "count"]].itertuples(index=False),
                    g["capacity"],
                    g["predicted"],
                    strict=True,
                )
            ],
        },
    }
    if len(dists) >= 3:
        dm = {"polynomial": fit_distance_model(dists, poly)}
        dm["polynomial"]["note"] = (
            "alpha, beta, gamma of 1000 I(N) as functions of d (du); evaluate with "
            "learning.interference.distance_model_coefficients"
        )
        dm["validation"] = _validate_distance_model(g, dm)
        source["distance_model"] = dm
    return InterferenceModel(
        description="interference of N robots serving one object in this world (paper 1, sec. 5.1, "
        "repeated on the `interference` preset); polynomial per 1000 ticks",
        polynomial=CoefficientTable(distances=[float(d) for d in dists], **poly),
        exponential=exponential,
        source=source,
    )


def _validate_distance_model(g: pd.DataFrame, dm: dict) -> dict[str, float]:
    """Errors of the capacity when α, β, γ come from the distance model (best forms)."""
    cap_hat = []
    for d, n, s in zip(g["distance"], g["n"], g["individual"], strict=True):
        vals = []
        for key in ("alpha", "beta", "gamma"):
            e = dm["polynomial"][key]
            f = e["forms"][e["best"]]
            vals.append(_FORMS[e["best"]][1](d, f["a"], f["b"]))
        cap_hat.append(s - (vals[0] * n * n + vals[1] * n + vals[2]) / 1000)
    cap_hat = np.asarray(cap_hat)
    rel = np.abs(cap_hat - g["capacity"].to_numpy()) / g["capacity"].to_numpy()
    i_res = 1000 * (g["individual"].to_numpy() - cap_hat) - g["interference_1000"].to_numpy()
    return {
        "max_rel_error_capacity": float(rel.max()),
        "mean_rel_error_capacity": float(rel.mean()),
        "rmse_interference_1000": float(np.sqrt(np.mean(i_res**2))),
    }


# --------------------------------------------------------------------------- figures


def _colors(k: int):
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    return [cmap(x) for x in np.linspace(0.0, 0.9, k)]


def write_figures(
    df: pd.DataFrame,
    model: InterferenceModel,
    directory: str | Path,
    writer: Callable[[Path, Callable[[str], None]], None] | None = None,
) -> list[Path]:
    """Draw the Fig. 2, 3 and 4 analogues as ``interference_fig{2,3,4}.png`` in ``directory``.

    ``writer(path, write)`` places each file (default: write to a temporary name, rename);
    :func:`fit_interference` passes a staging writer so the figures appear all-or-nothing."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    directory = Path(directory)
    writer = writer or atomic_write
    g = _means(df)
    sd = df.groupby(["distance", "n"])["delivered"].std(ddof=1).fillna(0.0)
    dists = sorted(g["distance"].unique())
    colors = _colors(len(dists))
    ticks = int(df["ticks"].iloc[0]) if "ticks" in df.columns else None
    nfine = np.linspace(1, g["n"].max(), 200)
    paths = []

    def save(fig, name):
        path = directory / name

        def write(tmp: str) -> None:
            fig.savefig(tmp, format="png", dpi=130, bbox_inches="tight")

        try:
            writer(path, write)
        finally:
            plt.close(fig)
        paths.append(path)

    # Fig. 2: total transported weight vs N, prediction dashed
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for d, c in zip(dists, colors, strict=True):
        gd = g[g["distance"] == d]
        t = ticks or 1
        ax.errorbar(
            gd["n"],
            gd["capacity"] * t,
            yerr=[sd.get((d, n), 0.0) for n in gd["n"]],
            color=c,
            marker="o",
            ms=4,
            lw=1.6,
            capsize=2,
            label=f"d = {d:g}",
        )
        ax.plot(gd["n"], gd["predicted"] * t, color=c, ls="--", lw=1.0, alpha=0.8)
    ax.plot([], [], color="gray", ls="--", lw=1.0, label="eq. 2, no interference")
    ax.set_xlabel("number of robots N")
    ax.set_ylabel(f"total transported weight in {ticks} ticks" if ticks else "weight delivered")
    ax.set_title("Fig. 2 analogue: weight delivered by N robots serving one object")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2, loc="upper left")
    save(fig, "interference_fig2.png")

    # Fig. 3: 1000 I(N) with the polynomial fit, crosses = data
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (d, c) in enumerate(zip(dists, colors, strict=True)):
        gd = g[g["distance"] == d]
        a, b, gm = model.polynomial.alpha[i], model.polynomial.beta[i], model.polynomial.gamma[i]
        ax.plot(gd["n"], gd["interference_1000"], "x", color=c, ms=7, mew=1.8)
        ax.plot(
            nfine,
            a * nfine**2 + b * nfine + gm,
            color=c,
            lw=1.4,
            label=f"d = {d:g}: {a:.3f}N² {b:+.3f}N {gm:+.3f}",
        )
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("number of robots N")
    ax.set_ylabel("1000 · I(N)  (weight per 1000 ticks)")
    ax.set_title(
        "Fig. 3 analogue: interference I(N) = N × one robot − measured (×), polynomial fit (eq. 4)",
        fontsize=10.5,
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper left")
    save(fig, "interference_fig3.png")

    # Fig. 4: group capacity with the exponential fit (eq. 7), N > 1
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (d, c) in enumerate(zip(dists, colors, strict=True)):
        gd = g[g["distance"] == d]
        ax.plot(gd["n"], 1000 * gd["capacity"], "x", color=c, ms=7, mew=1.8)
        if model.exponential is not None:
            coef = np.array(
                [model.exponential.alpha[i], model.exponential.beta[i], model.exponential.gamma[i]]
            )
            nf = nfine[nfine >= 2]
            s1 = float((gd["individual"] / gd["n"]).iloc[0])  # one robot's capacity
            ax.plot(nf, 1000 * _exp_model(coef, nf, s1 * nf), color=c, lw=1.4, label=f"d = {d:g}")
    err = model.source.get("fit", {}).get("exponential", {}).get("max_rel_error")
    ax.set_xlabel("number of robots N")
    ax.set_ylabel("group capacity (weight per 1000 ticks)")
    title = r"Fig. 4 analogue: group capacity (×), exponential fit $\Sigma wc\,(1 - e^{p(N)})$ for N > 1"
    ax.set_title(title, fontsize=10.5)
    if err is not None:
        ax.text(
            0.98,
            0.03,
            f"max relative error {100 * err:.1f} %",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize=9,
        )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2, loc="upper left")
    save(fig, "interference_fig4.png")
    return paths


#: Overrides of a diagnostic run without physical contact between robots (ghost robots: no
#: rigid-body collisions, no avoid-robots schema). Its gap to eq. 2 is what the task structure
#: alone costs (robots idle while the last load of an object travels home); the gap between
#: this run and the normal one is the physical interference.
NO_CONTACT_OVERRIDES: dict[str, Any] = {
    "world.collisions": False,
    "behaviour.avoid_robot_gain": 0.0,
}


def write_decomposition_figure(real: pd.DataFrame, ghost: pd.DataFrame, path: str | Path) -> Path:
    """Split the measured gap to eq. 2 into task structure and physical interference.

    ``real`` and ``ghost`` come from :func:`measure` on the same grid, ``ghost`` with
    ``overrides=NO_CONTACT_OVERRIDES``. Left: capacity / eq. 2 for both; right: the physical
    interference ``1000 (capacity_ghost − capacity_real)`` per 1000 ticks."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    gr, gg = _means(real), _means(ghost)
    dists = sorted(gr["distance"].unique())
    colors = _colors(len(dists))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for d, c in zip(dists, colors, strict=True):
        r, h = gr[gr["distance"] == d], gg[gg["distance"] == d]
        ax1.plot(r["n"], r["ratio"], color=c, marker="o", ms=4, lw=1.5, label=f"d = {d:g}")
        ax1.plot(h["n"], h["ratio"], color=c, marker="s", ms=3, lw=1.0, ls="--")
        m = r.merge(h, on="n", suffixes=("", "_ghost"))
        ax2.plot(
            m["n"],
            1000 * (m["capacity_ghost"] - m["capacity"]),
            color=c,
            marker="o",
            ms=4,
            lw=1.5,
            label=f"d = {d:g}",
        )
    ax1.plot([], [], color="gray", ls="--", marker="s", ms=3, label="no contact (ghost robots)")
    ax1.axhline(1.0, color="k", lw=0.6)
    ax1.set_xlabel("number of robots N")
    ax1.set_ylabel("measured capacity / eq. 2 prediction")
    ax1.set_title("with contacts (solid) and without (dashed)", fontsize=10)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7.5, ncol=2, loc="lower left")
    ax2.axhline(0.0, color="k", lw=0.6)
    ax2.set_xlabel("number of robots N")
    ax2.set_ylabel("1000 · (capacity without − with contacts)")
    ax2.set_title("physical interference alone (weight per 1000 ticks)", fontsize=10)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7.5, loc="upper left")
    fig.suptitle("Where the gap to eq. 2 comes from: task structure vs physical interference")
    path = Path(path)

    def write(tmp: str) -> None:
        fig.savefig(tmp, format="png", dpi=130, bbox_inches="tight")

    try:
        atomic_write(path, write)
    finally:
        plt.close(fig)
    return path


# --------------------------------------------------------------------------- writing


class _Staging:
    """Files written to temporary names beside their targets, renamed only by :meth:`commit`."""

    def __init__(self) -> None:
        self.staged: list[tuple[str, Path]] = []

    def __call__(self, path: Path, write: Callable[[str], None]) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
        os.close(fd)
        self.staged.append((tmp, path))
        write(tmp)
        usual_mode(tmp)

    def commit(self) -> None:
        while self.staged:
            tmp, path = self.staged[0]
            os.replace(tmp, path)
            self.staged.pop(0)

    def abort(self) -> None:
        for tmp, _ in self.staged:
            Path(tmp).unlink(missing_ok=True)
        self.staged.clear()


def _fmt_list(values: Sequence[float]) -> str:
    vals = [int(v) if float(v).is_integer() else v for v in values]
    if (
        len(vals) >= 3
        and all(isinstance(v, int) for v in vals)
        and vals == list(range(vals[0], vals[-1] + 1))
    ):
        return f"{vals[0]}-{vals[-1]}"
    return ",".join(str(v) for v in vals)


def parse_int_list(text: str) -> list[int]:
    """``"1-8"`` → 1..8, ``"0,1,2"`` → [0, 1, 2], ``"1-3,5"`` → [1, 2, 3, 5] (for the CLI)."""
    out: list[int] = []
    for part in str(text).split(","):
        part = part.strip()
        if not part:
            continue
        lo, dash, hi = part.partition("-")
        try:
            out += list(range(int(lo), int(hi) + 1)) if dash else [int(part)]
        except ValueError:
            raise ValueError(
                f"{text!r}: expected integers or ranges like 1-8, comma-separated"
            ) from None
    if not out:
        raise ValueError(f"{text!r}: empty list")
    return out


def command_line(
    out: str | Path = DEFAULT_OUT,
    ns: Iterable[int] = DEFAULT_NS,
    distances: Iterable[float] = DEFAULT_DISTANCES,
    seeds: Iterable[int] = DEFAULT_SEEDS,
    ticks: int = DEFAULT_TICKS,
    workers: int = 2,
    figures_dir: str | Path | None = None,
    table_path: str | Path | None = None,
    scenario: str = "interference",
) -> str:
    """The ``mrta fit-interference`` command that calls :func:`fit_interference` with these
    arguments (options ``--out --ns --distances --seeds --ticks --workers --figures-dir
    --table --scenario``; lists comma-separated, integer ranges as ``1-8``; see
    :func:`parse_int_list`)."""
    ns, distances, seeds, ticks = _check_grid(ns, distances, seeds, ticks)
    parts = [
        "mrta fit-interference",
        f"--out {out}",
        f"--ns {_fmt_list(ns)}",
        f"--distances {','.join(f'{d:g}' for d in distances)}",
        f"--seeds {_fmt_list(seeds)}",
        f"--ticks {ticks}",
        f"--workers {workers}",
    ]
    if figures_dir is not None:
        parts.append(f"--figures-dir {figures_dir}")
    if table_path is not None:
        parts.append(f"--table {table_path}")
    if scenario != "interference":
        parts.append(f"--scenario {scenario}")
    return " ".join(parts)


def fit_interference(
    out: str | Path = DEFAULT_OUT,
    ns: Iterable[int] = DEFAULT_NS,
    distances: Iterable[float] = DEFAULT_DISTANCES,
    seeds: Iterable[int] = DEFAULT_SEEDS,
    ticks: int = DEFAULT_TICKS,
    workers: int = 2,
    figures_dir: str | Path | None = None,
    table_path: str | Path | None = None,
    progress: bool = True,
    scenario: str = "interference",
) -> InterferenceModel:
    """Measure, fit and write an interference model (the entry point of ``mrta fit-interference``).

    Arguments:
        out: model file to write (YAML, :func:`baselines.interference_model.save_model`).
        ns: robot counts N (≥ 3 distinct values for the polynomial, ≥ 3 above 1 for eq. 7).
        distances: object-depot distances d (≥ 3 for the distance model).
        seeds: episode seeds; the fits use the mean over seeds.
        ticks: episode length (paper 1: 40000).
        workers: worker processes (≤ 1: in this process).
        figures_dir: if given, write ``interference_fig2.png``, ``_fig3.png``, ``_fig4.png`` there.
        table_path: if given, write the measurements (one row per episode, :data:`COLUMNS`) as CSV.
        progress: show a tqdm bar on stderr.
        scenario: the preset or YAML file (default ``interference``; needs ``tasks.count: 1``).

    Every file appears complete or not at all: the CSV and figures are staged under temporary
    names, the model is written atomically, then the staged files are renamed into place; any
    failure removes the staged files and leaves existing files untouched. Returns the model
    (``source`` holds scenario, grid, seeds, ticks, the reproducing command, the date and the
    fit statistics)."""
    ns, distances, seeds, ticks = _check_grid(ns, distances, seeds, ticks)
    if len([n for n in ns if n > 1]) < 3:  # checked before hours of measuring, not after
        raise ValueError(
            f"ns: the fits need at least 3 distinct robot counts above 1 (and N = 1), got {ns}"
        )
    df = measure(ns, distances, seeds, ticks, workers=workers, progress=progress, scenario=scenario)
    model = fit(df)
    import importlib.metadata as md

    versions = {}
    for pkg in ("mrta-env", "pymunk", "numpy", "scipy"):
        with contextlib.suppress(md.PackageNotFoundError):
            versions[pkg] = md.version(pkg)
    source = {
        "scenario": scenario,
        "experiment": "paper 1, sec. 5.1: N robots serve one object at distance d; every robot "
        "always serves it; interference = eq. 2 prediction - measured delivery rate",
        "ns": list(ns),
        "distances": list(distances),
        "seeds": list(seeds),
        "ticks": ticks,
        "command": command_line(
            out, ns, distances, seeds, ticks, workers, figures_dir, table_path, scenario
        ),
        "date": _dt.date.today().isoformat(),
        "versions": versions,
        "paper_table1": {
            "distances": PAPER_TABLE1.polynomial.distances,
            "alpha": PAPER_TABLE1.polynomial.alpha,
            "beta": PAPER_TABLE1.polynomial.beta,
            "gamma": PAPER_TABLE1.polynomial.gamma,
        },
        **model.source,
    }
    model = model.model_copy(update={"source": source})
    model = InterferenceModel.model_validate(model.model_dump(mode="json"))  # plain, revalidated
    stage = _Staging()
    try:
        if table_path is not None:
            stage(Path(table_path), lambda tmp: df.to_csv(tmp, index=False, float_format="%.10g"))
        if figures_dir is not None:
            write_figures(df, model, figures_dir, writer=stage)
        save_model(model, out)
        usual_mode(out)
        stage.commit()
    except BaseException:
        stage.abort()
        raise
    return model


# --------------------------------------------------------------------------- report


def measurements_frame(model: InterferenceModel) -> pd.DataFrame:
    """The seed means stored in ``model.source["measurements"]`` as a frame with the columns
    :func:`fit`, :func:`write_figures` and :func:`markdown_report` read (one row per (n, d);
    ``seed`` is -1 and ``delivered`` the mean over seeds)."""
    meas = model.source.get("measurements")
    if not meas:
        raise ValueError("this interference model holds no measurements in its source")
    m = pd.DataFrame(meas["rows"], columns=meas["columns"])
    ticks = int(
        model.source.get("ticks", round(m["delivered_mean"].iloc[0] / m["capacity"].iloc[0]))
    )
    return pd.DataFrame(
        {
            "n": m["n"].astype(int),
            "distance": m["distance"].astype(float),
            "seed": -1,
            "ticks": ticks,
            "delivered": m["delivered_mean"],
            "capacity": m["capacity"],
            "predicted": m["predicted"],
            "predicted_delivered": m["predicted"] * ticks,
            "interference": m["predicted"] - m["capacity"],
            "interference_1000": 1000 * (m["predicted"] - m["capacity"]),
            "ratio": m["capacity"] / m["predicted"],
        }
    ).sort_values(["n", "distance"], ignore_index=True)


def diagnose_contacts(
    model: InterferenceModel,
    figure: str | Path | None = None,
    workers: int = 2,
    progress: bool = True,
) -> pd.DataFrame:
    """Re-run the model's grid (``source``: ns, distances, seeds, ticks, scenario) with ghost
    robots (:data:`NO_CONTACT_OVERRIDES`) and, if ``figure`` is given, draw the decomposition
    of :func:`write_decomposition_figure` from the model's measurements and this run."""
    src = model.source
    ghost = measure(
        src["ns"],
        src["distances"],
        src["seeds"],
        src["ticks"],
        workers=workers,
        progress=progress,
        scenario=src.get("scenario", "interference"),
        overrides=NO_CONTACT_OVERRIDES,
    )
    if figure is not None:
        write_decomposition_figure(measurements_frame(model), ghost, figure)
    return ghost


def markdown_report(df: pd.DataFrame | None, model: InterferenceModel) -> str:
    """Markdown tables for docs/interference.md: delivered weight (mean over seeds), the ratio
    delivered(N) / (N delivered(1)), the Table 1 analogue beside the paper's, the exponential fit
    and the distance model. ``df`` = None reads the measurements stored in the model."""
    if df is None:
        df = measurements_frame(model)
    g = df.groupby(["n", "distance"])["delivered"].mean().unstack("distance")
    dists = list(g.columns)
    head = "| N | " + " | ".join(f"d = {d:g}" for d in dists) + " |"
    sep = "|---|" + "---:|" * len(dists)
    lines = ["**Weight delivered** (mean over seeds; eq. 2 prediction in brackets)", "", head, sep]
    pred = df.groupby(["n", "distance"])["predicted_delivered"].mean().unstack("distance")
    for n in g.index:
        lines.append(
            f"| {n} | "
            + " | ".join(f"{g.loc[n, d]:.0f} ({pred.loc[n, d]:.0f})" for d in dists)
            + " |"
        )
    if 1 in g.index:
        lines += ["", "**delivered(N) / (N × delivered(1))**", "", head, sep]
        for n in g.index:
            lines.append(
                f"| {n} | "
                + " | ".join(f"{g.loc[n, d] / (n * g.loc[1, d]):.3f}" for d in dists)
                + " |"
            )
    lines += [
        "",
        "**Table 1 analogue**: 1000·I(N) = αN² + βN + γ (per 1000 ticks)",
        "",
        "| d | α | β | γ | RMSE | R² | paper α | paper β | paper γ |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    stats = {s["distance"]: s for s in model.source["fit"]["polynomial"]["per_distance"]}
    pt = PAPER_TABLE1.polynomial
    paper = {
        d: (a, b, c) for d, a, b, c in zip(pt.distances, pt.alpha, pt.beta, pt.gamma, strict=True)
    }
    P = model.polynomial
    for d, a, b, c in zip(P.distances, P.alpha, P.beta, P.gamma, strict=True):
        pa = paper.get(d)
        ptxt = " | ".join(f"{v:.4g}" for v in pa) if pa else "— | — | —"
        s = stats[d]
        lines.append(
            f"| {d:g} | {a:.4f} | {b:.4f} | {c:.4f} | {s['rmse']:.3f} | {s['r2']:.3f} | {ptxt} |"
        )
    E = model.exponential
    if E is not None:
        es = {s["distance"]: s for s in model.source["fit"]["exponential"]["per_distance"]}
        lines += [
            "",
            "**Exponential fit** (eq. 7, N > 1): p(N) = αN² + βN + γ",
            "",
            "| d | α | β | γ | method | max rel. error | RMS rel. error | points with ratio ≥ 1 |",
            "|---:|---:|---:|---:|---|---:|---:|---:|",
        ]
        for d, a, b, c in zip(E.distances, E.alpha, E.beta, E.gamma, strict=True):
            s = es[d]
            lines.append(
                f"| {d:g} | {a:.5f} | {b:.5f} | {c:.4f} | {s['method']} | "
                f"{100 * s['max_rel_error']:.2f} % | {100 * s['rms_rel_error']:.2f} % | "
                f"{s['points_with_ratio_ge_1']} |"
            )
    dm = model.source.get("distance_model")
    if dm:
        lines += [
            "",
            "**Distance model** of the Table 1 coefficients (RMSE in units of the "
            "coefficient; best = smallest RMSE)",
            "",
            "| coef | form | a | b | RMSE | R² | best |",
            "|---|---|---:|---:|---:|---:|---|",
        ]
        for key in ("alpha", "beta", "gamma"):
            e = dm["polynomial"][key]
            for form, f in e["forms"].items():
                lines.append(
                    f"| {key} | {f['expr']} | {f['a']:.5g} | {f['b']:.5g} | {f['rmse']:.4f} | "
                    f"{f['r2']:.3f} | {'**yes**' if form == e['best'] else ''} |"
                )
        v = dm["validation"]
        lines += [
            "",
            f"With the best forms, the capacity Σwc − I(N, d) is within "
            f"{100 * v['max_rel_error_capacity']:.2f} % of the measurement at every (N, d) "
            f"(mean {100 * v['mean_rel_error_capacity']:.2f} %; RMSE of 1000·I "
            f"{v['rmse_interference_1000']:.3f}).",
        ]
    return "\n".join(lines) + "\n"
