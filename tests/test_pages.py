"""The browser pages without a browser: simplified geometry, the replay page's data against the
run folder's own files (FCD, events, summary), the batch's index page, kept SUMO runs.

What the pages do in a browser is tested in ``test_browser.py``.
"""

from __future__ import annotations

import base64
import csv
import gzip
import json
import math
import re
from html import escape as html_escape
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

import sapcosim.cosim.runner as runner
from sapcosim.cosim.batch_config import expand, load_config
from sapcosim.cosim.cli import main
from sapcosim.cosim.fcd import read_fcd
from sapcosim.cosim.index_page import index_html, summary_table, write_index_page
from sapcosim.cosim.mission import MissionResult
from sapcosim.cosim.mission.loop import Mission
from sapcosim.cosim.mission.records import MissionError
from sapcosim.cosim.page_geometry import hold_gaps, simplify_line, simplify_track, svg_path
from sapcosim.cosim.replay_page import STATUS_COLORS, UGV_COLORS, _clip, write_replay_page
from sapcosim.cosim.report import build_report
from sapcosim.cosim.results import read_results
from sapcosim.networks.sumo_net import bundled_net, read_net
from sapcosim.networks.sumo_tools import NetworkError
from tests.page_runs import (
    AT_THE_UGV,
    INJECTION,
    STEP_S,
    SUMO_GRID,
    edge_pages,
    no_pbp_net,
    page_data,
    robot,
    sumo_batch,
    value_at,
)

#: the page shows every recorded position within this (m): simplification 0.05 m, rounding 0.1 m
POSITION_TOL_M = 0.15


@pytest.fixture(scope="module")
def run(replay_folder: dict[str, Any]) -> dict[str, Any]:
    out = replay_folder["out"]
    html = (out / "replay.html").read_text(encoding="utf-8")
    with (out / "events.csv").open() as fh:
        events = list(csv.DictReader(fh))
    return {**replay_folder, "html": html, "data": page_data(html), "events": events}


@pytest.fixture(scope="module")
def edges(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[Path, MissionResult]]:
    return edge_pages(tmp_path_factory.mktemp("edges"))


# ---------------------------------------------------------------------- geometry


