"""The layout format: parsing, every validation rule (with file, line and value), round trip."""

import math

import pytest

from agvsumo.errors import LayoutError
from agvsumo.layout import (
    Layout,
    Segment,
    Station,
    layout_to_xml,
    parse_layout,
    read_layout,
    write_layout,
)

GOOD = """<?xml version="1.0" encoding="UTF-8"?>
<layout name="demo">
  <station id="s1" x="0" y="0"/>
  <station id="p1" x="8" y="0" type="pick"/>
  <station id="d1" x="16" y="0" type="drop park"/>
  <segment from="s1" to="p1"/>
  <segment from="p1" to="d1" bidirectional="true"/>
  <segment from="d1" to="s1" length="20.5" speed="0.5"/>
</layout>
"""


def error_of(text: str) -> LayoutError:
    with pytest.raises(LayoutError) as info:
        parse_layout(text, source="bad.xml")
    return info.value


def test_parse_good_layout():
    lay = parse_layout(GOOD)
    assert lay.name == "demo"
    assert lay.stations["d1"].types == {"drop", "park"}
    assert lay.picks == ["p1"] and lay.drops == ["d1"] and lay.parks == ["d1"]
    seg = lay.segments[0]
    assert (seg.start, seg.end, seg.length, seg.speed) == ("s1", "p1", 8.0, None)
    assert lay.segments[2].length == 20.5 and lay.segments[2].speed == 0.5
    # a bidirectional segment is two directions of one segment
    assert lay.graph.has_edge("p1", "d1") and lay.graph.has_edge("d1", "p1")
    assert lay.graph.edges["d1", "p1"]["segment"] is lay.graph.edges["p1", "d1"]["segment"]
    assert not lay.graph.has_edge("p1", "s1")
    assert len(list(lay.directions())) == 4


def test_round_trip(tmp_path):
    lay = parse_layout(GOOD, source="demo.xml")
    path = tmp_path / "demo.xml"
    write_layout(lay, path)
    again = read_layout(path)
    assert again == lay
    assert layout_to_xml(again) == path.read_bytes()


def test_round_trip_keeps_odd_floats(tmp_path):
    lay = Layout.build(
        "floats",
        [
            Station("a", 0.1, 1 / 3, frozenset({"pick"})),
            Station("b", 7.123456789, -2e-5, frozenset({"drop"})),
        ],
        [Segment("a", "b", None, 1 / 7, True)],
    )
    write_layout(lay, tmp_path / "f.xml")
    assert read_layout(tmp_path / "f.xml") == lay


def test_curved_length_is_kept_and_default_is_straight():
    lay = parse_layout(GOOD)
    assert lay.segments[1].length == 8.0
    assert lay.segments[2].length == 20.5 > lay.straight_distance("d1", "s1")


def replace_line(old: str, new: str) -> str:
    assert old in GOOD
    return GOOD.replace(old, new)


