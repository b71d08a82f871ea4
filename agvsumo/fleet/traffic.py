"""The traffic rules that act on more than one AGV, applied after the step's reservations.

In order (``docs/running.md`` states what they guarantee):

1. **Dead-end regions keep their way out.** An AGV standing on a region's mouth never waits
   there for the region (a stack: its stations) while another AGV holds it: the holder's
   only way out is that station. It *yields*: it drives on to the nearest station outside
   (pushing standing AGVs one station on where needed), its plan dropped; its controller
   plans again from there. (An AGV that knows its plan waits before the mouth instead:
   the mouth and the region are reserved together, see :mod:`~agvsumo.fleet.motion`.)
2. **Idle AGVs make way** for an AGV waiting for them (:mod:`~agvsumo.fleet.parking`), and
   so does a charging AGV (it ends its charge) for one that plans to drive on through its
   charge station; one whose plan ends there queues for it. Below ``battery_hold_pct`` a
   charging AGV makes way for nobody: passers queue behind it too, or a charger on a
   through track would have its charges cut at once, again and again, until AGVs ran flat.
3. **Cycles are broken.** A cycle of standing AGVs waiting on each other is recorded as a
   ``deadlock`` event (time, AGVs, stations), except the pair of an AGV waiting at a zone's
   entrance for it and the zone's holder waiting for that entrance, which is a ``yield``
   as in 1. Either is broken by moving one member out of its predecessor's way
   (:meth:`Traffic._way_out`: off what the other holders of that need wait for too, else
   off the need and the stations planned next, else off the need, else off the part the
   member holds; :meth:`Escapes.escape`); failing all, a member only driving to a park
   station gives that trip up. The member moved lets its predecessor have that first
   (``Agv.gave_way``), and each AGV moved asks for the rest of its move alone
   (``Agv.aside``): without either, the same deadlock came back hundreds of times in a
   run. A cycle closed only by such deferring is no deadlock: the deferring ends.
4. **Stalls end the run** (status ``deadlock``): AGVs want to move and none has moved for
   ``stall_timeout`` seconds, or one that SUMO should drive has not moved for that long.

A fleet that is not ``autonomous`` (a master control gives every move, VDA 5050) applies
no rule that moves an AGV (1 and 2, the breaking in 3): cycles and stalls are recorded as
``deadlock`` events, once each, and the run goes on (the master control must resolve them).
"""

from __future__ import annotations

from dataclasses import dataclass

from agvsumo.fleet.agv import Agv, FleetSettings, is_idle, right_of_way
from agvsumo.fleet.deadlock import Escapes, cycles, stall
from agvsumo.fleet.energy import Energy
from agvsumo.fleet.motion import Motion
from agvsumo.fleet.parking import Parking
from agvsumo.fleet.reroute import Rerouter
from agvsumo.fleet.reservations import Reservations
from agvsumo.fleet.tasks import Tasks
from agvsumo.layout.topology import Topology
from agvsumo.world.recorder import Recorder
from agvsumo.world.view import CHARGE, DROP, PICK

#: stations of a waiter's plan after what it waits for that an AGV moved out of its way
#: avoids, where it can (Traffic._onward)
ONWARD = 4
#: the rank of a way out back along the waiter's way (Traffic._way_out): the last resort
BACK = 4


@dataclass(frozen=True)
class TrafficParts:
    """What the traffic rules act through, given by the fleet that owns each part."""

    agvs: list[Agv]
    res: Reservations
    motion: Motion
    parking: Parking
    tasks: Tasks
    rec: Recorder
    topology: Topology
    settings: FleetSettings
    escapes: Escapes
    energy: Energy | None = None
    rerouter: Rerouter | None = None  # None: no rerouting round jams


