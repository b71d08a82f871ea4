"""A master control's messages played into a run at set simulated times, without a broker:
the bridge's run (the same controller, demand and fleet) with a scripted inbox, and every
state message the AGVs would have sent when what it reports changed."""

import queue
from dataclasses import dataclass, field
from datetime import UTC, datetime

from agvsumo.sim.loop import Driven, RunConfig, run
from agvsumo.vda5050.agent import VdaAgv
from agvsumo.vda5050.bridge import fleet_flags
from agvsumo.vda5050.driving import PickDemand, VdaController
from agvsumo.vda5050.messages import Vehicle, state


def _key(snap) -> tuple:
    """What a state reports besides where the AGV is and how fast it goes (the bridge
    decides by the agent's dirty flag and :func:`fleet_flags`; the harness checks that
    those catch every change of this)."""
    return (snap.last_node, snap.last_node_sequence, snap.order_id, snap.order_update_id,
            snap.node_states, snap.edge_states, snap.action_states, snap.driving, snap.paused,
            snap.loaded, snap.charging, snap.errors)  # fmt: skip


@dataclass
class Played:
    result: object
    agents: list
    states: list = field(default_factory=list)  # (time, AGV index, state message)
    where: list = field(default_factory=list)  # (time, AGV index, station or None)

    def of(self, i: int) -> list[dict]:
        return [s for _, k, s in self.states if k == i]


def play(cfg, agvs: int, script, duration: float, settings=(), react=None,
         unknown: str = "reject") -> Played:  # fmt: skip
    """``script``: (time, AGV index, topic, message), each delivered in the step after
    ``time``; ``react(now, played)`` may return more of them (a master control that
    answers states)."""
    inbox: queue.Queue = queue.Queue()
    pending = sorted(script, key=lambda m: m[0])
    made: dict = {}

    def controller(layout, distances, channel, rng, starts):
        agents = [VdaAgv(Vehicle(f"agv{i}"), layout, s, unknown=unknown)
                  for i, s in enumerate(starts)]  # fmt: skip
        made["played"] = Played(None, agents)
        made["keys"] = [None] * len(agents)
        made["flags"] = [None] * len(agents)
        return VdaController(agents, inbox, demand)

    def step(now, fleet, view):
        played = made["played"]
        for i, agent in enumerate(played.agents):
            snap = agent.snapshot(view.agvs[i])
            played.where.append((now, i, view.agvs[i].station))
            key = _key(snap)
            if agent.dirty or key != made["keys"][i]:
                # the bridge sends a state only when the agent says it changed or the
                # fleet's flags did: every change of what a state reports is one of those
                last = made["flags"][i]
                assert agent.dirty or fleet_flags(view.agvs[i]) != last, (now, i, key)
                played.states.append((now, i, state(agent.vehicle, snap, datetime.now(UTC))))
                made["keys"][i], agent.dirty = key, False
                made["flags"][i] = fleet_flags(view.agvs[i])
        if react is not None:
            pending.extend(react(now, played) or ())
            pending.sort(key=lambda m: m[0])
        while pending and pending[0][0] <= now:
            _, i, topic, msg = pending.pop(0)
            inbox.put((i, topic, msg))
        return False

    demand = PickDemand()
    result = run(RunConfig(cfg, "vda5050", agvs, duration, 0, tuple(settings)),
                 Driven(controller, demand, step))  # fmt: skip
    made["played"].result = result
    return made["played"]
