"""Street meshes (agvsumo/layout/generate/mesh.py): valid and strongly connected for every seed and
every drawn choice, the same bytes for the same seed, the family the user asked for (one-way
streets both ways, two-way streets, middle stations on half of the streets, dead-end trees of
3-7 stations, two chargers), the command line, and a short run."""

import doctest
from contextlib import nullcontext

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agvsumo.cli.main import main
from agvsumo.layout import layout_to_xml, read_layout, write_layout
from agvsumo.layout.generate import mesh, mesh_layout, rng_chooser
from agvsumo.layout.topology import Topology
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.convert import convert_layout

SEEDS = range(120)


def seeded(seed: int, **options):
    return mesh_layout(rng_chooser(np.random.default_rng(seed)), f"mesh{seed}", **options)


def streets(layout):
    """Each street as (from, to, kind): kind ``two`` or ``one`` (then from -> to is its
    way), between junctions ``j{r}_{c}``, over its middle station if it has one."""
    out = []
    for sid in layout.stations:
        g = layout.graph
        if sid.startswith("j"):
            for v in g.successors(sid):
                if v.startswith("j") and not g.has_edge(v, sid):
                    out.append((sid, v, "one"))
                elif v.startswith("j") and sid < v:
                    out.append((sid, v, "two"))
        elif sid.startswith("m"):
            a, b = sorted(set(g.predecessors(sid)) | set(g.successors(sid)))
            if g.has_edge(a, sid) and g.has_edge(sid, a):
                out.append((a, b, "two"))
            else:
                out.append((a, b, "one") if g.has_edge(a, sid) else (b, a, "one"))
    return out


def grid_size(layout) -> tuple[int, int]:
    cells = [tuple(map(int, s[1:].split("_"))) for s in layout.stations if s.startswith("j")]
    return max(r for r, _ in cells) + 1, max(c for _, c in cells) + 1


def test_the_module_docstring_example_runs():
    assert doctest.testmod(mesh).failed == 0


def test_every_seed_gives_a_valid_mesh_of_the_family():
    for seed in SEEDS:
        _check_family(seeded(seed))  # Layout.build validates it


def _check_family(lay):
    assert nx.is_strongly_connected(lay.graph)
    assert 37 <= len(lay.stations) <= 108
    assert len(lay.charges) == 2 and len(lay.picks) >= 6 and len(lay.drops) >= 6
    assert len(lay.parks) >= 4
    rows, cols = grid_size(lay)
    assert 4 <= rows <= 6 and 4 <= cols <= 6
    found = streets(lay)
    assert len(found) == 2 * rows * cols - rows - cols
    middles = [s for s in lay.stations if s.startswith("m")]
    assert len(middles) == int(0.5 * len(found) + 0.5)  # half of the streets


def test_the_trees_are_the_dead_end_regions_and_hold_the_chargers():
    for seed in SEEDS:
        _check_trees(seeded(seed))


def _check_trees(lay):
    topo = Topology(lay)
    roots = {s for s in lay.stations if s.startswith("t") and s.endswith("_1")}
    assert 3 <= len(topo.regions) == len(roots) <= 6
    rows, cols = grid_size(lay)
    undirected = lay.graph.to_undirected(as_view=True)
    for region in topo.regions:
        assert all(s.startswith("t") for s in region.stations)
        assert 3 <= len(region.stations) <= 7
        r, c = map(int, region.mouth[1:].split("_"))
        assert r in (0, rows - 1) or c in (0, cols - 1)  # at the border
        inside = undirected.subgraph([*region.stations, region.mouth])
        assert nx.is_tree(inside) and max(d for _, d in inside.degree) == 3  # it branches
    for charger in lay.charges:  # on a leaf: no AGV drives past a charging one
        assert lay.graph.out_degree(charger) == 1
        assert any(charger in z.stations for z in topo.regions)


def test_the_family_has_one_way_streets_both_ways_two_way_streets_and_middles():
    """One-way streets along rows both east and west, along columns both north and south
    (not only the Manhattan pattern), and two-way streets: all five in nearly every mesh
    (194 of the first 200 seeds), four in every one; middle stations on one-way and on
    two-way streets in every mesh."""
    every = 0
    for seed in range(30):
        lay = seeded(seed)
        pos = {s: (st.x, st.y) for s, st in lay.stations.items()}
        ways = set()
        for a, b, kind in streets(lay):
            (xa, ya), (xb, yb) = pos[a], pos[b]
            ways.add("two" if kind == "two" else "E" if xb > xa else "W" if xb < xa
                     else "N" if yb > ya else "S")  # fmt: skip
        assert "two" in ways and len(ways) >= 4, seed
        every += ways == {"two", "E", "W", "N", "S"}
        g = lay.graph
        kinds = {g.has_edge(*sorted(g.successors(m))[:1], m) for m in lay.stations
                 if m.startswith("m")}  # fmt: skip
        assert kinds == {True, False}, seed  # middles on two-way and one-way streets
    assert every >= 27


