"""What real master controls send (issue 33), played into a run without a broker
(tests/vda_script.py): resent instant actions (openTCS resends one, same actionId, until a
state shows it), the 1.1 name of the instant actions' array, 2.0's nulls, rejections a
master control can attribute (VDA 5050 7.1), and payloads that are no order at all, raw
bytes as the MQTT thread queues them; every state valid against the schema, and the AGV
still drives an order afterwards."""

import json

import pytest
from helpers import SPUR_AND_CORRIDOR, make_scenario
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_vda5050_drive import CHARGER, TO_Y_AND_BACK, actions_of, instant, valid
from test_vda5050_orders import order, pick
from vda_script import play

from agvsumo.vda5050.inbound import MAX_BYTES, MAX_DEPTH, decode, nesting, normalise


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    return make_scenario(tmp_path_factory.mktemp("vda-in"), SPUR_AND_CORRIDOR, 2)


def refs_of(error) -> dict:
    return {r["referenceKey"]: r["referenceValue"] for r in error["errorReferences"]}


def test_a_resent_cancel_is_not_run_again(cfg):
    """As openTCS's driver does: the same cancelOrder every step until a state shows it,
    while the first still runs (the AGV drives on to the station it is committed to) and
    after it finished. It stays RUNNING, then FINISHED; it never FAILS."""
    msg = order(TO_Y_AND_BACK, actions={"y": [pick("p1")]})
    cancel = instant(("c1", "cancelOrder"))
    script = [(1, 0, "order", msg)] + [(t, 0, "instantActions", cancel) for t in range(6, 60, 2)]
    states = play(cfg, 1, script, 90).of(0)
    valid(states)
    seen = [actions_of(s).get("c1") for s in states if "c1" in actions_of(s)]
    assert seen[0] == "RUNNING" and seen[-1] == "FINISHED" and "FAILED" not in seen
    done = seen.index("FINISHED")
    assert done > 0 and set(seen[done:]) == {"FINISHED"}
    assert not any(e["errorType"] == "noOrderToCancel" for s in states for e in s["errors"])
    assert not states[-1]["driving"] and states[-1]["nodeStates"] == []


def test_a_resent_start_charging_is_queued_once(tmp_path):
    cfg = make_scenario(tmp_path, CHARGER, 1)
    go = order(["a", "k"])
    start = instant(("s1", "startCharging"))
    script = [(1, 0, "order", go)] + [(t, 0, "instantActions", start) for t in (60, 61, 62, 70)]
    script.append((150, 0, "instantActions", instant(("s2", "stopCharging"))))
    p = play(cfg, 1, script, 200, [("battery", "1"), ("battery_start_pct", "50")])
    states = p.of(0)
    valid(states)
    assert actions_of(states[-1]) == {"s1": "FINISHED", "s2": "FINISHED"}
    assert not states[-1]["batteryState"]["charging"]  # one charge, ended by s2
    ev = p.result.events
    assert (ev.kind == "charge").sum() == 1


def test_the_1_1_name_of_the_instant_actions_array_cancels_an_order(cfg):
    msg = order(TO_Y_AND_BACK, actions={"y": [pick("p1")]})
    legacy = instant(("c1", "cancelOrder"))
    legacy["version"] = "2.0.0"
    legacy["instantActions"] = legacy.pop("actions")
    states = play(cfg, 1, [(1, 0, "order", msg), (6, 0, "instantActions", legacy)], 90).of(0)
    valid(states)
    assert actions_of(states[-1]) == {"p1": "FAILED", "c1": "FINISHED"}
    assert states[-1]["lastNodeId"] != "d" and not states[-1]["errors"]


def test_nulls_for_optional_fields_are_read_as_left_out(cfg):
    """VDA 5050 2.0's schemas allow null for optional fields; Java clients write them."""
    msg = order(["a", "f", "b"], actions={"b": [pick("p1")]})
    msg["version"] = "2.0.0"
    msg["zoneSetId"] = None
    for n in msg["nodes"]:
        n.update(nodeDescription=None, nodePosition=None)
        for a in n["actions"]:
            a.update(actionDescription=None, actionParameters=None)
    for e in msg["edges"]:
        e.update(maxSpeed=None, orientation=None, trajectory=None, length=None)
    states = play(cfg, 1, [(1, 0, "order", msg)], 60).of(0)
    valid(states)
    assert actions_of(states[-1]) == {"p1": "FINISHED"} and states[-1]["lastNodeId"] == "b"
    assert not states[-1]["errors"]


def test_a_rejection_names_the_order_update_topic_and_header(cfg):
    bad = order(["a", "f", "q"], oid="wrong-7", update=3)  # q: no station
    bad["headerId"] = 41
    states = play(cfg, 1, [(1, 0, "order", bad)], 10).of(0)
    valid(states)
    (error,) = states[-1]["errors"]
    assert error["errorType"] == "orderError"
    assert refs_of(error) == {"topic": "order", "headerId": "41", "orderId": "wrong-7",
                              "orderUpdateId": "3", "nodeId": "q"}  # fmt: skip


