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
  a region holds one AGV at a time (the fleet lets one of more than one station hold
  several, last in, first out: :meth:`Topology.stacked`). A layout that is one tree has
  no core; its core is then one station (the one with the most segments, the first in
  file order on a tie).
* ``block`` -- a block of the layout (openTCS's blocks): ``single-vehicle``, one AGV at a
  time; ``same-direction``, several only if they all drive it one way. A block's member
  directions that follow each other (the end of one is the start of the next, not turning
  back onto the same segment) go one way; an AGV inside drives one way once it drives a
  member direction, and may not enter a member direction of another way while another
  AGV inside drives that one. (openTCS lets AGVs share such a block when they entered by
  the same path; this is the same for a block with one way in per direction, and also
  right for blocks entered at several stations.)

Capacity: the largest fleet the rules keep deadlock-free (see ``docs/running.md``). The
stations fall into *units* that hold one AGV each: every station is a unit of its own,
except that the stations of a region, the inner stations of a chain and the stations of a
single-vehicle block are one unit together (one AGV there keeps the others out). AGVs can
only lock each other in for good by filling a *trap*: units, each holding an AGV, out of
which none can drive into a unit outside. The capacity is one AGV fewer than the smallest
trap (:meth:`Topology._trap`): in a layout without blocks that is every unit, so the fleet
may be one smaller than the number of units; a single-vehicle block driven one way can
make a part of the layout a trap on its own. A layout that is a tree takes one AGV: two
could never pass each other.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field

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
    shared: bool = False  # a same-direction block: several AGVs, all one way
    mouth: str | None = None  # a region's mouth
    #: a same-direction block: each member direction's way (directions that follow each
    #: other, other than turning back, go the same way)
    senses: Mapping[tuple[str, str], int] = field(default_factory=dict)


class Topology:
    """Zones, regions and capacity of one layout (see the module doc)."""

    def __init__(self, layout: Layout):
        self.layout = layout
        undirected = nx.Graph(layout.graph.to_undirected(as_view=True))
        core = set(nx.k_core(undirected, 2)) if undirected.number_of_edges() else set()
        #: the layout is a tree: AGVs can pass each other nowhere
        self.tree = not core
        if self.tree:  # one station stands for the core
            core = {max(layout.stations, key=lambda s: undirected.degree(s))}
        self.core = frozenset(core)
        zones = [*self._regions(undirected), *self._chains(), *self._blocks()]
        self.zones: dict[str, Zone] = {z.id: z for z in zones}
        self.regions = [z for z in zones if z.kind == REGION]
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
        #: stations grouped into units, each holding one AGV at the most (see _units)
        self.units = self._units()
        self.unit_of = {s: k for k, unit in enumerate(self.units) for s in unit}
        #: the fewest units a fleet must fill to trap itself (see _trap)
        self.trap = self._trap()
        self.capacity = 1 if self.tree else max(1, self.trap - 1)
        #: a stack's stations (:meth:`stacked`; none here): segments from the mouth, the
        #: station towards the mouth, and the stations at and below each (its subtree)
        self.depth: dict[str, int] = {}
        self.parent: dict[str, str] = {}
        self.below: dict[str, frozenset[str]] = {}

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
        zones = []
        for b in self.layout.blocks:
            shared = b.type == "same-direction"
            zones.append(Zone(f"{BLOCK}:{b.id}", BLOCK, frozenset(b.stations),
                              frozenset(b.directions), shared=shared,
                              senses=_senses(b.directions) if shared else {}))  # fmt: skip
        return zones

    # ------------------------------------------------------------ capacity and starts

    def _units(self) -> list[frozenset[str]]:
        """Stations grouped into units: the stations of each zone that holds one AGV at a
        time (a region, the inner stations of a chain, a single-vehicle block) are one unit
        together, overlapping zones merged; every other station is a unit of its own."""
        groups = nx.Graph()
        groups.add_nodes_from(self.layout.stations)
        for z in self.zones.values():
            if not z.shared:
                nx.add_path(groups, sorted(z.stations))
        order = {s: k for k, s in enumerate(self.layout.stations)}
        parts = nx.connected_components(groups)
        return sorted((frozenset(p) for p in parts), key=lambda p: min(order[s] for s in p))

    def _trap(self) -> int:
        """The fewest units AGVs must fill so that none of them can move: a lower bound on
        the size of every *trap*, a set of units, each holding an AGV, out of which no AGV
        can drive into a unit outside it.

        From a unit, an AGV can drive into the units its ways out lead to, those it can
        reach inside its unit from where it stands. A unit whose ways out depend on where
        its AGV stands (a block that is driven one way) is taken at its worst: only the
        units every position leads to. Every trap holding a unit holds all the units it
        reaches that way, so the smallest set closed under it (a sink of the graph of
        units) bounds every trap from below."""
        succ = self.layout.graph.succ
        graph = nx.DiGraph()
        graph.add_nodes_from(range(len(self.units)))
        for k, unit in enumerate(self.units):
            common = None
            within = self.layout.graph.subgraph(unit)
            for p in sorted(unit):
                inside = nx.descendants(within, p) | {p}
                nxt = {self.unit_of[t] for u in inside for t in succ[u]} - {k}
                common = nxt if common is None else common & nxt
            graph.add_edges_from((k, m) for m in common)
        condensed = nx.condensation(graph)
        sinks = [n for n in condensed if condensed.out_degree(n) == 0]
        return min(len(condensed.nodes[n]["members"]) for n in sinks)

    def stacked(self) -> Topology:
        """This topology with every dead-end region of more than one station a *stack*:
        not a zone, its stations units of their own, so that it holds several AGVs, last
        in, first out (the rule is the fleet's: :meth:`agvsumo.fleet.motion.Motion.needs`
        grants a way deeper into a stack only whole). ``depth`` gives each stack station's
        segments from its mouth. The capacity stays the one worked out with a region as
        one unit (the fleets the tool accepts do not change)."""
        stacks = frozenset(z.id for z in self.regions if len(z.stations) > 1)
        if not stacks:
            return self
        other = copy.copy(self)
        other.zones = {k: z for k, z in self.zones.items() if k not in stacks}
        other.station_zones = _without(self.station_zones, stacks)
        other.enters = _without(self.enters, stacks)
        other.units = other._units()
        other.unit_of = {s: k for k, unit in enumerate(other.units) for s in unit}
        undirected = self.layout.graph.to_undirected(as_view=True)
        other.depth, other.parent = {}, {}
        for z in self.regions:
            if z.id in stacks:
                tree = nx.bfs_tree(undirected.subgraph((*z.stations, z.mouth)), z.mouth)
                other.parent.update((v, u) for u, v in tree.edges)
                other.depth.update((s, d) for s, d in
                                   nx.shortest_path_length(tree, z.mouth).items() if d)  # fmt: skip
        below: dict[str, set[str]] = {s: {s} for s in other.depth}
        for s in other.depth:
            up = other.parent[s]
            while up in below:
                below[up].add(s)
                up = other.parent[up]
        other.below = {s: frozenset(b) for s, b in below.items()}
        return other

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
        inside = sum(len(z.stations) for z in self.regions)
        return (
            f"core {_n(len(self.core), 'station')}, {_n(kinds.count(REGION), 'dead-end region')} "
            f"({_n(inside, 'station')}), {_n(kinds.count(CHAIN), 'one-track chain')}, "
            f"{_n(kinds.count(BLOCK), 'block')}, {_n(len(self.units), 'unit')}; "
            f"capacity {_n(self.capacity, 'AGV')}"
        )


def _without(table: dict, drop: frozenset[str]) -> dict:
    """``table`` (key -> zone ids) without the zones in ``drop``; keys left with none go."""
    out = {}
    for key, ids in table.items():
        kept = tuple(z for z in ids if z not in drop)
        if kept:
            out[key] = kept
    return out


def _n(count: int, noun: str) -> str:
    return f"{count} {noun}{'' if count == 1 else 's'}"


def _senses(directions) -> dict[tuple[str, str], int]:
    """Each direction's way: directions that follow each other (not turning back onto the
    same segment) are one way, numbered in order of the first direction of each."""
    follows = nx.Graph()
    follows.add_nodes_from(directions)
    for a in directions:
        for b in directions:
            if a[1] == b[0] and b != (a[1], a[0]):
                follows.add_edge(a, b)
    order = {d: k for k, d in enumerate(directions)}
    parts = sorted(nx.connected_components(follows), key=lambda c: min(order[d] for d in c))
    return {d: k for k, part in enumerate(parts) for d in part}
