import csv
import json

import pytest

from sapcosim.cosim.cli import SIM_COLUMNS, main
from sapcosim.sap.graph import build_graph
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.scenario import load_scenario
from sapcosim.sap.worlds import trial_world


def run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_generate_sim_exact_end_to_end(tmp_path, capsys):
    scn = tmp_path / "town.json"
    rc, _, _ = run(capsys, "generate", "random", "--seed", "2", "--ugvs", "2", "--uavs", "1",
                   "--out", str(scn))
    assert rc == 0
    doc = json.loads(scn.read_text())
    assert len(doc["ugvs"]) == 2 and len(doc["uavs"]) == 1
    out = tmp_path / "res" / "results.csv"
    rc, stdout, _ = run(capsys, "sim", "--scenario", str(scn), "--planner", "ctp", "--trials", "2",
                        "--rollouts", "50", "--seed", "4", "--out", str(out))
    assert rc == 0
    assert "mean cost" in stdout and "95% CI" in stdout
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 2 and list(rows[0]) == SIM_COLUMNS
    assert b"\r" not in out.read_bytes()  # \n line ends
    assert all(r["reached"] == "True" and float(r["cost"]) > 0 for r in rows)
    assert len(rows[0]["cost_per_ugv"].split(";")) == 2
    cfg = json.loads((tmp_path / "res" / "results.config.json").read_text())
    assert cfg["seed"] == 4 and cfg["rollouts"] == 50 and cfg["scenario"]["name"] == "random-2"


def test_sim_is_reproducible(tmp_path, capsys, data_dir):
    outs = []
    for i in range(2):
        out = tmp_path / f"r{i}.csv"
        run(capsys, "sim", "--scenario", str(data_dir / "small-24.json"), "--trials", "3",
            "--rollouts", "100", "--out", str(out))
        outs.append([r["cost"] for r in csv.DictReader(out.open())])
    assert outs[0] == outs[1]


def test_exact_prints_json(capsys, data_dir):
    rc, out, _ = run(capsys, "exact", "--scenario", str(data_dir / "two-routes.json"))
    assert rc == 0
    vals = json.loads(out)
    assert vals["exact_ctp"] == pytest.approx(25.0) and vals["clairvoyant"] == pytest.approx(20.0)


@pytest.mark.parametrize("args, needle", [
    (["sim", "--scenario", "missing.json", "--out", "x.csv"], "not found"),
    (["exact", "--scenario", "{bad}"], "not found"),
    (["sim", "--planner", "nope", "--env", "random", "--out", "x.csv"], "--planner"),
    (["sim", "--out", "x.csv"], "--scenario"),
    (["generate", "volcano", "--out", "x.json"], "volcano"),
    (["sim", "--env", "random", "--trials", "0", "--out", "x.csv"], "--trials"),
])
def test_bad_input_exit_2_one_line(tmp_path, capsys, monkeypatch, args, needle):
    monkeypatch.chdir(tmp_path)
    rc, _, err = run(capsys, *args)
    assert rc == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and needle in lines[0] and lines[0].startswith("cosim: error:")


@pytest.mark.parametrize("content, needle", [
    ("{not json", "malformed JSON"),
    (json.dumps({"nodes": [{"id": "a", "x": 0, "y": 0}], "edges": [{"u": "a", "v": "b"}],
                 "ugvs": [{"start": "a", "goal": "a"}]}), "unknown node 'b'"),
    (json.dumps({"nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 1, "y": 0}],
                 "edges": [{"u": "a", "v": "b", "p": 2}], "ugvs": [{"start": "a", "goal": "b"}]}),
     "outside [0, 1]"),
    (json.dumps({"nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 1, "y": 0}],
                 "edges": [], "ugvs": [{"start": "a", "goal": "b"}]}), "unreachable"),
])
def test_bad_scenarios(tmp_path, capsys, content, needle):
    f = tmp_path / "s.json"
    f.write_text(content)
    for args in (["sim", "--scenario", str(f), "--out", str(tmp_path / "o.csv")],
                 ["exact", "--scenario", str(f)]):
        rc, _, err = run(capsys, *args)
        assert rc == 2 and needle in err and len(err.strip().splitlines()) == 1


def test_sim_clairvoyant_bound_drives_each_trials_shortest_route(tmp_path, capsys, data_dir):
    path = data_dir / "two-routes.json"
    out = tmp_path / "c.csv"
    rc, _, _ = run(capsys, "sim", "--scenario", str(path), "--planner", "clairvoyant",
                   "--trials", "8", "--seed", "3", "--out", str(out))
    assert rc == 0
    scn = load_scenario(path)
    g = build_graph(scn)
    (s, q), = scn.ugvs
    for r in csv.DictReader(out.open()):
        world = trial_world(g, scn.ugvs, 3, int(r["trial"]))
        best = BatchedPaths(g).to_targets(world[None], [q])[0][0, s]
        assert float(r["cost"]) == pytest.approx(best, abs=1e-3) and r["uavs"] == "0"


def test_the_default_run_folder_of_a_gzipped_network_drops_its_suffixes(tmp_path, monkeypatch,
                                                                        capsys):
    """runs/<net>-<planner>-s<seed>: ``city`` for city.net.xml.gz as for city.net.xml (the
    folder was runs/city.net.xml.gz-...)."""
    import gzip

    from sapcosim.networks.sumo_net import bundled_net

    monkeypatch.chdir(tmp_path)
    (tmp_path / "city.net.xml.gz").write_bytes(gzip.compress(bundled_net("bridges").read_bytes()))
    taken = tmp_path / "runs" / "city-ctp-s0"
    taken.mkdir(parents=True)
    (taken / "mine.txt").write_text("x")  # (a folder cosim did not write: refused, naming it)
    assert main(["run", "--net", "city.net.xml.gz", "--planner", "ctp", "--uavs", "0"]) == 2
    err = capsys.readouterr().err
    assert "runs/city-ctp-s0" in err and err.count("\n") == 1
