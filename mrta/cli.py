"""The ``mrta`` command line: run an episode, list presets and policies, benchmark.

Every bad input (scenario file, override, policy, argument) ends with one message on stderr and
exit code 2; nothing is written half-way (files are written to a temporary name and renamed).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Annotated, Any

import typer
import yaml
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from mrta_env.files import atomic_write
from mrta_env.yaml_input import parse_yaml_value

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="mrta-env: multi-robot task allocation with physical interference.",
)
err_console = Console(stderr=True)
out_console = Console()


class UsageFailure(Exception):
    """Bad input from the user: printed without a traceback, exit code 2."""


def _fail(message: str) -> None:
    # the message is plain text: '[low, high]' or '[/path]' must not be read as rich markup
    err_console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code=2)


def _parse_sets(sets: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for item in sets:
        key, eq, value = item.partition("=")
        if not eq or not key.strip():
            raise UsageFailure(f"--set {item!r}: expected KEY=VALUE, e.g. --set tasks.deadline=900")
        out[key.strip()] = parse_yaml_value(value, key.strip(), "--set value")
    return out


def _jsonable(metrics: dict[str, float]) -> dict[str, float | None]:
    return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in metrics.items()}


def run_episode(
    scenario: str,
    policy: str = "greedy_nearest",
    seed: int = 0,
    overrides: dict[str, Any] | None = None,
    render_path: Path | None = None,
    max_frames: int = 300,
    progress: bool = True,
    max_cycles: int | None = None,
) -> dict[str, float]:
    """Run one episode of ``scenario`` with ``policy`` (``NAME[:k=v,...]``); return its metrics.

    With ``render_path`` an animated GIF of at most ``max_frames`` frames is written there.
    """
    import imageio.v3 as iio
    from tqdm import tqdm

    import baselines
    import mrta_env

    name, params = baselines.parse_policy_spec(policy)
    pol = baselines.make(name, **params)
    render_mode = "rgb_array" if render_path else None
    env = mrta_env.parallel_env(
        scenario, render_mode=render_mode, max_cycles=max_cycles, **(overrides or {})
    )
    ticks = env.config.world.ticks
    frames = []
    every = max(1, ticks // max_frames)
    env.reset(seed=seed)
    pol.reset(env)
    next_frame = 0
    with tqdm(
        total=ticks, unit="tick", disable=not progress, file=sys.stderr, leave=False,
        desc=f"{env.config.name} / {name}",
    ) as bar:  # fmt: skip
        while env.agents:
            tick = env.unwrapped.world.tick
            if render_path and tick >= next_frame and len(frames) < max_frames:
                frames.append(env.render())
                next_frame = tick + every
            _, _, _, _, infos = env.step(pol.act(env))
            bar.update(env.unwrapped.world.tick - tick)
    if render_path:
        frames.append(env.render())
        fps = env.metadata["render_fps"] // 3

        def write(tmp: str) -> None:
            iio.imwrite(tmp, frames, extension=".gif", duration=int(1000 / fps), loop=0)

        atomic_write(render_path, write)
    metrics = env.unwrapped.metrics()
    env.close()
    return metrics


@app.command()
def run(
    scenario: Annotated[str, typer.Argument(help="Preset name (see `mrta presets`) or YAML file.")],
    policy: Annotated[
        str, typer.Option("--policy", "-p", help="NAME[:k=v,...]; see `mrta policies`.")
    ] = "greedy_nearest",
    seed: Annotated[int, typer.Option(help="Episode seed (fixes the whole episode).")] = 0,
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted override KEY=VALUE (YAML value); repeatable."),
    ] = None,
    render: Annotated[
        Path | None, typer.Option(help="Write an animated GIF of the episode here.")
    ] = None,
    max_cycles: Annotated[
        int | None, typer.Option(help="Stop after this many env steps.", min=1)
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the metrics as JSON.")] = False,
    progress: Annotated[bool, typer.Option(help="Show a progress bar.")] = True,
) -> None:
    """Run one episode and print its metrics."""
    from mrta_env.config import ConfigError

    try:
        overrides = _parse_sets(set_ or [])
        if render is not None and render.suffix.lower() != ".gif":
            raise UsageFailure(f"--render {render}: the file must end in .gif")
        if render is not None and render.is_dir():
            raise UsageFailure(f"--render {render}: is a directory, expected a .gif file name")
        metrics = run_episode(
            scenario, policy, seed, overrides, render, progress=progress and not as_json,
            max_cycles=max_cycles,
        )  # fmt: skip
    except (ConfigError, UsageFailure, ValueError) as exc:
        _fail(str(exc))
    except OSError as exc:  # e.g. --render into a folder that cannot be written
        _fail(f"--render {render}: {exc.strerror or exc}" if render is not None else str(exc))
    if as_json:
        print(json.dumps(_jsonable(metrics), indent=2, allow_nan=False))
        return
    table = Table(title=f"{scenario} · {policy} · seed {seed}")
    table.add_column("metric")
    table.add_column("value", justify="right")
    for k, v in metrics.items():
        table.add_row(k, "—" if math.isnan(v) else f"{v:.4g}")
    out_console.print(table)
    if render is not None:
        out_console.print(f"wrote {render}")


@app.command()
def presets() -> None:
    """List the shipped scenario presets."""
    from mrta_env.config import load_scenario, preset_names

    table = Table(title="scenario presets")
    table.add_column("name")
    table.add_column("robots", justify="right")
    table.add_column("description")
    for name in preset_names():
        cfg = load_scenario(name)
        table.add_row(name, str(cfg.n_robots), " ".join(cfg.description.split()))
    out_console.print(table)


@app.command()
def policies() -> None:
    """List the registered policies and their parameters."""
    import baselines

    table = Table(title="policies (use --policy NAME:k=v,...)")
    table.add_column("name")
    table.add_column("parameters (defaults)")
    for name, params in baselines.available().items():
        table.add_row(name, ", ".join(f"{k}={v!r}" for k, v in params.items()) or "—")
    out_console.print(table)


@app.command()
def compare(
    experiment: Annotated[
        str, typer.Argument(help="Experiment name (configs/experiments/) or YAML file.")
    ],
    out: Annotated[Path | None, typer.Option(help="Output folder (default runs/NAME).")] = None,
    workers: Annotated[int, typer.Option(help="Episodes run at once.", min=1)] = 2,
    backend: Annotated[
        str, typer.Option(help="local (process pool) or ray (RAY_ADDRESS for a cluster).")
    ] = "local",
    resume: Annotated[bool, typer.Option(help="Skip the episodes already in results.csv.")] = False,
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted scenario override KEY=VALUE; repeatable."),
    ] = None,
    progress: Annotated[bool, typer.Option(help="Show a progress bar.")] = True,
) -> None:
    """Run an experiment's grid x policies x seeds; write results.csv, summary.md, figures/."""
    from mrta.compare import CompareError
    from mrta.compare import compare as run_compare
    from mrta.experiment import load_experiment
    from mrta_env.config import ConfigError

    if backend not in ("local", "ray"):
        _fail(f"--backend {backend!r}: allowed: local, ray")
    try:
        overrides = _parse_sets(set_ or [])
        exp = load_experiment(experiment)
        out_dir = out if out is not None else Path("runs") / exp.name
        run_compare(
            exp, out_dir, workers=workers, backend=backend, resume=resume, progress=progress,
            overrides=overrides,
        )  # fmt: skip
    except (ConfigError, CompareError, UsageFailure, ValueError) as exc:
        _fail(str(exc))
    out_console.print(f"wrote {out_dir}/results.csv, summary.md and figures/", highlight=False)


