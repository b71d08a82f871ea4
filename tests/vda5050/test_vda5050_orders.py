"""VDA 5050 orders against a layout: accepted, stitched, or rejected with the error type
and references the specification asks for (6.6.2, 6.6.4), never a crash."""

from datetime import UTC, datetime

import jsonschema
import pytest

from agvsumo.layout import parse_layout
from agvsumo.vda5050.messages import Snapshot, Vehicle, schema, state
from agvsumo.vda5050.orders import Rejected, receive

LAYOUT = parse_layout("""<layout name="ring">
  <station id="A" x="0" y="0" type="park"/><station id="B" x="10" y="0" type="pick"/>
  <station id="C" x="10" y="10" type="drop"/><station id="D" x="20" y="0"/>
  <segment from="A" to="B"/><segment from="B" to="C"/><segment from="C" to="A"/>
  <segment from="B" to="D" bidirectional="true"/>
</layout>""")


def order(path, oid="o1", update=0, released=None, actions=None, first_seq=0, positions=None):
    """An order message along ``path`` (station ids), sequenceIds from ``first_seq``."""
    released = released if released is not None else len(path)
    nodes, edges = [], []
    for k, sid in enumerate(path):
        node = {"nodeId": sid, "sequenceId": first_seq + 2 * k, "released": k < released,
                "actions": (actions or {}).get(sid, [])}  # fmt: skip
        if positions and sid in positions:
            node["nodePosition"] = {"x": positions[sid][0], "y": positions[sid][1],
                                    "mapId": "layout"}  # fmt: skip
        nodes.append(node)
        if k:
            edges.append({"edgeId": f"{path[k - 1]}-{sid}", "sequenceId": first_seq + 2 * k - 1,
                          "released": k < released, "startNodeId": path[k - 1],
                          "endNodeId": sid, "actions": []})  # fmt: skip
    return {"headerId": 0, "timestamp": "2026-12-21T14:30:05.12Z", "version": "2.1.0",
            "manufacturer": "agvsumo", "serialNumber": "agv0", "orderId": oid,
            "orderUpdateId": update, "nodes": nodes, "edges": edges}  # fmt: skip


def pick(aid="a1", **params):
    return {
        "actionId": aid,
        "actionType": "pick",
        "blockingType": "HARD",
        "actionParameters": [{"key": k, "value": v} for k, v in params.items()],
    }


def test_a_new_order_with_a_pick_and_a_horizon():
    msg = order(["A", "B", "C", "A"], released=3,
                actions={"B": [pick(stationType="floor", loadType="EPAL")]})  # fmt: skip
    got = receive(msg, LAYOUT, None, False, "A", 0)
    assert [n.id for n in got.base] == ["A", "B", "C"]
    assert got.nodes[1].actions[0].params == {"stationType": "floor", "loadType": "EPAL"}


def test_an_update_is_stitched_at_the_last_base_node():
    held = receive(order(["A", "B", "C"], released=2), LAYOUT, None, False, "A", 0)
    update = order(["B", "C", "A"], update=1, first_seq=2)
    got = receive(update, LAYOUT, held, True, "A", 0)
    assert [(n.id, n.sequence, n.released) for n in got.nodes] == [
        ("A", 0, True),
        ("B", 2, True),
        ("C", 4, True),
        ("A", 6, True),
    ]
    assert [e.id for e in got.edges] == ["A-B", "B-C", "C-A"]
    assert got.update_id == 1
    assert receive(update, LAYOUT, got, True, "B", 2) is None  # the same update again


@pytest.mark.parametrize(("msg", "busy", "kind", "ref"), [
    ({"orderId": "o1"}, False, "validationError", ("orderId", "o1")),
    (order(["A", "X"]), False, "orderError", ("nodeId", "X")),
    (order(["A", "C"]), False, "noRouteError", ("edgeId", "A-C")),
    (order(["B", "C"]), False, "noRouteError", ("nodeId", "B")),
    (order(["A", "B"], actions={"B": [dict(pick("a7"), actionType="dance")]}), False,
     "orderError", ("actionType", "dance")),
    (order(["A", "B"], positions={"B": (10.0, 3.0)}), False, "orderError", ("nodeId", "B")),
    (order(["A", "B"], oid="o2"), True, "orderUpdateError", ("orderId", "o2")),
])  # fmt: skip
def test_bad_orders_are_rejected_with_the_right_error(msg, busy, kind, ref):
    held = receive(order(["A", "B"]), LAYOUT, None, False, "A", 0) if busy else None
    with pytest.raises(Rejected) as caught:
        receive(msg, LAYOUT, held, busy, "A", 0)
    assert caught.value.error[0] == kind and ref in caught.value.error[3]
    # the error goes into a state message that is valid
    snap = Snapshot(0.0, 0.0, 0.0, False, last_node="A", errors=(caught.value.error,))
    jsonschema.validate(state(Vehicle("agv0"), snap, datetime.now(UTC)), schema("state"))


