"""City-scale machinery (issue 15, item 3): the world pool's Metropolis fill, the uncapped value
change, and the compiled searches against their references, at exact values where derivable."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from sapcosim.sap.gnn.data import delaunay_graph
from sapcosim.sap.gnn.features import _dist
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.paths import (
    CORE_MAX_PBPS,
    BatchedPaths,
    distance_from_position,
    from_position,
    halfedge_weights,
    position_sources,
)
from sapcosim.sap.paths import dijkstra as world_dijkstra
from sapcosim.sap.pruning import value_change
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import at_node
from sapcosim.sap.worlds import REUSE_MIN_PBPS, WorldPool, distinct_rows, sample_blocked


def _with_spurs(nodes: list[dict[str, Any]], edges: list[dict[str, Any]], spurs: int,
                p: float = 0.5) -> RoadGraph:
    """The graph of ``nodes``/``edges`` (UGV s -> t) plus ``spurs`` uncertain dead ends at ``s``
    (50 m, blocking probability ``p``): PBPs that no route uses."""
    nodes = list(nodes)
    edges = list(edges)
    for i in range(spurs):
        nodes.append({"id": f"x{i}", "x": -50.0 * np.cos(i / spurs * np.pi),
                      "y": -50.0 * np.sin(i / spurs * np.pi) - 1.0})
        edges.append({"u": "s", "v": f"x{i}", "p": p, "length": 50.0})
    return build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                           "ugvs": [{"start": "s", "goal": "t"}],
                                           "uavs": [{"start": "s"}]}))


def _two_serial_routes() -> RoadGraph:
    """s -> t by route A (5 uncertain roads in series, p = 0.5) or route B (the same), 60 spurs:
    solvable with probability 1 - (31/32)^2; given that, route A is open with probability
    (1/32) / (1 - (31/32)^2) = 0.5079."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "t", "x": 600, "y": 0}]
    edges = []
    for r, y in (("a", 100), ("b", -100)):
        prev = "s"
        for i in range(1, 5):
            nodes.append({"id": f"{r}{i}", "x": 120 * i, "y": y})
            edges.append({"u": prev, "v": f"{r}{i}", "p": 0.5})
            prev = f"{r}{i}"
        edges.append({"u": prev, "v": "t", "p": 0.5})
    return _with_spurs(nodes, edges, 60)


def test_metropolis_fill_keeps_the_conditional_law() -> None:
    g = _two_serial_routes()
    assert g.n_pbps >= REUSE_MIN_PBPS
    y = g.xy[g.n_vertices:, 1]  # the PBPs' heights: route A above, B below, spurs in between
    route_a, route_b = np.flatnonzero(y >= 49), np.flatnonzero(y <= -49)
    spurs = np.flatnonzero((y > -49) & (y < 0))
    assert len(route_a) == len(route_b) == 5 and len(spurs) == 60
    paths = BatchedPaths(g)
    status = g.initial_status()
    s, t = 0, 1
    count = 4000
    pool = WorldPool(g, paths, status, [at_node(s)], [t], [True], count, np.random.default_rng(1))
    worlds = pool.blocked
    assert worlds.shape == (count, g.n_pbps)
    # every world is solvable: one of the two routes wholly open
    a_open = ~worlds[:, route_a].any(axis=1)
    b_open = ~worlds[:, route_b].any(axis=1)
    assert (a_open | b_open).all()
    # fewer than 1 in 10 draws is solvable: the rejection phase found some hundreds, the chains
    # the rest, and they are new worlds (resampling with replacement would repeat the seeds)
    first, _ = distinct_rows(worlds)
    assert first.size > 0.95 * count
    # the law of the chains is the conditional law: P(A open | solvable) = 0.5079 (4000 correlated
    # draws: within 0.05), the spurs unaffected (0.5)
    assert abs(a_open.mean() - 0.5079) < 0.05
    assert abs(worlds[:, spurs].mean() - 0.5) < 0.02


