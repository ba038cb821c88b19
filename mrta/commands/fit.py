"""``mrta fit-interference``: measure group delivery in this world and fit paper 1's
interference model (learning.interference)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from mrta.app import app, in_range, out_console, parse_float_list, parse_int_list, user_errors
from mrta_env.files import check_output_path

__all__ = ["fit_interference_cmd", "MAX_ROBOTS", "MAX_DISTANCE"]

#: bounds of the measured grid, checked before anything is allocated or run
MAX_ROBOTS = 1000
MAX_DISTANCE = 1e6
MAX_SEEDS = 10_000
MAX_TICKS = 10**8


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
    ticks: Annotated[
        int, typer.Option(help="Episode length (paper 1: 40000).", callback=in_range(1, MAX_TICKS))
    ] = 40000,
    workers: Annotated[int, typer.Option(help="Worker processes.", callback=in_range(1, 1024))] = 2,
    figures_dir: Annotated[
        Path | None, typer.Option(help="Write the Fig. 2-4 analogues here.")
    ] = None,
    table: Annotated[Path | None, typer.Option(help="Write the measurements CSV here.")] = None,
    scenario: Annotated[str, typer.Option(help="Scenario to measure in.")] = "interference",
) -> None:
    """Measure group delivery against N and distance, fit paper 1's I(N) (eq. 3-4) and p(N)
    (eq. 7), and write an interference model file for `guerrero_oliver`."""
    from learning.interference import fit_interference
    from mrta_env.config import load_scenario
    from mrta_env.shipped import default_output

    with user_errors("--out"):
        if out is None:
            out = default_output("models", "interference_default", "--out")
        n_list = parse_int_list(ns, "--ns", 1, MAX_ROBOTS, max_count=MAX_ROBOTS)
        seed_list = parse_int_list(seeds, "--seeds", 0, 2**63 - 1, max_count=MAX_SEEDS)
        dists = parse_float_list(distances, "--distances", 0.0, MAX_DISTANCE)
        # every output and every measured scenario is checked before the first episode runs
        check_output_path(out, "--out", suffixes=(".yaml", ".yml"))
        if table is not None:
            check_output_path(table, "--table", suffixes=(".csv",))
        if figures_dir is not None:
            check_output_path(figures_dir, "--figures-dir", kind="folder")
        for d in dists:
            load_scenario(
                scenario,
                {"robots.0.count": max(n_list), "tasks.spawn.distance": d, "world.ticks": ticks},
            )
        model = fit_interference(
            out=out, ns=n_list, distances=dists, seeds=seed_list, ticks=ticks, workers=workers,
            figures_dir=figures_dir, table_path=table, scenario=scenario,
        )  # fmt: skip
    out_console.print(f"wrote {out}: {model.description}", highlight=False)
