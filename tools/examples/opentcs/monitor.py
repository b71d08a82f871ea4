"""The AGVs' MQTT topics as the broker carries them, so that the check sees both sides: the
bridge's states and what openTCS's driver sends."""

from __future__ import annotations

import json
import os
import threading
import time

from . import INTERFACE, MANUFACTURER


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


def actions_of(state: dict) -> dict[str, str]:
    """A state's action statuses by actionId."""
    return {a["actionId"]: a["actionStatus"] for a in state.get("actionStates", [])}


def reference_values(error: dict) -> list:
    """An error's VDA 5050 references (topic, orderId, actionId, ...): their values."""
    return [r.get("referenceValue") for r in error.get("errorReferences", [])]
