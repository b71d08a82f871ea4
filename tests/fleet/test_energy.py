"""Batteries: the energy accounts by hand, stranding and charging on a fake driver, and
real runs whose accounts balance."""

import math
import shutil
from pathlib import Path

import pandas as pd
import pytest
from fake_driver import FakeRun
from helpers import cli

from agvsumo.errors import AgvsumoError
from agvsumo.fleet.agv import Agv, ControllerError
from agvsumo.fleet.energy import WH, Energy
from agvsumo.layout import parse_layout
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.driver import VehicleState
from agvsumo.world.battery import BatterySettings
from agvsumo.world.view import Charge, Reroute, Stay

ROOT = Path(__file__).resolve().parents[2]
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"

# a one-way ring of four 10 m segments, c a charge station
RING = parse_layout("""<layout name="ring">
  <station id="a" x="0" y="0" type="park"/><station id="b" x="10" y="0" type="pick"/>
  <station id="c" x="10" y="10" type="charge"/><station id="d" x="0" y="10" type="drop"/>
  <segment from="a" to="b"/><segment from="b" to="c"/><segment from="c" to="d"/>
  <segment from="d" to="a"/>
</layout>""")


def agv(i, speed=0.0, load=None, task=None) -> Agv:
    a = Agv(f"agv{i}", i, [("d", "a")])
    a.state = VehicleState("d__a", 10.0, speed == 0.0, speed)
    a.load, a.task = load, task
    return a


def test_one_step_by_hand():
    s = BatterySettings(capacity_kwh=1.0, base_w=36.0, dwell_w=72.0, empty_wh_per_m=0.5,
                        loaded_wh_per_m=1.0, charge_kw=0.36, start_pct=50.0)  # fmt: skip
    e = Energy(s, 4)
    fleet = [agv(0, speed=2.0), agv(1, speed=2.0, load="t1"), agv(2, task="pick"),
             agv(3, task="charge")]  # fmt: skip
    assert e.step(fleet, 10.0) == []
    base = 36.0 * 10 / WH  # 0.1 Wh
    drawn = [base + 0.5 * 20, base + 1.0 * 20, base + 72.0 * 10 / WH, base]
    assert e.used.tolist() == pytest.approx(drawn)
    assert e.charged.tolist() == [0, 0, 0, pytest.approx(360.0 * 10 / WH)]
    assert e.level.tolist() == pytest.approx([500 - d for d in drawn[:3]] + [500 - base + 1.0])
    assert e.charges.tolist() == [0, 0, 0, 1]
    e.step(fleet, 10.0)
    assert e.charges.tolist() == [0, 0, 0, 1]  # still the same charge


def test_an_empty_battery_gives_what_it_has_and_the_accounts_balance():
    s = BatterySettings(capacity_kwh=0.001, base_w=0.0, empty_wh_per_m=0.125, start_pct=100.0)
    e = Energy(s, 2)
    fleet = [agv(0, speed=1.0), agv(1)]
    out = [e.step(fleet, 1.0) for _ in range(12)]
    assert [a.id for a in out[7]] == ["agv0"] and not any(out[8:])  # 1 Wh, 1/8 Wh a step
    assert e.level[0] == 0 and e.used[0] == pytest.approx(1.0) and e.stranded.tolist() == [
        True, False]  # fmt: skip
    assert (e.level == e.start - e.used + e.charged).all()
    assert e.measures(12 / 3600)["stranded_agvs"] == 1
    assert e.measures(12 / 3600)["min_soc_pct"] == 0


def test_charging_stops_at_the_capacity():
    s = BatterySettings(capacity_kwh=0.001, base_w=0.0, charge_kw=3.6, start_pct=50.0)
    e = Energy(s, 1)
    e.step([agv(0, task="charge")], 1.0)  # 1 Wh offered, 0.5 Wh of room
    assert e.level[0] == pytest.approx(1.0) and e.charged[0] == pytest.approx(0.5)


def battery_run(**battery):
    return FakeRun(RING, ["a"], battery=BatterySettings(**battery))


