"""The report's measures on a scripted event log, against values computed by hand."""

import math

import pandas as pd
import pytest
from helpers import SPUR_AND_CORRIDOR

from agvsumo.layout import parse_layout
from agvsumo.layout.distances import Distances
from agvsumo.sim.metrics import RunInfo, measures, wait_by_pick, wait_by_priority
from agvsumo.world.recorder import EVENT_COLUMNS

DIST = Distances(parse_layout(SPUR_AND_CORRIDOR))
DIAG = math.hypot(12, 12)
N = math.nan

EVENTS = pd.DataFrame(
    [
        (0.0, "trip", "agv0", None, "a", 0.0),
        (0.0, "trip", "agv1", None, "b", 0.0),
        (10.0, "created", None, "t0", "y", 3.0),
        (10.0, "considered", "agv0", "t0", None, N),
        (10.0, "assigned", "agv0", "t0", None, N),
        (15.0, "considered", "agv1", "t1", None, N),
        (16.0, "considered", "agv1", "t0", None, N),
        (18.0, "considered", "agv1", "t1", None, N),
        (20.0, "created", None, "t1", "m", 8.0),
        (30.0, "created", None, "t2", "y", 5.0),  # never picked up
        (50.0, "pickup", "agv0", "t0", "y", 60.0),
        (60.0, "picked", "agv0", "t0", "y", N),
        (79.0, "considered", "agv1", None, None, N),
        (80.0, "assigned", "agv1", "t1", None, N),
        (80.0, "pickup", "agv1", "t1", "m", 30.0),
        (90.0, "dropped", "agv0", "t0", "d", N),
        (90.0, "trip", "agv0", None, "d", 95.0),
        (100.0, "odometer", "agv0", None, None, 100.0),
        (100.0, "odometer", "agv1", None, None, 50.0),
    ],
    columns=EVENT_COLUMNS,
)
times = list(range(1, 101))
waiting = [0 if t < 10 else 1 if t < 20 else 2 if t < 50 else 1 if t < 80 else 0 for t in times]
SAMPLES = pd.DataFrame(
    {
        "time": times,
        "waiting": waiting,
        "transmissions": [5 * t for t in times],
        "receptions": times,
    }
)
INFO = RunInfo(
    100.0,
    1.0,
    2,
    {"idle": 50.0, "moving": 100.0, "waiting": 20.0, "dwelling": 30.0},
    busy_seconds=120.0,
)


@pytest.fixture(scope="module")
def m():
    return measures(EVENTS, SAMPLES, INFO, DIST)


def test_wait_and_waiting(m):
    assert m["wait_s"] == pytest.approx((40 + 60) / 2)
    assert m["wait_steps"] == pytest.approx(50)
    assert m["waiting"] == pytest.approx((10 * 1 + 30 * 2 + 30 * 1) / 100)


def test_distance_ratio(m):
    # agv0 from a to y: 60 m driven, 56 m shortest; agv1 from b to m: 30 m over 24 + diag
    assert m["distance_ratio"] == pytest.approx((60 / 56 + 30 / (24 + DIAG)) / 2)


def test_considered(m):
    # agv0 considered t0 only; agv1 t1, t0, t1 again and nothing: two distinct
    assert m["considered"] == pytest.approx(1.5)


@pytest.mark.parametrize("end", [100.0, 90.0])  # a run to its end, one cut short at 90 s
def test_wait_over_all_transports_counts_the_open_ones_so_far(end):
    """t0 waits 10 -> 50 and t1 20 -> 80 (picked); t2, created at 30, is still waiting when
    the run ends, and counts with its wait so far. ``wait_s`` leaves it out."""
    info = RunInfo(end, 0.5, 2, INFO.state_seconds, INFO.busy_seconds)
    out = measures(EVENTS, SAMPLES, info, DIST)
    assert out["wait_all_s"] == pytest.approx((40 + 60 + (end - 30)) / 3)
    assert out["wait_all_steps"] == pytest.approx(out["wait_all_s"] / 0.5)
    assert out["wait_s"] == pytest.approx((40 + 60) / 2)
    assert out["transports_open_at_end"] == 1


def test_idle_busy_distance_throughput(m):
    assert m["idle_pct"] == pytest.approx(25.0)
    assert m["busy_pct"] == pytest.approx(60.0)
    assert m["distance_m"] == 150 and m["distance_per_transport_m"] == 150
    assert m["throughput_per_100s"] == pytest.approx(1.0)
    assert m["throughput_per_hour"] == pytest.approx(36.0)
    assert m["transports_created"] == 3 and m["transports_picked"] == 2
    assert m["transports_done"] == 1


