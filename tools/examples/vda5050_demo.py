"""A tiny master control for trying the VDA 5050 bridge without a fleet manager: it sends one
AGV an order along the shortest route to a pick station (pick there) and on to a drop
station (drop there), and prints the AGV's states until both actions are over.

    python -m agvsumo vda5050 scenarios/plant.sumocfg &
    python tools/examples/vda5050_demo.py scenarios/plant.sumocfg --agv agv0 --pick RA2 --drop RA1

Exit status 0 when both actions FINISHED, 1 when the order was rejected, an action FAILED
or nothing came within --timeout seconds.
"""

from __future__ import annotations

import argparse
import json
import queue
import sys
from datetime import UTC, datetime
from pathlib import Path

import paho.mqtt.client as mqtt

from agvsumo.errors import AgvsumoError
from agvsumo.layout.distances import Distances
from agvsumo.sumo.netedit import runnable
from agvsumo.sumo.scenario import load_scenario
from agvsumo.vda5050.agent import REJECTIONS
from agvsumo.vda5050.messages import timestamp
from agvsumo.vda5050.mqtt import broker_address


def order_message(path: list[str], serial: str, args) -> dict:
    """Nodes along ``path`` (sequenceIds 0, 2, ...), the edges between, all released; a
    pick on the pick station's node, a drop on the drop station's (their last visits)."""
    nodes, edges = [], []
    last_pick = max(k for k, s in enumerate(path) if s == args.pick)
    for k, station in enumerate(path):
        actions = []
        if k == last_pick:
            actions.append({"actionId": "pick-1", "actionType": "pick", "blockingType": "HARD"})
        if k == len(path) - 1:
            actions.append({"actionId": "drop-1", "actionType": "drop", "blockingType": "HARD"})
        nodes.append({"nodeId": station, "sequenceId": 2 * k, "released": True,
                      "actions": actions})  # fmt: skip
        if k:
            edges.append({"edgeId": f"{path[k - 1]} --- {station}", "sequenceId": 2 * k - 1,
                          "released": True, "startNodeId": path[k - 1], "endNodeId": station,
                          "actions": []})  # fmt: skip
    return {"headerId": 0, "timestamp": timestamp(datetime.now(UTC)), "version": args.version,
            "manufacturer": args.manufacturer, "serialNumber": serial,
            "orderId": f"demo-{args.pick}-{args.drop}", "orderUpdateId": 0,
            "nodes": nodes, "edges": edges}  # fmt: skip


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="the scenario the bridge runs (for the routes)")
    p.add_argument("--broker", default="mqtt://127.0.0.1:1883")
    p.add_argument("--agv", default="agv0", help="serial number (default agv0)")
    p.add_argument("--pick", required=True, help="station to pick at")
    p.add_argument("--drop", required=True, help="station to drop at")
    p.add_argument("--manufacturer", default="agvsumo")
    p.add_argument("--interface", default="uagv")
    p.add_argument("--version", default="2.1.0")
    p.add_argument("--timeout", type=float, default=600.0, help="wall seconds (default 600)")
    args = p.parse_args(argv)
    try:
        return demo(args)
    except AgvsumoError as exc:
        print(f"vda5050_demo: error: {exc}", file=sys.stderr)
        return 1


def demo(args) -> int:
    layout = load_scenario(runnable(Path(args.scenario))).layout
    for name in (args.pick, args.drop):
        if name not in layout.stations:
            raise AgvsumoError(f"{name!r} is no station of {args.scenario}")
    host, port = broker_address(args.broker)
    prefix = f"{args.interface}/v2/{args.manufacturer}/{args.agv}"
    states: queue.Queue = queue.Queue()
    client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id=f"demo-{args.agv}")
    ask = {"headerId": 0, "timestamp": timestamp(datetime.now(UTC)), "version": args.version,
           "manufacturer": args.manufacturer, "serialNumber": args.agv,
           "actions": [{"actionId": "demo-state", "actionType": "stateRequest",
                        "blockingType": "NONE"}]}  # fmt: skip

    def connected(c, *_):  # subscribed first: the broker keeps one client's order
        c.subscribe(f"{prefix}/state", 0)
        c.publish(f"{prefix}/instantActions", json.dumps(ask), 0)

    client.on_connect = connected
    client.on_message = lambda c, u, m: states.put(json.loads(m.payload))
    try:
        client.connect(host, port)
    except OSError as exc:
        raise AgvsumoError(f"--broker {args.broker}: cannot connect ({exc})") from None
    client.loop_start()
    try:
        return follow(client, states, layout, prefix, args)
    finally:
        client.disconnect()
        client.loop_stop()


def follow(client, states: queue.Queue, layout, prefix: str, args) -> int:
    sent, shown = None, None
    while True:
        try:
            s = states.get(timeout=args.timeout)
        except queue.Empty:
            print(f"nothing from {prefix} for {args.timeout:g} s", file=sys.stderr)
            return 1
        if "lastNodeId" not in s:
            continue  # not a state: amqtt passed the AGV's retained connection message on
        if sent is None:  # the first state: where the AGV is
            d = Distances(layout)
            path = d.path(s["lastNodeId"], args.pick) + d.path(args.pick, args.drop)[1:]
            sent = order_message(path, args.agv, args)
            client.publish(f"{prefix}/order", json.dumps(sent), 0)
            print(f"order {sent['orderId']}: {' '.join(path)}")
            continue
        acts = {a["actionId"]: a["actionStatus"] for a in s["actionStates"]}
        line = (s["lastNodeId"], acts.get("pick-1"), acts.get("drop-1"), s["driving"])
        if line != shown:
            print(f"at {line[0]:>8}  pick {line[1]}  drop {line[2]}  driving {line[3]}")
            shown = line
        if any(e["errorType"] in REJECTIONS for e in s["errors"]):
            print(f"rejected: {s['errors']}", file=sys.stderr)
            return 1
        if "FAILED" in (line[1], line[2]):
            return 1
        if line[1] == line[2] == "FINISHED":
            return 0


if __name__ == "__main__":
    sys.exit(main())
