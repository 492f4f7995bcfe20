"""Exact values on small graphs: the optimal single-UGV CTP policy and the clairvoyant bound.

Both condition on solvable worlds, as the simulator does: every world in which the goal is
unreachable is discarded and the rest are reweighted.

The CTP value is a dynamic programme over beliefs.  A UGV that stands on a vertex (or an open PBP)
with belief ``b`` either drives to the goal over roads known to be open, or drives over known roads
to an endpoint ``w`` of a road with an UNKNOWN PBP ``k`` and on to ``k`` (``h_k`` = half the road):

    V(x, b) = min( d_b(x, goal),
                   min_{k, w} d_b(x, w) + h_k + q * (h_k + V(w, b + k blocked))
                                              + (1 - q) * V(k, b + k open) )

with ``q = P(k blocked | b, solvable)``.  Every policy of the midpoint model is of this form, so the
minimum is the optimum.  A one-way road's PBP is approached from its start only; PBPs that share a
hazard share one belief bit (observing one observes the group).  Distances in metres.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from sapcosim.sap.errors import TooLargeError
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.status import BLOCKED, OPEN

MAX_EXACT_UNCERTAIN = 12
MAX_EXACT_NODES = 2000  # vertices + PBPs: the solver keeps all-pairs distances per belief
MAX_CLAIRVOYANT_UNCERTAIN = 18



def _uncertain(graph: RoadGraph) -> list[int]:
    """The uncertain hazard groups (0 < p < 1), each by its first PBP."""
    return [k for k in range(graph.n_pbps)
            if 0.0 < graph.pbp_p[k] < 1.0 and graph.mates(k)[0] == k]


def _enumerate_worlds(graph: RoadGraph, unc: list[int]) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """All ``2^U`` worlds over the uncertain groups: ``(blocked (2^U, K), prior weight)``."""
    u = len(unc)
    codes = np.arange(1 << u, dtype=np.int64)
    bits = ((codes[:, None] >> np.arange(u)) & 1).astype(bool)
    blocked = np.zeros((1 << u, graph.n_pbps), dtype=bool)
    blocked[:, graph.pbp_p >= 1.0] = True
    for i, k in enumerate(unc):
        blocked[:, graph.mates(k)] = bits[:, [i]]
    p = graph.pbp_p[unc]
    weight = np.prod(np.where(bits, p, 1.0 - p), axis=1) if u else np.ones(1)
    return blocked, weight


def clairvoyant_cost(graph: RoadGraph, start: int, goal: int) -> float:
    """Expected shortest-path cost (metres) when every PBP status is known in advance."""
    unc = _uncertain(graph)
    if len(unc) > MAX_CLAIRVOYANT_UNCERTAIN:
        raise TooLargeError(f"{len(unc)} uncertain roads; clairvoyant enumeration is limited to "
                            f"{MAX_CLAIRVOYANT_UNCERTAIN}")
    blocked, weight = _enumerate_worlds(graph, unc)
    dist = BatchedPaths(graph).to_targets(blocked, [goal])[0][:, start]
    ok = np.isfinite(dist)
    if not ok.any():
        raise ValueError("the goal is unreachable in every world")
    return float((weight[ok] * dist[ok]).sum() / weight[ok].sum())


class ExactCTP:
    """Optimal expected cost of one UGV without drones, by DP over (location, belief)."""

    def __init__(self, graph: RoadGraph, goal: int) -> None:
        unc = _uncertain(graph)
        if len(unc) > MAX_EXACT_UNCERTAIN:
            raise TooLargeError(f"{len(unc)} uncertain roads; the exact CTP solver is limited to "
                                f"{MAX_EXACT_UNCERTAIN}")
        if graph.n > MAX_EXACT_NODES:
            raise TooLargeError(f"{graph.n} vertices and PBPs; the exact CTP solver keeps all-pairs "
                                f"distances and is limited to {MAX_EXACT_NODES}")
        self.graph = graph
        self.goal = goal
        self.unc = unc
        # one belief bit per uncertain hazard group, shared by the group's PBPs
        self.bit = {m: 1 << i for i, k in enumerate(unc) for m in graph.mates(k)}
        blocked, weight = _enumerate_worlds(graph, unc)
        dist = BatchedPaths(graph).to_targets(blocked, [goal])[0]
        # A world is solvable when the goal is reachable from every regular vertex we may start at;
        # conditioning uses reachability from the start (set in value()).
        self._world_dist = dist
        codes = np.zeros(len(weight), dtype=np.int64)
        for i, k in enumerate(unc):
            codes |= blocked[:, k].astype(np.int64) << i  # (groups: bit i is k's group)
        self.codes = codes
        self.weight = weight
        self._mass: dict[tuple[int, int], float] = {}
        self._dist: dict[int, NDArray[np.float64]] = {}
        self._memo: dict[tuple[int, int, int], float] = {}
        self._choice: dict[tuple[int, int, int], tuple[int, int]] = {}
        # bit of each PBP's road in a belief mask (0 for roads that are never open: p = 1)
        self._pbp_bit = np.array([self.bit.get(k, 0) for k in range(graph.n_pbps)], dtype=np.int64)

    def _known_dist(self, open_mask: int) -> NDArray[np.float64]:
        """All-pairs distances over roads known open (certain roads and opened PBPs)."""
        d = self._dist.get(open_mask)
        if d is None:
            g = self.graph  # its half-edges: certain roads, and PBP halves usable once open
            touch = g.hpbp >= 0
            usable = ~touch
            usable[touch] = (self._pbp_bit[g.hpbp[touch]] & open_mask) != 0
            mat = csr_matrix((g.hlen[usable], (g.hsrc[usable], g.hdst[usable])), shape=(g.n, g.n))
            d = shortest_path(mat, directed=True)
            self._dist[open_mask] = d
        return d

    def _prob_mass(self, open_mask: int, blocked_mask: int) -> float:
        key = (open_mask, blocked_mask)
        m = self._mass.get(key)
        if m is None:
            known = open_mask | blocked_mask
            ok = ((self.codes & known) == blocked_mask) & self._solvable
            m = float(self.weight[ok].sum())
            self._mass[key] = m
        return m

    def value(self, start: int) -> float:
        """Optimal expected cost (metres) from vertex ``start`` with nothing known."""
        self._solvable = np.isfinite(self._world_dist[:, start])
        if not self._solvable.any():
            raise ValueError("the goal is unreachable in every world")
        self._mass.clear()
        self._memo.clear()
        self._choice.clear()
        limit = sys.getrecursionlimit()
        sys.setrecursionlimit(max(limit, 10_000))
        try:
            return self._v(start, 0, 0)
        finally:
            sys.setrecursionlimit(limit)

    def _v(self, x: int, open_mask: int, blocked_mask: int) -> float:
        key = (x, open_mask, blocked_mask)
        got = self._memo.get(key)
        if got is not None:
            return got
        g = self.graph
        d = self._known_dist(open_mask)
        best: float = d[x, self.goal]
        choice = (self.goal, -1)
        mass = self._prob_mass(open_mask, blocked_mask)
        for k, bit in self.bit.items():
            if (open_mask | blocked_mask) & bit:
                continue
            m_blk = self._prob_mass(open_mask, blocked_mask | bit)
            q = m_blk / mass
            h = float(g.pbp_half[k])
            node = g.pbp_node(k)
            for w in g.entries(k):
                reach = d[x, w]
                if not math.isfinite(reach) or reach + h >= best:
                    continue
                c = reach + h
                if q > 0.0:
                    c += q * (h + self._v(w, open_mask, blocked_mask | bit))
                if q < 1.0 and c < best:
                    c += (1.0 - q) * self._v(node, open_mask | bit, blocked_mask)
                if c < best:
                    best = c
                    choice = (node, w)
        self._memo[key] = best
        self._choice[key] = choice
        return best

    def _masks(self, status: NDArray[np.int8]) -> tuple[int, int]:
        """The belief bits (open, blocked) of ``status``, a belief array over all PBPs."""
        open_mask = sum(b for k, b in self.bit.items() if status[k] == OPEN)
        blocked_mask = sum(b for k, b in self.bit.items() if status[k] == BLOCKED)
        return open_mask, blocked_mask

    def _v_deep(self, x: int, open_mask: int, blocked_mask: int) -> float:
        """:meth:`_v` with room for its recursion (one level per PBP observed)."""
        limit = sys.getrecursionlimit()
        sys.setrecursionlimit(max(limit, 10_000))
        try:
            return self._v(x, open_mask, blocked_mask)
        finally:
            sys.setrecursionlimit(limit)

    def best_action(self, x: int, status: NDArray[np.int8]) -> tuple[int, int]:
        """Optimal next target at vertex ``x`` under ``status``: ``(goal, -1)`` or ``(pbp, via)``.

        ``status`` is a belief array over all PBPs (see :mod:`sap.status`).
        """
        open_mask, blocked_mask = self._masks(status)
        self._v_deep(x, open_mask, blocked_mask)
        return self._choice[(x, open_mask, blocked_mask)]

    def value_at(self, x: int, status: NDArray[np.int8]) -> float:
        """Optimal expected cost (metres) from augmented vertex ``x`` (a vertex or an open PBP)
        under ``status``, in the worlds solvable from :meth:`value`'s start."""
        return self._v_deep(x, *self._masks(status))

    def observe_value(self, k: int, back: int, status: NDArray[np.int8]) -> float:
        """Expected cost (metres) from PBP ``k``'s midpoint, UNKNOWN under ``status``, once the
        UGV gets there from ``back``, its road's end on the UGV's side: blocked (chance ``q``) it
        drives the half back and on from ``back``; open, on from ``k``."""
        open_mask, blocked_mask = self._masks(status)
        bit = self.bit[k]
        mass = self._prob_mass(open_mask, blocked_mask)
        q = self._prob_mass(open_mask, blocked_mask | bit) / mass
        out = 0.0
        if q > 0.0:
            out += q * (float(self.graph.pbp_half[k]) + self._v_deep(back, open_mask,
                                                                     blocked_mask | bit))
        if q < 1.0:
            out += (1.0 - q) * self._v_deep(self.graph.pbp_node(k), open_mask | bit, blocked_mask)
        return out


def exact_values(graph: RoadGraph, start: int, goal: int) -> dict[str, float]:
    """``{"exact_ctp": ..., "clairvoyant": ...}`` in metres for one UGV from ``start`` to ``goal``."""
    return {"exact_ctp": ExactCTP(graph, goal).value(start),
            "clairvoyant": clairvoyant_cost(graph, start, goal)}
