"""A batch on a real Dask cluster on loopback, as a user would start it: ``dask scheduler``
and two ``dask worker`` processes; one worker is killed half-way (its whole process
group, nanny and all, as a machine that goes down) and the rows still equal the local
pool's, because the scheduler gives the dead worker's run to the other one."""

import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
from test_batch import table_of, write_spec

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results

pytest.importorskip("distributed")


def start(args, log):
    return subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=log,
                            stderr=subprocess.STDOUT, start_new_session=True)  # fmt: skip


def wait_for(what, seconds=60.0):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        value = what()
        if value:
            return value
        time.sleep(0.2)
    raise TimeoutError(f"waited {seconds:g} s")


def complete_rows(path) -> int:
    return len(read_results(path)) if path.exists() else 0


@pytest.mark.slow
def test_a_killed_worker_leaves_the_rows_of_the_local_pool(tmp_path):
    spec = read_spec(write_spec(tmp_path, 'controllers = ["cnet", "field"]\nseeds = 4\n'
                                          'duration = 300\n'))  # fmt: skip
    local = run_batch(spec, out=tmp_path / "local.csv", progress=False)
    info = tmp_path / "scheduler.json"
    log = (tmp_path / "dask.log").open("w")
    procs = [start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                    "--scheduler-file", str(info)], log)]  # fmt: skip
    try:
        wait_for(info.exists)
        for _ in range(2):
            procs.append(start(["worker", "--scheduler-file", str(info), "--nthreads", "1",
                                "--nworkers", "1", "--no-dashboard"], log))  # fmt: skip
        address = pd.read_json(info, typ="series")["address"]
        out = tmp_path / "dask.csv"
        command = [sys.executable, "-m", "agvsumo", "batch", str(spec.path),
                   "--cluster", address, "--out", str(out), "-q"]  # fmt: skip
        batch = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)  # fmt: skip
        wait_for(lambda: complete_rows(out) >= 2, 120)  # half-way: some runs done
        os.killpg(procs[1].pid, signal.SIGKILL)  # a worker with its nanny
        done_at_kill = complete_rows(out)
        _, err = batch.communicate(timeout=300)
        assert batch.returncode == 0, err
    finally:
        for p in procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            p.wait(timeout=30)
        log.close()
    assert done_at_kill < 8  # it died with runs left to do
    assert "Remove worker" in (tmp_path / "dask.log").read_text()  # the scheduler saw it go
    assert complete_rows(out) == 8
    assert (read_results(out).status == "ok").all()
    pd.testing.assert_frame_equal(table_of(local), table_of(out))
