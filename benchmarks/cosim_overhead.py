"""Co-simulation overhead and the demo mission's wall time.

    taskset -c 0 python benchmarks/cosim_overhead.py [--seeds 3]

Overhead = all wall time of a mission that is not spent in the planner (SUMO steps, libsumo calls,
rerouting, UAV kinematics, bookkeeping), as a fraction of the mission's wall time.  Runs the
bundled networks with CTP and SAP-LIAP (1 UGV + 1 UAV, 2 UGVs + 1 UAV, and with 200 background
vehicles), then times the README's demo command (``cosim run`` on the river city) end to end,
process start-up included.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.sumo_net import bundled_net


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--rollouts", type=int, default=1000)
    args = ap.parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import torch

    torch.set_num_threads(1)
    cases = [("ctp", 1, 0, 0), ("sap-liap", 1, 1, 0), ("sap-liap", 2, 1, 0),
             ("sap-liap", 1, 1, 200)]
    print(f"{'network':8} {'planner':9} {'team':>5} {'bg':>4} {'wall s':>7} {'plan s':>7} "
          f"{'overhead':>9} {'sim s':>6} {'steps':>6}")
    worst = 0.0
    for env in ("bridges", "islands", "random"):
        for planner, ugvs, uavs, bg in cases:
            walls, plans, sims, steps = [], [], [], []
            for seed in range(args.seeds):
                cfg = CosimConfig(background_vehicles=bg)
                spec = MissionSpec(str(bundled_net(env)), planner, ugvs, uavs, seed,
                                   rollouts=args.rollouts, cosim=cfg)
                res, _ = run_mission(spec)
                walls.append(res.wall_s)
                plans.append(res.plan_time_s)
                sims.append(res.mission_time_s)
                steps.append(res.sim_steps)
            over = 1.0 - np.sum(plans) / np.sum(walls)
            worst = max(worst, over)
            print(f"{env:8} {planner:9} {ugvs}+{uavs:<3} {bg:4d} {np.mean(walls):7.2f} "
                  f"{np.mean(plans):7.2f} {100 * over:8.1f}% {np.mean(sims):6.1f} "
                  f"{np.mean(steps):6.0f}", flush=True)
    print(f"largest overhead: {100 * worst:.1f}% of a mission's wall time")
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [str(Path(sys.executable).with_name("cosim")), "run", "--planner", "sap-liap",
               "--ugvs", "1", "--uavs", "1", "--seed", "0", "--out", str(Path(tmp) / "demo"),
               "--quiet"]
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.perf_counter() - t0
    print(f"demo mission (`cosim run`, process start-up included): {wall:.1f} s, rc={proc.returncode}")
    print(proc.stdout.strip())


if __name__ == "__main__":
    main()
