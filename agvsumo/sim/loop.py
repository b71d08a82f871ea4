"""One run: a scenario, a controller and settings stepped with SUMO to the report's measures.

Each step flows one way: SUMO steps -> the fleet reads SUMO -> packets are removed and
transports created -> the controller sees a read-only view and decides -> the fleet turns
the decisions into safe SUMO commands -> messages sent in the step are delivered -> the
step is recorded.

Settings come from :mod:`agvsumo.settings` (its names are imported from here too).
"""

from __future__ import annotations

import math
import tempfile
import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from agvsumo.comms import Airtime, Channel, channel_measures
from agvsumo.comms.where import Locator, StepReceivers
from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError
from agvsumo.fleet import Fleet, FleetSettings
from agvsumo.fleet.energy import ENERGY_MEASURES
from agvsumo.fleet.jam import jam_table
from agvsumo.layout.distances import Distances
from agvsumo.layout.topology import Topology
from agvsumo.profiles import DEFAULT_PROFILE
from agvsumo.settings import (  # noqa: F401  (imported from here too)
    DEFAULT_CREATION_RATE,
    RUN_PARAMS,
    resolve_params,
    resolve_run_params,
)
from agvsumo.sim.metrics import RunInfo, measures, wait_by_pick, wait_by_priority
from agvsumo.sim.track import Track
from agvsumo.sim.warmup import WarmUp, Window, check_warmup
from agvsumo.sumo.driver import Sumo, SumoError
from agvsumo.sumo.scenario import AGV_VTYPE, load_scenario, routes_xml
from agvsumo.world.battery import (
    battery_settings,
    chargers_in_use,
    supply_warning,
    through_warning,
)
from agvsumo.world.recorder import Recorder
from agvsumo.world.transports import RandomDemand, ReplayDemand, TransportBook
from agvsumo.world.view import View


@dataclass(frozen=True)
class RunConfig:
    scenario: Path
    controller: str = "cnet"
    agvs: int | None = None  # None: the scenario's fleet size
    duration: float = 3600.0  # simulated seconds
    seed: int = 0
    settings: tuple[tuple[str, str], ...] = ()  # --set name=value, in order
    profile: str = DEFAULT_PROFILE  # a named set of settings under the scenario's and --set
    demand: Path | None = None  # replay CSV instead of random creation
    gui: bool = False
    progress: bool = False
    traci: bool = False  # drive SUMO over traci without the GUI (tests of that path)
    trace: str | None = None  # an AGV whose controller decisions are printed on stderr
    positions_every: float = 0.0  # s between samples of positions.csv (0: none)
    gui_delay: float = 0.0  # ms sumo-gui waits between steps
    gui_paused: bool = False  # sumo-gui waits for its play button
    gui_screenshots: tuple[tuple[float, str], ...] = ()  # (time, PNG file) of sumo-gui's view
    sumo_args: tuple[str, ...] = ()  # more of SUMO's options (agvsumo.sumo.outputs)


@dataclass
class RunResult:
    config: RunConfig
    status: str  # ok | deadlock
    params: dict
    measures: dict[str, float]
    events: pd.DataFrame
    samples: pd.DataFrame
    transports: list = field(default_factory=list)
    wall_s: float = 0.0
    # where the wall time went (start-up: from the call to the first step; steps; the
    # measures) and the memory the distance columns took: what the benchmark prints
    cost: dict[str, float] = field(default_factory=dict)
    #: ``stations`` and ``segments``: time and passes per place (:mod:`agvsumo.fleet.usage`)
    usage: dict[str, pd.DataFrame] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)  # about the run's settings

    def tables(self) -> dict[str, pd.DataFrame]:
        return {
            "events": self.events,
            "samples": self.samples,
            "wait_by_pick": wait_by_pick(self.events, self.params.get("warmup", 0.0)),
            "wait_by_priority": wait_by_priority(self.events, self.params.get("warmup", 0.0)),
            "measures": pd.DataFrame([self.measures]),
            **self.usage,
        }


