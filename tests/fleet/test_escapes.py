"""Ways out (:meth:`agvsumo.fleet.deadlock.Escapes.escape`) without SUMO: by hand, and on
random layouts and fleets drawn by hypothesis, what every way out must be."""

from fake_driver import FakeRun
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agvsumo.layout import parse_layout
from agvsumo.layout.generate import random_layout
from agvsumo.layout.topology import Topology

# a one-way ring q0 -> q1 -> q2 -> p, a pocket p whose only way on is back to m (p <-> m),
# m -> q0, and a single-station spur m <-> s
POCKET = parse_layout(
    '<layout name="pocket"><station id="q0" x="0" y="16"/><station id="q1" x="16" y="16"/>'
    '<station id="q2" x="16" y="0"/><station id="p" x="0" y="0" type="drop"/>'
    '<station id="m" x="0" y="8" type="pick"/><station id="s" x="-8" y="8" type="drop"/>'
    '<segment from="q0" to="q1"/><segment from="q1" to="q2"/><segment from="q2" to="p"/>'
    '<segment from="p" to="m" bidirectional="true"/><segment from="m" to="q0"/>'
    '<segment from="m" to="s" bidirectional="true"/></layout>'
)


def test_a_way_out_never_pushes_an_agv_into_a_unit_the_mover_drives_through():
    """agv0 leaves the spur s off its mouth m; both next stations hold an AGV. Pushing
    agv1 out of the pocket p can only take it to m, which agv0 drives through on its way
    to p: the two would meet head on (on random35 such a move was found again and again,
    and a loaded AGV went back and forth between p and m 500 times). The way out pushes
    the AGV on q0 one station on instead, lanes or not (a place in a lane's queue is a
    way out only behind AGVs already queued there, and none is)."""
    for lanes in (False, True):
        run = FakeRun(POCKET, ["s", "p", "q0"], park_after=1e9, lanes=lanes)
        (region,) = run.fleet.topology.regions
        agvs = run.fleet.agvs
        moves = run.fleet.traffic.escapes.escape(agvs[0], frozenset({"m", "s", region.id}))
        assert [(a.id, r) for a, r in moves] == [("agv0", ["m", "q0"]), ("agv2", ["q1"])]


@st.composite
def fleets(draw):
    """A random layout, AGVs on stations of distinct units, a mover and what it must
    get off: its own station and a walk on from it."""
    layout = random_layout(lambda lo, hi: draw(st.integers(lo, hi)), "drawn")
    topo = Topology(layout)
    units = sorted(sorted(u) for u in topo.units)
    n = draw(st.integers(max(1, topo.capacity // 2), topo.capacity))  # dense: pushes
    chosen = draw(st.lists(st.sampled_from(range(len(units))), min_size=n, max_size=n,
                           unique=True))  # fmt: skip
    starts = [units[k][draw(st.integers(0, len(units[k]) - 1))] for k in chosen]
    mover = draw(st.integers(0, n - 1))
    walk = [starts[mover]]  # a waiter's need lies along the way: the mover drives through it
    for _ in range(draw(st.integers(0, 4))):
        walk.append(draw(st.sampled_from(sorted(layout.graph.successors(walk[-1])))))
    return layout, starts, mover, frozenset(walk)


@settings(max_examples=300, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))  # fmt: skip
@given(fleets())
def test_every_way_out_can_be_driven(fleet):
    """The mover ends off ``avoid``; each AGV moved ends in a unit of its own, or queued
    in a lane with room towards a station held by an AGV not moved; and none in a unit
    another one moved drives through on its way from its own unit (they would meet)."""
    layout, starts, mover, avoid = fleet
    run = FakeRun(layout, starts, park_after=1e9)
    escapes, agvs, lanes = run.fleet.traffic.escapes, run.fleet.agvs, run.fleet.lanes
    moves = escapes.escape(agvs[mover], avoid)
    if moves is None:
        return
    unit_of, owner = escapes.unit_of, run.fleet.res.owner
    assert moves[0][0] is agvs[mover] and moves[0][1][-1] not in avoid
    moved = {a.index for a, _ in moves}
    for a, route in moves:
        end = route[-1]
        if owner.get(end, a.index) not in (a.index, *moved):  # queued before it
            assert lanes.room(((route[-2] if len(route) > 1 else a.at), end))
    ends = [unit_of[route[-1]] for _, route in moves]
    assert len(set(ends)) == len(ends)
    for a, route in moves:
        through = {unit_of[s] for s in route[:-1]} - {unit_of[a.at], unit_of[route[-1]]}
        for b, other in moves:
            assert b is a or unit_of[other[-1]] not in through, (a.id, route, b.id, other)


def test_an_agv_pushed_out_of_the_way_lets_the_mover_pass_first():
    """The pocket's way out: agv0 leaves the spur for q0, pushing agv2 on from q0 to q1.
    agv2 then lets agv0 have the stations of its move first: asking for q0 again while
    agv0 still asks for it, it waits for agv0 (its controller sent such an AGV straight
    back and the cycle came back every 9 s on a street mesh)."""
    from agvsumo.fleet.traffic import _pushed_defer

    run = FakeRun(POCKET, ["s", "p", "q0"], park_after=1e9)
    (region,) = run.fleet.topology.regions
    agvs, res = run.fleet.agvs, run.fleet.res
    moves = run.fleet.traffic.escapes.escape(agvs[0], frozenset({"m", "s", region.id}))
    _pushed_defer(moves)
    assert agvs[2].gave_way[0] == 0 and {"m", "q0"} <= agvs[2].gave_way[1]
    agvs[0].request = (("m", "q0"), 0.0)  # agv0 asks for its way on
    assert res.blocker(agvs[2], ("q0",), 1.0, {}) == 0
    agvs[0].request = None  # agv0 has passed: agv2 waits for it no more
    assert res.blocker(agvs[2], ("q0",), 2.0, {}) is None and agvs[2].gave_way is None
