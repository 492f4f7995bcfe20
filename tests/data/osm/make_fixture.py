"""Cut the test fixture out of the shared Bad Hersfeld extract (run from the project root).

    python tests/data/osm/make_fixture.py ../shared/data/osm/bad_hersfeld_centre.osm.gz

Keeps every way with a node inside the box (9.712-9.724 E, 50.858-50.866 N) whole, with all its
nodes.  Map data © OpenStreetMap contributors, ODbL 1.0.
"""

from __future__ import annotations

import sys
from pathlib import Path

import osmium

BOX = (9.712, 50.858, 9.724, 50.866)  # lon_min, lat_min, lon_max, lat_max
OUT = Path(__file__).parent / "bad_hersfeld_bridge.osm.gz"


def inside(lon: float, lat: float) -> bool:
    return BOX[0] <= lon <= BOX[2] and BOX[1] <= lat <= BOX[3]


def main(src: str) -> None:
    keep_ways: set[int] = set()
    keep_nodes: set[int] = set()
    for w in osmium.FileProcessor(src).with_locations().with_filter(osmium.filter.EntityFilter(
            osmium.osm.WAY)):
        if not isinstance(w, osmium.osm.Way):  # the filter passes ways only
            continue
        if any(n.location.valid() and inside(n.lon, n.lat) for n in w.nodes):
            keep_ways.add(w.id)
            keep_nodes |= {n.ref for n in w.nodes}
    if OUT.exists():
        OUT.unlink()
    with osmium.SimpleWriter(str(OUT)) as out:
        for obj in osmium.FileProcessor(src):
            if ((isinstance(obj, osmium.osm.Node) and obj.id in keep_nodes)
                    or (isinstance(obj, osmium.osm.Way) and obj.id in keep_ways)):
                out.add(obj)
    print(f"{len(keep_ways)} ways, {len(keep_nodes)} nodes -> {OUT}")


if __name__ == "__main__":
    main(sys.argv[1])
