"""A picture of a layout (matplotlib), so a user can check it by eye.

Stations are drawn by type, one-way segments as grey lines with an arrow head along them,
bidirectional segments as thicker orange lines with a head each way, and segments longer
than their straight line (curves) dashed. Station ids are written beside the stations.
What the traffic rules make of the layout (:mod:`agvsumo.layout.topology`) is drawn under it, so
layout problems show before a run: dead-end regions (last in, first out inside) as a violet
halo round their stations with their mouth marked, single-vehicle blocks in red and
same-direction blocks in teal over their stations and directions.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, never a window

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from agvsumo.files import make_dir, png_path
from agvsumo.layout import Layout
from agvsumo.layout.topology import Topology

#: type -> (marker, colour, size, label), drawn in this order (later on top)
STYLES = {
    "": ("o", "#9e9e9e", 10, "station"),
    "park": ("s", "#2e7d32", 40, "park"),
    "charge": ("P", "#f9a825", 55, "charge"),
    "drop": ("v", "#c62828", 40, "drop"),
    "pick": ("^", "#1565c0", 40, "pick"),
}


def draw_layout(layout: Layout, path: str | Path, labels: bool = True) -> Path:
    """Draw ``layout`` into the PNG ``path`` (``.png`` added where it has no suffix, as
    matplotlib does: the path returned is the one written)."""
    path = Path(path)
    path = png_path(path)
    xs = np.array([s.x for s in layout])
    ys = np.array([s.y for s in layout])
    span = max(np.ptp(xs), np.ptp(ys), 1.0)
    width = min(max(6.0, np.ptp(xs) / span * 16), 40)
    height = min(max(4.0, np.ptp(ys) / span * 16), 40)
    fig, ax = plt.subplots(figsize=(width, height), dpi=110)
    _draw_zones(ax, layout, Topology(layout))
    _draw_segments(ax, layout)
    for kind, (marker, colour, size, label) in STYLES.items():
        pts = [s for s in layout if (kind in s.types if kind else not s.types)]
        if pts:
            ax.scatter(
                [s.x for s in pts],
                [s.y for s in pts],
                marker=marker,
                s=size,
                c=colour,
                label=f"{label} ({len(pts)})",
                zorder=3,
            )
    if labels:
        fontsize = 5 if len(layout.stations) > 150 else 7
        for s in layout:
            ax.annotate(
                s.id,
                (s.x, s.y),
                xytext=(2, 2),
                textcoords="offset points",
                fontsize=fontsize,
                zorder=4,
            )
    pad = max(2.0, 0.04 * span)
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    n_bidi = sum(seg.bidirectional for seg in layout.segments)
    ax.set_title(
        f"{layout.name}: {len(layout.stations)} stations, {len(layout.segments)} "
        f"segments ({n_bidi} bidirectional)"
    )
    for bidi, (colour, lw, label) in SEGMENT_STYLES.items():
        if any(seg.bidirectional == bidi for seg in layout.segments):
            ax.plot([], [], color=colour, lw=lw, label=label)  # (a legend entry only)
    if any(s.length > layout.straight_distance(s.start, s.end) + 1e-6 for s in layout.segments):
        ax.plot([], [], color="#757575", lw=1.0, ls="--",
                label="dashed: a curve (longer than the straight line)")  # fmt: skip
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    make_dir(path.parent)
    # the legend sits outside the axes: tight_layout alone cut it and the y label off
    fig.savefig(path, bbox_inches="tight", pad_inches=0.1)
    plt.close(fig)
    return path


#: bidirectional -> (colour, line width, legend label)
SEGMENT_STYLES = {False: ("#757575", 1.0, "one-way segment"),
                  True: ("#ef6c00", 2.2, "one-track segment (both ways)")}  # fmt: skip


def _draw_segments(ax, layout: Layout) -> None:
    for bidi, (colour, lw, _) in SEGMENT_STYLES.items():
        segs = [s for s in layout.segments if s.bidirectional == bidi]
        for curved in (False, True):
            part = [
                s
                for s in segs
                if (s.length > layout.straight_distance(s.start, s.end) + 1e-6) == curved
            ]
            lines = [_ends(layout, s) for s in part]
            if lines:
                ax.add_collection(
                    LineCollection(
                        lines,
                        colors=colour,
                        linewidths=lw,
                        linestyles="--" if curved else "-",
                        zorder=1,
                    )
                )
        for seg in segs:
            (x0, y0), (x1, y1) = _ends(layout, seg)
            directions = [(x0, y0, x1, y1)] + ([(x1, y1, x0, y0)] if bidi else [])
            for ax0, ay0, ax1, ay1 in directions:
                # head at 65% of the way, pointing along the direction of travel
                mx, my = ax0 + 0.65 * (ax1 - ax0), ay0 + 0.65 * (ay1 - ay0)
                ax.annotate(
                    "",
                    xy=(mx, my),
                    xytext=(mx - (ax1 - ax0) * 1e-3, my - (ay1 - ay0) * 1e-3),
                    arrowprops={
                        "arrowstyle": f"-|>,head_length={0.4},head_width={0.2}",
                        "color": colour,
                        "lw": 0,
                        "mutation_scale": 12,
                    },
                    zorder=2,
                )


#: zone kind -> (colour, label); drawn translucent, under the segments and stations
ZONE_STYLES = {
    "region": ("#7e57c2", "dead-end region"),
    "single-vehicle": ("#e53935", "single-vehicle block"),
    "same-direction": ("#00897b", "same-direction block"),
}


def _draw_zones(ax, layout: Layout, topology: Topology) -> None:
    st = layout.stations
    groups: dict[str, list] = {k: [] for k in ZONE_STYLES}
    for z in topology.zones.values():
        if z.kind == "region":
            groups["region"].append(z)
        elif z.kind == "block":
            groups["same-direction" if z.shared else "single-vehicle"].append(z)
    for kind, zones in groups.items():
        if not zones:
            continue
        colour, label = ZONE_STYLES[kind]
        members = sorted({s for z in zones for s in z.stations})
        ax.scatter([st[s].x for s in members], [st[s].y for s in members], s=260, c=colour,
                   alpha=0.22, linewidths=0, zorder=0, label=f"{label} ({len(zones)})")  # fmt: skip
        lines = [[(st[u].x, st[u].y), (st[v].x, st[v].y)] for z in zones for u, v in z.directions]
        ax.add_collection(LineCollection(lines, colors=colour, linewidths=7, alpha=0.22, zorder=0))
    mouths = sorted({z.mouth for z in groups["region"]})
    if mouths:
        ax.scatter([st[m].x for m in mouths], [st[m].y for m in mouths], s=110, marker="s",
                   facecolors="none", edgecolors=ZONE_STYLES["region"][0], linewidths=1.4,
                   zorder=3, label=f"region mouth ({len(mouths)})")  # fmt: skip


def _ends(layout: Layout, seg) -> list[tuple[float, float]]:
    a, b = layout.stations[seg.start], layout.stations[seg.end]
    return [(a.x, a.y), (b.x, b.y)]
