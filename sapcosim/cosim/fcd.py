"""Reading SUMO's floating-car data (``fcd.xml``): each vehicle's positions over time.

SUMO writes one ``<timestep time="...">`` per step with one ``<vehicle id x y .../>`` per vehicle it
records (the UGVs of a mission: ``--device.fcd.explicit``).  Times are seconds, positions metres
in the network frame.

SUMO stamps a step's output with the time the step *began*: the positions written under
``<timestep time="T">`` are those the vehicles have after the step from T to T + step length,
which TraCI reports once ``simulation.getTime()`` is T + step length.  The mission's clock (its
events, the UAVs' flights, the running cost, ``mission_time_s``) is ``getTime()`` after each step,
so FCD times are one step behind it; :func:`on_mission_clock` moves them onto it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from sapcosim.networks.sumo_tools import NetworkError

#: one vehicle's trajectory: ``(time_s, x_m, y_m)`` in time order
Track = list[tuple[float, float, float]]


def read_fcd(path: Path) -> dict[str, Track]:
    """Every vehicle's ``(time_s, x_m, y_m)`` points in ``path``, by vehicle id (file order).

    A malformed file raises :class:`NetworkError` naming it (the run folder's own file: it should
    never happen).
    """
    tracks: dict[str, Track] = {}
    try:
        for _, el in ET.iterparse(path, events=("end",)):
            if el.tag != "timestep":
                continue
            t = float(el.get("time", "nan"))
            for veh in el.iter("vehicle"):
                vid = veh.get("id", "")
                tracks.setdefault(vid, []).append((t, float(veh.get("x", "nan")),
                                                   float(veh.get("y", "nan"))))
            el.clear()
    except (ET.ParseError, ValueError) as exc:
        raise NetworkError(f"{path}: not readable as SUMO FCD ({exc})") from None
    return tracks


def on_mission_clock(tracks: dict[str, Track], step_s: float) -> dict[str, Track]:
    """``tracks`` of :func:`read_fcd` on the mission's clock: every time one SUMO step (``step_s``,
    s) later, the time at which the mission read that position (see the module docstring)."""
    return {vid: [(t + step_s, x, y) for t, x, y in points] for vid, points in tracks.items()}
