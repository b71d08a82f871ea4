"""A live openTCS 7.5.0 kernel, with its own VDA 5050 driver, drives the bridge (issue 33):
tools/examples/opentcs_check.py builds it (openTCS's build.sh: $AGVSUMO_OPENTCS, else
../shared/opentcs;
cached in ~/.cache/agvsumo-opentcs), starts mosquitto, the bridge and the kernel, sends
transport orders through the web API, withdraws one at once while its vehicle drives (the
driver's cancelOrder, sent again with the same actionId), pauses a vehicle and unpauses it,
and checks how every order ends in openTCS and in the bridge's orders.csv.

Marked ``opentcs`` and ``slow``: the README's test command leaves it out, ``.ci/run`` runs
it with the soak tier (``python -m pytest -m slow``); alone: ``python -m pytest -m opentcs
-p no:xdist``. Skipped, saying why, where java, mvn or mosquitto is missing, there is no
openTCS folder, or the build fails for lack of network."""

import pytest
from opentcs import (
    Unavailable,  # tools/examples/opentcs/ (tests/conftest.py puts tools/ on the path)
)
from opentcs.build import build, prerequisites
from opentcs.check import Options, run_check

pytestmark = [pytest.mark.opentcs, pytest.mark.slow]


@pytest.fixture(scope="module")
def kernel():
    try:
        return build(prerequisites())
    except Unavailable as exc:
        pytest.skip(f"openTCS: {exc}")


def test_opentcs_withdraws_pauses_and_finishes_its_orders_on_the_bridge(kernel, tmp_path):
    result = run_check(Options(), tmp_path, kernel)
    assert result.ok, "\n".join(["failed:", *result.failures, "", "report:", result.text])
