"""Team planners: the interface the simulators call, the CTP baseline and the optimistic reference.

A planner sees only the shared belief (:class:`sap.belief.TeamState`), never the hidden world;
the one exception is :class:`ClairvoyantPlanner`, a bound for reports rather than a planner.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from sap.belief import TeamState
from sap.exact import ExactCTP
from sap.graph import RoadGraph
from sap.mcts import MCTSConfig, TeamMCTS
from sap.paths import dijkstra, path_to, position_sources
from sap.pruning import dap_scores, flight_distance, iap_scores, team_value_change, top_k
from sap.status import BLOCKED, OPEN, UNKNOWN, pbp_has


@dataclass
class Decision:
    """A joint action: one route per UGV (see :mod:`sap.actions`) and one PBP index per UAV.

    ``None`` means no action (a UGV at its goal, an idle UAV).  Times are wall-clock seconds.
    """

    ugv_routes: list[list[int] | None]
    uav_targets: list[int | None]
    plan_time_s: float = 0.0
    ap_time_s: float = 0.0
    info: dict[str, float] = field(default_factory=dict)


class Planner(Protocol):
    name: str

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision: ...


class OptimisticPlanner:
    """Free-space assumption: every unknown road is taken to be open; replan on every event.

    Each UGV drives its optimistic shortest path up to the first unknown PBP on it (or the goal).

    UAVs stay where they are.
    """

    name = "optimistic"

    def __init__(self, graph: RoadGraph) -> None:
        self.graph = graph

    def _blocked(self, state: TeamState) -> np.ndarray:
        """``(K,)`` PBPs the routes avoid: those known to be blocked."""
        return state.status == BLOCKED

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        t0 = time.perf_counter()
        blocked = self._blocked(state)
        n = self.graph.n_vertices
        routes: list[list[int] | None] = []
        for pos, goal, done in zip(state.ugv_pos, state.ugv_goal, state.ugv_done, strict=True):
            if done:
                routes.append(None)
                continue
            src = position_sources(self.graph, pos, blocked)
            _, prev = dijkstra(self.graph, src, blocked, target=goal)
            path = path_to(prev, src, goal)
            if not path:
                raise RuntimeError(f"goal unreachable for the {self.name} planner")
            for i, x in enumerate(path):
                if pbp_has(n, state.status, x, UNKNOWN) and not (i == 0 and pos[1] < 0):
                    path = path[:i + 1]
                    break
            routes.append(path)
        return Decision(routes, [None] * len(state.uav_xy), time.perf_counter() - t0)


class ClairvoyantPlanner(OptimisticPlanner):
    """The clairvoyant bound: each UGV drives its shortest route in the hidden ``world``.

    It reads the world it is evaluated in (``(K,)`` bool, True = blocked), so no planner can drive
    less on that world; reports show it as the most any scouting could save.  Routes still stop at
    the first PBP not yet observed, so the simulators record the same events as for a planner.
    UAVs stay where they are.
    """

    name = "clairvoyant"

    def __init__(self, graph: RoadGraph, world: np.ndarray) -> None:
        super().__init__(graph)
        world = np.asarray(world, dtype=bool)
        if world.shape != (graph.n_pbps,):
            raise ValueError(f"the clairvoyant planner needs the hidden world of all "
                             f"{graph.n_pbps} PBPs, got shape {world.shape}")
        self.world = world

    def _blocked(self, state: TeamState) -> np.ndarray:
        return self.world | (state.status == BLOCKED)


class CTPPlanner:
    """The CTP baseline: POMCP over the UGVs' high-level actions, no drones (UAVs stay idle)."""

    name = "ctp"

    def __init__(self, graph: RoadGraph, config: MCTSConfig | None = None) -> None:
        self.mcts = TeamMCTS(graph, config)

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        t0 = time.perf_counter()
        res = self.mcts.plan(state, rng)
        return Decision(res.ugv_routes, [None] * len(state.uav_xy), time.perf_counter() - t0,
                        info={"value": res.value, "tree_nodes": res.tree_nodes})


class ExactPlanner:
    """The optimal single-UGV CTP policy of :class:`sap.exact.ExactCTP` (small graphs only)."""

    name = "exact"

    def __init__(self, graph: RoadGraph, start: int, goal: int) -> None:
        self.graph = graph
        self.solver = ExactCTP(graph, goal)
        self.value = self.solver.value(start)

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        t0 = time.perf_counter()
        if len(state.ugv_pos) != 1:
            raise ValueError("the exact planner handles one UGV")
        a, b, _ = state.ugv_pos[0]
        n = self.graph.n_vertices
        if b >= 0 and not pbp_has(n, state.status, b, BLOCKED):
            raise ValueError("the exact planner decides only on vertices and at blocked PBPs")
        # at a blocked PBP the DP state is the vertex it came from (the way back is paid there)
        target, via = self.solver.best_action(a, state.status)
        blocked = state.status != OPEN
        src = {a: 0.0}
        _, prev = dijkstra(self.graph, src, blocked)
        route = path_to(prev, src, target if via < 0 else via)
        if via >= 0:
            route = [*route, target]
        return Decision([route], [None] * len(state.uav_xy), time.perf_counter() - t0)


