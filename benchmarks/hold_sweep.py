"""What holding buys and costs: a planner's rows of a batch folder rerun with UGVs that may hold.

    python benchmarks/hold_sweep.py reports/table1 --envs bridges,random --teams 1x1,2x1 \\
        --seeds 20 --planner sap-iap --hold-costs 1,0.5,0.25 [--workers 2]

For each hold cost (``MCTSConfig.hold_cost``, metres per second held) the planner's runs of the
folder's first ``--seeds`` seeds in the given cells are rerun as the batch ran them
(:func:`cosim.batch.run_one`, the tasks from the folder's ``config.toml``) with holds allowed.
Prints per cell the share of the bound's saving against CTP (``100 * sum(CTP - planner) /
sum(CTP - bound)`` with its 95% paired bootstrap interval, :func:`cosim.shares.share_interval`;
the folder's CTP and bound rows, the seeds where every run reached) of the
folder's rows and of each hold cost, with the mean metres driven and the mean mission time (s),
CTP's time beside them.  The rows are in ``--out`` (JSON lines).
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from sapcosim.cosim.batch import run_one
from sapcosim.cosim.batch_config import expand, load_config
from sapcosim.cosim.results import read_results, run_key
from sapcosim.cosim.shares import share_interval


def _reached(row: dict[str, Any]) -> bool:
    return str(row["reached"]) == "True"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("batch_dir", type=Path)
    ap.add_argument("--envs", default="bridges,random")
    ap.add_argument("--teams", default="1x1,2x1", help="UGVs x UAVs, comma-separated")
    ap.add_argument("--seeds", type=int, default=20, help="the first N seeds")
    ap.add_argument("--planner", default="sap-iap")
    ap.add_argument("--hold-costs", default="1,0.5,0.25")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path("runs/hold_sweep.jsonl"))
    args = ap.parse_args()
    envs = args.envs.split(",")
    teams = [tuple(int(x) for x in t.split("x")) for t in args.teams.split(",")]
    costs = [float(c) for c in args.hold_costs.split(",")]
    ref = {run_key(r): r for r in read_results(args.batch_dir / "results.csv")}
    tasks = [t for t in expand(load_config(args.batch_dir / "config.toml"), args.batch_dir)
             if t["env"] in envs and (int(t["ugvs"]), int(t["uavs"])) in teams
             and int(t["seed"]) < args.seeds and t["planner"] == args.planner]
    jobs = [dict(t, hold_cost=c) for c in costs for t in tasks]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    rows: dict[tuple[float, tuple], dict[str, Any]] = {}
    with ProcessPoolExecutor(args.workers) as pool, args.out.open("a") as fh:
        for job, row in zip(jobs, pool.map(run_one, jobs), strict=True):
            rows[(job["hold_cost"], run_key(job))] = row
            fh.write(json.dumps({"hold_cost": job["hold_cost"], "row": row}) + "\n")
            fh.flush()
    cells: dict[tuple[str, int, int], list[dict[str, Any]]] = defaultdict(list)
    for t in tasks:
        cells[(t["env"], int(t["ugvs"]), int(t["uavs"]))].append(t)
    print("| cell | hold cost | seeds | share of the bound's saving | metres driven | mission s "
          "| CTP's mission s |")
    print("|---|---|---|---|---|---|---|")
    for (env, u, a), ts in cells.items():
        used = []
        for t in ts:
            k = run_key(t)
            ctp = ref.get((env, t["mode"], "ctp", u, 0, t["rollouts"], t["seed"]))
            bound = ref.get((env, t["mode"], "clairvoyant", u, 0, t["rollouts"], t["seed"]))
            runs = [ref.get(k)] + [rows[(c, k)] for c in costs]
            if ctp and bound and all(r is not None and _reached(r) for r in runs) and \
                    _reached(ctp) and _reached(bound):
                used.append((ctp, bound, runs))
        if not used:
            continue
        ctp_c = np.array([float(c["cost"]) for c, _, _ in used])
        bound_c = np.array([float(b["cost"]) for _, b, _ in used])
        n = len(used)
        ctp_t = sum(float(c["mission_time_s"]) for c, _, _ in used) / n
        for i, label in enumerate(["none (the folder's rows)", *(f"{c:g}" for c in costs)]):
            mine = np.array([float(r[i]["cost"]) for _, _, r in used])
            t_mean = sum(float(r[i]["mission_time_s"]) for _, _, r in used) / n
            sh, lo, hi = share_interval(ctp_c, mine, bound_c, np.random.default_rng(0))
            share = f"{sh:.1f}% [{lo:.0f}, {hi:.0f}]" if np.isfinite(sh) else \
                "(no saving to share)"
            print(f"| {env} {u} x {a} | {label} | {n} | {share} | {mine.mean():.1f} | "
                  f"{t_mean:.1f} | {ctp_t:.1f} |")


if __name__ == "__main__":
    main()
