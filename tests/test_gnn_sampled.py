"""The ``"cities3"`` inputs: each road's route share and sampled slack over sampled worlds, at the
values the two-route graph implies, and the predictor that takes them."""

import numpy as np
import torch

from sapcosim.sap.gnn.features import CAP, ROUTE_SAMPLES, path_features, sampled_routes
from sapcosim.sap.gnn.model import GNNConfig, LIAPPredictor, ValueChangeGNN, save_weights
from sapcosim.sap.graph import build_graph
from sapcosim.sap.kernels import road_dijkstra, road_dijkstra_worlds
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import at_node

# s -(10 m, p .5)- m -(10 m, p .5)- g, and the certain detour m -(15)- h -(15)- g
EI = np.array([[0, 1, 1, 3], [1, 2, 3, 2]])
LENGTH = np.array([10.0, 10.0, 15.0, 15.0])
P = np.array([0.5, 0.5, 0.0, 0.0])


def test_route_share_and_slack_on_two_routes():
    out = sampled_routes(4, EI[0], EI[1], LENGTH, P, 0, 2, 20.0, 200)
    share, slack = out[:, 0], out[:, 1]
    # a world that blocks s-m has no way to g and is left out: s-m is on every counted route
    assert share[0] == 1.0 and slack[0] == 0.0
    # m-g open: the route is s-m-g (20 m) and the detour is 20 m longer (one unit of 20 m);
    # m-g blocked: the detour is the route and m-g counts the cap
    f = share[1]
    assert 0.35 < f < 0.65
    assert np.isclose(share[2], 1.0 - f) and np.isclose(share[3], 1.0 - f)
    assert np.isclose(slack[2], f) and np.isclose(slack[3], f)
    assert np.isclose(slack[1], (1.0 - f) * CAP)
    # the least slack: 0 on the roads of either route (some world takes each), 1 unit nowhere
    assert out[:, 2].tolist() == [0.0, 0.0, 0.0, 0.0]


def test_the_same_belief_gets_the_same_worlds():
    a = sampled_routes(4, EI[0], EI[1], LENGTH, P, 0, 2, 20.0, 50)
    b = sampled_routes(4, EI[0], EI[1], LENGTH, P, 0, 2, 20.0, 50)
    assert np.array_equal(a, b)
    # known roads leave nothing to chance: the certain route's roads have share 1, slack 0
    known = sampled_routes(4, EI[0], EI[1], LENGTH, np.array([0.0, 1.0, 0.0, 0.0]), 0, 2,
                           20.0, 7)
    assert known[:, 0].tolist() == [1.0, 0.0, 1.0, 1.0]
    assert known[:, 1].tolist() == [0.0, CAP, 0.0, 0.0]
    assert known[:, 2].tolist() == [0.0, CAP, 0.0, 0.0]
    # m-g always open: the detour is 20 m longer in every world (1 unit of 20 m)
    sure = sampled_routes(4, EI[0], EI[1], LENGTH, np.array([0.5, 0.0, 0.0, 0.0]), 0, 2, 20.0, 9)
    assert sure[:, 0].tolist() == [1.0, 1.0, 0.0, 0.0]
    assert np.allclose(sure[:, 1:], [[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 1.0]])


def test_no_reachable_world_gives_no_share():
    out = sampled_routes(4, EI[0], EI[1], LENGTH, np.array([1.0, 0.5, 0.0, 0.0]), 0, 2, 20.0, 9)
    assert out[:, 0].tolist() == [0.0] * 4 and out[:, 1:].ravel().tolist() == [CAP] * 8


def test_cities3_appends_the_two_columns_to_cities2():
    _, c2 = path_features(4, EI, LENGTH, P, 0, 2, None, float("inf"), cuts=True)
    _, c3 = path_features(4, EI, LENGTH, P, 0, 2, None, float("inf"), cuts=True,
                          samples=ROUTE_SAMPLES)
    assert c3.shape == (4, 13) and np.array_equal(c3[:, :10], c2)
    expected = sampled_routes(4, EI[0], EI[1], LENGTH, P, 0, 2, 20.0, ROUTE_SAMPLES)
    assert np.allclose(c3[:, 10:], expected)


def test_a_cities3_predictor_predicts(tmp_path):
    scn = {"nodes": [{"id": k, "x": x, "y": y} for k, x, y in
                     (("s", 0, 0), ("m", 10, 0), ("g", 20, 0), ("h", 15, -10))],
           "edges": [{"u": "s", "v": "m", "p": 0.5}, {"u": "m", "v": "g", "p": 0.5},
                     {"u": "m", "v": "h", "length": 15.0}, {"u": "h", "v": "g", "length": 15.0}],
           "ugvs": [{"start": "s", "goal": "g"}], "uavs": [{"start": "s"}]}
    g = build_graph(scenario_from_dict(scn))
    torch.manual_seed(0)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2, features="cities3"))
    assert model.cfg.edge_dim == 15
    save_weights(model, tmp_path / "w.pt", {})
    vc = LIAPPredictor(tmp_path / "w.pt").team_value_change(g, g.initial_status(),
                                                             [(at_node(0), 2)])
    assert vc.shape == (2,) and np.all(vc >= 0.0)


def test_the_many_world_dijkstra_is_the_one_world_one_in_each_world():
    rng = np.random.default_rng(5)
    for _ in range(30):
        n, m = int(rng.integers(2, 30)), int(rng.integers(1, 60))
        u, v = rng.integers(0, n, m).astype(np.int64), rng.integers(0, n, m).astype(np.int64)
        w = rng.uniform(0.5, 10.0, m)
        two_way = rng.random(m) < 0.7
        keep = rng.random((6, m)) < 0.8
        src = int(rng.integers(n))
        for backward in (False, True):
            many = road_dijkstra_worlds(n, u, v, w, keep, two_way, src, backward)
            for i in range(keep.shape[0]):
                one = road_dijkstra(n, u, v, w, keep[i], two_way, src, backward)
                assert np.array_equal(many[i], one)
