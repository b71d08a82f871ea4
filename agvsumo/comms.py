"""Messages between agents (report 4.3.1, 4.5): range-limited broadcasts and unicasts.

Agents only append to an outbox during a step; :meth:`Channel.end_step` delivers at the end
of the step, so what is sent in step *t* is read in step *t + 1* whatever order the agents
ran in. A broadcast reaches every receiver of its kind whose straight-line distance from the
sender's position is within the range (``inf``: everyone). Every transmission and every
delivery is counted, by message kind.

Options (default off, seeded by the run's generator): a loss probability per delivery and
a delay of whole steps before delivery. Range filtering is one numpy distance matrix per
step (broadcasts x receivers), never a Python loop over all pairs.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np


class Message(NamedTuple):
    """One message (immutable); ``receiver`` is None for a broadcast."""

    kind: str
    sender: str
    payload: Any
    receiver: str | None = None


@dataclass(frozen=True)
class Receivers:
    """The agents of one kind that can receive this step, with their positions."""

    ids: tuple[str, ...]
    xy: np.ndarray  # shape (n, 2)


class Channel:
    """Collects messages during a step and delivers them at its end."""

    def __init__(self, rng: np.random.Generator | None = None, loss: float = 0.0, delay: int = 0):
        if not 0.0 <= loss <= 1.0:
            raise ValueError(f"loss probability {loss!r} must lie in [0, 1]")
        if delay < 0 or int(delay) != delay:
            raise ValueError(f"delay {delay!r} must be a whole number of steps >= 0")
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.loss = loss
        self.delay = int(delay)
        self._broadcasts: list[tuple[Message, str, float, float, float]] = []
        self._unicasts: list[Message] = []
        self._pending: dict[int, dict[str, list[Message]]] = defaultdict(dict)
        self._step = 0
        self.transmitted: Counter[str] = Counter()
        self.delivered: Counter[str] = Counter()
        self.lost: Counter[str] = Counter()

    def broadcast(self, msg: Message, to: str, x: float, y: float, radius: float) -> None:
        """Send ``msg`` to every agent of kind ``to`` within ``radius`` m of (x, y)."""
        self._broadcasts.append((msg, to, x, y, radius))
        self.transmitted[msg.kind] += 1

    def unicast(self, msg: Message) -> None:
        """Send ``msg`` to ``msg.receiver`` (regardless of distance)."""
        if msg.receiver is None:
            raise ValueError("a unicast needs a receiver")
        self._unicasts.append(msg)
        self.transmitted[msg.kind] += 1

    def record(self, kind: str, transmitted: int, delivered: int) -> None:
        """Count messages of a protocol that runs to completion within one step (CNET)."""
        self.transmitted[kind] += transmitted
        self.delivered[kind] += delivered

    @property
    def total_transmitted(self) -> int:
        return sum(self.transmitted.values())

    @property
    def total_delivered(self) -> int:
        return sum(self.delivered.values())

    def end_step(
        self, receivers: dict[str, Receivers] | Callable[[], dict[str, Receivers]]
    ) -> dict[str, list[Message]]:
        """Deliver this step's messages (or those whose delay ends now).

        ``receivers`` may be a function, called only when there is a broadcast to place.
        Returns the inbox of every agent that receives something, keyed by agent id;
        messages keep the order they were sent in.
        """
        out: dict[str, list[Message]] = defaultdict(list)
        if self._broadcasts and callable(receivers):
            receivers = receivers()
        by_kind: dict[str, list[int]] = defaultdict(list)
        for i, (_, to, *_rest) in enumerate(self._broadcasts):
            by_kind[to].append(i)
        direct = self.loss == 0.0 and self.delay == 0
        pairs: list[tuple[np.ndarray, np.ndarray, tuple[str, ...]]] = []
        for kind, idx in by_kind.items():
            rec = receivers.get(kind)
            if rec is None or not rec.ids:
                continue
            sent = [self._broadcasts[i] for i in idx]
            ox = np.fromiter((b[2] for b in sent), float, len(sent))
            oy = np.fromiter((b[3] for b in sent), float, len(sent))
            r2 = np.fromiter((b[4] for b in sent), float, len(sent)) ** 2
            d2 = (ox[:, None] - rec.xy[None, :, 0]) ** 2 + (oy[:, None] - rec.xy[None, :, 1]) ** 2
            rows, cols = np.nonzero(d2 <= r2[:, None])  # an infinite range reaches everyone
            pairs.append((np.asarray(idx)[rows], cols, rec.ids))
        # deliver in the order the broadcasts were sent, whatever their kinds
        flat = [(int(b), int(c), ids) for bs, cs, ids in pairs for b, c in zip(bs, cs, strict=True)]
        flat.sort(key=lambda p: p[0])
        for b, col, ids in flat:
            msg, name = self._broadcasts[b][0], ids[col]
            if name == msg.sender:
                continue
            if direct:
                out[name].append(msg)
                self.delivered[msg.kind] += 1
            else:
                self._enqueue(name, msg)
        for msg in self._unicasts:
            if direct:
                out[msg.receiver].append(msg)
                self.delivered[msg.kind] += 1
            else:
                self._enqueue(msg.receiver, msg)
        self._broadcasts.clear()
        self._unicasts.clear()
        due = self._pending.pop(self._step, {})
        self._step += 1
        for name, msgs in due.items():
            out[name].extend(msgs)
            for msg in msgs:
                self.delivered[msg.kind] += 1
        return dict(out)

    def _enqueue(self, receiver: str, msg: Message) -> None:
        if self.loss > 0.0 and self.rng.random() < self.loss:
            self.lost[msg.kind] += 1
            return
        self._pending[self._step + self.delay].setdefault(receiver, []).append(msg)
