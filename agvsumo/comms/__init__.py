"""Messages between agents through one channel (report 4.3.1, 4.5): see
:mod:`agvsumo.comms.channel`."""

from agvsumo.comms.channel import Channel, Message, Receivers

__all__ = ["Channel", "Message", "Receivers"]
