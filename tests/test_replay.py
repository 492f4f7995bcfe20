"""The run folder's SUMO replay and its OpenStreetMap attribution (issue 15, item 6)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest

import sapcosim.cosim.runner as runner
from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.sumo_net import bundled_net, read_net
from sapcosim.networks.sumo_tools import sumo_binary
from sapcosim.osm_import.importer import import_osm
from sapcosim.sap.folders import MARKER
from sapcosim.sap.speeds import Speeds

OSM = "OpenStreetMap"
# SUMO reads an fcd replay file 2 x --route-steps (default 200 s) ahead; a mission that lasts
# longer makes the replay read it again while the UGV drives, which crashed on OSM nets.
DEFAULT_READ_AHEAD_S = 400.0


def _run(net: Path, out: Path, ugv_speed: float = 10.0) -> tuple[Any, list[str]]:
    """A short one-UGV mission written to ``out``; returns (result, trajectory_png attributions)."""
    seen: list[str] = []
    plot = runner.trajectory_png

    def spy(*args: Any, **kwargs: Any) -> None:
        seen.append(kwargs.get("attribution", ""))
        seen.append(f"water lines: {len(kwargs.get('water') or [])}")
        plot(*args, **kwargs)

    # (SAP-DAP's top-1 drone target: the mission these tests were sized on)
    spec = MissionSpec(str(net), planner="sap-dap", ugvs=1, uavs=1, seed=0, rollouts=50,
                       cosim=CosimConfig(speeds=Speeds(ugv_mps=ugv_speed)), uav_widening=0.0)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(runner, "trajectory_png", spy)
        res, _ = run_mission(spec, out)
    return res, seen


@pytest.fixture(scope="module")
def osm_run(imported_district: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A mission on the imported OSM fixture, slow enough to outlast SUMO's read-ahead."""
    out = tmp_path_factory.mktemp("osm_run") / "run"
    res, seen = _run(imported_district / "district.net.xml", out, ugv_speed=3.0)
    return {"out": out, "res": res, "attribution": seen}


def _replay(folder: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sumo_binary("sumo"), "-c", "replay.sumocfg", "--no-step-log",
                           "--no-warnings", "--duration-log.statistics"],
                          cwd=folder, capture_output=True, text=True, timeout=120)


def test_replay_of_an_osm_mission_runs_to_the_end(osm_run: dict[str, Any]) -> None:
    res = osm_run["res"]
    assert res.reached
    assert res.mission_time_s > DEFAULT_READ_AHEAD_S  # (else the test would not exercise the bug)
    proc = _replay(osm_run["out"])
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-2000:])
    ended = re.search(r"Simulation ended at time: (\d+(?:\.\d+)?)", proc.stdout)
    assert ended, proc.stdout[-2000:]
    assert float(ended.group(1)) >= res.mission_time_s
    inserted = re.search(r"Inserted: (\d+)", proc.stdout)
    assert inserted and int(inserted.group(1)) == 1, proc.stdout[-2000:]


def test_replay_on_a_shared_district(tmp_path: Path) -> None:
    """The reported case: Helsinki, 2 UGVs + 1 UAV, seed 0 (skipped without ../shared/data)."""
    src = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "osm" / \
        "helsinki_centre.osm.gz"
    if not src.is_file():
        pytest.skip(f"{src} is not here")
    import_osm(src, tmp_path / "district")
    # at 5 m/s the mission lasts well past the replay's 400 s read-ahead (where SUMO crashed)
    spec = MissionSpec(str(tmp_path / "district" / "district.net.xml"), planner="sap-dap", ugvs=2,
                       uavs=1, seed=0, rollouts=200,
                       cosim=CosimConfig(speeds=Speeds(ugv_mps=5.0)), uav_widening=0.0)
    res, _ = run_mission(spec, tmp_path / "run")
    assert res.mission_time_s > DEFAULT_READ_AHEAD_S
    proc = _replay(tmp_path / "run")
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-2000:])
    ended = re.search(r"Simulation ended at time: (\d+(?:\.\d+)?)", proc.stdout)
    assert ended and float(ended.group(1)) >= res.mission_time_s
    text = (tmp_path / "run" / "ATTRIBUTION.txt").read_text(encoding="utf-8")
    assert OSM in text and "Source: helsinki_centre.osm.gz" in text


def test_osm_run_keeps_the_attribution(osm_run: dict[str, Any]) -> None:
    out = osm_run["out"]
    # trajectory.png: the attribution, and the water the import saved (the Geis)
    assert osm_run["attribution"][0] == "© OpenStreetMap contributors"
    assert osm_run["attribution"][1] != "water lines: 0"
    text = (out / "ATTRIBUTION.txt").read_text(encoding="utf-8")
    assert "© OpenStreetMap contributors" in text and "ODbL" in text
    assert "Source: bad_hersfeld_bridge.osm.gz" in text
    marker = json.loads((out / MARKER).read_text())
    assert marker["state"] == "complete" and "ATTRIBUTION.txt" in marker["files"]


def test_bundled_net_gets_no_attribution(tmp_path: Path) -> None:
    out = tmp_path / "run"
    _, seen = _run(bundled_net("bridges"), out)
    assert seen == ["", "water lines: 0"]
    assert not (out / "ATTRIBUTION.txt").exists()
    assert "ATTRIBUTION.txt" not in json.loads((out / MARKER).read_text())["files"]
    assert (out / "summary.json").is_file()


