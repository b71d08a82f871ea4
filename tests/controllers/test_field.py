"""The field method's pure parts (report 4.4) with hand-built layouts and hand-computed
numbers, and its agents (4.3) on fake views, all without SUMO."""

import math
from types import MappingProxyType

import pytest

from agvsumo.comms import Channel, Message
from agvsumo.controllers.field import FieldController
from agvsumo.controllers.field_steps import (
    HOLD,
    AgvField,
    FieldParams,
    TransportField,
    apply_priority_and_freshness,
    apply_repulsion,
    apply_turn_around,
    calculated_field,
    combine,
    freshness,
    partial_fields,
)
from agvsumo.layout import parse_layout
from agvsumo.layout.distances import Distances
from agvsumo.world.view import AgvView, Append, Assign, PickUp, TransportView, View

# X in the middle: N, N2 above, S, S2 below, W left (W - X one track, both ways);
# N2 and S2 lead back to W.
CROSS = parse_layout("""<layout name="cross">
  <station id="X" x="0" y="0"/><station id="W" x="-10" y="0" type="park"/>
  <station id="N" x="0" y="10"/><station id="N2" x="0" y="20" type="pick"/>
  <station id="S" x="0" y="-10"/><station id="S2" x="0" y="-20" type="pick"/>
  <station id="E" x="10" y="0" type="drop"/>
  <segment from="W" to="X" bidirectional="true"/>
  <segment from="X" to="N"/><segment from="N" to="N2"/><segment from="N2" to="W"/>
  <segment from="X" to="S"/><segment from="S" to="S2"/><segment from="S2" to="W"/>
  <segment from="X" to="E"/><segment from="E" to="S"/>
</layout>""")
D = Distances(CROSS)
DIAG = math.hypot(10, 20)  # N2 -> W and S2 -> W
P = FieldParams()  # paramPrior 5, paramFresh 1, paramAGV 1, paramTurnAround 5, cluster 1


def test_step1_distance_by_direction():
    f = partial_fields("X", ["E", "N", "S", "W"], [TransportField("t1", "N2", 5)], D)
    assert f["t1"]["N"] == pytest.approx(20)  # X N N2
    assert f["t1"]["W"] == pytest.approx(10 + 10 + 20)  # X W X N N2: turning round
    assert f["t1"]["S"] == pytest.approx(10 + 10 + DIAG + 10 + 20)  # X S S2 W X N N2
    assert f["t1"]["E"] == pytest.approx(10 + math.hypot(10, 10) + 10 + DIAG + 10 + 20)


def test_step2_linear_priority_takes_equal_steps():
    linear = FieldParams(linear_priority=True)
    extra = {}
    for prio in range(1, 11):
        f = {"t": {"N": 20.0}}
        apply_priority_and_freshness(f, {"t": TransportField("t", "N2", prio)}, linear)
        extra[prio] = f["t"]["N"] - 20.0
    assert extra[1] == pytest.approx(20 * 5 * 1.0) and extra[10] == pytest.approx(20 * 5 * 0.1)
    steps = [extra[p] - extra[p + 1] for p in range(1, 10)]
    assert steps == pytest.approx([20 * 5 * 0.1] * 9)  # the report's 1/p: 50, 16.7, ... 1.1
    controller = FieldController(CROSS, D, Channel(), {"linearPriority": True}, None)
    assert controller.p.linear_priority is True
    assert FieldController(CROSS, D, Channel(), {}, None).p.linear_priority is False


def test_step2_priority_and_freshness():
    f = {"t1": {"N": 20.0}, "t2": {"N": 20.0}}
    ts = {"t1": TransportField("t1", "N2", 5, 1.0), "t2": TransportField("t2", "N2", 10, 0.5)}
    apply_priority_and_freshness(f, ts, P)
    assert f["t1"]["N"] == pytest.approx(20 + 20 * (5 / 5 + 0))  # 40
    assert f["t2"]["N"] == pytest.approx(20 + 20 * (5 / 10 + 0.5 * 1))  # 40
    f = {"t1": {"N": 20.0}}
    apply_priority_and_freshness(f, {"t1": TransportField("t1", "N2", 1, 0.25)}, P)
    assert f["t1"]["N"] == pytest.approx(20 + 20 * (5 + 0.75))


def test_repulsion_turns_a_to_transport_2_as_in_figure_4_16():
    # both 20 m from X; transport 1 a little more urgent
    t1, t2 = TransportField("t1", "N2", 6), TransportField("t2", "S2", 5)
    mine = {"t1": 20.0, "t2": 20.0}
    alone = calculated_field("X", "W", [t1, t2], [], mine, D, P)
    assert alone.choice == ("N", "t1")
    assert alone.values["N"][0] < alone.values["S"][0]
    b = AgvField("agvB", "t1", 5.0)  # B is much closer to transport 1
    with_b = calculated_field("X", "W", [t1, t2], [b], mine, D, P)
    assert with_b.choice == ("S", "t2")
    # the penalty on t1 by hand: after step 2, 40; step 2 extra: + 40 * (20 / 5) = 200
    f = {"t1": {"N": 40.0}}
    apply_repulsion(f, [b], {"t1": 20.0}, P)
    assert f["t1"]["N"] == pytest.approx(200.0)
    # B farther than A: no penalty; B's freshness scales it
    f = {"t1": {"N": 40.0}}
    apply_repulsion(f, [AgvField("agvB", "t1", 30.0)], {"t1": 20.0}, P)
    assert f["t1"]["N"] == 40.0
    f = {"t1": {"N": 40.0}}
    apply_repulsion(f, [AgvField("agvB", "t1", 5.0, fresh=0.5)], {"t1": 20.0}, P)
    assert f["t1"]["N"] == pytest.approx(40 + 40 * 4 * 0.5)


