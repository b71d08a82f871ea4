"""Scenarios: a SUMO configuration plus agvsumo's own settings beside it.

A scenario ``NAME.sumocfg`` stays a plain SUMO configuration (``sumo -c NAME.sumocfg``
loads and runs it: the AGVs of the default fleet stand at their start stations). What SUMO
has no place for lives in ``NAME.agvsumo.toml`` in the same folder, the one documented place
for agvsumo's settings of that scenario:

.. code-block:: toml

    layout = "../networks/warehouse.xml"   # the layout the network was converted from

    [fleet]
    agvs = 14                               # fleet size; --agvs overrides it
    start = ["k1", "k2", ...]               # start stations, used in this order

    [settings]                              # any --set name: creation_rate, dwell, ...
    creation_rate = 0.00035

    [battery]                               # batteries on, with these battery_* settings
    capacity_kwh = 1.0                      # (battery_capacity_kwh: agvsumo.world.battery)

Paths are relative to the settings file. Command-line options override these values.
An AGV "at a station" stands with its front at the end of a segment into that station,
held by a stop (see ``shared/SUMO-NOTES.md``: a vehicle at the end of its route vanishes).
"""

from __future__ import annotations

import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

from lxml import etree

from agvsumo.errors import ScenarioError
from agvsumo.files import make_dir, write_atomically
from agvsumo.layout import Layout, edge_id, read_layout
from agvsumo.layout.topology import Topology

SETTINGS_SUFFIX = ".agvsumo.toml"
STEP_LENGTH = 1.0  # s: one simulation step, the report's "time step"
DEFAULT_END = 3600  # s: how long plain ``sumo -c`` runs the scenario
HOLD_DURATION = 1e9  # s: a stop that never ends on its own

#: The AGV as SUMO drives it (SUMO-NOTES: no driver imperfection, short, slow, gentle).
AGV_VTYPE = {
    "id": "agv",
    "length": "1.0",
    "width": "0.8",
    "minGap": "0.5",
    "accel": "1.0",
    "decel": "1.0",
    "emergencyDecel": "2.0",
    "maxSpeed": "1.0",
    "sigma": "0",
    "speedDev": "0",
    "guiShape": "truck",
}


def start_stations(
    layout: Layout, n: int, given: tuple[str, ...] = (), topology: Topology | None = None
) -> list[str]:
    """``given``, then start stations by the default rule, ``n`` in all: park stations,
    then plain stations, then charge, drop and pick stations, each group in file order,
    never two in a zone that holds one AGV (a dead-end region, a one-track chain, a
    single-vehicle block: :mod:`agvsumo.layout.topology`).

    Stations where AGVs do work come last so a fresh fleet blocks as little as possible.
    """
    topology = topology or Topology(layout)
    topology.check_capacity(n)

    def rank(sid: str) -> int:
        st = layout.stations[sid]
        if st.is_park:
            return 0
        if not st.types:
            return 1
        if st.is_charge:
            return 2
        return 3 if st.is_drop and not st.is_pick else 4

    ids = list(layout.stations)
    ranked = sorted(ids, key=lambda s: (rank(s), ids.index(s)))
    chosen = topology.start_stations(ranked, n, given)
    if len(chosen) < n:  # not reached within the capacity; a guard for given stations
        raise ScenarioError(f"{n} AGVs do not fit on the stations of {layout.name!r}",
                            layout.source)  # fmt: skip
    return chosen


def arrival(layout: Layout, station: str) -> tuple[str, float]:
    """The edge an AGV standing on ``station`` occupies (the first segment into it), and
    its length: the AGV's front is at the end of that edge."""
    pred = next(iter(layout.graph.predecessors(station)))
    return edge_id(pred, station), layout.graph.edges[pred, station]["length"]


