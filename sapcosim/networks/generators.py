"""The paper's three environments as seeded scenario generators (Environments section).

- ``bridges``: a river city; two banks of streets joined by three bridges.  Starts on the top bank,
  goals on the bottom one.  The bridge on the shortest start-goal route has p in (0.45, 0.65), the
  medium route's bridge (0.35, 0.45), the longest route's bridge (0.15, 0.25); all other roads
  (0.1, 0.7).
- ``islands``: rural villages of 4-5 vertices with short low-risk streets, p in (0.0, 0.2), joined by
  long high-risk connectors, p in (0.2, 0.65).  Starts in the left-most village, goals in the
  right-most one.
- ``random``: a dense town; 16 vertices at least 20 m apart, Delaunay edges no longer than 40 m,
  28-30 edges; 40% of the edges have p in (0.6, 0.8), the rest (0.1, 0.6).  Starts are the left-most
  vertices; each goal is the vertex farthest from its start.

Every generator is deterministic per seed and gives distinct start/goal pairs to several UGVs.  UAV
``j`` starts where UGV ``j mod N`` starts.  Coordinates and lengths in metres.
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Callable

import numpy as np
from scipy.spatial import Delaunay

from sapcosim.sap.errors import ScenarioError
from sapcosim.sap.scenario import Edge, Scenario, check_solvable, components

ENVIRONMENTS = ("bridges", "islands", "random")


def _scenario(name: str, xy: np.ndarray, pairs: list[tuple[int, int, float]],
              ugvs: list[tuple[int, int]], n_uavs: int) -> Scenario:
    """The scenario of vertices ``xy`` (metres) and roads ``(u, v, p)`` (length = straight distance);
    UAV ``j`` starts at UGV ``j mod N``'s start.  ScenarioError unless every goal is reachable."""
    ids = [f"v{i}" for i in range(len(xy))]
    edges = [Edge(u, v, float(np.hypot(*(xy[u] - xy[v]))), float(round(p, 4))) for u, v, p in pairs]
    uavs = [ugvs[j % len(ugvs)][0] for j in range(n_uavs)]
    scn = Scenario(name, ids, np.round(xy, 3), edges, ugvs, uavs)
    check_solvable(scn)
    return scn


def _connected(n: int, pairs: list[tuple[int, int]]) -> bool:
    """True when the undirected graph of ``n`` vertices and edges ``pairs`` is connected."""
    return len(set(components(n, pairs))) == 1


def _route_length(n: int, xy: np.ndarray, pairs: list[tuple[int, int]], s: int, g: int,
                  banned: set[tuple[int, int]]) -> float:
    """Shortest road distance ``s`` -> ``g`` (metres, straight edges) without the ``banned`` edges."""
    adj: list[list[tuple[int, float]]] = [[] for _ in range(n)]
    for u, v in pairs:
        if (u, v) in banned:
            continue
        length = float(np.hypot(*(xy[u] - xy[v])))
        adj[u].append((v, length))
        adj[v].append((u, length))
    dist = [np.inf] * n
    dist[s] = 0.0
    heap = [(0.0, s)]
    while heap:
        d, x = heapq.heappop(heap)
        if d > dist[x]:
            continue
        for y, length in adj[x]:
            if d + length < dist[y]:
                dist[y] = d + length
                heapq.heappush(heap, (d + length, y))
    return dist[g]