@dataclass(frozen=True)
class Driven:
    """A run driven from outside (a VDA 5050 master control) instead of by a registered
    controller and a demand: what it puts in their place. The fleet is then not
    autonomous (:class:`~agvsumo.fleet.FleetSettings`)."""

    #: (layout, distances, channel, rng, the AGVs' start stations) -> the controller
    controller: Callable
    demand: object  # with due(now, dt, busy_picks), as RandomDemand
    #: (now, fleet, view) after each step; True ends the run (status ok)
    step: Callable[[float, Fleet, View], bool]


def run(config: RunConfig, driven: Driven | None = None) -> RunResult:
    """Simulate ``config`` and compute its measures."""
    entered = wallclock.perf_counter()
    if not (math.isfinite(config.duration) and config.duration > 0):
        raise AgvsumoError(f"duration {config.duration!r} must be a positive number of seconds")
    scenario = load_scenario(config.scenario)
    run_p, ctrl_p = _params(config, scenario, driven)
    check_warmup(run_p["warmup"], config.duration)
    layout = scenario.layout
    n_agvs, topology, starts = fleet_of(scenario, config.agvs)
    distances = Distances(layout)
    seeds = np.random.SeedSequence(config.seed).spawn(4)
    demand_rng, packet_rng, ctrl_rng, comm_rng = (np.random.default_rng(s) for s in seeds)
    period = distances.diameter / float(AGV_VTYPE["maxSpeed"])
    book = TransportBook(layout, period, run_p["deletion"], packet_rng)
    demand = _demand(config, layout, run_p, demand_rng) if driven is None else driven.demand
    rec = Recorder()
    _check_trace(config.trace, n_agvs)
    fleet_settings = _fleet_settings(run_p, period, autonomous=driven is None)
    wall0 = wallclock.perf_counter()
    with tempfile.TemporaryDirectory(prefix="agvsumo-run-") as tmp:
        routes = Path(tmp) / "fleet.rou.xml"
        routes.write_bytes(routes_xml(layout, starts))
        sumo = _start_sumo(config, scenario.sumocfg, routes, layout)
        try:
            dt = sumo.api.simulation.getDeltaT()
            fleet = Fleet(layout, distances, sumo, starts, book, rec, fleet_settings, topology)
            channel = _channel(run_p, comm_rng, dt, Locator(fleet, book, layout))
            controller = _controller(config, driven, distances, channel, ctrl_p, ctrl_rng, starts)
            try:
                stepping = wallclock.perf_counter()
                observers, track = _observers(config, sumo, layout, fleet, controller, rec)
                warm = WarmUp(run_p["warmup"], fleet)
                observers.append(warm)
                if driven is not None:
                    observers.append(lambda now, view: driven.step(now, fleet, view))
                status = _loop(config, sumo, fleet, book, demand, controller, channel, rec, dt,
                               observers)  # fmt: skip
                stepped = wallclock.perf_counter()
                for agv_id, odo in fleet.odometers().items():
                    rec.event(fleet.time, "odometer", agv_id, None, None, odo)
            except sumo.error as exc:
                raise SumoError(f"SUMO refused a command at t={fleet.time:g}: {exc}") from None
        finally:
            sumo.close()
    params = {**run_p, **getattr(controller, "params", ctrl_p)}  # as run: derived's values
    result = _result(config, status, params, rec, fleet, book, channel, distances,
                     warm.window, track, dt, wall0)  # fmt: skip
    result.warnings += _battery_warnings(layout, n_agvs, fleet_settings.battery)
    done = wallclock.perf_counter()
    result.cost = {"startup_s": stepping - entered, "steps_s": stepped - stepping,
                   "finish_s": done - stepped, "routing_mb": distances.nbytes / 1e6}  # fmt: skip
    return result


def _check_trace(trace: str | None, n_agvs: int) -> None:
    if trace is not None and trace not in {f"agv{i}" for i in range(n_agvs)}:
        raise AgvsumoError(f"--trace {trace!r}: no such AGV (agv0 .. agv{n_agvs - 1})")


def _controller(config: RunConfig, driven: Driven | None, distances: Distances, channel,
                ctrl_p: dict, rng: np.random.Generator, starts: list[str]):  # fmt: skip
    """The run's controller: the registry's (with its parameters), or a master control's
    (no controller parameters)."""
    layout = distances.layout
    if driven is None:
        cls = registry()[config.controller]
        return cls(layout, distances, channel, ctrl_p, rng, trace=config.trace)
    return driven.controller(layout, distances, channel, rng, starts)


