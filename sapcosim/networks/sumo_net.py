"""A SUMO network read as a planning problem (:class:`NetGraph`, sumolib in).

Junctions are vertices; every *road* (a SUMO edge that a passenger car may use, together with its
opposite edge if there is one) is a graph edge whose length is the lane length (metres) and whose
PBP sits at the lane's midpoint.  An edge without an opposite is a one-way road; it may carry a
PBP too (a UGV turned back there reverses to the junction it entered from).  Edges with the same
``pbp.hazard`` share one PBP status (the carriageways of a divided road; the group's p is the
highest of its ``pbp.p``).  Parallel edges between the same two junctions keep only the shortest.
A network in which no edge has ``pbp.p`` gets the hazard of :func:`seeded_hazard` over its
physical roads, the two carriageways of a divided road (:mod:`networks.carriageways`) counting as
one.  A malformed file
raises :class:`~networks.sumo_tools.NetworkError` with one line naming the element, never a sumolib
traceback (:mod:`networks.net_check`).
"""

from __future__ import annotations

import gc
import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from numpy.typing import NDArray

from sapcosim.networks.carriageways import Carriageway, hazard_name, pair_carriageways
from sapcosim.networks.net_check import check_net_file
from sapcosim.networks.sumo_tools import (
    GOALS_PARAM,
    HAZARD_PARAM,
    PBP_PARAM,
    STARTS_PARAM,
    VCLASS,
    NetworkError,
)
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.scenario import Edge, Scenario

UNCERTAIN_SHARE_DEN = 4  # a network without pbp.p: 1 in 4 of its roads uncertain
#: version of the rules that give a network its hazard (the default hazard, OSM imports); bumped
#: when they change, so that a batch folder never mixes rows made under two of them.  2: one-way
#: roads may be uncertain, a divided road's carriageways share one hazard, the default hazard is
#: drawn per road before degree-2 junctions are merged.
HAZARD_RULES = 2

# --------------------------------------------------------------------------------------------
# .net.xml -> planning graph


@dataclass
class Road:
    """One planning-graph road from junction u to v: a chain of SUMO edges and its opposite chain.

    A road is one SUMO edge, or several when junctions where nothing but the road itself meets
    (degree 2, certain roads) are merged away.

    Attributes:
        fwd_edges: SUMO edge ids driving u -> v, in order; ``fwd`` is the first.
        rev_edges: SUMO edge ids driving v -> u, in order (empty for a one-way road).
        len_fwd, len_rev: lane lengths summed along each chain (metres).
        p: blocking probability of the road's PBP (0 = certain; only single-edge roads have one).
        hazard: the hazard it shares with other roads ("" = its own; see ``pbp.hazard``).
    """

    fwd_edges: list[str]
    rev_edges: list[str]
    len_fwd: float
    len_rev: float
    p: float
    hazard: str = ""

    @property
    def fwd(self) -> str:
        """The first SUMO edge driving u -> v."""
        return self.fwd_edges[0]

    @property
    def rev(self) -> str:
        """The first SUMO edge driving v -> u ("" on a one-way road)."""
        return self.rev_edges[0] if self.rev_edges else ""

    @property
    def oneway(self) -> bool:
        """True when the road has no opposite chain."""
        return not self.rev_edges


@dataclass
class EdgeSlot:
    """Where a SUMO edge lies on its road: the road, the direction, the index in that direction's
    chain and the lane length before it along the chain (metres)."""

    road: int
    forward: bool
    index: int
    offset: float


