"""POMCP over high-level joint actions of UGVs and UAVs (paper Eq. 2-6).

The tree alternates belief nodes and joint actions.  A joint action is chosen robot by robot inside
the tree (UAVs first, as zero-cost choices, then UGVs), which keeps the policy space of the full
outer product while letting UCB share statistics between joint actions with the same prefix.  After
the last robot, the transition runs to the first finisher (:func:`sap.transition.joint_step`); the
PBPs it reveals branch the tree by their status among the node's particles, and a rollout follows
each observation as often as its share of the particles (a low-discrepancy chance node).  On a
graph with one-way roads the particles in which a transition leaves a UGV with no road to its goal
are not followed: every backup weighs them at their share (:meth:`TeamMCTS._split_traps`).

Particles are the worlds of a :class:`sap.worlds.WorldPool` drawn from the root belief.  A belief
node keeps the mask of particles consistent with its observations; its leaf value is the mean
shortest-path cost-to-go over those particles (hindsight estimate, the paper's "sampled shortest
paths"), summed over the UGVs that have not arrived.  UCT minimises cost; the root action is the most
visited one.  Costs are metres driven by the UGVs.
"""

from __future__ import annotations

import gc
import math
import numbers
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.actions import HOLD, UgvAction, ugv_macro_actions
from sapcosim.sap.belief import TeamState
from sapcosim.sap.decision import Decision
from sapcosim.sap.errors import InputError, require_int
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.kernels import position_cost_mean, position_costs, prior_means, split_rows
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.speeds import Speeds
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, pbp_has
from sapcosim.sap.transition import XY, Route, joint_step, settle, settle_team
from sapcosim.sap.worlds import WorldPool

#: A robot's choice in the tree: a UGV route, a UAV's PBP index, or no action.
Action = UgvAction | int | None

#: the values of :attr:`MCTSConfig.ucb_scale`
UCB_SCALES = ("value", "spread")
#: the values of :attr:`MCTSConfig.team`
TEAM_MODES = ("decoupled", "joint")

#: metres a search charges per second a UGV holds (:attr:`MCTSConfig.hold_cost`), the default since
#: 2026-12-23.  On the paper's grid (graph simulator, SAP-IAP, 20 seeds per cell) it lifts the
#: share of the clairvoyant bound's saving from 80 / 67 / 80 / 73% to 90 / 86 / 95 / 94% (bridges 1 x
#: 1, 2 x 1, random 1 x 1, 2 x 1) for 8-22% more mission time; 0.5 gets 84 / 80 / 89 / 82% for
#: 0-7% more, 1 about what never holding gets (``benchmarks/hold_sweep.py``)
DEFAULT_HOLD_COST = 0.25

#: ``candidates(state, uav, taken) -> PBP indices`` a UAV may fly to in a tree node (see
#: ``TeamMCTS.uavs_take_groups`` for what a search may assume of them).
DroneCandidates = Callable[[TeamState, int, frozenset[int]], list[int]]


