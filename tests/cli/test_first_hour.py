"""A user's first hour (issue 30): wrong inputs a new user tries give one line that names
the value and a non-zero exit, never a traceback, and a closed stdout (``| head``) loses
neither the files a command writes nor its exit status."""

import os
import subprocess
import sys

import pandas as pd
import pytest
from helpers import ROOT, cli
from test_cli import one_line_error

W = "scenarios/warehouse.sumocfg"


@pytest.mark.parametrize(("args", "needle"), [
    (["run", W, "--set", "msg_loss=1.5", "--duration", "5"], "msg_loss='1.5': must be at most 1"),
    (["run", W, "--set", "deletion=2", "--duration", "5"], "deletion='2': must be at most 1"),
    (["run", W, "--seed", "-1", "--duration", "5"], "--seed: '-1' must be from 0"),
    (["demand", W, "--seed", "4294967296"], "--seed: '4294967296'"),
    (["tune", W, "--set", "nosuch=3", "--trials", "1"], "unknown setting 'nosuch'"),
    (["show", "networks/warehouse.xml", "-o", "FILE/x.png"], "FILE is a file, not a folder"),
    (["run", W, "--duration", "5", "-q", "--out", "FILE/x"], "FILE is a file, not a folder"),
    (["demand", W, "-o", "FILE/d.csv"], "cannot write FILE/d.csv: FILE is a file"),
    (["generate", "mesh", "-o", "FILE/m.xml"], "FILE is a file, not a folder"),
    (["convert", "networks/warehouse.xml", "-o", "FILE/w"], "FILE is a file, not a folder"),
    (["run", "BAD/warehouse.sumocfg", "--duration", "5"],
     "BAD/warehouse.agvsumo.toml: [battery] unknown key 'nosuch' (known: base_w"),
])  # fmt: skip
def test_a_wrong_value_is_one_line_naming_it(args, needle, tmp_path):
    file = tmp_path / "FILE"
    file.write_text("a user's file, not a folder\n")
    bad = tmp_path / "BAD"  # the warehouse with a [battery] table that has a wrong key
    bad.mkdir()
    for f in (ROOT / "scenarios").glob("warehouse.*"):
        text = f.read_text().replace('"../networks/', f'"{ROOT}/networks/')
        (bad / f.name).write_text(text + ("\n[battery]\nnosuch = 3\n" if f.suffix == ".toml"
                                          else ""))  # fmt: skip
    args = [a.replace("FILE", str(file)).replace("BAD", str(bad)) for a in args]
    err = one_line_error(cli(*args))
    assert needle.replace("FILE", str(file)).replace("BAD", str(bad)) in err
    assert file.read_text() == "a user's file, not a folder\n"  # nothing written over it
    assert not list(tmp_path.glob("*.tune.db"))  # tune refused it before opening a study


def test_a_setting_inside_set_of_a_spec_says_where_it_belongs(tmp_path):
    spec = tmp_path / "s.toml"
    spec.write_text(f'scenarios = ["{ROOT / W}"]\ncontrollers = ["cnet"]\nduration = 60\n'
                    '[set]\npark_after = 10\nreplay = true\n')  # fmt: skip
    err = one_line_error(cli("batch", spec), 1)
    assert "'replay' is inside [set]" in err and "above [grid] and [set]" in err


def test_a_closed_stdout_loses_no_file_and_no_exit_status(tmp_path):
    """``run ... --out DIR | head -1``: the reader goes away after one line; the run's
    files are written all the same and its status is its own (here a livelock: 4)."""
    out = tmp_path / "run1"
    cmd = [sys.executable, "-m", "agvsumo", "run", W, "--duration", "120", "-q", "--out",
           str(out), "--set", "creation_rate=0.01", "--set", "progress_timeout=30",
           "--set", "dwell=100"]  # fmt: skip
    env = dict(os.environ, PYTHONUNBUFFERED="1")  # each line sent as printed: the pipe
    # closes while the summary is still being printed
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=env)  # fmt: skip
    proc.stdout.readline()
    proc.stdout.close()  # as head does after its line
    err = proc.stderr.read().decode()
    code = proc.wait(timeout=300)
    assert "Traceback" not in err and "Broken pipe" not in err, err
    direct = cli(*cmd[3:-6], "--set", "creation_rate=0.01", "--set", "progress_timeout=30",
                 "--set", "dwell=100")  # fmt: skip
    assert code == direct.returncode == 4
    assert (out / "summary.json").is_file() and (out / "events.csv").is_file()
    # a run that ends stuck says who waited for whom: one row per AGV
    jam = pd.read_csv(out / "jam.csv")
    assert list(jam.agv) == [f"agv{i}" for i in range(14)] and (jam.time == 30.0).all()
    assert cli(*cmd[3:10]).returncode == 0  # a clean run into that folder
    assert not (out / "jam.csv").exists()  # (not left as this run's)


