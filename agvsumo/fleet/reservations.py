"""Who holds which resource and who waits for what: pure Python, no SUMO.

A resource is a station id or a zone id (:mod:`agvsumo.topology`). Stations and most zones
have one owner. A same-direction block has several: the AGVs inside it, each with the
direction it entered by; another may join only by that direction too.

Requests are granted whole or not at all, first come, first served: an AGV waits behind
an earlier waiter for a resource, unless that waiter cannot go anyway because another
resource it needs is held (by this AGV or any other): a queue never holds up an AGV for
one that is itself held up, so queues alone make no deadlock.
"""

from __future__ import annotations

from agvsumo.fleet.agv import Agv, Direction
from agvsumo.topology import Topology


class Reservations:
    def __init__(self, topology: Topology, agvs: list[Agv]):
        self.agvs = agvs
        self.owner: dict[str, int] = {}  # exclusive resource -> AGV index
        self.users: dict[str, dict[int, Direction]] = {}  # shared zone -> AGV -> entry
        self.shared = frozenset(z.id for z in topology.zones.values() if z.shared)
        self.zone_ids = frozenset(topology.zones)
        # resource -> {AGV index: (since, index)} of those waiting for it
        self.queue: dict[str, dict[int, tuple[float, int]]] = {}
        self.entries: dict[int, dict[str, Direction]] = {}  # a waiter's ways into blocks

    def holder(self, resource: str) -> int | None:
        """The owner of an exclusive resource (shared zones: None)."""
        return self.owner.get(resource)

    def acquire(self, agv: Agv, resources, entries: dict[str, Direction] | None = None) -> None:
        for r in resources:
            if r in self.shared:  # the way in is kept from the first time
                self.users.setdefault(r, {}).setdefault(agv.index, (entries or {}).get(r))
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

    def blocker(
        self, agv: Agv, need: tuple[str, ...], now: float, entries: dict[str, Direction]
    ) -> int | None:
        """Who stands in the way of ``need``: a holder (for a same-direction block, one
        that entered it another way), or an earlier waiter that could go."""
        index = agv.index
        holder = self._holder(index, need, entries)
        if holder is not None:
            return holder
        mine = agv.request[1] if agv.request and agv.request[0] == need else now
        for r in need:
            if r in agv.held:
                continue  # nothing to wait for (every waiter for it waits for this AGV)
            for other, key in self.queue.get(r, {}).items():
                if other == index or key >= (mine, index):
                    continue
                theirs = self.agvs[other].request
                if (
                    theirs
                    and self._holder(other, theirs[0], self.entries.get(other, {})) is not None
                ):
                    continue  # it waits for a holder (maybe this AGV): it would not go first
                return other
        return None

    def _holder(self, index: int, need: tuple[str, ...], entries: dict[str, Direction]):
        """An AGV holding part of ``need`` against AGV ``index``, or None."""
        owner = self.owner
        for r in need:
            holder = owner.get(r, index)
            if holder != index:
                return holder
            if r in self.shared:  # a way in unlike the way those inside came
                users = self.users.get(r, {})
                entry = entries.get(r)
                if index not in users and entry is not None:
                    for other, theirs in users.items():
                        if theirs != entry:
                            return other
        return None

    def enqueue(
        self, agv: Agv, need: tuple[str, ...], now: float, entries: dict[str, Direction]
    ) -> None:
        if agv.request is None or agv.request[0] != need:
            self.dequeue(agv)
            agv.request = (need, now)
            if entries:
                self.entries[agv.index] = entries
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
            self.entries.pop(agv.index, None)

    def free_for(self, agv_index: int, resource: str, entry: Direction | None = None) -> bool:
        """No other AGV holds ``resource``; a shared zone: the AGV is inside, or all inside
        entered by ``entry``."""
        if resource in self.shared:
            users = self.users.get(resource, {})
            return agv_index in users or all(e == entry for e in users.values())
        return self.owner.get(resource, agv_index) == agv_index
