"""Per-cell tuned parameters: a folder of ``mrta tune`` results keyed by grid cell, which an
experiment's policy entry names with ``per_cell: FOLDER`` so that at every grid point the
policy plays the parameters tuned for that cell.

The folder (written by ``mrta tune-grid``, :mod:`mrta.commands.tune_grid`)::

    FOLDER/
      cells.yaml                                  the index (:class:`CellIndex`)
      robots.0.count=10,tasks.deadline=900/       one ``mrta tune`` output per cell:
        tuned.yaml  model.yaml  study.db            the result, its model file, the study
      robots.0.count=10,tasks.deadline=1200/
      ...

**A cell** is the values of the index's ``keys`` (dotted scenario keys) at a grid point, read
from the *resolved* scenario (the experiment's scenario with its ``set`` and the point's
overrides), so a value the experiment fixes in ``set`` rather than in its grid counts too, and
``robots.0.count: 10`` matches however it was written. Keys of the experiment's grid that the
index does not list do not choose a cell. **A cell's folder name** (:func:`cell_name`) is its
``key=value`` pairs sorted by key and joined by ``,``: values as :func:`mrta.cells.cell` writes
them (``null`` for none); only numbers, booleans and plain words (``[A-Za-z0-9_.+-]``) can name a
cell.

**The parameters a cell plays** are its ``tuned.yaml``'s ``params`` (validated against the policy
on reading, :func:`learning.tuned_file.read_tuned`), with every file the tune wrote into the
cell's folder (``model: OUT/<cell>/model.yaml``) named by its place inside ``FOLDER`` (so the
folder can be moved or shipped), then the entry's own parameters (which may add parameters the
tuned files do not set, never change one they do). A ``tuned.yaml`` whose overrides give one of
the index's keys another value than its cell's (a file copied from another cell) is refused. The rows of ``results.csv`` carry those
parameters, and a ``per_cell`` column the folder (:mod:`mrta.grid`).
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from mrta.cells import cell
from mrta_env.config_errors import ConfigError, FieldErrors, validate
from mrta_env.schema import StrictModel

__all__ = [
    "INDEX_FILE",
    "INDEX_FORMAT",
    "CellEntry",
    "CellIndex",
    "cell_name",
    "cell_text",
    "resolved_value",
    "cell_values",
    "read_index",
    "write_index",
    "PerCell",
    "load_per_cell",
]

INDEX_FILE = "cells.yaml"
INDEX_FORMAT = "mrta-cells/1"
#: the characters a cell value may be written with in a folder name
_WORD = re.compile(r"[A-Za-z0-9_.+-]+")
_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z0-9_]+)*")
_Name = Annotated[str, Field(min_length=1, max_length=200)]


def _value_text(value: Any) -> str:
    text = "null" if value is None else cell(value)
    if not _WORD.fullmatch(text):
        raise ValueError(
            f"{text!r} cannot name a cell: a cell's values are numbers, booleans or plain words "
            "(letters, digits, '_', '.', '+', '-')"
        )
    return text


def cell_name(values: Mapping[str, Any]) -> str:
    """The folder name of a cell: ``key=value`` sorted by key, joined by ``,``
    (``robots.0.count=10,tasks.deadline=900``); ``ValueError`` for a value that cannot name one."""
    return ",".join(f"{k}={_value_text(values[k])}" for k in sorted(values))


def cell_text(values: Mapping[str, Any]) -> str:
    """A cell as shown in messages: ``robots.0.count=10, tasks.deadline=900``."""
    return ", ".join(
        f"{k}={'null' if values[k] is None else cell(values[k])}" for k in sorted(values)
    )


def resolved_value(scenario: Any, key: str) -> Any:
    """The value of the dotted ``key`` (``robots.0.count``) in a resolved scenario;
    ``KeyError`` if the scenario has no such key."""
    node: Any = scenario.model_dump(mode="json") if hasattr(scenario, "model_dump") else scenario
    for part in key.split("."):
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, Mapping) and part in node:
            node = node[part]
        else:
            raise KeyError(key)
    return node


def cell_values(scenario: Any, keys: Sequence[str]) -> dict[str, Any]:
    """The cell of a resolved scenario: the value of each of ``keys``."""
    return {k: resolved_value(scenario, k) for k in keys}


class CellEntry(StrictModel):
    """One tuned cell of the index."""

    values: Annotated[dict[_Name, Any], Field(min_length=1, max_length=100)]
    """The cell: each key's value in the resolved scenario."""
    folder: _Name
    """Its folder inside the per-cell folder: :func:`cell_name` of ``values``."""


