"""``cosim batch``: seeded experiment grids to ``results.csv``, on a process pool or on Ray.

The config (TOML) and its keys: :mod:`cosim.batch_config`.

Every run is keyed by (env, mode, planner, ugvs, uavs, rollouts, seed); seed ``s`` is the same world
(and the same team) for every planner, so reductions against CTP are paired.  Rows are appended and
flushed as runs end; a rerun skips the runs already in ``results.csv`` (a line cut short by a kill is
dropped), and a run that raises, or whose worker process dies, is recorded with its error while the
batch goes on; a rerun retries the error rows that are faults (unless ``retry_errors=False``; a
mission whose planner trapped a UGV is an outcome, :func:`cosim.rows.is_fault`, and stays).

The batch folder is this batch's alone: one process at a time (an ``flock``; a second one is
refused naming the holder), and only for one configuration: ``batch.json`` records the settings
that decide a run's result besides its key (``top_k``, ``uav_speed_ratio``, ``team_planning``,
``settle``, ``hold_cost`` where UGVs may hold, ``shuffle_outcomes`` where it is on,
``uav_widening`` (per planner, where it is not 0) with, where SAP-IAP or SAP-LIAP widen,
``iap_widening_order`` (the config's, or :data:`sap.pruning.IAP_WIDENING_ORDER`; absent: 1), and each
environment's kind and content: the family name or
the SHA-256 of its file, an OSM one's import options, and for a network without ``pbp.p`` the
default hazard rule; with SAP-LIAP in the grid, the SHA-256 of the predictor's weights,
``liap_weights_sha256``, checked where the folder recorded it; and the version of the
co-simulation's rules, ``cosim_rules`` (:data:`cosim.mission.routing.COSIM_RULES`), checked where
the folder holds SUMO rows, a folder that does not record it having version 1); a
rerun whose settings differ is refused naming the differing keys (grow a study with more seeds,
planners, teams, rollouts or modes; change the others in a new folder).  Lines of
``results.csv`` that cannot be read (cut short, a second header, wrong field count, a non-numeric
cost) are skipped and reported; a batch moves them to ``results.damaged.csv`` before it appends.

With ``keep_runs = true`` each SUMO run the batch runs is also written as a ``cosim run`` folder,
``DIR/runs/<env>-<planner>-<UGVs>x<UAVs>-r<rollouts>-s<seed>/`` (the same mission: its
``replay.html`` is linked from the batch's ``index.html``); runs done before keep no folder.
"""

from __future__ import annotations

import csv
import hashlib
import json
import logging
import os
import re
import sys
import time
import tomllib
import zlib
from fnmatch import fnmatch
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from sapcosim.cosim.batch_config import BatchConfig, ConfigError, Env, expand, load_config
from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.mission.routing import COSIM_RULES
from sapcosim.cosim.pipeline import execute, prepare_run
from sapcosim.cosim.pool import run_pool
from sapcosim.cosim.ray_address import check_ray_address
from sapcosim.cosim.results import (
    COLUMNS,
    KEY,
    error_row,
    parse_results,
    read_results,
    repair_results,
    run_key,
    write_atomic,
)
from sapcosim.cosim.rows import csv_row, is_fault, result_row
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.generators import generate
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import HAZARD_RULES, UNCERTAIN_SHARE_DEN, read_net
from sapcosim.networks.sumo_tools import PBP_PARAM, sha256_file
from sapcosim.networks.team import choose_team
from sapcosim.osm_import.importer import import_osm
from sapcosim.sap.errors import InputError
from sapcosim.sap.folders import FolderLock, claim, is_complete, mark_incomplete, read_marker, write_marker
from sapcosim.sap.graph import build_graph
from sapcosim.sap.gzipped import plain_bytes
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.pruning import iap_order_of
from sapcosim.sap.registry import IAP_WIDENED, WIDENED, make_planner, planner_widening
from sapcosim.sap.scenario import load_scenario
from sapcosim.sap.speeds import Speeds

