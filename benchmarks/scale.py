"""City-scale decision-time benchmark: median / p95 seconds per decision, AP time and peak memory.

    python benchmarks/scale.py [--cases town400,district,district150,brunswick]
                               [--planners sap-liap,sap-iap,ctp]
                               [--rollouts 1000] [--max-decisions 20] [--shared ../shared/data]
                               [--cache runs/scale] [--profile 15]
                               [--team-planning decoupled|joint] [--no-settle]
                               [--iap-particles N] [--uav-widening W] [--jobs N] [--uavs N]

Each (case, planner) runs one mission of the graph simulator in its own process, pinned to one
core, for at most ``--max-decisions`` decisions (early decisions, with the most unknown roads, are
the slowest).  ``--jobs N`` searches a team's per-UGV trees in N worker processes
(:mod:`sapcosim.sap.parallel`), the mission then pinned to N cores; its peak memory is the main
process's plus that of its largest worker.  Cases:

- ``town400``: a 400-vertex random Delaunay town (the GNN's generator, seed 0), 3 UGVs + 2 UAVs;
- ``district``: the shared Bad Hersfeld centre extract imported with every hazardous road uncertain
  (``cosim import-osm``, cached in ``--cache``), 3 UGVs + 2 UAVs;
- ``district150``: the same extract with its 150 most hazardous roads uncertain (``--max-uncertain
  150``, issue 15's ">= 150 uncertain roads"), 3 UGVs + 2 UAVs;
- ``brunswick``: the shared Brunswick network (6,024 SUMO junctions) with its default hazard (1 in
  4 of its roads, p ~ U(0.1, 0.6), seed 0: 310 uncertain roads, 298 hazards), 5 UGVs + 3 UAVs.

Prints one row per (case, planner): junctions, uncertain roads, team, decisions, median and p95
decision time (s), mean AP time (s), peak memory (MB, the process's maximum resident set).
``--profile N`` also prints each mission's N costliest functions (cProfile, by own time).
"""

from __future__ import annotations

import argparse
import cProfile
import gzip
import io
import json
import multiprocessing as mp
import os
import pstats
import resource
import shutil
import time
from pathlib import Path
from queue import Empty
from typing import Any

import numpy as np

from sapcosim.networks.sumo_net import read_net
from sapcosim.networks.team import choose_team
from sapcosim.osm_import.importer import import_osm
from sapcosim.sap.gnn.data import delaunay_graph
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, TEAM_MODES, MCTSConfig
from sapcosim.sap.registry import NO_UAV, close_planner, make_planner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.worlds import trial_world

DEFAULT_SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
TEAMS = {"town400": (3, 2), "district": (3, 2), "district150": (3, 2), "brunswick": (5, 3)}
#: the district cases' cap on uncertain roads (``cosim import-osm --max-uncertain``; None: every
#: hazardous road)
DISTRICT_CAPS = {"district": None, "district150": 150}


def _far_pairs(xy: np.ndarray, n: int, rng: np.random.Generator) -> list[tuple[int, int]]:
    """``n`` distinct (start, goal) vertex pairs, each goal the farthest free vertex from its start."""
    used: set[int] = set()
    pairs: list[tuple[int, int]] = []
    for s in rng.permutation(len(xy)):
        if len(pairs) == n:
            break
        if int(s) in used:
            continue
        d = np.hypot(*(xy - xy[s]).T)
        d[list(used | {int(s)})] = -1.0
        g = int(np.argmax(d))
        used |= {int(s), g}
        pairs.append((int(s), g))
    return pairs


def problem(case: str, shared: Path, cache: Path, ugvs: int | None = None,
            team_seed: int = 0) -> tuple[RoadGraph, list[tuple[int, int]], int]:
    """The planning graph of a case, its team (``ugvs`` UGVs, default the case's, drawn with
    ``team_seed``) and its junction count."""
    ugvs = ugvs or TEAMS[case][0]
    if case == "town400":
        scn = delaunay_graph(np.random.default_rng(0), 400)
        return (build_graph(scn), _far_pairs(scn.xy, ugvs, np.random.default_rng(1 + team_seed)),
                400)
    if case in ("district", "district150"):
        cap = DISTRICT_CAPS[case]
        out = cache / ("bad_hersfeld_centre" if cap is None else f"bad_hersfeld_centre_{cap}")
        meta = out / "import.json"
        old = json.loads(meta.read_text()) if meta.exists() else {}
        if old.get("max_uncertain") != cap or "hazards" not in old:  # other cap, or old rules
            import_osm(shared / "osm" / "bad_hersfeld_centre.osm.gz", out, max_uncertain=cap,
                       force=True)
        ng = read_net(out / "district.net.xml")
        return ng.graph, choose_team(ng, ugvs, team_seed), len(ng.scenario.node_ids)
    if case == "brunswick":
        net = cache / "brunswick_port.net.xml"
        if not net.exists():
            cache.mkdir(parents=True, exist_ok=True)
            part = net.with_name(f".{net.name}.{os.getpid()}.part")
            with gzip.open(shared / "nets" / "brunswick_port.net.xml.gz", "rb") as src, \
                    part.open("wb") as dst:
                shutil.copyfileobj(src, dst)
            os.replace(part, net)  # a killed copy never looks complete
        ng = read_net(net)  # its default hazard: 1 in 4 roads, divided roads as one
        return ng.graph, choose_team(ng, ugvs, team_seed), 6024
    raise SystemExit(f"unknown case {case!r}")


Job = tuple[str, str, int, int, str, str, int, str, bool, int, bool, float | None, int | None,
            int | None]


