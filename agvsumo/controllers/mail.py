"""Unicasts of the dispatching protocols through the channel, read where and when they
arrive, made reliable on a lossy channel as a deployed protocol would.

:class:`Mail` sends a unicast with :meth:`~agvsumo.comms.Channel.send_now`: on a perfect
channel it arrives at once and its handler runs at once (the protocol completes within the
step, as today's servers answer in well under a second); with ``msg_delay`` it arrives in
the receiver's inbox that many steps later; with ``msg_loss`` it may never arrive.

On a lossy channel (``msg_loss`` > 0, or a capacity that may drop messages:
:attr:`~agvsumo.comms.Channel.lossy`) a message sent with a ``key`` is *reliable*: its
receiver acknowledges it (kind ``<kind>-ack``) and the sender sends it again every
``resend`` seconds until the acknowledgement of its latest copy arrives. A newer message
with the same key (a cancel after an order to the same AGV) replaces the one waiting to be
acknowledged, so a stale order is never sent again. Copies that arrive twice are read once
(by sequence number). On a channel that loses nothing, nothing is acknowledged (a reliable
link's own acknowledgements are not the protocol's messages), so the message counts of a
perfect channel are the protocol's alone.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any, NamedTuple

from agvsumo.comms import Channel, Message


class _Waiting(NamedTuple):
    seq: int
    kind: str
    sender: str
    receiver: str
    payload: Any
    due: float


class Mail:
    """Reliable unicasts for one controller; ``handle(kind, sender, receiver, payload)``
    reads each message once, where it arrives."""

    def __init__(self, channel: Channel, handle: Callable[[str, str, str, Any], None],
                 resend: float = 5.0):  # fmt: skip
        self.channel = channel
        self.handle = handle
        self.resend = resend
        self.acks = channel.lossy
        self._seq = 0
        self._waiting: dict[Hashable, _Waiting] = {}  # key -> the copy not yet acknowledged
        self._read: set[int] = set()  # sequence numbers read (lossy channel only)

    def send(self, kind: str, sender: str, receiver: str, payload: Any, now: float,
             key: Hashable | None = None) -> None:  # fmt: skip
        """Send a unicast; with a ``key`` it is reliable on a lossy channel."""
        self._seq += 1
        if self.acks and key is not None:
            self._waiting[key] = _Waiting(self._seq, kind, sender, receiver, payload,
                                          now + self.resend)  # fmt: skip
        self._transmit(self._seq, kind, sender, receiver, payload, key)

    def _transmit(self, seq, kind, sender, receiver, payload, key) -> None:
        body = (seq, key, payload)
        if self.channel.arrives_now(kind, sender, receiver, body):
            self._arrive(kind, sender, receiver, body)

    def read(self, inbox: dict[str, list[Message]], kinds: frozenset[str]) -> None:
        """Read the messages of ``kinds`` (and their acknowledgements) that waited in the
        channel, in the order of the inbox."""
        for name, msgs in inbox.items():
            for msg in msgs:
                if msg.kind in kinds or msg.kind.endswith("-ack"):
                    self._arrive(msg.kind, msg.sender, name, msg.payload)

    def _arrive(self, kind: str, sender: str, receiver: str, body: tuple) -> None:
        seq, key, payload = body
        if kind.endswith("-ack"):
            w = self._waiting.get(key)
            if w is not None and w.seq == payload:
                del self._waiting[key]
            return
        if self.acks and key is not None:
            self._ack(kind, receiver, sender, key, seq)
            if seq in self._read:
                return  # a copy sent again: read once
            self._read.add(seq)
        self.handle(kind, sender, receiver, payload)

    def _ack(self, kind: str, sender: str, receiver: str, key, seq: int) -> None:
        self._transmit(0, f"{kind}-ack", sender, receiver, seq, key)

    def resend_due(self, now: float) -> None:
        """Send again every reliable message whose acknowledgement is overdue."""
        for key, w in list(self._waiting.items()):
            if w.due <= now + 1e-9:
                self._waiting[key] = w._replace(due=now + self.resend)
                self._transmit(w.seq, w.kind, w.sender, w.receiver, w.payload, key)
