"""Layouts for the traffic rules' tests: loops with a corridor, and random layouts.

* :func:`loops_and_corridor` -- two one-way loops joined by a bidirectional corridor, every
  pick and drop location on a two-station dead-end spur;
* :func:`random_layout` -- a random valid layout (one or two one-way rings, some
  bidirectional ring segments, cross aisles one-way or bidirectional, dead-end spurs of 1-4
  stations, some branching, single-station spurs off one-way aisles, a corridor between
  two rings, blocks), from any source of integers: a seeded numpy generator
  (:func:`rng_chooser`) or hypothesis's ``draw`` (so a failing layout shrinks to a small one).

Every generator returns a :class:`~agvsumo.layout.Layout` that passes validation.
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import pairwise

import numpy as np

from agvsumo.layout import Block, Layout, Segment, Station

#: ``choose(lo, hi)``: an integer in ``lo..hi`` (both included); ``lo`` is the simple case
Chooser = Callable[[int, int], int]

STEP = 8.0  # m between ring and aisle stations
SPUR_STEP = 6.0  # m between the stations of a spur


def rng_chooser(rng: np.random.Generator) -> Chooser:
    """A :data:`Chooser` drawing from a seeded numpy generator."""
    return lambda lo, hi: int(rng.integers(lo, hi + 1))


def loops_and_corridor() -> Layout:
    """Two one-way loops (12 stations each) joined by a bidirectional corridor of three
    segments; 14 two-station dead-end spurs ``loop station <-> pick <-> drop`` (both
    segments bidirectional) off the loops' outer sides; 54 stations. Two loop stations are
    park stations."""
    b = _Builder()
    left = b.ring(0.0, 0.0, 4, 2, "L")
    right = b.ring(8 * STEP, 0.0, 4, 2, "R")
    for u, v in left.segments() + right.segments():
        b.segment(u, v)
    b.corridor(left.side("e")[1], right.side("w")[1], 3, two_tracks=False)
    n = 0
    for ring, sides in ((left, "nsw"), (right, "nse")):
        for side in sides:
            for sid in ring.side(side)[1:-1]:
                n += 1
                b.spur(sid, ring.outward(side), 2, types=[{"pick"}, {"drop"}], name=f"x{n}")
    b.types(left.stations[0], "park")
    b.types(right.stations[0], "park")
    return b.build("loops")


def random_layout(choose: Chooser, name: str = "random") -> Layout:
    """A random valid layout drawn with ``choose`` (see the module docstring).

    Drawing ``lo`` everywhere gives the simplest layout, a single one-way ring of six
    stations with one pick and one drop location, so hypothesis shrinks failures toward
    small layouts."""
    b = _Builder()
    rings = [b.ring(0.0, 0.0, choose(2, 5), choose(1, 3), "a")]
    if choose(0, 2) == 2:  # a second ring, joined by a corridor
        first = rings[0]
        east = first.side("e")
        mouth = east[choose(0, len(east) - 1)]
        length = choose(1, 3)
        cols, height = choose(2, 4), choose(1, 3)
        west_k = choose(0, height)
        x0 = first.x0 + first.cols * STEP + length * STEP
        y0 = b.stations[mouth].y - (height - west_k) * STEP
        second = b.ring(x0, y0, cols, height, "b")
        rings.append(second)
        b.corridor(mouth, second.side("w")[height - west_k], length, two_tracks=choose(0, 3) == 3)
    for ring in rings:
        for u, v in ring.segments():
            b.segment(u, v, bidirectional=choose(0, 5) == 5)
        _cross_aisles(b, ring, choose)
    for k, ring in enumerate(rings):
        open_sides = "nsw" if k == 0 and len(rings) > 1 else "nse" if k else "nsew"
        for side in open_sides:
            for sid in ring.side(side)[1:-1]:
                if choose(0, 3) == 3:
                    b.spur(sid, ring.outward(side), choose(1, 4), branch=choose(0, 3) == 3)
    for sid in list(b.stations):
        kind = choose(0, 7) if not b.on_spur(sid) else choose(0, 3) + 4
        b.types(sid, *{5: ("pick",), 6: ("drop",), 7: ("park",)}.get(kind, ()))
    first = rings[0].stations
    if not any(s.is_pick for s in b.stations.values()):
        b.types(first[0], "pick")
    if not any(s.is_drop for s in b.stations.values()):
        b.types(first[2], "drop")
    for _ in range(choose(0, 2)):
        _random_block(b, rings[choose(0, len(rings) - 1)], choose)
    return b.build(name)


def _cross_aisles(b: _Builder, ring: _Ring, choose: Chooser) -> None:
    """Vertical aisles from the ring's bottom to its top: none, up, down or bidirectional,
    with single-station spurs off their inner stations."""
    for i in range(1, ring.cols):
        kind = choose(0, 3)
        if kind == 0:
            continue
        ids = [ring.at(i, 0)]
        for j in range(1, ring.rows):
            ids.append(b.station(f"{ring.prefix}{i}_{j}", ring.x0 + i * STEP, ring.y0 + j * STEP))
        ids.append(ring.at(i, ring.rows))
        if kind == 2:
            ids.reverse()
        for u, v in pairwise(ids):
            b.segment(u, v, bidirectional=kind == 3)
        for sid in ids[1:-1]:
            if choose(0, 3) == 3:
                st = b.stations[sid]
                b.spur_at(sid, (st.x + 4.0, st.y + 3.0))


def _random_block(b: _Builder, ring: _Ring, choose: Chooser) -> None:
    """A block over two or three consecutive ring stations and the segments between them:
    single-vehicle, or same-direction."""
    k = choose(0, len(ring.stations) - 1)
    n = choose(2, 3)
    members = [ring.stations[(k + d) % len(ring.stations)] for d in range(n)]
    kind = "same-direction" if choose(0, 1) else "single-vehicle"
    directions = tuple(
        d for u, v in pairwise(members) for d in ((u, v), (v, u)) if d in b.directions()
    )
    b.blocks.append(Block(f"B{len(b.blocks) + 1}", kind, tuple(members), directions))


class _Ring:
    """The stations of a one-way ring on the border of a ``cols`` x ``rows`` box of
    ``STEP`` cells, clockwise seen from above (east along the top, west along the bottom)."""

    def __init__(self, b: _Builder, x0: float, y0: float, cols: int, rows: int, prefix: str):
        self.x0, self.y0, self.cols, self.rows, self.prefix = x0, y0, cols, rows, prefix
        cells = (
            [(i, rows) for i in range(cols + 1)]
            + [(cols, j) for j in range(rows - 1, -1, -1)]
            + [(i, 0) for i in range(cols - 1, -1, -1)]
            + [(0, j) for j in range(1, rows)]
        )
        self.stations = [
            b.station(f"{prefix}{i}_{j}", x0 + i * STEP, y0 + j * STEP) for i, j in cells
        ]

    def at(self, i: int, j: int) -> str:
        return f"{self.prefix}{i}_{j}"

    def side(self, side: str) -> list[str]:
        """The stations of one side, corners included: n and s west to east, e and w
        bottom to top."""
        if side in "ns":
            j = self.rows if side == "n" else 0
            return [self.at(i, j) for i in range(self.cols + 1)]
        i = self.cols if side == "e" else 0
        return [self.at(i, j) for j in range(self.rows + 1)]

    @staticmethod
    def outward(side: str) -> tuple[float, float]:
        return {"n": (0.0, 1.0), "s": (0.0, -1.0), "e": (1.0, 0.0), "w": (-1.0, 0.0)}[side]

    def segments(self) -> list[tuple[str, str]]:
        return list(pairwise([*self.stations, self.stations[0]]))


class _Builder:
    """Stations, segments and blocks collected in order, built into a layout at the end."""

    def __init__(self):
        self.stations: dict[str, Station] = {}
        self.segs: list[Segment] = []
        self.blocks: list[Block] = []
        self.spur_stations: set[str] = set()
        self._n = 0

    def station(self, sid: str, x: float, y: float) -> str:
        self.stations[sid] = Station(sid, x, y)
        return sid

    def segment(self, u: str, v: str, bidirectional: bool = False) -> None:
        self.segs.append(Segment(u, v, bidirectional=bidirectional))

    def directions(self) -> set[tuple[str, str]]:
        return {d for s in self.segs for d in s.directions()}

    def types(self, sid: str, *types: str) -> None:
        st = self.stations[sid]
        self.stations[sid] = Station(sid, st.x, st.y, st.types | frozenset(types))

    def on_spur(self, sid: str) -> bool:
        return sid in self.spur_stations

    def ring(self, x0: float, y0: float, cols: int, rows: int, prefix: str) -> _Ring:
        """The stations of a ring (its segments are the caller's: one-way or not)."""
        return _Ring(self, x0, y0, cols, rows, prefix)

    def corridor(self, a: str, b: str, length: int, two_tracks: bool) -> None:
        """A straight corridor of ``length`` segments from ``a`` to ``b``."""
        sa, sb = self.stations[a], self.stations[b]
        ids = [a]
        for k in range(1, length):
            f = k / length
            ids.append(
                self.station(f"c{a}_{k}", sa.x + f * (sb.x - sa.x), sa.y + f * (sb.y - sa.y))
            )
        ids.append(b)
        for u, v in pairwise(ids):
            if two_tracks:
                self.segment(u, v)
                self.segment(v, u)
            else:
                self.segment(u, v, bidirectional=True)

    def spur(self, root: str, direction: tuple[float, float], length: int,
             types: list[set[str]] | None = None, branch: bool = False,
             name: str | None = None) -> None:  # fmt: skip
        """A dead-end spur of ``length`` stations from ``root`` (bidirectional segments);
        with ``branch`` a side station off its first station."""
        self._n += 1
        prefix = name or f"s{self._n}"
        r = self.stations[root]
        prev = root
        for k in range(1, length + 1):
            sid = self.station(
                f"{prefix}_{k}",
                r.x + direction[0] * SPUR_STEP * k,
                r.y + direction[1] * SPUR_STEP * k,
            )
            self.spur_stations.add(sid)
            self.segment(prev, sid, bidirectional=True)
            if types and k <= len(types):
                self.types(sid, *types[k - 1])
            prev = sid
        if branch:
            first = self.stations[f"{prefix}_1"]
            side = (first.x + direction[1] * 4.0, first.y + direction[0] * 4.0)
            self.spur_at(first.id, side)

    def spur_at(self, root: str, xy: tuple[float, float]) -> None:
        """A single-station spur from ``root`` to a new station at ``xy``."""
        self._n += 1
        sid = self.station(f"s{self._n}_1", *xy)
        self.spur_stations.add(sid)
        self.segment(root, sid, bidirectional=True)

    def build(self, name: str) -> Layout:
        return Layout.build(name, self.stations.values(), self.segs, blocks=self.blocks)
