"""UAV kinematics of the co-simulation: straight flights at constant speed (metres, seconds)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class Uav:
    """One scouting drone: position ``(x, y)`` in the network frame (m), speed in m/s.

    ``target`` is the PBP index it flies to (``None``: it hovers); ``track`` keeps one ``(t, x, y)``
    per position change so that the flight can be drawn and replayed.
    """

    x: float
    y: float
    speed: float
    target: int | None = None
    goal_xy: tuple[float, float] | None = None
    flown: float = 0.0
    track: list[tuple[float, float, float]] = field(default_factory=list)

    def fly_to(self, target: int | None, xy: tuple[float, float] | None) -> None:
        """Head for PBP ``target`` at ``xy`` (m); ``None`` hovers."""
        self.target = target
        self.goal_xy = xy

    def advance(self, dt: float, t: float) -> bool:
        """Fly ``dt`` seconds towards the goal; True when it arrives during this step."""
        if self.goal_xy is None:
            return False
        gx, gy = self.goal_xy
        dist = math.hypot(gx - self.x, gy - self.y)
        step = self.speed * dt
        if dist <= step + 1e-9:
            self.x, self.y = gx, gy
            self.flown += dist
            self.track.append((t, gx, gy))
            return True
        f = step / dist
        self.x += f * (gx - self.x)
        self.y += f * (gy - self.y)
        self.flown += step
        self.track.append((t, self.x, self.y))
        return False
