"""Inter-group utility (stage 3 of paper 1's framework): measure how groups that share the
depot and the paths slow each other, fit :class:`baselines.intergroup_model.IntergroupModel`,
and test whether the ``guerrero_oliver`` auction gains from it; ``mrta fit-intergroup`` runs it.

Pipeline:

1. :func:`measure` — episodes of the ``deadline`` preset with objects that always reappear at
   one distance ``d`` from the depot (``tasks.spawn: ring``), in random directions, and G fixed
   teams of given sizes, team g always serving object slot g (:class:`FixedTeams`). Every
   finished object gives one row: its team's size ``n``, distance ``d``, its delivery rate
   ``weight / (finish − appear)`` and the features of the *other* teams
   (:data:`baselines.intergroup_model.FEATURES`), averaged over the object's life (the other
   objects move when they respawn). A G = 1 run of the same team at the same distance is the
   team *alone*; ``factor = rate / mean rate alone(n, d)``.
2. :func:`fit` — ordinary least squares of ``factor − 1 = Σ_k c_k x_k`` (no intercept: no other
   team, no correction), with R² and RMSE on the rows.
3. :func:`evaluate` — ``guerrero_oliver`` (polynomial interference) with and without
   ``intergroup=FILE`` on held-out seeds: deadline met, mean ± 95% CI and the paired difference.

Columns of :func:`measure` (:data:`COLUMNS`): ``config`` (team sizes, e.g. ``3+3``),
``distance``, ``seed``, ``team``, ``n``, ``uid``, ``duration``, ``rate``, then one column per
feature; :func:`add_factors` adds ``alone_rate`` and ``factor``.
"""

from __future__ import annotations

import datetime as _dt
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from baselines.base import Policy
from baselines.intergroup_model import (
    IntergroupModel,
    direction,
    features,
    save_intergroup,
)
from learning.episodes import EpisodeJob, run_episodes
from mrta_env.stats import ci95

__all__ = [
    "FixedTeams",
    "COLUMNS",
    "DEFAULT_TEAMS",
    "DEFAULT_DISTANCES",
    "measure_one",
    "measure",
    "add_factors",
    "fit",
    "evaluate",
    "fit_intergroup",
    "markdown_report",
]

#: the features fitted: ``robots_near`` (others' distances) is left out, because in these
#: measurements every object lies at the same distance, so it equals ``robots_own_near``
FEATURE_NAMES = ("robots", "robots_aligned", "robots_own_near")
COLUMNS = ("config", "distance", "seed", "team", "n", "uid", "duration", "rate", *FEATURE_NAMES)
#: team layouts measured by default: every size alone, then 2-4 teams at once
DEFAULT_TEAMS: tuple[tuple[int, ...], ...] = (
    (2,), (3,), (4,), (5,),
    (3, 3), (2, 4), (5, 3), (2, 2, 2), (3, 3, 3), (2, 2, 2, 2),
)  # fmt: skip
DEFAULT_DISTANCES: tuple[float, ...] = (150.0, 250.0, 350.0)


class FixedTeams(Policy):
    """Team g (robots ``offset_g .. offset_g + n_g - 1``) always serves task slot g."""

    name = "fixed_teams"

    def __init__(self, sizes: Sequence[int]):
        self.sizes = [int(s) for s in sizes]
        self.team_of = [g for g, s in enumerate(self.sizes) for _ in range(s)]

    def act(self, env: Any) -> dict[str, int]:
        snap = env.unwrapped.snapshot()
        servable = snap.servable
        actions = {}
        for agent in env.agents:
            i = env.unwrapped.agent_index[agent]
            g = self.team_of[i]
            actions[agent] = g + 1 if servable[i, g] and snap.robots[i].assignment != g else 0
        return actions


def _scenario(sizes: Sequence[int], distance: float, ticks: int) -> dict[str, Any]:
    return {
        "robots.0.count": int(sum(sizes)),
        "tasks.count": len(sizes),
        "tasks.deadline": None,
        "tasks.spawn": {"mode": "ring", "distance": float(distance)},
        "world.ticks": int(ticks),
    }


