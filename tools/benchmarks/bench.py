"""Speed of agvsumo runs against bare SUMO, measured in the same process run.

``python tools/benchmarks/bench.py [--duration S] [--controllers cnet field] [--repeat N] [--quick]
[--large]``

For each case it prints simulated seconds per wall second of a full agvsumo run (fleet,
controller, transports, measures: the wall time of :func:`agvsumo.sim.loop.run`, start-up
included) and of bare SUMO stepping the same number of vehicles on the same network for
the same number of steps (each vehicle on a long random walk through the network, through
libsumo, no Python per vehicle), and their ratio. Cases:

* the warehouse with 14 AGVs (goal: at least 1,000 simulated s per wall s);
* a generated grid of 2,060 stations with 200 AGVs (goals: within 2x of bare SUMO; the
  field controller no more than 2x slower than CNET);
* with ``--large``, a grid of 10,550 stations with 1,000 AGVs (issue 14's goals: CNET at
  least 40 and the field method at least 20 simulated s per wall s).

Every measurement runs in a process of its own, so each prints its peak resident memory
(``peak MB``: the process's maximum resident set, start-up and distance tables included);
the median row gives the largest. ``ratio`` is a whole run's wall time over bare SUMO's
stepping; ``steps`` compares the stepping alone (bare SUMO's start is not timed), and
``start s`` is the run's start-up (scenario read, checks, distances, SUMO load, up to the
first step), ``route MB`` the memory of the distance columns the run searched.

Timings on a shared machine are noisy: each case is measured ``--repeat`` times, bare SUMO
and every controller interleaved (in turn forwards and backwards), and the median of each
figure and of each ratio is printed after the single measurements. With more than one
controller, ``vs first`` is a run's wall time over the first controller's in the same
repetition.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import resource
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import libsumo
import numpy as np

from agvsumo.layout import edge_id, read_layout, write_layout
from agvsumo.layout.generate import grid_layout
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.convert import convert_layout
from agvsumo.sumo.scenario import AGV_VTYPE, load_scenario

ROOT = Path(__file__).resolve().parents[2]


def bare_sumo(cfg: Path, agvs: int, duration: float, seed: int = 0) -> float:
    """Wall seconds for plain SUMO to step ``agvs`` wandering vehicles for ``duration``."""
    scen = load_scenario(cfg)
    layout = scen.layout
    rng = np.random.default_rng(seed)
    succ = {s: sorted(layout.graph.successors(s)) for s in layout.stations}
    libsumo.start(["sumo", "-n", str(scen.net), "--no-step-log", "--no-warnings",
                   "--time-to-teleport", "-1", "--step-length", "1",
                   "--end", str(duration + 10)])  # fmt: skip
    try:
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", "agv")
        for key in ("length", "minGap", "accel", "decel", "maxSpeed"):
            getattr(libsumo.vehicletype, f"set{key[0].upper()}{key[1:]}")(
                "agv", float(AGV_VTYPE[key])
            )
        for i, start in enumerate(scen.starts(agvs)):
            walk, here = [], start
            for _ in range(int(duration * 1.2 / 6) + 2):  # more edges than it can drive
                nxt = succ[here][int(rng.integers(len(succ[here])))]
                walk.append(edge_id(here, nxt))
                here = nxt
            libsumo.route.add(f"r{i}", walk)
            libsumo.vehicle.add(f"v{i}", f"r{i}", typeID="agv", depart="0", departPos="0")
        t0 = time.perf_counter()
        for _ in range(int(duration)):
            libsumo.simulationStep()
        return time.perf_counter() - t0
    finally:
        libsumo.close()


def agvsumo_run(
    cfg: Path, agvs: int, duration: float, controller: str, rate: str | None
) -> tuple[float, str, dict[str, float]]:
    """Wall seconds of a whole run, its status, and where the time went (``cost``)."""
    settings = (("creation_rate", rate),) if rate else ()
    t0 = time.perf_counter()
    result = run(
        RunConfig(cfg, controller=controller, agvs=agvs, duration=duration, settings=settings)
    )
    status = f"{result.status}, busy {result.measures['busy_pct']:.0f}%"
    return time.perf_counter() - t0, status, result.cost


def _measure(what: str, cfg: Path, agvs: int, duration: float, rate: str | None):
    """One measurement in this (fresh) process: wall s, status, cost, peak resident MB."""
    if what == "bare":
        wall = bare_sumo(cfg, agvs, duration)
        status, cost = "", {"steps_s": wall, "startup_s": 0.0, "routing_mb": 0.0}
    else:
        wall, status, cost = agvsumo_run(cfg, agvs, duration, what, rate)
    return wall, status, cost, _peak_mb()


def _peak_mb() -> float:
    """This process's peak resident memory (MB): VmHWM, which starts afresh with the
    process's program (ru_maxrss would keep the forking parent's peak across the exec)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # not Linux


