"""``mrta tune-grid``: tune baselines once per cell of a grid (:func:`learning.tune.tune` per
cell and policy), into the per-cell folders an experiment's ``per_cell: FOLDER`` reads
(:mod:`mrta.per_cell`).

For each ``--policy NAME[:SPACE[:KEY=VALUE,...]]`` (the space of ``mrta tune``, then parameters
held fixed) and each cell of the ``--grid`` (the product of the ``KEY=V1,V2,...`` given), one
study is run on the ``--train-seeds`` (default ``tuning:0-9``, :mod:`mrta_env.seed_sets`) and
its best and default parameters are evaluated on the ``--heldout-seeds`` (default
``selection:0-9``), which also choose the best baseline of each cell; the ``evaluation`` seeds
are refused for both. Written::

    OUT/<policy>-<space>[-KEY=VALUE...]/cells.yaml        the index, updated after every cell
    OUT/<policy>-<space>[-KEY=VALUE...]/<cell>/           tuned.yaml, model.yaml, study.db
    OUT/best.yaml      per cell, the folder of OUT that did best on the held-out seeds

A campaign resumes: a cell whose ``tuned.yaml`` holds at least ``--trials`` finished trials on
the same seeds and objective is skipped, and an unfinished one continues its study (its Optuna
storage, ``<cell>/study.db``) with the trials it holds. Everything (policies, spaces, grid
values, seeds, objective, earlier indexes) is checked before any study runs.
"""

from __future__ import annotations

import itertools
import shlex
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

import typer

from mrta.app import UsageFailure, app, out_console, parse_params, parse_sets, user_errors

__all__ = [
    "BEST_FILE",
    "Target",
    "Campaign",
    "best_per_cell",
    "parse_grid",
    "parse_target",
    "plan",
    "run",
    "tune_grid_cmd",
    "write_best",
]

MAX_CELLS = 1000


@dataclass(frozen=True)
class Target:
    """A policy to tune: its search space and the parameters held fixed."""

    policy: str
    space: str
    fixed: dict[str, Any] = field(default_factory=dict)

    @property
    def folder(self) -> str:
        """``<policy>-<space>``, then ``-KEY=VALUE`` per fixed parameter (sorted)."""
        from mrta.cells import cell

        return "-".join(
            [self.policy, self.space, *(f"{k}={cell(v)}" for k, v in sorted(self.fixed.items()))]
        )


@dataclass
class Campaign:
    """A tune-grid campaign, checked in full: every (target, cell) study and its settings."""

    scenario: str
    base: dict[str, Any]
    keys: list[str]
    cells: list[dict[str, Any]]
    """Each cell's overrides, as given on the command line."""
    values: list[dict[str, Any]]
    """Each cell's values in the resolved scenario (what the index records)."""
    names: list[str]
    """Each cell's folder name (:func:`mrta.per_cell.cell_name`)."""
    targets: list[Target]
    train: list[int]
    heldout: list[int]
    trials: int
    objective: Any
    out: Path
    workers: int = 1
    bins: int = 3
    pruner: str = "median"
    sampler_seed: int = 0

    def studies(self) -> list[tuple[Target, int]]:
        """Every study: targets (outer) x cells (inner)."""
        return [(t, c) for t in self.targets for c in range(len(self.cells))]

    def cell_dir(self, target: Target, c: int) -> Path:
        return self.out / target.folder / self.names[c]

    def status(self, target: Target, c: int) -> str:
        """``done`` (its tuned.yaml holds the trials asked, on these seeds and objective),
        ``partial`` (a study or an older result is there: it continues) or ``todo``."""
        from learning.tune import RESULT_FILE
        from learning.tuned_file import read_tuned
        from mrta_env.config_errors import ConfigError

        here = self.cell_dir(target, c)
        if (here / RESULT_FILE).is_file():
            try:
                tuned = read_tuned(here / RESULT_FILE)
            except ConfigError:
                return "partial"
            if (
                tuned.trials_finished >= self.trials
                and list(tuned.train_seeds) == self.train
                and list(tuned.heldout_seeds) == self.heldout
                and tuned.objective == self.objective.describe()
            ):
                return "done"
            return "partial"
        return "partial" if (here / "study.db").exists() else "todo"

    def episodes(self) -> int:
        """At most this many episodes are left to play: per study not done, the trials times
        the training seeds and twice the held-out seeds (pruned trials play fewer)."""
        per = self.trials * len(self.train) + 2 * len(self.heldout)
        return per * sum(1 for t, c in self.studies() if self.status(t, c) != "done")


