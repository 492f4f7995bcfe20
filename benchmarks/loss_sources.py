"""Where a scouting planner's gap to the clairvoyant bound comes from (issue 16's first question).

    python benchmarks/loss_sources.py --envs bridges,islands,random --teams 1x1,2x1,3x1 \\
        --seeds 20 [--planner sap-iap] [--fast 10] [--out runs/loss_sources.jsonl] [--workers 2] \\
        [--oracle] [--summary-only]

For every cell and seed (the same generated world for every run, as in ``benchmarks/quality.py``)
it runs CTP, the planner, and the planner with drones ``--fast`` times as fast (in the planner's
model and in the world alike), graph simulator, 1000 rollouts, and prints per cell:

- the share of the bound's saving against CTP, ``100 * sum(CTP - planner) / sum(CTP - bound)``,
  of the planner and of the planner with fast drones.  What fast drones add is the part of the gap
  lost to *late scouting*: the same planner, the same choice of targets, only the observations
  arrive sooner.  What they leave is lost to *wrong targets or UGVs not using what they know*.
- with ``--oracle``, the share of the planner whose drones are sent only to *decisive* PBPs, found
  from the hidden world: the unknown PBPs on each UGV's route in that world, and the blocked ones
  on its optimistic route (unknown roads open).  The value changes of the others are set to 0, so
  the drones still go by Eq. 11, among the roads that matter.  What it adds is the part of the gap
  lost to *wrong targets*.  Next to each of these two shares, its gain over the planner's in
  points, with a 95% paired bootstrap interval (the seeds resampled together).
- the blocked PBPs the UGVs found themselves per mission (a turn-back that no drone prevented),
  with and without fast drones, and the metres those turn-backs cost at least (into the road to
  its midpoint and back out: twice the PBP's half-length), as a share of the gap to the bound.

A cell's figures are over the seeds on which every one of its runs reached the goals.  Rows are
appended to ``--out`` as runs finish, and a rerun skips the finished ones.
"""

from __future__ import annotations

import argparse
import json
import os
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import Any

import numpy as np

import sapcosim.sap.planners as planners_module
from sapcosim.cosim.shares import RESAMPLES, share_interval
from sapcosim.networks.generators import generate
from sapcosim.sap.belief import TeamState
from sapcosim.sap.decision import Decision
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.paths import BatchedPaths, dijkstra, path_to, position_sources
from sapcosim.sap.registry import make_planner
from sapcosim.sap.simulator import TrialResult, run_trial
from sapcosim.sap.speeds import Speeds
from sapcosim.sap.status import BLOCKED, UNKNOWN
from sapcosim.sap.worlds import trial_world


def ugv_found_blocked(graph: RoadGraph, res: TrialResult, decisions: list[Decision]) -> list[int]:
    """The blocked PBPs of a recorded mission that no UAV reached in the step that revealed them
    (a UGV drove to them), one per hazard group.  ``decisions[d]`` is the decision whose step
    produced event ``d``; a mission that ended on a trapped UGV has one decision more, with no
    step."""
    nv = graph.n_vertices
    out: list[int] = []
    for ev, dec in zip(res.events, decisions[:len(res.events)], strict=True):
        by_uav: set[int] = set()
        for tgt, xy in zip(dec.uav_targets, ev.uav_xy, strict=True):
            if tgt is not None and np.hypot(*(np.asarray(xy) - graph.xy[nv + tgt])) < 1e-6:
                by_uav.update(graph.with_mates([tgt]))
        for k, blk in ev.revealed:
            # a hazard group's mates are revealed with the PBP the UGV drove to: one turn-back
            if blk and k not in by_uav and not set(graph.mates(k)) & set(out):
                out.append(k)
    return out


def _route_pbps(graph: RoadGraph, state: TeamState, i: int, blocked: np.ndarray) -> list[int]:
    """The PBPs on UGV ``i``'s shortest route to its goal in the world ``blocked``."""
    src = position_sources(graph, state.ugv_pos[i], blocked)
    goal = state.ugv_goal[i]
    _, prev = dijkstra(graph, src, blocked, target=goal)
    nv = graph.n_vertices
    return [v - nv for v in path_to(prev, src, goal) if v >= nv]


#: the value-change estimators the planners' module calls, replaced by :func:`oracle_targets`
_PATCHED = ("robot_value_changes", "team_value_change")


