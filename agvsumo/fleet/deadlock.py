"""The safety net behind the avoidance rules: wait-for cycles, ways out, stalls.

Pure functions over the fleet's state (its AGVs and reservations); the fleet applies what
they find. An AGV refused a request waits for one AGV (``blocked_by``): the holder of what
it needs, or an earlier waiter. A cycle of standing AGVs waiting on each other is broken
by moving one member off what its predecessor needs (:func:`escape`): along free stations
to the nearest station it may stay on, pushing standing AGVs ahead of it one station on
where that station is taken, up to the first free one. With at most ``capacity`` AGVs the
layout's core always has a free unit (:mod:`agvsumo.topology`), and the core is strongly
connected, so such a way exists unless AGVs busy at a station (for the dwell) or driving
stand on every way to it; those finish, so the cycle is broken later.
"""

from __future__ import annotations

import math
from collections import deque

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.reservations import Reservations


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
    """Every wait-for cycle of standing AGVs, each once, in the order first met (a moving
    member still frees what its body leaves behind, so it is no deadlock)."""
    found, keys = [], set()
    for agv in agvs:
        if agv.blocked_by is None:
            continue
        cycle = cycle_from(agvs, agv)
        if cycle is None or frozenset(cycle) in keys:
            continue
        if all(agvs[i].standing for i in cycle):
            keys.add(frozenset(cycle))
            found.append(cycle)
    return found


def pushable(agv: Agv, station: str) -> bool:
    """The fleet may move ``agv`` on from ``station``: it stands there, not busy picking up
    or dropping (an AGV waiting for its drop location to clear gives that up)."""
    return agv.at == station and agv.task not in ("pick", "drop")


class Escapes:
    """Ways out for an AGV over the fleet's current state."""

    def __init__(self, agvs: list[Agv], res: Reservations, successors, enters, station_zones):
        self.agvs, self.res = agvs, res
        self.successors = successors  # station -> next stations, in name order
        self.enters = enters
        self.station_zones = station_zones

    def escape(self, mover: Agv, avoid: frozenset[str]) -> list[tuple[Agv, list[str]]] | None:
        """Moves that take ``mover`` to a station outside ``avoid`` (station and zone ids):
        along free stations, then pushing standing AGVs one station on each, up to the
        first free station; the fewest stations, ties to the next stations in name order.
        Returns ``(agv, stations to drive)`` for each AGV that moves (the mover first), or
        None if there is no way. Zones are entered only where they are free for the AGV
        that drives in."""
        start = mover.at
        if start is None:
            return None
        owner, agvs = self.res.owner, self.agvs
        parent: dict[tuple[str, int], tuple[str, int] | None] = {(start, 0): None}
        frontier = deque([(start, 0)])
        while frontier:
            u, phase = node = frontier.popleft()
            driver = mover.index if phase == 0 else owner[u]
            for t in self.successors[u]:
                if not self._may_enter(driver, u, t):
                    continue
                occ = owner.get(t)
                if occ is None:  # free
                    if phase or self._lands(t, avoid):
                        return self._moves(parent, node, t, mover)
                    nxt = (t, 0)  # drive on through it
                elif occ == mover.index or not pushable(agvs[occ], t):
                    continue
                elif phase or self._lands(t, avoid):
                    nxt = (t, 1)  # its AGV is pushed on
                else:
                    continue
                if nxt not in parent:
                    parent[nxt] = node
                    frontier.append(nxt)
        return None

    def route_out(self, mover: Agv, avoid: frozenset[str]) -> list[str] | None:
        """The fewest stations from ``mover`` to a station outside ``avoid``, whoever
        stands on the way (the route an AGV that cannot get out now waits for)."""
        start = mover.at
        parent: dict[str, str | None] = {start: None}
        frontier = deque([start])
        while frontier:
            u = frontier.popleft()
            for t in self.successors[u]:
                if t in parent:
                    continue
                parent[t] = u
                if self._lands(t, avoid):
                    route = [t]
                    while parent[route[-1]] != start:
                        route.append(parent[route[-1]])
                    return route[::-1]
                frontier.append(t)
        return None

    def _lands(self, station: str, avoid: frozenset[str]) -> bool:
        return station not in avoid and not any(
            z in avoid for z in self.station_zones.get(station, ())
        )

    def _may_enter(self, driver: int, u: str, t: str) -> bool:
        return all(self.res.free_for(driver, z, (u, t)) for z in self.enters.get((u, t), ()))

    def _moves(self, parent, node, free: str, mover: Agv) -> list[tuple[Agv, list[str]]]:
        chain = [(free, 1)]
        while node is not None:
            chain.append(node)
            node = parent[node]
        chain.reverse()  # (start, 0), ..., (free, 1)
        stations = [s for s, _ in chain]
        landing = next((k for k, (_, ph) in enumerate(chain) if ph == 1), len(chain) - 1)
        moves = [(mover, stations[1 : landing + 1])]
        owner = self.res.owner
        for k in range(landing, len(chain) - 1):
            moves.append((self.agvs[owner[stations[k]]], [stations[k + 1]]))
        return moves


def stall(agvs: list[Agv], now: float, limit: float, last_progress: float):
    """``(progress, culprits)``: the latest time an AGV that wants to move moved, and the
    AGVs of a stall, if there is one: AGVs want to move and none of them has moved for
    ``limit`` seconds (a slow queue that still moves is no deadlock), or one AGV that SUMO
    should be driving has not moved for that long."""
    latest = -math.inf
    anyone = waiting = False
    stuck = []
    for a in agvs:
        since = a.waiting_since
        if since is not None:
            anyone = waiting = True
            latest = max(latest, since)
        if not a.standing:
            anyone = True
            latest = max(latest, a.still_since)
            if now - a.still_since >= limit:
                stuck.append(a)
    progress = max(latest, last_progress) if anyone else now
    if stuck or (waiting and now - progress >= limit):
        return progress, stuck or [a for a in agvs if a.waiting_since is not None]
    return progress, None
