"""One simulated AGV under a master control (issue 18): the orders and instant actions it
receives, turned step by step into the fleet's decisions, and the state it reports.

How an order is driven: the released base is handed to the fleet one stretch at a time,
from where the AGV stands up to the next node with actions (or the base's end); the fleet
authorises it station by station as its reservations allow (``reserve_ahead``), so an
AGV never drives through another, whatever the master control orders. At a node with
actions it stands, runs them one after another, then drives on. Unreleased nodes (the
horizon) are shown in the state, never driven: the AGV waits at the base's end for an
update.

What the specification leaves to the vehicle, and our choices:

* ``pick`` asks the run for a packet at the node (a transport created there, its drop
  open) and loads it in the dwell time; ``drop`` puts the load down (waiting, as in every
  run, while the drop location still holds an earlier packet). A pick with a load on
  board or a drop without one is FAILED with an error; so is any other action type (the
  order is rejected before: :func:`~agvsumo.vda5050.orders.check_map`).
* ``startPause`` and ``cancelOrder`` stop the AGV at the next station it is committed to
  (it holds whole segments: it cannot stop between stations); a running dwell is not
  interrupted, it ends as it ends. cancelOrder is RUNNING until the AGV stands with no
  action running, then FINISHED; without an order to cancel it is FAILED with a
  ``noOrderToCancel`` error (6.6.3.2).
* An AGV that waits more than :data:`BLOCKED_AFTER` seconds for another AGV in its way
  reports a ``blockedByAgv`` warning (our name) naming it and the station it waits for;
  the master control must resolve it (the fleet moves no AGV on its own here).
"""

from __future__ import annotations

import math

from agvsumo.vda5050.inbound import references
from agvsumo.vda5050.messages import INSTANT_ACTIONS, Snapshot, Vehicle, action_names
from agvsumo.vda5050.orders import Action, Order, Rejected, receive
from agvsumo.vda5050.progress import FAILED, FINISHED, RUNNING, WAITING, Progress
from agvsumo.world.view import (
    CHARGE,
    CHARGING,
    AgvView,
    Append,
    Charge,
    Drop,
    PickUp,
    Stay,
    StopCharge,
)

#: the error types of a rejected order: a master control (openTCS's driver) takes any of
#: them in the state for a rejection, so they go once an order or update is accepted
REJECTIONS = ("validationError", "orderError", "noRouteError", "orderUpdateError")
BLOCKED_AFTER = 5.0  # s standing in another AGV's way before the warning
SEEN_IDS = 10_000  # instant actionIds remembered, to know a resent one
KEPT_ERRORS = 8  # errors of one kind in the state
DESCRIPTION = 300  # characters of an error's description (it may quote what was sent)


