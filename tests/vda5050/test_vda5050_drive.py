"""VDA 5050 orders driven by SUMO through the fleet (no broker: the messages are played in
at set times, tests/vda_script.py): an order with a pick and a drop to its end with the
states in order, an update, a horizon, cancelOrder, pause, a rejected order, crossing
orders; every state valid against the schema."""

import jsonschema
import pytest
from helpers import SPUR_AND_CORRIDOR, make_scenario
from test_vda5050_orders import order, pick
from vda_script import play

from agvsumo.vda5050.messages import schema

STATE = jsonschema.Draft202012Validator(schema("state"))
DROP = {"actionId": "d1", "actionType": "drop", "blockingType": "HARD"}
# agv0 starts on a, agv1 on c (the scenario's start stations); alone, agv0 on a
TO_Y_AND_BACK = ["a", "f", "b", "x", "y", "x", "b", "c", "e", "d"]


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    return make_scenario(tmp_path_factory.mktemp("vda"), SPUR_AND_CORRIDOR, 2)


def instant(*actions):
    return {"headerId": 0, "timestamp": "2026-12-21T14:30:05.12Z", "version": "2.1.0",
            "manufacturer": "agvsumo", "serialNumber": "agv0",
            "actions": [{"actionId": aid, "actionType": kind, "blockingType": "HARD"}
                        for aid, kind in actions]}  # fmt: skip


def valid(states):
    for s in states:
        STATE.validate(s)


def actions_of(s):
    return {a["actionId"]: a["actionStatus"] for a in s["actionStates"]}


def test_an_order_with_a_pick_and_a_drop_runs_to_its_end(cfg):
    msg = order(TO_Y_AND_BACK, actions={"y": [pick("p1", stationType="floor")], "d": [DROP]})
    p = play(cfg, 1, [(1, 0, "order", msg)], 400)
    states = p.of(0)
    valid(states)
    assert p.result.status == "ok"
    last = states[-1]
    assert last["nodeStates"] == [] and last["edgeStates"] == [] and last["errors"] == []
    assert actions_of(last) == {"p1": "FINISHED", "d1": "FINISHED"}
    assert last["lastNodeId"] == "d" and last["lastNodeSequenceId"] == 18 and not last["loads"]
    # the nodes were traversed in the order's order, each once
    seen = [s["lastNodeSequenceId"] for s in states if s["orderId"] == "o1"]
    assert sorted(set(seen)) == list(range(0, 19, 2)) and seen == sorted(seen)
    # the pick ran at y with the AGV standing, loaded after it; the drop at d
    picked = next(s for s in states if actions_of(s).get("p1") == "FINISHED")
    assert picked["lastNodeId"] == "y" and picked["loads"]
    running = [s for s in states if actions_of(s).get("p1") == "RUNNING"]
    assert running and all(s["lastNodeId"] == "y" and not s["driving"] for s in running)
    m = p.result.measures
    assert m["collisions"] == 0 and m["teleports"] == 0
    ev = p.result.events
    assert list(ev[ev.kind.isin(["pickup", "dropped"])].station) == ["y", "d"]
    log = [r[2] for r in p.agents[0].log]
    assert log == ["received", "finished"]


def test_an_update_extends_the_base_and_the_horizon_is_not_driven(cfg):
    first = order(["a", "f", "b", "c"], released=2)  # a, f released; b, c the horizon
    update = order(["f", "b", "c", "e"], update=1, first_seq=2)
    p = play(cfg, 1, [(1, 0, "order", first)], 150)
    held = p.of(0)[-1]
    assert held["lastNodeId"] == "f" and [n["nodeId"] for n in held["nodeStates"]] == ["b", "c"]
    assert not any(n["released"] for n in held["nodeStates"])  # shown, not driven
    assert all(w[2] != "b" for w in p.where if w[1] == 0)
    p = play(cfg, 1, [(1, 0, "order", first), (60, 0, "order", update)], 200)
    last = p.of(0)[-1]
    valid(p.of(0))
    assert last["orderUpdateId"] == 1 and last["lastNodeId"] == "e" and last["nodeStates"] == []
    assert [r[2] for r in p.agents[0].log] == ["received", "updated", "finished"]


