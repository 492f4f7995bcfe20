"""The ``cosim`` command line: generate, sim, exact, net, run, import-osm, batch, report, train-gnn.

Bad input (:class:`sap.errors.InputError`, raised by every layer) ends with exit code 2 and one line
``cosim: error: ...`` on stderr, never a traceback; so does a file that cannot be read or written.
SIGINT and SIGTERM end a command with exit code 130 / 143 and one line; what it had completed stays,
what it had not is removed (run folders are staged, batch rows are flushed as runs end).
"""

from __future__ import annotations

import contextlib
import csv
import json
import logging
import math
import shlex
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click
import numpy as np
from tqdm import tqdm

from sapcosim.cosim.batch_config import MAX_SEED, load_config
from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.pipeline import execute, prepare_run
from sapcosim.cosim.rows import RESULT_COLUMNS, csv_row, result_row
from sapcosim.cosim.run_config import configuration_option
from sapcosim.cosim.run_config import save_configuration as save_configuration_file
from sapcosim.cosim.runner import (
    REPLAY_PAGE,
    MissionSpec,
    format_event,
    is_run_folder,
    prepare,
    run_mission,
)
from sapcosim.networks.generators import ENVIRONMENTS, generate
from sapcosim.networks.scenario_net import scenario_to_net
from sapcosim.networks.sumo_net import NetGraph, bundled_net
from sapcosim.sap.decision import Planner
from sapcosim.sap.errors import InputError
from sapcosim.sap.exact import exact_values
from sapcosim.sap.folders import FolderLock, check_claim, read_marker, safe_name, write_marker
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, TEAM_MODES, MCTSConfig
from sapcosim.sap.pruning import IAP_ORDERS, IAP_WIDENING_ORDER
from sapcosim.sap.registry import (
    PLANNERS,
    WIDENED,
    close_planner,
    make_planner,
    planner_widening,
    widening_record,
)
from sapcosim.sap.scenario import Scenario, load_scenario, save_scenario
from sapcosim.sap.speeds import Speeds
from sapcosim.sap.stats import mean_ci95

SEED = click.IntRange(min=0, max=MAX_SEED)
#: ``--force`` of the commands that write one file (``generate``, ``sim``, ``net``)
FORCE_FILE = click.option("--force", is_flag=True,
                          help="Replace an --out file that exists (it is refused otherwise).")


def _new_file(path: Path, force: bool, scenario: str | None = None,
              option: str = "--out") -> None:
    """Refuse (InputError) to write ``path`` where something is there already, unless ``force``
    (a folder, or the command's own input ``scenario``, always)."""
    if scenario is not None and path.resolve() == Path(scenario).resolve():
        raise InputError(f"{option} {path}: would write over the --scenario file")
    if path.is_dir():
        raise InputError(f"{option} {path}: is a folder")
    if path.exists() and not force:
        raise InputError(f"{option} {path}: exists (choose a new file, or give --force to "
                         f"replace it)")


def _writable_folder(folder: Path, option: str) -> None:
    """Refuse (InputError) a folder a command will write into at its end where it cannot: a file
    in its place, or one that exists but is not writable (a missing one is made then)."""
    for f in (folder, *folder.parents):
        if f.exists():
            if not f.is_dir():
                raise InputError(f"{option}: {f} is not a folder")
            try:  # (the nearest folder there: a file made in it and gone at once)
                with tempfile.TemporaryFile(dir=f):
                    pass
            except OSError as exc:
                raise InputError(f"{option}: cannot write in {f} ({exc.strerror or exc})") from None
            return


class FiniteFloat(click.FloatRange):
    """A :class:`click.FloatRange` that refuses ``nan`` and ``inf`` (Python's float() takes both,
    and neither is a speed, a cost or a widening)."""

    name = "float range"

    def convert(self, value: Any, param: click.Parameter | None,
                ctx: click.Context | None) -> Any:
        """The number, or click's usage error (exit 2) where it is out of range or not finite."""
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number.", param, ctx)
        return number

# the search options of ``cosim run`` and ``cosim sim`` (:func:`search_options`)
#: ``--uav-widening`` (its default: each planner's own)
UAV_WIDENING = click.option(
    "--uav-widening", type=FiniteFloat(min=0), default=None,
    help="Progressive widening of SAP-DAP / SAP-IAP / SAP-LIAP's drone choices: a choice visited "
         "n times in the search offers its 1 + floor(W sqrt(n)) best PBPs; 0 keeps their --top-k "
         "(the paper's pruning).  [default: "
         + ", ".join(f"{planner_widening(p):g} for {p.upper()}" for p in WIDENED) + "]")
