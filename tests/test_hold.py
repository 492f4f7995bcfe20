"""The hold action (``MCTSConfig.hold_cost``): a UGV stays where it is until the next observation.

On the two-route graph (direct road 10 m with its PBP 5 m from the start, p = 0.5; certain detour
30 m) the UAV starting beside the UGV sees the PBP after 5 m / 3 m/s = 5/3 s.  Held that long, the
UGV then drives 10 m (open) or 30 m (blocked), an expected 20 m plus the charge ``hold_cost * 5/3``;
driving instead costs 10 + 23.3 q m in hindsight (q: the share of blocked particles, about 0.5), so
holding is worth it for a charge below about 1 m/s and not at 2 m/s.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from sapcosim.sap.actions import HOLD, check_route
from sapcosim.sap.belief import initial_state
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, MCTSConfig
from sapcosim.sap.registry import make_planner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import at_node
from sapcosim.sap.transition import joint_step
from tests.helpers import two_routes

FLIGHT_S = 5.0 / 3.0  # the UAV's flight from s to the PBP at 3 m/s


def _first_decision(hold_cost: float | None, planner: str = "sap") -> list[int] | None:
    scn, g = two_routes()
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(hold_cost=hold_cost))
    dec = pl.decide(initial_state(g, scn.ugvs, [scn.uavs[0]]), np.random.default_rng(0))
    return dec.ugv_routes[0]


def test_a_held_ugv_stays_while_the_uav_flies() -> None:
    scn, g = two_routes()
    s = scn.ugvs[0][0]
    step = joint_step(g, g.initial_status(), [at_node(s)], [[]], [tuple(g.xy[s])], [0], 1.0, 3.0)
    assert step.dt == pytest.approx(FLIGHT_S)
    assert step.ugv_pos == [at_node(s)]
    assert step.moved == [0.0]
    assert step.held == [pytest.approx(FLIGHT_S)]
    assert step.reveal == [0]
    assert check_route(g, at_node(s), [], g.initial_status()) is None
    with pytest.raises(ValueError, match="no robot has an action"):
        joint_step(g, g.initial_status(), [at_node(s)], [[]], [tuple(g.xy[s])], [None], 1.0, 3.0)


@pytest.mark.parametrize("hold_cost", [0.0, 0.5])
def test_the_tree_holds_where_the_uav_is_about_to_see_the_road(hold_cost: float) -> None:
    assert _first_decision(hold_cost) == []


@pytest.mark.parametrize("hold_cost", [None, 2.0])
def test_no_hold_in_the_papers_model_or_when_it_costs_more(hold_cost: float | None) -> None:
    route = _first_decision(hold_cost)
    assert route  # it drives


def test_ctp_never_holds() -> None:
    """No UAV acts, so nothing would end the hold: the action is not offered."""
    assert _first_decision(0.5, "ctp")


@pytest.mark.parametrize(("blocked", "metres"), [(True, 30.0), (False, 10.0)])
def test_a_held_mission_drives_the_clairvoyant_route(blocked: bool, metres: float) -> None:
    """Holding, then driving what the UAV saw: the clairvoyant distance; the seconds held count
    in the mission's time, not in its cost."""
    scn, g = two_routes()
    pl = make_planner("sap-iap", g, scn.ugvs, MCTSConfig(hold_cost=0.5))
    world = np.array([blocked])
    res = run_trial(g, pl, world, scn.ugvs, [scn.uavs[0]], np.random.default_rng(0))
    assert res.reached
    assert res.cost == pytest.approx(metres)
    assert res.mission_time_s == pytest.approx(metres + FLIGHT_S)


def test_hold_is_the_empty_route() -> None:
    assert HOLD.holds and HOLD.route == () and HOLD.length == 0.0


