"""Figure 6.10 for both priority terms: the report's ``paramPrior / p`` and the linear one.

    python tools/studies/priority_study.py [--workers N]

Runs ``specs/priority-linear.toml`` (the report's form is ``specs/report-6.3-paramPrior.toml``,
the same seeds, load and duration; finished runs in ``results/`` are reused), draws
``docs/results/priority-linear.png`` (normalised wait by initial priority, one panel per
form) and prints per form and paramPrior: the mean wait, the wait of priority 10 over that
of priority 1, and how straight the curve is (R² of a straight line through it).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.viz.plots import json_table

ROOT = Path(__file__).resolve().parents[2]
FORMS = {"report-6.3-paramPrior": "paramPrior / p (the report's)",
         "priority-linear": "paramPrior (11 - p) / 10 (linear)"}  # fmt: skip


def curves(frame: pd.DataFrame) -> dict[float, pd.Series]:
    """Per paramPrior: the mean wait by initial priority, normalised by its largest."""
    out = {}
    for value, group in frame[frame.status == "ok"].groupby("paramPrior"):
        table = json_table(group, "wait_by_priority")
        means = table.assign(p=table.x.astype(int)).groupby("p").y.mean()
        out[float(value)] = means / means.max()
    return out


def straightness(curve: pd.Series) -> float:
    """R² of the least-squares line through the curve."""
    x, y = curve.index.to_numpy(float), curve.to_numpy(float)
    fit = np.polyval(np.polyfit(x, y, 1), x)
    return float(1 - ((y - fit) ** 2).sum() / ((y - y.mean()) ** 2).sum())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=None)
    workers = ap.parse_args().workers
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    print("| priority term | paramPrior | mean wait, picked (s) | wait p10 / p1 | R² of a line |")
    print("|---|---|---|---|---|")
    for ax, (stem, label) in zip(axes, FORMS.items(), strict=True):
        frame = read_results(run_batch(read_spec(ROOT / "specs" / f"{stem}.toml"),
                                       workers=workers))  # fmt: skip
        for value, curve in curves(frame).items():
            ax.plot(curve.index, curve.to_numpy(), marker="o", label=f"paramPrior = {value:g}")
            wait = frame[(frame.status == "ok") & (frame.paramPrior == value)].wait_s.mean()
            print(f"| {label} | {value:g} | {wait:.0f} | {curve[10] / curve[1]:.2f} | "
                  f"{straightness(curve):.2f} |")  # fmt: skip
        ax.set(title=label, xlabel="initial priority")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("normalised average wait")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    out = ROOT / "docs" / "results" / "priority-linear.png"
    fig.savefig(out, dpi=110)
    print(f"\nwrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
