"""An experiment as a results table: :class:`Sweep` owns its grid points, policies with every
parameter, episodes, the columns of ``results.csv``, and the key of a row.

``mrta compare`` builds one ``Sweep`` and asks it everything about the table; the module
functions below (:func:`episodes`, :func:`result_columns`, ...) are the same facts for callers
that hold only an experiment.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from mrta.cells import cell
from mrta.experiment import ExperimentConfig, load_experiment
from mrta_env.config import ConfigError

__all__ = [
    "Episode",
    "FIXED_COLUMNS",
    "MODEL_COLUMN",
    "PER_CELL_COLUMN",
    "SEED_COLUMN",
    "Sweep",
    "Variant",
    "as_experiment",
    "episodes",
    "grid_columns",
    "param_columns",
    "policy_key",
    "policy_params",
    "result_columns",
]

#: the first two columns of results.csv, and the one between the grid keys and the metrics
FIXED_COLUMNS = ("experiment", "policy")
SEED_COLUMN = "seed"
#: the column after the policy parameters: the hash of the files the row's policy read (its
#: model and tuned files; :func:`mrta.provenance.model_digest`), empty when it read none
MODEL_COLUMN = "model_sha256"
#: the column (before ``model_sha256``, in an experiment with a ``per_cell`` policy entry only)
#: that names the per-cell folder a row's parameters came from (:mod:`mrta.per_cell`); empty for
#: the rows of the other entries
PER_CELL_COLUMN = "per_cell"


def policy_key(policy: str, params: Iterable[tuple[str, Any]]) -> str:
    """The policy part of an episode key: ``"random(seed=0)"`` (every parameter, as its cell)."""
    return f"{policy}(" + ", ".join(f"{k}={cell(v)}" for k, v in params) + ")"


def _key(
    policy: str, params: Iterable[tuple[str, str]], point: Iterable[tuple[str, str]], seed: str
) -> str:
    g = ", ".join(f"{k}={v}" for k, v in point)
    return f"{policy_key(policy, params)} | {g} | seed={seed}"


@dataclass(frozen=True)
class Episode:
    """One run: a grid point, a policy with all its parameters, and a seed.

    ``key`` is a stable string naming exactly the episode's key columns in ``results.csv``,
    e.g. ``"random(seed=0) | tasks.deadline=900 | seed=3"`` (every parameter of the policy, then
    every grid key, then the seed; an empty value is ``None``); two episodes are the same run
    iff their keys are equal.
    """

    policy: str
    params: tuple[tuple[str, Any], ...]
    """Every parameter of the policy (the experiment's values, else the defaults), in the
    policy's signature order."""
    point: tuple[tuple[str, Any], ...]
    """The grid point: dotted overrides applied after the experiment's ``set``."""
    seed: int
    key: str
    per_cell: str | None = None
    """The per-cell folder the parameters came from (:mod:`mrta.per_cell`), or None."""

    @property
    def policy_key(self) -> str:
        """The policy with every parameter: ``"random(seed=0)"`` (:func:`policy_key`)."""
        return policy_key(self.policy, self.params)

    @property
    def param_dict(self) -> dict[str, Any]:
        return dict(self.params)

    @property
    def overrides(self) -> dict[str, Any]:
        return dict(self.point)

    def __hash__(self) -> int:
        return hash(self.key)


def as_experiment(experiment: Any) -> ExperimentConfig:
    if isinstance(experiment, ExperimentConfig):
        return experiment
    return load_experiment(experiment)


@dataclass(frozen=True, eq=False)
class Variant:
    """A policy of a sweep as it runs: one per listed entry, or, for an entry with
    ``per_cell``, one per cell of the grid (:mod:`mrta.per_cell`)."""

    index: int
    """The entry's index in the experiment's ``policies``."""
    name: str
    params: dict[str, Any]
    """Every parameter (the entry's or the cell's values, else the defaults)."""
    given: dict[str, Any]
    """The parameters the policy is built with (the entry's, and the cell's tuned ones)."""
    per_cell: str | None = None
    cell: str | None = None
    """The cell's folder name inside ``per_cell``."""

    @property
    def key(self) -> str:
        """:func:`policy_key` of the variant."""
        return policy_key(self.name, self.params.items())


def _resolved(exp: ExperimentConfig, points: Sequence[Mapping[str, Any]]) -> list[Any]:
    """The resolved scenario at every grid point (``set``, then the point)."""
    from mrta_env.config import load_scenario

    base = load_scenario(exp.scenario, exp.set)
    return [load_scenario(base, dict(p)) for p in points]


def _variants(
    exp: ExperimentConfig, points: Sequence[Mapping[str, Any]]
) -> tuple[list[Variant], list[list[int]]]:
    """Every variant, and per grid point the variant each listed entry plays there; unknown
    names or parameters, and per-cell folders without a cell of the grid, raise one
    :class:`ConfigError` naming ``policies.<i>``."""
    import baselines
    from mrta.per_cell import cell_name, cell_text, cell_values, load_per_cell

    registry = baselines.available()
    variants: list[Variant] = []
    at: list[list[int]] = [[-1] * len(exp.policies) for _ in points]
    errors: list[tuple[str, Any, str]] = []
    scenarios: list[Any] | None = None
    for i, spec in enumerate(exp.policies):
        if spec.name not in registry:
            errors.append(
                (
                    f"policies.{i}.name",
                    spec.name,
                    f"unknown policy; available: {', '.join(registry)}",
                )
            )
            continue
        defaults = registry[spec.name]
        bad = [k for k in spec.params if k not in defaults]
        for k in bad:
            listed = ", ".join(f"{p}={v!r}" for p, v in defaults.items()) or "none"
            errors.append(
                (
                    f"policies.{i}.{k}",
                    spec.params[k],
                    f"{spec.name} has no such parameter; parameters: {listed}",
                )
            )
        if bad:
            continue
        if spec.per_cell is None:
            variants.append(Variant(i, spec.name, {**defaults, **spec.params}, dict(spec.params)))
            for row in at:
                row[i] = len(variants) - 1
            continue
        where = f"policies.{i}.per_cell"
        try:
            pc = load_per_cell(spec.per_cell)
            if pc.index.policy != spec.name:
                raise ConfigError(
                    f"per-cell folder {spec.per_cell}",
                    [("policy", pc.index.policy, f"tuned files of {spec.name}")],
                )
            if scenarios is None:
                scenarios = _resolved(exp, points)
            by_cell: dict[str, int] = {}
            missing: list[str] = []
            for j, scenario in enumerate(scenarios):
                try:
                    values = cell_values(scenario, pc.keys)
                except KeyError as exc:
                    raise ConfigError(
                        f"per-cell index of {spec.per_cell}",
                        [("keys", pc.keys, f"{exc.args[0]} is not a key of the scenario")],
                    ) from None
                try:
                    name = cell_name(values)
                except ValueError:
                    name = None
                if name not in by_cell:
                    params = pc.params(name) if name is not None else None
                    if params is None:
                        missing.append(cell_text(values))
                        continue
                    for k, v in spec.params.items():
                        known = any(e[0] == f"policies.{i}.{k}" for e in errors)
                        if k in params and params[k] != v and not known:
                            errors.append(
                                (f"policies.{i}.{k}", v,
                                 f"the per-cell tuned files set {k} ({name}: {params[k]!r}); "
                                 "leave it out of the entry")
                            )  # fmt: skip
                    given = {**params, **spec.params}
                    variants.append(
                        Variant(i, spec.name, {**defaults, **given}, given, spec.per_cell, name)
                    )
                    by_cell[name] = len(variants) - 1
                at[j][i] = by_cell[name]
            if missing:
                have = ", ".join(pc.cell_names()) or "none"
                errors.append(
                    (where, spec.per_cell,
                     f"no tuned file for the cell {'; '.join(dict.fromkeys(missing))} of this "
                     f"experiment's grid (cells keyed by {', '.join(pc.keys)}); the folder has "
                     f"the cells: {have}. Tune the missing cells (`mrta tune-grid`), or leave "
                     "them out of the grid")
                )  # fmt: skip
        except ConfigError as exc:
            errors.append((where, spec.per_cell, str(exc).replace("\n", ";")))
    if errors:
        raise ConfigError(f"experiment '{exp.name}'", errors)
    return variants, at


class Sweep:
    """An experiment as a results table (see :mod:`mrta.compare` for the file).

    ``Sweep(exp, metric_names)`` validates the policies (unknown names or parameters raise
    :class:`ConfigError` naming ``policies.<i>``) and owns:

    * ``points``: every grid point (the experiment's ``points`` x ``grid``), as dotted overrides;
    * ``variants``: every policy as it runs (:class:`Variant`): one per listed entry, and for
      an entry with ``per_cell`` (:mod:`mrta.per_cell`) one per cell of the grid, playing that
      cell's tuned parameters (a grid point without a tuned cell raises :class:`ConfigError`
      naming ``policies.<i>.per_cell``, the cell and the cells the folder has);
    * ``policies``: ``(name, every parameter with its value)`` per variant (the experiment's
      or the cell's values, else the defaults of ``baselines.available()``);
    * ``episodes``: grid points (outer) x listed entries x seeds (inner), each with its key
      (a per-cell entry's key ends with ``per_cell=FOLDER``);
    * the columns: ``grid_columns``, ``param_columns`` (parameter -> column; a name already
      used by another column becomes ``policy.<name>``), ``per_cell`` when an entry has one
      (:data:`PER_CELL_COLUMN`), ``header``;
    * the key of a row (:meth:`row_key`, :meth:`row_policy_key`) and the cells of a new one
      (:meth:`row`).
    """

    def __init__(self, exp: ExperimentConfig, metric_names: Sequence[str] = ()):
        self.exp = exp
        self.points: list[dict[str, Any]] = exp.grid_points()
        self.variants, self._at = _variants(exp, self.points)
        self.policies = [(v.name, v.params) for v in self.variants]
        self.per_cell = any(v.per_cell for v in self.variants)
        self.grid_columns = _grid_keys(self.points)
        self._param_names = {name: list(params) for name, params in self.policies}
        self._set_columns(metric_names)

    def _set_columns(self, metric_names: Sequence[str]) -> None:
        self.metric_names = list(metric_names)
        extra = [PER_CELL_COLUMN] if self.per_cell else []
        taken = {*FIXED_COLUMNS, SEED_COLUMN, MODEL_COLUMN, *extra, *self.grid_columns,
                 *metric_names}  # fmt: skip
        self.param_columns: dict[str, str] = {}
        for _, params in self.policies:
            for name in params:
                if name not in self.param_columns:
                    self.param_columns[name] = f"policy.{name}" if name in taken else name
        self.header = [
            *FIXED_COLUMNS,
            *self.param_columns.values(),
            *extra,
            MODEL_COLUMN,
            *self.grid_columns,
            SEED_COLUMN,
            *self.metric_names,
        ]

    def with_metrics(self, metric_names: Sequence[str]) -> Sweep:
        """The same sweep with the metric columns ``metric_names`` (the env's metrics, known
        once its scenario is resolved); its episodes are not worked out again."""
        new = copy.copy(self)
        new._set_columns(metric_names)
        return new

    @cached_property
    def episodes(self) -> list[Episode]:
        """Every episode; an experiment that lists the same run twice (a repeated seed or
        policy) raises :class:`ConfigError`."""
        out: list[Episode] = []
        seen: set[str] = set()
        for j, point in enumerate(self.points):
            pcells = [(k, cell(point.get(k))) for k in self.grid_columns]
            for i, vi in enumerate(self._at[j]):
                v = self.variants[vi]
                name, params = v.name, v.params
                kcells = [(k, cell(val)) for k, val in params.items()]
                if v.per_cell is not None:
                    kcells.append((PER_CELL_COLUMN, cell(v.per_cell)))
                for seed in self.exp.seeds:
                    key = _key(name, kcells, pcells, cell(int(seed)))
                    if key in seen:
                        raise ConfigError(
                            f"experiment '{self.exp.name}'",
                            [
                                (
                                    f"policies.{i}",
                                    {"name": name, **params},
                                    f"the run {key!r} is listed twice (a repeated policy or seed)",
                                )
                            ],
                        )
                    seen.add(key)
                    out.append(
                        Episode(name, tuple(params.items()), tuple(point.items()), int(seed), key,
                                v.per_cell)
                    )  # fmt: skip
        return out

    def policy_keys(self) -> list[str]:
        """The key of each variant (:attr:`policies`), in order (:func:`policy_key`)."""
        return [v.key for v in self.variants]

    def row_key(self, row: Mapping[str, str]) -> str | None:
        """The episode key of a results.csv row (None if its policy is not one of the
        experiment's)."""
        names = self._param_names.get(row["policy"])
        if names is None:
            return None
        kcells = [(n, row[self.param_columns[n]]) for n in names]
        if self.per_cell and row.get(PER_CELL_COLUMN):
            kcells.append((PER_CELL_COLUMN, row[PER_CELL_COLUMN]))
        return _key(
            row["policy"],
            kcells,
            [(k, row[k]) for k in self.grid_columns],
            row[SEED_COLUMN],
        )

    def row_policy_key(self, row: Mapping[str, str]) -> str:
        """The policy key of a row of one of the experiment's policies."""
        names = self._param_names[row["policy"]]
        return policy_key(row["policy"], [(n, row[self.param_columns[n]]) for n in names])

    def row(self, ep: Episode, metrics: Mapping[str, float], model: str) -> list[str]:
        """The cells of ``ep``'s row, in header order (``model``: its policy's model hash)."""
        cells = {
            "experiment": self.exp.name,
            "policy": ep.policy,
            MODEL_COLUMN: model,
            SEED_COLUMN: cell(ep.seed),
            PER_CELL_COLUMN: cell(ep.per_cell),
        }
        cells.update({self.param_columns[k]: cell(v) for k, v in ep.params})
        cells.update({k: cell(ep.overrides.get(k)) for k in self.grid_columns})
        cells.update({k: cell(float(v)) for k, v in metrics.items()})
        return [cells.get(c, "") for c in self.header]


# ---------------------------------------------------------------- the same facts, by experiment


def _grid_keys(points: Iterable[Mapping[str, Any]]) -> list[str]:
    return list(dict.fromkeys(k for point in points for k in point))


def grid_columns(exp: ExperimentConfig) -> list[str]:
    """The dotted grid keys, in order (the union over the grid points): :attr:`Sweep.grid_columns`
    without building the policies."""
    return _grid_keys(exp.grid_points())


def policy_params(exp: ExperimentConfig) -> list[tuple[str, dict[str, Any]]]:
    """:attr:`Sweep.policies` of ``exp`` (one per variant: per cell for a ``per_cell`` entry)."""
    return Sweep(exp).policies


def param_columns(exp: ExperimentConfig, metric_names: Sequence[str] = ()) -> dict[str, str]:
    """:attr:`Sweep.param_columns` of ``exp``."""
    return Sweep(exp, metric_names).param_columns


def result_columns(exp: ExperimentConfig, metric_names: Sequence[str]) -> list[str]:
    """The header of ``results.csv`` for ``exp`` (:attr:`Sweep.header`)."""
    return Sweep(exp, metric_names).header


def episodes(exp: ExperimentConfig | str | Path | Mapping[str, Any]) -> list[Episode]:
    """Every episode of ``exp`` (:attr:`Sweep.episodes`): grid points (outer) x policies x
    seeds (inner); an experiment that lists the same run twice raises :class:`ConfigError`."""
    return Sweep(as_experiment(exp)).episodes
