"""The compiled kernels give exactly (bit for bit) what the numpy code they replace gives."""

from __future__ import annotations

import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.graph import build_graph
from sapcosim.sap.kernels import (
    numpy_mean,
    position_cost_mean,
    position_costs,
    prior_means,
    road_dijkstra,
    road_removal_distances,
    split_rows,
    threshold_worlds,
)
from sapcosim.sap.paths import BatchedPaths, distance_from_position, halfedge_weights, reachable_from_position
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import at_node
from sapcosim.sap.worlds import sample_blocked
from tests.helpers import ring


def graphs() -> list:
    out = [build_graph(generate(env, seed, 2, 1)) for env in ("bridges", "islands", "random")
           for seed in (0, 1)]
    out.append(build_graph(scenario_from_dict(ring())))  # one-way roads
    return out


@pytest.mark.parametrize("n", [1, 5, 8, 9, 64, 127, 128, 129, 255, 1000, 1001, 2000, 5003])
def test_numpy_mean_is_bit_exact(n: int) -> None:
    rng = np.random.default_rng(n)
    for scale in (1.0, 1e3, 1e6):
        a = rng.random(n) * scale
        a[rng.random(n) < 0.1] = 500.0
        assert numpy_mean(a) == np.mean(a)


def test_relax_equals_bellman_ford_both_directions() -> None:
    rng = np.random.default_rng(0)
    for g in graphs():
        paths = BatchedPaths(g)
        blocked = sample_blocked(g, g.initial_status(), rng, 200)
        w = halfedge_weights(g, blocked)
        for reverse in (False, True):
            seeds = np.full((200, g.n), np.inf)
            seeds[np.arange(200), rng.integers(0, g.n, 200)] = rng.random(200) * 10
            seeds[np.arange(200), rng.integers(0, g.n, 200)] = rng.random(200) * 10
            fast = paths.relax(seeds.copy(), w, reverse=reverse)
            ref = paths.relax_bf(seeds.copy(), w, reverse=reverse)
            assert np.array_equal(fast, ref)
            assert np.isfinite(fast).any()


def core_reference(paths: BatchedPaths, blocked: np.ndarray, target: int) -> np.ndarray:
    """The certain-core distances by vectorised numpy (min-plus iterations), as first written."""
    core = paths._core()
    g = paths.graph
    nv, k = g.n_vertices, g.n_pbps
    to_t = paths._sp(core["mat"], directed=True, indices=[target])[0]
    out = np.empty((blocked.shape[0], g.n))
    out[:, :nv] = to_t[:nv]
    ends, h, m, cx = core["ends"], core["h"], core["m"], core["cx"]
    open_ = ~blocked
    base = h + np.minimum(to_t[ends[:, 0]], to_t[ends[:, 1]])
    d = np.where(open_, base[None, :], np.inf)
    for _ in range(k):
        new = np.where(open_, np.minimum(d, (m[None, :, :] + d[:, None, :]).min(axis=2)), np.inf)
        if np.array_equal(new, d):
            break
        d = new
    reg = out[:, :nv]
    for j in range(k):
        np.minimum(reg, cx[None, :nv, j] + d[:, j, None], out=reg)
    out[:, nv:] = d
    return out


def test_core_distances_equal_reference_and_bellman_ford() -> None:
    rng = np.random.default_rng(1)
    for g in graphs():
        paths = BatchedPaths(g)
        blocked = sample_blocked(g, g.initial_status(), rng, 300)
        targets = list(range(min(3, g.n_vertices)))
        fast = paths.to_targets(blocked, targets)
        for i, t in enumerate(targets):
            assert np.array_equal(fast[i], core_reference(paths, blocked, t))
        bf = paths.to_targets_bf(blocked, targets)
        assert np.array_equal(np.isinf(fast), np.isinf(bf))
        fin = np.isfinite(bf)
        assert np.allclose(fast[fin], bf[fin], rtol=1e-12, atol=1e-9)


def test_prior_means_equal_numpy() -> None:
    rng = np.random.default_rng(2)
    dist = rng.random((400, 30)) * 100
    dist[rng.random((400, 30)) < 0.05] = np.inf
    blocked = rng.random((400, 6)) < 0.4
    rows = np.flatnonzero(rng.random(400) < 0.6)
    targets = np.array([3, 7, 21, 29])
    pbp = np.array([-1, 2, -1, 5])
    via = np.array([0, 4, 0, 9])
    back = np.array([0.0, 12.5, 0.0, 3.25])
    got = prior_means(dist, rows, targets, pbp, via, back, blocked, 500.0)
    for a, t in enumerate(targets):
        c = dist[rows, t]
        if pbp[a] >= 0:
            c = np.where(blocked[rows, pbp[a]], back[a] + dist[rows, via[a]], c)
        assert got[a] == np.where(np.isfinite(c), c, 500.0).mean()


