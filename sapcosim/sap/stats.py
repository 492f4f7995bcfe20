"""Small statistics helpers: means with 95% confidence intervals (Student's t)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.stats import t as student_t

#: how every table and plot of the project describes its intervals
CI_NAME = "95% CI (Student's t, n - 1 degrees of freedom)"


def mean_ci95(values: list[float] | NDArray[np.float64]) -> tuple[float, float]:
    """Mean and the half-width of its 95% confidence interval: Student's t quantile with n - 1
    degrees of freedom times the standard error (the normal 1.96 is 6% too narrow at n = 20; for
    paired differences pass the differences).  ``inf`` for one value, ``nan`` for none."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return math.nan, math.nan
    if x.size == 1:
        return float(x[0]), math.inf
    q = float(student_t.ppf(0.975, x.size - 1))
    return float(x.mean()), float(q * x.std(ddof=1) / math.sqrt(x.size))