class Traffic:
    def __init__(self, parts: TrafficParts):
        settings, topology = parts.settings, parts.topology
        self.agvs = parts.agvs
        self.res, self.motion, self.parking = parts.res, parts.motion, parts.parking
        self.tasks, self.rec, self.energy = parts.tasks, parts.rec, parts.energy
        self.zones, self.enters = topology.zones, topology.enters
        self.stall_timeout = settings.stall_timeout
        self.charging = settings.battery is not None  # queues for chargers may wait
        self.hold_pct = settings.battery.hold_pct if self.charging else 0.0
        self.escapes, self.rerouter = parts.escapes, parts.rerouter
        self.autonomous = settings.autonomous  # False: find and record, move no AGV
        self._stall_told = False  # (not autonomous) this stall is recorded already
        # station -> what of each region it is the mouth of an AGV there may not wait for:
        # the region's zone, or a stack's stations (Topology.stacked)
        self.mouths: dict[str, tuple[str, ...]] = {}
        for z in topology.regions:
            inside = (z.id,) if z.id in topology.zones else tuple(sorted(z.stations))
            self.mouths[z.mouth] = (*self.mouths.get(z.mouth, ()), *inside)
        self._cycles: set[frozenset[int]] = set()  # cycles met in the last step
        self._detoured: list[Agv] = []  # AGVs whose detoured flag is set
        self.last_progress = 0.0  # the last time an AGV that wants to move moved
        self.stalled = False

    def clear_detours(self) -> None:
        for agv in self._detoured:
            agv.detoured = False
        self._detoured.clear()

    def apply_rules(self, now: float) -> bool:
        """Rules 1 to 4 of the module doc; True if the fleet has stalled."""
        if self.autonomous:
            self._region_yields(now)
            self._make_way(now)
            if self.rerouter is not None:
                self._reroute(now)
        self._break_cycles(now)
        self._check_stall(now)
        return self.stalled

    # ------------------------------------------------------------ 1. regions

    def _region_yields(self, now: float) -> None:
        mouths, owner = self.mouths, self.res.owner
        if not mouths:
            return
        for agv in self.agvs:
            if agv.waiting_since is None or agv.at not in mouths:
                continue
            need = agv.request[0] if agv.request else ()
            held = [z for z in mouths[agv.at] if z in need and owner.get(z, agv.index) != agv.index]
            if held:
                mouth = agv.at
                moves = self.escapes.escape(agv, frozenset((mouth, *held)))
                if moves:
                    self._move(moves, "yield", now)
                    # the region's AGV goes out first: a controller that plans a station at
                    # a time sent the AGV straight back onto the mouth, which its body had
                    # not yet left, and the region's loaded AGV never got out (random4, the
                    # field method: 20 yields in 300 s, even with two AGVs)
                    agv.gave_way = (owner[held[0]], frozenset((mouth,)), frozenset(agv.plan))
                    _pushed_defer(moves)
                    for a, _ in moves:
                        a.aside = len(a.plan)

    def _reroute(self, now: float) -> None:
        """AGVs that waited long in a jam take another way (:mod:`~agvsumo.fleet.reroute`)."""
        for agv, route in self.rerouter.candidates(self.agvs, now):
            agv.plan = route
            agv.blocked_by, agv.blocked_at = None, ()
            self.res.dequeue(agv)
            self.rec.event(now, "reroute", agv.id, None, route[-1])
            self.motion.authorise(agv, now)

    # ------------------------------------------------------------ 2. making way

    def _make_way(self, now: float) -> None:
        """Idle AGVs that others wait for move on: to a park, a next station, or along the
        shortest way out. One that cannot move now is given the shortest route out and
        waits for it, so a ring of AGVs closed by an idle one is a cycle, broken by rule 3.
        (Idle AGVs that wait for nothing have been unblocked in :meth:`Fleet.advance`.)"""
        agvs = self.agvs
        for agv in list(agvs):
            if agv.blocked_by is None:
                continue
            other = agvs[agv.blocked_by]
            charging = other.task == CHARGE and _passes(agv, other.at)
            if charging and self.energy.pct(other.index) < self.hold_pct:
                continue  # it keeps its charger: agv queues behind it
            if not (is_idle(other) or charging) or other.load or other.assigned or other.blocked_by:
                continue
            avoid = frozenset(agv.blocked_at)
            if charging:  # it gives its charge up to let agv by; its controller brings it back
                other.task = None  # (as idle for the moves below; ended if one is found)
            if self._aside(other, avoid, now):
                self._end_charge(other, charging, now)
                self.rec.event(now, "make_way", other.id, None, other.path[0][1])
                self.motion.authorise(other, now)
                continue
            moves = self._way_out(other, agv)[1]
            if not moves:  # no way out now: it waits for one, so cycles show
                route = self.escapes.route_out(other, avoid)
                moves = [(other, route)] if route else None
            if moves:
                self._end_charge(other, charging, now)
                self._move(moves, "make_way", now)
            elif charging:
                other.task = CHARGE  # nowhere to go: it charges on

    def _aside(self, agv: Agv, avoid: frozenset[str], now: float) -> bool:
        """Plan ``agv`` (idle) to a park station, or a next station, outside ``avoid``."""
        agvs, parking = self.agvs, self.parking
        return parking.send(agv, agvs, now, avoid) or parking.step_aside(agv, agvs, avoid)

    def _onward(self, waiter: Agv) -> frozenset[str]:
        """The stations (and the zones) ``waiter`` plans to drive through next after what
        it waits for: an AGV moved out of its way onto them would be in its way again at
        once (on a street mesh two AGVs swapping over a two-way segment were each moved
        onto the other's next station, 50 times in a row)."""
        plan, enters = waiter.plan, self.enters
        need = waiter.blocked_at
        k = next((i + 1 for i in range(len(plan) - 1, -1, -1) if plan[i] in need), 0)
        ahead = plan[k : k + ONWARD]
        prev = plan[k - 1] if k else waiter.path[-1][1]
        out = set(ahead)
        for s in ahead:
            out.update(enters.get((prev, s), ()))
            prev = s
        return frozenset(out)

    def _end_charge(self, agv: Agv, charging: bool, now: float) -> None:
        if charging:  # (its task is already cleared: the charge's end is recorded)
            self.tasks.end_charge(agv, now)

    # ------------------------------------------------------------ 3. cycles

    def _break_cycles(self, now: float) -> None:
        agvs = self.agvs
        active = set()
        for cycle in cycles(agvs):
            if self._defer_ends(cycle):
                continue  # someone only let another go first: it goes on asking instead
            key = frozenset(cycle)
            active.add(key)
            kind = "yield" if self._zone_entrance(cycle) else "detour"
            if key not in self._cycles and (kind == "detour" or not self.autonomous):
                members = [agvs[i] for i in sorted(cycle)]
                stations = sorted({s for m in members for s in m.blocked_at if ":" not in s})
                self.rec.event(now, "deadlock", " ".join(m.id for m in members), None,
                               " ".join(stations))  # fmt: skip
            if self.autonomous:
                self._break(cycle, kind, now)
        self._cycles = active

    def _defer_ends(self, cycle: list[int]) -> bool:
        """Members that wait only because they let the AGV they wait for go first (see
        :meth:`_break`) stop deferring; True if there were any."""
        found = False
        for i in cycle:
            m = self.agvs[i]
            if m.gave_way is not None and m.blocked_by == m.gave_way[0]:
                m.gave_way = None
                found = True
        return found

    def _zone_entrance(self, cycle: list[int]) -> bool:
        """A pair: one waits for a zone the other holds, the other for the first's station."""
        if len(cycle) != 2:
            return False
        a, b = (self.agvs[i] for i in cycle)
        return any(
            x.at in y.blocked_at and any(r in self.zones and r in x.blocked_at for r in y.held)
            for x, y in ((a, b), (b, a))
        )

    def _break(self, cycle: list[int], kind: str, now: float) -> None:
        """Move the member with the least right of way (:func:`right_of_way`) that has a
        way out off what its predecessor needs, by the best way (:meth:`_way_out`'s rank),
        moving the fewest AGVs (then the fewest stations, then the lowest index); a way
        back along its predecessor's way counts only where no member has another."""
        agvs, best = self.agvs, None
        for k, i in enumerate(cycle):
            waiter, mover = agvs[i], agvs[cycle[(k + 1) % len(cycle)]]
            held = mover.held.intersection(waiter.blocked_at) - self.res.shared
            if mover.task in (PICK, DROP) or not held:
                continue
            rank, moves, need = self._way_out(mover, waiter)
            if moves and not self.escapes.futile(moves, waiter):
                cost = (rank == BACK, right_of_way(mover), rank, len(moves),
                        sum(len(s) for _, s in moves), mover.index)  # fmt: skip
                if best is None or cost < best[0]:
                    best = (cost, moves, waiter, mover, need)
        if best is not None:
            _, moves, waiter, mover, need = best
            self._move(moves, kind, now)
            # it lets the waiter go first; only what is left of its move aside, not yet
            # granted, goes before the waiter: a plan its controller gives it on the way,
            # back along the stations it was moved over, must wait like any other
            mover.gave_way = (waiter.index, need, frozenset(mover.plan))
            _pushed_defer(moves)
            for agv, _ in moves:  # the rest of each move is taken as it is (Agv.aside)
                agv.aside = len(agv.plan)
            return
        for i in sorted(cycle):
            m = agvs[i]
            if m.parking:  # it needs to go nowhere: it gives the trip up, for a while
                self.parking.unpark(m)
                m.park_retry = now + self.parking.settings.park_after
                self.rec.event(now, kind, m.id, None, m.path[-1][1])
                m.blocked_by, m.blocked_at = None, ()
                self.res.dequeue(m)
                return

    def _way_out(self, mover: Agv, waiter: Agv) -> tuple[int, list | None, frozenset[str]]:
        """``(rank, moves, given)``: moves that take ``mover`` off the knot round ``waiter``
        as well (:meth:`_knot`; rank 0), else to a station outside what ``waiter`` needs and
        the stations it plans next (:meth:`_onward`; 1), else outside what it needs (2),
        else outside what it holds of that (ahead along the waiter's way, where a one-way
        track leaves no other) and not back along the waiter's way (3), else back along
        it (``BACK``), else ``(BACK, None, ...)``: :meth:`Escapes.escape`. ``given`` is
        what the mover then lets the waiter have first: what it waits for and the stations
        it plans next, not only what it waits for now (a three-AGV cycle at a street mesh's
        junction of three one-track chains came back every 52 s, each mover sent back into
        the next one's way), and with rank 0 the knot too (read before any move: one may
        push the waiter)."""
        escape, need = self.escapes.escape, frozenset(waiter.blocked_at)
        near = need | self._onward(waiter)
        knot = self._knot(waiter, mover)
        if knot - near:
            moves = escape(mover, near | knot)
            if moves:
                return 0, moves, near | knot
        moves = escape(mover, near)
        if moves:
            return 1, moves, near
        moves = escape(mover, need)
        if moves:
            return 2, moves, near
        part = frozenset(mover.held.intersection(need))
        moves = escape(mover, part | self._behind(waiter, part))
        if moves:
            return 3, moves, near
        return BACK, escape(mover, part), near

    def _knot(self, waiter: Agv, mover: Agv) -> frozenset[str]:
        """What the other AGVs holding part of ``waiter``'s need wait for and plan next:
        the cycle follows one holder of a request, which waits for all of them (a mover
        put in the way of another holder was sent back, and the same three-AGV deadlock
        of a street mesh came back every 20 s; docs/running.md, "the whole knot")."""
        out: set[str] = set()
        for h in self.res.holders(waiter.index, waiter.blocked_at):
            other = self.agvs[h]
            if h != mover.index and other.blocked_at:
                out.update(other.blocked_at)
                out.update(self._onward(other))
        return frozenset(out)

    @staticmethod
    def _behind(waiter: Agv, part: frozenset[str]) -> frozenset[str]:
        """The stations of ``waiter``'s way up to ``part`` (what the mover holds of its
        need), its own among them: a mover moved off only ``part`` should go on ahead
        of it, not back towards it, where it would be in its way at once (a region's
        loaded AGV and an AGV in the one-track chain to its mouth swapped places and back
        every 11 s for 300 s)."""
        behind = {waiter.at} if waiter.at is not None else set()
        for s in waiter.plan:
            if s in part:
                break
            behind.add(s)
        return frozenset(behind)

    def _move(self, moves: list[tuple[Agv, list[str]]], kind: str, now: float) -> None:
        """Send each AGV along its stations (its plan dropped, its controller plans again
        from where it stops)."""
        for agv, stations in moves:
            self.tasks.cancel_wait(agv)
            agv.parking, agv.park_target = False, None
            agv.plan = list(stations)
            agv.aside = 0
            agv.blocked_by, agv.blocked_at = None, ()
            self.res.dequeue(agv)
            if not agv.detoured:
                agv.detoured = True
                self._detoured.append(agv)
            self.rec.event(now, kind, agv.id, None, stations[-1])
        for agv, _ in moves:
            self.motion.authorise(agv, now)

    # ------------------------------------------------------------ 4. stalls

    def _check_stall(self, now: float) -> None:
        progress, culprits = stall(self.agvs, now, self.stall_timeout, self.last_progress,
                                            self.charging)  # fmt: skip
        self.last_progress = progress
        if culprits is None:
            self._stall_told = False
        if culprits is None or self.stalled or self._stall_told:
            return
        where = sorted({s for a in culprits for s in (a.blocked_at or (a.path[0][1],))
                        if ":" not in s})  # fmt: skip
        self.rec.event(now, "deadlock", " ".join(a.id for a in culprits), None, " ".join(where))
        if self.autonomous:
            self.stalled = True
        else:  # the master control's to resolve: the run goes on
            self._stall_told = True


def _passes(waiter: Agv, station: str) -> bool:
    """Whether ``waiter`` plans to drive on through ``station``, not to stop there: a
    charging AGV there then makes way; one that waits to charge there queues. (A waiter
    queued in a lane waits for the lane's end, which is no longer in its plan.)"""
    plan = waiter.plan
    if waiter.queued and waiter.path[-1][1] == station:
        return bool(plan)
    return bool(plan) and plan[-1] != station and station in plan


def _pushed_defer(moves: list[tuple[Agv, list[str]]]) -> None:
    """Each AGV pushed on by a move lets the mover have the stations of its move first:
    a controller that sent a pushed AGV straight back took them again before the mover,
    which its body still blocked, could pass (three AGVs round a region's mouth on a
    street mesh: the same cycle every 9 s, 33 times)."""
    mover, stations = moves[0]
    way = frozenset((mover.at, *stations)) if mover.at else frozenset(stations)
    for agv, _ in moves[1:]:
        agv.gave_way = (mover.index, way, frozenset(agv.plan))
