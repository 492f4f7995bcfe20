"""The planning graph: the road network, with one PBP per uncertain road.

Every road ``e = (u, v)`` with blocking probability ``p_e > 0`` gets a possible blocking point (PBP)
at its midpoint.  The PBP becomes a vertex of the *augmented* graph, and the road is split into two
halves of length ``L_e / 2`` around it.  Regular vertices are numbered ``0 .. n-1`` and PBP vertices
``n .. n+K-1``, so PBP ``k`` is augmented vertex ``n + k``.  Roads are two-way unless a scenario
marks one one-way.  A one-way road ``u -> v`` with a PBP has the arcs ``u <-> PBP`` (a UGV on the
first half may reverse to ``u``, the junction it entered from) and ``PBP -> v``.  PBPs of roads
that share a hazard (:attr:`sap.scenario.Edge.hazard`) form one *group*: one status, blocked or
open together, all observed when one is (:meth:`RoadGraph.mates`).

All lengths are in metres, coordinates in metres in a planar frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.errors import InputError, ScenarioError
from sapcosim.sap.scenario import Scenario
from sapcosim.sap.status import BLOCKED, UNKNOWN


@dataclass
class RoadGraph:
    """The augmented road graph a planner reasons over.

    Attributes:
        n_vertices: number of regular vertices (intersections).
        n_pbps: number of PBPs ``K``.
        xy: ``(n + K, 2)`` coordinates in metres; a PBP sits at its road's geometric midpoint.
        adj: for every augmented vertex, a list of ``(neighbour, length_m)``.
        pbp_ends: ``(K, 2)`` the regular endpoints ``(u, v)`` of each PBP's road.
        pbp_p: ``(K,)`` blocking probability of each PBP.
        pbp_half: ``(K,)`` half the road length (metres): the distance from an endpoint to the PBP.
        hsrc, hdst, hlen, hpbp: the directed half-edges (both directions of every augmented edge),
            sorted by destination; ``hpbp`` is the PBP index an edge touches, or -1.
        road_of_pbp: index in ``Scenario.edges`` of each PBP's road.
        directed: True if some road is one-way; ``adj`` and the half-edges then hold only the
            directions that may be driven.
        pbp_oneway: ``(K,)`` whether each PBP's road is one-way (entered only from ``u``).
        pbp_group: ``(K,)`` the hazard group of each PBP, numbered by first PBP; a PBP whose road
            shares no hazard is a group of its own (then ``pbp_group[k] == k`` throughout).
        n_groups: number of groups ``G``; ``grouped`` is True when ``G < K``.
    """

    n_vertices: int
    n_pbps: int
    xy: NDArray[np.float64]
    adj: list[list[tuple[int, float]]]
    pbp_ends: NDArray[np.int64]
    pbp_p: NDArray[np.float64]
    pbp_half: NDArray[np.float64]
    hsrc: NDArray[np.int64]
    hdst: NDArray[np.int64]
    hlen: NDArray[np.float64]
    hpbp: NDArray[np.int64]
    road_of_pbp: list[int] = field(default_factory=list)
    directed: bool = False
    pbp_oneway: NDArray[np.bool_] = field(default_factory=lambda: np.zeros(0, dtype=bool))
    pbp_group: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    n_groups: int = 0
    _mates: list[list[int]] = field(default_factory=list, repr=False)
    #: each PBP's entry of ``_mates`` (a list indexed by PBP, read in the search's inner loops)
    _pbp_mates: list[list[int]] = field(default_factory=list, repr=False)
    _entries: list[list[int]] = field(default_factory=list, repr=False)
    _entered: list[list[tuple[int, int]]] = field(default_factory=list, repr=False)
    _elen: dict[tuple[int, int], float] = field(default_factory=dict, repr=False)
    _arcs: set[tuple[int, int]] = field(default_factory=set, repr=False)
    _points: list[tuple[float, float]] = field(default_factory=list, repr=False, compare=False)

    @property
    def n(self) -> int:
        """Number of augmented vertices (regular vertices plus PBPs)."""
        return self.n_vertices + self.n_pbps

    def pbp_index(self, node: int) -> int:
        """PBP index ``k`` of augmented vertex ``node`` (or -1 for a regular vertex)."""
        return node - self.n_vertices if node >= self.n_vertices else -1

    def pbp_node(self, k: int) -> int:
        """Augmented vertex of PBP ``k`` (``n_vertices + k``)."""
        return self.n_vertices + k

    @property
    def grouped(self) -> bool:
        """Whether some PBPs share a hazard group."""
        return self.n_groups < self.n_pbps

    @property
    def group_p(self) -> NDArray[np.float64]:
        """``(G,)`` blocking probability of each hazard group."""
        return self.pbp_p[[m[0] for m in self._mates]]

    def mates(self, k: int) -> list[int]:
        """The PBPs of PBP ``k``'s hazard group, ``k`` included, in increasing order."""
        return self._group_mates()[k]

    def _group_mates(self) -> list[list[int]]:
        """Each PBP's :meth:`mates` (built on first use)."""
        if len(self._pbp_mates) != self.n_pbps:
            self._pbp_mates = [self._mates[g] for g in self.pbp_group.tolist()]
        return self._pbp_mates

    def with_mates(self, pbps: list[int]) -> list[int]:
        """``pbps`` and the other PBPs of their groups, sorted (``pbps`` sorted if no groups)."""
        if not self.grouped:
            return sorted(pbps)
        mates = self._group_mates()
        if len(pbps) == 1:  # the common case in a search: one PBP observed
            return list(mates[pbps[0]])
        return sorted({m for k in pbps for m in mates[k]})

    def points(self) -> list[tuple[float, float]]:
        """:attr:`xy` as a list of ``(x, y)`` floats (metres), read where scalars are read one at a
        time; made on first use, so :attr:`xy` must not change after a planner has used it."""
        if len(self._points) != len(self.xy):
            self._points = [(float(x), float(y)) for x, y in self.xy.tolist()]
        return self._points

    def entries(self, k: int) -> list[int]:
        """The road ends from which a UGV may drive onto PBP ``k`` (``u`` only on a one-way road)."""
        if len(self._entries) != self.n_pbps:  # built once (the tree asks for it per action)
            self._entries = [[int(u)] if one else [int(u), int(v)]
                             for (u, v), one in zip(self.pbp_ends, self.pbp_oneway, strict=True)]
        return self._entries[k]

    def entered_from(self, w: int) -> list[tuple[int, int]]:
        """``(k, i)`` for every PBP ``k`` whose :meth:`entries` ``[i]`` is vertex ``w``."""
        if len(self._entered) != self.n_vertices:  # built once
            entered: list[list[tuple[int, int]]] = [[] for _ in range(self.n_vertices)]
            for k in range(self.n_pbps):
                for i, u in enumerate(self.entries(k)):
                    entered[u].append((k, i))
            self._entered = entered
        return self._entered[w]

    def length(self, a: int, b: int) -> float:
        """Length in metres of the augmented edge ``a``-``b`` (either direction)."""
        return self._elen[(a, b)]

    def has_edge(self, a: int, b: int) -> bool:
        """Whether ``a -> b`` may be driven."""
        return (a, b) in self._arcs

    def initial_status(self) -> NDArray[np.int8]:
        """Belief at the start: p = 1 roads are known blocked, all other PBPs unknown."""
        status = np.full(self.n_pbps, UNKNOWN, dtype=np.int8)
        status[self.pbp_p >= 1.0] = BLOCKED
        return status


