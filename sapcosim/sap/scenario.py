"""Scenario model and the scenario JSON format.

A scenario is a road graph (nodes with planar coordinates in metres, roads with a blocking
probability ``p``), the UGV team (a start and a goal node each) and the UAVs' start nodes:

```json
{"name": "optional",
 "nodes": [{"id": "a", "x": 0.0, "y": 0.0}],
 "edges": [{"u": "a", "v": "b", "p": 0.3, "length": 42.0}],
 "ugvs":  [{"start": "a", "goal": "d"}],
 "uavs":  [{"start": "a"}]}
```
``length`` (metres) defaults to the Euclidean distance, ``p`` to 0, ``uavs`` to none; unknown keys
are an error.  An edge may also say ``"oneway": true`` (a compatible extension): it can then only be
driven from ``u`` to ``v``.  A one-way road may carry a PBP: a UGV discovers it on arriving at the
PBP (the road's midpoint), and turned back there it reverses to ``u``, the junction it entered from
(``L / 2`` metres back); it may also reverse from anywhere on the ``u`` half, never on the ``v``
half.  Edges may name a shared ``"hazard": "id"`` (a compatible extension): all edges with the same
id are one physical hazard (the two carriageways of a divided bridge, say) with one PBP status,
observed by reaching the PBP of any of them; they must have the same ``p > 0``.  Every problem
raises :class:`ScenarioError` with a one-line message.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.documents import check_keys, read_document
from sapcosim.sap.errors import ScenarioError


@dataclass(frozen=True)
class Edge:
    """A road between vertex indices ``u`` and ``v``; ``length`` in metres.

    Roads are two-way unless ``oneway``: then only ``u -> v`` may be driven (and, on a road with a
    PBP, reversing from the ``u`` half back to ``u``).  ``hazard`` names the shared hazard of the
    road's PBP ("" = its own).
    """

    u: int
    v: int
    length: float
    p: float
    oneway: bool = False
    hazard: str = ""


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: vertices, roads, the UGV team (start, goal) and the UAV starts.

    ``node_ids`` names the vertices, ``xy`` ``(n, 2)`` their coordinates (metres); ``ugvs`` are
    ``(start, goal)`` and ``uavs`` start vertex indices.
    """

    name: str
    node_ids: list[str]
    xy: NDArray[np.float64]
    edges: list[Edge]
    ugvs: list[tuple[int, int]]
    uavs: list[int]

    def index(self, node_id: str) -> int:
        """Vertex index of the node named ``node_id``; an unknown name is a ScenarioError."""
        try:
            return self.node_ids.index(node_id)
        except ValueError:
            raise ScenarioError(f"unknown node {node_id!r}") from None

    def to_dict(self) -> dict[str, Any]:
        """The scenario as a JSON document (the format above; coordinates and lengths in metres
        rounded to 4 decimals, ``p`` to 6; ``oneway`` and ``hazard`` written only when set)."""
        ids = self.node_ids
        return {
            "name": self.name,
            "nodes": [
                {"id": i, "x": round(float(x), 4), "y": round(float(y), 4)}
                for i, (x, y) in zip(ids, self.xy, strict=True)
            ],
            "edges": [
                {"u": ids[e.u], "v": ids[e.v], "p": round(e.p, 6), "length": round(e.length, 4)}
                | ({"oneway": True} if e.oneway else {})
                | ({"hazard": e.hazard} if e.hazard else {})
                for e in self.edges
            ],
            "ugvs": [{"start": ids[s], "goal": ids[g]} for s, g in self.ugvs],
            "uavs": [{"start": ids[s]} for s in self.uavs],
        }

    @classmethod
    def from_networkx(cls, G: Any, ugvs: list[tuple[Any, Any]], uavs: list[Any] | None = None,
                      **attrs: str) -> Scenario:
        """The scenario of a networkx graph (see :meth:`sap.api.Problem.from_networkx`, which
        also keeps the user's node and edge ids; ``attrs`` name the attributes)."""
        from sapcosim.sap.api import Problem

        return Problem.from_networkx(G, ugvs, uavs or [], **attrs).scenario

    def with_team(self, ugvs: list[tuple[int, int]] | None = None,
                  uavs: list[int] | None = None) -> Scenario:
        """A copy with another team (vertex indices)."""
        return Scenario(self.name, self.node_ids, self.xy, self.edges,
                        list(self.ugvs if ugvs is None else ugvs),
                        list(self.uavs if uavs is None else uavs))


