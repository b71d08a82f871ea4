"""Conversion to SUMO: ids, lengths, connections and driven distances on hand-made layouts."""

import itertools
import subprocess
import sys

import pytest
import sumolib
from sumo_drive import drive

from agvsumo.errors import ConversionError
from agvsumo.layout import parse_layout, read_layout
from agvsumo.sumo import convert


def layout(body: str, name: str = "t"):
    return parse_layout(f'<layout name="{name}">{body}</layout>', source=f"{name}.xml")


# a loop a -> b -> c -> a with a bidirectional dead-end spur b <-> x
DEAD_END = layout(
    """
  <station id="a" x="0" y="0" type="park"/><station id="b" x="8" y="0"/>
  <station id="c" x="4" y="8" type="drop"/><station id="x" x="8" y="-8" type="pick"/>
  <segment from="a" to="b"/><segment from="b" to="c"/><segment from="c" to="a"/>
  <segment from="b" to="x" bidirectional="true"/>""",
    "deadend",
)
# a straight bidirectional corridor a - b - c - d: b and c join two bidi segments in line
CORRIDOR = layout(
    """
  <station id="a" x="0" y="0" type="pick"/><station id="b" x="8" y="0"/>
  <station id="c" x="16" y="0"/><station id="d" x="24" y="0" type="drop"/>
  <segment from="a" to="b" bidirectional="true"/><segment from="b" to="c" bidirectional="true"/>
  <segment from="c" to="d" bidirectional="true"/>""",
    "corridor",
)
# a long curve a -> b (30 m over 10 m straight) and the straight way back
CURVE = layout(
    """
  <station id="a" x="0" y="0" type="pick"/><station id="b" x="10" y="0" type="drop"/>
  <segment from="a" to="b" length="30"/><segment from="b" to="a" speed="0.5"/>""",
    "curve",
)

HAND_MADE = {"deadend": DEAD_END, "corridor": CORRIDOR, "curve": CURVE}
# The last edge of each route occurs once in it: SUMO puts a route's stop on the first
# occurrence of its edge.
ROUTES = {
    "deadend": ["a", "b", "x", "b", "c", "a"],
    "corridor": ["a", "b", "c", "d", "c", "b", "c", "b", "a"],
    "curve": ["a", "b", "a"],
}


@pytest.fixture(params=sorted(HAND_MADE))
def converted(request, tmp_path):
    lay = HAND_MADE[request.param]
    net = convert.build_net(lay, tmp_path / f"{lay.name}.net.xml")
    return request.param, lay, net, tmp_path


def test_ids_lanes_and_lengths(converted):
    _, lay, net_path, _ = converted
    net = sumolib.net.readNet(str(net_path), withInternal=True)
    assert {n.getID() for n in net.getNodes()} == set(lay.stations)
    edges = {e.getID(): e for e in net.getEdges(withInternal=True)}
    assert set(edges) == {f"{u}__{v}" for u, v, _ in lay.directions()}
    for u, v, seg in lay.directions():
        e = edges[f"{u}__{v}"]
        assert e.getFromNode().getID() == u and e.getToNode().getID() == v
        assert len(e.getLanes()) == 1
        assert e.getLanes()[0].getLength() == pytest.approx(seg.length, abs=0.01)


def test_every_allowed_turn_is_a_connection(converted):
    _, lay, net_path, _ = converted
    net = sumolib.net.readNet(str(net_path))
    for s in lay.stations:
        for u in lay.graph.predecessors(s):
            out = {e.getID() for e in net.getEdge(f"{u}__{s}").getOutgoing()}
            assert out == {f"{s}__{w}" for w in lay.graph.successors(s)}


def test_uturns_exist_at_dead_ends_and_straight_bidi_joins():
    for lay, turns in (
        (DEAD_END, [("b", "x", "b")]),
        (CORRIDOR, [("a", "b", "a"), ("b", "c", "b"), ("c", "b", "c"), ("c", "d", "c")]),
    ):
        cons = convert.plain_xml(lay)[2].decode()
        for u, s, w in turns:
            assert f'from="{u}__{s}"' in cons and f'to="{s}__{w}"' in cons


def test_driven_distance_equals_segment_lengths(converted):
    name, lay, net_path, tmp = converted
    stations = ROUTES[name]
    expected = sum(lay.graph.edges[a, b]["length"] for a, b in itertools.pairwise(stations))
    driven = drive(net_path, lay, stations, tmp)
    assert driven == pytest.approx(expected, rel=0.01)


def test_same_layout_same_bytes(tmp_path):
    a = convert.build_net(CORRIDOR, tmp_path / "a.net.xml").read_bytes()
    b = convert.build_net(CORRIDOR, tmp_path / "b.net.xml").read_bytes()
    assert a == b
    assert b"generated on" not in a


def test_netconvert_failure_is_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(convert, "NETCONVERT_OPTIONS", ("--no-such-option",))
    target = tmp_path / "x.net.xml"
    target.write_text("old")
    with pytest.raises(ConversionError) as info:
        convert.build_net(CURVE, target)
    msg = str(info.value)
    assert "netconvert failed" in msg and "no-such-option" in msg and "\n" not in msg
    assert target.read_text() == "old"  # nothing already written is lost


def test_check_network_catches_a_short_lane(tmp_path):
    net = convert.build_net(CURVE, tmp_path / "c.net.xml")
    text = net.read_text().replace('length="30.0000"', 'length="29.0000"')
    assert 'length="29.0000"' in text
    net.write_text(text)
    with pytest.raises(ConversionError, match=r"a__b_0 is 29\.0000 m long"):
        convert.check_network(CURVE, net)


def test_check_network_catches_a_missing_connection(tmp_path):
    net = convert.build_net(DEAD_END, tmp_path / "d.net.xml")
    lines = [
        ln for ln in net.read_text().splitlines() if '<connection from="b__x" to="x__b"' not in ln
    ]
    lines = [ln for ln in lines if '<connection from="x__b" to="b__x"' not in ln]
    net.write_text("\n".join(lines))
    with pytest.raises(ConversionError, match="no connection"):
        convert.check_network(DEAD_END, net)


def test_convert_writes_a_loadable_scenario(tmp_path):
    src = tmp_path / "deadend.xml"
    from agvsumo.layout import write_layout

    write_layout(DEAD_END, src)
    net, cfg = convert.convert_layout(read_layout(src), tmp_path / "out")
    assert net == tmp_path / "out" / "deadend.net.xml" and cfg.name == "deadend.sumocfg"
    from agvsumo.sumo.scenario import load_scenario

    scen = load_scenario(cfg)
    assert scen.layout == DEAD_END and scen.net == net
    assert scen.agvs == 2 and scen.start == ("a", "b")  # park first, then plain
    proc = subprocess.run(
        [str(convert.netconvert_binary().with_name("sumo")), "-c", str(cfg), "--end", "20"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr


def test_cli_convert_bad_layout_keeps_existing_files(tmp_path):
    good = tmp_path / "deadend.xml"
    from agvsumo.layout import write_layout

    write_layout(DEAD_END, good)
    out = tmp_path / "out"

    def run(*a):
        return subprocess.run(
            [sys.executable, "-m", "agvsumo", *a],
            capture_output=True,
            text=True,
        )

    assert run("convert", str(good), "-o", str(out)).returncode == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    good.write_text(good.read_text().replace('type="pick"', 'type="pik"'))
    proc = run("convert", str(good), "-o", str(out))
    assert proc.returncode == 1
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert "deadend.xml:" in proc.stderr and "'pik'" in proc.stderr
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
