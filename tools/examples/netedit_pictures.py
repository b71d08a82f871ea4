"""The example and the pictures of docs/netedit.md: a small shop floor as netedit saves it,
opened in netedit under Xvfb and photographed in the modes the steps use.

    python tools/examples/netedit_pictures.py [--out docs/netedit]

Needs ``Xvfb`` and ``xdotool`` (Debian: ``apt-get install xvfb xdotool``): the pictures
are netedit's own window, switched between modes with its keyboard shortcuts and clicked
on the elements whose attributes a step sets. The example files are written first, with
netconvert from the plain nodes and edges a person draws (netedit writes the same net);
``tests/sumo/test_netedit_example.py`` imports and runs them.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import sumo
from PIL import Image, ImageGrab
from scipy import ndimage

from agvsumo.layout.importers import load_any
from agvsumo.sumo.convert import SUMO_VERSION
from agvsumo.viz.draw import draw_layout

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sumo.SUMO_HOME) / "bin"
SCREEN = (1440, 1000)

# station -> (x, y): a one-way ring A-B-C-D, a one-track spur B-E driven both ways (SUMO
# agv.bidirectional edges) and a two-track spur D-F (two opposite edges without bidi)
NODES = {"A": (0, 0), "B": (30, 0), "C": (30, 20), "D": (0, 20), "E": (50, 0), "F": (-15, 20)}
EDGES = [("A", "B", ""), ("B", "C", ""), ("C", "D", ""), ("D", "A", ""),
         ("B", "E", "bidi"), ("E", "B", "bidi"), ("D", "F", ""), ("F", "D", "")]  # fmt: skip
STOPS = """<additional>
    <containerStop id="pickE" lane="BE_0" startPos="14" endPos="19" lines="pick"/>
    <containerStop id="dropD" lane="CD_0" startPos="24" endPos="29">
        <param key="agv.type" value="drop"/>
    </containerStop>
    <parkingArea id="parkA" lane="DA_0" startPos="14" endPos="19" roadsideCapacity="1"/>
    <chargingStation id="chargeF" lane="DF_0" startPos="9" endPos="14" power="3000"/>
</additional>
"""
CONFIG = """<configuration>
    <input>
        <net-file value="shop.net.xml"/>
        <additional-files value="shop.stops.add.xml"/>
    </input>
