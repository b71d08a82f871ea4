"""The peers' charging rules (controllers/charging.py): by hand on hand-built views, then
whole runs of eight hours in which no AGV runs flat."""

import dataclasses
from pathlib import Path
from types import MappingProxyType

import pytest

from agvsumo.comms import Channel, Message
from agvsumo.controllers.charging import RESERVE_PCT, ChargeRules
from agvsumo.controllers.field import FieldController
from agvsumo.controllers.field_charging import (
    PREFIX,
    charger_fields,
    charger_weight,
    is_charger,
)
from agvsumo.controllers.field_steps import FieldParams, TransportField, calculated_field
from agvsumo.errors import AgvsumoError
from agvsumo.layout import parse_layout
from agvsumo.layout.distances import Distances
from agvsumo.sim.loop import RunConfig, run
from agvsumo.world.battery import BatterySettings, chargers_in_use
from agvsumo.world.view import AgvView, Charge, Reroute, TransportView, View

ROOT = Path(__file__).resolve().parents[2]

# a one-way ring a b c d e f of 10 m segments; c and f charge stations, b a pick, e a drop
RING = parse_layout("""<layout name="ring">
  <station id="a" x="0" y="0"/><station id="b" x="10" y="0" type="pick"/>
  <station id="c" x="20" y="0" type="charge"/><station id="d" x="20" y="10"/>
  <station id="e" x="10" y="10" type="drop"/><station id="f" x="0" y="10" type="charge"/>
  <segment from="a" to="b"/><segment from="b" to="c"/><segment from="c" to="d"/>
  <segment from="d" to="e"/><segment from="e" to="f"/><segment from="f" to="a"/>
</layout>""")
DIST = Distances(RING)
BATTERY = BatterySettings(capacity_kwh=0.1, base_w=36.0, dwell_w=36.0, empty_wh_per_m=0.1,
                          loaded_wh_per_m=0.2)  # fmt: skip


def agv(i, station, soc, task=None, plan=()) -> AgvView:
    s = RING.stations[station]
    return AgvView(f"agv{i}", i, station, ("f", "a"), 0.0, s.x, s.y, "idle", None, None,
                   station, "f", 0.0, tuple(plan), task, False, False, soc)  # fmt: skip


def view(agvs, battery=BATTERY, transports=(), time=1.0, dwell=10.0, speed=1.0) -> View:
    ready = tuple(a.index for a in agvs if a.station and not a.plan and a.task is None)
    ts = MappingProxyType({t.id: t for t in transports})
    return View(time, int(time), 1.0, tuple(agvs), ts, RING, DIST, frozenset(), ready, None,
                battery, dwell, speed)  # fmt: skip


@pytest.mark.parametrize("dwell, speed", [(10.0, 1.0), (40.0, 1.0), (10.0, 0.5)])
def test_a_trip_is_affordable_with_its_reserve_left(dwell, speed):
    """The estimate takes the run's dwell and the AGVs' top speed from the view (it had
    10 s and 1 m/s written in, whatever --set dwell said)."""
    rules = ChargeRules(RING, DIST)
    # from a: 10 m empty to b, 30 m loaded to e, 10 m empty on to f (the nearest charger)
    seconds = (20 + 30) / speed + 2 * dwell
    wh = 0.1 * 20 + 0.2 * 30 + 36.0 * seconds / 3600 + 36.0 * 2 * dwell / 3600
    need_pct = 100 * wh / 100 + RESERVE_PCT
    here = view([], dwell=dwell, speed=speed)
    assert rules.affordable(here, agv(0, "a", need_pct + 0.01), "b", "e")
    assert not rules.affordable(here, agv(0, "a", need_pct - 0.01), "b", "e")
    assert rules.affordable(view([], battery=None), agv(0, "a", None), "b", "e")  # no batteries


def test_low_agvs_go_to_the_nearest_free_charger_and_charge_there():
    rules = ChargeRules(RING, DIST)
    low = [agv(0, "b", 10.0), agv(1, "a", 12.0), agv(2, "d", 14.0), agv(3, "e", 70.0)]
    out = rules.decide(view(low), working=set())
    assert out == [Reroute("agv0", ("c",)), Reroute("agv1", ("b", "c", "d", "e", "f"))]
    assert rules.bound == {"agv0": "c", "agv1": "f"}  # agv2: both chargers taken; agv3 ok
    assert rules.busy(view(low), low[0]) and not rules.busy(view(low), low[3])
    arrived = [agv(0, "c", 10.0), agv(1, "e", 11.0, plan=("f",))]
    assert rules.decide(view(arrived), working=set()) == [Charge("agv0")]
    charged = [agv(0, "c", 96.0), dataclasses.replace(arrived[1], soc=61.0)]
    assert not rules.busy(view(charged), charged[1])  # above good: may take work
    assert rules.decide(view(charged), working={"agv1"}) == []
    assert rules.bound == {}  # agv0 full, agv1 given work