#: ``--iap-widening-order`` (its default: :data:`sap.pruning.IAP_WIDENING_ORDER`)
IAP_WIDENING_ORDER_OPTION = click.option(
    "--iap-widening-order", type=click.IntRange(min(IAP_ORDERS), max(IAP_ORDERS)), default=None,
    help="The order widened SAP-IAP / SAP-LIAP offer their PBPs in: 2, those worth observing "
         "(v_I > 0) then the others, each nearest to the team first; 3, those worth observing "
         "by p(1 - p) v_c over the team's summed distance, then the others nearest first; 4, "
         "as 2 with 'worth observing' "
         "meaning p(1 - p) v_c at least a tenth of the best one's.  "
         f"[default: {IAP_WIDENING_ORDER}]")
JOBS = click.option(
    "--jobs", type=click.IntRange(min=1), default=None,
    help="Search a team's per-UGV trees (--team-planning decoupled, 2 or more UGVs) in N "
         "processes side by side, each tree on a stream of its own drawn from the seed: the "
         "same decisions for every N, not those of a run without --jobs (the trees in turn).  "
         "[default: in turn, one process]")
TEAM_PLANNING = click.option(
    "--team-planning", type=click.Choice(TEAM_MODES), default="decoupled",
    show_default=True,
    help="Several UGVs: one search tree per UGV (decoupled) or the paper's one tree "
         "over the team's joint actions (joint).")
SETTLE = click.option(
    "--settle/--no-settle", default=True, show_default=True,
    help="Stop a search once its decision is settled (no use of the remaining rollouts "
         "could change it); --no-settle runs every rollout, as runs before 2026-12-15 "
         "did.")
HOLD_COST = click.option(
    "--hold-cost", type=FiniteFloat(min=0), default=DEFAULT_HOLD_COST,
    show_default=True,
    help="A UGV may hold where it is until the next observation, each second held "
         "charged this many metres in the search (at the planners' scale, UGV at 1 m/s: "
         "1 weighs a second held as a second driven); a mission's cost stays the metres "
         "driven.")
NO_HOLD = click.option(
    "--no-hold", is_flag=True,
    help="UGVs never hold (the paper's model, the runs made before 2026-12-23).")


def search_options(command: Callable[..., None]) -> Callable[..., None]:
    """The search options ``cosim run`` and ``cosim sim`` share: ``--team-planning``,
    ``--settle``, ``--hold-cost``, ``--no-hold``, ``--uav-widening``,
    ``--iap-widening-order`` and ``--jobs``, in that order."""
    for option in reversed((TEAM_PLANNING, SETTLE, HOLD_COST, NO_HOLD, UAV_WIDENING,
                            IAP_WIDENING_ORDER_OPTION, JOBS)):
        command = option(command)
    return command


class Terminated(BaseException):
    """Raised in the main thread by SIGTERM, so that clean-up runs as for KeyboardInterrupt."""


def _on_sigterm(signum: int, frame: object) -> None:
    raise Terminated()


class Interrupted(BaseException):
    """Raised in the main thread by SIGINT (not a KeyboardInterrupt, which click answers with an
    empty line on stderr before the command's one line)."""


def _on_sigint(signum: int, frame: object) -> None:
    raise Interrupted()


class _EchoHandler(logging.Handler):
    """Log records of the ``cosim`` loggers as ``cosim: ...`` lines on the current stderr."""

    def emit(self, record: logging.LogRecord) -> None:
        click.echo(f"cosim: {record.getMessage()}", err=True)


def _setup_logging() -> None:
    """Diagnostics (the ``cosim`` loggers) go to stderr: warnings always, info with --verbose."""
    log = logging.getLogger("sapcosim")
    if not any(isinstance(h, _EchoHandler) for h in log.handlers):
        log.addHandler(_EchoHandler())
        log.propagate = False
    log.setLevel(logging.WARNING)


#: one row per trial: the run schema of :mod:`cosim.rows` after the trial's key; ``steps`` repeats
#: ``decisions`` (the name the design's contract gives it)
SIM_COLUMNS = ["trial", "seed", "scenario", "planner", "ugvs", "uavs", "rollouts", *RESULT_COLUMNS,
               "blocked_found", "steps"]


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="sap-cosim")
def cli() -> None:
    """sap-cosim: scout-assisted planning and SUMO co-simulation for disaster response."""


@cli.command("generate")
@click.argument("env", type=click.Choice(ENVIRONMENTS))
@click.option("--seed", type=SEED, default=0, show_default=True, help="Generator seed.")
@click.option("--ugvs", type=click.IntRange(min=1), default=1, show_default=True)
@click.option("--uavs", type=click.IntRange(min=0), default=1, show_default=True)
@click.option("--out", type=click.Path(dir_okay=False), required=True, help="Scenario JSON.")
@FORCE_FILE
def generate_cmd(env: str, seed: int, ugvs: int, uavs: int, out: str, force: bool) -> None:
    """Write one of the paper's environments as a scenario JSON file."""
    _new_file(Path(out), force)
    scn = generate(env, seed, ugvs, uavs)
    save_scenario(scn, out)
    click.echo(f"{scn.name}: {len(scn.node_ids)} vertices, {len(scn.edges)} roads, "
               f"{sum(e.p > 0 for e in scn.edges)} uncertain -> {out}", err=True)


