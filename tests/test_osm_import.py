"""cosim import-osm on a small real OSM fixture (© OpenStreetMap contributors, ODbL)."""

from __future__ import annotations

import csv
import gzip
import json
from pathlib import Path

import osmium
import pytest

from sapcosim.cosim.cli import main
from sapcosim.networks.sumo_net import read_net
from sapcosim.osm_import.importer import import_osm
from sapcosim.osm_import.osm_read import is_water, read_osm

FIXTURE = Path(__file__).parent / "data" / "osm" / "bad_hersfeld_bridge.osm.gz"


@pytest.fixture
def imported(imported_district: Path) -> Path:
    return imported_district


def test_import_writes_a_complete_folder(imported: Path) -> None:
    for name in ("district.net.xml", "netconvert.netccfg", "netconvert.log", "hazard.csv",
                 "hazard.toml", "preview.png", "import.json", "ATTRIBUTION.txt"):
        assert (imported / name).exists(), name
    meta = json.loads((imported / "import.json").read_text())
    assert meta["attribution"] == "© OpenStreetMap contributors"
    assert meta["uncertain_roads"] > 12 and meta["one_way_roads"] > 0  # (no cap: see below)
    assert meta["max_uncertain"] is None
    cfg = (imported / "netconvert.netccfg").read_text()
    for opt in ("geometry.remove", "roundabouts.guess", "ramps.guess", "junctions.join",
                "tls.guess-signals", "keep-edges.by-vclass", "remove-edges.isolated",
                "keep-edges.components"):
        assert opt in cfg, opt
    assert "OpenStreetMap" in (imported / "ATTRIBUTION.txt").read_text()


def test_hazard_csv_matches_the_network(imported: Path) -> None:
    assert b"\r" not in (imported / "hazard.csv").read_bytes()  # \n line ends
    rows = list(csv.DictReader((imported / "hazard.csv").open()))
    assert list(rows[0]) == ["edge", "name", "reason", "p", "uncertain", "hazard"]
    chosen = {r["edge"]: float(r["p"]) for r in rows if r["uncertain"] == "1"}
    ng = read_net(imported / "district.net.xml")
    assert ng.hazard == "net"
    on_net = {road.fwd: road.p for road in ng.roads if road.p > 0}
    on_net |= {road.rev: road.p for road in ng.roads if road.p > 0}
    for edge, p in chosen.items():
        assert on_net[edge] == pytest.approx(p, abs=1e-4)
    assert len([road for road in ng.roads if road.p > 0]) == len(chosen)
    # the bridge over the Geis next to the water is the most hazardous road
    top = max(rows, key=lambda r: float(r["p"]))
    assert "bridge" in top["reason"] and "water" in top["reason"] and top["uncertain"] == "1"
    # no cap: every road with p >= min_p (0.1) is uncertain, one-way roads too, and no other road
    for r in rows:
        assert (r["uncertain"] == "1") == (float(r["p"]) >= 0.1), r
    assert any(e.oneway for e in ng.scenario.edges if e.p > 0)
    # a divided road's two carriageways share one hazard id, in hazard.csv and on the network
    shared = {r["edge"]: r["hazard"] for r in rows if r["hazard"]}
    assert all(list(shared.values()).count(h) == 2 for h in shared.values())
    assert {road.fwd: road.hazard for road in ng.roads if road.hazard} == shared
    assert ng.graph.n_groups == ng.graph.n_pbps - len(shared) // 2


def test_hazard_toml_and_max_uncertain(tmp_path: Path) -> None:
    toml = tmp_path / "h.toml"
    toml.write_text("[features]\nbridge = 0.9\n[water]\ndistance_m = 0\n")
    meta = import_osm(FIXTURE, tmp_path / "d", toml, max_uncertain=3)
    assert meta["uncertain_roads"] == 3
    rows = list(csv.DictReader((tmp_path / "d" / "hazard.csv").open()))
    top = max(float(r["p"]) for r in rows)
    assert top == pytest.approx(1 - (1 - 0.12) * (1 - 0.9), abs=1e-3)  # residential bridge
    assert "bridge = 0.9" in (tmp_path / "d" / "hazard.toml").read_text()


def test_pbf_input(tmp_path: Path) -> None:
    pbf = tmp_path / "fixture.osm.pbf"
    with osmium.SimpleWriter(str(pbf)) as w:
        for obj in osmium.FileProcessor(str(FIXTURE)):
            w.add(obj)
    meta = import_osm(pbf, tmp_path / "p")
    ref = import_osm(FIXTURE, tmp_path / "x")
    assert meta["format"] == "pbf" and meta["junctions"] == ref["junctions"]
    assert not (tmp_path / "p" / "source.osm.gz").exists()