#: the largest coordinate a scenario's node may have (metres; a projected map's are below 1e7)
MAX_COORD_M = 1e9

_TOP = {"name", "nodes", "edges", "ugvs", "uavs"}
_NODE = {"id", "x", "y"}
_EDGE = {"u", "v", "p", "length", "oneway", "hazard"}


def _number(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ScenarioError(f"{what} must be a finite number, got {value!r}")
    return float(value)


def _check_keys(obj: Any, allowed: set[str], required: set[str], what: str) -> None:
    check_keys(obj, allowed, what, required, ScenarioError, "an object")


def scenario_from_dict(data: Any) -> Scenario:
    """Validate a parsed scenario JSON document."""
    _check_keys(data, _TOP, {"nodes", "edges", "ugvs"}, "scenario")
    nodes = data["nodes"]
    if not isinstance(nodes, list) or not nodes:
        raise ScenarioError("'nodes' must be a non-empty list")
    ids: list[str] = []
    known: set[str] = set()
    xy = np.zeros((len(nodes), 2))
    for i, nd in enumerate(nodes):
        _check_keys(nd, _NODE, _NODE, f"node #{i}")
        nid = nd["id"]
        if not isinstance(nid, (str, int)) or isinstance(nid, bool):
            raise ScenarioError(f"node #{i} id must be a string")
        nid = str(nid)
        if nid in known:
            raise ScenarioError(f"duplicate node id {nid!r}")
        ids.append(nid)
        known.add(nid)
        xy[i] = (_number(nd["x"], f"node {nid!r} x"), _number(nd["y"], f"node {nid!r} y"))
        if max(abs(xy[i][0]), abs(xy[i][1])) > MAX_COORD_M:  # (lengths from them overflowed)
            raise ScenarioError(f"node {nid!r}: coordinates beyond +-{MAX_COORD_M:g} m")
    pos = {nid: i for i, nid in enumerate(ids)}

    def ref(value: Any, what: str) -> int:
        key = str(value) if isinstance(value, (str, int)) and not isinstance(value, bool) else None
        if key is None or key not in pos:
            raise ScenarioError(f"{what} refers to unknown node {value!r}")
        return pos[key]

    edges_in = data["edges"]
    if not isinstance(edges_in, list):
        raise ScenarioError("'edges' must be a list")
    edges: list[Edge] = []
    seen: set[tuple[int, int]] = set()
    for i, ed in enumerate(edges_in):
        _check_keys(ed, _EDGE, {"u", "v"}, f"edge #{i}")
        u = ref(ed["u"], f"edge #{i}")
        v = ref(ed["v"], f"edge #{i}")
        if u == v:
            raise ScenarioError(f"edge #{i} is a loop on node {ids[u]!r}")
        key = (min(u, v), max(u, v))
        if key in seen:
            raise ScenarioError(f"duplicate edge {ids[u]!r}-{ids[v]!r}")
        seen.add(key)
        p = _number(ed.get("p", 0.0), f"edge #{i} p")
        if not 0.0 <= p <= 1.0:
            raise ScenarioError(f"edge {ids[u]!r}-{ids[v]!r}: p={p} is outside [0, 1]")
        if "length" in ed:
            length = _number(ed["length"], f"edge #{i} length")
        else:
            length = float(np.hypot(*(xy[u] - xy[v])))
        if length <= 0.0:
            raise ScenarioError(f"edge {ids[u]!r}-{ids[v]!r}: length must be positive")
        if length > MAX_COORD_M:
            raise ScenarioError(f"edge {ids[u]!r}-{ids[v]!r}: length beyond {MAX_COORD_M:g} m")
        oneway = ed.get("oneway", False)
        if not isinstance(oneway, bool):
            raise ScenarioError(f"edge #{i} oneway must be true or false")
        hazard = ed.get("hazard", "")
        if not isinstance(hazard, str):
            raise ScenarioError(f"edge #{i} hazard must be a string")
        edges.append(Edge(u, v, length, p, oneway, hazard))
    check_hazards(edges, ids)

    ugvs_in = data["ugvs"]
    if not isinstance(ugvs_in, list) or not ugvs_in:
        raise ScenarioError("'ugvs' must be a non-empty list")
    ugvs: list[tuple[int, int]] = []
    for i, ug in enumerate(ugvs_in):
        _check_keys(ug, {"start", "goal"}, {"start", "goal"}, f"ugv #{i}")
        ugvs.append((ref(ug["start"], f"ugv #{i} start"), ref(ug["goal"], f"ugv #{i} goal")))
        if ugvs[-1][0] == ugvs[-1][1]:
            raise ScenarioError(f"ugv #{i}: start and goal are the same vertex {ug['start']!r}")
    uavs_in = data.get("uavs", [])
    if not isinstance(uavs_in, list):
        raise ScenarioError("'uavs' must be a list")
    uavs: list[int] = []
    for i, ua in enumerate(uavs_in):
        _check_keys(ua, {"start"}, {"start"}, f"uav #{i}")
        uavs.append(ref(ua["start"], f"uav #{i} start"))
    name = data.get("name", "scenario")
    if not isinstance(name, str):
        raise ScenarioError("'name' must be a string")
    scn = Scenario(name, ids, xy, edges, ugvs, uavs)
    check_solvable(scn)
    return scn


def check_hazards(edges: list[Edge], ids: list[str]) -> None:
    """Raise unless the edges that name one shared hazard all have the same ``p > 0``."""
    first: dict[str, Edge] = {}
    for e in edges:
        if not e.hazard:
            continue
        where = f"edge {ids[e.u]!r}-{ids[e.v]!r}"
        if e.p <= 0.0:
            raise ScenarioError(f"{where}: hazard {e.hazard!r} needs p > 0")
        other = first.setdefault(e.hazard, e)
        if other.p != e.p:
            raise ScenarioError(f"{where}: hazard {e.hazard!r} has p={e.p} here but p={other.p} "
                                f"on edge {ids[other.u]!r}-{ids[other.v]!r}")


def components(n: int, pairs: list[tuple[int, int]]) -> list[int]:
    """Connected-component label of each of ``n`` vertices joined by undirected ``pairs``."""
    parent = list(range(n))

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for u, v in pairs:
        parent[find(u)] = find(v)
    return [find(i) for i in range(n)]


def reachable_from(n: int, edges: list[Edge], start: int) -> set[int]:
    """Vertices reachable from ``start`` over roads with p < 1 (one-way roads only forward)."""
    out: list[list[int]] = [[] for _ in range(n)]
    for e in edges:
        if e.p < 1.0:
            out[e.u].append(e.v)
            if not e.oneway:
                out[e.v].append(e.u)
    seen = {start}
    stack = [start]
    while stack:
        x = stack.pop()
        for y in out[x]:
            if y not in seen:
                seen.add(y)
                stack.append(y)
    return seen


def check_solvable(scn: Scenario) -> None:
    """Raise unless every UGV's goal is reachable when every road with p < 1 is open."""
    for i, (s, g) in enumerate(scn.ugvs):
        if g not in reachable_from(len(scn.node_ids), scn.edges, s):
            raise ScenarioError(
                f"ugv #{i}: goal {scn.node_ids[g]!r} is unreachable from {scn.node_ids[s]!r}")


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario JSON file."""
    return scenario_from_dict(read_document(path, "scenario", "json", ScenarioError))


def save_scenario(scn: Scenario, path: str | Path) -> None:
    """Write ``scn`` to ``path`` as scenario JSON (:meth:`Scenario.to_dict`)."""
    Path(path).write_text(json.dumps(scn.to_dict(), indent=1) + "\n")
