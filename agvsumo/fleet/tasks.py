"""Picking up and dropping: the dwell at a station, through the transport book.

An AGV picks up or drops only standing free at a station (no plan, no task). Picking takes
``dwell`` seconds, then the packet is on board. Dropping waits (``wait-drop``) while the
drop location still holds a packet, then takes ``dwell`` seconds.
"""

from __future__ import annotations

from agvsumo.fleet.agv import Agv, ControllerError
from agvsumo.fleet.energy import Energy
from agvsumo.fleet.progress import Progress
from agvsumo.world.recorder import Recorder
from agvsumo.world.transports import OPEN_DROP, TransportBook
from agvsumo.world.view import CHARGE, DROP, PICK, WAIT_DROP

EPS = 1e-9


class Tasks:
    def __init__(self, book: TransportBook, recorder: Recorder, odometer, dwell: float,
                 energy: Energy | None = None, chargers: frozenset[str] = frozenset(),
                 progress: Progress | None = None):  # fmt: skip
        self.book = book
        self.progress = progress or Progress(float("inf"))  # told of each pick-up and drop
        self.rec = recorder
        self.odometer = odometer  # vehicle id -> metres driven
        self.dwell = dwell
        self.energy = energy
        self.chargers = chargers

    def _standing_free(self, agv: Agv, what: str) -> str:
        if not agv.standing or agv.plan or agv.task:
            raise ControllerError(f"{agv.id} cannot {what}: it is not standing free at a station")
        return agv.at

    def pick_up(self, agv: Agv, tid: str, now: float) -> None:
        station = self._standing_free(agv, "pick up")
        t = None if agv.load else self.book.start_pick(tid, agv.id, station)
        if t is None:
            raise ControllerError(f"{agv.id} cannot pick up {tid} at {station}")
        agv.task, agv.task_transport = PICK, tid
        if agv.assigned != tid:  # (the field method assigns at the pick-up)
            agv.work_since = now
        agv.task_until = now + self.dwell
        agv.parking = False
        self.progress.worked = True
        self.rec.event(now, "pickup", agv.id, tid, station, self.odometer(agv.id))

    def drop(self, agv: Agv, now: float) -> None:
        station = self._standing_free(agv, "drop")
        if agv.load is None or self.book.all[agv.load].drop not in (station, OPEN_DROP):
            raise ControllerError(f"{agv.id} cannot drop at {station}")
        agv.task, agv.task_transport = WAIT_DROP, agv.load
        if self.book.drop_free(station):
            self._start_drop(agv, now)

    def _start_drop(self, agv: Agv, now: float) -> None:
        agv.task = DROP
        agv.task_until = now + self.dwell
        self.progress.worked = True
        self.rec.event(now, "drop", agv.id, agv.task_transport, agv.at)

    def finish(self, agv: Agv, now: float) -> None:
        """Advance the AGV's task: a pick-up or a drop whose dwell is over, a waiting drop
        whose location has become free, or a charge that has reached the full level."""
        task = agv.task
        if task == PICK and now >= agv.task_until - EPS:
            t = self.book.finish_pick(agv.task_transport)
            agv.load = t.id
            agv.task = agv.task_transport = None
            self.rec.event(now, "picked", agv.id, t.id, agv.at)
            agv.idle_since = now
        elif task == WAIT_DROP:
            if self.book.drop_free(agv.at):
                self._start_drop(agv, now)
        elif task == CHARGE:
            if self.energy.pct(agv.index) >= self.energy.settings.full_pct:
                self.end_charge(agv, now)
        elif task == DROP and now >= agv.task_until - EPS:
            station = agv.at
            t = self.book.finish_drop(agv.task_transport, station)
            agv.load = agv.task = agv.task_transport = None
            if agv.assigned == t.id:
                agv.assigned = None
            self.rec.event(now, "dropped", agv.id, t.id, station)
            self.rec.event(now, "trip", agv.id, None, station, self.odometer(agv.id))
            agv.idle_since = now

    def charge(self, agv: Agv, now: float) -> None:
        """Charge on the charge station it stands on (one AGV per station: the fleet's
        reservations see to that), until the full level or a new plan."""
        station = self._standing_free(agv, "charge")
        if self.energy is None or station not in self.chargers:
            raise ControllerError(f"{agv.id} cannot charge at {station}: no charger there")
        agv.task = CHARGE
        agv.parking = False
        self.rec.event(now, "charge", agv.id, None, station, self.energy.pct(agv.index))

    def end_charge(self, agv: Agv, now: float) -> None:
        agv.task = None
        agv.idle_since = now
        self.rec.event(now, "charged", agv.id, None, agv.at, self.energy.pct(agv.index))

    def cancel_wait(self, agv: Agv) -> None:
        """A loaded AGV waiting for its drop location to clear gives the drop up for now
        (it is moved aside; its controller sends it back)."""
        if agv.task == WAIT_DROP:
            agv.task = agv.task_transport = None
