"""A layout as the traffic rules see it, worked out once: zones, dead-end regions, capacity.

A *zone* is a set of stations and segment directions that AGVs use as one resource; an AGV
is inside a zone while it stands on one of its stations, drives one of its directions, or
its body still covers one. Three kinds:

* ``chain`` -- a bidirectional segment, or a run of them joined at stations where nothing
  else meets, in the layout's core: one track, one AGV at a time (no head-on meeting). Its
  stations are the inner ones (where only its own segments meet).
* ``region`` -- a dead-end region: a part of the layout that every way in and every way out
  passes through one station, its *mouth*. In the undirected graph of the layout, the
  *core* is the 2-core (what is left after removing stations of degree one again and again:
  every station on a cycle, and the corridors between cycles); each connected part outside
  it is a tree hanging off one core station by one segment. A dead-end spur of any number
  of stations, a branching tree of bidirectional segments, a single-station spur off a
  one-way aisle: each is a region. Trees have no cycle, so every segment in a region is
  bidirectional (the layout is strongly connected), and AGVs cannot pass each other in it:
  a region holds one AGV at a time. A layout that is one tree has no core; its core is
  then one station (the one with the most segments, the first in file order on a tie).
* ``block`` -- a block of the layout (openTCS's blocks): ``single-vehicle``, one AGV at a
  time; ``same-direction``, several only if they entered it by the same segment direction
  (openTCS's rule for these blocks).

Capacity: the largest fleet the rules keep deadlock-free (see ``docs/running.md``). Count
the core's *units*: each core station is one unit, except that the inner stations of a
chain, and the core stations of a single-vehicle block, are one unit together (one AGV
there keeps the others out). With at most ``units - 1`` AGVs a unit of the core is always
free, even with every AGV in the core; regions only add room.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx

from agvsumo.errors import AgvsumoError
from agvsumo.layout import Layout

CHAIN, REGION, BLOCK = "chain", "region", "block"


@dataclass(frozen=True)
class Zone:
    """Stations and directions used as one resource; ``id`` is ``kind:name``."""

    id: str
    kind: str
    stations: frozenset[str]  # standing on one of these is being inside
    directions: frozenset[tuple[str, str]]  # driving one of these is being inside
    shared: bool = False  # a same-direction block: several AGVs, by one way in
    mouth: str | None = None  # a region's mouth


class Topology:
    """Zones, regions and capacity of one layout (see the module doc)."""

    def __init__(self, layout: Layout):
        self.layout = layout
        undirected = nx.Graph(layout.graph.to_undirected(as_view=True))
        core = set(nx.k_core(undirected, 2)) if undirected.number_of_edges() else set()
        if not core:  # a tree: one station stands for the core
            core = {max(layout.stations, key=lambda s: undirected.degree(s))}
        self.core = frozenset(core)
        zones = [*self._regions(undirected), *self._chains(), *self._blocks()]
        self.zones: dict[str, Zone] = {z.id: z for z in zones}
        self.regions = [z for z in zones if z.kind == REGION]
        self.region_of = {s: z for z in self.regions for s in z.stations}
        by_station: dict[str, list[str]] = {}
        by_direction: dict[tuple[str, str], list[str]] = {}
        for z in zones:
            for s in z.stations:
                by_station.setdefault(s, []).append(z.id)
            for d in z.directions:
                by_direction.setdefault(d, []).append(z.id)
        #: the zones a station is in (standing there is being inside them)
        self.station_zones = {s: tuple(sorted(ids)) for s, ids in by_station.items()}
        #: the zones an AGV is inside once it drives a direction (it or its end station)
        self.enters: dict[tuple[str, str], tuple[str, ...]] = {}
        for u, v, _ in layout.directions():
            ids = set(by_direction.get((u, v), ())) | set(by_station.get(v, ()))
            if ids:
                self.enters[u, v] = tuple(sorted(ids))
        #: bidirectional directions (both ways of every two-way segment)
        self.two_way = frozenset(d for seg in layout.segments if seg.bidirectional
                                 for d in seg.directions())  # fmt: skip
        self.units = self._units()
        self.capacity = max(1, self.units - 1)

    # ------------------------------------------------------------ zones

    def _regions(self, undirected: nx.Graph) -> list[Zone]:
        outside = undirected.subgraph(s for s in undirected if s not in self.core)
        order = {s: k for k, s in enumerate(self.layout.stations)}
        parts = sorted(nx.connected_components(outside), key=lambda c: min(order[s] for s in c))
        regions = []
        for k, part in enumerate(parts):
            (mouth,) = {n for s in part for n in undirected[s] if n in self.core}
            g = self.layout.graph
            dirs = frozenset(d for s in part for d in (*g.in_edges(s), *g.out_edges(s)))
            regions.append(Zone(f"{REGION}:{k}", REGION, frozenset(part), dirs, mouth=mouth))
        return regions

    def _chains(self) -> list[Zone]:
        """Runs of bidirectional core segments joined where nothing else meets."""
        g = self.layout.graph
        bidi = [s for s in self.layout.segments
                if s.bidirectional and s.start in self.core and s.end in self.core]  # fmt: skip
        joins = nx.Graph()
        joins.add_nodes_from(range(len(bidi)))
        incident: dict[str, list[int]] = {}
        for i, seg in enumerate(bidi):
            incident.setdefault(seg.start, []).append(i)
            incident.setdefault(seg.end, []).append(i)
        inner = set()
        for station, segs in incident.items():
            # joined only where nothing else meets: exactly two segments, both bidirectional
            if len(segs) == 2 and g.degree(station) == 4:
                joins.add_edge(*segs)
                inner.add(station)
        chains = []
        for k, comp in enumerate(sorted(nx.connected_components(joins), key=min)):
            dirs = frozenset(d for i in comp for d in bidi[i].directions())
            stations = frozenset(s for d in dirs for s in d if s in inner)
            chains.append(Zone(f"{CHAIN}:{k}", CHAIN, stations, dirs))
        return chains

    def _blocks(self) -> list[Zone]:
        return [
            Zone(
                f"{BLOCK}:{b.id}",
                BLOCK,
                frozenset(b.stations),
                frozenset(b.directions),
                shared=b.type == "same-direction",
            )
            for b in self.layout.blocks
        ]

    # ------------------------------------------------------------ capacity and starts

    def _units(self) -> int:
        """Core stations, the inner stations of each chain and the core stations of each
        single-vehicle block counted as one unit together."""
        groups = nx.Graph()
        groups.add_nodes_from(self.core)
        for z in self.zones.values():
            members = sorted(s for s in z.stations if s in self.core)
            if z.kind == REGION or z.shared or len(members) < 2:
                continue
            nx.add_path(groups, members)
        return nx.number_connected_components(groups)

    def exclusive_zones(self, station: str) -> tuple[str, ...]:
        """The zones of ``station`` that hold one AGV at a time."""
        return tuple(z for z in self.station_zones.get(station, ()) if not self.zones[z].shared)

    def start_stations(
        self, preferred: list[str], n: int, given: tuple[str, ...] = ()
    ) -> list[str]:
        """``given`` (as they are), then the first of ``preferred`` (station ids in order of
        preference) that keep one AGV per zone that holds one, ``n`` in all; fewer if the
        layout has no more such places."""
        chosen = list(given[:n])
        taken = {z for s in chosen for z in self.exclusive_zones(s)}
        for sid in preferred:
            if len(chosen) >= n:
                break
            if sid in chosen:
                continue
            zones = self.exclusive_zones(sid)
            if taken.intersection(zones):
                continue
            chosen.append(sid)
            taken.update(zones)
        return chosen

    def check_capacity(self, n: int) -> None:
        """A one-line error if ``n`` AGVs are more than the layout's capacity."""
        if n > self.capacity:
            layout = self.layout
            raise AgvsumoError(
                f"{layout.source or layout.name}: {n} AGVs are more than the traffic rules "
                f"keep deadlock-free on this layout: at most {self.capacity} "
                f"({self.describe()})"
            )

    def check_fleet(self, starts: list[str]) -> None:
        """A one-line error if the fleet is larger than the capacity, or two AGVs would
        start in one zone that holds one AGV at a time."""
        self.check_capacity(len(starts))
        seen: dict[str, str] = {}
        for s in starts:
            for z in self.exclusive_zones(s):
                if z in seen:
                    raise AgvsumoError(
                        f"{self.layout.source or self.layout.name}: start stations "
                        f"{seen[z]!r} and {s!r} are both in {z}, which holds one AGV at a time"
                    )
                seen[z] = s

    def describe(self) -> str:
        """One line: core, regions, chains, blocks and capacity."""
        kinds = [z.kind for z in self.zones.values()]
        return (
            f"core {len(self.core)} stations, {kinds.count(REGION)} dead-end regions "
            f"({sum(len(z.stations) for z in self.regions)} stations), {kinds.count(CHAIN)} "
            f"one-track chains, {kinds.count(BLOCK)} blocks; capacity {self.capacity} AGVs"
        )
