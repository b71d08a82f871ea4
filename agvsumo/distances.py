"""Route distances between stations, computed once per layout (scipy's Dijkstra).

:class:`Distances` holds the all-pairs shortest route distances and the predecessor matrix
for path reconstruction. The distance from a station *through one of its outgoing
segments* (needed by the field method, report 4.4.1 step 1) is ``length(s, n) + D[n, t]``:
an O(1) lookup, never a new search.
"""

from __future__ import annotations

import functools

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from agvsumo.layout import Layout


class Distances:
    """Shortest route distances (m) and paths between the stations of one layout."""

    def __init__(self, layout: Layout):
        self.layout = layout
        self.ids: list[str] = list(layout.stations)
        self.index: dict[str, int] = {s: i for i, s in enumerate(self.ids)}
        n = len(self.ids)
        rows, cols, vals = [], [], []
        for u, v, seg in layout.directions():
            rows.append(self.index[u])
            cols.append(self.index[v])
            vals.append(seg.length)
        graph = csr_matrix((vals, (rows, cols)), shape=(n, n))
        dist, pred = shortest_path(graph, method="D", directed=True, return_predecessors=True)
        self.matrix: np.ndarray = dist
        self._pred: np.ndarray = pred
        self.length: dict[tuple[str, str], float] = {
            (u, v): seg.length for u, v, seg in layout.directions()
        }

    def __call__(self, a: str, b: str) -> float:
        """Shortest route distance from station ``a`` to station ``b``."""
        return float(self.matrix[self.index[a], self.index[b]])

    def via(self, station: str, nxt: str, target: str) -> float:
        """Distance from ``station`` to ``target`` when leaving over the segment to ``nxt``."""
        return self.length[station, nxt] + float(self.matrix[self.index[nxt], self.index[target]])

    def path(self, a: str, b: str) -> list[str]:
        """The stations of a shortest route from ``a`` to ``b``, both included."""
        ia, ib = self.index[a], self.index[b]
        if ia == ib:
            return [a]
        out = [ib]
        while out[-1] != ia:
            prev = int(self._pred[ia, out[-1]])
            if prev < 0:
                raise ValueError(f"no route from {a!r} to {b!r}")
            out.append(prev)
        return [self.ids[i] for i in reversed(out)]

    @functools.cached_property
    def diameter(self) -> float:
        """The longest shortest route between two stations: "the full length" of a layout
        (finite: a valid layout is strongly connected)."""
        return float(self.matrix.max()) if self.matrix.size else 0.0
