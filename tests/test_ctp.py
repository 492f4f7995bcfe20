"""The POMCP CTP planner held to account by the exact solver on the same worlds."""

import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.exact import clairvoyant_cost
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.planners import CTPPlanner, ExactPlanner, OptimisticPlanner
from sapcosim.sap.scenario import Edge
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.stats import mean_ci95
from sapcosim.sap.worlds import trial_world
from tests.helpers import load, two_routes


def paired_costs(scn, g, planner, trials, seed=0):
    exact = ExactPlanner(g, *scn.ugvs[0])
    a, b = [], []
    for t in range(trials):
        world = trial_world(g, scn.ugvs, seed, t)
        a.append(run_trial(g, exact, world, scn.ugvs, [], np.random.default_rng([seed, t])).cost)
        b.append(run_trial(g, planner, world, scn.ugvs, [],
                           np.random.default_rng([seed, t, 1])).cost)
    return exact.value, np.array(a), np.array(b)


def test_two_routes_ctp_tries_the_gamble():
    scn, g = two_routes()
    value, ex, ctp = paired_costs(scn, g, CTPPlanner(g, MCTSConfig(rollouts=300)), 60)
    assert value == pytest.approx(25.0)
    assert np.allclose(ex, ctp)  # same decisions as the optimum, world by world


def small_town(seed: int, uncertain: int):
    """A dense town with only ``uncertain`` roads left uncertain (exact solver size)."""
    scn = generate("random", seed)
    keep = set(np.random.default_rng(seed).choice(len(scn.edges), uncertain, replace=False))
    edges = [e if i in keep else Edge(e.u, e.v, e.length, 0.0) for i, e in enumerate(scn.edges)]
    scn2 = type(scn)(scn.name, scn.node_ids, scn.xy, edges, scn.ugvs, [])
    return scn2, build_graph(scn2)


CASES = [("small-14.json", None), ("small-23.json", None), ("small-24.json", None),
         ("small-28.json", None), ("town", (4, 9)), ("town", (7, 10))]


@pytest.mark.parametrize("name, town", CASES)
def test_ctp_within_3_percent_of_exact(name, town):
    scn, g = load(name) if town is None else small_town(*town)
    n_unc = int(((g.pbp_p > 0) & (g.pbp_p < 1)).sum())
    assert 6 <= n_unc <= 10
    value, ex, ctp = paired_costs(scn, g, CTPPlanner(g, MCTSConfig(rollouts=1000)), 120)
    gap, ci = mean_ci95(ctp - ex)
    # the exact policy's mean on these worlds agrees with its expectation
    m, ci_ex = mean_ci95(ex)
    assert abs(m - value) <= 2.5 * ci_ex + 1e-9
    assert gap <= 0.03 * value, f"CTP {ctp.mean():.1f} vs exact {ex.mean():.1f} (+-{ci:.1f})"


@pytest.mark.parametrize("name", ["small-14.json", "small-24.json"])
def test_no_planner_beats_the_clairvoyant_bound(name):
    scn, g = load(name)
    bound = clairvoyant_cost(g, *scn.ugvs[0])
    for planner in (CTPPlanner(g, MCTSConfig(rollouts=300)), OptimisticPlanner(g)):
        costs = [run_trial(g, planner, trial_world(g, scn.ugvs, 5, t), scn.ugvs, [],
                           np.random.default_rng(t)).cost for t in range(80)]
        m, ci = mean_ci95(costs)
        assert m >= bound - ci, planner.name


def test_ctp_beats_optimistic_on_average():
    scn, g = load("small-24.json")
    ctp, opt = CTPPlanner(g, MCTSConfig(rollouts=500)), OptimisticPlanner(g)
    worlds = [trial_world(g, scn.ugvs, 2, t) for t in range(60)]
    c = [run_trial(g, ctp, w, scn.ugvs, [], np.random.default_rng(i)).cost
         for i, w in enumerate(worlds)]
    o = [run_trial(g, opt, w, scn.ugvs, [], np.random.default_rng(i)).cost
         for i, w in enumerate(worlds)]
    assert np.mean(c) < np.mean(o)


@pytest.mark.parametrize("env", ["bridges", "islands", "random"])
def test_several_ugvs_complete(env):
    scn = generate(env, 1, n_ugvs=3, n_uavs=0)
    g = build_graph(scn)
    res = run_trial(g, CTPPlanner(g, MCTSConfig(rollouts=150)), trial_world(g, scn.ugvs, 0, 0),
                    scn.ugvs, [], np.random.default_rng(0))
    assert res.reached and len(res.cost_per_ugv) == 3 and all(c > 0 for c in res.cost_per_ugv)


def test_spread_scaled_exploration():
    """``ucb_scale="spread"``: the exploration constant is a fraction of the standard deviation of
    the team's cost-to-go over the particles.  On the two routes that cost is 10 m where the direct
    road is open and 30 m where it is blocked, so the deviation is 20 sqrt(q (1 - q)) for a share q
    of blocked particles; the planner still takes the optimal gamble world by world."""
    scn, g = two_routes()
    cfg = MCTSConfig(rollouts=300, ucb_scale="spread")
    planner = CTPPlanner(g, cfg)
    value, ex, ctp = paired_costs(scn, g, planner, 60)
    assert value == pytest.approx(25.0)
    assert np.allclose(ex, ctp)
    planner.decide(initial_state(g, scn.ugvs, []), np.random.default_rng(0))
    q = float(planner.mcts.pool.blocked[:, 0].mean())
    assert 0.3 < q < 0.7
    assert planner.mcts.c_ucb == pytest.approx(cfg.exploration * 20.0 * np.sqrt(q * (1.0 - q)))
