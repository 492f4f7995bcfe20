"""The SUMO scene of a mission: SUMO's start, the vehicle types, the closed roads' barriers, the
PBP and UAV markers (POIs) and the seeded background traffic.

Every function is handed the libsumo module (``traci``) and, where it needs lane lengths or PBP
names, the mission's :class:`~cosim.mission.routing.Router`.
"""

from __future__ import annotations

import contextlib
import logging
import os
import shlex
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

import numpy as np

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.routing import POS_TOL, Router
from sapcosim.cosim.uav import Uav
from sapcosim.networks.sumo_tools import NetworkError, run_tool, sumo_binary, sumo_tool
from sapcosim.sap.errors import InputError
from sapcosim.sap.status import BLOCKED

LOG = logging.getLogger(__name__)

UGV_TYPE = "sap_ugv"
BARRIER_TYPE = "sap_barrier"
BACKGROUND_TYPE = "sap_background"
UGV_LENGTH = 3.0  # m
UGV_MIN_GAP = 1.0  # m kept to the vehicle ahead
BARRIER_LENGTH = 1.0  # m
BACKGROUND_SPACING_M = 40.0  # m of passenger lane per background vehicle, at most
PBP_GREY = (160, 160, 160, 255)
PBP_RED = (220, 30, 30, 255)
PBP_GREEN = (40, 170, 60, 255)


@contextlib.contextmanager
def _stderr_to(sink: IO[str]) -> Iterator[None]:
    """Point file descriptor 2 (where SUMO's C++ core writes its errors) at ``sink`` for a while."""
    sys.stderr.flush()
    saved = os.dup(2)
    os.dup2(sink.fileno(), 2)
    try:
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _first_error(text: str) -> str:
    """SUMO's first error in ``text`` (its log), with the line after it where that line ends in
    a colon (SUMO names the option on one line and gives the reason on the next)."""
    lines = [ln.strip() for ln in text.splitlines()]
    for i, ln in enumerate(lines):
        if "rror" in ln:
            out = ln.removeprefix("Error: ")
            if out.endswith(":") and i + 1 < len(lines) and lines[i + 1]:
                out += " " + lines[i + 1].removeprefix("Error: ")
            return out
    return ""


#: SUMO options the co-simulation sets from its own settings: given in ``sumo_args`` they are an
#: error naming the ``cosim run`` option to use (short forms as SUMO spells them)
OWNED_OPTIONS = {"--net-file": "--net", "-n": "--net", "--step-length": "--step-length",
                 "--seed": "--seed", "--configuration-file": "(none)", "-c": "(none)",
                 "--fcd-output": "(the run folder's fcd.xml)", "--device.fcd.explicit": "(none)",
                 "--device.fcd.probability": "(none)",
                 "--time-to-teleport": "(none: UGVs never teleport)",
                 "--time-to-teleport.remove": "(none)",
                 "--collision.action": "(none: a UGV collision fails the mission)",
                 "--random": "--seed", "--remote-port": "(none: TraCI's own)",
                 "--begin": "(none: the mission starts at 0 s)",
                 "--end": "(none: the mission runs until its UGVs arrive)",
                 "--output-prefix": "(none: the run folder's files have their own names)"}
#: SUMO options with which SUMO prints, or writes a file, and stops without running a mission
NOT_A_MISSION = {"--version", "-V", "--help", "-?", "--save-configuration", "-C",
                 "--save-template", "--save-schema"}
#: SUMO options whose files add to the co-simulation's own
LIST_OPTIONS = {"-a": "--additional-files", "--additional-files": "--additional-files",
                "-r": "--route-files", "--route-files": "--route-files"}
SYNONYMS = {"-W": "--no-warnings", "--suppress-warnings": "--no-warnings", "-v": "--verbose",
            "-b": "--begin", "-e": "--end"}


def _user_options(args: tuple[str, ...]) -> list[tuple[str, str | None]]:
    """``args`` (SUMO's command-line syntax) as (option, value or None) pairs."""
    out: list[tuple[str, str | None]] = []
    i = 0
    while i < len(args):
        opt = args[i]
        if not opt.startswith("-"):
            raise InputError(f"--sumo-args: {opt!r} is not a SUMO option (options start with -)")
        if "=" in opt:
            name, value = opt.split("=", 1)
            out.append((name, value))
            i += 1
        elif i + 1 < len(args) and not args[i + 1].startswith("-"):
            out.append((opt, args[i + 1]))
            i += 2
        else:
            out.append((opt, None))  # a flag
            i += 1
    return out


