"""The taxi peer (SUMO's own dispatcher), replayed demand, and the batch's replay mode."""

import math
from pathlib import Path

import numpy as np
import pytest
from helpers import SPUR_AND_CORRIDOR, cli, make_scenario

from agvsumo.experiment.batch import one_run, read_spec
from agvsumo.layout import parse_layout
from agvsumo.layout.distances import Distances
from agvsumo.sumo.taxi import TaxiConfig, _Watch, run_taxi, taxi_measures
from agvsumo.world.transports import Demand, generate_demand, read_demand, write_demand_rows

LAYOUT = parse_layout(SPUR_AND_CORRIDOR)


def demand_csv(path: Path, rows) -> Path:
    write_demand_rows([Demand(*r) for r in rows], path)
    return path


def test_generated_demand_depends_on_the_seed_only():
    a = generate_demand(LAYOUT, 0.01, 2000, np.random.default_rng(4))
    b = generate_demand(LAYOUT, 0.01, 2000, np.random.default_rng(4))
    c = generate_demand(LAYOUT, 0.01, 2000, np.random.default_rng(5))
    assert a == b and a != c
    # 2 pick locations x 2000 s x (1 - e^-0.01) = 39.8 expected; open loop: may queue
    assert 20 < len(a) < 60
    assert [r.time for r in a] == sorted(r.time for r in a)
    assert {r.pick for r in a} == {"y", "m"} and {r.drop for r in a} <= {"d", "x"}


def test_taxi_measures_by_hand():
    rows = [Demand(10.0, "y", "d", 5), Demand(20.0, "m", "x", 5), Demand(90.0, "y", "x", 5)]
    pickups = {"t0": 40.0, "t1": 25.0}  # t2 never picked
    drops = {"t0": 100.0}
    w = _Watch("ok", 100.0, idle_seconds=50.0, distance=300.0, collisions=0, teleports=0,
               step_length=1.0)  # fmt: skip
    m = taxi_measures(rows, pickups, drops, w, n=2)
    assert m["wait_s"] == pytest.approx((30 + 5) / 2)
    # not yet picked: t0 10..40, t1 20..25, t2 90..100 -> 45 s over 100 s
    assert m["waiting"] == pytest.approx(0.45)
    assert m["idle_pct"] == pytest.approx(25.0)
    assert m["distance_per_transport_m"] == 300.0 and m["transports_done"] == 1
    assert m["throughput_per_hour"] == pytest.approx(36.0)
    assert m["wait_all_s"] == pytest.approx((30 + 5 + 10) / 3)  # t2 still waiting at 100 s
    assert m["transports_open_at_end"] == 1
    assert "transmissions" not in m and math.isnan(m["considered"])  # no messages at all
    # a warm-up of 15 s, by which the taxis had idled 20 s and driven 100 m: t0 is left
    # out (created at 10 s), its drop at 100 s is counted
    w.warm = (20.0, 100.0)
    m = taxi_measures(rows, pickups, drops, w, n=2, warmup=15.0)
    assert m["transports_created"] == 2 and m["wait_s"] == 5.0 and m["transports_done"] == 1
    assert m["idle_pct"] == pytest.approx(100 * 30 / (2 * 85))
    assert m["distance_m"] == 200.0 and m["throughput_per_hour"] == pytest.approx(3600 / 85)


def test_sumo_taxis_carry_every_container(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    demand = demand_csv(tmp_path / "d.csv", [(5.0, "y", "d", 3), (10.0, "m", "x", 8)])
    result = run_taxi(TaxiConfig(cfg, demand, duration=900.0))
    m = result.measures
    assert result.status == "ok"
    assert m["transports_created"] == 2 and m["transports_picked"] == 2
    assert m["transports_done"] == 2 and m["collisions"] == 0 and m["teleports"] == 0
    assert m["wait_s"] > 0
    # the taxis drove at least pick -> drop for each transport
    dist = Distances(LAYOUT)
    assert m["distance_per_transport_m"] >= (dist("y", "d") + dist("m", "x")) / 2
    assert 0 < m["idle_pct"] < 100


def test_peer_taxi_command_and_its_errors(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    demand = demand_csv(tmp_path / "d.csv", [(5.0, "y", "d", 3)])
    ok = cli("peer-taxi", cfg, "--demand", demand, "--duration", "600", "--out", tmp_path / "o")
    assert ok.returncode == 0, ok.stderr
    assert "SUMO taxi (greedy)" in ok.stdout and (tmp_path / "o" / "summary.json").is_file()
    missing = cli("peer-taxi", cfg, "--demand", tmp_path / "none.csv")
    assert missing.returncode == 1 and "none.csv" in missing.stderr
    assert len(missing.stderr.strip().splitlines()) == 1
    bad = cli("peer-taxi", cfg, "--demand", demand, "--algorithm", "teleport")
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_demand_command_writes_what_run_replays(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    out = tmp_path / "demand.csv"
    done = cli("demand", cfg, "-o", out, "--rate", "0.005", "--duration", "600", "--seed", "3")
    assert done.returncode == 0, done.stderr
    rows = read_demand(LAYOUT, out)
    assert rows == generate_demand(LAYOUT, 0.005, 600, np.random.default_rng(3))
    bad = cli("demand", cfg, "-o", out, "--rate", "-1")
    assert bad.returncode == 2 and "-1" in bad.stderr


def test_batch_replay_gives_every_controller_the_same_demand(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    spec = tmp_path / "spec.toml"
    spec.write_text(
        f'scenarios = ["{cfg.relative_to(tmp_path)}"]\ncontrollers = ["cnet", "greedy", "taxi"]\n'
        "seeds = 1\nduration = 600\nreplay = true\n[set]\ncreation_rate = 0.004\n"
    )
    runs = read_spec(spec).runs
    rows = [one_run(r) for r in runs]
    assert [r["status"] for r in rows] == ["ok"] * 3, [r.get("error") for r in rows]
    # the transports created by 600 s are the demand file's rows before 600 s
    files = list((tmp_path / "spec.results.demand").glob("*.csv"))
    assert len(files) == 1
    expected = sum(1 for r in read_demand(LAYOUT, files[0]) if r.time < 600)
    assert {r["transports_created"] for r in rows} == {expected}
    assert all('"replay":true' in r["key"] for r in rows)


def test_taxi_in_a_spec_needs_replay(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    spec = tmp_path / "spec.toml"
    spec.write_text(f'scenarios = ["{cfg.relative_to(tmp_path)}"]\ncontrollers = ["taxi"]\n')
    done = cli("batch", spec)
    assert done.returncode == 1 and "replay" in done.stderr


def test_taxi_with_batteries_is_a_failed_row_that_says_why(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    toml = cfg.with_name(cfg.name.replace(".sumocfg", ".agvsumo.toml"))
    toml.write_text(toml.read_text() + "\n[battery]\nstart_pct = 90\n")  # batteries on
    spec = tmp_path / "spec.toml"
    spec.write_text(
        f'scenarios = ["{cfg.relative_to(tmp_path)}"]\ncontrollers = ["taxi"]\n'
        "seeds = 1\nduration = 60\nreplay = true\n"
    )
    (row,) = [one_run(r) for r in read_spec(spec).runs]
    assert row["status"] == "failed" and "no charging rules" in row["error"]