def parse_grid(items: Sequence[str]) -> dict[str, list[Any]]:
    """``--grid KEY=V1,V2,...`` items (each value read as YAML) as ``{key: values}``."""
    from mrta_env.yaml_input import parse_yaml_value

    grid: dict[str, list[Any]] = {}
    for item in items:
        key, eq, values = item.partition("=")
        key = key.strip()
        parts = [v.strip() for v in values.split(",") if v.strip()]
        if not eq or not key or not parts:
            raise UsageFailure(
                f"--grid {item!r}: expected KEY=V1,V2,... e.g. --grid tasks.deadline=600,900"
            )
        if key in grid:
            raise UsageFailure(f"--grid {item!r}: the key {key} is given twice")
        vals = [parse_yaml_value(v, key, "--grid value") for v in parts]
        grid[key] = vals
    if not grid:
        raise UsageFailure("--grid: give at least one KEY=V1,V2,... e.g. --grid tasks.deadline=900")
    return grid


def parse_target(text: str, bins: int = 3) -> Target:
    """``NAME[:SPACE[:KEY=VALUE,...]]`` as a :class:`Target` whose space exists (an empty
    SPACE: the policy's first); :class:`UsageFailure` naming ``--policy`` otherwise."""
    from learning.tune import TuneError, space

    name, _, rest = text.strip().partition(":")
    space_name, _, fixed_text = rest.partition(":")
    fixed = parse_params(
        [p for p in fixed_text.split(",") if p.strip()],
        f"--policy {text!r}",
        "e.g. --policy guerrero_oliver:bins:deadline_mode=remaining",
    )
    try:
        sp = space(name, space_name or None, bins, fixed)
    except TuneError as exc:
        raise UsageFailure(f"--policy {text!r}: {exc}") from None
    return Target(sp.policy, sp.name, fixed)


def plan(
    scenario: str,
    base: Mapping[str, Any],
    grid: Mapping[str, Sequence[Any]],
    targets: Sequence[Target],
    train: Sequence[int],
    heldout: Sequence[int],
    trials: int,
    objective: Any,
    out: Path,
    workers: int = 1,
    bins: int = 3,
    pruner: str = "median",
    sampler_seed: int = 0,
) -> Campaign:
    """Check a campaign in full (before any study runs) and return it: every cell gives a
    valid scenario and a cell name, no two cells or targets coincide, the seeds are disjoint
    and none is an evaluation seed, and an index already in OUT was written for the same
    scenario, overrides, keys, policy, space and fixed parameters."""
    from learning.tune import check_sampler_seed, check_seeds
    from learning.tune.study import pruner_of
    from mrta.per_cell import cell_name, cell_values
    from mrta_env.config import ConfigError, load_scenario
    from mrta_env.seed_sets import SEED_SETS

    if trials < 1:
        raise UsageFailure(f"--trials {trials}: must be >= 1")
    check_sampler_seed(sampler_seed, workers, "--sampler-seed")
    pruner_of(pruner)
    tr, ho = check_seeds(train, heldout)
    for flag, seeds in (("--train-seeds", tr), ("--heldout-seeds", ho)):
        bad = [s for s in seeds if s in SEED_SETS["evaluation"]]
        if bad:
            raise UsageFailure(
                f"{flag}: {bad[:5]} are evaluation seeds ({SEED_SETS['evaluation'].describe()}), "
                "which choose nothing; tune on the tuning seeds and hold out selection seeds"
            )
    names_seen = [t.folder for t in targets]
    dup = sorted({n for n in names_seen if names_seen.count(n) > 1})
    if dup:
        raise UsageFailure(f"--policy: {', '.join(dup)} given more than once")
    keys = list(grid)
    combos = list(itertools.product(*grid.values()))
    if len(combos) > MAX_CELLS:
        raise UsageFailure(f"--grid: {len(combos)} cells; at most {MAX_CELLS}")
    cells, values, names = [], [], []
    for combo in combos:
        point = dict(zip(keys, combo, strict=True))
        try:
            cfg = load_scenario(scenario, {**base, **point})
        except ConfigError as exc:
            raise UsageFailure(f"--grid cell {point}: {exc}") from None
        vals = cell_values(cfg, keys)
        try:
            name = cell_name(vals)
        except ValueError as exc:
            raise UsageFailure(f"--grid cell {point}: {exc}") from None
        if name in names:
            raise UsageFailure(f"--grid: two cells are the same scenario ({name})")
        cells.append(point)
        values.append(vals)
        names.append(name)
    campaign = Campaign(
        scenario, dict(base), keys, cells, values, names, list(targets), tr, ho, int(trials),
        objective, Path(out), int(workers), int(bins), pruner, int(sampler_seed),
    )  # fmt: skip
    for t in targets:
        _check_index(campaign, t)
    return campaign


