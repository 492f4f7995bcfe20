"""cosim batch / cosim report: grids, resume, failures, executors, bad configs."""

from __future__ import annotations

import csv
import gzip
import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from sapcosim.cosim.batch import fingerprint, run_batch
from sapcosim.cosim.batch_config import ConfigError, load_config
from sapcosim.cosim.cli import main
from sapcosim.cosim.report import build_report, compare
from sapcosim.cosim.results import COLUMNS, KEY, TIMING, read_results
from sapcosim.networks.generators import generate
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.sap.scenario import scenario_from_dict
from tests.conftest import OSM_FIXTURE

GRID = """
name = "tiny"
seeds = 2
planners = ["ctp", "sap-dap"]
teams = [[1, 1]]
rollouts = 60
modes = ["graph"]

[[environments]]
family = "random"
"""


def write(tmp_path: Path, text: str, name: str = "grid.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def rows_of(out: Path) -> list[dict[str, str]]:
    return list(csv.DictReader((out / "results.csv").open()))


def test_batch_runs_the_grid_and_reports(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    rows = rows_of(out)
    # CTP runs without drones; SAP-DAP with one; two seeds each
    assert sorted((r["planner"], r["uavs"], r["seed"]) for r in rows) == [
        ("ctp", "0", "0"), ("ctp", "0", "1"), ("sap-dap", "1", "0"), ("sap-dap", "1", "1")]
    assert all(r["reached"] == "True" and not r["error"] for r in rows)
    assert (out / "config.toml").read_text() == cfg.read_text()
    for name in ("summary.csv", "table.md", "distance_graph.png", "decision_time_graph.png",
                 "reduction_graph.png"):
        assert (out / name).exists(), name
    for name in ("results.csv", "summary.csv"):  # files that join: \n line ends, as in SUMO's
        assert b"\r" not in (out / name).read_bytes(), name
    summary = list(csv.DictReader((out / "summary.csv").open()))
    dap = next(r for r in summary if r["planner"] == "sap-dap")
    ctp = {r["seed"]: float(r["cost"]) for r in rows if r["planner"] == "ctp"}
    mine = {r["seed"]: float(r["cost"]) for r in rows if r["planner"] == "sap-dap"}
    expected = 100 * (sum(ctp.values()) - sum(mine.values())) / sum(ctp.values())
    assert float(dap["reduction_pct"]) == pytest.approx(expected, abs=0.01)
    assert "| 1 | SAP-DAP | 1 |" in (out / "table.md").read_text()
    # cosim report rebuilds the same summary from results.csv alone
    before = (out / "summary.csv").read_text()
    for name in ("summary.csv", "table.md"):
        (out / name).unlink()
    assert main(["report", str(out)]) == 0
    assert (out / "summary.csv").read_text() == before


def test_clairvoyant_bound_rows_and_report(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID.replace('planners = ["ctp", "sap-dap"]',
                                       'planners = ["ctp", "clairvoyant"]'))
    out = tmp_path / "c"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    rows = rows_of(out)
    bound = {r["seed"]: float(r["cost"]) for r in rows if r["planner"] == "clairvoyant"}
    ctp = {r["seed"]: float(r["cost"]) for r in rows if r["planner"] == "ctp"}
    assert len(bound) == 2 and all(r["uavs"] == "0" for r in rows)
    assert all(bound[s] <= ctp[s] + 1e-9 for s in ctp)
    summary = list(csv.DictReader((out / "summary.csv").open()))
    red = float(next(r for r in summary if r["planner"] == "clairvoyant")["reduction_pct"])
    assert red == pytest.approx(100 * (1 - sum(bound.values()) / sum(ctp.values())), abs=0.01)
    assert "| 1 x 0 | clairvoyant (bound) |" in (out / "reductions.md").read_text()


def test_a_results_file_of_an_earlier_version_gets_unix_line_ends(tmp_path: Path) -> None:
    """Earlier versions ended results.csv lines in \r\n; a rerun rewrites them (rows kept)."""
    cfg = write(tmp_path, GRID)
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    before = (out / "results.csv").read_bytes()
    (out / "results.csv").write_bytes(before.replace(b"\n", b"\r\n"))
    assert run_batch(cfg, out, workers=1, progress=False) == (0, 4)
    assert (out / "results.csv").read_bytes() == before


def test_resume_after_a_kill_loses_and_duplicates_nothing(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID)
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    full = rows_of(out)
    lines = (out / "results.csv").read_text().splitlines(keepends=True)
    # killed after two rows, in the middle of writing the third
    (out / "results.csv").write_text("".join(lines[:3]) + lines[3][:17])
    ran, skipped = run_batch(cfg, out, workers=2, progress=False)
    assert (ran, skipped) == (2, 2)
    again = rows_of(out)
    keys = [tuple(r[k] for k in KEY) for r in again]
    assert len(keys) == len(set(keys)) == len(full)

    def strip(rows: list[dict[str, str]]) -> dict[tuple, dict[str, str]]:
        return {tuple(r[k] for k in KEY): {k: v for k, v in r.items() if k not in TIMING}
                for r in rows}

    assert strip(again) == strip(full)  # same seeds, same rows
    assert run_batch(cfg, out, workers=1, progress=False) == (0, 4)


def test_a_failing_run_is_recorded_and_the_batch_goes_on(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID.replace('planners = ["ctp", "sap-dap"]',
                                       'planners = ["exact", "ctp"]').replace(
        "teams = [[1, 1]]", "teams = [[2, 1]]"))
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    rows = read_results(out / "results.csv")
    bad = [r for r in rows if r["planner"] == "exact"]
    assert len(bad) == 2 and all("exactly one UGV" in r["error"] for r in bad)
    assert all(r["reached"] == "True" for r in rows if r["planner"] == "ctp")
    # a rerun runs the faults again, not a mission whose UGV its planner trapped (an outcome: the
    # same seed traps it again)
    trapped = "UGV 0 is trapped: no road that is not known to be blocked leads to its goal"
    text = (out / "results.csv").read_text().splitlines()
    i = next(i for i, line in enumerate(text) if ",ctp," in line)
    cells = text[i].split(",")
    cells[COLUMNS.index("error")] = trapped
    cells[COLUMNS.index("reached")] = "False"
    text[i] = ",".join(cells)
    (out / "results.csv").write_text("\n".join(text) + "\n")
    assert run_batch(cfg, out, workers=1, progress=False)[0] == 2  # the two 'exact' rows
    rows = read_results(out / "results.csv")
    assert sum(r["error"] == trapped for r in rows) == 1 and len(rows) == 4


@pytest.mark.parametrize("text, key", [
    (GRID + "\nplannerz = 3\n", "plannerz"),
    (GRID.replace("seeds = 2", 'seeds = "two"'), "seeds"),
    (GRID.replace('family = "random"', 'family = "moon"'), "family"),
    (GRID.replace('modes = ["graph"]', 'modes = ["gpu"]'), "modes"),
    (GRID + '\n[[environments]]\nnet = "missing.net.xml"\n', "net"),
    ("seeds = [", "TOML"),
    (GRID.replace("seeds = 2", 'seeds = 2\nshuffle_outcomes = "yes"'), "shuffle_outcomes"),
    (GRID.replace("seeds = 2", "seeds = 2\nshuffle_outcomes = true\nkeep_runs = true"),
     "shuffle_outcomes"),
    # (these ran: [1, 2] UGVs as 1, top_k [2, 3] as 2, first_seed [3, 4] as 3, and
    # 2,000,000,000 seeds ran out of memory listing them, a traceback)
    (GRID.replace("teams = [[1, 1]]", "teams = [[[1, 2], 1]]"), "'teams' must be an integer"),
    ("top_k = [2, 3]\n" + GRID, "'top_k' must be an integer >= 1, not [2, 3]"),
    (GRID.replace("seeds = 2", "seeds = 2\nfirst_seed = [3, 4]"), "'first_seed'"),
    (GRID.replace("seeds = 2", "seeds = [0, 1]\nfirst_seed = 3"), "with a list of seeds"),
    (GRID.replace("seeds = 2", "seeds = 2000000000"), "at most 1,000,000 seeds"),
    # (a team larger than the family holds was a fault row, run again by every rerun)
    (GRID.replace("teams = [[1, 1]]", "teams = [[6, 1]]").replace('"random"', '"bridges"'),
     "environment bridges: bridges supports at most 5 UGVs"),
])
def test_malformed_config(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str,
                          key: str) -> None:
    cfg = write(tmp_path, text)
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0], err
    assert not (tmp_path / "b" / "results.csv").exists()


def test_sumo_mode_runs_the_co_simulation(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID.replace('modes = ["graph"]', 'modes = ["sumo"]').replace(
        "seeds = 2", "seeds = 1"))
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    rows = read_results(out / "results.csv")
    assert len(rows) == 2 and all(r["reached"] == "True" for r in rows)
    assert (out / "nets" / "random-s0-n1.net.xml").exists()
    build_report(out)
    assert (out / "distance_sumo.png").exists()


def test_ray_executor_matches_local(tmp_path: Path) -> None:
    pytest.importorskip("ray")
    cfg = write(tmp_path, GRID)
    run_batch(cfg, tmp_path / "local", workers=1, progress=False)
    run_batch(cfg, tmp_path / "ray", executor="ray", progress=False)

    def strip(out: Path) -> dict[tuple, dict[str, str]]:
        return {tuple(r[k] for k in KEY): {k: v for k, v in r.items() if k not in TIMING}
                for r in rows_of(out)}

    assert strip(tmp_path / "ray") == strip(tmp_path / "local")


def test_compare_pairs_planners_on_the_same_seeds() -> None:
    rows = []
    for seed, (iap, liap) in enumerate([(100.0, 110.0), (200.0, 190.0), (300.0, 330.0)]):
        for planner, cost in (("sap-iap", iap), ("sap-liap", liap)):
            rows.append({"env": "random", "mode": "graph", "ugvs": 1, "uavs": 1, "rollouts": 10,
                         "seed": seed, "planner": planner, "cost": cost, "ok": True})
    rows.append({**rows[-1], "seed": 9})  # no sap-iap partner: left out
    t = compare(pd.DataFrame(rows), "sap-liap", "sap-iap")
    assert len(t) == 1 and t["n"].iloc[0] == 3
    # mean difference (10 - 10 + 30) / 3 = 10 m against a mean of 200 m
    assert t["diff_pct"].iloc[0] == pytest.approx(5.0)


def test_seeds_option_grows_a_study_in_steps(tmp_path: Path) -> None:
    cfg = write(tmp_path, GRID.replace('planners = ["ctp", "sap-dap"]', 'planners = ["ctp"]'))
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--seeds", "1"]) == 0
    assert [r["seed"] for r in rows_of(out)] == ["0"]
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert sorted(r["seed"] for r in rows_of(out)) == ["0", "1"]


def test_only_planners_runs_part_of_the_grid(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = write(tmp_path, GRID.replace("seeds = 2", "seeds = 1"))
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1",
                 "--only-planners", "ctp"]) == 0
    assert [r["planner"] for r in rows_of(out)] == ["ctp"]
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert sorted(r["planner"] for r in rows_of(out)) == ["ctp", "sap-dap"]
    capsys.readouterr()
    assert main(["batch", str(cfg), "--out", str(out), "--only-planners", "sap-iap"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "sap-iap" in err[0]


def test_only_envs_runs_part_of_the_grid(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    two = GRID.replace("seeds = 2", "seeds = 1").replace('planners = ["ctp", "sap-dap"]',
                                                       'planners = ["ctp"]')
    cfg = write(tmp_path, two + '\n[[environments]]\nfamily = "bridges"\n')
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1",
                 "--only-envs", "bridges"]) == 0
    assert [r["env"] for r in rows_of(out)] == ["bridges"]
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert sorted(r["env"] for r in rows_of(out)) == ["bridges", "random"]
    capsys.readouterr()
    assert main(["batch", str(cfg), "--out", str(out), "--only-envs", "islands"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "islands" in err[0]


def test_a_net_without_pbp_p_records_its_default_hazard_rule(tmp_path: Path) -> None:
    """A folder's results on such a net came from the default hazard rule: the fingerprint says so,
    so a folder written under another rule is refused rather than mixed."""
    nets = {}
    for name, p in (("plain", 0.0), ("hazard", 0.3)):
        scn = scenario_from_dict({
            "name": name, "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 200, "y": 0},
                                    {"id": "m", "x": 100, "y": -150}],
            "edges": [{"u": "s", "v": "g", "p": p}, {"u": "s", "v": "m"}, {"u": "m", "v": "g"}],
            "ugvs": [{"start": "s", "goal": "g"}]})
        nets[name] = scenario_to_net(scn, tmp_path / f"{name}.net.xml")
    cfg = tmp_path / "c.toml"
    cfg.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                   + "".join(f'[[environments]]\nnet = "{p}"\nlabel = "{n}"\n' for n, p in nets.items()))
    envs = fingerprint(load_config(cfg))["environments"]
    assert envs["plain"].endswith("; default hazard 1 in 4, hazard rules 2")
    assert envs["hazard"].startswith("net sha256 ") and "default hazard" not in envs["hazard"]
    # the same for gzipped networks (their pbp.p is inside the compressed bytes)
    for name in list(nets):
        gz = tmp_path / f"{name}.net.xml.gz"
        gz.write_bytes(gzip.compress(nets[name].read_bytes()))
        nets[f"{name}_gz"] = gz
    cfg.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                   + "".join(f'[[environments]]\nnet = "{p}"\nlabel = "{n}"\n' for n, p in nets.items()))
    envs = fingerprint(load_config(cfg))["environments"]
    assert envs["plain_gz"].endswith("; default hazard 1 in 4, hazard rules 2")
    assert "default hazard" not in envs["hazard_gz"]


