from __future__ import annotations

import json
from pathlib import Path

import pytest

from osm_import.importer import import_osm
from sap.graph import build_graph
from sap.scenario import load_scenario, scenario_from_dict

DATA = Path(__file__).parent / "data"
OSM_FIXTURE = DATA / "osm" / "bad_hersfeld_bridge.osm.gz"


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def reference_values() -> dict[str, dict[str, float]]:
    return json.loads((DATA / "values.json").read_text())


def two_routes(p: float = 0.5, detour: float = 30.0):
    """s-g direct (10 m, blocking probability p) beside a certain detour s-m-g of ``detour`` m."""
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 10, "y": 0},
                  {"id": "m", "x": 5, "y": -10}],
        "edges": [{"u": "s", "v": "g", "p": p},
                  {"u": "s", "v": "m", "length": detour / 2},
                  {"u": "m", "v": "g", "length": detour / 2}],
        "ugvs": [{"start": "s", "goal": "g"}],
        "uavs": [{"start": "s"}],
    })
    return scn, build_graph(scn)


def load(name: str):
    scn = load_scenario(DATA / name)
    return scn, build_graph(scn)


@pytest.fixture(scope="session")
def imported_district(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``OSM_FIXTURE`` imported once for the whole session (tests only read it, or copy it)."""
    out = tmp_path_factory.mktemp("imported") / "district"
    import_osm(OSM_FIXTURE, out)
    return out
