"""UGV macro actions (``sap.actions``): exact actions on a two-route graph, and the frontier
search against a plain reference (every unknown PBP side of finite distance) on random graphs."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from sapcosim.sap.actions import UgvAction, ugv_macro_actions
from sapcosim.sap.gnn.data import delaunay_graph, street_graph
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.paths import dijkstra, path_to
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, at_node
from tests.helpers import two_routes


def test_two_routes_offer_the_pbp_and_the_detour_to_the_goal():
    """From s: the direct road's PBP (5 m, its midpoint) and the goal over the 30 m detour."""
    _, g = two_routes(p=0.5, detour=30.0)
    s, goal, m = 0, 1, 2
    acts = ugv_macro_actions(g, at_node(s), g.initial_status(), goal)
    pbp = g.n_vertices  # the only PBP
    assert [(a.route, a.length) for a in acts] == [((s, m, goal), 30.0), ((s, pbp), 5.0)]
    # known open: one action, straight over it (10 m); known blocked: the detour only
    status = g.initial_status()
    status[0] = OPEN
    assert [(a.route, a.length) for a in ugv_macro_actions(g, at_node(s), status, goal)] == [
        ((s, pbp, goal), 10.0)]
    status[0] = BLOCKED
    assert [a.route for a in ugv_macro_actions(g, at_node(s), status, goal)] == [(s, m, goal)]


def _reference(graph: RoadGraph, pos: UgvPos, status: np.ndarray, goal: int) -> list[UgvAction]:
    """The same actions by brute force: for every unknown PBP, in order, every entry the UGV can
    reach; the UGV stands on a vertex."""
    n = graph.n_vertices
    a, b, d = pos
    assert b < 0 and a < n, "the reference starts at a vertex"
    acts: list[UgvAction] = []
    dist, prev = dijkstra(graph, {a: d}, status != OPEN)
    if math.isfinite(dist[goal]):
        acts.append(UgvAction(tuple(path_to(prev, {a: d}, goal)), dist[goal]))
    for k in np.flatnonzero(status == UNKNOWN).tolist():
        for w in graph.entries(k):
            if not math.isfinite(dist[w]):
                continue
            route = tuple(path_to(prev, {a: d}, w))
            if goal in route:
                continue
            acts.append(UgvAction((*route, n + k), dist[w] + float(graph.pbp_half[k])))
    return acts


@pytest.mark.parametrize("oneway", [False, True])
def test_the_frontier_matches_the_brute_force_reference(oneway):
    rng = np.random.default_rng(11)
    for trial in range(12):
        scn = (street_graph(rng, 120, oneway_hazard=True) if oneway
               else delaunay_graph(rng, int(rng.integers(20, 60))))
        g = build_graph(scn)
        for _ in range(5):
            status = g.initial_status()
            known = rng.random(g.n_pbps) < rng.uniform(0.0, 0.9)
            status[known] = np.where(rng.random(int(known.sum())) < 0.25, BLOCKED, OPEN)
            s, goal = (int(v) for v in rng.choice(g.n_vertices, 2, replace=False))
            got = ugv_macro_actions(g, at_node(s), status, goal)
            want = _reference(g, at_node(s), status, goal)
            assert [(x.route, x.length) for x in got] == [(x.route, x.length) for x in want], trial


def test_settled_lists_every_reached_vertex_once_in_distance_order():
    rng = np.random.default_rng(3)
    g = build_graph(delaunay_graph(rng, 40))
    blocked = rng.random(g.n_pbps) < 0.3
    settled: list[int] = []
    dist, _ = dijkstra(g, {0: 0.0}, blocked, settled=settled)
    assert sorted(settled) == [v for v in range(g.n) if math.isfinite(dist[v])]
    assert all(dist[x] <= dist[y] for x, y in itertools.pairwise(settled))
    # entered_from is entries() turned around
    pairs = {(k, i, w) for w in range(g.n_vertices) for k, i in g.entered_from(w)}
    assert pairs == {(k, i, w) for k in range(g.n_pbps) for i, w in enumerate(g.entries(k))}