def sumo_command(net: Path, cfg: CosimConfig, seed: int, fcd_path: Path | None,
                 vtypes_file: str) -> list[str]:
    """SUMO's command line for a mission (teleports off, collisions warned, seeded).

    ``cfg.sumo_args`` come after: one of the co-simulation's defaults that they name is replaced
    by theirs (``--no-warnings false`` brings SUMO's warnings back, say); additional and route
    files add to the co-simulation's own (``cfg.route_files`` are route files too); the options
    the co-simulation sets from its settings (:data:`OWNED_OPTIONS`) are an :class:`InputError`.
    """
    defaults: list[tuple[str, str]] = [
        ("--no-step-log", "true"), ("--no-warnings", "true"),
        ("--collision.mingap-factor", "0"), ("--default.speeddev", "0"),
        ("--ignore-junction-blocker", "5"), ("--time-to-impatience", "10")]
    if cfg.gui:  # (the user's own values of these replace them too)
        defaults += [("--start", "true"), ("--quit-on-end", "true")]
    lists: dict[str, list[str]] = {"--additional-files": [vtypes_file],
                                   "--route-files": list(cfg.route_files)}
    extra: list[str] = []
    for opt, value in _user_options(cfg.sumo_args):
        name = SYNONYMS.get(opt, opt)
        if name in OWNED_OPTIONS:
            raise InputError(f"--sumo-args: {opt} is set by the co-simulation; use "
                             f"{OWNED_OPTIONS[name]}")
        if name in NOT_A_MISSION:
            raise InputError(f"--sumo-args: {opt} makes SUMO stop before the mission (run "
                             f"sumo {opt} on its own)")
        if name in LIST_OPTIONS:
            if not value:
                raise InputError(f"--sumo-args: {opt} needs a value")
            lists[LIST_OPTIONS[name]] += value.split(",")
            continue
        defaults = [(o, v) for o, v in defaults if o != name]
        extra += [name] if value is None else [name, value]
    # only background vehicles may give up in a jam (their vType's timeToTeleport; UGVs keep the
    # global -1); they are then removed, never teleported, so nothing jumps along a road
    cmd = [sumo_binary("sumo-gui" if cfg.gui else "sumo"), "-n", str(net), "--step-length",
           str(cfg.step_length_s), "--time-to-teleport", "-1", "--time-to-teleport.remove", "true",
           "--seed", str(seed), "--collision.action", "warn"]
    for opt, value in defaults:
        cmd += [opt, value]
    for opt, files in lists.items():
        if files:
            cmd += [opt, ",".join(files)]
    if fcd_path is not None:
        # the UGVs carry the FCD device by their vType's parameter (start_sumo), nothing else:
        # libsumo keeps the first session's --device.fcd.explicit list for the later sessions
        # of the process, whose other UGVs would then be missing from fcd.xml
        cmd += ["--fcd-output", str(fcd_path), "--device.fcd.probability", "0"]
    return cmd + extra


