"""Charge stations in the field method (issue 15; the report's chapter 7 names it as future
work: "reload stations emit attractive fields ... influence determined by the amount of
energy the AGV has left").

Our formula, in the report's terms (lower is better, 4.4). A charge station is an agent
like a transport: while no AGV stands on it, it broadcasts its field over the whole
layout each step (``charger-field``); an occupied one is silent, so its entry ages out of
the AGVs' caches (the freshness rule of transports, 4.3.1). Below the *good* level an AGV
counts the charge stations in its cache (the free ones), and a charging AGV its own:

* between *critical* and *good*, together with its transports: the charge stations pull
  harder as the battery empties (the weight below), so AGVs charge before they must while
  chargers are free (opportunity charging);
* below *critical*, alone: it counts no transports (openTCS's critical level: no work,
  charge). It heads for a free charge station, and with none free it waits idle (the
  fleet parks it) until one is heard again.

Each counted charge station ``c`` adds a partial field: step 1 as for a transport (the
route distance from the station decided for to ``c`` by direction ``j``, hold-position 1
on ``c`` itself), times a weight in place of step 2's priority and freshness factor:

    w(soc) = paramCharge * (1 + paramChargeSpan * (soc - critical) / (good - critical))
                                           between critical and good
    w(soc) = paramCharge * soc / critical  below critical (at least 1e-3)

A transport's field is its distance times ``1 + paramPrior / priority + (1 - fresh) *
paramFresh`` (step 2), 1.5 to 6 for fresh entries at the defaults. With the defaults (1 and
20) a charge station near *good* weighs 21 times its distance, so it beats only transports
several times farther away; at *critical* it weighs its distance alone and beats a
transport as near.

Why these rules (the study of issue 15: the warehouse, 14 AGVs, 5 chargers, half charged,
4 h, 5 seeds, docs/results.md): counting charge stations only when an AGV knew no
transport left them idle at the default and heavy loads until every AGV fell below
critical at once; queueing in the aisle before an occupied charger, or following
transports it could not afford, then drove AGVs round the loop until they ran flat (19
stranded). With these rules none is stranded at any load.

The repulsion of step 2 extra applies as to transports: an AGV heading for a charge
station, or charging on it, announces it as its most important target in its AGV field
(distance 0 while charging), so AGVs farther from it are pushed to another one. Steps 3
and 4 apply unchanged. An AGV that began to charge below *critical* decides again only
from *good* up (it may then leave for a transport); one that began above it decides each
step and leaves when a transport's field beats its charger's. The fleet ends a charge at
*full*.

Two rules keep charging AGVs and queues out of the way (docs/batteries.md): an AGV whose
plan ends at the charge station it heads for stops at its next station when another AGV
takes that station first; and one whose buffer ends at a charge station another AGV
charges on, not heading for it, decides past it at once (the fleet then has the charging
AGV make way). Charging by choice (above *critical*), an AGV leaves a charge station to a
nearer AGV whose AGV field names it.

An AGV picks up only a transport whose trip it can afford (:mod:`.charging`'s test: it
learns the drop location at the pick location); one it cannot afford is forgotten.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from agvsumo.comms import Channel
from agvsumo.controllers.charging import ChargeRules
from agvsumo.controllers.field_steps import HOLD
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.world.battery import BatterySettings
from agvsumo.world.view import View

PREFIX = "charge:"  # the id of a charge station's field: PREFIX + station
MIN_WEIGHT = 1e-3


def is_charger(source: str | None) -> bool:
    return source is not None and source.startswith(PREFIX)


def charger_weight(soc: float, battery: BatterySettings, param: float, span: float) -> float:
    """``w(soc)`` of the module doc (``param``: paramCharge, ``span``: paramChargeSpan).

    >>> b = BatterySettings(critical_pct=15, good_pct=60)
    >>> [charger_weight(s, b, 1.0, 20.0) for s in (60, 37.5, 15, 7.5, 0)]
    [21.0, 11.0, 1.0, 0.5, 0.001]
    """
    critical = battery.critical_pct
    if soc >= critical:
        return param * (1.0 + span * (soc - critical) / max(battery.good_pct - critical, 1e-9))
    return max(MIN_WEIGHT, param * soc / max(critical, 1e-9))


def charger_fields(target: str, directions: Sequence[str], chargers: Sequence[str],
                   weight: float, distances: Distances) -> dict[str, dict]:  # fmt: skip
    """Step 1 and the weight for each charge station (module doc): ``{PREFIX + c: {j:
    value}}``, hold-position on ``c`` itself."""
    out: dict[str, dict] = {}
    length = distances.length
    for c in chargers:
        if c == target:
            out[PREFIX + c] = {HOLD: weight}
            continue
        to_c = distances.to(c)
        index = distances.index
        out[PREFIX + c] = {j: (length[target, j] + float(to_c[index[j]])) * weight
                           for j in directions}  # fmt: skip
    return out


class ChargerAgents:
    """The charge stations as agents (the module doc), and which of them an AGV counts."""

    def __init__(self, layout: Layout, distances: Distances, channel: Channel,
                 lifetime: float, max_range: float):  # fmt: skip
        self.rules = ChargeRules(layout, distances)
        self.layout, self.distances, self.channel = layout, distances, channel
        self.lifetime, self.max_range = lifetime, max_range
        self.free: frozenset[str] = frozenset()  # charge stations no AGV keeps others off
        self.taken: frozenset[str] = frozenset()  # the others (none without batteries)

    def broadcast(self, view: View) -> None:
        """Each free charge station broadcasts its field over the layout."""
        there = {a.station for a in view.agvs if a.station is not None}
        free = self.rules.free(there)
        self.free = frozenset(free)
        self.taken = self.rules.charger_set - self.free
        stations = self.layout.stations
        self.channel.broadcast_each("charger-field", [PREFIX + c for c in free], free, "agv",
                                    [stations[c].x for c in free], [stations[c].y for c in free],
                                    self.max_range)  # fmt: skip

    def counted(self, view: View, agv, agent) -> list[str]:
        """The charge stations whose fields the AGV (``agent`` its field agent) counts:
        below the good level, those it heard of recently (the free ones; a charging AGV its
        own), in name order; charging by choice, not one a nearer AGV heads for."""
        if not agent.chargers or not self.rules.on(view) or agv.soc >= view.battery.good_pct:
            return []
        oldest = view.time - self.lifetime
        heard = sorted(c for c, (t,) in agent.chargers.items() if t >= oldest)
        if agv.soc < view.battery.critical_pct or not heard:
            return heard
        claims: dict[str, float] = {}  # from the AGV fields heard: charger -> distance
        for (mit, d), t in agent.agvs.values():
            if t >= oldest and is_charger(mit):
                claims[mit] = min(d, claims.get(mit, math.inf))
        if not claims:
            return heard
        here = agv.committed_distance
        return [c for c in heard if claims.get(PREFIX + c, math.inf) >= here +
                self.distances(agv.committed, c)]  # fmt: skip

    def bound_for_taken(self, agv, agent) -> bool:
        """Its plan ends at the charge station it heads for, and another AGV now keeps it
        off: it would queue in the aisle for hours (a field AGV keeps its plan)."""
        mit = agent.mit
        return is_charger(mit) and agv.plan[-1] == mit[len(PREFIX):] and \
            agv.plan[-1] not in self.free  # fmt: skip
