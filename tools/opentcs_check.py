"""A live openTCS kernel drives the VDA 5050 bridge (issue 33): ``python tools/opentcs_check.py``.

It builds openTCS 7.5.0 with its VDA 5050 driver (``build.sh`` of the openTCS folder:
``$AGVSUMO_OPENTCS``, else ``../shared/opentcs`` beside the project; the build caches in
``~/.cache/agvsumo-opentcs``), then starts, on 127.0.0.1 and free ports,

* mosquitto,
* the bridge, ``python -m agvsumo vda5050 scenarios/plant.sumocfg --vda-version 2.0.0
  --agvs N --speed-factor K --out DIR``,
* the kernel, with the plant model ``networks/plant.opentcs.xml`` (its first N vehicles, each
  given the driver's four ``vda5050:*`` properties) and a kernel configuration of its own
  (drivers enabled at start, the broker, the web API on a free port, RMI and the loopback
  driver off, ``defaultdispatcher.parkIdleVehicles = true``),

and drives the plant through openTCS's web API (``/v1``):

1. four transport orders, each "Load cargo" at one rack and "Unload cargo" at another, each
   for one vehicle: ``check-withdraw`` (Vehicle-01) first, alone; once it is withdrawn,
   ``check-pause`` (Vehicle-02), ``check-plain`` (Vehicle-03) and ``check-reuse``
   (Vehicle-01 again) at once;
2. ``check-withdraw`` is withdrawn at once (``immediate=true``) while its vehicle drives:
   openTCS's driver sends ``cancelOrder``, and resends it unchanged (the same actionId)
   whenever a state comes that does not show it yet; the check sends it once more itself,
   unchanged, so that the bridge gets a resend in every run (``--no-resend``: not). The
   order must go WITHDRAWN, then FAILED; the bridge must report that cancelOrder RUNNING,
   then FINISHED, never FAILED (a resent actionId is not run again) and openTCS must then
   have the vehicle where the AGV stopped; Vehicle-01 must then do ``check-reuse`` to its
   end. (Alone, because openTCS frees the withdrawn vehicle's route at once while the AGV
   drives on to the station it is committed to: a vehicle given that station meanwhile
   would make the kernel refuse the AGV's position, and both would stand for good.)
3. Vehicle-02 is paused while it drives ``check-pause`` (``startPause``): it must stop at a
   station and stand there while paused, openTCS's order still BEING_PROCESSED; unpaused
   (``stopPause``) it drives on;
4. every order other than the withdrawn one must end FINISHED, and the bridge's
   ``orders.csv`` must agree: each of the orders' VDA 5050 orders (openTCS's orderId is the
   transport order's name and the drive order's index, ``check-plain-0``) ends
   ``finished`` on the vehicle that openTCS names, the withdrawn one ``failed``
   (``cancelled``). The bridge must stop cleanly, with no collision counted.

It prints what it did and a verdict; exit status 0 when every check passed, 1 when one
failed, 2 when it cannot run here (no java, mvn or mosquitto, no openTCS folder, or the build
failed for lack of network). Every process it started is stopped however it ends (the
kernel's whole process group). On a failure the work folder (the kernel's log, the bridge's
output and ``--out``) is kept and named.

    python tools/opentcs_check.py [--agvs 3] [--speed-factor 20] [--keep]

About 35 s when built (the kernel's start-up 5-15 s of it); the first build about 2 minutes.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "networks" / "plant.opentcs.xml"
SCENARIO = ROOT / "scenarios" / "plant.sumocfg"
MANUFACTURER, INTERFACE = "agvsumo", "uagv"
#: simulated s per wall s (40 is no faster: openTCS sends a route step at a time)
SPEED_FACTOR = 20.0
AGVS = 3  # the fewest the scenario needs: one withdrawn, one paused, one plain
PAUSE_HOLD = 3.0  # wall s a paused AGV must stand
TIMEOUT = 240.0  # wall s for one order to end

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

#: lines of a failed build that say it could not reach Maven's registry
NO_NETWORK = re.compile(
    r"Could not transfer|Could not resolve|could not be resolved|No plugin found for prefix|"
    r"UnknownHost|Unknown host|"
    r"Network is unreachable|Temporary failure in name resolution|No route to host|"
    r"Connection (refused|timed out)|Failed to read artifact descriptor|Name or service not known",
    re.I,
)


class Unavailable(Exception):
    """The check cannot run here: a tool missing, or the build had no network."""


class CheckFailed(AssertionError):
    """A check failed."""


def opentcs_dir() -> Path:
    """The folder with openTCS's ``build.sh``: ``$AGVSUMO_OPENTCS``, else ../shared/opentcs."""
    env = os.environ.get("AGVSUMO_OPENTCS")
    return Path(env) if env else ROOT.parent / "shared" / "opentcs"