def test_idle_below_good_charges_the_emptiest_first_and_a_flat_one_frees_its_charger():
    rules = ChargeRules(RING, DIST)
    # f is taken (an AGV stands there): one free charger, c, for two idle AGVs below good
    out = rules.decide(view([agv(0, "a", 50.0), agv(1, "d", 30.0), agv(2, "f", 80.0)]),
                       working=set())  # fmt: skip
    assert out == [Reroute("agv1", ("e", "f", "a", "b", "c"))] and rules.bound == {"agv1": "c"}
    rules.decide(view([agv(0, "a", 50.0), agv(1, "e", 0.0, plan=("f",))]), working=set())
    assert rules.bound == {"agv0": "c"}  # agv1 ran flat on its way: c goes to agv0


def test_an_agv_moved_off_its_charger_goes_back_to_it():
    rules = ChargeRules(RING, DIST)
    assert rules.decide(view([agv(0, "b", 10.0)]), working=set()) == [Reroute("agv0", ("c",))]
    # it made way for another AGV and stands on d, nothing planned: back round to c
    out = rules.decide(view([agv(0, "d", 10.5)]), working=set())
    assert out == [Reroute("agv0", ("e", "f", "a", "b", "c"))]


def test_an_agv_at_work_is_not_sent_to_charge():
    rules = ChargeRules(RING, DIST)
    assert rules.decide(view([agv(0, "b", 5.0)]), working={"agv0"}) == []
    assert rules.decide(view([agv(0, "b", 5.0)], battery=None), working=set()) == []


def test_charge_station_fields_by_hand():
    b = BatterySettings(critical_pct=20, good_pct=60)
    assert charger_weight(10, b, 1.0, 20.0) == 0.5 and charger_weight(30, b, 2.0, 20.0) == 12.0
    assert charger_weight(60, b, 1.0, 20.0) == 21.0 and charger_weight(0, b, 1.0, 20.0) == 1e-3
    # from a, by its only direction b: to c 20 m, to f 50 m; hold-position on f itself
    assert charger_fields("a", ["b"], ["c", "f"], 0.5, DIST) == {
        f"{PREFIX}c": {"b": 10.0}, f"{PREFIX}f": {"b": 25.0}}  # fmt: skip
    assert charger_fields("f", ["a"], ["f"], 0.5, DIST) == {f"{PREFIX}f": {None: 0.5}}
    assert is_charger(f"{PREFIX}c") and not is_charger("t1") and not is_charger(None)


def test_a_charge_station_in_the_calculated_field_beats_a_transport_when_low():
    t = TransportField("t1", "e", 10)  # the highest priority, 40 m on by b
    w = charger_weight(5, BATTERY, 1.0, 20.0)  # 5% of a critical 15%: a third
    extra = charger_fields("a", ["b"], ["c"], w, DIST)
    cf = calculated_field("a", None, [t], [], {"t1": 40.0, f"{PREFIX}c": 20.0}, DIST,
                          FieldParams(), extra)  # fmt: skip
    assert cf.choice == ("b", f"{PREFIX}c")
    # step 4 over both sources by b: the charger's 20 m / 3 is the minimum, the transport's
    # 40 m * (1 + 5 / 10) the rest
    fmin = 20.0 / 3
    assert cf.values["b"][0] == pytest.approx(fmin + fmin / (1 + fmin / 60.0))


def test_a_field_agv_weighs_free_chargers_against_work_and_below_critical_only_charges():
    # from a: the lowest-priority transport at d, 30 m (field 30 * (1 + 5 / 1) = 180), the
    # free charger f 50 m (field 50 * w(soc)); c is occupied (silent)
    t1 = TransportView("t1", "d", "e", 1, 1, 0.0, "waiting")
    heard = Message("transport-field", "t1", ("t1", "d", 1))
    free_f = Message("charger-field", f"{PREFIX}f", "f")

    def mit(soc, messages):
        fc = FieldController(RING, DIST, Channel(), {}, None)
        fc.decide(view([agv(0, "a", soc)], transports=[t1]), {"agv0": messages})
        return fc.agents["agv0"].mit

    assert mit(70.0, [heard, free_f]) == "t1"  # above good: no charger counted
    assert mit(40.0, [heard, free_f]) == "t1"  # w = 12.1: 605 against 180
    assert mit(16.0, [heard, free_f]) == f"{PREFIX}f"  # w = 1.44: 72 against 180
    assert mit(40.0, [free_f]) == f"{PREFIX}f"  # nothing else to do
    assert mit(10.0, [heard, free_f]) == f"{PREFIX}f"  # below critical: charge
    # below critical, no charger heard free: it neither works nor heads for an occupied
    # charger (it waits: the fleet parks it)
    assert mit(10.0, [heard]) is None


@pytest.mark.slow
@pytest.mark.parametrize("controller", ["cnet", "greedy", "central", "dyncnet", "field"])
def test_eight_hours_on_the_warehouse_and_nobody_runs_flat(controller):
    result = run(RunConfig(ROOT / "scenarios" / "warehouse.sumocfg", controller=controller,
                           duration=8 * 3600, settings=(("battery", "1"),)))  # fmt: skip
    m = result.measures
    assert result.status == "ok" and m["stranded_agvs"] == 0 and m["min_soc_pct"] > 0
    assert m["charged_kwh"] > 0 and m["charging_pct"] > 0
    charges = result.events[result.events.kind == "charge"]
    assert set(charges.station) <= {"c1", "c2", "c3", "c4", "c5"}  # the charge stations
    assert (charges.value < 60.0).all()  # each went to charge below the good level


