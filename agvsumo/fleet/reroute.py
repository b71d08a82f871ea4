"""Rerouting round a jam: an AGV that has waited long for AGVs that wait too takes another
way to where its plan goes, if there is one not much longer.

The controllers route on static distances, and after a yield or a move aside they plan
the same shortest way again, back into the jam (a street mesh: four AGVs in the one-track
chains round one junction, each waiting for the next chain). An AGV standing on a station
(not dwelling, not moved aside by the fleet) whose request has been refused for
``reroute_after`` seconds, and whose blocker waits as well (a jam, not a queue behind an
AGV that works or drives), is given the shortest route from where it stands to its
plan's last station that avoids what it waits for (the stations, and every station of the
zones, of its request), if that route is at most ``FACTOR`` times the way it planned plus
``SLACK_M`` metres; a ``reroute`` event records it. It is not rerouted again for
``reroute_after`` seconds (hysteresis: routes do not flap). Its controller sees the new
plan; its destination is the same.
"""

from __future__ import annotations

import math
from itertools import pairwise

from agvsumo.fleet.agv import Agv, Direction
from agvsumo.fleet.routes import shortest

FACTOR = 2.0  # the new way at most this times the planned one, plus SLACK_M
SLACK_M = 20.0


class Rerouter:
    def __init__(self, successors: dict[str, tuple[str, ...]], length: dict[Direction, float],
                 zones: dict, after: float):  # fmt: skip
        self.successors = successors
        self.length = length
        self.zone_stations = {z: frozenset(zone.stations) for z, zone in zones.items()}
        self.after = after
        self.last: dict[int, float] = {}  # AGV index -> when it was last rerouted

    def candidates(self, agvs: list[Agv], now: float) -> list[tuple[Agv, list[str]]]:
        """The AGVs to reroute now and their new plans (module doc)."""
        out = []
        for agv in agvs:
            since = agv.waiting_since
            if (since is None or now - since < self.after or agv.at is None or agv.task
                    or agv.aside or not agv.plan or agv.blocked_by is None):  # fmt: skip
                continue
            if now - self.last.get(agv.index, -math.inf) < self.after:
                continue
            if agvs[agv.blocked_by].waiting_since is None:
                continue  # a queue behind an AGV that works or drives: it moves on
            route = self._round(agv)
            if route is not None:
                self.last[agv.index] = now
                out.append((agv, route))
        return out

    def _round(self, agv: Agv) -> list[str] | None:
        goal = agv.plan[-1]
        avoid = set()
        for r in agv.blocked_at:
            avoid.update(self.zone_stations.get(r, (r,)))
        avoid.discard(agv.at)
        if goal in avoid:
            return None
        planned = self._metres([agv.at, *agv.plan])
        length = self.length
        found = shortest(self.successors, lambda u, t: length[(u, t)], agv.at, goal, avoid,
                         FACTOR * planned + SLACK_M)  # fmt: skip
        if found is None or found == agv.plan:
            return None
        return found

    def _metres(self, stations: list[str]) -> float:
        length = self.length
        return sum(length[d] for d in pairwise(stations))
