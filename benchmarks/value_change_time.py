"""SAP-IAP's Monte Carlo value change at a mission's first decision, at city scale.

    python benchmarks/value_change_time.py [--cases brunswick,district,town400] [--reps 5]
                                           [--samples 1000] [--shared ../shared/data]
                                           [--cache runs/scale]

On the cases of ``benchmarks/scale.py`` (the same graphs and teams), pinned to one core: the
seconds :func:`sap.pruning.robot_value_changes` takes for the whole team at the start (median and
range over ``--reps`` calls, each with its own seed, after one warm-up call that compiles the
kernels), how many of the sampled worlds let each UGV reach its goal (the others count neither
way and are not searched), and a checksum of the values of the last call (the sum over UGVs and
PBPs, metres), which must not move when only the speed of the code changes.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
from scale import DEFAULT_SHARED, problem  # the benchmarks folder is on sys.path

from sapcosim.sap.belief import initial_state
from sapcosim.sap.paths import BatchedPaths, reachable_from_position
from sapcosim.sap.pruning import robot_value_changes
from sapcosim.sap.worlds import sample_blocked


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="brunswick,district,town400")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--shared", type=Path, default=DEFAULT_SHARED)
    ap.add_argument("--cache", type=Path, default=Path("runs/scale"))
    args = ap.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print(f"{'case':<10} {'uncertain':>9} {'UGVs':>4} {'median s':>9} {'min s':>7} {'max s':>7} "
          f"{'reaching worlds per UGV':<28} checksum m")
    for case in args.cases.split(","):
        graph, team, _ = problem(case, args.shared, args.cache)
        paths = BatchedPaths(graph)
        state = initial_state(graph, team, [team[0][0]])
        robot_value_changes(graph, state, np.random.default_rng(0), 50, paths)  # compile
        times = []
        vcs: dict[int, np.ndarray] = {}
        for rep in range(args.reps):
            rng = np.random.default_rng(rep)
            t0 = time.perf_counter()
            vcs = robot_value_changes(graph, state, rng, args.samples, paths)
            times.append(time.perf_counter() - t0)
        # the share of the last call's draws in which each UGV reaches its goal (the estimator
        # draws its worlds UGV after UGV and takes nothing else from the generator)
        rng = np.random.default_rng(args.reps - 1)
        shares = []
        for pos, goal in zip(state.ugv_pos, state.ugv_goal, strict=True):
            worlds = sample_blocked(graph, state.status, rng, args.samples)
            need = [pos[0]] if pos[1] < 0 else [pos[0], pos[1]]
            reach = paths.reach_targets(worlds, [goal], need)[0]
            shares.append(float(reachable_from_position(graph, reach, pos).mean()))
        live = " ".join(f"{100 * s:.0f}%" for s in shares)
        print(f"{case:<10} {graph.n_pbps:>9} {len(team):>4} {np.median(times):>9.3f} "
              f"{min(times):>7.3f} {max(times):>7.3f} {live:<28} "
              f"{sum(float(v.sum()) for v in vcs.values()):.6f}", flush=True)


if __name__ == "__main__":
    main()
