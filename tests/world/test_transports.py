import numpy as np
import pytest
from helpers import SPUR_AND_CORRIDOR

from agvsumo.errors import ScenarioError
from agvsumo.layout import parse_layout
from agvsumo.world.transports import (
    RandomDemand,
    ReplayDemand,
    Transport,
    TransportBook,
    grown_priority,
    read_demand,
    write_demand,
)

LAYOUT = parse_layout(SPUR_AND_CORRIDOR)  # picks m and y, drops d and x


def test_priority_holds_for_t_then_grows_every_half_t():
    T = 200.0
    assert [grown_priority(3, a, T) for a in (0, 199.9, 200, 299.9, 300, 400, 500)] == [
        3,
        3,
        4,
        4,
        5,
        6,
        7,
    ]
    assert grown_priority(9, 10_000, T) == 10  # capped at 10
    assert grown_priority(10, 0, T) == 10


@pytest.mark.parametrize("dt", [1.0, 0.25])
def test_creation_rate_is_per_second_whatever_the_step(dt):
    rate, horizon = 0.01, 20_000.0
    demand = RandomDemand(LAYOUT, rate, np.random.default_rng(3))
    steps = int(horizon / dt)
    count = sum(len(demand.due(i * dt, dt, set)) for i in range(steps))
    expected = rate * horizon * len(LAYOUT.picks)  # 400 (picks never busy here)
    assert abs(count - expected) < 4 * expected**0.5


def test_no_new_transport_where_one_waits():
    demand = RandomDemand(LAYOUT, 100.0, np.random.default_rng(0))  # p ~ 1 each step
    made = demand.due(0.0, 1.0, lambda: {"m"})
    assert [d.pick for d in made] == ["y"]
    assert all(1 <= d.priority <= 10 and d.drop in LAYOUT.drops for d in made)


def test_replay_round_trip(tmp_path):
    ts = [Transport("t0", "y", "d", 4, 12.5), Transport("t1", "m", "x", 10, 30.0)]
    path = tmp_path / "demand.csv"
    write_demand(ts, path)
    rows = read_demand(LAYOUT, path)
    assert [(r.time, r.pick, r.drop, r.priority) for r in rows] == [
        (12.5, "y", "d", 4),
        (30.0, "m", "x", 10),
    ]
    replay = ReplayDemand(LAYOUT, path)
    assert replay.due(10.0, 1.0, set) == []
    assert [d.pick for d in replay.due(13.0, 1.0, lambda: {"y"})] == ["y"]  # ignores busy
    assert [d.pick for d in replay.due(99.0, 1.0, set)] == ["m"]


@pytest.mark.parametrize(
    "body, needle",
    [
        ("time,pick,drop,priority\n5,zz,d,3\n", "'zz' is not a pick location"),
        ("time,pick,drop,priority\n5,y,m,3\n", "'m' is not a drop location"),
        ("time,pick,drop,priority\n5,y,d,11\n", "priority 11"),
        ("time,pick,drop,priority\nsoon,y,d,3\n", "'soon'"),
        ("time,pick,drop,priority\n9,y,d,3\n5,y,d,3\n", "before the previous"),
        ("when,where\n1,2\n", "header"),
    ],
)
def test_replay_errors_name_file_and_line(tmp_path, body, needle):
    path = tmp_path / "bad.csv"
    path.write_text(body)
    with pytest.raises(ScenarioError) as info:
        read_demand(LAYOUT, path)
    assert needle in str(info.value) and str(path) in str(info.value)


def test_packets_leave_drop_locations_with_the_deletion_probability():
    book = TransportBook(LAYOUT, 100.0, 0.5, np.random.default_rng(1))
    removed = 0
    for _ in range(2000):
        book.dropped_packets["d"] = "t0"
        removed += len(book.remove_packets())
    assert 900 < removed < 1100
