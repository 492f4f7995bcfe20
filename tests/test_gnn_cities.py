"""The GNN on city graphs: one-way roads in the path features, the room below the estimator's cost
cap, the street-network training graphs, and the district mode of ``benchmarks/liap_eval.py``."""

import json

import numpy as np
import pytest
import torch

from sapcosim.sap.gnn.data import (
    LAYOUT,
    generate_dataset,
    load_shard,
    make_shard,
    sample_streets,
    street_graph,
)
from sapcosim.sap.gnn.features import path_features
from sapcosim.sap.gnn.model import GNNConfig, LIAPPredictor, ValueChangeGNN, graph_tensors, save_weights
from sapcosim.sap.gnn.train import with_model_inputs
from sapcosim.sap.graph import build_graph
from sapcosim.sap.scenario import Edge, Scenario, components, scenario_from_dict
from sapcosim.sap.status import OPEN, UNKNOWN, at_node
from tests.helpers import benchmark, ring

D = 100.0 * np.sqrt(2.0) + 100.0  # ring(): c -> a over the chord, then a -> b




def _ring_roads():
    """ring() as path-feature arrays: a->b, b->c, c->d, d->a one-way (100 m), chord a-c (p 0.4)."""
    ei = np.array([[0, 1, 2, 3, 0], [1, 2, 3, 0, 2]])
    length = np.array([100.0, 100.0, 100.0, 100.0, 100.0 * np.sqrt(2.0)])
    p = np.array([0.0, 0.0, 0.0, 0.0, 0.4])
    oneway = np.array([True, True, True, True, False])
    return ei, length, p, oneway


def test_one_way_roads_are_driven_forward_only():
    """From c to b on the one-way ring: over the chord (141.4 m) and a -> b, D = 241.4 m."""
    ei, length, p, oneway = _ring_roads()
    node, edge = path_features(4, ei, length, p, 2, 1, oneway)
    # optimistic distance from the start c and to the goal b, in units of D
    assert node[:, 0] == pytest.approx(np.array([100 * np.sqrt(2), D, 0, 100]) / D, rel=1e-6)
    assert node[:, 1] == pytest.approx(np.array([100, 0, D, 100 + 100]) / D, rel=1e-6)
    # b -> c lies on no route from c to b: the best route through it is c..b, b -> c, c..b
    assert edge[1, 0] == pytest.approx((2 * D + 100 - D) / D, rel=1e-6)
    # the chord is on the optimistic route; without it c -> d -> a -> b is 300 m
    assert edge[4, 0] == 0.0
    assert edge[4, 2] == pytest.approx((300 - D) / D, rel=1e-6)
    # the same roads taken two-way: c - b directly, 100 m
    node2, edge2 = path_features(4, ei, length, p, 2, 1)
    assert node2[2, 1] == pytest.approx(1.0) and edge2[1, 0] == 0.0


def test_no_one_way_road_changes_nothing():
    rng = np.random.default_rng(4)
    ei = np.array([[0, 1, 2, 0, 1], [1, 2, 3, 3, 3]])
    length = rng.uniform(5, 20, 5)
    p = np.array([0.0, 0.3, 0.0, 0.6, 1.0])
    a = path_features(4, ei, length, p, 0, 2)
    b = path_features(4, ei, length, p, 0, 2, np.zeros(5, dtype=bool))
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))


def test_parallel_roads_count_the_shorter():
    ei = np.array([[0, 0], [1, 1]])
    node, _ = path_features(2, ei, np.array([10.0, 30.0]), np.zeros(2), 0, 1)
    assert node[0, 1] == pytest.approx(1.0)  # 10 m (in units of D = 10 m), not 10 + 30


def test_room_below_the_cost_cap():
    ei, length, p, oneway = _ring_roads()
    node, edge = path_features(4, ei, length, p, 2, 1, oneway, penalty=500.0)
    assert node.shape == (4, 5) and edge.shape == (5, 8)
    assert node[:, 4] == pytest.approx(np.full(4, (500 - D) / D), rel=1e-6)
    assert edge[4, 5] == pytest.approx((500 - D) / D, rel=1e-6)  # the chord is on the route
    assert edge[1, 5] == 0.0  # the route through b -> c is 2 D + 100 m > 500 m
    # the chord blocked, the detour is c -> d -> a -> b (300 m): slack and room on it
    assert edge[[0, 2, 3], 6] == pytest.approx([0.0, 0.0, 0.0])
    assert edge[[0, 2, 3], 7] == pytest.approx(np.full(3, (500 - 300) / D), rel=1e-6)
    # b -> c: c..b, b -> c, c..b is 300 + 100 + 300 m on the detour, past the cap
    assert edge[1, 6] == pytest.approx((700 - 300) / D, rel=1e-6) and edge[1, 7] == 0.0
    assert edge[4, 6] == 4.0 and edge[4, 7] == 0.0  # the blocked chord itself
    # a cap far beyond the map: as much room as the features hold
    node, _ = path_features(4, ei, length, p, 2, 1, oneway, penalty=1e9)
    assert np.all(node[:, 4] == 4.0)


