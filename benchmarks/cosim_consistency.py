"""Does the SUMO co-simulation agree with the graph simulator?

    python benchmarks/cosim_consistency.py --envs bridges,islands,random --seeds 30 \\
        --planners ctp,sap-liap --out runs/cosim_consistency.jsonl --workers 2

Environment seed ``s`` gives one generated scenario, converted to a SUMO network with netconvert;
both simulators run on the planning graph read back from that network, in the same hidden world
(trial 0 of world seed ``s``) with the same planner seed.  Rows are appended to ``--out`` as runs
finish and a rerun skips finished ones.  Prints per environment the mean cost in each simulator,
the paired reduction of each planner against CTP in each simulator and their difference in
percentage points.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np

from sapcosim.cosim.mission import Mission
from sapcosim.networks.generators import generate
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import read_net
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.registry import NO_UAV, make_planner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.stats import mean_ci95
from sapcosim.sap.worlds import trial_world


def one_run(env: str, seed: int, planner: str, ugvs: int, uavs: int, rollouts: int,
            graph_row: dict | None = None) -> dict:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import torch

    torch.set_num_threads(1)
    scn = generate(env, seed, ugvs, uavs)
    with tempfile.TemporaryDirectory() as tmp:
        ng = read_net(scenario_to_net(scn, Path(tmp) / f"{env}-{seed}.net.xml"))
        team = [(ng.vertex(ng.designated["starts"][i]), ng.vertex(ng.designated["goals"][i]))
                for i in range(ugvs)]
        uav_starts = [] if planner in NO_UAV else [team[j % ugvs][0] for j in range(uavs)]
        world = trial_world(ng.graph, team, seed, 0)
        cfg = MCTSConfig(rollouts=rollouts)
        sumo = Mission(ng, make_planner(planner, ng.graph, team, cfg, world=world), world, team, uav_starts,
                       np.random.default_rng([seed, 0, 1]), seed=seed).run()
    if graph_row is None:
        graph = run_trial(ng.graph, make_planner(planner, ng.graph, team, cfg, world=world), world, team,
                          uav_starts, np.random.default_rng([seed, 0, 1]))
        g_cost, g_reached, g_steps = graph.cost, graph.reached, graph.decisions
    else:  # the graph simulator does not depend on SUMO: reuse its row
        g_cost, g_reached = graph_row["graph_cost"], graph_row["graph_reached"]
        g_steps = graph_row["graph_decisions"]
    return {"env": env, "seed": seed, "planner": planner, "ugvs": ugvs, "uavs": uavs,
            "rollouts": rollouts, "sumo_cost": sumo.cost, "graph_cost": g_cost,
            "sumo_reached": sumo.reached, "graph_reached": g_reached, "error": sumo.error,
            "sumo_decisions": sumo.decisions, "graph_decisions": g_steps,
            "sumo_wall_s": sumo.wall_s, "sumo_plan_s": sumo.plan_time_s,
            "mission_time_s": sumo.mission_time_s}


def key(r: dict) -> tuple:
    return (r["env"], r["seed"], r["planner"], r["ugvs"], r["uavs"], r["rollouts"])


def report(rows: list[dict], envs: list[str], planners: list[str], ugvs: int, uavs: int,
           rollouts: int) -> None:
    print(f"\nSUMO co-simulation vs graph simulator ({ugvs} UGV + {uavs} UAV, {rollouts} rollouts)")
    print(f"{'env':8} {'planner':9} {'n':>3} {'SUMO cost':>10} {'graph cost':>10} "
          f"{'SUMO red.':>16} {'graph red.':>16} {'diff (pp)':>10}")
    for env in envs:
        by = {(r["planner"], r["seed"]): r for r in rows
              if r["env"] == env and r["ugvs"] == ugvs and r["uavs"] == uavs
              and r["rollouts"] == rollouts}
        for pl in planners:
            seeds = sorted(s for (p, s) in by if p == pl and ("ctp", s) in by)
            if not seeds:
                continue
            sc = [by[(pl, s)]["sumo_cost"] for s in seeds]
            gc = [by[(pl, s)]["graph_cost"] for s in seeds]
            line = f"{env:8} {pl:9} {len(seeds):3d} {np.mean(sc):10.1f} {np.mean(gc):10.1f}"
            if pl != "ctp":
                base_s = np.mean([by[("ctp", s)]["sumo_cost"] for s in seeds])
                base_g = np.mean([by[("ctp", s)]["graph_cost"] for s in seeds])
                rs = [100 * (by[("ctp", s)]["sumo_cost"] - by[(pl, s)]["sumo_cost"]) / base_s
                      for s in seeds]
                rg = [100 * (by[("ctp", s)]["graph_cost"] - by[(pl, s)]["graph_cost"]) / base_g
                      for s in seeds]
                ms, cs = mean_ci95(rs)
                mg, cg = mean_ci95(rg)
                line += f" {ms:8.1f}% ± {cs:4.1f} {mg:8.1f}% ± {cg:4.1f} {ms - mg:+10.1f}"
            print(line)
    fails = [r for r in rows if not r["sumo_reached"]]
    print(f"failed SUMO missions: {len(fails)}" + (f" ({fails[0]['error']})" if fails else ""))
    walls = [r["sumo_wall_s"] for r in rows]
    over = [(r["sumo_wall_s"] - r["sumo_plan_s"]) / r["sumo_wall_s"] for r in rows
            if r["sumo_wall_s"] > 0]
    if walls:
        print(f"co-simulation overhead (wall not planning): median {100 * np.median(over):.1f}%, "
              f"max {100 * np.max(over):.1f}% of a mission; median mission wall "
              f"{np.median(walls):.2f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", default="bridges,islands,random")
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--planners", default="ctp,sap-liap")
    ap.add_argument("--ugvs", type=int, default=1)
    ap.add_argument("--uavs", type=int, default=1)
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default="runs/cosim_consistency.jsonl")
    ap.add_argument("--graph-from", default=None,
                    help="Reuse the graph-simulator side of the rows in this JSONL file.")
    args = ap.parse_args()
    envs = args.envs.split(",")
    planners = args.planners.split(",")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = [json.loads(line) for line in out.read_text().splitlines()] if out.exists() else []
    done = {key(r) for r in rows}
    jobs = [(e, s, p, args.ugvs, args.uavs, args.rollouts) for e in envs
            for s in range(args.first_seed, args.first_seed + args.seeds) for p in planners
            if (e, s, p, args.ugvs, args.uavs, args.rollouts) not in done]
    print(f"{len(jobs)} runs to do ({len(rows)} already in {out})", flush=True)
    reuse = {}
    if args.graph_from:
        for line in Path(args.graph_from).read_text().splitlines():
            r = json.loads(line)
            reuse[key(r)] = r
    with ProcessPoolExecutor(max_workers=args.workers) as pool, out.open("a") as fh:
        futs = [pool.submit(one_run, *j, reuse.get(j)) for j in jobs]
        for i, f in enumerate(as_completed(futs)):
            r = f.result()
            rows.append(r)
            fh.write(json.dumps(r) + "\n")
            fh.flush()
            if (i + 1) % 10 == 0:
                print(f"{i + 1}/{len(jobs)} done", flush=True)
    report(rows, envs, planners, args.ugvs, args.uavs, args.rollouts)


if __name__ == "__main__":
    main()
