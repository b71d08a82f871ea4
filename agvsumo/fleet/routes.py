"""Routes that see the fleet's traffic: a shortest route with the waits the fleet knows
added to the metres.

The controllers route on static distances (report 4.2: "a static shortest-path router").
With ``route_wait_m`` above 0 they route through :meth:`View.route
<agvsumo.world.view.View.route>`, which asks :class:`TrafficRouter`: each segment costs its
metres, plus ``route_wait_m`` for each AGV standing and waiting on the station it leads
to, plus ``route_wait_m`` for each AGV queued and stopped on it. A route is chosen when a
controller plans one (an assignment, a plan run out, a move aside ended), not again each
step, so routes do not flap; the field method's fields and every controller's costs stay
on static distances (only the way driven changes). Our choice: the report leaves the
dynamic router open ("it would be interesting to examine how the performance would be
enhanced by using a dynamic router", 4.2).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Collection

from agvsumo.fleet.agv import Agv, Direction


def shortest(successors: dict[str, tuple[str, ...]], cost: Callable[[str, str], float],
             start: str, goal: str, avoid: Collection[str] = (),
             limit: float = math.inf) -> list[str] | None:  # fmt: skip
    """The stations after ``start`` of a cheapest route to ``goal`` (``cost`` per segment,
    Dijkstra; ties to the lower station name), through none of ``avoid`` and costing at
    most ``limit``; None if there is none."""
    best = {start: 0.0}
    parent: dict[str, str] = {}
    heap = [(0.0, start)]
    while heap:
        d, u = heapq.heappop(heap)
        if u == goal:
            route = [u]
            while route[-1] != start:
                route.append(parent[route[-1]])
            return route[-2::-1]
        if d > best[u]:
            continue
        for t in successors[u]:
            if t in avoid:
                continue
            nd = d + cost(u, t)
            if nd <= limit and nd < best.get(t, math.inf):
                best[t], parent[t] = nd, u
                heapq.heappush(heap, (nd, t))
    return None


class TrafficRouter:
    """Shortest routes with the fleet's waits as extra metres (module doc)."""

    def __init__(self, agvs: list[Agv], successors: dict[str, tuple[str, ...]],
                 length: dict[Direction, float], wait_m: float):  # fmt: skip
        self.agvs, self.successors, self.length, self.wait_m = agvs, successors, length, wait_m
        self._at: float | None = None  # the time the waits below were counted at
        self._stations: dict[str, int] = {}
        self._directions: dict[Direction, int] = {}

    def route(self, now: float, a: str, b: str) -> list[str]:
        """The stations of the route from ``a`` to ``b``, both included."""
        if a == b:
            return [a]
        if self._at != now:
            self._count(now)
        stations, directions, length, wait = (
            self._stations,
            self._directions,
            self.length,
            self.wait_m,
        )

        def cost(u: str, t: str) -> float:
            return length[(u, t)] + wait * (stations.get(t, 0) + directions.get((u, t), 0))

        found = shortest(self.successors, cost, a, b)
        if found is None:
            raise ValueError(f"no route from {a!r} to {b!r}")
        return [a, *found]

    def _count(self, now: float) -> None:
        self._at = now
        stations: dict[str, int] = {}
        directions: dict[Direction, int] = {}
        for agv in self.agvs:
            if agv.waiting_since is None:
                continue
            if agv.at is not None:
                stations[agv.at] = stations.get(agv.at, 0) + 1
            elif agv.queued:
                d = agv.path[-1]
                directions[d] = directions.get(d, 0) + 1
        self._stations, self._directions = stations, directions
