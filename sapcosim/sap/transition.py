"""Robot motion: a UGV's kinematics along a route, and the SAP transition model (paper Eq. 2-5).

The kinematics (:func:`route_length`, :func:`advance_route`, :func:`settle`, :func:`ugv_xy`) move
one UGV along a route of augmented vertices (positions: :mod:`sap.status`); the transition model,
shared by the tree search and the graph simulator, runs a joint action of the whole team.

Every robot starts its high-level action from where it is.  The joint action lasts until the first
robot finishes (``T' = min_sigma T(b, sigma)``); all others are advanced by ``T'`` along their
actions.  A finisher that reaches an UNKNOWN PBP makes a new observation (of its whole hazard group);
the caller then branches (tree) or reads the true world (simulator) and every robot is re-planned.

Units: metres, seconds, metres per second.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.status import BLOCKED, UNKNOWN, UgvPos, at_node, pbp_has

#: a UAV position, metres
XY = tuple[float, float]
#: a UGV route: augmented vertices (see :func:`route_length`)
Route = list[int] | tuple[int, ...]

EPS = 1e-9


def route_length(graph: RoadGraph, pos: UgvPos, route: Route) -> float:
    """Metres from ``pos`` along ``route`` to its last vertex.

    ``route[0]`` is the vertex the UGV stands on, or the end of its current edge it heads to.
    """
    a, b, d = pos
    total = 0.0 if b < 0 else d if route[0] == a else graph.length(a, b) - d
    for x, y in itertools.pairwise(route):
        total += graph.length(x, y)
    return total


def advance_route(graph: RoadGraph, pos: UgvPos, route: Route, dist: float) -> UgvPos:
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


def settle(graph: RoadGraph, pos: UgvPos, status: NDArray[np.int8]) -> UgvPos:
    """Normalise a position that sits on a vertex; a blocked PBP keeps its side."""
    a, b, d = pos
    if b < 0:
        return pos
    if d <= EPS:
        return at_node(a)
    if d >= graph.length(a, b) - EPS:
        if pbp_has(graph.n_vertices, status, b, BLOCKED):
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


@dataclass
class Step:
    """Outcome of running one joint action to its first finisher.

    Attributes:
        dt: duration ``T'`` in seconds.
        ugv_pos: UGV positions after ``dt`` (finishers exactly at their targets, not yet settled).
        uav_xy: UAV positions after ``dt``.
        moved: metres driven by each UGV during the step.
        held: seconds each UGV held in place during the step (the empty route; 0 otherwise).
        reveal: PBPs that finishers reached while UNKNOWN, with the other PBPs of their hazard
            groups, in increasing order.
        uav_arrived: for each UAV, the PBP it reached at the end of the step, or -1.
    """

    dt: float
    ugv_pos: list[UgvPos]
    uav_xy: list[XY]
    moved: list[float]
    reveal: list[int]
    uav_arrived: list[int]
    held: list[float]


def joint_step(graph: RoadGraph, status: NDArray[np.int8], ugv_pos: list[UgvPos],
               ugv_routes: Sequence[Route | None], uav_xy: list[XY],
               uav_targets: Sequence[int | None],
               ugv_speed: float, uav_speed: float) -> Step:
    """Advance every robot until the first one completes its action (``None``: no action).

    A UGV's action is a route (see :mod:`sap.actions`; the empty route holds it where it is until
    another robot finishes), a UAV's the index of the PBP it flies to in a straight line;
    ``ugv_speed`` and ``uav_speed`` in m/s.  Raises ValueError when no robot has an action other
    than holding.
    """
    times: list[float] = []
    rem_ugv: list[float] = []
    for pos, route in zip(ugv_pos, ugv_routes, strict=True):
        r = route_length(graph, pos, route) if route else math.inf
        rem_ugv.append(r)
        times.append(r / ugv_speed)
    rem_uav: list[float] = []
    pxy = graph.points()
    nv = graph.n_vertices
    for (x, y), tgt in zip(uav_xy, uav_targets, strict=True):
        if tgt is None:
            r = math.inf
        else:
            tx, ty = pxy[nv + tgt]
            r = math.hypot(tx - x, ty - y)
        rem_uav.append(r)
        times.append(r / uav_speed)
    dt = min(times) if times else math.inf
    if not math.isfinite(dt):
        raise ValueError("no robot has an action")
    reveal: set[int] = set()
    new_ugv: list[UgvPos] = []
    moved: list[float] = []
    held: list[float] = []
    for pos, route, r in zip(ugv_pos, ugv_routes, rem_ugv, strict=True):
        held.append(dt if route is not None and not route else 0.0)
        if not route:
            new_ugv.append(pos)
            moved.append(0.0)
            continue
        step = ugv_speed * dt
        if r / ugv_speed <= dt + EPS:
            step = r
            tgt = route[-1]
            if pbp_has(nv, status, tgt, UNKNOWN):
                reveal.add(tgt - nv)
        new_ugv.append(advance_route(graph, pos, route, step))
        moved.append(step)
    new_uav: list[XY] = []
    arrived: list[int] = []
    for (x, y), tgt, r in zip(uav_xy, uav_targets, rem_uav, strict=True):
        if tgt is None:
            new_uav.append((x, y))
            arrived.append(-1)
            continue
        tx, ty = pxy[nv + tgt]
        if r / uav_speed <= dt + EPS:
            new_uav.append((tx, ty))
            arrived.append(tgt)
            if status[tgt] == UNKNOWN:
                reveal.add(tgt)
        else:
            f = uav_speed * dt / r
            new_uav.append((x + f * (tx - x), y + f * (ty - y)))
            arrived.append(-1)
    return Step(dt, new_ugv, new_uav, moved, graph.with_mates(list(reveal)), arrived, held)


def settle_team(graph: RoadGraph, status: NDArray[np.int8], ugv_pos: list[UgvPos],
                goals: list[int], done: list[bool]) -> tuple[list[UgvPos], list[bool]]:
    """Settle positions after the observations are applied; a UGV on its goal is done."""
    out_pos: list[UgvPos] = []
    out_done: list[bool] = []
    for pos, goal, was in zip(ugv_pos, goals, done, strict=True):
        p = settle(graph, pos, status)
        out_pos.append(p)
        out_done.append(was or p == at_node(goal))
    return out_pos, out_done
