"""What the commands that write files leave behind: a file that exists is never replaced without
--force, a batch folder says when its grid is whole, `cosim report` writes only into a batch's
folder, and numbers that are not finite or inputs cut short are refused before anything is written."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import pytest

from sapcosim.cosim.cli import main
from sapcosim.sap.folders import read_marker
from tests.test_faults import BRIDGES, tiny_config


def _one_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("cosim: error: "), err
    return lines[0]


@pytest.mark.parametrize("option, value", [
    ("--exploration", "nan"), ("--hold-cost", "inf"), ("--uav-widening", "inf"),
    ("--uav-widening", "nan"), ("--uav-speed-ratio", "inf"),
])
def test_numbers_that_are_not_finite_are_refused_before_anything_is_written(
        tmp_path: Path, capsys, option: str, value: str) -> None:
    out = tmp_path / "r.csv"
    assert main(["sim", "--env", "bridges", "--planner", "sap-dap", "--trials", "1",
                 "--rollouts", "5", option, value, "--out", str(out)]) == 2
    line = _one_line(capsys)
    assert option in line and value in line
    assert list(tmp_path.iterdir()) == []


def test_sim_never_replaces_a_file_without_force_and_never_its_scenario(tmp_path: Path,
                                                                        capsys) -> None:
    scn = tmp_path / "s.json"
    assert main(["generate", "random", "--seed", "1", "--out", str(scn)]) == 0
    before = scn.read_text()
    capsys.readouterr()
    assert main(["generate", "random", "--seed", "2", "--out", str(scn)]) == 2
    assert "exists" in _one_line(capsys) and scn.read_text() == before
    out = tmp_path / "r.csv"
    args = ["sim", "--scenario", str(scn), "--trials", "2", "--rollouts", "5"]
    assert main([*args, "--out", str(out)]) == 0
    config = json.loads(out.with_suffix(".config.json").read_text())
    assert config["complete"] is True and config["trials"] == 2
    rows = out.read_text()
    assert len(rows.splitlines()) == 3
    capsys.readouterr()
    assert main([*args, "--trials", "1", "--out", str(out)]) == 2
    assert "--force" in _one_line(capsys) and out.read_text() == rows
    assert main([*args, "--trials", "1", "--out", str(out), "--force"]) == 0
    assert len(out.read_text().splitlines()) == 2
    capsys.readouterr()
    # never the scenario itself, even with --force
    assert main([*args, "--out", str(scn), "--force"]) == 2
    assert "--scenario" in _one_line(capsys) and scn.read_text() == before
    assert main(["net", "--scenario", str(scn), "--out", str(scn)]) == 2
    assert "--scenario" in _one_line(capsys)
    taken = tmp_path / "city.net.xml"
    taken.write_text("mine")
    assert main(["net", "--env", "random", "--out", str(taken)]) == 2
    assert "exists" in _one_line(capsys) and taken.read_text() == "mine"


def test_a_batch_folder_says_complete_only_once_its_grid_is_whole(tmp_path: Path,
                                                                    capsys) -> None:
    cfg = tiny_config(tmp_path, seeds=2, rollouts=10)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--seeds", "1"]) == 0
    assert "1 runs of the grid still to run" in capsys.readouterr().out
    marker = read_marker(out)
    assert marker is not None and marker["state"] == "incomplete"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    marker = read_marker(out)
    assert marker is not None and marker["state"] == "complete"
    assert {"results.csv", "batch.json", "config.toml", "summary.csv", "table.md",
            "index.html"} <= set(marker["files"])
    assert set(marker["files"]) <= {p.name for p in out.iterdir()}
    (out / "README.md").write_text("notes of mine")  # (a file the batch did not write)
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    marker = read_marker(out)
    assert marker is not None and marker["state"] == "complete"
    assert "README.md" not in marker["files"]


def test_report_writes_only_into_a_batch_folder_unless_forced(tmp_path: Path, capsys) -> None:
    cfg = tiny_config(tmp_path, seeds=1, rollouts=10)
    batch = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(batch), "--workers", "1", "--no-report"]) == 0
    assert main(["report", str(batch)]) == 0
    assert (batch / "summary.csv").is_file()
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "results.csv").write_bytes((batch / "results.csv").read_bytes())
    (mine / "summary.csv").write_text("mine")
    capsys.readouterr()
    assert main(["report", str(mine)]) == 2
    assert "--force" in _one_line(capsys)
    assert sorted(p.name for p in mine.iterdir()) == ["results.csv", "summary.csv"]
    assert (mine / "summary.csv").read_text() == "mine"
    assert main(["report", str(mine), "--force"]) == 0
    assert (mine / "summary.csv").read_text() != "mine"


def test_a_batch_on_a_gzip_file_cut_short_names_it_and_makes_no_folder(tmp_path: Path,
                                                                         capsys) -> None:
    whole = gzip.compress(BRIDGES.read_bytes())
    cut = tmp_path / "cut.net.xml.gz"
    cut.write_bytes(whole[: len(whole) // 2])
    cfg = tmp_path / "c.toml"
    cfg.write_text('name = "c"\nseeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                   'rollouts = 10\nmodes = ["graph"]\n[[environments]]\n'
                   f'net = "{cut.name}"\n')
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out)]) == 2
    line = _one_line(capsys)
    assert "cut.net.xml.gz" in line and "gzip" in line
    assert not out.exists()


def test_the_rerun_command_names_the_weights_a_variable_chose(monkeypatch) -> None:
    from sapcosim.cosim.runner import MissionSpec, _rerun_command
    from sapcosim.sap.gnn.model import PAPER_WEIGHTS, WEIGHTS_ENV

    spec = MissionSpec("city.net.xml", "sap-liap")
    monkeypatch.delenv(WEIGHTS_ENV, raising=False)
    assert _rerun_command(spec).startswith("cosim run ")
    monkeypatch.setenv(WEIGHTS_ENV, str(PAPER_WEIGHTS))
    assert _rerun_command(spec).startswith(f"{WEIGHTS_ENV}={PAPER_WEIGHTS.resolve()} cosim run ")
    assert _rerun_command(MissionSpec("city.net.xml", "sap-dap")).startswith("cosim run ")


def test_a_seed_sumo_cannot_take_is_refused_up_front(tmp_path: Path, capsys) -> None:
    too_big = str(2**31)
    for args in (["run", "--env", "bridges", "--seed", too_big, "--out", str(tmp_path / "r")],
                 ["sim", "--env", "random", "--seed", too_big, "--out", str(tmp_path / "s.csv")],
                 ["generate", "random", "--seed", too_big, "--out", str(tmp_path / "g.json")]):
        assert main(args) == 2
        assert "--seed" in _one_line(capsys)
    cfg = tiny_config(tmp_path, seeds=1)
    cfg.write_text(cfg.read_text().replace("seeds = 1", f"seeds = [0, {too_big}]"))
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b")]) == 2
    assert "seeds" in _one_line(capsys)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tiny.toml"]


def test_cosim_alone_prints_its_help_as_click_lays_it_out(capsys) -> None:
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("Usage: cosim") and "\nCommands:\n" in err and "cosim: error" not in err


def test_sumo_refusing_an_option_blames_the_option_not_the_network(tmp_path: Path,
                                                                      capsys) -> None:
    out = tmp_path / "r"
    assert main(["run", "--env", "bridges", "--planner", "ctp", "--sumo-args", "--no-such-opt",
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    line = err.strip().splitlines()[-1]
    assert "Traceback" not in err and line.startswith("cosim: error: ")
    assert "SUMO cannot start on bridges.net.xml with --sumo-args" in line
    assert "no-such-opt" in line
    # SUMO names the option on one line and says why on the next: both are in the message
    assert main(["run", "--env", "bridges", "--planner", "ctp", "--sumo-args",
                 "--lateral-resolution abc", "--out", str(out)]) == 2
    line = capsys.readouterr().err.strip().splitlines()[-1]
    assert "'lateral-resolution'" in line and "'abc' is not a valid float" in line


def test_building_the_gnn_leaves_no_file_in_the_temporary_folder(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    tmp = tmp_path / "tmp"
    tmp.mkdir()
    code = ("import torch\n"
            "from sapcosim.sap.gnn.model import ValueChangeGNN\n"
            "m = ValueChangeGNN()\n"
            "x = torch.zeros(3, m.cfg.node_dim)\n"
            "e = torch.tensor([[0, 1], [1, 2]])\n"
            "print(m(x, e, torch.zeros(2, m.cfg.edge_dim)).shape[0])\n")
    env = {**os.environ, "TMPDIR": str(tmp)}
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "2"
    # (torch may make a cache folder of its own there; the generated modules are gone)
    assert [p.name for p in tmp.rglob("*.py")] == []


def test_a_folder_of_another_command_is_refused_naming_that_command(tmp_path: Path,
                                                                     capsys) -> None:
    from sapcosim.sap.folders import write_marker

    run = tmp_path / "r1"
    run.mkdir()
    (run / "summary.json").write_text("{}")
    write_marker(run, "run", "complete", ["summary.json"])
    assert main(["batch", str(tiny_config(tmp_path, seeds=1)), "--out", str(run)]) == 2
    assert "was written by `cosim run`, not `cosim batch`" in _one_line(capsys)
    assert sorted(p.name for p in run.iterdir()) == [".cosim-folder.json", "summary.json"]


def test_a_refused_rerun_leaves_a_complete_folder_as_it_was(tmp_path: Path, capsys) -> None:
    cfg = tiny_config(tmp_path, seeds=1, rollouts=10)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    marker = (out / ".cosim-folder.json").read_text()
    assert json.loads(marker)["state"] == "complete"
    assert "summary.csv" not in json.loads(marker)["files"]
    (tmp_path / "other").mkdir()
    other = tiny_config(tmp_path / "other", seeds=1, rollouts=10, ratio=2.0)
    capsys.readouterr()
    assert main(["batch", str(other), "--out", str(out), "--workers", "1"]) == 2
    assert "uav_speed_ratio" in _one_line(capsys)
    assert (out / ".cosim-folder.json").read_text() == marker
    # the reports built later are listed
    assert main(["report", str(out)]) == 0
    files = json.loads((out / ".cosim-folder.json").read_text())["files"]
    assert {"summary.csv", "table.md", "index.html"} <= set(files)


def test_report_waits_for_no_one_while_a_batch_holds_the_folder(tmp_path: Path, capsys) -> None:
    from sapcosim.sap.folders import FolderLock

    cfg = tiny_config(tmp_path, seeds=1, rollouts=10)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    with FolderLock(out, "cosim batch (this test)"):
        assert main(["report", str(out)]) == 2
        assert "in use" in _one_line(capsys)
    assert not (out / "summary.csv").exists()


def test_a_sim_cut_short_says_it_is_not_complete(tmp_path: Path, capsys, monkeypatch) -> None:
    import sapcosim.cosim.cli as cli

    calls = []
    real = cli.execute

    def second_fails(*args, **kwargs):  # (a trial that fails as a killed run would end)
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(cli, "execute", second_fails)
    out = tmp_path / "r.csv"
    assert main(["sim", "--env", "random", "--trials", "3", "--rollouts", "5",
                 "--out", str(out)]) == 130
    assert json.loads(out.with_suffix(".config.json").read_text())["complete"] is False
    assert len(out.read_text().splitlines()) == 2  # (the header and the finished trial)


def test_train_gnn_never_replaces_weights_or_their_json_without_force(tmp_path: Path,
                                                                      capsys) -> None:
    pt = tmp_path / "w.pt"
    pt.write_text("mine")
    args = ["train-gnn", "--examples", "10", "--epochs", "1", "--data-dir", str(tmp_path / "d")]
    assert main([*args, "--out", str(pt)]) == 2
    assert "exists" in _one_line(capsys)
    meta = tmp_path / "v.json"
    meta.write_text("mine")
    assert main([*args, "--out", str(tmp_path / "v.pt")]) == 2
    assert "v.json" in _one_line(capsys)
    assert main([*args, "--out", str(tmp_path / "x.json")]) == 2
    assert ".json" in _one_line(capsys)
    assert pt.read_text() == meta.read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["v.json", "w.pt"]


@pytest.mark.parametrize("args", [
    ["run", "--env", "bridges", "--ugv-speed", "inf"],
    ["run", "--env", "bridges", "--step-length", "nan"],
    ["net", "--env", "random", "--speed", "nan"],
])
def test_run_and_net_refuse_numbers_that_are_not_finite(tmp_path: Path, capsys,
                                                         args: list[str]) -> None:
    out = tmp_path / "out"
    assert main([*args, "--out", str(out)]) == 2
    assert args[-2] in _one_line(capsys)
    assert list(tmp_path.iterdir()) == []


def test_a_batch_folders_copy_of_its_config_reruns_from_there(tmp_path: Path, capsys) -> None:
    import shutil

    cfgs = tmp_path / "cfgs"
    (cfgs / "nets").mkdir(parents=True)
    shutil.copy(BRIDGES, cfgs / "nets" / "city.net.xml")
    grid = ('name = "rel"\nseeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\nrollouts = 10\n'
            'modes = ["graph"]\n[[environments]]\nnet = "city.net.xml"\n')
    cfg = cfgs / "rel.toml"
    cfg.write_text('base_dir = "nets"\n' + grid)
    out = tmp_path / "runs" / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    copy = (out / "config.toml").read_text()
    assert copy.startswith('base_dir = "../../cfgs/nets"\n') and copy.endswith(grid)
    rows = (out / "results.csv").read_text()
    capsys.readouterr()
    assert main(["batch", str(out / "config.toml"), "--out", str(out), "--no-report"]) == 0
    assert "0 runs done, 1 already there" in capsys.readouterr().out
    assert (out / "results.csv").read_text() == rows
    # without base_dir: the copy says where the config read its files from
    plain = cfgs / "nets" / "plain.toml"
    plain.write_text(grid)
    out2 = tmp_path / "b2"
    assert main(["batch", str(plain), "--out", str(out2), "--workers", "1", "--no-report"]) == 0
    assert (out2 / "config.toml").read_text().startswith('base_dir = "../cfgs/nets"  # ')
    assert main(["batch", str(out2 / "config.toml"), "--out", str(out2), "--no-report"]) == 0
    cfg.write_text('base_dir = "nowhere"\n' + grid)
    capsys.readouterr()
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b3")]) == 2
    assert "base_dir nowhere" in _one_line(capsys)


def test_a_network_named_like_a_run_file_is_copied_under_another_name(tmp_path: Path) -> None:
    """The run folder's copy of the network kept the network's name, and one named summary.json
    (or fcd.xml) was written over by that file, in a folder marked complete."""
    import json

    from sapcosim.networks.sumo_net import bundled_net

    net = tmp_path / "in" / "summary.json"
    net.parent.mkdir()
    net.write_bytes(bundled_net("bridges").read_bytes())
    out = tmp_path / "r"
    assert main(["run", "--net", str(net), "--planner", "ctp", "--uavs", "0", "--rollouts", "20",
                 "--out", str(out), "--quiet"]) == 0
    assert json.loads((out / "summary.json").read_text())["planner"] == "ctp"
    copy = out / "network-summary.json.net.xml"
    assert copy.read_bytes() == net.read_bytes()
    assert f'<net-file value="{copy.name}"' in (out / "replay.sumocfg").read_text()
