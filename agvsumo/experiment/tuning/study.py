"""``tune``: a controller's parameters searched with Optuna (issue 17; report 6.3 calls the
tuning "a serious burden" and chapter 7 names automatic tuning as future work).

Every trial runs the same tuning seeds (0 .. seeds-1) on replayed demand, so trials differ
by their parameters only; its runs go to a pool of worker processes (or a Dask cluster),
one run per seed, through :func:`agvsumo.experiment.batch.one_run`. The objectives, all minimised:

* ``wait``: the mean over the seeds of the mean wait of *all* transports created, those
  still open counting the wait so far (``wait_all_s``), so that parameters cannot win by
  leaving remote transports unpicked;
* ``worst_pick``: the pick location with the longest mean wait, its waits averaged over the
  seeds (the starvation the peer study found at remote picks);
* ``messages``: messages transmitted per 100 s.

``--objective wait`` is single-objective (TPE); ``wait+fairness`` and
``wait+fairness+messages`` give a Pareto front. The first trial is the controller's own
defaults, so the result is never worse than them on the tuning seeds. A trial with a run
that did not end ``ok`` (a deadlock, a failure) is a failed trial: its parameters are not
chosen. The study lives in an SQLite file; a killed tuning resumes where it stopped, and
asking for more trials continues it.
"""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError
from agvsumo.experiment.batch import Run, dask_client, one_run, run_in_pool
from agvsumo.experiment.tuning.space import defaults, search_space, suggest
from agvsumo.files import make_dir
from agvsumo.profiles import DEFAULT_PROFILE
from agvsumo.settings import resolve_params
from agvsumo.sumo.netedit import runnable
from agvsumo.sumo.scenario import load_scenario

OBJECTIVES = {
    "wait": ("wait",),
    "wait+fairness": ("wait", "worst_pick"),
    "wait+fairness+messages": ("wait", "worst_pick", "messages"),
}
CHECK_SEED0 = 1000  # held-back seeds start here: far from the tuning seeds 0, 1, ...


@dataclass(frozen=True)
class TuneConfig:
    scenario: Path
    controller: str = "field"
    trials: int = 50
    seeds: int = 3
    objective: str = "wait"
    duration: float = 3600.0
    workers: int | None = None
    cluster: str | None = None
    study: Path | None = None  # default: beside --out, named after it (study_path)
    out: Path | None = None  # default: NAME.CONTROLLER.tuned.toml in the working folder
    check_seeds: int = 5
    agvs: int | None = None
    settings: tuple[tuple[str, str], ...] = ()  # fixed --set values, below the tuned ones
    profile: str = DEFAULT_PROFILE
    seed: int = 0  # the sampler's
    progress: bool = True
    say: object = field(default=print, compare=False)

    @property
    def name(self) -> str:
        return f"{self.scenario.name.removesuffix('.sumocfg')}.{self.controller}"

    @property
    def out_path(self) -> Path:
        return self.out or Path(f"{self.name}.tuned.toml")

    @property
    def study_path(self) -> Path:
        """``--study``, else named after ``--out`` beside it (``X.toml``: ``X.tune.db``):
        two tunings of one scenario and controller written to two files keep two studies
        (named after the scenario and controller alone, the second was refused)."""
        stem = self.out_path.name.removesuffix(".toml").removesuffix(".tuned")
        return self.study or self.out_path.with_name(f"{stem}.tune.db")


@dataclass
class Tuning:
    """What the trials found: the study, the searched space and the runnable scenario."""

    config: TuneConfig
    study: object
    space: dict
    scenario: Path
    defaults: dict[str, float]


