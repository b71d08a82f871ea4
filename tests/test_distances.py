import math

import numpy as np
import pytest
from helpers import SPUR_AND_CORRIDOR

from agvsumo.distances import Distances
from agvsumo.layout import parse_layout


@pytest.fixture(scope="module")
def dist():
    return Distances(parse_layout(SPUR_AND_CORRIDOR))


def test_shortest_distances_by_hand(dist):
    assert dist("a", "b") == 24
    assert dist("b", "a") == pytest.approx(24 + 2 * math.hypot(12, 12))  # b c m a
    assert dist("a", "c") == pytest.approx(2 * math.hypot(12, 12))  # through the corridor
    assert dist("y", "b") == 32
    assert dist("a", "a") == 0


def test_via_a_direction(dist):
    # from b towards a pick at y: straight into the spur, or round the square first
    assert dist.via("b", "x", "y") == 32
    assert dist.via("b", "c", "y") == pytest.approx(24 + dist("c", "y"))


def test_paths(dist):
    assert dist.path("a", "y") == ["a", "f", "b", "x", "y"]
    assert dist.path("y", "a") == ["y", "x", "b", "c", "m", "a"]
    assert dist.path("c", "c") == ["c"]


@pytest.mark.parametrize("n", [0, 3, 20])  # a few columns one by one, many with numpy
def test_a_row_of_distances(dist, n):
    cols = [i % len(dist.ids) for i in range(n)]
    got = dist.row("b", cols)
    assert got == [dist("b", dist.ids[c]) for c in cols]
    assert all(type(v) is float for v in got)


def test_successors_in_name_order(dist):
    graph = dist.layout.graph
    assert dist.successors == {s: tuple(sorted(graph.successors(s))) for s in dist.ids}
    assert dist.successors["b"] == ("c", "x")


def test_diameter(dist):
    assert dist.diameter == max(dist(a, b) for a in dist.ids for b in dist.ids)


def test_tables_are_cached_and_a_bad_cache_is_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    layout = parse_layout(SPUR_AND_CORRIDOR)
    first = Distances(layout)
    (entry,) = (tmp_path / "agvsumo").glob("distances-*.dist.npy")
    (pred,) = (tmp_path / "agvsumo").glob("distances-*.pred.npy")
    second = Distances(layout)
    assert (second.matrix == first.matrix).all() and second.path("y", "a") == first.path("y", "a")
    assert not second.matrix.flags.writeable  # mapped from the cache, read-only
    entry.write_bytes(b"not a table")
    third = Distances(layout)
    assert (third.matrix == first.matrix).all()
    np.save(pred, np.zeros((2, 2), dtype=np.int32))  # a table of the wrong size
    assert Distances(layout).path("y", "a") == first.path("y", "a")
    fresh = Distances(layout, cache=False)
    assert (fresh.matrix == first.matrix).all()