def test_graph_tensors_give_one_way_roads_in_their_direction():
    g = build_graph(scenario_from_dict(ring()))
    gt = graph_tensors(g, g.initial_status())
    roads = {(int(u), int(v)): bool(w) for u, v, w in zip(*gt.edge_index.numpy(), gt.oneway,
                                                           strict=True)}
    assert roads == {(0, 1): True, (1, 2): True, (2, 3): True, (3, 0): True, (0, 2): False}


def test_street_graphs_look_like_city_districts():
    rng = np.random.default_rng(0)
    for _ in range(3):
        scn = sample_streets(rng)
        n = len(scn.node_ids)
        degree = np.bincount([x for e in scn.edges for x in (e.u, e.v)], minlength=n)
        assert 60 <= n <= 600 and 1.1 <= len(scn.edges) / n <= 1.8
        assert 0.1 <= np.mean(degree == 1) <= 0.4  # dead ends
        assert len(set(components(n, [(e.u, e.v) for e in scn.edges]))) == 1
        assert not any(e.oneway and e.p > 0 for e in scn.edges)
        g = build_graph(scn)
        assert g.n_pbps >= 20
        # strongly connected: every junction reaches every other over the one-way roads
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import connected_components
        src = [a for a in range(n) for b, _ in g.adj[a] if b < n]
        dst = [b for a in range(n) for b, _ in g.adj[a] if b < n]
        src += [int(g.pbp_ends[k][i]) for k in range(g.n_pbps) for i in (0, 1)]
        dst += [int(g.pbp_ends[k][1 - i]) for k in range(g.n_pbps) for i in (0, 1)]
        mat = csr_matrix((np.ones(len(src)), (src, dst)), shape=(n, n))
        assert connected_components(mat, directed=True, connection="strong")[0] == 1
    a, b = street_graph(np.random.default_rng(5), 150), street_graph(np.random.default_rng(5), 150)
    assert a.edges == b.edges and np.array_equal(a.xy, b.xy)
    assert any(e.oneway for e in a.edges)


def test_street_examples_carry_one_way_roads_and_the_cap(tmp_path):
    data = make_shard(2, 2, sample_streets, per_graph=2, samples=50)
    for ex in data:
        assert ex["oneway"].dtype == torch.bool and ex["oneway"].shape == ex["y"].shape
        # these (seeded) street networks have >= 64 PBPs: uncapped labels, the cap is inf
        assert float(ex["penalty"][0]) == float("inf")
    path = tmp_path / "city-0000.pt"
    from sapcosim.sap.gnn.data import save_shard
    save_shard(data, path)
    back = load_shard(path)
    assert all(set(a) == set(b) for a, b in zip(data, back, strict=True))
    inputs = with_model_inputs(back, GNNConfig().features)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2))
    out = model(inputs[0]["x"], inputs[0]["edge_index"], inputs[0]["edge_attr"])
    assert out.shape == back[0]["y"].shape and torch.all(out >= 0)


def test_an_index_of_the_old_layout_regenerates(tmp_path):
    paths = generate_dataset(tmp_path, 2, seed=1, workers=1, shard_size=2, samples=10,
                             prefix="city", offset=50_000)
    index = json.loads((tmp_path / "shards.json").read_text())
    assert index == {"city-0000.pt": [100_003 + 50_000, 2, 10, LAYOUT]}
    (tmp_path / "shards.json").write_text(json.dumps({"city-0000.pt": [150_003, 2, 10]}))
    stamp = paths[0].stat().st_mtime_ns
    generate_dataset(tmp_path, 2, seed=1, workers=1, shard_size=2, samples=10, prefix="city",
                     offset=50_000)
    assert paths[0].stat().st_mtime_ns != stamp


def test_city_predictor_on_a_one_way_graph(tmp_path):
    torch.manual_seed(0)
    path = tmp_path / "w.pt"
    save_weights(ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2)).eval(), path, {})
    pred = LIAPPredictor(path)
    g = build_graph(scenario_from_dict(ring()))
    vc = pred.team_value_change(g, g.initial_status(), [(at_node(2), 1)])
    assert vc.shape == (1,) and vc[0] >= 0.0
    status = g.initial_status()
    status[0] = OPEN
    assert pred.team_value_change(g, status, [(at_node(2), 1)])[0] == 0.0


