"""The SUMO co-simulation with real libsumo on tiny networks (no mocks)."""

from __future__ import annotations

import gzip
import itertools
import json
import math
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sapcosim.cosim.cli import main
from sapcosim.cosim.mission import CosimConfig, Mission
from sapcosim.cosim.mission.control import PASS_AFTER_S
from sapcosim.cosim.mission.scene import (
    barrier_length,
    midpoint_reachable,
    place_barriers,
    start_sumo,
)
from sapcosim.cosim.runner import MissionSpec, prepare, run_mission
from sapcosim.networks.bundle import BUNDLE_SEED, BUNDLE_UGVS
from sapcosim.networks.generators import ENVIRONMENTS, generate
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import bundled_net, read_net
from sapcosim.networks.sumo_tools import sumo_binary
from sapcosim.sap.gnn.model import weights_record
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial

DIRECT = 200.0  # m, the uncertain road s-g
DETOUR = 2 * math.hypot(100.0, 150.0)  # m, the certain road s-m-g


def two_route_net(tmp_path: Path, p: float) -> Path:
    """s-g direct (200 m, blocking probability p) beside a certain detour s-m-g (360.6 m)."""
    scn = scenario_from_dict({
        "name": "two-routes",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 200, "y": 0},
                  {"id": "m", "x": 100, "y": -150}],
        "edges": [{"u": "s", "v": "g", "p": p}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    return scenario_to_net(scn, tmp_path / "two.net.xml")


def mission(net: Path, planner: str, blocked: bool, uavs: int = 0, fcd: Path | None = None):
    ng = read_net(net)
    team = [(ng.vertex("s"), ng.vertex("g"))]
    pl = make_planner(planner, ng.graph, team, MCTSConfig(rollouts=200))
    world = np.array([blocked])
    m = Mission(ng, pl, world, team, [team[0][0]] * uavs, np.random.default_rng(0), seed=0,
                fcd_path=fcd)
    return ng, m.run()


def optimistic_mission(ng, start: str, goal: str) -> Mission:
    """A mission of the optimistic planner from ``start`` to ``goal`` in the all-blocked world."""
    team = [(ng.vertex(start), ng.vertex(goal))]
    return Mission(ng, make_planner("optimistic", ng.graph, team), np.array([True]), team, [],
                   np.random.default_rng(0))


def test_discovery_only_at_arrival_and_turn_back(tmp_path: Path) -> None:
    net = two_route_net(tmp_path, 0.2)
    fcd = tmp_path / "fcd.xml"
    ng, res = mission(net, "optimistic", blocked=True, fcd=fcd)
    assert res.reached and not res.error
    obs = [e for e in res.events if e.event == "observe"]
    assert len(obs) == 1 and obs[0].robot == "ugv0" and obs[0].status == "blocked"
    # the UGV learned the status exactly at the lane's midpoint ...
    pbp_xy = ng.graph.xy[ng.graph.n_vertices]
    assert math.hypot(obs[0].x - pbp_xy[0], obs[0].y - pbp_xy[1]) < 1.0
    # ... then turned back and took the detour: 100 m there, 100 m back, 360.6 m around
    assert [e.event for e in res.events] == ["depart", "observe", "turn_back", "goal"]
    turn = res.events[2]  # it says why: the PBP it found blocked
    assert (turn.pbp, turn.status) == (obs[0].pbp, "pbp_blocked") and turn.pbp
    assert res.cost_per_ugv[0] == pytest.approx(DIRECT + DETOUR, abs=1.0)
    # no teleport: the recorded trajectory moves continuously except for the U-turn itself
    pts = [(float(t.attrib["time"]), float(v.attrib["x"]), float(v.attrib["y"]))
           for t in ET.parse(fcd).getroot() for v in t if v.get("id") == "ugv0"]
    jumps = [math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in itertools.pairwise(pts)]
    speed_step = CosimConfig().speeds.ugv_mps * CosimConfig().step_length_s
    # beyond one step of driving: the two junctions (the net has no internal lanes) and the U-turn
    assert sum(j > speed_step + 0.5 for j in jumps) <= 3
    assert max(jumps) < 12.0  # the U-turn starts beyond the opposite lane's barrier (6 m)
    assert res.teleports == 0


def test_after_a_turn_back_the_ugv_is_on_its_own_side(tmp_path: Path) -> None:
    """Positions read while a turned-back UGV drives home keep it on the start side of the PBP."""
    net = two_route_net(tmp_path, 0.2)
    ng = read_net(net)
    m = optimistic_mission(ng, "s", "g")
    seen = []
    orig = m._observe_ugvs

    def observe(dt: float) -> bool:
        event = orig(dt)
        u = m.ugvs[0]
        if any(e.event == "turn_back" for e in m.events) and u.move is None and not u.done:
            seen.append(m.control.position(u))
        return event

    m._observe_ugvs = observe  # type: ignore[method-assign]
    assert m.run().reached
    pbp, s = ng.graph.n_vertices, ng.vertex("s")
    on_road = [p for p in seen if pbp in (p[0], p[1])]
    assert on_road and all(p[0] == pbp and p[1] == s for p in on_road), on_road[:3]


def test_open_road_is_driven_through(tmp_path: Path) -> None:
    net = two_route_net(tmp_path, 0.2)
    _, res = mission(net, "optimistic", blocked=False)
    assert res.reached
    assert [(e.event, e.status) for e in res.events if e.event == "observe"] == [("observe", "open")]
    assert res.cost_per_ugv[0] == pytest.approx(DIRECT, abs=0.5)


def test_no_leak_ctp_drives_to_an_unlearned_blocked_pbp(tmp_path: Path) -> None:
    """With p = 0.2 the direct road is worth trying; a planner that knew the closure would not."""
    net = two_route_net(tmp_path, 0.2)
    _, res = mission(net, "ctp", blocked=True)
    assert res.reached
    assert any(e.robot == "ugv0" and e.event == "observe" and e.status == "blocked"
               for e in res.events)
    assert res.cost_per_ugv[0] == pytest.approx(DIRECT + DETOUR, abs=1.0)


def test_the_exact_planner_decides_where_the_ugv_observes(tmp_path: Path) -> None:
    """In SUMO the UGV observes a PBP inside its road, and the exact policy goes on from there
    (it decided only on vertices until 2026-12-25: every such mission stopped with an error)."""
    net = two_route_net(tmp_path, 0.2)
    _, res = mission(net, "exact", blocked=False)
    assert res.reached and res.decisions == 2
    assert res.cost_per_ugv[0] == pytest.approx(DIRECT, abs=0.5)
    _, res = mission(net, "exact", blocked=True)
    assert res.reached
    assert res.cost_per_ugv[0] == pytest.approx(DIRECT + DETOUR, abs=1.0)


def test_uav_observation_interrupts_the_ugv(tmp_path: Path) -> None:
    net = two_route_net(tmp_path, 0.5)
    _, res = mission(net, "sap-dap", blocked=True, uavs=1)
    assert res.reached
    uav_obs = [e for e in res.events if e.robot == "uav0" and e.event == "observe"]
    assert len(uav_obs) == 1 and uav_obs[0].status == "blocked"
    assert not any(e.robot == "ugv0" and e.event == "observe" for e in res.events)
    assert res.decisions >= 2  # the UAV's observation made the team replan
    assert DETOUR - 1.0 < res.cost_per_ugv[0] < DIRECT + DETOUR - 10.0


def test_matches_the_graph_simulator(tmp_path: Path) -> None:
    net = two_route_net(tmp_path, 0.2)
    for blocked in (True, False):
        ng, res = mission(net, "optimistic", blocked=blocked)
        team = [(ng.vertex("s"), ng.vertex("g"))]
        pl = make_planner("optimistic", ng.graph, team)
        ref = run_trial(ng.graph, pl, np.array([blocked]), team, [], np.random.default_rng(0))
        assert res.cost == pytest.approx(ref.cost, abs=0.5)


def test_closed_road_cannot_be_passed(tmp_path: Path) -> None:
    """A vehicle that ignores the co-simulation's stop is held by the barrier at the midpoint."""
    import libsumo

    net = two_route_net(tmp_path, 0.5)
    ng = read_net(net)
    m = optimistic_mission(ng, "s", "g")
    start_sumo(libsumo, ng.path, m.cfg, 0, None)
    try:
        place_barriers(libsumo, m.router, m.world, m.cfg)
        edge = ng.roads[ng.graph.road_of_pbp[0]].fwd
        libsumo.route.add("probe_route", [edge])
        libsumo.vehicle.add("probe", "probe_route", departPos="0", departSpeed="0")
        furthest = 0.0
        for _ in range(400):
            libsumo.simulationStep()
            assert "probe" in libsumo.vehicle.getIDList()  # it never arrives
            furthest = max(furthest, libsumo.vehicle.getLanePosition("probe"))
        assert DIRECT / 2 - 5 < furthest < DIRECT / 2 + CosimConfig().barrier_offset_m
    finally:
        libsumo.close()


def test_cli_run_writes_a_complete_run_folder(tmp_path: Path) -> None:
    out = tmp_path / "run"
    rc = main(["run", "--planner", "sap-liap", "--rollouts", "100", "--out", str(out), "--quiet"])
    assert rc == 0
    for name in ("config.json", "events.csv", "summary.json", "trajectory.png", "fcd.xml",
                 "replay.sumocfg", "replay.add.xml", "gui-settings.xml"):
        assert (out / name).exists(), name
    summary = json.loads((out / "summary.json").read_text())
    config = json.loads((out / "config.json").read_text())
    assert summary["reached"] and summary["cost"] > 0 and summary["decisions"] >= 1
    assert config["rerun"].startswith("cosim run --net ")
    assert config["liap_weights"] == weights_record()  # the predictor's weights, by digest
    assert b"\r" not in (out / "events.csv").read_bytes()  # \n line ends
    # the same configuration gives the same mission
    rc = main(["run", "--planner", "sap-liap", "--rollouts", "100", "--out", str(tmp_path / "b"),
               "--quiet"])
    assert rc == 0
    assert (tmp_path / "b" / "events.csv").read_text() == (out / "events.csv").read_text()
    # the replay loads in SUMO and replays the UGV
    proc = subprocess.run([sumo_binary("sumo"), "-c", "replay.sumocfg", "--no-step-log"],
                          cwd=out, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_unprepared_netgenerate_grid(tmp_path: Path) -> None:
    net = tmp_path / "grid.net.xml"
    subprocess.run([sumo_binary("netgenerate"), "--grid", "--grid.number", "4", "--grid.length",
                    "70", "-o", str(net)], check=True, capture_output=True)
    spec = MissionSpec(str(net), planner="sap-dap", ugvs=2, uavs=1, seed=3, rollouts=100)
    prep = prepare(spec)
    assert prep.net.hazard.startswith("default")
    res, summary = run_mission(spec, None, prep)
    assert res.reached, res.error
    assert summary["teleports"] == 0 and len(res.cost_per_ugv) == 2
    # decisions taken at once, also while a UGV is inside a junction (internal lanes here)
    spec.cosim = spec.cosim.replace(decision_wait_steps=0)
    res0, _ = run_mission(spec, None, prep)
    assert res0.reached, res0.error
    assert res0.cost == pytest.approx(res.cost, rel=0.25)


def test_bundled_nets_are_the_environments() -> None:
    for env in ENVIRONMENTS:
        scn = generate(env, BUNDLE_SEED, BUNDLE_UGVS, 1)
        ng = read_net(bundled_net(env))
        assert len(ng.roads) == len(scn.edges)
        for a, b in zip(scn.edges, ng.scenario.edges, strict=True):
            assert a.p == pytest.approx(b.p) and a.length == pytest.approx(b.length, abs=0.01)
        assert len(ng.designated["starts"]) == BUNDLE_UGVS


@pytest.mark.parametrize("make, message", [
    (lambda d: d / "missing.net.xml", "not found"),
    (lambda d: _write(d / "a.net.xml", "<routes/>"), "not a SUMO network"),
    (lambda d: _write(d / "b.net.xml", "<net><edge"), "not valid XML"),
    (lambda d: _gz(d / "c.net.xml.gz", b"<net><edge"), "not valid XML"),
    (lambda d: _write_bytes(d / "d.net.xml.gz", gzip.compress(b"<net/>")[:12]), "not valid XML"),
    (lambda d: _gz(d / "e.net.xml.gz", b"<routes/>"), "not a SUMO network"),
])
def test_bad_network_files(tmp_path: Path, capsys: pytest.CaptureFixture[str], make,
                           message: str) -> None:
    path = make(tmp_path)
    assert main(["run", "--net", str(path), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
    assert not (tmp_path / "r").exists()


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def _write_bytes(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def _gz(path: Path, data: bytes) -> Path:
    return _write_bytes(path, gzip.compress(data))


def test_a_gzipped_network_is_read_as_sumo_reads_it(tmp_path: Path) -> None:
    net = tmp_path / "bridges.net.xml.gz"
    net.write_bytes(gzip.compress(bundled_net("bridges").read_bytes()))
    plain, packed = read_net(bundled_net("bridges")), read_net(net)
    assert [r.fwd for r in packed.roads] == [r.fwd for r in plain.roads]
    assert packed.graph.n_pbps == plain.graph.n_pbps


def _plain_net(tmp_path: Path, allow: str, edges: list[tuple[str, str]]) -> Path:
    nod = tmp_path / "n.nod.xml"
    edg = tmp_path / "n.edg.xml"
    pts = {"a": (0, 0), "b": (100, 0), "c": (300, 0), "d": (400, 0)}
    nod.write_text("<nodes>" + "".join(f'<node id="{k}" x="{x}" y="{y}"/>'
                                       for k, (x, y) in pts.items()) + "</nodes>")
    body = "".join(f'<edge id="{u}{v}" from="{u}" to="{v}" allow="{allow}"/>'
                   f'<edge id="{v}{u}" from="{v}" to="{u}" allow="{allow}"/>' for u, v in edges)
    edg.write_text(f"<edges>{body}</edges>")
    out = tmp_path / "plain.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-o", str(out)],
                   check=True, capture_output=True)
    return out


def test_bad_team_inputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    foot = _plain_net(tmp_path, "pedestrian", [("a", "b")])
    assert main(["run", "--net", str(foot), "--out", str(tmp_path / "r")]) == 2
    assert "no roads a passenger car may use" in capsys.readouterr().err
    split = _plain_net(tmp_path, "passenger", [("a", "b"), ("c", "d")])
    assert main(["run", "--net", str(split), "--starts", "a", "--goals", "d", "--out",
                 str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ("unreachable" in err[0] or "not connected" in err[0]), err
    assert main(["run", "--net", str(split), "--starts", "zz", "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown junction 'zz'" in err[0]
    assert not (tmp_path / "r").exists()


def test_a_turn_the_junction_does_not_offer(tmp_path: Path) -> None:
    """a-b-c is certain but b forbids the turn ab -> bc; the only other way passes an unknown PBP.

    The UGV must not be routed over the unknown road to get round the missing turn: it makes the
    turn at b itself and goes on along b-c.
    """
    nod = tmp_path / "t.nod.xml"
    nod.write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/>'
                   '<node id="c" x="200" y="0"/><node id="d" x="100" y="100"/></nodes>')
    edges = "".join(
        f'<edge id="{u}{v}" from="{u}" to="{v}" numLanes="1" speed="13.89">{extra}</edge>'
        f'<edge id="{v}{u}" from="{v}" to="{u}" numLanes="1" speed="13.89">{extra}</edge>'
        for u, v, extra in (("a", "b", ""), ("b", "c", ""), ("a", "d", ""),
                            ("d", "c", '<param key="pbp.p" value="0.5"/>')))
    edg = tmp_path / "t.edg.xml"
    edg.write_text(f"<edges>{edges}</edges>")
    con = tmp_path / "t.con.xml"
    con.write_text('<connections><delete from="ab" to="bc"/></connections>')
    net = tmp_path / "t.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-x", str(con),
                    "-o", str(net), "--no-internal-links", "true"], check=True,
                   capture_output=True)
    ng = read_net(net, keep={"a", "c"})
    assert "bc" not in ng.successors["ab"]
    res = optimistic_mission(ng, "a", "c").run()
    assert res.reached, res.error
    assert [e.event for e in res.events] == ["depart", "turn", "goal"]
    assert res.cost == pytest.approx(200.0, abs=5.0)


class _Reckless(Mission):
    """A mission with one reckless car (safe-speed checks off) behind the UGV on its first road."""

    def _add_background(self) -> list[tuple[float, tuple[str, ...]]]:
        import libsumo

        edge = self.ng.roads[0].fwd
        libsumo.route.add("reckless_route", [edge])
        libsumo.vehicle.add("reckless", "reckless_route", depart="3", departPos="0",
                            departSpeed="max")
        libsumo.vehicle.setSpeedMode("reckless", 0)
        libsumo.vehicle.setMaxSpeed("reckless", 40.0)
        libsumo.vehicle.setSpeed("reckless", 40.0)
        return []


def test_a_ugv_collision_fails_the_mission_clearly(tmp_path: Path) -> None:
    scn = scenario_from_dict({
        "name": "long", "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 400, "y": 0},
                                  {"id": "m", "x": 200, "y": -300}],
        "edges": [{"u": "s", "v": "g"}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"}],
        "ugvs": [{"start": "s", "goal": "g"}]})
    ng = read_net(scenario_to_net(scn, tmp_path / "long.net.xml"))
    assert ng.roads[0].fwd == "e0"  # s -> g, the UGV's first road
    team = [(ng.vertex("s"), ng.vertex("g"))]
    res = _Reckless(ng, make_planner("optimistic", ng.graph, team),
                    np.zeros(ng.graph.n_pbps, dtype=bool), team, [], np.random.default_rng(0)).run()
    assert not res.reached
    assert res.error.startswith("UGV collision at") and "reckless with ugv0" in res.error
    assert res.collisions == res.ugv_collisions == 1


def test_two_ugvs_turning_back_on_one_road_do_not_collide(tmp_path: Path) -> None:
    """Both UGVs drive the direct road, the first finds it blocked and both turn back: the
    second is placed only where the first is not (the spots past the far barrier coincide)."""
    ng = read_net(two_route_net(tmp_path, 0.5))
    team = [(ng.vertex("s"), ng.vertex("g"))] * 2
    res = Mission(ng, make_planner("optimistic", ng.graph, team), np.array([True]), team, [],
                  np.random.default_rng(0)).run()
    assert res.reached and res.ugv_collisions == 0 and res.collisions == 0
    assert sum(ev.event == "turn_back" for ev in res.events) == 2


def test_the_barrier_of_a_closed_road_shorter_than_it_stays_on_its_lane(tmp_path: Path) -> None:
    """s - j (100 m), then j - k straight on, uncertain and 0.2 m long (closed), and the UGV's way,
    j - r - g, turning right at j.  A 1 m barrier on the 0.2 m lane reached back into j and held
    the UGV inside the junction for good ('no UGV moved'; Bologna's a53[1][1][0], SAP-DAP 3 x 2
    seed 11); the barrier is as short as its lane needs and the UGV drives through."""
    scn = scenario_from_dict({
        "name": "tiny-closed",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "j", "x": 100, "y": 0},
                  {"id": "k", "x": 100.2, "y": 0}, {"id": "e", "x": 200, "y": 0},
                  {"id": "r", "x": 100, "y": -100}, {"id": "g", "x": 200, "y": -100}],
        "edges": [{"u": "s", "v": "j"}, {"u": "j", "v": "k", "p": 0.5}, {"u": "k", "v": "e"},
                  {"u": "j", "v": "r"}, {"u": "r", "v": "g"}],
        "ugvs": [{"start": "s", "goal": "g"}]})
    ng = read_net(scenario_to_net(scn, tmp_path / "tiny.net.xml", internal_links=True))
    team = [(ng.vertex("s"), ng.vertex("g"))]
    cfg = CosimConfig(stall_s=30.0)
    assert barrier_length(0.2, cfg) == pytest.approx(0.09)
    import libsumo

    m = optimistic_mission(ng, "s", "g")  # (its world: the short road closed)
    start_sumo(libsumo, ng.path, m.cfg, 0, None)
    try:
        place_barriers(libsumo, m.router, m.world, m.cfg)
        libsumo.simulationStep()
        barriers = [v for v in libsumo.vehicle.getIDList() if v.startswith("barrier_")]
        assert len(barriers) == 2  # one per direction
        for v in barriers:
            lane_len = libsumo.lane.getLength(libsumo.vehicle.getLaneID(v))
            assert lane_len < 0.5
            rear = libsumo.vehicle.getLanePosition(v) - libsumo.vehicle.getLength(v)
            assert rear >= 0.0  # nothing of it in the junction
    finally:
        libsumo.close()
    res = Mission(ng, make_planner("optimistic", ng.graph, team), np.array([True]), team, [],
                  np.random.default_rng(0), config=cfg).run()
    assert res.reached and not res.error
    assert [e.event for e in res.events] == ["depart", "goal"]
    assert res.cost_per_ugv[0] == pytest.approx(300.0, abs=12.0)  # (and the junctions' lanes)


def test_a_ugv_drives_up_to_a_closed_roads_midpoint_only_where_it_fits_before_the_barrier():
    """The barrier's front stands 2.5 m past the midpoint (at most 0.1 m before the lane's end),
    1 m long; the UGV keeps 1 m to it and is 3 m long.  On a 4.46 m lane its front would get past
    the midpoint (2.36 m), but it would not fit on the lane (3 m)."""
    cfg = CosimConfig()
    assert not midpoint_reachable(1.5, cfg)
    assert not midpoint_reachable(4.46, cfg)
    assert not midpoint_reachable(5.0, cfg)
    assert midpoint_reachable(5.2, cfg)  # front 3.1 m
    assert midpoint_reachable(28.49, cfg)


@pytest.mark.parametrize("blocked", [True, False])
@pytest.mark.parametrize(("length", "internal"), [(1.5, False), (4.5, True)])
def test_a_closed_road_of_a_few_metres_is_seen_from_the_lane_before(tmp_path: Path,
                                                                    blocked: bool,
                                                                    length: float,
                                                                    internal: bool) -> None:
    """s - a (100 m), a - b uncertain and ``length`` m long (OSM splits roads at every tag
    change), b - g (100 m), and a certain detour s - m - g.  The barrier of a closed 1.5 m road
    fills it, so the UGV cannot drive up to its midpoint: it sees the closure from the end of
    s - a (it stopped there for good, 'no UGV moved', before), turns back because of it and takes
    the detour; an open one it drives through.  On a 4.5 m road the UGV's front could reach the
    midpoint, but the UGV (3 m and its gap) does not fit in front of the barrier, and SUMO does
    not let a vehicle into a junction (with internal lanes, as on OSM networks) it cannot leave:
    it waited at the end of s - a for good too (Brunswick's 10571561#7, 4.46 m, CTP 2 x 1 seed 0
    under the joint tree)."""
    scn = scenario_from_dict({
        "name": "short-pbp",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "a", "x": 100, "y": 0},
                  {"id": "b", "x": 100 + length, "y": 0}, {"id": "g", "x": 200 + length, "y": 0},
                  {"id": "m", "x": 100, "y": -150},
                  {"id": "n", "x": 100, "y": 60}, {"id": "o", "x": 100, "y": -60}],
        "edges": [{"u": "s", "v": "a"}, {"u": "a", "v": "b", "p": 0.3}, {"u": "b", "v": "g"},
                  {"u": "s", "v": "m"}, {"u": "m", "v": "g"},
                  {"u": "a", "v": "n"}, {"u": "a", "v": "o"}],  # a cross street at a
        "ugvs": [{"start": "s", "goal": "g"}]})
    ng = read_net(scenario_to_net(scn, tmp_path / "short.net.xml", internal_links=internal))
    team = [(ng.vertex("s"), ng.vertex("g"))]
    res = Mission(ng, make_planner("optimistic", ng.graph, team), np.array([blocked]), team, [],
                  np.random.default_rng(0), config=CosimConfig(stall_s=30.0)).run()
    assert res.reached and not res.error
    events = [(e.event, e.status) for e in res.events]
    if blocked:
        assert events == [("depart", ""), ("observe", "blocked"), ("turn_back", "pbp_blocked"),
                          ("goal", "")]
        assert res.events[1].x <= 100.0 + 0.5  # from the lane before the short road
        detour = math.hypot(100.0, 150.0) + math.hypot(100.0 + length, 150.0)
        # (a junction's internal lanes are driven too: about 22 m more in all here)
        assert res.cost_per_ugv[0] == pytest.approx(2 * 100.0 + detour + 11.0 * internal,
                                                    abs=11.0 * internal + 3.0)
    else:
        assert events == [("depart", ""), ("observe", "open"), ("goal", "")]
        assert res.cost_per_ugv[0] == pytest.approx(200.0 + length + 5.0 * internal,
                                                    abs=5.0 * internal + 1.0)