def bridges(seed: int, n_ugvs: int = 1, n_uavs: int = 1) -> Scenario:
    """River city: two banks (2 rows x 5 columns each, 40 m blocks) joined by three bridges.

    The banks are about 70 m apart; at most 5 UGVs (starts on the top bank, goals on the bottom one).
    """
    rng = np.random.default_rng([seed, 101])
    cols, spacing, river = 5, 40.0, 70.0
    if n_ugvs > cols:
        raise ScenarioError(f"bridges supports at most {cols} UGVs")
    xy: list[tuple[float, float]] = []
    index: dict[tuple[int, int, int], int] = {}
    # bank 0 (top): rows y = river/2 + r*spacing; bank 1 (bottom): y = -(river/2 + r*spacing)
    for bank, r, c in itertools.product(range(2), range(2), range(cols)):
        sign = 1.0 if bank == 0 else -1.0
        x = c * spacing + rng.uniform(-6, 6)
        y = sign * (river / 2 + r * spacing) + rng.uniform(-6, 6)
        index[(bank, r, c)] = len(xy)
        xy.append((x, y))
    pts = np.asarray(xy)
    streets: list[tuple[int, int]] = []
    for bank, r, c in itertools.product(range(2), range(2), range(cols)):
        if c + 1 < cols:
            streets.append((index[(bank, r, c)], index[(bank, r, c + 1)]))
        if r == 0:
            streets.append((index[(bank, 0, c)], index[(bank, 1, c)]))
    bridge_cols = [0, 2, 4]
    bridge_edges = [(index[(0, 0, c)], index[(1, 0, c)]) for c in bridge_cols]
    starts = [index[(0, 1, c)] for c in range(cols)]
    goal_cols = [1, 0, 3, 2, 4]
    ugvs = [(starts[i], index[(1, 1, goal_cols[i])]) for i in range(n_ugvs)]
    # rank the bridges by the length of UGV 0's best route over each of them alone
    all_pairs = streets + bridge_edges
    s0, g0 = ugvs[0]
    lengths = []
    for b in bridge_edges:
        others = {e for e in bridge_edges if e != b}
        lengths.append(_route_length(len(pts), pts, all_pairs, s0, g0, others))
    bands = [(0.45, 0.65), (0.35, 0.45), (0.15, 0.25)]
    pairs: list[tuple[int, int, float]] = [(u, v, rng.uniform(0.1, 0.7)) for u, v in streets]
    for rank, b in enumerate(np.argsort(lengths, kind="stable")):
        lo, hi = bands[rank]
        u, v = bridge_edges[b]
        pairs.append((u, v, rng.uniform(lo, hi)))
    return _scenario(f"bridges-{seed}", pts, pairs, ugvs, n_uavs)


def islands(seed: int, n_ugvs: int = 1, n_uavs: int = 1) -> Scenario:
    """Rural villages: 2 x 3 villages of 4-5 vertices, 90 m apart, joined by long connectors.

    At most 8 UGVs; starts in the left column of villages, goals in the right one (the farthest
    free vertex).
    """
    rng = np.random.default_rng([seed, 202])
    rows, cols, spacing = 2, 3, 90.0
    xy: list[tuple[float, float]] = []
    members: dict[tuple[int, int], list[int]] = {}
    pairs: list[tuple[int, int, float]] = []
    for r, c in itertools.product(range(rows), range(cols)):
        k = int(rng.integers(4, 6))
        cx = c * spacing + rng.uniform(-8, 8)
        cy = r * spacing + rng.uniform(-8, 8)
        radius = rng.uniform(12, 16)
        phase = rng.uniform(0, 2 * np.pi)
        ids = []
        for j in range(k):
            ang = phase + 2 * np.pi * j / k + rng.uniform(-0.2, 0.2)
            ids.append(len(xy))
            xy.append((cx + radius * np.cos(ang), cy + radius * np.sin(ang)))
        members[(r, c)] = ids
        for j in range(k):
            pairs.append((ids[j], ids[(j + 1) % k], rng.uniform(0.0, 0.2)))
        pairs.append((ids[0], ids[2], rng.uniform(0.0, 0.2)))
    pts = np.asarray(xy)
    for (r, c), ids in members.items():
        for dr, dc in ((0, 1), (1, 0)):
            other = members.get((r + dr, c + dc))
            if other is None:
                continue
            dist = np.linalg.norm(pts[ids][:, None, :] - pts[other][None, :, :], axis=2)
            order = np.argsort(dist, axis=None)
            used_a: set[int] = set()
            used_b: set[int] = set()
            count = 0
            n_conn = 2 if dc == 1 else 1
            for flat in order:
                a, b = np.unravel_index(flat, dist.shape)
                if a in used_a or b in used_b:
                    continue
                pairs.append((ids[a], other[b], rng.uniform(0.2, 0.65)))
                used_a.add(a)
                used_b.add(b)
                count += 1
                if count == n_conn:
                    break
    left = sorted(members[(0, 0)] + members[(1, 0)], key=lambda i: pts[i, 0])
    right = members[(0, cols - 1)] + members[(1, cols - 1)]
    if n_ugvs > 2 * 4:  # (two villages of at least 4 vertices a side: the same limit every seed)
        raise ScenarioError("islands supports at most 8 UGVs")
    ugvs = []
    used: set[int] = set()
    for i in range(n_ugvs):
        s = left[i]
        g = max((v for v in right if v not in used), key=lambda v: np.hypot(*(pts[v] - pts[s])))
        used.add(g)
        ugvs.append((s, g))
    return _scenario(f"islands-{seed}", pts, pairs, ugvs, n_uavs)


