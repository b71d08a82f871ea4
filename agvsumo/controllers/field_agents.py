"""The agents of the gradient-field method (report 4.3.1): one per unassigned transport,
one per AGV, and each step's work of the transport agents (4.3.2: the field's range
grows, faster while no AGV is interested). :mod:`.field` drives them."""

from __future__ import annotations

from dataclasses import dataclass, field

from agvsumo.comms import Channel, Message
from agvsumo.view import View


@dataclass
class TransportAgent:
    id: str
    pick: str
    x: float
    y: float
    range: float
    interested: int = 0


@dataclass
class AgvAgent:
    id: str
    transports: dict[str, tuple[str, int, float]] = field(default_factory=dict)  # pick, prio, t
    agvs: dict[str, tuple[tuple[str | None, float], float]] = field(default_factory=dict)
    # the AGV fields heard: sender -> ((its most important transport, distance to it), time)
    mit: str | None = None  # most important transport
    mit_pick: str | None = None
    next_sweep: float = 0.0
    route_key: tuple[str, str] | None = None  # (station, pick) of route_m
    route_m: float = 0.0  # the route distance between them, kept for the next step
    plan_key: tuple | None = None  # (committed station, plan) of plan_m
    plan_m: float = 0.0  # metres along that plan, kept while it stays the same
    chargers: dict[str, tuple[float]] = field(default_factory=dict)  # station -> (time,)
    urgent: bool = False  # its charge began below critical: no work until good


def transport_agents(agents: dict[str, TransportAgent], view: View,
                     inbox: dict[str, list[Message]], q: dict, top: float, stations: dict,
                     channel: Channel) -> None:  # fmt: skip
    """Report 4.3.1-4.3.2: one agent per unassigned transport, ending at pick-up."""
    open_now = view.transports
    for tid in [t for t in agents if t not in open_now]:
        del agents[tid]
    alone, shared = q["rangeGrowth"], q["rangeGrowthInterested"]  # m/s; shared: over n
    dt = view.step_length
    senders = list(open_now)
    payloads, xs, ys, ranges = [], [], [], []
    for tid, t in open_now.items():
        agent = agents.get(tid)
        if agent is None:
            s = stations[t.pick]
            agent = agents[tid] = TransportAgent(tid, t.pick, s.x, s.y, q["transportRange"])
        else:
            msgs, n = inbox.get(tid), 0
            if msgs:  # the interested AGVs: those that acknowledged
                ackers = set()
                for kind, sender, _, _ in msgs:
                    if kind == "ack":
                        ackers.add(sender)
                n = len(ackers)
            agent.interested = n
            agent.range = min(top, agent.range + (shared / n if n else alone) * dt)
        payloads.append((tid, t.pick, t.priority))
        xs.append(agent.x)
        ys.append(agent.y)
        ranges.append(agent.range)
    channel.broadcast_each("transport-field", senders, payloads, "agv", xs, ys, ranges)