def test_a_closed_road_of_a_few_metres_at_the_start_is_seen_from_the_start(tmp_path: Path) -> None:
    """The UGV's first road, s - a, is uncertain, 1.5 m long and closed: its barrier fills the
    lane SUMO would insert the UGV on (Bologna's a77cd, 0.2 m).  The UGV sees the closure from its
    start junction without moving and takes the certain detour s - m - g; it waited to be inserted
    for good before ('no UGV moved')."""
    scn = scenario_from_dict({
        "name": "short-first",
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "a", "x": 1.5, "y": 0},
                  {"id": "g", "x": 101.5, "y": 0}, {"id": "m", "x": 50, "y": -150}],
        "edges": [{"u": "s", "v": "a", "p": 0.3}, {"u": "a", "v": "g"},
                  {"u": "s", "v": "m"}, {"u": "m", "v": "g"}],
        "ugvs": [{"start": "s", "goal": "g"}]})
    ng = read_net(scenario_to_net(scn, tmp_path / "first.net.xml"))
    team = [(ng.vertex("s"), ng.vertex("g"))]
    res = Mission(ng, make_planner("optimistic", ng.graph, team), np.array([True]), team, [],
                  np.random.default_rng(0), config=CosimConfig(stall_s=30.0)).run()
    assert res.reached and not res.error
    assert [(e.event, e.status) for e in res.events] == [
        ("depart", ""), ("observe", "blocked"), ("goal", "")]
    observe = res.events[1]
    assert observe.time_s <= 0.5 and math.hypot(observe.x, observe.y) < 5.0  # where s - a starts
    detour = math.hypot(50.0, 150.0) + math.hypot(51.5, 150.0)
    assert res.cost_per_ugv[0] == pytest.approx(detour, abs=3.0)


