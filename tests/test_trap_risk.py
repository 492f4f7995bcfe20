"""A limit on the chance of a trap a UGV's next action may add (``MCTSConfig.max_trap_risk``)."""

from __future__ import annotations

import numpy as np
import pytest

from sapcosim.sap.belief import initial_state
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.planners import CTPPlanner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial

P_BLOCKED = 0.05


def pocket():
    """s -> k one-way (10 m) into a pocket whose one way out, k-g (10 m), is blocked with
    chance 0.05, beside the certain detour s-m-g (60 + 60 m).  Into the pocket is 44.75 m
    expected with the search's 500 m penalty for the trap: CTP gambles on it."""
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "k", "x": 10, "y": 0},
                  {"id": "g", "x": 20, "y": 0}, {"id": "m", "x": 10, "y": -58}],
        "edges": [{"u": "s", "v": "k", "length": 10, "oneway": True},
                  {"u": "k", "v": "g", "length": 10, "p": P_BLOCKED},
                  {"u": "s", "v": "m", "length": 60}, {"u": "m", "v": "g", "length": 60}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    return scn, build_graph(scn)


def first_route(limit: float | None):
    scn, g = pocket()
    planner = CTPPlanner(g, MCTSConfig(rollouts=300, max_trap_risk=limit))
    state = initial_state(g, scn.ugvs, [])
    dec = planner.decide(state, np.random.default_rng(0))
    return scn, g, planner, dec.ugv_routes[0]


def test_without_a_limit_ctp_takes_the_pocket_and_with_one_it_does_not():
    scn, g, planner, route = first_route(None)
    s, k, m = (scn.node_ids.index(v) for v in "skm")
    node = g.pbp_node(0)
    assert route == [s, k, node]  # the gamble: 5% of a trap
    assert planner.mcts.trap_pruned == 0
    _, _, planner, route = first_route(0.01)
    assert route[:2] == [s, m]  # the detour, the only action within 1% of the least risk
    assert planner.mcts.trap_pruned == 1
    # a limit above the pocket's risk leaves it in
    _, _, planner, route = first_route(0.2)
    assert route == [s, k, node] and planner.mcts.trap_pruned == 0


def test_the_risk_of_an_action_is_its_share_of_trapping_worlds():
    _, g, planner, _ = first_route(0.01)
    tree = planner.mcts
    root = tree.last_root
    acts = tree._macro_memo[next(iter(tree._macro_memo))]  # the root's actions, unfiltered
    risks = {a.target: tree._trap_risk(root, 0, a) for a in acts}
    blocked_share = float(tree.pool.blocked[:, 0].mean())
    assert risks[g.pbp_node(0)] == pytest.approx(blocked_share) and 0 < blocked_share < 0.15
    assert risks[2] == 0.0  # the goal


@pytest.mark.parametrize("blocked", [False, True])
def test_a_mission_with_the_limit_is_never_trapped(blocked):
    scn, g = pocket()
    world = np.array([blocked])
    for limit, cost in ((0.01, 120.0), (None, 20.0)):
        res = run_trial(g, CTPPlanner(g, MCTSConfig(rollouts=300, max_trap_risk=limit)), world,
                        scn.ugvs, [], np.random.default_rng(1))
        if limit is None and blocked:
            assert not res.reached  # trapped in the pocket
        else:
            assert res.reached and res.cost == pytest.approx(cost)
