"""``cosim import-osm``: an OSM extract -> netconvert -> hazard model -> a SUMO net ready for runs.

The output folder ``DIR`` holds:

- ``district.net.xml``: the SUMO network, uncertain roads carrying ``pbp.p`` on both directions
  (and the two carriageways of a divided road one ``pbp.hazard``: one hazard, the higher p);
- ``netconvert.netccfg`` and ``netconvert.log``: the exact netconvert options and its messages;
- ``hazard.csv`` (``edge, name, reason, p, uncertain, hazard``: ``hazard`` is the shared id of a
  divided road's carriageways, else empty) and ``hazard.toml`` (the tables used);
- ``preview.png``: the district with the uncertain roads coloured by p;
- ``import.json``: source, counts, timings; ``ATTRIBUTION.txt``: the ODbL notice.

``DIR`` follows the output-folder rules of :mod:`sap.folders`: it may be new, empty, or an earlier
import (marker ``.cosim-folder.json``, or ``import.json`` with ``district.net.xml`` from an earlier
version); any other non-empty folder is refused unless ``force``, and then only the files above are
replaced; nothing else in ``DIR`` is ever removed.  The input is checked first, then everything is
written into a staging folder ``DIR/.cosim-partial-*`` whose files move in only once the import is complete
(``import.json`` last; the marker then says ``complete``), so a failed or killed import never leaves a
folder that looks finished.  netconvert dies with the importing process (SIGKILL included; see
:func:`networks.sumo_tools.run_tool`), and the staging folder of a process that died is removed by the
next import into ``DIR``.
"""

from __future__ import annotations

import csv
import itertools
import json
import re
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from scipy.spatial import cKDTree

from sapcosim.networks.carriageways import Carriageway, hazard_name, pair_carriageways
from sapcosim.networks.sumo_net import NetGraph, point_at, read_net
from sapcosim.networks.sumo_tools import (
    HAZARD_PARAM,
    PBP_PARAM,
    VCLASS,
    NetworkError,
    netconvert_message,
    run_tool,
    sha256_file,
    sumo_binary,
)
from sapcosim.osm_import.hazard import (
    RoadHazard,
    check_max_uncertain,
    load_hazard,
    road_hazard,
    select_uncertain,
)
from sapcosim.osm_import.osm_read import check_osm_file, pbf_to_xml, read_osm
from sapcosim.osm_import.preview import preview_png
from sapcosim.sap.folders import staged_output

ATTRIBUTION = "© OpenStreetMap contributors"
COMMAND = "import-osm"
NET_NAME = "district.net.xml"
COMPLETION = "import.json"
NETCONVERT_OPTIONS = [
    "--geometry.remove", "true", "--roundabouts.guess", "true", "--ramps.guess", "true",
    "--junctions.join", "true", "--tls.guess-signals", "true", "--tls.discard-simple", "true",
    "--tls.join", "true", "--keep-edges.by-vclass", VCLASS, "--remove-edges.isolated", "true",
    "--keep-edges.components", "1", "--osm.all-attributes", "true",
    "--osm.extra-attributes", "bridge,tunnel,ford,name,layer", "--output.street-names", "true",
    "--output.original-names", "true",
]


def _netconvert(osm: Path, work: Path) -> None:
    """Convert ``osm`` into ``work/district.net.xml``, saving netconvert's configuration and log."""
    cfg = work / "netconvert.netccfg"
    base = [sumo_binary("netconvert"), "--osm-files", str(osm.resolve()), "--output-file", NET_NAME,
            *NETCONVERT_OPTIONS]
    proc = run_tool([*base, "--save-configuration", cfg.name], work)
    if not cfg.exists():
        raise NetworkError(f"netconvert could not write its configuration: "
                           f"{netconvert_message(proc.stderr or proc.stdout)}")
    proc = run_tool([sumo_binary("netconvert"), "-c", cfg.name, "--log", "netconvert.log",
                     "--no-warnings", "false"], work)
    net = work / NET_NAME
    if proc.returncode != 0 or not net.exists():
        raise NetworkError(f"netconvert failed on {osm.name}: "
                           f"{netconvert_message(proc.stderr or proc.stdout)}")


#: the district's water lines in the network's frame (metres): JSON ``{"lines": [[[x, y], ...]]}``
WATER_FILE = "water.json"


