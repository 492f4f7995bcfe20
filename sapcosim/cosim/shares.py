"""Share of the clairvoyant saving: how much of what a clairvoyant team saves against CTP a planner
saves, on the same worlds (``shares.md`` of ``cosim report``).

For a planner's cell (environment, mode, UGVs, UAVs, rollouts), over the seeds on which it, CTP
(same environment, mode, UGVs and rollouts) and the clairvoyant bound all reached::

    share = 100 * sum(cost_CTP - cost_planner) / sum(cost_CTP - cost_bound)   (%)

a ratio of paired sums, so seeds weigh by what there was to save on them.  Its 95% interval is a
paired percentile bootstrap: the seeds are resampled with replacement (:data:`RESAMPLES` times,
generator seeded with :data:`BOOTSTRAP_SEED`), all three costs of a seed together.  No saving to
share (the bound saves nothing against CTP on those seeds) gives no share.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

RESAMPLES = 2000
BOOTSTRAP_SEED = 0
KEYS = ["env", "mode", "ugvs", "rollouts"]
NAMES = {"sap": "SAP", "sap-dap": "SAP-DAP", "sap-iap": "SAP-IAP", "sap-liap": "SAP-LIAP",
         "optimistic": "optimistic", "exact": "exact"}


def share_interval(ctp: np.ndarray, planner: np.ndarray, bound: np.ndarray,
                   rng: np.random.Generator) -> tuple[float, float, float]:
    """``(share, low, high)`` in % for paired per-seed costs (metres); ``nan`` without a saving,
    and no interval (``nan``) from a single seed."""
    saved = ctp - planner
    possible = ctp - bound
    total = float(possible.sum())
    if total <= 0.0:
        return math.nan, math.nan, math.nan
    share = 100.0 * float(saved.sum()) / total
    idx = rng.integers(0, ctp.size, size=(RESAMPLES, ctp.size))
    if ctp.size < 2:  # one seed has no interval (its resamples are itself: "100 [100, 100]");
        return share, math.nan, math.nan  # (drawn all the same: the next cells' stay as they were)
    den = possible[idx].sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        boot = np.where(den > 0.0, 100.0 * saved[idx].sum(axis=1) / den, np.nan)
    if np.isnan(boot).all():
        return share, math.nan, math.nan
    lo, hi = np.nanpercentile(boot, [2.5, 97.5])
    return share, float(lo), float(hi)


def bound_shares(df: pd.DataFrame) -> pd.DataFrame:
    """One row per planner cell (not CTP, not the bound) with its share of the bound's saving:
    ``n`` seeds, ``share_pct`` with ``share_lo`` / ``share_hi`` (95% bootstrap interval), and the
    mean savings against CTP of the planner and of the bound (metres) over those seeds; and, the
    same for every planner of a team, the bound's mean saving over all the seeds where CTP and
    the bound reached (``pair_saving_m``, over ``pair_n`` seeds).  ``df``: the rows of
    :func:`cosim.report.load` (column ``ok``)."""
    ok = df[df["ok"]]
    base = ok[ok["planner"] == "ctp"][[*KEYS, "seed", "cost"]]
    bound = ok[ok["planner"] == "clairvoyant"][[*KEYS, "seed", "cost"]]
    both = base.merge(bound, on=[*KEYS, "seed"], suffixes=("_ctp", "_bound"))
    both["saving"] = both["cost_ctp"] - both["cost_bound"]
    pairs = both.groupby(KEYS)["saving"].agg(["mean", "size"])
    rows = []
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    others = ok[~ok["planner"].isin(["ctp", "clairvoyant"])]
    for cell, grp in others.groupby([*KEYS, "uavs", "planner"], sort=True):
        env, mode, ugvs, rollouts, uavs, planner = cell
        paired = grp[[*KEYS, "seed", "cost"]].merge(both, on=[*KEYS, "seed"])
        if paired.empty:
            continue
        c = paired["cost_ctp"].to_numpy(float)
        p = paired["cost"].to_numpy(float)
        b = paired["cost_bound"].to_numpy(float)
        share, lo, hi = share_interval(c, p, b, rng)
        rows.append({"env": env, "mode": mode, "ugvs": ugvs, "uavs": uavs, "planner": planner,
                     "rollouts": rollouts, "n": len(paired), "share_pct": share,
                     "share_lo": lo, "share_hi": hi, "saving_m": float((c - p).mean()),
                     "bound_saving_m": float((c - b).mean()),
                     "pair_saving_m": float(pairs.loc[(env, mode, ugvs, rollouts), "mean"]),
                     "pair_n": int(pairs.loc[(env, mode, ugvs, rollouts), "size"])})
    return pd.DataFrame(rows)


def _fmt(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{round(x) + 0:.0f}"  # (+ 0: no "-0")


def shares_md(shares: pd.DataFrame) -> str:
    """Markdown tables of :func:`bound_shares`: one per (mode, rollouts), rows by team and planner,
    a column per environment."""
    lines = ["Share of the clairvoyant bound's saving against CTP that each planner achieves on the "
             "same worlds: 100 * sum(CTP - planner) / sum(CTP - bound) over the seeds where all "
             "three reached (%), in square brackets its 95% interval (paired percentile bootstrap over the "
             f"seeds, {RESAMPLES} resamples, seed {BOOTSTRAP_SEED}); below each table the bound's "
             "mean saving against CTP over the seeds where both reached (m, and how many).", ""]
    for (mode, rollouts), blk in shares.groupby(["mode", "rollouts"], sort=False):
        envs = list(dict.fromkeys(blk["env"]))
        lines += [f"### {mode} simulator, {rollouts} rollouts", "",
                  "| UGVs x UAVs | planner | " + " | ".join(envs) + " | seeds |",
                  "|" + "---|" * (3 + len(envs))]
        for (ugvs, uavs, planner), grp in blk.groupby(["ugvs", "uavs", "planner"], sort=True):
            cells = []
            for env in envs:
                r = grp[grp["env"] == env]
                if r.empty:
                    cells.append("")
                    continue
                x = r.iloc[0]
                cells.append(f"{_fmt(x.share_pct)} [{_fmt(x.share_lo)}, {_fmt(x.share_hi)}]")
            n = grp["n"]
            seeds = f"{int(n.min())}" if n.min() == n.max() else f"{int(n.min())}-{int(n.max())}"
            lines.append(f"| {ugvs} x {uavs} | {NAMES.get(planner, planner)} | "
                         + " | ".join(cells) + f" | {seeds} |")
        saving = []
        for env in envs:
            r = blk[blk["env"] == env]
            team = r.groupby("ugvs")[["pair_saving_m", "pair_n"]].first()
            saving.append(", ".join(f"{u} UGV {x.pair_saving_m:.0f} ({int(x.pair_n)} seeds)"
                                    for u, x in team.iterrows()))
        lines += ["", "Bound's mean saving against CTP where both reached (m): "
                  + "; ".join(f"{e}: {s}" for e, s in zip(envs, saving, strict=True)), ""]
    return "\n".join(lines) + "\n"
