"""``cosim batch``: seeded experiment grids to ``results.csv``, on a process pool or on Ray.

Config (TOML)::

    name = "smoke"
    seeds = 3                    # seeds 0..2 (or a list of seeds; first_seed shifts the range)
    planners = ["ctp", "sap-dap", "sap-liap"]
    teams = [[1, 1], [2, 1]]     # [UGVs, UAVs]; planners without drones run once per UGV count
    rollouts = 1000              # or a list
    modes = ["graph"]            # "graph" (graph simulator) and/or "sumo" (co-simulation)
    top_k = 1
    uav_speed_ratio = 3.0

    [[environments]]
    family = "bridges"           # a generated environment; run seed s = environment seed s
    [[environments]]
    scenario = "city.json"       # a scenario file (its first N UGVs)
    [[environments]]
    net = "city.net.xml"         # a SUMO network (team drawn from the seed)
    [[environments]]
    osm = "district.osm.gz"      # an OSM extract, imported once into DIR/districts/

Every run is keyed by (env, mode, planner, ugvs, uavs, rollouts, seed); seed ``s`` is the same world
(and the same team) for every planner, so reductions against CTP are paired.  Rows are appended and
flushed as runs end; a rerun skips the runs already in ``results.csv`` (a line cut short by a kill is
dropped), and a run that raises, or whose worker process dies, is recorded with its error while the
batch goes on; a rerun retries the error rows (unless ``retry_errors=False``).

The batch folder is this batch's alone: one process at a time (an ``flock``; a second one is
refused naming the holder), and only for one configuration: ``batch.json`` records the settings
that decide a run's result besides its key (``top_k``, ``uav_speed_ratio``, and each environment's
kind and content: the family name or the SHA-256 of its file); a rerun whose settings differ is
refused naming the differing keys (grow a study with more seeds, planners, teams, rollouts or
modes; change the others in a new folder).  Lines of ``results.csv`` that cannot be read (cut
short, a second header, wrong field count, a non-numeric cost) are skipped and reported; a batch
moves them to ``results.damaged.csv`` before it appends.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from cosim.mission import CosimConfig, Mission
from cosim.pool import run_pool
from networks.generators import ENVIRONMENTS, generate
from networks.sumo_net import read_net, scenario_to_net
from networks.team import choose_team
from osm_import.importer import import_osm
from sap.errors import InputError
from sap.folders import FolderLock, check_name, claim, is_complete
from sap.graph import build_graph
from sap.mcts import MCTSConfig
from sap.planners import NO_UAV, PLANNERS, make_planner
from sap.scenario import load_scenario
from sap.simulator import run_trial
from sap.worlds import trial_world

KEY = ["env", "mode", "planner", "ugvs", "uavs", "rollouts", "seed"]
COLUMNS = [*KEY, "env_kind", "cost", "cost_per_ugv", "mission_time_s", "decisions",
           "plan_time_mean_s", "plan_time_max_s", "ap_time_mean_s", "reached", "error", "wall_s"]
TIMING = ("plan_time_mean_s", "plan_time_max_s", "ap_time_mean_s", "wall_s")
_TOP = {"name", "seeds", "first_seed", "planners", "teams", "rollouts", "modes", "top_k",
        "uav_speed_ratio", "environments"}
_ENV = {"family", "scenario", "net", "osm", "label"}


class ConfigError(InputError):
    """A malformed batch config; the message names the key."""


@dataclass
class Env:
    label: str
    kind: str  # family | scenario | net | osm
    value: str


@dataclass
class BatchConfig:
    name: str
    seeds: list[int]
    planners: list[str]
    teams: list[tuple[int, int]]
    rollouts: list[int]
    modes: list[str]
    top_k: int
    uav_speed_ratio: float
    environments: list[Env]


def _int_list(value: Any, key: str, minimum: int = 0) -> list[int]:
    vals = value if isinstance(value, list) else [value]
    if not vals or any(isinstance(v, bool) or not isinstance(v, int) or v < minimum for v in vals):
        raise ConfigError(f"config: '{key}' must be an integer >= {minimum} or a list of them")
    return vals


def load_config(path: str | Path) -> BatchConfig:
    """Parse and check a batch config; errors name the offending key."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"config file not found: {p}")
    try:
        raw = tomllib.loads(p.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config: {p.name} is not valid TOML ({exc})") from None
    extra = sorted(set(raw) - _TOP)
    if extra:
        raise ConfigError(f"config: unknown key '{extra[0]}'")
    for req in ("seeds", "planners", "teams", "environments"):
        if req not in raw:
            raise ConfigError(f"config: missing key '{req}'")
    first = _int_list(raw.get("first_seed", 0), "first_seed")[0]
    seeds_raw = raw["seeds"]
    if isinstance(seeds_raw, list):
        seeds = _int_list(seeds_raw, "seeds")
    else:
        seeds = list(range(first, first + _int_list(seeds_raw, "seeds", 1)[0]))
    planners = raw["planners"]
    if not isinstance(planners, list) or not planners or any(x not in PLANNERS for x in planners):
        raise ConfigError(f"config: 'planners' must be a list of {', '.join(PLANNERS)}")
    teams = raw["teams"]
    if (not isinstance(teams, list) or not teams
            or any(not isinstance(t, list) or len(t) != 2 for t in teams)):
        raise ConfigError("config: 'teams' must be a list of [ugvs, uavs] pairs")
    team_pairs = []
    for t in teams:
        u, m = _int_list(t[0], "teams", 1)[0], _int_list(t[1], "teams", 0)[0]
        team_pairs.append((u, m))
    rollouts = _int_list(raw.get("rollouts", 1000), "rollouts", 1)
    modes = raw.get("modes", ["graph"])
    modes = modes if isinstance(modes, list) else [modes]
    if not modes or any(m not in ("graph", "sumo") for m in modes):
        raise ConfigError("config: 'modes' must be a list of \"graph\" and/or \"sumo\"")
    top_k = _int_list(raw.get("top_k", 1), "top_k", 1)[0]
    ratio = raw.get("uav_speed_ratio", 3.0)
    if (isinstance(ratio, bool) or not isinstance(ratio, (int, float)) or not math.isfinite(ratio)
            or ratio <= 0):
        raise ConfigError("config: 'uav_speed_ratio' must be a positive finite number")
    envs_raw = raw["environments"]
    if not isinstance(envs_raw, list) or not envs_raw:
        raise ConfigError("config: 'environments' must be a non-empty array of tables")
    envs: list[Env] = []
    for i, e in enumerate(envs_raw):
        if not isinstance(e, dict):
            raise ConfigError(f"config: environments[{i}] must be a table")
        bad = sorted(set(e) - _ENV)
        if bad:
            raise ConfigError(f"config: unknown key '{bad[0]}' in environments[{i}]")
        kinds = [k for k in ("family", "scenario", "net", "osm") if k in e]
        if len(kinds) != 1:
            raise ConfigError(f"config: environments[{i}] needs exactly one of family, scenario, "
                              f"net, osm")
        kind = kinds[0]
        value = str(e[kind])
        if kind == "family" and value not in ENVIRONMENTS:
            raise ConfigError(f"config: environments[{i}].family must be one of "
                              f"{', '.join(ENVIRONMENTS)}")
        if kind != "family":
            vp = (p.parent / value) if not Path(value).is_absolute() else Path(value)
            if not vp.exists():
                raise ConfigError(f"config: environments[{i}].{kind} file not found: {value}")
            value = str(vp.resolve())
        label = e.get("label", value if kind == "family" else Path(value).name.split(".")[0])
        if not isinstance(label, str):
            raise ConfigError(f"config: environments[{i}].label must be a string")
        try:
            check_name(label, f"config: environments[{i}].label")
        except ValueError as exc:
            raise ConfigError(f"{exc}{'' if 'label' in e else ' (set label)'}") from None
        envs.append(Env(label, kind, value))
    labels = [e.label for e in envs]
    if len(set(labels)) != len(labels):
        raise ConfigError("config: two environments have the same label (set 'label')")
    name = raw.get("name", p.stem)
    if not isinstance(name, str):
        raise ConfigError("config: 'name' must be a string")
    try:
        check_name(name, "config: 'name'")
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    return BatchConfig(name, seeds, planners, team_pairs, rollouts, modes, top_k,
                       float(ratio), envs)


def expand(cfg: BatchConfig, out: Path) -> list[dict[str, Any]]:
    """Every run of the grid as a plain dict (the task sent to a worker)."""
    runs: list[dict[str, Any]] = []
    seen: set[tuple] = set()
    # seed-major order: a batch stopped early has the same seeds done in every cell
    for seed in cfg.seeds:
        for env in cfg.environments:
            value = env.value if env.kind != "osm" else str(out / "districts" / env.label /
                                                            "district.net.xml")
            kind = "net" if env.kind == "osm" else env.kind
            for mode in cfg.modes:
                for ugvs, uavs in cfg.teams:
                    for planner in cfg.planners:
                        m = 0 if planner in NO_UAV else uavs
                        for rollouts in cfg.rollouts:
                            key = (env.label, mode, planner, ugvs, m, rollouts, seed)
                            if key in seen:
                                continue
                            seen.add(key)
                            runs.append({"env": env.label, "mode": mode, "planner": planner,
                                         "ugvs": ugvs, "uavs": m, "rollouts": rollouts,
                                         "seed": seed, "env_kind": kind, "env_value": value,
                                         "top_k": cfg.top_k,
                                         "uav_speed_ratio": cfg.uav_speed_ratio,
                                         "cache": str(out / "nets")})
    return runs


def run_key(row: dict[str, Any]) -> tuple:
    return (str(row["env"]), str(row["mode"]), str(row["planner"]), int(row["ugvs"]),
            int(row["uavs"]), int(row["rollouts"]), int(row["seed"]))


def _cached_net(scn: Any, cache: Path, name: str) -> Path:
    """The scenario's SUMO network, built once (atomic rename: workers may race)."""
    path = cache / f"{name}.net.xml"
    if not path.exists():
        cache.mkdir(parents=True, exist_ok=True)
        tmp = cache / f".{name}.{os.getpid()}.net.xml"
        scenario_to_net(scn, tmp)
        os.replace(tmp, path)
    return path


def run_one(task: dict[str, Any]) -> dict[str, Any]:
    """Run one grid cell and seed; never raises (errors go into the row)."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    t0 = time.perf_counter()
    row: dict[str, Any] = {k: task[k] for k in KEY} | {"env_kind": task["env_kind"]}
    try:
        row |= _run(task)
    except Exception as exc:  # recorded, the batch goes on
        row = error_row(task, f"{type(exc).__name__}: {exc}")
    row["wall_s"] = round(time.perf_counter() - t0, 3)
    return row


def _run(task: dict[str, Any]) -> dict[str, Any]:
    import torch

    torch.set_num_threads(1)

    seed, ugvs, uavs = int(task["seed"]), int(task["ugvs"]), int(task["uavs"])
    kind, value, mode = task["env_kind"], task["env_value"], task["mode"]
    cache = Path(task["cache"])
    ng = None
    if kind == "family":
        scn = generate(value, seed, ugvs, max(uavs, 1))
        if mode == "sumo":
            ng = read_net(_cached_net(scn, cache, f"{value}-s{seed}-n{ugvs}"))
    elif kind == "scenario":
        scn = load_scenario(value)
        if len(scn.ugvs) < ugvs:
            raise ValueError(f"the scenario defines only {len(scn.ugvs)} UGVs")
        scn = scn.with_team(ugvs=scn.ugvs[:ugvs])
        if mode == "sumo":
            tag = hashlib.sha256(Path(value).read_bytes()).hexdigest()[:10]
            ng = read_net(_cached_net(scn, cache, f"{Path(value).stem}-{tag}-n{ugvs}"))
    else:
        ng = read_net(value, hazard_seed=seed)
        scn = None
    if ng is not None:
        graph = ng.graph
        if kind == "net":
            team = choose_team(ng, ugvs, seed)
        else:
            team = [(ng.vertex(ng.designated["starts"][i]), ng.vertex(ng.designated["goals"][i]))
                    for i in range(ugvs)]
    else:
        assert scn is not None
        graph = build_graph(scn)
        team = scn.ugvs
    uav_starts = [team[j % len(team)][0] for j in range(uavs)]
    if scn is not None and ng is None and scn.uavs:
        uav_starts = [scn.uavs[j] if j < len(scn.uavs) else team[j % len(team)][0]
                      for j in range(uavs)]
    world = trial_world(graph, team, seed, 0)
    cfg = MCTSConfig(rollouts=int(task["rollouts"]), uav_speed_ratio=float(task["uav_speed_ratio"]))
    planner = make_planner(task["planner"], graph, team, cfg, top_k=int(task["top_k"]), world=world)
    rng = np.random.default_rng([seed, 0, 1])
    if mode == "graph":
        res = run_trial(graph, planner, world, team, uav_starts, rng,
                        uav_speed_ratio=float(task["uav_speed_ratio"]))
        costs, t_mission, steps = res.cost_per_ugv, res.mission_time_s, res.steps
        plan, ap, reached, err = res.plan_times_s, res.ap_times_s, res.reached, ""
    else:
        cos = CosimConfig(uav_speed_ratio=float(task["uav_speed_ratio"]))
        res = Mission(ng, planner, world, team, uav_starts, rng, cos, seed=seed).run()
        costs, t_mission, steps = res.cost_per_ugv, res.mission_time_s, res.decisions
        plan, ap, reached, err = res.plan_times_s, res.ap_times_s, res.reached, res.error
    return {"cost": round(float(sum(costs)), 4), "cost_per_ugv": ";".join(f"{c:.4f}" for c in costs),
            "mission_time_s": round(float(t_mission), 3), "decisions": steps,
            "plan_time_mean_s": round(float(np.mean(plan)) if plan else 0.0, 6),
            "plan_time_max_s": round(float(np.max(plan)) if plan else 0.0, 6),
            "ap_time_mean_s": round(float(np.mean(ap)) if ap else 0.0, 6),
            "reached": bool(reached), "error": err}


_INT_KEYS = ("ugvs", "uavs", "rollouts", "seed")
_FLOAT_KEYS = ("cost", "mission_time_s", "plan_time_mean_s", "plan_time_max_s", "ap_time_mean_s",
               "wall_s")


def _row_problem(row: dict[str, str]) -> str:
    """Why a parsed line of ``results.csv`` is not a row ('' when it is one)."""
    if any(row.get(k) in (None, "") for k in KEY):
        return "a key field is empty"
    for k in _INT_KEYS:
        try:
            int(row[k])
        except ValueError:
            return f"{k} is not an integer"
    for k in _FLOAT_KEYS:
        v = row.get(k)
        if v not in (None, ""):
            try:
                float(v)
            except ValueError:
                return f"{k} is not a number"
    return ""


@dataclass
class Results:
    """The readable rows of a ``results.csv`` and the lines that are not (number, text, why)."""

    header: list[str]
    rows: list[dict[str, str]]
    bad: list[tuple[int, str, str]]

    def text(self) -> str:
        """The readable part as CSV text (header and rows, in file order)."""
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=self.header, extrasaction="ignore")
        w.writeheader()
        w.writerows(self.rows)
        return buf.getvalue()


def read_results(path: Path) -> list[dict[str, str]]:
    """The readable rows of ``results.csv`` (see :func:`parse_results`)."""
    return parse_results(path).rows


def parse_results(path: Path) -> Results:
    """Parse ``results.csv`` without changing it; damaged lines are set apart, never fatal.

    The header must hold at least the key columns and ``cost`` (else ConfigError naming the ones
    missing).  A line is damaged when it is cut short, has the wrong number of fields, repeats the
    header, or has a key or a number that does not parse.
    """
    if not path.exists():
        return Results(list(COLUMNS), [], [])
    raw = path.read_bytes().decode("utf-8", errors="replace")
    lines = raw.split("\n")
    last_cut = not raw.endswith("\n")
    lines = lines[:-1] if raw.endswith("\n") else lines
    if not lines or not lines[0].strip():
        return Results(list(COLUMNS), [], [(i + 1, ln, "not a row") for i, ln in enumerate(lines)
                                           if ln.strip()])
    header = next(csv.reader([lines[0]]))
    missing = [c for c in [*KEY, "cost"] if c not in header]
    if missing:
        raise ConfigError(f"{path}: not a batch results file (columns missing: {', '.join(missing)})")
    rows: list[dict[str, str]] = []
    bad: list[tuple[int, str, str]] = []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        if last_cut and i == len(lines):
            bad.append((i, line, "cut short"))
            continue
        try:
            fields = next(csv.reader([line]))
        except csv.Error:
            bad.append((i, line, "not CSV"))
            continue
        if fields == header:
            bad.append((i, line, "a second header"))
            continue
        if len(fields) != len(header):
            bad.append((i, line, f"{len(fields)} fields, not {len(header)}"))
            continue
        row = dict(zip(header, fields, strict=True))
        why = _row_problem(row)
        if why:
            bad.append((i, line, why))
        else:
            rows.append(row)
    return Results(header, rows, bad)


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with tmp.open("w", newline="") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def repair_results(path: Path, retry: set[tuple] | None = None,
                   res: Results | None = None) -> tuple[list[dict[str, str]], int, int]:
    """Make ``results.csv`` exactly header + readable rows, without the error rows to run again.

    ``retry``: keys whose error rows are dropped (they are run again now).  Damaged lines are
    appended to ``results.damaged.csv`` (nothing is lost).  Returns (rows kept, damaged lines,
    error rows dropped); ``res``: the file already parsed.  Call it only while holding the
    folder lock.
    """
    res = res or parse_results(path)
    if not path.exists():
        return [], 0, 0
    if res.header != COLUMNS:
        raise ConfigError(f"{path}: its columns are not those of this version "
                          f"({', '.join(COLUMNS)}); use a new --out")
    keep = [r for r in res.rows if not (r.get("error") and run_key(r) in (retry or set()))]
    dropped = len(res.rows) - len(keep)
    if res.bad:
        with path.with_name("results.damaged.csv").open("a") as fh:
            for n, line, why in res.bad:
                fh.write(f"# line {n}: {why}\n{line}\n")
    if res.bad or dropped:
        _write_atomic(path, Results(res.header, keep, []).text())
    return keep, len(res.bad), dropped


def fingerprint(cfg: BatchConfig) -> dict[str, Any]:
    """The settings that decide a run's result besides its key (see the module docstring)."""
    envs: dict[str, str] = {}
    for e in cfg.environments:
        if e.kind == "family":
            envs[e.label] = f"family {e.value}"
        else:
            envs[e.label] = f"{e.kind} sha256 {hashlib.sha256(Path(e.value).read_bytes()).hexdigest()}"
    return {"top_k": cfg.top_k, "uav_speed_ratio": cfg.uav_speed_ratio, "environments": envs}


def _differences(old: dict[str, Any], new: dict[str, Any]) -> list[str]:
    out = [f"{k} ({old.get(k)!r} -> {new.get(k)!r})" for k in ("top_k", "uav_speed_ratio")
           if old.get(k) != new.get(k)]
    o_env, n_env = old.get("environments", {}), new.get("environments", {})
    for label in sorted(set(o_env) & set(n_env)):
        if o_env[label] != n_env[label]:
            what = "content changed" if o_env[label].split()[0] == n_env[label].split()[0] else (
                f"{o_env[label].split()[0]} -> {n_env[label].split()[0]}")
            out.append(f"environments.{label} ({what})")
    return out


def _legacy_settings(out: Path) -> dict[str, Any] | None:
    """Settings of a folder written before ``batch.json``, read from its copied ``config.toml``."""
    try:
        raw = tomllib.loads((out / "config.toml").read_text())
    except (OSError, ValueError):
        return None
    ratio = raw.get("uav_speed_ratio", 3.0)
    top_k = raw.get("top_k", 1)
    return {"top_k": top_k[0] if isinstance(top_k, list) and top_k else top_k,
            "uav_speed_ratio": float(ratio) if isinstance(ratio, (int, float)) else ratio}


def is_batch_folder(path: Path) -> bool:
    """A batch folder written before folders carried markers (``config.toml`` + ``results.csv``)."""
    return (path / "config.toml").is_file() and (path / "results.csv").is_file()


def check_settings(cfg: BatchConfig, out: Path) -> dict[str, Any]:
    """Refuse a config whose result-deciding settings differ from the folder's; returns them."""
    new = fingerprint(cfg)
    stored_file = out / "batch.json"
    old: dict[str, Any] | None = None
    if stored_file.exists():
        try:
            old = json.loads(stored_file.read_text())["settings"]
            if not isinstance(old, dict) or not isinstance(old.get("environments", {}), dict) or \
                    not all(isinstance(v, str) for v in old.get("environments", {}).values()):
                raise TypeError
        except (ValueError, KeyError, TypeError):
            raise ConfigError(f"{stored_file}: unreadable; it records the settings of the rows in "
                              f"results.csv (restore it, or use a new --out)") from None
    elif (out / "results.csv").exists():
        old = _legacy_settings(out)
        if old is not None:  # an older folder: its environments' content was never recorded
            old["environments"] = new["environments"]
    if old is not None:
        diff = _differences(old, new)
        if diff:
            raise ConfigError(f"{out} holds results of another configuration; differing: "
                              f"{'; '.join(diff)} (use a new --out)")
    return new


def prepare_out(cfg_path: Path, cfg: BatchConfig, out: Path) -> None:
    """Record the config in ``out`` and import the OSM districts it names (once).

    Call it while holding the folder lock, after :func:`check_settings`.
    """
    settings = check_settings(cfg, out)
    old: dict[str, Any] = {}
    if (out / "batch.json").exists():
        old = json.loads((out / "batch.json").read_text()).get("settings", {})
    merged = {**settings, "environments": {**old.get("environments", {}),
                                           **settings["environments"]}}
    _write_atomic(out / "batch.json", json.dumps({"settings": merged}, indent=1) + "\n")
    target = out / "config.toml"
    if not target.exists() or target.read_bytes() != cfg_path.read_bytes():
        _write_atomic(target, cfg_path.read_text())
    for env in cfg.environments:
        district = out / "districts" / env.label
        done = is_complete(district, "import-osm") or (district / "import.json").is_file()
        if env.kind == "osm" and not done:
            import_osm(env.value, district)


def run_batch(cfg_path: str | Path, out: str | Path, workers: int | None = None,
              executor: str = "local", address: str | None = None,
              progress: bool = True, max_seeds: int | None = None,
              only_planners: list[str] | None = None, retry_errors: bool = True,
              force: bool = False) -> tuple[int, int]:
    """Run the missing runs of a grid into ``out/results.csv``; returns (ran, skipped).

    ``max_seeds``: only the config's first N seeds this time; ``only_planners``: only these of
    the config's planners (the rest stay for a later run); ``retry_errors``: run again the runs
    whose rows hold an error; ``force``: use an existing folder that is not a batch folder.
    """
    cfg_path, out = Path(cfg_path), Path(out)
    cfg = load_config(cfg_path)
    unknown = sorted(set(only_planners or []) - set(cfg.planners))
    if unknown:
        raise ConfigError(f"--only-planners: {', '.join(unknown)} not in the config's planners "
                          f"({', '.join(cfg.planners)})")
    if executor not in ("local", "ray"):
        raise ConfigError(f"unknown executor {executor!r} (local or ray)")
    claim(out, "batch", force=force, recognise=is_batch_folder)
    with FolderLock(out, f"cosim batch {cfg.name}"):
        return _run_locked(cfg_path, cfg, out, workers, executor, address, progress, max_seeds,
                           only_planners, retry_errors)


def _run_locked(cfg_path: Path, cfg: BatchConfig, out: Path, workers: int | None, executor: str,
                address: str | None, progress: bool, max_seeds: int | None,
                only_planners: list[str] | None, retry_errors: bool) -> tuple[int, int]:
    results = out / "results.csv"
    prepare_out(cfg_path, cfg, out)
    parsed = parse_results(results)
    done = {run_key(r) for r in parsed.rows if not (retry_errors and r.get("error"))}
    allowed = set(cfg.seeds[:max_seeds]) if max_seeds else set(cfg.seeds)
    tasks = [t for t in expand(cfg, out) if run_key(t) not in done and t["seed"] in allowed
             and (not only_planners or t["planner"] in only_planners)]
    rows, damaged, retried = repair_results(results, {run_key(t) for t in tasks}, parsed)
    if damaged or retried:
        print(f"batch {cfg.name}: {damaged} damaged lines of results.csv moved to "
              f"results.damaged.csv, {retried} error rows to run again", file=sys.stderr)
    done = {run_key(r) for r in rows}
    new_file = not results.exists() or results.stat().st_size == 0
    bar = tqdm(total=len(tasks), desc=f"batch {cfg.name}", unit="run", file=sys.stderr,
               disable=not progress or None)
    with results.open("a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        if new_file:
            writer.writeheader()
            fh.flush()

        def emit(row: dict[str, Any]) -> None:
            writer.writerow(row)
            fh.flush()
            bar.update(1)

        if executor == "ray":
            _run_ray(tasks, emit, address)
        else:
            _run_local(tasks, emit, workers or os.cpu_count() or 1)
    bar.close()
    return len(tasks), len(done)


def error_row(task: dict[str, Any], message: str) -> dict[str, Any]:
    """The row of a run that could not give a result (its error in the ``error`` column)."""
    row: dict[str, Any] = {k: task[k] for k in KEY} | {"env_kind": task["env_kind"]}
    return row | {"cost": "", "cost_per_ugv": "", "mission_time_s": "", "decisions": "",
                  "plan_time_mean_s": "", "plan_time_max_s": "", "ap_time_mean_s": "",
                  "reached": False, "error": message.replace("\n", " ")[:300], "wall_s": ""}


def _run_local(tasks: list[dict], emit: Any, workers: int) -> None:
    if workers <= 1:
        for t in tasks:
            emit(run_one(t))
        return
    run_pool(tasks, run_one, workers, emit, error_row)


def _run_ray(tasks: list[dict], emit: Any, address: str | None) -> None:
    try:
        import ray
    except ImportError:
        raise ConfigError("--executor ray needs Ray: pip install 'sap-cosim[ray]'") from None
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 configure_logging=False)
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(run_one)
        task_of = {ref: t for t in tasks for ref in [remote.remote(t)]}
        pending = list(task_of)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                try:
                    emit(ray.get(ref))
                except ray.exceptions.RayError as exc:  # a worker that died: one error row
                    first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                    emit(error_row(task_of[ref], f"{type(exc).__name__}: {first}"))
    finally:
        if started:
            ray.shutdown()
