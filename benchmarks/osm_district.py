"""Import time of a real OSM district and SAP-LIAP with 3 UGVs and 2 UAVs on it.

    taskset -c 0 python benchmarks/osm_district.py [--osm ../shared/data/osm/bad_hersfeld_centre.osm.gz]

Prints the wall time of ``import_osm`` (netconvert included), then runs SAP-LIAP missions with
3 UGVs + 2 UAVs in the SUMO co-simulation and prints the median and p90 decision time and the
whole mission's wall time.  Map data © OpenStreetMap contributors (ODbL).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.osm_import.importer import import_osm


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--osm", default="../shared/data/osm/bad_hersfeld_centre.osm.gz")
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--planner", default="sap-liap")
    ap.add_argument("--ugvs", type=int, default=3)
    ap.add_argument("--uavs", type=int, default=2)
    args = ap.parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import torch

    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        meta = import_osm(args.osm, Path(tmp) / "district")
        print(f"import {Path(args.osm).name}: {time.perf_counter() - t0:.2f} s "
              f"({meta['junctions']} junctions, {meta['roads']} roads, {meta['uncertain_roads']} "
              f"uncertain; netconvert {meta['netconvert_s']:.2f} s)", flush=True)
        net = str(Path(tmp) / "district" / "district.net.xml")
        plan: list[float] = []
        for seed in range(args.seeds):
            spec = MissionSpec(net, args.planner, args.ugvs, args.uavs, seed)
            res, _ = run_mission(spec)
            plan += res.plan_times_s
            print(f"seed {seed}: {'reached' if res.reached else 'FAILED ' + res.error}, cost "
                  f"{res.cost:.0f} m, {res.decisions} decisions, median decision "
                  f"{np.median(res.plan_times_s):.2f} s, mission wall {res.wall_s:.1f} s "
                  f"(SUMO time {res.mission_time_s:.0f} s)", flush=True)
        print(f"{args.planner} {args.ugvs} UGVs + {args.uavs} UAVs: median decision "
              f"{np.median(plan):.2f} s, p90 {np.percentile(plan, 90):.2f} s over {len(plan)}")


if __name__ == "__main__":
    main()
