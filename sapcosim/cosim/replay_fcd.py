"""The sumo-gui replay's own FCD: each UGV's trajectory cut into legs SUMO can route.

SUMO's fcd-replay device gives a replayed vehicle the route of the edges it passes in the FCD, and
refuses one whose consecutive edges are not connected ("has no valid route").  A UGV that turns
back at a blocked PBP, or reverses down a one-way street, leaves its road by a move that no
connection of the network allows (the co-simulation places it on the opposite carriageway, or
drives it backwards), so its whole trajectory is no SUMO route.  :func:`split_legs` writes a copy
of ``fcd.xml`` in which such a UGV is a new replay vehicle after each such move: ``ugv0``, then
``ugv0.1``, ``ugv0.2``... (the first leg keeps the UGV's own id).  ``fcd.xml`` itself stays SUMO's
output, untouched.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path


def _edge(lane: str) -> str:
    """The SUMO edge of lane id ``lane`` (``""`` for an internal lane, ``:junction_...``)."""
    if not lane or lane.startswith(":"):
        return ""
    return lane.rsplit("_", 1)[0]


def split_legs(fcd: Path, out: Path, successors: dict[str, list[str]]) -> dict[str, int]:
    """Write ``out``, ``fcd`` with each vehicle renamed per leg; returns the legs per vehicle.

    A leg ends where the vehicle's next normal edge (internal lanes skipped) is not one of
    ``successors`` of its last one (a passenger car's possible next edges, as
    :attr:`networks.sumo_net.NetGraph.successors`).
    """
    tree = ET.parse(fcd)
    last: dict[str, str] = {}
    legs: dict[str, int] = {}
    for step in tree.getroot().iter("timestep"):
        for veh in step.iter("vehicle"):
            vid = veh.get("id", "")
            edge = _edge(veh.get("lane", ""))
            legs.setdefault(vid, 1)
            prev = last.get(vid, "")
            if edge:
                if prev and edge != prev and edge not in successors.get(prev, ()):
                    legs[vid] += 1
                last[vid] = edge
            if legs[vid] > 1:
                veh.set("id", f"{vid}.{legs[vid] - 1}")
    tree.write(out, encoding="utf-8", xml_declaration=True)
    return legs