def mosquitto_path() -> str | None:
    found = shutil.which("mosquitto")
    if found is None and os.access("/usr/sbin/mosquitto", os.X_OK):  # (Debian puts it there)
        found = "/usr/sbin/mosquitto"
    return found


def _javac_found() -> bool:
    homes = [os.environ.get("JAVA_HOME", ""), *map(str, Path("/usr/lib/jvm").glob("*"))]
    return shutil.which("javac") is not None or any(
        h and os.access(Path(h) / "bin" / "javac", os.X_OK) for h in homes
    )


def prerequisites(where: Path | None = None) -> Path:
    """The build script; :class:`Unavailable` where it, java, mvn or mosquitto is missing."""
    script = (where or opentcs_dir()) / "build.sh"
    found = {"java (a JDK)": _javac_found(), "mvn": shutil.which("mvn") is not None,
             "mosquitto": mosquitto_path() is not None}  # fmt: skip
    missing = [name for name, ok in found.items() if not ok]
    if missing:
        names = ", ".join(missing[:-1]) + " and " + missing[-1] if len(missing) > 1 else missing[0]
        raise Unavailable(f"{names} not installed")
    if not script.is_file():
        raise Unavailable(f"no openTCS build script at {script} (set AGVSUMO_OPENTCS)")
    return script


def build(script: Path, log=print) -> Path:
    """Runs openTCS's ``build.sh`` (idempotent, cached); returns the kernel folder.
    :class:`Unavailable` when it fails for lack of a JDK >= 21 or of network."""
    t = time.monotonic()
    env = {k: v for k, v in os.environ.items() if k != "JAVA"}
    try:
        r = subprocess.run(["bash", str(script)], capture_output=True, text=True, env=env,
                           timeout=1800)  # fmt: skip
    except subprocess.TimeoutExpired as exc:
        raise CheckFailed("the openTCS build took over 30 minutes") from exc
    out = re.sub(r"\x1b\[[0-9;]*m", "", r.stdout + r.stderr)  # (mvn's colours)
    if r.returncode != 0:
        if "no JDK >= 21" in out:
            raise Unavailable("no JDK 21 or newer for the openTCS build (set JAVA_HOME)")
        net = [line.strip() for line in out.splitlines() if NO_NETWORK.search(line)]
        if net:
            raise Unavailable(f"the openTCS build failed for lack of network: {net[0][:300]}")
        raise CheckFailed(f"the openTCS build failed (exit {r.returncode}):\n{out[-3000:]}")
    done = re.search(r"done: (\S+) \(", r.stdout)
    if done is None or not (Path(done[1]) / "startKernel.sh").is_file():
        raise CheckFailed(f"the openTCS build wrote no kernel folder:\n{out[-2000:]}")
    log(f"kernel built in {time.monotonic() - t:.1f} s: {done[1]}")
    return Path(done[1])


# ---------------------------------------------------------------- configuration


def vehicle_name(k: int) -> str:
    return f"Vehicle-{k + 1:02d}"


def serial(k: int) -> str:
    return f"agv{k}"


def vehicle_properties(k: int) -> dict[str, str]:
    """What openTCS's driver needs to take a vehicle: its four ``vda5050:*`` properties."""
    return {"vda5050:version": "2.0", "vda5050:interfaceName": INTERFACE,
            "vda5050:manufacturer": MANUFACTURER, "vda5050:serialNumber": serial(k)}  # fmt: skip