def _grid() -> Scenario:
    """3 x 3 junctions 100 m apart; the top row one-way, one road uncertain."""
    xy = np.array([(x, y) for y in (0, 100, 200) for x in (0, 100, 200)], dtype=float)
    edges = []
    for i in range(9):
        if i % 3 < 2:
            edges.append(Edge(i, i + 1, 100.0, 0.3 if i == 0 else 0.0, i >= 6))
        if i < 6:
            edges.append(Edge(i, i + 3, 100.0, 0.0))
    return Scenario("grid", [f"v{i}" for i in range(9)], xy, edges, [], [])


def test_top_up_prefers_two_way_roads_then_makes_one_way_ones_two_way():
    le = benchmark("liap_eval")
    scn = _grid()  # 12 roads: 1 uncertain, 9 certain two-way, 2 one-way
    out, counts = le.top_up(scn, 5, np.random.default_rng(0), oneway_pbps=False)
    assert counts == {"own": 1, "two_way": 4, "one_way": 0}
    assert sum(e.p > 0 for e in out.edges) == 5 and sum(e.oneway for e in out.edges) == 2
    out, counts = le.top_up(scn, 12, np.random.default_rng(0), oneway_pbps=False)
    assert counts == {"own": 1, "two_way": 9, "one_way": 2}
    assert all(0.1 <= e.p <= 0.6 for e in out.edges[1:]) and not any(e.oneway for e in out.edges)
    assert out.edges[0] == scn.edges[0]
    same, _ = le.top_up(scn, 12, np.random.default_rng(0), oneway_pbps=False)
    assert same.edges == out.edges
    assert le.top_up(scn, 0, np.random.default_rng(0))[0].edges == scn.edges
    build_graph(out)
    # where the planning graph lets one-way roads carry PBPs they stay one-way
    kept, _ = le.top_up(scn, 12, np.random.default_rng(0), oneway_pbps=True)
    assert [e.p for e in kept.edges] == [e.p for e in out.edges]
    assert sum(e.oneway for e in kept.edges) == 2


def test_district_mode_pieces_on_a_real_cut_out(imported_district):
    """The evaluation loop on an imported OSM cut-out, topped up to 20 uncertain roads."""
    from sapcosim.networks.sumo_net import read_net

    le = benchmark("liap_eval")
    scn = read_net(imported_district / "district.net.xml").scenario
    topped, counts = le.top_up(scn, 20, np.random.default_rng(1))
    g = build_graph(topped)
    assert g.n_pbps == counts["own"] + counts["two_way"] + counts["one_way"]
    assert g.n_pbps >= min(20, len(scn.edges))
    torch.manual_seed(0)
    model = ValueChangeGNN(GNNConfig(hidden=8, layers=1, heads=2)).eval()
    path = imported_district.parent / "tiny.pt"
    save_weights(model, path, {})
    res = le.run(le.fixed_graph(g), 2, np.random.default_rng(0), LIAPPredictor(path),
                 ceiling=np.random.default_rng(1))
    assert res["n"] == 2 and -1.0 <= res["spearman"] <= 1.0 and 0.0 <= res["top1"] <= 1.0
    assert 0.0 <= res["iap_ratio"] <= 1.0 and len(res["ratios"]) == 2
    assert res["spearman_mc"] > 0.5  # the estimator against itself
    assert (g.initial_status() == UNKNOWN).sum() == g.n_pbps


def test_shipped_weights_know_cities_and_carry_their_record():
    from sapcosim.sap.gnn.model import WEIGHTS

    if not WEIGHTS.exists():
        pytest.skip("no shipped weights")
    pred = LIAPPredictor()
    assert pred.model.cfg.features == "cities4" and pred.model.residual
    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    assert meta == pred.meta
    assert meta["command"].startswith("cosim train-gnn --seed ") and meta["city_examples"] > 0
    assert "shard_seeds" in meta and not meta["stopped_by_time_cap"]
    ev = meta["evaluation"]
    # measured against the uncapped city labels: issue 15's floor (0.85 / 70%), better than the
    # weights before them, short of the estimator against itself, and (recorded as it is) short
    # of the network's own Monte Carlo input ranked alone
    overall, before = ev["districts"]["overall"], ev["previous_weights"]["districts_overall"]
    assert before["spearman"] < 0.85 <= overall["spearman"] < ev["districts"][
        "monte_carlo_against_itself"]["spearman"]
    assert before["top1"] < 0.70 <= overall["top1"]
    assert overall["spearman"] < ev["input_estimate_alone"]["districts"]["overall"]["spearman"]