def _distance_to_polyline(p: np.ndarray, line: np.ndarray) -> float:
    a, b = line[:-1], line[1:]
    d = b - a
    length2 = (d * d).sum(axis=1)
    u = np.clip(((p - a) * d).sum(axis=1) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    return float(np.hypot(*(a + u[:, None] * d - p).T).min())


def test_simplify_line_keeps_every_point_within_the_tolerance() -> None:
    rng = np.random.default_rng(0)
    s = np.linspace(0.0, 400.0, 400)  # a curved road with 0.1 m of noise
    line = np.column_stack([s, 20.0 * np.sin(s / 30.0)]) + rng.normal(0.0, 0.1, size=(400, 2))
    kept = simplify_line(line, 0.5)
    assert 2 < len(kept) < len(line) / 2
    assert (kept[0] == line[0]).all() and (kept[-1] == line[-1]).all()
    assert max(_distance_to_polyline(p, kept) for p in line) <= 0.5 + 1e-9
    straight = np.column_stack([np.linspace(0, 100, 50), np.linspace(0, 30, 50)])
    assert len(simplify_line(straight, 0.01)) == 2  # collinear points go


def test_simplify_track_holds_every_recorded_time_to_the_tolerance() -> None:
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 200.0, 0.25)
    speed = np.repeat(rng.uniform(0.0, 10.0, size=len(t) // 40), 40)  # speed changes, stops
    heading = np.repeat(rng.uniform(-math.pi, math.pi, size=len(t) // 40), 40)
    x = np.cumsum(speed * np.cos(heading) * 0.25)
    y = np.cumsum(speed * np.sin(heading) * 0.25)
    track = np.column_stack([t, x, y])
    kept = simplify_track(track, 0.05)
    assert len(kept) < len(track) / 5
    ts = kept[:, 0].tolist()
    for ti, xi, yi in track:
        px = value_at(ts, kept[:, 1].tolist(), ti)
        py = value_at(ts, kept[:, 2].tolist(), ti)
        assert math.hypot(px - xi, py - yi) <= 0.05 + 1e-9
    # a robot standing still for a while, then driving: the stop keeps its two ends
    still = [(0.0, 5.0, 5.0), (1.0, 5.0, 5.0), (2.0, 5.0, 5.0), (3.0, 8.0, 5.0)]
    assert simplify_track(still, 0.01).tolist() == [[0.0, 5.0, 5.0], [2.0, 5.0, 5.0],
                                                    [3.0, 8.0, 5.0]]


def test_hold_gaps_holds_the_value_until_the_step_before_the_next_point() -> None:
    held = hold_gaps([(0.0, 1.0), (0.25, 2.0), (10.0, 7.0)], 0.25)
    assert held == [(0.0, 1.0), (0.25, 2.0), (9.75, 2.0), (10.0, 7.0)]
    assert value_at([p[0] for p in held], [p[1] for p in held], 5.0) == 2.0


def test_svg_path_is_relative_whole_decimetres() -> None:
    lines = [np.array([[1.04, 2.0], [3.0, 2.0], [3.0, 2.01], [3.0, -4.56]]),
             np.array([[7.0, 7.0]])]  # (a single point draws nothing)
    d = svg_path(lines)
    assert d == "M10 20l20 0 0 -66"
    m = re.fullmatch(r"M(-?\d+) (-?\d+)l(.*)", d)
    assert m is not None
    steps = np.array(m.group(3).split(), dtype=int).reshape(-1, 2)
    ends = np.array([int(m.group(1)), int(m.group(2))]) + np.cumsum(steps, axis=0)
    assert ends[-1].tolist() == [30, -46]  # (3.0, -4.56) in decimetres, rounded


def test_read_fcd_reads_each_vehicle_and_refuses_a_malformed_file(tmp_path: Path) -> None:
    fcd = tmp_path / "fcd.xml"
    fcd.write_text('<fcd-export><timestep time="0.00"><vehicle id="a" x="1.5" y="2"/></timestep>'
                   '<timestep time="0.25"><vehicle id="a" x="2.5" y="2"/>'
                   '<vehicle id="b" x="9" y="-1"/></timestep></fcd-export>')
    assert read_fcd(fcd) == {"a": [(0.0, 1.5, 2.0), (0.25, 2.5, 2.0)], "b": [(0.25, 9.0, -1.0)]}
    fcd.write_text('<fcd-export><timestep time="0.00"><vehicle id="a" x="1.5"')
    with pytest.raises(NetworkError, match=r"fcd\.xml: not readable as SUMO FCD"):
        read_fcd(fcd)


# ---------------------------------------------------------------------- replay.html


def test_every_run_folder_gets_a_self_contained_replay_page(run: dict[str, Any]) -> None:
    out, html = run["out"], run["html"]
    marker = json.loads((out / ".cosim-folder.json").read_text())
    assert "replay.html" in marker["files"]
    # no server, no network: nothing is loaded from anywhere (the only URL is SVG's namespace)
    assert set(re.findall(r"https?://[^\s\"']+", html)) == {"http://www.w3.org/2000/svg"}
    for attr in re.findall(r'(?:src|href)="([^"]*)"', html):
        assert attr.startswith("data:"), attr
    assert "<script src" not in html and "@import" not in html and "url(" not in html
    data = run["data"]
    assert data["summary"] == run["summary"]
    assert [r["id"] for r in data["robots"]] == ["ugv0", "ugv1", "uav0"]
    assert len(html.encode()) < 60_000  # the bundled city with two UGVs and a UAV


def test_ugvs_follow_the_fcd_one_step_later_on_the_mission_clock(run: dict[str, Any]) -> None:
    """SUMO stamps a step's FCD with the time the step began: the position under ``<timestep
    time=T>`` is the one the mission read at T + step (its own track says so), and the page
    shows it there."""
    fcd = read_fcd(run["out"] / "fcd.xml")
    assert sorted(fcd) == ["ugv0", "ugv1"]
    step = run["data"]["step_s"]
    assert step == STEP_S
    for i, (vid, points) in enumerate(sorted(fcd.items())):
        r = robot(run["data"], vid)
        assert len(r["t"]) < len(points)  # simplified (speeding up and braking keep most)
        for t, x, y in points:
            px, py = value_at(r["t"], r["x"], t + step), value_at(r["t"], r["y"], t + step)
            assert math.hypot(px - x, py - y) <= POSITION_TOL_M, (vid, t, (px, py), (x, y))
        own = run["res"].ugv_tracks[i]  # (what the mission read after each step)
        assert len(own) > 20
        far = 0
        for t, x, y in own:
            px, py = value_at(r["t"], r["x"], t), value_at(r["t"], r["y"], t)
            assert math.hypot(px - x, py - y) <= POSITION_TOL_M, (vid, t, (px, py), (x, y))
            unshifted = [(fx, fy) for ft, fx, fy in points if abs(ft - t) < 1e-6]
            far += bool(unshifted) and math.hypot(unshifted[0][0] - x, unshifted[0][1] - y) > 1.0
        assert far > len(own) / 4  # (the FCD at the same time stamp is a step ahead: metres off)


def test_each_ugv_event_is_where_the_page_shows_the_ugv(run: dict[str, Any]) -> None:
    checked = set()
    for e in run["events"]:
        if not e["robot"].startswith("ugv") or e["event"] not in AT_THE_UGV:
            continue
        r = robot(run["data"], e["robot"])
        t = float(e["time_s"])
        px, py = value_at(r["t"], r["x"], t), value_at(r["t"], r["y"], t)
        assert math.hypot(px - float(e["x"]), py - float(e["y"])) <= POSITION_TOL_M, e
        checked.add(e["event"])
    assert checked == {"observe", "turn_back"}


def test_the_uav_follows_its_flight_and_pbps_turn_at_their_observation(
        run: dict[str, Any]) -> None:
    flight = run["res"].uav_tracks[0]
    r = robot(run["data"], "uav0")
    for t, x, y in flight:
        assert math.hypot(value_at(r["t"], r["x"], t) - x,
                          value_at(r["t"], r["y"], t) - y) <= POSITION_TOL_M
    with (run["out"] / "events.csv").open() as fh:
        events = list(csv.DictReader(fh))
    seen: dict[str, tuple[float, str]] = {}
    for e in events:
        if e["event"] == "observe":
            seen.setdefault(e["pbp"], (float(e["time_s"]), e["status"]))
    assert {s for _, s in seen.values()} == {"open", "blocked"}
    assert any(e["robot"].startswith("ugv") and e["event"] == "observe" for e in events)
    pbps = {p["id"]: p for p in run["data"]["pbps"]}
    assert len(pbps) == run["summary"]["uncertain_roads"]
    for pid, p in pbps.items():
        if pid in seen:
            assert (p["t"], p["status"]) == seen[pid]
        else:
            assert (p["t"], p["status"]) == (None, "unknown")
        assert 0.0 < p["p"] <= 1.0 and re.fullmatch(r"#[0-9a-f]{6}", p["color"])
    assert [(e["t"], e["robot"], e["event"]) for e in run["data"]["events"]] == [
        (float(e["time_s"]), e["robot"], e["event"]) for e in events]


def test_running_cost_grows_to_the_summary_cost(run: dict[str, Any]) -> None:
    res, summary = run["res"], run["summary"]
    assert len(res.cost_tracks) == 2
    for i, track in enumerate(res.cost_tracks):
        times = [t for t, _ in track]
        assert times == sorted(times) and track[0] == (0.0, 0.0)
        assert track[-1][1] == pytest.approx(summary["cost_per_ugv"][i], abs=1e-3)
        r = robot(run["data"], f"ugv{i}")
        assert r["final_cost"] == pytest.approx(summary["cost_per_ugv"][i], abs=0.05)
        for t, c in track:
            assert value_at(r["cost_t"], r["cost"], t) == pytest.approx(c, abs=0.1)
        assert value_at(r["cost_t"], r["cost"], 1e9) == pytest.approx(r["final_cost"], abs=0.1)


def test_an_osm_district_page_shows_its_water_and_the_attribution(
        osm_replay_folder: Path) -> None:
    out = osm_replay_folder
    html = (out / "replay.html").read_text(encoding="utf-8")
    assert (out / "ATTRIBUTION.txt").is_file()
    assert "Map data © OpenStreetMap contributors, ODbL" in html
    water = re.search(r'<path id="water" d="([^"]*)"', html)
    assert water and len(water.group(1)) > 100


def test_a_gzipped_osm_network_edited_after_its_import_is_attributed(
        imported_district: Path, tmp_path: Path) -> None:
    """SUMO's published OSM scenarios (the shared Brunswick network) are gzipped, edited by
    netedit (no ``<osm-files>``), their first OSM road type megabytes into the file."""
    text = (imported_district / "district.net.xml").read_text(encoding="utf-8")
    head, body = text.split("\n", 1)  # (a long comment after the XML declaration, no type table)
    text = head + "\n<!-- " + "x" * 300_000 + " -->\n" + body.replace('id="highway.', 'id="road.')
    assert "osm-files" not in text and text.index('highway.') > 300_000
    net = tmp_path / "city.net.xml.gz"
    with gzip.open(net, "wt", encoding="utf-8") as fh:
        fh.write(text)
    assert runner.osm_origin(net) == ""
    assert runner._attribution(net) == "© OpenStreetMap contributors"
    plain = tmp_path / "plain.net.xml.gz"
    with gzip.open(plain, "wt", encoding="utf-8") as fh:
        fh.write(text.replace('type="highway.', 'type="road.'))
    assert runner.osm_origin(plain) is None
    (tmp_path / "broken.net.xml.gz").write_bytes(b"\x1f\x8b not gzip")
    assert runner.osm_origin(tmp_path / "broken.net.xml.gz") is None


def test_a_bundled_network_page_has_no_attribution_and_no_water(run: dict[str, Any]) -> None:
    assert "OpenStreetMap" not in run["html"]
    assert '<path id="water" d=""' in run["html"]


def test_cosim_run_prints_the_page_to_open(tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "cli"
    assert main(["run", "--env", "bridges", "--planner", "ctp", "--ugvs", "1", "--seed", "0",
                 "--rollouts", "30", "--out", str(out), "--quiet"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[-1] == f"replay in a web browser: open {(out / 'replay.html').resolve()}"
    assert (out / "replay.html").is_file()


# ---------------------------------------------------------------------- index.html of a batch

GRID = """
name = "pages"
seeds = 3
planners = ["ctp", "sap-dap", "clairvoyant"]
teams = [[1, 1]]
rollouts = 40
modes = ["graph"]

[[environments]]
family = "random"
"""


def test_a_report_writes_index_html_with_the_tables_and_plots(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "grid.toml"
    cfg.write_text(GRID)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert capsys.readouterr().out.strip().endswith(f"open {(out / 'index.html').resolve()}")
    html = (out / "index.html").read_text(encoding="utf-8")
    assert "<h1>Batch pages</h1>" in html
    with (out / "summary.csv").open() as fh:
        cells = list(csv.DictReader(fh))
    rows = re.findall(r'<tr class="cell" ([^>]*)>(.*?)</tr>', html)
    assert len(rows) == len(cells) == 3
    shares = (out / "shares.md").read_text()
    for attrs, body in rows:
        planner = re.search(r'data-planner="([^"]+)"', attrs)
        assert planner is not None
        cell = next(c for c in cells if c["planner"] == planner.group(1))
        distance = re.search(r'<td class="distance">([^<]*)</td>', body)
        assert distance and distance.group(1) == (f"{float(cell['cost_mean']):.1f} ± "
                                                  f"{float(cell['cost_ci95']):.1f}")
        reduction = re.search(r'<td class="reduction">([^<]*)</td>', body)
        share = re.search(r'<td class="share">([^<]*)</td>', body)
        assert reduction and share
        if cell["planner"] == "ctp":
            assert reduction.group(1) == "" and share.group(1) == ""
        else:
            assert reduction.group(1) == (f"{float(cell['reduction_pct']):.1f} ± "
                                          f"{float(cell['reduction_ci95']):.1f}")
        if cell["planner"] == "sap-dap":  # the same share and interval as shares.md
            assert f"| 1 x 1 | SAP-DAP | {share.group(1)} | 3 |" in shares
    images = re.findall(r'<img alt="([^"]+)" src="data:image/png;base64,([^"]+)"', html)
    assert sorted(n for n, _ in images) == ["decision_time_graph.png", "distance_graph.png",
                                            "reduction_graph.png"]
    for name, b64 in images:
        assert base64.b64decode(b64) == (out / name).read_bytes()
    assert 'href="results.csv"' in html and 'href="shares.md"' in html
    assert "keep_runs = true" in html  # (no kept runs: the page says how to keep them)
    (out / "index.html").unlink()
    build_report(out)  # cosim report writes it again
    assert (out / "index.html").read_text(encoding="utf-8") == html


def test_a_batch_keeps_its_sumo_runs_with_their_replay_pages(kept_batch: Path,
                                                            tmp_path: Path) -> None:
    unkept = sumo_batch(tmp_path, keep=False)
    rows = {}
    for keep, out in ((False, unkept), (True, kept_batch)):
        rows[keep] = {(r["planner"], r["seed"]): (r["cost"], r["decisions"], r["reached"])
                      for r in read_results(out / "results.csv")}
    assert rows[True] == rows[False]  # keeping the run changes nothing of it
    assert not (unkept / "runs").exists()
    out = kept_batch
    kept = sorted(p.name for p in (out / "runs").iterdir())
    assert kept == ["random-ctp-1x0-r40-s0", "random-sap-dap-1x1-r40-s0"]
    html = (out / "index.html").read_text(encoding="utf-8")
    links = re.findall(r'<a class="replay" href="([^"]+)">', html)
    assert links == [f"runs/{k}/replay.html" for k in kept]
    for link in links:
        folder = (out / link).parent
        summary = json.loads((folder / "summary.json").read_text())
        assert (out / link).is_file() and (folder / "fcd.xml").is_file()
        assert f"{summary['cost']:.1f}" == f"{float(rows[True][(summary['planner'], '0')][0]):.1f}"


def test_keep_runs_must_be_true_or_false(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "grid.toml"
    cfg.write_text(SUMO_GRID.format(keep='keep_runs = "yes"'))
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "keep_runs" in err[0]


def test_browser_tests_skip_without_chromium_but_fail_where_it_is_required(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import tests.browser as browser

    monkeypatch.setattr(browser.shutil, "which", lambda name: None)
    assert browser.missing_browser()  # (selenium missing, or no Chromium)
    monkeypatch.delenv(browser.REQUIRE_ENV, raising=False)
    with pytest.raises(pytest.skip.Exception):
        browser.require_browser()
    monkeypatch.setenv(browser.REQUIRE_ENV, "1")
    with pytest.raises(pytest.fail.Exception, match="SAP_REQUIRE_BROWSER=1 but "):
        browser.require_browser()


# ---------------------------------------------------------------------- edge cases


def test_a_failed_mission_ends_its_running_cost_at_its_final_cost(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A UGV that left the network before its goal drives to its lane's end (metres added to its
    cost) and then fails the mission mid-step, before the step's cost record."""
    observe = Mission._observe_ugvs

    def leaves_early(self: Mission, dt: float) -> bool:
        event = observe(self, dt)
        if self.t >= 3.0:
            self.ugvs[0].distance_m += 7.5  # (what _arrived adds before it raises)
            raise MissionError("ugv0 left the network before its goal")
        return event

    monkeypatch.setattr(Mission, "_observe_ugvs", leaves_early)
    out = tmp_path / "failed"
    res, summary = runner.run_mission(runner.MissionSpec(str(bundled_net("bridges")), "ctp", ugvs=1,
                                                         uavs=0, seed=0), out)
    assert summary["error"] == "ugv0 left the network before its goal" and not res.reached
    assert res.cost_tracks[0][-1] == (res.mission_time_s, pytest.approx(res.cost_per_ugv[0]))
    data = page_data((out / "replay.html").read_text(encoding="utf-8"))
    r = robot(data, "ugv0")
    assert value_at(r["cost_t"], r["cost"], data["t_end"]) == pytest.approx(r["final_cost"],
                                                                            abs=0.05)
    assert value_at(r["cost_t"], r["cost"], data["t_end"] - 1.0) < r["final_cost"] - 5.0


def test_a_cost_record_that_ends_short_ends_at_the_final_cost_on_the_page(
        edges: dict[str, tuple[Path, MissionResult]]) -> None:
    page, res = edges["idle"]
    data = page_data(page.read_text(encoding="utf-8"))
    r = robot(data, "ugv0")
    assert res.cost_tracks[0][-1][1] == 5.0 and res.cost_per_ugv[0] == 9.0
    assert value_at(r["cost_t"], r["cost"], 1.0) == pytest.approx(5.0)
    assert value_at(r["cost_t"], r["cost"], data["t_end"]) == pytest.approx(9.0)
    assert value_at(r["cost_t"], r["cost"], data["t_end"] - 1.0) == pytest.approx(5.0)  # (held)


def test_a_page_of_nothing_happening_on_a_network_without_pbps(
        edges: dict[str, tuple[Path, MissionResult]]) -> None:
    page, res = edges["empty"]
    html = page.read_text(encoding="utf-8")
    data = page_data(html)
    assert data["pbps"] == [] and data["events"] == [] and data["unplaced"] == []
    assert [r["id"] for r in data["robots"]] == ["ugv0"]  # (no UAV)
    r = data["robots"][0]
    assert not r["recorded"] and r["t"] == [0.0] and [r["x"][0], r["y"][0]] == r["start"]
    assert r["cost"] == [0.0] and data["t_end"] == res.mission_time_s == 12.5
    error = re.search(r'<tr data-key="error"><th>error</th><td>([^<]*)</td>', html)
    assert error and error.group(1) == "ugv0 left the network before its goal"


def test_text_from_the_run_is_data_on_the_page_never_markup(
        edges: dict[str, tuple[Path, MissionResult]]) -> None:
    html = edges["injected"][0].read_text(encoding="utf-8")
    data = page_data(html)  # (the data element is whole: the text did not end it)
    assert data["title"] == data["summary"]["net"] == data["summary"]["error"] == INJECTION
    assert (data["events"][0]["pbp"], data["events"][0]["status"]) == (INJECTION, INJECTION)
    assert INJECTION not in html and "<img" not in html and "<b>" not in html
    assert html.count("</script>") == 2  # (the data's and the page script's own)
    assert f"<h1>{html_escape(INJECTION)}</h1>" in html


def test_a_uav_that_never_flew_stands_at_its_start_or_is_named(
        edges: dict[str, tuple[Path, MissionResult]]) -> None:
    g = read_net(bundled_net("bridges")).graph
    data = page_data(edges["idle"][0].read_text(encoding="utf-8"))
    assert [r["id"] for r in data["robots"]] == ["ugv0", "ugv1", "uav0", "uav1"]
    flew, idle = robot(data, "uav0"), robot(data, "uav1")
    assert flew["recorded"] and not idle["recorded"]
    assert (flew["t"][0], flew["x"][0], flew["y"][0]) == (0.0, *np.round(g.xy[3], 1))
    assert idle["t"] == [0.0] and [idle["x"][0], idle["y"][0]] == list(np.round(g.xy[2], 1))
    assert not robot(data, "ugv1")["recorded"] and robot(data, "ugv0")["recorded"]
    unplaced = page_data(edges["unplaced"][0].read_text(encoding="utf-8"))
    assert [r["id"] for r in unplaced["robots"]] == ["ugv0", "ugv1", "uav0"]
    assert unplaced["unplaced"] == ["uav1"]


def test_ugvs_are_never_drawn_in_a_pbp_status_colour() -> None:
    def rgb(c: str) -> np.ndarray:
        return np.array([int(c[i:i + 2], 16) for i in (1, 3, 5)])

    for ugv in UGV_COLORS:
        for status in STATUS_COLORS.values():
            assert np.abs(rgb(ugv) - rgb(status)).max() > 60, (ugv, status)


def test_water_crossing_the_margin_without_a_vertex_inside_is_kept() -> None:
    box = (0.0, 0.0, 100.0, 100.0)
    across = np.array([[-50.0, 50.0], [150.0, 50.0]])  # (both ends outside)
    outside = np.array([[-50.0, -50.0], [-10.0, -60.0]])
    # in through the left edge, out through the top, then across the top right corner with no
    # vertex inside ((10, 50) is dropped as collinear; the rest of the line is away from the box)
    wiggle = np.array([[-20.0, 50.0], [-10.0, 50.0], [10.0, 50.0], [20.0, 50.0], [30.0, 200.0],
                       [70.0, 120.0], [120.0, 70.0], [140.0, 200.0], [150.0, 300.0]])
    kept = _clip([across, outside, wiggle], box)
    assert [k.tolist() for k in kept] == [across.tolist(), wiggle[[1, 3, 4]].tolist(),
                                          wiggle[[5, 6]].tolist()]


def test_replay_and_index_pages_are_replaced_in_one_rename(
        edges: dict[str, tuple[Path, MissionResult]], tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:
    from sapcosim.cosim import results

    res = edges["empty"][1]
    (tmp_path / "replay.html").write_text("old page")
    (tmp_path / "index.html").write_text("old index")

    def killed(fd: int) -> None:  # (a kill after the page is written, before the rename)
        raise KeyboardInterrupt

    monkeypatch.setattr(results.os, "fsync", killed)
    summary = pd.DataFrame()
    with pytest.raises(KeyboardInterrupt):
        write_index_page(tmp_path, summary, None)
    ng = read_net(no_pbp_net(tmp_path))
    with pytest.raises(KeyboardInterrupt):
        write_replay_page(tmp_path / "replay.html", ng, res, {}, [(0, 1)], {}, STEP_S, "t")
    assert (tmp_path / "index.html").read_text() == "old index"
    assert (tmp_path / "replay.html").read_text() == "old page"
    monkeypatch.undo()
    write_index_page(tmp_path, summary, None)
    assert (tmp_path / "index.html").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


def test_the_osm_evidence_of_a_network_file_is_read_once(tmp_path: Path) -> None:
    net = tmp_path / "city.net.xml"
    net.write_text('<net><type id="highway.residential"/></net>')
    runner._osm_in_file.cache_clear()
    assert runner._osm_in_net(net) == "" and runner._osm_in_net(net) == ""
    assert (runner._osm_in_file.cache_info().misses, runner._osm_in_file.cache_info().hits) == (1, 1)
    net.write_text('<net><type id="road.residential"/></net>')  # (written again: read again)
    assert runner._osm_in_net(net) is None
    assert runner._osm_in_file.cache_info().misses == 2


def test_expand_gives_absolute_paths_whatever_the_working_directory(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cfg_path = tmp_path / "grid.toml"
    cfg_path.write_text(SUMO_GRID.format(keep="keep_runs = true"))
    monkeypatch.chdir(tmp_path)
    tasks = expand(load_config(cfg_path), Path("b"))
    assert tasks and all(t["keep_run"] for t in tasks)
    for t in tasks:
        for key in ("cache", "keep_run"):
            assert Path(t[key]).is_absolute(), (key, t[key])
            assert Path(t[key]).is_relative_to(tmp_path / "b")


INDEX_ROW = {"env": "random", "mode": "sumo", "ugvs": 1, "uavs": 1, "planner": "sap-dap",
             "rollouts": 40, "n": 0, "cost_mean": math.nan, "cost_ci95": math.nan,
             "reduction_pct": math.nan, "reduction_ci95": math.nan, "n_paired": 0,
             "plan_time_mean_s": math.nan, "ap_time_mean_s": math.nan,
             "decisions_mean": math.nan, "reached_rate": math.nan, "errors": 2}


def test_a_cell_without_runs_that_reached_shows_dashes_not_counts() -> None:
    html = summary_table(pd.DataFrame([INDEX_ROW, {**INDEX_ROW, "n": 3, "reduction_pct": 12.34,
                                                   "reduction_ci95": 2.0, "n_paired": 3,
                                                   "reached_rate": 1.0}]), None)
    rows = re.findall(r'<tr class="cell" [^>]*>(.*?)</tr>', html)
    cells = [dict(re.findall(r'<td class="(reduction|paired|reached)">([^<]*)</td>', r))
             for r in rows]
    assert cells == [{"reduction": "–", "paired": "", "reached": "–"},
                     {"reduction": "12.3 ± 2.0", "paired": "3", "reached": "100%"}]


@pytest.mark.parametrize(("config", "says"), [
    ('name = "g"\nmodes = ["graph"]\n', "set <code>keep_runs = true</code>"),
    ('name = "g"\nmodes = ["graph"]\nkeep_runs = true\n', "only SUMO runs are kept"),
    ('name = "g"\nkeep_runs = true\n', "only SUMO runs are kept"),  # (graph by default)
    ('name = "g"\nmodes = ["graph", "sumo"]\nkeep_runs = true\n', "no SUMO run has finished"),
])
def test_the_index_page_says_why_it_has_no_replay_pages(tmp_path: Path, config: str,
                                                        says: str) -> None:
    (tmp_path / "config.toml").write_text(config)
    html = index_html(tmp_path, pd.DataFrame(), None)
    note = re.search(r"<h2>Kept SUMO runs</h2><p>(.*?)</p>", html, re.S)
    assert note and says in note.group(1)
    others = {"set <code>keep_runs = true</code>", "only SUMO runs are kept",
              "no SUMO run has finished"} - {says}
    assert not any(o in note.group(1) for o in others)
