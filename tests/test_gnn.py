import json

import numpy as np
import pytest
import torch

from sapcosim.cosim.gnn_pipeline import train_gnn
from sapcosim.sap.errors import InputError
from sapcosim.sap.folders import MARKER
from sapcosim.sap.gnn.data import (
    EXAMPLE_KEYS,
    delaunay_graph,
    generate_dataset,
    load_dataset,
    load_shard,
    make_shard,
    save_shard,
)
from sapcosim.sap.gnn.features import path_features
from sapcosim.sap.gnn.model import (
    CITIES2_WEIGHTS,
    CITIES3_WEIGHTS,
    CITIES_WEIGHTS,
    MC_INPUTS,
    PAPER_WEIGHTS,
    WEIGHTS,
    WEIGHTS_ENV,
    GNNConfig,
    LIAPPredictor,
    ValueChangeGNN,
    graph_tensors,
    mc_estimate,
    model_inputs,
    node_features,
    save_weights,
    start_vertex,
)
from sapcosim.sap.gnn.train import TrainConfig, evaluate, train
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.planners import SAPPlanner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.status import BLOCKED, OPEN, at_node
from sapcosim.sap.worlds import trial_world
from tests.helpers import load, two_routes


def _inputs(seed=0, features=None):
    g = build_graph(delaunay_graph(np.random.default_rng(seed), 20))
    status = g.initial_status()
    status[:3] = [OPEN, BLOCKED, OPEN]
    gt = graph_tensors(g, status)
    x = torch.zeros(g.n_vertices, 2)
    x[0, 0] = 1
    x[5, 1] = 1
    features = features or GNNConfig().features
    mc = mc_estimate(g, status, at_node(0), 5, gt) if features in MC_INPUTS else None
    x, ea = model_inputs(features, x, gt.edge_index, gt.edge_attr, gt.oneway, 500.0 / gt.scale,
                         mc)
    gt.edge_attr = ea
    gt.mc = mc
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
    # features recomputed on the swapped roads
    x2, ea2 = model_inputs(GNNConfig().features, x[:, :2], ei, base, None, 500.0 / gt.scale,
                           gt.mc)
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


def test_paper_weights_are_selected_by_the_environment(monkeypatch):
    """SAP_LIAP_WEIGHTS picks the weights the paper table was made with (paths inputs, no cap)."""
    monkeypatch.setenv(WEIGHTS_ENV, str(PAPER_WEIGHTS))
    old = LIAPPredictor()
    assert old.model.cfg.features == "paths"
    assert old.meta["examples"] == json.loads(PAPER_WEIGHTS.with_suffix(".json").read_text())[
        "examples"]
    monkeypatch.setenv(WEIGHTS_ENV, str(CITIES_WEIGHTS))
    assert LIAPPredictor().model.cfg.features == "cities"  # the district study's weights
    monkeypatch.setenv(WEIGHTS_ENV, str(CITIES2_WEIGHTS))
    assert LIAPPredictor().model.cfg.features == "cities2"  # reports/table1's weights
    monkeypatch.setenv(WEIGHTS_ENV, str(CITIES3_WEIGHTS))
    three = LIAPPredictor()  # reports/team5x3_settled's weights, from before the residual
    assert three.model.cfg.features == "cities3" and not three.model.residual
    monkeypatch.delenv(WEIGHTS_ENV)
    assert LIAPPredictor().model.cfg.features == "cities4"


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


@pytest.mark.skipif(not WEIGHTS.exists(), reason="no shipped weights")
def test_shipped_weights_are_a_plain_tensor_file():
    blob = torch.load(WEIGHTS, map_location="cpu", weights_only=True)
    assert set(blob) == {"config", "state_dict", "meta"}
    assert blob["meta"] == json.loads(WEIGHTS.with_suffix(".json").read_text())


class _Payload:
    """Unpickling this creates ``target`` (what a planted file could do with any code)."""

    def __init__(self, target):
        self.target = str(target)

    def __reduce__(self):
        return (exec, (f"open({self.target!r}, 'w').close()",))


def test_planted_shard_is_refused_without_running_code(tmp_path):
    target = tmp_path / "pwned"
    shard = tmp_path / "shard-0000.pt"
    torch.save([{"x": torch.zeros(2, 2), "y": _Payload(target)}], shard)
    with pytest.raises(InputError, match=r"shard-0000\.pt: not a plain tensor file \(refused"):
        load_dataset([shard])
    assert not target.exists()
    torch.load(shard, weights_only=False)  # the payload is live: an unsafe load would run it
    assert target.exists()


