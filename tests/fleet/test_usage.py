"""Time per station and passes per segment (the heatmap's data), against the fleet's own
time per state and the driver's odometers."""

from fake_driver import FakeRun
from layouts import ring

from agvsumo.world.transports import Demand
from agvsumo.world.view import PickUp, Reroute


def _leapfrog(lanes: bool):
    """Two AGVs on a ring of six, both sent three stations on every 50 s: agv1 catches up
    with agv0 and waits: on a station without lanes, queued on a segment with them."""
    lay = ring("usage", 6)
    run = FakeRun(lay, ["r0", "r1"], park_after=1e9, lanes=lanes)
    for k in range(400):
        decisions = []
        if k % 50 == 0:
            decisions = [Reroute(a.id, tuple(f"r{(int(a.at[1]) + j) % 6}" for j in (1, 2, 3)))
                         for a in run.fleet.agvs if a.at]  # fmt: skip
        run.step(decisions)
    return lay, run


def test_a_wait_queued_in_a_lane_is_for_a_station_but_on_none():
    """agv1 is sent onto r2, where agv0 picks a packet up (10 s) and then stays: it queues
    on r1 -> r2 and waits there, for r2, but on no station, until agv0 drives on."""
    run = FakeRun(ring("usage", 6, types={"r2": 'type="pick"', "r5": 'type="drop"'}),
                  ["r2", "r0"], park_after=1e9)  # fmt: skip
    run.book.create(Demand(0.0, "r2", "r5", 1), 0.0)
    run.step([PickUp("agv0", "t0"), Reroute("agv1", ("r1", "r2"))])
    for _ in range(20):
        run.step()
    assert run.fleet.agvs[0].load == "t0" and run.fleet.agvs[1].queued
    run.step([Reroute("agv0", ("r3",))])
    for _ in range(20):
        run.step()
    assert run.at() == ["r3", "r2"]
    stations = run.fleet.usage.tables(run.time)["stations"]
    assert run.fleet.monitor.state_seconds["waiting"] > 0
    assert stations.waiting_at_s.sum() == 0 and stations.waited_for_s.sum() > 0


def test_time_on_stations_and_passes_add_up():
    lay, run = _leapfrog(lanes=False)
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
