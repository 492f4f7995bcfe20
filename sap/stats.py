"""Small statistics helpers: means with 95% confidence intervals."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray


def mean_ci95(values: list[float] | NDArray[np.float64]) -> tuple[float, float]:
    """Mean and the half-width of its 95% confidence interval (normal approximation)."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return math.nan, math.nan
    if x.size == 1:
        return float(x[0]), math.inf
    return float(x.mean()), float(1.96 * x.std(ddof=1) / math.sqrt(x.size))
