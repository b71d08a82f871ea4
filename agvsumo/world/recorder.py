"""The run's record: events as they happen and one sample per step, appended only; the
pandas frames are built when asked (as Mesa's DataCollector does)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

EVENT_COLUMNS = ["time", "kind", "agv", "transport", "station", "value"]


@dataclass
class Recorder:
    events: list[tuple] = field(default_factory=list)
    waiting: list[tuple[float, int]] = field(default_factory=list)
    messages: list[tuple[float, int, int]] = field(default_factory=list)
    soc: list[tuple[float, float, float]] = field(default_factory=list)  # batteries on

    def event(self, time, kind, agv=None, transport=None, station=None, value=math.nan):
        self.events.append((time, kind, agv, transport, station, value))

    def sample(self, time: float, waiting: int, transmissions: int, receptions: int) -> None:
        """One step: transports waiting, and the messages so far (cumulative counts)."""
        self.waiting.append((time, waiting))
        self.messages.append((time, transmissions, receptions))

    def sample_soc(self, time: float, soc: np.ndarray) -> None:
        """One step's states of charge (percent, every AGV): their mean and minimum."""
        self.soc.append((time, float(soc.mean()), float(soc.min())))

    def events_frame(self) -> pd.DataFrame:
        return pd.DataFrame(self.events, columns=EVENT_COLUMNS)

    def samples_frame(self) -> pd.DataFrame:
        w = pd.DataFrame(self.waiting, columns=["time", "waiting"])
        m = pd.DataFrame(self.messages, columns=["time", "transmissions", "receptions"])
        out = w.merge(m, on="time", how="outer")
        if self.soc:
            soc = pd.DataFrame(self.soc, columns=["time", "soc_mean_pct", "soc_min_pct"])
            out = out.merge(soc, on="time", how="outer")
        return out
