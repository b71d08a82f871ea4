"""``python -m agvsumo vda5050``: a scenario's AGVs as VDA 5050 vehicles on an MQTT broker,
driven by a master control (issue 18).

The run is an ordinary :func:`agvsumo.sim.loop.run` (SUMO moves the vehicles, the fleet's
reservations keep them apart) in which the master control's orders take the place of a
controller and a demand (:class:`~agvsumo.vda5050.driving.VdaController`). Simulated time
runs at wall time x ``speed_factor`` (0: as fast as it goes). Each step, after the fleet
has moved:

* ``state`` of every AGV whose reported state changed (order, nodes, edges, actions,
  driving, paused, load, errors; not the position alone, specification 6.10.2), and of
  every AGV at least every ``state_every`` s of wall time, and after a reconnect; every
  second until its topics first receive a message, for a master control that sends no
  stateRequest and would otherwise wait for the periodic state (openTCS's driver);
* ``visualization`` every ``visualization`` s of wall time (0: none);
* ``factsheet`` on a factsheetRequest (and retained at every connect).

The run ends after ``duration`` simulated seconds or on SIGINT / SIGTERM; every AGV then
says OFFLINE. ``out`` gets what ``run --out`` writes (with ``positions.csv`` every
``positions_every`` simulated s) and ``orders.csv`` (each order received, updated,
rejected, finished or failed), whose counts and mean time per order join the measures.

Before SUMO starts, one client connects the way agv0's will (:func:`.broker.probe`): an
unreachable broker, a certificate not trusted, a refused login or subscription is a
one-line error then. A login or subscription refused later (an AGV's own client) ends the
run with that line.
"""

from __future__ import annotations

import math
import queue
import signal
import sys
import threading
import time as wallclock
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import pandas as pd

from agvsumo.errors import AgvsumoError
from agvsumo.files import write_atomically
from agvsumo.sim.loop import (
    Driven,
    RunConfig,
    RunResult,
    fleet_of,
    resolve_run_params,
    run,
)
from agvsumo.sim.outputs import write_outputs
from agvsumo.sumo.scenario import AGV_VTYPE, load_scenario
from agvsumo.vda5050.agent import VdaAgv
from agvsumo.vda5050.broker import Security, endpoint, probe
from agvsumo.vda5050.driving import PickDemand, VdaController
from agvsumo.vda5050.messages import Vehicle, action_names, factsheet, state, visualization
from agvsumo.vda5050.mqtt import Link, client_id, close_all, subscriptions
from agvsumo.world.view import CHARGING

FOREVER = 10 * 365 * 86400.0  # s: a run until it is stopped
FIRST_STATE_EVERY = 1.0  # s of wall time between states until an AGV's topics hear anything
INSECURE = (
    "vda5050: warning: --insecure: the broker's certificate and host name are not "
    "checked; anyone between here and the broker can read and change the messages"
)


@dataclass(frozen=True)
class BridgeConfig:
    scenario: Path
    broker: str = "mqtt://127.0.0.1:1883"
    manufacturer: str = "agvsumo"
    interface: str = "uagv"
    agvs: int | None = None
    speed_factor: float = 1.0
    version: str = "2.1.0"
    out: Path | None = None
    duration: float | None = None  # simulated s; None: until stopped
    visualization: float = 1.0  # s of wall time between visualization messages (0: none)
    state_every: float = 30.0  # s of wall time: the longest a state waits
    settings: tuple[tuple[str, str], ...] = ()
    seed: int = 0
    actions: tuple[tuple[str, str], ...] = ()  # --action NAME=ACTION: other actionTypes
    unknown_actions: str = "reject"  # an order with other actions: rejected, or taken and
    # those actions FAILED ("fail")
    security: Security = field(default_factory=Security)  # TLS, login: mqtts://, --ca, ...
    positions_every: float = 1.0  # simulated s between samples of out's positions.csv


class Bridge:
    """The step hook of the run: pace, publish, stop when asked."""

    def __init__(self, config: BridgeConfig, agents: list[VdaAgv], links: list[Link],
                 stop: threading.Event):  # fmt: skip
        self.config, self.agents, self.links = config, agents, links
        self.stop = stop  # set by SIGINT / SIGTERM
        self.t0 = wallclock.monotonic()
        self.sent_state = [(-math.inf, None)] * len(agents)  # (wall time, what it said)
        self.sent_vis = [-math.inf] * len(agents)
        self.was_connected = [False] * len(agents)

    def step(self, now: float, fleet, view) -> bool:
        factor = self.config.speed_factor
        if factor > 0:
            wait = self.t0 + now / factor - wallclock.monotonic()
            if wait > 0:
                wallclock.sleep(wait)
        for link in self.links:
            if link.failure is not None:
                raise AgvsumoError(link.failure)
        self.publish(view)
        return self.stop.is_set()

    def publish(self, view) -> None:
        """A state where it is due (the agent changed, the fleet's flags for it changed, a
        reconnect, 30 s; 1 s until it first hears anything), visualization at its rate,
        factsheets asked for. The snapshot is built only then: building it for 200 AGVs
        every step cost more than all else."""
        wall, stamp = wallclock.monotonic(), datetime.now(UTC)
        cfg = self.config
        for i, (agent, link) in enumerate(zip(self.agents, self.links, strict=True)):
            v = view.agvs[i]
            flags = fleet_flags(v)
            fresh = link.connected and not self.was_connected[i]
            self.was_connected[i] = link.connected
            last_wall, last_flags = self.sent_state[i]
            vis = cfg.visualization > 0 and wall - self.sent_vis[i] >= cfg.visualization
            every = cfg.state_every if link.heard else min(cfg.state_every, FIRST_STATE_EVERY)
            due = agent.dirty or fresh or flags != last_flags or wall - last_wall >= every
            snap = agent.snapshot(v) if due or vis else None
            if due:
                link.publish("state", state(agent.vehicle, snap, stamp))
                self.sent_state[i] = (wall, flags)
                agent.dirty = False
            if vis:
                link.publish("visualization", visualization(agent.vehicle, snap, stamp))
                self.sent_vis[i] = wall
            while agent.outbox:
                agent.outbox.pop()
                header = agent.vehicle.header("factsheet", stamp)
                link.publish("factsheet", link.factsheet | header)