@pytest.mark.slow  # (seven runs, 30 s)
def test_plot_draws_results_with_taxi_rows_and_a_boolean_parameter(tmp_path):
    """The taxi peer's rows have no per-run tables (plot crashed on them), and ``lanes``
    is a boolean: drawn on a categorical axis."""
    plots = _batch_and_plot(tmp_path, "p", 'controllers = ["cnet", "field", "taxi"]\n'
                            'duration = 60\nreplay = true\n')  # fmt: skip
    assert {p.name for p in plots.iterdir()} >= {"wait-by-pick.png", "field-vs-cnet.png"}
    plots = _batch_and_plot(tmp_path, "l", 'controllers = ["cnet"]\nduration = 60\n'
                            'seeds = 2\n[grid]\nlanes = [true, false]\n')  # fmt: skip
    assert (plots / "wait_s-vs-lanes.png").is_file()


def _batch_and_plot(tmp_path, name: str, spec_lines: str):
    """Run the spec ``name`` on the warehouse (``spec_lines`` after its scenarios) and plot
    its results; both exit 0. Returns the plots' folder."""
    spec = tmp_path / f"{name}.toml"
    spec.write_text(f'scenarios = ["{ROOT / W}"]\n{spec_lines}')
    assert cli("batch", spec, "--workers", "2").returncode == 0
    plots = tmp_path / f"{name}-plots"
    proc = cli("plot", tmp_path / f"{name}.results.csv", "-o", plots)
    assert proc.returncode == 0, proc.stderr
    return plots


def test_gui_without_a_display_says_so_at_once_and_how_to_get_one():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "run", W, "--gui", "--duration",
                           "5"], cwd=ROOT, capture_output=True, text=True, env=env,
                          timeout=60)  # fmt: skip
    err = one_line_error(proc, 1)
    assert "no display" in err and "xvfb-run" in err and "animate" in err
    env["DISPLAY"] = ":987"  # set, but no X server there (a stale ssh display): at once too
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "run", W, "--gui", "--duration",
                           "5"], cwd=ROOT, capture_output=True, text=True, env=env,
                          timeout=20)  # fmt: skip
    err = one_line_error(proc, 1)
    assert "no X server answers at DISPLAY=:987" in err and "xvfb-run" in err


def test_options_that_need_gui_or_out_say_so():
    proc = cli("run", W, "--duration", "5", "-q", "--gui-paused", "--positions-every", "2")
    assert proc.returncode == 0
    assert "--gui-paused does nothing without --gui" in proc.stderr
    assert "--positions-every does nothing without --out" in proc.stderr
    assert "warning" not in cli("run", W, "--duration", "5", "-q").stderr


def test_demand_and_the_taxi_peer_take_a_netedit_drawn_scenario(tmp_path):
    """peers.md's demand -> peer-taxi workflow on docs/netedit.md's shop, drawn in netedit
    (no agvsumo settings beside it): converted as run does, not refused."""
    import shutil

    for name in ("shop.net.xml", "shop.stops.add.xml", "shop.sumocfg"):
        shutil.copy(ROOT / "docs" / "netedit" / name, tmp_path / name)
    cfg, demand = tmp_path / "shop.sumocfg", tmp_path / "d.csv"
    proc = cli("demand", cfg, "--rate", "0.005", "--duration", "600", "-o", demand)
    assert proc.returncode == 0, proc.stderr
    assert len(demand.read_text().splitlines()) > 5
    proc = cli("peer-taxi", cfg, "--demand", demand, "--duration", "600")
    assert proc.returncode == 0, proc.stderr
    assert "SUMO taxi" in proc.stdout


def test_the_small_things_a_first_hour_finds(tmp_path):
    out = tmp_path / "noext"
    proc = cli("show", "networks/plant.xml", "-o", out)
    assert proc.returncode == 0 and f"wrote {out}.png" in proc.stdout
    assert (tmp_path / "noext.png").is_file()
    err = one_line_error(cli("summarize", "results/report-6.2.3.csv", "--measures", "nosuch"))
    assert "--measures nosuch" in err and "wait_s" in err and "throughput_per_hour" in err
    proc = cli("run", W, "--trace", "agv0", "--duration", "5", "-q")
    assert "the cnet controller prints no trace" in proc.stderr and "field" in proc.stderr


