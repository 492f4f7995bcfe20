import itertools

import numpy as np
import pytest

from sapcosim.networks.generators import ENVIRONMENTS, generate
from sapcosim.sap.errors import ScenarioError
from sapcosim.sap.scenario import check_solvable, components

SEEDS = range(6)


def _components(scn):
    return len(set(components(len(scn.node_ids), [(e.u, e.v) for e in scn.edges])))


@pytest.mark.parametrize("env", ENVIRONMENTS)
def test_deterministic_connected_distinct_pairs(env):
    for seed in SEEDS:
        a = generate(env, seed, 3, 2)
        b = generate(env, seed, 3, 2)
        assert a.to_dict() == b.to_dict()
        assert _components(a) == 1
        check_solvable(a)
        assert len(set(a.ugvs)) == 3 and all(s != g for s, g in a.ugvs)
        assert len({s for s, _ in a.ugvs}) == 3
        assert len(a.uavs) == 2
    assert generate(env, 0).to_dict() != generate(env, 1).to_dict()


def test_random_town_structure():
    for seed in SEEDS:
        scn = generate("random", seed)
        xy = scn.xy
        assert len(scn.node_ids) == 16
        gaps = [np.hypot(*(xy[i] - xy[j])) for i, j in itertools.combinations(range(16), 2)]
        assert min(gaps) >= 20.0 - 1e-3
        assert 28 <= len(scn.edges) <= 30
        assert all(e.length <= 40.0 + 1e-3 for e in scn.edges)
        ps = np.array([e.p for e in scn.edges])
        high = ((ps > 0.6) & (ps < 0.8)).sum()
        assert high == round(0.4 * len(ps))
        assert np.all((ps > 0.1) & (ps < 0.8))
        s, g = scn.ugvs[0]
        assert xy[s, 0] == xy[:, 0].min()
        far = max(range(16), key=lambda v: np.hypot(*(xy[v] - xy[s])))
        assert g == far


def test_bridges_bands():
    for seed in SEEDS:
        scn = generate("bridges", seed)
        ys = scn.xy[:, 1]
        crossing = [e for e in scn.edges if ys[e.u] * ys[e.v] < 0]
        assert len(crossing) == 3
        bands = sorted(e.p for e in crossing)
        assert 0.15 <= bands[0] <= 0.25 and 0.35 <= bands[1] <= 0.45 and 0.45 <= bands[2] <= 0.65
        others = [e.p for e in scn.edges if e not in crossing]
        assert all(0.1 <= p <= 0.7 for p in others)
        s, g = scn.ugvs[0]
        assert ys[s] > 0 > ys[g]


def test_bridges_shortest_route_has_riskiest_bridge():
    scn = generate("bridges", 3)
    ys = scn.xy[:, 1]
    crossing = [e for e in scn.edges if ys[e.u] * ys[e.v] < 0]
    s, _ = scn.ugvs[0]
    nearest = min(crossing, key=lambda e: abs(scn.xy[e.u, 0] - scn.xy[s, 0]))
    assert nearest.p == max(e.p for e in crossing)


def test_islands_bands():
    for seed in SEEDS:
        scn = generate("islands", seed)
        short = [e for e in scn.edges if e.length < 40]
        long = [e for e in scn.edges if e.length >= 40]
        assert all(0.0 <= e.p <= 0.2 for e in short)
        assert all(0.2 <= e.p <= 0.65 for e in long)
        assert len(long) >= 5
        assert 24 <= len(scn.node_ids) <= 30


def test_bad_requests():
    with pytest.raises(ScenarioError):
        generate("volcano", 0)
    with pytest.raises(ScenarioError):
        generate("bridges", 0, n_ugvs=9)


def test_a_familys_team_limit_is_the_same_on_every_seed() -> None:
    """islands held 8-10 UGVs by seed, so a batch's check of its first seed let a team of 9 into
    runs that failed on other seeds."""
    for seed in range(20):
        assert len(generate("islands", seed, 8, 1).ugvs) == 8
        with pytest.raises(ScenarioError, match="at most 8 UGVs"):
            generate("islands", seed, 9, 1)