def random_town(seed: int, n_ugvs: int = 1, n_uavs: int = 1) -> Scenario:
    """Dense town: 16 vertices >= 20 m apart in a 100 m square, Delaunay edges <= 40 m, 28-30 edges.

    At most 8 UGVs; starts are the left-most vertices, each goal the farthest free vertex.
    """
    rng = np.random.default_rng([seed, 303])
    n, side, min_gap, max_len = 16, 100.0, 20.0, 40.0
    if n_ugvs > n // 2:
        raise ScenarioError(f"random supports at most {n // 2} UGVs")
    for _ in range(10_000):
        pts: list[np.ndarray] = []
        tries = 0
        while len(pts) < n and tries < 5000:
            tries += 1
            q = rng.uniform(0, side, size=2)
            if all(np.hypot(*(q - p)) >= min_gap for p in pts):
                pts.append(q)
        if len(pts) < n:
            continue
        xy = np.asarray(pts)
        tri = Delaunay(xy)
        cand = set()
        for simplex in tri.simplices:
            for a, b in itertools.combinations(sorted(int(i) for i in simplex), 2):
                if np.hypot(*(xy[a] - xy[b])) <= max_len:
                    cand.add((a, b))
        edges = sorted(cand)
        if len(edges) < 28 or not _connected(n, edges):
            continue
        target = int(rng.integers(28, 31))
        order = rng.permutation(len(edges))
        keep = list(edges)
        for idx in order:
            if len(keep) <= target:
                break
            trial = [e for e in keep if e != edges[idx]]
            if _connected(n, trial):
                keep = trial
        if len(keep) > 30:
            continue
        m = len(keep)
        high = set(rng.choice(m, size=round(0.4 * m), replace=False).tolist())
        pairs = [(u, v, rng.uniform(0.6, 0.8) if i in high else rng.uniform(0.1, 0.6))
                 for i, (u, v) in enumerate(keep)]
        by_x = list(np.argsort(xy[:, 0], kind="stable"))
        ugvs: list[tuple[int, int]] = []
        used = set()
        for i in range(n_ugvs):
            s = int(by_x[i])
            g = max((v for v in range(n) if v not in used and v not in by_x[:n_ugvs]),
                    key=lambda v: np.hypot(*(xy[v] - xy[s])))
            used.add(g)
            ugvs.append((s, int(g)))
        return _scenario(f"random-{seed}", xy, pairs, ugvs, n_uavs)
    raise RuntimeError("could not generate a random town")


GENERATORS: dict[str, Callable[[int, int, int], Scenario]] = {
    "bridges": bridges,
    "islands": islands,
    "random": random_town,
}


def generate(env: str, seed: int, n_ugvs: int = 1, n_uavs: int = 1) -> Scenario:
    """Generate one of :data:`ENVIRONMENTS` for ``seed`` with the given team.

    Raises :class:`sap.scenario.ScenarioError` for an unknown environment or a team it cannot hold.
    """
    if env not in GENERATORS:
        raise ScenarioError(f"unknown environment {env!r} (choose from {', '.join(ENVIRONMENTS)})")
    if n_ugvs < 1 or n_uavs < 0:
        raise ScenarioError("need at least one UGV and a non-negative number of UAVs")
    return GENERATORS[env](seed, n_ugvs, n_uavs)