def check(cfg: TuneConfig) -> None:
    """One-line errors for bad options, before anything runs."""
    if cfg.controller not in registry():
        known = ", ".join(registry())
        raise AgvsumoError(f"unknown controller {cfg.controller!r} (known: {known})")
    if cfg.objective not in OBJECTIVES:
        raise AgvsumoError(f"--objective {cfg.objective}: one of {', '.join(OBJECTIVES)}")
    for flag, value in (("--trials", cfg.trials), ("--seeds", cfg.seeds)):
        if value < 1:
            raise AgvsumoError(f"{flag} {value}: must be at least 1")
    if cfg.check_seeds < 2:
        raise AgvsumoError(f"--check-seeds {cfg.check_seeds}: at least 2 (a 95% interval)")
    if not cfg.scenario.is_file():
        raise AgvsumoError(f"{cfg.scenario}: no such scenario")


def prepare(cfg: TuneConfig) -> tuple[Path, dict, dict]:
    """The runnable scenario, the search space and the controller's defaults in it."""
    check(cfg)
    scenario = runnable(cfg.scenario, say=cfg.say)
    params = registry()[cfg.controller].PARAMS
    # the controller's settings too: a name neither knows is refused here, before any
    # trial (each trial failed with it, and the tuning said only that none ran ok)
    run_p, _ = resolve_params(cfg.controller, load_scenario(scenario).run_settings(),
                              cfg.settings, cfg.profile)  # fmt: skip
    space = search_space(cfg.controller, params, run_p)
    return scenario, space, defaults(params, space)


def tune(cfg: TuneConfig) -> Tuning:
    """Run the trials still missing from the study; the study, resumed or new."""
    import optuna

    scenario, space, start = prepare(cfg)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    _open_study(cfg, space)
    study = _with_sampler(cfg, 0)
    finished = sum(t.state.is_finished() for t in study.trials)
    waiting = any(t.state == optuna.trial.TrialState.WAITING for t in study.trials)
    if not finished and not waiting:  # (a kill during trial 0 leaves it running: again)
        study.enqueue_trial(start)
    todo = cfg.trials - finished
    if todo > 0:
        cfg.say(f"{cfg.study_path}: {finished} trials done, {todo} to run")
    for n in tqdm(range(finished, cfg.trials), unit="trial", disable=not cfg.progress):
        # a sampler seeded by the trials finished: trial n is the same whether the tuning
        # ran straight through or was killed and resumed before it
        study = _with_sampler(cfg, n)
        trial = study.ask()
        try:
            study.tell(trial, _objective(trial, cfg, scenario, space))
        except TrialFailed:
            study.tell(trial, state=optuna.trial.TrialState.FAIL)
    return Tuning(cfg, study, space, scenario, start)


class TrialFailed(AgvsumoError):
    """A run of the trial did not end ``ok``: its parameters are not to be chosen."""


def _storage(cfg: TuneConfig) -> str:
    return f"sqlite:///{cfg.study_path.resolve()}"


def _differing(old: str | None, new: str) -> str:
    """The options in which a study's key and this tuning's differ, as ``name: was -> now``."""
    was, now = json.loads(old or "{}"), json.loads(new)
    names = [k for k in now if was.get(k) != now[k]]
    return ", ".join(f"{k}: {was.get(k)} -> {now[k]}" for k in names if k != "space") or (
        "the search space" if names else "unknown"
    )


def _open_study(cfg: TuneConfig, space: dict) -> None:
    """Create the study, or check that the one in the file has these options."""
    import optuna

    names = OBJECTIVES[cfg.objective]
    key = json.dumps({"scenario": str(cfg.scenario), "controller": cfg.controller,
                      "objective": cfg.objective, "duration": cfg.duration,
                      "seeds": cfg.seeds, "agvs": cfg.agvs, "settings": list(cfg.settings),
                      "profile": cfg.profile, "space": space}, sort_keys=True)  # fmt: skip
    make_dir(cfg.study_path.parent)
    storage = _storage(cfg)
    for old in optuna.get_all_study_summaries(storage):
        if old.study_name == cfg.name and old.user_attrs.get("key") != key:
            raise AgvsumoError(f"{cfg.study_path}: holds a study of {cfg.name} with other "
                               f"options ({_differing(old.user_attrs.get('key'), key)}); give "
                               "another --study")  # fmt: skip
    study = optuna.create_study(storage=storage, study_name=cfg.name,
                                directions=["minimize"] * len(names),
                                load_if_exists=True)  # fmt: skip
    study.set_user_attr("key", key)
    with warnings.catch_warnings():  # experimental since Optuna 3.2, stable in use since
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        study.set_metric_names(list(names))


