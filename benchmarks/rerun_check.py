"""Rerun committed batch rows and compare them exactly: did a change alter any plan, and how much
faster is it?

    python benchmarks/rerun_check.py reports/paper_table1 --seed 0 [--workers 2] [--env random]
                                     [--shuffle-outcomes]

Takes the rows of ``--seed`` from ``DIR/results.csv``, reruns each as the batch would (the tasks
come from ``DIR/config.toml`` through :func:`cosim.batch_config.expand`) and reports the rows whose cost
per UGV or number of decisions differ, and the summed run wall time then and now (CPU seconds:
each run is single-threaded).  ``--shuffle-outcomes`` reruns them with the searches' random stream
of before 2026-12-23 22:23 (batch key ``shuffle_outcomes``; the folder's ``batch.json`` turns it
on where it recorded it), which the rows made before then need, e.g. ``reports/paper_table1``.
Rows made along an IAP widening order that no longer exists (order 1: widened SAP-IAP / SAP-LIAP
rows of a folder that records no order, e.g. ``reports/table1_widen``) are not rerun; the script
says how many.
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from sapcosim.cosim.batch import run_one, search_settings, with_search_settings
from sapcosim.cosim.batch_config import expand, load_config
from sapcosim.cosim.results import read_results, run_key
from sapcosim.sap.errors import InputError
from sapcosim.sap.pruning import iap_order_of


def _order_exists(order: int | None) -> bool:
    try:
        iap_order_of(order)
    except InputError:
        return False
    return True


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("batch_dir", type=Path)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--env", action="append", help="only these environments (repeatable)")
    ap.add_argument("--shuffle-outcomes", action="store_true",
                    help="the searches' random stream of the rows made before 2026-12-23 22:23")
    args = ap.parse_args()
    old = {run_key(r): r for r in read_results(args.batch_dir / "results.csv")
           if int(r["seed"]) == args.seed and (not args.env or r["env"] in args.env)}
    settings_file = args.batch_dir / "batch.json"
    settings = json.loads(settings_file.read_text())["settings"] if settings_file.exists() else {}
    # the search settings its runs were made with (batch.json), not today's defaults, which the
    # folder's copy of the config may leave unsaid
    made_with = search_settings(settings)
    made_with["shuffle_outcomes"] |= args.shuffle_outcomes
    tasks = [with_search_settings(t, made_with)
             for t in expand(load_config(args.batch_dir / "config.toml"), args.batch_dir)
             if run_key(t) in old]
    gone = [t for t in tasks if not _order_exists(t.get("iap_widening_order"))]
    if gone:
        tasks = [t for t in tasks if t not in gone]
        print(f"{len(gone)} rows made along IAP widening order "
              f"{gone[0]['iap_widening_order']}, which no longer exists: not rerun", flush=True)
    t0 = time.perf_counter()
    differ, wall_old, wall_new = 0, 0.0, 0.0
    with ProcessPoolExecutor(args.workers) as pool:
        for task, row in zip(tasks, pool.map(run_one, tasks), strict=True):
            ref = old[run_key(task)]
            wall_old += float(ref["wall_s"])
            wall_new += float(row["wall_s"])
            if row["cost_per_ugv"] != ref["cost_per_ugv"] or \
                    int(row["decisions"]) != int(ref["decisions"]):
                differ += 1
                print(f"DIFF {run_key(task)}: {ref['cost_per_ugv']} -> {row['cost_per_ugv']} "
                      f"{row['error']}", flush=True)
    print(f"{len(tasks)} runs of seed {args.seed}, {differ} differ; run wall time then "
          f"{wall_old:.0f} s, now {wall_new:.0f} s ({wall_old / max(wall_new, 1e-9):.1f}x); "
          f"elapsed {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
