"""Confidence intervals: Student's t with n - 1 degrees of freedom."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from sapcosim.sap.stats import mean_ci95


@pytest.mark.parametrize("n", [2, 5, 20, 50])
def test_the_interval_is_scipys_student_t_interval(n: int) -> None:
    x = np.random.default_rng(n).normal(100.0, 15.0, n)
    m, half = mean_ci95(x)
    lo, hi = stats.t.interval(0.95, n - 1, loc=x.mean(), scale=stats.sem(x))
    assert m == pytest.approx(x.mean())
    assert m - half == pytest.approx(lo) and m + half == pytest.approx(hi)


def test_twenty_seeds_are_wider_than_the_normal_approximation() -> None:
    """At 20 seeds t(0.975, 19) = 2.093: 6.8% wider than 1.96."""
    x = np.arange(20, dtype=float)
    _, half = mean_ci95(x)
    assert half / (1.96 * x.std(ddof=1) / math.sqrt(20)) == pytest.approx(2.093024 / 1.96,
                                                                             rel=1e-6)


def test_degenerate_samples() -> None:
    assert mean_ci95([7.0]) == (7.0, math.inf)
    m, half = mean_ci95([])
    assert math.isnan(m) and math.isnan(half)
