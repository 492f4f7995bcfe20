"""Headless Chromium driven by Selenium, for the page tests and ``benchmarks/page_size.py``.

Chromium and its driver come from the distribution (``apt-get install chromium
chromium-driver``: ``/usr/bin/chromium``, ``/usr/bin/chromedriver``); Selenium is given both
paths, so it never looks for (or downloads) a browser of its own.  Without them the browser tests
skip, unless ``SAP_REQUIRE_BROWSER=1`` (set by ``.ci/run``) says the browser must be there: then
they fail.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

#: set to 1 where a missing browser is a failure, not a reason to skip (CI)
REQUIRE_ENV = "SAP_REQUIRE_BROWSER"
BROWSERS = ("chromium", "chromium-browser")
#: headless, and quiet on a closed network (without the networking flags Chromium waits on it)
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage"]


def missing_browser() -> str:
    """Why no headless Chromium can be driven here ("" when it can)."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    if not any(shutil.which(b) for b in BROWSERS):
        return "no Chromium (apt-get install chromium chromium-driver)"
    if not shutil.which("chromedriver"):
        return "no chromedriver (apt-get install chromium-driver)"
    return ""


def require_browser() -> None:
    """Skip the calling test when there is no browser, or fail when :data:`REQUIRE_ENV` is 1."""
    why = missing_browser()
    if why and os.environ.get(REQUIRE_ENV) == "1":
        pytest.fail(f"{REQUIRE_ENV}=1 but {why}")
    if why:
        pytest.skip(why)


@contextlib.contextmanager
def chromium(width: int = 1400, height: int = 900) -> Iterator[Any]:
    """A new headless Chromium (Selenium ``WebDriver``) with a fresh profile in a temporary
    folder, the browser's console log kept (``driver.get_log("browser")``); on leaving, the
    browser quits and its profile folder is removed."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="sap-chromium-")
    try:
        options = webdriver.ChromeOptions()
        options.binary_location = next(p for p in map(shutil.which, BROWSERS) if p)
        for flag in [*FLAGS, f"--window-size={width},{height}", f"--user-data-dir={profile}"]:
            options.add_argument(flag)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(options=options, service=Service(shutil.which("chromedriver")))
        try:
            yield driver
        finally:
            driver.quit()
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def open_page(driver: Any, path: Path, ready: str = "window.replayReady === true",
              timeout_s: float = 10.0) -> float:
    """Navigate to ``path`` (a ``file://`` URL) and wait until the script ``ready`` holds;
    returns the seconds from navigation to ready (the console log is emptied first)."""
    driver.get_log("browser")
    t0 = time.perf_counter()
    driver.get(path.resolve().as_uri())
    while not driver.execute_script(f"return {ready};"):
        if time.perf_counter() - t0 > timeout_s:
            raise AssertionError(f"{path.name}: not ready after {timeout_s:.0f} s")
        time.sleep(0.01)
    return time.perf_counter() - t0


def console_problems(driver: Any) -> list[str]:
    """The console messages of level WARNING or SEVERE since the last call."""
    return [f"{e['level']}: {e['message']}" for e in driver.get_log("browser")
            if e["level"] in ("WARNING", "SEVERE")]
