"""Messages between agents (report 4.3.1, 4.5): range-limited broadcasts and unicasts.

Agents only append to an outbox during a step; :meth:`Channel.end_step` delivers at the end
of the step, so what is sent in step *t* is read in step *t + 1* whatever order the agents
ran in. A broadcast reaches every receiver of its kind whose straight-line distance from the
sender's position is within the range (``inf``: everyone). Every transmission and every
delivery is counted, by message kind.

Options (default off, seeded by the run's generator): a loss probability per delivery and
a delay of whole steps before delivery. Range filtering is vectorised and spatially indexed
(:func:`_within`: the receivers sorted by x, each broadcast tests only those within its range
in x), never a Python loop over all pairs.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from itertools import repeat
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
        self._ids: tuple[str, ...] | None = None  # receivers of the last _columns()
        self._col_of: dict[str, int] = {}
        self._transmitted: Counter[str] = Counter()
        self._counted = 0  # broadcasts of this step already in _transmitted
        self.delivered: Counter[str] = Counter()
        self.lost: Counter[str] = Counter()

    def broadcast(self, msg: Message, to: str, x: float, y: float, radius: float) -> None:
        """Send ``msg`` to every agent of kind ``to`` within ``radius`` m of (x, y)."""
        self._broadcasts.append((msg, to, x, y, radius))  # counted when next asked

    def unicast(self, msg: Message) -> None:
        """Send ``msg`` to ``msg.receiver`` (regardless of distance)."""
        if msg.receiver is None:
            raise ValueError("a unicast needs a receiver")
        self._unicasts.append(msg)
        self._transmitted[msg.kind] += 1

    def record(self, kind: str, transmitted: int, delivered: int) -> None:
        """Count messages of a protocol that runs to completion within one step (CNET)."""
        self._transmitted[kind] += transmitted
        self.delivered[kind] += delivered

    @property
    def transmitted(self) -> Counter[str]:
        """Transmissions by message kind (a broadcast counts once)."""
        self._count_broadcasts()
        return self._transmitted

    def _count_broadcasts(self) -> None:
        sent = self._broadcasts
        if self._counted < len(sent):
            self._transmitted.update([b[0].kind for b in sent[self._counted :]])
            self._counted = len(sent)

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
        direct = self.loss == 0.0 and self.delay == 0
        if self._broadcasts:
            if callable(receivers):
                receivers = receivers()
            b, c, names = self._reach(receivers)
            msgs = [sent[0] for sent in self._broadcasts]
            if direct and len(set(names)) == len(names):
                self._deliver(out, msgs, b, c, names)
            else:  # one by one, in the order the broadcasts were sent
                order = np.argsort(b, kind="stable")
                for k, col in zip(b[order].tolist(), c[order].tolist(), strict=True):
                    msg, name = msgs[k], names[col]
                    if direct:
                        out.setdefault(name, []).append(msg)
                        self.delivered[msg.kind] += 1
                    else:
                        self._enqueue(name, msg)
        for msg in self._unicasts:
            if direct:
                out.setdefault(msg.receiver, []).append(msg)
                self.delivered[msg.kind] += 1
            else:
                self._enqueue(msg.receiver, msg)
        self._count_broadcasts()  # before they go
        self._broadcasts.clear()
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
        """Who hears which broadcast: pairs (broadcast index, receiver column) into the
        receivers of all kinds one after the other (their ``names``), the sender left out;
        for each kind in the order of the broadcasts, by broadcast, then by column."""
        msgs, tos, xs, ys, radii = zip(*self._broadcasts, strict=True)
        by_kind: dict[str, list[int]] = {}
        if len(set(tos)) == 1:  # all to one kind of receiver
            by_kind[tos[0]] = list(range(len(tos)))
        else:
            for i, to in enumerate(tos):
                by_kind.setdefault(to, []).append(i)
        x, y, r = np.array(xs, float), np.array(ys, float), np.array(radii, float)
        r2 = r**2
        senders = [m.sender for m in msgs]
        bs, cs, names = [], [], []
        for kind, idx in by_kind.items():
            rec = receivers.get(kind)
            if rec is None or not rec.ids:
                continue
            if len(idx) == len(tos):  # every broadcast: no need to pick them out
                ix = None
                rows, cols = _within(x, y, r2, r, rec)
            else:
                ix = np.array(idx, dtype=np.intp)
                rows, cols = _within(x[ix], y[ix], r2[ix], r[ix], rec)
            col_of = self._columns(rec.ids)
            own = np.fromiter(map(col_of.get, [senders[i] for i in idx], repeat(-1)), np.intp)
            keep = cols != own[rows]  # the sender's own column, if it is a receiver
            if len(col_of) != len(rec.ids):  # a name twice among the receivers: compare names
                ids = np.array(rec.ids, dtype=object)
                keep = np.array([senders[i] for i in idx], dtype=object)[rows] != ids[cols]
            bs.append(rows[keep] if ix is None else ix[rows[keep]])
            cs.append(cols[keep] + len(names))
            names.extend(rec.ids)
        if not bs:
            return np.zeros(0, np.intp), np.zeros(0, np.intp), names
        return np.concatenate(bs), np.concatenate(cs), names

    def _columns(self, ids: tuple[str, ...]) -> dict[str, int]:
        """Each receiver's column; kept while the same ids come (the fleet's every step)."""
        if self._ids is not ids:
            self._ids, self._col_of = ids, {name: k for k, name in enumerate(ids)}
        return self._col_of

    def _deliver(self, out: dict, msgs: list[Message], b: np.ndarray, c: np.ndarray,
                 names: list[str]) -> None:  # fmt: skip
        """Put each pair's message in its receiver's inbox, all at once: by receiver, in
        the order of their first message, each list in broadcast order (as one by one)."""
        if not b.size:
            return
        order = np.lexsort((b, c))
        b, c = b[order], c[order]
        starts = np.flatnonzero(c[1:] != c[:-1]) + 1
        starts = np.concatenate(([0], starts))
        groups = np.lexsort((c[starts], b[starts])).tolist()  # by first message, then column
        cl = c.tolist()
        sent = [msgs[k] for k in b.tolist()]  # by receiver, then broadcast
        bounds = [*starts.tolist(), len(cl)]
        for g in groups:
            s = bounds[g]
            out[names[cl[s]]] = sent[s : bounds[g + 1]]
        code: dict[str, int] = {}  # each kind's number, in order of first broadcast
        kinds = np.fromiter((code.setdefault(m.kind, len(code)) for m in msgs), np.intp, len(msgs))
        delivered = self.delivered
        for kind, n in zip(code, np.bincount(kinds[b], minlength=len(code)).tolist(), strict=True):
            if n:
                delivered[kind] += n

    def _enqueue(self, receiver: str, msg: Message) -> None:
        if self.loss > 0.0 and self.rng.random() < self.loss:
            self.lost[msg.kind] += 1
            return
        self._pending[self._step + self.delay].setdefault(receiver, []).append(msg)


def _within(
    x: np.ndarray, y: np.ndarray, r2: np.ndarray, r: np.ndarray, rec: Receivers
) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (broadcast row, receiver column) with a squared distance within ``r2``, by row,
    then by column: the test ``dx * dx + dy * dy <= r2`` of a full distance matrix, made
    only for the receivers whose x lies within each broadcast's range (plus a margin far
    above rounding), found in the receivers sorted by x."""
    xy = rec.xy
    order, xs = _sorted_x(rec)
    pad = 1e-6 + 1e-9 * r  # never excludes a pair within range
    lo = np.searchsorted(xs, x - r - pad, "left")  # an infinite range: every receiver
    hi = np.searchsorted(xs, x + r + pad, "right")
    counts = hi - lo
    total = int(counts.sum())
    if not total:
        return np.zeros(0, np.intp), np.zeros(0, np.intp)
    rows = np.repeat(np.arange(len(x)), counts)
    starts = np.cumsum(counts) - counts
    cols = order[np.arange(total) - np.repeat(starts - lo, counts)]
    d2 = x[rows] - xy[cols, 0]
    d2 *= d2
    dy = y[rows] - xy[cols, 1]
    dy *= dy
    d2 += dy
    hit = d2 <= r2[rows]  # the same arithmetic as the full matrix, pair by pair
    key = np.sort(rows[hit] * len(xy) + cols[hit])
    return np.divmod(key, len(xy))


def _sorted_x(rec: Receivers) -> tuple[np.ndarray, np.ndarray]:
    """The receivers' columns in order of x, and their x in that order."""
    order = np.argsort(rec.xy[:, 0], kind="stable")
    return order, rec.xy[order, 0]
