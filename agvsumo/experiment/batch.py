"""Headless batch evaluations: the runs of a spec (:mod:`agvsumo.experiment.spec`, which has
the format), in parallel, into one results file.

Every run is one process (a fresh libsumo each time); finished runs are appended to the
results CSV one row at a time (each row ends with a completion mark, so a row cut off by a
kill is recognised and run again). Running the same spec again skips the runs already in
the file; a run that fails becomes a row with its error and the batch goes on.
"""

from __future__ import annotations

import os
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import numpy as np
from tqdm import tqdm

from agvsumo.errors import AgvsumoError
from agvsumo.experiment.results import (
    ID_COLUMNS,
    MEASURE_COLUMNS,
    TAIL_COLUMNS,
    Appender,
    detail_columns,
    finished_keys,
    read_results,
)
from agvsumo.experiment.spec import TAXI_PEERS, Run, Spec, read_spec
from agvsumo.files import make_dir
from agvsumo.layout import Layout
from agvsumo.sim.loop import RunConfig, resolve_run_params, run
from agvsumo.sumo.scenario import load_scenario
from agvsumo.sumo.taxi import TaxiConfig, run_taxi
from agvsumo.world.transports import generate_demand, write_demand_rows

__all__ = ["Run", "Spec", "columns", "dask_client", "one_run", "read_spec", "run_batch"]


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
        make_dir(path.parent)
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
                               params["stall_timeout"], params["warmup"]))  # fmt: skip


def _row_of(r: Run) -> dict:
    """The identity and parameter columns of a run's row."""
    return {"key": r.key, "scenario": r.scenario, "controller": r.controller,
            "profile": r.profile, "seed": r.seed, "duration": r.duration, "agvs": r.agvs,
            **dict(r.settings)}  # fmt: skip


def _failed_row(r: Run, error: str) -> dict:
    return _row_of(r) | {"status": "failed", "error": error, "complete": 1}


def columns(spec: Spec) -> list[str]:
    return ID_COLUMNS + spec.parameters + MEASURE_COLUMNS + TAIL_COLUMNS


def to_do(spec: Spec, results: Path, retry_failed: bool = False) -> list[Run]:
    """The runs of ``spec`` not yet in ``results``; with ``retry_failed`` also those whose
    row says ``failed`` (the new row takes its place: a file keeps a key's last row)."""
    done = finished_keys(results)
    if retry_failed and done:
        frame = read_results(results)
        done -= set(frame.key[frame.status == "failed"])
    return [r for r in spec.runs if r.key not in done]


def run_batch(spec: Spec, out: Path | None = None, workers: int | None = None,
              progress: bool = True, cluster: str | None = None,
              retry_failed: bool = False) -> Path:  # fmt: skip
    """Run every run of ``spec`` not yet in the results file (:func:`to_do`); returns
    the file.

    Locally, ``workers`` processes at a time (default: the number of cores); with
    ``cluster`` (a Dask scheduler address such as ``tcp://host:8786``) on that cluster's
    workers, which need agvsumo installed and the scenario files at the same paths.
    """
    results = out or spec.results
    cols = columns(spec)
    todo = to_do(spec, results, retry_failed)
    appender = Appender(results, cols)
    workers = workers or os.cpu_count() or 1
    bar = tqdm(total=len(spec.runs), initial=len(spec.runs) - len(todo), unit="run",
               disable=not progress, desc=spec.path.stem)  # fmt: skip
    failed = 0

    def done(r: Run, row: dict) -> None:
        nonlocal failed
        appender.write(row)
        failed += row["status"] == "failed"
        bar.update(1)
        bar.set_postfix(failed=failed)

    try:
        if cluster is not None:
            _run_dask(todo, cluster, appender, bar)
        else:
            run_in_pool(todo, workers, done)
    finally:
        bar.close()
        appender.close()
    return results


def run_in_pool(runs: list[Run], workers: int, done) -> None:
    """Run each of ``runs`` (:func:`one_run`) in a pool of ``workers`` processes, a fresh one
    per run, calling ``done(run, row)`` once for each as it ends. A worker that dies
    (killed, or SUMO crashed) breaks the pool, and which run it had cannot be told: the runs
    that were running then run again each alone, and one that breaks its pool alone
    becomes a failed row; the rest go on in a new pool. The one pool of batch, size and
    tune."""
    pending = list(runs)
    while pending:
        pending, suspects = _pool_once(pending, workers, done)
        for r in suspects:
            if _pool_once([r], 1, done)[1]:
                done(r, _failed_row(r, "the worker process died"))


def _pool_once(todo: list[Run], workers: int, done) -> tuple[list[Run], list[Run]]:
    """Run ``todo`` in one pool: ``(left, suspects)``, the runs not started and those
    running when the pool broke (both empty if it did not)."""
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
                    rest = [x for f, x in running.items() if not _ended(f, x, done)]
                    return queue, [r, *rest]
                done(r, row)
    return [], []


def _ended(fut, r: Run, done) -> bool:
    """A run of a broken pool that had finished all the same: its row is taken."""
    if fut.done() and fut.exception() is None:
        done(r, fut.result())
        return True
    return False


def dask_client(address: str):
    """A client of the Dask scheduler at ``address``; one-line errors without Dask or it."""
    try:
        from distributed import Client
    except ImportError:
        raise AgvsumoError("--cluster needs Dask: pip install 'agvsumo[cluster]'") from None
    _reachable(address)
    try:
        return Client(address, timeout=10)
    except (OSError, TimeoutError) as exc:
        raise AgvsumoError(f"no Dask scheduler at {address}: {exc}") from None


def _reachable(address: str) -> None:
    """A tcp:// address that refuses connections is said at once (Client retries for its
    whole timeout, 10 s, before it gives up)."""
    import socket
    from urllib.parse import urlsplit

    parts = urlsplit(address if "://" in address else f"tcp://{address}")
    try:
        host, port = parts.hostname, parts.port
    except ValueError:
        return  # (Client says what is wrong with it)
    if parts.scheme != "tcp" or not host or not port:
        return
    try:
        socket.create_connection((host, port), timeout=5).close()
    except OSError as exc:
        raise AgvsumoError(f"no Dask scheduler at {address}: {exc.strerror or exc}") from None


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
