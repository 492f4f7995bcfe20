"""Geometry made small for the browser pages: simplified polylines, simplified trajectories and
SVG path data (metres in, decimetres out).

- :func:`simplify_line`: Douglas-Peucker on a polyline (every dropped point lies within ``tol_m``
  of the line kept);
- :func:`simplify_track`: the same on a trajectory in space and time: a dropped point lies within
  ``tol_m`` of where the kept points, linearly interpolated in time, put the robot at its time (the
  synchronised Euclidean distance), so a page that interpolates between the kept points shows
  every recorded position to ``tol_m``;
- :func:`hold_gaps`: a point added before each gap in a record (a vehicle not in the FCD, a UAV
  hovering, a cost not changing), so that interpolation holds the last value over the gap instead of
  gliding to the next one;
- :func:`svg_path`: polylines as one SVG path ``d`` in whole decimetres, relative moves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

import numpy as np

#: the pages' coordinate resolution (m): coordinates are whole decimetres
RESOLUTION_M = 0.1


def _dp_keep(n: int, tol: float, errors: Callable[[int, int], np.ndarray]) -> list[int]:
    """Indices kept by Douglas-Peucker over ``n`` points; ``errors(i, j)`` gives the error of the
    points strictly between ``i`` and ``j`` against the chord ``i``-``j``."""
    keep = np.zeros(n, dtype=bool)
    keep[0] = keep[n - 1] = True
    stack = [(0, n - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        e = errors(i, j)
        k = int(np.argmax(e))
        if e[k] > tol:
            m = i + 1 + k
            keep[m] = True
            stack += [(i, m), (m, j)]
    return [int(i) for i in np.flatnonzero(keep)]


def simplify_line(points: Sequence[Sequence[float]] | np.ndarray, tol_m: float) -> np.ndarray:
    """The points of a polyline (metres, ``(n, 2)``) that Douglas-Peucker keeps at ``tol_m``: the
    first and last always, every dropped point within ``tol_m`` of the polyline kept."""
    xy = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(xy) < 3:
        return xy

    def errors(i: int, j: int) -> np.ndarray:
        a, b = xy[i], xy[j]
        mid = xy[i + 1:j]
        d = b - a
        length2 = float(d @ d)
        if length2 == 0.0:
            return np.hypot(*(mid - a).T)
        u = np.clip(((mid - a) @ d) / length2, 0.0, 1.0)
        return np.hypot(*(mid - (a + u[:, None] * d)).T)

    return xy[_dp_keep(len(xy), tol_m, errors)]


def simplify_track(track: Sequence[Sequence[float]] | np.ndarray, tol_m: float) -> np.ndarray:
    """The ``(time_s, x_m, y_m)`` points of a trajectory (time order) kept at ``tol_m``: at the time
    of every dropped point, the kept points interpolated linearly in time lie within ``tol_m`` of
    it.  A track of one dimension (``(time_s, value)``, e.g. a cost in metres) works the same."""
    pts = np.asarray(track, dtype=float)
    if pts.ndim != 2 or len(pts) < 3:
        return pts
    t, v = pts[:, 0], pts[:, 1:]

    def errors(i: int, j: int) -> np.ndarray:
        span = t[j] - t[i]
        f = (t[i + 1:j] - t[i]) / span if span > 0 else np.zeros(j - i - 1)
        guess = v[i] + f[:, None] * (v[j] - v[i])
        return np.sqrt(((v[i + 1:j] - guess) ** 2).sum(axis=1))

    return pts[_dp_keep(len(pts), tol_m, errors)]


def hold_gaps(track: Iterable[Sequence[float]], step_s: float) -> list[tuple[float, ...]]:
    """``track`` (``(time_s, value...)`` in time order) with a copy of the last point put one
    ``step_s`` before each later point that comes more than 1.5 steps after it: interpolated, the
    value holds over the gap and changes only in its last step, as the record says."""
    out: list[tuple[float, ...]] = []
    for p in track:
        q = tuple(float(c) for c in p)
        if out and q[0] - out[-1][0] > 1.5 * step_s:
            out.append((q[0] - step_s, *out[-1][1:]))
        out.append(q)
    return out


def svg_path(lines: Iterable[np.ndarray]) -> str:
    """SVG path data of ``lines`` (metres) in whole decimetres, relative moves (``M x y l dx dy ...``;
    draw it under ``scale(0.1)``).  Segments that round to nothing are dropped."""
    parts: list[str] = []
    for line in lines:
        dm = np.rint(np.asarray(line, dtype=float).reshape(-1, 2) / RESOLUTION_M).astype(np.int64)
        if len(dm) < 2:
            continue
        steps = np.diff(dm, axis=0)
        steps = steps[(steps != 0).any(axis=1)]
        if not len(steps):
            continue
        rel = " ".join(f"{dx} {dy}" for dx, dy in steps.tolist())
        parts.append(f"M{dm[0, 0]} {dm[0, 1]}l{rel}")
    return "".join(parts)
