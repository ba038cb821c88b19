"""The ``mrta`` command's Typer app and what every command shares: user-error handling (one
message on stderr, exit code 2), ``--set`` parsing and bounded argument lists.

A command is a function in a module of :mod:`mrta.commands` decorated with ``@app.command()``;
:mod:`mrta.cli` imports those modules, which registers them. Inside a command, wrap the work in
``with user_errors():`` so that bad input, refused outputs and failed writes end as one message
and exit code 2, never a traceback.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator
from typing import Any

import typer
from rich.console import Console
from rich.markup import escape

__all__ = [
    "app",
    "err_console",
    "out_console",
    "UsageFailure",
    "fail",
    "user_errors",
    "parse_sets",
    "parse_int_list",
    "parse_float_list",
    "jsonable",
    "in_range",
    "SEED_MAX",
    "SEED_RANGE",
]

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="mrta-env: multi-robot task allocation with physical interference.",
)
err_console = Console(stderr=True)
out_console = Console()

#: the largest seed accepted on the command line (seeds are 0 .. 2**63 - 1)
SEED_MAX = 2**63 - 1
#: the callback of every ``--seed`` option
SEED_RANGE_TEXT = "2**63 - 1"


class UsageFailure(Exception):
    """Bad input from the user: printed without a traceback, exit code 2."""


def fail(message: str) -> None:
    """Print ``error: message`` on stderr and exit with code 2."""
    # the message is plain text: '[low, high]' or '[/path]' must not be read as rich markup
    err_console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code=2)


@contextlib.contextmanager
def user_errors(output: str | None = None) -> Iterator[None]:
    """Turn the errors a user can fix into one message and exit code 2: bad configs, policies
    and arguments (``ValueError``, ``ConfigError``, :class:`UsageFailure`), refused or failed
    sweeps (``CompareError``), and outputs that cannot be written (``OSError``: read-only,
    full disk, file-size limit; ``output`` names the option for a bare ``OSError``)."""
    from mrta.errors import CompareError
    from mrta_env.files import OutputError

    try:
        yield
    except (UsageFailure, CompareError, OutputError, ValueError) as exc:
        fail(str(exc))
    except OSError as exc:
        path = str(exc.filename or "")
        label = output or path or "output"
        if output and path and path not in output:
            label = f"{output} ({path})"
        fail(f"{label}: {exc.strerror or exc}")


def in_range(low: int, high: int, shown_high: str | None = None) -> Any:
    """A Typer option callback refusing an integer outside ``low..high``, naming the value and
    the range (``typer.Option(callback=in_range(0, SEED_MAX))``; ``None`` passes)."""

    def check(value: int | None) -> int | None:
        if value is not None and not low <= value <= high:
            raise typer.BadParameter(
                f"{value} is out of range; allowed: {low} .. {shown_high or high}"
            )
        return value

    return check


SEED_RANGE = in_range(0, SEED_MAX, SEED_RANGE_TEXT)


def parse_sets(sets: list[str]) -> dict[str, Any]:
    """``--set KEY=VALUE`` items (YAML values, read with the bounded reader of
    :mod:`mrta_env.yaml_input`) as a mapping of dotted overrides."""
    return parse_params(sets, "--set", "e.g. --set tasks.deadline=900")


def parse_params(items: list[str], option: str, example: str = "") -> dict[str, Any]:
    """Repeatable ``option KEY=VALUE`` items as a mapping, each value read as YAML with the
    bounded reader of :mod:`mrta_env.yaml_input`; else :class:`UsageFailure` naming the item."""
    from mrta_env.yaml_input import parse_yaml_value

    out: dict[str, Any] = {}
    for item in items:
        key, eq, value = item.partition("=")
        if not eq or not key.strip():
            raise UsageFailure(
                f"{option} {item!r}: expected KEY=VALUE" + (f", {example}" if example else "")
            )
        out[key.strip()] = parse_yaml_value(value, key.strip(), f"{option} value")
    return out


def parse_int_list(
    text: str, option: str, low: int, high: int, max_count: int = 10_000
) -> list[int]:
    """``"1-8"`` -> 1..8, ``"0,1,2"``, ``"1-3,5"``: each value in ``low..high`` and at most
    ``max_count`` values, checked before any list is built; else :class:`UsageFailure` naming
    ``option``, the value and what is allowed."""
    allowed = f"integers {low}..{high} or ranges like {low}-{min(high, low + 7)}, comma-separated, at most {max_count} values"
    parts = [p.strip() for p in str(text).split(",") if p.strip()]
    if not parts:
        raise UsageFailure(f"{option} {text!r}: empty list; expected {allowed}")
    spans: list[tuple[int, int]] = []
    for part in parts:
        lo, dash, hi = part.partition("-") if not part.startswith("-") else ("", "", "")
        try:
            a, b = (int(lo), int(hi)) if dash else (int(part), int(part))
        except ValueError:
            raise UsageFailure(f"{option} {text!r}: {part!r} is not an integer or a range; expected {allowed}") from None  # fmt: skip
        if not (low <= a <= high and low <= b <= high) or b < a:
            raise UsageFailure(f"{option} {text!r}: {part!r} is out of range; expected {allowed}")
        spans.append((a, b))
    if sum(b - a + 1 for a, b in spans) > max_count:
        raise UsageFailure(f"{option} {text!r}: too many values; expected {allowed}")
    return [v for a, b in spans for v in range(a, b + 1)]


def parse_float_list(
    text: str, option: str, low: float, high: float, max_count: int = 1000
) -> list[float]:
    """Comma-separated finite numbers in ``low < x <= high``, at most ``max_count`` of them."""
    allowed = (
        f"comma-separated numbers greater than {low:g} and at most {high:g}, at most {max_count}"
    )
    parts = [p.strip() for p in str(text).split(",") if p.strip()]
    if not parts:
        raise UsageFailure(f"{option} {text!r}: empty list; expected {allowed}")
    if len(parts) > max_count:
        raise UsageFailure(f"{option} {text!r}: too many values; expected {allowed}")
    out = []
    for part in parts:
        try:
            v = float(part)
        except ValueError:
            raise UsageFailure(f"{option} {text!r}: {part!r} is not a number; expected {allowed}") from None  # fmt: skip
        if not (math.isfinite(v) and low < v <= high):
            raise UsageFailure(f"{option} {text!r}: {part!r} is out of range; expected {allowed}")
        out.append(v)
    return out


def jsonable(metrics: dict[str, float]) -> dict[str, float | None]:
    """Metrics with NaN as ``None`` (strict JSON)."""
    return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in metrics.items()}
