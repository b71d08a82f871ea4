"""CNET (report 6.2.1) on a tiny layout with hand-computed bids, without SUMO."""

import pytest
from channels import Dropping, decide_steps
from views import DIAG, DIST, LAYOUT, agv, transport, view

from agvsumo.comms import Airtime, Channel
from agvsumo.controllers.cnet import CnetController
from agvsumo.world.view import Assign, Consider, Drop, PickUp, Reroute


@pytest.fixture
def cnet():
    return CnetController(LAYOUT, DIST, Channel(), {}, None)


def test_nearest_free_agv_wins_and_drives_there(cnet):
    agvs = [agv(0, "a"), agv(1, "b"), agv(2, "x")]
    t0 = transport("t0", "y")
    # bids: a->y 24+32 = 56, b->y 32, x->y 16
    assert [cnet.bid(a, t0) for a in agvs] == [56, 32, 16]
    out = cnet.decide(view(agvs, [t0]), {})
    assert out == [Assign("agv2", "t0"), Reroute("agv2", ("y",))]
    # one request to 3 AGVs, 3 replies, one award
    assert cnet.channel.total_transmitted == 1 + 3 + 1
    assert cnet.channel.total_delivered == 3 + 3 + 1


def test_busy_agvs_decline_and_moving_agvs_bid_from_their_commitment(cnet):
    agvs = [agv(0, "a"), agv(1, None, committed="b", left=5.0), agv(2, "x")]
    cnet.decide(view(agvs, [transport("t0", "y")]), {})  # agv2 takes t0
    t1 = transport("t1", "m")
    assert cnet.bid(agvs[2], t1) is None
    assert cnet.bid(agvs[1], t1) == pytest.approx(5.0 + 24 + DIAG)
    out = cnet.decide(view(agvs, [transport("t0", "y"), t1], step=6), {})
    assert Assign("agv0", "t1") in out and Reroute("agv0", ("m",)) in out


def test_higher_priority_goes_first(cnet):
    agvs = [agv(0, "b"), agv(1, "k")]
    low, high = transport("t0", "y", prio=2), transport("t1", "y", prio=9)
    out = cnet.decide(view(agvs, [low, high]), {})
    assigns = [d for d in out if isinstance(d, Assign)]
    assert assigns == [Assign("agv0", "t1"), Assign("agv1", "t0")]


def test_declined_transport_waits_and_retries_when_an_agv_is_free(cnet):
    agvs = [agv(0, "x")]
    t0, t1 = transport("t0", "y"), transport("t1", "m", created=1.0)
    out = cnet.decide(view(agvs, [t0, t1]), {})
    assert [d for d in out if isinstance(d, Assign)] == [Assign("agv0", "t0")]
    assert cnet.waiting == ["t1"]
    sent = cnet.channel.total_transmitted
    # still busy: no retry, no messages
    cnet.decide(view([agv(0, None, committed="y", left=3.0)], [t0, t1], step=6), {})
    assert cnet.channel.total_transmitted == sent
    # at the pick location: pick up
    out = cnet.decide(view([agv(0, "y")], [t0, t1], step=7), {})
    assert out == [PickUp("agv0", "t0")]
    # loaded: drive to the drop location, then drop
    loaded = agv(0, "y", load="t0", load_drop="d")
    out = cnet.decide(view([loaded], [t1], step=8), {})
    assert out == [Reroute("agv0", tuple(DIST.path("y", "d")[1:]))]
    out = cnet.decide(view([agv(0, "d", load="t0", load_drop="d")], [t1], step=9), {})
    assert out == [Drop("agv0")]
    # dropped: free again, and the waiting transport is retried and awarded
    out = cnet.decide(view([agv(0, "d")], [t1], step=10), {})
    assert Assign("agv0", "t1") in out and cnet.waiting == []


def test_assignment_is_permanent(cnet):
    cnet.decide(view([agv(0, "x"), agv(1, "a")], [transport("t0", "y")]), {})
    assert cnet.assigned == {"agv0": "t0"}
    # a new transport right beside agv0 does not take it away from t0
    out = cnet.decide(
        view([agv(0, "x"), agv(1, "a")], [transport("t0", "y"), transport("t1", "y")], step=6), {}
    )
    assert Assign("agv1", "t1") in out and cnet.assigned["agv0"] == "t0"


def test_on_a_delayed_channel_each_round_takes_the_delay():
    cnet = CnetController(LAYOUT, DIST, Channel(delay=1), {}, None)
    agvs, t0 = [agv(0, "x")], transport("t0", "y")
    out = decide_steps(cnet, agvs, [t0], range(5, 14))
    # request read in step 6, the bid in 7, the award in 8
    assert out[5] == out[6] == out[7] == []
    assert out[8] == [Assign("agv0", "t0"), Reroute("agv0", ("y",))]
    assert cnet.channel.total_transmitted == 3  # no acknowledgement without loss
    # the transport keeps the award open for a refusal until the round trip + ackTimeout
    assert "t0" in cnet.calls and cnet.calls["t0"].awarded_at == 7.0
    cnet.decide(view(agvs, [t0], step=14), {})
    assert not cnet.calls


