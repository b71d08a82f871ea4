"""A real MQTT broker for the bridge's tests (tools/benchmarks/local_broker.py: mosquitto
where it is installed, else amqtt from PyPI) and a small master control of the tests' own
that records and validates every message."""

import json
import math
import threading
import time
from pathlib import Path

import jsonschema
from local_broker import Broker, free_port  # noqa: F401  (the tests import them from here)

from agvsumo.vda5050.messages import schema

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "vda5050-2.1.0"


def validators() -> dict:
    """The 2.1.0 schemas (the shared copy where it is there, else the package's); and for
    2.0.0 factsheets the same with 2.0's spelling of a navigation type, which 2.1 mended
    (``PHYSICAL_LINDE_GUIDED``: the bridge writes it so for 2.0.0, as openTCS checks)."""
    out = {}
    for topic in ("connection", "state", "visualization", "factsheet"):
        path = SHARED / f"{topic}.schema.json"
        doc = json.loads(path.read_text()) if path.is_file() else schema(topic)
        out[topic] = jsonschema.Draft202012Validator(doc)
    nav = doc["properties"]["typeSpecification"]["properties"]["navigationTypes"]["items"]
    nav["enum"] = [*nav["enum"], "PHYSICAL_LINDE_GUIDED"]
    out["factsheet 2.0.0"] = jsonschema.Draft202012Validator(doc)
    return out


class Master:
    """Subscribes to every AGV's topics, keeps what arrives, validates it at once.

    Over TLS with ``ca`` (the CA file to trust) and with a login (``username``,
    ``password``) where the broker wants them; ``client_id`` tells two masters apart."""

    def __init__(self, port: int, prefix: str = "uagv/v2/agvsumo", *, ca: Path | None = None,
                 username: str | None = None, password: str | None = None,
                 client_id: str = "test-master"):  # fmt: skip
        import paho.mqtt.client as mqtt

        self.prefix, self.lock = prefix, threading.Lock()
        self.messages: list[tuple[str, str, dict, bool]] = []  # (serial, topic, msg, retained)
        self.arrived: list[float] = []  # time.monotonic() of each of messages
        self.subscribed_at: float | None = None  # time.monotonic() of the (last) SUBACK
        self.invalid: list[str] = []
        self.check = validators()
        self.client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id=client_id)
        if ca is not None:
            self.client.tls_set(ca_certs=str(ca))
        if username is not None:
            self.client.username_pw_set(username, password)
        self.client.reconnect_delay_set(0.2, 1.0)
        self.client.on_connect = lambda c, *a: c.subscribe(f"{prefix}/#", 1)
        self.client.on_subscribe = self._subscribed
        self.client.on_message = self._got
        self.client.connect("127.0.0.1", port)
        self.client.loop_start()

    def _subscribed(self, *args) -> None:
        self.subscribed_at = time.monotonic()

    def _got(self, client, userdata, m) -> None:
        serial, topic = m.topic.split("/")[-2:]
        if topic in ("order", "instantActions"):
            return  # our own
        msg = json.loads(m.payload)
        check = self.check.get(f"{topic} {msg.get('version')}", self.check[topic])
        problems = [e.message for e in check.iter_errors(msg)]
        with self.lock:
            self.messages.append((serial, topic, msg, bool(m.retain)))
            self.arrived.append(time.monotonic())
            self.invalid += [f"{topic}: {p}" for p in problems]

    def of(self, serial: str, topic: str, since: float = -math.inf) -> list[dict]:
        """What came on ``serial``'s ``topic`` (at ``since``, a time.monotonic(), or later)."""
        with self.lock:
            return [m for (s, t, m, _), at in zip(self.messages, self.arrived, strict=True)
                    if s == serial and t == topic and at >= since]  # fmt: skip

    def first_after(self, serial: str, topic: str, since: float) -> float | None:
        """How long after ``since`` the first message on ``serial``'s ``topic`` came."""
        with self.lock:
            times = [at for (s, t, _, _), at in zip(self.messages, self.arrived, strict=True)
                     if s == serial and t == topic and at >= since]  # fmt: skip
        return times[0] - since if times else None

    def send(self, serial: str, topic: str, msg: dict) -> None:
        self.client.publish(f"{self.prefix}/{serial}/{topic}", json.dumps(msg), 0)

    def wait(self, what, timeout: float = 60.0, every: float = 0.1):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            found = what()
            if found:
                return found
            time.sleep(every)
        raise AssertionError(f"not seen within {timeout} s: {what.__doc__ or what}")

    def close(self) -> None:
        self.client.disconnect()
        self.client.loop_stop()
