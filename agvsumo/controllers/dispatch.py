"""What the dispatching peers share: who works for which transport, and driving there.

:class:`Dispatcher` is the base of ``greedy``, ``central`` and ``dyncnet``. A subclass
decides *who works for what* in :meth:`Dispatcher.dispatch` by calling
:meth:`~Dispatcher.assign` and :meth:`~Dispatcher.release`; the base drives every AGV that
works for a transport along the shortest route to its pick location, picks up, drives the
shortest route to the drop location and drops, exactly as CNET does, so the peers differ
in assignment only.

Binding or open assignment. ``BINDING = True`` (greedy): an assignment is permanent and
recorded at once (the ``assigned`` event). ``BINDING = False`` (central, dyncnet): an
assignment stays open until pick-up, like the field method's most important transport; it
is recorded as ``considered`` each time it changes and as ``assigned`` at pick-up, so the
measure "transports considered" counts the re-assignments an AGV went through.

An AGV that loses its transport and gets no other one stops at the station it is committed
to; the fleet sends it to a park station once it has stood idle for ``park_after`` seconds.

Messages of a central server (greedy, central): a real deployment sends one *request*
from a pick station to the server when a transport appears, one *state* report from an AGV
each time it enters a segment (the VDA 5050 node-reached report that lets the server know
where its AGVs are), one *order* when an AGV gets a transport and one *cancel* when it loses
one. Each is a unicast, counted as one transmission and one delivery.
"""

from __future__ import annotations

import sys
from typing import ClassVar

import numpy as np

from agvsumo.comms import Channel, Message
from agvsumo.controllers import Param
from agvsumo.distances import Distances
from agvsumo.layout import Layout
from agvsumo.view import (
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


def transport_order(t: TransportView) -> tuple:
    """Priority first (highest), then age (oldest), then creation order."""
    return (-t.priority, t.created, int(t.id.removeprefix("t")))


class Dispatcher:
    NAME: ClassVar[str] = ""
    PARAMS: ClassVar[dict[str, Param]] = {}
    BINDING: ClassVar[bool] = True
    SERVER: ClassVar[bool] = True  # count a central server's requests and state reports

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
        self.params = params
        self.trace = trace
        self.target: dict[str, str] = {}  # agv -> transport it works for, not yet picked
        self.holder: dict[str, str] = {}  # transport -> agv (the inverse of ``target``)
        self.carrying: set[str] = set()  # agvs with their transport on board
        self.heading: dict[str, str] = {}  # agv -> station its plan leads to
        self.free_since: dict[str, float] = {}
        self.known: set[str] = set()
        self.freed = False  # an AGV became free this step
        self.moved = 0  # AGVs that entered a segment since the last step
        self._edges: list[tuple[str, str]] | None = None
        self._out: list[Decision] = []

    # ------------------------------------------------------------ the step

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]:
        self._out = []
        self._observe(view)
        new = [t for tid, t in view.transports.items() if tid not in self.known]
        self.known.update(t.id for t in new)
        if self.SERVER and new:
            self.channel.record("request", len(new), len(new))
        self.dispatch(view, new)
        self._drive(view)
        return self._out

    def dispatch(self, view: View, new: list[TransportView]) -> None:
        """Assign and release; called once per step before the AGVs are driven."""
        raise NotImplementedError

    # ------------------------------------------------------------ who works for what

    def free(self, agv: AgvView) -> bool:
        """Neither carrying nor working for a transport nor busy at a station."""
        return agv.load is None and agv.id not in self.target and agv.task is None

    def distance(self, agv: AgvView, pick: str) -> float:
        """Route metres from where the AGV is (its committed station and what is left to
        drive there) to ``pick``."""
        return agv.committed_distance + self.distances(agv.committed, pick)

    def assign(self, agv_id: str, tid: str) -> None:
        """``agv_id`` now works for ``tid``; whoever worked for ``tid`` before is released,
        and so is the transport ``agv_id`` worked for."""
        old = self.target.get(agv_id)
        if old == tid:
            return
        if old is not None:
            del self.holder[old]
        prev = self.holder.get(tid)
        if prev is not None:
            self.release(prev)
        self.target[agv_id], self.holder[tid] = tid, agv_id
        if self.SERVER:
            self.channel.record("order", 1, 1)
        self._out.append(Assign(agv_id, tid) if self.BINDING else Consider(agv_id, tid))
        self._log(agv_id, f"works for {tid}" + (f" (was {old})" if old else ""))

    def release(self, agv_id: str) -> None:
        """``agv_id`` no longer works for its transport (open assignments only)."""
        tid = self.target.pop(agv_id, None)
        if tid is None:
            return
        del self.holder[tid]
        if self.SERVER:
            self.channel.record("cancel", 1, 1)
        self._out.append(Consider(agv_id, None))
        self._log(agv_id, f"released from {tid}")

    # ------------------------------------------------------------ following the fleet

    def _observe(self, view: View) -> None:
        """Pick-ups done, drops done (the AGV is free again), AGVs that entered a segment
        (and their state reports)."""
        self.freed = view.step <= 1  # the fleet enters
        for agv in view.agvs:
            if agv.load is not None and self.target.get(agv.id) == agv.load:
                del self.holder[self.target.pop(agv.id)]
                self.carrying.add(agv.id)
            elif agv.load is None and agv.id in self.carrying and agv.task is None:
                self.carrying.discard(agv.id)
                self.free_since[agv.id] = view.time
                self.freed = True
        edges = [a.edge for a in view.agvs]
        if self._edges is not None:
            self.moved = sum(a != b for a, b in zip(edges, self._edges, strict=True))
            if self.SERVER and self.moved:
                self.channel.record("state", self.moved, self.moved)
        self._edges = edges

    def _drive(self, view: View) -> None:
        """Route each AGV to the pick location of its transport, or to the drop location
        of its load, and pick up or drop there."""
        for agv in view.agvs:
            if agv.task is not None:
                continue
            if agv.id in self.carrying:
                target, action = agv.load_drop, [Drop(agv.id)]
            elif agv.id in self.target:
                tid = self.target[agv.id]
                target = view.transports[tid].pick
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
                self._out.append(
                    Reroute(agv.id, tuple(self.distances.path(agv.committed, target)[1:]))
                )
                self.heading[agv.id] = target

    def _log(self, agv_id: str, text: str) -> None:
        if self.trace == agv_id:
            print(f"{self.NAME} {agv_id}: {text}", file=sys.stderr)
