"""An AGV's progress along a VDA 5050 order: node and edge states shrinking in order, the
actions' states, an update joining the held order, a cancellation; every state valid."""

from datetime import UTC, datetime

import jsonschema
import pytest
from test_vda5050_orders import LAYOUT, order, pick

from agvsumo.vda5050.messages import Snapshot, Vehicle, schema, state
from agvsumo.vda5050.orders import receive
from agvsumo.vda5050.progress import FAILED, FINISHED, RUNNING, WAITING, Progress

DROP = {"actionId": "a2", "actionType": "drop", "blockingType": "HARD"}


def valid_state(p: Progress) -> None:
    snap = Snapshot(0.0, 0.0, 0.0, False, last_node=p.last_node, last_node_sequence=p.done,
                    order_id=p.order.id, order_update_id=p.order.update_id,
                    node_states=p.node_states(), edge_states=p.edge_states(),
                    action_states=p.action_states())  # fmt: skip
    jsonschema.validate(state(Vehicle("agv0"), snap, datetime.now(UTC)), schema("state"))


def test_states_shrink_as_the_agv_drives_and_actions_run_at_their_nodes():
    msg = order(["A", "B", "C"], actions={"B": [pick()], "C": [DROP]})
    p = Progress(receive(msg, LAYOUT, None, False, "A", 0))
    assert [n[0] for n in p.node_states()] == ["B", "C"]  # A: where it stands, traversed
    assert [e[0] for e in p.edge_states()] == ["A-B", "B-C"]
    assert {a[0]: a[2] for a in p.action_states()} == {"a1": WAITING, "a2": WAITING}
    valid_state(p)
    with pytest.raises(ValueError, match="the order's next node is B"):
        p.reached("C")
    (action,) = p.reached("B")
    assert action.type == "pick" and p.last_node == "B" and p.done == 2
    assert [n[0] for n in p.node_states()] == ["C"] and [e[0] for e in p.edge_states()] == [
        "B-C"]  # fmt: skip
    p.set_action("a1", RUNNING)
    valid_state(p)
    p.set_action("a1", FINISHED)
    p.reached("C")
    p.set_action("a2", FINISHED)
    assert p.node_states() == () and p.edge_states() == () and not p.busy
    valid_state(p)


def test_an_update_joins_and_a_cancel_fails_what_is_left():
    held = receive(order(["A", "B", "C"], released=2, actions={"B": [pick()]}), LAYOUT, None,
                   False, "A", 0)  # fmt: skip
    p = Progress(held)
    assert [n.id for n in p.ahead()] == ["B"]  # C is horizon
    update = order(["B", "C", "A"], update=1, first_seq=2, actions={"C": [DROP]})
    p.take(receive(update, LAYOUT, p.order, p.busy, p.last_node, p.done))
    assert [n.id for n in p.ahead()] == ["B", "C", "A"]
    p.reached("B")
    p.set_action("a1", RUNNING)
    p.cancel()
    assert {a[0]: a[2] for a in p.action_states()} == {"a1": FAILED, "a2": FAILED}
    assert p.node_states() == () and not p.busy and p.order.id == "o1"
    valid_state(p)
