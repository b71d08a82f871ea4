"""Importers: each mapping rule of openTCS plant models and LIF files, malformed files,
and the import command (one-line errors, one line per warning)."""

import itertools
import json
import math
import tomllib

import numpy as np
import pytest
from helpers import cli

from agvsumo.errors import LayoutError
from agvsumo.layout import STATION_ID, Block, read_layout
from agvsumo.layout.importers import import_comment, parse_any, write_import
from agvsumo.layout.importers.draft import safe_ids
from agvsumo.layout.importers.nurbs import nurbs, nurbs_length, nurbs_point

# ---------------------------------------------------------------- openTCS documents

BOX = (
    '<maxVehicleBoundingBox length="1000" width="1000" height="1000" '
    'referenceOffsetX="0" referenceOffsetY="0"/>'
)
SQUARE = {"P1": (0, 0), "P2": (10000, 0), "P3": (10000, 10000), "P4": (0, 10000)}


def point(name, x, y, kind="HALT_POSITION", inner="", attrs=""):
    return (
        f'<point name="{name}" positionX="{x}" positionY="{y}" positionZ="0" type="{kind}"'
        f"{attrs}>{BOX}{inner}</point>\n"
    )


def path(a, b, length=10000, v=1000, rv=0, locked="false", name=None, inner=""):
    name = name or f"{a} --- {b}"
    return (
        f'<path name="{name}" sourcePoint="{a}" destinationPoint="{b}" length="{length}" '
        f'maxVelocity="{v}" maxReverseVelocity="{rv}" locked="{locked}">{inner}</path>\n'
    )


def ltype(name, *ops):
    inner = "".join(f'<allowedOperation name="{op}"/>' for op in ops)
    return f'<locationType name="{name}">{inner}</locationType>\n'


def location(name, kind, pt, *ops, locked="false"):
    inner = "".join(f'<allowedOperation name="{op}"/>' for op in ops)
    return (
        f'<location name="{name}" positionX="0" positionY="0" positionZ="0" locked="{locked}" '
        f'type="{kind}"><link point="{pt}">{inner}</link></location>\n'
    )


def model(points="", paths="", rest="", version="7.0.0", square=True, ops=True):
    """A plant model: by default the square P1 -> P2 -> P3 -> P4 -> P1 (10 m sides) with a
    pick location at P2 and a drop location at P4, plus the given elements."""
    if square:
        points = "".join(point(n, x, y) for n, (x, y) in SQUARE.items()) + points
        loop = ["P1", "P2", "P3", "P4", "P1"]
        paths = "".join(path(a, b) for a, b in itertools.pairwise(loop)) + paths
    if ops:
        rest = (
            ltype("Transfer", "Load cargo", "Unload cargo")
            + location("Src", "Transfer", "P2", "Load cargo")
            + location("Dst", "Transfer", "P4", "Unload cargo")
            + rest
        )
    return (
        f'<?xml version="1.0" encoding="UTF-8"?>\n<model version="{version}" name="t">\n'
        f"{points}{paths}{rest}</model>\n"
    ).encode()


def imp(data, *mapping, **kw):
    return parse_any(data, "t.xml", list(mapping), **kw)


def seg(layout, a, b):
    (found,) = [s for s in layout.segments if {s.start, s.end} == {a, b}]
    return found


def notices(result):
    return "\n".join(n.message for n in result.notices)


def line_of(data: bytes, needle: str) -> int:
    """The line of the document that holds ``needle`` (1-based)."""
    lines = data.decode().splitlines()
    (index,) = [i for i, text in enumerate(lines) if needle in text]
    return index + 1


# ---------------------------------------------------------------- openTCS mapping


def test_positions_lengths_and_speeds_from_mm():
    data = model(point("P5", 20000, 5000), path("P2", "P5", 12000, v=500) + path("P5", "P3", 11000))
    r = imp(data)
    assert r.format == "openTCS plant model 7.0.0"
    st = r.layout.stations["P5"]
    assert (st.x, st.y) == (20.0, 5.0)
    s = seg(r.layout, "P2", "P5")
    assert (s.start, s.end, s.length, s.speed, s.bidirectional) == ("P2", "P5", 12.0, 0.5, False)
    assert seg(r.layout, "P1", "P2").speed == 1.0


def test_reverse_velocity_makes_a_bidirectional_segment_at_the_lower_speed():
    r = imp(model(point("P5", 20000, 0), path("P2", "P5", v=600, rv=300)))
    s = seg(r.layout, "P2", "P5")
    assert s.bidirectional and s.speed == 0.3
    assert set(r.layout.graph.successors("P5")) == {"P2"}
    assert "'P2 --- P5' (0.6/0.3 m/s)" in notices(r)