def _result(config: RunConfig, status: str, params: dict, rec: Recorder, fleet: Fleet,
            book: TransportBook, channel: Channel, distances: Distances, window: Window,
            track: Track | None, dt: float, wall0: float) -> RunResult:  # fmt: skip
    """The run's result: its records as frames and the measures computed from them (its
    wall time counted from ``wall0`` up to the measures)."""
    events, samples = rec.events_frame(), rec.samples_frame()
    measures = _measures(events, samples, fleet, dt, distances, window)
    measures |= channel_measures(channel, fleet.time)
    return RunResult(config, status, params, measures, events, samples,
                     list(book.all.values()), wallclock.perf_counter() - wall0,
                     usage=_tables(fleet, track, status))  # fmt: skip


def _tables(fleet: Fleet, track: Track | None, status: str) -> dict[str, pd.DataFrame]:
    """The run's tables besides events and samples: time and passes per place, the
    positions (where tracked), and who waited for whom if the run ended stuck."""
    tables = fleet.usage.tables(fleet.time)
    if track is not None:
        tables["positions"] = track.frame()
    if status != "ok":
        tables["jam"] = jam_table(fleet.agvs, fleet.time)
    return tables


def fleet_of(scenario, agvs: int | None) -> tuple[int, Topology, list[str]]:
    """The fleet size (``agvs``, else the scenario's), the layout's topology and the start
    stations, or a one-line error if the layout cannot take that fleet (before SUMO
    starts)."""
    n = agvs if agvs is not None else scenario.agvs
    topology = Topology(scenario.layout)
    starts = scenario.starts(n, topology)
    topology.check_fleet(starts)
    return n, topology, starts


def _battery_warnings(layout, n_agvs: int, battery) -> list[str]:
    """What a run with batteries should be told of its chargers (none without)."""
    if battery is None:
        return []
    chargers = chargers_in_use(layout.charges, battery)
    found = (supply_warning(n_agvs, len(chargers), battery), through_warning(layout, chargers))
    return [w for w in found if w]


def _params(config: RunConfig, scenario, driven: Driven | None) -> tuple[dict, dict]:
    """The run's and the controller's parameters (a driven run has no controller's)."""
    if driven is not None:
        return resolve_run_params(scenario.run_settings(), config.settings, config.profile), {}
    return resolve_params(config.controller, scenario.run_settings(), config.settings,
                          config.profile)  # fmt: skip


def _fleet_settings(run_p: dict, crossing_s: float, autonomous: bool = True) -> FleetSettings:
    """The fleet's settings; ``crossing_s``: the time to drive the layout's diameter."""
    return FleetSettings(
        dwell=run_p["dwell"],
        top_speed=float(AGV_VTYPE["maxSpeed"]),
        reserve_ahead=run_p["reserve_ahead"],
        park_after=run_p["park_after"],
        stall_timeout=run_p["stall_timeout"],
        progress_timeout=progress_timeout(run_p, crossing_s),
        lanes=run_p["lanes"],
        stacks=run_p["stacks"],
        reroute_after=run_p["reroute_after"],
        route_wait_m=run_p["route_wait_m"],
        battery=battery_settings(run_p),
        autonomous=autonomous,
    )


def progress_timeout(run_p: dict, crossing_s: float) -> float:
    """``progress_timeout`` as set, or by default (0) twice the time an AGV needs to cross
    the layout and dwell once, at least ``stall_timeout``: one transport far from every
    AGV must not end a light run (warehouse: 1,088 s)."""
    if run_p["progress_timeout"] > 0:
        return run_p["progress_timeout"]
    return max(run_p["stall_timeout"], 2.0 * (crossing_s + run_p["dwell"]))


def _channel(run_p: dict, rng: np.random.Generator, dt: float, locate: Locator) -> Channel:
    """The run's message channel: loss, delay and (if set) a capacity, with radio cells
    where the fleet's AGVs and the stations are."""
    airtime = None
    if run_p["msg_bandwidth"] > 0:
        airtime = Airtime(run_p["msg_bandwidth"], dt, run_p["msg_cell"], run_p["msg_queue"])
    return Channel(rng, run_p["msg_loss"], run_p["msg_delay"], airtime, locate)