def test_stale_and_disconnected_updates_are_rejected():
    held = receive(order(["A", "B", "C"], update=3, released=2), LAYOUT, None, False, "A", 0)
    with pytest.raises(Rejected, match="orderUpdateError: orderUpdateId 2 is older than 3"):
        receive(order(["B", "C"], update=2, first_seq=2), LAYOUT, held, True, "A", 0)
    with pytest.raises(Rejected, match="orderUpdateError: the update starts at C/4"):
        receive(order(["C", "A"], update=4, first_seq=4), LAYOUT, held, True, "A", 0)
    # its base done at B (sequence 2): an update goes on from there
    got = receive(order(["B", "D"], update=4, first_seq=2), LAYOUT, held, False, "B", 2)
    assert [n.id for n in got.nodes] == ["B", "D"]
    assert receive(order(["D", "B"], oid="o9"), LAYOUT, got, False, "D", 4).id == "o9"


@pytest.mark.parametrize("version, accepted", [("2.0.0", True), ("2.1.0", False)])
def test_a_trajectory_without_degree_is_valid_in_2_0_only(version, accepted):
    msg = order(["A", "B"]) | {"version": version}
    points = [{"x": 0, "y": 0}, {"x": 10, "y": 0}]
    msg["edges"][0]["trajectory"] = {"knotVector": [0, 0, 1, 1], "controlPoints": points}
    if accepted:
        assert receive(msg, LAYOUT, None, False, "A", 0).nodes[-1].id == "B"
    else:
        with pytest.raises(Rejected, match="degree"):
            receive(msg, LAYOUT, None, False, "A", 0)


def test_other_action_names_run_the_action_they_are_given():
    from agvsumo.errors import AgvsumoError
    from agvsumo.vda5050.messages import action_names

    lift = dict(pick(), actionType="Lift")
    msg = order(["A", "B"], actions={"B": [lift]})
    with pytest.raises(Rejected, match="'Lift' cannot be run"):
        receive(msg, LAYOUT, None, False, "A", 0)
    names = action_names((("lift", "pick"),))
    (action,) = receive(msg, LAYOUT, None, False, "A", 0, names).nodes[1].actions
    assert (action.type, action.kind) == ("Lift", "pick")
    with pytest.raises(AgvsumoError, match="--action Lift=fly: ACTION must be one of"):
        action_names((("Lift", "fly"),))


def standing_view(station="A"):
    from agvsumo.world.view import AgvView

    s = LAYOUT.stations[station]
    return AgvView("agv0", 0, station, ("C", "A"), 0.0, s.x, s.y, "idle", None, None, station,
                   "C", 0.0, (), None, False, False)  # fmt: skip


def mangled(draw_value, msg, path):
    """``msg`` with the value at ``path`` (keys and indices) replaced."""
    import copy

    out = copy.deepcopy(msg)
    here = out
    for key in path[:-1]:
        here = here[key]
    here[path[-1]] = draw_value
    return out


def test_no_order_message_crashes_the_agv():
    """Any change to any field of a valid order (hypothesis picks the field and the new
    value) is taken or rejected with an error in the state, never raised."""
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from agvsumo.vda5050.agent import VdaAgv

    base = order(["A", "B", "C"], actions={"B": [pick()]})

    def paths(value, prefix=()):
        yield prefix
        if isinstance(value, dict):
            for k, v in value.items():
                yield from paths(v, (*prefix, k))
        elif isinstance(value, list):
            for k, v in enumerate(value):
                yield from paths(v, (*prefix, k))

    where = [p for p in paths(base) if p]
    values = st.one_of(st.none(), st.booleans(), st.integers(-3, 10**12), st.floats(),
                       st.text(max_size=5), st.sampled_from(["A", "B", "C", "D", "Q"]),
                       st.lists(st.integers(), max_size=2),
                       st.dictionaries(st.text(max_size=2), st.integers()))  # fmt: skip
    valid = jsonschema.Draft202012Validator(schema("state"))

    @settings(max_examples=300, deadline=None)
    @given(st.sampled_from(where), values, st.booleans())
    def check(path, value, twice):
        agent = VdaAgv(Vehicle("agv0"), LAYOUT, "A")
        msg = mangled(value, base, path)
        agent.take_order(msg, standing_view(), 1.0)
        if twice:  # and again, as an update of whatever it holds
            agent.take_order(msg, standing_view(), 2.0)
        assert agent.progress is not None or agent.errors
        valid.validate(state(agent.vehicle, agent.snapshot(standing_view()), datetime.now(UTC)))

    check()
