"""The traffic rules without SUMO: topology (zones, regions, capacity), reservations, and
the fleet's rules on a fake driver that drives exactly what the fleet authorises."""

import dataclasses

import networkx as nx
import pytest
from fake_driver import FakeRun
from layouts import ring

from agvsumo.errors import AgvsumoError
from agvsumo.fleet.agv import Agv
from agvsumo.fleet.reservations import Reservations
from agvsumo.layout import parse_layout
from agvsumo.layout.topology import Topology
from agvsumo.profiles import PROFILES
from agvsumo.world.transports import Demand
from agvsumo.world.view import Append, PickUp, Reroute

# a one-way ring with a two-station dead-end spur r1 <-> p <-> d (both segments two-way)
SPUR2 = ring("spur2", 4, types={"r0": 'type="park"'}, extra=(
    '<station id="p" x="8" y="-6" type="pick"/><station id="d" x="8" y="-12" type="drop"/>'
    '<segment from="r1" to="p" bidirectional="true"/>'
    '<segment from="p" to="d" bidirectional="true"/>'))  # fmt: skip
# a one-way aisle (ring of 6) with a single-station spur r2 <-> s
AISLE = ring("aisle", 6, extra=(
    '<station id="s" x="16" y="-5" type="pick drop"/>'
    '<segment from="r2" to="s" bidirectional="true"/>'))  # fmt: skip
# a tree: a - b - c, all two-way
TREE = parse_layout(
    '<layout name="tree"><station id="a" x="0" y="0" type="pick"/>'
    '<station id="b" x="8" y="0"/><station id="c" x="16" y="0" type="drop"/>'
    '<segment from="a" to="b" bidirectional="true"/>'
    '<segment from="b" to="c" bidirectional="true"/></layout>'
)


def test_regions_chains_and_units():
    t = Topology(SPUR2)
    (region,) = t.regions
    assert region.stations == {"p", "d"} and region.mouth == "r1"
    assert ("r1", "p") in region.directions and ("p", "r1") in region.directions
    assert t.core == {"r0", "r1", "r2", "r3"}
    assert len(t.units) == 5 and t.unit_of["p"] == t.unit_of["d"]
    assert t.capacity == 4  # every unit but one: no trap smaller than the whole layout
    a = Topology(AISLE)
    assert [r.stations for r in a.regions] == [{"s"}] and a.regions[0].mouth == "r2"
    # a ring with a two-way segment in it: a chain without inner stations
    c = Topology(ring("c", 5, bidi=(1,)))
    (chain,) = c.zones.values()
    assert chain.kind == "chain" and chain.stations == set() and len(chain.directions) == 2
    assert c.capacity == 4


def test_a_tree_takes_one_agv():
    t = Topology(TREE)
    assert len(t.core) == 1 and t.capacity == 1
    with pytest.raises(AgvsumoError, match=r"2 AGVs are more than .* at most 1"):
        t.check_capacity(2)


def test_a_block_driven_one_way_makes_a_smaller_trap():
    """Two rings meet at r0: r0 -> r1 -> r2 -> r3 -> r0 and r0 -> q1 -> q2 -> q3 -> r0. A
    single-vehicle block over r0 and q1: its AGV, once on q1, can only go on to q2. The
    block, q2 and q3 are then a trap of three units: filled, none can move (r0, the way
    out, is inside the block). The capacity drops from 6 to 2."""
    lay = ring("two", 4, extra=(
        '<station id="q1" x="0" y="-8"/><station id="q2" x="8" y="-8"/>'
        '<station id="q3" x="8" y="-16"/>'
        '<segment from="r0" to="q1"/><segment from="q1" to="q2"/><segment from="q2" to="q3"/>'
        '<segment from="q3" to="r0"/>'))  # fmt: skip
    free = Topology(lay)
    assert free.capacity == len(lay.stations) - 1 == 6
    blocked = Topology(parse_layout(
        lay_xml(lay).replace("</layout>",
                             '<block id="B" type="single-vehicle"><member station="r0"/>'
                             '<member station="q1"/></block></layout>')))  # fmt: skip
    assert len(blocked.units) == 6
    assert blocked.trap == 3 and blocked.capacity == 2


