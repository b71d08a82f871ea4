"""Street meshes: a grid of junctions joined by one-way and two-way streets, with
branching dead-end trees at its border (``python -m agvsumo generate mesh``).

The family, as a user asked for it: "a grid of junction stations whose streets are one way
(either direction) or two way at random, a middle station on half of the streets,
branching dead-end trees of 3-7 stations at the border, two chargers; 37-110 stations".
What :func:`mesh_layout` makes of it:

* **Junctions**: ``rows`` x ``cols`` stations ``j{r}_{c}``, 8 m apart (the spacing of the
  other generators), drawn from 4-6 each unless given.
* **Streets**: one between each two neighbouring junctions. Each is two-way (one
  bidirectional track) with probability ``two_way`` (default 1/3), else one way, either
  direction with equal odds (drawn as a flip of a Manhattan pattern: rows east and west in
  turn, columns south and north in turn, so that drawing ``lo`` everywhere gives that
  pattern, which is strongly connected when rows and columns are even).
* **Middle stations**: exactly ``round(middle * streets)`` streets (default half), drawn
  at random, have a station ``m{r}_{c}{h|v}`` half-way (two 4 m segments, both one-way
  or both two-way like the street).
* **Trees**: ``trees`` (drawn from 3-6 unless given, at least 2) dead-end trees hang off
  distinct border junctions, outward: each of 3-7 stations, a stem of ``n//2 + 1`` to
  ``n - 1`` stations 6 m apart with the rest as single-station twigs 3 m to one side of
  the stem's inner stations (so every tree branches, and trees at neighbouring junctions
  stay 2 m apart). All their segments are bidirectional: each tree is one dead-end region.
* **Roles**: in each tree the stem's end (a leaf no AGV drives past) is a charge station in
  the first two trees (the two chargers) and a park station in the others; the tree's other
  stations are pick and drop locations in turn. The middle stations, in street order, are
  pick, drop, nothing, park in turn. So there are several of each (at the defaults at
  least 6 picks, 6 drops and 4 parks) and exactly two chargers, none on a through track.

Random one-way streets can leave parts that cannot reach each other; those are mended
deterministically (:func:`_mend`): while the junctions are not strongly connected, the
first one-way street (horizontal streets row by row, then vertical ones column by column)
between two strongly connected components that another way already joins from its start
to its end is turned round, and if there is none the first such street is made two-way.
Turning round keeps the share of two-way streets as drawn (in the first 200 seeds no
street had to be made two-way, even with ``two_way`` 0). At the defaults a mesh has
37-108 stations.

Every choice comes from a :data:`~agvsumo.layout.generate.random.Chooser`, a seeded numpy
generator (:func:`~agvsumo.layout.generate.random.rng_chooser`) or hypothesis's ``draw``; drawing
``lo`` everywhere gives the simplest mesh: 4 x 4 junctions in the Manhattan pattern, the
middle stations on the first 12 streets, three trees of 3 stations at the first three
south-side junctions (37 stations).

>>> from agvsumo.layout.generate.mesh import mesh_layout
>>> lay = mesh_layout(lambda lo, hi: lo)
>>> len(lay.stations), len(lay.charges), len(lay.parks)
(37, 2, 4)
"""

from __future__ import annotations

from itertools import pairwise

import networkx as nx

from agvsumo.layout import Layout, Segment, Station
from agvsumo.layout.generate.random import Chooser

STEP = 8.0  # m between neighbouring junctions
STEM_STEP = 6.0  # m between a tree's stem stations
TWIG_STEP = 3.0  # m from a stem station to its twig
TREE_SIZES = (3, 7)
DRAWN = {"rows": (4, 6), "cols": (4, 6), "trees": (3, 6)}  # when not given
MAX_SIDE = 40  # junctions per row or column, at most
MIDDLE_ROLES = ("pick", "drop", None, "park")

_Street = tuple[str, str]  # junction ids, in the order of the Manhattan pattern