def test_a_folder_of_co_simulation_rows_under_older_rules_is_refused(tmp_path: Path) -> None:
    """The co-simulation's rules version is recorded; a folder holding SUMO rows made under other
    rules (one that does not record it: version 1) is refused rather than mixed, one with only
    graph-simulator rows is continued."""
    from sapcosim.cosim.batch import check_settings
    from sapcosim.cosim.mission.routing import COSIM_RULES

    cfg_file = tmp_path / "c.toml"
    cfg_file.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\nmodes = ["sumo"]\n'
                        '[[environments]]\nfamily = "bridges"\n')
    cfg = load_config(cfg_file)
    settings = fingerprint(cfg)
    assert settings["cosim_rules"] == COSIM_RULES == 4
    old = {k: v for k, v in settings.items() if k != "cosim_rules"}
    out = tmp_path / "out"
    out.mkdir()
    (out / "batch.json").write_text(json.dumps({"settings": old}))
    assert check_settings(cfg, out) == settings  # no rows yet
    row = dict.fromkeys(COLUMNS, "")
    for mode, refused in (("graph", False), ("sumo", True)):
        row.update(env="bridges", mode=mode, planner="ctp", ugvs="1", uavs="0", rollouts="1000",
                   seed="0", cost="1.0")
        with (out / "results.csv").open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            w.writerow(row)
        if refused:
            with pytest.raises(ConfigError, match=r"cosim_rules \(1 -> 4"):
                check_settings(cfg, out)
        else:
            assert check_settings(cfg, out) == settings
    (out / "batch.json").write_text(json.dumps({"settings": settings}))
    assert check_settings(cfg, out) == settings  # SUMO rows of today's rules


