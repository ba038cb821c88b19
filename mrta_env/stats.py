"""Statistics of episode metrics over seeds: the one 95% interval every report uses (the
runner's summaries and figures, and the learning tools)."""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

__all__ = ["ci95"]


def ci95(values: Iterable[float]) -> tuple[float, float]:
    """Mean and 95% confidence half-width (Student t, n - 1 degrees of freedom) of the finite
    values; ``(nan, nan)`` without values, half-width NaN with one, 0 when all are equal."""
    from scipy import stats

    a = np.asarray([float(v) for v in values], dtype=float)
    a = a[np.isfinite(a)]
    if a.size == 0:
        return math.nan, math.nan
    mean = float(a.mean())
    if a.size == 1:
        return mean, math.nan
    sem = float(a.std(ddof=1)) / math.sqrt(a.size)
    return mean, float(stats.t.ppf(0.975, a.size - 1) * sem)
