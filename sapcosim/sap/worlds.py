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

from sapcosim.sap.errors import UnsolvableError
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.kernels import threshold_worlds
from sapcosim.sap.paths import (
    BatchedPaths,
    dijkstra,
    distance_from_position,
    position_sources,
    reachable_from_position,
)
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos, at_node

#: Cost in metres charged to a sampled world in which a UGV cannot reach its goal at all.  Worlds
#: are resampled until solvable, so this only applies when rejection sampling gives up.
UNREACHABLE_PENALTY = 500.0
#: on graphs with one-way roads a sampled world in which a UGV is trapped costs this many times the
#: longest finite distance to a goal in the pool (at least :data:`UNREACHABLE_PENALTY`): more than
#: any route.  It was 10 until 2026-12-15; with 2, CTP on the Bad Hersfeld district (2 UGVs, every
#: hazardous road uncertain, graph simulator, seeds 0-5) drove 24.0 km on average instead of 37.8
#: km, with as many UGVs trapped (1 of 6), and SAP-LIAP was unchanged (seeds 0-3: 6.55 km, 6.59
#: km with 10)
TRAP_PENALTY_FACTOR = 2.0
#: a pool reuses the last decision's worlds on graphs with at least this many PBPs (below it every
#: decision draws afresh, as the paper's small graphs always did)
REUSE_MIN_PBPS = 64
#: on such graphs fresh rejection draws stop after this many per particle once :data:`MIN_SEEDS`
#: solvable worlds are in hand; the rest of the pool is filled by :meth:`WorldPool._mcmc_fill`
SEED_DRAWS = 4
#: solvable worlds wanted (independent draws) before the pool is filled by MCMC moves
MIN_SEEDS = 32



def sample_blocked(graph: RoadGraph, status: NDArray[np.int8], rng: np.random.Generator,
                   count: int) -> NDArray[np.bool_]:
    """``(count, K)`` worlds drawn from the belief: known PBPs fixed, unknown ones Bernoulli(p),
    one draw per hazard group (its PBPs blocked or open together)."""
    if graph.grouped:
        draws = rng.random((count, graph.n_groups))
        return threshold_worlds(draws, graph.group_p, graph.pbp_group, status)
    draws = rng.random((count, graph.n_pbps))
    return threshold_worlds(draws, graph.pbp_p, np.arange(graph.n_pbps, dtype=np.int64), status)


