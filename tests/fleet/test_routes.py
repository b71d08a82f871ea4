"""Routes that see the fleet's waits (fleet/routes.py) and rerouting round a jam
(fleet/reroute.py), on a square with a short cut: a -> b -> c straight (2 x 5 m), or
a -> d -> e -> c round (3 x 5 m)."""

import math

import pytest

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.reroute import Rerouter
from agvsumo.fleet.routes import TrafficRouter, shortest

SUCC = {"a": ("b", "d"), "b": ("c",), "c": ("a",), "d": ("e",), "e": ("c",)}
LENGTH = {(u, v): 5.0 for u, vs in SUCC.items() for v in vs}


def metres(u, t):
    return LENGTH[(u, t)]


def test_shortest_takes_the_cheapest_way_round_what_it_avoids_within_its_limit():
    assert shortest(SUCC, metres, "a", "c") == ["b", "c"]
    assert shortest(SUCC, metres, "a", "c", avoid={"b"}) == ["d", "e", "c"]
    assert shortest(SUCC, metres, "a", "c", avoid={"b"}, limit=14.0) is None
    assert shortest(SUCC, metres, "a", "c", avoid={"b", "e"}) is None


def _agv(i, at, plan=(), waiting=None, blocked_by=None, blocked_at=()):
    agv = Agv(f"agv{i}", i, [("c", at)] if at == "a" else [("a", at)])
    agv.plan, agv.waiting_since = list(plan), waiting
    agv.blocked_by, agv.blocked_at = blocked_by, tuple(blocked_at)
    return agv


def test_the_router_goes_round_a_station_where_agvs_wait_and_straight_when_none_do():
    still = _agv(0, "b")  # stands on b, waiting for nothing
    agvs = [still]
    router = TrafficRouter(agvs, SUCC, LENGTH, wait_m=20.0)
    assert router.route(0.0, "a", "c") == ["a", "b", "c"]
    still.waiting_since = 0.0  # now it waits there: 10 m + 20 m against 15 m round
    assert router.route(0.0, "a", "c") == ["a", "b", "c"]  # (counted once per time)
    assert router.route(1.0, "a", "c") == ["a", "d", "e", "c"]
    assert TrafficRouter(agvs, SUCC, LENGTH, wait_m=4.0).route(2.0, "a", "c") == ["a", "b", "c"]
    assert router.route(3.0, "c", "c") == ["c"]


@pytest.mark.parametrize("blocker_waits, waited, expected", [
    (True, 30.0, ["d", "e", "c"]),  # a jam, long enough: round it
    (True, 10.0, None),  # not long enough yet
    (False, 30.0, None),  # a queue behind an AGV that works or drives: it moves on
])  # fmt: skip
def test_an_agv_waiting_long_in_a_jam_takes_another_way(blocker_waits, waited, expected):
    mover = _agv(0, "a", plan=["b", "c"], waiting=0.0, blocked_by=1, blocked_at=["b"])
    blocker = _agv(1, "b", plan=["c"], waiting=0.0 if blocker_waits else None)
    rerouter = Rerouter(SUCC, LENGTH, {}, after=20.0)
    got = rerouter.candidates([mover, blocker], waited)
    assert got == ([(mover, expected)] if expected else [])
    if expected:  # not again before another 20 s
        assert rerouter.candidates([mover, blocker], waited + 10.0) == []
        assert rerouter.candidates([mover, blocker], waited + 20.0) == [(mover, expected)]
    assert math.isclose(rerouter._metres(["a", "b", "c"]), 10.0)


def test_no_reroute_where_the_goal_itself_is_what_it_waits_for_or_the_way_is_too_long():
    mover = _agv(0, "a", plan=["b"], waiting=0.0, blocked_by=1, blocked_at=["b"])
    blocker = _agv(1, "b", plan=["c"], waiting=0.0)
    assert Rerouter(SUCC, LENGTH, {}, after=20.0).candidates([mover, blocker], 30.0) == []
    far = {**LENGTH, ("d", "e"): 40.0}  # round: 50 m against 2 x 10 + 20
    mover.plan = ["b", "c"]
    assert Rerouter(SUCC, far, {}, after=20.0).candidates([mover, blocker], 30.0) == []