def fleet_flags(v) -> tuple:
    """What a state reports that the fleet changes, not the agent (which sets ``dirty``):
    driving, loaded, charging."""
    return (v.station is None or v.speed > 0, v.load is not None, v.state == CHARGING)


def serve(config: BridgeConfig, ready=None) -> RunResult:
    """Connect every AGV, run until the duration or a signal, say OFFLINE, write ``out``;
    ``ready(number of AGVs)`` is called once they are connected."""
    ep = endpoint(config.broker, config.security)
    if not (config.speed_factor >= 0 and math.isfinite(config.speed_factor)):
        raise AgvsumoError(f"--speed-factor {config.speed_factor!r} must be a number >= 0")
    names = action_names(config.actions)
    _check_fleet(config)
    if ep.insecure:
        print(INSECURE, file=sys.stderr, flush=True)
    first = Vehicle("agv0", config.manufacturer, config.interface, config.version)
    probe(ep, client_id(first), subscriptions(first))  # before SUMO starts: a one-line error
    inbox: queue.Queue = queue.Queue()
    made: dict = {}

    def controller(layout, distances, channel, rng, starts):
        vehicles = [Vehicle(f"agv{i}", config.manufacturer, config.interface, config.version)
                    for i in range(len(starts))]  # fmt: skip
        agents = [VdaAgv(veh, layout, s, names, config.unknown_actions)
                  for veh, s in zip(vehicles, starts, strict=True)]  # fmt: skip
        links = [Link(i, veh, inbox, factsheet(veh, AGV_VTYPE, config.state_every, layout), ep)
                 for i, veh in enumerate(vehicles)]  # fmt: skip
        made["bridge"] = Bridge(config, agents, links, stop)
        for link in links:
            link.start()
        if ready is not None:
            ready(len(links))
        return VdaController(agents, inbox, made["demand"])

    made["demand"] = PickDemand()
    driven = Driven(controller, made["demand"], lambda now, fleet, view: made["bridge"].step(
        now, fleet, view))  # fmt: skip
    positions = config.positions_every if config.out is not None else 0.0
    run_config = RunConfig(config.scenario, "vda5050", config.agvs, config.duration or FOREVER,
                           config.seed, config.settings, positions_every=positions)  # fmt: skip
    stop = threading.Event()  # (a signal before the bridge exists stops it at its first step)
    before = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        result = run(run_config, driven)
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)
        if "bridge" in made:
            close_all(made["bridge"].links)
    bridge = made["bridge"]
    log = orders_frame(bridge.agents)
    result.measures.update(order_measures(log))
    result.measures["vda_messages_sent"] = float(sum(link.sent for link in bridge.links))
    if config.out is not None:
        write_outputs(result, config.out)
        write_atomically(config.out / "orders.csv", lambda p: log.to_csv(p, index=False))
    return result


def _check_fleet(config: BridgeConfig) -> None:
    """The scenario's files and the fleet it can take, before the broker is tried (the
    run checks them again: this only orders the errors as a user fixes them)."""
    scenario = load_scenario(config.scenario)
    fleet_of(scenario, config.agvs)
    # a master control's run has no controller, so every --set is a run setting: a name
    # that is none was taken without a word (a controller's would mean nothing here)
    resolve_run_params(scenario.run_settings(), config.settings, strict=True)


def orders_frame(agents: list[VdaAgv]) -> pd.DataFrame:
    rows = sorted((r for a in agents for r in a.log), key=lambda r: r[0])
    return pd.DataFrame(rows, columns=["time", "agv", "event", "order", "update", "detail"])


def order_measures(log: pd.DataFrame) -> dict[str, float]:
    """Counts of orders (per AGV and orderId) by what became of them, the last end of each
    counting (an update may reopen a finished order), and the mean time from receipt to
    that end."""
    count = lambda e: float((log.event == e).sum())  # noqa: E731
    got = log[log.event == "received"].groupby(["agv", "order"]).time.first()
    ends = log[log.event.isin(["finished", "failed"])].groupby(["agv", "order"]).last()
    both = ends.index.intersection(got.index)
    times = (ends.time.loc[both] - got.loc[both]).to_numpy(float)
    return {"orders_received": count("received"), "orders_updated": count("updated"),
            "orders_rejected": count("rejected"),
            "orders_finished": float((ends.event == "finished").sum()),
            "orders_failed": float((ends.event == "failed").sum()),
            "order_time_mean_s": float(times.mean()) if times.size else math.nan}  # fmt: skip