LOG = logging.getLogger(__name__)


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
    if task.get("env_sha256") and sha256_file(Path(value)) != task["env_sha256"]:
        raise RuntimeError(f"{value} changed while the batch ran (its rows would not be those "
                           f"of the file batch.json records); run the batch again")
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
    # a scenario's own UAV starts are its vertices: they hold on the graph built from it only
    listed = scn.uavs if scn is not None and ng is None else []
    prep = prepare_run(graph, team, task["planner"], uavs, seed, 0, listed, ng)
    speeds = Speeds(uav_ratio=float(task["uav_speed_ratio"]))  # (at the planners' scale)
    team_planning = str(task.get("team_planning", "decoupled"))
    settle = bool(task.get("settle", True))
    hold = None if task.get("hold_cost") is None else float(task["hold_cost"])
    widen = float(task.get("uav_widening", 0.0))
    order = task.get("iap_widening_order")  # (None: a folder's rerun of rows that did not widen)
    base = CosimConfig()
    cosim = None if mode == "graph" else base.replace(
        speeds=Speeds(base.speeds.ugv_mps, speeds.uav_ratio))
    if cosim is not None and task.get("keep_run"):
        # the same mission (planner, settings, generators) written as a `cosim run` folder
        spec = MissionSpec(str(prep.net.path), task["planner"], ugvs, uavs, seed,
                           rollouts=int(task["rollouts"]), top_k=int(task["top_k"]), cosim=cosim,
                           team_planning=team_planning, settle=settle, hold_cost=hold,
                           uav_widening=widen, iap_order=order)
        outcome: Any = run_mission(spec, Path(task["keep_run"]), prep=prep)[0]
    else:
        cfg = MCTSConfig(rollouts=int(task["rollouts"]), speeds=speeds, team=team_planning,
                         settle=settle, hold_cost=hold,
                         shuffle_outcomes=bool(task.get("shuffle_outcomes", False)),
                         uav_widening=widen, iap_order=order)
        planner = make_planner(task["planner"], graph, team, cfg, top_k=int(task["top_k"]),
                               world=prep.world)
        rng = np.random.default_rng([seed, 0, 1])
        outcome = execute(prep, planner, rng, speeds, cosim, seed)
    row = csv_row(result_row(outcome))
    del row["blocked_found"]  # (results.csv keeps its columns)
    return row


def _check_environment_file(e: Env, seed: int) -> None:
    """Refuse, before any folder is written, a scenario or network file that no run could read
    (each run read it and recorded a fault, and the folder then refused the mended file); a
    network is read as a run reads it (``seed``: the hazard of one without ``pbp.p``)."""
    try:
        if e.kind == "scenario":
            load_scenario(e.value)
        elif e.kind == "net":
            read_net(e.value, hazard_seed=seed)
    except InputError as exc:
        raise ConfigError(f"environment {e.label}: {exc}") from None


def _check_teams(cfg: BatchConfig, envs: list[str] | None = None) -> None:
    """Refuse a team larger than a generated family (its limit is the same for every seed) or a
    scenario holds: its runs were fault rows, run again by every rerun, and the folder never
    complete.
    ``envs``: the labels of the environments that run (None: all)."""
    most = max(u for u, _ in cfg.teams)
    for e in cfg.environments:
        if envs is not None and e.label not in envs:
            continue
        try:
            if e.kind == "family":
                generate(e.value, cfg.seeds[0], most, 1)
            elif e.kind == "scenario":
                held = len(load_scenario(e.value).ugvs)
                if held < most:
                    raise InputError(f"the scenario defines {held} UGVs, and a team of the grid "
                                     f"has {most}")
        except InputError as exc:
            raise ConfigError(f"environment {e.label}: {exc}") from None


