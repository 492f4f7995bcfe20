"""What a co-simulated mission reports: its events, its result and the error that stops it."""

from __future__ import annotations

from dataclasses import dataclass, field


class MissionError(RuntimeError):
    """The co-simulation cannot go on (no SUMO connection for a planned move, a teleport...)."""


@dataclass
class CosimEvent:
    """One line of ``events.csv``: time (s), robot, what happened, where (m), which PBP and its
    status."""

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
    background_removed: int = 0  # vehicles that gave up in a jam (SUMO; behind a reversing UGV)
    # per UGV, its travel cost so far (m) at the steps where it changed: (time_s, cost_m)
    cost_tracks: list[list[tuple[float, float]]] = field(default_factory=list)

    @property
    def cost(self) -> float:
        """Summed travel cost of the team (m)."""
        return float(sum(self.cost_per_ugv))

    @property
    def plan_time_s(self) -> float:
        """Summed planning time of all decisions (s)."""
        return float(sum(self.plan_times_s))