def _start_sumo(config: RunConfig, sumocfg: Path, routes: Path, layout) -> Sumo:
    """SUMO on the scenario with our fleet's routes; it never teleports a vehicle (the fleet
    counts a teleport as a deadlock instead)."""
    args = ["--route-files", str(routes), "--seed", str(config.seed),
            "--end", str(config.duration + 60), "--no-warnings", "--no-step-log",
            "--time-to-teleport", "-1", *config.sumo_args]  # fmt: skip
    if config.gui:
        from agvsumo.sim.gui import window_args, write_view_settings

        view = write_view_settings(layout, routes.parent, config.gui_delay)
        args += ["--gui-settings-file", str(view), *window_args(layout)]
    return Sumo(sumocfg, args, gui=config.gui, paused=config.gui_paused)


def _measures(events: pd.DataFrame, samples: pd.DataFrame, fleet: Fleet, dt: float,
              distances: Distances, window: Window) -> dict[str, float]:  # fmt: skip
    """The report's measures of the records over ``window``, and the fleet's own counts."""
    n_agvs = len(fleet.agvs)
    info = RunInfo(fleet.time, dt, n_agvs, dict(fleet.state_seconds), fleet.busy_seconds)
    out = measures(events, samples, info, distances, window)
    out.update(
        collisions=float(fleet.collisions),
        shared_station_steps=float(fleet.shared_station_steps),
        head_on_steps=float(fleet.head_on_steps),
        teleports=float(fleet.teleports),
        longest_no_progress_s=fleet.progress.longest,
        agvs=float(n_agvs),
        simulated_s=fleet.time,
    )
    if fleet.energy is None:
        out.update((m, math.nan) for m in ENERGY_MEASURES)
    else:
        out.update(fleet.energy.measures(fleet.time / 3600.0))
    return out


def _demand(config: RunConfig, layout, run_p: dict, rng: np.random.Generator):
    if config.demand is not None:
        return ReplayDemand(layout, config.demand)
    return RandomDemand(layout, run_p["creation_rate"], rng)


def _observers(config, sumo, layout, fleet, controller, rec) -> tuple[list, Track | None]:
    """What watches each step without changing it: the positions track (returned too,
    for its table), the GUI overlay."""
    out = []
    track = Track(config.positions_every, fleet.ids) if config.positions_every else None
    if track is not None:
        out.append(lambda now, view: track.sample(now, fleet.positions(), fleet.agvs))
    if config.gui:
        from agvsumo.sim.gui import Overlay

        overlay = Overlay(sumo.api, layout, config.gui_screenshots)
        out.append(lambda now, view: overlay.update(now, fleet, view, controller, rec.events))
    return out, track


def _loop(config, sumo, fleet, book, demand, controller, channel, rec, dt, observers) -> str:
    n_steps = round(config.duration / dt)
    inbox: dict = {}
    for agv in fleet.agvs:
        rec.event(0.0, "trip", agv.id, None, agv.path[0][1], 0.0)
    layout = fleet.layout
    bar = tqdm(
        total=n_steps,
        unit="step",
        disable=not config.progress,
        mininterval=0.5,
        desc=f"{config.controller} x{len(fleet.agvs)}",
        leave=False,
    )
    try:
        for step in range(1, n_steps + 1):
            sumo.step()
            now = sumo.time
            fleet.sync(now, dt)
            for station, tid in book.remove_packets():
                rec.event(now, "removed", None, tid, station)
            for d in demand.due(now, dt, book.busy_picks):
                t = book.create(d, now)
                rec.event(now, "created", None, t.id, t.pick, float(t.initial_priority))
            view = fleet.view(step, dt)
            fleet.apply(controller.decide(view, inbox))
            fleet.advance()
            inbox = channel.end_step(lambda v=view: StepReceivers(fleet, v, layout))
            rec.sample(now, len(book.open), channel.total_transmitted, channel.total_delivered)
            if fleet.energy is not None:
                rec.sample_soc(now, fleet.energy.soc_pct())
            if any([observe(now, view) for observe in observers]):
                return "ok"  # (an outside driver's step ended the run)
            if step % 100 == 0:
                bar.update(100)
            if fleet.status != "ok":
                return fleet.status
    finally:
        bar.close()
    return "ok"
