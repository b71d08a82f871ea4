"""Where the fleet spent its time: per station and per segment direction, for heatmaps.

Kept as intervals and counts at the moments the fleet's state changes (an AGV stands, sets
off, starts or stops waiting for a reservation, its front leaves a segment), never per
step, so it costs nothing while AGVs cruise. Per station: seconds AGVs stood on it, seconds
AGVs stood on it waiting for a reservation (where queues form), and seconds AGVs waited
for it (which station they were refused: the bottleneck). Per direction: how many times an
AGV drove it to its end. ``python -m agvsumo heatmap RUN_DIR`` draws them.
"""

from __future__ import annotations

from collections import Counter

import pandas as pd

from agvsumo.fleet.agv import Agv, Direction

STATION_COLUMNS = ["station", "occupied_s", "waiting_at_s", "waited_for_s"]
SEGMENT_COLUMNS = ["from", "to", "passes"]


class Usage:
    def __init__(self, stations, zone_ids: frozenset[str]):
        self.stations = list(stations)
        self.zone_ids = zone_ids
        self.occupied: Counter[str] = Counter()
        self.waiting_at: Counter[str] = Counter()
        self.waited_for: Counter[str] = Counter()
        self.passes: Counter[Direction] = Counter()
        self._stood: dict[int, tuple[str, float]] = {}  # AGV -> (station, since)
        self._waits: dict[int, tuple[str, tuple[str, ...], float]] = {}  # (at, for, since)
        self.stands = 0  # times an AGV began to stand (the intervals of occupied)
        self._started: set[int] = set()

    def start(self, agvs: list[Agv]) -> None:
        """The AGVs stand at their start stations at time 0, at the end of a direction
        they did not drive."""
        for agv in agvs:
            self.stand(agv, 0.0)
        self._started = {agv.index for agv in agvs}

    def stand(self, agv: Agv, now: float) -> None:
        self._stood[agv.index] = (agv.path[0][1], now)
        self.stands += 1

    def go(self, agv: Agv, now: float) -> None:
        stood = self._stood.pop(agv.index, None)
        if stood is not None:
            self.occupied[stood[0]] += now - stood[1]

    def passed(self, agv: Agv) -> None:
        """Its front has left the direction it drove (``agv.prev``) for the next."""
        if agv.index in self._started:
            self._started.discard(agv.index)  # its start direction: not driven
        else:
            self.passes[agv.prev] += 1

    def wait_starts(self, agv: Agv, need: tuple[str, ...], now: float) -> None:
        wanted = tuple(r for r in need if r not in self.zone_ids)
        self._waits[agv.index] = (agv.at, wanted, now)

    def wait_ends(self, agv: Agv, now: float) -> None:
        wait = self._waits.pop(agv.index, None)
        if wait is not None:
            at, wanted, since = wait
            if at is not None:  # (None: queued in a lane, not on a station)
                self.waiting_at[at] += now - since
            for s in wanted:
                self.waited_for[s] += now - since

    def tables(self, now: float) -> dict[str, pd.DataFrame]:
        """``stations`` and ``segments``, intervals still open counted up to ``now``."""
        occupied, waiting_at, waited_for = (
            Counter(self.occupied), Counter(self.waiting_at), Counter(self.waited_for))  # fmt: skip
        for station, since in self._stood.values():
            occupied[station] += now - since
        for at, wanted, since in self._waits.values():
            if at is not None:
                waiting_at[at] += now - since
            for s in wanted:
                waited_for[s] += now - since
        stations = pd.DataFrame(
            [(s, occupied[s], waiting_at[s], waited_for[s]) for s in self.stations],
            columns=STATION_COLUMNS,
        )
        segments = pd.DataFrame(
            [(u, v, n) for (u, v), n in sorted(self.passes.items())], columns=SEGMENT_COLUMNS
        )
        return {"stations": stations, "segments": segments}
