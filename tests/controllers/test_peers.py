"""The peers (greedy, central, dyncnet) on the spur-and-corridor layout with hand-computed
decisions, without SUMO. Route distances used below (metres):

    a->m 16.97 (DIAG)   a->y 56   b->y 32   b->m 40.97   x->y 16   x->m 56.97
    k->m 32.97          k->y 72   f->y 44
"""

import numpy as np
import pytest
from channels import Dropping, decide_steps
from views import DIAG, DIST, LAYOUT, agv, transport, view

from agvsumo.comms import Channel
from agvsumo.controllers import registry
from agvsumo.controllers.central import CentralController, matching
from agvsumo.controllers.dyncnet import DynCnetController
from agvsumo.controllers.greedy import GreedyController
from agvsumo.world.view import Assign, Consider, PickUp, Reroute, Stay


def make(cls, **params):
    values = {name: p.default for name, p in cls.PARAMS.items()} | params
    return cls(LAYOUT, DIST, Channel(), values, np.random.default_rng(0))


def kinds(decisions, kind):
    return [d for d in decisions if isinstance(d, kind)]


def test_the_peers_are_registered():
    assert {"greedy", "central", "dyncnet"} <= set(registry())


# ------------------------------------------------------------------ greedy


def test_greedy_more_agvs_than_transports_serves_transports_by_priority():
    g = make(GreedyController)
    agvs = [agv(0, "a"), agv(1, "x"), agv(2, "k")]
    t_low, t_high = transport("t0", "y", prio=3), transport("t1", "m", prio=8)
    out = g.decide(view(agvs, [t_low, t_high]), {})
    # t1 first: a (16.97) beats k (32.97) and x (56.97); then t0: x (16) beats k (72)
    assert kinds(out, Assign) == [Assign("agv0", "t1"), Assign("agv1", "t0")]
    assert Reroute("agv0", ("m",)) in out and Reroute("agv1", ("y",)) in out
    assert "agv2" not in g.target


def test_greedy_fewer_agvs_than_transports_serves_longest_free_agv_first():
    g = make(GreedyController)
    agvs = [agv(0, "a"), agv(1, "x")]
    g.free_since = {"agv0": 50.0, "agv1": 20.0}  # agv1 has been free longer
    ts = [transport("t0", "y", prio=2), transport("t1", "m"), transport("t2", "y", prio=9)]
    out = g.decide(view(agvs, ts), {})
    # agv1 first: y is 16 m away for t0 and t2 -> the higher priority t2;
    # then agv0: m (16.97) beats y (56)
    assert kinds(out, Assign) == [Assign("agv1", "t2"), Assign("agv0", "t1")]


def test_greedy_assignment_is_permanent_and_messages_are_a_servers():
    g = make(GreedyController)
    out = g.decide(view([agv(0, "a")], [transport("t0", "y")]), {})
    assert kinds(out, Assign) == [Assign("agv0", "t0")]
    # a transport at m, much closer, does not take agv0 away
    moved = agv(0, None, committed="f", left=6.0, plan=("b", "x", "y"), edge=("a", "f"))
    out = g.decide(view([moved], [transport("t0", "y"), transport("t1", "m")], step=6), {})
    assert kinds(out, Assign) == [] and g.target == {"agv0": "t0"}
    ch = g.channel
    assert ch.transmitted["request"] == 2 and ch.transmitted["order"] == 1


def test_greedy_picks_up_on_arrival():
    g = make(GreedyController)
    g.decide(view([agv(0, "a")], [transport("t0", "y")]), {})
    out = g.decide(view([agv(0, "y")], [transport("t0", "y")], step=60), {})
    assert out == [PickUp("agv0", "t0")]


# ------------------------------------------------------------------ central


def test_matching_minimises_the_total():
    cost = np.array([[1.0, 5.0], [2.0, 9.0]])
    assert matching(cost) == [(0, 1), (1, 0)]  # 5 + 2 < 1 + 9
    assert matching(np.array([[np.inf, 3.0]])) == [(0, 1)]
    assert matching(np.array([[np.inf]])) == []


def test_central_matches_to_the_least_total_distance():
    c = make(CentralController, priorWeight=0.0, ageWeight=0.0)
    agvs = [agv(0, "a"), agv(1, "b")]
    ts = [transport("t0", "m"), transport("t1", "y")]
    out = c.decide(view(agvs, ts), {})
    # a->m + b->y = 16.97 + 32 beats a->y + b->m = 56 + 40.97
    assert kinds(out, Consider) == [Consider("agv0", "t0"), Consider("agv1", "t1")]
    assert kinds(out, Assign) == []  # not binding before pick-up
    # now assigned, each AGV's own transport carries the switch bonus (5 m)
    cost = c.costs(view(agvs, ts), agvs, ts)
    assert cost == pytest.approx(np.array([[DIAG - 5, 56], [24 + DIAG, 32 - 5]]))


