"""The pages in a real headless browser (Chromium from the distribution, driven by Selenium).

Skipped without Chromium, chromedriver or selenium; failed instead when ``SAP_REQUIRE_BROWSER=1``
(``.ci/run`` sets it).  Expected positions come from the run folder's own ``fcd.xml`` at its
recorded times; everything else from its ``events.csv`` and ``summary.json``.
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from matplotlib import image as mpimg

from sapcosim.cosim.batch import run_batch
from sapcosim.cosim.fcd import read_fcd
from sapcosim.cosim.replay_page import STATUS_COLORS, p_color
from sapcosim.cosim.report import build_report
from tests.browser import console_problems, headless_chromium, open_page, require_browser
from tests.page_runs import osm_run, replay_run

#: the page shows every recorded position within this (m): simplification 0.05 m, rounding 0.1 m
POSITION_TOL_M = 0.15


@pytest.fixture(scope="module")
def driver() -> Iterator[Any]:
    require_browser()
    d = headless_chromium()
    try:
        yield d
    finally:
        d.quit()


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("browser") / "run"
    res, summary = replay_run(out)
    with (out / "events.csv").open() as fh:
        events = list(csv.DictReader(fh))
    return {"out": out, "page": out / "replay.html", "res": res, "summary": summary,
            "fcd": read_fcd(out / "fcd.xml"), "events": events}


@pytest.fixture
def page(driver: Any, run: dict[str, Any]) -> Any:
    """The run's replay page, freshly loaded (no console message on the way)."""
    open_page(driver, run["page"])
    assert console_problems(driver) == []
    return driver


def set_time(driver: Any, t: float) -> None:
    """Move the slider to ``t`` seconds as a user's drag does (an ``input`` event)."""
    driver.execute_script("var s = document.getElementById('slider'); s.value = arguments[0];"
                          "s.dispatchEvent(new Event('input'));", t)


def robot_at(driver: Any, rid: str) -> tuple[float, float]:
    """Robot ``rid``'s position on the page (m), checked to be where the SVG draws it."""
    dot = driver.find_element("css selector", f'circle.robot[data-id="{rid}"]')
    x, y = float(dot.get_attribute("data-x")), float(dot.get_attribute("data-y"))
    assert (float(dot.get_attribute("cx")), float(dot.get_attribute("cy"))) == (x, y)
    return x, y


def slider_value(driver: Any) -> float:
    return float(driver.find_element("id", "slider").get_attribute("value"))


def test_the_replay_page_loads_without_console_errors(driver: Any, run: dict[str, Any]) -> None:
    seconds = open_page(driver, run["page"])
    assert console_problems(driver) == []
    assert seconds < 3.0
    dots = driver.find_elements("css selector", "circle.robot")
    assert sorted(d.get_attribute("data-id") for d in dots) == ["uav0", "ugv0", "ugv1"]
    pbps = driver.find_elements("css selector", "circle.pbp")
    assert len(pbps) == run["summary"]["uncertain_roads"]
    assert {p.get_attribute("data-status") for p in pbps} == {"unknown"}  # at 0 s
    slider = driver.find_element("id", "slider")
    assert slider.get_attribute("type") == "range"
    assert float(slider.get_attribute("max")) == pytest.approx(run["summary"]["mission_time_s"])
    assert len(driver.find_elements("css selector", "li.event")) == len(run["events"])


