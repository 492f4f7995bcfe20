"""Decoupled team planning: one search tree per UGV, the UAVs chosen for the whole team.

The paper searches one tree over the team's joint actions.  With two or three UGVs its branching is
the product of theirs, and at 1000 rollouts the tree stays shallow: on the bridges family, 2 UGVs,
10 seeds, the joint CTP tree drives 767.7 m per mission at 1000 rollouts and 680.4 m at 3000, a
third of what the clairvoyant bound saves (512.5 m), lost to search alone.  The UGVs' costs add up
and they share only what is observed, so each UGV is planned by a tree of its own, over a belief
with that UGV and every UAV in it (the UAVs, if the planner flies them, serve that UGV inside its
tree), and keeps the tree's world pool from one decision to the next.

The UAVs' targets at the root are chosen for the team: :class:`PerUgvTrees` returns every tree's
UAV choices with the share of the tree's visits each candidate got, and the planner picks from its
team-wide candidates (SAP-IAP / SAP-LIAP: the team value change ``sum_i v_c^i`` of Eq. 9 in Eq. 11,
the paper's; SAP-DAP: Eq. 7 over the whole team) the one with the largest summed share
(:func:`vote_by_visits`).  Inside UGV i's tree the UAVs are scored as at the root, for the team
(the team value change; DAP with UGV i where the tree has it and its teammates where they are), so
that each tree expects of the drones what they will do.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sapcosim.sap.belief import TeamState
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.mcts import DroneCandidates, MCTSConfig, TeamMCTS
from sapcosim.sap.paths import BatchedPaths, dijkstra, path_to, position_sources
from sapcosim.sap.status import BLOCKED, UNKNOWN
from sapcosim.sap.transition import route_length


def sub_state(state: TeamState, i: int) -> TeamState:
    """The belief as UGV ``i``'s tree sees it: the same PBP status and UAVs, UGV ``i`` alone."""
    return TeamState(state.status.copy(), [state.ugv_pos[i]], [state.ugv_goal[i]], [False],
                     list(state.uav_xy))


@dataclass
class TeamPlan:
    """What the per-UGV trees chose: each UGV's route (None for one that has arrived), the summed
    estimated cost-to-go (metres), the trees' nodes, and each tree's choice of the UAVs."""

    ugv_routes: list[list[int] | None]
    value: float
    tree_nodes: int
    #: per planned UGV, its tree's choice of the first UAV's target (None: not searched); the
    #: next UAVs' choices are below it (:func:`sap.mcts.below`)
    uav_levels: list[Any] = field(default_factory=list)


class PerUgvTrees:
    """One :class:`TeamMCTS` per UGV index, built on first use, sharing one :class:`BatchedPaths`."""

    def __init__(self, graph: RoadGraph, config: MCTSConfig, paths: BatchedPaths,
                 drone_candidates: DroneCandidates | None = None) -> None:
        self.graph = graph
        self.cfg = config
        self.paths = paths
        self.drone_candidates = drone_candidates
        self.trees: dict[int, TeamMCTS] = {}

    def plan(self, state: TeamState, rng: np.random.Generator,
             before: Callable[[int, TeamState], None] | None = None) -> TeamPlan:
        """Search each UGV's tree from :func:`sub_state` in UGV order (``before(i, sub)`` runs first,
        e.g. to set the drone scores of that tree)."""
        routes: list[list[int] | None] = [None] * len(state.ugv_pos)
        levels: list[Any] = []
        value = 0.0
        nodes = 0
        for i, done in enumerate(state.ugv_done):
            if done:
                continue
            tree = self.trees.get(i)
            if tree is None:
                tree = TeamMCTS(self.graph, self.cfg, self.drone_candidates, self.paths)
                tree.uav_shares_used = True
                self.trees[i] = tree
            sub = sub_state(state, i)
            tree.teammate_reveals = (teammate_reveals(self.graph, state, i, routes,
                                                      self.cfg.speeds.ugv_mps)
                                     if self.cfg.teammates else [])
            if before is not None:
                before(i, sub)
            dec = tree.plan(sub, rng)
            routes[i] = dec.ugv_routes[0]
            levels.append(tree.last_root.first_choice if state.uav_xy else None)
            value += float(dec.info.get("value", 0.0))
            nodes += int(dec.info.get("tree_nodes", 0))
        return TeamPlan(routes, value, nodes, levels)


def teammate_reveals(graph: RoadGraph, state: TeamState, i: int,
                     routes: list[list[int] | None], ugv_speed: float) -> list[tuple[float, int]]:
    """What UGV ``i``'s tree expects its teammates to observe (:attr:`MCTSConfig.teammates`):
    ``(t, k)``, teammate j reaches unknown PBP ``k`` after ``t`` seconds (``ugv_speed`` in m/s),
    sorted by ``t``.

    A teammate's route is its action of this decision where its tree has chosen one (``routes[j]``,
    the trees run in UGV order), else its shortest route to its goal with the unknown roads taken
    as open; its PBP is the first unknown one on that route (none: it observes nothing).  What it
    sees next depends on what it finds there, so only that one counts.
    """
    nv = graph.n_vertices
    closed = state.status == BLOCKED
    out: list[tuple[float, int]] = []
    for j, (pos, goal, done) in enumerate(zip(state.ugv_pos, state.ugv_goal, state.ugv_done,
                                              strict=True)):
        if j == i or done:
            continue
        route = routes[j]
        if route is not None:
            t = route[-1]
            if t >= nv and state.status[t - nv] == UNKNOWN:
                out.append((route_length(graph, pos, route) / ugv_speed, t - nv))
            continue
        sources = position_sources(graph, pos, closed)
        if not sources:
            continue
        dist, prev = dijkstra(graph, sources, closed, target=goal)
        if not math.isfinite(dist[goal]):
            continue
        for x in path_to(prev, sources, goal):
            if x >= nv and state.status[x - nv] == UNKNOWN:
                out.append((dist[x] / ugv_speed, x - nv))
                break
    return sorted(out)


def vote_by_visits(candidates: list[int], shares: list[dict[int, float]]) -> int | None:
    """A UAV's root target: the candidate with the largest summed share of the trees' visits
    (ties: the earlier candidate), None where there is none.  With one candidate, that one."""
    if not candidates:
        return None
    total = {c: 0.0 for c in candidates}
    for tree in shares:
        for c, s in tree.items():
            if c in total:
                total[c] += s
    return max(candidates, key=lambda c: (total[c], -candidates.index(c)))
