import numpy as np
import pytest

from sapcosim.sap.belief import TeamState
from sapcosim.sap.decision import Decision
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import BLOCKED, OPEN, at_node
from sapcosim.sap.worlds import trial_world
from tests.helpers import load, two_routes


class Scripted:
    """A real policy that plays a fixed list of joint actions and records what it saw."""

    name = "scripted"

    def __init__(self, script):
        self.script = list(script)
        self.seen: list[TeamState] = []

    def decide(self, state, rng):
        self.seen.append(state.copy())
        ugv, uav = self.script.pop(0)
        return Decision(ugv, uav)


S, G, M, PBP = 0, 1, 2, 3  # vertex ids of two_routes(); the PBP of s-g is augmented vertex 3


def test_ugv_discovers_block_only_on_arrival_and_turns_back():
    scn, g = two_routes()
    pol = Scripted([([[S, PBP]], []), ([[S, M, G]], [])])
    res = run_trial(g, pol, np.array([True]), scn.ugvs, [], None, record_events=True)
    assert res.events[0].time_s == pytest.approx(5.0)
    assert res.events[0].revealed == [(0, True)]
    assert pol.seen[1].ugv_pos == [(S, PBP, 5.0)]  # at the PBP, on the side it came from
    assert res.cost == pytest.approx(5 + 5 + 30)
    assert res.reached and res.decisions == 2 and res.blocked_found == [0]


def test_uav_observation_interrupts_the_ugv_first_finisher_timing():
    scn, g = two_routes()
    # both head for the PBP (5 m away); the UAV flies 3x faster and finishes first
    pol = Scripted([([[S, PBP]], [0]), ([[S, M, G]], [None])])
    res = run_trial(g, pol, np.array([True]), scn.ugvs, [S], None, record_events=True)
    first = res.events[0]
    assert first.time_s == pytest.approx(5 / 3)
    assert first.revealed == [(0, True)]
    assert first.uav_xy[0] == pytest.approx((5.0, 0.0))
    (a, b, d), = pol.seen[1].ugv_pos
    assert (a, b) == (S, PBP) and d == pytest.approx(5 / 3)
    assert pol.seen[1].status[0] == BLOCKED
    # it turns back from inside the road: 5/3 out, 5/3 back, then the detour
    assert res.cost == pytest.approx(2 * 5 / 3 + 30)
    assert res.mission_time_s == pytest.approx(2 * 5 / 3 + 30)


def test_open_pbp_lets_the_ugv_continue():
    scn, g = two_routes()
    pol = Scripted([([[S, PBP]], []), ([[PBP, G]], [])])
    res = run_trial(g, pol, np.array([False]), scn.ugvs, [], None)
    assert pol.seen[1].status[0] == OPEN and pol.seen[1].ugv_pos == [at_node(PBP)]
    assert res.cost == pytest.approx(10.0)


def test_illegal_route_is_refused():
    scn, g = two_routes()
    pol = Scripted([([[S, PBP, G]], [])])  # drives through a PBP it has not seen
    with pytest.raises(ValueError, match="not known to be open"):
        run_trial(g, pol, np.array([False]), scn.ugvs, [], None)


def test_two_ugvs_first_finisher_moves_the_other_partway():
    scn = scenario_from_dict({
        "nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 4, "y": 0},
                  {"id": "c", "x": 0, "y": 10}, {"id": "d", "x": 10, "y": 10}],
        "edges": [{"u": "a", "v": "b"}, {"u": "c", "v": "d"}],
        "ugvs": [{"start": "a", "goal": "b"}, {"start": "c", "goal": "d"}],
    })
    g = build_graph(scn)
    pol = Scripted([([[0, 1], [2, 3]], []), ([None, [3]], [])])  # from inside c-d: on to d
    res = run_trial(g, pol, np.zeros(0, bool), scn.ugvs, [], None, record_events=True)
    assert res.events[0].time_s == pytest.approx(4.0)
    assert pol.seen[1].ugv_pos[1] == (2, 3, pytest.approx(4.0))
    assert pol.seen[1].ugv_done == [True, False]
    assert res.cost_per_ugv == pytest.approx([4.0, 10.0])
    assert res.decisions == 2


