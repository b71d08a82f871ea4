"""The Contract-Net reference controller (report 6.2.1), its messages through the channel.

A new transport broadcasts a request (id, round, pick location) to all AGVs; each AGV that
is not assigned bids its route distance to the pick location (from the station it is
committed to, plus the metres still to drive there), the others decline; once every AGV
has replied, or a deadline has passed (report 3.2: "after the manager has received a
proposal from all bidders or after a deadline has expired"), the transport awards the
smallest bid it received (ties: the lower AGV index). The AGV that receives the award is
assigned for good: it drives the shortest route to the pick location, picks up, drives the
shortest route to the drop location and drops. A transport that no AGV bid for waits;
waiting transports retry, in order of priority (then age), whenever an AGV has become free
(the report's rule; that signal is not counted as a message) until one fails again.

On a perfect channel (no loss, no delay) every round is read in the step it is sent, so an
auction completes within the step it starts in, as in the report's simulator; its messages
are one request (one transmission, received by every AGV), one reply per AGV and one award.
On an imperfect one (``msg_loss``, ``msg_delay``; see :mod:`agvsumo.comms.channel`) the
protocol copes as a deployed one would. These are our choices; the report's channel was
perfect:

* a transport waits for missing replies until the channel's round trip (2 x ``msg_delay``
  steps, a deployed system's known latency) plus ``replyTimeout`` seconds have passed, then
  awards among the replies it has; replies to an earlier round are ignored;
* a transport that got no bid but not every AGV's reply (silence is no decline) asks again
  after ``retryAfter`` seconds, besides whenever an AGV becomes free; one whose auction was
  still open when an AGV became free asks again at once;
* an AGV that receives an award while it is assigned already (it bid in two auctions at
  once) refuses it, and the transport auctions again at once;
* on a lossy channel (``msg_loss`` > 0, or a capacity that may drop messages) the AGV
  acknowledges each award it takes (``cnet-ack``); a
  transport without the acknowledgement after the round trip plus ``ackTimeout`` seconds
  auctions again; an AGV asked by the transport it already works for answers with the
  acknowledgement instead of a bid. On a channel that loses nothing no acknowledgement is sent,
  as over a reliable link whose own acknowledgements are not the protocol's messages;
* an AGV that reaches a pick location whose packet another AGV took (both were awarded
  when messages went astray) is free again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from agvsumo.comms import Channel, Message
from agvsumo.controllers.bidders import Bidders
from agvsumo.controllers.charging import ChargeRules
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.param import Param
from agvsumo.world.view import (
    CHARGE,
    AgvView,
    Assign,
    Consider,
    Decision,
    Drop,
    PickUp,
    Reroute,
    TransportView,
    View,
)


@dataclass
class _Call:
    """One transport's current auction, as the transport keeps it."""

    round: int
    started: float
    bids: dict[int, float | None] = field(default_factory=dict)  # AGV index -> bid (None: no)
    awarded: str | None = None  # the AGV awarded, not yet acknowledged
    awarded_at: float = math.nan
    again: bool = False  # refused or unacknowledged: auction again
    everyone: bool = False  # every AGV replied at once (a perfect channel)


