"""Reports from a batch's ``results.csv`` alone (``cosim report DIR``).

- ``summary.csv``: per cell (env, mode, UGVs, UAVs, planner, rollouts): n, mean cost (m) with its 95%
  CI, the paired reduction against CTP on the same seeds (%, with its 95% CI; every interval is
  Student's t with n - 1 degrees of freedom, :func:`sap.stats.mean_ci95`), mean plan and AP time
  (s), mean number of decisions, share of missions that reached, runs that did not (``errors``) and,
  of those, the ones whose planner trapped a UGV (``trapped``: an outcome, not a fault).
- ``table.md``: the layout of the paper's Table 1 (sections by UGVs, rows by planner and UAVs,
  per environment: distance with the reduction, AP time, plan time, decisions), the paper's
  reduction beside ours where the paper has that cell.
- ``shares.md`` (with CTP and the clairvoyant bound in the results): each planner's share of the
  bound's saving against CTP on the same seeds, with a paired bootstrap interval
  (:mod:`cosim.shares`).
- ``reduction_<mode>.png``: the headline, each scouting planner's paired reduction against CTP
  with its CI per environment and team, the clairvoyant bound as a dashed line, the paper's
  Table 1 value as a diamond; ``distance_<mode>.png``: mean travel distance by planner, per
  environment and team; ``decision_time_<mode>.png``: mean decision time per planner with its CI
  (every plot says what its error bars are; a mode run at several rollouts values gets each
  plot per value, ``<kind>_<mode>_r<rollouts>.png``, and the paper's values only at 1000);
- ``index.html``: all of it in a web browser, one self-contained file (:mod:`cosim.index_page`):
  the summary table with the reductions and shares, the plots and hazard maps, links to the
  replay pages of the SUMO runs the batch kept.

Rows of ``clairvoyant`` (the bound that reads the hidden world) are reported like a planner's, as
``clairvoyant (bound)``: its reduction against CTP is the most any scouting could save.
"""

from __future__ import annotations

import io
import logging
import math
import re
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import pandas as pd

from sapcosim.cosim.index_page import write_index_page
from sapcosim.cosim.results import parse_results
from sapcosim.cosim.rows import TRAPPED
from sapcosim.cosim.shares import bound_shares, shares_md
from sapcosim.networks.sumo_tools import NetworkError
from sapcosim.sap.folders import read_marker
from sapcosim.sap.stats import CI_NAME, mean_ci95

LOG = logging.getLogger(__name__)

ORDER = ["ctp", "sap", "sap-dap", "sap-iap", "sap-liap", "optimistic", "exact", "clairvoyant"]
NAMES = {"ctp": "CTP", "sap": "SAP", "sap-dap": "SAP-DAP", "sap-iap": "SAP-IAP",
         "sap-liap": "SAP-LIAP", "optimistic": "optimistic", "exact": "exact",
         "clairvoyant": "clairvoyant (bound)"}
# The paper's Table 1: travel-cost reduction against CTP (%), by (UGVs, UAVs, planner), for
# bridges / islands / random (1000 rollouts).
PAPER_REDUCTION = {
    (1, 1, "sap"): (5.3, -1.3, 4.0), (1, 1, "sap-dap"): (30.0, 27.4, 26.3),
    (1, 1, "sap-iap"): (37.7, 37.3, 31.9), (1, 1, "sap-liap"): (35.2, 34.7, 33.6),
    (1, 2, "sap"): (30.1, 29.5, 13.1), (1, 2, "sap-dap"): (39.4, 34.5, 30.7),
    (1, 2, "sap-iap"): (42.0, 39.7, 31.9), (1, 2, "sap-liap"): (42.4, 39.6, 34.6),
    (2, 1, "sap"): (16.5, 20.0, 11.4), (2, 1, "sap-dap"): (31.3, 42.4, 30.1),
    (2, 1, "sap-iap"): (44.4, 44.6, 38.1), (2, 1, "sap-liap"): (43.6, 43.4, 39.8),
    (2, 2, "sap"): (36.3, 37.1, 19.8), (2, 2, "sap-dap"): (44.6, 48.4, 40.2),
    (2, 2, "sap-iap"): (48.4, 47.3, 39.7), (2, 2, "sap-liap"): (47.6, 49.4, 43.4),
    (3, 1, "sap"): (24.6, 22.4, 18.6), (3, 1, "sap-dap"): (38.1, 40.6, 32.9),
    (3, 1, "sap-iap"): (44.7, 46.8, 40.1), (3, 1, "sap-liap"): (43.9, 45.3, 39.9),
    (3, 2, "sap"): (39.6, 33.3, 23.4), (3, 2, "sap-dap"): (46.2, 46.1, 42.1),
    (3, 2, "sap-iap"): (49.4, 48.4, 44.5), (3, 2, "sap-liap"): (49.9, 47.6, 46.0),
}
PAPER_ENVS = ("bridges", "islands", "random")
CELL = ["env", "mode", "ugvs", "uavs", "planner", "rollouts"]