def measure_one(
    sizes: Sequence[int], distance: float, seed: int, ticks: int, scenario: str = "deadline"
) -> list[dict[str, Any]]:
    """One episode of :class:`FixedTeams` ``sizes`` at ring ``distance``: a row per finished
    object (see the module docstring)."""
    import mrta_env

    env = mrta_env.parallel_env(scenario, **_scenario(sizes, distance, ticks))
    policy = FixedTeams(sizes)
    env.reset(seed=int(seed))
    policy.reset(env)
    snap = env.unwrapped.snapshot()
    G = len(sizes)
    acc = [np.zeros(len(FEATURE_NAMES)) for _ in range(G)]
    rows: list[dict[str, Any]] = []
    config = "+".join(str(s) for s in sizes)
    while env.agents:
        env.step(policy.act(env))
        new = env.unwrapped.snapshot()
        dt = new.tick - snap.tick
        # features of the interval just played, from the objects present at its start
        views = [
            (sizes[g], snap.tasks[g].depot_distance,
             direction(snap.tasks[g].x, snap.tasks[g].y, snap.depot))
            for g in range(G)
        ]  # fmt: skip
        for g in range(G):
            if not snap.tasks[g].active:  # its object waits for its place: nothing to serve
                continue
            others = [views[j] for j in range(G) if j != g and snap.tasks[j].active]
            acc[g] += dt * np.asarray(features(FEATURE_NAMES, views[g][1], views[g][2], others))
        for g in range(G):
            old, cur = snap.tasks[g], new.tasks[g]
            # the object finished at new.tick (the step stops at the event): it reappeared,
            # or it waits for its place (another object lies too close)
            if old.active and (cur.uid != old.uid or not cur.active):
                duration = new.tick - old.appear
                row = {
                    "config": config, "distance": float(distance), "seed": int(seed),
                    "team": g, "n": sizes[g], "uid": old.uid, "duration": duration,
                    "rate": old.weight / duration if duration > 0 else math.nan,
                }  # fmt: skip
                row.update(zip(FEATURE_NAMES, (acc[g] / max(1, duration)).tolist(), strict=True))
                rows.append(row)
                acc[g] = np.zeros(len(FEATURE_NAMES))
        snap = new
    env.close()
    return rows


def measure(
    teams: Iterable[Sequence[int]] = DEFAULT_TEAMS,
    distances: Iterable[float] = DEFAULT_DISTANCES,
    seeds: Iterable[int] = (0, 1),
    ticks: int = 10000,
    workers: int = 1,
    scenario: str = "deadline",
):
    """Every (teams, distance, seed) episode (:func:`measure_one`); a DataFrame of
    :data:`COLUMNS`."""
    import pandas as pd

    teams = [tuple(int(s) for s in t) for t in teams]
    bad = [t for t in teams if not t or min(t) < 1]
    if bad:
        raise ValueError(f"teams {bad}: every team needs at least one robot")
    singles = {t[0] for t in teams if len(t) == 1}
    missing = sorted({n for t in teams if len(t) > 1 for n in t} - singles)
    if missing:
        raise ValueError(
            f"teams: sizes {missing} are measured with others but never alone; add ({missing[0]},)"
        )
    jobs = [
        (t, float(d), int(s), int(ticks), scenario) for t in teams for d in distances for s in seeds
    ]
    from mrta_env.workers import run_all

    parts = run_all(measure_one, jobs, workers)
    return pd.DataFrame([r for p in parts for r in p], columns=list(COLUMNS))


def add_factors(df):
    """Add ``alone_rate`` (mean rate of the same team size alone at the same distance) and
    ``factor = rate / alone_rate``; rows without an alone measurement are dropped."""
    alone = df[df["config"].str.count(r"\+") == 0].groupby(["n", "distance"])["rate"].mean()
    out = df.join(alone.rename("alone_rate"), on=["n", "distance"])
    out = out[np.isfinite(out["alone_rate"]) & np.isfinite(out["rate"])].copy()
    out["factor"] = out["rate"] / out["alone_rate"]
    return out


