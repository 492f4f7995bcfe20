"""cosim run as a SUMO tool: configuration files, SUMO options, route files, -h, --gui."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sapcosim.cosim.cli import main
from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.mission.scene import sumo_command
from sapcosim.networks.sumo_net import bundled_net
from sapcosim.sap.errors import InputError


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_save_configuration_then_run_from_it(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    cfg = tmp_path / "run.toml"
    rc, _, _ = run(capsys, "run", "--planner", "ctp", "--uavs", "0", "--rollouts", "40",
                   "--save-configuration", str(cfg))
    assert rc == 0 and 'planner = "ctp"' in cfg.read_text() and "rollouts = 40" in cfg.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.toml"]  # nothing run
    # the same file again is never replaced
    rc, _, err = run(capsys, "run", "--save-configuration", str(cfg))
    assert rc == 2 and "exists" in err
    # -c reads it; the command line overrides it
    out = tmp_path / "r"
    rc, _, _ = run(capsys, "run", "-c", str(cfg), "--seed", "1", "--out", str(out), "--quiet")
    assert rc == 0
    rec = json.loads((out / "config.json").read_text())
    assert (rec["planner"], rec["rollouts"], rec["uavs"], rec["seed"]) == ("ctp", 40, 0, 1)


def test_a_sumo_style_xml_configuration(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "run.xml"
    rc, _, _ = run(capsys, "run", "--planner", "ctp", "--uavs", "0", "--rollouts", "30",
                   "--ugv-speed", "8", "--save-configuration", str(cfg))
    assert rc == 0 and '<ugv-speed value="8.0" />' in cfg.read_text()
    out = tmp_path / "r"
    rc, _, _ = run(capsys, "run", "-c", str(cfg), "--out", str(out), "--quiet")
    assert rc == 0
    rec = json.loads((out / "config.json").read_text())
    assert rec["cosim"]["speeds"]["ugv_mps"] == 8.0 and rec["rollouts"] == 30


@pytest.mark.parametrize("text, name, message", [
    ('planer = "ctp"\n', "bad.toml", "unknown option 'planer' (did you mean 'planner'?)"),
    ("rollouts = [\n", "bad.toml", "not TOML"),
    ('rollouts = "many"\n', "bad.toml", "rollouts"),
    # click would take 1.5 as seed 1 and true as 1.0 m/s without a word
    ("seed = 1.5\n", "bad.toml", "option 'seed' must be an integer, not 1.5"),
    ("ugv-speed = true\n", "bad.toml", "option 'ugv-speed' must be a number, not True"),
    ('sumo-args = ["--no-warnings", "false"]\n', "bad.toml", "option 'sumo-args' must be text"),
    ("settle = 1\n", "bad.toml", "option 'settle' must be true or false"),
    ("<configuration><seeds value='1'/></configuration>", "bad.xml", "unknown option 'seeds'"),
])
def test_bad_configuration_files(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str,
                                 name: str, message: str) -> None:
    cfg = tmp_path / name
    cfg.write_text(text)
    rc, _, err = run(capsys, "run", "-c", str(cfg), "--out", str(tmp_path / "r"))
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r").exists()


def test_sumo_args_replace_the_defaults_they_name_and_add_files() -> None:
    net = bundled_net("bridges")
    cfg = CosimConfig(sumo_args=("--no-warnings", "false", "-a", "my.add.xml",
                                 "--lateral-resolution=0.8"), route_files=("city.rou.xml",))
    cmd = sumo_command(net, cfg, 3, None, "types.add.xml")
    assert cmd.count("--no-warnings") == 1 and cmd[cmd.index("--no-warnings") + 1] == "false"
    assert cmd[cmd.index("--additional-files") + 1] == "types.add.xml,my.add.xml"
    assert cmd[cmd.index("--route-files") + 1] == "city.rou.xml"
    assert cmd[-2:] == ["--lateral-resolution", "0.8"]
    assert cmd[cmd.index("--seed") + 1] == "3"
    for owned in (("--seed", "4"), ("-n", "x.net.xml"), ("--time-to-teleport", "300"),
                  ("--begin", "100"), ("-b", "5"), ("--output-prefix", "X_")):
        # (--begin shifted every event's time; --output-prefix renamed fcd.xml out of the folder)
        with pytest.raises(InputError, match="set by the co-simulation"):
            sumo_command(net, CosimConfig(sumo_args=owned), 0, None, "t.add.xml")
    for stops in (("--version",), ("--help",), ("--save-configuration", "x.sumocfg")):
        # (SUMO printed or wrote and stopped: a traceback, and x.sumocfg in the current folder)
        with pytest.raises(InputError, match="makes SUMO stop before the mission"):
            sumo_command(net, CosimConfig(sumo_args=stops), 0, None, "t.add.xml")
    # (these print and run on: they stay the user's)
    assert "--print-options" in sumo_command(net, CosimConfig(sumo_args=("--print-options",)),
                                             0, None, "t.add.xml")
    with pytest.raises(InputError, match="not a SUMO option"):
        sumo_command(net, CosimConfig(sumo_args=("true",)), 0, None, "t.add.xml")
    gui = sumo_command(net, CosimConfig(gui=True), 0, None, "t.add.xml")
    assert Path(gui[0]).name.startswith("sumo-gui")


def test_a_route_file_of_ones_own_background_traffic(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    routes = tmp_path / "city.rou.xml"
    routes.write_text('<routes><vehicle id="bus0" depart="0"><route edges="-e0 e1"/></vehicle>'
                      '</routes>')
    out = tmp_path / "r"
    rc, _, err = run(capsys, "run", "--planner", "ctp", "--uavs", "0", "--rollouts", "30",
                     "--routes", str(routes), "--sumo-args", "--no-warnings false",
                     "--out", str(out), "--quiet", "--verbose")
    assert rc == 2 and "at most one of --quiet and --verbose" in err
    rc, _, err = run(capsys, "run", "--planner", "ctp", "--uavs", "0", "--rollouts", "30",
                     "--routes", str(routes), "--sumo-args", "--no-warnings false",
                     "--out", str(out), "--verbose")
    assert rc == 0, err
    sumo_line = next(ln for ln in err.splitlines() if ln.startswith("cosim: SUMO: "))
    assert f"--route-files {routes.resolve()}" in sumo_line and "--no-warnings false" in sumo_line
    assert "cosim: decision 1 at 0.00 s" in err
    rec = json.loads((out / "config.json").read_text())
    assert rec["cosim"]["route_files"] == [str(routes.resolve())]
    assert "--routes" in rec["rerun"] and "--sumo-args" in rec["rerun"]
    fcd = (out / "fcd.xml").read_text()
    assert "ugv0" in fcd
    rc, _, err = run(capsys, "run", "--routes", str(tmp_path / "none.rou.xml"),
                     "--out", str(tmp_path / "r2"))
    assert rc == 2 and "no route file" in err


def test_gui_needs_a_display(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    rc, _, err = run(capsys, "run", "--gui", "--out", str(tmp_path / "r"))
    assert rc == 2 and "--gui needs a display" in err


def test_dash_h_is_help(capsys: pytest.CaptureFixture[str]) -> None:
    for argv in (["-h"], ["run", "-h"], ["batch", "-h"]):
        rc, out, _ = run(capsys, *argv)
        assert rc == 0 and "Usage: cosim" in out


def test_background_trips_are_randomtrips_draws_seeded() -> None:
    from sapcosim.cosim.mission.scene import random_trips

    net = bundled_net("bridges")
    a = random_trips(net, 12, 5, 60.0)
    assert a == random_trips(net, 12, 5, 60.0) != random_trips(net, 12, 6, 60.0)
    assert len(a) == 12 and all(0.0 <= dep <= 60.0 and src != dst for src, dst, dep in a)


def test_a_relative_path_in_a_configuration_is_relative_to_the_file(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    folder = tmp_path / "study"
    folder.mkdir()
    (folder / "city.net.xml").write_bytes(bundled_net("bridges").read_bytes())
    (folder / "run.toml").write_text('net = "city.net.xml"\nplanner = "ctp"\nuavs = 0\n'
                                     'rollouts = 20\n')
    monkeypatch.chdir(tmp_path)  # (not the file's folder)
    rc, _, err = run(capsys, "run", "-c", str(folder / "run.toml"), "--out", "r", "--quiet")
    assert rc == 0, err
    rec = json.loads((tmp_path / "r" / "config.json").read_text())
    assert rec["net"] == str((folder / "city.net.xml").resolve())
    # --save-configuration writes the paths given from here relative to the file, as -c reads
    # them (it wrote them as typed: -c then looked for study/study/city.net.xml)
    rc, _, err = run(capsys, "run", "--net", "study/city.net.xml", "--planner", "ctp", "--uavs",
                     "0", "--rollouts", "20", "--save-configuration", "study/saved.toml")
    assert rc == 0 and 'net = "city.net.xml"' in (folder / "saved.toml").read_text()
    rc, _, err = run(capsys, "run", "-c", "study/saved.toml", "--out", "r2", "--quiet")
    assert rc == 0, err
    assert json.loads((tmp_path / "r2" / "config.json").read_text())["net"] == rec["net"]


def test_gui_options_of_ones_own_replace_the_defaults() -> None:
    net = bundled_net("bridges")
    cmd = sumo_command(net, CosimConfig(gui=True, sumo_args=("--start", "false")), 0, None,
                       "t.add.xml")
    assert cmd.count("--start") == 1 and cmd[cmd.index("--start") + 1] == "false"
    assert cmd.count("--quit-on-end") == 1
    with pytest.raises(InputError, match="set by the co-simulation"):
        sumo_command(net, CosimConfig(sumo_args=("--collision.action", "remove")), 0, None,
                     "t.add.xml")


def test_a_saved_configuration_never_carries_force(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "run.toml"
    rc, _, _ = run(capsys, "run", "--planner", "ctp", "--force", "--save-configuration", str(cfg))
    assert rc == 0 and 'planner = "ctp"' in cfg.read_text()
    assert "force" not in cfg.read_text()
    old = tmp_path / "old.toml"  # (saved before: it still reads)
    old.write_text('planner = "ctp"\nforce = false\n')
    rc, _, _ = run(capsys, "run", "-c", str(old), "--save-configuration", str(tmp_path / "n.toml"))
    assert rc == 0
