"""The SUMO co-simulation of one mission (libsumo; one SUMO instance per process).

SUMO is the world; the planner sees only the team's belief.

- UGVs are SUMO passenger vehicles that follow the planner's routes (``vehicle.setRoute``); SUMO's
  router is never asked for a UGV route, so closures cannot leak into the plan.
- A blocked PBP is a closed road: a stopped barrier (vClass ``ignoring``) stands on every lane of
  both directions just past the midpoint, so no vehicle can pass it.  A UGV learns a PBP's status only
  when it drives over the lane's midpoint; every route that ends at a PBP has a stop there.  At a
  blocked PBP the UGV turns back: it is moved to the opposite lane at the mirrored point.
- Teleports are off for UGVs (``--time-to-teleport -1``); a teleport of a UGV would still be
  detected and ends the mission as failed.  A background vehicle stuck for ``background_stuck_s``
  gives up: SUMO removes it (its vType's ``timeToTeleport`` with ``--time-to-teleport.remove``),
  so background jams cannot hold a UGV for ever; they are counted as ``background_removed``.
- Collisions (physical contact: ``--collision.mingap-factor 0``; SUMO's default also counts a gap
  below minGap) are checked (``--collision.action warn``, read every step with
  ``simulation.getCollisions``): one that involves a UGV ends the mission as failed; all are
  counted (one per pair of vehicles and contact).  Emergency braking of a UGV (decelerating
  harder than its vType's ``decel`` by more than ``EMERGENCY_MARGIN``, outside the steps where it
  is moved by a turn) is counted.
- A UGV moved by a turn (turn-back, a turn the junction does not offer, a lane crossing over a
  lane it may not use) stands still first and is placed only where there is room: no vehicle
  overlaps it and every vehicle behind it, or about to be inserted behind it, can stop; else it
  waits.  A UGV too close to its junction to stop keeps its next edge when rerouted.
- UAVs fly straight lines at ``uav_speed_ratio`` times the UGVs' maximum speed (drawn as POIs) and
  observe a PBP on arrival.
- Any new observation (and any robot finishing its action) interrupts every robot: the belief is
  updated, the planner decides again, every UGV is rerouted and every UAV retargeted.  Decisions wait
  until no UGV is inside a junction (a few tenths of a second) so that every UGV is on a road.

Travel cost per UGV is SUMO's driven distance (``vehicle.getDistance``, metres) without the jumps of
the turn-backs; mission time is SUMO time (seconds) until the last UGV reaches its goal.
"""

from __future__ import annotations

import contextlib
import heapq
import itertools
import math
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from networks.sumo_net import NetGraph, NetworkError, sumo_binary
from sap.belief import BLOCKED, OPEN, UNKNOWN, TeamState, UgvPos, at_node, settle
from sap.planners import Decision, Planner

UGV_TYPE = "sap_ugv"
BARRIER_TYPE = "sap_barrier"
BACKGROUND_TYPE = "sap_background"
POS_TOL = 0.05  # m: a UGV this close to a PBP's midpoint has reached it
TURN_SHIFT = 0.2  # m: a turned-back UGV is placed this far on its new side of the turning point
UGV_LENGTH = 3.0  # m
BACKGROUND_SPACING_M = 40.0  # m of passenger lane per background vehicle, at most
EMERGENCY_MARGIN = 0.5  # m/s^2 beyond the UGV's comfortable decel that counts as emergency braking
SPEED_MODE_DEFAULT = 31  # SUMO speed mode: safe speed, max accel / decel, right of way, red lights
SPEED_MODE_MAX_DECEL = 4  # its bit for "regard the maximum deceleration"
PLACE_GAP_M = 1.5  # m kept free in front of and behind a UGV placed by a turn
LOOK_BACK_M = 60.0  # m upstream of a placed UGV in which approaching vehicles must be able to stop


def default_config() -> dict[str, Any]:
    """Co-simulation settings (units in the keys' comments)."""
    return {
        "step_length_s": 0.25,      # s, SUMO step
        "ugv_max_speed": 10.0,      # m/s, UGV vType maxSpeed
        "ugv_accel": 8.0,           # m/s^2, a light robot: starts and stops at PBPs cost little
        "ugv_decel": 8.0,           # m/s^2
        "uav_speed_ratio": 3.0,     # UAV speed / UGV max speed
        "max_sim_time_s": 4 * 3600.0,  # s, a mission still running then has failed
        "barrier_offset_m": 2.5,    # m past the midpoint where a closed road's barrier's front is
        "decision_wait_steps": 40,  # steps a decision may wait for UGVs to leave junctions
        "stall_s": 600.0,           # s without any UGV moving: the mission has failed (gridlock)
        "background_vehicles": 0,   # number of seeded random background trips
        "background_window_s": 60.0,  # s, their departures are spread over this window
        "background_stuck_s": 120.0,  # s a background vehicle may wait in a jam before it leaves
    }


@contextlib.contextmanager
def _stderr_to(sink: Any) -> Any:
    """Point file descriptor 2 (where SUMO's C++ core writes its errors) at ``sink`` for a while."""
    import sys

    sys.stderr.flush()
    saved = os.dup(2)
    os.dup2(sink.fileno(), 2)
    try:
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _first_error(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if "rror" in ln]
    return lines[0].removeprefix("Error: ") if lines else ""


class MissionError(RuntimeError):
    """The co-simulation cannot go on (no SUMO connection for a planned move, a teleport...)."""


@dataclass
class CosimEvent:
    """One line of ``events.csv``: time (s), robot, what happened, where, which PBP and its status."""

    time_s: float
    robot: str
    event: str
    x: float
    y: float
    pbp: str = ""
    status: str = ""


@dataclass
class MissionResult:
    """Outcome of one co-simulated mission (metres, seconds)."""

    cost_per_ugv: list[float]
    mission_time_s: float
    reached: bool
    decisions: int
    plan_times_s: list[float]
    ap_times_s: list[float]
    blocked_found: list[str]
    observations: int
    events: list[CosimEvent]
    ugv_tracks: list[list[tuple[float, float, float]]]
    uav_tracks: list[list[tuple[float, float, float]]]
    pbp_status: dict[str, str]
    wall_s: float
    sim_steps: int
    teleports: int = 0
    background_vehicles: int = 0
    error: str = ""
    collisions: int = 0  # every collision SUMO reported, background traffic included
    ugv_collisions: int = 0  # collisions with a UGV as collider or victim
    emergency_braking: int = 0  # UGV emergency-braking episodes
    background_removed: int = 0  # background vehicles that gave up in a jam (removed by SUMO)

    @property
    def cost(self) -> float:
        return float(sum(self.cost_per_ugv))

    @property
    def plan_time_s(self) -> float:
        return float(sum(self.plan_times_s))