def fit(
    x: np.ndarray, factor: np.ndarray, names: Sequence[str] = FEATURE_NAMES
) -> tuple[np.ndarray, dict[str, float]]:
    """Least squares of ``factor − 1 = x @ c`` (no intercept); returns ``c`` and the fit's
    quality (``r2`` of the factor, ``rmse``, ``rows``)."""
    x = np.asarray(x, float)
    y = np.asarray(factor, float) - 1.0
    if x.ndim != 2 or x.shape[1] != len(names) or x.shape[0] != y.shape[0]:
        raise ValueError(
            f"x has shape {x.shape}; expected (rows, {len(names)}) with {y.shape[0]} rows"
        )
    if x.shape[0] < len(names):
        raise ValueError(f"{x.shape[0]} rows cannot fit {len(names)} coefficients")
    c, *_ = np.linalg.lstsq(x, y, rcond=None)
    pred = x @ c
    ss_res = float(np.sum((y - pred) ** 2))
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    quality = {
        "rows": int(x.shape[0]),
        "rmse": math.sqrt(ss_res / x.shape[0]),
        "r2": 1.0 - ss_res / ss_tot if ss_tot > 0 else math.nan,
    }
    return c, quality


def model_from(df, source: dict[str, Any] | None = None) -> IntergroupModel:
    """Fit the model on the rows with other teams (:func:`add_factors` applied)."""
    multi = df[df["config"].str.contains(r"\+", regex=True)]
    if multi.empty:
        raise ValueError("no measurement with more than one team: nothing to fit")
    c, quality = fit(multi[list(FEATURE_NAMES)].to_numpy(), multi["factor"].to_numpy())
    means = (
        multi.groupby(["config", "distance"])["factor"].mean().reset_index()
        .rename(columns={"factor": "mean_factor"})
    )  # fmt: skip
    return IntergroupModel(
        description="capacity factor of a group beside other groups (shared depot and paths), "
        "fitted on this world",
        features=list(FEATURE_NAMES),
        coefficients=[float(v) for v in c],
        source={
            **(source or {}),
            "fit": quality,
            "mean_factor": [
                {"config": r.config, "distance": float(r.distance), "factor": float(r.mean_factor)}
                for r in means.itertuples()
            ],
        },
    )


def evaluate(
    model_path: str | Path,
    seeds: Sequence[int],
    deadlines: Sequence[int] = (900, 1200),
    ticks: int | None = None,
    workers: int = 1,
    scenario: str = "deadline",
) -> list[dict[str, Any]]:
    """``guerrero_oliver`` (polynomial) with and without the inter-group model on ``seeds``:
    per deadline, the on-time count (paper 1's objective; ``without``, ``with``,
    ``difference``) and the deadline-met rate beside it (``rate``), mean ± 95% CI of each and
    of the paired difference."""
    base = {"interference": "polynomial"}
    with_ = {**base, "intergroup": str(model_path)}
    out = []
    for dl in deadlines:
        ov: dict[str, Any] = {"tasks.deadline": int(dl)}
        if ticks is not None:
            ov["world.ticks"] = int(ticks)
        jobs = [
            EpisodeJob(scenario, ov, "guerrero_oliver", p, s) for p in (base, with_) for s in seeds
        ]
        res = run_episodes(jobs, workers)
        n = len(seeds)
        row: dict[str, Any] = {"deadline": int(dl), "seeds": list(seeds), "rate": {}}
        for metric, into in (("on_time", row), ("deadline_met_rate", row["rate"])):
            a = [r[metric] for r in res[:n]]
            b = [r[metric] for r in res[n:]]
            for key, vals in (("without", a), ("with", b), ("difference", np.subtract(b, a))):
                m, h = ci95(vals)
                into[key] = {"mean": m, "ci95": h}
        row["tasks_finished"] = {
            "without": float(np.mean([r["tasks_finished"] for r in res[:n]])),
            "with": float(np.mean([r["tasks_finished"] for r in res[n:]])),
        }
        row["mean_coalition"] = {
            "without": float(np.nanmean([r["mean_coalition"] for r in res[:n]])),
            "with": float(np.nanmean([r["mean_coalition"] for r in res[n:]])),
        }
        out.append(row)
    return out


def _pm(v: dict[str, float], digits: int = 3) -> str:
    h = v["ci95"]
    if h is not None and math.isfinite(h):
        return f"{v['mean']:.{digits}f} ± {h:.{digits}f}"
    return f"{v['mean']:.{digits}f}"