@dataclass
class MCTSConfig:
    """Tree-search settings.

    Attributes:
        rollouts: simulations per decision.
        max_depth: transitions below the root before the leaf estimate is used.
        exploration: UCB constant as a fraction of the root's estimated cost-to-go (metres).
        speeds: the team's speeds in the planning model (:class:`sap.speeds.Speeds`).
        particles: worlds in the pool (default: one per rollout, at most 2000).
        prior_visits: weight, in visits, of the hindsight estimate that UGV actions start from
            (0: plain UCT, every action tried once first).
        ucb_scale: what ``exploration`` is a fraction of (:meth:`TeamMCTS._ucb_scale`):
            ``"value"`` (the root's estimated cost-to-go; the paper's, and the default) or
            ``"spread"`` (the standard deviation of the team's cost-to-go over the particles).
        team: how the planners search for a team of several UGVs: ``"decoupled"`` (the default:
            one tree of ``rollouts`` per UGV, the UAVs chosen for the whole team,
            :mod:`sap.decoupled`) or ``"joint"`` (the paper's: one tree over the team's joint
            actions).  A team of one UGV is searched the same way in both.
        settle: stop a search once its decision is settled, i.e. once no way of spending the
            remaining rollouts could change the most visited action at any level of the returned
            joint action (:meth:`TeamMCTS._settled`).  A tree's decision is exactly the one its
            full budget would return; only the random stream after it differs, so the next
            tree of a decoupled team and a mission's later decisions are other draws of the same
            law.  A decoupled tree whose UAVs have several candidates (their visit shares are
            voted on) runs every rollout.  False reproduces the runs made before the setting
            existed (2026-12-15).
        hold_cost: metres charged per second that a UGV holds in place (the hold action,
            :data:`sap.actions.HOLD`: stay until the next robot finishes, i.e. the next
            observation), offered only where a UAV flies in the joint action (CTP's UGVs never
            hold), at the planners' scale (UGV at 1 m/s); default
            :data:`DEFAULT_HOLD_COST`.  None is the paper's model, in which UGVs never hold (the
            runs made before 2026-12-23).  A held second is not driven, so a mission's cost
            (metres driven) does not include it; the charge keeps the search from trading
            unbounded time for distance (1: a second held weighs as much as a second driven).
        shuffle_outcomes: draw, at each new chance node, a shuffle of each observation
            outcome's particles from the search's generator, as the searches made before
            2026-12-23 (0e1148c) did.  Nothing reads the shuffles (the observation a rollout
            follows comes from the outcome counts), but their draws move the generator, so the
            rows made then (``reports/paper_table1``, ``reports/table1``) reproduce exactly only
            with this on; off, searches are other draws of the same law, without the cost.
        uav_widening: progressive widening of a UAV's choice in the tree, for drone candidates
            that come best first (the pruned planners' order): a choice visited ``n`` times
            offers its first ``1 + floor(uav_widening * sqrt(n))`` candidates, the others
            unopened until then; SAP-DAP, SAP-IAP and SAP-LIAP then rank every unknown PBP
            (their ``top_k`` no longer cuts the list).  0: every candidate is open from the
            start, the ``top_k`` the pruned planners keep (the paper's pruning).  None (the
            default): each planner's own, :data:`sap.pruning.DEFAULT_WIDENING`.  Unpruned SAP
            has no order to widen along and ignores it.
        iap_order: the order widened SAP-IAP and SAP-LIAP offer their PBPs in
            (:data:`sap.pruning.IAP_ORDERS`); None (the default):
            :data:`sap.pruning.IAP_WIDENING_ORDER`.  The other planners ignore it.
    """

    rollouts: int = 1000
    max_depth: int = 25
    exploration: float = 0.5
    speeds: Speeds = field(default_factory=Speeds)
    particles: int | None = None
    prior_visits: int = 3
    ucb_scale: str = "value"
    team: str = "decoupled"
    settle: bool = True
    hold_cost: float | None = DEFAULT_HOLD_COST
    shuffle_outcomes: bool = False
    uav_widening: float | None = None
    iap_order: int | None = None

    def __post_init__(self) -> None:
        """Refuse settings no search can run with (an :class:`~sap.errors.InputError` naming
        the setting): 0 rollouts returned no action at all, a NaN hold charge drove 675 m where
        179 m was the plan, ``"100"`` rollouts failed deep in the search."""
        def real(name: str, value: Any, optional: bool = False) -> None:
            if value is None and optional:
                return
            if (not isinstance(value, numbers.Real) or isinstance(value, bool)
                    or not math.isfinite(value) or value < 0):
                raise InputError(f"MCTSConfig.{name} must be a finite number >= 0"
                                 f"{' or None' if optional else ''}, not {value!r}")

        require_int("MCTSConfig.rollouts", self.rollouts, 1)
        require_int("MCTSConfig.max_depth", self.max_depth, 1)
        require_int("MCTSConfig.prior_visits", self.prior_visits, 0)
        if self.particles is not None:
            require_int("MCTSConfig.particles", self.particles, 1)
        real("exploration", self.exploration)
        real("hold_cost", self.hold_cost, optional=True)
        real("uav_widening", self.uav_widening, optional=True)


#: searches between two full collections, at least (:func:`gc_paused`)
FULL_GC_EVERY = 10
#: and at least this many times the last full collection's duration of search time between them
FULL_GC_SPACING = 20.0


class _Collector:
    """When :func:`gc_paused` last ran a full collection: searches and search seconds since, and
    how long it took."""

    searches = 0
    search_s = 0.0
    last_s = 0.0


