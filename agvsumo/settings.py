"""The run's settings: their registry (:data:`RUN_PARAMS`) and how a run's are resolved.

Settings come, later ones winning, from the defaults below (:data:`RUN_PARAMS` and the
controller's ``PARAMS``), the profile (:mod:`agvsumo.profiles`, ``--profile``), the
``[settings]`` table of the scenario's ``.agvsumo.toml``, and ``--set name=value``; an
unknown name or a bad value is a one-line error naming where it was given.
"""

from __future__ import annotations

from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError
from agvsumo.param import Param
from agvsumo.profiles import DEFAULT_PROFILE, profile_settings
from agvsumo.world.battery import battery_params

#: Creation rate per simulated second of one empty pick location; see docs/transports.md
#: for how it was chosen (CNET, 14 AGVs, warehouse: fleet busy 60-80% of the time) and how
#: it maps to the report's creationPercentage of 0.00007 per step.
DEFAULT_CREATION_RATE = 0.00035

RUN_PARAMS: dict[str, Param] = {
    "creation_rate": Param(
        DEFAULT_CREATION_RATE, "new transports per simulated second per empty pick location", 0.0
    ),
    "deletion": Param(
        0.9, "probability per step that a dropped packet is removed", 0.0, maximum=1.0
    ),
    "dwell": Param(10.0, "seconds to pick up or drop a packet", 0.0),
    "reserve_ahead": Param(2, "stations the fleet authorises ahead of a moving AGV", 1),
    "park_after": Param(10.0, "idle seconds before an AGV drives to a park station", 0.0),
    "stall_timeout": Param(
        300.0, "seconds with AGVs wanting to move and none moving: a deadlock", 1.0
    ),
    "lanes": Param(
        True,
        "AGVs may queue one behind the other on one-way segments (false: one AGV per "
        "segment, the station it drives to locked)",
    ),
    "stacks": Param(
        True,
        "dead-end regions of more than one station hold several AGVs, last in first out "
        "(false: one AGV at a time in each)",
    ),
    "reroute_after": Param(
        0.0,
        "seconds an AGV waits in a jam (for AGVs that wait too) before it takes another "
        "way to where it goes (0: never)",
        0.0,
    ),
    "route_wait_m": Param(
        0.0,
        "metres a route's cost grows by for each AGV waiting on its stations and "
        "segments, when controllers plan it (0: static shortest routes)",
        0.0,
    ),
    "progress_timeout": Param(
        0.0,
        "seconds with work waiting and no pick-up or drop: a live-lock (0: twice the time "
        "to drive the layout's diameter and dwell, at least stall_timeout)",
        0.0,
    ),
    "warmup": Param(
        0.0, "seconds at the start of a run left out of the measures (agvsumo.sim.warmup)", 0.0
    ),
    "msg_loss": Param(0.0, "probability that a message is lost", 0.0, maximum=1.0),
    "msg_delay": Param(0, "steps by which every message is delayed", 0),
    "msg_bandwidth": Param(
        0.0, "channel capacity in bytes per second, per radio cell (0: unlimited)", 0.0
    ),
    "msg_cell": Param(
        0.0, "side in m of the square radio cells (0: one medium for the whole floor)", 0.0
    ),
    "msg_queue": Param(2.0, "seconds a message may wait for airtime before it is dropped", 0.0),
    **battery_params(),
}


def resolve_params(
    controller: str,
    scenario_settings: dict,
    overrides: tuple[tuple[str, str], ...],
    profile: str = DEFAULT_PROFILE,
) -> tuple[dict, dict]:
    """Run and controller parameters after defaults, the profile, scenario settings and
    ``--set``."""
    classes = registry()
    if controller not in classes:
        taxi = "; the SUMO taxi peer runs with peer-taxi" if controller.startswith("taxi") else ""
        raise AgvsumoError(f"unknown controller {controller!r} (known: {', '.join(classes)})"
                           f"{taxi}")  # fmt: skip
    cparams = classes[controller].PARAMS
    known = {**RUN_PARAMS, **cparams}
    values = _parse_settings(known, _sources(profile, scenario_settings, overrides, known))
    run = {k: values[k] for k in RUN_PARAMS}
    return run, {k: values[k] for k in cparams}


def resolve_run_params(
    scenario_settings: dict,
    overrides: tuple[tuple[str, str], ...],
    profile: str = DEFAULT_PROFILE,
    strict: bool = False,
) -> dict:
    """The run parameters alone, for a run without one of our controllers (the taxi peer):
    the controllers' settings among them are left out, not refused; ``strict``: every
    setting must be a run parameter (a master control's run, which has no controller)."""
    sources = _sources(profile, scenario_settings, overrides, RUN_PARAMS)
    return _parse_settings(RUN_PARAMS, [s for s in sources if strict or s[0] in RUN_PARAMS])


def _sources(profile: str, scenario_settings: dict, overrides, known: dict) -> list:
    """The settings in the order they apply, each as (name, value, where it was given:
    the scenario's settings file, or "" for the profile and ``--set``). A profile may
    name settings of a controller other than this run's (they are skipped); the
    scenario's and ``--set`` are checked."""
    chosen = [(k, v, "") for k, v in profile_settings(profile) if k in known]
    where = getattr(scenario_settings, "source", "")
    return [*chosen, *((k, v, where) for k, v in scenario_settings.items()),
            *((k, v, "") for k, v in overrides)]  # fmt: skip


def _parse_settings(known: dict[str, Param], sources: list[tuple[str, object, str]]) -> dict:
    """Defaults of ``known``, then each (name, value, where) of ``sources`` in order."""
    values = {name: p.default for name, p in known.items()}
    for name, raw, where in sources:
        at = f"{where}: " if where else ""
        if name not in known:
            raise AgvsumoError(f"{at}unknown setting {name!r} (known: "
                               f"{', '.join(sorted(known))})")  # fmt: skip
        try:
            values[name] = known[name].parse(name, raw)
        except ValueError as exc:
            raise AgvsumoError(f"{at}bad setting {exc}") from None
    return values