def test_osm_origin_without_or_with_a_broken_import_json(imported_district: Path,
                                                         tmp_path: Path) -> None:
    net = imported_district / "district.net.xml"
    assert runner.osm_origin(net) == "bad_hersfeld_bridge.osm.gz"  # import.json beside it
    alone = tmp_path / "alone"
    alone.mkdir()
    shutil.copyfile(net, alone / "district.net.xml")
    assert runner.osm_origin(alone / "district.net.xml") == ""  # netconvert's OSM road types
    (alone / "import.json").write_text("{not json")
    assert runner.osm_origin(alone / "district.net.xml") == ""
    (alone / "import.json").write_text("[1, 2]")
    assert runner.osm_origin(alone / "district.net.xml") == ""
    assert runner._attribution(alone / "district.net.xml") == "© OpenStreetMap contributors"
    assert runner.osm_origin(tmp_path / "missing.net.xml") is None
    assert runner.osm_origin(bundled_net("bridges")) is None
    assert runner._attribution(bundled_net("bridges")) == ""


def test_a_rerun_from_a_run_folder_keeps_the_source(osm_run: dict[str, Any]) -> None:
    """A run folder holds the net and ATTRIBUTION.txt: a run on that net names the source too."""
    assert runner.osm_origin(osm_run["out"] / "district.net.xml") == "bad_hersfeld_bridge.osm.gz"


def test_split_legs_starts_a_replay_vehicle_after_each_unconnected_move(tmp_path: Path) -> None:
    fcd = tmp_path / "fcd.xml"
    steps = [("a_0", "b_0"), ("a_0", ":j_0_0"), ("b_0", "c_0"), ("-b_0", "c_0"),
             (":k_1_0", "c_0"), ("d_0", "c_0"), ("-a_0", "c_0")]
    body = "".join(f'<timestep time="{t}"><vehicle id="ugv0" lane="{l0}"/>'
                   f'<vehicle id="ugv1" lane="{l1}"/></timestep>' for t, (l0, l1) in enumerate(steps))
    fcd.write_text(f'<fcd-export>{body}</fcd-export>')
    # a -> b -> d are connections, b -> -b (a turn-back) and d -> -a are not
    succ = {"a": ["b"], "b": ["d", "c"], "d": ["-a", "x"], "-b": ["-a"]}
    legs = runner.split_legs(fcd, tmp_path / "replay.xml", succ)
    assert legs == {"ugv0": 3, "ugv1": 1}  # ugv1: b -> (internal) -> c, connected
    ids = [[v.get("id") for v in ts] for ts in ET.parse(tmp_path / "replay.xml").getroot()]
    assert [i[0] for i in ids] == ["ugv0", "ugv0", "ugv0", "ugv0.1", "ugv0.1", "ugv0.2",
                                   "ugv0.2"]
    assert {i[1] for i in ids} == {"ugv1"}


def test_replay_with_turn_backs_on_a_net_without_turnarounds(tmp_path: Path) -> None:
    """The shared Bologna network (gzipped, as published): CTP, 2 UGVs, seed 0 turns back five
    times where SUMO has no U-turn; the replay must still run to the end (skipped without
    ../shared/data)."""
    net = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "nets" / \
        "bologna_joined.net.xml.gz"
    if not net.is_file():
        pytest.skip(f"{net} is not here")
    spec = MissionSpec(str(net), planner="ctp", ugvs=2, uavs=0, seed=0)
    res, _ = run_mission(spec, tmp_path / "run")
    events = (tmp_path / "run" / "events.csv").read_text()
    turns = events.count(",turn_back,")
    assert res.reached and turns > 0
    proc = _replay(tmp_path / "run")
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-2000:])
    ended = re.search(r"Simulation ended at time: (\d+(?:\.\d+)?)", proc.stdout)
    assert ended and float(ended.group(1)) >= res.mission_time_s
    inserted = re.search(r"Inserted: (\d+)", proc.stdout)
    legs = runner.split_legs(tmp_path / "run" / "fcd.xml", tmp_path / "again.xml",
                             read_net(net).successors)
    assert inserted and int(inserted.group(1)) == sum(legs.values()) > 2


def test_every_ugv_is_in_the_fcd_of_a_later_mission_of_the_process(tmp_path: Path) -> None:
    """libsumo keeps a session's ``--device.fcd.explicit`` list for the process's later sessions:
    a two-UGV mission after a one-UGV one wrote only ugv0 to ``fcd.xml`` (and its replay and page
    lost ugv1).  The UGVs now carry the FCD device by their vehicle type."""
    from sapcosim.cosim.fcd import read_fcd

    net = str(bundled_net("bridges"))
    for ugvs in (1, 2):
        spec = MissionSpec(net, planner="ctp", ugvs=ugvs, uavs=0, seed=0, rollouts=20)
        res, _ = run_mission(spec, tmp_path / f"run{ugvs}")
        assert res.reached
        tracks = read_fcd(tmp_path / f"run{ugvs}" / "fcd.xml")
        assert sorted(tracks) == [f"ugv{i}" for i in range(ugvs)]