def test_opposite_paths_are_one_bidirectional_segment():
    same = imp(model(point("P5", 20000, 0), path("P2", "P5") + path("P5", "P2")))
    assert len(same.layout.segments) == 5
    assert seg(same.layout, "P2", "P5").bidirectional
    assert "opposite" not in notices(same)
    differ = imp(model(point("P5", 20000, 0), path("P2", "P5") + path("P5", "P2", 10500, v=800)))
    s = seg(differ.layout, "P2", "P5")
    assert s.bidirectional and s.length == 10.5 and s.speed == 0.8
    assert "path 'P2 --- P5' + path 'P5 --- P2'" in notices(differ)


def test_locked_and_speedless_paths_are_left_out_with_a_notice():
    r = imp(model(paths=path("P1", "P3", 14143, locked="true") + path("P3", "P1", 14143, v=0)))
    assert len(r.layout.segments) == 4
    assert not r.layout.graph.has_edge("P1", "P3") and not r.layout.graph.has_edge("P3", "P1")
    text = notices(r)
    assert "locked paths left out (1): 'P1 --- P3'" in text
    assert "no speed either way left out (1): 'P3 --- P1'" in text


def test_a_path_drivable_backward_only_is_one_way_against_its_drawing():
    r = imp(model(point("P5", 20000, 0), path("P2", "P5") + path("P3", "P5", 14143, v=0, rv=400)))
    s = seg(r.layout, "P3", "P5")
    assert (s.start, s.end, s.speed, s.bidirectional) == ("P5", "P3", 0.4, False)
    assert "backward only" in notices(r)


def test_location_operations_and_park_positions_set_types():
    rest = (
        ltype("Charger", "CHARGE", "NOP")
        + location("Ch", "Charger", "P3")
        + location("Both", "Transfer", "P1")  # no link operations: all of its type's
        + location("Shut", "Transfer", "P3", "Load cargo", locked="true")
    )
    r = imp(
        model(
            point("K", 5000, -5000, "PARK_POSITION"),
            path("P1", "K", 7072) + path("K", "P2", 7072),
            rest,
        )
    )
    kinds = {s.id: set(s.types) for s in r.layout}
    assert kinds == {
        "P1": {"pick", "drop"},
        "P2": {"pick"},
        "P3": {"charge"},
        "P4": {"drop"},
        "K": {"park"},
    }
    assert "locked locations not used (1): 'Shut'" in notices(r)
    assert "NOP" not in notices(r)


def test_map_option_names_the_type_of_other_operations():
    rest = (
        ltype("Station", "Fetch", "Deliver", "Paint")
        + location("F", "Station", "P2")
        + (location("D", "Station", "P4"))
    )
    data = model(rest=rest, ops=False)
    with pytest.raises(LayoutError) as err:
        imp(data)
    assert "has no pick station" in str(err.value) and "'Fetch'" in str(err.value)
    assert "--map" in str(err.value)
    r = imp(data, ("fetch", "pick"), ("Deliver", "drop"), ("Paint", "none"), ("Weld", "park"))
    assert r.layout.picks == ["P2", "P4"] and r.layout.drops == ["P2", "P4"]
    text = notices(r)
    assert "Paint" not in text.replace("--map 'Paint'", "")
    assert "--map 'Weld' matches no operation" in text
    over = imp(model(), ("Load cargo", "drop"), ("Unload cargo", "pick"))
    assert over.layout.picks == ["P4"] and over.layout.drops == ["P2"]


def test_vehicles_give_the_default_fleet_size():
    vehicle = (
        '<vehicle name="V{n}" energyLevelCritical="1" energyLevelGood="2" '
        'energyLevelFullyRecharged="3" energyLevelSufficientlyRecharged="2" maxVelocity="1" '
        'maxReverseVelocity="1"><boundingBox length="1" width="1" height="1" '
        'referenceOffsetX="0" referenceOffsetY="0"/></vehicle>\n'
    )
    r = imp(model(rest="".join(vehicle.format(n=n) for n in range(3))))
    assert r.agvs == 3 and "3 vehicles give the default fleet size" in notices(r)
    assert imp(model()).agvs is None


def test_blocks_become_layout_blocks(tmp_path):
    rest = (
        '<block name="B1" type="SINGLE_VEHICLE_ONLY"><member name="P1"/>'
        '<member name="P1 --- P2"/><member name="Src"/></block>\n'
        '<block name="B 2" type="SAME_DIRECTION_ONLY"><member name="P2 --- P3"/></block>\n'
        '<block name="B3" type="SAME_DIRECTION_ONLY"><member name="P1 --- P3"/></block>\n'
    )
    r = imp(model(paths=path("P1", "P3", 14143, locked="true"), rest=rest))
    b1, b2 = r.layout.blocks
    assert b1 == Block("B1", "single-vehicle", ("P1", "P2"), (("P1", "P2"),))
    assert b2 == Block("B_2", "same-direction", (), (("P2", "P3"),))
    assert "blocks with no member left, not used (1): 'B3'" in notices(r)  # its path is locked
    assert "block names written as valid ids (1): 'B 2' -> 'B_2'" in notices(r)
    # written as <block> elements and read back the same
    write_import(r, tmp_path / "b.xml")
    assert read_layout(tmp_path / "b.xml").blocks == r.layout.blocks


