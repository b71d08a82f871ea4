"""The traffic rules in real SUMO runs on layouts that are not the shipped ones.

* Regression layouts (``tests/data/traffic``): layouts and fleets on which an earlier version
  of the rules stalled, each run with every controller.
* A property: hypothesis draws random valid layouts (one or two one-way rings, two-way
  ring segments, cross aisles one-way or two-way, dead-end spurs of 1-4 stations, some
  branching, single-station spurs off one-way aisles, corridors, blocks), a fleet from one
  AGV up to the layout's capacity and a controller; one simulated hour must end without a
  stall (below the capacity, without a livelock either: see docs/running.md on what the
  capacity promises) and with no collision, shared station, head-on meeting or teleport,
  checked from SUMO's own positions every step. CI runs ``AGVSUMO_EXAMPLES`` draws (default
  12, the same ones every time); ``python tools/benchmarks/stress_traffic.py`` runs thousands.
"""

import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from invariants import check_invariants, recording

from agvsumo.controllers import registry
from agvsumo.layout import read_layout, write_layout
from agvsumo.layout.generate import random_layout
from agvsumo.layout.topology import Topology
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.convert import convert_layout

DATA = Path(__file__).resolve().parents[1] / "data" / "traffic"
CONTROLLERS = sorted(registry())
BAD = ("collisions", "shared_station_steps", "head_on_steps", "teleports")

# layout, fleet, what stalled there before it was mended
REGRESSIONS = [
    ("loops", 6, "two-station spurs: an AGV on the spur's inner station, another on its outer"),
    ("random3", 4, "a same-direction block entered at a station, not by a member direction"),
    ("random3", 11, "a full ring whose only free stations lay in a block"),
    ("random7", 4, "queues: waiters behind a waiter that could not go"),
    ("random25", 4, "a region's mouth inside a block its would-be entrant held"),
    ("random34", 6, "a waiter's readiness ignored same-direction blocks"),
    ("random35", 4, "AGV index 0 taken for 'no holder'"),
    ("random1", 9, "a ring behind a one-way block filled up (now: its capacity)"),
    ("random12", 15, "pushing an AGV out of a block through the station the pusher entered"),
    ("random145", 14, "a same-direction block treated as a place nobody else may stop"),
    ("random4", 42, "56 stations at capacity"),
]


def simulate(layout, n_agvs, controller, duration, seed, tmp: Path, settings=()):
    tmp.mkdir(parents=True, exist_ok=True)
    src = tmp / f"{layout.name}.xml"
    write_layout(layout, src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=n_agvs)
    with recording() as steps:
        result = run(RunConfig(cfg, controller=controller, agvs=n_agvs, duration=duration,
                               seed=seed, settings=settings))  # fmt: skip
    return result, steps


def assert_safe_and_live(result, steps, layout, n_agvs):
    assert result.status == "ok", result.events[result.events.kind == "deadlock"].tail(3)
    for k in BAD:
        assert result.measures[k] == 0, k
    check_invariants(steps, layout, n_agvs)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "agvs", "why"), REGRESSIONS, ids=[f"{n}-{a}" for n, a, _ in
                                                                     REGRESSIONS])  # fmt: skip
def test_regression_layouts_run_an_hour_without_a_stall(name, agvs, why, tmp_path):
    """Below the capacity the run must also make progress (no livelock); at the capacity
    the rules promise no lasting deadlock, not progress (docs/running.md), so the hour is
    run to its end whatever gets done (no progress timeout)."""
    layout = read_layout(DATA / f"{name}.xml")
    capacity = Topology(layout).capacity
    assert agvs <= capacity
    settings = (("progress_timeout", "1e9"),) if agvs == capacity else ()
    for k, controller in enumerate(CONTROLLERS):
        result, steps = simulate(layout, agvs, controller, 3600, k, tmp_path / controller,
                                 settings)  # fmt: skip
        assert_safe_and_live(result, steps, layout, agvs)


@st.composite
def scenarios(draw):
    layout = random_layout(lambda lo, hi: draw(st.integers(lo, hi)), "drawn")
    agvs = draw(st.integers(1, Topology(layout).capacity))
    return layout, agvs, draw(st.sampled_from(CONTROLLERS)), draw(st.integers(0, 9))


@pytest.mark.slow
@settings(max_examples=int(os.environ.get("AGVSUMO_EXAMPLES", "12")), deadline=None,
          derandomize=True, database=None, suppress_health_check=list(HealthCheck))  # fmt: skip
@given(scenarios())
def test_random_layouts_and_fleets_never_stall(scenario):
    layout, agvs, controller, seed = scenario
    full = agvs == Topology(layout).capacity  # (progress is not promised there)
    settings = (("progress_timeout", "1e9"),) if full else ()
    with tempfile.TemporaryDirectory(prefix="agvsumo-prop-") as tmp:
        result, steps = simulate(layout, agvs, controller, 3600, seed, Path(tmp), settings)
    assert_safe_and_live(result, steps, layout, agvs)