def _scenario_from(scenario: str | None, env: str | None, env_seed: int, ugvs: int | None,
                   uavs: int | None) -> Scenario:
    if (scenario is None) == (env is None):
        raise InputError("give exactly one of --scenario FILE or --env NAME")
    if scenario is not None:
        scn = load_scenario(scenario)
        if ugvs is not None and ugvs != len(scn.ugvs):
            if ugvs > len(scn.ugvs):
                raise InputError(f"--ugvs {ugvs}: the scenario defines only {len(scn.ugvs)} UGVs")
            scn = scn.with_team(ugvs=scn.ugvs[:ugvs])
    else:
        assert env is not None
        scn = generate(env, env_seed, ugvs or 1, 1 if uavs is None else uavs)
    if uavs is not None and uavs != len(scn.uavs):
        starts = [scn.uavs[j] if j < len(scn.uavs) else scn.ugvs[j % len(scn.ugvs)][0]
                  for j in range(uavs)]
        scn = scn.with_team(uavs=starts)
    return scn


@cli.command("sim")
@click.option("--scenario", type=click.Path(dir_okay=False), default=None, help="Scenario JSON file.")
@click.option("--env", type=click.Choice(ENVIRONMENTS), default=None,
              help="Generate the scenario instead (seeded by --env-seed).")
@click.option("--env-seed", type=SEED, default=0, show_default=True)
@click.option("--planner", type=click.Choice(PLANNERS), default="ctp", show_default=True)
@click.option("--trials", type=click.IntRange(min=1), default=10, show_default=True)
@click.option("--seed", type=SEED, default=0, show_default=True,
              help="World seed: trial t of seed S is the same world for every planner.")
@click.option("--rollouts", type=click.IntRange(min=1), default=1000, show_default=True)
@click.option("--ugvs", type=click.IntRange(min=1), default=None,
              help="Use the first N UGVs of the scenario (or N UGVs with --env).")
@click.option("--uavs", type=click.IntRange(min=0), default=None, help="Number of UAVs.")
@click.option("--uav-speed-ratio", type=FiniteFloat(min=0, min_open=True), default=3.0,
              show_default=True, help="UAV speed as a multiple of the UGV speed.")
@click.option("--top-k", type=click.IntRange(min=1), default=1, show_default=True,
              help="UAV candidates kept per UAV by SAP-DAP / SAP-IAP / SAP-LIAP where they do "
                   "not widen (--uav-widening 0).")
@click.option("--max-depth", type=click.IntRange(min=1), default=25, show_default=True)
@click.option("--exploration", type=FiniteFloat(min=0), default=0.5, show_default=True,
              help="UCB constant as a fraction of the root cost-to-go.")
@search_options
@click.option("--out", type=click.Path(dir_okay=False), required=True,
              help="Results CSV (its configuration goes beside it, in <name>.config.json).")
@FORCE_FILE
def sim_cmd(scenario: str | None, env: str | None, env_seed: int, planner: str, trials: int,
            seed: int, rollouts: int, ugvs: int | None, uavs: int | None,
            uav_speed_ratio: float, top_k: int, max_depth: int, exploration: float,
            team_planning: str, settle: bool, hold_cost: float, no_hold: bool,
            uav_widening: float | None, iap_widening_order: int | None, jobs: int | None,
            out: str, force: bool) -> None:
    """Run a planner on the graph simulator (no SUMO) for several seeded trials."""
    out_path = Path(out)
    for path in (out_path, out_path.with_suffix(".config.json")):
        _new_file(path, force, scenario)
    hold = None if no_hold else hold_cost
    scn = _scenario_from(scenario, env, env_seed, ugvs, uavs)
    graph = build_graph(scn)
    speeds = Speeds(uav_ratio=uav_speed_ratio)
    cfg = MCTSConfig(rollouts=rollouts, max_depth=max_depth, exploration=exploration,
                     speeds=speeds, team=team_planning, settle=settle, hold_cost=hold,
                     uav_widening=uav_widening, iap_order=iap_widening_order)
    # (the clairvoyant bound is built again on each trial's own world below)
    pl = make_planner(planner, graph, scn.ugvs, cfg, top_k=top_k,
                      world=np.zeros(graph.n_pbps, dtype=bool), jobs=jobs)
    try:
        _sim_trials(pl, scn, graph, cfg, planner, trials, seed, rollouts, top_k, jobs,
                    scenario, env, env_seed, out)
    finally:
        close_planner(pl)


