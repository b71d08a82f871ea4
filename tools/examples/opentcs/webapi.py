"""openTCS's web API, version 1 (``/v1``): the calls the check makes, and the transport
orders' status events, long-polled in a thread of their own."""

from __future__ import annotations

import json
import threading
import time
import urllib.error
import urllib.request

from . import CheckFailed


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


def answers(api: Api) -> bool:
    """Whether the kernel's web API is up yet."""
    try:
        api.call("GET", "/vehicles", timeout=2)
        return True
    except (OSError, CheckFailed):
        return False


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
