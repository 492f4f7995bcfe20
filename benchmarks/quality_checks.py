"""Issue 16's quality targets, checked cell by cell on a batch folder of the paper's grid.

    python benchmarks/quality_checks.py reports/table1 [--against reports/paper_table1]
                                        [--with reports/table1_widen:sap-dap ...] [--shares]

Reads ``DIR/results.csv`` (graph simulator rows; every planner and the clairvoyant bound on the
same seeds) and prints, over the seeds each cell has:

- the share of the bound's saving against CTP of SAP-IAP and SAP-LIAP (100 x sum(CTP - planner) /
  sum(CTP - bound), :func:`cosim.shares.bound_shares`) against the floors, 85% with one UGV and
  80% with two or three;
- SAP-LIAP within 2 points of SAP-IAP (or above it);
- the order SAP-IAP > SAP-DAP > SAP of the shares; with ``--order-evidence``, how sure each cell
  is of each step: the paired difference of the two planners (metres per mission, seeds where
  both reached, 95% paired bootstrap interval), the bootstrap's chance that the higher planner
  drives less, how many cells each way are clear of zero, and the product of those chances over
  the cells, a rough reading of how likely a rerun on as many new seeds is to show the step in
  every cell;
- each scouting planner against CTP: its paired 95% CI of the reduction (Student's t,
  :func:`cosim.report.cell_table`) above 0 (better than CTP), or at least not below 0 (not worse);
- with ``--with DIR:PLANNER[,PLANNER]`` (repeatable): those planners' rows taken from ``DIR``, a
  folder of the same grid (seed ``s`` the same world and team), in place of the folder's own, so
  that planners run in separate folders (today's defaults: widened SAP-DAP in one, widened SAP-IAP
  and SAP-LIAP in another, unpruned SAP in a third) are judged together; CTP and the bound stay
  the folder's own (CTP's search is random: another folder's CTP rows may be other draws), and
  the bound's rows of ``DIR``, which depend on the world alone, must match them;
- with ``--shares``: the share table itself, as ``cosim report`` writes ``shares.md`` (for rows
  gathered with ``--with``, which no single folder's ``shares.md`` has);
- with ``--against``: the mean seconds per decision of each cell and planner over the same cell
  of another folder, on the seeds both have (median and largest ratio per planner).

A line per target says in how many cells it holds and lists the cells where it does not.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from sapcosim.cosim.report import cell_table, load
from sapcosim.cosim.shares import bound_shares, shares_md

#: the scouting planners, in the order the paper ranks them (worst first)
SCOUTS = ("sap", "sap-dap", "sap-iap", "sap-liap")
#: issue 16's floors of the share of the bound's saving (%), by number of UGVs
FLOORS = {1: 85.0, 2: 80.0, 3: 80.0}
#: how far SAP-LIAP may fall below SAP-IAP (percentage points)
LIAP_SLACK = 2.0


def _label(env: str, ugvs: int, uavs: int) -> str:
    return f"{env} {ugvs}x{uavs}"


def _line(what: str, fails: list[str], total: int) -> str:
    held = total - len(fails)
    text = f"- {what}: {held} of {total} cells"
    return text + (f"; not in {', '.join(fails)}" if fails else "")


def share_checks(shares: pd.DataFrame) -> list[str]:
    """The lines of the share targets (floors, SAP-LIAP against SAP-IAP, the order)."""
    wide = shares.pivot_table(index=["env", "ugvs", "uavs"], columns="planner",
                              values="share_pct")

    def cells(*planners: str) -> list[tuple[str, int, int]]:
        """The cells in which every one of ``planners`` has a share (a folder may hold only some
        of the planners: each check counts the cells it can judge)."""
        return [c for c in wide.index if all(p in wide.columns and pd.notna(wide.loc[c, p])
                                             for p in planners)]

    out = []
    for planner in ("sap-iap", "sap-liap"):
        judged = cells(planner)
        fails = [f"{_label(*c)} ({wide.loc[c, planner]:.0f})" for c in judged
                 if wide.loc[c, planner] < FLOORS.get(int(c[1]), 80.0)]
        out.append(_line(f"{planner} at its floor (85% 1 UGV, 80% 2-3 UGVs)", fails, len(judged)))
    judged = cells("sap-liap", "sap-iap")
    fails = [f"{_label(*c)} ({wide.loc[c, 'sap-liap']:.0f} vs {wide.loc[c, 'sap-iap']:.0f})"
             for c in judged if wide.loc[c, "sap-liap"] < wide.loc[c, "sap-iap"] - LIAP_SLACK]
    out.append(_line(f"sap-liap within {LIAP_SLACK:.0f} points of sap-iap", fails, len(judged)))
    for hi, lo in (("sap-iap", "sap-dap"), ("sap-dap", "sap")):
        judged = cells(hi, lo)
        fails = [f"{_label(*c)} ({wide.loc[c, hi]:.0f} vs {wide.loc[c, lo]:.0f})" for c in judged
                 if not wide.loc[c, hi] > wide.loc[c, lo]]
        out.append(_line(f"{hi} > {lo}", fails, len(judged)))
    return out


#: bootstrap resamples and seed of :func:`order_evidence`
ORDER_RESAMPLES = 2000
ORDER_SEED = 0


def order_evidence(df: pd.DataFrame, hi: str, lo: str) -> list[str]:
    """How sure each cell is that ``hi`` drives less than ``lo``: per cell, over the seeds where
    both reached, the mean of ``cost_hi - cost_lo`` (m per mission) with its 95% paired
    percentile bootstrap interval and the share of resamples in which it is below 0.  The lines
    count the cells clear of zero each way and give the product of those shares over the cells,
    a rough reading of the chance that the step shows in every cell of a new grid of as many
    seeds: the bootstrap is centred on the observed differences (a rerun's would be on the true
    ones, and spread wider), and the cells are taken as independent, though cells that differ
    only in their UAVs share worlds.  The order is strict: a cell whose two planners drive the
    same on every seed has a chance of 0."""
    ok = df[df["ok"]]
    key = ["env", "ugvs", "uavs", "seed"]
    a = ok[ok["planner"] == hi].set_index(key)["cost"]
    b = ok[ok["planner"] == lo].set_index(key)["cost"]
    diff = (a - b).dropna()
    if diff.empty:
        return [f"- {hi} against {lo}: no cell has both"]
    rng = np.random.default_rng(ORDER_SEED)
    rows = []
    for cell, d in diff.groupby(level=["env", "ugvs", "uavs"], sort=True):
        x = d.to_numpy(float)
        boot = x[rng.integers(0, x.size, size=(ORDER_RESAMPLES, x.size))].mean(axis=1)
        lo_ci, hi_ci = np.percentile(boot, [2.5, 97.5])
        rows.append((_label(*cell), x.size, float(x.mean()), float(lo_ci), float(hi_ci),
                     float((boot < 0.0).mean())))
    ahead = [r for r in rows if r[2] < 0.0]
    clear_ahead = [r[0] for r in rows if r[4] < 0.0]
    clear_behind = [r[0] for r in rows if r[3] > 0.0]
    every = float(np.prod([r[5] for r in rows]))
    out = [f"- {hi} against {lo}, m per mission [95% paired bootstrap], chance {hi} drives less:"]
    out += [f"  - {lab} ({n} seeds): {m:+.1f} [{low:+.1f}, {high:+.1f}], {100 * q:.0f}%"
            for lab, n, m, low, high, q in rows]
    out.append(f"  - {hi} ahead in {len(ahead)} of {len(rows)} cells; clear of zero ahead in "
               f"{len(clear_ahead)}, behind in {len(clear_behind)}"
               + (f" ({', '.join(clear_behind)})" if clear_behind else "")
               + f"; expected cells ahead on new seeds {sum(r[5] for r in rows):.1f}, "
               f"chance of all {len(rows)}: {100 * every:.2g}%")
    return out


def ctp_checks(summary: pd.DataFrame) -> list[str]:
    """The lines of "every scouting planner at least as good as CTP", per planner."""
    out = []
    rows = summary[summary["planner"].isin(SCOUTS) & (summary["uavs"] > 0)]
    for planner in SCOUTS:
        sel = rows[rows["planner"] == planner]
        lo = sel["reduction_pct"] - sel["reduction_ci95"]
        hi = sel["reduction_pct"] + sel["reduction_ci95"]
        labels = [_label(e, int(u), int(m)) for e, u, m in
                  zip(sel["env"], sel["ugvs"], sel["uavs"], strict=True)]
        below = [f"{lab} ({r:.1f} ± {ci:.1f})" for lab, r, ci, x in
                 zip(labels, sel["reduction_pct"], sel["reduction_ci95"], lo, strict=True)
                 if not x > 0]
        worse = [lab for lab, x in zip(labels, hi, strict=True) if x < 0]
        out.append(_line(f"{planner}: CI of the reduction against CTP above 0", below, len(sel)))
        out.append(_line(f"{planner}: CI not below 0 (not worse than CTP)", worse, len(sel)))
    return out


def _mean_times(df: pd.DataFrame, seeds: Iterable[tuple]) -> pd.Series:
    keep = df.set_index(["env", "ugvs", "seed"]).index.isin(list(seeds))
    sel = df[keep & df["ok"] & df["planner"].isin(SCOUTS)]
    return sel.groupby(["env", "ugvs", "uavs", "planner"])["plan_time_mean_s"].mean()


def time_checks(df: pd.DataFrame, ref: pd.DataFrame) -> list[str]:
    """Median and largest ratio of the mean decision time per cell against ``ref``'s."""
    ours = set(zip(df["env"], df["ugvs"], df["seed"], strict=True))
    theirs = set(zip(ref["env"], ref["ugvs"], ref["seed"], strict=True))
    common = ours & theirs
    ratio = (_mean_times(df, common) / _mean_times(ref, common)).dropna()
    out = []
    for planner in SCOUTS:
        r = ratio.xs(planner, level="planner") if planner in ratio.index.get_level_values(
            "planner") else pd.Series(dtype=float)
        if len(r):
            out.append(f"- {planner}: mean decision time {r.median():.2f}x the reference's "
                       f"(median over {len(r)} cells), {r.max():.2f}x at most")
    return out


