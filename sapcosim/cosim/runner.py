"""One co-simulated mission from its specification to a complete run folder.

Run folder (``--out DIR``):

- ``config.json``: everything needed to rerun the mission exactly (written first);
- ``events.csv``: ``time_s, robot, event, x, y, pbp, status`` (one row per event);
- ``summary.json``: costs (m), times (s), decisions, plan / AP times, blocked PBPs found;
- ``trajectory.png``: the map with the UGV and UAV paths and the PBPs by status;
- ``fcd.xml``: SUMO's floating-car data of the UGVs, with ``replay.sumocfg``, ``replay.add.xml``
  (PBPs by status, UAV flights), ``replay-fcd.xml`` (the FCD cut into legs SUMO can route: a UGV
  that turned back is a new replay vehicle ``ugv0.1`` after it) and ``gui-settings.xml`` to
  replay the mission in sumo-gui: ``sumo-gui -c DIR/replay.sumocfg``;
- ``replay.html``: the mission in a web browser, one file that needs no server, no network and
  no SUMO (:mod:`cosim.replay_page`);
- ``ATTRIBUTION.txt``: the ODbL notice (and source extract), only for networks imported from
  OpenStreetMap.

The mission writes into a staging folder inside ``DIR``; its files replace the folder's only when
the mission has ended (``summary.json`` last), so a killed run leaves the folder as it was (or, if
killed while the files move, marked incomplete in ``.cosim-folder.json`` and without
``summary.json``) and never mixes the files of two runs.  ``DIR`` must be new, empty, or a run folder
(see :mod:`sap.folders`); ``force`` writes into any folder, replacing only the run's own files.
"""

from __future__ import annotations

import atexit
import contextlib
import csv
import functools
import importlib.metadata as md
import json
import math
import re
import shlex
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zlib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sapcosim.cosim.fcd import read_fcd
from sapcosim.cosim.mission import UGV_TYPE, CosimConfig, CosimEvent, MissionResult
from sapcosim.cosim.pipeline import Prepared, execute, prepare_run
from sapcosim.cosim.replay_fcd import split_legs
from sapcosim.cosim.replay_page import write_replay_page
from sapcosim.cosim.rows import result_row
from sapcosim.cosim.trajectory_plot import trajectory_png
from sapcosim.networks.sumo_net import NetGraph, read_net
from sapcosim.networks.sumo_tools import NetworkError, sha256_file
from sapcosim.networks.team import choose_team, parse_junctions
from sapcosim.osm_import.importer import read_water, rehazard
from sapcosim.sap.errors import InputError, UnsolvableError
from sapcosim.sap.folders import staged_output
from sapcosim.sap.gzipped import is_gzipped, open_plain
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, MCTSConfig
from sapcosim.sap.registry import close_planner, make_planner, planner_widening, widening_record
from sapcosim.sap.scenario import check_solvable

EVENT_COLUMNS = ["time_s", "robot", "event", "x", "y", "pbp", "status"]


@dataclass
class MissionSpec:
    """A mission as ``cosim run`` takes it (units: m, s, m/s)."""

    net: str
    planner: str = "sap-liap"
    ugvs: int = 1
    uavs: int = 1
    seed: int = 0
    trial: int = 0
    starts: str | None = None
    goals: str | None = None
    rollouts: int = 1000
    top_k: int = 1
    max_depth: int = 25
    exploration: float = 0.5
    cosim: CosimConfig = field(default_factory=CosimConfig)
    hazard: str | None = None  # hazard tables (TOML) applied to the net's OSM tags
    #: how the planner searches for several UGVs (:attr:`sap.mcts.MCTSConfig.team`)
    team_planning: str = "decoupled"
    #: a search stops once its decision is settled (:attr:`sap.mcts.MCTSConfig.settle`)
    settle: bool = True
    #: metres charged per second a UGV holds, at the planners' scale (UGV at 1 m/s;
    #: :attr:`sap.mcts.MCTSConfig.hold_cost`); None: UGVs never hold
    hold_cost: float | None = DEFAULT_HOLD_COST
    #: progressive widening of the pruned planners' UAV choices
    #: (:attr:`sap.mcts.MCTSConfig.uav_widening`; 0: their top_k; None: the planner's default)
    uav_widening: float | None = None
    #: the order widened SAP-IAP / SAP-LIAP offer their PBPs in
    #: (:attr:`sap.mcts.MCTSConfig.iap_order`; None: :data:`sap.pruning.IAP_WIDENING_ORDER`)
    iap_order: int | None = None
    #: a decoupled team's per-UGV trees searched in this many processes (:mod:`sap.parallel`;
    #: None: in turn, in one)
    jobs: int | None = None