def test_osm_environments_take_an_uncertainty_cap_and_hazard_tables(tmp_path: Path) -> None:
    osm = tmp_path / "d.osm"
    osm.write_text('<?xml version="1.0"?><osm version="0.6"></osm>')
    hz = tmp_path / "h.toml"
    hz.write_text("[water]\ndistance_m = 10\n")
    cfg = tmp_path / "c.toml"
    base = 'seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n[[environments]]\n'
    cfg.write_text(base + 'osm = "d.osm"\nmax_uncertain = 7\nhazard = "h.toml"\n')
    loaded = load_config(cfg)
    env = loaded.environments[0]
    assert (env.max_uncertain, env.hazard) == (7, str(hz.resolve()))
    assert "; max_uncertain 7; hazard sha256 " in fingerprint(loaded)["environments"][env.label]
    for bad, words in (('osm = "d.osm"\nmax_uncertain = -1\n', "max_uncertain"),
                       ('osm = "d.osm"\nhazard = "none.toml"\n', "hazard file not found"),
                       ('family = "bridges"\nmax_uncertain = 3\n', "osm environments only")):
        cfg.write_text(base + bad)
        with pytest.raises(ConfigError, match=words):
            load_config(cfg)


def test_hazard_maps_of_the_real_environments(tmp_path: Path, imported_district: Path) -> None:
    """A map per SUMO network (drawn with seed 0's hazard) and per imported OSM district (its
    import preview); generated environments get none."""
    from sapcosim.cosim.maps import hazard_maps

    net = scenario_to_net(generate("bridges", 0), tmp_path / "b.net.xml")
    cfg_path = tmp_path / "maps.toml"
    cfg_path.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                        '[[environments]]\nfamily = "random"\n'
                        f'[[environments]]\nnet = "{net}"\nlabel = "city"\n'
                        f'[[environments]]\nosm = "{OSM_FIXTURE}"\nlabel = "cutout"\n')
    cfg = load_config(cfg_path)
    out = tmp_path / "batch"
    shutil.copytree(imported_district, out / "districts" / "cutout")
    written = hazard_maps(cfg, out)
    assert written == [out / "map_city.png", out / "map_cutout.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in written)
    assert (out / "map_cutout.png").read_bytes() == (out / "districts" / "cutout"
                                                     / "preview.png").read_bytes()
    # the district's map is OSM data: the folder names its licence and source; the generated
    # network's map is not
    note = (out / "ATTRIBUTION.txt").read_text(encoding="utf-8")
    assert "© OpenStreetMap contributors" in note and "ODbL" in note
    assert f"- map_cutout.png: {Path(OSM_FIXTURE).name}" in note and "map_city" not in note


def test_no_attribution_without_openstreetmap_data(tmp_path: Path) -> None:
    """A batch whose maps are all of generated networks writes no ``ATTRIBUTION.txt``."""
    from sapcosim.cosim.maps import hazard_maps

    net = scenario_to_net(generate("bridges", 0), tmp_path / "b.net.xml")
    cfg_path = tmp_path / "maps.toml"
    cfg_path.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                        f'[[environments]]\nnet = "{net}"\nlabel = "city"\n')
    out = tmp_path / "batch"
    out.mkdir()
    assert hazard_maps(load_config(cfg_path), out) == [out / "map_city.png"]
    assert not (out / "ATTRIBUTION.txt").exists()


