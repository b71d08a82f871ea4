"""Where the channel's agents are (:mod:`agvsumo.comms.channel` asks): a sender's
position, and each step's receivers by kind, from the fleet and the transports."""

from __future__ import annotations

import numpy as np

from agvsumo.comms import Receivers


class Locator:
    """Where an agent sends from: an AGV where it is, a transport at its pick location,
    the server nowhere (wired)."""

    def __init__(self, fleet, book, layout):
        self.fleet, self.book, self.stations = fleet, book, layout.stations
        self.index = {agv.id: agv.index for agv in fleet.agvs}

    def __call__(self, name: str) -> tuple[float, float] | None:
        if name in self.index:
            x, y = self.fleet.positions()[self.index[name]].tolist()
            return x, y
        t = self.book.all.get(name)
        if t is None:
            return None
        s = self.stations[t.pick]
        return s.x, s.y


class StepReceivers:
    """The receivers of a step by kind, each built only when a broadcast is for it."""

    def __init__(self, fleet, view, layout):
        self.fleet, self.view, self.layout = fleet, view, layout

    def get(self, kind: str, default=None) -> Receivers | None:
        if kind == "agv":
            return Receivers(self.fleet.ids, self.fleet.positions())
        if kind == "transport":
            ts = list(self.view.transports.values())
            st = self.layout.stations
            return Receivers(
                tuple(t.id for t in ts),
                np.array([(st[t.pick].x, st[t.pick].y) for t in ts], dtype=float).reshape(-1, 2),
            )
        return default
