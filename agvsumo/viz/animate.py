"""An animation of a finished run, headless: ``python -m agvsumo animate RUN_DIR -o run.gif``.

From the ``positions.csv`` of ``run --out`` (:mod:`agvsumo.sim.track`) and its events: the
layout in light grey, each AGV as a dot coloured by what it does (:data:`COLOURS`, the
same names as the heatmap's and the GUI's legend), each transport waiting at its pick
station as a ring coloured by its initial priority (light blue: 1 to dark purple: 10,
its scale in the legend). GIF through
Pillow (a matplotlib dependency); MP4 through ffmpeg, on the PATH or from the
imageio-ffmpeg wheel (``pip install -e '.[video]'``).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, never a window

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib import animation
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

from agvsumo.errors import AgvsumoError
from agvsumo.files import make_dir
from agvsumo.layout import Layout
from agvsumo.palette import COLOURS, ring_colours
from agvsumo.sim.track import ACTIVITIES
from agvsumo.viz.heatmap import check_stations, layout_lines, run_files

MAX_FRAMES = 300  # frames when --every is not given
#: initial priorities (1-10, report 4.3.2) the legend shows as the rings' scale
RING_SCALE = (1, 5, 10)


def frame_times(positions: pd.DataFrame, start: float | None, end: float | None,
                every: float | None) -> np.ndarray:  # fmt: skip
    """The sample times drawn: within ``[start, end]``, at least ``every`` s apart (default:
    at most :data:`MAX_FRAMES` frames)."""
    times = np.unique(positions.time.to_numpy())
    lo = times[0] if start is None else start
    hi = times[-1] if end is None else end
    times = times[(times >= lo) & (times <= hi)]
    if not len(times):
        raise AgvsumoError(f"no positions between {lo:g} and {hi:g} s")
    step = every if every else max((times[-1] - times[0]) / (MAX_FRAMES - 1), 0.0)
    chosen, due = [], -np.inf
    for t in times:
        if t + 1e-9 >= due:
            chosen.append(t)
            due = t + step
    return np.array(chosen)


def waiting_transports(events: pd.DataFrame) -> pd.DataFrame:
    """Per transport: pick station, initial priority, created and picked-up times (inf:
    never)."""
    created = events[events.kind == "created"].set_index("transport")
    picked = events[events.kind == "pickup"].groupby("transport").time.min()
    return pd.DataFrame({
        "pick": created.station,
        "priority": created.value,
        "created": created.time,
        "picked": picked.reindex(created.index).fillna(np.inf),
    })  # fmt: skip


def animate_run(run_dir: Path, out: Path, layout_file: Path | None = None, start=None,
                end=None, every=None, fps: int = 10) -> int:  # fmt: skip
    """Write the animation ``out`` (.gif or .mp4); returns the number of frames."""
    suffix = out.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise AgvsumoError(f"{out}: write a .gif or an .mp4")
    if suffix == ".mp4" and not _ffmpeg():
        raise AgvsumoError(f"{out}: an MP4 needs ffmpeg (pip install -e '.[video]', or one on "
                           "the PATH); or write a .gif")  # fmt: skip
    if fps < 1:
        raise AgvsumoError(f"--fps {fps}: must be 1 or more")
    _, layout = run_files(run_dir, ("positions.csv", "events.csv"), layout_file)
    positions = pd.read_csv(run_dir / "positions.csv")
    if positions.empty:
        raise AgvsumoError(f"{run_dir}: positions.csv is empty (run with --positions-every > 0)")
    transports = waiting_transports(pd.read_csv(run_dir / "events.csv"))
    check_stations(run_dir, transports.pick, layout)
    times = frame_times(positions, start, end, every)
    fig, draw = _figure(layout, positions, transports)
    writer = (animation.PillowWriter(fps=fps) if suffix == ".gif"
              else animation.FFMpegWriter(fps=fps))  # fmt: skip
    make_dir(out.parent)
    tmp = out.with_name(f".{out.stem}.tmp{out.suffix}")
    with writer.saving(fig, str(tmp), dpi=90):
        for t in times:
            draw(t)
            writer.grab_frame()
    plt.close(fig)
    tmp.replace(out)  # a broken-off write leaves no half file under the name asked for
    return len(times)


def _ffmpeg() -> bool:
    """Whether matplotlib can write an MP4: ffmpeg on the PATH, else the one the
    imageio-ffmpeg wheel brings (the ``video`` extra)."""
    if animation.writers.is_available("ffmpeg"):
        return True
    try:
        import imageio_ffmpeg
    except ImportError:
        return False
    matplotlib.rcParams["animation.ffmpeg_path"] = imageio_ffmpeg.get_ffmpeg_exe()
    return animation.writers.is_available("ffmpeg")


def _figure(layout: Layout, positions: pd.DataFrame, transports: pd.DataFrame):
    xs = np.array([s.x for s in layout])
    ys = np.array([s.y for s in layout])
    span = max(np.ptp(xs), np.ptp(ys), 1.0)
    w, h = max(4.0, np.ptp(xs) / span * 8), max(3.0, np.ptp(ys) / span * 8)
    fig, ax = plt.subplots(figsize=(w + 2.8, h + 0.6))
    # fixed margins (every frame the same size): the legend to the right, the title above
    fig.subplots_adjust(left=0.02, right=w / (w + 2.8), bottom=0.02, top=h / (h + 0.6))
    ax.add_collection(LineCollection(layout_lines(layout), colors="#dddddd", linewidths=1.0))
    pad = max(2.0, 0.04 * span)
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    st = layout.stations
    pick_xy = np.array([(st[p].x, st[p].y) for p in transports.pick], float).reshape(-1, 2)
    rings = ax.scatter([], [], s=150, facecolors="none", linewidths=2.0, zorder=2)
    ring_colour = ring_colours(transports.priority.to_numpy())
    dots = ax.scatter([], [], s=40, zorder=3, edgecolors="black", linewidths=0.4)
    by_time = {t: g for t, g in positions.groupby("time")}
    colour = np.array([COLOURS[a] for a in ACTIVITIES])
    code = {a: k for k, a in enumerate(ACTIVITIES)}
    handles = [Line2D([], [], marker="o", ls="", color=c, label=a) for a, c in COLOURS.items()]
    handles += [
        Line2D(
            [],
            [],
            marker="o",
            ls="",
            mfc="none",
            mew=2.0,
            ms=8,
            color=c,
            label=f"transport waiting, priority {p}",
        )
        for p, c in zip(RING_SCALE, ring_colours(np.array(RING_SCALE)), strict=True)
    ]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7)
    title = ax.set_title("")

    def draw(t: float) -> None:
        now = by_time[t]
        dots.set_offsets(now[["x", "y"]].to_numpy())
        dots.set_facecolors(colour[[code[a] for a in now.activity]])
        waiting = ((transports.created <= t) & (transports.picked > t)).to_numpy()
        rings.set_offsets(pick_xy[waiting])
        rings.set_edgecolors(ring_colour[waiting])
        title.set_text(f"{layout.name}: t = {t:.0f} s, {int(waiting.sum())} transports waiting")

    return fig, draw