def fingerprint(cfg: BatchConfig, planners: list[str] | None = None,
                only_envs: list[str] | None = None) -> dict[str, Any]:
    """The settings that decide a run's result besides its key (see the module docstring).
    ``planners``: those whose own settings (widening, the IAP order, SAP-LIAP's weights) it
    records, the config's where None (a run of some of them records theirs only);
    ``only_envs``: the labels of the environments that run, whose files and teams it checks
    (None: all)."""
    running = list(cfg.planners) if planners is None else planners
    envs: dict[str, str] = {}
    for e in cfg.environments:
        if e.kind == "family":
            envs[e.label] = f"family {e.value}"
        else:
            data = Path(e.value).read_bytes()
            envs[e.label] = f"{e.kind} sha256 {hashlib.sha256(data).hexdigest()}"
            if e.max_uncertain is not None:
                envs[e.label] += f"; max_uncertain {e.max_uncertain}"
            if e.hazard is not None:
                envs[e.label] += f"; hazard sha256 {sha256_file(Path(e.hazard))}"
            try:
                text = plain_bytes(data)  # (a .net.xml.gz too)
            except (EOFError, OSError, zlib.error) as exc:  # (click reads EOFError as a ^D)
                raise ConfigError(f"environment {e.label}: {e.value} is not a whole gzip file "
                                  f"({exc})") from None
            if only_envs is None or e.label in only_envs:
                _check_environment_file(e, cfg.seeds[0])
            if e.kind == "net" and PBP_PARAM.encode() not in text:
                # its hazard comes from the default rule, which this records (a folder resumed
                # under another rule is refused, never mixed)
                envs[e.label] += (f"; default hazard 1 in {UNCERTAIN_SHARE_DEN}, "
                                  f"hazard rules {HAZARD_RULES}")
            elif e.kind == "osm":
                envs[e.label] += f"; hazard rules {HAZARD_RULES}"
    _check_teams(cfg, only_envs)
    out: dict[str, Any] = {"top_k": cfg.top_k, "uav_speed_ratio": cfg.speeds.uav_ratio,
                           "team_planning": cfg.team_planning, "settle": cfg.settle,
                           "environments": envs, "cosim_rules": COSIM_RULES}
    if cfg.hold_cost is not None:  # (absent: UGVs never hold, as in every folder before it)
        out["hold_cost"] = cfg.hold_cost
    if cfg.shuffle_outcomes:  # (absent: off, or a folder from before the setting)
        out["shuffle_outcomes"] = True
    return out | _planner_settings(cfg, running)


#: the keys of a :func:`fingerprint` that are some planners' own (:func:`_planner_settings`)
PLANNER_KEYS = ("uav_widening", "iap_widening_order", "liap_weights_sha256")


def _planner_settings(cfg: BatchConfig, running: list[str]) -> dict[str, Any]:
    """The settings of :func:`fingerprint` that are the ``running`` planners' own
    (:data:`PLANNER_KEYS`): their widening, the IAP order, SAP-LIAP's weights."""
    out: dict[str, Any] = {}
    widened = {p: planner_widening(p, cfg.uav_widening) for p in WIDENED if p in running}
    if any(widened.values()):  # (absent: 0 for every planner, as in every folder before it)
        out["uav_widening"] = {p: w for p, w in widened.items() if w}
        if any(widened.get(p) for p in IAP_WIDENED):
            out["iap_widening_order"] = iap_order_of(cfg.iap_order)
    if "sap-liap" in running:  # the predictor's weights decide SAP-LIAP's rows
        from sapcosim.sap.gnn.model import weights_record

        out["liap_weights_sha256"] = weights_record()["sha256"]
    return out


def search_settings(settings: dict[str, Any]) -> dict[str, Any]:
    """The search settings a folder's rows were made with, from its ``batch.json`` settings (or
    ``{}``): a key the folder does not record had its value of before the key existed (the joint
    tree, every rollout, UGVs that never hold, today's random stream, no widening of the drone
    choices; rows made before 2026-12-23 22:23 need ``shuffle_outcomes`` on, which no folder of
    then records).  ``uav_widening`` is per planner, those that widen only (a folder of
    2026-12-24 records one number for all the pruned planners)."""
    widen = settings.get("uav_widening") or {}
    if not isinstance(widen, dict):
        widen = {p: widen for p in WIDENED}
    widen = {p: float(w) for p, w in sorted(widen.items()) if w}
    iap_widened = any(widen.get(p) for p in IAP_WIDENED)
    return {"team_planning": settings.get("team_planning", "joint"),
            "settle": settings.get("settle", False), "hold_cost": settings.get("hold_cost"),
            "shuffle_outcomes": bool(settings.get("shuffle_outcomes", False)),
            "uav_widening": widen,
            "iap_widening_order": settings.get("iap_widening_order", 1) if iap_widened else None}