def test_central_weights_choose_which_transports_are_served():
    ts = [transport("t0", "y", prio=1), transport("t1", "m", prio=10)]
    agvs = [agv(0, "b")]  # b->y 32, b->m 40.97
    plain = make(CentralController, priorWeight=0.0, ageWeight=0.0)
    assert kinds(plain.decide(view(agvs, ts), {}), Consider) == [Consider("agv0", "t0")]
    weighted = make(CentralController, priorWeight=10.0, ageWeight=0.0)
    # 40.97 - 100 < 32 - 10
    assert kinds(weighted.decide(view(agvs, ts), {}), Consider) == [Consider("agv0", "t1")]


def test_central_reassigns_before_pick_up():
    c = make(CentralController, priorWeight=0.0, ageWeight=0.0)
    t0 = transport("t0", "y")
    busy = agv(1, "x", load="tq", load_drop="x", task="drop")
    out = c.decide(view([agv(0, "a"), busy], [t0]), {})
    assert kinds(out, Consider) == [Consider("agv0", "t0")]
    assert Reroute("agv0", ("f", "b", "x", "y")) in out
    # agv0 drove on (5 m left to f: 5 + 44 = 49); agv1 is free at x, 16 m from y
    moving = agv(0, None, committed="f", left=5.0, plan=("b", "x", "y"), edge=("a", "f"))
    free = agv(1, "x", edge=("b", "x"))
    out = c.decide(view([moving, free], [t0], step=6), {})
    assert out[:2] == [Consider("agv0", None), Consider("agv1", "t0")]
    assert Stay("agv0") in out and Reroute("agv1", ("y",)) in out
    assert c.target == {"agv1": "t0"}
    ch = c.channel
    assert (ch.transmitted["order"], ch.transmitted["cancel"], ch.transmitted["request"]) == (
        2,
        1,
        1,
    )


def test_central_keeps_an_assignment_that_another_beats_by_little():
    c = make(CentralController, priorWeight=0.0, ageWeight=0.0, switchBonus=5.0)
    t0 = transport("t0", "y")
    c.decide(view([agv(0, "x"), agv(1, "k", task="drop", load="tq", load_drop="d")], [t0]), {})
    assert c.target == {"agv0": "t0"}
    # agv0 now 35 m away (x, 19 m left), agv1 at b: 32 m; 32 > 35 - 5 -> no switch
    far = agv(0, None, committed="x", left=19.0, plan=("y",), edge=("b", "x"))
    out = c.decide(view([far, agv(1, "b", edge=("f", "b"))], [t0], step=6), {})
    assert kinds(out, Consider) == [] and c.target == {"agv0": "t0"}


def test_central_binds_at_pick_up():
    c = make(CentralController)
    t0 = transport("t0", "y")
    c.decide(view([agv(0, "x")], [t0]), {})
    out = c.decide(view([agv(0, "y", edge=("x", "y"))], [t0], step=30), {})
    assert out == [Assign("agv0", "t0"), PickUp("agv0", "t0")]


# ------------------------------------------------------------------ dyncnet


def test_dyncnet_switch_and_reauction():
    d = make(DynCnetController, switchMargin=5.0)
    t0 = transport("t0", "y")
    busy = agv(1, "x", load="tq", load_drop="x", task="drop")
    out = d.decide(view([agv(0, "a"), busy], [t0]), {})
    assert kinds(out, Consider) == [Consider("agv0", "t0")]  # agv1 declined (busy)
    # a new transport at m: 16.97 m from agv0, a better offer than t0 (56 m): agv0 switches
    # and aborts t0, which is auctioned again at once and goes to agv1 (x->y 16 m)
    on_way = agv(0, "a", plan=("f", "b", "x", "y"))
    out = d.decide(view([on_way, agv(1, "x")], [t0, transport("t1", "m")], step=6), {})
    assert kinds(out, Consider) == [Consider("agv0", "t1"), Consider("agv1", "t0")]
    assert Reroute("agv0", ("m",)) in out and Reroute("agv1", ("y",)) in out
    ch = d.channel
    # two auctions (t0 at step 5; t1 and t0 again at step 6) of 2 AGVs
    assert ch.transmitted["dyncnet-request"] == 3 and ch.delivered["dyncnet-request"] == 6
    assert ch.transmitted["dyncnet-reply"] == 6
    assert ch.transmitted["dyncnet-award"] == 3 and ch.transmitted["dyncnet-abort"] == 1


