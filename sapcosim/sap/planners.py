"""The team planners: CTP (POMCP over UGV actions), SAP with its drone-action prunings (DAP, IAP,
LIAP), the exact single-UGV CTP policy, and two references (optimistic, clairvoyant).

Each implements :class:`sap.decision.Planner`; :mod:`sap.registry` builds them by name.  A planner
sees only the shared belief (:class:`sap.belief.TeamState`), never the hidden world; the one
exception is :class:`ClairvoyantPlanner`, a bound for reports rather than a planner.
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.belief import TeamState
from sapcosim.sap.decision import Decision
from sapcosim.sap.decoupled import PerUgvTrees, TeamPlan, team_plan, vote_by_visits
from sapcosim.sap.errors import InputError
from sapcosim.sap.exact import ExactCTP
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS
from sapcosim.sap.parallel import PlannerRecipe, TreeJob, TreeWorkers, UsesJobs, tree_seeds
from sapcosim.sap.paths import dijkstra, path_to, position_sources
from sapcosim.sap.pruning import (
    IAP_WORTH_SHARE,
    PRUNINGS,
    capped_estimator,
    dap_scores,
    flight_distance,
    iap_order_of,
    iap_priority,
    robot_value_changes,
    team_value_change,
    top_k,
    untaken_unknown,
    value_change,
    widening_of,
)
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, pbp_has
from sapcosim.sap.worlds import WorldPool

if TYPE_CHECKING:
    from sapcosim.sap.gnn.model import LIAPPredictor


class OptimisticPlanner:
    """Free-space assumption: every unknown road is taken to be open; replan on every event.

    Each UGV drives its optimistic shortest path up to the first unknown PBP on it (or the goal).

    UAVs stay where they are.
    """

    name = "optimistic"

    def __init__(self, graph: RoadGraph) -> None:
        self.graph = graph

    def _blocked(self, state: TeamState) -> NDArray[np.bool_]:
        """``(K,)`` PBPs the routes avoid: those known to be blocked."""
        known: NDArray[np.bool_] = state.status == BLOCKED
        return known

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """Each active UGV's shortest route avoiding the PBPs known to be blocked (for the
        clairvoyant bound, also those blocked in its world), cut at the first unknown PBP on it
        (None for a UGV that no road not known blocked leads to its goal from: it is trapped);
        the UAVs get no action and ``rng`` is not used."""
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
            if not path:  # trapped (one-way streets into a part cut off): no action to take
                routes.append(None)
                continue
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

    def __init__(self, graph: RoadGraph, world: NDArray[np.bool_]) -> None:
        super().__init__(graph)
        world = np.asarray(world, dtype=bool)
        if world.shape != (graph.n_pbps,):
            raise InputError(f"the clairvoyant planner needs the hidden world of all "
                             f"{graph.n_pbps} PBPs, got shape {world.shape}")
        self.world = world

    def _blocked(self, state: TeamState) -> NDArray[np.bool_]:
        """``(K,)`` PBPs the routes avoid: those blocked in the hidden world or known blocked."""
        avoid: NDArray[np.bool_] = self.world | (state.status == BLOCKED)
        return avoid


def _decoupled(cfg: MCTSConfig, state: TeamState) -> bool:
    """Whether ``state`` is planned by one tree per UGV (:mod:`sap.decoupled`)."""
    return cfg.team == "decoupled" and len(state.ugv_pos) > 1


class CTPPlanner(UsesJobs):
    """The CTP baseline: POMCP over the UGVs' high-level actions, no drones (UAVs stay idle); a
    team of several UGVs is planned as :attr:`MCTSConfig.team` says."""

    name = "ctp"

    def __init__(self, graph: RoadGraph, config: MCTSConfig | None = None) -> None:
        self.graph = graph
        self.mcts = TeamMCTS(graph, config)
        self.team = PerUgvTrees(graph, self.mcts.cfg, self.mcts.paths)
        self.workers = None

    def _recipe(self) -> PlannerRecipe:
        return PlannerRecipe("ctp", self.graph, self.mcts.cfg)

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """The UGVs' most visited action(s) after searching ``state`` (UAVs never enter a tree);
        every UAV gets ``None``."""
        t0 = time.perf_counter()
        if _decoupled(self.mcts.cfg, state):
            if self.workers is not None:
                seeds = tree_seeds(rng, len(state.ugv_pos))
                results, _ = self.workers.plan(state, [TreeJob(i, seeds[i]) for i, d in
                                                       enumerate(state.ugv_done) if not d], None)
                plan = team_plan(len(state.ugv_pos), results)
            else:
                plan = self.team.plan(state, rng)
            dec = Decision(plan.ugv_routes, [None] * len(state.uav_xy),
                           info={"value": plan.value, "tree_nodes": plan.tree_nodes})
        else:
            dec = self.mcts.plan(state, rng)
            dec.uav_targets = [None] * len(state.uav_xy)
        dec.plan_time_s = time.perf_counter() - t0
        return dec


class ExactPlanner:
    """The optimal single-UGV CTP policy of :class:`sap.exact.ExactCTP` (small graphs only)."""

    name = "exact"

    def __init__(self, graph: RoadGraph, start: int, goal: int) -> None:
        self.graph = graph
        self.solver = ExactCTP(graph, goal)
        self.value = self.solver.value(start)

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """The optimal policy's next route for the one UGV: to the goal, or to the next PBP to
        inspect, over roads known to be open.  A UGV inside a road (in SUMO, a decision comes
        wherever the UGV is when it observes a PBP) drives on to the end of its road, or back to
        the other, whichever the policy values lower from there, the metres to it included.
        Raises InputError for more than one UGV; ``rng`` is not used."""
        t0 = time.perf_counter()
        if len(state.ugv_pos) != 1:
            raise InputError("the exact planner handles one UGV")
        a, b, off = state.ugv_pos[0]
        n = self.graph.n_vertices
        if b >= 0 and not pbp_has(n, state.status, b, BLOCKED):
            route = self._from_inside(a, b, off, state.status)
        else:  # at a blocked PBP the DP state is the vertex it came from (the way back is paid
            route = self._route_from(a, state.status)  # there)
        return Decision([route], [None] * len(state.uav_xy), time.perf_counter() - t0)

    def _route_from(self, x: int, status: NDArray[np.int8]) -> list[int]:
        """The optimal policy's route from augmented vertex ``x`` (starting with ``x``)."""
        target, via = self.solver.best_action(x, status)
        src = {x: 0.0}
        _, prev = dijkstra(self.graph, src, status != OPEN)
        route = path_to(prev, src, target if via < 0 else via)
        return [*route, target] if via >= 0 else route

    def _from_inside(self, a: int, b: int, off: float, status: NDArray[np.int8]) -> list[int]:
        """The route of a UGV ``off`` metres from ``a`` on the road ``a``-``b`` (neither end a
        blocked PBP it stands at): to the end of the lower expected cost from here, and on from
        there as the policy says; an end that is an unknown PBP is observed there first."""
        g = self.graph
        n = g.n_vertices
        length = g.length(a, b)
        best: tuple[float, int] | None = None
        for end, other, metres in ((b, a, length - off), (a, b, off)):
            if not g.has_edge(other, end) or pbp_has(n, status, end, BLOCKED):
                continue  # (a one-way road's wrong way; the barrier of a closed road)
            if end >= n and status[end - n] == UNKNOWN:
                cost = metres + self.solver.observe_value(end - n, other, status)
            else:
                cost = metres + self.solver.value_at(end, status)
            if best is None or cost < best[0]:
                best = (cost, end)
        if best is None:
            raise InputError(f"the exact planner has no way off the road {a}-{b}")
        end = best[1]
        if end >= n and status[end - n] == UNKNOWN:
            return [end]
        return self._route_from(end, status)