def prepare(spec: MissionSpec) -> Prepared:
    """Read the network, resolve the team and draw the hidden world (bad input: NetworkError)."""
    keep = {t.strip() for text in (spec.starts, spec.goals) if text for t in text.split(",")}
    net = Path(spec.net) if spec.hazard is None else hazard_copy(Path(spec.net), spec.hazard)
    ng = read_net(net, hazard_seed=spec.seed, keep=keep)
    starts = parse_junctions(ng, spec.starts, spec.ugvs, "starts")
    goals = parse_junctions(ng, spec.goals, spec.ugvs, "goals")
    team = choose_team(ng, spec.ugvs, spec.seed)
    if starts is not None:
        team = [(s, g) for s, (_, g) in zip(starts, team, strict=True)]
    if goals is not None:
        team = [(s, g) for (s, _), g in zip(team, goals, strict=True)]
    ids = ng.scenario.node_ids
    for s, g in team:
        if s == g:
            raise NetworkError(f"start and goal are the same junction {ids[s]!r}")
    try:
        check_solvable(ng.scenario.with_team(ugvs=team, uavs=[]))
    except InputError as exc:  # (a scenario error: name the network it comes from)
        raise NetworkError(f"{ng.path.name}: {exc}") from None
    try:
        return prepare_run(ng.graph, team, spec.planner, spec.uavs, spec.seed, spec.trial, ng=ng)
    except UnsolvableError as exc:
        raise NetworkError(f"{ng.path.name}: {exc}") from None


def hazard_copy(net: Path, hazard: str) -> Path:
    """A copy of ``net`` (same name, in a temporary folder removed at exit) with the hazard of the
    tables in ``hazard`` derived from its OSM tags (:func:`osm_import.importer.rehazard`).  A
    gzipped network is copied decompressed (its name without ``.gz``)."""
    if not net.is_file():
        raise NetworkError(f"no network file {net}")
    tmp = Path(tempfile.mkdtemp(prefix="cosim-hazard-"))
    gz = is_gzipped(net)
    copy = tmp / (net.name.removesuffix(".gz") if gz and net.name.endswith(".gz") else net.name)
    atexit.register(_remove_copy, copy)
    if gz:
        try:
            with open_plain(net) as src, copy.open("wb") as dst:
                shutil.copyfileobj(src, dst)
        except (EOFError, OSError, zlib.error) as exc:
            raise NetworkError(f"{net}: not a whole gzip file ({exc})") from None
    else:
        shutil.copyfile(net, copy)
    rehazard(copy, hazard)
    return copy


def _remove_copy(copy: Path) -> None:
    """Remove the network copy of :func:`hazard_copy` and its folder, nothing else (a folder that
    holds anything more stays)."""
    copy.unlink(missing_ok=True)
    with contextlib.suppress(OSError):
        copy.parent.rmdir()


def config_record(spec: MissionSpec, prep: Prepared) -> dict[str, Any]:
    """The exact configuration of a mission (``config.json``)."""
    ids = prep.net.scenario.node_ids

    def version(dist: str) -> str:
        try:
            return md.version(dist)
        except md.PackageNotFoundError:
            return "unknown"

    rec = asdict(spec)
    rec["net"] = str(Path(spec.net).resolve())
    rec.update({
        "command": "run",
        "net_sha256": sha256_file(Path(spec.net)),
        # --hazard: the tables applied to the net's OSM tags ("hazard" is then "net")
        "hazard_tables": str(Path(spec.hazard).resolve()) if spec.hazard else None,
        "hazard_tables_sha256": sha256_file(Path(spec.hazard)) if spec.hazard else None,
        "route_files_sha256": [sha256_file(Path(rf)) for rf in spec.cosim.route_files],
        "starts_resolved": [ids[s] for s, _ in prep.team],
        "goals_resolved": [ids[g] for _, g in prep.team],
        "uav_starts": [ids[s] for s in prep.uav_starts],
        "hazard": prep.net.hazard,
        "uncertain_roads": int(prep.net.graph.n_pbps),
        "skipped_edges": prep.net.skipped,
        "rerun": _rerun_command(spec),
        **widening_record(spec.planner, spec.uav_widening, spec.iap_order),  # (resolved)
        "versions": {d: version(d) for d in ("sap-cosim", "eclipse-sumo", "libsumo", "torch")},
    })
    if spec.planner == "sap-liap":  # the predictor's weights decide its drone actions
        from sapcosim.sap.gnn.model import weights_record

        rec["liap_weights"] = weights_record()
    return rec


