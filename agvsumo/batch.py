"""Headless batch evaluations: scenarios x controllers x a parameter grid x seeds.

A spec is a TOML file::

    scenarios = ["../scenarios/warehouse.sumocfg"]   # relative to the spec file
    controllers = ["field", "cnet"]
    seeds = 5                  # or a list: [0, 1, 2]
    duration = 7200            # simulated seconds per run
    results = "results.csv"    # relative to the spec file (--out overrides)

    [grid]                     # every combination of these is run
    agvs = [7, 14, 28]         # fleet size
    creation_rate = [0.00035, 0.0007]
    paramPrior = [0, 5, 10]    # a controller without this parameter runs once, not 3x

    [set]                      # fixed settings for every run
    park_after = 10

    replay = true              # optional: every controller faces the same demand (below)
    profile = "report"         # optional: settings of a profile (agvsumo.profiles) under
                               # [grid] and [set]; a column of its own in the results

With ``replay = true`` each run replays a demand CSV generated open-loop
(:func:`agvsumo.transports.generate_demand`) from the scenario, the run's
``creation_rate``, the duration and the seed, written once into ``RESULTS.demand/``: runs
that differ only in the controller (or its parameters) face exactly the same transports.
It is the demand ``python -m agvsumo demand SCENARIO --rate R --duration D --seed S``
writes. The controller ``taxi`` (or ``taxi-greedyClosest``, ``taxi-routeExtension``) runs
SUMO's own taxi dispatcher on that demand (:mod:`agvsumo.taxi`); it needs ``replay``, and
its rows leave the measures that do not apply to it empty.

Every run is one process (a fresh libsumo each time); finished runs are appended to the
results CSV one row at a time (each row ends with a completion mark, so a row cut off by a
kill is recognised and run again). Running the same spec again skips the runs already in
the file; a run that fails becomes a row with its error and the batch goes on.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import sys
import time
import tomllib
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError, ScenarioError
from agvsumo.layout import Layout
from agvsumo.profiles import DEFAULT_PROFILE, PROFILES
from agvsumo.results import (
    ID_COLUMNS,
    MEASURE_COLUMNS,
    TAIL_COLUMNS,
    Appender,
    detail_columns,
    finished_keys,
)
from agvsumo.scenario import load_scenario, setting_text
from agvsumo.sim import RUN_PARAMS, RunConfig, resolve_run_params, run
from agvsumo.sumo_scenario import runnable
from agvsumo.taxi import TaxiConfig, run_taxi
from agvsumo.transports import generate_demand, write_demand_rows

_SPEC_KEYS = {"scenarios", "controllers", "seeds", "duration", "results", "grid", "set", "replay",
              "profile"}  # fmt: skip
#: the taxi peer's names in a spec, and the settings that apply to it
TAXI_PEERS = {"taxi": "greedy", "taxi-greedyClosest": "greedyClosest",
              "taxi-routeExtension": "routeExtension"}  # fmt: skip
TAXI_SETTINGS = {"agvs", "creation_rate", "dwell", "stall_timeout"}


@dataclass(frozen=True)
class Run:
    """One run of a batch: everything needed to repeat it."""

    scenario: str  # as the spec names it (relative to the spec file)
    controller: str
    seed: int
    duration: float
    agvs: int | None
    settings: tuple[tuple[str, str], ...]  # name=value in name order
    base: str = "."  # the spec's folder: where ``scenario`` is found (not part of the key)
    replay: bool = False  # face the generated demand of (scenario, rate, duration, seed)
    demand_dir: str = ""  # where that demand is written (not part of the key)
    profile: str = DEFAULT_PROFILE
    runs_as: str = ""  # the agvsumo scenario converted from a foreign .sumocfg (not in the key)

    @property
    def path(self) -> Path:
        """The scenario this run starts: the named one, or the one converted from it."""
        return Path(self.runs_as) if self.runs_as else Path(self.base) / self.scenario

    @property
    def key(self) -> str:
        """A stable identity: the same run always has the same key."""
        body = {
            "scenario": self.scenario,
            "controller": self.controller,
            "seed": self.seed,
            "duration": self.duration,
            "agvs": self.agvs,
            "settings": list(self.settings),
        }
        if self.replay:
            body["replay"] = True
        if self.profile != DEFAULT_PROFILE:  # so the keys of runs before profiles stand
            body["profile"] = self.profile
        return json.dumps(body, sort_keys=True, separators=(",", ":"))  # fmt: skip


@dataclass(frozen=True)
class Spec:
    path: Path
    runs: list[Run]
    results: Path
    parameters: list[str]  # the names of every setting a run may carry, for the columns


def read_spec(path: str | Path, profile: str | None = None) -> Spec:
    """Read and check a spec; every error is one line naming the file and the value.
    ``profile`` (``batch --profile``) replaces the spec's own."""
    path = Path(path)
    where = str(path)
    spec = _read_toml(path)
    base = path.parent
    scenarios = _list(spec, "scenarios", str, where)
    for s in scenarios:
        if not (base / s).is_file():
            raise ScenarioError(f"scenario {s!r} does not exist", where)
    # converted here, once, so that parallel workers never race to write the same folder
    runs_as = {s: _runs_as(base / s) for s in scenarios}
    classes = registry()
    controllers = _controllers(spec, classes, where)
    replay = spec.get("replay", False)
    if not isinstance(replay, bool):
        raise ScenarioError(f"replay = {replay!r} must be true or false", where)
    if not replay and any(c in TAXI_PEERS for c in controllers):
        raise ScenarioError("the taxi peer needs replay = true (it replays the demand)", where)
    profile = _profile(spec.get("profile", DEFAULT_PROFILE) if profile is None else profile,
                       where)  # fmt: skip
    seeds, duration = _seeds(spec, where), _duration(spec, where)
    grid, fixed = spec.get("grid", {}), spec.get("set", {})
    if not isinstance(grid, dict) or not isinstance(fixed, dict):
        raise ScenarioError("[grid] and [set] must be tables", where)
    known_by = {
        c: TAXI_SETTINGS if c in TAXI_PEERS else {"agvs", *RUN_PARAMS, *classes[c].PARAMS}
        for c in controllers
    }
    for name, values in list(grid.items()) + [(k, [v]) for k, v in fixed.items()]:
        if not any(name in known for known in known_by.values()):
            every = sorted(set().union(*known_by.values()))
            raise ScenarioError(f"unknown parameter {name!r} (known: {', '.join(every)})", where)
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"grid.{name} must be a non-empty list", where)
        for v in values:
            _check_value(name, v, controllers, known_by, classes, where)
    results = base / spec.get("results", f"{path.stem}.results.csv")
    demand_dir = str(results.parent / f"{results.stem}.demand") if replay else ""
    runs = []
    for scenario, controller in itertools.product(scenarios, controllers):
        names = [n for n in grid if n in known_by[controller]]
        fixed_here = {k: v for k, v in fixed.items() if k in known_by[controller]}
        for combo in itertools.product(*(grid[n] for n in names)):
            values = dict(zip(names, combo, strict=True)) | fixed_here
            agvs = values.pop("agvs", None)
            settings = tuple(sorted((k, setting_text(v)) for k, v in values.items()))
            runs += [Run(scenario, controller, seed, duration, agvs, settings, str(base),
                         replay, demand_dir, profile, runs_as[scenario])
                     for seed in seeds]  # fmt: skip
    params = sorted({n for n in list(grid) + list(fixed) if n != "agvs"})
    return Spec(path, runs, results, params)