def routes_xml(layout: Layout, starts: list[str]) -> bytes:
    """The AGV vehicle type and one held vehicle per start station."""
    root = etree.Element("routes")
    etree.SubElement(root, "vType", AGV_VTYPE)
    for i, sid in enumerate(starts):
        edge, length = arrival(layout, sid)
        veh = etree.SubElement(
            root,
            "vehicle",
            id=f"agv{i}",
            type="agv",
            depart="0",
            departPos=f"{length:.4f}",
            departSpeed="0",
        )
        etree.SubElement(veh, "route", edges=edge)
        etree.SubElement(
            veh, "stop", lane=f"{edge}_0", endPos=f"{length:.4f}", duration=f"{HOLD_DURATION:g}"
        )
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def stops_xml(layout: Layout) -> bytes:
    """The stations as SUMO additionals, so that netedit and sumo-gui show them and an
    import reads their types back (:mod:`agvsumo.layout.importers.sumonet`): a container stop for
    a pick or drop location, a parking area for a park station, a charging station for a
    charge station, each on the last metre of a lane into the station (the first segment
    direction into it). SUMO's own vehicles ignore them: the fleet stops at hold stops."""
    root = etree.Element("additional")
    kinds = (("containerStop", ("pick", "drop")), ("parkingArea", ("park",)),
             ("chargingStation", ("charge",)))  # fmt: skip
    for st in layout:
        u = next(iter(layout.graph.predecessors(st.id)))
        lane, length = f"{edge_id(u, st.id)}_0", layout.graph.edges[u, st.id]["segment"].length
        span = {"startPos": f"{max(0.0, length - 1.0):.4f}", "endPos": f"{length:.4f}"}
        for tag, types in kinds:
            mine = sorted(set(types) & st.types)
            if mine:
                el = etree.SubElement(root, tag, id=f"{tag}:{st.id}", lane=lane, **span)
                etree.SubElement(el, "param", key="agv.type", value=" ".join(mine))
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def sumocfg_xml(net_file: str, route_file: str, additional: str | None = None) -> bytes:
    """A SUMO configuration with the options an AGV fleet needs (SUMO-NOTES)."""
    root = etree.Element("configuration")
    inputs = {"net-file": net_file, "route-files": route_file}
    if additional:
        inputs["additional-files"] = additional
    sections = {
        "input": inputs,
        "time": {"begin": "0", "end": str(DEFAULT_END), "step-length": f"{STEP_LENGTH:g}"},
        "processing": {
            "time-to-teleport": "-1",  # an AGV that cannot move is a deadlock, never a jump
            "collision.action": "warn",
            "collision.check-junctions": "true",
        },
        "report": {"no-step-log": "true"},
    }
    for section, options in sections.items():
        el = etree.SubElement(root, section)
        for key, value in options.items():
            etree.SubElement(el, key, value=value)
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def settings_toml(layout_ref: str, starts: list[str], scenario: str,
                  settings: Mapping[str, float] = MappingProxyType({})) -> str:  # fmt: skip
    """The scenario's ``.agvsumo.toml``; ``settings``: run settings an import gave (each
    with where it came from: the openTCS energy levels)."""
    quoted = ", ".join(f'"{s}"' for s in starts)
    given = "".join(f"{k} = {v!r}  # from the imported model\n" for k, v in settings.items())
    return (
        f"# agvsumo settings of the scenario {scenario}.sumocfg beside this file.\n"
        "# `python -m agvsumo run` reads them; command-line options override them.\n"
        "# Paths are relative to this file.\n\n"
        f'layout = "{layout_ref}"  # the layout the network was converted from\n\n'
        "[fleet]\n"
        f"agvs = {len(starts)}  # fleet size (--agvs)\n"
        "# Start stations, used in this order; a larger fleet continues with the default\n"
        "# rule (parks, plain stations, then charge, drop and pick stations).\n"
        f"start = [{quoted}]\n\n"
        "[settings]\n"
        "# Any `--set` name, e.g. creation_rate = 0.00035 or dwell = 10.0;\n"
        "# `python -m agvsumo run SCENARIO --set no_such=1` lists the known names.\n" + given
    )


def _write(path: Path, data: bytes | str) -> None:
    """Replace ``path`` atomically: a failed write never leaves half a file."""
    data = data.encode() if isinstance(data, str) else data
    write_atomically(path, lambda tmp: tmp.write_bytes(data))


def write_scenario(
    layout: Layout,
    layout_path: Path,
    net_path: Path,
    out_dir: Path,
    agvs: int,
    topology: Topology | None = None,
    settings: Mapping[str, float] = MappingProxyType({}),
) -> Path:
    """Write ``NAME.rou.xml``, ``NAME.stops.add.xml``, ``NAME.sumocfg`` and
    ``NAME.agvsumo.toml`` into ``out_dir``."""
    starts = start_stations(layout, agvs, topology=topology)
    make_dir(out_dir)
    rel = lambda p: Path(os.path.relpath(Path(p).resolve(), out_dir.resolve())).as_posix()  # noqa: E731
    name = layout.name
    _write(out_dir / f"{name}.rou.xml", routes_xml(layout, starts))
    _write(out_dir / f"{name}{SETTINGS_SUFFIX}", settings_toml(rel(layout_path), starts, name,
                                                                settings))  # fmt: skip
    _write(out_dir / f"{name}.stops.add.xml", stops_xml(layout))
    cfg = out_dir / f"{name}.sumocfg"
    _write(cfg, sumocfg_xml(rel(net_path), f"{name}.rou.xml", f"{name}.stops.add.xml"))
    return cfg


