"""Deterministic generators of the shipped and benchmark layouts.

``python tools/layouts.py`` (re)writes the warehouse: ``networks/warehouse.xml``, its
network ``networks/warehouse.net.xml`` and the scenario ``scenarios/warehouse.sumocfg``
(with its routes and agvsumo settings). A test regenerates them and compares the bytes.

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

import argparse
import sys
from itertools import combinations, pairwise
from pathlib import Path

from agvsumo.convert import convert_layout
from agvsumo.generate import grid_layout  # noqa: F401 (the benchmark grid, here for the tools)
from agvsumo.layout import Layout, Segment, Station, read_layout, write_layout

ROOT = Path(__file__).resolve().parent.parent

ROWS = 5  # main aisles
SIDINGS = 10  # pick/drop sidings per aisle
STEP = 8.0  # m between aisle stations
ROW_GAP = 20.0  # m between aisles
SIDE = 6.0  # m from an aisle to its sidings


def warehouse_layout(source: str | None = None) -> Layout:
    """The shipped warehouse layout (see the module docstring)."""
    stations: list[Station] = []
    segments: list[Segment] = []

    def st(sid: str, x: float, y: float, *types: str) -> str:
        stations.append(Station(sid, x, y, frozenset(types)))
        return sid

    def seg(a: str, b: str, bidirectional: bool = False) -> None:
        segments.append(Segment(a, b, None, None, bidirectional))

    def chain(ids: list[str]) -> None:
        for a, b in pairwise(ids):
            seg(a, b)

    east_x = STEP * (SIDINGS + 1)  # 88: the east spine
    west_x = -STEP  # -8: the west spine
    number = 7  # picks p1..p6 are the remote ones
    for r in range(ROWS):
        y = ROW_GAP * r
        aisle = [st(f"r{r}a{k}", STEP * k, y) for k in range(SIDINGS + 1)]
        chain(aisle)
        for k in range(SIDINGS):
            side = SIDE if k % 2 == 0 else -SIDE
            p = st(f"p{number}", STEP * k, y + side, "pick")
            d = st(f"d{number}", STEP * (k + 1), y + side, "drop")
            chain([aisle[k], p, d, aisle[k + 1]])
            number += 1
    west = [st(f"w{r}", west_x, ROW_GAP * r) for r in range(ROWS)]
    east = [st(f"e{r}", east_x, ROW_GAP * r) for r in range(ROWS)]
    for r in range(ROWS):
        seg(west[r], f"r{r}a0")
        seg(f"r{r}a{SIDINGS}", east[r])
    chain(east)
    chain(west[::-1])
    # top: westbound return aisle with parking sidings above it
    top_y = ROW_GAP * (ROWS - 1) + 16.0
    top = [st(f"t{j}", east_x - STEP * j, top_y) for j in range(SIDINGS + 3)]
    seg(east[-1], top[0])
    chain(top)
    seg(top[-1], west[-1])
    for j in range(len(top) - 1):
        k = st(f"k{j + 1}", east_x - STEP * j - STEP / 2, top_y + SIDE, "park")
        chain([top[j], k, top[j + 1]])
    # bottom: eastbound aisle from the west spine to the east spine
    bottom = [st(f"b{j}", west_x + STEP * j, -16.0) for j in range(SIDINGS + 3)]
    seg(west[0], bottom[0])
    chain(bottom)
    seg(bottom[-1], east[0])
    # the remote loop with p1..p6, far below every drop location
    v1, v2 = st("v1", STEP, -32.0), st("v2", STEP * SIDINGS, -32.0)
    south = [st(f"s{j}", STEP * (j + 1), -48.0) for j in range(SIDINGS)]
    chain([bottom[2], v1, south[0]])
    chain(south)
    chain([south[-1], v2, bottom[SIDINGS + 1]])
    for n, j in enumerate(range(2, 8), start=1):
        p = st(f"p{n}", STEP * (j + 1) + STEP / 2, -48.0 - SIDE, "pick")
        chain([south[j], p, south[j + 1]])
    # charge stations on bidirectional dead-end spurs west of the west spine
    for r in range(ROWS):
        c = st(f"c{r + 1}", west_x - STEP, ROW_GAP * r, "park", "charge")
        seg(west[r], c, bidirectional=True)
    return Layout.build("warehouse", stations, segments, source=source)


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


def write_warehouse(root: Path = ROOT) -> list[Path]:
    """Write the warehouse layout, network and scenario under ``root``."""
    layout_path = root / "networks" / "warehouse.xml"
    layout_path.parent.mkdir(parents=True, exist_ok=True)
    write_layout(warehouse_layout(), layout_path)
    layout = read_layout(layout_path)
    net, cfg = convert_layout(layout, root / "scenarios", root / "networks")
    scen = root / "scenarios"
    return [layout_path, net, cfg, scen / "warehouse.rou.xml", scen / "warehouse.agvsumo.toml"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=ROOT, help="project folder to write into")
    args = parser.parse_args(argv)
    for path in write_warehouse(args.root):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
