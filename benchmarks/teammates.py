"""Decoupled trees that expect their teammates' observations (``MCTSConfig.teammates``), against
those that do not: shares of the clairvoyant saving on the same worlds (graph simulator).

    python benchmarks/teammates.py [--envs bridges,random] [--teams 2x1,3x1] [--seeds 20]
        [--planner sap-iap] [--rollouts 1000] [--workers 2]

Seed ``s`` of a cell: generated scenario ``s`` and its hidden world (trial 0 of world seed ``s``),
the same for every planner and mode.  Per cell, over the seeds where every run reached: the mean
cost of CTP and of the planner in each mode, the clairvoyant bound, and the planner's share of
the bound's saving ``100 x sum(CTP - planner) / sum(CTP - bound)``, against CTP in the same mode
and against CTP without teammates (the committed studies' baseline).
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402

import numpy as np  # noqa: E402

from sapcosim.networks.generators import generate  # noqa: E402
from sapcosim.sap.graph import build_graph  # noqa: E402
from sapcosim.sap.mcts import MCTSConfig  # noqa: E402
from sapcosim.sap.paths import BatchedPaths  # noqa: E402
from sapcosim.sap.registry import NO_UAV, make_planner  # noqa: E402
from sapcosim.sap.simulator import run_trial  # noqa: E402
from sapcosim.sap.worlds import trial_world  # noqa: E402

Key = tuple[str, int, int, int, str, bool]


def one_run(key: Key, rollouts: int) -> tuple[Key, float, float, bool]:
    """``(key, cost, bound, reached)`` of one mission; ``key``: env, UGVs, UAVs, seed, planner,
    teammates (metres)."""
    env, ugvs, uavs, seed, planner, mates = key
    scn = generate(env, seed, ugvs, uavs)
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, seed, 0)
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=rollouts, teammates=mates))
    res = run_trial(g, pl, world, scn.ugvs, [] if planner in NO_UAV else scn.uavs,
                    np.random.default_rng([seed, 1]))
    goals = sorted({q for _, q in scn.ugvs})
    dist = BatchedPaths(g).to_targets(world[None], goals)
    bound = sum(float(dist[goals.index(q)][0, s]) for s, q in scn.ugvs)
    return key, res.cost, bound, res.reached


def _share(ctp: list[float], pl: list[float], bound: list[float]) -> float:
    return 100.0 * (sum(ctp) - sum(pl)) / max(sum(ctp) - sum(bound), 1e-9)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", default="bridges,random")
    ap.add_argument("--teams", default="2x1,3x1")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--planner", default="sap-iap")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    keys: list[Key] = []
    for env in args.envs.split(","):
        for team in args.teams.split(","):
            ugvs, uavs = (int(x) for x in team.split("x"))
            keys += [(env, ugvs, uavs, s, p, m) for s in range(args.seeds)
                     for p in ("ctp", args.planner) for m in (False, True)]
    with ProcessPoolExecutor(args.workers) as pool:
        out = list(pool.map(one_run, keys, [args.rollouts] * len(keys)))
    runs = {k: (c, b, r) for k, c, b, r in out}
    print(f"| env | team | CTP off / on (m) | {args.planner} off / on (m) | bound (m) | "
          "share off | share on (own CTP) | share on (CTP off) | seeds |")
    print("|" + "---|" * 9)
    for env in args.envs.split(","):
        for team in args.teams.split(","):
            ugvs, uavs = (int(x) for x in team.split("x"))
            seeds = [s for s in range(args.seeds)
                     if all(runs[(env, ugvs, uavs, s, p, m)][2]
                            for p in ("ctp", args.planner) for m in (False, True))]

            def costs(p: str, m: bool, ss: list[int] = seeds, u: int = ugvs,
                      a: int = uavs, e: str = env) -> list[float]:
                return [runs[(e, u, a, s, p, m)][0] for s in ss]

            bound = [runs[(env, ugvs, uavs, s, "ctp", False)][1] for s in seeds]
            c0, c1 = costs("ctp", False), costs("ctp", True)
            p0, p1 = costs(args.planner, False), costs(args.planner, True)
            print(f"| {env} | {team} | {np.mean(c0):.1f} / {np.mean(c1):.1f} | "
                  f"{np.mean(p0):.1f} / {np.mean(p1):.1f} | {np.mean(bound):.1f} | "
                  f"{_share(c0, p0, bound):.0f}% | {_share(c1, p1, bound):.0f}% | "
                  f"{_share(c0, p1, bound):.0f}% | {len(seeds)} |", flush=True)


if __name__ == "__main__":
    main()
