"""Route distances between stations, computed once per layout (scipy's Dijkstra).

:class:`Distances` holds the all-pairs shortest route distances and the predecessor matrix
for path reconstruction. The distance from a station *through one of its outgoing
segments* (needed by the field method, report 4.4.1 step 1) is ``length(s, n) + D[n, t]``:
an O(1) lookup, never a new search.
"""

from __future__ import annotations

import functools
import hashlib
import os
import tempfile
from itertools import repeat
from pathlib import Path

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from agvsumo.layout import Layout, layout_to_xml

CACHE_VERSION = 2  # 2: two .npy files, mapped into memory instead of read (was one .npz)


def cache_dir() -> Path:
    """Where distance tables are kept between runs: ``$XDG_CACHE_HOME/agvsumo`` (default
    ``~/.cache/agvsumo``). Entries are keyed by a hash of the layout, so a changed layout
    never meets a stale table."""
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "agvsumo"


class Distances:
    """Shortest route distances (m) and paths between the stations of one layout.

    The tables are computed once per layout and kept in :func:`cache_dir`, so runs of one
    scenario (a batch, a benchmark) share them; ``cache=False`` always computes.
    """

    def __init__(self, layout: Layout, cache: bool = True):
        self.layout = layout
        self.ids: list[str] = list(layout.stations)
        self.index: dict[str, int] = {s: i for i, s in enumerate(self.ids)}
        path = cache_dir() / f"distances-{_layout_key(layout)}" if cache else None
        tables = _load(path, len(self.ids)) if path is not None else None
        if tables is None:
            tables = self._compute()
            if path is not None:
                _store(path, tables)
        self.matrix: np.ndarray = tables[0]
        self._pred: np.ndarray = tables[1]
        self.length: dict[tuple[str, str], float] = {
            (u, v): seg.length for u, v, seg in layout.directions()
        }

    def _compute(self) -> tuple[np.ndarray, np.ndarray]:
        n = len(self.ids)
        rows, cols, vals = [], [], []
        for u, v, seg in self.layout.directions():
            rows.append(self.index[u])
            cols.append(self.index[v])
            vals.append(seg.length)
        graph = csr_matrix((vals, (rows, cols)), shape=(n, n))
        dist, pred = shortest_path(graph, method="D", directed=True, return_predecessors=True)
        return dist, pred.astype(np.int32)

    def __call__(self, a: str, b: str) -> float:
        """Shortest route distance from station ``a`` to station ``b``."""
        return self.matrix.item(self.index[a], self.index[b])

    def row(self, a: str, columns: list[int]) -> list[float]:
        """Distances from station ``a`` to the stations with these indices (as floats)."""
        if len(columns) > 8:  # numpy pays off for many columns, Python for a few
            return self.matrix[self.index[a]][columns].tolist()
        return list(map(self.matrix.item, repeat(self.index[a], len(columns)), columns))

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
    def successors(self) -> dict[str, tuple[str, ...]]:
        """Each station's next stations (the directions leaving it), in name order."""
        graph = self.layout.graph
        return {s: tuple(sorted(graph.successors(s))) for s in self.ids}

    @functools.cached_property
    def diameter(self) -> float:
        """The longest shortest route between two stations: "the full length" of a layout
        (finite: a valid layout is strongly connected)."""
        return float(self.matrix.max()) if self.matrix.size else 0.0


def _layout_key(layout: Layout) -> str:
    return hashlib.sha256(layout_to_xml(layout) + f"v{CACHE_VERSION}".encode()).hexdigest()[:32]


def _files(base: Path) -> tuple[Path, Path]:
    return base.with_name(base.name + ".dist.npy"), base.with_name(base.name + ".pred.npy")


def _load(base: Path, n: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The cached tables, mapped read-only into memory: a run reads only the rows it
    needs, from the page cache the runs of a batch share, instead of 50 MB for a
    2,000-station layout at every start."""
    try:
        dist, pred = (np.asarray(np.load(f, mmap_mode="r")) for f in _files(base))
    except (OSError, ValueError, EOFError):
        return None  # absent or unreadable: compute again
    if dist.shape != (n, n) or pred.shape != (n, n):
        return None
    return dist, pred


def _store(base: Path, tables: tuple[np.ndarray, np.ndarray]) -> None:
    """Write atomically; a cache that cannot be written is simply not kept."""
    try:
        base.parent.mkdir(parents=True, exist_ok=True)
        for f, table in zip(_files(base), tables, strict=True):
            with tempfile.NamedTemporaryFile(dir=base.parent, suffix=".npy", delete=False) as fh:
                np.save(fh, table)
            os.replace(fh.name, f)
    except OSError:
        pass
