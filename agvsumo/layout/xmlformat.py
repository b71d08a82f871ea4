"""The layout XML format: :func:`read_layout` / :func:`parse_layout` / :func:`write_layout`
(see :mod:`agvsumo.layout` for the format); errors name the file, the line and the value."""

from __future__ import annotations

import math
import re
from pathlib import Path

from lxml import etree

from agvsumo.errors import LayoutError
from agvsumo.files import write_atomically
from agvsumo.layout.model import STATION_TYPES, Block, Layout, Segment, Station

_ROOT_ATTRS = {"name", "version"}
_STATION_ATTRS = {"id", "x", "y", "type"}
_SEGMENT_ATTRS = {"from", "to", "length", "speed", "bidirectional"}
_BLOCK_ATTRS = {"id", "type"}
_MEMBER_ATTRS = ({"station"}, {"from", "to"})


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