def test_a_move_lands_on_its_road_where_another_road_runs_over_it(imported_district: Path) -> None:
    """In Bad Hersfeld the residential Peterstor (25945947#0) runs beside and under the primary
    Peterstor (23979550) for its first 30 m; SUMO maps a move's point to the nearest lane of the
    whole network, so a turn-back onto the residential road landed on the primary one and failed
    the mission ('the move onto 25945947#0 failed').  With the lane's heading the move lands on
    its own road at every point of it."""
    import libsumo

    from sapcosim.cosim.mission.control import UgvControl
    from sapcosim.cosim.mission.placement import Placement
    from sapcosim.cosim.mission.scene import UGV_TYPE
    from sapcosim.cosim.mission.ugv import Ugv

    ng = read_net(imported_district / "district.net.xml")
    m = Mission(ng, make_planner("optimistic", ng.graph, [(0, 1)]),
                np.zeros(ng.graph.n_pbps, dtype=bool), [(0, 1)], [], np.random.default_rng(0))
    start_sumo(libsumo, ng.path, m.cfg, 0, None)
    try:
        control = UgvControl(libsumo, m.router, Placement(libsumo, m.router, m.cfg, []), m.cfg,
                             m.status, m.world, m._emit)
        edge = "25945947#0"
        length = libsumo.lane.getLength(f"{edge}_0")
        spots = [2.0 * i for i in range(int(length / 2.0))]
        for i, _ in enumerate(spots):
            libsumo.route.add(f"r{i}", ["-25945947#1"])
            libsumo.vehicle.add(f"u{i}", f"r{i}", typeID=UGV_TYPE, departPos="last",
                                departSpeed="0")
        libsumo.simulationStep()
        for i, pos in enumerate(spots):
            x, y = libsumo.simulation.convert2D(edge, pos, 0)
            control.move_to(Ugv(f"u{i}", 0, 1), edge, 0, x, y, pos)
        libsumo.simulationStep()
        wrong = [(pos, libsumo.vehicle.getLaneID(f"u{i}")) for i, pos in enumerate(spots)
                 if libsumo.vehicle.getRoadID(f"u{i}") != edge]
        assert not wrong
    finally:
        libsumo.close()


