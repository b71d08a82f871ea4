"""A central dispatcher with global knowledge that re-optimises (issue 6).

Whenever a transport appears, an AGV becomes free or an AGV enters a segment (reaches a
station), the server re-solves the assignment of every transport not yet picked up to every
AGV not carrying, as a minimum-cost bipartite matching (scipy's ``linear_sum_assignment``,
rectangular: min(AGVs, transports) pairs). An AGV may be re-assigned until it picks up.

Cost of AGV *a* serving transport *t* (metres; lower is better)::

    cost = d(a, t) - priorWeight * priority(t) - ageWeight * age(t) - switchBonus * [a works for t]

* ``d(a, t)``: the route distance from the AGV (where it is committed to) to the pick location;
* ``priorWeight`` (default 10 m per priority level) and ``ageWeight`` (default 0.01 m per
  second waited): when transports outnumber AGVs, these choose *which* transports are served
  now; a bonus that is the same for every AGV never changes *which AGV* serves a transport,
  so with enough AGVs the matching minimises the total route distance. The priority grows
  with age already (report 4.3.2), so the age weight is only a small tie-breaker: on the
  warehouse at the heavy load (0.0006/s, 3 seeds, 2 h) the mean wait was 480 s with
  ``ageWeight`` 0, 716 s with 0.05, 767 s with 0.1 and 850 s with 0.5 (serving the oldest
  first lengthens everyone's wait), with the same throughput;
* ``switchBonus`` (default 5 m): the current assignment is kept unless another is better by
  more than that, so two AGVs closing in on two transports do not swap them back and forth.

Left out of the matching: AGVs carrying, AGVs busy at a station, and an AGV standing ready
on the pick location of its own transport (it picks up in this step). Messages: those of a
central server (see :mod:`agvsumo.controllers.dispatch`); a re-assignment is one order to
the AGV that gets the transport and one cancel to the AGV that loses it.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from agvsumo.controllers.dispatch import SERVER_PARAMS, Dispatcher
from agvsumo.param import Param
from agvsumo.world.view import CHARGE, TransportView, View

UNREACHABLE = 1e12  # a finite stand-in for "no route", so the solver always has a matching


def matching(cost: np.ndarray) -> list[tuple[int, int]]:
    """The minimum-cost pairs (row, column) of a cost matrix, leaving out unreachable
    pairs (``inf``).

    >>> matching(np.array([[1.0, 5.0], [2.0, 9.0]]))
    [(0, 1), (1, 0)]
    """
    if cost.size == 0:
        return []
    finite = np.where(np.isfinite(cost), cost, UNREACHABLE)
    # imported here: scipy.optimize takes 0.37 s to import, paid by central runs only
    from scipy.optimize import linear_sum_assignment

    rows, cols = linear_sum_assignment(finite)
    return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True) if math.isfinite(cost[r, c])]


class CentralController(Dispatcher):
    NAME = "central"
    BINDING = False
    PARAMS: ClassVar[dict[str, Param]] = {
        **SERVER_PARAMS,
        "priorWeight": Param(
            10.0, "central: metres of route one priority level is worth", 0.0, tune=(1, 100)
        ),
        "ageWeight": Param(
            0.01, "central: metres of route one second of waiting is worth", 0.0, tune=(0.001, 0.1)
        ),
        "switchBonus": Param(
            5.0, "central: metres a new assignment must gain to replace one", 0.0, tune=(0.5, 50)
        ),
    }

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        if not (new or self.freed or self.moved):
            return
        rules = self.charging if self.charging.on(view) else None
        agvs = [
            a
            for a in view.agvs
            if a.load is None
            and (a.task is None or a.task == CHARGE)
            and not self._picks_now(view, a)
            and not (rules is not None and rules.busy(view, a))
        ]
        held = {self.job[a.id] for a in view.agvs if a.id in self.job and a not in agvs}
        transports = [
            t for t in view.transports.values() if t.state == "waiting" and t.id not in held
        ]
        transports.sort(key=lambda t: (t.created, int(t.id.removeprefix("t"))))
        pairs = matching(self.costs(view, agvs, transports))
        matched = {agvs[i].id: transports[j] for i, j in pairs}
        for agv in agvs:  # releases first: a transport may move from one AGV to another
            if agv.id in self.job and (
                agv.id not in matched or matched[agv.id].id != self.job[agv.id]
            ):
                self.release(agv.id)
        for agv_id, t in matched.items():
            self.assign(agv_id, t)

    def costs(self, view: View, agvs, transports: list[TransportView]) -> np.ndarray:
        """The cost matrix (AGVs x transports) of the module doc."""
        p = self.params
        d = self.distances
        rows = [d.index[a.committed] for a in agvs]
        cost = d.table(rows, d.columns([t.pick for t in transports]))
        bonus = np.array(
            [
                p["priorWeight"] * t.priority + p["ageWeight"] * (view.time - t.created)
                for t in transports
            ]
        )
        cost += np.array([a.committed_distance for a in agvs])[:, None] - bonus[None, :]
        column = {t.id: j for j, t in enumerate(transports)}
        for i, agv in enumerate(agvs):
            j = column.get(self.job.get(agv.id))
            if j is not None:
                cost[i, j] -= p["switchBonus"]
        if self.charging.on(view):  # short of energy for the trip: no pair (batteries)
            for i, agv in enumerate(agvs):
                for j, t in enumerate(transports):
                    if not self.affordable(agv, t):
                        cost[i, j] = np.inf
        return cost

    def _picks_now(self, view: View, agv) -> bool:
        tid = self.job.get(agv.id)
        return tid is not None and agv.station == view.transports[tid].pick and not agv.plan