def test_dyncnet_reannounce_takes_over_only_beyond_the_margin():
    d = make(DynCnetController, switchMargin=5.0, announceEvery=10.0)
    t0 = transport("t0", "y")
    d.decide(view([agv(0, "x"), agv(1, "k", task="drop", load="tq", load_drop="d")], [t0]), {})
    assert d.target == {"agv0": "t0"}
    # step 10: not yet due again (announced at 5, every 10 s): nothing happens
    near = agv(0, None, committed="x", left=19.0, plan=("y",), edge=("b", "x"))
    free = agv(1, "b", edge=("f", "b"))
    assert kinds(d.decide(view([near, free], [t0], step=10), {}), Consider) == []
    # step 15, due: agv1 bids 32 against agv0's 35: not better by 5 m -> agv0 keeps it
    assert kinds(d.decide(view([near, free], [t0], step=15), {}), Consider) == []
    # step 25: agv0 is 40 + 16 = 56 m away -> agv1 takes over, agv0 gets a release
    far = agv(0, None, committed="x", left=40.0, plan=("y",), edge=("b", "x"))
    out = d.decide(view([far, free], [t0], step=25), {})
    assert kinds(out, Consider) == [Consider("agv0", None), Consider("agv1", "t0")]
    assert d.channel.transmitted["dyncnet-release"] == 1


# ------------------------------------------------------------------ on an imperfect channel


def lossy(cls, channel, **params):
    values = {name: p.default for name, p in cls.PARAMS.items()} | params
    return cls(LAYOUT, DIST, channel, values, np.random.default_rng(0))


def test_greedy_sends_a_lost_order_again_and_the_agv_acts_when_it_arrives():
    g = lossy(GreedyController, Dropping(order=1), resendAfter=5.0)
    out = decide_steps(g, [agv(0, "a")], [transport("t0", "y")], range(5, 11))
    assert g.job == {"agv0": "t0"}  # the server gave it at step 5 ...
    assert all(out[s] == [] for s in range(5, 10))  # ... the AGV hears it at step 10
    assert kinds(out[10], Assign) == [Assign("agv0", "t0")]
    assert g.channel.transmitted["order"] == 2 and g.channel.transmitted["order-ack"] == 1


def test_greedy_hears_of_a_transport_only_when_its_request_arrives():
    g = lossy(GreedyController, Channel(delay=3))
    out = decide_steps(g, [agv(0, "a")], [transport("t0", "y")], range(5, 12))
    # request read at step 8, the order at step 11
    assert g.known == {"t0"} and all(out[s] == [] for s in range(5, 11))
    assert kinds(out[11], Assign) == [Assign("agv0", "t0")]


def test_the_server_sees_an_agv_where_its_last_report_that_arrived_put_it():
    c = lossy(CentralController, Dropping(state=1))
    start = agv(0, "a", edge=("f", "a"))
    c.decide(view([start], []), {})
    moved = agv(0, None, committed="b", left=10.0, edge=("a", "f"))
    c.decide(view([moved], [], step=6), {})  # its report of the new segment is lost
    seen = c._server_view(view([moved], [], step=7))
    assert seen.agvs[0].committed == "a" and seen.agvs[0].edge == ("f", "a")
    onward = agv(0, None, committed="x", left=3.0, edge=("f", "b"))
    c.decide(view([onward], [], step=8), {})  # this one arrives: current again
    assert c._server_view(view([onward], [], step=9)).agvs[0] is onward


def test_dyncnet_repairs_a_lost_award_at_the_next_announcement():
    d = lossy(DynCnetController, Dropping(dyncnet_award=1), announceEvery=10.0)
    out = decide_steps(d, [agv(0, "x")], [transport("t0", "y")], range(5, 16))
    assert d.holder == {"t0": "agv0"}  # the transport believes agv0 has it
    assert kinds(out[15], Consider) == [Consider("agv0", "t0")]  # told again at step 15
    assert all(not kinds(out[s], Consider) for s in range(5, 15))


def test_an_agv_that_finds_its_packet_taken_is_free_again():
    g = make(GreedyController)
    g.decide(view([agv(0, "a")], [transport("t0", "y")]), {})
    out = g.decide(view([agv(0, "y")], [], step=6), {})  # another AGV has it
    assert kinds(out, Consider) == [Consider("agv0", None)] and g.target == {}