class _Scripted:
    """A planner that gives UGV 0 the routes it is handed, one per decision, then plans as the
    optimistic planner does (the scenario below needs a decision no planner makes reliably)."""

    name = "scripted"

    def __init__(self, graph, routes: list[list[int]]) -> None:
        from sapcosim.sap.planners import OptimisticPlanner

        self.after = OptimisticPlanner(graph)
        self.routes = list(routes)

    def decide(self, state, rng):
        from sapcosim.sap.decision import Decision

        if self.routes:
            return Decision([self.routes.pop(0)], [None] * len(state.uav_xy), 0.0)
        return self.after.decide(state, rng)


PBP_PARAM_XML = '<param key="pbp.p" value="0.3"/>'


def _edge_xml(u: str, v: str, extra: str = "", attrs: str = "") -> str:
    """One plain-XML edge ``uv`` from ``u`` to ``v`` (``attrs``: more attributes, ``extra``: its
    children, a PBP's param say)."""
    return (f'<edge id="{u}{v}" from="{u}" to="{v}" numLanes="1" speed="13.89"{attrs}>'
            f'{extra}</edge>')


def _no_uturn_net(tmp_path: Path, name: str, nodes: dict[str, tuple[float, float]],
                  edges: str) -> Path:
    """netconvert of plain-XML ``nodes`` and ``edges`` with no U-turns (short OSM pieces)."""
    nod = tmp_path / "t.nod.xml"
    nod.write_text("<nodes>" + "".join(f'<node id="{k}" x="{x:g}" y="{y:g}"/>'
                                       for k, (x, y) in nodes.items()) + "</nodes>")
    edg = tmp_path / "t.edg.xml"
    edg.write_text(f"<edges>{edges}</edges>")
    net = tmp_path / name
    subprocess.run([sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-o", str(net),
                    "--no-turnarounds", "true"], check=True, capture_output=True)
    return net


