"""The one planner registry: every planner's CLI name, how it is built, whether it flies UAVs and
its drone-action pruning.  ``PLANNERS``, ``NO_UAV``, ``SCOUTING`` and ``PRUNING_OF`` derive from it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.decision import Planner
from sapcosim.sap.errors import InputError
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.parallel import UsesJobs, check_jobs
from sapcosim.sap.planners import ClairvoyantPlanner, CTPPlanner, ExactPlanner, OptimisticPlanner, SAPPlanner
from sapcosim.sap.pruning import iap_order_of, widening_of

#: ``build(graph, ugvs, config, top_k, world)``: ``ugvs`` are (start, goal) vertex pairs, ``world``
#: the hidden world (read only by the clairvoyant bound)
Factory = Callable[[RoadGraph, list[tuple[int, int]], MCTSConfig | None, int, NDArray[np.bool_] | None],
                   Planner]


@dataclass(frozen=True)
class PlannerInfo:
    """A registered planner: its factory, whether its runs fly UAVs, its pruning (SAP family) and a
    one-line description."""

    build: Factory
    flies_uavs: bool
    pruning: str | None
    summary: str


def _sap(pruning: str) -> Factory:
    def build(graph: RoadGraph, ugvs: list[tuple[int, int]], config: MCTSConfig | None,
              top_k: int, world: NDArray[np.bool_] | None) -> Planner:
        return SAPPlanner(graph, config, pruning, top_k)
    return build


def _clairvoyant(graph: RoadGraph, ugvs: list[tuple[int, int]], config: MCTSConfig | None,
                 top_k: int, world: NDArray[np.bool_] | None) -> Planner:
    if world is None:
        raise InputError("the clairvoyant planner needs the mission's hidden world")
    return ClairvoyantPlanner(graph, world)


def _exact(graph: RoadGraph, ugvs: list[tuple[int, int]], config: MCTSConfig | None, top_k: int,
           world: NDArray[np.bool_] | None) -> Planner:
    if len(ugvs) != 1:
        raise InputError("the exact planner handles exactly one UGV")
    return ExactPlanner(graph, *ugvs[0])


REGISTRY: dict[str, PlannerInfo] = {
    "ctp": PlannerInfo(lambda g, u, c, k, w: CTPPlanner(g, c), False, None,
                       "CTP baseline: POMCP over UGV actions, no drones"),
    "sap": PlannerInfo(_sap("none"), True, "none", "SAP: joint UGV + UAV actions, every unknown PBP"),
    "sap-dap": PlannerInfo(_sap("dap"), True, "dap", "SAP with distance-based drone pruning"),
    "sap-iap": PlannerInfo(_sap("iap"), True, "iap", "SAP with information-gain drone pruning"),
    "sap-liap": PlannerInfo(_sap("liap"), True, "liap", "SAP-IAP with the GNN's predicted gain"),
    "optimistic": PlannerInfo(lambda g, u, c, k, w: OptimisticPlanner(g), False, None,
                              "free-space reference: unknown roads assumed open"),
    "exact": PlannerInfo(_exact, False, None, "optimal single-UGV CTP policy (small graphs)"),
    "clairvoyant": PlannerInfo(_clairvoyant, False, None,
                               "bound: each UGV's shortest route in the hidden world"),
}

PLANNERS = tuple(REGISTRY)
#: planners that never fly a UAV (their runs are recorded with 0 UAVs)
NO_UAV = tuple(name for name, info in REGISTRY.items() if not info.flies_uavs)
#: planners whose UAVs scout
SCOUTING = tuple(name for name, info in REGISTRY.items() if info.flies_uavs)
#: SAP-family planner name -> its drone-action pruning
PRUNING_OF = {name: info.pruning for name, info in REGISTRY.items() if info.pruning is not None}


def planner_widening(name: str, given: float | None = None) -> float:
    """The progressive widening of its UAV choices that planner ``name`` searches with
    (:attr:`sap.mcts.MCTSConfig.uav_widening`): ``given``, or its pruning's default; 0 for a
    planner without pruned UAV choices."""
    pruning = PRUNING_OF.get(name)
    return 0.0 if pruning is None else widening_of(pruning, given)


#: the planners whose UAV choices may be widened
WIDENED = tuple(name for name, p in PRUNING_OF.items() if p != "none")
#: those of them whose widened choices follow an IAP widening order
IAP_WIDENED = tuple(name for name, p in PRUNING_OF.items() if p in ("iap", "liap"))


def widening_record(name: str, given: float | None = None,
                    order: int | None = None) -> dict[str, float | int]:
    """What a run's configuration records of planner ``name``'s widening: ``uav_widening``
    (:func:`planner_widening`) and, where SAP-IAP or SAP-LIAP widen, the order they widen along
    (``iap_widening_order``: ``order``, or where None :data:`sap.pruning.IAP_WIDENING_ORDER`)."""
    out: dict[str, float | int] = {"uav_widening": planner_widening(name, given)}
    if out["uav_widening"] and name in IAP_WIDENED:
        out["iap_widening_order"] = iap_order_of(order)
    return out


def make_planner(name: str, graph: RoadGraph, ugvs: list[tuple[int, int]],
                 config: MCTSConfig | None = None, top_k: int = 1,
                 world: NDArray[np.bool_] | None = None, jobs: int | None = None) -> Planner:
    """Build a planner by its CLI name (see :data:`PLANNERS`); an unknown name, or a planner that
    cannot handle the mission, is an :class:`InputError`.

    ``world``: the hidden world of the mission, read only by ``"clairvoyant"`` (which needs it).
    ``jobs``: the tree-searching planners (CTP and the SAP family) search a decoupled team's
    per-UGV trees in that many processes (:mod:`sap.parallel`); a team of one UGV or a joint
    tree (one tree either way), and the planners without trees, ignore it.  Call
    :func:`close_planner` when done.
    """
    info = REGISTRY.get(name)
    if info is None:
        raise InputError(f"unknown planner {name!r} (choose from {', '.join(PLANNERS)})")
    check_jobs(jobs)
    planner = info.build(graph, ugvs, config, top_k, world)
    team = (config or MCTSConfig()).team
    if (jobs is not None and isinstance(planner, UsesJobs) and len(ugvs) > 1
            and team == "decoupled"):
        planner.use_jobs(min(jobs, len(ugvs)))  # (one tree per UGV: more would idle)
    return planner


def close_planner(planner: Planner) -> None:
    """Stop a planner's worker processes, if it has any (:func:`make_planner`'s ``jobs``)."""
    close = getattr(planner, "close", None)
    if callable(close):
        close()
