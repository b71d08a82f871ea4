"""What the dispatching peers share: who works for which transport, and driving there.

:class:`Dispatcher` is the base of ``greedy``, ``central`` and ``dyncnet``. A subclass
decides *who works for what* in :meth:`Dispatcher.dispatch`; the base drives every AGV that
works for a transport along the shortest route to its pick location, picks up, drives the
shortest route to the drop location and drops, exactly as CNET does, so the peers differ
in assignment only.

Two sides, kept apart because messages between them go through the channel: the
*assigner* (a central server for greedy and central, the transports for dyncnet) knows who
it gave which transport (``job``, ``holder``); each *AGV* knows the transport it was told
to serve (``target``). On a perfect channel the two agree at every moment; with lost or
late messages an AGV acts on what has reached it.

Binding or open assignment. ``BINDING = True`` (greedy): an assignment is permanent and
recorded when the AGV receives it (the ``assigned`` event). ``BINDING = False`` (central,
dyncnet): an assignment stays open until pick-up, like the field method's most important
transport; it is recorded as ``considered`` each time it changes and as ``assigned`` at
pick-up, so the measure "transports considered" counts the re-assignments an AGV went
through.

An AGV that loses its transport and gets no other one stops at the station it is committed
to; the fleet sends it to a park station once it has stood idle for ``park_after`` seconds.
An AGV that reaches a pick location whose packet another AGV took (possible only when
messages went astray) is free again.

Messages of a central server (greedy, central), each a unicast through the channel: one
*request* from a pick station to the server when a transport appears, one *state* report
from an AGV each time it enters a segment (the VDA 5050 node-reached report that lets the
server know where its AGVs are), one *order* when an AGV gets a transport and one *cancel*
when it loses one. Requests, orders and cancels are reliable on a lossy channel (see
:mod:`agvsumo.controllers.mail`: acknowledged, sent again every ``resendAfter`` seconds); a
state report is not (the next one replaces it). Between two reports the server knows where
an AGV is by dead reckoning along the route it gave it (taken as exact); while an AGV's
latest report is lost or under way, the server sees the AGV where its last report that
arrived put it. The server learns that a pick-up or a drop finished without a message of
its own (the report's counts have none; a VDA 5050 vehicle would send a state).
"""

from __future__ import annotations

import sys
from dataclasses import replace
from types import MappingProxyType
from typing import Any, ClassVar

import numpy as np

from agvsumo.comms import Channel, Message
from agvsumo.controllers.charging import ChargeRules
from agvsumo.controllers.mail import Mail
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.param import Param
from agvsumo.world.view import (
    CHARGE,
    PICK,
    AgvView,
    Assign,
    Consider,
    Decision,
    Drop,
    PickUp,
    Reroute,
    Stay,
    TransportView,
    View,
)

SERVER_PARAMS: dict[str, Param] = {
    "resendAfter": Param(
        5.0, "server peers: seconds before an unacknowledged message is sent again", 1.0
    ),
}


def transport_order(t: TransportView) -> tuple:
    """Priority first (highest), then age (oldest), then creation order."""
    return (-t.priority, t.created, int(t.id.removeprefix("t")))


