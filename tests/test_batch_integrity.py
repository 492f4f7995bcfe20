"""A batch folder's rows stay those of the settings and files it records (review of 2026-12-25)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sapcosim.cosim.batch import run_batch
from sapcosim.cosim.batch_config import ConfigError
from sapcosim.cosim.cli import main
from sapcosim.sap.folders import read_marker, write_marker

GRID = """
name = "tiny"
seeds = 1
planners = ["ctp"]
teams = [[1, 0]]
rollouts = 20
modes = ["graph"]

[[environments]]
{env}
"""


def _config(tmp_path: Path, env: str = 'family = "bridges"') -> Path:
    cfg = tmp_path / "grid.toml"
    cfg.write_text(GRID.format(env=env))
    return cfg


def test_a_batch_folder_without_its_batch_json_is_refused(tmp_path: Path) -> None:
    """Its batch.json records the settings of its rows: a rerun without it accepted any."""
    from sapcosim.sap.folders import MARKER

    cfg, out = _config(tmp_path), tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    (out / "batch.json").unlink()
    with pytest.raises(ConfigError, match=r"batch\.json is missing"):
        run_batch(cfg, out, workers=1, progress=False)
    # also where the batch never completed (its marker lists no files then)
    write_marker(out, "batch", "incomplete", [])
    with pytest.raises(ConfigError, match=r"batch\.json is missing"):
        run_batch(cfg, out, workers=1, progress=False)
    # a folder of before batch.json (and before markers) goes on as it always did, under the
    # settings of then (a run wrote its marker first, and the refusal above stayed for good)
    (out / MARKER).unlink()
    legacy = tmp_path / "legacy.toml"
    legacy.write_text('team_planning = "joint"\nsettle = false\nhold_cost = false\n'
                      + cfg.read_text())
    assert run_batch(legacy, out, workers=1, progress=False) == (0, 1)
    assert run_batch(legacy, out, workers=1, progress=False) == (0, 1)


def test_a_broken_environment_file_is_refused_before_any_folder(tmp_path: Path) -> None:
    """Each run read it and recorded a fault, and the folder then refused the mended file."""
    scn = tmp_path / "city.json"
    scn.write_text('{"nodes": [')
    cfg, out = _config(tmp_path, f'scenario = "{scn.name}"'), tmp_path / "b"
    with pytest.raises(ConfigError, match="environment city"):
        run_batch(cfg, out, workers=1, progress=False)
    assert not out.exists()
    net = tmp_path / "city.net.xml"
    net.write_text("<net>")
    with pytest.raises(ConfigError, match="environment city"):
        run_batch(_config(tmp_path, f'net = "{net.name}"'), out, workers=1, progress=False)
    assert not out.exists()
    # one that reads as XML but not as a network of its runs (a junction's malformed sap.starts)
    import xml.etree.ElementTree as ET

    from sapcosim.networks.sumo_net import bundled_net

    tree = ET.parse(bundled_net("bridges"))
    junction = next(j for j in tree.getroot().iter("junction") if j.get("type") != "internal")
    ET.SubElement(junction, "param", key="sap.starts", value="zz")
    tree.write(net)
    with pytest.raises(ConfigError, match=r"sap\.starts='zz'"):
        run_batch(_config(tmp_path, f'net = "{net.name}"'), out, workers=1, progress=False)
    assert not out.exists()
    # ... unless it does not run: --only-envs leaves it out
    cfg = tmp_path / "two.toml"
    cfg.write_text(GRID.format(env=f'scenario = "{scn.name}"\n\n[[environments]]\n'
                                   f'family = "bridges"'))
    assert main(["batch", str(cfg), "--out", str(out), "--only-envs", "bridges",
                 "--no-report"]) == 0


def test_a_mended_environment_file_replaces_its_fault_rows(tmp_path: Path, data_dir: Path) -> None:
    """An environment whose every row is a fault holds no results: its file may change."""
    scn = tmp_path / "city.json"
    scn.write_text((data_dir / "small-11.json").read_text())
    cfg, out = _config(tmp_path, f'scenario = "{scn.name}"'), tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    text = (out / "results.csv").read_text().splitlines()
    head = text[0].split(",")
    cells = text[1].split(",")
    cells[head.index("error")] = "RuntimeError: a fault"  # (as a run that raised records it)
    (out / "results.csv").write_text("\n".join([text[0], ",".join(cells)]) + "\n")
    scn.write_text((data_dir / "small-14.json").read_text())
    assert run_batch(cfg, out, workers=1, progress=False) == (1, 0)
    # once it has a result, another file is refused
    scn.write_text((data_dir / "small-11.json").read_text())
    with pytest.raises(ConfigError, match="content changed"):
        run_batch(cfg, out, workers=1, progress=False)


def test_a_results_file_of_other_columns_is_refused_leaving_the_folder_as_it_was(
        tmp_path: Path) -> None:
    cfg, out = _config(tmp_path), tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    lines = (out / "results.csv").read_text().splitlines()
    (out / "results.csv").write_text(lines[0] + ",extra\n" + lines[1] + ",1\n")
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    with pytest.raises(ConfigError, match="columns are not those of this version"):
        run_batch(cfg, out, workers=1, progress=False)
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before


def test_cosim_batch_marks_its_folder_complete_only_with_its_reports(tmp_path: Path,
                                                                   monkeypatch) -> None:
    """The marker said complete, listing the old reports, while the new ones were being built
    (a kill then left stale reports in a folder that looked complete)."""
    import sapcosim.cosim.report as report_module

    cfg, out = _config(tmp_path), tmp_path / "b"
    seen: list[str] = []

    def report(folder: Path):  # (the report phase: what does the marker say meanwhile?)
        seen.append((read_marker(folder) or {}).get("state", ""))
        return real(folder)

    real = report_module.build_report
    monkeypatch.setattr(report_module, "build_report", report)  # (cosim batch imports it late)
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert seen == ["incomplete"]
    marker = read_marker(out) or {}
    assert marker["state"] == "complete" and "summary.csv" in marker["files"]
    assert json.loads((out / "batch.json").read_text())["settings"]


def test_a_run_refuses_an_environment_file_changed_while_the_batch_ran(tmp_path: Path,
                                                                      data_dir: Path) -> None:
    """Workers read the file by its path: one replaced mid-batch gave rows of the new file
    under the first one's digest, and a rerun with the first file back accepted them all."""
    from sapcosim.cosim.batch import run_one
    from sapcosim.cosim.batch_config import expand, load_config
    from sapcosim.networks.sumo_tools import sha256_file

    scn = tmp_path / "city.json"
    scn.write_text((data_dir / "small-11.json").read_text())
    cfg = load_config(_config(tmp_path, f'scenario = "{scn.name}"'))
    (task,) = expand(cfg, tmp_path / "b")
    task |= {"env_sha256": sha256_file(scn)}
    assert not run_one(task)["error"]
    scn.write_text((data_dir / "small-14.json").read_text())  # (replaced while the batch ran)
    assert "changed while the batch ran" in run_one(task)["error"]