def test_cancel_order_stops_at_the_next_station_and_fails_what_is_left(cfg):
    msg = order(TO_Y_AND_BACK, actions={"y": [pick("p1")], "d": [DROP]})
    script = [(1, 0, "order", msg), (6, 0, "instantActions", instant(("c1", "cancelOrder")))]
    p = play(cfg, 1, script, 120)
    states = p.of(0)
    valid(states)
    last = states[-1]
    assert actions_of(last) == {"p1": "FAILED", "d1": "FAILED", "c1": "FINISHED"}
    assert last["nodeStates"] == [] and not last["driving"] and last["orderId"] == "o1"
    stop = last["lastNodeId"]
    assert stop in ("f", "b", "x") and p.where[-1][2] == stop  # it stands there
    running = [s for s in states if actions_of(s).get("c1") == "RUNNING"]
    assert all(s["driving"] for s in running)  # RUNNING while it still drives
    # a second cancel has no order to cancel
    script.append((80, 0, "instantActions", instant(("c2", "cancelOrder"))))
    last = play(cfg, 1, script, 120).of(0)[-1]
    assert actions_of(last)["c2"] == "FAILED"
    assert [e["errorType"] for e in last["errors"]] == ["noOrderToCancel"]
    refs = {r["referenceKey"]: r["referenceValue"] for r in last["errors"][0]["errorReferences"]}
    assert refs == {"topic": "instantActions", "headerId": "0", "actionId": "c2",
                    "actionType": "cancelOrder"}  # (VDA 5050 7.1)  # fmt: skip


def test_an_invalid_order_is_rejected_and_the_agv_stays_put(cfg):
    bad = order(["a", "b", "c"])  # no segment a -> b
    nowhere = order(["a", "f", "q"], oid="o2")  # q: no station
    p = play(cfg, 2, [(1, 0, "order", bad), (3, 0, "order", nowhere),
                      (5, 0, "order", {"orderId": 7})], 40)  # fmt: skip
    states = p.of(0)
    valid(states)
    kinds = [e["errorType"] for e in states[-1]["errors"]]
    assert kinds == ["noRouteError", "orderError", "validationError"]
    assert states[-1]["orderId"] == "" and {w[2] for w in p.where if w[1] == 0} == {"a"}


def test_pause_holds_the_agv_and_stop_pause_lets_it_go_on(cfg):
    msg = order(["a", "f", "b", "c", "e", "d"])
    script = [(1, 0, "order", msg), (5, 0, "instantActions", instant(("s1", "startPause"))),
              (60, 0, "instantActions", instant(("s2", "stopPause")))]  # fmt: skip
    p = play(cfg, 1, script, 150)
    valid(p.of(0))
    paused = [(t, s) for t, k, s in p.states if k == 0 and s["paused"]]
    assert paused and all(t < 62 for t, _ in paused)
    stood = {w[2] for w in p.where if w[1] == 0 and 30 < w[0] < 60}
    assert len(stood) == 1 and None not in stood  # stands on one station while paused
    assert p.of(0)[-1]["lastNodeId"] == "d"


def test_crossing_orders_never_collide_or_share_a_station(cfg):
    # agv0 round the square a f b c e; agv1 from c through the corridor to a, then after
    # agv0 along a f b: their routes cross at c, a, f and b
    one = order(["a", "f", "b", "c", "e"])
    two = order(["c", "m", "a", "f", "b"], oid="o9")
    p = play(cfg, 2, [(1, 0, "order", one), (1, 1, "order", two)], 300)
    m = p.result.measures
    assert m["collisions"] == 0 and m["shared_station_steps"] == 0 and m["head_on_steps"] == 0
    ends = (p.of(0)[-1], p.of(1)[-1])
    assert [s["lastNodeId"] for s in ends] == ["e", "b"]
    assert all(s["nodeStates"] == [] for s in ends)