def _long_two_routes(spurs: int) -> RoadGraph:
    """s -> t: route A 1000 m (one uncertain road of 2 x 500 m, p = 0.5), route B 1600 m certain."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "t", "x": 1000, "y": 0},
             {"id": "m", "x": 1000, "y": 300}, {"id": "a", "x": 500, "y": 0}]
    edges = [{"u": "s", "v": "a", "length": 500.0},
             {"u": "a", "v": "t", "length": 500.0, "p": 0.5},
             {"u": "s", "v": "m", "length": 800.0},
             {"u": "m", "v": "t", "length": 800.0}]
    return _with_spurs(nodes, edges, spurs)


def test_value_change_on_routes_longer_than_the_cap() -> None:
    """Blocking route A costs the 600 m detour in every world; the paper's estimator, which
    charges min(cost, 500 m), sees nothing."""
    g = _long_two_routes(CORE_MAX_PBPS)
    assert g.n_pbps > CORE_MAX_PBPS
    status = g.initial_status()
    k = int(np.argmax(g.pbp_p * (np.asarray(g.pbp_ends)[:, 1] == 1)))  # the road a-t
    assert tuple(g.pbp_ends[k]) in ((3, 1), (1, 3))
    vc = value_change(g, status, at_node(0), 1, np.random.default_rng(0), 400)
    assert vc[k] == 600.0
    assert (np.delete(vc, k) == 0.0).all()
    capped = value_change(g, status, at_node(0), 1, np.random.default_rng(0), 400, capped=True)
    assert (capped == 0.0).all()
    # the same road on a paper-size graph: capped by default (Table 1's estimator)
    small = _long_two_routes(3)
    assert small.n_pbps < CORE_MAX_PBPS
    assert (value_change(small, small.initial_status(), at_node(0), 1,
                         np.random.default_rng(0), 400) == 0.0).all()


def _city() -> tuple[RoadGraph, BatchedPaths]:
    g = build_graph(delaunay_graph(np.random.default_rng(3), 120))
    assert g.n_pbps >= CORE_MAX_PBPS
    return g, BatchedPaths(g)


def test_compiled_world_searches_equal_their_references() -> None:
    g, paths = _city()
    rng = np.random.default_rng(5)
    worlds = sample_blocked(g, g.initial_status(), rng, 60)
    # distances with the weights read from the graph = with the (W, H) weight array
    seeds = np.full((60, g.n), np.inf)
    seeds[:, 7] = 0.0
    ref = paths.relax(seeds.copy(), halfedge_weights(g, worlds), reverse=True)
    assert np.array_equal(paths.relax_worlds(seeds.copy(), worlds, reverse=True), ref)
    # the A* from a position, stopped there = the full backward search, value for value
    goal = g.n_vertices - 1
    full = paths.to_targets_bf(worlds, [goal])[0]
    for pos in [at_node(0), at_node(11)] + [(int(g.hsrc[h]), int(g.hdst[h]), 0.3 * g.hlen[h])
                                            for h in (0, 5, 40, 77)]:
        lower = from_position(paths, np.zeros(g.n_pbps, dtype=bool), pos)[0]
        got = paths.position_to_target(worlds, pos, goal, lower)
        assert np.array_equal(got, distance_from_position(g, full, pos)), pos


def test_road_distances_equal_scipy() -> None:
    """The GNN inputs' compiled Dijkstra against scipy's on random graphs with parallel roads,
    zero lengths and one-way roads."""
    rng = np.random.default_rng(0)
    for t in range(300):
        n = int(rng.integers(2, 30))
        e = int(rng.integers(1, 60))
        u = rng.integers(0, n, e).astype(np.int64)
        v = rng.integers(0, n, e).astype(np.int64)
        w = np.round(rng.random(e) * 100, 1)
        w[rng.random(e) < 0.05] = 0.0
        keep = rng.random(e) < 0.8
        oneway = rng.random(e) < 0.3 if t % 2 else None
        src = [int(rng.integers(0, n)), int(rng.integers(0, n))]
        got = _dist(n, u, v, w, keep, src, oneway)
        wk = np.maximum(w, 1e-9)
        fwd = keep
        back = keep if oneway is None else keep & ~oneway
        rows = np.r_[u[fwd], v[back]]
        cols = np.r_[v[fwd], u[back]]
        ww = np.r_[wk[fwd], wk[back]]
        mat = np.full((n, n), np.inf)
        np.minimum.at(mat, (rows, cols), ww)
        sparse = csr_matrix(np.where(np.isfinite(mat), mat, 0.0))
        ref0 = dijkstra(sparse, directed=True, indices=src[0])
        ref1 = dijkstra(sparse.T.tocsr() if oneway is not None else sparse, directed=True,
                        indices=src[1])
        assert np.array_equal(got[0], ref0) and np.array_equal(got[1], ref1), t


def test_distinct_rows() -> None:
    rng = np.random.default_rng(1)
    for k in (0, 1, 8, 9, 200):
        a = rng.random((50, k)) < 0.1
        a = a[rng.integers(0, 50, 90)]
        first, inverse = distinct_rows(a)
        assert (a[first][inverse] == a).all()
        assert first.size == np.unique(a, axis=0).shape[0]


def test_gnn_inputs_without_a_cost_cap() -> None:
    """Uncapped (penalty inf): the room below the cap is CAP wherever a route exists, never NaN,
    and every other input is the capped one's."""
    from sapcosim.sap.gnn.features import CAP, path_features
    from sapcosim.sap.gnn.model import graph_tensors
    from sapcosim.sap.pruning import estimator_penalty

    g, _ = _city()
    assert estimator_penalty(g) == float("inf")
    gt = graph_tensors(g, g.initial_status())
    ea = gt.edge_attr.numpy().astype(float)
    args = (g.n_vertices, gt.edge_index.numpy(), ea[:, 0], ea[:, 1], 0, g.n_vertices - 1,
            gt.oneway)
    node, edge = path_features(*args, penalty=float("inf"))
    capped_node, capped_edge = path_features(*args, penalty=1e6)
    assert np.isfinite(node).all() and np.isfinite(edge).all()
    assert (node[:, -1] == CAP).all()
    assert np.array_equal(node[:, :-1], capped_node[:, :-1])
    assert np.array_equal(edge[:, :5], capped_edge[:, :5])
    assert np.array_equal(edge[:, 6], capped_edge[:, 6])  # the detours' slack
    assert set(np.unique(edge[:, 5])) <= {0.0, np.float32(CAP)}


