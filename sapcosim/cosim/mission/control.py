"""UGV control: a decision's routes made SUMO routes, and the moves SUMO does not make itself
(turn-backs, reversing up a one-way road, turns the junction does not offer, lane crossings,
re-insertion).

A UGV moved by a turn stands still first and is placed only where
:class:`~cosim.mission.placement.Placement` finds room; else it waits.
"""

from __future__ import annotations

import contextlib
import math

from sapcosim.cosim.mission.placement import PLACE_GAP_M
from sapcosim.cosim.mission.records import MissionError
from sapcosim.cosim.mission.routing import POS_TOL
from sapcosim.cosim.mission.scene import BARRIER_TYPE, UGV_LENGTH, UGV_TYPE, midpoint_reachable
from sapcosim.cosim.mission.ugv import Hop, PendingMove, Reverse, TurnWait, Ugv
from sapcosim.cosim.mission.vehicles import SPEED_MODE_DEFAULT, SumoUgvs
from sapcosim.sap.status import BLOCKED, UNKNOWN, UgvPos

TURN_SHIFT = 0.2  # m: a turned-back UGV is placed this far on its new side of the turning point
#: the shortest lane a UGV can be placed on (its length and the gaps kept around it), metres
MIN_LANE_M = UGV_LENGTH + PLACE_GAP_M
#: seconds a reversing UGV waits for a teammate standing behind it before it squeezes past
PASS_AFTER_S = 5.0


