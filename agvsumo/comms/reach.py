"""Who is within range of a broadcast: the receivers sorted by x, each broadcast testing only
those within its range in x, never a Python loop over all pairs."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from agvsumo.comms.channel import Receivers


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
