"""VDA 5050 messages (issue 18): every one valid against the 2.1.0 schema of its topic, the
header counted per topic, topics and timestamps as the specification writes them."""

import re
from datetime import UTC, datetime

import jsonschema
import pytest

from agvsumo.errors import AgvsumoError
from agvsumo.sumo.scenario import AGV_VTYPE
from agvsumo.vda5050.messages import (
    Snapshot,
    Vehicle,
    connection,
    factsheet,
    schema,
    state,
    timestamp,
    visualization,
)

NOW = datetime(2026, 12, 21, 14, 30, 5, 123456, tzinfo=UTC)


def valid(topic: str, message: dict) -> None:
    validator = jsonschema.Draft202012Validator(
        schema(topic), format_checker=jsonschema.Draft202012Validator.FORMAT_CHECKER
    )
    errors = sorted(validator.iter_errors(message), key=str)
    assert not errors, [e.message for e in errors]


@pytest.mark.parametrize("version", ["2.0.0", "2.1.0"])
def test_connection_and_its_topic(version):
    v = Vehicle("agv3", manufacturer="acme", version=version)
    assert v.topic("connection") == "uagv/v2/acme/agv3/connection"
    for s in ("ONLINE", "OFFLINE", "CONNECTIONBROKEN"):
        valid("connection", connection(v, s, NOW))
    assert connection(v, "ONLINE", NOW)["version"] == version
    with pytest.raises(ValueError):
        connection(v, "GONE", NOW)
    with pytest.raises(AgvsumoError, match=re.escape("--vda-version 1.1.0: one of 2.0.0, 2.1.0")):
        Vehicle("x", version="1.1.0")


def test_headers_count_per_topic_and_timestamps_are_utc_with_milliseconds():
    v = Vehicle("agv0")
    ids = [state(v, Snapshot(0, 0, 0, False), NOW)["headerId"] for _ in range(3)]
    assert ids == [0, 1, 2]
    assert connection(v, "ONLINE", NOW)["headerId"] == 0  # a topic of its own
    assert timestamp(NOW) == "2026-12-21T14:30:05.123Z"


def test_a_state_mid_order_is_valid():
    snap = Snapshot(
        x=12.5, y=-3.0, theta=7.0, driving=True, last_node="S4", last_node_sequence=2,
        order_id="o-17", order_update_id=1, node_states=(("S5", 4, True), ("S6", 6, False)),
        edge_states=(("S4-S5", 3, True), ("S5-S6", 5, False)),
        action_states=(("a1", "pick", "FINISHED"), ("a2", "drop", "WAITING"),
                       ("a9", "dance", "FAILED", "unknown action")),
        velocity=0.8, loaded=True, battery_pct=63.25, charging=False,
        errors=(("noRouteError", "WARNING", "no segment S6 -> S9",
                 (("nodeId", "S9"), ("orderId", "o-17"))),))  # fmt: skip
    msg = state(Vehicle("agv1"), snap, NOW)
    valid("state", msg)
    assert -3.1416 < msg["agvPosition"]["theta"] < 3.1416  # 7 rad wrapped
    assert [n["nodeId"] for n in msg["nodeStates"]] == ["S5", "S6"]
    assert msg["loads"] and msg["batteryState"] == {"batteryCharge": 63.25, "charging": False}
    assert msg["errors"][0]["errorReferences"][0] == {"referenceKey": "nodeId",
                                                      "referenceValue": "S9"}  # fmt: skip


def test_an_idle_state_visualization_and_factsheet_are_valid():
    v = Vehicle("agv2")
    idle = Snapshot(1.0, 2.0, 0.0, False, last_node="P1")
    valid("state", state(v, idle, NOW))
    valid("visualization", visualization(v, idle, NOW))
    sheet = factsheet(v, AGV_VTYPE)
    valid("factsheet", sheet)
    assert sheet["physicalParameters"]["speedMax"] == float(AGV_VTYPE["maxSpeed"])
    types = {a["actionType"]: a["actionScopes"] for a in sheet["protocolFeatures"]["agvActions"]}
    assert types["pick"] == ["NODE", "EDGE"] and types["cancelOrder"] == ["INSTANT"]
    assert types["startCharging"] == ["INSTANT", "NODE"]


def test_the_factsheet_names_its_layout_and_the_layouts_top_speed_bounds_the_agvs():
    from agvsumo.layout import parse_layout

    slow = parse_layout("""<layout name="slow">
      <station id="A" x="0" y="0" type="pick"/><station id="B" x="10" y="0" type="drop"/>
      <segment from="A" to="B" speed="0.5"/><segment from="B" to="A" speed="0.8"/>
    </layout>""")
    sheet = factsheet(Vehicle("agv0"), AGV_VTYPE, layout=slow)
    valid("factsheet", sheet)
    assert "layout 'slow' (2 stations, 2 segments" in sheet["typeSpecification"][
        "seriesDescription"]  # fmt: skip
    assert sheet["physicalParameters"]["speedMax"] == min(0.8, float(AGV_VTYPE["maxSpeed"]))