def test_batch_hold_cost_is_a_checked_setting(tmp_path) -> None:
    from sapcosim.cosim.batch import _differences, fingerprint
    from sapcosim.cosim.batch_config import ConfigError, expand, load_config

    grid = ('seeds = 1\nplanners = ["sap-iap"]\nteams = [[1, 1]]\n'
            '[[environments]]\nfamily = "bridges"\n')
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text(grid)
    cfg = load_config(cfg_file)
    assert cfg.hold_cost == DEFAULT_HOLD_COST == fingerprint(cfg)["hold_cost"]
    cfg_file.write_text("hold_cost = false\n" + grid)  # the paper's model: never hold
    cfg = load_config(cfg_file)
    assert cfg.hold_cost is None and "hold_cost" not in fingerprint(cfg)
    assert [t["hold_cost"] for t in expand(cfg, tmp_path / "out")] == [None]
    cfg_file.write_text("hold_cost = 0.5\n" + grid)
    cfg = load_config(cfg_file)
    assert cfg.hold_cost == 0.5 and fingerprint(cfg)["hold_cost"] == 0.5
    assert [t["hold_cost"] for t in expand(cfg, tmp_path / "out")] == [0.5]
    for bad, words in (("hold_cost = -1\n", "hold_cost"), ('hold_cost = "yes"\n', "hold_cost"),
                       ("hold_cost = true\n", "or false")):
        cfg_file.write_text(bad + grid)
        with pytest.raises(ConfigError, match=words):
            load_config(cfg_file)
    # a folder made before holds never held: continuing it with holds is refused
    old = fingerprint(cfg)
    old.pop("hold_cost")
    assert _differences(old, dict(old, hold_cost=0.5)) == ["hold_cost (None -> 0.5)"]


# -- the co-simulation (real libsumo) ----------------------------------------------------------

