"""What controllers see of the fleet: live, read-only views of the AGVs, and each step's
:class:`~agvsumo.world.view.View`."""

from __future__ import annotations

from operator import attrgetter
from types import MappingProxyType

from agvsumo.fleet.agv import Agv, state_of
from agvsumo.world.transports import TransportBook
from agvsumo.world.view import TransportView


class LiveAgvView:
    """An :class:`~agvsumo.world.view.AgvView` read straight from the fleet's state: the same
    fields, computed when asked, read-only. One per AGV for the whole run, so a step costs
    nothing for the AGVs a controller does not look at."""

    __slots__ = ("_agv", "_fleet", "id", "index")

    def __init__(self, fleet, agv: Agv):
        self.id, self.index, self._fleet = agv.id, agv.index, fleet
        self._agv = agv  # last: from here on the view is read-only

    def __setattr__(self, name, value):
        if hasattr(self, "_agv"):
            raise AttributeError("an AGV view is read-only")
        object.__setattr__(self, name, value)

    station = property(attrgetter("_agv.at"), doc="the station it stands on, or None")

    @property
    def edge(self) -> tuple[str, str]:
        return self._agv.path[0]

    @property
    def offset(self) -> float:
        agv = self._agv
        return agv.state.offset if agv.state else self._fleet.length[agv.path[0]]

    @property
    def xy(self) -> tuple[float, float]:
        x, y = self._fleet.positions()[self.index].tolist()  # computed once per step
        return x, y

    @property
    def x(self) -> float:
        return self.xy[0]

    @property
    def y(self) -> float:
        return self.xy[1]

    @property
    def state(self) -> str:
        return state_of(self._agv)

    # plain fields of the AGV, read without a Python call (the controllers read them for
    # every AGV every step)
    load = property(attrgetter("_agv.load"), doc="the transport it carries")
    task = property(attrgetter("_agv.task"), doc="pick | drop | wait-drop while busy")
    parking = property(attrgetter("_agv.parking"), doc="on its way to (or on) a park station")
    detoured = property(attrgetter("_agv.detoured"), doc="moved aside this step")

    @property
    def load_drop(self) -> str | None:
        load = self._agv.load
        return (self._fleet.book.all[load].drop or None) if load else None

    committed = property(attrgetter("_agv.committed"), doc="the last station it holds")
    committed_from = property(attrgetter("_agv.committed_from"), doc="the one before it")

    @property
    def committed_distance(self) -> float:
        agv = self._agv
        rest = agv.ahead_m
        if rest is not None and agv.ahead_state is agv.state:  # neither path nor state changed
            return agv.ahead
        length = self._fleet.length
        if rest is None:  # the path changed
            rest = agv.ahead_m = sum(length[d] for d in agv.path[1:])
        first = length[agv.path[0]]
        offset = agv.state.offset if agv.state else first  # self.offset
        agv.ahead, agv.ahead_state = max(0.0, first - offset + rest), agv.state
        return agv.ahead

    @property
    def soc(self) -> float | None:
        energy = self._fleet.energy
        return None if energy is None else energy.pct(self.index)

    @property
    def speed(self) -> float:
        state = self._agv.state
        return state.speed if state else 0.0

    @property
    def waiting_for(self) -> str | None:
        other = self._agv.blocked_by
        return None if other is None else self._fleet.agvs[other].id

    @property
    def plan(self) -> tuple[str, ...]:
        return tuple(self._agv.plan)

    def __repr__(self) -> str:
        return f"<AgvView {self.id} at {self.edge} {self.state}>"


class TransportViews:
    """The views of the open transports, rebuilt only when a transport's priority or
    state changed (most keep both for many steps)."""

    def __init__(self, book: TransportBook):
        self.book = book
        self._cache: dict[str, TransportView] = {}  # open ones, last built

    def now(self, now: float) -> MappingProxyType:
        transports = {}
        cache, period = self._cache, self.book.period
        for t in self.book.open.values():
            tv = cache.get(t.id)
            priority = t.priority(now, period)
            if tv is None or tv.priority != priority or tv.state != t.state:
                tv = cache[t.id] = TransportView(
                    t.id, t.pick, t.drop, priority, t.initial_priority, t.created, t.state
                )
            transports[t.id] = tv
        if len(cache) != len(transports):
            for tid in [tid for tid in cache if tid not in transports]:
                del cache[tid]  # picked up
        return MappingProxyType(transports)