# (layout text, line the error must name, text the message must contain)
CASES = {
    "empty file": ("", 1, "empty"),
    "blank file": ("  \n\n", 1, "empty"),
    "not XML": ("this is not a layout", 1, "not well-formed"),
    "truncated XML": (GOOD[: GOOD.index('<segment from="p1"') + 12], 7, "not well-formed"),
    "wrong root": ('<?xml version="1.0"?>\n<net name="x"/>', 2, "<net>"),
    "no name": (replace_line('<layout name="demo">', "<layout>"), 2, "name"),
    "bad version": (
        replace_line('<layout name="demo">', '<layout name="d" version="2">'),
        2,
        "'2'",
    ),
    "unknown element": (
        replace_line(
            '<station id="s1" x="0" y="0"/>', '<station id="s1" x="0" y="0"/><node id="n"/>'
        ),
        3,
        "<node>",
    ),
    "unknown attribute": (replace_line('id="p1" x="8"', 'id="p1" xx="1" x="8"'), 4, "xx='1'"),
    "typo in segment attribute": (
        replace_line('bidirectional="true"', 'bidirectonal="true"'),
        7,
        "bidirectonal",
    ),
    "missing attribute": (
        replace_line('<station id="p1" x="8" y="0"', '<station id="p1" x="8"'),
        4,
        "'y'",
    ),
    "missing segment end": (
        replace_line('<segment from="s1" to="p1"/>', '<segment from="s1"/>'),
        6,
        "'to'",
    ),
    "non-numeric": (replace_line('x="8"', 'x="eight"'), 4, "'eight'"),
    "NaN": (replace_line('x="8"', 'x="NaN"'), 4, "'NaN'"),
    "infinite": (replace_line('y="0" type="pick"', 'y="inf" type="pick"'), 4, "'inf'"),
    "NaN length": (replace_line('length="20.5"', 'length="nan"'), 8, "'nan'"),
    "duplicate station": (replace_line('<station id="d1"', '<station id="p1"'), 5, "'p1'"),
    "bad station id": (replace_line('id="s1" x', 'id="s 1" x'), 3, "'s 1'"),
    "double underscore id": (replace_line('id="s1" x', 'id="s__1" x'), 3, "'s__1'"),
    "unknown station": (
        replace_line('<segment from="s1" to="p1"/>', '<segment from="s1" to="p9"/>'),
        6,
        "'p9'",
    ),
    "self-loop": (
        replace_line(
            '<segment from="s1" to="p1"/>',
            '<segment from="s1" to="p1"/><segment from="p1" to="p1"/>',
        ),
        6,
        "self-loop",
    ),
    "duplicate segment": (
        replace_line(
            '<segment from="s1" to="p1"/>',
            '<segment from="s1" to="p1"/>\n  <segment from="s1" to="p1" length="9"/>',
        ),
        7,
        "'s1' -> 'p1'",
    ),
    "one-way over a bidirectional": (
        replace_line(
            '<segment from="d1" to="s1"',
            '<segment from="d1" to="p1"/>\n  <segment from="d1" to="s1"',
        ),
        8,
        "'d1' -> 'p1'",
    ),
    "zero length": (replace_line('length="20.5"', 'length="0"'), 8, "length 0.0"),
    "negative length": (replace_line('length="20.5"', 'length="-3"'), 8, "length -3.0"),
    "shorter than straight": (replace_line('length="20.5"', 'length="15.9"'), 8, "15.9"),
    "zero speed": (replace_line('speed="0.5"', 'speed="0"'), 8, "speed 0.0"),
    "bad bidirectional": (replace_line('bidirectional="true"', 'bidirectional="yes"'), 7, "'yes'"),
    "unknown type": (replace_line('type="pick"', 'type="pick dorp"'), 4, "'dorp'"),
    "no pick": (replace_line('type="pick"', ""), None, "no pick"),
    "no drop": (replace_line('type="drop park"', 'type="park"'), None, "no drop"),
    "station on no segment": (
        replace_line(
            '<station id="s1" x="0" y="0"/>',
            '<station id="s1" x="0" y="0"/>\n  <station id="lone" x="50" y="50"/>',
        ),
        4,
        "'lone'",
    ),
}


def blocked(block: str) -> str:
    """GOOD with one block element after the segments (on line 9)."""
    return GOOD.replace("</layout>", block + "\n</layout>")


CASES.update({
    "empty block": (blocked('<block id="B1" type="single-vehicle"/>'), 9, "'B1' has no member"),
    "unknown block type": (
        blocked('<block id="B1" type="first-come"><member station="s1"/></block>'), 9,
        "unknown type 'first-come'"),
    "block of an unknown station": (
        blocked('<block id="B1" type="single-vehicle"><member station="x9"/></block>'), 9,
        "unknown station 'x9'"),
    "block of a direction nobody drives": (
        blocked('<block id="B1" type="single-vehicle"><member from="p1" to="s1"/></block>'), 9,
        "'p1' -> 's1', which no segment drives"),
    "block member twice": (
        blocked('<block id="B1" type="single-vehicle"><member station="s1"/>'
                '<member station="s1"/></block>'), 9, "the station 's1' twice"),
    "block member of both kinds": (
        blocked('<block id="B1" type="single-vehicle"><member station="s1" from="s1"/></block>'),
        9, "either station"),
    "block without id": (blocked('<block type="single-vehicle"/>'), 9, "'id'"),
    "bad block id": (
        blocked('<block id="B 1" type="single-vehicle"><member station="s1"/></block>'), 9,
        "'B 1'"),
    "duplicate block": (
        blocked('<block id="B1" type="single-vehicle"><member station="s1"/></block>\n'
                '<block id="B1" type="same-direction"><member station="p1"/></block>'), 10,
        "duplicate block id 'B1'"),
    "unknown block element": (
        blocked('<block id="B1" type="single-vehicle"><station ref="s1"/></block>'), 9,
        "<station> in <block>"),
})  # fmt: skip


