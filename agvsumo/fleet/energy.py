"""Batteries: each AGV's energy account, step by step (issue 15; the report leaves energy
out, 2.2).

An AGV draws a base load all the time (controls, sensors, radio), a load-handling power
while it picks up or drops (the dwell), and a traction energy per metre driven, more when
it carries. While it charges, the charger adds its power on top of the base load. Each step
(length ``dt``)::

    drawn   = base_w * dt + dwell_w * dt [dwelling] + wh_per_m(loaded) * v * dt
    charged = charge_w * dt [charging], no more than the battery takes

``v * dt`` is the distance SUMO moved the AGV in the step: SUMO's default (Euler) update
moves a vehicle by its new speed times the step, so the sum over a run is SUMO's own
odometer, to the last bit on the warehouse. The accounts keep ``level = start - used +
charged`` (tested). An AGV whose battery is empty is *stranded*: it draws nothing more and
the fleet stops it where it is.

Why not SUMO's battery device: SUMO's energy model is a vehicle-physics model (mass, drag
and rolling coefficients, recuperation) with no load-handling power and no notion of a
loaded AGV short of changing the vehicle's mass; an AGV data sheet gives the figures here
instead (pack capacity, running time, charging time), and the fleet needs the state of
charge of every AGV every step, which SUMO would answer one string parameter per AGV.

The settings and their defaults: :mod:`agvsumo.world.battery`.
"""

from __future__ import annotations

import numpy as np

from agvsumo.fleet.agv import Agv
from agvsumo.world.battery import BatterySettings
from agvsumo.world.view import CHARGE, DROP, PICK

#: the run's energy measures (nan without batteries)
ENERGY_MEASURES = ["energy_kwh", "charged_kwh", "charging_pct", "charges_per_agv_hour",
                   "min_soc_pct", "stranded_agvs"]  # fmt: skip
WH = 3600.0  # joules per watt-hour: powers (W) times seconds, divided by this


class Energy:
    """The energy accounts (Wh) of every AGV, in fleet order."""

    def __init__(self, settings: BatterySettings, n: int):
        self.settings = settings
        self.capacity = settings.capacity_kwh * 1000.0
        self.level = np.full(n, self.capacity * settings.start_pct / 100.0)
        self.start = self.level.copy()
        self.used = np.zeros(n)
        self.charged = np.zeros(n)
        self.minimum = self.level.copy()
        self.stranded = np.zeros(n, dtype=bool)
        self.charging_s = np.zeros(n)  # seconds on a charger, charging
        self.charges = np.zeros(n, dtype=int)  # charges begun
        self._charging = np.zeros(n, dtype=bool)

    def pct(self, index: int) -> float:
        """An AGV's state of charge, percent."""
        return 100.0 * float(self.level[index]) / self.capacity

    def soc_pct(self) -> np.ndarray:
        """Every AGV's state of charge, percent."""
        return 100.0 * self.level / self.capacity

    def step(self, agvs: list[Agv], dt: float) -> list[Agv]:
        """Draw and charge one step; returns the AGVs whose battery ran empty in it."""
        s = self.settings
        speed = np.array([a.state.speed if a.state else 0.0 for a in agvs])
        loaded = np.array([a.load is not None for a in agvs])
        task = [a.task for a in agvs]
        dwelling = np.array([t in (PICK, DROP) for t in task])
        charging = np.array([t == CHARGE for t in task])
        per_m = np.where(loaded, s.loaded_wh_per_m, s.empty_wh_per_m)
        drawn = (s.base_w + s.dwell_w * dwelling) * dt / WH + per_m * speed * dt
        drawn[self.stranded] = 0.0
        drawn = np.minimum(drawn, self.level)  # an empty battery gives what it has
        room = self.capacity - (self.level - drawn)
        charged = np.where(charging, np.minimum(s.charge_kw * 1000.0 * dt / WH, room), 0.0)
        self.level += charged - drawn
        self.used += drawn
        self.charged += charged
        np.minimum(self.minimum, self.level, out=self.minimum)
        self.charging_s += charging * dt
        self.charges += charging & ~self._charging
        self._charging = charging
        empty = (self.level <= 0.0) & ~self.stranded
        self.stranded |= empty
        return [agvs[i] for i in np.flatnonzero(empty)]

    def measures(self, hours: float) -> dict[str, float]:
        """The run's energy measures (:data:`ENERGY_MEASURES`): energy drawn and charged,
        the share of AGV time spent charging, charges begun per AGV-hour, the lowest state
        of charge any AGV reached, and the AGVs whose battery ran empty."""
        n = len(self.level)
        return {
            "energy_kwh": float(self.used.sum()) / 1000.0,
            "charged_kwh": float(self.charged.sum()) / 1000.0,
            "charging_pct": 100.0 * float(self.charging_s.sum()) / (n * hours * 3600.0),
            "charges_per_agv_hour": float(self.charges.sum()) / (n * hours),
            "min_soc_pct": 100.0 * float(self.minimum.min()) / self.capacity,
            "stranded_agvs": float(self.stranded.sum()),
        }
