"""Plain helpers of the page tests (``test_pages.py``, ``test_browser.py``): a short real mission
written as a run folder, the page's inlined data, and the page's interpolation done in Python."""

from __future__ import annotations

import bisect
import json
import re
from pathlib import Path
from typing import Any

from sapcosim.cosim.mission import CosimConfig, MissionResult
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.sumo_net import bundled_net
from sapcosim.sap.speeds import Speeds

_DATA = re.compile(r'<script type="application/json" id="replay-data">(.*?)</script>', re.S)


def replay_run(out: Path) -> tuple[MissionResult, dict[str, Any]]:
    """A mission on the bundled river city with everything a page shows, run into the run folder
    ``out``: two UGVs (one finds a blocked PBP and turns back), a UAV that observes, turn-backs
    to replan (38.5 s of SUMO time).  Returns (result, summary)."""
    spec = MissionSpec(str(bundled_net("bridges")), planner="sap-dap", ugvs=2, uavs=1, seed=2,
                       rollouts=50)
    return run_mission(spec, out)


def osm_run(net: Path, out: Path) -> tuple[MissionResult, dict[str, Any]]:
    """A short one-UGV, one-UAV mission on an imported OSM district, into ``out``."""
    spec = MissionSpec(str(net), planner="sap-dap", ugvs=1, uavs=1, seed=0, rollouts=30,
                       cosim=CosimConfig(speeds=Speeds(ugv_mps=15.0)))
    return run_mission(spec, out)


def page_data(html: str) -> dict[str, Any]:
    """The JSON data inlined in a ``replay.html``."""
    found = _DATA.search(html)
    assert found, "no replay-data element"
    data: dict[str, Any] = json.loads(found.group(1))
    return data


def value_at(ts: list[float], vs: list[float], t: float) -> float:
    """The page's piecewise linear value of the record ``(ts, vs)`` at ``t`` (held outside it),
    as ``replay.js`` computes it."""
    i = bisect.bisect_right(ts, t) - 1
    if i < 0:
        return vs[0]
    if i >= len(ts) - 1:
        return vs[-1]
    span = ts[i + 1] - ts[i]
    f = (t - ts[i]) / span if span > 0 else 1.0
    return vs[i] + f * (vs[i + 1] - vs[i])


def robot(data: dict[str, Any], rid: str) -> dict[str, Any]:
    """The page's record of robot ``rid`` (``ugv0``, ``uav0``...)."""
    return next(r for r in data["robots"] if r["id"] == rid)
