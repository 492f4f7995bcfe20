"""The mission loop: step SUMO, observe the robots, update the belief and decide again at every
event."""

from __future__ import annotations

import contextlib
import logging
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.control import UgvControl
from sapcosim.cosim.mission.placement import Placement
from sapcosim.cosim.mission.records import CosimEvent, MissionError, MissionResult
from sapcosim.cosim.mission.routing import POS_TOL, Router
from sapcosim.cosim.mission.safety import SafetyMonitor
from sapcosim.cosim.mission.scene import (
    PBP_GREEN,
    PBP_RED,
    add_background,
    add_pois,
    midpoint_reachable,
    place_barriers,
    start_sumo,
)
from sapcosim.cosim.mission.ugv import Ugv
from sapcosim.cosim.uav import Uav
from sapcosim.networks.sumo_net import NetGraph
from sapcosim.sap.belief import TeamState
from sapcosim.sap.decision import Decision, Planner
from sapcosim.sap.errors import InputError
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN

LOG = logging.getLogger(__name__)
STATUS_NAMES = {UNKNOWN: "unknown", OPEN: "open", BLOCKED: "blocked"}
# steps a UGV waits to be inserted at the start of its first road before it is inserted with its
# rear at the junction instead (:meth:`UgvControl.insert_further`)
INSERT_RETRY_STEPS = 2


def sumo_api(gui: bool) -> Any:
    """The SUMO binding of a mission: libsumo (in process), or TraCI driving sumo-gui, which needs
    a display (an :class:`InputError` without one)."""
    if not gui:
        import libsumo

        return libsumo
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise InputError("--gui needs a display (neither DISPLAY nor WAYLAND_DISPLAY is set)")
    import traci

    return traci


def _sumo_lane_length(lane: str) -> float:
    """A lane's length (m) in the running SUMO."""
    import libsumo

    return float(libsumo.lane.getLength(lane))


