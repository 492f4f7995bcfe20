"""The pages in a real headless browser (Chromium from the distribution, driven by Selenium).

Skipped without Chromium, chromedriver or selenium; failed instead when ``SAP_REQUIRE_BROWSER=1``
(``.ci/run`` sets it).  Expected positions come from the run folder's own ``fcd.xml`` (on the
mission's clock: one step after its recorded times, see :mod:`cosim.fcd`) and ``events.csv``;
everything else from its ``events.csv`` and ``summary.json``.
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

from sapcosim.cosim.fcd import read_fcd
from sapcosim.cosim.mission import MissionResult
from sapcosim.cosim.replay_page import STATUS_COLORS, p_color
from sapcosim.networks.sumo_net import bundled_net, read_net
from tests.browser import chromium, console_problems, open_page, require_browser
from tests.page_runs import AT_THE_UGV, INJECTION, STEP_S, edge_pages

#: the page shows every recorded position within this (m): simplification 0.05 m, rounding 0.1 m
POSITION_TOL_M = 0.15


@pytest.fixture(scope="module")
def driver() -> Iterator[Any]:
    require_browser()
    with chromium() as d:
        yield d


@pytest.fixture(scope="module")
def run(replay_folder: dict[str, Any]) -> dict[str, Any]:
    out = replay_folder["out"]
    with (out / "events.csv").open() as fh:
        events = list(csv.DictReader(fh))
    return {**replay_folder, "page": out / "replay.html", "fcd": read_fcd(out / "fcd.xml"),
            "events": events}


@pytest.fixture(scope="module")
def edges(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[Path, MissionResult]]:
    return edge_pages(tmp_path_factory.mktemp("edges"))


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
    assert seconds < 15.0  # (generous for a loaded CI machine: benchmarks/page_size.py times it)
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
            set_time(page, t + STEP_S)  # (the FCD's time is the start of the step: see cosim.fcd)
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
        # the UGV is where the event says it was, as the FCD has it one step earlier (the step
        # that ended at the event's time); a goal is at its junction, after the last FCD point
        rid = li.get_attribute("data-robot")
        e = next(e for e in run["events"] if float(e["time_s"]) == t and e["robot"] == rid
                 and e["event"] == li.get_attribute("data-event"))
        if rid.startswith("ugv") and e["event"] in AT_THE_UGV:
            px, py = robot_at(page, rid)
            assert math.hypot(px - float(e["x"]), py - float(e["y"])) <= POSITION_TOL_M
            at = [(x, y) for ft, x, y in run["fcd"][rid] if ft == pytest.approx(t - STEP_S)]
            assert math.hypot(px - at[0][0], py - at[0][1]) <= POSITION_TOL_M
            checked += 1
    assert checked >= 1
    past = [li for li in items if "past" in li.get_attribute("class").split()]
    assert len(past) == len(items)  # at the last event every event has happened


def test_every_ugv_event_is_where_the_page_shows_the_ugv(page: Any, run: dict[str, Any]) -> None:
    checked = set()
    for e in run["events"]:
        if e["robot"].startswith("ugv") and e["event"] in AT_THE_UGV:
            set_time(page, float(e["time_s"]))
            px, py = robot_at(page, e["robot"])
            assert math.hypot(px - float(e["x"]), py - float(e["y"])) <= POSITION_TOL_M, e
            checked.add(e["event"])
    assert checked == {"observe", "turn_back"}
    assert console_problems(page) == []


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


def test_an_osm_district_page_shows_its_attribution(driver: Any,
                                                    osm_replay_folder: Path) -> None:
    open_page(driver, osm_replay_folder / "replay.html")
    assert console_problems(driver) == []
    note = driver.find_element("id", "attribution")
    assert note.is_displayed() and note.text == "Map data © OpenStreetMap contributors, ODbL"
    box = driver.execute_script("var b = document.getElementById('water').getBBox();"
                                "return [b.width, b.height];")
    assert min(box) > 0


def test_the_index_page_of_a_batch_links_its_replay_pages(driver: Any, kept_batch: Path) -> None:
    out = kept_batch
    open_page(driver, out / "index.html", ready="document.readyState === 'complete'")
    assert console_problems(driver) == []
    assert len(driver.find_elements("css selector", "tr.cell")) == 2
    images = driver.execute_script("return Array.from(document.images).map("
                                   "function (i) { return [i.complete, i.naturalWidth]; });")
    assert len(images) == 3 and all(done and w > 100 for done, w in images)
    links = driver.find_elements("css selector", "a.replay")
    assert [a.text for a in links] == ["random-ctp-1x0-r40-s0", "random-sap-dap-1x1-r40-s0"]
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


# ---------------------------------------------------------------------- edge cases


@pytest.mark.parametrize("name", ["empty", "injected", "idle", "unplaced"])
def test_hand_made_edge_case_pages_load_and_play_without_console_errors(
        driver: Any, edges: dict[str, tuple[Path, MissionResult]], name: str) -> None:
    page, res = edges[name]
    open_page(driver, page)
    assert console_problems(driver) == []
    t_end = float(driver.find_element("id", "slider").get_attribute("max"))
    assert t_end == pytest.approx(res.mission_time_s)
    driver.find_element("css selector", '#speed option[value="50"]').click()
    play = driver.find_element("id", "play")
    play.click()
    deadline = time.perf_counter() + 10  # (50x: every page's mission is over in 0.25 s)
    while play.text != "play":
        assert time.perf_counter() < deadline, "playing did not stop at the end"
        time.sleep(0.02)
    assert slider_value(driver) == pytest.approx(t_end)
    costs = driver.find_elements("css selector", "#costs tr[data-id] td.cost")
    assert [float(c.get_attribute("data-cost")) for c in costs] == pytest.approx(
        res.cost_per_ugv, abs=0.05)  # (the idle page's ugv0: its final 9 m, not the 5 m recorded)
    dots = driver.find_elements("css selector", "circle.robot")
    assert len(dots) == len(res.cost_per_ugv) + len(res.uav_tracks) - (name == "unplaced")
    pbps = 0 if name == "empty" else read_net(bundled_net("bridges")).graph.n_pbps
    assert len(driver.find_elements("css selector", "circle.pbp")) == pbps
    assert (pbps == 0) == (name == "empty")
    assert len(driver.find_elements("css selector", "li.event")) == len(res.events)
    assert console_problems(driver) == []


def test_the_edge_case_pages_show_what_did_not_happen(
        driver: Any, edges: dict[str, tuple[Path, MissionResult]]) -> None:
    open_page(driver, edges["empty"][0])
    error = driver.find_element("css selector", '#summary tr[data-key="error"] td')
    assert error.text == "ugv0 left the network before its goal"
    assert robot_at(driver, "ugv0") == tuple(page_data_of(driver)["robots"][0]["start"])
    legend = [li.text for li in driver.find_elements("css selector", "#robot-legend li")]
    assert legend == ["UGV 0 (not in SUMO's FCD: at its start)"]
    open_page(driver, edges["idle"][0])
    legend = [li.text for li in driver.find_elements("css selector", "#robot-legend li")]
    assert legend == ["UGV 0 (from SUMO's FCD)", "UGV 1 (not in SUMO's FCD: at its start)",
                      "UAV 0 (its flight)", "UAV 1 (did not fly: at its start)"]
    open_page(driver, edges["unplaced"][0])
    assert driver.find_element("css selector", '#robot-legend li.unplaced[data-id="uav1"]'
                               ).text == "UAV 1 (no flight recorded)"
    assert console_problems(driver) == []


def test_text_from_the_run_injects_no_element(
        driver: Any, edges: dict[str, tuple[Path, MissionResult]]) -> None:
    open_page(driver, edges["injected"][0])
    assert console_problems(driver) == []
    assert driver.execute_script("return document.querySelectorAll('img, b').length;") == 0
    assert driver.execute_script("return window.sapInjected === undefined;")
    assert driver.find_element("css selector", "h1").text == INJECTION
    assert driver.title == INJECTION
    assert driver.find_element("css selector", '#summary tr[data-key="net"] td').text == INJECTION
    assert driver.find_element("css selector", '#summary tr[data-key="error"] td'
                               ).text == INJECTION
    event = driver.find_element("css selector", "li.event")
    assert event.get_attribute("data-pbp") == INJECTION
    assert event.find_element("css selector", ".status").text == INJECTION
    assert event.find_element("css selector", ".what").text == f"turn back {INJECTION}"
    assert page_data_of(driver)["summary"]["net"] == INJECTION


def page_data_of(driver: Any) -> dict[str, Any]:
    """The page's data as its script reads it."""
    data: dict[str, Any] = driver.execute_script(
        "return JSON.parse(document.getElementById('replay-data').textContent);")
    return data


def test_the_browser_leaves_no_profile_folder_behind() -> None:
    require_browser()
    with chromium() as d:
        profile = Path(d.capabilities["chrome"]["userDataDir"])
        assert profile.is_dir() and profile.name.startswith("sap-chromium-")
    assert not profile.exists()