@dataclass
class NetGraph:
    """A SUMO network seen as a planning problem.

    Attributes:
        path: the ``.net.xml`` file.
        scenario: vertices = junction ids, edges = roads (length = forward lane length, metres); its
            ``ugvs``/``uavs`` are empty: the team is chosen by the caller.
        graph: the augmented planning graph; each PBP's coordinates are its lane's midpoint.
        roads: :class:`Road` per scenario edge (same order).
        edge_road: SUMO edge id -> its :class:`EdgeSlot` (for the edges of the planning graph).
        successors: for every passenger edge, the edges a passenger car may enter next.
        edge_to: SUMO edge id -> its end junction id (all passenger edges, one-way ones included).
        designated: ``{"starts": {ugv: junction}, "goals": {ugv: junction}}`` from junction params.
        passenger_lane: SUMO edge id -> the lane a UGV drives on it.
        shapes: SUMO edge id -> its polyline (metres, network frame).
        skipped: counts of passenger edges left out of the graph (``parallel``, ``loop``).
        hazard: ``"net"`` (the network's ``pbp.p``) or the default rule's description.
        merged_junctions: junctions merged away into longer roads (degree 2, certain roads).
        edge_from: SUMO edge id -> its start junction id (all passenger edges).
    """

    path: Path
    scenario: Scenario
    graph: RoadGraph
    roads: list[Road]
    edge_road: dict[str, EdgeSlot]
    successors: dict[str, list[str]]
    edge_to: dict[str, str]
    designated: dict[str, dict[int, str]]
    passenger_lane: dict[str, str] = field(default_factory=dict)
    shapes: dict[str, list[tuple[float, float]]] = field(default_factory=dict)
    skipped: dict[str, int] = field(default_factory=dict)
    hazard: str = "net"
    merged_junctions: int = 0
    edge_from: dict[str, str] = field(default_factory=dict)
    _index: dict[str, int] = field(default_factory=dict, repr=False)

    def vertex(self, junction: str) -> int:
        """Vertex index of a junction id; raises :class:`NetworkError` if it is not in the graph."""
        try:
            return self._index[junction]
        except KeyError:
            raise NetworkError(f"unknown junction {junction!r} (not on a passenger road of "
                               f"{self.path.name})") from None

    def __post_init__(self) -> None:
        self._index = {j: i for i, j in enumerate(self.scenario.node_ids)}


# sumolib has no type hints: its net, edges, lanes and nodes are typed Any here.  A road segment is
# (forward sumolib edge, opposite sumolib edge or None, the segment's pbp.p or None).
_Segment = tuple[Any, Any, float | None]


def _passenger_lane(edge: Any) -> Any:
    """The first lane of a sumolib edge that a passenger car may use (a sumolib lane), or None."""
    for lane in edge.getLanes():
        if lane.allows(VCLASS):
            return lane
    return None


def _p_of(edge: Any) -> float | None:
    """A sumolib edge's ``pbp.p`` (None if it has none); NetworkError unless it is in [0, 1]."""
    raw = edge.getParams().get(PBP_PARAM)
    if raw is None:
        return None
    try:
        p = float(raw)
    except ValueError:
        raise NetworkError(f"edge {edge.getID()}: {PBP_PARAM}={raw!r} is not a number") from None
    if not 0.0 <= p <= 1.0 or math.isnan(p):
        raise NetworkError(f"edge {edge.getID()}: {PBP_PARAM}={p} is outside [0, 1]")
    return p


def seeded_hazard(n_roads: int, seed: int) -> tuple[np.ndarray, str]:
    """Hazard of a network without ``pbp.p``: a quarter of its ``n_roads`` roads that can carry a
    PBP (``ceil(n / 4)``, no cap: the hazard grows with the network), drawn uniformly (seeded), get
    p ~ U(0.1, 0.6); all other roads are certain.  Returns ``(p per road, description)``."""
    rng = np.random.default_rng([seed, 4242])
    k = math.ceil(n_roads / UNCERTAIN_SHARE_DEN)
    p = np.zeros(n_roads)
    chosen = rng.choice(n_roads, size=k, replace=False) if k else np.zeros(0, dtype=int)
    p[chosen] = np.round(rng.uniform(0.1, 0.6, size=k), 4)
    return p, f"default: {k} of {n_roads} roads uncertain, p ~ U(0.1, 0.6), seed {seed}"


