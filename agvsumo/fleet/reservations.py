"""Who holds which resource and who waits for what: pure Python, no SUMO.

A resource is a station id or a zone id (:mod:`agvsumo.layout.topology`). Stations and most zones
have one owner. A same-direction block has several: the AGVs inside it, each with the way
it drives it (None until it drives a member direction); an AGV may drive a member
direction only if no other inside drives another way.

Requests are granted whole or not at all, first come, first served: an AGV waits behind
an earlier waiter for a resource, unless that waiter cannot go anyway because another
resource it needs is held (by this AGV or any other): a queue never holds up an AGV for
one that is itself held up, so queues alone make no deadlock. An AGV moved aside to break
a deadlock (:mod:`~agvsumo.fleet.traffic`) waits for the AGV it was moved for, for what
that one still waits for, except along its way aside; and that one does not queue behind it.
"""

from __future__ import annotations

from agvsumo.fleet.agv import Agv, Direction
from agvsumo.layout.topology import Topology


class Reservations:
    def __init__(self, topology: Topology, agvs: list[Agv]):
        self.agvs = agvs
        self.owner: dict[str, int] = {}  # exclusive resource -> AGV index
        self.users: dict[str, dict[int, int | None]] = {}  # shared zone -> AGV -> its way
        self.senses = {z.id: z.senses for z in topology.zones.values() if z.shared}
        self.shared = frozenset(self.senses)
        self.zone_ids = frozenset(topology.zones)
        # resource -> {AGV index: (since, index)} of those waiting for it
        self.queue: dict[str, dict[int, tuple[float, int]]] = {}
        self.ways: dict[int, dict[str, int]] = {}  # a waiter's ways through shared zones

    def acquire(self, agv: Agv, resources, ways: dict[str, int] | None = None) -> None:
        for r in resources:
            if r in self.shared:
                users = self.users.setdefault(r, {})
                way = (ways or {}).get(r)
                if way is not None or agv.index not in users:
                    users[agv.index] = way
            else:
                self.owner[r] = agv.index
            agv.held.add(r)
            if r in self.zone_ids:
                agv.zones.add(r)

    def release(self, agv: Agv, resource: str) -> None:
        if resource in self.shared:
            users = self.users.get(resource)
            if users is not None:
                users.pop(agv.index, None)
                if not users:
                    del self.users[resource]
        elif self.owner.get(resource) == agv.index:
            del self.owner[resource]
        agv.held.discard(resource)
        agv.zones.discard(resource)

    def stand(self, agv: Agv) -> None:
        """The AGV has stopped: it drives no way through the same-direction blocks it is
        in until it drives a member direction again."""
        for z in agv.zones:
            if z in self.shared:
                self.users[z][agv.index] = None

    def blocker(
        self, agv: Agv, need: tuple[str, ...], now: float, ways: dict[str, int]
    ) -> int | None:
        """Who stands in the way of ``need``: a holder (for a same-direction block, one
        inside that drives it another way), or an earlier waiter that could go."""
        index = agv.index
        holder = self._holder(index, need, ways)
        if holder is not None:
            return holder
        if agv.gave_way is not None:
            waiter = self._gave_way_to(agv, need)
            if waiter is not None:
                return waiter
        mine = agv.request[1] if agv.request and agv.request[0] == need else now
        for r in need:
            if r in agv.held:
                continue  # nothing to wait for (every waiter for it waits for this AGV)
            for other, key in self.queue.get(r, {}).items():
                if other == index or key >= (mine, index):
                    continue
                waiter = self.agvs[other]
                theirs = waiter.request
                if theirs and self._holder(other, theirs[0], self.ways.get(other, {})) is not None:
                    continue  # it waits for a holder (maybe this AGV): it would not go first
                if waiter.gave_way is not None and waiter.gave_way[0] == index:
                    continue  # it lets this AGV go first
                return other
        return None

    def _gave_way_to(self, agv: Agv, need: tuple[str, ...]) -> int | None:
        """The AGV that ``agv`` was moved aside for, if that one still waits for some of
        what ``agv`` needs now: it goes first (else the move could be undone at once, its
        body still holding what it left, and the deadlock come back)."""
        w, given, aside = agv.gave_way
        if aside.intersection(need):
            return None  # its move aside itself goes first
        theirs = self.agvs[w].request
        if theirs is not None and given.intersection(theirs[0]):
            return w if given.intersection(need) else None
        agv.gave_way = None  # the waiter has what it needed, or wants it no more
        return None

    def holders(self, index: int, need) -> set[int]:
        """Every AGV but ``index`` that holds part of ``need`` (for a same-direction
        block, the first found inside driving it another way): a request waits for all."""
        return set(self._holding(index, need, self.ways.get(index, {})))

    def _holder(self, index: int, need: tuple[str, ...], ways: dict[str, int]):
        """The first AGV holding part of ``need`` against AGV ``index``, or None."""
        return next(self._holding(index, need, ways), None)

    def _holding(self, index: int, need, ways: dict[str, int]):
        """The AGVs holding part of ``need`` against AGV ``index``, in the order of
        ``need`` (a holder of several parts once for each)."""
        owner = self.owner
        for r in need:
            holder = owner.get(r, index)
            if holder != index:
                yield holder
            elif r in self.shared:
                other = self._other_way(index, r, ways.get(r))
                if other is not None:
                    yield other

    def _other_way(self, index: int, zone: str, way: int | None) -> int | None:
        """An AGV inside the shared ``zone`` driving it another way than ``way``."""
        if way is not None:
            for other, theirs in self.users.get(zone, {}).items():
                if other != index and theirs is not None and theirs != way:
                    return other
        return None

    def enqueue(self, agv: Agv, need: tuple[str, ...], now: float, ways: dict[str, int]) -> None:
        if agv.request is None or agv.request[0] != need:
            self.dequeue(agv)
            agv.request = (need, now)
            if ways:
                self.ways[agv.index] = ways
            for r in need:
                self.queue.setdefault(r, {})[agv.index] = (now, agv.index)

    def dequeue(self, agv: Agv) -> None:
        if agv.request is not None:
            for r in agv.request[0]:
                waiters = self.queue.get(r)
                if waiters is not None:
                    waiters.pop(agv.index, None)
                    if not waiters:
                        del self.queue[r]
            agv.request = None
            self.ways.pop(agv.index, None)

    def free_for(self, agv_index: int, resource: str, direction: Direction | None = None) -> bool:
        """No other AGV holds ``resource``; a shared zone: none inside drives it another way
        than ``direction`` does."""
        if resource in self.shared:
            way = self.senses[resource].get(direction) if direction else None
            return self._other_way(agv_index, resource, way) is None
        return self.owner.get(resource, agv_index) == agv_index
