"""Manhattan grids of one-way aisles, the speed benchmark's layouts.

Rows are one-way, alternating east and west; every ``every``-th column is a one-way cross
aisle, alternating south and north; park stations sit on one-way sidings beside the
eastbound rows. Pick and drop locations are grid stations (a pick every ``pick_every``-th,
a drop location ``pick_every // 2`` after each), or, with ``spurs``, single-station
bidirectional dead-end spurs off those stations (an AGV standing in front of a spur blocks
its only exit).
"""

from __future__ import annotations

from agvsumo.layout import Layout, Segment, Station


def grid_layout(rows: int = 40, cols: int = 46, step: float = 8.0, every: int = 3,
                park_every: int = 4, pick_every: int = 10,
                spurs: bool = False) -> Layout:  # fmt: skip
    """A Manhattan grid (2,060 stations and 2,864 segments at the defaults; the benchmark's).

    Rows are one-way, alternating east and west (the bottom one eastbound, the top one
    westbound, so ``rows`` must be even); every ``every``-th column is one-way, alternating
    south and north (the first southbound, the last, which must be one of them, northbound).
    Every ``pick_every``-th grid station is a pick location, every ``pick_every``-th shifted
    by half of it a drop location; with ``spurs`` those stations get a single-station spur
    (bidirectional, 5 m, below and right of it) holding the pick or drop location instead
    (2,428 stations at the defaults). Park stations sit on one-way sidings 3 m beside the
    even rows, one every ``park_every`` segments, so parked AGVs block no road.
    """
    if pick_every < 2:
        raise ValueError(f"pick_every {pick_every!r} must be at least 2")
    stations, segments = _grid(rows, cols, step, every, park_every)
    half = pick_every // 2
    for k, st in enumerate(list(stations[: rows * cols])):
        kind = "pick" if k % pick_every == 0 else "drop" if k % pick_every == half else None
        if kind is None:
            continue
        if spurs:
            spur = f"{kind[0]}{st.id[1:]}"
            stations.append(Station(spur, st.x + 3.0, st.y - 4.0, frozenset({kind})))
            segments.append(Segment(st.id, spur, bidirectional=True))
        else:
            stations[k] = Station(st.id, st.x, st.y, frozenset({kind}))
    return Layout.build(f"{'spurgrid' if spurs else 'grid'}{len(stations)}", stations, segments)


def spur_grid(**options) -> Layout:
    """:func:`grid_layout` with every pick and drop location on a single-station spur."""
    return grid_layout(**options, spurs=True)


def _grid(rows, cols, step, every, park_every) -> tuple[list[Station], list[Segment]]:
    if min(rows, cols, every, park_every) < 1 or not step > 0:
        raise ValueError("rows, columns, cross-aisle and park spacing must be positive")
    if rows % 2 or (cols - 1) % every or ((cols - 1) // every) % 2 == 0:
        raise ValueError(
            f"a {rows} x {cols} grid with a cross aisle every {every} columns would not be "
            "strongly connected: rows must be even and (columns - 1) an odd multiple of it"
        )
    stations = [Station(f"g{i}_{j}", j * step, i * step) for i in range(rows) for j in range(cols)]
    segments = []
    for i in range(rows):
        for j in range(cols - 1):
            a, b = f"g{i}_{j}", f"g{i}_{j + 1}"
            segments.append(Segment(a, b) if i % 2 == 0 else Segment(b, a))
    for c, j in enumerate(range(0, cols, every)):
        for i in range(rows - 1):
            a, b = f"g{i + 1}_{j}", f"g{i}_{j}"
            segments.append(Segment(a, b) if c % 2 == 0 else Segment(b, a))
    for i in range(0, rows, 2):  # even rows run east
        for j in range(1, cols - 1, park_every):
            park = f"k{i}_{j}"
            stations.append(Station(park, (j + 0.5) * step, i * step + 3.0, frozenset({"park"})))
            segments += [Segment(f"g{i}_{j}", park), Segment(park, f"g{i}_{j + 1}")]
    return stations, segments
