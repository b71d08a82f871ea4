"""Reliable unicasts (controllers/mail.py) on perfect, lossy and delayed channels."""

from channels import Dropping

from agvsumo.comms import Channel
from agvsumo.controllers.mail import Mail


def mailbox(channel):
    got = []
    mail = Mail(channel, lambda kind, s, r, p: got.append((kind, s, r, p)), resend=5.0)
    return mail, got


def test_a_perfect_channel_delivers_at_once_without_acknowledgements():
    mail, got = mailbox(Channel())
    mail.send("order", "server", "agv0", "t1", 0.0, key=("agv", "agv0"))
    assert got == [("order", "server", "agv0", "t1")]
    assert mail.channel.transmitted == {"order": 1}


def test_a_lost_message_is_sent_again_until_acknowledged_and_read_once():
    mail, got = mailbox(Dropping(order=1, order_ack=1))
    mail.send("order", "server", "agv0", "t1", 0.0, key=("agv", "agv0"))
    assert got == []  # lost
    mail.resend_due(4.0)
    assert got == []  # not yet due
    mail.resend_due(5.0)  # arrives; its acknowledgement is lost
    mail.resend_due(10.0)  # arrives again: acknowledged, not read twice
    mail.resend_due(20.0)
    assert got == [("order", "server", "agv0", "t1")]
    assert mail.channel.transmitted == {"order": 3, "order-ack": 2}


def test_a_newer_message_with_the_same_key_replaces_the_waiting_one():
    mail, got = mailbox(Dropping(order=1, cancel=1))
    mail.send("order", "server", "agv0", "t1", 0.0, key=("agv", "agv0"))
    mail.send("cancel", "server", "agv0", "t1", 1.0, key=("agv", "agv0"))
    mail.resend_due(6.0)
    assert got == [("cancel", "server", "agv0", "t1")]  # the stale order is never sent again


def test_a_delayed_message_is_read_from_the_inbox():
    channel = Channel(delay=2)
    mail, got = mailbox(channel)
    mail.send("request", "t3", "server", "t3", 0.0, key=("request", "t3"))
    assert got == [] and channel.end_step({}) == {}
    mail.read(channel.end_step({}), frozenset({"request"}))
    assert got == [("request", "t3", "server", "t3")]