def read_net(path: str | Path, hazard_seed: int = 0, keep: set[str] | None = None) -> NetGraph:
    """Read a SUMO network into the planning graph (see the module docstring).

    ``keep``: junction ids that must stay vertices (a mission's starts and goals).

    sumolib's network is a web of reference cycles (edges, nodes, lanes and connections point at
    each other: 180,000 objects for Brunswick), so only the cyclic garbage collector frees it; it
    is collected here, once the network is read, rather than by the first full collection that
    happens to come, which fell in the first decision of a mission (0.5 s on Brunswick).
    """
    graph = _read_net(Path(path), hazard_seed, keep)
    gc.collect()
    return graph


def _read_net(path: Path, hazard_seed: int, keep: set[str] | None) -> NetGraph:
    net = _read_sumolib(path)
    edges = [e for e in net.getEdges(withInternal=False)
             if e.getFunction() == "" and e.allows(VCLASS) and _passenger_lane(e) is not None]
    if not edges:
        raise NetworkError(f"{path.name} has no roads a passenger car may use")
    raw_roads, skipped = _road_segments(edges)
    if any(seg[2] is not None for seg in raw_roads):
        shared, hazard = _stated_hazards(raw_roads), "net"
    else:  # drawn per road before degree-2 junctions are merged (a merged road is certain)
        raw_roads, shared, hazard = _default_hazard(raw_roads, hazard_seed)
    designated_ids = {n.getID() for n in net.getNodes()
                      if STARTS_PARAM in n.getParams() or GOALS_PARAM in n.getParams()}
    chains, merged = _merge_chains(raw_roads, set(keep or ()) | designated_ids)
    junctions: dict[str, int] = {}
    coords: list[tuple[float, float]] = []
    for chain in chains:
        for node in (chain[0][0].getFromNode(), chain[-1][0].getToNode()):
            if node.getID() not in junctions:
                junctions[node.getID()] = len(coords)
                x, y = node.getCoord()[:2]
                coords.append((float(x), float(y)))
    probs, names = _chain_hazard(chains, shared)
    roads, sedges, edge_road = _roads(chains, probs, names, junctions)
    ids = list(junctions)
    scn = Scenario(path.stem.removesuffix(".net"), ids, np.array(coords, dtype=float), sedges, [], [])
    graph = build_graph(scn)
    for k, r in enumerate(graph.road_of_pbp):
        lane = _passenger_lane(net.getEdge(roads[r].fwd))
        graph.xy[graph.n_vertices + k] = point_at(lane.getShape(), 0.5)
    usable = set(edges)
    successors = {e.getID(): [o.getID() for o in e.getOutgoing() if o in usable] for e in edges}
    edge_to = {e.getID(): e.getToNode().getID() for e in edges}
    edge_from = {e.getID(): e.getFromNode().getID() for e in edges}
    lanes = {e.getID(): _passenger_lane(e).getID() for e in edges}
    shapes = {e.getID(): [(float(p[0]), float(p[1])) for p in e.getShape()] for e in edges}
    return NetGraph(path, scn, graph, roads, edge_road, successors, edge_to, _designated(net, ids),
                    lanes, shapes, skipped, hazard, merged, edge_from)


def _read_sumolib(path: Path) -> Any:
    """The sumolib net of a checked ``.net.xml`` (connections, no internal edges, no programs)."""
    check_net_file(path)
    try:
        return sumolib.net.readNet(str(path), withInternal=False, withPrograms=False,
                                   withConnections=True)
    except KeyError as exc:  # whatever check_net_file let through
        raise NetworkError(f"{path.name}: cannot read the SUMO network (missing {exc})") from None
    except Exception as exc:  # sumolib raises plain exceptions on malformed nets
        raise NetworkError(f"{path.name}: cannot read the SUMO network "
                           f"({type(exc).__name__}: {exc})".replace("\n", " ")) from None