def mesh_layout(choose: Chooser, name: str = "mesh", *, rows: int | None = None,
                cols: int | None = None, two_way: float = 1 / 3, middle: float = 0.5,
                trees: int | None = None) -> Layout:  # fmt: skip
    """A street mesh drawn with ``choose`` (see the module docstring); a bad option is a
    ValueError that names it."""
    rows = _count("rows", rows, choose, 2, MAX_SIDE)
    cols = _count("cols", cols, choose, 2, MAX_SIDE)
    slots = _border(rows, cols)
    border = len({j for j, _ in slots})
    if trees is None:
        trees = choose(DRAWN["trees"][0], min(DRAWN["trees"][1], border))
    elif not 2 <= trees <= border:
        raise ValueError(f"trees {trees!r}: 2 to {border} (one per border junction) on a "
                         f"{rows} x {cols} mesh")  # fmt: skip
    for option, p in (("two_way", two_way), ("middle", middle)):
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"{option} {p!r} must be a share between 0 and 1")
    junctions = [Station(f"j{r}_{c}", c * STEP, r * STEP) for r in range(rows) for c in range(cols)]
    streets = _streets(rows, cols)
    kinds = [_kind(choose, two_way) for _ in streets]
    _mend(streets, kinds, [j.id for j in junctions])
    with_middle = set(_subset(choose, len(streets), int(middle * len(streets) + 0.5)))
    stations = {s.id: s for s in junctions}
    segments: list[Segment] = []
    roles = iter(MIDDLE_ROLES * len(streets))
    for k, ((a, b), kind) in enumerate(zip(streets, kinds, strict=True)):
        path = [a, b] if kind == "two-way" else [b, a] if kind == "back" else [a, b]
        if k in with_middle:
            mid = _middle(stations[a], stations[b])
            role = next(roles)
            stations[mid.id] = Station(mid.id, mid.x, mid.y, frozenset([role] if role else []))
            path.insert(1, mid.id)
        segments += [Segment(u, v, bidirectional=kind == "two-way") for u, v in pairwise(path)]
    for t in range(trees):
        k = choose(0, len(slots) - 1)
        root, outward = slots[k]
        slots = [s for s in slots if s[0] != root]  # one tree per junction
        _tree(stations, segments, stations[root], outward, t, choose)
    return Layout.build(name, stations.values(), segments)


def _count(option: str, value: int | None, choose: Chooser, lo: int, hi: int) -> int:
    if value is None:
        return choose(*DRAWN[option])
    if not lo <= value <= hi:
        raise ValueError(f"{option} {value!r} must be {lo} to {hi}")
    return value


def _chance(choose: Chooser, p: float) -> bool:
    """True with probability ``p`` (in thousandths); ``lo`` gives False unless ``p`` is 1."""
    return choose(0, 999) >= 1000 - int(1000 * p + 0.5)


def _kind(choose: Chooser, two_way: float) -> str:
    """A street's kind: ``two-way``, ``ahead`` (the Manhattan pattern's way) or ``back``."""
    if _chance(choose, two_way):
        return "two-way"
    return "back" if choose(0, 1) else "ahead"


def _subset(choose: Chooser, n: int, k: int) -> list[int]:
    """``k`` of ``0..n-1`` drawn without repeats (a partial Fisher-Yates shuffle);
    ``lo`` everywhere gives the first ``k``."""
    order = list(range(n))
    for i in range(k):
        j = choose(i, n - 1)
        order[i], order[j] = order[j], order[i]
    return order[:k]


def _streets(rows: int, cols: int) -> list[_Street]:
    """Horizontal streets row by row, then vertical ones column by column, each from where
    the Manhattan pattern enters it: rows east and west in turn (the bottom one east),
    columns south and north in turn (the first south)."""
    out = []
    for r in range(rows):
        for c in range(cols - 1):
            a, b = f"j{r}_{c}", f"j{r}_{c + 1}"
            out.append((a, b) if r % 2 == 0 else (b, a))
    for c in range(cols):
        for r in range(rows - 1):
            a, b = f"j{r + 1}_{c}", f"j{r}_{c}"
            out.append((a, b) if c % 2 == 0 else (b, a))
    return out


