"""City-scale planning quality in the graph simulator: paired missions on a shared city network.

    python benchmarks/city_quality.py [--case district] [--team 3x2] [--seeds 0-9]
                                      [--planners ctp,sap-iap,sap-iap:p250,clairvoyant]
                                      [--rollouts 1000] [--workers 2]
                                      [--out runs/city_quality.jsonl]
                                      [--shared ../shared/data] [--cache runs/scale]

The cases are ``benchmarks/scale.py``'s (``district``: Bad Hersfeld centre with every hazardous road
uncertain; ``brunswick``; ``town400``).  Seed ``s``: the team drawn with ``s`` on the case's
network and the hidden world ``trial_world(graph, team, s, 0)``, the same for every planner; the
UAVs start at the UGVs' starts.  A planner name may carry ``:pN`` (SAP-IAP): its value changes
over the first N particles of its trees (``SAPPlanner.iap_particles``) instead of 1000 fresh
draws.  Rows are appended to ``--out`` as missions end; a rerun skips those already there.

Prints per planner the missions, how many reached, and over the seeds where every planner
reached: the mean cost (m), the share of the bound's saving against CTP (``100 * sum(CTP -
planner) / sum(CTP - bound)``, with its 95% paired bootstrap interval, as ``cosim report``'s
``shares.md``), and the mean paired difference from the first scouting planner listed (m, 95%
bootstrap interval).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
from scale import DEFAULT_SHARED, TEAMS, problem

from sapcosim.cosim.shares import BOOTSTRAP_SEED, RESAMPLES, share_interval
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.registry import NO_UAV, make_planner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.worlds import trial_world


def _seeds(text: str) -> list[int]:
    if "-" in text:
        lo, hi = (int(x) for x in text.split("-"))
        return list(range(lo, hi + 1))
    return [int(x) for x in text.split(",")]


def mission(job: tuple[str, int, str, int, int, int, str, str]) -> dict[str, Any]:
    """One paired mission: ``(case, seed, planner[:pN], UGVs, UAVs, rollouts, shared, cache)``."""
    case, seed, planner, ugvs, uavs, rollouts, shared, cache = job
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    graph, team, _ = problem(case, Path(shared), Path(cache), ugvs, seed)
    world = trial_world(graph, team, seed, 0)
    name, _, particles = planner.partition(":p")
    pl = make_planner(name, graph, team, MCTSConfig(rollouts=rollouts), world=world)
    if particles:
        pl.iap_particles = int(particles)  # type: ignore[attr-defined]
    n_uavs = 0 if name in NO_UAV else uavs
    t0 = time.perf_counter()
    res = run_trial(graph, pl, world, team, [team[j % len(team)][0] for j in range(n_uavs)],
                    np.random.default_rng(seed))
    return {"case": case, "team": f"{ugvs}x{uavs}", "seed": seed, "planner": planner,
            "uavs_flown": n_uavs, "rollouts": rollouts, "cost": float(res.cost), "reached": bool(res.reached),
            "decisions": res.decisions, "error": res.error,
            "plan_s": float(np.mean(res.plan_times_s)) if res.plan_times_s else 0.0,
            "wall_s": time.perf_counter() - t0}


def summary(rows: list[dict[str, Any]], planners: list[str]) -> None:
    """Print the table of the module docstring."""
    by = {(r["planner"], r["seed"]): r for r in rows}
    seeds = sorted({r["seed"] for r in rows})
    full = [s for s in seeds if all((p, s) in by and by[p, s]["reached"] for p in planners)]
    scouts = [p for p in planners if p not in ("ctp", "clairvoyant")]
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    cost = {p: np.array([by[p, s]["cost"] for s in full]) for p in planners}
    print(f"{len(full)} seeds where every planner reached: {full}")
    print(f"{'planner':<16} {'missions':>8} {'reached':>7} {'mean m':>9} {'share %':>18} "
          f"{'vs ' + (scouts[0] if scouts else '-') + ' m':>24} {'plan s':>7}")
    for p in planners:
        mine = [r for r in rows if r["planner"] == p]
        line = f"{p:<16} {len(mine):>8} {sum(r['reached'] for r in mine):>7} "
        line += f"{cost[p].mean():>9.0f} " if full else f"{'-':>9} "
        if full and p in scouts and "ctp" in cost and "clairvoyant" in cost:
            share, lo, hi = share_interval(cost["ctp"], cost[p], cost["clairvoyant"], rng)
            line += f"{share:>6.1f} [{lo:>5.1f}, {hi:>5.1f}] "
        else:
            line += f"{'':>19}"
        if full and scouts and p in scouts and p != scouts[0]:
            diff = cost[p] - cost[scouts[0]]
            boot = diff[rng.integers(0, diff.size, (RESAMPLES, diff.size))].mean(axis=1)
            lo, hi = np.percentile(boot, [2.5, 97.5])
            line += f"{diff.mean():>+8.0f} [{lo:>+6.0f}, {hi:>+6.0f}] "
        else:
            line += f"{'':>25}"
        line += f"{np.mean([r['plan_s'] for r in mine]):>7.3f}" if mine else ""
        print(line)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="district", choices=sorted(TEAMS))
    ap.add_argument("--team", default="3x2", help="UGVs x UAVs")
    ap.add_argument("--seeds", default="0-9", help="a range lo-hi or a comma list")
    ap.add_argument("--planners", default="ctp,sap-iap,sap-iap:p250,clairvoyant")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path("runs/city_quality.jsonl"))
    ap.add_argument("--shared", type=Path, default=DEFAULT_SHARED)
    ap.add_argument("--cache", type=Path, default=Path("runs/scale"))
    args = ap.parse_args()
    try:
        ugvs, uavs = (int(x) for x in args.team.lower().split("x"))
    except ValueError:
        raise SystemExit(f"--team must be UGVsxUAVs, e.g. 3x2, not {args.team!r}") from None
    planners = args.planners.split(",")
    key = (args.case, f"{ugvs}x{uavs}", args.rollouts)
    rows = []
    if args.out.exists():
        rows = [json.loads(line) for line in args.out.read_text().splitlines() if line.strip()]
    mine = [r for r in rows if (r["case"], r["team"], r["rollouts"]) == key]
    done = {(r["planner"], r["seed"]) for r in mine}
    jobs = [(args.case, s, p, ugvs, uavs, args.rollouts, str(args.shared), str(args.cache))
            for s in _seeds(args.seeds) for p in planners if (p, s) not in done]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with ProcessPoolExecutor(args.workers) as pool, args.out.open("a") as f:
        for r in pool.map(mission, jobs):
            f.write(json.dumps(r) + "\n")
            f.flush()
            mine.append(r)
            print(f"seed {r['seed']} {r['planner']}: {r['cost']:.0f} m, "
                  f"{'reached' if r['reached'] else 'not reached ' + r['error']}", flush=True)
    summary([r for r in mine if r["seed"] in _seeds(args.seeds)], planners)


if __name__ == "__main__":
    main()
