"""The only door to a running SUMO: libsumo headless, traci with sumo-gui.

Both modules share one API, so :class:`Sumo` holds one of them as a handle and the rest of
agvsumo never knows which: the code path is the same with and without ``--gui``. Vehicle
state is read for the AGVs that can move (not those put to rest at their stop): through
subscriptions under traci (one message per step for all AGVs, which it needs to stay usable
over its socket), with plain getters under libsumo (which answers them in microseconds,
while SUMO evaluates subscriptions in every step, at a higher cost).
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import NamedTuple

import sumo as sumo_wheel
from traci import constants as tc

from agvsumo.errors import AgvsumoError

SUBSCRIBED = (tc.VAR_ROAD_ID, tc.VAR_LANEPOSITION, tc.VAR_STOPSTATE, tc.VAR_SPEED)


class VehicleState(NamedTuple):
    edge: str
    offset: float  # m along the edge
    stopped: bool
    speed: float


def _getters(api) -> tuple:
    """The four per-vehicle getters :meth:`Sumo.vehicles` polls. Under libsumo, the
    compiled functions its Python methods forward to: each method is one Python call more,
    and skipping it makes reading a vehicle 23% cheaper (0.84 -> 0.65 us for the four,
    timeit on the warehouse); the methods where a libsumo lacks them."""
    veh = api.vehicle
    public = (veh.getRoadID, veh.getLanePosition, veh.getStopState, veh.getSpeed)
    compiled = getattr(api, "_libsumo", None)
    names = ("vehicle_getRoadID", "vehicle_getLanePosition", "vehicle_getStopState",
             "vehicle_getSpeed")  # fmt: skip
    if compiled is None or not all(hasattr(compiled, n) for n in names):
        return public
    return tuple(getattr(compiled, n) for n in names)


class SumoError(AgvsumoError):
    """SUMO refused to start or failed during the run."""


class Sumo:
    """One SUMO simulation (one per process: libsumo is global state)."""

    def __init__(self, sumocfg: Path, extra_args: list[str], gui: bool = False,
                 traci: bool = False, paused: bool = False):  # fmt: skip
        """Start SUMO on ``sumocfg``: libsumo, or traci with sumo-gui (``gui``; waiting
        for its play button if ``paused``) or, for tests of the traci path, with plain
        sumo (``traci``)."""
        if gui or traci:
            import traci as api
        else:
            import libsumo as api
        binary = Path(sumo_wheel.SUMO_HOME) / "bin" / ("sumo-gui" if gui else "sumo")
        self.api = api
        self.gui = gui
        #: what SUMO raises when it refuses a command (the two modules have their own)
        self.error = (api.TraCIException,) + ((api.FatalTraCIError,) if gui or traci else ())
        cmd = [str(binary), "-c", str(sumocfg), *extra_args]
        if gui:
            cmd += ["--quit-on-end", *([] if paused else ["--start"])]
        try:
            api.start(cmd)
        except Exception as exc:  # libsumo and traci raise their own exception types
            raise SumoError(f"SUMO did not start: {exc}") from None
        #: vehicles read each step, in a fixed order: polled with one getter per value
        #: under libsumo (cheaper than subscriptions, which SUMO evaluates in every step),
        #: subscribed to under traci (one message per step instead of four per vehicle)
        self._watched: dict[str, None] = {}
        self._poll = not (gui or traci)
        self._started = False
        self._routes: dict[tuple[str, ...], str] = {}  # edges -> id of a route added
        self._route_of: dict[str, tuple[str, ...]] = {}  # vehicle -> the edges last set
        self._steps = 0  # steps taken
        self._read: dict[str, VehicleState] = {}  # what vehicles() read ...
        self._read_step = -1  # ... after this many steps
        self._held: set[str] = set()  # put to rest while stopped at their stop
        self._driven: set[str] = set()  # given a new route since the last step
        self._getters = _getters(api)

    def step(self) -> None:
        self.api.simulationStep()
        self._steps += 1

    @property
    def time(self) -> float:
        return self.api.simulation.getTime()

    def vehicles(self, expected: int) -> dict[str, VehicleState]:
        """The state of every watched AGV: all of them once ``expected`` have been
        inserted, less those put to :meth:`rest` (their state cannot change)."""
        veh = self.api.vehicle
        if not self._started:
            ids = veh.getIDList()
            if len(ids) >= expected:
                for vid in ids:
                    self._watch(vid)
                self._started = True
        new = tuple.__new__  # VehicleState(...) without the Python-level __new__
        if self._poll:
            road, pos, stop, speed = self._getters
            watched = list(self._watched)
            try:
                states = {
                    vid: new(VehicleState, (road(vid), pos(vid), stop(vid) & 1 == 1, speed(vid)))
                    for vid in watched
                }
            except self.error:  # one has left the simulation: the others, for the caller
                present = set(veh.getIDList())
                states = {
                    vid: new(VehicleState, (road(vid), pos(vid), stop(vid) & 1 == 1, speed(vid)))
                    for vid in watched
                    if vid in present
                }
        else:
            road, pos, stop, speed = SUBSCRIBED
            states = {
                vid: new(VehicleState, (r[road], r[pos], r[stop] & 1 == 1, r[speed]))
                for vid, r in veh.getAllSubscriptionResults().items()
            }
        self._read, self._read_step = states, self._steps
        self._driven.clear()
        return states

    def _watch(self, vid: str) -> None:
        """Read ``vid`` each step from now on."""
        if not self._poll:
            self.api.vehicle.subscribe(vid, SUBSCRIBED)
        self._watched[vid] = None

    def halt(self, vid: str) -> None:
        """Stop ``vid`` where it is, for good (its battery is empty): speed 0 from now on."""
        self.api.vehicle.setSpeed(vid, 0.0)

    def rest(self, vid: str) -> None:
        """Stop reading ``vid``: it stands at its hold stop until :meth:`drive` moves it."""
        if vid in self._watched:
            if not self._poll:
                self.api.vehicle.unsubscribe(vid)
            del self._watched[vid]
            st = self._read.get(vid) if self._read_step == self._steps else None
            if st is not None and st.stopped:
                self._held.add(vid)  # stopped, and so it stays until drive()

    def count(self) -> int:
        """Vehicles in the simulation."""
        return self.api.vehicle.getIDCount()

    def odometer(self, vid: str) -> float:
        """Metres ``vid`` has driven since it departed."""
        return self.api.vehicle.getDistance(vid)

    def drive(
        self, vid: str, edges: list[str], hold_edge: str, hold_pos: float, hold: float
    ) -> None:
        """Give ``vid`` the route ``edges`` (from its current edge) and move its hold stop
        to ``hold_pos`` on ``hold_edge``: resume it if it stands at the old stop (as SUMO
        sees it: a vehicle can stand at the end of its lane before the stop counts as
        reached), else delete the old stop."""
        veh = self.api.vehicle
        # whether it stands at its stop: known from this step's reading (or from when it
        # was put to rest, stopped), unless a command changed it since; else ask SUMO
        stopped = None
        if vid not in self._watched:
            if vid in self._held:
                stopped = True
            self._watch(vid)
        elif self._read_step == self._steps and vid not in self._driven and vid in self._read:
            stopped = self._read[vid].stopped
        self._held.discard(vid)
        self._driven.add(vid)
        # A route by id instead of setRoute: setRoute keeps every edge driven so far in
        # the new route and SUMO then checks the whole of it (and every past stop against
        # it), so its cost grows over a run. SUMO drives the same either way: the route
        # ahead of the current edge is the same. Routes are kept by their edges and
        # shared (AGVs drive the same few edges again and again): a route is added once.
        key = tuple(edges)
        if self._route_of.get(vid) != key:  # (the same route: only the stop moves, as
            # for an AGV queued in a lane that is granted the lane's end station)
            route = self._routes.get(key)
            if route is None:
                route = self._routes[key] = f"agvsumo:{len(self._routes)}"
                self.api.route.add(route, edges)
            veh.setRouteID(vid, route)  # (leaves the stop state as it is)
            self._route_of[vid] = key
        if stopped is None:
            stopped = veh.getStopState(vid) & 1 == 1
        if stopped:
            veh.resume(vid)
        else:
            veh.replaceStop(vid, 0, "")
        veh.setStop(vid, hold_edge, hold_pos, 0, hold)

    def teleports(self) -> int:
        return self.api.simulation.getStartingTeleportNumber()

    def collisions(self) -> list[tuple[str, str]]:
        return [(c.collider, c.victim) for c in self.api.simulation.getCollisions()]

    def arrived(self) -> int:
        return self.api.simulation.getArrivedNumber()

    def close(self) -> None:
        with contextlib.suppress(Exception):  # already closed, or the GUI window was shut
            self.api.close()