def load(results: Path) -> pd.DataFrame:
    """The readable rows of ``results.csv``; damaged lines are skipped and reported on stderr."""
    res = parse_results(results)
    if res.bad:
        first = res.bad[0]
        LOG.warning("report: %s: skipped %d damaged lines (first: line %d, %s)", results,
                    len(res.bad), first[0], first[2])
    df = pd.read_csv(io.StringIO(res.text()))
    if df.empty:
        return df
    df["ok"] = df["error"].isna() & df["reached"].astype(str).str.lower().eq("true")
    for col in ("cost", "plan_time_mean_s", "ap_time_mean_s", "decisions", "mission_time_s"):
        df[col] = pd.to_numeric(df[col], errors="coerce")
    return df


def cell_table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per cell (see the module docstring)."""
    rows = []
    ok = df[df["ok"]]
    for cell, grp in df.groupby(CELL, sort=False):
        env, mode, ugvs, _, planner, rollouts = cell
        good = grp[grp["ok"]]
        m, ci = mean_ci95(good["cost"].tolist()) if len(good) else (math.nan, math.nan)
        base = ok[(ok["env"] == env) & (ok["mode"] == mode) & (ok["ugvs"] == ugvs)
                  & (ok["planner"] == "ctp") & (ok["rollouts"] == rollouts)]
        red, red_ci, n_pair = math.nan, math.nan, 0
        if planner != "ctp" and len(base) and len(good):
            paired = good.merge(base[["seed", "cost"]], on="seed", suffixes=("", "_ctp"))
            if len(paired):
                mean_ctp = paired["cost_ctp"].mean()
                per = 100.0 * (paired["cost_ctp"] - paired["cost"]) / mean_ctp
                red, red_ci = mean_ci95(per.tolist())
                n_pair = len(paired)
        ci = ci if math.isfinite(ci) else math.nan  # one seed: no interval
        red_ci = red_ci if math.isfinite(red_ci) else math.nan
        rows.append({
            **dict(zip(CELL, cell, strict=True)), "n": len(good), "cost_mean": round(m, 2),
            "cost_ci95": round(ci, 2), "reduction_pct": round(red, 2),
            "reduction_ci95": round(red_ci, 2), "n_paired": n_pair,
            "plan_time_mean_s": round(float(good["plan_time_mean_s"].mean()), 4),
            "ap_time_mean_s": round(float(good["ap_time_mean_s"].mean()), 5),
            "decisions_mean": round(float(good["decisions"].mean()), 1),
            "reached_rate": round(len(good) / len(grp), 3), "errors": int((~grp["ok"]).sum()),
            "trapped": int(grp["error"].astype(object).fillna("").astype(str)
                           .str.contains(TRAPPED, regex=False).sum()),
        })
    out = pd.DataFrame(rows)
    out["order"] = out["planner"].map(lambda p: ORDER.index(p) if p in ORDER else 99)
    return out.sort_values(["mode", "ugvs", "env", "order", "uavs", "rollouts"]).drop(
        columns="order").reset_index(drop=True)


#: planner pairs compared on the same seeds in ``compare.md`` when both are in the results
DEFAULT_PAIRS = (("sap-liap", "sap-iap"), ("sap-dap", "sap-iap"))


def compare(df: pd.DataFrame, a: str, b: str) -> pd.DataFrame:
    """Paired cost difference of planner ``a`` against ``b`` per environment, mode, team, rollouts.

    ``diff_pct`` = 100 * mean(cost_a - cost_b) / mean(cost_b) over the seeds both reached, with
    its 95% CI; positive means ``a`` drives further.
    """
    ok = df[df["ok"]]
    keys = ["env", "mode", "ugvs", "uavs", "rollouts"]
    left = ok[ok["planner"] == a][[*keys, "seed", "cost"]]
    right = ok[ok["planner"] == b][[*keys, "seed", "cost"]]
    both = left.merge(right, on=[*keys, "seed"], suffixes=("_a", "_b"))
    rows = []
    for cell, grp in both.groupby(keys, sort=True):
        per = 100.0 * (grp["cost_a"] - grp["cost_b"]) / grp["cost_b"].mean()
        m, ci = mean_ci95(per.tolist())
        rows.append({**dict(zip(keys, cell, strict=True)), "a": a, "b": b, "n": len(grp),
                     "diff_pct": round(m, 2),
                     "diff_ci95": round(ci, 2) if math.isfinite(ci) else math.nan})
    return pd.DataFrame(rows)


def compare_md(tables: list[pd.DataFrame]) -> str:
    """Markdown tables of the paired cost difference between the planners of several studies."""
    lines = ["Paired travel-cost difference, 100 * mean(cost_A - cost_B) / mean(cost_B) on the "
             f"same seeds (positive: A drives further), ± {CI_NAME}.", ""]
    for t in tables:
        if t.empty:
            continue
        a, b = t["a"].iloc[0], t["b"].iloc[0]
        lines += [f"### {a} against {b}", "",
                  "| mode | env | UGVs | UAVs | rollouts | difference | n |", "|---|---|---|---|---|---|---|"]
        for r in t.itertuples():
            lines.append(f"| {r.mode} | {r.env} | {r.ugvs} | {r.uavs} | {r.rollouts} | "
                         f"{_fmt(r.diff_pct, 2)}% ± {_fmt(r.diff_ci95, 2)} | {r.n} |")
        lines.append("")
    return "\n".join(lines)


def _fmt(x: float, nd: int = 1) -> str:
    return "--" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{nd}f}"


def table_md(summary: pd.DataFrame) -> str:
    """Markdown in the layout of the paper's Table 1 (one block per mode and rollouts)."""
    lines: list[str] = []
    for (mode, rollouts), blk in summary.groupby(["mode", "rollouts"], sort=False):
        envs = list(dict.fromkeys(blk["env"]))
        lines.append(f"### {mode} simulator, {rollouts} rollouts\n")
        lines.append(f"Distance = mean travel cost (m) ± {CI_NAME}, (↓ reduction against CTP on the "
                     "same seeds; the paper's in brackets); AP and plan time in seconds per "
                     "decision; steps = decisions per mission; n = seeds.\n")
        head = "| UGVs | planner | UAVs | " + " | ".join(
            f"{e} distance | AP | plan | steps | n" for e in envs) + " |"
        lines += [head, "|" + "---|" * (3 + 5 * len(envs))]
        for ugvs, ublk in blk.groupby("ugvs", sort=True):
            cells = ublk.assign(order=ublk["planner"].map(
                lambda p: ORDER.index(p) if p in ORDER else 99)).sort_values(["uavs", "order"])
            keys = list(dict.fromkeys(zip(cells["planner"], cells["uavs"], strict=True)))
            keys.sort(key=lambda k: (k[0] != "ctp", k[1], ORDER.index(k[0]) if k[0] in ORDER
                                     else 99))
            for planner, uavs in keys:
                row = [str(ugvs), NAMES.get(planner, planner), str(uavs)]
                for e in envs:
                    c = cells[(cells["env"] == e) & (cells["planner"] == planner)
                              & (cells["uavs"] == uavs)]
                    if c.empty:
                        row += ["", "", "", "", ""]
                        continue
                    c = c.iloc[0]
                    dist = _fmt(c.cost_mean)
                    if not math.isnan(c.cost_ci95):
                        dist += f" ± {_fmt(c.cost_ci95)}"
                    if planner != "ctp" and not math.isnan(c.reduction_pct):
                        dist += f" (↓ {_fmt(c.reduction_pct)}%"
                        paper = PAPER_REDUCTION.get((int(ugvs), int(uavs), planner))
                        if paper is not None and e in PAPER_ENVS and int(rollouts) == 1000:
                            dist += f"; paper {paper[PAPER_ENVS.index(e)]:.1f}%"
                        dist += ")"
                    ap = _fmt(c.ap_time_mean_s, 3) if planner in ("sap-iap", "sap-liap") else "--"
                    row += [dist, ap, _fmt(c.plan_time_mean_s, 2), _fmt(c.decisions_mean, 0),
                            str(int(c.n))]
                lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


