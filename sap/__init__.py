"""sap: the planning core of sap-cosim (graph, belief, simulator, CTP/SAP planners, exact solver).

A plain library: it imports nothing of SUMO nor of the other packages of the project.
"""

from sap.belief import TeamState, initial_state
from sap.graph import RoadGraph, build_graph
from sap.mcts import MCTSConfig, TeamMCTS
from sap.planners import CTPPlanner, Decision, OptimisticPlanner, Planner, SAPPlanner, make_planner
from sap.pruning import value_change
from sap.scenario import Scenario, ScenarioError, load_scenario, scenario_from_dict
from sap.simulator import TrialResult, run_trial
from sap.status import BLOCKED, OPEN, UNKNOWN
from sap.worlds import trial_world

__all__ = [
    "BLOCKED", "OPEN", "UNKNOWN", "CTPPlanner", "Decision", "MCTSConfig", "OptimisticPlanner",
    "Planner", "RoadGraph", "SAPPlanner", "Scenario", "ScenarioError", "TeamMCTS", "TeamState",
    "TrialResult", "build_graph", "initial_state", "load_scenario", "make_planner", "run_trial",
    "scenario_from_dict", "trial_world", "value_change",
]
