import json

import numpy as np
import pytest

from sapcosim.sap.errors import ScenarioError
from sapcosim.sap.graph import build_graph
from sapcosim.sap.scenario import load_scenario, scenario_from_dict
from sapcosim.sap.status import BLOCKED, UNKNOWN

BASE = {
    "nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 3, "y": 4}, {"id": "c", "x": 6, "y": 0}],
    "edges": [{"u": "a", "v": "b", "p": 0.3}, {"u": "b", "v": "c"}],
    "ugvs": [{"start": "a", "goal": "c"}],
}


def doc(**changes):
    d = json.loads(json.dumps(BASE))
    d.update(changes)
    return d


def test_defaults_length_p_and_uavs():
    scn = scenario_from_dict(doc())
    assert scn.edges[0].length == pytest.approx(5.0)
    assert scn.edges[1].p == 0.0
    assert scn.uavs == []


def test_pbp_at_midpoint_splits_the_road():
    g = build_graph(scenario_from_dict(doc()))
    assert g.n_vertices == 3 and g.n_pbps == 1
    assert np.allclose(g.xy[3], [1.5, 2.0])
    assert g.length(0, 3) == pytest.approx(2.5) and g.length(3, 1) == pytest.approx(2.5)
    assert not g.has_edge(0, 1)
    assert g.length(1, 2) == pytest.approx(5.0)


def test_p_one_is_known_blocked():
    d = doc(edges=[{"u": "a", "v": "b", "p": 1.0}, {"u": "b", "v": "c"}, {"u": "a", "v": "c"}])
    g = build_graph(scenario_from_dict(d))
    assert list(g.initial_status()) == [BLOCKED]
    d["edges"][0]["p"] = 0.5
    assert list(build_graph(scenario_from_dict(d)).initial_status()) == [UNKNOWN]


@pytest.mark.parametrize("change, message", [
    ({"extra": 1}, "unknown key 'extra'"),
    ({"edges": [{"u": "a", "v": "zz"}]}, "unknown node 'zz'"),
    ({"edges": [{"u": "a", "v": "b", "p": 1.5}, {"u": "b", "v": "c"}]}, "outside [0, 1]"),
    ({"edges": [{"u": "a", "v": "b", "q": 1}]}, "unknown key 'q'"),
    ({"ugvs": [{"start": "a", "goal": "c", "speed": 2}]}, "unknown key 'speed'"),
    ({"edges": [{"u": "a", "v": "b"}]}, "unreachable"),
    ({"edges": [{"u": "a", "v": "b", "p": 1.0}, {"u": "b", "v": "c"}]}, "unreachable"),
    ({"nodes": [{"id": "a", "x": 0, "y": "north"}]}, "finite number"),
    ({"edges": [{"u": "a", "v": "b", "length": -1}, {"u": "b", "v": "c"}]}, "positive"),
    ({"ugvs": [{"start": "c", "goal": "c"}]}, "start and goal are the same vertex 'c'"),
    # (finite, but `cosim net` wrote inf into the shapes, which `cosim run` then refused)
    ({"nodes": [{"id": "a", "x": 1e308, "y": 0}]}, "coordinates beyond"),
    ({"edges": [{"u": "a", "v": "b", "length": 1e300}, {"u": "b", "v": "c"}]}, "length beyond"),
])
def test_validation_errors_are_one_line(change, message):
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict(doc(**change))
    assert message in str(err.value)
    assert "\n" not in str(err.value)


def test_load_missing_and_malformed(tmp_path):
    with pytest.raises(ScenarioError, match="not found"):
        load_scenario(tmp_path / "nope.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{ nodes: ")
    with pytest.raises(ScenarioError, match="malformed JSON"):
        load_scenario(bad)


def test_roundtrip(tmp_path, data_dir):
    scn = load_scenario(data_dir / "small-14.json")
    out = tmp_path / "s.json"
    out.write_text(json.dumps(scn.to_dict()))
    again = load_scenario(out)
    assert again.node_ids == scn.node_ids
    assert [e.p for e in again.edges] == [e.p for e in scn.edges]
    assert again.ugvs == scn.ugvs