def test_an_unknown_block_type_is_a_one_line_error():
    rest = '<block name="B1" type="FIRST_COME"><member name="P1"/></block>\n'
    with pytest.raises(LayoutError, match="block 'B1': type 'FIRST_COME' is none of"):
        imp(model(rest=rest))


def test_ids_are_mapped_to_distinct_valid_station_ids(tmp_path):
    names = ["Point 1", "Point_1", "Point/1", "Tür 2", "__x__"]
    pts = "".join(point(n, 20000 + 1000 * i, 0) for i, n in enumerate(names))
    chain = ["P2", *names, "P3"]
    paths = "".join(path(a, b, 20000) for a, b in itertools.pairwise(chain))
    r = imp(model(pts, paths))
    ids = [s.id for s in r.layout]
    assert len(set(ids)) == len(ids) and all(STATION_ID.fullmatch(i) for i in ids)
    assert r.layout.stations["Point_1"]  # a valid name is kept as it is
    assert set(r.renamed) == {"Point 1", "Point/1", "Tür 2", "__x__"}
    assert r.renamed["Tür 2"] == "Tur_2"
    assert r.renamed == imp(model(pts, paths)).renamed  # deterministic
    out = write_import(r, tmp_path / "t.xml")
    text = out.read_text()
    for old, new in r.renamed.items():
        assert f"Renamed: {old!r} -> {new!r}" in text
    assert read_layout(out) == r.layout


def test_safe_ids_never_collide():
    names = ["a b", "a_b", "a-b", "a?b", "a  b", "a_b-2", "ä b", "", "_"]
    ids = safe_ids(names)
    assert len(set(ids.values())) == len(names)
    assert all(STATION_ID.fullmatch(v) for v in ids.values())
    assert ids["a_b"] == "a_b" and ids["a_b-2"] == "a_b-2" and ids["a-b"] == "a-b"


def test_lengths_are_never_shorter_than_the_straight_line():
    rounded = imp(
        model(point("P5", 20000, 5000), path("P2", "P5", 11180) + path("P5", "P3", 11180))
    )
    assert seg(rounded.layout, "P2", "P5").length == pytest.approx(math.hypot(10, 5))
    assert "shorter" not in notices(rounded)  # 11180 mm is 11.1803... m rounded
    short = imp(model(point("P5", 20000, 5000), path("P2", "P5", 5000) + path("P5", "P3", 0)))
    assert seg(short.layout, "P2", "P5").length == pytest.approx(math.hypot(10, 5))
    assert seg(short.layout, "P5", "P3").length == pytest.approx(math.hypot(10, 5))
    assert "path 'P2 --- P5' (5 m < 11.18 m)" in notices(short)
    assert "paths of length 0, the straight line used (1): 'P5 --- P3'" in notices(short)


def test_model_version_6_reads_and_other_versions_are_refused():
    v6 = model(version="6.0.0").replace(
        b"</point>",
        b'<pointLayout positionX="0" positionY="0" labelOffsetX="-10" '
        b'labelOffsetY="-20" layerId="0"/></point>',
    )
    assert imp(v6).format == "openTCS plant model 6.0.0"
    assert len(imp(v6).layout.stations) == 4
    for version in ("5.0.0", "8.0.0", "0.0.4", "seven"):
        with pytest.raises(LayoutError, match=f"version '{version}' is not supported") as err:
            imp(model(version=version))
        assert err.value.line == 2


@pytest.mark.parametrize(
    "extra, needle, marker",
    [
        (dict(paths=path("P1", "P9")), "path 'P1 --- P9' names unknown point 'P9'", "P1 --- P9"),
        (dict(rest=location("L", "Transfer", "P7")), "linked to unknown point 'P7'", '"P7"'),
        (dict(rest=location("L", "Nope", "P1")), "unknown location type 'Nope'", '"Nope"'),
        (
            dict(rest='<block name="B" type="SINGLE_VEHICLE_ONLY"><member name="Q"/></block>'),
            "block 'B' names unknown member 'Q'",
            '"Q"',
        ),
        (
            dict(points=point("P5", 1, 1, inner='<outgoingPath name="P5 --- P8"/>')),
            "point 'P5' lists unknown outgoing path 'P5 --- P8'",
            '"P5"',
        ),
        (dict(points=point("P1", 5, 5)), "duplicate point 'P1'", 'name="P1" positionX="5"'),
        (dict(points=point("P5", 1, 1, "REPORT_POSITION")), "type 'REPORT_POSITION'", '"P5"'),
        (dict(paths=path("P1", "P2", v=-1, name="neg")), "maxVelocity=-1 is negative", '"neg"'),
        (dict(points=point("P5", "x", 1)), "positionX='x' is not a number", '"P5"'),
    ],
)
def test_bad_references_and_values_name_the_element_and_line(extra, needle, marker):
    data = model(**extra)
    with pytest.raises(LayoutError) as err:
        imp(data)
    assert needle in err.value.message
    assert err.value.source == "t.xml" and err.value.line == line_of(data, marker)