def with_search_settings(task: dict[str, Any], made_with: dict[str, Any]) -> dict[str, Any]:
    """``task`` (a run of :func:`~cosim.batch_config.expand`) searched with ``made_with``
    (:func:`search_settings`: a folder's recorded settings), its ``uav_widening`` the one
    recorded for its planner (0 where none is) and its ``iap_widening_order`` the folder's where
    that planner is a widened SAP-IAP / SAP-LIAP (None, the default, for the others)."""
    widen = made_with["uav_widening"].get(task["planner"], 0.0)
    order = made_with["iap_widening_order"] if widen and task["planner"] in IAP_WIDENED else None
    return task | made_with | {"uav_widening": widen, "iap_widening_order": order}


def _own_settings(settings: dict[str, Any], planners: list[str] | None) -> dict[str, Any]:
    """:func:`search_settings` of ``settings`` with the per-planner ones (``uav_widening``, the
    IAP order) of ``planners`` only (None: of all)."""
    out = search_settings(settings)
    if planners is not None:
        out["uav_widening"] = {p: w for p, w in out["uav_widening"].items() if p in planners}
        if not any(out["uav_widening"].get(p) for p in IAP_WIDENED):
            out["iap_widening_order"] = None
    return out


def _differences(old: dict[str, Any], new: dict[str, Any], sumo_rows: bool = False,
                 running: list[str] | None = None, with_rows: list[str] | None = None
                 ) -> list[str]:
    """The settings of ``new`` that differ from a folder's ``old`` ones (``sumo_rows``: the
    folder holds co-simulation rows, whose rules version is then compared too).  A planner's
    own settings (its widening, SAP-LIAP's weights) are compared where it runs (``running``)
    and has rows in the folder (``with_rows``), the IAP order (one for SAP-IAP and SAP-LIAP)
    where a widened one of them runs and a widened one has rows: another planner's settings
    cannot change a row.  None: every planner."""
    out = [f"{k} ({old.get(k)!r} -> {new.get(k)!r})" for k in ("top_k", "uav_speed_ratio")
           if old.get(k) != new.get(k)]
    rules_old, rules_new = old.get("cosim_rules", 1), new.get("cosim_rules", 1)
    if sumo_rows and rules_old != rules_new:
        out.append(f"cosim_rules ({rules_old!r} -> {rules_new!r}: the co-simulation's rules "
                   f"changed)")
    both = None if running is None or with_rows is None else [p for p in running
                                                              if p in with_rows]
    was, now = _own_settings(old, both), _own_settings(new, both)
    if both is not None:  # (the order: the rows' against the runs')
        was["iap_widening_order"] = _own_settings(old, with_rows)["iap_widening_order"]
        now["iap_widening_order"] = _own_settings(new, running)["iap_widening_order"]
        if None in (was["iap_widening_order"], now["iap_widening_order"]):
            was["iap_widening_order"] = now["iap_widening_order"] = None
    out += [f"{k} ({was[k]!r} -> {now[k]!r})"
            for k in ("team_planning", "settle", "hold_cost", "uav_widening", "iap_widening_order")
            if was[k] != now[k]]
    # (a folder that does not record it was made with it off, or before the setting existed,
    # when its rows came from the stream it restores: either is continued as asked)
    if was["shuffle_outcomes"] and not now["shuffle_outcomes"]:
        out.append("shuffle_outcomes (True -> False)")
    # (a folder from before the weights were recorded holds rows of weights nobody recorded: it
    # is continued with today's, as it always was)
    w_old, w_new = old.get("liap_weights_sha256"), new.get("liap_weights_sha256")
    if (w_old is not None and w_new is not None and w_old != w_new
            and (both is None or "sap-liap" in both)):
        out.append(f"liap_weights_sha256 ({w_old[:12]} -> {w_new[:12]}; SAP_LIAP_WEIGHTS names "
                   f"the weights)")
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


