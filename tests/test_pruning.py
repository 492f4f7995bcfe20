import numpy as np
import pytest

from sapcosim.networks.generators import generate
from sapcosim.sap.belief import TeamState, initial_state
from sapcosim.sap.graph import build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS
from sapcosim.sap.planners import SAPPlanner
from sapcosim.sap.pruning import dap_scores, iap_scores, team_value_change, top_k, value_change
from sapcosim.sap.registry import make_planner
from sapcosim.sap.scenario import scenario_from_dict
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.stats import mean_ci95
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN
from sapcosim.sap.transition import joint_step
from sapcosim.sap.worlds import trial_world
from tests.helpers import load, two_routes


def test_value_change_two_routes_closed_form():
    _, g = two_routes()
    vc = value_change(g, g.initial_status(), (0, -1, 0.0), 1, np.random.default_rng(0), 200)
    assert vc == pytest.approx([30.0 - 10.0])


def three_routes():
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 10, "y": 0},
                  {"id": "m", "x": 5, "y": -10}, {"id": "f", "x": 5, "y": 25}],
        "edges": [{"u": "s", "v": "g", "p": 0.5},
                  {"u": "s", "v": "m", "length": 15, "p": 0.3}, {"u": "m", "v": "g", "length": 15},
                  {"u": "s", "v": "f", "length": 30}, {"u": "f", "v": "g", "length": 30}],
        "ugvs": [{"start": "s", "goal": "g"}], "uavs": [{"start": "s"}],
    })
    return scn, build_graph(scn)


def test_value_change_matches_closed_form_within_mc_error():
    _, g = three_routes()
    vc = value_change(g, g.initial_status(), (0, -1, 0.0), 1, np.random.default_rng(1), 4000)
    # direct road: V(blocked) = .7*30 + .3*60 = 39, V(open) = 10
    # detour road: V(blocked) = .5*10 + .5*60 = 35, V(open) = .5*10 + .5*30 = 20
    assert vc[0] == pytest.approx(29.0, abs=1.5)
    assert vc[1] == pytest.approx(15.0, abs=1.5)


def test_value_change_nonnegative_and_zero_when_known():
    scn = generate("random", 3)
    g = build_graph(scn)
    status = g.initial_status()
    status[:5] = 1  # some observed open
    vc = value_change(g, status, (scn.ugvs[0][0], -1, 0.0), scn.ugvs[0][1],
                      np.random.default_rng(2), 500)
    assert (vc >= 0).all() and (vc[:5] == 0).all() and vc.max() > 0


def test_value_change_inside_an_edge():
    _, g = two_routes()
    # 2 m from s toward the PBP (3): blocked -> back 2 + 30; open -> 8
    vc = value_change(g, g.initial_status(), (0, 3, 2.0), 1, np.random.default_rng(0), 100)
    assert vc == pytest.approx([32.0 - 8.0])


def test_dap_and_iap_scores_by_hand():
    scn, g = three_routes()
    st = initial_state(g, scn.ugvs, scn.uavs)
    pbp = g.xy[g.n_vertices:]
    d = np.hypot(pbp[:, 0], pbp[:, 1])  # UGV and UAV at s = (0, 0)
    assert dap_scores(g, st) == pytest.approx(1.0 / d)
    vc = np.array([29.0, 15.0])
    speed = 3.0
    expect = (speed / d) * g.pbp_p * (1 - g.pbp_p) * vc
    assert iap_scores(g, st, 0, vc, speed) == pytest.approx(expect)
    assert top_k(expect, st.status, frozenset(), 1) == [int(np.argmax(expect))]
    assert top_k(expect, st.status, frozenset({int(np.argmax(expect))}), 1) == \
        [int(np.argmin(expect))]


def fig4_graph():
    # S-G-U-V with five roads, each with a PBP (B1..B5)
    scn = scenario_from_dict({
        "nodes": [{"id": "S", "x": 0, "y": 0}, {"id": "G", "x": 40, "y": 0},
                  {"id": "U", "x": 20, "y": 15}, {"id": "V", "x": 20, "y": -15}],
        "edges": [{"u": "S", "v": "U", "p": 0.4}, {"u": "S", "v": "G", "p": 0.6},
                  {"u": "S", "v": "V", "p": 0.3}, {"u": "U", "v": "G", "p": 0.2},
                  {"u": "V", "v": "G", "p": 0.2}],
        "ugvs": [{"start": "S", "goal": "G"}], "uavs": [{"start": "S"}],
    })
    return scn, build_graph(scn)


