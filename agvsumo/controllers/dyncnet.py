"""Dynamic Contract-Net: the auction stays open until pick-up (issue 6; report 3.2, [21]).

As in CNET (report 6.2.1) a transport broadcasts a request (id, round), AGVs reply with a
bid (their route distance to the pick location) or a decline, and the transport awards the
best bid. Unlike CNET the award is not final until the AGV picks up:

* every transport not yet picked up announces again every ``announceEvery`` seconds (at
  once when it appears, and at once when an AGV has become free and it has no AGV);
* an AGV that is not carrying bids if it is free, if it already works for this transport
  (it bids its current distance), or if this transport is a *better offer*: closer than
  the one it works for by more than ``switchMargin`` metres; otherwise it declines. Each
  reply says whether the AGV works for the transport that asks;
* the transport awards the smallest bid (ties: the lower AGV index), but takes an AGV from
  its current holder only if that bid is smaller than the holder's own bid by more than
  ``switchMargin``; the old holder gets a release message and is free again;
* an AGV that takes a new transport aborts the one it worked for (an abort message), which
  is auctioned again at once.

A transport auctions at most twice in one step, which ends chains of switches.

Messages, all through the channel: a request is one broadcast received by every AGV, each
reply one unicast, an award, a release and an abort one unicast each. On a perfect channel
an auction completes within the step it starts in, as CNET's does. On an imperfect one
(our choices; the method needs no acknowledgements, because every transport asks again
every ``announceEvery`` seconds):

* a transport waits for missing replies until the channel's round trip (2 x ``msg_delay``
  steps) plus ``replyTimeout`` seconds, then awards among the replies it has; a holder
  whose reply is missing keeps the transport;
* a lost award shows at the next announcement: the holder's reply says it does not work
  for the transport, which then takes the best bid as if it had no holder; a lost release
  or abort leaves two AGVs heading for one packet until one picks it up: the assigner
  tells the other when it learns of the pick-up, and an AGV that finds the packet taken is
  free again.
"""

from __future__ import annotations

import math
from collections import Counter, deque
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from agvsumo.controllers.dispatch import Dispatcher, transport_order
from agvsumo.param import Param
from agvsumo.world.view import CHARGE, AgvView, TransportView, View

MAX_AUCTIONS_PER_STEP = 2


@dataclass
class _Round:
    number: int
    started: float
    replies: dict[int, tuple[float | None, bool]] = field(default_factory=dict)  # (bid, mine)