@contextmanager
def oracle_targets(world: np.ndarray) -> Iterator[None]:
    """While active, the planners' value changes are 0 except on the decisive PBPs of each UGV in
    ``world`` (see the module docstring; a decisive PBP the estimator values at 0 gets 1 mm, so
    that it still ranks above the others)."""
    saved = {name: getattr(planners_module, name) for name in _PATCHED}
    robot_vc = saved["robot_value_changes"]

    def robots(graph: RoadGraph, state: TeamState, rng: np.random.Generator, samples: int = 1000,
               paths: BatchedPaths | None = None) -> dict[int, np.ndarray]:
        vcs = robot_vc(graph, state, rng, samples, paths)
        optimistic = state.status == BLOCKED
        for i in vcs:
            keep = np.zeros(graph.n_pbps, dtype=bool)
            keep[_route_pbps(graph, state, i, world)] = True
            keep[[k for k in _route_pbps(graph, state, i, optimistic) if world[k]]] = True
            keep &= state.status == UNKNOWN
            vcs[i] = np.where(keep, np.maximum(vcs[i], 1e-3), 0.0)
        return vcs

    def team(graph: RoadGraph, state: TeamState, rng: np.random.Generator, samples: int = 1000,
             paths: BatchedPaths | None = None) -> np.ndarray:
        total = np.zeros(graph.n_pbps)
        for vc in robots(graph, state, rng, samples, paths).values():
            total += vc
        return total

    for name, fn in zip(_PATCHED, (robots, team), strict=True):
        setattr(planners_module, name, fn)
    try:
        yield
    finally:
        for name, fn in saved.items():
            setattr(planners_module, name, fn)


def one_run(env: str, seed: int, ugvs: int, uavs: int, planner: str, fast: float,
            rollouts: int, oracle: bool = False) -> dict[str, Any]:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    scn = generate(env, seed, ugvs, uavs)
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, seed, 0)
    speeds = Speeds(1.0, 3.0 * fast)
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=rollouts, speeds=speeds),
                      world=world)
    decisions: list[Decision] = []
    inner = pl.decide

    def decide(state: Any, rng: np.random.Generator) -> Decision:
        dec = inner(state, rng)
        decisions.append(dec)
        return dec

    pl.decide = decide  # type: ignore[method-assign]
    with oracle_targets(world) if oracle else nullcontext():
        res = run_trial(g, pl, world, scn.ugvs, [] if planner == "ctp" else scn.uavs,
                        np.random.default_rng([seed, 1]), speeds=speeds, record_events=True)
    goals = sorted({q for _, q in scn.ugvs})
    dist = BatchedPaths(g).to_targets(world[None], goals)
    bound = sum(float(dist[goals.index(q)][0, s]) for s, q in scn.ugvs)
    found = ugv_found_blocked(g, res, decisions)
    return {"env": env, "seed": seed, "ugvs": ugvs, "uavs": uavs, "planner": planner,
            "fast": fast, "rollouts": rollouts, "oracle": oracle, "cost": res.cost, "reached": res.reached,
            "bound": bound, "ugv_found_blocked": len(found),
            "turnback_m": float(sum(2.0 * g.pbp_half[k] for k in found))}


def _key(r: dict[str, Any]) -> tuple[str, float, bool]:
    return r["planner"], r["fast"], r.get("oracle", False)