def test_mending_turns_streets_round_and_keeps_one_way_meshes_one_way():
    """Random orientations without two-way streets are rarely strongly connected; the mend
    turns streets round until they are, so no street becomes two-way."""
    for seed in range(40):
        lay = seeded(seed, two_way=0.0)
        assert nx.is_strongly_connected(lay.graph)
        assert all(kind == "one" for *_, kind in streets(lay))
    raw = [mesh._kind(rng_chooser(np.random.default_rng(s)), 0.0) for s in range(24)]
    streets_4x4 = mesh._streets(4, 4)
    junctions = [f"j{r}_{c}" for r in range(4) for c in range(4)]
    kinds = list(raw)
    mesh._mend(streets_4x4, kinds, junctions)
    assert kinds != raw and "two-way" not in kinds  # something was turned round
    g = nx.DiGraph([(b, a) if k == "back" else (a, b)
                    for (a, b), k in zip(streets_4x4, kinds, strict=True)])  # fmt: skip
    assert nx.is_strongly_connected(g)


@pytest.mark.parametrize(
    "kinds, expected",
    [
        # j1_0 is entered two ways and left by none: j0_0 -> j1_0 is turned round (the
        # way round the square still leads there)
        (["ahead", "ahead", "back", "ahead"], ["ahead", "ahead", "ahead", "ahead"]),
        # j0_0 is left two ways, j1_1 entered two ways: no street can be turned round to
        # join two parts, so the first becomes two-way; then j0_1 -> j1_1 can be
        (["ahead", "back", "back", "ahead"], ["two-way", "back", "back", "back"]),
    ],
)
def test_mending_a_square(kinds, expected):
    """The 2 x 2 square's streets in street order: j0_0-j0_1 (ahead: east), j1_1-j1_0
    (ahead: west), j1_0-j0_0 (ahead: south), j0_1-j1_1 (ahead: north)."""
    square = mesh._streets(2, 2)
    assert square == [("j0_0", "j0_1"), ("j1_1", "j1_0"), ("j1_0", "j0_0"), ("j0_1", "j1_1")]
    mesh._mend(square, kinds, ["j0_0", "j0_1", "j1_0", "j1_1"])
    assert kinds == expected


def test_drawing_lo_everywhere_gives_the_simplest_mesh():
    lay = mesh_layout(lambda lo, hi: lo)
    assert grid_size(lay) == (4, 4) and len(lay.stations) == 37
    assert not [s for s in streets(lay) if s[2] == "two"]  # the Manhattan pattern, unmended
    assert [len(z.stations) for z in Topology(lay).regions] == [3, 3, 3]


def test_same_seed_same_bytes_other_seed_other_mesh():
    assert layout_to_xml(seeded(7)) == layout_to_xml(seeded(7))
    assert layout_to_xml(seeded(7)) != layout_to_xml(seeded(8))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_every_drawn_mesh_validates_and_takes_a_fleet(data):
    def choose(lo, hi):
        return data.draw(st.integers(lo, hi))

    options = data.draw(st.fixed_dictionaries({}, optional={
        "rows": st.integers(2, 7), "cols": st.integers(2, 7),
        "two_way": st.sampled_from([0.0, 1 / 3, 1.0]), "middle": st.sampled_from([0.0, 0.5, 1.0]),
    }))  # fmt: skip
    lay = mesh_layout(choose, **options)
    assert nx.is_strongly_connected(lay.graph)
    topo = Topology(lay)
    assert 1 <= topo.capacity < len(topo.units)
    assert len(lay.charges) == 2 and lay.picks and lay.drops


def test_options_on_the_command_line(tmp_path):
    out = tmp_path / "m.xml"
    options = ["--rows", "3", "--cols", "5", "--two-way", "1", "--middle", "0", "--trees", "4"]
    assert main(["generate", "mesh", *options, "--seed", "2", "-o", str(out)]) == 0
    lay = read_layout(out)
    assert grid_size(lay) == (3, 5) and not [s for s in lay.stations if s.startswith("m")]
    assert all(kind == "two" for *_, kind in streets(lay))
    assert len(Topology(lay).regions) == 4
    again = tmp_path / "again.xml"
    assert main(["generate", "mesh", *options, "--seed", "2", "-o", str(again)]) == 0
    assert out.read_bytes() == again.read_bytes()


@pytest.mark.parametrize(
    "args, message, status",
    [
        (["--rows", "1"], "rows 1 must be 2 to 40", 1),
        (["--rows", "2", "--cols", "2", "--trees", "5"], "trees 5: 2 to 4", 1),
        (["--trees", "1"], "trees 1: 2 to", 1),
        (["--two-way", "1.5"], "must be a share from 0 to 1", 2),
        (["--middle", "half"], "'half' is not a number", 2),
    ],
)
def test_bad_mesh_options_are_one_line(tmp_path, capsys, args, message, status):
    out = tmp_path / "x.xml"
    with pytest.raises(SystemExit) if status == 2 else nullcontext() as caught:
        assert main(["generate", "mesh", *args, "-o", str(out)]) == status
    if status == 2:
        assert caught.value.code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and not out.exists()
    assert err.startswith("agvsumo")


def test_a_mesh_converts_and_runs(tmp_path):
    """Five minutes with four CNET AGVs on a converted mesh: ok, transports done, no
    collision."""
    src = tmp_path / "mesh0.xml"
    write_layout(seeded(0), src)
    _, cfg = convert_layout(read_layout(src), tmp_path / "scenario", agvs=4)
    result = run(RunConfig(cfg, controller="cnet", agvs=4, duration=300.0, seed=0,
                           settings=(("creation_rate", "0.01"),)))  # fmt: skip
    m = result.measures
    assert result.status == "ok" and m["transports_done"] >= 3
    assert m["collisions"] == m["head_on_steps"] == m["teleports"] == 0
