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
has ``pbp.p`` gets the default hazard of :func:`default_hazard`.  A malformed file (not XML, missing
attributes, numbers that are not finite, edges whose junctions or connections whose edges or lanes
are missing) raises :class:`NetworkError` with one line naming the element, never a sumolib traceback.

SUMO tools run through :func:`run_tool`: the child never outlives the Python process.
"""

from __future__ import annotations

import hashlib
import math
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import sumolib

from sap.errors import InputError
from sap.graph import RoadGraph, build_graph
from sap.processes import child_preexec
from sap.scenario import Edge, Scenario

PBP_PARAM = "pbp.p"
STARTS_PARAM = "sap.starts"
GOALS_PARAM = "sap.goals"
VCLASS = "passenger"
DEFAULT_SPEED = 13.89  # m/s, 50 km/h


class NetworkError(InputError):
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


def _hold_signals(pending: list[tuple[int, object]]) -> dict[int, object]:
    """Replace Python SIGINT / SIGTERM handlers by one that records the signal (main thread only)."""
    held: dict[int, object] = {}
    if threading.current_thread() is not threading.main_thread():
        return held  # Python runs signal handlers in the main thread only: nothing can land here
    for sig in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(sig)
        if callable(handler):
            held[sig] = handler
            signal.signal(sig, lambda s, f: pending.append((s, f)))
    return held


def _release_signals(held: dict[int, object], pending: list[tuple[int, object]]) -> None:
    """Put the handlers back and run them for what arrived meanwhile (they may raise)."""
    for sig, handler in held.items():
        signal.signal(sig, handler)  # type: ignore[arg-type]
    while pending:
        sig, frame = pending.pop(0)
        held[sig](sig, frame)  # type: ignore[operator]


def run_tool(cmd: list[str], cwd: str | Path) -> subprocess.CompletedProcess[str]:
    """Run a SUMO tool, capturing its output as text; it never outlives the caller.

    The child dies with this process (``PR_SET_PDEATHSIG``: SIGKILL included).  An exception while
    it runs (KeyboardInterrupt, or the exception the CLI raises on SIGTERM) kills and reaps it before
    going on; a SIGINT / SIGTERM that arrives while the child is being started is held until the
    child can be killed (``subprocess.run`` would leave it running when interrupted inside ``Popen``).
    """
    pending: list[tuple[int, object]] = []
    held = _hold_signals(pending)
    try:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, preexec_fn=child_preexec())
    except BaseException:
        _release_signals(held, pending)
        raise
    try:
        _release_signals(held, pending)
        out, err = proc.communicate()
    except BaseException:
        proc.kill()
        proc.wait()
        for stream in (proc.stdout, proc.stderr):
            if stream is not None:
                stream.close()
        raise
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)


def netconvert_message(output: str) -> str:
    """The line of netconvert's output that names the problem (its first ``Error:``), one line."""
    lines = [ln.strip() for ln in (output or "").splitlines() if ln.strip()]
    errors = [ln.removeprefix("Error:").strip() for ln in lines if ln.startswith("Error:")]
    if errors:
        return errors[0]
    rest = [ln for ln in lines if not ln.startswith(("Warning:", "Quitting"))]
    return rest[-1] if rest else "unknown failure"


# SUMO's rule for ids (SUMOXMLDefinitions::isValidNetID): none of these characters, no leading ':'
_BAD_ID_CHARS = set(" \t\n\r|\\'\";,<>&")