def start_sumo(traci: Any, net: Path, cfg: CosimConfig, seed: int,
               fcd_path: Path | None) -> None:
    """Start SUMO on ``net`` and define the UGV and barrier vehicle types; a network SUMO refuses
    is a :class:`NetworkError` in SUMO's own words."""
    with tempfile.NamedTemporaryFile("w", suffix=".add.xml", delete=False) as vtypes:
        vtypes.write(f'<additional><vType id="{BACKGROUND_TYPE}" color="150,150,150" '
                     f'timeToTeleport="{float(cfg.background_stuck_s):g}"/></additional>')
    cmd = sumo_command(net, cfg, seed, fcd_path, vtypes.name)
    LOG.info("SUMO: %s", shlex.join(cmd))
    with tempfile.TemporaryFile("w+") as log:
        try:
            with _stderr_to(log):
                traci.start(cmd)
        except Exception as exc:  # SUMO refused to start: say why, in SUMO's own words
            log.seek(0)
            given = [name for name, value in (("--sumo-args", cfg.sumo_args),
                                              ("--routes", cfg.route_files)) if value]
            what = (f"SUMO cannot start on {net.name} with {' and '.join(given)}" if given
                    else f"SUMO cannot load {net.name}")  # (then the network is what it read)
            raise NetworkError(f"{what}: {_first_error(log.read()) or exc}") from None
        finally:
            os.unlink(vtypes.name)
    vt = traci.vehicletype
    vt.copy("DEFAULT_VEHTYPE", UGV_TYPE)
    vt.setVehicleClass(UGV_TYPE, "passenger")
    vt.setMaxSpeed(UGV_TYPE, cfg.speeds.ugv_mps)
    vt.setLength(UGV_TYPE, UGV_LENGTH)
    vt.setMinGap(UGV_TYPE, UGV_MIN_GAP)
    vt.setAccel(UGV_TYPE, cfg.ugv_accel_mps2)
    vt.setDecel(UGV_TYPE, cfg.ugv_decel_mps2)
    vt.setEmergencyDecel(UGV_TYPE, max(12.0, cfg.ugv_decel_mps2))
    vt.setColor(UGV_TYPE, (20, 90, 220, 255))
    if fcd_path is not None:
        vt.setParameter(UGV_TYPE, "has.fcd.device", "true")
    vt.copy("DEFAULT_VEHTYPE", BARRIER_TYPE)
    vt.setVehicleClass(BARRIER_TYPE, "ignoring")
    vt.setLength(BARRIER_TYPE, BARRIER_LENGTH)
    vt.setMinGap(BARRIER_TYPE, 0.0)
    vt.setColor(BARRIER_TYPE, PBP_RED)


def blocked_edges(router: Router, world: np.ndarray) -> list[str]:
    """Both SUMO edges of every closed road of the hidden world, in PBP order."""
    out: list[str] = []
    for k in np.flatnonzero(world):
        out += [e for e in router.pbp_edges(int(k)) if e]
    return out


def barrier_front(lane_len: float, cfg: CosimConfig) -> float:
    """Where on a closed lane of ``lane_len`` metres its barrier's front stands (metres from the
    lane's start): ``barrier_offset_m`` past the midpoint, but on the lane."""
    return round(min(0.5 * lane_len + cfg.barrier_offset_m, lane_len - 0.1), 2)


def barrier_length(lane_len: float, cfg: CosimConfig) -> float:
    """The length (metres) of a closed lane's barrier: :data:`BARRIER_LENGTH`, shorter on a lane
    too short to hold it in front of its front (a barrier reaching back into the junction would
    block the junction's crossing movements for good: Bologna's a53[1][1][0], 0.2 m)."""
    return round(min(BARRIER_LENGTH, max(barrier_front(lane_len, cfg) - 0.01, 0.01)), 2)


def midpoint_reachable(lane_len: float, cfg: CosimConfig) -> bool:
    """Whether a UGV can drive up to the midpoint of a closed lane of ``lane_len`` metres: its
    front, ``UGV_MIN_GAP`` behind the barrier's rear, gets there, and the whole UGV fits on the
    lane in front of the barrier (SUMO lets no vehicle into a junction it cannot leave: one that
    did not fit waited before the junction for good).  Not on lanes of a few metres (below about
    5 m), where the UGV sees the closure from the lane before."""
    front = barrier_front(lane_len, cfg) - barrier_length(lane_len, cfg) - UGV_MIN_GAP
    return front >= max(0.5 * lane_len, UGV_LENGTH) - POS_TOL


def place_barriers(traci: Any, router: Router, world: np.ndarray, cfg: CosimConfig) -> None:
    """Close every blocked road of the hidden world: a stopped barrier on each lane of both
    directions, its front ``barrier_offset_m`` past the midpoint."""
    for edge in blocked_edges(router, world):
        rid = f"barrier_route_{edge}"
        traci.route.add(rid, [edge])
        for li in range(traci.edge.getLaneNumber(edge)):
            lane_len = router.length(f"{edge}_{li}")
            pos = barrier_front(lane_len, cfg)
            vid = f"barrier_{edge}_{li}"
            traci.vehicle.add(vid, rid, typeID=BARRIER_TYPE, departPos=f"{pos:.2f}",
                              departSpeed="0", departLane=str(li))
            traci.vehicle.setStop(vid, edge, pos=pos, laneIndex=li, duration=1e9)
            length = barrier_length(lane_len, cfg)
            if length < BARRIER_LENGTH:  # all of it on its lane
                traci.vehicle.setLength(vid, length)