@pytest.mark.slow
@pytest.mark.parametrize("controller", ["cnet", "greedy", "central", "dyncnet", "field"])
def test_eight_hours_on_the_plant_and_nobody_runs_flat(controller):
    # field: queues for a charger wait as long as a charge lasts, no stall (it was one)
    result = run(RunConfig(ROOT / "scenarios" / "plant.sumocfg", controller=controller,
                           duration=8 * 3600, settings=(("battery", "1"),)))  # fmt: skip
    assert result.status == "ok" and result.measures["stranded_agvs"] == 0
    assert result.measures["charging_pct"] > 0


def test_battery_chargers_puts_only_the_first_stations_to_use():
    assert chargers_in_use(["c1", "c2", "c3"], BatterySettings(chargers=2)) == ["c1", "c2"]
    assert chargers_in_use(["c1", "c2"], BatterySettings()) == ["c1", "c2"]  # 0: all
    with pytest.raises(AgvsumoError, match="battery_chargers = 3: expected a whole number up"):
        chargers_in_use(["c1", "c2"], BatterySettings(chargers=3))
    for controller in ("cnet", "field"):
        result = run(RunConfig(ROOT / "scenarios" / "warehouse.sumocfg", controller=controller,
                               duration=3600, seed=1, settings=(
                                   ("battery", "1"), ("battery_start_pct", "20"),
                                   ("battery_chargers", "2"))))  # fmt: skip
        charges = result.events[result.events.kind == "charge"]
        assert len(charges) >= 2 and set(charges.station) == {"c1", "c2"}


# a one-way ring whose charge stations c and f lie on the ring itself (AGVs drive through
# them), with a drop siding g: a charging AGV must make way for those passing
THROUGH = """<layout name="through">
  <station id="a" x="0" y="0" type="park"/><station id="b" x="10" y="0" type="pick"/>
  <station id="c" x="20" y="0" type="charge"/><station id="d" x="20" y="10" type="pick"/>
  <station id="e" x="10" y="10" type="drop"/><station id="f" x="0" y="10" type="charge"/>
  <station id="g" x="-10" y="5" type="drop"/>
  <segment from="a" to="b"/><segment from="b" to="c"/><segment from="c" to="d"/>
  <segment from="d" to="e"/><segment from="e" to="f"/><segment from="f" to="a"/>
  <segment from="f" to="g"/><segment from="g" to="a"/>
</layout>"""


@pytest.mark.parametrize("controller", ["field", "cnet", "central"])
def test_chargers_on_the_only_way_round_do_not_stop_the_fleet(controller, tmp_path):
    from agvsumo.layout import read_layout
    from agvsumo.sumo.convert import convert_layout

    src = tmp_path / "through.xml"
    src.write_text(THROUGH)
    _, cfg = convert_layout(read_layout(src), tmp_path / "scenario", agvs=3)
    result = run(RunConfig(cfg, controller=controller, duration=7200, settings=(
        ("battery", "1"), ("battery_start_pct", "25"), ("creation_rate", "0.003"))))  # fmt: skip
    m, events = result.measures, result.events
    assert result.status == "ok" and m["stranded_agvs"] == 0 and m["teleports"] == 0
    assert (events.kind == "charge").sum() >= 2
    # each AGV falls below critical within the two hours and keeps working: the field
    # method's AGVs stood queued behind charging ones before (2 transports in two hours)
    assert m["transports_done"] >= 20


def _cut_charges(result):
    """The state of charge at which each charge ended by a passer ended (a ``charged``
    event at the same time as a ``make_way`` of the same AGV)."""
    ev = result.events
    cut = ev[ev.kind == "charged"].merge(ev[ev.kind == "make_way"], on=["time", "agv"])
    return cut.value_x


def test_below_the_hold_level_a_charging_agv_keeps_its_charger_from_passers(tmp_path):
    from agvsumo.layout import read_layout
    from agvsumo.sumo.convert import convert_layout

    src = tmp_path / "through.xml"
    src.write_text(THROUGH)
    _, cfg = convert_layout(read_layout(src), tmp_path / "scenario", agvs=3)
    base = (("battery", "1"), ("battery_start_pct", "25"), ("creation_rate", "0.003"))
    runs = {hold: run(RunConfig(cfg, controller="central", duration=7200,
                                settings=(*base, ("battery_hold_pct", str(hold)))))
            for hold in (0, 25)}  # fmt: skip
    assert (_cut_charges(runs[0]) < 25).any()  # passers cut charges short below 25% ...
    held = _cut_charges(runs[25])
    assert len(held) >= 10 and (held >= 25).all()  # ... but not with the hold at 25%
    assert all(r.status == "ok" and r.measures["stranded_agvs"] == 0 for r in runs.values())
