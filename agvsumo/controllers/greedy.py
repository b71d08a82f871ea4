"""Greedy dispatching, the default of a fleet manager such as openTCS (issue 6).

Each step in which transports wait and AGVs are free (neither carrying nor working for a
transport nor busy at a station):

* fewer free AGVs than waiting transports: the AGVs, longest free first (then by index),
  each take their best transport;
* otherwise: the transports, by priority (highest first), then age (oldest first), each
  take their best AGV;

*best* meaning the shortest route distance from the AGV to the pick location (ties: the
higher priority and older transport, the lower AGV index). Assignment is immediate and
permanent, as in openTCS; free AGVs with nothing to do go to a park station by the fleet's
rule (after ``park_after`` idle seconds). Messages: those of a central server (see
:mod:`agvsumo.controllers.dispatch`).
"""

from __future__ import annotations

import math

from agvsumo.controllers.dispatch import Dispatcher, transport_order
from agvsumo.world.view import TransportView, View


class GreedyController(Dispatcher):
    NAME = "greedy"
    BINDING = True

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        waiting = sorted(
            (
                t
                for t in view.transports.values()
                if t.id not in self.holder and t.state == "waiting"
            ),
            key=transport_order,
        )
        free = [a for a in view.agvs if self.free(a)]
        if not waiting or not free:
            return
        ok = self.affordable  # energy for the trip (batteries: .charging), else always
        if len(free) < len(waiting):
            free.sort(key=lambda a: (self.free_since.get(a.id, 0.0), a.index))
            for agv in free:
                options = [t for t in waiting if ok(agv, t)]
                if not options:
                    continue
                best = min(options, key=lambda t: (self.distance(agv, t.pick), transport_order(t)))
                if math.isfinite(self.distance(agv, best.pick)):
                    self.assign(agv.id, best)
                    waiting.remove(best)
        else:
            for t in waiting:
                options = [a for a in free if ok(a, t)]
                if not options:
                    continue
                best = min(options, key=lambda a: (self.distance(a, t.pick), a.index))
                if math.isfinite(self.distance(best, t.pick)):
                    self.assign(best.id, t)
                    free.remove(best)