def write_model(dest: Path, agvs: int, source: Path = MODEL) -> list[str]:
    """The plant model with its first ``agvs`` vehicles (the others dropped), each with
    :func:`vehicle_properties`; returns the vehicles' names."""
    tree = ET.parse(source)
    model = tree.getroot()
    vehicles = model.findall("vehicle")
    if len(vehicles) < agvs:
        raise CheckFailed(f"{source} has {len(vehicles)} vehicles, {agvs} asked for")
    for v in vehicles[agvs:]:
        model.remove(v)
    names = []
    for k, v in enumerate(vehicles[:agvs]):
        if v.get("name") != vehicle_name(k):
            raise CheckFailed(f"{source}: vehicle {k} is {v.get('name')}, not {vehicle_name(k)}")
        at = [c.tag for c in v].index("vehicleLayout")  # (properties come before it)
        for j, (key, value) in enumerate(vehicle_properties(k).items()):
            v.insert(at + j, ET.Element("property", name=key, value=value))
        names.append(v.get("name"))
    dest.parent.mkdir(parents=True, exist_ok=True)
    tree.write(dest, encoding="UTF-8", xml_declaration=True)
    return names


def kernel_properties(broker_port: int, web_port: int) -> dict[str, str]:
    """The kernel configuration (``config/opentcs-kernel.properties``) over the defaults."""
    return {
        "kernelapp.autoEnableDriversOnStartup": "true",
        "commadapter.vehicle.vda5050.mqtt.brokerHost": "127.0.0.1",
        "commadapter.vehicle.vda5050.mqtt.brokerPort": str(broker_port),
        "commadapter.vehicle.vda5050.mqtt.clientId": f"opentcs-check-{os.getpid()}",
        "servicewebapi.bindAddress": "127.0.0.1",
        "servicewebapi.bindPort": str(web_port),
        "servicewebapi.v8.enable": "false",
        "rmikernelinterface.enable": "false",
        "virtualvehicle.enable": "false",
        "virtualperipheral.enable": "false",
        "defaultdispatcher.parkIdleVehicles": "true",
    }


def kernel_base(kernel: Path, base: Path, agvs: int, broker_port: int, web_port: int) -> list[str]:
    """The kernel's own folder (``OPENTCS_BASE``): config/ (the build's, and our
    properties), data/model.xml, log/; returns the vehicles' names."""
    shutil.copytree(kernel / "config", base / "config", dirs_exist_ok=True)
    (base / "log").mkdir(parents=True, exist_ok=True)
    props = kernel_properties(broker_port, web_port)
    (base / "config" / "opentcs-kernel.properties").write_text(
        "# written by tools/opentcs_check.py\n" + "".join(f"{k} = {v}\n" for k, v in props.items())
    )
    return write_model(base / "data" / "model.xml", agvs)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def bridge_command(broker_port: int, agvs: int, speed: float, out: Path) -> list[str]:
    return [sys.executable, "-m", "agvsumo", "vda5050", str(SCENARIO.relative_to(ROOT)),
            "--broker", f"mqtt://127.0.0.1:{broker_port}", "--vda-version", "2.0.0",
            "--agvs", str(agvs), "--speed-factor", f"{speed:g}", "--out", str(out)]  # fmt: skip


# ---------------------------------------------------------------- processes


class Processes:
    """Every process started, stopped in reverse order however the check ends: the bridge
    with SIGTERM (it writes --out), the kernel's process group, mosquitto."""

    def __init__(self):
        self.procs: list[tuple[str, subprocess.Popen, bool]] = []  # (name, proc, own group)

    def start(self, name: str, cmd: list[str], log: Path, group: bool = False, **kw):
        f = open(log, "w")  # noqa: SIM115 (closed with the process)
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=group, **kw)  # fmt: skip
        f.close()
        self.procs.append((name, proc, group))
        return proc

    def check(self) -> None:
        """:class:`CheckFailed` when a process ended before it was stopped."""
        for name, proc, _ in self.procs:
            if proc.poll() is not None:
                raise CheckFailed(f"the {name} ended by itself (exit {proc.returncode})")

    def stop(self, name: str, timeout: float = 60) -> int | None:
        for i, (n, proc, group) in enumerate(self.procs):
            if n == name:
                del self.procs[i]
                return _stop(proc, group, timeout)
        return None

    def stop_all(self) -> None:
        while self.procs:
            name, proc, group = self.procs.pop()
            with contextlib.suppress(Exception):
                _stop(proc, group, 60 if name == "bridge" else 15)


