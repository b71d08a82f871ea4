"""AGV layouts: stations joined by straight, directed segments, and their XML format.

Format (version 1)::

    <layout name="warehouse">
      <station id="s1" x="0" y="0"/>
      <station id="p1" x="8" y="0" type="pick"/>          <!-- pick drop park charge -->
      <segment from="s1" to="p1"/>                        <!-- one way -->
      <segment from="p1" to="s1" length="9" speed="0.5" bidirectional="true"/>
      <block id="B1" type="single-vehicle">              <!-- or same-direction -->
        <member station="p1"/>                          <!-- a station -->
        <member from="s1" to="p1"/>                     <!-- a segment direction -->
      </block>
    </layout>

Coordinates and lengths are metres, speeds m/s. A segment's length defaults to the
straight-line distance and may only be longer (a curve). A bidirectional segment is one
track driven both ways: two directions in the graph, one physical resource.

A block (openTCS's blocks, a mutex group of the report's realistic maps, 2.2) is a set of
stations and segment directions the fleet treats as one resource: ``single-vehicle``, at
most one AGV inside; ``same-direction``, several AGVs only if none drives a member segment
against another. An AGV is inside while its body covers a member.

IO comes as :func:`read_layout` / :func:`parse_layout` / :func:`write_layout`; every
violation raises :class:`~agvsumo.errors.LayoutError` naming the file, the line and the
offending value.

Each direction of a segment becomes the SUMO edge :func:`edge_id` (``from__to``); station
ids are restricted (see :data:`STATION_ID`) so that rule can never produce one id twice.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import networkx as nx
from lxml import etree

from agvsumo.errors import LayoutError
from agvsumo.files import write_atomically

STATION_TYPES = ("pick", "drop", "park", "charge")
BLOCK_TYPES = ("single-vehicle", "same-direction")
#: Letters, digits, ``.`` and ``-``, joined by single underscores: no ``__`` (the edge id
#: separator), no leading or trailing ``_`` (which would make ``a___b`` ambiguous), no
#: characters SUMO refuses in ids.
STATION_ID = re.compile(r"[A-Za-z0-9.\-]+(?:_[A-Za-z0-9.\-]+)*")
LENGTH_TOLERANCE = 1e-6  # m: a given length may undercut the straight line by rounding only

_ROOT_ATTRS = {"name", "version"}
_STATION_ATTRS = {"id", "x", "y", "type"}
_SEGMENT_ATTRS = {"from", "to", "length", "speed", "bidirectional"}
_BLOCK_ATTRS = {"id", "type"}
_MEMBER_ATTRS = ({"station"}, {"from", "to"})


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
        blocks = list(blocks)
        blk_lines = list(block_lines) + [None] * (len(blocks) - len(block_lines))
        seen: set[str] = set()
        for blk, line in zip(blocks, blk_lines, strict=True):
            _check_block(blk, graph, seen, source, line)
            if line is not None:
                lines[("block", blk.id)] = line
        layout = cls(name, by_id, segs, source, tuple(blocks), lines, graph)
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


# ---------------------------------------------------------------- reading


def read_bytes(path: str | Path) -> bytes:
    """The bytes of a layout file; a missing or unreadable file is a :class:`LayoutError`."""
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise LayoutError("no such file", str(path)) from None
    except OSError as exc:
        raise LayoutError(f"cannot read: {exc.strerror}", str(path)) from None


def read_layout(path: str | Path) -> Layout:
    """Read a layout file; errors name the file and the line."""
    return parse_layout(read_bytes(path), source=str(path))


def parse_layout(text: str | bytes, source: str = "<string>") -> Layout:
    """Parse layout XML from a string; ``source`` names it in error messages."""
    data = text.encode("utf-8") if isinstance(text, str) else text
    if not data.strip():
        raise LayoutError("empty file, expected a <layout> document", source, 1)
    root = parse_xml(data, source)
    if root.tag != "layout":
        raise LayoutError(
            f"root element is <{root.tag}>, expected <layout>", source, root.sourceline
        )
    _check_attrs(root, _ROOT_ATTRS, source)
    version = root.get("version", "1")
    if version != "1":
        raise LayoutError(
            f"layout version {version!r} is not supported (only 1)", source, root.sourceline
        )
    name = root.get("name")
    if not name:
        raise LayoutError("<layout> needs a name attribute", source, root.sourceline)

    stations: list[Station] = []
    segments: list[Segment] = []
    blocks: list[Block] = []
    station_lines: list[int] = []
    segment_lines: list[int] = []
    block_lines: list[int] = []
    for el in root:
        if not isinstance(el.tag, str):  # processing instructions
            continue
        if el.tag == "station":
            stations.append(_parse_station(el, source))
            station_lines.append(el.sourceline)
        elif el.tag == "segment":
            segments.append(_parse_segment(el, source))
            segment_lines.append(el.sourceline)
        elif el.tag == "block":
            blocks.append(_parse_block(el, source))
            block_lines.append(el.sourceline)
        else:
            raise LayoutError(f"unknown element <{el.tag}>", source, el.sourceline)
        if el.text and el.text.strip():
            raise LayoutError(f"unexpected text in <{el.tag}>", source, el.sourceline)
    return Layout.build(
        name, stations, segments, source, station_lines, segment_lines, blocks, block_lines
    )


def parse_xml(data: bytes, source: str) -> etree._Element:
    """The root element of an XML document, safely parsed (no entities, no network, no
    comments); malformed XML raises a :class:`LayoutError` naming the file and line."""
    parser = etree.XMLParser(resolve_entities=False, no_network=True, remove_comments=True)
    try:
        return etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        msg = exc.msg or "malformed XML"
        # lxml appends "line N, column M" itself; keep one location, ours.
        msg = re.sub(r",? ?line \d+(, column \d+)?$", "", msg)
        raise LayoutError(f"not well-formed XML: {msg}", source, exc.lineno) from None


def _check_attrs(el: etree._Element, allowed: set[str], source: str) -> None:
    for attr in el.attrib:
        if attr not in allowed:
            raise LayoutError(
                f"unknown attribute {attr}={el.get(attr)!r} on <{el.tag}>", source, el.sourceline
            )


def required_attr(el: etree._Element, attr: str, source: str) -> str:
    """The value of an attribute the element must have."""
    value = el.get(attr)
    if value is None:
        raise LayoutError(f"<{el.tag}> is missing the attribute {attr!r}", source, el.sourceline)
    return value


def number_attr(el: etree._Element, attr: str, source: str) -> float:
    """The finite number an attribute the element must have holds."""
    raw = required_attr(el, attr, source)
    try:
        value = float(raw)
    except ValueError:
        raise LayoutError(f"{attr}={raw!r} is not a number", source, el.sourceline) from None
    if not math.isfinite(value):
        raise LayoutError(f"{attr}={raw!r} is not a finite number", source, el.sourceline)
    return value


def _parse_station(el: etree._Element, source: str) -> Station:
    _check_attrs(el, _STATION_ATTRS, source)
    sid = required_attr(el, "id", source)
    types = (el.get("type") or "").split()
    return Station(
        sid, number_attr(el, "x", source), number_attr(el, "y", source), frozenset(types)
    )


def _parse_segment(el: etree._Element, source: str) -> Segment:
    _check_attrs(el, _SEGMENT_ATTRS, source)
    start, end = required_attr(el, "from", source), required_attr(el, "to", source)
    length = number_attr(el, "length", source) if el.get("length") is not None else None
    speed = number_attr(el, "speed", source) if el.get("speed") is not None else None
    bidi_raw = el.get("bidirectional", "false")
    if bidi_raw not in ("true", "false"):
        raise LayoutError(
            f"bidirectional={bidi_raw!r} must be 'true' or 'false'", source, el.sourceline
        )
    return Segment(start, end, length, speed, bidi_raw == "true")


def _parse_block(el: etree._Element, source: str) -> Block:
    _check_attrs(el, _BLOCK_ATTRS, source)
    bid, kind = required_attr(el, "id", source), required_attr(el, "type", source)
    stations: list[str] = []
    directions: list[tuple[str, str]] = []
    for member in el:
        if not isinstance(member.tag, str):
            continue
        if member.tag != "member":
            raise LayoutError(
                f"unknown element <{member.tag}> in <block>", source, member.sourceline
            )
        keys = set(member.attrib)
        if keys not in _MEMBER_ATTRS:
            raise LayoutError(
                f'block {bid!r}: a <member> names either station="ID" or from="ID" to="ID" '
                f"(got {' '.join(sorted(keys)) or 'nothing'})",
                source,
                member.sourceline,
            )
        if "station" in keys:
            stations.append(member.get("station"))
        else:
            directions.append((member.get("from"), member.get("to")))
    return Block(bid, kind, tuple(stations), tuple(directions))


# ---------------------------------------------------------------- writing


def _num(value: float) -> str:
    """Shortest text that reads back as the same float; integers without '.0'."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def layout_to_xml(layout: Layout, comment: str | None = None) -> bytes:
    """The XML text of a layout, as :func:`write_layout` writes it; ``comment`` (any text:
    ``--`` is spaced out, as XML requires) goes before the root element."""
    root = etree.Element("layout", name=layout.name, version="1")
    if comment is not None:
        while "--" in comment:
            comment = comment.replace("--", "- -")
        root.addprevious(etree.Comment(comment if not comment.endswith("-") else comment + " "))
    for st in layout:
        el = etree.SubElement(root, "station", id=st.id, x=_num(st.x), y=_num(st.y))
        if st.types:
            el.set("type", " ".join(t for t in STATION_TYPES if t in st.types))
    for seg in layout.segments:
        el = etree.SubElement(root, "segment", {"from": seg.start, "to": seg.end})
        if abs(seg.length - layout.straight_distance(seg.start, seg.end)) > 0:
            el.set("length", _num(seg.length))
        if seg.speed is not None:
            el.set("speed", _num(seg.speed))
        if seg.bidirectional:
            el.set("bidirectional", "true")
    for blk in layout.blocks:
        el = etree.SubElement(root, "block", id=blk.id, type=blk.type)
        for sid in blk.stations:
            etree.SubElement(el, "member", station=sid)
        for u, v in blk.directions:
            etree.SubElement(el, "member", {"from": u, "to": v})
    return etree.tostring(
        root.getroottree(), xml_declaration=True, encoding="UTF-8", pretty_print=True
    )


def write_layout(layout: Layout, path: str | Path, comment: str | None = None) -> None:
    """Write a layout (with ``comment`` at the top); reading the file back gives an equal
    layout.

    The file is replaced atomically, so a failed write never leaves half a layout.
    """
    write_atomically(path, lambda tmp: tmp.write_bytes(layout_to_xml(layout, comment)))
