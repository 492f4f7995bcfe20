"""The public Python API (sap.api, cosim.api), the README's examples included."""

from __future__ import annotations

import math
import re
from pathlib import Path

import networkx as nx
import numpy as np
import pytest

from sapcosim import sap
from sapcosim.sap.api import Problem
from sapcosim.sap.errors import InputError

README = Path(__file__).resolve().parents[1] / "README.md"
DETOUR = 2 * math.hypot(100.0, 150.0)


def _example(marker: str) -> str:
    text = README.read_text()
    m = re.search(rf"<!-- {marker} -->\n```python\n(.*?)```\n<!-- /{marker} -->", text, re.S)
    assert m, f"README has no {marker} block"
    return m.group(1)


def two_routes(graph: nx.Graph) -> nx.Graph:
    graph.add_nodes_from([("s", {"x": 0, "y": 0}), ("m", {"x": 100, "y": -150}),
                          ("g", {"x": 200, "y": 0})])
    return graph


def test_the_readme_example_runs(capsys: pytest.CaptureFixture[str]) -> None:
    exec(compile(_example("api-example"), "README.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "UgvStep(nodes=[], observe=None) ('s', 'g')"  # it holds
    assert float(lines[2]) == pytest.approx(DETOUR)


def test_the_readme_sumo_example_runs(capsys: pytest.CaptureFixture[str]) -> None:
    exec(compile(_example("api-sumo-example"), "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[1].startswith("True ")


def test_outcome_in_the_users_ids() -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    assert problem.uncertain_roads == [("s", "g")]
    blocked = problem.simulate("optimistic", world={("s", "g"): True})
    assert blocked.reached and blocked.blocked_found == [("s", "g")]
    assert blocked.cost == pytest.approx(200.0 + DETOUR)  # to the PBP (100 m), back, detour
    assert blocked.world == {("s", "g"): True}
    open_ = problem.simulate("optimistic", world={("s", "g"): False})
    assert open_.cost == pytest.approx(200.0) and open_.blocked_found == []
    known = problem.plan("optimistic", known={("s", "g"): True})
    assert known.ugvs[0] == sap.UgvStep(["s", "m", "g"], None)


def test_a_digraph_two_way_streets_are_one_road_and_one_way_streets_stay_one_way() -> None:
    G = two_routes(nx.DiGraph())
    G.add_edge("s", "g", p=0.5, length=200.0)
    G.add_edge("g", "s", p=0.5, length=200.0)  # the same street the other way
    G.add_edge("s", "m")
    G.add_edge("m", "g")  # one-way detour s -> m -> g
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    edges = problem.scenario.edges
    assert len(edges) == 3
    assert [e.oneway for e in edges] == [False, True, True]
    assert problem.uncertain_roads == [("s", "g")]
    out = problem.simulate("optimistic", world={("s", "g"): True})
    assert out.cost == pytest.approx(200.0 + DETOUR)


def test_a_multigraph_keeps_parallel_roads_apart() -> None:
    """Two roads between s and g: a certain 300 m one and an uncertain 200 m one (a helper vertex
    splits the second; it never shows in what comes back)."""
    G = two_routes(nx.MultiGraph())
    k_long = G.add_edge("s", "g", length=300.0)
    k_short = G.add_edge("s", "g", length=200.0, p=0.5)
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    assert problem.uncertain_roads == [("s", "g", k_short)]
    blocked = problem.simulate("optimistic", world={("s", "g", k_short): True})
    assert blocked.blocked_found == [("s", "g", k_short)]
    assert blocked.cost == pytest.approx(2 * 50.0 + 300.0)  # the PBP sits 50 m along
    plan = problem.plan("optimistic")
    assert plan.ugvs[0] == sap.UgvStep(["s"], ("s", "g", k_short))
    assert k_long != k_short


def test_a_shared_hazard_is_one_status() -> None:
    G = two_routes(nx.Graph())
    G.add_node("h", x=100, y=10)
    G.add_edge("s", "h", p=0.4, hazard="bridge")
    G.add_edge("h", "g", p=0.4, hazard="bridge")
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    assert problem.graph.n_groups == 1
    out = problem.simulate("optimistic", world={("h", "s"): True})  # either way round
    assert len(out.world) == 2 and all(out.world.values())
    assert out.cost == pytest.approx(2 * 0.5 * math.hypot(100, 10) + DETOUR)


@pytest.mark.parametrize("build, message", [
    (lambda G: G.nodes["m"].pop("x"), "node 'm' has no 'x'/'y' coordinates"),
    (lambda G: G.graph.update(crs="epsg:4326"), "longitude/latitude"),
    (lambda G: G.edges["s", "m"].update(p=1.5), "outside [0, 1]"),
    (lambda G: G.edges["s", "m"].update(length="long"), "must be a number"),
])
def test_bad_graphs_are_one_clear_error(build, message: str) -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    build(G)
    with pytest.raises(InputError, match=re.escape(message)):
        Problem.from_networkx(G, ugvs=[("s", "g")])


def test_bad_calls_are_one_clear_error() -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    with pytest.raises(InputError, match="UGV node 'x' is not in the graph"):
        Problem.from_networkx(G, ugvs=[("x", "g")])
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    with pytest.raises(InputError, match="not an uncertain road"):
        problem.simulate("optimistic", world={("s", "m"): True})
    with pytest.raises(InputError, match="decide"):
        problem.simulate(object())  # type: ignore[arg-type]
    with pytest.raises(InputError, match="from_networkx"):
        sap.build_graph(G)  # type: ignore[arg-type]
    assert sap.Scenario.from_networkx(G, [("s", "g")]).node_ids == ["s", "m", "g"]


@pytest.mark.parametrize("call, message", [
    # 0 rollouts returned no action (a UGV at its start read as done); a NaN hold charge drove
    # 675 m where the plan was 179 m; "100" rollouts and a negative seed failed deep inside
    (lambda pr: pr.plan("ctp", rollouts=0), "MCTSConfig.rollouts must be an integer >= 1"),
    (lambda pr: pr.simulate("sap-iap", rollouts="100"), "MCTSConfig.rollouts must be an integer"),
    (lambda pr: pr.simulate("sap-iap", rollouts=50, hold_cost=float("nan")),
     "MCTSConfig.hold_cost must be a finite number >= 0 or None"),
    (lambda pr: pr.simulate("sap-iap", rollouts=50, hold_cost=-100), "MCTSConfig.hold_cost"),
    (lambda pr: pr.plan("ctp", seed=-1), "seed must be an integer >= 0"),
    (lambda pr: pr.simulate("ctp", seed=None), "seed must be an integer >= 0, not None"),
    (lambda pr: pr.plan("ctp", known=[("s", "g")]), "known: a mapping road -> blocked"),
    (lambda pr: pr.plan("ctp", known={("s", "g"): "no"}), "True (blocked) or False (open)"),
    (lambda pr: pr.simulate("ctp", world=[("s", "g")]), "world: a mapping road -> blocked"),
    (lambda pr: pr.road(-1), "no PBP -1 (this problem has 1, 0-0)"),
    (lambda pr: pr.road(99), "no PBP 99"),
])
def test_bad_settings_are_one_clear_error(call, message: str) -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    problem = Problem.from_networkx(G, ugvs=[("s", "g")], uavs=["s"])
    with pytest.raises(InputError, match=re.escape(message)):
        call(problem)


def test_bad_arguments_of_from_networkx_are_one_clear_error() -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    with pytest.raises(InputError, match=re.escape("ugvs: a list of (start, goal) pairs")):
        Problem.from_networkx(G, ugvs=("s", "g"))  # type: ignore[arg-type]
    with pytest.raises(InputError, match="uavs: a list of start nodes"):
        Problem.from_networkx(G, ugvs=[("s", "g")], uavs="sg")
    with pytest.raises(InputError, match="G must be a networkx graph, not NoneType"):
        Problem.from_networkx(None, ugvs=[("s", "g")])
    # a projected CRS whose text names 4326 (its datum) is metres; another geographic one is not
    pyproj = pytest.importorskip("pyproj")
    G.graph["crs"] = pyproj.CRS.from_wkt(pyproj.CRS("EPSG:32633").to_wkt())
    Problem.from_networkx(G, ugvs=[("s", "g")])
    G.graph["crs"] = "EPSG:4269"
    with pytest.raises(InputError, match="longitude/latitude"):
        Problem.from_networkx(G, ugvs=[("s", "g")])
    G.graph["crs"] = "+proj=longlat +datum=WGS84 +no_defs"  # (read lower-cased, it passed)
    with pytest.raises(InputError, match="longitude/latitude"):
        Problem.from_networkx(G, ugvs=[("s", "g")])
    del G.graph["crs"]
    # pairs as lists, in a tuple, are pairs
    assert len(Problem.from_networkx(G, ugvs=(["s", "g"], ["g", "s"])).team) == 2  # type: ignore[arg-type]


def test_seeded_missions_repeat() -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5)
    G.add_edge("s", "m")
    G.add_edge("m", "g")
    problem = Problem.from_networkx(G, ugvs=[("s", "g")], uavs=["s"])
    a = problem.simulate("sap-dap", seed=3, rollouts=100)
    b = problem.simulate("sap-dap", seed=3, rollouts=100)
    assert a.cost == b.cost and a.world == b.world
    assert np.isfinite(a.cost)


def test_either_direction_of_a_two_way_street_names_it_and_nothing_else_does() -> None:
    """osmnx: a two-way street is two edges, whose keys need not agree; a one-way street's
    reverse is not the street (here it is another, certain, road)."""
    G = two_routes(nx.MultiDiGraph())
    G.add_edge("s", "g", key=0, p=0.5, length=200.0)
    G.add_edge("g", "s", key=1, p=0.5, length=200.0)
    G.add_edge("s", "m", key=0, p=0.3)  # one-way, uncertain
    G.add_edge("m", "s", key=0, length=500.0)  # a certain road the other way
    G.add_edge("m", "g", key=0)
    G.add_edge("g", "m", key=0)
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    assert problem.pbp(("g", "s", 1)) == problem.pbp(("s", "g", 0))
    with pytest.raises(InputError, match="not an uncertain road"):
        problem.pbp(("m", "s", 0))
    out = problem.simulate("optimistic", world={("g", "s", 1): True, ("s", "m", 0): False})
    assert out.blocked_found == [("s", "g", 0)] and out.reached


def test_a_nan_hazard_is_no_hazard() -> None:
    G = two_routes(nx.Graph())
    G.add_edge("s", "g", p=0.5, hazard=float("nan"))
    G.add_edge("s", "m", p=0.5, hazard=float("nan"))
    G.add_edge("m", "g")
    problem = Problem.from_networkx(G, ugvs=[("s", "g")])
    assert problem.graph.n_groups == 2


def test_bad_counts_of_a_sumo_problem_are_one_clear_error() -> None:
    from sapcosim.cosim.api import sumo_problem
    from sapcosim.networks.sumo_net import bundled_net

    net = bundled_net("bridges")
    for kwargs, message in (({"ugvs": 0}, "ugvs must be an integer >= 1, not 0"),
                            ({"ugvs": 1.5}, "ugvs must be an integer >= 1"),
                            ({"uavs": -1}, "uavs must be an integer >= 0, not -1"),
                            ({"seed": -3}, "seed must be an integer >= 0"),
                            ({"ugvs": "v5"}, "ugvs: a count, or a list")):
        with pytest.raises(InputError, match=re.escape(message)):
            sumo_problem(net, **kwargs)  # (ugvs 0 was a ZeroDivisionError deep inside)
    # any iterable of pairs, and numpy's integers, are what they were
    assert len(sumo_problem(net, ugvs=zip(["v5"], ["v16"], strict=True), uavs=0).team) == 1
    assert len(sumo_problem(net, ugvs=np.int64(2), uavs=0).team) == 2  # type: ignore[arg-type]


def test_run_sumo_takes_the_hold_cost() -> None:
    """``cosim run --no-hold`` from Python: ``hold_cost=None`` (it always held at 0.25)."""
    from sapcosim.cosim.api import sumo_problem
    from sapcosim.networks.sumo_net import bundled_net

    problem = sumo_problem(bundled_net("bridges"), ugvs=1, uavs=1, seed=0)
    holds = [sum(e.event == "hold" for e in problem.run_sumo(
        "sap-dap", seed=0, rollouts=60, hold_cost=h).events) for h in (0.25, None)]
    assert holds[0] > 0 and holds[1] == 0  # (the UGV holds twice for its scout by default)