def test_a_head_on_stalemate_is_reported_and_left_to_the_master_control(cfg):
    # agv0 a -> m -> c while agv1 stands on c ordered c -> m -> a: one track, no passing
    one = order(["a", "m", "c", "e"])
    two = order(["c", "m", "a", "k"], oid="o9")
    script = [(1, 0, "order", one), (1, 1, "order", two)]
    p = play(cfg, 2, script, 120)
    m = p.result.measures
    assert p.result.status == "ok" and m["collisions"] == 0 and m["head_on_steps"] == 0
    blocked = [e for i in (0, 1) for e in p.of(i)[-1]["errors"] if e["errorType"] == "blockedByAgv"]
    assert blocked, "a waiting AGV names the one in its way"
    ev = p.result.events
    assert list(ev[ev.kind == "deadlock"].agv) == ["agv0 agv1"]  # recorded, once
    # the master control resolves it: whichever waits on c gives up and goes round instead
    waiter = 1 if p.of(1)[-1]["lastNodeId"] == "c" else 0
    at = p.of(waiter)[-1]["lastNodeId"]
    assert at == "c" or waiter == 0
    script += [(130, 1, "instantActions", instant(("c1", "cancelOrder"))),
               (140, 1, "order", order(["c", "e", "d"], oid="o10"))]  # fmt: skip
    p = play(cfg, 2, script, 300)
    assert [p.of(i)[-1]["lastNodeId"] for i in (0, 1)] == ["e", "d"]
    assert p.result.measures["collisions"] == 0


def test_an_edge_action_runs_at_the_edge_start_and_unknown_instant_actions_fail(cfg):
    msg = order(["a", "f", "b", "x", "y", "x", "b", "c", "e", "d"])
    msg["edges"][4]["actions"] = [pick("p1")]  # on y -> x: run on y, before it drives
    msg["edges"][8]["actions"] = [DROP]  # on e -> d: dropped on e? no drop location there
    script = [(1, 0, "order", msg), (2, 0, "instantActions", instant(("w1", "liftFork")))]
    p = play(cfg, 1, script, 300)
    valid(p.of(0))
    last = p.of(0)[-1]
    assert actions_of(last)["p1"] == "FINISHED" and actions_of(last)["w1"] == "FAILED"
    ev = p.result.events
    assert list(ev[ev.kind == "pickup"].station) == ["y"]
    assert list(ev[ev.kind == "dropped"].station) == ["e"]  # a master control's drop: anywhere
    kinds = [e["errorType"] for e in p.of(0)[2]["errors"]]
    assert kinds == ["actionError"]  # liftFork


CHARGER = SPUR_AND_CORRIDOR.replace('id="k" x="-16" y="0" type="park"',
                                    'id="k" x="-16" y="0" type="charge"')  # fmt: skip


def test_charging_actions_with_batteries_on(tmp_path):
    cfg = make_scenario(tmp_path, CHARGER, 1)
    start = {"actionId": "c1", "actionType": "startCharging", "blockingType": "HARD"}
    script = [(1, 0, "order", order(["a", "k"], actions={"k": [start]})),
              (200, 0, "instantActions", instant(("c2", "stopCharging")))]  # fmt: skip
    settings = [("battery", "1"), ("battery_start_pct", "50")]
    p = play(cfg, 1, script, 260, settings)
    states = p.of(0)
    valid(states)
    charging = [s for s in states if s["batteryState"]["charging"]]
    assert charging and actions_of(charging[-1])["c1"] == "FINISHED"
    last = states[-1]
    assert not last["batteryState"]["charging"] and actions_of(last)["c2"] == "FINISHED"
    assert last["batteryState"]["batteryCharge"] > charging[0]["batteryState"]["batteryCharge"]
    # without batteries it fails, saying why; the AGV is not stuck
    p = play(cfg, 1, script[:1], 60)
    assert actions_of(p.of(0)[-1])["c1"] == "FAILED"
    assert "battery=1" in p.of(0)[-1]["errors"][0]["errorDescription"]


def opentcs_order(layout, path, oid, actions):
    """An order as openTCS's VDA 5050 driver writes one: path names ``A --- B`` as edge ids,
    node positions in metres."""
    msg = order(path, oid=oid, actions=actions)
    for node in msg["nodes"]:
        s = layout.stations[node["nodeId"]]
        node["nodePosition"] = {"x": s.x, "y": s.y, "mapId": "plant"}
    for edge in msg["edges"]:
        edge["edgeId"] = f"{edge['startNodeId']} --- {edge['endNodeId']}"
    return msg