def _index_of(campaign: Campaign, target: Target) -> Any:
    """The index of ``target``'s folder as this campaign would write it (no cells yet)."""
    from mrta.cells import plain
    from mrta.per_cell import INDEX_FORMAT, CellIndex

    return CellIndex(
        format=INDEX_FORMAT, policy=target.policy, space=target.space, fixed=plain(target.fixed),
        scenario=campaign.scenario, set=plain(campaign.base), keys=sorted(campaign.keys),
    )  # fmt: skip


def _check_index(campaign: Campaign, target: Target) -> None:
    """Refuse an index already in the target's folder that another campaign wrote."""
    from mrta.per_cell import INDEX_FILE, read_index

    folder = campaign.out / target.folder
    if not (folder / INDEX_FILE).exists():
        return
    old = read_index(folder)
    new = _index_of(campaign, target)
    what = ("policy", "space", "fixed", "scenario", "set", "keys")
    diffs = [
        f"{k}: {getattr(old, k)!r} there, {getattr(new, k)!r} now"
        for k in what
        if getattr(old, k) != getattr(new, k)
    ]
    if diffs:
        raise UsageFailure(
            f"{folder / INDEX_FILE} holds cells tuned under other settings ({'; '.join(diffs)}); "
            "choose another --out, or run with the settings it was written with"
        )


def _add_cell(campaign: Campaign, target: Target, c: int) -> None:
    """Record cell ``c`` in the target's index (written atomically)."""
    from mrta.cells import plain
    from mrta.per_cell import INDEX_FILE, CellEntry, read_index, write_index

    folder = campaign.out / target.folder
    index = read_index(folder) if (folder / INDEX_FILE).exists() else _index_of(campaign, target)
    entry = CellEntry(values=plain(campaign.values[c]), folder=campaign.names[c])
    cells = [e for e in index.cells if e.folder != entry.folder] + [entry]
    write_index(folder, index.model_copy(update={"cells": cells}))


def run(campaign: Campaign, progress: bool = True, command: str | None = None) -> dict:
    """Run every study not done (a progress bar over the studies) and return
    ``{(target folder, cell name): result}`` of every study (the tuned.yaml content). Each
    target's folder is locked while its cells run (:func:`mrta_env.files.folder_lock`), so two
    campaigns may tune different policies into one OUT at once, never the same one."""
    from tqdm import tqdm

    from learning.tune import RESULT_FILE, tune
    from mrta_env.files import folder_lock
    from mrta_env.yaml_input import read_yaml

    results: dict[tuple[str, str], dict[str, Any]] = {}
    studies = campaign.studies()
    done = sum(1 for t, c in studies if campaign.status(t, c) == "done")
    with tqdm(
        total=len(studies), initial=done, unit="cell", desc="tune-grid", disable=not progress,
        file=sys.stderr,
    ) as bar:  # fmt: skip
        for t in campaign.targets:
            with folder_lock(campaign.out / t.folder, "tune-grid folder"):
                _check_index(campaign, t)
                for c in range(len(campaign.cells)):
                    here = campaign.cell_dir(t, c)
                    if campaign.status(t, c) != "done":
                        bar.set_postfix_str(f"{t.folder} {campaign.names[c]}", refresh=True)
                        tune(
                            t.policy, t.space, campaign.scenario,
                            {**campaign.base, **campaign.cells[c]}, campaign.train,
                            campaign.heldout, campaign.trials, None, None, here,
                            campaign.workers, campaign.pruner, campaign.bins,
                            campaign.sampler_seed, campaign.objective, False, command=command,
                            fixed=t.fixed,
                        )  # fmt: skip
                        bar.update(1)
                    _add_cell(campaign, t, c)
                    results[(t.folder, campaign.names[c])] = read_yaml(
                        here / RESULT_FILE, "tuned parameters"
                    )  # bounded: a cell's folder may come from elsewhere
    return results


