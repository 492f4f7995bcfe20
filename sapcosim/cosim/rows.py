"""The one result-row schema of a run, shared by ``cosim sim`` (one row per trial), ``cosim batch``
(``results.csv``) and ``cosim run`` (``summary.json``).

Every command writes these fields under these names, after its own key fields; a graph trial
(:class:`sap.simulator.TrialResult`) and a co-simulated mission
(:class:`cosim.mission.MissionResult`) give the same row.  Units: metres, seconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol

import numpy as np

#: the result fields of every row, in order
RESULT_COLUMNS = ["cost", "cost_per_ugv", "mission_time_s", "decisions", "plan_time_mean_s",
                  "plan_time_max_s", "ap_time_mean_s", "reached", "error"]


#: what the ``error`` of a mission that ended with a UGV trapped says (both simulators): an outcome
#: of the planner (one-way streets into a part cut off by blocked roads), not a fault
TRAPPED = " is trapped: "


def is_fault(error: str) -> bool:
    """Whether a row's ``error`` is a fault that a rerun may not repeat (not a trapped UGV, which
    the same seed traps again)."""
    return bool(error) and TRAPPED not in error


class Outcome(Protocol):
    """What a finished run reports (both simulators' results have these attributes)."""

    @property
    def cost_per_ugv(self) -> list[float]: ...  # noqa: D102 (metres driven by each UGV)
    @property
    def mission_time_s(self) -> float: ...  # noqa: D102
    @property
    def decisions(self) -> int: ...  # noqa: D102
    @property
    def plan_times_s(self) -> list[float]: ...  # noqa: D102
    @property
    def ap_times_s(self) -> list[float]: ...  # noqa: D102
    @property
    def reached(self) -> bool: ...  # noqa: D102
    @property
    def error(self) -> str: ...  # noqa: D102
    @property
    def blocked_found(self) -> Sequence[Any]: ...  # noqa: D102


def result_row(res: Outcome) -> dict[str, Any]:
    """The result fields of a run (``cost_per_ugv`` a list; see :func:`csv_row`), plus
    ``blocked_found``: the number of blocked PBPs the team found."""
    costs, plan, ap = res.cost_per_ugv, res.plan_times_s, res.ap_times_s
    return {"cost": round(float(sum(costs)), 4),
            "cost_per_ugv": [round(float(c), 4) for c in costs],
            "mission_time_s": round(float(res.mission_time_s), 3), "decisions": int(res.decisions),
            "plan_time_mean_s": round(float(np.mean(plan)) if plan else 0.0, 6),
            "plan_time_max_s": round(float(np.max(plan)) if plan else 0.0, 6),
            "ap_time_mean_s": round(float(np.mean(ap)) if ap else 0.0, 6),
            "reached": bool(res.reached), "error": res.error,
            "blocked_found": len(res.blocked_found)}


def csv_row(row: dict[str, Any]) -> dict[str, Any]:
    """``row`` as CSV cells: ``cost_per_ugv`` joined with ``;`` (4 decimals)."""
    out = dict(row)
    if isinstance(out.get("cost_per_ugv"), list):
        out["cost_per_ugv"] = ";".join(f"{c:.4f}" for c in out["cost_per_ugv"])
    return out
