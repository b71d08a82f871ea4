"""Whole runs: determinism, replayed demand, outputs, and the run command's errors."""

import json
import math
from pathlib import Path

import pandas as pd
import pytest
from helpers import cli

from agvsumo.errors import AgvsumoError
from agvsumo.sim.loop import RunConfig, resolve_params, resolve_run_params, run
from agvsumo.sim.outputs import write_outputs
from agvsumo.sumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"


def same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(
        (math.isnan(a[k]) and math.isnan(b[k])) or a[k] == b[k] for k in a
    )


@pytest.mark.parametrize("controller", ["cnet", "field"])
def test_same_seed_same_measures_bit_for_bit(controller):
    a = run(RunConfig(WAREHOUSE, controller=controller, duration=1200, seed=7))
    b = run(RunConfig(WAREHOUSE, controller=controller, duration=1200, seed=7))
    assert same(a.measures, b.measures)
    pd.testing.assert_frame_equal(a.events, b.events)
    c = run(RunConfig(WAREHOUSE, controller=controller, duration=1200, seed=8))
    assert not same(a.measures, c.measures)
    # where the time went: three phases that add up to the call, and the distance columns
    # searched (whole columns, no more than one per pick, drop and park station)
    phases = a.cost["startup_s"] + a.cost["steps_s"] + a.cost["finish_s"]
    assert min(a.cost.values()) > 0 and a.wall_s < phases
    layout = load_scenario(WAREHOUSE).layout
    columns = a.cost["routing_mb"] * 1e6 / (len(layout.stations) * 8)
    assert columns == round(columns)
    assert len(layout.picks) / 2 < columns <= len({*layout.picks, *layout.drops, *layout.parks})


def test_field_method_survives_lost_and_late_messages():
    base = run(RunConfig(WAREHOUSE, controller="field", duration=1800, seed=5))
    noisy = run(
        RunConfig(
            WAREHOUSE,
            controller="field",
            duration=1800,
            seed=5,
            settings=(("msg_loss", "0.3"), ("msg_delay", "2")),
        )
    )
    assert noisy.status == "ok" and noisy.measures["transports_done"] > 5
    assert noisy.measures["transmissions"] > 0 and not same(base.measures, noisy.measures)
    # 30% of the messages are lost: fewer receptions per transmission than without loss
    per = lambda r: r.measures["receptions"] / r.measures["transmissions"]  # noqa: E731
    assert per(noisy) < per(base)


def test_replayed_demand_is_the_same_demand(tmp_path):
    first = run(RunConfig(WAREHOUSE, duration=900, seed=2))
    out = tmp_path / "first"
    write_outputs(first, out)
    again = run(RunConfig(WAREHOUSE, duration=900, seed=99, demand=out / "transports.csv"))
    cols = ["time", "station", "value"]
    made = lambda r: r.events[r.events.kind == "created"][cols].reset_index(drop=True)  # noqa: E731
    pd.testing.assert_frame_equal(made(first), made(again))


def test_outputs(tmp_path):
    result = run(RunConfig(WAREHOUSE, duration=600, seed=1))
    files = {p.name for p in write_outputs(result, tmp_path)}
    assert {
        "events.csv",
        "samples.csv",
        "measures.csv",
        "wait_by_pick.csv",
        "wait_by_priority.csv",
        "transports.csv",
        "summary.json",
    } <= files
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["measures"]["agvs"] == 14
    assert summary["config"]["profile"] == "default"
    assert not list(tmp_path.glob("*.tmp"))
    samples = pd.read_csv(tmp_path / "samples.csv")
    assert list(samples.columns) == ["time", "waiting", "transmissions", "receptions"]
    m = result.measures
    assert samples.transmissions.iloc[-1] == m["transmissions"] > 0
    assert samples.receptions.iloc[-1] == m["receptions"] >= m["transmissions"]  # CNET: all hear
    # Every step a transport waits is one count in the samples of transports waiting (1 s
    # steps; the last sample counts the open ones once more): the two wait measures agree
    # with the waiting count exactly, a check on wait_all_s from a record it is not made of.
    assert m["transports_open_at_end"] == samples.waiting.iloc[-1] > 0
    assert samples.waiting.sum() == pytest.approx(
        m["wait_all_s"] * m["transports_created"] + m["transports_open_at_end"], abs=1e-9
    )


def test_settings_layering():
    run_p, ctrl_p = resolve_params("cnet", {"dwell": 5.0}, (("dwell", "7"), ("deletion", "1")))
    assert run_p["dwell"] == 7.0 and run_p["deletion"] == 1.0
    assert ctrl_p == {"replyTimeout": 2.0, "ackTimeout": 5.0, "retryAfter": 10.0}  # defaults
    with pytest.raises(AgvsumoError, match="unknown setting 'dwel'"):
        resolve_params("cnet", {}, (("dwel", "7"),))
    with pytest.raises(AgvsumoError, match="dwell='-1'"):
        resolve_params("cnet", {}, (("dwell", "-1"),))
    with pytest.raises(AgvsumoError, match="unknown controller 'nope'"):
        resolve_params("nope", {}, ())


