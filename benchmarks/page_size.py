"""Size, load time and playback speed of run folders' ``replay.html`` in headless Chromium.

    python benchmarks/page_size.py runs/demo /tmp/brunswick_run [--loads 5] [--timeout 60]

For each run folder (or page): the file's size, the time from navigation until the page is ready
(``window.replayReadyMs``, the page's own clock, median of ``--loads`` fresh loads) and until its
first frame is drawn (``window.replayDrawnMs``),
the time one slider position takes to draw (mean over 200 positions across the mission, layout
included) and the frames per second while it plays at 50x for two seconds.  A page not drawn
``--timeout`` seconds after navigation ends the benchmark (exit status 1).  Needs Chromium and
chromedriver (``apt-get install chromium chromium-driver``) and selenium (the ``test`` extra).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # (the tests' browser helper)

from tests.browser import chromium, console_problems, missing_browser

_DRAW = """var T = arguments[0], n = 200, t0 = performance.now();
for (var i = 0; i < n; i++) {
  window.replay.setTime(T * i / (n - 1));
  document.getElementById('map').getBoundingClientRect();
}
return (performance.now() - t0) / n;"""
_PLAY = """var done = arguments[arguments.length - 1], frames = 0, t0 = performance.now();
document.getElementById('speed').value = '50';
window.replay.setTime(0);
window.replay.play();
function count() {
  frames += 1;
  if (performance.now() - t0 < 2000) { requestAnimationFrame(count); }
  else { window.replay.pause(); done(frames / ((performance.now() - t0) / 1000)); }
}
requestAnimationFrame(count);"""


class NotReady(RuntimeError):
    """A page that did not draw within the timeout."""


def measure(driver: Any, page: Path, loads: int, timeout_s: float = 60.0) -> dict[str, Any]:
    """The figures of one page (see the module docstring); :class:`NotReady` when a load has not
    drawn its first frame ``timeout_s`` seconds after navigation."""
    ready, drawn = [], []
    for _ in range(loads):
        driver.get(page.resolve().as_uri())
        driver.execute_script("return 0;")  # (after the load event)
        deadline = time.perf_counter() + timeout_s
        ms = None
        while ms is None:
            ms = driver.execute_script("return window.replayDrawnMs === undefined ? null : "
                                       "[window.replayReadyMs, window.replayDrawnMs];")
            if ms is None and time.perf_counter() > deadline:
                problems = "; ".join(console_problems(driver)) or "no console message"
                raise NotReady(f"{page}: not drawn {timeout_s:.0f} s after navigation "
                               f"({problems})")
            time.sleep(0.005)
        ready.append(float(ms[0]) / 1000.0)
        drawn.append(float(ms[1]) / 1000.0)
    t_end = float(driver.find_element("id", "slider").get_attribute("max"))
    draw_ms = float(driver.execute_script(_DRAW, t_end))
    driver.set_script_timeout(30)
    fps = float(driver.execute_async_script(_PLAY))
    return {"page": str(page), "bytes": page.stat().st_size, "ready_s": statistics.median(ready),
            "ready_max_s": max(ready),
            "drawn_s": statistics.median(drawn), "draw_ms": draw_ms, "fps": fps,
            "console": console_problems(driver)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", type=Path, help="run folders or replay.html files")
    ap.add_argument("--loads", type=_at_least_one, default=5,
                    help="fresh loads per page (median; at least 1)")
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="seconds a load may take to draw before the page counts as broken")
    args = ap.parse_args()
    why = missing_browser()
    if why:
        print(f"page_size: {why}", file=sys.stderr)
        return 2
    pages = [f / "replay.html" if f.is_dir() else f for f in args.folders]
    for p in pages:
        if not p.is_file():
            print(f"page_size: no page {p}", file=sys.stderr)
            return 2
    with chromium() as driver:
        print("| page | size | ready (median / max of loads) | first frame drawn | one slider "
              "position | playing at 50x | console |")
        print("|---|---|---|---|---|---|---|")
        for p in pages:
            try:
                m = measure(driver, p, args.loads, args.timeout)
            except NotReady as exc:
                print(f"page_size: {exc}", file=sys.stderr)
                return 1
            print(f"| {p} | {m['bytes'] / 1024:.0f} KiB | {m['ready_s']:.2f} / "
                  f"{m['ready_max_s']:.2f} s | {m['drawn_s']:.2f} s | {m['draw_ms']:.2f} ms | "
                  f"{m['fps']:.0f} fps | {'; '.join(m['console']) or 'clean'} |")
    return 0


def _at_least_one(text: str) -> int:
    """``--loads``: a whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {n}")
    return n


if __name__ == "__main__":
    sys.exit(main())
