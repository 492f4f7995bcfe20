"""Fleets larger than the unknown roads: each UAV takes one unknown hazard group, so the UAVs past
their number have nothing to fly to; the search leaves them out and decides as without them."""

from __future__ import annotations

import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import OPEN, UNKNOWN


def _state_with_unknown(env: str, left: int, uavs: int):
    scn = generate(env, 3, 1, uavs)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    unknown = np.flatnonzero(st.status == UNKNOWN)
    st.status[unknown[left:]] = OPEN  # (all but ``left`` PBPs known open)
    return scn, g, st


@pytest.mark.parametrize("planner", ["sap", "sap-dap", "sap-iap"])
def test_uavs_past_the_unknown_roads_hold_and_change_nothing(planner: str) -> None:
    scn, g, st = _state_with_unknown("bridges", 3, 3)
    big = st.copy()
    big.uav_xy = st.uav_xy + [st.uav_xy[0]] * 5  # 8 UAVs for 3 unknown PBPs
    decisions = []
    for state in (st, big):
        pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=300))
        assert pl.mcts.uav_levels(state) == 3  # type: ignore[attr-defined]
        decisions.append(pl.decide(state, np.random.default_rng(5)))
    small, large = decisions
    assert large.ugv_routes == small.ugv_routes
    assert large.uav_targets == small.uav_targets + [None] * 5
    assert sum(t is not None for t in large.uav_targets) == 3


def test_a_shared_hazard_is_one_target_for_the_fleet() -> None:
    """Two roads of one hazard (a divided road): one UAV observes both, so one UAV chooses."""
    doc = {"nodes": [{"id": "S", "x": 0, "y": 0}, {"id": "G", "x": 200, "y": 0},
                     {"id": "X", "x": 0, "y": 10}, {"id": "Y", "x": 100, "y": -300}],
           "edges": [{"u": "S", "v": "G", "p": 0.5, "hazard": "flood"},
                     {"u": "S", "v": "X", "length": 10},
                     {"u": "X", "v": "G", "p": 0.5, "hazard": "flood"},
                     {"u": "S", "v": "Y", "length": 250}, {"u": "Y", "v": "G", "length": 250}],
           "ugvs": [{"start": "S", "goal": "G"}],
           "uavs": [{"start": "X"}, {"start": "X"}, {"start": "S"}]}
    scn = scenario_from_dict(doc)
    g = build_graph(scn)
    assert g.n_pbps == 2 and g.grouped
    pl = make_planner("sap-dap", g, scn.ugvs, MCTSConfig(rollouts=100))
    st = initial_state(g, scn.ugvs, scn.uavs)
    assert pl.mcts.uav_levels(st) == 1  # type: ignore[attr-defined]
    targets = pl.decide(st, np.random.default_rng(0)).uav_targets
    assert sum(t is not None for t in targets) == 1 and targets[1:] == [None, None]


def test_a_search_given_other_candidates_asks_every_uav() -> None:
    """Only the pruned planners' candidates give each UAV a group while one is left: a search
    given others (here UAV 0 has none, UAV 1 the one unknown PBP) keeps every UAV's choice."""
    from sapcosim.sap.mcts import TeamMCTS

    _, g, st = _state_with_unknown("bridges", 1, 2)
    last = int(np.flatnonzero(st.status == UNKNOWN)[0])

    def candidates(state, uav, taken):
        return [] if uav == 0 else [k for k in [last] if state.status[k] == UNKNOWN]

    tree = TeamMCTS(g, MCTSConfig(rollouts=100), candidates)
    assert tree.uav_levels(st) == 2
    assert tree.plan(st, np.random.default_rng(0)).uav_targets == [None, last]
