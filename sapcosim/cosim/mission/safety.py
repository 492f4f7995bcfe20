"""The mission's safety record: collisions (a UGV's ends the mission) and UGV emergency braking."""

from __future__ import annotations

from typing import Any

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.ugv import Ugv

EMERGENCY_MARGIN = 0.5  # m/s^2 beyond the UGV's comfortable decel that counts as emergency braking


class SafetyMonitor:
    """Counts what SUMO reports after each step (``traci``: the libsumo module).

    ``collisions`` counts every collision (one per pair of vehicles and contact, background
    traffic included), ``ugv_collisions`` those with a UGV as collider or victim, and
    ``emergency_braking`` the UGV episodes of decelerating harder than the vType's decel by more
    than ``EMERGENCY_MARGIN``.
    """

    def __init__(self, traci: Any, cfg: CosimConfig) -> None:
        self.traci = traci
        self.cfg = cfg
        self.collisions = 0
        self.ugv_collisions = 0
        self.emergency_braking = 0
        self._colliding: set[tuple[str, str]] = set()  # pairs reported in the last step
        self._braking: set[str] = set()  # UGVs inside an emergency-braking episode

    def check(self, t: float, ugvs: list[Ugv], moved: set[str], moved_from: dict[str, str]) -> str:
        """Count this step's collisions and emergency braking; the error of a UGV collision ("" if
        none).  ``moved``: UGVs moved by ``moveToXY`` in this step, and the lanes they left."""
        error = ""
        ids = {u.vid for u in ugvs}
        pairs = set()
        for c in self.traci.simulation.getCollisions():
            pairs.add((c.collider, c.victim))
            if (c.collider, c.victim) in self._colliding:
                continue  # the same collision, still reported in the next step
            if moved_from.get(c.collider) == c.lane:
                # not a contact: in the step of a moveToXY, SUMO advances the vehicle along the
                # lane it leaves by the jump's length before placing it (its checked spot is free)
                continue
            self.collisions += 1
            if c.collider in ids or c.victim in ids:
                self.ugv_collisions += 1
                error = error or (f"UGV collision at {t:.2f} s: {c.collider} with {c.victim} "
                                  f"({c.type}) on lane {c.lane}")
        self._colliding = pairs
        limit = -(float(self.cfg.ugv_decel_mps2) + EMERGENCY_MARGIN)
        for u in ugvs:
            if not u.inserted or u.done or u.vid in moved:
                continue
            hard = self.traci.vehicle.getAcceleration(u.vid) < limit
            if hard and u.vid not in self._braking:
                self.emergency_braking += 1
            (self._braking.add if hard else self._braking.discard)(u.vid)
        return error