def test_the_conventions_of_a_simulation_tool(tmp_path):
    """--version; run --json (strict JSON: no NaN); batch --dry-run and --retry-failed; a
    batch with a failed run says how many and exits 1 (it said nothing and exited 0)."""
    import json

    proc = cli("--version")
    assert proc.returncode == 0 and proc.stdout.startswith("agvsumo 0.")
    assert "SUMO 1." in proc.stdout
    proc = cli("run", W, "--duration", "30", "-q", "--json")
    summary = json.loads(proc.stdout, parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert summary["status"] == "ok" and summary["config"]["duration"] == 30
    assert summary["measures"]["wait_s"] is None  # no transport picked in 30 s
    spec = tmp_path / "s.toml"
    spec.write_text(f'scenarios = ["{ROOT / W}"]\ncontrollers = ["cnet"]\nduration = 30\n'
                    '[grid]\nagvs = [2, 10000]\n')  # fmt: skip
    dry = cli("batch", spec, "--dry-run")
    assert dry.returncode == 0 and "2 of 2 runs to do" in dry.stdout
    assert not (tmp_path / "s.results.csv").exists()
    proc = cli("batch", spec, "-q", "--workers", "1")  # agvs=10000 fails: said, exit 1
    assert proc.returncode == 1
    assert "2 of 2 runs" in proc.stdout and "(1 failed)" in proc.stdout
    assert "1 of 2 runs failed" in proc.stderr
    assert "0 of 2 runs to do" in cli("batch", spec, "--dry-run").stdout
    again = cli("batch", spec, "--dry-run", "--retry-failed")
    assert "1 of 2 runs to do" in again.stdout and "agvs=10000" in again.stdout
    rows = len((tmp_path / "s.results.csv").read_text().splitlines())
    assert cli("batch", spec, "-q", "--retry-failed").returncode == 1  # (it fails again)
    assert len((tmp_path / "s.results.csv").read_text().splitlines()) == rows + 1


def test_what_a_second_walk_found(tmp_path):
    """Issue 30, walked again by someone who had not written the fixes: each of these
    failed before its fix."""
    import json

    spec = tmp_path / "s.toml"
    bad_specs = [("seeds = [-1]\n", "seed -1: must be from 0"),
                 ("seeds = 0\n", "seeds = 0: a number of seeds (at least 1)"),
                 ("[set]\nwarmup = 200\n", "warmup = 200: must be shorter than")]  # fmt: skip
    for body, needle in bad_specs:
        spec.write_text(f'scenarios = ["{ROOT / W}"]\ncontrollers = ["cnet"]\nduration = 120\n'
                        + body)  # fmt: skip
        assert needle in one_line_error(cli("batch", spec, "--dry-run"), 1)
    out = tmp_path / "run"
    assert cli("run", W, "--duration", "20", "-q", "--out", out).returncode == 0
    assert (out / "positions.csv").is_file()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["config"]["scenario"] == str(ROOT / W)  # absolute: read from anywhere
    proc = subprocess.run([sys.executable, "-m", "agvsumo", "heatmap", str(out), "-o",
                           str(tmp_path / "heat")], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert f"wrote {tmp_path / 'heat.png'}" in proc.stdout and (tmp_path / "heat.png").is_file()
    proc = cli("run", W, "--duration", "20", "-q", "--out", out, "--positions-every", "0")
    assert "removed" in proc.stderr and not (out / "positions.csv").exists()
    assert "name one, such as" in one_line_error(cli("plot", out, "-o", tmp_path / "f.png"), 1)
    csv = tmp_path / "no" / "dir" / "s.csv"
    proc = cli("summarize", "results/report-6.2.3.csv", "--measures", "wait_s,distance_ratio",
               "--out", csv)  # fmt: skip
    assert proc.returncode == 0 and csv.is_file() and "distance_ratio" in csv.read_text()
    err = one_line_error(cli("summarize", "results/report-6.2.3.csv", "--measures", "x"))
    assert "seed" not in err.split("its measures:")[1] and "wall_s" not in err
    assert "runs with peer-taxi" in one_line_error(cli("run", W, "--controller", "taxi"), 1)


def test_a_parameter_one_controller_lacks_is_still_a_number_and_a_refusal_says_what_differs():
    import json

    import pandas as pd

    from agvsumo.experiment.tuning.study import _differing
    from agvsumo.viz.plots import _numeric

    assert _numeric(pd.Series([0.0, 5.0, float("nan")]))  # cnet has no paramPrior
    assert not _numeric(pd.Series([True, False, None]))
    old = json.dumps({"seeds": 3, "duration": 3600.0, "space": {"a": 1}})
    new = json.dumps({"seeds": 2, "duration": 3600.0, "space": {"a": 1}})
    assert _differing(old, new) == "seeds: 3 -> 2"
