"""``benchmarks/quality_checks.py``: issue 16's targets read off hand-made results."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from sapcosim.cosim.report import cell_table
from sapcosim.cosim.shares import bound_shares
from tests.helpers import benchmark


def _frame(costs: dict[tuple[str, int], list[float]], ugvs: int = 1) -> pd.DataFrame:
    rows = [{"env": "bridges", "mode": "graph", "ugvs": ugvs, "uavs": uavs, "planner": planner,
             "rollouts": 1000, "seed": s, "cost": c, "ok": True, "error": None,
             "plan_time_mean_s": 0.1, "ap_time_mean_s": 0.0, "decisions": 3}
            for (planner, uavs), values in costs.items() for s, c in enumerate(values)]
    return pd.DataFrame(rows)


# CTP 100 m and the bound 50 m on each of three seeds: 150 m to save in all
CELL = {("ctp", 0): [100.0, 100.0, 100.0], ("clairvoyant", 0): [50.0, 50.0, 50.0],
        ("sap-iap", 1): [54.0, 55.0, 56.0],     # saves 135 m: 90%
        ("sap-liap", 1): [59.0, 60.0, 61.0],    # 120 m: 80%, 10 points below SAP-IAP
        ("sap-dap", 1): [69.0, 70.0, 71.0],     # 90 m: 60%
        ("sap", 1): [99.0, 101.0, 103.0]}       # -3 m: -2%, reduction -1 ± 5% (not worse)


def test_share_targets_name_the_cells_that_miss_them() -> None:
    lines = benchmark("quality_checks").share_checks(bound_shares(_frame(CELL)))
    assert lines[0] == "- sap-iap at its floor (85% 1 UGV, 80% 2-3 UGVs): 1 of 1 cells"
    assert lines[1] == ("- sap-liap at its floor (85% 1 UGV, 80% 2-3 UGVs): 0 of 1 cells; not in "
                        "bridges 1x1 (80)")
    assert lines[2] == ("- sap-liap within 2 points of sap-iap: 0 of 1 cells; not in bridges 1x1 "
                        "(80 vs 90)")
    assert lines[3:] == ["- sap-iap > sap-dap: 1 of 1 cells", "- sap-dap > sap: 1 of 1 cells"]


def test_the_floor_is_80_percent_with_several_ugvs() -> None:
    lines = benchmark("quality_checks").share_checks(bound_shares(_frame(CELL, ugvs=2)))
    assert lines[1] == "- sap-liap at its floor (85% 1 UGV, 80% 2-3 UGVs): 1 of 1 cells"


def test_ctp_checks_tell_better_from_not_worse() -> None:
    """SAP's reductions -1%, -1%, -3%... of CTP's mean: its CI straddles 0, so it is not better
    than CTP and not worse either; a planner that drives further on every seed is worse."""
    lines = benchmark("quality_checks").ctp_checks(cell_table(_frame(CELL)))
    assert lines[0].startswith("- sap: CI of the reduction against CTP above 0: 0 of 1 cells; "
                               "not in bridges 1x1 (-1.0 ± ")
    assert lines[1] == "- sap: CI not below 0 (not worse than CTP): 1 of 1 cells"
    assert lines[2] == "- sap-dap: CI of the reduction against CTP above 0: 1 of 1 cells"
    worse = dict(CELL) | {("sap", 1): [110.0, 111.0, 112.0]}
    assert benchmark("quality_checks").ctp_checks(cell_table(_frame(worse)))[1] == (
        "- sap: CI not below 0 (not worse than CTP): 0 of 1 cells; not in bridges 1x1")


def _folder(tmp_path: Path, name: str, costs: dict[tuple[str, int], list[float]]) -> Path:
    folder = tmp_path / name
    folder.mkdir()
    frame = _frame(costs).drop(columns=["ok"]).assign(reached=True, error="", mission_time_s=60.0)
    frame.to_csv(folder / "results.csv", index=False)
    return folder


def test_with_takes_a_planner_from_a_folder_of_the_same_worlds(tmp_path: Path) -> None:
    """``--with DIR:sap-dap`` puts DIR's SAP-DAP rows in place of the folder's own; CTP's may be
    other draws, the bound's must be the same."""
    qc = benchmark("quality_checks")
    other = dict(CELL) | {("ctp", 0): [101.0, 99.0, 100.0],  # another draw of CTP's search
                          ("sap-dap", 1): [51.0, 52.0, 53.0]}  # SAP-DAP widened: 96%
    widened = _folder(tmp_path, "widened", other)
    df, said = qc.with_rows(_frame(CELL), f"{widened}:sap-dap")
    assert said == (f"sap-dap from {widened} (3 runs; the bound's rows equal on all 3 "
                    "(cell, seed) pairs both have)")
    assert sorted(df[df["planner"] == "sap-dap"]["cost"]) == [51.0, 52.0, 53.0]
    assert sorted(df[df["planner"] == "ctp"]["cost"]) == [100.0, 100.0, 100.0]  # the folder's
    lines = qc.share_checks(bound_shares(df))
    assert lines[3] == "- sap-iap > sap-dap: 0 of 1 cells; not in bridges 1x1 (90 vs 96)"
    # a folder of CTP and the bound alone takes a scouting planner's rows on its worlds too
    refs = _frame(CELL)
    refs = refs[refs["planner"].isin(["ctp", "clairvoyant"])]
    df, _ = qc.with_rows(refs, f"{widened}:sap-dap")
    assert sorted(df[df["planner"] == "sap-dap"]["cost"]) == [51.0, 52.0, 53.0]


def test_with_refuses_other_worlds(tmp_path: Path) -> None:
    qc = benchmark("quality_checks")
    moved = _folder(tmp_path, "moved", dict(CELL) | {("clairvoyant", 0): [50.0, 50.0, 49.0]})
    with pytest.raises(SystemExit, match="the bound drives another distance on 1 of 3"):
        qc.with_rows(_frame(CELL), f"{moved}:sap-dap")
    with pytest.raises(SystemExit, match="expected DIR:PLANNER"):
        qc.with_rows(_frame(CELL), str(moved))


def test_order_evidence_counts_the_cells_each_way() -> None:
    """SAP-IAP 15 m shorter than SAP-DAP on every seed of one cell, 2 m longer on every seed of
    another: each cell's bootstrap is all on one side, so the chance of the order in every cell
    is 100% x 0%."""
    qc = benchmark("quality_checks")
    behind = dict(CELL) | {("sap-iap", 1): [71.0, 72.0, 73.0]}
    df = pd.concat([_frame(CELL), _frame(behind, ugvs=2)], ignore_index=True)
    lines = qc.order_evidence(df, "sap-iap", "sap-dap")
    assert lines == [
        "- sap-iap against sap-dap, m per mission [95% paired bootstrap], chance sap-iap drives "
        "less:",
        "  - bridges 1x1 (3 seeds): -15.0 [-15.0, -15.0], 100%",
        "  - bridges 2x1 (3 seeds): +2.0 [+2.0, +2.0], 0%",
        "  - sap-iap ahead in 1 of 2 cells; clear of zero ahead in 1, behind in 1 (bridges 2x1); "
        "expected cells ahead on new seeds 1.0, chance of all 2: 0%"]
    assert qc.order_evidence(df, "sap-iap", "exact") == ["- sap-iap against exact: no cell has both"]
