"""Where a UGV moved by a turn may be put down: room on the lane, and no vehicle behind it (on the
lane, upstream of it, or about to be inserted) that could not stop for it.

A :class:`Placement` also keeps the moves of the current step: the spans they claimed and the
vehicles moved by ``moveToXY`` (with the lane each left), which the safety check reads.
"""

from __future__ import annotations

from typing import Any

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.routing import Router
from sapcosim.cosim.mission.scene import UGV_LENGTH

PLACE_GAP_M = 1.5  # m kept free in front of and behind a UGV placed by a turn
LOOK_BACK_M = 60.0  # m upstream of a placed UGV in which approaching vehicles must be able to stop


class Placement:
    """Room checks for UGVs placed by ``moveToXY`` (``traci``: the libsumo module).

    ``departures`` are the background trips' departure times (s) and first two edges.
    """

    def __init__(self, traci: Any, router: Router, cfg: CosimConfig,
                 departures: list[tuple[float, tuple[str, ...]]]) -> None:
        self.traci = traci
        self.router = router
        self.cfg = cfg
        self.departures = departures
        self.moved: set[str] = set()  # UGVs moved by moveToXY since the last step
        self.moved_from: dict[str, str] = {}  # ... and the lane each left
        self._claims: dict[str, list[tuple[float, float]]] = {}  # lane -> spans taken this step
        self._incoming: dict[str, list[str]] | None = None  # lane -> lanes leading into it

    def record_move(self, vid: str) -> None:
        """``vid`` was just moved by ``moveToXY`` (SUMO carries it out in the next step)."""
        self.moved.add(vid)
        self.moved_from[vid] = self.traci.vehicle.getLaneID(vid)

    def take_moves(self) -> tuple[set[str], dict[str, str]]:
        """The vehicles moved before the step just made and the lanes they left; starts afresh."""
        moved, moved_from = self.moved, self.moved_from
        self.moved, self.moved_from = set(), {}
        return moved, moved_from

    def new_step(self) -> None:
        """Forget the spans claimed in the last step."""
        self._claims = {}

    def claim(self, lane: str, front: float) -> None:
        """A UGV is placed with its front ``front`` m along ``lane`` in this step."""
        self._claims.setdefault(lane, []).append((front - UGV_LENGTH, front))

    def lanes_into(self, lane: str) -> list[str]:
        """Lanes (internal ones included) whose vehicles can drive onto ``lane`` next."""
        if self._incoming is None:
            inc: dict[str, list[str]] = {}
            for src in self.traci.lane.getIDList():
                for link in self.traci.lane.getLinks(src):
                    inc.setdefault(link[0], []).append(src)
                    if link[4]:
                        inc.setdefault(link[0], []).append(link[4])
            self._incoming = inc
        return self._incoming.get(lane, [])

    def insertion_clear(self, vid: str, lane: str, back: float) -> bool:
        """Whether no vehicle that SUMO may insert in the next steps (departPos base, departSpeed
        max) on ``lane``'s edge, or on an edge before it that leads onto it, would find UGV ``vid``
        with its rear ``back`` m along ``lane`` too close to stop for.  A trip due at t' is inserted
        in the step that starts at or after t'; one waiting for room (pending) tries every step.
        One inserted on the edge ``vid`` leaves starts slowly enough: it is still there then."""
        traci = self.traci
        edge = traci.lane.getEdgeID(lane)
        here = traci.vehicle.getRoadID(vid)
        dt = float(self.cfg.step_length_s)
        t = float(traci.simulation.getTime())
        due = [r for dep, r in self.departures if t - dt < dep <= t + 2 * dt]
        due += [traci.vehicle.getRoute(w)[:2] for w in traci.simulation.getPendingVehicles()]
        for r in due:
            if r[0] == here:
                continue
            if r[0] == edge:
                gap = back
            elif len(r) > 1 and r[1] == edge:
                gap = back + self.router.length(self.router.lane(r[0]))
            else:
                continue
            v = traci.lane.getMaxSpeed(self.router.lane(r[0]))  # its depart speed at most
            if gap - 5.0 < PLACE_GAP_M + v * 1.0 + v * v / (2.0 * 4.5):  # SUMO's default vType
                return False
        return True

    def _room(self, w: str) -> float:
        """Gap (m) that vehicle ``w`` behind the spot needs: 0.3 m standing, and when it moves what
        it needs to stop (v tau + v^2 / 2 decel) beyond its minGap and ``PLACE_GAP_M``."""
        vehicle = self.traci.vehicle
        v = vehicle.getSpeed(w)
        if v < 0.1:
            return 0.3
        stop = v * vehicle.getTau(w) + v * v / (2.0 * vehicle.getDecel(w))
        return float(max(vehicle.getMinGap(w) + 0.3, PLACE_GAP_M) + stop)

    def spot_clear(self, vid: str, lane: str, front: float) -> bool:
        """Whether a UGV placed at rest with its front ``front`` m along ``lane`` has room.

        No vehicle (nor a UGV placed in this step) may come within ``PLACE_GAP_M`` of its front
        or 0.3 m of its rear, and every moving one behind it, on the lane or up to
        ``LOOK_BACK_M`` upstream, can stop before it: gap >= v tau + v^2 / (2 decel) +
        max(minGap + 0.3, ``PLACE_GAP_M``).
        """
        traci = self.traci
        back = front - UGV_LENGTH
        if any(lo < front + PLACE_GAP_M and hi > back - PLACE_GAP_M
               for lo, hi in self._claims.get(lane, [])):
            return False
        for w in traci.lane.getLastStepVehicleIDs(lane):
            if w == vid or w in self.moved:
                continue
            pw = traci.vehicle.getLanePosition(w)
            if pw >= front:
                if pw - traci.vehicle.getLength(w) < front + PLACE_GAP_M:
                    return False
            elif back - pw < self._room(w):
                return False
        if back < LOOK_BACK_M:
            # SUMO inserts the step's new vehicles before it carries out the moves asked for it:
            # one inserted (departSpeed max) in the step of the move ignores the UGV placed there
            if not self.insertion_clear(vid, lane, back):
                return False
            for src in self.lanes_into(lane):
                for w in traci.lane.getLastStepVehicleIDs(src):
                    if w == vid or w in self.moved or traci.vehicle.getSpeed(w) < 0.1:
                        continue  # (one standing on another lane cannot overlap the spot)
                    ahead = traci.lane.getLength(src) - traci.vehicle.getLanePosition(w)
                    if back + ahead < self._room(w):
                        return False
        return True
