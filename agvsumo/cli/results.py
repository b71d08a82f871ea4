"""The sub-commands that read what runs wrote: ``summarize``, ``plot``, ``heatmap`` and
``animate`` (:mod:`agvsumo.cli.main` parses their options; each returns the exit status)."""

from __future__ import annotations

import argparse
from pathlib import Path

from agvsumo.errors import AgvsumoError
from agvsumo.files import make_dir, write_atomically

#: numeric columns of a results file that are not measures
NOT_MEASURES = ("seed", "complete", "wall_s", "duration")


def cmd_summarize(args: argparse.Namespace) -> int:
    from pandas.api.types import is_numeric_dtype

    from agvsumo.experiment.results import read_results
    from agvsumo.experiment.summary import (
        DEFAULT_MEASURES,
        against_baseline,
        config_columns,
        summarize,
    )

    if args.out is not None:
        make_dir(args.out.parent)  # (before the table: a bad --out prints no table)
    frame = read_results(args.results)
    asked = [m for text in args.measures or [] for m in text.split(",") if m]
    measures = asked or [m for m in DEFAULT_MEASURES if m in frame]
    unknown = [m for m in measures if m not in frame]
    if unknown:
        configs = {*config_columns(frame), *NOT_MEASURES}
        known = sorted(c for c in frame if is_numeric_dtype(frame[c]) and c not in configs)
        raise AgvsumoError(f"--measures {' '.join(unknown)}: not in {args.results} (its "
                           f"measures: {', '.join(known)})")  # fmt: skip
    table = summarize(frame, measures)
    if args.baseline:
        table = against_baseline(table, dict(args.baseline), measures)
    with pd_options():
        print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if args.out is not None:
        write_atomically(args.out, lambda p: table.to_csv(p, index=False))
        print(f"wrote {args.out}")
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    import pandas as pd

    from agvsumo.experiment.results import read_results
    from agvsumo.viz.plots import plot_all, run_over_time

    if args.out.suffix.lower() in (".png", ".pdf", ".svg", ".jpg"):
        raise AgvsumoError(f"-o {args.out}: plot writes several pictures into a folder; "
                           f"name one, such as {args.out.with_suffix('')}")  # fmt: skip
    if args.results.is_dir():  # a run's --out folder
        samples = args.results / "samples.csv"
        if not samples.is_file():
            raise AgvsumoError(f"{args.results}: no samples.csv (a folder written by run --out)")
        title = _run_title(args.results)
        print(f"wrote {run_over_time(pd.read_csv(samples), args.out / 'over-time.png', title)}")
        return 0
    written = plot_all(read_results(args.results), args.out)
    for path in written:
        print(f"wrote {path}")
    if not written:
        print("nothing to plot: the results vary no parameter and hold one controller")
    return 0


def _run_title(run_dir: Path) -> str:
    """A run folder's name and, from its summary.json, what was run."""
    import json

    try:
        summary = json.loads((run_dir / "summary.json").read_text())
        c, m = summary["config"], summary["measures"]
        return (f"{run_dir.name}: {Path(c['scenario']).stem}, {c['controller']}, "
                f"{int(m['agvs'])} AGVs, seed {c['seed']}, {c['duration']:g} s")  # fmt: skip
    except (OSError, ValueError, KeyError, TypeError):
        return run_dir.name


def cmd_heatmap(args: argparse.Namespace) -> int:
    from agvsumo.viz.heatmap import draw_heatmap, read_usage

    layout, stations, segments, duration = read_usage(args.run, args.layout)
    title = f"{layout.name}: {args.run.name}, {duration:g} s simulated"
    print(f"wrote {draw_heatmap(layout, stations, segments, args.out, title)}")
    worst = stations[stations.waited_for_s > 0].nlargest(5, "waited_for_s")
    if len(worst):
        print("waited for most: " + ", ".join(
            f"{r.station} {r.waited_for_s:.0f} s" for r in worst.itertuples()))  # fmt: skip
    return 0


def cmd_animate(args: argparse.Namespace) -> int:
    from agvsumo.viz.animate import animate_run

    n = animate_run(args.run, args.out, args.layout, args.start, args.end, args.every, args.fps)
    print(f"wrote {args.out} ({n} frames)")
    return 0


def pd_options():
    import pandas as pd

    return pd.option_context("display.width", 200, "display.max_columns", 200)
