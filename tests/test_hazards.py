"""Shared hazards (the carriageways of a divided road) and PBPs on one-way roads, at exact values.

The two-street graph: S and G 200 m apart by street 1 (S-G, PBP at 100 m) and by street 2 (S-X
10 m, X-G 200 m, PBP 100 m from X), both p = 0.5, and a certain detour S-Y-G of 500 m.

- One hazard for both streets: try street 1; blocked (0.5) -> back to S, street 2 is known
  blocked, detour: ``100 + 0.5 * 100 + 0.5 * (100 + 500) = 450``; clairvoyant ``0.5 * 200 +
  0.5 * 500 = 350``.
- Independent streets: after street 1 is blocked, street 2 from S is worth
  ``0.5 * (110 + 100) + 0.5 * (110 + 110 + 500) = 465`` against the detour's 500, so
  ``100 + 0.5 * 100 + 0.5 * (100 + 465) = 432.5`` (street 2 first: 440); clairvoyant
  ``0.5 * 200 + 0.25 * 210 + 0.25 * 500 = 277.5``.
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sapcosim.cosim.mission import Mission
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import read_net
from sapcosim.sap.belief import TeamState
from sapcosim.sap.errors import ScenarioError
from sapcosim.sap.exact import ExactCTP, clairvoyant_cost, exact_values
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.pruning import value_change
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import OPEN, at_node
from sapcosim.sap.worlds import sample_blocked


def two_streets(shared: bool) -> dict[str, Any]:
    """The two-street graph of the module docstring (lengths in metres)."""
    hazard = {"hazard": "flood"} if shared else {}
    return {
        "nodes": [{"id": "S", "x": 0, "y": 0}, {"id": "G", "x": 200, "y": 0},
                  {"id": "X", "x": 0, "y": 10}, {"id": "Y", "x": 0, "y": -10}],
        "edges": [{"u": "S", "v": "G", "p": 0.5, "length": 200} | hazard,
                  {"u": "S", "v": "X", "length": 10},
                  {"u": "X", "v": "G", "p": 0.5, "length": 200} | hazard,
                  {"u": "S", "v": "Y", "length": 10},
                  {"u": "Y", "v": "G", "length": 490}],
        "ugvs": [{"start": "S", "goal": "G"}],
    }


def one_way_street(p: float = 0.5) -> dict[str, Any]:
    """S -> G one-way, 200 m, PBP at 100 m; certain two-way detour S-Y-G of 500 m."""
    return {
        "nodes": [{"id": "S", "x": 0, "y": 0}, {"id": "G", "x": 200, "y": 0},
                  {"id": "Y", "x": 0, "y": -10}],
        "edges": [{"u": "S", "v": "G", "p": p, "length": 200, "oneway": True},
                  {"u": "S", "v": "Y", "length": 10},
                  {"u": "Y", "v": "G", "length": 490}],
        "ugvs": [{"start": "S", "goal": "G"}],
    }


def test_shared_hazard_exact_values() -> None:
    shared = build_graph(scenario_from_dict(two_streets(True)))
    alone = build_graph(scenario_from_dict(two_streets(False)))
    assert shared.n_pbps == 2 and shared.n_groups == 1 and shared.mates(1) == [0, 1]
    assert alone.n_groups == 2 and not alone.grouped
    s, g = 0, 1
    assert exact_values(shared, s, g) == pytest.approx({"exact_ctp": 450.0, "clairvoyant": 350.0})
    assert exact_values(alone, s, g) == pytest.approx({"exact_ctp": 432.5, "clairvoyant": 277.5})
    # the optimal first move is street 1 either way
    exact = ExactCTP(shared, g)
    assert exact.value(s) == pytest.approx(450.0)
    assert exact.best_action(s, shared.initial_status()) == (shared.pbp_node(0), s)


def test_shared_hazard_worlds_and_observations() -> None:
    g = build_graph(scenario_from_dict(two_streets(True)))
    worlds = sample_blocked(g, g.initial_status(), np.random.default_rng(0), 2000)
    assert (worlds[:, 0] == worlds[:, 1]).all()
    assert 0.45 < worlds[:, 0].mean() < 0.55
    status = g.initial_status()
    status[0] = OPEN  # a known PBP fixes its mates in the samples too (the belief is consistent)
    status[1] = OPEN
    assert not sample_blocked(g, status, np.random.default_rng(1), 50).any()


@pytest.mark.parametrize("planner", ["ctp", "sap-iap"])
def test_blocked_shared_hazard_is_learnt_once(planner: str) -> None:
    scn = scenario_from_dict(two_streets(True) | {"uavs": []})
    g = build_graph(scn)
    plan = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=300))
    world = np.array([True, True])
    res = run_trial(g, plan, world, scn.ugvs, [], np.random.default_rng(3), record_events=True)
    assert res.reached
    # to the PBP of street 1, back to S, then the detour: both streets learnt blocked at once
    assert res.cost == pytest.approx(100 + 100 + 500)
    assert [k for k, _ in res.events[0].revealed] == [0, 1]


def test_value_change_of_a_group_is_the_groups() -> None:
    g = build_graph(scenario_from_dict(two_streets(True)))
    vc = value_change(g, g.initial_status(), at_node(0), 1, np.random.default_rng(0), 4000)
    # V(b | flood) = 500, V(b | no flood) = 200: v_c = 300 for both PBPs of the group
    assert vc[0] == pytest.approx(300.0) and vc[1] == pytest.approx(300.0)


def test_one_way_pbp_exact_values_and_reversal() -> None:
    scn = scenario_from_dict(one_way_street())
    g = build_graph(scn)
    assert g.directed and g.entries(0) == [0]
    # reversing to S costs the same 100 m as a turn-back: 100 + 0.5 * 100 + 0.5 * (100 + 500)
    assert ExactCTP(g, 1).value(0) == pytest.approx(450.0)
    assert clairvoyant_cost(g, 0, 1) == pytest.approx(350.0)
    plan = make_planner("ctp", g, scn.ugvs, MCTSConfig(rollouts=300))
    res = run_trial(g, plan, np.array([True]), scn.ugvs, [], np.random.default_rng(0),
                    record_events=True)
    assert res.reached and res.cost == pytest.approx(700.0)
    assert res.events[0].ugv_pos[0] == (0, g.pbp_node(0), 100.0)  # stopped at the PBP, S side


def test_one_way_pbp_cannot_be_approached_from_its_end() -> None:
    data = one_way_street()
    data["ugvs"] = [{"start": "G", "goal": "S"}]  # against the one-way street: only the detour
    scn = scenario_from_dict(data)
    g = build_graph(scn)
    assert ExactCTP(g, 0).value(1) == pytest.approx(500.0)
    plan = make_planner("ctp", g, scn.ugvs, MCTSConfig(rollouts=200))
    res = run_trial(g, plan, np.array([False]), scn.ugvs, [], np.random.default_rng(0))
    assert res.reached and res.cost == pytest.approx(500.0)


def test_scenario_hazard_key_round_trip_and_errors() -> None:
    scn = scenario_from_dict(two_streets(True))
    again = scenario_from_dict(scn.to_dict())
    assert [e.hazard for e in again.edges] == ["flood", "", "flood", "", ""]
    bad = two_streets(True)
    bad["edges"][2]["p"] = 0.3
    with pytest.raises(ScenarioError, match=r"hazard 'flood' has p=0\.3 here but p=0\.5"):
        scenario_from_dict(bad)
    certain = two_streets(True)
    certain["edges"][1]["hazard"] = "flood"
    with pytest.raises(ScenarioError, match="needs p > 0"):
        scenario_from_dict(certain)
    wrong = two_streets(True)
    wrong["edges"][0]["hazard"] = 3
    with pytest.raises(ScenarioError, match="hazard must be a string"):
        scenario_from_dict(wrong)


def test_drone_candidates_one_per_group() -> None:
    scn = scenario_from_dict(two_streets(True) | {"uavs": [{"start": "X"}]})
    g = build_graph(scn)
    plan = make_planner("sap", g, scn.ugvs, MCTSConfig(rollouts=50))
    st = TeamState(g.initial_status(), [at_node(0)], [1], [False], [(0.0, 10.0)])
    cands = plan._candidates(st, 0, frozenset())  # type: ignore[attr-defined]
    assert cands == [1]  # street 2's PBP is nearer to the UAV over X
    assert plan._candidates(st, 0, frozenset({0})) == []  # type: ignore[attr-defined]


@pytest.mark.parametrize("planner", ["sap-dap", "sap-iap"])
def test_widened_drone_candidates_one_per_group(planner: str) -> None:
    """Widened pruned planners rank one PBP per hazard group (the group's best), and none of a
    group another UAV flies to."""
    scn = scenario_from_dict(two_streets(True) | {"uavs": [{"start": "X"}]})
    g = build_graph(scn)
    plan = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=50, uav_widening=0.5))
    st = TeamState(g.initial_status(), [at_node(0)], [1], [False], [(0.0, 10.0)])
    if planner == "sap-iap":
        plan._vc = np.ones(g.n_pbps)  # type: ignore[attr-defined]
    cands = plan._candidates(st, 0, frozenset())  # type: ignore[attr-defined]
    assert len(cands) == 1 and int(g.pbp_group[0]) == int(g.pbp_group[1])
    assert plan._candidates(st, 0, frozenset({0})) == []  # type: ignore[attr-defined]
    apart = build_graph(scenario_from_dict(two_streets(False) | {"uavs": [{"start": "X"}]}))
    both = make_planner(planner, apart, scn.ugvs, MCTSConfig(rollouts=50, uav_widening=0.5))
    if planner == "sap-iap":
        both._vc = np.ones(apart.n_pbps)  # type: ignore[attr-defined]
    assert sorted(both._candidates(st, 0, frozenset())) == [0, 1]  # type: ignore[attr-defined]


# -- in SUMO -----------------------------------------------------------------------------------


def test_cosim_reverses_up_a_one_way_street(tmp_path: Path) -> None:
    scn = scenario_from_dict(one_way_street())
    net = scenario_to_net(scn, tmp_path / "oneway.net.xml")
    ng = read_net(net, keep={"S", "G"})
    assert ng.graph.n_pbps == 1 and bool(ng.graph.pbp_oneway[0])
    team = [(ng.vertex("S"), ng.vertex("G"))]
    for blocked, cost in ((False, 200.0), (True, 700.0)):
        pl = make_planner("optimistic", ng.graph, team)
        res = Mission(ng, pl, np.array([blocked]), team, [], np.random.default_rng(0),
                      fcd_path=tmp_path / f"fcd{int(blocked)}.xml").run()
        assert res.reached, res.error
        assert res.collisions == 0 and res.teleports == 0
        # blocked: to the midpoint, reversed 100 m to S (plus the turn into S-Y), then the detour
        assert res.cost == pytest.approx(cost, abs=4.0)
        turns = [e for e in res.events if e.event == "turn_back"]
        assert [(e.pbp, e.status) for e in turns] == ([("e0", "pbp_blocked")] if blocked else [])
        if blocked:  # the UGV moved backwards along e0: x fell from the midpoint to the start
            turn = next(e for e in res.events if e.event == "turn")  # into S-Y, at S
            xs = [x for t, x, _ in res.ugv_tracks[0] if turns[0].time_s <= t < turn.time_s]
            assert xs[0] > 95.0 and xs[-1] < 10.0 and len(xs) > 30  # ~10 s at 10 m/s
            assert all(b <= a + 1e-9 for a, b in itertools.pairwise(xs))


def divided_bridge() -> dict[str, Any]:
    """A river between W (x = 0) and E (x = 300): a divided bridge of two one-way carriageways
    W1 -> E1 (y = 5) and E2 -> W2 (y = -5), one hazard (p = 0.5), 100 m each; a certain bridge
    far north (W-N1-N2-E, 800 m).  UGV 0 crosses west to east, UGV 1 from F (200 m east of E) to
    W; UGV 0 is at its PBP (150 m) while UGV 1 is still 50 m before E."""
    hz = {"p": 0.5, "hazard": "bridge", "oneway": True, "length": 100}
    return {
        "nodes": [{"id": "W", "x": 0, "y": 0}, {"id": "E", "x": 300, "y": 0},
                  {"id": "W1", "x": 100, "y": 5}, {"id": "E1", "x": 200, "y": 5},
                  {"id": "E2", "x": 200, "y": -5}, {"id": "W2", "x": 100, "y": -5},
                  {"id": "N1", "x": 0, "y": 250}, {"id": "N2", "x": 300, "y": 250},
                  {"id": "F", "x": 500, "y": 0}],
        "edges": [{"u": "W", "v": "W1", "length": 100}, {"u": "W1", "v": "E1"} | hz,
                  {"u": "E1", "v": "E", "length": 100}, {"u": "E", "v": "E2", "length": 100},
                  {"u": "E2", "v": "W2"} | hz, {"u": "W2", "v": "W", "length": 100},
                  {"u": "W", "v": "N1", "length": 250}, {"u": "N1", "v": "N2", "length": 300},
                  {"u": "N2", "v": "E", "length": 250}, {"u": "E", "v": "F", "length": 200}],
        "ugvs": [{"start": "W", "goal": "E"}, {"start": "F", "goal": "W"}],
    }


def test_divided_bridge_is_one_hazard_in_the_graph_and_in_sumo(tmp_path: Path) -> None:
    scn = scenario_from_dict(divided_bridge())
    g = build_graph(scn)
    assert g.n_pbps == 2 and g.n_groups == 1 and g.pbp_oneway.all()
    net = scenario_to_net(scn, tmp_path / "bridge.net.xml")
    ng = read_net(net, keep={"W", "E", "F"})
    assert ng.graph.n_pbps == 2 and ng.graph.n_groups == 1 and ng.hazard == "net"
    team = [(ng.vertex("W"), ng.vertex("E")), (ng.vertex("F"), ng.vertex("W"))]
    pl = make_planner("optimistic", ng.graph, team)
    res = Mission(ng, pl, np.array([True, True]), team, [], np.random.default_rng(0)).run()
    assert res.reached, res.error
    # UGV 0 reaches its carriageway's midpoint first and sees the bridge down: both carriageways
    # are known blocked at once, so UGV 1 never drives onto its own
    seen = [(e.robot, e.pbp, e.status) for e in res.events if e.event == "observe"]
    assert sorted(seen) == sorted([("ugv0", r.fwd, "blocked") for r in ng.roads if r.p > 0])
    assert not [e for e in res.events if e.event == "turn_back" and e.robot == "ugv1"]
    # UGV 0: 100 + 50 out, 50 + 100 back, then the north bridge (800); UGV 1 straight north-west
    assert res.cost_per_ugv[0] == pytest.approx(150 + 150 + 800, abs=6.0)
    assert res.cost_per_ugv[1] == pytest.approx(200 + 800, abs=6.0)


def test_default_hazard_pairs_carriageways(tmp_path: Path) -> None:
    data = divided_bridge()
    for e in data["edges"]:
        e.pop("p", None), e.pop("hazard", None)
    net = scenario_to_net(scenario_from_dict(data), tmp_path / "plain.net.xml")
    for seed in range(6):
        ng = read_net(net, hazard_seed=seed, keep={"W", "E", "F"})
        names = {r.fwd: r.hazard for r in ng.roads}
        assert "divided roads" in ng.hazard
        pair = {names["e1"], names["e4"]}
        if ng.graph.n_pbps and any(r.hazard for r in ng.roads):
            assert pair == {"e1|e4"}
        p = {r.fwd: r.p for r in ng.roads}
        assert p["e1"] == p["e4"]  # one physical road, one draw


def test_world_pool_keeps_last_decisions_draws_on_large_graphs() -> None:
    from sapcosim.sap.gnn.data import delaunay_graph
    from sapcosim.sap.paths import BatchedPaths
    from sapcosim.sap.worlds import REUSE_MIN_PBPS, WorldPool

    scn = delaunay_graph(np.random.default_rng(3), 120)
    g = build_graph(scn)
    assert g.n_pbps >= REUSE_MIN_PBPS
    paths = BatchedPaths(g)
    rng = np.random.default_rng(0)
    s, t = 0, g.n_vertices - 1
    status = g.initial_status()
    first = WorldPool(g, paths, status, [at_node(s)], [t], [True], 200, rng)
    assert first.reused == 0 and first.draws.shape[0] > 0
    # one more observation, the UGV where it stood: the agreeing draws are kept, and every world
    # agrees with the new belief
    k = int(np.flatnonzero(status == 0)[0])
    status2 = status.copy()
    status2[k] = OPEN
    again = WorldPool(g, paths, status2, [at_node(s)], [t], [True], 200, rng, previous=first)
    assert again.reused == int((~first.draws[:, k]).sum()) > 0
    assert not again.blocked[:, k].any()
    # a belief that lost what the last one knew is another mission: nothing is kept
    fresh = WorldPool(g, paths, status, [at_node(s)], [t], [True], 200, rng, previous=again)
    assert fresh.reused == 0
