"""Route cuts and detour cuts: the bridge kernel, the ``"cities2"`` input flags, and the uncapped
estimator's (and predictor's) exact 0 on a road that every route takes."""

import networkx as nx
import numpy as np
import torch

from sapcosim.sap.gnn.features import path_features
from sapcosim.sap.gnn.model import ROUTE_CUT, GNNConfig, LIAPPredictor, ValueChangeGNN, save_weights
from sapcosim.sap.graph import build_graph
from sapcosim.sap.kernels import road_bridges
from sapcosim.sap.paths import CORE_MAX_PBPS
from sapcosim.sap.pruning import estimator_penalty, value_change
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import at_node

# s -(10 m, p .5)- m -(10 m, p .5)- g, and the certain detour m -(15)- h -(15)- g
EI = np.array([[0, 1, 1, 3], [1, 2, 3, 2]])
LENGTH = np.array([10.0, 10.0, 15.0, 15.0])
P = np.array([0.5, 0.5, 0.0, 0.0])


def _scenario(stubs: int = 0) -> dict:
    """The graph above, with ``stubs`` uncertain dead ends hanging off h (on no route)."""
    nodes = [{"id": k, "x": x, "y": y} for k, x, y in
             (("s", 0, 0), ("m", 10, 0), ("g", 20, 0), ("h", 15, -10))]
    edges = [{"u": "s", "v": "m", "p": 0.5}, {"u": "m", "v": "g", "p": 0.5},
             {"u": "m", "v": "h", "length": 15.0}, {"u": "h", "v": "g", "length": 15.0}]
    for i in range(stubs):
        nodes.append({"id": f"z{i}", "x": 15 + np.cos(i), "y": -20 - np.sin(i)})
        edges.append({"u": "h", "v": f"z{i}", "p": 0.3})
    return {"nodes": nodes, "edges": edges, "ugvs": [{"start": "s", "goal": "g"}],
            "uavs": [{"start": "s"}]}


def test_bridges_match_networkx_on_random_multigraphs():
    rng = np.random.default_rng(3)
    for _ in range(150):
        n, m = int(rng.integers(2, 25)), int(rng.integers(1, 45))
        u, v = rng.integers(0, n, m), rng.integers(0, n, m)
        keep = rng.random(m) < 0.85
        g = nx.MultiGraph()
        g.add_nodes_from(range(n))
        for e in np.flatnonzero(keep & (u != v)):
            g.add_edge(int(u[e]), int(v[e]), key=int(e))
        root = int(rng.integers(n))
        part = nx.node_connected_component(g, root)
        expected = np.zeros(m, dtype=bool)
        for a, b, k in g.edges(keys=True):
            if a in part and g.number_of_edges(a, b) == 1:
                h = g.copy()
                h.remove_edge(a, b, k)
                expected[k] = not nx.has_path(h, a, b)
        got = road_bridges(n, u.astype(np.int64), v.astype(np.int64), keep, root)
        assert np.array_equal(got, expected)


def test_cut_flags_on_a_road_every_route_takes():
    _, edge = path_features(4, EI, LENGTH, P, 0, 2, None, float("inf"), cuts=True)
    assert edge.shape == (4, 10)
    # s-m is on every route; m-g is not (the detour); the detour's roads are bridges once m-g is
    # blocked, on the only detour they are on
    assert edge[:, 8].tolist() == [1.0, 0.0, 0.0, 0.0]
    assert edge[:, 9].tolist() == [0.0, 0.0, 1.0, 1.0]
    # the other columns are the "cities" inputs, unchanged
    _, before = path_features(4, EI, LENGTH, P, 0, 2, None, float("inf"))
    assert np.array_equal(edge[:, :8], before)
    # a second way around m-h makes it no detour cut
    ei = np.concatenate([EI, [[1], [3]]], axis=1)
    _, edge = path_features(4, ei, np.append(LENGTH, 16.0), np.append(P, 0.0), 0, 2, None,
                            float("inf"), cuts=True)
    assert edge[:, 9].tolist() == [0.0, 0.0, 0.0, 1.0, 0.0]


def test_the_uncapped_estimator_values_a_route_cut_at_zero():
    g = build_graph(scenario_from_dict(_scenario()))
    vc = value_change(g, g.initial_status(), at_node(0), 2, np.random.default_rng(0), 400,
                      capped=False)
    # blocking s-m leaves no way at all (no such world is one the mission can be in); blocking
    # m-g costs the 30 m detour instead of 10 m whenever s-m is open
    assert vc.tolist() == [0.0, 20.0]


def test_the_predictor_gives_a_route_cut_exactly_zero(tmp_path):
    g = build_graph(scenario_from_dict(_scenario(stubs=CORE_MAX_PBPS)))
    assert estimator_penalty(g) == float("inf") and g.n_pbps == CORE_MAX_PBPS + 2
    torch.manual_seed(0)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2, features="cities2"))
    with torch.no_grad():  # every road predicted well above 0, the gate open everywhere
        model.decoder[-1].bias.fill_(5.0)
    save_weights(model, tmp_path / "w.pt", {})
    pred = LIAPPredictor(tmp_path / "w.pt")
    status = g.initial_status()
    vc = pred.team_value_change(g, status, [(at_node(0), 2)])
    assert vc[0] == 0.0 and vc[1] > 0.0
    assert ROUTE_CUT == 10
    # 3 m into the road s -> m (its PBP is augmented vertex n) the UGV may still turn back: the
    # rule is for a UGV at a vertex only
    inside = pred.team_value_change(g, status, [((0, g.n_vertices, 3.0), 2)])
    assert inside[0] > 0.0 and inside[1] > 0.0
