"""Compiled inner loops (numba) of the batched shortest paths.

These kernels compute exactly what the vectorised numpy code they replace computed (same sums in
the same order; minima are exact), so plans do not change, only their cost in time.
"""

from __future__ import annotations

import heapq

import numpy as np
from numba import njit
from numpy.typing import NDArray

from sapcosim.sap.status import BLOCKED, OPEN

INF = np.inf


@njit(cache=True, nogil=True)
def core_pbp_distances(open_: NDArray[np.bool_], base: NDArray[np.float64],
                       m: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(W, K)`` metres from each PBP to the target in each world, through open PBPs only.

    Per world, Dijkstra on the dense K-vertex graph of the certain core: ``d[j]`` starts at
    ``base[j]`` (straight over certain roads) and ``d[k] = min(d[k], m[k, j] + d[j])`` for open
    ``k, j``; blocked PBPs stay at ``inf``.  Arc costs are non-negative, so this is the fixed point
    that the Bellman-Ford iteration reaches, value for value.
    """
    n_w, k = open_.shape
    out = np.full((n_w, k), INF)
    done = np.zeros(k, dtype=np.bool_)
    for w in range(n_w):
        d = out[w]
        for j in range(k):
            done[j] = not open_[w, j]
            if open_[w, j]:
                d[j] = base[j]
        while True:
            best = INF
            jb = -1
            for j in range(k):
                if not done[j] and d[j] < best:
                    best = d[j]
                    jb = j
            if jb < 0:
                break
            done[jb] = True
            for q in range(k):
                if not done[q]:
                    c = m[q, jb] + best
                    if c < d[q]:
                        d[q] = c
    return out


@njit(cache=True, nogil=True)
def core_vertex_distances(to_t: NDArray[np.float64], cx: NDArray[np.float64],
                          d: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    """Fill ``out[w, x] = min(to_t[x], min_j cx[x, j] + d[w, j])`` for the ``nv`` road vertices."""
    n_w, k = d.shape
    nv = cx.shape[0]
    for w in range(n_w):
        for x in range(nv):
            best = to_t[x]
            for j in range(k):
                c = cx[x, j] + d[w, j]
                if c < best:
                    best = c
            out[w, x] = best


@njit(cache=True)
def _block_sum(a: NDArray[np.float64], lo: int, n: int) -> float:
    """Sum of ``a[lo:lo+n]``, ``n <= 128``, as numpy adds it (eight accumulators)."""
    res: float
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    stop = n - n % 8
    while i < stop:
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True)
def _pairwise_sum(a: NDArray[np.float64], lo: int, n: int) -> float:
    """``a[lo:lo+n].sum()`` in numpy's pairwise order: halves (rounded down to a multiple of 8)
    summed separately down to blocks of at most 128.  Iterative (a recursive cached numba
    function crashes when loaded from the cache)."""
    if n <= 128:
        return _block_sum(a, lo, n)
    t_lo = np.empty(128, dtype=np.int64)
    t_n = np.empty(128, dtype=np.int64)
    t_join = np.empty(128, dtype=np.bool_)
    vals = np.empty(128)
    top = 0
    nv = 0
    t_lo[0], t_n[0], t_join[0] = lo, n, False
    top = 1
    while top > 0:
        top -= 1
        c_lo, c_n, join = t_lo[top], t_n[top], t_join[top]
        if join:
            right = vals[nv - 1]
            left = vals[nv - 2]
            nv -= 2
            vals[nv] = left + right
            nv += 1
        elif c_n <= 128:
            vals[nv] = _block_sum(a, c_lo, c_n)
            nv += 1
        else:
            n2 = c_n // 2
            n2 -= n2 % 8
            t_lo[top], t_n[top], t_join[top] = c_lo, c_n, True
            t_lo[top + 1], t_n[top + 1], t_join[top + 1] = c_lo + n2, c_n - n2, False
            t_lo[top + 2], t_n[top + 2], t_join[top + 2] = c_lo, n2, False
            top += 3
    total: float = vals[0]
    return total


@njit(cache=True)
def numpy_mean(a: NDArray[np.float64]) -> float:
    """``float(np.mean(a))`` of a 1-D float64 array, bit for bit."""
    n: int = a.shape[0]
    if n == 0:
        return np.nan
    return _pairwise_sum(a, 0, n) / n


@njit(cache=True)
def split_rows(blocked: NDArray[np.bool_], rows: NDArray[np.intp],
               k: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The particles ``rows`` in which PBP ``k`` is open and those in which it is blocked (each in
    the order of ``rows``): ``rows[~blocked[rows, k]]`` and ``rows[blocked[rows, k]]``."""
    n_r = rows.shape[0]
    is_blocked = np.empty(n_r, dtype=np.bool_)
    n_b = 0
    for r in range(n_r):
        b = blocked[rows[r], k]
        is_blocked[r] = b
        n_b += b
    opened = np.empty(n_r - n_b, dtype=rows.dtype)
    closed = np.empty(n_b, dtype=rows.dtype)
    i = j = 0
    for r in range(n_r):
        if is_blocked[r]:
            closed[j] = rows[r]
            j += 1
        else:
            opened[i] = rows[r]
            i += 1
    return opened, closed


@njit(cache=True)
def threshold_worlds(draws: NDArray[np.float64], group_p: NDArray[np.float64],
                     group: NDArray[np.int64], status: NDArray[np.int8]) -> NDArray[np.bool_]:
    """``(W, K)`` worlds from uniform ``draws`` ``(W, G)``, one per hazard group: PBP ``k`` is
    blocked where ``status[k]`` is BLOCKED, open where it is OPEN, and
    otherwise where ``draws[w, group[k]] < group_p[group[k]]`` (the value of numpy's compare,
    gather and assignments, without their intermediate arrays)."""
    n_w = draws.shape[0]
    n_k = group.shape[0]
    out = np.empty((n_w, n_k), dtype=np.bool_)
    for w in range(n_w):
        for k in range(n_k):
            s = status[k]
            if s == BLOCKED:
                out[w, k] = True
            elif s == OPEN:
                out[w, k] = False
            else:
                g = group[k]
                out[w, k] = draws[w, g] < group_p[g]
    return out


@njit(cache=True)
def prior_means(dist: NDArray[np.float64], rows: NDArray[np.intp], targets: NDArray[np.int64],
                scout_pbp: NDArray[np.int64], scout_via: NDArray[np.int64],
                scout_back: NDArray[np.float64], blocked: NDArray[np.bool_],
                penalty: float) -> NDArray[np.float64]:
    """Mean cost-to-go (metres) after each UGV action over the particles ``rows``.

    Action ``a`` ends at ``targets[a]``; where ``scout_pbp[a] >= 0`` it inspects that PBP, and a
    particle that blocks it costs ``scout_back[a] + dist[w, scout_via[a]]`` instead (the way back).
    Infinite costs count ``penalty``.  Each mean equals numpy's ``mean`` of the same values.
    """
    n_a = targets.shape[0]
    n_r = rows.shape[0]
    out = np.empty(n_a)
    buf = np.empty((n_a, n_r))
    for r in range(n_r):  # a particle's row of distances at a time: all actions read it
        w = rows[r]
        for a in range(n_a):
            p = scout_pbp[a]
            v = scout_back[a] + dist[w, scout_via[a]] if p >= 0 and blocked[w, p] else \
                dist[w, targets[a]]
            if not np.isfinite(v):
                v = penalty
            buf[a, r] = v
    for a in range(n_a):
        out[a] = _pairwise_sum(buf[a], 0, n_r) / n_r
    return out


@njit(cache=True)
def _heap_push(keys: NDArray[np.float64], vals: NDArray[np.int64], size: int, key: float,
               val: int) -> int:
    """Push ``(key, val)`` on the binary min-heap held in ``keys[:size]``, ``vals[:size]``; returns
    the new size."""
    i = size
    keys[i] = key
    vals[i] = val
    while i > 0:
        parent = (i - 1) // 2
        if keys[parent] <= keys[i]:
            break
        keys[i], keys[parent] = keys[parent], keys[i]
        vals[i], vals[parent] = vals[parent], vals[i]
        i = parent
    return size + 1


@njit(cache=True)
def _heap_pop(keys: NDArray[np.float64], vals: NDArray[np.int64], size: int) -> int:
    """Remove the root (read it before calling); returns the new size."""
    size -= 1
    keys[0] = keys[size]
    vals[0] = vals[size]
    i = 0
    while True:
        left = 2 * i + 1
        if left >= size:
            break
        child = left
        if left + 1 < size and keys[left + 1] < keys[left]:
            child = left + 1
        if keys[i] <= keys[child]:
            break
        keys[i], keys[child] = keys[child], keys[i]
        vals[i], vals[child] = vals[child], vals[i]
        i = child
    return size


@njit(cache=True)
def multi_world_dijkstra(dist: NDArray[np.float64], weights: NDArray[np.float64],
                         indptr: NDArray[np.int64], nbr: NDArray[np.int64],
                         arc: NDArray[np.int64]) -> None:
    """In place, per row (world): ``dist[v] = min over walks of dist[u] + weights along it``.

    ``dist`` (W, n) holds the seeds (finite entries); the arcs leaving vertex ``x`` are
    ``indptr[x]:indptr[x+1]``, going to ``nbr[j]`` with weight column ``arc[j]`` of ``weights``
    (W, H), ``inf`` = no arc.  Weights are non-negative, so this is the fixed point of the
    Bellman-Ford relaxation, value for value (the same sums, added from the seed outwards).
    """
    n_w, n = dist.shape
    cap = n + arc.shape[0] + 1
    keys = np.empty(cap)
    vals = np.empty(cap, dtype=np.int64)
    for w in range(n_w):
        d = dist[w]
        wt = weights[w]
        size = 0
        for x in range(n):
            if d[x] < INF:
                size = _heap_push(keys, vals, size, d[x], x)
        while size > 0:
            dx = keys[0]
            x = vals[0]
            size = _heap_pop(keys, vals, size)
            if dx > d[x]:
                continue
            for j in range(indptr[x], indptr[x + 1]):
                nd = dx + wt[arc[j]]
                y = nbr[j]
                if nd < d[y]:
                    d[y] = nd
                    size = _heap_push(keys, vals, size, nd, y)


@njit(cache=True, nogil=True)
def multi_world_reach(reach: NDArray[np.bool_], blocked: NDArray[np.bool_],
                      indptr: NDArray[np.int64], nbr: NDArray[np.int64],
                      arc_pbp: NDArray[np.int64], need: NDArray[np.int64]) -> None:
    """In place, per row (world): ``reach[y]`` becomes True for every vertex ``y`` that a walk from a
    seed (an entry already True) reaches over usable arcs: an arc is unusable in world ``w`` when
    it touches a PBP blocked there (``arc_pbp[j]`` is the PBP arc ``j`` touches, or -1;
    ``blocked`` (W, K)).

    The arcs leaving ``x`` are ``indptr[x]:indptr[x+1]`` as in :func:`multi_world_dijkstra`; a vertex
    is reached here exactly when its distance there is finite.  With a non-empty ``need`` a world's
    search stops once every vertex in ``need`` is reached (the others may stay False).
    """
    n_w, n = reach.shape
    stack = np.empty(n, dtype=np.int64)
    wanted = np.zeros(n, dtype=np.bool_)
    for x in need:
        wanted[x] = True
    n_need = int(wanted.sum())
    for w in range(n_w):
        r = reach[w]
        b = blocked[w]
        size = 0
        missing = n_need
        for x in range(n):
            if r[x]:
                stack[size] = x
                size += 1
                if wanted[x]:
                    missing -= 1
        while size > 0 and (n_need == 0 or missing > 0):
            size -= 1
            x = stack[size]
            for j in range(indptr[x], indptr[x + 1]):
                y = nbr[j]
                k = arc_pbp[j]
                if not r[y] and (k < 0 or not b[k]):
                    r[y] = True
                    stack[size] = y
                    size += 1
                    if wanted[y]:
                        missing -= 1


@njit(cache=True)
def multi_world_connected(blocked: NDArray[np.bool_], f_indptr: NDArray[np.int64],
                          f_nbr: NDArray[np.int64], f_pbp: NDArray[np.int64],
                          r_indptr: NDArray[np.int64], r_nbr: NDArray[np.int64],
                          r_pbp: NDArray[np.int64], sources: NDArray[np.int64], target: int,
                          n_vertices: int) -> NDArray[np.bool_]:
    """``(W,)`` whether some vertex of ``sources`` reaches ``target`` in each world of ``blocked``.

    Per world a walk forward from the sources (arcs ``f_*`` as :func:`multi_world_reach`'s, an arc
    unusable where the PBP it touches is blocked there) and one backward from ``target`` (the
    reversed arcs ``r_*``) take a step each in turn, until one reaches a vertex the other has, or
    one of them has nothing left to visit.  Where the target's part of a world is small or the
    sources' is, the walk stops after about twice the smaller.  A source that is a PBP vertex
    (index ``n_vertices + k``) blocked in the world is not one there (no arc leaves it).
    """
    n_w = blocked.shape[0]
    n = f_indptr.shape[0] - 1
    fmark = np.zeros(n, dtype=np.int64)  # the world (+1) whose walk last visited a vertex
    bmark = np.zeros(n, dtype=np.int64)
    fstack = np.empty(n, dtype=np.int64)
    bstack = np.empty(n, dtype=np.int64)
    out = np.zeros(n_w, dtype=np.bool_)
    for w in range(n_w):
        b = blocked[w]
        stamp = w + 1
        bmark[target] = stamp
        bstack[0] = target
        bs = 1
        fs = 0
        found = False
        for s in sources:
            if s >= n_vertices and b[s - n_vertices]:
                continue
            if s == target:
                found = True
            elif fmark[s] != stamp:
                fmark[s] = stamp
                fstack[fs] = s
                fs += 1
        while not found and fs > 0 and bs > 0:
            fs, found = _walk_step(fstack, fs, fmark, bmark, stamp, f_indptr, f_nbr, f_pbp, b)
            if found or fs == 0:
                break
            bs, found = _walk_step(bstack, bs, bmark, fmark, stamp, r_indptr, r_nbr, r_pbp, b)
        out[w] = found
    return out


@njit(cache=True)
def _walk_step(stack: NDArray[np.int64], size: int, mark: NDArray[np.int64],
               other: NDArray[np.int64], stamp: int, indptr: NDArray[np.int64],
               nbr: NDArray[np.int64], pbp: NDArray[np.int64],
               b: NDArray[np.bool_]) -> tuple[int, bool]:
    """One step of a walk of :func:`multi_world_connected`: pop a vertex off ``stack`` and push
    its unvisited neighbours over arcs usable in the world ``b`` (marking them ``stamp`` in
    ``mark``); ``(new size, whether a neighbour is one the other walk has)``."""
    size -= 1
    x = stack[size]
    for j in range(indptr[x], indptr[x + 1]):
        k = pbp[j]
        if k >= 0 and b[k]:
            continue
        y = nbr[j]
        if mark[y] != stamp:
            if other[y] == stamp:
                return size, True
            mark[y] = stamp
            stack[size] = y
            size += 1
    return size, False


@njit(cache=True)
def _road_arcs(n: int, u: NDArray[np.int64], v: NDArray[np.int64], keep: NDArray[np.bool_],
               two_way: NDArray[np.bool_], backward: bool
               ) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """``(start, nbr, road)``: the arcs of the roads ``keep``, those leaving vertex ``x`` at
    ``start[x]:start[x+1]``, each to ``nbr[j]`` along road ``road[j]``, in road order (road ``e``
    from ``u[e]`` to ``v[e]``, and back where ``two_way[e]``; reversed with ``backward``)."""
    start = np.zeros(n + 1, dtype=np.int64)
    for e in range(u.size):
        if keep[e]:
            a, b = (v[e], u[e]) if backward else (u[e], v[e])
            start[a + 1] += 1
            if two_way[e]:
                start[b + 1] += 1
    for i in range(n):
        start[i + 1] += start[i]
    fill = start[:-1].copy()
    nbr = np.empty(start[n], dtype=np.int64)
    road = np.empty(start[n], dtype=np.int64)
    for e in range(u.size):
        if keep[e]:
            a, b = (v[e], u[e]) if backward else (u[e], v[e])
            nbr[fill[a]] = b
            road[fill[a]] = e
            fill[a] += 1
            if two_way[e]:
                nbr[fill[b]] = a
                road[fill[b]] = e
                fill[b] += 1
    return start, nbr, road


@njit(cache=True)
def road_dijkstra(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
                  keep: NDArray[np.bool_], two_way: NDArray[np.bool_], source: int,
                  backward: bool) -> NDArray[np.float64]:
    """``(n,)`` shortest distances (unit of ``w``) from ``source`` over the roads ``keep``, or
    *to* it with ``backward``.

    Road ``e`` is driven from ``u[e]`` to ``v[e]``, and back too where ``two_way[e]``; of parallel
    roads the shortest counts; ``w`` must be positive.  Unreachable vertices are ``inf``.
    """
    start, nbr, road = _road_arcs(n, u, v, keep, two_way, backward)
    dist = np.empty(n)
    _road_search(start, nbr, road, w, np.ones(u.size, dtype=np.bool_), -1, source, -1, dist,
                 np.empty(n, dtype=np.bool_))
    return dist


@njit(cache=True)
def _road_search(start: NDArray[np.int64], nbr: NDArray[np.int64], road: NDArray[np.int64],
                 w: NDArray[np.float64], allowed: NDArray[np.bool_], skip: int, source: int,
                 target: int, dist: NDArray[np.float64], done: NDArray[np.bool_]) -> float:
    """Dijkstra from ``source`` over the arcs of :func:`_road_arcs` whose road is ``allowed`` and
    not ``skip``, into ``dist`` (``done`` is scratch, both ``(n,)``); stops once ``target`` is
    settled (-1: never) and returns its distance (``inf``: not reached)."""
    dist[:] = INF
    done[:] = False
    dist[source] = 0.0
    heap = [(0.0, source)]
    while heap:
        d, x = heapq.heappop(heap)
        if done[x]:
            continue
        if x == target:
            return d
        done[x] = True
        for j in range(start[x], start[x + 1]):
            e = road[j]
            if e == skip or not allowed[e]:
                continue
            y = nbr[j]
            c = d + w[e]
            if c < dist[y]:
                dist[y] = c
                heapq.heappush(heap, (c, y))
    return INF


@njit(cache=True)
def road_removal_distances(n: int, u: NDArray[np.int64], v: NDArray[np.int64],
                           w: NDArray[np.float64], keep: NDArray[np.bool_],
                           two_way: NDArray[np.bool_], source: int, target: int,
                           removed: NDArray[np.int64]) -> NDArray[np.float64]:
    """``(R,)`` the shortest distance from ``source`` to ``target`` over the roads ``keep``
    without road ``removed[i]``, for each ``i`` (``inf``: unreachable): the value
    :func:`road_dijkstra` gives at ``target`` with that road dropped from ``keep``, bit for bit
    (the same adjacency order and heap, each search stopping once ``target`` is settled)."""
    start, nbr, road = _road_arcs(n, u, v, keep, two_way, False)
    out = np.empty(removed.size)
    dist = np.empty(n)
    done = np.empty(n, dtype=np.bool_)
    allowed = np.ones(u.size, dtype=np.bool_)
    for i in range(removed.size):
        out[i] = _road_search(start, nbr, road, w, allowed, removed[i], source, target, dist,
                              done)
    return out


@njit(cache=True)
def road_dijkstra_worlds(n: int, u: NDArray[np.int64], v: NDArray[np.int64],
                         w: NDArray[np.float64], keep: NDArray[np.bool_],
                         two_way: NDArray[np.bool_], source: int,
                         backward: bool) -> NDArray[np.float64]:
    """``(W, n)``: :func:`road_dijkstra` in each of ``W`` worlds, world ``i`` over the roads
    ``keep[i]`` (``(W, E)``); the adjacency is built once for all of them."""
    start, nbr, road = _road_arcs(n, u, v, np.ones(u.size, dtype=np.bool_), two_way, backward)
    out = np.empty((keep.shape[0], n))
    done = np.empty(n, dtype=np.bool_)
    for i in range(keep.shape[0]):
        _road_search(start, nbr, road, w, keep[i], -1, source, -1, out[i], done)
    return out


@njit(cache=True)
def multi_world_goal_distance(blocked: NDArray[np.bool_], hlen: NDArray[np.float64],
                              indptr: NDArray[np.int64], nbr: NDArray[np.int64],
                              arc: NDArray[np.int64], arc_pbp: NDArray[np.int64], goal: int,
                              lower: NDArray[np.float64], lower_row: NDArray[np.int64],
                              ends: NDArray[np.int64], offsets: NDArray[np.float64],
                              n_vertices: int) -> NDArray[np.float64]:
    """``(W,)`` shortest distance from a UGV position to ``goal`` in each world of ``blocked``.

    Per world an A* search backwards from ``goal`` over the *reversed* arcs (``indptr``, ``nbr``,
    ``arc`` as :meth:`BatchedPaths._arcs` with ``reverse``; arc ``j`` has length ``hlen[arc[j]]``
    and is unusable where it touches a PBP blocked in the world, ``arc_pbp[j]``), guided by
    ``lower[lower_row[w], x]``, a lower bound of the distance from the position to vertex ``x`` in
    world ``w`` (``inf``: unreachable from it; ``lower`` ``(R, n)``: one row shared by every world,
    or for each world the distances in a world with fewer PBPs blocked), and stopped once no
    vertex can improve the best total.  The
    position is left through ``ends[i]`` at ``offsets[i]`` metres (``inf``: not that way), so a
    world's value is ``min_i offsets[i] + dist(ends[i], goal)``: the sums of a full backward
    search from ``goal``, added in the same order.  A PBP vertex (index ``n_vertices`` and up)
    that is not one of ``ends`` is passed through as in :func:`multi_world_dijkstra_blocked`.
    """
    n_w = blocked.shape[0]
    n = indptr.shape[0] - 1
    is_end = np.zeros(n, dtype=np.bool_)
    for i in range(ends.shape[0]):
        is_end[ends[i]] = True
    g = np.full(n, INF)
    settled = np.zeros(n, dtype=np.bool_)
    touched = np.empty(n, dtype=np.int64)
    cap = n + arc.shape[0] + 1
    keys = np.empty(cap)
    vals = np.empty(cap, dtype=np.int64)
    out = np.full(n_w, INF)
    for w in range(n_w):
        b = blocked[w]
        low = lower[lower_row[w]]
        n_t = 0
        g[goal] = 0.0
        touched[n_t] = goal
        n_t += 1
        size = 0
        if low[goal] < INF:
            size = _heap_push(keys, vals, size, low[goal], goal)
        best = INF
        while size > 0:
            f = keys[0]
            x = vals[0]
            size = _heap_pop(keys, vals, size)
            if f >= best:
                break
            if settled[x]:
                continue
            settled[x] = True
            gx = g[x]
            for i in range(ends.shape[0]):
                if ends[i] == x and offsets[i] < INF:
                    c = offsets[i] + gx
                    if c < best:
                        best = c
            for j in range(indptr[x], indptr[x + 1]):
                k = arc_pbp[j]
                if k >= 0 and b[k]:
                    continue
                y = nbr[j]
                ng = gx + hlen[arc[j]]
                if ng < g[y]:
                    if g[y] == INF:
                        touched[n_t] = y
                        n_t += 1
                    g[y] = ng
                    if low[y] == INF:
                        continue
                    if y < n_vertices or is_end[y]:
                        size = _heap_push(keys, vals, size, ng + low[y], y)
                        continue
                    for i in range(indptr[y], indptr[y + 1]):  # through the PBP
                        k2 = arc_pbp[i]
                        if k2 >= 0 and b[k2]:
                            continue
                        z = nbr[i]
                        nz = ng + hlen[arc[i]]
                        if nz < g[z]:
                            if g[z] == INF:
                                touched[n_t] = z
                                n_t += 1
                            g[z] = nz
                            if low[z] < INF:
                                size = _heap_push(keys, vals, size, nz + low[z], z)
        out[w] = best
        for t in range(n_t):
            g[touched[t]] = INF
            settled[touched[t]] = False
    return out


@njit(cache=True)
def multi_world_dijkstra_blocked(dist: NDArray[np.float64], blocked: NDArray[np.bool_],
                                 hlen: NDArray[np.float64], indptr: NDArray[np.int64],
                                 nbr: NDArray[np.int64], arc: NDArray[np.int64],
                                 arc_pbp: NDArray[np.int64], n_vertices: int) -> None:
    """:func:`multi_world_dijkstra` with the weights of each world implied: arc ``j`` has length
    ``hlen[arc[j]]`` and is unusable in world ``w`` where it touches a PBP blocked there
    (``arc_pbp[j]``, -1: none; ``blocked`` (W, K)); the same sums, without a (W, H) weight array.

    A PBP vertex (index ``n_vertices`` and up) has no arcs but to its road's ends, so it is
    passed through rather than queued: whenever its distance falls, its arcs are relaxed at
    once, with the sums its settling would add (the same distances, with half the heap work on
    a city whose every other vertex is a PBP).  One that starts finite is queued as any other.
    """
    n_w, n = dist.shape
    cap = n + arc.shape[0] + 1
    keys = np.empty(cap)
    vals = np.empty(cap, dtype=np.int64)
    for w in range(n_w):
        d = dist[w]
        b = blocked[w]
        size = 0
        for x in range(n):
            if d[x] < INF:
                size = _heap_push(keys, vals, size, d[x], x)
        while size > 0:
            dx = keys[0]
            x = vals[0]
            size = _heap_pop(keys, vals, size)
            if dx > d[x]:
                continue
            for j in range(indptr[x], indptr[x + 1]):
                k = arc_pbp[j]
                if k >= 0 and b[k]:
                    continue
                nd = dx + hlen[arc[j]]
                y = nbr[j]
                if nd < d[y]:
                    d[y] = nd
                    if y < n_vertices:
                        size = _heap_push(keys, vals, size, nd, y)
                        continue
                    for i in range(indptr[y], indptr[y + 1]):  # through the PBP
                        k2 = arc_pbp[i]
                        if k2 >= 0 and b[k2]:
                            continue
                        nz = nd + hlen[arc[i]]
                        z = nbr[i]
                        if nz < d[z]:
                            d[z] = nz
                            size = _heap_push(keys, vals, size, nz, z)


@njit(cache=True)
def position_cost_mean(dist: NDArray[np.float64], rows: NDArray[np.intp], a: int, b: int,
                       off_a: float, off_b: float, penalty: float) -> float:
    """Mean over the particles ``rows`` of the distance (metres) from a UGV position to the goal,
    ``penalty`` where it is infinite: at vertex ``a`` if ``b < 0``, else on edge ``a``-``b``,
    ``off_a`` / ``off_b`` metres from its ends (``inf``: not that way); ``dist``: ``(W, n)`` metres
    to the goal.  The value of ``mean(where(isfinite(c), c, penalty)[rows])`` with ``c`` from
    :func:`sap.paths.distance_from_position`, bit for bit."""
    n_r = rows.shape[0]
    buf = np.empty(n_r)
    for r in range(n_r):
        w = rows[r]
        v = dist[w, a] if b < 0 else min(off_a + dist[w, a], off_b + dist[w, b])
        if not np.isfinite(v):
            v = penalty
        buf[r] = v
    mean: float = _pairwise_sum(buf, 0, n_r) / n_r
    return mean


@njit(cache=True, nogil=True)
def position_costs(dist: NDArray[np.float64], rows: NDArray[np.intp], a: int, b: int,
                   off_a: float, off_b: float) -> NDArray[np.float64]:
    """``(R,)`` the distance (metres) from a UGV position to the goal in each particle of ``rows``
    (``inf`` where no road leads there), read as :func:`position_cost_mean` reads it: at vertex
    ``a`` if ``b < 0``, else on edge ``a``-``b``, ``off_a`` / ``off_b`` metres from its ends
    (``inf``: not that way); ``dist``: ``(W, n)`` metres to the goal."""
    n_r = rows.shape[0]
    out = np.empty(n_r)
    for r in range(n_r):
        w = rows[r]
        out[r] = dist[w, a] if b < 0 else min(off_a + dist[w, a], off_b + dist[w, b])
    return out


@njit(cache=True, nogil=True)
def route_through_pbps(from_pos: NDArray[np.float64], to_goal: NDArray[np.float64],
                       us: NDArray[np.int64], vs: NDArray[np.int64], half: NDArray[np.float64],
                       two_way: NDArray[np.bool_]) -> NDArray[np.float64]:
    """``(W, U)`` shortest route (m) from the robot to the goal through each PBP ``c`` (road
    ``us[c]``-``vs[c]``, half length ``half[c]``) in each world: ``from_pos[w, u] + 2 half +
    to_goal[w, v]``, and the other way round on a two-way road, the smaller.  The same sums in
    the same order as numpy's ``from_pos[:, us] + 2 * half + to_goal[:, vs]`` (bit for bit)."""
    n_w, n_u = from_pos.shape[0], us.shape[0]
    out = np.empty((n_w, n_u))
    for w in range(n_w):
        for c in range(n_u):
            h2 = 2.0 * half[c]
            best = from_pos[w, us[c]] + h2 + to_goal[w, vs[c]]
            if two_way[c]:
                other = from_pos[w, vs[c]] + h2 + to_goal[w, us[c]]
                if other < best:
                    best = other
            out[w, c] = best
    return out


@njit(cache=True)
def road_bridges(n: int, u: NDArray[np.int64], v: NDArray[np.int64], keep: NDArray[np.bool_],
                 root: int) -> NDArray[np.bool_]:
    """``(E,)`` the bridges of the undirected graph of roads ``keep`` in ``root``'s component.

    A bridge is a road whose removal disconnects its two ends (Tarjan's low-link test, an
    iterative depth-first search; parallel roads are never bridges, since only the road a vertex
    was reached by is skipped, not every road back to its parent).  Directions are ignored, so on
    a graph with one-way roads a bridge between two vertices is a road that every route between
    them takes, but not every such road is a bridge.
    """
    deg = np.zeros(n + 1, dtype=np.int64)
    for e in range(u.size):
        if keep[e] and u[e] != v[e]:
            deg[u[e] + 1] += 1
            deg[v[e] + 1] += 1
    for i in range(n):
        deg[i + 1] += deg[i]
    fill = deg[:-1].copy()
    nbr = np.empty(deg[n], dtype=np.int64)
    eid = np.empty(deg[n], dtype=np.int64)
    for e in range(u.size):
        if keep[e] and u[e] != v[e]:
            nbr[fill[u[e]]] = v[e]
            eid[fill[u[e]]] = e
            fill[u[e]] += 1
            nbr[fill[v[e]]] = u[e]
            eid[fill[v[e]]] = e
            fill[v[e]] += 1
    out = np.zeros(u.size, dtype=np.bool_)
    disc = np.full(n, -1, dtype=np.int64)
    low = np.zeros(n, dtype=np.int64)
    stack = np.empty(n, dtype=np.int64)
    via = np.empty(n, dtype=np.int64)  # the road each stacked vertex was reached by
    nxt = np.empty(n, dtype=np.int64)  # its next adjacency slot
    disc[root] = 0
    low[root] = 0
    clock = 1
    stack[0] = root
    via[0] = -1
    nxt[0] = deg[root]
    top = 1
    while top > 0:
        x = stack[top - 1]
        j = nxt[top - 1]
        if j < deg[x + 1]:
            nxt[top - 1] = j + 1
            y = nbr[j]
            if eid[j] == via[top - 1]:
                continue
            if disc[y] < 0:
                disc[y] = clock
                low[y] = clock
                clock += 1
                stack[top] = y
                via[top] = eid[j]
                nxt[top] = deg[y]
                top += 1
            elif disc[y] < low[x]:
                low[x] = disc[y]
        else:
            top -= 1
            if top > 0:
                p = stack[top - 1]
                if low[x] < low[p]:
                    low[p] = low[x]
                if low[x] > disc[p]:
                    out[via[top]] = True
    return out
