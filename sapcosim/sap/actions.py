"""High-level UGV actions: drive from the current position to a vertex or a PBP.

A UGV's action starts where it is (possibly inside an edge) and ends at a vertex or a PBP (paper,
"Defining Abstract Action"). Between observations nothing new is learnt, so the only targets that
matter are the UNKNOWN PBPs at the frontier of the roads known to be open, approached from either
end of their road (a one-way road from its start only), and the goal; the UGV drives there by the
shortest known-open route. Any other target is a prefix of one of these routes. Lengths in metres.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.paths import explore, path_to
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, pbp_has


@dataclass(frozen=True)
class UgvAction:
    """Drive along ``route`` (augmented vertices; ``route[0]`` is the vertex the UGV is on or the end
    of its edge it heads to) to ``route[-1]``; ``length`` metres in all."""

    route: tuple[int, ...]
    length: float

    @property
    def target(self) -> int:
        """The vertex or PBP (augmented vertex) the action ends at."""
        return self.route[-1]

    @property
    def holds(self) -> bool:
        """Whether this is the hold action: stay where it is until the next observation
        (:data:`HOLD`, an empty route; :attr:`sap.mcts.MCTSConfig.hold_cost`)."""
        return not self.route


#: Hold in place until some robot's action ends (the next observation).  Only offered where
#: :attr:`sap.mcts.MCTSConfig.hold_cost` is set and a UAV flies; as a decision's route it is the
#: empty list.
HOLD = UgvAction((), 0.0)


def ugv_macro_actions(graph: RoadGraph, pos: UgvPos, status: NDArray[np.int8],
                      goal: int) -> list[UgvAction]:
    """The UGV's candidate actions in belief ``status``: the goal and each frontier PBP side."""
    n = graph.n_vertices
    a, b, d = pos
    if b < 0:
        ends = [(a, d)]
    else:  # the ends of its road it may drive to (both, unless the road is one-way)
        ends = [(x, off) for x, off, ok in ((a, d, graph.has_edge(b, a)),
                                            (b, graph.length(a, b) - d, graph.has_edge(a, b))) if ok]
    acts: list[UgvAction] = []
    sources: dict[int, float] = {}
    for x, off in ends:
        if pbp_has(n, status, x, UNKNOWN):
            acts.append(UgvAction((x,), off))
        elif not pbp_has(n, status, x, BLOCKED):
            sources[x] = off
    if not sources:
        return acts
    closed = status != OPEN
    dist, prev, reached = explore(graph, sources, closed)
    if goal in dist:
        acts.append(UgvAction(tuple(path_to(prev, sources, goal)), dist[goal]))
    on_road = {act.route[0] for act in acts if len(act.route) == 1}  # PBPs on its own road
    routes: dict[int, tuple[int, ...]] = {s: (s,) for s in sources if prev[s] < 0}
    # the unknown PBPs entered from a reached junction, in PBP order and each PBP's entries' order
    unknown = (status == UNKNOWN).tolist()
    frontier = sorted((k, i, w) for w in reached if w < n for k, i in graph.entered_from(w)
                      if unknown[k])
    for k, _, w in frontier:
        node = n + k
        if node in on_road:
            continue
        route = _route(prev, routes, w)
        if goal in route:
            continue  # it would stop at its goal on the way
        acts.append(UgvAction((*route, node), dist[w] + float(graph.pbp_half[k])))
    return acts


def _route(prev: Mapping[int, int], routes: dict[int, tuple[int, ...]],
           w: int) -> tuple[int, ...]:
    """:func:`~sap.paths.path_to` ``w`` (``w`` reached), sharing the prefixes already built in
    ``routes`` (which holds the sources' own one-vertex routes)."""
    chain = []
    x = w
    while x not in routes:
        chain.append(x)
        x = prev[x]
    route = routes[x]
    for y in reversed(chain):
        route = (*route, y)
        routes[y] = route
    return route


def check_route(graph: RoadGraph, pos: UgvPos, route: list[int] | tuple[int, ...],
                status: NDArray[np.int8]) -> str | None:
    """Why ``route`` is not a legal action from ``pos`` under ``status`` (``None`` if it is).

    A legal route leaves along the UGV's current edge (or from its vertex), follows augmented
    edges, and passes only PBPs known to be open; only its last vertex may be an unknown PBP.
    The empty route is the hold action (:data:`HOLD`) and is legal anywhere.
    """
    if not route:
        return None  # the hold action: stay where it is (another robot's action ends the step)
    n = graph.n_vertices
    a, b, _ = pos
    if b < 0:
        if route[0] != a:
            return f"route starts at {route[0]}, not at the UGV's vertex {a}"
    elif route[0] not in (a, b):
        return f"route starts at {route[0]}, not at an end of the UGV's edge"
    elif not graph.has_edge(b if route[0] == a else a, route[0]):
        return f"route drives the wrong way along one-way road {a}-{b}"
    elif route[0] == b and pbp_has(n, status, b, BLOCKED):
        return "route passes a blocked PBP"
    for i, (x, y) in enumerate(itertools.pairwise(route)):
        if not graph.has_edge(x, y):
            return f"route jumps from {x} to {y}"
        if x >= n and not pbp_has(n, status, x, OPEN) and not (i == 0 and b < 0):
            return f"route passes PBP {x - n}, which is not known to be open"
    last = route[-1]
    if pbp_has(n, status, last, BLOCKED):
        return "route ends on a blocked PBP"
    if len(route) == 1 and b < 0:
        return "route goes nowhere"
    return None