</configuration>
"""
JUNCTION_PARAM = ("C", "agv.type", "pick drop")
HEADER = ("<!-- the shop of docs/netedit.md, written by tools/examples/netedit_pictures.py "
          f"with netconvert {SUMO_VERSION} from its plain nodes and edges -->")  # fmt: skip


def write_example(out: Path) -> Path:
    """shop.net.xml, shop.stops.add.xml and shop.sumocfg in ``out``; the configuration."""
    out.mkdir(parents=True, exist_ok=True)
    plain = out / "plain"
    plain.mkdir(exist_ok=True)
    (plain / "shop.nod.xml").write_text(_nodes())
    (plain / "shop.edg.xml").write_text(_edges())
    subprocess.run([str(BIN / "netconvert"), "-n", str(plain / "shop.nod.xml"), "-e",
                    str(plain / "shop.edg.xml"), "--no-internal-links",
                    "--default.junctions.radius", "0.5", "--junctions.corner-detail", "0",
                    "--offset.disable-normalization", "--no-turnarounds.geometry", "false",
                    "-o", str(out / "shop.net.xml")],
                   check=True, capture_output=True)  # fmt: skip
    shutil.rmtree(plain)
    net = out / "shop.net.xml"  # netconvert's header names the paths and the hour: not kept
    net.write_text(re.sub(r"<!-- generated on .*?-->", HEADER, net.read_text(), count=1,
                          flags=re.S))  # fmt: skip
    (out / "shop.stops.add.xml").write_text(STOPS)
    (out / "shop.sumocfg").write_text(CONFIG)
    return out / "shop.sumocfg"


def _nodes() -> str:
    station, key, value = JUNCTION_PARAM
    rows = []
    for name, (x, y) in NODES.items():
        param = f'<param key="{key}" value="{value}"/>' if name == station else ""
        rows.append(f'    <node id="{name}" x="{x}" y="{y}">{param}</node>')
    return "<nodes>\n" + "\n".join(rows) + "\n</nodes>\n"


def _edges() -> str:
    rows = []
    for a, b, kind in EDGES:
        # one track both ways: the agv.bidirectional parameter on both edges, which netedit
        # keeps (its isBidi box is greyed out on such edges in 1.28), on one line by
        # spreadType center
        one_track = kind == "bidi"
        rows.append(f'    <edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="1" width="1"'
                    + (' spreadType="center">' if one_track else "/>")
                    + ('<param key="agv.bidirectional" value="true"/></edge>' if one_track
                       else ""))  # fmt: skip
    return "<edges>\n" + "\n".join(rows) + "\n</edges>\n"


class Netedit:
    """netedit on a display of its own, photographed and driven through xdotool."""

    def __init__(self, display: int, args: list[str], cwd: Path):
        self.env = {"DISPLAY": f":{display}", "PATH": "/usr/bin:/bin"}
        self.display = display
        self.proc = subprocess.Popen(
            [str(BIN / "netedit"), *args, "--window-size", f"{SCREEN[0]},{SCREEN[1]}",
             "--window-pos", "0,0"], env=self.env, cwd=cwd, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)  # fmt: skip
        time.sleep(6)  # it draws its window and the net
        self.px = None

    def key(self, *keys: str) -> None:
        subprocess.run(["xdotool", "key", *keys], env=self.env, check=True)
        time.sleep(1.5)

    def click(self, px: tuple[int, int] | None) -> None:
        """A left click at the screen pixel ``px``, or (None) the pointer moved off the
        panels only."""
        # moved there in two motions first: a FOX popup takes clicks once it saw the pointer
        where = ["mousemove", str(px[0] + 2), str(px[1]), "sleep", "0.5", "mousemove",
                 str(px[0]), str(px[1]), "sleep", "0.5", "click", "1"] if px else [
            "mousemove", "1300", "850"]  # fmt: skip
        subprocess.run(["xdotool", *where], env=self.env, check=True)
        time.sleep(1.5)

    def grab(self) -> Image.Image:
        return ImageGrab.grab(xdisplay=f":{self.display}")

    def calibrate(self) -> None:
        """Screen pixels per metre and the origin, from where netedit draws the junctions
        (red discs; their bounding boxes, as stops may cover part of a disc)."""
        image = np.asarray(self.grab().convert("RGB")).astype(int)
        red = (image[..., 0] > 180) & (image[..., 1] < 40) & (image[..., 2] < 40)
        red[:, :230] = red[:70, :] = False  # not the toolbars' icons
        boxes = ndimage.find_objects(ndimage.label(red)[0])
        cx = np.array([(b[1].start + b[1].stop) / 2 for b in boxes if _big(b)])
        cy = np.array([(b[0].start + b[0].stop) / 2 for b in boxes if _big(b)])
        xw = [x for x, _ in NODES.values()]
        yw = [y for _, y in NODES.values()]
        scale = (cx.max() - cx.min()) / (max(xw) - min(xw))
        self.px = (scale, cx.min() - min(xw) * scale, cy.min() + max(yw) * scale)

    def to_screen(self, xy: tuple[float, float]) -> tuple[int, int]:
        scale, x0, y0 = self.px
        return round(x0 + xy[0] * scale), round(y0 - xy[1] * scale)

    def close(self) -> None:
        self.proc.kill()
        self.proc.wait(10)


def _big(box) -> bool:
    return box[0].stop - box[0].start > 20 and box[1].stop - box[1].start > 20


def pictures(cfg: Path, out: Path, display: int) -> list[Path]:
    written = []
    steps = {
        "1-edges": [("key", "e")],  # edge mode: the template of the next edges
        "2-one-track": [("key", "i"), ("at", (40, 0))],  # the spur's edge, its parameter
        "3-junction": [("key", "i"), ("at", NODES["C"])],  # a junction's agv.type parameter
        "4-stop": [("key", "i"), ("at", (46.5, -2.0))],  # the container stop's lines
        # additional mode, containerStop chosen in its list (screen pixels of that list)
        "5-additional": [("key", "a"), ("px", (190, 142)), ("px", (84, 247))],
    }
    for name, actions in steps.items():  # a netedit each: a click then selects for sure
        app = Netedit(display, ["-s", "shop.net.xml", "-a", "shop.stops.add.xml"], cfg.parent)
        try:
            app.calibrate()
            for action, arg in actions:
                if action == "key":
                    app.key(arg)
                    app.click(None)
                else:
                    app.click(arg if action == "px" else app.to_screen(arg))
            app.click(None)  # FOX redraws the side panel when the pointer moves
            path = out / f"netedit-{name}.png"
            app.grab().convert("RGB").save(path, optimize=True)
            written.append(path)
        finally:
            app.close()
    return written


def _xvfb() -> tuple[subprocess.Popen, int]:
    for n in range(90, 200):
        if not Path(f"/tmp/.X11-unix/X{n}").exists():
            screen = f"{SCREEN[0]}x{SCREEN[1]}x24"
            quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
            proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", screen, "-nolisten", "tcp"],
                                    **quiet)  # fmt: skip
            time.sleep(1)
            return proc, n
    sys.exit("no free X display between :90 and :199")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "netedit")
    args = ap.parse_args()
    for tool in ("Xvfb", "xdotool"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} is not installed (apt-get install xvfb xdotool)")
    cfg = write_example(args.out)
    print(f"wrote {draw_layout(load_any(cfg).layout, args.out / 'shop-layout.png')}")
    xvfb, display = _xvfb()
    try:
        for path in pictures(cfg, args.out, display):
            print(f"wrote {path}")
    finally:
        xvfb.terminate()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
