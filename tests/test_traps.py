"""Traps behind one-way roads in the search: weighed exactly at the transition that sets them."""

from __future__ import annotations

import numpy as np
import pytest

from sapcosim.sap.actions import UgvAction
from sapcosim.sap.belief import initial_state
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS, _Transition
from sapcosim.sap.scenario import scenario_from_dict


def dead_end(p: float) -> RoadGraph:
    """s -> m one-way (100 m), m - g uncertain with probability ``p`` (100 m), s - g a certain
    500 m road: through m the UGV is trapped in the worlds that block m - g."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "m", "x": 100, "y": 0},
             {"id": "g", "x": 200, "y": 0}]
    edges = [{"u": "s", "v": "m", "oneway": True, "length": 100.0},
             {"u": "m", "v": "g", "p": p, "length": 100.0},
             {"u": "s", "v": "g", "length": 500.0}]
    return build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                           "ugvs": [{"start": "s", "goal": "g"}], "uavs": []}))


@pytest.mark.parametrize("p", [0.03, 0.3])
def test_a_trap_is_weighed_at_its_exact_share_in_every_rollout(p: float) -> None:
    """The action through m costs 150 m to m - g's PBP; open (share 1 - f of the pool), 50 m
    more; blocked (share f), the UGV is trapped there and the world costs the pool's penalty.
    Every rollout of that action backs up exactly 150 + f * penalty + (1 - f) * 50, whichever
    world it drew: the trap is never followed as a sampled outcome."""
    g = dead_end(p)
    state = initial_state(g, [(0, 2)], [])
    mcts = TeamMCTS(g, MCTSConfig(rollouts=200, settle=False))
    mcts.plan(state, np.random.default_rng(3))
    pool = mcts.pool
    f = float(pool.blocked[:, 0].mean())
    assert 0.0 < f < 1.0
    root = mcts.last_root
    choice = root.first_choice
    assert choice is not None
    via_m = [i for i, a in enumerate(choice.actions)
             if isinstance(a, UgvAction) and 1 in a.route]
    assert len(via_m) == 1
    i = via_m[0]
    tr = choice.children[i]
    assert isinstance(tr, _Transition)
    assert tr.trap_share == pytest.approx(f)
    assert tr.trap_cost == pytest.approx(pool.penalty)
    assert tr.outcomes == [((False,), 1.0)]  # only the open world is followed
    assert tr.children[(False,)].rows.size == pool.size - round(f * pool.size)
    prior = root.ugv_priors[0][i]
    searched = choice.n[i] - mcts.cfg.prior_visits
    assert searched > 0
    per_rollout = (choice.q[i] - mcts.cfg.prior_visits * prior) / searched
    assert per_rollout == pytest.approx(150.0 + f * pool.penalty + (1.0 - f) * 50.0)


def test_a_transition_that_traps_in_every_world_is_not_followed() -> None:
    """s -> d is one-way (100 m) into a dead end whose only other road is an uncertain spur d - x:
    a UGV that drives to the spur's PBP cannot reach g in any world.  That transition has no
    outcome to follow, each of its rollouts costs its drive plus the penalty, and the UGV takes
    the certain road."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "d", "x": 0, "y": 100},
             {"id": "x", "x": 0, "y": 200}, {"id": "g", "x": 300, "y": 0}]
    edges = [{"u": "s", "v": "d", "oneway": True, "length": 100.0},
             {"u": "d", "v": "x", "p": 0.3, "length": 100.0},
             {"u": "s", "v": "g", "length": 300.0}]
    g = build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                        "ugvs": [{"start": "s", "goal": "g"}], "uavs": []}))
    mcts = TeamMCTS(g, MCTSConfig(rollouts=60, settle=False, prior_visits=0))
    dec = mcts.plan(initial_state(g, [(0, 3)], []), np.random.default_rng(0))
    choice = mcts.last_root.first_choice
    assert choice is not None
    into = [i for i, a in enumerate(choice.actions) if isinstance(a, UgvAction) and 1 in a.route]
    assert len(into) == 1
    tr = choice.children[into[0]]
    assert isinstance(tr, _Transition)
    assert tr.trap_share == 1.0 and not tr.outcomes and not tr.children
    n = choice.n[into[0]]
    assert n >= 1
    assert choice.q[into[0]] / n == pytest.approx(150.0 + mcts.pool.penalty)
    assert dec.ugv_routes[0] == [0, 3]