def _with_sampler(cfg: TuneConfig, number: int):
    """The study, its sampler seeded for the trial after ``number`` finished ones."""
    import optuna

    sampler = optuna.samplers.TPESampler(seed=cfg.seed * 1_000_003 + number)
    return optuna.load_study(study_name=cfg.name, storage=_storage(cfg), sampler=sampler)


def _objective(trial, cfg: TuneConfig, scenario: Path, space: dict):
    values = suggest(trial, space)
    rows = evaluate(cfg, scenario, values, range(cfg.seeds))
    got = aggregate(rows)
    for k in ("wait", "worst_pick", "worst_pick_at", "messages", "done"):
        trial.set_user_attr(k, got[k])
    trial.set_user_attr("waits", [r.get("wait_all_s") for r in rows])
    if got["failed"]:
        raise TrialFailed(f"trial {trial.number}: {got['failed']}")
    return tuple(got[k] for k in OBJECTIVES[cfg.objective])


def settings_of(cfg: TuneConfig, values: dict[str, float]) -> tuple[tuple[str, str], ...]:
    """The fixed settings with ``values`` over them, as a run carries them."""
    merged = dict(cfg.settings) | {k: repr(float(v)) for k, v in values.items()}
    return tuple(sorted(merged.items()))


def evaluate(cfg: TuneConfig, scenario: Path, values: dict, seeds) -> list[dict]:
    """One row per seed (:func:`agvsumo.experiment.batch.one_run`), run in parallel."""
    # the demand depends on (scenario, rate, duration, seed) only: shared by every controller
    demand = cfg.study_path.with_name(cfg.scenario.name.removesuffix(".sumocfg") + ".demand")
    runs = [Run(str(scenario.resolve()), cfg.controller, seed, cfg.duration, cfg.agvs,
                settings_of(cfg, values), "", True, str(demand), cfg.profile)
            for seed in seeds]  # fmt: skip
    if cfg.cluster is not None:
        return _on_cluster(runs, cfg.cluster)
    workers = min(len(runs), cfg.workers or os.cpu_count() or 1)
    if workers == 1:
        return [one_run(r) for r in runs]
    rows: dict[int, dict] = {}
    run_in_pool(runs, workers, lambda r, row: rows.__setitem__(id(r), row))
    return [rows[id(r)] for r in runs]


def _on_cluster(runs: list[Run], address: str) -> list[dict]:
    client = dask_client(address)
    try:
        return client.gather(client.map(one_run, runs, pure=False))
    finally:
        client.close()


def aggregate(rows: list[dict]) -> dict:
    """The objectives of one parameter set over its seeds' rows (module doc)."""
    bad = [f"seed {r['seed']}: {r['status']} {r.get('error') or ''}".strip()
           for r in rows if r["status"] != "ok"]  # fmt: skip
    ok = [r for r in rows if r["status"] == "ok"]
    by_pick: dict[str, list[float]] = {}
    for r in ok:
        for pick, wait in json.loads(r.get("wait_by_pick") or "{}").items():
            by_pick.setdefault(pick, []).append(wait)
    means = {p: float(np.mean(w)) for p, w in by_pick.items()}
    worst = max(means, key=lambda p: (means[p], p)) if means else ""
    mean = lambda k: float(np.mean([r[k] for r in ok])) if ok else float("nan")  # noqa: E731
    return {"wait": mean("wait_all_s"), "worst_pick": means.get(worst, float("nan")),
            "worst_pick_at": worst, "messages": mean("transmissions_per_100s"),
            "done": mean("transports_done"), "failed": "; ".join(bad)}  # fmt: skip
