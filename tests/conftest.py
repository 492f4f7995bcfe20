from __future__ import annotations

import json
from pathlib import Path

import pytest

from sapcosim.osm_import.importer import import_osm
from tests.helpers import DATA

OSM_FIXTURE = DATA / "osm" / "bad_hersfeld_bridge.osm.gz"


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def reference_values() -> dict[str, dict[str, float]]:
    return json.loads((DATA / "values.json").read_text())


@pytest.fixture(scope="session")
def imported_district(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``OSM_FIXTURE`` imported once for the whole session (tests only read it, or copy it)."""
    out = tmp_path_factory.mktemp("imported") / "district"
    import_osm(OSM_FIXTURE, out)
    return out