def test_fig4_transition_uav_observation_interrupts_and_branches():
    scn, g = fig4_graph()
    b2 = 1  # PBP of S-G
    node = g.pbp_node(b2)
    st = initial_state(g, scn.ugvs, scn.uavs)
    step = joint_step(g, st.status, st.ugv_pos, [[0, node]], st.uav_xy, [b2], 1.0, 3.0)
    assert step.dt == pytest.approx(20.0 / 3.0)  # the UAV finishes first
    assert step.reveal == [b2] and step.uav_arrived == [b2]
    assert step.ugv_pos[0] == (0, node, pytest.approx(20.0 / 3.0))  # the UGV is interrupted
    # in the tree the belief branches: blocked with p2, open with 1 - p2 (among solvable worlds)
    m = TeamMCTS(g, MCTSConfig(rollouts=50), lambda s, j, t: [b2])
    m.plan(st, np.random.default_rng(0))
    root = m.last_root
    dec = root.first_choice
    assert dec.actions == [b2]
    tr = next(c for c in dec.children[0].children if c is not None)
    probs = dict(tr.outcomes)
    assert set(probs) == {(True,), (False,)}
    blocked_share = m.pool.blocked[:, b2].mean()
    assert probs[(True,)] == pytest.approx(blocked_share)
    for obs, child in tr.children.items():
        assert child.state.status[b2] == (2 if obs[0] else 1)


@pytest.mark.parametrize("env", ["bridges", "islands", "random"])
@pytest.mark.parametrize("pruning", ["dap", "iap"])
def test_three_ugvs_two_uavs_complete(env, pruning):
    scn = generate(env, 2, n_ugvs=3, n_uavs=2)
    g = build_graph(scn)
    pl = SAPPlanner(g, MCTSConfig(rollouts=80), pruning, iap_samples=200)
    res = run_trial(g, pl, trial_world(g, scn.ugvs, 0, 1), scn.ugvs, scn.uavs,
                    np.random.default_rng(0))
    assert res.reached and len(res.cost_per_ugv) == 3


def test_team_value_change_sums_robots():
    scn, g = three_routes()
    st = initial_state(g, scn.ugvs + scn.ugvs, [])
    st.ugv_goal = [1, 1]
    one = team_value_change(g, initial_state(g, scn.ugvs, []), np.random.default_rng(3), 2000)
    two = team_value_change(g, st, np.random.default_rng(3), 2000)
    assert two == pytest.approx(2 * one, rel=0.15)


def _mean_cost(g, scn, planner, trials, seed=0):
    return np.array([run_trial(g, planner, trial_world(g, scn.ugvs, seed, t), scn.ugvs, scn.uavs,
                               np.random.default_rng([seed, t, 1])).cost for t in range(trials)])


@pytest.mark.parametrize("pruning", ["none", "dap", "iap"])
def test_scouting_beats_the_exact_ctp_optimum_on_two_routes(pruning):
    # The UAV reaches the PBP after 5/3 s; the UGV heads there meanwhile and turns back early if it
    # is blocked: 0.5 * 10 + 0.5 * (2 * 5/3 + 30) = 21.67 < 25 (exact CTP) and >= 20 (clairvoyant).
    # Starting on the detour and turning back if the UAV finds the road open costs the same
    # (0.5 * 30 + 0.5 * (2 * 5/3 + 10)), so either first move is optimal.
    scn, g = two_routes()
    costs = _mean_cost(g, scn, SAPPlanner(g, MCTSConfig(rollouts=300), pruning), 40)
    m, ci = mean_ci95(costs)
    assert m < 25.0 - ci
    assert m >= 20.0 - ci
    assert m == pytest.approx(0.5 * 10 + 0.5 * (2 * 5 / 3 + 30), abs=ci + 1e-6)
    assert set(np.round(costs, 6)) <= {10.0, 30.0, round(2 * 5 / 3 + 30, 6),
                                       round(2 * 5 / 3 + 10, 6)}


