import numpy as np
import pytest

from agvsumo.comms import Channel, Message, Receivers


def receivers(**pos):
    return Receivers(tuple(pos), np.array(list(pos.values()), dtype=float))


def test_broadcast_reaches_receivers_in_range_at_end_of_step():
    ch = Channel()
    ch.broadcast(Message("field", "t1", ("p1", 5)), "agv", 0.0, 0.0, 10.0)
    agvs = receivers(agv0=(3.0, 4.0), agv1=(10.0, 0.0), agv2=(10.0, 0.1))
    inbox = ch.end_step({"agv": agvs})
    assert sorted(inbox) == ["agv0", "agv1"]  # 5 m and exactly 10 m; 10.0005 m is out
    assert inbox["agv0"][0].payload == ("p1", 5)
    assert ch.transmitted["field"] == 1 and ch.delivered["field"] == 2
    assert ch.end_step({"agv": agvs}) == {}  # delivered once


def test_sender_does_not_hear_itself_and_kinds_are_separate():
    ch = Channel()
    ch.broadcast(Message("agvfield", "agv0", None), "agv", 0.0, 0.0, 100.0)
    inbox = ch.end_step(
        {"agv": receivers(agv0=(0, 0), agv1=(1, 1)), "transport": receivers(t1=(0, 0))}
    )
    assert list(inbox) == ["agv1"]


def test_unicast_and_infinite_range():
    ch = Channel()
    ch.unicast(Message("ack", "agv1", "t1", receiver="t1"))
    ch.broadcast(Message("req", "t1", None), "agv", 0, 0, float("inf"))
    inbox = ch.end_step({"agv": receivers(agv0=(1e6, 1e6)), "transport": receivers(t1=(0, 0))})
    assert inbox["t1"][0].kind == "ack" and inbox["agv0"][0].kind == "req"
    assert ch.total_transmitted == 2 and ch.total_delivered == 2
    with pytest.raises(ValueError):
        ch.unicast(Message("ack", "a", None))


def test_delay_delivers_later():
    ch = Channel(delay=2)
    ch.unicast(Message("m", "a", 1, receiver="b"))
    assert ch.end_step({}) == {}
    assert ch.end_step({}) == {}
    assert ch.end_step({})["b"][0].payload == 1
    assert ch.delivered["m"] == 1


def test_loss_is_seeded_and_counted():
    def lost_count(seed):
        ch = Channel(np.random.default_rng(seed), loss=0.3)
        for i in range(1000):
            ch.unicast(Message("m", "a", i, receiver="b"))
        got = len(ch.end_step({}).get("b", []))
        assert got + ch.lost["m"] == 1000
        return ch.lost["m"]

    assert lost_count(1) == lost_count(1)
    assert 230 < lost_count(1) < 370
    with pytest.raises(ValueError):
        Channel(loss=1.5)


def test_record_counts_synchronous_protocols():
    ch = Channel()
    ch.record("cnet-request", 1, 14)
    assert ch.total_transmitted == 1 and ch.total_delivered == 14