def test_a_stranded_agv_stops_for_good_and_ignores_decisions():
    r = battery_run(capacity_kwh=0.0001, base_w=0.0, empty_wh_per_m=0.01)  # 10 m of driving
    r.step([Reroute("agv0", ("b", "c", "d"))])
    for _ in range(30):
        r.step([Reroute("agv0", ("b", "c", "d", "a"))] if r.fleet.agvs[0].standing else [])
    (event,) = r.events("stranded")
    assert event[2] == "agv0"
    a = r.fleet.agvs[0]
    odo = r.driver.veh["agv0"]["odo"]
    assert a.stranded and not a.plan and odo == pytest.approx(10.0, abs=1.0)  # a step's metre
    r.step([Reroute("agv0", ("c", "d"))])
    assert not a.plan and r.driver.veh["agv0"]["odo"] == odo


def drive_to_c(r):
    r.step([Reroute("agv0", ("b", "c"))])
    for _ in range(40):
        r.step()
        if r.fleet.agvs[0].at == "c" and r.fleet.agvs[0].standing:
            return
    raise AssertionError("did not reach c")


def test_charging_on_a_charge_station_until_full():
    r = battery_run(start_pct=90.0, full_pct=95.0, charge_kw=3.6, base_w=0.0)  # 1 Wh a step
    with pytest.raises(ControllerError, match="no charger"):
        r.fleet.apply([Charge("agv0")])  # it stands on a, a park station
    drive_to_c(r)
    r.step([Charge("agv0")])
    a, e = r.fleet.agvs[0], r.fleet.energy
    assert a.task == "charge" and r.fleet.view(0, 1.0).agvs[0].state == "charging"
    for _ in range(60):
        r.step()
    assert a.task is None and r.events("charged")[0][5] >= 95.0
    assert e.level[0] == pytest.approx(e.start[0] - e.used[0] + e.charged[0])


def test_an_agv_that_begins_to_charge_while_it_waits_waits_no_more():
    """agv0 on the charger c waits for d, where agv1 stands; its controller gives the trip
    up and charges instead. It waits for nothing now: had it still counted as waiting (on
    random35, a charging AGV did so for 300 s), the stall rule would end the run. (Without
    lanes: with them agv0 would take a place on the segment to d instead of waiting on c.)"""
    r = FakeRun(RING, ["c", "d"], battery=BatterySettings(start_pct=20.0), stall_timeout=5.0,
                park_after=1e9, lanes=False)  # fmt: skip
    r.step([Reroute("agv0", ("d",))])
    a = r.fleet.agvs[0]
    assert a.waiting_since is not None or a.plan  # refused d (agv1 may be made to go)
    r.step([Stay("agv0"), Charge("agv0")])
    assert a.task == "charge" and a.waiting_since is None
    for _ in range(20):
        r.step()
    assert r.fleet.status == "ok" and not r.events("deadlock")


def test_a_new_plan_ends_a_charge():
    r = battery_run(start_pct=20.0)
    drive_to_c(r)
    r.step([Charge("agv0")])
    r.step([Reroute("agv0", ("d", "a"))])
    assert r.fleet.agvs[0].task is None and len(r.events("charged")) == 1


def test_a_real_run_balances_its_accounts(tmp_path):
    result = run(RunConfig(WAREHOUSE, controller="cnet", duration=1800, seed=3,
                           settings=(("battery", "1"), ("battery_start_pct", "80"))))  # fmt: skip
    m = result.measures
    n, capacity = m["agvs"], 1000.0
    end = result.samples.soc_mean_pct.iloc[-1] * capacity * n / 100
    assert end == pytest.approx(0.8 * capacity * n - 1000 * m["energy_kwh"] + 1000 * m[
        "charged_kwh"], rel=1e-12)  # fmt: skip
    # no less than the base load and the empty traction energy of the metres driven
    floor = n * 50.0 * 1800 / WH + 0.02 * m["distance_m"]
    ceiling = floor + 0.01 * m["distance_m"] + 150.0 * 1800 * n / WH
    assert floor / 1000 < m["energy_kwh"] < ceiling / 1000
    assert m["stranded_agvs"] == 0 and m["min_soc_pct"] < 80


def test_without_batteries_no_energy_measures():
    result = run(RunConfig(WAREHOUSE, controller="cnet", duration=60, seed=3))
    assert math.isnan(result.measures["energy_kwh"])
    assert "soc_mean_pct" not in result.samples