def _one_way_city() -> tuple[RoadGraph, int]:
    """A 120-vertex Delaunay town at city scale (>= 64 PBPs) with hazards of p = 0.6, every fifth
    uncertain road one way and every fifth a divided road: two one-way carriageways sharing one
    hazard; and a goal vertex of least degree whose roads are all uncertain (so that in many
    sampled worlds it cannot be reached)."""
    scn = delaunay_graph(np.random.default_rng(3), 120)
    degree = np.bincount([x for e in scn.edges for x in (e.u, e.v)], minlength=len(scn.xy))
    goal = int(np.argmin(degree))
    edges, n_unc = [], 0
    for e in scn.edges:
        if 0.0 < e.p < 1.0 or goal in (e.u, e.v):
            n_unc += 1
            if n_unc % 5 == 1:
                edges.append(replace(e, p=0.6, oneway=True))
            elif n_unc % 5 == 2:
                edges.append(replace(e, p=0.6, oneway=True, hazard=f"h{n_unc}"))
                edges.append(replace(e, u=e.v, v=e.u, p=0.6, oneway=True, hazard=f"h{n_unc}"))
            else:
                edges.append(replace(e, p=0.6))
        else:
            edges.append(e)
    return build_graph(replace(scn, edges=edges)), goal


def _value_change_by_hand(g: RoadGraph, worlds: np.ndarray, pos: Any, goal: int) -> np.ndarray:
    """The uncapped estimator one world and one hazard at a time: for each hazard, the mean over
    the worlds in which the UGV reaches its goal both ways of its cost with the hazard blocked
    minus its cost with it open (single-world Dijkstra), clipped at 0."""
    out = np.zeros(g.n_pbps)
    for k in range(g.n_pbps):
        mates = list(g.mates(k))
        if mates[0] != k:
            continue
        diffs = []
        for blk in worlds:
            cost = []
            for state in (False, True):
                b = blk.copy()
                b[mates] = state
                dist, _ = world_dijkstra(g, position_sources(g, pos, b), b, target=goal)
                cost.append(dist[goal])
            if np.isfinite(cost).all():
                diffs.append(cost[1] - cost[0])
        out[mates] = max(0.0, float(np.mean(diffs))) if diffs else 0.0
    return out


