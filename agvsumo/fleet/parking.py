"""Idle AGVs: parking after ``park_after`` seconds, and making way for those they block.

An AGV standing with nothing to do for ``park_after`` seconds off a park station drives to
the nearest free park station (by route distance; one AGV per park, and none in a zone
holding one AGV that another AGV is inside, such as a dead-end region; if another AGV
takes that station meanwhile, it picks the next free one). An idle AGV that another AGV
waits for makes way at once: to a free park station whose route uses nothing the other
needs, else to a free next station outside what the other needs (stations and zones: not
deeper into a region the other waits for), else to such a station held by another idle
AGV (which then makes way in turn), else into a lane's queue towards one
(:mod:`~agvsumo.fleet.lanes`), else along the shortest way out (:meth:`Escapes.escape`).
"""

from __future__ import annotations

from itertools import pairwise

from agvsumo.fleet.agv import Agv, FleetSettings, is_idle
from agvsumo.fleet.lanes import Lanes
from agvsumo.fleet.reservations import Reservations
from agvsumo.layout.distances import Distances
from agvsumo.layout.topology import Topology
from agvsumo.world.recorder import Recorder

WORK = frozenset({"pick", "drop", "charge"})


class Parking:
    def __init__(self, distances: Distances, res: Reservations, rec: Recorder,
                 settings: FleetSettings, topology: Topology, successors,
                 lanes: Lanes | None = None):  # fmt: skip
        self.distances = distances
        self.lanes = lanes if lanes is not None else Lanes(None, {}, 1.0)
        self.res = res
        self.rec = rec
        self.settings = settings
        self.enters = topology.enters
        self.successors = successors
        # park stations in a zone holding one AGV (a dead-end region, say) that also holds
        # a pick, drop or charge station are left out: an AGV parked there keeps every
        # AGV out that has work there (on random25 idle AGVs took such a spur's park again
        # and again while a loaded AGV waited to drop in it, for the rest of the hour)
        self.parks = [p for p in distances.layout.parks if not _hides_work(topology, p)]
        # the zones holding one AGV that each park station is in: taken while another
        # AGV is inside (a park in a dead-end region another AGV stands in is not free)
        # (in a stack, the stations of its branch: nobody goes down over an AGV below, so
        # a park there is taken while another AGV is in the branch or parks in it)
        self.park_branch = {p: _branch(topology, p) for p in self.parks}
        self.park_zones = {p: (*topology.exclusive_zones(p), *self.park_branch[p])
                           for p in self.parks}  # fmt: skip
        self.park_cols = distances.columns(self.parks)
        self.park_set = frozenset(self.parks)

    def tick(self, agv: Agv, agvs: list[Agv], now: float) -> None:
        """Parking rules of one AGV this step: find another park station if its own was
        taken, or go and park after ``park_after`` seconds idle with no load duty."""
        owner = self.res.owner
        if agv.parking and agv.plan and owner.get(agv.park_target, agv.index) != agv.index:
            self.unpark(agv)  # another AGV took its park station: find another one
            self.send(agv, agvs, now)
        if (
            agv.standing
            and agv.at not in self.park_set  # first: most standing AGVs stand parked
            and is_idle(agv)
            and not agv.load
            and not agv.assigned
            and self.parks
            and now - agv.idle_since >= self.settings.park_after
            and now >= agv.park_retry
            and not self.send(agv, agvs, now)
        ):
            agv.park_retry = now + self.settings.park_after  # all taken: look again later

    def send(self, agv: Agv, agvs: list[Agv], now: float,
             avoid: frozenset[str] = frozenset()) -> bool:  # fmt: skip
        """Plan the way to the nearest free park station whose route uses nothing in
        ``avoid`` (what a waiting AGV needs: driving through it would block it again).
        The way starts where the AGV is committed to (the end of its authorised path)."""
        here = agv.path[-1][1]
        taken = {a.park_target for a in agvs if a.parking and a is not agv}
        taken.update(s for t in list(taken) for s in self.park_branch.get(t, ()))
        row = self.distances.row(here, self.park_cols)
        owner, mine, zones = self.res.owner, agv.index, self.park_zones
        free = sorted(
            (row[k], k, p)
            for k, p in enumerate(self.parks)
            if p != here
            and p not in taken
            and owner.get(p, mine) == mine
            and all(owner.get(z, mine) == mine for z in zones[p])
        )
        target = route = None
        for _, _, p in free:  # nearest first; a route is built only for the candidates
            route = self.distances.path(here, p)
            if not avoid or not self._uses(route, avoid):
                target = p
                break
        if target is None:
            return False
        agv.plan = route[1:]
        agv.parking, agv.park_target = True, target
        self.rec.event(now, "park", agv.id, None, target)
        return True

    def _uses(self, route: list[str], resources: frozenset[str]) -> bool:
        return any(s in resources for s in route[1:]) or any(
            z in resources for d in pairwise(route) for z in self.enters.get(d, ())
        )

    @staticmethod
    def unpark(agv: Agv) -> None:
        if agv.parking:
            agv.parking = False
            agv.park_target = None
            agv.plan.clear()

    def step_aside(self, agv: Agv, agvs: list[Agv], avoid: frozenset[str]) -> bool:
        """Plan a move to a next station outside ``avoid``: a free one if there is one, else
        one whose holders are idle and will make way in turn, else a place in the queue of
        a lane to one (off its station, it queues there)."""
        here, owner, shared, lanes = agv.at, self.res.owner, self.res.shared, self.lanes
        options = []
        for nxt in self.successors[here]:
            zones = self.enters.get((here, nxt), ())
            if nxt in avoid or any(z in avoid and z not in shared for z in zones):
                continue  # it would stand in what the waiter needs (a region it is in, say)
            need = [nxt, *zones]
            holders = {owner[r] for r in need if r in owner} - {agv.index}
            lane = (here, nxt)
            if lanes.queued(lane) or (holders and lane in lanes.slots):
                if lanes.room(lane):
                    options.append((2, nxt))
            elif not holders:
                options.append((0, nxt))
            elif all(is_idle(agvs[h]) for h in holders):
                options.append((1, nxt))
        if not options:
            return False
        agv.plan = [min(options)[1]]
        return True


def _branch(topology: Topology, park: str) -> frozenset[str]:
    """The stations of the branch of a stack ``park`` lies in (those at and below its
    station next to the mouth), or none if it lies in no stack."""
    if park not in topology.depth:
        return frozenset()
    top = park
    while topology.depth[top] > 1:
        top = topology.parent[top]
    return topology.below[top]


def _hides_work(topology: Topology, park: str) -> bool:
    """Whether ``park`` lies in a zone holding one AGV with a pick, drop or charge station
    other than itself."""
    stations = topology.layout.stations
    groups = [topology.zones[z].stations for z in topology.exclusive_zones(park)]
    # (a stack is no zone, but a park in one still keeps AGVs from the work deeper in)
    groups += [z.stations for z in topology.regions if park in z.stations]
    return any(s != park and stations[s].types & WORK for group in groups for s in group)
