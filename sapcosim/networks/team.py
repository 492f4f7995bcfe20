"""Choosing UGV starts and goals on a SUMO network (junction ids)."""

from __future__ import annotations

import networkx as nx
import numpy as np

from sapcosim.networks.sumo_net import NetGraph
from sapcosim.networks.sumo_tools import NetworkError
from sapcosim.sap.paths import dijkstra


def largest_component(ng: NetGraph) -> list[int]:
    """Regular vertices of the largest strongly connected part of the road graph (one-way roads
    count in their direction only; roads that are always blocked are left out), in vertex order."""
    scn = ng.scenario
    dg = nx.DiGraph()
    dg.add_nodes_from(range(len(scn.node_ids)))
    for e in scn.edges:
        if e.p < 1.0:
            dg.add_edge(e.u, e.v)
            if not e.oneway:
                dg.add_edge(e.v, e.u)
    best = max(nx.strongly_connected_components(dg), key=lambda c: (len(c), -min(c)))
    return sorted(best)


def robust_component(ng: NetGraph) -> list[int]:
    """The vertices of :func:`largest_component` that no single road closure can cut off: its
    largest part joined by two road-disjoint ways (2-edge-connected, directions ignored); the
    largest component itself where that part has fewer than two vertices."""
    comp = largest_component(ng)
    ug = nx.Graph()
    ug.add_nodes_from(comp)
    inside = set(comp)
    ug.add_edges_from((e.u, e.v) for e in ng.scenario.edges
                      if e.p < 1.0 and e.u in inside and e.v in inside)
    ug.remove_edges_from(list(nx.bridges(ug)))
    core = max(nx.connected_components(ug), key=lambda c: (len(c), -min(c)))
    return sorted(core) if len(core) >= 2 else comp


def choose_team(ng: NetGraph, n_ugvs: int, seed: int) -> list[tuple[int, int]]:
    """``n_ugvs`` distinct (start, goal) vertex pairs, deterministic in ``seed``.

    UGV ``i`` uses the network's designated junctions (``sap.starts`` / ``sap.goals``) when it has
    both; otherwise its start is drawn from the part of the network that no single road closure
    cuts off (:func:`robust_component`: a mission is not decided by a dead end behind one hazard)
    and its goal among the 20% of that part farthest from the start by road (metres), never a
    junction already used.
    """
    comp = robust_component(ng)
    if len(comp) < 2:
        raise NetworkError(f"{ng.path.name}: no two connected junctions to start and end a mission")
    rng = np.random.default_rng([seed, 1709])
    used: set[int] = set()
    team: list[tuple[int, int]] = []
    g = ng.graph
    blocked = np.zeros(g.n_pbps, dtype=bool)
    for i in range(n_ugvs):
        s_id, g_id = ng.designated["starts"].get(i), ng.designated["goals"].get(i)
        if s_id is not None and g_id is not None:
            pair = (ng.vertex(s_id), ng.vertex(g_id))
            team.append(pair)
            used |= set(pair)
            continue
        free = [v for v in comp if v not in used]
        if len(free) < 2:
            raise NetworkError(f"{ng.path.name}: too few junctions for {n_ugvs} UGVs")
        start = int(free[rng.integers(len(free))])
        dist, _ = dijkstra(g, {start: 0.0}, blocked)
        cands = sorted((v for v in free if v != start), key=lambda v: -dist[v])
        top = cands[:max(1, len(cands) // 5)]
        goal = int(top[rng.integers(len(top))])
        team.append((start, goal))
        used |= {start, goal}
    return team


def parse_junctions(ng: NetGraph, text: str | None, n: int, what: str) -> list[int] | None:
    """Vertices of a comma-separated list of junction ids (``None`` if not given)."""
    if text is None:
        return None
    ids = [t.strip() for t in text.split(",") if t.strip()]
    if len(ids) != n:
        raise NetworkError(f"--{what} lists {len(ids)} junctions for {n} UGVs")
    return [ng.vertex(j) for j in ids]
