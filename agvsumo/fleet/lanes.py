"""Lanes: AGVs queued one behind the other on a one-way segment, as SUMO's car following
keeps them.

Holding a segment's end station is what lets an AGV drive the segment; alone, that rule
lets one AGV at a time onto each segment, so a 20 m segment carries one AGV every 21 s
however many wait (the warehouse's columns: its best throughput, 158 transports an hour,
was the rate of its top-left corner). A *lane* is a one-way segment that enters no zone
(no chain, dead-end region or block: those keep their own rules): besides the AGV holding
its end, up to ``slots`` AGVs may drive onto it and queue, each stopping one body length
and gap (``spacing``, the fleet's ``clearance``) behind the one ahead; the first stops
that far before the end station, so that no queued AGV covers either end of the segment.
A queued AGV holds no station; the first of the queue (its *head*) asks for the end
station as any AGV would, the others wait behind it in the order they came (an AGV cannot
overtake on a segment). An AGV that could drive onto a lane only to its queue takes a
place there rather than wait on the station before it, which it then frees.

Pure bookkeeping: :class:`~agvsumo.fleet.motion.Motion` authorises the places and SUMO
drives the queue.
"""

from __future__ import annotations

from agvsumo.fleet.agv import Direction
from agvsumo.layout.topology import Topology


def lane_slots(length: float, spacing: float) -> int:
    """AGVs that may queue on a one-way segment of ``length`` m, ``spacing`` m apart: the
    first ``spacing`` before its end, the last with its front at least ``spacing`` past its
    start.

    >>> lane_slots(8.0, 1.5), lane_slots(20.0, 1.5), lane_slots(2.9, 1.5)
    (4, 12, 0)
    """
    room = length - 2.0 * spacing
    return int(room // spacing) + 1 if room >= 0 else 0


class Lanes:
    def __init__(self, topology: Topology | None, length: dict[Direction, float],
                 spacing: float):  # fmt: skip
        self.spacing = spacing
        self.queue: dict[Direction, list[int]] = {}  # AGV indices, the head first
        #: the lanes: direction -> AGVs that may queue on it
        self.slots: dict[Direction, int] = {}
        if topology is None:
            return  # no lanes: one AGV per segment, as before lanes
        two_way, enters = topology.two_way, topology.enters
        for d, m in length.items():
            n = lane_slots(m, spacing)
            if n and d not in two_way and d not in enters:
                self.slots[d] = n

    def room(self, d: Direction) -> bool:
        """An AGV may take a place on ``d`` (a lane with a free place)."""
        return len(self.queue.get(d, ())) < self.slots.get(d, 0)

    def queued(self, d: Direction) -> bool:
        """AGVs queue on ``d``: nobody may drive it to its end before them."""
        return bool(self.queue.get(d))

    def join(self, d: Direction, index: int) -> None:
        self.queue.setdefault(d, []).append(index)

    def leave(self, d: Direction, index: int) -> None:
        waiting = self.queue[d]
        waiting.remove(index)
        if not waiting:
            del self.queue[d]

    def ahead(self, d: Direction, index: int) -> int | None:
        """The AGV queued right before ``index`` on ``d``, None for the head."""
        waiting = self.queue[d]
        k = waiting.index(index)
        return waiting[k - 1] if k else None

    def head(self, d: Direction) -> int:
        return self.queue[d][0]
