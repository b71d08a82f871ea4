"""The MQTT side of the bridge (issue 18): one paho-mqtt client per simulated AGV.

Each AGV has its own connection, because its last will is its own: ``connection`` with
CONNECTIONBROKEN, retained, which the broker publishes if the bridge dies. On every
(re)connect a client subscribes to its ``order`` and ``instantActions`` topics and
publishes ONLINE and its factsheet, both retained; paho reconnects by itself after a
broker restart (every 0.2 to 2 s). Messages received are put on one queue, read by the
simulation's thread once per step.
"""

from __future__ import annotations

import contextlib
import json
import queue
import socket
from datetime import UTC, datetime
from urllib.parse import urlsplit

from agvsumo.errors import AgvsumoError
from agvsumo.vda5050.messages import Vehicle, connection

QOS = 0  # the specification's QoS for order, instantActions, state and visualization
QOS_RETAINED = 1  # connection and factsheet (6.14, 6.15)


def broker_address(url: str) -> tuple[str, int]:
    """``mqtt://host[:port]`` (port 1883 by default), or a one-line error naming it."""
    parts = urlsplit(url)
    if parts.scheme != "mqtt" or not parts.hostname or parts.path not in ("", "/"):
        raise AgvsumoError(f"--broker {url!r}: expected mqtt://HOST[:PORT]")
    try:
        return parts.hostname, parts.port or 1883
    except ValueError:
        raise AgvsumoError(f"--broker {url!r}: bad port") from None


class Link:
    """One AGV's connection to the broker."""

    def __init__(self, index: int, vehicle: Vehicle, inbox: queue.Queue, factsheet: dict):
        import paho.mqtt.client as mqtt

        self.index, self.vehicle, self.inbox = index, vehicle, inbox
        self.factsheet = factsheet
        self.connected = False
        self.sent = 0  # messages published
        self.client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2,
                                  client_id=f"{vehicle.manufacturer}-{vehicle.serial}")  # fmt: skip
        will = connection(vehicle, "CONNECTIONBROKEN", datetime.now(UTC))
        self.client.will_set(vehicle.topic("connection"), json.dumps(will), QOS_RETAINED, True)
        self.client.reconnect_delay_set(0.2, 2.0)
        self.client.on_connect = self._connected
        self.client.on_disconnect = self._disconnected
        self.client.on_message = self._message

    def start(self, host: str, port: int) -> None:
        try:
            self.client.connect(host, port, keepalive=10)
        except (OSError, socket.gaierror) as exc:
            raise AgvsumoError(f"--broker mqtt://{host}:{port}: cannot connect ({exc})") from None
        self.client.loop_start()

    def _connected(self, client, userdata, flags, reason, properties=None) -> None:
        if reason.is_failure:
            return
        v = self.vehicle
        client.subscribe([(v.topic("order"), QOS), (v.topic("instantActions"), QOS)])
        self.publish("connection", connection(v, "ONLINE", datetime.now(UTC)), retain=True)
        self.publish("factsheet", self.factsheet | v.header("factsheet", datetime.now(UTC)),
                     retain=True)  # fmt: skip
        self.connected = True  # (the state is published anew: see Bridge.publish)

    def _disconnected(self, client, userdata, flags, reason, properties=None) -> None:
        self.connected = False

    def _message(self, client, userdata, message) -> None:
        topic = message.topic.rsplit("/", 1)[-1]
        try:
            msg = json.loads(message.payload)
        except (ValueError, UnicodeDecodeError) as exc:
            msg = f"not JSON ({exc})"
        if not isinstance(msg, (dict, str)):
            msg = "not a JSON object"
        self.inbox.put((self.index, topic, msg))

    def publish(self, topic: str, msg: dict, retain: bool = False):
        """Send ``msg`` on this AGV's ``topic``; paho's message info (to wait on)."""
        qos = QOS_RETAINED if retain else QOS
        self.sent += 1
        return self.client.publish(self.vehicle.topic(topic), json.dumps(msg), qos, retain)

    def say_offline(self):
        """OFFLINE, retained (None when not connected: the broker's will says the rest)."""
        if not self.connected:
            return None
        offline = connection(self.vehicle, "OFFLINE", datetime.now(UTC))
        return self.publish("connection", offline, retain=True)


def close_all(links: list[Link]) -> None:
    """Every AGV says OFFLINE, then disconnects cleanly (the broker drops its last will).
    Each step is done for all links before the next: a client's network thread ends only
    after its disconnect, and joining them one by one, each after its own disconnect, took
    128 s for 600 AGVs (mostly select timeouts); this way it is under a second."""
    sent = [link.say_offline() for link in links]
    for info in sent:
        if info is not None:
            with contextlib.suppress(RuntimeError, ValueError):  # the broker went away
                info.wait_for_publish(2.0)  # meanwhile: its will says so
    for link in links:
        link.client.disconnect()
    for link in links:
        link.client.loop_stop()
