"""The mission figure: roads, UGV paths (solid arrows), UAV paths (hollow arrows), PBPs by status."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from sapcosim.networks.sumo_net import NetGraph

UGV_COLORS = ["#1f5fd6", "#d62f8b", "#2a9d3a", "#8a4fd6", "#d67a1f"]
UAV_COLORS = ["#f0a000", "#00a5b5", "#b5651d", "#7f7f00"]
#: PBPs not observed are labelled only on maps with at most this many PBPs
MAX_UNSEEN_LABELS = 40
STATUS_STYLE = {"open": ("#2ca02c", "o"), "blocked": ("#d62728", "X"), "unknown": ("#9a9a9a", "o")}


def _thin(track: list[tuple[float, float, float]], spacing: float) -> np.ndarray:
    """Points of a track at least ``spacing`` metres apart (first and last kept)."""
    if not track:
        return np.zeros((0, 2))
    pts = [track[0][1:]]
    for _, x, y in track[1:]:
        if math.hypot(x - pts[-1][0], y - pts[-1][1]) >= spacing:
            pts.append((x, y))
    if tuple(track[-1][1:]) != tuple(pts[-1]):
        pts.append(track[-1][1:])
    return np.asarray(pts, dtype=float)


def _turns(track: list[tuple[float, float, float]]) -> np.ndarray:
    """The corners of a piecewise straight flight."""
    if not track:
        return np.zeros((0, 2))
    pts = np.asarray([p[1:] for p in track], dtype=float)
    keep = [0]
    for i in range(1, len(pts) - 1):
        d1 = pts[i] - pts[keep[-1]]
        d2 = pts[i + 1] - pts[i]
        cross = d1[0] * d2[1] - d1[1] * d2[0]
        if abs(cross) > 1e-6 * (np.linalg.norm(d1) * np.linalg.norm(d2) + 1e-12) or d1 @ d2 < 0:
            keep.append(i)
    keep.append(len(pts) - 1)
    return pts[keep]


def scale_length(extent_m: float) -> float:
    """A round scale-bar length (1, 2 or 5 x 10^k m) near a fifth of ``extent_m``."""
    target = max(extent_m / 5.0, 1.0)
    k = math.floor(math.log10(target))
    best = min((m * 10.0 ** e for e in (k - 1, k, k + 1) for m in (1, 2, 5)),
               key=lambda v: abs(math.log(v / target)))
    return float(best)


def add_scale_bar(ax: plt.Axes, extent_m: float) -> None:
    """A scale bar in the lower left corner of ``ax`` (data in metres)."""
    length = scale_length(extent_m)
    label = f"{length / 1000:g} km" if length >= 1000 else f"{length:g} m"
    ax.add_artist(AnchoredSizeBar(ax.transData, length, label, "lower left", pad=0.5,
                                  borderpad=0.6, sep=3, frameon=True, size_vertical=0,
                                  fontproperties={"size": 7}))


def label_where_room(fig: plt.Figure, ax: plt.Axes, points: list[tuple[float, float, str]],
                     fontsize: float = 6.0) -> int:
    """Write each ``(x, y, text)`` beside its point unless it would overlap a label already
    written (first come, first written); returns how many were written."""
    fig.canvas.draw()  # (the axes' final box, for the pixel positions)
    to_px = ax.transData.transform
    box = ax.get_window_extent()
    taken: list[tuple[float, float, float, float]] = []
    scale = fig.dpi / 72.0
    written = 0
    for x, y, text in points:
        px, py = to_px((x, y))
        w, h = 0.65 * fontsize * scale * len(text) + 2, 1.3 * fontsize * scale + 2
        for side in (1, -1):  # right of the point, else left of it
            x0 = px + 3 * scale if side > 0 else px - 3 * scale - w
            y0 = py + 2 * scale
            x1, y1 = x0 + w, y0 + h
            if x0 < box.x0 or x1 > box.x1 or y1 > box.y1:
                continue
            if any(x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1 for b in taken):
                continue
            taken.append((x0, y0, x1, y1))
            ax.annotate(text, (x, y), xytext=(3 * side, 2), textcoords="offset points",
                        fontsize=fontsize, color="#333333", zorder=7,
                        ha="left" if side > 0 else "right", va="bottom")
            written += 1
            break
    return written


def trajectory_png(ng: NetGraph, ugv_tracks: list, uav_tracks: list, pbp_status: dict[str, str],
                   ugvs: list[tuple[int, int]], path: Path, title: str = "",
                   attribution: str = "", water: list[np.ndarray] | None = None) -> None:
    """Draw the mission as in the paper's behaviour figure and save it to ``path``.

    One colour and legend entry per UGV (solid arrows; its start a square, its goal a star) and
    per UAV (hollow dashed arrows); PBPs by status, with their ids where they fit (blocked, then
    open ones; those not observed too on maps of at most :data:`MAX_UNSEEN_LABELS`); ``water``
    lines (an imported district's) under the roads; a scale bar.
    """
    matplotlib.use("Agg")

    xs = np.concatenate([np.asarray(s)[:, 0] for s in ng.shapes.values()])
    ys = np.concatenate([np.asarray(s)[:, 1] for s in ng.shapes.values()])
    width, height = float(xs.max() - xs.min()), float(ys.max() - ys.min())
    extent = max(width, height, 1.0)
    aspect = min(max(height / max(width, 1.0), 0.35), 2.2)  # the map's own shape: no blank bands
    fig, ax = plt.subplots(figsize=(6.2 + 2.4, 6.2 * aspect + 1.1), dpi=110)
    pad = 0.03 * extent
    if water:  # (one collection per layer: a city's thousands of roads drawn as one artist)
        ax.add_collection(LineCollection([np.asarray(line)[:, :2] for line in water],
                                         colors="#9cc3e6", linewidths=2.0, zorder=0))
    ax.add_collection(LineCollection([np.asarray(s)[:, :2] for s in ng.shapes.values()],
                                     colors="#c8c8c8", linewidths=1.2, zorder=1,
                                     capstyle="round"))
    ax.set_xlim(xs.min() - pad, xs.max() + pad)  # the network, not the whole river
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    spacing = extent / 25.0
    g = ng.graph
    labels: list[tuple[int, float, float, str]] = []
    by_status: dict[str, list[tuple[float, float]]] = {}
    for k in range(g.n_pbps):
        name = ng.roads[g.road_of_pbp[k]].fwd
        status = pbp_status.get(name, "unknown")
        x, y = g.xy[g.n_vertices + k]
        by_status.setdefault(status, []).append((float(x), float(y)))
        if status != "unknown" or g.n_pbps <= MAX_UNSEEN_LABELS:
            labels.append(({"blocked": 0, "open": 1}.get(status, 2), float(x), float(y), name))
    for status in sorted(by_status, key=lambda st: {"blocked": 2, "open": 1}.get(st, 0)):
        color, marker = STATUS_STYLE[status]  # (one scatter per status, the blocked ones on top)
        pts = np.asarray(by_status[status])
        ax.scatter(pts[:, 0], pts[:, 1], s=70 if marker == "X" else 40, c=color, marker=marker,
                   zorder=4, edgecolors="black", linewidths=0.5)
    handles: list[Line2D] = []
    for i, track in enumerate(ugv_tracks):
        color = UGV_COLORS[i % len(UGV_COLORS)]
        pts = _thin(track, spacing)
        for p, q in itertools.pairwise(pts):
            ax.annotate("", xy=q, xytext=p, zorder=5,
                        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2.0,
                                    "shrinkA": 0, "shrinkB": 0, "mutation_scale": 12})
        start, goal = ugvs[i]
        ax.scatter(g.xy[start, 0], g.xy[start, 1], s=120, marker="s", c=color, edgecolors="black",
                   zorder=6)
        ax.scatter(g.xy[goal, 0], g.xy[goal, 1], s=180, marker="*", c=color, edgecolors="black",
                   zorder=6)
        handles.append(Line2D([], [], color=color, lw=2, label=f"UGV {i}"))
    for j, track in enumerate(uav_tracks):
        color = UAV_COLORS[j % len(UAV_COLORS)]
        pts = _turns(track)
        for p, q in itertools.pairwise(pts):
            ax.annotate("", xy=q, xytext=p, zorder=3,
                        arrowprops={"arrowstyle": "-|>", "facecolor": "white", "edgecolor": color,
                                    "lw": 1.3, "ls": "--", "shrinkA": 0, "shrinkB": 0,
                                    "mutation_scale": 16})
        handles.append(Line2D([], [], color=color, lw=1.3, ls="--", label=f"UAV {j}"))
    handles += [Line2D([], [], ls="", marker="o", color=STATUS_STYLE["open"][0], label="PBP open"),
                Line2D([], [], ls="", marker="X", color=STATUS_STYLE["blocked"][0],
                       label="PBP blocked"),
                Line2D([], [], ls="", marker="o", color=STATUS_STYLE["unknown"][0],
                       label="PBP not observed"),
                Line2D([], [], ls="", marker="s", color="black", label="start"),
                Line2D([], [], ls="", marker="*", color="black", ms=10, label="goal")]
    if water:
        handles.append(Line2D([], [], color="#9cc3e6", lw=2.0, label="water"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    add_scale_bar(ax, extent)
    if title:
        ax.set_title(title, fontsize=10)
    if attribution:
        fig.text(0.99, 0.01, attribution, ha="right", va="bottom", fontsize=7, color="#555555")
    fig.tight_layout()
    label_where_room(fig, ax, [(x, y, t) for _, x, y, t in sorted(labels, key=lambda r: r[0])])
    fig.savefig(path, bbox_inches="tight", pad_inches=0.08)  # (the legend in, no blank margins)
    plt.close(fig)
