"""The vocabulary every planning module shares: a PBP's status and a UGV's position (a leaf module).

A PBP is UNKNOWN, OPEN or BLOCKED; a belief's ``status`` is a ``(K,)`` int8 array of these, PBP ``k``
being augmented vertex ``n + k`` of a graph with ``n`` regular vertices (see :mod:`sap.graph`).  A UGV
position is ``(a, b, d)``: the robot is ``d`` metres from augmented vertex ``a`` along the augmented
edge ``a``-``b``; ``b = -1`` (and ``d = 0``) means it stands on vertex ``a``.  A UGV standing at a
blocked PBP ``b`` keeps ``(a, b, L)`` so that it remembers the side it came from: it can only go back
to ``a``.

Imports nothing of the project, so that any module may use it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

UNKNOWN = 0
OPEN = 1
BLOCKED = 2

UgvPos = tuple[int, int, float]


def at_node(node: int) -> UgvPos:
    """The position of a UGV standing on augmented vertex ``node``."""
    return (node, -1, 0.0)


def pbp_has(n: int, status: NDArray[np.int8], x: int, s: int) -> bool:
    """Whether augmented vertex ``x`` is a PBP (``x >= n``, ``n`` regular vertices) with status ``s``."""
    return x >= n and status[x - n] == s