def _rerun_command(spec: MissionSpec) -> str:
    c = spec.cosim
    parts = ["cosim", "run", "--net", str(Path(spec.net).resolve()), "--planner", spec.planner,
             "--ugvs", str(spec.ugvs), "--uavs", str(spec.uavs), "--seed", str(spec.seed),
             "--trial", str(spec.trial), "--rollouts", str(spec.rollouts), "--top-k",
             str(spec.top_k), "--max-depth", str(spec.max_depth), "--exploration",
             str(spec.exploration), "--uav-speed-ratio", str(c.speeds.uav_ratio),
             "--ugv-speed", str(c.speeds.ugv_mps), "--step-length", str(c.step_length_s),
             "--background-vehicles", str(c.background_vehicles),
             "--team-planning", spec.team_planning,
             "--settle" if spec.settle else "--no-settle"]
    parts += ["--no-hold"] if spec.hold_cost is None else ["--hold-cost", str(spec.hold_cost)]
    parts += ["--uav-widening", str(planner_widening(spec.planner, spec.uav_widening))]
    order = widening_record(spec.planner, spec.uav_widening, spec.iap_order).get(
        "iap_widening_order")
    if order is not None:
        parts += ["--iap-widening-order", str(order)]
    if spec.jobs is not None:
        parts += ["--jobs", str(spec.jobs)]
    if spec.starts:
        parts += ["--starts", spec.starts]
    if spec.goals:
        parts += ["--goals", spec.goals]
    if spec.hazard:
        parts += ["--hazard", str(Path(spec.hazard).resolve())]
    for rf in c.route_files:
        parts += ["--routes", rf]
    if c.sumo_args:
        parts += ["--sumo-args", shlex.join(c.sumo_args)]
    if c.gui:
        parts.append("--gui")
    command = shlex.join(parts)
    if spec.planner == "sap-liap":
        from sapcosim.sap.gnn.model import WEIGHTS, WEIGHTS_ENV, weights_file

        weights = weights_file().resolve()
        if weights != WEIGHTS.resolve():  # (weights the variable chose: the rerun chooses them too)
            command = f"{WEIGHTS_ENV}={shlex.quote(str(weights))} {command}"
    return command


def is_run_folder(path: Path) -> bool:
    """A run folder written before folders carried markers: its config.json says ``run``."""
    try:
        return json.loads((path / "config.json").read_text()).get("command") == "run"
    except (OSError, ValueError, AttributeError):
        return False


def run_mission(spec: MissionSpec, out: Path | None = None, prep: Prepared | None = None,
                on_event: Any = None, force: bool = False) -> tuple[MissionResult, dict[str, Any]]:
    """Run one mission; with ``out`` write the complete run folder.  Returns (result, summary)."""
    prep = prep or prepare(spec)
    if out is None:
        return _run(spec, None, prep, on_event)
    with staged_output(out, "run", completion="summary.json", force=force,
                       recognise=is_run_folder) as st:
        res, summary = _run(spec, st.work, prep, on_event)
        st.commit()
    return res, summary


def _run(spec: MissionSpec, out: Path | None, prep: Prepared,
         on_event: Any) -> tuple[MissionResult, dict[str, Any]]:
    cfg = MCTSConfig(rollouts=spec.rollouts, max_depth=spec.max_depth,
                     exploration=spec.exploration, team=spec.team_planning, settle=spec.settle,
                     speeds=spec.cosim.speeds.planning(), hold_cost=spec.hold_cost,
                     uav_widening=spec.uav_widening, iap_order=spec.iap_order)
    planner = make_planner(spec.planner, prep.net.graph, prep.team, cfg, top_k=spec.top_k,
                           world=prep.world, jobs=spec.jobs)
    fcd = None
    try:
        if out is not None:
            (out / "config.json").write_text(json.dumps(config_record(spec, prep), indent=1)
                                             + "\n")
            fcd = out / "fcd.xml"
        res = execute(prep, planner, np.random.default_rng([spec.seed, spec.trial, 1]),
                      cfg.speeds, spec.cosim, seed=spec.seed, fcd_path=fcd, on_event=on_event)
    finally:
        close_planner(planner)
    assert isinstance(res, MissionResult)
    summary = mission_summary(spec, prep, res)
    if out is not None:
        write_outputs(out, spec, prep, res, summary)
    return res, summary