def _runs_as(path: Path) -> str:
    """A foreign SUMO configuration's converted scenario (``run`` does the same), else ""."""
    if path.suffix != ".sumocfg":
        return ""
    got = runnable(path, say=lambda line: print(line, file=sys.stderr))
    return "" if got == path else str(got)


def _read_toml(path: Path) -> dict:
    where = str(path)
    if not path.is_file():
        raise ScenarioError("no such spec file", where)
    try:
        spec = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"not valid TOML: {exc}", where) from None
    unknown = sorted(set(spec) - _SPEC_KEYS)
    if unknown:
        raise ScenarioError(f"unknown key {unknown[0]!r} (known: {', '.join(sorted(_SPEC_KEYS))})",
                            where)  # fmt: skip
    return spec


def _controllers(spec: dict, classes: dict, where: str) -> list[str]:
    controllers = _list(spec, "controllers", str, where)
    for c in controllers:
        if c not in classes and c not in TAXI_PEERS:
            known = ", ".join([*classes, *TAXI_PEERS])
            raise ScenarioError(f"unknown controller {c!r} (known: {known})", where)
    return controllers


def _profile(name, where: str) -> str:
    if not isinstance(name, str) or name not in PROFILES:
        known = ", ".join(PROFILES)
        raise ScenarioError(f"unknown profile {name!r} (known: {known})", where)
    return name