#: per cell, the per-cell folder of OUT that did best on the held-out seeds (:func:`write_best`)
BEST_FILE = "best.yaml"


def best_per_cell(campaign: Campaign) -> dict[str, dict[str, Any]]:
    """Per cell of the campaign, every per-cell folder of OUT tuned under the same scenario,
    ``--set``, grid keys, held-out seeds and objective that holds the cell (this campaign's
    targets and those other campaigns wrote), with its tuned parameters' held-out objective
    mean, and the best of them (the objective's direction respected; a tie goes to the folder
    name first in order): the baseline of the cell chosen on the selection seeds."""
    from learning.tune import RESULT_FILE
    from learning.tuned_file import read_tuned
    from mrta.per_cell import INDEX_FILE, read_index
    from mrta_env.config_errors import ConfigError

    sign = -1.0 if campaign.objective.minimize else 1.0
    scores: dict[str, dict[str, float]] = {name: {} for name in campaign.names}
    for index_file in sorted(campaign.out.glob(f"*/{INDEX_FILE}")):
        folder = index_file.parent
        try:
            index = read_index(folder)
        except ConfigError:
            continue
        if (index.scenario, index.set, sorted(index.keys)) != (
            campaign.scenario, campaign.base, sorted(campaign.keys),
        ):  # fmt: skip
            continue
        for entry in index.cells:
            if entry.folder not in scores:
                continue
            try:
                tuned = read_tuned(folder / entry.folder / RESULT_FILE)
            except ConfigError:
                continue
            mean = (
                tuned.heldout.tuned["objective"].mean
                if "objective" in tuned.heldout.tuned
                else None
            )
            if (
                list(tuned.heldout_seeds) == campaign.heldout
                and tuned.objective == campaign.objective.describe()
                and mean is not None
            ):
                scores[entry.folder][folder.name] = float(mean)
    out = {}
    for name, by in scores.items():
        ranked = sorted(by.items(), key=lambda kv: (-sign * kv[1], kv[0]))
        out[name] = {"best": ranked[0][0] if ranked else None, "heldout": dict(ranked)}
    return out


def write_best(campaign: Campaign) -> dict[str, dict[str, Any]]:
    """Write ``OUT/best.yaml`` (:func:`best_per_cell`) atomically and return its cells."""
    import yaml

    from mrta_env.files import atomic_write_text

    best = best_per_cell(campaign)
    data = {
        "objective": campaign.objective.describe(),
        "heldout_seeds": list(campaign.heldout),
        "scenario": campaign.scenario,
        "set": campaign.base,
        "cells": best,
    }
    text = (
        "# Per cell, the per-cell folder whose tuned parameters did best on the held-out\n"
        "# (selection) seeds, and each folder's held-out objective mean (`mrta tune-grid`).\n"
        + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    )
    atomic_write_text(campaign.out / BEST_FILE, text)
    return best


