import numpy as np
import pytest
import torch

from sap.belief import BLOCKED, OPEN, at_node
from sap.gnn import (
    WEIGHTS,
    GNNConfig,
    LIAPPredictor,
    ValueChangeGNN,
    graph_tensors,
    model_inputs,
    node_features,
    start_vertex,
)
from sap.gnn_data import delaunay_graph, make_shard
from sap.gnn_features import path_features
from sap.gnn_train import TrainConfig, evaluate, train
from sap.graph import build_graph
from sap.mcts import MCTSConfig
from sap.planners import SAPPlanner
from sap.simulator import run_trial
from sap.worlds import trial_world
from tests.conftest import load, two_routes


def _inputs(seed=0, features="paths"):
    g = build_graph(delaunay_graph(np.random.default_rng(seed), 20))
    status = g.initial_status()
    status[:3] = [OPEN, BLOCKED, OPEN]
    gt = graph_tensors(g, status)
    x = torch.zeros(g.n_vertices, 2)
    x[0, 0] = 1
    x[5, 1] = 1
    x, ea = model_inputs(features, x, gt.edge_index, gt.edge_attr)
    gt.edge_attr = ea
    return g, status, gt, x


def test_path_features_on_two_routes():
    """s-g direct (10 m, uncertain) beside the certain detour s-m-g (15 + 15 m); units of D = 10."""
    _, g = two_routes()
    gt = graph_tensors(g, g.initial_status())
    ea = gt.edge_attr.numpy().astype(float)
    node, edge = path_features(3, gt.edge_index.numpy(), ea[:, 0], ea[:, 1], 0, 1)
    # vertices s, g, m: optimistic from s / to g, pessimistic from s / to g
    assert node == pytest.approx(np.array([[0, 1, 0, 3], [1, 0, 3, 0], [1.5, 1.5, 1.5, 1.5]]))
    roads = {tuple(sorted(map(int, gt.edge_index[:, i]))): edge[i] for i in range(3)}
    # [slack, pessimistic gain, optimistic drop, risk-weighted slack, risk-weighted drop]; with
    # p = 0.5 the direct road weighs 20 m in the risk-weighted graph, still below the 30 m detour
    assert roads[(0, 2)] == pytest.approx([2.0, 0.0, 0.0, 1.0, 0.0])
    assert roads[(1, 2)] == pytest.approx([2.0, 0.0, 0.0, 1.0, 0.0])
    assert roads[(0, 1)] == pytest.approx([0.0, 2.0, 2.0, 0.0, 1.0])
    # the paper's inputs are the first columns; p stays the mask column
    x, full = model_inputs("paths", node_features(3, 0, 1), gt.edge_index, gt.edge_attr)
    assert x.shape == (3, 6) and full.shape == (3, 7)
    assert torch.equal(full[:, :2], gt.edge_attr)


def test_paper_inputs_model_still_runs():
    torch.manual_seed(0)
    _, _, gt, x = _inputs(features="paper")
    model = ValueChangeGNN(GNNConfig(hidden=16, layers=2, heads=2, features="paper"))
    assert model(x, gt.edge_index, gt.edge_attr).shape == (gt.edge_index.size(1),)


def test_shapes_masking_nonnegative():
    torch.manual_seed(0)
    _, _, gt, x = _inputs()
    model = ValueChangeGNN(GNNConfig(hidden=16, layers=2, heads=2))
    out = model(x, gt.edge_index, gt.edge_attr)
    assert out.shape == (gt.edge_index.size(1),)
    p = gt.edge_attr[:, 1]
    assert torch.all(out[(p == 0) | (p == 1)] == 0)
    assert torch.all(out >= 0) and torch.any(out > 0)
    # known PBPs carry p in {0, 1}: the first three PBPs' roads are masked
    for k in range(3):
        assert float(out[np.flatnonzero(gt.road_pbp == k)[0]]) == 0.0


def test_swapping_a_road_direction_gives_the_same_prediction():
    torch.manual_seed(1)
    _, _, gt, x = _inputs()
    model = ValueChangeGNN(GNNConfig(hidden=16, layers=2, heads=2)).eval()
    ei = gt.edge_index.clone()
    ei[:, ::2] = ei.flip(0)[:, ::2]
    base = gt.edge_attr[:, :2]
    x2, ea2 = model_inputs("paths", x[:, :2], ei, base)  # features recomputed on the swapped roads
    assert torch.equal(x2, x) and torch.allclose(ea2, gt.edge_attr)
    with torch.no_grad():
        a = model(x, gt.edge_index, gt.edge_attr)
        b = model(x2, ei, ea2)
    assert torch.allclose(a, b, atol=1e-5)


def test_tiny_training_lowers_the_loss():
    data = make_shard(7, 24, samples=200)
    cfg = TrainConfig(epochs=10, batch_size=8, val_fraction=0.25, patience=10,
                      model=GNNConfig(hidden=16, layers=2, heads=2))
    torch.manual_seed(0)
    untrained = ValueChangeGNN(cfg.model)
    before = evaluate(untrained, data, cfg)
    model, hist = train(data, cfg)
    assert hist["epochs"] >= 2
    assert evaluate(model, data, cfg) < before
    assert min(hist["train"]) < hist["train"][0]


def test_start_vertex_inside_a_road():
    _, g = two_routes()
    status = g.initial_status()
    assert start_vertex(g, (0, 3, 2.0), status) == 0   # 2 m from s toward the PBP
    assert start_vertex(g, (3, 1, 4.0), status) == 1   # past the PBP, 1 m before g
    assert start_vertex(g, (0, 3, 4.9), status) == 0   # 4.9 m back to s < 0.1 + 5 on to g
    status[0] = BLOCKED
    assert start_vertex(g, (0, 3, 4.9), status) == 0


@pytest.mark.skipif(not WEIGHTS.exists(), reason="no shipped weights")
def test_shipped_weights_load_and_predict():
    pred = LIAPPredictor()
    assert pred.meta.get("seed") is not None
    _, g = two_routes()
    vc = pred.team_value_change(g, g.initial_status(), [(at_node(0), 1)])
    assert vc.shape == (1,) and vc[0] > 0
    status = g.initial_status()
    status[0] = OPEN
    assert pred.team_value_change(g, status, [(at_node(0), 1)])[0] == 0.0


@pytest.mark.skipif(not WEIGHTS.exists(), reason="no shipped weights")
def test_sap_liap_mission_with_two_ugvs():
    scn, g = load("small-24.json")
    scn = scn.with_team(ugvs=[scn.ugvs[0], (scn.ugvs[0][1], scn.ugvs[0][0])])
    pl = SAPPlanner(g, MCTSConfig(rollouts=100), "liap")
    res = run_trial(g, pl, trial_world(g, scn.ugvs, 0, 0), scn.ugvs, scn.uavs,
                    np.random.default_rng(0))
    assert res.reached and res.ap_time_mean_s < 0.05
