"""The safety net behind the avoidance rules: wait-for cycles, ways out, stalls.

Pure functions over the fleet's state (its AGVs and reservations); the fleet applies what
they find. An AGV refused a request waits for one AGV (``blocked_by``): the holder of what
it needs, or an earlier waiter. A cycle of standing AGVs waiting on each other is broken
by moving one member off what its predecessor needs (:meth:`Escapes.escape`): through free
units to the nearest station it may stop on, pushing the AGV of each unit on the way one
unit on, up to the first free unit, never into a unit the mover drives through (the two
would meet head on on a two-way track). With at most ``capacity`` AGVs no trap is full
(:mod:`agvsumo.layout.topology`), so the units a member reaches through units holding an AGV
include a free one: such a way exists unless AGVs busy at a station (for the dwell) or
driving stand on it; those finish, so the cycle is broken later.
"""

from __future__ import annotations

import math
from collections import deque

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.lanes import Lanes
from agvsumo.fleet.reservations import Reservations
from agvsumo.layout.topology import Topology
from agvsumo.world.view import CHARGE, DROP, PICK


def cycle_from(agvs: list[Agv], start: Agv) -> list[int] | None:
    """The wait-for cycle ``start`` leads into (the AGV indices, in waiting order), or
    None."""
    seen: list[int] = []
    i: int | None = start.index
    while i is not None and i not in seen:
        seen.append(i)
        i = agvs[i].blocked_by
    if i is None:
        return None
    return seen[seen.index(i) :]


def cycles(agvs: list[Agv]) -> list[list[int]]:
    """Every wait-for cycle of standing AGVs (or queued in a lane and stopped), each once,
    in the order first met (a moving member still frees what its body leaves behind, so
    it is no deadlock)."""
    found, keys = [], set()
    for agv in agvs:
        if agv.blocked_by is None:
            continue
        cycle = cycle_from(agvs, agv)
        if cycle is None or frozenset(cycle) in keys:
            continue
        if all(agvs[i].standing or agvs[i].waiting_since is not None for i in cycle):
            keys.add(frozenset(cycle))
            found.append(cycle)
    return found


def pushable(agv: Agv) -> bool:
    """The fleet may move ``agv`` on: it stands, not busy picking up or dropping (an AGV
    waiting for its drop location to clear gives that up)."""
    return agv.at is not None and agv.task not in (PICK, DROP)


