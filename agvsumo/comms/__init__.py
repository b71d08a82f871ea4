"""Messages between agents through one channel (report 4.3.1, 4.5): see
:mod:`agvsumo.comms.channel`; its capacity: :mod:`agvsumo.comms.airtime`."""

from agvsumo.comms.airtime import Airtime
from agvsumo.comms.channel import Channel, Message, Receivers


def channel_measures(channel: Channel, duration: float) -> dict[str, float]:
    """What the channel did in a run: messages lost (``msg_loss``), dropped for want of
    airtime, the busiest radio cell's load (% of its capacity) and the mean wait for
    airtime (s); NaN load and wait without a capacity."""
    air = channel.airtime
    return {
        "lost_messages": float(sum(channel.lost.values())),
        "dropped_messages": float(sum(air.dropped.values())) if air else 0.0,
        "channel_load_pct": air.load_pct(duration) if air else float("nan"),
        "airtime_wait_s": air.mean_wait_s() if air else float("nan"),
    }


__all__ = ["Airtime", "Channel", "Message", "Receivers", "channel_measures"]
