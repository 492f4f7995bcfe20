"""The belief state: status of every PBP and the positions of all robots (:class:`TeamState`).

A PBP's status (UNKNOWN, OPEN or BLOCKED) and a UGV position ``(a, b, d)`` are defined in
:mod:`sap.status`; how a UGV moves, in :mod:`sap.transition`.  A UAV position is a point ``(x, y)``
in metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.status import UgvPos, at_node


@dataclass
class TeamState:
    """Shared belief of the team (lossless communication).

    Attributes:
        status: ``(K,)`` int8, UNKNOWN / OPEN / BLOCKED per PBP.
        ugv_pos: one :data:`UgvPos` per UGV.
        ugv_goal: goal vertex of each UGV.
        ugv_done: whether each UGV has reached its goal.
        uav_xy: one ``(x, y)`` per UAV, metres.
    """

    status: NDArray[np.int8]
    ugv_pos: list[UgvPos]
    ugv_goal: list[int]
    ugv_done: list[bool]
    uav_xy: list[tuple[float, float]]

    def copy(self) -> TeamState:
        """An independent copy (the status array and every list are copied)."""
        return TeamState(self.status.copy(), list(self.ugv_pos), list(self.ugv_goal),
                         list(self.ugv_done), list(self.uav_xy))

    @property
    def all_done(self) -> bool:
        """Whether every UGV has reached its goal."""
        return all(self.ugv_done)


def initial_state(graph: RoadGraph, ugvs: list[tuple[int, int]], uav_starts: list[int]) -> TeamState:
    """The belief at the start of a mission: the graph's initial status, each UGV standing on its
    start vertex (``ugvs`` are ``(start, goal)`` vertex pairs; a UGV that starts on its goal is
    done) and each UAV above its start vertex."""
    return TeamState(
        status=graph.initial_status(),
        ugv_pos=[at_node(s) for s, _ in ugvs],
        ugv_goal=[g for _, g in ugvs],
        ugv_done=[s == g for s, g in ugvs],
        uav_xy=[(float(graph.xy[s, 0]), float(graph.xy[s, 1])) for s in uav_starts],
    )
