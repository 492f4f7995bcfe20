import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.errors import TooLargeError
from sapcosim.sap.exact import ExactCTP, clairvoyant_cost, exact_values
from sapcosim.sap.graph import build_graph
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import OPEN
from tests.helpers import load, two_routes


def test_two_routes_closed_form():
    scn, g = two_routes()
    vals = exact_values(g, *scn.ugvs[0])
    assert vals["exact_ctp"] == pytest.approx(25.0)
    assert vals["clairvoyant"] == pytest.approx(20.0)


@pytest.mark.parametrize("p, detour, exact, clair", [
    # try the direct road: (1-p)*10 + p*(5 + 5 + detour)
    (0.2, 30.0, 0.8 * 10 + 0.2 * 40, 0.8 * 10 + 0.2 * 30),
    # a short detour beats gambling: 12 < 0.5*10 + 0.5*22
    (0.5, 12.0, 12.0, 0.5 * 10 + 0.5 * 12),
    # always open: the direct road
    (0.0, 30.0, 10.0, 10.0),
    (0.9, 30.0, 30.0, 0.1 * 10 + 0.9 * 30),
])
def test_two_routes_family(p, detour, exact, clair):
    scn, g = two_routes(p, detour)
    vals = exact_values(g, *scn.ugvs[0])
    assert vals["exact_ctp"] == pytest.approx(exact)
    assert vals["clairvoyant"] == pytest.approx(clair)


def test_series_of_two_uncertain_roads():
    # s -(10, p=.5)- a -(10, p=.5)- g, and a certain detour s-g of 50.
    # Optimal: try; if the first PBP is blocked, back (10) + 50; at a, try the second:
    # second blocked -> back 5 to a, then a->s 10 and detour 50.
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "a", "x": 10, "y": 0},
                  {"id": "g", "x": 20, "y": 0}, {"id": "m", "x": 10, "y": 40}],
        "edges": [{"u": "s", "v": "a", "p": 0.5}, {"u": "a", "v": "g", "p": 0.5},
                  {"u": "s", "v": "m", "length": 25}, {"u": "m", "v": "g", "length": 25}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    g = build_graph(scn)
    # V(a) = 5 + .5*5 + .5*(5 + 10 + 50) = 40 >? going back 10+50 = 60: try -> 40
    v_a = 5 + 0.5 * 5 + 0.5 * (5 + 10 + 50)
    v_s = 5 + 0.5 * (5 + 50) + 0.5 * (5 + v_a)
    assert ExactCTP(g, 2).value(0) == pytest.approx(min(v_s, 50.0))
    assert clairvoyant_cost(g, 0, 2) == pytest.approx(0.25 * 20 + 0.75 * 50)


def test_matches_independent_solver(reference_values):
    for name, ref in reference_values.items():
        scn, g = load(name)
        vals = exact_values(g, *scn.ugvs[0])
        assert vals["exact_ctp"] == pytest.approx(ref["exact_ctp"], abs=1e-5), name
        assert vals["clairvoyant"] == pytest.approx(ref["clairvoyant"], abs=1e-5), name


def test_conditioning_on_solvable_worlds():
    # the only route is uncertain: every solvable world has it open
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 10, "y": 0}],
        "edges": [{"u": "s", "v": "g", "p": 0.7}],
        "ugvs": [{"start": "s", "goal": "g"}],
    })
    vals = exact_values(build_graph(scn), 0, 1)
    assert vals == pytest.approx({"exact_ctp": 10.0, "clairvoyant": 10.0})


def test_too_large_is_refused():
    scn = generate("random", 0)
    with pytest.raises(TooLargeError):
        ExactCTP(build_graph(scn), scn.ugvs[0][1])


def test_a_large_graph_is_refused_before_any_work():
    n = 2500  # one uncertain road, but all-pairs distances would need n^2 floats per belief
    scn = scenario_from_dict({
        "nodes": [{"id": str(i), "x": float(i), "y": 0.0} for i in range(n)],
        "edges": [{"u": str(i), "v": str(i + 1), "p": 0.5 if i == 0 else 0.0}
                  for i in range(n - 1)] + [{"u": "0", "v": "2", "length": 5.0}],
        "ugvs": [{"start": "0", "goal": str(n - 1)}]})
    with pytest.raises(TooLargeError, match="limited to 2000"):
        ExactCTP(build_graph(scn), n - 1)


def _inside(pos, status=None):
    """The exact planner's route for the two-routes UGV standing at ``pos`` (a, b, metres from a)."""
    from sapcosim.sap.belief import initial_state
    from sapcosim.sap.planners import ExactPlanner

    scn, g = two_routes()
    planner = ExactPlanner(g, *scn.ugvs[0])
    state = initial_state(g, scn.ugvs, [])
    if status is not None:
        state.status[:] = status
    state.ugv_pos[0] = pos
    return planner.decide(state, None).ugv_routes[0], g  # type: ignore[arg-type]


def test_exact_planner_decides_inside_a_road():
    # In SUMO a decision comes where the UGV is when it observes a PBP: inside a road.  Two
    # routes: s-g direct (10 m, its PBP at 5 m, p = 0.5), the detour s-m-g (15 + 15 m); V(s) = 25.
    scn, g = two_routes()
    s, gl, m = (scn.node_ids.index(k) for k in ("s", "g", "m"))
    node = g.pbp_node(0)
    # 3 m from s towards m: on to m and g (12 + 15 = 27) beats back to s (3 + 25 = 28)
    route, _ = _inside((s, m, 3.0))
    assert route == [m, gl]
    # 1 m from s: back to s (1 + 25 = 26) and the gamble, against 14 + 15 = 29
    route, _ = _inside((s, m, 1.0))
    assert route == [s, node]
    # 2 m from s towards the unknown PBP: observe it (3 + 0.5 (5 + 30) + 0.5 * 5 = 23 < 27)
    route, _ = _inside((s, node, 2.0))
    assert route == [node]
    # past the PBP, found open, 1 m on: on to g (4 m), not back (1 + 5)
    route, _ = _inside((node, gl, 1.0), status=[OPEN])
    assert route == [gl]
