"""The SUMO co-simulation of one mission (libsumo; one SUMO instance per process).

SUMO is the world; the planner sees only the team's belief.

- UGVs are SUMO passenger vehicles that follow the planner's routes (``vehicle.setRoute``); SUMO's
  router is never asked for a UGV route, so closures cannot leak into the plan.
- A blocked PBP is a closed road: a stopped barrier (vClass ``ignoring``) stands on every lane of
  both directions just past the midpoint, so no vehicle can pass it.  A UGV learns a PBP's status only
  when it drives over the lane's midpoint; every route that ends at a PBP has a stop there.  At a
  blocked PBP the UGV turns back: it is moved to the opposite lane at the mirrored point.
- Teleports are off for UGVs (``--time-to-teleport -1``); a teleport of a UGV would still be
  detected and ends the mission as failed.  A background vehicle stuck for ``background_stuck_s``
  gives up: SUMO removes it (its vType's ``timeToTeleport`` with ``--time-to-teleport.remove``),
  so background jams cannot hold a UGV for ever; they are counted as ``background_removed``.
  SUMO gives up only a lane's first vehicle, so traffic that follows a UGV reversing up a one-way
  road and stands behind it (each waiting for the other) gives up after ``background_stuck_s``
  too, removed by the co-simulation and counted the same way.
- Collisions (physical contact: ``--collision.mingap-factor 0``; SUMO's default also counts a gap
  below minGap) are checked (``--collision.action warn``, read every step with
  ``simulation.getCollisions``): one that involves a UGV ends the mission as failed; all are
  counted (one per pair of vehicles and contact).  Emergency braking of a UGV (decelerating
  harder than its vType's ``decel`` by more than ``EMERGENCY_MARGIN``, outside the steps where it
  is moved by a turn) is counted.
- A UGV moved by a turn (turn-back, a turn the junction does not offer, a lane crossing over a
  lane it may not use) stands still first and is placed only where there is room: no vehicle
  overlaps it and every vehicle behind it, or about to be inserted behind it, can stop; else it
  waits.  A UGV too close to its junction to stop keeps its next edge when rerouted.
- UAVs fly straight lines at ``speeds.uav_ratio`` times the UGVs' maximum speed (drawn as POIs) and
  observe a PBP on arrival.
- Any new observation (and any robot finishing its action) interrupts every robot: the belief is
  updated, the planner decides again, every UGV is rerouted and every UAV retargeted.  Decisions wait
  until no UGV is inside a junction (a few tenths of a second) so that every UGV is on a road.

Travel cost per UGV is SUMO's driven distance (``vehicle.getDistance``, metres) without the jumps of
the turn-backs; mission time is SUMO time (seconds) until the last UGV reaches its goal.

Modules, one job each: :mod:`~cosim.mission.config` (settings), :mod:`~cosim.mission.records`
(events and result), :mod:`~cosim.mission.routing` (graph <-> SUMO mapping, no SUMO needed),
:mod:`~cosim.mission.scene` (SUMO start, vehicle types, barriers, POIs, background traffic),
:mod:`~cosim.mission.ugv` (a UGV's state), :mod:`~cosim.mission.vehicles` (UGV control),
:mod:`~cosim.mission.placement` (room for moved UGVs), :mod:`~cosim.mission.safety` (collisions,
emergency braking) and :mod:`~cosim.mission.loop` (the mission loop).
"""

from sapcosim.cosim.mission.config import CosimConfig
from sapcosim.cosim.mission.loop import Mission
from sapcosim.cosim.mission.records import CosimEvent, MissionError, MissionResult
from sapcosim.cosim.mission.scene import UGV_TYPE

__all__ = ["UGV_TYPE", "CosimConfig", "CosimEvent", "Mission", "MissionError", "MissionResult"]
