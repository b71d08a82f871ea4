"""Do the committed study results still come from this code? A row re-run, compared.

A results row reproduces when re-running its configuration
(:func:`agvsumo.experiment.batch.one_run`) gives the same status and profile, every
measure the committed file has bit for bit (NaN matching NaN) and the same per-run
tables. A measure added after the file was written is not compared until the study is
re-run with it. ``tools/studies/check_results.py`` checks every row of every spec (or a sample
drawn anew), ``tests/experiment/test_results.py`` a dozen pinned ones.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from agvsumo.experiment.batch import Run, read_spec
from agvsumo.experiment.results import DETAIL_COLUMNS, MEASURE_COLUMNS, read_results


@dataclass(frozen=True)
class Committed:
    """One committed row and the run that should give it."""

    spec: Path
    run: Run
    row: pd.Series


def committed_rows(specs: list[Path]) -> list[Committed]:
    """Every run of ``specs`` that has a row in its spec's results file (its last row)."""
    out = []
    for path in specs:
        spec = read_spec(path)
        if not spec.results.exists():
            continue
        rows = read_results(spec.results).drop_duplicates("key", keep="last").set_index("key")
        out.extend(Committed(path, r, rows.loc[r.key]) for r in spec.runs if r.key in rows.index)
    return out


def differences(row: dict, committed: pd.Series) -> list[str]:
    """What of ``committed`` the re-run ``row`` does not give: ``name: committed -> now``."""
    out = [
        f"{c}: {committed[c]!r} -> {row.get(c)!r}"
        for c in ("status", "profile")
        if c in committed.index and row.get(c) != committed[c]
    ]
    for m in (m for m in MEASURE_COLUMNS if m in committed.index):
        a, b = row.get(m, math.nan), committed[m]
        if not (_nan(a) and _nan(b)) and a != b:
            out.append(f"{m}: {b!r} -> {a!r}")
    for c in (c for c in DETAIL_COLUMNS if c in row and c in committed.index):
        if row[c] != committed[c] and not (_nan(committed[c]) and not row[c]):
            out.append(f"{c} differs")
    return out


def _nan(v) -> bool:
    return isinstance(v, float) and math.isnan(v)
