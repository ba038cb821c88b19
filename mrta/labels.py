"""How results are shown: policy labels (name and the parameters that vary) and grid values."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from mrta.experiment import ExperimentConfig
from mrta.grid import PER_CELL_COLUMN
from mrta.results import layout
from mrta.teams import team_label

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["fmt_value", "grid_value_label", "is_missing", "policy_labels"]


def is_missing(v: Any) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))


def fmt_value(v: Any) -> str:
    if is_missing(v):
        return "null"
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return f"{float(v):g}"
    return str(v)


def policy_labels(df: pd.DataFrame, exp: ExperimentConfig | None = None) -> pd.Series:
    """A readable label per row: the policy name and the parameters that vary among the
    experiment's entries of that policy (``threshold_priority threshold=2, preemption=true``);
    the rows of a ``per_cell`` entry (:mod:`mrta.per_cell`), whose parameters change from cell
    to cell, are one policy: ``guerrero_oliver (tuned per cell)``, with the folder's name when
    the policy has several per-cell folders (``... (tuned per cell: guerrero_oliver-bins)``)."""
    import pandas as pd

    params, _, _ = layout(df, exp)
    params = [c for c in params if c != PER_CELL_COLUMN]
    labels = pd.Series(df["policy"].astype(str).to_numpy(), index=df.index, dtype=object)
    for name, sub in df.groupby("policy", sort=False):
        if PER_CELL_COLUMN in sub.columns:
            tuned = sub[PER_CELL_COLUMN].map(lambda v: not is_missing(v) and str(v) != "")
        else:
            tuned = pd.Series(False, index=sub.index)
        folders = list(dict.fromkeys(sub.loc[tuned, PER_CELL_COLUMN])) if tuned.any() else []
        for idx in sub.index[tuned.to_numpy()]:
            folder = sub.at[idx, PER_CELL_COLUMN]
            which = f": {Path(str(folder)).name}" if len(folders) > 1 else ""
            labels[idx] = f"{name} (tuned per cell{which})"
        plain = sub[~tuned.to_numpy()]
        varying = [c for c in params if plain[c].nunique(dropna=False) > 1]
        if not varying:
            continue
        for idx, row in plain.iterrows():
            labels[idx] = f"{name} " + ", ".join(f"{c}={fmt_value(row[c])}" for c in varying)
    return labels


def grid_value_label(key: str, value: Any) -> str:
    """How a grid value is shown in tables and legends (teams by their capacities)."""
    if key == "robots" or key.endswith(".robots"):
        label = team_label(value)
        if label:
            return label
    return fmt_value(value)
