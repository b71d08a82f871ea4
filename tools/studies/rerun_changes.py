"""What re-running the shipped studies with new fleet rules changed, as a Markdown table.

``python tools/studies/rerun_changes.py OLD_DIR [--results results] [--out FILE] [--why TEXT]``:
for every results file in
``--results`` that has a namesake in ``OLD_DIR`` (the files as committed before the
re-run), the runs both have (by key) are set side by side: how many, how many ended ok
before and now, and per measure the mean before, the mean now and the change in percent
(mean wait of picked and of all transports, throughput, distance per transport, deadlocks
broken, live-locks). Every figure is computed from the two files' rows. With ``--out``
the table goes, under a heading and ``--why``, into FILE (``docs/results/changes.md``, which
``tools/studies/report_results.py`` puts into ``docs/results.md``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from agvsumo.experiment.results import read_results

MEASURES = [("wait_s", "wait (s)"), ("wait_all_s", "wait, all (s)"),
            ("throughput_per_hour", "throughput (/h)"),
            ("distance_per_transport_m", "m per transport"), ("deadlocks", "deadlocks"),
            ("livelocks", "live-locks")]  # fmt: skip


def compare(old: pd.DataFrame, new: pd.DataFrame) -> dict:
    """One row: the runs both files have, their statuses, and each measure's means."""
    both = old.merge(new, on="key", suffixes=("_old", "_new"))
    row = {"runs": len(both), "ok before": int((both.status_old == "ok").sum()),
           "ok now": int((both.status_new == "ok").sum())}  # fmt: skip
    for m, label in MEASURES:
        if m not in old or m not in new:
            row[label] = "n/a"
            continue
        a, b = both[f"{m}_old"].mean(), both[f"{m}_new"].mean()
        if pd.isna(a):
            row[label] = "n/a"
        elif a:
            row[label] = f"{a:.1f} -> {b:.1f} ({100.0 * (b - a) / a:+.0f}%)"
        else:
            row[label] = f"{a:.1f} -> {b:.1f}"
    return row


def table(old_dir: Path, results: Path) -> str:
    rows = []
    for path in sorted(results.glob("*.csv")):
        before = old_dir / path.name
        if not before.exists():
            continue
        rows.append({"study": f"`{path.stem}`", **compare(read_results(before),
                                                          read_results(path))})  # fmt: skip
    if not rows:
        return "no results file in both folders"
    frame = pd.DataFrame(rows)
    head = "| " + " | ".join(frame.columns) + " |"
    rule = "|" + "---|" * len(frame.columns)
    body = ["| " + " | ".join(str(v) for v in r) + " |" for r in frame.itertuples(index=False)]
    return "\n".join([head, rule, *body])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path, help="the results files as they were")
    parser.add_argument("--results", type=Path, default=Path("results"))
    parser.add_argument("--out", type=Path, help="write the section into this file")
    parser.add_argument("--why", default="", help="what changed in the rules (a paragraph)")
    args = parser.parse_args(argv)
    text = table(args.old, args.results)
    print(text)
    if args.out is not None:
        args.out.write_text(f"## What the last re-run changed\n\n{args.why}\n\n{text}\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
