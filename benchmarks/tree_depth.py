"""How deep the search trees reach at a mission's first decision: joint against decoupled teams.

    python benchmarks/tree_depth.py [--envs bridges,islands,random] [--teams 1x1,2x1,3x1]
        [--planner sap-iap] [--rollouts 1000] [--seeds 5]

For each environment family, team and seed (generated scenario ``seed``, the start state), one
search from the start with each team planning (``joint``: the paper's one tree over the team's
joint actions; ``decoupled``: one tree per UGV, :mod:`sap.decoupled`), every rollout run
(no settling).  Per row, means over the seeds (over the UGVs' trees for decoupled): belief nodes
per tree, the deepest belief node (levels of joint actions below the root), the visit-weighted
mean depth of the belief nodes (how far the average rollout's tree part reaches), the number of
root joint actions the tree expanded, and the most visited root action's share of the visits.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402

from sapcosim.networks.generators import generate  # noqa: E402
from sapcosim.sap.belief import initial_state  # noqa: E402
from sapcosim.sap.graph import build_graph  # noqa: E402
from sapcosim.sap.mcts import MCTSConfig, _Choice, _Node, _Transition  # noqa: E402
from sapcosim.sap.registry import make_planner  # noqa: E402


def _transitions(node: _Node) -> list[tuple[int, _Transition]]:
    """The joint actions expanded below ``node``: each with its visits at the last robot's level."""
    out: list[tuple[int, _Transition]] = []
    todo = [node.first_choice] if node.first_choice is not None else []
    while todo:
        choice = todo.pop()
        for n, child in zip(choice.n, choice.children, strict=True):
            if isinstance(child, _Choice):
                todo.append(child)
            elif isinstance(child, _Transition):
                out.append((n, child))
    return out


def tree_stats(root: _Node) -> dict[str, float]:
    """Belief nodes, deepest node, visit-weighted mean node depth, root actions, top share."""
    nodes = 0
    deepest = 0
    weighted = 0.0
    visits = 0
    stack: list[tuple[_Node, int]] = [(root, 0)]
    while stack:
        node, depth = stack.pop()
        nodes += 1
        deepest = max(deepest, depth)
        if depth:
            weighted += depth * node.visits
            visits += node.visits
        for _, tr in _transitions(node):
            stack += [(nxt, depth + 1) for nxt in tr.children.values()]
    counts = [n for n, _ in _transitions(root)]
    total = sum(counts)
    return {"nodes": nodes, "deepest": deepest, "mean_depth": weighted / max(visits, 1),
            "root_actions": len(counts), "top_share": max(counts) / total if total else 0.0}


def _roots(planner: Any, decoupled: bool) -> list[_Node]:
    if decoupled:
        return [tree.last_root for tree in planner.team.trees.values()]
    return [planner.mcts.last_root]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", default="bridges,islands,random")
    ap.add_argument("--teams", default="1x1,2x1,3x1", help="UGVs x UAVs, comma-separated")
    ap.add_argument("--planner", default="sap-iap")
    ap.add_argument("--rollouts", type=int, default=1000)
    ap.add_argument("--seeds", type=int, default=5)
    args = ap.parse_args()
    print("| env | team | planning | nodes per tree | deepest | mean depth | root actions | "
          "top share |")
    print("|" + "---|" * 8)
    for env in args.envs.split(","):
        for team in args.teams.split(","):
            ugvs, uavs = (int(x) for x in team.split("x"))
            modes = ["joint", "decoupled"] if ugvs > 1 else ["joint"]
            for mode in modes:
                rows: list[dict[str, float]] = []
                for seed in range(args.seeds):
                    scn = generate(env, seed, ugvs, uavs)
                    g = build_graph(scn)
                    cfg = MCTSConfig(rollouts=args.rollouts, team=mode, settle=False)
                    pl = make_planner(args.planner, g, scn.ugvs, cfg)
                    state = initial_state(g, scn.ugvs, scn.uavs)
                    pl.decide(state, np.random.default_rng(seed))
                    rows += [tree_stats(r) for r in _roots(pl, mode == "decoupled")]
                mean = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
                print(f"| {env} | {team} | {mode} | {mean['nodes']:.0f} | {mean['deepest']:.1f} | "
                      f"{mean['mean_depth']:.2f} | {mean['root_actions']:.1f} | "
                      f"{100 * mean['top_share']:.0f}% |", flush=True)


if __name__ == "__main__":
    main()