def _signal(proc: subprocess.Popen, group: bool, sig: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        if group:
            os.killpg(proc.pid, sig)  # (its own session: pgid == pid)
        else:
            proc.send_signal(sig)


def _stop(proc: subprocess.Popen, group: bool, timeout: float) -> int:
    if proc.poll() is None:
        _signal(proc, group, signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            _signal(proc, group, signal.SIGKILL)
            proc.wait(10)
    if group:  # whatever else is left in the kernel's group
        _signal(proc, group, signal.SIGKILL)
    return proc.returncode


# ---------------------------------------------------------------- web API and MQTT


class Api:
    """openTCS's web API, version 1."""

    def __init__(self, port: int):
        self.base = f"http://127.0.0.1:{port}/v1"
        self.calls: list[str] = []

    def call(self, method: str, path: str, body=None, timeout: float = 15):
        data = json.dumps(body).encode() if body is not None else b""
        req = urllib.request.Request(self.base + path, data=data if method != "GET" else None,
                                     method=method,
                                     headers={"Content-Type": "application/json"})  # fmt: skip
        if method != "GET":
            self.calls.append(f"{method} /v1{path}" + (f" {json.dumps(body)}" if body else ""))
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                text = r.read().decode()
        except urllib.error.HTTPError as exc:
            why = exc.read().decode(errors="replace")[:500]
            raise CheckFailed(f"{method} /v1{path}: HTTP {exc.code} {why}") from None
        return json.loads(text) if text.strip() else None

    def vehicles(self) -> dict[str, dict]:
        return {v["name"]: v for v in self.call("GET", "/vehicles")}

    def order(self, name: str) -> dict:
        return self.call("GET", f"/transportOrders/{name}")


class OrderEvents:
    """Each transport order's states as openTCS's status events tell them (``GET
    /v1/events``, long-polled in a thread of its own): a withdrawn order's WITHDRAWN shows
    here, however briefly it lasted."""

    def __init__(self, api: Api):
        self.api, self.next = api, 0
        self.states: dict[str, list[str]] = {}
        self.lock, self.done = threading.Lock(), threading.Event()
        self.thread = threading.Thread(target=self._poll, daemon=True)
        self.thread.start()

    def _poll(self) -> None:
        while not self.done.is_set():
            try:
                got = self.api.call("GET", f"/events?minSequenceNo={self.next}&timeout=1000")
            except (OSError, CheckFailed, ValueError):
                time.sleep(0.5)
                continue
            with self.lock:
                for m in got.get("statusMessages", []):
                    self.next = max(self.next, m["sequenceNumber"] + 1)
                    if m.get("type") == "TransportOrder":
                        seen = self.states.setdefault(m["orderName"], [])
                        if not seen or seen[-1] != m["orderState"]:
                            seen.append(m["orderState"])

    def of(self, name: str) -> list[str]:
        with self.lock:
            return list(self.states.get(name, []))

    def close(self) -> None:
        self.done.set()
        self.thread.join(5)


class Monitor:
    """The AGVs' topics as the broker carries them: states (and what openTCS sends)."""

    def __init__(self, port: int):
        import paho.mqtt.client as mqtt

        self.lock = threading.Lock()
        self.seen: dict[tuple[str, str], list[tuple[float, dict]]] = {}
        self.client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2,
                                  client_id=f"opentcs-check-monitor-{os.getpid()}")  # fmt: skip
        self.prefix = f"{INTERFACE}/v2/{MANUFACTURER}"
        self.client.on_connect = lambda c, *a: c.subscribe(f"{self.prefix}/+/+", 1)
        self.client.on_message = self._got
        self.client.connect("127.0.0.1", port)
        self.client.loop_start()
        self.requests = 0

    def _got(self, client, userdata, m) -> None:
        who, topic = m.topic.split("/")[-2:]
        try:
            msg = json.loads(m.payload)
        except ValueError:
            return
        with self.lock:
            self.seen.setdefault((who, topic), []).append((time.monotonic(), msg))

    def of(self, who: str, topic: str, since: float = 0.0) -> list[dict]:
        with self.lock:
            return [m for t, m in self.seen.get((who, topic), []) if t >= since]

    def state(self, who: str) -> dict | None:
        states = self.of(who, "state")
        return states[-1] if states else None

    def state_request(self, who: str) -> None:
        """A stateRequest (openTCS's driver asks for none at start; it waits for a
        periodic state, up to 30 s): so that the AGV's first state comes at once."""
        self.requests += 1
        msg = {"headerId": self.requests, "timestamp": time.strftime("%Y-%m-%dT%H:%M:%S.000Z",
               time.gmtime()), "version": "2.0.0", "manufacturer": MANUFACTURER,
               "serialNumber": who, "actions": [{"actionId": f"check-state-{self.requests}",
                                                "actionType": "stateRequest",
                                                "blockingType": "NONE"}]}  # fmt: skip
        self.publish(who, "instantActions", msg)

    def publish(self, who: str, topic: str, msg: dict) -> None:
        self.client.publish(f"{self.prefix}/{who}/{topic}", json.dumps(msg), 0)

    def close(self) -> None:
        self.client.disconnect()
        self.client.loop_stop()


def _values(error: dict) -> list:
    return [r.get("referenceValue") for r in error.get("errorReferences", [])]


def actions_of(state: dict) -> dict[str, str]:
    return {a["actionId"]: a["actionStatus"] for a in state.get("actionStates", [])}


# ---------------------------------------------------------------- the check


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


class Check:
    def __init__(self, options: Options, work: Path, log=print):
        self.o, self.work, self.t0 = options, work, time.monotonic()
        self.lines: list[str] = []
        self.failures: list[str] = []
        self.procs = Processes()
        self.api: Api | None = None
        self.mon: Monitor | None = None
        self.events: OrderEvents | None = None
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

    # ------------------------------------------------------------ start

    def start(self, kernel: Path) -> None:
        o, work = self.o, self.work
        mosquitto = mosquitto_path()
        broker, web = free_port(), free_port()
        (work / "mosquitto.conf").write_text(f"listener {broker} 127.0.0.1\nallow_anonymous true\n")
        self.procs.start("mosquitto", [mosquitto, "-c", str(work / "mosquitto.conf")],
                         work / "mosquitto.log")  # fmt: skip
        self.wait("mosquitto listening", lambda: _listening(broker), 20)
        self.mon = Monitor(broker)
        cmd = bridge_command(broker, o.agvs, o.speed, work / "bridge-out")
        self.say("bridge: " + " ".join(cmd[1:]))
        self.procs.start("bridge", cmd, work / "bridge.log", cwd=ROOT)
        self.wait("the bridge's AGVs online",
                  lambda: "AGVs online" in (work / "bridge.log").read_text(), 120)  # fmt: skip
        base = work / "kernel"
        self.vehicles = kernel_base(kernel, base, o.agvs, broker, web)
        env = {k: v for k, v in os.environ.items() if k != "JAVA"} | {"OPENTCS_BASE": str(base)}
        self.procs.start("kernel", [str(kernel / "startKernel.sh")], base / "kernel.out",
                         group=True, cwd=base, env=env)  # fmt: skip
        self.api = Api(web)
        self.say(f"mosquitto on 127.0.0.1:{broker}; kernel's web API on 127.0.0.1:{web}")
        self.wait("the kernel's web API", lambda: _answers(self.api), 120, every=0.5)
        self.events = OrderEvents(self.api)
        self.say("kernel up")
        # the vehicles placed at the AGVs' lastNodeId (asking each AGV for a state)
        last_ask = [0.0]

        def placed():
            if time.monotonic() - last_ask[0] > 2:
                for k in range(o.agvs):
                    self.mon.state_request(serial(k))
                last_ask[0] = time.monotonic()
            vs = self.api.vehicles()
            return all(vs.get(n, {}).get("currentPosition") for n in self.vehicles) and vs

        vs = self.wait("every vehicle placed by the driver", placed, 120, every=0.5)
        self.say("vehicles placed: " + ", ".join(f"{n} ({serial(k)}) at {vs[n]['currentPosition']}"
                                                for k, n in enumerate(self.vehicles)))  # fmt: skip
        for n in self.vehicles:
            self.api.call("PUT", f"/vehicles/{n}/integrationLevel?newValue=TO_BE_UTILIZED")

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

    def withdraw(self) -> None:
        """Withdraws :data:`WITHDRAWN` at once while its vehicle drives; checks the
        cancelOrder on both sides, and that openTCS then has the vehicle where it stands."""
        name, who = WITHDRAWN, serial(ORDERS[WITHDRAWN][0])
        s = self.wait(f"{name}: its vehicle driving", lambda: self.driving_on(name), 120)
        t = time.monotonic()
        self.api.call("POST", f"/transportOrders/{name}/withdrawal?immediate=true")
        self.say(f"{name}: withdrawn (immediate) with {who} driving past {s['lastNodeId']}")

        def cancel():
            for m in self.mon.of(who, "instantActions", t):
                for a in m.get("actions", []):
                    if a["actionType"] == "cancelOrder":
                        return a["actionId"], m
            return None

        aid, msg = self.wait(f"{name}: openTCS's cancelOrder", cancel, 30, every=0.005)
        if self.o.resend:  # what the driver does when a state comes that does not show it
            self.mon.publish(who, "instantActions", msg)

        def ended():
            o = self.api.order(name)
            return o["state"] in ("FAILED", "FINISHED") and o

        end = self.wait(f"{name}: FAILED in openTCS", ended, 60, every=0.3)
        if end["state"] != "FAILED":
            self.fail(f"{name}: withdrawn, yet {end['state']} in openTCS")

        def settled():
            st = self.mon.state(who)
            return st and actions_of(st).get(aid) in ("FINISHED", "FAILED") and st

        st = self.wait(f"{name}: the bridge's cancelOrder {aid} ended", settled, 60)
        time.sleep(max(1.0, 20 / self.o.speed))  # (resends after the end are seen too)
        sent = sum(a["actionId"] == aid for m in self.mon.of(who, "instantActions", t)
                   for a in m.get("actions", [])) - self.o.resend  # fmt: skip
        statuses = []
        for state in self.mon.of(who, "state", t):
            status = actions_of(state).get(aid)
            if status and (not statuses or statuses[-1] != status):
                statuses.append(status)
        refused = [e for state in self.mon.of(who, "state", t) for e in state.get("errors", [])
                   if e.get("errorType") == "noOrderToCancel" and aid in _values(e)]  # fmt: skip
        again = " (and once more by this check)" if self.o.resend else ""
        self.say(f"{name}: cancelOrder {aid} sent {sent} time(s) by openTCS{again}; the bridge "
                 f"reported it {' -> '.join(statuses)} ({who} at {st['lastNodeId']} then); "
                 f"openTCS: {end['state']}")  # fmt: skip
        if "FAILED" in statuses or refused:
            self.fail(f"{name}: the bridge reported openTCS's cancelOrder {aid} FAILED"
                      + (f" ({refused[0].get('errorType')}: {refused[0].get('errorDescription')})"
                         if refused else "")
                      + f", sent {sent + self.o.resend} time(s) with the same actionId: a resent "
                      "instant action must not be run again")  # fmt: skip
        elif statuses[-1] != "FINISHED":
            self.fail(f"{name}: the bridge's cancelOrder {aid} ended {statuses[-1]}")
        vehicle = self.vehicles[ORDERS[name][0]]

        def agree():
            at = self.api.vehicles()[vehicle]["currentPosition"]
            st = self.mon.state(who)
            return at == st["lastNodeId"] and not st["driving"] and at

        at = self.wait(f"{name}: openTCS's {vehicle} where {who} stands", agree, 30, every=0.3)
        self.say(f"{name}: openTCS has {vehicle} at {at}, where {who} stands")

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

        def stopped():
            st = self.mon.state(who)
            return st and st["paused"] and not st["driving"] and st

        st = self.wait(f"{name}: {who} paused and standing", stopped, 30)
        node, since = st["lastNodeId"], time.monotonic()
        self.say(f"{name}: {who} stands at {node} {since - t:.1f} s after the pause")
        time.sleep(PAUSE_HOLD)
        held = self.mon.of(who, "state", since)
        moved = [x for x in held if x["driving"] or x["lastNodeId"] != node or not x["paused"]]
        v, order = self.api.vehicles()[vehicle], self.api.order(name)
        if moved:
            self.fail(f"{name}: {who} moved while paused (at {moved[0]['lastNodeId']}, driving "
                      f"{moved[0]['driving']}, paused {moved[0]['paused']})")  # fmt: skip
        if not v["paused"] or order["state"] != "BEING_PROCESSED":
            self.fail(f"{name}: while paused, openTCS has the vehicle paused={v['paused']}, "
                      f"the order {order['state']}")  # fmt: skip
        t = time.monotonic()
        self.api.call("PUT", f"/vehicles/{vehicle}/paused?newValue=false")

        def on():
            states = self.mon.of(who, "state", t)
            return any(not x["paused"] for x in states) and any(x["driving"] for x in states)

        self.wait(f"{name}: {who} driving again after the pause", on, 30)
        self.say(f"{name}: unpaused after {PAUSE_HOLD:g} s standing; {who} drives on")

    def ends(self) -> dict[str, dict]:
        """Waits for every order to reach a final state; checks each."""
        names = list(ORDERS)
        final = ("FINISHED", "FAILED", "UNROUTABLE")

        def done():
            got = {n: self.api.order(n) for n in names}
            return all(o["state"] in final for o in got.values()) and got

        got = self.wait("every order ended", done, self.o.timeout, every=1.0)
        for n, o in got.items():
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
        vs = self.api.vehicles()
        for n in self.vehicles:
            if vs[n]["state"] == "ERROR":
                self.fail(f"{n}: in state ERROR at the end")
        return got

    def orders_csv(self, got: dict[str, dict]) -> None:
        """The bridge's orders.csv against openTCS's view of each order."""
        path = self.work / "bridge-out" / "orders.csv"
        if not path.is_file():
            self.fail(f"the bridge wrote no {path}")
            return
        rows = list(csv.DictReader(path.open()))
        for n in got:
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
            if n == WITHDRAWN:
                if not vda or ends.get(vda[-1]) != ("failed", "cancelled"):
                    self.fail(f"orders.csv: {n}'s last VDA 5050 order {vda[-1] if vda else '-'} "
                              f"ends {ends.get(vda[-1]) if vda else None}, not failed "
                              "(cancelled)")  # fmt: skip
                if any(ends.get(x, ("",))[0] != "finished" for x in vda[:-1]):
                    self.fail(f"orders.csv: {n}: a drive order before the withdrawn one "
                              "did not finish")  # fmt: skip
            else:
                want = [f"{n}-{i}" for i in range(len(ORDERS[n][1]))]
                if vda != want or any(ends.get(x, ("",))[0] != "finished" for x in want):
                    self.fail(f"orders.csv: {n}: {summary or 'nothing'}; {', '.join(want)} "
                              "finished expected")  # fmt: skip

    # ------------------------------------------------------------ all of it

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
        rc = self.procs.stop("bridge")
        out = (self.work / "bridge.log").read_text().strip().splitlines()
        self.say(f"bridge stopped (exit {rc}): {out[-2] if len(out) > 1 else out}")
        if rc != 0:
            self.fail(f"the bridge exited {rc}")
        self.orders_csv(got)
        summary = self.work / "bridge-out" / "summary.json"
        if summary.is_file():
            m = json.loads(summary.read_text())["measures"]
            if m.get("collisions", 0):
                self.fail(f"the bridge counted {m['collisions']:g} collisions")


def _end(end: tuple[str, str] | None) -> str:
    return "open" if end is None else f"{end[0]} ({end[1]})" if end[1] else end[0]


def _listening(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
        return True
    except OSError:
        return False


def _answers(api: Api) -> bool:
    try:
        api.call("GET", "/vehicles", timeout=2)
        return True
    except (OSError, CheckFailed):
        return False


def run_check(options: Options, work: Path, kernel: Path | None = None, log=print) -> Result:
    """Builds (unless ``kernel`` is given), starts everything in ``work``, drives the
    scenario and stops everything; :class:`Unavailable` where it cannot run."""
    t = time.monotonic()
    if kernel is None:
        kernel = build(prerequisites(options.opentcs), log)
    elif mosquitto_path() is None:
        raise Unavailable("mosquitto not installed")
    check = Check(options, work, log)
    try:
        check.run(kernel)
    except CheckFailed as exc:
        check.fail(str(exc))
    finally:
        if check.mon is not None:
            check.mon.close()
        if check.events is not None:
            check.events.close()
        check.procs.stop_all()
    if check.failures:  # what the logs say last
        for what, path, pick in (
            ("kernel", work / "kernel" / "kernel.out", ("SEVERE", "Exception")),
            ("bridge", work / "bridge.log", ("Error", "Traceback", "error:")),
        ):
            if path.is_file():
                lines = path.read_text(errors="replace").splitlines()
                for ln in [x for x in lines if any(p in x for p in pick)][-4:]:
                    check.say(f"{what} log: {ln[:300]}")
    return Result(not check.failures, check.lines, check.failures, time.monotonic() - t)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    ap.add_argument("--agvs", type=int, default=AGVS, help=f"bridge AGVs and openTCS vehicles "
                    f"(at least 3; default {AGVS})")  # fmt: skip
    ap.add_argument("--speed-factor", type=float, default=SPEED_FACTOR,
                    help=f"the bridge's --speed-factor (default {SPEED_FACTOR:g})")  # fmt: skip
    ap.add_argument("--timeout", type=float, default=TIMEOUT,
                    help=f"wall seconds for the orders to end (default {TIMEOUT:g})")  # fmt: skip
    ap.add_argument("--opentcs", type=Path, default=None, help="the folder with openTCS's "
                    "build.sh (default: $AGVSUMO_OPENTCS, else ../shared/opentcs)")  # fmt: skip
    ap.add_argument("--kernel", type=Path, default=None,
                    help="a kernel folder already built (no build)")  # fmt: skip
    ap.add_argument("--work", type=Path, default=None, help="work folder (default: a new "
                    "temporary one, removed after a pass)")  # fmt: skip
    ap.add_argument("--keep", action="store_true", help="keep the work folder after a pass")
    ap.add_argument("--no-resend", action="store_true", help="do not send the withdrawal's "
                    "cancelOrder once more (openTCS's driver resends it only when a state "
                    "that does not show it yet crosses it)")  # fmt: skip
    args = ap.parse_args(argv)
    if args.agvs < 3 or args.agvs > 8:
        ap.error("--agvs: 3 to 8 (the plant model has 8 vehicles)")
    work = args.work or Path(tempfile.mkdtemp(prefix="opentcs-check-"))
    work.mkdir(parents=True, exist_ok=True)
    # SIGTERM as Ctrl-C: the processes are stopped on the way out
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    options = Options(args.agvs, args.speed_factor, args.timeout, args.opentcs,
                      not args.no_resend)  # fmt: skip
    try:
        result = run_check(options, work, args.kernel, lambda s: print(s, flush=True))
    except KeyboardInterrupt:
        print(f"opentcs_check: interrupted; everything stopped; work folder: {work}",
              file=sys.stderr)  # fmt: skip
        return 130
    except Unavailable as exc:
        print(f"opentcs_check: cannot run here: {exc}", file=sys.stderr)
        return 2
    except CheckFailed as exc:
        print(f"opentcs_check: FAIL: {exc}", file=sys.stderr)
        return 1
    if result.ok:
        print(f"opentcs_check: PASS in {result.seconds:.0f} s")
        if not (args.keep or args.work):
            shutil.rmtree(work, ignore_errors=True)
        return 0
    print(f"opentcs_check: FAIL ({len(result.failures)} check(s)) in {result.seconds:.0f} s; "
          f"work folder kept: {work}")  # fmt: skip
    for f in result.failures:
        print(f"  - {f}")
    return 1


if __name__ == "__main__":
    sys.exit(main())