class SAPPlanner(UsesJobs):
    """Scout-Assisted Planning: POMCP over joint UGV + UAV actions with interruption.

    ``pruning``: ``"none"`` (SAP, every unknown PBP is a UAV candidate), ``"dap"`` (SAP-DAP),
    ``"iap"`` (SAP-IAP) or ``"liap"`` (SAP-LIAP: the GNN's predicted value change replaces the
    sampled one); the pruned variants keep the ``top_k`` best PBPs per UAV in every tree node.
    For IAP / LIAP the team value change is estimated once per decision at the root belief
    (``iap_samples`` realisations, or one GNN pass); inside the tree it is re-ranked with each
    node's UAV position and the PBPs still unknown there.  ``ap_time_s`` is the time spent
    scoring drone actions.

    A team of several UGVs with :attr:`MCTSConfig.team` ``"decoupled"`` (the default) is planned
    by one tree per UGV (:mod:`sap.decoupled`), in which the UAVs' candidates are scored as the
    team's root scores them (the team value change; DAP over the whole team); the UAVs' root
    targets are the team's candidates, the one with the largest summed share of the trees'
    visits where the pruning keeps several.  ``"joint"`` is the paper's single tree over the
    joint actions.
    """

    def __init__(self, graph: RoadGraph, config: MCTSConfig | None = None, pruning: str = "none",
                 top_k: int = 1, iap_samples: int = 1000, weights: str | None = None,
                 iap_particles: int = 0, load_gnn: bool = True) -> None:
        if pruning not in PRUNINGS:
            raise InputError(f"unknown pruning {pruning!r} (choose from {', '.join(PRUNINGS)})")
        self.graph = graph
        self.cfg = config or MCTSConfig()
        #: progressive widening of the UAV choices (:attr:`MCTSConfig.uav_widening`, resolved:
        #: the pruning's default where the config gives none; 0 for unpruned SAP)
        self.widening = widening_of(pruning, self.cfg.uav_widening)
        if self.cfg.uav_widening != self.widening:
            self.cfg = replace(self.cfg, uav_widening=self.widening)
        self.pruning = pruning
        self.top_k = top_k
        self.iap_samples = iap_samples
        #: SAP-IAP with the uncapped estimator: value changes over this many of the trees'
        #: particles (0: ``iap_samples`` fresh draws)
        self.iap_particles = iap_particles
        #: the order widened SAP-IAP / SAP-LIAP offer their PBPs in (:attr:`MCTSConfig.iap_order`;
        #: checked only where it is used: the other planners ignore it)
        self.iap_order = (iap_order_of(self.cfg.iap_order)
                          if pruning in ("iap", "liap") and self.widening > 0
                          else iap_order_of(None))
        self.name = "sap" if pruning == "none" else f"sap-{pruning}"
        self.predictor: LIAPPredictor | None = None
        if pruning == "liap" and load_gnn:  # torch: imported only when SAP-LIAP is asked for
            # (load_gnn False: a replica searching trees in a worker, :mod:`sap.parallel`)
            from sapcosim.sap.gnn import LIAPPredictor

            self.predictor = LIAPPredictor(weights)
        # (its candidates give each UAV an untaken unknown group while one is left)
        self.mcts = TeamMCTS(graph, self.cfg, self._candidates, uavs_take_groups=True)
        self.team = PerUgvTrees(graph, self.mcts.cfg, self.mcts.paths, self._candidates,
                                uavs_take_groups=True)
        self._ap = 0.0
        self._vc: NDArray[np.float64] | None = None
        #: the team's positions that DAP sums inside a decoupled UGV's tree, None in that UGV's
        #: slot (sap.decoupled)
        self._dap_others: list[UgvPos | None] = []
        #: drone candidates of one decision, by (UAV, its position, belief, PBPs taken)
        self._memo: dict[tuple[int, tuple[float, ...], bytes, frozenset[int]], list[int]] = {}
        #: DAP's and widened IAP / LIAP's rankings (:meth:`_ranking`), by belief and the UGVs'
        #: positions
        self._wide_memo: dict[tuple[object, ...], list[int]] = {}
        #: IAP / LIAP in one decision: a UAV place's flight distances and Eq. 11 before the
        #: known PBPs are zeroed (the value change is the decision's)
        self._flights: dict[tuple[float, ...], tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
        self.workers = None

    def _recipe(self) -> PlannerRecipe:
        """How a worker builds this planner's replica, as it is set now."""
        return PlannerRecipe("sap", self.graph, self.cfg, self.pruning, self.top_k,
                             self.iap_samples, self.iap_particles)

    def tree_decision(self) -> None:
        """(:class:`sap.parallel.TreeHost`) A new decision: the drone-candidate caches, which its
        trees share, start afresh."""
        self._memo, self._wide_memo, self._flights = {}, {}, {}

    def tree_context(self, vc: NDArray[np.float64] | None,
                     others: list[UgvPos | None]) -> None:
        """What UGV ``i``'s tree reads of the planner (:class:`sap.parallel.TreeHost`): the team
        value change and the positions DAP sums."""
        self._vc = vc
        self._dap_others = others
        self._ap = 0.0

    def tree_ap_time(self) -> float:
        """Seconds spent on drone candidates since :meth:`tree_context`."""
        return self._ap

    def tree_value_change(self, state: TeamState, i: int, rng: np.random.Generator
                          ) -> NDArray[np.float64]:
        """UGV ``i``'s value change (metres) over the particles its tree drew for ``state``."""
        return self._particle_value_changes(state, rng, {i: (self.team.trees[i].pool, 0)})[i]

    def _candidates(self, state: TeamState, uav: int, taken: frozenset[int]) -> list[int]:
        t0 = time.perf_counter()
        g = self.graph
        if g.grouped and taken:  # a PBP another UAV flies to observes its whole group
            taken = frozenset(g.with_mates(list(taken)))
        if len(taken) >= int(np.count_nonzero(state.status == UNKNOWN)):
            out: list[int] = []  # a fleet larger than the unknown PBPs: nothing left to fly to
        elif self.pruning == "none":
            out = [int(k) for k in np.flatnonzero(state.status == UNKNOWN) if int(k) not in taken]
            if g.grouped:  # one target per hazard group: its PBP nearest to the UAV
                dist = flight_distance(g, state, uav)
                best: dict[int, int] = {}
                for k in out:
                    grp = int(g.pbp_group[k])
                    if grp not in best or dist[k] < dist[best[grp]]:
                        best[grp] = k
                out = sorted(best.values())
        elif self.pruning == "dap" or self.widening > 0:
            # DAP, or widened IAP / LIAP: an order that is not the UAV's own (order 4 alone
            # depends on the PBPs taken), so one ranking serves every UAV of a tree node
            ranked = self._ranking(state, taken if self.pruning != "dap" and self.iap_order == 4
                                   else frozenset())
            out = [k for k in ranked if k not in taken] if taken else list(ranked)
            if self.widening <= 0:
                out = out[:self.top_k]
        else:  # iap / liap: Eq. 11's top-k, from the value change estimated at the root
            key = (uav, tuple(state.uav_xy[uav]), state.status.tobytes(), taken)
            memo = self._memo.get(key)
            if memo is None:  # the same UAV place and belief recur across the tree
                dist, score = self._iap_place(state, uav)
                score = score.copy()
                score[state.status != UNKNOWN] = 0.0  # as iap_scores
                memo = top_k(score, state.status, taken, self._keep(state), dist)
                self._memo[key] = memo
            out = list(memo)
        self._ap += time.perf_counter() - t0
        return out

    def _ranking(self, state: TeamState, taken: frozenset[int]) -> list[int]:
        """The unknown PBPs not in ``taken``, best first, as DAP and widened IAP / LIAP offer them
        to a UAV: DAP by Eq. 7's score; IAP / LIAP (:attr:`iap_order`) those worth observing
        (Eq. 11's ``v_I > 0``, which the UAV's flight time never makes 0) first, each group
        nearest to the team first (Eq. 7, where the UGVs are now, which the value change
        estimated at the root does not see), ties by index; widened, one PBP per hazard group.
        Neither order depends on the UAV, and leaving out a closed set of groups (the PBPs other
        UAVs took, with their mates) keeps the others' order, so one ranking per belief and team
        position serves every UAV: a fleet's drones no longer score the PBPs one by one."""
        key = (state.status.tobytes(), taken, tuple(state.ugv_pos), tuple(state.ugv_done),
               tuple(self._dap_others))
        memo = self._wide_memo.get(key)
        if memo is None:
            cand = untaken_unknown(state.status, taken)
            near = dap_scores(self.graph, state, self._dap_others)[cand]
            if self.pruning == "dap":
                order = np.lexsort((cand, -near))  # (top_k's order: score, then index)
            else:
                # Eq. 11 without its flight time: p (1 - p) v_c (>= 0; > 0 where v_I > 0)
                assert self._vc is not None
                p = self.graph.pbp_p[cand]
                info = p * (1.0 - p) * self._vc[cand]
                if self.iap_order == 3:  # its size where the team is (times Eq. 7's score)
                    order = np.lexsort((cand, -near, -(info * near)))
                elif self.iap_order == 4:  # at least IAP_WORTH_SHARE of the best one's first
                    top = float(info.max()) if info.size else 0.0
                    worth = (info >= IAP_WORTH_SHARE * top) & (info > 0.0)
                    order = np.lexsort((cand, -near, ~worth))
                else:  # worth observing first, then nearest first, then by index
                    order = np.lexsort((cand, -near, ~(info > 0.0)))
            memo = (self._one_per_group(cand[order]) if self.widening > 0
                    else [int(k) for k in cand[order]])
            self._wide_memo[key] = memo
        return memo

    def _iap_place(self, state: TeamState, uav: int
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """UAV ``uav``'s flight distances (metres) to every PBP and their Eq. 11 scores (known
        PBPs not zeroed) under the decision's value change; the same places recur across the
        tree (with other beliefs), and are kept for the decision."""
        assert self._vc is not None
        xy = tuple(state.uav_xy[uav])
        place = self._flights.get(xy)
        if place is None:
            dist = flight_distance(self.graph, state, uav)
            place = (dist, iap_priority(self.graph, self._vc, self.cfg.speeds.uav_mps, dist))
            self._flights[xy] = place
        return place

    def _keep(self, state: TeamState) -> int:
        """How many ranked PBPs a pruned UAV choice is given: :attr:`top_k`, or with
        :attr:`MCTSConfig.uav_widening` every unknown one, best first (the tree opens them
        progressively)."""
        if self.widening > 0:
            return int(np.count_nonzero(state.status == UNKNOWN))
        return self.top_k

    def _one_per_group(self, ranked: list[int] | NDArray[np.int64]) -> list[int]:
        """``ranked`` (PBP indices, best first) with only the first PBP of each hazard group (one
        flight observes the whole group)."""
        g = self.graph
        order = np.asarray(ranked, dtype=np.int64)
        if g.grouped and order.size > 1:
            _, first = np.unique(g.pbp_group[order], return_index=True)
            order = order[np.sort(first)]
        out: list[int] = order.tolist()
        return out

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """The most visited joint UGV + UAV action after :attr:`mcts` searches ``state``, the UAVs'
        candidates pruned as :attr:`pruning` says (IAP / LIAP value change estimated first)."""
        t0 = time.perf_counter()
        self._ap = 0.0
        self._memo = {}
        self._wide_memo = {}
        self._flights = {}
        if _decoupled(self.cfg, state):
            return self._decide_decoupled(state, rng, t0)
        if self._on_particles():
            pool = self.mcts.prepare(state, rng)
            shared = {i: (pool, pool.goal_index[i]) for i, d in enumerate(state.ugv_done) if not d}
            self._vc = np.sum(list(self._particle_value_changes(state, rng, shared).values())
                              or [np.zeros(self.graph.n_pbps)], axis=0)
            self._ap = time.perf_counter() - t0
        elif self.pruning == "iap":
            self._vc = team_value_change(self.graph, state, rng, self.iap_samples, self.mcts.paths)
            self._ap = time.perf_counter() - t0
        elif self.predictor is not None:
            robots = [(p, g) for p, g, d in zip(state.ugv_pos, state.ugv_goal, state.ugv_done,
                                                 strict=True) if not d]
            self._vc = self.predictor.team_value_change(self.graph, state.status, robots,
                                                        self.mcts.paths)
            self._ap = time.perf_counter() - t0
        dec = self.mcts.plan(state, rng)
        dec.plan_time_s, dec.ap_time_s = time.perf_counter() - t0, self._ap
        return dec

    def _robot_value_changes(self, state: TeamState,
                             rng: np.random.Generator) -> dict[int, NDArray[np.float64]]:
        """Each active UGV's value change (metres; IAP: Monte Carlo,
        :func:`robot_value_changes`; LIAP: one batched GNN pass); {} without either."""
        if self.pruning == "iap":
            return robot_value_changes(self.graph, state, rng, self.iap_samples, self.mcts.paths)
        active = [i for i, d in enumerate(state.ugv_done) if not d]
        if self.predictor is not None:
            rows = self.predictor.robot_value_change(
                self.graph, state.status, [(state.ugv_pos[i], state.ugv_goal[i]) for i in active],
                self.mcts.paths)
            return {i: rows[r] for r, i in enumerate(active)}
        return {}

    def _on_particles(self) -> bool:
        """Whether SAP-IAP estimates over the trees' particles (:attr:`iap_particles`, uncapped)."""
        return (self.pruning == "iap" and self.iap_particles > 0
                and not capped_estimator(self.graph))

    def _particle_value_changes(self, state: TeamState, rng: np.random.Generator,
                                pools: dict[int, tuple[WorldPool, int]]
                                ) -> dict[int, NDArray[np.float64]]:
        """SAP-IAP on a city (the uncapped estimator): each active UGV ``i``'s value change
        (metres) over the first :attr:`iap_particles` particles of the tree about to search for
        it, ``pools[i]`` = (world pool, the index of UGV i's goal in it): the belief conditioned
        on the UGVs reaching their goals, with their distances to them.  Of fresh draws most may
        be worlds a UGV cannot finish in (62-98% at a Brunswick or Bad Hersfeld mission's
        start), which count for nothing."""
        n = self.iap_particles
        return {i: value_change(self.graph, state.status, state.ugv_pos[i], state.ugv_goal[i], rng,
                                n, self.mcts.paths, worlds=pool.blocked[:n],
                                to_goal=pool.dist[gi][:n])
                for i, (pool, gi) in pools.items()}

    def _decide_decoupled(self, state: TeamState, rng: np.random.Generator,
                          t0: float) -> Decision:
        if self.workers is not None:
            return self._decide_in_workers(state, rng, t0, self.workers)
        if self._on_particles():
            own = {i: (pool, 0) for i, pool in self.team.prepare(state, rng).items()}
            vcs = self._particle_value_changes(state, rng, own)
        else:
            vcs = self._robot_value_changes(state, rng)
        team_vc = np.sum(list(vcs.values()), axis=0) if vcs else None
        self._ap = time.perf_counter() - t0
        active = [i for i, d in enumerate(state.ugv_done) if not d]

        def before(i: int, sub: TeamState) -> None:
            # UGV i's tree scores the drones' actions as the team's root does, so that it expects
            # of them what they will do: the team value change, DAP over the whole team
            self._vc = team_vc
            self._dap_others = [state.ugv_pos[j] if j != i else None for j in active]

        try:
            plan = self.team.plan(state, rng, before)
        finally:
            self._dap_others = []
        return self._vote(state, plan, team_vc, t0)

    def _decide_in_workers(self, state: TeamState, rng: np.random.Generator, t0: float,
                           workers: TreeWorkers) -> Decision:
        """:meth:`_decide_decoupled` with the trees in ``workers``, each on its own stream."""
        if workers.recipe.settings() != self._recipe().settings():
            # set after the planner got its jobs (e.g. iap_particles): replicas built afresh
            self.use_jobs(workers.jobs)
            assert self.workers is not None
            workers = self.workers
        active = [i for i, d in enumerate(state.ugv_done) if not d]
        seeds = tree_seeds(rng, len(state.ugv_pos))
        if self._on_particles():
            vcs = workers.value_changes(state, [TreeJob(i, seeds[i]) for i in active])
        else:
            vcs = self._robot_value_changes(state, rng)
        team_vc = np.sum([vcs[i] for i in sorted(vcs)], axis=0) if vcs else None
        ap = time.perf_counter() - t0
        jobs = [TreeJob(i, seeds[i], [state.ugv_pos[j] if j != i else None for j in active])
                for i in active]
        results, tree_ap = workers.plan(state, jobs, team_vc)
        self._ap = ap + tree_ap
        return self._vote(state, team_plan(len(state.ugv_pos), results), team_vc, t0)

    def _vote(self, state: TeamState, plan: TeamPlan, team_vc: NDArray[np.float64] | None,
              t0: float) -> Decision:
        """The decision of a decoupled team: the trees' routes, and each UAV's target voted by
        the trees' visit shares (:func:`sap.decoupled.vote_by_visits`)."""
        self._dap_others = []  # DAP at the root: the team where it is
        self._vc = team_vc
        self._memo, self._wide_memo = {}, {}
        targets: list[int | None] = []
        taken: set[int] = set()
        levels = list(plan.uav_levels)  # each tree's choice of the UAV being chosen
        for u in range(len(state.uav_xy)):
            cands = self._candidates(state, u, frozenset(taken))
            target = vote_by_visits(cands, [c.shares if c is not None else {} for c in levels])
            targets.append(target)
            if target is not None:
                taken.add(target)
            # the next UAV as each tree saw it after this UAV's target (none where it did not)
            levels = [c.below.get(target) if c is not None else None for c in levels]
        return Decision(plan.ugv_routes, targets, time.perf_counter() - t0, self._ap,
                        info={"value": plan.value, "tree_nodes": plan.tree_nodes})
