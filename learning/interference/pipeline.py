"""``fit_interference``: measure, fit and write the model, its table and figures all-or-nothing."""

from __future__ import annotations

import contextlib
import datetime as _dt
from collections.abc import Iterable, Sequence
from pathlib import Path

from baselines.interference_model import (
    PAPER_TABLE1,
    InterferenceModel,
    save_model,
)
from learning.interference.figures import write_figures
from learning.interference.fit import fit
from learning.interference.runner import (
    DEFAULT_DISTANCES,
    DEFAULT_NS,
    DEFAULT_OUT,
    DEFAULT_SEEDS,
    DEFAULT_TICKS,
    check_grid,
    measure,
)
from mrta_env.files import StagedWrites, usual_mode

# --------------------------------------------------------------------------- writing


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
    ns, distances, seeds, ticks = check_grid(ns, distances, seeds, ticks)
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
    ns, distances, seeds, ticks = check_grid(ns, distances, seeds, ticks)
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
    stage = StagedWrites()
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
