"""What ``run --gui`` draws in sumo-gui on top of SUMO's own picture, through traci.

Each step, for what changed only:

* every AGV coloured by what it does (:data:`agvsumo.viz.animate.COLOURS`: idle, moving, to
  pick, loaded, dwelling, waiting for a reservation, charging);
* every waiting transport as a ring at its pick station: its field's current range under
  the field method (report 4.3.2), else :data:`RING` m, coloured by its priority (light
  blue: low, dark purple: high, as in ``animate``);
* a line from each AGV to the transport it heads for: the field method's most important
  transport (4.3.3), else the transport it is assigned to;
* the stations each AGV holds, as a pale square each;
* each recorded deadlock as a point of interest at its stations (type ``deadlock``).

The legend is a picture (a decal) beside the layout, in a view settings file written for
the run (:func:`write_view_settings`).
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
from matplotlib.colors import to_rgb
from matplotlib.lines import Line2D

from agvsumo.files import make_dir
from agvsumo.layout import Layout
from agvsumo.palette import COLOURS, ring_colours
from agvsumo.sim.track import ACTIVITIES, activity

RING = 2.0  # m: a waiting transport's ring under controllers without fields
HELD = (255, 205, 210, 160)  # a held station's square
LAYER = 50  # above the network, below the vehicles' labels


def rgba(colour: str, alpha: int = 255) -> tuple[int, int, int, int]:
    """A matplotlib colour as traci's 0-255 RGBA."""
    return (*(round(255 * c) for c in to_rgb(colour)), alpha)


ACTIVITY_RGBA = [rgba(COLOURS[a]) for a in ACTIVITIES]
PRIORITY_RGBA = [tuple(int(255 * c) for c in rgb) for rgb in ring_colours(range(1, 11))]


def circle(x: float, y: float, r: float, n: int = 24) -> list[tuple[float, float]]:
    return [(x + r * math.cos(2 * math.pi * k / n), y + r * math.sin(2 * math.pi * k / n))
            for k in range(n + 1)]  # fmt: skip


def square(x: float, y: float, half: float = 0.9) -> list[tuple[float, float]]:
    return [(x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half)]


def legend_place(layout: Layout) -> tuple[float, float, float, float]:
    """The legend picture's centre x, y, width and height (m): right of the layout, its
    top at the layout's top, sized from the layout (0.75 as wide as high)."""
    xs = [s.x for s in layout]
    ys = [s.y for s in layout]
    h = max(max(ys) - min(ys), 0.4 * (max(xs) - min(xs)), 20.0) * 0.6
    top = max(max(ys), min(ys) + h)
    return max(xs) + h * 0.45 + 4.0, top - h / 2, h * 0.75, h


def view_box(layout: Layout) -> tuple[float, float, float, float]:
    """The part of the plane the view is fitted to at the start: the layout and its
    legend right of it (sumo-gui keeps the aspect ratio, centring this box)."""
    cx, cy, _, h = legend_place(layout)
    return (min(s.x for s in layout) - 4.0, min(s.y for s in layout) - 4.0,
            cx + h * 0.45 + 4.0, cy + h / 2 + 4.0)  # fmt: skip


#: pixels across of the sumo-gui window and of its screenshots (``--gui-screenshot``)
SHOT_WIDTH = 1200


def shot_size(layout: Layout) -> tuple[int, int]:
    """The screenshots' size in pixels: :data:`SHOT_WIDTH` across, as high as the view box
    (:func:`view_box`) needs at that width (sumo-gui's window under Xvfb was 590 x 156
    pixels, and the layout a strip in it)."""
    x0, y0, x1, y1 = view_box(layout)
    return SHOT_WIDTH, int(min(max(SHOT_WIDTH * (y1 - y0) / (x1 - x0), 300), 1600))


def window_args(layout: Layout) -> list[str]:
    """sumo-gui's window: big enough for the screenshots, its menus and tool bars."""
    w, h = shot_size(layout)
    return ["--window-size", f"{w + 40},{h + 160}", "--window-pos", "0,0"]


