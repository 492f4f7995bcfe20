"""Fault injection on real processes: kills, concurrent writers, damaged files, hostile input.

Every case here was a data loss, a folder that looked complete, or a traceback before (issue 13).
"""

from __future__ import annotations

import csv
import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sapcosim.cosim.cli import main
from sapcosim.cosim.results import COLUMNS, KEY, read_results
from sapcosim.sap.folders import FolderLock

ROOT = Path(__file__).resolve().parents[1]
BRIDGES = ROOT / "sapcosim" / "networks" / "data" / "bridges.net.xml"
TINY = """name = "tiny"
seeds = {seeds}
planners = ["ctp"]
teams = [[1, 0]]
rollouts = {rollouts}
uav_speed_ratio = {ratio}
[[environments]]
family = "random"
"""


def cosim(*args: str, cwd: Path | None = None, **kw) -> subprocess.Popen:
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "sapcosim.cosim.cli", *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def finish(proc: subprocess.Popen, timeout: float = 300) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def one_error_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert lines and lines[-1].startswith("cosim: error: "), err
    assert "Traceback" not in err, err
    return lines[-1]


def tiny_config(tmp: Path, seeds: int = 30, rollouts: int = 30, ratio: float = 3.0) -> Path:
    cfg = tmp / "tiny.toml"
    cfg.write_text(TINY.format(seeds=seeds, rollouts=rollouts, ratio=ratio))
    return cfg


