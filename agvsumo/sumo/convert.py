"""Layout -> SUMO network, with netconvert from the ``eclipse-sumo`` wheel.

The network follows three rules, and :func:`check_network` proves each of them on the
written file (the conversion fails loudly otherwise):

* station id = junction id; each direction of a segment is one single-lane edge whose id is
  :func:`agvsumo.layout.edge_id` (``from__to``);
* every lane is as long as its segment (within :data:`LENGTH_TOLERANCE`) and the network has
  no internal (junction) lanes, so a route is driven in exactly the sum of its segment
  lengths: junctions add no length;
* every turn the layout allows (any segment into a station followed by any segment out of
  it, U-turns on bidirectional segments and at dead ends included) is a SUMO connection.

See ``shared/SUMO-NOTES.md`` for why each netconvert option below is needed.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path
from types import MappingProxyType

import sumo
import sumolib
from lxml import etree

from agvsumo.errors import ConversionError
from agvsumo.files import make_dir, write_atomically
from agvsumo.layout import Layout, edge_id, read_layout
from agvsumo.layout.topology import Topology
from agvsumo.sumo.scenario import write_scenario

SUMO_VERSION = metadata.version("eclipse-sumo")
LENGTH_TOLERANCE = 0.01  # m
LANE_WIDTH = 1.0  # m: drawing only, AGV tracks are lines
#: Edge speed where a segment sets no limit: above any AGV's top speed, so the vehicle type
#: decides.
DEFAULT_EDGE_SPEED = 5.0  # m/s

NETCONVERT_OPTIONS = (
    "--no-internal-links",  # junctions add no length (and no internal lanes to track)
    "--no-turnarounds.geometry",
    "false",  # U-turns where two bidi segments meet straight
    "--offset.disable-normalization",  # keep the layout's coordinates
    "--junctions.corner-detail",
    "0",
    "--default.junctions.radius",
    "0",
    "--junctions.limit-turn-speed",
    "-1",
    "--precision",
    "4",
    "--default.lanewidth",
    str(LANE_WIDTH),
    "--no-warnings",
)


def netconvert_binary() -> Path:
    """The netconvert of the installed eclipse-sumo wheel (never one from PATH)."""
    return Path(sumo.SUMO_HOME) / "bin" / "netconvert"


def _fmt(value: float) -> str:
    return f"{value:.4f}"


def plain_xml(layout: Layout) -> tuple[bytes, bytes, bytes]:
    """The plain nodes, edges and connections files netconvert reads."""
    nodes = etree.Element("nodes")
    for st in layout:
        node = etree.SubElement(nodes, "node", id=st.id, x=_fmt(st.x), y=_fmt(st.y))
        if st.types:  # for import back (agvsumo.layout.importers.sumonet); SUMO ignores params
            etree.SubElement(node, "param", key="agv.type", value=" ".join(sorted(st.types)))
    edges = etree.Element("edges")
    for u, v, seg in layout.directions():
        edge = etree.SubElement(
            edges,
            "edge",
            id=edge_id(u, v),
            to=v,
            numLanes="1",
            speed=_fmt(seg.speed if seg.speed is not None else DEFAULT_EDGE_SPEED),
            length=_fmt(seg.length),
            spreadType="center",  # both directions of a bidi segment on its one centre line
            attrib={"from": u},
        )
        if seg.bidirectional:
            etree.SubElement(edge, "param", key="agv.bidirectional", value="true")
    cons = etree.Element("connections")
    for sid in layout.stations:
        for u in layout.graph.predecessors(sid):
            for w in layout.graph.successors(sid):
                etree.SubElement(
                    cons,
                    "connection",
                    to=edge_id(sid, w),
                    fromLane="0",
                    toLane="0",
                    attrib={"from": edge_id(u, sid)},
                )
    return tuple(etree.tostring(x, pretty_print=True) for x in (nodes, edges, cons))


_HEADER = re.compile(rb"<!-- generated on .*?-->\s*", re.DOTALL)


def build_net(layout: Layout, net_path: str | Path) -> Path:
    """Convert ``layout`` into ``net_path`` with netconvert and check the result.

    The file is replaced only once the new network has passed :func:`check_network`.
    netconvert's header (a timestamp and temporary paths) is replaced by a fixed one, so
    the same layout always gives the same bytes.
    """
    net_path = Path(net_path)
    with tempfile.TemporaryDirectory(prefix="agvsumo-") as tmp:
        tmpdir = Path(tmp)
        files = []
        for name, data in zip(("nod", "edg", "con"), plain_xml(layout), strict=True):
            path = tmpdir / f"{layout.name}.{name}.xml"
            path.write_bytes(data)
            files.append(path)
        out = tmpdir / "out.net.xml"
        cmd = [
            str(netconvert_binary()),
            "--node-files",
            str(files[0]),
            "--edge-files",
            str(files[1]),
            "--connection-files",
            str(files[2]),
            "--output-file",
            str(out),
            *NETCONVERT_OPTIONS,
        ]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise ConversionError(f"netconvert could not run: {exc}") from None
        if proc.returncode != 0 or not out.exists():
            raise ConversionError(f"netconvert failed on {layout.name!r}: {_first_error(proc)}")
        header = (
            f"<!-- generated by agvsumo from the layout {layout.name!r} with netconvert "
            f"{SUMO_VERSION}; do not edit, convert the layout again -->\n"
        ).encode()
        data = _HEADER.sub(header, out.read_bytes(), count=1)
        out.write_bytes(data)
        check_network(layout, out)
        make_dir(net_path.parent)
        write_atomically(net_path, lambda tmp: tmp.write_bytes(data))
    return net_path


def _first_error(proc: subprocess.CompletedProcess) -> str:
    for line in (proc.stderr + proc.stdout).splitlines():
        if line.startswith("Error:"):
            return line.removeprefix("Error:").strip()
    tail = (proc.stderr or proc.stdout).strip().splitlines()
    return tail[-1] if tail else f"exit code {proc.returncode}"


def check_network(layout: Layout, net_path: str | Path) -> None:
    """Raise :class:`ConversionError` unless the network keeps every guarantee above."""
    name = Path(net_path).name
    net = sumolib.net.readNet(str(net_path), withInternal=True, withConnections=True)

    def fail(msg: str) -> None:
        raise ConversionError(f"{name}: {msg}")

    junctions = {n.getID() for n in net.getNodes()}
    if junctions != set(layout.stations):
        missing = sorted(set(layout.stations) - junctions)
        extra = sorted(junctions - set(layout.stations))
        fail(f"junctions differ from stations (missing {missing[:5]}, extra {extra[:5]})")
    expected = {edge_id(u, v): (u, v, seg) for u, v, seg in layout.directions()}
    edges = {e.getID(): e for e in net.getEdges(withInternal=True)}
    internal = [eid for eid, e in edges.items() if e.getFunction() == "internal"]
    if internal:
        fail(f"internal lanes would add length at junctions: {internal[:5]}")
    if set(edges) != set(expected):
        fail(f"edges differ from segment directions: {sorted(set(edges) ^ set(expected))[:5]}")
    for eid, (u, v, seg) in expected.items():
        edge = edges[eid]
        if edge.getFromNode().getID() != u or edge.getToNode().getID() != v:
            fail(f"edge {eid} does not run from {u} to {v}")
        lanes = edge.getLanes()
        if len(lanes) != 1:
            fail(f"edge {eid} has {len(lanes)} lanes, expected 1")
        if abs(lanes[0].getLength() - seg.length) > LENGTH_TOLERANCE:
            fail(f"lane {eid}_0 is {lanes[0].getLength():.4f} m long, the segment {seg.length} m")
    for sid in layout.stations:
        for u in layout.graph.predecessors(sid):
            outgoing = edges[edge_id(u, sid)].getOutgoing()
            for w in layout.graph.successors(sid):
                if edges[edge_id(sid, w)] not in outgoing:
                    fail(f"no connection {edge_id(u, sid)} -> {edge_id(sid, w)} at station {sid}")


DEFAULT_AGVS = 14  # the report's default fleet (6.2.2)


def default_fleet_size(layout: Layout, topology: Topology | None = None) -> int:
    """14 AGVs, or one for every two stations on a layout too small for that, never more
    than the traffic rules' capacity (:mod:`agvsumo.layout.topology`)."""
    capacity = (topology or Topology(layout)).capacity
    return min(DEFAULT_AGVS, max(1, len(layout.stations) // 2), capacity)


def convert_import(result, layout_path: Path, out_dir: str | Path,
                   net_dir: str | Path | None = None, agvs: int | None = None):  # fmt: skip
    """Convert an import (:class:`~agvsumo.layout.importers.ImportResult`): a layout imported from
    another format is written to ``layout_path`` first, for the scenario to name it.
    ``agvs`` defaults to the fleet the source suggests. Returns ``(layout, net, cfg)``."""
    from agvsumo.layout.importers import write_import

    layout = result.layout
    if result.imported:
        make_dir(layout_path.parent)
        layout = read_layout(write_import(result, layout_path))
    agvs = agvs if agvs is not None else result.agvs
    net, cfg = convert_layout(layout, out_dir, net_dir, agvs, result.settings)
    return layout, net, cfg


def convert_layout(
    layout: Layout,
    out_dir: str | Path,
    net_dir: str | Path | None = None,
    agvs: int | None = None,
    settings: Mapping[str, float] = MappingProxyType({}),
) -> tuple[Path, Path]:
    """Write ``NET_DIR/NAME.net.xml`` and the scenario ``OUT_DIR/NAME.sumocfg`` (with its
    routes and agvsumo settings); ``net_dir`` defaults to ``out_dir``.

    Returns the paths of the network and of the configuration.
    """
    if layout.source is None:
        raise ConversionError("the layout must come from a file: the scenario refers to it")
    out_dir = Path(out_dir)
    net_path = Path(net_dir if net_dir is not None else out_dir) / f"{layout.name}.net.xml"
    topology = Topology(layout)
    fleet = agvs if agvs is not None else default_fleet_size(layout, topology)
    topology.check_capacity(fleet)  # before anything is written
    build_net(layout, net_path)
    cfg = write_scenario(layout, Path(layout.source), net_path, out_dir, fleet, topology,
                         settings)  # fmt: skip
    return net_path, cfg