class Dispatcher:
    NAME: ClassVar[str] = ""
    TRACES: ClassVar[bool] = True  # --trace prints what each AGV works for
    PARAMS: ClassVar[dict[str, Param]] = SERVER_PARAMS
    BINDING: ClassVar[bool] = True
    SERVER: ClassVar[bool] = True  # a central server: requests, state reports, orders
    KINDS: ClassVar[frozenset[str]] = frozenset({"request", "state", "order", "cancel"})
    CANCEL: ClassVar[str] = "cancel"  # the kind that tells an AGV it lost its transport

    def __init__(
        self,
        layout: Layout,
        distances: Distances,
        channel: Channel,
        params: dict,
        rng: np.random.Generator,
        trace: str | None = None,
    ):
        self.layout = layout
        self.distances = distances
        self.channel = channel
        self.params = {name: p.default for name, p in self.PARAMS.items()} | dict(params)
        self.trace = trace
        self.target: dict[str, str] = {}  # agv -> transport it was told to serve, not picked
        self.pick_of: dict[str, str] = {}  # transport -> its pick location, as told
        self.job: dict[str, str] = {}  # agv -> transport, as the assigner gave it
        self.holder: dict[str, str] = {}  # transport -> agv (the inverse of ``job``)
        self.carrying: set[str] = set()  # agvs with their transport on board
        self.heading: dict[str, str] = {}  # agv -> station its plan leads to
        self.free_since: dict[str, float] = {}
        self.known: set[str] = set()  # transports the assigner knows of
        self.freed = False  # an AGV became free this step
        self.moved = 0  # state reports the server received this step
        self.mail = Mail(channel, self._handle, self.params.get("resendAfter", 5.0))
        self.charging = ChargeRules(layout, distances)
        self._edges: list[tuple[str, str]] | None = None
        self._out: list[Decision] = []
        self._new: list[str] = []  # transports the assigner learnt of this step
        self._requested: set[str] = set()  # transports whose pick station told the server
        self._now = 0.0
        self._view: View | None = None
        self._picture: dict[str, AgvView] = {}  # server: AGVs as their last report put them
        self._sent: dict[str, int] = {}  # agv -> number of its latest state report
        self._current: set[str] = set()  # AGVs whose latest report arrived

    # ------------------------------------------------------------ the step

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]:
        self._out, self._new, self.moved, self._now = [], [], 0, view.time
        self._view = view
        self._observe(view)
        if inbox:
            self.mail.read(inbox, self.KINDS)
        self._announce_new(view)
        self.mail.resend_due(view.time)
        if self.charging.on(view):  # each AGV's own rule, before it is offered work
            self._out.extend(self.charging.decide(view, {*self.job, *self.target,
                                                         *self.carrying}))  # fmt: skip
        seen = self._server_view(view)
        self.dispatch(seen, [seen.transports[t] for t in self._new if t in seen.transports])
        self._drive(view)
        return self._out

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        """Assign and release; called once per step before the AGVs are driven, with
        the assigner's view: the transports it knows of, the AGVs where it knows them."""
        raise NotImplementedError

    # ------------------------------------------------------------ the assigner's side

    def free(self, agv: AgvView) -> bool:
        """Neither carrying nor working for a transport nor busy at a station (charging
        above the good level is no such work; batteries: :mod:`.charging`)."""
        if agv.load is not None or agv.id in self.job:
            return False
        if agv.task is None:
            return not (self.charging.on(self._view) and self.charging.busy(self._view, agv))
        return agv.task == CHARGE and not self.charging.busy(self._view, agv)

    def affordable(self, agv: AgvView, t: TransportView) -> bool:
        """Whether the AGV has the energy for ``t`` (always, without batteries)."""
        return self.charging.affordable(self._view, agv, t.pick, t.drop)

    def distance(self, agv: AgvView, pick: str) -> float:
        """Route metres from where the AGV is (its committed station and what is left to
        drive there) to ``pick``."""
        return agv.committed_distance + self.distances(agv.committed, pick)

    def assign(self, agv_id: str, t: TransportView) -> None:
        """``agv_id`` now works for ``t``; whoever worked for ``t`` before is released, and
        so is the transport ``agv_id`` worked for. The server sends the order."""
        old = self.job.get(agv_id)
        if old == t.id:
            return
        if old is not None:
            del self.holder[old]
        prev = self.holder.get(t.id)
        if prev is not None:
            self.release(prev)
        self.job[agv_id], self.holder[t.id] = t.id, agv_id
        self.mail.send("order", "server", agv_id, (t.id, t.pick), self._now, ("agv", agv_id))

    def release(self, agv_id: str) -> None:
        """``agv_id`` no longer works for its transport (open assignments only)."""
        tid = self.job.pop(agv_id, None)
        if tid is None:
            return
        del self.holder[tid]
        self._tell_released(agv_id, tid)

    def _tell_released(self, agv_id: str, tid: str) -> None:
        """The assigner tells ``agv_id`` it no longer serves ``tid``: the server reliably,
        a transport (dyncnet) plainly, as its next announcement repairs a loss."""
        sender, key = ("server", ("agv", agv_id)) if self.SERVER else (tid, None)
        self.mail.send(self.CANCEL, sender, agv_id, tid, self._now, key)

    def _handle(self, kind: str, sender: str, receiver: str, payload: Any) -> None:
        """A message arrives (now, or after waiting in the channel)."""
        if kind == "order":
            self._take(receiver, *payload)
        elif kind == "cancel":
            self._lose(receiver, payload)
        elif kind == "request" and payload not in self.known:
            self.known.add(payload)
            self._new.append(payload)
        elif kind == "state":
            self._reported(sender, *payload)

    def _announce_new(self, view: View) -> None:
        """Pick stations tell the server of their new transports."""
        for tid in view.transports:
            if tid in self.known or tid in self._requested:
                continue
            if not self.SERVER:  # the transports assign themselves
                self.known.add(tid)
                self._new.append(tid)
                continue
            self._requested.add(tid)
            self.mail.send("request", tid, "server", tid, view.time, ("request", tid))

    # ------------------------------------------------------------ what the server sees

    def _reported(self, agv_id: str, number: int, snapshot: AgvView) -> None:
        self.moved += 1
        self._picture[agv_id] = snapshot
        if number == self._sent.get(agv_id):
            self._current.add(agv_id)

    def _report_moves(self, moved: list[AgvView]) -> None:
        """State reports of the AGVs that entered a segment."""
        ids = [a.id for a in moved]
        for a in moved:
            self._sent[a.id] = self._sent.get(a.id, 0) + 1
        got = self.channel.send_each_now(
            "state", ids, "server",
            lambda k: (0, None, (self._sent[ids[k]], AgvView.copy_of(moved[k]))),
        )  # fmt: skip
        if got is None:
            self.moved += len(ids)
            return
        for k, a in enumerate(moved):
            self._current.discard(a.id)
            if got[k]:
                self._reported(a.id, self._sent[a.id], AgvView.copy_of(a))

    def _server_view(self, view: View) -> View:
        """The view as the server knows it: itself on a perfect channel; else the known
        transports and each AGV as its last report put it (with what it carries)."""
        if self.channel.perfect or not self.SERVER:
            return view
        agvs = tuple(
            a
            if a.id in self._current
            else replace(self._picture[a.id], load=a.load, load_drop=a.load_drop, task=a.task)
            for a in view.agvs
        )
        known = {tid: t for tid, t in view.transports.items() if tid in self.known}
        return replace(view, agvs=agvs, transports=MappingProxyType(known), positions_of=None)

    # ------------------------------------------------------------ the AGVs' side

    def _take(self, agv_id: str, tid: str, pick: str) -> None:
        """The AGV is told to serve ``tid``."""
        old = self.target.get(agv_id)
        if old == tid:
            return
        self.target[agv_id], self.pick_of[tid] = tid, pick
        self._out.append(Assign(agv_id, tid) if self.BINDING else Consider(agv_id, tid))
        self._log(agv_id, f"works for {tid}" + (f" (was {old})" if old else ""))

    def _lose(self, agv_id: str, tid: str) -> None:
        """The AGV is told it no longer serves ``tid`` (or finds its packet taken); once
        it picks up, it is bound."""
        if self.target.get(agv_id) != tid or self._view.agv(agv_id).task == PICK:
            return
        del self.target[agv_id]
        self._out.append(Consider(agv_id, None))
        self._log(agv_id, f"released from {tid}")

    def _observe(self, view: View) -> None:
        """Pick-ups done, drops done (the AGV is free again), AGVs that entered a segment
        (and their state reports)."""
        self.freed = view.step <= 1  # the fleet enters
        if not self._picture:
            self._picture = {a.id: AgvView.copy_of(a) for a in view.agvs}  # where they start
            self._current = set(self._picture)
        for agv in view.agvs:
            if agv.task == PICK and self.target.get(agv.id) in self.holder:
                self._picked(agv.id, self.target[agv.id])  # the packet leaves its station
            if agv.load is not None and agv.id not in self.carrying:
                self.carrying.add(agv.id)
                self.target.pop(agv.id, None)
            elif agv.load is None and agv.id in self.carrying and agv.task is None:
                self.carrying.discard(agv.id)
                self.free_since[agv.id] = view.time
                self.freed = True
        if not self.SERVER:
            return  # no state reports
        edges = [a.edge for a in view.agvs]
        if self._edges is not None:
            moved = [a for a, e in zip(view.agvs, self._edges, strict=True) if a.edge != e]
            if moved:
                self._report_moves(moved)
        self._edges = edges

    def _picked(self, agv_id: str, tid: str) -> None:
        """The assigner learns that ``agv_id`` picks ``tid`` up; an AGV it had given
        ``tid`` instead (messages went astray) is told to stop."""
        other = self.holder.pop(tid, None)
        if other is not None and self.job.get(other) == tid:
            del self.job[other]
        if other is not None and other != agv_id:
            self._tell_released(other, tid)
        if self.job.get(agv_id) == tid:
            del self.job[agv_id]

    def _drive(self, view: View) -> None:
        """Route each AGV to the pick location of its transport, or to the drop location
        of its load, and pick up or drop there."""
        for agv in view.agvs:
            if agv.task is not None and agv.task != CHARGE:
                continue  # (a new plan ends a charge)
            if agv.id in self.carrying:
                target, action = agv.load_drop, [Drop(agv.id)]
            elif agv.id in self.target:
                tid = self.target[agv.id]
                target = self.pick_of[tid]
                if tid not in view.transports and agv.station == target and not agv.plan:
                    self._lose(agv.id, tid)  # another AGV took it
                    continue
                action = [PickUp(agv.id, tid)]
                if not self.BINDING:
                    action.insert(0, Assign(agv.id, tid))  # binding from now on
            else:
                if self.heading.pop(agv.id, None) is not None and agv.plan:
                    self._out.append(Stay(agv.id))  # it lost its transport on the way
                continue
            if agv.station == target and not agv.plan:
                self._out.extend(action)
                self.heading.pop(agv.id, None)
            elif self.heading.get(agv.id) != target or (
                (not agv.plan or agv.parking) and agv.committed != target
            ):
                self._out.append(Reroute(agv.id, tuple(view.route(agv.committed, target)[1:])))
                self.heading[agv.id] = target

    def _log(self, agv_id: str, text: str) -> None:
        if self.trace == agv_id:
            print(f"{self.NAME} {agv_id}: {text}", file=sys.stderr)