def markdown_report(model: IntergroupModel, evaluation: list[dict[str, Any]] | None) -> str:
    """The fitted coefficients, the measured factors and the with/without comparison."""
    lines = ["# Inter-group utility", "", "| feature | coefficient |", "|---|---|"]
    lines += [
        f"| {f} | {c:+.4f} |" for f, c in zip(model.features, model.coefficients, strict=True)
    ]
    q = model.source.get("fit", {})
    lines += ["", f"Fit on {q.get('rows')} objects: R² = {q.get('r2', math.nan):.3f}, "
              f"RMSE = {q.get('rmse', math.nan):.3f}.", ""]  # fmt: skip
    lines += ["| teams | distance | measured factor |", "|---|---|---|"]
    lines += [
        f"| {m['config']} | {m['distance']:g} | {m['factor']:.3f} |"
        for m in model.source.get("mean_factor", [])
    ]
    if evaluation:
        lines += [
            "",
            "`guerrero_oliver` (polynomial) on held-out seeds, on time (objects finished by "
            "their deadline, per episode) and the deadline-met rate beside it (mean ± 95% CI):",
            "",
            "| deadline | on time without | with inter-group | difference (paired) | "
            "rate without | rate with | rate difference | objects without / with | "
            "largest group without / with |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for r in evaluation:
            rate = r.get("rate", {})
            rates = " | ".join(
                _pm(rate[k]) if k in rate else "–" for k in ("without", "with", "difference")
            )
            lines.append(
                f"| {r['deadline']} | {_pm(r['without'], 1)} | {_pm(r['with'], 1)} | "
                f"{_pm(r['difference'], 1)} | {rates} | {r['tasks_finished']['without']:.1f} / "
                f"{r['tasks_finished']['with']:.1f} | {r['mean_coalition']['without']:.2f} / "
                f"{r['mean_coalition']['with']:.2f} |"
            )
        lines += ["", f"Seeds: {evaluation[0]['seeds']}."]
    return "\n".join(lines) + "\n"


def fit_intergroup(
    out: str | Path,
    teams: Iterable[Sequence[int]] = DEFAULT_TEAMS,
    distances: Iterable[float] = DEFAULT_DISTANCES,
    seeds: Sequence[int] = (0, 1),
    ticks: int = 10000,
    workers: int = 1,
    eval_seeds: Sequence[int] | None = None,
    deadlines: Sequence[int] = (900, 1200),
    eval_ticks: int | None = None,
    report: str | Path | None = None,
    table: str | Path | None = None,
    command: str | None = None,
) -> tuple[IntergroupModel, list[dict[str, Any]] | None]:
    """Measure, fit, write the model to ``out`` (and the measurements CSV to ``table``); with
    ``eval_seeds`` (disjoint from ``seeds``) compare the auction with and without it and write
    the markdown ``report``. Every file is written atomically."""
    from mrta_env.files import atomic_write_text

    seeds = [int(s) for s in seeds]
    if eval_seeds is not None:
        both = sorted(set(seeds) & {int(s) for s in eval_seeds})
        if both:
            raise ValueError(f"evaluation seeds {both} are also measurement seeds; use other seeds")
    teams = [tuple(t) for t in teams]
    distances = [float(d) for d in distances]
    df = add_factors(measure(teams, distances, seeds, ticks, workers))
    source = {
        "scenario": "deadline",
        "teams": ["+".join(map(str, t)) for t in teams],
        "distances": distances,
        "seeds": seeds,
        "ticks": int(ticks),
        "command": command,
        "date": _dt.date.today().isoformat(),
    }
    model = model_from(df, source)
    evaluation = None
    if eval_seeds is not None:
        import tempfile

        with tempfile.TemporaryDirectory(prefix="mrta-intergroup-") as folder:
            tmp = Path(folder) / "model.yaml"
            save_intergroup(model, tmp)
            evaluation = evaluate(tmp, list(eval_seeds), deadlines, eval_ticks, workers)
        model = model.model_copy(update={"source": {**model.source, "evaluation": evaluation}})
    save_intergroup(model, out)
    if table is not None:
        atomic_write_text(table, df.to_csv(index=False))
    if report is not None:
        atomic_write_text(report, markdown_report(model, evaluation))
    return model, evaluation
