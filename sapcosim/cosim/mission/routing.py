"""The one mapping between the planning graph and the SUMO network (no SUMO needed).

Planning routes are lists of augmented vertices; SUMO routes are lists of edge ids.  A
:class:`Router` turns a UGV's SUMO position into its planning position, a planner route into SUMO
legs, and fills the gaps between legs with detours over roads known to be safe.  Lane lengths (m)
come from ``lane_length`` (in a mission: libsumo's, so that they are SUMO's own numbers).
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Callable

import numpy as np

from sapcosim.networks.sumo_net import NetGraph
from sapcosim.sap.status import BLOCKED, OPEN, UgvPos
from sapcosim.sap.transition import settle

POS_TOL = 0.05  # m: a UGV this close to a PBP's midpoint has reached it
#: metres of road a detour may add to make a turn the junction does not offer (:meth:`Router.connect`):
#: about the width of a large junction.  Longer ones, up to 2.4 km on the shared districts (a
#: U-turn at a clustered junction of Helsinki's Mannerheimintie), are not taken: the UGV makes the
#: turn itself, as the planning graph, which has no turn restrictions, assumes
TURN_DETOUR_MAX_M = 50.0
#: the version of the co-simulation's rules that decide a mission's result, recorded by batch
#: folders (``cosim_rules`` in ``batch.json``) so that rows of other rules are never mixed: 1 until
#: 2026-12-24 (any detour for a turn the junction does not offer), 2 since (:data:`TURN_DETOUR_MAX_M`),
#: 3 since later that day (a UGV that waits to turn back straight onto a closed lane of a few metres
#: over the short other side of its road sees it closed: it waited for good before, a gridlock),
#: 4 since 2026-12-25 (traffic that stands behind a UGV reversing up a one-way road gives up after
#: ``background_stuck_s``, as in any jam: each waited for the other for good before, a gridlock)
COSIM_RULES = 4


class Router:
    """Graph <-> SUMO mapping of the network ``ng``; ``status`` arguments are the belief's PBP
    statuses (``(K,)`` UNKNOWN / OPEN / BLOCKED)."""

    def __init__(self, ng: NetGraph, lane_length: Callable[[str], float]) -> None:
        self.ng = ng
        self.g = ng.graph
        self._lane_length = lane_length
        self._lengths: dict[str, float] = {}
        self._road_pbp = {int(r): k for k, r in enumerate(self.g.road_of_pbp)}
        self._pair: dict[tuple[int, int], list[str]] = {}
        for road, e in zip(ng.roads, ng.scenario.edges, strict=True):
            if e.p > 0.0:
                continue  # a PBP road is driven through its PBP vertex (pbp_edge)
            self._pair[(e.u, e.v)] = road.fwd_edges
            if not e.oneway:
                self._pair[(e.v, e.u)] = road.rev_edges

    # ------------------------------------------------------------------ names and lanes

    def length(self, lane: str) -> float:
        """Length of a lane (m), asked once."""
        if lane not in self._lengths:
            self._lengths[lane] = self._lane_length(lane)
        return self._lengths[lane]

    def lane(self, edge: str) -> str:
        """The lane a UGV drives on ``edge``."""
        return self.ng.passenger_lane.get(edge, f"{edge}_0")

    def lane_index(self, edge: str) -> int:
        """Index of :meth:`lane` on its edge."""
        return int(self.lane(edge).rsplit("_", 1)[1])

    def pbp_of_road(self, road: int) -> int:
        """The PBP on road ``road`` (-1: a certain road)."""
        return self._road_pbp.get(road, -1)

    def pbp_name(self, k: int) -> str:
        """PBP ``k``'s name: the SUMO id of its road's forward edge."""
        return self.ng.roads[int(self.g.road_of_pbp[k])].fwd

    def pbp_edges(self, k: int) -> tuple[str, str]:
        """Both SUMO edges of PBP ``k``'s road (forward, reverse; "" on a one-way road)."""
        road = self.ng.roads[int(self.g.road_of_pbp[k])]
        return road.fwd, road.rev

    def opposite(self, edge: str) -> str:
        """The SUMO edge beside ``edge`` in the opposite direction ("" on a one-way road)."""
        slot = self.ng.edge_road[edge]
        road = self.ng.roads[slot.road]
        other = road.rev_edges if slot.forward else road.fwd_edges
        return other[len(other) - 1 - slot.index] if other else ""

    def road_edges(self, a: int, b: int) -> list[str]:
        """SUMO edge ids that drive the road between regular vertices ``a`` -> ``b``."""
        return self._pair[(a, b)]

    def pbp_edge(self, k: int, from_vertex: int) -> str:
        """SUMO edge of PBP ``k``'s road (always a single edge) driven away from ``from_vertex``
        ("" from the end of a one-way road)."""
        road = self.ng.roads[int(self.g.road_of_pbp[k])]
        e = self.ng.scenario.edges[int(self.g.road_of_pbp[k])]
        return road.fwd if from_vertex == e.u else road.rev

    def xy(self, v: int) -> tuple[float, float]:
        """Coordinates of augmented vertex ``v`` (m)."""
        return float(self.g.xy[v, 0]), float(self.g.xy[v, 1])

    # ------------------------------------------------------------------ SUMO -> graph

    def position(self, edge: str, frac: float, status: np.ndarray, barrier_offset_m: float) -> UgvPos:
        """The planning position of a UGV ``frac`` (0..1) along the UGV lane of ``edge``.

        A UGV between a blocked PBP's midpoint and its lane's barrier (``barrier_offset_m`` past
        it) is still on its own side.
        """
        slot = self.ng.edge_road[edge]
        road = self.ng.roads[slot.road]
        e = self.ng.scenario.edges[slot.road]
        x, y = (e.u, e.v) if slot.forward else (e.v, e.u)
        along = slot.offset + frac * self.length(self.lane(edge))
        total = road.len_fwd if slot.forward else road.len_rev
        d = min(along / total, 1.0) * e.length
        k = self.pbp_of_road(slot.road)
        if k < 0:
            pos: UgvPos = (x, y, d)
        else:
            node = self.g.n_vertices + k
            half = self.g.pbp_half[k]
            if status[k] == BLOCKED and half < d <= half + barrier_offset_m:
                d = half  # between the midpoint and its lane's barrier: still on its own side
                # (a UGV turned back is placed beyond the opposite lane's barrier, further on)
            pos = (x, node, min(d, half)) if d <= half + POS_TOL else (node, y, d - half)
        return settle(self.g, pos, status)

    # ------------------------------------------------------------------ graph -> SUMO

    def edges_of(self, p: int, q: int) -> list[str]:
        """SUMO edges that realise the augmented move ``p -> q``."""
        n = self.g.n_vertices
        if p < n and q < n:
            return self.road_edges(p, q)
        if q >= n:
            return [self.pbp_edge(q - n, p)]
        u, v = self.g.pbp_ends[p - n]
        if self.g.pbp_oneway[p - n] and q == u:
            return []  # reversing to a one-way road's start: no SUMO edge (see reverses)
        return [self.pbp_edge(p - n, int(u) if q == v else int(v))]

    def reverses(self, pos: UgvPos, route: list[int]) -> bool:
        """Whether ``route`` from ``pos`` starts by reversing up a one-way road with a PBP to the
        junction the UGV entered it from (a move no SUMO edge makes)."""
        a, b, _ = pos
        full = [b if route[0] == a else a, *route] if b >= 0 else list(route)
        n = self.g.n_vertices
        if len(full) < 2 or full[0] < n or not self.g.pbp_oneway[full[0] - n]:
            return False
        return full[1] == int(self.g.pbp_ends[full[0] - n][0])

    def legs(self, pos: UgvPos, route: list[int]) -> tuple[list[str], int]:
        """SUMO edges of a planner route from ``pos`` and the PBP it ends at (-1: a vertex)."""
        a, b, _ = pos
        full = list(route)
        if b >= 0:
            full = [b if route[0] == a else a, *route]
        legs: list[str] = []
        for p, q in itertools.pairwise(full):
            for e in self.edges_of(p, q):
                if not legs or legs[-1] != e:
                    legs.append(e)
        last = full[-1]
        return legs, (last - self.g.n_vertices if last >= self.g.n_vertices else -1)

    def connect(self, legs: list[str], status: np.ndarray) -> tuple[list[str], list[str] | None]:
        """Fill each gap between consecutive legs with the shortest connected detour over roads
        that are known to be safe (no unknown or blocked PBP).

        A gap at a junction (a turn it does not offer, e.g. a banned turn or a missing U-turn) is
        filled only by a detour that adds at most :data:`TURN_DETOUR_MAX_M` metres; where there is
        none, the route stops at the end of the leg before the gap and the rest is returned: the
        UGV makes that turn itself (a :class:`~cosim.mission.ugv.Hop`), as the planning graph,
        which has no turn restrictions, assumes.  A gap between legs that do not meet at one
        junction takes any detour (and a hop where there is none).
        """
        out = [legs[0]]
        for i, nxt in enumerate(legs[1:], start=1):
            cur = out[-1]
            if nxt in self.ng.successors.get(cur, ()):
                out.append(nxt)
                continue
            at_junction = self.ng.edge_to.get(cur) == self.ng.edge_from.get(nxt, "")
            detour = self.detour(cur, nxt, status, TURN_DETOUR_MAX_M if at_junction else math.inf)
            if detour is None:
                return out, legs[i:]
            out += detour[1:]
        return out, None

    def safe(self, edge: str, status: np.ndarray) -> bool:
        """Whether ``edge`` is a planning-graph edge known to be passable."""
        hit = self.ng.edge_road.get(edge)
        if hit is None:
            return False
        k = self.pbp_of_road(hit.road)
        return k < 0 or status[k] == OPEN

    def detour(self, src: str, dst: str, status: np.ndarray,
               max_extra_m: float = math.inf) -> list[str] | None:
        """Shortest chain of connected edges ``src`` ... ``dst`` over safe edges whose edges
        between the two add at most ``max_extra_m`` metres (None: none)."""
        dist = {src: 0.0}
        prev: dict[str, str] = {}
        heap = [(0.0, src)]
        bound = max_extra_m + self.length(self.lane(dst))
        while heap:
            d, e = heapq.heappop(heap)
            if d > bound:
                return None
            if e == dst:
                path = [e]
                while path[-1] != src:
                    path.append(prev[path[-1]])
                return path[::-1]
            if d > dist[e]:
                continue
            for f in self.ng.successors.get(e, ()):
                if f not in self.ng.edge_road or (f != dst and not self.safe(f, status)):
                    continue  # never over edges the planner does not know (skipped parallels)
                nd = d + self.length(self.lane(f))
                if nd < dist.get(f, math.inf):
                    dist[f] = nd
                    prev[f] = e
                    heapq.heappush(heap, (nd, f))
        return None
