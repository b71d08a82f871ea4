"""Batch specs, runs, resume after a kill, failed-run rows, and the summary statistics."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from agvsumo.errors import ScenarioError
from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.experiment.summary import against_baseline, ci95, paired_difference, summarize
from agvsumo.fleet.energy import ENERGY_MEASURES

ROOT = Path(__file__).resolve().parents[2]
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
        (
            'controllers = ["cnet"]\nprofile = "nope"\n',
            "unknown profile 'nope' (known: default, report)",
        ),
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


def test_a_profile_is_part_of_a_runs_identity(tmp_path):
    body = 'controllers = ["cnet", "taxi"]\nreplay = true\nseeds = [0]\n'
    plain = read_spec(write_spec(tmp_path, body))
    report = read_spec(write_spec(tmp_path, body + 'profile = "report"\n', "r.toml"))
    assert [r.profile for r in plain.runs] == ["default"] * 2
    assert [r.profile for r in report.runs] == ["report"] * 2
    # the keys of runs under the default profile are those of runs before profiles existed
    assert all('"profile"' not in r.key for r in plain.runs)
    assert not {r.key for r in plain.runs} & {r.key for r in report.runs}
    # batch --profile replaces the spec's own
    again = read_spec(tmp_path / "r.toml", profile="default")
    assert [r.key for r in again.runs] == [r.key for r in plain.runs]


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
profile = "report"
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
    assert list(rows.profile) == ["report", "report"]


def table_of(path: Path) -> pd.DataFrame:
    frame = read_results(path).drop(columns=["wall_s"])
    return frame.sort_values("key").reset_index(drop=True)


@pytest.mark.slow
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
    assert "profile" not in table  # a table from before profiles: nothing to keep apart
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


def test_paired_difference_by_seed():
    frame = pd.DataFrame({"controller": ["a"] * 3 + ["b"] * 3, "seed": [0, 1, 2] * 2,
                          "w": [5.0, 7.0, 9.0, 4.0, 5.0, 6.0], "status": "ok"})  # fmt: skip
    mean, lo, hi = paired_difference(frame, "a", "b", "w")
    # differences 1, 2, 3: mean 2, sd 1, t(0.975, 2) = 4.3027
    assert mean == 2.0 and hi - mean == pytest.approx(4.302653 / 3**0.5, rel=1e-6)
    assert lo == pytest.approx(2 * mean - hi)
    frame.loc[5, "status"] = "deadlock"  # seed 2 of b: no pair
    assert paired_difference(frame, "a", "b", "w")[0] == 1.5


def test_summaries_keep_profiles_apart():
    frame = pd.DataFrame({"key": list("abcd"), "scenario": "s", "controller": "x",
                          "profile": ["default", "default", "report", "report"],
                          "seed": [0, 1, 0, 1], "duration": 100.0, "agvs": 4,
                          "wait_s": [10.0, 20.0, 30.0, 50.0], "status": "ok", "error": "",
                          "wall_s": 1.0, "complete": 1})  # fmt: skip
    table = summarize(frame, ["wait_s"]).set_index("profile")
    assert table.loc["default", "wait_s"] == 15.0 and table.loc["report", "wait_s"] == 40.0
    diff = against_baseline(table.reset_index(), {"profile": "default"}, ["wait_s"])
    assert list(diff.wait_s_vs_base_pct) == [0.0, pytest.approx(100 * 25 / 15)]


def test_results_written_before_the_renames_are_read_under_the_new_names(tmp_path):
    """Issue 13 renamed the message counts and added ``profile``: an old file still reads,
    but a batch does not append new rows to it (its columns differ)."""
    old = tmp_path / "old.csv"
    head = ["key", "scenario", "controller", "seed", "duration", "agvs", "wait_s", "messages",
            "messages_per_100_steps", "deliveries", "deliveries_per_100_steps", "status",
            "error", "wall_s", "complete"]  # fmt: skip
    old.write_text(",".join(head) + "\nk0,s,cnet,0,60.0,3,5.5,7.0,11.0,13.0,21.0,ok,,1.0,1\n")
    frame = read_results(old)
    new = ["transmissions", "transmissions_per_100_steps", "receptions",
           "receptions_per_100_steps"]  # fmt: skip
    assert frame.loc[0, new].tolist() == [7.0, 11.0, 13.0, 21.0]
    assert frame.loc[0, "profile"] == "default" and "messages" not in frame
    assert list(frame.columns[:4]) == ["key", "scenario", "controller", "profile"]
    spec = read_spec(write_spec(tmp_path, 'controllers = ["cnet"]\nduration = 30\n'))
    with pytest.raises(ScenarioError, match="before the message counts were renamed"):
        run_batch(spec, out=old, progress=False)


def test_a_file_from_before_a_measure_was_added_takes_new_rows_without_it(tmp_path):
    spec = read_spec(write_spec(tmp_path, 'controllers = ["cnet"]\nduration = 30\nseeds = 2\n'))
    run_batch(spec, progress=False)
    first = read_results(spec.results)
    # the file as a batch before the energy measures wrote it, with one row
    older = first.drop(columns=ENERGY_MEASURES).iloc[:1]
    older.to_csv(spec.results, index=False)
    run_batch(spec, progress=False)  # resumes: runs seed 1 and appends it
    again = read_results(spec.results)
    assert len(again) == 2 and not set(ENERGY_MEASURES) & set(again.columns)
    assert again.key.tolist() == first.key.tolist()
    assert again.distance_m.tolist() == first.distance_m.tolist()  # the same runs


def test_plots_of_two_profiles_go_to_a_folder_each(tmp_path):
    from agvsumo.viz.plots import plot_all

    rows = [{"key": f"{p}{a}{s}", "scenario": "s", "controller": "cnet", "profile": p,
             "seed": s, "duration": 60.0, "agvs": a, "wait_s": 10.0 * a + s,
             "wait_all_s": 11.0 * a, "distance_per_transport_m": 5.0,
             "throughput_per_hour": 1.0, "status": "ok", "complete": 1}
            for p in ("default", "report") for a in (5, 10) for s in (0, 1)]  # fmt: skip
    written = plot_all(pd.DataFrame(rows), tmp_path)
    names = {(p.parent.name, p.name) for p in written}
    assert ("report", "wait_all_s-vs-agvs.png") in names and len(names) == 8
    assert {parent for parent, _ in names} == {"default", "report"}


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


@pytest.mark.slow  # a batch of 16 runs first; plots are drawn in the fast tier too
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
    from agvsumo.viz.plots import plot_all

    written = {p.name for p in plot_all(read_results(one), tmp_path / "png2")}
    assert {"field-vs-cnet.png", "wait-by-pick.png", "waiting-over-time.png"} <= written


def test_plots_show_the_energy_measures_only_of_runs_with_batteries(tmp_path):
    from agvsumo.viz.plots import plot_all

    rows = read_results(Path(__file__).resolve().parents[2] / "results" / "batteries.csv")
    rows = rows[rows.controller.isin(["field", "cnet"]) & (rows.seed.astype(int) < 2)]
    names = {p.name for p in plot_all(rows, tmp_path / "with")}
    assert {"stranded_agvs-vs-battery.png", "charging_pct-vs-creation_rate.png",
            "min_soc_pct-vs-creation_rate.png", "energy_kwh-vs-battery.png"} <= names  # fmt: skip
    without = rows[~rows.battery.astype(bool)]
    names = {p.name for p in plot_all(without, tmp_path / "without")}
    assert "wait_s-vs-creation_rate.png" in names
    assert not any(n.startswith(("charging_pct", "stranded_agvs", "min_soc")) for n in names)


def test_plot_of_a_run_folder_shows_waiting_and_the_state_of_charge(tmp_path):
    root = Path(__file__).resolve().parents[2]
    run_dir, png = tmp_path / "run", tmp_path / "png"
    subprocess.run([sys.executable, "-m", "agvsumo", "run", str(root / "scenarios" /
                    "warehouse.sumocfg"), "--duration", "120", "--set", "battery=1", "--out",
                    str(run_dir), "-q"], check=True, capture_output=True)  # fmt: skip
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "plot", str(run_dir), "-o", str(png)],
                          capture_output=True, text=True)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert (png / "over-time.png").read_bytes()[:4] == b"\x89PNG"
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "plot", str(tmp_path), "-o", str(png)],
                          capture_output=True, text=True)  # fmt: skip
    assert proc.returncode == 1 and "no samples.csv" in proc.stderr
    assert proc.stderr.strip().count("\n") == 0


def _dies(r):
    """A stand-in for one run: the run of seed 1 kills its worker."""
    if r.seed == 1:
        os._exit(1)
    return {"seed": r.seed, "status": "ok"}


@pytest.mark.slow  # (five pools started, one broken: 5-15 s)
def test_a_worker_that_dies_fails_its_run_and_the_others_still_run(tmp_path, monkeypatch):
    """The one pool of batch, size and tune (batch.run_in_pool): a dead worker breaks the
    pool; the runs it broke run again alone, the one that dies alone is a failed row, and
    every run ends exactly once."""
    import agvsumo.experiment.batch as batch
    from agvsumo.experiment.spec import Run

    monkeypatch.setattr(batch, "one_run", _dies)
    runs = [Run("s.sumocfg", "cnet", seed, 60.0, None, (), str(tmp_path)) for seed in range(4)]
    got = {}
    batch.run_in_pool(runs, 2, lambda r, row: got.setdefault(r.seed, []).append(row))
    assert sorted(got) == [0, 1, 2, 3] and all(len(rows) == 1 for rows in got.values())
    assert got[1][0]["status"] == "failed" and "worker process died" in got[1][0]["error"]
    assert all(got[s][0] == {"seed": s, "status": "ok"} for s in (0, 2, 3))
