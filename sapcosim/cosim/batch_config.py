"""A batch config (TOML): parsed, checked (errors name the key) and expanded into the runs of its grid.

Config (TOML)::

    name = "smoke"
    seeds = 3                    # seeds 0..2 (or a list of seeds; first_seed shifts a count;
                                 # a count is at most 1,000,000)
    planners = ["ctp", "sap-dap", "sap-liap"]
    teams = [[1, 1], [2, 1]]     # [UGVs, UAVs]; planners without drones run once per UGV count
    rollouts = 1000              # or a list
    modes = ["graph"]            # "graph" (graph simulator) and/or "sumo" (co-simulation)
    top_k = 1                    # drone candidates per UAV where they do not widen
    uav_speed_ratio = 3.0
    keep_runs = false            # true: each SUMO run keeps its run folder, DIR/runs/<run>/
    team_planning = "decoupled"  # or "joint": the paper's one tree over the team's joint actions
    settle = true                # false: every search runs all its rollouts (runs before 2026-12-15)
    hold_cost = 0.25             # UGVs may hold for the next observation, each second held charged
                                 # this many metres in the search (UGV at 1 m/s; the default);
                                 # false: they never hold (the paper's model, runs before 2026-12-23)
    shuffle_outcomes = false     # true: the searches' random stream of the runs made before
                                 # 2026-12-23 22:23 (sap.mcts.MCTSConfig.shuffle_outcomes)
    uav_widening = 0.25          # progressive widening of SAP-DAP / SAP-IAP / SAP-LIAP's drone
                                 # choices (sap.mcts.MCTSConfig.uav_widening); 0: their top_k
                                 # (the runs before 2026-12-24 17:00); absent: each planner's
                                 # default (0.25 for each of them since 2026-12-24 19:00;
                                 # SAP-IAP and SAP-LIAP were 0 before)
    iap_widening_order = 2       # the order widened SAP-IAP / SAP-LIAP offer their PBPs in
                                 # (sap.pruning.IAP_ORDERS; absent: sap.pruning.IAP_WIDENING_ORDER)

    base_dir = "../data"         # (optional) the folder the paths below are read from, itself
                                 # relative to this file's folder (default: this file's folder;
                                 # the copy a batch keeps in DIR/config.toml says where from DIR)

    [[environments]]
    family = "bridges"           # a generated environment; run seed s = environment seed s
    [[environments]]
    scenario = "city.json"       # a scenario file (its first N UGVs)
    [[environments]]
    net = "city.net.xml"         # a SUMO network (team drawn from the seed)
    [[environments]]
    osm = "district.osm.gz"      # an OSM extract, imported once into DIR/districts/
    max_uncertain = 100          # (osm only, optional) keep the 100 most hazardous roads uncertain
    hazard = "hazard.toml"       # (osm only, optional) the import's hazard tables
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sapcosim.networks.generators import ENVIRONMENTS
from sapcosim.sap.documents import check_keys, read_document
from sapcosim.sap.errors import InputError
from sapcosim.sap.folders import check_name
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, TEAM_MODES
from sapcosim.sap.pruning import iap_order_of
from sapcosim.sap.registry import NO_UAV, PLANNERS, planner_widening
from sapcosim.sap.speeds import Speeds

_TOP = {"name", "seeds", "first_seed", "planners", "teams", "rollouts", "modes", "top_k",
        "uav_speed_ratio", "environments", "keep_runs", "team_planning",
        "settle", "hold_cost", "shuffle_outcomes", "uav_widening", "iap_widening_order",
        "base_dir"}
_ENV = {"family", "scenario", "net", "osm", "label", "max_uncertain", "hazard"}


class ConfigError(InputError):
    """A malformed batch config; the message names the key."""


@dataclass
class Env:
    """One environment of the grid: its label, its kind (family, scenario, net, osm) and the
    family name or file path; an ``osm`` one may cap its uncertain roads (``max_uncertain``) and
    name a hazard TOML (``hazard``) for its import."""

    label: str
    kind: str  # family | scenario | net | osm
    value: str
    max_uncertain: int | None = None
    hazard: str | None = None


@dataclass
class BatchConfig:
    """A parsed batch config (see the module docstring for its keys)."""

    name: str
    seeds: list[int]
    planners: list[str]
    teams: list[tuple[int, int]]
    rollouts: list[int]
    modes: list[str]
    top_k: int
    speeds: Speeds
    environments: list[Env]
    keep_runs: bool = False  # each SUMO run writes its run folder into DIR/runs/ (replay.html...)
    #: how the planners search for a team of several UGVs (:attr:`sap.mcts.MCTSConfig.team`)
    team_planning: str = "decoupled"
    #: a search stops once its decision is settled (:attr:`sap.mcts.MCTSConfig.settle`)
    settle: bool = True
    #: metres a search charges per second a UGV holds (:attr:`sap.mcts.MCTSConfig.hold_cost`;
    #: None: UGVs never hold)
    hold_cost: float | None = DEFAULT_HOLD_COST
    #: the searches' random stream of the runs made before 2026-12-23 22:23
    #: (:attr:`sap.mcts.MCTSConfig.shuffle_outcomes`)
    shuffle_outcomes: bool = False
    #: progressive widening of the pruned planners' UAV choices
    #: (:attr:`sap.mcts.MCTSConfig.uav_widening`; 0: their top_k; None: each planner's default)
    uav_widening: float | None = None
    #: the order widened SAP-IAP / SAP-LIAP offer their PBPs in (:attr:`sap.mcts.MCTSConfig.iap_order`;
    #: None: :data:`sap.pruning.IAP_WIDENING_ORDER`)
    iap_order: int | None = None


#: the largest seed: SUMO reads ``--seed`` as a 32-bit signed integer, and a batch's seed seeds
#: its SUMO rows
MAX_SEED = 2**31 - 1


#: the most seeds a count may ask for (a grid's runs are listed before they run)
MAX_SEEDS = 1_000_000


def _one_int(value: Any, key: str, minimum: int = 0) -> int:
    """``value``, an integer >= ``minimum`` (a list of them is for other keys)."""
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ConfigError(f"config: '{key}' must be an integer >= {minimum}, not {value!r}")
    return value


def _int_list(value: Any, key: str, minimum: int = 0) -> list[int]:
    vals = value if isinstance(value, list) else [value]
    if not vals or any(isinstance(v, bool) or not isinstance(v, int) or v < minimum for v in vals):
        raise ConfigError(f"config: '{key}' must be an integer >= {minimum} or a list of them")
    return vals


def load_config(path: str | Path) -> BatchConfig:
    """Parse and check a batch config; errors name the offending key."""
    p = Path(path)
    raw = check_keys(read_document(p, "config", "toml", ConfigError), _TOP, f"config {p.name}",
                     ("environments", "planners", "seeds", "teams"), ConfigError)
    base = p.parent
    if "base_dir" in raw:
        if not isinstance(raw["base_dir"], str) or not raw["base_dir"]:
            raise ConfigError("config: 'base_dir' must be a folder's path (a string)")
        base = p.parent / raw["base_dir"]
        if not base.is_dir():
            raise ConfigError(f"config: base_dir {raw['base_dir']} is not a folder (read from "
                              f"{p.parent})")
    first = _one_int(raw.get("first_seed", 0), "first_seed")
    seeds_raw = raw["seeds"]
    if isinstance(seeds_raw, list):
        if "first_seed" in raw:
            raise ConfigError("config: 'first_seed' shifts a count of seeds; with a list of "
                              "seeds leave it out")
        seeds = _int_list(seeds_raw, "seeds")
    else:
        count = _one_int(seeds_raw, "seeds", 1)
        if count > MAX_SEEDS:
            raise ConfigError(f"config: 'seeds' counts at most {MAX_SEEDS:,} seeds, not "
                              f"{count:,}")
        seeds = list(range(first, first + count))
    if max(seeds) > MAX_SEED:
        raise ConfigError(f"config: seeds must be at most {MAX_SEED} (SUMO's --seed is a 32-bit "
                          f"integer); {max(seeds)} is not")
    planners = raw["planners"]
    if not isinstance(planners, list) or not planners or any(x not in PLANNERS for x in planners):
        raise ConfigError(f"config: 'planners' must be a list of {', '.join(PLANNERS)}")
    teams = raw["teams"]
    if (not isinstance(teams, list) or not teams
            or any(not isinstance(t, list) or len(t) != 2 for t in teams)):
        raise ConfigError("config: 'teams' must be a list of [ugvs, uavs] pairs")
    team_pairs = []
    for t in teams:
        u, m = _one_int(t[0], "teams", 1), _one_int(t[1], "teams", 0)
        team_pairs.append((u, m))
    rollouts = _int_list(raw.get("rollouts", 1000), "rollouts", 1)
    modes = raw.get("modes", ["graph"])
    modes = modes if isinstance(modes, list) else [modes]
    if not modes or any(m not in ("graph", "sumo") for m in modes):
        raise ConfigError("config: 'modes' must be a list of \"graph\" and/or \"sumo\"")
    top_k = _one_int(raw.get("top_k", 1), "top_k", 1)
    ratio = raw.get("uav_speed_ratio", 3.0)
    if (isinstance(ratio, bool) or not isinstance(ratio, (int, float)) or not math.isfinite(ratio)
            or ratio <= 0):
        raise ConfigError("config: 'uav_speed_ratio' must be a positive finite number")
    envs_raw = raw["environments"]
    if not isinstance(envs_raw, list) or not envs_raw:
        raise ConfigError("config: 'environments' must be a non-empty array of tables")
    envs: list[Env] = []
    for i, e in enumerate(envs_raw):
        check_keys(e, _ENV, f"config: environments[{i}]", error=ConfigError)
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
            vp = (base / value) if not Path(value).is_absolute() else Path(value)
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
        cap, hazard = e.get("max_uncertain"), e.get("hazard")
        if (cap is not None or hazard is not None) and kind != "osm":
            raise ConfigError(f"config: environments[{i}]: max_uncertain and hazard are for osm "
                              f"environments only")
        if cap is not None and (isinstance(cap, bool) or not isinstance(cap, int) or cap < 0):
            raise ConfigError(f"config: environments[{i}].max_uncertain must be a whole number >= 0")
        if hazard is not None:
            hp = (base / str(hazard)) if not Path(str(hazard)).is_absolute() else Path(str(hazard))
            if not hp.is_file():
                raise ConfigError(f"config: environments[{i}].hazard file not found: {hazard}")
            hazard = str(hp.resolve())
        envs.append(Env(label, kind, value, cap, hazard))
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
    keep = raw.get("keep_runs", False)
    if not isinstance(keep, bool):
        raise ConfigError("config: 'keep_runs' must be true or false")
    team = raw.get("team_planning", "decoupled")
    if team not in TEAM_MODES:
        raise ConfigError(f"config: 'team_planning' must be one of "
                          f"{', '.join(repr(m) for m in TEAM_MODES)}")
    settle = raw.get("settle", True)
    if not isinstance(settle, bool):
        raise ConfigError("config: 'settle' must be true or false")
    hold = raw.get("hold_cost", DEFAULT_HOLD_COST)
    if hold is False:
        hold = None  # UGVs never hold
    elif isinstance(hold, bool) or not isinstance(hold, int | float) or not hold >= 0 \
            or not math.isfinite(hold):
        raise ConfigError("config: 'hold_cost' must be a number >= 0 (metres per second held) "
                          "or false (UGVs never hold)")
    else:
        hold = float(hold)
    shuffle = raw.get("shuffle_outcomes", False)
    if not isinstance(shuffle, bool):
        raise ConfigError("config: 'shuffle_outcomes' must be true or false")
    if shuffle and keep:
        raise ConfigError("config: 'shuffle_outcomes' reproduces batch rows; with 'keep_runs' "
                          "the kept `cosim run` folders would not (set one of them false)")
    widen = raw.get("uav_widening")
    if widen is not None and (isinstance(widen, bool) or not isinstance(widen, int | float)
                              or not widen >= 0 or not math.isfinite(widen)):
        raise ConfigError("config: 'uav_widening' must be a number >= 0 (0: the pruned "
                          "planners keep their top_k)")
    order = raw.get("iap_widening_order")
    if order is not None:
        try:
            iap_order_of(order)
        except InputError as exc:
            raise ConfigError(f"config: 'iap_widening_order': {exc}") from None
    return BatchConfig(name, seeds, planners, team_pairs, rollouts, modes, top_k,
                       Speeds(uav_ratio=float(ratio)), envs, keep, str(team), settle, hold,
                       shuffle, None if widen is None else float(widen), order)


#: where a batch keeps its SUMO runs' folders (``keep_runs``), inside the batch folder
KEPT_RUNS = "runs"


def kept_run_name(env: str, planner: str, ugvs: int, uavs: int, rollouts: int, seed: int) -> str:
    """The folder name of a kept SUMO run (one safe path component: labels and planners are)."""
    return f"{env}-{planner}-{ugvs}x{uavs}-r{rollouts}-s{seed}"


def expand(cfg: BatchConfig, out: Path) -> list[dict[str, Any]]:
    """Every run of the grid as a plain dict (the task sent to a worker).  Its paths (``cache``,
    ``keep_run``, an OSM district's net) are absolute: a worker in another working directory (a
    Ray worker) writes into the batch folder ``out`` all the same."""
    out = out.resolve()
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
                            keep = ""
                            if cfg.keep_runs and mode == "sumo":
                                keep = str(out / KEPT_RUNS / kept_run_name(
                                    env.label, planner, ugvs, m, rollouts, seed))
                            runs.append({"env": env.label, "mode": mode, "planner": planner,
                                         "ugvs": ugvs, "uavs": m, "rollouts": rollouts,
                                         "seed": seed, "env_kind": kind, "env_value": value,
                                         "top_k": cfg.top_k,
                                         "team_planning": cfg.team_planning,
                                         "settle": cfg.settle,
                                         "hold_cost": cfg.hold_cost,
                                         "shuffle_outcomes": cfg.shuffle_outcomes,
                                         "uav_widening": planner_widening(
                                             planner, cfg.uav_widening),
                                         "iap_widening_order": iap_order_of(cfg.iap_order),
                                         "uav_speed_ratio": cfg.speeds.uav_ratio,
                                         "cache": str(out / "nets"), "keep_run": keep})
    return runs


