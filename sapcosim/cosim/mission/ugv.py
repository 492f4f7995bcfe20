"""A UGV's state in the co-simulation: where SUMO has it, where its route ends, the moves it has
yet to make itself, and its odometer."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Stop:
    """The end of the UGV's current SUMO route: a stop ``pos_m`` metres along ``edge``.

    ``is_goal``: the action ends at the UGV's goal; ``pbp``: the PBP it ends at (-1: a vertex);
    ``pending``: SUMO refused the stop (too close to brake), it is asked again every step.
    """

    edge: str = ""
    pos_m: float = 0.0
    is_goal: bool = False
    pbp: int = -1
    pending: bool = False


@dataclass
class Hop:
    """A turn the junction does not offer (a banned turn, a missing U-turn): the UGV's SUMO route
    stops before it, and at that end the UGV moves itself onto ``legs[0]`` and drives on along
    ``legs`` to ``end`` (edge, metres along it).  ``driven_m``: metres the turn counts as driven
    (None: the straight line of the move); after a reversal, what is left of the lane to the
    junction plus the landing point, as SUMO counts lanes without the junction between them."""

    legs: list[str]
    end: tuple[str, float]
    driven_m: float | None = None  # what the turn counts as driven (None: the straight line)


@dataclass
class PendingMove:
    """A move by ``moveToXY`` that SUMO carries out in the next step: the UGV lands ``landing_m``
    metres along ``legs[0]`` and then drives ``legs``; ``odometer0_m`` is its
    ``vehicle.getDistance`` when it was moved (the jump is not driven distance)."""

    legs: list[str]
    landing_m: float
    odometer0_m: float


@dataclass
class TurnWait:
    """A turn-back onto ``legs[0]`` that waits, stopped, for room; the action ends at ``end``.
    ``past_first``: ``legs[0]`` cannot hold the UGV, so the turn lands straight on the leg after
    it (the UGV waits a lane's length from that leg)."""

    legs: list[str]
    end: tuple[str, float]
    past_first: bool = False


@dataclass
class Reverse:
    """A UGV reversing along a one-way road to the junction it entered from (no SUMO edge leads
    back): moved ``moveToXY`` step by step at its speed, the distance counted as driven; at the
    junction it goes on along ``legs`` (a :class:`Hop`) to ``end``; with no legs its action ends
    there.  ``odometer_m`` is ``vehicle.getDistance`` before the last step's move."""

    legs: list[str]
    end: tuple[str, float]
    odometer_m: float | None = None
    #: seconds it has waited, with no room behind it, for a teammate that stands there
    blocked_s: float = 0.0


@dataclass
class Ugv:
    """One UGV: SUMO vehicle ``vid`` from vertex ``start`` to ``goal``.

    ``edge``/``lane``/``s`` (m) are its last position on a road; inside a junction they keep it
    and ``committed`` is the edge the junction leads it to.  Travel cost (m) is SUMO's driven
    distance ``distance_m`` plus ``base_m`` of earlier incarnations of the vehicle (re-inserted)
    minus ``jump_m``, the part of ``getDistance`` that comes from moves by ``moveToXY``.
    ``blocked_ahead``: the PBP it has just found closed in front of it from the lane before (a
    closed road of a few metres), until the next decision is applied; -1: none.
    ``depart_route``: the SUMO route it was last inserted with, ``waited`` the steps it has waited
    for that insertion so far, ``depart_offset_m`` how far along its first lane a retried
    insertion puts it (counted as driven once SUMO has inserted it).
    ``held``: its last decision held it where it was (the planner's hold action) until the next.
    ``on_net``: SUMO has inserted the vehicle it was last added as (it leaves the network only
    at the end of its route or where the co-simulation removes it; teleports are off).
    """

    vid: str
    start: int
    goal: int
    inserted: bool = False
    done: bool = False
    edge: str = ""
    lane: str = ""
    s: float = 0.0
    in_junction: bool = False
    committed: str = ""
    distance_m: float = 0.0
    base_m: float = 0.0
    jump_m: float = 0.0
    stop: Stop = field(default_factory=Stop)
    hop: Hop | None = None
    move: PendingMove | None = None
    turn_wait: TurnWait | None = None
    reverse: Reverse | None = None
    blocked_ahead: int = -1
    depart_route: str = ""
    waited: int = 0
    depart_offset_m: float = 0.0
    held: bool = False
    on_net: bool = False
    track: list[tuple[float, float, float]] = field(default_factory=list)

    @property
    def cost(self) -> float:
        """Metres driven so far."""
        return self.base_m + self.distance_m - self.jump_m

    def restart_odometer(self) -> None:
        """The vehicle is inserted anew: what it drove so far becomes ``base_m``."""
        self.base_m = self.cost
        self.distance_m = self.jump_m = 0.0
