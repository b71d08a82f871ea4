"""Routes and hold stops: turning reservations into what SUMO drives, and following it.

Each AGV's SUMO route runs from its current edge to the end of the last segment it is
*authorised* to drive, where a hold stop of practically infinite duration waits (a vehicle
at the end of its route would leave SUMO). Authorising one more station extends the route
and moves the stop (``shared/SUMO-NOTES.md``). The route is kept on the Python side.

What the rules ask of one step of a plan (:meth:`Motion.needs`): the station, the zones
the AGV is inside once it drives there; and, when the station after it enters a zone the
AGV does not hold, that station and that zone too (an AGV never waits in front of a
chain, a region or a block it is about to enter: it waits before).

The driver is anything with the few calls of :class:`Driver` (:class:`agvsumo.sumo.driver.Sumo`,
or a fake in the tests).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from agvsumo.fleet.agv import HOLD, HOLD_SLACK, Agv, Direction, FleetSettings
from agvsumo.fleet.lanes import Lanes
from agvsumo.fleet.monitor import Coverage
from agvsumo.fleet.reservations import Reservations
from agvsumo.fleet.stacks import Stacks
from agvsumo.fleet.usage import Usage
from agvsumo.layout import edge_id
from agvsumo.layout.topology import CHAIN, Topology
from agvsumo.sumo.driver import VehicleState

NO_WAYS: dict = {}


class Driver(Protocol):
    """What the fleet asks of SUMO."""

    def vehicles(self, expected: int) -> dict[str, VehicleState]: ...
    def rest(self, vid: str) -> None: ...
    def halt(self, vid: str) -> None: ...
    def drive(self, vid: str, edges: list[str], hold_edge: str, hold_pos: float,
              hold: float) -> None: ...  # fmt: skip
    def count(self) -> int: ...
    def arrived(self) -> int: ...
    def collisions(self) -> list[tuple[str, str]]: ...
    def teleports(self) -> int: ...
    def odometer(self, vid: str) -> float: ...


def cruising(agv: Agv, old: VehicleState | None, st: VehicleState) -> bool:
    """Only the front moved along the segment it was on: nothing to pass, arrive at or
    release (its path goes on, its body has left everything behind, it holds no zone)."""
    return (
        old is not None
        and st.edge == old.edge
        and st.stopped == old.stopped
        and len(agv.path) > 1
        and not agv.tail
        and not agv.zones
    )


def cruise(agv: Agv, st: VehicleState, now: float) -> None:
    """What :meth:`Motion.progress` does to a cruising AGV, written out: it saves 0.26 M
    of CNET's 7.0 M instructions per step on the 200-AGV grid (``python
    tools/benchmarks/bench_instructions.py``); ``tests/fleet/test_traffic.py`` pins the two
    together."""
    if abs(st.offset - agv.last_offset) > 1e-6:
        agv.still_since = now
    agv.last_offset = st.offset


class Motion:
    def __init__(self, topology: Topology, length: dict[Direction, float],
                 reservations: Reservations, driver: Driver, settings: FleetSettings,
                 coverage: Coverage, agvs: list[Agv], row_of: dict[Direction, int],
                 usage: Usage, lanes: Lanes,
                 goal: Callable[[Agv], str | None] = lambda agv: None):  # fmt: skip
        self.lanes = lanes
        #: the inner stations of each one-track chain: an AGV enters a chain only with the
        #: station it leaves it by (it never waits inside for the far end, where an AGV
        #: waiting to come the other way would be its only way out)
        self.chain_stations = {z.id: z.stations for z in topology.zones.values()
                               if z.kind == CHAIN}  # fmt: skip
        self.enters = topology.enters
        self.station_zones = topology.station_zones
        #: the rules of stacks (Topology.stacked), None in a layout without any
        self.stacks = Stacks(topology, reservations, goal) if topology.depth else None
        self.senses = reservations.senses
        self.length = length
        self.res = reservations
        self.driver = driver
        self.settings = settings
        self.coverage = coverage
        self.usage = usage
        self.edge_dir = {edge_id(u, v): (u, v) for u, v in length}
        self.edge_name = {d: e for e, d in self.edge_dir.items()}
        # each AGV's front as SUMO last reported it: the row (in ``row_of``) of path[0] and
        # the offset on it (before it entered: path[0]'s length). Kept here, where SUMO is
        # read, for Fleet.positions: working them out from every AGV each step cost the
        # field method 0.1 ms a step at 200 AGVs (cProfile, 900 steps of the grid)
        self.row_of = row_of
        self.front_row = [row_of[a.path[0]] for a in agvs]
        self.front_offset = [length[a.path[0]] for a in agvs]

    # ------------------------------------------------------------ authorising

    def needs(self, agv: Agv, start: str, plan: list[str]) -> tuple:
        """``(steps, directions, need, ways)`` of the next step of ``plan`` from ``start``
        (see the module doc); ``ways``: the way it drives each same-direction block it
        drives a member direction of."""
        first = plan[0]
        steps, dirs = [first], [(start, first)]
        zones = self.enters.get(dirs[0], ())
        if zones and self.chain_stations:  # (the call only where a chain may be entered)
            zones = self._through_chain(agv, plan, steps, dirs, zones)
        k = len(steps)
        if agv.aside != 1 and (ahead := self._in_front(agv, plan, steps, dirs, zones)):
            zones = self._through_chain(agv, plan, steps, dirs, ahead)
            if len(steps) > k + 1:
                # carried through a chain to the station it is left by, which can be a
                # region's mouth: granted the chain without the region, an AGV waited on
                # the mouth, in the way of the region's AGV going out (a street mesh:
                # AGVs yielded off such a mouth onto a one-way street, round the block
                # and back, 187 times an hour)
                zones = self._in_front(agv, plan, steps, dirs, zones) or zones
        if self.stacks is not None:
            zones = self.stacks.down(agv, plan, steps, dirs, zones, self.enters)
        need = (*steps, *sorted(set(zones))) if zones else tuple(steps)
        ways = NO_WAYS
        if zones and self.senses:
            ways = {}
            for d in dirs:
                for z in self.enters.get(d, ()):
                    way = self.senses[z].get(d) if z in self.senses else None
                    if way is not None:
                        ways.setdefault(z, way)
        return steps, dirs, need, ways

    def _through_chain(self, agv: Agv, plan: list[str], steps: list[str], dirs: list,
                       zones: tuple[str, ...]) -> tuple[str, ...]:  # fmt: skip
        """Where the last of ``steps`` lies inside a one-track chain among ``zones`` that
        ``agv`` does not hold yet, the steps of ``plan`` on through it to the station it
        leaves it by (or to the plan's end inside it) are added; returns the zones."""
        chain = next((z for z in zones if z in self.chain_stations and z not in agv.zones),
                     None)  # fmt: skip
        if chain is None:
            return zones
        inner = self.chain_stations[chain]
        while steps[-1] in inner and len(steps) < len(plan):
            d = (steps[-1], plan[len(steps)])
            if d in dirs or d in agv.path:
                break  # a U-turn in the chain: SUMO's hold stop would go on its first pass
            dirs.append(d)
            steps.append(d[1])
            zones = (*zones, *self.enters.get(d, ()))
        return zones

    def _in_front(self, agv: Agv, plan: list[str], steps: list[str], dirs: list,
                  zones: tuple[str, ...]) -> tuple[str, ...] | None:  # fmt: skip
        """Where ``plan`` goes on from the last of ``steps`` into a zone that neither
        ``zones`` nor ``agv`` holds, the station there is added to the steps (it would
        wait in front of the zone: it takes that too) and the zones with that zone are
        returned; None where there is no such zone."""
        n = len(steps)
        if len(plan) <= n:
            return None
        d = (steps[-1], plan[n])
        ahead = self.enters.get(d)
        if not ahead or all(z in zones or z in agv.zones for z in ahead):
            return None
        dirs.append(d)
        steps.append(plan[n])
        return (*zones, *ahead)

    def authorise(self, agv: Agv, now: float) -> None:
        """Authorise the stations of the plan that the reservations grant, up to
        ``reserve_ahead`` ahead, or a place in a lane's queue where the next station is
        refused; an AGV refused waits for the holder (``blocked_by``)."""
        horizon = self.settings.reserve_ahead
        if (agv.request is None and not agv.task and not agv.queued
                and len(agv.path) - agv.standing >= horizon):  # fmt: skip
            agv.blocked_by = None
            self.end_wait(agv, now)
            return  # cruising with a full horizon: nothing to reserve yet
        agv.blocked_by, agv.blocked_at = None, ()
        res = self.res
        if agv.task or not (agv.plan or agv.queued):
            res.dequeue(agv)
        if agv.task:  # a task began (a charge): it waits no more, nor may a stall count it
            self.end_wait(agv, now)
            return
        changed = agv.queued and self._leave_lane(agv, now)
        if not agv.queued:
            changed = self._extend(agv, now, horizon + (1 if agv.standing else 0)) or changed
        if changed:
            self.send_route(agv, now)
        # waiting = standing (or queued, stopped) with somewhere to go; blocked further
        # ahead while moving is not
        stopped = agv.standing or (agv.queued and agv.state is not None
                                   and agv.state.speed < 1e-3)  # fmt: skip
        if agv.blocked_by is not None and stopped and not changed:
            if agv.waiting_since is None:
                agv.waiting_since = now
                self.usage.wait_starts(agv, agv.blocked_at, now)
        else:
            self.end_wait(agv, now)

    def _extend(self, agv: Agv, now: float, horizon: int) -> bool:
        """Grant the plan's steps while the path is shorter than ``horizon``; a step
        refused onto a lane with room takes a place in its queue. True if the path grew."""
        res, lanes, plan, path = self.res, self.lanes, agv.plan, agv.path
        changed = False
        while plan and len(path) < horizon:
            steps, dirs, need, ways = self.needs(agv, path[-1][1], plan)
            if any(d in path for d in dirs):
                break  # SUMO would put the hold stop on the first occurrence of the edge
            lane = dirs[0] if dirs[0] in lanes.slots else None
            if lane is not None and lanes.queued(lane):
                blocker = lanes.head(lane)  # behind the queue: nobody drives past it
            else:
                blocker = res.blocker(agv, need, now, ways)
                if blocker is None and self.stacks is not None:
                    blocker, need = self.stacks.below(agv, dirs, need)
            if blocker is None:
                res.dequeue(agv)
                res.acquire(agv, need, ways)
                del plan[: len(steps)]
                if agv.aside:
                    agv.aside = max(0, agv.aside - len(steps))
                agv.extend(dirs)
                changed = True
                continue
            if lane is not None and lanes.room(lane):
                res.dequeue(agv)  # a place in the queue instead of a wait where it is
                lanes.join(lane, agv.index)
                agv.queued = True
                del plan[0]
                if agv.aside:
                    agv.aside -= 1
                agv.extend([lane])
                return True
            agv.blocked_by = blocker
            if lane is None or not lanes.queued(lane):
                agv.blocked_at = need
                res.enqueue(agv, need, now, ways)
            break
        return changed

    def _leave_lane(self, agv: Agv, now: float) -> bool:
        """A queued AGV at the head of its lane is granted the lane's end station (and
        what the rules ask with it); the others wait for the one ahead. True if granted."""
        lane = agv.path[-1]
        ahead = self.lanes.ahead(lane, agv.index)
        if ahead is not None:
            agv.blocked_by = ahead
            return False
        u, v = lane
        steps, dirs, need, ways = self.needs(agv, u, [v, *agv.plan])
        if any(d in agv.path for d in dirs[1:]):
            return False  # (as in _extend: its front is still before that edge)
        blocker = self.res.blocker(agv, need, now, ways)
        if blocker is None and self.stacks is not None:
            blocker, need = self.stacks.below(agv, dirs, need)
        if blocker is not None:
            agv.blocked_by, agv.blocked_at = blocker, need
            self.res.enqueue(agv, need, now, ways)
            return False
        self.res.dequeue(agv)
        self.res.acquire(agv, need, ways)
        self.lanes.leave(lane, agv.index)
        agv.queued = False
        del agv.plan[: len(steps) - 1]
        if agv.aside:
            agv.aside = max(0, agv.aside - (len(steps) - 1))
        if len(dirs) > 1:
            agv.extend(dirs[1:])
        return True

    def end_wait(self, agv: Agv, now: float) -> None:
        """The AGV waits no more: its time waiting is counted where it stood."""
        if agv.waiting_since is not None:
            self.usage.wait_ends(agv, now)
            agv.waiting_since = None

    def send_route(self, agv: Agv, now: float) -> None:
        if agv.standing:  # what sync leaves on a standing AGV, one at rest included
            agv.still_since = now
            self.usage.go(agv, now)
        elif agv.waiting_since is not None:  # queued in a lane, stopped: it sets off now
            agv.still_since = now
        last = agv.path[-1]
        name = self.edge_name
        back = self.lanes.spacing if agv.queued else HOLD_SLACK  # queued: short of the end
        self.driver.drive(agv.id, [name[d] for d in agv.path], name[last],
                          self.length[last] - back, hold=HOLD)  # fmt: skip
        agv.go()

    # ------------------------------------------------------------ following SUMO

    def sync(self, by_id: dict[str, Agv], states: dict[str, VehicleState], now: float) -> None:
        """Follow what SUMO reports of the AGVs that can move: progress along the path,
        arrival, releases, and what each body covers (for the monitor).

        Only AGVs SUMO reports are looked at: those put to rest (:meth:`Sumo.rest`) stand
        at their hold stop, so nothing about them changes. A standing AGV's ``still_since``
        is "now"; for a resting one that is implied and set when it drives off
        (:meth:`send_route`)."""
        coverage, driver = self.coverage, self.driver
        edge_dir, length, clearance = self.edge_dir, self.length, self.settings.clearance
        row_of, front_row, front_offset = self.row_of, self.front_row, self.front_offset
        for vid, st in states.items():
            agv = by_id[vid]
            old = agv.state
            if st != old:
                edge, offset, _, _ = st
                if cruising(agv, old, st):
                    cruise(agv, st, now)
                else:
                    self.progress(agv, st, now)
                    front_row[agv.index] = row_of[agv.path[0]]  # path[0] may have changed
                agv.state = st
                front_offset[agv.index] = offset
                # what it covers: the segment direction it is on and the stations its
                # body (with its min gap) reaches, from SUMO's position alone
                d = edge_dir[edge]
                near_end = offset >= length[d] - 0.5
                covers = (
                    (d, near_end),
                    ((d[1],) if near_end else ()) + ((d[0],) if offset < clearance else ()),
                )
                if covers != agv.covers:
                    coverage.move(agv.covers, covers)
                    agv.covers = covers
            elif agv.standing:
                agv.still_since = now
                if st.stopped:
                    driver.rest(vid)  # held at its stop: no need to read it again

    def progress(self, agv: Agv, st: VehicleState, now: float) -> None:
        while self.edge_dir[st.edge] != agv.path[0]:
            if len(agv.path) == 1:
                break  # never skip past the authorised path
            agv.pass_front()
            self.usage.passed(agv)
        # arrival at the end of the authorised path (before releasing: standing matters)
        last = agv.path[0]
        at_end = len(agv.path) == 1 and st.offset >= self.length[last] - 10 * HOLD_SLACK
        if at_end and (st.stopped or st.speed < 1e-3) and not agv.standing:
            agv.stand()
            self.usage.stand(agv, now)
            agv.idle_since = now
            if self.senses:
                self.res.stand(agv)
        clear = st.offset >= min(self.settings.clearance, self.length[agv.path[0]])
        if agv.tail:  # release the stations the body has left behind
            keep_tail = None if clear else agv.path[0][0]
            ahead = {d[1] for d in agv.path}
            for s in list(agv.tail):
                if s != keep_tail and s not in ahead:
                    self.res.release(agv, s)
                    agv.tail.remove(s)
        if agv.zones:
            self._release_zones(agv, clear)
        if abs(st.offset - agv.last_offset) > 1e-6 or agv.standing:
            agv.still_since = now
        agv.last_offset = st.offset

    def _release_zones(self, agv: Agv, clear: bool) -> None:
        """Release the zones the AGV is no longer inside: it stands on none of their
        stations, its body has left their directions, and it is not authorised into them
        (an AGV standing at a zone's outer end is outside)."""
        enters, station_zones = self.enters, self.station_zones
        needed: set[str] = set()
        for d in agv.path[1:] if agv.standing else agv.path:
            needed.update(enters.get(d, ()))
        if agv.standing:
            needed.update(station_zones.get(agv.at, ()))
        elif not clear and agv.prev is not None:
            needed.update(enters.get(agv.prev, ()))
        for s in agv.tail:
            needed.update(station_zones.get(s, ()))
        for z in [z for z in agv.zones if z not in needed]:
            self.res.release(agv, z)