def _road_segments(edges: list[Any]) -> tuple[list[_Segment], dict[str, int]]:
    """One segment per junction pair (the shortest edge each way), sorted by edge id, and the
    counts of what was left out (parallel edges, loops)."""
    by_ends: dict[tuple[str, str], list[Any]] = {}
    for e in edges:
        by_ends.setdefault((e.getFromNode().getID(), e.getToNode().getID()), []).append(e)
    skipped = {"parallel": 0, "loop": 0}
    raw_roads: list[_Segment] = []
    seen: set[tuple[str, str]] = set()
    for e in edges:
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        if a == b:
            skipped["loop"] += 1
            continue
        if (a, b) in seen:
            continue
        seen.add((a, b))
        fwd = min(by_ends[(a, b)], key=lambda x: _passenger_lane(x).getLength())
        opposite = by_ends.get((b, a))
        rev = None
        if opposite:
            seen.add((b, a))
            rev = min(opposite, key=lambda x: _passenger_lane(x).getLength())
            if fwd.getID().startswith("-") and not rev.getID().startswith("-"):
                fwd, rev = rev, fwd
        skipped["parallel"] += len(by_ends[(a, b)]) + len(opposite or []) - 1 - (rev is not None)
        ps = [p for p in (_p_of(fwd), _p_of(rev) if rev is not None else None) if p is not None]
        raw_roads.append((fwd, rev, max(ps) if ps else None))
    raw_roads.sort(key=lambda r: _natural_key(r[0].getID()))
    return raw_roads, skipped


def _stated_hazards(segs: list[_Segment]) -> dict[str, str]:
    """The ``pbp.hazard`` of every uncertain segment that names one (either direction), by the
    segment's forward edge id."""
    out: dict[str, str] = {}
    for fwd, rev, p in segs:
        for e in (fwd, rev):
            if p and e is not None and e.getParams().get(HAZARD_PARAM):
                out[fwd.getID()] = str(e.getParams()[HAZARD_PARAM])
                break
    return out


def _default_hazard(segs: list[_Segment], hazard_seed: int
                    ) -> tuple[list[_Segment], dict[str, str], str]:
    """:func:`seeded_hazard` over the physical roads of a network without any ``pbp.p``: every
    segment (an edge and its opposite) is a road, except that the two carriageways of a divided
    road (:mod:`networks.carriageways`) are one.  Returns the segments with their p, the shared
    hazard id of each paired carriageway (by forward edge id) and the hazard's description."""
    pairs = pair_carriageways([_carriageway(f) for f, r, _ in segs if r is None])
    index = {f.getID(): i for i, (f, _, _) in enumerate(segs)}
    unit = [-1] * len(segs)
    for n_pair, pair in enumerate(pairs):
        unit[index[pair[0]]] = unit[index[pair[1]]] = n_pair
    n_units = len(pairs)
    for i in range(len(segs)):
        if unit[i] < 0:
            unit[i] = n_units
            n_units += 1
    p, hazard = seeded_hazard(n_units, hazard_seed)
    out: list[_Segment] = [(f, r, float(p[unit[i]])) for i, (f, r, _) in enumerate(segs)]
    shared = {e: hazard_name(pair) for pair in pairs if p[unit[index[pair[0]]]] > 0 for e in pair}
    if pairs:
        hazard += f" ({len(pairs)} divided roads: 2 carriageways, one road)"
    return out, shared, hazard


def _chain_hazard(chains: list[list[_Segment]], shared: dict[str, str]
                  ) -> tuple[NDArray[np.float64], list[str]]:
    """Blocking probability and shared hazard id per road: a single-segment road keeps its
    segment's p (a merged road is certain); the roads of one hazard get its highest p."""
    probs = np.array([(c[0][2] or 0.0) if len(c) == 1 else 0.0 for c in chains])
    names = [shared.get(c[0][0].getID(), "") if len(c) == 1 and probs[i] > 0 else ""
             for i, c in enumerate(chains)]
    top: dict[str, float] = {}
    for name, p in zip(names, probs, strict=True):
        if name:
            top[name] = max(top.get(name, 0.0), float(p))
    for i, name in enumerate(names):
        if name:
            probs[i] = top[name]
    count = Counter(n for n in names if n)
    return probs, [n if n and count[n] > 1 else "" for n in names]


