"""The agents of the gradient-field method (report 4.3.1): one per unassigned transport,
one per AGV, and each step's work of the transport agents (4.3.2: the field's range
grows, faster while no AGV is interested). :mod:`.field` drives them."""

from __future__ import annotations

from dataclasses import dataclass, field

from agvsumo.comms import Channel, Message
from agvsumo.world.view import View

SWEEP_EVERY = 5.0  # s between removals of stale cache entries (stale ones are never read)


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

    def listen(self, messages, now: float, lifetime: float, acked: list, ackers: list):
        """Read the inbox into the cache (an ack for the most important transport heard
        again: its id into ``acked``, this AGV's into ``ackers``), and every SWEEP_EVERY
        seconds remove entries older than ``lifetime`` (stale ones are never read)."""
        if messages:
            transports, agvs, mit = self.transports, self.agvs, self.mit
            for kind, sender, payload, _ in messages:
                if kind == "agv-field":
                    agvs[sender] = (payload, now)
                elif kind == "transport-field":
                    tid, pick, prio = payload
                    transports[tid] = (pick, prio, now)
                    if tid == mit:
                        acked.append(tid)  # an ack from this AGV to the transport
                        ackers.append(self.id)
                elif kind == "charger-field":
                    self.chargers[payload] = (now,)
        if now >= self.next_sweep:
            self.next_sweep = now + SWEEP_EVERY
            oldest = now - lifetime
            for cache in (self.transports, self.agvs, self.chargers):
                for key in [k for k, v in cache.items() if v[-1] < oldest]:
                    del cache[key]  # its freshness fell below the threshold

    def buffer_end(self, agv, length) -> tuple[str, str | None, float]:
        """The end of the look-ahead buffer: the last station planned (else the last
        committed), the one before it, and the metres to it (those along a plan kept while
        it stays the same)."""
        plan = agv.plan
        if not plan or agv.parking:
            return agv.committed, agv.committed_from, agv.committed_distance
        committed = agv.committed
        came_from = plan[-2] if len(plan) > 1 else committed
        if self.plan_key != (committed, plan):
            self.plan_key = (committed, plan)
            self.plan_m = sum(
                length[a, b] for a, b in zip((committed, *plan[:-1]), plan, strict=True)
            )
        return plan[-1], came_from, agv.committed_distance + self.plan_m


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
