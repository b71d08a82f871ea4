"""Fleet sizing (agvsumo/experiment/sizing.py, agvsumo/cli/size.py): the fleet sizes, the table
per fleet size, the recommendation rule on hand-made tables, one-line errors before any
run, and one small sizing through the command line that resumes without running again."""

import doctest
import math

import pandas as pd
import pytest

from agvsumo.cli.main import main
from agvsumo.experiment import sizing
from agvsumo.experiment.sizing import (
    default_agvs,
    parse_agvs,
    recommend,
    size_table,
    within_capacity,
)
from agvsumo.experiment.summary import ci95
from agvsumo.layout import read_layout, write_layout
from agvsumo.layout.generate import mesh_layout
from agvsumo.sumo.convert import convert_layout


def test_the_docstring_examples_run():
    assert doctest.testmod(sizing).failed == 0


@pytest.mark.parametrize(
    "text, sizes",
    [
        ("5:20:5", [5, 10, 15, 20]),  # HI included
        ("5:22:5", [5, 10, 15, 20]),  # ... when the steps reach it
        ("7:7:1", [7]),
        ("12,4,4,30", [4, 12, 30]),
        ("9", [9]),
        (" 3, 6", [3, 6]),
    ],
)
def test_fleet_sizes(text, sizes):
    assert parse_agvs(text) == sizes


@pytest.mark.parametrize(
    "text, message",
    [
        ("10:5:1", "HI 5 is below LO 10"),
        ("0", "at least 1"),
        ("0:10:5", "at least 1"),
        ("5:10:0", "STEP must be at least 1"),
        ("5:x:1", "'x' is not a whole number"),
        ("4,,8", "'' is not a whole number"),
        ("1:2", "LO:HI:STEP or a comma list"),
        ("2.5", "'2.5' is not a whole number"),
    ],
)
def test_bad_fleet_sizes(text, message):
    with pytest.raises(ValueError, match=message):
        parse_agvs(text)


def test_default_sizes_stop_at_the_capacity_or_120():
    assert default_agvs(225) == list(range(5, 121, 5))
    assert default_agvs(37) == [5, 10, 15, 20, 25, 30, 35]
    assert default_agvs(7) == [1, 2, 3, 4, 5, 6, 7]
    assert within_capacity([5, 10, 40, 50], 40) == ([5, 10, 40], [50])


def rows(agvs, statuses, throughput, wait, wait_all=None):
    """Results rows of one fleet size, one per seed."""
    wait_all = wait_all or [w * 1.5 for w in wait]
    return [{"agvs": agvs, "seed": k, "status": s, "throughput_per_hour": t, "wait_s": w,
             "wait_all_s": a, "key": f"{agvs}/{k}"}
            for k, (s, t, w, a) in enumerate(zip(statuses, throughput, wait, wait_all,
                                                 strict=True))]  # fmt: skip


def test_the_table_counts_statuses_and_averages_ok_runs_only():
    frame = pd.DataFrame(
        rows(10, ["ok", "ok", "ok"], [100.0, 110.0, 120.0], [60.0, 50.0, 40.0])
        + rows(20, ["ok", "deadlock", "livelock"], [150.0, 10.0, 0.0], [30.0, 900.0, 900.0])
        + rows(30, ["failed", "ok"], [math.nan, 140.0], [math.nan, 20.0])
    )
    table = size_table(frame, [10, 20, 30], capacity=44).set_index("agvs")
    assert list(table.runs) == [3, 3, 2] and list(table.runs_ok) == [3, 1, 1]
    assert (table.deadlock[20], table.livelock[20], table.failed[30]) == (1, 1, 1)
    assert table.other.sum() == 0 and set(table.capacity) == {44}
    assert table.throughput_per_hour[10] == 110.0
    assert table.throughput_per_hour_ci95[10] == ci95(pd.Series([100.0, 110.0, 120.0]))
    assert table.throughput_per_hour[20] == 150.0 and table.wait_s[20] == 30.0  # ok run only
    assert math.isnan(table.wait_s_ci95[20])  # one run: no interval


def table_of(*sizes):
    """A size table from (agvs, runs_ok of 3, throughput, wait_all)."""
    return pd.DataFrame([{"agvs": n, "runs": 3, "runs_ok": ok, "throughput_per_hour": t,
                          "wait_s": w * 0.8, "wait_all_s": w}
                         for n, ok, t, w in sizes])  # fmt: skip


def test_throughput_rule_takes_the_smallest_within_two_percent_of_the_best():
    table = table_of((5, 3, 60.0, 900.0), (10, 3, 97.9, 200.0), (15, 3, 98.0, 150.0),
                     (20, 3, 100.0, 120.0), (25, 3, 99.0, 110.0))  # fmt: skip
    r = recommend(table)
    assert r.agvs == 15  # 98.0 is 2% below 100.0; 97.9 is not
    assert r.line.startswith("recommended: 15 AGVs (smallest fleet within 2% of the best "
                             "throughput: 98.0/h against 100.0/h at 20 AGVs")  # fmt: skip
    assert "left out" not in r.line


def test_a_fleet_size_with_a_run_not_ok_is_never_recommended():
    """20 AGVs have the best throughput, but a run of theirs did not end ok: neither are
    they recommended nor do they set the best; the line says they were left out."""
    table = table_of((5, 3, 60.0, 900.0), (10, 3, 90.0, 200.0), (15, 3, 95.0, 150.0),
                     (20, 2, 100.0, 100.0))  # fmt: skip
    r = recommend(table)
    assert r.agvs == 15 and "against 95.0/h at 15 AGVs" in r.line
    assert r.line.endswith("; 20 AGVs left out: a run did not end ok)")
    by_wait = recommend(table, target_wait=120.0)  # only 20 AGVs wait that little
    assert by_wait.agvs is None
    assert by_wait.line == ("recommended: none (no fleet size met --target-wait 120 s; best "
                            "wait 150 s at 15 AGVs; 20 AGVs left out: a run did not end "
                            "ok)")  # fmt: skip
    none_ok = table_of((5, 2, 60.0, 900.0), (10, 0, math.nan, math.nan))
    assert recommend(none_ok).agvs is None
    assert recommend(none_ok).line == "recommended: none (no fleet size had every run end ok)"


