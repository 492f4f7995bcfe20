"""``replay.html``: a run folder's mission in the browser, one self-contained file.

The page opens from the file system with no server and no network: the map is SVG (the network's
roads, an imported district's water, the OSM attribution where the network comes from
OpenStreetMap), its script and styles are inlined (``page_assets/replay.js``, ``replay.css``) and
so is the mission's data (JSON in ``<script type="application/json" id="replay-data">``):

- every UGV's trajectory from SUMO's FCD (``fcd.xml``) and every UAV's flight (its track in the
  co-simulation, from its start), each simplified in space and time to :data:`TRACK_TOL_M` and
  rounded to 0.1 m.  Everything on the page is on the mission's clock (TraCI's time after each
  step: the events, the flights, the running cost, ``mission_time_s``), SUMO's FCD one step behind
  it (:mod:`cosim.fcd`): the page shows the FCD's positions one step length later than their
  ``<timestep time>``, where the mission read them and its events say the UGV was.  A UGV missing
  from the FCD stands at its start; a UAV that never flew at its start (when the page knows it);
- every PBP with its p, the time its status became known (the first ``observe`` event) and that
  status;
- the events, each UGV's running cost (m; at the mission's end its final cost, also after a
  failure the loop did not record), the mission's ``summary.json``.

The map is three SVG layers with one viewBox: the roads and water (``#ground``), what changes
seldom (``#plan``: the whole trajectories, starts and goals, the PBPs) and what moves (``#map``:
the robots and the part of each trajectory already driven), so that playing repaints only the
last.  The page moves the robots along their trajectories with a time slider (play, pause, speed), lists
the events (a click moves the slider to the event's time), colours each PBP by its status known at
the slider's time (unknown ones by p) and shows the running cost per UGV and the summary.  The DOM
is readable by tests: robots are ``<circle class="robot" data-id data-x data-y>`` (network
metres; ``cx`` / ``cy`` too, in a ``scale(1,-1)`` frame), PBPs ``<circle class="pbp" data-id
data-p data-status>``, the slider ``<input type="range" id="slider">`` (seconds), events ``<li
class="event" data-time>``, and the page sets ``window.replayReady = true`` once drawn.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import colormaps

from sapcosim.cosim.fcd import Track, on_mission_clock
from sapcosim.cosim.mission import MissionResult
from sapcosim.cosim.page_geometry import hold_gaps, simplify_line, simplify_track, svg_path
from sapcosim.cosim.pages import asset, esc, json_script, page
from sapcosim.cosim.results import write_atomic
from sapcosim.cosim.trajectory_plot import UAV_COLORS
from sapcosim.networks.sumo_net import NetGraph

#: a trajectory point dropped by the simplification lies within this of the page's position (m)
TRACK_TOL_M = 0.05
#: road and water polylines are simplified to this (m)
LINE_TOL_M = 0.25
#: water farther than this share of the network's extent outside it is left out
WATER_MARGIN = 0.25
STATUS_COLORS = {"open": "#2ca02c", "blocked": "#d62728"}
#: the UGVs' colours on the page (``trajectory_plot``'s, with a dark grey for its green, which a
#: UGV would share with the open PBPs)
UGV_COLORS = ["#1f5fd6", "#d62f8b", "#4a4a4a", "#8a4fd6", "#d67a1f"]
#: colours of PBPs whose status is not known yet, by p (0 -> 1)
P_CMAP = "Purples"
P_RANGE = (0.3, 1.0)
#: the summary's entries the page lists, in this order (label, key, unit)
SUMMARY_ROWS = [
    ("network", "net", ""), ("planner", "planner", ""), ("seed", "seed", ""),
    ("UGVs", "ugvs", ""), ("UAVs", "uavs", ""), ("reached", "reached", ""),
    ("error", "error", ""), ("cost", "cost", "m"), ("cost per UGV", "cost_per_ugv", "m"),
    ("mission time", "mission_time_s", "s"), ("decisions", "decisions", ""),
    ("mean decision time", "plan_time_mean_s", "s"), ("observations", "observations", ""),
    ("blocked found", "blocked_found", ""), ("blocked roads", "blocked_roads", ""),
    ("uncertain roads", "uncertain_roads", ""), ("blocked in the world", "blocked_in_world", ""),
    ("teleports", "teleports", ""), ("collisions", "collisions", ""),
    ("background vehicles", "background_vehicles", ""),
]


def p_color(p: float) -> str:
    """The fill (``#rrggbb``) of a PBP whose status is not known, by its blocking probability."""
    lo, hi = P_RANGE
    r, g, b, _ = colormaps[P_CMAP](lo + (hi - lo) * min(max(p, 0.0), 1.0))
    return f"#{round(r * 255):02x}{round(g * 255):02x}{round(b * 255):02x}"


def _round_track(pts: np.ndarray) -> dict[str, list[float]]:
    """``(time_s, x_m, y_m)`` rows as the page's arrays: times to 1 ms, positions to 0.1 m."""
    return {"t": [round(float(v), 3) for v in pts[:, 0]],
            "x": [round(float(v), 1) for v in pts[:, 1]],
            "y": [round(float(v), 1) for v in pts[:, 2]]}


def _track(points: list[tuple[float, float, float]], step_s: float) -> np.ndarray:
    """A recorded trajectory held over its gaps and simplified (see :mod:`cosim.page_geometry`)."""
    return simplify_track(np.asarray(hold_gaps(points, step_s), dtype=float).reshape(-1, 3),
                          TRACK_TOL_M)


def road_lines(ng: NetGraph) -> list[np.ndarray]:
    """The network's passenger roads, one polyline per road direction pair (the reverse edge of a
    two-way road is left out: it has the same centre line), simplified to :data:`LINE_TOL_M`."""
    reverse = {e for road in ng.roads for e in road.rev_edges}
    return [simplify_line(shape, LINE_TOL_M) for edge, shape in ng.shapes.items()
            if edge not in reverse and len(shape) >= 2]


def _clip(lines: list[np.ndarray], box: tuple[float, float, float, float]) -> list[np.ndarray]:
    """The parts of ``lines`` (m) near ``box`` (xmin, ymin, xmax, ymax): every run of consecutive
    segments whose bounding box meets the box (a segment that crosses the box with both ends
    outside it stays), simplified to :data:`LINE_TOL_M`."""
    x0, y0, x1, y1 = box
    out = []
    for line in lines:
        xy = np.asarray(line, dtype=float).reshape(-1, 2)
        if len(xy) < 2:
            continue
        a, b = xy[:-1], xy[1:]
        meets = ((np.minimum(a[:, 0], b[:, 0]) <= x1) & (np.maximum(a[:, 0], b[:, 0]) >= x0)
                 & (np.minimum(a[:, 1], b[:, 1]) <= y1) & (np.maximum(a[:, 1], b[:, 1]) >= y0))
        idx = np.flatnonzero(meets)  # (segment i runs from point i to point i + 1)
        if not len(idx):
            continue
        for run in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1):
            out.append(simplify_line(xy[run[0]:run[-1] + 2], LINE_TOL_M))
    return out


