"""One-way roads: the scenario extension, directed shortest paths, planning and SUMO."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sapcosim.cosim.mission import Mission
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import read_net
from sapcosim.sap.errors import ScenarioError
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.paths import BatchedPaths, dijkstra, from_position
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from tests.helpers import ring


def test_scenario_extension_round_trip_and_errors() -> None:
    scn = scenario_from_dict(ring())
    assert [e.oneway for e in scn.edges] == [True] * 4 + [False]
    again = scenario_from_dict(scn.to_dict())
    assert [e.oneway for e in again.edges] == [e.oneway for e in scn.edges]
    risky = ring()
    risky["edges"][0]["p"] = 0.3  # a one-way road may carry a PBP
    g = build_graph(scenario_from_dict(risky))
    assert g.pbp_oneway.tolist() == [True, False] and g.entries(0) == [0]
    node = g.pbp_node(0)
    assert g.has_edge(0, node) and g.has_edge(node, 0) and g.has_edge(node, 1)
    assert not g.has_edge(1, node)
    cut = ring(p=1.0)  # without the chord b is reachable from c only the long way round
    assert scenario_from_dict(cut).ugvs
    dead = ring()
    dead["edges"] = [e for e in dead["edges"] if (e["u"], e["v"]) != ("d", "a")]
    dead["edges"][-1]["p"] = 1.0
    dead["ugvs"] = [{"start": "c", "goal": "a"}]
    with pytest.raises(ScenarioError, match="unreachable"):
        scenario_from_dict(dead)


def test_directed_distances_match_dijkstra() -> None:
    scn = scenario_from_dict(ring())
    g = build_graph(scn)
    assert g.directed and not g.has_edge(1, 0) and g.has_edge(0, 1)
    paths = BatchedPaths(g)
    for blocked in (np.array([False]), np.array([True])):
        to_b = paths.to_targets(blocked, [1])[0][0]
        for v in range(g.n):
            dist, _ = dijkstra(g, {v: 0.0}, blocked)
            assert to_b[v] == pytest.approx(dist[1])
        fwd = from_position(paths, blocked, (2, -1, 0.0))[0]
        dist, _ = dijkstra(g, {2: 0.0}, blocked)
        assert np.allclose(fwd, dist)
    # c -> b: 300 m round the ring, or via the chord's PBP when it is open (141.4 + 100 m)
    open_world = paths.to_targets(np.array([False]), [1])[0][0]
    assert open_world[2] == pytest.approx(np.hypot(100, 100) + 100.0)
    assert paths.to_targets(np.array([True]), [1])[0][0][2] == pytest.approx(300.0)


@pytest.mark.parametrize("planner", ["optimistic", "ctp", "sap-iap"])
def test_planners_respect_one_way_roads(planner: str) -> None:
    scn = scenario_from_dict(ring())
    g = build_graph(scn)
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=100))
    uavs = scn.uavs if planner.startswith("sap") else []
    for blocked in (False, True):
        res = run_trial(g, pl, np.array([blocked]), scn.ugvs, uavs, np.random.default_rng(1))
        assert res.reached  # the simulator rejects any route against a one-way road
        assert res.cost >= np.hypot(100, 100) + 100.0 - 1e-6


def test_cosim_on_one_way_streets(tmp_path: Path) -> None:
    scn = scenario_from_dict(ring(p=0.3))
    net = scenario_to_net(scn, tmp_path / "ring.net.xml")
    ng = read_net(net, keep={"b"})
    # d is merged away (c -> d -> a becomes one one-way road); b is kept as the goal
    assert ng.merged_junctions == 1 and sum(e.oneway for e in ng.scenario.edges) == 3
    assert [len(r.fwd_edges) for r in ng.roads if r.oneway] == [1, 1, 2]
    team = [(ng.vertex("c"), ng.vertex("b"))]
    for blocked, cost in ((False, np.hypot(100, 100) + 100.0),
                          (True, np.hypot(100, 100) + 300.0)):
        pl = make_planner("optimistic", ng.graph, team)
        res = Mission(ng, pl, np.array([blocked]), team, [], np.random.default_rng(0)).run()
        assert res.reached, res.error
        # blocked: to the chord's midpoint, back to c, then round the ring c-d-a-b
        assert res.cost == pytest.approx(cost, abs=1.5)