def write_water(path: Path, water: list[np.ndarray]) -> None:
    """Save the water lines (network frame, metres, to 0.1 m) for the run folders' maps."""
    lines = [[[round(float(x), 1), round(float(y), 1)] for x, y in line] for line in water]
    path.write_text(json.dumps({"lines": lines}, separators=(",", ":")) + "\n")


def read_water(net: Path) -> list[np.ndarray]:
    """The water lines saved beside ``net`` by its import (none when there is no readable
    ``water.json``: a network that is not an import)."""
    try:
        doc = json.loads((net.parent / WATER_FILE).read_text(encoding="utf-8"))
        return [np.asarray(line, dtype=float).reshape(-1, 2) for line in doc["lines"]]
    except (OSError, ValueError, KeyError, TypeError):
        return []


def water_xy(net_path: Path, water: list[list[tuple[float, float]]]) -> list[np.ndarray]:
    """Water polylines in the network's frame (metres)."""
    net = sumolib.net.readNet(str(net_path), withInternal=False, withPrograms=False)
    return [np.asarray([net.convertLonLat2XY(lon, lat) for lon, lat in line], dtype=float)
            for line in water]


def _water_tree(lines: list[np.ndarray], step: float = 5.0) -> cKDTree | None:
    """KD-tree over points every ``step`` metres along the water polylines (None without water)."""
    pts: list[np.ndarray] = []
    for xy in lines:
        for p, q in itertools.pairwise(xy):
            n = max(int(np.hypot(*(q - p)) / step), 1)
            pts.append(p + np.linspace(0.0, 1.0, n + 1)[:, None] * (q - p))
    return cKDTree(np.concatenate(pts)) if pts else None


def _densify(shape: list[tuple[float, ...]], step: float = 5.0) -> np.ndarray:
    """A polyline (metres) with points added about ``step`` metres apart along each segment."""
    xy = np.asarray([p[:2] for p in shape], dtype=float)
    out = [xy[:1]]
    for p, q in itertools.pairwise(xy):
        n = max(int(np.hypot(*(q - p)) / step), 1)
        out.append(p + np.linspace(0.0, 1.0, n + 1)[1:, None] * (q - p))
    return np.concatenate(out)


def assess(net_path: Path, water: list[np.ndarray], cfg: dict[str, Any]) -> list[RoadHazard]:
    """Hazard of every road of the converted network (one entry per forward edge)."""
    net = sumolib.net.readNet(str(net_path), withInternal=False, withPrograms=False)
    tree = _water_tree(water)
    edges = [e for e in net.getEdges(withInternal=False) if e.getFunction() == "" and
             e.allows(VCLASS)]
    ends = {(e.getFromNode().getID(), e.getToNode().getID()) for e in edges}
    seen: set[tuple[str, str]] = set()
    out: list[RoadHazard] = []
    for e in edges:
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        if (a, b) in seen or a == b:
            continue
        seen |= {(a, b), (b, a)}
        two_way = (b, a) in ends
        cls = (e.getType() or "").removeprefix("highway.")
        params = e.getParams()
        dist = float(tree.query(_densify(e.getShape()))[0].min()) if tree is not None else np.inf
        out.append(road_hazard(e.getID(), e.getName() or "", cls, params, dist, two_way, cfg))
    return out


def pair_divided(net_path: Path, chosen: list[RoadHazard], roads: list[RoadHazard]
                 ) -> tuple[list[RoadHazard], dict[str, str]]:
    """The chosen roads with the twin carriageway of every chosen divided road
    (:mod:`networks.carriageways`), both at the pair's higher p, and each paired edge's shared
    hazard id."""
    net = sumolib.net.readNet(str(net_path), withInternal=False, withPrograms=False)
    one_way = [r for r in roads if not r.two_way]
    ways = []
    for r in one_way:
        shape = net.getEdge(r.edge).getShape()
        ways.append(Carriageway(r.edge, (float(shape[0][0]), float(shape[0][1])),
                                (float(shape[-1][0]), float(shape[-1][1])), point_at(shape, 0.5),
                                float(net.getEdge(r.edge).getLength())))
    by_edge = {r.edge: r for r in roads}
    picked = {r.edge: r for r in chosen}
    names: dict[str, str] = {}
    for pair in pair_carriageways(ways):
        if not (pair[0] in picked or pair[1] in picked):
            continue
        p = max(by_edge[e].p for e in pair)
        for e in pair:
            r = by_edge[e]
            reasons = r.reasons if "divided road" in r.reasons else [*r.reasons, "divided road"]
            picked[e] = RoadHazard(r.edge, r.name, reasons, p, r.two_way, r.water_m)
            names[e] = hazard_name(pair)
    out = sorted(picked.values(), key=lambda r: (-r.p, r.water_m, r.edge))
    return out, names