def test_an_invalid_result_gets_the_validators_error_at_the_source_element():
    data = model(point("P5", 20000, 0), path("P2", "P5"))  # P5: a dead end, one way in
    with pytest.raises(LayoutError) as err:
        imp(data)
    assert "'P5' (cannot reach them)" in err.value.message
    assert err.value.line == line_of(data, 'name="P5"')
    lonely = model(point("P6", 20000, 0))
    with pytest.raises(LayoutError, match="station 'P6' is on no segment") as err:
        imp(lonely)
    assert err.value.line == line_of(lonely, 'name="P6"')
    with pytest.raises(LayoutError, match="both ends are at"):
        imp(model(point("P7", 10000, 0), path("P2", "P7", 0) + path("P7", "P3")))


def test_what_agvsumo_cannot_use_is_listed_one_line_each():
    env = '<vehicleEnvelope key="e"><vertex x="0" y="0"/></vehicleEnvelope>'
    prop = '<property name="k" value="v"/>'
    peripheral = (
        '<peripheralOperation name="open" locationName="Src" executionTrigger="AFTER_ALLOCATION" '
        'completionRequired="false"/>'
    )
    pts = point("P5", 20000, 0, inner=env + prop, attrs=' vehicleOrientationAngle="90.0"')
    r = imp(model(pts, path("P2", "P5", rv=1000, inner=peripheral + env)))
    text = notices(r)
    for needle in (
        "vehicle envelopes not used (2): point 'P5' (e), path 'P2 --- P5' (e)",
        "properties not used (1): point 'P5': k='v'",
        "vehicle orientations not used (1): 'P5' (90.0 deg)",
        "peripheral operations not used (1): 'open' on path 'P2 --- P5'",
    ):
        assert needle in text
    assert all("\n" not in str(n) for n in r.notices)
    assert all(str(n).startswith("t.xml") for n in r.notices)


# ---------------------------------------------------------------- LIF documents


def node(nid, x, y, *actions, types=("VT1",), **props):
    acts = [{"actionType": a, "blockingType": "HARD"} for a in actions]
    vtnp = [{"vehicleTypeId": t, **({"actions": acts} if acts else {}), **props} for t in types]
    return {"nodeId": nid, "nodePosition": {"x": x, "y": y}, "vehicleTypeNodeProperties": vtnp}


def edge(a, b, eid=None, types=None, **props):
    types = types or {"VT1": {}}
    vtep = [{"vehicleTypeId": t, "rotationAllowed": False, **p, **props} for t, p in types.items()]
    return {
        "edgeId": eid or f"{a}-{b}",
        "startNodeId": a,
        "endNodeId": b,
        "vehicleTypeEdgeProperties": vtep,
    }


LIF_SQUARE = [
    node("N1", 0, 0),
    node("N2", 10, 0, "pick"),
    node("N3", 10, 10),
    node("N4", 0, 10, "drop"),
]
LIF_LOOP = [edge("N1", "N2"), edge("N2", "N3"), edge("N3", "N4"), edge("N4", "N1")]


def layout(nodes=(), edges=(), stations=None, lid="L1", square=True):
    lay = {
        "layoutId": lid,
        "layoutVersion": "1",
        "nodes": (LIF_SQUARE if square else []) + list(nodes),
        "edges": (LIF_LOOP if square else []) + list(edges),
    }
    if stations is not None:
        lay["stations"] = list(stations)
    return lay


def lif(*layouts, version="1.0.0"):
    meta = {
        "projectIdentification": "t",
        "creator": "t",
        "exportTimestamp": "x",
        "lifVersion": version,
    }
    return json.dumps(
        {"metaInformation": meta, "layouts": list(layouts) or [layout()]}, indent=2
    ).encode()


def limp(data, *mapping, **kw):
    return parse_any(data, "t.lif.json", list(mapping), **kw)


# ---------------------------------------------------------------- LIF mapping


