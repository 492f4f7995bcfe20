"""UGVs as SUMO vehicles: their planning position, their routes and stops, and the primitives of
a move by ``moveToXY``.

:class:`SumoUgvs` is handed the libsumo module (``traci``), as sumo-rl's ``TrafficSignal`` is handed
its connection; :class:`~cosim.mission.control.UgvControl` builds on it.  SUMO's router is never
asked for a UGV route, so closures cannot leak into the plan.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.placement import Placement
from sapcosim.cosim.mission.routing import Router
from sapcosim.cosim.mission.ugv import Hop, Ugv
from sapcosim.sap.status import UgvPos, at_node

SPEED_MODE_DEFAULT = 31  # SUMO speed mode: safe speed, max accel / decel, right of way, red lights
SPEED_MODE_MAX_DECEL = 4  # its bit for "regard the maximum deceleration"

#: ``emit(robot, event, xy, pbp, status)``: record an event at ``xy`` (m); ``pbp`` is a PBP index
#: (-1: none) and ``status`` a word about it
Emit = Callable[[str, str, tuple[float, float], int, str], None]


class SumoUgvs:
    """The UGVs in SUMO; ``status`` is the belief's PBP status array (updated in place by the
    mission), ``world`` the hidden one (True = blocked), ``emit(robot, event, xy)`` records an
    event."""

    def __init__(self, traci: Any, router: Router, placement: Placement, cfg: CosimConfig,
                 status: np.ndarray, world: np.ndarray, emit: Emit) -> None:
        self.traci = traci
        self.router = router
        self.place = placement
        self.cfg = cfg
        self.status = status
        self.world = world
        self.emit = emit
        self.crossed: set[str] = set()  # UGVs that crossed a lane in the last step
        self._departed: set[str] = set()
        self._reinserts = 0
        #: background vehicles removed after waiting behind a reversing UGV for good
        #: (:meth:`UgvControl.reverse_step`), counted in the result's ``background_removed``
        self.removed_behind = 0

    # ------------------------------------------------------------------ position

    def position(self, u: Ugv) -> UgvPos:
        """The UGV's position in the planning graph, from its SUMO edge and lane position."""
        if not u.inserted:
            return at_node(u.start)
        r = self.router
        if u.in_junction and u.committed in r.ng.edge_road:
            edge, frac = u.committed, 0.0  # it can only go on onto that edge
        else:
            edge, frac = u.edge, min(max(u.s / r.length(u.lane), 0.0), 1.0)
        return r.position(edge, frac, self.status, self.cfg.barrier_offset_m)

    def read(self, u: Ugv, t: float) -> tuple[float, float]:
        """Read the UGV's state after the step that ends at ``t`` (s); returns its (x, y) (m).

        Inside a junction ``u.edge``/``u.s`` keep its last road position and ``u.committed`` is
        the edge the junction leads it to.
        """
        V = self.traci.vehicle
        u.distance_m = V.getDistance(u.vid)
        x, y = V.getPosition(u.vid)
        u.track.append((t, float(x), float(y)))
        road_id = V.getRoadID(u.vid)
        u.in_junction = road_id.startswith(":")
        if u.in_junction:
            route, idx = V.getRoute(u.vid), V.getRouteIndex(u.vid)
            u.committed = route[idx + 1] if 0 <= idx < len(route) - 1 else ""
            if 0 <= idx < len(route) and route[idx] != u.edge:
                # it crossed a whole edge shorter than one step (e.g. 0.2 m) without being seen on
                # it: SUMO counts it on that edge, at its end
                u.edge, u.lane = route[idx], self.router.lane(route[idx])
                u.s = self.router.length(u.lane)
            return float(x), float(y)
        u.committed = ""
        u.edge = road_id
        u.lane = V.getLaneID(u.vid)
        u.s = V.getLanePosition(u.vid)
        return float(x), float(y)

    # ------------------------------------------------------------------ routes and stops

    def _plan_final(self, u: Ugv, route: list[str], rest: list[str] | None, edge: str,
                    pos: float) -> tuple[str, float]:
        """The stop that ends the SUMO route now: the action's end, or the end of the leg before a
        turn the UGV has to make itself (then ``u.hop``)."""
        if rest is None:
            u.hop = None
            return edge, pos
        u.hop = Hop(rest, (edge, pos))
        return route[-1], self.router.length(self.router.lane(route[-1]))

    def connect(self, u: Ugv, legs: list[str], edge: str, pos: float) -> tuple[list[str], str, float]:
        """``legs`` connected as far as SUMO can drive them, and the stop that ends them."""
        route, rest = self.router.connect(legs, self.status)
        fe, fp = self._plan_final(u, route, rest, edge, pos)
        return route, fe, fp

    def clear_stops(self, u: Ugv) -> None:
        """Remove every stop of the UGV's route."""
        vehicle = self.traci.vehicle
        for _ in range(len(vehicle.getStops(u.vid, 0)) + 1):
            if not vehicle.getStops(u.vid, 0):
                break
            vehicle.replaceStop(u.vid, 0, "")

    def set_final(self, u: Ugv, edge: str, pos: float) -> None:
        """Stop the UGV ``pos`` m along ``edge`` (asked again every step if SUMO refuses)."""
        u.stop.edge, u.stop.pos_m = edge, pos
        try:
            self.traci.vehicle.setStop(u.vid, edge, pos=pos, laneIndex=self.router.lane_index(edge),
                                       duration=1e7)
            u.stop.pending = False
        except self.traci.TraCIException:
            u.stop.pending = True  # too close to brake now: retried every step

    def reroute(self, u: Ugv, legs: list[str], edge: str, pos: float) -> None:
        """Give the UGV the SUMO route ``legs`` ending with a stop ``pos`` m along ``edge``."""
        same = (u.stop.edge == edge and abs(u.stop.pos_m - pos) < 1e-6 and not u.stop.pending
                and self.traci.vehicle.getStops(u.vid, 1))
        if not same:
            self.clear_stops(u)
        self.traci.vehicle.setRoute(u.vid, legs)
        if not same:
            self.set_final(u, edge, pos)

    def too_close_to_turn(self, u: Ugv) -> str:
        """The next edge of the UGV's route if it can no longer stop before its junction, else ''.

        Changing the turn of a vehicle that cannot stop any more would take it into the junction
        without yielding to the vehicles it must let pass.
        """
        vehicle = self.traci.vehicle
        route, idx = vehicle.getRoute(u.vid), vehicle.getRouteIndex(u.vid)
        if not 0 <= idx < len(route) - 1 or route[idx] != u.edge:
            return ""
        v = vehicle.getSpeed(u.vid)
        if v < 0.1:
            return ""  # standing: it may take any turn
        stop = v * float(self.cfg.step_length_s) + v * v / (2.0 * float(self.cfg.ugv_decel_mps2))
        return str(route[idx + 1]) if self.router.length(u.lane) - u.s < stop + 0.5 else ""

    # ------------------------------------------------------------------ moves

    def halt(self, u: Ugv) -> None:
        """Stand the UGV still at once for a move (its speed would carry over the jump)."""
        self.traci.vehicle.setSpeedMode(u.vid, SPEED_MODE_DEFAULT & ~SPEED_MODE_MAX_DECEL)
        self.traci.vehicle.setSpeed(u.vid, 0.0)

    def release(self, vid: str) -> None:
        """A move is done: SUMO drives the vehicle on."""
        self.traci.vehicle.setSpeedMode(vid, SPEED_MODE_DEFAULT)
        self.traci.vehicle.setSpeed(vid, -1.0)

    def move_to(self, u: Ugv, edge: str, lane_index: int, x: float, y: float, pos: float) -> None:
        """Move the UGV, from standstill, to ``(x, y)`` (m), ``pos`` m along ``edge``'s lane
        ``lane_index`` (SUMO carries it out in the next step).

        The move is given the lane's heading there: SUMO maps ``(x, y)`` to the nearest lane of
        the whole network, and where another road crosses or runs over this one (OSM: a street
        over or beside another of the same name) the heading tells them apart."""
        self.halt(u)  # a move starts from standstill
        length = self.router.length(f"{edge}_{lane_index}")
        a = max(min(pos, length) - 0.5, 0.0)
        b = min(a + 1.0, length)
        xa, ya = self.traci.simulation.convert2D(edge, a, lane_index)
        xb, yb = self.traci.simulation.convert2D(edge, b, lane_index)
        angle = (90.0 - math.degrees(math.atan2(yb - ya, xb - xa))) % 360.0  # SUMO: 0 = north
        self.traci.vehicle.moveToXY(u.vid, edge, lane_index, x, y, angle=angle, keepRoute=2)
        self.place.record_move(u.vid)
