"""The ``"cities4"`` inputs: a small Monte Carlo estimate of the value change per road, the same
for the same belief, in the shards and in the predictor."""

import numpy as np
import pytest
import torch

from sapcosim.sap.errors import InputError
from sapcosim.sap.gnn.data import make_shard, sample_streets_oneway
from sapcosim.sap.gnn.model import (
    MC_SAMPLES,
    MC_SEED,
    GNNConfig,
    LIAPPredictor,
    ValueChangeGNN,
    graph_tensors,
    mc_estimate,
    model_inputs,
    node_features,
    save_weights,
)
from sapcosim.sap.gnn.train import with_model_inputs
from sapcosim.sap.graph import build_graph
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.pruning import value_change
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.status import at_node

# s -(10 m, p .5)- m -(10 m, p .5)- g, and the certain detour m -(15)- h -(15)- g
TWO_ROUTES = {
    "nodes": [{"id": k, "x": x, "y": y} for k, x, y in
              (("s", 0, 0), ("m", 10, 0), ("g", 20, 0), ("h", 15, -10))],
    "edges": [{"u": "s", "v": "m", "p": 0.5}, {"u": "m", "v": "g", "p": 0.5},
              {"u": "m", "v": "h", "length": 15.0}, {"u": "h", "v": "g", "length": 15.0}],
    "ugvs": [{"start": "s", "goal": "g"}], "uavs": [{"start": "s"}]}


def two_routes():
    return build_graph(scenario_from_dict(TWO_ROUTES))


def test_the_estimate_is_the_seeded_value_change_per_road():
    g = two_routes()
    status = g.initial_status()
    gt = graph_tensors(g, status)
    est = mc_estimate(g, status, at_node(0), 2, gt)
    vc = value_change(g, status, at_node(0), 2, np.random.default_rng([4, 0, 2, MC_SEED]),
                      MC_SAMPLES)
    has = gt.road_pbp >= 0
    assert np.allclose(est[has], vc[gt.road_pbp[has]] / gt.scale)
    assert np.all(est[~has] == 0.0)
    # the paper's capped estimator on this small graph: s-m is worth the cap's part (a world
    # that blocks it leaves no way: 500 m charged against 20 or 30 m), m-g the 10 m detour's
    # share; both are positive, s-m far more
    assert est[has][0] > est[has][1] > 0.0
    # the same belief gets the same estimate, with or without given paths
    again = mc_estimate(g, status, at_node(0), 2, gt, BatchedPaths(g))
    assert np.array_equal(est, again)


def test_cities4_appends_the_estimate_to_cities3():
    g = two_routes()
    status = g.initial_status()
    gt = graph_tensors(g, status)
    x = node_features(4, 0, 2)
    mc = mc_estimate(g, status, at_node(0), 2, gt)
    x3, e3 = model_inputs("cities3", x, gt.edge_index, gt.edge_attr, gt.oneway, 25.0)
    x4, e4 = model_inputs("cities4", x, gt.edge_index, gt.edge_attr, gt.oneway, 25.0, mc)
    assert torch.equal(x3, x4) and torch.equal(e4[:, :e3.size(1)], e3)
    assert e4.size(1) == e3.size(1) + 2 == GNNConfig(features="cities4").edge_dim
    assert torch.allclose(e4[:, -2], torch.log1p(torch.from_numpy(mc)))
    assert e4[:, -1].tolist() == [float(v > 0) for v in mc]
    with pytest.raises(ValueError, match="Monte Carlo"):
        model_inputs("cities4", x, gt.edge_index, gt.edge_attr, gt.oneway, 25.0)


def test_shards_carry_the_estimate_of_their_belief():
    data = make_shard(3, 2, sampler=sample_streets_oneway, samples=20)
    assert all(ex["mc"].shape == ex["y"].shape for ex in data)
    assert all(torch.all(ex["mc"] >= 0) for ex in data)
    # the estimate draws its own worlds: the shard's beliefs and labels are those of a shard
    # made without it (the generator of the examples is not touched)
    ex = data[0]
    assert torch.any(ex["mc"] > 0)
    model_in = with_model_inputs(data, "cities4")
    assert model_in[0]["edge_attr"].size(1) == GNNConfig(features="cities4").edge_dim
    # shards of an earlier layout, without the estimate, are refused with a clear message
    old = [{k: v for k, v in ex.items() if k != "mc"} for ex in data]
    with pytest.raises(InputError, match="regenerate"):
        with_model_inputs(old, "cities4")
    with pytest.raises(InputError, match="regenerate"):  # a new shard beside an old one
        with_model_inputs([data[0], old[1]], "cities4")


def test_a_cities4_predictor_predicts_the_same_with_or_without_paths(tmp_path):
    g = two_routes()
    torch.manual_seed(0)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2, features="cities4"))
    save_weights(model, tmp_path / "w.pt", {})
    pred = LIAPPredictor(tmp_path / "w.pt")
    status = g.initial_status()
    a = pred.robot_value_change(g, status, [(at_node(0), 2), (at_node(1), 2)])
    b = pred.robot_value_change(g, status, [(at_node(0), 2), (at_node(1), 2)], BatchedPaths(g))
    assert a.shape == (2, 2) and np.all(a >= 0.0) and np.array_equal(a, b)