def _pbp_between(ng, a: str, b: str) -> int:
    """The PBP of the road between junctions ``a`` and ``b``."""
    g, ids = ng.graph, ng.scenario.node_ids
    return next(k for k in range(g.n_pbps) if {ids[v] for v in g.pbp_ends[k]} == {a, b})


def test_a_turn_back_past_a_short_lane_stops_at_the_pbp_behind_it(tmp_path: Path) -> None:
    """s - j, then j - q uncertain and 0.4 m long, q - g; from j a 5.3 m uncertain spur j - p (OSM
    has such pieces: Bad Hersfeld's Sandweg), no U-turns.  The UGV drives onto the short road,
    observes its PBP at once and is sent back to the spur's PBP.  The short road's opposite lane
    cannot hold it, so the turn lands on the spur: at the spur's PBP (2.65 m along), where it
    observes it.  It used to land 4.5 m along (a UGV's length and gap), past the PBP unobserved
    and past its stop, and SUMO drove it off the spur's end ("Vehicle 'ugv0' is not known")."""
    pbp = PBP_PARAM_XML
    edges = "".join(_edge_xml(u, v, extra, ln) + _edge_xml(v, u, extra, ln)
                    for u, v, ln, extra in (("s", "j", "", ""), ("j", "q", ' length="0.4"', pbp),
                                            ("q", "g", "", ""), ("j", "p", ' length="5.3"', pbp)))
    net = _no_uturn_net(tmp_path, "spur.net.xml", {"s": (0, 0), "j": (100, 0), "q": (130, 0),
                                                   "g": (230, 0), "p": (100, 30)}, edges)
    ng = read_net(net, keep={"p"})
    g = ng.graph
    k_jq = _pbp_between(ng, "j", "q")
    k_jp = 1 - k_jq
    s, j = ng.vertex("s"), ng.vertex("j")
    # to the short road's PBP; then back to j (the UGV is on the short road) and up the spur
    routes = [[s, j, g.pbp_node(k_jq)], [j, g.pbp_node(k_jp)]]
    team = [(s, ng.vertex("g"))]
    m = Mission(ng, _Scripted(g, routes), np.zeros(2, dtype=bool), team, [],
                np.random.default_rng(0), config=CosimConfig(stall_s=30.0))
    res = m.run()
    assert res.reached and not res.error
    names = [m.router.pbp_name(k) for k in (k_jq, k_jp)]
    assert [(e.event, e.pbp) for e in res.events][:4] == [
        ("depart", ""), ("observe", names[0]), ("turn_back", ""), ("observe", names[1])]
    spur = res.events[3]
    assert math.hypot(spur.x - g.xy[g.pbp_node(k_jp)][0],
                      spur.y - g.xy[g.pbp_node(k_jp)][1]) < 0.3  # at the spur's PBP
    assert res.events[-1].event == "goal"