def _mend(streets: list[_Street], kinds: list[str], junctions: list[str]) -> None:
    """Mend the streets until every junction reaches every other, one street at a time,
    the first (in street order) one-way street between two strongly connected components
    that can be mended so: turned round if another way already leads from its start to its
    end (then the two components and those on that way become one), else made two-way.
    Either joins at least two components and splits none (a street between components is
    on no cycle), so this ends after fewer mends than there were components; turning
    round first keeps the share of one-way streets."""
    g = nx.DiGraph()
    g.add_nodes_from(junctions)
    for (a, b), kind in zip(streets, kinds, strict=True):
        g.add_edges_from([(a, b), (b, a)] if kind == "two-way" else
                         [(b, a)] if kind == "back" else [(a, b)])  # fmt: skip
    while not nx.is_strongly_connected(g):
        part = {s: k for k, comp in enumerate(nx.strongly_connected_components(g)) for s in comp}
        between = []
        for k, (a, b) in enumerate(streets):
            u, v = (b, a) if kinds[k] == "back" else (a, b)
            if kinds[k] != "two-way" and part[u] != part[v]:
                between.append((k, u, v))
        for k, u, v in between:
            g.remove_edge(u, v)
            if nx.has_path(g, u, v):
                kinds[k] = "ahead" if kinds[k] == "back" else "back"
                g.add_edge(v, u)
                break
            g.add_edge(u, v)
        else:
            k, u, v = between[0]
            kinds[k] = "two-way"
            g.add_edge(v, u)


def _middle(a: Station, b: Station) -> Station:
    (ra, ca), (rb, cb) = (map(int, s.id[1:].split("_")) for s in (a, b))
    sid = f"m{min(ra, rb)}_{min(ca, cb)}{'h' if ra == rb else 'v'}"
    return Station(sid, (a.x + b.x) / 2, (a.y + b.y) / 2)


def _border(rows: int, cols: int) -> list[tuple[str, tuple[int, int]]]:
    """Where a tree may hang: (border junction, outward direction), the south side west to
    east, the east side upward, the north side back west, the west side down; a corner
    junction appears once per side it is on."""
    south = [(f"j0_{c}", (0, -1)) for c in range(cols)]
    east = [(f"j{r}_{cols - 1}", (1, 0)) for r in range(rows)]
    north = [(f"j{rows - 1}_{c}", (0, 1)) for c in reversed(range(cols))]
    west = [(f"j{r}_0", (-1, 0)) for r in reversed(range(rows))]
    return south + east + north + west


def _tree(stations: dict[str, Station], segments: list[Segment], root: Station,
          outward: tuple[int, int], t: int, choose: Chooser) -> None:  # fmt: skip
    """Tree ``t`` of the module docstring, hung off ``root``, growing ``outward``."""
    n = choose(*TREE_SIZES)
    stem = choose(n // 2 + 1, n - 1)
    twigs = sorted(_subset(choose, stem - 1, n - stem))  # off the stem's inner stations
    dx, dy = outward
    ids = []
    for k in range(1, stem + 1):
        sid = f"t{t}_{k}"
        stations[sid] = Station(sid, root.x + dx * STEM_STEP * k, root.y + dy * STEM_STEP * k)
        segments.append(Segment(ids[-1] if ids else root.id, sid, bidirectional=True))
        ids.append(sid)
    roles = iter(["pick", "drop"] * n)
    for k in range(stem - 1):
        at = stations[ids[k]]
        stations[at.id] = Station(at.id, at.x, at.y, frozenset([next(roles)]))
        if k in twigs:
            side = TWIG_STEP if choose(0, 1) else -TWIG_STEP  # left or right of the stem
            sid = f"{at.id}b"
            stations[sid] = Station(sid, at.x + dy * side, at.y + dx * side,
                                    frozenset([next(roles)]))  # fmt: skip
            segments.append(Segment(at.id, sid, bidirectional=True))
    end = stations[ids[-1]]
    stations[end.id] = Station(end.id, end.x, end.y, frozenset(["charge" if t < 2 else "park"]))
