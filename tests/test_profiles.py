"""Profiles: the names, and the documented table against what the code sets."""

import re
from pathlib import Path

import pytest

from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError
from agvsumo.profiles import PROFILES, profile_settings
from agvsumo.settings import RUN_PARAMS

ROOT = Path(__file__).resolve().parent.parent


def test_unknown_profile_names_itself_and_the_known_ones():
    assert profile_settings("default") == []
    with pytest.raises(
        AgvsumoError, match=r"^unknown profile 'Report' \(known: default, report\)$"
    ):
        profile_settings("Report")


def test_every_profile_setting_exists_and_parses():
    known = {**RUN_PARAMS, **{k: p for c in registry().values() for k, p in c.PARAMS.items()}}
    for name, settings in PROFILES.items():
        for key, value in settings.items():
            assert key in known, (name, key)
            known[key].parse(key, value)  # raises on a bad value


def test_the_documented_report_profile_is_the_one_in_the_code():
    """docs/running.md marks in bold what ``--profile report`` changes; nothing else may
    differ from the defaults, and nothing the code changes may be left out."""
    text = (ROOT / "docs" / "running.md").read_text()
    table = text[text.index("## Profiles") :].split("\n\n")[3]
    changed = {}
    for row in table.splitlines()[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        bold = re.match(r"\*\*(.+?)\*\*", cells[-1])
        if bold:
            (name,) = re.findall(r"`(\w+)`", cells[0])
            changed[name] = bold.group(1)
    assert changed == PROFILES["report"]