def check_settings(cfg: BatchConfig, out: Path, new: dict[str, Any] | None = None,
                   planners: list[str] | None = None) -> dict[str, Any]:
    """Refuse a config whose result-deciding settings differ from the folder's; returns them.
    ``new``: :func:`fingerprint` of ``cfg`` (for ``planners``) where already computed;
    ``planners``: those that will run (default: the config's).  A planner's own settings are
    compared where it has rows in the folder."""
    running = list(cfg.planners) if planners is None else planners
    new = fingerprint(cfg, running) if new is None else new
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
        marker = read_marker(out) or {}
        if (marker.get("command") == "batch" and "results.csv" not in marker.get("kept", [])
                and read_results(out / "results.csv")):
            # (a folder of before batch.json had no marker either: the one claim() has just
            # written lists its results.csv as kept; any other batch folder wrote batch.json
            # with its first rows, and it was removed)
            raise ConfigError(f"{stored_file} is missing; it records the settings of the rows in "
                              f"results.csv (restore it, or use a new --out)")
        old = _legacy_settings(out)
        if old is not None:  # an older folder: its environments' content was never recorded
            old["environments"] = new["environments"]
    if old is not None:
        # (only results count: a fault row, run again by the next batch, holds none)
        rows = [r for r in read_results(out / "results.csv") if not is_fault(r.get("error") or "")]
        with_rows = {row["planner"] for row in rows}
        envs = {row["env"] for row in rows}
        old = {**old, "environments": {k: v for k, v in old.get("environments", {}).items()
                                       if k in envs}}
        diff = _differences(old, new, any(row["mode"] == "sumo" for row in rows), running,
                            sorted(with_rows))
        if diff:
            raise ConfigError(f"{out} holds results of another configuration; differing: "
                              f"{'; '.join(diff)} (use a new --out)")
    return new


def config_copy(cfg_path: Path, cfg: BatchConfig, out: Path) -> str:
    """The text of ``cfg_path`` as the batch keeps it in ``out/config.toml``: the same, except
    that where the config reads files its ``base_dir`` names their folder from ``out``, so that
    ``cosim batch out/config.toml`` finds them too (a config of generated environments only is
    copied as it is)."""
    text = cfg_path.read_text()
    if all(e.kind == "family" for e in cfg.environments):
        return text
    raw = tomllib.loads(text)
    base = cfg_path.parent / raw.get("base_dir", ".")
    rel = json.dumps(os.path.relpath(base.resolve(), out.resolve()))
    if "base_dir" in raw:  # (a top-level key, before any table)
        return re.sub(r"(?m)^base_dir\s*=.*$", f"base_dir = {rel}", text, count=1)
    return f"base_dir = {rel}  # (where {cfg_path.name} read its files from, seen from here)\n{text}"


def merged_settings(old: dict[str, Any], new: dict[str, Any],
                    planners: list[str], made: set[str] | frozenset[str] = frozenset()
                    ) -> dict[str, Any]:
    """What a folder records once ``planners`` ran in it with ``new`` (:func:`fingerprint`)
    after rows made with ``old`` (its ``batch.json`` settings, ``{}`` for none): the settings
    common to all planners and the environments run as ``new`` says, and each planner's own
    (widening, IAP order, SAP-LIAP's weights) as the last run of that planner had them.
    ``made``: the planners the folder already held results of; where its SAP-LIAP rows' weights
    were never recorded they stay unrecorded (today's are not theirs)."""
    out = {k: v for k, v in new.items() if k not in PLANNER_KEYS}
    out["environments"] = {**old.get("environments", {}), **new["environments"]}
    was = search_settings(old)
    widen = {p: w for p, w in was["uav_widening"].items() if p not in planners}
    widen.update({p: w for p, w in (new.get("uav_widening") or {}).items() if w})
    if widen:
        out["uav_widening"] = dict(sorted(widen.items()))
    if any(new.get("uav_widening", {}).get(p) for p in IAP_WIDENED):
        out["iap_widening_order"] = new["iap_widening_order"]
    elif any(widen.get(p) for p in IAP_WIDENED):  # (the rows of a run before, kept)
        out["iap_widening_order"] = was["iap_widening_order"]
    weights = old.get("liap_weights_sha256")
    if "sap-liap" in planners and "sap-liap" not in made:  # (its first rows come now)
        weights = new.get("liap_weights_sha256") or weights
    if weights is not None:
        out["liap_weights_sha256"] = weights
    return out