class VdaAgv:
    def __init__(self, vehicle: Vehicle, layout, start: str, names: dict | None = None,
                 unknown: str = "reject"):  # fmt: skip
        self.vehicle = vehicle
        self.layout = layout
        self.names = names or action_names()  # actionType -> the action it runs
        self.unknown = unknown  # an order with other actions: "reject" it, or "fail" them
        self.progress: Progress | None = None
        self.cancelled = False  # the held order was cancelled
        self.paused = False
        self.errors: list[tuple] = []  # the state's errors
        self.instant: dict[str, list] = {}  # instant actionId -> [type, status, result]
        self.seen: dict[str, None] = {}  # instant actionIds received (the latest SEEN_IDS)
        self.last_node, self.last_seq = start, 0
        self.planned = 0  # sequenceId of the last node handed to the fleet
        self.queue: list[Action] = []  # actions to run at the node it stands on
        self.current: Action | None = None  # the action running
        self.want_pick: str | None = None  # a packet asked for at this station
        self.stop = False  # Stay asked for (pause, cancel): not yet sent
        self.blocked_since: float | None = None
        self.outbox: list[str] = []  # messages asked for besides the state: "factsheet"
        self.log: list[tuple] = []  # (time, event, orderId, orderUpdateId, detail)
        self.dirty = True  # what the state reports changed
        self._logged_end: str | None = None  # the order whose end is logged

    # ------------------------------------------------------------ messages in

    def take_order(self, msg: dict, v: AgvView, now: float) -> None:
        """An order message: accepted (new, or an update stitched on), ignored (the same
        update again) or rejected with its error in the state; never raises."""
        p = self.progress
        held = p.order if p is not None else None
        busy = (p is not None and p.busy) or v.station is None
        try:
            order = receive(msg, self.layout, held, busy, v.station or self.last_node,
                            self.last_seq, self.names, self.unknown)  # fmt: skip
        except Rejected as rej:
            kind, _, description, own = rej.error
            refs = references("order", msg, "orderId", "orderUpdateId")
            self.refuse(kind, description, refs + tuple(r for r in own if r not in refs))
            self._log(now, "rejected", _plain(msg.get("orderId")),
                      _plain(msg.get("orderUpdateId")), self.errors[-1][2])  # fmt: skip
            return
        if order is None:
            return
        self.errors = [e for e in self.errors if e[0] not in REJECTIONS]  # (answered now)
        if held is not None and order.id == held.id:
            p.take(order)
            self.cancelled = False  # (an update after a cancel: driven as a new base)
            self._logged_end = None  # it ends again, later
            self._queue_at_start(order)
            self._log(now, "updated", order.id, order.update_id)
        else:
            self._new_order(order, now)
        self.dirty = True

    def _new_order(self, order: Order, now: float) -> None:
        self.progress = Progress(order)
        self.cancelled = False
        self.errors.clear()  # they were about the order before
        self.instant = {k: e for k, e in self.instant.items() if e[1] == RUNNING}
        self.planned = order.nodes[0].sequence
        self.last_node, self.last_seq = order.nodes[0].id, order.nodes[0].sequence
        self._logged_end = None
        self._queue_at_start(order)
        self._log(now, "received", order.id, order.update_id)

    def _queue_at_start(self, order: Order) -> None:
        """The actions of an order's (or update's) first node, where the AGV already is
        (or, for an update, reaches or has reached at the held base's end): run there."""
        first, p = order.nodes[0], self.progress
        if first.sequence <= p.done:
            self.queue += [a for a in p.actions_at(first) if p.status(a.id) == WAITING
                           and a not in self.queue and a != self.current]  # fmt: skip

    def instant_action(self, action: dict, v: AgvView, refs: tuple = ()) -> None:
        """One instant action (``refs``: its message's references, VDA 5050 7.1). An
        ``actionId`` already received is not run again: its state is reported as it is
        (openTCS's driver resends an instant action, same id, whenever a state arrives
        that does not show it yet; a resent cancelOrder was run again and FAILED while
        the first still ran, and openTCS took the FAILED one for done)."""
        aid, kind = action["actionId"], action["actionType"]
        self.dirty = True  # (a repeat too: the state that shows it goes out at once)
        if aid in self.seen:
            return
        self.seen[aid] = None
        if len(self.seen) > SEEN_IDS:
            del self.seen[next(iter(self.seen))]
        refs = (*refs, ("actionId", aid), ("actionType", kind))
        if kind not in INSTANT_ACTIONS:
            self.instant[aid] = [kind, FAILED, "not supported"]
            self.refuse("actionError", f"{kind!r} is not supported", refs)
            return
        status = FINISHED
        if kind == "cancelOrder":
            status = self._cancel(aid, v, refs)
        elif kind == "startPause":
            self.paused, self.stop = True, True
        elif kind == "stopPause":
            self.paused = False
        elif kind == "factsheetRequest":
            self.outbox.append("factsheet")
        elif kind in ("startCharging", "stopCharging"):  # run as node actions, where it stands
            self.queue.insert(0, Action(aid, kind, kind=kind))
            status = WAITING
        self.instant[aid] = [kind, status, ""]

    def _cancel(self, aid: str, v: AgvView, refs: tuple) -> str:
        p = self.progress
        if p is None or self.cancelled or not p.busy:
            self.refuse("noOrderToCancel", "there is no order to cancel", refs)
            return FAILED
        running = self.current.id if self.current is not None else None
        p.cancel(v.committed if v.station is None else None, running)
        self.cancelled, self.stop, self.queue = True, True, []
        return RUNNING

    def refuse(self, kind: str, description: str, refs: tuple = ()) -> None:
        """An error of level WARNING in the state: what was refused and why. At most
        :data:`KEPT_ERRORS` of a kind are kept (the latest), so that a client sending
        bad messages again and again cannot grow the state without bound."""
        if len(description) > DESCRIPTION:
            description = description[: DESCRIPTION - 3] + "..."
        same = [e for e in self.errors if e[0] == kind]
        if len(same) >= KEPT_ERRORS:
            self.errors.remove(same[0])
        self.errors.append((kind, "WARNING", description, refs))
        self.dirty = True

    # ------------------------------------------------------------ each step

    def step(self, v: AgvView, transports, now: float, chargers: frozenset = frozenset()) -> list:
        """The fleet's decisions for this AGV after reading where it is; ``chargers``: the
        charge stations in use (batteries on)."""
        self._traverse(v)
        out = []
        if self.stop:
            out.append(Stay(v.id))
            self.stop = False
            self.planned = self._sequence_of(v.committed)
        free = v.station is not None and not v.plan  # standing where its plan ends
        if free:
            out += self._run_actions(v, transports, chargers)
        if free and self.current is None and not self.queue:
            self._settle_instant()
        out += self._drive(v)
        self._watch_blocking(v, now)
        self._watch_battery(v)
        self._log_end(now)
        return out

    def _traverse(self, v: AgvView) -> None:
        """Base nodes reached: standing on one, or the front past it."""
        p = self.progress
        while p is not None and (step := p.next_node()) is not None:
            node = step.id
            if v.station != node and (v.station is not None or v.edge[0] != node):
                break
            actions = p.reached(node)
            self.last_node, self.last_seq = node, p.done
            self.queue += [a for a in actions if p.status(a.id) == WAITING]
            self.dirty = True

    def _sequence_of(self, station: str) -> int:
        """The sequenceId of ``station`` where the AGV will stop: the last node if it
        stands there, else the first base node ahead with that id."""
        p = self.progress
        if p is None or station == self.last_node:
            return self.last_seq
        return next((n.sequence for n in p.ahead() if n.id == station), self.last_seq)

    def _drive(self, v: AgvView) -> list:
        """The next stretch of the base for the fleet's plan: from the last node handed to
        it up to the next node with actions (or the base's end), once nothing holds the
        AGV and it is not already on its way to such a node."""
        p = self.progress
        if p is None or self.paused or self.cancelled or self.current or self.queue:
            return []
        base = p.order.base
        if not base or self.planned >= base[-1].sequence:
            return []  # all of the base handed over (most steps of a drive)
        ahead = p.ahead()
        if any(p.actions_at(n) for n in ahead if n.sequence <= self.planned):
            return []
        stretch = []
        for n in ahead:
            if n.sequence > self.planned:
                stretch.append(n)
                if p.actions_at(n):
                    break
        if not stretch:
            return []
        self.planned = stretch[-1].sequence
        return [Append(v.id, tuple(n.id for n in stretch))]

    def _run_actions(self, v: AgvView, transports, chargers) -> list:
        """Start the next action at this station, or carry the running one on."""
        if self.current is None and self.queue:
            self.current = self.queue.pop(0)
            self._set(self.current, RUNNING)
            failure = self._cannot(self.current, v, chargers)
            if failure:
                self._end_action(FAILED, failure)
                return []
            return self._begin(self.current, v)
        return self._carry_on(self.current, v, transports) if self.current else []

    def _begin(self, a: Action, v: AgvView) -> list:
        if a.kind == "pick":
            self.want_pick = v.station  # a packet there in the next step
            return []
        if a.kind == "drop":
            return [Drop(v.id)]
        if a.kind == "startCharging":
            return [Charge(v.id)]
        if v.task == CHARGE:  # stopCharging
            return [StopCharge(v.id)]
        self._end_action(FINISHED, "was not charging")
        return []

    def _carry_on(self, a: Action, v: AgvView, transports) -> list:
        """The running action: over, or its next decision."""
        if a.kind == "pick":
            if v.load is not None and v.task is None:
                self._end_action(FINISHED, v.load)
            elif self.want_pick is None and v.task is None and v.load is None:
                tid = next((t.id for t in transports.values() if t.pick == v.station
                            and t.state == "waiting"), None)  # fmt: skip
                if tid is not None:
                    return [PickUp(v.id, tid)]
        elif a.kind == "drop":
            if v.load is None and v.task is None:
                self._end_action(FINISHED)
        elif a.kind == "startCharging":  # it charges, or was full at once
            self._end_action(FINISHED, "charging" if v.task == CHARGE else "battery full")
        elif v.task != CHARGE:  # stopCharging
            self._end_action(FINISHED)
        return []

    def _cannot(self, a: Action, v: AgvView, chargers: frozenset) -> str:
        if not a.kind:
            return f"{a.type!r} is not supported"
        if a.kind == "pick" and v.load is not None:
            return f"already carries {v.load}"
        if a.kind == "drop" and v.load is None:
            return "carries no load to drop"
        if a.kind == "startCharging" and v.soc is None:
            return "batteries are off in this run (--set battery=1)"
        if a.kind == "startCharging" and v.station not in chargers:
            return f"{v.station} is no charge station in use"
        return ""

    def _set(self, a: Action, status: str, result: str = "") -> None:
        if a.id in self.instant:
            self.instant[a.id][1:] = [status, result]
        else:
            self.progress.set_action(a.id, status, result)
        self.dirty = True

    def _end_action(self, status: str, result: str = "") -> None:
        a, self.current = self.current, None
        self._set(a, status, result)
        if status == FAILED:
            refs: tuple = (("actionId", a.id), ("actionType", a.type), ("nodeId", self.last_node))
            if a.id not in self.instant and self.progress is not None:
                o = self.progress.order
                refs = (("topic", "order"), ("orderId", o.id),
                        ("orderUpdateId", str(o.update_id)), *refs)  # fmt: skip
            self.refuse("actionError", f"{a.type}: {result}", refs)

    def _settle_instant(self) -> None:
        """cancelOrder and startPause are over once the AGV stands with nothing running."""
        for entry in self.instant.values():
            if entry[0] == "cancelOrder" and entry[1] == RUNNING:
                entry[1] = FINISHED
                self.dirty = True

    def _watch_blocking(self, v: AgvView, now: float) -> None:
        blocked = v.waiting_for is not None and v.station is not None
        if not blocked:
            if self.blocked_since is not None:
                self.blocked_since = None
                self._drop_errors("blockedByAgv")
            return
        if self.blocked_since is None:
            self.blocked_since = now
        elif now - self.blocked_since >= BLOCKED_AFTER and not self._has("blockedByAgv"):
            ahead = self.progress.ahead() if self.progress else []
            node = ahead[0].id if ahead else v.station
            self.errors.append(("blockedByAgv", "WARNING", f"waits for {v.waiting_for}",
                                (("nodeId", node),)))  # fmt: skip
            self.dirty = True

    def _watch_battery(self, v: AgvView) -> None:
        """An empty battery strands the AGV for good (the fleet's rule): a FATAL error,
        so that the master control takes it out of service."""
        if v.soc is not None and v.soc <= 0 and not self._has("batteryEmpty"):
            why = "the battery is empty: the AGV stands where it is for good"
            self.errors.append(("batteryEmpty", "FATAL", why, (("nodeId", self.last_node),)))
            self.dirty = True

    def _has(self, kind: str) -> bool:
        return any(e[0] == kind for e in self.errors)

    def _drop_errors(self, kind: str) -> None:
        self.errors = [e for e in self.errors if e[0] != kind]
        self.dirty = True

    def _log(self, now: float, event: str, oid, uid, detail: str = "") -> None:
        self.log.append((now, self.vehicle.serial, event, oid, uid, detail))

    def _log_end(self, now: float) -> None:
        p = self.progress
        if p is None or p.busy or self._logged_end == p.order.id:
            return
        self._logged_end = p.order.id
        failed = self.cancelled or any(e[1] == FAILED for e in p.actions.values())
        self._log(now, "failed" if failed else "finished", p.order.id, p.order.update_id,
                  "cancelled" if self.cancelled else "")  # fmt: skip

    # ------------------------------------------------------------ state out

    def snapshot(self, v: AgvView) -> Snapshot:
        p = self.progress
        u, w = v.edge
        st = self.layout.stations
        theta = math.atan2(st[w].y - st[u].y, st[w].x - st[u].x)
        actions = (p.action_states() if p else ()) + tuple(
            (aid, kind, status, result) for aid, (kind, status, result) in self.instant.items()
        )
        return Snapshot(
            v.x, v.y, theta, v.speed > 0 or v.station is None, self.last_node, self.last_seq,
            p.order.id if p else "", p.order.update_id if p else 0,
            p.node_states() if p else (), p.edge_states() if p else (), actions, self.paused,
            v.speed, v.load is not None, v.soc if v.soc is not None else 100.0,
            v.state == CHARGING, tuple(self.errors),
        )  # fmt: skip


def _plain(value) -> str:
    """A field of a message for orders.csv: as sent if a plain value, else ""."""
    return str(value) if isinstance(value, (str, int, float, bool)) else ""
