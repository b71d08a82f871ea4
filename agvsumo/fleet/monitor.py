"""What the fleet checks and counts each step, from SUMO's positions, not from its books.

* :class:`Coverage`: which stations the AGVs' bodies cover and which segment directions
  their fronts drive, kept up to date as they move: a station covered twice (two AGVs on
  one station) and two AGVs driving the two directions of one bidirectional segment at
  once (head-on) are violations the reservations must prevent;
* :class:`Monitor`: time per state (:func:`agvsumo.fleet.agv.state_of`) and busy time,
  violation steps, SUMO's collisions and teleports (a teleport would mean SUMO gave up on
  an AGV: the run is a deadlock).
"""

from __future__ import annotations

from agvsumo.fleet.agv import Agv, Direction
from agvsumo.world.view import CHARGE, CHARGING, DROP, DWELLING, IDLE, MOVING, PICK, WAITING


class Coverage:
    """Which stations and segment directions the AGVs cover, updated as they move.

    An AGV's cover is ``((direction, at_end), stations)``: the direction its front is on,
    whether the front is at that direction's end (standing at its end station), and the
    stations its body reaches. ``shared``: a station covered twice; ``head_on``: the two
    directions of one bidirectional segment each driven by an AGV whose front is not at
    the end (two AGVs standing at the two ends of a segment do not meet). The same as
    counting what all AGVs cover afresh each step, at the cost of the AGVs that moved.
    """

    def __init__(self, two_way: frozenset[Direction]):
        self.two_way = two_way
        self.stations: dict[str, int] = {}  # station -> AGVs covering it
        self.edges: dict[Direction, int] = {}  # direction -> AGVs driving it, not at its end
        self._shared = 0  # stations covered more than once
        self._head_on = 0  # directions of a two-way segment driven in both directions

    @property
    def shared(self) -> bool:
        return self._shared > 0

    @property
    def head_on(self) -> bool:
        return self._head_on > 0

    def move(self, old: tuple, new: tuple) -> None:
        """An AGV's cover changed from ``old`` to ``new`` (``((), ())``: none yet)."""
        stations = self.stations
        (old_front, old_stations), (new_front, new_stations) = old, new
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
        if old_front != new_front:
            if old_front and not old_front[1]:
                self._leave(old_front[0])
            if not new_front[1]:
                self._enter(new_front[0])

    def _leave(self, d: Direction) -> None:
        edges = self.edges
        n = edges[d] - 1
        if n:
            edges[d] = n
        else:
            del edges[d]
            if d in self.two_way and (d[1], d[0]) in edges:
                self._head_on -= 2

    def _enter(self, d: Direction) -> None:
        edges = self.edges
        n = edges.get(d, 0) + 1
        edges[d] = n
        if n == 1 and d in self.two_way and (d[1], d[0]) in edges:
            self._head_on += 2


class Monitor:
    """Time per state, busy time and the violation counts of a run."""

    def __init__(self, two_way: frozenset[Direction]):
        self.coverage = Coverage(two_way)
        self.state_seconds = {IDLE: 0.0, MOVING: 0.0, WAITING: 0.0, DWELLING: 0.0,
                              CHARGING: 0.0}  # fmt: skip
        self.busy_seconds = 0.0
        self.collisions = 0
        self.teleports = 0
        self.shared_station_steps = 0
        self.head_on_steps = 0

    def count_states(self, agvs: list[Agv], dt: float) -> tuple[int, ...]:
        """Add the step's time per state and busy time; returns the indices of the idle
        AGVs (those standing ready for a decision).

        The classification is :func:`~agvsumo.fleet.agv.state_of` and
        :func:`~agvsumo.fleet.agv.is_busy` written out: calling the two for each of 200
        AGVs cost 0.2 ms a step on the 2,060-station grid, 8% of a CNET step (cProfile,
        900 steps); ``tests/fleet/test_traffic.py`` pins the two to each other."""
        idle = moving = waiting = dwelling = charging = busy = 0
        ready = []
        for agv in agvs:
            task = agv.task
            if task in (PICK, DROP):
                dwelling += 1
            elif not agv.standing:
                if agv.waiting_since is None:
                    moving += 1
                else:  # queued in a lane, stopped
                    waiting += 1
            elif task == CHARGE:
                charging += 1
            elif agv.plan or task:  # task: wait-drop
                waiting += 1
            else:
                idle += 1
                ready.append(agv.index)
            if agv.load or agv.assigned or task == PICK:
                busy += 1
        seconds = self.state_seconds
        seconds[IDLE] += idle * dt
        seconds[MOVING] += moving * dt
        seconds[WAITING] += waiting * dt
        seconds[DWELLING] += dwelling * dt
        if charging:
            seconds[CHARGING] += charging * dt
        self.busy_seconds += busy * dt
        return tuple(ready)

    def count_step(self, collisions: int, teleports: int) -> None:
        """The step's violations: stations shared and head-on meetings (kept up to date in
        :class:`Coverage`), and SUMO's collisions and teleports."""
        self.shared_station_steps += self.coverage.shared
        self.head_on_steps += self.coverage.head_on
        self.collisions += collisions
        self.teleports += teleports
