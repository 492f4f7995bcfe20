"""CTP against the exact optimum on small scenarios, paired on the same worlds.

    python benchmarks/ctp_vs_exact.py [--trials 200] [--rollouts 1000] [FILES...]

For every scenario (default: the bundled test fixtures) prints the exact expected optimum, the mean
cost of the exact policy and of CTP over the same sampled worlds, and CTP's paired gap in percent of
the optimum with its 95% CI.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.planners import CTPPlanner, ExactPlanner
from sapcosim.sap.scenario import load_scenario
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.stats import mean_ci95
from sapcosim.sap.worlds import trial_world

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "data"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*")
    ap.add_argument("--trials", type=int, default=200)
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    files = [Path(f) for f in args.files] or sorted(FIXTURES.glob("*.json"))
    for f in files:
        if f.name == "values.json":
            continue
        scn = load_scenario(f)
        g = build_graph(scn)
        exact = ExactPlanner(g, *scn.ugvs[0])
        ctp = CTPPlanner(g, MCTSConfig(rollouts=args.rollouts))
        a, b = [], []
        for t in range(args.trials):
            w = trial_world(g, scn.ugvs, args.seed, t)
            a.append(run_trial(g, exact, w, scn.ugvs, [], np.random.default_rng([t])).cost)
            b.append(run_trial(g, ctp, w, scn.ugvs, [],
                               np.random.default_rng([args.seed, t, 1])).cost)
        gap, ci = mean_ci95(np.array(b) - np.array(a))
        n_unc = int(((g.pbp_p > 0) & (g.pbp_p < 1)).sum())
        print(f"{f.name:<18} uncertain {n_unc:2d}  exact {exact.value:8.2f}  exact policy "
              f"{np.mean(a):8.2f}  CTP {np.mean(b):8.2f}  gap {100 * gap / exact.value:5.2f}% "
              f"± {100 * ci / exact.value:4.2f}")


if __name__ == "__main__":
    main()