class FileSettings(dict):
    """Settings read from a file; ``source`` names it in the errors about them."""

    def __init__(self, items: dict, source: str):
        super().__init__(items)
        self.source = source


def _check_battery_keys(table: dict, where: str) -> None:
    """A ``[battery]`` table's keys are the battery settings without ``battery_``."""
    from agvsumo.world.battery import battery_params

    short = sorted(k.removeprefix("battery_") for k in battery_params() if k != "battery")
    for key in table:
        if key.startswith("battery_") and key.removeprefix("battery_") in short:
            raise ScenarioError(f"[battery] {key}: inside [battery] write "
                                f"{key.removeprefix('battery_')} ({key} is its name for "
                                "--set and [settings])", where)  # fmt: skip
        if key not in short:
            raise ScenarioError(f"[battery] unknown key {key!r} (known: {', '.join(short)})",
                                where)  # fmt: skip


@dataclass(frozen=True)
class Scenario:
    """A loaded scenario: its files, its layout and its agvsumo settings."""

    sumocfg: Path
    net: Path
    layout: Layout
    agvs: int
    start: tuple[str, ...]
    settings: dict

    def run_settings(self) -> FileSettings:
        """The scenario's settings: its ``[settings]``, and a ``[battery]`` table as
        ``battery = true`` with each of its keys as a ``battery_`` setting; the settings
        file named, for the errors about them."""
        out = dict(self.settings.get("settings", {}))
        where = str(self.sumocfg.with_name(
            self.sumocfg.name.removesuffix(".sumocfg") + SETTINGS_SUFFIX))  # fmt: skip
        table = self.settings.get("battery")
        if isinstance(table, dict):
            _check_battery_keys(table, where)
            out["battery"] = True
            out.update((f"battery_{k}", v) for k, v in table.items())
        return FileSettings(out, where)

    def starts(self, n: int, topology: Topology | None = None) -> list[str]:
        """Start stations for ``n`` AGVs: the listed ones first, then the default rule."""
        return start_stations(self.layout, n, self.start, topology)


def load_scenario(sumocfg: str | Path) -> Scenario:
    """Read a ``.sumocfg``, its settings file and the layout they name."""
    cfg = Path(sumocfg)
    if not cfg.is_file():
        raise ScenarioError("no such scenario file", str(cfg))
    try:
        root = etree.parse(str(cfg)).getroot()
    except etree.XMLSyntaxError as exc:
        raise ScenarioError(f"not well-formed XML: {exc.msg}", str(cfg), exc.lineno) from None
    net_el = root.find("input/net-file")
    if net_el is None or not net_el.get("value"):
        raise ScenarioError("the configuration names no net-file", str(cfg))
    net = cfg.parent / net_el.get("value")
    settings_path = cfg.with_name(cfg.name.removesuffix(".sumocfg") + SETTINGS_SUFFIX)
    if not settings_path.is_file():
        raise ScenarioError(
            f"no agvsumo settings beside it (expected {settings_path.name})", str(cfg)
        )
    try:
        settings = tomllib.loads(settings_path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"not valid TOML: {exc}", str(settings_path)) from None
    if "layout" not in settings:
        raise ScenarioError("names no layout", str(settings_path))
    layout = read_layout(os.path.normpath(settings_path.parent / settings["layout"]))
    fleet = settings.get("fleet", {})
    start = tuple(fleet.get("start", ()))
    for sid in start:
        if sid not in layout.stations:
            raise ScenarioError(f"start station {sid!r} is not in the layout", str(settings_path))
    agvs = fleet.get("agvs", len(start))
    if not isinstance(agvs, int) or agvs < 1:
        raise ScenarioError(f"fleet.agvs={agvs!r} must be a positive integer", str(settings_path))
    return Scenario(cfg, net, layout, agvs, start, settings)


def read_settings_file(path: str | Path) -> tuple[tuple[str, str], ...]:
    """The ``[settings]`` table of a TOML file (one ``tune`` wrote, say) as ``--set`` pairs;
    the run checks the names and values as it checks ``--set``."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError("no such settings file", str(path))
    try:
        table = tomllib.loads(path.read_text()).get("settings")
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"not valid TOML: {exc}", str(path)) from None
    if not isinstance(table, dict):
        raise ScenarioError("has no [settings] table", str(path))
    for k, v in table.items():
        if isinstance(v, dict | list):
            raise ScenarioError(f"settings.{k} = {v!r}: expected one value", str(path))
    return tuple((k, setting_text(v)) for k, v in table.items())


def setting_text(value) -> str:
    """A TOML value as ``--set`` writes it: floats exactly (``repr``), the rest as text."""
    return repr(value) if isinstance(value, float) else str(value)
