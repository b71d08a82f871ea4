"""What a controller sees (a read-only snapshot of one step) and what it may decide.

Each step the fleet builds a :class:`View`; the controller returns a list of decisions:

* :class:`Append` -- add stations to the end of an AGV's plan (the next station, or more);
* :class:`Reroute` -- replace the part of the plan the AGV is not yet committed to;
* :class:`PickUp` / :class:`Drop` -- at a standing AGV's station, with an empty plan;
* :class:`Stay` -- drop the uncommitted plan: stop at the next committed station;
* :class:`Charge` -- at a standing AGV's charge station, with an empty plan (batteries on);
  :class:`StopCharge` ends a charge where the AGV stands (a master control's stopCharging);
* :class:`Assign` / :class:`Consider` -- what the AGV works for, recorded for the measures
  (a binding assignment, or the field method's current most important transport);
  ``Consider(agv, None)`` also ends a binding assignment not yet picked up (CNET's AGV
  that finds its packet taken by another, after messages went astray).

An AGV is *committed* to the stations it holds reservations for (SUMO already drives it
there): ``AgvView.committed`` is the last of them, or the station it stands on, and
``AgvView.committed_distance`` the metres still to drive to reach it. Plans continue from
there.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from types import MappingProxyType

import numpy as np

from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.world.battery import BatterySettings


class Activity(StrEnum):
    """What an AGV does (the one classifier: :func:`agvsumo.fleet.agv.state_of`); equal to
    its name as a string, so files and messages carry the name."""

    IDLE = "idle"
    MOVING = "moving"
    WAITING = "waiting"
    DWELLING = "dwelling"  # picking up or dropping
    CHARGING = "charging"  # standing on a charge station with the charge task (batteries on)


IDLE, MOVING, WAITING = Activity.IDLE, Activity.MOVING, Activity.WAITING
DWELLING, CHARGING = Activity.DWELLING, Activity.CHARGING


class Task(StrEnum):
    """What an AGV is busy with at the station it stands on (``None``: nothing)."""

    PICK = "pick"
    DROP = "drop"
    WAIT_DROP = "wait-drop"  # loaded at its drop location while the last packet lies there
    CHARGE = "charge"


# (the members as module names: ``Task.PICK`` costs about 0.1 us a lookup in Python 3.11,
# against 0.01 us for a module name, and the fleet compares tasks for every AGV every step)
PICK, DROP, WAIT_DROP, CHARGE = Task.PICK, Task.DROP, Task.WAIT_DROP, Task.CHARGE


@dataclass(frozen=True)
class AgvView:
    """One AGV as a controller sees it. (The fleet serves the same fields live, computed
    when read: see :class:`agvsumo.fleet.LiveAgvView`.)"""

    id: str
    index: int
    station: str | None  # the station it stands on, None while driving
    edge: tuple[str, str]  # the segment direction its front is on
    offset: float  # m driven along ``edge``
    x: float
    y: float
    state: Activity
    load: str | None  # the transport it carries
    load_drop: str | None  # that transport's drop location
    committed: str  # last station it is committed to (see module doc)
    committed_from: str  # the station it reaches ``committed`` from
    committed_distance: float  # m to drive to reach ``committed``
    plan: tuple[str, ...]  # stations after ``committed`` it intends to visit
    task: Task | None  # while busy at a station
    parking: bool  # driving to (or standing on) a park station by the fleet's rule
    detoured: bool  # the fleet moved it aside to resolve a deadlock this step
    soc: float | None = None  # state of charge, percent; None without batteries
    speed: float = 0.0  # m/s, as SUMO last reported it
    waiting_for: str | None = None  # the AGV standing in the way of its next reservation

    @property
    def xy(self) -> tuple[float, float]:
        return self.x, self.y

    @classmethod
    def copy_of(cls, agv) -> AgvView:
        """A frozen copy of an AGV view (of the fleet's live one: what it shows now)."""
        return cls(**{name: getattr(agv, name) for name in cls.__dataclass_fields__})


@dataclass(frozen=True)
class TransportView:
    id: str
    pick: str
    drop: str
    priority: int  # current priority, grown with age (report 4.3.2)
    initial_priority: int
    created: float
    state: str  # waiting | picking


@dataclass(frozen=True)
class View:
    time: float
    step: int
    step_length: float
    agvs: tuple[AgvView, ...]  # in fleet order: agvs[i].index == i
    transports: MappingProxyType  # id -> TransportView, those not yet picked up
    layout: Layout
    distances: Distances
    drop_occupied: frozenset[str]  # drop locations still holding a dropped packet
    ready: tuple[int, ...]  # indices of AGVs standing at a station with no plan and no task
    positions_of: Callable[[], np.ndarray] | None = None  # the fleet's, all AGVs at once
    battery: BatterySettings | None = None  # the AGVs' batteries; None: no energy model
    dwell: float = 10.0  # s a pick-up or drop takes (the run's dwell setting)
    top_speed: float = 1.0  # m/s: the AGVs' top speed
    #: (time, a, b) -> route; None: static shortest routes (agvsumo.fleet.routes)
    router: Callable[[float, str, str], list[str]] | None = None

    def agv(self, agv_id: str) -> AgvView:
        return self.agvs[int(agv_id.removeprefix("agv"))]

    def route(self, a: str, b: str) -> list[str]:
        """The stations of the route an AGV should drive from ``a`` to ``b``, both
        included: the static shortest one, or with ``route_wait_m`` one that sees the
        fleet's waits (:mod:`agvsumo.fleet.routes`)."""
        if self.router is None:
            return self.distances.path(a, b)
        return self.router(self.time, a, b)

    def positions(self) -> np.ndarray:
        """Every AGV's ``xy`` in fleet order, as an (n, 2) array (not to be written to)."""
        if self.positions_of is not None:
            return self.positions_of()
        return np.array([a.xy for a in self.agvs], float).reshape(-1, 2)


@dataclass(frozen=True)
class Append:
    agv: str
    stations: tuple[str, ...]


@dataclass(frozen=True)
class Reroute:
    agv: str
    stations: tuple[str, ...]


@dataclass(frozen=True)
class PickUp:
    agv: str
    transport: str


@dataclass(frozen=True)
class Drop:
    agv: str


@dataclass(frozen=True)
class Stay:
    agv: str


@dataclass(frozen=True)
class Charge:
    """Charge on the charge station the AGV stands on, free, until the battery is at its
    full level (:class:`~agvsumo.world.battery.BatterySettings`) or a new plan sends it away."""

    agv: str


@dataclass(frozen=True)
class StopCharge:
    agv: str


@dataclass(frozen=True)
class Assign:
    agv: str
    transport: str


@dataclass(frozen=True)
class Consider:
    agv: str
    transport: str | None


Decision = Append | Reroute | PickUp | Drop | Stay | Charge | StopCharge | Assign | Consider
