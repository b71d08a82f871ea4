"""The tuned field methods against the default one and every peer (docs/tuning.md).

    python tools/studies/tuning_study.py [--layout warehouse|plant] [--workers N]

Runs ``specs/tuning-*.toml`` (``tuning-plant-*.toml`` for the plant; finished runs in
``results/`` are reused) on the tuning's held-back seeds and prints, per load, each
method's mean wait over all transports with its 95% interval, the worst pick location's
wait over the mean wait (starvation: the goal is at most 2), the transports done, and the
paired difference of each tuned field method against each peer (seed by seed, the same
replayed demand), with the verdict: lower than every peer, and not starving, or not.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.experiment.summary import ci95, paired_difference

ROOT = Path(__file__).resolve().parents[2]
STUDIES = {
    "warehouse": {"tuning-peers": None, "tuning-field-wait": "field, tuned for wait",
                  "tuning-field-fair": "field, tuned for wait+fairness",
                  "tuning-field-online": "field, paramPrior online",
                  "tuning-field-derived": "field, derived parameters"},
    "plant": {"tuning-plant-peers": None,
              "tuning-plant-field-fair": "field, tuned for wait+fairness",
              "tuning-plant-field-online": "field, paramPrior online",
              "tuning-plant-field-derived": "field, derived parameters"},
}  # fmt: skip
BOUND = 2.0


def load(specs: dict, workers: int | None) -> pd.DataFrame:
    frames = []
    for stem, label in specs.items():
        spec = read_spec(ROOT / "specs" / f"{stem}.toml")
        frame = read_results(run_batch(spec, workers=workers))
        frame["method"] = frame.controller if label is None else label
        frames.append(frame[frame.status == "ok"])
    return pd.concat(frames, ignore_index=True)


def worst_ratio(group: pd.DataFrame) -> float:
    """The worst pick location's wait (its mean over the seeds) over the mean wait."""
    by_pick: dict[str, list[float]] = {}
    for text in group.wait_by_pick:
        for pick, wait in json.loads(text).items():
            by_pick.setdefault(pick, []).append(wait)
    worst = max(np.mean(w) for w in by_pick.values())
    return float(worst / group.wait_all_s.mean())


def table(frame: pd.DataFrame) -> str:
    lines = ["| load (per s per pick) | method | mean wait (s) | worst pick / mean | "
             "transports done |", "|---|---|---|---|---|"]  # fmt: skip
    for rate, at in frame.groupby("creation_rate"):
        ranked = at.groupby("method").wait_all_s.mean().sort_values()
        for method in ranked.index:
            g = at[at.method == method]
            lines.append(f"| {rate:g} | {method} | {g.wait_all_s.mean():.0f} ± "
                         f"{ci95(g.wait_all_s):.0f} | {worst_ratio(g):.1f} | "
                         f"{g.transports_done.mean():.1f} |")  # fmt: skip
    return "\n".join(lines)


def verdicts(frame: pd.DataFrame, specs: dict) -> str:
    """Per load and variant: lower than every peer at 95%, and not starving? The default
    field method is set apart: it is what the variant improves on, not a peer."""
    out = []
    variants = [label for label in specs.values() if label]
    for rate, at in frame.groupby("creation_rate"):
        peers = [m for m in at.method.unique() if m not in variants and m != "field"]
        for method in variants:
            diffs = {p: paired_difference(at, method, p, "wait_all_s", column="method")
                     for p in ["field", *peers]}  # fmt: skip
            beaten = [p for p in peers if diffs[p][2] < 0]
            fair = worst_ratio(at[at.method == method]) <= BOUND
            name = {"field": "default field"}
            said = ", ".join(f"{name.get(p, p)} {d:+.0f} s [{lo:+.0f}, {hi:+.0f}]"
                             for p, (d, lo, hi) in diffs.items())  # fmt: skip
            met = len(beaten) == len(peers) and fair
            out.append(f"* load {rate:g}, {method}: {'**met**' if met else '**not met**'} "
                       f"(lower than {len(beaten)} of the {len(peers)} peers at 95%; worst "
                       f"pick {'within' if fair else 'over'} {BOUND:g}x the mean). Paired "
                       f"differences: {said}.")  # fmt: skip
    return "\n".join(out)


def section(workers: int | None = None) -> str:
    """docs/results.md's part: both layouts' tables and verdicts (the rest: docs/tuning.md)."""
    parts = ["## Tuning the field method (issue 17)\n\n"
             "The field method tuned with `tune` (for the mean wait, and for the mean wait and "
             "the worst pick location's wait), with derived parameters and with paramPrior "
             "adjusted online, against its defaults and every peer, on held-back seeds "
             "1000-1004 at three loads; the goal is a lower mean wait than every peer with the "
             "worst pick location within 2x the mean. How the tunings were made, the Pareto "
             "fronts and what the numbers say: [tuning.md](tuning.md)."]  # fmt: skip
    for layout, specs in STUDIES.items():
        frame = load(specs, workers)
        parts.append(f"### {layout}\n\n{table(frame)}\n\n{verdicts(frame, specs)}")
    return "\n\n".join(parts)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--layout", choices=list(STUDIES), default="warehouse")
    args = ap.parse_args()
    specs = STUDIES[args.layout]
    frame = load(specs, args.workers)
    print(table(frame))
    print()
    print(verdicts(frame, specs))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