class UgvControl(SumoUgvs):
    """Drives every UGV along the SUMO legs the router makes of the planner's routes."""

    def drive(self, u: Ugv, pos: UgvPos, route: list[int], decision: int) -> None:
        """Send the UGV, now at ``pos``, along the planner's ``route`` (decision number
        ``decision``)."""
        vehicle = self.traci.vehicle
        if u.held:  # the hold ends: SUMO drives it on
            u.held = False
            if u.inserted and u.move is None:
                self.release(u.vid)
        r = self.router
        legs, pbp = r.legs(pos, route)
        reverses = u.inserted and not u.in_junction and r.reverses(pos, route)
        if u.reverse is not None and not reverses:
            u.reverse = None  # the new decision drives on instead
            self.release(u.vid)
        if not legs and not reverses:
            return
        if legs:
            last_lane = r.lane(legs[-1])
            final_pos = 0.5 * r.length(last_lane) if pbp >= 0 else r.length(last_lane)
        u.stop.pbp = pbp
        u.stop.is_goal = pbp < 0 and route[-1] == u.goal
        if reverses:
            self.start_reverse(u, legs, (legs[-1], final_pos) if legs else (u.edge, 0.0))
            return
        if u.inserted and pos[1] < 0 and u.s < 1e-6 and legs[0] != u.edge:
            # still at the start of its first road (it has not moved yet): start again on the new
            # route instead of asking SUMO for a turn at the junction it stands on
            u.restart_odometer()
            u.inserted = False
        if not u.inserted:
            route_now, fe, fp = self.connect(u, legs, legs[-1], final_pos)
            rid = f"route_{u.vid}_{decision}"
            self.traci.route.add(rid, route_now)
            with contextlib.suppress(self.traci.TraCIException):
                vehicle.remove(u.vid)  # also a vehicle still waiting for insertion
            vehicle.add(u.vid, rid, typeID=UGV_TYPE, departPos="0", departSpeed="0",
                        departLane="best")
            u.inserted, u.depart_route, u.waited, u.depart_offset_m = True, rid, 0, 0.0
            u.on_net = False  # (until SUMO inserts it)
            u.edge, u.lane, u.s = legs[0], r.lane(legs[0]), 0.0
            self.set_final(u, fe, fp)
            if u.vid not in self._departed:
                self._departed.add(u.vid)
                self.emit(u.vid, "depart", r.xy(u.start), -1, "")
            return
        if vehicle.isStopped(u.vid):
            vehicle.resume(u.vid)
        nxt = u.committed if u.in_junction else self.too_close_to_turn(u)
        if nxt in r.ng.edge_road and legs and nxt not in legs and self._filled_by_barrier(nxt):
            # committed to a closed road its barrier fills (a few metres long): the UGV could
            # only wait behind the barrier for good; it turns where it stands onto its new road
            u.hop = Hop(list(legs), (legs[-1], final_pos))
            back = legs[0] == r.opposite(u.edge)  # (onto its own road's other side: a turn-back)
            if self.hop(u, "turn_back" if back else "turn", why_edge=nxt):
                return
            u.hop = None  # no room there yet: on as before (retried at the next decision)
        if nxt in r.ng.edge_road:
            # inside the junction, or too close to it to stop: the UGV goes on to the edge its
            # route leads to (SUMO wants [edge before the junction, edge it leads to, ...])
            legs = legs[legs.index(nxt):] if nxt in legs else [nxt, *legs]
            route_now, fe, fp = self.connect(u, legs, legs[-1], final_pos)
            self.reroute(u, [u.edge, *route_now], fe, fp)
            return
        opposite = r.opposite(u.edge)
        if u.edge in legs:  # on with its road (legs may start earlier along a merged road)
            legs = legs[legs.index(u.edge):]
            turn = False
        elif opposite and opposite in legs:
            legs = legs[legs.index(opposite):]
            turn = True
        else:
            legs = [u.edge, *legs]
            turn = False
        route_now, fe, fp = self.connect(u, legs, legs[-1], final_pos)
        if turn:
            self.turn_back(u, route_now, fe, fp)
        else:
            self.reroute(u, route_now, fe, fp)

    def hold(self, u: Ugv) -> None:
        """Hold the UGV where it is until the next decision (the planner's hold action, the empty
        route).  One not yet on the network stays at its start; one on a lane brakes to a
        standstill at SUMO's maximum deceleration (the metres it brakes are driven) and stands
        there.  A reversal or a turn the junction does not offer is given up where the UGV
        stands (the next decision starts from there); a move SUMO carries out in the next step
        lands first.  A ``hold`` event marks where a hold begins."""
        if u.inserted and u.vid not in self.traci.vehicle.getIDList():
            # added but still waiting for SUMO to insert it: taken back, it stays at its start
            with contextlib.suppress(self.traci.TraCIException):
                self.traci.vehicle.remove(u.vid)
            u.inserted = u.on_net = False
        if not u.held:
            x, y = (self.router.xy(u.start) if not u.inserted
                    else self.traci.vehicle.getPosition(u.vid))
            self.emit(u.vid, "hold", (float(x), float(y)), -1, "")
        u.held = True
        if not u.inserted:
            return
        u.hop = None
        u.reverse = None  # (each step of a reversal stands the UGV still: it stays so)
        if u.move is None:
            self.traci.vehicle.setSpeedMode(u.vid, SPEED_MODE_DEFAULT)
            self.traci.vehicle.setSpeed(u.vid, 0.0)

    def start_reverse(self, u: Ugv, legs: list[str], end: tuple[str, float]) -> None:
        """Reverse the UGV up its one-way road to the junction it entered from, then drive on
        along ``legs`` to ``end`` (a new decision during a reversal goes on with it)."""
        fresh = u.reverse is None
        u.hop = None
        old = u.reverse
        u.reverse = Reverse(legs, end, old.odometer_m if old is not None else None,
                            old.blocked_s if old is not None else 0.0)
        self.clear_stops(u)
        if self.traci.vehicle.isStopped(u.vid):
            self.traci.vehicle.resume(u.vid)
        self.halt(u)
        u.stop.edge, u.stop.pos_m = end
        if fresh:
            k, why = self._turn_reason(u, u.edge)
            x, y = self.traci.vehicle.getPosition(u.vid)
            self.emit(u.vid, "turn_back", (float(x), float(y)), k, why)

    def reverse_step(self, u: Ugv, dt: float) -> bool:
        """One step of a reversal (``dt`` s at the UGV's speed; it waits while a vehicle behind
        leaves no room).  True when the UGV is back at the junction and its action ends there."""
        rv = u.reverse
        assert rv is not None
        r = self.router
        V = self.traci.vehicle
        if rv.odometer_m is not None:  # SUMO's getDistance follows the lane position (it falls
            u.jump_m += u.distance_m - rv.odometer_m  # as the UGV reverses): not the drive
            rv.odometer_m = None
        home = min(UGV_LENGTH, r.length(u.lane) - 0.05)  # its rear at the junction
        if u.s <= home + 1e-6:
            u.reverse = None
            if not rv.legs:
                return True
            u.hop = Hop(rv.legs, rv.end, u.s)  # the turn into the next road, made by the UGV
            u.stop.edge, u.stop.pos_m = u.edge, u.s  # (retried every step until there is room)
            self.hop(u)
            return False
        step = min(self.cfg.speeds.ugv_mps * dt, u.s - home)
        li = r.lane_index(u.edge)
        if not self.place.spot_clear(u.vid, u.lane, u.s - step):
            if rv.legs and self._teammate_behind(u):
                rv.blocked_s += dt
                if rv.blocked_s >= PASS_AFTER_S:
                    # a teammate that drove onto the one-way road behind it waits for it to go
                    # on, and it waits for the teammate to make room: neither would ever move.
                    # It squeezes past to the junction (the rest of the lane counted as driven,
                    # as at the end of any reversal) and turns into its next road there
                    u.reverse = None
                    u.hop = Hop(rv.legs, rv.end, u.s)
                    u.stop.edge, u.stop.pos_m = u.edge, u.s  # (retried every step until room)
                    self.hop(u)
            else:
                rv.blocked_s = 0.0
                # traffic that followed it onto the one-way road waits behind it for good, and
                # SUMO gives up only a lane's first vehicle in a jam: a car that has stood there
                # for background_stuck_s gives up as in any jam, and leaves the road
                for w in self._cars_stuck_behind(u):
                    self.traci.vehicle.remove(w)
                    self.removed_behind += 1
            return False  # no room behind it yet
        rv.blocked_s = 0.0
        x, y = self.traci.simulation.convert2D(u.edge, u.s - step, li)
        rv.odometer_m = u.distance_m
        u.jump_m -= step  # reversing is driving
        self.halt(u)
        V.moveToXY(u.vid, u.edge, li, x, y, angle=V.getAngle(u.vid), keepRoute=2)
        self.place.record_move(u.vid)
        return False

    def _cars_stuck_behind(self, u: Ugv) -> list[str]:
        """The cars (neither UGVs nor barriers) in the queue right behind ``u`` on its lane, nearest
        first, that have stood still for ``background_stuck_s`` (SUMO's waiting time): the queue
        ends at the first UGV, barrier, moving vehicle or car that has waited less."""
        vehicle = self.traci.vehicle
        behind = sorted(((vehicle.getLanePosition(w), w)
                         for w in self.traci.lane.getLastStepVehicleIDs(u.lane) if w != u.vid),
                        reverse=True)
        stuck: list[str] = []
        for pos, w in behind:
            if pos >= u.s:
                continue  # (ahead of it)
            if (vehicle.getTypeID(w) in (UGV_TYPE, BARRIER_TYPE)
                    or vehicle.getWaitingTime(w) < self.cfg.background_stuck_s):
                break
            stuck.append(w)
        return stuck

    def _teammate_behind(self, u: Ugv) -> bool:
        """Whether another UGV of the team stands still behind ``u`` on its lane."""
        vehicle = self.traci.vehicle
        return any(w != u.vid and vehicle.getTypeID(w) == UGV_TYPE
                   and vehicle.getLanePosition(w) < u.s and vehicle.getSpeed(w) < 0.1
                   for w in self.traci.lane.getLastStepVehicleIDs(u.lane))

    def cancel_turn_wait(self, u: Ugv) -> None:
        """A new decision replaces the turn-back the UGV waited for."""
        if u.turn_wait is not None:
            u.turn_wait = None
            self.traci.vehicle.setSpeed(u.vid, -1.0)

    # ------------------------------------------------------------------ moves SUMO does not make

    def reinsert(self, u: Ugv) -> None:
        """Put a UGV that left the network at the end of its route back at the start of its hop's
        legs (its own turn)."""
        assert u.hop is not None
        legs, (edge, pos) = u.hop.legs, u.hop.end
        u.restart_odometer()
        route_now, fe, fp = self.connect(u, legs, edge, pos)
        rid = f"route_{u.vid}_re{self._reinserts}"
        self._reinserts += 1
        self.traci.route.add(rid, route_now)
        self.traci.vehicle.add(u.vid, rid, typeID=UGV_TYPE, departPos="0", departSpeed="0",
                               departLane="best")
        u.depart_route, u.waited, u.depart_offset_m, u.on_net = rid, 0, 0.0, False
        u.edge, u.lane, u.s, u.committed = route_now[0], self.router.lane(route_now[0]), 0.0, ""
        self.set_final(u, fe, fp)
        self.emit(u.vid, "turn", (u.track[-1][1], u.track[-1][2]) if u.track else (0.0, 0.0), -1, "")

    def insert_further(self, u: Ugv) -> None:
        """Insert again, its rear at the junction, a UGV that SUMO could not insert at the start
        of its first road: inserted there, its rear would reach back over the junction onto the
        roads into it, where something stands at their end (a closed road's barrier, another
        UGV).  The metres it is put along count as driven; not past its stop."""
        r = self.router
        pos = min(UGV_LENGTH, r.length(u.lane) - 0.05)
        if u.stop.edge == u.edge:
            pos = min(pos, u.stop.pos_m)
        if pos <= 0.1:
            return
        vehicle = self.traci.vehicle
        with contextlib.suppress(self.traci.TraCIException):
            vehicle.remove(u.vid)
        vehicle.add(u.vid, u.depart_route, typeID=UGV_TYPE, departPos=f"{pos:.2f}",
                    departSpeed="0", departLane=str(r.lane_index(u.edge)))
        # until SUMO has inserted it the UGV stands at its start (u.s stays); then the metres it
        # was put along count as driven (the odometer starts at the new spot)
        u.depart_offset_m, u.on_net = pos, False
        self.set_final(u, u.stop.edge, u.stop.pos_m)

    def hop(self, u: Ugv, event: str = "turn", front: float = 0.5,
            why_edge: str | None = None) -> bool:
        """Make a turn that the junction does not offer: onto the next leg, its front ``front`` m
        along it.  False if there is no room there yet (nothing changes).  A ``turn_back``
        event's reason is read from ``why_edge`` (default: the UGV's edge)."""
        assert u.hop is not None
        r = self.router
        while len(u.hop.legs) > 1 and r.length(r.lane(u.hop.legs[0])) < MIN_LANE_M:
            # a lane shorter than a UGV (OSM imports have some of 0.2 m) cannot hold it: SUMO
            # would place it on a neighbouring edge; it lands on the leg after
            u.hop.legs = u.hop.legs[1:]
            if u.hop.driven_m is not None:
                u.hop.driven_m = None  # (the straight line of the move, the short lane included)
        nxt = u.hop.legs[0]
        if front < MIN_LANE_M and self._barrier_into(r.lane(nxt)):
            # its rear would reach back over the junction onto a closed road's lane, whose
            # barrier stands at the lane's end: SUMO counts that a collision.  Wholly on the lane
            front = MIN_LANE_M
        target = min(front, r.length(r.lane(nxt)) - 0.05)
        if u.hop.end[0] == nxt:  # never past the action's end (a PBP's midpoint on a short lane)
            target = min(target, max(u.hop.end[1], 0.05))
        if not self.place.spot_clear(u.vid, r.lane(nxt), target):
            return False  # no room at the start of the next leg: wait at the end of this one
        hop = u.hop
        rest, (edge, pos) = hop.legs, hop.end
        u.hop = None
        if self.traci.vehicle.isStopped(u.vid):
            self.traci.vehicle.resume(u.vid)
        self.clear_stops(u)
        li = r.lane_index(nxt)
        self.place.claim(r.lane(nxt), target)
        x, y = self.traci.simulation.convert2D(nxt, target, li)
        x0, y0 = self.traci.vehicle.getPosition(u.vid)
        turn = hop.driven_m + target if hop.driven_m is not None else math.hypot(x - x0, y - y0)
        u.jump_m -= turn  # the turn itself counts as driven
        self.move_to(u, nxt, li, x, y, target)
        u.move = PendingMove(rest, target, self.traci.vehicle.getDistance(u.vid))
        u.stop.edge, u.stop.pos_m = edge, pos
        k, why = self._turn_reason(u, why_edge or u.edge) if event == "turn_back" else (-1, "")
        self.emit(u.vid, event, (x0, y0), k, why)
        return True

    def turn_back(self, u: Ugv, legs: list[str], edge: str, pos: float) -> None:
        """Turn the UGV around on its road: onto the opposite lane at the mirrored point.

        The UGV stops first; if the spot it would take is not free (another vehicle there, or one
        behind it that could not stop), it waits stopped until it is (``u.turn_wait``).
        """
        r = self.router
        self.clear_stops(u)
        new = legs[0]
        lane = r.lane(new)
        if r.length(lane) < MIN_LANE_M and (len(legs) > 1 or u.hop is not None):
            # the opposite lane cannot hold the UGV (see hop): the turn lands on the leg after
            self._turn_onto_next_leg(u, legs, edge, pos)
            return
        frac = u.s / r.length(u.lane)
        target = (1.0 - frac) * r.length(lane) + TURN_SHIFT
        k = r.pbp_of_road(r.ng.edge_road[new].road)
        # wholly on the new lane: a rear left in the junction waits for room behind anything that
        # stands at the end of a lane into it (a closed road's barrier) or is hit by cross traffic
        lo = UGV_LENGTH + PLACE_GAP_M
        if k >= 0 and self.status[k] == UNKNOWN and target < 0.5 * r.length(lane):
            lo = min(lo, 0.5 * r.length(lane) - 2 * POS_TOL)  # not past an unseen PBP
        target = max(target, lo)
        if k >= 0 and self.world[k]:
            # the new lane has a barrier just past its midpoint: never place the UGV on it
            half = 0.5 * r.length(lane)
            clear = half + self.cfg.barrier_offset_m + UGV_LENGTH + 0.5
            if half - 0.5 < target < clear:
                if clear > r.length(lane) - 0.05 and (len(legs) > 1 or u.hop is not None):
                    # too short a lane to hold the UGV past its barrier: the turn ends at the
                    # lane's end, so the UGV goes on wholly on the next leg
                    self._turn_onto_next_leg(u, legs, edge, pos)
                    return
                target = clear
        target = min(target, r.length(lane) - 0.05)
        if edge == new:  # never past the action's end (a PBP's midpoint on a short lane)
            target = min(target, max(pos, 0.05))
        if not self.place.spot_clear(u.vid, lane, target):
            self._wait_for_room(u, legs, edge, pos)
            return
        u.turn_wait = None
        self.place.claim(lane, target)
        u.jump_m -= target - (1.0 - frac) * r.length(lane)  # counted as driven
        li = r.lane_index(new)
        x, y = self.traci.simulation.convert2D(new, target, li)
        self.move_to(u, new, li, x, y, target)  # reversing starts from standstill
        u.move = PendingMove(legs, target, self.traci.vehicle.getDistance(u.vid))
        u.stop.edge, u.stop.pos_m = edge, pos
        k, why = self._turn_reason(u, u.edge)
        self.emit(u.vid, "turn_back", (u.track[-1][1], u.track[-1][2]) if u.track else (x, y), k, why)

    def _turn_onto_next_leg(self, u: Ugv, legs: list[str], edge: str, pos: float) -> None:
        """Turn back past ``legs[0]``, which cannot hold the UGV: a hop onto the leg after it (or
        the pending hop's legs), or, without room there yet, wait for it."""
        saved = u.hop
        u.hop = Hop([*legs[1:], *(saved.legs if saved else [])], saved.end if saved else (edge, pos))
        if self.hop(u, "turn_back", UGV_LENGTH + PLACE_GAP_M):
            u.turn_wait = None
            return
        u.hop = saved
        self._wait_for_room(u, legs, edge, pos, past_first=True)

    def _barrier_into(self, lane: str) -> bool:
        """Whether a closed road's barrier stands on a lane that leads onto ``lane``."""
        vehicles = self.traci.lane.getLastStepVehicleIDs
        return any(v.startswith("barrier_") for src in self.place.lanes_into(lane)
                   for v in vehicles(src))

    def _filled_by_barrier(self, edge: str) -> bool:
        """Whether ``edge`` belongs to a road known to be closed whose barrier leaves no room to
        drive up to its PBP (:func:`~cosim.mission.scene.midpoint_reachable`)."""
        r = self.router
        slot = r.ng.edge_road.get(edge)
        k = r.pbp_of_road(slot.road) if slot is not None else -1
        return (k >= 0 and self.status[k] == BLOCKED
                and not midpoint_reachable(r.length(r.lane(edge)), self.cfg))

    def _turn_reason(self, u: Ugv, edge: str) -> tuple[int, str]:
        """Why the UGV turns back on ``edge``: its road's PBP is known blocked (``pbp_blocked``,
        with the PBP), or it has just found the closed road in front of it blocked
        (``u.blocked_ahead``, also ``pbp_blocked``), or the new decision goes the other way
        (``replan``)."""
        slot = self.router.ng.edge_road.get(edge)
        k = self.router.pbp_of_road(slot.road) if slot is not None else -1
        if k >= 0 and self.status[k] == BLOCKED:
            return k, "pbp_blocked"
        if u.blocked_ahead >= 0:
            return u.blocked_ahead, "pbp_blocked"
        return -1, "replan"

    def _wait_for_room(self, u: Ugv, legs: list[str], edge: str, pos: float,
                       past_first: bool = False) -> None:
        u.turn_wait = TurnWait(legs, (edge, pos), past_first)
        self.traci.vehicle.setSpeed(u.vid, 0.0)  # brake (normal decel) and wait for room

    def retry_turns(self, ugvs: list[Ugv]) -> bool:
        """Try again the turn-backs that wait for room; True if one can no longer be made."""
        replan = False
        for u in ugvs:
            if u.turn_wait is None or u.done:
                continue
            legs, (edge, pos) = u.turn_wait.legs, u.turn_wait.end
            if u.in_junction or self.router.opposite(u.edge) != legs[0]:
                u.turn_wait = None  # it rolled on while braking: decide again from where it is
                self.traci.vehicle.setSpeed(u.vid, -1.0)
                replan = True
                continue
            self.turn_back(u, legs, edge, pos)
        return replan

    def land(self, u: Ugv) -> float:
        """After the step of a move: count the jump out of the odometer and set the route.

        Returns where the UGV landed (m along its lane)."""
        assert u.move is not None
        mv, u.move = u.move, None
        driven = max(u.s - mv.landing_m, 0.0) if u.edge == mv.legs[0] else 0.0
        u.jump_m += max(u.distance_m - mv.odometer0_m - driven, 0.0)
        if u.held:  # it stands where it landed until the next decision
            self.traci.vehicle.setSpeedMode(u.vid, SPEED_MODE_DEFAULT)
        else:
            self.release(u.vid)
        if u.edge != mv.legs[0]:
            raise MissionError(f"{u.vid}: the move onto {mv.legs[0]} failed (it is on {u.edge})")
        if u.hop is None:  # after a turn-back the route is connected already
            route_now, fe, fp = self.connect(u, mv.legs, u.stop.edge, u.stop.pos_m)
        else:
            route_now, fe, fp = mv.legs, u.stop.edge, u.stop.pos_m
        self.traci.vehicle.setRoute(u.vid, route_now)
        self.set_final(u, fe, fp)
        return mv.landing_m

    def cross_to_turn_lane(self, u: Ugv) -> None:
        """Cross a lane the UGV may not drive on (a bus lane, say) to the lane its turn leaves from.

        SUMO never changes lanes over a lane the vehicle may not use, so a UGV on the wrong side of
        it would wait at the end of its lane for ever.  It crosses at a standstill, at that point,
        when the spot is free."""
        traci, r = self.traci, self.router
        V = traci.vehicle
        if (r.length(u.lane) - u.s > 1.0 or V.getSpeed(u.vid) > 0.1 or V.isStopped(u.vid)
                or u.move is not None or u.turn_wait is not None):
            return
        route, idx = V.getRoute(u.vid), V.getRouteIndex(u.vid)
        if not 0 <= idx < len(route) - 1 or route[idx] != u.edge:
            return
        best = {b[0]: b for b in V.getBestLanes(u.vid)}
        if u.lane not in best or best[u.lane][4]:
            return  # its lane goes on along the route

        def drivable(i: int) -> bool:
            allowed = traci.lane.getAllowed(f"{u.edge}_{i}")
            return "passenger" in allowed if allowed else (
                "passenger" not in traci.lane.getDisallowed(f"{u.edge}_{i}"))

        here = int(u.lane.rsplit("_", 1)[1])
        goes_on = [i for i in (int(ln.rsplit("_", 1)[1]) for ln, b in best.items() if b[4])
                   if drivable(i)]
        if not goes_on:
            return
        to = min(goes_on, key=lambda i: abs(i - here))
        if all(drivable(i) for i in range(min(here, to) + 1, max(here, to))):
            return  # SUMO changes lanes itself
        lane = f"{u.edge}_{to}"
        front = min(u.s, r.length(lane) - 0.05)
        if not self.place.spot_clear(u.vid, lane, front):
            return
        self.place.claim(lane, front)
        x, y = traci.simulation.convert2D(u.edge, front, to)
        self.move_to(u, u.edge, to, x, y, front)  # from standstill (released after the move's step)
        self.crossed.add(u.vid)
        self.emit(u.vid, "cross", (float(x), float(y)), -1, "")
