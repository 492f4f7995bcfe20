"""``benchmarks/widen_compare.py``: two folders of one grid compared cell by cell, on hand-made
results."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest

from tests.helpers import benchmark


def _folder(tmp_path: Path, name: str, costs: dict[tuple[str, int], list[float]]) -> Path:
    folder = tmp_path / name
    folder.mkdir()
    rows = [{"env": "bridges", "mode": "graph", "planner": planner, "ugvs": 1, "uavs": uavs,
             "rollouts": 1000, "seed": s, "cost": c, "mission_time_s": 60.0, "reached": True,
             "error": ""}
            for (planner, uavs), values in costs.items() for s, c in enumerate(values)]
    pd.DataFrame(rows).to_csv(folder / "results.csv", index=False)
    return folder


def _run(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
         *args: str) -> list[str]:
    monkeypatch.setattr(sys, "argv", ["widen_compare.py", *args])
    benchmark("widen_compare").main()
    return capsys.readouterr().out.splitlines()


def test_two_folders_of_one_grid_under_their_own_labels(tmp_path, monkeypatch, capsys) -> None:
    """CTP 100 m and the bound 50 m on three seeds (150 m to save): SAP-IAP drives 54-56 m in
    the ``--widen`` folder (90% of the saving) and 59-61 m in the ``--base`` one (80%), 5 m
    more on every seed; unpruned SAP, read from ``--base``, saves -3 m (-2%)."""
    wide = _folder(tmp_path, "order3", {("ctp", 0): [100.0] * 3, ("clairvoyant", 0): [50.0] * 3,
                                        ("sap-iap", 1): [54.0, 55.0, 56.0]})
    base = _folder(tmp_path, "order2", {("ctp", 0): [100.0] * 3, ("clairvoyant", 0): [50.0] * 3,
                                        ("sap-iap", 1): [59.0, 60.0, 61.0],
                                        ("sap", 1): [99.0, 101.0, 103.0]})
    out = _run(monkeypatch, capsys, "--widen", str(wide), "--base", str(base), "--planners",
               "sap-iap", "--labels", "order 3,order 2")
    assert out[0] == "| cell | seeds | SAP | SAP-IAP order 2 | SAP-IAP order 3 |"
    assert out[2] == "| bridges 1 x 1 | 3 | -2.0 | 80.0 | 90.0 |"
    assert out[4].startswith("over 3 missions in 1 cells: order 3 minus (metres per mission")
    assert out[5] == ("  SAP-IAP order 3 - SAP-IAP order 2: -5.0 m [-5.0, -5.0]; shorter in 1 of "
                      "1 cells; mission time x1.000")
    assert out[6].startswith("  SAP-IAP order 3 - SAP: -46.0 m [")
    # --env reads only the environments it names
    assert _run(monkeypatch, capsys, "--widen", str(wide), "--base", str(base), "--planners",
                "sap-iap", "--labels", "order 3,order 2", "--env", "bridges") == out
    with pytest.raises(SystemExit) as exc:
        _run(monkeypatch, capsys, "--widen", str(wide), "--base", str(base), "--env", "islands")
    assert exc.value.code == 2 and "no mission in which CTP" in capsys.readouterr().err
    # the default labels are the widening study's
    out = _run(monkeypatch, capsys, "--widen", str(wide), "--base", str(base), "--planners",
               "sap-iap")
    assert out[0] == "| cell | seeds | SAP | SAP-IAP top-1 | SAP-IAP widened |"


def test_labels_are_two_different_names(tmp_path, monkeypatch, capsys) -> None:
    for bad in ("order 3", "a,a", "a,,b"):
        with pytest.raises(SystemExit) as exc:
            _run(monkeypatch, capsys, "--widen", str(tmp_path), "--base", str(tmp_path),
                 "--labels", bad)
        assert exc.value.code == 2
        assert "--labels takes two different names" in capsys.readouterr().err