def test_sap_iap_beats_exact_ctp_and_respects_clairvoyant_bound(data_dir, reference_values):
    scn, g = load("small-14.json")
    ref = reference_values["small-14.json"]
    costs = _mean_cost(g, scn, SAPPlanner(g, MCTSConfig(rollouts=500), "iap", iap_samples=500),
                       50)
    m, ci = mean_ci95(costs)
    assert m < ref["exact_ctp"] - ci
    assert m >= ref["clairvoyant"] - ci


def test_planners_accept_a_position_expressed_from_the_pbp_side() -> None:
    """The co-simulation may express a UGV between an unknown PBP and a vertex as (pbp, v, d)
    (UGVs that never hold: a route is asked for)."""
    scn, g = two_routes(0.5)
    pbp = g.n_vertices
    for name in ("ctp", "sap-iap", "sap-liap"):
        pl = make_planner(name, g, scn.ugvs, MCTSConfig(rollouts=200, hold_cost=None))
        uavs = [] if name == "ctp" else [(0.0, 0.0)]
        st = TeamState(g.initial_status(), [(pbp, 0, 1.0)], [1], [False], uavs)
        route = pl.decide(st, np.random.default_rng(0)).ugv_routes[0]
        assert route is not None and route[0] in (pbp, 0)


def test_top_1_is_the_first_of_the_lexicographic_order() -> None:
    """k = 1 skips the sort: best score, then the smaller tie-break, then the smaller index."""
    rng = np.random.default_rng(5)
    for _ in range(3000):
        k = int(rng.integers(1, 10))
        scores = rng.choice([0.0, -0.0, 0.5, 1.0, 2.0], k)
        status = rng.choice([UNKNOWN, OPEN, BLOCKED], k)
        tie = rng.choice([1.0, 2.0, 3.0], k) if rng.random() < 0.7 else None
        taken = frozenset(int(x) for x in rng.choice(k, int(rng.integers(0, 2))))
        valid = status == UNKNOWN
        valid[list(taken)] = False
        cand = np.flatnonzero(valid)
        tb = tie[cand] if tie is not None else np.zeros(cand.size)
        expect = [int(cand[np.lexsort((cand, tb, -scores[cand]))[0]])] if cand.size else []
        assert top_k(scores, status, taken, 1, tie) == expect
        assert top_k(scores, status, taken, 1, tie) == top_k(scores, status, taken, 2, tie)[:1]


def test_dap_scores_sum_the_team_in_its_order_bit_for_bit() -> None:
    """Eq. 7's sums are those of adding one UGV's distances at a time, in the team's order, to the
    last bit: equal scores stay equal and a committed SAP-DAP row replans as it was made.  Five
    UGVs, some inside a road, one done, and a team with the state's own slot in the middle."""
    from sapcosim.sap.transition import ugv_xy

    scn = generate("islands", 3, n_ugvs=5, n_uavs=1)
    g = build_graph(scn)
    st = initial_state(g, scn.ugvs, scn.uavs)
    a = int(g.pbp_ends[0][0])
    b = g.adj[a][0][0]
    st.ugv_pos[1] = (a, b, 0.37 * g.length(a, b))
    st.ugv_pos[3] = (b, a, 0.81 * g.length(a, b))
    st.ugv_done[4] = True

    def by_loop(positions: list) -> np.ndarray:  # type: ignore[type-arg]
        pxy = g.xy[g.n_vertices:]
        total = np.zeros(g.n_pbps)
        for pos in positions:
            qx, qy = ugv_xy(g, pos)
            total += np.hypot(pxy[:, 0] - qx, pxy[:, 1] - qy)
        return 1.0 / np.maximum(total, 1e-9)

    active = st.ugv_pos[:4]
    assert np.array_equal(dap_scores(g, st), by_loop(active))
    team = [st.ugv_pos[2], None, st.ugv_pos[0]]
    assert np.array_equal(dap_scores(g, st, team), by_loop([st.ugv_pos[2], *active,
                                                               st.ugv_pos[0]]))
    st.ugv_done = [True] * 5
    assert np.array_equal(dap_scores(g, st), by_loop([]))  # no active UGV: 1 / 1e-9 each
