"""The mission figure: roads, UGV paths (solid arrows), UAV paths (hollow arrows), PBPs by status."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from networks.sumo_net import NetGraph

UGV_COLORS = ["#1f5fd6", "#d62f8b", "#2a9d3a", "#8a4fd6", "#d67a1f"]
UAV_COLORS = ["#f0a000", "#00a5b5", "#b5651d", "#7f7f00"]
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


def trajectory_png(ng: NetGraph, ugv_tracks: list, uav_tracks: list, pbp_status: dict[str, str],
                   ugvs: list[tuple[int, int]], path: Path, title: str = "",
                   attribution: str = "") -> None:
    """Draw the mission as in the paper's behaviour figure and save it to ``path``."""
    matplotlib.use("Agg")

    fig, ax = plt.subplots(figsize=(8, 8), dpi=110)
    for shape in ng.shapes.values():
        xy = np.asarray(shape)
        ax.plot(xy[:, 0], xy[:, 1], color="#c8c8c8", lw=1.2, zorder=1, solid_capstyle="round")
    xs = np.concatenate([np.asarray(s)[:, 0] for s in ng.shapes.values()])
    ys = np.concatenate([np.asarray(s)[:, 1] for s in ng.shapes.values()])
    extent = max(xs.max() - xs.min(), ys.max() - ys.min(), 1.0)
    spacing = extent / 25.0
    g = ng.graph
    for k in range(g.n_pbps):
        name = ng.roads[g.road_of_pbp[k]].fwd
        color, marker = STATUS_STYLE[pbp_status.get(name, "unknown")]
        x, y = g.xy[g.n_vertices + k]
        ax.scatter([x], [y], s=70 if marker == "X" else 40, c=color, marker=marker, zorder=4,
                   edgecolors="black", linewidths=0.5)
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
    for j, track in enumerate(uav_tracks):
        color = UAV_COLORS[j % len(UAV_COLORS)]
        pts = _turns(track)
        for p, q in itertools.pairwise(pts):
            ax.annotate("", xy=q, xytext=p, zorder=3,
                        arrowprops={"arrowstyle": "-|>", "facecolor": "white", "edgecolor": color,
                                    "lw": 1.3, "ls": "--", "shrinkA": 0, "shrinkB": 0,
                                    "mutation_scale": 16})
    handles = [Line2D([], [], color=UGV_COLORS[0], lw=2, label="UGV path"),
               Line2D([], [], color=UAV_COLORS[0], lw=1.3, ls="--", label="UAV path"),
               Line2D([], [], ls="", marker="o", color=STATUS_STYLE["open"][0], label="PBP open"),
               Line2D([], [], ls="", marker="X", color=STATUS_STYLE["blocked"][0],
                      label="PBP blocked"),
               Line2D([], [], ls="", marker="o", color=STATUS_STYLE["unknown"][0],
                      label="PBP not observed"),
               Line2D([], [], ls="", marker="s", color="black", label="start"),
               Line2D([], [], ls="", marker="*", color="black", ms=10, label="goal")]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title, fontsize=10)
    if attribution:
        fig.text(0.99, 0.01, attribution, ha="right", va="bottom", fontsize=7, color="#555555")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
