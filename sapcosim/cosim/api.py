"""The public Python API on a SUMO network: a :class:`sap.api.Problem` read from a ``.net.xml`` and
a mission of any planner co-simulated in SUMO (libsumo).

::

    from sapcosim.cosim.api import sumo_problem
    problem = sumo_problem("city.net.xml", ugvs=2, uavs=1, seed=0)
    plan = problem.plan("sap-liap")               # junction ids and SUMO edge ids
    result = problem.run_sumo("sap-liap", seed=0)  # cost (m), events, blocked roads found, ...

Junction ids are the nodes, the forward SUMO edge of a road is its id.
"""

from __future__ import annotations

import numbers
from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np

from sapcosim.cosim.mission import CosimConfig, Mission
from sapcosim.cosim.mission.records import MissionResult
from sapcosim.cosim.runner import MissionSpec, prepare
from sapcosim.networks.sumo_net import NetGraph
from sapcosim.sap.api import Problem, RoadKey
from sapcosim.sap.decision import Planner
from sapcosim.sap.errors import InputError, require_int
from sapcosim.sap.mcts import DEFAULT_HOLD_COST, MCTSConfig
from sapcosim.sap.registry import close_planner, make_planner


class SumoProblem(Problem):
    """A :class:`~sap.api.Problem` read from a SUMO network (``ng``), that also runs in SUMO."""

    def __init__(self, ng: NetGraph, team: list[tuple[int, int]], uav_starts: list[int]) -> None:
        """The network ``ng`` with UGVs ``team`` ((start, goal) vertices) and UAVs starting at
        ``uav_starts``."""
        scn = ng.scenario.with_team(ugvs=team, uavs=uav_starts)
        super().__init__(scn, list(scn.node_ids), [road.fwd for road in ng.roads], graph=ng.graph)
        self.ng = ng

    def run_sumo(self, planner: str | Planner = "sap-liap", *, seed: int = 0,
                 rollouts: int = 1000, world: Mapping[RoadKey, bool] | None = None,
                 config: CosimConfig | None = None, fcd: str | Path | None = None,
                 jobs: int | None = None,
                 hold_cost: float | None = DEFAULT_HOLD_COST) -> MissionResult:
        """Co-simulate a mission of ``planner`` (a name, or an object with ``decide``) in SUMO.

        The hidden world is ``world`` (SUMO edge id -> blocked; others open) or trial 0 of
        ``seed`` (as ``cosim run --seed`` draws it); ``seed`` also seeds the planner and SUMO.
        ``config``: the co-simulation's settings (speeds, step length, background traffic);
        ``fcd``: where to write SUMO's floating-car data (optional); ``jobs``: a named planner
        searches a team's per-UGV trees in that many processes (``cosim run --jobs``);
        ``hold_cost``: UGVs may hold for the next observation, each second held charged that
        many metres (``cosim run --hold-cost``; None: they never hold, ``--no-hold``).
        """
        cfg = config or CosimConfig()
        w = self._world(world, seed)
        if isinstance(planner, str):
            mcts = MCTSConfig(rollouts=rollouts, speeds=cfg.speeds.planning(),
                              hold_cost=hold_cost)
            pl = make_planner(planner, self.graph, self.team, mcts, world=w, jobs=jobs)
        else:
            pl = self.planner(planner)
        try:
            return Mission(self.ng, pl, w, self.team, self.uav_starts,
                           np.random.default_rng([seed, 0, 1]), cfg, seed=seed,
                           fcd_path=Path(fcd) if fcd is not None else None).run()
        finally:
            if isinstance(planner, str):
                close_planner(pl)


def sumo_problem(net: str | Path, ugvs: int | Iterable[tuple[str, str]] = 1,
                 uavs: int = 1, seed: int = 0, hazard: str | Path | None = None) -> SumoProblem:
    """A problem on the SUMO network ``net`` (``.net.xml`` or ``.net.xml.gz``).

    ``ugvs``: how many UGVs (their junctions drawn from ``seed`` as ``cosim run`` draws them) or
    their ``(start, goal)`` junction ids; ``uavs``: how many UAVs (they start above the UGVs'
    starts in turn); ``hazard``: hazard tables applied to a network converted from OSM (as
    ``cosim run --hazard``).  A network without hazard parameters gets the default hazard of
    ``seed``.
    """
    # (the planner named here only decides whether UAVs are placed: "sap" flies them)
    if isinstance(ugvs, str):
        raise InputError("ugvs: a count, or a list of (start, goal) junction id pairs")
    counted = isinstance(ugvs, numbers.Number) or not isinstance(ugvs, Iterable)
    for name, value, low in (("uavs", uavs, 0), ("seed", seed, 0)) + (
            (("ugvs", ugvs, 1),) if counted else ()):
        require_int(name, value, low)
    if not isinstance(ugvs, Iterable):
        assert isinstance(ugvs, numbers.Integral)
        spec = MissionSpec(net=str(net), planner="sap", ugvs=int(ugvs), uavs=int(uavs),
                           seed=int(seed),
                           hazard=None if hazard is None else str(hazard))
    else:
        pairs = list(ugvs)
        if not pairs:
            raise InputError("ugvs: give a count or at least one (start, goal) pair")
        spec = MissionSpec(net=str(net), planner="sap", ugvs=len(pairs), uavs=uavs, seed=seed,
                           starts=",".join(str(s) for s, _ in pairs),
                           goals=",".join(str(g) for _, g in pairs),
                           hazard=None if hazard is None else str(hazard))
    prep = prepare(spec)
    return SumoProblem(prep.net, prep.team, prep.uav_starts)
