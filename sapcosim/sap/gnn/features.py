"""Shortest-path input features for the value-change GNN (an extension of the paper's inputs).

The paper feeds the GATv2 only ``[is_start, is_goal]`` per vertex and ``[length, p]`` per road, so
the network must discover through message passing alone which roads lie on or near the robot's
routes; with L layers it sees at most L hops, less than the diameter of the larger graphs.  These
features hand it that geometry directly, from a few Dijkstra runs per robot (one per road of the
two shortest routes for the drops):

- per vertex: distance from the start and to the goal in the *optimistic* graph (every road not
  known blocked) and in the *pessimistic* graph (only roads known open or certain);
- per road: its optimistic *slack* (how much longer than the optimistic shortest route the best
  route through it is), its pessimistic *gain* (how much it would shorten the pessimistic route
  were it open), its optimistic *drop* (how much longer the optimistic route gets without it),
  and slack and drop once more in a risk-weighted graph where an unknown road weighs
  ``length / (1 - p)``.

With a cost cap ``penalty`` (the Monte Carlo estimator's: it charges ``min(cost, penalty)``, so a
detour past the cap is worth only the part below it; the ``"cities"`` inputs) more: per vertex the
*room* ``penalty - D`` below the cap (the same on every vertex); per road the room
``penalty - (optimistic route through the road)``, and two features of the *detours*, the
optimistic routes once one uncertain road of the optimistic route is blocked (one pair of Dijkstra
runs each): the road's smallest slack on any detour, and its largest room below the cap on one.
On a city most roads are worth nothing to a UGV: the ones that are lie on its route, on a detour,
and below the cap.

With ``cuts`` (the ``"cities2"`` inputs) two flags more per road, for the uncapped estimator,
which values a road only over the worlds in which the UGV reaches its goal with the road blocked
too: the *route cut* (the road is on every optimistic route: removing it cuts the start from the
goal, so it is worth exactly 0 uncapped) and the *detour cut* (the road is on a detour, and on
every detour it is on it is a bridge of the graph left, so in the worlds that send the UGV over it
blocking it too leaves no way: it is worth little or nothing).

With ``samples`` (the ``"cities3"`` inputs) three columns more per road, from ``samples`` worlds
drawn from the belief (every unknown road blocked with its ``p``, independently, from a generator
seeded by the start, the goal and the graph's size, so the same belief always gets the same
worlds): the road's *route share*, the fraction of the worlds in which the UGV can reach its goal
whose shortest route the road is on (open, and no longer than that route through it), its
*sampled slack*, the mean over those worlds of how much longer the best route through the road is
(capped; a world that blocks the road counts the cap), and its *least sampled slack*, the smallest
of them (how close the road comes to a route in any world).  The Monte Carlo estimator values a road
only in worlds whose shortest route it is on; on a city most roads are on none, and neither the
optimistic nor the pessimistic graph tells which.  (The worlds block the roads of a hazard group
independently: the inputs see roads, not groups.)

All are in units of the optimistic start-goal distance ``D`` and capped at :data:`CAP` (also the
value of an unreachable vertex).  Two-way roads are taken in both directions, as the GNN does, and
each road feature is the minimum over its two orientations, so swapping a two-way road's direction
changes nothing.  A one-way road (``oneway``, drivable only from ``edge_index[0]`` to
``edge_index[1]``, as on city networks) is taken in that direction alone: distances from the start
are then forward and distances to the goal backward; on a graph without one-way roads the features
are exactly those of the undirected computation.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.kernels import (
    road_bridges,
    road_dijkstra,
    road_dijkstra_worlds,
    road_removal_distances,
)

#: Cap of every distance feature, in units of the optimistic start-goal distance.
CAP = 4.0
NODE_EXTRA = 4
EDGE_EXTRA = 5
#: the extra vertex and road columns with a cost cap (the room below it, the detours)
CAP_NODE_EXTRA = 1
CAP_EDGE_EXTRA = 3
#: the extra road columns with ``cuts`` (route cut, detour cut)
CUT_EDGE_EXTRA = 2
#: the extra road columns with ``samples`` (route share, sampled slack, least sampled slack)
SAMPLED_EDGE_EXTRA = 3
#: the worlds the ``"cities3"`` (and ``"cities4"``) inputs draw per robot
ROUTE_SAMPLES = 128


def _dist(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
          keep: NDArray[np.bool_], sources: list[int],
          oneway: NDArray[np.bool_] | None = None) -> NDArray[np.float64]:
    """Shortest distances (same units as ``w``) over roads ``keep``: row 0 from ``sources[0]``,
    row 1 (if any) *to* ``sources[1]``.

    Without one-way roads (``oneway`` None or all False) both rows are undirected distances from
    their source; a one-way road is driven from ``u`` to ``v`` only.  Zero lengths count as 1e-9.
    """
    wk = np.maximum(w, 1e-9)
    if oneway is None or not oneway[keep].any():
        two_way = np.ones(u.size, dtype=bool)
        return np.stack([road_dijkstra(n, u, v, wk, keep, two_way, s, False) for s in sources])
    two_way = ~oneway
    rows = [road_dijkstra(n, u, v, wk, keep, two_way, sources[0], False)]
    if len(sources) > 1:  # to the second source
        rows.append(road_dijkstra(n, u, v, wk, keep, two_way, sources[1], True))
    return np.stack(rows)


def _via(ds: NDArray[np.float64], dg: NDArray[np.float64], u: NDArray[np.int64],
         v: NDArray[np.int64], w: NDArray[np.float64],
         oneway: NDArray[np.bool_] | None) -> NDArray[np.float64]:
    """``(..., E)`` the shortest start-goal route through each road (``ds`` from the start, ``dg``
    to the goal, vertices on the last axis, any leading world axes); a one-way road only from
    ``u`` to ``v``."""
    fwd = ds[..., u] + w + dg[..., v]
    if oneway is None:
        return np.minimum(fwd, ds[..., v] + w + dg[..., u])
    return np.where(oneway, fwd, np.minimum(fwd, ds[..., v] + w + dg[..., u]))


def _removal_deltas(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
                    keep: NDArray[np.bool_], start: int, goal: int, ds: NDArray[np.float64],
                    dg: NDArray[np.float64], cap: float,
                    oneway: NDArray[np.bool_] | None = None,
                    cut: NDArray[np.bool_] | None = None) -> NDArray[np.float64]:
    """``(E,)`` how much longer the shortest start-goal route over ``keep`` gets without each road.

    Only roads on that route (``ds[u] + w + dg[v] == d``, or the other way round on a two-way
    road) can change it; each of those is removed in turn (one Dijkstra each).  Unreachable counts
    ``cap``, and is flagged in ``cut`` (``(E,)``, set in place) where given.
    """
    out = np.zeros(u.size)
    d = ds[goal]
    if not np.isfinite(d):
        return out
    tight = np.isclose(ds[u] + w + dg[v], d)
    back = np.isclose(ds[v] + w + dg[u], d)
    tight = keep & (tight | (back if oneway is None else back & ~oneway))
    roads = np.flatnonzero(tight).astype(np.int64)
    if roads.size:  # one search per road on the route, each without that road
        wk = np.maximum(w, 1e-9)
        two_way = np.ones(u.size, dtype=bool) if oneway is None or not oneway[keep].any() \
            else ~oneway
        alt = road_removal_distances(n, u, v, wk, keep, two_way, start, goal, roads)
        out[roads] = np.minimum(alt, cap) - d
        if cut is not None:
            cut[roads[~np.isfinite(alt)]] = True
    return np.maximum(out, 0.0)


def path_features(n: int, edge_index: NDArray[np.int64], length: NDArray[np.float64],
                  p: NDArray[np.float64], start: int, goal: int,
                  oneway: NDArray[np.bool_] | None = None, penalty: float | None = None,
                  cuts: bool = False,
                  samples: int = 0) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """``(n, 4)`` vertex and ``(E, 5)`` road features for one robot (see the module docstring).

    ``edge_index`` ``(2, E)`` lists each road once; ``length`` in any unit (it cancels out); ``p``
    the belief's blocking probability (0 known open or certain, 1 known blocked); ``oneway``
    ``(E,)``: roads drivable only from ``edge_index[0]`` to ``edge_index[1]`` (None: none).
    ``penalty``: the cost cap in the unit of ``length``; with it ``(n, 5)`` and ``(E, 8)``: the
    room below the cap, then the detours' slack and room; with ``cuts`` too ``(E, 10)``: the
    route cut and the detour cut flags (1 or 0); with ``samples`` > 0 too ``(E, 13)``: the route
    share, the sampled slack and the least sampled slack over that many sampled worlds.
    """
    u, v = edge_index[0], edge_index[1]
    if oneway is not None and not oneway.any():
        oneway = None
    opt = _dist(n, u, v, length, p < 1.0, [start, goal], oneway)
    pes = _dist(n, u, v, length, p <= 0.0, [start, goal], oneway)
    big = float(length.sum()) + 1.0
    reachable = bool(np.isfinite(opt[0, goal]))
    d_opt = float(opt[0, goal]) if reachable else big
    scale = max(d_opt, float(length.min()) if length.size else 1.0, 1e-9)
    cap = CAP * scale
    opt = np.minimum(opt, cap)
    pes = np.minimum(pes, cap)
    node = np.stack([opt[0], opt[1], pes[0], pes[1]], axis=1) / scale
    via_opt = _via(opt[0], opt[1], u, v, length, oneway)
    slack = np.clip((via_opt - opt[0, goal]) / scale, 0.0, CAP)
    via_pes = _via(pes[0], pes[1], u, v, length, oneway)
    gain = np.clip((pes[0, goal] - np.minimum(via_pes, cap)) / scale, 0.0, CAP)
    # removing each road from the optimistic route, and from the risk-weighted route (an unknown
    # road weighs length / (1 - p))
    route_cut = np.zeros(u.size, dtype=bool)
    drop_opt = np.minimum(_removal_deltas(n, u, v, length, p < 1.0, start, goal, opt[0], opt[1],
                                          cap, oneway, route_cut) / scale, CAP)
    w_exp = length / np.maximum(1.0 - p, 1e-3)
    exp = np.minimum(_dist(n, u, v, w_exp, p < 1.0, [start, goal], oneway), cap)
    via_exp = _via(exp[0], exp[1], u, v, w_exp, oneway)
    slack_exp = np.clip((via_exp - exp[0, goal]) / scale, 0.0, CAP)
    drop_exp = np.minimum(_removal_deltas(n, u, v, w_exp, p < 1.0, start, goal, exp[0], exp[1],
                                          cap, oneway) / scale, CAP)
    edge = np.stack([slack, gain, drop_opt, slack_exp, drop_exp], axis=1)
    if penalty is not None:
        room = np.full((n, 1), _room(penalty, opt[0, goal], scale))
        node = np.concatenate([node, room], axis=1)
        detour_cut = np.zeros(u.size, dtype=bool) if cuts else None
        detour_slack, detour_room = _detours(n, u, v, length, p, start, goal, via_opt,
                                             d_opt if reachable else np.inf, scale, penalty,
                                             oneway, detour_cut)
        edge = np.concatenate([edge, _room(penalty, via_opt, scale)[:, None],
                               detour_slack[:, None], detour_room[:, None]], axis=1)
        if detour_cut is not None:
            edge = np.concatenate([edge, route_cut[:, None], detour_cut[:, None]], axis=1)
    if samples > 0:
        edge = np.concatenate([edge, sampled_routes(n, u, v, length, p, start, goal, scale,
                                                    samples, oneway)], axis=1)
    return node.astype(np.float32), edge.astype(np.float32)


def sampled_routes(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
                   p: NDArray[np.float64], start: int, goal: int, scale: float, samples: int,
                   oneway: NDArray[np.bool_] | None = None) -> NDArray[np.float64]:
    """``(E, 3)`` each road's route share, sampled slack and least sampled slack over ``samples``
    sampled worlds (see the module docstring; the slacks in units of ``scale``, capped at
    :data:`CAP`).

    A world in which the goal cannot be reached is left out; where none can, the share is 0 and
    the slacks :data:`CAP`.  The worlds come from a generator seeded by ``(start, goal, n, E)``.
    """
    rng = np.random.default_rng([start, goal, n, u.size])
    uncertain = (p > 0.0) & (p < 1.0)
    keep = (p <= 0.0) | (uncertain & (rng.random((samples, u.size)) >= p))
    wk = np.maximum(w, 1e-9)
    two_way = np.ones(u.size, dtype=bool) if oneway is None else ~oneway
    ds = road_dijkstra_worlds(n, u, v, wk, keep, two_way, start, False)
    dg = road_dijkstra_worlds(n, u, v, wk, keep, two_way, goal, oneway is not None)
    best = ds[:, goal]
    ok = np.isfinite(best)
    if not ok.any():
        return np.stack([np.zeros(u.size), np.full(u.size, CAP), np.full(u.size, CAP)], axis=1)
    ds, dg, keep, best = ds[ok], dg[ok], keep[ok], best[ok, None]
    via = np.where(keep, _via(ds, dg, u, v, wk, oneway), np.inf)
    share = (via <= best * (1.0 + 1e-9)).mean(axis=0)
    rel = np.minimum((via - best) / scale, CAP)
    return np.stack([share, rel.mean(axis=0), rel.min(axis=0)], axis=1)


def _room(penalty: float, cost: NDArray[np.float64] | float, scale: float) -> NDArray[np.float64]:
    """The room ``(penalty - cost) / scale`` below the cost cap, within ``[0, CAP]``: ``CAP`` for a
    finite cost under no cap (``penalty = inf``, the uncapped estimator), 0 for an infinite cost."""
    c = np.asarray(cost, dtype=float)
    with np.errstate(invalid="ignore"):
        room = np.clip((penalty - c) / scale, 0.0, CAP)
    out: NDArray[np.float64] = np.where(np.isfinite(c), room, 0.0)
    return out


def _detours(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
             p: NDArray[np.float64], start: int, goal: int, via: NDArray[np.float64], d: float,
             scale: float, penalty: float, oneway: NDArray[np.bool_] | None,
             cut: NDArray[np.bool_] | None = None
             ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(E,)`` each road's smallest slack on a detour and its largest room below ``penalty`` there.

    A detour is the optimistic route once one uncertain road of the optimistic route (``via`` the
    route through each road, ``d`` its length) is blocked; slack and room are in units of
    ``scale`` and within ``[0, CAP]``; a road on no detour has slack ``CAP`` and room 0, and so
    has the blocked road on its own detour.  ``cut`` (``(E,)``, set in place where given): the
    roads off the optimistic route that are on a detour and, on every detour they are on, a
    bridge of the graph left (:func:`sap.kernels.road_bridges`, directions ignored).
    """
    slack = np.full(u.size, CAP)
    room = np.zeros(u.size)
    keep = p < 1.0
    if not np.isfinite(d):
        return slack, room
    on_route = keep & np.isclose(via, d)
    bridged = np.zeros(u.size, dtype=bool)
    spanned = np.zeros(u.size, dtype=bool)
    for r in np.flatnonzero(keep & (p > 0.0) & on_route):
        keep_r = keep.copy()
        keep_r[r] = False
        dist = _dist(n, u, v, w, keep_r, [start, goal], oneway)
        d_r = dist[0, goal]
        if not np.isfinite(d_r):
            continue
        via_r = _via(dist[0], dist[1], u, v, w, oneway)
        via_r[r] = np.inf
        slack = np.minimum(slack, np.clip((via_r - d_r) / scale, 0.0, CAP))
        room = np.maximum(room, _room(penalty, via_r, scale))
        if cut is not None:
            on_detour = keep_r & np.isclose(via_r, d_r) & ~on_route
            bridge = road_bridges(n, u, v, keep_r, start)
            bridged |= on_detour & bridge
            spanned |= on_detour & ~bridge
    if cut is not None:
        cut |= bridged & ~spanned
    return slack, room
