"""The warehouse: the shipped layout (``python -m agvsumo generate warehouse``), and larger
or smaller ones of the same shape.

The warehouse is modelled on the test layout of the report (section 6.1, appendix A):

* 56 pick and 50 drop locations. Picks p7..p56 each have the drop location of the same
  number beside them, on a one-way siding off a main aisle (aisle -> pick -> drop -> aisle),
  ten sidings per aisle, alternately above and below it.
* Five eastbound aisles between a southbound west spine and a northbound east spine; a
  westbound return aisle on top (with twelve parking sidings) and an eastbound aisle at the
  bottom close the loop: mostly one-way loops, no crossing segments.
* The six lowest pick locations p1..p6 sit on a loop of their own below the bottom aisle,
  with no drop location connected and none near (the report's starvation test).
* Five charge stations (also park stations) on bidirectional dead-end spurs off the west
  spine: the layout's few bidirectional segments, with U-turns at their ends.
"""

from __future__ import annotations

from itertools import combinations, pairwise

from agvsumo.layout import Layout, Segment, Station

ROWS = 5  # main aisles
SIDINGS = 10  # pick/drop sidings per aisle
STEP = 8.0  # m between aisle stations
ROW_GAP = 20.0  # m between aisles
SIDE = 6.0  # m from an aisle to its sidings
REMOTE = 6  # the remote pick locations p1..p6


def warehouse_layout(aisles: int = ROWS, sidings: int = SIDINGS, step: float = STEP,
                     source: str | None = None) -> Layout:  # fmt: skip
    """The warehouse (see the module docstring): ``aisles`` eastbound main aisles with
    ``sidings`` pick/drop sidings each, ``step`` metres between aisle stations; the
    defaults are the shipped one."""
    if aisles < 1 or sidings < REMOTE + 3 or not step > 0:
        raise ValueError(
            f"a warehouse needs at least 1 aisle, {REMOTE + 3} sidings per aisle and a "
            f"positive step (got {aisles}, {sidings}, {step})"
        )
    plan = _Plan()
    east_x, west_x = step * (sidings + 1), -step  # 88 and -8: the east and west spines
    _aisles(plan, aisles, sidings, step, east_x, west_x)
    _outer_aisles(plan, aisles, sidings, step, east_x, west_x)
    # charge stations on bidirectional dead-end spurs west of the west spine
    for r in range(aisles):
        c = plan.st(f"c{r + 1}", west_x - step, ROW_GAP * r, "park", "charge")
        plan.seg(f"w{r}", c, bidirectional=True)
    return Layout.build("warehouse", plan.stations, plan.segments, source=source)


class _Plan:
    """The stations and segments of a layout being drawn, in the order they are added."""

    def __init__(self):
        self.stations: list[Station] = []
        self.segments: list[Segment] = []

    def st(self, sid: str, x: float, y: float, *types: str) -> str:
        self.stations.append(Station(sid, x, y, frozenset(types)))
        return sid

    def seg(self, a: str, b: str, bidirectional: bool = False) -> None:
        self.segments.append(Segment(a, b, None, None, bidirectional))

    def chain(self, ids: list[str]) -> None:
        for a, b in pairwise(ids):
            self.seg(a, b)


def _aisles(plan: _Plan, aisles: int, sidings: int, step: float, east_x: float,
            west_x: float) -> None:  # fmt: skip
    """The eastbound main aisles with their pick/drop sidings (p7, d7, ...), and the two
    spines joining them."""
    st, chain, seg = plan.st, plan.chain, plan.seg
    number = REMOTE + 1  # picks p1..p6 are the remote ones
    for r in range(aisles):
        y = ROW_GAP * r
        aisle = [st(f"r{r}a{k}", step * k, y) for k in range(sidings + 1)]
        chain(aisle)
        for k in range(sidings):
            side = SIDE if k % 2 == 0 else -SIDE
            p = st(f"p{number}", step * k, y + side, "pick")
            d = st(f"d{number}", step * (k + 1), y + side, "drop")
            chain([aisle[k], p, d, aisle[k + 1]])
            number += 1
    west = [st(f"w{r}", west_x, ROW_GAP * r) for r in range(aisles)]
    east = [st(f"e{r}", east_x, ROW_GAP * r) for r in range(aisles)]
    for r in range(aisles):
        seg(west[r], f"r{r}a0")
        seg(f"r{r}a{sidings}", east[r])
    chain(east)
    chain(west[::-1])


def _outer_aisles(plan: _Plan, aisles: int, sidings: int, step: float, east_x: float,
                  west_x: float) -> None:  # fmt: skip
    """The westbound top aisle with its parking sidings, the eastbound bottom aisle and the
    remote loop with p1..p6 below it."""
    st, chain, seg = plan.st, plan.chain, plan.seg
    west_top, east_top = f"w{aisles - 1}", f"e{aisles - 1}"
    top_y = ROW_GAP * (aisles - 1) + 16.0
    top = [st(f"t{j}", east_x - step * j, top_y) for j in range(sidings + 3)]
    seg(east_top, top[0])
    chain(top)
    seg(top[-1], west_top)
    for j in range(len(top) - 1):
        k = st(f"k{j + 1}", east_x - step * j - step / 2, top_y + SIDE, "park")
        chain([top[j], k, top[j + 1]])
    bottom = [st(f"b{j}", west_x + step * j, -16.0) for j in range(sidings + 3)]
    seg("w0", bottom[0])
    chain(bottom)
    seg(bottom[-1], "e0")
    # the remote loop, far below every drop location
    v1, v2 = st("v1", step, -32.0), st("v2", step * sidings, -32.0)
    south = [st(f"s{j}", step * (j + 1), -48.0) for j in range(sidings)]
    chain([bottom[2], v1, south[0]])
    chain(south)
    chain([south[-1], v2, bottom[sidings + 1]])
    for n, j in enumerate(range(2, 2 + REMOTE), start=1):
        p = st(f"p{n}", step * (j + 1) + step / 2, -48.0 - SIDE, "pick")
        chain([south[j], p, south[j + 1]])


def crossings(layout: Layout) -> list[tuple[Segment, Segment]]:
    """Pairs of segments whose lines cross or touch away from a shared station."""

    def orient(p, q, r) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    def pts(s: Segment):
        a, b = layout.stations[s.start], layout.stations[s.end]
        return (a.x, a.y), (b.x, b.y)

    found = []
    for s, t in combinations(layout.segments, 2):
        if {s.start, s.end} & {t.start, t.end}:
            continue
        p1, p2 = pts(s)
        q1, q2 = pts(t)
        if (
            max(p1[0], p2[0]) < min(q1[0], q2[0])
            or max(q1[0], q2[0]) < min(p1[0], p2[0])
            or max(p1[1], p2[1]) < min(q1[1], q2[1])
            or max(q1[1], q2[1]) < min(p1[1], p2[1])
        ):
            continue
        d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
        d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
        if d1 * d2 <= 0 and d3 * d4 <= 0:
            found.append((s, t))
    return found
