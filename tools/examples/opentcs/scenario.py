"""The scenario: the transport orders, the withdrawal while a vehicle drives, the pause,
and how every order ends, in openTCS and in the bridge's orders.csv."""

from __future__ import annotations

import csv
import json
import time
from pathlib import Path

from .harness import Harness
from .kernel import serial
from .monitor import actions_of, reference_values

PAUSE_HOLD = 3.0  # wall s a paused AGV must stand

#: the transport orders: name -> (vehicle index, [(location, operation), ...]); the plant's
#: racks C2 and C4 take "Load cargo", C3 and C5 "Unload cargo", A2 and A4 "Load cargo", A3
#: and A5 "Unload cargo". Vehicle-0k starts on PKk (agv(k-1)), on the top row of the loop.
ORDERS = {
    "check-withdraw": (0, [("Rack C2", "Load cargo"), ("Rack C3", "Unload cargo")]),
    "check-pause": (1, [("Rack C4", "Load cargo"), ("Rack C5", "Unload cargo")]),
    "check-plain": (2, [("Rack A2", "Load cargo"), ("Rack A3", "Unload cargo")]),
    "check-reuse": (0, [("Rack C2", "Load cargo"), ("Rack C3", "Unload cargo")]),
}
WITHDRAWN, PAUSED, REUSE = "check-withdraw", "check-pause", "check-reuse"


