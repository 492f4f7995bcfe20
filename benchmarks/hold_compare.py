"""UGVs that hold against UGVs that never hold: two batch folders of one grid, cell by cell.

    python benchmarks/hold_compare.py [--hold reports/table1_hold] [--base reports/table1]
                                      [--planners sap-iap,sap-liap]

Both folders hold the same grid (seed ``s`` is the same world and team in both); ``--hold`` was
run with UGVs that may hold (``hold_cost`` in its ``batch.json``), ``--base`` without.  Over the
seeds on which every run of a cell reached in both folders, prints per cell and planner the share
of the bound's saving against CTP (``100 * sum(CTP - planner) / sum(CTP - bound)``, with its 95%
paired bootstrap interval as ``cosim report``'s ``shares.md``) without and with holds, the mean
mission time (s) without, with, and CTP's, and the mean seconds per decision with over without
(as the folders recorded them: where they were run on other days or beside other jobs this
measures the machine, not the planner; ``benchmarks/bench_decision.py --no-hold`` times both on one
machine).  CTP and the bound never hold: their rows must be the same in both folders, which it
checks.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from sapcosim.cosim.shares import BOOTSTRAP_SEED, share_interval

ROOT = Path(__file__).resolve().parents[1]
CELL = ["env", "ugvs", "seed"]


def _rows(folder: Path) -> pd.DataFrame:
    df = pd.read_csv(folder / "results.csv")
    df = df[df["mode"] == "graph"] if (df["mode"] == "graph").any() else df
    return df.assign(ok=df["error"].isna() & (df["reached"].astype(str) == "True"))


def _fmt(share: tuple[float, float, float]) -> str:
    s, lo, hi = share
    return "(no saving)" if np.isnan(s) else f"{s:.1f} [{lo:.0f}, {hi:.0f}]"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hold", type=Path, default=ROOT / "reports" / "table1_hold")
    ap.add_argument("--base", type=Path, default=ROOT / "reports" / "table1")
    ap.add_argument("--planners", default="sap-iap,sap-liap")
    args = ap.parse_args()
    hold, base = _rows(args.hold), _rows(args.base)
    refs = {}
    for name in ("ctp", "clairvoyant"):
        h = hold[hold["planner"] == name].set_index(CELL)
        b = base[base["planner"] == name].set_index(CELL)
        both = h.join(b, suffixes=("", "_base"), how="inner")
        differ = both[(both["cost"] - both["cost_base"]).abs() > 1e-3]
        print(f"{name}: {len(both)} runs in both folders, {len(differ)} with another cost")
        refs[name] = h[h["ok"]]["cost"]
    print()
    print("| cell | planner | seeds | share, never holding | share, holding | mission s, never "
          "/ holding / CTP | s per decision, holding / never |")
    print("|---|---|---|---|---|---|---|")
    for planner in args.planners.split(","):
        for (env, ugvs, uavs), cell in hold[hold["planner"] == planner].groupby(
                ["env", "ugvs", "uavs"]):
            h = cell[cell["ok"]].set_index(CELL)
            b = base[(base["planner"] == planner) & (base["uavs"] == uavs) & base["ok"]]
            joined = (h.join(b.set_index(CELL), suffixes=("", "_base"), how="inner")
                      .join(refs["ctp"].rename("ctp"), how="inner")
                      .join(refs["clairvoyant"].rename("bound"), how="inner"))
            if joined.empty:
                continue
            ctp_t = hold[(hold["planner"] == "ctp")].set_index(CELL)["mission_time_s"]
            ctp, bound = joined["ctp"].to_numpy(), joined["bound"].to_numpy()
            never = share_interval(ctp, joined["cost_base"].to_numpy(), bound,
                                   np.random.default_rng(BOOTSTRAP_SEED))
            held = share_interval(ctp, joined["cost"].to_numpy(), bound,
                                  np.random.default_rng(BOOTSTRAP_SEED))
            ratio = joined["plan_time_mean_s"].mean() / joined["plan_time_mean_s_base"].mean()
            print(f"| {env} {ugvs} x {uavs} | {planner} | {len(joined)} | {_fmt(never)} | "
                  f"{_fmt(held)} | {joined['mission_time_s_base'].mean():.0f} / "
                  f"{joined['mission_time_s'].mean():.0f} / "
                  f"{ctp_t.reindex(joined.index).mean():.0f} | {ratio:.2f} |")


if __name__ == "__main__":
    main()
