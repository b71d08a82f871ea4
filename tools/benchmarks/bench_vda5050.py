"""What the VDA 5050 bridge costs, against a plain run of the same fleet, in the same process
run: ``python tools/benchmarks/bench_vda5050.py [--duration S] [--large]``.

For each case it prints simulated seconds per wall second of

* ``run``: :func:`agvsumo.sim.loop.run` with the greedy controller and no demand (the fleet
  stands: SUMO stepping and the fleet's sync, nothing else);
* ``bridge idle``: the bridge at ``--speed-factor 0`` (as fast as it goes) with the same
  fleet standing, every AGV connected to a broker, states every 30 s and visualization
  every second of wall time;
* ``bridge busy``: the same with a master control (this tool) that gives every AGV an
  order to a random station when it has none, so states go out at every node;

their ratios to ``run``, the messages the bridge sent per simulated second, the threads of
the bridge's process and its peak resident memory. The broker is mosquitto where it is
installed, else amqtt. Cases: the warehouse with 14 AGVs; a grid of 2,060 stations with
200 AGVs (``--large``: and with 600).
"""

from __future__ import annotations

import argparse
import itertools
import json
import resource
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from local_broker import Broker  # noqa: E402

from agvsumo.layout import read_layout, write_layout  # noqa: E402
from agvsumo.layout.distances import Distances  # noqa: E402
from agvsumo.layout.generate import grid_layout  # noqa: E402
from agvsumo.sim.loop import RunConfig, run  # noqa: E402
from agvsumo.sumo.convert import convert_layout  # noqa: E402
from agvsumo.sumo.scenario import load_scenario  # noqa: E402


def plain(cfg: Path, agvs: int, duration: float) -> float:
    t = time.perf_counter()
    run(RunConfig(cfg, "greedy", agvs, duration, settings=(("creation_rate", "0"),)))
    return time.perf_counter() - t


class Orders:
    """A master control giving each AGV a route to a random station whenever its state
    shows no nodes left (on its own MQTT client)."""

    def __init__(self, port: int, cfg: Path, agvs: int, seed: int = 0):
        import paho.mqtt.client as mqtt

        self.layout = load_scenario(cfg).layout
        self.d = Distances(self.layout)
        self.rng = np.random.default_rng(seed)
        self.names = sorted(self.layout.stations)
        self.counts = [0] * agvs
        self.lock = threading.Lock()
        self.client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id="bench-master")
        self.client.on_connect = lambda c, *a: c.subscribe("uagv/v2/agvsumo/+/state", 0)
        self.client.on_message = self._state
        self.client.connect("127.0.0.1", port)
        self.client.loop_start()

    def _state(self, client, userdata, m) -> None:
        s = json.loads(m.payload)
        if s["nodeStates"] or s["driving"]:
            return
        serial = s["serialNumber"]
        with self.lock:
            i = int(serial.removeprefix("agv"))
            self.counts[i] += 1
            target = self.names[int(self.rng.integers(len(self.names)))]
            path = self.d.path(s["lastNodeId"], target)
        nodes = [{"nodeId": n, "sequenceId": s["lastNodeSequenceId"] + 2 * k, "released": True,
                  "actions": []} for k, n in enumerate(path)]  # fmt: skip
        edges = [{"edgeId": f"{a}-{b}", "sequenceId": s["lastNodeSequenceId"] + 2 * k + 1,
                  "released": True, "startNodeId": a, "endNodeId": b, "actions": []}
                 for k, (a, b) in enumerate(itertools.pairwise(path))]  # fmt: skip
        order = {"headerId": 0, "timestamp": "2026-01-01T00:00:00.000Z", "version": "2.1.0",
                 "manufacturer": "agvsumo", "serialNumber": serial,
                 "orderId": f"{serial}-{self.counts[i]}", "orderUpdateId": 0,
                 "nodes": nodes, "edges": edges}  # fmt: skip
        client.publish(f"uagv/v2/agvsumo/{serial}/order", json.dumps(order), 0)

    def close(self) -> None:
        self.client.disconnect()
        self.client.loop_stop()


def bridged(cfg: Path, agvs: int, duration: float, broker: Broker, busy: bool) -> dict:
    """The bridge in its own process (its threads and memory are its own)."""
    orders = Orders(broker.port, cfg, agvs) if busy else None
    code = (
        "import json, resource, sys, threading, time\n"
        "from pathlib import Path\n"
        "from agvsumo.vda5050.bridge import BridgeConfig, serve\n"
        "peak = [0]\n"
        "def ready(n): peak[0] = threading.active_count()\n"
        "t = time.perf_counter()\n"
        f"r = serve(BridgeConfig(Path({str(cfg)!r}), {broker.url!r}, agvs={agvs},"
        f" speed_factor=0, duration={duration}), ready)\n"
        "wall = time.perf_counter() - t\n"
        "print(json.dumps({'wall': wall, 'threads': peak[0], 'orders':"
        " r.measures['orders_received'], 'sent': r.measures['vda_messages_sent'],"
        " 'mb': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)  # fmt: skip
    if orders is not None:
        orders.close()
    return json.loads(out.stdout.strip().splitlines()[-1])


def case(name: str, cfg: Path, agvs: int, duration: float, broker: Broker) -> None:
    base = plain(cfg, agvs, duration)
    print(f"{name}: {agvs} AGVs, {duration:g} simulated s")
    print(f"  run          {duration / base:8.0f} sim s / wall s")
    for busy in (False, True):
        r = bridged(cfg, agvs, duration, broker, busy)
        label = "bridge busy " if busy else "bridge idle "
        print(f"  {label} {duration / r['wall']:8.0f} sim s / wall s   x{r['wall'] / base:5.2f} "
              f"run's wall   {r['threads']:4d} threads   {r['mb']:6.0f} MB peak   "
              f"{r['orders']:6.0f} orders   {r['sent'] / duration:6.1f} msgs / sim s")  # fmt: skip


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--large", action="store_true")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        broker = Broker(Path(tmp))
        broker.start()
        try:
            case("warehouse", ROOT / "scenarios" / "warehouse.sumocfg", 14, args.duration,
                 broker)  # fmt: skip
            src = Path(tmp) / "grid.xml"
            write_layout(grid_layout(), src)
            _, grid = convert_layout(read_layout(src), Path(tmp) / "grid", agvs=200)
            for n in (200, 600) if args.large else (200,):
                case("grid", grid, n, args.duration, broker)
        finally:
            broker.stop()
    print(f"(this process: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB)")


if __name__ == "__main__":
    main()