def test_graphs_without_one_way_roads_are_searched_as_before() -> None:
    """On a two-way graph no transition can trap a UGV: nothing is split off."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "m", "x": 100, "y": 0},
             {"id": "g", "x": 200, "y": 0}]
    edges = [{"u": "s", "v": "m", "length": 100.0}, {"u": "m", "v": "g", "p": 0.3,
                                                      "length": 100.0},
             {"u": "s", "v": "g", "length": 500.0}]
    g = build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                        "ugvs": [{"start": "s", "goal": "g"}], "uavs": []}))
    assert not g.directed
    mcts = TeamMCTS(g, MCTSConfig(rollouts=100, settle=False))
    mcts.plan(initial_state(g, [(0, 2)], []), np.random.default_rng(1))
    choice = mcts.last_root.first_choice
    assert choice is not None
    transitions = [c for c in choice.children if isinstance(c, _Transition)]
    assert transitions and all(t.trap_share == 0.0 for t in transitions)
    assert any(len(t.outcomes) == 2 for t in transitions)  # both worlds followed


def test_a_ugv_passing_a_junction_when_a_teammate_arrives_is_not_trapped() -> None:
    """s - x, one-way x -> y, uncertain y - g, and x - g: UGV 0 drives s -> x (its goal), UGV 1
    s -> x -> y towards the PBP.  When UGV 0 arrives, UGV 1 is just at x, at the start of x -> y
    (0 m along it); there it settles on x and may still take x - g, so the transition traps it in
    no world.  Had it driven on into x -> y, the worlds that block y - g would trap it."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "x", "x": 100, "y": 0},
             {"id": "y", "x": 200, "y": 0}, {"id": "g", "x": 200, "y": 100}]
    edges = [{"u": "s", "v": "x", "length": 100.0},
             {"u": "x", "v": "y", "oneway": True, "length": 100.0},
             {"u": "y", "v": "g", "p": 0.3, "length": 100.0},
             {"u": "x", "v": "g", "length": 300.0}]
    g = build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                        "ugvs": [{"start": "s", "goal": "x"},
                                                 {"start": "s", "goal": "g"}], "uavs": []}))
    mcts = TeamMCTS(g, MCTSConfig(rollouts=300, settle=False, team="joint"))
    mcts.plan(initial_state(g, [(0, 1), (0, 3)], []), np.random.default_rng(0))
    at_x: list[_Transition] = []
    stack = [mcts.last_root.first_choice]
    while stack:
        choice = stack.pop()
        for child in choice.children if choice is not None else []:
            if isinstance(child, _Transition):
                if child.ugv_pos[1] == (1, 2, 0.0):
                    at_x.append(child)
            elif child is not None:
                stack.append(child)
    assert at_x
    assert all(tr.trap_share == 0.0 for tr in at_x)


def test_a_trapped_world_costs_the_penalty_plus_the_teammates_drive() -> None:
    """Two UGVs from s to g (the one-way dead end of :func:`dead_end`, s - g 400 m): in a world in
    which m - g is blocked, UGV 0 beyond s -> m is trapped and UGV 1 has only the s - g road left.
    Where a transition traps UGV 0 while UGV 1 is on s - g, its trapped worlds cost the penalty
    plus the rest of UGV 1's drive along s - g."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "m", "x": 100, "y": 0},
             {"id": "g", "x": 200, "y": 0}]
    edges = [{"u": "s", "v": "m", "oneway": True, "length": 100.0},
             {"u": "m", "v": "g", "p": 0.2, "length": 100.0},
             {"u": "s", "v": "g", "length": 400.0}]
    g = build_graph(scenario_from_dict({"nodes": nodes, "edges": edges,
                                        "ugvs": [{"start": "s", "goal": "g"}] * 2, "uavs": []}))
    mcts = TeamMCTS(g, MCTSConfig(rollouts=300, settle=False, team="joint"))
    mcts.plan(initial_state(g, [(0, 2), (0, 2)], []), np.random.default_rng(2))
    checked = 0
    stack = [mcts.last_root.first_choice]
    while stack:
        choice = stack.pop()
        for child in choice.children if choice is not None else []:
            if isinstance(child, _Transition):
                a, b, off = child.ugv_pos[1]
                if child.trap_share and {a, b} == {0, 2}:
                    rest = 400.0 - off if a == 0 else off
                    assert child.trap_cost == pytest.approx(mcts.pool.penalty + rest)
                    checked += 1
            elif child is not None:
                stack.append(child)
    assert checked