def test_a_repeated_run_and_a_cost_that_is_not_finite_are_damaged_lines(tmp_path: Path) -> None:
    """A report counted a line repeated by hand twice (n = 2 for one seed), and an inf cost as a
    row (a mean of inf)."""
    from sapcosim.cosim.results import parse_results

    cfg, out = _config(tmp_path), tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    lines = (out / "results.csv").read_text().splitlines()
    head = lines[0].split(",")
    other = lines[1].split(",")
    other[head.index("seed")] = "7"
    other[head.index("cost")] = "inf"
    (out / "results.csv").write_text("\n".join([*lines, lines[1], ",".join(other)]) + "\n")
    res = parse_results(out / "results.csv")
    assert len(res.rows) == 1
    assert [why for _, _, why in res.bad] == ["the run of line 2 again",
                                              "cost is not a finite number"]


def test_a_grid_of_several_rollouts_gets_plots_of_each(tmp_path: Path) -> None:
    """The plots showed the first rollouts value's cells only, unlabelled."""
    from sapcosim.cosim.report import build_report

    cfg = tmp_path / "grid.toml"
    cfg.write_text(GRID.format(env='family = "bridges"').replace("rollouts = 20",
                                                                 "rollouts = [10, 20]"))
    out = tmp_path / "b"
    run_batch(cfg, out, workers=1, progress=False)
    build_report(out)
    for kind in ("reduction", "distance", "decision_time"):
        assert sorted(p.name for p in out.glob(f"{kind}_*.png")) == [
            f"{kind}_graph_r10.png", f"{kind}_graph_r20.png"]


