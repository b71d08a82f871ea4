"""Transports: where they come from, how their priority grows, and the packets they move.

Random demand (report 5.2, 6.2.2): each step, every pick location without a waiting
transport gets a new one with probability ``1 - exp(-rate * dt)``, ``rate`` being the
*creation rate per simulated second* of one pick location, so the load does not depend on
the step length ``dt``. The report's creationPercentage (0.00007 per time step) is the same
quantity per report step; see ``docs/transports.md`` for the mapping. Priority is uniform
over 1..10, the drop location uniform over all drop locations.

Replay demand: a CSV with the columns ``time,pick,drop,priority``; each row appears at its
time, whatever waits at its pick location already (a pick location may then hold several
packets, picked one at a time), so every controller faces exactly the same demand.

A dropped packet stays on its drop location until it is removed, with probability
``deletion`` per step (report 5.2, default 0.9). A drop location holds one packet: an AGV
that arrives while the previous packet is still there waits on the station, loaded, until
it has gone, and only then drops (dwell time included).

Priority growth (report 4.3.2): a transport keeps its initial priority for a time ``T``,
then gains 1 at age ``T``, ``1.5 T``, ``2 T``, ... up to 10. The report bases ``T`` on "the
time an AGV needs to cover the full length of the environment"; we take the layout's
diameter (its longest shortest route) at the AGV's top speed. Every controller sees the
same priorities: they are computed here, from the transport's age only.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from agvsumo.errors import ScenarioError
from agvsumo.files import write_atomically
from agvsumo.layout import Layout

MAX_PRIORITY = 10

WAITING, PICKING, CARRIED, DROPPED = "waiting", "picking", "carried", "dropped"
#: the drop of a transport a master control picks (VDA 5050): where it is dropped
OPEN_DROP = ""


def grown_priority(initial: int, age: float, period: float) -> int:
    """The priority of a transport of ``age`` seconds (report 4.3.2, figure 4.6).

    >>> [grown_priority(7, a, 100.0) for a in (0, 99, 100, 149, 150, 200, 1000)]
    [7, 7, 8, 8, 9, 10, 10]
    """
    if period <= 0 or age < period:
        return initial
    steps = 1 + int((age - period) // (period / 2))
    return min(MAX_PRIORITY, initial + steps)


@dataclass
class Transport:
    id: str
    pick: str
    drop: str
    initial_priority: int
    created: float
    state: str = WAITING
    agv: str | None = None

    def priority(self, now: float, period: float) -> int:
        return grown_priority(self.initial_priority, now - self.created, period)


@dataclass(frozen=True)
class Demand:
    """One transport to create: at ``time``, from ``pick`` to ``drop``."""

    time: float
    pick: str
    drop: str
    priority: int


def _check_rate(rate: float) -> None:
    if not (math.isfinite(rate) and rate >= 0):
        raise ScenarioError(f"creation rate {rate!r} must be a number >= 0")


class RandomDemand:
    """Creation with a probability per pick location (report 5.2)."""

    def __init__(self, layout: Layout, rate: float, rng: np.random.Generator):
        _check_rate(rate)
        self.picks = layout.picks
        self.drops = layout.drops
        self.rate = rate
        self.rng = rng

    def due(self, now: float, dt: float, busy_picks: Callable[[], set[str]]) -> list[Demand]:
        """The transports created in the step ending at ``now``; ``busy_picks`` gives the
        pick locations that already have a waiting transport (asked only when needed)."""
        p = -math.expm1(-self.rate * dt)
        hits = np.flatnonzero(self.rng.random(len(self.picks)) < p)
        if not hits.size:
            return []
        busy = busy_picks()
        out = []
        for i in hits:
            pick = self.picks[i]
            if pick not in busy:
                drop = self.drops[int(self.rng.integers(len(self.drops)))]
                out.append(Demand(now, pick, drop, int(self.rng.integers(1, MAX_PRIORITY + 1))))
        return out


class ReplayDemand:
    """Transports read from a CSV (``time,pick,drop,priority``)."""

    def __init__(self, layout: Layout, path: str | Path):
        self.rows = read_demand(layout, path)
        self._next = 0

    def due(self, now: float, dt: float, busy_picks: Callable[[], set[str]]) -> list[Demand]:
        out = []
        while self._next < len(self.rows) and self.rows[self._next].time <= now + 1e-9:
            out.append(self.rows[self._next])
            self._next += 1
        return out


def read_demand(layout: Layout, path: str | Path) -> list[Demand]:
    """Read and check a demand CSV; errors name the file and the line."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError("no such demand file", str(path))
    rows: list[Demand] = []
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        need = ["time", "pick", "drop", "priority"]
        if reader.fieldnames is None or [c.strip() for c in reader.fieldnames][:4] != need:
            raise ScenarioError(f"the header must be {','.join(need)}", str(path), 1)
        for line, row in enumerate(reader, start=2):
            try:
                time = float(row["time"])
                prio = int(row["priority"])
            except (TypeError, ValueError):
                raise ScenarioError(
                    f"time={row['time']!r} / priority={row['priority']!r} is not a number",
                    str(path),
                    line,
                ) from None
            pick, drop = row["pick"].strip(), row["drop"].strip()
            if not math.isfinite(time) or time < 0:
                raise ScenarioError(f"time {row['time']!r} must be >= 0", str(path), line)
            if not 1 <= prio <= MAX_PRIORITY:
                raise ScenarioError(f"priority {prio} is not in 1..10", str(path), line)
            if pick not in layout.stations or not layout.stations[pick].is_pick:
                raise ScenarioError(f"{pick!r} is not a pick location", str(path), line)
            if drop not in layout.stations or not layout.stations[drop].is_drop:
                raise ScenarioError(f"{drop!r} is not a drop location", str(path), line)
            if rows and time < rows[-1].time:
                raise ScenarioError(f"time {time} is before the previous row's", str(path), line)
            rows.append(Demand(time, pick, drop, prio))
    return rows