@app.command()
def reproduce(
    paper: Annotated[
        str,
        typer.Argument(help="interference, deadline, priorities, dynamic_assignment or all."),
    ],
    quick: Annotated[
        bool, typer.Option(help="Fewer seeds, ticks and points: minutes, indicative only.")
    ] = False,
    out: Annotated[Path, typer.Option(help="Output folder.")] = Path("runs/reproduce"),
    workers: Annotated[int, typer.Option(help="Episodes run at once.", min=1)] = 2,
    progress: Annotated[bool, typer.Option(help="Show progress bars.")] = True,
) -> None:
    """Run a paper's experiments and write OUT/REPORT.md with our numbers beside the paper's."""
    from mrta.compare import CompareError
    from mrta.reproduce import PAPERS
    from mrta.reproduce import reproduce as run_reproduce
    from mrta_env.config import ConfigError

    if paper != "all" and paper not in PAPERS:
        _fail(f"unknown paper {paper!r}; choose one of: {', '.join(PAPERS)}, all")
    try:
        report = run_reproduce(paper, out, quick=quick, workers=workers, progress=progress)
    except (ConfigError, CompareError, ValueError) as exc:
        _fail(str(exc))
    print(report.read_text())
    out_console.print(f"wrote {report}", highlight=False)


@app.command("fit-interference")
def fit_interference_cmd(
    out: Annotated[
        Path | None,
        typer.Option(
            help="Model file to write (YAML). Default: the shipped default model of a source "
            "checkout (configs/models/interference_default.yaml, read by model=default); "
            "required for an installed wheel."
        ),
    ] = None,
    ns: Annotated[str, typer.Option(help="Robot counts N, e.g. 1-8 or 1,2,4,8.")] = "1-8",
    distances: Annotated[
        str, typer.Option(help="Object-depot distances, comma-separated.")
    ] = "138,184,247,282,329,359,399",
    seeds: Annotated[str, typer.Option(help="Episode seeds, e.g. 0-2.")] = "0-2",
    ticks: Annotated[int, typer.Option(help="Episode length (paper 1: 40000).", min=1)] = 40000,
    workers: Annotated[int, typer.Option(help="Worker processes.", min=1)] = 2,
    figures_dir: Annotated[
        Path | None, typer.Option(help="Write the Fig. 2-4 analogues here.")
    ] = None,
    table: Annotated[Path | None, typer.Option(help="Write the measurements CSV here.")] = None,
    scenario: Annotated[str, typer.Option(help="Scenario to measure in.")] = "interference",
) -> None:
    """Measure group delivery against N and distance, fit paper 1's I(N) (eq. 3-4) and p(N)
    (eq. 7), and write an interference model file for `guerrero_oliver`."""
    from learning.interference import fit_interference, parse_int_list
    from mrta_env.config import ConfigError
    from mrta_env.shipped import default_output

    try:
        if out is None:
            out = default_output("models", "interference_default", "--out")
        dists = [float(d) for d in distances.split(",") if d.strip()]
        if not dists:
            raise UsageFailure("--distances: give at least one distance")
        model = fit_interference(
            out=out, ns=parse_int_list(ns), distances=dists, seeds=parse_int_list(seeds),
            ticks=ticks, workers=workers, figures_dir=figures_dir, table_path=table,
            scenario=scenario,
        )  # fmt: skip
    except (ConfigError, UsageFailure, ValueError) as exc:
        _fail(str(exc))
    out_console.print(f"wrote {out}: {model.description}", highlight=False)