def test_a_report_removes_its_own_reports_that_it_has_nothing_for(tmp_path: Path) -> None:
    """Without the bound's rows, shares.md of the build before stayed, and index.html linked it;
    a file of the user's of a report's name stays."""
    cfg = tmp_path / "grid.toml"
    cfg.write_text(GRID.format(env='family = "bridges"').replace(
        '["ctp"]', '["ctp", "sap-dap", "clairvoyant"]').replace("[[1, 0]]", "[[1, 1]]"))
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    assert (out / "shares.md").exists()
    (out / "distance_mine.png").write_bytes(b"the user's")
    lines = (out / "results.csv").read_text().splitlines()
    (out / "results.csv").write_text("\n".join(
        ln for ln in lines if ",clairvoyant," not in ln) + "\n")
    for _ in range(2):  # (the first build's marker lists distance_mine.png: the second kept it)
        assert main(["report", str(out)]) == 0
        assert not (out / "shares.md").exists() and (out / "distance_mine.png").exists()
    assert "shares.md" not in (out / "index.html").read_text()
    # a file of a report's name that the folder held when a batch took it over with --force
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "reduction_sumo.png").write_bytes(b"the user's")
    assert main(["batch", str(cfg), "--out", str(mine), "--workers", "1", "--force"]) == 0
    assert main(["report", str(mine)]) == 0
    assert (mine / "reduction_sumo.png").read_bytes() == b"the user's"


def test_a_run_of_some_environments_or_planners_keeps_the_folder_config(tmp_path: Path) -> None:
    """--only-envs imported the excluded OSM districts too, and a run of some planners under
    other settings rewrote DIR/config.toml into one the folder then refused."""
    from tests.conftest import OSM_FIXTURE

    cfg = tmp_path / "grid.toml"
    cfg.write_text(GRID.format(env=f'family = "bridges"\n\n[[environments]]\nosm = '
                                   f'"{OSM_FIXTURE}"\nlabel = "town"').replace(
        '["ctp"]', '["ctp", "sap-dap"]').replace("[[1, 0]]", "[[1, 1]]"))
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--only-envs", "bridges",
                 "--no-report"]) == 0
    assert not (out / "districts").exists()
    first = (out / "config.toml").read_text()
    other = tmp_path / "other.toml"  # (SAP-DAP's rows were widened at 0.25)
    other.write_text("uav_widening = 0.5\n" + cfg.read_text())
    assert main(["batch", str(other), "--out", str(out), "--only-envs", "bridges",
                 "--only-planners", "ctp", "--no-report"]) == 0
    assert (out / "config.toml").read_text() == first
    # a config that agrees with the folder's rows is its copy, a partial run or not
    grown = tmp_path / "grown.toml"
    grown.write_text(cfg.read_text().replace('["ctp", "sap-dap"]', '["ctp", "sap-dap", "sap"]'))
    assert main(["batch", str(grown), "--out", str(out), "--only-envs", "bridges",
                 "--only-planners", "sap", "--no-report"]) == 0
    assert '"sap"]' in (out / "config.toml").read_text()


def test_a_resume_records_no_weights_for_sap_liap_rows_made_with_unrecorded_ones() -> None:
    """A folder from before the weights were recorded, resumed with nothing to run, recorded
    today's weights for its SAP-LIAP rows (the documented rerun with their weights was then
    refused)."""
    from sapcosim.cosim.batch import merged_settings

    old = {"environments": {}, "top_k": 1}
    new = {"environments": {}, "top_k": 1, "liap_weights_sha256": "today"}
    assert "liap_weights_sha256" not in merged_settings(old, new, ["ctp", "sap-liap"],
                                                        {"ctp", "sap-liap"})
    # its first SAP-LIAP rows come with today's weights
    assert merged_settings(old, new, ["ctp", "sap-liap"], {"ctp"})["liap_weights_sha256"] == \
        "today"
    assert merged_settings({**old, "liap_weights_sha256": "then"}, new, ["ctp"],
                           {"sap-liap"})["liap_weights_sha256"] == "then"
