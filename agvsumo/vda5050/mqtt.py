"""The MQTT side of the bridge (issue 18): one paho-mqtt client per simulated AGV.

Each AGV has its own connection, because its last will is its own: ``connection`` with
CONNECTIONBROKEN, retained, which the broker publishes if the bridge dies. On every
(re)connect a client subscribes to its ``order`` and ``instantActions`` topics and
publishes ONLINE and its factsheet, both retained; paho reconnects by itself after a
broker restart (every 0.2 to 2 s). Messages received are put on one queue, read by the
simulation's thread once per step.

Its client id is ``MANUFACTURER/SERIAL``, so that a broker's ACL can give each client its
own topics with one line (mosquitto: ``pattern readwrite uagv/v2/%c/#``). TLS and the
login come from the :class:`~agvsumo.vda5050.broker.Endpoint`. A login the broker refuses
(at a reconnect: :func:`~agvsumo.vda5050.broker.probe` checked it before), or a
subscription it refuses, is kept in ``failure``, which ends the bridge with that line.
"""

from __future__ import annotations

import contextlib
import json
import queue
from datetime import UTC, datetime

from agvsumo.errors import AgvsumoError
from agvsumo.vda5050.broker import (
    LOGIN_REFUSED,
    Endpoint,
    connect_error,
    parse_broker,
    refused_login,
    refused_subscription,
)
from agvsumo.vda5050.messages import Vehicle, connection

QOS = 0  # the specification's QoS for order, instantActions, state and visualization
QOS_RETAINED = 1  # connection and factsheet (6.14, 6.15)


def broker_address(url: str) -> tuple[str, int]:
    """``(host, port)`` of a plain ``mqtt://HOST[:PORT]`` (tools/examples/vda5050_demo.py's broker),
    or a one-line error naming it; the bridge's own: :func:`.broker.endpoint`."""
    scheme, host, port = parse_broker(url)
    if scheme != "mqtt":
        raise AgvsumoError(f"--broker {url!r}: expected mqtt://HOST[:PORT]")
    return host, port


def client_id(vehicle: Vehicle) -> str:
    """``MANUFACTURER/SERIAL``: the topics' levels, for an ACL pattern (``uagv/v2/%c/#``)."""
    return f"{vehicle.manufacturer}/{vehicle.serial}"


def subscriptions(vehicle: Vehicle) -> list[tuple[str, int]]:
    """What an AGV's client subscribes to: its ``order`` and ``instantActions``."""
    return [(vehicle.topic("order"), QOS), (vehicle.topic("instantActions"), QOS)]


class Link:
    """One AGV's connection to the broker."""

    def __init__(self, index: int, vehicle: Vehicle, inbox: queue.Queue, factsheet: dict,
                 endpoint: Endpoint):  # fmt: skip
        import paho.mqtt.client as mqtt

        self.index, self.vehicle, self.inbox = index, vehicle, inbox
        self.factsheet, self.endpoint = factsheet, endpoint
        self.connected = False
        self.heard = False  # a message came on its topics (then states go at the normal rule)
        self.failure: str | None = None  # what the broker refused (ends the bridge)
        self.sent = 0  # messages published
        self.client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id=client_id(vehicle))
        endpoint.configure(self.client)
        will = connection(vehicle, "CONNECTIONBROKEN", datetime.now(UTC))
        self.client.will_set(vehicle.topic("connection"), json.dumps(will), QOS_RETAINED, True)
        self.client.reconnect_delay_set(0.2, 2.0)
        self.client.on_connect = self._connected
        self.client.on_disconnect = self._disconnected
        self.client.on_subscribe = self._subscribed
        self.client.on_message = self._received

    def start(self) -> None:
        ep = self.endpoint
        try:
            self.client.connect(ep.host, ep.port, keepalive=10)
        except OSError as exc:  # (ssl errors and socket.gaierror are ones)
            raise connect_error(ep, exc) from None
        self.client.loop_start()

    def _connected(self, client, userdata, flags, reason, properties=None) -> None:
        if reason.is_failure:
            if reason.value in LOGIN_REFUSED:  # (not one a retry mends: the bridge ends)
                self.failure = f"{self.vehicle.serial}: {refused_login(self.endpoint, reason)}"
            return
        v = self.vehicle
        client.subscribe(subscriptions(v))
        self.publish("connection", connection(v, "ONLINE", datetime.now(UTC)), retain=True)
        self.publish("factsheet", self.factsheet | v.header("factsheet", datetime.now(UTC)),
                     retain=True)  # fmt: skip
        self.connected = True  # (the state is published anew: see Bridge.publish)

    def _disconnected(self, client, userdata, flags, reason, properties=None) -> None:
        self.connected = False

    def _subscribed(self, client, userdata, mid, reasons, properties=None) -> None:
        for (topic, _), reason in zip(subscriptions(self.vehicle), reasons, strict=False):
            if reason.is_failure and self.failure is None:  # (the first one is named)
                failed = refused_subscription(self.endpoint, topic, reason)
                self.failure = f"{self.vehicle.serial}: {failed}"

    def _received(self, client, userdata, message) -> None:
        self.heard = True
        self._message(client, userdata, message)

    def _message(self, client, userdata, message) -> None:
        # the payload as it came: parsed in the simulation's thread
        # (:func:`agvsumo.vda5050.inbound.decode`), where nothing a client sends can end
        # this network thread (a JSON array nested 10,000 deep did: RecursionError)
        self.inbox.put((self.index, message.topic.rsplit("/", 1)[-1], bytes(message.payload)))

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
