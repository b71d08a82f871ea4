"""The committed study results come from this code: re-running a row gives it bit for bit."""

from pathlib import Path

import pandas as pd
import pytest

from agvsumo.batch import one_run, read_spec
from agvsumo.results import MEASURE_COLUMNS, read_results

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(
    ("controller", "rate", "seed"),
    [("central", "0.0002", 0), ("dyncnet", "0.00035", 1), ("greedy", "0.0006", 2),
     ("taxi", "0.00035", 3)],
)  # fmt: skip
def test_a_committed_peer_row_reproduces(controller, rate, seed):
    spec = read_spec(ROOT / "specs" / "peers.toml")
    (run,) = [r for r in spec.runs if r.controller == controller and r.seed == seed
              and dict(r.settings)["creation_rate"] == rate]  # fmt: skip
    committed = read_results(spec.results).set_index("key").loc[run.key]
    row = one_run(run)
    assert row["status"] == committed.status == "ok"
    for m in MEASURE_COLUMNS:
        if m in row and m in committed and not pd.isna(committed[m]):
            assert row[m] == pytest.approx(committed[m], rel=1e-12, abs=1e-9), m
