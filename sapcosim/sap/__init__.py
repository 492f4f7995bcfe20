"""sap: the planning core of sap-cosim (graph, belief, simulator, CTP/SAP planners, exact solver).

A plain library: it imports nothing of SUMO nor of the other packages of the project.  Lengths are
in metres, times in seconds, speeds in m/s.  Layout:

- :mod:`sap.status`: a PBP's status (UNKNOWN / OPEN / BLOCKED) and a UGV's position;
- :mod:`sap.graph`: the augmented road graph (:class:`RoadGraph`), one PBP per uncertain road;
- :mod:`sap.scenario`: the scenario model and its JSON format;
- :mod:`sap.documents`, :mod:`sap.errors`: reading configuration files; the one input error type;
- :mod:`sap.speeds`: the team's UGV and UAV speeds;
- :mod:`sap.belief`: the team's shared belief (:class:`TeamState`);
- :mod:`sap.transition`: robot motion and the joint-action transition model;
- :mod:`sap.actions`: a UGV's high-level actions (routes to the goal or to frontier PBPs);
- :mod:`sap.paths`, :mod:`sap.kernels`: shortest paths in one world or many at once, and their
  compiled (numba) inner loops;
- :mod:`sap.worlds`: hidden worlds of trials and the planners' particle pools;
- :mod:`sap.pruning`: drone-action pruning (DAP, IAP) and the value change ``v_c``;
- :mod:`sap.mcts`: POMCP over joint actions of the team (:class:`TeamMCTS`);
- :mod:`sap.planners`, :mod:`sap.decision`, :mod:`sap.registry`: the planners, the interface they
  implement (:class:`Planner`, :class:`Decision`) and the registry that builds them by name;
- :mod:`sap.simulator`: the event-driven graph simulator (:func:`run_trial`);
- :mod:`sap.exact`: the exact single-UGV CTP policy and the clairvoyant bound on small graphs;
- :mod:`sap.folders`, :mod:`sap.processes`, :mod:`sap.stats`: output folders the commands own,
  child processes that die with their parent, means with confidence intervals;
- :mod:`sap.gnn`: SAP-LIAP's value-change GNN (needs torch; imported only when asked for);
- :mod:`sap.api`: the public Python API (:class:`Problem`: a problem from a networkx graph, one
  decision or a whole mission in the user's own node and road ids).
"""

from importlib.metadata import PackageNotFoundError, version

from sapcosim.sap.api import MissionOutcome, Plan, Problem, UgvStep
from sapcosim.sap.belief import TeamState, initial_state
from sapcosim.sap.decision import Decision, Planner
from sapcosim.sap.errors import InputError, ScenarioError
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.mcts import MCTSConfig, TeamMCTS
from sapcosim.sap.planners import CTPPlanner, OptimisticPlanner, SAPPlanner
from sapcosim.sap.pruning import value_change
from sapcosim.sap.registry import PLANNERS, make_planner
from sapcosim.sap.scenario import Scenario, load_scenario, scenario_from_dict
from sapcosim.sap.simulator import TrialResult, run_trial
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN
from sapcosim.sap.worlds import trial_world

try:
    __version__ = version("sap-cosim")
except PackageNotFoundError:  # (run from a source tree that is not installed)
    __version__ = "0+unknown"

__all__ = [
    "BLOCKED",
    "OPEN",
    "PLANNERS",
    "UNKNOWN",
    "CTPPlanner",
    "Decision",
    "InputError",
    "MCTSConfig",
    "MissionOutcome",
    "OptimisticPlanner",
    "Plan",
    "Planner",
    "Problem",
    "RoadGraph",
    "SAPPlanner",
    "Scenario",
    "ScenarioError",
    "TeamMCTS",
    "TeamState",
    "TrialResult",
    "UgvStep",
    "__version__",
    "build_graph",
    "initial_state",
    "load_scenario",
    "make_planner",
    "run_trial",
    "scenario_from_dict",
    "trial_world",
    "value_change",
]