@dataclass
class _Ugv:
    vid: str
    start: int
    goal: int
    inserted: bool = False
    done: bool = False
    edge: str = ""
    lane: str = ""
    s: float = 0.0
    distance: float = 0.0  # raw vehicle.getDistance, metres
    base_cost: float = 0.0  # metres driven by earlier incarnations of the vehicle (re-inserted)
    jump_artifact: float = 0.0  # metres of getDistance that come from turn-back jumps
    final_edge: str = ""
    final_pos: float = 0.0
    final_is_goal: bool = False
    final_pbp: int = -1
    phase2: list[str] | None = None  # route to set after a turn-back jump
    jump_pos: float | None = None
    jump_dist0: float = 0.0
    stop_pending: bool = False
    in_junction: bool = False
    committed: str = ""  # inside a junction: the edge it leads to (SUMO allows no other)
    hop: list[str] | None = None  # legs after a turn the UGV makes itself
    hop_final: tuple[str, float] | None = None
    turn_wait: tuple[list[str], str, float] | None = None  # a turn-back waiting for room
    track: list[tuple[float, float, float]] = field(default_factory=list)

    @property
    def cost(self) -> float:
        return self.base_cost + self.distance - self.jump_artifact


class Mission:
    """One mission of ``planner`` in the hidden ``world`` on the SUMO network ``ng``.

    ``ugvs`` are ``(start, goal)`` vertex pairs and ``uav_starts`` vertices of ``ng.graph``;
    ``world`` is ``(K,)`` bool (True = blocked).  ``on_event`` receives every :class:`CosimEvent`
    as it happens (the live status of ``cosim run``).
    """

    def __init__(self, ng: NetGraph, planner: Planner, world: np.ndarray,
                 ugvs: list[tuple[int, int]], uav_starts: list[int], rng: np.random.Generator,
                 config: dict[str, Any] | None = None, seed: int = 0, fcd_path: Path | None = None,
                 on_event: Callable[[CosimEvent], None] | None = None) -> None:
        self.ng = ng
        self.g = ng.graph
        self.planner = planner
        self.world = np.asarray(world, dtype=bool)
        self.rng = rng
        self.cfg = {**default_config(), **(config or {})}
        self.seed = seed
        self.fcd_path = fcd_path
        self.on_event = on_event
        self.ugvs = [_Ugv(f"ugv{i}", s, g) for i, (s, g) in enumerate(ugvs)]
        from cosim.uav import Uav

        speed = self.cfg["uav_speed_ratio"] * self.cfg["ugv_max_speed"]
        self.uavs = [Uav(float(self.g.xy[s, 0]), float(self.g.xy[s, 1]), speed) for s in uav_starts]
        self.status = self.g.initial_status()
        self.events: list[CosimEvent] = []
        self.lane_len: dict[str, float] = {}
        self.t = 0.0
        self.blocked_found: list[str] = []
        self.observations = 0
        self.background_added = 0
        self.collisions = 0
        self.ugv_collisions = 0
        self._colliding: set[tuple[str, str]] = set()  # pairs reported in the last step
        self.background_removed = 0  # background vehicles removed after a jam
        self.emergency_braking = 0
        self._moved: set[str] = set()  # UGVs moved by moveToXY since the last step
        self._moved_from: dict[str, str] = {}  # ... and the lane each left
        self._bg_depart: list[tuple[float, tuple[str, ...]]] = []  # background: depart, 2 edges
        self._crossed: set[str] = set()  # UGVs that crossed a lane in the last step
        self._claims: dict[str, list[tuple[float, float]]] = {}  # lane -> spans taken this step
        self._incoming: dict[str, list[str]] | None = None  # lane -> lanes leading into it
        self._braking: set[str] = set()  # UGVs inside an emergency-braking episode

    # ------------------------------------------------------------------ helpers

    def _pbp_name(self, k: int) -> str:
        return self.ng.roads[self.g.road_of_pbp[k]].fwd

    def _emit(self, robot: str, event: str, xy: tuple[float, float], k: int = -1,
              status: str = "") -> None:
        ev = CosimEvent(round(self.t, 3), robot, event, round(xy[0], 2), round(xy[1], 2),
                        self._pbp_name(k) if k >= 0 else "", status)
        self.events.append(ev)
        if self.on_event is not None:
            self.on_event(ev)

    def _lane(self, edge: str) -> str:
        return self.ng.passenger_lane.get(edge, f"{edge}_0")

    def _lane_index(self, edge: str) -> int:
        return int(self._lane(edge).rsplit("_", 1)[1])

    def _length(self, lane: str) -> float:
        if lane not in self.lane_len:
            import libsumo

            self.lane_len[lane] = float(libsumo.lane.getLength(lane))
        return self.lane_len[lane]

    def _ugv_pos(self, u: _Ugv) -> UgvPos:
        """The UGV's position in the planning graph, from its SUMO edge and lane position."""
        if not u.inserted:
            return at_node(u.start)
        if u.in_junction and u.committed in self.ng.edge_road:
            edge, frac = u.committed, 0.0  # it can only go on onto that edge
        else:
            edge, frac = u.edge, min(max(u.s / self._length(u.lane), 0.0), 1.0)
        slot = self.ng.edge_road[edge]
        road = self.ng.roads[slot.road]
        e = self.ng.scenario.edges[slot.road]
        x, y = (e.u, e.v) if slot.forward else (e.v, e.u)
        along = slot.offset + frac * self._length(self._lane(edge))
        total = road.len_fwd if slot.forward else road.len_rev
        d = min(along / total, 1.0) * e.length
        k = self._pbp_of_road(slot.road)
        if k < 0:
            pos: UgvPos = (x, y, d)
        else:
            node = self.g.n_vertices + k
            half = self.g.pbp_half[k]
            if self.status[k] == BLOCKED and half < d <= half + self.cfg["barrier_offset_m"]:
                d = half  # between the midpoint and its lane's barrier: still on its own side
                # (a UGV turned back is placed beyond the opposite lane's barrier, further on)
            pos = (x, node, min(d, half)) if d <= half + POS_TOL else (node, y, d - half)
        return settle(self.g, pos, self.status)

    def _pbp_of_road(self, road_i: int) -> int:
        if not hasattr(self, "_road_pbp"):
            self._road_pbp = {r: k for k, r in enumerate(self.g.road_of_pbp)}
        return self._road_pbp.get(road_i, -1)

    def _edges_of(self, p: int, q: int) -> list[str]:
        """SUMO edges that realise the augmented move ``p -> q``."""
        n = self.g.n_vertices
        if p < n and q < n:
            return self.ng.road_edges(p, q)
        if q >= n:
            return [self.ng.pbp_edge(q - n, p)]
        u, v = self.g.pbp_ends[p - n]
        return [self.ng.pbp_edge(p - n, int(u) if q == v else int(v))]

    def _legs(self, pos: UgvPos, route: list[int]) -> tuple[list[str], int]:
        """SUMO edges of a planner route from ``pos`` and the PBP it ends at (-1: a vertex)."""
        a, b, _ = pos
        full = list(route)
        if b >= 0:
            full = [b if route[0] == a else a, *route]
        legs: list[str] = []
        for p, q in itertools.pairwise(full):
            for e in self._edges_of(p, q):
                if not legs or legs[-1] != e:
                    legs.append(e)
        last = full[-1]
        return legs, (last - self.g.n_vertices if last >= self.g.n_vertices else -1)

    def _opposite(self, edge: str) -> str:
        return self.ng.opposite(edge)

    def _connect(self, legs: list[str]) -> tuple[list[str], list[str] | None]:
        """Fill any gap between consecutive legs with the shortest connected detour over roads that
        are known to be safe (no unknown or blocked PBP).

        Where there is none (a turn the junction does not offer, e.g. a banned turn or a missing
        U-turn), the route stops at the end of the leg before the gap and the rest is returned: the
        UGV makes that turn itself (:meth:`_hop`).
        """
        out = [legs[0]]
        for i, nxt in enumerate(legs[1:], start=1):
            cur = out[-1]
            if nxt in self.ng.successors.get(cur, ()):
                out.append(nxt)
                continue
            detour = self._detour(cur, nxt)
            if detour is None:
                return out, legs[i:]
            out += detour[1:]
        return out, None

    def _plan_final(self, u: _Ugv, route: list[str], rest: list[str] | None, edge: str,
                    pos: float) -> tuple[str, float]:
        """The stop that ends the SUMO route now: the action's end, or the end of the leg before a
        turn the UGV has to make itself."""
        if rest is None:
            u.hop, u.hop_final = None, None
            return edge, pos
        u.hop, u.hop_final = rest, (edge, pos)
        return route[-1], self._length(self._lane(route[-1]))

    def _reinsert(self, u: _Ugv, legs: list[str]) -> None:
        """Put a UGV that left the network back at the start of ``legs`` (its own turn)."""
        import libsumo

        assert u.hop_final is not None
        edge, pos = u.hop_final
        u.base_cost = u.cost
        u.distance = u.jump_artifact = 0.0
        route_now, rest = self._connect(legs)
        fe, fp = self._plan_final(u, route_now, rest, edge, pos)
        rid = f"route_{u.vid}_re{len(self.events)}"
        libsumo.route.add(rid, route_now)
        libsumo.vehicle.add(u.vid, rid, typeID=UGV_TYPE, departPos="0", departSpeed="0",
                            departLane="best")
        u.edge, u.lane, u.s, u.committed = route_now[0], self._lane(route_now[0]), 0.0, ""
        self._set_final(u, fe, fp)
        self._emit(u.vid, "turn", (u.track[-1][1], u.track[-1][2]) if u.track else (0.0, 0.0))

    def _hop(self, u: _Ugv, event: str = "turn", front: float = 0.5) -> bool:
        """Make a turn that the junction does not offer: onto the next leg, its front ``front`` m
        along it.  False if there is no room there yet (nothing changes)."""
        import libsumo

        assert u.hop is not None and u.hop_final is not None
        nxt = u.hop[0]
        target = min(front, self._length(self._lane(nxt)) - 0.05)
        if not self._spot_clear(u.vid, self._lane(nxt), target):
            return False  # no room at the start of the next leg: wait at the end of this one
        rest, (edge, pos) = u.hop, u.hop_final
        u.hop = u.hop_final = None
        if libsumo.vehicle.isStopped(u.vid):
            libsumo.vehicle.resume(u.vid)
        self._clear_stops(u)
        li = self._lane_index(nxt)
        self._claim(self._lane(nxt), target)
        x, y = libsumo.simulation.convert2D(nxt, target, li)
        x0, y0 = libsumo.vehicle.getPosition(u.vid)
        u.jump_artifact -= math.hypot(x - x0, y - y0)  # the turn itself counts as driven
        self._halt(u)  # a turn on the spot starts from standstill
        libsumo.vehicle.moveToXY(u.vid, nxt, li, x, y, keepRoute=2)
        self._moved.add(u.vid)
        self._moved_from[u.vid] = libsumo.vehicle.getLaneID(u.vid)
        u.phase2 = rest
        u.jump_pos = target
        u.jump_dist0 = libsumo.vehicle.getDistance(u.vid)
        u.final_edge, u.final_pos = edge, pos
        self._emit(u.vid, event, (x0, y0))
        return True

    def _safe(self, edge: str) -> bool:
        hit = self.ng.edge_road.get(edge)
        if hit is None:
            return False
        k = self._pbp_of_road(hit.road)
        return k < 0 or self.status[k] == OPEN

    def _detour(self, src: str, dst: str) -> list[str] | None:

        dist = {src: 0.0}
        prev: dict[str, str] = {}
        heap = [(0.0, src)]
        while heap:
            d, e = heapq.heappop(heap)
            if e == dst:
                path = [e]
                while path[-1] != src:
                    path.append(prev[path[-1]])
                return path[::-1]
            if d > dist[e]:
                continue
            for f in self.ng.successors.get(e, ()):
                if f not in self.ng.edge_road or (f != dst and not self._safe(f)):
                    continue  # never over edges the planner does not know (skipped parallels)
                nd = d + self._length(self._lane(f))
                if nd < dist.get(f, math.inf):
                    dist[f] = nd
                    prev[f] = e
                    heapq.heappush(heap, (nd, f))
        return None

    # ------------------------------------------------------------------ SUMO set-up

    def _start_sumo(self) -> None:
        import libsumo

        cmd = [sumo_binary("sumo"), "-n", str(self.ng.path), "--step-length",
               str(self.cfg["step_length_s"]), "--time-to-teleport", "-1", "--no-step-log", "true",
               "--no-warnings", "true", "--collision.action", "warn",
               "--collision.mingap-factor", "0", "--seed", str(self.seed),
               "--default.speeddev", "0", "--ignore-junction-blocker", "5",
               "--time-to-impatience", "10"]
        # only background vehicles may give up in a jam (their vType's timeToTeleport; UGVs keep
        # the global -1); they are then removed, never teleported, so nothing jumps along a road
        with tempfile.NamedTemporaryFile("w", suffix=".add.xml", delete=False) as vtypes:
            vtypes.write(f'<additional><vType id="{BACKGROUND_TYPE}" color="150,150,150" '
                         f'timeToTeleport="{float(self.cfg["background_stuck_s"]):g}"/></additional>')
        cmd += ["-a", vtypes.name, "--time-to-teleport.remove", "true"]
        if self.fcd_path is not None:
            cmd += ["--fcd-output", str(self.fcd_path), "--device.fcd.explicit",
                    ",".join(u.vid for u in self.ugvs)]
        with tempfile.TemporaryFile("w+") as log:
            try:
                with _stderr_to(log):
                    libsumo.start(cmd)
            except Exception as exc:  # SUMO refused the network: say why, in SUMO's own words
                log.seek(0)
                raise NetworkError(f"SUMO cannot load {self.ng.path.name}: "
                                   f"{_first_error(log.read()) or exc}") from None
            finally:
                os.unlink(vtypes.name)
        vt = libsumo.vehicletype
        vt.copy("DEFAULT_VEHTYPE", UGV_TYPE)
        vt.setVehicleClass(UGV_TYPE, "passenger")
        vt.setMaxSpeed(UGV_TYPE, self.cfg["ugv_max_speed"])
        vt.setLength(UGV_TYPE, UGV_LENGTH)
        vt.setMinGap(UGV_TYPE, 1.0)
        vt.setAccel(UGV_TYPE, self.cfg["ugv_accel"])
        vt.setDecel(UGV_TYPE, self.cfg["ugv_decel"])
        vt.setEmergencyDecel(UGV_TYPE, max(12.0, self.cfg["ugv_decel"]))
        vt.setColor(UGV_TYPE, (20, 90, 220, 255))
        vt.copy("DEFAULT_VEHTYPE", BARRIER_TYPE)
        vt.setVehicleClass(BARRIER_TYPE, "ignoring")
        vt.setLength(BARRIER_TYPE, 1.0)
        vt.setMinGap(BARRIER_TYPE, 0.0)
        vt.setColor(BARRIER_TYPE, (220, 30, 30, 255))

    def _place_barriers(self) -> None:
        """Close every blocked road of the hidden world with barriers past its midpoint."""
        import libsumo

        for k in np.flatnonzero(self.world):
            road = self.ng.roads[self.g.road_of_pbp[int(k)]]
            for edge in (road.fwd, road.rev):
                rid = f"barrier_route_{edge}"
                libsumo.route.add(rid, [edge])
                for li in range(libsumo.edge.getLaneNumber(edge)):
                    lane_len = self._length(f"{edge}_{li}")
                    pos = round(min(0.5 * lane_len + self.cfg["barrier_offset_m"], lane_len - 0.1), 2)
                    vid = f"barrier_{edge}_{li}"
                    libsumo.vehicle.add(vid, rid, typeID=BARRIER_TYPE, departPos=f"{pos:.2f}",
                                        departSpeed="0", departLane=str(li))
                    libsumo.vehicle.setStop(vid, edge, pos=pos, laneIndex=li, duration=1e9)

    def _add_pois(self) -> None:
        import libsumo

        for k in range(self.g.n_pbps):
            x, y = self.g.xy[self.g.n_vertices + k]
            color = (220, 30, 30, 255) if self.status[k] == BLOCKED else (160, 160, 160, 255)
            libsumo.poi.add(f"pbp_{self._pbp_name(k)}", float(x), float(y), color, "pbp", 50,
                            width=4.0, height=4.0)
        for j, uav in enumerate(self.uavs):
            libsumo.poi.add(f"uav{j}", uav.x, uav.y, (250, 170, 0, 255), "uav", 100,
                            width=6.0, height=6.0)
            uav.track.append((0.0, uav.x, uav.y))

    def _add_background(self) -> None:
        """Seeded random trips that know the closures (locals avoid the blocked roads)."""
        import libsumo

        count = int(self.cfg["background_vehicles"])
        if count <= 0:
            return
        # at most one vehicle per BACKGROUND_SPACING_M of lane: denser traffic gridlocks small towns
        lane_m = sum(self._length(lane) for lane in self.ng.passenger_lane.values())
        count = min(count, max(1, int(lane_m / BACKGROUND_SPACING_M)))
        rng = np.random.default_rng([self.seed, 31337])
        blocked_edges = set()
        for k in np.flatnonzero(self.world):
            road = self.ng.roads[self.g.road_of_pbp[int(k)]]
            blocked_edges |= {road.fwd, road.rev}
        for e in blocked_edges:
            libsumo.edge.adaptTraveltime(e, 1e7)
        edges = sorted(self.ng.successors)
        added = 0
        for i in range(count * 5):
            if added >= count:
                break
            a, b = rng.choice(len(edges), size=2, replace=False)
            rt = libsumo.simulation.findRoute(edges[a], edges[b], vType=BACKGROUND_TYPE)
            if not rt.edges or rt.travelTime >= 1e6 or blocked_edges & set(rt.edges):
                continue
            rid = f"bg_route_{i}"
            libsumo.route.add(rid, list(rt.edges))
            depart = float(rng.uniform(0.0, self.cfg["background_window_s"]))
            libsumo.vehicle.add(f"bg{i}", rid, typeID=BACKGROUND_TYPE, depart=f"{depart:.2f}",
                                departLane="best", departSpeed="max")
            self._bg_depart.append((round(depart, 2), tuple(rt.edges[:2])))
            added += 1
        for e in blocked_edges:
            libsumo.edge.adaptTraveltime(e, -1.0)  # back to the default travel time
        self.background_added = added

    # ------------------------------------------------------------------ decisions

    def _state(self) -> TeamState:
        return TeamState(self.status.copy(), [self._ugv_pos(u) for u in self.ugvs],
                         [u.goal for u in self.ugvs], [u.done for u in self.ugvs],
                         [(uav.x, uav.y) for uav in self.uavs])

    def _decide(self) -> Decision:
        dec = self.planner.decide(self._state(), self.rng)
        self.plan_times.append(dec.plan_time_s)
        self.ap_times.append(dec.ap_time_s)
        return dec

    def _apply(self, dec: Decision) -> None:
        import libsumo

        state_pos = [self._ugv_pos(u) for u in self.ugvs]
        for u, pos, route in zip(self.ugvs, state_pos, dec.ugv_routes, strict=True):
            if u.done:
                continue
            if u.turn_wait is not None:  # the new decision replaces the turn it waited for
                u.turn_wait = None
                libsumo.vehicle.setSpeed(u.vid, -1.0)
            if route is None:  # only possible on one-way streets that lead into a closed part
                raise MissionError(f"{u.vid} is trapped: no known-open way to its goal and no "
                                   f"unknown road within reach")
            legs, pbp = self._legs(pos, route)
            if not legs:
                continue
            last_lane = self._lane(legs[-1])
            final_pos = 0.5 * self._length(last_lane) if pbp >= 0 else self._length(last_lane)
            u.final_pbp = pbp
            u.final_is_goal = pbp < 0 and route[-1] == u.goal
            if u.inserted and pos[1] < 0 and u.s < 1e-6 and legs[0] != u.edge:
                # still at the start of its first road (it has not moved yet): start again on the
                # new route instead of asking SUMO for a turn at the junction it stands on
                u.base_cost = u.cost
                u.distance = u.jump_artifact = 0.0
                u.inserted = False
            if not u.inserted:
                route_now, rest = self._connect(legs)
                fe, fp = self._plan_final(u, route_now, rest, legs[-1], final_pos)
                rid = f"route_{u.vid}_{len(self.plan_times)}"
                libsumo.route.add(rid, route_now)
                with contextlib.suppress(libsumo.TraCIException):
                    libsumo.vehicle.remove(u.vid)  # also a vehicle still waiting for insertion
                libsumo.vehicle.add(u.vid, rid, typeID=UGV_TYPE, departPos="0", departSpeed="0",
                                    departLane="best")
                u.inserted = True
                u.edge, u.lane, u.s = legs[0], self._lane(legs[0]), 0.0
                self._set_final(u, fe, fp)
                if not any(ev.robot == u.vid and ev.event == "depart" for ev in self.events):
                    self._emit(u.vid, "depart", self._xy_of_vertex(u.start))
                continue
            if libsumo.vehicle.isStopped(u.vid):
                libsumo.vehicle.resume(u.vid)
            nxt = u.committed if u.in_junction else self._too_close_to_turn(u)
            if nxt in self.ng.edge_road:
                # inside the junction, or too close to it to stop: the UGV goes on to the edge its
                # route leads to (SUMO wants [edge before the junction, edge it leads to, ...])
                legs = legs[legs.index(nxt):] if nxt in legs else [nxt, *legs]
                route_now, rest = self._connect(legs)
                fe, fp = self._plan_final(u, route_now, rest, legs[-1], final_pos)
                self._reroute(u, [u.edge, *route_now], fe, fp)
                continue
            opposite = self._opposite(u.edge)
            if u.edge in legs:  # on with its road (legs may start earlier along a merged road)
                legs = legs[legs.index(u.edge):]
                turn = False
            elif opposite and opposite in legs:
                legs = legs[legs.index(opposite):]
                turn = True
            else:
                legs = [u.edge, *legs]
                turn = False
            route_now, rest = self._connect(legs)
            fe, fp = self._plan_final(u, route_now, rest, legs[-1], final_pos)
            if turn:
                self._turn_back(u, route_now, fe, fp)
            else:
                self._reroute(u, route_now, fe, fp)
        n = self.g.n_vertices
        for uav, tgt in zip(self.uavs, dec.uav_targets, strict=True):
            if tgt is None or self.status[tgt] != UNKNOWN:
                uav.fly_to(None, None)
            else:
                uav.fly_to(tgt, (float(self.g.xy[n + tgt, 0]), float(self.g.xy[n + tgt, 1])))

    def _too_close_to_turn(self, u: _Ugv) -> str:
        """The next edge of the UGV's route if it can no longer stop before its junction, else ''.

        Changing the turn of a vehicle that cannot stop any more would take it into the junction
        without yielding to the vehicles it must let pass.
        """
        import libsumo

        route, idx = libsumo.vehicle.getRoute(u.vid), libsumo.vehicle.getRouteIndex(u.vid)
        if not 0 <= idx < len(route) - 1 or route[idx] != u.edge:
            return ""
        v = libsumo.vehicle.getSpeed(u.vid)
        if v < 0.1:
            return ""  # standing: it may take any turn
        stop = v * float(self.cfg["step_length_s"]) + v * v / (2.0 * float(self.cfg["ugv_decel"]))
        return route[idx + 1] if self._length(u.lane) - u.s < stop + 0.5 else ""

    def _xy_of_vertex(self, v: int) -> tuple[float, float]:
        return float(self.g.xy[v, 0]), float(self.g.xy[v, 1])

    def _clear_stops(self, u: _Ugv) -> None:
        import libsumo

        for _ in range(len(libsumo.vehicle.getStops(u.vid, 0)) + 1):
            if not libsumo.vehicle.getStops(u.vid, 0):
                break
            libsumo.vehicle.replaceStop(u.vid, 0, "")

    def _set_final(self, u: _Ugv, edge: str, pos: float) -> None:
        import libsumo

        u.final_edge, u.final_pos = edge, pos
        try:
            libsumo.vehicle.setStop(u.vid, edge, pos=pos, laneIndex=self._lane_index(edge),
                                    duration=1e7)
            u.stop_pending = False
        except libsumo.TraCIException:
            u.stop_pending = True  # too close to brake now: retried every step

    def _reroute(self, u: _Ugv, legs: list[str], edge: str, pos: float) -> None:
        import libsumo

        same = (u.final_edge == edge and abs(u.final_pos - pos) < 1e-6 and not u.stop_pending
                and libsumo.vehicle.getStops(u.vid, 1))
        if not same:
            self._clear_stops(u)
        libsumo.vehicle.setRoute(u.vid, legs)
        if not same:
            self._set_final(u, edge, pos)

    def _turn_back(self, u: _Ugv, legs: list[str], edge: str, pos: float) -> None:
        """Turn the UGV around on its road: onto the opposite lane at the mirrored point.

        The UGV stops first; if the spot it would take is not free (another vehicle there, or one
        behind it that could not stop), it waits stopped until it is (``turn_wait``).
        """
        import libsumo

        self._clear_stops(u)
        new = legs[0]
        lane = self._lane(new)
        frac = u.s / self._length(u.lane)
        target = (1.0 - frac) * self._length(lane) + TURN_SHIFT
        k = self._pbp_of_road(self.ng.edge_road[new].road)
        # wholly on the new lane: a rear left in the junction waits for room behind anything that
        # stands at the end of a lane into it (a closed road's barrier) or is hit by cross traffic
        lo = UGV_LENGTH + PLACE_GAP_M
        if k >= 0 and self.status[k] == UNKNOWN and target < 0.5 * self._length(lane):
            lo = min(lo, 0.5 * self._length(lane) - 2 * POS_TOL)  # not past an unseen PBP
        target = max(target, lo)
        if k >= 0 and self.world[k]:
            # the new lane has a barrier just past its midpoint: never place the UGV on it
            half = 0.5 * self._length(lane)
            clear = half + self.cfg["barrier_offset_m"] + UGV_LENGTH + 0.5
            if half - 0.5 < target < clear:
                if clear > self._length(lane) - 0.05 and (len(legs) > 1 or u.hop):
                    # too short a lane to hold the UGV past its barrier: the turn ends at the
                    # lane's end, so the UGV goes on wholly on the next leg
                    hop = u.hop, u.hop_final
                    u.hop = [*legs[1:], *(u.hop or [])]
                    u.hop_final = u.hop_final if hop[0] else (edge, pos)
                    if self._hop(u, "turn_back", UGV_LENGTH + PLACE_GAP_M):
                        u.turn_wait = None
                        return
                    u.hop, u.hop_final = hop
                    u.turn_wait = (legs, edge, pos)
                    libsumo.vehicle.setSpeed(u.vid, 0.0)  # brake (normal decel) and wait for room
                    return
                target = clear
        target = min(target, self._length(lane) - 0.05)
        if not self._spot_clear(u.vid, lane, target):
            u.turn_wait = (legs, edge, pos)
            libsumo.vehicle.setSpeed(u.vid, 0.0)  # brake (normal decel) and wait for room
            return
        u.turn_wait = None
        self._claim(lane, target)
        u.jump_artifact -= target - (1.0 - frac) * self._length(lane)  # counted as driven
        li = self._lane_index(new)
        x, y = libsumo.simulation.convert2D(new, target, li)
        self._halt(u)  # reversing starts from standstill
        libsumo.vehicle.moveToXY(u.vid, new, li, x, y, keepRoute=2)
        self._moved.add(u.vid)
        self._moved_from[u.vid] = libsumo.vehicle.getLaneID(u.vid)
        u.phase2 = legs
        u.jump_pos = target
        u.jump_dist0 = libsumo.vehicle.getDistance(u.vid)
        u.final_edge, u.final_pos = edge, pos
        self._emit(u.vid, "turn_back", (u.track[-1][1], u.track[-1][2]) if u.track else (x, y))

    def _halt(self, u: _Ugv) -> None:
        """Stand the UGV still at once for a move (its speed would carry over the jump)."""
        import libsumo

        libsumo.vehicle.setSpeedMode(u.vid, SPEED_MODE_DEFAULT & ~SPEED_MODE_MAX_DECEL)
        libsumo.vehicle.setSpeed(u.vid, 0.0)

    def _insertion_clear(self, vid: str, lane: str, back: float) -> bool:
        """Whether no vehicle that SUMO may insert in the next steps (departPos base, departSpeed
        max) on ``lane``'s edge, or on an edge before it that leads onto it, would find UGV ``vid``
        with its rear ``back`` m along ``lane`` too close to stop for.  A trip due at t' is inserted
        in the step that starts at or after t'; one waiting for room (pending) tries every step.
        One inserted on the edge ``vid`` leaves starts slowly enough: it is still there then."""
        import libsumo

        edge = libsumo.lane.getEdgeID(lane)
        here = libsumo.vehicle.getRoadID(vid)
        dt = float(self.cfg["step_length_s"])
        due = [r for dep, r in self._bg_depart if self.t - dt < dep <= self.t + 2 * dt]
        due += [libsumo.vehicle.getRoute(w)[:2] for w in libsumo.simulation.getPendingVehicles()]
        for r in due:
            if r[0] == here:
                continue
            if r[0] == edge:
                gap = back
            elif len(r) > 1 and r[1] == edge:
                gap = back + self._length(self._lane(r[0]))
            else:
                continue
            v = libsumo.lane.getMaxSpeed(self._lane(r[0]))  # its depart speed at most
            if gap - 5.0 < PLACE_GAP_M + v * 1.0 + v * v / (2.0 * 4.5):  # SUMO's default vType
                return False
        return True

    def _cross_to_turn_lane(self, u: _Ugv) -> None:
        """Cross a lane the UGV may not drive on (a bus lane, say) to the lane its turn leaves from.

        SUMO never changes lanes over a lane the vehicle may not use, so a UGV on the wrong side of
        it would wait at the end of its lane for ever.  It crosses at a standstill, at that point,
        when the spot is free."""
        import libsumo

        V = libsumo.vehicle
        if (self._length(u.lane) - u.s > 1.0 or V.getSpeed(u.vid) > 0.1 or V.isStopped(u.vid)
                or u.phase2 is not None or u.turn_wait is not None):
            return
        route, idx = V.getRoute(u.vid), V.getRouteIndex(u.vid)
        if not 0 <= idx < len(route) - 1 or route[idx] != u.edge:
            return
        best = {b[0]: b for b in V.getBestLanes(u.vid)}
        if u.lane not in best or best[u.lane][4]:
            return  # its lane goes on along the route

        def drivable(i: int) -> bool:
            allowed = libsumo.lane.getAllowed(f"{u.edge}_{i}")
            return "passenger" in allowed if allowed else (
                "passenger" not in libsumo.lane.getDisallowed(f"{u.edge}_{i}"))

        here = int(u.lane.rsplit("_", 1)[1])
        goes_on = [i for i in (int(ln.rsplit("_", 1)[1]) for ln, b in best.items() if b[4])
                   if drivable(i)]
        if not goes_on:
            return
        to = min(goes_on, key=lambda i: abs(i - here))
        if all(drivable(i) for i in range(min(here, to) + 1, max(here, to))):
            return  # SUMO changes lanes itself
        lane = f"{u.edge}_{to}"
        front = min(u.s, self._length(lane) - 0.05)
        if not self._spot_clear(u.vid, lane, front):
            return
        self._claim(lane, front)
        x, y = libsumo.simulation.convert2D(u.edge, front, to)
        self._halt(u)  # from standstill (released after the step of the move)
        V.moveToXY(u.vid, u.edge, to, x, y, keepRoute=2)
        self._moved.add(u.vid)
        self._moved_from[u.vid] = libsumo.vehicle.getLaneID(u.vid)
        self._crossed.add(u.vid)
        self._emit(u.vid, "cross", (float(x), float(y)))

    def _claim(self, lane: str, front: float) -> None:
        self._claims.setdefault(lane, []).append((front - UGV_LENGTH, front))

    def _lanes_into(self, lane: str) -> list[str]:
        """Lanes (internal ones included) whose vehicles can drive onto ``lane`` next."""
        import libsumo

        if self._incoming is None:
            inc: dict[str, list[str]] = {}
            for src in libsumo.lane.getIDList():
                for link in libsumo.lane.getLinks(src):
                    inc.setdefault(link[0], []).append(src)
                    if link[4]:
                        inc.setdefault(link[0], []).append(link[4])
            self._incoming = inc
        return self._incoming.get(lane, [])

    def _spot_clear(self, vid: str, lane: str, front: float) -> bool:
        """Whether a UGV placed at rest with its front ``front`` m along ``lane`` has room.

        No vehicle (nor a UGV placed in this step) may come within ``PLACE_GAP_M`` of its front
        or 0.3 m of its rear, and every moving one behind it, on the lane or up to
        ``LOOK_BACK_M`` upstream, can stop before it: gap >= v tau + v^2 / (2 decel) +
        max(minGap + 0.3, ``PLACE_GAP_M``).
        """
        import libsumo

        back = front - UGV_LENGTH
        if any(lo < front + PLACE_GAP_M and hi > back - PLACE_GAP_M
               for lo, hi in self._claims.get(lane, [])):
            return False

        def room(w: str) -> float:
            """Gap (m) that vehicle ``w`` behind the spot needs: 0.3 m standing, and when it moves
            what it needs to stop (v tau + v^2 / 2 decel) beyond its minGap and ``PLACE_GAP_M``."""
            v = libsumo.vehicle.getSpeed(w)
            if v < 0.1:
                return 0.3
            stop = v * libsumo.vehicle.getTau(w) + v * v / (2.0 * libsumo.vehicle.getDecel(w))
            return max(libsumo.vehicle.getMinGap(w) + 0.3, PLACE_GAP_M) + stop

        for w in libsumo.lane.getLastStepVehicleIDs(lane):
            if w == vid or w in self._moved:
                continue
            pw = libsumo.vehicle.getLanePosition(w)
            if pw >= front:
                if pw - libsumo.vehicle.getLength(w) < front + PLACE_GAP_M:
                    return False
            elif back - pw < room(w):
                return False
        if back < LOOK_BACK_M:
            # SUMO inserts the step's new vehicles before it carries out the moves asked for it:
            # one inserted (departSpeed max) in the step of the move ignores the UGV placed there
            if not self._insertion_clear(vid, lane, back):
                return False
            for src in self._lanes_into(lane):
                for w in libsumo.lane.getLastStepVehicleIDs(src):
                    if w == vid or w in self._moved or libsumo.vehicle.getSpeed(w) < 0.1:
                        continue  # (one standing on another lane cannot overlap the spot)
                    ahead = libsumo.lane.getLength(src) - libsumo.vehicle.getLanePosition(w)
                    if back + ahead < room(w):
                        return False
        return True

    def _retry_turns(self) -> bool:
        """Try again the turn-backs that wait for room; True if one can no longer be made."""
        import libsumo

        replan = False
        for u in self.ugvs:
            if u.turn_wait is None or u.done:
                continue
            legs, edge, pos = u.turn_wait
            if u.in_junction or self._opposite(u.edge) != legs[0]:
                u.turn_wait = None  # it rolled on while braking: decide again from where it is
                libsumo.vehicle.setSpeed(u.vid, -1.0)
                replan = True
                continue
            self._turn_back(u, legs, edge, pos)
        return replan

    # ------------------------------------------------------------------ main loop

    def run(self) -> MissionResult:
        import libsumo

        wall0 = time.perf_counter()
        self.plan_times: list[float] = []
        self.ap_times: list[float] = []
        error = ""
        teleports = 0
        steps = 0
        self._start_sumo()
        try:
            self._place_barriers()
            self._add_pois()
            self._add_background()
            for u in self.ugvs:
                if u.start == u.goal:
                    u.done = True
            if not all(u.done for u in self.ugvs):
                self._apply(self._decide())
            dt = float(self.cfg["step_length_s"])
            last_moved, last_move_t = 0.0, 0.0
            wait = 0
            pending = False
            while not all(u.done for u in self.ugvs):
                if self.t >= self.cfg["max_sim_time_s"]:
                    error = f"mission not finished after {self.cfg['max_sim_time_s']:.0f} s"
                    break
                libsumo.simulationStep()
                steps += 1
                for vid in self._crossed:  # the lane crossing is done: SUMO drives on
                    libsumo.vehicle.setSpeedMode(vid, SPEED_MODE_DEFAULT)
                    libsumo.vehicle.setSpeed(vid, -1.0)
                self._crossed = set()
                self.t = float(libsumo.simulation.getTime())
                tele = set(libsumo.simulation.getStartingTeleportIDList())
                self.background_removed += len(tele - {u.vid for u in self.ugvs})
                if tele & {u.vid for u in self.ugvs}:
                    teleports += 1
                    error = "a UGV was teleported (a teleport could pass a closed road)"
                    break
                crash = self._check_safety()
                if crash:
                    error = crash
                    break
                self._claims = {}
                new_event = self._observe(dt)
                new_event = self._retry_turns() or new_event
                moved = sum(u.cost for u in self.ugvs)
                if moved > last_moved + 1e-6 or new_event:
                    last_moved, last_move_t = moved, self.t
                elif self.t - last_move_t > self.cfg["stall_s"]:
                    error = f"no UGV moved for {self.cfg['stall_s']:.0f} s (gridlock)"
                    break
                pending = pending or new_event
                if pending:
                    in_junction = any(u.inserted and not u.done and (u.in_junction or u.phase2)
                                      for u in self.ugvs)
                    if in_junction and wait < self.cfg["decision_wait_steps"]:
                        wait += 1
                        continue
                    pending, wait = False, 0
                    if not all(u.done for u in self.ugvs):
                        self._apply(self._decide())
        except MissionError as exc:
            error = str(exc)
        except libsumo.TraCIException as exc:  # SUMO refused a command: a failed mission, not a crash
            error = f"SUMO refused a command at {self.t:.2f} s: {exc}".replace("\n", " ")
        finally:
            libsumo.close()
        reached = all(u.done for u in self.ugvs) and not error
        status_names = {UNKNOWN: "unknown", OPEN: "open", BLOCKED: "blocked"}
        return MissionResult(
            cost_per_ugv=[u.cost for u in self.ugvs],
            mission_time_s=self.t,
            reached=reached,
            decisions=len(self.plan_times),
            plan_times_s=self.plan_times,
            ap_times_s=self.ap_times,
            blocked_found=self.blocked_found,
            observations=self.observations,
            events=self.events,
            ugv_tracks=[u.track for u in self.ugvs],
            uav_tracks=[uav.track for uav in self.uavs],
            pbp_status={self._pbp_name(k): status_names[int(s)] for k, s in enumerate(self.status)},
            wall_s=time.perf_counter() - wall0,
            sim_steps=steps,
            teleports=teleports,
            background_vehicles=self.background_added,
            error=error,
            collisions=self.collisions,
            ugv_collisions=self.ugv_collisions,
            emergency_braking=self.emergency_braking,
            background_removed=self.background_removed,
        )

    def _check_safety(self) -> str:
        """Count this step's collisions and UGV emergency braking; the error of a UGV collision."""
        import libsumo

        error = ""
        ids = {u.vid for u in self.ugvs}
        pairs = set()
        for c in libsumo.simulation.getCollisions():
            pairs.add((c.collider, c.victim))
            if (c.collider, c.victim) in self._colliding:
                continue  # the same collision, still reported in the next step
            if self._moved_from.get(c.collider) == c.lane:
                # not a contact: in the step of a moveToXY, SUMO advances the vehicle along the
                # lane it leaves by the jump's length before placing it (its checked spot is free)
                continue
            self.collisions += 1
            if c.collider in ids or c.victim in ids:
                self.ugv_collisions += 1
                error = error or (f"UGV collision at {self.t:.2f} s: {c.collider} with {c.victim} "
                                  f"({c.type}) on lane {c.lane}")
        self._colliding = pairs
        moved, self._moved = self._moved, set()
        self._moved_from = {}
        limit = -(float(self.cfg["ugv_decel"]) + EMERGENCY_MARGIN)
        for u in self.ugvs:
            if not u.inserted or u.done or u.vid in moved:
                continue
            hard = libsumo.vehicle.getAcceleration(u.vid) < limit
            if hard and u.vid not in self._braking:
                self.emergency_braking += 1
            (self._braking.add if hard else self._braking.discard)(u.vid)
        return error

    def _reveal(self, k: int, robot: str, xy: tuple[float, float]) -> bool:
        """Record an observation of PBP ``k``; True if it was new."""
        import libsumo

        if self.status[k] != UNKNOWN:
            return False
        blocked = bool(self.world[k])
        self.status[k] = BLOCKED if blocked else OPEN
        self.observations += 1
        name = self._pbp_name(k)
        if blocked:
            self.blocked_found.append(name)
        libsumo.poi.setColor(f"pbp_{name}", (220, 30, 30, 255) if blocked else (40, 170, 60, 255))
        self._emit(robot, "observe", xy, k, "blocked" if blocked else "open")
        return True

    def _observe(self, dt: float) -> bool:
        """Read positions after a step; True if an event asks for a new decision."""
        import libsumo

        event = False
        arrived = set(libsumo.simulation.getArrivedIDList())
        for u in self.ugvs:
            if not u.inserted or u.done:
                continue
            if u.vid in arrived:  # left the network at the end of its route
                if u.edge == u.final_edge:
                    u.distance += max(self._length(self._lane(u.final_edge)) - u.s, 0.0)
                if u.hop is not None:  # it ran to the end of the leg before a gap: go on
                    self._reinsert(u, u.hop)
                    continue
                if u.final_is_goal:
                    self._finish(u)
                    event = True
                    continue
                raise MissionError(f"{u.vid} left the network before its goal")
            if u.vid not in libsumo.vehicle.getIDList():
                continue  # still waiting for insertion
            prev_edge, prev_s = u.edge, u.s
            u.distance = libsumo.vehicle.getDistance(u.vid)
            x, y = libsumo.vehicle.getPosition(u.vid)
            u.track.append((self.t, float(x), float(y)))
            road_id = libsumo.vehicle.getRoadID(u.vid)
            u.in_junction = road_id.startswith(":")
            if u.in_junction:  # u.edge / u.s keep the last road position
                route, idx = libsumo.vehicle.getRoute(u.vid), libsumo.vehicle.getRouteIndex(u.vid)
                u.committed = route[idx + 1] if 0 <= idx < len(route) - 1 else ""
                if 0 <= idx < len(route) and route[idx] != u.edge:
                    # it crossed a whole edge shorter than one step (e.g. 0.2 m) without being
                    # seen on it: SUMO counts it on that edge, at its end
                    u.edge, u.lane = route[idx], self._lane(route[idx])
                    u.s = self._length(u.lane)
                continue
            u.committed = ""
            u.edge = road_id
            u.lane = libsumo.vehicle.getLaneID(u.vid)
            u.s = libsumo.vehicle.getLanePosition(u.vid)
            if u.phase2 is not None:
                driven = max(u.s - (u.jump_pos or 0.0), 0.0) if u.edge == u.phase2[0] else 0.0
                u.jump_artifact += max(u.distance - u.jump_dist0 - driven, 0.0)
                prev_edge, prev_s = u.edge, u.jump_pos or 0.0
                legs, u.phase2 = u.phase2, None
                libsumo.vehicle.setSpeedMode(u.vid, SPEED_MODE_DEFAULT)  # moved: SUMO drives on
                libsumo.vehicle.setSpeed(u.vid, -1.0)
                if u.edge != legs[0]:
                    raise MissionError(f"{u.vid}: the move onto {legs[0]} failed "
                                       f"(it is on {u.edge})")
                if u.hop is None:  # after a turn-back the route is connected already
                    route_now, rest = self._connect(legs)
                    fe, fp = self._plan_final(u, route_now, rest, u.final_edge, u.final_pos)
                else:
                    route_now, (fe, fp) = legs, (u.final_edge, u.final_pos)
                libsumo.vehicle.setRoute(u.vid, route_now)
                self._set_final(u, fe, fp)
            if u.stop_pending and u.edge == u.final_edge:
                self._set_final(u, u.final_edge, u.final_pos)
            self._cross_to_turn_lane(u)
            slot = self.ng.edge_road.get(u.edge)
            if slot is not None:
                k = self._pbp_of_road(slot.road)
                if k >= 0 and self.status[k] == UNKNOWN:
                    half = 0.5 * self._length(u.lane)
                    before = prev_s if prev_edge == u.edge else 0.0
                    if before < half - POS_TOL <= u.s or (u.s >= half - POS_TOL
                                                         and prev_edge != u.edge):
                        event |= self._reveal(k, u.vid, (float(x), float(y)))
            if u.turn_wait is not None:
                continue  # stopped for a turn-back: its old action's end is not the new one's
            if u.hop is not None and u.phase2 is None and u.edge == u.final_edge and (
                    u.s + libsumo.vehicle.getSpeed(u.vid) * dt >= u.final_pos - 0.5):
                self._hop(u)  # at (or one step before) the end of the leg before the gap
                continue
            if u.edge == u.final_edge and u.s >= u.final_pos - POS_TOL and u.hop is None:
                if u.final_is_goal:
                    self._finish(u)
                    event = True
                elif libsumo.vehicle.isStopped(u.vid) and u.final_pbp < 0:
                    event = True  # finished an action that ends on a vertex
        for j, uav in enumerate(self.uavs):
            if uav.advance(dt, self.t):
                libsumo.poi.setPosition(f"uav{j}", uav.x, uav.y)
                k = uav.target
                uav.fly_to(None, None)
                if k is not None:
                    event |= self._reveal(k, f"uav{j}", (uav.x, uav.y))
                event = True
            elif uav.goal_xy is not None:
                libsumo.poi.setPosition(f"uav{j}", uav.x, uav.y)
                if uav.target is not None and self.status[uav.target] != UNKNOWN:
                    uav.fly_to(None, None)  # someone else saw it first
                    event = True
        return event

    def _finish(self, u: _Ugv) -> None:
        import libsumo

        u.done = True
        self._emit(u.vid, "goal", self._xy_of_vertex(u.goal))
        if u.vid in libsumo.vehicle.getIDList():
            libsumo.vehicle.remove(u.vid)
