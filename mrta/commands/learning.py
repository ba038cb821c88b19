"""``mrta tune``, ``mrta fit-intergroup``, ``mrta compare-planner``: the learning commands
(:mod:`learning.tune`, :mod:`learning.intergroup`, :mod:`learning.planner`)."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path
from typing import Annotated

import typer

from mrta.app import (
    UsageFailure,
    app,
    out_console,
    parse_int_list,
    parse_params,
    parse_sets,
    user_errors,
)
from mrta_env.files import check_output_path

__all__ = ["tune_cmd", "fit_intergroup_cmd", "compare_planner_cmd"]

MAX_SEEDS = 10_000


@app.command("tune")
def tune_cmd(
    policy: Annotated[
        str,
        typer.Argument(
            help="Policy to tune: guerrero_oliver, threshold_priority, response_threshold, "
            "bertsekas, edf, cfla, ccf, cts."
        ),
    ] = "guerrero_oliver",
    space: Annotated[
        str | None,
        typer.Option(
            help="Search space: bins or power (guerrero_oliver); eq2 or model (edf, cfla, ccf, cts); main (the others)."
        ),
    ] = None,
    scenario: Annotated[str, typer.Option(help="Preset name or YAML file.")] = "deadline",
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted scenario override KEY=VALUE; repeatable."),
    ] = None,
    train_seeds: Annotated[
        str,
        typer.Option(
            help="Seeds tuned on: a seed set (tuning, tuning:0-9; mrta_env.seed_sets) or seeds "
            "like 2000000-2000009."
        ),
    ] = "tuning:0-9",
    heldout_seeds: Annotated[
        str,
        typer.Option(
            help="Seeds the result is evaluated on (disjoint from the train seeds), e.g. "
            "selection:0-9."
        ),
    ] = "selection:0-9",
    trials: Annotated[
        int, typer.Option(help="Finished trials the study should hold (resumes add the rest).")
    ] = 50,
    storage: Annotated[
        str | None,
        typer.Option(
            help="Optuna storage: sqlite:///FILE, a database URL or a path (default OUT/study.db)."
        ),
    ] = None,
    study: Annotated[
        str | None, typer.Option(help="Study name (default POLICY-SPACE-SCENARIO).")
    ] = None,
    out: Annotated[
        Path | None, typer.Option(help="Output folder (default runs/tune/POLICY).")
    ] = None,
    workers: Annotated[int, typer.Option(help="Processes working on the study.", min=1)] = 1,
    pruner: Annotated[str, typer.Option(help="median, halving or none.")] = "median",
    bins: Annotated[int, typer.Option(help="Distances of the bins space (1..7).")] = 3,
    sampler_seed: Annotated[int, typer.Option(help="Seed of the TPE sampler.")] = 0,
    objective: Annotated[
        str | None,
        typer.Option(
            help="Metric to optimise, or on_time (tasks finished by their deadline); default: "
            "deadline_met_rate, tie-break tasks_finished."
        ),
    ] = None,
    minimize: Annotated[bool, typer.Option(help="Minimise --objective instead.")] = False,
    progress: Annotated[bool, typer.Option(help="Show a progress bar.")] = True,
    param: Annotated[
        list[str] | None,
        typer.Option(
            "--param",
            help="Policy parameter held fixed KEY=VALUE (not searched), e.g. "
            "deadline_mode=remaining; repeatable.",
        ),
    ] = None,
) -> None:
    """Tune a baseline's parameters with Optuna on training seeds; evaluate the best on
    held-out seeds; write OUT/tuned.yaml (and OUT/model.yaml for guerrero_oliver)."""
    from learning.tune import Objective, check_sampler_seed, storage_url, tune

    with user_errors():
        check_sampler_seed(sampler_seed, workers, "--sampler-seed")
        if storage is not None:  # refused before anything runs, naming the option
            storage_url(storage, "--storage")
        overrides = parse_sets(set_ or [])
        fixed = parse_params(param or [], "--param", "e.g. --param deadline_mode=remaining")
        train = _seeds("--train-seeds", train_seeds)
        held = _seeds("--heldout-seeds", heldout_seeds)
        if trials < 1:
            raise UsageFailure(f"--trials {trials}: must be >= 1")
        obj = None
        if objective is not None:
            obj = Objective(objective, minimize=minimize)
            _check_metric(scenario, overrides, objective)
        out_dir = out if out is not None else Path("runs") / "tune" / policy
        check_output_path(out_dir, "--out", kind="folder")
        result = tune(
            policy, space, scenario, overrides, train, held, trials, storage, study, out_dir,
            workers, pruner, bins, sampler_seed, obj, progress,
            command="mrta tune " + " ".join(shlex.quote(a) for a in sys.argv[2:]), fixed=fixed,
        )  # fmt: skip
    h = result["heldout"]
    out_console.print(
        f"best trial {result['trial']} (train {result['train_value']:.4f}); held-out seeds "
        f"{heldout_seeds}: tuned {h['tuned']['objective']['mean']:.4f}, default "
        f"{h['default']['objective']['mean']:.4f}, difference {h['difference']['mean']:+.4f} "
        f"± {h['difference']['ci95'] or float('nan'):.4f}\nspec: {result['spec']}\n"
        f"wrote {out_dir}/tuned.yaml",
        highlight=False,
    )


def _seeds(flag: str, text: str) -> list[int]:
    """The seeds of a seed argument: explicit seeds or a named set (:mod:`mrta_env.seed_sets`)."""
    from mrta_env.seed_sets import parse_seeds

    return parse_seeds(text, flag, max_count=MAX_SEEDS)


def _check_metric(scenario, overrides, metric: str) -> None:
    import mrta_env

    env = mrta_env.parallel_env(scenario, **overrides)
    env.reset(seed=0)
    names = list(env.unwrapped.metrics())
    env.close()
    from learning.tune import DERIVED

    if metric not in names and metric not in DERIVED:
        allowed = ", ".join([*DERIVED, *names])
        raise UsageFailure(f"--objective {metric!r}: not a metric; allowed: {allowed}")


@app.command("fit-intergroup")
def fit_intergroup_cmd(
    out: Annotated[Path, typer.Option(help="Model file to write (YAML).")] = Path(
        "configs/models/intergroup_default.yaml"
    ),
    teams: Annotated[
        str, typer.Option(help="Team layouts, ';'-separated, sizes '+'-joined: 3;3+3;3+3+3.")
    ] = "2;3;4;5;3+3;2+4;5+3;2+2+2;3+3+3;2+2+2+2",
    distances: Annotated[
        str, typer.Option(help="Object-depot distances (ring spawn).")
    ] = "150,250,350",
    seeds: Annotated[str, typer.Option(help="Measurement seeds, e.g. 0-1.")] = "0-1",
    ticks: Annotated[int, typer.Option(help="Ticks per measurement episode.", min=100)] = 10000,
    workers: Annotated[int, typer.Option(help="Worker processes.", min=1)] = 2,
    eval_seeds: Annotated[
        str | None,
        typer.Option(help="Held-out seeds to compare the auction with and without the model."),
    ] = None,
    deadlines: Annotated[str, typer.Option(help="Deadlines of the comparison.")] = "900,1200",
    eval_ticks: Annotated[
        int | None, typer.Option(help="Episode length of the comparison (default the preset's).")
    ] = None,
    report: Annotated[Path | None, typer.Option(help="Write a markdown report here.")] = None,
    table: Annotated[Path | None, typer.Option(help="Write the measurements CSV here.")] = None,
) -> None:
    """Measure how groups sharing the depot slow each other, fit the inter-group model
    (guerrero_oliver's intergroup=FILE) and optionally compare the auction with and without it."""
    from learning.intergroup import fit_intergroup

    with user_errors():
        layouts = []
        for part in filter(None, (p.strip() for p in teams.split(";"))):
            try:
                layouts.append(tuple(int(s) for s in part.split("+")))
            except ValueError:
                raise UsageFailure(
                    f"--teams {teams!r}: {part!r} is not '+'-joined team sizes like 3+3"
                ) from None
        if not layouts:
            raise UsageFailure("--teams: give at least one layout")
        check_output_path(out, "--out", suffixes=(".yaml", ".yml"))
        if report is not None:
            check_output_path(report, "--report", suffixes=(".md",))
        if table is not None:
            check_output_path(table, "--table", suffixes=(".csv",))
        try:
            dists = [float(d) for d in distances.split(",") if d.strip()]
        except ValueError:
            raise UsageFailure(
                f"--distances {distances!r}: expected numbers, comma-separated"
            ) from None
        if not dists or min(dists) <= 0:
            raise UsageFailure(f"--distances {distances!r}: give positive distances")
        model, evaluation = fit_intergroup(
            out, layouts, dists, _seeds("--seeds", seeds), ticks, workers,
            None if eval_seeds is None else _seeds("--eval-seeds", eval_seeds),
            parse_int_list(deadlines, "--deadlines", 1, 10**8, max_count=100), eval_ticks, report, table,
            command="mrta fit-intergroup " + " ".join(shlex.quote(a) for a in sys.argv[2:]),
        )  # fmt: skip
    coefs = ", ".join(
        f"{f} {c:+.4f}" for f, c in zip(model.features, model.coefficients, strict=True)
    )
    out_console.print(f"wrote {out}: {coefs}", highlight=False)
    if report is not None:
        out_console.print(f"wrote {report}", highlight=False)


@app.command("compare-planner")
def compare_planner_cmd(
    seeds: Annotated[str, typer.Option(help="Episode seeds, e.g. 100-103.")] = "100-103",
    deadlines: Annotated[str, typer.Option(help="Deadlines, comma-separated.")] = "900,1200",
    horizon: Annotated[
        int | None, typer.Option(help="Ticks per rollout (default: the task deadline).", min=1)
    ] = None,
    offsets: Annotated[
        str, typer.Option(help="Candidate sizes around the auction's.")
    ] = "-1,0,1,2",
    ticks: Annotated[
        int | None, typer.Option(help="Episode length (default the preset's).", min=1)
    ] = None,
    workers: Annotated[int, typer.Option(help="Episodes run at once.", min=1)] = 2,
    report: Annotated[Path | None, typer.Option(help="Write the markdown table here.")] = None,
) -> None:
    """Play rollout_planner and guerrero_oliver on the same deadline episodes; print deadline
    met (mean ± 95% CI), the paired difference and the planner's compute per decision."""
    from learning.planner import compare, markdown_report
    from mrta_env.files import atomic_write_text

    with user_errors():
        try:
            offs = [int(o) for o in offsets.split(",") if o.strip()]
        except ValueError:
            raise UsageFailure(
                f"--offsets {offsets!r}: expected integers, comma-separated"
            ) from None
        if 0 not in offs:
            raise UsageFailure(f"--offsets {offsets!r}: must contain 0 (the auction's choice)")
        if report is not None:
            check_output_path(report, "--report", suffixes=(".md",))
        rows = compare(
            _seeds("--seeds", seeds), parse_int_list(deadlines, "--deadlines", 1, 10**8, max_count=100),
            horizon, tuple(offs), ticks, workers,
        )  # fmt: skip
    text = markdown_report(rows, horizon, offs)
    if report is not None:
        atomic_write_text(report, text)
    print(text)