def test_a_battery_table_in_the_scenario_turns_them_on(tmp_path):
    for folder in ("scenarios", "networks"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    toml = tmp_path / "scenarios" / "warehouse.agvsumo.toml"
    toml.write_text(toml.read_text() + "\n[battery]\ncapacity_kwh = 2.0\nstart_pct = 50\n")
    cfg = tmp_path / "scenarios" / "warehouse.sumocfg"
    result = run(RunConfig(cfg, controller="cnet", duration=60))
    assert result.params["battery"] and result.params["battery_capacity_kwh"] == 2.0
    assert result.samples.soc_mean_pct.iloc[0] == pytest.approx(50, abs=0.1)


@pytest.mark.parametrize(
    ("setting", "needle"),
    [("battery_good_pct=10", "critical <= good"), ("battery_capacity_kwh=0", "above 0"),
     ("battery_full_pct=120", "<= 100"), ("battery_hold_pct=101", "battery_hold_pct = 101")],
)  # fmt: skip
def test_bad_battery_settings_are_one_line(setting, needle):
    p = cli("run", WAREHOUSE, "--duration", "10", "--set", "battery=1", "--set", setting)
    assert p.returncode != 0 and needle in p.stderr and "Traceback" not in p.stderr
    with pytest.raises(AgvsumoError):
        run(
            RunConfig(
                WAREHOUSE, duration=10, settings=(("battery", "1"), tuple(setting.split("=")))
            )
        )


def test_the_run_command_prints_the_energy(tmp_path):
    p = cli("run", WAREHOUSE, "--duration", "120", "--set", "battery=1", "--out", tmp_path)
    assert p.returncode == 0, p.stderr
    assert "energy drawn, all AGVs (kWh)" in p.stdout and "AGVs stranded" in p.stdout
    samples = pd.read_csv(tmp_path / "samples.csv")
    assert {"soc_mean_pct", "soc_min_pct"} <= set(samples.columns)


def test_a_fleet_its_chargers_cannot_keep_up_with_is_warned_of():
    from agvsumo.world.battery import BatterySettings, supply_warning

    s = BatterySettings()  # 50 W standing, 0.4 kW chargers
    assert supply_warning(7, 1, s) is None  # 350 W < 400 W
    assert supply_warning(8, 1, s).startswith("8 AGVs draw 400 W standing, at least the 400 W")
    assert "AGVs run flat in the end" in supply_warning(14, 1, s)


def test_run_prints_the_warning_and_summary_json_keeps_it(tmp_path):
    import json

    from helpers import cli

    r = cli("run", "scenarios/warehouse.sumocfg", "--agvs", "40", "--duration", "5", "-q",
            "--set", "battery=1", "--out", tmp_path)  # fmt: skip
    assert r.returncode == 0, r.stderr
    (line,) = [ln for ln in r.stderr.splitlines() if "warning" in ln]
    assert line.startswith("agvsumo: warning: 40 AGVs draw 2000 W standing")
    assert json.loads((tmp_path / "summary.json").read_text())["warnings"] == [
        line.removeprefix("agvsumo: warning: ")]  # fmt: skip


def test_chargers_on_through_tracks_are_found_and_those_on_sidings_and_spurs_are_not():
    from agvsumo.layout import parse_layout
    from agvsumo.world.battery import through_chargers, through_warning

    # a one-way ring a b c d with: R on the ring, S on a siding b -> S -> c beside the
    # ring's b -> c, P on a two-way spur off d, and M in a two-way corridor d - M - a
    lay = parse_layout("""<layout name="chargers">
      <station id="a" x="0" y="0" type="pick"/><station id="R" x="10" y="0" type="charge"/>
      <station id="b" x="20" y="0"/><station id="S" x="25" y="-5" type="charge"/>
      <station id="c" x="30" y="0" type="drop"/><station id="d" x="30" y="20"/>
      <station id="P" x="40" y="20" type="charge"/><station id="M" x="15" y="20" type="charge"/>
      <segment from="a" to="R"/><segment from="R" to="b"/><segment from="b" to="c"/>
      <segment from="b" to="S"/><segment from="S" to="c"/><segment from="c" to="d"/>
      <segment from="d" to="P" bidirectional="true"/>
      <segment from="d" to="M" bidirectional="true"/><segment from="M" to="a" bidirectional="true"/>
    </layout>""")
    assert through_chargers(lay, ["R", "S", "P", "M"]) == ["R", "M"]
    assert through_warning(lay, ["S", "P"]) is None
    assert through_warning(lay, ["R"]).startswith("charge station(s) R on a through track")