def _carriageway(edge: Any) -> Carriageway:
    """A one-way sumolib edge as a :class:`Carriageway` (its lane's shape and length)."""
    lane = _passenger_lane(edge)
    shape = lane.getShape()
    x0, y0 = shape[0][:2]
    x1, y1 = shape[-1][:2]
    return Carriageway(edge.getID(), (float(x0), float(y0)), (float(x1), float(y1)),
                       point_at(shape, 0.5), float(lane.getLength()))


def _roads(chains: list[list[_Segment]], probs: NDArray[np.float64], names: list[str],
           junctions: dict[str, int]) -> tuple[list[Road], list[Edge], dict[str, EdgeSlot]]:
    """The :class:`Road` and scenario edge of every chain, and where each SUMO edge lies on its
    road (lengths in metres)."""
    roads: list[Road] = []
    sedges: list[Edge] = []
    edge_road: dict[str, EdgeSlot] = {}
    for i, (chain, p, name) in enumerate(zip(chains, probs, names, strict=True)):
        fwd_edges = [f for f, _, _ in chain]
        rev_edges = [r for _, r, _ in reversed(chain) if r is not None]
        oneway = len(rev_edges) < len(chain)
        if oneway:
            rev_edges = []
        lens_f = [float(_passenger_lane(e).getLength()) for e in fwd_edges]
        lens_r = [float(_passenger_lane(e).getLength()) for e in rev_edges]
        roads.append(Road([e.getID() for e in fwd_edges], [e.getID() for e in rev_edges],
                          sum(lens_f), sum(lens_r), float(p), name))
        sedges.append(Edge(junctions[fwd_edges[0].getFromNode().getID()],
                           junctions[fwd_edges[-1].getToNode().getID()],
                           max(sum(lens_f), 0.01), float(p), oneway=oneway, hazard=name))
        for forward, chain_edges, lens in ((True, fwd_edges, lens_f), (False, rev_edges, lens_r)):
            offset = 0.0
            for j, (e, length) in enumerate(zip(chain_edges, lens, strict=True)):
                edge_road[e.getID()] = EdgeSlot(i, forward, j, offset)
                offset += length
    return roads, sedges, edge_road


def _designated(net: Any, ids: list[str]) -> dict[str, dict[int, str]]:
    """The UGV starts and goals the network's junction parameters name: UGV index -> junction."""
    designated: dict[str, dict[int, str]] = {"starts": {}, "goals": {}}
    for jid in ids:
        params = net.getNode(jid).getParams()
        for key, name in ((STARTS_PARAM, "starts"), (GOALS_PARAM, "goals")):
            for tok in params.get(key, "").split(";"):
                if tok.strip().isdigit():
                    designated[name][int(tok)] = jid
                elif tok.strip():
                    raise NetworkError(f"junction {jid!r}: {key}={params[key]!r} is not a list "
                                       f"of UGV numbers (0, 1, ... separated by ';')")
    return designated


