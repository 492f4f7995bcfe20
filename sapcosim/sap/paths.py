"""Shortest paths on the augmented graph: one world at a time, or many sampled worlds at once.

A blocked PBP cuts its road: both of its half-edges are unusable, so no path passes through it.
:func:`dijkstra` serves one world (a heap Dijkstra over ``RoadGraph.adj``); :class:`BatchedPaths`
serves a batch of ``W`` worlds at once with the compiled kernels of :mod:`sap.kernels`.
Distances are in metres.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping, Sequence
from typing import TypedDict

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra as sp_dijkstra

from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.kernels import (
    core_pbp_distances,
    core_vertex_distances,
    multi_world_connected,
    multi_world_dijkstra,
    multi_world_dijkstra_blocked,
    multi_world_goal_distance,
    multi_world_reach,
)
from sapcosim.sap.status import UgvPos

#: below this many PBPs distances go through the certain core (O(K^2 + n K) per world: the paper's
#: graphs); from it on, per-world Dijkstra over the whole graph (O(E log n): cities), 3-5x faster
#: there.  Both are exact shortest paths; they may differ in the last bits of a sum.
CORE_MAX_PBPS = 64

INF = math.inf


def position_sources(graph: RoadGraph, pos: UgvPos, blocked: NDArray[np.bool_]) -> dict[int, float]:
    """Initial distances (metres) from a UGV position to the vertices it can reach directly."""
    a, b, d = pos
    if b < 0:
        return {a: 0.0}
    n = graph.n_vertices
    out: dict[int, float] = {}
    if not (a >= n and blocked[a - n]) and graph.has_edge(b, a):
        out[a] = d
    if not (b >= n and blocked[b - n]) and graph.has_edge(a, b):
        out[b] = graph.length(a, b) - d
    return out


def dijkstra(graph: RoadGraph, sources: dict[int, float], blocked: NDArray[np.bool_],
             target: int | None = None,
             settled: list[int] | None = None) -> tuple[list[float], list[int]]:
    """Single-world Dijkstra from several sources; ``blocked`` is a ``(K,)`` bool mask.

    Returns ``(dist, prev)`` over augmented vertices; stops early once ``target`` is settled.
    ``settled``: a list the vertices are appended to as they are settled (each once; without a
    target, every vertex of finite distance).
    """
    n = graph.n_vertices
    dist = [INF] * graph.n
    prev = [-1] * graph.n
    heap: list[tuple[float, int]] = []
    for s, d0 in sources.items():
        if d0 < dist[s]:
            dist[s] = d0
            heap.append((d0, s))
    heapq.heapify(heap)
    adj = graph.adj
    mask: list[bool] = blocked.tolist() if isinstance(blocked, np.ndarray) else blocked
    while heap:
        d, x = heapq.heappop(heap)
        if d > dist[x]:
            continue
        if settled is not None:
            settled.append(x)
        if x == target:
            break
        if x >= n and mask[x - n]:
            continue  # a blocked PBP can be reached but not passed
        for y, length in adj[x]:
            nd = d + length
            if nd < dist[y] and not (y >= n and mask[y - n]):
                dist[y] = nd
                prev[y] = x
                heapq.heappush(heap, (nd, y))
    return dist, prev


def explore(graph: RoadGraph, sources: dict[int, float],
            blocked: NDArray[np.bool_]) -> tuple[dict[int, float], dict[int, int], list[int]]:
    """:func:`dijkstra` without a target, kept sparse for searches that reach a small part of a
    large graph (a UGV's region bounded by unknown PBPs): ``(dist, prev, settled)`` with ``dist``
    and ``prev`` only for the vertices reached (``prev`` -1 at the sources) and the vertices in
    the order settled; the same values and order as :func:`dijkstra`."""
    n = graph.n_vertices
    dist: dict[int, float] = {}
    prev: dict[int, int] = {}
    heap: list[tuple[float, int]] = []
    for s, d0 in sources.items():
        if d0 < dist.get(s, INF):
            dist[s] = d0
            prev[s] = -1
            heap.append((d0, s))
    heapq.heapify(heap)
    adj = graph.adj
    mask: list[bool] = blocked.tolist()
    settled: list[int] = []
    while heap:
        d, x = heapq.heappop(heap)
        if d > dist[x]:
            continue
        settled.append(x)
        if x >= n and mask[x - n]:
            continue  # a blocked PBP can be reached but not passed
        for y, length in adj[x]:
            nd = d + length
            if nd < dist.get(y, INF) and not (y >= n and mask[y - n]):
                dist[y] = nd
                prev[y] = x
                heapq.heappush(heap, (nd, y))
    return dist, prev, settled


def path_to(prev: Sequence[int] | Mapping[int, int], sources: dict[int, float],
            target: int) -> list[int]:
    """Vertex sequence from a source of :func:`dijkstra` to ``target`` (empty if unreachable)."""
    path = [target]
    while prev[path[-1]] >= 0:
        path.append(prev[path[-1]])
    return path[::-1] if path[-1] in sources else []


def halfedge_weights(graph: RoadGraph, blocked: NDArray[np.bool_]) -> NDArray[np.float64]:
    """``(W, H)`` half-edge lengths per world, ``inf`` where the half-edge touches a blocked PBP."""
    blocked = np.atleast_2d(blocked)
    w = np.broadcast_to(graph.hlen, (blocked.shape[0], graph.hlen.size)).copy()
    touch = graph.hpbp >= 0
    if touch.any():
        cut = blocked[:, graph.hpbp[touch]]
        sub = w[:, touch]
        sub[cut] = INF
        w[:, touch] = sub
    return w


def _segments(dst: NDArray[np.int64]) -> tuple[NDArray[np.intp], NDArray[np.int64]]:
    """Start offsets and vertices of the runs of equal values in a sorted destination array."""
    if dst.size == 0:
        return np.zeros(0, int), np.zeros(0, int)
    starts = np.flatnonzero(np.r_[True, dst[1:] != dst[:-1]])
    return starts, dst[starts]


#: CSR arcs ``(indptr, neighbour, half-edge)`` of :meth:`BatchedPaths._arcs`
_Arcs = tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]


class _Core(TypedDict):
    """The per-graph tables of :meth:`BatchedPaths._core` (distances in metres)."""

    mat: csr_matrix  # (n, n) the certain half-edges, reversed
    cx: NDArray[np.float64]  # (n, K) h_j + c(x, nearer end of j)
    m: NDArray[np.float64]  # (K, K) arc costs between PBPs through the certain core
    ends: NDArray[np.int64]  # (K, 2) the road ends of each PBP
    h: NDArray[np.float64]  # (K,) half road lengths
    cx_v: NDArray[np.float64]  # cx of the regular vertices


class BatchedPaths:
    """Distances from a position and to fixed targets in many worlds at once.

    The half-edge structure of the graph is prepared once (and, on first use, CSR arc lists and the
    tables of the certain core).  :meth:`to_targets` takes a ``(W, K)`` boolean matrix of blocked
    PBPs and returns ``(T, W, n)`` distances (metres) from every augmented vertex to each target:
    for targets that are regular vertices through the certain core (shortest paths over the
    certain roads, computed once per graph and target, then a K-vertex Dijkstra per world),
    otherwise by :meth:`to_targets_bf` over the whole augmented graph.  :meth:`relax` (used by
    :meth:`to_targets_bf` and :func:`from_position`) runs a compiled Dijkstra per world;
    :meth:`relax_bf` is the vectorised Bellman-Ford it replaced, kept as the reference.  Distances
    to a target run over the reversed half-edges, so one-way roads are followed the right way.
    """

    def __init__(self, graph: RoadGraph) -> None:
        self.graph = graph
        self.starts, self.dst_nodes = _segments(graph.hdst)
        if graph.directed:  # reversed half-edges, sorted by their new destination
            order = np.argsort(graph.hsrc, kind="stable")
            self.rev_perm: NDArray[np.intp] | None = order
            self.rev_src = graph.hdst[order]
            self.rev_starts, self.rev_dst_nodes = _segments(graph.hsrc[order])
        else:
            self.rev_perm = None
            self.rev_src = graph.hsrc
            self.rev_starts, self.rev_dst_nodes = self.starts, self.dst_nodes

    def _arcs(self, reverse: bool) -> _Arcs:
        """CSR arcs ``(indptr, neighbour, half-edge)`` leaving each vertex (entering, reversed)."""
        key = "rev" if reverse else "fwd"
        cache: dict[str, _Arcs] = self.__dict__.setdefault("_arc_cache", {})
        if key not in cache:
            g = self.graph
            frm, to = (g.hdst, g.hsrc) if reverse else (g.hsrc, g.hdst)
            order = np.argsort(frm, kind="stable")
            indptr = np.zeros(g.n + 1, dtype=np.int64)
            np.cumsum(np.bincount(frm, minlength=g.n), out=indptr[1:])
            cache[key] = (indptr, np.ascontiguousarray(to[order], dtype=np.int64),
                          order.astype(np.int64))
        return cache[key]

    def relax(self, dist: NDArray[np.float64], weights: NDArray[np.float64],
              reverse: bool = False) -> NDArray[np.float64]:
        """Solve ``dist[v] = min(dist[v], dist[u] + w(u, v))`` to the fixed point, in place.

        Per world a compiled Dijkstra from the finite entries; identical values to the vectorised
        Bellman-Ford of :meth:`relax_bf`.  With ``reverse`` the half-edges are followed
        backwards (distances *to* the seeds).
        """
        if self.graph.hsrc.size == 0:
            return dist
        indptr, nbr, arc = self._arcs(reverse)
        multi_world_dijkstra(dist, np.ascontiguousarray(weights, dtype=float), indptr, nbr, arc)
        return dist

    def relax_worlds(self, dist: NDArray[np.float64], blocked: NDArray[np.bool_],
                     reverse: bool = False) -> NDArray[np.float64]:
        """:meth:`relax` with the weights of the worlds ``blocked`` (``(W, K)``), i.e. those of
        :func:`halfedge_weights`, read from the graph instead of a ``(W, H)`` array (same values)."""
        g = self.graph
        if g.hsrc.size == 0:
            return dist
        indptr, nbr, arc = self._arcs(reverse)
        hlen: NDArray[np.float64] = np.ascontiguousarray(g.hlen, dtype=float)
        multi_world_dijkstra_blocked(dist, np.ascontiguousarray(blocked, dtype=bool), hlen,
                                     indptr, nbr, arc, self._arc_pbps(reverse), g.n_vertices)
        return dist

    def _arc_pbps(self, reverse: bool) -> NDArray[np.int64]:
        """The PBP each arc of :meth:`_arcs` touches (-1: none)."""
        key = "pbp_rev" if reverse else "pbp_fwd"
        cache: dict[str, NDArray[np.int64]] = self.__dict__.setdefault("_arc_pbp_cache", {})
        if key not in cache:
            cache[key] = np.ascontiguousarray(self.graph.hpbp[self._arcs(reverse)[2]],
                                              dtype=np.int64)
        return cache[key]

    def relax_bf(self, dist: NDArray[np.float64], weights: NDArray[np.float64],
                 reverse: bool = False) -> NDArray[np.float64]:
        """:meth:`relax` by vectorised Bellman-Ford iterations (the reference), in place."""
        g = self.graph
        if g.hsrc.size == 0:
            return dist
        if reverse:
            src, starts, cols = self.rev_src, self.rev_starts, self.rev_dst_nodes
            if self.rev_perm is not None:
                weights = weights[:, self.rev_perm]
        else:
            src, starts, cols = g.hsrc, self.starts, self.dst_nodes
        for _ in range(g.n + 1):
            cand = dist[:, src] + weights
            best = np.minimum.reduceat(cand, starts, axis=1)
            cur = dist[:, cols]
            improved = best < cur
            if not improved.any():
                break
            dist[:, cols] = np.where(improved, best, cur)
        return dist

    def reach_targets(self, blocked: NDArray[np.bool_], targets: list[int],
                      need: list[int] | None = None) -> NDArray[np.bool_]:
        """``(T, W, n)``: whether each vertex can reach each target in each world (exactly where
        :meth:`to_targets` is finite), at a fraction of its cost.  With ``need``, only those
        vertices are sure to be right (the search of a world stops once they are reached)."""
        blocked = np.atleast_2d(np.asarray(blocked, dtype=bool))
        g = self.graph
        n_w = blocked.shape[0]
        out = np.zeros((len(targets), n_w, g.n), dtype=bool)
        for i, t in enumerate(targets):
            out[i, :, t] = True
        if g.hsrc.size == 0:
            return out
        indptr, nbr, arc = self._arcs(True)
        arc_pbp = np.ascontiguousarray(g.hpbp[arc])  # the PBP each arc touches (-1: none)
        wanted = np.asarray(need if need is not None else [], dtype=np.int64)
        for i in range(len(targets)):
            multi_world_reach(out[i], blocked, indptr, nbr, arc_pbp, wanted)
        return out

    def position_reaches(self, blocked: NDArray[np.bool_], pos: UgvPos,
                         target: int) -> NDArray[np.bool_]:
        """``(W,)`` whether a UGV at ``pos`` can reach ``target`` in each world: exactly
        :func:`reachable_from_position` on :meth:`reach_targets` (where the distance is finite),
        by a walk from both ends at once that stops as soon as they meet or either runs out."""
        blocked = np.ascontiguousarray(np.atleast_2d(blocked), dtype=bool)
        g = self.graph
        a, b, _ = pos
        ways = [(a, True)] if b < 0 else [(a, g.has_edge(b, a)), (b, g.has_edge(a, b))]
        sources = [v for v, ok in ways if ok]
        if g.hsrc.size == 0 or not sources:
            return np.full(blocked.shape[0], target in sources)
        f_indptr, f_nbr, _ = self._arcs(False)
        r_indptr, r_nbr, _ = self._arcs(True)
        out: NDArray[np.bool_] = multi_world_connected(
            blocked, f_indptr, f_nbr, self._arc_pbps(False), r_indptr, r_nbr,
            self._arc_pbps(True), np.asarray(sources, dtype=np.int64), target, g.n_vertices)
        return out

    def position_to_target(self, blocked: NDArray[np.bool_], pos: UgvPos, target: int,
                           lower: NDArray[np.float64],
                           lower_row: NDArray[np.intp] | None = None) -> NDArray[np.float64]:
        """``(W,)`` metres from UGV position ``pos`` to ``target`` in each world: the value of
        :func:`distance_from_position` on :meth:`to_targets_bf`'s distances (the same sums), by
        an A* search per world that stops at the position.

        ``lower`` ``(n,)``: a lower bound of the distance from ``pos`` to every vertex in all the
        worlds (e.g. :func:`from_position` in a world where only the PBPs blocked in all of them are
        blocked); or ``(R, n)`` with ``lower_row`` ``(W,)``: world ``w``'s bound is row
        ``lower_row[w]`` (e.g. :func:`from_position` in a world that blocks a subset of its PBPs).
        The tighter the bound, the fewer vertices a search visits.
        """
        blocked = np.ascontiguousarray(np.atleast_2d(blocked), dtype=bool)
        g = self.graph
        if g.hsrc.size == 0:
            return np.full(blocked.shape[0], 0.0 if pos[0] == target and pos[1] < 0 else INF)
        indptr, nbr, arc = self._arcs(True)
        arc_pbp = np.ascontiguousarray(g.hpbp[arc])
        a, b, d = pos
        if b < 0:
            ends, offsets = [a], [0.0]
        else:
            length = g.length(a, b)
            ends = [a, b]
            offsets = [d if g.has_edge(b, a) else INF, (length - d) if g.has_edge(a, b) else INF]
        low = np.ascontiguousarray(np.atleast_2d(lower), dtype=float)
        rows = (np.zeros(blocked.shape[0], dtype=np.int64) if lower_row is None
                else np.ascontiguousarray(lower_row, dtype=np.int64))
        out: NDArray[np.float64] = multi_world_goal_distance(
            blocked, np.ascontiguousarray(g.hlen, dtype=float), indptr, nbr, arc, arc_pbp, target,
            low, rows, np.asarray(ends, dtype=np.int64), np.asarray(offsets, dtype=float),
            g.n_vertices)
        return out

    def to_targets(self, blocked: NDArray[np.bool_], targets: list[int]) -> NDArray[np.float64]:
        """``(T, W, n)`` metres from every augmented vertex to each target in each world."""
        blocked = np.atleast_2d(np.asarray(blocked, dtype=bool))
        if self.graph.n_pbps < CORE_MAX_PBPS and all(t < self.graph.n_vertices for t in targets):
            return np.stack([self._core_to_target(blocked, t) for t in targets])
        return self.to_targets_bf(blocked, targets)

    # -- distances through the certain core ----------------------------------------------------
    #
    # Worlds differ only in which PBP roads are open.  With c(x, y) the distance over certain roads
    # alone (computed once per graph), the distance from x to a target t in world w is
    #     min( c(x, t),  min over open PBPs j of  h_j + c(x, end of j) + D_w(j) ),
    # where D_w(j), the distance from PBP j's node to t, solves a K-vertex shortest-path problem
    # with arc costs M[k, j] = h_k + c(end of k, end of j) + h_j.  That is exactly what the
    # Bellman-Ford over the whole augmented graph computes, at O(W K^2 + W n K) per target.

    def _core(self) -> _Core:
        if getattr(self, "_core_cache", None) is None:
            g = self.graph
            cert = g.hpbp < 0
            # reversed certain half-edges: Dijkstra from y on them gives c(x, y) for all x
            mat = csr_matrix((g.hlen[cert], (g.hdst[cert], g.hsrc[cert])), shape=(g.n, g.n))
            ends = np.asarray(g.pbp_ends, dtype=np.int64).reshape(-1, 2)
            to_end = (sp_dijkstra(mat, directed=True, indices=ends.ravel()).reshape(
                g.n_pbps, 2, g.n) if g.n_pbps else np.zeros((0, 2, g.n)))
            h = np.asarray(g.pbp_half, dtype=float)
            # cx[x, j] = h_j + min over the ends j is entered from of c(x, end);
            # M[k, j] = h_k + min over both ends of k (it may be left either way) of cx
            entry = to_end.min(axis=1)  # a one-way road's PBP is entered from u only
            if g.pbp_oneway.any():
                entry[g.pbp_oneway] = to_end[g.pbp_oneway, 0]
            cx = (h[:, None] + entry).T  # (n, K)
            m = h[:, None] + np.minimum(cx[ends[:, 0]], cx[ends[:, 1]]) if g.n_pbps else \
                np.zeros((0, 0))
            self._core_cache: _Core = {"mat": mat, "cx": cx, "m": np.ascontiguousarray(m),
                                       "ends": ends, "h": h,
                                       "cx_v": np.ascontiguousarray(cx[:g.n_vertices])}
            self._core_t: dict[int, NDArray[np.float64]] = {}
            self._sp = sp_dijkstra
        return self._core_cache

    def _core_to_target(self, blocked: NDArray[np.bool_], target: int) -> NDArray[np.float64]:
        core = self._core()
        g = self.graph
        nv, k = g.n_vertices, g.n_pbps
        to_t = self._core_t.get(target)
        if to_t is None:
            to_t = self._sp(core["mat"], directed=True, indices=[target])[0]
            self._core_t[target] = to_t
        n_w = blocked.shape[0]
        out = np.empty((n_w, g.n))
        out[:, :nv] = to_t[:nv]
        if k == 0:
            return out
        ends, h, m = core["ends"], core["h"], core["m"]
        base = h + np.minimum(to_t[ends[:, 0]], to_t[ends[:, 1]])
        d = core_pbp_distances(np.ascontiguousarray(~blocked), base, m)
        core_vertex_distances(to_t[:nv], core["cx_v"], d, out)
        out[:, nv:] = d
        return out

    def to_targets_bf(self, blocked: NDArray[np.bool_], targets: list[int]) -> NDArray[np.float64]:
        """:meth:`to_targets` by :meth:`relax` over the whole augmented graph (the reference, and
        the way for targets that are PBPs)."""
        blocked = np.atleast_2d(np.asarray(blocked, dtype=bool))
        n_w = blocked.shape[0]
        dist = np.full((len(targets), n_w, self.graph.n), INF)
        for i, t in enumerate(targets):  # (each world's distances are its own: one target at a time)
            dist[i, :, t] = 0.0
            self.relax_worlds(dist[i], blocked, reverse=True)
        return dist


def from_position(paths: BatchedPaths, blocked: NDArray[np.bool_], pos: UgvPos) -> NDArray[np.float64]:
    """``(W, n)`` metres from a UGV position to every augmented vertex in each world."""
    graph = paths.graph
    blocked = np.atleast_2d(np.asarray(blocked, dtype=bool))
    dist = np.full((blocked.shape[0], graph.n), INF)
    a, b, d = pos
    n = graph.n_vertices
    if b < 0:
        dist[:, a] = 0.0
    else:
        ok_a = ~blocked[:, a - n] if a >= n else np.ones(blocked.shape[0], dtype=bool)
        ok_b = ~blocked[:, b - n] if b >= n else np.ones(blocked.shape[0], dtype=bool)
        ok_a &= graph.has_edge(b, a)
        ok_b &= graph.has_edge(a, b)
        dist[ok_a, a] = d
        dist[ok_b, b] = graph.length(a, b) - d
    return paths.relax_worlds(dist, blocked)


def reachable_from_position(graph: RoadGraph, reach: NDArray[np.bool_],
                            pos: UgvPos) -> NDArray[np.bool_]:
    """Whether a UGV at ``pos`` can reach the goal, given whether its edge ends can (``reach``,
    vertex axis last): where :func:`distance_from_position` is finite."""
    a, b, _ = pos
    if b < 0:
        return reach[..., a]
    out = reach[..., a] & graph.has_edge(b, a)
    return out | (reach[..., b] & graph.has_edge(a, b))


def distance_from_position(graph: RoadGraph, dist_to_goal: NDArray[np.float64],
                           pos: UgvPos) -> NDArray[np.float64]:
    """Distance (metres) from a UGV position given distances-to-goal of its edge ends.

    ``dist_to_goal`` has the vertex axis last (any leading world axes); a blocked PBP end has
    distance ``inf`` in the worlds that block it, so only the way back remains there.
    """
    a, b, d = pos
    if b < 0:
        return dist_to_goal[..., a]
    length = graph.length(a, b)
    back = d + dist_to_goal[..., a] if graph.has_edge(b, a) else np.full_like(dist_to_goal[..., a], INF)
    ahead = (length - d) + dist_to_goal[..., b] if graph.has_edge(a, b) else np.full_like(back, INF)
    return np.minimum(back, ahead)