def test_trial_worlds_are_common_and_solvable():
    scn, g = load("small-14.json")
    w1 = [trial_world(g, scn.ugvs, 3, t) for t in range(20)]
    w2 = [trial_world(g, scn.ugvs, 3, t) for t in range(20)]
    assert all((a == b).all() for a, b in zip(w1, w2, strict=True))
    assert len({a.tobytes() for a in w1}) > 5
    # the rate of blocking matches p
    many = np.array([trial_world(g, scn.ugvs, 1, t) for t in range(400)])
    unc = (g.pbp_p > 0) & (g.pbp_p < 1)
    assert np.allclose(many[:, unc].mean(0), g.pbp_p[unc], atol=0.09)


@pytest.mark.parametrize(("blocked", "cost"), [(True, 30.0), (False, 10.0)])
def test_clairvoyant_bound_drives_the_hidden_worlds_shortest_route(blocked, cost):
    scn, g = two_routes()
    world = np.array([blocked])
    pl = make_planner("clairvoyant", g, scn.ugvs, world=world)
    res = run_trial(g, pl, world, scn.ugvs, [], None, record_events=True)
    assert res.reached and res.cost == pytest.approx(cost)
    # open: it stops on the unseen PBP (the event reveals it), then goes on
    assert len(res.events) == (1 if blocked else 2)


def test_clairvoyant_needs_the_world_and_no_planner_beats_it():
    scn, g = load("small-14.json")
    with pytest.raises(ValueError, match="hidden world"):
        make_planner("clairvoyant", g, scn.ugvs)
    with pytest.raises(ValueError, match="all 8 PBPs"):
        make_planner("clairvoyant", g, scn.ugvs, world=np.zeros(2, bool))
    for t in range(6):
        world = trial_world(g, scn.ugvs, 5, t)
        bound = run_trial(g, make_planner("clairvoyant", g, scn.ugvs, world=world), world,
                          scn.ugvs, [], None).cost
        ctp = run_trial(g, make_planner("ctp", g, scn.ugvs, MCTSConfig(rollouts=100)), world,
                        scn.ugvs, [], np.random.default_rng(t)).cost
        assert bound <= ctp + 1e-9


@pytest.mark.parametrize("spur", [False, True])
def test_a_ugv_trapped_behind_a_one_way_street_ends_the_mission(spur: bool) -> None:
    """s -> m is one-way (100 m), m - g uncertain (100 m, blocked in this world), s - g a certain
    500 m detour: the optimistic planner drives to m, finds m - g blocked and has no way on; the
    mission ends where it finds the PBP blocked, not arrived, after 100 m + 50 m.  With an
    uncertain dead-end spur m - x as well (``spur``) the UGV could still drive to the spur's PBP,
    but no road not known blocked leads from m to g, so the mission ends there too (it used to stop
    on 'illegal action' when the planner gave no route)."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "m", "x": 100, "y": 0},
             {"id": "g", "x": 200, "y": 0}]
    edges = [{"u": "s", "v": "m", "oneway": True, "length": 100.0},
             {"u": "m", "v": "g", "p": 0.5, "length": 100.0},
             {"u": "s", "v": "g", "length": 500.0}]
    if spur:
        nodes.append({"id": "x", "x": 100, "y": 80})
        edges.append({"u": "m", "v": "x", "p": 0.5, "length": 80.0})
    scn = scenario_from_dict({"nodes": nodes, "edges": edges,
                              "ugvs": [{"start": "s", "goal": "g"}], "uavs": []})
    g = build_graph(scn)
    world = np.ones(g.n_pbps, dtype=bool)
    pl = make_planner("optimistic", g, scn.ugvs, MCTSConfig(rollouts=10))
    res = run_trial(g, pl, world, scn.ugvs, [], np.random.default_rng(0))
    assert not res.reached and res.error.startswith("UGV 0 is trapped")
    assert res.cost == pytest.approx(150.0)
