"""Charging rules for the controllers that assign transports for good (CNET, greedy,
central, dyncnet), after openTCS's energy levels (issue 15; :mod:`agvsumo.world.battery`).

* An AGV with nothing to do whose state of charge is below *good* drives to the nearest
  charge station that no other AGV stands on or drives to, and charges there (openTCS
  recharges idle vehicles below its "good" level); the emptiest AGV first. An AGV works
  on below *critical* only while the trips it takes are affordable (below).
* While it charges it is not free for work below *good*; above *good* it may take a
  transport, which ends the charge (the fleet: a new plan ends it). At *full* the fleet
  ends the charge and the AGV is free.
* A transport is taken (bid for, matched) only if the AGV's energy suffices for the trip:
  to the pick location, to the drop location and on to the charge station nearest to the
  drop location, with the base load over the time that takes at the AGVs' top speed, two
  dwells of the run's ``dwell`` (both from the view), and a reserve of
  :data:`RESERVE_PCT` of the capacity left at the end (our choice: the report and openTCS
  leave the margin open).

Without batteries (``view.battery`` is None) or without charge stations, every rule is
off and every transport is affordable.
"""

from __future__ import annotations

from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.world.battery import chargers_in_use
from agvsumo.world.view import AgvView, Charge, Decision, Reroute, View

RESERVE_PCT = 5.0  # of the capacity, left when the AGV reaches the charger after a trip


class ChargeRules:
    def __init__(self, layout: Layout, distances: Distances):
        self.distances = distances
        self._charges = list(layout.charges)
        self.chargers = self._charges  # those in use (battery_chargers), known at the first view
        self.charger_set = frozenset(self.chargers)
        self._settings = None  # the battery settings they were chosen by
        self.bound: dict[str, str] = {}  # AGV -> the charge station it drives to or is on
        self._nearest: dict[str, float] = {}
        # each charge station with the stations of the single-vehicle blocks it is in: an
        # AGV on any of them keeps every other AGV off it
        single = [b.stations for b in layout.blocks if b.type == "single-vehicle"]
        self.mates = {c: frozenset({c}).union(*(m for m in single if c in m))
                      for c in self._charges}  # fmt: skip

    def on(self, view: View | None) -> bool:
        if view is None or view.battery is None:
            return False
        if view.battery is not self._settings:
            self._settings, self._nearest = view.battery, {}
            self.chargers = chargers_in_use(self._charges, view.battery)
            self.charger_set = frozenset(self.chargers)
        return bool(self.chargers)

    def free(self, taken: set[str], agv: AgvView | None = None) -> list[str]:
        """The charge stations in use that no station of ``taken`` keeps others off (the
        one ``agv`` stands on is free for it)."""
        here = agv.station if agv is not None else None
        return [c for c in self.chargers if c == here or not (self.mates[c] & taken)]

    def busy(self, view: View, agv: AgvView) -> bool:
        """Not free for work: bound for a charger, and not yet charged up to *good*."""
        return agv.id in self.bound and agv.soc < view.battery.good_pct

    def affordable(self, view: View, agv: AgvView, pick: str, drop: str) -> bool:
        """Whether the AGV's energy suffices for the transport (module doc)."""
        if not self.on(view):
            return True
        b, d = view.battery, self.distances
        empty = agv.committed_distance + d(agv.committed, pick)
        loaded = d(pick, drop)
        empty += self._to_charger(drop)
        seconds = (empty + loaded) / view.top_speed + 2 * view.dwell
        wh = (b.empty_wh_per_m * empty + b.loaded_wh_per_m * loaded
              + b.base_w * seconds / 3600.0 + b.dwell_w * 2 * view.dwell / 3600.0)  # fmt: skip
        capacity_wh = b.capacity_kwh * 1000.0
        return agv.soc / 100.0 * capacity_wh - wh >= RESERVE_PCT / 100.0 * capacity_wh

    def _to_charger(self, station: str) -> float:
        """Metres from ``station`` to its nearest charge station (kept: asked per AGV and
        transport in every auction)."""
        metres = self._nearest.get(station)
        if metres is None:
            metres = self._nearest[station] = min(self.distances(station, c) for c in self.chargers)
        return metres

    def decide(self, view: View, working: set[str]) -> list[Decision]:
        """Send AGVs below *good* with nothing to do (not in ``working``) to charge, the
        emptiest first, start charges on arrival and forget AGVs that charged, were given
        work or ran flat on the way (module doc)."""
        if not self.on(view):
            return []
        out: list[Decision] = []
        for agv_id, station in list(self.bound.items()):
            agv = view.agv(agv_id)
            if agv_id in working or (agv.task is None and agv.soc >= view.battery.full_pct):
                del self.bound[agv_id]  # off to work, or charged
            elif agv.soc <= 0.0:
                del self.bound[agv_id]  # stranded on its way: the charger is free for others
            elif agv.task is None and not agv.plan and agv.station is not None:
                if agv.station == station:
                    out.append(Charge(agv_id))
                else:  # moved off its way or its charger to let another AGV by: back
                    back = self.distances.path(agv.committed, station)[1:]
                    out.append(Reroute(agv_id, tuple(back)))
        taken = set(self.bound.values()) | {a.station for a in view.agvs if a.station}
        want = [view.agvs[i] for i in view.ready]
        want = [a for a in want if a.id not in self.bound and a.id not in working
                and a.load is None and 0.0 < a.soc < view.battery.good_pct]  # fmt: skip
        for agv in sorted(want, key=lambda a: (a.soc, a.index)):  # the emptiest first
            free = self.free(taken, agv)
            if not free:
                continue  # all taken: it asks again next step
            c = min(free, key=lambda c: (self.distances(agv.committed, c), c))
            self.bound[agv.id] = c
            taken.add(c)
            if agv.station == c:
                out.append(Charge(agv.id))
            else:
                out.append(Reroute(agv.id, tuple(self.distances.path(agv.committed, c)[1:])))
        return out
