"""A decoupled team's per-UGV trees searched in worker processes (:mod:`sap.parallel`): the same
decisions for any number of jobs, the workers' failures surfaced, and ``--jobs`` on the CLI."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.decoupled import sub_state
from sapcosim.sap.errors import InputError
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.parallel import PlannerRecipe, TreeWorkers, check_jobs, tree_seeds
from sapcosim.sap.planners import SAPPlanner
from sapcosim.sap.registry import close_planner, make_planner
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.worlds import trial_world


def _mission(env: str, planner: str, ugvs: int, uavs: int, jobs: int | None,
             seed: int = 0) -> Any:
    scn = generate(env, seed, ugvs, max(uavs, 1))
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, seed, 0)
    pl = make_planner(planner, g, scn.ugvs, MCTSConfig(rollouts=60), jobs=jobs)
    try:
        return run_trial(g, pl, world, scn.ugvs, scn.uavs[:uavs], np.random.default_rng(seed))
    finally:
        close_planner(pl)


@pytest.mark.parametrize("planner,ugvs,uavs", [("sap-dap", 3, 2), ("sap-liap", 2, 1),
                                               ("ctp", 2, 0)])
def test_any_number_of_jobs_makes_the_same_mission(planner: str, ugvs: int, uavs: int) -> None:
    """Each tree draws from its own seeded stream: one job (the trees in turn, here) and two
    (worker processes) make the same decisions, mission for mission."""
    one = _mission("bridges", planner, ugvs, uavs, jobs=1)
    two = _mission("bridges", planner, ugvs, uavs, jobs=2)
    assert one.reached and two.reached
    assert (one.cost_per_ugv, one.decisions) == (two.cost_per_ugv, two.decisions)


def test_a_single_ugv_is_searched_as_without_jobs() -> None:
    """One UGV has one tree: ``jobs`` changes nothing, not even the random stream."""
    plain = _mission("islands", "sap-dap", 1, 1, jobs=None)
    jobs = _mission("islands", "sap-dap", 1, 1, jobs=2)
    assert (plain.cost_per_ugv, plain.decisions) == (jobs.cost_per_ugv, jobs.decisions)
    # nor is a process started for it, or for a joint tree
    scn = generate("islands", 0, 2, 1)
    g = build_graph(scn)
    for team, cfg in (([scn.ugvs[0]], MCTSConfig()), (scn.ugvs, MCTSConfig(team="joint"))):
        pl = make_planner("sap-dap", g, team, cfg, jobs=2)
        assert getattr(pl, "workers", None) is None


def test_one_job_searches_the_planners_own_trees_on_streams_of_their_own() -> None:
    """``jobs = 1``: no process is started, the planner's trees search, and each tree's stream
    is the seed :func:`tree_seeds` drew for it from the decision's generator."""
    scn = generate("random", 1, 2, 1)
    g = build_graph(scn)
    pl = SAPPlanner(g, MCTSConfig(rollouts=40), "dap")
    pl.use_jobs(1)
    state = initial_state(g, scn.ugvs, scn.uavs)
    dec = pl.decide(state, np.random.default_rng(5))
    assert pl.workers is not None and not pl.workers._procs
    assert set(pl.team.trees) == {0, 1}
    # each tree searched from default_rng(its seed), with the team's other UGV for DAP
    seeds = tree_seeds(np.random.default_rng(5), 2)
    fresh = SAPPlanner(g, MCTSConfig(rollouts=40), "dap")
    fresh.tree_decision()
    for i in (0, 1):
        fresh.tree_context(None, [state.ugv_pos[j] if j != i else None for j in (0, 1)])
        own = fresh.team.plan_one(i, sub_state(state, i), np.random.default_rng(seeds[i]))
        assert own.route == dec.ugv_routes[i]


def test_sap_iap_on_a_city_estimates_over_each_workers_particles() -> None:
    """SAP-IAP with ``iap_particles`` (a city graph): each worker's tree draws its particles and
    estimates its UGV's value change over them, then searches them; the same as one job."""
    from tests.test_city_scale import _one_way_city

    g, goal = _one_way_city()
    far = np.argsort(np.hypot(*(g.xy[:g.n_vertices] - g.xy[goal]).T))
    team = [(int(far[-1]), goal), (int(far[-2]), goal)]
    world = trial_world(g, team, 0, 0)
    runs = []
    for jobs in (1, 2):
        pl = SAPPlanner(g, MCTSConfig(rollouts=40), "iap", iap_particles=30)
        pl.use_jobs(jobs)
        assert pl._on_particles()
        try:
            runs.append(run_trial(g, pl, world, team, [team[0][0]], np.random.default_rng(2),
                                  max_decisions=6))
        finally:
            pl.close()
    assert runs[0].decisions == runs[1].decisions > 0
    assert runs[0].cost_per_ugv == runs[1].cost_per_ugv