def _sim_trials(pl: Planner, scn: Scenario, graph: RoadGraph, cfg: MCTSConfig, planner: str,
                trials: int, seed: int, rollouts: int, top_k: int, jobs: int | None,
                scenario: str | None, env: str | None, env_seed: int, out: str) -> None:
    """`cosim sim`'s trials with the planner ``pl`` (its configuration file, its CSV rows)."""
    speeds, hold = cfg.speeds, cfg.hold_cost
    uav_widening, iap_widening_order = cfg.uav_widening, cfg.iap_order
    uav_speed_ratio, team_planning, settle = speeds.uav_ratio, cfg.team, cfg.settle
    max_depth, exploration = cfg.max_depth, cfg.exploration
    out_path = Path(out)
    if out_path.parent and not out_path.parent.exists():
        out_path.parent.mkdir(parents=True, exist_ok=True)
    config = {"command": "sim", "scenario": scn.to_dict(), "planner": planner, "trials": trials,
              "seed": seed, "rollouts": rollouts, "max_depth": max_depth,
              "exploration": exploration, "uav_speed_ratio": uav_speed_ratio, "top_k": top_k,
              "team_planning": team_planning, "settle": settle, "hold_cost": hold,
              **widening_record(planner, uav_widening, iap_widening_order),
              **({"jobs": jobs} if jobs is not None else {}),
              "scenario_file": scenario, "env": env, "env_seed": env_seed}
    if planner == "sap-liap":  # the predictor's weights decide its drone actions
        from sapcosim.sap.gnn.model import weights_record

        config["liap_weights"] = weights_record()
    # "complete" turns true once every trial has its row (a killed run's file says it has not)
    config_path = out_path.with_suffix(".config.json")
    config_path.write_text(json.dumps({**config, "complete": False}, indent=1) + "\n")
    costs: list[float] = []
    plan_times: list[float] = []
    reached = 0
    with out_path.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=SIM_COLUMNS, lineterminator="\n")
        writer.writeheader()
        fh.flush()
        bar = tqdm(range(trials), desc=f"{planner} on {scn.name}", unit="trial", file=sys.stderr,
                   disable=None)
        for t in bar:
            prep = prepare_run(graph, scn.ugvs, planner, len(scn.uavs), seed, t, scn.uavs)
            rng = np.random.default_rng([seed, t, 1])
            if planner == "clairvoyant":  # the bound reads each trial's own world
                pl = make_planner(planner, graph, scn.ugvs, world=prep.world)
            res = execute(prep, pl, rng, speeds)
            row = result_row(res)
            writer.writerow(csv_row({
                "trial": t, "seed": seed, "scenario": scn.name, "planner": planner,
                "ugvs": len(prep.team), "uavs": len(prep.uav_starts), "rollouts": rollouts,
                **row, "steps": row["decisions"]}))
            fh.flush()
            costs.append(row["cost"])
            plan_times += res.plan_times_s
            reached += row["reached"]
            m, _ = mean_ci95(costs)
            bar.set_postfix(mean_cost=f"{m:.1f}")
    config_path.write_text(json.dumps({**config, "complete": True}, indent=1) + "\n")
    m, ci = mean_ci95(costs)
    med = float(np.median(plan_times)) if plan_times else 0.0
    ci_text = f"{ci:.1f}" if np.isfinite(ci) else "n/a"
    click.echo(f"{planner} on {scn.name}: mean cost {m:.1f} m ± {ci_text} (95% CI, Student's t, "
               f"n={trials}), reached {reached}/{trials}, median decision {med:.3f} s -> {out}")


@cli.command("train-gnn")
@click.option("--seed", type=SEED, default=0, show_default=True)
@click.option("--examples", type=click.IntRange(min=10), default=24000, show_default=True)
@click.option("--epochs", type=click.IntRange(min=1), default=30, show_default=True)
@click.option("--minutes", type=FiniteFloat(min=0.1), default=20.0, show_default=True,
              help="Wall-time cap of the training loop.")
@click.option("--workers", type=click.IntRange(min=1), default=2, show_default=True)
@click.option("--data-dir", type=click.Path(file_okay=False), default="runs/gnn-data",
              show_default=True)
@click.option("--out", type=click.Path(dir_okay=False), default=None,
              help="Weights file (default: the package's shipped weights).")
@click.option("--force", is_flag=True,
              help="Use a --data-dir that train-gnn did not create (only its own files are "
                   "written), and replace an --out file that exists.")
@click.option("--osm-hazard-cities", is_flag=True,
              help="Add street networks of 100-600 junctions with the hazard of an OSM import "
                   "(as many as each street-network family).")
def train_gnn_cmd(seed: int, examples: int, epochs: int, minutes: float, workers: int,
                  data_dir: str, out: str | None, force: bool, osm_hazard_cities: bool) -> None:
    """Regenerate SAP-LIAP's training data and GNN weights from a seed."""
    # these need torch: imported only for this command
    from sapcosim.cosim.gnn_pipeline import train_gnn
    from sapcosim.sap.gnn.train import TrainConfig

    if out is not None:  # (the weights and their .json beside them; the default replaces the
        # shipped ones, as documented)
        if Path(out).suffix == ".json":
            raise InputError(f"--out {out}: the weights' metadata goes to the .json beside them; "
                             f"name the weights file (e.g. .pt)")
        for path in (Path(out), Path(out).with_suffix(".json")):
            _new_file(path, force)
        inside = Path(out).resolve().parent
        if inside == Path(data_dir).resolve() or Path(data_dir).resolve() in inside.parents:
            raise InputError(f"--out {out}: inside --data-dir {data_dir}, whose files (its "
                             f"shards.json among them) are train-gnn's data; put the weights "
                             f"elsewhere")
    from sapcosim.sap.gnn.model import WEIGHTS

    # (a folder the weights cannot go to was found after an hour of work)
    _writable_folder((Path(out) if out else WEIGHTS).parent, "--out")
    meta = train_gnn(seed, examples, Path(data_dir), Path(out) if out else None, workers,
                     TrainConfig(epochs=epochs, seconds=60.0 * minutes), force=force,
                     osm_hazard=osm_hazard_cities)
    click.echo(json.dumps(meta))


