"""Sampling hidden worlds: the true world of a trial, and a planner's particles.

A world is a ``(K,)`` boolean vector, ``True`` where a PBP is blocked. Each hazard group (a PBP, or
the PBPs of roads sharing a hazard) is blocked independently with its probability ``p``, and any
world in which some UGV cannot reach its goal is resampled, so trials and particles are conditioned
on solvable worlds (as :mod:`sap.exact` is). The world of trial ``t`` depends only on ``(seed, t)``,
so every planner is compared on the same worlds (common random numbers).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from sap.errors import UnsolvableError
from sap.graph import RoadGraph
from sap.paths import (
    BatchedPaths,
    dijkstra,
    distance_from_position,
    position_sources,
    reachable_from_position,
)
from sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, at_node

#: Cost in metres charged to a sampled world in which a UGV cannot reach its goal at all.  Worlds
#: are resampled until solvable, so this only applies when rejection sampling gives up.
UNREACHABLE_PENALTY = 500.0
#: a pool reuses the last decision's worlds on graphs with at least this many PBPs (below it every
#: decision draws afresh, as the paper's small graphs always did)
REUSE_MIN_PBPS = 64



def sample_blocked(graph: RoadGraph, status: NDArray[np.int8], rng: np.random.Generator,
                   count: int) -> NDArray[np.bool_]:
    """``(count, K)`` worlds drawn from the belief: known PBPs fixed, unknown ones Bernoulli(p),
    one draw per hazard group (its PBPs blocked or open together)."""
    if graph.grouped:
        blocked = (rng.random((count, graph.n_groups)) < graph.group_p)[:, graph.pbp_group]
    else:
        blocked = rng.random((count, graph.n_pbps)) < graph.pbp_p
    blocked[:, status == BLOCKED] = True
    blocked[:, status == OPEN] = False
    return blocked


def reachable(graph: RoadGraph, blocked: NDArray[np.bool_], pos: UgvPos, goal: int) -> bool:
    """Whether a UGV at ``pos`` can reach ``goal`` in the world ``blocked`` (``(K,)`` bool)."""
    dist, _ = dijkstra(graph, position_sources(graph, pos, blocked), blocked, target=goal)
    return dist[goal] < np.inf


def trial_world(graph: RoadGraph, ugvs: list[tuple[int, int]], seed: int, trial: int,
                max_tries: int = 100_000) -> NDArray[np.bool_]:
    """The hidden world of trial ``trial`` under ``seed``: same for every planner."""
    rng = np.random.default_rng([seed, trial, 7919])
    status = graph.initial_status()
    for _ in range(max_tries):
        world: NDArray[np.bool_] = sample_blocked(graph, status, rng, 1)[0]
        if all(reachable(graph, world, at_node(s), g) for s, g in ugvs):
            return world
    raise UnsolvableError(f"no solvable world in {max_tries} draws")


class WorldPool:
    """A planner's particles: sampled worlds consistent with the belief, with distances to goals.

    Attributes:
        blocked: ``(W, K)`` bool, the sampled worlds.
        goals: the distinct goal vertices.
        dist: ``(G, W, n)`` metres from every augmented vertex to each goal in each world.
    """

    def __init__(self, graph: RoadGraph, paths: BatchedPaths, status: NDArray[np.int8],
                 ugv_pos: list[UgvPos], ugv_goal: list[int], active: list[bool], count: int,
                 rng: np.random.Generator, max_draws: int = 50,
                 previous: WorldPool | None = None) -> None:
        """Draw ``count`` worlds in which every ``active`` UGV can reach its goal.

        Worlds are drawn in growing batches until ``count`` solvable ones are found or
        ``max_draws * count`` have been tried; if some were found they are resampled with
        replacement to fill the pool, otherwise unsolvable worlds are kept (and cost
        :data:`UNREACHABLE_PENALTY`).

        ``previous``: the pool of the same mission's last decision.  On a graph with at least
        :data:`REUSE_MIN_PBPS` PBPs its distinct draws (:attr:`draws`, before any resampling) that
        agree with the new observations and are still solvable are kept and only the rest is drawn
        anew, so that where solvable worlds are rare the distinct particles accumulate.  They are exact
        draws of the new law: the belief only gained observations, no UGV became active, and each
        UGV drove to its new position over roads known open, so a world solvable now was solvable
        then (:meth:`_reusable`).
        """
        self.graph = graph
        self.goals = sorted({g for g, a in zip(ugv_goal, active, strict=True) if a}) or [ugv_goal[0]]
        gidx = {g: i for i, g in enumerate(self.goals)}
        self.goal_index = [gidx.get(g, 0) for g in ugv_goal]
        self._check = [(p, self.goal_index[i]) for i, (p, a) in enumerate(zip(ugv_pos, active,
                                                                             strict=True)) if a]
        self.status = status.copy()
        self.ugv_pos = list(ugv_pos)
        self.active = list(active)
        #: the pool's distinct independent draws (``blocked`` may resample them)
        self.draws: NDArray[np.bool_] = np.zeros((0, graph.n_pbps), dtype=bool)
        kept_b: list[NDArray[np.bool_]] = []
        have = 0
        drawn = 0
        batch = count
        if previous is not None and self._reusable(previous):
            prev = previous.draws
            agree = prev[:, status == BLOCKED].all(axis=1) & ~prev[:, status == OPEN].any(axis=1)
            rows = np.flatnonzero(agree)
            rows = rows[self._solvable(paths, prev[rows])][:count]
            kept_b.append(prev[rows])
            have = drawn = int(rows.size)
            batch = max(count - have, 16)
        self.reused = have
        # rejection by reachability alone (exactly where the distances would be infinite); the
        # distances are computed once, for the worlds kept (each world's are its own)
        while have < count and drawn < max_draws * count:
            fresh = sample_blocked(graph, status, rng, batch)
            drawn += batch
            ok = self._solvable(paths, fresh)
            kept_b.append(fresh[ok])
            have += int(ok.sum())
            # draw more at once when solvable worlds are rare
            rate = max(have / drawn, 1.0 / (4 * count))
            batch = int(min(max((count - have) / rate * 1.2, 16), 8 * count))
        if have == 0:
            # no solvable world found: keep unsolvable ones, charged UNREACHABLE_PENALTY
            blocked = fresh
        else:
            blocked = np.concatenate(kept_b)[:count]
            self.draws = blocked  # independent draws of the conditional law
            if have < count:  # i.i.d. from the same conditional law: resample with replacement
                idx = rng.integers(0, blocked.shape[0], size=count)
                blocked = blocked[idx]
        dist = paths.to_targets(blocked, self.goals)
        self.solvable_rate = have / max(drawn, 1)
        self.blocked: NDArray[np.bool_] = blocked
        self.dist: NDArray[np.float64] = dist
        # On a graph with one-way roads a UGV can drive into a part it cannot leave when a road
        # turns out blocked; that must weigh more than any detour, so the penalty grows with the map.
        self.penalty = UNREACHABLE_PENALTY
        if graph.directed:
            finite = dist[np.isfinite(dist)]
            if finite.size:
                self.penalty = max(UNREACHABLE_PENALTY, 10.0 * float(finite.max()))
        self.unknown = status == UNKNOWN

    def _reusable(self, previous: WorldPool) -> bool:
        """Whether ``previous`` is this mission's last pool and its worlds may be kept (see
        :meth:`__init__`)."""
        g = self.graph
        if (previous.graph is not g or g.n_pbps < REUSE_MIN_PBPS or not previous.draws.size
                or len(previous.active) != len(self.active)):
            return False
        old_known = previous.status != UNKNOWN
        if not (self.status[old_known] == previous.status[old_known]).all():
            return False  # a belief that lost knowledge: another mission
        closed = self.status != OPEN
        for was, now, old, new in zip(previous.active, self.active, previous.ugv_pos,
                                      self.ugv_pos, strict=True):
            if now and not was:
                return False
            if now:  # it drove from old to new over roads known open
                dist, _ = dijkstra(g, position_sources(g, old, closed), closed)
                a, b, _ = new
                if not any(v >= 0 and dist[v] < np.inf for v in (a, b)):
                    return False
        return True

    def _solvable(self, paths: BatchedPaths, fresh: NDArray[np.bool_]) -> NDArray[np.bool_]:
        """Which worlds let every active UGV reach its goal: goal by goal, only among the worlds
        still solvable, each search stopping once the UGVs' edge ends are reached."""
        ok = np.ones(fresh.shape[0], dtype=bool)
        for gi, goal in enumerate(self.goals):
            checks = [pos for pos, g in self._check if g == gi]
            idx = np.flatnonzero(ok)
            if not checks or idx.size == 0:
                continue
            need = sorted({v for a, b, _ in checks for v in (a, b) if v >= 0})
            reach = paths.reach_targets(fresh[idx], [goal], need)[0]
            good = np.ones(idx.size, dtype=bool)
            for pos in checks:
                good &= reachable_from_position(self.graph, reach, pos)
            ok[idx[~good]] = False
        return ok

    @property
    def size(self) -> int:
        """Number of particles ``W``."""
        return int(self.blocked.shape[0])

    def cost_to_go(self, ugv: int, pos: UgvPos) -> NDArray[np.float64]:
        """``(W,)`` shortest distance (metres) from ``pos`` to UGV ``ugv``'s goal in every world."""
        d = distance_from_position(self.graph, self.dist[self.goal_index[ugv]], pos)
        return np.where(np.isfinite(d), d, self.penalty)
