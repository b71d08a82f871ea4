"""The shipped warehouse: its shape (report 6.1), its sync with the generator, SUMO loading it."""

import itertools
import statistics
import subprocess
from pathlib import Path

import networkx as nx
import pytest
from sumo_drive import drive

from agvsumo.cli.main import main
from agvsumo.layout import read_layout
from agvsumo.layout.generate import crossings, grid_layout, warehouse_layout
from agvsumo.sumo.convert import check_network, netconvert_binary
from agvsumo.sumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
LAYOUT = ROOT / "networks" / "warehouse.xml"
NET = ROOT / "networks" / "warehouse.net.xml"
CFG = ROOT / "scenarios" / "warehouse.sumocfg"


@pytest.fixture(scope="module")
def wh():
    return read_layout(LAYOUT)


def test_counts_like_the_report(wh):
    assert len(wh.picks) == 56 and len(wh.drops) == 50
    assert len(wh.parks) >= 14  # room for the default fleet to idle
    assert 1 <= sum(s.bidirectional for s in wh.segments) <= 10


def test_each_drop_is_connected_to_one_pick_beside_it(wh):
    for d in wh.drops:
        picks = {n for n in nx.all_neighbors(wh.graph, d) if wh.stations[n].is_pick}
        assert len(picks) == 1, d
        (p,) = picks
        assert wh.straight_distance(p, d) <= 10.0


def test_picks_1_to_6_are_far_from_every_drop(wh):
    remote = [f"p{i}" for i in range(1, 7)]
    for p in remote:
        assert not any(wh.stations[n].is_drop for n in nx.all_neighbors(wh.graph, p))
        assert min(wh.straight_distance(p, d) for d in wh.drops) > 30.0
        # and the lowest six: below every other pick location
        assert wh.stations[p].y < min(wh.stations[q].y for q in wh.picks if q not in remote)


def test_segment_lengths_and_no_crossings(wh):
    assert 7.0 <= statistics.mean(s.length for s in wh.segments) <= 9.0
    assert crossings(wh) == []


def test_mostly_one_way_loops(wh):
    one_way = sum(not s.bidirectional for s in wh.segments)
    assert one_way / len(wh.segments) > 0.95
    assert nx.is_strongly_connected(wh.graph)


def test_committed_files_match_the_generate_and_convert_commands(tmp_path):
    layout = tmp_path / "networks" / "warehouse.xml"
    assert main(["generate", "warehouse", "-o", str(layout)]) == 0
    assert main(["convert", str(layout), "-o", str(tmp_path / "scenarios"),
                 "--net-dir", str(tmp_path / "networks")]) == 0  # fmt: skip
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(written) == 6  # layout, network, scenario, routes, stops, settings
    for path in written:
        committed = ROOT / path.relative_to(tmp_path)
        assert committed.read_bytes() == path.read_bytes(), f"{committed} is out of date"
    assert warehouse_layout() == read_layout(LAYOUT)


def test_committed_network_keeps_the_guarantees(wh):
    check_network(wh, NET)


def test_plain_sumo_loads_the_scenario():
    sumo = netconvert_binary().with_name("sumo")
    proc = subprocess.run(
        [str(sumo), "-c", str(CFG), "--end", "30"], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr


def test_scenario_settings(wh):
    scen = load_scenario(CFG)
    assert scen.layout == wh and scen.net.resolve() == NET.resolve()
    assert scen.agvs == 14 and len(scen.start) == 14
    assert all(wh.stations[s].is_park for s in scen.start)
    assert len(set(scen.starts(30))) == 30


def test_a_long_route_is_driven_in_its_length(wh, tmp_path):
    # from the remote loop, through a pick siding, up the east spine and round the top
    route = nx.shortest_path(wh.graph, "p3", "p40", weight="length")
    route += nx.shortest_path(wh.graph, "p40", "c3", weight="length")[1:]
    expected = sum(wh.graph.edges[a, b]["length"] for a, b in itertools.pairwise(route))
    assert expected > 200
    assert drive(NET, wh, route, tmp_path, max_steps=4000) == pytest.approx(expected, rel=0.01)


def test_benchmark_grid_converts(tmp_path):
    from agvsumo.sumo.convert import build_net

    grid = grid_layout()
    assert len(grid.stations) >= 2000 and len(grid.segments) >= 2500
    build_net(grid, tmp_path / "grid.net.xml")  # checks its guarantees itself