def test_planted_weights_file_is_refused_without_running_code(tmp_path):
    target = tmp_path / "pwned"
    weights = tmp_path / "w.pt"
    torch.save({"config": {}, "state_dict": {}, "meta": _Payload(target)}, weights)
    with pytest.raises(InputError, match=r"w\.pt: not a plain tensor file \(refused"):
        LIAPPredictor(weights)
    assert not target.exists()


def test_bad_weights_files_are_input_errors(tmp_path):
    garbage = tmp_path / "garbage.pt"
    garbage.write_text("not torch\n")
    with pytest.raises(InputError, match=r"garbage\.pt: not a readable torch tensor file"):
        LIAPPredictor(garbage)
    wrong = tmp_path / "wrong.pt"
    torch.save([torch.zeros(1)], wrong)
    with pytest.raises(InputError, match=r"wrong\.pt: not a GNN weights file"):
        LIAPPredictor(wrong)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2))
    misfit = tmp_path / "misfit.pt"
    torch.save({"config": {"hidden": 16, "layers": 1, "heads": 2}, "state_dict": model.state_dict(),
                "meta": {}}, misfit)
    with pytest.raises(InputError, match=r"misfit\.pt: the weights do not fit"):
        LIAPPredictor(misfit)


def test_saved_weights_load_weights_only_and_predict_the_same(tmp_path):
    torch.manual_seed(0)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2)).eval()
    path = tmp_path / "w.pt"
    save_weights(model, path, {"torch": torch.__version__, "seed": 3})  # a str subclass
    pred = LIAPPredictor(path)
    assert pred.meta == {"torch": str(torch.__version__), "seed": 3}
    assert json.loads(path.with_suffix(".json").read_text()) == pred.meta
    _, _, gt, x = _inputs()
    with torch.no_grad():
        assert torch.equal(model(x, gt.edge_index, gt.edge_attr),
                           pred.model(x, gt.edge_index, gt.edge_attr))


def test_shard_round_trip(tmp_path):
    data = make_shard(3, 3, samples=20)
    path = tmp_path / "shard-0000.pt"
    save_shard(data, path)
    back = load_shard(path)
    assert len(back) == len(data)
    for a, b in zip(data, back, strict=True):
        assert set(EXAMPLE_KEYS) <= set(b) == set(a)
        assert all(a[k].dtype == b[k].dtype and torch.equal(a[k], b[k]) for k in a)
    torch.save({"x": torch.zeros(1)}, path)  # plain tensors, but not a list of examples
    with pytest.raises(InputError, match=r"shard-0000\.pt: not a shard of GNN examples"):
        load_shard(path)


def test_generated_shards_are_reused(tmp_path):
    paths = generate_dataset(tmp_path, 3, seed=1, workers=1, shard_size=2, samples=20)
    assert [p.name for p in paths] == ["shard-0000.pt", "shard-0001.pt"]
    stamp = [p.stat().st_mtime_ns for p in paths]
    assert generate_dataset(tmp_path, 3, seed=1, workers=1, shard_size=2, samples=20) == paths
    assert [p.stat().st_mtime_ns for p in paths] == stamp
    assert len(load_dataset(paths)) == 3


@pytest.mark.parametrize("text, reason", [
    ('{"shard-0000.pt": [1, 2', "not valid JSON"),
    ('["shard-0000.pt"]', "not a shard index"),
    ('{"shard-0000.pt": [1, "2", 3]}', "not a shard index"),
])
def test_corrupt_shard_index_is_an_input_error(tmp_path, text, reason):
    (tmp_path / "shards.json").write_text(text)
    with pytest.raises(InputError, match=rf"shards\.json: {reason}"):
        generate_dataset(tmp_path, 2, seed=0, workers=1, samples=20)
    # and through `cosim train-gnn`: the folder is recognised, the index refused before any work
    with pytest.raises(InputError, match=rf"shards\.json: {reason}"):
        train_gnn(0, 10, tmp_path, tmp_path / "w.pt", 1, TrainConfig(epochs=1), log=False)
    assert not (tmp_path / "w.pt").exists()


def test_train_gnn_refuses_a_foreign_data_dir(tmp_path):
    (tmp_path / "notes.txt").write_text("mine\n")
    with pytest.raises(InputError, match=r"--data-dir .*not empty"):
        train_gnn(0, 10, tmp_path, tmp_path / "w.pt", 1, TrainConfig(epochs=1), log=False)
    assert not (tmp_path / MARKER).exists()