def write_pbp(net_path: Path, chosen: list[RoadHazard], roads: list[RoadHazard],
              hazards: dict[str, str] | None = None) -> None:
    """Add ``pbp.p`` to both directions of every chosen road (and ``pbp.hazard`` to the edges in
    ``hazards``), removing any the network had; when none is chosen, ``pbp.p = 0`` on every road,
    so that the network says it is certain (a network without any ``pbp.p`` would get the
    default hazard)."""
    net = sumolib.net.readNet(str(net_path), withInternal=False, withPrograms=False)
    hazards = hazards or {}
    p_of: dict[str, float] = {}
    for r in chosen or roads:
        p = r.p if chosen else 0.0
        e = net.getEdge(r.edge)
        p_of[r.edge] = p
        for o in e.getToNode().getOutgoing():
            if o.getToNode() == e.getFromNode() and o.allows(VCLASS):
                p_of[o.getID()] = p
    tree = ET.parse(net_path)
    for el in tree.getroot().iter("edge"):
        eid = el.get("id")
        for old in el.findall(f"param[@key='{PBP_PARAM}']") + el.findall(
                f"param[@key='{HAZARD_PARAM}']"):
            el.remove(old)  # (a network's earlier hazard is replaced as a whole)
        if eid in p_of:
            ET.SubElement(el, "param", key=PBP_PARAM, value=f"{p_of[eid]:.4f}")
            if eid in hazards:
                ET.SubElement(el, "param", key=HAZARD_PARAM, value=hazards[eid])
    ET.indent(tree, space="    ")
    tree.write(net_path, encoding="utf-8", xml_declaration=True)


def _write_hazard_csv(path: Path, roads: list[RoadHazard], chosen: dict[str, RoadHazard],
                      hazards: dict[str, str], ng: NetGraph) -> None:
    """``hazard.csv``: one row per road, most hazardous first.  A road the planning graph keeps as
    one edge is named as the co-simulation names its PBP (its forward edge, as in ``events.csv``);
    a road merged into a longer chain keeps its own edge id."""
    def pbp_id(edge: str) -> str:
        slot = ng.edge_road.get(edge)
        if slot is None or len(ng.roads[slot.road].fwd_edges) != 1:
            return edge
        return ng.roads[slot.road].fwd

    with path.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["edge", "name", "reason", "p", "uncertain", "hazard"])
        rows = [chosen.get(r.edge, r) for r in roads]
        for r in sorted(rows, key=lambda r: (-r.p, pbp_id(r.edge))):
            w.writerow([pbp_id(r.edge), r.name, ";".join(r.reasons), r.p, int(r.edge in chosen),
                        hazards.get(r.edge, "")])


_BARE = re.compile(r"[A-Za-z0-9_-]+")


def _toml(cfg: dict[str, Any]) -> str:
    """The hazard tables as TOML text (``hazard.toml``)."""
    lines = ["# hazard tables used by cosim import-osm (probabilities, metres)"]
    for table, values in cfg.items():
        lines.append(f"\n[{table}]")
        lines += [f"{k if _BARE.fullmatch(k) else json.dumps(k)} = {v}" for k, v in values.items()
                  if v is not None]  # (an unset max_uncertain: no cap)
    return "\n".join(lines) + "\n"


