"""Event-driven graph simulator: runs a team policy in one hidden world.

Robots move at constant speed along their high-level actions; time jumps to the first robot that
finishes (:func:`sap.transition.joint_step`).  A finisher on an UNKNOWN PBP reads its status from the
hidden world and the shared belief is updated.  The policy is asked again at every event; a new
observation thus interrupts every robot's action (paper Fig. 4).  Costs in metres, times in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.actions import check_route
from sapcosim.sap.belief import TeamState, initial_state
from sapcosim.sap.decision import Planner
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.paths import dijkstra, position_sources
from sapcosim.sap.speeds import PLANNING_SPEEDS, Speeds
from sapcosim.sap.status import BLOCKED, OPEN, UgvPos
from sapcosim.sap.transition import XY, joint_step, settle_team


@dataclass
class Event:
    """One simulator event: time (s), the robots' positions after it, PBPs revealed with status."""

    time_s: float
    ugv_pos: list[UgvPos]
    uav_xy: list[XY]
    revealed: list[tuple[int, bool]]


@dataclass
class TrialResult:
    """Outcome of one mission (metres, seconds): ``decisions`` is the number of joint actions the
    planner chose (one per event), ``blocked_found`` the blocked PBPs the team saw, ``error``
    empty unless a UGV got trapped (one-way streets into a part cut off by blocked roads: the
    mission ends there, not arrived, as in the co-simulation)."""

    cost: float
    cost_per_ugv: list[float]
    mission_time_s: float
    decisions: int
    reached: bool
    plan_times_s: list[float] = field(default_factory=list)
    ap_times_s: list[float] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    blocked_found: list[int] = field(default_factory=list)
    error: str = ""

    @property
    def plan_time_mean_s(self) -> float:
        """Mean wall-clock time of a decision (seconds; 0 without decisions)."""
        return float(np.mean(self.plan_times_s)) if self.plan_times_s else 0.0

    @property
    def plan_time_max_s(self) -> float:
        """Longest wall-clock time of a decision (seconds; 0 without decisions)."""
        return float(np.max(self.plan_times_s)) if self.plan_times_s else 0.0

    @property
    def ap_time_mean_s(self) -> float:
        """Mean time per decision spent scoring drone actions (seconds; 0 without decisions)."""
        return float(np.mean(self.ap_times_s)) if self.ap_times_s else 0.0


def _check_decision(graph: RoadGraph, state: TeamState, ugv_t: list[list[int] | None],
                    uav_t: list[int | None]) -> None:
    for i, (pos, done, route) in enumerate(zip(state.ugv_pos, state.ugv_done, ugv_t, strict=True)):
        if done:
            continue
        why = "no action" if route is None else check_route(graph, pos, route, state.status)
        if why:
            raise ValueError(f"UGV {i} at {pos}: illegal action ({why})")
    seen: set[int] = set()
    for j, tgt in enumerate(uav_t):
        if tgt is None:
            continue
        if not 0 <= tgt < graph.n_pbps:
            raise ValueError(f"UAV {j} was given an invalid PBP {tgt}")
        if tgt in seen:
            raise ValueError(f"two UAVs were sent to PBP {tgt}")
        seen.add(tgt)


def _trapped(graph: RoadGraph, state: TeamState, ugv_t: list[list[int] | None]) -> str | None:
    """Why the mission cannot go on: a UGV without an action that no road not known to be blocked
    leads to its goal from (a one-way street led it into a part that every world still possible
    cuts off; unknown roads it could still reach lead nowhere); None otherwise.  A UGV left without
    an action that still has such a road is the planner's fault (:func:`_check_decision`)."""
    known = state.status == BLOCKED
    for i, (pos, done, route) in enumerate(zip(state.ugv_pos, state.ugv_done, ugv_t, strict=True)):
        if done or route is not None:
            continue
        goal = state.ugv_goal[i]
        dist, _ = dijkstra(graph, position_sources(graph, pos, known), known, target=goal)
        if not math.isfinite(dist[goal]):
            return (f"UGV {i} is trapped: no road that is not known to be blocked leads to its "
                    f"goal")
    return None


def run_trial(graph: RoadGraph, planner: Planner, world: NDArray[np.bool_],
              ugvs: list[tuple[int, int]], uav_starts: list[int], rng: np.random.Generator,
              speeds: Speeds = PLANNING_SPEEDS, max_decisions: int = 2000,
              record_events: bool = False) -> TrialResult:
    """Run ``planner`` in the hidden ``world`` ((K,) bool, True = blocked) until all UGVs arrive."""
    state = initial_state(graph, ugvs, uav_starts)
    cost = [0.0] * len(ugvs)
    t = 0.0
    decisions = 0
    plan_times: list[float] = []
    ap_times: list[float] = []
    events: list[Event] = []
    found: list[int] = []
    ugv_speed, uav_speed = speeds.ugv_mps, speeds.uav_mps
    while not state.all_done and decisions < max_decisions:
        dec = planner.decide(state, rng)
        decisions += 1
        plan_times.append(dec.plan_time_s)
        ap_times.append(dec.ap_time_s)
        ugv_t = [None if d else r for r, d in zip(dec.ugv_routes, state.ugv_done, strict=True)]
        trapped = _trapped(graph, state, ugv_t)
        if trapped is not None:  # the mission ends there, as in the co-simulation
            return TrialResult(sum(cost), cost, t, decisions, False, plan_times, ap_times, events,
                               found, trapped)
        _check_decision(graph, state, ugv_t, dec.uav_targets)
        step = joint_step(graph, state.status, state.ugv_pos, ugv_t, state.uav_xy,
                          dec.uav_targets, ugv_speed, uav_speed)
        t += step.dt
        for i, m in enumerate(step.moved):
            cost[i] += m
        revealed = []
        for k in step.reveal:
            blk = bool(world[k])
            state.status[k] = BLOCKED if blk else OPEN
            revealed.append((k, blk))
            if blk:
                found.append(k)
        state.ugv_pos, state.ugv_done = settle_team(graph, state.status, step.ugv_pos,
                                                    state.ugv_goal, state.ugv_done)
        state.uav_xy = step.uav_xy
        if record_events:
            events.append(Event(t, list(state.ugv_pos), list(state.uav_xy), revealed))
    return TrialResult(sum(cost), cost, t, decisions, state.all_done, plan_times, ap_times, events,
                       found)
