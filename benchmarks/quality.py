"""Travel-cost quality of the planners on the paper's environments (graph simulator).

    python benchmarks/quality.py --envs bridges,islands,random --seeds 50 \\
        --planners ctp,sap,sap-dap,sap-iap --ugvs 1 --uavs 1 --out runs/quality.jsonl --workers 2 \\
        [--ucb-scale value|spread] [--top-k K] [--widening W]

Environment seed ``s`` gives one generated scenario and its hidden world (trial 0 of world seed
``s``), the same for every planner.  Rows are appended to ``--out`` as runs finish, and a rerun
skips the finished ones.  Prints, per environment and planner, the mean cost with its 95% CI and
the paired reduction against CTP on the same worlds, plus the clairvoyant bound.
"""

from __future__ import annotations

import argparse
import json
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np

from sapcosim.networks.generators import generate
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.registry import NO_UAV, make_planner, planner_widening
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.stats import mean_ci95
from sapcosim.sap.worlds import trial_world


def one_run(env: str, seed: int, planner: str, ugvs: int, uavs: int, rollouts: int,
            ucb: str = "value", top_k: int = 1, widening: float | None = None) -> dict:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    scn = generate(env, seed, ugvs, uavs)
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, seed, 0)
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=rollouts, ucb_scale=ucb,
                                                       uav_widening=widening),
                      top_k=top_k, world=world)
    res = run_trial(g, pl, world, scn.ugvs, [] if planner in NO_UAV else scn.uavs,
                    np.random.default_rng([seed, 1]))
    dist = BatchedPaths(g).to_targets(world[None], sorted({q for _, q in scn.ugvs}))
    goals = sorted({q for _, q in scn.ugvs})
    clair = sum(float(dist[goals.index(q)][0, s]) for s, q in scn.ugvs)
    return {"env": env, "seed": seed, "planner": planner, "ugvs": ugvs, "uavs": uavs,
            "rollouts": rollouts, "ucb_scale": ucb, "top_k": top_k,
            "widening": planner_widening(planner, widening), "cost": res.cost,
            "reached": res.reached, "steps": res.decisions,
            "plan_time_mean_s": res.plan_time_mean_s, "ap_time_mean_s": res.ap_time_mean_s,
            "clairvoyant": clair}


def summarise(rows: list[dict]) -> None:
    for env in sorted({r["env"] for r in rows}):
        sub = [r for r in rows if r["env"] == env]
        by: dict[str, dict[int, dict]] = {}
        for r in sub:
            by.setdefault(r["planner"], {})[r["seed"]] = r
        base = by.get("ctp", {})
        print(f"\n{env}")
        print(f"  {'planner':<10} {'n':>3} {'cost (m)':>18} {'reduction vs CTP':>22} {'steps':>6} "
              f"{'plan s':>7} {'AP s':>7}")
        for name, runs in by.items():
            seeds = sorted(runs)
            cost = [runs[s]["cost"] for s in seeds]
            m, ci = mean_ci95(cost)
            red = ""
            common = [s for s in seeds if s in base]
            if name != "ctp" and common:
                b = np.array([base[s]["cost"] for s in common])
                c = np.array([runs[s]["cost"] for s in common])
                rm, rci = mean_ci95(100.0 * (b - c) / b.mean())
                red = f"{rm:6.1f}% ± {rci:4.1f}"
            print(f"  {name:<10} {len(seeds):>3} {m:9.1f} ± {ci:6.1f} {red:>22} "
                  f"{np.mean([runs[s]['steps'] for s in seeds]):6.1f} "
                  f"{np.mean([runs[s]['plan_time_mean_s'] for s in seeds]):7.3f} "
                  f"{np.mean([runs[s]['ap_time_mean_s'] for s in seeds]):7.4f}")
        anyp = next(iter(by.values()))
        cl = [anyp[s]["clairvoyant"] for s in sorted(anyp)]
        m, ci = mean_ci95(cl)
        print(f"  {'clairvoyant':<10} {len(cl):>3} {m:9.1f} ± {ci:6.1f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", default="bridges,islands,random")
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--planners", default="ctp,sap,sap-dap,sap-iap")
    ap.add_argument("--ugvs", type=int, default=1)
    ap.add_argument("--uavs", type=int, default=1)
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--ucb-scale", default="value", help="MCTSConfig.ucb_scale: value or spread")
    ap.add_argument("--top-k", type=int, default=1, help="drone candidates per UAV (IAP/LIAP/DAP)")
    ap.add_argument("--widening", type=float, default=None,
                    help="MCTSConfig.uav_widening: progressive widening of the pruned UAV choices "
                         "(default: each planner's own)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="runs/quality.jsonl")
    ap.add_argument("--summary-only", action="store_true")
    args = ap.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = [json.loads(x) for x in out.read_text().splitlines()] if out.exists() else []
    done = {(r["env"], r["seed"], r["planner"], r["ugvs"], r["uavs"], r["rollouts"],
             r.get("ucb_scale", "value"), r.get("top_k", 1), r.get("widening", 0.0)) for r in rows}
    key = (args.ugvs, args.uavs, args.rollouts, args.ucb_scale, args.top_k)
    jobs = [(e, s, p, *key, args.widening)
            for s in range(args.seeds) for e in args.envs.split(",")
            for p in args.planners.split(",")
            if (e, s, p, *key, planner_widening(p, args.widening)) not in done]
    if jobs and not args.summary_only:
        with ProcessPoolExecutor(args.workers) as pool, out.open("a") as fh:
            futs = [pool.submit(one_run, *j) for j in jobs]
            for i, f in enumerate(as_completed(futs), 1):
                row = f.result()
                rows.append(row)
                fh.write(json.dumps(row) + "\n")
                fh.flush()
                if i % 20 == 0:
                    print(f"{i}/{len(jobs)} runs", flush=True)
    want = [r for r in rows if r["ugvs"] == args.ugvs and r["uavs"] == args.uavs
            and r["rollouts"] == args.rollouts
            and r.get("ucb_scale", "value") == args.ucb_scale and r.get("top_k", 1) == args.top_k
            and r.get("widening", 0.0) == planner_widening(r["planner"], args.widening)]
    summarise(want)


if __name__ == "__main__":
    main()