def lay_xml(layout):
    from agvsumo.layout import layout_to_xml

    return layout_to_xml(layout).decode()


def test_start_stations_keep_one_agv_per_zone():
    t = Topology(SPUR2)
    assert t.start_stations(["p", "d", "r0", "r2"], 3) == ["p", "r0", "r2"]
    with pytest.raises(AgvsumoError, match="'p' and 'd' are both in region:0"):
        t.check_fleet(["p", "d"])


# ------------------------------------------------------------ reservations


def agvs(n, station="r0"):
    return [Agv(f"agv{i}", i, [("x", station)]) for i in range(n)]


def test_first_come_first_served_but_not_behind_a_waiter_that_cannot_go():
    t = Topology(AISLE)
    fleet = agvs(3)
    res = Reservations(t, fleet)
    a, b, c = fleet
    res.acquire(c, ["r4"])
    res.enqueue(a, ("r3", "r4"), 1.0, {})  # a waits for r3 and r4 (held by c)
    assert res.blocker(b, ("r3",), 2.0, {}) is None  # a cannot go anyway: b may take r3
    res.dequeue(a)
    res.enqueue(a, ("r3",), 1.0, {})  # a could go: b waits behind it
    assert res.blocker(b, ("r3",), 2.0, {}) == a.index


def test_an_agv_moved_aside_for_a_waiter_lets_it_go_first():
    """A deadlock's mover is moved off what the waiter needs; its body still holds some of
    that while it leaves, and its controller may send it straight back: it must not take
    it again before the waiter has it (else the same deadlock comes back, again and
    again). Its move aside itself is not held up."""
    t = Topology(AISLE)
    fleet = agvs(2)
    res = Reservations(t, fleet)
    mover, waiter = fleet
    res.acquire(mover, ["r3"])  # its body, leaving
    mover.gave_way = (waiter.index, frozenset({"r3"}), frozenset({"r4", "r5"}))
    res.enqueue(waiter, ("r3",), 1.0, {})
    assert res.blocker(mover, ("r4",), 2.0, {}) is None  # the way aside
    assert res.blocker(mover, ("r3",), 2.0, {}) == waiter.index  # back: after the waiter
    assert res.blocker(waiter, ("r3",), 2.0, {}) == mover.index  # (held by its body)
    res.release(mover, "r3")
    res.enqueue(mover, ("r3",), 0.5, {})  # even queued before it, the mover lets it go
    assert res.blocker(waiter, ("r3",), 2.0, {}) is None
    res.dequeue(mover)
    res.dequeue(waiter)  # the waiter got it (or wants it no more): the mover asks as usual
    assert res.blocker(mover, ("r3",), 3.0, {}) is None and mover.gave_way is None


def test_same_direction_block_admits_one_way_only():
    lay = parse_layout(lay_xml(ring("sd", 6, bidi=(1, 2))).replace(
        "</layout>", '<block id="S" type="same-direction"><member from="r1" to="r2"/>'
        '<member from="r2" to="r3"/><member from="r3" to="r2"/><member from="r2" to="r1"/>'
        "</block></layout>"))  # fmt: skip
    t = Topology(lay)
    senses = t.zones["block:S"].senses
    assert senses["r1", "r2"] == senses["r2", "r3"] != senses["r3", "r2"] == senses["r2", "r1"]
    fleet = agvs(3)
    res = Reservations(t, fleet)
    east, west = senses["r1", "r2"], senses["r3", "r2"]
    res.acquire(fleet[0], ["block:S"], {"block:S": east})
    assert res.blocker(fleet[1], ("block:S",), 0.0, {"block:S": west}) == 0
    assert res.blocker(fleet[2], ("block:S",), 0.0, {"block:S": east}) is None
    res.stand(fleet[0])  # standing inside: it drives no way now
    assert res.blocker(fleet[1], ("block:S",), 0.0, {"block:S": west}) is None


