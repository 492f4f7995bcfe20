"""Shortest-path input features for the value-change GNN (an extension of the paper's inputs).

The paper feeds the GATv2 only ``[is_start, is_goal]`` per vertex and ``[length, p]`` per road, so
the network must discover through message passing alone which roads lie on or near the robot's
routes; with L layers it sees at most L hops, less than the diameter of the larger graphs.  These
features hand it that geometry directly, from a few Dijkstra runs per robot (one per road of the
two shortest routes for the drops):

- per vertex: distance from the start and to the goal in the *optimistic* graph (every road not
  known blocked) and in the *pessimistic* graph (only roads known open or certain);
- per road: its optimistic *slack* (how much longer than the optimistic shortest route the best
  route through it is), its pessimistic *gain* (how much it would shorten the pessimistic route
  were it open), its optimistic *drop* (how much longer the optimistic route gets without it),
  and slack and drop once more in a risk-weighted graph where an unknown road weighs
  ``length / (1 - p)``.

All are in units of the optimistic start-goal distance ``D`` and capped at :data:`CAP` (also the
value of an unreachable vertex).  Roads are taken in both directions, as the GNN does, and each
road feature is the minimum over its two orientations, so swapping a road's direction changes
nothing.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

#: Cap of every distance feature, in units of the optimistic start-goal distance.
CAP = 4.0
NODE_EXTRA = 4
EDGE_EXTRA = 5


def _dist(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
          keep: NDArray[np.bool_], sources: list[int]) -> NDArray[np.float64]:
    """Undirected shortest distances (same units as ``w``) from ``sources`` over roads ``keep``."""
    if not keep.any():
        out = np.full((len(sources), n), np.inf)
        out[np.arange(len(sources)), sources] = 0.0
        return out
    uk, vk, wk = u[keep], v[keep], np.maximum(w[keep], 1e-9)  # csgraph drops explicit zeros
    mat = csr_matrix((np.r_[wk, wk], (np.r_[uk, vk], np.r_[vk, uk])), shape=(n, n))
    dist: NDArray[np.float64] = dijkstra(mat, directed=True, indices=sources)
    return dist


def _removal_deltas(n: int, u: NDArray[np.int64], v: NDArray[np.int64], w: NDArray[np.float64],
                    keep: NDArray[np.bool_], start: int, goal: int, ds: NDArray[np.float64],
                    dg: NDArray[np.float64], cap: float) -> NDArray[np.float64]:
    """``(E,)`` how much longer the shortest start-goal route over ``keep`` gets without each road.

    Only roads on that route (``ds[u] + w + dg[v] == d``) can change it; each of those is removed in
    turn (one Dijkstra each).  Unreachable counts ``cap``.
    """
    out = np.zeros(u.size)
    d = ds[goal]
    if not np.isfinite(d):
        return out
    tight = keep & (np.isclose(ds[u] + w + dg[v], d) | np.isclose(ds[v] + w + dg[u], d))
    for e in np.flatnonzero(tight):
        keep_e = keep.copy()
        keep_e[e] = False
        alt = _dist(n, u, v, w, keep_e, [start])[0, goal]
        out[e] = min(alt, cap) - d
    return np.maximum(out, 0.0)


def path_features(n: int, edge_index: NDArray[np.int64], length: NDArray[np.float64],
                  p: NDArray[np.float64], start: int,
                  goal: int) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """``(n, 4)`` vertex and ``(E, 5)`` road features for one robot (see the module docstring).

    ``edge_index`` ``(2, E)`` lists each road once; ``length`` in any unit (it cancels out); ``p``
    the belief's blocking probability (0 known open or certain, 1 known blocked).
    """
    u, v = edge_index[0], edge_index[1]
    opt = _dist(n, u, v, length, p < 1.0, [start, goal])
    pes = _dist(n, u, v, length, p <= 0.0, [start, goal])
    big = float(length.sum()) + 1.0
    d_opt = float(opt[0, goal]) if np.isfinite(opt[0, goal]) else big
    scale = max(d_opt, float(length.min()) if length.size else 1.0, 1e-9)
    cap = CAP * scale
    opt = np.minimum(opt, cap)
    pes = np.minimum(pes, cap)
    node = np.stack([opt[0], opt[1], pes[0], pes[1]], axis=1) / scale
    via_opt = np.minimum(opt[0, u] + length + opt[1, v], opt[0, v] + length + opt[1, u])
    slack = np.clip((via_opt - opt[0, goal]) / scale, 0.0, CAP)
    via_pes = np.minimum(pes[0, u] + length + pes[1, v], pes[0, v] + length + pes[1, u])
    gain = np.clip((pes[0, goal] - np.minimum(via_pes, cap)) / scale, 0.0, CAP)
    # removing each road from the optimistic route, and from the risk-weighted route (an unknown
    # road weighs length / (1 - p))
    drop_opt = np.minimum(_removal_deltas(n, u, v, length, p < 1.0, start, goal, opt[0], opt[1],
                                          cap) / scale, CAP)
    w_exp = length / np.maximum(1.0 - p, 1e-3)
    exp = np.minimum(_dist(n, u, v, w_exp, p < 1.0, [start, goal]), cap)
    via_exp = np.minimum(exp[0, u] + w_exp + exp[1, v], exp[0, v] + w_exp + exp[1, u])
    slack_exp = np.clip((via_exp - exp[0, goal]) / scale, 0.0, CAP)
    drop_exp = np.minimum(_removal_deltas(n, u, v, w_exp, p < 1.0, start, goal, exp[0], exp[1],
                                          cap) / scale, CAP)
    edge = np.stack([slack, gain, drop_opt, slack_exp, drop_exp], axis=1)
    return node.astype(np.float32), edge.astype(np.float32)
