"""Where each AGV was and what it did, every few simulated seconds: ``positions.csv``.

``run --out`` records it (``--positions-every S``, default 1 s; 0 leaves it out) so that a
finished run can be animated headless (``python -m agvsumo animate RUN_DIR``). A row per
AGV and sample: time, AGV, x, y (its front, as SUMO last reported it) and its activity,
one of :data:`ACTIVITIES`, the states of :func:`agvsumo.fleet.agv.state_of` with a moving
AGV told apart by what it carries or is assigned to.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from agvsumo.fleet.agv import Agv, state_of
from agvsumo.world.view import MOVING

#: what an AGV does, in the order of the codes stored
ACTIVITIES = ("idle", "moving", "to pick", "loaded", "dwelling", "waiting", "charging")
COLUMNS = ["time", "agv", "x", "y", "activity"]


_CODE = {name: k for k, name in enumerate(ACTIVITIES)}


def activity(agv: Agv) -> int:
    """The code (index in :data:`ACTIVITIES`) of what ``agv`` does now: its
    :func:`~agvsumo.fleet.agv.state_of`, a moving AGV told apart by its load."""
    state = state_of(agv)
    if state == MOVING:
        return 3 if agv.load else 2 if agv.assigned else 1
    return _CODE[state]


class Track:
    def __init__(self, every: float, ids: tuple[str, ...]):
        self.every = every
        self.ids = ids
        self._next = 0.0
        self._times: list[float] = []
        self._xy: list[np.ndarray] = []
        self._codes: list[np.ndarray] = []

    def sample(self, now: float, xy: np.ndarray, agvs: list[Agv]) -> None:
        """Keep this step if a sample is due (every ``every`` seconds from time 0)."""
        if now + 1e-9 < self._next:
            return
        self._next = now + self.every
        self._times.append(now)
        self._xy.append(np.array(xy, float))
        self._codes.append(np.array([activity(a) for a in agvs], np.int8))

    def frame(self) -> pd.DataFrame:
        n = len(self.ids)
        if not self._times:
            return pd.DataFrame(columns=COLUMNS)
        xy = np.concatenate(self._xy)
        codes = np.concatenate(self._codes)
        return pd.DataFrame({
            "time": np.repeat(self._times, n),
            "agv": np.tile(self.ids, len(self._times)),
            "x": np.round(xy[:, 0], 3),
            "y": np.round(xy[:, 1], 3),
            "activity": np.array(ACTIVITIES, dtype=object)[codes],
        })  # fmt: skip
