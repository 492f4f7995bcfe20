"""Drone-action pruning: distance-based (DAP, paper Eq. 7) and information-gain-based (IAP, Eq. 11).

- DAP score of PBP ``e`` for any UAV: ``1 / sum_i dist(q_ugv_i, q_e)`` (Euclidean, metres).
- IAP score of PBP ``e`` for UAV ``j``: ``v_I = (1 / t_uav) * p_e (1 - p_e) * sum_i v_c^i`` with
  ``t_uav`` the UAV's straight-line flight time (s) and ``v_c^i = V(b | e blocked) - V(b | e open)``,
  the value change of UGV ``i`` (metres), estimated by :func:`value_change`.

The pruned planners keep the top-K PBPs per UAV (default K = 1).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.belief import TeamState
from sapcosim.sap.errors import InputError
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.kernels import route_through_pbps
from sapcosim.sap.paths import (
    CORE_MAX_PBPS,
    BatchedPaths,
    distance_from_position,
    from_position,
)
from sapcosim.sap.status import UNKNOWN, UgvPos
from sapcosim.sap.transition import ugv_xy
from sapcosim.sap.worlds import UNREACHABLE_PENALTY, sample_blocked

#: drone-action prunings of SAP: none (every unknown PBP is a candidate), distance-based,
#: information-gain-based (Monte Carlo), learned information gain (GNN)
PRUNINGS = ("none", "dap", "iap", "liap")

#: each pruning's progressive widening of its UAV choices where none is asked for
#: (:attr:`sap.mcts.MCTSConfig.uav_widening`; absent: 0, the paper's top-K).  On the paper's grid
#: with holds, 0.25 lifts SAP-DAP in all 18 cells (``reports/table1_widen``, 50 seeds per cell:
#: 83-95% of the clairvoyant bound's saving against CTP to 92-100%, 19.9 m per mission), and
#: SAP-IAP and SAP-LIAP, widened along :data:`IAP_WIDENING_ORDER` 2, by 6.0 and 8.3 m per
#: mission (``reports/table1_iap_widen``, 50 seeds per cell: 92.6-99.9% and 93.8-99.7%)
DEFAULT_WIDENING = {"dap": 0.25, "iap": 0.25, "liap": 0.25}

#: the order in which widened SAP-IAP and SAP-LIAP offer their PBPs by default
#: (:attr:`sap.mcts.MCTSConfig.iap_order` picks another; a batch folder records it):
#: 1, Eq. 11's top-1 then the other PBPs with v_I > 0 by Eq. 11 (the folders of 2026-12-24);
#: 2, the PBPs with v_I > 0 then the others, each nearest to the team first (Eq. 7);
#: 3, the PBPs with v_I > 0 by ``p (1 - p) v_c`` times Eq. 7's score (the information's size where
#: the team is, not the UAV's flight time), then the others nearest to the team first;
#: 4, as 2 with "worth observing" meaning ``p (1 - p) v_c`` at least :data:`IAP_WORTH_SHARE` of
#: the largest one's.  Against order 2 on the same worlds, metres per mission: order 3 +2.1
#: (SAP-IAP) and +2.8 (SAP-LIAP), ``reports/table1_iap_order3`` (12 seeds per cell); order 4
#: +1.5 (SAP-IAP), ``reports/table1_iap_order4`` (20 seeds per cell)
IAP_WIDENING_ORDER = 2
#: the orders widened SAP-IAP and SAP-LIAP can offer their PBPs in (order 1 is gone)
IAP_ORDERS = (2, 3, 4)

#: order 4's share (of the largest ``p (1 - p) v_c`` among the candidates) a PBP's must reach to
#: be offered first
IAP_WORTH_SHARE = 0.1


def iap_order_of(given: int | None = None) -> int:
    """The order (:data:`IAP_ORDERS`) widened SAP-IAP / SAP-LIAP offer their PBPs in: ``given``,
    or where None :data:`IAP_WIDENING_ORDER`; another number is an :class:`InputError`."""
    if given is None:
        return IAP_WIDENING_ORDER
    if isinstance(given, bool) or not isinstance(given, int) or given not in IAP_ORDERS:
        gone = " (order 1, of the folders of 2026-12-24, no longer exists)" if given == 1 else ""
        raise InputError(f"IAP widening order {given!r} is not one of "
                         f"{', '.join(map(str, IAP_ORDERS))}{gone}")
    return given


def widening_of(pruning: str, given: float | None = None) -> float:
    """The widening (:attr:`sap.mcts.MCTSConfig.uav_widening`) a planner of ``pruning`` searches
    with: ``given``, or where None its default (:data:`DEFAULT_WIDENING`); 0 for unpruned SAP."""
    if pruning == "none":
        return 0.0
    return DEFAULT_WIDENING.get(pruning, 0.0) if given is None else float(given)


def capped_estimator(graph: RoadGraph) -> bool:
    """Whether :func:`value_change` charges ``min(cost, penalty)`` on ``graph`` by default: on
    graphs with fewer than :data:`~sap.paths.CORE_MAX_PBPS` PBPs (the paper's, Table 1)."""
    return graph.n_pbps < CORE_MAX_PBPS


def estimator_penalty(graph: RoadGraph) -> float:
    """The cost cap (metres) of :func:`value_change`'s default on ``graph``: ``inf`` where it is
    uncapped.  The learned predictor is told it (its ``"cities"`` inputs)."""
    return UNREACHABLE_PENALTY if capped_estimator(graph) else float("inf")


def value_change(graph: RoadGraph, status: NDArray[np.int8], pos: UgvPos, goal: int,
                 rng: np.random.Generator, samples: int = 1000,
                 paths: BatchedPaths | None = None,
                 penalty: float = UNREACHABLE_PENALTY,
                 capped: bool | None = None,
                 worlds: NDArray[np.bool_] | None = None,
                 to_goal: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """``(K,)`` value change ``v_c`` (metres) of every PBP for one UGV at ``pos`` heading to ``goal``.

    ``V(b | e blocked)`` and ``V(b | e open)`` are means over ``samples`` realisations of the other
    unknown PBPs of the shortest-path cost from ``pos`` to ``goal``.  Both values are evaluated on
    the same realisations (paired), all edges and samples at once: from the distances to the goal
    and from the robot in each sampled world, forcing ``e`` open is a minimum over the paths through
    ``e``; forcing it blocked needs a new shortest path only in the worlds where ``e`` is open and
    on a shortest path, and those are batched together.  Clipped at 0; exactly 0 for PBPs whose
    status is known (p in {0, 1} or observed).  The PBPs of a hazard group are forced together and
    share the group's value.  This is also the label generator of the learned predictor.

    ``capped`` (the paper-era estimator, Table 1): every cost counts ``min(cost, penalty)`` (so
    ``penalty`` where unreachable).  On a city a route is longer than the 500 m cap and every
    ``v_c`` would be 0, so uncapped: the mean over the pairs in which the UGV reaches its goal
    both ways of the cost difference (a world in which it does not is not one the mission can be
    in).  ``None``: capped on graphs with fewer than :data:`~sap.paths.CORE_MAX_PBPS` PBPs (the
    paper's), uncapped from there on.

    ``worlds`` ``(W, K)``: the realisations to use instead of ``samples`` fresh draws (then
    ``rng`` is not used), e.g. a planner's particles; ``to_goal`` ``(W, n)``: their distances to
    ``goal`` where already known (:attr:`sap.worlds.WorldPool.dist`).
    """
    paths = paths or BatchedPaths(graph)
    if capped is None:
        capped = capped_estimator(graph)
    out = np.zeros(graph.n_pbps)
    unknown = np.flatnonzero(status == UNKNOWN)
    if unknown.size == 0 or samples <= 0:
        return out
    n = graph.n_vertices
    if worlds is None:
        worlds = sample_blocked(graph, status, rng, samples)
    sp = None if to_goal is None else distance_from_position(graph, to_goal, pos)
    if not capped:
        # a world in which the UGV cannot reach its goal counts neither way (only pairs of finite
        # costs do, and blocking a PBP never reconnects): found by a walk, the others are searched
        live = paths.position_reaches(worlds, pos, goal) if sp is None else np.isfinite(sp)
        if not live.any():
            return out
        if not live.all():
            worlds = worlds[live]
            if to_goal is not None and sp is not None:
                to_goal, sp = to_goal[live], sp[live]
    if to_goal is None or sp is None:
        to_goal = paths.to_targets(worlds, [goal])[0]
        sp = distance_from_position(graph, to_goal, pos)
    from_pos = from_position(paths, worlds, pos)
    a, b, d = pos
    ends = np.asarray(graph.pbp_ends, dtype=np.int64).reshape(-1, 2)[unknown]
    us, vs = ends[:, 0], ends[:, 1]
    half = np.asarray(graph.pbp_half, dtype=float)[unknown]
    two_way = ~graph.pbp_oneway[unknown]
    # (W, U) the shortest route through each unknown PBP (the same sums as one PBP at a time)
    via = route_through_pbps(np.ascontiguousarray(from_pos), np.ascontiguousarray(to_goal),
                             np.ascontiguousarray(us), np.ascontiguousarray(vs),
                             np.ascontiguousarray(half), np.ascontiguousarray(two_way))
    col = {int(k): c for c, k in enumerate(unknown)}
    if b >= 0:
        for node in (a, b):
            k = node - n
            if node < n or k not in col:
                continue
            # the UGV is on this road, next to the PBP
            other_end = b if node == a else a
            u, v = (int(x) for x in graph.pbp_ends[k])
            if not (graph.pbp_oneway[k] and other_end == v):  # (no way back up a one-way road)
                to_pbp = d if node == a else graph.length(a, b) - d
                far = v if other_end == u else u
                via[:, col[k]] = np.minimum(via[:, col[k]], to_pbp + float(graph.pbp_half[k])
                                            + to_goal[:, far])
    # a hazard group is opened or blocked as a whole: its value is that of the group, for each PBP
    leaders = [int(k) for k in unknown if graph.mates(int(k))[0] == k]
    lcols = np.asarray([col[k] for k in leaders], dtype=np.intp)
    lvia = via[:, lcols]
    for c, k in enumerate(leaders):
        for m in graph.mates(k)[1:]:
            lvia[:, c] = np.minimum(lvia[:, c], via[:, col[m]])
    blk = worlds[:, leaders]
    spc = sp[:, None]
    sp_open = np.where(blk, np.minimum(spc, lvia), spc)
    sp_blk = np.repeat(spc, len(leaders), axis=1)
    on_path = ~blk & (lvia <= spc + 1e-9) & np.isfinite(spc)
    wrows, wcols = np.nonzero(on_path.T)  # grouped by leader
    if wrows.size:
        forced = worlds[wcols].copy()
        for c, k in enumerate(leaders):
            sel = wrows == c
            if sel.any():
                forced[np.ix_(np.flatnonzero(sel), np.asarray(graph.mates(k)))] = True
        if graph.n_pbps >= CORE_MAX_PBPS:  # city scale: a search per world that stops at pos
            # a forced world blocks what its world does and more: that world's distances from
            # the UGV bound its own from below
            again = paths.position_to_target(forced, pos, goal, from_pos, wcols)
            sp_rows = sp[wcols]
            # blocking a PBP never shortens the route; a tie within rounding is no change at all
            again = np.where(again <= sp_rows + 1e-9 * np.maximum(sp_rows, 1.0), sp_rows, again)
        else:
            again = distance_from_position(graph, paths.to_targets(forced, [goal])[0], pos)
        sp_blk[wcols, wrows] = again
    if capped:
        hi = np.ascontiguousarray(np.minimum(sp_blk, penalty).T)
        lo = np.ascontiguousarray(np.minimum(sp_open, penalty).T)
        value = hi.mean(axis=1) - lo.mean(axis=1)
    else:
        ok = np.isfinite(sp_blk) & np.isfinite(sp_open)
        diff = np.where(ok, sp_blk, 0.0) - np.where(ok, sp_open, 0.0)
        value = diff.sum(axis=0) / np.maximum(ok.sum(axis=0), 1)
    for c, k in enumerate(leaders):
        out[graph.mates(k)] = max(0.0, float(value[c]))
    return out


def robot_value_changes(graph: RoadGraph, state: TeamState, rng: np.random.Generator,
                        samples: int = 1000,
                        paths: BatchedPaths | None = None) -> dict[int, NDArray[np.float64]]:
    """``{i: v_c^i}`` (metres) of every UGV ``i`` that has not arrived, drawn in UGV order."""
    paths = paths or BatchedPaths(graph)
    return {i: value_change(graph, state.status, pos, goal, rng, samples, paths)
            for i, (pos, goal, done) in enumerate(zip(state.ugv_pos, state.ugv_goal,
                                                      state.ugv_done, strict=True)) if not done}


def team_value_change(graph: RoadGraph, state: TeamState, rng: np.random.Generator,
                      samples: int = 1000, paths: BatchedPaths | None = None) -> NDArray[np.float64]:
    """``sum_i v_c^i`` over the UGVs that have not arrived (paper Eq. 9), metres."""
    total = np.zeros(graph.n_pbps)
    for vc in robot_value_changes(graph, state, rng, samples, paths).values():
        total += vc
    return total


def iap_scores(graph: RoadGraph, state: TeamState, uav: int, team_vc: NDArray[np.float64],
               uav_speed: float, dist: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """``(K,)`` IAP priority of each PBP for UAV ``uav`` (Eq. 11); 0 for known PBPs.

    ``team_vc``: the team value change of every PBP (metres, :func:`team_value_change`);
    ``uav_speed`` in m/s; ``dist``: the UAV's flight distances (metres) when already computed.
    """
    if dist is None:
        dist = flight_distance(graph, state, uav)
    score = iap_priority(graph, team_vc, uav_speed, dist)
    score[state.status != UNKNOWN] = 0.0
    return score


def iap_priority(graph: RoadGraph, team_vc: NDArray[np.float64], uav_speed: float,
                 dist: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(K,)`` Eq. 11 for every PBP, known or not, from a UAV whose flight distances (metres) to
    them are ``dist``: ``p (1 - p) team_vc / t_uav`` (a new array)."""
    t = dist / uav_speed
    p = graph.pbp_p
    out: NDArray[np.float64] = p * (1.0 - p) * team_vc / np.maximum(t, 1e-6)
    return out


def dap_scores(graph: RoadGraph, state: TeamState,
               team: Sequence[UgvPos | None] = ()) -> NDArray[np.float64]:
    """``(K,)`` DAP priority of each PBP (Eq. 7): inverse summed distance (metres) to the active
    UGVs.  ``team``: the whole team's positions in UGV order, ``None`` in the slot of the state's
    own UGVs (a decoupled tree's UGV among its teammates where the search began,
    :mod:`sap.decoupled`): the distances are then summed in the team's order, as at the team's
    root, so that equal scores stay equal."""
    pxy = graph.xy[graph.n_vertices:]
    active = [p for p, done in zip(state.ugv_pos, state.ugv_done, strict=True) if not done]
    if team:
        active = [q for slot in team for q in ([slot] if slot is not None else active)]
    uxy = np.array([ugv_xy(graph, pos) for pos in active], dtype=np.float64).reshape(-1, 2)
    # (m, K) distances summed over axis 0, UGV after UGV in this order: the sums of a loop that
    # adds one UGV's row at a time, bit for bit (numpy reduces a non-contiguous axis in order)
    dist = np.hypot(pxy[:, 0] - uxy[:, :1], pxy[:, 1] - uxy[:, 1:])
    total: NDArray[np.float64] = dist.sum(axis=0)
    return 1.0 / np.maximum(total, 1e-9)


def untaken_unknown(status: NDArray[np.int8], taken: frozenset[int]) -> NDArray[np.int64]:
    """Indices, ascending, of the unknown PBPs that no other UAV has taken."""
    valid = status == UNKNOWN
    if taken:
        valid[list(taken)] = False
    out: NDArray[np.int64] = np.flatnonzero(valid)
    return out


def top_k(scores: NDArray[np.float64], status: NDArray[np.int8], taken: frozenset[int], k: int,
          tie_break: NDArray[np.float64] | None = None) -> list[int]:
    """Indices of the ``k`` best-scoring unknown PBPs not already taken by another UAV.

    Equal scores (typically all zero once no PBP can change a UGV's plan) are ordered by
    ``tie_break`` ascending (e.g. the UAV's flight distance), then by index.
    """
    cand = untaken_unknown(status, taken)
    if cand.size == 0:
        return []
    tb = tie_break[cand] if tie_break is not None else np.zeros(cand.size)
    sc = scores[cand]
    if k == 1:  # the first of the lexicographic order below, without sorting
        best = sc == sc.max()
        if tie_break is not None and best.sum() > 1:
            best &= tb == tb[best].min()
        return [int(cand[np.argmax(best)])]
    order = np.lexsort((cand, tb, -sc))
    return [int(c) for c in cand[order[:k]]]


def flight_distance(graph: RoadGraph, state: TeamState, uav: int) -> NDArray[np.float64]:
    """``(K,)`` straight-line metres from UAV ``uav`` to every PBP."""
    x, y = state.uav_xy[uav]
    pxy = graph.xy[graph.n_vertices:]
    return np.hypot(pxy[:, 0] - x, pxy[:, 1] - y)
