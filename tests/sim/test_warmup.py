"""A warm-up period (agvsumo.sim.warmup): the run is the same, its measures leave the first
``warmup`` seconds out, recomputed here from the run's own events."""

import math

import pytest
from helpers import ROOT, cli

from agvsumo.sim.loop import RunConfig, run

W = ROOT / "scenarios" / "warehouse.sumocfg"
SET = (("creation_rate", "0.001"),)


@pytest.fixture(scope="module")
def runs():
    cold = run(RunConfig(W, duration=900, seed=2, settings=SET))
    warm = run(RunConfig(W, duration=900, seed=2, settings=(*SET, ("warmup", "400"))))
    return cold, warm


def test_the_warm_up_changes_the_measures_not_the_run(runs):
    cold, warm = runs
    assert cold.events.equals(warm.events)  # the same simulation, step for step
    ev, m = cold.events, warm.measures
    created = ev[(ev.kind == "created") & (ev.time >= 400)]
    picked = ev[(ev.kind == "pickup") & ev.transport.isin(created.transport)]
    drops = ev[(ev.kind == "dropped") & (ev.time >= 400)]
    assert 0 < len(created) < cold.measures["transports_created"]
    assert m["transports_created"] == len(created) and m["transports_picked"] == len(picked)
    waits = picked.time.to_numpy() - created.set_index("transport").time[picked.transport]
    assert m["wait_s"] == pytest.approx(waits.mean(), rel=1e-12)
    assert m["transports_done"] == len(drops)
    assert m["throughput_per_hour"] == pytest.approx(3600 * len(drops) / 500)
    assert 0 < m["distance_m"] < cold.measures["distance_m"]
    assert 0 <= m["idle_pct"] <= 100 and 0 <= m["busy_pct"] <= 100
    early = cold.samples[cold.samples.time < 400].transmissions.dropna().iloc[-1]
    assert m["transmissions"] == cold.measures["transmissions"] - early
    by_pick = warm.tables()["wait_by_pick"]
    assert by_pick.transports.sum() == len(picked)
    assert m["collisions"] == cold.measures["collisions"] == 0  # (safety: the whole run)


def test_no_warm_up_is_the_whole_run(runs):
    cold, _ = runs
    again = run(RunConfig(W, duration=900, seed=2, settings=(*SET, ("warmup", "0"))))
    for k, v in cold.measures.items():
        assert (math.isnan(v) and math.isnan(again.measures[k])) or v == again.measures[k], k


def test_the_command_line_takes_a_warm_up_and_refuses_one_too_long():
    proc = cli("run", W, "--duration", "60", "--warmup", "60", "-q")
    assert proc.returncode == 1
    assert "warmup 60 s: must be shorter than the run's duration (60 s)" in proc.stderr
    assert "Traceback" not in proc.stderr
    proc = cli("run", W, "--duration", "60", "--warmup", "-5", "-q")
    assert proc.returncode == 2 and "--warmup: '-5' must be 0 or more seconds" in proc.stderr