def build_graph(scn: Scenario) -> RoadGraph:
    """Build the augmented planning graph of a validated scenario."""
    if not isinstance(scn, Scenario):
        raise InputError("build_graph takes a sap.Scenario; for a networkx graph use "
                         "sap.Problem.from_networkx(G, ugvs=[(start, goal)]) (its .graph)")
    n = len(scn.node_ids)
    pbp_roads = [i for i, e in enumerate(scn.edges) if e.p > 0.0]
    # hazard groups numbered by their first PBP
    group_of: dict[str, int] = {}
    pbp_group = np.zeros(len(pbp_roads), dtype=np.int64)
    mates: list[list[int]] = []
    for k, i in enumerate(pbp_roads):
        name = scn.edges[i].hazard
        g = group_of.setdefault(name, len(mates)) if name else len(mates)
        if g == len(mates):
            mates.append([])
        mates[g].append(k)
        pbp_group[k] = g
        if name and scn.edges[pbp_roads[mates[g][0]]].p != scn.edges[i].p:
            raise ScenarioError(f"edge #{i}: hazard {name!r} has two values of p")
    k_count = len(pbp_roads)
    xy = np.zeros((n + k_count, 2))
    xy[:n] = scn.xy
    adj: list[list[tuple[int, float]]] = [[] for _ in range(n + k_count)]
    elen: dict[tuple[int, int], float] = {}
    arcs: set[tuple[int, int]] = set()
    pbp_ends = np.zeros((k_count, 2), dtype=np.int64)
    pbp_p = np.zeros(k_count)
    pbp_half = np.zeros(k_count)

    def link(a: int, b: int, length: float, oneway: bool = False) -> None:
        adj[a].append((b, length))
        arcs.add((a, b))
        if not oneway:
            adj[b].append((a, length))
            arcs.add((b, a))
        elen[(a, b)] = length
        elen[(b, a)] = length

    k = 0
    for e in scn.edges:
        if e.p > 0.0:
            node = n + k
            xy[node] = 0.5 * (scn.xy[e.u] + scn.xy[e.v])
            pbp_ends[k] = (e.u, e.v)
            pbp_p[k] = e.p
            pbp_half[k] = 0.5 * e.length
            link(e.u, node, 0.5 * e.length)  # reversing to u is allowed on a one-way road too
            link(node, e.v, 0.5 * e.length, e.oneway)
            k += 1
        else:
            link(e.u, e.v, e.length, e.oneway)

    src, dst, hl, hp = [], [], [], []
    for a in range(n + k_count):
        for b, length in adj[a]:
            src.append(a)
            dst.append(b)
            hl.append(length)
            touch = a if a >= n else (b if b >= n else -1)
            hp.append(touch - n if touch >= 0 else -1)
    order = np.argsort(np.asarray(dst, dtype=np.int64), kind="stable")
    return RoadGraph(
        n_vertices=n,
        n_pbps=k_count,
        xy=xy,
        adj=adj,
        pbp_ends=pbp_ends,
        pbp_p=pbp_p,
        pbp_half=pbp_half,
        hsrc=np.asarray(src, dtype=np.int64)[order],
        hdst=np.asarray(dst, dtype=np.int64)[order],
        hlen=np.asarray(hl, dtype=float)[order],
        hpbp=np.asarray(hp, dtype=np.int64)[order],
        road_of_pbp=pbp_roads,
        directed=any(e.oneway for e in scn.edges),
        pbp_oneway=np.array([scn.edges[i].oneway for i in pbp_roads], dtype=bool),
        pbp_group=pbp_group,
        n_groups=len(mates),
        _mates=mates,
        _elen=elen,
        _arcs=arcs,
    )
