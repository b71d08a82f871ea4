"""Fleet invariants in real SUMO runs, checked from SUMO's own positions each step."""

import math
from pathlib import Path

import pytest
from helpers import SPUR_AND_CORRIDOR, make_scenario
from invariants import BODY, check_invariants, recording

from agvsumo.controllers import registry
from agvsumo.layout import read_layout
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"


@pytest.fixture
def recorded():
    """Every step's vehicle positions, read from SUMO directly (not through the fleet)."""
    with recording() as steps:
        yield steps


@pytest.mark.parametrize("controller", sorted(registry()))
def test_warehouse_keeps_every_invariant(recorded, controller):
    result = run(RunConfig(WAREHOUSE, controller=controller, duration=2400, seed=3))
    assert result.status == "ok"
    check_invariants(recorded, read_layout(ROOT / "networks" / "warehouse.xml"), 14)
    m = result.measures
    assert m["collisions"] == 0 and m["shared_station_steps"] == 0 and m["head_on_steps"] == 0
    assert m["transports_done"] > 10
    # every AGV moved: nobody is stuck at its start
    odo = result.events[result.events.kind == "odometer"].value
    assert (odo > 0).all()


@pytest.mark.parametrize("seed", [0, 1])
@pytest.mark.parametrize("controller", sorted(registry()))
def test_spur_and_corridor_keep_every_invariant(tmp_path, recorded, seed, controller):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=3)
    settings = (("creation_rate", "0.003"),)
    result = run(RunConfig(cfg, controller=controller, duration=1800, seed=seed, settings=settings))
    check_invariants(recorded, load_scenario(cfg).layout, 3)
    assert result.measures["transports_done"] >= 3
    assert result.status == "ok"  # the dead-end spur and the corridor lock nothing up


def test_agvs_use_the_bidirectional_parts(tmp_path):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    result = run(RunConfig(cfg, duration=1800, seed=0, settings=(("creation_rate", "0.003"),)))
    picks = result.events[result.events.kind == "pickup"].station
    assert {"y", "m"} <= set(picks)  # y at the dead end, m inside the corridor


def test_idle_agvs_go_to_park_stations(tmp_path, recorded):
    cfg = make_scenario(tmp_path, SPUR_AND_CORRIDOR, agvs=2)
    settings = cfg.with_name("spur.agvsumo.toml")
    settings.write_text(settings.read_text().replace('start = ["a", "c"]', 'start = ["b", "e"]'))
    assert 'start = ["b", "e"]' in settings.read_text()
    result = run(RunConfig(cfg, duration=300, settings=(("creation_rate", "0"),)))
    assert result.status == "ok"
    parked = result.events[result.events.kind == "park"]
    assert sorted(parked.agv) == ["agv0", "agv1"]
    _, last, _ = recorded[-1]
    ends = sorted(edge.split("__")[1] for edge, _ in last.values())
    assert set(ends) <= {"a", "c", "k"} and len(set(ends)) == 2


def test_dwell_time_is_spent_at_pick_and_drop():
    result = run(RunConfig(WAREHOUSE, duration=1800, seed=1, settings=(("dwell", "25"),)))
    ev = result.events.set_index(["transport", "kind"]).time
    done = result.events[result.events.kind == "dropped"].transport
    assert len(done)
    for t in done:
        assert ev[t, "picked"] - ev[t, "pickup"] == pytest.approx(25)
        assert ev[t, "dropped"] - ev[t, "drop"] == pytest.approx(25)


def test_coverage_counts_as_a_fresh_count_each_step():
    """The fleet keeps shared stations and head-on meetings up to date as AGVs move; that
    must say what counting every AGV afresh says. Head-on: the two directions of a two-way
    segment driven at once by fronts not at their direction's end."""
    import random

    from agvsumo.fleet import Coverage

    two_way = frozenset({("a", "b"), ("b", "a")})
    edges = [("a", "b"), ("b", "a"), ("b", "c"), ("c", "a")]
    rng = random.Random(3)
    cov = Coverage(two_way)
    covers = [((), ()) for _ in range(4)]
    seen_shared = seen_head_on = seen_ends = False
    for _ in range(3000):
        i = rng.randrange(4)
        u, v = rng.choice(edges)
        new = (((u, v), rng.random() < 0.4), tuple(rng.sample([v, u], rng.randrange(3))))
        cov.move(covers[i], new)
        covers[i] = new
        stations = [s for _, ss in covers for s in ss]
        driving = {e for (e, at_end), _ in (c for c in covers if c[0]) if not at_end}
        ends = {e for (e, at_end), _ in (c for c in covers if c[0]) if at_end}
        shared = len(stations) != len(set(stations))
        head_on = any((v, u) in driving for u, v in driving if (u, v) in two_way)
        assert (cov.shared, cov.head_on) == (shared, head_on)
        seen_shared |= shared
        seen_head_on |= head_on
        seen_ends |= not head_on and any((v, u) in ends | driving for u, v in ends)
    assert seen_shared and seen_head_on and seen_ends


def test_positions_and_stations_of_the_views(monkeypatch):
    """``Fleet.positions`` (all AGVs at once, as the channel and each view's ``xy`` read
    them) must be each AGV's front worked out one by one from its path and SUMO's offset,
    exactly, every step, and lie where SUMO has the vehicle; each view's ``station`` and
    last committed direction must be what the AGV's path says."""
    from agvsumo.fleet import Fleet

    seen = []
    original = Fleet.view
    layout = read_layout(ROOT / "networks" / "warehouse.xml")
    st, length = layout.stations, {(u, v): seg.length for u, v, seg in layout.directions()}

    def front(agv):
        (u, v), d = agv.path[0], length[agv.path[0]]
        frac = min(1.0, (agv.state.offset if agv.state else d) / d)
        return [st[u].x + frac * (st[v].x - st[u].x), st[u].y + frac * (st[v].y - st[u].y)]

    def view(self, step, step_length):
        v = original(self, step, step_length)
        xy = self.positions()
        assert xy.tolist() == [front(agv) for agv in self.agvs]
        assert [list(a.xy) for a in v.agvs] == xy.tolist()
        assert v.positions() is xy and not xy.flags.writeable
        assert [a.station for a in v.agvs] == [
            agv.path[0][1] if agv.standing else None for agv in self.agvs
        ]
        assert [(a.committed_from, a.committed) for a in v.agvs] == [a.path[-1] for a in self.agvs]
        sumo_xy = [self.sumo.api.vehicle.getPosition(a.id) for a in v.agvs]
        seen.append(max(math.dist(p, q) for p, q in zip(xy.tolist(), sumo_xy, strict=True)))
        return v

    monkeypatch.setattr(Fleet, "view", view)
    result = run(RunConfig(WAREHOUSE, controller="field", duration=600, seed=2))
    assert result.status == "ok" and len(seen) == 600
    assert max(seen) < BODY  # SUMO shortens lanes at junctions by up to a metre