class DynCnetController(Dispatcher):
    NAME = "dyncnet"
    BINDING = False
    SERVER = False
    CANCEL = "dyncnet-release"
    KINDS: ClassVar[frozenset[str]] = frozenset(
        {"dyncnet-request", "dyncnet-reply", "dyncnet-award", "dyncnet-release", "dyncnet-abort"}
    )
    PARAMS: ClassVar[dict[str, Param]] = {
        "announceEvery": Param(
            10.0, "dyncnet: seconds between a transport's announcements", 1.0, tune=(2, 60)
        ),
        "switchMargin": Param(
            5.0, "dyncnet: metres a bid must gain to take a transport over", 0.0, tune=(0.5, 50)
        ),
        "replyTimeout": Param(
            2.0, "dyncnet: seconds beyond the round trip a transport waits for missing bids", 0.0
        ),
    }

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.next_announce: dict[str, float] = {}
        self.rounds: dict[str, _Round] = {}  # transport -> its auction waiting for replies
        self._number: Counter[str] = Counter()
        self._aborted: list[str] = []  # transports whose AGV aborted them this step

    def decide(self, view, inbox):
        self._aborted = []
        return super().decide(view, inbox)

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        now = view.time
        for tid in sorted(self.rounds, key=lambda t: int(t[1:])):
            if tid in view.transports:
                self._settle(view, view.transports[tid], self.rounds[tid])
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
        queue.extend(view.transports[t] for t in self._take_aborted(view))
        auctions: Counter[str] = Counter()
        while queue:
            t = queue.popleft()
            if auctions[t.id] >= MAX_AUCTIONS_PER_STEP or t.state != "waiting":
                continue
            auctions[t.id] += 1
            self.next_announce[t.id] = now + self.params["announceEvery"]
            self.auction(view, t)
            queue.extend(view.transports[a] for a in self._take_aborted(view))

    def bid(self, view: View, agv: AgvView, t: TransportView) -> float | None:
        """The AGV's bid for ``t`` (route metres), or None (decline; with batteries also
        while it charges below the good level or lacks the energy for ``t``)."""
        if agv.load is not None or (agv.task is not None and agv.task != CHARGE):
            return None
        if self.charging.on(view) and (
            self.charging.busy(view, agv) or not self.affordable(agv, t)
        ):
            return None
        d = self.distance(agv, t.pick)
        mine = self.target.get(agv.id)
        if mine is None or mine == t.id:
            return d
        current = self.distance(agv, self.pick_of[mine])
        return d if d + self.params["switchMargin"] < current else None

    def auction(self, view: View, t: TransportView) -> None:
        """One request-bid-award round for ``t``."""
        self._number[t.id] += 1
        rnd = _Round(self._number[t.id], view.time)
        ids = [a.id for a in view.agvs]
        body = (0, None, (t.id, rnd.number))
        heard = self.channel.send_now("dyncnet-request", t.id, ids, body, True)
        replies = [(self.bid(view, a, t), self.target.get(a.id) == t.id) for a in view.agvs]
        if heard is None:
            self.channel.send_each_now("dyncnet-reply", ids, t.id, None)
            rnd.replies = dict(enumerate(replies))
        else:
            rows = np.flatnonzero(heard)
            back = self.channel.send_each_now(
                "dyncnet-reply", [ids[k] for k in rows], t.id,
                lambda j: (0, None, (t.id, rnd.number, *replies[rows[j]])),
            )  # fmt: skip
            rnd.replies = {k: replies[k] for k in rows[back].tolist()}
        self._settle(view, t, rnd)

    def _settle(self, view: View, t: TransportView, rnd: _Round) -> None:
        """Award ``t`` once every AGV has replied or the deadline has passed."""
        wait = self.channel.round_trip(view.step_length) + self.params["replyTimeout"]
        if len(rnd.replies) < len(view.agvs) and view.time < rnd.started + wait - 1e-9:
            self.rounds[t.id] = rnd
            return
        self.rounds.pop(t.id, None)
        offers = [(b, k) for k, (b, _) in rnd.replies.items() if b is not None]
        if not offers:
            return
        best, k = min(offers)
        winner = view.agvs[k]
        holder = self.holder.get(t.id)
        said = None if holder is None else rnd.replies.get(view.agv(holder).index)
        if said is not None and not said[1]:  # the holder does not know it holds t
            del self.holder[t.id]
            holder = said = None
        if not math.isfinite(best) or winner.id == holder:
            return
        if holder is not None:
            if said is None or said[0] is None or not best + self.params["switchMargin"] < said[0]:
                return  # no news of the holder, or not enough gain: it keeps t
            del self.holder[t.id]
            self._tell_released(holder, t.id)
        self.holder[t.id] = winner.id
        self.mail.send("dyncnet-award", t.id, winner.id, (t.id, t.pick), view.time)

    def _handle(self, kind: str, sender: str, receiver: str, payload: Any) -> None:
        view = self._view
        if kind == "dyncnet-request":
            tid, number = payload
            if tid in view.transports:
                self._reply(view, view.agv(receiver), view.transports[tid], number)
        elif kind == "dyncnet-reply":
            tid, number, bid, mine = payload
            rnd = self.rounds.get(tid)
            if rnd is not None and rnd.number == number:
                rnd.replies[view.agv(sender).index] = (bid, mine)
        elif kind == "dyncnet-award":
            self._award_arrives(view, receiver, *payload)
        elif kind == "dyncnet-release":
            self._lose(receiver, payload)
        elif kind == "dyncnet-abort" and self.holder.get(payload) == sender:
            del self.holder[payload]
            self._aborted.append(payload)

    def _reply(self, view: View, agv: AgvView, t: TransportView, number: int) -> None:
        reply = (t.id, number, self.bid(view, agv, t), self.target.get(agv.id) == t.id)
        self.mail.send("dyncnet-reply", agv.id, t.id, reply, view.time)

    def _award_arrives(self, view: View, agv_id: str, tid: str, pick: str) -> None:
        """The winner takes ``tid`` and aborts the transport it worked for."""
        agv = view.agv(agv_id)
        left = self.target.get(agv_id)
        busy = agv.task is not None and agv.task != CHARGE  # a new plan ends a charge
        if left == tid or agv.load is not None or busy:
            return  # busy: the transport learns at its next announcement
        if left is not None:
            self.mail.send("dyncnet-abort", agv_id, left, left, view.time)
        self._take(agv_id, tid, pick)

    def _take_aborted(self, view: View) -> list[str]:
        out = [t for t in self._aborted if t in view.transports]
        self._aborted = []
        return out