def reductions_md(summary: pd.DataFrame) -> str:
    """Compact view: reduction against CTP (%, ± 95% CI) per team and planner, the paper's beside."""
    lines: list[str] = []
    for (mode, rollouts), blk in summary.groupby(["mode", "rollouts"], sort=False):
        envs = list(dict.fromkeys(blk["env"]))
        n = blk.loc[blk["planner"] != "ctp", "n_paired"]
        if n.empty:  # CTP alone: nothing to reduce
            continue
        seeds = f"{int(n.min())}" if n.min() == n.max() else f"{int(n.min())}-{int(n.max())}"
        lines += [f"Travel-cost reduction against CTP, {mode} simulator, {rollouts} rollouts, "
                  f"{seeds} paired seeds per cell: ours ± {CI_NAME} (paper's Table 1)", "",
                  "| UGVs x UAVs | planner | " + " | ".join(envs) + " | seeds |",
                  "|" + "---|" * (3 + len(envs))]
        rows = blk[blk["planner"] != "ctp"].assign(order=blk["planner"].map(
            lambda p: ORDER.index(p) if p in ORDER else 99)).sort_values(["ugvs", "uavs", "order"])
        for (ugvs, uavs, planner), _ in rows.groupby(["ugvs", "uavs", "planner"], sort=False):
            row = [f"{ugvs} x {uavs}", NAMES.get(planner, planner)]
            paper = PAPER_REDUCTION.get((int(ugvs), int(uavs), planner))
            for e in envs:
                c = rows[(rows["env"] == e) & (rows["ugvs"] == ugvs) & (rows["uavs"] == uavs)
                         & (rows["planner"] == planner)]
                if c.empty:
                    row.append("")
                    continue
                c = c.iloc[0]
                cell = f"{_fmt(c.reduction_pct)} ± {_fmt(c.reduction_ci95)}"
                if paper is not None and e in PAPER_ENVS and int(rollouts) == 1000:
                    cell += f" ({paper[PAPER_ENVS.index(e)]:.1f})"
                row.append(cell)
            cell_n = rows[(rows["ugvs"] == ugvs) & (rows["uavs"] == uavs)
                          & (rows["planner"] == planner)]["n_paired"]
            row.append(str(int(cell_n.min())) if cell_n.min() == cell_n.max()
                       else f"{int(cell_n.min())}-{int(cell_n.max())}")
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