def mission_summary(spec: MissionSpec, prep: Prepared, res: MissionResult) -> dict[str, Any]:
    """``summary.json``: the mission's key, the run row of :mod:`cosim.rows` (``blocked_found`` a
    count; the roads are ``blocked_roads``) and the co-simulation's own figures (metres,
    seconds)."""
    overhead = max(res.wall_s - res.plan_time_s, 0.0)
    return {
        "net": Path(spec.net).name, "planner": spec.planner, "seed": spec.seed,
        "trial": spec.trial, "ugvs": len(prep.team), "uavs": len(prep.uav_starts),
        **result_row(res), "blocked_roads": res.blocked_found,
        "plan_time_total_s": round(res.plan_time_s, 4), "observations": res.observations,
        "blocked_in_world": int(prep.world.sum()), "uncertain_roads": int(prep.net.graph.n_pbps),
        "wall_s": round(res.wall_s, 3), "overhead_s": round(overhead, 3),
        "overhead_fraction": round(overhead / res.wall_s, 4) if res.wall_s > 0 else 0.0,
        "sim_steps": res.sim_steps, "teleports": res.teleports,
        "collisions": res.collisions, "ugv_collisions": res.ugv_collisions,
        "emergency_braking": res.emergency_braking, "background_removed": res.background_removed,
        "background_vehicles": res.background_vehicles,
    }