def test_lif_nodes_edges_and_the_speed_of_the_vehicle_type():
    both = ("VT1", "VT2")
    nodes = [
        node("N1", 0, 0, types=both),
        node("N2", 10, 0, "pick", types=both),
        node("N3", 10, 10, types=both),
        node("N4", 0, 10, "drop", types=both),
        node("N5", 20, 0),
    ]
    speeds = {"VT1": {"maxSpeed": 0.8}, "VT2": {"maxSpeed": 1.5}}
    loop = [edge(e["startNodeId"], e["endNodeId"], types=speeds) for e in LIF_LOOP]
    data = lif(layout(nodes, [*loop, edge("N2", "N5"), edge("N5", "N3")], square=False))
    r = limp(data)
    assert "vehicle type 'VT1'" in r.format
    assert (r.layout.stations["N5"].x, r.layout.stations["N5"].y) == (20.0, 0.0)
    assert seg(r.layout, "N1", "N2").speed == 0.8 and seg(r.layout, "N2", "N5").speed is None
    assert "vehicle types ['VT1', 'VT2']: imported for 'VT1' (choose with --vehicle-type)" in (
        notices(r)
    )
    r2 = limp(data, vehicle_type="VT2")
    assert set(r2.layout.stations) == {"N1", "N2", "N3", "N4"}
    assert seg(r2.layout, "N1", "N2").speed == 1.5
    assert "nodes not for vehicle type 'VT2' left out (1): 'N5'" in notices(r2)
    assert "edges not for vehicle type 'VT2' left out (2): 'N2-N5', 'N5-N3'" in notices(r2)
    with pytest.raises(LayoutError, match=r"no vehicle type 'VT3' \(it has \['VT1', 'VT2'\]\)"):
        limp(data, vehicle_type="VT3")


def test_lif_vehicle_type_default_is_the_first_and_others_are_left_out():
    vt2 = [node("N5", 20, 0, types=("VT2",)), node("N6", 20, 10, types=("VT2",))]
    edges = [
        edge("N5", "N6", types={"VT2": {}}),
        edge("N6", "N5", types={"VT2": {}}),
        edge("N2", "N5", types={"VT1": {}}),
    ]
    r = limp(lif(layout(vt2, edges)))
    assert set(r.layout.stations) == {"N1", "N2", "N3", "N4"}
    text = notices(r)
    assert "nodes not for vehicle type 'VT1' left out (2): 'N5', 'N6'" in text
    assert "edges not for vehicle type 'VT1' left out (2)" in text
    assert "edges to nodes not for vehicle type 'VT1' left out (1): 'N2-N5'" in text


def test_lif_opposite_edges_are_one_bidirectional_segment():
    r = limp(lif(layout([node("N5", 20, 0)], [edge("N2", "N5"), edge("N5", "N2")])))
    s = seg(r.layout, "N2", "N5")
    assert s.bidirectional and len(r.layout.segments) == 5


def half_circle_trajectory():
    """From (0, 0) below the centre (5, 0) to (10, 0): two rational quarter arcs, radius 5."""
    r2 = math.sqrt(2)
    pts = [(0, 0, r2), (0, -5, 1), (5, -5, r2), (10, -5, 1), (10, 0, r2)]
    return {
        "degree": 2,
        "knotVector": [0, 0, 0, 0.5, 0.5, 1, 1, 1],
        "controlPoints": [{"x": x, "y": y, "weight": w} for x, y, w in pts],
    }


def test_nurbs_evaluator_draws_an_exact_circle_and_its_length():
    t = half_circle_trajectory()
    pts = [(c["x"], c["y"]) for c in t["controlPoints"]]
    curve = nurbs(2, t["knotVector"], pts, [c["weight"] for c in t["controlPoints"]])
    for u in np.linspace(0, 1, 41):
        x, y = nurbs_point(curve, u)
        assert math.hypot(x - 5, y) == pytest.approx(5, abs=1e-12)
        assert y <= 1e-12
    assert nurbs_point(curve, 0.5) == pytest.approx((5, -5))
    assert nurbs_length(curve) == pytest.approx(5 * math.pi, rel=1e-9)


def test_nurbs_evaluator_matches_a_bezier_and_a_polyline():
    ctrl = np.array([(0, 0), (2, 6), (8, -3), (10, 1)], dtype=float)
    curve = nurbs(3, [0, 0, 0, 0, 1, 1, 1, 1], ctrl.tolist(), [1, 1, 1, 1])
    u = np.linspace(0, 1, 200_001)[:, None]
    bern = (
        (1 - u) ** 3 * ctrl[0]
        + 3 * (1 - u) ** 2 * u * ctrl[1]
        + 3 * (1 - u) * u**2 * ctrl[2]
        + u**3 * ctrl[3]
    )
    for k in (0, 50_000, 123_456, 200_000):
        assert nurbs_point(curve, float(u[k, 0])) == pytest.approx(tuple(bern[k]), abs=1e-12)
    polyline = float(np.sum(np.hypot(*np.diff(bern, axis=0).T)))
    assert nurbs_length(curve) == pytest.approx(polyline, rel=1e-8)
    line = nurbs(1, [0, 0, 0.3, 1, 1], [(0, 0), (3, 4), (3, 10)], [1, 1, 1])
    assert nurbs_length(line) == pytest.approx(5 + 6, rel=1e-12)
    # weights scale away: the same curve for all weights multiplied by 7
    heavy = nurbs(3, [0, 0, 0, 0, 1, 1, 1, 1], ctrl.tolist(), [7, 7, 7, 7])
    assert nurbs_length(heavy) == pytest.approx(nurbs_length(curve), rel=1e-12)