def rehazard(net_path: Path, hazard: str | Path | None) -> tuple[int, int]:
    """Give a network that kept its OSM tags (netconvert's ``--osm.all-attributes``) the hazard of
    the tables in ``hazard``, in place: road class, ``bridge``, ``tunnel`` and ``ford`` as
    ``cosim import-osm`` applies them (water is not in a SUMO network: only an import from the
    extract knows it).  Returns (uncertain roads, divided roads); a network without OSM road
    classes is an :class:`~networks.sumo_tools.NetworkError`."""
    cfg = load_hazard(hazard)
    net = sumolib.net.readNet(str(net_path), withInternal=False, withPrograms=False)
    if not any((e.getType() or "").startswith("highway.") for e in net.getEdges()):
        raise NetworkError(f"{net_path.name} has no OSM road classes (edge type highway.*): "
                           f"--hazard needs a network converted from OpenStreetMap")
    roads = assess(net_path, [], cfg)
    chosen, hazards = pair_divided(net_path, select_uncertain(roads, cfg), roads)
    write_pbp(net_path, chosen, roads, hazards)
    return len(chosen), len(hazards) // 2


def earlier_import(folder: Path) -> bool:
    """True for a folder written by an import-osm from before the folder marker."""
    return (folder / COMPLETION).is_file() and (folder / NET_NAME).is_file()


def import_osm(src: str | Path, out: str | Path, hazard: str | Path | None = None,
               max_uncertain: int | None = None, force: bool = False) -> dict[str, Any]:
    """Import an OSM extract into ``out`` (see the module docstring); returns ``import.json``.

    Bad input (the extract, the hazard file, ``max_uncertain``, a foreign ``out`` without
    ``force``) raises :class:`sap.errors.InputError` before anything is written.
    """
    t0 = time.perf_counter()
    src, out = Path(src), Path(out)
    fmt = check_osm_file(src)
    cfg = load_hazard(hazard)
    if max_uncertain is not None:
        cfg["selection"]["max_uncertain"] = check_max_uncertain(max_uncertain, "--max-uncertain")
    summary = read_osm(src, fmt)  # a broken extract is reported before the folder is touched
    with staged_output(out, COMMAND, completion=COMPLETION, force=force,
                       recognise=earlier_import) as staged:
        work = staged.work
        osm = pbf_to_xml(src, work / "source.osm.gz") if fmt == "pbf" else src
        t1 = time.perf_counter()
        _netconvert(osm, work)
        t2 = time.perf_counter()
        water = water_xy(work / NET_NAME, summary.water)
        roads = assess(work / NET_NAME, water, cfg)
        if not roads:
            raise NetworkError(f"{src.name}: no roads a passenger car may use after conversion")
        chosen, hazards = pair_divided(work / NET_NAME, select_uncertain(roads, cfg), roads)
        write_pbp(work / NET_NAME, chosen, roads, hazards)
        if fmt == "pbf":
            (work / "source.osm.gz").unlink()
        (work / "hazard.toml").write_text(_toml(cfg))
        ng = read_net(work / NET_NAME)
        _write_hazard_csv(work / "hazard.csv", roads, {r.edge: r for r in chosen}, hazards, ng)
        write_water(work / WATER_FILE, water)
        preview_png(ng, water, work / "preview.png",
                    f"{src.name}: {ng.graph.n_pbps} uncertain roads of {len(ng.roads)}")
        (work / "ATTRIBUTION.txt").write_text(
            f"Map data {ATTRIBUTION}, Open Database License (ODbL) 1.0.\n"
            "This network is derived from OpenStreetMap data and is ODbL too.\n")
        meta = {
            "source": str(src.resolve()), "source_sha256": sha256_file(src), "format": fmt,
            "attribution": ATTRIBUTION, "osm_nodes": summary.nodes, "osm_ways": summary.ways,
            "drivable_ways": summary.drivable_ways, "water_lines": len(summary.water),
            "junctions": len(ng.scenario.node_ids), "roads": len(ng.roads),
            "one_way_roads": int(sum(e.oneway for e in ng.scenario.edges)),
            "uncertain_roads": int(ng.graph.n_pbps),
            "hazards": int(ng.graph.n_groups),  # divided roads' carriageways count as one
            "divided_roads": len(hazards) // 2,
            "max_uncertain": cfg["selection"]["max_uncertain"],  # None: no cap
            "netconvert_s": round(t2 - t1, 3), "total_s": round(time.perf_counter() - t0, 3),
        }
        (work / COMPLETION).write_text(json.dumps(meta, indent=1) + "\n")
        staged.commit()
    return meta