def write_outputs(out: Path, spec: MissionSpec, prep: Prepared, res: MissionResult,
                  summary: dict[str, Any]) -> None:
    """``events.csv``, ``summary.json``, ``trajectory.png``, the sumo-gui replay files and
    ``replay.html``."""
    with (out / "events.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=EVENT_COLUMNS, lineterminator="\n")
        w.writeheader()
        for ev in res.events:
            w.writerow(asdict(ev))
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    title = (f"{spec.planner} on {Path(spec.net).name}: cost {res.cost:.0f} m, "
             f"{res.mission_time_s:.0f} s, {res.decisions} decisions")
    attribution, water = _attribution(Path(spec.net)), read_water(Path(spec.net))
    trajectory_png(prep.net, res.ugv_tracks, res.uav_tracks, res.pbp_status, prep.team,
                   out / "trajectory.png", title, attribution=attribution, water=water)
    write_replay(out, prep.net, res, spec.cosim.step_length_s)
    fcd = out / "fcd.xml"
    write_replay_page(out / REPLAY_PAGE, prep.net, res, summary, prep.team,
                      read_fcd(fcd) if fcd.is_file() else {}, spec.cosim.step_length_s, title,
                      water, attribution, prep.uav_starts)


#: the run folder's page for a web browser (:mod:`cosim.replay_page`)
REPLAY_PAGE = "replay.html"


OSM_ATTRIBUTION = "© OpenStreetMap contributors"
ATTRIBUTION_FILE = "ATTRIBUTION.txt"
_OSM_FILES = re.compile(r'<osm-files\s+value="([^"]*)"')


def osm_origin(net: Path) -> str | None:
    """Whether ``net`` comes from OpenStreetMap: the name of its OSM extract (``""`` when not
    recorded), or None when nothing says it does.

    The evidence, first found wins: ``import.json`` of ``cosim import-osm`` beside the net (it names
    the source), an ``ATTRIBUTION.txt`` naming OpenStreetMap beside it (an import or run folder),
    netconvert's header (``<osm-files>``: only in nets netconvert wrote itself) and netconvert's OSM
    road types (``highway.*``: they stay in nets that were rewritten, e.g. by ``write_pbp``).
    Unreadable or malformed files count as no evidence; this never raises.
    """
    folder = net.parent
    try:
        meta = json.loads((folder / "import.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        meta = None
    if isinstance(meta, dict) and ("OpenStreetMap" in str(meta.get("attribution", ""))
                                   or "osm_ways" in meta):
        source = meta.get("source")
        return Path(source).name if isinstance(source, str) else ""
    try:
        note = (folder / ATTRIBUTION_FILE).read_text(encoding="utf-8", errors="replace")
    except OSError:
        note = ""
    if "OpenStreetMap" in note:
        found = re.search(r"^Source: (.+)$", note, re.MULTILINE)
        return found.group(1).strip() if found else ""
    try:
        return _osm_in_net(net)
    except (OSError, EOFError, zlib.error):
        return None


def _osm_in_net(net: Path) -> str | None:
    """:func:`osm_origin`'s evidence in the network file itself (gzipped or not): netconvert's
    ``<osm-files>`` in its header, else an OSM road type anywhere in it (a network edited after
    its import, e.g. SUMO's published scenarios, has them far down the file).  Remembered per
    file (path, size, modification time): a run asks twice, and a large network is read once."""
    st = net.stat()
    return _osm_in_file(str(net.resolve()), st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=16)
def _osm_in_file(path: str, size: int, mtime_ns: int) -> str | None:
    """:func:`_osm_in_net` of the file at ``path`` of that ``size`` and ``mtime_ns`` (the cache's
    key: a file written again is read again)."""
    with _open_net_text(Path(path)) as fh:
        text = fh.read(1 << 16)
        found = _OSM_FILES.search(text)
        if found:
            return ", ".join(Path(f).name for f in found.group(1).split(",") if f.strip())
        while text:
            if 'id="highway.' in text or 'type="highway.' in text:
                return ""
            text = text[-32:] + fh.read(1 << 20)  # (a match across two reads is kept)
            if len(text) <= 32:
                break
    return None


def _open_net_text(net: Path) -> Any:
    """``net`` (a ``.net.xml``, gzipped or not) opened for reading as text."""
    return open_plain(net, "rt", encoding="utf-8", errors="replace")


_PROJ = re.compile(r'<location\b[^>]*\bprojParameter="([^"]*)"')


def georeferenced(net: Path) -> bool:
    """Whether the SUMO network ``net`` (gzipped or not) is placed on the Earth: its
    ``<location>`` names a projection (``projParameter`` other than ``!``).  An unreadable file
    is not."""
    try:
        with _open_net_text(net) as fh:
            head = fh.read(1 << 16)
    except (OSError, EOFError, zlib.error):
        return False
    found = _PROJ.search(head)
    return found is not None and found.group(1).strip() not in ("", "!")


def _attribution(net: Path) -> str:
    """ODbL attribution (for ``trajectory.png``) of networks imported from OpenStreetMap."""
    return OSM_ATTRIBUTION if osm_origin(net) is not None else ""


def _attribution_text(net_name: str, source: str) -> str:
    """``ATTRIBUTION.txt`` of a run on an OpenStreetMap network."""
    lines = [f"Map data {OSM_ATTRIBUTION}, Open Database License (ODbL) 1.0.",
             f"The network {net_name} (copied here for the replay), trajectory.png and the replay "
             "are derived from OpenStreetMap data; the network is ODbL too."]
    if source:
        lines.append(f"Source: {source}")
    return "\n".join(lines) + "\n"


#: the replay's copy of ``fcd.xml``, each UGV cut into routable legs (:mod:`cosim.replay_fcd`)
REPLAY_FCD = "replay-fcd.xml"
#: the files a run folder holds besides its network's copy
RUN_FILES = ("config.json", "events.csv", "summary.json", "trajectory.png", "fcd.xml",
             REPLAY_FCD, "replay.add.xml", "replay.sumocfg", "gui-settings.xml", REPLAY_PAGE,
             ATTRIBUTION_FILE)


def net_copy_name(name: str) -> str:
    """The name of the network's copy in a run folder: its own, unless a run file has it (a
    network named ``summary.json`` was written over by the summary)."""
    return f"network-{name}.net.xml" if name in RUN_FILES else name


def write_replay(out: Path, ng: NetGraph, res: MissionResult, step_length: float) -> None:
    """sumo-gui replay: ``replay.sumocfg`` + ``replay.add.xml`` + ``gui-settings.xml``."""
    add = ET.Element("additional")
    ET.SubElement(add, "vType", id=UGV_TYPE, vClass="passenger", length="3.0", minGap="1.0",
                  color="20,90,220")
    colors = {"open": "0,170,60", "blocked": "220,30,30", "unknown": "150,150,150"}
    g = ng.graph
    for k in range(g.n_pbps):
        name = ng.roads[g.road_of_pbp[k]].fwd
        x, y = g.xy[g.n_vertices + k]
        ET.SubElement(add, "poi", id=f"pbp_{name}", x=f"{x:.2f}", y=f"{y:.2f}",
                      color=colors[res.pbp_status.get(name, "unknown")], layer="50",
                      type=f"pbp {res.pbp_status.get(name, 'unknown')}", width="4", height="4")
    for j, track in enumerate(res.uav_tracks):
        if len(track) < 2:
            continue
        shape = " ".join(f"{x:.2f},{y:.2f}" for _, x, y in track[:: max(1, len(track) // 400)])
        ET.SubElement(add, "poly", id=f"uav{j}_flight", shape=shape, color="240,160,0",
                      fill="0", lineWidth="1", layer="90", type="uav flight")
    net_name = net_copy_name(ng.path.name)
    if ng.path.resolve() != (out / net_name).resolve():
        shutil.copyfile(ng.path, out / net_name)  # the run folder replays on its own
    origin = osm_origin(ng.path)
    if origin is not None:  # the copied net is ODbL: its notice goes with it
        (out / ATTRIBUTION_FILE).write_text(_attribution_text(ng.path.name, origin),
                                            encoding="utf-8")
    ET.ElementTree(add).write(out / "replay.add.xml", encoding="utf-8", xml_declaration=True)
    xs = [p[0] for s in ng.shapes.values() for p in s]
    ys = [p[1] for s in ng.shapes.values() for p in s]
    gui = ET.Element("viewsettings")
    ET.SubElement(gui, "scheme", name="real world")
    ET.SubElement(gui, "delay", value="50")
    ET.SubElement(gui, "viewport", x=f"{(min(xs) + max(xs)) / 2:.1f}",
                  y=f"{(min(ys) + max(ys)) / 2:.1f}", zoom="100")
    ET.ElementTree(gui).write(out / "gui-settings.xml", encoding="utf-8", xml_declaration=True)
    cfg = ET.Element("configuration")
    inp = ET.SubElement(cfg, "input")
    ET.SubElement(inp, "net-file", value=net_name)
    ET.SubElement(inp, "additional-files", value="replay.add.xml")
    tm = ET.SubElement(cfg, "time")
    ET.SubElement(tm, "begin", value="0")
    ET.SubElement(tm, "end", value=f"{res.mission_time_s + 1:.2f}")
    ET.SubElement(tm, "step-length", value=str(step_length))
    # SUMO's fcd-replay device reads fcd.xml 2 x route-steps ahead (400 s by default) and, at each
    # later read, replaces the route of every UGV already driving "on init" (replaceRouteEdges(...,
    # onInit=true) in MSDevice_FCDReplay), which puts the vehicle's route back to its first edge;
    # when the UGV is then on the second or higher lane of a multi-lane road (OSM imports have
    # many, the bundled nets none) SUMO 1.28 crashes (SIGSEGV).  A route-steps beyond the mission's
    # end makes SUMO read the whole file before the first step: each UGV gets its full route at
    # insertion and no parser is left open at exit (which crashes too, when a replay ends early).
    horizon = max(res.mission_time_s, res.sim_steps * step_length) + 1.0
    proc = ET.SubElement(cfg, "processing")
    ET.SubElement(proc, "route-steps", value=str(math.ceil(horizon)))
    dev = ET.SubElement(cfg, "device")
    fcd = "fcd.xml"
    if (out / fcd).is_file():  # legs SUMO can route (see cosim.replay_fcd)
        split_legs(out / fcd, out / REPLAY_FCD, ng.successors)
        fcd = REPLAY_FCD
    ET.SubElement(dev, "device.fcd-replay.file", value=fcd)
    gui_el = ET.SubElement(cfg, "gui_only")
    ET.SubElement(gui_el, "gui-settings-file", value="gui-settings.xml")
    ET.ElementTree(cfg).write(out / "replay.sumocfg", encoding="utf-8", xml_declaration=True)


def format_event(ev: CosimEvent, decisions: int | None = None) -> str:
    """One live status line of ``cosim run``."""
    what = f"{ev.event} {ev.pbp} {ev.status}".strip()
    return f"[{ev.time_s:8.2f} s] {ev.robot:<6} {what}"