def measure(job: Job) -> dict[str, Any]:
    """One (case, planner) in this process: the row of the table (and its profile)."""
    (case, planner, rollouts, max_decisions, shared, cache, profile, team_planning, settle,
     iap_particles, hold, widening, n_jobs, fleet) = job
    os.sched_setaffinity(0, set(sorted(os.sched_getaffinity(0))[:n_jobs or 1]))
    graph, team, junctions = problem(case, Path(shared), Path(cache))
    n_uavs = 0 if planner in NO_UAV else TEAMS[case][1] if fleet is None else fleet
    uav_starts = [team[j % len(team)][0] for j in range(n_uavs)]
    world = trial_world(graph, team, 0, 0)
    t0 = time.perf_counter()
    pl = make_planner(planner, graph, team, MCTSConfig(
        rollouts=rollouts, team=team_planning, settle=settle,
        hold_cost=DEFAULT_HOLD_COST if hold else None, uav_widening=widening), world=world)
    if iap_particles and planner == "sap-iap":
        pl.iap_particles = iap_particles  # type: ignore[attr-defined]
    if n_jobs is not None and hasattr(pl, "use_jobs"):  # (after every setting: the replicas)
        pl.use_jobs(min(n_jobs, len(team)))
    build_s = time.perf_counter() - t0
    prof = cProfile.Profile() if profile else None
    if prof is not None:
        prof.enable()
    try:
        res = run_trial(graph, pl, world, team, uav_starts, np.random.default_rng(0),
                        max_decisions=max_decisions)
    finally:
        close_planner(pl)
    text = ""
    if prof is not None:
        prof.disable()
        buf = io.StringIO()
        pstats.Stats(prof, stream=buf).sort_stats("tottime").print_stats(profile)
        text = buf.getvalue()
    t = np.asarray(res.plan_times_s)
    return {"case": case, "junctions": junctions, "uncertain": graph.n_pbps,
            "team": f"{len(team)}x{n_uavs}", "planner": planner, "decisions": len(t),
            "median_s": float(np.median(t)), "p95_s": float(np.percentile(t, 95)),
            "ap_mean_s": float(np.mean(res.ap_times_s)), "build_s": build_s,
            "peak_mb": (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
                        + resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss) / 1024.0,
            "profile": text}


def _measure_into(job: Job, queue: Any) -> None:
    try:
        queue.put(("ok", measure(job)))
    except BaseException as exc:  # (SystemExit too): the parent reports it
        queue.put(("error", f"{type(exc).__name__}: {exc}"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="town400,district,brunswick")
    ap.add_argument("--planners", default="sap-liap,sap-iap,ctp")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--max-decisions", type=int, default=20)
    ap.add_argument("--shared", type=Path, default=DEFAULT_SHARED)
    ap.add_argument("--cache", type=Path, default=Path("runs/scale"))
    ap.add_argument("--profile", type=int, default=0, metavar="N",
                    help="print each mission's N costliest functions (cProfile)")
    ap.add_argument("--team-planning", choices=TEAM_MODES, default="decoupled",
                    help="one search tree per UGV (decoupled) or the paper's joint tree")
    ap.add_argument("--no-hold", action="store_true",
                    help="UGVs never hold for an observation (MCTSConfig.hold_cost None)")
    ap.add_argument("--no-settle", action="store_true",
                    help="run every rollout even once the decision is settled (MCTSConfig.settle)")
    ap.add_argument("--iap-particles", type=int, default=0, metavar="N",
                    help="SAP-IAP: value changes over the first N particles of its trees "
                         "(SAPPlanner.iap_particles; 0: 1000 fresh draws)")
    ap.add_argument("--uav-widening", type=float, default=None, metavar="W",
                    help="progressive widening of the pruned planners' drone choices "
                         "(MCTSConfig.uav_widening; default: each planner's own)")
    ap.add_argument("--jobs", type=int, default=None, metavar="N",
                    help="search a team's per-UGV trees in N processes (make_planner's jobs)")
    ap.add_argument("--uavs", type=int, default=None, metavar="N",
                    help="N UAVs instead of each case's own (they start at the UGVs' starts)")
    args = ap.parse_args()
    jobs = [(c, p, args.rollouts, args.max_decisions, str(args.shared), str(args.cache), args.profile,
             args.team_planning, not args.no_settle, args.iap_particles, not args.no_hold,
             args.uav_widening, args.jobs, args.uavs)
            for c in args.cases.split(",") for p in args.planners.split(",")]
    print(f"{'case':<10} {'junctions':>9} {'uncertain':>9} {'team':>5} {'planner':<9} "
          f"{'decisions':>9} {'median s':>9} {'p95 s':>7} {'AP s':>6} {'build s':>7} {'peak MB':>8}",
          flush=True)
    ctx = mp.get_context("spawn")
    for job in jobs:
        # a fresh process: its own peak memory, no warm caches (not a pool's: a pool's workers
        # may not start the planner's own)
        queue = ctx.Queue()
        proc = ctx.Process(target=_measure_into, args=(job, queue))
        proc.start()
        while True:
            try:
                kind, r = queue.get(timeout=5.0)
                break
            except Empty:
                if not proc.is_alive():
                    raise SystemExit(f"{job[0]} / {job[1]}: the measuring process died "
                                     f"(exit code {proc.exitcode})") from None
        proc.join()
        if kind == "error":
            raise SystemExit(f"{job[0]} / {job[1]}: {r}")
        print(f"{r['case']:<10} {r['junctions']:>9} {r['uncertain']:>9} {r['team']:>5} "
              f"{r['planner']:<9} {r['decisions']:>9} {r['median_s']:>9.3f} {r['p95_s']:>7.3f} "
              f"{r['ap_mean_s']:>6.3f} {r['build_s']:>7.2f} {r['peak_mb']:>8.0f}", flush=True)
        if r["profile"]:
            print(r["profile"], flush=True)


if __name__ == "__main__":
    main()