def _teams(blk: pd.DataFrame) -> list[tuple[int, int]]:
    """The (UGVs, UAVs) teams of a block of cells (CTP's UAV-less cells count with their UGVs)."""
    return sorted({(int(u), int(m)) for u, m in zip(blk["ugvs"], blk["uavs"], strict=True)
                   if m > 0}) or [(int(u), 0) for u in sorted(set(blk["ugvs"]))]


def _cell(sel: pd.DataFrame, planner: str, uavs: int) -> pd.DataFrame:
    no_uav = planner in ("ctp", "clairvoyant", "optimistic", "exact")
    return sel[(sel["planner"] == planner) & ((sel["uavs"] == uavs) | no_uav)]


def _finite(x: float) -> float:
    return x if math.isfinite(x) else 0.0


def study_plots(summary: pd.DataFrame, out: Path, rows: pd.DataFrame | None = None) -> list[Path]:
    """The report's plots, per simulator mode: ``reduction_<mode>.png`` (the headline: each
    scouting planner's reduction against CTP with its CI, the clairvoyant bound as a line, the
    paper's value as a marker), ``distance_<mode>.png`` (mean travel distance) and
    ``decision_time_<mode>.png`` (mean decision time over the runs, ``rows``, with its CI)."""
    matplotlib.use("Agg")

    written = []
    for (mode, rollouts), blk in summary.groupby(["mode", "rollouts"], sort=False):
        # one set of plots per mode and rollouts (they showed the first rollouts' cells only);
        # named by the mode alone where the mode has one rollouts value, as before
        several = summary[summary["mode"] == mode]["rollouts"].nunique() > 1
        tag = f"{mode}_r{rollouts}" if several else str(mode)
        envs = list(dict.fromkeys(blk["env"]))
        teams = _teams(blk)
        planners = [p for p in ORDER if p in set(blk["planner"])]
        written.append(_reduction_plot(blk, tag, envs, teams, planners, out,
                                       paper_values=int(rollouts) == 1000))
        fig, axes = plt.subplots(len(teams), len(envs), figsize=(4.2 * len(envs),
                                 2.8 * len(teams)), squeeze=False)
        for i, (ugvs, uavs) in enumerate(teams):
            for j, env in enumerate(envs):
                ax = axes[i][j]
                sel = blk[(blk["env"] == env) & (blk["ugvs"] == ugvs)]
                vals, errs, labels = [], [], []
                for p in planners:
                    c = _cell(sel, p, uavs)
                    if c.empty:
                        continue
                    vals.append(float(c["cost_mean"].iloc[0]))
                    errs.append(_finite(float(c["cost_ci95"].iloc[0])))
                    labels.append(NAMES.get(p, p))
                ax.bar(range(len(vals)), vals, yerr=errs, color="#4a7fc1", capsize=3)
                ax.set_xticks(range(len(vals)), labels, rotation=30, fontsize=7)
                ax.set_title(f"{env}: {ugvs} UGV, {uavs} UAV", fontsize=9)
                ax.set_ylabel("travel distance (m)", fontsize=8)
        fig.text(0.01, 0.005, f"error bars: {CI_NAME} of the mean; {rollouts} rollouts",
                 fontsize=7)
        fig.tight_layout(rect=(0.0, 0.03, 1.0, 1.0))
        path = out / f"distance_{tag}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
        written.append(_decision_time_plot(blk, None if rows is None else rows[
            rows["rollouts"] == rollouts], str(mode), planners, out, tag, int(rollouts)))
    return written


