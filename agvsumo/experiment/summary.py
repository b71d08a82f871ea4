"""Summaries of batch results: mean and 95% interval per configuration, and differences
against a baseline (the form of the report's figures 6.3, 6.11, 6.13-6.17).

A configuration is every column of a results row that is neither the seed, a measure nor
bookkeeping: scenario, controller, duration, fleet size and each parameter.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy import stats

from agvsumo.errors import AgvsumoError
from agvsumo.experiment.results import DETAIL_COLUMNS, ID_COLUMNS, MEASURE_COLUMNS, TAIL_COLUMNS

#: The measures of a summary unless told otherwise (the report's figure 6.3, each message
#: count under its own name: the report's 1,036 per 100 steps are receptions, 4.3.1)
DEFAULT_MEASURES = [
    "wait_s", "wait_all_s", "waiting", "distance_ratio", "considered", "idle_pct",
    "distance_per_transport_m", "throughput_per_hour", "transmissions_per_100_steps",
    "receptions_per_100_steps",
]  # fmt: skip


def config_columns(frame: pd.DataFrame) -> list[str]:
    skip = {"key", "seed", *MEASURE_COLUMNS, *TAIL_COLUMNS, *DETAIL_COLUMNS}
    order = [c for c in ID_COLUMNS if c in frame] + [c for c in frame if c not in ID_COLUMNS]
    return [c for c in order if c not in skip and c in frame]


def ci95(values: pd.Series) -> float:
    """Half-width of the 95% confidence interval of the mean (Student t)."""
    v = values.dropna().to_numpy(dtype=float)
    if len(v) < 2:
        return math.nan
    return float(stats.t.ppf(0.975, len(v) - 1) * v.std(ddof=1) / np.sqrt(len(v)))


def summarize(frame: pd.DataFrame, measures: list[str] | None = None) -> pd.DataFrame:
    """One row per configuration: ``runs``, ``failed``, ``deadlocked``, ``livelocked`` and
    per measure ``M`` and ``M_ci95``, over the runs that ended cleanly."""
    measures = measures or [m for m in DEFAULT_MEASURES if m in frame]
    missing = [m for m in measures if m not in frame]
    if missing:
        raise AgvsumoError(f"no measure {missing[0]!r} in the results")
    keys = [c for c in config_columns(frame) if c not in measures]  # a derived one is asked
    ok = frame[frame.status == "ok"]  # a run cut short by a deadlock is counted, not averaged
    rows = []
    for config, group in frame.groupby(keys, dropna=False, sort=True):
        config = config if isinstance(config, tuple) else (config,)
        good = ok.loc[ok.index.intersection(group.index)]
        row = dict(zip(keys, config, strict=True))
        row["runs"] = len(group)
        row["failed"] = int((group.status == "failed").sum())
        row["deadlocked"] = int((group.status == "deadlock").sum())
        row["livelocked"] = int((group.status == "livelock").sum())
        for m in measures:
            row[m] = float(good[m].mean()) if len(good) else math.nan
            row[f"{m}_ci95"] = ci95(good[m])
        rows.append(row)
    return pd.DataFrame(rows)


def against_baseline(summary: pd.DataFrame, baseline: dict[str, str],
                     measures: list[str]) -> pd.DataFrame:  # fmt: skip
    """Add ``M_vs_base_pct``: each configuration's mean against the baseline configuration
    that matches it in every other column (e.g. ``controller=cnet``, or ``paramPrior=5``)."""
    counts = ("runs", "failed", "deadlocked", "livelocked")
    keys = [c for c in config_columns(summary) if c not in counts
            and not any(c.startswith(m) for m in measures)]  # fmt: skip
    for name in baseline:
        if name not in keys:
            raise AgvsumoError(f"baseline column {name!r} is not a configuration column "
                               f"(columns: {', '.join(keys)})")  # fmt: skip
    is_base = np.ones(len(summary), dtype=bool)
    for name, value in baseline.items():
        is_base &= summary[name].astype(str).to_numpy() == str(value)
    if not is_base.any():
        raise AgvsumoError(f"no configuration matches the baseline {baseline}")
    others = [k for k in keys if k not in baseline]
    bases = summary[is_base]
    out = summary.copy()
    refs = [_match(row, bases, others) for _, row in summary.iterrows()]
    for m in measures:
        ref = np.array([math.nan if r is None else float(r[m]) for r in refs])
        with np.errstate(divide="ignore", invalid="ignore"):  # (a baseline of 0: inf, NaN)
            out[f"{m}_vs_base_pct"] = 100.0 * (out[m].to_numpy(dtype=float) - ref) / ref
    return out


def _same(a, b) -> bool:
    return (pd.isna(a) and pd.isna(b)) or a == b


def _match(row: pd.Series, bases: pd.DataFrame, columns: list[str]):
    """The one baseline row equal to ``row`` in ``columns``; a column the baseline lacks
    (empty there, e.g. a field parameter against CNET) does not count."""
    found = [b for _, b in bases.iterrows()
             if all(pd.isna(b[c]) or _same(row[c], b[c]) for c in columns)]  # fmt: skip
    return found[0] if len(found) == 1 else None


def paired_difference(frame: pd.DataFrame, a: str, b: str, measure: str,
                      column: str = "controller") -> tuple[float, float, float]:  # fmt: skip
    """Mean of ``measure`` for ``column`` = ``a`` minus that for ``b``, seed by seed over
    the seeds both ran cleanly (a paired comparison: the same seed, the same replayed
    demand), and the ends of its 95% interval (NaN with fewer than two pairs)."""
    ok = frame[frame.status == "ok"]
    pa = ok[ok[column] == a].set_index("seed")[measure]
    pb = ok[ok[column] == b].set_index("seed")[measure]
    d = (pa - pb).dropna()
    if len(d) < 2:
        return float(d.mean()) if len(d) else math.nan, math.nan, math.nan
    half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    return float(d.mean()), float(d.mean() - half), float(d.mean() + half)
