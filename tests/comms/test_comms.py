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


def test_messages_read_now_on_a_perfect_channel_are_counted_and_arrive_at_once():
    ch = Channel()
    assert ch.send_now("cnet-request", "t0", ["agv0", "agv1", "agv2"], (1,), True) is None
    assert ch.send_each_now("cnet-reply", ["agv0", "agv1", "agv2"], "t0", None) is None
    assert ch.transmitted == {"cnet-request": 1, "cnet-reply": 3}
    assert ch.delivered == {"cnet-request": 3, "cnet-reply": 3}
    assert ch.end_step({}) == {}  # nothing left in the channel


def test_messages_read_now_wait_out_the_delay_in_the_inbox():
    ch = Channel(delay=2)  # step t sends; read in step t + 2, as a broadcast sent then
    got = ch.send_now("cnet-award", "t0", ["agv1"], ("t0", 1))
    assert got.tolist() == [False] and ch.delivered["cnet-award"] == 0
    got = ch.send_each_now("cnet-reply", ["agv0", "agv1"], "t0", lambda k: k * 10)
    assert ch.end_step({}) == {}  # inbox of step t + 1
    inbox = ch.end_step({})  # inbox of step t + 2
    assert inbox["agv1"] == [Message("cnet-award", "t0", ("t0", 1), "agv1")]
    assert [m.payload for m in inbox["t0"]] == [0, 10]
    assert ch.delivered == {"cnet-award": 1, "cnet-reply": 2}


def test_messages_read_now_are_lost_with_the_seeded_probability():
    ch = Channel(np.random.default_rng(3), loss=0.3)
    got = ch.send_now("req", "t0", [f"agv{i}" for i in range(1000)], None, True)
    assert ch.transmitted["req"] == 1
    assert ch.delivered["req"] == int(got.sum()) and ch.lost["req"] == 1000 - int(got.sum())
    assert 230 < ch.lost["req"] < 370
    assert ch.end_step({}) == {}  # lost, not late


def brute_force(broadcasts, rec, listening=None):
    """Inboxes by the full distance matrix, one broadcast after the other (so receivers
    come in the order of their first message, then of their column)."""
    out: dict = {}
    for msg, x, y, r in broadcasts:
        for name, (px, py) in zip(rec.ids, rec.xy.tolist(), strict=True):
            if listening is not None and name not in listening:
                continue
            if name != msg.sender and (x - px) * (x - px) + (y - py) * (y - py) <= r * r:
                out.setdefault(name, []).append(msg)
    return out


@pytest.mark.parametrize("seed", range(8))
def test_spatial_index_and_batches_match_the_full_distance_matrix(seed):
    rng = np.random.default_rng(seed)
    n = 60
    ids = tuple(f"agv{i}" for i in range(n))
    xy = rng.uniform(0, 100, (n, 2)).round(1)  # rounded: many pairs exactly at a range
    if seed == 6:
        xy[:, 0] = 50.0  # all on one line: a single strip
    if seed == 7:
        xy *= 1000.0  # far apart, ranges small against the layout
    rec = Receivers(ids, xy)
    fields = [(Message("agv-field", ids[i], i), *xy[i], 10.0) for i in rng.permutation(n)[:40]]
    ranges = [0.0, 5.0, 20.0, 250.0, np.inf]
    transports = [(Message("transport-field", f"t{k}", k), *rng.uniform(0, 100, 2).round(1),
                   float(rng.choice(ranges))) for k in range(15)]  # fmt: skip
    listening = None if seed % 2 else [ids[i] for i in sorted(rng.permutation(n)[:35])]
    expected = brute_force(transports + fields, rec, listening)
    singles = Channel()
    for msg, x, y, r in transports + fields:
        singles.broadcast(msg, "agv", x, y, r)
    batched = Channel()
    for kind, part in (("transport-field", transports), ("agv-field", fields)):
        msgs, x, y, r = zip(*part, strict=True)
        batched.broadcast_each(kind, [m.sender for m in msgs], [m.payload for m in msgs], "agv",
                               x, y, r if kind == "transport-field" else 10.0)  # fmt: skip
    for ch in (singles, batched):
        if listening is not None:
            ch.listen_only("agv", listening)
        inbox = ch.end_step({"agv": rec})
        assert inbox == expected
        assert list(inbox) == list(expected)  # by first message, then column
        delivered = sum(len(v) for v in expected.values())
        assert ch.total_delivered == delivered and ch.total_transmitted == 55
        by_kind = sum(len([m for m in v if m.kind == "agv-field"]) for v in expected.values())
        assert ch.delivered["agv-field"] == by_kind
    assert len(expected) > 5  # the case is not empty


def test_listeners_last_one_step_and_must_be_receivers():
    ch = Channel()
    rec = receivers(agv0=(0, 0), agv1=(1, 0))
    ch.broadcast(Message("f", "t1", None), "agv", 0, 0, 5)
    ch.listen_only("agv", ["agv1"])
    assert list(ch.end_step({"agv": rec})) == ["agv1"]
    ch.broadcast(Message("f", "t1", None), "agv", 0, 0, 5)
    assert list(ch.end_step({"agv": rec})) == ["agv0", "agv1"]  # everyone again
    ch.broadcast(Message("f", "t1", None), "agv", 0, 0, 5)
    ch.listen_only("agv", ["agv7"])
    with pytest.raises(ValueError, match="agv7"):
        ch.end_step({"agv": rec})


def test_unicasts_at_once_are_unicasts_one_by_one():
    one, many = Channel(), Channel()
    sent = [("agv1", "t1"), ("agv2", "t1"), ("agv1", "t2")]
    for sender, tid in sent:
        one.unicast(Message("ack", sender, tid, receiver=tid))
    many.unicast_each("ack", [s for s, _ in sent], [t for _, t in sent], [t for _, t in sent])
    many.unicast_each("ack", [], [], [])  # nothing: not even a count of 0
    assert many.end_step({}) == one.end_step({})
    assert many.transmitted == one.transmitted and many.delivered == one.delivered
    assert list(many.transmitted) == ["ack"]


def test_broadcasts_at_once_need_a_position_and_range_per_sender():
    ch = Channel()
    with pytest.raises(ValueError, match="2 senders, but 1 x"):
        ch.broadcast_each("f", ["a", "b"], [1, 2], "agv", [0.0], [0.0, 1.0], 5.0)
    with pytest.raises(ValueError, match="3 ranges"):
        ch.broadcast_each("f", ["a", "b"], [1, 2], "agv", [0.0, 1.0], [0.0, 1.0], [1, 2, 3])
