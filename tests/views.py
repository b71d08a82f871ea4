"""Hand-built controller views on the spur-and-corridor layout, without SUMO."""

import math
from types import MappingProxyType

from helpers import SPUR_AND_CORRIDOR

from agvsumo.layout import parse_layout
from agvsumo.layout.distances import Distances
from agvsumo.world.view import AgvView, TransportView, View

LAYOUT = parse_layout(SPUR_AND_CORRIDOR)
DIST = Distances(LAYOUT)
DIAG = math.hypot(12, 12)


def agv(
    i,
    station,
    *,
    load=None,
    load_drop=None,
    committed=None,
    left=0.0,
    plan=(),
    task=None,
    edge=("a", "f"),
):
    s = LAYOUT.stations[committed or station]
    return AgvView(
        id=f"agv{i}",
        index=i,
        station=station,
        edge=edge,
        offset=0.0,
        x=s.x,
        y=s.y,
        state="idle" if station else "moving",
        load=load,
        load_drop=load_drop,
        committed=committed or station,
        committed_from="a",
        committed_distance=left,
        plan=tuple(plan),
        task=task,
        parking=False,
        detoured=False,
    )


def transport(tid, pick, drop="d", prio=5, created=0.0):
    return TransportView(tid, pick, drop, prio, prio, created, "waiting")


def view(agvs, transports, step=5):
    ready = tuple(a.index for a in agvs if a.station and not a.plan and a.task is None)
    return View(
        float(step),
        step,
        1.0,
        tuple(agvs),
        MappingProxyType({t.id: t for t in transports}),
        LAYOUT,
        DIST,
        frozenset(),
        ready,
    )
