"""cosim import-osm never destroys what it did not write, and leaves no half import or child behind.

Real processes on the small fixture (© OpenStreetMap contributors, ODbL): a foreign or current folder
is refused, ``--force`` replaces only the import's files, SIGTERM / SIGKILL during netconvert leave
no netconvert child and no folder that looks complete, and the next import cleans up.  Also: malformed
networks, hazard values and ids fail with one line naming the problem.
"""

from __future__ import annotations

import contextlib
import copy
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import bundled_net, read_net
from sapcosim.networks.sumo_tools import NetworkError, netconvert_message, sumo_binary
from sapcosim.osm_import.hazard import load_hazard, select_uncertain
from sapcosim.osm_import.importer import import_osm
from sapcosim.sap.errors import InputError
from sapcosim.sap.folders import MARKER, PARTIAL_PREFIX, is_complete
from sapcosim.sap.scenario import scenario_from_dict

ROOT = Path(__file__).resolve().parent.parent
FIXTURE = ROOT / "tests" / "data" / "osm" / "bad_hersfeld_bridge.osm.gz"
LINUX = sys.platform.startswith("linux")
OWN_FILES = {"district.net.xml", "netconvert.netccfg", "netconvert.log", "hazard.csv", "hazard.toml",
             "preview.png", "import.json", "ATTRIBUTION.txt", "water.json"}


def _cosim_cmd(args: tuple[str, ...]) -> tuple[list[str], dict[str, str]]:
    cmd = [sys.executable, "-m", "sapcosim.cosim.cli", *args]
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    return cmd, env