def _seeds(spec: dict, where: str) -> list[int]:
    seeds = spec.get("seeds", 1)
    if isinstance(seeds, int) and not isinstance(seeds, bool) and seeds > 0:
        return list(range(seeds))
    return _list(spec, "seeds", int, where)


def _duration(spec: dict, where: str) -> float:
    duration = spec.get("duration", 3600)
    if (
        not isinstance(duration, int | float)
        or isinstance(duration, bool)
        or not (math.isfinite(duration) and duration > 0)
    ):
        raise ScenarioError(f"duration {duration!r} must be a positive number of seconds", where)
    return float(duration)


def _list(spec: dict, key: str, kind: type, where: str) -> list:
    value = spec.get(key)
    if not isinstance(value, list) or not value:
        raise ScenarioError(f"{key} must be a non-empty list", where)
    for v in value:
        if not isinstance(v, kind) or isinstance(v, bool):
            raise ScenarioError(f"{key}: {v!r} is not a {kind.__name__}", where)
    return value


def _check_value(name, value, controllers, known_by, classes, where) -> None:
    if name == "agvs":
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ScenarioError(f"agvs={value!r} must be a positive integer", where)
        return
    for c in controllers:
        if name in known_by[c]:
            param = RUN_PARAMS.get(name) or classes[c].PARAMS[name]  # taxi: run params only
            try:
                param.parse(name, str(value))
            except ValueError as exc:
                raise ScenarioError(f"bad value {exc}", where) from None


# ------------------------------------------------------------------ running


def one_run(r: Run) -> dict:
    """Run one configuration (in a worker process); failures become rows."""
    t0 = time.perf_counter()
    row = _row_of(r)
    try:
        demand = params = None
        if r.replay:  # the taxi peer always replays (read_spec)
            scenario = load_scenario(r.path)
            params = resolve_run_params(scenario.run_settings(), r.settings,
                                        r.profile)  # fmt: skip
            demand = replay_demand(r, scenario.layout, params["creation_rate"])
        if r.controller in TAXI_PEERS:
            result = _taxi_run(r, demand, params)
        else:
            result = run(
                RunConfig(
                    r.path,
                    controller=r.controller,
                    agvs=r.agvs,
                    duration=r.duration,
                    seed=r.seed,
                    settings=r.settings,
                    profile=r.profile,
                    demand=demand,
                )
            )
            row.update(detail_columns(result))
        row.update(result.measures)
        row["agvs"] = int(result.measures["agvs"])
        row.update(status=result.status, error="")
    except AgvsumoError as exc:
        row.update(status="failed", error=str(exc))
    except Exception as exc:  # a bug, or SUMO gave up: the batch goes on
        row.update(status="failed", error=f"{type(exc).__name__}: {exc}")
    row["wall_s"] = time.perf_counter() - t0
    row["complete"] = 1
    return row


def replay_demand(r: Run, layout: Layout, rate: float) -> Path:
    """The demand CSV ``r`` replays: generated once per (scenario, rate, duration, seed)."""
    name = f"{Path(r.scenario).stem}-rate{rate!r}-{r.duration:g}s-seed{r.seed}.csv"
    path = Path(r.demand_dir) / name
    if not path.is_file():
        path.parent.mkdir(parents=True, exist_ok=True)
        rows = generate_demand(layout, rate, r.duration, np.random.default_rng(r.seed))
        write_demand_rows(rows, path)
    return path


def _taxi_run(r: Run, demand: Path, params: dict):
    if params["battery"]:
        raise AgvsumoError(
            "the taxi peer runs without batteries: SUMO's taxi dispatcher has no charging "
            "rules (a taxi never drives to a charger by itself), so its fleet would run flat"
        )
    return run_taxi(TaxiConfig(r.path, demand, r.agvs, r.duration,
                               TAXI_PEERS[r.controller], r.seed, params["dwell"],
                               params["stall_timeout"]))  # fmt: skip


