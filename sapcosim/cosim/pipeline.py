"""The one run pipeline of ``cosim sim``, ``cosim batch`` and ``cosim run``: a problem (planning
graph, team, UAV starts, hidden world) prepared the same way, run on the graph simulator or in SUMO.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sapcosim.cosim.mission import CosimConfig, CosimEvent, Mission
from sapcosim.cosim.rows import Outcome
from sapcosim.networks.sumo_net import NetGraph
from sapcosim.sap.decision import Planner
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.registry import NO_UAV
from sapcosim.sap.simulator import run_trial
from sapcosim.sap.speeds import Speeds
from sapcosim.sap.worlds import trial_world


@dataclass
class Prepared:
    """A run ready to go: the planning graph, the team's (start, goal) vertices, the UAV start
    vertices, the hidden world (``(K,)`` bool, True = blocked) and, for a co-simulated run, the
    SUMO network the graph was read from."""

    graph: RoadGraph
    team: list[tuple[int, int]]
    uav_starts: list[int]
    world: np.ndarray
    ng: NetGraph | None = None

    @property
    def net(self) -> NetGraph:
        """The SUMO network (a co-simulated run only)."""
        if self.ng is None:
            raise ValueError("this run has no SUMO network")
        return self.ng


def uav_starts_for(planner: str, n_uavs: int, team: Sequence[tuple[int, int]],
                   listed: Sequence[int] = ()) -> list[int]:
    """Start vertices of ``n_uavs`` UAVs: none for a planner that flies none; else the ``listed``
    ones (a scenario's own) first, then the UGVs' starts in turn."""
    if planner in NO_UAV:
        return []
    return [int(listed[j]) if j < len(listed) else team[j % len(team)][0] for j in range(n_uavs)]


def prepare_run(graph: RoadGraph, team: list[tuple[int, int]], planner: str, n_uavs: int,
                seed: int, trial: int = 0, listed_uavs: Sequence[int] = (),
                ng: NetGraph | None = None) -> Prepared:
    """The team's UAVs and trial ``trial`` of seed ``seed``'s hidden world (the same world for
    every planner)."""
    return Prepared(graph, team, uav_starts_for(planner, n_uavs, team, listed_uavs),
                    trial_world(graph, team, seed, trial), ng)


def execute(prep: Prepared, planner: Planner, rng: np.random.Generator,
            speeds: Speeds, cosim: CosimConfig | None = None, seed: int = 0,
            fcd_path: Path | None = None,
            on_event: Callable[[CosimEvent], None] | None = None) -> Outcome:
    """Run ``planner`` once: on the graph simulator (``speeds``: the planners' scale), or in SUMO
    when ``cosim`` is given (then ``prep`` needs its network; ``seed`` seeds SUMO)."""
    if cosim is None:
        return run_trial(prep.graph, planner, prep.world, prep.team, prep.uav_starts, rng,
                         speeds=speeds)
    return Mission(prep.net, planner, prep.world, prep.team, prep.uav_starts, rng, cosim,
                   seed=seed, fcd_path=fcd_path, on_event=on_event).run()