@cli.command("exact")
@click.option("--scenario", type=click.Path(dir_okay=False), required=True,
              help="Scenario JSON file (first UGV).")
def exact_cmd(scenario: str) -> None:
    """Print the exact CTP optimum and the clairvoyant bound of the first UGV as JSON."""
    scn = load_scenario(scenario)
    graph = build_graph(scn)
    t0 = time.perf_counter()
    vals = exact_values(graph, *scn.ugvs[0])
    out = {"scenario": scn.name, "exact_ctp": round(vals["exact_ctp"], 6),
           "clairvoyant": round(vals["clairvoyant"], 6),
           "seconds": round(time.perf_counter() - t0, 3)}
    click.echo(json.dumps(out))


@cli.command("net")
@click.option("--scenario", type=click.Path(dir_okay=False), default=None, help="Scenario JSON file.")
@click.option("--env", type=click.Choice(ENVIRONMENTS), default=None,
              help="Generate the scenario instead (seeded by --env-seed).")
@click.option("--env-seed", type=SEED, default=0, show_default=True)
@click.option("--ugvs", type=click.IntRange(min=1), default=None,
              help="UGVs whose starts and goals are kept as junction parameters.")
@click.option("--speed", type=FiniteFloat(min=0, min_open=True, max=1000.0), default=13.89,
              show_default=True, help="Lane speed limit (m/s).")
@click.option("--out", type=click.Path(dir_okay=False), required=True, help="Output .net.xml.")
@FORCE_FILE
def net_cmd(scenario: str | None, env: str | None, env_seed: int, ugvs: int | None, speed: float,
            out: str, force: bool) -> None:
    """Convert a scenario (or a generated environment) into a SUMO network with netconvert."""
    _new_file(Path(out), force, scenario)
    scn = _scenario_from(scenario, env, env_seed, ugvs, None)
    path = scenario_to_net(scn, out, speed=speed)
    click.echo(f"{scn.name}: {len(scn.node_ids)} junctions, {len(scn.edges)} roads, "
               f"{sum(e.p > 0 for e in scn.edges)} with pbp.p -> {path}", err=True)


@cli.command("run")
@configuration_option("cosim run")
@click.option("--save-configuration", type=click.Path(dir_okay=False), default=None,
              help="Write the options in effect to this new file (TOML; SUMO-style XML for "
                   "*.xml) and stop, as SUMO's --save-configuration.")
@click.option("--net", "net", type=click.Path(dir_okay=False), default=None,
              help="SUMO network (.net.xml or .net.xml.gz); default: the bundled river city "
                   "(bridges).")
@click.option("--env", type=click.Choice(ENVIRONMENTS), default=None,
              help="Use the bundled network of this environment instead of --net.")
@click.option("--planner", type=click.Choice(PLANNERS), default="sap-liap", show_default=True)
@click.option("--ugvs", type=click.IntRange(min=1), default=1, show_default=True)
@click.option("--uavs", type=click.IntRange(min=0), default=1, show_default=True)
@click.option("--seed", type=SEED, default=0, show_default=True,
              help="Seeds the hidden world, the team choice, the planner and SUMO.")
@click.option("--trial", type=click.IntRange(min=0), default=0, show_default=True,
              help="World index under the seed (trial t of `cosim sim` is the same world).")
@click.option("--starts", type=str, default=None, help="Comma-separated start junction ids.")
@click.option("--goals", type=str, default=None, help="Comma-separated goal junction ids.")
@click.option("--rollouts", type=click.IntRange(min=1), default=1000, show_default=True)
@click.option("--top-k", type=click.IntRange(min=1), default=1, show_default=True,
              help="UAV candidates kept per UAV by SAP-DAP / SAP-IAP / SAP-LIAP where they do "
                   "not widen (--uav-widening 0).")
@click.option("--max-depth", type=click.IntRange(min=1), default=25, show_default=True)
@click.option("--exploration", type=FiniteFloat(min=0), default=0.5, show_default=True)
@search_options
@click.option("--uav-speed-ratio", type=FiniteFloat(min=0, min_open=True), default=3.0,
              show_default=True, help="UAV speed / UGV maximum speed.")
