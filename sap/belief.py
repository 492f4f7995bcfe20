"""The belief state: status of every PBP and the positions of all robots.

A PBP is UNKNOWN, OPEN or BLOCKED.  A UGV position is ``(a, b, d)``: the robot is ``d`` metres from
augmented vertex ``a`` along the augmented edge ``a``-``b``; ``b = -1`` (and ``d = 0``) means it stands
on vertex ``a``.  A UGV standing at a blocked PBP ``b`` keeps ``(a, b, L)`` so that it remembers the
side it came from: it can only go back to ``a``.  A UAV position is a point ``(x, y)`` in metres.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from sap.graph import RoadGraph

UNKNOWN = 0
OPEN = 1
BLOCKED = 2

UgvPos = tuple[int, int, float]

EPS = 1e-9


def at_node(node: int) -> UgvPos:
    return (node, -1, 0.0)


@dataclass
class TeamState:
    """Shared belief of the team (lossless communication).

    Attributes:
        status: ``(K,)`` int8, UNKNOWN / OPEN / BLOCKED per PBP.
        ugv_pos: one :data:`UgvPos` per UGV.
        ugv_goal: goal vertex of each UGV.
        ugv_done: whether each UGV has reached its goal.
        uav_xy: one ``(x, y)`` per UAV, metres.
    """

    status: np.ndarray
    ugv_pos: list[UgvPos]
    ugv_goal: list[int]
    ugv_done: list[bool]
    uav_xy: list[tuple[float, float]]

    def copy(self) -> TeamState:
        return TeamState(self.status.copy(), list(self.ugv_pos), list(self.ugv_goal),
                         list(self.ugv_done), list(self.uav_xy))

    @property
    def all_done(self) -> bool:
        return all(self.ugv_done)


def initial_state(graph: RoadGraph, ugvs: list[tuple[int, int]], uav_starts: list[int]) -> TeamState:
    return TeamState(
        status=graph.initial_status(),
        ugv_pos=[at_node(s) for s, _ in ugvs],
        ugv_goal=[g for _, g in ugvs],
        ugv_done=[s == g for s, g in ugvs],
        uav_xy=[(float(graph.xy[s, 0]), float(graph.xy[s, 1])) for s in uav_starts],
    )


def route_length(graph: RoadGraph, pos: UgvPos, route: list[int]) -> float:
    """Metres from ``pos`` along ``route`` to its last vertex.

    ``route[0]`` is the vertex the UGV stands on, or the end of its current edge it heads to.
    """
    a, b, d = pos
    total = 0.0 if b < 0 else d if route[0] == a else graph.length(a, b) - d
    for x, y in itertools.pairwise(route):
        total += graph.length(x, y)
    return total


def advance_route(graph: RoadGraph, pos: UgvPos, route: list[int], dist: float) -> UgvPos:
    """Position after driving ``dist`` metres from ``pos`` along ``route`` (never past its end)."""
    a, b, d = pos
    if b >= 0:
        if route[0] == a:
            if dist < d - EPS:
                return (a, b, d - dist)
            dist -= d
        else:
            rest = graph.length(a, b) - d
            if dist < rest - EPS:
                return (a, b, d + dist)
            dist -= rest
    for x, y in itertools.pairwise(route):
        length = graph.length(x, y)
        if dist < length - EPS:
            return (x, y, max(dist, 0.0))
        dist -= length
    if len(route) >= 2:
        return (route[-2], route[-1], graph.length(route[-2], route[-1]))
    if b >= 0:
        return (a, b, 0.0) if route[0] == a else (a, b, graph.length(a, b))
    return at_node(route[-1])


def settle(graph: RoadGraph, pos: UgvPos, status: np.ndarray) -> UgvPos:
    """Normalise a position that sits on a vertex; a blocked PBP keeps its side."""
    a, b, d = pos
    if b < 0:
        return pos
    if d <= EPS:
        return at_node(a)
    if d >= graph.length(a, b) - EPS:
        if b >= graph.n_vertices and status[b - graph.n_vertices] == BLOCKED:
            return (a, b, graph.length(a, b))
        return at_node(b)
    return pos


def ugv_xy(graph: RoadGraph, pos: UgvPos) -> tuple[float, float]:
    """Planar coordinates (metres) of a UGV, interpolated along straight augmented edges."""
    a, b, d = pos
    if b < 0:
        return float(graph.xy[a, 0]), float(graph.xy[a, 1])
    f = d / graph.length(a, b)
    p = (1.0 - f) * graph.xy[a] + f * graph.xy[b]
    return float(p[0]), float(p[1])