def _merge_chains(segs: list[_Segment], keep: set[str]) -> tuple[list[list[_Segment]], int]:
    """Group road segments ``(fwd, rev | None, p)`` into chains through merged junctions.

    A junction is merged away when exactly two certain segments meet there, both two-way or both
    one-way in the same direction, leading to two different junctions, and it is not in ``keep``.
    Each chain is a list of segments oriented from its first junction to its last.  Returns the
    chains and the number of merged junctions.
    """
    def ends(seg: _Segment) -> tuple[str, str]:
        return seg[0].getFromNode().getID(), seg[0].getToNode().getID()

    inc: dict[str, list[int]] = {}
    for i, seg in enumerate(segs):
        a, b = ends(seg)
        inc.setdefault(a, []).append(i)
        inc.setdefault(b, []).append(i)

    def mergeable(j: str) -> bool:
        if j in keep or len(inc[j]) != 2:
            return False
        s1, s2 = segs[inc[j][0]], segs[inc[j][1]]
        if (s1[2] or 0.0) > 0 or (s2[2] or 0.0) > 0:
            return False
        o1 = [x for x in ends(s1) if x != j]
        o2 = [x for x in ends(s2) if x != j]
        if len(o1) != 1 or len(o2) != 1 or o1[0] == o2[0]:
            return False
        if (s1[1] is None) != (s2[1] is None):
            return False
        if s1[1] is None:  # one-way: one must enter j and the other leave it
            return (ends(s1)[1] == j) != (ends(s2)[1] == j)
        return True

    merge = {j for j in inc if mergeable(j)}
    used = [False] * len(segs)
    chains: list[list[_Segment]] = []

    def oriented(seg: _Segment, start: str) -> _Segment:
        fwd, rev, p = seg
        if fwd.getFromNode().getID() == start or rev is None:
            return seg
        return (rev, fwd, p)

    for start in [j for j in inc if j not in merge]:
        for i in inc[start]:
            if used[i]:
                continue
            chain, cur, seg_i = [], start, i
            while True:
                used[seg_i] = True
                seg = oriented(segs[seg_i], cur)
                chain.append(seg)
                a, b = ends(segs[seg_i])
                nxt = b if a == cur else a
                if nxt not in merge:
                    break
                seg_i = next(x for x in inc[nxt] if x != seg_i)
                cur = nxt
            if len(chain) == 1:
                chain = [segs[i]]  # a single road keeps its own orientation
            elif chain[0][1] is None and chain[0][0].getFromNode().getID() != start:
                chain = chain[::-1]  # a one-way chain walked against its direction
            chains.append(chain)
    for i, seg in enumerate(segs):  # rings made only of mergeable junctions stay as they are
        if not used[i]:
            chains.append([seg])
    # a merged road must not run beside another certain road between the same two junctions (the
    # planning graph has one edge per junction pair; a PBP road is split at its PBP): such a chain
    # keeps its first junction
    def pair(chain: list[_Segment]) -> frozenset[str]:
        return frozenset((chain[0][0].getFromNode().getID(), chain[-1][0].getToNode().getID()))

    taken = {pair(c) for c in chains if len(c) == 1 and not (c[0][2] or 0.0) > 0}
    out: list[list[_Segment]] = []
    todo = [c for c in chains if len(c) > 1]
    while todo:
        c = todo.pop()
        if len(c) > 1 and (pair(c) in taken or len(pair(c)) == 1):  # parallel, or a loop
            merged_back = c[0][0].getToNode().getID()
            merge.discard(merged_back)
            todo += [[c[0]], c[1:]]
            continue
        taken.add(pair(c))
        out.append(c)
    out += [c for c in chains if len(c) == 1]
    out.sort(key=lambda c: _natural_key(c[0][0].getID()))
    return out, len(merge)


def _natural_key(text: str) -> list[object]:
    """Sort key that orders ``e2`` before ``e10``."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text)]


def point_at(shape: list[tuple[float, ...]], frac: float) -> tuple[float, float]:
    """Point at fraction ``frac`` of a polyline's length."""
    pts = np.asarray([p[:2] for p in shape], dtype=float)
    if len(pts) == 1:
        return float(pts[0, 0]), float(pts[0, 1])
    seg = np.hypot(*np.diff(pts, axis=0).T)
    target = frac * seg.sum()
    acc = 0.0
    for i, s in enumerate(seg):
        if acc + s >= target or i == len(seg) - 1:
            f = 0.0 if s == 0 else (target - acc) / s
            p = pts[i] + f * (pts[i + 1] - pts[i])
            return float(p[0]), float(p[1])
        acc += s
    return float(pts[-1, 0]), float(pts[-1, 1])


def bundled_net(env: str) -> Path:
    """Path of a bundled SUMO network (``bridges``, ``islands``, ``random``)."""
    path = Path(__file__).parent / "data" / f"{env}.net.xml"
    if not path.exists():
        raise NetworkError(f"no bundled network {env!r} (rebuild them with "
                           f"python -m sapcosim.networks.bundle)")
    return path