def share_gain(ctp: np.ndarray, base: np.ndarray, other: np.ndarray, bound: np.ndarray,
               rng: np.random.Generator, resamples: int = RESAMPLES) -> tuple[float, float, float]:
    """``(gain, low, high)``: how many points of the bound's saving ``other`` gets above ``base``
    on the same seeds (metres per seed), with a 95% paired percentile bootstrap interval (the
    seeds resampled together for all four)."""
    possible = ctp - bound

    def share(cost: np.ndarray, idx: np.ndarray) -> np.ndarray:
        den = possible[idx].sum(axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(den > 0, 100.0 * (ctp - cost)[idx].sum(axis=-1) / den, np.nan)

    every = np.arange(ctp.size)
    gain = float(share(other, every) - share(base, every))
    idx = rng.integers(0, ctp.size, size=(resamples, ctp.size))
    boot = share(other, idx) - share(base, idx)
    if np.isnan(boot).all():
        return gain, float("nan"), float("nan")
    lo, hi = np.nanpercentile(boot, [2.5, 97.5])
    return gain, float(lo), float(hi)


def summarise(rows: list[dict[str, Any]], planner: str, fast: float, oracle: bool) -> str:
    """The Markdown table of the module docstring, one row per cell over the seeds on which every
    run of the cell reached its goals."""
    cols = ["env", "team", "n", "CTP m", "bound m", "share", f"share, drones x{fast:g}",
            "gain"]
    if oracle:
        cols += ["share, oracle targets", "gain"]
    cols += [f"UGV-found blocked / mission (x{fast:g})", "turn-backs, % of gap"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    rng = np.random.default_rng(0)
    cells = sorted({(r["env"], r["ugvs"], r["uavs"]) for r in rows})
    keys = [("ctp", 1.0, False), (planner, 1.0, False), (planner, fast, False)]
    if oracle:
        keys.append((planner, 1.0, True))
    for env, u, a in cells:
        by: dict[tuple[str, float, bool], dict[int, dict[str, Any]]] = {}
        for r in rows:
            if (r["env"], r["ugvs"], r["uavs"]) == (env, u, a):
                by.setdefault(_key(r), {})[r["seed"]] = r
        if not all(k in by for k in keys):
            continue
        seeds = sorted(s for s in set.intersection(*(set(by[k]) for k in keys))
                       if all(by[k][s]["reached"] for k in keys))
        if not seeds:
            continue
        runs = [[by[k][s] for s in seeds] for k in keys]
        ctp = np.array([r["cost"] for r in runs[0]])
        bound = np.array([r["bound"] for r in runs[0]])
        cost = np.array([r["cost"] for r in runs[1]])
        sh, lo, hi = share_interval(ctp, cost, bound, rng)
        cells_out = [f"{sh:.0f} [{lo:.0f}, {hi:.0f}]"]
        for col in runs[2:]:
            other = np.array([r["cost"] for r in col])
            sh, lo, hi = share_interval(ctp, other, bound, rng)
            gain, glo, ghi = share_gain(ctp, cost, other, bound, rng)
            cells_out += [f"{sh:.0f} [{lo:.0f}, {hi:.0f}]", f"{gain:+.0f} [{glo:+.0f}, {ghi:+.0f}]"]
        gap = float((cost - bound).sum())
        turn = sum(r["turnback_m"] for r in runs[1])
        lines.append(
            f"| {env} | {u} x {a} | {len(seeds)} | {ctp.mean():.1f} | {bound.mean():.1f} | "
            + " | ".join(cells_out) + " | "
            f"{np.mean([r['ugv_found_blocked'] for r in runs[1]]):.2f} "
            f"({np.mean([r['ugv_found_blocked'] for r in runs[2]]):.2f}) | "
            f"{100.0 * turn / gap if gap > 0 else float('nan'):.0f} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", default="bridges,islands,random")
    ap.add_argument("--teams", default="1x1,2x1,3x1", help="UGVs x UAVs, comma-separated")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--planner", default="sap-iap")
    ap.add_argument("--fast", type=float, default=10.0, help="drone speed multiplier of the "
                    "counterfactual runs")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="runs/loss_sources.jsonl")
    ap.add_argument("--oracle", action="store_true", help="also run the planner with oracle "
                    "targets (see the module docstring)")
    ap.add_argument("--summary-only", action="store_true", help="print the table of the rows in "
                    "--out without running the missing ones")
    args = ap.parse_args()
    if args.oracle and args.planner != "sap-iap":
        ap.exit(2, f"loss_sources.py: --oracle replaces SAP-IAP's Monte Carlo value change; "
                   f"{args.planner} does not use it\n")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = [json.loads(x) for x in out.read_text().splitlines()] if out.exists() else []
    done = {(r["env"], r["seed"], r["ugvs"], r["uavs"], *_key(r), r["rollouts"]) for r in rows}
    teams = [tuple(int(x) for x in t.split("x")) for t in args.teams.split(",")]
    kinds = [("ctp", 1.0, False), (args.planner, 1.0, False), (args.planner, args.fast, False)]
    if args.oracle:
        kinds.append((args.planner, 1.0, True))
    jobs = [(e, s, u, a, p, f, args.rollouts, o)
            for s in range(args.seeds) for e in args.envs.split(",") for u, a in teams
            for p, f, o in kinds if (e, s, u, a, p, f, o, args.rollouts) not in done]
    if jobs and not args.summary_only:
        with ProcessPoolExecutor(args.workers) as pool, out.open("a") as fh:
            futs = [pool.submit(one_run, *j) for j in jobs]
            for i, fut in enumerate(as_completed(futs), 1):
                row = fut.result()
                rows.append(row)
                fh.write(json.dumps(row) + "\n")
                fh.flush()
                if i % 30 == 0:
                    print(f"{i}/{len(jobs)} runs", flush=True)
    want = [r for r in rows if r["rollouts"] == args.rollouts
            and r["env"] in args.envs.split(",") and r["seed"] < args.seeds
            and (r["ugvs"], r["uavs"]) in teams]
    print(summarise(want, args.planner, args.fast, args.oracle))


if __name__ == "__main__":
    main()
