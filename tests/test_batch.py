"""Batch specs, runs, resume after a kill, failed-run rows, and the summary statistics."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from agvsumo.batch import read_results, read_spec, run_batch
from agvsumo.errors import ScenarioError
from agvsumo.summary import against_baseline, ci95, summarize

ROOT = Path(__file__).resolve().parent.parent
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"


def write_spec(tmp_path, body: str, name="spec.toml") -> Path:
    path = tmp_path / name
    path.write_text(f'scenarios = ["{WAREHOUSE}"]\n' + body)
    return path


def test_grid_expansion_skips_parameters_a_controller_lacks(tmp_path):
    spec = read_spec(
        write_spec(
            tmp_path,
            """
controllers = ["field", "cnet"]
seeds = [0, 1]
duration = 60
[grid]
agvs = [7, 14]
paramPrior = [0.0, 5.0, 10.0]
[set]
dwell = 5
""",
        )
    )
    field = [r for r in spec.runs if r.controller == "field"]
    cnet = [r for r in spec.runs if r.controller == "cnet"]
    assert len(field) == 2 * 3 * 2 and len(cnet) == 2 * 2
    assert all(dict(r.settings)["dwell"] == "5" for r in spec.runs)
    assert all("paramPrior" not in dict(r.settings) for r in cnet)
    assert len({r.key for r in spec.runs}) == len(spec.runs)
    assert spec.results == tmp_path / "spec.results.csv"


@pytest.mark.parametrize(
    "body, needle",
    [
        (
            'controllers = ["cnet"]\n[grid]\nparamPriority = [1]\n',
            "unknown parameter 'paramPriority'",
        ),
        ('controllers = ["cnet"]\n[grid]\ncreation_rate = ["lots"]\n', "creation_rate='lots'"),
        ('controllers = ["cnet"]\n[grid]\nagvs = [0]\n', "agvs=0"),
        ('controllers = ["cnet"]\n[grid]\ndwell = 3\n', "grid.dwell must be a non-empty list"),
        ('controllers = ["nope"]\n', "unknown controller 'nope'"),
        ('controllers = ["cnet"]\nduration = -1\n', "duration -1"),
        ('controllers = ["cnet"]\nseeds = "many"\n', "seeds must be a non-empty list"),
        ('controllers = ["cnet"]\ncolour = 1\n', "unknown key 'colour'"),
        ('controllers = ["cnet"\n', "not valid TOML"),
    ],
)
def test_spec_errors_are_one_line(tmp_path, body, needle):
    path = write_spec(tmp_path, body)
    with pytest.raises(ScenarioError) as info:
        read_spec(path)
    assert needle in str(info.value) and str(path) in str(info.value)
    proc = subprocess.run(
        [sys.executable, "-m", "agvsumo", "batch", str(path), "-q"], capture_output=True, text=True
    )
    assert proc.returncode == 1 and proc.stderr.count("\n") == 1 and needle in proc.stderr


def test_missing_scenario_is_one_line(tmp_path):
    path = tmp_path / "spec.toml"
    path.write_text('scenarios = ["nowhere.sumocfg"]\ncontrollers = ["cnet"]\n')
    with pytest.raises(ScenarioError, match=r"scenario 'nowhere\.sumocfg' does not exist"):
        read_spec(path)


def test_a_failed_run_is_a_row_and_the_batch_goes_on(tmp_path):
    spec = read_spec(
        write_spec(
            tmp_path,
            """
controllers = ["cnet"]
seeds = [0]
duration = 60
[grid]
agvs = [500, 3]
""",
        )
    )
    out = run_batch(spec, workers=2, progress=False)
    rows = read_results(out).set_index("agvs")
    assert rows.loc[500, "status"] == "failed"
    assert "500 AGVs are more than" in rows.loc[500, "error"]
    assert rows.loc[3, "status"] == "ok" and rows.loc[3, "simulated_s"] == 60


def table_of(path: Path) -> pd.DataFrame:
    frame = read_results(path).drop(columns=["wall_s"])
    return frame.sort_values("key").reset_index(drop=True)


def test_killed_and_resumed_gives_the_same_table(tmp_path):
    """2 controllers x 3 fleet sizes x 3 seeds: killed half-way, resumed, compared."""
    body = """