# ------------------------------------------------------------ the fleet's rules


def inside(run, stations):
    """The AGVs whose front is on a station of ``stations`` or on a segment into one."""
    ends = {vid: st.edge.split("__") for vid, st in run.driver.vehicles(0).items()}
    return [vid for vid, (u, v) in ends.items() if u in stations or v in stations]


@pytest.mark.parametrize("park_after", [10.0, float(PROFILES["report"]["park_after"])])
def test_a_dead_end_region_is_held_whole_and_entered_from_before_its_mouth(park_after):
    """Also under the report profile, where idle AGVs never park: they still make way.
    (With ``stacks`` off: a stack holds several, tests/fleet/test_stacks.py.)"""
    run = FakeRun(SPUR2, ["d", "r3"], park_after=park_after, stacks=False)
    run.step([Reroute("agv1", ("r0", "r1", "p"))])
    for _ in range(60):
        run.step()
        a0, a1 = run.fleet.agvs
        assert len(set(inside(run, {"p", "d"}))) <= 1
        if "region:0" in a0.held:
            assert a1.at != "r1" and "r1" not in a1.held  # it waits before the mouth
    assert run.fleet.agvs[1].at == "p"  # agv0 made way (it was idle), agv1 got in
    assert run.events("make_way") and not run.events("deadlock")


def test_an_agv_never_waits_on_the_mouth_of_a_held_region():
    """The field method decides one station at a time: agv1 stands on r2, the spur's
    mouth, and only then asks for the spur s, which idle agv0 holds. It does not wait
    there (agv0's only way out): it yields, driving on."""
    run = FakeRun(AISLE, ["s", "r0"], park_after=1e9)
    run.step([Reroute("agv1", ("r1", "r2"))])
    for _ in range(30):
        run.step()
    assert run.at() == ["s", "r2"]
    run.step([Append("agv1", ("s",))])
    assert run.events("yield")[-1][2] == "agv1"
    for _ in range(20):
        run.step()
    assert run.fleet.agvs[1].at == "r3" and run.at()[0] == "s"
    assert not run.events("deadlock")


def test_a_swap_on_a_two_way_segment_is_broken():
    """agv0 on r1 wants r2, agv1 on r2 wants r1 (the two-way segment r1 <-> r2): a cycle,
    broken by moving one of them on; the other then gets where it wanted."""
    lay = ring("swap", 6, bidi=(1,))
    run = FakeRun(lay, ["r1", "r2"], park_after=1e9)
    run.step([Reroute("agv0", ("r2",)), Reroute("agv1", ("r1",))])
    for _ in range(60):
        run.step()
        assert not run.fleet.monitor.coverage.head_on
    assert run.events("deadlock") and run.events("detour")
    a0, a1 = run.at()
    assert a0 == "r2" or a1 == "r1"
    assert run.fleet.status == "ok"


def test_a_ring_one_short_of_full_keeps_moving():
    lay = ring("full", 6)
    run = FakeRun(lay, ["r0", "r1", "r2", "r3", "r4"], park_after=1e9)
    assert run.fleet.topology.capacity == 5
    for k in range(200):
        decisions = [Reroute(a.id, (f"r{(int(a.at[1]) + 1) % 6}",))
                     for a in run.fleet.agvs if a.at and not a.plan and k % 3 == 0]  # fmt: skip
        run.step(decisions)
        assert run.fleet.monitor.coverage.shared is False
    assert all(run.driver.odometer(a.id) > 30 for a in run.fleet.agvs)
    assert run.fleet.status == "ok"


