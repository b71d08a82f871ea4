"""SUMO networks as layouts: nets from netgenerate and by hand, with and without bidi edges
and additionals, imported, converted and run (issue 19)."""

import math
import subprocess
from pathlib import Path

import pytest
import sumo

from agvsumo.cli.main import main
from agvsumo.controllers import registry
from agvsumo.errors import LayoutError
from agvsumo.layout import read_layout, write_layout
from agvsumo.layout.importers import load_any
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.convert import convert_layout

DATA = Path(__file__).resolve().parents[1] / "data" / "sumo"
NETGENERATE = Path(sumo.SUMO_HOME) / "bin" / "netgenerate"
STOPS = """<additional>
  <containerStop id="cs1" lane="A0A1_0" startPos="2" endPos="8" lines="pick"/>
  <containerStop id="cs2" lane="C1C2_0" startPos="2" endPos="8">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="cs3" lane="B1B2_0" startPos="2" endPos="8" lines="pick drop"/>
  <parkingArea id="pa1" lane="A1A2_0" startPos="2" endPos="8"/>
  <chargingStation id="ch1" lane="C0C1_0" startPos="2" endPos="8"/>
</additional>
"""


def grid(tmp: Path, lanes: int = 1, stops: str = STOPS) -> Path:
    """A 3 x 3 netgenerate grid (20 m), its stops and a configuration naming both."""
    subprocess.run([str(NETGENERATE), "--grid", "--grid.number", "3", "--grid.length", "20",
                    "--default.lanenumber", str(lanes), "--no-internal-links", "-o",
                    str(tmp / "grid.net.xml")], check=True, capture_output=True)  # fmt: skip
    (tmp / "stops.add.xml").write_text(stops)
    cfg = tmp / "grid.sumocfg"
    cfg.write_text('<configuration><input><net-file value="grid.net.xml"/>'
                   '<additional-files value="stops.add.xml"/></input></configuration>')  # fmt: skip
    return cfg


def runs_everywhere(layout, tmp: Path, agvs: int) -> None:
    src = tmp / "imported.xml"
    write_layout(layout, src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=agvs)
    for k, controller in enumerate(sorted(registry())):
        result = run(RunConfig(cfg, controller=controller, agvs=agvs, duration=3600, seed=k))
        assert result.status == "ok", controller
        assert result.measures["collisions"] == result.measures["teleports"] == 0


def test_a_netgenerate_grid_with_its_stops(tmp_path):
    result = load_any(grid(tmp_path))
    lay = result.layout
    types = {s.id: set(s.types) for s in lay if s.types}
    assert types == {"A1": {"pick"}, "C2": {"drop"}, "B2": {"pick", "drop"}, "A2": {"park"},
                     "C1": {"charge"}}  # fmt: skip
    # two opposite edges without bidi are two tracks: 24 one-way segments of 20 m
    assert len(lay.segments) == 24 and not any(s.bidirectional for s in lay.segments)
    assert {(s.start, s.end) for s in lay.segments} >= {("A0", "A1"), ("A1", "A0")}
    assert all(abs(s.length - 20.0) < 1e-6 for s in lay.segments)
    runs_everywhere(lay, tmp_path, 3)


def test_a_netgenerate_spider(tmp_path):
    net = tmp_path / "spider.net.xml"
    subprocess.run([str(NETGENERATE), "--spider", "--spider.arm-number", "4",
                    "--spider.circle-number", "2", "--spider.space-radius", "20",
                    "--default.lanenumber", "1", "--no-internal-links", "-o", str(net)],
                   check=True, capture_output=True)  # fmt: skip
    (tmp_path / "stops.add.xml").write_text("""<additional>
  <containerStop id="p" lane="B1C1_0" startPos="2" endPos="8" lines="pick"/>
  <containerStop id="d" lane="B3C3_0" startPos="2" endPos="8" lines="drop"/>
  <parkingArea id="k" lane="A1B2_0" startPos="2" endPos="8"/>
</additional>""")
    cfg = tmp_path / "spider.sumocfg"
    cfg.write_text('<configuration><input><net-file value="spider.net.xml"/>'
                   '<additional-files value="stops.add.xml"/></input></configuration>')  # fmt: skip
    result = load_any(cfg)
    lay = result.layout
    assert {s.id: set(s.types) for s in lay if s.types} == {
        "C1": {"pick"}, "C3": {"drop"}, "B2": {"park"}}  # fmt: skip
    assert len(lay.stations) == 9 and len(lay.segments) == 32  # two tracks each
    ring = next(g for g in lay.segments if (g.start, g.end) == ("C1", "C2"))
    assert ring.length == pytest.approx(2 * 40 * math.sin(math.pi / 4), abs=0.01)  # a chord
    runs_everywhere(lay, tmp_path, 3)


def test_bidi_edges_are_one_track_and_junction_params_give_types(tmp_path):
    lay = load_any(DATA / "bidi.net.xml").layout
    segs = {(s.start, s.end): s for s in lay.segments}
    assert segs[("a", "b")].bidirectional and segs[("b", "c")].bidirectional
    assert not segs[("b", "d")].bidirectional and ("d", "b") in segs and ("b", "a") not in segs
    assert segs[("b", "d")].length == 12.0
    assert {s.id: set(s.types) for s in lay if s.types} == {"a": {"pick"}, "c": {"drop"},
                                                            "d": {"park"}}  # fmt: skip
    runs_everywhere(lay, tmp_path, 1)


