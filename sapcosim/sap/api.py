"""The public Python API: a planning problem in the user's own node and road ids.

A :class:`Problem` is a road network with hazards, a UGV team and UAVs.  Build it from a networkx
graph (:meth:`Problem.from_networkx`: osmnx's projected graphs as they come), from a scenario
(:meth:`Problem.from_scenario`), or from a SUMO network (``sapcosim.cosim.api.sumo_problem``); then

- :meth:`Problem.plan`: one decision of a planner from the start (or from what is already known),
  as routes of the user's nodes and the roads the UGVs and UAVs go to look at;
- :meth:`Problem.simulate`: a whole mission in the graph simulator, in a hidden world drawn from a
  seed (or given), with its cost and what the team found.

Any object with a ``decide(state, rng)`` method (:class:`sap.decision.Planner`) can stand in for a
named planner; it sees the belief in the planning graph's indices, which :meth:`Problem.vertex`,
:meth:`Problem.node` and :meth:`Problem.road` translate.  Lengths are metres, times seconds.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.belief import TeamState, initial_state
from sapcosim.sap.decision import Decision, Planner
from sapcosim.sap.errors import InputError, require_int
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, MCTSConfig
from sapcosim.sap.registry import close_planner, make_planner
from sapcosim.sap.scenario import Scenario, scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import BLOCKED, OPEN
from sapcosim.sap.worlds import trial_world

#: a user's road: a networkx edge ``(u, v)`` or ``(u, v, key)``, a SUMO edge id, ...
RoadKey = Hashable


@dataclass(frozen=True)
class UgvStep:
    """One UGV's action: drive ``nodes`` (the user's node ids, from where it stands), then, when
    ``observe`` is set, on along that road to its midpoint, where it sees whether it is blocked;
    ``None`` for a UGV that is done (or trapped).  No ``nodes`` and no ``observe``: it holds where
    it is until the next observation (``MCTSConfig.hold_cost``)."""

    nodes: list[Hashable]
    observe: RoadKey | None = None


@dataclass(frozen=True)
class Plan:
    """One joint decision: a :class:`UgvStep` (or None) per UGV, the road each UAV flies to (None:
    it stays), and the planner's wall-clock time (s)."""

    ugvs: list[UgvStep | None]
    uavs: list[RoadKey | None]
    plan_time_s: float
    decision: Decision


@dataclass(frozen=True)
class MissionOutcome:
    """A mission in the graph simulator: total and per-UGV cost (m), mission time (s), whether
    every UGV reached its goal, the number of decisions, the blocked roads the team found and
    the hidden world it ran in (road -> blocked), the decisions' wall-clock times (s); ``error``
    says why a mission that did not reach ended (a UGV trapped)."""

    cost: float
    cost_per_ugv: list[float]
    mission_time_s: float
    reached: bool
    decisions: int
    blocked_found: list[RoadKey]
    world: dict[RoadKey, bool]
    plan_times_s: list[float] = field(default_factory=list)
    error: str = ""


def _mapping_keys(nodes: Iterable[Hashable]) -> tuple[list[Hashable], dict[str, Hashable]]:
    """The nodes in order and their scenario ids (``str(node)``; two nodes with one string form
    are an error)."""
    order = list(nodes)
    ids: dict[str, Hashable] = {}
    for nd in order:
        sid = str(nd)
        if sid in ids:
            raise InputError(f"nodes {ids[sid]!r} and {nd!r} have the same name {sid!r}")
        ids[sid] = nd
    return order, ids


def _check_seed(seed: Any) -> None:
    """A seed is an integer >= 0 (every random choice takes one: None would draw from the OS)."""
    require_int("seed", seed, 0)


def _statuses(given: Any, what: str) -> Mapping[Any, bool]:
    """``given`` (road -> blocked) checked: a mapping whose values are True or False."""
    if not isinstance(given, Mapping):
        raise InputError(f"{what}: a mapping road -> blocked (True / False), not "
                         f"{type(given).__name__}")
    for road, blocked in given.items():
        if not isinstance(blocked, bool | np.bool_):
            raise InputError(f"{what}[{road!r}]: True (blocked) or False (open), not {blocked!r}")
    return given


