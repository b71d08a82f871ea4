"""Dead-end regions of more than one station as stacks (``stacks``, the default): several
AGVs inside, last in, first out; a way deeper in is granted whole
(agvsumo.layout.topology.Topology.stacked, agvsumo.fleet.stacks)."""

import pytest
from fake_driver import FakeRun
from layouts import ring

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.deadlock import Escapes
from agvsumo.fleet.reservations import Reservations
from agvsumo.layout.topology import REGION, Topology
from agvsumo.world.transports import Demand
from agvsumo.world.view import Assign, Reroute

# a one-way ring r0..r5 with a three-station dead-end spur r1 <-> s1 <-> s2 <-> s3
SPUR = ring("stack", 6, types={"r4": 'type="park"'}, extra=(
    '<station id="s1" x="8" y="-6" type="pick"/><station id="s2" x="8" y="-12" type="drop"/>'
    '<station id="s3" x="8" y="-18" type="pick drop"/>'
    '<segment from="r1" to="s1" bidirectional="true"/>'
    '<segment from="s1" to="s2" bidirectional="true"/>'
    '<segment from="s2" to="s3" bidirectional="true"/>'))  # fmt: skip
SPUR_STATIONS = {"s1", "s2", "s3"}


def inside(run) -> set[str]:
    """The AGVs standing in the spur or driving one of its segments."""
    out = set()
    for vid, st in run.driver.vehicles(0).items():
        u, v = st.edge.split("__")
        if u in SPUR_STATIONS or v in SPUR_STATIONS:
            out.add(vid)
    return out


def test_a_stack_is_no_zone_its_stations_are_units_and_the_capacity_stays():
    whole = Topology(SPUR)
    stacked = whole.stacked()
    assert [z.kind for z in whole.zones.values()] == [REGION]
    assert not stacked.zones and not stacked.enters and not stacked.station_zones
    assert stacked.depth == {"s1": 1, "s2": 2, "s3": 3} and not whole.depth
    assert len(stacked.units) == len(whole.units) + 2
    assert stacked.capacity == whole.capacity
    assert stacked.regions == whole.regions  # (rule 1 still knows the mouth)
    one = ring("one", 6, extra='<station id="s" x="8" y="-6" type="pick"/>'
                               '<segment from="r1" to="s" bidirectional="true"/>')  # fmt: skip
    assert Topology(one).stacked().zones == Topology(one).zones  # one station: a region


def test_a_way_down_is_asked_for_whole_from_before_the_mouth():
    run = FakeRun(SPUR, ["s2", "r0"], park_after=1e9)
    motion, agv1 = run.fleet.motion, run.fleet.agvs[1]
    t = run.book.create(Demand(0.0, "s1", "r3", 1), 0.0)
    run.fleet.agvs[0].assigned = t.id  # (busy: an idle one would make way)
    steps, _, need, _ = motion.needs(agv1, "r0", ["r1", "s1", "s2", "s3", "s2"])
    assert steps == ["r1", "s1", "s2", "s3"] == list(need)  # on down, not back up
    assert motion.needs(agv1, "s3", ["s2", "s1", "r1"])[0] == ["s2"]  # up: one at a time
    # agv0 stands on s2: agv1, sent to s3, waits before the mouth r1, never in the spur
    run.step([Reroute("agv1", ("r1", "s1", "s2", "s3"))])
    for _ in range(30):
        run.step()
        assert run.at()[1] in ("r0", None) and "agv1" not in inside(run)
    assert run.fleet.agvs[1].blocked_by == 0