class CnetController:
    NAME = "cnet"
    PARAMS: ClassVar[dict[str, Param]] = {
        "replyTimeout": Param(
            2.0, "cnet: seconds beyond the round trip a transport waits for missing bids", 0.0
        ),
        "retryAfter": Param(
            10.0,
            "cnet: seconds before a transport that some AGVs did not answer asks again",
            1.0,
            tune=(2, 60),
        ),
        "ackTimeout": Param(
            5.0, "cnet: seconds beyond the round trip to wait for an award's acknowledgement", 0.0
        ),
    }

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
        self.params = {name: p.default for name, p in self.PARAMS.items()} | dict(params)
        self.acks = channel.lossy
        self.assigned: dict[str, str] = {}  # agv -> transport, as the AGV knows it
        self.pick_of: dict[str, str] = {}  # transport -> its pick location, for the AGV
        self.carrying: dict[str, str] = {}  # agv -> transport, once picked
        self.known: set[str] = set()
        self.waiting: list[str] = []
        self.calls: dict[str, _Call] = {}  # transport -> its auction not yet settled
        self.retry_at: dict[str, float] = {}  # waiting transports some AGVs did not answer
        self._rounds: dict[str, int] = {}
        self._out: list[Decision] = []
        self._bidders: Bidders | None = None
        self._awarded: list[str] = []  # AGVs that took an award this step
        self._freed_at = -math.inf  # when an AGV last became free
        self.charging = ChargeRules(layout, distances)
        self._view: View | None = None  # this step's, for the charging rules in bid()

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]:
        self._out, self._awarded = [], []
        self._bidders = None
        self._view = view
        ready = [view.agvs[i] for i in view.ready]
        freed = self._free_finished(view, ready) or view.step <= 1  # step 1: the fleet enters
        if freed:
            self._freed_at = view.time
        self._forget_picked(view)
        if inbox:
            self._read(view, inbox)
        if self.charging.on(view):
            self._out.extend(self.charging.decide(view, {*self.assigned, *self.carrying}))
        new = [t for tid, t in view.transports.items() if tid not in self.known]
        self.known.update(t.id for t in new)
        queue = [
            view.transports[t]
            for t in self.waiting
            if t in view.transports and (freed or self.retry_at.get(t, math.inf) <= view.time)
        ]
        order = sorted(queue + new, key=lambda t: (-t.priority, t.created, int(t.id[1:])))
        new_ids = {t.id for t in new}
        failed = False
        for t in order:
            if failed and t.id not in new_ids:
                continue  # no AGV is free: waiting transports retry when one becomes free
            if t.id in self.waiting:
                self.waiting.remove(t.id)
            failed |= self._announce(view, t) == "failed"
        if self.calls:
            self._settle_due(view)
        unique = {a.id: a for a in ready}
        unique.update((a, view.agv(a)) for a in self._awarded)
        self._out.extend(self._drive(view, list(unique.values())))
        return self._out

    def bid(self, agv: AgvView, transport: TransportView) -> float | None:
        """The AGV's bid for a transport: its route distance, or None (decline)."""
        if agv.id in self.assigned or agv.load is not None:
            return None
        if self.charging.on(self._view) and (
            self.charging.busy(self._view, agv)
            or not self.charging.affordable(self._view, agv, transport.pick, transport.drop)
        ):
            return None  # charging, or short of energy for the trip
        return agv.committed_distance + self.distances(agv.committed, transport.pick)

    # ------------------------------------------------------------ the transport's side

    def _announce(self, view: View, t: TransportView) -> str:
        """Start a round of ``t``'s auction: request, the replies that come at once, and
        the award if every reply is in. Returns "won", "failed" or "open"."""
        rnd = self._rounds.get(t.id, 0) + 1
        self._rounds[t.id] = rnd
        call = self.calls[t.id] = _Call(rnd, view.time)
        bidders = self._bidders_for(view)
        ids = bidders.ids
        heard = self.channel.send_now("cnet-request", t.id, ids, (t.id, rnd, t.pick), True)
        if heard is None:  # the perfect channel: every reply is in at once
            self.channel.send_each_now("cnet-reply", ids, t.id, None)
            call.everyone = True
            return self._award(view, t, call, bidders.best(t))
        bids = bidders.bids(t)
        own = [k for k in np.flatnonzero(heard).tolist() if self.assigned.get(ids[k]) == t.id]
        rows = np.array([k for k in np.flatnonzero(heard).tolist() if k not in own], np.intp)
        back = self.channel.send_each_now(
            "cnet-reply", [ids[k] for k in rows], t.id,
            lambda j: (t.id, rnd, _bid(bids[rows[j]])),
        )  # fmt: skip
        for k in rows[back].tolist():
            call.bids[k] = _bid(bids[k])
        for k in own:
            self._reply_own(view, view.agvs[k], t.id, rnd)
        if self.calls.get(t.id) is not call:
            return "won"  # its AGV acknowledged again: the auction is settled
        return self._settle(view, t, call)

    def _settle(self, view: View, t: TransportView, call: _Call) -> str:
        """Award ``t`` if every AGV has replied or the deadline has passed."""
        if call.awarded is not None:
            return "open"
        if len(call.bids) < len(view.agvs) and view.time < call.started + self._wait(
            view, "replyTimeout"
        ):
            return "open"
        offers = [(b, k) for k, b in call.bids.items() if b is not None and math.isfinite(b)]
        return self._award(view, t, call, min(offers)[1] if offers else None)

    def _award(self, view: View, t: TransportView, call: _Call, k: int | None) -> str:
        if k is None:
            self.calls.pop(t.id, None)
            if t.id not in self.waiting:
                self.waiting.append(t.id)
            if not call.everyone and self._freed_at >= call.started:
                self.retry_at[t.id] = view.time  # an AGV became free meanwhile: ask it now
            elif not call.everyone and len(call.bids) < len(view.agvs):  # silence: no decline
                self.retry_at[t.id] = view.time + self.params["retryAfter"]
            else:
                self.retry_at.pop(t.id, None)
            return "failed"
        agv = view.agvs[k]
        call.awarded, call.awarded_at = agv.id, view.time
        if self.channel.arrives_now("cnet-award", t.id, agv.id, (t.id, call.round)):
            self._take(view, agv, t.id, call.round)
            if not self.acks and self.assigned.get(agv.id) == t.id:
                self.calls.pop(t.id, None)  # no loss: a taken award needs no acknowledgement
        return "won"

    def _settle_due(self, view: View) -> None:
        """Auctions whose replies are in or overdue, and awards refused or unacknowledged."""
        for tid in sorted(self.calls, key=lambda t: int(t[1:])):
            call, t = self.calls.get(tid), view.transports.get(tid)
            if call is None or t is None:
                continue
            late = view.time >= call.awarded_at + self._wait(view, "ackTimeout")
            if call.again or (call.awarded is not None and late and self.acks):
                self._announce(view, t)
            elif call.awarded is not None and late:
                del self.calls[tid]  # no loss and no refusal: the award was taken
            else:
                self._settle(view, t, call)

    def _wait(self, view: View, timeout: str) -> float:
        return self.channel.round_trip(view.step_length) + self.params[timeout] - 1e-9

    def _forget_picked(self, view: View) -> None:
        for tid in [t for t in self.calls if t not in view.transports]:
            del self.calls[tid]
        if self.waiting:  # a transport another AGV took (messages went astray) waits no more
            self.waiting = [t for t in self.waiting if t in view.transports or t in self.calls]

    # ------------------------------------------------------------ messages that waited

    def _read(self, view: View, inbox: dict[str, list[Message]]) -> None:
        """Messages delivered late (a delayed channel): requests and awards to AGVs;
        replies, acknowledgements and refusals to transports."""
        for name in sorted(inbox, key=lambda n: (n[0], int(n.lstrip("agvt")))):
            for msg in inbox[name]:
                tid, rnd = msg.payload[0], msg.payload[1]
                call = self.calls.get(tid)
                if msg.kind == "cnet-request" and tid in view.transports:
                    self._reply(view, view.agv(name), view.transports[tid], rnd)
                elif msg.kind == "cnet-award" and tid in view.transports:
                    self._take(view, view.agv(name), tid, rnd)
                elif msg.kind == "cnet-ack":  # of any round: the AGV drives there
                    self._acknowledged(tid, msg.sender)
                elif call is None or call.round != rnd:
                    continue  # an earlier round's
                elif msg.kind == "cnet-reply":
                    call.bids[view.agv(msg.sender).index] = msg.payload[2]
                elif msg.kind == "cnet-refuse" and call.awarded == msg.sender:
                    call.again = True

    def _reply(self, view: View, agv: AgvView, t: TransportView, rnd: int) -> None:
        if self.assigned.get(agv.id) == t.id:
            self._reply_own(view, agv, t.id, rnd)
            return
        bid = self.bid(agv, t)
        got = self.channel.arrives_now("cnet-reply", agv.id, t.id, (t.id, rnd, bid))
        call = self.calls.get(t.id)
        if got and call is not None and call.round == rnd:
            call.bids[agv.index] = bid

    def _reply_own(self, view: View, agv: AgvView, tid: str, rnd: int) -> None:
        """Asked by its own transport (its acknowledgement went astray): acknowledge."""
        if self.channel.arrives_now("cnet-ack", agv.id, tid, (tid, rnd)):
            self._acknowledged(tid, agv.id)

    def _acknowledged(self, tid: str, agv_id: str) -> None:
        call = self.calls.get(tid)
        if call is not None and call.awarded in (None, agv_id):
            del self.calls[tid]

    # ------------------------------------------------------------ the AGV's side

    def _take(self, view: View, agv: AgvView, tid: str, rnd: int) -> None:
        """An award arrives: take it if free, else refuse."""
        call = self.calls.get(tid)
        if agv.id in self.assigned or agv.load is not None:
            if self.assigned.get(agv.id) == tid:
                return
            got = self.channel.arrives_now("cnet-refuse", agv.id, tid, (tid, rnd))
            if got and call is not None and call.awarded == agv.id:
                call.again = True
            return
        self.assigned[agv.id] = tid
        self.pick_of[tid] = view.transports[tid].pick
        if self._bidders is not None:
            self._bidders.awarded(agv)
        self._awarded.append(agv.id)
        self._out.append(Assign(agv.id, tid))
        if self.acks:
            self._reply_own(view, agv, tid, rnd)

    def _bidders_for(self, view: View) -> Bidders:
        if self._bidders is None:
            generic = type(self).bid is not CnetController.bid  # a subclass bids otherwise
            self._bidders = Bidders(self, view, generic)
        return self._bidders

    def _free_finished(self, view: View, ready: list[AgvView]) -> bool:
        """Follow the AGVs that stand ready: a pick-up done, a drop done (the AGV is free
        again), or a pick location reached whose packet another AGV took. True if an AGV
        became free."""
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
            elif tid not in view.transports and agv.station == self.pick_of.get(tid):
                del self.assigned[agv.id]
                self._out.append(Consider(agv.id, None))
                freed = True
        return freed

    def _drive(self, view: View, agvs: list[AgvView]) -> list[Decision]:
        """Decisions for assigned AGVs that stand ready (or were just awarded)."""
        out: list[Decision] = []
        for agv in agvs:
            tid = self.assigned.get(agv.id)
            if tid is None or (agv.task is not None and agv.task != CHARGE):
                continue  # (a new plan ends a charge)
            if agv.load is None:
                target = self.pick_of[tid]  # if another AGV took it, it finds out there
                action = PickUp(agv.id, tid)
            else:
                target = agv.load_drop
                action = Drop(agv.id)
            if agv.station == target and not agv.plan:
                out.append(action)
            elif (not agv.plan or agv.parking) and agv.committed != target:
                out.append(Reroute(agv.id, tuple(view.route(agv.committed, target)[1:])))
        return out


def _bid(value: float) -> float | None:
    """A reply's content: the bid, or None for a decline (nan in the bid array)."""
    return None if value != value else float(value)