def test_blocks_round_trip(tmp_path):
    text = blocked(
        '<block id="B1" type="single-vehicle"><member station="p1"/>'
        '<member from="p1" to="d1"/><member from="d1" to="p1"/></block>\n'
        '<block id="B2" type="same-direction"><member station="s1"/></block>'
    )
    lay = parse_layout(text)
    assert [(b.id, b.type, b.stations, b.directions) for b in lay.blocks] == [
        ("B1", "single-vehicle", ("p1",), (("p1", "d1"), ("d1", "p1"))),
        ("B2", "same-direction", ("s1",), ()),
    ]
    write_layout(lay, tmp_path / "b.xml")
    assert read_layout(tmp_path / "b.xml").blocks == lay.blocks
    assert layout_to_xml(read_layout(tmp_path / "b.xml")) == layout_to_xml(lay)


@pytest.mark.parametrize("case", sorted(CASES))
def test_validation_errors_name_file_line_and_value(case):
    text, line, needle = CASES[case]
    err = error_of(text)
    message = str(err)
    assert message.startswith("bad.xml:"), message
    assert err.line == line, message
    if line is not None:
        assert message.startswith(f"bad.xml:{line}: "), message
    assert needle in message, message
    assert "\n" not in message


def test_unreachable_pick_is_named():
    # p2 can be entered but never left: it cannot reach the others
    text = replace_line(
        '<segment from="s1" to="p1"/>',
        '<segment from="s1" to="p1"/>\n  <segment from="s1" to="p2"/>',
    ).replace(
        '<station id="s1" x="0" y="0"/>',
        '<station id="s1" x="0" y="0"/>\n  <station id="p2" x="0" y="8" type="pick"/>',
    )
    err = error_of(text)
    assert err.line == 4 and "'p2' (cannot reach them)" in str(err)


def test_unreachable_from_others_is_named():
    text = replace_line(
        '<segment from="s1" to="p1"/>',
        '<segment from="s1" to="p1"/>\n  <segment from="d9" to="s1"/>',
    ).replace(
        '<station id="s1" x="0" y="0"/>',
        '<station id="s1" x="0" y="0"/>\n  <station id="d9" x="0" y="8" type="drop"/>',
    )
    err = error_of(text)
    assert "'d9' (cannot be reached)" in str(err)


def test_one_way_chain_is_not_connected():
    text = replace_line('<segment from="d1" to="s1" length="20.5" speed="0.5"/>', "")
    text = text.replace(' bidirectional="true"', "")
    err = error_of(text)
    assert "cannot" in str(err)


def test_missing_file(tmp_path):
    with pytest.raises(LayoutError, match="no such file") as info:
        read_layout(tmp_path / "nope.xml")
    assert str(tmp_path / "nope.xml") in str(info.value)


def test_build_checks_programmatic_layouts():
    with pytest.raises(LayoutError, match="not finite"):
        Layout.build("x", [Station("a", math.nan, 0)], [])
    with pytest.raises(LayoutError, match="unknown station"):
        Layout.build("x", [Station("a", 0, 0)], [Segment("a", "b")])


def test_write_is_atomic(tmp_path, monkeypatch):
    """A failing write leaves the old file intact."""
    lay = parse_layout(GOOD, source="demo.xml")
    path = tmp_path / "demo.xml"
    write_layout(lay, path)
    before = path.read_bytes()

    def boom(*_args):
        raise RuntimeError("disk full")

    monkeypatch.setattr("agvsumo.layout.xmlformat.layout_to_xml", boom)
    with pytest.raises(RuntimeError):
        write_layout(lay, path)
    assert path.read_bytes() == before
