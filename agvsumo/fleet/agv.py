"""One AGV as the fleet keeps it, the fleet's settings, and the one state classifier."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from agvsumo.errors import AgvsumoError
from agvsumo.sumo.driver import VehicleState
from agvsumo.world.battery import BatterySettings
from agvsumo.world.view import (
    CHARGE,
    CHARGING,
    DROP,
    DWELLING,
    IDLE,
    MOVING,
    PICK,
    WAIT_DROP,
    WAITING,
    Activity,
    Task,
)

Direction = tuple[str, str]

HOLD = 1e9  # s: the hold stop's duration, "forever"
#: m before a segment's end where the hold stop is: the network stores lengths rounded to
#: 0.1 mm, and a stop past the lane's end is refused.
HOLD_SLACK = 1e-3


class ControllerError(AgvsumoError):
    """A controller made a decision the fleet cannot carry out (a bug in the controller)."""


@dataclass(frozen=True)
class FleetSettings:
    dwell: float = 10.0  # s to pick up or drop (report 5.1: as long as driving 10 m)
    top_speed: float = 1.0  # m/s: the AGVs' (agvsumo.sumo.scenario.AGV_VTYPE's maxSpeed)
    reserve_ahead: int = 2  # stations authorised ahead of a moving AGV
    park_after: float = 10.0  # s idle before an AGV drives to a park station
    stall_timeout: float = 300.0  # s with AGVs wanting to move and none moving: a deadlock
    #: s with work some AGV could do and no pick-up or drop: a live-lock (fleet/progress.py)
    progress_timeout: float = math.inf
    clearance: float = 1.5  # m: AGV length + min gap, the body's reach behind its front
    battery: BatterySettings | None = None  # None: no energy accounts (the report's runs)
    #: the fleet moves AGVs on its own (parking, making way, breaking deadlocks); False
    #: when a master control gives every move (VDA 5050): stalls are then recorded, left
    #: to the master control, and do not end the run
    autonomous: bool = True
    #: AGVs may queue one behind the other on one-way segments (fleet/lanes.py)
    lanes: bool = True
    #: dead-end regions of more than one station hold several AGVs (Topology.stacked;
    #: not where a master control gives every move)
    stacks: bool = True
    #: s an AGV waits in a jam before it takes another way (fleet/reroute.py; 0: never)
    reroute_after: float = 0.0
    #: extra metres per AGV waiting on a station or segment, in the routes controllers
    #: plan (fleet/routes.py; 0: static shortest routes)
    route_wait_m: float = 0.0


@dataclass(eq=False, slots=True)
class Agv:
    """An AGV's state. ``path`` is what SUMO drives it along: ``path[0]`` the direction its
    front is on, then the directions it is authorised to drive. ``at``, ``committed_from``
    and ``committed`` are read for every AGV every step, so they are fields, each set in
    one place: ``at`` by :meth:`stand` and :meth:`go`, the committed pair by
    :meth:`extend`."""

    id: str
    index: int
    path: list[Direction]
    held: set[str] = field(default_factory=set)  # stations and zone ids
    zones: set[str] = field(default_factory=set)  # the zone ids among them
    standing: bool = True
    at: str | None = None  # the station it stands on (path[0][1]), None while driving
    plan: list[str] = field(default_factory=list)  # stations after the authorised path
    load: str | None = None
    assigned: str | None = None
    task: Task | None = None  # what it is busy with at its station
    task_transport: str | None = None
    task_until: float = math.inf
    parking: bool = False
    park_target: str | None = None
    park_retry: float = 0.0  # no free park station before this time
    idle_since: float = 0.0
    request: tuple[tuple[str, ...], float] | None = None  # what it waits for, since when
    blocked_by: int | None = None  # index of the AGV standing in the way of its request
    blocked_at: tuple[str, ...] = ()  # that request
    waiting_since: float | None = None  # standing, its request refused since
    detoured: bool = False  # moved aside by the fleet this step
    #: (waiter index, resources, stations): moved off these to let the waiter have them,
    #: it lets the waiter go first (Reservations.blocker), but for those stations of its
    #: move aside that were not yet granted
    gave_way: tuple[int, frozenset[str], frozenset[str]] | None = None
    #: the first stations of its plan are a move to break a cycle, not yet granted: the
    #: move's last station is asked for without what its controller planned after it
    aside: int = 0
    stranded: bool = False  # its battery ran empty: it stands where it is for good
    #: path[-1] is a place in a lane's queue (fleet/lanes.py), not a drive to its end
    #: station, which it does not hold
    queued: bool = False
    #: when its current work began (assigned, or picking up): the older, the higher its
    #: right of way when a cycle is broken (Traffic._break)
    work_since: float = 0.0
    prev: Direction | None = None  # the direction it drove before path[0]
    tail: list[str] = field(default_factory=list)  # stations its body may still cover
    state: VehicleState | None = None  # as SUMO last reported it
    last_offset: float = 0.0
    still_since: float = 0.0  # the last time its front moved
    covers: tuple = ((), ())  # (front direction, stations its body reaches): the monitor's
    # committed_distance of its view, kept while neither the path nor SUMO's state change
    ahead_m: float | None = None  # metres of path[1:], None: to be summed again
    ahead_state: VehicleState | None = None
    ahead: float = 0.0
    committed_from: str = ""
    committed: str = ""

    def __post_init__(self):
        self.at = self.path[0][1] if self.standing else None
        self.committed_from, self.committed = self.path[-1]

    def stand(self) -> None:
        self.standing, self.at = True, self.path[0][1]

    def go(self) -> None:
        self.standing, self.at = False, None

    def extend(self, directions: list[Direction]) -> None:
        """Authorised to drive ``directions`` after its path."""
        self.path.extend(directions)
        self.committed_from, self.committed = directions[-1]
        self.ahead_m = None

    def pass_front(self) -> None:
        """Its front has left ``path[0]`` for ``path[1]``."""
        self.prev = self.path.pop(0)
        self.ahead_m = None
        self.tail.append(self.prev[1])
        self.go()


def state_of(agv: Agv) -> Activity:
    """Idle, moving, waiting, dwelling or charging: the one classification the fleet's time
    per state, its views and its rules use."""
    task = agv.task
    if task in (PICK, DROP):
        return DWELLING
    if not agv.standing:
        return WAITING if agv.waiting_since is not None else MOVING  # (queued in a lane)
    if task == CHARGE:
        return CHARGING
    return WAITING if agv.plan or task == WAIT_DROP else IDLE


def is_idle(agv: Agv) -> bool:
    """Standing with nothing to do (:func:`state_of` is ``idle``). A standing AGV has only
    the direction it stands on in its path: any authorised station sets it going."""
    return agv.standing and not agv.plan and not agv.task


def right_of_way(agv: Agv) -> tuple[int, float]:
    """Who goes first when one of two AGVs must move aside, higher first: loaded, then
    assigned, then the rest; among those, the one whose work began first. Moving the
    lowest each time lets the highest go on and on (PIBT's priorities, Okumura et al.
    2022), where moving whoever was cheapest moved the two of a head-on pair by turns."""
    tier = 2 if agv.load else 1 if agv.assigned else 0
    return tier, -agv.work_since


def is_busy(agv: Agv) -> bool:
    """Working for a transport: assigned to one, carrying one or picking one up."""
    return bool(agv.load or agv.assigned or agv.task == PICK)
