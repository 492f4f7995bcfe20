"""District study: real OSM districts, teams of 2-3 UGVs and 1-2 UAVs, CTP against SAP-DAP and SAP-LIAP.

    python experiments/district_study.py --osm-dir ../shared/data/osm --seeds 3 --workers 2 \\
        --out runs/districts

Imports every ``*.osm.gz`` / ``*.osm`` / ``*.osm.pbf`` of ``--osm-dir`` (``cosim import-osm``, the
default hazard model), then runs one SUMO co-simulated mission per (district, team, planner, seed);
seed ``s`` is the same hidden world and the same starts and goals for every planner.  Each mission
keeps its run folder; ``results.csv`` gets one row per mission as it ends (a rerun skips finished
ones), and the closing table gives the mean travel cost and the paired reduction against CTP.
Map data © OpenStreetMap contributors (ODbL).
"""

from __future__ import annotations

import argparse
import csv
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np

TEAMS = [(2, 1), (3, 2)]
PLANNERS = ["ctp", "sap-dap", "sap-liap"]
COLUMNS = ["district", "ugvs", "uavs", "planner", "seed", "cost", "mission_time_s", "decisions",
           "plan_time_mean_s", "plan_time_max_s", "reached", "error", "run_dir"]


def one_mission(net: str, district: str, ugvs: int, uavs: int, planner: str, seed: int,
                rollouts: int, out: str) -> dict:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import torch

    torch.set_num_threads(1)
    from sapcosim.cosim.runner import MissionSpec, run_mission

    run_dir = Path(out) / "missions" / f"{district}-{ugvs}x{uavs}-{planner}-s{seed}"
    spec = MissionSpec(net, planner, ugvs, uavs, seed, rollouts=rollouts)
    res, summary = run_mission(spec, run_dir)
    return {"district": district, "ugvs": ugvs, "uavs": uavs, "planner": planner, "seed": seed,
            "cost": round(res.cost, 2), "mission_time_s": round(res.mission_time_s, 2),
            "decisions": res.decisions, "plan_time_mean_s": summary["plan_time_mean_s"],
            "plan_time_max_s": summary["plan_time_max_s"], "reached": res.reached,
            "error": res.error, "run_dir": str(run_dir)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--osm-dir", default="../shared/data/osm")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default="runs/districts")
    args = ap.parse_args()
    from sapcosim.osm_import.importer import import_osm

    out = Path(args.out)
    nets: dict[str, str] = {}
    for src in sorted(Path(args.osm_dir).iterdir()):
        if not src.name.endswith((".osm", ".osm.gz", ".osm.pbf")):
            continue
        name = src.name.split(".")[0]
        target = out / "nets" / name
        if not (target / "district.net.xml").exists():
            meta = import_osm(src, target)
            print(f"imported {name}: {meta['junctions']} junctions, {meta['uncertain_roads']} "
                  f"uncertain roads, {meta['total_s']:.1f} s", flush=True)
        nets[name] = str(target / "district.net.xml")
    results = out / "results.csv"
    rows = list(csv.DictReader(results.open())) if results.exists() else []
    done = {(r["district"], int(r["ugvs"]), int(r["uavs"]), r["planner"], int(r["seed"]))
            for r in rows}
    jobs = [(nets[d], d, u, m, p, s, args.rollouts, str(out)) for d in nets for u, m in TEAMS
            for s in range(args.seeds) for p in PLANNERS if (d, u, m, p, s) not in done]
    print(f"{len(jobs)} missions to run ({len(done)} done)", flush=True)
    new_file = not results.exists()
    with ProcessPoolExecutor(max_workers=args.workers) as pool, results.open("a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        if new_file:
            w.writeheader()
        for fut in as_completed([pool.submit(one_mission, *j) for j in jobs]):
            row = fut.result()
            w.writerow(row)
            fh.flush()
            rows.append({k: str(v) for k, v in row.items()})
            print(f"{row['district']} {row['ugvs']}x{row['uavs']} {row['planner']} s{row['seed']}: "
                  f"{row['cost']:.0f} m, {row['decisions']} decisions, mean decision "
                  f"{row['plan_time_mean_s']:.2f} s", flush=True)
    print(f"\n{'district':22} {'team':5} {'planner':9} {'n':>2} {'cost m':>9} {'vs CTP':>8} "
          f"{'decision s':>10}")
    for d in nets:
        for u, m in TEAMS:
            sel = [r for r in rows if r["district"] == d and int(r["ugvs"]) == u
                   and int(r["uavs"]) == m]
            base = {int(r["seed"]): float(r["cost"]) for r in sel if r["planner"] == "ctp"}
            for p in PLANNERS:
                mine = {int(r["seed"]): r for r in sel if r["planner"] == p}
                seeds = sorted(set(mine) & set(base))
                if not seeds:
                    continue
                cost = np.mean([float(mine[s]["cost"]) for s in seeds])
                red = 100 * (np.mean([base[s] for s in seeds]) - cost) / np.mean(
                    [base[s] for s in seeds])
                dec = np.mean([float(mine[s]["plan_time_mean_s"]) for s in seeds])
                print(f"{d:22} {u}x{m:<3} {p:9} {len(seeds):2d} {cost:9.0f} {red:7.1f}% {dec:10.2f}")
    print("\nMap data © OpenStreetMap contributors (ODbL 1.0).")


if __name__ == "__main__":
    main()
