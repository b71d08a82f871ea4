"""The rules of stacks: dead-end regions of more than one station that hold several AGVs,
last in, first out (``stacks``; :meth:`agvsumo.layout.topology.Topology.stacked`,
``docs/running.md``, "Stacks").

:class:`~agvsumo.fleet.motion.Motion` asks :meth:`Stacks.down` what a step down into a stack
takes with it, and :meth:`Stacks.below` who stands in the way of a way down that the
reservations would grant.
"""

from __future__ import annotations

from collections.abc import Callable

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.reservations import Reservations
from agvsumo.layout.topology import Topology


class Stacks:
    def __init__(self, topology: Topology, reservations: Reservations,
                 goal: Callable[[Agv], str | None]):  # fmt: skip
        self.depth = topology.depth  # stack stations: segments from the mouth
        self.parent = topology.parent
        self.under = {s: tuple(sorted(b)) for s, b in topology.below.items()}
        self.res = reservations
        self.goal = goal  # the station an AGV drives to pick up or drop at, if known

    def down(self, agv: Agv, plan: list[str], steps: list[str], dirs: list,
             zones: tuple[str, ...], enters) -> tuple[str, ...]:  # fmt: skip
        """Where ``plan`` goes on from the last of ``steps`` deeper into a stack, the steps
        on down to where it turns back up or ends are added, and so are they from a
        stack's mouth it goes on into (unless that is the end of a move aside); returns
        the zones. A way down is granted whole, so no AGV waits in a stack on its way
        down, nor on its mouth, in the way of AGVs deeper in that wait to come up. An AGV
        coming up asks for a station at a time: it waits only for AGVs above it, each on
        its way up or busy at a station, so a stack holds no cycle of its own."""
        depth, n = self.depth, len(steps)
        if agv.aside == 1 and steps[-1] not in depth:
            return zones
        while n < len(plan):
            d = (steps[-1], plan[n])
            if depth.get(d[1], 0) <= depth.get(d[0], 0) or d in dirs or d in agv.path:
                break
            dirs.append(d)
            steps.append(d[1])
            zones = (*zones, *enters.get(d, ()))
            n += 1
        return zones

    def below(self, agv: Agv, dirs: list, need: tuple) -> tuple[int | None, tuple]:
        """``(holder, need)``: an AGV in the way of ``agv`` driving ``dirs`` down a stack,
        and ``need`` with the stations that must be clear (what ``agv`` then waits for, so
        that the rules that make way and break cycles move AGVs off all of them: an idle
        AGV made way from one station below to the next and back, every 7 s, on a random
        layout); ``(None, need)`` if none. In the way: one holding a station at or below
        the first station it goes down to, or, where ``agv`` drives to a pick or drop
        further down, one on the way there (one beside it, in another branch, waits for
        it to come back up: last in, first out). A controller that plans a station at a
        time (the field method) went down a step with an AGV below it that wanted out,
        and the two swapped places and back every 15 s."""
        depth = self.depth
        top = next((v for u, v in dirs if v in depth and depth[v] > depth.get(u, 0)), None)
        if top is None:
            return None, need
        goal, way = self.goal(agv), None
        if goal in self.under[top]:
            way = {goal}
            while goal != top:
                goal = self.parent[goal]
                way.add(goal)
        owner, me = self.res.owner, agv.index
        clear = self.under[top] if way is None else sorted(way)
        held = [s for s in clear if owner.get(s, me) != me]
        if not held:
            return None, need
        return owner[held[0]], (*need, *(s for s in clear if s not in need))
