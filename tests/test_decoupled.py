"""Decoupled team planning (sap.decoupled): one tree per UGV, the UAVs' root targets for the team,
and the paper's joint tree kept as ``MCTSConfig(team="joint")``."""

from typing import Any

import numpy as np
import pytest

from sapcosim.cosim.batch import _differences
from sapcosim.cosim.batch_config import ConfigError, load_config
from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.decoupled import sub_state, vote_by_visits
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS, below, visit_shares
from sapcosim.sap.planners import CTPPlanner, SAPPlanner
from sapcosim.sap.pruning import (
    dap_scores,
    flight_distance,
    iap_scores,
    team_value_change,
    top_k,
)
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.worlds import trial_world


def _two_choices():
    """Two UGVs, each between an uncertain short road and a certain detour: UGV 0's short road
    (10 m) is almost surely open (p 0.05) beside a 40 m detour, UGV 1's (10 m) almost surely
    blocked (p 0.95) beside a 12 m detour."""
    nodes = [{"id": k, "x": x, "y": y} for k, x, y in
             (("s0", 0, 0), ("g0", 10, 0), ("m0", 5, -15),
              ("s1", 0, 100), ("g1", 10, 100), ("m1", 5, 103))]
    edges = [{"u": "s0", "v": "g0", "p": 0.05}, {"u": "s0", "v": "m0", "length": 20.0},
             {"u": "m0", "v": "g0", "length": 20.0},
             {"u": "s1", "v": "g1", "p": 0.95}, {"u": "s1", "v": "m1", "length": 6.0},
             {"u": "m1", "v": "g1", "length": 6.0},
             {"u": "g0", "v": "s1", "length": 100.0}]  # (one connected map)
    scn = scenario_from_dict({"nodes": nodes, "edges": edges,
                              "ugvs": [{"start": "s0", "goal": "g0"},
                                       {"start": "s1", "goal": "g1"}],
                              "uavs": [{"start": "s0"}]})
    return scn, build_graph(scn)


def test_sub_state_keeps_one_ugv_and_every_uav():
    _, g = _two_choices()
    st = initial_state(g, [(0, 1), (3, 4)], [0, 3])
    sub = sub_state(st, 1)
    assert sub.ugv_pos == [st.ugv_pos[1]] and sub.ugv_goal == [4] and sub.ugv_done == [False]
    assert sub.uav_xy == st.uav_xy and np.array_equal(sub.status, st.status)
    sub.status[0] = 2
    assert st.status[0] == 0  # a copy


def test_each_ugv_gets_its_own_right_route():
    scn, g = _two_choices()
    st = initial_state(g, scn.ugvs, [])
    dec = CTPPlanner(g, MCTSConfig(rollouts=300)).decide(st, np.random.default_rng(0))
    n = g.n_vertices
    # UGV 0 drives towards its short road's PBP; UGV 1 takes its certain detour over m1
    assert dec.ugv_routes[0][1] >= n
    assert dec.ugv_routes[1][:2] == [3, 5]
    assert dec.info["tree_nodes"] > 2 and dec.uav_targets == []


def test_the_joint_variant_is_the_papers_single_tree():
    scn, g = _two_choices()
    st = initial_state(g, scn.ugvs, [])
    cfg = MCTSConfig(rollouts=200, team="joint")
    dec = CTPPlanner(g, cfg).decide(st, np.random.default_rng(3))
    ref = TeamMCTS(g, cfg).plan(st, np.random.default_rng(3))
    assert dec.ugv_routes == ref.ugv_routes and dec.info == ref.info
    with pytest.raises(ValueError, match="team planning"):
        TeamMCTS(g, MCTSConfig(team="both"))


