"""The Contract-Net reference controller (report 6.2.1).

A new transport broadcasts a request (id, pick location) to all AGVs; each AGV not assigned
to a transport bids its route distance to the pick location (from the station it is
committed to, plus the metres still to drive there), the others decline; the transport
awards the smallest bid (ties: the lower AGV index). Assignment is immediate and permanent:
the AGV drives the shortest route to the pick location, picks up, drives the shortest route
to the drop location and drops. A transport that every AGV declined waits; waiting
transports retry, in order of priority (then age), whenever an AGV has become free, until
one of them is declined again.

Messages: a request is one transmission delivered to every AGV, each AGV's bid or decline
one unicast, the award one unicast; all are counted. The auction completes within the step
it starts in, as in the report's simulator, where messages were delivered immediately.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from agvsumo.comms import Channel, Message
from agvsumo.controllers import Param
from agvsumo.distances import Distances
from agvsumo.layout import Layout
from agvsumo.view import AgvView, Assign, Decision, Drop, PickUp, Reroute, TransportView, View


class CnetController:
    NAME = "cnet"
    PARAMS: ClassVar[dict[str, Param]] = {}

    def __init__(
        self,
        layout: Layout,
        distances: Distances,
        channel: Channel,
        params: dict,
        rng: np.random.Generator,
        trace: str | None = None,
    ):
        self.distances = distances
        self.channel = channel
        self.assigned: dict[str, str] = {}  # agv -> transport
        self.carrying: dict[str, str] = {}  # agv -> transport, once picked
        self.known: set[str] = set()
        self.waiting: list[str] = []

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]:
        decisions: list[Decision] = []
        ready = [view.agvs[i] for i in view.ready]
        freed = self._free_finished(ready) or view.step <= 1  # step 1: the fleet enters
        new = [t for tid, t in view.transports.items() if tid not in self.known]
        self.known.update(t.id for t in new)
        queue = [view.transports[t] for t in self.waiting if t in view.transports] if freed else []
        order = sorted(queue + new, key=lambda t: (-t.priority, t.created, int(t.id[1:])))
        new_ids = {t.id for t in new}
        failed = False
        winners = []
        bidders = _Bidders(self, view) if order else None
        for t in order:
            if failed and t.id not in new_ids:
                continue  # no AGV is free: waiting transports retry when one becomes free
            winner = bidders.auction(t)
            if winner is None:
                failed = True
                if t.id not in self.waiting:
                    self.waiting.append(t.id)
                continue
            if t.id in self.waiting:
                self.waiting.remove(t.id)
            self.assigned[winner.id] = t.id
            bidders.awarded(winner)
            decisions.append(Assign(winner.id, t.id))
            winners.append(winner)
        unique = {a.id: a for a in ready + winners}  # a winner may stand ready as well
        decisions.extend(self._drive(view, list(unique.values())))
        return decisions

    def bid(self, agv: AgvView, transport: TransportView) -> float | None:
        """The AGV's bid for a transport: its route distance, or None (decline)."""
        if agv.id in self.assigned or agv.load is not None:
            return None
        return agv.committed_distance + self.distances(agv.committed, transport.pick)

    def auction(self, view: View, transport: TransportView) -> AgvView | None:
        """One request-bid-award round; returns the winner (None: all declined)."""
        bids = [(b, a.index, a) for a in view.agvs if (b := self.bid(a, transport)) is not None]
        return self._award(view, bids)

    def _award(self, view: View, bids) -> AgvView | None:
        """The award of one auction over ``bids`` ((bid, index, agv), None: declined)."""
        n = len(view.agvs)
        self.channel.record("cnet-request", 1, n)
        self.channel.record("cnet-reply", n, n)
        if not bids:
            return None
        best = min(bids, key=lambda x: (x[0], x[1]))
        if not math.isfinite(best[0]):
            return None
        self.channel.record("cnet-award", 1, 1)
        return best[2]

    def _free_finished(self, ready: list[AgvView]) -> bool:
        """Follow the AGVs that stand ready: a pick-up done, or a drop done (the AGV is
        free again). True if an AGV became free."""
        freed = False
        for agv in ready:
            tid = self.assigned.get(agv.id)
            if tid is None:
                continue
            if agv.load == tid:
                self.carrying[agv.id] = tid
            elif self.carrying.get(agv.id) == tid and agv.load is None:
                del self.assigned[agv.id], self.carrying[agv.id]
                freed = True
        return freed

    def _drive(self, view: View, agvs: list[AgvView]) -> list[Decision]:
        """Decisions for assigned AGVs that stand ready (or were just awarded)."""
        out: list[Decision] = []
        for agv in agvs:
            tid = self.assigned.get(agv.id)
            if tid is None or agv.task is not None:
                continue
            if agv.load is None:
                if tid not in view.transports:
                    continue  # being picked up this very step
                target = view.transports[tid].pick
                action = PickUp(agv.id, tid)
            else:
                target = agv.load_drop
                action = Drop(agv.id)
            if agv.station == target and not agv.plan:
                out.append(action)
            elif (not agv.plan or agv.parking) and agv.committed != target:
                out.append(Reroute(agv.id, tuple(self.distances.path(agv.committed, target)[1:])))
        return out


class _Bidders:
    """The AGVs that bid in one step's auctions, their bids computed for all at once.

    Within a step nothing an AGV bids with changes (the fleet acts on the decisions
    afterwards) except that a winner declines from then on; so :meth:`CnetController.bid`
    over every AGV becomes one array of distances per auction, with the same values (the
    same two numbers added), the same declines and the same award (the smallest bid, the
    lower index on a tie). A subclass that bids otherwise keeps its own ``bid``.
    """

    def __init__(self, cnet: CnetController, view: View):
        self.cnet, self.view = cnet, view
        self.generic = type(cnet).bid is not CnetController.bid
        if self.generic:
            return
        d = cnet.distances
        free = [a for a in view.agvs if a.id not in cnet.assigned and a.load is None]
        self.agvs = free
        self.rows = np.array([d.index[a.committed] for a in free], dtype=np.intp)
        self.left = np.array([a.committed_distance for a in free], dtype=float)
        self.open = np.ones(len(free), dtype=bool)
        self.slot = {a.id: k for k, a in enumerate(free)}

    def auction(self, transport: TransportView) -> AgvView | None:
        cnet, view = self.cnet, self.view
        if self.generic:
            return cnet.auction(view, transport)
        col = cnet.distances.index[transport.pick]
        bids = self.left + cnet.distances.matrix[self.rows, col]
        live = np.flatnonzero(self.open)
        if not live.size:
            return cnet._award(view, [])
        k = int(live[np.argmin(bids[live])])  # the first smallest: the lowest index
        agv = self.agvs[k]
        return cnet._award(view, [(float(bids[k]), agv.index, agv)])

    def awarded(self, agv: AgvView) -> None:
        if not self.generic:
            self.open[self.slot[agv.id]] = False
