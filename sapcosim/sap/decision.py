"""The planner interface: a :class:`Decision` (one joint action) and the :class:`Planner` protocol
every planner implements and both simulators call."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from sapcosim.sap.belief import TeamState


@dataclass
class Decision:
    """A joint action: one route per UGV (see :mod:`sap.actions`) and one PBP index per UAV.

    ``None`` means no action (a UGV at its goal, an idle UAV).  ``plan_time_s`` is the wall-clock
    time of the whole decision and ``ap_time_s`` the part spent scoring drone actions (seconds);
    ``info`` holds a planner's diagnostics (tree search: ``value``, the estimated team cost-to-go
    in metres, and ``tree_nodes``).
    """

    ugv_routes: list[list[int] | None]
    uav_targets: list[int | None]
    plan_time_s: float = 0.0
    ap_time_s: float = 0.0
    info: dict[str, float] = field(default_factory=dict)


class Planner(Protocol):
    """What the simulators call at every event."""

    name: str

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        """The joint action for the belief ``state``.

        ``state`` is the team's shared belief and is not modified; ``rng`` is the only source of
        randomness (the same state and generator state give the same decision).  Each UGV's
        route starts at its position (a UGV between two vertices first goes on to one of them)
        and ends at a vertex or at an unknown PBP; a UGV that is done gets ``None``, and so does
        a UAV with nothing to observe.  UAV targets are distinct unknown PBPs.
        """
        ...
