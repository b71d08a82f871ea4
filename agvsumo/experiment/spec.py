"""Batch specs: scenarios x controllers x a parameter grid x seeds, as runs.

A spec is a TOML file::

    scenarios = ["../scenarios/warehouse.sumocfg"]   # relative to the spec file
    controllers = ["field", "cnet"]
    seeds = 5                  # or a list: [0, 1, 2]
    duration = 7200            # simulated seconds per run
    results = "results.csv"    # relative to the spec file (--out overrides)
    replay = true              # optional: every controller faces the same demand (below)
    profile = "report"         # optional: settings of a profile (agvsumo.profiles) under
                               # [grid] and [set]; a column of its own in the results

    [grid]                     # every combination of these is run
    agvs = [7, 14, 28]         # fleet size
    creation_rate = [0.00035, 0.0007]
    paramPrior = [0, 5, 10]    # a controller without this parameter runs once, not 3x

    [set]                      # fixed settings for every run
    park_after = 10

(TOML puts every key after a ``[table]`` line into that table: the top-level keys come
first. One of them inside ``[grid]`` or ``[set]`` is an error that says so.)

With ``replay = true`` each run replays a demand CSV generated open-loop
(:func:`agvsumo.world.transports.generate_demand`) from the scenario, the run's
``creation_rate``, the duration and the seed, written once into ``RESULTS.demand/``: runs
that differ only in the controller (or its parameters) face exactly the same transports.
It is the demand ``python -m agvsumo demand SCENARIO --rate R --duration D --seed S``
writes. The controller ``taxi`` (or ``taxi-greedyClosest``, ``taxi-routeExtension``) runs
SUMO's own taxi dispatcher on that demand (:mod:`agvsumo.sumo.taxi`); it needs ``replay``, and
its rows leave the measures that do not apply to it empty.

Reading and checking a spec (:func:`read_spec`) gives its runs; :mod:`agvsumo.experiment.batch`
runs them.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

from agvsumo.controllers import registry
from agvsumo.errors import ScenarioError
from agvsumo.profiles import DEFAULT_PROFILE, PROFILES
from agvsumo.settings import RUN_PARAMS
from agvsumo.sumo.netedit import runnable
from agvsumo.sumo.scenario import setting_text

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
    _check_grid(grid, fixed, controllers, known_by, classes, where)
    _check_warmups(grid, fixed, duration, where)
    # (normalised: batch said it wrote specs/../results/x.csv)
    results = Path(os.path.normpath(base / spec.get("results", f"{path.stem}.results.csv")))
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


def _check_grid(grid: dict, fixed: dict, controllers, known_by: dict, classes: dict,
                where: str) -> None:  # fmt: skip
    """Every name of ``[grid]`` and ``[set]`` known to some controller, every value valid
    for it; one line naming the first that is not."""
    for name, values in list(grid.items()) + [(k, [v]) for k, v in fixed.items()]:
        if name in _SPEC_KEYS - {"grid", "set"}:
            table = "grid" if name in grid else "set"
            raise ScenarioError(f"{name!r} is inside [{table}]: TOML puts every key after a "
                                f"[table] line into it; write {name} = ... above [grid] and "
                                "[set]", where)  # fmt: skip
        if not any(name in known for known in known_by.values()):
            every = sorted(set().union(*known_by.values()))
            raise ScenarioError(f"unknown parameter {name!r} (known: {', '.join(every)})", where)
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"grid.{name} must be a non-empty list", where)
        for v in values:
            _check_value(name, v, controllers, known_by, classes, where)


def _check_warmups(grid: dict, fixed: dict, duration: float, where: str) -> None:
    for w in (v for n, vs in [*grid.items(), *((k, [v]) for k, v in fixed.items())]
              if n == "warmup" for v in vs):  # fmt: skip
        if isinstance(w, int | float) and w >= duration:
            raise ScenarioError(f"warmup = {w}: must be shorter than duration = {duration:g}",
                                where)  # fmt: skip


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
    if isinstance(seeds, int) and not isinstance(seeds, bool):
        if seeds < 1:
            raise ScenarioError(f"seeds = {seeds}: a number of seeds (at least 1) or a list "
                                "of seeds", where)  # fmt: skip
        return list(range(seeds))
    out = _list(spec, "seeds", int, where)
    bad = [s for s in out if not 0 <= s < 2**32]
    if bad:
        raise ScenarioError(f"seed {bad[0]}: must be from 0 to {2**32 - 1}", where)
    return out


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