def add_pois(traci: Any, router: Router, status: np.ndarray, uavs: list[Uav]) -> None:
    """A marker per PBP (grey; red where the belief knows it blocked) and per UAV."""
    g = router.g
    for k in range(g.n_pbps):
        x, y = g.xy[g.n_vertices + k]
        color = PBP_RED if status[k] == BLOCKED else PBP_GREY
        traci.poi.add(f"pbp_{router.pbp_name(k)}", float(x), float(y), color, "pbp", 50,
                      width=4.0, height=4.0)
    for j, uav in enumerate(uavs):
        traci.poi.add(f"uav{j}", uav.x, uav.y, (250, 170, 0, 255), "uav", 100,
                      width=6.0, height=6.0)
        uav.track.append((0.0, uav.x, uav.y))


def random_trips(net: Path, count: int, seed: int, window_s: float) -> list[tuple[str, str, float]]:
    """``count`` random passenger trips (from edge, to edge, departure s) drawn by SUMO's
    ``randomTrips.py`` (its default weighting of edges by length and lanes), seeded by ``seed``,
    departing at random over ``window_s`` seconds."""
    tool = sumo_tool("randomTrips.py")
    with tempfile.TemporaryDirectory(prefix="cosim-trips-") as tmp:
        out = Path(tmp) / "trips.xml"
        cmd = [sys.executable, str(tool), "-n", str(net.resolve()), "-o", str(out), "--seed",
               str(seed), "-b", "0", "-e", f"{window_s:g}", "--period",
               f"{window_s / max(count, 1):g}", "--random-depart", "--vehicle-class", "passenger",
               "--prefix", "bgtrip", "--min-distance", "50"]
        # (the tool finds sumolib under SUMO_HOME: the child's, not this process's environment)
        env = {**os.environ, "SUMO_HOME": str(tool.parents[1])}
        proc = run_tool(cmd, tmp, env=env)
        if proc.returncode != 0 or not out.is_file():
            last = (proc.stderr or proc.stdout).strip().splitlines()[-1:]
            raise NetworkError(f"randomTrips.py failed on {net.name}: {' '.join(last)}")
        root = ET.parse(out).getroot()
    trips = [(t.get("from", ""), t.get("to", ""), float(t.get("depart", "0")))
             for t in root.iter("trip")]
    return [t for t in trips if t[0] and t[1]]


def add_background(traci: Any, router: Router, world: np.ndarray, cfg: CosimConfig,
                   seed: int) -> list[tuple[float, tuple[str, ...]]]:
    """Seeded random background trips (SUMO's ``randomTrips.py``) that know the closures: each
    trip is routed around the blocked roads (a trip with no such route is dropped).

    Returns each added trip's departure time (s) and its first two edges.
    """
    count = int(cfg.background_vehicles)
    if count <= 0:
        return []
    # at most one vehicle per BACKGROUND_SPACING_M of lane: denser traffic gridlocks small towns
    lane_m = sum(router.length(lane) for lane in router.ng.passenger_lane.values())
    count = min(count, max(1, int(lane_m / BACKGROUND_SPACING_M)))
    # five candidates per vehicle: some cannot be routed around the closures
    trips = random_trips(router.ng.path, 5 * count, seed, float(cfg.background_window_s))
    closed = set(blocked_edges(router, world))
    for e in closed:
        traci.edge.adaptTraveltime(e, 1e7)
    known = set(router.ng.successors)
    departures: list[tuple[float, tuple[str, ...]]] = []
    for i, (src, dst, depart) in enumerate(trips):
        if len(departures) >= count:
            break
        if src not in known or dst not in known or src == dst:
            continue
        rt = traci.simulation.findRoute(src, dst, vType=BACKGROUND_TYPE)
        if not rt.edges or rt.travelTime >= 1e6 or closed & set(rt.edges):
            continue
        rid = f"bg_route_{i}"
        traci.route.add(rid, list(rt.edges))
        traci.vehicle.add(f"bg{i}", rid, typeID=BACKGROUND_TYPE, depart=f"{depart:.2f}",
                          departLane="best", departSpeed="max")
        departures.append((round(depart, 2), tuple(rt.edges[:2])))
    for e in closed:
        traci.edge.adaptTraveltime(e, -1.0)  # back to the default travel time
    return departures