def measure(what: str, cfg: Path, agvs: int, duration: float, rate: str | None):
    """:func:`_measure` in a process of its own (libsumo holds one simulation per process,
    and the peak memory is then this run's)."""
    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as pool:
        return pool.submit(_measure, what, cfg, agvs, duration, rate).result()


def grid_scenario(tmp: Path, rows: int = 40, cols: int = 46, agvs: int = 200) -> Path:
    layout = grid_layout(rows, cols)
    tmp.mkdir(parents=True, exist_ok=True)
    src = tmp / f"{layout.name}.xml"
    write_layout(layout, src)
    _, cfg = convert_layout(read_layout(src), tmp, agvs=agvs)
    return cfg


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=3600.0, help="simulated seconds")
    parser.add_argument("--controllers", nargs="+", default=["cnet"])
    parser.add_argument("--repeat", type=int, default=3, help="measurements of each case")
    parser.add_argument("--quick", action="store_true", help="short runs (for CI)")
    parser.add_argument("--large", action="store_true", help="also 1,000 AGVs, 10,550 stations")
    args = parser.parse_args(argv)
    duration = 300.0 if args.quick else args.duration
    repeat = 1 if args.quick else max(1, args.repeat)
    with tempfile.TemporaryDirectory() as tmp:
        cases = [
            ("warehouse", ROOT / "scenarios" / "warehouse.sumocfg", 14, None),
            ("grid", grid_scenario(Path(tmp)), 200, "0.002"),  # 200 AGVs mostly busy
        ]
        if args.large:
            big = Path(tmp) / "large"
            cases.append(("large", grid_scenario(big, 100, 94, 1000), 1000, "0.002"))
        print(f"{'case':10s} {'controller':10s} {'AGVs':>4s} {'run':>6s} {'agvsumo sim-s/s':>16s} "
              f"{'bare SUMO sim-s/s':>18s} {'ratio':>6s} {'steps':>6s} {'vs first':>8s} "
              f"{'start s':>7s} {'route MB':>8s} {'peak MB':>8s}  status")  # fmt: skip
        for name, cfg, agvs, rate in cases:
            _case(name, cfg, agvs, rate, duration, repeat, args.controllers)
    return 0


def _case(name, cfg, agvs, rate, duration, repeat, controllers) -> None:
    """Every controller and bare SUMO on one case, ``repeat`` times, interleaved."""
    kinds = ["bare", *controllers]
    got: dict[str, dict[str, list[float]]] = {c: {} for c in kinds}
    status: dict[str, str] = {}
    for r in range(repeat):
        for what in kinds if r % 2 == 0 else kinds[::-1]:
            wall, status[what], cost, peak = measure(what, cfg, agvs, duration, rate)
            for key, value in {**cost, "wall": wall, "peak": peak}.items():
                got[what].setdefault(key, []).append(value)
        for controller in controllers:
            _line(name, controller, agvs, str(r + 1), duration, got, controllers, r,
                  status[controller])  # fmt: skip
    if repeat > 1:
        for controller in controllers:
            _line(name, controller, agvs, "median", duration, got, controllers)


def _line(name, controller, agvs, label, duration, got, controllers, r=None, status=""):
    """One row: repetition ``r`` (0-based), or the medians over all repetitions (and the
    largest peak memory, bare SUMO's in brackets). ``ratio`` is the whole run's wall time
    over bare SUMO's stepping, ``steps`` the run's stepping alone over bare SUMO's (start-up
    is printed apart, in seconds: bare SUMO's is not timed)."""

    def pick(values):
        return values[r] if r is not None else float(np.median(values))

    def ratio(a, b):
        return pick([x / y for x, y in zip(a, b, strict=True)])

    mine, bare = got[controller], got["bare"]
    first = ratio(mine["wall"], got[controllers[0]]["wall"]) if len(controllers) > 1 else math.nan
    speeds = f"{duration / pick(mine['wall']):16.0f} {duration / pick(bare['wall']):18.0f}"
    peak = mine["peak"][r] if r is not None else max(mine["peak"])
    bare_peak = bare["peak"][r] if r is not None else max(bare["peak"])
    print(f"{name:10s} {controller:10s} {agvs:4d} {label:>6s} {speeds} "
          f"{ratio(mine['wall'], bare['wall']):6.2f} {ratio(mine['steps_s'], bare['wall']):6.2f} "
          f"{first:8.2f} {pick(mine['startup_s']):7.2f} {pick(mine['routing_mb']):8.0f} "
          f"{peak:8.0f}  {status} (bare SUMO {bare_peak:.0f} MB)")  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