def distinct_rows(worlds: NDArray[np.bool_]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """``(first, inverse)``: a row index of each distinct world of ``(W, K)`` ``worlds``, and for
    each row which of them it is (``worlds[first][inverse] == worlds``); rows compared bit-packed."""
    if worlds.shape[1] == 0 or worlds.shape[0] == 0:
        n = min(worlds.shape[0], 1)
        return np.arange(n, dtype=np.intp), np.zeros(worlds.shape[0], dtype=np.intp)
    packed = np.ascontiguousarray(np.packbits(worlds, axis=1))
    keys = packed.view(np.dtype((np.void, max(packed.shape[1], 1)))).ravel()
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    return first, inverse.ravel()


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
        :data:`UNREACHABLE_PENALTY`).  On a graph with at least :data:`REUSE_MIN_PBPS` PBPs the
        draws stop after ``SEED_DRAWS * count`` once :data:`MIN_SEEDS` solvable worlds are in hand,
        and Metropolis chains started at them fill the pool (:meth:`_mcmc_fill`): where solvable
        worlds are rare (0.1-0.4% of the draws in a district with 3 UGVs) the pool holds ~1000
        distinct worlds of the conditional law instead of copies of a few hundred.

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
        prev_rows = np.zeros(0, dtype=np.int64)
        if previous is not None and self._reusable(previous):
            prev = previous.draws
            agree = prev[:, status == BLOCKED].all(axis=1) & ~prev[:, status == OPEN].any(axis=1)
            rows = np.flatnonzero(agree)
            prev_rows = rows = rows[self._solvable(paths, prev[rows])][:count]
            kept_b.append(prev[rows])
            have = drawn = int(rows.size)
            batch = max(count - have, 16)
        self.reused = have
        # rejection by reachability alone (exactly where the distances would be infinite); the
        # distances are computed once, for the worlds kept (each world's are its own)
        large = graph.n_pbps >= REUSE_MIN_PBPS
        while have < count and drawn < max_draws * count:
            if large and have >= MIN_SEEDS and drawn >= SEED_DRAWS * count:
                break
            fresh = sample_blocked(graph, status, rng, batch)
            drawn += batch
            ok = self._solvable(paths, fresh)
            kept_b.append(fresh[ok])
            have += int(ok.sum())
            # draw more at once when solvable worlds are rare
            rate = max(have / drawn, 1.0 / (4 * count))
            batch = int(min(max((count - have) / rate * 1.2, 16), 8 * count))
        #: distances of :attr:`draws` (``(G, D, n)``), kept for the next decision's pool
        self.draw_dist: NDArray[np.float64] = np.zeros((len(self.goals), 0, graph.n))
        if have == 0:
            # no solvable world found: keep unsolvable ones, charged UNREACHABLE_PENALTY
            blocked = fresh
            dist = self._distances(paths, blocked)
        else:
            blocked = np.concatenate(kept_b)[:count]
            #: share of the fresh draws that were solvable (reused worlds count as drawn)
            self.solvable_rate = have / max(drawn, 1)
            # only the independent draws are kept for the next decision: chain states handed on
            # as seeds would make every later pool descend from a few ancestors (its empirical law
            # drifts from the belief even though each world is marginally a draw of it)
            self.draws = blocked
            n_draws = int(blocked.shape[0])
            if large and have < count:
                blocked = self._mcmc_fill(paths, blocked, count, rng)
                have = int(blocked.shape[0])
            dist = self._distances(paths, blocked, previous, prev_rows)
            self.draw_dist = dist[:, :n_draws]
            if have < count:  # i.i.d. from the same conditional law: resample with replacement
                idx = rng.integers(0, blocked.shape[0], size=count)
                blocked = blocked[idx]
                dist = dist[:, idx]
        if have == 0:
            self.solvable_rate = 0.0
        self.blocked: NDArray[np.bool_] = blocked
        self.dist: NDArray[np.float64] = dist
        # On a graph with one-way roads a UGV can drive into a part it cannot leave when a road
        # turns out blocked; that must weigh more than any detour, so the penalty grows with the map
        # (TRAP_PENALTY_FACTOR times the longest cost-to-go in the pool).
        self.penalty = UNREACHABLE_PENALTY
        if graph.directed:
            finite = dist[np.isfinite(dist)]
            if finite.size:
                self.penalty = max(UNREACHABLE_PENALTY, TRAP_PENALTY_FACTOR * float(finite.max()))
        self.unknown = status == UNKNOWN

    def _distances(self, paths: BatchedPaths, blocked: NDArray[np.bool_],
                   previous: WorldPool | None = None,
                   rows: NDArray[np.int64] | None = None) -> NDArray[np.float64]:
        """``(G, W, n)`` metres to the goals in each world of ``blocked``.

        A world's distances depend on the world alone: the first ``len(rows)`` worlds, which are
        ``previous.draws[rows]``, take ``previous``'s distances to the goals it shared; the others
        are searched once per distinct world.
        """
        n_w = blocked.shape[0]
        out = np.empty((len(self.goals), n_w, self.graph.n))
        start = 0 if rows is None or previous is None else int(rows.size)
        shared = {g: i for i, g in enumerate(previous.goals)} if start and previous else {}
        old_gi = [gi for gi, g in enumerate(self.goals) if g in shared]
        new_gi = [gi for gi, g in enumerate(self.goals) if g not in shared]
        for gi in old_gi:
            out[gi, :start] = previous.draw_dist[shared[self.goals[gi]]][rows]  # type: ignore[union-attr]
        groups = [(old_gi, start), (new_gi, 0)]
        for gis, lo in groups:
            if not gis or lo >= n_w:
                continue
            part = blocked[lo:]
            goals = [self.goals[gi] for gi in gis]
            first, inverse = distinct_rows(part)
            if first.size == part.shape[0]:
                out[gis, lo:] = paths.to_targets(part, goals)
            else:
                out[gis, lo:] = paths.to_targets(part[first], goals)[:, inverse]
        return out

    def _mcmc_fill(self, paths: BatchedPaths, seeds: NDArray[np.bool_], count: int,
                   rng: np.random.Generator, max_steps: int = 8) -> NDArray[np.bool_]:
        """Grow ``seeds`` (draws of the conditional law) to ``count`` worlds by Metropolis chains.

        One chain per missing world starts at a seed chosen uniformly.  A step proposes to redraw
        a random subset of the unknown hazard groups (each with probability ``q``) from their
        prior; it moves iff the proposed world is solvable, else the chain stays.  The proposal is
        reversible with respect to the prior, so for the law "prior conditioned on solvable" the
        Metropolis acceptance ratio is exactly that indicator: a chain started at a draw of the law
        stays distributed by it, and each chain's final state is again a draw of it (correlated with
        its seed, where resampling with replacement would copy it).  The chains step until nine in
        ten have moved at least once, or ``max_steps``; ``q`` adapts between steps towards an
        acceptance of about one half.
        """
        g = self.graph
        unknown_groups = np.unique(g.pbp_group[self.status == UNKNOWN]) if g.grouped else \
            np.flatnonzero(self.status == UNKNOWN)
        n = count - int(seeds.shape[0])
        if unknown_groups.size == 0 or n <= 0:
            return seeds
        n_groups = g.n_groups if g.grouped else g.n_pbps
        chains = seeds[rng.integers(0, seeds.shape[0], size=n)]
        moved = np.zeros(n, dtype=bool)
        q = min(1.0, 8.0 / unknown_groups.size)
        for _ in range(max_steps):
            redraw = np.zeros((n, n_groups), dtype=bool)
            redraw[:, unknown_groups] = rng.random((n, unknown_groups.size)) < q
            mask = redraw[:, g.pbp_group] if g.grouped else redraw
            proposal = np.where(mask, sample_blocked(g, self.status, rng, n), chains)
            ok = self._solvable(paths, proposal) & mask.any(axis=1)
            chains[ok] = proposal[ok]
            moved |= ok
            if moved.mean() >= 0.9:
                break
            rate = float(ok.mean())
            q = min(1.0, q * 2.0) if rate > 0.7 else (q / 2.0 if rate < 0.3 else q)
        return np.concatenate([seeds, chains])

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
        still solvable, each search stopping once the UGVs' edge ends are reached (one UGV: once
        the walks from it and from its goal meet, or either runs out)."""
        ok = np.ones(fresh.shape[0], dtype=bool)
        for gi, goal in enumerate(self.goals):
            checks = [pos for pos, g in self._check if g == gi]
            idx = np.flatnonzero(ok)
            if not checks or idx.size == 0:
                continue
            if len(checks) == 1:  # a walk from each end, which stops where either runs out
                good = paths.position_reaches(fresh[idx], checks[0], goal)
            else:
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
