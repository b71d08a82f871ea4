"""The AGVs as SUMO drives them, made safe: the layer between the controllers and SUMO.

Controllers talk to the fleet (decisions from :mod:`agvsumo.world.view`), never to SUMO. Each
step the :class:`Fleet` calls its parts in one order:

1. :meth:`Fleet.sync`: :mod:`~agvsumo.fleet.motion` follows SUMO (progress, arrivals,
   releases), :mod:`~agvsumo.fleet.tasks` ends dwell times, :mod:`~agvsumo.fleet.monitor`
   counts time per state and violations;
2. :meth:`Fleet.view`: the controllers' read-only view (:mod:`~agvsumo.fleet.views`);
3. :meth:`Fleet.apply`: the controller's decisions become plans and tasks;
4. :meth:`Fleet.advance`: parking (:mod:`~agvsumo.fleet.parking`), reservations granted
   (:mod:`~agvsumo.fleet.reservations`, :mod:`~agvsumo.fleet.motion`), then the traffic
   rules of :mod:`agvsumo.fleet.traffic`.

The zones the rules use (chains, dead-end regions, blocks) and the layout's capacity come
from :mod:`agvsumo.layout.topology`; ``docs/running.md`` states the rules and what they guarantee.
"""

from __future__ import annotations

import numpy as np

from agvsumo.errors import AgvsumoError
from agvsumo.fleet.agv import Agv, ControllerError, FleetSettings, is_idle
from agvsumo.fleet.deadlock import Escapes
from agvsumo.fleet.energy import Energy
from agvsumo.fleet.lanes import Lanes
from agvsumo.fleet.monitor import Coverage, Monitor
from agvsumo.fleet.motion import Driver, Motion
from agvsumo.fleet.parking import Parking
from agvsumo.fleet.progress import Progress
from agvsumo.fleet.reroute import Rerouter
from agvsumo.fleet.reservations import Reservations
from agvsumo.fleet.routes import TrafficRouter
from agvsumo.fleet.tasks import Tasks
from agvsumo.fleet.traffic import Traffic, TrafficParts
from agvsumo.fleet.usage import Usage
from agvsumo.fleet.views import LiveAgvView, TransportViews
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.layout.topology import Topology
from agvsumo.world.battery import chargers_in_use
from agvsumo.world.recorder import Recorder
from agvsumo.world.transports import TransportBook
from agvsumo.world.view import (
    CHARGE,
    Append,
    Assign,
    Charge,
    Consider,
    Decision,
    Drop,
    PickUp,
    Reroute,
    Stay,
    StopCharge,
    View,
)

__all__ = ["ControllerError", "Coverage", "Fleet", "FleetSettings", "LiveAgvView"]


