"""Who is within range of a broadcast: the receivers sorted by x, each broadcast testing only
those within its range in x, never a Python loop over all pairs."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from itertools import repeat
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Receivers:
    """The agents of one kind that can receive this step, with their positions."""

    ids: tuple[str, ...]
    xy: np.ndarray  # shape (n, 2)


def reach(batches: list, receivers: Mapping[str, Receivers], columns: Callable[[tuple], dict],
          listeners: dict[str, list[str]]) -> tuple[np.ndarray, np.ndarray, list]:  # fmt: skip
    """Who hears which broadcast of ``batches``: pairs (broadcast index, receiver column)
    into the receivers of all kinds one after the other (their ``names``), the sender left
    out; by column, then by broadcast. ``columns(ids)``: each receiver's column;
    ``listeners``: of the kinds named, who listens."""
    by_kind: dict[str, list[tuple[int, Any]]] = {}  # kind -> (first index, batch)
    first = 0
    for batch in batches:
        by_kind.setdefault(batch.to, []).append((first, batch))
        first += len(batch.msgs)
    bs, cs, names = [], [], []
    for kind, group in by_kind.items():
        rec = receivers.get(kind)
        if rec is None or not rec.ids:
            continue
        if len(group) == 1:
            _, batch = group[0]
            x, y, r, senders = batch.x, batch.y, batch.radius, batch.senders
        else:
            x, y, r = (np.concatenate([getattr(bt, f) for _, bt in group])
                       for f in ("x", "y", "radius"))  # fmt: skip
            senders = [s for _, bt in group for s in bt.senders]
        col_of = columns(rec.ids)
        listening = listeners.get(kind)
        if listening is not None:
            try:
                among = np.array([col_of[name] for name in listening], np.intp)
            except KeyError as e:
                raise ValueError(f"{e.args[0]!r} listens but is no {kind} receiver") from None
        else:
            among = None
        rows, cols = within(x, y, r, rec, among)
        own = np.fromiter(map(col_of.get, senders, repeat(-1)), np.intp, len(senders))
        keep = cols != own[rows]  # the sender's own column, if it is a receiver
        if len(col_of) != len(rec.ids):  # a name twice among the receivers: compare names
            ids = np.array(rec.ids, dtype=object)
            keep = np.array(senders, dtype=object)[rows] != ids[cols]
        rows, cols = rows[keep], cols[keep]
        if len(by_kind) > 1:  # rows to indices among all broadcasts, columns among all
            offsets = np.concatenate([k + np.arange(len(bt.msgs)) for k, bt in group])
            rows, cols = offsets[rows], cols + len(names)
        bs.append(rows)
        cs.append(cols)
        names.extend(rec.ids)
    if len(bs) == 1:  # one kind of receiver (the field method's every step)
        return bs[0], cs[0], names
    if not bs:
        return np.zeros(0, np.intp), np.zeros(0, np.intp), names
    return np.concatenate(bs), np.concatenate(cs), names


def within(
    x: np.ndarray, y: np.ndarray, r: np.ndarray, rec: Receivers, among: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (broadcast row, receiver column) with a squared distance within ``r ** 2``,
    by column, then by row: the test ``dx * dx + dy * dy <= r * r`` of a full distance
    matrix, made only for the receivers whose x lies within each broadcast's range (plus a
    margin far above rounding), found in the receivers sorted by x; ``among``: the columns
    that may hear (default all)."""
    xy = rec.xy
    order, xs = sorted_x(rec, among)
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
    hit = d2 <= (r * r)[rows]  # the same arithmetic as the full matrix, pair by pair
    rows, cols = rows[hit], cols[hit]
    # rows ascend: a stable sort by column alone orders by column, then row (a radix sort
    # for fewer than 65,536 receivers)
    key = cols.astype(np.uint16) if len(xy) < 65536 else cols
    by_col = np.argsort(key, kind="stable")
    return rows[by_col], cols[by_col]


def sorted_x(rec: Receivers, among: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """The receivers' columns (those ``among``, default all) in order of x, and their x."""
    if among is None:
        order = np.argsort(rec.xy[:, 0], kind="stable")
    else:
        order = among[np.argsort(rec.xy[among, 0], kind="stable")]
    return order, rec.xy[order, 0]
