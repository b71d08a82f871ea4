"""The demo openTCS plant model: valid openTCS, a realistic warehouse, its import, the
committed files in sync with the generator, and short runs with every controller."""

import math
import tomllib
from pathlib import Path

import pytest
from helpers import cli
from lxml import etree
from plant_model import MODEL, write_plant

from agvsumo.controllers import registry
from agvsumo.layout import read_layout, write_layout
from agvsumo.layout.importers import load_any
from agvsumo.sim.loop import RunConfig, run

ROOT = Path(__file__).resolve().parents[2]
PLANT = ROOT / "networks" / MODEL
LAYOUT = ROOT / "networks" / "plant.xml"
CFG = ROOT / "scenarios" / "plant.sumocfg"
XSD = ROOT / "tests" / "data" / "opentcs" / "model-7.0.0.xsd"


@pytest.fixture(scope="module")
def doc():
    return etree.parse(str(PLANT)).getroot()


@pytest.fixture(scope="module")
def result():
    return load_any(PLANT)


def test_the_model_and_the_sample_are_valid_opentcs_7():
    schema = etree.XMLSchema(etree.parse(str(XSD)))
    model = etree.parse(str(PLANT))
    assert schema.validate(model), schema.error_log
    assert model.getroot().get("version") == "7.0.0"
    assert schema.validate(etree.parse(str(XSD.with_name("PlantModelV7.sample.xml"))))


def test_the_model_is_a_realistic_warehouse(doc):
    points, paths = doc.findall("point"), doc.findall("path")
    assert len(points) >= 50
    xs = [int(p.get("positionX")) for p in points]
    ys = [int(p.get("positionY")) for p in points]
    assert 50_000 <= max(xs) - min(xs) <= 200_000 and max(ys) - min(ys) >= 30_000  # mm
    ops = {
        t.get("name"): {o.get("name") for o in t.findall("allowedOperation")}
        for t in doc.findall("locationType")
    }
    used = set().union(*(ops[loc.get("type")] for loc in doc.findall("location")))
    assert {"Load cargo", "Unload cargo", "CHARGE"} <= used
    parks = [p for p in points if p.get("type") == "PARK_POSITION"]
    assert len(parks) >= len(doc.findall("vehicle")) > 0
    one_way = [p for p in paths if p.get("maxReverseVelocity") == "0"]
    two_way = [p for p in paths if int(p.get("maxReverseVelocity")) > 0]
    ends = {(p.get("sourcePoint"), p.get("destinationPoint")) for p in one_way}
    pairs = [(a, b) for a, b in ends if (b, a) in ends]
    assert one_way and two_way and pairs  # both kinds of two-way paths
    for p in paths:
        a, b = (doc.find(f"point[@name='{p.get(k)}']") for k in ("sourcePoint", "destinationPoint"))
        straight = math.dist(*[(int(q.get("positionX")), int(q.get("positionY"))) for q in (a, b)])
        curved = p.find("pathLayout").get("connectionType") == "BEZIER"
        assert int(p.get("length")) >= round(straight) + (1 if curved else 0)


def test_the_import_maps_every_element(doc, result):
    lay = result.layout
    assert [s.id for s in lay] == [p.get("name") for p in doc.findall("point")]
    ops = {
        t.get("name"): [o.get("name") for o in t.findall("allowedOperation")]
        for t in doc.findall("locationType")
    }
    expected: dict[str, set] = {p.get("name"): set() for p in doc.findall("point")}
    kind = {"Load cargo": "pick", "Unload cargo": "drop", "CHARGE": "charge"}
    for loc in doc.findall("location"):
        for link in loc.findall("link"):
            link_ops = [o.get("name") for o in link.findall("allowedOperation")]
            expected[link.get("point")] |= {kind[o] for o in link_ops or ops[loc.get("type")]}
    for p in doc.findall("point"):
        if p.get("type") == "PARK_POSITION":
            expected[p.get("name")].add("park")
    assert {s.id: set(s.types) for s in lay} == expected
    paths = doc.findall("path")
    pairs = {(p.get("sourcePoint"), p.get("destinationPoint")) for p in paths}
    opposite = sum(1 for a, b in pairs if (b, a) in pairs) // 2
    assert len(lay.segments) == len(paths) - opposite
    assert sum(s.bidirectional for s in lay.segments) == opposite + sum(
        int(p.get("maxReverseVelocity")) > 0 for p in paths
    )
    for p in paths:
        s = lay.graph.edges[p.get("sourcePoint"), p.get("destinationPoint")]["segment"]
        assert s.length == pytest.approx(int(p.get("length")) / 1000, abs=0.001)
        assert s.speed == int(p.get("maxVelocity")) / 1000
    assert result.agvs == len(doc.findall("vehicle"))
    blocks = doc.findall("block")
    assert [b.id for b in lay.blocks] == [b.get("name").replace(" ", "_") for b in blocks]
    for b in lay.blocks:
        assert b.type == "single-vehicle"
        assert len(b.stations) == 1 and lay.stations[b.stations[0]].is_charge
        assert {s for d in b.directions for s in d} == {b.stations[0], b.directions[0][0]}
    assert not result.renamed