@app.command("calibrate-world")
def calibrate_world_cmd(
    out: Annotated[
        Path, typer.Option(help="Write the best parameters and their gap to Table 1 here (YAML).")
    ] = Path("calibration.yaml"),
    trials: Annotated[
        int, typer.Option(help="Trials in the study (stored ones count).", min=1)
    ] = 40,
    seeds: Annotated[str, typer.Option(help="Episode seeds of each trial, e.g. 0 or 0-2.")] = "0",
    ticks: Annotated[int, typer.Option(help="Episode length of each trial.", min=1000)] = 16000,
    workers: Annotated[int, typer.Option(help="Worker processes.", min=1)] = 2,
    storage: Annotated[
        str | None, typer.Option(help="Optuna storage URL (e.g. sqlite:///calibrate.db) to resume.")
    ] = None,
    study_name: Annotated[str, typer.Option(help="Study name in the storage.")] = "calibrate-world",
) -> None:
    """Search the world's open parameters (robot radius, avoidance gains and ranges, depot and
    object size, reach; C = 2 and V = 3 stay the paper's) so that paper 1 §5.1's group delivery
    matches Table 1 (see learning/calibrate.py)."""
    from learning.calibrate import calibrate_world
    from learning.interference import parse_int_list
    from mrta_env.files import atomic_write_text

    if out.is_dir() or not out.parent.is_dir():
        _fail(f"--out {out}: must be a file in an existing folder")
    try:
        result = calibrate_world(
            trials=trials, seeds=parse_int_list(seeds), ticks=ticks, workers=workers,
            storage=storage, study_name=study_name,
        )  # fmt: skip
    except (UsageFailure, ValueError) as exc:
        _fail(str(exc))
    gap = result.gap
    doc = {
        **result.as_dict(),
        "ticks": ticks,
        "seeds": parse_int_list(seeds),
        "gap_to_table1": {
            f"N={int(n)}": {f"{d:g}": round(float(gap.loc[n, d]), 4) for d in gap.columns}
            for n in gap.index
        },
    }
    atomic_write_text(out, yaml.safe_dump(doc, sort_keys=False))
    out_console.print(
        f"wrote {out}: RMS gap to Table 1 {result.rms_gap:.4f} after {result.trials} trials",
        highlight=False,
    )


@app.command()
def bench(
    as_json: Annotated[bool, typer.Option("--json", help="Print the figures as JSON.")] = False,
    quick: Annotated[
        bool, typer.Option(help="Small sizes (a smoke run, not for the docs).")
    ] = False,
) -> None:
    """Measure speed against references taken in the same run (see docs/benchmarks.md)."""
    from mrta.bench import format_report, run_benchmarks

    results = run_benchmarks(quick=quick, progress=not as_json)
    if as_json:
        print(json.dumps(results, indent=2, default=str))
    else:
        print(format_report(results))


def main() -> None:
    """Console entry point (``mrta``)."""
    try:
        app()
    except UsageFailure as exc:  # pragma: no cover - raised inside commands and handled there
        err_console.print(f"error: {exc}")
        sys.exit(2)


if __name__ == "__main__":
    main()
