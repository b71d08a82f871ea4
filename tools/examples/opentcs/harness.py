"""What every step of the check stands on: its options and result, the report it prints
(:meth:`Harness.say`, :meth:`Harness.fail`), its waits, and the start of mosquitto, the
bridge and the kernel until every vehicle is placed and to be utilized."""

from __future__ import annotations

import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import ROOT, CheckFailed
from .build import mosquitto_path
from .kernel import kernel_base, serial, start_kernel
from .monitor import Monitor
from .processes import Processes, free_port, listening
from .webapi import Api, OrderEvents, answers

SCENARIO = ROOT / "scenarios" / "plant.sumocfg"
#: simulated s per wall s (40 is no faster: openTCS sends a route step at a time)
SPEED_FACTOR = 20.0
AGVS = 3  # the fewest the scenario needs: one withdrawn, one paused, one plain
TIMEOUT = 240.0  # wall s for one order to end


@dataclass
class Options:
    agvs: int = AGVS
    speed: float = SPEED_FACTOR
    timeout: float = TIMEOUT
    opentcs: Path | None = None  # the folder with build.sh (default: opentcs_dir())
    resend: bool = True  # the withdrawal's cancelOrder sent once more, unchanged, by the check


@dataclass
class Result:
    ok: bool
    lines: list[str] = field(default_factory=list)
    failures: list[str] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def text(self) -> str:
        return "\n".join(self.lines)


def bridge_command(broker_port: int, agvs: int, speed: float, out: Path) -> list[str]:
    return [sys.executable, "-m", "agvsumo", "vda5050", str(SCENARIO.relative_to(ROOT)),
            "--broker", f"mqtt://127.0.0.1:{broker_port}", "--vda-version", "2.0.0",
            "--agvs", str(agvs), "--speed-factor", f"{speed:g}", "--out", str(out)]  # fmt: skip


class Harness:
    """The processes, the clients that watch them (web API, status events, MQTT monitor)
    and the report; :meth:`start` brings them all up."""

    def __init__(self, options: Options, work: Path, log=print):
        self.o, self.work, self.t0 = options, work, time.monotonic()
        self.lines: list[str] = []
        self.failures: list[str] = []
        self.procs = Processes()
        self.api: Api | None = None
        self.mon: Monitor | None = None
        self.events: OrderEvents | None = None
        self.vehicles: list[str] = []
        self._print = log
        self.lock = threading.Lock()

    def say(self, text: str) -> None:
        line = f"[{time.monotonic() - self.t0:6.1f} s] {text}"
        with self.lock:
            self.lines.append(line)
        self._print(line)

    def fail(self, text: str) -> None:
        with self.lock:
            self.failures.append(text)
        self.say(f"FAIL: {text}")

    def wait(self, what: str, cond, timeout: float, every: float = 0.1):
        """``cond()``'s first true value; :class:`CheckFailed` after ``timeout`` wall
        seconds, or at once when a process ended."""
        deadline = time.monotonic() + timeout
        while True:
            found = cond()
            if found:
                return found
            self.procs.check()
            if time.monotonic() > deadline:
                raise CheckFailed(f"{what}: not within {timeout:g} s")
            time.sleep(every)

    def close(self) -> None:
        """Stops the clients, then every process (:meth:`Processes.stop_all`)."""
        if self.mon is not None:
            self.mon.close()
        if self.events is not None:
            self.events.close()
        self.procs.stop_all()

    # ------------------------------------------------------------ start

    def start(self, kernel: Path) -> None:
        broker, web = free_port(), free_port()
        self.start_broker(broker)
        self.start_bridge(broker)
        self.start_kernel(kernel, broker, web)
        self.place_vehicles()

    def start_broker(self, broker: int) -> None:
        conf = self.work / "mosquitto.conf"
        conf.write_text(f"listener {broker} 127.0.0.1\nallow_anonymous true\n")
        self.procs.start("mosquitto", [mosquitto_path(), "-c", str(conf)],
                         self.work / "mosquitto.log")  # fmt: skip
        self.wait("mosquitto listening", lambda: listening(broker), 20)
        self.mon = Monitor(broker)

    def start_bridge(self, broker: int) -> None:
        work = self.work
        cmd = bridge_command(broker, self.o.agvs, self.o.speed, work / "bridge-out")
        self.say("bridge: " + " ".join(cmd[1:]))
        self.procs.start("bridge", cmd, work / "bridge.log", cwd=ROOT)
        self.wait("the bridge's AGVs online",
                  lambda: "AGVs online" in (work / "bridge.log").read_text(), 120)  # fmt: skip

    def start_kernel(self, kernel: Path, broker: int, web: int) -> None:
        base = self.work / "kernel"
        self.vehicles = kernel_base(kernel, base, self.o.agvs, broker, web)
        start_kernel(self.procs, kernel, base)
        self.api = Api(web)
        self.say(f"mosquitto on 127.0.0.1:{broker}; kernel's web API on 127.0.0.1:{web}")
        self.wait("the kernel's web API", lambda: answers(self.api), 120, every=0.5)
        self.events = OrderEvents(self.api)
        self.say("kernel up")

    def place_vehicles(self) -> None:
        """Waits until the driver has placed every vehicle at its AGV's lastNodeId, then
        makes each one to be utilized."""
        last_ask = [0.0]

        def placed():
            # openTCS's driver asks for no state at start: ask each AGV for one meanwhile
            if time.monotonic() - last_ask[0] > 2:
                for k in range(self.o.agvs):
                    self.mon.state_request(serial(k))
                last_ask[0] = time.monotonic()
            vs = self.api.vehicles()
            return all(vs.get(n, {}).get("currentPosition") for n in self.vehicles) and vs

        vs = self.wait("every vehicle placed by the driver", placed, 120, every=0.5)
        self.say("vehicles placed: " + ", ".join(f"{n} ({serial(k)}) at {vs[n]['currentPosition']}"
                                                for k, n in enumerate(self.vehicles)))  # fmt: skip
        for n in self.vehicles:
            self.api.call("PUT", f"/vehicles/{n}/integrationLevel?newValue=TO_BE_UTILIZED")