def test_lif_trajectory_length_along_the_curve_never_below_the_straight_line():
    arc = edge("N1", "N2", trajectory=half_circle_trajectory())
    r = limp(lif(layout(edges=[arc], nodes=[], square=True)).replace(b'"N1-N2"', b'"arc"', 1))
    # the loop's own N1-N2 edge comes first; the arc is a second N1 -> N2 and left out
    assert "tracks left out" in notices(r)
    lay = layout(square=False, nodes=LIF_SQUARE, edges=[arc, *LIF_LOOP[1:]])
    r = limp(lif(lay))
    assert seg(r.layout, "N1", "N2").length == pytest.approx(5 * math.pi, rel=1e-9)
    small = {
        "degree": 1,
        "knotVector": [0, 0, 1, 1],
        "controlPoints": [{"x": 0, "y": 0}, {"x": 1, "y": 0}],
    }
    short = limp(
        lif(
            layout(
                square=False,
                nodes=LIF_SQUARE,
                edges=[edge("N1", "N2", trajectory=small), *LIF_LOOP[1:]],
            )
        )
    )
    assert seg(short.layout, "N1", "N2").length == 10.0
    assert "trajectories not ending at their nodes (their length still used) (1)" in notices(short)
    assert "lengths shorter than the straight line" in notices(short)


@pytest.mark.parametrize(
    "trajectory, needle",
    [
        (
            {"degree": 2, "knotVector": [0, 0, 1, 1], "controlPoints": [{"x": 0, "y": 0}] * 3},
            "knotVector has 4 values, expected 6",
        ),
        (
            {"degree": 1, "knotVector": [0, 1, 0.5, 1], "controlPoints": [{"x": 0, "y": 0}] * 2},
            "not non-decreasing",
        ),
        (
            {"degree": 1.5, "knotVector": [0, 0, 1, 1], "controlPoints": [{"x": 0, "y": 0}] * 2},
            "degree 1.5",
        ),
        (
            {
                "knotVector": [0, 0, 1, 1],
                "controlPoints": [{"x": 0, "y": 0, "weight": 0}, {"x": 10, "y": 0}],
            },
            "positive",
        ),
        (
            {"knotVector": [0, 0, 1, 1], "controlPoints": [{"x": "0", "y": 0}] * 2},
            "'x' must be a number",
        ),
    ],
)
def test_lif_bad_trajectories_are_one_line_errors(trajectory, needle):
    lay = layout(
        square=False,
        nodes=LIF_SQUARE,
        edges=[edge("N1", "N2", trajectory=trajectory), *LIF_LOOP[1:]],
    )
    data = lif(lay)
    with pytest.raises(LayoutError) as err:
        limp(data)
    assert needle in err.value.message and "edge 'N1-N2' trajectory" in err.value.message
    assert err.value.line == line_of(data, '"edgeId": "N1-N2"')


def test_lif_node_actions_and_stations_set_types():
    nodes = [node("N5", 20, 0, "startCharging"), node("N6", 20, 10, "wrap")]
    edges = [edge("N2", "N5"), edge("N5", "N6"), edge("N6", "N3")]
    stations = [
        {"stationId": "S1", "interactionNodeIds": ["N3"]},
        {"stationId": "S2", "interactionNodeIds": ["N2"], "stationHeight": 0.5},
    ]
    data = lif(layout(nodes, edges, stations))
    r = limp(data)
    kinds = {s.id: set(s.types) for s in r.layout}
    assert kinds == {
        "N1": set(),
        "N2": {"pick"},
        "N3": {"pick", "drop"},
        "N4": {"drop"},
        "N5": {"charge"},
        "N6": set(),
    }
    text = notices(r)
    assert "actions that set no station type (add --map ACTION=TYPE) (1): 'wrap' at 'N6'" in text
    assert "taken as both (add --map STATION_ID=TYPE) (1): 'N3' of 'S1'" in text
    assert "station heights not used (1): 'S2'" in text
    mapped = limp(data, ("wrap", "park"), ("S1", "drop"), ("s2", "none"))
    assert mapped.layout.stations["N6"].types == {"park"}
    assert mapped.layout.stations["N3"].types == {"drop"}
    assert mapped.layout.stations["N2"].types == {"pick"}
    assert "taken as both" not in notices(mapped)


