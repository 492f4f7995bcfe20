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

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from sapcosim.sap.belief import TeamState
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.mcts import (
    DroneCandidates,
    MCTSConfig,
    ShareNode,
    TeamMCTS,
    gc_paused,
    share_tree,
)
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.worlds import WorldPool


def sub_state(state: TeamState, i: int) -> TeamState:
    """The belief as UGV ``i``'s tree sees it: the same PBP status and UAVs, UGV ``i`` alone."""
    return TeamState(state.status.copy(), [state.ugv_pos[i]], [state.ugv_goal[i]], [False],
                     list(state.uav_xy))


@dataclass
class TreeResult:
    """What one UGV's tree chose: its route (None: none), estimated cost-to-go (metres), its nodes
    and its UAV choices (:class:`ShareNode`, None without UAVs)."""

    route: list[int] | None
    value: float
    tree_nodes: int
    uavs: ShareNode | None


@dataclass
class TeamPlan:
    """What the per-UGV trees chose: each UGV's route (None for one that has arrived), the summed
    estimated cost-to-go (metres), the trees' nodes, and each tree's choice of the UAVs."""

    ugv_routes: list[list[int] | None]
    value: float
    tree_nodes: int
    #: per planned UGV, its tree's choice of the first UAV's target (None: not searched); the
    #: next UAVs' choices are below it (:attr:`ShareNode.below`)
    uav_levels: list[ShareNode | None] = field(default_factory=list)


def team_plan(n_ugvs: int, results: dict[int, TreeResult]) -> TeamPlan:
    """The :class:`TeamPlan` of a team of ``n_ugvs`` from its planned UGVs' trees (in UGV order)."""
    routes: list[list[int] | None] = [None] * n_ugvs
    for i, res in results.items():
        routes[i] = res.route
    order = sorted(results)
    return TeamPlan(routes, sum(results[i].value for i in order),
                    sum(results[i].tree_nodes for i in order), [results[i].uavs for i in order])


class PerUgvTrees:
    """One :class:`TeamMCTS` per UGV index, built on first use, sharing one :class:`BatchedPaths`."""

    def __init__(self, graph: RoadGraph, config: MCTSConfig, paths: BatchedPaths,
                 drone_candidates: DroneCandidates | None = None,
                 uavs_take_groups: bool = False) -> None:
        self.graph = graph
        self.cfg = config
        self.paths = paths
        self.drone_candidates = drone_candidates
        self.uavs_take_groups = uavs_take_groups  # (TeamMCTS.uavs_take_groups of every tree)
        self.trees: dict[int, TeamMCTS] = {}
        #: the team belief :meth:`prepare` drew for, and its UGVs' sub-beliefs
        self._prepared: tuple[TeamState, dict[int, TeamState]] | None = None

    def _tree(self, i: int) -> TeamMCTS:
        tree = self.trees.get(i)
        if tree is None:
            tree = TeamMCTS(self.graph, self.cfg, self.drone_candidates, self.paths,
                            self.uavs_take_groups)
            tree.uav_shares_used = True
            self.trees[i] = tree
        return tree

    def prepare(self, state: TeamState, rng: np.random.Generator) -> dict[int, WorldPool]:
        """Each UGV's tree that :meth:`plan` would search draws its particles for ``state`` now,
        in UGV order (``{UGV: its world pool}``); the next :meth:`plan` of this very state object
        searches them."""
        subs: dict[int, TeamState] = {}
        pools: dict[int, WorldPool] = {}
        for i, done in enumerate(state.ugv_done):
            if not done:
                subs[i] = sub_state(state, i)
                pools[i] = self._tree(i).prepare(subs[i], rng)
        self._prepared = (state, subs)
        return pools

    def plan(self, state: TeamState, rng: np.random.Generator,
             before: Callable[[int, TeamState], None] | None = None) -> TeamPlan:
        """Search each UGV's tree from :func:`sub_state` in UGV order (``before(i, sub)`` runs first,
        e.g. to set the drone scores of that tree)."""
        results: dict[int, TreeResult] = {}
        prepared = self._prepared[1] if self._prepared and self._prepared[0] is state else {}
        self._prepared = None
        with gc_paused():  # one pause for all the trees, not a collection between them
            for i, done in enumerate(state.ugv_done):
                if done:
                    continue
                sub = prepared[i] if i in prepared else sub_state(state, i)
                if before is not None:
                    before(i, sub)
                results[i] = self.plan_one(i, sub, rng)
        return team_plan(len(state.ugv_pos), results)

    def prepare_one(self, i: int, sub: TeamState, rng: np.random.Generator) -> WorldPool:
        """UGV ``i``'s tree draws its particles for its belief ``sub`` now; its next
        :meth:`plan_one` of this very ``sub`` searches them."""
        return self._tree(i).prepare(sub, rng)

    def plan_one(self, i: int, sub: TeamState, rng: np.random.Generator) -> TreeResult:
        """Search UGV ``i``'s tree from its belief ``sub`` (:func:`sub_state`)."""
        tree = self._tree(i)
        dec = tree.plan(sub, rng)
        levels = tree.uav_levels(sub)
        return TreeResult(dec.ugv_routes[0], float(dec.info.get("value", 0.0)),
                          int(dec.info.get("tree_nodes", 0)),
                          share_tree(tree.last_root.first_choice, levels) if levels else None)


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