def prepare_out(cfg_path: Path, cfg: BatchConfig, out: Path,
                settings: dict[str, Any] | None = None,
                planners: list[str] | None = None, only_envs: list[str] | None = None) -> None:
    """Record the config in ``out`` and import the OSM districts it names (once).

    Call it while holding the folder lock; ``settings``: what :func:`check_settings` returned
    for ``cfg``, ``out`` and ``planners`` (those that run, default: the config's; checked here
    where None); ``only_envs``: the environments that run (their districts alone are imported).
    A run of some planners or environments keeps a ``config.toml`` that is there where the
    whole config would be refused by the folder (its other rows are not this config's).
    """
    running = list(cfg.planners) if planners is None else planners
    partial = running != list(cfg.planners) or bool(only_envs)
    if settings is None:
        settings = check_settings(cfg, out, planners=running)
    whole = not partial
    if partial:  # (its copy describes the folder where the whole config agrees with its rows)
        # (the whole config's fingerprint is this run's with every planner's own settings: its
        # environments' files were read once already)
        everyone = ({k: v for k, v in settings.items() if k not in PLANNER_KEYS}
                    | _planner_settings(cfg, list(cfg.planners)))
        try:
            _check_teams(cfg)  # (as the whole config's fingerprint checks every environment's)
            check_settings(cfg, out, new=everyone)
            whole = True
        except ConfigError:
            whole = False
    old: dict[str, Any] = {}
    if (out / "batch.json").exists():
        old = json.loads((out / "batch.json").read_text()).get("settings", {})
    made = {r["planner"] for r in read_results(out / "results.csv")
            if not is_fault(r.get("error") or "")}
    merged = merged_settings(old, settings, running, made)
    write_atomic(out / "batch.json", json.dumps({"settings": merged}, indent=1) + "\n")
    target = out / "config.toml"
    text = config_copy(cfg_path, cfg, out)
    if not target.exists() or (whole and target.read_text() != text):
        write_atomic(target, text)
    for env in cfg.environments:
        if only_envs and env.label not in only_envs:
            continue  # (an excluded district's broken extract would stop the others)
        district = out / "districts" / env.label
        done = is_complete(district, "import-osm") or (district / "import.json").is_file()
        if env.kind == "osm" and not done:
            import_osm(env.value, district, env.hazard, env.max_uncertain)


def _check_subset(option: str, asked: list[str] | None, known: list[str], what: str) -> None:
    """Refuse names in ``asked`` that are not among the config's ``known`` ones."""
    unknown = sorted(set(asked or []) - set(known))
    if unknown:
        raise ConfigError(f"{option}: {', '.join(unknown)} not in the config's {what} "
                          f"({', '.join(known)})")


def run_batch(cfg_path: str | Path, out: str | Path, workers: int | None = None,
              executor: str = "local", address: str | None = None,
              progress: bool = True, max_seeds: int | None = None,
              only_planners: list[str] | None = None, retry_errors: bool = True,
              force: bool = False, only_envs: list[str] | None = None,
              mark: bool = True) -> tuple[int, int]:
    """Run the missing runs of a grid into ``out/results.csv``; returns (ran, skipped).

    ``max_seeds``: only the config's first N seeds this time; ``only_planners``: only these of
    the config's planners (the rest stay for a later run); ``only_envs``: only the environments
    of these labels (likewise); ``retry_errors``: run again the runs
    whose rows hold a fault (not a trapped UGV); ``force``: use an existing folder that is not a batch folder;
    ``mark``: mark the folder complete where its grid is whole (False: the caller does, after
    the reports it builds, so that a kill while it builds them leaves the folder incomplete).
    """
    cfg_path, out = Path(cfg_path), Path(out)
    cfg = load_config(cfg_path)
    _check_subset("--only-planners", only_planners, list(cfg.planners), "planners")
    _check_subset("--only-envs", only_envs, [e.label for e in cfg.environments], "environments")
    if executor not in ("local", "ray"):
        raise ConfigError(f"unknown executor {executor!r} (local or ray)")
    if executor == "ray":
        check_ray_address(address)
    running = [p for p in cfg.planners if not only_planners or p in only_planners]
    fp = fingerprint(cfg, running, only_envs)  # (its inputs read before a folder is made: a broken file
    # leaves none)
    claim(out, "batch", force=force, recognise=is_batch_folder)
    with FolderLock(out, f"cosim batch {cfg.name}"):
        ran = _run_locked(cfg_path, cfg, out, workers, executor, address, progress, max_seeds,
                          only_planners, retry_errors, only_envs, fp)
        if mark:  # (`cosim batch` marks it after its reports, listing them)
            mark_batch(cfg, out)
        return ran


