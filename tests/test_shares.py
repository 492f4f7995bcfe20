"""Share of the clairvoyant saving (``shares.md``): exact values on hand-made results."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sapcosim.cosim.shares import bound_shares, share_interval, shares_md


def _rows(planner: str, uavs: int, costs: list[float], ok: bool = True) -> list[dict]:
    return [{"env": "bridges", "mode": "graph", "ugvs": 1, "uavs": uavs, "planner": planner,
             "rollouts": 1000, "seed": s, "cost": c, "ok": ok} for s, c in enumerate(costs)]


def test_share_is_the_ratio_of_paired_sums() -> None:
    """Savings 3 of 4 m on every seed: 75% and a degenerate interval; unequal savings weigh by
    what there was to save (sum 2 + 6 of 4 + 8 = 66.7%, not the mean of 50% and 75%)."""
    rng = np.random.default_rng(0)
    ctp, bound = np.array([10.0, 12, 14, 16]), np.array([6.0, 8, 10, 12])
    assert share_interval(ctp, ctp - 3.0, bound, rng) == pytest.approx((75.0, 75.0, 75.0))
    share, lo, hi = share_interval(np.array([10.0, 20]), np.array([8.0, 14]), np.array([6.0, 12]),
                                   rng)
    assert share == pytest.approx(100.0 * 8 / 12)
    assert 50.0 <= lo <= share <= hi <= 75.0
    assert math.isnan(share_interval(ctp, ctp, ctp, rng)[0])  # nothing to save
    # one seed: its share, and no interval (shares.md printed "100 [100, 100]")
    one = share_interval(np.array([10.0]), np.array([8.0]), np.array([6.0]), rng)
    assert one[0] == 50.0 and math.isnan(one[1]) and math.isnan(one[2])


def test_bound_shares_pairs_seeds_and_skips_failed_missions() -> None:
    df = pd.DataFrame(_rows("ctp", 0, [10, 12, 14, 16]) + _rows("clairvoyant", 0, [6, 8, 10, 12])
                      + _rows("sap-iap", 1, [7, 9, 11, 13])[:3]
                      + [{**_rows("sap-iap", 1, [0, 0, 0, 100])[3], "ok": False}])
    out = bound_shares(df)
    assert len(out) == 1
    row = out.iloc[0]
    assert (row.planner, row.uavs, row.n) == ("sap-iap", 1, 3)
    assert row.share_pct == 75.0 and row.saving_m == 3.0 and row.bound_saving_m == 4.0
    text = shares_md(out)
    assert "| 1 x 1 | SAP-IAP | 75 [75, 75] | 3 |" in text
    assert "where both reached (m): bridges: 1 UGV 4 (4 seeds)" in text


def test_the_bound_saving_line_is_over_every_seed_ctp_and_the_bound_reached() -> None:
    """Savings 4 and 12 m: the line reads their mean, 8, however few seeds the first planner of
    the table reached (the optimistic planner's only seed saves 4)."""
    df = pd.DataFrame(_rows("ctp", 0, [10, 20]) + _rows("clairvoyant", 0, [6, 8])
                      + _rows("optimistic", 0, [7, 0])[:1]
                      + [{**_rows("optimistic", 0, [7, 0])[1], "ok": False}]
                      + _rows("sap-iap", 1, [7, 10]))
    out = bound_shares(df)
    assert list(out.planner) == ["optimistic", "sap-iap"]
    assert list(out.bound_saving_m) == [4.0, 8.0] and list(out.pair_saving_m) == [8.0, 8.0]
    assert "where both reached (m): bridges: 1 UGV 8 (2 seeds)" in shares_md(out)


def test_shares_print_without_minus_zero() -> None:
    from sapcosim.cosim.shares import _fmt
    assert (_fmt(-0.2), _fmt(-0.6), _fmt(math.nan)) == ("0", "-1", "—")


def test_shares_are_rounded_once() -> None:
    """A share of 78.51% prints as 79: the table rounds the exact share, not a value already
    rounded to 78.5 (which Python's round-half-even would print as 78)."""
    df = pd.DataFrame(_rows("ctp", 0, [110.0, 110.0]) + _rows("clairvoyant", 0, [10.0, 10.0])
                      + _rows("sap-iap", 1, [110.0 - 78.51, 110.0 - 78.51]))
    out = bound_shares(df)
    assert out.iloc[0].share_pct == pytest.approx(78.51)
    assert "| 1 x 1 | SAP-IAP | 79 [79, 79] | 2 |" in shares_md(out)