def test_lif_layout_choice():
    two = lif(
        layout(lid="L1"),
        layout(
            lid="L2",
            square=False,
            nodes=[dict(n, nodeId=n["nodeId"] + "b") for n in LIF_SQUARE],
            edges=[edge(e["startNodeId"] + "b", e["endNodeId"] + "b") for e in LIF_LOOP],
        ),
    )
    with pytest.raises(LayoutError, match=r"holds 2 layouts \['L1', 'L2'\]: choose one with"):
        limp(two)
    r = limp(two, layout_id="L2")
    assert set(r.layout.stations) == {"N1b", "N2b", "N3b", "N4b"} and r.layout.name == "L2"
    assert "layouts not imported (the file holds 2): ['L1']" in notices(r)
    with pytest.raises(LayoutError, match="no layout 'L3'"):
        limp(two, layout_id="L3")


def test_lif_edges_into_other_layouts_several_maps_and_orientations_are_notices():
    nodes = [dict(node("N5", 20, 0, theta=1.0), mapId="M2")]
    square = [dict(n, mapId="M1") for n in LIF_SQUARE]
    edges = [
        edge("N2", "N5", vehicleOrientation=math.pi),
        edge("N5", "N3", rotationAllowed=True),
        edge("N3", "X1", loadRestriction={"loaded": True, "unloaded": False}),
    ]
    other = {"layoutId": "L2", "layoutVersion": "1", "nodes": [node("X1", 0, 0)], "edges": []}
    r = limp(lif(layout(square + nodes, LIF_LOOP + edges, square=False), other), layout_id="L1")
    text = notices(r)
    assert "nodes on 2 maps ['M1', 'M2'] imported into one plane" in text
    assert "edges into other layouts left out (1): 'N3-X1'" in text
    assert "vehicle orientations and rotations not used (2): edge 'N2-N5', edge 'N5-N3'" in text
    assert "vehicle orientations not used (1): node 'N5' (theta)" in text
    assert "has no 'stations' list" in text


@pytest.mark.parametrize(
    "data, needle, line",
    [
        (b'{"layouts": [\n  {"layoutId": \n}', "not valid JSON", 3),
        (lif(version="2.0.0"), "LIF version '2.0.0' is not supported", None),
        (b'{"layouts": []}', "the LIF file has no 'metaInformation'", None),
        (
            lif(layout(edges=[edge("N1", "N9")])),
            "edge 'N1-N9' ends at unknown node 'N9'",
            '"edgeId": "N1-N9"',
        ),
        (
            lif(layout(edges=[edge("N8", "N1")])),
            "edge 'N8-N1' starts at unknown node 'N8'",
            '"edgeId": "N8-N1"',
        ),
        (
            lif(layout(stations=[{"stationId": "S", "interactionNodeIds": ["Q"]}])),
            "station 'S' names unknown interaction node 'Q'",
            '"stationId": "S"',
        ),
        (
            lif(layout(nodes=[{"nodeId": "N7", "nodePosition": {"x": "1", "y": 0}}])),
            "node 'N7' nodePosition: 'x' must be a number",
            '"nodeId": "N7"',
        ),
        (lif(layout(nodes=[node("N1", 3, 3)])), "duplicate node 'N1'", None),
        (lif(layout(edges=[edge("N1", "N1")])), "leads from 'N1' to itself", '"edgeId": "N1-N1"'),
    ],
)
def test_lif_malformed_files_name_the_element_and_line(data, needle, line):
    with pytest.raises(LayoutError) as err:
        limp(data)
    assert needle in err.value.message
    expected = line_of(data, line) if isinstance(line, str) else line
    assert err.value.source == "t.lif.json" and err.value.line == expected


# ---------------------------------------------------------------- detection, the command


def test_formats_are_told_apart_by_content_not_name(tmp_path):
    for name, data in (("a.json", model()), ("b.xml", lif()), ("c", model())):
        (tmp_path / name).write_bytes(data)
    from agvsumo.layout.importers import load_any

    assert load_any(tmp_path / "a.json").format.startswith("openTCS")
    assert load_any(tmp_path / "b.xml").format.startswith("LIF")
    own = load_any("networks/warehouse.xml")
    assert not own.imported and own.layout == read_layout("networks/warehouse.xml")


