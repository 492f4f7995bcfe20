"""The co-simulation's settings: one frozen record whose field names carry their units."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from sapcosim.sap.documents import check_keys
from sapcosim.sap.errors import InputError
from sapcosim.sap.speeds import Speeds


@dataclass(frozen=True)
class CosimConfig:
    """Settings of one co-simulated mission (units in the field names: s, m, m/s, m/s^2).

    Attributes:
        step_length_s: SUMO's step.
        speeds: the team's speeds (:class:`sap.speeds.Speeds`): ``ugv_mps`` is the UGV vType's
            maxSpeed, the UAVs fly at ``uav_ratio`` times it.
        ugv_accel_mps2, ugv_decel_mps2: the UGVs' acceleration and comfortable deceleration (a
            light robot: starts and stops at PBPs cost little).
        max_sim_time_s: a mission still running then has failed.
        barrier_offset_m: how far past a closed road's midpoint its barrier's front stands.
        decision_wait_steps: steps a decision may wait for UGVs to leave junctions.
        stall_s: time without any UGV moving after which the mission has failed (gridlock).
        background_vehicles: number of seeded random background trips.
        background_window_s: their departures are spread over this window.
        background_stuck_s: how long a background vehicle may wait in a jam before it leaves.
        route_files: SUMO route files of the user's own background traffic (loaded as SUMO's
            ``-r``; it meets the closed roads as they are).
        sumo_args: more SUMO options, as on SUMO's command line (:func:`~cosim.mission.scene.
            sumo_command` says which may be given and how they meet the co-simulation's own).
        gui: run in sumo-gui (through TraCI; needs a display) instead of libsumo.
    """

    step_length_s: float = 0.25
    speeds: Speeds = dataclasses.field(default_factory=lambda: Speeds(ugv_mps=10.0))
    ugv_accel_mps2: float = 8.0
    ugv_decel_mps2: float = 8.0
    max_sim_time_s: float = 4 * 3600.0
    barrier_offset_m: float = 2.5
    decision_wait_steps: int = 40
    stall_s: float = 600.0
    background_vehicles: int = 0
    background_window_s: float = 60.0
    background_stuck_s: float = 120.0
    route_files: tuple[str, ...] = ()
    sumo_args: tuple[str, ...] = ()
    gui: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.speeds, Speeds):
            raise InputError(f"co-simulation setting 'speeds' must be a Speeds, not {self.speeds!r}")
        for name in ("route_files", "sumo_args"):
            value = getattr(self, name)
            if isinstance(value, list):
                object.__setattr__(self, name, tuple(value))
            elif not isinstance(value, tuple):
                raise InputError(f"co-simulation setting {name!r} must be a list of strings, "
                                 f"not {value!r}")
            if not all(isinstance(v, str) for v in getattr(self, name)):
                raise InputError(f"co-simulation setting {name!r} must be a list of strings")
        if not isinstance(self.gui, bool):
            raise InputError(f"co-simulation setting 'gui' must be true or false, not {self.gui!r}")
        for f in dataclasses.fields(self):
            if f.name in _NOT_NUMBERS:
                continue
            value = getattr(self, f.name)
            whole = f.type in ("int", int)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or (
                    whole and not isinstance(value, int)):
                raise InputError(f"co-simulation setting {f.name!r} must be "
                                 f"{'an integer' if whole else 'a number'}, not {value!r}")
            low_ok = value >= 0 if f.name in _MAY_BE_ZERO else value > 0
            if not math.isfinite(value) or not low_ok:
                raise InputError(f"co-simulation setting {f.name!r} must be a finite number "
                                 f"{'>= 0' if f.name in _MAY_BE_ZERO else '> 0'}, not {value!r}")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> CosimConfig:
        """The defaults overridden by ``values``; an unknown key is an :class:`InputError`."""
        return cls().replace(**values)

    def replace(self, **changes: Any) -> CosimConfig:
        """A copy with ``changes``; an unknown key is an :class:`InputError` naming the nearest one."""
        check_keys(changes, [f.name for f in dataclasses.fields(self)], "the co-simulation settings")
        return dataclasses.replace(self, **changes)


_NOT_NUMBERS = {"speeds", "route_files", "sumo_args", "gui"}
_MAY_BE_ZERO = {"background_vehicles", "background_window_s", "barrier_offset_m",
                "decision_wait_steps"}
