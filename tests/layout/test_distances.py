import itertools
import math
import os

import numpy as np
import pytest
from helpers import SPUR_AND_CORRIDOR
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from agvsumo.layout import parse_layout
from agvsumo.layout.distances import BATCH, Distances
from agvsumo.layout.generate import random_layout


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
    cols = [i % len(dist.targets) for i in range(n)]
    got = dist.row("b", cols)
    assert got == [dist("b", dist.targets[c]) for c in cols]
    assert all(type(v) is float for v in got)


def test_successors_in_name_order(dist):
    graph = dist.layout.graph
    assert dist.successors == {s: tuple(sorted(graph.successors(s))) for s in dist.ids}
    assert dist.successors["b"] == ("c", "x")


def test_diameter(dist):
    assert dist.diameter == max(dist(a, b) for a in dist.ids for b in dist.ids)


def test_columns_are_searched_when_first_asked_for():
    d = Distances(parse_layout(SPUR_AND_CORRIDOR))
    assert d.searched == 0
    pick = d.layout.picks[0]
    first = d.to(pick)
    batch = min(BATCH, len(d.targets))  # searched together
    assert d.searched == batch and not first.flags.writeable
    d.table([0, 1], [d.column[pick]])
    assert d.searched == batch  # known already


def _all_pairs(d: Distances) -> np.ndarray:
    rows, cols, vals = zip(*[(d.index[u], d.index[v], s.length) for u, v, s in
                             d.layout.directions()], strict=True)  # fmt: skip
    n = len(d.ids)
    return shortest_path(csr_matrix((vals, (rows, cols)), shape=(n, n)), method="D")


@settings(max_examples=int(os.environ.get("AGVSUMO_EXAMPLES", "25")), deadline=None)
@given(st.data())
def test_targets_routes_and_diameter_against_all_pairs(data):
    layout = random_layout(lambda lo, hi: data.draw(st.integers(lo, hi)), "drawn")
    d = Distances(layout)
    full = _all_pairs(d)
    assert d.diameter == full.max()  # the same forward searches: exactly equal
    for t in d.targets:
        assert np.allclose(d.to(t), full[:, d.index[t]], rtol=1e-12, atol=0)
    targets = list(d.targets)
    others = data.draw(st.lists(st.sampled_from(d.ids), max_size=12))  # a column each
    for b in others:
        assert np.allclose(d.to(b), full[:, d.index[b]], rtol=1e-12, atol=0)
    for a in data.draw(st.lists(st.sampled_from(d.ids), min_size=1, max_size=8)):
        assert d.row(a, d.columns(others)) == [d(a, b) for b in others]
        for t in targets:
            route = d.path(a, t)
            assert route[0] == a and route[-1] == t
            metres = sum(d.length[u, v] for u, v in itertools.pairwise(route))
            assert metres == pytest.approx(full[d.index[a], d.index[t]], rel=1e-12)