def test_a_profile_sits_between_the_defaults_and_the_scenario():
    assert resolve_params("cnet", {}, ())[0]["park_after"] == 10.0
    run_p, _ = resolve_params("field", {}, (), "report")
    assert run_p["park_after"] == 1e9 and run_p["dwell"] == 10.0
    assert resolve_params("cnet", {"park_after": 20.0}, (), "report")[0]["park_after"] == 20.0
    assert resolve_params("cnet", {"park_after": 20.0}, (("park_after", "30"),),
                          "report")[0]["park_after"] == 30.0  # fmt: skip
    assert resolve_run_params({}, (), "report")["park_after"] == 1e9
    with pytest.raises(AgvsumoError, match=r"unknown profile 'reprot' \(known: default, report\)"):
        resolve_params("cnet", {}, (), "reprot")


def test_under_the_report_profile_idle_agvs_stay_where_they_finished():
    """No parking: an idle AGV drives off only to make way for one waiting for it (to a
    park station if one suits, recorded as ``park`` too); CNET's distance ratio comes close
    to the report's 1 (6.2.3), nearer than by default, where idle AGVs park."""
    default = run(RunConfig(WAREHOUSE, duration=1800, seed=3))
    report = run(RunConfig(WAREHOUSE, duration=1800, seed=3, profile="report"))

    def trips(r, kind):
        ev = r.events[r.events.kind == kind]
        return set(zip(ev.time, ev.agv, strict=True))

    assert trips(default, "park") - trips(default, "make_way")  # parked after 10 s idle
    assert trips(report, "make_way") and trips(report, "park") <= trips(report, "make_way")
    assert 1.0 <= report.measures["distance_ratio"] < default.measures["distance_ratio"]
    assert report.params["park_after"] == 1e9 and report.status == "ok"


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--controller", "nope"], "unknown controller 'nope'"),
        (["--set", "creation_rate=fast"], "creation_rate='fast'"),
        (["--set", "no_such=1"], "unknown setting 'no_such'"),
        (["--set", "justtext"], "'justtext' is not name=value"),
        (["--duration", "-5"], "'-5' must be a positive"),
        (["--duration", "nan"], "'nan'"),
        (["--agvs", "0"], "'0'"),
        (["--agvs", "500"], "500 AGVs are more than the traffic rules keep deadlock-free"),
        (["--demand", "missing.csv"], "missing.csv: no such demand file"),
        (["--profile", "nope"], "unknown profile 'nope' (known: default, report)"),
    ],
)
def test_bad_run_input_is_one_line(args, needle):
    proc = cli("run", WAREHOUSE, "-q", "--duration", "10", *args)
    assert proc.returncode != 0
    assert "Traceback" not in proc.stderr and proc.stderr.strip().count("\n") == 0, proc.stderr
    assert needle in proc.stderr


def test_missing_scenario_is_one_line(tmp_path):
    proc = cli("run", tmp_path / "none.sumocfg", "-q")
    assert proc.returncode == 1 and "none.sumocfg: no such scenario file" in proc.stderr
    assert proc.stderr.strip().count("\n") == 0


def test_the_main_job_runs_two_hours_cleanly(tmp_path):
    """The issue's acceptance run: 14 AGVs, CNET, 7,200 s, all measures printed."""
    proc = cli(
        "run", WAREHOUSE, "--controller", "cnet", "--duration", "7200", "-q", "--out", tmp_path
    )
    assert proc.returncode == 0, proc.stderr
    for label in (
        "average transport wait, picked transports (s)",
        "average transport wait, all created (open: so far) (s)",
        "average transports waiting",
        "average distance ratio",
        "average transports considered",
        "AGV time idle",
        "average distance per transport",
        "throughput (per 100 s)",
        "messages transmitted (per 100 s)",
        "messages received (per 100 s)",
        "teleports",
    ):
        assert label in proc.stdout
    m = json.loads((tmp_path / "summary.json").read_text())["measures"]
    assert m["simulated_s"] == 7200 and m["agvs"] == 14
    assert m["collisions"] == m["shared_station_steps"] == m["head_on_steps"] == 0
    assert m["teleports"] == 0 and m["deadlocks"] == 0
    assert 60 <= m["busy_pct"] <= 80  # the default creation rate's calibration


def test_traci_path_gives_the_same_run_as_libsumo():
    """--gui drives SUMO through traci: the same code must give the same results."""
    a = run(RunConfig(WAREHOUSE, duration=300, seed=4))
    b = run(RunConfig(WAREHOUSE, duration=300, seed=4, traci=True))
    assert same(a.measures, b.measures)