@click.option("--ugv-speed", type=FiniteFloat(min=0, min_open=True), default=10.0,
              show_default=True, help="UGV maximum speed (m/s).")
@click.option("--step-length", type=FiniteFloat(min=0.01, max=5.0), default=0.25,
              show_default=True, help="SUMO step (s).")
@click.option("--background-vehicles", type=click.IntRange(min=0), default=0, show_default=True,
              help="Seeded random background trips (they avoid the closed roads; at most one "
                   "per 40 m of lane).")
@click.option("--out", type=click.Path(file_okay=False), default=None,
              help="Run folder (default runs/<net>-<planner>-s<seed>); new, empty or a run folder.")
@click.option("--force", is_flag=True,
              help="Write into an existing folder that is not a run folder (only the run's own "
                   "files are replaced).")
@click.option("--hazard", type=click.Path(dir_okay=False), default=None,
              help="Hazard tables (TOML, as for import-osm) applied to a network converted from "
                   "OSM: its roads' uncertainty from their OSM tags (road class, bridge, tunnel, "
                   "ford; water needs import-osm), replacing any pbp.p it has.")
@click.option("--routes", type=click.Path(dir_okay=False), multiple=True,
              help="A SUMO route file of background traffic of your own (repeat for more; with "
                   "or instead of --background-vehicles); it meets the closed roads as they are.")
@click.option("--sumo-args", type=str, default=None,
              help='More SUMO options, quoted as one: "--no-warnings false --lateral-resolution '
                   '0.8" (they replace the co-simulation\'s defaults they name).')
@click.option("--gui", is_flag=True, help="Watch the mission live in sumo-gui (needs a display).")
@click.option("--quiet", is_flag=True, help="No live status lines.")
@click.option("--verbose", is_flag=True,
              help="Also log the diagnostics: SUMO's command line, each decision's time.")
def run_cmd(save_configuration: str | None, net: str | None, env: str | None, planner: str,
            ugvs: int, uavs: int, seed: int, trial: int, starts: str | None, goals: str | None,
            rollouts: int, top_k: int, max_depth: int, exploration: float, team_planning: str,
            settle: bool, hold_cost: float, no_hold: bool, uav_speed_ratio: float, ugv_speed: float,
            step_length: float, background_vehicles: int, uav_widening: float | None,
            iap_widening_order: int | None, jobs: int | None, out: str | None,
            force: bool, hazard: str | None,
            routes: tuple[str, ...], sumo_args: str | None, gui: bool, quiet: bool,
            verbose: bool) -> None:
    """Run one SUMO co-simulated mission and write its run folder."""
    if save_configuration is not None:
        ctx = click.get_current_context()
        save_configuration_file(Path(save_configuration), dict(ctx.params), ctx.command)
        click.echo(f"configuration -> {save_configuration}", err=True)
        return
    if quiet and verbose:
        raise InputError("give at most one of --quiet and --verbose")
    if verbose:
        logging.getLogger("sapcosim").setLevel(logging.INFO)
    if net is not None and env is not None:
        raise InputError("give at most one of --net FILE or --env NAME")
    for rf in routes:
        if not Path(rf).is_file():
            raise InputError(f"--routes: no route file {rf}")
    try:
        extra = tuple(shlex.split(sumo_args or ""))
    except ValueError as exc:
        raise InputError(f"--sumo-args: {exc}") from None
    net_path = net if net is not None else str(bundled_net(env or "bridges"))
    stem = Path(net_path).name.removesuffix(".gz").removesuffix(".xml").removesuffix(".net")
    out_dir = Path(out) if out else Path("runs") / safe_name(f"{stem}-{planner}-s{seed}")
    check_claim(out_dir, "run", force=force, recognise=is_run_folder)  # before any work
    cosim_cfg = CosimConfig(speeds=Speeds(ugv_speed, uav_speed_ratio),
                            step_length_s=step_length, background_vehicles=background_vehicles,
                            route_files=tuple(str(Path(rf).resolve()) for rf in routes),
                            sumo_args=extra, gui=gui)
    spec = MissionSpec(net_path, planner, ugvs, uavs, seed, trial, starts, goals, rollouts, top_k,
                       max_depth, exploration, cosim_cfg, hazard, team_planning, settle,
                       None if no_hold else hold_cost, uav_widening, iap_widening_order, jobs)
    prep = prepare(spec)
    ids = prep.net.scenario.node_ids
    team = ", ".join(f"{ids[s]}->{ids[g]}" for s, g in prep.team)
    click.echo(f"{stem}: {len(ids)} junctions, {len(prep.net.roads)} roads, "
               f"{prep.net.graph.n_pbps} uncertain ({_hazard_why(prep.net.hazard, hazard)}"
               f"{_shared(prep.net)}); {planner} "
               f"with {len(prep.team)} UGV(s) [{team}] and {len(prep.uav_starts)} UAV(s); seed "
               f"{seed}", err=True)

    def live(ev: object) -> None:
        if not quiet:
            click.echo(format_event(ev), err=True)  # type: ignore[arg-type]

    res, summary = run_mission(spec, out_dir, prep, on_event=live, force=force)
    state = "reached" if res.reached else f"FAILED ({res.error})"
    click.echo(f"{planner} on {stem}: {state}; cost {summary['cost']:.1f} m "
               f"(per UGV {', '.join(f'{c:.1f}' for c in summary['cost_per_ugv'])}), mission "
               f"{summary['mission_time_s']:.1f} s, {summary['decisions']} decisions, plan "
               f"{summary['plan_time_total_s']:.2f} s, wall {summary['wall_s']:.2f} s, "
               f"{summary['blocked_found']} blocked found -> {out_dir}")
    click.echo(f"replay in a web browser: open {(out_dir / REPLAY_PAGE).resolve()}")
    if not res.reached:
        raise click.exceptions.Exit(1)