class Check(Harness):
    """The scenario on a started :class:`Harness`: :meth:`run` is all of it."""

    def run(self, kernel: Path) -> None:
        self.start(kernel)
        # 1. the withdrawal, with no other vehicle moving: openTCS frees the withdrawn
        # vehicle's route at once, but the AGV drives on to the station it is committed
        # to; had another vehicle been given that station meanwhile, the kernel would
        # refuse the position ("may not be allocated now") and both would stand for good
        self.post(WITHDRAWN)
        self.withdraw()
        # 2. the rest at once; the pause while they drive
        for n in (PAUSED, "check-plain", REUSE):
            self.post(n)
        self.pause()
        got = self.ends()
        self.bridge_stops_cleanly()
        self.orders_csv(got)
        self.no_collisions()

    # ------------------------------------------------------------ orders

    def post(self, name: str) -> None:
        k, dests = ORDERS[name]
        body = {
            "intendedVehicle": self.vehicles[k],
            "destinations": [{"locationName": loc, "operation": op} for loc, op in dests],
        }
        self.api.call("POST", f"/transportOrders/{name}", body)
        # (else the order waits, RAW, for the dispatcher's next periodic run: up to 10 s)
        self.api.call("POST", "/dispatcher/trigger")
        steps = " -> ".join(f"{op} at {loc}" for loc, op in dests)
        self.say(f"{name}: posted for {self.vehicles[k]} ({steps})")

    def driving_on(self, name: str):
        """The AGV's state once it drives ``name`` away from the node it started it on."""
        who = serial(ORDERS[name][0])
        states = [s for s in self.mon.of(who, "state") if s["orderId"].startswith(f"{name}-")]
        if len(states) < 2:
            return None
        last = states[-1]
        return last if last["driving"] and last["lastNodeId"] != states[0]["lastNodeId"] else None

    # ------------------------------------------------------------ the withdrawal

    def withdraw(self) -> None:
        """Withdraws :data:`WITHDRAWN` at once while its vehicle drives; checks the
        cancelOrder on both sides, and that openTCS then has the vehicle where it stands."""
        name, who = WITHDRAWN, serial(ORDERS[WITHDRAWN][0])
        s = self.wait(f"{name}: its vehicle driving", lambda: self.driving_on(name), 120)
        t = time.monotonic()
        self.api.call("POST", f"/transportOrders/{name}/withdrawal?immediate=true")
        self.say(f"{name}: withdrawn (immediate) with {who} driving past {s['lastNodeId']}")
        aid = self.cancel_order_sent(name, who, t)
        end = self.withdrawn_order_failed(name)
        self.cancel_order_run_once(name, who, aid, t, end)
        self.vehicle_where_agv_stands(name, who)

    def cancel_order_sent(self, name: str, who: str, since: float) -> str:
        """The actionId of the cancelOrder openTCS's driver sent ``who`` after ``since``;
        with ``resend``, the check sends it once more, unchanged."""

        def cancel():
            for m in self.mon.of(who, "instantActions", since):
                for a in m.get("actions", []):
                    if a["actionType"] == "cancelOrder":
                        return a["actionId"], m
            return None

        aid, msg = self.wait(f"{name}: openTCS's cancelOrder", cancel, 30, every=0.005)
        if self.o.resend:  # what the driver does when a state comes that does not show it
            self.mon.publish(who, "instantActions", msg)
        return aid

    def withdrawn_order_failed(self, name: str) -> str:
        """The withdrawn order's final state in openTCS, which must be FAILED."""

        def ended():
            o = self.api.order(name)
            return o["state"] in ("FAILED", "FINISHED") and o

        end = self.wait(f"{name}: FAILED in openTCS", ended, 60, every=0.3)
        if end["state"] != "FAILED":
            self.fail(f"{name}: withdrawn, yet {end['state']} in openTCS")
        return end["state"]

    def cancel_order_run_once(self, name: str, who: str, aid: str, since: float, end: str):
        """The bridge must report the cancelOrder ``aid`` RUNNING, then FINISHED, never
        FAILED, however often it came: a resent actionId is not run again."""

        def settled():
            st = self.mon.state(who)
            return st and actions_of(st).get(aid) in ("FINISHED", "FAILED") and st

        st = self.wait(f"{name}: the bridge's cancelOrder {aid} ended", settled, 60)
        time.sleep(max(1.0, 20 / self.o.speed))  # (resends after the end are seen too)
        sent, statuses, refused = self.cancel_order_seen(who, aid, since)
        again = " (and once more by this check)" if self.o.resend else ""
        self.say(f"{name}: cancelOrder {aid} sent {sent} time(s) by openTCS{again}; the bridge "
                 f"reported it {' -> '.join(statuses)} ({who} at {st['lastNodeId']} then); "
                 f"openTCS: {end}")  # fmt: skip
        if "FAILED" in statuses or refused:
            self.fail(f"{name}: the bridge reported openTCS's cancelOrder {aid} FAILED"
                      + (f" ({refused[0].get('errorType')}: {refused[0].get('errorDescription')})"
                         if refused else "")
                      + f", sent {sent + self.o.resend} time(s) with the same actionId: a resent "
                      "instant action must not be run again")  # fmt: skip
        elif statuses[-1] != "FINISHED":
            self.fail(f"{name}: the bridge's cancelOrder {aid} ended {statuses[-1]}")

    def cancel_order_seen(self, who: str, aid: str, since: float):
        """Since ``since``: how often openTCS sent the cancelOrder ``aid`` (the check's
        resend not counted), the bridge's successive statuses of it, and the bridge's
        noOrderToCancel errors naming it."""
        sent = sum(a["actionId"] == aid for m in self.mon.of(who, "instantActions", since)
                   for a in m.get("actions", [])) - self.o.resend  # fmt: skip
        states = self.mon.of(who, "state", since)
        statuses: list[str] = []
        for state in states:
            status = actions_of(state).get(aid)
            if status and (not statuses or statuses[-1] != status):
                statuses.append(status)
        refused = [e for state in states for e in state.get("errors", [])
                   if e.get("errorType") == "noOrderToCancel"
                   and aid in reference_values(e)]  # fmt: skip
        return sent, statuses, refused

    def vehicle_where_agv_stands(self, name: str, who: str) -> None:
        """openTCS must have the withdrawn order's vehicle where its AGV stopped."""
        vehicle = self.vehicles[ORDERS[name][0]]

        def agree():
            at = self.api.vehicles()[vehicle]["currentPosition"]
            st = self.mon.state(who)
            return at == st["lastNodeId"] and not st["driving"] and at

        at = self.wait(f"{name}: openTCS's {vehicle} where {who} stands", agree, 30, every=0.3)
        self.say(f"{name}: openTCS has {vehicle} at {at}, where {who} stands")

    # ------------------------------------------------------------ the pause

    def pause(self) -> None:
        """Pauses :data:`PAUSED`'s vehicle while it drives: it stops at a station and
        stands while paused; unpaused, it drives on."""
        name = PAUSED
        k = ORDERS[name][0]
        who, vehicle = serial(k), self.vehicles[k]
        s = self.wait(f"{name}: its vehicle driving", lambda: self.driving_on(name), 120)
        t = time.monotonic()
        self.api.call("PUT", f"/vehicles/{vehicle}/paused?newValue=true")
        self.say(f"{name}: {vehicle} paused with {who} driving past {s['lastNodeId']}")
        self.stands_while_paused(name, who, vehicle, t)
        self.drives_on_unpaused(name, who, vehicle)

    def stands_while_paused(self, name: str, who: str, vehicle: str, since: float) -> None:
        """Paused at ``since``, ``who`` must stop and stand :data:`PAUSE_HOLD` s at one
        node, with openTCS's vehicle paused and its order still BEING_PROCESSED."""

        def stopped():
            st = self.mon.state(who)
            return st and st["paused"] and not st["driving"] and st

        st = self.wait(f"{name}: {who} paused and standing", stopped, 30)
        node, standing = st["lastNodeId"], time.monotonic()
        self.say(f"{name}: {who} stands at {node} {standing - since:.1f} s after the pause")
        time.sleep(PAUSE_HOLD)
        held = self.mon.of(who, "state", standing)
        moved = [x for x in held if x["driving"] or x["lastNodeId"] != node or not x["paused"]]
        v, order = self.api.vehicles()[vehicle], self.api.order(name)
        if moved:
            self.fail(f"{name}: {who} moved while paused (at {moved[0]['lastNodeId']}, driving "
                      f"{moved[0]['driving']}, paused {moved[0]['paused']})")  # fmt: skip
        if not v["paused"] or order["state"] != "BEING_PROCESSED":
            self.fail(f"{name}: while paused, openTCS has the vehicle paused={v['paused']}, "
                      f"the order {order['state']}")  # fmt: skip

    def drives_on_unpaused(self, name: str, who: str, vehicle: str) -> None:
        t = time.monotonic()
        self.api.call("PUT", f"/vehicles/{vehicle}/paused?newValue=false")

        def on():
            states = self.mon.of(who, "state", t)
            return any(not x["paused"] for x in states) and any(x["driving"] for x in states)

        self.wait(f"{name}: {who} driving again after the pause", on, 30)
        self.say(f"{name}: unpaused after {PAUSE_HOLD:g} s standing; {who} drives on")

    # ------------------------------------------------------------ how it ends

    def ends(self) -> dict[str, dict]:
        """Waits for every order to reach a final state; checks each, and that no vehicle
        is in state ERROR."""
        final = ("FINISHED", "FAILED", "UNROUTABLE")

        def done():
            got = {n: self.api.order(n) for n in ORDERS}
            return all(o["state"] in final for o in got.values()) and got

        got = self.wait("every order ended", done, self.o.timeout, every=1.0)
        for n, o in got.items():
            self.order_ended_as_expected(n, o)
        vs = self.api.vehicles()
        for n in self.vehicles:
            if vs[n]["state"] == "ERROR":
                self.fail(f"{n}: in state ERROR at the end")
        return got

    def order_ended_as_expected(self, n: str, o: dict) -> None:
        """The withdrawn order FAILED after WITHDRAWN, every other FINISHED; each on its
        own vehicle."""
        want = "FAILED" if n == WITHDRAWN else "FINISHED"
        vehicle = self.vehicles[ORDERS[n][0]]
        history = self.events.of(n)
        self.say(f"{n}: {o['state']} (processed by {o.get('processingVehicle')}; "
                 f"{' -> '.join(history)})")  # fmt: skip
        if o["state"] != want:
            self.fail(f"{n}: {o['state']} in openTCS, {want} expected")
        elif n == WITHDRAWN and "WITHDRAWN" not in history:
            self.fail(f"{n}: FAILED in openTCS, but never WITHDRAWN ({' -> '.join(history)})")
        if o.get("processingVehicle") != vehicle:
            self.fail(f"{n}: processed by {o.get('processingVehicle')}, not {vehicle}")

    def bridge_stops_cleanly(self) -> None:
        rc = self.procs.stop("bridge")
        out = (self.work / "bridge.log").read_text().strip().splitlines()
        self.say(f"bridge stopped (exit {rc}): {out[-2] if len(out) > 1 else out}")
        if rc != 0:
            self.fail(f"the bridge exited {rc}")

    def no_collisions(self) -> None:
        summary = self.work / "bridge-out" / "summary.json"
        if summary.is_file():
            m = json.loads(summary.read_text())["measures"]
            if m.get("collisions", 0):
                self.fail(f"the bridge counted {m['collisions']:g} collisions")

    # ------------------------------------------------------------ orders.csv

    def orders_csv(self, got: dict[str, dict]) -> None:
        """The bridge's orders.csv against openTCS's view of each order."""
        path = self.work / "bridge-out" / "orders.csv"
        if not path.is_file():
            self.fail(f"the bridge wrote no {path}")
            return
        with path.open(newline="") as f:
            rows = list(csv.DictReader(f))
        for n in got:
            vda, ends, summary = self.bridge_orders(n, rows)
            if n == WITHDRAWN:
                self.withdrawn_in_csv(n, vda, ends)
            else:
                self.finished_in_csv(n, vda, ends, summary)

    def bridge_orders(self, n: str, rows: list[dict]):
        """The VDA 5050 orders of transport order ``n`` in orders.csv (``n-0``, ``n-1``,
        ...), how each ended (event, detail), and a summary of it; each must be on the
        vehicle openTCS gave ``n``."""
        who = serial(ORDERS[n][0])
        mine = [r for r in rows if r["order"].rsplit("-", 1)[0] == n]
        vda = sorted({r["order"] for r in mine}, key=lambda x: int(x.rsplit("-", 1)[1]))
        ends = {}
        for r in mine:
            if r["agv"] != who:
                self.fail(f"orders.csv: {r['order']} on {r['agv']}, openTCS had {who}")
            if r["event"] in ("finished", "failed"):
                ends[r["order"]] = (r["event"], r["detail"])
        summary = ", ".join(f"{x} {_end(ends.get(x))}" for x in vda)
        self.say(f"orders.csv: {n}: {summary or 'nothing'}")
        return vda, ends, summary

    def withdrawn_in_csv(self, n: str, vda: list[str], ends: dict) -> None:
        """The withdrawn order's last VDA 5050 order failed (cancelled), those before it
        finished."""
        if not vda or ends.get(vda[-1]) != ("failed", "cancelled"):
            self.fail(f"orders.csv: {n}'s last VDA 5050 order {vda[-1] if vda else '-'} "
                      f"ends {ends.get(vda[-1]) if vda else None}, not failed "
                      "(cancelled)")  # fmt: skip
        if any(ends.get(x, ("",))[0] != "finished" for x in vda[:-1]):
            self.fail(f"orders.csv: {n}: a drive order before the withdrawn one "
                      "did not finish")  # fmt: skip

    def finished_in_csv(self, n: str, vda: list[str], ends: dict, summary: str) -> None:
        """One VDA 5050 order per drive order of ``n``, each finished."""
        want = [f"{n}-{i}" for i in range(len(ORDERS[n][1]))]
        if vda != want or any(ends.get(x, ("",))[0] != "finished" for x in want):
            self.fail(f"orders.csv: {n}: {summary or 'nothing'}; {', '.join(want)} "
                      "finished expected")  # fmt: skip


def _end(end: tuple[str, str] | None) -> str:
    return "open" if end is None else f"{end[0]} ({end[1]})" if end[1] else end[0]
