"""Route distances to the stations AGVs drive to, searched per target (scipy's Dijkstra).

Controllers and the fleet only ever ask how far it is, and which way, from *any* station to
a *target*: a pick, drop, park or charge station (bids, costs and the field method's
partial fields, report 4.4.1 step 1, read distances to pick locations; AGVs are routed to
pick, drop and park stations). So :class:`Distances` keeps one column per target: the
distances from every station to it, found by one Dijkstra search backwards from the target
(over the reversed segments), the first time that target is asked for. Memory and start-up
grow with the targets used, not with the stations squared: at 10,550 stations and 3,030
targets all columns take 256 MB and 3.4 s, spread over the run (the all-pairs tables took
1.3 GB and 13.6 s before the first step), and a short run computes only what it needs.

A route is read off a column: from a station, the next station is the first of its
successors (in name order) through which the distance to the target is exactly the
station's own (``length(s, n) + D[n, t] == D[s, t]``: the Dijkstra search that set
``D[s, t]`` added those very two numbers, so one successor always matches). Among equally
short routes this rule is ours: it depends on the layout only, not on the search's order.
The distance *through one of its outgoing segments* (the field method) is the same sum, an
O(1) lookup. Destinations that are no target (a test, a user's question) get a column of
their own too, when first asked for.

The layout's diameter (its longest shortest route, which sets the priority growth period,
report 4.3.2) is found exactly without all pairs: eccentricity bounds from forward and
backward searches (Takes and Kosters, "Determining the diameter of small world networks",
2011, for directed graphs) leave a few dozen searches to make, the rest pruned.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Sequence
from itertools import repeat

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from agvsumo.layout import Layout

BATCH = 32  # columns searched together (see Distances._fill)
_PRUNE_MARGIN = 1e-9  # relative; a searched bound may be off by rounding, never by this


class Distances:
    """Shortest route distances (m) and routes from every station to the targets."""

    def __init__(self, layout: Layout):
        self.layout = layout
        self.ids: list[str] = list(layout.stations)
        self.index: dict[str, int] = {s: i for i, s in enumerate(self.ids)}
        self.length: dict[tuple[str, str], float] = {
            (u, v): seg.length for u, v, seg in layout.directions()
        }
        kinds = (layout.picks, layout.drops, layout.parks, layout.charges)
        self.targets: list[str] = list(dict.fromkeys(s for kind in kinds for s in kind))
        self.column: dict[str, int] = {t: k for k, t in enumerate(self.targets)}
        self._graph = _graph(layout, self.index)
        self._reverse = self._graph.T.tocsr()
        # a row per target; np.empty reserves address space only, so the memory used is
        # that of the columns computed
        self._to = np.empty((len(self.targets), len(self.ids)))
        self._done: set[int] = set()

    # ------------------------------------------------------------ columns

    @property
    def searched(self) -> int:
        """How many target columns have been searched so far."""
        return len(self._done)

    @property
    def nbytes(self) -> int:
        """The memory the searched columns take."""
        return len(self._done) * len(self.ids) * self._to.itemsize

    def columns(self, stations: Iterable[str]) -> list[int]:
        """The column numbers of these destinations, a station that is no target getting
        one of its own (the table grows: rare, for questions beyond the controllers')."""
        column = self.column
        out = [column.get(s, -1) for s in stations]
        if -1 in out:
            out = [c if c >= 0 else self._add(s) for c, s in zip(out, stations, strict=True)]
        return out

    def _add(self, station: str) -> int:
        if station not in self.index:
            raise KeyError(station)
        c = self.column.get(station)
        if c is None:
            c = self.column[station] = len(self.targets)
            self.targets.append(station)
            if c >= len(self._to):  # double the rows, copying only the computed ones
                grown = np.empty((2 * len(self._to) + 1, len(self.ids)))
                done = sorted(self._done)
                grown[done] = self._to[done]
                self._to = grown
        return c

    def _fill(self, cols: Sequence[int]) -> None:
        """Search the columns not yet known, and a few more while at it: one search call
        of :data:`BATCH` columns costs half as much per column as one call per column at
        2,060 stations (scipy checks the graph on every call), the same at 10,550."""
        missing = {c for c in cols if c not in self._done}
        if missing:
            more = (c for c in range(len(self.targets)) if c not in self._done)
            while len(missing) < BATCH:
                c = next(more, None)
                if c is None:
                    break
                missing.add(c)
            missing = sorted(missing)
            sources = [self.index[self.targets[c]] for c in missing]
            self._to[missing] = dijkstra(self._reverse, indices=sources)
            self._done.update(missing)

    def to(self, target: str) -> np.ndarray:
        """The distances from every station (in :attr:`ids` order) to ``target``, read-only."""
        c = self.column.get(target)
        if c is None:
            c = self._add(target)
        if c not in self._done:
            self._fill((c,))
        out = self._to[c]
        out.flags.writeable = False
        return out

    def table(self, stations: Sequence[int], cols: Sequence[int]) -> np.ndarray:
        """Distances from the stations with these indices (rows) to the targets of these
        :attr:`column` numbers (columns), a new array."""
        self._fill(cols)
        return self._to[np.ix_(cols, stations)].T

    # ------------------------------------------------------------ questions

    def __call__(self, a: str, b: str) -> float:
        """Shortest route distance from station ``a`` to station ``b``."""
        return float(self.to(b)[self.index[a]])

    def row(self, a: str, cols: list[int]) -> list[float]:
        """Distances from station ``a`` to the targets of these :attr:`column` numbers."""
        if len(self._done) < len(self.targets):
            self._fill(cols)
        i = self.index[a]
        if len(cols) > 8:  # numpy pays off for many columns, Python for a few
            return self._to[cols, i].tolist()
        return list(map(self._to.item, cols, repeat(i, len(cols))))

    def via(self, station: str, nxt: str, target: str) -> float:
        """Distance from ``station`` to ``target`` when leaving over the segment to ``nxt``."""
        return self.length[station, nxt] + float(self.to(target)[self.index[nxt]])

    def path(self, a: str, b: str) -> list[str]:
        """The stations of a shortest route from ``a`` to ``b``, both included (the module
        doc says which of equally short routes)."""
        col, out_edges = self.to(b), self._out_edges
        here, goal = self.index[a], self.index[b]
        if not np.isfinite(col[here]):
            raise ValueError(f"no route from {a!r} to {b!r}")
        d = col.item
        route = [here]
        while here != goal:
            left = d(here)
            for nxt, metres in out_edges[here]:
                if metres + d(nxt) == left:
                    break
            else:  # cannot happen: the search set ``left`` from one of these sums
                raise RuntimeError(f"no shortest next station from {self.ids[here]!r}")
            here = nxt
            route.append(here)
        ids = self.ids
        return [ids[i] for i in route]

    @functools.cached_property
    def _out_edges(self) -> list[tuple[tuple[int, float], ...]]:
        """Each station's (next station, segment length) pairs, by index, in name order."""
        index, length = self.index, self.length
        return [tuple((index[n], length[s, n]) for n in self.successors[s]) for s in self.ids]

    @functools.cached_property
    def successors(self) -> dict[str, tuple[str, ...]]:
        """Each station's next stations (the directions leaving it), in name order."""
        graph = self.layout.graph
        return {s: tuple(sorted(graph.successors(s))) for s in self.ids}

    @functools.cached_property
    def diameter(self) -> float:
        """The longest shortest route between two stations: "the full length" of a layout
        (finite: a valid layout is strongly connected)."""
        return diameter(self._graph)


def _graph(layout: Layout, index: dict[str, int]) -> csr_matrix:
    rows, cols, vals = [], [], []
    for u, v, seg in layout.directions():
        rows.append(index[u])
        cols.append(index[v])
        vals.append(seg.length)
    n = len(index)
    return csr_matrix((vals, (rows, cols)), shape=(n, n))


def diameter(graph: csr_matrix) -> float:
    """The largest eccentricity ``max_v max_u d(v, u)`` of a directed graph, exactly: the
    largest of the forward searches made (the same floats a search from every station
    gives). A search from ``v`` (eccentricity ``e``) and one backwards to it bound every
    ``u``: ``ecc(u) <= d(u, v) + e`` and ``ecc(u) >= max(d(u, v), e - d(v, u))``; stations
    whose upper bound is below the best found are never searched. The next search starts
    in turn at the largest upper and the largest lower bound."""
    n = graph.shape[0]
    if n == 0:
        return 0.0
    reverse = graph.T.tocsr()
    upper, lower = np.full(n, np.inf), np.zeros(n)
    open_ = np.ones(n, dtype=bool)
    best, v, turn = 0.0, 0, 0
    while True:
        forward = dijkstra(graph, indices=v)
        ecc = float(forward.max())
        if not np.isfinite(ecc):
            return ecc  # not strongly connected
        best = max(best, ecc)
        open_[v] = False
        backward = dijkstra(reverse, indices=v)
        np.minimum(upper, backward + ecc, out=upper)
        np.maximum(lower, np.maximum(backward, ecc - forward), out=lower)
        open_ &= upper >= best * (1 - _PRUNE_MARGIN)
        live = np.flatnonzero(open_)
        if not live.size:
            return best
        turn += 1
        bound = upper if turn % 2 else lower
        v = int(live[np.argmax(bound[live])])
