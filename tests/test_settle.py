"""A search stops once its decision is settled (``MCTSConfig.settle``), and returns exactly the
decision that the full budget of rollouts would have returned from the same random stream."""

import itertools
from typing import Any

import numpy as np
import pytest

from sapcosim.cosim.batch import _differences
from sapcosim.cosim.batch_config import ConfigError, expand, load_config
from sapcosim.cosim.runner import MissionSpec, _rerun_command
from sapcosim.networks.generators import generate
from sapcosim.sap.belief import initial_state
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, SETTLE_EVERY, MCTSConfig, TeamMCTS, _Choice, _Node
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict


def _decisions(planner: str, family: str, seed: int, ugvs: int, uavs: int, team: str,
               settle: bool, hold: bool = True) -> tuple[list[object], list[int]]:
    scn = generate(family, seed, ugvs, uavs)
    g = build_graph(scn)
    # (top-1 drone choices: a widened SAP-DAP tree weighs several and seldom settles)
    cfg = MCTSConfig(rollouts=400, team=team, settle=settle,
                     hold_cost=DEFAULT_HOLD_COST if hold else None, uav_widening=0.0)
    pl: Any = make_planner(planner, g, scn.ugvs, cfg)
    st = initial_state(g, scn.ugvs, scn.uavs if planner != "ctp" else [])
    dec = pl.decide(st, np.random.default_rng(seed))
    searched = [pl.mcts, *pl.team.trees.values()]
    runs = [t.rollouts_run for t in searched if hasattr(t, "rollouts_run")]
    return [dec.ugv_routes, dec.uav_targets], runs


@pytest.mark.parametrize(("planner", "family", "ugvs", "uavs", "team"), [
    ("ctp", "random", 1, 0, "decoupled"),
    ("sap-iap", "bridges", 1, 1, "decoupled"),
    ("sap-dap", "islands", 1, 2, "decoupled"),
    ("sap-dap", "random", 2, 1, "joint"),
    ("sap-iap", "bridges", 2, 1, "decoupled"),
])
def test_a_settled_search_returns_the_full_searchs_decision(planner, family, ugvs, uavs, team):
    """With UGVs that may hold (the default) and without (the paper's model; with holds the rule
    fires less often on these small problems, where holding and driving are near ties)."""
    stopped_early = 0
    for seed, hold in itertools.product(range(4), (True, False)):
        full, runs_full = _decisions(planner, family, seed, ugvs, uavs, team, False, hold)
        early, runs = _decisions(planner, family, seed, ugvs, uavs, team, True, hold)
        if team == "decoupled" and ugvs > 1:
            # the trees search one after the other from one random stream: the first tree's route
            # is the full search's, the later trees draw from where an earlier one stopped (other
            # draws of the same law)
            assert early[0][0] == full[0][0], seed
        else:
            assert early == full, seed
        assert runs_full and all(r == 400 for r in runs_full)
        assert all(r % SETTLE_EVERY == 0 and r <= 400 for r in runs)
        stopped_early += sum(r < 400 for r in runs)
    assert stopped_early > 0  # the rule does fire on these problems


def test_a_ugv_with_one_route_settles_at_the_first_check_after_its_root_is_expanded():
    scn = scenario_from_dict({"nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 10, "y": 0}],
                              "edges": [{"u": "a", "v": "b"}],
                              "ugvs": [{"start": "a", "goal": "b"}]})
    g = build_graph(scn)
    tree = TeamMCTS(g, MCTSConfig(rollouts=1000))
    dec = tree.plan(initial_state(g, scn.ugvs, []), np.random.default_rng(0))
    assert dec.ugv_routes == [[0, 1]]
    assert tree.rollouts_run == SETTLE_EVERY
    assert dec.info["rollouts"] == SETTLE_EVERY


def test_settled_needs_a_lead_larger_than_the_remaining_rollouts():
    scn = generate("random", 0, 1, 0)
    g = build_graph(scn)
    root = _Node(initial_state(g, scn.ugvs, []), np.arange(4))
    assert not TeamMCTS._settled(root, 10)  # not expanded yet
    rng = np.random.default_rng(0)
    dec = _Choice(0, [None, None, None], rng)
    dec.n, dec.q = [30, 20, 5], [300.0, 180.0, 40.0]
    dec.children = [object(), None, None]  # the leader's successor is a transition
    root.first_choice = dec
    assert TeamMCTS._settled(root, 9)
    assert not TeamMCTS._settled(root, 10)  # the second could draw level (ties go by totals)
    # a UAV's level (level 0 < shared) whose visit shares are read: settled only with one action
    assert not TeamMCTS._settled(root, 9, shared=1)
    dec.children = [None, None, None]
    assert not TeamMCTS._settled(root, 0)  # the next level is not built yet
    deeper = _Choice(1, [None, None], rng)
    deeper.n, deeper.q = [16, 14], [1.0, 2.0]
    deeper.children = [object(), object()]
    dec.children = [deeper, None, None]
    assert TeamMCTS._settled(root, 1)
    assert not TeamMCTS._settled(root, 2)  # the second level is still open


def test_batch_settle_is_a_checked_setting(tmp_path):
    cfg_file = tmp_path / "b.toml"
    cfg_file.write_text('seeds = 1\nplanners = ["ctp"]\nteams = [[1, 0]]\n'
                        '[[environments]]\nfamily = "bridges"\n')
    cfg = load_config(cfg_file)
    assert cfg.settle is True
    assert all(task["settle"] is True for task in expand(cfg, tmp_path / "out"))
    cfg_file.write_text("settle = false\n" + cfg_file.read_text())
    assert load_config(cfg_file).settle is False
    cfg_file.write_text(cfg_file.read_text().replace("settle = false", 'settle = "no"'))
    with pytest.raises(ConfigError, match="settle"):
        load_config(cfg_file)
    # a folder from before the setting ran every rollout of every search
    old = {"top_k": 1, "uav_speed_ratio": 3.0, "team_planning": "joint", "environments": {}}
    assert _differences(old, dict(old, settle=True)) == ["settle (False -> True)"]
    assert _differences(old, dict(old, settle=False)) == []


def test_a_run_folder_records_settle_and_reruns_with_it():
    spec = MissionSpec("city.net.xml", "sap-iap", settle=False)
    assert "--no-settle" in _rerun_command(spec)
    assert "--settle" in _rerun_command(MissionSpec("city.net.xml", "sap-iap")).split()
