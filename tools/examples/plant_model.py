"""The demo openTCS plant model and the scenario converted from it.

``python tools/examples/plant_model.py`` (re)writes ``networks/plant.opentcs.xml`` (an openTCS plant
model, model version 7.0.0, valid against openTCS's ``model-7.0.0.xsd``), imports it as
``python -m agvsumo convert networks/plant.opentcs.xml -o scenarios --net-dir networks``
does (``networks/plant.xml``, ``networks/plant.net.xml``) and writes the scenario
``scenarios/plant.sumocfg`` with its routes and agvsumo settings. A test regenerates them
and compares the bytes.

The plant: a hall of 80 m x 50 m (all positions in mm, as openTCS keeps them), 73 points.

* A one-way main loop, counter-clockwise: the bottom row (y = 0) eastbound, the east column
  northbound, the top row (y = 40 m) westbound, the west column southbound; two one-way
  aisles across the hall, at x = 24 m northbound and x = 48 m southbound.
* Transfer locations (location types with ``Load cargo`` / ``Unload cargo``), each on a
  one-way siding beside the track (curved ``BEZIER`` paths, 0.5 m/s), so an AGV handling
  a load never blocks the track: five goods-in docks west of the west column (``Load
  cargo``), five goods-out docks east of the east column (``Unload cargo``), and ten rack
  locations along the aisles of the type ``Rack``, which allows both operations, each link
  allowing one: odd racks store (``Unload cargo``), even racks retrieve (``Load cargo``).
* Eight ``PARK_POSITION`` points on one-way sidings above the top row.
* Three recharge locations (``CHARGE``) on two-way dead-end spurs below the bottom row, also
  park positions; two spurs are one path with ``maxReverseVelocity`` > 0, the third a pair
  of opposite paths. Each spur is a ``SINGLE_VEHICLE_ONLY`` block.
* Eight vehicles (the default fleet size), 1 m/s forward, 0.4 m/s backward.
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys
from pathlib import Path

import numpy as np
from lxml import etree

from agvsumo.layout import read_layout
from agvsumo.layout.importers import load_any, write_import
from agvsumo.sumo.convert import convert_layout

ROOT = Path(__file__).resolve().parents[2]
MODEL = "plant.opentcs.xml"
VISUAL_SCALE = 50.0  # mm per drawing unit in the openTCS visual layout
MAIN_SPEED = 1000  # mm/s on the loop and the aisles
SIDING_SPEED = 500  # mm/s on the curved sidings of transfer and park points
SPUR_SPEED = 400  # mm/s both ways on the charging spurs
VEHICLES = 8
#: creation rate for the demo scenario (transports per second per empty pick location):
#: higher than the warehouse's, the plant having fewer pick locations (9 against 56): CNET
#: keeps the 8 AGVs 52-68% busy (5 seeds x 1 h), docs/import.md
CREATION_RATE = 0.003


class Plant:
    """Points, paths, locations and blocks of an openTCS model, in model order."""

    def __init__(self) -> None:
        self.points: dict[str, tuple[float, float, str]] = {}  # name -> (x mm, y mm, type)
        self.paths: list[dict] = []
        self.locations: list[tuple[str, str, float, float, str, str]] = []
        self.blocks: list[tuple[str, list[str]]] = []

    def point(self, name: str, x: float, y: float, park: bool = False) -> str:
        """A point at (x, y) in metres."""
        self.points[name] = (x * 1000, y * 1000, "PARK_POSITION" if park else "HALT_POSITION")
        return name

    def path(self, a: str, b: str, speed: int, reverse: int = 0, curve: bool = False) -> str:
        """A path from ``a`` to ``b``; ``curve``: a BEZIER that leaves ``a`` and reaches ``b``
        parallel to the x or y axis (a siding), with its arc length."""
        (ax, ay, _), (bx, by, _) = self.points[a][:3], self.points[b][:3]
        controls: list[tuple[float, float]] = []
        if curve:
            # the siding leaves and joins along the axis the two points differ most along
            along = np.array([1.0, 0.0]) if abs(bx - ax) >= abs(by - ay) else np.array([0, 1.0])
            p0, p3 = np.array([ax, ay]), np.array([bx, by])
            reach = float(np.dot(p3 - p0, along)) / 2
            p1, p2 = p0 + along * reach, p3 - along * reach
            u = np.linspace(0.0, 1.0, 2001)[:, None]
            curve_pts = (
                (1 - u) ** 3 * p0 + 3 * (1 - u) ** 2 * u * p1 + 3 * (1 - u) * u**2 * p2 + u**3 * p3
            )
            length = float(np.sum(np.hypot(*np.diff(curve_pts, axis=0).T)))
            controls = [tuple(p1), tuple(p2)]
        else:
            length = math.hypot(bx - ax, by - ay)
        name = f"{a} --- {b}"
        self.paths.append(
            {
                "name": name,
                "a": a,
                "b": b,
                "length": round(length),
                "speed": speed,
                "reverse": reverse,
                "controls": controls,
            }
        )
        return name

    def chain(self, names: list[str], speed: int = MAIN_SPEED) -> None:
        for a, b in itertools.pairwise(names):
            self.path(a, b, speed)

    def siding(self, a: str, point: str, b: str) -> None:
        """A one-way siding a -> point -> b beside the track a -> b."""
        self.path(a, point, SIDING_SPEED, curve=True)
        self.path(point, b, SIDING_SPEED, curve=True)

    def location(self, name: str, kind: str, point: str, dx: float, dy: float, op: str = ""):
        """A location of type ``kind`` (dx, dy) metres from ``point``, linked to it; ``op``
        restricts the link to one operation of the type."""
        x, y, _ = self.points[point]
        self.locations.append((name, kind, x + dx * 1000, y + dy * 1000, point, op))


LOCATION_TYPES = {
    "Goods-in": (["Load cargo"], "LOAD_TRANSFER_GENERIC"),
    "Goods-out": (["Unload cargo"], "LOAD_TRANSFER_GENERIC"),
    "Rack": (["Load cargo", "Unload cargo"], "LOAD_TRANSFER_ALT_1"),
    "Charger": (["CHARGE"], "RECHARGE_GENERIC"),
}


def plant() -> Plant:
    """The demo plant (see the module docstring)."""
    p = Plant()
    step, top_y, east_x = 6.0, 40.0, 72.0
    bottom = [p.point(f"B{j}", step * j, 0) for j in range(13)]
    east = [p.point(f"E{k}", east_x, 8.0 * k) for k in range(1, 5)]
    top = [p.point(f"T{j}", east_x - step * j, top_y) for j in range(13)]
    west = [p.point(f"W{k}", 0, top_y - 8.0 * k) for k in range(1, 5)]
    aisle_a = [p.point(f"A{k}", 24.0, 8.0 * k) for k in range(1, 5)]  # northbound
    aisle_c = [p.point(f"C{k}", 48.0, 8.0 * k) for k in range(4, 0, -1)]  # southbound
    # transfer, park and charging points, with their locations
    loop = bottom + east + top + west + [bottom[0]]
    a_run = [bottom[4], *aisle_a, top[8]]
    c_run = [top[4], *aisle_c, bottom[8]]
    for run, prefix in ((a_run, "RA"), (c_run, "RC")):
        x = p.points[run[0]][0] / 1000
        for k in range(len(run) - 1):
            ya, yb = p.points[run[k]][1] / 1000, p.points[run[k + 1]][1] / 1000
            side = 1.0 if k % 2 == 0 else -1.0  # racks alternately right and left
            rack = p.point(f"{prefix}{k + 1}", x + 3.0 * side, (ya + yb) / 2)
            op = "Unload cargo" if k % 2 == 0 else "Load cargo"  # odd racks store
            p.location(f"Rack {prefix[1]}{k + 1}", "Rack", rack, 1.5 * side, 0, op)
    west_run = [top[12], *west, bottom[0]]
    east_run = [bottom[12], *east, top[0]]
    for k in range(5):
        y_w = (p.points[west_run[k]][1] + p.points[west_run[k + 1]][1]) / 2000
        p.point(f"GI{k + 1}", -4.0, y_w)
        y_e = (p.points[east_run[k]][1] + p.points[east_run[k + 1]][1]) / 2000
        p.point(f"GO{k + 1}", east_x + 4.0, y_e)
    park_after = [0, 1, 2, 5, 6, 9, 10, 11]  # top row segments T_j -> T_j+1 with a park
    for n, j in enumerate(park_after, start=1):
        p.point(f"PK{n}", east_x - step * j - step / 2, top_y + 4.0, park=True)
    chargers = [2, 6, 10]  # bottom row points with a charging spur
    for n, j in enumerate(chargers, start=1):
        p.point(f"CH{n}", step * j, -6.0, park=True)

    # paths: the loop, the aisles, the sidings, the spurs
    p.chain(loop)
    p.chain(a_run)
    p.chain(c_run)
    for run, prefix in ((a_run, "RA"), (c_run, "RC")):
        for k in range(len(run) - 1):
            p.siding(run[k], f"{prefix}{k + 1}", run[k + 1])
    for k in range(5):
        p.siding(west_run[k], f"GI{k + 1}", west_run[k + 1])
        p.siding(east_run[k], f"GO{k + 1}", east_run[k + 1])
    for n, j in enumerate(park_after, start=1):
        p.siding(top[j], f"PK{n}", top[j + 1])
    spur_paths = []
    for n, j in enumerate(chargers, start=1):
        if n < len(chargers):  # one path, drivable backward too
            spur_paths.append([p.path(bottom[j], f"CH{n}", SPUR_SPEED, reverse=SPUR_SPEED)])
        else:  # a pair of opposite paths
            spur_paths.append(
                [p.path(bottom[j], f"CH{n}", SPUR_SPEED), p.path(f"CH{n}", bottom[j], SPUR_SPEED)]
            )

    for k in range(5):
        p.location(f"Goods-in {k + 1}", "Goods-in", f"GI{k + 1}", -1.5, 0)
        p.location(f"Goods-out {k + 1}", "Goods-out", f"GO{k + 1}", 1.5, 0)
    for n in range(1, len(chargers) + 1):
        p.location(f"Charger {n}", "Charger", f"CH{n}", 0, -1.0)
        p.blocks.append((f"Block charger {n}", [f"CH{n}", *spur_paths[n - 1], f"Charger {n}"]))
    return p


def _mm(value: float) -> str:
    return str(round(value))


def _drawing(x: float, y: float) -> dict[str, str]:
    """A control point in the visual layout's units (y grows downward there)."""
    return {"x": _mm(x / VISUAL_SCALE), "y": _mm(-y / VISUAL_SCALE)}


