"""Decoupled against joint team planning: shares of the clairvoyant saving, cell by cell.

    python benchmarks/team_compare.py [--decoupled reports/team_quality]
                                      [--joint reports/paper_table1]

Reads the two batch folders' ``results.csv`` (the same seeds are the same worlds in both: a run
depends only on its key) and prints a Markdown table per cell with several UGVs, over the seeds
complete in both folders: the share of the bound's saving (100 x sum(CTP - planner) /
sum(CTP - bound), the bound's runs being the same in both) of each scouting planner planned
decoupled, measured against the decoupled CTP and against the joint CTP, the same planner planned
jointly (against the joint CTP), and what the decoupled CTP itself saves of the bound's saving
over the joint CTP.  Then, per cell and planner, the mean seconds per decision (``plan_time_mean_s``)
decoupled over joint on those seeds, and the median and largest of these ratios.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
PLANNERS = ("sap-iap", "sap-liap")


def _costs(folder: Path, value: str = "cost") -> pd.DataFrame:
    """``(env, ugvs, seed) x (planner, uavs)`` of a column of a batch's error-free rows with several
    UGVs (default the mission cost, metres)."""
    rows = pd.read_csv(folder / "results.csv")
    rows = rows[rows["error"].isna() & (rows["ugvs"] > 1)]
    return rows.pivot_table(index=["env", "ugvs", "seed"], columns=["planner", "uavs"],
                            values=value)


def time_ratios(decoupled: Path, joint: Path) -> str:
    """Mean seconds per decision, decoupled over joint, per cell and planner (the seeds both have)."""
    dec, jnt = _costs(decoupled, "plan_time_mean_s"), _costs(joint, "plan_time_mean_s")
    lines = ["| env | UGVs | planner | UAVs | decoupled s | joint s | ratio |", "|" + "---|" * 7]
    ratios = []
    for col in dec.columns:
        if col not in jnt.columns or col[0] == "clairvoyant":
            continue
        both = dec[[col]].join(jnt[[col]], rsuffix="_joint", how="inner").dropna()
        for (env, ugvs), cell in both.groupby(level=[0, 1]):
            d, j = float(cell.iloc[:, 0].mean()), float(cell.iloc[:, 1].mean())
            ratios.append(d / j)
            lines.append(f"| {env} | {ugvs} | {col[0]} | {col[1]} | {d:.3f} | {j:.3f} | "
                         f"{d / j:.2f} |")
    if ratios:
        lines.append(f"\nratio median {pd.Series(ratios).median():.2f}, largest {max(ratios):.2f}")
    return "\n".join(lines)


def _share(ctp: pd.Series, planner: pd.Series, bound: pd.Series) -> float:
    return float(100.0 * (ctp - planner).sum() / (ctp - bound).sum())


def table(decoupled: Path, joint: Path) -> str:
    """The Markdown comparison (see the module docstring)."""
    dec, jnt = _costs(decoupled), _costs(joint)
    head = ["env", "team", "seeds"]
    for p in PLANNERS:
        head += [f"{p} decoupled / CTP decoupled", f"{p} decoupled / CTP joint",
                 f"{p} joint / CTP joint"]
    head.append("CTP decoupled / CTP joint")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (env, ugvs), cell in dec.groupby(level=[0, 1]):
        for uavs in (1, 2):
            cols = [("ctp", 0), ("clairvoyant", 0), *((p, uavs) for p in PLANNERS)]
            if any(c not in cell.columns or c not in jnt.columns for c in cols):
                continue
            d = cell[cols].set_axis([c[0] for c in cols], axis=1)
            j = jnt.loc[jnt.index.isin(cell.index), cols].set_axis([c[0] for c in cols], axis=1)
            both = d.join(j.add_suffix(" joint"), how="inner").dropna()
            if both.empty:
                continue
            ctp_d, ctp_j, bound = both["ctp"], both["ctp joint"], both["clairvoyant"]
            row = [str(env), f"{ugvs} x {uavs}", str(len(both))]
            for p in PLANNERS:
                row += [f"{_share(ctp_d, both[p], bound):.1f}",
                        f"{_share(ctp_j, both[p], bound):.1f}",
                        f"{_share(ctp_j, both[p + ' joint'], bound):.1f}"]
            row.append(f"{_share(ctp_j, ctp_d, bound):.1f}")
            lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--decoupled", type=Path, default=ROOT / "reports" / "team_quality")
    ap.add_argument("--joint", type=Path, default=ROOT / "reports" / "paper_table1")
    args = ap.parse_args()
    print(table(args.decoupled, args.joint))
    print()
    print(time_ratios(args.decoupled, args.joint))


if __name__ == "__main__":
    main()