def test_the_uavs_root_target_is_the_teams_iap_top_one():
    scn = generate("bridges", 4, 2, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    cfg = MCTSConfig(rollouts=150)
    planner = SAPPlanner(g, cfg, "iap", iap_samples=300)
    dec = planner.decide(st, np.random.default_rng(11))
    # the team value change draws the same worlds, UGV by UGV, from the same generator
    vc = team_value_change(g, st, np.random.default_rng(11), 300, planner.mcts.paths)
    dist = flight_distance(g, st, 0)
    expected = top_k(iap_scores(g, st, 0, vc, cfg.speeds.uav_mps, dist), st.status, frozenset(),
                     1, dist)
    assert dec.uav_targets == expected and len(expected) == 1
    assert all(r is not None for r in dec.ugv_routes) and dec.ap_time_s > 0.0


def _root_uav_candidates(planner: SAPPlanner) -> list[list[Any]]:
    """Each UGV tree's candidates for UAV 0 at its root (the tree's first choice)."""
    out = []
    for _, tree in sorted(planner.team.trees.items()):
        first = tree.last_root.first_choice
        assert first is not None
        out.append(list(first.actions))
    return out


@pytest.mark.parametrize("pruning", ["iap", "dap"])
def test_every_ugvs_tree_expects_of_the_uav_what_the_team_root_does(pruning):
    """Inside UGV i's tree the UAV is scored as at the team's root (the team value change; DAP over
    UGV i and its teammates where they are), so every tree's root candidate for the UAV is the
    team's top-1, the target the UAV is sent to."""
    scn = generate("islands", 3, 2, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    # (top-1 pruning, the paper's: one candidate per tree level)
    planner = SAPPlanner(g, MCTSConfig(rollouts=120, uav_widening=0.0), pruning, iap_samples=300)
    dec = planner.decide(st, np.random.default_rng(5))
    if pruning == "dap":
        expected = top_k(dap_scores(g, st), st.status, frozenset(), 1)
    else:
        vc = team_value_change(g, st, np.random.default_rng(5), 300, planner.mcts.paths)
        dist = flight_distance(g, st, 0)
        expected = top_k(iap_scores(g, st, 0, vc, MCTSConfig().speeds.uav_mps, dist), st.status,
                         frozenset(), 1, dist)
    assert dec.uav_targets == expected
    assert _root_uav_candidates(planner) == [expected, expected]
    assert planner._dap_others == []  # (only while the trees search)


def test_dap_in_a_tree_sums_the_team_as_the_root_does():
    """A tree's UGV among its teammates where the search began: the same distances, added in the
    same (team) order, so the scores are equal to the last bit."""
    scn = generate("random", 1, 3, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    full = dap_scores(g, st)
    for i in range(3):
        team = [p if j != i else None for j, p in enumerate(st.ugv_pos)]
        assert np.array_equal(dap_scores(g, sub_state(st, i), team=team), full)
    pxy = g.xy[g.n_vertices:]
    x0, y0 = g.xy[scn.ugvs[0][0]]
    assert dap_scores(g, sub_state(st, 0)) == pytest.approx(1.0 / np.hypot(pxy[:, 0] - x0,
                                                                           pxy[:, 1] - y0))


def test_the_uavs_root_target_has_the_most_tree_visits():
    assert vote_by_visits([4, 7, 9], [{4: 0.5, 7: 0.3}, {7: 0.4, 9: 0.2}]) == 7  # 0.7
    assert vote_by_visits([4, 7], [{4: 0.5}, {7: 0.5}]) == 4  # a tie: the earlier candidate
    assert vote_by_visits([4, 7], [{3: 1.0}]) == 4  # no visits for either: the first
    assert vote_by_visits([], [{1: 1.0}]) is None


def test_visit_shares_follow_the_returned_joint_action():
    scn = generate("bridges", 1, 1, 2)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    planner = SAPPlanner(g, MCTSConfig(rollouts=200), "none")
    dec = planner.decide(st, np.random.default_rng(2))
    choice = planner.mcts.last_root.first_choice
    for u in range(2):
        share = visit_shares(choice)
        assert choice is not None and sum(share.values()) == pytest.approx(1.0)
        best = max(range(len(choice.n)), key=lambda j: (choice.n[j], -choice.q[j]))
        assert choice.actions[best] == dec.uav_targets[u]
        choice = below(choice, dec.uav_targets[u])
    assert visit_shares(None) == {} and below(None, 3) is None


def test_several_candidates_two_uavs_the_team_votes_uav_by_uav():
    """Unpruned SAP, 2 UGVs, 2 UAVs: UAV 0 goes where the trees' summed visit shares are largest;
    UAV 1 by the trees' shares under UAV 0's target.  Trees whose UAVs have several actions run
    every rollout (their shares are read)."""
    scn = generate("islands", 1, 2, 2)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    planner = SAPPlanner(g, MCTSConfig(rollouts=150), "none")
    dec = planner.decide(st, np.random.default_rng(4))
    trees = [t for _, t in sorted(planner.team.trees.items())]
    assert all(t.rollouts_run == 150 for t in trees)
    firsts = [t.last_root.first_choice for t in trees]
    unknown = [int(k) for k in np.flatnonzero(st.status == 0)]
    groups = {int(g.pbp_group[k]) for k in unknown} if g.grouped else set(unknown)
    assert len(groups) > 2  # several candidates
    total0: dict[int, float] = {}
    for c in firsts:
        for k, v in visit_shares(c).items():
            total0[k] = total0.get(k, 0.0) + v
    assert dec.uav_targets[0] == max(total0, key=lambda k: total0[k])
    seconds = [below(c, dec.uav_targets[0]) for c in firsts]
    total1: dict[int, float] = {}
    for c in seconds:
        for k, v in visit_shares(c).items():
            total1[k] = total1.get(k, 0.0) + v
    if total1:
        assert dec.uav_targets[1] == max(total1, key=lambda k: total1[k])


def test_a_decoupled_team_mission_arrives_and_repeats():
    scn = generate("islands", 2, 3, 2)
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, 2, 0)
    runs = []
    for _ in range(2):
        planner = SAPPlanner(g, MCTSConfig(rollouts=60), "dap")
        res = run_trial(g, planner, world, scn.ugvs, scn.uavs, np.random.default_rng(5))
        runs.append(res)
    assert runs[0].reached and runs[0].cost_per_ugv == runs[1].cost_per_ugv
    assert len(runs[0].cost_per_ugv) == 3


def test_batch_team_planning_is_a_checked_setting(tmp_path):
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[2, 1]]\nteam_planning = "joint"\n'
                        '[[environments]]\nfamily = "bridges"\n')
    assert load_config(cfg_file).team_planning == "joint"
    cfg_file.write_text(cfg_file.read_text().replace('"joint"', '"shared"'))
    with pytest.raises(ConfigError, match="team_planning"):
        load_config(cfg_file)
    # a folder from before the setting was planned by the joint tree
    old = {"top_k": 1, "uav_speed_ratio": 3.0, "environments": {}}
    new = dict(old, team_planning="decoupled")
    assert _differences(old, new) == ["team_planning ('joint' -> 'decoupled')"]
    assert _differences(old, dict(old, team_planning="joint")) == []
