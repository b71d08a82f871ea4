"""The taxi peer: SUMO's own taxi dispatcher on the same network and the same transports.

``python -m agvsumo peer-taxi SCENARIO --demand DEMAND.csv [--algorithm ALG]`` gives every
AGV of the scenario a SUMO taxi device (``line="taxi"``, a container capacity of 1, no
persons) and turns every row of the demand CSV into a SUMO *container* that appears at its
time on the pick station and asks for a taxi to its drop station. SUMO's dispatcher
(``--device.taxi.dispatch-algorithm``: greedy, greedyClosest, routeExtension; called every
second) assigns taxis, SUMO plans their routes and drives them; agvsumo only watches.

The same as in an agvsumo run: the network, the AGV vehicle type (speed, acceleration,
length), the start stations, the demand rows and the dwell time (``loadingDuration``: a
container takes ``dwell`` seconds to load and to unload).

How the physics differ (why the taxi peer is a reference, not a like-for-like rival):

* no station reservations: several taxis may wait at one station, and the two directions
  of a bidirectional segment are separate SUMO edges, so taxis meet head-on and pass
  through each other there (SUMO does not collide vehicles on opposite edges);
* taxi stops are parking stops: a loading or idle taxi leaves the lane, so it blocks
  nobody, which a real AGV standing on a station does;
* idle taxis stop where they are (``idle-algorithm stop``), off the lane; no park stations;
* SUMO plans routes by travel time (it may choose other routes than the shortest);
* priorities are ignored (SUMO's dispatchers do not know them), and a drop location does
  not hold a dropped packet: the next one may be dropped at once.

Measures that apply, from what SUMO reports (its stop output for pick-ups, its trip
information for deliveries, the taxis' odometers):
``wait_s`` (creation to the start of the pick-up stop), ``wait_all_s`` (the same over
every transport created, one not picked up counting until the end), ``waiting``
(time-average number of transports not yet picked up), ``idle_pct`` (share of taxi time
empty with no customer), ``distance_per_transport_m``, the throughput, the counts and
``collisions``.
There are no messages (the dispatcher is a function call inside SUMO) and no
``considered`` or ``distance_ratio``; they are left empty. A run in which taxis with work
have not moved for ``stall_timeout`` seconds ends with status ``deadlock``.
"""

from __future__ import annotations

import math
import tempfile
import time as wallclock
from dataclasses import dataclass
from pathlib import Path

import sumolib
from lxml import etree

from agvsumo.errors import AgvsumoError
from agvsumo.sumo.driver import Sumo, SumoError
from agvsumo.sumo.scenario import AGV_VTYPE, Scenario, arrival, load_scenario
from agvsumo.world.transports import Demand, read_demand

ALGORITHMS = ("greedy", "greedyClosest", "routeExtension")
EMPTY = 0  # SUMO's taxi state: no customer, none assigned
EDGE_MARGIN = 0.1  # m: containers wait this far before the end of the segment into a station


@dataclass(frozen=True)
class TaxiConfig:
    scenario: Path
    demand: Path
    agvs: int | None = None
    duration: float = 3600.0
    algorithm: str = "greedy"
    seed: int = 0
    dwell: float = 10.0
    stall_timeout: float = 300.0
    warmup: float = 0.0  # s left out of the measures (agvsumo.sim.warmup)


@dataclass
class TaxiResult:
    config: TaxiConfig
    status: str
    measures: dict[str, float]
    wall_s: float


def taxi_routes(scenario: Scenario, starts: list[str], rows: list[Demand], dwell: float) -> bytes:
    """The taxis (one per start station) and one container per demand row."""
    layout = scenario.layout
    root = etree.Element("routes")
    vtype = dict(AGV_VTYPE, personCapacity="0", containerCapacity="1", loadingDuration=f"{dwell:g}")
    vt = etree.SubElement(root, "vType", vtype)
    etree.SubElement(vt, "param", key="has.taxi.device", value="true")
    for i, sid in enumerate(starts):
        edge, length = arrival(layout, sid)
        veh = etree.SubElement(
            root, "vehicle", id=f"agv{i}", type="agv", depart="0", line="taxi",
            departPos=f"{length:.4f}", departSpeed="0",
        )  # fmt: skip
        etree.SubElement(veh, "route", edges=edge)
    for k, row in enumerate(rows):
        pick_edge, pick_len = arrival(layout, row.pick)
        drop_edge, drop_len = arrival(layout, row.drop)
        cont = etree.SubElement(
            root, "container", id=f"t{k}", depart=f"{row.time:.2f}",
            departPos=f"{pick_len - EDGE_MARGIN:.4f}",
        )  # fmt: skip
        etree.SubElement(
            cont, "transport", attrib={"from": pick_edge, "to": drop_edge, "lines": "taxi",
                                       "arrivalPos": f"{drop_len - EDGE_MARGIN:.4f}"},
        )  # fmt: skip
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def run_taxi(config: TaxiConfig) -> TaxiResult:
    """Run SUMO's taxi dispatcher on the scenario and the demand; measures afterwards."""
    if config.algorithm not in ALGORITHMS:
        raise AgvsumoError(
            f"unknown taxi algorithm {config.algorithm!r}; known: {', '.join(ALGORITHMS)}"
        )
    wall0 = wallclock.perf_counter()
    scenario = load_scenario(config.scenario)
    n = config.agvs or scenario.agvs
    starts = scenario.starts(n)
    rows = [r for r in read_demand(scenario.layout, config.demand) if r.time < config.duration]
    with tempfile.TemporaryDirectory(prefix="agvsumo-taxi-") as tmp:
        routes, stops, trips = (Path(tmp) / f for f in ("taxi.rou.xml", "stops.xml", "trips.xml"))
        routes.write_bytes(taxi_routes(scenario, starts, rows, config.dwell))
        sumo = Sumo(scenario.sumocfg, [
            "--route-files", str(routes), "--seed", str(config.seed),
            "--end", str(config.duration), "--no-warnings", "--no-step-log",
            "--time-to-teleport", "-1",
            "--stop-output", str(stops), "--tripinfo-output", str(trips),
            "--device.taxi.dispatch-algorithm", config.algorithm,
            "--device.taxi.dispatch-period", "1", "--device.taxi.idle-algorithm", "stop",
        ])  # fmt: skip
        try:
            watch = _watch(sumo, n, config)
        except sumo.error as exc:
            raise SumoError(f"SUMO refused a command: {exc}") from None
        finally:
            sumo.close()
        pickups, drops = _pickups(stops), _arrivals(trips)
    measures = taxi_measures(rows, pickups, drops, watch, n, config.warmup)
    return TaxiResult(config, watch.status, measures, wallclock.perf_counter() - wall0)