def test_target_wait_rule_takes_the_smallest_fleet_waiting_at_most_the_target():
    table = table_of((5, 3, 60.0, 900.0), (10, 3, 90.0, 200.0), (15, 3, 95.0, 150.0),
                     (20, 3, 96.0, 160.0), (25, 3, 96.0, 100.0))  # fmt: skip
    r = recommend(table, target_wait=180.0)
    assert r.agvs == 15
    assert r.line == ("recommended: 15 AGVs (smallest fleet with a mean wait of all transports "
                      "of at most 180 s: 150 s, throughput 95.0/h; best wait 100 s at 25 "
                      "AGVs)")  # fmt: skip
    assert recommend(table, target_wait=100.0).agvs == 25
    assert recommend(table, target_wait=99.0).agvs is None
    assert recommend(table).agvs == 15  # 95.0 is within 2% of 96.0


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    """The simplest mesh (37 stations, capacity 30), converted."""
    tmp = tmp_path_factory.mktemp("size")
    src = tmp / "mesh.xml"
    write_layout(mesh_layout(lambda lo, hi: lo), src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=3)
    return cfg


@pytest.mark.parametrize(
    "args, message, status",
    [
        (["missing.sumocfg", "--controller", "cnet"], "missing.sumocfg: no such scenario", 1),
        (["SCENARIO", "--controller", "frob"], "unknown controller 'frob'", 1),
        (["SCENARIO", "--controller", "cnet", "--set", "frob=1"], "unknown setting 'frob'", 1),
        (
            ["SCENARIO", "--controller", "cnet", "--set", "paramPrior=3"],
            "unknown setting 'paramPrior'",
            1,
        ),  # the field method's, not CNET's
        (["SCENARIO", "--controller", "cnet", "--agvs", "31,40"], "capacity of 30 AGVs", 1),
        (["SCENARIO", "--controller", "cnet", "--agvs", "10:5:1"], "HI 5 is below LO 10", 2),
        (["SCENARIO", "--controller", "cnet", "--agvs", "0"], "at least 1", 2),
        (["SCENARIO", "--controller", "cnet", "--seeds", "0"], "'0' must be at least 1", 2),
        (["SCENARIO"], "--controller", 2),
        (["SCENARIO", "--controller", "cnet", "--out", "FILE"], "not a folder", 1),
    ],
)
def test_bad_input_is_one_line_before_any_run(scenario, tmp_path, capsys, args, message,
                                              status):  # fmt: skip
    out = tmp_path / "sizing"
    (tmp_path / "FILE").write_text("")
    named = {"SCENARIO": str(scenario), "FILE": str(tmp_path / "FILE")}
    argv = ["size", "--out", str(out), *[named.get(a, a) for a in args]]
    if status == 2:
        with pytest.raises(SystemExit) as caught:
            main(argv)
        assert caught.value.code == 2
    else:
        assert main(argv) == 1
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and err.startswith("agvsumo")
    assert not out.exists()


def test_a_small_sizing_recommends_and_resumes(scenario, tmp_path, capsys):
    out = tmp_path / "sizing"
    argv = ["size", str(scenario), "--controller", "greedy", "--agvs", "2,4,31", "--seeds", "1",
            "--duration", "300", "--set", "creation_rate=0.01", "--out", str(out), "-q",
            "--workers", "2"]  # fmt: skip
    status = main(argv)
    lines = capsys.readouterr().out.strip().splitlines()
    assert status == 0
    assert lines[0].startswith("left out 31 AGVs: above the layout's capacity of 30")
    assert lines[1].endswith("0 already in " + str(out / "runs.csv") + ", 2 to run")
    assert lines[-1].startswith("recommended: ") and " AGVs (smallest fleet within 2%" in lines[-1]
    table = pd.read_csv(out / "size.csv")
    assert list(table.agvs) == [2, 4] and list(table.runs_ok) == [1, 1]
    assert (table.throughput_per_hour > 0).all() and set(table.capacity) == {30}
    assert (out / "size.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    runs = (out / "runs.csv").read_bytes()
    assert main([*argv, "--target-wait", "0.5"]) == 1  # resumed: no run again
    again = capsys.readouterr().out.strip().splitlines()
    assert again[1].endswith("2 already in " + str(out / "runs.csv") + ", 0 to run")
    assert again[-1].startswith("recommended: none (no fleet size met --target-wait 0.5 s; "
                                "best wait ")  # fmt: skip
    assert (out / "runs.csv").read_bytes() == runs


def test_show_and_convert_say_the_capacity_is_a_limit(tmp_path, capsys):
    src = tmp_path / "mesh.xml"
    write_layout(mesh_layout(lambda lo, hi: lo), src)
    note = "capacity 30 AGVs (capacity: the largest fleet the traffic rules keep deadlock-free"
    assert main(["show", str(src), "-o", str(tmp_path / "mesh.png")]) == 0
    shown = capsys.readouterr().out.strip().splitlines()[-1]
    assert note in shown and shown.endswith("see 'agvsumo size')")
    assert main(["convert", str(src), "-o", str(tmp_path / "scenario")]) == 0
    (converted,) = capsys.readouterr().out.strip().splitlines()
    assert note in converted and "not a recommended size" in converted
