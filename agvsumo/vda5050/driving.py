"""The run's side of a master control (issue 18): its messages handed to the AGVs each
step, the AGVs' decisions to the fleet, and the packets their pick actions ask for.

This is what :class:`agvsumo.sim.loop.Driven` puts in place of a registered controller and a
demand. It sees the fleet through the same read-only view as every controller.
"""

from __future__ import annotations

import queue
from collections.abc import Callable
from typing import ClassVar

from agvsumo.vda5050.agent import VdaAgv
from agvsumo.vda5050.inbound import decode, log, normalise, out_of_range, references
from agvsumo.vda5050.messages import schema
from agvsumo.world.battery import chargers_in_use
from agvsumo.world.transports import OPEN_DROP, Demand

PRIORITY = 5  # VDA 5050 orders carry none: the transports' priority (for the tables only)


class PickDemand:
    """A packet at each station where a pick action asked for one, in the next step."""

    def __init__(self):
        self.asked: list[str] = []

    def due(self, now: float, dt: float, busy_picks: Callable) -> list[Demand]:
        out = [Demand(now, station, OPEN_DROP, PRIORITY) for station in self.asked]
        self.asked = []
        return out


class VdaController:
    """Each step: the messages received since the last one, in their order, then each
    AGV's decisions."""

    NAME = "vda5050"
    PARAMS: ClassVar[dict] = {}

    def __init__(self, agents: list[VdaAgv], inbox: queue.Queue, demand: PickDemand):
        self.agents = agents
        self.inbox = inbox  # (AGV index, topic, payload bytes, or a message dict)
        self.demand = demand
        self.params: dict = {}
        self.chargers: frozenset | None = None  # the charge stations in use, at the first step

    def decide(self, view, _inbox) -> list:
        now = view.time
        while True:
            try:
                index, topic, msg = self.inbox.get_nowait()
            except queue.Empty:
                break
            self._deliver(self.agents[index], view.agvs[index], topic, msg, now)
        out = []
        if self.chargers is None:
            self.chargers = frozenset(chargers_in_use(view.layout.charges, view.battery)
                                      if view.battery else ())  # fmt: skip
        for agent, v in zip(self.agents, view.agvs, strict=True):
            out += agent.step(v, view.transports, now, self.chargers)
            if agent.want_pick is not None:
                self.demand.asked.append(agent.want_pick)
                agent.want_pick = None
        return out

    def _deliver(self, agent: VdaAgv, v, topic: str, payload, now: float) -> None:
        """One message to ``agent``: decoded and checked (:mod:`.inbound`), what is wrong
        with it reported in the AGV's state. Nothing a client sends may end the run, so
        an error of the bridge's own while handling it is reported the same way (and
        logged with its traceback) instead of raised: the fuzz tests look for it."""
        msg = decode(payload)
        if isinstance(msg, str):  # refused before it could be read
            agent.refuse("validationError", f"{topic}: {msg}", (("topic", topic),))
            return
        try:
            msg = normalise(topic, msg)
            if topic == "order":
                agent.take_order(msg, v, now)
            elif topic == "instantActions":
                self._instant(agent, v, msg)
        except Exception as exc:  # (see the docstring)
            log.exception("vda5050: %s on %s", type(exc).__name__, topic)
            agent.refuse("internalError", f"{topic}: not handled ({type(exc).__name__}: "
                         f"{exc})", references(topic, msg, "orderId"))  # fmt: skip

    @staticmethod
    def _instant(agent: VdaAgv, v, msg: dict) -> None:
        problem = next(_INSTANT.iter_errors(msg), None)
        if problem is not None:
            where = "/".join(str(p) for p in problem.path)
            agent.refuse("validationError", f"instantActions: {where}{': ' if where else ''}"
                         f"{problem.message}", references("instantActions", msg))  # fmt: skip
            return
        if bad := out_of_range(msg):
            agent.refuse("validationError", f"instantActions: {bad}",
                         references("instantActions", msg))  # fmt: skip
            return
        for action in msg["actions"]:
            agent.instant_action(action, v, references("instantActions", msg))


def _instant_validator():
    import jsonschema

    return jsonschema.Draft202012Validator(schema("instantActions"))


_INSTANT = _instant_validator()