def test_a_single_vehicle_block_holds_one_agv():
    lay = parse_layout(lay_xml(ring("blk", 6)).replace(
        "</layout>", '<block id="B" type="single-vehicle"><member station="r2"/>'
        '<member station="r3"/><member from="r2" to="r3"/></block></layout>'))  # fmt: skip
    run = FakeRun(lay, ["r0", "r1"], park_after=1e9)
    run.step([Reroute("agv0", ("r1", "r2", "r3", "r4")), Reroute("agv1", ("r2", "r3", "r4"))])
    seen = 0
    for _ in range(80):
        run.step()
        holders = [a.id for a in run.fleet.agvs if "block:B" in a.held]
        assert len(holders) <= 1
        seen += bool(holders)
    assert seen > 10 and run.at()[0] == "r4"  # agv1 got there first and made way


def test_the_monitor_counts_states_as_the_classifier_says():
    """``Monitor.count_states`` writes ``state_of`` and ``is_busy`` out for speed: for any
    mix of AGV fields it must count what they say, and call ready exactly the idle ones."""
    import random
    from collections import Counter

    from agvsumo.fleet.agv import is_busy, is_idle, state_of
    from agvsumo.fleet.monitor import Monitor

    rng = random.Random(5)
    for _ in range(300):
        fleet = agvs(rng.randrange(1, 12))
        for a in fleet:
            a.standing = rng.random() < 0.6
            a.plan = ["r1"] if rng.random() < 0.4 else []
            a.task = rng.choice([None, None, "pick", "drop", "wait-drop"])
            a.load = rng.choice([None, "t1"])
            a.assigned = rng.choice([None, None, "t2"])
        m = Monitor(frozenset())
        ready = m.count_states(fleet, 2.0)
        want = Counter(state_of(a) for a in fleet)
        assert {k: v / 2.0 for k, v in m.state_seconds.items()} == {
            k: float(want[k]) for k in m.state_seconds
        }
        assert m.busy_seconds == 2.0 * sum(is_busy(a) for a in fleet)
        assert ready == tuple(a.index for a in fleet if is_idle(a))


def test_following_a_cruising_agv_is_what_progress_does():
    """``Motion.sync`` follows an AGV that only cruised along its segment (``cruising``)
    with ``cruise``, a shortcut of ``progress``: both must leave the same fields."""
    import copy
    import random

    from agvsumo.fleet.motion import cruise, cruising
    from agvsumo.sumo.driver import VehicleState

    run = FakeRun(AISLE, ["r0"])
    motion = run.fleet.motion
    rng = random.Random(2)
    seen = 0
    for _ in range(400):
        agv = Agv("agv0", 0, [("r0", "r1"), ("r1", "r2"), ("r2", "r3")][: rng.randrange(1, 4)])
        agv.standing = False
        agv.tail = [] if rng.random() < 0.7 else ["r0"]
        agv.last_offset = rng.choice([0.0, 2.0, 3.0])
        length = motion.length[agv.path[0]]
        old = VehicleState("r0__r1", agv.last_offset, False, 1.0)
        offset = rng.choice([agv.last_offset, 3.0, length])
        st = VehicleState(rng.choice(["r0__r1", "r1__r2"]), offset, False, rng.random())
        if not cruising(agv, old, st):
            continue
        seen += 1
        a, b = copy.deepcopy(agv), copy.deepcopy(agv)
        motion.progress(a, st, 5.0)
        cruise(b, st, 5.0)
        assert dataclasses.asdict(a) == dataclasses.asdict(b)
    assert seen > 50


# a one-way ring with a three-station dead-end spur r1 <-> s1 <-> s2 <-> s3, parks on it
SPUR3 = ring("spur3", 6, types={"r4": 'type="park"'}, extra=(
    '<station id="s1" x="8" y="-6" type="park"/><station id="s2" x="8" y="-12" type="park"/>'
    '<station id="s3" x="8" y="-18" type="pick drop"/>'
    '<segment from="r1" to="s1" bidirectional="true"/>'
    '<segment from="s1" to="s2" bidirectional="true"/>'
    '<segment from="s2" to="s3" bidirectional="true"/>'))  # fmt: skip