def test_turn_around_penalty():
    f = {"t1": {"N": 40.0, "W": 80.0}}
    apply_turn_around(f, "W", P)
    assert f["t1"] == {"N": 40.0, "W": 85.0}
    t = [TransportField("t1", "N2", 5)]
    no_pen = calculated_field("X", None, t, [], {"t1": 20}, D, P).values["W"][0]
    pen = calculated_field("X", "W", t, [], {"t1": 20}, D, P).values["W"][0]
    # one transport: step 4 doubles (cluster 1, no other transport), so 2 x 5
    assert pen - no_pen == pytest.approx(2 * 5.0)


def test_cluster_bonus_as_in_figure_4_15():
    # direction A: one transport at 10; direction B: a cluster at 12, 13, 14
    f = {
        "t1": {"A": 10.0, "B": 100.0},
        "t2": {"A": 100.0, "B": 12.0},
        "t3": {"A": 100.0, "B": 13.0},
        "t4": {"A": 100.0, "B": 14.0},
    }
    out = combine(f, P)
    assert out["A"] == (pytest.approx(10 + 10 / (1 + 3 * 10 / 100)), "t1")  # 17.69
    assert out["B"] == (pytest.approx(12 + 12 / (1 + 12 / 100 + 12 / 13 + 12 / 14)), "t2")
    assert out["B"][0] < out["A"][0]  # the cluster wins although t1 is closest
    no_cluster = combine(f, FieldParams(cluster=0.0))
    assert no_cluster["A"][0] < no_cluster["B"][0]  # without the bonus, the nearest wins


def test_hold_position_for_a_transport_on_the_target():
    here = TransportField("t9", "X", 1)
    far = TransportField("t1", "N2", 10)
    cf = calculated_field("X", "W", [here, far], [], {"t9": 0.0, "t1": 20.0}, D, P)
    # hold: distance 1, step 2: 1 + 1 * 5 / 1 = 6; no step 3 or 4
    assert cf.values[HOLD] == (pytest.approx(6.0), "t9")
    # t1 via N: 20 * (1 + 5 / 10) = 30, then doubled by step 4
    assert cf.values["N"] == (pytest.approx(60.0), "t1")
    assert cf.choice == (HOLD, "t9")


def test_empty_cache_gives_an_empty_field():
    assert calculated_field("X", "W", [], [], {}, D, P).choice is None


def test_freshness_function():
    assert freshness(0, 5) == 1.0 and freshness(5, 5) == 0.5
    assert freshness(16, 5) > 0.1 > freshness(17, 5)


# ------------------------------------------------------------------ agents on fake views


def agv(i, station, *, edge=("W", "X"), plan=(), load=None, committed=None, left=0.0):
    s = CROSS.stations[station or committed]
    return AgvView(
        id=f"agv{i}",
        index=i,
        station=station,
        edge=edge,
        offset=10.0,
        x=s.x,
        y=s.y,
        state="idle",
        load=load,
        load_drop=None,
        committed=committed or station,
        committed_from=edge[0],
        committed_distance=left,
        plan=tuple(plan),
        task=None,
        parking=False,
        detoured=False,
    )


def view(time, agvs, transports):
    ready = tuple(a.index for a in agvs if a.station and not a.plan)
    ts = MappingProxyType({t.id: t for t in transports})
    return View(float(time), int(time), 1.0, tuple(agvs), ts, CROSS, D, frozenset(), ready)


def tv(tid, pick, prio=5):
    return TransportView(tid, pick, "E", prio, prio, 0.0, "waiting")


def controller(**params):
    return FieldController(CROSS, D, Channel(), params, None)


def test_transport_range_starts_small_and_grows_fast_then_slowly():
    fc = controller()
    t = [tv("t1", "N2")]
    fc.decide(view(1, [], t), {})
    assert fc.transports["t1"].range == 5.0
    fc.decide(view(2, [], t), {})
    assert fc.transports["t1"].range == pytest.approx(6.0)  # no one interested: 1 m/s
    acks = {"t1": [Message("ack", "agv0", "t1", "t1"), Message("ack", "agv1", "t1", "t1")]}
    fc.decide(view(3, [], t), acks)
    assert fc.transports["t1"].interested == 2
    assert fc.transports["t1"].range == pytest.approx(6.0 + 0.1 / 2)
    fc.decide(view(4, [], []), {})
    assert "t1" not in fc.transports  # picked up: the agent ends


