"""SAP-LIAP predictor evaluation against the Monte Carlo value change (SAP-IAP's estimator).

    python benchmarks/liap_eval.py [--beliefs 200] [--large 40] [--seed 12345]

On fresh graphs (a seed range never used in training) prints the mean per-belief Spearman
correlation between predicted and Monte Carlo v_c over the unknown PBPs, and how often the top-1
drone action (IAP score with a UAV at a random vertex) agrees; then the same on larger Delaunay
graphs (100-200 vertices) than any in training, and the median predictor time per call.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.stats import spearmanr

from cosim.gnn_pipeline import mixed_sampler
from sap.belief import TeamState
from sap.gnn import LIAPPredictor
from sap.gnn.data import delaunay_graph
from sap.graph import build_graph
from sap.paths import BatchedPaths, dijkstra
from sap.pruning import iap_scores, value_change
from sap.status import OPEN, UNKNOWN, at_node


def run(sampler, beliefs: int, rng: np.random.Generator, pred: LIAPPredictor) -> dict:
    rhos: list[float] = []
    agree: list[bool] = []
    times: list[float] = []
    while len(rhos) < beliefs:
        scn = sampler(rng)
        g = build_graph(scn)
        paths = BatchedPaths(g)
        world = rng.random(g.n_pbps) < g.pbp_p
        status = g.initial_status()
        known = rng.random(g.n_pbps) < rng.uniform(0.0, 0.5)
        status[known] = np.where(world[known], 2, OPEN)
        s, goal = (int(v) for v in rng.choice(g.n_vertices, 2, replace=False))
        dist, _ = dijkstra(g, {s: 0.0}, status == 2, target=goal)
        if not np.isfinite(dist[goal]):
            continue
        mc = value_change(g, status, at_node(s), goal, rng, 1000, paths)
        t0 = time.perf_counter()
        pv = pred.team_value_change(g, status, [(at_node(s), goal)])
        times.append(time.perf_counter() - t0)
        unk = np.flatnonzero(status == UNKNOWN)
        if unk.size < 3 or np.ptp(mc[unk]) == 0:
            continue
        rho = spearmanr(pv[unk], mc[unk]).statistic
        rhos.append(0.0 if np.isnan(rho) else float(rho))
        uav = int(rng.integers(g.n_vertices))
        st = TeamState(status, [at_node(s)], [goal], [False], [tuple(g.xy[uav])])
        a = iap_scores(g, st, 0, mc, 3.0)
        b = iap_scores(g, st, 0, pv, 3.0)
        agree.append(int(np.argmax(a)) == int(np.argmax(b)))
    return {"spearman": float(np.mean(rhos)), "top1": float(np.mean(agree)),
            "ms": 1e3 * float(np.median(times)), "n": len(rhos)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--beliefs", type=int, default=200)
    ap.add_argument("--large", type=int, default=40)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--weights", default=None)
    args = ap.parse_args()
    pred = LIAPPredictor(args.weights)
    fresh = run(mixed_sampler, args.beliefs, np.random.default_rng([args.seed, 1]), pred)
    print(f"fresh graphs (10-60 vertices and the three families): mean Spearman "
          f"{fresh['spearman']:.3f}, top-1 agreement {100 * fresh['top1']:.1f}% over {fresh['n']} "
          f"beliefs, median predictor call {fresh['ms']:.2f} ms")
    large = run(lambda r: delaunay_graph(r, int(r.integers(100, 201))), args.large,
                np.random.default_rng([args.seed, 2]), pred)
    print(f"large graphs (100-200 vertices): mean Spearman {large['spearman']:.3f}, top-1 "
          f"agreement {100 * large['top1']:.1f}% over {large['n']} beliefs, median predictor call "
          f"{large['ms']:.2f} ms")


if __name__ == "__main__":
    main()