def _bad(tmp_path: Path, kind: str) -> Path:
    if kind == "missing":
        return tmp_path / "nothing.osm"
    path = tmp_path / f"{kind}.osm"
    if kind == "not-osm":
        path.write_text("just some text\n")
    elif kind == "other-xml":
        path.write_text("<?xml version='1.0'?><routes/>")
    elif kind == "no-roads":
        path.write_text("<?xml version='1.0'?><osm version='0.6'>"
                        "<node id='1' lat='50.86' lon='9.72' version='1'/>"
                        "<node id='2' lat='50.861' lon='9.72' version='1'/>"
                        "<way id='3' version='1'><nd ref='1'/><nd ref='2'/>"
                        "<tag k='building' v='yes'/></way></osm>")
    elif kind == "broken-pbf":
        path = tmp_path / "broken.osm.pbf"
        full = tmp_path / "full.osm.pbf"
        with osmium.SimpleWriter(str(full)) as w:
            for obj in osmium.FileProcessor(str(FIXTURE)):
                w.add(obj)
        path.write_bytes(full.read_bytes()[:5000])
    elif kind == "broken-gz":
        path = tmp_path / "broken.osm.gz"
        path.write_bytes(gzip.compress(FIXTURE.read_bytes())[:10] + b"garbage")
    return path