class SAPPlanner:
    """Scout-Assisted Planning: POMCP over joint UGV + UAV actions with interruption.

    ``pruning``: ``"none"`` (SAP, every unknown PBP is a UAV candidate), ``"dap"`` (SAP-DAP),
    ``"iap"`` (SAP-IAP) or ``"liap"`` (SAP-LIAP: the GNN's predicted value change replaces the
    sampled one); the pruned variants keep the ``top_k`` best PBPs per UAV in every tree node.
    For IAP / LIAP the team value change is estimated once per decision at the root belief
    (``iap_samples`` realisations, or one GNN pass); inside the tree it is re-ranked with each
    node's UAV position and the PBPs still unknown there.  ``ap_time_s`` is the time spent
    scoring drone actions.
    """

    def __init__(self, graph: RoadGraph, config: MCTSConfig | None = None, pruning: str = "none",
                 top_k: int = 1, iap_samples: int = 1000, weights: str | None = None) -> None:
        if pruning not in ("none", "dap", "iap", "liap"):
            raise ValueError(f"unknown pruning {pruning!r}")
        self.graph = graph
        self.cfg = config or MCTSConfig()
        self.pruning = pruning
        self.top_k = top_k
        self.iap_samples = iap_samples
        self.name = {"none": "sap", "dap": "sap-dap", "iap": "sap-iap", "liap": "sap-liap"}[pruning]
        self.predictor = None
        if pruning == "liap":  # the GNN needs torch: imported only when SAP-LIAP is asked for
            from sap.gnn import LIAPPredictor

            self.predictor = LIAPPredictor(weights)
        self.mcts = TeamMCTS(graph, self.cfg, self._candidates)
        self._ap = 0.0
        self._vc: np.ndarray | None = None
        self._memo: dict[tuple, list[int]] = {}  # drone candidates of one decision

    def _candidates(self, state: TeamState, uav: int, taken: frozenset[int]) -> list[int]:
        t0 = time.perf_counter()
        if self.pruning == "none":
            out = [int(k) for k in np.flatnonzero(state.status == UNKNOWN) if int(k) not in taken]
        elif self.pruning == "dap":
            out = top_k(dap_scores(self.graph, state), state.status, taken, self.top_k)
        else:  # iap / liap: scores from the value change estimated at the root
            assert self._vc is not None
            key = (uav, tuple(state.uav_xy[uav]), state.status.tobytes(), taken)
            memo = self._memo.get(key)
            if memo is None:  # the same UAV place and belief recur across the tree
                speed = self.cfg.ugv_speed * self.cfg.uav_speed_ratio
                dist = flight_distance(self.graph, state, uav)
                memo = top_k(iap_scores(self.graph, state, uav, self._vc, speed, dist),
                             state.status, taken, self.top_k, dist)
                self._memo[key] = memo
            out = list(memo)
        self._ap += time.perf_counter() - t0
        return out

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        t0 = time.perf_counter()
        self._ap = 0.0
        self._memo = {}
        if self.pruning == "iap":
            self._vc = team_value_change(self.graph, state, rng, self.iap_samples, self.mcts.paths)
            self._ap = time.perf_counter() - t0
        elif self.predictor is not None:
            robots = [(p, g) for p, g, d in zip(state.ugv_pos, state.ugv_goal, state.ugv_done,
                                                 strict=True) if not d]
            self._vc = self.predictor.team_value_change(self.graph, state.status, robots)
            self._ap = time.perf_counter() - t0
        res = self.mcts.plan(state, rng)
        return Decision(res.ugv_routes, res.uav_targets, time.perf_counter() - t0, self._ap,
                        info={"value": res.value, "tree_nodes": res.tree_nodes})


PLANNERS = ("ctp", "sap", "sap-dap", "sap-iap", "sap-liap", "optimistic", "exact", "clairvoyant")

#: planners that never fly a UAV (their runs are recorded with 0 UAVs)
NO_UAV = ("ctp", "optimistic", "exact", "clairvoyant")


def make_planner(name: str, graph: RoadGraph, ugvs: list[tuple[int, int]],
                 config: MCTSConfig | None = None, top_k: int = 1,
                 world: np.ndarray | None = None) -> Planner:
    """Build a planner by its CLI name (see :data:`PLANNERS`).

    ``world``: the hidden world of the mission, read only by ``"clairvoyant"`` (which needs it).
    """
    if name == "ctp":
        return CTPPlanner(graph, config)
    if name == "optimistic":
        return OptimisticPlanner(graph)
    if name in ("sap", "sap-dap", "sap-iap", "sap-liap"):
        pruning = {"sap": "none", "sap-dap": "dap", "sap-iap": "iap", "sap-liap": "liap"}[name]
        return SAPPlanner(graph, config, pruning, top_k)
    if name == "clairvoyant":
        if world is None:
            raise ValueError("the clairvoyant planner needs the mission's hidden world")
        return ClairvoyantPlanner(graph, world)
    if name == "exact":
        if len(ugvs) != 1:
            raise ValueError("the exact planner handles exactly one UGV")
        return ExactPlanner(graph, *ugvs[0])
    raise ValueError(f"unknown planner {name!r} (choose from {', '.join(PLANNERS)})")