#: the files and folders ``cosim batch`` (with its reports) writes in its folder (``fnmatch``
#: patterns), the ones its marker lists
BATCH_OUTPUTS = ("results.csv", "results.damaged.csv", "batch.json", "config.toml", "summary.csv",
                 "table.md", "reductions.md", "compare.md", "shares.md", "index.html",
                 "ATTRIBUTION.txt", "districts", "nets", "runs", "map_*.png", "reduction_*.png",
                 "distance_*.png", "decision_time_*.png")


def batch_outputs(out: Path) -> list[str]:
    """The names of the entries of ``out`` that a batch writes (:data:`BATCH_OUTPUTS`)."""
    return sorted(p.name for p in out.iterdir()
                  if any(fnmatch(p.name, pattern) for pattern in BATCH_OUTPUTS))


def grid_missing(cfg: BatchConfig, out: Path) -> int:
    """How many runs of the whole grid of ``cfg`` have no row in ``out/results.csv``, or only a
    fault's (a trapped UGV is an outcome and counts as done)."""
    rows = parse_results(out / "results.csv").rows
    done = {run_key(r) for r in rows if not is_fault(r.get("error") or "")}
    return sum(run_key(t) not in done for t in expand(cfg, out))


def mark_batch(cfg: BatchConfig, out: Path) -> int:
    """Write the folder's marker: ``complete`` (listing the batch's files) when every run of the
    grid has its row, else ``incomplete``; returns :func:`grid_missing`.  Call it holding the
    folder lock, after the reports (a folder whose grid is whole but whose reports were not built
    is still complete: ``cosim report`` builds them from ``results.csv``)."""
    missing = grid_missing(cfg, out)
    if not missing:
        write_marker(out, "batch", "complete", batch_outputs(out))
    elif (read_marker(out) or {}).get("state") != "incomplete":
        mark_incomplete(out, "batch")
    return missing


def _run_locked(cfg_path: Path, cfg: BatchConfig, out: Path, workers: int | None, executor: str,
                address: str | None, progress: bool, max_seeds: int | None,
                only_planners: list[str] | None, retry_errors: bool,
                only_envs: list[str] | None, fp: dict[str, Any]) -> tuple[int, int]:
    results = out / "results.csv"
    running = [p for p in cfg.planners if not only_planners or p in only_planners]
    parsed = parse_results(results)
    if results.exists() and results.stat().st_size and parsed.header != COLUMNS:  # (refused
        # before the folder changes)
        raise ConfigError(f"{results}: its columns are not those of this version "
                          f"({', '.join(COLUMNS)}); use a new --out")
    settings = check_settings(cfg, out, fp, running)  # (a refused rerun leaves the folder as
    mark_incomplete(out, "batch")  # it was; one grown or rerun is incomplete until it is whole)
    prepare_out(cfg_path, cfg, out, settings, running, only_envs)
    done = {run_key(r) for r in parsed.rows if not (retry_errors and is_fault(r.get("error") or ""))}
    allowed = set(cfg.seeds[:max_seeds]) if max_seeds else set(cfg.seeds)
    tasks = [t for t in expand(cfg, out) if run_key(t) not in done and t["seed"] in allowed
             and (not only_planners or t["planner"] in only_planners)
             and (not only_envs or t["env"] in only_envs)]
    # each run checks that its environment's file is the one batch.json records (a file
    # replaced while the batch ran gave rows of another file under the first one's digest)
    digests = {e.label: sha256_file(Path(e.value)) for e in cfg.environments
               if e.kind in ("scenario", "net")}
    tasks = [t | {"env_sha256": digests[t["env"]]} if t["env"] in digests else t for t in tasks]
    rows, damaged, retried = repair_results(results, {run_key(t) for t in tasks}, parsed)
    if damaged or retried:
        LOG.warning("batch %s: %d damaged lines of results.csv moved to results.damaged.csv, "
                    "%d error rows to run again", cfg.name, damaged, retried)
    done = {run_key(r) for r in rows}
    new_file = not results.exists() or results.stat().st_size == 0
    bar = tqdm(total=len(tasks), desc=f"batch {cfg.name}", unit="run", file=sys.stderr,
               disable=not progress or None)
    with results.open("a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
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
        try:
            ray.init(address=address, include_dashboard=False, log_to_driver=False,
                     configure_logging=False)
        except ConnectionError as exc:  # (``auto`` with no cluster running, say)
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else "no cluster"
            raise ConfigError(f"--executor ray: {first}") from None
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
