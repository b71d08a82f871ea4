"""Bottleneck heatmaps of one run: where AGVs stood, where they waited, where they drove.

``python -m agvsumo heatmap RUN_DIR -o PNG`` reads the ``stations.csv`` and ``segments.csv``
that ``run --out`` writes (:mod:`agvsumo.fleet.usage`) and draws three panels over the
layout: the share of the run an AGV stood on each station (parked, dwelling, charging or
waiting), the seconds AGVs waited for a reservation of each station (the station refused:
the bottleneck), and how often AGVs drove each segment (both ways of a two-way segment
together). Places with nothing are drawn light grey, so the coloured ones stand out.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, never a window

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import LineCollection
from matplotlib.colors import ListedColormap, Normalize

from agvsumo.errors import AgvsumoError
from agvsumo.files import make_dir, png_path
from agvsumo.layout import Layout, read_layout

EMPTY = "#dddddd"  # a station or segment nothing happened on
PANELS = (  # (column, colour bar's label, colour map, panel's title)
    ("occupied_pct", "AGV standing on the station (% of the run)", "Greens",
     "where AGVs stood"),
    ("waited_for_s", "AGVs waiting for the station (s)", "Reds",
     "where AGVs waited for a station"),
    ("passes", "AGVs driving the segment (passes)", "Blues", "which segments AGVs drove"),
)  # fmt: skip


def run_files(run_dir: Path, names: tuple[str, ...], layout_file: Path | None = None):
    """``(summary, layout)`` of a run folder that has the files ``names``: the layout of
    the scenario the run names, unless ``layout_file`` is given. One-line errors for a
    missing folder or file."""
    if not run_dir.is_dir():
        raise AgvsumoError(f"{run_dir}: no such folder (a folder written by run --out)")
    missing = [n for n in (*names, "summary.json") if not (run_dir / n).is_file()]
    if missing:
        raise AgvsumoError(f"{run_dir}: no {missing[0]} (a folder written by run --out)")
    summary = json.loads((run_dir / "summary.json").read_text())
    if layout_file is None:
        from agvsumo.sumo.scenario import load_scenario

        return summary, load_scenario(summary["config"]["scenario"]).layout
    return summary, read_layout(layout_file)


def check_stations(run_dir: Path, ids, layout: Layout) -> None:
    unknown = sorted(set(ids) - set(layout.stations))
    if unknown:
        raise AgvsumoError(f"{run_dir}: station {unknown[0]!r} is not in layout {layout.name}")


def read_usage(run_dir: Path, layout_file: Path | None = None):
    """``(layout, stations, segments, duration)`` of a run folder (:func:`run_files`)."""
    summary, layout = run_files(run_dir, ("stations.csv", "segments.csv"), layout_file)
    stations = pd.read_csv(run_dir / "stations.csv")
    check_stations(run_dir, stations.station, layout)
    duration = float(summary["measures"]["simulated_s"]) or 1.0
    stations["occupied_pct"] = 100.0 * stations.occupied_s / duration
    return layout, stations, pd.read_csv(run_dir / "segments.csv"), duration


def draw_heatmap(layout: Layout, stations: pd.DataFrame, segments: pd.DataFrame,
                 path: Path, title: str = "") -> Path:  # fmt: skip
    """The three panels into the PNG ``path``."""
    xs = np.array([s.x for s in layout])
    ys = np.array([s.y for s in layout])
    wide = np.ptp(xs) >= np.ptp(ys)
    span = max(np.ptp(xs), np.ptp(ys), 1.0)
    w, h = max(4.0, np.ptp(xs) / span * 9), max(3.0, np.ptp(ys) / span * 9)
    rows, cols = (3, 1) if wide else (1, 3)
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols + 1.5 * cols, h * rows), dpi=100)
    by_segment = _passes_by_segment(layout, segments)
    for ax, (column, label, cmap, heading) in zip(axes, PANELS, strict=True):
        ax.set_title(heading, fontsize=10)
        if column == "passes":
            _draw_segments(ax, layout, by_segment, cmap, label, fig)
        else:
            _draw_segments(ax, layout, None, None, None, fig)
            _draw_stations(ax, layout, stations.set_index("station")[column], cmap, label, fig)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(title or layout.name)
    fig.tight_layout()
    path = png_path(path)
    make_dir(path.parent)
    fig.savefig(path)
    plt.close(fig)
    return path


def _passes_by_segment(layout: Layout, segments: pd.DataFrame) -> list[float]:
    passes = {(r["from"], r["to"]): r.passes for _, r in segments.iterrows()}
    return [passes.get((s.start, s.end), 0) + (passes.get((s.end, s.start), 0)
            if s.bidirectional else 0) for s in layout.segments]  # fmt: skip


def layout_lines(layout: Layout) -> list[list[tuple[float, float]]]:
    """Each segment's two ends, in the layout's order (for a LineCollection)."""
    st = layout.stations
    return [[(st[s.start].x, st[s.start].y), (st[s.end].x, st[s.end].y)] for s in layout.segments]


def _draw_segments(ax, layout: Layout, values, cmap, label, fig) -> None:
    lines = layout_lines(layout)
    if values is None:
        ax.add_collection(LineCollection(lines, colors=EMPTY, linewidths=1.0, zorder=1))
        ax.autoscale()
        return
    v = np.asarray(values, float)
    norm, cmap = Normalize(0, max(v.max(), 1.0)), _strong(cmap)
    colours = [EMPTY if x == 0 else cmap(norm(x)) for x in v]
    widths = 1.0 + 3.0 * norm(v)
    ax.add_collection(LineCollection(lines, colors=colours, linewidths=widths, zorder=1))
    ax.autoscale()
    _colourbar(fig, ax, cmap, norm, label)


def _draw_stations(ax, layout: Layout, values: pd.Series, cmap, label, fig) -> None:
    ids = list(layout.stations)
    v = values.reindex(ids).fillna(0.0).to_numpy()
    xs, ys = [layout.stations[i].x for i in ids], [layout.stations[i].y for i in ids]
    if not v.any():  # nothing to colour: say so, not a scale of 0 to 1e-9
        ax.scatter(xs, ys, c=EMPTY, s=12, zorder=3, edgecolors="none")
        ax.text(0.5, 0.02, f"none: {label.split(' (')[0]}, 0 everywhere", fontsize=8,
                transform=ax.transAxes, ha="center", va="bottom")  # fmt: skip
        return
    norm, cmap = Normalize(0, v.max()), _strong(cmap)
    colours = [EMPTY if x == 0 else cmap(norm(x)) for x in v]
    ax.scatter(xs, ys, c=colours, s=12 + 60 * norm(v), zorder=3, edgecolors="none")
    for k in np.argsort(-v)[:3]:  # name the three worst
        if v[k] > 0:
            ax.annotate(ids[k], (xs[k], ys[k]), xytext=(3, 3), textcoords="offset points",
                        fontsize=7, zorder=4)  # fmt: skip
    _colourbar(fig, ax, cmap, norm, label)


def _strong(name: str) -> ListedColormap:
    """The colour map without its palest quarter (those would vanish on white)."""
    return ListedColormap(plt.get_cmap(name)(np.linspace(0.25, 1.0, 256)))


def _colourbar(fig, ax, cmap, norm, label) -> None:
    mappable = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(mappable, ax=ax, fraction=0.04, pad=0.02).set_label(label, fontsize=8)