class Escapes:
    """Ways out for an AGV over the fleet's current state, unit by unit: a unit
    (:attr:`Topology.units`) holds one AGV, which drives through it alone."""

    def __init__(self, agvs: list[Agv], res: Reservations, topology: Topology, successors,
                 lanes: Lanes | None = None):  # fmt: skip
        self.agvs, self.res = agvs, res
        self.lanes = lanes if lanes is not None else Lanes(None, {}, 1.0)
        self.successors = successors  # station -> next stations, in name order
        self.enters = topology.enters
        self.station_zones = topology.station_zones
        self.units, self.unit_of = topology.units, topology.unit_of
        self.zone_stations = {z.id: z.stations for z in topology.zones.values()}
        self.stacked = frozenset(topology.depth)  # stations of stacks (Topology.stacked)
        self.depth, self.below = topology.depth, topology.below
        unit_of = self.unit_of
        # each unit's ways out: (u, t), u in the unit and t not, in name order
        self.exits = [
            sorted((u, t) for u in unit for t in successors[u] if unit_of[t] != k)
            for k, unit in enumerate(self.units)
        ]

    def escape(self, mover: Agv, avoid: frozenset[str]) -> list[tuple[Agv, list[str]]] | None:
        """Moves that take ``mover`` to a station outside ``avoid`` (station and zone ids):
        through free units, then pushing the AGV of each unit on the way one unit on, up to
        the first free unit; the fewest units, ties to the ways out in name order. Failing
        that, one that ends queued in a lane behind AGVs already queued there (nobody
        drives past a lane's queue). Where the layout has stacks, a way whose AGVs all
        stop outside them comes first: an AGV moved into a dead end has to come back out
        past where it was (on street meshes a nine-AGV cycle was broken by moving one
        into the dead-end region at its station, and came back every 31 s for 300 s).
        Returns ``(agv, stations to drive)`` for each AGV that moves (the mover first), or
        None if there is no way."""
        if mover.at is None:
            return None
        if self.stacked:
            moves = self._search(mover, avoid, self.stacked)
            if moves:
                return moves
        return self._search(mover, avoid, frozenset())

    def futile(self, moves: list[tuple[Agv, list[str]]], waiter: Agv) -> bool:
        """Whether ``moves`` put an AGV into a stack while ``waiter`` would still wait for
        an AGV they do not move: the one moved deeper comes straight back up (two AGVs
        at a tree's top, wanting out past one that wanted in, were moved down in turn,
        each time in vain, for 300 s)."""
        if not self.stacked or not any(way[-1] in self.stacked for _, way in moves):
            return False
        moved = {a.index for a, _ in moves}
        return bool(self.res.holders(waiter.index, waiter.blocked_at) - moved)

    def _search(self, mover: Agv, avoid: frozenset[str], never: frozenset[str]):
        """:meth:`escape`'s search, with no AGV stopping on a station of ``never``."""
        start = mover.at
        first = (self.unit_of[start], 0, start, mover)
        parent: dict[tuple, tuple | None] = {first[:2]: None}
        queue_way = None  # the first way found that ends queued in a lane
        frontier = deque([first])
        while frontier:
            node = frontier.popleft()
            k, phase, pos, driver = node
            for u, t in self.exits[k]:
                inner = self._inside(k, pos, u)
                if inner is None or not self._may_enter(driver.index, u, t):
                    continue
                m = self.unit_of[t]
                if phase and _on_way(parent, node, m):
                    continue  # a pushed AGV cannot take a unit the mover drives through
                lane = self._lane(u, t, phase, avoid)
                if lane is not None:  # AGVs queue on u -> t: nobody drives past them
                    if lane and queue_way is None:  # a place behind them, if nothing better
                        queue_way = self._moves(parent, node, [*inner, t])
                    continue
                occ = self._occupant(m)
                if t in never and (phase or occ is not None):
                    continue  # whoever enters t would stop there
                if occ is None:  # a free unit
                    if t not in never and (phase or self._lands(t, avoid)):
                        return self._moves(parent, node, [*inner, t])
                    nxt = (m, 0, t, mover)  # drive on through it
                elif occ is False or occ is mover or not (phase or self._lands(t, avoid)):
                    continue
                else:  # its AGV is pushed on (it leaves the unit before this one enters)
                    nxt = (m, 1, occ.at, occ)
                if nxt[:2] not in parent:
                    parent[nxt[:2]] = (node, [*inner, t])
                    frontier.append(nxt)
        return queue_way

    def _lane(self, u: str, t: str, phase: int, avoid: frozenset[str]) -> bool | None:
        """Where AGVs queue on the lane ``u -> t`` (nobody may drive past them): True if
        the driver may take a place behind them (one is free, and the mover would wait
        there for a station outside ``avoid``), False if not; None for no such queue."""
        lanes, d = self.lanes, (u, t)
        if not lanes.queued(d):
            return None
        return lanes.room(d) and (phase == 1 or self._lands(t, avoid))

    def route_out(self, mover: Agv, avoid: frozenset[str]) -> list[str] | None:
        """The fewest stations from ``mover`` to a station outside ``avoid``, whoever
        stands on the way (the route an AGV that cannot get out now waits for)."""
        return shortest_route(self.successors, mover.at, lambda t: self._lands(t, avoid))

    def _lands(self, station: str, avoid: frozenset[str]) -> bool:
        """The AGV may stop on ``station``: not in ``avoid``, nor in a zone of it that
        holds one AGV (several may share a same-direction block)."""
        shared = self.res.shared
        return station not in avoid and not any(
            z in avoid and z not in shared for z in self.station_zones.get(station, ())
        )

    def _may_enter(self, driver: int, u: str, t: str) -> bool:
        """The zones of the direction ``u -> t`` that are not part of ``t``'s unit (those
        go with the unit) are free for the AGV that drives it; down into a stack, no
        other AGV is at or below ``t`` (as :meth:`~agvsumo.fleet.stacks.Stacks.below`
        asks of a way down)."""
        unit = self.units[self.unit_of[t]]
        free_for = self.res.free_for
        for z in self.enters.get((u, t), ()):
            stations = self.zone_stations[z]
            apart = z in self.res.shared or not stations or not stations <= unit
            if apart and not free_for(driver, z, (u, t)):
                return False
        if t in self.below and self.depth[t] > self.depth.get(u, 0):
            owner = self.res.owner
            return all(owner.get(s, driver) == driver for s in self.below[t])
        return True

    def _occupant(self, k: int):
        """The AGV in unit ``k`` if it is the only one holding any of it and may be pushed
        on; None for a free unit; False for a unit that cannot be entered now."""
        owner = self.res.owner
        holders = {owner[s] for s in self.units[k] if s in owner}
        if not holders:
            return None
        if len(holders) > 1:
            return False
        p = self.agvs[holders.pop()]
        if not pushable(p) or self.unit_of[p.at] != k:
            return False
        return p

    def _inside(self, k: int, start: str, goal: str) -> list[str] | None:
        """The stations after ``start`` up to ``goal`` within unit ``k``, or None."""
        if start == goal:
            return []
        unit = self.units[k]
        return shortest_route(self.successors, start, goal.__eq__, unit.__contains__)

    def _moves(self, parent, node, steps: list[str]) -> list[tuple[Agv, list[str]]]:
        """Who drives what: the mover through the free units to where it stops, each
        pushed AGV out of its unit into the next."""
        legs = [(node, steps)]
        while parent[node[:2]] is not None:
            node, steps = parent[node[:2]]
            legs.append((node, steps))
        legs.reverse()
        mover = legs[0][0][3]
        moves = [(mover, [s for n, st in legs if n[1] == 0 for s in st])]
        moves += [(n[3], st) for n, st in legs if n[1] == 1]
        return moves