def _hazard_why(hazard: str, tables: str | None = None) -> str:
    """Why the network's roads are uncertain, for the status line of ``cosim run``."""
    if tables is not None:
        return f"hazard tables {Path(tables).name} on the network's OSM tags"
    return "the network's pbp.p" if hazard == "net" else hazard


def _shared(ng: NetGraph) -> str:
    """How many hazards the uncertain roads make, where carriageways share one."""
    g = ng.graph
    return f"; {g.n_groups} hazards, divided roads as one" if g.grouped else ""


@cli.command("import-osm")
@click.argument("osm_file", type=click.Path(dir_okay=False))
@click.option("--out", type=click.Path(file_okay=False), required=True,
              help="Output folder: new, empty or an earlier import (others need --force); its "
                   "files are replaced only once the import is complete.")
@click.option("--hazard", type=click.Path(dir_okay=False), default=None,
              help="TOML file overriding the hazard tables.")
@click.option("--max-uncertain", type=click.IntRange(min=0), default=None,
              help="Keep only the K most hazardous roads uncertain (default: every road with "
                   "p >= min_p, one-way roads too).")
@click.option("--force", is_flag=True,
              help="Write into an existing folder that import-osm did not create (only the "
                   "import's own files are replaced).")
def import_osm_cmd(osm_file: str, out: str, hazard: str | None, max_uncertain: int | None,
                   force: bool) -> None:
    """Import an OSM extract (.osm, .osm.gz, .osm.pbf) as a SUMO network ready for `cosim run`."""
    from sapcosim.osm_import.importer import import_osm

    meta = import_osm(osm_file, out, hazard, max_uncertain, force=force)
    click.echo(f"{Path(osm_file).name}: {meta['junctions']} junctions, {meta['roads']} roads "
               f"({meta['one_way_roads']} one-way), {meta['uncertain_roads']} uncertain "
               f"({meta['divided_roads']} divided roads: {meta['hazards']} hazards), "
               f"{meta['total_s']:.1f} s -> {Path(out) / 'district.net.xml'} "
               f"(map data {meta['attribution']})")


def _names(text: str | None) -> list[str] | None:
    """A comma-separated option's names (None where it was not given)."""
    return [n.strip() for n in text.split(",") if n.strip()] if text else None


@cli.command("batch")
@click.argument("config", type=click.Path(dir_okay=False))
@click.option("--out", type=click.Path(file_okay=False), default=None,
              help="Batch folder (default runs/batch-<config name>).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Processes of the local executor (default: number of cores).")
@click.option("--executor", type=click.Choice(["local", "ray"]), default="local", show_default=True)
@click.option("--address", type=str, default=None, help="Ray cluster address (default: local).")
@click.option("--no-report", is_flag=True, help="Do not rebuild the reports at the end.")
@click.option("--seeds", "max_seeds", type=click.IntRange(min=1), default=None,
              help="Run only the config's first N seeds (grow a study in steps; a later run "
                   "with more, or without the option, continues).")
@click.option("--only-planners", type=str, default=None,
              help="Comma-separated planners of the config to run this time (the others stay "
                   "for a later run).")
@click.option("--only-envs", type=str, default=None,
              help="Comma-separated environment labels of the config to run this time (the "
                   "others stay for a later run).")
@click.option("--no-retry-errors", is_flag=True,
              help="Keep the rows of runs that ended in a fault (default: run them again; a run whose "
                   "planner trapped a UGV is an outcome and is kept either way).")
@click.option("--force", is_flag=True,
              help="Use an existing folder that is not a batch folder (only the batch's own files "
                   "are written).")
