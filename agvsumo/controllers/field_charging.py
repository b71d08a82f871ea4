"""Charge stations in the field method (issue 15; the report's chapter 7 names it as future
work: "reload stations emit attractive fields ... influence determined by the amount of
energy the AGV has left").

Our formula, in the report's terms (lower is better, 4.4). A charge station is an agent
like a transport: while no AGV stands on it, it broadcasts its field over the whole
layout each step (``charger-field``); an occupied one is silent, so its entry ages out of
the AGVs' caches (the freshness rule of transports, 4.3.1). An AGV counts the charge
stations in its cache

* below the *critical* level, all of them, heard or not (it knows where they are and
  queues at an occupied one rather than run flat): they then outweigh every transport;
* between *critical* and *good*, only while it knows no transport (it charges when idle,
  as openTCS recharges idle vehicles);
* from *good* up, never.

Each counted charge station ``c`` adds a partial field: step 1 as for a transport (the
route distance from the station decided for to ``c`` by direction ``j``, hold-position 1
on ``c`` itself), times a weight in place of step 2's priority and freshness factor:

    w(soc) = paramCharge * soc / critical   below critical (at least 1e-3), else paramCharge

With the default ``paramCharge`` 1 a charge station at the critical level is as attractive
as a transport of the highest priority with no priority factor at all, so it wins; lower,
it wins by more. The repulsion of step 2 extra applies as to transports: an AGV heading
for a charge station, or charging on it, announces it as its most important target in its
AGV field (distance 0 while charging), so AGVs farther from it are pushed to another one.
Steps 3 and 4 apply unchanged. A charging AGV decides again only from *good* up (it may
leave for a transport); the fleet ends a charge at *full*.

An AGV picks up only a transport whose trip it can afford (:mod:`.charging`'s test: it
learns the drop location at the pick location); one it cannot afford is forgotten.
"""

from __future__ import annotations

from collections.abc import Sequence

from agvsumo.battery import BatterySettings
from agvsumo.controllers.field_steps import HOLD
from agvsumo.distances import Distances

PREFIX = "charge:"  # the id of a charge station's field: PREFIX + station
MIN_WEIGHT = 1e-3


def is_charger(source: str | None) -> bool:
    return source is not None and source.startswith(PREFIX)


def charger_weight(soc: float, battery: BatterySettings, param: float) -> float:
    """``w(soc)`` of the module doc.

    >>> b = BatterySettings(critical_pct=15, good_pct=60)
    >>> charger_weight(40, b, 1.0), charger_weight(7.5, b, 1.0), charger_weight(0, b, 1.0)
    (1.0, 0.5, 0.001)
    """
    if soc >= battery.critical_pct:
        return param
    return max(MIN_WEIGHT, param * soc / max(battery.critical_pct, 1e-9))


def counted(soc: float, battery: BatterySettings, knows_transports: bool) -> bool:
    """Whether an AGV counts the charge stations it knows of (module doc)."""
    if soc < battery.critical_pct:
        return True
    return soc < battery.good_pct and not knows_transports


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
