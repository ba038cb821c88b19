"""``mrta bench``: speed against references measured in the same run (docs/benchmarks.md)."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from mrta.app import app

__all__ = ["bench"]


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