def test_a_lost_award_is_auctioned_again_after_the_timeout():
    cnet = CnetController(LAYOUT, DIST, Dropping(cnet_award=1), {}, None)
    agvs, t0 = [agv(0, "x"), agv(1, "b")], transport("t0", "y")
    out = decide_steps(cnet, agvs, [t0], range(5, 11))
    assert all(out[s] == [] for s in range(5, 10))
    assert out[10] == [Assign("agv0", "t0"), Reroute("agv0", ("y",))]
    assert cnet.channel.transmitted["cnet-ack"] == 1 and not cnet.calls


def test_an_agv_whose_acknowledgement_was_lost_acknowledges_again_instead_of_bidding():
    cnet = CnetController(LAYOUT, DIST, Dropping(cnet_ack=1), {}, None)
    agvs, t0 = [agv(0, "x"), agv(1, "b")], transport("t0", "y")
    out = decide_steps(cnet, agvs, [t0], range(5, 12))
    assert out[5] == [Assign("agv0", "t0"), Reroute("agv0", ("y",))]
    # step 10: the transport asks again; agv0 acknowledges, agv1's bid is not taken
    assert all(not any(isinstance(d, Assign) for d in out[s]) for s in range(6, 12))
    assert cnet.channel.transmitted["cnet-request"] == 2
    assert cnet.channel.transmitted["cnet-ack"] == 2 and not cnet.calls


def test_silence_is_no_decline_the_transport_asks_again():
    cnet = CnetController(LAYOUT, DIST, Dropping(cnet_request=1), {}, None)
    agvs, t0 = [agv(0, "x")], transport("t0", "y")
    out = decide_steps(cnet, agvs, [t0], range(5, 18))
    assert cnet.channel.transmitted["cnet-request"] == 2
    # no reply by the deadline (step 7): waiting, asked again 10 s later
    assert all(out[s] == [] for s in range(5, 17))
    assert out[17] == [Assign("agv0", "t0"), Reroute("agv0", ("y",))]


def test_an_agv_awarded_twice_refuses_the_second_which_is_auctioned_again():
    cnet = CnetController(LAYOUT, DIST, Channel(delay=1), {}, None)
    agvs = [agv(0, "x")]
    t0, t1 = transport("t0", "y"), transport("t1", "m", created=1.0)
    out = decide_steps(cnet, agvs, [t0, t1], range(5, 12))
    assigns = [d for s in out for d in out[s] if isinstance(d, Assign)]
    assert assigns == [Assign("agv0", "t0")]
    assert cnet.channel.transmitted["cnet-refuse"] == 1
    assert cnet.channel.transmitted["cnet-request"] == 3  # t0, t1, t1 again
    assert cnet.waiting == ["t1"]


def test_an_agv_that_finds_its_packet_taken_is_free_again():
    cnet = CnetController(LAYOUT, DIST, Channel(), {}, None)
    t0 = transport("t0", "y")
    cnet.decide(view([agv(0, "x")], [t0]), {})
    assert cnet.assigned == {"agv0": "t0"}
    out = cnet.decide(view([agv(0, "y")], [], step=6), {})  # gone when it got there
    assert out == [Consider("agv0", None)] and cnet.assigned == {}


def test_awards_are_acknowledged_whenever_a_message_can_go_missing():
    def acks(channel):
        return CnetController(LAYOUT, DIST, channel, {}, None).acks

    assert not acks(Channel()) and not acks(Channel(delay=3))
    assert acks(Channel(loss=0.1))
    assert acks(Channel(airtime=Airtime(1000.0, 1.0)))  # a full channel drops messages


@pytest.mark.parametrize("other_busy", [False, True])
def test_an_acknowledgement_again_settles_the_auction_it_answers(other_busy):
    # agv0 took t0 but its acknowledgement was lost; asked again it acknowledges, and the
    # transport is not awarded a second time (nor does it fail), even with no reply wait
    cnet = CnetController(LAYOUT, DIST, Dropping(cnet_ack=1), {"replyTimeout": 0.0}, None)
    other = agv(1, "a", load="tX", load_drop="d") if other_busy else agv(1, "a")
    decide_steps(cnet, [agv(0, "x"), other], [transport("t0", "y")], range(5, 12))
    assert cnet.assigned == {"agv0": "t0"} and not cnet.calls


def test_an_agv_freed_while_an_auction_is_open_is_asked_at_once():
    # delay 2: the busy AGV's decline is under way when it drops its load and is free
    cnet = CnetController(LAYOUT, DIST, Channel(delay=2), {}, None)
    cnet.assigned["agv0"], cnet.carrying["agv0"], cnet.pick_of["tX"] = "tX", "tX", "a"
    t1, inbox = transport("t1", "y"), {}
    for step in range(5, 30):
        if step < 8:
            a = agv(0, None, committed="d", left=3.0, load="tX", load_drop="d")
        else:
            a = agv(0, "d")  # dropped at step 8
        cnet.decide(view([a], [t1], step=step), inbox)
        inbox = cnet.channel.end_step({})
    assert cnet.assigned == {"agv0": "t1"} and cnet.waiting == []