def check_sumo_id(value: str, what: str) -> str:
    """``value`` if netconvert accepts it as an id, else NetworkError naming it and why."""
    if not value:
        raise NetworkError(f"{what} id is empty (SUMO needs a non-empty id)")
    bad = sorted({c for c in value if c in _BAD_ID_CHARS or ord(c) < 32 or ord(c) == 127})
    if bad:
        shown = ", ".join(repr(c) for c in bad)
        raise NetworkError(f"{what} id {value!r} cannot be a SUMO id (it contains {shown}; SUMO ids "
                           f"may not hold whitespace, control characters, quotes, backslashes or "
                           f"any of | ; , < > &)")
    if value.startswith(":"):
        raise NetworkError(f"{what} id {value!r} cannot be a SUMO id (a leading ':' marks SUMO's "
                           f"internal junctions)")
    return value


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
    for nid in scn.node_ids:  # netconvert would only say "Invalid node id" on stderr
        check_sumo_id(nid, f"scenario {scn.name!r}: node")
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
        proc = run_tool(cmd, tmp)
        if proc.returncode != 0 or not (Path(tmp) / out.name).exists():
            msg = netconvert_message(proc.stderr or proc.stdout)
            raise NetworkError(f"netconvert failed on scenario {scn.name}: {msg}")
        shutil.move(str(Path(tmp) / out.name), out)
    return out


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
    """

    fwd_edges: list[str]
    rev_edges: list[str]
    len_fwd: float
    len_rev: float
    p: float

    @property
    def fwd(self) -> str:
        return self.fwd_edges[0]

    @property
    def rev(self) -> str:
        return self.rev_edges[0] if self.rev_edges else ""

    @property
    def oneway(self) -> bool:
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
        skipped: counts of passenger edges left out of the graph (``parallel``, ``loop``) and of
            one-way roads whose ``pbp.p`` was ignored (``one_way_hazard_ignored``).
        hazard: ``"net"`` (the network's ``pbp.p``) or the default rule's description.
        merged_junctions: junctions merged away into longer roads (degree 2, certain roads).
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


_EDGE_FUNCTIONS = {"", "internal", "connector", "crossing", "walkingarea"}


class _NetChecker:
    """One pass over a ``.net.xml`` that refuses what sumolib would crash on or read wrongly.

    Checked (each failure is one line naming the element): the attributes sumolib reads, numbers
    (finite; lane lengths not negative, speeds positive), shapes, duplicate edge or junction ids, and
    edges, connections and ``bidi`` links that refer to junctions, edges or lanes the file lacks.
    """

    def __init__(self, name: str) -> None:
        self.name = name
        self.junctions: set[str] = set()
        self.edges: dict[str, list] = {}  # normal edge id -> [from, to, lanes]
        self.edge_ids: set[str] = set()
        self.skipped: set[str] = set()  # crossings, walking areas, macro connectors
        self.connections: list[tuple[str, str, int, int]] = []
        self.bidi: list[tuple[str, str]] = []
        self.edge: str | None = None  # the normal edge being read
        self.junction_depth = 0  # > 0 inside a (non-internal) <junction>

    def fail(self, msg: str) -> None:
        raise NetworkError(f"{self.name}: {msg}")

    def need(self, el: ET.Element, what: str, key: str) -> str:
        value = el.get(key)
        if value is None:
            self.fail(f"{what} has no {key!r} attribute")
        return value  # type: ignore[return-value]

    def number(self, el: ET.Element, what: str, key: str, low: float | None = None,
               positive: bool = False, required: bool = True) -> float | None:
        raw = self.need(el, what, key) if required else el.get(key)
        if raw is None:
            return None
        try:
            v = float(raw)
        except ValueError:
            self.fail(f"{what}: {key}={raw!r} is not a number")
        if not math.isfinite(v):
            self.fail(f"{what}: {key}={raw!r} is not a finite number")
        if low is not None and v < low:
            self.fail(f"{what}: {key}={raw} must not be negative")
        if positive and v <= 0:
            self.fail(f"{what}: {key}={raw} must be positive")
        return v

    def integer(self, el: ET.Element, what: str, key: str, required: bool = True) -> int | None:
        raw = self.need(el, what, key) if required else el.get(key)
        if raw is None:
            return None
        try:
            return int(raw)
        except ValueError:
            self.fail(f"{what}: {key}={raw!r} is not an integer")
        return None

    def shape(self, el: ET.Element, what: str, min_points: int = 0) -> None:
        points = el.get("shape", "").split()
        for pt in points:
            xyz = pt.split(",")
            try:
                ok = len(xyz) in (2, 3) and all(math.isfinite(float(c)) for c in xyz)
            except ValueError:
                ok = False
            if not ok:
                self.fail(f"{what}: shape point {pt!r} is not x,y or x,y,z (finite numbers)")
        if len(points) < min_points:
            self.fail(f"{what}: its shape has {len(points)} point(s), at least {min_points} needed")

    def start(self, el: ET.Element) -> None:
        tag = el.tag
        if tag == "net":
            version = self.need(el, "<net>", "version")
            major, _, minor = version.partition(".")
            if not (major.isdigit() and minor.replace(".", "", 1).isdigit()):
                self.fail(f"<net>: version={version!r} is not <major>.<minor>")
        elif tag == "location":
            for key in ("netOffset", "convBoundary", "origBoundary", "projParameter"):
                self.need(el, "<location>", key)
        elif tag == "type":
            self.need(el, "<type>", "id")
        elif tag == "edge":
            self._edge(el)
        elif tag == "lane" and self.edge is not None:
            what = f"lane {el.get('id', '?')!r} of edge {self.edge!r}"
            self.number(el, what, "length", low=0.0)
            self.number(el, what, "speed", positive=True)
            self.number(el, what, "width", required=False)
            self.integer(el, what, "index", required=False)
            self.shape(el, what, min_points=2)
            self.edges[self.edge][2] += 1
        elif tag == "neigh":
            self.need(el, "<neigh>", "lane")
        elif tag == "junction":
            self._junction(el)
        elif tag == "request":
            if self.junction_depth == 0:
                self.fail("<request> outside a junction")
            self.integer(el, "<request>", "index")
            self.need(el, "<request>", "foes")
            self.need(el, "<request>", "response")
        elif tag == "connection":
            self._connection(el)
        elif tag == "roundabout":
            self.need(el, "<roundabout>", "nodes")
            self.need(el, "<roundabout>", "edges")
        elif tag == "param":
            self.need(el, "<param>", "key")
            self.need(el, "<param>", "value")

    def end(self, el: ET.Element) -> None:
        if el.tag == "edge" and self.edge is not None:
            if self.edges[self.edge][2] == 0:
                self.fail(f"edge {self.edge!r} has no lanes")
            self.edge = None
        elif el.tag == "junction" and self.junction_depth:
            self.junction_depth -= 1

    def _edge(self, el: ET.Element) -> None:
        eid = self.need(el, "<edge>", "id")
        if not eid:
            self.fail("an edge has an empty id")
        if eid in self.edge_ids:
            self.fail(f"duplicate edge id {eid!r}")
        self.edge_ids.add(eid)
        function = el.get("function", "")
        if function not in _EDGE_FUNCTIONS:
            self.fail(f"edge {eid!r}: unknown function {function!r}")
        if function != "":
            if function != "internal":
                self.skipped.add(eid)
            return
        what = f"edge {eid!r}"
        ends = [self.need(el, what, "from"), self.need(el, what, "to")]
        self.integer(el, what, "priority", required=False)
        self.shape(el, what)
        if el.get("bidi"):
            self.bidi.append((eid, el.get("bidi", "")))
        self.edges[eid] = [*ends, 0]
        self.edge = eid

    def _junction(self, el: ET.Element) -> None:
        jid = self.need(el, "<junction>", "id")
        if not jid:
            self.fail("a junction has an empty id")
        if jid.startswith(":"):
            return
        what = f"junction {jid!r}"
        if jid in self.junctions:
            self.fail(f"duplicate junction id {jid!r}")
        self.need(el, what, "type")
        self.need(el, what, "incLanes")
        for key in ("x", "y"):
            self.number(el, what, key)
        self.number(el, what, "z", required=False)
        self.shape(el, what)
        self.junctions.add(jid)
        self.junction_depth += 1

    def _connection(self, el: ET.Element) -> None:
        src = self.need(el, "<connection>", "from")
        if src.startswith(":"):
            return
        if not src:
            self.fail("a connection has an empty 'from'")
        dst = self.need(el, f"connection from {src!r}", "to")
        what = f"connection {src!r} -> {dst!r}"
        lanes = [self.integer(el, what, "fromLane"), self.integer(el, what, "toLane")]
        self.need(el, what, "dir")
        self.need(el, what, "state")
        if el.get("tl"):
            self.integer(el, what, "linkIndex")
            self.integer(el, what, "linkIndex2", required=False)
        if src not in self.skipped and dst not in self.skipped:
            self.connections.append((src, dst, lanes[0], lanes[1]))  # type: ignore[arg-type]

    def finish(self) -> None:
        for eid, (a, b, _) in self.edges.items():
            for role, jid in (("starts", a), ("ends", b)):
                if jid not in self.junctions:
                    self.fail(f"edge {eid!r} {role} at junction {jid!r}, which is not in the network")
        for src, dst, lane_a, lane_b in self.connections:
            for eid, lane in ((src, lane_a), (dst, lane_b)):
                if eid not in self.edges:
                    self.fail(f"connection {src!r} -> {dst!r}: edge {eid!r} is not in the network")
                if not 0 <= lane < self.edges[eid][2]:
                    self.fail(f"connection {src!r} -> {dst!r}: edge {eid!r} has no lane {lane}")
        for eid, other in self.bidi:
            if other not in self.edges:
                self.fail(f"edge {eid!r}: bidi edge {other!r} is not in the network")


def _check_net_file(path: Path) -> None:
    """Raise :class:`NetworkError` (one line) unless ``path`` is a SUMO network sumolib can read."""
    if not path.exists():
        raise NetworkError(f"network file not found: {path}")
    if path.is_dir():
        raise NetworkError(f"network path is a directory, not a .net.xml file: {path}")
    check = _NetChecker(path.name)
    problem: NetworkError | None = None  # the first one; a file that is not XML at all says so first
    try:
        root_seen = False
        for event, elem in ET.iterparse(path, events=("start", "end")):
            if event == "start" and not root_seen:
                if elem.tag != "net":
                    raise NetworkError(f"{path.name} is not a SUMO network (root element <{elem.tag}>)")
                root_seen = True
            if problem is None:
                try:
                    if event == "start":
                        check.start(elem)
                    else:
                        check.end(elem)
                except NetworkError as exc:
                    problem = exc
            if event == "end":
                elem.clear()  # keep memory flat on large networks
    except ET.ParseError as exc:
        raise NetworkError(f"{path.name} is not valid XML ({exc})") from None
    if problem is not None:
        raise problem
    check.finish()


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


def read_net(path: str | Path, hazard_seed: int = 0, keep: set[str] | None = None) -> NetGraph:
    """Read a SUMO network into the planning graph (see the module docstring).

    ``keep``: junction ids that must stay vertices (a mission's starts and goals).
    """
    path = Path(path)
    _check_net_file(path)
    try:
        net = sumolib.net.readNet(str(path), withInternal=False, withPrograms=False,
                                  withConnections=True)
    except KeyError as exc:  # whatever _check_net_file let through
        raise NetworkError(f"{path.name}: cannot read the SUMO network (missing {exc})") from None
    except Exception as exc:  # sumolib raises plain exceptions on malformed nets
        raise NetworkError(f"{path.name}: cannot read the SUMO network "
                           f"({type(exc).__name__}: {exc})".replace("\n", " ")) from None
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
    designated_ids = {n.getID() for n in net.getNodes()
                      if STARTS_PARAM in n.getParams() or GOALS_PARAM in n.getParams()}
    chains, merged = _merge_chains(raw_roads, set(keep or ()) | designated_ids)
    for chain in chains:
        for node in (chain[0][0].getFromNode(), chain[-1][0].getToNode()):
            if node.getID() not in junctions:
                junctions[node.getID()] = len(coords)
                x, y = node.getCoord()[:2]
                coords.append((float(x), float(y)))
    single = np.array([len(c) == 1 for c in chains])
    two_way = np.array([c[0][1] is not None for c in chains])
    chain_p = [c[0][2] if len(c) == 1 else None for c in chains]
    if any(p is not None and p > 0 for p in chain_p):
        probs = np.array([p or 0.0 for p in chain_p])
        hazard = "net"
    else:  # the default hazard, on single-edge two-way roads (a PBP sits on one SUMO edge)
        probs = np.zeros(len(chains))
        mask = single & two_way
        sub, hazard = default_hazard(int(mask.sum()), hazard_seed)
        probs[mask] = sub
    roads: list[Road] = []
    sedges: list[Edge] = []
    edge_road: dict[str, EdgeSlot] = {}
    for i, (chain, p) in enumerate(zip(chains, probs, strict=True)):
        fwd_edges = [f for f, _, _ in chain]
        rev_edges = [r for _, r, _ in reversed(chain) if r is not None]
        oneway = len(rev_edges) < len(chain)
        if oneway:
            rev_edges = []
        lens_f = [float(_passenger_lane(e).getLength()) for e in fwd_edges]
        lens_r = [float(_passenger_lane(e).getLength()) for e in rev_edges]
        roads.append(Road([e.getID() for e in fwd_edges], [e.getID() for e in rev_edges],
                          sum(lens_f), sum(lens_r), float(p)))
        sedges.append(Edge(junctions[fwd_edges[0].getFromNode().getID()],
                           junctions[fwd_edges[-1].getToNode().getID()],
                           max(sum(lens_f), 0.01), float(p), oneway=oneway))
        for forward, chain_edges, lens in ((True, fwd_edges, lens_f), (False, rev_edges, lens_r)):
            offset = 0.0
            for j, (e, length) in enumerate(zip(chain_edges, lens, strict=True)):
                edge_road[e.getID()] = EdgeSlot(i, forward, j, offset)
                offset += length
    ids = list(junctions)
    scn = Scenario(path.stem.removesuffix(".net"), ids, np.array(coords, dtype=float), sedges, [], [])
    graph = build_graph(scn)
    for k, r in enumerate(graph.road_of_pbp):
        lane = _passenger_lane(net.getEdge(roads[r].fwd))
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
    return NetGraph(path, scn, graph, roads, edge_road, successors, edge_to, designated, lanes,
                    shapes, skipped, hazard, merged)


def _merge_chains(segs: list[tuple], keep: set[str]) -> tuple[list[list[tuple]], int]:
    """Group road segments ``(fwd, rev | None, p)`` into chains through merged junctions.

    A junction is merged away when exactly two certain segments meet there, both two-way or both
    one-way in the same direction, leading to two different junctions, and it is not in ``keep``.
    Each chain is a list of segments oriented from its first junction to its last.  Returns the
    chains and the number of merged junctions.
    """
    def ends(seg: tuple) -> tuple[str, str]:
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
    chains: list[list[tuple]] = []

    def oriented(seg: tuple, start: str) -> tuple:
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
    def pair(chain: list[tuple]) -> frozenset[str]:
        return frozenset((chain[0][0].getFromNode().getID(), chain[-1][0].getToNode().getID()))

    taken = {pair(c) for c in chains if len(c) == 1 and not (c[0][2] or 0.0) > 0}
    out: list[list[tuple]] = []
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


def sha256_file(path: Path) -> str:
    """SHA-256 of a file (hex), read in 1 MiB chunks: recorded with networks and OSM sources."""
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def bundled_net(env: str) -> Path:
    """Path of a bundled SUMO network (``bridges``, ``islands``, ``random``)."""
    path = Path(__file__).parent / "data" / f"{env}.net.xml"
    if not path.exists():
        raise NetworkError(f"no bundled network {env!r} (rebuild them with python -m networks.bundle)")
    return path