def test_a_closed_lane_of_a_few_metres_is_seen_while_waiting_to_turn_onto_it(
        tmp_path: Path) -> None:
    """s - j, a one-way uncertain road j -> q (30 m), and from j a 0.47 m uncertain spur j - p
    (Helsinki's Siltavuorenpenger); both closed.  The UGV finds j -> q closed at its PBP, reverses
    up it to j and is sent to the spur's PBP: a turn onto the spur that it makes itself, for which
    it waits at j for room.  The spur's barrier fills that lane, so the room never comes: the UGV
    sees the closure from where it waits (it waited for good before, 'no UGV moved') and goes
    round by the certain s - m - g."""
    pbp, edge = PBP_PARAM_XML, _edge_xml
    edges = (edge("s", "j") + edge("j", "s") + edge("j", "q", pbp)
             + edge("q", "g") + edge("g", "q") + edge("j", "p", pbp, ' length="0.47"')
             + edge("p", "j", pbp, ' length="0.47"') + edge("s", "m") + edge("m", "s")
             + edge("m", "g") + edge("g", "m"))
    net = _no_uturn_net(tmp_path, "oneway.net.xml",
                        {"s": (0, 0), "j": (100, 0), "q": (130, 0), "g": (230, 0), "p": (100, 30),
                         "m": (115, -150)}, edges)
    ng = read_net(net, keep={"s", "j", "p", "q", "g"})
    g = ng.graph
    k_jq = _pbp_between(ng, "j", "q")
    k_jp = 1 - k_jq
    assert g.pbp_oneway[k_jq] and not g.pbp_oneway[k_jp]
    s, j = ng.vertex("s"), ng.vertex("j")
    routes = [[s, j, g.pbp_node(k_jq)], [j, g.pbp_node(k_jp)]]
    team = [(s, ng.vertex("g"))]
    m = Mission(ng, _Scripted(g, routes), np.ones(2, dtype=bool), team, [],
                np.random.default_rng(0), config=CosimConfig(stall_s=30.0))
    res = m.run()
    assert res.reached and not res.error
    names = [m.router.pbp_name(k) for k in (k_jq, k_jp)]
    got = [(e.event, e.pbp, e.status) for e in res.events]
    assert got[:4] == [("depart", "", ""), ("observe", names[0], "blocked"),
                       ("turn_back", names[0], "pbp_blocked"), ("observe", names[1], "blocked")]
    assert got[-1][0] == "goal"
    assert res.events[3].time_s - res.events[2].time_s < 5.0  # once back at j