def test_a_failed_node_action_names_its_order_and_node(cfg):
    msg = order(
        ["a", "f", "b"],
        oid="o9",
        actions={"b": [{"actionId": "d9", "actionType": "drop", "blockingType": "HARD"}]},
    )
    states = play(cfg, 1, [(1, 0, "order", msg)], 60).of(0)
    (error,) = states[-1]["errors"]
    assert refs_of(error) == {"topic": "order", "orderId": "o9", "orderUpdateId": "0",
                              "actionId": "d9", "actionType": "drop", "nodeId": "b"}  # fmt: skip


DEEP = b"[" * 10_000 + b"]" * 10_000
BAD = [
    ("order", b"not json at all"),
    ("order", b"\xff\xfe\x00"),
    ("order", DEEP),
    ("order", b"[1, 2, 3]"),
    ("order", b'"a string"'),
    ("order", b" " * (MAX_BYTES + 1)),
    ("order", json.dumps(dict(order(["a", "f"]), nodes=[], orderUpdateId=2**32)).encode()),
    ("order", json.dumps(dict(order(["a", "f"]), nodes=[])).encode()),
    ("order", json.dumps(dict(order(["a", "f"]), orderUpdateId=2**40)).encode()),
    ("order", json.dumps({"orderId": {"nested": [1, 2]}, "orderUpdateId": "x"}).encode()),
    ("instantActions", DEEP),
    ("instantActions", json.dumps({"actions": "cancelOrder"}).encode()),
    ("instantActions", json.dumps(dict(instant(("c", "cancelOrder")), headerId=-1)).encode()),
    ("instantActions", json.dumps(instant(("c", "cancelOrder")))[:-3].encode()),
]


def test_payloads_that_are_no_message_are_refused_and_the_agv_goes_on(cfg):
    script = [(1 + k, 0, topic, raw) for k, (topic, raw) in enumerate(BAD)]
    later = len(BAD) + 2
    script.append((later, 0, "order", json.dumps(order(["a", "f", "b"])).encode()))
    p = play(cfg, 1, script, later + 40)
    states = p.of(0)
    valid(states)
    refused = [e for s in states for e in s["errors"]]
    assert refused and {e["errorType"] for e in refused} == {"validationError"}
    assert states[-1]["lastNodeId"] == "b" and states[-1]["orderId"] == "o1"
    assert all(len(e["errorDescription"]) <= 300 for e in refused)  # nothing echoed whole


def test_limits_before_parsing():
    assert nesting(b'{"a": "[[[[[[", "b": [[1]]}') == 3  # brackets in strings left out
    assert nesting(b'["\\"[[[", 1]') == 1  # an escaped quote keeps the string open
    assert "deep" in decode(b"[" * (MAX_DEPTH + 1) + b"]" * (MAX_DEPTH + 1))
    assert decode(b"[" * MAX_DEPTH + b"]" * MAX_DEPTH).startswith("not a JSON object")
    assert "limit" in decode(b"0" * (MAX_BYTES + 1))
    assert normalise("instantActions", {"instantActions": [], "x": None}) == {"actions": []}


JSON = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False)
                    | st.text(max_size=8),
                    lambda kids: st.lists(kids, max_size=4)
                    | st.dictionaries(st.text(max_size=8), kids, max_size=4),
                    max_leaves=20)  # fmt: skip
KEYS = st.sampled_from(
    [
        "orderId",
        "orderUpdateId",
        "nodes",
        "edges",
        "actions",
        "instantActions",
        "headerId",
        "version",
        "actionId",
        "nodeId",
    ]
)
OBJECTS = st.dictionaries(KEYS, JSON, max_size=6)


@settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(st.lists(st.tuples(st.sampled_from(["order", "instantActions"]),
                          st.binary(max_size=64) | OBJECTS.map(lambda d: json.dumps(d).encode())
                          | JSON.map(lambda d: json.dumps(d).encode())),
                min_size=1, max_size=6))  # fmt: skip
def test_no_payload_stops_an_agv(cfg, payloads):
    """Raw bytes, arbitrary JSON and objects with the messages' keys on each topic, then a
    valid order: it runs, every state is valid, and nothing raised inside the bridge."""
    script = [(1, 0, topic, raw) for topic, raw in payloads]
    script.append((3, 0, "order", json.dumps(order(["a", "f"], oid="after")).encode()))
    states = play(cfg, 1, script, 25).of(0)
    valid(states)
    assert states[-1]["orderId"] == "after" and states[-1]["lastNodeId"] == "f"
    assert not any(e["errorType"] == "internalError" for s in states for e in s["errors"])