controllers = ["field", "cnet"]
seeds = 3
duration = 240
[grid]
agvs = [5, 10, 14]
"""
    whole = run_batch(read_spec(write_spec(tmp_path, body, "whole.toml")), progress=False)
    cut = write_spec(tmp_path, body, "cut.toml")
    proc = subprocess.Popen([sys.executable, "-m", "agvsumo", "batch", str(cut), "-q",
                             "--workers", "2"], start_new_session=True)  # fmt: skip
    results = tmp_path / "cut.results.csv"
    deadline = time.time() + 120
    while time.time() < deadline:
        if results.exists() and len(results.read_text().splitlines()) > 1 + 6:
            break
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)  # the batch and its workers, mid-run
    proc.wait()
    partial = len(read_results(results))
    assert 6 <= partial < 18
    again = subprocess.run([sys.executable, "-m", "agvsumo", "batch", str(cut), "-q"],
                           capture_output=True, text=True)  # fmt: skip
    assert again.returncode == 0, again.stderr
    assert "18 of 18 runs" in again.stdout
    pd.testing.assert_frame_equal(table_of(whole), table_of(results))


def test_summary_statistics_on_a_known_table():
    frame = pd.DataFrame(
        {
            "key": list("abcdef"),
            "scenario": "s",
            "controller": ["x"] * 3 + ["y"] * 3,
            "seed": [0, 1, 2] * 2,
            "duration": 100.0,
            "agvs": 4,
            "wait_s": [10.0, 12.0, 14.0, 20.0, 20.0, 26.0],
            "status": ["ok"] * 5 + ["failed"],
            "error": "",
            "wall_s": 1.0,
            "complete": 1,
        }
    )
    table = summarize(frame, ["wait_s"]).set_index("controller")
    assert table.loc["x", "wait_s"] == 12.0 and table.loc["x", "runs"] == 3
    # t(0.975, 2) = 4.3027; sd 2; n 3
    assert table.loc["x", "wait_s_ci95"] == pytest.approx(4.302653 * 2 / 3**0.5, rel=1e-6)
    # y: the failed run is counted, not averaged
    assert table.loc["y", "wait_s"] == 20.0 and table.loc["y", "failed"] == 1
    assert ci95(pd.Series([5.0])) != ci95(pd.Series([5.0]))  # NaN with one value
    diff = against_baseline(table.reset_index(), {"controller": "x"}, ["wait_s"])
    diff = diff.set_index("controller")
    assert diff.loc["x", "wait_s_vs_base_pct"] == 0.0
    assert diff.loc["y", "wait_s_vs_base_pct"] == pytest.approx(100 * (20 - 12) / 12)


def test_summarize_command(tmp_path):
    spec = read_spec(write_spec(tmp_path, 'controllers = ["cnet", "field"]\nseeds = 2\n'
                                          'duration = 60\n'))  # fmt: skip
    out = run_batch(spec, progress=False)
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "summarize", str(out),
                           "--baseline", "controller=cnet", "--out", str(tmp_path / "s.csv")],
                          capture_output=True, text=True)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "wait_s_vs_base_pct" in proc.stdout
    assert len(pd.read_csv(tmp_path / "s.csv")) == 2
    bad = subprocess.run(
        [sys.executable, "-m", "agvsumo", "summarize", str(out), "--baseline", "colour=red"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 1 and "colour" in bad.stderr and bad.stderr.count("\n") == 1


def test_runs_on_a_local_dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = read_spec(write_spec(tmp_path, 'controllers = ["cnet", "field"]\nseeds = 2\n'
                                          'duration = 60\n'))  # fmt: skip
    local = run_batch(spec, out=tmp_path / "local.csv", progress=False)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        remote = run_batch(spec, out=tmp_path / "dask.csv", progress=False,
                           cluster=cluster.scheduler_address)  # fmt: skip
    assert len(read_results(remote)) == 4
    pd.testing.assert_frame_equal(table_of(local), table_of(remote))


def test_no_scheduler_is_one_line(tmp_path):
    pytest.importorskip("distributed")
    spec = write_spec(tmp_path, 'controllers = ["cnet"]\nseeds = 1\nduration = 30\n')
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "batch", str(spec), "-q",
                           "--cluster", "tcp://127.0.0.1:9"], capture_output=True, text=True,
                          timeout=120)  # fmt: skip
    assert proc.returncode == 1 and "no Dask scheduler at tcp://127.0.0.1:9" in proc.stderr
    assert proc.stderr.strip().count("\n") == 0, proc.stderr


def test_plot_command_draws_the_figures(tmp_path):
    spec = read_spec(
        write_spec(
            tmp_path,
            """
controllers = ["cnet", "field"]
seeds = 2
duration = 300
[grid]
agvs = [5, 10]
creation_rate = [0.0005, 0.001]
""",
        )
    )
    out = run_batch(spec, progress=False)
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "plot", str(out), "-o",
                           str(tmp_path / "png")], capture_output=True, text=True)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    names = {p.name for p in (tmp_path / "png").glob("*.png")}
    assert {
        "wait_s-vs-agvs.png",
        "wait_s-vs-creation_rate.png",
        "wait_s-vs-agv-transport-ratio.png",
    } <= names
    for p in (tmp_path / "png").glob("*.png"):
        assert p.read_bytes()[:4] == b"\x89PNG" and p.stat().st_size > 10_000
    # one configuration per controller: the figure 6.3 comparison and the per-run tables
    one = run_batch(read_spec(write_spec(tmp_path, 'controllers = ["cnet", "field"]\n'
                                         'seeds = 2\nduration = 300\n', "one.toml")),
                    progress=False)  # fmt: skip
    from agvsumo.plots import plot_all

    written = {p.name for p in plot_all(read_results(one), tmp_path / "png2")}
    assert {"field-vs-cnet.png", "wait-by-pick.png", "waiting-over-time.png"} <= written
