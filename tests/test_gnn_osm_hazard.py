"""The street-network training graphs with the hazard of an OSM import (``cityosm`` shards):
the hazard hook of :func:`sap.gnn.data.street_graph` and :func:`cosim.gnn_pipeline.osm_street_hazard`."""

import numpy as np
import pytest

from sapcosim.cosim.gnn_pipeline import (
    CITY_OSM_OFFSET,
    osm_street_hazard,
    sample_streets_osm,
    street_class_hazard,
    train_gnn,
)
from sapcosim.osm_import.hazard import hazard_tables
from sapcosim.sap.gnn.data import StreetRoad, make_shard, street_graph
from sapcosim.sap.gnn.train import TrainConfig


def _recorded(seed: int, n: int) -> tuple[list[StreetRoad], list]:
    """The roads ``street_graph`` hands its hazard model, and the edges it returns, when every
    road gets p = 0.3."""
    seen: list[StreetRoad] = []

    def hazard(rng: np.random.Generator, roads: list[StreetRoad]) -> list[float]:
        seen.extend(roads)
        return [0.3] * len(roads)

    return seen, street_graph(np.random.default_rng(seed), n, hazard=hazard).edges


def test_the_hazard_model_sees_every_road_and_sets_its_p():
    for seed in range(6):
        roads, edges = _recorded(seed, 150)
        assert len(roads) == len(edges) and all(e.p == 0.3 for e in edges)
        assert [r.oneway for r in roads] == [e.oneway for e in edges]
        stubs = [r.stub for r in roads]
        # the dead-end stubs come last, and have no street line
        assert stubs == sorted(stubs) and any(stubs)
        assert all(r.line is None for r in roads if r.stub)
        assert not any(r.oneway for r in roads if r.bridge)
        # a bridge crosses the river: its midpoint is over the water
        assert all(r.water_m == 0.0 for r in roads if r.bridge)
        if not any(r.bridge for r in roads):
            assert all(r.water_m == float("inf") for r in roads)
        else:
            assert all(0.0 <= r.water_m < float("inf") for r in roads)


def test_the_hook_leaves_the_network_itself_as_it_was():
    """The same generator gives the same junctions and roads with or without a hazard model."""
    for seed in range(4):
        plain = street_graph(np.random.default_rng(seed), 200)
        _, edges = _recorded(seed, 200)
        assert [(e.u, e.v, e.length, e.oneway) for e in plain.edges] == [
            (e.u, e.v, e.length, e.oneway) for e in edges]


def _road(line=None, stub=False, bridge=False, water=float("inf"), oneway=False) -> StreetRoad:
    return StreetRoad(line, stub, bridge, water, oneway)


def test_default_tables_give_the_district_imports_levels():
    """Under the default tables a road's p is one of import-osm's: residential 0.12, service 0.15,
    a residential bridge 1 - 0.88 * 0.5 * 0.75 = 0.67, near water 1 - 0.88 * 0.75 = 0.34; major
    classes (p < min_p = 0.1) are certain."""
    cfg = hazard_tables()
    classes = {k: v for k, v in cfg["road_class"].items() if k != "default"}
    levels = {0.0}
    for base in classes.values():
        for bridge in (False, True):
            for water in (False, True):
                keep = (1 - base) * (0.5 if bridge else 1.0) * (0.75 if water else 1.0)
                p = round(1 - keep, 4)
                levels.add(p if p >= 0.1 else 0.0)
    roads = [_road(("h", i % 5)) for i in range(40)] + [_road(stub=True) for _ in range(10)]
    roads += [_road(("v", 0), bridge=True, water=0.0), _road(("v", 1), water=20.0),
              _road(("v", 1), water=80.0, oneway=True)]
    for seed in range(20):
        p = street_class_hazard(np.random.default_rng(seed), roads, cfg)
        assert set(p) <= levels
        # the roads of one street line share its class, so its p
        for i in range(5):
            assert len({p[k] for k in range(40) if k % 5 == i}) == 1
        assert set(p[40:50]) <= {0.12, 0.15}  # stubs: service or residential
        assert p[50] >= 0.5  # a bridge over the river
        # the same line: 20 m from the water adds the water's 0.25, 80 m does not
        assert p[51] >= 0.25
        if p[52] > 0:
            assert p[51] == pytest.approx(round(1 - (1 - p[52]) * 0.75, 4))
    cls = street_class_hazard(np.random.default_rng(0), [_road(("h", 0))] * 3, cfg)
    assert cls[0] == cls[1] == cls[2]


def test_osm_street_networks_are_seeded_and_mostly_at_the_import_levels():
    a, b = sample_streets_osm(np.random.default_rng(3)), sample_streets_osm(np.random.default_rng(3))
    assert a.edges == b.edges and np.array_equal(a.xy, b.xy)
    shares = []
    for seed in range(6):
        scn = sample_streets_osm(np.random.default_rng(seed))
        p = np.array([e.p for e in scn.edges])
        assert 100 <= len(scn.xy) <= 900
        assert np.all((p == 0) | ((p >= 0.05) & (p <= 0.95)))
        shares.append(np.mean(p > 0))
        # one-way streets can be uncertain, as in an import
    assert 0.3 <= float(np.mean(shares)) <= 0.95
    assert any(e.oneway and e.p > 0 for e in a.edges)
    # labelled examples from them (a tiny Monte Carlo)
    data = make_shard(4, 2, sample_streets_osm, per_graph=2, samples=20)
    assert len(data) == 2 and all(float(ex["y"].min()) >= 0.0 for ex in data)


def test_the_scaled_tables_are_drawn_from_the_generator():
    roads = [_road(("h", i % 3)) for i in range(12)]
    draws = {tuple(osm_street_hazard(np.random.default_rng(s), roads)) for s in range(12)}
    assert len(draws) > 2  # classes and tables vary with the seed
    assert osm_street_hazard(np.random.default_rng(1), roads) == osm_street_hazard(
        np.random.default_rng(1), roads)


def test_the_osm_hazard_family_is_trained_on_only_when_asked(tmp_path):
    """``--osm-hazard-cities`` adds the cityosm shards and says so in the record; without it the
    mixture (and the command that regenerates the shipped weights) is the one they were made with."""
    cfg = TrainConfig(epochs=1)  # (the CLI's settings: its command reproduces them)
    plain = train_gnn(0, 4, tmp_path / "plain", tmp_path / "plain.pt", 1, cfg, log=False,
                      city_examples=1)
    assert not list((tmp_path / "plain").glob("cityosm-*.pt"))
    assert plain["city_osm_examples"] == 0 and "OSM import" not in plain["graphs"]
    assert plain["command"] == "cosim train-gnn --seed 0 --examples 4 --epochs 1"
    assert str(CITY_OSM_OFFSET) not in plain["shard_seeds"]
    osm = train_gnn(0, 4, tmp_path / "osm", tmp_path / "osm.pt", 1, cfg, log=False,
                    city_examples=1, osm_hazard=True)
    assert [p.name for p in (tmp_path / "osm").glob("cityosm-*.pt")] == ["cityosm-0000.pt"]
    assert osm["city_osm_examples"] == 1 and osm["examples"] == plain["examples"] + 1
    assert osm["command"] == "cosim train-gnn --seed 0 --examples 4 --epochs 1 --osm-hazard-cities"
    assert str(CITY_OSM_OFFSET) in osm["shard_seeds"]