def batch_cmd(config: str, out: str | None, workers: int | None, executor: str,
              address: str | None, no_report: bool, max_seeds: int | None,
              only_planners: str | None, only_envs: str | None, no_retry_errors: bool,
              force: bool) -> None:
    """Run a seeded experiment grid into results.csv (resumable), then build the reports."""
    # (the batch and report machinery, pandas and plots among it, imported by the commands that
    # use them: `cosim run` and `cosim sim` start without them)
    from sapcosim.cosim.batch import mark_batch, run_batch
    from sapcosim.cosim.index_page import INDEX_PAGE
    from sapcosim.cosim.maps import hazard_maps
    from sapcosim.cosim.report import build_report

    cfg = load_config(config)
    out_dir = Path(out) if out else Path("runs") / f"batch-{cfg.name}"
    ran, skipped = run_batch(config, out_dir, workers, executor, address, max_seeds=max_seeds,
                             only_planners=_names(only_planners),
                             retry_errors=not no_retry_errors, force=force,
                             only_envs=_names(only_envs), mark=False)
    msg = f"batch {cfg.name}: {ran} runs done, {skipped} already there -> {out_dir / 'results.csv'}"
    with FolderLock(out_dir, f"cosim batch {cfg.name} (reports)"):
        if not no_report:
            maps = hazard_maps(cfg, out_dir)  # (before the report: its index.html shows them)
            summary = build_report(out_dir)
            msg += f"; {len(summary)} cells in summary.csv, table.md"
            if maps:
                msg += f", {len(maps)} hazard map{'s' if len(maps) > 1 else ''}"
            msg += f"; open {(out_dir / INDEX_PAGE).resolve()}"
        missing = mark_batch(cfg, out_dir)
        if missing:
            msg += f"; {missing} runs of the grid still to run"
    click.echo(msg)


@cli.command("report")
@click.argument("batch_dir", type=click.Path(file_okay=False))
@click.option("--force", is_flag=True,
              help="Write the reports into a folder that `cosim batch` did not make (only the "
                   "report's own files are written).")
def report_cmd(batch_dir: str, force: bool) -> None:
    """Rebuild summary.csv, table.md and the plots of a batch folder from its results.csv."""
    from sapcosim.cosim.batch import batch_outputs, is_batch_folder
    from sapcosim.cosim.index_page import INDEX_PAGE
    from sapcosim.cosim.report import build_report

    folder = Path(batch_dir)
    marker = read_marker(folder) if folder.is_dir() else None
    if (folder.is_dir() and not force and not is_batch_folder(folder)
            and (marker is None or marker.get("command") != "batch")):
        raise InputError(f"{folder}: not a folder of `cosim batch` (no marker of it, and no "
                         f"config.toml beside results.csv); give --force to write the reports "
                         f"into it")
    with FolderLock(folder, "cosim report") if folder.is_dir() else contextlib.nullcontext():
        summary = build_report(batch_dir)
        if marker is not None and marker.get("command") == "batch" and \
                marker.get("state") == "complete":  # (its list takes in the reports)
            write_marker(folder, "batch", "complete", batch_outputs(folder))
    click.echo(f"{len(summary)} cells -> {Path(batch_dir) / 'summary.csv'}, table.md, plots; "
               f"open {(Path(batch_dir) / INDEX_PAGE).resolve()}")


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _os_error(exc: OSError) -> str:
    where = f"{exc.filename}: " if exc.filename else ""
    return f"{where}{exc.strerror or exc}"


#: what click raises for `cosim` alone (its own class from click 8.2 on; a plain usage error before)
NO_ARGS_IS_HELP: type[click.UsageError] | tuple[()] = getattr(click.exceptions,
                                                              "NoArgsIsHelpError", ())


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``cosim`` console script (the one place that turns errors into exits)."""
    _setup_logging()
    previous = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    in_main = _is_main_thread()
    if in_main:  # (SIGINT too: a shell's background job would otherwise inherit it ignored)
        signal.signal(signal.SIGTERM, _on_sigterm)
        signal.signal(signal.SIGINT, _on_sigint)
    try:
        rv = cli.main(args=argv, prog_name="cosim", standalone_mode=False)
    except click.exceptions.Exit as exc:
        return int(exc.exit_code)
    except (click.exceptions.Abort, KeyboardInterrupt, Interrupted):
        click.echo("cosim: interrupted (SIGINT); completed results were kept", err=True)
        return 130
    except Terminated:
        click.echo("cosim: terminated (SIGTERM); completed results were kept", err=True)
        return 143
    except NO_ARGS_IS_HELP as exc:  # `cosim` alone: its help, as click prints it
        click.echo(exc.ctx.get_help() if exc.ctx is not None else exc.format_message(), err=True)
        return 2
    except click.ClickException as exc:
        click.echo(f"cosim: error: {_one_line(exc.format_message())}", err=True)
        return 2
    except InputError as exc:
        click.echo(f"cosim: error: {_one_line(str(exc))}", err=True)
        return 2
    except OSError as exc:  # a file that cannot be read or written (permissions, full disk...)
        click.echo(f"cosim: error: {_one_line(_os_error(exc))}", err=True)
        return 2
    finally:
        if in_main:
            signal.signal(signal.SIGTERM, previous[0])
            signal.signal(signal.SIGINT, previous[1])
    return int(rv) if isinstance(rv, int) else 0


def _is_main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


if __name__ == "__main__":
    sys.exit(main())
