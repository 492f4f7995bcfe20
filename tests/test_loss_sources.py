"""``benchmarks/loss_sources.py``: who found a blocked road, and the oracle's decisive PBPs."""

from __future__ import annotations

import numpy as np
import pytest

import sapcosim.sap.planners as planners_module
from sapcosim.sap.belief import TeamState, initial_state
from sapcosim.sap.decision import Decision
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.planners import OptimisticPlanner
from sapcosim.sap.scenario import Scenario, scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import UNKNOWN
from tests.helpers import benchmark, two_routes


class Recorded:
    """The optimistic UGV, and the UAV sent to the one PBP while it is unknown (or kept home)."""

    name = "recorded"

    def __init__(self, planner: OptimisticPlanner, fly: bool) -> None:
        self.planner = planner
        self.fly = fly
        self.decisions: list[Decision] = []

    def decide(self, state: TeamState, rng: np.random.Generator) -> Decision:
        dec = self.planner.decide(state, rng)
        if self.fly and state.status[0] == UNKNOWN:
            dec.uav_targets = [0]
        self.decisions.append(dec)
        return dec


@pytest.mark.parametrize("fly", [False, True])
def test_a_blocked_road_is_the_ugvs_find_unless_the_drone_got_there(fly: bool) -> None:
    loss = benchmark("loss_sources")
    scn, g = two_routes(p=0.5, detour=30.0)
    pl = Recorded(OptimisticPlanner(g), fly)
    world = np.array([True])
    res = run_trial(g, pl, world, scn.ugvs, scn.uavs, np.random.default_rng(0),
                    record_events=True)
    found = loss.ugv_found_blocked(g, res, pl.decisions)
    # the UAV (3 m/s) reaches the PBP 5 m away in 1.7 s, the UGV (1 m/s) in 5 s
    assert found == ([] if fly else [0])
    # the UGV turns back where it is when the road is seen blocked (1.7 m in with the drone, at
    # the PBP 5 m in without), then drives the 30 m detour
    assert res.cost == pytest.approx(30.0 + 2 * (5.0 / 3.0 if fly else 5.0))


def _three_roads() -> tuple[Scenario, RoadGraph]:
    """s-g over one of three parallel roads a, b, c (uncertain, 20, 22 and 40 m)."""
    nodes = [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 20, "y": 0},
             {"id": "a", "x": 10, "y": 0}, {"id": "b", "x": 10, "y": 3},
             {"id": "c", "x": 10, "y": -15}]
    edges = []
    for mid, half, p in (("a", 10.0, 0.5), ("b", 11.0, 0.3), ("c", 20.0, 0.2)):
        edges += [{"u": "s", "v": mid, "length": half, "p": p},
                  {"u": mid, "v": "g", "length": half}]
    scn = scenario_from_dict({"nodes": nodes, "edges": edges,
                              "ugvs": [{"start": "s", "goal": "g"}], "uavs": [{"start": "s"}]})
    return scn, build_graph(scn)


def test_oracle_keeps_the_true_route_and_the_blocked_optimistic_roads_and_restores() -> None:
    loss = benchmark("loss_sources")
    scn, g = _three_roads()
    state = initial_state(g, scn.ugvs, [0])
    # road a (the optimistic route) blocked, b open: the UGV's true route is b; c does not matter
    pa, pb, pc = (int(np.flatnonzero(np.isclose(g.pbp_p, p))[0]) for p in (0.5, 0.3, 0.2))
    world = np.zeros(g.n_pbps, dtype=bool)
    world[pa] = True
    name = "robot_value_changes"  # the planners' module's estimator, which the oracle replaces
    before = getattr(planners_module, name)
    with loss.oracle_targets(world):
        vcs = getattr(planners_module, name)(g, state, np.random.default_rng(0), 200)
    assert getattr(planners_module, name) is before
    assert vcs[0][pa] > 0 and vcs[0][pb] > 0 and vcs[0][pc] == 0


def test_share_gain_is_the_difference_of_the_shares_on_the_same_seeds() -> None:
    loss = benchmark("loss_sources")
    ctp, bound = np.array([100.0, 120.0]), np.array([50.0, 70.0])  # 50 m to save on each seed
    base, other = np.array([75.0, 95.0]), np.array([60.0, 80.0])    # 50% and 80% of it
    gain, lo, hi = loss.share_gain(ctp, base, other, bound, np.random.default_rng(0))
    assert (gain, lo, hi) == pytest.approx((30.0, 30.0, 30.0))


def test_a_cell_counts_only_the_seeds_on_which_every_run_reached() -> None:
    loss = benchmark("loss_sources")
    rows = []
    for seed, fast_reached in ((0, True), (1, False)):
        for planner, fast, cost, reached in (("ctp", 1.0, 100.0, True),
                                             ("sap-iap", 1.0, 80.0, True),
                                             ("sap-iap", 10.0, 60.0, fast_reached)):
            rows.append({"env": "bridges", "ugvs": 1, "uavs": 1, "seed": seed,
                         "planner": planner, "fast": fast, "cost": cost, "reached": reached,
                         "bound": 50.0, "ugv_found_blocked": 0, "turnback_m": 0.0})
    table = loss.summarise(rows, "sap-iap", 10.0, oracle=False)
    row = table.splitlines()[2].split(" | ")
    # seed 1 is left out: n = 1; 20 of the 50 m saved (40%), 40 with the fast drones (80%)
    assert row[2:4] == ["1", "100.0"] and row[5].startswith("40 ") and row[6].startswith("80 ")
    assert row[7].startswith("+40 ")