def _cost_record(res: MissionResult, i: int) -> list[tuple[float, float]]:
    """UGV ``i``'s running cost, ``(time_s, cost_m)``, ending at ``(mission_time_s, its final
    cost)`` where the recorded track ends elsewhere (a failure mid-step the loop did not record:
    the page's cost at the end is the summary's)."""
    final = float(res.cost_per_ugv[i])
    costs = list(res.cost_tracks[i]) if i < len(res.cost_tracks) else []
    if not costs:  # (no record of it: the cost at the end only)
        costs = [(0.0, 0.0)]
    if abs(costs[-1][1] - final) > 1e-6:
        costs.append((max(float(res.mission_time_s), costs[-1][0]), final))
    return costs


def replay_data(ng: NetGraph, res: MissionResult, summary: dict[str, Any],
                team: list[tuple[int, int]], fcd: dict[str, Track], step_s: float,
                title: str, attribution: str,
                uav_starts: list[int] | None = None) -> dict[str, Any]:
    """The page's data (see the module docstring).

    ``fcd``: :func:`cosim.fcd.read_fcd`'s tracks as SUMO wrote them (put on the mission's clock
    here, one ``step_s`` later); ``step_s``: SUMO's step length (s); ``team``: the UGVs' (start,
    goal) vertices; ``uav_starts``: the UAVs' start vertices (None: not known, a UAV that never
    flew is then only named in the legend).
    """
    g = ng.graph
    first_seen: dict[str, tuple[float, str, str]] = {}
    for ev in res.events:
        if ev.event == "observe" and ev.pbp and ev.pbp not in first_seen:
            first_seen[ev.pbp] = (ev.time_s, ev.status, ev.robot)
    pbps = []
    for k in range(g.n_pbps):
        name = ng.roads[g.road_of_pbp[k]].fwd
        t_obs, status, robot = first_seen.get(name, (None, "unknown", ""))  # (never observed)
        p = float(g.pbp_p[k])
        x, y = g.xy[g.n_vertices + k]
        pbps.append({"id": name, "x": round(float(x), 1), "y": round(float(y), 1),
                     "p": round(p, 4), "t": t_obs, "status": status, "by": robot,
                     "color": p_color(p)})
    fcd = on_mission_clock(fcd, step_s)
    robots: list[dict[str, Any]] = []
    for i, (start, goal) in enumerate(team):
        vid = f"ugv{i}"
        points = fcd.get(vid) or [(0.0, float(g.xy[start, 0]), float(g.xy[start, 1]))]
        cost = simplify_track(np.asarray(hold_gaps(_cost_record(res, i), step_s), dtype=float),
                              TRACK_TOL_M)
        robots.append({"id": vid, "kind": "ugv", "color": UGV_COLORS[i % len(UGV_COLORS)],
                       "recorded": vid in fcd, **_round_track(_track(points, step_s)),
                       "cost_t": [round(float(v), 3) for v in cost[:, 0]],
                       "cost": [round(float(v), 1) for v in cost[:, 1]],
                       "final_cost": round(float(res.cost_per_ugv[i]), 1),
                       "start": [round(float(v), 1) for v in g.xy[start]],
                       "goal": [round(float(v), 1) for v in g.xy[goal]]})
    unplaced = []
    for j, flight in enumerate(res.uav_tracks):
        points = list(flight)
        if uav_starts is not None and j < len(uav_starts) and (not points or points[0][0] > 0.0):
            sx, sy = g.xy[uav_starts[j]]
            points.insert(0, (0.0, float(sx), float(sy)))  # (its track starts after a step)
        if not points:  # (never flew, its start not known: the legend says so)
            unplaced.append(f"uav{j}")
            continue
        robots.append({"id": f"uav{j}", "kind": "uav", "color": UAV_COLORS[j % len(UAV_COLORS)],
                       "recorded": bool(flight), **_round_track(_track(points, step_s))})
    t_end = max([float(res.mission_time_s), *(r["t"][-1] for r in robots)])
    events = [{"t": ev.time_s, "robot": ev.robot, "event": ev.event, "pbp": ev.pbp,
               "status": ev.status, "x": ev.x, "y": ev.y} for ev in res.events]
    return {"title": title, "attribution": attribution, "t_end": round(t_end, 3),
            "step_s": step_s, "pbps": pbps, "robots": robots, "unplaced": unplaced,
            "events": events, "summary": summary}


