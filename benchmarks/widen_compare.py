"""Widened drone choices against the top-1 ones: two batch folders of one grid, cell by cell.

    python benchmarks/widen_compare.py [--widen reports/table1_widen] [--base reports/table1_hold]
                                       [--seeds 20] [--planners sap-dap,sap-iap,sap-liap]
                                       [--dap reports/table1_widen] [--mode sumo]
                                       [--labels widened,top-1] [--env bridges]

Both folders hold the same grid (seed ``s`` is the same world and team in both); ``--widen`` was
run with ``uav_widening`` (its ``batch.json``), ``--base`` without.  Over seeds ``0 .. --seeds - 1``
on which CTP, the bound and every printed planner reached, prints per cell the share of the bound's
saving against CTP, ``100 * sum(CTP - planner) / sum(CTP - bound)``, of unpruned SAP (``--base``,
which no widening changes) and of SAP-DAP, SAP-IAP and SAP-LIAP in both folders, every share taken
against ``--widen``'s CTP and bound rows so that the two columns of a planner share one
denominator; then, over all the cells, each widened planner's mean metres per mission against its
top-1 self and against SAP, with a 95% paired bootstrap interval (2000 resamples, seed 0), the
number of cells where it is ahead, and the ratio of the mean mission times.  ``--dap DIR``
(with ``--planners`` that leave SAP-DAP out) adds the widened SAP-DAP rows of ``DIR`` (the same
grid) as a column, and compares each widened planner against them too.  ``--mode`` picks the
simulator's rows (``graph``, the default, or ``sumo``: e.g. ``--widen reports/districts_widen
--base reports/districts_turns --planners sap-dap,sap-liap``); a ``--base`` without unpruned SAP
rows (the district studies) has no SAP column.  ``--labels WIDE,BASE`` names the two folders'
rows (default ``widened,top-1``), e.g. ``--labels "order 3,order 2"`` for two widened folders of
another setting (``--widen reports/table1_iap_order3 --base reports/table1_iap_widen``);
``--env`` (repeatable) reads only those environments.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
KEY = ["env", "ugvs", "uavs", "seed"]
PRUNED = ["sap-dap", "sap-iap", "sap-liap"]


def _rows(folder: Path, seeds: int, mode: str, envs: list[str] | None = None) -> pd.DataFrame:
    df = pd.read_csv(folder / "results.csv")
    df = df[(df["mode"] == mode) & (df["seed"] < seeds)]
    if envs:
        df = df[df["env"].isin(envs)]
    return df.assign(ok=df["error"].isna() & (df["reached"].astype(str) == "True"))


def _costs(df: pd.DataFrame, planner: str, column: str = "cost") -> pd.Series:
    sub = df[(df["planner"] == planner) & df["ok"]]
    return sub.set_index(KEY)[column]


def _bootstrap(diff: np.ndarray, rng: np.random.Generator) -> tuple[float, float, float]:
    idx = rng.integers(0, diff.size, size=(2000, diff.size))
    lo, hi = np.percentile(diff[idx].mean(axis=1), [2.5, 97.5])
    return float(diff.mean()), float(lo), float(hi)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--widen", type=Path, default=ROOT / "reports" / "table1_widen")
    ap.add_argument("--base", type=Path, default=ROOT / "reports" / "table1_hold")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--planners", default=",".join(PRUNED),
                    help="the pruned planners to compare (comma-separated)")
    ap.add_argument("--dap", type=Path, default=None,
                    help="a folder of the same grid whose widened SAP-DAP rows to compare with")
    ap.add_argument("--mode", choices=("graph", "sumo"), default="graph",
                    help="the simulator whose rows to compare")
    ap.add_argument("--env", action="append", help="only these environments (repeatable)")
    ap.add_argument("--labels", default="widened,top-1",
                    help="what to call the --widen and --base rows (two names, comma-separated)")
    args = ap.parse_args()
    pruned = args.planners.split(",")
    labels = [t.strip() for t in args.labels.split(",")]
    if len(labels) != 2 or not all(labels) or labels[0] == labels[1]:
        ap.error("--labels takes two different names, comma-separated (e.g. widened,top-1)")
    wl, bl = labels
    if args.dap is not None and "sap-dap" in pruned:
        ap.error("--dap compares with another folder's SAP-DAP: leave sap-dap out of --planners")
    wide = _rows(args.widen, args.seeds, args.mode, args.env)
    base = _rows(args.base, args.seeds, args.mode, args.env)
    # CTP and the bound fly no drone: one row per (env, ugvs, seed), read for every team size
    ref = {p: wide[(wide["planner"] == p) & wide["ok"]].set_index(["env", "ugvs", "seed"])["cost"]
           for p in ("ctp", "clairvoyant")}
    cols, times = {}, {}
    has_sap = bool((base["planner"] == "sap").any())
    if has_sap:
        cols["SAP"], times["SAP"] = _costs(base, "sap"), _costs(base, "sap", "mission_time_s")
    for p in pruned:
        name = p.upper()
        cols[f"{name} {bl}"], cols[f"{name} {wl}"] = _costs(base, p), _costs(wide, p)
        times[f"{name} {bl}"] = _costs(base, p, "mission_time_s")
        times[f"{name} {wl}"] = _costs(wide, p, "mission_time_s")
    if args.dap is not None:
        dap = _rows(args.dap, args.seeds, args.mode, args.env)
        cols["SAP-DAP widened"] = _costs(dap, "sap-dap")
        times["SAP-DAP widened"] = _costs(dap, "sap-dap", "mission_time_s")
    table = pd.DataFrame(cols).dropna()
    keys = table.index.droplevel("uavs")
    ok = keys.isin(ref["ctp"].index) & keys.isin(ref["clairvoyant"].index)
    table = table[ok]
    keys = table.index.droplevel("uavs")
    if table.empty:
        ap.error("no mission in which CTP, the bound and every compared planner reached, in "
                 "both folders (check --env, --seeds and --mode)")
    table["ctp"] = ref["ctp"].loc[keys].to_numpy()
    table["bound"] = ref["clairvoyant"].loc[keys].to_numpy()
    names = list(cols)
    print("| cell | seeds | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for (env, ugvs, uavs), cell in table.groupby(level=["env", "ugvs", "uavs"]):
        possible = float((cell["ctp"] - cell["bound"]).sum())
        shares = [100.0 * float((cell["ctp"] - cell[n]).sum()) / possible if possible > 0
                  else float("nan") for n in names]
        print(f"| {env} {ugvs} x {uavs} | {len(cell)} | "
              + " | ".join(f"{s:.1f}" for s in shares) + " |")
    rng = np.random.default_rng(0)
    tt = pd.DataFrame(times).loc[table.index]
    print(f"\nover {len(table)} missions in {table.groupby(level=['env', 'ugvs', 'uavs']).ngroups} "
          f"cells: {wl} minus (metres per mission, 95% paired bootstrap interval; cells ahead; "
          f"mission time ratio)")
    cells = table.groupby(level=["env", "ugvs", "uavs"])
    for p in pruned:
        name = p.upper()
        against_all = ((f"{name} {bl}",) + (("SAP",) if has_sap else ())
                       + (("SAP-DAP widened",) if args.dap else ()))
        for against in against_all:
            diff = (table[f"{name} {wl}"] - table[against]).to_numpy()
            m, lo, hi = _bootstrap(diff, rng)
            ahead = int((cells[f"{name} {wl}"].mean() < cells[against].mean()).sum())
            ratio = float(tt[f"{name} {wl}"].mean() / tt[against].mean())
            print(f"  {name} {wl} - {against}: {m:+.1f} m [{lo:+.1f}, {hi:+.1f}]; shorter in "
                  f"{ahead} of {cells.ngroups} cells; mission time x{ratio:.3f}")


if __name__ == "__main__":
    main()