def test_round_trip_keeps_stations_segments_lengths_and_types(result, tmp_path):
    write_layout(result.layout, tmp_path / "p.xml")
    back = read_layout(tmp_path / "p.xml")
    assert back == result.layout
    assert back == read_layout(LAYOUT)
    assert [(s.length, s.speed, s.bidirectional) for s in back.segments] == [
        (s.length, s.speed, s.bidirectional) for s in result.layout.segments
    ]


def test_committed_files_match_the_generator(tmp_path):
    for path in write_plant(tmp_path):
        committed = ROOT / path.relative_to(tmp_path)
        assert committed.read_bytes() == path.read_bytes(), f"{committed} is out of date"


def test_convert_of_the_model_gives_the_committed_scenario(tmp_path):
    proc = cli("convert", PLANT, "-o", tmp_path / "scenarios", "--net-dir", tmp_path / "networks")
    assert proc.returncode == 0, proc.stderr
    for name in ("networks/plant.xml", "networks/plant.net.xml", "scenarios/plant.rou.xml"):
        assert (tmp_path / name).read_bytes() == (ROOT / name).read_bytes(), name
    ours = tomllib.loads((tmp_path / "scenarios" / "plant.agvsumo.toml").read_text())
    committed = tomllib.loads((ROOT / "scenarios" / "plant.agvsumo.toml").read_text())
    assert ours["fleet"] == committed["fleet"] and ours["layout"] == committed["layout"]
    assert ours["fleet"]["agvs"] == len(etree.parse(str(PLANT)).getroot().findall("vehicle"))


@pytest.mark.parametrize("controller", sorted(registry()))
def test_short_run_with_every_controller(controller):
    result = run(RunConfig(CFG, controller=controller, duration=300))
    m = result.measures
    assert result.status == "ok"
    assert m["agvs"] == 8 and m["transports_done"] >= 1
    for key in ("deadlocks", "collisions", "shared_station_steps", "head_on_steps", "teleports"):
        assert m[key] == 0, key


def test_the_vehicles_energy_levels_become_the_battery_levels(result, tmp_path):
    assert result.settings == {"battery_critical_pct": 15.0, "battery_good_pct": 60.0,
                               "battery_full_pct": 95.0}  # fmt: skip
    # a model whose vehicles charge between 25% and 80%: convert, run with batteries
    text = PLANT.read_text().replace('energyLevelCritical="15"', 'energyLevelCritical="25"')
    text = text.replace('energyLevelGood="60"', 'energyLevelGood="70"')
    (tmp_path / "m.xml").write_text(text.replace('energyLevelFullyRecharged="95"',
                                                 'energyLevelFullyRecharged="80"'))  # fmt: skip
    proc = cli("convert", tmp_path / "m.xml", "-o", tmp_path / "s")
    assert proc.returncode == 0, proc.stderr
    got = run(RunConfig(tmp_path / "s" / "plant.sumocfg", duration=30,
                        settings=(("battery", "1"),))).params  # fmt: skip
    assert (got["battery_critical_pct"], got["battery_good_pct"], got["battery_full_pct"]) == (
        25.0, 70.0, 80.0)  # fmt: skip
    off = run(RunConfig(tmp_path / "s" / "plant.sumocfg", duration=30))
    assert not off.params["battery"]  # the levels alone do not turn batteries on
