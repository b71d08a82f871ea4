"""The layout model: stations, segments and blocks, and every rule a layout must keep.

:meth:`Layout.build` checks stations, segments and blocks against every rule of the format
(:mod:`agvsumo.layout`) and builds the directed graph AGVs drive on; each violation raises
:class:`~agvsumo.errors.LayoutError` naming the file, the line and the offending value.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import networkx as nx

from agvsumo.errors import LayoutError

STATION_TYPES = ("pick", "drop", "park", "charge")
BLOCK_TYPES = ("single-vehicle", "same-direction")
#: Letters, digits, ``.`` and ``-``, joined by single underscores: no ``__`` (the edge id
#: separator), no leading or trailing ``_`` (which would make ``a___b`` ambiguous), no
#: characters SUMO refuses in ids.
STATION_ID = re.compile(r"[A-Za-z0-9.\-]+(?:_[A-Za-z0-9.\-]+)*")
LENGTH_TOLERANCE = 1e-6  # m: a given length may undercut the straight line by rounding only


def edge_id(start: str, end: str) -> str:
    """The SUMO edge id of the direction ``start -> end`` of a segment.

    >>> edge_id("p1", "d1")
    'p1__d1'
    """
    return f"{start}__{end}"


@dataclass(frozen=True)
class Station:
    """A point of the layout; ``types`` is a subset of :data:`STATION_TYPES`."""

    id: str
    x: float
    y: float
    types: frozenset[str] = frozenset()

    @property
    def is_pick(self) -> bool:
        return "pick" in self.types

    @property
    def is_drop(self) -> bool:
        return "drop" in self.types

    @property
    def is_park(self) -> bool:
        return "park" in self.types

    @property
    def is_charge(self) -> bool:
        return "charge" in self.types


@dataclass(frozen=True)
class Segment:
    """A straight (or, with a longer ``length``, curved) track from ``start`` to ``end``.

    ``speed`` is a limit in m/s or ``None`` (the AGV's own maximum applies).
    """

    start: str
    end: str
    length: float | None = None  # None: the straight-line distance (filled in by build)
    speed: float | None = None
    bidirectional: bool = False

    def directions(self) -> tuple[tuple[str, str], ...]:
        """The directed station pairs an AGV may drive on this segment."""
        if self.bidirectional:
            return ((self.start, self.end), (self.end, self.start))
        return ((self.start, self.end),)


@dataclass(frozen=True)
class Block:
    """Stations and segment directions used as one resource (see the module doc)."""

    id: str
    type: str  # one of BLOCK_TYPES
    stations: tuple[str, ...] = ()
    directions: tuple[tuple[str, str], ...] = ()


@dataclass
class Layout:
    """Stations and segments, with the directed graph AGVs drive on.

    ``graph`` has one node per station (attribute ``station``) and one edge per direction of
    a segment (attributes ``length`` and ``segment``). ``lines`` maps ``("station", id)`` and
    ``("segment", start, end)`` to the line they were read from, for error messages.
    Build one with :func:`parse_layout`, :func:`read_layout` or :meth:`Layout.build`.
    """

    name: str
    stations: dict[str, Station]
    segments: list[Segment]
    source: str | None = field(default=None, compare=False)
    blocks: tuple[Block, ...] = ()
    lines: dict[tuple, int] = field(default_factory=dict, compare=False, repr=False)
    graph: nx.DiGraph = field(default_factory=nx.DiGraph, compare=False, repr=False)

    @classmethod
    def build(
        cls,
        name: str,
        stations: Iterable[Station],
        segments: Iterable[Segment],
        source: str | None = None,
        station_lines: Sequence[int | None] = (),
        segment_lines: Sequence[int | None] = (),
        blocks: Iterable[Block] = (),
        block_lines: Sequence[int | None] = (),
    ) -> Layout:
        """Check stations, segments and blocks against every rule of the format and build
        the graph.

        ``station_lines``, ``segment_lines`` and ``block_lines`` give the file line of each
        item, in order, for error messages.
        """
        stations, segments = list(stations), list(segments)
        st_lines = list(station_lines) + [None] * (len(stations) - len(station_lines))
        seg_lines = list(segment_lines) + [None] * (len(segments) - len(segment_lines))
        lines: dict[tuple, int] = {}
        by_id: dict[str, Station] = {}
        for st, line in zip(stations, st_lines, strict=True):
            _check_station(st, source, line)
            if st.id in by_id:
                raise LayoutError(f"duplicate station id {st.id!r}", source, line)
            by_id[st.id] = st
            if line is not None:
                lines[("station", st.id)] = line
        graph = nx.DiGraph()
        for st in by_id.values():
            graph.add_node(st.id, station=st)
        segs = []
        for seg, line in zip(segments, seg_lines, strict=True):
            seg = _check_segment(seg, by_id, source, line)
            segs.append(seg)
            if line is not None:
                lines[("segment", seg.start, seg.end)] = line
            for u, v in seg.directions():
                if graph.has_edge(u, v):
                    other = graph.edges[u, v]["segment"]
                    where = lines.get(("segment", other.start, other.end))
                    raise LayoutError(
                        f"duplicate segment: the direction {u!r} -> {v!r} is already driven on "
                        f"the segment {other.start!r} -> {other.end!r}"
                        + (f" of line {where}" if where else ""),
                        source,
                        line,
                    )
                graph.add_edge(u, v, length=seg.length, segment=seg)
        blocks = _check_blocks(list(blocks), block_lines, graph, source, lines)
        layout = cls(name, by_id, segs, source, blocks, lines, graph)
        _check_roles(layout)
        _check_connected(layout)
        return layout

    def __iter__(self) -> Iterator[Station]:
        return iter(self.stations.values())

    def with_type(self, kind: str) -> list[str]:
        """Ids of the stations of one type, in file order."""
        return [s.id for s in self.stations.values() if kind in s.types]

    @property
    def picks(self) -> list[str]:
        return self.with_type("pick")

    @property
    def drops(self) -> list[str]:
        return self.with_type("drop")

    @property
    def parks(self) -> list[str]:
        return self.with_type("park")

    @property
    def charges(self) -> list[str]:
        return self.with_type("charge")

    def directions(self) -> Iterator[tuple[str, str, Segment]]:
        """Every direction ``(start, end, segment)`` an AGV may drive, in file order."""
        for seg in self.segments:
            for u, v in seg.directions():
                yield u, v, seg

    def straight_distance(self, a: str, b: str) -> float:
        sa, sb = self.stations[a], self.stations[b]
        return math.hypot(sb.x - sa.x, sb.y - sa.y)

    def line_of(self, *key: str) -> int | None:
        return self.lines.get(key)


# ---------------------------------------------------------------- checks


def _check_station(st: Station, source: str | None, line: int | None) -> None:
    if not STATION_ID.fullmatch(st.id):
        raise LayoutError(
            f"station id {st.id!r} is not allowed: use letters, digits, '.', '-' and single "
            "'_' between them",
            source,
            line,
        )
    for name in ("x", "y"):
        value = getattr(st, name)
        if not math.isfinite(value):
            raise LayoutError(f"station {st.id!r}: {name}={value!r} is not finite", source, line)
    unknown = sorted(set(st.types) - set(STATION_TYPES))
    if unknown:
        raise LayoutError(
            f"station {st.id!r}: unknown type {unknown[0]!r} (known: {' '.join(STATION_TYPES)})",
            source,
            line,
        )


def _check_segment(
    seg: Segment, stations: dict[str, Station], source: str | None, line: int | None
) -> Segment:
    """Check one segment; returns it with its default length filled in."""
    for end in (seg.start, seg.end):
        if end not in stations:
            raise LayoutError(f"segment names unknown station {end!r}", source, line)
    if seg.start == seg.end:
        raise LayoutError(f"segment {seg.start!r} -> {seg.end!r} is a self-loop", source, line)
    a, b = stations[seg.start], stations[seg.end]
    straight = math.hypot(b.x - a.x, b.y - a.y)
    what = f"segment {seg.start!r} -> {seg.end!r}"
    if seg.length is None:
        seg = replace(seg, length=straight)
    if not (math.isfinite(seg.length) and seg.length > 0):
        raise LayoutError(f"{what}: length {seg.length!r} is not positive", source, line)
    if seg.length < straight - LENGTH_TOLERANCE:
        raise LayoutError(
            f"{what}: length {seg.length!r} is shorter than the straight-line distance "
            f"{straight:.6g} m",
            source,
            line,
        )
    if seg.speed is not None and not (math.isfinite(seg.speed) and seg.speed > 0):
        raise LayoutError(f"{what}: speed {seg.speed!r} is not positive", source, line)
    return seg


def _check_blocks(blocks: list[Block], block_lines: Sequence[int | None], graph: nx.DiGraph,
                  source: str | None, lines: dict[tuple, int]) -> tuple[Block, ...]:  # fmt: skip
    """Check each block (see :func:`_check_block`), recording its line in ``lines``."""
    blk_lines = list(block_lines) + [None] * (len(blocks) - len(block_lines))
    seen: set[str] = set()
    for blk, line in zip(blocks, blk_lines, strict=True):
        _check_block(blk, graph, seen, source, line)
        if line is not None:
            lines[("block", blk.id)] = line
    return tuple(blocks)


def _check_block(
    blk: Block, graph: nx.DiGraph, seen: set[str], source: str | None, line: int | None
) -> None:
    if not STATION_ID.fullmatch(blk.id):
        raise LayoutError(f"block id {blk.id!r} is not allowed (as station ids)", source, line)
    if blk.id in seen:
        raise LayoutError(f"duplicate block id {blk.id!r}", source, line)
    seen.add(blk.id)
    if blk.type not in BLOCK_TYPES:
        raise LayoutError(
            f"block {blk.id!r}: unknown type {blk.type!r} (known: {' '.join(BLOCK_TYPES)})",
            source,
            line,
        )
    if not blk.stations and not blk.directions:
        raise LayoutError(f"block {blk.id!r} has no member", source, line)
    for sid in blk.stations:
        if sid not in graph:
            raise LayoutError(f"block {blk.id!r} names unknown station {sid!r}", source, line)
    for u, v in blk.directions:
        if not graph.has_edge(u, v):
            raise LayoutError(
                f"block {blk.id!r} names {u!r} -> {v!r}, which no segment drives", source, line
            )
    for kind, members in (("station", blk.stations), ("direction", blk.directions)):
        if len(set(members)) != len(members):
            twice = next(m for m in members if members.count(m) > 1)
            raise LayoutError(f"block {blk.id!r} names the {kind} {twice!r} twice", source, line)


def _check_roles(layout: Layout) -> None:
    for kind in ("pick", "drop"):
        if not layout.with_type(kind):
            raise LayoutError(f"layout {layout.name!r} has no {kind} station", layout.source)
    for sid in layout.stations:
        if layout.graph.degree(sid) == 0:
            raise LayoutError(
                f"station {sid!r} is on no segment", layout.source, layout.line_of("station", sid)
            )


def _check_connected(layout: Layout) -> None:
    """Every station must reach every other one: an AGV may never be trapped or stranded.

    The report leaves this open; we require it of all stations (not only pick, drop, park
    and charge ones) because an AGV routed onto a station it cannot leave is stuck for good.
    """
    g = layout.graph
    components = list(nx.strongly_connected_components(g))
    if len(components) == 1:
        return
    special = [s.id for s in layout if s.types]

    def weight(comp: set[str]) -> tuple[int, int]:
        return (sum(1 for s in special if s in comp), len(comp))

    main = max(components, key=weight)
    anchor = next(s for s in layout.stations if s in main)
    reach = nx.descendants(g, anchor) | {anchor}
    reached_by = nx.ancestors(g, anchor) | {anchor}
    offenders = [s for s in layout.stations if s not in main]
    offenders.sort(key=lambda s: (not layout.stations[s].types, list(layout.stations).index(s)))
    parts = []
    for sid in offenders[:8]:
        why = []
        if sid not in reach:
            why.append("cannot be reached")
        if sid not in reached_by:
            why.append("cannot reach them")
        parts.append(f"{sid!r} ({', '.join(why)})")
    more = f" and {len(offenders) - 8} more" if len(offenders) > 8 else ""
    first = offenders[0]
    raise LayoutError(
        f"stations not connected both ways with the other {len(main)} (e.g. {anchor!r}): "
        + ", ".join(parts)
        + more,
        layout.source,
        layout.line_of("station", first),
    )