def test_an_idle_agv_in_a_region_another_needs_leaves_it():
    """agv0 stands parked deep in the spur; agv1 must get to s3 at its end. Stepping aside
    inside the spur (to s1 or s3) helps nobody, and the parks s1 and s2 are not free while
    agv1 is in the spur: agv0 leaves the spur and parks on the ring, agv1 gets to s3."""
    run = FakeRun(SPUR3, ["s2", "r5"], park_after=5.0)
    run.step([Reroute("agv1", ("r0", "r1", "s1", "s2", "s3"))])
    arrived = None
    for k in range(150):
        run.step()
        assert len(set(inside(run, {"s1", "s2", "s3"}))) <= 1
        if arrived is None and run.at()[1] == "s3":
            arrived = k
    assert arrived is not None and arrived < 100 and run.at()[0] == "r4"
    assert run.fleet.status == "ok" and not run.events("deadlock")


# a one-way ring r0..r4 with a two-station dead-end spur r1 <-> p <-> d
SPUR5 = ring("spur5", 5, types={"r0": 'type="park"'}, extra=(
    '<station id="p" x="8" y="-6" type="pick"/><station id="d" x="8" y="-12" type="drop"/>'
    '<segment from="r1" to="p" bidirectional="true"/>'
    '<segment from="p" to="d" bidirectional="true"/>'))  # fmt: skip


def test_a_cycle_is_broken_off_the_whole_need_before_the_part_held():
    """A full one-way ring r0..r4 with a two-station spur at r1: agv0 on the mouth r1 wants
    on to r2, agv1 on r0 wants into the spur (mouth and spur together), the others follow
    round the ring: a cycle. Moving agv0 back into the spur is the cheapest move off what
    agv1 needs of it (r1), but lands in the spur agv1 needs too: agv1 still could not go,
    and the cycle would close again as soon as agv0 heads out. Moving agv1 off all that
    agv4 behind it needs (r0: onto the mouth, pushing agv0 into the spur) lets agv4 go.
    Without lanes: with them the ring's AGVs queue on its segments and meet no cycle."""
    run = FakeRun(SPUR5, ["r1", "r0", "r2", "r3", "r4"], park_after=1e9, lanes=False)
    assert run.fleet.topology.capacity == 5
    plans = {"agv0": ("r2",), "agv1": ("r1", "p", "d"), "agv2": ("r3",), "agv3": ("r4",),
             "agv4": ("r0",)}  # fmt: skip
    run.step([Reroute(a, p) for a, p in plans.items()])
    assert len(run.events("deadlock")) == 1
    assert [e[2:5] for e in run.events("detour")] == [("agv1", None, "r1"), ("agv0", None, "p")]
    reached = []
    for _ in range(40):
        run.step()
        reached.append(run.at()[4])
    assert "r0" in reached and run.fleet.status == "ok"


# two one-way rings joined by a two-way chain l0 <-> c1 <-> c2 <-> r0
LINKED = parse_layout(
    '<layout name="linked">'
    + "".join(f'<station id="l{k}" x="{-8 * k}" y="{8 * (k % 2)}"/>' for k in range(4))
    + "".join(f'<station id="r{k}" x="{24 + 8 * k}" y="{8 * (k % 2)}"/>' for k in range(4))
    + '<station id="c1" x="8" y="0" type="pick"/><station id="c2" x="16" y="0" type="drop"/>'
    + "".join(f'<segment from="l{k}" to="l{(k + 1) % 4}"/>' for k in range(4))
    + "".join(f'<segment from="r{k}" to="r{(k + 1) % 4}"/>' for k in range(4))
    + '<segment from="l0" to="c1" bidirectional="true"/>'
    '<segment from="c1" to="c2" bidirectional="true"/>'
    '<segment from="c2" to="r0" bidirectional="true"/></layout>'
)


