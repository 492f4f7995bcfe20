"""``preview.png`` of an imported district: roads, water, uncertain roads coloured by p."""

from __future__ import annotations

from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import colormaps
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D

from sapcosim.networks.sumo_net import NetGraph

ATTRIBUTION = "© OpenStreetMap contributors"


def preview_png(ng: NetGraph, water: list[np.ndarray], path: Path, title: str) -> None:
    """Draw the district (metres, network frame) with the OSM attribution."""
    matplotlib.use("Agg")

    fig, ax = plt.subplots(figsize=(8, 8), dpi=110)
    for line in water:
        ax.plot(line[:, 0], line[:, 1], color="#9cc3e6", lw=2.0, zorder=1)
    for shape in ng.shapes.values():
        xy = np.asarray(shape)
        ax.plot(xy[:, 0], xy[:, 1], color="#b0b0b0", lw=0.9, zorder=2)
    cmap = colormaps["plasma_r"]
    ps = [road.p for road in ng.roads if road.p > 0.0]
    lo_p, hi_p = (min(ps), max(ps)) if ps else (0.0, 1.0)
    if hi_p - lo_p < 0.05:  # (one value: a band around it)
        lo_p, hi_p = max(lo_p - 0.05, 0.0), min(hi_p + 0.05, 1.0)
    norm = Normalize(lo_p, hi_p)  # the colour bar spans the data
    for road in ng.roads:
        if road.p <= 0.0:
            continue
        for eid in (road.fwd, road.rev):
            if eid in ng.shapes:
                xy = np.asarray(ng.shapes[eid])
                ax.plot(xy[:, 0], xy[:, 1], color=cmap(norm(road.p)), lw=3.0, zorder=3)
    pts = np.concatenate([np.asarray(sh) for sh in ng.shapes.values()])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.03 * float(max(hi - lo))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)  # the district, not the whole river
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, shrink=0.6, label="blocking probability p of an uncertain road")
    handles = [Line2D([], [], color="#b0b0b0", lw=0.9, label="certain road"),
               Line2D([], [], color=cmap(0.6), lw=3.0, label="uncertain road (colour: p)")]
    if water:
        handles.append(Line2D([], [], color="#9cc3e6", lw=2.0, label="water"))
    ax.legend(handles=handles, loc="upper left", fontsize=7, framealpha=0.85)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    fig.text(0.99, 0.01, ATTRIBUTION, ha="right", va="bottom", fontsize=8, color="#444444")
    fig.tight_layout()
    fig.savefig(path, bbox_inches="tight", pad_inches=0.08)
    plt.close(fig)
