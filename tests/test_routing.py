"""The graph <-> SUMO mapping of the co-simulation, without SUMO running (lane lengths from the
network file), and the co-simulation's typed settings."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.mission.routing import Router
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import read_net
from sapcosim.sap.errors import InputError
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.speeds import Speeds
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN


def _router(tmp_path: Path) -> tuple[Router, dict[str, float]]:
    """s-g direct (200 m, uncertain) beside the certain detour s-m-g; lane lengths from the file."""
    scn = scenario_from_dict({
        "name": "two-routes",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 200, "y": 0},
                  {"id": "m", "x": 100, "y": -150}],
        "edges": [{"u": "s", "v": "g", "p": 0.3}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    net = scenario_to_net(scn, tmp_path / "two.net.xml")
    lengths = {ln.get("id", ""): float(ln.get("length", "nan"))
               for ln in ET.parse(net).getroot().iter("lane")}
    return Router(read_net(net, keep={"m"}), lengths.__getitem__), lengths


def test_planner_routes_become_sumo_legs(tmp_path: Path) -> None:
    r, _ = _router(tmp_path)
    ng = r.ng
    s, g, m = (ng.vertex(j) for j in "sgm")
    pbp = ng.graph.n_vertices  # the only PBP, on s-g
    direct = ng.roads[int(ng.graph.road_of_pbp[0])]
    assert r.legs((s, -1, 0.0), [s, pbp]) == ([direct.fwd], 0)
    assert r.legs((s, -1, 0.0), [s, pbp, g]) == ([direct.fwd], -1)
    # standing at the PBP, having come from s: back home is the reverse edge
    assert r.legs((s, pbp, 100.0), [s]) == ([direct.rev], -1)
    legs, end = r.legs((s, -1, 0.0), [s, m, g])
    assert end == -1 and legs == [*r.road_edges(s, m), *r.road_edges(m, g)]
    assert r.opposite(direct.fwd) == direct.rev and r.opposite(direct.rev) == direct.fwd
    assert r.pbp_edge(0, s) == direct.fwd and r.pbp_edge(0, g) == direct.rev
    assert r.pbp_name(0) == direct.fwd and r.pbp_of_road(int(ng.graph.road_of_pbp[0])) == 0


def test_sumo_positions_map_onto_the_augmented_graph(tmp_path: Path) -> None:
    r, _ = _router(tmp_path)
    ng = r.ng
    s, g = ng.vertex("s"), ng.vertex("g")
    pbp = ng.graph.n_vertices
    half = float(ng.graph.pbp_half[0])
    fwd = ng.roads[int(ng.graph.road_of_pbp[0])].fwd
    unknown = np.array([UNKNOWN])
    a, b, d = r.position(fwd, 0.25, unknown, 2.5)
    assert (a, b) == (s, pbp) and d == pytest.approx(half / 2)
    assert r.position(fwd, 0.5, unknown, 2.5) == (pbp, -1, 0.0)  # on the PBP itself
    a, b, d = r.position(fwd, 0.75, np.array([OPEN]), 2.5)
    assert (a, b) == (pbp, g) and d == pytest.approx(half / 2)
    # just past a blocked midpoint, before its barrier: still on the side it came from
    just_past = 0.5 + 1.0 / (2 * half)
    assert r.position(fwd, just_past, np.array([BLOCKED]), 2.5) == (s, pbp, pytest.approx(half))


def test_gaps_are_bridged_only_over_roads_known_safe(tmp_path: Path) -> None:
    r, lengths = _router(tmp_path)
    ng = r.ng
    s, m, g = (ng.vertex(j) for j in "smg")
    (sm,), (mg,), (gm,), (ms,) = (r.road_edges(*p) for p in ((s, m), (m, g), (g, m), (m, s)))
    sg, gs = r.pbp_edge(0, s), r.pbp_edge(0, g)
    unknown, open_, blocked = np.array([UNKNOWN]), np.array([OPEN]), np.array([BLOCKED])
    assert r.connect([sm, mg], unknown) == ([sm, mg], None)  # connected already
    # after m -> g, the leg s -> g directly starts at s: the gap is bridged back over g-m-s while
    # the direct road is unknown or blocked (never over it), over it once it is known open
    assert r.connect([mg, sg], unknown) == ([mg, gm, ms, sg], None)
    assert r.connect([mg, sg], blocked) == ([mg, gm, ms, sg], None)
    assert r.connect([mg, sg], open_) == ([mg, gs, sg], None)
    assert r.safe(sm, unknown) and not r.safe(sg, unknown)
    assert r.safe(sg, open_) and not r.safe(sg, blocked)
    assert r.length(ng.passenger_lane[sm]) == lengths[ng.passenger_lane[sm]]
    assert math.isclose(r.length(r.lane(sg)), 200.0, abs_tol=15.0)


def test_settings_reject_unknown_and_bad_values() -> None:
    cfg = CosimConfig.from_mapping({"background_vehicles": 5})
    assert cfg.background_vehicles == 5 and cfg.speeds.uav_mps == pytest.approx(30.0)
    with pytest.raises(InputError, match=r"unknown key 'step_length' in the co-simulation "
                                         r"settings \(did you mean 'step_length_s'\?\)"):
        CosimConfig.from_mapping({"step_length": 0.5})
    with pytest.raises(InputError, match="step_length_s"):
        CosimConfig(step_length_s=0.0)
    with pytest.raises(InputError, match="an integer"):
        CosimConfig(background_vehicles=2.5)  # type: ignore[arg-type]
    with pytest.raises(InputError, match="a number"):
        CosimConfig(ugv_accel_mps2="fast")  # type: ignore[arg-type]
    with pytest.raises(InputError, match="'uav_ratio' must be a positive"):
        CosimConfig(speeds=Speeds(uav_ratio=0.0))
    with pytest.raises(InputError):
        CosimConfig(stall_s=math.inf)
    with pytest.raises(AttributeError):
        cfg.stall_s = 1.0  # type: ignore[misc]


def test_a_turn_the_junction_does_not_offer_takes_only_a_short_detour(tmp_path: Path) -> None:
    """s-m-g with a 20 m dead end m-a: with the turn s-m -> m-g banned, the UGV may go round by
    the dead end (40 m more, within TURN_DETOUR_MAX_M); with the dead end's turns banned too, the
    only detour left is back over s and the direct road, known open (560 m more): not taken, the
    UGV makes the turn itself.  A gap between legs that do not meet at one junction takes any
    detour."""
    scn = scenario_from_dict({
        "name": "banned-turn",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 200, "y": 0},
                  {"id": "m", "x": 100, "y": -150}, {"id": "a", "x": 100, "y": -170}],
        "edges": [{"u": "s", "v": "g", "p": 0.3}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"},
                  {"u": "m", "v": "a"}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    net = scenario_to_net(scn, tmp_path / "banned.net.xml")
    lengths = {ln.get("id", ""): float(ln.get("length", "nan"))
               for ln in ET.parse(net).getroot().iter("lane")}
    r = Router(read_net(net, keep=set("sgma")), lengths.__getitem__)
    ng = r.ng
    s, g, m, a = (ng.vertex(j) for j in "sgma")
    (sm,), (mg,), (ma,), (am,), (ms,), (gm,) = (
        r.road_edges(*p) for p in ((s, m), (m, g), (m, a), (a, m), (m, s), (g, m)))
    sg = r.pbp_edge(0, s)
    known_open = np.array([OPEN])  # the direct road s-g (its PBP) known open
    assert r.connect([sm, mg], known_open) == ([sm, mg], None)
    ng.successors[sm] = [f for f in ng.successors[sm] if f != mg]  # the turn s-m -> m-g banned
    assert ng.successors[am] and mg in ng.successors[am]
    assert r.connect([sm, mg], known_open) == ([sm, ma, am, mg], None)  # by the dead end: 40 m more
    ng.successors[sm] = [f for f in ng.successors[sm] if f != ma]
    ng.successors[am] = [f for f in ng.successors[am] if f != mg]
    # the only detour left: back to s, the direct road, g-m (about 560 m more): a hop
    assert r.detour(sm, mg, known_open) == [sm, ms, sg, gm, mg]
    assert r.connect([sm, mg], known_open) == ([sm], [mg])
    assert r.connect([sm, mg, ma], known_open) == ([sm], [mg, ma])
    # legs that do not meet at one junction (the UGV is elsewhere than the route's start)
    assert r.connect([gm, sg], known_open) == ([gm, ms, sg], None)
