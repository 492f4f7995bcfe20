"""Reading OpenStreetMap extracts with osmium (``.osm``, ``.osm.gz``, ``.osm.pbf``).

Collects what the hazard model needs that netconvert does not keep: the water (waterway lines,
riverbanks, coastlines, water areas (``natural=water``, any ``water=*``) and their multipolygon
members), as lon/lat polylines, and counts of drivable ways.
"""

from __future__ import annotations

import gzip
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

import osmium

from sapcosim.networks.sumo_tools import NetworkError
from sapcosim.sap.gzipped import GZIP_MAGIC, open_plain

WATERWAYS = {"river", "stream", "canal", "drain", "ditch", "riverbank"}
WATER_NATURAL = {"water", "coastline"}  # natural=* that is water (or its edge: the sea's)


def is_water(tags: Any) -> bool:
    """Whether an OSM way or relation with ``tags`` is water: a waterway, a riverbank, a coastline
    or a water body (``natural=water``, or any ``water=*``)."""
    return (tags.get("waterway") in WATERWAYS or tags.get("natural") in WATER_NATURAL
            or tags.get("water") not in (None, "", "no"))
DRIVABLE = {"motorway", "trunk", "primary", "secondary", "tertiary", "unclassified", "residential",
            "living_street", "service", "motorway_link", "trunk_link", "primary_link",
            "secondary_link", "tertiary_link", "road", "track"}


@dataclass
class OsmSummary:
    """What an extract holds: counts, and water polylines as lists of (lon, lat)."""

    nodes: int = 0
    ways: int = 0
    relations: int = 0
    drivable_ways: int = 0
    water: list[list[tuple[float, float]]] = field(default_factory=list)


def osm_format(path: Path) -> str:
    """``xml`` or ``pbf`` by the file's content (gzip-compressed XML counts as xml)."""
    with path.open("rb") as fh:
        head = fh.read(64)
    if head[:2] == GZIP_MAGIC:
        try:
            with gzip.open(path, "rb") as gz:
                head = gz.read(64)
        except (OSError, EOFError, zlib.error):
            raise NetworkError(f"{path.name}: broken gzip file") from None
        return "xml" if head.lstrip().startswith(b"<") else "unknown"
    if head.lstrip().startswith(b"<"):
        return "xml"
    if b"OSMHeader" in head:
        return "pbf"
    return "unknown"


def check_osm_file(path: Path) -> str:
    """Raise :class:`NetworkError` unless ``path`` looks like an OSM extract; returns its format."""
    if not path.exists():
        raise NetworkError(f"OSM file not found: {path}")
    if path.is_dir():
        raise NetworkError(f"OSM path is a directory: {path}")
    fmt = osm_format(path)
    if fmt == "unknown":
        raise NetworkError(f"{path.name} is not an OSM extract (.osm, .osm.gz or .osm.pbf)")
    if fmt == "xml":
        try:
            with open_plain(path) as fh:
                head = fh.read(2048)
        except (OSError, EOFError, zlib.error):
            raise NetworkError(f"{path.name}: broken gzip file") from None
        if b"<osm" not in head:
            raise NetworkError(f"{path.name} is XML but not OpenStreetMap (no <osm> root)")
    return fmt


def _osmium_errors() -> tuple[type[Exception], ...]:
    """The exceptions osmium raises on a broken extract."""
    # ValueError: "illegal id: 'a b'", "illegal version: 'x'"; InvalidLocationError: a bad lat/lon
    return RuntimeError, ValueError, osmium.InvalidLocationError


def _broken(path: Path, fmt: str, exc: Exception) -> NetworkError:
    """One-line NetworkError for an extract osmium could not read."""
    msg = str(exc).splitlines()[0] if str(exc) else "unreadable"
    if msg.startswith("illegal id: "):
        msg = f"illegal id {msg.removeprefix('illegal id: ')}; OSM ids are whole numbers"
    return NetworkError(f"{path.name}: broken OSM {fmt} file ({msg})")


def _osmium_name(path: Path, fmt: str) -> str:
    """osmium picks its parser from the file name; give it one that matches the content."""
    name = path.name.lower()
    if fmt == "pbf":
        return "pbf"
    return "osm.gz" if name.endswith(".gz") else "osm"


def read_osm(path: Path, fmt: str) -> OsmSummary:
    """Scan an extract: counts and water polylines (lon/lat)."""
    out = OsmSummary()
    kind = _osmium_name(path, fmt)
    water_members: set[int] = set()
    try:
        for entity in osmium.FileProcessor(osmium.io.File(str(path), kind), osmium.osm.RELATION):
            rel = cast(osmium.osm.Relation, entity)  # the entity filter lets only relations through
            tags = rel.tags
            if is_water(tags):
                water_members |= {m.ref for m in rel.members if m.type == "w"}
        proc = osmium.FileProcessor(osmium.io.File(str(path), kind)).with_locations()
        for entity in proc:
            # nodes, ways and relations (no areas are built; a changeset has no is_node() and fails)
            obj = cast("osmium.osm.Node | osmium.osm.Way | osmium.osm.Relation", entity)
            if obj.is_node():
                out.nodes += 1
            elif obj.is_relation():
                out.relations += 1
            elif obj.is_way():
                out.ways += 1
                way = cast(osmium.osm.Way, obj)
                tags = way.tags
                if tags.get("highway") in DRIVABLE:
                    out.drivable_ways += 1
                if is_water(tags) or way.id in water_members:
                    line = [(n.lon, n.lat) for n in way.nodes if n.location.valid()]
                    if len(line) >= 2:
                        out.water.append(line)
    except _osmium_errors() as exc:
        raise _broken(path, fmt, exc) from None
    if out.ways == 0:
        raise NetworkError(f"{path.name}: no OSM ways in the extract")
    if out.drivable_ways == 0:
        raise NetworkError(f"{path.name}: no drivable roads (highway=*) in the extract")
    return out


def pbf_to_xml(path: Path, out: Path) -> Path:
    """Write a ``.osm.pbf`` extract as ``.osm.gz`` XML for netconvert."""
    try:
        with osmium.SimpleWriter(str(out)) as writer:
            for obj in osmium.FileProcessor(osmium.io.File(str(path), "pbf")):
                writer.add(obj)
    except _osmium_errors() as exc:
        raise _broken(path, "pbf", exc) from None
    return out