@pytest.mark.parametrize("kind, message", [
    ("missing", "not found"), ("not-osm", "not an OSM extract"),
    ("other-xml", "not OpenStreetMap"), ("no-roads", "no drivable roads"),
    ("broken-pbf", "broken OSM pbf"), ("broken-gz", "broken"),
])
def test_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str,
                   message: str) -> None:
    out = tmp_path / "district"
    out.mkdir()
    (out / "keep.txt").write_text("an earlier complete import")
    assert main(["import-osm", str(_bad(tmp_path, kind)), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
    assert (out / "keep.txt").exists()  # the earlier folder is untouched ...
    assert [p.name for p in tmp_path.iterdir() if "partial" in p.name] == []  # ... no leftovers


def test_cosim_run_on_the_imported_district(imported: Path, tmp_path: Path) -> None:
    rc = main(["run", "--net", str(imported / "district.net.xml"), "--planner", "sap-liap",
               "--ugvs", "2", "--uavs", "1", "--rollouts", "100", "--seed", "1", "--quiet",
               "--out", str(tmp_path / "run")])
    assert rc == 0
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["reached"] and summary["teleports"] == 0 and summary["ugvs"] == 2
    # the PBP ids the mission reports are the ids of hazard.csv's uncertain roads
    uncertain = {r["edge"] for r in csv.DictReader((imported / "hazard.csv").open())
                 if r["uncertain"] == "1"}
    seen = {r["pbp"] for r in csv.DictReader((tmp_path / "run" / "events.csv").open()) if r["pbp"]}
    assert seen and seen <= uncertain, seen - uncertain
    ng = read_net(imported / "district.net.xml")
    assert {ng.roads[int(r)].fwd for r in ng.graph.road_of_pbp} == uncertain


def test_planning_graph_is_small_and_faithful(imported: Path) -> None:
    """Degree-2 junctions are merged away; every passenger edge lies on exactly one road."""
    ng = read_net(imported / "district.net.xml")
    assert ng.merged_junctions > 0
    on_roads = [e for r in ng.roads for e in r.fwd_edges + r.rev_edges]
    assert len(on_roads) == len(set(on_roads))
    assert set(on_roads) <= set(ng.successors)
    for i, (road, edge) in enumerate(zip(ng.roads, ng.scenario.edges, strict=True)):
        assert edge.oneway == road.oneway
        assert edge.length == pytest.approx(road.len_fwd)
        for forward, chain in ((True, road.fwd_edges), (False, road.rev_edges)):
            for j, e in enumerate(chain):
                slot = ng.edge_road[e]
                assert (slot.road, slot.forward, slot.index) == (i, forward, j)
                if j:  # consecutive edges of a road meet at a merged junction
                    merged_at = ng.edge_to[chain[j - 1]]
                    assert merged_at not in ng.scenario.node_ids
        if road.p > 0:
            assert len(road.fwd_edges) == 1  # (one-way roads may carry a PBP)
    # no two certain roads join the same pair of junctions
    pairs = [frozenset((e.u, e.v)) for e in ng.scenario.edges if e.p == 0]
    assert len(pairs) == len(set(pairs))


def test_coastlines_riverbanks_and_water_areas_are_water(tmp_path: Path) -> None:
    """A coastline, a riverbank, a lake tagged ``water=*`` and a river are water; a road is not."""
    nodes = "".join(f'<node id="{i}" lat="{50.0 + i * 1e-4:.6f}" lon="9.7" version="1"/>'
                    for i in range(1, 9))
    ways = [("highway", "residential"), ("natural", "coastline"), ("waterway", "riverbank"),
            ("water", "lake"), ("waterway", "river")]
    body = "".join(f'<way id="{10 + j}" version="1"><nd ref="{j + 1}"/><nd ref="{j + 2}"/>'
                   f'<tag k="{k}" v="{v}"/></way>' for j, (k, v) in enumerate(ways))
    osm = tmp_path / "w.osm"
    osm.write_text(f'<?xml version="1.0"?><osm version="0.6">{nodes}{body}</osm>')
    summary = read_osm(osm, "xml")
    assert len(summary.water) == 4 and summary.drivable_ways == 1
    assert is_water({"natural": "coastline"}) and is_water({"water": "pond"})
    assert not is_water({"natural": "wood"}) and not is_water({"highway": "primary"})
    assert not is_water({"water": "no"})


def test_an_import_with_no_uncertain_road_stays_certain(tmp_path: Path) -> None:
    """``--max-uncertain 0``: the network says every road is certain; it does not fall back to the
    default hazard of networks without pbp.p."""
    meta = import_osm(FIXTURE, tmp_path / "d", max_uncertain=0)
    ng = read_net(tmp_path / "d" / "district.net.xml")
    assert meta["uncertain_roads"] == 0 and ng.graph.n_pbps == 0 and ng.hazard == "net"


def test_run_hazard_rederives_the_uncertain_roads(imported: Path, tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """``cosim run --hazard`` applies the tables to the network's OSM tags (no water in a net)."""
    toml = tmp_path / "bridges.toml"
    toml.write_text("[road_class]\ndefault = 0.0\nresidential = 0.0\ntertiary = 0.0\n"
                    "secondary = 0.0\nprimary = 0.0\nunclassified = 0.0\nservice = 0.0\n"
                    "[features]\nbridge = 0.9\n")
    net = imported / "district.net.xml"
    before = net.read_bytes()
    rc = main(["run", "--net", str(net), "--planner", "ctp", "--ugvs", "1", "--uavs", "0",
               "--rollouts", "50", "--hazard", str(toml), "--out", str(tmp_path / "run"),
               "--quiet"])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert net.read_bytes() == before  # the user's network is never changed
    cfg = json.loads((tmp_path / "run" / "config.json").read_text())
    assert cfg["hazard_tables"] == str(toml.resolve()) and cfg["hazard"] == "net"
    # only the bridges are uncertain now (p = 0.9 and what is left of their road class), in the
    # run folder's copy of the net
    ng = read_net(tmp_path / "run" / "district.net.xml")
    assert cfg["uncertain_roads"] == ng.graph.n_pbps > 0
    assert all(0.9 <= r.p < 0.91 for r in ng.roads if r.p > 0)
    assert "hazard tables bridges.toml on the network's OSM tags" in err
    # a gzipped network too (it was read as plain XML: a traceback, exit 1), and a cut one is
    # refused in one line
    packed = tmp_path / "district.net.xml.gz"
    packed.write_bytes(gzip.compress(before))
    rc = main(["run", "--net", str(packed), "--planner", "ctp", "--ugvs", "1", "--uavs", "0",
               "--rollouts", "50", "--hazard", str(toml), "--out", str(tmp_path / "gz"),
               "--quiet"])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert json.loads((tmp_path / "gz" / "config.json").read_text())["uncertain_roads"] == \
        cfg["uncertain_roads"]
    packed.write_bytes(gzip.compress(before)[:5000])
    rc = main(["run", "--net", str(packed), "--planner", "ctp", "--ugvs", "1", "--uavs", "0",
               "--hazard", str(toml), "--out", str(tmp_path / "cut"), "--quiet"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "gzip" in lines[0], lines
    assert not (tmp_path / "cut").exists()
    # a network that was not converted from OSM has no tags to read
    rc = main(["run", "--env", "bridges", "--hazard", str(toml), "--out", str(tmp_path / "r2")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "no OSM road classes" in lines[0], lines
