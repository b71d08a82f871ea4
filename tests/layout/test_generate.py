"""The generate command: every generator writes a valid layout, options change what it
writes, bad combinations are one line, and the defaults are the benchmark grid and the
shipped warehouse."""

import networkx as nx
import pytest

from agvsumo.cli.main import main
from agvsumo.layout import read_layout
from agvsumo.layout.generate import grid_layout


def generate(tmp_path, *args):
    out = tmp_path / "layout.xml"
    assert main(["generate", *args, "-o", str(out)]) == 0
    return read_layout(out)


def test_the_default_grid_is_the_benchmark_grid(tmp_path):
    layout = generate(tmp_path, "grid")
    assert layout == grid_layout() and len(layout.stations) == 2060
    assert len(layout.segments) == 2864


def test_grid_options(tmp_path):
    small = generate(tmp_path, "grid", "--rows", "6", "--cols", "10", "--pick-every", "4",
                     "--spacing", "5", "--park-every", "3")  # fmt: skip
    assert nx.is_strongly_connected(small.graph)
    grid = [s for s in small.stations.values() if s.id.startswith("g")]
    assert len(grid) == 60
    assert len(small.picks) == 15 and len(small.drops) == 15  # every 4th, and 2 after each
    assert small.stations["g0_1"].x == 5.0
    spurs = generate(tmp_path, "grid", "--rows", "6", "--cols", "10", "--spurs")
    picks = [spurs.stations[p] for p in spurs.picks]
    assert picks and all(spurs.graph.out_degree(p.id) == 1 for p in picks)  # dead ends


def test_warehouse_options(tmp_path):
    big = generate(tmp_path, "warehouse", "--aisles", "7", "--sidings", "12")
    assert len(big.picks) == 6 + 7 * 12 and len(big.drops) == 7 * 12
    assert nx.is_strongly_connected(big.graph)


def test_random_layouts_differ_by_seed(tmp_path):
    a = generate(tmp_path, "random", "--seed", "1")
    b = generate(tmp_path, "random", "--seed", "2")
    assert a != b and a == generate(tmp_path, "random", "--seed", "1")


@pytest.mark.parametrize(
    "args, message",
    [
        (["grid", "--rows", "5"], "would not be strongly connected"),
        (["grid", "--cols", "13"], "would not be strongly connected"),
        (["grid", "--pick-every", "1"], "pick_every 1 must be at least 2"),
        (["warehouse", "--sidings", "3"], "at least 1 aisle, 9 sidings"),
    ],
)
def test_bad_options_are_one_line(tmp_path, capsys, args, message):
    out = tmp_path / "x.xml"
    assert main(["generate", *args, "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and not out.exists()
