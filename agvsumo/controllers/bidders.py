"""CNET's bids for one step's auctions, computed for all AGVs at once (report 6.2.1)."""

from __future__ import annotations

import math

import numpy as np

from agvsumo.world.view import AgvView, TransportView, View


class Bidders:
    """The AGVs' replies in one step's auctions, computed for all at once.

    Within a step nothing an AGV bids with changes (the fleet acts on the decisions
    afterwards) except that a winner declines from then on; so
    :meth:`~agvsumo.controllers.cnet.CnetController.bid`
    over every AGV becomes one array of distances per auction, with the same values (the
    same two numbers added), the same declines and the same award (the smallest bid, the
    lower index on a tie). A subclass that bids otherwise keeps its own ``bid``.
    """

    def __init__(self, cnet, view: View, generic: bool):
        self.cnet, self.view = cnet, view
        self.ids = [a.id for a in view.agvs]
        self.generic = generic
        self.rules = None
        if self.generic:
            return
        d = cnet.distances
        free = [a for a in view.agvs if a.id not in cnet.assigned and a.load is None]
        self.rules = cnet.charging if cnet.charging.on(view) else None
        if self.rules is not None:
            free = [a for a in free if not self.rules.busy(view, a)]
        self.free = np.array([a.index for a in free], dtype=np.intp)
        self.rows = np.array([d.index[a.committed] for a in free], dtype=np.intp)
        self.left = np.array([a.committed_distance for a in free], dtype=float)
        self.open = np.ones(len(free), dtype=bool)
        self.slot = {a.id: k for k, a in enumerate(free)}

    def bids(self, transport: TransportView) -> np.ndarray:
        """Every AGV's bid in fleet order (nan: it declines)."""
        out = np.full(len(self.ids), np.nan)
        if self.generic:
            for a in self.view.agvs:
                b = self.cnet.bid(a, transport)
                out[a.index] = np.nan if b is None else b
            return out
        live = self._live(transport)
        out[self.free[live]] = (
            self.left[live] + self.cnet.distances.to(transport.pick)[self.rows[live]]
        )
        return out

    def _live(self, transport: TransportView) -> np.ndarray:
        """The slots of the free AGVs still bidding, those short of energy for this
        transport left out (batteries on)."""
        live = np.flatnonzero(self.open)
        if self.rules is not None and live.size:
            agvs, view = self.view.agvs, self.view
            ok = [self.rules.affordable(view, agvs[self.free[k]], transport.pick, transport.drop)
                  for k in live.tolist()]  # fmt: skip
            live = live[np.array(ok, dtype=bool)]
        return live

    def best(self, transport: TransportView) -> int | None:
        """The index of the AGV with the smallest finite bid (the lower index on a tie)."""
        if self.generic:
            bids = self.bids(transport)
            ok = np.flatnonzero(np.isfinite(bids))
            return int(ok[np.argmin(bids[ok])]) if ok.size else None
        live = self._live(transport)
        if not live.size:
            return None
        bids = self.left[live] + self.cnet.distances.to(transport.pick)[self.rows[live]]
        k = int(np.argmin(bids))  # the first smallest: the lowest index
        return int(self.free[live[k]]) if math.isfinite(bids[k]) else None

    def awarded(self, agv: AgvView) -> None:
        if not self.generic and agv.id in self.slot:
            self.open[self.slot[agv.id]] = False
