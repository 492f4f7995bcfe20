"""Plain helpers of the page tests (``test_pages.py``, ``test_browser.py``): a short real mission
written as a run folder, a batch that keeps its SUMO runs, hand-made missions for the pages' edge
cases, the page's inlined data, and the page's interpolation done in Python.

The real missions are run once per session (``tests/conftest.py``: ``replay_folder``,
``osm_replay_folder``, ``kept_batch``) and only read by the tests."""

from __future__ import annotations

import bisect
import json
import re
from pathlib import Path
from typing import Any

from sapcosim.cosim.batch import run_batch
from sapcosim.cosim.mission import CosimConfig, CosimEvent, MissionResult
from sapcosim.cosim.replay_page import write_replay_page
from sapcosim.cosim.report import build_report
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.sumo_net import bundled_net, read_net
from sapcosim.sap.speeds import Speeds

_DATA = re.compile(r'<script type="application/json" id="replay-data">(.*?)</script>', re.S)
#: SUMO's step length of the test missions (s): CosimConfig's default
STEP_S = CosimConfig().step_length_s
#: UGV events at the UGV's own position (``depart`` and ``goal`` are at their junctions)
AT_THE_UGV = ("observe", "turn_back", "turn", "cross")
#: text that would end the page's data element and inject an element if it were not escaped
INJECTION = "</script><img src=x onerror=window.sapInjected=1><b>"


def replay_run(out: Path) -> tuple[MissionResult, dict[str, Any]]:
    """A mission on the bundled river city with everything a page shows, run into the run folder
    ``out``: two UGVs (one finds a blocked PBP and turns back), a UAV that observes, turn-backs
    to replan (51.0 s of SUMO time).  The team plans jointly (the paper's single tree) and never
    holds (the paper's model), the planning this mission was chosen under (seed 2 until the
    search's random stream changed on 2026-12-23)."""
    spec = MissionSpec(str(bundled_net("bridges")), planner="sap-dap", ugvs=2, uavs=1, seed=32,
                       rollouts=50, team_planning="joint", settle=False, hold_cost=None)
    return run_mission(spec, out)


def osm_run(net: Path, out: Path) -> tuple[MissionResult, dict[str, Any]]:
    """A short one-UGV, one-UAV mission on an imported OSM district, into ``out``."""
    spec = MissionSpec(str(net), planner="sap-dap", ugvs=1, uavs=1, seed=0, rollouts=30,
                       cosim=CosimConfig(speeds=Speeds(ugv_mps=15.0)))
    return run_mission(spec, out)


#: a batch of two SUMO runs on a generated environment; ``{keep}``: a ``keep_runs`` line or ""
SUMO_GRID = """
name = "kept"
seeds = 1
planners = ["ctp", "sap-dap"]
teams = [[1, 1]]
rollouts = 40
modes = ["sumo"]
{keep}
[[environments]]
family = "random"
"""


def sumo_batch(folder: Path, keep: bool) -> Path:
    """:data:`SUMO_GRID` run (with ``keep_runs = true`` or without) and reported into
    ``folder/b``; returns the batch folder."""
    folder.mkdir(parents=True, exist_ok=True)
    cfg = folder / "grid.toml"
    cfg.write_text(SUMO_GRID.format(keep="keep_runs = true" if keep else ""))
    out = folder / "b"
    run_batch(cfg, out, workers=1, progress=False)
    build_report(out)
    return out


def still_result(ugvs: int, uavs: int, time_s: float = 12.5, error: str = "",
                 events: list[CosimEvent] | None = None,
                 costs: list[float] | None = None) -> MissionResult:
    """A hand-made mission result: ``ugvs`` UGVs whose recorded cost stays 0 (their final cost
    ``costs``, m, default 0), ``uavs`` UAVs that never flew, ``events`` (default none), ending at
    ``time_s`` (s) with ``error`` ("" reached)."""
    return MissionResult(
        cost_per_ugv=list(costs or [0.0] * ugvs), mission_time_s=time_s, reached=not error,
        decisions=0, plan_times_s=[], ap_times_s=[], blocked_found=[], observations=0,
        events=list(events or []), ugv_tracks=[[] for _ in range(ugvs)],
        uav_tracks=[[] for _ in range(uavs)], pbp_status={}, wall_s=0.0, sim_steps=0,
        error=error, cost_tracks=[[(0.0, 0.0)] for _ in range(ugvs)])