def _row_of(r: Run) -> dict:
    """The identity and parameter columns of a run's row."""
    return {"key": r.key, "scenario": r.scenario, "controller": r.controller,
            "profile": r.profile, "seed": r.seed, "duration": r.duration, "agvs": r.agvs,
            **dict(r.settings)}  # fmt: skip


def _failed_row(r: Run, error: str) -> dict:
    return _row_of(r) | {"status": "failed", "error": error, "complete": 1}


def columns(spec: Spec) -> list[str]:
    return ID_COLUMNS + spec.parameters + MEASURE_COLUMNS + TAIL_COLUMNS


def run_batch(spec: Spec, out: Path | None = None, workers: int | None = None,
              progress: bool = True, cluster: str | None = None) -> Path:  # fmt: skip
    """Run every run of ``spec`` not yet in the results file; returns the file.

    Locally, ``workers`` processes at a time (default: the number of cores); with
    ``cluster`` (a Dask scheduler address such as ``tcp://host:8786``) on that cluster's
    workers, which need agvsumo installed and the scenario files at the same paths.
    """
    results = out or spec.results
    cols = columns(spec)
    done = finished_keys(results)
    todo = [r for r in spec.runs if r.key not in done]
    appender = Appender(results, cols)
    workers = workers or os.cpu_count() or 1
    bar = tqdm(total=len(spec.runs), initial=len(spec.runs) - len(todo), unit="run",
               disable=not progress, desc=spec.path.stem)  # fmt: skip
    failed = 0
    try:
        if cluster is not None:
            _run_dask(todo, cluster, appender, bar)
        else:
            pending = list(todo)
            while pending:
                pending, failed = _run_pool(pending, workers, appender, bar, failed)
    finally:
        bar.close()
        appender.close()
    return results


def _run_pool(todo: list[Run], workers: int, appender: Appender, bar, failed: int):
    """Run ``todo`` in a pool of one-run processes; returns what a broken pool left."""
    queue = list(todo)
    with ProcessPoolExecutor(max_workers=workers, max_tasks_per_child=1) as pool:
        running = {}
        while queue or running:
            while queue and len(running) < workers:
                r = queue.pop(0)
                running[pool.submit(one_run, r)] = r
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                r = running.pop(fut)
                try:
                    row = fut.result()
                except BrokenProcessPool:
                    # a worker died (killed, or SUMO crashed): its run fails, the rest retry
                    row = _failed_row(r, "the worker process died")
                    appender.write(row)
                    bar.update(1)
                    return queue + list(running.values()), failed + 1
                appender.write(row)
                failed += row["status"] == "failed"
                bar.update(1)
                bar.set_postfix(failed=failed)
    return [], failed


def dask_client(address: str):
    """A client of the Dask scheduler at ``address``; one-line errors without Dask or it."""
    try:
        from distributed import Client
    except ImportError:
        raise AgvsumoError("--cluster needs Dask: pip install 'agvsumo[cluster]'") from None
    try:
        return Client(address, timeout=10)
    except (OSError, TimeoutError) as exc:
        raise AgvsumoError(f"no Dask scheduler at {address}: {exc}") from None


def _run_dask(todo: list[Run], address: str, appender: Appender, bar) -> None:
    """Send the runs to a Dask distributed scheduler; rows are appended as they return."""
    from distributed import as_completed

    client = dask_client(address)
    failed = 0
    try:
        futures = [client.submit(one_run, r, key=f"agvsumo-{i}-{hash(r.key) & 0xFFFFFFFF:x}",
                                 pure=False) for i, r in enumerate(todo)]  # fmt: skip
        runs = dict(zip(futures, todo, strict=True))
        for fut in as_completed(futures):
            try:
                row = fut.result()
            except Exception as exc:  # the worker died or the task could not run
                row = _failed_row(runs[fut], f"{type(exc).__name__}: {exc}")
            fut.release()  # its row is written: a worker that dies now need not redo it
            appender.write(row)
            failed += row["status"] == "failed"
            bar.update(1)
            bar.set_postfix(failed=failed)
    finally:
        client.close()
