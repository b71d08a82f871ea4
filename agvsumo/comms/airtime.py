"""A channel capacity: every message takes airtime, and a busy medium makes messages wait.

The report asks whether the field method's message volume "can be supported by a real-world
AGV-system" (abstract; 2.3, chapter 7). :class:`Airtime` answers it: a radio medium carries
``capacity`` bytes per second, for the whole floor (one medium) or per square radio cell of
``cell`` metres (a message occupies the cell its sender is in; an AGV network's access
points each serve one). Messages go on air one after the other in the order sent: each
waits for the medium to be free, then takes ``bytes / capacity`` seconds. A message whose
transmission ends after the step it was sent in is delivered that many whole steps later;
one that would wait more than ``max_wait`` seconds for the medium is dropped, as a full
transmit queue drops it. A broadcast takes airtime once, whatever its number of receivers.

Message sizes (:data:`PAYLOAD_BYTES`; our choice, the report gives none): a compact binary
encoding of each kind's fields (ids 4 bytes, coordinates and distances 4, priorities and
flags 1-2) plus :data:`FRAME_BYTES` of framing (an 802.11 data frame's MAC header and check
sum, 34 bytes, and IP/UDP headers, 28). A VDA 5050 JSON state message is some 1-2 kB;
orders and states here are the few fields the peers use.
"""

from __future__ import annotations

import math
from collections import defaultdict

FRAME_BYTES = 62

#: Payload bytes by message kind; a kind not listed (and every ``-ack``) takes DEFAULT_PAYLOAD.
PAYLOAD_BYTES: dict[str, int] = {
    # the field method (report 4.3): transport field: id, pick x/y, priority, range, time;
    # AGV field: id, x/y, next station, range, its transport's id
    "transport-field": 22,
    "agv-field": 22,
    "charger-field": 10,  # station id, x/y (batteries)
    "ack": 8,
    # CNET (6.2.1) and dyncnet: request (transport id, round, pick x/y), reply (AGV id,
    # round, bid, flag), award, refuse, release, abort (two ids and a round)
    "cnet-request": 16,
    "cnet-reply": 14,
    "cnet-award": 12,
    "cnet-refuse": 12,
    "dyncnet-request": 16,
    "dyncnet-reply": 14,
    "dyncnet-award": 12,
    "dyncnet-release": 12,
    "dyncnet-abort": 12,
    # a central server: request (transport, pick, drop, priority), state (AGV id, segment,
    # offset, load, task), order (AGV, transport, pick, drop), cancel (AGV, transport)
    "request": 16,
    "state": 20,
    "order": 16,
    "cancel": 8,
}
DEFAULT_PAYLOAD = 8


def message_bytes(kind: str) -> int:
    """The bytes one message of ``kind`` puts on air."""
    return FRAME_BYTES + PAYLOAD_BYTES.get(kind, DEFAULT_PAYLOAD)


class Airtime:
    """The radio medium of a channel: when each message is on air, or that it is dropped."""

    def __init__(self, capacity: float, step_length: float, cell: float = 0.0,
                 max_wait: float = 2.0):  # fmt: skip
        if not capacity > 0 or math.isnan(capacity):
            raise ValueError(f"capacity {capacity!r} must be a positive number of bytes per second")
        if cell < 0 or max_wait < 0:
            raise ValueError(f"radio cell {cell!r} m and wait {max_wait!r} s must be >= 0")
        self.capacity = float(capacity)
        self.dt = float(step_length)
        self.cell = float(cell)
        self.max_wait = float(max_wait)
        self._free_at: dict[tuple[int, int], float] = defaultdict(float)  # cell -> seconds
        self.busy_s: dict[tuple[int, int], float] = defaultdict(float)  # airtime used
        self.sent = 0  # messages that went on air
        self.waited_s = 0.0  # their time waiting for the medium, in all
        self.dropped: defaultdict[str, int] = defaultdict(int)

    def cell_of(self, xy: tuple[float, float] | None) -> tuple[int, int]:
        if self.cell == 0.0 or xy is None:
            return (0, 0)
        return (math.floor(xy[0] / self.cell), math.floor(xy[1] / self.cell))

    def admit(self, kind: str, step: int, xy: tuple[float, float] | None = None) -> int | None:
        """Put one message sent in ``step`` (the channel's step count) on air: the whole
        steps it arrives late, or None if it is dropped."""
        cell = self.cell_of(xy)
        now = step * self.dt
        start = max(self._free_at[cell], now)
        if start - now > self.max_wait + 1e-9:
            self.dropped[kind] += 1
            return None
        airtime = message_bytes(kind) / self.capacity
        end = start + airtime
        self._free_at[cell] = end
        self.busy_s[cell] += airtime
        self.sent += 1
        self.waited_s += start - now
        late = end - (now + self.dt)
        return math.ceil(late / self.dt - 1e-9) if late > 1e-9 else 0

    def load_pct(self, duration: float) -> float:
        """Airtime used in the busiest cell, in % of its capacity over ``duration`` s."""
        if duration <= 0:
            return math.nan
        return 100.0 * max(self.busy_s.values(), default=0.0) / duration

    def mean_wait_s(self) -> float:
        return self.waited_s / self.sent if self.sent else 0.0
