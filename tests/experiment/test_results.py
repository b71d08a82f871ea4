"""The committed study results come from this code: re-running a row gives it bit for bit."""

from pathlib import Path

import pandas as pd
import pytest

from agvsumo.experiment.batch import one_run, read_spec
from agvsumo.experiment.reproduce import differences
from agvsumo.experiment.results import read_results

ROOT = Path(__file__).resolve().parents[2]


def reproduces(spec_name: str, pick) -> None:
    spec = read_spec(ROOT / "specs" / spec_name)
    (run,) = [r for r in spec.runs if pick(r)]
    committed = read_results(spec.results).set_index("key").loc[run.key]
    row = one_run(run)
    assert row["status"] == committed.status == "ok"
    assert row["profile"] == committed.profile == run.profile
    # the measures of issue 13 are in every committed file; a measure added later is
    # compared once the studies have been re-run with it
    assert {"wait_all_s", "transports_open_at_end", "receptions_per_100_steps"} <= set(
        committed.index
    )
    assert differences(row, committed) == []


@pytest.mark.parametrize(
    ("controller", "rate", "seed"),
    [("central", "0.0002", 0), ("dyncnet", "0.00035", 1), ("greedy", "0.0006", 2),
     ("taxi", "0.00035", 3)],
)  # fmt: skip
def test_a_committed_peer_row_reproduces(controller, rate, seed):
    reproduces("peers.toml", lambda r: r.controller == controller and r.seed == seed
               and dict(r.settings)["creation_rate"] == rate)  # fmt: skip


def test_a_committed_report_profile_row_reproduces():
    reproduces("report-6.2.3-report-profile.toml", lambda r: r.controller == "cnet" and r.seed == 2)


@pytest.mark.slow  # (28 s; CI's results check samples these rows too)
@pytest.mark.parametrize(("controller", "rate"), [("field", "0.0002"), ("central", "0.00035")])
def test_a_committed_battery_row_reproduces(controller, rate):
    reproduces("batteries.toml", lambda r: r.controller == controller and r.seed == 1
               and dict(r.settings)["creation_rate"] == rate
               and dict(r.settings)["battery"] == "True")  # fmt: skip


TUNING_ROWS = [
    ("tuning-field-fair.toml", "0.00035", 1002),
    ("tuning-field-online.toml", "0.0006", 1001),
    ("tuning-plant-field-fair.toml", "0.003", 1003),
    ("tuning-field-derived.toml", "0.0002", 1000),
]


@pytest.mark.parametrize(("spec", "rate", "seed"), TUNING_ROWS)
def test_a_committed_tuning_row_reproduces(spec, rate, seed):
    reproduces(spec, lambda r: r.seed == seed and dict(r.settings)["creation_rate"] == rate)


def test_a_committed_linear_priority_row_reproduces():
    reproduces("priority-linear.toml", lambda r: r.seed == 1
               and dict(r.settings)["paramPrior"] == "3.0")  # fmt: skip


def test_the_run_command_gives_a_committed_row(tmp_path):
    """What a user types (`run ... --out`) gives the committed study row, not only the batch
    engine: the field method's seed 3 of report 6.2.3 with our defaults (issue 30 found its
    wait 0.3 s off the row and the tables quoting it)."""
    from agvsumo.cli.main import main

    spec = read_spec(ROOT / "specs" / "report-6.2.3.toml")
    (run,) = [r for r in spec.runs if r.controller == "field" and r.seed == 3]
    committed = read_results(spec.results).set_index("key").loc[run.key]
    args = [
        "run",
        str(ROOT / "scenarios" / "warehouse.sumocfg"),
        "--controller",
        "field",
        "--seed",
        "3",
        "--duration",
        str(int(run.duration)),
        "--out",
        str(tmp_path / "o"),
    ]
    assert main(args) == 0
    got = pd.read_csv(tmp_path / "o" / "measures.csv").iloc[0]
    for m in ("wait_s", "wait_all_s", "distance_ratio", "transports_done", "distance_m"):
        assert got[m] == committed[m], m


def test_a_changed_row_is_told_by_what_differs():
    """The comparison the row checker uses (tools/studies/check_results.py) names each difference:
    one committed row, edited, against its own unedited values."""
    spec = read_spec(ROOT / "specs" / "report-6.2.3.toml")
    committed = read_results(spec.results).set_index("key").iloc[0]
    same = committed.to_dict()
    assert differences(same, committed) == []
    changed = {**same, "wait_s": same["wait_s"] + 1e-9, "status": "deadlock"}
    diff = differences(changed, committed)
    assert len(diff) == 2 and diff[0].startswith("status:") and diff[1].startswith("wait_s:")
