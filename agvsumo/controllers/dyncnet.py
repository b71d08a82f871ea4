"""Dynamic Contract-Net: the auction stays open until pick-up (issue 6; report 3.2, [21]).

As in CNET (report 6.2.1) a transport broadcasts a request (id, pick location), AGVs reply
with a bid (their route distance to the pick location) or a decline, and the transport
awards the best bid. Unlike CNET the award is not final until the AGV picks up:

* every transport not yet picked up announces again every ``announceEvery`` seconds (at
  once when it appears, and at once when an AGV has become free and it has no AGV);
* an AGV that is not carrying bids if it is free, if it already works for this transport
  (it bids its current distance), or if this transport is a *better offer*: closer than
  the one it works for by more than ``switchMargin`` metres; otherwise it declines;
* the transport awards the smallest bid (ties: the lower AGV index), but takes an AGV from
  its current holder only if that bid is smaller than the holder's distance by more than
  ``switchMargin``; the old holder gets a release message and is free again;
* an AGV that takes a new transport aborts the one it worked for (an abort message), which
  is auctioned again in the same step.

A transport auctions at most twice in one step, which ends chains of switches.

Messages, counted like CNET's: a request is one transmission delivered to every AGV, each
reply one unicast, an award one unicast, a release and an abort one unicast each. The
auction completes within the step it starts in, as CNET's does.
"""

from __future__ import annotations

import math
from collections import Counter, deque
from typing import ClassVar

from agvsumo.controllers import Param
from agvsumo.controllers.dispatch import Dispatcher, transport_order
from agvsumo.view import AgvView, TransportView, View

MAX_AUCTIONS_PER_STEP = 2


class DynCnetController(Dispatcher):
    NAME = "dyncnet"
    BINDING = False
    SERVER = False
    PARAMS: ClassVar[dict[str, Param]] = {
        "announceEvery": Param(10.0, "dyncnet: seconds between a transport's announcements", 1.0),
        "switchMargin": Param(5.0, "dyncnet: metres a bid must gain to take a transport over", 0.0),
    }

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.next_announce: dict[str, float] = {}

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        now = view.time
        due = [
            t
            for t in view.transports.values()
            if t.state == "waiting"
            and (
                self.next_announce.get(t.id, -math.inf) <= now + 1e-9
                or (self.freed and t.id not in self.holder)
            )
        ]
        queue = deque(sorted(due, key=transport_order))
        rounds: Counter[str] = Counter()
        while queue:
            t = queue.popleft()
            if rounds[t.id] >= MAX_AUCTIONS_PER_STEP:
                continue
            rounds[t.id] += 1
            self.next_announce[t.id] = now + self.params["announceEvery"]
            left = self.auction(view, t)
            if left is not None:
                queue.append(view.transports[left])

    def bid(self, view: View, agv: AgvView, t: TransportView) -> float | None:
        """The AGV's bid for ``t`` (route metres), or None (decline)."""
        if agv.load is not None or agv.task is not None:
            return None
        d = self.distance(agv, t.pick)
        mine = self.target.get(agv.id)
        if mine is None or mine == t.id:
            return d
        current = self.distance(agv, view.transports[mine].pick)
        return d if d + self.params["switchMargin"] < current else None

    def auction(self, view: View, t: TransportView) -> str | None:
        """One request-bid-award round for ``t``; returns the transport the winner left
        (to be auctioned again), if any."""
        n = len(view.agvs)
        self.channel.record("dyncnet-request", 1, n)
        self.channel.record("dyncnet-reply", n, n)
        bids = [(b, a.index, a) for a in view.agvs if (b := self.bid(view, a, t)) is not None]
        if not bids:
            return None
        best, _, winner = min(bids, key=lambda x: (x[0], x[1]))
        holder = self.holder.get(t.id)
        if not math.isfinite(best) or winner.id == holder:
            return None
        if holder is not None:
            held = self.distance(view.agv(holder), t.pick)
            if not best + self.params["switchMargin"] < held:
                return None
            self.channel.record("dyncnet-release", 1, 1)
        left = self.target.get(winner.id)
        if left is not None:
            self.channel.record("dyncnet-abort", 1, 1)
        self.channel.record("dyncnet-award", 1, 1)
        self.assign(winner.id, t.id)
        return left