def workers_of(pid: int) -> list[int]:
    """Pids of the live pool workers of ``pid`` (spawned children, not the resource tracker)."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) != pid or fields[0] == "Z":
            continue
        try:
            cmd = (d / "cmdline").read_bytes().decode(errors="replace")
        except OSError:
            continue
        if "spawn_main" in cmd:
            out.append(int(d.name))
    return out


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def wait_for(cond, timeout: float = 60.0, step: float = 0.05) -> bool:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if cond():
            return True
        time.sleep(step)
    return False


def batch_with_workers(cfg: Path, out: Path) -> tuple[subprocess.Popen, list[int]]:
    """A ``cosim batch --workers 2`` process and the pids of its two pool workers."""
    proc = cosim("batch", str(cfg), "--out", str(out), "--workers", "2", "--no-report")
    assert wait_for(lambda: len(workers_of(proc.pid)) >= 2, timeout=60)
    return proc, workers_of(proc.pid)


def check_results(path: Path) -> list[dict[str, str]]:
    """No partial line, one header, no duplicate key; returns the rows."""
    text = path.read_text()
    assert text.endswith("\n")
    assert text.count("env,mode,planner") == 1
    rows = list(csv.DictReader(text.splitlines()))
    keys = [tuple(r[k] for k in KEY) for r in rows]
    assert len(keys) == len(set(keys))
    assert all(len(r) == len(COLUMNS) and None not in r.values() for r in rows)
    return rows


# --------------------------------------------------------------------------- batch kills


def test_batch_killed_at_random_moments_resumes_without_loss(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=40)
    ref = tmp_path / "ref"
    assert main(["batch", str(cfg), "--out", str(ref), "--workers", "1", "--no-report"]) == 0
    out = tmp_path / "killed"
    rng = random.Random(7)
    for _ in range(3):
        proc = cosim("batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report")
        wait_for(lambda: (out / "results.csv").exists(), timeout=60)
        time.sleep(rng.uniform(0.0, 1.5))
        proc.kill()
        proc.wait()
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    rows = check_results(out / "results.csv")
    want = {tuple(r[k] for k in KEY): r["cost"] for r in read_results(ref / "results.csv")}
    assert {tuple(r[k] for k in KEY): r["cost"] for r in rows} == want


def test_a_killed_worker_costs_one_run_which_is_retried(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=12, rollouts=200)
    out = tmp_path / "b"
    proc, workers = batch_with_workers(cfg, out)
    victim = workers[0]
    time.sleep(0.5)
    os.kill(victim, signal.SIGKILL)
    rc, _, err = finish(proc)
    assert rc == 0, err
    rows = check_results(out / "results.csv")
    assert len(rows) == 12
    dead = [r for r in rows if r["error"]]
    assert len(dead) == 1 and "killed by SIGKILL" in dead[0]["error"]
    # a rerun runs the error row again and replaces it
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    rows = check_results(out / "results.csv")
    assert len(rows) == 12 and not any(r["error"] for r in rows)


def test_workers_die_with_the_batch(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=40, rollouts=300)
    out = tmp_path / "b"
    proc, workers = batch_with_workers(cfg, out)
    proc.kill()
    proc.wait()
    assert wait_for(lambda: not any(alive(w) for w in workers), timeout=60)


def test_error_rows_can_be_kept(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=2)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    res = out / "results.csv"
    rows = list(csv.DictReader(res.open()))
    rows[0] |= {"cost": "", "reached": "False", "error": "RuntimeError: boom"}
    with res.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    assert main(["batch", str(cfg), "--out", str(out), "--no-retry-errors", "--no-report"]) == 0
    assert [r["error"] for r in read_results(res)] == ["RuntimeError: boom", ""]
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    assert [r["error"] for r in check_results(res)] == ["", ""]


def test_two_batches_on_one_folder(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=4)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--seeds", "2",
                 "--no-report"]) == 0
    with FolderLock(out, "cosim batch (this test)"):  # another writer holds the folder
        rc, _, err = finish(cosim("batch", str(cfg), "--out", str(out), "--workers", "1"))
    assert rc == 2
    line = one_error_line(err)
    assert "in use" in line and f"pid {os.getpid()}" in line
    assert len(check_results(out / "results.csv")) == 2  # untouched by the refused one
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    assert len(check_results(out / "results.csv")) == 4
    assert main(["report", str(out)]) == 0


def test_a_batch_held_by_a_live_process_is_refused(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=40, rollouts=200)
    out = tmp_path / "b"
    first = cosim("batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report")
    lock = out / ".cosim-lock"
    assert wait_for(lambda: lock.exists() and lock.read_text().strip() != "", timeout=60)
    second = cosim("batch", str(cfg), "--out", str(out), "--workers", "1")
    rc, _, err = finish(second)
    if first.poll() is None or rc == 2:  # (a first batch that ended already frees the folder)
        assert rc == 2 and f"pid {first.pid}" in one_error_line(err)
    rc, _, err = finish(first)
    assert rc == 0, err
    assert len(check_results(out / "results.csv")) == 40


# --------------------------------------------------------------------------- batch folders


def test_damaged_results_are_skipped_and_kept(tmp_path: Path, capsys) -> None:
    cfg = tiny_config(tmp_path, seeds=3)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    res = out / "results.csv"
    good = res.read_text()
    header = good.splitlines()[0]
    res.write_text(good + header + "\nrandom,graph,ctp,1,0,30,9,family,NaNa,x\n"
                   + good.splitlines()[1].replace(",105.", ",abc") + "\nrandom,graph,ct")
    assert main(["report", str(out)]) == 0
    assert "skipped" in capsys.readouterr().err
    assert res.read_text().endswith("random,graph,ct")  # report never rewrites results.csv
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    rows = check_results(res)
    assert len(rows) == 3
    damaged = (out / "results.damaged.csv").read_text()
    assert "a second header" in damaged and "random,graph,ct" in damaged


def test_report_on_wrong_columns_and_non_numbers(tmp_path: Path, capsys) -> None:
    out = tmp_path / "b"
    out.mkdir()
    (out / "results.csv").write_text("a,b,c\n1,2,3\n")
    assert main(["report", str(out), "--force"]) == 2
    assert "columns missing" in capsys.readouterr().err
    cols = ",".join(COLUMNS)
    (out / "results.csv").write_text(cols + "\n" + "random,graph,ctp,1,0,30,0,family,lots,,,,,,,True,,1\n")
    assert main(["report", str(out), "--force"]) == 2
    err = capsys.readouterr().err
    assert "no rows" in err and "skipped 1" in err


@pytest.mark.parametrize("change, needle", [
    ("ratio", "uav_speed_ratio (3.0 -> 2.0)"),
    ("scenario", "environments.city (content changed)"),
])
def test_a_folder_of_another_configuration_is_refused(tmp_path: Path, capsys, data_dir: Path,
                                                      change: str, needle: str) -> None:
    scn = tmp_path / "city.json"
    scn.write_text((data_dir / "small-14.json").read_text())
    cfg = tmp_path / "c.toml"
    text = TINY.format(seeds=1, rollouts=20, ratio=3.0).replace(
        'family = "random"', 'scenario = "city.json"')
    cfg.write_text(text)
    out = tmp_path / "b"
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    before = (out / "results.csv").read_text(), (out / "config.toml").read_text()
    if change == "ratio":
        cfg.write_text(text.replace("uav_speed_ratio = 3.0", "uav_speed_ratio = 2.0"))
    else:
        doc = json.loads(scn.read_text())
        doc["edges"][0]["length"] = doc["edges"][0].get("length", 10.0) + 1.0
        scn.write_text(json.dumps(doc))
    capsys.readouterr()
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1
    assert ((out / "results.csv").read_text(), (out / "config.toml").read_text()) == before


def test_batch_refuses_a_foreign_folder_and_unsafe_names(tmp_path: Path, capsys) -> None:
    cfg = tiny_config(tmp_path, seeds=1)
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "keep").write_text("x")
    assert main(["batch", str(cfg), "--out", str(foreign)]) == 2
    assert "--force" in capsys.readouterr().err
    assert [p.name for p in foreign.iterdir()] == ["keep"]
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "keep").write_text("x")
    for text in (TINY.format(seeds=1, rollouts=20, ratio=3.0) + 'label = "../../victim"\n',
                 TINY.format(seeds=1, rollouts=20, ratio=3.0).replace('"tiny"', '"../../victim"')):
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        cwd = Path.cwd()
        os.chdir(tmp_path)
        try:
            assert main(["batch", str(bad)]) == 2
        finally:
            os.chdir(cwd)
        assert "cannot be a folder or file name" in capsys.readouterr().err
    assert [p.name for p in victim.iterdir()] == ["keep"]
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize("value", ["nan", "inf", "-1.0", "0"])
def test_batch_uav_speed_ratio_must_be_positive_and_finite(tmp_path: Path, capsys, value: str) -> None:
    cfg = tmp_path / "c.toml"
    cfg.write_text(TINY.format(seeds=1, rollouts=20, ratio=value))
    assert main(["batch", str(cfg), "--out", str(tmp_path / "b")]) == 2
    assert "uav_speed_ratio" in capsys.readouterr().err
    assert not (tmp_path / "b").exists()


# --------------------------------------------------------------------------- cosim run


def _run_args(out: Path, seed: int = 0) -> list[str]:
    return ["run", "--net", str(BRIDGES), "--planner", "ctp", "--rollouts", "20", "--quiet",
            "--seed", str(seed), "--background-vehicles", "30", "--out", str(out)]


def _term_when_staged(out: Path, seed: int, sig: int = signal.SIGTERM) -> tuple[int, str]:
    proc = cosim(*_run_args(out, seed))
    assert wait_for(lambda: any(out.glob(".cosim-partial-*/config.json")), timeout=120)
    proc.send_signal(sig)
    rc, _, err = finish(proc)
    return rc, err


@pytest.mark.parametrize("sig, code, word", [(signal.SIGTERM, 143, "terminated"),
                                             (signal.SIGINT, 130, "interrupted")])
def test_a_signal_to_cosim_run_leaves_nothing_that_looks_complete(tmp_path: Path, sig: int,
                                                                  code: int, word: str) -> None:
    for attempt in range(3):
        # the mission takes about a second after config.json appears: on a loaded machine the
        # signal can come after the run has finished (exit 0, a complete folder); try again then
        out = tmp_path / f"m{attempt}"
        rc, err = _term_when_staged(out, 0, sig)
        if rc != 0:
            break
        assert (out / "summary.json").is_file()
    assert rc == code and "Traceback" not in err
    assert err.strip().splitlines()[-1].startswith(f"cosim: {word}")
    assert not out.exists()


def test_sigterm_of_a_batch_keeps_its_rows_and_ends_its_workers(tmp_path: Path) -> None:
    cfg = tiny_config(tmp_path, seeds=40, rollouts=200)
    out = tmp_path / "b"
    proc, workers = batch_with_workers(cfg, out)
    assert wait_for(lambda: len(read_results(out / "results.csv")) >= 1, timeout=120)
    proc.send_signal(signal.SIGTERM)
    rc, _, err = finish(proc)
    assert rc == 143 and "Traceback" not in err
    assert wait_for(lambda: not any(alive(w) for w in workers), timeout=10)
    done = check_results(out / "results.csv")
    assert 1 <= len(done) < 40 and not any(r["error"] for r in done)
    assert main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    assert len(check_results(out / "results.csv")) == 40


def test_sigterm_during_a_rerun_keeps_the_old_run_whole(tmp_path: Path) -> None:
    out = tmp_path / "m"
    assert main(_run_args(out, 0)) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    rc, _ = _term_when_staged(out, 1)
    assert rc == 143
    after = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert after == before
    assert json.loads((out / "summary.json").read_text())["seed"] == 0
    assert json.loads((out / "config.json").read_text())["seed"] == 0
    # a finished rerun replaces the run's own files and no other
    (out / "notes.txt").write_text("mine")
    assert main(_run_args(out, 1)) == 0
    assert json.loads((out / "summary.json").read_text())["seed"] == 1
    assert (out / "notes.txt").read_text() == "mine"
    assert not list(out.glob(".cosim-partial-*"))


def test_cosim_run_refuses_a_foreign_folder(tmp_path: Path, capsys) -> None:
    out = tmp_path / "d"
    out.mkdir()
    (out / "keep").write_text("x")
    assert main(_run_args(out)) == 2
    assert "--force" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["keep"]
    assert main([*_run_args(out), "--force"]) == 0
    assert (out / "keep").read_text() == "x" and (out / "summary.json").exists()


def test_cosim_run_counts_collisions(tmp_path: Path) -> None:
    out = tmp_path / "m"
    assert main(_run_args(out)) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["ugv_collisions"] == summary["collisions"] == 0
    assert summary["teleports"] == 0 and summary["background_vehicles"] == 30


def test_a_network_sumo_rejects_is_one_line(tmp_path: Path, capsys) -> None:
    net = tmp_path / "bad.net.xml"
    net.write_text(BRIDGES.read_text().replace('incLanes="', 'incLanes="ghost_0 ', 1))
    out = tmp_path / "m"
    rc = main(["run", "--net", str(net), "--planner", "ctp", "--quiet", "--out", str(out)])
    assert rc == 2
    line = one_error_line(capsys.readouterr().err)
    assert "SUMO cannot load bad.net.xml" in line and "ghost_0" in line
    assert not out.exists()


# --------------------------------------------------------------------------- one line, exit 2


@pytest.mark.parametrize("args", [
    ["generate", "random", "--seed", "-1", "--out", "x.json"],
    ["sim", "--env", "random", "--seed", "-1", "--out", "x.csv"],
    ["sim", "--env", "random", "--env-seed", "-1", "--out", "x.csv"],
    ["run", "--seed", "-1", "--out", "x"],
    ["train-gnn", "--seed", "-1"],
    ["generate", "random", "--out", "/sys/nope/x.json"],
    ["generate", "random", "--out", "/dev/full", "--force"],
    ["run", "--out", "/dev/full"],
    ["sim", "--env", "random", "--trials", "1", "--rollouts", "5", "--out", "/proc/x/r.csv"],
])
def test_bad_values_and_unwritable_outputs(tmp_path: Path, monkeypatch, capsys, args) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("cosim: error: ")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_deeply_nested_scenario(tmp_path: Path, capsys) -> None:
    scn = tmp_path / "deep.json"
    scn.write_text("[" * 100_000 + "]" * 100_000)
    assert main(["sim", "--scenario", str(scn), "--out", str(tmp_path / "r.csv")]) == 2
    assert "nested too deeply" in capsys.readouterr().err


def test_a_folder_taken_over_with_force_keeps_what_it_held(tmp_path: Path) -> None:
    """A run forced into another command's folder (an OSM import) once listed the import's
    files as its own, and the next run there, unforced, removed them as its stale files."""
    from sapcosim.sap.folders import read_marker, staged_output, write_marker

    folder = tmp_path / "district"
    folder.mkdir()
    for name in ("district.net.xml", "ATTRIBUTION.txt", "hazard.csv"):
        (folder / name).write_text(f"import's {name}")
    write_marker(folder, "import-osm", "complete", ["district.net.xml", "ATTRIBUTION.txt",
                                                    "hazard.csv"])
    with staged_output(folder, "run", "summary.json", force=True) as st:
        for name in ("district.net.xml", "ATTRIBUTION.txt", "summary.json", "fcd.xml"):
            (st.work / name).write_text(f"run 1's {name}")
        st.commit()
    assert (read_marker(folder) or {})["kept"] == ["ATTRIBUTION.txt", "district.net.xml", "hazard.csv"]
    with staged_output(folder, "run", "summary.json") as st:  # (its marker now says run)
        for name in ("bridges.net.xml", "summary.json"):
            (st.work / name).write_text(f"run 2's {name}")
        st.commit()
    names = sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))
    # run 1's own fcd.xml is stale and goes; what the folder held before run 1 stays
    assert names == ["ATTRIBUTION.txt", "bridges.net.xml", "district.net.xml", "hazard.csv",
                     "summary.json"]
    assert (folder / "hazard.csv").read_text() == "import's hazard.csv"
    assert (read_marker(folder) or {})["state"] == "complete"


def test_a_failed_command_leaves_the_users_empty_folder_empty(tmp_path: Path) -> None:
    """A run that fails in a folder the user made (empty) once left its marker and lock there."""
    from sapcosim.sap.folders import staged_output

    folder = tmp_path / "mine"
    folder.mkdir()
    with pytest.raises(RuntimeError), staged_output(folder, "run", "summary.json") as st:
        (st.work / "summary.json").write_text("half")
        raise RuntimeError("the mission failed")
    assert folder.is_dir() and list(folder.iterdir()) == []
    created = tmp_path / "new"
    with pytest.raises(RuntimeError), staged_output(created, "run", "summary.json"):
        raise RuntimeError("the mission failed")
    assert not created.exists()


def test_ctrl_c_ends_a_command_in_one_line_even_while_it_starts(tmp_path: Path) -> None:
    """While the command line was still being imported Ctrl-C gave a traceback, and later an
    empty line (click's) came before the command's one line."""
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONUNBUFFERED": "1"}
    args = [sys.executable, "-m", "sapcosim.cosim", "sim", "--env", "islands", "--planner",
            "sap-dap", "--trials", "50", "--rollouts", "2000", "--out", str(tmp_path / "r.csv")]
    early = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    maps = Path(f"/proc/{early.pid}/maps")  # (its imports have begun once numpy is loaded;
    # they take 1-2 s more)
    assert wait_for(lambda: "_multiarray_umath" in maps.read_text(), timeout=60)
    early.send_signal(signal.SIGINT)
    rc, _, err = finish(early, timeout=60)
    assert rc == 130 and err.strip().splitlines() == [
        "cosim: interrupted (SIGINT) while starting; nothing was done"], err
    late = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    time.sleep(6.0)  # (searching by then, unless the machine is very slow)
    late.send_signal(signal.SIGINT)
    rc, _, err = finish(late, timeout=60)
    assert rc == 130 and len(err.splitlines()) == 1, err
    assert err.startswith("cosim: interrupted (SIGINT)"), err