def test_agv_follows_the_field_acknowledges_and_picks_up():
    fc = controller()
    a = agv(0, "X")
    t = [tv("t1", "N2")]
    field_msg = {"agv0": [Message("transport-field", "t1", ("t1", "N2", 5))]}
    out = fc.decide(view(1, [a], t), field_msg)
    # the buffer (10 m) takes X -> N and then N -> N2 (the end, N, is 10 m away: inside)
    assert Append("agv0", ("N", "N2")) in out
    assert fc.agents["agv0"].mit == "t1"
    sent = fc.channel.transmitted
    assert sent["transport-field"] == 1 and sent["agv-field"] == 1
    # next step the field arrives again: the AGV acknowledges its most important transport
    fc.decide(
        view(2, [agv(0, None, committed="N2", edge=("X", "N"), plan=(), left=15)], t), field_msg
    )
    assert fc.channel.transmitted["ack"] == 1
    # standing on N2 with an empty buffer, the packet there: it picks up (and is assigned)
    out = fc.decide(view(30, [agv(0, "N2", edge=("N", "N2"))], t), field_msg)
    assert Assign("agv0", "t1") in out and PickUp("agv0", "t1") in out


def test_cache_entries_expire():
    fc = controller()
    t = [tv("t1", "N2")]
    msg = {"agv0": [Message("transport-field", "t1", ("t1", "N2", 5))]}
    far = agv(0, None, committed="S2", edge=("S", "S2"), left=100.0)  # buffer far ahead
    fc.decide(view(1, [far], t), msg)
    assert "t1" in fc.agents["agv0"].transports

    def used(time):
        return [
            x.id
            for x in fc._fields_for(
                view(time, [far], t),
                fc.agents["agv0"],
                None,
            )[0]
        ]

    fc.decide(view(17, [far], t), {})
    assert used(17) == ["t1"]  # freshness 0.5 ** (16 / 5) = 0.109
    assert used(18) == []  # 0.5 ** (17 / 5) = 0.095 < 0.1: no longer used
    fc.decide(view(23, [far], t), {})
    assert "t1" not in fc.agents["agv0"].transports  # and swept from the cache


def test_a_vanished_transport_is_forgotten_on_its_pick_location():
    fc = controller()
    msg = {"agv0": [Message("transport-field", "t1", ("t1", "N2", 5))]}
    fc.decide(
        view(1, [agv(0, None, committed="S2", edge=("S", "S2"), left=50)], [tv("t1", "N2")]), msg
    )
    # t1 was taken by another AGV; agv0 arrives on N2 and sees no packet
    out = fc.decide(view(2, [agv(0, "N2", edge=("N", "N2"))], []), {})
    assert "t1" not in fc.agents["agv0"].transports
    assert not [d for d in out if isinstance(d, (Append, PickUp))]


# P1 and P2 4 m apart on a one-way loop P1 -> P2 -> Q -> R -> P1
PAIR = parse_layout("""<layout name="pair">
  <station id="P1" x="0" y="0" type="pick"/><station id="P2" x="4" y="0" type="pick"/>
  <station id="Q" x="4" y="8" type="drop"/><station id="R" x="0" y="8"/>
  <segment from="P1" to="P2"/><segment from="P2" to="Q"/><segment from="Q" to="R"/>
  <segment from="R" to="P1"/>
</layout>""")


def test_no_pick_up_when_the_fill_chose_a_direction():
    """Report 4.3: fill the buffer, then act; a pick-up needs an empty buffer. Standing on
    P1 (a priority 1 transport) with a priority 10 transport 4 m on and paramPrior 100, the
    calculated field on P1 points to P2 (4 * 11 * 2 = 88 against hold 1 * 101): the AGV
    drives on and does not also pick up (which the fleet would refuse)."""
    d = Distances(PAIR)
    fc = FieldController(PAIR, d, Channel(), {"paramPrior": 100.0}, None)
    s = PAIR.stations["P1"]
    a = AgvView("agv0", 0, "P1", ("R", "P1"), 8.0, s.x, s.y, "idle", None, None, "P1", "R",
                0.0, (), None, False, False)  # fmt: skip
    ts = [TransportView("t1", "P1", "Q", 1, 1, 0.0, "waiting"),
          TransportView("t2", "P2", "Q", 10, 10, 0.0, "waiting")]  # fmt: skip
    v = View(1.0, 1, 1.0, (a,), MappingProxyType({t.id: t for t in ts}), PAIR, d, frozenset(),
             (0,))  # fmt: skip
    msgs = {"agv0": [Message("transport-field", "t1", ("t1", "P1", 1)),
                     Message("transport-field", "t2", ("t2", "P2", 10))]}  # fmt: skip
    out = fc.decide(v, msgs)
    assert Append("agv0", ("P2",)) in out
    assert not [x for x in out if isinstance(x, PickUp)]
    # with the default paramPrior the field holds on P1 (1 * 6 against 4 * 1.5 * 2): pick-up
    fc = FieldController(PAIR, d, Channel(), {}, None)
    out = fc.decide(v, msgs)
    assert PickUp("agv0", "t1") in out and not [x for x in out if isinstance(x, Append)]
