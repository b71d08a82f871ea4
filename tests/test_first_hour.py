"""A user's first hour (issue 30): wrong inputs a new user tries give one line that names
the value and a non-zero exit, never a traceback, and a closed stdout (``| head``) loses
neither the files a command writes nor its exit status."""

import os
import subprocess
import sys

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
])  # fmt: skip
def test_a_wrong_value_is_one_line_naming_it(args, needle, tmp_path):
    file = tmp_path / "FILE"
    file.write_text("a user's file, not a folder\n")
    args = [a.replace("FILE", str(file)) for a in args]
    err = one_line_error(cli(*args))
    assert needle.replace("FILE", str(file)) in err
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