def test_uncapped_value_change_equals_the_estimator_by_hand() -> None:
    """The batched estimator (worlds where the goal is out of reach skipped, forced worlds
    searched by A* bounded by their own world's distances) against the definition, on one-way
    roads and shared hazards, from a vertex and from inside a road."""
    g, goal = _one_way_city()
    assert g.n_pbps >= CORE_MAX_PBPS and g.pbp_oneway.any()
    assert any(len(g.mates(k)) > 1 for k in range(g.n_pbps))
    paths = BatchedPaths(g)
    status = g.initial_status()
    start = int(np.argmax(np.hypot(*(g.xy[:g.n_vertices] - g.xy[goal]).T)))
    h = int(np.flatnonzero((g.hpbp < 0) & (g.hsrc == start))[0])
    dead = 0
    for pos in (at_node(start), (start, int(g.hdst[h]), 0.4 * float(g.hlen[h]))):
        worlds = sample_blocked(g, status, np.random.default_rng(1), 40)
        got = value_change(g, status, pos, goal, np.random.default_rng(1), 40, paths,
                           capped=False)
        want = _value_change_by_hand(g, worlds, pos, goal)
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9), np.abs(got - want).max()
        assert (want > 0).sum() >= 5
        dead += int((~np.isfinite(distance_from_position(
            g, paths.to_targets(worlds, [goal])[0], pos))).sum())
    assert dead >= 10  # the worlds that count neither way are there to be skipped


def test_value_change_over_given_worlds_is_the_estimator_on_them() -> None:
    """``worlds`` (and their distances to the goal) in place of fresh draws: the same values as
    the estimator that drew exactly those worlds."""
    g, goal = _one_way_city()
    paths = BatchedPaths(g)
    status = g.initial_status()
    start = int(np.argmax(np.hypot(*(g.xy[:g.n_vertices] - g.xy[goal]).T)))
    drawn = value_change(g, status, at_node(start), goal, np.random.default_rng(4), 60, paths,
                         capped=False)
    worlds = sample_blocked(g, status, np.random.default_rng(4), 60)
    given = value_change(g, status, at_node(start), goal, np.random.default_rng(99), 60, paths,
                         capped=False, worlds=worlds)
    known = value_change(g, status, at_node(start), goal, np.random.default_rng(99), 60, paths,
                         capped=False, worlds=worlds, to_goal=paths.to_targets(worlds, [goal])[0])
    assert (drawn > 0).sum() >= 3
    assert np.array_equal(drawn, given) and np.array_equal(drawn, known)


def test_sap_iap_on_a_city_estimates_over_the_trees_particles(monkeypatch: Any) -> None:
    """SAP-IAP with ``iap_particles``: each UGV's value change is the estimator over the first
    particles of the tree that then searches exactly them; a whole mission runs."""
    from sapcosim.sap.belief import initial_state
    from sapcosim.sap.mcts import MCTSConfig
    from sapcosim.sap.planners import SAPPlanner
    from sapcosim.sap.simulator import run_trial
    from sapcosim.sap.worlds import trial_world

    g, goal = _one_way_city()
    far = np.argsort(np.hypot(*(g.xy[:g.n_vertices] - g.xy[goal]).T))
    team = [(int(far[-1]), goal), (int(far[-2]), goal)]
    cfg = MCTSConfig(rollouts=60)
    pl = SAPPlanner(g, cfg, "iap", iap_particles=40)
    state = initial_state(g, team, [team[0][0]])
    seen: dict[int, object] = {}
    real = pl._particle_value_changes

    def spy(state_: Any, rng: Any, pools: Any) -> Any:
        out = real(state_, rng, pools)
        for i, (pool, gi) in pools.items():
            seen[i] = pool
            want = value_change(g, state_.status, state_.ugv_pos[i], state_.ugv_goal[i],
                                np.random.default_rng(0), 40, pl.mcts.paths,
                                worlds=pool.blocked[:40], to_goal=pool.dist[gi][:40])
            assert np.array_equal(out[i], want)
        return out

    monkeypatch.setattr(pl, "_particle_value_changes", spy)
    dec = pl.decide(state, np.random.default_rng(1))
    assert len(dec.ugv_routes) == 2 and set(seen) == {0, 1}
    assert all(pl.team.trees[i].pool is seen[i] for i in (0, 1))  # the trees searched them
    world = trial_world(g, team, 0, 0)
    res = run_trial(g, SAPPlanner(g, cfg, "iap", iap_particles=40), world, team,
                    [team[0][0]], np.random.default_rng(0), max_decisions=40)
    assert res.decisions > 0
    # one UGV (the single tree): its value change is the estimator over that tree's particles
    one = SAPPlanner(g, cfg, "iap", iap_particles=40)
    solo = initial_state(g, team[:1], [team[0][0]])
    one.decide(solo, np.random.default_rng(2))
    pool = one.mcts.pool
    want = value_change(g, solo.status, solo.ugv_pos[0], goal, np.random.default_rng(0), 40,
                        one.mcts.paths, worlds=pool.blocked[:40], to_goal=pool.dist[0][:40])
    assert one._vc is not None and np.array_equal(one._vc, want)
