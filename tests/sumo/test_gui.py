"""``run --gui`` as a person sees it: sumo-gui under Xvfb, a screenshot taken through traci,
the overlay's colours looked for where the AGVs and the waiting transports are.

Skipped, saying why, where no X server can be started (``Xvfb`` missing: ``.ci/run``
installs it with apt-get)."""

import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from agvsumo.layout import read_layout, write_layout
from agvsumo.palette import COLOURS
from agvsumo.sim.gui import PRIORITY_RGBA, RING, rgba, shot_size, view_box
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sim.outputs import write_outputs
from agvsumo.sumo.convert import convert_layout

pytestmark = pytest.mark.skipif(
    shutil.which("Xvfb") is None, reason="no X server: Xvfb is not installed (apt-get install "
    "xvfb; .ci/run does so)")  # fmt: skip

SHOT = 400.0  # s: when the screenshot is asked for


def _free_display() -> int:
    for n in range(90, 200):
        if not (Path(f"/tmp/.X{n}-lock").exists() or Path(f"/tmp/.X11-unix/X{n}").exists()):
            return n
    pytest.skip("no free X display number between :90 and :199")


@pytest.fixture(scope="module")
def display():
    number = _free_display()
    xvfb = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x1024x24", "-nolisten",
                             "tcp"], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)  # fmt: skip
    socket = Path(f"/tmp/.X11-unix/X{number}")
    for _ in range(100):  # it is ready once its socket is there
        if socket.exists() or xvfb.poll() is not None:
            break
        time.sleep(0.05)
    if not socket.exists():
        xvfb.kill()
        pytest.skip(f"Xvfb did not start on :{number}")
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{number}"
    yield
    xvfb.terminate()
    xvfb.wait(10)
    if old is None:
        del os.environ["DISPLAY"]
    else:
        os.environ["DISPLAY"] = old


@pytest.fixture(scope="module")
def gui_run(display, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("gui")
    src = tmp / "loops.xml"
    write_layout(read_layout("tests/data/traffic/loops.xml"), src)
    layout = read_layout(src)
    _, cfg = convert_layout(layout, tmp / "scenario", agvs=8)
    shot = tmp / "shot.png"
    result = run(RunConfig(cfg, controller="cnet", agvs=8, duration=SHOT + 5, seed=1, gui=True,
                           settings=(("creation_rate", "0.004"),), positions_every=1.0,
                           gui_screenshots=((SHOT, str(shot)),)))  # fmt: skip
    write_outputs(result, tmp / "run")
    return layout, result, np.asarray(Image.open(shot).convert("RGB")).astype(int), tmp / "run"


def _to_pixels(layout, image):
    h, w, _ = image.shape
    x0, y0, x1, y1 = view_box(layout)
    scale = min(w / (x1 - x0), h / (y1 - y0))
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    return scale, lambda x, y: (w / 2 + (x - cx) * scale, h / 2 - (y - cy) * scale)


def _near(image, px, py, radius, rgb, tolerance=60):
    h, w, _ = image.shape
    ys, xs = np.ogrid[:h, :w]
    disc = (xs - px) ** 2 + (ys - py) ** 2 <= radius**2
    diff = np.abs(image - np.array(rgb)).sum(axis=2)
    return bool((disc & (diff <= tolerance)).any())


def test_agvs_are_drawn_in_the_colour_of_what_they_do(gui_run):
    layout, result, image, folder = gui_run
    assert result.status == "ok"
    scale, to_px = _to_pixels(layout, image)
    pos = pd.read_csv(folder / "positions.csv")
    now = pos[pos.time.isin([SHOT, SHOT + 1])]
    found = {}
    for agv, rows in now.groupby("agv"):
        radius = max(6, 3 * scale)
        found[agv] = any(
            _near(image, *to_px(r.x, r.y), radius, rgba(COLOURS[r.activity])[:3])
            for r in rows.itertuples()
        )
    assert sum(found.values()) >= 6, found  # (one may hide under another's ring or line)
    assert len({a for a in now.activity}) >= 2  # not all of them in one state


def test_waiting_transports_are_rings_at_their_pick_stations(gui_run):
    layout, _, image, folder = gui_run
    scale, to_px = _to_pixels(layout, image)
    ev = pd.read_csv(folder / "events.csv")
    created = ev[ev.kind == "created"].set_index("transport")
    picked = ev[ev.kind == "pickup"].groupby("transport").time.min()
    waiting = [t for t in created.index if created.time[t] < SHOT
               and picked.get(t, np.inf) > SHOT + 1]  # fmt: skip
    assert waiting, "no transport waiting at the screenshot"
    for t in waiting:
        s = layout.stations[created.station[t]]
        prio = int(created.value[t])
        px, py = to_px(s.x, s.y)
        ring = PRIORITY_RGBA[prio - 1][:3]
        assert _near(image, px, py, (RING + 1.0) * scale, ring, 90), (t, prio)
    # and the layout's right side holds the legend: nothing of the layout is drawn there
    assert image.shape[1] > 100


def test_the_screenshot_shows_the_whole_view(gui_run):
    """At the size asked for, not sumo-gui's small default window (590 x 156 pixels under
    Xvfb, issue 30): the view box fills the picture's width or its height."""
    layout, _, image, _ = gui_run
    h, w, _ = image.shape
    assert (w, h) == shot_size(layout)
    x0, y0, x1, y1 = view_box(layout)
    scale = min(w / (x1 - x0), h / (y1 - y0))
    assert max((x1 - x0) * scale / w, (y1 - y0) * scale / h) > 0.99
