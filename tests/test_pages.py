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
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import sapcosim.cosim.runner as runner
from sapcosim.cosim.batch import run_batch
from sapcosim.cosim.cli import main
from sapcosim.cosim.fcd import read_fcd
from sapcosim.cosim.page_geometry import hold_gaps, simplify_line, simplify_track, svg_path
from sapcosim.cosim.report import build_report
from sapcosim.cosim.results import read_results
from sapcosim.networks.sumo_tools import NetworkError
from tests.page_runs import osm_run, page_data, replay_run, robot, value_at

#: the page shows every recorded position within this (m): simplification 0.05 m, rounding 0.1 m
POSITION_TOL_M = 0.15


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("pages") / "run"
    res, summary = replay_run(out)
    html = (out / "replay.html").read_text(encoding="utf-8")
    return {"out": out, "res": res, "summary": summary, "html": html, "data": page_data(html)}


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


def test_ugvs_follow_the_fcd_at_every_recorded_time(run: dict[str, Any]) -> None:
    fcd = read_fcd(run["out"] / "fcd.xml")
    assert sorted(fcd) == ["ugv0", "ugv1"]
    for vid, points in fcd.items():
        r = robot(run["data"], vid)
        assert len(r["t"]) < len(points)  # simplified (speeding up and braking keep most)
        for t, x, y in points:
            px, py = value_at(r["t"], r["x"], t), value_at(r["t"], r["y"], t)
            assert math.hypot(px - x, py - y) <= POSITION_TOL_M, (vid, t, (px, py), (x, y))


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
        imported_district: Path, tmp_path: Path) -> None:
    out = tmp_path / "run"
    osm_run(imported_district / "district.net.xml", out)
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
    assert runner._osm_origin(net) == ""
    assert runner._attribution(net) == "© OpenStreetMap contributors"
    plain = tmp_path / "plain.net.xml.gz"
    with gzip.open(plain, "wt", encoding="utf-8") as fh:
        fh.write(text.replace('type="highway.', 'type="road.'))
    assert runner._osm_origin(plain) is None
    (tmp_path / "broken.net.xml.gz").write_bytes(b"\x1f\x8b not gzip")
    assert runner._osm_origin(tmp_path / "broken.net.xml.gz") is None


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


SUMO_GRID = """
name = "kept"
seeds = 1
planners = ["ctp", "sap-dap"]
teams = [[1, 1]]
rollouts = 40
modes = ["sumo"]
{keep}
[[environments]]
family = "random"
"""


def test_a_batch_keeps_its_sumo_runs_with_their_replay_pages(tmp_path: Path) -> None:
    rows = {}
    for keep in ("", "keep_runs = true"):
        cfg = tmp_path / f"grid{len(keep)}.toml"
        cfg.write_text(SUMO_GRID.format(keep=keep))
        out = tmp_path / f"b{len(keep)}"
        run_batch(cfg, out, workers=1, progress=False)
        build_report(out)
        rows[bool(keep)] = {(r["planner"], r["seed"]): (r["cost"], r["decisions"], r["reached"])
                            for r in read_results(out / "results.csv")}
    assert rows[True] == rows[False]  # keeping the run changes nothing of it
    assert not (tmp_path / "b0" / "runs").exists()
    out = tmp_path / f"b{len('keep_runs = true')}"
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
