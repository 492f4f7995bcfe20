"""Divided roads: the two one-way carriageways of one physical road, found by their geometry.

A divided road (a dual-carriageway bridge or arterial) is mapped as two one-way edges in opposite
directions, side by side.  For the hazard they are one road: a collapsed bridge closes both.  Two
one-way edges are carriageways of one road when they run in opposite directions (the angle between
their start-to-end directions is at least 150 degrees), their midpoints are at most
:data:`MAX_GAP_M` apart, their lengths differ by at most a factor 2, and each is the other's
nearest such edge.  Units: metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

MAX_GAP_M = 40.0  # m: the farthest apart the midpoints of two carriageways of one road may be
MIN_COS = -0.866  # cos 150 deg: the carriageways run in opposite directions
MAX_LENGTH_RATIO = 2.0


@dataclass(frozen=True)
class Carriageway:
    """A one-way edge: its id, its start and end points and its midpoint (metres), its length (m)."""

    edge: str
    start: tuple[float, float]
    end: tuple[float, float]
    mid: tuple[float, float]
    length: float


def pair_carriageways(ways: list[Carriageway]) -> list[tuple[str, str]]:
    """Mutually nearest pairs of carriageways of one divided road, each pair sorted by edge id,
    the list sorted too."""
    if len(ways) < 2:
        return []
    mid = np.array([w.mid for w in ways], dtype=float)
    vec = np.array([(w.end[0] - w.start[0], w.end[1] - w.start[1]) for w in ways], dtype=float)
    norm = np.hypot(vec[:, 0], vec[:, 1])
    unit = vec / np.maximum(norm, 1e-9)[:, None]
    length = np.array([w.length for w in ways], dtype=float)
    tree = cKDTree(mid)
    best = np.full(len(ways), -1)
    for i, near in enumerate(tree.query_ball_point(mid, MAX_GAP_M)):
        cands = [j for j in near if j != i and norm[i] > 0 and norm[j] > 0
                 and float(unit[i] @ unit[j]) <= MIN_COS
                 and max(length[i], length[j]) <= MAX_LENGTH_RATIO * min(length[i], length[j])]
        if cands:
            best[i] = min(cands, key=lambda j: (float(np.hypot(*(mid[j] - mid[i]))), ways[j].edge))
    pairs = {tuple(sorted((ways[i].edge, ways[j].edge))) for i, j in enumerate(best)
             if j >= 0 and best[j] == i}
    return sorted((a, b) for a, b in pairs)


def hazard_name(pair: tuple[str, str]) -> str:
    """The shared hazard id of a pair of carriageways (both edge ids)."""
    return f"{pair[0]}|{pair[1]}"