def _on_way(parent, node, k: int) -> bool:
    """Whether unit ``k`` is on the way to ``node`` in an :meth:`Escapes.escape` search."""
    while node is not None:
        if node[0] == k:
            return True
        link = parent[node[:2]]
        node = link[0] if link else None
    return False


def shortest_route(successors, start: str, goal, allowed=None) -> list[str] | None:
    """The stations after ``start`` up to the first that ``goal`` accepts, by the fewest
    stations (breadth first, next stations in the order ``successors`` gives), through
    stations ``allowed`` accepts (default: all); None if none is reached."""
    parent: dict[str, str | None] = {start: None}
    frontier = deque([start])
    while frontier:
        u = frontier.popleft()
        for t in successors[u]:
            if t in parent or (allowed is not None and not allowed(t)):
                continue
            parent[t] = u
            if goal(t):
                route = [t]
                while parent[route[-1]] != start:
                    route.append(parent[route[-1]])
                return route[::-1]
            frontier.append(t)
    return None


def stall(agvs: list[Agv], now: float, limit: float, last_progress: float,
          charging: bool = False):  # fmt: skip
    """``(progress, culprits)``: the latest time an AGV that wants to move moved, and the
    AGVs of a stall, if there is one: AGVs want to move and none of them has moved for
    ``limit`` seconds (a slow queue that still moves is no deadlock), or one AGV that SUMO
    should be driving has not moved for that long. With batteries (``charging``), an AGV
    that waits, through the AGVs it waits for, for one that charges is in a queue for a
    charger that moves when the charge ends: it does not count."""
    latest = -math.inf
    anyone = waiting = False
    stuck = []
    for a in agvs:
        since = a.waiting_since
        if since is not None and not (charging and waits_for_charging(a, agvs)):
            anyone = waiting = True
            latest = max(latest, since)
        if not a.standing:
            anyone = True
            latest = max(latest, a.still_since)
            if now - a.still_since >= limit and since is None:  # (queued: it waits)
                stuck.append(a)
    progress = max(latest, last_progress) if anyone else now
    if stuck or (waiting and now - progress >= limit):
        return progress, stuck or [a for a in agvs if a.waiting_since is not None]
    return progress, None


def waits_for_charging(agv: Agv, agvs: list[Agv]) -> bool:
    """Whether the AGVs ``agv`` waits for, followed one by one, end at one that charges."""
    seen = {agv.index}
    while agv.blocked_by is not None and agv.blocked_by not in seen:
        agv = agvs[agv.blocked_by]
        if agv.task == CHARGE:
            return True
        seen.add(agv.index)
    return False
