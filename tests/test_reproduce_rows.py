"""A committed Table-1 row reproduces exactly from its experiment config (issue 16: the earlier
behaviour stays reachable, ``shuffle_outcomes`` restoring the searches' random stream of then)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from sapcosim.cosim.batch import run_one
from sapcosim.cosim.batch_config import expand, load_config
from sapcosim.cosim.results import read_results, run_key

ROOT = Path(__file__).resolve().parents[1]
#: a row of the paper's joint tree, two UGVs and one UAV: its chance nodes split on observations,
#: so it depends on the stream (without the shuffles its second UGV drives 437.8 m, not 406.1)
ROW = {"env": "bridges", "planner": "sap-iap", "ugvs": 2, "uavs": 1, "seed": 0}


def _task(tmp_path: Path, shuffle: bool) -> dict:
    cfg = load_config(ROOT / "experiments" / "paper_table1.toml")
    cfg = dataclasses.replace(cfg, seeds=[0], planners=["sap-iap"], teams=[(2, 1)],
                              shuffle_outcomes=shuffle)
    (task,) = [t for t in expand(cfg, tmp_path) if t["env"] == "bridges"]
    return task


def test_a_paper_table1_row_reproduces(tmp_path: Path) -> None:
    committed = {run_key(r): r for r in read_results(ROOT / "reports" / "paper_table1" /
                                                     "results.csv")}
    task = _task(tmp_path, shuffle=True)
    ref = committed[run_key(task)]
    assert {k: task[k] for k in ROW} == ROW
    row = run_one(task)
    assert (row["cost_per_ugv"], int(row["decisions"])) == (ref["cost_per_ugv"],
                                                            int(ref["decisions"]))
    # today's stream: another draw of the same search, here another mission
    assert run_one(_task(tmp_path, shuffle=False))["cost_per_ugv"] != ref["cost_per_ugv"]
