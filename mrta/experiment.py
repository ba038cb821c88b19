"""The experiment schema: a sweep over a scenario (dotted overrides, a grid, explicit points),
policies and seeds, validated in full before anything runs.

``load_experiment`` checks the file itself and that every grid point gives a valid scenario;
an error about a scenario key is reported under the experiment key that caused it
(``grid.tasks.deadline``, ``points.1.robots``, ``set.world.ticks``).
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from mrta_env.config import (
    MISSING,
    ConfigError,
    FieldErrors,
    StrictModel,
    load_scenario,
    read_named,
    validate,
)
from mrta_env.config_errors import shown
from mrta_env.schema import Whole
from mrta_env.seed_sets import parse_seeds
from mrta_env.shipped import shipped_names

__all__ = [
    "PER_CELL_KEY",
    "PolicySpec",
    "ExperimentConfig",
    "load_experiment",
    "experiment_names",
]

#: largest seed (numpy's generators take any non-negative integer; CSV readers want int64)
MAX_SEED = 2**63 - 1
#: most scenario points (explicit points x grid combinations): each is validated up front
MAX_POINTS = 10_000
#: most episodes (points x policies x seeds)
MAX_RUNS = 1_000_000
#: an experiment name: it names the default output folder runs/NAME, so it is one name, not a
#: path: no '/' or '\\', no control character, not starting with '.' (so not '.' or '..')
#: or with a space, nor ending with a space
NAME_RE = re.compile(r"[^./\\\s][^/\\\x00-\x1f\x7f]*(?<!\s)", re.DOTALL)


def _non_finite(value: Any, key: str) -> list[tuple[str, Any, str]]:
    """Every nan / inf float inside ``value`` (lists and mappings searched), by dotted key."""
    if isinstance(value, float) and not math.isfinite(value):
        return [(key, value, "must be a finite number (not nan or inf)")]
    if isinstance(value, (list, tuple)):
        return [e for i, v in enumerate(value) for e in _non_finite(v, f"{key}.{i}")]
    if isinstance(value, Mapping):
        return [e for k, v in value.items() for e in _non_finite(v, f"{key}.{k}")]
    return []


#: the key of a policy entry that names a folder of per-cell tuned files (:mod:`mrta.per_cell`)
PER_CELL_KEY = "per_cell"


class PolicySpec(BaseModel):
    """A policy of an experiment: a registered baseline name and its parameters; optionally
    ``per_cell: FOLDER``, a folder of tuned parameters keyed by grid cell (:mod:`mrta.per_cell`:
    at each grid point the policy plays that cell's tuned parameters)."""

    model_config = ConfigDict(extra="allow", frozen=True)
    name: str

    @property
    def params(self) -> dict[str, Any]:
        """The parameters the entry gives (``per_cell`` is not one)."""
        return {k: v for k, v in (self.model_extra or {}).items() if k != PER_CELL_KEY}

    @property
    def per_cell(self) -> str | None:
        """The folder of per-cell tuned files the entry names, or None."""
        return (self.model_extra or {}).get(PER_CELL_KEY)


class ExperimentConfig(StrictModel):
    """A sweep: a scenario, a grid of dotted overrides, policies and seeds."""

    name: Annotated[str, Field(min_length=1, max_length=200)]
    description: str = ""
    scenario: str
    set: dict[str, Any] = {}
    """Dotted overrides applied to the scenario before the grid."""
    grid: dict[str, Annotated[list[Any], Field(min_length=1)]] = {}
    points: list[dict[str, Any]] = []
    """Explicit points (dotted overrides that vary together, e.g. robots and tasks), each
    crossed with the grid."""
    policies: Annotated[list[PolicySpec], Field(min_length=1)]
    seeds: Annotated[list[Annotated[Whole, Field(ge=0, le=MAX_SEED)]], Field(min_length=1)]
    reference: Whole | str | None = None
    """The policy the summary's paired differences are taken against: an index into
    ``policies`` or the name of exactly one of them (default: the first listed)."""

    @field_validator("seeds", mode="before")
    @classmethod
    def _seed_set(cls, seeds: Any) -> Any:
        """``seeds: evaluation:0-15`` (a named seed set, :mod:`mrta_env.seed_sets`) or a list."""
        if isinstance(seeds, str):
            return parse_seeds(seeds, "seeds", max_count=MAX_RUNS)
        return seeds

    @field_validator("name")
    @classmethod
    def _a_name(cls, name: str) -> str:
        if not NAME_RE.fullmatch(name):
            raise ValueError(
                "an experiment name is a name, not a path (it names the output folder "
                "runs/NAME): no '/' or '\\', no control characters, not starting with '.' "
                "(so not '..') and no space at either end"
            )
        return name

    @model_validator(mode="after")
    def _checks(self) -> ExperimentConfig:
        errors = []
        if self.reference is not None and self.reference_index() is None:
            names = [p.name for p in self.policies]
            errors.append(
                ("reference", self.reference,
                 f"an index 0..{len(names) - 1} into policies, or the name of exactly one of "
                 f"them ({', '.join(n for n in names if names.count(n) == 1) or 'none unique'})")
            )  # fmt: skip
        for i, spec in enumerate(self.policies):
            for k, v in spec.params.items():
                errors += _non_finite(v, f"policies.{i}.{k}")
            extra = spec.model_extra or {}
            folder = extra.get(PER_CELL_KEY)
            if PER_CELL_KEY in extra and not (isinstance(folder, str) and folder.strip()):
                errors.append(
                    (f"policies.{i}.{PER_CELL_KEY}", folder,
                     "a folder of per-cell tuned files (written by `mrta tune-grid`), as text")
                )  # fmt: skip
        points = max(len(self.points), 1) * math.prod(len(v) for v in self.grid.values())
        runs = points * len(self.policies) * len(self.seeds)
        if points > MAX_POINTS:
            errors.append(
                ("grid", {k: len(v) for k, v in self.grid.items()},
                 f"{points} scenario points (points x grid values); at most {MAX_POINTS}")
            )  # fmt: skip
        elif runs > MAX_RUNS:
            errors.append(
                ("seeds", len(self.seeds),
                 f"{runs} episodes (points x policies x seeds); at most {MAX_RUNS}")
            )  # fmt: skip
        if errors:
            raise FieldErrors(errors)
        return self

    def reference_index(self) -> int | None:
        """The index into ``policies`` of the reference policy (None: ``reference`` names no
        single policy)."""
        ref = self.reference
        if ref is None:
            return 0
        if isinstance(ref, bool):
            return None
        if isinstance(ref, int):
            return ref if 0 <= ref < len(self.policies) else None
        found = [i for i, p in enumerate(self.policies) if p.name == ref]
        return found[0] if len(found) == 1 else None

    def grid_points(self) -> list[dict[str, Any]]:
        """Every point × every combination of the grid, as dotted overrides (one empty dict
        when there is neither)."""
        keys = list(self.grid)
        product = [
            dict(zip(keys, combo, strict=True)) for combo in itertools.product(*self.grid.values())
        ]
        if not self.points:
            return product
        return [{**p, **g} for p in self.points for g in product]


def experiment_names() -> list[str]:
    """Names of the shipped experiments (``configs/experiments/*.yaml``)."""
    return shipped_names("experiments")


def load_experiment(experiment: str | Path | Mapping[str, Any]) -> ExperimentConfig:
    """Build a validated :class:`ExperimentConfig`; every grid point must give a valid scenario."""
    if isinstance(experiment, Mapping):
        data, source = dict(experiment), "experiment"
    else:
        data, source = read_named(experiment, "experiments", "experiment")
    exp = validate(ExperimentConfig, data, source)
    try:
        plain = load_scenario(exp.scenario)
    except ConfigError as err:
        raise ConfigError(source, _blame(err, {}, "scenario", exp.scenario)) from None
    try:
        base = load_scenario(plain, exp.set)
    except ConfigError as err:
        raise ConfigError(source, _blame(err, exp.set, "set", exp.set)) from None
    errors: list[tuple[str, Any, str]] = []
    for i, point in enumerate(exp.points or [{}]):
        try:
            at_point = load_scenario(base, point)
        except ConfigError as err:
            errors += [e for e in _blame(err, point, f"points.{i}", point) if e not in errors]
            continue
        for combo in ExperimentConfig.grid_points(exp.model_copy(update={"points": []})):
            try:
                load_scenario(at_point, combo)
            except ConfigError as err:
                errors += [e for e in _blame(err, combo, "grid", combo) if e not in errors]
    if errors:
        raise ConfigError(source, errors)
    return exp


def _blame(
    err: ConfigError, overrides: Mapping[str, Any], prefix: str, value: Any
) -> list[tuple[str, Any, str]]:
    """Re-key a scenario's errors under the experiment key that caused them: ``<prefix>.<key>``
    for the override the error is about, else ``prefix`` itself with ``value``."""
    out = []
    for key, val, why in err.errors:
        related = [
            k for k in overrides if key == k or key.startswith(f"{k}.") or k.startswith(f"{key}.")
        ]
        if not related and len(overrides) == 1:
            related = list(overrides)  # e.g. a grid over world.arena that leaves the depot outside
        detail = f"{key or '<top level>'}{'' if val is MISSING else f' = {shown(val)}'}: {why}"
        if related:
            k = max(related, key=len)
            out.append((f"{prefix}.{k}", overrides[k], why if key == k else detail))
        else:
            out.append((prefix, value, why if key == prefix else detail))
    return out