def _sumo_mission(tmp_path, planner, world, uav_start="s", extra_road=False):
    from sapcosim.cosim.mission import Mission
    from sapcosim.networks.scenario_net import scenario_to_net
    from sapcosim.networks.sumo_net import read_net
    from sapcosim.sap.scenario import scenario_from_dict

    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 200, "y": 0},
             {"id": "m", "x": 100, "y": -150}]
    edges = [{"u": "s", "v": "g", "p": 0.5}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"}]
    if extra_road:  # a second uncertain road, off every route
        nodes.append({"id": "h", "x": 200, "y": 300})
        edges.append({"u": "g", "v": "h", "p": 0.5})
    scn = scenario_from_dict({"nodes": nodes, "edges": edges,
                              "ugvs": [{"start": "s", "goal": "g"}]})
    ng = read_net(scenario_to_net(scn, tmp_path / "two.net.xml"))
    team = [(ng.vertex("s"), ng.vertex("g"))]
    pl = planner(ng) if callable(planner) else make_planner(
        planner, ng.graph, team, MCTSConfig(rollouts=300, hold_cost=0.5))
    m = Mission(ng, pl, np.array(world), team, [ng.vertex(uav_start)],
                np.random.default_rng(0), seed=0)
    return ng, m.run()


DIRECT = 200.0  # m, the two-route net's uncertain road s-g (PBP at 100 m)
DETOUR = 2 * 180.27756377319946  # m, its certain road s-m-g


@pytest.mark.parametrize(("blocked", "metres"), [(True, DETOUR), (False, DIRECT)])
def test_in_sumo_the_ugv_holds_at_its_start_until_the_uav_has_seen_the_road(
        tmp_path, blocked: bool, metres: float) -> None:
    """SAP-IAP with holds on the two-route net: the UGV waits at its start (not yet on the
    network) while the UAV flies 100 m at 30 m/s, then drives what the UAV saw."""
    _, res = _sumo_mission(tmp_path, "sap-iap", [blocked])
    assert res.reached, res.error
    assert res.cost_per_ugv[0] == pytest.approx(metres, abs=1.0)
    kinds = [(e.robot, e.event) for e in res.events]
    assert kinds.index(("ugv0", "hold")) < kinds.index(("uav0", "observe")) < kinds.index(
        ("ugv0", "depart"))
    depart = next(e.time_s for e in res.events if e.event == "depart")
    assert depart >= 100.0 / 30.0 - 0.3


class _HoldOnce:
    """Drive the detour s-m-g while the UAV flies to the s-g road's PBP; at that observation hold
    while it flies on to the g-h road's; then drive on as the optimistic planner does (back and
    along s-g, seen open)."""

    name = "scripted"

    def __init__(self, ng) -> None:
        from sapcosim.sap.paths import dijkstra, path_to
        from sapcosim.sap.planners import OptimisticPlanner

        ids = ng.scenario.node_ids
        g = ng.graph
        self.pbp = {frozenset(ids[v] for v in g.pbp_ends[k]): k for k in range(g.n_pbps)}
        avoid = np.zeros(g.n_pbps, dtype=bool)
        avoid[self.pbp[frozenset("sg")]] = True  # the detour, s-m-g (one road of the net)
        s, goal = ng.vertex("s"), ng.vertex("g")
        self.detour = path_to(dijkstra(g, {s: 0.0}, avoid, target=goal)[1], {s: 0.0}, goal)
        self.after = OptimisticPlanner(g)
        self.calls = 0

    def decide(self, state, rng):
        from sapcosim.sap.decision import Decision

        self.calls += 1
        if self.calls == 1:
            return Decision([self.detour], [self.pbp[frozenset("sg")]], 0.0)
        if self.calls == 2:
            return Decision([[]], [self.pbp[frozenset("gh")]], 0.0)
        return self.after.decide(state, rng)


def test_in_sumo_a_held_ugv_brakes_and_stands_until_the_next_observation(tmp_path) -> None:
    _, res = _sumo_mission(tmp_path, _HoldOnce, [False, False], extra_road=True)
    assert res.reached, res.error
    hold = next(e.time_s for e in res.events if e.event == "hold")
    seen = [e.time_s for e in res.events if e.robot == "uav0" and e.event == "observe"]
    assert len(seen) == 2 and seen[0] == pytest.approx(hold)
    # the cost track: it brakes, then stands still until the second observation
    track = res.cost_tracks[0]
    before = [c for t, c in track if t <= hold]
    during = [c for t, c in track if hold < t <= seen[1]]
    assert during and max(during) - before[-1] < 12.0  # braking from at most 10 m/s
    standing = [t for t, c in track if hold < t <= seen[1] and c == max(during)]
    assert seen[1] - min(standing) > 2.0
    # the s-g road was seen open: from where it stood it turns back and drives it
    assert res.cost_per_ugv[0] == pytest.approx(2 * max(during) + DIRECT, abs=2.0)


def test_the_python_api_plans_and_simulates_with_holds() -> None:
    import networkx as nx

    from sapcosim.sap.api import Problem, UgvStep

    G = nx.Graph()
    G.add_nodes_from([("s", {"x": 0, "y": 0}), ("g", {"x": 10, "y": 0}),
                      ("m", {"x": 5, "y": -10})])
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m", length=15.0)
    G.add_edge("m", "g", length=15.0)
    problem = Problem.from_networkx(G, ugvs=[("s", "g")], uavs=["s"])
    assert problem.plan("sap", hold_cost=0.5).ugvs[0] == UgvStep([], None)
    out = problem.simulate("sap-iap", hold_cost=0.5, world={("s", "g"): True})
    assert out.cost == pytest.approx(30.0) and out.mission_time_s == pytest.approx(30 + FLIGHT_S)


def test_holding_is_the_default_and_no_hold_the_papers_model(tmp_path) -> None:
    from sapcosim.cosim.cli import main

    assert MCTSConfig().hold_cost == DEFAULT_HOLD_COST
    assert _first_decision(DEFAULT_HOLD_COST) == []
    scn_file = tmp_path / "two.json"
    scn, _ = two_routes()
    scn_file.write_text(json.dumps(scn.to_dict()))
    for extra, held in (([], True), (["--no-hold"], False)):
        out = tmp_path / f"r{len(extra)}.csv"
        main(["sim", "--scenario", str(scn_file), "--planner", "sap-iap", "--trials", "3",
              "--rollouts", "300", "--out", str(out), *extra])
        config = json.loads(out.with_suffix(".config.json").read_text())
        assert config["hold_cost"] == (DEFAULT_HOLD_COST if held else None)


def test_without_a_uav_no_ugv_holds_not_even_for_a_teammate() -> None:
    """Holds are for the scouts: CTP's joint tree over two UGVs never offers one."""
    from sapcosim.networks.generators import generate
    from sapcosim.sap.graph import build_graph
    from sapcosim.sap.mcts import _Choice, _Transition
    from sapcosim.sap.planners import CTPPlanner

    scn = generate("random", 0, 2, 1)
    g = build_graph(scn)
    pl = CTPPlanner(g, MCTSConfig(rollouts=200, team="joint"))
    pl.decide(initial_state(g, scn.ugvs, []), np.random.default_rng(0))
    stack, seen = [pl.mcts.last_root], 0
    while stack:
        node = stack.pop()
        choices = [node.first_choice] if node.first_choice is not None else []
        while choices:
            c = choices.pop()
            seen += 1
            assert HOLD not in c.actions
            for child in c.children:
                if isinstance(child, _Choice):
                    choices.append(child)
                elif isinstance(child, _Transition):
                    stack.extend(child.children.values())
    assert seen > 10