class CellIndex(StrictModel):
    """``cells.yaml``: which cells a per-cell folder holds (see the module docstring)."""

    format: Literal["mrta-cells/1"]
    policy: _Name
    space: _Name
    fixed: Annotated[dict[_Name, Any], Field(max_length=100)] = {}
    """Policy parameters held fixed in every cell's study."""
    scenario: Annotated[str, Field(min_length=1, max_length=10_000)]
    set: Annotated[dict[_Name, Any], Field(max_length=1000)] = {}
    """The overrides every cell was tuned under, besides its own values."""
    keys: Annotated[list[_Name], Field(min_length=1, max_length=100)]
    cells: Annotated[list[CellEntry], Field(max_length=100_000)] = []

    @model_validator(mode="after")
    def _consistent(self) -> CellIndex:
        errors = []
        for j, key in enumerate(self.keys):
            if not _KEY.fullmatch(key) or self.keys.count(key) > 1:
                errors.append((f"keys.{j}", key, "a dotted scenario key, listed once"))
        seen: set[str] = set()
        for i, entry in enumerate(self.cells):
            if sorted(entry.values) != sorted(self.keys):
                errors.append(
                    (f"cells.{i}.values", entry.values, f"a value for each of {self.keys}")
                )
                continue
            try:
                name = cell_name(entry.values)
            except ValueError as exc:
                errors.append((f"cells.{i}.values", entry.values, str(exc)))
                continue
            if entry.folder != name:
                errors.append((f"cells.{i}.folder", entry.folder, f"the cell's name, {name!r}"))
            if name in seen:
                errors.append((f"cells.{i}", name, "the cell is listed twice"))
            seen.add(name)
        if errors:
            raise FieldErrors(errors)
        return self


def read_index(folder: str | Path) -> CellIndex:
    """Read and validate ``folder/cells.yaml``; one :class:`ConfigError` for a missing or bad
    index."""
    from mrta_env.yaml_input import read_yaml

    path = Path(folder) / INDEX_FILE
    if not path.is_file():
        raise ConfigError(
            f"per-cell folder {folder}",
            [(INDEX_FILE, str(path), "missing: not a folder written by `mrta tune-grid`")],
        )
    return validate(CellIndex, read_yaml(path, "per-cell index"), f"per-cell index {path}")


def write_index(folder: str | Path, index: CellIndex) -> None:
    """Write ``folder/cells.yaml`` atomically (cells sorted by folder name)."""
    import yaml

    from mrta.cells import plain
    from mrta_env.files import atomic_write_text

    data = index.model_dump(mode="json")
    data["cells"] = sorted(data["cells"], key=lambda c: c["folder"])
    text = (
        "# The cells of this folder, each tuned by `mrta tune` into its sub-folder (written by\n"
        "# `mrta tune-grid`; read by an experiment's `per_cell: FOLDER`).\n"
        + yaml.safe_dump(plain(data), sort_keys=False, allow_unicode=True)
    )
    atomic_write_text(Path(folder) / INDEX_FILE, text)


def _cell_params(folder: Path, entry: CellEntry, policy: str) -> dict[str, Any]:
    """A cell's tuned parameters, files the tune wrote into the cell's folder named inside
    ``folder`` (see the module docstring)."""
    from learning.tune import RESULT_FILE
    from learning.tuned_file import read_tuned

    here = folder / entry.folder
    tuned = read_tuned(here / RESULT_FILE)
    if tuned.policy != policy:
        raise ConfigError(
            f"tuned parameters {here / RESULT_FILE}",
            [("policy", tuned.policy, f"the index's policy, {policy!r}")],
        )
    wrong = [
        k
        for k, v in entry.values.items()
        if k in tuned.overrides and cell(tuned.overrides[k]) != cell(v)
    ]
    if wrong:
        raise ConfigError(
            f"tuned parameters {here / RESULT_FILE}",
            [(f"overrides.{k}", tuned.overrides[k], f"the cell's value, {cell(entry.values[k])} "
              "(the file was tuned for another cell)") for k in wrong],
        )  # fmt: skip
    params = dict(tuned.params)
    for k, v in params.items():
        if isinstance(v, str) and v and Path(v).parent.name == entry.folder:
            mine = here / Path(v).name
            if not mine.is_file():
                raise ConfigError(
                    f"tuned parameters {here / RESULT_FILE}",
                    [(f"params.{k}", v, f"the file {mine} is missing")],
                )
            params[k] = str(mine)
    return params


class PerCell:
    """A per-cell folder read once: its index and each cell's parameters, by cell name."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.index = read_index(self.folder)
        self._params: dict[str, dict[str, Any]] = {}

    @property
    def keys(self) -> list[str]:
        return list(self.index.keys)

    def cell_names(self) -> list[str]:
        return [c.folder for c in self.index.cells]

    def params(self, name: str) -> dict[str, Any] | None:
        """The parameters of the cell named ``name`` (None: the folder has no such cell)."""
        if name not in self._params:
            entry = next((c for c in self.index.cells if c.folder == name), None)
            if entry is None:
                return None
            self._params[name] = _cell_params(self.folder, entry, self.index.policy)
        return dict(self._params[name])


def load_per_cell(folder: str | Path) -> PerCell:
    """:class:`PerCell` of ``folder`` (its index read and checked now, each cell's tuned file
    when first asked for)."""
    return PerCell(folder)