class Mission:
    """One mission of ``planner`` in the hidden ``world`` on the SUMO network ``ng``.

    ``ugvs`` are ``(start, goal)`` vertex pairs and ``uav_starts`` vertices of ``ng.graph``;
    ``world`` is ``(K,)`` bool (True = blocked).  ``on_event`` receives every :class:`CosimEvent`
    as it happens (the live status of ``cosim run``).  :meth:`run` runs it once.
    """

    def __init__(self, ng: NetGraph, planner: Planner, world: np.ndarray,
                 ugvs: list[tuple[int, int]], uav_starts: list[int], rng: np.random.Generator,
                 config: CosimConfig | None = None, seed: int = 0, fcd_path: Path | None = None,
                 on_event: Callable[[CosimEvent], None] | None = None) -> None:
        self.ng = ng
        self.g = ng.graph
        self.planner = planner
        self.world = np.asarray(world, dtype=bool)
        self.rng = rng
        self.cfg = config if config is not None else CosimConfig()
        self.seed = seed
        self.fcd_path = fcd_path
        self.on_event = on_event
        self.traci: Any = None  # the libsumo module while the mission runs
        self.ugvs = [Ugv(f"ugv{i}", s, g) for i, (s, g) in enumerate(ugvs)]
        self.uavs = [Uav(float(self.g.xy[s, 0]), float(self.g.xy[s, 1]), self.cfg.speeds.uav_mps)
                     for s in uav_starts]
        self.status = self.g.initial_status()
        self.events: list[CosimEvent] = []
        self.t = 0.0
        self.blocked_found: list[str] = []
        self.cost_tracks: list[list[tuple[float, float]]] = [[(0.0, 0.0)] for _ in self.ugvs]
        self.observations = 0
        self.plan_times: list[float] = []
        self.ap_times: list[float] = []
        self.background_added = 0
        self.background_removed = 0  # background vehicles removed after a jam
        self.steps = 0
        self.teleports = 0
        self.router = Router(ng, _sumo_lane_length)

    def _emit(self, robot: str, event: str, xy: tuple[float, float], k: int = -1,
              status: str = "") -> None:
        ev = CosimEvent(round(self.t, 3), robot, event, round(xy[0], 2), round(xy[1], 2),
                        self.router.pbp_name(k) if k >= 0 else "", status)
        self.events.append(ev)
        if self.on_event is not None:
            self.on_event(ev)

    # ------------------------------------------------------------------ decisions

    def _state(self) -> TeamState:
        return TeamState(self.status.copy(), [self.control.position(u) for u in self.ugvs],
                         [u.goal for u in self.ugvs], [u.done for u in self.ugvs],
                         [(uav.x, uav.y) for uav in self.uavs])

    def _decide_and_apply(self) -> None:
        dec = self.planner.decide(self._state(), self.rng)
        self.plan_times.append(dec.plan_time_s)
        self.ap_times.append(dec.ap_time_s)
        LOG.info("decision %d at %.2f s: %.3f s (AP %.3f s)", len(self.plan_times), self.t,
                 dec.plan_time_s, dec.ap_time_s)
        self._apply(dec)

    def _apply(self, dec: Decision) -> None:
        """Reroute every UGV and retarget every UAV."""
        positions = [self.control.position(u) for u in self.ugvs]
        for u, pos, route in zip(self.ugvs, positions, dec.ugv_routes, strict=True):
            if u.done:
                continue
            self.control.cancel_turn_wait(u)
            if route is None:  # only possible on one-way streets that lead into a closed part
                raise MissionError(f"{u.vid} is trapped: no road that is not known to be blocked "
                                   f"leads to its goal")
            if not route:  # the hold action: it stays until the next decision
                if not any(t is not None and self.status[t] == UNKNOWN for t in dec.uav_targets) \
                        and not any(r for v, r in zip(self.ugvs, dec.ugv_routes, strict=True)
                                    if not v.done):
                    raise MissionError(f"{u.vid} was told to hold while no other robot acts "
                                       f"(nothing would end the hold)")
                self.control.hold(u)
            else:
                self.control.drive(u, pos, route, len(self.plan_times))
            u.blocked_ahead = -1
        n = self.g.n_vertices
        for uav, tgt in zip(self.uavs, dec.uav_targets, strict=True):
            if tgt is None or self.status[tgt] != UNKNOWN:
                uav.fly_to(None, None)
            else:
                uav.fly_to(tgt, (float(self.g.xy[n + tgt, 0]), float(self.g.xy[n + tgt, 1])))

    # ------------------------------------------------------------------ main loop

    def run(self) -> MissionResult:
        """Run the mission in a fresh SUMO (libsumo: one per process; sumo-gui through TraCI with
        ``cfg.gui``) and report it."""
        sumo = sumo_api(self.cfg.gui)
        wall0 = time.perf_counter()
        self.traci = sumo
        start_sumo(sumo, self.ng.path, self.cfg, self.seed, self.fcd_path)
        self.safety = SafetyMonitor(sumo, self.cfg)
        self.place = Placement(sumo, self.router, self.cfg, [])
        self.control = UgvControl(sumo, self.router, self.place, self.cfg, self.status,
                                  self.world, self._emit)
        error = ""
        try:
            place_barriers(sumo, self.router, self.world, self.cfg)
            add_pois(sumo, self.router, self.status, self.uavs)
            self.place.departures = self._add_background()
            self.background_added = len(self.place.departures)
            error = self._loop()
        except MissionError as exc:
            error = str(exc)
        except sumo.TraCIException as exc:  # SUMO refused a command: a failed mission, not a crash
            error = f"SUMO refused a command at {self.t:.2f} s: {exc}".replace("\n", " ")
        except getattr(sumo, "FatalTraCIError", ()) as exc:  # (a bad route file; sumo-gui closed)
            error = f"SUMO stopped at {self.t:.2f} s: {exc}".replace("\n", " ")
        finally:
            with contextlib.suppress(Exception):
                sumo.close()
        return self._result(error, time.perf_counter() - wall0)

    def _add_background(self) -> list[tuple[float, tuple[str, ...]]]:
        """The background traffic; each trip's departure (s) and first two edges."""
        return add_background(self.traci, self.router, self.world, self.cfg, self.seed)

    def _loop(self) -> str:
        """Step until every UGV is at its goal or the mission fails (then its error)."""
        traci = self.traci
        for u in self.ugvs:
            if u.start == u.goal:
                u.done = True
        if not all(u.done for u in self.ugvs):
            self._decide_and_apply()
        dt = float(self.cfg.step_length_s)
        last_moved, last_move_t = 0.0, 0.0
        wait = 0
        pending = False
        ugv_ids = {u.vid for u in self.ugvs}
        while not all(u.done for u in self.ugvs):
            if self.t >= self.cfg.max_sim_time_s:
                return f"mission not finished after {self.cfg.max_sim_time_s:.0f} s"
            traci.simulationStep()
            self.steps += 1
            for vid in self.control.crossed:  # the lane crossing is done: SUMO drives on
                self.control.release(vid)
            self.control.crossed = set()
            self.t = float(traci.simulation.getTime())
            tele = set(traci.simulation.getStartingTeleportIDList())
            self.background_removed += len(tele - ugv_ids)
            if tele & ugv_ids:
                self.teleports += 1
                return "a UGV was teleported (a teleport could pass a closed road)"
            crash = self.safety.check(self.t, self.ugvs, *self.place.take_moves())
            if crash:
                return crash
            self.place.new_step()
            new_event = self._observe_ugvs(dt)
            new_event = self._observe_uavs(dt) or new_event
            new_event = self.control.retry_turns(self.ugvs) or new_event
            self._record_costs()
            moved = sum(u.cost for u in self.ugvs)
            # (UGVs held for a UAV's observation stand by plan while it flies)
            holding = any(u.held and not u.done for u in self.ugvs) and any(
                uav.goal_xy is not None for uav in self.uavs)
            if moved > last_moved + 1e-6 or new_event or holding:
                last_moved, last_move_t = moved, self.t
            elif self.t - last_move_t > self.cfg.stall_s:
                return f"no UGV moved for {self.cfg.stall_s:.0f} s (gridlock)"
            pending = pending or new_event
            if pending:
                # (not for one stopped behind a closed road's barrier, which it has just seen
                # from inside the junction: it leaves the junction only by the new decision)
                in_junction = any(u.inserted and not u.done and (u.in_junction or u.move is not None)
                                  and u.blocked_ahead < 0 for u in self.ugvs)
                if in_junction and wait < self.cfg.decision_wait_steps:
                    wait += 1
                    continue
                pending, wait = False, 0
                if not all(u.done for u in self.ugvs):
                    self._decide_and_apply()
        return ""

    def _result(self, error: str, wall_s: float) -> MissionResult:
        # (a failure mid-step, e.g. a UGV that left the network after driving to its lane's end,
        # skips the step's own record: the cost tracks end at the final cost all the same)
        self._record_costs()
        return MissionResult(
            cost_per_ugv=[u.cost for u in self.ugvs],
            mission_time_s=self.t,
            reached=all(u.done for u in self.ugvs) and not error,
            decisions=len(self.plan_times),
            plan_times_s=self.plan_times,
            ap_times_s=self.ap_times,
            blocked_found=self.blocked_found,
            observations=self.observations,
            events=self.events,
            ugv_tracks=[u.track for u in self.ugvs],
            uav_tracks=[uav.track for uav in self.uavs],
            pbp_status={self.router.pbp_name(k): STATUS_NAMES[int(s)]
                        for k, s in enumerate(self.status)},
            wall_s=wall_s,
            sim_steps=self.steps,
            teleports=self.teleports,
            background_vehicles=self.background_added,
            error=error,
            collisions=self.safety.collisions,
            ugv_collisions=self.safety.ugv_collisions,
            emergency_braking=self.safety.emergency_braking,
            background_removed=self.background_removed + self.control.removed_behind,
            cost_tracks=self.cost_tracks,
        )

    def _record_costs(self) -> None:
        """Add ``(time_s, cost_m)`` to each UGV's cost track where its cost changed (the
        replay page's running cost)."""
        for u, track in zip(self.ugvs, self.cost_tracks, strict=True):
            cost = u.cost
            if abs(cost - track[-1][1]) > 1e-6:
                track.append((self.t, cost))

    # ------------------------------------------------------------------ observations

    def _reveal(self, k: int, robot: str, xy: tuple[float, float]) -> bool:
        """Record an observation of PBP ``k`` and of the other PBPs of its hazard group (one
        ``observe`` event each); True if it was new."""
        if self.status[k] != UNKNOWN:
            return False
        for m in [k, *(j for j in self.g.mates(k) if j != k)]:
            blocked = bool(self.world[m])
            self.status[m] = BLOCKED if blocked else OPEN
            self.observations += 1
            name = self.router.pbp_name(m)
            if blocked:
                self.blocked_found.append(name)
            self.traci.poi.setColor(f"pbp_{name}", PBP_RED if blocked else PBP_GREEN)
            self._emit(robot, "observe", xy, m, "blocked" if blocked else "open")
        return True

    def _observe_ugvs(self, dt: float) -> bool:
        """Read the UGVs' positions after a step; True if an event asks for a new decision."""
        traci = self.traci
        event = False
        arrived = set(traci.simulation.getArrivedIDList())
        present = None
        for u in self.ugvs:
            if not u.inserted or u.done:
                continue
            if u.vid in arrived:  # left the network at the end of its route
                event |= self._arrived(u)
                continue
            if not u.on_net:  # (the vehicle list only while one waits: a city's closed roads
                # hold hundreds of barrier vehicles, and reading them every step cost 1 s)
                if present is None:
                    present = set(traci.vehicle.getIDList())
                u.on_net = u.vid in present
                if u.on_net and u.depart_offset_m > 0.0:  # inserted along its first lane
                    u.jump_m -= u.depart_offset_m
                    u.depart_offset_m = 0.0
            if not u.on_net:  # still waiting for insertion
                if self._start_at_barrier(u):
                    event = True
                else:
                    u.waited += 1
                    if u.waited == INSERT_RETRY_STEPS:
                        self.control.insert_further(u)
                continue
            event |= self._observe_ugv(u, dt)
        return event

    def _arrived(self, u: Ugv) -> bool:
        """The UGV left the network at the end of its SUMO route; True if it reached its goal."""
        if u.edge == u.stop.edge:
            u.distance_m += max(self.router.length(self.router.lane(u.stop.edge)) - u.s, 0.0)
        if u.hop is not None:  # it ran to the end of the leg before a gap: go on
            self.control.reinsert(u)
            return False
        if u.stop.is_goal:
            self._finish(u)
            return True
        raise MissionError(f"{u.vid} left the network before its goal")

    def _observe_ugv(self, u: Ugv, dt: float) -> bool:
        """Update one UGV on the network; True if it observed a PBP or finished an action."""
        V = self.traci.vehicle
        event = False
        prev_edge, prev_s = u.edge, u.s
        x, y = self.control.read(u, self.t)
        if u.in_junction:  # (a closed road of a few metres may hold it up inside the junction)
            return self._see_barrier(u, x, y)
        if u.move is not None:
            landing = self.control.land(u)
            if self._same_road(prev_edge, u.edge):
                # turned back on its road: where it landed it has been already
                prev_edge, prev_s = u.edge, landing
            # (landed on another road: at or past that lane's midpoint it has reached the PBP)
        if u.reverse is not None:
            if self.control.reverse_step(u, dt):  # back at the junction: its action ends there
                if u.stop.is_goal:
                    self._finish(u)
                return True
            return False
        if u.stop.pending and u.edge == u.stop.edge:
            self.control.set_final(u, u.stop.edge, u.stop.pos_m)
        self.control.cross_to_turn_lane(u)
        slot = self.ng.edge_road.get(u.edge)
        if slot is not None:
            k = self.router.pbp_of_road(slot.road)
            if k >= 0 and self.status[k] == UNKNOWN:
                half = 0.5 * self.router.length(u.lane)
                before = prev_s if prev_edge == u.edge else 0.0
                if before < half - POS_TOL <= u.s or (u.s >= half - POS_TOL and prev_edge != u.edge):
                    event |= self._reveal(k, u.vid, (float(x), float(y)))
        event |= self._see_barrier(u, x, y)
        if u.turn_wait is not None or u.held:
            # stopped for a turn-back, or held: its old action's end is not the new one's
            return event
        if u.hop is not None and u.move is None and u.edge == u.stop.edge and (
                u.s + V.getSpeed(u.vid) * dt >= u.stop.pos_m - 0.5):
            self.control.hop(u)  # at (or one step before) the end of the leg before the gap
            return event
        if u.edge == u.stop.edge and u.s >= u.stop.pos_m - POS_TOL and u.hop is None:
            if u.stop.is_goal:
                self._finish(u)
                event = True
            elif V.isStopped(u.vid) and u.stop.pbp < 0:
                event = True  # finished an action that ends on a vertex
        return event

    def _same_road(self, a: str, b: str) -> bool:
        """Whether SUMO edges ``a`` and ``b`` belong to one road of the planning graph."""
        sa, sb = self.ng.edge_road.get(a), self.ng.edge_road.get(b)
        return a == b or (sa is not None and sb is not None and sa.road == sb.road)

    def _see_barrier(self, u: Ugv, x: float, y: float) -> bool:
        """A closed road of a few metres is seen from where the UGV stopped behind its barrier
        (:meth:`_facing_barrier`); True if that was a new observation."""
        if not self._facing_barrier(u):
            return False
        u.blocked_ahead = u.stop.pbp
        return self._reveal(u.stop.pbp, u.vid, (float(x), float(y)))

    def _facing_barrier(self, u: Ugv) -> bool:
        """Whether ``u``, driving to an unknown PBP whose closed lane is too short to drive up to
        its midpoint (:func:`~cosim.mission.scene.midpoint_reachable`), has stopped behind that
        lane's barrier, or waits at the end of its leg for room to turn onto that lane itself (a
        turn the junction does not offer, after reversing up a one-way road say), or waits to
        turn back onto it over the short other side of its road (rules 3): it has arrived at the
        PBP as far as it can and sees it closed.  (An open short lane it enters, and stops
        on at the PBP, as on any other.)"""
        k = u.stop.pbp
        if k < 0 or self.status[k] != UNKNOWN or not self.world[k]:
            return False
        if u.turn_wait is not None:
            end = u.turn_wait.end[0]
        else:
            end = u.hop.end[0] if u.hop is not None else u.stop.edge  # the PBP's lane
        if midpoint_reachable(self.router.length(self.router.lane(end)), self.cfg):
            return False
        V = self.traci.vehicle
        if V.getSpeed(u.vid) > 0.1:
            return False
        if u.turn_wait is not None:
            # waiting to turn back over a lane too short to hold it
            # (:meth:`~cosim.mission.control.UgvControl.turn_back`) straight onto the closed lane,
            # whose barrier takes the spot for good: it stands a lane's length from that lane
            slot = self.ng.edge_road.get(end)
            return (u.turn_wait.past_first and u.turn_wait.legs[1:2] == [end]
                    and slot is not None and self.router.pbp_of_road(slot.road) == k)
        if u.hop is not None:  # waiting at the end of its leg to turn onto the closed lane itself
            return (u.hop.legs[:1] == [end] and u.edge == u.stop.edge
                    and u.s >= u.stop.pos_m - 0.5 - POS_TOL)
        leader = V.getLeader(u.vid, 50.0)
        return bool(leader) and str(leader[0]).startswith(f"barrier_{end}_")

    def _start_at_barrier(self, u: Ugv) -> bool:
        """A UGV whose first road is a closed road of a few metres cannot enter SUMO: the road's
        barrier fills the lane it would be inserted on.  It stands at its start junction, at the
        road's PBP as far as it can get, and sees it closed (True: a new observation)."""
        k = u.stop.pbp
        if (k < 0 or self.status[k] != UNKNOWN or not self.world[k] or u.edge != u.stop.edge
                or midpoint_reachable(self.router.length(self.router.lane(u.edge)), self.cfg)):
            return False
        x, y = self.traci.simulation.convert2D(u.edge, 0.0, self.router.lane_index(u.edge))
        return self._reveal(k, u.vid, (float(x), float(y)))  # (where its first lane starts)

    def _observe_uavs(self, dt: float) -> bool:
        """Fly the UAVs one step; True if one arrived or lost its target to another robot."""
        poi = self.traci.poi
        event = False
        for j, uav in enumerate(self.uavs):
            if uav.advance(dt, self.t):
                poi.setPosition(f"uav{j}", uav.x, uav.y)
                k = uav.target
                uav.fly_to(None, None)
                if k is not None:
                    event |= self._reveal(k, f"uav{j}", (uav.x, uav.y))
                event = True
            elif uav.goal_xy is not None:
                poi.setPosition(f"uav{j}", uav.x, uav.y)
                if uav.target is not None and self.status[uav.target] != UNKNOWN:
                    uav.fly_to(None, None)  # someone else saw it first
                    event = True
        return event

    def _finish(self, u: Ugv) -> None:
        u.done = True
        self._emit(u.vid, "goal", self.router.xy(u.goal))
        if u.vid in self.traci.vehicle.getIDList():
            self.traci.vehicle.remove(u.vid)