def test_a_closed_lane_of_a_few_metres_is_seen_while_waiting_to_turn_back_onto_it(
        tmp_path: Path) -> None:
    """s - j, a two-way uncertain road j - q of 9.5 m, q - g, and from j a 1 m uncertain spur
    j - p; a certain detour s - m - g; no U-turns; both uncertain roads closed (Bad Hersfeld's
    Bahnhofstrasse and the short piece beside it).  The UGV finds j - q closed at its PBP and is
    sent back to the spur's PBP.  The other side of j - q cannot hold it past its barrier, so it
    would turn straight onto the spur, whose barrier fills that lane: it waited for room for good
    ('no UGV moved for 600 s', CTP 3 x 0, Bad Hersfeld, seed 1, under the co-simulation's rules 2).
    It now sees the spur closed from where it stands, 5 m from j, and goes round by m."""
    pbp, edge = PBP_PARAM_XML, _edge_xml
    short, spur = ' length="9.5"', ' length="1.0"'
    edges = (edge("s", "j") + edge("j", "s") + edge("j", "q", pbp, short)
             + edge("q", "j", pbp, short) + edge("q", "g") + edge("g", "q")
             + edge("j", "p", pbp, spur) + edge("p", "j", pbp, spur) + edge("s", "m")
             + edge("m", "s") + edge("m", "g") + edge("g", "m"))
    net = _no_uturn_net(tmp_path, "back.net.xml",
                        {"s": (0, 0), "j": (100, 0), "q": (110, 0), "g": (210, 0), "p": (100, 1),
                         "m": (105, -150)}, edges)
    ng = read_net(net, keep={"s", "j", "p", "q", "g"})
    g = ng.graph
    k_jq = _pbp_between(ng, "j", "q")
    k_jp = 1 - k_jq
    assert not g.pbp_oneway[k_jq] and not g.pbp_oneway[k_jp]
    s, j = ng.vertex("s"), ng.vertex("j")
    routes = [[s, j, g.pbp_node(k_jq)], [j, g.pbp_node(k_jp)]]
    team = [(s, ng.vertex("g"))]
    m = Mission(ng, _Scripted(g, routes), np.ones(2, dtype=bool), team, [],
                np.random.default_rng(0), config=CosimConfig(stall_s=30.0))
    res = m.run()
    assert res.reached and not res.error
    names = [m.router.pbp_name(k) for k in (k_jq, k_jp)]
    got = [(e.event, e.pbp, e.status) for e in res.events]
    assert got[:3] == [("depart", "", ""), ("observe", names[0], "blocked"),
                       ("observe", names[1], "blocked")]
    assert ("turn_back", names[0], "pbp_blocked") in got
    assert got[-1][0] == "goal"
    assert res.events[2].time_s - res.events[1].time_s < 5.0  # from where it stopped
    seen = res.events[2]
    x_j, y_j = g.xy[j]
    assert math.hypot(seen.x - x_j, seen.y - y_j) < 10.0


class _ScriptedTeam:
    """A planner that hands the team the routes it is given, one list per decision (None in a
    UGV's slot: the optimistic planner's route for it), then plans as the optimistic planner."""

    name = "scripted"

    def __init__(self, graph, routes: list[list[list[int] | None]]) -> None:
        from sapcosim.sap.planners import OptimisticPlanner

        self.after = OptimisticPlanner(graph)
        self.routes = list(routes)

    def decide(self, state, rng):
        from sapcosim.sap.decision import Decision

        dec = self.after.decide(state, rng)
        if self.routes:
            script = self.routes.pop(0)
            dec = Decision([r if r is not None else o for r, o in zip(script, dec.ugv_routes,
                                                                      strict=True)],
                           dec.uav_targets, 0.0)
        return dec