def test_a_real_place_of_no_recorded_source_is_listed_apart(tmp_path: Path) -> None:
    """A georeferenced network with no OpenStreetMap trace in its file (as SUMO's Bologna
    scenario, hand-edited after its import) is listed in ``ATTRIBUTION.txt`` under its own
    heading, not as OpenStreetMap data."""
    from sapcosim.cosim.maps import hazard_maps
    from sapcosim.cosim.runner import georeferenced

    net = scenario_to_net(generate("bridges", 0), tmp_path / "b.net.xml")
    assert not georeferenced(net)
    placed = tmp_path / "placed.net.xml.gz"
    text = net.read_text(encoding="utf-8").replace(
        'projParameter="!"', 'projParameter="+proj=utm +zone=32 +ellps=WGS84 +units=m"')
    placed.write_bytes(gzip.compress(text.encode("utf-8")))
    assert georeferenced(placed)
    cfg_path = tmp_path / "maps.toml"
    cfg_path.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                        f'[[environments]]\nnet = "{placed}"\nlabel = "town"\n')
    out = tmp_path / "batch"
    out.mkdir()
    hazard_maps(load_config(cfg_path), out)
    note = (out / "ATTRIBUTION.txt").read_text(encoding="utf-8")
    assert "do not record where their data come from" in note
    assert note.rstrip().endswith("- map_town.png: placed.net.xml.gz")
    assert "are derived from OpenStreetMap data:" not in note