def test_round_trip_keeps_stations_segments_lengths_and_types(tmp_path):
    data = model(
        point("P5", 20000, 5000, "PARK_POSITION"),
        path("P2", "P5", 12345, v=700) + path("P5", "P3", 11181, rv=500),
    )
    r = imp(data)
    out = write_import(r, tmp_path / "t.xml")
    back = read_layout(out)
    assert back == r.layout  # name, stations (positions, types), segments (all fields)
    assert [s.length for s in back.segments] == [s.length for s in r.layout.segments]
    assert "Imported by agvsumo from t.xml (openTCS plant model 7.0.0)" in import_comment(r)


def one_line_error(proc):
    assert proc.returncode != 0
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().count("\n") == 0, proc.stderr
    return proc.stderr


@pytest.mark.parametrize(
    "text, needle",
    [
        (b"<model version='7.0.0' name='x'><point", "not well-formed XML"),
        (b"{ nope", "not valid JSON"),
        (b"<model version='4.0.0' name='x'/>", "openTCS model version '4.0.0' is not supported"),
        (b"<graph/>", "root element <graph> is none of"),
        (b"hello", "not XML nor JSON"),
        (b"", "empty file"),
        (model(paths=path("P1", "P9")), "path 'P1 --- P9' names unknown point 'P9'"),
        (lif(layout(edges=[edge("N1", "N9")])), "edge 'N1-N9' ends at unknown node 'N9'"),
    ],
)
def test_bad_files_are_one_line_errors(text, needle, tmp_path):
    bad = tmp_path / "bad.file"
    bad.write_bytes(text)
    commands = ("import", "convert", "show") if b"P9" in text or b"N9" in text else ("import",)
    for command in commands:
        err = one_line_error(cli(command, bad, "-o", tmp_path / "out"))
        assert err.startswith(f"agvsumo: error: {bad}") and needle in err
    assert not (tmp_path / "out").exists()


def test_import_command_writes_the_layout_and_one_line_per_warning(tmp_path):
    src = tmp_path / "m.xml"
    src.write_bytes(
        model(
            point("P 5", 20000, 0),
            path("P2", "P 5", rv=500, locked="true")
            + path("P2", "P 5", name="fwd")
            + path("P 5", "P3", 14143),
        )
    )
    proc = cli("import", src, "-o", tmp_path / "sub" / "out.xml", "--layout", "x")
    assert proc.returncode == 0, proc.stderr
    warnings = proc.stderr.strip().splitlines()
    assert all(w.startswith(f"agvsumo: warning: {src}") for w in warnings)
    assert any("locked paths left out (1): 'P2 --- P 5'" in w for w in warnings)
    assert any("'P 5' -> 'P_5'" in w for w in warnings)
    assert any("--layout not used for openTCS" in w for w in warnings)
    assert "5 stations (1 pick, 1 drop, 0 park, 0 charge), 6 segments (0 bidi" in proc.stdout
    assert read_layout(tmp_path / "sub" / "out.xml").stations["P_5"].x == 20.0


def test_convert_takes_the_fleet_size_from_the_vehicles(tmp_path):
    vehicle = (
        '<vehicle name="V{n}" energyLevelCritical="1" energyLevelGood="2" '
        'energyLevelFullyRecharged="3" energyLevelSufficientlyRecharged="2" maxVelocity="1" '
        'maxReverseVelocity="1"><boundingBox length="1" width="1" height="1" '
        'referenceOffsetX="0" referenceOffsetY="0"/></vehicle>\n'
    )
    src = tmp_path / "t.xml"  # the model's own name is t: the layout would replace it
    src.write_bytes(model(rest=vehicle.format(n=1) + vehicle.format(n=2) + vehicle.format(n=3)))
    proc = cli("convert", src, "-o", tmp_path)
    *warnings, err = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert err == f"agvsumo: error: {src}: writing the imported layout would replace its source"
    assert all(w.startswith("agvsumo: warning:") for w in warnings)
    proc = cli("convert", src, "-o", tmp_path / "s")
    assert proc.returncode == 0, proc.stderr
    settings = tomllib.loads((tmp_path / "s" / "t.agvsumo.toml").read_text())
    assert settings["fleet"]["agvs"] == 3 and settings["layout"] == "t.xml"
    assert read_layout(tmp_path / "s" / "t.xml") == imp(src.read_bytes()).layout
    cli("convert", src, "-o", tmp_path / "s2", "--agvs", "2")
    assert tomllib.loads((tmp_path / "s2" / "t.agvsumo.toml").read_text())["fleet"]["agvs"] == 2


def test_map_option_errors_are_one_line(tmp_path):
    src = tmp_path / "m.xml"
    src.write_bytes(model())
    err = one_line_error(cli("import", src, "-o", tmp_path / "o.xml", "--map", "X=shelf"))
    assert "TYPE must be one of pick drop park charge none" in err
    err = one_line_error(cli("import", src, "-o", tmp_path / "o.xml", "--map", "X"))
    assert "'X' is not name=value" in err
