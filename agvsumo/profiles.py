"""Profiles: a named set of settings, to run under someone's conditions in one word.

A run's settings resolve in this order, later ones winning: the defaults
(:data:`agvsumo.settings.RUN_PARAMS` and the controller's ``PARAMS``), the profile, the
``[settings]`` of the scenario's ``.agvsumo.toml``, then ``--set`` (a batch spec's
``[grid]`` and ``[set]``). ``default`` changes nothing.

``report`` holds the conditions of the report (Schols, CW 425, 2005) wherever they differ
from our defaults; docs/running.md ("Profiles") sets every setting's default beside the
report's value and section, including those that already agree and the one we keep apart
on purpose (``reserve_ahead``).
"""

from __future__ import annotations

from agvsumo.errors import AgvsumoError

#: profile -> {setting: value, as ``--set`` would give it}
PROFILES: dict[str, dict[str, str]] = {
    "default": {},
    "report": {
        # The report's AGVs stay where they finished: an AGV with no transport field "will
        # be idle (not moving)" (4.3.3) and one with no packet to pick "simply remains
        # positioned on the station" (4.3.4); the reference algorithm has no parking
        # either (6.2.1). 1e9 s is longer than any run (a setting must be finite). Idle
        # AGVs still make way for those waiting for them (the fleet's rules, not parking).
        "park_after": "1e9",
        # The report's AGV "locks the station it drives to" (2.2.2): one AGV per segment,
        # none queued behind another on it (our lanes, agvsumo/fleet/lanes.py).
        "lanes": "false",
    },
}
DEFAULT_PROFILE = "default"


def profile_settings(name: str) -> list[tuple[str, str]]:
    """The (setting, value) pairs of profile ``name``; an unknown name is a one-line error
    that lists the known ones."""
    if name not in PROFILES:
        raise AgvsumoError(f"unknown profile {name!r} (known: {', '.join(PROFILES)})")
    return list(PROFILES[name].items())