def test_a_ugv_reversing_up_a_one_way_road_squeezes_past_a_teammate_behind_it(
        tmp_path: Path) -> None:
    """s - j, a one-way road j -> k (200 m) with an uncertain PBP at its middle, k - g, and the
    detour j - m - g; no U-turns.  UGV 0 drives from s to the PBP (open); then it is sent back
    by j - m - g and reverses up j -> k, while UGV 1, 50 m behind it from t, drives onto j -> k on
    its shortest way.  UGV 1 waits behind the reversing UGV 0, which waits for room behind it:
    neither moved again ('no UGV moved', Bad Hersfeld CTP 2 x 1 seed 2 in SUMO, on 23523956#0).
    After 5 s UGV 0 squeezes past to j, the rest of the lane counted as driven, and both
    reach their goals."""
    pbp, edge = PBP_PARAM_XML, _edge_xml
    edges = (edge("t", "s") + edge("s", "t") + edge("s", "j") + edge("j", "s") + edge("j", "k", pbp)
             + edge("k", "g") + edge("g", "k") + edge("j", "m") + edge("m", "j") + edge("m", "g")
             + edge("g", "m"))
    net = _no_uturn_net(tmp_path, "pass.net.xml",
                        {"t": (-50, 0), "s": (0, 0), "j": (100, 0), "k": (300, 0), "g": (400, 0),
                         "m": (200, -150)}, edges)
    ng = read_net(net, keep={"t", "s", "j", "k", "g", "m"})
    g = ng.graph
    k_jk = _pbp_between(ng, "j", "k")
    assert g.pbp_oneway[k_jk]
    t, s, j, m_, goal = (ng.vertex(v) for v in ("t", "s", "j", "m", "g"))
    team = [(s, goal), (t, goal)]
    script: list[list[list[int] | None]] = [[[s, j, g.pbp_node(k_jk)], [t, s, j, g.pbp_node(k_jk)]],
                                            [[j, m_, goal], None]]
    res = Mission(ng, _ScriptedTeam(g, script), np.zeros(1, dtype=bool), team, [],
                  np.random.default_rng(0), config=CosimConfig(stall_s=30.0)).run()
    assert res.reached and not res.error
    assert res.ugv_collisions == 0
    got = [(e.robot, e.event) for e in res.events if e.robot == "ugv0"]
    assert got[:4] == [("ugv0", "depart"), ("ugv0", "observe"), ("ugv0", "turn_back"),
                       ("ugv0", "turn")]  # (the turn: past UGV 1 at j, onto j - m)
    ev0 = [e for e in res.events if e.robot == "ugv0"]
    assert ev0[3].time_s - ev0[2].time_s >= PASS_AFTER_S  # it reversed, then waited 5 s
    assert ev0[3].x > 100.0 + 10.0  # from well up j -> k (j at x = 100 m), past UGV 1
    # UGV 0: s -> j -> the PBP, back to j (reversed or passed: driven), then j - m - g; UGV 1:
    # t -> s -> j -> k -> g (the lanes' metres; the junctions' internal lanes add 10-25 m)
    p = g.pbp_node(k_jk)
    ugv0 = g.length(s, j) + 2 * g.length(j, p) + g.length(j, m_) + g.length(m_, goal)
    ugv1 = g.length(t, s) + g.length(s, j) + g.length(j, p) + g.length(p, ng.vertex("k")) + \
        g.length(ng.vertex("k"), goal)
    assert 0.0 < res.cost_per_ugv[0] - ugv0 < 30.0
    assert 0.0 < res.cost_per_ugv[1] - ugv1 < 30.0


def test_traffic_that_follows_a_reversing_ugv_onto_a_one_way_road_gives_up(
        tmp_path: Path) -> None:
    """The road of the squeeze test, one UGV and a car of the user's own traffic that drives s -> j
    -> k -> g behind it.  The UGV drives to the PBP of j -> k (open) and is sent back by j - m -
    g; it reverses up j -> k while the car drives onto j -> k behind it and stops there.  The car
    waits behind the UGV, which waits for room behind it, and SUMO gives up only a lane's first
    vehicle in a jam: neither moved again ('no UGV moved for 600 s', Bad Hersfeld CTP 2 x 0 with
    133 background vehicles, soak seed 596946).  After ``background_stuck_s`` the car gives up,
    as in any jam, and the UGV reverses to j and reaches its goal."""
    pbp, edge = PBP_PARAM_XML, _edge_xml
    edges = (edge("t", "s") + edge("s", "t") + edge("s", "j") + edge("j", "s") + edge("j", "k", pbp)
             + edge("k", "g") + edge("g", "k") + edge("j", "m") + edge("m", "j") + edge("m", "g")
             + edge("g", "m"))
    net = _no_uturn_net(tmp_path, "follow.net.xml",
                        {"t": (-50, 0), "s": (0, 0), "j": (100, 0), "k": (300, 0), "g": (400, 0),
                         "m": (200, -150)}, edges)
    routes = tmp_path / "car.rou.xml"
    routes.write_text('<routes><vehicle id="car" depart="2"><route edges="ts sj jk kg"/>'
                      "</vehicle></routes>")
    ng = read_net(net, keep={"t", "s", "j", "k", "g", "m"})
    g = ng.graph
    k_jk = _pbp_between(ng, "j", "k")
    s, j, m_, goal = (ng.vertex(v) for v in ("s", "j", "m", "g"))
    script: list[list[list[int] | None]] = [[[s, j, g.pbp_node(k_jk)]], [[j, m_, goal]]]
    cfg = CosimConfig(stall_s=60.0, background_stuck_s=20.0, route_files=(str(routes),))
    res = Mission(ng, _ScriptedTeam(g, script), np.zeros(1, dtype=bool), [(s, goal)], [],
                  np.random.default_rng(0), config=cfg).run()
    assert res.reached and not res.error
    assert res.collisions == 0 and res.background_removed == 1
    got = [e.event for e in res.events]
    assert got[:3] == ["depart", "observe", "turn_back"] and got[-1] == "goal"
    back, end = res.events[2], res.events[-1]
    assert end.time_s - back.time_s >= 20.0  # it waited for the car to give up