def test_an_agv_moved_aside_that_is_sent_straight_back_lets_the_waiter_go_first():
    """agv0 in the chain wants r0, where agv1 waits to enter the chain for the left ring
    (the right ring is full, so agv1 cannot step aside): agv0 is moved back out to l0. Its
    controller sends it back into the chain while it is still on its way out (a peer plans
    again whenever its plan runs out): that plan waits for agv1, which gets through the
    chain first, and then agv0 gets to r0."""
    run = FakeRun(LINKED, ["c2", "r0", "r1", "r2", "r3"], park_after=1e9)
    run.step([Reroute("agv0", ("r0",)), Reroute("agv1", ("c2", "c1", "l0", "l1"))])
    ends = {"agv0": "r0", "agv1": "l1"}
    arrived = {}
    for k in range(120):
        decisions = []
        for a in run.fleet.agvs[:2]:
            end = a.path[-1][1]
            if not a.plan and a.id not in arrived and end != ends[a.id]:
                route = nx.shortest_path(LINKED.graph, end, ends[a.id])[1:]
                decisions.append(Reroute(a.id, tuple(route)))
            if a.at == ends[a.id]:
                arrived.setdefault(a.id, k)
        run.step(decisions)
    assert run.events("detour") or run.events("yield")
    assert set(arrived) == {"agv0", "agv1"} and arrived["agv1"] < arrived["agv0"]
    assert run.fleet.status == "ok"


def test_a_move_to_break_a_cycle_is_taken_whatever_its_controller_plans_after_it():
    """As in the test before the last: agv1 is moved onto the spur's mouth r1 (agv0 pushed
    into the spur) so that agv4 gets r0. Its controller at once plans on into the spur,
    which agv0 holds; asked together with the mouth, that would keep agv1 on r0 for as
    long as agv0 is inside. The move is asked for alone: agv1 leaves r0 for agv4. (Without
    lanes, as there.)"""
    run = FakeRun(SPUR5, ["r1", "r0", "r2", "r3", "r4"], park_after=1e9, lanes=False)
    plans = {"agv0": ("r2",), "agv1": ("r1", "p", "d"), "agv2": ("r3",), "agv3": ("r4",),
             "agv4": ("r0",)}  # fmt: skip
    run.step([Reroute(a, p) for a, p in plans.items()])
    assert [e[2] for e in run.events("detour")] == ["agv1", "agv0"]
    run.step([Append("agv1", ("p", "d"))])  # its plan was the move to r1
    reached = []
    for _ in range(40):
        run.step()
        reached.append(run.at()[4])
    assert "r0" in reached and run.fleet.status == "ok"


# a one-way ring a -> b -> c -> d -> a, crossed by a two-way street a <-> m <-> c (a
# one-track chain with the inner station m)
CROSSED = parse_layout(
    '<layout name="crossed"><station id="a" x="0" y="0"/><station id="b" x="16" y="0"/>'
    '<station id="c" x="16" y="16" type="pick"/><station id="d" x="0" y="16" type="park"/>'
    '<station id="m" x="8" y="8" type="drop"/>'
    '<segment from="a" to="b"/><segment from="b" to="c"/><segment from="c" to="d"/>'
    '<segment from="d" to="a"/><segment from="a" to="m" bidirectional="true"/>'
    '<segment from="m" to="c" bidirectional="true"/></layout>'
)