@app.command("tune-grid")
def tune_grid_cmd(
    policy: Annotated[
        list[str],
        typer.Option(
            help="Policy to tune, NAME[:SPACE[:KEY=VALUE,...]] (the space of `mrta tune`, then "
            "parameters held fixed), e.g. guerrero_oliver:bins, threshold_priority, cfla:eq2; "
            "repeatable."
        ),
    ],
    grid: Annotated[
        list[str],
        typer.Option(
            help="A grid key and its values KEY=V1,V2,... (the cells are their product), e.g. "
            "tasks.deadline=600,900,1200,1500; repeatable."
        ),
    ],
    scenario: Annotated[str, typer.Option(help="Preset name or YAML file.")] = "deadline",
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted scenario override of every cell KEY=VALUE."),
    ] = None,
    train_seeds: Annotated[
        str, typer.Option(help="Seeds of the trials (a seed set or seeds).")
    ] = "tuning:0-9",
    heldout_seeds: Annotated[
        str,
        typer.Option(
            help="Seeds the best and the default parameters are evaluated on, which choose the "
            "best policy of a cell."
        ),
    ] = "selection:0-9",
    trials: Annotated[int, typer.Option(help="Finished trials of each cell's study.")] = 50,
    objective: Annotated[
        str, typer.Option(help="Metric to maximise, or on_time (tasks finished by their deadline).")
    ] = "on_time",
    minimize: Annotated[bool, typer.Option(help="Minimise --objective instead.")] = False,
    out: Annotated[Path, typer.Option(help="Output folder.")] = Path("runs/tune-grid"),
    workers: Annotated[int, typer.Option(help="Processes working on each study.", min=1)] = 1,
    pruner: Annotated[str, typer.Option(help="median, halving or none.")] = "median",
    bins: Annotated[int, typer.Option(help="Distances of the bins space (1..7).")] = 3,
    sampler_seed: Annotated[int, typer.Option(help="Seed of the TPE sampler.")] = 0,
    dry_run: Annotated[
        bool, typer.Option(help="Print the studies, their state and the episodes; run nothing.")
    ] = False,
    progress: Annotated[bool, typer.Option(help="Show a progress bar over the cells.")] = True,
) -> None:
    """Tune each policy once per cell of a grid (`mrta tune` per cell) into
    OUT/<policy>-<space>/<cell>/, indexed by OUT/<policy>-<space>/cells.yaml: the per-cell
    folders an experiment's `per_cell: FOLDER` plays. Resumable; cells already tuned are
    skipped."""
    from learning.tune import Objective
    from mrta.commands.learning import _check_metric, _seeds
    from mrta_env.files import check_output_path

    with user_errors():
        base = parse_sets(set_ or [])
        targets = [parse_target(p, bins) for p in policy]
        cells = parse_grid(grid)
        obj = Objective(objective, minimize=minimize)
        _check_metric(scenario, base, objective)
        check_output_path(out, "--out", kind="folder")
        campaign = plan(
            scenario, base, cells, targets, _seeds("--train-seeds", train_seeds),
            _seeds("--heldout-seeds", heldout_seeds), trials, obj, out, workers, bins, pruner,
            sampler_seed,
        )  # fmt: skip
        if dry_run:
            _print_plan(campaign, train_seeds, heldout_seeds)
            return
        results = run(
            campaign, progress, "mrta tune-grid " + " ".join(shlex.quote(a) for a in sys.argv[2:])
        )
        best = write_best(campaign)
    _print_results(campaign, results, best)


def _print_plan(campaign: Campaign, train_text: str, heldout_text: str) -> None:
    c = campaign
    studies = c.studies()
    lines = [
        f"tune-grid: {len(c.targets)} policies x {len(c.cells)} cells = {len(studies)} studies "
        f"into {c.out}",
        f"scenario {c.scenario}" + (f", set {c.base}" if c.base else ""),
        f"trials on {train_text} ({len(c.train)} seeds: {c.train[0]}..{c.train[-1]}); held out "
        f"{heldout_text} ({len(c.heldout)} seeds: {c.heldout[0]}..{c.heldout[-1]})",
        f"objective {c.objective.describe()}; {c.trials} trials per study; {c.workers} worker(s)",
    ]
    for t, i in studies:
        lines.append(f"  {t.folder:<40} {c.names[i]:<50} {c.status(t, i)}")
    lines.append(
        f"episodes: at most {c.episodes():,} (per study to run: {c.trials} trials x "
        f"{len(c.train)} seeds + 2 x {len(c.heldout)} held-out seeds; pruned trials play fewer)"
    )
    out_console.print("\n".join(lines), highlight=False, soft_wrap=True)


def _print_results(
    campaign: Campaign, results: Mapping[tuple[str, str], Any], best: Mapping[str, Any]
) -> None:
    lines = []
    for t in campaign.targets:
        lines.append(f"{campaign.out / t.folder}:")
        for name in campaign.names:
            h = results[(t.folder, name)]["heldout"]
            d = h["difference"]
            lines.append(
                f"  {name:<50} held out: tuned {h['tuned']['objective']['mean']:.3f}, default "
                f"{h['default']['objective']['mean']:.3f}, difference {d['mean']:+.3f}"
                + (f" ± {d['ci95']:.3f}" if d["ci95"] is not None else "")
            )
    lines.append(f"best on the held-out seeds, per cell ({campaign.out / BEST_FILE}):")
    lines += [f"  {name:<50} {b['best']}" for name, b in best.items()]
    out_console.print("\n".join(lines), highlight=False, soft_wrap=True)