def still_summary(net: str, res: MissionResult) -> dict[str, Any]:
    """The part of ``summary.json`` a hand-made page shows."""
    return {"net": net, "planner": "ctp", "seed": 0, "ugvs": len(res.cost_per_ugv),
            "uavs": len(res.uav_tracks), "reached": res.reached, "error": res.error,
            "cost": res.cost, "cost_per_ugv": res.cost_per_ugv,
            "mission_time_s": res.mission_time_s}


def no_pbp_net(folder: Path) -> Path:
    """The bundled river city with every road certain (``pbp.p`` 0): a network without PBPs."""
    text = bundled_net("bridges").read_text(encoding="utf-8")
    text, n = re.subn(r'key="pbp\.p" value="[^"]*"', 'key="pbp.p" value="0"', text)
    assert n > 0
    net = folder / "certain.net.xml"
    net.write_text(text, encoding="utf-8")
    return net


def edge_pages(folder: Path) -> dict[str, tuple[Path, MissionResult]]:
    """Replay pages of hand-made missions, by name, with the result each shows:

    - ``empty``: a network without PBPs, one UGV that never moved (not in the FCD), no UAV, no
      event, a failed mission (its error text);
    - ``injected``: :data:`INJECTION` as the network's name, the title, the error and an event's
      PBP and status;
    - ``idle``: two UGVs, ``ugv0`` driving a little (its cost recorded only up to 1 s, its final
      cost 9 m), ``ugv1`` never in the FCD; two UAVs, ``uav0`` flying from vertex 3, ``uav1``
      never (shown at its start, vertex 2);
    - ``unplaced``: ``idle`` without the UAVs' starts (``uav1`` cannot be shown, only named).
    """
    folder.mkdir(parents=True, exist_ok=True)
    pages: dict[str, tuple[Path, MissionResult]] = {}
    certain = read_net(no_pbp_net(folder))
    assert certain.graph.n_pbps == 0
    res = still_result(1, 0, error="ugv0 left the network before its goal")
    pages["empty"] = (write_replay_page(folder / "empty.html", certain, res,
                                        still_summary("certain.net.xml", res), [(0, 1)], {},
                                        STEP_S, "nothing happens"), res)
    city = read_net(bundled_net("bridges"))
    g = city.graph
    x0, y0 = (float(v) for v in g.xy[0])
    drive = {"ugv0": [(t, x0 + 2.0 * t, y0) for t in (0.0, 0.25, 0.5, 0.75, 1.0)]}
    res = still_result(1, 0, error=INJECTION, events=[
        CosimEvent(0.5, "ugv0", "turn_back", x0 + 0.5, y0, INJECTION, INJECTION)])
    pages["injected"] = (write_replay_page(folder / "injected.html", city, res,
                                           still_summary(INJECTION, res), [(0, 1)], drive,
                                           STEP_S, INJECTION), res)
    for name, starts in (("idle", [3, 2]), ("unplaced", None)):
        res = still_result(2, 2, time_s=6.0, costs=[9.0, 0.0])
        res.cost_tracks[0] = [(0.0, 0.0), (1.0, 5.0)]  # (its last metres never recorded)
        x3, y3 = (float(v) for v in g.xy[3])
        res.uav_tracks[0] = [(0.25, x3 + 5.0, y3), (0.5, x3 + 10.0, y3)]
        pages[name] = (write_replay_page(folder / f"{name}.html", city, res,
                                         still_summary("bridges.net.xml", res), [(0, 1), (4, 5)],
                                         drive, STEP_S, name, uav_starts=starts), res)
    return pages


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