def test_position_cost_mean_equals_numpy() -> None:
    """The tree's leaf term: the mean over a node's particles of the distance from a position
    (vertex, or inside an edge either way, or only one way) with the penalty for infinite ones."""
    rng = np.random.default_rng(5)
    g = build_graph(generate("random", 3, 1, 1))
    dist = rng.random((300, g.n)) * 900
    dist[rng.random((300, g.n)) < 0.1] = np.inf
    rows = np.flatnonzero(rng.random(300) < 0.7)
    a, b = int(g.hsrc[0]), int(g.hdst[0])
    length = g.length(a, b)
    for pos in [(a, -1, 0.0), (a, b, 0.3 * length), (b, a, 0.9 * length)]:
        want = distance_from_position(g, dist, pos)
        want = np.where(np.isfinite(want), want, 777.0)[rows].mean()
        x, y, d = pos
        off_x, off_y = (d, g.length(x, y) - d) if y >= 0 else (np.inf, np.inf)
        assert position_cost_mean(dist, rows, x, y, off_x, off_y, 777.0) == want
    one_way = np.where(np.isfinite(dist[:, b]), 4.0 + dist[:, b], 777.0)[rows].mean()
    assert position_cost_mean(dist, rows, a, b, np.inf, 4.0, 777.0) == one_way


def test_position_costs_are_the_distances_from_a_position_with_inf_kept() -> None:
    """The search's trap test (:meth:`TeamMCTS._split_traps`) reads each particle's distance from
    a position: the same values as :func:`distance_from_position`, ``inf`` where no road leads
    on, row by row."""
    rng = np.random.default_rng(6)
    g = build_graph(generate("random", 4, 1, 1))
    dist = rng.random((200, g.n)) * 900
    dist[rng.random((200, g.n)) < 0.2] = np.inf
    rows = np.flatnonzero(rng.random(200) < 0.6)
    a, b = int(g.hsrc[1]), int(g.hdst[1])
    length = g.length(a, b)
    for pos in [(a, -1, 0.0), (a, b, 0.25 * length), (b, a, length)]:
        want = distance_from_position(g, dist, pos)[rows]
        x, y, d = pos
        off_x, off_y = (d, g.length(x, y) - d) if y >= 0 else (np.inf, np.inf)
        got = position_costs(dist, rows, x, y, off_x, off_y)
        assert np.array_equal(got, want)  # inf where inf
    assert np.isinf(position_costs(dist, rows, a, b, np.inf, np.inf)).all()


