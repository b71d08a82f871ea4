"""A request waits for every AGV holding part of it, not only the one its wait-for cycle
follows: breaking a cycle moves the member off what the others wait for too
(agvsumo.fleet.traffic.Traffic._way_out, rank 0)."""

from types import SimpleNamespace

from layouts import ring

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.reservations import Reservations
from agvsumo.fleet.traffic import Traffic
from agvsumo.layout.topology import Topology

RING = ring("ring6", 6)


def fleet_of(holdings: dict[str, tuple[str, ...]], asks: dict[str, tuple[str, ...]]):
    agvs = [Agv(f"agv{i}", i, [("r5", "r0")]) for i in range(len(holdings))]
    res = Reservations(Topology(RING), agvs)
    for agv, held in zip(agvs, holdings.values(), strict=True):
        res.acquire(agv, held)
    for agv in agvs:
        agv.blocked_at = asks.get(agv.id, ())
    return agvs, res


def knot(agvs, res, waiter: int, mover: int, onward=frozenset()):
    traffic = SimpleNamespace(res=res, agvs=agvs, _onward=lambda agv: onward)
    return Traffic._knot(traffic, agvs[waiter], agvs[mover])


def test_every_holder_of_a_request_is_found():
    _, res = fleet_of({"agv0": ("r0",), "agv1": ("r1",), "agv2": ("r2",)}, {})
    assert res.holders(0, ("r1", "r2", "r3")) == {1, 2}
    assert res.holders(1, ("r1", "r3")) == set()  # its own is no obstacle


def test_the_knot_is_what_the_other_holders_wait_for_and_plan_next():
    # agv0 waits for r1 (agv1's: the cycle's member) and r2 (agv2's); agv2 waits for r4
    agvs, res = fleet_of({"agv0": ("r0",), "agv1": ("r1",), "agv2": ("r2",), "agv3": ("r4",)},
                         {"agv0": ("r1", "r2"), "agv2": ("r4", "r5")})  # fmt: skip
    assert knot(agvs, res, 0, 1) == {"r4", "r5"}
    assert knot(agvs, res, 0, 1, onward=frozenset({"r3"})) == {"r3", "r4", "r5"}
    assert knot(agvs, res, 0, 2) == set()  # the mover's own wait is not the knot
    agvs[2].blocked_at = ()  # a holder that waits for nothing adds nothing
    assert knot(agvs, res, 0, 1) == set()
