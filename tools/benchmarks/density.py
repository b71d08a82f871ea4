"""The density benchmark: does traffic keep moving as the fleet grows?

``python tools/benchmarks/density.py [--out DIR] [--workers N] [--families warehouse plant mesh
random
regression] [--meshes 20] [--randoms 10] [--first K] [--fills 0.05 0.1 0.25 0.5 0.75]
[--controllers cnet field greedy central dyncnet] [--duration 3600] [--rate 0.01]
[--seed 1 ...] [--set NAME=VALUE ...] [--tag TAG] [--summary-only] [--list]``

Layouts (families): the shipped ``warehouse`` and ``plant`` scenarios, ``mesh`` layouts
(:func:`agvsumo.layout.generate.mesh_layout`, seeds ``K .. K+meshes-1``), ``random`` layouts
(:func:`agvsumo.layout.generate.random_layout`, seeds ``K .. K+randoms-1``) and the traffic
regression set (``tests/data/traffic/*.xml``). Each is written and converted once under
``DIR/layouts`` and ``DIR/scenarios`` (delete them to rebuild); the two shipped scenarios
are run as they are. For each fill ``f`` the fleet is ``max(1, round(f * capacity))``
(:attr:`agvsumo.layout.topology.Topology.capacity`), each size once per layout with every fill that
gives it; the warehouse (capacity 225) also runs 28 and 112 AGVs, the issue's sizes.
Every layout x fleet size x controller x seed is one run of ``--duration`` simulated
seconds at ``creation_rate`` ``--rate`` (saturating demand) and the ``--set`` settings, on
a process pool. Each finished run is one row of ``DIR/density-TAG.csv`` at once; a row
whose family, layout, agvs, controller, seed and settings are already there is not run
again, so an interrupted benchmark resumes (the key has no code version: after changing the
code, use another ``--tag`` or delete the CSV). A run that did not end ok, broke an invariant,
counted a yield loop or went more than 300 s without progress is printed as it ends; a run
that raised is a row with status error (an :class:`~agvsumo.errors.AgvsumoError`) or crash
(anything else) and its message.

The summary (also ``--summary-only``, from the CSV; :func:`summarize` is a pure function of
the frame) gives per family x controller x fill the family's total throughput per hour,
that as a share of the best total over the fills, and the layout with the lowest share of
its own best; then the issue's acceptance criteria, each PASS or FAIL with its numbers:

(a) at 25, 50 and 75 % of the capacity no run ends other than ok (stall, live-lock,
    error), none counts a yield loop (``livelocks``), none has a stretch without progress
    over 300 s (``longest_no_progress_s``);
(b) per family x controller, the total throughput at 50 % of the capacity is at least 80 %
    of the best total over the fills, at 75 % at least 50 % (layouts whose own share
    falls short are listed, for information);
(c) the warehouse, per controller: the best throughput over its fleet sizes, the size
    where it occurs, and 112 AGVs delivering at least 80 % of it;
(d) no invariant violations (collisions, shared stations, head-on steps, teleports).

Throughput in the summary is transports done per hour of the requested duration (a run
cut short by a stall delivers nothing after it; see :mod:`density_summary`), the mean over
the seeds; the best is over every fleet size run (for the warehouse, 28 and 112 too). The
exit status is 1 if a criterion fails, 2 for a bad ``--controllers`` or ``--set``.

``--list`` builds the layouts and prints the number of runs, their AGV-hours and an
estimate of the wall time, then stops. The defaults make 1,000 runs of 14,670 AGV-hours
(meshes 500 runs, regression 225, random 220, warehouse 30, plant 25). Measured on a
2-core machine shared with other work (the regression family at the defaults, 225
runs, 222 s on 2 workers; warehouse and mesh runs of 10 min and 1 h): a run costs about
1.3 s to start plus 0.1-0.3 s per AGV-hour (field the dearest, about twice the others), so
the full default benchmark takes about 40 minutes on 2 workers (less when runs end early in
a stall). Reads of the CSV and the summary take a second.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from density_summary import BAD, NO_PROGRESS_S, summarize

from agvsumo.errors import AgvsumoError
from agvsumo.layout import generate, read_layout, write_layout
from agvsumo.layout.topology import Topology
from agvsumo.sim.loop import RunConfig, resolve_params, run
from agvsumo.sumo.convert import convert_layout
from agvsumo.sumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
FAMILIES = ("warehouse", "plant", "mesh", "random", "regression")
CONTROLLERS = ("cnet", "field", "greedy", "central", "dyncnet")
FILLS = (0.05, 0.1, 0.25, 0.5, 0.75)
WAREHOUSE_SIZES = (28, 112)  # the fleet sizes, run whatever the fills give
KEY = ("family", "layout", "agvs", "controller", "seed", "settings")
MEASURES = ("transports_done", "transports_created", "throughput_per_hour", "wait_s",
            "wait_all_s", "deadlocks", "livelocks", "longest_no_progress_s", *BAD,
            "simulated_s")  # fmt: skip
COLUMNS = ("family", "layout", "stations", "capacity", "fills", "agvs", "controller", "seed",
           "settings", "duration", "status", *MEASURES, "wall_s", "error")  # fmt: skip
#: wall seconds of one run on one core: to start, and per AGV and simulated hour (measured,
#: see the module docstring; the upper end, for meshes and the warehouse)
START_S, PER_AGV_HOUR_S = 1.3, 0.22


@dataclass(frozen=True)
class Place:
    """A layout of the benchmark, ready to run."""

    family: str
    name: str
    cfg: Path
    stations: int
    capacity: int


def _generated(family: str, seed: int):
    choose = generate.rng_chooser(np.random.default_rng(seed))
    if family == "mesh":
        return generate.mesh_layout(choose, f"mesh{seed}")
    return generate.random_layout(choose, f"random{seed}")


def _converted(family: str, layout, out: Path) -> Place:
    """Write ``layout`` under ``out`` and convert it, unless that was done before."""
    src = out / "layouts" / family / f"{layout.name}.xml"
    cfg = out / "scenarios" / family / f"{layout.name}.sumocfg"
    if not src.is_file():
        src.parent.mkdir(parents=True, exist_ok=True)
        write_layout(layout, src)
    written = read_layout(src)
    if not cfg.is_file():
        cfg.parent.mkdir(parents=True, exist_ok=True)
        _, cfg = convert_layout(written, cfg.parent)
    topology = Topology(written)
    return Place(family, written.name, cfg, len(written.stations), topology.capacity)


def build_places(args: argparse.Namespace) -> list[Place]:
    """Every layout of the chosen families, built into ``args.out`` once."""
    places = []
    for family in args.families:
        if family in ("warehouse", "plant"):
            cfg = ROOT / "scenarios" / f"{family}.sumocfg"
            layout = load_scenario(cfg).layout
            cap = Topology(layout).capacity
            places.append(Place(family, layout.name, cfg, len(layout.stations), cap))
        elif family == "regression":
            for src in sorted((ROOT / "tests" / "data" / "traffic").glob("*.xml")):
                places.append(_converted(family, read_layout(src), args.out))
        else:
            count = args.meshes if family == "mesh" else args.randoms
            for seed in range(args.first, args.first + count):
                places.append(_converted(family, _generated(family, seed), args.out))
    return places


def fleet_sizes(place: Place, fills: list[float]) -> dict[int, list[float]]:
    """Fleet size -> the fills that give it (none for the warehouse's extra sizes).

    >>> fleet_sizes(Place("warehouse", "w", Path("w"), 226, 225), [0.1, 0.5])
    {22: [0.1], 28: [], 112: [0.5]}
    >>> fleet_sizes(Place("random", "r", Path("r"), 8, 6), [0.05, 0.1, 0.25])
    {1: [0.05, 0.1], 2: [0.25]}
    """
    sizes: dict[int, list[float]] = {}
    for fill in fills:
        sizes.setdefault(max(1, round(fill * place.capacity)), []).append(fill)
    if place.family == "warehouse":
        for n in WAREHOUSE_SIZES:
            sizes.setdefault(min(n, place.capacity), [])
    return dict(sorted(sizes.items()))


def settings_tag(args: argparse.Namespace) -> str:
    """What makes runs comparable beyond their key: duration and settings."""
    return " ".join([f"duration={args.duration:g}", *(f"{k}={v}" for k, v in _settings(args))])


def _settings(args: argparse.Namespace) -> tuple[tuple[str, str], ...]:
    extra = []
    for item in args.set:
        name, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--set {item!r}: expected NAME=VALUE")
        extra.append((name.strip(), value.strip()))
    return (("creation_rate", f"{args.rate:g}"), *extra)


def plan(places: list[Place], args: argparse.Namespace) -> list[dict]:
    """One job per layout x fleet size x controller x seed, biggest fleets first (so the
    longest runs do not come last and leave a worker idle)."""
    tag = settings_tag(args)
    jobs = []
    for place in places:
        for n, fills in fleet_sizes(place, args.fills).items():
            for controller in args.controllers:
                for seed in args.seed:
                    jobs.append({"family": place.family, "layout": place.name,
                                 "stations": place.stations, "capacity": place.capacity,
                                 "fills": " ".join(f"{f:g}" for f in fills), "agvs": n,
                                 "controller": controller, "seed": seed, "settings": tag,
                                 "cfg": str(place.cfg), "duration": args.duration,
                                 "run_settings": _settings(args)})  # fmt: skip
    return sorted(jobs, key=lambda j: -j["agvs"])


def one_run(job: dict) -> dict:
    """Run one job. A run that raised :class:`AgvsumoError` is a row with status error; one
    that raised anything else (a bug) a row with status crash, so one bad run does not end
    the benchmark (a worker process that dies does: rerun to resume)."""
    row = {k: job[k] for k in COLUMNS if k in job}
    config = RunConfig(Path(job["cfg"]), controller=job["controller"], agvs=job["agvs"],
                       duration=job["duration"], seed=job["seed"],
                       settings=job["run_settings"])  # fmt: skip
    start = time.perf_counter()
    try:
        result = run(config)
    except Exception as exc:  # a failed run is a row
        status = "error" if isinstance(exc, AgvsumoError) else "crash"
        what = str(exc) if status == "error" else f"{type(exc).__name__}: {exc}"
        return {**row, "status": status, "error": what.replace("\n", " "),
                "wall_s": round(time.perf_counter() - start, 2)}  # fmt: skip
    m = result.measures
    return {**row, "status": result.status, **{k: m.get(k, 0.0) for k in MEASURES},
            "wall_s": round(time.perf_counter() - start, 2)}  # fmt: skip


def is_bad(row: dict) -> bool:
    """Worth a line as it finishes: not ok, an invariant broken, a yield loop, no
    progress for over 300 s."""
    if row["status"] != "ok" or any(float(row.get(k) or 0) for k in BAD):
        return True
    return (
        float(row.get("livelocks") or 0) > 0
        or float(row.get("longest_no_progress_s") or 0) > NO_PROGRESS_S
    )


def _done_keys(path: Path) -> set[tuple[str, ...]]:
    if not path.is_file():
        return set()
    old = pd.read_csv(path, dtype=str, keep_default_na=False)
    return {tuple(r) for r in old[list(KEY)].itertuples(index=False)}


def run_all(jobs: list[dict], path: Path, workers: int) -> None:
    """Run the jobs not yet in ``path``, appending each row as it finishes."""
    done = _done_keys(path)
    todo = [j for j in jobs if tuple(str(j[k]) for k in KEY) not in done]
    print(f"{len(todo)} runs to do, {len(jobs) - len(todo)} already in {path}", flush=True)
    if not todo:
        return
    fresh = not path.is_file()
    start = time.perf_counter()
    with path.open("a", newline="") as out, ProcessPoolExecutor(workers) as pool:
        writer = csv.DictWriter(out, COLUMNS, restval="")
        if fresh:
            writer.writeheader()
        futures = [pool.submit(one_run, j) for j in todo]
        for k, future in enumerate(as_completed(futures), 1):
            row = future.result()
            writer.writerow(row)
            out.flush()
            if is_bad(row):
                print(f"[{k}/{len(todo)}] " + _describe(row), flush=True)
    print(f"{len(todo)} runs in {time.perf_counter() - start:.0f} s wall", flush=True)


def _describe(row: dict) -> str:
    keys = ("family", "layout", "controller", "agvs", "fills", "status", "livelocks",
            "longest_no_progress_s", "throughput_per_hour", *BAD, "error")  # fmt: skip
    return " ".join(f"{k}={row[k]}" for k in keys if row.get(k) not in (None, "", 0, 0.0))


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("/tmp/agvsumo-density"))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--families", nargs="+", choices=FAMILIES, default=list(FAMILIES))
    parser.add_argument("--meshes", type=int, default=20)
    parser.add_argument("--randoms", type=int, default=10)
    parser.add_argument("--first", type=int, default=0, help="seed of the first generated one")
    parser.add_argument("--fills", nargs="+", type=float, default=list(FILLS))
    parser.add_argument("--controllers", nargs="+", default=list(CONTROLLERS))
    parser.add_argument("--duration", type=float, default=3600.0)
    parser.add_argument("--rate", type=float, default=0.01, help="creation_rate")
    parser.add_argument("--seed", nargs="+", type=int, default=[1])
    parser.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE")
    parser.add_argument("--tag", default="default", help="the CSV is DIR/density-TAG.csv")
    parser.add_argument("--summary-only", action="store_true")
    parser.add_argument("--list", action="store_true", help="print the runs' plan, run none")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    path = args.out / f"density-{args.tag}.csv"
    if not args.summary_only:
        args.out.mkdir(parents=True, exist_ok=True)
        for controller in args.controllers:  # a bad controller or --set: one line, no runs
            try:
                resolve_params(controller, {}, _settings(args))
            except AgvsumoError as exc:
                print(f"error: {exc}")
                return 2
        jobs = plan(build_places(args), args)
        if args.list:
            agv_h = sum(j["agvs"] for j in jobs) * args.duration / 3600
            wall = (START_S * len(jobs) + PER_AGV_HOUR_S * agv_h) / args.workers
            print(f"{len(jobs)} runs, {agv_h:,.0f} AGV-hours, about {wall / 60:.0f} min "
                  f"on {args.workers} workers")  # fmt: skip
            return 0
        run_all(jobs, path, args.workers)
    if not path.is_file():
        print(f"no results in {path}")
        return 1
    frame = _comparable(read_results(path), settings_tag(args))
    if frame is None:
        return 1
    text, passed = summarize(frame)
    print(text)
    return 0 if passed else 1


def read_results(path: Path) -> pd.DataFrame:
    """The CSV as written: the text columns as text (a lone fill stays "0.5")."""
    text = {k: str for k in ("family", "layout", "fills", "controller", "settings", "status")}
    frame = pd.read_csv(path, dtype=text)
    frame["fills"] = frame.fills.fillna("")
    return frame


def _comparable(frame: pd.DataFrame, tag: str) -> pd.DataFrame | None:
    """The rows of one settings tag: the only one in the CSV, or this command's."""
    tags = frame.settings.unique()
    if len(tags) == 1:
        return frame
    if tag in tags:
        print(f"summary of the runs with {tag!r} (the CSV has {len(tags)} settings)")
        return frame[frame.settings == tag]
    print(f"the CSV mixes settings {list(tags)}; give the options of one of them")
    return None


if __name__ == "__main__":
    sys.exit(main())
