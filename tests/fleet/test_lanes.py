"""Lanes: AGVs queued one behind the other on one-way segments (agvsumo/fleet/lanes.py),
on the fake driver (car following, nothing else) and in SUMO."""

from itertools import pairwise

from fake_driver import GAP, FakeRun
from helpers import ROOT
from layouts import ring

from agvsumo.fleet.lanes import Lanes, lane_slots
from agvsumo.layout import parse_layout
from agvsumo.layout.topology import Topology
from agvsumo.sim.loop import RunConfig, run
from agvsumo.world.transports import Demand
from agvsumo.world.view import PickUp, Reroute

# a one-way ring of eight stations 8 m apart; r3 picks, r6 drops
RING8 = ring("ring8", 8, types={"r3": 'type="pick"', "r6": 'type="drop"'})


def _fronts(run, edge):
    return sorted(v["offset"] for v in run.driver.veh.values() if v["route"][v["k"]] == edge)


def test_lanes_are_one_way_segments_into_no_zone():
    lay = parse_layout(
        '<layout name="mixed"><station id="a" x="0" y="0"/><station id="b" x="8" y="0"/>'
        '<station id="c" x="8" y="8"/><station id="d" x="0" y="8"/>'
        '<station id="s" x="-6" y="0" type="pick drop"/><station id="e" x="2" y="0"/>'
        '<segment from="a" to="e"/><segment from="e" to="b"/><segment from="b" to="c"/>'
        '<segment from="c" to="d" bidirectional="true"/><segment from="d" to="a"/>'
        '<segment from="a" to="s" bidirectional="true"/></layout>'
    )
    topo = Topology(lay)
    length = {(u, v): seg.length for u, v, seg in lay.directions()}
    lanes = Lanes(topo, length, 1.5)
    # two-way c <-> d and the spur a <-> s (a region) are no lanes; a -> e is too short
    assert lanes.slots == {("e", "b"): lane_slots(6.0, 1.5), ("b", "c"): 4, ("d", "a"): 4}
    assert Lanes(None, length, 1.5).slots == {}


def test_agvs_queue_behind_a_busy_station_in_the_order_they_came():
    """agv0 picks up at r3 and stays; agv1..agv3, sent to r3 one after the other, take
    places on r2 -> r3 behind each other instead of waiting on r2 and r1; they never come
    closer than a body and a gap, never share a station, and pass r3 head first once agv0
    drives on."""
    run = FakeRun(RING8, ["r3", "r2", "r1", "r0"], park_after=1e9)
    run.book.create(Demand(0.0, "r3", "r6", 1), 0.0)
    plans = {"agv1": ("r3",), "agv2": ("r2", "r3"), "agv3": ("r1", "r2", "r3")}
    run.step([PickUp("agv0", "t0"), *(Reroute(a, p) for a, p in plans.items())])
    seen_queue = 0
    for _ in range(12):
        run.step()
        fronts = _fronts(run, "r2__r3")
        assert all(b - a >= GAP - 1e-9 for a, b in pairwise(fronts))
        queued = run.fleet.lanes.queue.get(("r2", "r3"), [])
        assert len(queued) <= run.fleet.lanes.slots[("r2", "r3")]
        seen_queue = max(seen_queue, len(queued))
        assert not run.fleet.monitor.coverage.shared
    assert seen_queue == 3 and run.fleet.agvs[0].load == "t0"  # (picked, stays put)
    assert run.fleet.lanes.queue[("r2", "r3")] == [1, 2, 3]  # in the order they came
    # agv0 drives on with its packet; the queue follows it through r3, head first: only
    # its head ever leaves it
    run.step([Reroute("agv0", ("r4", "r5", "r6"))])
    for _ in range(60):
        queue = run.fleet.lanes.queue.get(("r2", "r3"), [])
        assert queue == [1, 2, 3][3 - len(queue) :]
        run.step([Reroute(a.id, ("r4",)) for a in run.fleet.agvs[1:]
                  if a.at == "r3" and not a.plan])  # fmt: skip
        assert not run.fleet.monitor.coverage.shared
    assert not run.fleet.lanes.queue.get(("r2", "r3")) and run.fleet.status == "ok"


def test_a_full_lane_makes_the_next_agv_wait_where_it_is():
    """A 8 m lane holds four; the fifth AGV sent onto it waits on the station before."""
    lay = ring("long", 8, types={"r7": 'type="pick"', "r0": 'type="drop"'})
    run = FakeRun(lay, ["r7", "r6", "r5", "r4", "r3", "r2"], park_after=1e9)
    run.book.create(Demand(0.0, "r7", "r0", 1), 0.0)
    sends = [Reroute(f"agv{k}", tuple(f"r{j}" for j in range(8 - k, 8))) for k in range(1, 6)]
    run.step([PickUp("agv0", "t0"), *sends])
    for _ in range(40):
        run.step()
    lanes = run.fleet.lanes
    assert lanes.slots[("r6", "r7")] == 4 and len(lanes.queue[("r6", "r7")]) == 4
    last = run.fleet.agvs[5]
    assert not last.queued and last.at == "r6" and last.blocked_by is not None


def test_the_report_profile_has_no_lanes():
    from agvsumo.profiles import PROFILES

    assert PROFILES["report"]["lanes"] == "false"


def test_lanes_carry_the_warehouse_at_half_its_capacity():
    """The shipped warehouse, 112 AGVs (half the capacity), demand that keeps every AGV
    busy, 20 minutes: with lanes the fleet delivers several times what it does with one
    AGV per segment, where its long column segments carry one AGV each at a time and the
    whole loop jams; either way nothing collides, shares a station or meets head on."""
    done = {}
    for lanes in ("true", "false"):
        r = run(RunConfig(ROOT / "scenarios" / "warehouse.sumocfg", controller="central",
                          agvs=112, duration=1200, seed=1,
                          settings=(("creation_rate", "0.01"), ("lanes", lanes))))  # fmt: skip
        m = r.measures
        assert r.status == "ok"
        assert m["collisions"] == m["shared_station_steps"] == m["head_on_steps"] == 0
        done[lanes] = m["transports_done"]
    assert done["true"] > 3 * done["false"] > 0, done