def test_messages_transmitted_and_received_are_kept_apart(m):
    """The samples count 5 transmissions and 1 reception per second (cumulative): e.g. a
    broadcast nobody hears is a transmission and no reception."""
    assert m["transmissions"] == 500 and m["receptions"] == 100
    assert m["transmissions_per_100s"] == pytest.approx(500.0)
    assert m["transmissions_per_100_steps"] == pytest.approx(500.0)
    assert m["receptions_per_100s"] == pytest.approx(100.0)
    assert m["receptions_per_100_steps"] == pytest.approx(100.0)
    half = measures(EVENTS, SAMPLES, RunInfo(100.0, 0.5, 2, INFO.state_seconds, 120.0), DIST)
    assert half["receptions_per_100_steps"] == pytest.approx(50.0)  # 200 steps of 0.5 s


def test_wait_tables():
    by_pick = wait_by_pick(EVENTS).set_index("pick")
    assert by_pick.loc["y", "wait_s"] == 40 and by_pick.loc["m", "wait_s"] == 60
    by_prio = wait_by_priority(EVENTS).set_index("priority")
    assert by_prio.loc[3, "normalised_wait"] == pytest.approx(40 / 60)
    assert by_prio.loc[8, "normalised_wait"] == pytest.approx(1.0)


def test_empty_run_gives_nan_not_errors():
    empty = EVENTS[EVENTS.kind == "trip"]
    out = measures(empty, SAMPLES.iloc[:0], INFO, DIST)
    assert math.isnan(out["wait_s"]) and out["transports_done"] == 0
    assert math.isnan(out["wait_all_s"]) and out["transports_open_at_end"] == 0
    assert out["transmissions"] == 0 and out["receptions"] == 0
    assert math.isnan(out["distance_per_transport_m"])


def _cycles(times, agvs="agv0 agv1", stations="a b", work=()):
    rows = [(t, "deadlock", agvs, None, stations, N) for t in times]
    rows += [(t, kind, agv, "t9", "a", N) for t, kind, agv in work]
    rows.append((0.0, "deadlock", None, None, "teleport", N))  # not a cycle
    return pd.DataFrame(sorted(rows, key=lambda r: r[0]), columns=EVENT_COLUMNS)


def test_a_deadlock_back_ten_times_with_no_work_between_is_a_livelock():
    from agvsumo.sim.metrics import livelocks

    ten = [100.0 + 20 * k for k in range(10)]
    assert livelocks(_cycles(ten)) == 1
    assert livelocks(_cycles(ten[:9])) == 0
    # a member's drop between the 5th and the 6th: five and five in a row, no live-lock
    assert livelocks(_cycles(ten, work=[(185.0, "dropped", "agv1")])) == 0
    # work by an AGV outside the cycle does not count; work at the 10th counts as before it
    assert livelocks(_cycles(ten, work=[(185.0, "dropped", "agv7")])) == 1
    assert livelocks(_cycles(ten, work=[(280.0, "picked", "agv0")])) == 0
    # the same AGVs at other stations are another cycle
    other = _cycles(ten[:5], stations="c d")
    assert livelocks(pd.concat([_cycles(ten[:5]), other])) == 0


def _yields(times, agv="agv3", station="r4", work=()):
    rows = [(t, "yield", agv, None, station, N) for t in times]
    rows += [(t, kind, who, "t9", "a", N) for t, kind, who in work]
    return pd.DataFrame(sorted(rows, key=lambda r: r[0]), columns=EVENT_COLUMNS)


def test_an_agv_yielding_at_one_station_ten_times_with_no_work_between_is_a_livelock():
    from agvsumo.sim.metrics import livelocks

    ten = [50.0 + 30 * k for k in range(10)]
    assert livelocks(_yields(ten)) == 1
    assert livelocks(_yields(ten[:9])) == 0
    # its own pick-up between the 4th and the 5th breaks the loop; another AGV's does not
    assert livelocks(_yields(ten, work=[(150.0, "picked", "agv3")])) == 0
    assert livelocks(_yields(ten, work=[(150.0, "picked", "agv1")])) == 1
    # at two stations by turns: two places, neither ten times
    split = pd.concat([_yields(ten[::2]), _yields(ten[1::2], station="r5")])
    assert livelocks(split) == 0
    # two AGVs in one loop, each ten times at its own station: two
    both = pd.concat([_yields(ten), _yields(ten, agv="agv4", station="r5")])
    assert livelocks(both) == 2