def test_shuffle_outcomes_is_recorded_and_kept(tmp_path: Path) -> None:
    """The earlier searches' stream (``shuffle_outcomes``) goes into the tasks and into
    ``batch.json``; a folder made with it is not continued without it."""
    on = write(tmp_path, GRID.replace("seeds = 2", "seeds = 1\nshuffle_outcomes = true"), "on.toml")
    off = write(tmp_path, GRID.replace("seeds = 2", "seeds = 1"), "off.toml")
    assert load_config(on).shuffle_outcomes and not load_config(off).shuffle_outcomes
    assert fingerprint(load_config(on))["shuffle_outcomes"] is True
    assert "shuffle_outcomes" not in fingerprint(load_config(off))  # folders before it read alike
    out = tmp_path / "b"
    assert run_batch(on, out, workers=1, progress=False)[0] == 2
    with pytest.raises(ConfigError, match="shuffle_outcomes"):
        run_batch(off, out, workers=1, progress=False)


def test_a_ray_address_where_nothing_answers_is_refused_at_once(tmp_path: Path,
                                                                capsys: pytest.CaptureFixture[str],
                                                                monkeypatch) -> None:
    """Ray itself retried such an address for minutes (warnings, no end)."""
    import socket
    import time

    from sapcosim.cosim.ray_address import check_ray_address

    cfg = write(tmp_path, GRID)
    with socket.socket() as probe:  # a port nothing listens on: bound, then closed
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    t0 = time.perf_counter()
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b"), "--executor", "ray",
                 "--address", f"127.0.0.1:{port}"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"127.0.0.1:{port}: no Ray cluster answers there" in err[0], err
    assert time.perf_counter() - t0 < 30 and not (tmp_path / "b").exists()
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b"), "--executor", "ray",
                 "--address", "head-node"]) == 2
    assert "give the Ray cluster as host:port" in capsys.readouterr().err
    monkeypatch.setenv("RAY_ADDRESS", f"ray://127.0.0.1:{port}")
    with pytest.raises(ConfigError, match=r"RAY_ADDRESS ray://127\.0\.0\.1"):
        check_ray_address(None)
    with socket.socket() as server:  # something that answers passes the check
        server.bind(("127.0.0.1", 0))
        server.listen()
        check_ray_address(f"127.0.0.1:{server.getsockname()[1]}")
        check_ray_address("auto")