def test_weights_of_no_heads_or_not_finite_numbers_are_refused(tmp_path):
    """heads 0 was a ZeroDivisionError (a traceback), NaN weights planned on NaN value changes."""
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2))
    cfg = {"hidden": 8, "layers": 1, "heads": 2}
    for name, config, why in [("heads.pt", {**cfg, "heads": 0}, "heads must be an integer >= 1"),
                              ("odd.pt", {**cfg, "heads": 3}, "a multiple of heads")]:
        torch.save({"config": config, "state_dict": model.state_dict(), "meta": {}},
                   tmp_path / name)
        with pytest.raises(InputError, match=why):
            LIAPPredictor(tmp_path / name)
    state = {k: torch.full_like(v, float("nan")) if v.is_floating_point() else v
             for k, v in model.state_dict().items()}
    torch.save({"config": cfg, "state_dict": state, "meta": {}}, tmp_path / "nan.pt")
    with pytest.raises(InputError, match=r"nan\.pt: weight .* not finite"):
        LIAPPredictor(tmp_path / "nan.pt")


def test_a_shard_of_nan_labels_is_refused_and_an_empty_data_set_too(tmp_path):
    """NaN labels trained nothing, and the run saved untrained weights marked complete."""
    data = make_shard(3, 2, samples=20)
    for ex in data:
        ex["y"] = torch.full_like(ex["y"], float("nan"))
    save_shard(data, tmp_path / "shard-0000.pt")
    with pytest.raises(InputError, match=r"shard-0000\.pt: example 0's y holds a number that is "
                                         r"not finite"):
        load_shard(tmp_path / "shard-0000.pt")
    with pytest.raises(InputError, match="no training examples"):
        train([], TrainConfig(epochs=1))


def test_a_refused_train_gnn_leaves_its_data_folder_as_it_was(tmp_path, capsys):
    """A run refused for a bad input once removed the folder's meta.json first; an --out that
    cannot be written was found after the data and the training; an --out inside the data folder
    replaced its shards.json with the weights' metadata."""
    from sapcosim.cosim.cli import main
    from sapcosim.sap.folders import read_marker

    data = tmp_path / "data"
    train_gnn(0, 10, data, tmp_path / "w.pt", 1, TrainConfig(epochs=1, seconds=5), log=False,
              city_examples=0)
    meta = (data / "meta.json").read_text()
    shard = data / "shard-0000.pt"
    shard.write_bytes(shard.read_bytes()[:200])  # truncated: reused, then refused on loading
    with pytest.raises(InputError, match=r"shard-0000\.pt: not a readable torch tensor file"):
        train_gnn(0, 10, data, tmp_path / "w2.pt", 1, TrainConfig(epochs=1), log=False,
                  city_examples=0)
    assert (data / "meta.json").read_text() == meta
    assert (read_marker(data) or {})["state"] == "complete"
    (tmp_path / "afile").write_text("")
    for out, why in [(str(tmp_path / "afile" / "w.pt"), "is not a folder"),
                     (str(data / "w.pt"), "inside --data-dir")]:
        fresh = tmp_path / "fresh"
        assert main(["train-gnn", "--examples", "10", "--epochs", "1", "--workers", "1",
                     "--data-dir", str(fresh if "afile" in out else data), "--out", out]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and why in err[0], err
        assert not fresh.exists()


def test_a_plain_pickle_naming_code_is_refused_as_such_and_quietly(tmp_path):
    """It was refused, but called corrupt, after two lines of torch's warning."""
    import pickle
    import warnings

    target = tmp_path / "pwned"
    planted = tmp_path / "shard-0000.pt"
    planted.write_bytes(pickle.dumps([_Payload(target)], protocol=4))
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        with pytest.raises(InputError, match=r"not a plain tensor file \(refused to unpickle"):
            load_shard(planted)
    assert not target.exists() and not seen


def test_weights_trained_with_settings_the_cli_lacks_record_the_call_that_makes_them(tmp_path):
    """The record said `cosim train-gnn ...`, which trains other weights."""
    cfg = TrainConfig(epochs=1, seconds=5, batch_size=4,
                      model=GNNConfig(hidden=8, layers=1, heads=2))
    meta = train_gnn(0, 10, tmp_path / "d", tmp_path / "w.pt", 1, cfg, log=False)
    assert meta["command"].startswith("cosim.gnn_pipeline.train_gnn(seed=0, examples=10")
    assert "batch_size=4" in meta["command"] and "GNNConfig(hidden=8, layers=1, heads=2" in \
        meta["command"]