def _geographic(crs: Any) -> bool:
    """Whether a graph's ``crs`` (osmnx's pyproj CRS, or its text) is longitude / latitude."""
    if crs is None:
        return False
    if hasattr(crs, "is_geographic"):  # (a pyproj CRS)
        return bool(crs.is_geographic)
    given = str(crs).strip()
    text = given.lower()
    try:
        import pyproj  # (optional: osmnx brings it)

        return bool(pyproj.CRS.from_user_input(given).is_geographic)
    except ImportError:
        return text in ("wgs84", "epsg:4326", "epsg:4269", "epsg:4258") or "longlat" in text
    except Exception:  # (text pyproj does not read: as before, or a PROJ string's longlat)
        return text in ("wgs84", "epsg:4326") or "+proj=longlat" in text


def _number(value: Any, what: str) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{what} must be a number, not {value!r}") from None
    if not np.isfinite(out):
        raise InputError(f"{what} must be finite, not {value!r}")
    return out


@dataclass
class _Road:
    u: Hashable
    v: Hashable
    length: float
    p: float
    oneway: bool
    hazard: str
    key: RoadKey
    mate: RoadKey | None = None  # the edge the other way of a two-way street (directed graphs)


def _roads_of(G: Any, length: str, p: str, hazard: str, xy: dict[Hashable, tuple[float, float]],
              ) -> list[_Road]:
    """The roads of networkx graph ``G``: in a directed graph an edge and an edge the other way
    between the same nodes with the same ``p`` and a length within 1% are one two-way road, any
    other edge a one-way road; an edge without ``length`` is as long as the straight line."""
    multi = bool(G.is_multigraph())
    directed = bool(G.is_directed())
    raw: list[tuple[Hashable, Hashable, RoadKey, float, float, str]] = []
    edges = G.edges(keys=True, data=True) if multi else G.edges(data=True)
    for e in edges:
        u, v, data = e[0], e[1], e[-1]
        key: RoadKey = (u, v, e[2]) if multi else (u, v)
        if u == v:
            continue  # a loop leads nowhere
        if length in data:
            ln = _number(data[length], f"edge {key!r} {length!r}")
        else:
            ln = float(np.hypot(xy[u][0] - xy[v][0], xy[u][1] - xy[v][1]))
        if ln <= 0.0:
            raise InputError(f"edge {key!r}: length must be positive, not {ln}")
        pe = _number(data.get(p, 0.0), f"edge {key!r} {p!r}")
        if not 0.0 <= pe <= 1.0:
            raise InputError(f"edge {key!r}: {p!r} = {pe} is outside [0, 1]")
        hz = data.get(hazard, "")
        if hz is None or (isinstance(hz, float) and math.isnan(hz)):  # (NaN: a GeoDataFrame's none)
            hz = ""
        raw.append((u, v, key, ln, pe, str(hz)))
    if not directed:
        return [_Road(u, v, ln, pe, False, hz, key) for u, v, key, ln, pe, hz in raw]
    pending: dict[tuple[Hashable, Hashable], list[int]] = {}
    for i, (u, v, *_rest) in enumerate(raw):
        pending.setdefault((u, v), []).append(i)
    used = [False] * len(raw)
    roads: list[_Road] = []
    for i, (u, v, key, ln, pe, hz) in enumerate(raw):
        if used[i]:
            continue
        used[i] = True
        mate = next((j for j in pending.get((v, u), []) if not used[j] and raw[j][4] == pe
                     and abs(raw[j][3] - ln) <= 0.01 * max(ln, raw[j][3])), None)
        if mate is None:
            roads.append(_Road(u, v, ln, pe, True, hz, key))
            continue
        used[mate] = True
        roads.append(_Road(u, v, min(ln, raw[mate][3]), pe, False, hz or raw[mate][5], key,
                           raw[mate][2]))
    return roads