def generate_demand(
    layout: Layout, rate: float, duration: float, rng: np.random.Generator, dt: float = 1.0
) -> list[Demand]:
    """Open-loop demand for replay: each step every pick location gets a transport with
    probability ``1 - exp(-rate * dt)``, *whether or not one waits there already* (unlike
    :class:`RandomDemand`, whose creation depends on what the controller has picked up),
    so the rows depend on the layout, the rate, the duration and the seed only."""
    _check_rate(rate)
    picks, drops = layout.picks, layout.drops
    p = -math.expm1(-rate * dt)
    rows = []
    for step in range(1, round(duration / dt) + 1):
        for i in np.flatnonzero(rng.random(len(picks)) < p):
            drop = drops[int(rng.integers(len(drops)))]
            rows.append(Demand(step * dt, picks[i], drop, int(rng.integers(1, MAX_PRIORITY + 1))))
    return rows


def write_demand_rows(rows: list[Demand], path: str | Path) -> None:
    """Write demand rows in the replay format (atomically: a kill leaves no half file)."""

    def write(tmp: Path) -> None:
        with tmp.open("w", newline="") as fh:
            out = csv.writer(fh)
            out.writerow(["time", "pick", "drop", "priority"])
            for r in rows:
                out.writerow([repr(r.time), r.pick, r.drop, r.priority])

    write_atomically(path, write)


def write_demand(transports: list[Transport], path: str | Path) -> None:
    """Write transports in the replay format, so another run can face the same demand."""
    ordered = sorted(transports, key=lambda t: (t.created, int(t.id.removeprefix("t"))))
    rows = [Demand(t.created, t.pick, t.drop, t.initial_priority) for t in ordered]
    write_demand_rows(rows, path)


@dataclass
class TransportBook:
    """All transports of a run and the packets lying on drop locations."""

    layout: Layout
    period: float  # T of the priority growth
    deletion: float
    rng: np.random.Generator
    all: dict[str, Transport] = field(default_factory=dict)
    open: dict[str, Transport] = field(default_factory=dict)  # not yet picked up
    dropped_packets: dict[str, str] = field(default_factory=dict)  # drop station -> transport

    def create(self, demand: Demand, now: float) -> Transport:
        t = Transport(f"t{len(self.all)}", demand.pick, demand.drop, demand.priority, now)
        self.all[t.id] = t
        self.open[t.id] = t
        return t

    def busy_picks(self) -> set[str]:
        return {t.pick for t in self.open.values()}

    # a transport's life at the stations: waiting -> picking -> carried -> dropped

    def start_pick(self, tid: str, agv: str, station: str) -> Transport | None:
        """``agv`` starts picking ``tid`` up at ``station``; None if ``tid`` does not wait
        there."""
        t = self.open.get(tid)
        if t is None or t.pick != station:
            return None
        del self.open[tid]
        t.state, t.agv = PICKING, agv
        return t

    def finish_pick(self, tid: str) -> Transport:
        t = self.all[tid]
        t.state = CARRIED
        return t

    def drop_free(self, station: str) -> bool:
        """No dropped packet lies on ``station``: a packet may be put down there."""
        return station not in self.dropped_packets

    def finish_drop(self, tid: str, station: str) -> Transport:
        t = self.all[tid]
        t.state, t.drop = DROPPED, station  # (an open drop becomes this one)
        self.dropped_packets[station] = tid
        return t

    def remove_packets(self) -> list[tuple[str, str]]:
        """Remove each dropped packet with probability ``deletion``; returns (station, id)."""
        if not self.dropped_packets:
            return []
        stations = list(self.dropped_packets)
        draws = self.rng.random(len(stations))
        gone = [
            (s, self.dropped_packets[s])
            for s, u in zip(stations, draws, strict=True)
            if u < self.deletion
        ]
        for s, _ in gone:
            del self.dropped_packets[s]
        return gone