def _reduction_plot(blk: pd.DataFrame, mode: str, envs: list[str], teams: list[tuple[int, int]],
                    planners: list[str], out: Path, paper_values: bool = True) -> Path:
    """``reduction_<mode>.png`` (``mode``: the file's tag); ``paper_values``: mark the paper's
    Table 1 values (its cells are at 1000 rollouts, as table.md shows them)."""
    scouts = [p for p in planners if p not in ("ctp", "clairvoyant")]
    fig, axes = plt.subplots(len(envs), 1, figsize=(max(6.0, 0.35 * len(teams) * max(1, len(scouts))
                                                        + 1.5), 2.4 * len(envs) + 0.8),
                             squeeze=False, sharex=True)
    width = 0.8 / max(1, len(scouts))
    diamonds = False  # (the paper's values, where it has the cell)
    colours = plt.get_cmap("tab10")
    for j, env in enumerate(envs):
        ax = axes[j][0]
        for t, (ugvs, uavs) in enumerate(teams):
            sel = blk[(blk["env"] == env) & (blk["ugvs"] == ugvs)]
            bound = _cell(sel, "clairvoyant", uavs)
            if not bound.empty and math.isfinite(float(bound["reduction_pct"].iloc[0])):
                ax.hlines(float(bound["reduction_pct"].iloc[0]), t - 0.45, t + 0.45, colors="k",
                          linestyles="--", linewidth=1.2,
                          label="clairvoyant bound" if t == 0 else None)
            for k, p in enumerate(scouts):
                c = _cell(sel, p, uavs)
                if c.empty:
                    continue
                x = t - 0.4 + width * (k + 0.5)
                ax.bar(x, float(c["reduction_pct"].iloc[0]), width,
                       yerr=_finite(float(c["reduction_ci95"].iloc[0])), capsize=2,
                       color=colours(k), label=NAMES.get(p, p) if t == 0 else None)
                paper = PAPER_REDUCTION.get((ugvs, uavs, p)) if paper_values else None
                if paper is not None and env in PAPER_ENVS:
                    ax.plot(x, paper[PAPER_ENVS.index(env)], marker="D", color="k", markersize=4,
                            markerfacecolor="white", linestyle="none",
                            label=None if diamonds else "paper")
                    diamonds = True
        ax.axhline(0.0, color="0.6", linewidth=0.8)
        ax.set_xticks(range(len(teams)), [f"{u} UGV\n{m} UAV" for u, m in teams], fontsize=7)
        ax.set_title(env, fontsize=9)
        ax.set_ylabel("reduction vs CTP (%)", fontsize=8)
    handles, labels = axes[0][0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="upper center", ncol=min(6, len(handles)), fontsize=7,
                   frameon=False)
    fig.text(0.01, 0.005, f"bars: mean paired reduction against CTP on the same seeds; error bars: "
             f"{CI_NAME}\ndashed: the clairvoyant bound's reduction"
             + ("; diamonds: the paper's Table 1" if diamonds else ""), fontsize=6)
    fig.tight_layout(rect=(0.0, 0.05, 1.0, 1.0 - 0.35 / (2.4 * len(envs) + 0.8)))
    path = out / f"reduction_{mode}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _decision_time_plot(blk: pd.DataFrame, rows: pd.DataFrame | None, mode: str,
                        planners: list[str], out: Path, tag: str | None = None,
                        rollouts: int | None = None) -> Path:
    shown = [p for p in planners if p != "clairvoyant"]  # (the bound does not decide)
    means, errs = [], []
    for p in shown:
        if rows is not None:
            sel = rows[(rows["mode"] == mode) & (rows["planner"] == p) & rows["ok"]]
            m, ci = mean_ci95(sel["plan_time_mean_s"].dropna().tolist()) if len(sel) else (
                math.nan, math.nan)
        else:
            m, ci = float(blk[blk["planner"] == p]["plan_time_mean_s"].mean()), math.nan
        means.append(m)
        errs.append(_finite(ci))
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.bar(range(len(shown)), means, yerr=errs, capsize=3, color="#c1704a")
    ax.set_xticks(range(len(shown)), [NAMES.get(p, p) for p in shown], rotation=20)
    ax.set_ylabel("mean decision time (s)")
    positive = [m for m in means if math.isfinite(m) and m > 0]
    if positive and max(positive) > 20 * min(positive):
        ax.set_yscale("log")  # (planners apart by orders of magnitude)
    ax.set_title(f"decision time per planner ({mode} simulator"
                 + (f", {rollouts} rollouts)" if rollouts is not None else ")"), fontsize=10)
    fig.text(0.01, 0.005, f"bars: mean over the runs of each run's mean decision time\nerror "
             f"bars: {CI_NAME}", fontsize=7)
    fig.tight_layout(rect=(0.0, 0.07, 1.0, 1.0))
    path = out / f"decision_time_{tag or mode}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def build_report(out: str | Path) -> pd.DataFrame:
    """Rebuild ``summary.csv``, ``table.md``, the plots and ``index.html`` of a batch folder from
    results.csv."""
    out = Path(out)
    results = out / "results.csv"
    if not results.exists():
        raise NetworkError(f"no results.csv in {out}")
    df = load(results)
    if df.empty:
        raise NetworkError(f"{results} has no rows yet")
    summary = cell_table(df)
    summary.to_csv(out / "summary.csv", index=False, lineterminator="\n")
    (out / "table.md").write_text(table_md(summary))
    (out / "reductions.md").write_text(reductions_md(summary))
    planners = set(df["planner"])
    pairs = [compare(df, a, b) for a, b in DEFAULT_PAIRS if a in planners and b in planners]
    written = {out / "summary.csv", out / "table.md", out / "reductions.md"}
    if any(not t.empty for t in pairs):
        (out / "compare.md").write_text(compare_md(pairs))
        written.add(out / "compare.md")
    shares = None
    if {"ctp", "clairvoyant"} <= planners:
        shares = bound_shares(df)
        if not shares.empty:
            (out / "shares.md").write_text(shares_md(shares))
            written.add(out / "shares.md")
    written |= set(study_plots(summary, out, df))
    # the reports of an earlier build that this one has nothing for (their rows are gone, or
    # the grid changed) would be linked and read as this one's: in a batch folder, a file of a
    # name a build writes goes, unless the folder held it when the batch took it over
    marker = read_marker(out) or {}
    if marker.get("command") == "batch":
        kept = set(marker.get("kept", []))
        for old in out.iterdir():
            if (STALE_REPORTS.fullmatch(old.name) and old not in written
                    and old.name not in kept and old.is_file()):
                old.unlink()
    write_index_page(out, summary, shares)
    return summary


#: the names of the report files a build writes, and removes where it builds none this time
#: (``index.html`` is always written; the hazard maps are the batch's, not the report's)
STALE_REPORTS = re.compile(r"compare\.md|shares\.md|"
                           r"(reduction|distance|decision_time)_(graph|sumo)(_r\d+)?\.png")