class Problem:
    """A planning problem: the scenario the planners use and the user's ids for its vertices and
    roads.

    ``scenario`` holds the roads as the planners see them; ``graph`` is its augmented planning
    graph (:class:`sap.graph.RoadGraph`).  A road parallel to another between the same two nodes
    gets a helper vertex at its middle (the scenario allows one road per pair of nodes); helper
    vertices never appear in what the API returns.
    """

    def __init__(self, scenario: Scenario, nodes: Sequence[Hashable] | None = None,
                 roads: Sequence[RoadKey] | None = None, helpers: int = 0,
                 graph: RoadGraph | None = None, aliases: Mapping[RoadKey, RoadKey] | None = None,
                 reversed_names: bool = True) -> None:
        """``nodes``: the user's id of each vertex but the helpers (which come last), ``roads``
        the user's id of each scenario edge (default: the scenario's ids); ``graph``: the planning
        graph of ``scenario`` when it is built already; ``aliases``: more ids of a road (another
        id -> the id in ``roads``: the other direction of a two-way street); ``reversed_names``:
        ``(v, u)`` names the two-way road ``(u, v)`` too (undirected input)."""
        self.scenario = scenario
        self.graph: RoadGraph = graph if graph is not None else build_graph(scenario)
        n_real = len(scenario.node_ids) - helpers
        self._nodes: list[Hashable] = list(nodes) if nodes is not None else list(
            scenario.node_ids)
        if len(self._nodes) != n_real:
            raise InputError(f"{len(self._nodes)} node ids for {n_real} nodes")
        ids = scenario.node_ids
        self._roads: list[RoadKey] = list(roads) if roads is not None else [
            (ids[e.u], ids[e.v]) for e in scenario.edges]
        if len(self._roads) != len(scenario.edges):
            raise InputError(f"{len(self._roads)} road ids for {len(scenario.edges)} roads")
        self._vertex = {nd: i for i, nd in enumerate(self._nodes)}
        self._pbp_of_key: dict[RoadKey, int] = {}
        for k, i in enumerate(self.graph.road_of_pbp):
            self._pbp_of_key.setdefault(self._roads[i], k)
        for other, key in (aliases or {}).items():
            if key in self._pbp_of_key:
                self._pbp_of_key.setdefault(other, self._pbp_of_key[key])
        if reversed_names:
            for k, i in enumerate(self.graph.road_of_pbp):  # (v, u[, key]) names it too
                key = self._roads[i]
                if isinstance(key, tuple) and len(key) in (2, 3) and not scenario.edges[i].oneway:
                    self._pbp_of_key.setdefault((key[1], key[0], *key[2:]), k)

    # ------------------------------------------------------------------ construction

    @classmethod
    def from_scenario(cls, scenario: Scenario) -> Problem:
        """A problem of a scenario (its node ids are the ids; a road is ``(u, v)`` as listed)."""
        return cls(scenario)

    @classmethod
    def from_networkx(cls, G: Any, ugvs: Sequence[tuple[Hashable, Hashable]],
                      uavs: Sequence[Hashable] = (), *, length: str = "length", p: str = "p",
                      x: str = "x", y: str = "y", hazard: str = "hazard",
                      name: str = "networkx") -> Problem:
        """A problem of a networkx ``Graph``, ``DiGraph``, ``MultiGraph`` or ``MultiDiGraph``.

        Nodes need planar coordinates in metres (node attributes ``x``, ``y``; for osmnx, project
        the graph first: ``osmnx.project_graph``).  Edges may carry ``length`` (m; default: the
        straight line), ``p`` (blocking probability; default 0, a certain road) and ``hazard`` (a
        name shared by the edges of one physical hazard, e.g. both carriageways of a bridge).  In
        a directed graph the two directions of a two-way street are one road; an edge with no
        edge back is one-way.  ``ugvs`` are ``(start, goal)`` nodes, ``uavs`` start nodes.
        Roads are named by their networkx edge: ``(u, v)`` or ``(u, v, key)``.
        """
        if not all(hasattr(G, a) for a in ("nodes", "edges", "is_directed")):
            raise InputError(f"G must be a networkx graph, not {type(G).__name__}")
        if _geographic(getattr(G, "graph", {}).get("crs")):
            raise InputError("the graph's coordinates are longitude/latitude; project it to "
                             "metres first (osmnx.project_graph)")
        if isinstance(ugvs, tuple) and len(ugvs) == 2 and not isinstance(ugvs[0], tuple | list):
            raise InputError("ugvs: a list of (start, goal) pairs, e.g. [(s, g)]")
        if isinstance(uavs, str):
            raise InputError("uavs: a list of start nodes, e.g. [s]")
        order, _ = _mapping_keys(G.nodes)
        xy: dict[Hashable, tuple[float, float]] = {}
        for nd in order:
            data = G.nodes[nd]
            if x not in data or y not in data:
                raise InputError(f"node {nd!r} has no {x!r}/{y!r} coordinates (metres)")
            xy[nd] = (_number(data[x], f"node {nd!r} {x!r}"), _number(data[y], f"node {nd!r} {y!r}"))
        roads = _roads_of(G, length, p, hazard, xy)
        ids = [str(nd) for nd in order]
        nodes_doc = [{"id": sid, "x": xy[nd][0], "y": xy[nd][1]} for sid, nd in zip(ids, order, strict=True)]
        edges_doc: list[dict[str, Any]] = []
        keys: list[RoadKey] = []
        seen: set[frozenset[Hashable]] = set()
        helper = 0
        for r in roads:
            pair = frozenset((r.u, r.v))
            extra: dict[str, Any] = {"oneway": True} if r.oneway else {}
            extra |= {"hazard": r.hazard} if r.hazard else {}
            if pair not in seen:
                seen.add(pair)
                edges_doc.append({"u": str(r.u), "v": str(r.v), "p": r.p, "length": r.length} | extra)
                keys.append(r.key)
                continue
            # a parallel road: split at a helper vertex, its hazard (if any) on the first half
            hid = f"\x00helper{helper}"
            helper += 1
            mx, my = 0.5 * (xy[r.u][0] + xy[r.v][0]), 0.5 * (xy[r.u][1] + xy[r.v][1])
            nodes_doc.append({"id": hid, "x": mx, "y": my})
            edges_doc.append({"u": str(r.u), "v": hid, "p": r.p, "length": 0.5 * r.length} | extra)
            edges_doc.append({"u": hid, "v": str(r.v), "length": 0.5 * r.length}
                             | ({"oneway": True} if r.oneway else {}))
            keys += [r.key, r.key]
        doc = {"name": name, "nodes": nodes_doc, "edges": edges_doc,
               "ugvs": [{"start": str(s), "goal": str(g)} for s, g in ugvs],
               "uavs": [{"start": str(s)} for s in uavs]}
        for s, g in ugvs:
            for nd in (s, g):
                if nd not in xy:
                    raise InputError(f"UGV node {nd!r} is not in the graph")
        for s in uavs:
            if s not in xy:
                raise InputError(f"UAV node {s!r} is not in the graph")
        aliases = {r.mate: r.key for r in roads if r.mate is not None}
        return cls(scenario_from_dict(doc), order, keys, helper, aliases=aliases,
                   reversed_names=not G.is_directed())

    # ------------------------------------------------------------------ ids

    def vertex(self, node: Hashable) -> int:
        """The planning graph's vertex of the user's ``node``."""
        try:
            return self._vertex[node]
        except KeyError:
            raise InputError(f"unknown node {node!r}") from None

    def node(self, vertex: int) -> Hashable | None:
        """The user's node of planning vertex ``vertex`` (None for a PBP or helper vertex)."""
        return self._nodes[vertex] if 0 <= vertex < len(self._nodes) else None

    def road(self, pbp: int) -> RoadKey:
        """The user's road that carries PBP ``pbp``."""
        if isinstance(pbp, bool) or not isinstance(pbp, numbers.Integral) or not (
                0 <= pbp < self.graph.n_pbps):
            raise InputError(f"no PBP {pbp!r} (this problem has {self.graph.n_pbps}, "
                             f"0-{self.graph.n_pbps - 1})")
        return self._roads[self.graph.road_of_pbp[pbp]]

    def pbp(self, road: RoadKey) -> int:
        """The PBP of the user's ``road`` (an error for a certain or unknown road)."""
        try:
            return self._pbp_of_key[road]
        except KeyError:
            raise InputError(f"road {road!r} is not an uncertain road of this problem") from None

    @property
    def team(self) -> list[tuple[int, int]]:
        """The UGVs' ``(start, goal)`` vertices."""
        return list(self.scenario.ugvs)

    @property
    def uav_starts(self) -> list[int]:
        """The UAVs' start vertices."""
        return list(self.scenario.uavs)

    @property
    def uncertain_roads(self) -> list[RoadKey]:
        """The roads with a PBP, in PBP order."""
        return [self.road(k) for k in range(self.graph.n_pbps)]

    # ------------------------------------------------------------------ planning

    def _world(self, world: Mapping[RoadKey, bool] | None, seed: int) -> NDArray[np.bool_]:
        _check_seed(seed)
        if world is None:
            return trial_world(self.graph, self.team, seed, 0)
        out = np.zeros(self.graph.n_pbps, dtype=bool)
        for road, blocked in _statuses(world, "world").items():
            for k in self.graph.mates(self.pbp(road)):
                out[k] = bool(blocked)
        return out

    def planner(self, planner: str | Planner, *, rollouts: int = 1000,
                world: NDArray[np.bool_] | None = None,
                hold_cost: float | None = DEFAULT_HOLD_COST, jobs: int | None = None) -> Planner:
        """A planner by name (``"sap-liap"``, ``"ctp"``, ... as ``cosim`` takes them) with
        ``rollouts`` per decision (``hold_cost``: UGVs may hold for the next observation, each
        second held charged that many metres, :attr:`sap.mcts.MCTSConfig.hold_cost`; None: never;
        ``jobs``: a team's per-UGV trees searched in that many processes, :mod:`sap.parallel`,
        stopped by :func:`sap.registry.close_planner`), or ``planner`` itself when it is an
        object with ``decide``."""
        if not isinstance(planner, str):
            if not callable(getattr(planner, "decide", None)):
                raise InputError("a planner is a name or an object with a decide(state, rng) method")
            return planner
        return make_planner(planner, self.graph, self.team,
                            MCTSConfig(rollouts=rollouts, hold_cost=hold_cost), world=world,
                            jobs=jobs)

    def state(self, known: Mapping[RoadKey, bool] | None = None) -> TeamState:
        """The belief at the start, with the roads of ``known`` (road -> blocked) observed."""
        st = initial_state(self.graph, self.team, self.uav_starts)
        for road, blocked in _statuses(known or {}, "known").items():
            for k in self.graph.mates(self.pbp(road)):
                st.status[k] = BLOCKED if blocked else OPEN
        return st

    def plan(self, planner: str | Planner = "sap-liap", *, seed: int = 0, rollouts: int = 1000,
             known: Mapping[RoadKey, bool] | None = None,
             hold_cost: float | None = DEFAULT_HOLD_COST) -> Plan:
        """One decision of ``planner`` at the start of the mission (``known``: roads already seen,
        road -> blocked), seeded by ``seed`` (``hold_cost``: as for :meth:`planner`)."""
        _check_seed(seed)
        pl = self.planner(planner, rollouts=rollouts, hold_cost=hold_cost)
        dec = pl.decide(self.state(known), np.random.default_rng(seed))
        return self.translate(dec)

    def translate(self, dec: Decision) -> Plan:
        """A planner's :class:`~sap.decision.Decision` in the user's ids."""
        n = self.graph.n_vertices
        steps: list[UgvStep | None] = []
        for route in dec.ugv_routes:
            if route is None:
                steps.append(None)
                continue
            if not route:  # it holds where it is
                steps.append(UgvStep([], None))
                continue
            nodes = [self._nodes[v] for v in route if v < len(self._nodes)]
            last = route[-1]
            steps.append(UgvStep(nodes, self.road(last - n) if last >= n else None))
        uavs = [None if k is None else self.road(k) for k in dec.uav_targets]
        return Plan(steps, uavs, dec.plan_time_s, dec)

    def simulate(self, planner: str | Planner = "sap-liap", *, seed: int = 0,
                 rollouts: int = 1000, world: Mapping[RoadKey, bool] | None = None,
                 hold_cost: float | None = DEFAULT_HOLD_COST,
                 jobs: int | None = None) -> MissionOutcome:
        """A whole mission of ``planner`` in the graph simulator.

        The hidden world is ``world`` (road -> blocked; roads not named are open) or, without it,
        drawn from ``seed`` as ``cosim sim`` draws trial 0 (the same world for every planner);
        ``hold_cost`` and ``jobs``: as for :meth:`planner` (the workers stop with the mission).
        """
        w = self._world(world, seed)
        pl = self.planner(planner, rollouts=rollouts, world=w, hold_cost=hold_cost, jobs=jobs)
        try:
            res = run_trial(self.graph, pl, w, self.team, self.uav_starts,
                            np.random.default_rng(seed))
        finally:
            if isinstance(planner, str):
                close_planner(pl)
        truth: dict[RoadKey, bool] = {}
        for k in range(self.graph.n_pbps):
            truth.setdefault(self.road(k), bool(w[k]))
        found = list(dict.fromkeys(self.road(k) for k in res.blocked_found))
        return MissionOutcome(res.cost, list(res.cost_per_ugv), res.mission_time_s, res.reached,
                              res.decisions, found, truth, list(res.plan_times_s), res.error)