def test_the_slider_puts_every_robot_where_the_fcd_has_it(page: Any, run: dict[str, Any]) -> None:
    checked = 0
    for vid, points in run["fcd"].items():
        for t, x, y in [*points[:: max(1, len(points) // 12)], points[-1]]:
            set_time(page, t)
            px, py = robot_at(page, vid)
            assert math.hypot(px - x, py - y) <= POSITION_TOL_M, (vid, t, (px, py), (x, y))
            checked += 1
    flight = run["res"].uav_tracks[0]
    for t, x, y in flight[:: max(1, len(flight) // 8)]:
        set_time(page, t)
        px, py = robot_at(page, "uav0")
        assert math.hypot(px - x, py - y) <= POSITION_TOL_M, ("uav0", t)
        checked += 1
    assert checked > 30
    assert console_problems(page) == []


def test_clicking_an_event_moves_the_slider_there(page: Any, run: dict[str, Any]) -> None:
    items = page.find_elements("css selector", "li.event")
    blocked = [li for li in items if li.get_attribute("data-event") == "observe"
               and li.get_attribute("data-robot").startswith("ugv")
               and "blocked" in li.text]
    assert blocked, "the mission has a UGV that finds a blocked PBP"
    checked = 0
    for li in (blocked[0], items[len(items) // 2], items[-1]):
        page.execute_script("arguments[0].scrollIntoView({block: 'center'});", li)
        li.click()
        t = float(li.get_attribute("data-time"))
        assert slider_value(page) == pytest.approx(t)
        classes = li.get_attribute("class").split()
        assert "selected" in classes and "past" in classes
        # the robot is where the FCD has it at that time (a UGV's goal comes after its last
        # FCD point: SUMO records no vehicle in the step it arrives)
        at = [(x, y) for ft, x, y in run["fcd"].get(li.get_attribute("data-robot"), [])
              if ft == pytest.approx(t)]
        if at:
            px, py = robot_at(page, li.get_attribute("data-robot"))
            assert math.hypot(px - at[0][0], py - at[0][1]) <= POSITION_TOL_M
            checked += 1
    assert checked >= 1
    past = [li for li in items if "past" in li.get_attribute("class").split()]
    assert len(past) == len(items)  # at the last event every event has happened


def test_pbp_colours_change_when_their_observation_time_passes(page: Any,
                                                              run: dict[str, Any]) -> None:
    first: dict[str, dict[str, str]] = {}
    for e in run["events"]:
        if e["event"] == "observe":
            first.setdefault(e["pbp"], e)
    statuses = {e["status"] for e in first.values()}
    assert statuses == {"open", "blocked"}
    for status in ("open", "blocked"):
        e = next(e for e in first.values() if e["status"] == status)
        pbp = page.find_element("css selector", f'circle.pbp[data-id="{e["pbp"]}"]')
        t = float(e["time_s"])
        set_time(page, t - 0.05)
        assert pbp.get_attribute("data-status") == "unknown"
        assert pbp.get_attribute("fill") == p_color(float(pbp.get_attribute("data-p")))
        set_time(page, t)
        assert pbp.get_attribute("data-status") == status
        assert pbp.get_attribute("fill") == STATUS_COLORS[status]
        set_time(page, t - 0.05)  # and back again
        assert pbp.get_attribute("data-status") == "unknown"


def test_running_cost_and_summary(page: Any, run: dict[str, Any]) -> None:
    summary = run["summary"]
    cells = page.find_elements("css selector", "#costs tr[data-id] td.cost")
    assert [c.text for c in cells] == ["0.0 m", "0.0 m"]
    set_time(page, summary["mission_time_s"])
    assert [float(c.get_attribute("data-cost")) for c in cells] == pytest.approx(
        summary["cost_per_ugv"], abs=0.1)
    total = page.find_element("css selector", "#costs tr.total td.cost")
    assert float(total.get_attribute("data-cost")) == pytest.approx(summary["cost"], abs=0.2)
    planner = page.find_element("css selector", '#summary tr[data-key="planner"] td')
    assert planner.text == "sap-dap"
    midway = summary["mission_time_s"] / 2
    set_time(page, midway)
    mid = [float(c.get_attribute("data-cost")) for c in cells]
    assert all(0.0 < m < c for m, c in zip(mid, summary["cost_per_ugv"], strict=True))


def test_play_advances_the_clock_and_pause_stops_it(page: Any) -> None:
    page.find_element("css selector", '#speed option[value="20"]').click()
    play = page.find_element("id", "play")
    play.click()
    time.sleep(0.5)
    play.click()  # pause
    stopped = slider_value(page)
    assert stopped > 2.0  # 20x for about half a second
    time.sleep(0.3)
    assert slider_value(page) == stopped
    assert play.text == "play"


def test_zoom_keeps_the_markers_the_same_size_on_screen(page: Any) -> None:
    ugv = page.find_element("css selector", 'circle.robot[data-id="ugv0"]')
    width0, r0 = page.execute_script("return document.getElementById('map').viewBox.baseVal.width"), \
        float(ugv.get_attribute("r"))
    page.execute_script("var m = document.getElementById('map'), b = m.getBoundingClientRect();"
                        "m.dispatchEvent(new WheelEvent('wheel', {deltaY: -200, clientX: b.x + "
                        "b.width / 2, clientY: b.y + b.height / 2, bubbles: true, "
                        "cancelable: true}));")
    width1 = page.execute_script("return document.getElementById('map').viewBox.baseVal.width")
    assert width1 < width0 * 0.8
    assert float(ugv.get_attribute("r")) == pytest.approx(r0 * width1 / width0, rel=0.02)
    page.find_element("id", "fit").click()
    assert page.execute_script(
        "return document.getElementById('map').viewBox.baseVal.width") == pytest.approx(width0)


def _colours(png: bytes) -> np.ndarray:
    """The RGB pixels of a PNG, 0-255."""
    rgb = mpimg.imread(io.BytesIO(png), format="png")[..., :3]
    return np.rint(rgb.reshape(-1, 3) * 255).astype(int)


def _has_colour(pixels: np.ndarray, hex_colour: str, min_pixels: int = 20) -> bool:
    want = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(pixels - want).max(axis=1) <= 12).sum()) >= min_pixels


def test_a_screenshot_of_the_map_is_not_blank(page: Any, run: dict[str, Any]) -> None:
    set_time(page, run["summary"]["mission_time_s"])
    pixels = _colours(page.find_element("id", "map").screenshot_as_png)
    assert len(np.unique(pixels, axis=0)) > 50
    assert _has_colour(pixels, "#1f5fd6")  # UGV 0's marker and trail
    assert _has_colour(pixels, STATUS_COLORS["blocked"])  # the blocked PBPs found
    assert _has_colour(pixels, STATUS_COLORS["open"])
    assert (pixels == 255).all(axis=1).mean() > 0.3  # mostly the white ground


def test_an_osm_district_page_shows_its_attribution(driver: Any, imported_district: Path,
                                                    tmp_path: Path) -> None:
    out = tmp_path / "osm"
    osm_run(imported_district / "district.net.xml", out)
    open_page(driver, out / "replay.html")
    assert console_problems(driver) == []
    note = driver.find_element("id", "attribution")
    assert note.is_displayed() and note.text == "Map data © OpenStreetMap contributors, ODbL"
    box = driver.execute_script("var b = document.getElementById('water').getBBox();"
                                "return [b.width, b.height];")
    assert min(box) > 0


def test_the_index_page_of_a_batch_links_its_replay_pages(driver: Any, tmp_path: Path) -> None:
    cfg = tmp_path / "grid.toml"
    cfg.write_text('name = "seen"\nseeds = 1\nplanners = ["ctp", "sap-dap"]\nteams = [[1, 1]]\n'
                   'rollouts = 40\nmodes = ["sumo"]\nkeep_runs = true\n'
                   '[[environments]]\nfamily = "bridges"\n')
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    build_report(out)
    open_page(driver, out / "index.html", ready="document.readyState === 'complete'")
    assert console_problems(driver) == []
    assert len(driver.find_elements("css selector", "tr.cell")) == 2
    images = driver.execute_script("return Array.from(document.images).map("
                                   "function (i) { return [i.complete, i.naturalWidth]; });")
    assert len(images) == 3 and all(done and w > 100 for done, w in images)
    links = driver.find_elements("css selector", "a.replay")
    assert [a.text for a in links] == ["bridges-ctp-1x0-r40-s0", "bridges-sap-dap-1x1-r40-s0"]
    links[1].click()
    deadline = time.perf_counter() + 10
    while not driver.execute_script("return window.replayReady === true;"):
        assert time.perf_counter() < deadline, "the linked replay page did not load"
        time.sleep(0.01)
    assert console_problems(driver) == []
    summary = json.loads((out / "runs" / links_text(driver) / "summary.json").read_text())
    assert summary["planner"] == "sap-dap"


def links_text(driver: Any) -> str:
    """The run folder's name of the replay page the browser shows."""
    return str(Path(driver.current_url).parent.name)
