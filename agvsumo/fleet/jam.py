"""Who waited for whom when a run ended stuck: ``jam.csv`` of ``run --out``.

A run that ends in a ``deadlock`` (a stall) or a ``livelock`` (no pick-up or drop for
``progress_timeout``) says when and which stations; to see *why* one needs every AGV's
place and wait at that moment. :func:`jam_table` takes that snapshot from the fleet's own
state when the run ends: per AGV its state (:func:`~agvsumo.fleet.agv.state_of`), where it
is (the station it stands on, or the segment direction it drives or queues on, ``u->v``),
whether it is queued in a lane, its load and the transport it is assigned to, its task,
the AGV it waits for, what it asks for (stations and zone ids), since when, what it holds,
and the wait-for cycle it is part of (its members, in waiting order), if any.
"""

from __future__ import annotations

import pandas as pd

from agvsumo.fleet.agv import Agv, state_of
from agvsumo.fleet.deadlock import cycle_from

COLUMNS = ("time", "agv", "state", "where", "queued", "load", "assigned", "task",
           "waits_for", "asks_for", "waiting_since", "holds", "cycle")  # fmt: skip


def jam_table(agvs: list[Agv], now: float) -> pd.DataFrame:
    """One row per AGV at ``now`` (see the module doc)."""
    rows = [_row(agv, agvs, now) for agv in agvs]
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _row(agv: Agv, agvs: list[Agv], now: float) -> tuple:
    u, v = agv.path[-1] if agv.queued else agv.path[0]
    where = agv.at if agv.at is not None else f"{u}->{v}"
    by = agv.blocked_by
    cycle = cycle_from(agvs, agv) if by is not None else None
    in_cycle = cycle is not None and agv.index in cycle
    return (
        now,
        agv.id,
        state_of(agv),
        where,
        agv.queued,
        agv.load or "",
        agv.assigned or "",
        agv.task or "",
        agvs[by].id if by is not None else "",
        " ".join(agv.blocked_at),
        agv.waiting_since if agv.waiting_since is not None else "",
        " ".join(sorted(agv.held)),
        " ".join(agvs[i].id for i in cycle) if in_cycle else "",
    )