@contextmanager
def gc_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector for a search, unless it is paused already (nested
    searches, such as a team's trees, pause it once).

    A search tree holds no cycles; its objects are freed by reference counting when the next
    search replaces the tree.  A collection traversing them finds nothing (the first after a
    pause visits every object the search made: 4-5% of a city-scale decision; a full one stalled
    decisions by 0.1-0.3 s), so after a search every object alive is frozen out of the
    collector's view (:func:`gc.freeze`).  Once at least :data:`FULL_GC_EVERY` searches and
    :data:`FULL_GC_SPACING` times the last full collection's duration of search time have
    passed, they are all unfrozen and a full collection runs instead: cyclic garbage (a
    discarded planner is some) is freed, and full collections take at most about 1/20 of the
    search time, however many objects the process holds.  Freezing is process-wide: objects
    the caller froze are unfrozen then too."""
    if not gc.isenabled():
        yield
        return
    gc.disable()
    t0 = time.perf_counter()
    try:
        yield
    finally:
        c = _Collector
        c.searches += 1
        c.search_s += time.perf_counter() - t0
        if c.searches >= FULL_GC_EVERY and c.search_s >= FULL_GC_SPACING * c.last_s:
            t1 = time.perf_counter()
            gc.unfreeze()
            gc.collect()
            c.last_s = time.perf_counter() - t1
            c.searches, c.search_s = 0, 0.0
        else:
            gc.freeze()
        gc.enable()


#: rollouts between two checks of :meth:`TeamMCTS._settled`
SETTLE_EVERY = 20


class _Node:
    """A belief node: the team state after a history, and the particles consistent with it."""

    __slots__ = ("_leaf", "first_choice", "leaf_terms", "robots", "rows", "state", "terminal",
                 "terminal_cost", "ugv_acts", "ugv_priors", "visits")

    def __init__(self, state: TeamState, rows: NDArray[np.intp]) -> None:
        self.state = state
        #: the indices of the pool's particles consistent with the node, in increasing order
        self.rows = rows
        self.visits = 0
        self.first_choice: _Choice | None = None  # the first robot's choice of the joint action
        self.terminal = state.all_done
        self.terminal_cost = 0.0
        self._leaf: float | None = None
        #: the leaf value's term of each UGV (metres; 0 for arrived UGVs), set with ``_leaf``
        self.leaf_terms: list[float] = []
        self.ugv_acts: dict[int, list[UgvAction]] = {}
        #: UGV index -> the hindsight prior of its macro-actions (:meth:`TeamMCTS._ugv_prior`),
        #: computed once per node: every UAV prefix of the node's joint actions reads it
        self.ugv_priors: dict[int, list[float]] = {}
        #: the robots that choose at this node, in order (:meth:`TeamMCTS._robots`), once asked
        self.robots: list[tuple[str, int]] | None = None



class _Choice:
    """One robot's choice inside a joint action: UCB statistics over its candidate actions."""

    __slots__ = ("actions", "children", "level", "n", "q", "untried", "visits", "width")

    def __init__(self, level: int, actions: list[Action], rng: np.random.Generator,
                 prior: list[float] | None = None, prior_visits: int = 1,
                 widening: bool = False) -> None:
        self.level = level
        self.actions = actions
        self.children: list[_Choice | _Transition | None] = [None] * len(actions)
        #: how many of the actions, from the first, are open (progressive widening); None: all
        self.width: int | None = None
        if widening and len(actions) > 1:  # the best first, the others opened as visits grow
            self.n = [0] * len(actions)
            self.q = [0.0] * len(actions)
            self.visits = 0
            self.untried = [0]
            self.width = 1
        elif prior is None:
            self.n = [0] * len(actions)
            self.q = [0.0] * len(actions)
            self.visits = 0
            order = list(range(len(actions)))
            if len(order) > 1:  # (a shuffle of one draws nothing from the generator)
                rng.shuffle(order)
            self.untried = order
        else:  # start from the hindsight estimate as if it had been visited prior_visits times
            self.n = [prior_visits] * len(actions)
            self.q = [prior_visits * v for v in prior]
            self.visits = prior_visits * len(actions)
            self.untried = []


class _Transition:
    """A complete joint action from a belief node: its duration, cost and successors."""

    __slots__ = ("children", "cost", "counts", "outcome_rows", "outcomes", "reveal",
                 "trap_cost", "trap_share", "uav_xy", "ugv_pos")

    def __init__(self, cost: float, ugv_pos: list[UgvPos], uav_xy: list[XY],
                 reveal: list[int]) -> None:
        self.cost = cost
        self.ugv_pos = ugv_pos
        self.uav_xy = uav_xy
        self.reveal = reveal
        self.children: dict[tuple[bool, ...], _Node] = {}
        #: observation outcomes among the node's particles: (obs, probability)
        self.outcomes: list[tuple[tuple[bool, ...], float]] = []
        #: each outcome's particles in increasing order (the rows of its child node)
        self.outcome_rows: list[NDArray[np.intp]] = []
        self.counts: list[int] = []
        #: the share of the node's particles in which the transition leaves some UGV trapped (no
        #: road leads from its position to its goal in that world; only on graphs with one-way
        #: roads, :meth:`TeamMCTS._split_traps`), and their mean hindsight cost-to-go (metres,
        #: the penalty for each trapped UGV): weighed at that share at every backup, never sampled
        self.trap_share = 0.0
        self.trap_cost = 0.0


def visit_shares(choice: _Choice | None) -> dict[int, float]:
    """The share of ``choice``'s visits each of its PBP targets got (a UAV's choice; ``{}`` for
    None)."""
    if choice is None:
        return {}
    total = sum(choice.n)
    return {a: n / total for a, n in zip(choice.actions, choice.n, strict=True)
            if isinstance(a, int) and total}


def below(choice: _Choice | None, action: Action) -> _Choice | None:
    """The choice of the next robot under ``action`` of ``choice`` (None where the tree did not
    search it, or where the joint action is complete there)."""
    if choice is None or action not in choice.actions:
        return None
    nxt = choice.children[choice.actions.index(action)]
    return nxt if isinstance(nxt, _Choice) else None


@dataclass
class ShareNode:
    """A tree's choice of one UAV's target at the root: each candidate PBP's share of the choice's
    visits, and under each action the next UAV's choice (absent where the tree did not search it,
    or after the last UAV).  :mod:`sap.decoupled` votes on them; plain data, they cross process
    boundaries (:mod:`sap.parallel`)."""

    shares: dict[int, float]
    below: dict[Action, ShareNode] = field(default_factory=dict)


def share_tree(choice: _Choice | None, n_uavs: int) -> ShareNode | None:
    """The UAV levels (the first ``n_uavs``) of a root's joint-action choices as
    :class:`ShareNode` s; None for no choice or one past the UAVs."""
    if choice is None or choice.level >= n_uavs:
        return None
    kids: dict[Action, ShareNode] = {}
    for act, child in zip(choice.actions, choice.children, strict=True):
        if isinstance(child, _Choice):
            sub = share_tree(child, n_uavs)
            if sub is not None:
                kids[act] = sub
    return ShareNode(visit_shares(choice), kids)


class TeamMCTS:
    """POMCP planner for a team of UGVs and UAVs on a :class:`RoadGraph`."""

    def __init__(self, graph: RoadGraph, config: MCTSConfig | None = None,
                 drone_candidates: DroneCandidates | None = None,
                 paths: BatchedPaths | None = None, uavs_take_groups: bool = False) -> None:
        self.graph = graph
        #: ``drone_candidates`` offers each UAV an unknown hazard group that no UAV before it
        #: took while one is left (the pruned planners' do): the UAVs past their number are left
        #: out of the joint action (:meth:`uav_levels`); False: every UAV chooses
        self.uavs_take_groups = uavs_take_groups
        self.cfg = config or MCTSConfig()
        if self.cfg.ucb_scale not in UCB_SCALES:
            raise ValueError(f"unknown ucb_scale {self.cfg.ucb_scale!r} (choose from "
                             f"{', '.join(UCB_SCALES)})")
        if self.cfg.team not in TEAM_MODES:
            raise ValueError(f"unknown team planning {self.cfg.team!r} (choose from "
                             f"{', '.join(TEAM_MODES)})")
        self.paths = paths or BatchedPaths(graph)
        self.drone_candidates = drone_candidates
        #: a status with every PBP blocked (:meth:`_split_traps` settles positions with it)
        self._every_pbp_blocked = np.full(graph.n_pbps, BLOCKED, dtype=np.int8)
        #: the caller reads the UAVs' visit shares, not only the most visited targets
        #: (:mod:`sap.decoupled`): a search then settles only where every UAV has one action
        self.uav_shares_used = False
        # load the compiled search kernels now (numba reads them from its cache on first use, about
        # half a second per process), so that the first decision is timed like the others
        one = np.zeros((1, graph.n_pbps), dtype=bool)
        self.paths.reach_targets(one, [0], [0])

    # -- tree construction -------------------------------------------------------------------
    def _ugv_actions(self, node: _Node, i: int) -> list[UgvAction]:
        acts = node.ugv_acts.get(i)
        if acts is None:
            st = node.state
            key = (st.ugv_pos[i], st.status.tobytes(), st.ugv_goal[i])
            acts = self._macro_memo.get(key)
            if acts is None:  # the same position and belief recur across the tree
                acts = ugv_macro_actions(self.graph, st.ugv_pos[i], st.status, st.ugv_goal[i])
                self._macro_memo[key] = acts
            node.ugv_acts[i] = acts
        return acts

    def uav_levels(self, state: TeamState) -> int:
        """How many UAVs choose at a node of ``state`` (the first levels of its joint action):
        every UAV, or with :attr:`uavs_take_groups` (each UAV takes one unknown hazard group)
        those up to the number of unknown groups, the others having nothing left to fly to (a
        fleet larger than the unknown roads costs no search; they hold where they are)."""
        if self.drone_candidates is None or not state.uav_xy:
            return 0
        if not self.uavs_take_groups:
            return len(state.uav_xy)
        unknown = state.status == UNKNOWN
        g = self.graph
        groups = (int(np.unique(g.pbp_group[unknown]).size) if g.grouped
                  else int(np.count_nonzero(unknown)))
        return min(len(state.uav_xy), groups)

    def _robots(self, state: TeamState) -> list[tuple[str, int]]:
        """Who chooses at a node, in order: the UAVs that have something to fly to
        (:meth:`uav_levels`), then every UGV not yet at its goal."""
        robots: list[tuple[str, int]] = [("uav", j) for j in range(self.uav_levels(state))]
        robots += [("ugv", i) for i, d in enumerate(state.ugv_done) if not d]
        return robots

    def _actions(self, node: _Node, robots: list[tuple[str, int]], level: int,
                 prefix: list[Action]) -> list[Action]:
        kind, idx = robots[level]
        st = node.state
        if kind == "ugv":
            acts: list[Action] = list(self._ugv_actions(node, idx))
            if acts and self.cfg.hold_cost is not None and any(
                    k == "uav" and isinstance(a, int) for (k, _), a in zip(robots, prefix,
                                                                        strict=False)):
                acts.append(HOLD)  # it may hold for a scout's observation
            return acts or [None]
        assert self.drone_candidates is not None
        # the UAVs choose first (:meth:`_robots`): the prefix is theirs, targets or None
        taken = cast(frozenset[int], frozenset(prefix).difference((None,)))
        cands: list[Action] = list(self.drone_candidates(st, idx, taken))
        return cands or [None]

    def _hold_time(self, node: _Node, robots: list[tuple[str, int]], prefix: list[Action]) -> float:
        """Seconds until the first of the robots that chose before (``prefix``) finishes its action:
        how long a UGV choosing now would hold (a UAV flies among them, or it may not hold)."""
        st = node.state
        sp = self.cfg.speeds
        g = self.graph
        best = math.inf
        for (kind, idx), a in zip(robots, prefix, strict=False):
            if kind == "uav" and isinstance(a, int):
                x, y = st.uav_xy[idx]
                tx, ty = g.points()[g.n_vertices + a]
                best = min(best, math.hypot(tx - x, ty - y) / sp.uav_mps)
            elif isinstance(a, UgvAction) and not a.holds:
                best = min(best, a.length / sp.ugv_mps)
        return best

    def _decision(self, node: _Node, robots: list[tuple[str, int]], level: int,
                  prefix: list[Action]) -> _Choice:
        acts = self._actions(node, robots, level, prefix)
        kind, idx = robots[level]
        prior = None
        if kind == "ugv" and self.cfg.prior_visits > 0 and acts[0] is not None:
            base = node.ugv_priors.get(idx)
            if base is None:
                base = node.ugv_priors[idx] = self._ugv_prior(node, idx,
                                                              self._ugv_actions(node, idx))
            prior = list(base)
            if acts[-1] is HOLD:  # hold: its charge, then the node's hindsight cost-to-go
                assert self.cfg.hold_cost is not None
                prior.append(self.cfg.hold_cost * self._hold_time(node, robots, prefix)
                             + self._leaf(node))
        return _Choice(level, acts, self.rng, prior, self.cfg.prior_visits,
                       widening=kind == "uav" and (self.cfg.uav_widening or 0.0) > 0)

    def _ugv_prior(self, node: _Node, i: int, acts: list[UgvAction]) -> list[float]:
        """Hindsight team cost of each action of UGV ``i``: drive, observe, then clairvoyant."""
        rows = node.rows
        if not rows.size:
            return [0.0] * len(acts)
        dist = self.pool.dist[self.pool.goal_index[i]]
        others = self._leaf(node) - node.leaf_terms[i]
        args = self._prior_args.get(id(acts))
        if args is None:  # the action lists recur across the tree (:meth:`_ugv_actions`)
            args = self._prior_args[id(acts)] = self._prior_inputs(node.state, i, acts)
        lengths, targets, scout_pbp, scout_via, scout_back = args
        means = prior_means(dist, rows, targets, scout_pbp, scout_via, scout_back,
                            self.pool.blocked, float(self.pool.penalty))
        out: list[float] = (lengths + means + others).tolist()
        return out

    def _prior_inputs(self, st: TeamState, i: int, acts: list[UgvAction]) -> tuple[
            NDArray[np.float64], NDArray[np.int64], NDArray[np.int64], NDArray[np.int64],
            NDArray[np.float64]]:
        """The arrays :func:`prior_means` reads for UGV ``i``'s actions ``acts`` in ``st``: each
        action's length and target, and where the target is an unknown PBP, the PBP, the vertex
        the UGV turns back to and the way back (metres)."""
        g = self.graph
        nv = g.n_vertices
        n_a = len(acts)
        lengths = np.empty(n_a)
        targets = np.empty(n_a, dtype=np.int64)
        scout_pbp = np.full(n_a, -1, dtype=np.int64)
        scout_via = np.zeros(n_a, dtype=np.int64)
        scout_back = np.zeros(n_a)
        for col, act in enumerate(acts):
            t = act.target
            lengths[col] = act.length
            targets[col] = t
            if pbp_has(nv, st.status, t, UNKNOWN):
                if len(act.route) >= 2:
                    via = act.route[-2]
                else:  # it heads to t along its own edge: turned back, it returns to the other end
                    a, b, _ = st.ugv_pos[i]
                    via = b if t == a else a
                scout_pbp[col] = t - nv
                scout_via[col] = via
                scout_back[col] = g.length(via, t)
        return lengths, targets, scout_pbp, scout_via, scout_back

    def _transition(self, node: _Node, robots: list[tuple[str, int]],
                    chosen: list[Action]) -> _Transition:
        st = node.state
        ugv_t: list[Route | None] = [None] * len(st.ugv_pos)
        uav_t: list[int | None] = [None] * len(st.uav_xy)
        for (kind, idx), a in zip(robots, chosen, strict=True):
            if kind == "ugv":
                ugv_t[idx] = a.route if isinstance(a, UgvAction) else None
            else:
                uav_t[idx] = a if isinstance(a, int) else None
        step = joint_step(self.graph, st.status, st.ugv_pos, ugv_t, st.uav_xy, uav_t,
                          self.cfg.speeds.ugv_mps, self.cfg.speeds.uav_mps)
        cost = sum(step.moved)
        if self.cfg.hold_cost is not None:
            cost += self.cfg.hold_cost * sum(step.held)
        tr = _Transition(cost, step.ugv_pos, step.uav_xy, step.reveal)
        rows = node.rows
        if tr.reveal and rows.size:
            self._split(tr, rows)
        if self.graph.directed and rows.size:
            self._split_traps(node, tr)
        return tr

    def _split_traps(self, node: _Node, tr: _Transition) -> None:
        """Take out of ``tr``'s outcomes the particles in which it traps a UGV, and weigh them
        at their exact share (``tr.trap_share``, ``tr.trap_cost``).

        On a graph with one-way roads a transition may take a UGV where, in some worlds, no road
        leads on to its goal (one-way streets into a part whose exits are blocked).  Followed as
        samples, such worlds are rare outcomes: an outcome of share ``p`` is first followed at
        about the ``1 / (2 p)``-th visit, so an action weighed on a few dozen rollouts counts a
        rare trap either not at all or far above its share.  In such a world the UGV never
        arrives whatever the team does next, so each backup adds their exact share times their
        hindsight cost-to-go (the leaf's estimate: the penalty for each trapped UGV, the shortest
        routes for the others), and the rollouts follow the other worlds only.  The child nodes keep
        only the untrapped particles; with none left the transition has no outcome to follow.

        Each UGV's position is read as :func:`sap.transition.settle` leaves it where every PBP
        is blocked: on a vertex it stands on it, at a PBP ahead it stays on its road's end.  The
        distance from there is infinite through the PBP in the worlds that block it, and no
        shorter than from the PBP itself in the others (the way back through the road is no
        shorter), so it is each world's distance from where ``settle`` puts the UGV once the PBP
        is observed, and one pass over the node's particles finds them all."""
        st = node.state
        rows = node.rows
        settled = self._every_pbp_blocked
        costs = [self._row_costs(i, settle(self.graph, pos, settled), rows)
                 for i, (pos, d) in enumerate(zip(tr.ugv_pos, st.ugv_done, strict=True)) if not d]
        if not costs:
            return
        trapped = ~np.isfinite(costs[0])
        for c in costs[1:]:
            trapped |= ~np.isfinite(c)
        trap_n = int(np.count_nonzero(trapped))
        if not trap_n:
            return
        penalty = self.pool.penalty
        total = np.zeros(trap_n)
        for c in costs:
            ct = c[trapped]
            total += np.where(np.isfinite(ct), ct, penalty)
        tr.trap_share = trap_n / rows.size
        tr.trap_cost = float(total.mean())
        if trap_n == rows.size:
            tr.outcomes, tr.outcome_rows, tr.counts = [], [], []
            return
        free = rows[~trapped]
        if tr.outcomes:
            lost = np.zeros(self.pool.size, dtype=bool)
            lost[rows[trapped]] = True
            kept = [(obs, part[~lost[part]]) for (obs, _), part in zip(tr.outcomes,
                                                                       tr.outcome_rows,
                                                                       strict=True)]
            kept = [(obs, part) for obs, part in kept if part.size]
        else:
            kept = [((), free)]
        tr.outcomes = [(obs, part.size / free.size) for obs, part in kept]
        tr.outcome_rows = [part for _, part in kept]
        tr.counts = [0] * len(kept)

    def _row_costs(self, i: int, pos: UgvPos, rows: NDArray[np.intp]) -> NDArray[np.float64]:
        """``(R,)`` metres from UGV ``i``'s position ``pos`` to its goal in each particle of
        ``rows`` (``inf`` where no road leads there), as :meth:`_leaf` reads them."""
        a, b, off_a, off_b = self._ends(pos)
        out: NDArray[np.float64] = position_costs(self.pool.dist[self.pool.goal_index[i]], rows,
                                                  a, b, off_a, off_b)
        return out

    def _ends(self, pos: UgvPos) -> tuple[int, int, float, float]:
        """``(a, b, off_a, off_b)``: a UGV position as the distance kernels read it, metres to
        each end of its road that it may drive to (``inf``: not that way; both ``inf`` at a
        vertex, ``b < 0``)."""
        a, b, off = pos
        off_a = off_b = math.inf
        if b >= 0:
            g = self.graph
            if g.has_edge(b, a):
                off_a = off
            if g.has_edge(a, b):
                off_b = g.length(a, b) - off
        return a, b, off_a, off_b

    def _split(self, tr: _Transition, rows: NDArray[np.intp]) -> None:
        """Fill ``tr.outcomes``: the observation patterns of ``tr.reveal`` among the particles
        ``rows``, in lexicographic order (False before True), each with its probability, and
        ``tr.outcome_rows``: each pattern's particles in increasing order.  The PBPs of one
        hazard group share their status in every particle, so a pattern is read from each
        group's first revealed PBP."""
        blocked = self.pool.blocked
        reveal = tr.reveal
        g = self.graph
        cols = reveal
        spread: list[int] | None = None  # for each revealed PBP, its column among ``cols``
        if g.grouped and len(reveal) > 1:
            first: dict[int, int] = {}
            spread = [first.setdefault(int(g.pbp_group[k]), len(first)) for k in reveal]
            if len(first) < len(reveal):
                cols = [reveal[spread.index(c)] for c in range(len(first))]
            else:
                spread = None
        r = len(cols)
        if r == 1:
            opened, closed = split_rows(blocked, rows, cols[0])
            if not closed.size:
                parts = [(0, rows)]
            elif not opened.size:
                parts = [(1, rows)]
            else:
                parts = [(0, opened), (1, closed)]
        else:
            # patterns as integers, the first column most significant: sorted codes are the
            # patterns in lexicographic order
            shifts = np.arange(r - 1, -1, -1, dtype=np.int64)
            codes = blocked[np.ix_(rows, np.asarray(cols, dtype=np.intp))].astype(np.int64) @ (
                np.int64(1) << shifts)
            present = (np.flatnonzero(np.bincount(codes, minlength=2)).tolist() if r <= 16
                       else np.unique(codes).tolist())
            parts = [(code, rows[codes == code]) for code in present]
        size = rows.size
        shuffle = self.cfg.shuffle_outcomes
        for code, members in parts:
            if shuffle:  # (the generator's stream of the searches before 2026-12-23)
                self.rng.shuffle(members.copy())
            bits = (code == 1,) if r == 1 else tuple(bool((code >> b) & 1)
                                                      for b in range(r - 1, -1, -1))
            obs = bits if spread is None else tuple(bits[c] for c in spread)
            tr.outcomes.append((obs, members.size / size))
            tr.outcome_rows.append(members)
        tr.counts = [0] * len(tr.outcomes)

    def _child(self, node: _Node, tr: _Transition, obs: tuple[bool, ...],
               rows: NDArray[np.intp]) -> _Node:
        """The belief node after ``tr`` with observation ``obs``, whose particles are ``rows``."""
        st = node.state
        status = st.status.copy()
        for k, blk in zip(tr.reveal, obs, strict=True):
            status[k] = BLOCKED if blk else OPEN
        pos, done = settle_team(self.graph, status, tr.ugv_pos, st.ugv_goal, st.ugv_done)
        return _Node(TeamState(status, pos, list(st.ugv_goal), done, list(tr.uav_xy)), rows)

    def _leaf(self, node: _Node) -> float:
        if node._leaf is None:
            st = node.state
            rows = node.rows
            pool = self.pool
            terms = [0.0] * len(st.ugv_pos)
            for i, (pos, d) in enumerate(zip(st.ugv_pos, st.ugv_done, strict=True)):
                if d:
                    continue
                if not rows.size:
                    terms[i] = pool.penalty
                    continue
                a, b, off_a, off_b = self._ends(pos)
                terms[i] = position_cost_mean(pool.dist[pool.goal_index[i]], rows, a, b, off_a,
                                              off_b, float(pool.penalty))
            total = 0.0
            for i, d in enumerate(st.ugv_done):
                if not d:
                    total += terms[i]
            node.leaf_terms = terms
            node._leaf = total
        return node._leaf

    def _ucb_scale(self, root: _Node) -> float:
        """Metres the exploration constant is a fraction of: the root's estimated cost-to-go
        (``ucb_scale == "value"``, the paper's), or the standard deviation of the team's
        cost-to-go over the root's particles (``"spread"``: the spread of the returns that UCB has
        to tell apart, which does not grow with the size of the team or the map)."""
        if self.cfg.ucb_scale == "value":
            return self._leaf(root)
        st = root.state
        total = np.zeros(self.pool.size)
        for i, (pos, done) in enumerate(zip(st.ugv_pos, st.ugv_done, strict=True)):
            if not done:
                total += self.pool.cost_to_go(i, pos)
        return float(total.std())

    # -- search -------------------------------------------------------------------------------
    def _simulate(self, node: _Node, depth: int) -> float:
        if node.terminal:
            node.visits += 1
            return node.terminal_cost
        if node.visits == 0 or depth >= self.cfg.max_depth:
            node.visits += 1
            return self._leaf(node)
        robots = node.robots
        if robots is None:
            robots = node.robots = self._robots(node.state)
        if node.first_choice is None:
            st = node.state
            stuck = [i for i, d in enumerate(st.ugv_done) if not d and not self._ugv_actions(node, i)]
            if stuck:  # a UGV boxed in by blocked roads: only unsolvable particles lead here
                node.terminal = True
                node.terminal_cost = self.pool.penalty * len(stuck)
                node.visits += 1
                return node.terminal_cost
            node.first_choice = self._decision(node, robots, 0, [])
        dec = node.first_choice
        trail: list[tuple[_Choice, int]] = []
        chosen: list[Action] = []
        c = self.c_ucb
        while True:
            width = dec.width
            if width is not None and width < len(dec.n) and (
                    1 + int((self.cfg.uav_widening or 0.0) * math.sqrt(dec.visits)) > width):
                dec.untried.append(width)  # open the next candidate
                width = dec.width = width + 1
            if dec.untried:
                i = dec.untried.pop()
            elif len(dec.n) == 1:
                i = 0
            else:
                log_n = math.log(dec.visits)
                best = math.inf
                i = 0
                q, n = dec.q, dec.n
                sqrt = math.sqrt
                for j in range(len(n) if width is None else width):
                    s = q[j] / n[j] - c * sqrt(log_n / n[j])
                    if s < best:
                        best, i = s, j
            trail.append((dec, i))
            chosen.append(dec.actions[i])
            child = dec.children[i]
            if child is None:
                lvl = dec.level + 1
                if lvl < len(robots):
                    child = self._decision(node, robots, lvl, chosen)
                else:
                    child = self._transition(node, robots, chosen)
                dec.children[i] = child
            if isinstance(child, _Transition):
                break
            dec = child
        tr = child
        share = tr.trap_share
        if share >= 1.0:  # every particle traps a UGV: nothing left to follow
            cost = tr.cost + tr.trap_cost
        else:
            if tr.outcomes:
                # low-discrepancy chance node: follow the outcome furthest below its probability
                counts = tr.counts
                outcomes = tr.outcomes
                total = sum(counts) + 1
                j = 0
                lead = outcomes[0][1] * total - counts[0]
                for o in range(1, len(outcomes)):
                    gap = outcomes[o][1] * total - counts[o]
                    if gap > lead:
                        lead, j = gap, o
                obs = outcomes[j][0]
                counts[j] += 1
            else:  # nothing observed (every node has particles, so a reveal has outcomes)
                assert not tr.reveal
                obs = ()
            nxt = tr.children.get(obs)
            if nxt is None:
                nxt = self._child(node, tr, obs, tr.outcome_rows[j] if tr.outcomes else node.rows)
                tr.children[obs] = nxt
                self.n_nodes += 1
            after = self._simulate(nxt, depth + 1)
            if share:  # the trapped particles, at their share (:meth:`_split_traps`)
                after = share * tr.trap_cost + (1.0 - share) * after
            cost = tr.cost + after
        for d, i in trail:
            d.visits += 1
            d.n[i] += 1
            d.q[i] += cost
        node.visits += 1
        return cost

    @staticmethod
    def _settled(root: _Node, remaining: int, shared: int = 0) -> bool:
        """Whether ``remaining`` more rollouts could not change the returned joint action: at every
        level of it the most visited action leads the next by more than ``remaining`` visits (a
        rollout adds one visit to one action per level, and ties go by the totals), or is the
        only one.  A root not yet expanded is settled only where it is terminal.  The first
        ``shared`` levels (the UAVs', whose visit shares the caller reads) are settled only with
        a single action."""
        dec = root.first_choice
        if dec is None:
            return root.terminal
        while isinstance(dec, _Choice):
            n, q = dec.n, dec.q
            if len(n) > 1 and dec.level < shared:
                return False
            if len(n) > 1:
                i = max(range(len(n)), key=lambda j: (n[j], -q[j]))
                second = max(n[j] for j in range(len(n)) if j != i)
                if n[i] - second <= remaining:
                    return False
            else:
                i = 0
            nxt = dec.children[i]
            if nxt is None:  # the next level is not built yet: its actions are unknown
                return False
            dec = nxt if isinstance(nxt, _Choice) else None
        return True

    def plan(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """Search from ``state`` and return the most visited joint action (its ``info``: the root's
        estimated cost-to-go ``value`` in metres and ``tree_nodes``; times are the caller's).

        Python's cyclic garbage collector is paused for the search, and the objects alive after
        it are frozen out of its view (:func:`gc_paused`)."""
        with gc_paused():
            return self._plan(state, rng)

    def prepare(self, state: TeamState, rng: np.random.Generator) -> WorldPool:
        """Draw the particles of the search of ``state`` now: the next :meth:`plan` of this very
        state object searches them (a caller may read them first, e.g. to estimate with them)."""
        self.pool = self._draw_pool(state, rng)
        self._prepared: TeamState | None = state
        return self.pool

    def _draw_pool(self, state: TeamState, rng: np.random.Generator) -> WorldPool:
        count = self.cfg.particles or min(max(self.cfg.rollouts, 1), 2000)
        return WorldPool(self.graph, self.paths, state.status, state.ugv_pos, state.ugv_goal,
                         [not d for d in state.ugv_done], count, rng,
                         previous=getattr(self, "pool", None))

    def _plan(self, state: TeamState, rng: np.random.Generator) -> Decision:
        cfg = self.cfg
        self.rng = rng
        self._macro_memo: dict[tuple[UgvPos, bytes, int], list[UgvAction]] = {}
        #: id of an action list of ``_macro_memo`` -> its :meth:`_prior_inputs`
        self._prior_args: dict[int, tuple[NDArray[np.float64], NDArray[np.int64],
                                          NDArray[np.int64], NDArray[np.int64],
                                          NDArray[np.float64]]] = {}
        if getattr(self, "_prepared", None) is not state:
            self.pool = self._draw_pool(state, rng)
        self._prepared = None
        root = _Node(state.copy(), np.arange(self.pool.size, dtype=np.intp))
        self.last_root = root  # kept for inspection (tests, diagnostics)
        self.n_nodes = 1
        self.c_ucb = cfg.exploration * max(self._ucb_scale(root), 1.0)
        root.visits = 1
        self.rollouts_run = cfg.rollouts
        shared = self.uav_levels(state) if self.uav_shares_used else 0
        for sim in range(cfg.rollouts):
            if (cfg.settle and sim % SETTLE_EVERY == 0
                    and self._settled(root, cfg.rollouts - sim, shared)):
                self.rollouts_run = sim
                break
            self._simulate(root, 0)
        robots = self._robots(state)
        ugv_t: list[list[int] | None] = [None] * len(state.ugv_pos)
        uav_t: list[int | None] = [None] * len(state.uav_xy)
        dec = root.first_choice
        value = self._leaf(root)
        level = 0
        while isinstance(dec, _Choice):
            visits, totals = dec.n, dec.q
            i = max(range(len(visits)), key=lambda j: (visits[j], -totals[j]))
            if level == 0 and dec.n[i]:
                value = dec.q[i] / dec.n[i]
            kind, idx = robots[dec.level]
            act = dec.actions[i]
            if kind == "ugv":
                ugv_t[idx] = list(act.route) if isinstance(act, UgvAction) else None
            else:
                uav_t[idx] = act if isinstance(act, int) else None
            nxt = dec.children[i]
            dec = nxt if isinstance(nxt, _Choice) else None
            level += 1
        return Decision(ugv_t, uav_t, info={"value": value, "tree_nodes": self.n_nodes,
                                             "rollouts": self.rollouts_run})