def test_what_is_not_used_is_a_notice(tmp_path):
    result = load_any(grid(tmp_path, lanes=2))
    notes = [str(n) for n in result.notices]
    assert any("edges with several lanes: one track each (24)" in n for n in notes), notes


@pytest.mark.parametrize(("stops", "needle"), [
    (STOPS.replace("A0A1_0", "XX_0"), "no lane 'XX_0' in the network"),
    (STOPS.replace('value="drop"', 'value="dock"'), "agv.type 'dock' is none of"),
    ("<additional/>", "has no pick station"),
])  # fmt: skip
def test_bad_sumo_input_is_a_one_line_error(tmp_path, capsys, stops, needle):
    cfg = grid(tmp_path, stops=stops)
    with pytest.raises(LayoutError, match=needle):
        load_any(cfg)
    assert main(["import", str(cfg), "-o", str(tmp_path / "x.xml")]) == 1
    err = capsys.readouterr().err
    assert needle in err and err.strip().count("\n") == 0
    assert not (tmp_path / "x.xml").exists()


def test_a_configuration_without_a_net_is_an_error(tmp_path):
    cfg = tmp_path / "empty.sumocfg"
    cfg.write_text("<configuration><input/></configuration>")
    with pytest.raises(LayoutError, match="without a net-file"):
        load_any(cfg)


def test_run_takes_a_sumo_configuration_drawn_elsewhere(tmp_path, capsys):
    import os

    cfg = grid(tmp_path)
    assert main(["run", str(cfg), "--duration", "300", "-q"]) == 0
    out = capsys.readouterr().out
    assert "no grid.agvsumo.toml; converted its network into" in out
    assert (tmp_path / "grid.agvsumo" / "grid.agvsumo.toml").is_file()
    assert main(["run", str(cfg), "--duration", "300", "-q"]) == 0
    assert "converted" not in capsys.readouterr().out  # up to date: reused
    stops = tmp_path / "stops.add.xml"
    stops.write_text(STOPS.replace('lines="pick drop"', 'lines="drop"'))
    later = (tmp_path / "grid.agvsumo" / "grid.sumocfg").stat().st_mtime + 5
    os.utime(stops, (later, later))
    assert main(["run", str(cfg), "--duration", "300", "-q"]) == 0
    assert "converted" in capsys.readouterr().out
    b2 = read_layout(tmp_path / "grid.agvsumo" / "grid.xml").stations["B2"]
    assert set(b2.types) == {"drop"}
    stops.write_text("<additional/>")
    os.utime(stops, (later + 5, later + 5))
    assert main(["run", str(cfg), "--duration", "300", "-q"]) == 1
    err = capsys.readouterr().err
    assert "has no pick station" in err and err.strip().count("\n") == 0


@pytest.mark.parametrize("name", ["warehouse", "plant"])
def test_a_converted_scenario_imports_back_to_its_layout(name):
    """layout -> scenario (the committed one) -> import: the same stations, types,
    segments, directions and lengths."""
    root = Path(__file__).resolve().parents[2]
    original = read_layout(root / "networks" / f"{name}.xml")
    back = load_any(root / "scenarios" / f"{name}.sumocfg").layout

    def stations(lay):
        return {(s.id, round(s.x, 3), round(s.y, 3), frozenset(s.types)) for s in lay}

    def segments(lay):
        return {(s.start, s.end, s.bidirectional, round(s.length, 3)) for s in lay.segments}

    assert stations(back) == stations(original)
    assert len(back.segments) == len(original.segments)
    flipped = {(e, s, b, n) for s, e, b, n in segments(original)}
    assert all(x in segments(original) or (x[2] and x in flipped) for x in segments(back))


def test_a_batch_names_a_sumo_configuration_drawn_elsewhere(tmp_path, capsys):
    from agvsumo.experiment.batch import read_spec, run_batch
    from agvsumo.experiment.results import read_results

    grid(tmp_path)
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text('scenarios = ["grid.sumocfg"]\ncontrollers = ["cnet", "taxi"]\n'
                         "seeds = [0, 1]\nduration = 1800\nreplay = true\n"
                         "[set]\nagvs = 3\n")  # fmt: skip
    spec = read_spec(spec_file)
    assert "converted its network into" in capsys.readouterr().err  # once, before the runs
    assert {r.path for r in spec.runs} == {tmp_path / "grid.agvsumo" / "grid.sumocfg"}
    rows = read_results(run_batch(spec, workers=2, progress=False))
    assert list(rows.status) == ["ok"] * 4, rows.error.tolist()
    assert set(rows.scenario) == {"grid.sumocfg"}  # named as the spec names it
    created = rows.pivot(index="seed", columns="controller", values="transports_created")
    assert (created.cnet == created.taxi).all() and created.cnet.sum() > 0  # replayed
    assert rows.transports_done.sum() > 0
    read_spec(spec_file)
    assert "converted" not in capsys.readouterr().err  # up to date: reused