def _extent(ng: NetGraph) -> tuple[float, float, float, float]:
    """The roads' bounding box (m): xmin, ymin, xmax, ymax."""
    xy = np.concatenate([np.asarray(s, dtype=float).reshape(-1, 2) for s in ng.shapes.values()])
    return (float(xy[:, 0].min()), float(xy[:, 1].min()), float(xy[:, 0].max()),
            float(xy[:, 1].max()))


def _summary_rows(summary: dict[str, Any]) -> str:
    rows = []
    for label, key, unit in SUMMARY_ROWS:
        if key not in summary or (key == "error" and not summary[key]):
            continue
        value = summary[key]
        if isinstance(value, list):
            text = ", ".join(f"{v:.1f}" if isinstance(v, float) else str(v) for v in value) or "none"
        elif isinstance(value, float):
            text = f"{value:.3f}" if abs(value) < 10 else f"{value:.1f}"
        else:
            text = str(value)
        rows.append(f'<tr data-key="{esc(key)}"><th>{esc(label)}</th>'
                    f'<td>{esc(text)}{" " + esc(unit) if unit else ""}</td></tr>')
    return "\n".join(rows)


def replay_html(ng: NetGraph, res: MissionResult, summary: dict[str, Any],
                team: list[tuple[int, int]], fcd: dict[str, Track], step_s: float, title: str,
                water: list[np.ndarray] | None = None, attribution: str = "",
                uav_starts: list[int] | None = None) -> str:
    """The whole page (see the module docstring and :func:`replay_data`); ``water``: an imported
    district's water lines (m), ``attribution``: the map data's notice (an OpenStreetMap
    network's), shown on the map."""
    data = replay_data(ng, res, summary, team, fcd, step_s, title, attribution, uav_starts)
    x0, y0, x1, y1 = _extent(ng)
    extent = max(x1 - x0, y1 - y0, 1.0)
    pad = 0.03 * extent
    margin = WATER_MARGIN * extent
    water_d = svg_path(_clip(list(water or []), (x0 - margin, y0 - margin, x1 + margin,
                                                 y1 + margin)))
    roads_d = svg_path(road_lines(ng))
    view = f"{x0 - pad:.1f} {-(y1 + pad):.1f} {x1 - x0 + 2 * pad:.1f} {y1 - y0 + 2 * pad:.1f}"
    note = (f'<div id="attribution">Map data {esc(attribution)}, ODbL</div>' if attribution
            else "")
    water_legend = '<li><span class="swatch water"></span>water</li>' if water_d else ""
    stops = ", ".join(p_color(p / 4) for p in range(5))
    body = f"""<header><h1>{esc(title)}</h1></header>
<main>
<section id="mapbox">
<svg id="ground" xmlns="http://www.w3.org/2000/svg" viewBox="{view}"
 preserveAspectRatio="xMidYMid meet" aria-hidden="true">
<g transform="scale(0.1,-0.1)"><path id="water" d="{water_d}"/><path id="roads" d="{roads_d}"/></g>
</svg>
<svg id="plan" xmlns="http://www.w3.org/2000/svg" viewBox="{view}"
 preserveAspectRatio="xMidYMid meet">
<g transform="scale(1,-1)"><g id="trails"></g><g id="marks"></g><g id="pbps"></g></g>
</svg>
<svg id="map" xmlns="http://www.w3.org/2000/svg" viewBox="{view}" data-view="{view}"
 preserveAspectRatio="xMidYMid meet">
<g id="world" transform="scale(1,-1)"><g id="progress"></g><g id="robots"></g></g>
</svg>
<div id="scalebar"><div id="scalebar-bar"></div><span id="scalebar-label"></span></div>
{note}
<button id="fit" type="button" title="Show the whole network">fit</button>
</section>
<aside>
<section><h2>Legend</h2><ul class="legend">
<li><span class="swatch dot" style="background:{STATUS_COLORS['open']}"></span>PBP open</li>
<li><span class="swatch dot" style="background:{STATUS_COLORS['blocked']}"></span>PBP blocked</li>
<li><span class="swatch ramp" style="background:linear-gradient(90deg, {stops})"></span>PBP not
known yet, by p (0 to 1)</li>
<li><span class="swatch road"></span>road</li>{water_legend}
<li><span class="swatch square"></span>start, <span class="star">&#9733;</span> goal</li>
</ul><ul class="legend" id="robot-legend"></ul></section>
<section><h2>Running cost</h2><table id="costs"><thead><tr><th>UGV</th><th>so far</th>
<th>at the end</th></tr></thead><tbody></tbody></table></section>
<section><h2>Events</h2><ol id="events"></ol></section>
<section><h2>Summary</h2><table id="summary">{_summary_rows(summary)}</table></section>
</aside>
</main>
<footer id="controls">
<button id="play" type="button">play</button>
<label>speed <select id="speed">
<option value="0.5">0.5x</option><option value="1">1x</option><option value="2">2x</option>
<option value="5" selected>5x</option><option value="10">10x</option><option value="20">20x</option>
<option value="50">50x</option></select></label>
<input type="range" id="slider" min="0" max="{data['t_end']}" step="any" value="0"
 aria-label="mission time (s)">
<output id="clock">0.00 s</output>
</footer>
{json_script("replay-data", data)}"""
    return page(title, asset("replay.css"), body, asset("replay.js"))


def write_replay_page(path: Path, ng: NetGraph, res: MissionResult, summary: dict[str, Any],
                      team: list[tuple[int, int]], fcd: dict[str, Track], step_s: float,
                      title: str, water: list[np.ndarray] | None = None,
                      attribution: str = "", uav_starts: list[int] | None = None) -> Path:
    """Write :func:`replay_html` to ``path`` in one rename (a kill leaves no partial page);
    returns ``path``."""
    write_atomic(path, replay_html(ng, res, summary, team, fcd, step_s, title, water,
                                   attribution, uav_starts))
    return path