def test_the_plant_imported_from_opentcs_runs_orders_on_its_point_names():
    from helpers import ROOT

    from agvsumo.layout.distances import Distances
    from agvsumo.sumo.scenario import load_scenario

    cfg = ROOT / "scenarios" / "plant.sumocfg"
    layout = load_scenario(cfg).layout
    d = Distances(layout)
    one = d.path("PK1", "RA2") + d.path("RA2", "RA1")[1:]
    two = d.path("PK2", "RC2") + d.path("RC2", "RC3")[1:]
    # openTCS's driver sends its operations as the actionType: its default names run too
    load = dict(pick("p1"), actionType="Load cargo")
    acts_one = {"RA2": [load], "RA1": [dict(DROP, actionType="Unload  CARGO")]}
    acts_two = {"RC2": [pick("p2")], "RC3": [dict(DROP, actionId="d2")]}
    script = [(1, 0, "order", opentcs_order(layout, one, "o1", acts_one)),
              (1, 1, "order", opentcs_order(layout, two, "o2", acts_two))]  # fmt: skip
    p = play(cfg, 2, script, 900)
    for i, (end, acts) in enumerate([("RA1", {"p1", "d1"}), ("RC3", {"p2", "d2"})]):
        valid(p.of(i))
        last = p.of(i)[-1]
        assert last["lastNodeId"] == end and last["nodeStates"] == []
        assert {k for k, v in actions_of(last).items() if v == "FINISHED"} == acts
    m = p.result.measures
    assert m["collisions"] == 0 and m["shared_station_steps"] == 0 and m["teleports"] == 0


@pytest.mark.parametrize("unknown", ["reject", "fail"])
def test_an_order_with_an_unknown_action_is_rejected_or_run_with_it_failed(cfg, unknown):
    lift = {"actionId": "l1", "actionType": "liftFork", "blockingType": "HARD"}
    msg = order(["a", "f", "b", "c"], actions={"f": [lift]})
    p = play(cfg, 1, [(1, 0, "order", msg)], 120, unknown=unknown)
    last = p.of(0)[-1]
    valid(p.of(0))
    if unknown == "reject":  # 6.6.4.2: not taken, an orderError naming the action
        assert last["orderId"] == "" and last["lastNodeId"] == "a"
        assert [e["errorType"] for e in last["errors"]] == ["orderError"]
    else:  # driven, the action FAILED where it was due
        assert last["lastNodeId"] == "c" and actions_of(last) == {"l1": "FAILED"}
        assert [e["errorType"] for e in last["errors"]] == ["actionError"]
        assert [r[2] for r in p.agents[0].log] == ["received", "failed"]


def test_an_update_after_a_cancel_drives_on_from_where_the_agv_stopped(cfg):
    script = [(1, 0, "order", order(["a", "f", "b", "c", "e", "d"])),
              (6, 0, "instantActions", instant(("c1", "cancelOrder")))]  # fmt: skip
    stop = play(cfg, 1, script, 60).of(0)[-1]
    at, seq = stop["lastNodeId"], stop["lastNodeSequenceId"]
    rest = ["a", "f", "b", "c", "e", "d"][seq // 2 :]
    assert rest[0] == at and len(rest) > 1
    script.append((70, 0, "order", order(rest, update=1, first_seq=seq)))
    p = play(cfg, 1, script, 200)
    last = p.of(0)[-1]
    assert last["lastNodeId"] == "d" and last["nodeStates"] == [] and last["orderUpdateId"] == 1
    assert [r[2] for r in p.agents[0].log] == ["received", "failed", "updated", "finished"]
    from agvsumo.vda5050.bridge import order_measures, orders_frame

    m = order_measures(orders_frame(p.agents))
    assert (m["orders_finished"], m["orders_failed"]) == (1, 0)  # its last end counts


def test_an_agv_whose_battery_runs_empty_reports_a_fatal_error(tmp_path):
    cfg = make_scenario(tmp_path, CHARGER, 1)
    settings = [("battery", "1"), ("battery_start_pct", "0.05")]
    p = play(cfg, 1, [(1, 0, "order", order(TO_Y_AND_BACK))], 200, settings)
    last = p.of(0)[-1]
    valid(p.of(0))
    assert [(e["errorType"], e["errorLevel"]) for e in last["errors"]] == [("batteryEmpty",
                                                                            "FATAL")]  # fmt: skip
    assert last["nodeStates"]  # the order stays, undriven
    assert p.result.measures["stranded_agvs"] == 1