def test_a_one_track_chain_is_entered_with_the_station_it_is_left_by():
    """agv0 on a wants through the chain a - m - c; agv1 picks a packet up on c, the far
    end. agv0 does not drive in to m and wait there for c (where an AGV wanting into the
    chain the other way would be its only way out): it asks for m, c and the chain
    together and waits on a until agv1 has gone. A plan that ends inside the chain (at m)
    asks only for that."""
    run = FakeRun(CROSSED, ["a", "c"], park_after=1e9)
    motion, agv0 = run.fleet.motion, run.fleet.agvs[0]
    assert motion.needs(agv0, "a", ["m", "c", "d"])[0] == ["m", "c"]
    assert motion.needs(agv0, "a", ["m"])[0] == ["m"]
    run.book.create(Demand(0.0, "c", "m", 1), 0.0)
    run.step([PickUp("agv1", "t0"), Reroute("agv0", ("m", "c", "d"))])
    for _ in range(8):
        run.step()
        assert agv0.at == "a" and "m" not in agv0.held and agv0.blocked_by == 1
    run.step([Reroute("agv1", ("d",))])
    for _ in range(40):
        run.step()
    assert agv0.at == "d" or agv0.path[-1][1] == "d"
    assert run.fleet.status == "ok" and not run.fleet.monitor.coverage.head_on


def test_of_two_agvs_that_must_let_each_other_by_the_one_with_less_right_of_way_moves():
    """Loaded beats assigned beats free; among equals the one whose work began first."""
    from agvsumo.fleet.agv import right_of_way

    loaded, assigned, free = (Agv(f"agv{i}", i, [("a", "b")]) for i in range(3))
    loaded.load, assigned.assigned = "t1", "t2"
    assert right_of_way(loaded) > right_of_way(assigned) > right_of_way(free)
    early, late = Agv("agv3", 3, [("a", "b")]), Agv("agv4", 4, [("a", "b")])
    early.load = late.load = "t3"
    early.work_since, late.work_since = 10.0, 50.0
    assert right_of_way(early) > right_of_way(late)


# a one-way loop p -> q, q <-> m <-> e (a one-track chain with the inner station m),
# e -> f -> p, and a dead-end region e <-> t1 <-> t2 whose mouth is e, the chain's far end
CHAIN_TO_MOUTH = parse_layout(
    '<layout name="chain-to-mouth"><station id="p" x="0" y="0" type="park"/>'
    '<station id="q" x="16" y="0"/><station id="m" x="32" y="0"/>'
    '<station id="e" x="48" y="0"/><station id="f" x="24" y="16" type="pick"/>'
    '<station id="t1" x="64" y="0"/><station id="t2" x="80" y="0" type="drop"/>'
    '<segment from="p" to="q"/><segment from="q" to="m" bidirectional="true"/>'
    '<segment from="m" to="e" bidirectional="true"/><segment from="e" to="f"/>'
    '<segment from="f" to="p"/><segment from="e" to="t1" bidirectional="true"/>'
    '<segment from="t1" to="t2" bidirectional="true"/></layout>'
)


@pytest.mark.parametrize("stacks", [False, True])
def test_a_chain_left_by_a_regions_mouth_is_taken_with_the_region(stacks):
    """agv0 on p plans q, m, e, t1: the step onto q is taken with the chain in front of it
    (never wait in front of a zone) and the chain with e, the station it is left by; e
    is the region's mouth and the plan goes on into the region, so the region and t1 come
    too (a stack: the whole way down, t1 and t2): the AGV waits on p until it may go in,
    not on e in the way of the region's AGV going out."""
    run = FakeRun(CHAIN_TO_MOUTH, ["p"], park_after=1e9, stacks=stacks)
    motion, agv0 = run.fleet.motion, run.fleet.agvs[0]
    (region,) = run.fleet.topology.regions
    steps, _, need, _ = motion.needs(agv0, "p", ["q", "m", "e", "t1", "t2"])
    if stacks:
        assert steps == ["q", "m", "e", "t1", "t2"] and region.id not in need
    else:
        assert steps == ["q", "m", "e", "t1"] and region.id in need
    # a plan that ends on the mouth asks for no more than the chain and its far end
    assert motion.needs(agv0, "p", ["q", "m", "e"])[0] == ["q", "m", "e"]
