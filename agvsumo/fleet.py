"""The AGVs as SUMO drives them, made safe: reservations, hold stops, dwell, deadlocks.

Controllers talk to the fleet (decisions from :mod:`agvsumo.view`), never to SUMO.

Driving. Each AGV's SUMO route runs from its current edge to the end of the last segment it
is *authorised* to drive, where a hold stop of practically infinite duration waits (a
vehicle at the end of its route would leave SUMO). Authorising one more station extends the
route by one edge and moves the hold stop (``shared/SUMO-NOTES.md``). Dwell times and idling
are simply standing at the hold stop. The fleet keeps the route on the Python side.

Reservations (the rules SUMO lacks):

* a station holds one AGV: an AGV enters a segment only once it holds its end station; it
  holds the station it stands on and releases a station once its body (length + min gap)
  has left it;
* a bidirectional segment, or a chain of them joined at stations where nothing else meets,
  is one track: an AGV enters it only holding the whole chain, and releases the chain once
  its body has left it; so two AGVs never meet head-on;
* an AGV never waits in front of a chain it needs: when its plan enters a chain right after
  the next station, that station, the chain and the chain's first station are reserved
  together, or none of them;
* up to ``reserve_ahead`` stations are authorised ahead of a moving AGV, so it drives
  through stations without stopping when the way is free.

Idle AGVs. An AGV standing with nothing to do for ``park_after`` seconds off a park station
drives to the nearest free park station (by route distance; one AGV per park; if another
AGV takes that station meanwhile, it picks the next free one). An idle AGV
that another AGV waits for makes way at once: to a free park station, else to a free next
station, else to a next station held by another idle AGV, which then makes way in turn.

Deadlocks. Each step the fleet follows who waits for whom. A cycle of standing AGVs (a moving
one still frees what its body leaves behind) is recorded as a
``deadlock`` event (time, AGVs, stations) and resolved by one documented rule: the first AGV
of the cycle (by fleet index) that is not busy at its station and has a free next station
other than the one it waits for is sent there (a ``detour``); failing that, a member that
only drives to a park station gives that trip up; failing that, the first member with a
next station held by an idle AGV is sent there (the idle AGV then makes way); its plan is
dropped
and its controller plans again from there. If no AGV of the cycle can move, or AGVs want to
move and none of them has moved for ``stall_timeout`` seconds (a slow queue that still moves
is no deadlock), the run ends with status ``deadlock``. SUMO never teleports an AGV
(``--time-to-teleport -1``).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from operator import attrgetter
from types import MappingProxyType

import networkx as nx
import numpy as np

from agvsumo.distances import Distances
from agvsumo.errors import AgvsumoError
from agvsumo.layout import Layout, edge_id
from agvsumo.metrics import Recorder
from agvsumo.sumo import Sumo, VehicleState
from agvsumo.transports import CARRIED, PICKING, TransportBook
from agvsumo.view import (
    DWELLING,
    IDLE,
    MOVING,
    WAITING,
    Append,
    Assign,
    Consider,
    Decision,
    Drop,
    PickUp,
    Reroute,
    Stay,
    TransportView,
    View,
)

HOLD = 1e9  # s: the hold stop's duration, "forever"
#: m before a segment's end where the hold stop is: the network stores lengths rounded to
#: 0.1 mm, and a stop past the lane's end is refused.
HOLD_SLACK = 1e-3


class ControllerError(AgvsumoError):
    """A controller made a decision the fleet cannot carry out (a bug in the controller)."""


@dataclass(frozen=True)
class FleetSettings:
    dwell: float = 10.0  # s to pick up or drop (report 5.1: as long as driving 10 m)
    reserve_ahead: int = 2  # stations authorised ahead of a moving AGV
    park_after: float = 10.0  # s idle before an AGV drives to a park station
    stall_timeout: float = 300.0  # s with AGVs wanting to move and none moving: a deadlock
    clearance: float = 1.5  # m: AGV length + min gap, the body's reach behind its front


@dataclass
class Agv:
    id: str
    index: int
    path: list[tuple[str, str]]  # path[0]: the direction its front is on; then authorised
    held: set[str] = field(default_factory=set)  # stations and chain ids
    chains: set[str] = field(default_factory=set)  # the chain ids among them
    standing: bool = True  # set only through stand() and go()
    at: str | None = None  # the station it stands on: path[0][1] while standing, else None
    plan: list[str] = field(default_factory=list)
    load: str | None = None
    assigned: str | None = None
    task: str | None = None  # pick | drop | wait-drop
    task_transport: str | None = None
    task_until: float = math.inf
    parking: bool = False
    park_target: str | None = None
    idle_since: float = 0.0
    blocked_by: int | None = None  # index of the AGV holding what it waits for
    blocked_at: tuple[str, ...] = ()
    waiting_since: float | None = None
    request: tuple[tuple[str, ...], float] | None = None  # what it waits for, since when
    detoured: bool = False
    prev: tuple[str, str] | None = None  # the direction it drove before path[0]
    tail: list[str] = field(default_factory=list)  # stations its body may still cover
    state: VehicleState | None = None
    last_offset: float = 0.0
    still_since: float = 0.0
    park_retry: float = 0.0  # no free park station before this time
    covers: tuple = ((), ())  # (direction, stations its body reaches): see Fleet.sync
    ahead_m: float | None = None  # metres of path[1:], None: to be summed again
    ahead_state: VehicleState | None = None  # the state ``ahead`` was computed for
    ahead: float = 0.0  # LiveAgvView.committed_distance, while path and state are the same

    # path[-1], the last direction it is committed to (changes only as the path grows)
    committed_from: str = ""
    committed: str = ""

    def __post_init__(self):
        self.at = self.path[0][1] if self.standing else None
        self.committed_from, self.committed = self.path[-1]

    def stand(self) -> None:
        self.standing, self.at = True, self.path[0][1]

    def go(self) -> None:
        self.standing, self.at = False, None


class Fleet:
    """All AGVs of a run, between the controller and SUMO."""

    def __init__(
        self,
        layout: Layout,
        distances: Distances,
        sumo: Sumo,
        starts: list[str],
        book: TransportBook,
        recorder: Recorder,
        settings: FleetSettings,
    ):
        self.layout = layout
        self.distances = distances
        self.sumo = sumo
        self.book = book
        self.rec = recorder
        self.settings = settings
        self.length = distances.length
        self.chain = _chains(layout)
        self.parks = layout.parks
        self.park_index = {p: distances.index[p] for p in self.parks}
        self.park_set = frozenset(self.parks)
        self.edge_dir = {edge_id(u, v): (u, v) for u, v, _ in layout.directions()}
        self.edge_name = {d: e for e, d in self.edge_dir.items()}
        self.owner: dict[str, int] = {}
        # who waits for a resource, with (since, index): the earliest waiter goes first
        self.queue: dict[str, dict[int, tuple[float, int]]] = {}
        self.agvs: list[Agv] = []
        for i, station in enumerate(starts):
            pred = next(iter(layout.graph.predecessors(station)))
            agv = Agv(f"agv{i}", i, [(pred, station)])
            self.agvs.append(agv)
            self._acquire(agv, [station])
        self._views = tuple(LiveAgvView(self, a) for a in self.agvs)
        self.time = 0.0
        self.status = "ok"
        self.state_seconds = {IDLE: 0.0, MOVING: 0.0, WAITING: 0.0, DWELLING: 0.0}
        self.busy_seconds = 0.0
        self.collisions = 0
        self.teleports = 0
        self.shared_station_steps = 0
        self.head_on_steps = 0
        self._cycles: set[frozenset[int]] = set()
        self._by_id = {a.id: a for a in self.agvs}
        self._detoured: list[Agv] = []  # AGVs whose detoured flag is set
        self._entered = False  # every AGV has been seen in SUMO
        self._coverage = Coverage(self.chain)
        self.ids = tuple(a.id for a in self.agvs)
        self._transport_views: dict[str, TransportView] = {}  # open ones, last built
        # for positions(): per direction its start's x, y and the x, y it spans; each AGV's
        # path[0] (as a row of _spans) and its offset on it, as SUMO last reported them (the
        # AGV's length along path[0] before it entered)
        st = layout.stations
        directions = [(u, v) for u, v, _ in layout.directions()]
        self._row_of = {d: k for k, d in enumerate(directions)}
        self._spans = np.array(
            [(st[u].x, st[u].y, st[v].x - st[u].x, st[v].y - st[u].y) for u, v in directions],
            float,
        ).reshape(-1, 4)
        self._lengths = np.array([self.length[d] for d in directions], float)
        self._front = [self._row_of[a.path[0]] for a in self.agvs]
        self._front_offset = [self.length[a.path[0]] for a in self.agvs]
        self._xy: np.ndarray | None = None  # positions() since the last sync
        self.last_progress = 0.0  # the last time an AGV that wants to move moved

    # ------------------------------------------------------------ reading SUMO

    def sync(self, now: float, dt: float) -> None:
        """Read SUMO's state after a step: progress, releases, arrivals, finished tasks.

        Only AGVs SUMO reports are looked at for progress: those put to rest
        (:meth:`Sumo.rest`) stand at their hold stop, so nothing about them changes. A
        standing AGV's ``still_since`` is "now"; for a resting one that is implied and set
        when it drives off (:meth:`_send_route`)."""
        self.time = now
        states = self.sumo.vehicles(len(self.agvs))
        if self.sumo.count() != len(self.agvs) or self.sumo.arrived():
            raise AgvsumoError(f"AGVs left the simulation at t={now:g}")
        for agv in self._detoured:
            agv.detoured = False
        self._detoured.clear()
        by_id, coverage = self._by_id, self._coverage
        edge_dir, length, clearance = self.edge_dir, self.length, self.settings.clearance
        front, front_offset, row_of = self._front, self._front_offset, self._row_of
        self._xy = None
        for vid, st in states.items():
            agv = by_id[vid]
            old = agv.state
            if st != old:
                edge, offset, stopped, _ = st
                if (
                    old is None
                    or edge != old.edge
                    or agv.tail
                    or agv.chains
                    or stopped != old.stopped
                    or len(agv.path) == 1
                ):
                    self._progress(agv, st)
                else:  # cruising along one segment: only the front moved
                    agv.still_since = now
                    agv.last_offset = offset
                agv.state = st
                front[agv.index] = row_of[agv.path[0]]
                front_offset[agv.index] = offset
                # what it covers: the segment direction it is on and the stations its
                # body (with its min gap) reaches, from SUMO's position alone
                d = edge_dir[edge]
                near_end = (d[1],) if offset >= length[d] - 0.5 else ()
                covers = d, near_end + ((d[0],) if offset < clearance else ())
                if covers != agv.covers:
                    coverage.move(agv.covers, covers)
                    agv.covers = covers
            elif agv.standing:
                agv.still_since = now
                if st.stopped:
                    self.sumo.rest(vid)  # held at its stop: no need to read it again
        if not self._entered:
            for agv in self.agvs:
                if agv.state is None:
                    raise AgvsumoError(f"{agv.id} did not enter the simulation")
            self._entered = True
        idle = moving = waiting = dwelling = busy = 0
        for agv in self.agvs:  # idle / moving / waiting / dwelling, busy
            task = agv.task
            if task:
                self._finish_task(agv, now)
                task = agv.task
            if task == "pick" or task == "drop":
                dwelling += 1
            elif not agv.standing:
                moving += 1
            elif agv.plan or task == "wait-drop":
                waiting += 1
            else:
                idle += 1
            if agv.load or agv.assigned or task == "pick":
                busy += 1
        seconds = self.state_seconds
        seconds[IDLE] += idle * dt
        seconds[MOVING] += moving * dt
        seconds[WAITING] += waiting * dt
        seconds[DWELLING] += dwelling * dt
        self.busy_seconds += busy * dt
        self._check_invariants()
        self.collisions += len(self.sumo.collisions())
        teleported = self.sumo.teleports()
        if teleported:  # never with --time-to-teleport -1; if it happens, it is a deadlock
            self.teleports += teleported
            self.rec.event(now, "deadlock", None, None, "teleport")
            self.status = "deadlock"

    def _progress(self, agv: Agv, st: VehicleState) -> None:
        while self.edge_dir[st.edge] != agv.path[0]:
            if len(agv.path) == 1:
                break  # never skip past the authorised path
            agv.prev = agv.path.pop(0)
            agv.ahead_m = None
            agv.tail.append(agv.prev[1])
            agv.go()
        # arrival at the end of the authorised path (before releasing: standing matters)
        last = agv.path[0]
        at_end = len(agv.path) == 1 and st.offset >= self.length[last] - 10 * HOLD_SLACK
        if at_end and (st.stopped or st.speed < 1e-3) and not agv.standing:
            agv.stand()
            agv.idle_since = self.time
        # release what the body has left behind
        clear = st.offset >= min(self.settings.clearance, self.length[agv.path[0]])
        if agv.tail:
            keep_tail = None if clear else agv.path[0][0]
            ahead = {d[1] for d in agv.path}
            for s in list(agv.tail):
                if s != keep_tail and s not in ahead:
                    self._release(agv, s)
                    agv.tail.remove(s)
        if agv.chains:
            # an AGV standing on a station covers the chain only within that station's zone
            moving_on = agv.path[1:] if agv.standing else agv.path
            needed = {self.chain[d] for d in moving_on if d in self.chain}
            if not clear and agv.prev in self.chain:
                needed.add(self.chain[agv.prev])
            for res in [r for r in agv.chains if r not in needed]:
                self._release(agv, res)
        if abs(st.offset - agv.last_offset) > 1e-6 or agv.standing:
            agv.still_since = self.time
        agv.last_offset = st.offset

    def _finish_task(self, agv: Agv, now: float) -> None:
        if agv.task == "pick" and now >= agv.task_until - 1e-9:
            t = self.book.all[agv.task_transport]
            t.state = CARRIED
            agv.load = t.id
            agv.task = agv.task_transport = None
            self.rec.event(now, "picked", agv.id, t.id, self.station_of(agv))
            agv.idle_since = now
        elif agv.task == "wait-drop":
            station = self.station_of(agv)
            if station not in self.book.dropped_packets:
                self._start_drop(agv, now)
        elif agv.task == "drop" and now >= agv.task_until - 1e-9:
            t = self.book.all[agv.task_transport]
            station = self.station_of(agv)
            t.state = "dropped"
            self.book.dropped_packets[station] = t.id
            agv.load = agv.task = agv.task_transport = None
            if agv.assigned == t.id:
                agv.assigned = None
            self.rec.event(now, "dropped", agv.id, t.id, station)
            self.rec.event(now, "trip", agv.id, None, station, self.sumo.odometer(agv.id))
            agv.idle_since = now

    def _check_invariants(self) -> None:
        """Shared stations and head-on meetings, measured from SUMO's positions alone (kept
        up to date in :meth:`sync` for the AGVs that moved, see :class:`Coverage`)."""
        self.shared_station_steps += self._coverage.shared
        self.head_on_steps += self._coverage.head_on

    # ------------------------------------------------------------ the view

    def station_of(self, agv: Agv) -> str | None:
        return agv.at

    def view(self, step: int, step_length: float) -> View:
        agvs = self._views
        transports = {}
        cache, now, period = self._transport_views, self.time, self.book.period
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
        return View(
            self.time,
            step,
            step_length,
            agvs,
            MappingProxyType(transports),
            self.layout,
            self.distances,
            frozenset(self.book.dropped_packets),
            tuple(a.index for a in self.agvs if a.standing and not a.plan and not a.task),
            self.positions,
        )

    def positions(self) -> np.ndarray:
        """Each AGV's (x, y) in fleet order, an (n, 2) array, read-only, computed once per
        step (its view's ``xy``): its front on path[0] as SUMO last reported it, the
        direction's start + min(1, offset / length) * its span."""
        if self._xy is None:
            rows = np.array(self._front, np.intp)
            span = self._spans[rows]  # x, y, dx, dy
            frac = np.array(self._front_offset, float)
            frac /= self._lengths[rows]
            np.minimum(frac, 1.0, out=frac)
            xy = span[:, 2:] * frac[:, None]
            xy += span[:, :2]  # x + frac * dx (addition commutes exactly)
            xy.flags.writeable = False
            self._xy = xy
        return self._xy

    # ------------------------------------------------------------ decisions

    def apply(self, decisions: list[Decision]) -> None:
        for d in decisions:
            agv = self._agv(d.agv)
            if isinstance(d, Append):
                if agv.parking:
                    self._unpark(agv)
                self._check_path(agv, agv.plan[-1] if agv.plan else agv.path[-1][1], d.stations)
                agv.plan.extend(d.stations)
            elif isinstance(d, Reroute):
                self._unpark(agv)
                self._check_path(agv, agv.path[-1][1], d.stations)
                agv.plan = list(d.stations)
            elif isinstance(d, Stay):
                self._unpark(agv)
                agv.plan.clear()
            elif isinstance(d, PickUp):
                self._pick_up(agv, d.transport)
            elif isinstance(d, Drop):
                self._drop(agv)
            elif isinstance(d, Assign):
                agv.assigned = d.transport
                self.rec.event(self.time, "considered", agv.id, d.transport, None)
                self.rec.event(self.time, "assigned", agv.id, d.transport, None)
            elif isinstance(d, Consider):
                self.rec.event(self.time, "considered", agv.id, d.transport, None)
            else:
                raise ControllerError(f"unknown decision {d!r}")

    def _agv(self, agv_id: str) -> Agv:
        try:
            return self.agvs[int(agv_id.removeprefix("agv"))]
        except (ValueError, IndexError):
            raise ControllerError(f"no AGV {agv_id!r}") from None

    def _check_path(self, agv: Agv, start: str, stations: tuple[str, ...]) -> None:
        prev = start
        for s in stations:
            if (prev, s) not in self.length:
                raise ControllerError(f"{agv.id}: no segment {prev!r} -> {s!r} in its plan")
            prev = s

    def _unpark(self, agv: Agv) -> None:
        if agv.parking:
            agv.parking = False
            agv.park_target = None
            agv.plan.clear()

    def _standing_free(self, agv: Agv, what: str) -> str:
        if not agv.standing or agv.plan or len(agv.path) != 1 or agv.task:
            raise ControllerError(f"{agv.id} cannot {what}: it is not standing free at a station")
        return agv.path[0][1]

    def _pick_up(self, agv: Agv, tid: str) -> None:
        station = self._standing_free(agv, "pick up")
        t = self.book.open.get(tid)
        if agv.load or t is None or t.pick != station:
            raise ControllerError(f"{agv.id} cannot pick up {tid} at {station}")
        del self.book.open[tid]
        t.state = PICKING
        t.agv = agv.id
        agv.task, agv.task_transport = "pick", tid
        agv.task_until = self.time + self.settings.dwell
        agv.parking = False
        self.rec.event(self.time, "pickup", agv.id, tid, station, self.sumo.odometer(agv.id))

    def _drop(self, agv: Agv) -> None:
        station = self._standing_free(agv, "drop")
        if agv.load is None or self.book.all[agv.load].drop != station:
            raise ControllerError(f"{agv.id} cannot drop at {station}")
        agv.task, agv.task_transport = "wait-drop", agv.load
        if station not in self.book.dropped_packets:
            self._start_drop(agv, self.time)

    def _start_drop(self, agv: Agv, now: float) -> None:
        agv.task = "drop"
        agv.task_until = now + self.settings.dwell
        self.rec.event(now, "drop", agv.id, agv.task_transport, self.station_of(agv))

    # ------------------------------------------------------------ moving

    def advance(self) -> None:
        """Authorise what the plans ask for, park idle AGVs, resolve blocks and deadlocks."""
        horizon = self.settings.reserve_ahead
        owner, now, park_after = self.owner, self.time, self.settings.park_after
        parks, park_set = self.parks, self.park_set
        for agv in self.agvs:
            if agv.parking and agv.plan and owner.get(agv.park_target, agv.index) != agv.index:
                self._unpark(agv)  # another AGV took its park station: find another one
                self._send_to_park(agv)
            if (  # idle for park_after off a park station, with no load duty: go and park
                agv.standing
                and not agv.plan
                and not agv.task
                and len(agv.path) == 1
                and not agv.load
                and not agv.assigned
                and parks
                and agv.path[0][1] not in park_set
                and now - agv.idle_since >= park_after
                and now >= agv.park_retry
                and not self._send_to_park(agv)
            ):
                agv.park_retry = now + park_after  # all taken: look again later
            if agv.request is None and len(agv.path) - agv.standing >= horizon:
                agv.blocked_by = agv.waiting_since = None  # full horizon: nothing to reserve
            elif agv.plan or agv.request is not None or agv.blocked_by is not None:
                self._authorise(agv)
            if (  # idle (see _idle) and waiting for nothing: blocks nobody's way now
                agv.request is None
                and agv.standing
                and not agv.plan
                and not agv.task
                and len(agv.path) == 1
            ):
                agv.blocked_by, agv.blocked_at = None, ()
        self._make_way()
        self._resolve_deadlocks()

    def _authorise(self, agv: Agv) -> None:
        if (
            agv.request is None
            and not agv.task
            and len(agv.path) - agv.standing >= self.settings.reserve_ahead
        ):
            agv.blocked_by, agv.waiting_since = None, None
            return  # cruising with a full horizon: nothing to reserve yet
        agv.blocked_by, agv.blocked_at = None, ()
        if agv.task or not agv.plan:
            self._dequeue(agv)
        if agv.task:
            return
        changed = False
        plan, path, chain = agv.plan, agv.path, self.chain
        horizon = self.settings.reserve_ahead + (1 if agv.standing else 0)
        while plan and len(path) < horizon:
            start, first = path[-1][1], plan[0]
            if len(plan) > 1 and (first, plan[1]) in chain:
                steps = [first, plan[1]]  # never wait in front of a chain: take it too
                dirs = [(start, first), (first, plan[1])]
            else:
                steps, dirs = [first], [(start, first)]
            if any(d in path for d in dirs):
                break  # SUMO would put the hold stop on the first occurrence of the edge
            need = tuple(steps) + tuple(sorted({chain[d] for d in dirs if d in chain}))
            blocker = self._blocker(agv, need)
            if blocker is not None:
                agv.blocked_by, agv.blocked_at = blocker, need
                self._enqueue(agv, need)
                break
            self._dequeue(agv)
            self._acquire(agv, list(need))
            del plan[: len(steps)]
            path.extend(dirs)
            agv.committed_from, agv.committed = dirs[-1]
            agv.ahead_m = None
            changed = True
        if changed:
            self._send_route(agv)
        # waiting = standing with somewhere to go; blocked further ahead while moving is not
        if agv.blocked_by is not None and agv.standing and not changed:
            if agv.waiting_since is None:
                agv.waiting_since = self.time
        else:
            agv.waiting_since = None

    def _blocker(self, agv: Agv, need: tuple[str, ...]) -> int | None:
        """Who stands in the way of ``need``: a holder, or an earlier waiter (first come,
        first served, so an AGV merging from a siding is not starved by the aisle)."""
        mine = agv.request[1] if agv.request and agv.request[0] == need else self.time
        for r in need:
            holder = self.owner.get(r, agv.index)
            if holder != agv.index:
                return holder
        for r in need:
            for other, key in self.queue.get(r, {}).items():
                if other == agv.index or key >= (mine, agv.index):
                    continue
                theirs = self.agvs[other].request
                if theirs and any(self.owner.get(x) == agv.index for x in theirs[0]):
                    continue  # it waits for me as well: going first is the only way out
                return other
        return None

    def _enqueue(self, agv: Agv, need: tuple[str, ...]) -> None:
        if agv.request is None or agv.request[0] != need:
            self._dequeue(agv)
            agv.request = (need, self.time)
            for r in need:
                self.queue.setdefault(r, {})[agv.index] = (self.time, agv.index)

    def _dequeue(self, agv: Agv) -> None:
        if agv.request is not None:
            for r in agv.request[0]:
                waiters = self.queue.get(r)
                if waiters is not None:
                    waiters.pop(agv.index, None)
                    if not waiters:
                        del self.queue[r]
            agv.request = None

    def _send_route(self, agv: Agv) -> None:
        if agv.standing:  # what sync leaves on a standing AGV, one at rest included
            agv.still_since = self.time
        last = agv.path[-1]
        name = self.edge_name
        self.sumo.drive(agv.id, [name[d] for d in agv.path], name[last],
                        self.length[last] - HOLD_SLACK, hold=HOLD)  # fmt: skip
        agv.go()

    def _acquire(self, agv: Agv, resources: list[str]) -> None:
        for r in resources:
            self.owner[r] = agv.index
            agv.held.add(r)
            if r.startswith("chain:"):
                agv.chains.add(r)

    def _release(self, agv: Agv, resource: str) -> None:
        if self.owner.get(resource) == agv.index:
            del self.owner[resource]
        agv.held.discard(resource)
        agv.chains.discard(resource)

    def _idle(self, agv: Agv) -> bool:
        return agv.standing and not agv.plan and not agv.task and len(agv.path) == 1

    def _send_to_park(self, agv: Agv, avoid: frozenset[str] = frozenset()) -> bool:
        """Plan the way to the nearest free park station whose route uses nothing in
        ``avoid`` (what a waiting AGV needs: driving through it would block it again).
        The way starts where the AGV is committed to (the end of its authorised path)."""
        here = agv.path[-1][1]
        taken = {a.park_target for a in self.agvs if a.parking and a is not agv}
        row = self.distances.matrix[self.distances.index[here]]
        free = sorted(
            (row[self.park_index[p]], k, p)
            for k, p in enumerate(self.parks)
            if p != here and p not in taken and self.owner.get(p, agv.index) == agv.index
        )
        target = route = None
        for _, _, p in free:  # nearest first; a route is built only for the candidates
            route = self.distances.path(here, p)
            if not avoid or not self._uses(route, avoid):
                target = p
                break
        if target is None:
            return False
        agv.plan = route[1:]
        agv.parking, agv.park_target = True, target
        self.rec.event(self.time, "park", agv.id, None, target)
        return True

    def _uses(self, route: list[str], resources: frozenset[str]) -> bool:
        dirs = list(itertools.pairwise(route))
        return any(s in resources for s in route[1:]) or any(
            self.chain.get(d) in resources for d in dirs
        )

    def _make_way(self) -> None:
        """Idle AGVs that others wait for move on. One that cannot (every next station is
        taken) waits, in the wait-for graph, for the holder of its first next station: a
        ring of AGVs closed by an idle one is then a cycle, and a deadlock to resolve.
        (Idle AGVs that wait for nothing have been unblocked in :meth:`advance`.)"""
        for agv in list(self.agvs):
            if agv.blocked_by is None:
                continue
            other = self.agvs[agv.blocked_by]
            if not self._idle(other) or other.load or other.assigned or other.blocked_by:
                continue
            avoid = frozenset(agv.blocked_at)
            if self._send_to_park(other, avoid) or self._step_aside(other, avoid, False):
                self.rec.event(self.time, "make_way", other.id, None, other.path[0][1])
                self._authorise(other)
            else:
                here = other.path[0][1]
                nxt = min(self.layout.graph.successors(here))
                holder = self.owner.get(nxt)
                if holder is not None and holder != other.index:
                    other.blocked_by, other.blocked_at = holder, (nxt,)

    def _step_aside(self, agv: Agv, avoid: set[str], only_free: bool = True) -> bool:
        """Plan a move to a next station outside ``avoid``: a free one if there is one, else
        (unless ``only_free``) one whose holder is idle and will make way in turn."""
        here = agv.path[0][1]
        options = []
        for nxt in sorted(self.layout.graph.successors(here)):
            if nxt in avoid:
                continue
            need = [nxt] + ([self.chain[here, nxt]] if (here, nxt) in self.chain else [])
            holders = {self.owner[r] for r in need if r in self.owner} - {agv.index}
            if not holders:
                options.append((0, nxt))
            elif not only_free and all(self._idle(self.agvs[h]) for h in holders):
                options.append((1, nxt))
        if not options:
            return False
        agv.plan = [min(options)[1]]
        return True

    def _resolve_deadlocks(self) -> None:
        active: set[frozenset[int]] = set()
        for agv in self.agvs:
            if agv.blocked_by is None:
                continue
            cycle = self._cycle_from(agv)
            if cycle is None or frozenset(cycle) in active:
                continue
            if not all(self.agvs[i].standing for i in cycle):
                continue  # a moving member still frees what its body leaves behind
            key = frozenset(cycle)
            active.add(key)
            members = [self.agvs[i] for i in sorted(cycle)]
            if key not in self._cycles:
                stations = sorted({s for m in members for s in m.blocked_at if "chain:" not in s})
                self.rec.event(
                    self.time, "deadlock", " ".join(m.id for m in members), None, " ".join(stations)
                )
            if not self._detour(members):
                self.status = "deadlock"
        self._cycles = active
        self._check_stall()

    def _check_stall(self) -> None:
        """The issue's rule: AGVs want to move and none of them has moved for
        ``stall_timeout`` seconds (a slow queue that still moves is no deadlock); or one
        AGV that SUMO should be driving has not moved for that long."""
        limit, now = self.settings.stall_timeout, self.time
        latest = -math.inf  # the latest progress of an AGV that wants to move
        anyone = waiting = False
        stuck = []
        for a in self.agvs:
            since = a.waiting_since
            if since is not None:
                anyone = waiting = True
                latest = max(latest, since)
            if not a.standing:
                anyone = True
                latest = max(latest, a.still_since)
                if now - a.still_since >= limit:
                    stuck.append(a)
        progress = max(latest, self.last_progress) if anyone else now
        self.last_progress = progress
        if self.status != "ok" or not (stuck or (waiting and now - progress >= limit)):
            return
        culprits = stuck or [a for a in self.agvs if a.waiting_since is not None]
        where = sorted({s for a in culprits for s in (a.blocked_at or (a.path[0][1],))
                        if "chain:" not in s})  # fmt: skip
        self.rec.event(self.time, "deadlock", " ".join(a.id for a in culprits), None,
                       " ".join(where))  # fmt: skip
        self.status = "deadlock"

    def _detour(self, members: list[Agv]) -> bool:
        """Break a deadlock: send the first member with a free next station (other than the
        one it waits for) there; else let a member that only drives to a park station give
        that trip up (it needs to go nowhere); else send the first member to a next station
        held by an idle AGV, which then makes way."""
        if self._step_member_aside(members, only_free=True):
            return True
        for m in members:
            if m.parking:
                self._unpark(m)
                self.rec.event(self.time, "detour", m.id, None, m.path[-1][1])
                m.blocked_by, m.blocked_at = None, ()
                self._dequeue(m)
                return True
        return self._step_member_aside(members, only_free=False)

    def _step_member_aside(self, members: list[Agv], only_free: bool) -> bool:
        for m in members:
            if m.task or not self._step_aside(m, set(m.blocked_at), only_free):
                continue
            m.parking, m.park_target = False, None
            m.detoured = True
            self._detoured.append(m)
            self.rec.event(self.time, "detour", m.id, None, m.plan[0])
            self._authorise(m)
            return True
        return False

    def _cycle_from(self, agv: Agv) -> list[int] | None:
        seen: list[int] = []
        i: int | None = agv.index
        while i is not None and i not in seen:
            seen.append(i)
            i = self.agvs[i].blocked_by
        if i is None:
            return None
        return seen[seen.index(i) :]

    def odometers(self) -> dict[str, float]:
        return {a.id: self.sumo.odometer(a.id) for a in self.agvs}


class LiveAgvView:
    """An :class:`~agvsumo.view.AgvView` read straight from the fleet's state: the same
    fields, computed when asked, read-only. One per AGV for the whole run, so a step costs
    nothing for the AGVs a controller does not look at."""

    __slots__ = ("_agv", "_fleet", "id", "index")

    def __init__(self, fleet: Fleet, agv: Agv):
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
        agv = self._agv
        if not agv.standing:
            return MOVING
        if agv.task in ("pick", "drop"):
            return DWELLING
        return WAITING if agv.plan or agv.task == "wait-drop" else IDLE

    # plain fields of the AGV, read without a Python call (the controllers read them for
    # every AGV every step)
    load = property(attrgetter("_agv.load"), doc="the transport it carries")
    task = property(attrgetter("_agv.task"), doc="pick | drop | wait-drop while busy")
    parking = property(attrgetter("_agv.parking"), doc="on its way to (or on) a park station")
    detoured = property(attrgetter("_agv.detoured"), doc="moved aside this step")

    @property
    def load_drop(self) -> str | None:
        load = self._agv.load
        return self._fleet.book.all[load].drop if load else None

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
    def plan(self) -> tuple[str, ...]:
        return tuple(self._agv.plan)

    def __repr__(self) -> str:
        return f"<AgvView {self.id} at {self.edge} {self.state}>"


class Coverage:
    """Which stations and segment directions the AGVs cover, updated as they move.

    ``shared``: a station is covered by two AGVs (or twice); ``head_on``: two AGVs have
    their fronts on the two directions of one bidirectional segment. The same as counting
    what all AGVs cover afresh each step, at the cost of the AGVs that moved.
    """

    def __init__(self, chain: dict[tuple[str, str], str]):
        self.chain = chain
        self.stations: dict[str, int] = {}  # station -> AGVs covering it
        self.edges: dict[tuple[str, str], int] = {}  # direction -> AGVs with a front on it
        self._shared = 0  # stations covered more than once
        self._head_on = 0  # directions of a chain occupied in both directions

    @property
    def shared(self) -> bool:
        return self._shared > 0

    @property
    def head_on(self) -> bool:
        return self._head_on > 0

    def move(self, old: tuple, new: tuple) -> None:
        """An AGV's covers changed from ``old`` to ``new`` (``((), ())``: none yet)."""
        stations, edges = self.stations, self.edges
        old_edge, old_stations = old
        new_edge, new_stations = new
        for s in old_stations:
            n = stations[s] - 1
            if n:
                stations[s] = n
                if n == 1:
                    self._shared -= 1
            else:
                del stations[s]
        for s in new_stations:
            n = stations.get(s, 0) + 1
            stations[s] = n
            if n == 2:
                self._shared += 1
        if old_edge == new_edge:
            return
        if old_edge:
            n = edges[old_edge] - 1
            if n:
                edges[old_edge] = n
            else:
                del edges[old_edge]
                if old_edge in self.chain and (old_edge[1], old_edge[0]) in edges:
                    self._head_on -= 2
        n = edges.get(new_edge, 0) + 1
        edges[new_edge] = n
        if n == 1 and new_edge in self.chain and (new_edge[1], new_edge[0]) in edges:
            self._head_on += 2


def _chains(layout: Layout) -> dict[tuple[str, str], str]:
    """Chain id of each direction of each bidirectional segment (see the module doc)."""
    bidi = [s for s in layout.segments if s.bidirectional]
    g = nx.Graph()
    g.add_nodes_from(range(len(bidi)))
    incident: dict[str, list[int]] = {}
    for i, seg in enumerate(bidi):
        incident.setdefault(seg.start, []).append(i)
        incident.setdefault(seg.end, []).append(i)
    for station, segs in incident.items():
        # joined only where nothing else meets: exactly two segments, both bidirectional
        if len(segs) == 2 and layout.graph.degree(station) == 4:
            g.add_edge(*segs)
    out = {}
    for k, comp in enumerate(sorted(nx.connected_components(g), key=min)):
        for i in comp:
            seg = bidi[i]
            out[seg.start, seg.end] = out[seg.end, seg.start] = f"chain:{k}"
    return out
