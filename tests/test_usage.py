"""Time per station and passes per segment (the heatmap's data), against the fleet's own
time per state and the driver's odometers."""

from fake_driver import FakeRun
from test_traffic import ring

from agvsumo.view import Reroute


def test_time_on_stations_and_passes_add_up():
    lay = ring("usage", 6)
    run = FakeRun(lay, ["r0", "r1"], park_after=1e9)
    for k in range(400):
        decisions = []
        if k % 50 == 0:  # both go three stations on; agv1 catches up with agv0 and waits
            decisions = [Reroute(a.id, tuple(f"r{(int(a.at[1]) + j) % 6}" for j in (1, 2, 3)))
                         for a in run.fleet.agvs if a.at]  # fmt: skip
        run.step(decisions)
    tables = run.fleet.usage.tables(run.time)
    stations, segments = tables["stations"], tables["segments"]
    seconds = run.fleet.monitor.state_seconds
    standing = seconds["idle"] + seconds["waiting"] + seconds["dwelling"] + seconds["charging"]
    # intervals from standing to setting off against the per-step count: one step each
    stands = run.fleet.usage.stands
    assert abs(stations.occupied_s.sum() - standing) <= stands + 2
    assert stations.occupied_s.min() >= 0 and set(stations.station) == set(lay.stations)
    waiting = stations.waiting_at_s.sum()
    assert waiting > 0 and abs(waiting - seconds["waiting"]) <= stands + 2
    assert stations.waited_for_s.sum() >= waiting  # each wait is for one station or more
    driven = sum(run.driver.odometer(a.id) for a in run.fleet.agvs)
    length = {(u, v): seg.length for u, v, seg in lay.directions()}
    passed = sum(length[(r["from"], r["to"])] * r.passes for _, r in segments.iterrows())
    assert 0 < driven - passed <= 2 * max(length.values())  # fronts part-way on at most one each