@pytest.mark.parametrize("stacks", [True, False])
def test_two_agvs_share_a_stack_last_in_first_out(stacks):
    """agv0 goes down to s3, then agv1, assigned a transport to pick up at s1, to s1; agv0
    is sent out, agv1 too once at s1. With stacks both are inside at once and the last in
    goes out first, agv0 behind it; without, agv1 waits before the mouth until agv0
    (idle) has made way. Either way nobody meets head
    on, shares a station or deadlocks, and both get out."""
    run = FakeRun(SPUR, ["r0", "r5"], park_after=1e9, stacks=stacks)
    agv0, agv1 = run.fleet.agvs
    run.step([Reroute("agv0", ("r1", "s1", "s2", "s3"))])
    out0, out1 = Reroute("agv0", ("s2", "s1", "r1", "r2")), Reroute("agv1", ("r1", "r2", "r3"))
    most, left, phase = 0, [], 0
    for k in range(300):
        decisions = []
        if phase == 0 and agv0.at == "s3":  # agv1 is to pick up at s1, above agv0
            t = run.book.create(Demand(k, "s1", "r3", 1), float(k))
            decisions = [Assign("agv1", t.id), Reroute("agv1", ("r0", "r1", "s1"))]
            phase, since = 1, k
        elif phase == 1 and agv1.at == "s1":  # both are sent out at once
            decisions, phase = [out0, out1] if agv0.at == "s3" else [out1], 3
        elif phase == 1 and k - since >= 80:  # agv1 waits for the spur: agv0 goes out
            decisions, phase = [out0] if agv0.at == "s3" else [], 2  # (or made way)
        elif phase == 2 and agv1.at == "s1":
            decisions, phase = [out1], 3
        before = inside(run)
        run.step(decisions)
        now = inside(run)
        left += sorted(before - now)
        most = max(most, len(now))
        assert not run.fleet.monitor.coverage.head_on
        assert run.fleet.monitor.coverage.shared is False
    assert phase == 3 and not inside(run) and len(left) == 2
    assert not run.events("deadlock") and run.fleet.status == "ok"
    if stacks:
        assert most == 2 and left == ["agv1", "agv0"]
    else:
        assert most == 1 and left == ["agv0", "agv1"]


def test_no_agv_goes_down_over_one_below_unless_its_work_is_above_it():
    """agv0 stands on s3. agv1, with no work in the spur, may not go down to s1 (it would
    stand in agv0's way out with nowhere it has to be); given a pick-up at s1 it may, and
    at s2 too; a pick-up at s3, under agv0, it may not: it waits for agv0, which it
    then names with every station at and below s1 among what it waits for."""
    run = FakeRun(SPUR, ["s3", "r0"], park_after=1e9)
    motion, (agv0, agv1) = run.fleet.motion, run.fleet.agvs
    agv0.assigned = run.book.create(Demand(0.0, "s3", "r3", 1), 0.0).id
    down = [("r0", "r1"), ("r1", "s1")]
    assert motion.stacks.below(agv1, down, ("r1", "s1")) == (0, ("r1", "s1", "s2", "s3"))
    for pick, free in (("s1", True), ("s2", True), ("s3", False)):
        agv1.assigned = run.book.create(Demand(0.0, pick, "r3", 1), 0.0).id
        assert (motion.stacks.below(agv1, down, ("r1", "s1"))[0] is None) is free
    assert motion.stacks.below(agv1, [("r0", "r1")], ("r1",)) == (None, ("r1",))  # not down


def test_a_move_into_a_stack_that_leaves_the_waiter_waiting_is_futile():
    """agv0 on s1 wants out past agv2 (on r1, the mouth); agv2 wants s1 and s2, and agv1
    holds s2. Moving agv0 down lets agv2 have s1 but not s2: in vain. With s2 free it is
    not; nor is a move that ends outside every stack."""
    topo = Topology(SPUR).stacked()
    agvs = [Agv(f"agv{i}", i, [("r0", "r1")]) for i in range(3)]
    res = Reservations(topo, agvs)
    for agv, station in zip(agvs, ("s1", "s2", "r1"), strict=True):
        res.acquire(agv, [station])
    escapes = Escapes(agvs, res, topo, {s: sorted(SPUR.graph.successors(s)) for s in SPUR.stations})
    agvs[2].blocked_at = ("s1", "s2")
    assert escapes.futile([(agvs[0], ["s3"])], agvs[2])
    res.release(agvs[1], "s2")
    assert not escapes.futile([(agvs[0], ["s3"])], agvs[2])
    res.acquire(agvs[1], ["s2"])
    assert not escapes.futile([(agvs[0], ["r2"])], agvs[2])