@dataclass
class _Watch:
    status: str
    time: float
    idle_seconds: float
    distance: float
    collisions: int
    teleports: int
    step_length: float
    warm: tuple[float, float] = (0.0, 0.0)  # idle seconds and distance at the warm-up's end


def _watch(sumo: Sumo, n: int, config: TaxiConfig) -> _Watch:
    """Step SUMO to the end; sample the empty taxis and whether busy taxis move."""
    api = sumo.api
    dt = api.simulation.getDeltaT()
    idle = 0.0
    collisions = 0
    last_move = 0.0
    status = "ok"
    warm = None if config.warmup > 0 else (0.0, 0.0)
    while sumo.time < config.duration - 1e-9:
        sumo.step()
        now = sumo.time
        collisions += len(sumo.collisions())
        states = sumo.vehicles(n)
        empty = set(api.vehicle.getTaxiFleet(EMPTY))
        idle += len(empty) * dt
        busy = [s for vid, s in states.items() if vid not in empty]
        if not busy or any(s.speed > 0 for s in busy):
            last_move = now
        elif now - last_move >= config.stall_timeout:
            status = "deadlock"  # taxis with work stood still: a gridlock
            break
        if warm is None and now >= config.warmup - 1e-9:
            warm = (idle, sum(sumo.odometer(v) for v in api.vehicle.getIDList()))
    distance = sum(sumo.odometer(v) for v in api.vehicle.getIDList())
    return _Watch(status, sumo.time, idle, distance, collisions, sumo.teleports(), dt,
                  warm or (idle, distance))  # fmt: skip


def _pickups(path: Path) -> dict[str, float]:
    """When each container's pick-up stop started, from SUMO's stop output (a stop is
    written when it ends: a loading still under way at the end is no pick-up)."""
    pickups: dict[str, float] = {}
    if path.is_file():
        for stop in sumolib.xml.parse(str(path), "stopinfo"):
            kind, _, rest = (stop.actType or "").partition(" ")
            if kind == "pickup":
                pickups[rest.split(" ")[0]] = float(stop.started)
    return pickups


def _arrivals(path: Path) -> dict[str, float]:
    """When each delivered container was unloaded, from SUMO's trip information (written
    when a container arrives; the drop-off stop of a taxi with no next job never ends)."""
    arrivals: dict[str, float] = {}
    if path.is_file():
        for info in sumolib.xml.parse(str(path), "containerinfo"):
            arrivals[info.id] = float(info.transport[0].arrival)
    return arrivals


def taxi_measures(
    rows: list[Demand], pickups: dict[str, float], drops: dict[str, float], w: _Watch, n: int,
    warmup: float = 0.0,
) -> dict[str, float]:  # fmt: skip
    """The measures that apply to the taxi peer (module doc); others are NaN. Over the run
    after ``warmup`` (:mod:`agvsumo.sim.warmup`): the transports created then, the drops then."""
    span = max(0.0, w.time - warmup)
    created = {f"t{k}": r.time for k, r in enumerate(rows) if r.time >= warmup}
    waits = [pickups[c] - t for c, t in created.items() if c in pickups]
    wait = sum(waits) / len(waits) if waits else math.nan
    # every transport created in the run waits until its pick-up, or until the end
    so_far = [min(pickups.get(c, w.time), w.time) - t for c, t in created.items() if t < w.time]
    not_picked = sum(so_far)
    wait_all = not_picked / len(so_far) if so_far else math.nan
    still_open = sum(1 for c, t in created.items() if t < w.time and c not in pickups)
    done = sum(1 for t in drops.values() if warmup <= t <= w.time + 1e-9)
    idle, distance = w.idle_seconds - w.warm[0], w.distance - w.warm[1]
    nan = math.nan
    per_100 = 100.0 / span if span else nan
    return {
        "wait_s": wait,
        "waiting": not_picked / span if span else nan,
        "distance_ratio": nan,
        "considered": nan,
        "idle_pct": 100.0 * idle / (n * span) if span else nan,
        "distance_per_transport_m": distance / done if done else nan,
        "throughput_per_100s": done * per_100,
        "throughput_per_hour": done * 3600.0 / span if span else nan,
        "wait_all_s": wait_all,
        "transports_open_at_end": float(still_open),
        "transports_created": float(sum(1 for t in created.values() if t < w.time)),
        "transports_picked": float(len(waits)),
        "transports_done": float(done),
        "distance_m": distance,
        "collisions": float(w.collisions),
        "teleports": float(w.teleports),
        "agvs": float(n),
        "simulated_s": w.time,
        "deadlocks": float(w.status == "deadlock"),
        "wait_steps": wait / w.step_length,
        "wait_all_steps": wait_all / w.step_length,
        "throughput_per_100_steps": done * per_100 * w.step_length,
    }
