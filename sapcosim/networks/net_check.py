"""Validation of a ``.net.xml`` before sumolib reads it: one streaming pass that refuses, with one
line naming the element, what sumolib would crash on or read wrongly."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import IO, Literal, NoReturn, overload

from sapcosim.networks.sumo_tools import NetworkError
from sapcosim.sap.gzipped import open_plain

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

    def fail(self, msg: str) -> NoReturn:
        """Raise :class:`NetworkError` with ``msg`` after the file name."""
        raise NetworkError(f"{self.name}: {msg}")

    def need(self, el: ET.Element, what: str, key: str) -> str:
        """Attribute ``key`` of ``el`` (``what`` names the element); it must be there."""
        value = el.get(key)
        if value is None:
            self.fail(f"{what} has no {key!r} attribute")
        return value

    def number(self, el: ET.Element, what: str, key: str, low: float | None = None,
               positive: bool = False, required: bool = True) -> float | None:
        """Attribute ``key`` as a finite float, ``>= low`` and ``> 0`` if ``positive`` (``None``
        when it is optional and absent)."""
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

    @overload
    def integer(self, el: ET.Element, what: str, key: str, required: Literal[True] = ...) -> int: ...

    @overload
    def integer(self, el: ET.Element, what: str, key: str, required: bool) -> int | None: ...

    def integer(self, el: ET.Element, what: str, key: str, required: bool = True) -> int | None:
        """Attribute ``key`` as an int (``None`` when it is optional and absent)."""
        raw = self.need(el, what, key) if required else el.get(key)
        if raw is None:
            return None
        try:
            return int(raw)
        except ValueError:
            self.fail(f"{what}: {key}={raw!r} is not an integer")
        return None

    def shape(self, el: ET.Element, what: str, min_points: int = 0) -> None:
        """Check ``el``'s ``shape`` attribute: ``x,y[,z]`` points, at least ``min_points`` of them."""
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
        """Check an element when its start tag is read."""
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
            # (a road's lane of length 0 has no midpoint to stop at: SUMO refused the stop
            # mid-mission)
            self.number(el, what, "length", low=0.0, positive=True)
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
        """Close an ``<edge>`` (it must have had lanes) or a ``<junction>``."""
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
            self.connections.append((src, dst, lanes[0], lanes[1]))

    def finish(self) -> None:
        """Check the references between what was read (edges' junctions, connections' edges and
        lanes, ``bidi`` edges); called after the whole file."""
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


def check_net_file(path: Path) -> None:
    """Raise :class:`NetworkError` (one line) unless ``path`` is a SUMO network sumolib can read."""
    if not path.exists():
        raise NetworkError(f"network file not found: {path}")
    if path.is_dir():
        raise NetworkError(f"network path is a directory, not a .net.xml file: {path}")
    check = _NetChecker(path.name)
    problem: NetworkError | None = None
    try:  # (a .net.xml.gz too, which SUMO and sumolib read as it is)
        with open_plain(path) as fh:
            _iterate(fh, path, check)
    except (ET.ParseError, OSError, EOFError) as exc:
        raise NetworkError(f"{path.name} is not valid XML ({exc})") from None
    except _Problem as found:
        problem = found.error
    if problem is not None:
        raise problem
    check.finish()


class _Problem(Exception):
    """The first problem :func:`_iterate` found (it reads on to see whether the file is XML)."""

    def __init__(self, error: NetworkError) -> None:
        super().__init__(str(error))
        self.error = error


def _iterate(fh: IO[bytes], path: Path, check: _NetChecker) -> None:
    """Feed ``check`` the elements of the network read from ``fh``; raises :class:`_Problem` with the
    first problem once the whole file has parsed (a file that is not XML at all says so first)."""
    problem: NetworkError | None = None
    root_seen = False
    for event, elem in ET.iterparse(fh, events=("start", "end")):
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
    if problem is not None:
        raise _Problem(problem)
