"""The hold action (``MCTSConfig.hold_cost``): a UGV stays where it is until the next observation.

On the two-route graph (direct road 10 m with its PBP 5 m from the start, p = 0.5; certain detour
30 m) the UAV starting beside the UGV sees the PBP after 5 m / 3 m/s = 5/3 s.  Held that long, the
UGV then drives 10 m (open) or 30 m (blocked), an expected 20 m plus the charge ``hold_cost * 5/3``;
driving instead costs 10 + 23.3 q m in hindsight (q: the share of blocked particles, about 0.5), so
holding is worth it for a charge below about 1 m/s and not at 2 m/s.
"""

from __future__ import annotations

import numpy as np
import pytest

from sapcosim.sap.actions import HOLD, check_route
from sapcosim.sap.belief import initial_state
from sapcosim.sap.mcts import MCTSConfig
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
def test_no_hold_without_the_option_or_when_it_costs_more(hold_cost: float | None) -> None:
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


def test_batch_hold_cost_is_a_checked_graph_only_setting(tmp_path) -> None:
    from sapcosim.cosim.batch import _differences, fingerprint
    from sapcosim.cosim.batch_config import ConfigError, expand, load_config

    grid = ('seeds = 1\nplanners = ["sap-iap"]\nteams = [[1, 1]]\n'
            '[[environments]]\nfamily = "bridges"\n')
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text(grid)
    cfg = load_config(cfg_file)
    assert cfg.hold_cost is None and "hold_cost" not in fingerprint(cfg)
    cfg_file.write_text("hold_cost = 0.5\n" + grid)
    cfg = load_config(cfg_file)
    assert cfg.hold_cost == 0.5 and fingerprint(cfg)["hold_cost"] == 0.5
    assert [t["hold_cost"] for t in expand(cfg, tmp_path / "out")] == [0.5]
    for bad, words in (("hold_cost = -1\n", "hold_cost"), ('hold_cost = "yes"\n', "hold_cost"),
                       ('hold_cost = 0.5\nmodes = ["sumo"]\n', "graph simulator only")):
        cfg_file.write_text(bad + grid)
        with pytest.raises(ConfigError, match=words):
            load_config(cfg_file)
    # a folder made without it never held: continuing it with holds is refused
    old = fingerprint(cfg)
    old.pop("hold_cost")
    assert _differences(old, dict(old, hold_cost=0.5)) == ["hold_cost (None -> 0.5)"]