def test_a_worker_that_fails_is_reported_and_the_workers_stop() -> None:
    """A worker whose replica cannot be built answers with its traceback: the planner raises,
    and no worker is left running."""
    scn = generate("bridges", 0, 2, 1)
    g = build_graph(scn)
    workers = TreeWorkers(PlannerRecipe("sap", g, MCTSConfig(rollouts=20), pruning="bogus"), 2,
                          SAPPlanner(g, MCTSConfig(rollouts=20), "dap"))
    state = initial_state(g, scn.ugvs, scn.uavs)
    with pytest.raises(RuntimeError, match="unknown pruning 'bogus'"):
        workers.plan(state, [], None)
    assert not workers._procs and not workers._conns


@pytest.mark.parametrize("bad", [0, -1, True, 2.0, "2"])
def test_jobs_must_be_a_whole_number_of_at_least_one(bad: Any) -> None:
    with pytest.raises(InputError, match="jobs must be a whole number >= 1"):
        check_jobs(bad)
    g = build_graph(generate("bridges", 0, 2, 1))
    with pytest.raises(InputError, match="jobs"):
        make_planner("sap-dap", g, [(0, 1), (0, 1)], jobs=bad)
    assert check_jobs(None) is None and check_jobs(3) == 3


def test_cosim_sim_takes_jobs_and_records_them(tmp_path: Path, capsys: Any) -> None:
    from sapcosim.cosim.cli import main

    rows = []
    for jobs in ("1", "2"):
        out = tmp_path / f"sim{jobs}.csv"
        assert main(["sim", "--env", "random", "--planner", "sap-dap", "--ugvs", "2",
                     "--trials", "1", "--rollouts", "40", "--jobs", jobs, "--out", str(out)]) == 0
        assert json.loads(out.with_suffix(".config.json").read_text())["jobs"] == int(jobs)
        rows.append(out.read_text().splitlines()[1].split(",")[:9])
    assert rows[0] == rows[1]
    capsys.readouterr()
    assert main(["sim", "--env", "random", "--jobs", "0", "--out", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err
    assert "--jobs" in err and len(err.strip().splitlines()) == 1


def test_a_run_folder_records_jobs_and_reruns_with_them() -> None:
    from sapcosim.cosim.runner import MissionSpec, _rerun_command

    cmd = _rerun_command(MissionSpec("city.net.xml", "sap-liap", ugvs=3, jobs=2)).split()
    assert cmd[cmd.index("--jobs") + 1] == "2"
    assert "--jobs" not in _rerun_command(MissionSpec("city.net.xml", "sap-liap", ugvs=3))


def test_a_worker_killed_between_decisions_fails_the_next_one_clearly() -> None:
    """A worker that dies (killed, out of memory) fails the next decision with one clear error,
    and the other workers are stopped with it."""
    import os
    import signal

    scn = generate("bridges", 0, 2, 1)
    g = build_graph(scn)
    pl = make_planner("sap-dap", g, scn.ugvs, MCTSConfig(rollouts=20), jobs=2)
    workers = pl.workers  # type: ignore[attr-defined]
    assert workers is not None and len(workers._procs) == 2
    victim = workers._procs[1]
    os.kill(victim.pid, signal.SIGKILL)
    victim.join(timeout=10)
    with pytest.raises(RuntimeError, match="a planning worker stopped without answering"):
        pl.decide(initial_state(g, scn.ugvs, scn.uavs), np.random.default_rng(0))
    assert not workers._procs


def test_a_worker_that_dies_while_searching_fails_the_decision_clearly() -> None:
    import os
    import signal
    import threading

    scn = generate("islands", 0, 2, 1)
    g = build_graph(scn)
    pl = make_planner("sap-dap", g, scn.ugvs, MCTSConfig(rollouts=10**6, settle=False), jobs=2)
    workers = pl.workers  # type: ignore[attr-defined]
    victim = workers._procs[0]
    timer = threading.Timer(1.0, os.kill, (victim.pid, signal.SIGKILL))
    timer.start()
    try:
        with pytest.raises(RuntimeError, match="a planning worker stopped without answering"):
            pl.decide(initial_state(g, scn.ugvs, scn.uavs), np.random.default_rng(0))
    finally:
        timer.cancel()
        close_planner(pl)
    assert not workers._procs


def test_a_setting_changed_after_the_jobs_reaches_the_workers() -> None:
    """SAP-IAP's ``iap_particles`` set after :meth:`use_jobs`: the replicas are built again with
    it (they would otherwise estimate a value change of nothing), and 1 and 2 jobs agree."""
    from tests.test_city_scale import _one_way_city

    g, goal = _one_way_city()
    far = np.argsort(np.hypot(*(g.xy[:g.n_vertices] - g.xy[goal]).T))
    team = [(int(far[-1]), goal), (int(far[-2]), goal)]
    state = initial_state(g, team, [team[0][0]])
    routes = []
    for jobs in (1, 2):
        pl = SAPPlanner(g, MCTSConfig(rollouts=40), "iap")
        pl.use_jobs(jobs)
        pl.iap_particles = 30
        try:
            dec = pl.decide(state, np.random.default_rng(4))
            assert pl._vc is not None and float(np.abs(pl._vc).sum()) > 0.0
            assert pl.workers is not None and pl.workers.recipe.iap_particles == 30
            routes.append((dec.ugv_routes, dec.uav_targets))
        finally:
            pl.close()
    assert routes[0] == routes[1]


def test_starting_workers_leaves_the_programs_main_module_as_it_was() -> None:
    """The workers are spawned with ``__main__``'s origin hidden (they do not import the program
    again); it is put back at once."""
    import sys

    main = sys.modules["__main__"].__dict__
    before = {k: main.get(k) for k in ("__spec__", "__file__")}
    had = {k for k in ("__spec__", "__file__") if k in main}
    scn = generate("bridges", 0, 2, 1)
    pl = make_planner("ctp", build_graph(scn), scn.ugvs, MCTSConfig(rollouts=20), jobs=2)
    try:
        assert pl.workers is not None and len(pl.workers._procs) == 2  # type: ignore[attr-defined]
    finally:
        close_planner(pl)
    assert {k: main.get(k) for k in ("__spec__", "__file__")} == before
    assert {k for k in ("__spec__", "__file__") if k in main} == had


def test_a_sumo_mission_with_jobs_is_the_same_for_one_job_and_two(tmp_path: Path) -> None:
    """In the co-simulation (libsumo in this process, the workers spawned beside it): 1 and 2
    jobs drive the same mission, and the run folder records the jobs."""
    from sapcosim.cosim.runner import MissionSpec, run_mission
    from sapcosim.networks.sumo_net import bundled_net

    runs = []
    for jobs in (1, 2):
        spec = MissionSpec(str(bundled_net("bridges")), "sap-dap", ugvs=2, uavs=1, seed=1,
                           rollouts=40, jobs=jobs)
        _, summary = run_mission(spec, tmp_path / f"run{jobs}")
        assert summary["reached"], summary["error"]
        assert json.loads((tmp_path / f"run{jobs}" / "config.json").read_text())["jobs"] == jobs
        runs.append((summary["cost_per_ugv"], summary["decisions"]))
    assert runs[0] == runs[1]


def test_the_python_api_takes_jobs() -> None:
    """``Problem.simulate(..., jobs=N)``: the same mission for 1 job and 2, workers stopped."""
    import networkx as nx

    from sapcosim import sap

    G = nx.grid_2d_graph(4, 4)
    for u, v in G.edges:
        G.edges[u, v]["p"] = 0.3 if (u[0] + v[1]) % 2 else 0.0
    for n in G.nodes:
        G.nodes[n]["x"], G.nodes[n]["y"] = 100.0 * n[0], 100.0 * n[1]
    problem = sap.Problem.from_networkx(G, ugvs=[((0, 0), (3, 3)), ((3, 0), (0, 3))],
                                        uavs=[(0, 0)])
    one = problem.simulate("sap-dap", seed=2, rollouts=40, jobs=1)
    two = problem.simulate("sap-dap", seed=2, rollouts=40, jobs=2)
    assert one.reached and (one.cost_per_ugv, one.decisions) == (two.cost_per_ugv, two.decisions)
