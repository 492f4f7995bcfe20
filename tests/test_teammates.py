"""Decoupled trees that expect their teammates' observations (``MCTSConfig(teammates=True)``):
the time cap of ``joint_step``, the teammates' schedule, the transitions cut at it, and the value
of knowing, on the two-route graph (s-g direct, 10 m, p = 0.5, beside a certain 30 m detour;
UGV speed 1 m/s, so seconds are metres)."""

import numpy as np
import pytest

from sapcosim.sap.belief import initial_state
from sapcosim.sap.decoupled import teammate_reveals
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS, _Choice, _Transition
from sapcosim.sap.planners import CTPPlanner, SAPPlanner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import at_node
from sapcosim.sap.transition import joint_step
from sapcosim.sap.worlds import trial_world
from tests.helpers import two_routes

S, G, M, PBP = 0, 1, 2, 3  # vertices of two_routes: start, goal, detour's middle, the PBP (n + 0)


def _root_transitions(tree: TeamMCTS) -> list[_Transition]:
    out: list[_Transition] = []
    todo = [tree.last_root.first_choice]
    while todo:
        choice = todo.pop()
        assert isinstance(choice, _Choice)
        for child in choice.children:
            if isinstance(child, _Choice):
                todo.append(child)
            elif isinstance(child, _Transition):
                out.append(child)
    return out


def test_joint_step_stops_at_the_cap():
    _, g = two_routes()
    status = g.initial_status()
    step = joint_step(g, status, [at_node(S)], [[S, M, G]], [], [], 1.0, 3.0, max_dt=2.0)
    assert step.dt == 2.0 and step.moved == [2.0] and step.reveal == []
    assert step.ugv_pos[0] == (S, M, 2.0)
    # a cap beyond the first finisher changes nothing
    free = joint_step(g, status, [at_node(S)], [[S, PBP]], [], [], 1.0, 3.0)
    late = joint_step(g, status, [at_node(S)], [[S, PBP]], [], [], 1.0, 3.0, max_dt=7.0)
    assert free.dt == late.dt == 5.0 and free.reveal == late.reveal == [0]


def test_the_schedule_is_the_teammates_next_unknown_pbp():
    _, g = two_routes()
    state = initial_state(g, [(S, G), (S, G)], [])
    # teammate 1 not planned yet: its shortest route with the PBP open reaches it after 5 m
    assert teammate_reveals(g, state, 0, [None, None], 1.0) == [(5.0, 0)]
    assert teammate_reveals(g, state, 0, [None, None], 2.0) == [(2.5, 0)]
    # planned this decision: its own action counts (the detour observes nothing)
    assert teammate_reveals(g, state, 1, [[S, PBP], None], 1.0) == [(5.0, 0)]
    assert teammate_reveals(g, state, 1, [[S, M, G], None], 1.0) == []
    state.ugv_done[1] = True
    assert teammate_reveals(g, state, 0, [None, None], 1.0) == []


def test_a_teammate_observation_cuts_every_transition_and_reveals_its_pbp():
    _, g = two_routes()
    state = initial_state(g, [(S, G)], [])
    tree = TeamMCTS(g, MCTSConfig(rollouts=200, settle=False))
    tree.plan(state, np.random.default_rng(0))
    free = {tr.dt: tr.reveal for tr in _root_transitions(tree)}
    assert free == {5.0: [0], 30.0: []}  # to the PBP, or the whole detour
    tree.teammate_reveals = [(2.0, 0)]
    tree.plan(state, np.random.default_rng(0))
    cut = _root_transitions(tree)
    assert len(cut) == 2
    assert all(tr.dt == 2.0 and tr.reveal == [0] and tr.cost == 2.0 for tr in cut)
    busiest = max(cut, key=lambda tr: sum(tr.counts))  # both outcomes below it, 2 s from the root
    assert sorted(busiest.children) == [(False,), (True,)]
    assert all(child.elapsed == 2.0 for child in busiest.children.values())


def test_knowing_early_is_worth_what_the_exact_values_say():
    """Without the teammate the best is 25 m (try the direct road: 0.5 x 10 + 0.5 x (5 + 5 + 30));
    told at 0.1 s whether it is open, 0.1 + 0.5 x 9.9 + 0.5 x (0.1 + 30) = 20.1 m."""
    _, g = two_routes()
    state = initial_state(g, [(S, G)], [])
    tree = TeamMCTS(g, MCTSConfig(rollouts=1000, settle=False))
    alone = tree.plan(state, np.random.default_rng(1)).info["value"]
    tree.teammate_reveals = [(0.1, 0)]
    told = tree.plan(state, np.random.default_rng(1)).info["value"]
    assert alone == pytest.approx(25.0, abs=1.5)
    assert told == pytest.approx(20.1, abs=1.5)


def _pair() -> tuple:
    """Two UGVs, one behind the other on the same uncertain street: UGV 1 starts 4 m from the
    PBP's road and reaches it first."""
    scn = scenario_from_dict({
        "nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "s", "x": 20, "y": 0},
                  {"id": "g", "x": 30, "y": 0}, {"id": "m", "x": 25, "y": -10}],
        "edges": [{"u": "a", "v": "s", "length": 20.0}, {"u": "s", "v": "g", "p": 0.5},
                  {"u": "s", "v": "m", "length": 15.0}, {"u": "m", "v": "g", "length": 15.0}],
        "ugvs": [{"start": "a", "goal": "g"}, {"start": "s", "goal": "g"}],
        "uavs": [{"start": "a"}],
    })
    return scn, build_graph(scn)


@pytest.mark.parametrize("make", [
    lambda g, cfg: CTPPlanner(g, cfg),
    lambda g, cfg: SAPPlanner(g, cfg, pruning="iap"),
])
def test_missions_with_teammates_reach_and_use_them(make):
    scn, g = _pair()
    for seed in range(4):
        world = trial_world(g, scn.ugvs, seed, 0)
        res = run_trial(g, make(g, MCTSConfig(rollouts=300, teammates=True)), world, scn.ugvs,
                        scn.uavs, np.random.default_rng(seed))
        assert res.reached
    # UGV 0's tree expects UGV 1 to look at the shared road after 5 s
    state = initial_state(g, scn.ugvs, [])
    assert teammate_reveals(g, state, 0, [None, None], 1.0) == [(5.0, 0)]