class Overlay:
    VIEW = "View #0"

    def __init__(self, api, layout: Layout, screenshots: tuple[tuple[float, str], ...] = ()):
        self.api = api
        self.layout = layout
        self.screenshots = dict(screenshots)  # time -> PNG file
        self.st = layout.stations
        self._framed = False
        self._colour: dict[str, int] = {}  # AGV -> activity code drawn
        self._rings: dict[str, tuple] = {}  # transport -> (range, priority) drawn
        self._lines: dict[str, tuple] = {}  # AGV -> (x, y, target station) drawn
        self._held: set[str] = set()  # stations drawn as held
        self._deadlocks = 0  # deadlock events drawn

    def update(self, now: float, fleet, view, controller, events: list) -> None:
        if not self._framed:
            self.api.gui.setBoundary(self.VIEW, *view_box(self.layout))
            self._framed = True
        fields = getattr(controller, "gui_fields", None)
        ranges, targets = fields() if fields else ({}, {})
        self._agvs(fleet)
        self._transports(view, ranges)
        self._targets(fleet, view, targets)
        self._held_stations(fleet)
        self._new_deadlocks(events)
        shot = self.screenshots.get(now)
        if shot is not None:  # (sumo-gui writes it when it next draws the view)
            self.api.gui.screenshot(self.VIEW, str(Path(shot).resolve()), *shot_size(self.layout))

    def _agvs(self, fleet) -> None:
        for agv in fleet.agvs:
            code = activity(agv)
            if self._colour.get(agv.id) != code:
                self.api.vehicle.setColor(agv.id, ACTIVITY_RGBA[code])
                self._colour[agv.id] = code

    def _transports(self, view, ranges: dict[str, float]) -> None:
        poly, now = self.api.polygon, view.transports
        for tid in [t for t in self._rings if t not in now]:
            poly.remove(f"transport:{tid}")
            del self._rings[tid]
        for tid, t in now.items():
            key = (round(ranges.get(tid, RING), 1), min(max(int(t.priority), 1), 10))
            if self._rings.get(tid) == key:
                continue
            s = self.st[t.pick]
            shape = circle(s.x, s.y, key[0])
            colour = PRIORITY_RGBA[key[1] - 1]
            if tid in self._rings:
                poly.setShape(f"transport:{tid}", shape)
                poly.setColor(f"transport:{tid}", colour)
            else:
                poly.add(f"transport:{tid}", shape, colour, fill=False, polygonType="transport",
                         layer=LAYER, lineWidth=0.3)  # fmt: skip
            self._rings[tid] = key

    def _targets(self, fleet, view, targets: dict[str, str]) -> None:
        poly, xy = self.api.polygon, fleet.positions()
        wanted = {}
        for agv in fleet.agvs:
            tid = targets.get(agv.id) or agv.assigned
            t = view.transports.get(tid) if tid else None
            if t is not None:
                x, y = xy[agv.index]
                wanted[agv.id] = (round(float(x), 1), round(float(y), 1), t.pick)
        for aid in [a for a in self._lines if a not in wanted]:
            poly.remove(f"target:{aid}")
            del self._lines[aid]
        for aid, key in wanted.items():
            if self._lines.get(aid) == key:
                continue
            s = self.st[key[2]]
            shape = [(key[0], key[1]), (s.x, s.y)]
            if aid in self._lines:
                poly.setShape(f"target:{aid}", shape)
            else:
                poly.add(f"target:{aid}", shape, (30, 136, 229, 200), fill=False,
                         polygonType="target", layer=LAYER, lineWidth=0.15)  # fmt: skip
            self._lines[aid] = key

    def _held_stations(self, fleet) -> None:
        held = {r for agv in fleet.agvs for r in agv.held if r in self.st}
        poly = self.api.polygon
        for s in self._held - held:
            poly.remove(f"held:{s}")
        for s in held - self._held:
            st = self.st[s]
            poly.add(f"held:{s}", square(st.x, st.y), HELD, fill=True, polygonType="held",
                     layer=LAYER - 1)  # fmt: skip
        self._held = held

    def _new_deadlocks(self, events: list) -> None:
        found = [e for e in events[self._deadlocks :] if e[1] == "deadlock"]
        self._deadlocks = len(events)
        for e in found:
            for s in str(e[4] or "").split():
                if s in self.st:
                    self.api.poi.add(f"deadlock:{e[0]:g}:{s}", self.st[s].x, self.st[s].y,
                                     (183, 28, 28, 255), poiType="deadlock", layer=LAYER + 1,
                                     width=2.5, height=2.5)  # fmt: skip


def write_view_settings(layout: Layout, folder: Path, delay_ms: float) -> Path:
    """A sumo-gui view settings file with the legend as a decal right of the layout."""
    make_dir(folder)
    legend = folder / "agvsumo-legend.png"
    handles = [Line2D([], [], marker="o", ls="", color=c, label=f"AGV {a}")
               for a, c in COLOURS.items()]  # fmt: skip
    handles += [
        Line2D(
            [],
            [],
            marker="o",
            ls="",
            mfc="none",
            color=tuple(ring_colours([10])[0]),
            label="transport waiting",
        ),
        Line2D([], [], color="#1e88e5", label="AGV -> its transport"),
        Line2D([], [], marker="s", ls="", color="#ffcdd2", label="station held"),
        Line2D([], [], marker="o", ls="", color="#b71c1c", label="deadlock"),
    ]
    fig = plt.figure(figsize=(2.4, 3.2), dpi=100)
    fig.legend(handles=handles, loc="center", fontsize=9, frameon=True)
    fig.savefig(legend)
    plt.close(fig)
    cx, cy, w, h = legend_place(layout)
    view = folder / "agvsumo.view.xml"
    view.write_text(
        f'<viewsettings>\n  <scheme name="agvsumo">\n'
        # the colour each AGV is given (scheme 0), drawn 5x its size: 1 m AGVs on a floor
        # of many metres are hard to see otherwise
        '    <vehicles vehicleMode="0" vehicleQuality="2" minVehicleSize="1.00" '
        'vehicleExaggeration="5.00"/>\n  </scheme>\n'
        f'  <delay value="{delay_ms:g}"/>\n'
        f'  <decal file="{legend.resolve()}" centerX="{cx:.2f}" centerY="{cy:.2f}" '
        f'width="{w:.2f}" height="{h:.2f}" layer="100"/>\n</viewsettings>\n'
    )
    return view
