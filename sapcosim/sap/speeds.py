"""The team's speeds: the one place where UGV and UAV speed are defined."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sapcosim.sap.errors import InputError


@dataclass(frozen=True)
class Speeds:
    """How fast the robots move.

    Attributes:
        ugv_mps: UGV speed (m/s).
        uav_ratio: UAV speed as a multiple of the UGV speed.

    The planners' models and the graph simulator use ``ugv_mps = 1`` (time in seconds equals
    metres of UGV travel); the co-simulation gives SUMO the real speed, and its planner the same
    team at that scale (:meth:`planning`).
    """

    ugv_mps: float = 1.0
    uav_ratio: float = 3.0

    def __post_init__(self) -> None:
        for name in ("ugv_mps", "uav_ratio"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                    not math.isfinite(value) or value <= 0:
                raise InputError(f"speed {name!r} must be a positive finite number, not {value!r}")

    @property
    def uav_mps(self) -> float:
        """UAV speed (m/s)."""
        return self.ugv_mps * self.uav_ratio

    def planning(self) -> Speeds:
        """The same team at the planners' scale (UGV at 1 m/s, same ratio)."""
        return Speeds(1.0, self.uav_ratio)


#: the planners' default team: UGV at 1 m/s, UAVs three times as fast
PLANNING_SPEEDS = Speeds()
