"""Progress: the fleet gets work done, or the run ends as a live-lock.

*Progress* is a pick-up or a drop beginning (an AGV reached its work). The clock of a
stretch without progress runs only while there is work some AGV could do now: a transport
waiting to be picked up and an AGV that is not loaded, or a loaded AGV (its drop waits);
AGVs stranded (battery empty) or charging cannot do it now, nor can one queued behind a
charging AGV (as for stalls), so a fleet that is charging is not counted as
idle-while-needed. A run whose stretch reaches
``progress_timeout`` seconds ends with status ``livelock`` (a ``livelock`` event, value the
stretch's length): the fleet went on moving, the stall rule did not fire, and nothing got
done. The longest stretch of the run is the measure ``longest_no_progress_s``.
"""

from __future__ import annotations

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.deadlock import waits_for_charging
from agvsumo.world.view import CHARGE


class Progress:
    def __init__(self, timeout: float):
        self.timeout = timeout
        self.since = 0.0  # start of the stretch without progress (while work waits)
        self.longest = 0.0  # the longest stretch so far, s
        self.worked = False  # a pick-up or a drop began this step (Tasks sets it)
        self.told = False  # this stretch has been reported

    def step(self, now: float, open_transports: int, agvs: list[Agv]) -> bool:
        """Account for one step; True when the stretch without progress reaches the
        timeout (once per stretch)."""
        if self.worked or not _work_waits(open_transports, agvs):
            self.worked = False
            self.since = now
            self.told = False
            return False
        stretch = now - self.since
        if stretch > self.longest:
            self.longest = stretch
        if stretch >= self.timeout and not self.told:
            self.told = True
            return True
        return False


def _work_waits(open_transports: int, agvs: list[Agv]) -> bool:
    """Some AGV could do work now: pick up a waiting transport, or drop its load (not one
    that waits, through the AGVs it waits for, for one that charges: a queue behind a
    charger on a through track moves when the charge ends)."""
    for a in agvs:
        if a.stranded or a.task == CHARGE:
            continue
        if (a.load is not None or open_transports) and not (
            a.blocked_by is not None and waits_for_charging(a, agvs)
        ):
            return True
    return False
