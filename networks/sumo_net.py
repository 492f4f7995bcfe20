"""Scenario <-> SUMO network: netconvert out, sumolib in.

A scenario becomes a SUMO network through netconvert (plain node/edge XML in, ``.net.xml`` out): every
road is a pair of opposite one-lane edges ``e<i>`` / ``-e<i>`` (a one-way road only ``e<i>``) with the
road's length, and an
uncertain road carries its blocking probability as the edge parameter ``pbp.p`` on both edges.  The
scenario's UGV starts and goals are kept as junction parameters ``sap.starts`` / ``sap.goals`` (the
indices of the UGVs that start / end there, ``;``-separated).

Reading any ``.net.xml`` gives the planning graph (:class:`NetGraph`): junctions are vertices, every
*road* (a SUMO edge that a passenger car may use, together with its opposite edge if there is one) is a
graph edge whose length is the lane length (metres) and whose PBP sits at the lane's midpoint.  An edge
without an opposite is a one-way road; it is always certain (a UGV turned back at a blocked PBP must
drive back the way it came), so its ``pbp.p`` is ignored and counted.  Parallel edges between the same
two junctions keep only the shortest.  A network in which no edge
has ``pbp.p`` gets the default hazard of :func:`default_hazard`.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sap.graph import RoadGraph, build_graph
from sap.scenario import Edge, Scenario, ScenarioError

PBP_PARAM = "pbp.p"
STARTS_PARAM = "sap.starts"
GOALS_PARAM = "sap.goals"
VCLASS = "passenger"
DEFAULT_SPEED = 13.89  # m/s, 50 km/h


class NetworkError(ScenarioError):
    """Bad network input; the message is one line naming the problem."""


def sumo_binary(name: str) -> str:
    """Path of a SUMO binary (``netconvert``, ``sumo``): from the eclipse-sumo wheel, else PATH."""
    try:
        import sumo  # the eclipse-sumo wheel

        cand = Path(sumo.SUMO_HOME) / "bin" / name
        if cand.exists():
            return str(cand)
    except ImportError:
        pass
    found = shutil.which(name)
    if found is None:
        raise NetworkError(f"SUMO binary {name!r} not found (pip install eclipse-sumo)")
    return found


# --------------------------------------------------------------------------------------------
# scenario -> .net.xml


def _node_xml(scn: Scenario) -> ET.Element:
    root = ET.Element("nodes")
    starts: dict[int, list[int]] = {}
    goals: dict[int, list[int]] = {}
    for i, (s, g) in enumerate(scn.ugvs):
        starts.setdefault(s, []).append(i)
        goals.setdefault(g, []).append(i)
    for i, nid in enumerate(scn.node_ids):
        node = ET.SubElement(root, "node", id=nid, x=f"{scn.xy[i, 0]:.3f}", y=f"{scn.xy[i, 1]:.3f}",
                             type="priority")
        for key, table in ((STARTS_PARAM, starts), (GOALS_PARAM, goals)):
            if i in table:
                ET.SubElement(node, "param", key=key, value=";".join(map(str, table[i])))
    return root


def _edge_xml(scn: Scenario, speed: float) -> ET.Element:
    root = ET.Element("edges")
    for i, e in enumerate(scn.edges):
        pairs = [(f"e{i}", e.u, e.v)] + ([] if e.oneway else [(f"-e{i}", e.v, e.u)])
        for eid, u, v in pairs:
            edge = ET.SubElement(root, "edge", id=eid, attrib={"from": scn.node_ids[u]},
                                 to=scn.node_ids[v], numLanes="1", speed=f"{speed:.2f}",
                                 length=f"{e.length:.3f}", allow=VCLASS)
            if e.p > 0.0:
                ET.SubElement(edge, "param", key=PBP_PARAM, value=f"{e.p:.6g}")
    return root


def scenario_to_net(scn: Scenario, out: str | Path, speed: float = DEFAULT_SPEED) -> Path:
    """Write ``scn`` as a SUMO network through netconvert; returns the ``.net.xml`` path.

    ``speed`` is every lane's speed limit in m/s.  Coordinates are kept as they are (no offset), so the
    network's frame is the scenario's frame (metres).
    """
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="sap-net-") as tmp:
        nod = Path(tmp) / "plain.nod.xml"
        edg = Path(tmp) / "plain.edg.xml"
        ET.ElementTree(_node_xml(scn)).write(nod, encoding="utf-8", xml_declaration=True)
        ET.ElementTree(_edge_xml(scn, speed)).write(edg, encoding="utf-8", xml_declaration=True)
        cmd = [sumo_binary("netconvert"), "--node-files", nod.name, "--edge-files", edg.name,
               "--output-file", out.name, "--offset.disable-normalization", "true",
               "--no-turnarounds", "false", "--no-turnarounds.geometry", "false",
               "--junctions.corner-detail", "0", "--no-warnings", "true",
               "--default.junctions.radius", "1", "--no-internal-links", "true"]
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)
        if proc.returncode != 0:
            msg = (proc.stderr.strip().splitlines() or ["unknown failure"])[-1]
            raise NetworkError(f"netconvert failed on scenario {scn.name}: {msg}")
        shutil.move(str(Path(tmp) / out.name), out)
    return out


# --------------------------------------------------------------------------------------------
# .net.xml -> planning graph


@dataclass
class Road:
    """One planning-graph road: a SUMO edge ``fwd`` (junction u -> v) and its opposite ``rev``.

    Attributes:
        fwd, rev: SUMO edge ids (``rev`` is empty for a one-way road).
        lane_fwd, lane_rev: the lane a UGV uses on each (the right-most lane a passenger car may use).
        len_fwd, len_rev: those lanes' lengths (metres).
        p: blocking probability of the road's PBP (0 = certain).
    """

    fwd: str
    rev: str
    lane_fwd: str
    lane_rev: str
    len_fwd: float
    len_rev: float
    p: float


@dataclass
class NetGraph:
    """A SUMO network seen as a planning problem.

    Attributes:
        path: the ``.net.xml`` file.
        scenario: vertices = junction ids, edges = roads (length = forward lane length, metres); its
            ``ugvs``/``uavs`` are empty: the team is chosen by the caller.
        graph: the augmented planning graph; each PBP's coordinates are its lane's midpoint.
        roads: :class:`Road` per scenario edge (same order).
        edge_road: SUMO edge id -> ``(road index, True if it is the road's forward edge)``.
        successors: for every passenger edge, the edges a passenger car may enter next.
        edge_to: SUMO edge id -> its end junction id (all passenger edges, one-way ones included).
        designated: ``{"starts": {ugv: junction}, "goals": {ugv: junction}}`` from junction params.
        passenger_lane: SUMO edge id -> the lane a UGV drives on it.
        shapes: SUMO edge id -> its polyline (metres, network frame).
        skipped: counts of passenger edges left out of the graph (``parallel``, ``loop``) and of
            one-way roads whose ``pbp.p`` was ignored (``one_way_hazard_ignored``).
        hazard: ``"net"`` (the network's ``pbp.p``) or the default rule's description.
    """

    path: Path
    scenario: Scenario
    graph: RoadGraph
    roads: list[Road]
    edge_road: dict[str, tuple[int, bool]]
    successors: dict[str, list[str]]
    edge_to: dict[str, str]
    designated: dict[str, dict[int, str]]
    passenger_lane: dict[str, str] = field(default_factory=dict)
    shapes: dict[str, list[tuple[float, float]]] = field(default_factory=dict)
    skipped: dict[str, int] = field(default_factory=dict)
    hazard: str = "net"
    _pair: dict[tuple[int, int], str] = field(default_factory=dict, repr=False)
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

    def road_edge(self, a: int, b: int) -> str:
        """SUMO edge id that drives the road between regular vertices ``a`` -> ``b``."""
        return self._pair[(a, b)]

    def pbp_edge(self, k: int, from_vertex: int) -> str:
        """SUMO edge of PBP ``k``'s road driven away from ``from_vertex``."""
        road = self.roads[self.graph.road_of_pbp[k]]
        e = self.scenario.edges[self.graph.road_of_pbp[k]]
        return road.fwd if from_vertex == e.u else road.rev


def _check_net_file(path: Path) -> None:
    if not path.exists():
        raise NetworkError(f"network file not found: {path}")
    if path.is_dir():
        raise NetworkError(f"network path is a directory, not a .net.xml file: {path}")
    try:
        root_seen = False
        for _, elem in ET.iterparse(path, events=("start",)):
            if not root_seen and elem.tag != "net":
                raise NetworkError(f"{path.name} is not a SUMO network (root element <{elem.tag}>)")
            root_seen = True
    except ET.ParseError as exc:
        raise NetworkError(f"{path.name} is not valid XML ({exc})") from None


def _passenger_lane(edge) -> object | None:
    for lane in edge.getLanes():
        if lane.allows(VCLASS):
            return lane
    return None


def _p_of(edge) -> float | None:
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


def default_hazard(n_roads: int, seed: int) -> tuple[np.ndarray, str]:
    """Hazard of a network without ``pbp.p``: ``min(12, ceil(n/4))`` roads drawn uniformly (seeded)
    get p ~ U(0.1, 0.6); all other roads are certain.  Returns ``(p per road, description)``."""
    rng = np.random.default_rng([seed, 4242])
    k = min(12, math.ceil(n_roads / 4))
    p = np.zeros(n_roads)
    chosen = rng.choice(n_roads, size=k, replace=False) if k else np.zeros(0, dtype=int)
    p[chosen] = np.round(rng.uniform(0.1, 0.6, size=k), 4)
    return p, f"default: {k} of {n_roads} roads uncertain, p ~ U(0.1, 0.6), seed {seed}"


def read_net(path: str | Path, hazard_seed: int = 0) -> NetGraph:
    """Read a SUMO network into the planning graph (see the module docstring)."""
    import sumolib

    path = Path(path)
    _check_net_file(path)
    try:
        net = sumolib.net.readNet(str(path), withInternal=False, withPrograms=False,
                                  withConnections=True)
    except Exception as exc:  # sumolib raises plain exceptions on malformed nets
        raise NetworkError(f"{path.name}: cannot read the SUMO network ({exc})") from None
    edges = [e for e in net.getEdges(withInternal=False)
             if e.getFunction() == "" and e.allows(VCLASS) and _passenger_lane(e) is not None]
    if not edges:
        raise NetworkError(f"{path.name} has no roads a passenger car may use")
    by_ends: dict[tuple[str, str], list] = {}
    for e in edges:
        by_ends.setdefault((e.getFromNode().getID(), e.getToNode().getID()), []).append(e)
    skipped = {"parallel": 0, "loop": 0, "one_way_hazard_ignored": 0}
    junctions: dict[str, int] = {}
    coords: list[tuple[float, float]] = []
    raw_roads: list[tuple[object, object | None, float | None]] = []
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
        if rev is None and any(p > 0 for p in ps):
            skipped["one_way_hazard_ignored"] += 1  # a PBP needs a way back: one-way roads are certain
            ps = [0.0]
        raw_roads.append((fwd, rev, max(ps) if ps else None))
    raw_roads.sort(key=lambda r: _natural_key(r[0].getID()))
    for fwd, _, _ in raw_roads:
        for node in (fwd.getFromNode(), fwd.getToNode()):
            if node.getID() not in junctions:
                junctions[node.getID()] = len(coords)
                x, y = node.getCoord()[:2]
                coords.append((float(x), float(y)))
    two_way = np.array([rev is not None for _, rev, _ in raw_roads])
    if any(p is not None and p > 0 for _, _, p in raw_roads):
        probs = np.array([p or 0.0 for _, _, p in raw_roads])
        hazard = "net"
    else:
        probs = np.zeros(len(raw_roads))
        sub, hazard = default_hazard(int(two_way.sum()), hazard_seed)
        probs[two_way] = sub
    roads: list[Road] = []
    sedges: list[Edge] = []
    edge_road: dict[str, tuple[int, bool]] = {}
    for i, ((fwd, rev, _), p) in enumerate(zip(raw_roads, probs, strict=True)):
        lf = _passenger_lane(fwd)
        lr = _passenger_lane(rev) if rev is not None else None
        roads.append(Road(fwd.getID(), rev.getID() if rev is not None else "", lf.getID(),
                          lr.getID() if lr is not None else "", float(lf.getLength()),
                          float(lr.getLength()) if lr is not None else 0.0, float(p)))
        sedges.append(Edge(junctions[fwd.getFromNode().getID()], junctions[fwd.getToNode().getID()],
                           max(float(lf.getLength()), 0.01), float(p), oneway=rev is None))
        edge_road[fwd.getID()] = (i, True)
        if rev is not None:
            edge_road[rev.getID()] = (i, False)
    ids = list(junctions)
    scn = Scenario(path.stem.removesuffix(".net"), ids, np.array(coords, dtype=float), sedges, [], [])
    graph = build_graph(scn)
    for k, r in enumerate(graph.road_of_pbp):
        lane = net.getLane(roads[r].lane_fwd)
        graph.xy[graph.n_vertices + k] = _point_at(lane.getShape(), 0.5)
    usable = set(edges)
    successors = {e.getID(): [o.getID() for o in e.getOutgoing() if o in usable] for e in edges}
    edge_to = {e.getID(): e.getToNode().getID() for e in edges}
    designated: dict[str, dict[int, str]] = {"starts": {}, "goals": {}}
    for jid in ids:
        params = net.getNode(jid).getParams()
        for key, name in ((STARTS_PARAM, "starts"), (GOALS_PARAM, "goals")):
            for tok in params.get(key, "").split(";"):
                if tok.strip().isdigit():
                    designated[name][int(tok)] = jid
    lanes = {e.getID(): _passenger_lane(e).getID() for e in edges}
    shapes = {e.getID(): [(float(p[0]), float(p[1])) for p in e.getShape()] for e in edges}
    ng = NetGraph(path, scn, graph, roads, edge_road, successors, edge_to, designated, lanes,
                  shapes, skipped, hazard)
    for i, e in enumerate(sedges):
        ng._pair[(e.u, e.v)] = roads[i].fwd
        if not e.oneway:
            ng._pair[(e.v, e.u)] = roads[i].rev
    return ng


def _natural_key(text: str) -> list[object]:
    """Sort key that orders ``e2`` before ``e10``."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text)]


def _point_at(shape: list[tuple[float, ...]], frac: float) -> tuple[float, float]:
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
        raise NetworkError(f"no bundled network {env!r} (build them with scripts/build-nets.sh)")
    return path


def environ_with_sumo() -> dict[str, str]:
    """Environment with ``SUMO_HOME`` set (from the eclipse-sumo wheel when present)."""
    env = dict(os.environ)
    try:
        import sumo

        env.setdefault("SUMO_HOME", sumo.SUMO_HOME)
    except ImportError:
        pass
    return env
