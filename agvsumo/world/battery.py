"""Battery settings: what an AGV's pack holds, draws and takes, and the energy levels the
controllers act on (issue 15). The fleet keeps the accounts (:mod:`agvsumo.fleet.energy`);
controllers read an AGV's state of charge from its view and these settings from the
:class:`~agvsumo.world.view.View`.

Defaults describe a small warehouse AGV or AMR (about 100 kg payload, a 24 V lithium pack
of about 40 Ah): 1 kWh; 50 W base load; 0.02 Wh/m empty and 0.03 Wh/m loaded, so that one
driving all the time at 1 m/s runs about 8 h on a charge; a 0.4 kW charger, 2.9 h from
empty to full with the base load drawn meanwhile. Those are near the averages reported for
commercial AMRs (about 8.4 h of operation and 2.7 h of charging: esdtronix.com,
"Autonomous mobile robots (AMRs) and power source"). The thresholds are openTCS's energy
levels (critical 15%, good 60%, fully recharged 95%), as in its sample plant model. The
hold level (25%) is ours: below it a charging AGV makes way for nobody
(:mod:`agvsumo.fleet.traffic`, rule 2), so that every charge gets at least that far.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import networkx as nx

from agvsumo.errors import AgvsumoError
from agvsumo.param import Param


@dataclass(frozen=True)
class BatterySettings:
    capacity_kwh: float = 1.0
    base_w: float = 50.0  # always drawn
    dwell_w: float = 150.0  # on top, while picking up or dropping
    empty_wh_per_m: float = 0.02
    loaded_wh_per_m: float = 0.03
    charge_kw: float = 0.4
    start_pct: float = 100.0  # state of charge at the start
    critical_pct: float = 15.0  # below: go and charge (openTCS: critical)
    good_pct: float = 60.0  # above: may leave the charger for work (openTCS: good)
    full_pct: float = 95.0  # charging ends (openTCS: fully recharged)
    hold_pct: float = 25.0  # below: a charging AGV makes way for no AGV driving through
    chargers: int = 0  # charge stations in use: the layout's first N, in file order; 0: all


#: each setting's name (``battery_`` + the field's name) and what it means
_HELP = {
    "capacity_kwh": "battery capacity, kWh",
    "base_w": "power drawn all the time (controls, sensors, radio), W",
    "dwell_w": "power drawn on top while picking up or dropping, W",
    "empty_wh_per_m": "traction energy per metre driven empty, Wh",
    "loaded_wh_per_m": "traction energy per metre driven loaded, Wh",
    "charge_kw": "charger power, kW",
    "start_pct": "state of charge at the start, percent",
    "critical_pct": "below this state of charge an AGV goes and charges, percent",
    "good_pct": "above this a charging AGV may leave for work, percent",
    "full_pct": "charging ends at this state of charge, percent",
    "hold_pct": "below this a charging AGV keeps its charger from AGVs driving through "
    "(0: it always makes way), percent",
    "chargers": "charge stations in use: the layout's first N in file order (0: all)",
}


def battery_params() -> dict:
    """The run settings of the batteries (:data:`agvsumo.settings.RUN_PARAMS`): ``battery``
    (off by default: the report's runs have no energy model) and one ``battery_`` setting
    per :class:`BatterySettings` field, defaulting to it."""
    default = BatterySettings()
    out = {"battery": Param(False, "give the AGVs batteries: energy accounts and charging")}
    for f in fields(BatterySettings):
        out[f"battery_{f.name}"] = Param(getattr(default, f.name), _HELP[f.name], 0.0)
    return out


def battery_settings(run: dict) -> BatterySettings | None:
    """The batteries a run's settings ask for, or None; a level out of 0-100 or out of
    order is a one-line error."""
    if not run["battery"]:
        return None
    s = BatterySettings(**{f.name: run[f"battery_{f.name}"] for f in fields(BatterySettings)})
    levels = (s.critical_pct, s.good_pct, s.full_pct)
    if not 0 <= s.critical_pct <= s.good_pct <= s.full_pct <= 100 or s.start_pct > 100:
        raise AgvsumoError(
            f"battery levels must satisfy 0 <= critical <= good <= full <= 100 and start <= "
            f"100 (got {', '.join(f'{v:g}' for v in levels)}, start {s.start_pct:g})"
        )
    if not 0 <= s.hold_pct <= 100:
        raise AgvsumoError(f"battery_hold_pct = {s.hold_pct:g}: expected 0 to 100")
    if s.capacity_kwh <= 0:
        raise AgvsumoError("battery_capacity_kwh must be above 0")
    return s


def chargers_in_use(charges: list[str], battery: BatterySettings | None) -> list[str]:
    """The charge stations in use: all of ``charges`` (the layout's, in file order), or its
    first ``battery.chargers``; more than the layout has is a one-line error."""
    n = 0 if battery is None else battery.chargers
    if n != int(n) or n > len(charges):
        raise AgvsumoError(f"battery_chargers = {n:g}: expected a whole number up to the "
                           f"layout's {len(charges)} charge stations")  # fmt: skip
    return list(charges[: int(n)] if n else charges)


def supply_warning(n_agvs: int, n_chargers: int, s: BatterySettings) -> str | None:
    """A warning when the fleet's standing draw alone is at least what its chargers give:
    its energy then falls whatever the controller does, and AGVs run flat in the end."""
    draw, supply = n_agvs * s.base_w, n_chargers * s.charge_kw * 1000.0
    if draw < supply:
        return None
    return (
        f"{n_agvs} AGVs draw {draw:g} W standing, at least the {supply:g} W of "
        f"{n_chargers} charge station(s): the fleet's energy falls however it is run, "
        "and AGVs run flat in the end (docs/batteries.md)"
    )


def through_chargers(layout, chargers: list[str]) -> list[str]:
    """The charge stations on a through track: for some station before one and some after
    it, no other way between them is as short. An AGV that passes there ends the charge of
    the AGV on it (the fleet makes a charging AGV make way), so charges there are cut short
    whenever traffic goes by; a charger on a siding or a spur is passed by none."""
    graph = layout.graph
    return [c for c in chargers
            if any(_passed_from(graph, nx.restricted_view(graph, [c], []), p, c)
                   for p in graph.predecessors(c))]  # fmt: skip


def _passed_from(graph, without, p: str, c: str) -> bool:
    """Whether, from ``p``, some successor of ``c`` but ``p`` is farther without ``c``."""
    via = {s: graph[p][c]["length"] + graph[c][s]["length"]
           for s in graph.successors(c) if s != p}  # fmt: skip
    if not via:
        return False
    other = nx.single_source_dijkstra_path_length(without, p, cutoff=max(via.values()),
                                                  weight="length")  # fmt: skip
    return any(other.get(s, math.inf) > d + 1e-9 for s, d in via.items())


def through_warning(layout, chargers: list[str]) -> str | None:
    through = through_chargers(layout, chargers)
    if not through:
        return None
    return (
        f"charge station(s) {' '.join(through)} on a through track: AGVs driving by queue "
        "behind a charge there up to battery_hold_pct and end it above (a charger on a "
        "siding or a spur is not passed; docs/batteries.md)"
    )
