"""CNET (report 6.2.1) on a tiny layout with hand-computed bids, without SUMO."""

import pytest
from views import DIAG, DIST, LAYOUT, agv, transport, view

from agvsumo.comms import Channel
from agvsumo.controllers.cnet import CnetController
from agvsumo.view import Assign, Drop, PickUp, Reroute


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
