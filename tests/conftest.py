from __future__ import annotations

import json
from pathlib import Path
from typing import Any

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


@pytest.fixture(scope="session")
def replay_folder(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """:func:`tests.page_runs.replay_run`'s run folder, run once for the session (the page tests
    of ``test_pages.py`` and ``test_browser.py`` only read it): ``out``, ``res``, ``summary``."""
    from tests.page_runs import replay_run

    out = tmp_path_factory.mktemp("replay") / "run"
    res, summary = replay_run(out)
    return {"out": out, "res": res, "summary": summary}


@pytest.fixture(scope="session")
def osm_replay_folder(imported_district: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """:func:`tests.page_runs.osm_run`'s run folder on ``imported_district``, run once."""
    from tests.page_runs import osm_run

    out = tmp_path_factory.mktemp("osm-replay") / "run"
    osm_run(imported_district / "district.net.xml", out)
    return out


@pytest.fixture(scope="session")
def kept_batch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """:data:`tests.page_runs.SUMO_GRID` with ``keep_runs = true``, run and reported once."""
    from tests.page_runs import sumo_batch

    return sumo_batch(tmp_path_factory.mktemp("kept"), keep=True)
