"""A closed road of a few metres seen from inside a junction, on a real cut-out of Bad Hersfeld.

OSM way 304378755 is 8 m of road but 0.2 m of lane between the shapes of its two junctions. The
UGV drives up Wehneberger Strasse (edge 240426516) towards it, SUMO lets it into junction 3089068465
behind the closed lane's barrier, and it sees the closure from there.  The junction offers no
U-turn, so the UGV turns back onto -240426516 itself (a ``turn_back`` event: ``pbp_blocked``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sapcosim.cosim.mission import CosimConfig, Mission
from sapcosim.networks.sumo_net import read_net
from sapcosim.sap.paths import dijkstra
from sapcosim.sap.registry import make_planner

NET = Path(__file__).parent / "data" / "nets" / "bad_hersfeld_wehneberger.net.xml.gz"


def test_a_ugv_turned_from_inside_a_junction_is_put_clear_of_a_closed_roads_barrier() -> None:
    """Put with its front 0.5 m along -240426516, the UGV's rear reached back over the junction
    onto -304378755's 0.2 m lane, where the road's other barrier stands: SUMO counted a collision
    and the mission failed (Bad Hersfeld, CTP 2 x 1, seed 0, in SUMO).  It is now put wholly on
    the lane.  The turn also comes at once: the decision no longer waits 10 s (its limit) for a
    UGV that stands in a junction behind a closure it has just seen to leave the junction."""
    ng = read_net(NET)
    g = ng.graph
    closed = [k for k in range(g.n_pbps) if ng.roads[int(g.road_of_pbp[k])].fwd.lstrip("-")
              == "304378755"]
    assert len(closed) == 1
    world = np.zeros(g.n_pbps, dtype=bool)
    world[closed] = True
    s, j, goal = ng.vertex("278995941"), ng.vertex("3089068465"), ng.vertex("338474027")
    team = [(s, goal)]
    res = Mission(ng, make_planner("optimistic", g, team), world, team, [],
                  np.random.default_rng(0), config=CosimConfig(stall_s=60.0)).run()
    assert res.reached and not res.error
    assert res.collisions == 0
    events = [(e.event, e.status) for e in res.events]
    assert events[:4] == [("depart", ""), ("observe", "open"), ("observe", "blocked"),
                          ("turn_back", "pbp_blocked")]
    assert res.events[3].pbp == res.events[2].pbp == "304378755"  # why it turned back
    assert events[-1] == ("goal", "")
    assert res.events[3].time_s == res.events[2].time_s  # turned at the observation
    # up to the junction, then the shortest way round the closed road: it observes the PBPs of
    # that way (but the one it came up) and drives the graph's metres and the junctions' lanes
    known = np.zeros(g.n_pbps, dtype=bool)
    there = dijkstra(g, {s: 0.0}, known)[0][j]
    dist, prev = dijkstra(g, {j: 0.0}, world)
    on_way, v = [], goal
    while v != j:
        if v >= g.n_vertices:
            on_way.append(ng.roads[int(g.road_of_pbp[v - g.n_vertices])].fwd)
        v = prev[v]
    seen = [e.pbp for e in res.events[4:] if e.event == "observe"]
    before = {e.pbp for e in res.events[:4]}  # Wehneberger Strasse itself, seen open on the way up
    assert sorted(seen) == sorted(set(on_way) - before) and len(seen) == 6
    assert there + dist[goal] <= res.cost_per_ugv[0] <= 1.15 * (there + dist[goal])