def test_reachability_is_exactly_where_distances_are_finite() -> None:
    """The world pool rejects worlds by reachability alone: it must agree with the distances,
    vertex by vertex and from positions inside roads, one-way roads and blocked PBPs included."""
    rng = np.random.default_rng(3)
    for g in graphs():
        paths = BatchedPaths(g)
        status = g.initial_status()
        blocked = sample_blocked(g, status, rng, 300)
        blocked[:, : max(1, g.n_pbps // 2)] |= rng.random((300, max(1, g.n_pbps // 2))) < 0.5
        targets = [0, g.n_vertices - 1]
        reach = paths.reach_targets(blocked, targets)
        dist = paths.to_targets(blocked, targets)
        assert np.array_equal(reach, np.isfinite(dist))
        assert not reach.all() and reach.any()
        need = sorted({int(v) for v in rng.integers(0, g.n, 3)})  # searches that stop early
        assert np.array_equal(paths.reach_targets(blocked, targets, need)[..., need], reach[..., need])
        for a in range(g.n_vertices):
            for b in (int(x) for x in g.hdst[g.hsrc == a]):
                pos = (a, b, 0.5 * g.length(a, b))
                assert np.array_equal(reachable_from_position(g, reach[0], pos),
                                      np.isfinite(distance_from_position(g, dist[0], pos)))


def test_walk_from_both_ends_is_exactly_reachability() -> None:
    """``position_reaches`` (a walk from the UGV and one from the target, in turns) against the
    backward walk from the target, from every vertex (PBP vertices included) and from inside every
    road both ways, on one-way roads and in worlds where many PBPs are blocked."""
    rng = np.random.default_rng(4)
    for g in graphs():
        paths = BatchedPaths(g)
        blocked = sample_blocked(g, g.initial_status(), rng, 120)
        blocked[:60] |= rng.random((60, g.n_pbps)) < 0.6
        for target in (0, g.n_vertices - 1):
            reach = paths.reach_targets(blocked, [target])[0]
            positions = [at_node(x) for x in range(g.n)]
            positions += [(int(x), int(y), 0.3 * float(h))
                          for x, y, h in zip(g.hsrc, g.hdst, g.hlen, strict=True)]
            seen = set()
            for pos in positions:
                got = paths.position_reaches(blocked, pos, target)
                want = reachable_from_position(g, reach, pos)
                assert np.array_equal(got, want), (pos, target)
                seen |= set(want.tolist())
            assert seen == {False, True}


def test_route_through_pbps_equals_numpy_bit_for_bit() -> None:
    """The value change's routes through each PBP, as the numpy expression it replaces gave them
    (infinite distances included: a world where a PBP's end is cut off)."""
    from sapcosim.sap.kernels import route_through_pbps

    rng = np.random.default_rng(3)
    w, n, u = 50, 40, 17
    from_pos = rng.uniform(0, 900, (w, n))
    to_goal = rng.uniform(0, 900, (w, n))
    from_pos[rng.random((w, n)) < 0.1] = np.inf
    to_goal[rng.random((w, n)) < 0.1] = np.inf
    us, vs = rng.integers(0, n, u), rng.integers(0, n, u)
    half = rng.uniform(1, 80, u)
    two_way = rng.random(u) < 0.7
    ref = from_pos[:, us] + 2 * half + to_goal[:, vs]
    back = from_pos[:, vs[two_way]] + 2 * half[two_way] + to_goal[:, us[two_way]]
    ref[:, two_way] = np.minimum(ref[:, two_way], back)
    got = route_through_pbps(from_pos, to_goal, us, vs, half, two_way)
    assert np.array_equal(got, ref)


def test_split_rows_is_the_two_masks() -> None:
    rng = np.random.default_rng(3)
    blocked = rng.random((300, 7)) < 0.4
    for size in (0, 1, 50, 300):
        rows = np.sort(rng.choice(300, size, replace=False)).astype(np.intp)
        for k in range(7):
            opened, closed = split_rows(blocked, rows, k)
            col = blocked[rows, k]
            assert opened.dtype == rows.dtype and closed.dtype == rows.dtype
            assert np.array_equal(opened, rows[~col])
            assert np.array_equal(closed, rows[col])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_road_removal_distances_equal_a_search_without_the_road(seed: int) -> None:
    # random roads with parallel pairs, some one-way and some dropped: each removal's distance
    # is road_dijkstra's at the target with that road left out, bit for bit
    rng = np.random.default_rng(seed)
    n, m = 40, 120
    u = rng.integers(0, n, m).astype(np.int64)
    v = rng.integers(0, n, m).astype(np.int64)
    u[m - 10:], v[m - 10:] = u[:10], v[:10]  # parallel roads
    w = rng.random(m) * 100 + 1e-9
    keep = rng.random(m) > 0.1
    two_way = rng.random(m) > 0.3
    removed = np.arange(m, dtype=np.int64)
    got = road_removal_distances(n, u, v, w, keep, two_way, 0, n - 1, removed)
    for e in range(m):
        keep_e = keep.copy()
        keep_e[e] = False
        want = road_dijkstra(n, u, v, w, keep_e, two_way, 0, False)[n - 1]
        assert got[e] == want or (np.isinf(got[e]) and np.isinf(want))
    assert np.isfinite(got).any()


@pytest.mark.parametrize("grouped", [False, True])
def test_threshold_worlds_equal_numpy(grouped: bool) -> None:
    rng = np.random.default_rng(5)
    n_k = 30
    group = (np.arange(n_k) // 3 if grouped else np.arange(n_k)).astype(np.int64)
    n_g = int(group.max()) + 1
    p = rng.random(n_g)
    status = rng.choice(np.array([0, 1, 2], dtype=np.int8), n_k)
    draws = rng.random((50, n_g))
    want = (draws < p)[:, group]
    want[:, status == 2] = True
    want[:, status == 1] = False
    assert (threshold_worlds(draws, p, group, status) == want).all()