def model_xml(p: Plant, name: str = "plant") -> bytes:
    """The openTCS plant model (model version 7.0.0) of ``p``."""
    root = etree.Element("model", version="7.0.0", name=name)
    outgoing: dict[str, list[str]] = {}
    for path in p.paths:
        outgoing.setdefault(path["a"], []).append(path["name"])
    for pname, (x, y, kind) in p.points.items():
        el = etree.SubElement(
            root,
            "point",
            name=pname,
            positionX=_mm(x),
            positionY=_mm(y),
            positionZ="0",
            vehicleOrientationAngle="NaN",
            type=kind,
        )
        etree.SubElement(
            el,
            "maxVehicleBoundingBox",
            length="1000",
            width="1000",
            height="1000",
            referenceOffsetX="0",
            referenceOffsetY="0",
        )
        for path_name in outgoing.get(pname, []):
            etree.SubElement(el, "outgoingPath", name=path_name)
        etree.SubElement(el, "pointLayout", labelOffsetX="-10", labelOffsetY="-20", layerId="0")
    for path in p.paths:
        el = etree.SubElement(
            root,
            "path",
            name=path["name"],
            sourcePoint=path["a"],
            destinationPoint=path["b"],
            length=str(path["length"]),
            maxVelocity=str(path["speed"]),
            maxReverseVelocity=str(path["reverse"]),
            locked="false",
        )
        lay = etree.SubElement(
            el,
            "pathLayout",
            connectionType="BEZIER" if path["controls"] else "DIRECT",
            layerId="0",
        )
        for cx, cy in path["controls"]:
            etree.SubElement(lay, "controlPoint", _drawing(cx, cy))
    for n in range(1, VEHICLES + 1):
        el = etree.SubElement(
            root,
            "vehicle",
            name=f"Vehicle-{n:02d}",
            energyLevelCritical="15",
            energyLevelGood="60",
            energyLevelFullyRecharged="95",
            energyLevelSufficientlyRecharged="50",
            maxVelocity=str(MAIN_SPEED),
            maxReverseVelocity=str(SPUR_SPEED),
        )
        etree.SubElement(
            el,
            "boundingBox",
            length="1000",
            width="800",
            height="500",
            referenceOffsetX="0",
            referenceOffsetY="0",
        )
        etree.SubElement(el, "vehicleLayout", color="#FF9900")
    for tname, (ops, symbol) in LOCATION_TYPES.items():
        el = etree.SubElement(root, "locationType", name=tname)
        for op in ops:
            etree.SubElement(el, "allowedOperation", name=op)
        etree.SubElement(el, "locationTypeLayout", locationRepresentation=symbol)
    for lname, kind, x, y, point, op in p.locations:
        el = etree.SubElement(
            root,
            "location",
            name=lname,
            positionX=_mm(x),
            positionY=_mm(y),
            positionZ="0",
            locked="false",
            type=kind,
        )
        link = etree.SubElement(el, "link", point=point)
        if op:
            etree.SubElement(link, "allowedOperation", name=op)
        etree.SubElement(
            el,
            "locationLayout",
            labelOffsetX="-10",
            labelOffsetY="-20",
            locationRepresentation="DEFAULT",
            layerId="0",
        )
    for bname, members in p.blocks:
        el = etree.SubElement(root, "block", name=bname, type="SINGLE_VEHICLE_ONLY")
        for member in members:
            etree.SubElement(el, "member", name=member)
        etree.SubElement(el, "blockLayout", color="#33CC00")
    vis = etree.SubElement(
        root, "visualLayout", name="VLayout", scaleX=f"{VISUAL_SCALE}", scaleY=f"{VISUAL_SCALE}"
    )
    etree.SubElement(
        vis, "layer", id="0", ordinal="0", visible="true", name="Default layer", groupId="0"
    )
    etree.SubElement(vis, "layerGroup", id="0", name="Default layer group", visible="true")
    return etree.tostring(
        root, xml_declaration=True, encoding="UTF-8", standalone=True, pretty_print=True
    )


def write_plant(root: Path = ROOT) -> list[Path]:
    """Write the model, its imported layout and network, and the scenario under ``root``."""
    nets, scen = root / "networks", root / "scenarios"
    nets.mkdir(parents=True, exist_ok=True)
    model = nets / MODEL
    model.write_bytes(model_xml(plant()))
    # as `python -m agvsumo convert networks/plant.opentcs.xml -o scenarios --net-dir networks`
    result = load_any(model)
    layout = read_layout(write_import(result, nets / f"{result.layout.name}.xml"))
    net, cfg = convert_layout(layout, scen, nets, result.agvs, result.settings)
    settings = scen / f"{layout.name}.agvsumo.toml"
    with settings.open("a") as fh:
        fh.write(f"creation_rate = {CREATION_RATE}  # written by tools/examples/plant_model.py\n")
    rou, stops = scen / f"{layout.name}.rou.xml", scen / f"{layout.name}.stops.add.xml"
    return [model, Path(layout.source), net, cfg, rou, stops, settings]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=ROOT, help="project folder to write into")
    args = parser.parse_args(argv)
    for path in write_plant(args.root):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
