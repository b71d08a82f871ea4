import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# the tools some tests check: tools/examples (plant_model, opentcs/) and the stand-in MQTT
# broker of tools/benchmarks (local_broker, which the VDA 5050 tests start too)
sys.path[:0] = [str(ROOT / "tools" / "examples"), str(ROOT / "tools" / "benchmarks")]


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config):
    """The tests spread over every core (xdist's ``-n auto``) unless ``-n`` is given, or
    xdist is off (``-p no:xdist``, which ``-n`` in pyproject's addopts would make an error)."""
    if (config.pluginmanager.hasplugin("xdist") and not hasattr(config, "workerinput")
            and getattr(config.option, "numprocesses", 0) is None):  # fmt: skip
        config.option.numprocesses = "auto"
