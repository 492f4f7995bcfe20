"""Decision-time benchmark: median wall-clock seconds per decision, one core.

    python benchmarks/bench_decision.py [--env random] [--planners ctp] [--rollouts 1000]
        [--scenarios 5] [--trials 2] [--ugvs 1] [--uavs 1] [--team-planning decoupled|joint]
        [--no-settle] [--uav-widening W]

Decisions are collected over whole missions (graph simulator) on ``--scenarios`` generated
environments x ``--trials`` worlds each, so early (large-tree) and late decisions both count.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import contextlib  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from sapcosim.networks.generators import generate  # noqa: E402
from sapcosim.sap.graph import build_graph  # noqa: E402
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, TEAM_MODES, MCTSConfig  # noqa: E402
from sapcosim.sap.registry import make_planner, planner_widening  # noqa: E402
from sapcosim.sap.simulator import run_trial  # noqa: E402
from sapcosim.sap.worlds import trial_world  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="random")
    ap.add_argument("--planners", default="ctp", help="comma-separated planner names")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--scenarios", type=int, default=5)
    ap.add_argument("--trials", type=int, default=2)
    ap.add_argument("--ugvs", type=int, default=1)
    ap.add_argument("--uavs", type=int, default=1)
    ap.add_argument("--team-planning", choices=TEAM_MODES, default="decoupled",
                    help="several UGVs: one tree per UGV (decoupled) or the paper's joint tree")
    ap.add_argument("--hold-cost", type=float, default=DEFAULT_HOLD_COST,
                    help="metres per second a UGV holds for the next observation "
                         "(MCTSConfig.hold_cost)")
    ap.add_argument("--no-hold", action="store_true", help="UGVs never hold (the paper's model)")
    ap.add_argument("--no-settle", action="store_true",
                    help="run every rollout even once the decision is settled (MCTSConfig.settle)")
    ap.add_argument("--uav-widening", type=float, default=None, metavar="W",
                    help="progressive widening of the pruned planners' drone choices "
                         "(MCTSConfig.uav_widening; default: each planner's own, 0 = top-1)")
    args = ap.parse_args()
    hold = None if args.no_hold else args.hold_cost
    with contextlib.suppress(AttributeError, OSError):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    medians: dict[str, float] = {}
    for name in args.planners.split(","):
        times: list[float] = []
        ap_times: list[float] = []
        t0 = time.perf_counter()
        for s in range(args.scenarios):
            scn = generate(args.env, s, args.ugvs, args.uavs)
            g = build_graph(scn)
            pl = make_planner(name, g, scn.ugvs,
                              MCTSConfig(rollouts=args.rollouts, team=args.team_planning,
                                         settle=not args.no_settle,
                                         hold_cost=hold, uav_widening=args.uav_widening))
            uavs = scn.uavs if name != "ctp" else []
            for t in range(args.trials):
                res = run_trial(g, pl, trial_world(g, scn.ugvs, 0, t), scn.ugvs, uavs,
                                np.random.default_rng([s, t]))
                times += res.plan_times_s
                ap_times += res.ap_times_s
        x = np.asarray(times)
        medians[name] = float(np.median(x))
        print(f"{name:>10} on {args.env} ({args.ugvs} UGV, {args.uavs} UAV, {args.rollouts} rollouts, "
              f"{args.team_planning}{'' if not args.no_settle else ', no settle'}"
              f"{', no hold' if hold is None else f', hold cost {hold:g}'}, "
              f"widening {planner_widening(name, args.uav_widening):g}): "
              f"median {np.median(x):.3f} s, p90 {np.percentile(x, 90):.3f} s, "
              f"mean {x.mean():.3f} s, max {x.max():.3f} s over {x.size} decisions; "
              f"median AP {np.median(ap_times):.4f} s; wall {time.perf_counter() - t0:.1f} s")
    if "ctp" in medians:
        for name, m in medians.items():
            if name != "ctp":
                print(f"ratio {name}/ctp median decision time: {m / medians['ctp']:.2f}")


if __name__ == "__main__":
    main()
