"""Progressive widening of the UAVs' choices (``MCTSConfig.uav_widening``): a pruned planner ranks
every unknown PBP and the tree opens them best first as a choice's visits grow."""

import itertools
import math
from types import SimpleNamespace

import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS, _Choice
from sapcosim.sap.planners import SAPPlanner
from sapcosim.sap.pruning import DEFAULT_WIDENING, dap_scores, top_k
from sapcosim.sap.status import UNKNOWN


def _uav_choice(widening: float, rollouts: int) -> tuple[_Choice, list[int]]:
    """The root UAV choice of a one-UGV, one-UAV search whose candidates are every unknown PBP in
    reverse index order (any fixed order: the tree must keep it)."""
    scn = generate("islands", 2, 1, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    order = [int(k) for k in np.flatnonzero(st.status == UNKNOWN)][::-1]

    def candidates(state, uav, taken):  # the unknown PBPs of the node, in the fixed order
        return [k for k in order if state.status[k] == UNKNOWN and k not in taken]

    tree = TeamMCTS(g, MCTSConfig(rollouts=rollouts, settle=False, uav_widening=widening),
                    candidates)
    tree.plan(st, np.random.default_rng(4))
    first = tree.last_root.first_choice
    assert first is not None and first.level == 0
    return first, order


@pytest.mark.parametrize(("widening", "rollouts"), [(0.25, 200), (0.5, 300), (2.0, 60)])
def test_a_uav_choice_opens_its_candidates_best_first_as_its_visits_grow(widening, rollouts):
    choice, order = _uav_choice(widening, rollouts)
    assert choice.actions == order and choice.visits == rollouts
    # the width is checked before each rollout's step through the choice (then visits - 1)
    width = min(len(order), 1 + int(widening * math.sqrt(rollouts - 1)))
    assert choice.width == width
    assert all(n > 0 for n in choice.n[:width]) and all(n == 0 for n in choice.n[width:])
    assert sum(choice.n) == rollouts


def test_without_widening_every_candidate_is_tried():
    choice, order = _uav_choice(0.0, 200)
    assert choice.width is None and sorted(choice.actions) == sorted(order)
    assert all(n > 0 for n in choice.n)


def test_a_pruned_planner_with_widening_ranks_every_unknown_pbp():
    scn = generate("bridges", 3, 1, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    unknown = int(np.count_nonzero(st.status == UNKNOWN))
    wide = SAPPlanner(g, MCTSConfig(rollouts=50, uav_widening=0.5), "dap")
    ranked = wide._candidates(st, 0, frozenset())
    assert ranked == top_k(dap_scores(g, st), st.status, frozenset(), unknown)
    assert len(ranked) == unknown > 1
    assert ranked[:1] == SAPPlanner(g, MCTSConfig(rollouts=50, uav_widening=0.0), "dap")._candidates(
        st, 0, frozenset())


@pytest.mark.parametrize("pruning", ["iap", "liap"])
def test_iap_widens_along_the_pbps_worth_observing_nearest_to_the_team_first(pruning):
    """SAP-IAP and SAP-LIAP with widening: the PBPs whose Eq. 11 priority is above 0, then the
    others (which no UGV's value depends on), each in DAP's order (nearest to the team first,
    where the UGVs are now, however far they are from where the value change was estimated)."""
    from sapcosim.sap.pruning import flight_distance, iap_scores, team_value_change
    from sapcosim.sap.status import at_node

    scn = generate("islands", 1, 1, 1)  # (4 of its 45 PBPs are on no route to the goal)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    cfg = MCTSConfig(rollouts=50, uav_widening=0.5)
    pl = SAPPlanner(g, cfg, "iap", iap_samples=300)
    if pruning == "liap":  # (its value change from a predictor: here the same numbers)
        pl.pruning = "liap"
    pl._vc = team_value_change(g, st, np.random.default_rng(1), 300, pl.mcts.paths)
    score = iap_scores(g, st, 0, pl._vc, cfg.speeds.uav_mps, flight_distance(g, st, 0))
    unknown = int(np.count_nonzero(st.status == UNKNOWN))
    worth = int(np.count_nonzero(score > 0))
    moved = st.copy()
    moved.ugv_pos[0] = at_node(scn.ugvs[0][1])  # (the value change stays the root's)
    orders = []
    for state in (st, moved):
        near = top_k(dap_scores(g, state), state.status, frozenset(), unknown)
        orders.append(near)
        got = pl._candidates(state, 0, frozenset())
        assert got == [k for k in near if score[k] > 0] + [k for k in near if score[k] == 0]
        assert 1 < worth < unknown == len(got) and all(score[k] > 0 for k in got[:worth])
    assert orders[0] != orders[1]
    # PBPs another UAV flies to are not offered
    assert got[0] not in pl._candidates(moved, 0, frozenset({got[0]}))


@pytest.mark.parametrize(("pruning", "widening"), [("dap", 0.5), ("dap", 0.0), ("iap", 0.5)])
def test_every_uav_of_a_node_is_offered_one_ranking_less_what_the_others_took(pruning, widening):
    """The pruned planners rank the PBPs once per tree node for the whole fleet (the order is not
    a UAV's own): each UAV, wherever it flies from, gets what the direct definition gives it,
    Eq. 7's top-k among the unknown PBPs no other UAV took (widened: all of them; SAP-IAP's
    worth observing first), in memo order or not."""
    from sapcosim.sap.pruning import team_value_change
    from sapcosim.sap.status import OPEN

    scn = generate("random", 4, 2, 5)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    st.status[:6] = OPEN  # (a belief with some PBPs known)
    st.uav_xy = [(float(x), float(y)) for x, y in np.random.default_rng(0).uniform(0, 100, (5, 2))]
    cfg = MCTSConfig(rollouts=50, uav_widening=widening)
    pl = SAPPlanner(g, cfg, pruning, top_k=2, iap_samples=200)
    pl._vc = team_value_change(g, st, np.random.default_rng(1), 200, pl.mcts.paths)
    near = dap_scores(g, st)
    info = g.pbp_p * (1.0 - g.pbp_p) * pl._vc
    takens = [frozenset(), frozenset({7}), frozenset({7, 9, 12}), frozenset({8, 20})]
    for uav, taken in itertools.product([3, 0, 4], takens):
        free = [k for k in range(g.n_pbps) if st.status[k] == UNKNOWN and k not in taken]
        if pruning == "dap":
            want = sorted(free, key=lambda k: (-near[k], k))
        else:
            want = sorted(free, key=lambda k: (not info[k] > 0, -near[k], k))
        assert pl._candidates(st, uav, taken) == (want if widening else want[:2])


def test_iap_order_3_widens_along_the_size_of_the_information_where_the_team_is():
    """Order 3: the PBPs worth observing by ``p (1 - p) v_c`` times Eq. 7's score (their
    information's size where the UGVs are, not the UAV's flight time), then the others nearest
    to the team first; the same set of PBPs worth observing as order 2, in another order."""
    from sapcosim.sap.pruning import flight_distance, iap_scores, team_value_change

    scn = generate("islands", 1, 1, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    cfg = MCTSConfig(rollouts=50, uav_widening=0.5)
    pl = SAPPlanner(g, cfg, "iap", iap_samples=300)
    pl._vc = team_value_change(g, st, np.random.default_rng(1), 300, pl.mcts.paths)
    score = iap_scores(g, st, 0, pl._vc, cfg.speeds.uav_mps, flight_distance(g, st, 0))
    unknown = int(np.count_nonzero(st.status == UNKNOWN))
    order2 = pl._candidates(st, 0, frozenset())
    pl.iap_order, pl._wide_memo = 3, {}
    got = pl._candidates(st, 0, frozenset())
    near = dap_scores(g, st)
    p = g.pbp_p
    gain = p * (1.0 - p) * pl._vc * near
    worth = [k for k in got if score[k] > 0]
    assert got[:len(worth)] == worth and set(worth) == set(order2[:len(worth)])
    assert all(gain[a] > gain[b] or (gain[a] == gain[b] and near[a] >= near[b])
               for a, b in itertools.pairwise(worth))
    rest = top_k(near, st.status, frozenset(worth), unknown)
    assert got[len(worth):] == rest and len(got) == unknown
    assert got != order2


def test_iap_order_4_offers_first_the_pbps_worth_a_share_of_the_best_nearest_first():
    """Order 4: where every unknown PBP has some value (two UGVs at the start), order 2 is DAP's
    own order; order 4 offers first those whose ``p (1 - p) v_c`` is at least
    ``IAP_WORTH_SHARE`` of the largest, then the others, each nearest to the team first."""
    from sapcosim.sap.pruning import IAP_WORTH_SHARE, team_value_change

    scn = generate("islands", 0, 2, 1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    pl = SAPPlanner(g, MCTSConfig(rollouts=50, uav_widening=0.5), "iap", iap_samples=1000)
    pl._vc = team_value_change(g, st, np.random.default_rng(0), 1000, pl.mcts.paths)
    unknown = int(np.count_nonzero(st.status == UNKNOWN))
    near_order = pl._one_per_group(top_k(dap_scores(g, st), st.status, frozenset(), unknown))
    assert pl._candidates(st, 0, frozenset()) == near_order  # order 2: v_I > 0 everywhere
    pl.iap_order, pl._wide_memo = 4, {}
    got = pl._candidates(st, 0, frozenset())
    info = g.pbp_p * (1.0 - g.pbp_p) * pl._vc
    worth = info >= IAP_WORTH_SHARE * info[st.status == UNKNOWN].max()
    assert got == ([k for k in near_order if worth[k]] + [k for k in near_order if not worth[k]])
    assert 0 < sum(worth[k] for k in got) < len(got) and got != near_order


def test_unpruned_sap_has_no_order_to_widen_along():
    g = build_graph(generate("bridges", 3, 1, 1))
    assert SAPPlanner(g, MCTSConfig(uav_widening=0.5), "none").cfg.uav_widening == 0.0
    assert SAPPlanner(g, MCTSConfig(uav_widening=0.5), "iap").cfg.uav_widening == 0.5


def test_each_pruned_planner_has_its_own_default_widening():
    """Where none is asked for every pruned planner widens (0.25); 0 is the paper's pruning for
    every one of them, and unpruned SAP has nothing to widen."""
    from sapcosim.sap.registry import planner_widening

    g = build_graph(generate("bridges", 3, 1, 1))
    assert SAPPlanner(g, MCTSConfig(), "dap").widening == 0.25 == DEFAULT_WIDENING["dap"]
    assert SAPPlanner(g, MCTSConfig(), "iap").widening == 0.25 == DEFAULT_WIDENING["iap"]
    assert SAPPlanner(g, MCTSConfig(uav_widening=0.0), "iap").widening == 0.0
    assert SAPPlanner(g, MCTSConfig(uav_widening=0.0), "dap").widening == 0.0
    assert [planner_widening(p) for p in ("ctp", "sap", "sap-dap", "sap-iap", "sap-liap")] == \
        [0.0, 0.0, 0.25, 0.25, 0.25]
    assert planner_widening("sap-iap", 0.5) == 0.5 and planner_widening("ctp", 0.5) == 0.0


def test_a_widened_pruned_planner_finishes_a_mission():
    from sapcosim.sap.simulator import run_trial
    from sapcosim.sap.worlds import trial_world

    scn = generate("random", 1, 2, 1)
    g = build_graph(scn)
    world = trial_world(g, scn.ugvs, 1, 0)
    for pruning in ("dap", "iap"):
        pl = SAPPlanner(g, MCTSConfig(rollouts=150, uav_widening=0.5), pruning, iap_samples=200)
        res = run_trial(g, pl, world, scn.ugvs, scn.uavs, np.random.default_rng(2))
        assert res.reached and res.cost > 0


def test_batch_uav_widening_is_a_checked_setting(tmp_path):
    from sapcosim.cosim.batch import _differences, fingerprint
    from sapcosim.cosim.batch_config import ConfigError, expand, load_config

    grid = ('seeds = 1\nplanners = ["sap-dap", "sap-iap"]\nteams = [[1, 1]]\n'
            '[[environments]]\nfamily = "bridges"\n')
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text("uav_widening = 0.5\n" + grid)
    cfg = load_config(cfg_file)
    every = {"sap-dap": 0.5, "sap-iap": 0.5}  # (the config's planners only)
    assert cfg.uav_widening == 0.5 and fingerprint(cfg)["uav_widening"] == every
    assert [t["uav_widening"] for t in expand(cfg, tmp_path / "out")] == [0.5, 0.5]
    cfg_file.write_text(grid)  # each planner's default
    cfg = load_config(cfg_file)
    assert cfg.uav_widening is None and fingerprint(cfg)["uav_widening"] == {
        "sap-dap": 0.25, "sap-iap": 0.25}
    assert [t["uav_widening"] for t in expand(cfg, tmp_path / "out")] == [0.25, 0.25]
    # a folder of 2026-12-24 recorded one number for all the pruned planners: read the same
    assert _differences(dict(fingerprint(cfg), uav_widening=0.5),
                        dict(fingerprint(cfg), uav_widening=every | {"sap-liap": 0.5})) == []
    cfg_file.write_text("uav_widening = 0\n" + grid)
    cfg = load_config(cfg_file)
    assert cfg.uav_widening == 0.0 and "uav_widening" not in fingerprint(cfg)
    for bad in ("uav_widening = -1\n", 'uav_widening = "wide"\n', "uav_widening = true\n"):
        cfg_file.write_text(bad + grid)
        with pytest.raises(ConfigError, match="uav_widening"):
            load_config(cfg_file)
    # a folder made before the setting never widened: continuing it widened is refused
    old = fingerprint(cfg)
    assert _differences(old, dict(old, uav_widening={"sap-dap": 0.25})) == [
        "uav_widening ({} -> {'sap-dap': 0.25})"]
    assert _differences(old, dict(old, uav_widening={})) == []


def test_a_run_folder_records_the_widening_and_reruns_with_it():
    from sapcosim.cosim.runner import MissionSpec, _rerun_command

    for planner, given, recorded in (("sap-dap", None, "0.25"), ("sap-iap", None, "0.25"),
                                     ("sap-iap", 0.5, "0.5"), ("ctp", None, "0.0")):
        cmd = _rerun_command(MissionSpec("city.net.xml", planner, uav_widening=given)).split()
        assert cmd[cmd.index("--uav-widening") + 1] == recorded
        # the order widened SAP-IAP / SAP-LIAP searched along, for them only
        assert ("--iap-widening-order" in cmd) == (planner == "sap-iap")
    cmd = _rerun_command(MissionSpec("city.net.xml", "sap-liap", iap_order=4)).split()
    assert cmd[cmd.index("--iap-widening-order") + 1] == "4"


def test_cosim_sim_takes_the_widening_and_records_it(tmp_path, capsys):
    import json

    from sapcosim.cosim.cli import main

    out = tmp_path / "sim.csv"
    assert main(["sim", "--env", "bridges", "--planner", "sap-dap", "--trials", "1",
                 "--rollouts", "60", "--uav-widening", "0.5", "--out", str(out)]) == 0
    assert json.loads(out.with_suffix(".config.json").read_text())["uav_widening"] == 0.5
    capsys.readouterr()
    assert main(["sim", "--env", "bridges", "--uav-widening", "-1", "--out", str(out)]) == 2
    assert "--uav-widening" in capsys.readouterr().err


def test_a_rerun_takes_the_widening_a_folder_records_for_its_planner(tmp_path):
    """``benchmarks/rerun_check.py`` reruns a task with the folder's recorded settings (per
    planner): the run is the same mission as from the task's own number, and a folder that
    records no widening for the planner gives it 0 (its top-1)."""
    from sapcosim.cosim.batch import run_one, search_settings, with_search_settings
    from sapcosim.cosim.batch_config import expand, load_config

    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('seeds = 1\nplanners = ["sap-dap"]\nteams = [[1, 1]]\nrollouts = 60\n'
                        '[[environments]]\nfamily = "islands"\n')
    (task,) = expand(load_config(cfg_file), tmp_path / "out")
    assert task["uav_widening"] == 0.25
    recorded = with_search_settings(task, search_settings({"uav_widening": {"sap-dap": 0.25}}))
    assert recorded["uav_widening"] == 0.25
    other = with_search_settings(task, search_settings({"uav_widening": {"sap-iap": 0.5}}))
    assert other["uav_widening"] == 0.0
    assert other["team_planning"] == "joint"  # what the folder does not record: as before it
    own, again = run_one(task), run_one(recorded | {"team_planning": "decoupled", "settle": True,
                                                    "hold_cost": task["hold_cost"]})
    assert own["error"] is None or own["error"] == ""
    assert (own["cost"], own["decisions"]) == (again["cost"], again["decisions"])


def test_a_folder_records_the_order_sap_iap_widens_along(tmp_path):
    """Widened SAP-IAP / SAP-LIAP rows depend on the order of their candidates, which changed
    (2026-12-24): a folder records it, and one from before (no record: order 1) is refused."""
    from sapcosim.cosim.batch import _differences, fingerprint
    from sapcosim.cosim.batch_config import load_config
    from sapcosim.sap.pruning import IAP_WIDENING_ORDER
    from sapcosim.sap.registry import widening_record

    cfg_file = tmp_path / "b.toml"
    grid = 'seeds = 1\nteams = [[1, 1]]\n[[environments]]\nfamily = "bridges"\n'
    cfg_file.write_text('uav_widening = 0.5\nplanners = ["sap-iap"]\n' + grid)
    new = fingerprint(load_config(cfg_file))
    assert new["iap_widening_order"] == IAP_WIDENING_ORDER == 2
    old = {k: v for k, v in new.items() if k != "iap_widening_order"}
    assert _differences(old, new) == ["iap_widening_order (1 -> 2)"]
    assert _differences(new, new) == []
    cfg_file.write_text('uav_widening = 0\nplanners = ["sap-iap"]\n' + grid)  # top-1: no order
    top1 = fingerprint(load_config(cfg_file))
    assert "iap_widening_order" not in top1
    assert _differences(top1, top1) == []
    assert widening_record("sap-iap", 0.5) == {"uav_widening": 0.5, "iap_widening_order": 2}
    assert widening_record("sap-dap", 0.5) == {"uav_widening": 0.5}
    assert widening_record("sap-liap", 0.0) == {"uav_widening": 0.0}


def test_a_batch_config_chooses_the_iap_order_and_its_folder_records_it(tmp_path):
    """``iap_widening_order`` in a batch config: the tasks search along it, the folder records
    it (a folder of another order is refused), and an order that does not exist is a config
    error naming the key."""
    from sapcosim.cosim.batch import _differences, fingerprint
    from sapcosim.cosim.batch_config import ConfigError, expand, load_config

    cfg_file = tmp_path / "b.toml"
    grid = 'seeds = 1\nplanners = ["sap-iap"]\nteams = [[1, 1]]\n[[environments]]\nfamily = "bridges"\n'
    cfg_file.write_text("iap_widening_order = 4\n" + grid)
    cfg = load_config(cfg_file)
    four = fingerprint(cfg)
    assert four["iap_widening_order"] == 4
    (task,) = expand(cfg, tmp_path / "out")
    assert task["iap_widening_order"] == 4
    cfg_file.write_text(grid)
    two = fingerprint(load_config(cfg_file))
    assert _differences(four, two) == ["iap_widening_order (4 -> 2)"]
    for bad in ("1", "5", '"3"', "true", "3.0"):
        cfg_file.write_text(f"iap_widening_order = {bad}\n" + grid)
        with pytest.raises(ConfigError, match="'iap_widening_order'"):
            load_config(cfg_file)


def test_a_planner_searches_along_the_iap_order_its_config_names():
    from sapcosim.sap.errors import InputError
    from sapcosim.sap.pruning import IAP_WIDENING_ORDER, iap_order_of
    from sapcosim.sap.registry import widening_record

    g = build_graph(generate("islands", 0, 1, 1))
    assert SAPPlanner(g, MCTSConfig(rollouts=10), "iap").iap_order == IAP_WIDENING_ORDER
    assert SAPPlanner(g, MCTSConfig(rollouts=10, iap_order=3), "liap").iap_order == 3
    with pytest.raises(InputError, match="IAP widening order 1"):
        SAPPlanner(g, MCTSConfig(rollouts=10, iap_order=1), "iap")
    assert iap_order_of(None) == IAP_WIDENING_ORDER
    assert widening_record("sap-liap", None, 4) == {"uav_widening": 0.25, "iap_widening_order": 4}
    assert widening_record("sap-dap", None, 4) == {"uav_widening": 0.25}


def test_cosim_sim_takes_the_iap_order_and_records_it(tmp_path):
    import json

    from click.testing import CliRunner

    from sapcosim.cosim.cli import cli

    out = tmp_path / "r.csv"
    args = ["sim", "--env", "bridges", "--planner", "sap-iap", "--trials", "1", "--rollouts", "30",
            "--iap-widening-order", "3", "--out", str(out)]
    res = CliRunner().invoke(cli, args)
    assert res.exit_code == 0, res.output
    config = json.loads(out.with_suffix(".config.json").read_text())
    assert config["iap_widening_order"] == 3
    res = CliRunner().invoke(cli, [*args[:-4], "--iap-widening-order", "7", "--out", str(out)])
    assert res.exit_code == 2 and "--iap-widening-order" in res.output


class _Built(Exception):
    """Raised by a stand-in for ``make_planner`` once it has seen the search settings."""


def _catch_config(monkeypatch, module) -> list[MCTSConfig]:
    seen: list[MCTSConfig] = []

    def fake(name, graph, ugvs, config=None, top_k=1, world=None, jobs=None):
        seen.append(config)
        raise _Built

    monkeypatch.setattr(module, "make_planner", fake)
    return seen


def test_every_command_searches_along_the_order_it_is_given(tmp_path, monkeypatch):
    """The order reaches the planner's search settings from a batch task, ``cosim sim`` and a
    SUMO mission (``cosim run``, a batch's kept run)."""
    from sapcosim.cosim import batch, cli, runner
    from sapcosim.cosim.batch_config import expand, load_config

    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('iap_widening_order = 3\nseeds = 1\nplanners = ["sap-iap"]\n'
                        'teams = [[1, 1]]\nrollouts = 20\n[[environments]]\nfamily = "islands"\n')
    (task,) = expand(load_config(cfg_file), tmp_path / "out")
    seen = _catch_config(monkeypatch, batch)
    assert "_Built" in batch.run_one(task)["error"] and seen[-1].iap_order == 3
    seen = _catch_config(monkeypatch, cli)
    with pytest.raises(_Built):
        cli.main(["sim", "--env", "islands", "--planner", "sap-liap", "--trials", "1",
                  "--iap-widening-order", "4", "--out", str(tmp_path / "r.csv")])
    assert seen[-1].iap_order == 4
    seen = _catch_config(monkeypatch, runner)
    prep = SimpleNamespace(net=SimpleNamespace(graph=None), team=[], world=None)
    with pytest.raises(_Built):
        runner.run_mission(runner.MissionSpec(str(tmp_path / "none.net.xml"), "sap-iap",
                                              iap_order=3), prep=prep)
    assert seen[-1].iap_order == 3


def test_an_order_1_folder_reruns_its_other_planners_and_skips_its_order_1_rows(tmp_path):
    """A folder that widened SAP-IAP before orders were recorded (order 1, which no longer
    exists): its SAP-DAP rows rerun as they were made; its SAP-IAP rows carry order 1, which no
    planner can search along, and the planners that have no order are never asked for one."""
    from sapcosim.cosim.batch import run_one, search_settings, with_search_settings
    from sapcosim.cosim.batch_config import expand, load_config

    made_with = search_settings({"uav_widening": {"sap-dap": 0.25, "sap-iap": 0.25}})
    assert made_with["iap_widening_order"] == 1
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('seeds = 1\nplanners = ["sap-dap", "sap-iap", "ctp"]\nteams = [[1, 1]]\n'
                        'rollouts = 20\n[[environments]]\nfamily = "islands"\n')
    dap, iap, ctp = (with_search_settings(t, made_with)
                     for t in expand(load_config(cfg_file), tmp_path / "out"))
    assert (dap["iap_widening_order"], iap["iap_widening_order"], ctp["iap_widening_order"]) == (
        None, 1, None)
    assert run_one(dap)["error"] in (None, "")
    assert "order 1, of the folders of 2026-12-24, no longer exists" in run_one(iap)["error"]


def test_rerun_check_skips_the_rows_of_an_order_that_no_longer_exists(tmp_path, monkeypatch,
                                                                       capsys):
    """A batch folder whose ``batch.json`` widened SAP-IAP without recording an order (order 1):
    ``rerun_check.py`` reruns its SAP-DAP row, the same as made, and says it leaves the SAP-IAP
    row alone."""
    import json
    import sys

    from sapcosim.cosim.cli import main
    from tests.helpers import benchmark

    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('name = "o1"\nseeds = 1\nplanners = ["sap-dap", "sap-iap"]\n'
                        'teams = [[1, 1]]\nrollouts = 20\n[[environments]]\nfamily = "islands"\n')
    out = tmp_path / "batch"
    assert main(["batch", str(cfg_file), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    record = json.loads((out / "batch.json").read_text())
    del record["settings"]["iap_widening_order"]  # as a folder of before the order was recorded
    (out / "batch.json").write_text(json.dumps(record))
    capsys.readouterr()
    monkeypatch.setattr(sys, "argv", ["rerun_check.py", str(out), "--workers", "1"])
    benchmark("rerun_check").main()
    said = capsys.readouterr().out.splitlines()
    assert said[0] == "1 rows made along IAP widening order 1, which no longer exists: not rerun"
    assert said[-1].startswith("1 runs of seed 0, 0 differ;")


def test_a_folder_compares_and_records_only_the_settings_of_planners_that_make_its_rows(tmp_path):
    """A planner's widening (and the IAP order) decides its own rows only: a CTP-only batch
    records none, a run of some planners is compared where they have rows, and the folder keeps
    the others' record (a run of SAP-DAP alone once rewrote SAP-IAP's order)."""
    import json

    from sapcosim.cosim.batch import check_settings, fingerprint, merged_settings
    from sapcosim.cosim.batch_config import ConfigError, load_config
    from tests.helpers import add_row

    grid = 'seeds = 1\nteams = [[1, 1]]\n[[environments]]\nfamily = "bridges"\n'
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('planners = ["ctp", "clairvoyant"]\n' + grid)
    assert "uav_widening" not in fingerprint(load_config(cfg_file))
    # a folder of 2026-12-24: SAP-DAP and SAP-IAP rows widened at 0.25 along order 1
    out = tmp_path / "out"
    out.mkdir()
    old = {**fingerprint(load_config(cfg_file)), "uav_widening": 0.25}
    (out / "batch.json").write_text(json.dumps({"settings": old}))
    for p in ("ctp", "sap-dap", "sap-iap"):
        add_row(out, p)
    assert check_settings(load_config(cfg_file), out)  # CTP reruns as it is
    cfg_file.write_text('planners = ["ctp", "sap-dap", "sap-iap"]\n' + grid)
    cfg = load_config(cfg_file)
    with pytest.raises(ConfigError, match=r"iap_widening_order \(1 -> 2\)"):
        check_settings(cfg, out)
    running = ["ctp", "sap-dap"]  # --only-planners ctp,sap-dap: SAP-IAP's order is not asked
    new = check_settings(cfg, out, planners=running)
    record = merged_settings(old, new, running)
    assert record["uav_widening"] == {"sap-dap": 0.25, "sap-iap": 0.25, "sap-liap": 0.25}
    assert record["iap_widening_order"] == 1  # (the order its SAP-IAP rows were made with)
    # a planner with rows keeps its widening, and SAP-IAP's rows the one order the folder
    # records for both IAP planners
    cfg_file.write_text('uav_widening = 0.5\nplanners = ["sap-liap", "sap-dap"]\n' + grid)
    cfg = load_config(cfg_file)
    with pytest.raises(ConfigError, match="uav_widening"):
        check_settings(cfg, out)
    with pytest.raises(ConfigError, match=r"iap_widening_order \(1 -> 2\)"):
        check_settings(cfg, out, planners=["sap-liap"])
    # where no IAP planner has rows, SAP-LIAP takes the settings it runs with
    (out / "results.csv").unlink()
    for p in ("ctp", "sap-dap"):
        add_row(out, p)
    new = check_settings(cfg, out, planners=["sap-liap"])
    record = merged_settings(old, new, ["sap-liap"])
    assert record["uav_widening"] == {"sap-dap": 0.25, "sap-iap": 0.25, "sap-liap": 0.5}
    assert record["iap_widening_order"] == 2