def with_rows(df: pd.DataFrame, spec: str) -> tuple[pd.DataFrame, str]:
    """``df`` with the rows of the planners that ``spec`` (``DIR:PLANNER[,PLANNER]``) names taken
    from ``DIR/results.csv`` instead, on ``df``'s worlds and teams; and a line saying what was
    taken.  Raises ``SystemExit`` where ``DIR``'s clairvoyant rows differ from ``df``'s: the bound
    drives the world's shortest open route, so another distance means another world."""
    folder, _, names = spec.rpartition(":")
    planners = [p for p in names.split(",") if p]
    if not folder or not planners:
        raise SystemExit(f"--with {spec!r}: expected DIR:PLANNER[,PLANNER]")
    other = load(Path(folder) / "results.csv")
    other = other[other["mode"] == "graph"]
    key = ["env", "ugvs", "uavs", "seed"]
    ours = df[df["planner"] == "clairvoyant"].set_index(key)["cost"]
    theirs = other[other["planner"] == "clairvoyant"].set_index(key)["cost"]
    both = ours.index.intersection(theirs.index)
    if not len(both):
        raise SystemExit(f"--with {folder}: no clairvoyant rows on the same cells and seeds")
    differ = int(((ours[both] - theirs[both]).abs() > 1e-6).sum())
    if differ:
        raise SystemExit(f"--with {folder}: the bound drives another distance on {differ} of "
                         f"{len(both)} (cell, seed) pairs: not the same worlds")
    world = ["env", "ugvs", "seed"]  # a world and its team (the UAVs are the planner's cell's)
    worlds = set(map(tuple, df[world].drop_duplicates().itertuples(index=False)))
    taken = other[other["planner"].isin(planners)]
    taken = taken[[tuple(r) in worlds for r in taken[world].itertuples(index=False)]]
    missing = [p for p in planners if p not in set(taken["planner"])]
    if missing:
        raise SystemExit(f"--with {folder}: no rows of {', '.join(missing)} on these worlds")
    out = pd.concat([df[~df["planner"].isin(planners)], taken], ignore_index=True)
    return out, (f"{', '.join(planners)} from {folder} ({len(taken)} runs; the bound's rows "
                 f"equal on all {len(both)} (cell, seed) pairs both have)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("batch_dir", type=Path)
    ap.add_argument("--against", type=Path, default=None,
                    help="a batch folder of the same grid to compare decision times with")
    ap.add_argument("--with", dest="with_", action="append", default=[], metavar="DIR:PLANNERS",
                    help="take these planners' rows from another folder of the same grid")
    ap.add_argument("--shares", action="store_true",
                    help="print the share table (markdown, with bootstrap intervals) too")
    ap.add_argument("--order-evidence", action="store_true",
                    help="print, cell by cell, how sure the seeds are of each step of the order")
    args = ap.parse_args()
    df = load(args.batch_dir / "results.csv")
    df = df[df["mode"] == "graph"]
    for spec in args.with_:
        df, said = with_rows(df, spec)
        print(said)
    seeds = df.groupby(["env", "ugvs", "uavs", "planner"])["seed"].nunique()
    print(f"{args.batch_dir}: {len(df)} graph runs, {int(df['ok'].sum())} reached without a "
          f"fault; {seeds.min()}-{seeds.max()} seeds per cell")
    shares = bound_shares(df)
    if args.shares:
        print("\n" + shares_md(shares))
    print("\nShares of the bound's saving:")
    print("\n".join(share_checks(shares)))
    if args.order_evidence:
        print("\nThe order, cell by cell:")
        for hi, lo in (("sap-iap", "sap-dap"), ("sap-dap", "sap"), ("sap-liap", "sap-dap")):
            print("\n".join(order_evidence(df, hi, lo)))
    print("\nAgainst CTP (paired reductions):")
    print("\n".join(ctp_checks(cell_table(df))))
    if args.against is not None:
        ref = load(args.against / "results.csv")
        print(f"\nDecision time against {args.against}:")
        print("\n".join(time_checks(df, ref[ref["mode"] == "graph"])))


if __name__ == "__main__":
    main()