def _cosim(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """``cosim`` run to its end (output captured as text)."""
    cmd, env = _cosim_cmd(args)
    return subprocess.run(cmd, cwd=cwd or ROOT, env=env, capture_output=True, text=True, timeout=120)


def _cosim_background(*args: str, cwd: Path | None = None) -> subprocess.Popen[str]:
    """``cosim`` started in the background (stdout and stderr piped, as text)."""
    cmd, env = _cosim_cmd(args)
    return subprocess.Popen(cmd, cwd=cwd or ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _error_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cosim: error: "), stderr
    return lines[0]


@pytest.fixture
def earlier(imported_district: Path) -> Path:
    return imported_district


# --------------------------------------------------------------------------------------------
# folders


def test_foreign_folder_is_refused_and_kept(tmp_path: Path) -> None:
    out = tmp_path / "d"
    out.mkdir()
    (out / "keep").write_text("x\n")
    proc = _cosim("import-osm", str(FIXTURE), "--out", str(out))
    assert proc.returncode == 2
    line = _error_line(proc.stderr)
    assert str(out) in line and "--force" in line
    assert _tree(out) == {"keep": b"x\n"} and sorted(p.name for p in out.iterdir()) == ["keep"]


def test_out_dot_refused_in_a_folder_with_files(tmp_path: Path) -> None:
    cwd = tmp_path / "work"
    (cwd / "sub").mkdir(parents=True)
    (cwd / "a.txt").write_text("a")
    (cwd / "sub" / "b.txt").write_text("b")
    before = _tree(cwd)
    proc = _cosim("import-osm", str(FIXTURE), "--out", ".", cwd=cwd)
    assert proc.returncode == 2
    assert "--out ." in _error_line(proc.stderr)
    assert _tree(cwd) == before and sorted(p.name for p in cwd.iterdir()) == ["a.txt", "sub"]


def test_bad_input_touches_no_folder(tmp_path: Path) -> None:
    out = tmp_path / "new"
    with pytest.raises(InputError, match="not found"):
        import_osm(tmp_path / "missing.osm", out)
    assert not out.exists()


def test_rerun_into_its_own_output_replaces_it(earlier: Path, tmp_path: Path) -> None:
    out = tmp_path / "district"
    shutil.copytree(earlier, out)
    (out / "district.net.xml").write_text("<net/> an old one\n")
    (out / "import.json").write_text("{}\n")
    (out / "notes.txt").write_text("mine")
    proc = _cosim("import-osm", str(FIXTURE), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "an old one" not in (out / "district.net.xml").read_text()
    assert json.loads((out / "import.json").read_text())["roads"] > 0
    assert (out / "notes.txt").read_text() == "mine"  # not the import's file: kept
    assert is_complete(out, "import-osm")
    assert not list(out.glob(f"{PARTIAL_PREFIX}*"))
    read_net(out / "district.net.xml")


def test_force_into_a_foreign_folder_replaces_only_its_files(tmp_path: Path) -> None:
    out = tmp_path / "d"
    out.mkdir()
    (out / "keep").write_text("x\n")
    (out / "hazard.csv").write_text("someone else's\n")
    proc = _cosim("import-osm", str(FIXTURE), "--out", str(out), "--force")
    assert proc.returncode == 0, proc.stderr
    assert (out / "keep").read_text() == "x\n"
    assert (out / "hazard.csv").read_text().startswith("edge,name,reason,p,uncertain")
    names = {p.name for p in out.iterdir()}
    assert OWN_FILES | {"keep"} <= names
    assert is_complete(out, "import-osm")


def test_an_import_of_an_earlier_version_is_recognised(earlier: Path, tmp_path: Path) -> None:
    out = tmp_path / "district"
    shutil.copytree(earlier, out)
    (out / MARKER).unlink()  # earlier versions wrote no marker
    (out / ".cosim-lock").unlink(missing_ok=True)
    meta = import_osm(FIXTURE, out)
    assert meta["roads"] > 0 and is_complete(out, "import-osm")


# --------------------------------------------------------------------------------------------
# signals


def _proc_children(pid: int) -> list[tuple[int, str]]:
    """(pid, cmdline) of the live children of ``pid``."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
            fields = stat[stat.rindex(")") + 2:].split()
            if int(fields[1]) != pid or fields[0] == "Z":
                continue
            cmd = Path(f"/proc/{entry}/cmdline").read_bytes().replace(b"\0", b" ").decode()
        except (OSError, ValueError):
            continue
        out.append((int(entry), cmd))
    return out


@pytest.fixture(autouse=True)
def reaper():
    """Whatever a failing test leaves stopped is killed (by pid) at its end."""
    caught: list[int] = []
    yield caught
    for pid in caught:
        if _alive(pid):
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat[stat.rindex(")") + 2] != "Z"


def _start_in_netconvert(out: Path) -> tuple[subprocess.Popen[str], int]:
    """A ``cosim import-osm`` subprocess caught while its netconvert converts (a few tries).

    netconvert is then stopped (SIGSTOP): it can neither finish nor die of a broken pipe on its own,
    so it ends only if it is killed as the tests require.
    """
    for _ in range(4):
        proc = _cosim_background("import-osm", str(FIXTURE), "--out", str(out))
        deadline = time.monotonic() + 60
        while proc.poll() is None and time.monotonic() < deadline:
            conv = [p for p, cmd in _proc_children(proc.pid) if "netconvert" in cmd and " -c " in cmd]
            if conv:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(conv[0], signal.SIGSTOP)
                return proc, conv[0]
            time.sleep(0.001)
        proc.kill()
        proc.communicate()
        shutil.rmtree(out, ignore_errors=True)  # it finished first: try again
    pytest.skip("could not catch netconvert running")


@pytest.mark.skipif(not LINUX, reason="/proc and PR_SET_PDEATHSIG are Linux")
def test_sigterm_during_netconvert(tmp_path: Path, reaper: list[int]) -> None:
    out = tmp_path / "district"
    proc, child = _start_in_netconvert(out)
    reaper.append(child)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert err.strip().splitlines()[-1].startswith("cosim: terminated")
    assert not _alive(child)
    assert not (out / "import.json").exists() and not is_complete(out, "import-osm")
    assert not out.exists() or not list(out.glob(f"{PARTIAL_PREFIX}*"))  # cleaned up at once


@pytest.mark.skipif(not LINUX, reason="/proc and PR_SET_PDEATHSIG are Linux")
def test_sigterm_keeps_an_earlier_import(earlier: Path, tmp_path: Path, reaper: list[int]) -> None:
    out = tmp_path / "district"
    shutil.copytree(earlier, out)
    before = _tree(out)
    proc, child = _start_in_netconvert(out)
    reaper.append(child)
    proc.send_signal(signal.SIGTERM)
    proc.communicate(timeout=60)
    assert proc.returncode == 143
    assert not _alive(child)
    after = _tree(out)
    assert {k: v for k, v in after.items() if k != ".cosim-lock"} == \
        {k: v for k, v in before.items() if k != ".cosim-lock"}
    assert is_complete(out, "import-osm")


@pytest.mark.skipif(not LINUX, reason="/proc and PR_SET_PDEATHSIG are Linux")
def test_sigkill_leaves_no_netconvert_and_next_import_cleans_up(tmp_path: Path, reaper: list[int]) -> None:
    out = tmp_path / "district"
    proc, child = _start_in_netconvert(out)
    reaper.append(child)
    proc.kill()
    proc.communicate(timeout=60)
    deadline = time.monotonic() + 10
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.01)
    assert not _alive(child), "netconvert outlived the killed import"
    assert list(out.glob(f"{PARTIAL_PREFIX}*")), "expected the killed run's staging folder"
    assert not (out / "import.json").exists() and not is_complete(out, "import-osm")
    done = _cosim("import-osm", str(FIXTURE), "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert is_complete(out, "import-osm") and (out / "import.json").exists()
    assert not list(out.glob(f"{PARTIAL_PREFIX}*"))


# --------------------------------------------------------------------------------------------
# malformed networks


def _mutated(tmp_path: Path, change) -> Path:
    root = ET.parse(bundled_net("bridges")).getroot()
    change(root)
    path = tmp_path / "bad.net.xml"
    ET.ElementTree(root).write(path, encoding="utf-8")
    return path


def _drop_junction(root: ET.Element) -> None:
    root.remove(next(j for j in root.iter("junction") if j.get("id") == "v1"))


def _first(tag: str, pred=lambda e: True):
    def get(root: ET.Element) -> ET.Element:
        return next(e for e in root.iter(tag) if pred(e))
    return get


_edge = _first("edge", lambda e: e.get("function") is None)
_lane = _first("lane")
_junction = _first("junction", lambda e: not e.get("id", "").startswith(":"))
_conn = _first("connection")


def test_missing_junction_is_one_line_naming_edge_and_junction(tmp_path: Path) -> None:
    with pytest.raises(NetworkError) as exc:
        read_net(_mutated(tmp_path, _drop_junction))
    msg = str(exc.value)
    assert "\n" not in msg and "'v1'" in msg and "edge '" in msg and "not in the network" in msg


@pytest.mark.parametrize("change, words", [
    (lambda r: _edge(r).attrib.pop("from"), "no 'from'"),
    (lambda r: _edge(r).attrib.pop("id"), "no 'id'"),
    (lambda r: _lane(r).attrib.pop("length"), "no 'length'"),
    (lambda r: _lane(r).set("length", "abc"), "not a number"),
    (lambda r: _lane(r).set("length", "nan"), "not a finite number"),
    (lambda r: _lane(r).set("length", "-5"), "must not be negative"),
    (lambda r: _lane(r).set("length", "0"), "length=0 must be positive"),  # (SUMO then refused
    # the stop at its midpoint mid-mission: exit 1, a folder marked complete)
    (lambda r: ET.SubElement(_junction(r), "param", key="sap.starts", value="zz"),
     "sap.starts='zz' is not a list"),  # (it was ignored: another team, drawn, without a word)
    (lambda r: _lane(r).set("speed", "inf"), "not a finite number"),
    (lambda r: _lane(r).set("shape", ""), "shape"),
    (lambda r: _lane(r).set("shape", "1,x 3,4"), "shape point '1,x'"),
    (lambda r: _junction(r).attrib.pop("x"), "no 'x'"),
    (lambda r: _junction(r).set("y", "north"), "y='north'"),
    (lambda r: [_edge(r).remove(ln) for ln in list(_edge(r).findall("lane"))], "has no lanes"),
    (lambda r: r.insert(3, copy.deepcopy(_edge(r))), "duplicate edge"),
    (lambda r: r.append(copy.deepcopy(_junction(r))), "duplicate junction"),
    (lambda r: _conn(r).set("to", "nope"), "edge 'nope' is not in the network"),
    (lambda r: _conn(r).set("fromLane", "7"), "has no lane 7"),
    (lambda r: _conn(r).set("toLane", "x"), "is not an integer"),
    (lambda r: _edge(r).set("function", "weird"), "unknown function"),
    (lambda r: _edge(r).set("priority", "high"), "not an integer"),
    (lambda r: _first("param")(r).attrib.pop("value"), "no 'value'"),
    (lambda r: _first("location")(r).attrib.pop("netOffset"), "netOffset"),
])
def test_malformed_nets_are_one_line_network_errors(tmp_path: Path, change, words: str) -> None:
    with pytest.raises(NetworkError) as exc:
        read_net(_mutated(tmp_path, change))
    assert words in str(exc.value) and "\n" not in str(exc.value)


def test_truncated_net_is_a_network_error(tmp_path: Path) -> None:
    path = tmp_path / "cut.net.xml"
    text = bundled_net("bridges").read_text()
    path.write_text(text[: len(text) // 2])
    with pytest.raises(NetworkError, match="not valid XML"):
        read_net(path)


def test_the_bundled_nets_still_read() -> None:
    for env in ("bridges", "islands", "random"):
        assert read_net(bundled_net(env)).roads


# --------------------------------------------------------------------------------------------
# ids netconvert rejects


@pytest.mark.parametrize("nid", ["a b", "x;y", "q&r", ":internal", ""])
def test_scenario_node_id_netconvert_rejects_is_named(tmp_path: Path, nid: str) -> None:
    scn = scenario_from_dict({"nodes": [{"id": nid, "x": 0, "y": 0}, {"id": "b", "x": 50, "y": 0}],
                              "edges": [{"u": nid, "v": "b"}], "ugvs": [{"start": nid, "goal": "b"}]})
    with pytest.raises(NetworkError) as exc:
        scenario_to_net(scn, tmp_path / "x.net.xml")
    assert (repr(nid) in str(exc.value) if nid else "empty" in str(exc.value))
    assert not (tmp_path / "x.net.xml").exists()


def test_netconvert_message_names_the_bad_id(tmp_path: Path) -> None:
    (tmp_path / "n.nod.xml").write_text('<nodes><node id="a b" x="0" y="0"/>'
                                        '<node id="b" x="9" y="0"/></nodes>')
    (tmp_path / "e.edg.xml").write_text('<edges><edge id="e0" from="a b" to="b"/></edges>')
    proc = subprocess.run([sumo_binary("netconvert"), "--node-files", "n.nod.xml", "--edge-files",
                           "e.edg.xml", "-o", "o.net.xml"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode != 0
    assert "'a b'" in netconvert_message(proc.stderr)


def test_osm_id_that_is_not_a_number_is_named(tmp_path: Path) -> None:
    osm = tmp_path / "bad.osm"
    osm.write_text("<?xml version='1.0'?><osm version='0.6'>"
                   "<node id='1' lat='50.86' lon='9.72' version='1'/>"
                   "<node id='a b' lat='50.861' lon='9.72' version='1'/>"
                   "<way id='3' version='1'><nd ref='1'/><nd ref='a b'/>"
                   "<tag k='highway' v='residential'/></way></osm>")
    with pytest.raises(NetworkError, match="illegal id 'a b'"):
        import_osm(osm, tmp_path / "out")
    assert not (tmp_path / "out").exists()


# --------------------------------------------------------------------------------------------
# hazard values


@pytest.mark.parametrize("table, line, words", [
    ("selection", "max_uncertain = inf", "max_uncertain must be a whole number"),
    ("selection", "max_uncertain = 2.7", "max_uncertain must be a whole number"),
    ("selection", "max_uncertain = 3.0", "max_uncertain must be a whole number"),
    ("selection", "max_uncertain = -1", "max_uncertain must be a whole number"),
    ("selection", "max_uncertain = true", "max_uncertain must be a whole number"),
    ("selection", "min_p = nan", "min_p must be a finite number"),
    ("selection", "min_p = 1.5", "outside [0, 1]"),
    ("water", "distance_m = inf", "distance_m must be a finite number"),
    ("water", "distance_m = -3", "must not be negative"),
    ("water", "p = true", "p must be a number"),
    ("features", "bridge = -0.1", "outside [0, 1]"),
    ("road_class", "residential = 'high'", "must be a number"),
    # (these were taken as classes no road has, and ignored)
    ("road_class", "residentail = 0.9", "unknown road class 'residentail' (did you mean "
                                        "'residential'?)"),
    ("road_class", '"highway.residential" = 0.9', "write 'residential', without the netconvert"),
])
def test_bad_hazard_values(tmp_path: Path, table: str, line: str, words: str) -> None:
    toml = tmp_path / "h.toml"
    toml.write_text(f"[{table}]\n{line}\n")
    with pytest.raises(NetworkError) as exc:
        load_hazard(toml)
    assert words in str(exc.value) and f"[{table}]" in str(exc.value)


@pytest.mark.parametrize("value", [2.7, float("inf"), True, -1])
def test_bad_max_uncertain_argument(tmp_path: Path, value: object) -> None:
    with pytest.raises(NetworkError, match="--max-uncertain"):
        import_osm(FIXTURE, tmp_path / "d", max_uncertain=value)  # type: ignore[arg-type]
    assert not (tmp_path / "d").exists()
    with pytest.raises(NetworkError, match="max_uncertain"):
        select_uncertain([], load_hazard(None), max_uncertain=value)  # type: ignore[arg-type]


def test_hazard_inf_on_the_command_line(tmp_path: Path) -> None:
    toml = tmp_path / "h.toml"
    toml.write_text("[selection]\nmax_uncertain = inf\n")
    proc = _cosim("import-osm", str(FIXTURE), "--out", str(tmp_path / "d"), "--hazard", str(toml))
    assert proc.returncode == 2
    assert "max_uncertain" in _error_line(proc.stderr)
    assert not (tmp_path / "d").exists()