class Fleet:
    """All AGVs of a run, between the controller and SUMO."""

    def __init__(self, layout: Layout, distances: Distances, sumo: Driver, starts: list[str],
                 book: TransportBook, recorder: Recorder, settings: FleetSettings,
                 topology: Topology | None = None):  # fmt: skip
        self.layout = layout
        self.distances = distances
        self.sumo = sumo
        self.book = book
        self.rec = recorder
        self.settings = settings
        self.length = distances.length
        topo = topology or Topology(layout)
        topo.check_fleet(starts)
        self.topology = topo = _rules_topology(topo, settings)
        self.agvs: list[Agv] = []
        self.res = Reservations(topo, self.agvs)
        for i, station in enumerate(starts):
            pred = next(iter(layout.graph.predecessors(station)))
            agv = Agv(f"agv{i}", i, [(pred, station)])
            self.agvs.append(agv)
            self.res.acquire(agv, [station, *topo.station_zones.get(station, ())])
        self.monitor = Monitor(topo.two_way)
        # for positions(): per direction (a row) its start's x, y and the x, y it spans
        st = layout.stations
        directions = [(u, v) for u, v, _ in layout.directions()]
        self._spans = np.array(
            [(st[u].x, st[u].y, st[v].x - st[u].x, st[v].y - st[u].y) for u, v in directions],
            float,
        ).reshape(-1, 4)
        self._lengths = np.array([self.length[d] for d in directions], float)
        row_of = {d: k for k, d in enumerate(directions)}
        #: time per station and passes per direction (heatmaps), from time 0 on
        self.usage = Usage(layout.stations, frozenset(topo.zones))
        self.usage.start(self.agvs)
        self.lanes = Lanes(topo if settings.lanes else None, self.length, settings.clearance)
        self.motion = Motion(topo, self.length, self.res, sumo, settings, self.monitor.coverage,
                             self.agvs, row_of, self.usage, self.lanes, self._goal)  # fmt: skip
        self.energy = Energy(settings.battery, len(self.agvs)) if settings.battery else None
        chargers = chargers_in_use(layout.charges, settings.battery)
        self.progress = Progress(settings.progress_timeout)
        self.tasks = Tasks(book, recorder, sumo.odometer, settings.dwell, self.energy,
                           frozenset(chargers), self.progress)  # fmt: skip
        succ = distances.successors
        self.parking = Parking(distances, self.res, recorder, settings, topo, succ, self.lanes)
        escapes = Escapes(self.agvs, self.res, topo, succ, self.lanes)
        self._router = (TrafficRouter(self.agvs, succ, self.length, settings.route_wait_m).route
                        if settings.route_wait_m > 0 else None)  # fmt: skip
        self.rerouter = (Rerouter(succ, self.length, topo.zones, settings.reroute_after)
                         if settings.reroute_after > 0 else None)  # fmt: skip
        self.traffic = Traffic(TrafficParts(self.agvs, self.res, self.motion, self.parking,
                                            self.tasks, recorder, topo, settings, escapes,
                                            self.energy, self.rerouter))  # fmt: skip
        self._views = tuple(LiveAgvView(self, a) for a in self.agvs)
        self._transport_views = TransportViews(book)
        self.ids = tuple(a.id for a in self.agvs)
        self._by_id = {a.id: a for a in self.agvs}
        self.time = 0.0
        self.status = "ok"
        self._entered = False  # every AGV has been seen in SUMO
        self._xy: np.ndarray | None = None  # positions() since the last sync
        self._ready: tuple[int, ...] = ()  # the idle AGVs, as the last sync counted them

    # the monitor's counts, as the run reports them
    state_seconds = property(lambda self: self.monitor.state_seconds)
    busy_seconds = property(lambda self: self.monitor.busy_seconds)
    collisions = property(lambda self: self.monitor.collisions)
    teleports = property(lambda self: self.monitor.teleports)
    shared_station_steps = property(lambda self: self.monitor.shared_station_steps)
    head_on_steps = property(lambda self: self.monitor.head_on_steps)

    # ------------------------------------------------------------ reading SUMO

    def sync(self, now: float, dt: float) -> None:
        """Read SUMO's state after a step: progress, releases, arrivals, finished tasks,
        time per state and violations."""
        self.time = now
        states = self.sumo.vehicles(len(self.agvs))
        if self.sumo.count() != len(self.agvs) or self.sumo.arrived():
            raise AgvsumoError(f"AGVs left the simulation at t={now:g}")
        self.traffic.clear_detours()
        self._xy = None
        self.motion.sync(self._by_id, states, now)
        if not self._entered:
            for agv in self.agvs:
                if agv.state is None:
                    raise AgvsumoError(f"{agv.id} did not enter the simulation")
            self._entered = True
        for agv in self.agvs:
            if agv.task:
                self.tasks.finish(agv, now)
        self._ready = self.monitor.count_states(self.agvs, dt)
        if self.energy is not None:
            for agv in self.energy.step(self.agvs, dt):
                self._strand(agv, now)
        teleported = self.sumo.teleports()
        self.monitor.count_step(len(self.sumo.collisions()), teleported)
        if teleported:  # never with --time-to-teleport -1; if it happens, it is a deadlock
            self.rec.event(now, "deadlock", None, None, "teleport")
            self.status = "deadlock"

    def _strand(self, agv: Agv, now: float) -> None:
        """Its battery is empty: it stops where it is and keeps what it holds, for good
        (others wait for it, and the stall detector ends the run if they must)."""
        agv.stranded = True
        agv.plan.clear()
        self.sumo.halt(agv.id)
        self.rec.event(now, "stranded", agv.id, agv.load, agv.at or agv.path[0][1])

    # ------------------------------------------------------------ the view

    def view(self, step: int, step_length: float) -> View:
        return View(
            self.time,
            step,
            step_length,
            self._views,
            self._transport_views.now(self.time),
            self.layout,
            self.distances,
            frozenset(self.book.dropped_packets),
            self._ready,
            self.positions,
            self.settings.battery,
            self.settings.dwell,
            self.settings.top_speed,
            self._router,
        )

    def positions(self) -> np.ndarray:
        """Each AGV's (x, y) in fleet order, an (n, 2) array, read-only, computed once per
        step (its view's ``xy``): its front on path[0] as SUMO last reported it (kept by
        :class:`Motion`), the direction's start + min(1, offset / length) * its span."""
        if self._xy is None:
            rows = np.array(self.motion.front_row, np.intp)
            frac = np.array(self.motion.front_offset, float)
            span = self._spans[rows]  # x, y, dx, dy
            frac /= self._lengths[rows]
            np.minimum(frac, 1.0, out=frac)
            xy = span[:, 2:] * frac[:, None]
            xy += span[:, :2]  # x + frac * dx (addition commutes exactly)
            xy.flags.writeable = False
            self._xy = xy
        return self._xy

    # ------------------------------------------------------------ decisions

    def apply(self, decisions: list[Decision]) -> None:
        now = self.time
        for d in decisions:
            agv = self._agv(d.agv)
            if agv.stranded:
                continue  # it cannot act on anything any more
            if agv.task == CHARGE and isinstance(d, (Append, Reroute)):
                self.tasks.end_charge(agv, now)  # sent away: charging ends
            if isinstance(d, Append):
                if agv.parking:
                    Parking.unpark(agv)
                self._check_path(agv, agv.plan[-1] if agv.plan else agv.path[-1][1], d.stations)
                agv.plan.extend(d.stations)
            elif isinstance(d, Reroute):
                Parking.unpark(agv)
                self._check_path(agv, agv.path[-1][1], d.stations)
                agv.plan = list(d.stations)
                agv.aside = 0
            elif isinstance(d, Stay):
                Parking.unpark(agv)
                agv.plan.clear()
                agv.aside = 0
            elif isinstance(d, PickUp):
                self.tasks.pick_up(agv, d.transport, now)
            elif isinstance(d, Drop):
                self.tasks.drop(agv, now)
            elif isinstance(d, Charge):
                self.tasks.charge(agv, now)
            elif isinstance(d, StopCharge):
                if agv.task == CHARGE:
                    self.tasks.end_charge(agv, now)
            elif isinstance(d, Assign):
                if agv.assigned != d.transport:
                    agv.work_since = now
                agv.assigned = d.transport
                self.rec.event(now, "considered", agv.id, d.transport, None)
                self.rec.event(now, "assigned", agv.id, d.transport, None)
            elif isinstance(d, Consider):
                if d.transport is None and agv.load is None and agv.task is None:
                    agv.assigned = None  # a binding assignment whose packet another AGV took
                self.rec.event(now, "considered", agv.id, d.transport, None)
            else:
                raise ControllerError(f"unknown decision {d!r}")

    def _goal(self, agv: Agv) -> str | None:
        """Where ``agv`` drives to drop its load or pick up its transport, if it has one."""
        if agv.load:
            return self.book.all[agv.load].drop or None
        return self.book.all[agv.assigned].pick if agv.assigned else None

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

    # ------------------------------------------------------------ moving

    def advance(self) -> None:
        """Park idle AGVs, authorise what the plans ask for, then the traffic rules: way
        made for those who wait, deadlocks broken, stalls found."""
        horizon = self.settings.reserve_ahead
        now, agvs = self.time, self.agvs
        tick, authorise = self.parking.tick, self.motion.authorise
        parks = self.parking.park_set
        autonomous = self.settings.autonomous
        for agv in agvs:
            # the only AGVs parking rules act on (Parking.tick's two tests, first parts):
            # most standing AGVs stand parked, and asking tick for each cost 0.05 ms a step
            # at 200 AGVs (wall, 1,800 steps of the grid)
            if autonomous and (
                (agv.parking and agv.plan) or (agv.standing and agv.at not in parks)
            ):
                tick(agv, agvs, now)
            if (agv.request is None and not agv.queued
                    and len(agv.path) - agv.standing >= horizon):  # fmt: skip
                agv.blocked_by = None  # full horizon: nothing to reserve
                if agv.waiting_since is not None:  # (a moving AGV: not often; no call else)
                    self.motion.end_wait(agv, now)
            elif (agv.plan or agv.request is not None or agv.blocked_by is not None
                  or agv.waiting_since is not None or agv.queued):  # fmt: skip
                authorise(agv, now)  # (the last: its wait ends, a task having begun)
            if agv.blocked_by is not None and agv.request is None and is_idle(agv):
                agv.blocked_by, agv.blocked_at = None, ()  # waits for nothing: blocks nobody
        if self.traffic.apply_rules(now):
            self.status = "deadlock"
        if self.progress.step(now, len(self.book.open), agvs):
            self.rec.event(now, "livelock", None, None, None, now - self.progress.since)
            if autonomous and self.status == "ok":
                self.status = "livelock"  # (under a master control: recorded, it goes on)

    def odometers(self) -> dict[str, float]:
        return {a.id: self.sumo.odometer(a.id) for a in self.agvs}


def _rules_topology(topology: Topology, settings: FleetSettings) -> Topology:
    """The topology the fleet's rules use: with stacks unless they are off or a master
    control (VDA 5050) drives, releasing nodes one by one (a way down a stack granted
    whole would take an AGV past the node where a cancelled order has to stop it)."""
    return topology.stacked() if settings.stacks and settings.autonomous else topology
