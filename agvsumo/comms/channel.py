"""Messages between agents (report 4.3.1, 4.5): range-limited broadcasts and unicasts.

Agents only append to an outbox during a step; :meth:`Channel.end_step` delivers at the end
of the step, so what is sent in step *t* is read in step *t + 1* whatever order the agents
ran in. A broadcast reaches every receiver of its kind whose straight-line distance from the
sender's position is within the range (``inf``: everyone) and that listens: all of them,
unless :meth:`Channel.listen_only` named who listens this step (the field method's AGVs do
not while they carry, report 4.3.5). Who hears a message is settled when it is sent. Every
transmission and every delivery is counted, by message kind.

Protocols whose rounds complete within a step (CNET's auction, a server's orders) send with
:meth:`Channel.send_now`: read at once on a perfect channel.

Options (default off, seeded by the run's generator): a loss probability per delivery, a
delay of whole steps, and a capacity (:class:`~agvsumo.comms.airtime.Airtime`) for which
messages wait and beyond which they are dropped; docs/channel.md. Range filtering is
vectorised and spatially indexed (:mod:`agvsumo.comms.reach`), never a Python loop over
all pairs.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable, Mapping, Sequence
from itertools import accumulate
from typing import Any, NamedTuple

import numpy as np

from agvsumo.comms.airtime import Airtime
from agvsumo.comms.reach import Receivers, reach


class Message(NamedTuple):
    """One message (immutable); ``receiver`` is None for a broadcast."""

    kind: str
    sender: str
    payload: Any
    receiver: str | None = None


class _Batch(NamedTuple):
    """Broadcasts sent one after the other to one kind of receiver."""

    kind: str | None  # the kind of all its messages, or None: see ``msgs``
    msgs: list[Message]
    senders: list[str]
    to: str
    x: np.ndarray
    y: np.ndarray
    radius: np.ndarray


class Channel:
    """Collects messages during a step and delivers them at its end."""

    def __init__(self, rng: np.random.Generator | None = None, loss: float = 0.0, delay: int = 0,
                 airtime: Airtime | None = None,
                 locate: Callable[[str], tuple[float, float] | None] | None = None):  # fmt: skip
        if not 0.0 <= loss <= 1.0:
            raise ValueError(f"loss probability {loss!r} must lie in [0, 1]")
        if delay < 0 or int(delay) != delay:
            raise ValueError(f"delay {delay!r} must be a whole number of steps >= 0")
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.loss = loss
        self.delay = int(delay)
        self.airtime = airtime
        #: where an agent is (x, y), or None (the server, on the wired side): what the
        #: airtime's radio cells need (default: nobody is anywhere, one medium)
        self.locate = locate if locate is not None else (lambda name: None)
        self._singles: list[tuple[Message, str, float, float, float]] = []  # not yet batched
        self._batches: list[_Batch] = []  # this step's broadcasts, in the order sent
        self._unicasts: list[Message] = []
        self._listeners: dict[str, list[str]] = {}  # kind -> who listens, this step
        self._pending: dict[int, dict[str, list[Message]]] = defaultdict(dict)
        self._step = 0
        self._ids: tuple[str, ...] | None = None  # receivers of the last _columns()
        self._col_of: dict[str, int] = {}
        self._transmitted: Counter[str] = Counter()
        self._counted = 0  # batches of this step already in _transmitted
        self.delivered: Counter[str] = Counter()
        self.lost: Counter[str] = Counter()

    def broadcast(self, msg: Message, to: str, x: float, y: float, radius: float) -> None:
        """Send ``msg`` to every agent of kind ``to`` within ``radius`` m of (x, y)."""
        self._singles.append((msg, to, x, y, radius))  # counted when next asked

    def broadcast_each(self, kind: str, senders: list[str], payloads: list, to: str,
                       x, y, radius) -> None:  # fmt: skip
        """A broadcast of ``kind`` from each sender in turn, with its payload, from its
        position (``x[k]``, ``y[k]``), within ``radius`` (one number, or one per sender):
        the same as calling :meth:`broadcast` for each, at a fraction of the cost. The
        channel keeps ``senders`` until the step ends: not to be changed before."""
        if not senders:
            return
        self._batch_singles()
        new = tuple.__new__  # Message(...) without the Python-level __new__
        msgs = [new(Message, (kind, s, p, None)) for s, p in zip(senders, payloads, strict=True)]
        x, y = np.asarray(x, float), np.asarray(y, float)
        if isinstance(radius, (int, float)):
            r = np.full(len(x), float(radius))
        else:
            r = np.asarray(radius, float)
        if not len(x) == len(y) == len(r) == len(msgs):
            raise ValueError(f"{len(msgs)} senders, but {len(x)} x, {len(y)} y, {len(r)} ranges")
        self._batches.append(_Batch(kind, msgs, senders, to, x, y, r))

    def _batch_singles(self) -> None:
        """Turn the single broadcasts sent since the last batch into batches (one per run
        of the same kind of receiver), keeping their order."""
        singles = self._singles
        if not singles:
            return
        start = 0
        for k in range(1, len(singles) + 1):
            if k == len(singles) or singles[k][1] != singles[start][1]:
                msgs, tos, xs, ys, radii = zip(*singles[start:k], strict=True)
                self._batches.append(
                    _Batch(None, list(msgs), [m.sender for m in msgs], tos[0],
                           np.array(xs, float), np.array(ys, float), np.array(radii, float))
                )  # fmt: skip
                start = k
        singles.clear()

    def listen_only(self, kind: str, ids: list[str]) -> None:
        """This step, of the receivers of ``kind``, only these hear broadcasts."""
        self._listeners[kind] = ids

    def unicast(self, msg: Message) -> None:
        """Send ``msg`` to ``msg.receiver`` (regardless of distance)."""
        if msg.receiver is None:
            raise ValueError("a unicast needs a receiver")
        self._unicasts.append(msg)
        self._transmitted[msg.kind] += 1

    def unicast_each(self, kind: str, senders: list[str], payloads: list,
                     receivers: list[str]) -> None:  # fmt: skip
        """A unicast of ``kind`` from each sender, with its payload, to its receiver: the
        same as calling :meth:`unicast` for each, at a fraction of the cost."""
        if not senders:
            return
        new = tuple.__new__  # Message(...) without the Python-level __new__
        self._unicasts.extend(
            new(Message, (kind, s, p, r))
            for s, p, r in zip(senders, payloads, receivers, strict=True)
        )
        self._transmitted[kind] += len(senders)

    @property
    def lossy(self) -> bool:
        """A message may never arrive: lost (``loss``) or dropped for want of airtime."""
        return self.loss > 0.0 or self.airtime is not None

    @property
    def perfect(self) -> bool:
        """Nothing is lost, delayed or short of airtime: every message sent now is read now."""
        return self.loss == 0.0 and self.delay == 0 and self.airtime is None

    def send_now(self, kind: str, sender: str, receivers: Sequence[str], payload: Any = None,
                 broadcast: bool = False) -> np.ndarray | None:  # fmt: skip
        """A message read in the step it is sent: the rounds of a protocol such as CNET's
        auction, which the report's simulator completed within a step (6.2.1). A broadcast
        (one transmission) or one unicast per receiver (each a transmission).

        Returns None if every receiver got it now, else which of them did (a bool per
        receiver): the others read it in their inbox ``delay`` steps later, or never (lost).
        """
        n = len(receivers)
        self._transmitted[kind] += 1 if broadcast else n
        if self.perfect:
            self.delivered[kind] += n
            return None
        if broadcast:
            late = np.full(n, self._on_air(kind, sender), np.intp)
        else:
            late = np.array([self._on_air(kind, sender, r) for r in receivers], np.intp)
        return self._route_now(kind, late, lambda k: Message(kind, sender, payload, receivers[k]))

    def arrives_now(self, kind: str, sender: str, receiver: str, payload: Any = None) -> bool:
        """One unicast sent with :meth:`send_now`: whether it was read at once."""
        got = self.send_now(kind, sender, (receiver,), payload)
        return got is None or bool(got[0])

    def send_each_now(self, kind: str, senders: Sequence[str], receiver: str,
                      payload_of: Callable[[int], Any]) -> np.ndarray | None:  # fmt: skip
        """A unicast from each sender to ``receiver``, read in the step it is sent, as
        :meth:`send_now`; ``payload_of(k)``: the payload of the ``k``-th sender's message,
        asked for only when the message must wait in the channel."""
        n = len(senders)
        self._transmitted[kind] += n
        if self.perfect:
            self.delivered[kind] += n
            return None
        late = np.array([self._on_air(kind, s, receiver) for s in senders], np.intp)
        return self._route_now(
            kind, late, lambda k: Message(kind, senders[k], payload_of(k), receiver)
        )

    def _route_now(self, kind: str, late: np.ndarray,
                   message: Callable[[int], Message]) -> np.ndarray:  # fmt: skip
        """Which of the deliveries sent now (``late``: see :meth:`_fates`) are read now;
        ``message(k)``, built only for those that must wait, goes into the inbox later."""
        now, gone = self._fates(kind, late)
        for k in np.flatnonzero(~now & ~gone).tolist():
            msg = message(k)
            self._later(msg.receiver, msg, late[k])
        return now

    def round_trip(self, step_length: float) -> float:
        """Seconds a reply to a message read now takes at the least: twice the delay."""
        return 2 * self.delay * step_length

    def _fates(self, kind: str, late: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Of deliveries sent now, ``late``: the whole steps each waits for airtime
        (:data:`DROPPED`: none): which arrive now (counted as delivered) and which never
        (lost, counted, or dropped); the rest arrive after the delay and the wait."""
        n = len(late)
        dropped = late == DROPPED
        lost = self.rng.random(n) < self.loss if self.loss > 0.0 else np.zeros(n, bool)
        lost &= ~dropped
        self.lost[kind] += int(lost.sum())
        gone = lost | dropped
        now = ~gone & (late == 0) if self.delay == 0 else np.zeros(n, bool)
        self.delivered[kind] += int(now.sum())
        return now, gone

    def _later(self, receiver: str, msg: Message, extra: int = 0) -> None:
        """Into the inbox ``delay + extra`` steps after this one's (end_step of step
        ``t + delay + extra - 1`` delivers it; this step is ``t``)."""
        self._pending[self._step + self.delay + extra - 1].setdefault(receiver, []).append(msg)

    @property
    def transmitted(self) -> Counter[str]:
        """Transmissions by message kind (a broadcast counts once)."""
        self._count_broadcasts()
        return self._transmitted

    def _count_broadcasts(self) -> None:
        self._batch_singles()
        for batch in self._batches[self._counted :]:
            if batch.kind is None:
                self._transmitted.update([m.kind for m in batch.msgs])
            else:
                self._transmitted[batch.kind] += len(batch.msgs)
        self._counted = len(self._batches)

    @property
    def total_transmitted(self) -> int:
        return sum(self.transmitted.values())

    @property
    def total_delivered(self) -> int:
        return sum(self.delivered.values())

    def end_step(
        self, receivers: Mapping[str, Receivers] | Callable[[], Mapping[str, Receivers]]
    ) -> dict[str, list[Message]]:
        """Deliver this step's messages (or those whose delay ends now).

        ``receivers`` (anything with ``get(kind)``) may be a function, called only when
        there is a broadcast to place.
        Returns the inbox of every agent that receives something, keyed by agent id (in
        the order of the first message each receives); messages keep the order they were
        sent in.
        """
        out: dict[str, list[Message]] = {}
        direct = self.perfect
        self._count_broadcasts()  # before they go
        if self._batches:
            if callable(receivers):
                receivers = receivers()
            b, c, names = self._reach(receivers)
            msgs = [m for batch in self._batches for m in batch.msgs]
            if direct and len(set(names)) == len(names):
                self._deliver(out, msgs, b, c, names)
            else:  # one by one, in the order the broadcasts were sent
                late = self._broadcasts_on_air(msgs)
                order = np.argsort(b, kind="stable")
                for k, col in zip(b[order].tolist(), c[order].tolist(), strict=True):
                    msg, name = msgs[k], names[col]
                    if direct:
                        out.setdefault(name, []).append(msg)
                        self.delivered[msg.kind] += 1
                    elif late[k] != DROPPED:
                        self._enqueue(name, msg, late[k])
        if direct:
            for msg in self._unicasts:
                out.setdefault(msg.receiver, []).append(msg)
            self.delivered.update([msg.kind for msg in self._unicasts])
        else:
            for msg in self._unicasts:
                extra = self._on_air(msg.kind, msg.sender, msg.receiver)
                if extra != DROPPED:
                    self._enqueue(msg.receiver, msg, extra)
        self._batches.clear()
        self._listeners.clear()
        self._counted = 0
        self._unicasts.clear()
        due = self._pending.pop(self._step, {})
        self._step += 1
        for name, msgs in due.items():
            out.setdefault(name, []).extend(msgs)
            for msg in msgs:
                self.delivered[msg.kind] += 1
        return out

    def _reach(self, receivers: Mapping[str, Receivers]) -> tuple[np.ndarray, np.ndarray, list]:
        """Who hears which of this step's broadcasts (:func:`~agvsumo.comms.reach.reach`)."""
        return reach(self._batches, receivers, self._columns, self._listeners)

    def _columns(self, ids: tuple[str, ...]) -> dict[str, int]:
        """Each receiver's column; kept while the same ids come (the fleet's every step)."""
        if self._ids is not ids:
            self._ids, self._col_of = ids, {name: k for k, name in enumerate(ids)}
        return self._col_of

    def _deliver(self, out: dict, msgs: list[Message], b: np.ndarray, c: np.ndarray,
                 names: list[str]) -> None:  # fmt: skip
        """Put each pair's message in its receiver's inbox, all at once: by receiver, in
        the order of their first message, each list in broadcast order (as one by one).
        The pairs come by column, then by broadcast."""
        if not b.size:
            return
        edges = np.flatnonzero(np.concatenate(([True], c[1:] != c[:-1], [True])))
        starts, ends = edges[:-1], edges[1:]  # of each receiver's pairs
        # by first message, then column (columns ascend already: a stable sort keeps them)
        groups = np.argsort(b[starts], kind="stable")
        sent = [msgs[k] for k in b.tolist()]  # by receiver, then broadcast
        first = starts[groups]
        for col, s, e in zip(c[first].tolist(), first.tolist(), ends[groups].tolist(),
                             strict=True):  # fmt: skip
            out[names[col]] = sent[s:e]
        self._count_delivered(np.bincount(b, minlength=len(msgs)))

    def _count_delivered(self, per_msg: np.ndarray) -> None:
        """Count deliveries by kind, ``per_msg``: of each of this step's broadcasts."""
        starts = list(accumulate((len(batch.msgs) for batch in self._batches[:-1]), initial=0))
        delivered = self.delivered
        for batch, n, k in zip(self._batches, np.add.reduceat(per_msg, starts).tolist(), starts,
                               strict=True):  # fmt: skip
            if batch.kind is None:  # single broadcasts, of any kinds
                for m, count in zip(batch.msgs, per_msg[k : k + len(batch.msgs)].tolist(),
                                    strict=True):  # fmt: skip
                    if count:
                        delivered[m.kind] += count
            elif n:
                delivered[batch.kind] += n

    def _enqueue(self, receiver: str, msg: Message, extra: int = 0) -> None:
        if self.loss > 0.0 and self.rng.random() < self.loss:
            self.lost[msg.kind] += 1
            return
        self._pending[self._step + self.delay + extra].setdefault(receiver, []).append(msg)

    # ------------------------------------------------------------ airtime

    def _on_air(self, kind: str, sender: str, receiver: str | None = None) -> int:
        """Steps one transmission arrives late for want of airtime (or :data:`DROPPED`)."""
        if self.airtime is None:
            return 0
        xy = None
        if self.airtime.cell:
            xy = self.locate(sender)
            if xy is None and receiver is not None:
                xy = self.locate(receiver)  # the access point in the receiver's cell sends
        return _late(self.airtime.admit(kind, self._step, xy))

    def _broadcasts_on_air(self, msgs: list[Message]) -> list[int]:
        """The lateness of each of this step's broadcasts (one transmission each)."""
        if self.airtime is None:
            return [0] * len(msgs)
        xs = np.concatenate([batch.x for batch in self._batches]).tolist()
        ys = np.concatenate([batch.y for batch in self._batches]).tolist()
        return [
            _late(self.airtime.admit(m.kind, self._step, (x, y)))
            for m, x, y in zip(msgs, xs, ys, strict=True)
        ]


#: The lateness of a message dropped for want of airtime.
DROPPED = -1


def _late(steps: int | None) -> int:
    """:meth:`Airtime.admit`'s answer as a lateness (None: :data:`DROPPED`)."""
    return DROPPED if steps is None else steps
