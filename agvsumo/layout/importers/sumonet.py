"""SUMO networks as layouts: a ``.net.xml`` drawn in netedit or made by netgenerate, or a
``.sumocfg`` (its net and its additional files), read with sumolib.

* every junction that is not internal is a station at its position;
* every edge is a segment with its lane's length and speed; an edge and its ``bidi``
  partner (SUMO's one track driven both ways), or two opposite edges that both carry
  ``<param key="agv.bidirectional" value="true"/>`` (what ``convert`` writes), are one
  bidirectional segment; other opposite edges stay two one-way segments: two tracks side
  by side (the other importers join opposite tracks into one: SUMO says which is meant);
* station types: ``<param key="agv.type" value="pick drop"/>`` on a junction; from the
  additional files, a ``containerStop`` makes its lane's end junction a pick and/or drop
  location (its own ``agv.type`` param, else its ``lines``), a ``parkingArea`` a park
  station, a ``chargingStation`` a charge station.

What is not used (several lanes on an edge, traffic lights, pedestrian edges, internal
geometry) is a notice, one line each kind.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import sumolib

from agvsumo.errors import LayoutError
from agvsumo.layout import STATION_TYPES, parse_xml, read_bytes
from agvsumo.layout.importers.draft import Draft

FORMAT = "SUMO network"
STOPS = {"parkingArea": ("park",), "chargingStation": ("charge",)}


def parse_sumo(root, data: bytes, source: str) -> Draft:
    """A :class:`Draft` of the network in ``data`` (root ``<net>``) or of the one a
    configuration names (root ``<configuration>``), with its additional files' stops."""
    additionals: list[Path] = []
    if root.tag == "configuration":
        net_path, additionals = _config_inputs(root, source)
        data, net_source = read_bytes(net_path), str(net_path)
    else:
        net_source = source
    with tempfile.TemporaryDirectory(prefix="agvsumo-net-") as tmp:
        path = Path(tmp) / "net.xml"  # (sumolib reads files; a stream it reads part of first)
        path.write_bytes(data)
        try:
            net = sumolib.net.readNet(str(path), withInternal=False, withConnections=False)
        except Exception as exc:  # sumolib raises what its parsers raise
            raise LayoutError(f"not a SUMO network sumolib can read: {exc}", net_source) from None
    draft = Draft(Path(net_source).name.split(".")[0] or "net", net_source, FORMAT,
                  join_opposite=False)  # fmt: skip
    _junctions(net, draft)
    _edges(net, draft)
    for path in additionals:
        _stops(path, net, draft)
    return draft


def config_inputs(cfg: Path) -> tuple[Path, list[Path]]:
    """The net and the additional files a SUMO configuration file names."""
    return _config_inputs(parse_xml(read_bytes(cfg), str(cfg)), str(cfg))


def _config_inputs(root, source: str) -> tuple[Path, list[Path]]:
    folder = Path(source).parent
    values = {el.tag: el.get("value", "") for el in root.iter("net-file", "additional-files")}
    if not values.get("net-file"):
        raise LayoutError("a SUMO configuration without a net-file", source, 1)
    adds = values.get("additional-files", "").replace(",", " ").split()
    return folder / values["net-file"], [folder / a for a in adds]


def _junctions(net, draft: Draft) -> None:
    for node in net.getNodes():
        if node.getType() == "internal":
            continue
        x, y = node.getCoord()[:2]
        draft.add_point(node.getID(), x, y, None, "junction")
        if node.getType() == "traffic_light":
            draft.item("traffic lights not used (the fleet's reservations give way)",
                       node.getID())  # fmt: skip
        _types(draft, node.getID(), node.getParam("agv.type"), f"junction {node.getID()!r}")


def _edges(net, draft: Draft) -> None:
    seen: set[str] = set()
    for edge in net.getEdges():
        eid = edge.getID()
        if edge.getFunction() in ("internal", "crossing", "walkingarea") or eid in seen:
            continue
        if all(lane.getPermissions() == {"pedestrian"} for lane in edge.getLanes()):
            draft.item("pedestrian edges left out", eid)
            continue
        if edge.getLaneNumber() > 1:
            draft.item("edges with several lanes: one track each", eid)
        if len(edge.getShape()) > 2:
            draft.item("edge shapes not used (segments are straight, with the lane's length)",
                       eid)  # fmt: skip
        bidi = edge.getBidi() or _marked_partner(edge)
        both = bidi is not None
        if both:
            seen.add(bidi.getID())
        draft.add_track(edge.getFromNode().getID(), edge.getToNode().getID(), edge.getLength(),
                        edge.getSpeed(), None, f"edge {eid!r}", both_ways=both)  # fmt: skip


def _marked_partner(edge):
    """The opposite edge, when both say ``agv.bidirectional`` (how ``convert`` marks the
    two directions of one bidirectional segment without changing what SUMO drives)."""
    if edge.getParam("agv.bidirectional") != "true":
        return None
    for back in edge.getToNode().getOutgoing():
        if back.getToNode() is edge.getFromNode() and back.getParam("agv.bidirectional") == "true":
            return back
    return None


def _stops(path: Path, net, draft: Draft) -> None:
    root = parse_xml(read_bytes(path), str(path))
    for el in root.iter("containerStop", "parkingArea", "chargingStation"):
        lane = el.get("lane", "")
        edge_id = lane.rsplit("_", 1)[0]
        if not net.hasEdge(edge_id):
            raise LayoutError(f"<{el.tag} id={el.get('id')!r}>: no lane {lane!r} in the network",
                              str(path), el.sourceline)  # fmt: skip
        end = net.getEdge(edge_id).getToNode().getID()
        what = f"<{el.tag} id={el.get('id')!r}>"
        if el.tag == "containerStop":
            given = _param(el, "agv.type") or el.get("lines", "")
            if not _types(draft, end, given, what):
                draft.item("container stops that say neither pick nor drop (agv.type param "
                           "or lines)", el.get("id", "?"))  # fmt: skip
        else:
            for kind in STOPS[el.tag]:
                draft.add_type(end, kind)


def _param(el, key: str) -> str | None:
    for p in el.iter("param"):
        if p.get("key") == key:
            return p.get("value", "")
    return None


def _types(draft: Draft, station: str, value: str | None, what: str) -> bool:
    """Add the station types named in ``value`` (space separated); False if none."""
    kinds = (value or "").split()
    unknown = [k for k in kinds if k not in STATION_TYPES]
    if unknown:
        raise draft.error(f"{what}: agv.type {unknown[0]!r} is none of "
                          f"{', '.join(sorted(STATION_TYPES))}")  # fmt: skip
    for k in kinds:
        draft.add_type(station, k)
    return bool(kinds)
