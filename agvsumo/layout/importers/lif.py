"""VDMA LIF (Layout Interchange Format) files as agvsumo layouts.

The mapping (``docs/import.md`` explains each choice), for one layout of the file
(``--layout ID`` when it holds several) and one vehicle type (``--vehicle-type ID``,
default the first one the layout names):

* a node with properties for the vehicle type is a station at its ``nodePosition`` (m);
* an edge with properties for the vehicle type is a directed segment with that type's
  ``maxSpeed`` (m/s; none: no limit); two opposite edges between the same nodes are one
  bidirectional segment; a NURBS ``trajectory`` gives the length along the curve (never
  shorter than the straight line);
* node actions set station types: ``pick`` -> pick, ``drop`` -> drop,
  ``startCharging`` -> charge, others by ``--map ACTION=TYPE``; the interaction nodes of a
  ``station`` that no action makes pick or drop become pick and drop (``--map
  STATION_ID=TYPE`` sets a type for all of a station's interaction nodes instead).

Orientations and rotations, load restrictions, heights, edge actions, nodes and edges of
other vehicle types, edges into other layouts and several maps are not used: each is a
notice. Node and edge ids name the JSON elements in errors, with the line of their id.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator

from agvsumo.errors import LayoutError
from agvsumo.layout.importers.draft import Draft, TypeMap
from agvsumo.layout.importers.nurbs import nurbs, nurbs_domain, nurbs_length, nurbs_point

SUPPORTED_VERSIONS = ("0", "1")  # major LIF versions
DEFAULT_ACTIONS: dict[str, str | None] = {
    "pick": "pick",
    "drop": "drop",
    "startCharging": "charge",
}
ENDPOINT_TOLERANCE = 0.01  # m: a trajectory this far from its node still starts there
_VERSION = re.compile(r"(\d+)\.\d+\.\d+")
_ID_KEYS = ("layoutId", "nodeId", "edgeId", "stationId")
_ID_LINE = re.compile(r'"(' + "|".join(_ID_KEYS) + r')"\s*:\s*"((?:[^"\\]|\\.)*)"')


# ---------------------------------------------------------------- JSON access


_KINDS = {dict: "an object", list: "a list", str: "a string", float: "a number"}


def _is(value: object, kind: type) -> bool:
    if kind is float:
        return (
            isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        )
    return isinstance(value, kind)


class _Reader:
    """Typed access to JSON values; errors name the element and the line of its id."""

    def __init__(self, source: str, text: str):
        self.source = source
        self.lines: dict[tuple[str, str], int | None] = {}
        for m in _ID_LINE.finditer(text):
            try:
                value = json.loads(f'"{m.group(2)}"')
            except json.JSONDecodeError:
                continue
            key = (m.group(1), value)
            line = text.count("\n", 0, m.start()) + 1
            self.lines[key] = None if key in self.lines else line  # ambiguous: no line

    def line(self, key: str, value: object) -> int | None:
        return self.lines.get((key, value)) if isinstance(value, str) else None

    def error(self, message: str, line: int | None = None) -> LayoutError:
        return LayoutError(message, self.source, line)

    def get(self, obj: dict, key: str, kind: type, what: str, line=None, default=...):
        """``obj[key]``, of ``kind`` (``float``: any finite JSON number)."""
        if key not in obj:
            if default is ...:
                raise self.error(f"{what} has no {key!r}", line)
            return default
        value = obj[key]
        if not _is(value, kind):
            raise self.error(f"{what}: {key!r} must be {_KINDS[kind]}", line)
        return value

    def objects(self, obj: dict, key: str, what: str, line=None, default=...) -> list[dict]:
        items = self.get(obj, key, list, what, line, default)
        for i, item in enumerate(items):
            if not isinstance(item, dict):
                raise self.error(f"{what}: {key}[{i}] must be an object", line)
        return items


# ---------------------------------------------------------------- LIF


def parse_lif(
    data: bytes,
    source: str,
    mapping: list[tuple[str, str]] | tuple = (),
    layout_id: str | None = None,
    vehicle_type: str | None = None,
) -> Draft:
    """Read a LIF file into a :class:`Draft` (not yet checked as a layout:
    :meth:`Draft.build` does that). ``mapping`` holds ``--map`` pairs."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise LayoutError(f"not UTF-8 text (byte {exc.start})", source) from None
    try:
        top = json.loads(text)
    except json.JSONDecodeError as exc:
        raise LayoutError(f"not valid JSON: {exc.msg}", source, exc.lineno) from None
    r = _Reader(source, text)
    if not isinstance(top, dict) or not isinstance(top.get("layouts"), list):
        raise r.error("not a LIF file: the top level needs a 'layouts' list", 1)
    meta = r.get(top, "metaInformation", dict, "the LIF file")
    version = r.get(meta, "lifVersion", str, "metaInformation")
    match = _VERSION.fullmatch(version)
    if match is None or match.group(1) not in SUPPORTED_VERSIONS:
        raise r.error(
            f"LIF version {version!r} is not supported "
            f"(versions {' and '.join(v + '.x' for v in SUPPORTED_VERSIONS)} are)"
        )
    layouts = r.objects(top, "layouts", "the LIF file")
    layout = _choose_layout(r, layouts, layout_id)
    lid = layout["layoutId"]
    vtypes = _vehicle_types(r, layout)
    vtype = _choose_vehicle_type(r, layout, vtypes, vehicle_type)
    draft = Draft(lid, source, f"LIF {version} layout {lid!r}, vehicle type {vtype!r}")
    if len(vtypes) > 1:
        draft.note(f"vehicle types {vtypes}: imported for {vtype!r} (choose with --vehicle-type)")
    if len(layouts) > 1:
        others = [x.get("layoutId") for x in layouts if x is not layout]
        draft.note(f"layouts not imported (the file holds {len(layouts)}): {others}")
    types = TypeMap(DEFAULT_ACTIONS, mapping)
    elsewhere = {
        n.get("nodeId")
        for x in layouts
        if x is not layout and isinstance(x.get("nodes"), list)
        for n in x["nodes"]
        if isinstance(n, dict)
    }
    nodes = _nodes(r, draft, layout, vtype, types)
    _edges(r, draft, layout, vtype, nodes, elsewhere)
    _stations(r, draft, layout, vtype, nodes, types)
    for name in types.unused():
        draft.note(f"--map {name!r} matches no action or station of the layout")
    return draft


def _choose_layout(r: _Reader, layouts: list[dict], layout_id: str | None) -> dict:
    ids = [r.get(x, "layoutId", str, f"layouts[{i}]") for i, x in enumerate(layouts)]
    if layout_id is not None:
        if layout_id not in ids:
            raise r.error(f"no layout {layout_id!r} (the file holds {ids})")
        return layouts[ids.index(layout_id)]
    if not layouts:
        raise r.error("the file holds no layout")
    if len(layouts) > 1:
        raise r.error(f"the file holds {len(layouts)} layouts {ids}: choose one with --layout")
    return layouts[0]


def _type_ids(r: _Reader, items: list[dict], key: str, what: str) -> list[str]:
    out = []
    for item in items:
        for props in r.objects(item, key, what, default=[]):
            out.append(r.get(props, "vehicleTypeId", str, f"{what} {key}"))
    return out


def _vehicle_types(r: _Reader, layout: dict) -> list[str]:
    """The vehicle types a layout names, in the order they first appear."""
    what = f"layout {layout['layoutId']!r}"
    found = _type_ids(r, r.objects(layout, "nodes", what), "vehicleTypeNodeProperties", "node")
    found += _type_ids(r, r.objects(layout, "edges", what), "vehicleTypeEdgeProperties", "edge")
    return list(dict.fromkeys(found))


def _choose_vehicle_type(r: _Reader, layout: dict, found: list[str], wanted: str | None) -> str:
    lid = layout["layoutId"]
    what = f"layout {lid!r}"
    if wanted is not None:
        if wanted not in found:
            raise r.error(f"{what} has no vehicle type {wanted!r} (it has {found})")
        return wanted
    if not found:
        raise r.error(f"{what} names no vehicle type", r.line("layoutId", lid))
    return found[0]


def _props(r: _Reader, item: dict, key: str, vtype: str, what: str, line) -> dict | None:
    """The properties of one vehicle type on a node or edge (the first, if several)."""
    for props in r.objects(item, key, what, line):
        if props.get("vehicleTypeId") == vtype:
            return props
    return None


def _elements(
    r: _Reader, layout: dict, key: str, id_key: str, kind: str, default=...
) -> Iterator[tuple[dict, str, int | None, str]]:
    """The objects of one of a layout's lists, each with its id, the line of that id and
    its name in messages; a repeated id is an error."""
    seen: set[str] = set()
    for i, obj in enumerate(r.objects(layout, key, "layout", default=default)):
        oid = r.get(obj, id_key, str, f"{key}[{i}]")
        line, what = r.line(id_key, oid), f"{kind} {oid!r}"
        if oid in seen:
            raise r.error(f"duplicate {what}", line)
        seen.add(oid)
        yield obj, oid, line, what


def _nodes(r: _Reader, draft: Draft, layout: dict, vtype: str, types: TypeMap) -> set[str]:
    """Add the nodes of the vehicle type; returns the ids of all the layout's nodes."""
    all_ids: set[str] = set()
    maps: list[str] = []
    for node, nid, line, what in _elements(r, layout, "nodes", "nodeId", "node"):
        all_ids.add(nid)
        pos = r.get(node, "nodePosition", dict, what, line)
        x, y = (r.get(pos, k, float, f"{what} nodePosition", line) for k in ("x", "y"))
        props = _props(r, node, "vehicleTypeNodeProperties", vtype, what, line)
        if props is None:
            draft.item(f"nodes not for vehicle type {vtype!r} left out", repr(nid), line)
            continue
        draft.add_point(nid, x, y, line, "node")
        if isinstance(node.get("mapId"), str) and node["mapId"] not in maps:
            maps.append(node["mapId"])
        if "theta" in props:
            draft.item("vehicle orientations not used", f"{what} (theta)", line)
        for action in r.objects(props, "actions", what, line, default=[]):
            name = r.get(action, "actionType", str, f"{what} action", line)
            known, kind = types.lookup(name)
            if kind is not None:
                draft.add_type(nid, kind)
            elif not known:
                draft.untyped(name, f"{name!r} at {nid!r}", line, "ACTION")
    if len(maps) > 1:
        draft.note(f"nodes on {len(maps)} maps {maps} imported into one plane")
    return all_ids


def _unused_edge_props(draft: Draft, props: dict, eid: str, line) -> None:
    turning = (
        props.get("vehicleOrientation", 0) != 0
        or props.get("orientationType", "TANGENTIAL") != "TANGENTIAL"
        or props.get("rotationAllowed") is True
        or props.get("rotationAtStartNodeAllowed", "BOTH") != "BOTH"
        or props.get("rotationAtEndNodeAllowed", "BOTH") != "BOTH"
        or "maxRotationSpeed" in props
    )
    if turning:
        draft.item("vehicle orientations and rotations not used", f"edge {eid!r}", line)
    for key, kind in (
        ("loadRestriction", "load restrictions"),
        ("minHeight", "height limits"),
        ("maxHeight", "height limits"),
        ("actions", "edge actions"),
    ):
        if props.get(key):
            draft.item(f"{kind} not used", f"edge {eid!r}", line)
    if props.get("reentryAllowed") is False:
        draft.item("reentry bans not used", f"edge {eid!r}", line)


def _edges(
    r: _Reader, draft: Draft, layout: dict, vtype: str, nodes: set[str], elsewhere: set
) -> None:
    for edge, eid, line, what in _elements(r, layout, "edges", "edgeId", "edge"):
        start, end = (r.get(edge, k, str, what, line) for k in ("startNodeId", "endNodeId"))
        if start not in nodes:
            raise r.error(f"{what} starts at unknown node {start!r}", line)
        if end not in nodes:
            if end in elsewhere:
                draft.item("edges into other layouts left out", repr(eid), line)
                continue
            raise r.error(f"{what} ends at unknown node {end!r}", line)
        props = _props(r, edge, "vehicleTypeEdgeProperties", vtype, what, line)
        if props is None:
            draft.item(f"edges not for vehicle type {vtype!r} left out", repr(eid), line)
            continue
        if start not in draft.points or end not in draft.points:
            draft.item(f"edges to nodes not for vehicle type {vtype!r} left out", repr(eid), line)
            continue
        if start == end:
            raise r.error(f"{what} leads from {start!r} to itself", line)
        speed = r.get(props, "maxSpeed", float, what, line, None)
        if speed is not None and speed <= 0:
            draft.item("edges with maxSpeed 0 left out", repr(eid), line)
            continue
        length = None
        if "trajectory" in props:
            length = _trajectory_length(r, draft, props, start, end, what, line)
        _unused_edge_props(draft, props, eid, line)
        draft.add_track(start, end, length, speed, line, what)


def _trajectory_length(r: _Reader, draft: Draft, props: dict, start, end, what, line) -> float:
    traj = r.get(props, "trajectory", dict, what, line)
    where = f"{what} trajectory"
    degree = r.get(traj, "degree", float, where, line, 1)
    knots = r.get(traj, "knotVector", list, where, line)
    if not all(_is(k, float) for k in knots):
        raise r.error(f"{where}: 'knotVector' must hold numbers only", line)
    pts, weights = [], []
    for cp in r.objects(traj, "controlPoints", where, line):
        pts.append(
            (
                r.get(cp, "x", float, f"{where} controlPoint", line),
                r.get(cp, "y", float, f"{where} controlPoint", line),
            )
        )
        weights.append(r.get(cp, "weight", float, f"{where} controlPoint", line, 1.0))
    try:
        curve = nurbs(degree, knots, pts, weights)
    except ValueError as exc:
        raise r.error(f"{where}: {exc}", line) from None
    lo, hi = nurbs_domain(curve)
    for u, node in ((lo, start), (hi, end)):
        p, q = nurbs_point(curve, u), draft.points[node]
        if math.hypot(p[0] - q.x, p[1] - q.y) > ENDPOINT_TOLERANCE:
            draft.item(
                "trajectories not ending at their nodes (their length still used)",
                f"{what} at {node!r}",
                line,
            )
    return nurbs_length(curve)


def _stations(
    r: _Reader, draft: Draft, layout: dict, vtype: str, nodes: set[str], types: TypeMap
) -> None:
    lid = layout["layoutId"]
    if "stations" not in layout:
        draft.note(
            f"layout {lid!r} has no 'stations' list (LIF requires one): no stations assumed",
            r.line("layoutId", lid),
        )
    for st, sid, line, what in _elements(r, layout, "stations", "stationId", "station", []):
        given, kind = types.override(sid)
        for nid in r.get(st, "interactionNodeIds", list, what, line):
            if nid not in nodes:
                raise r.error(f"{what} names unknown interaction node {nid!r}", line)
            if nid not in draft.points:
                draft.item(
                    f"station interaction nodes not for vehicle type {vtype!r}", repr(nid), line
                )
                continue
            if given:
                if kind is not None:
                    draft.add_type(nid, kind)
            elif not draft.points[nid].types & {"pick", "drop"}:
                draft.add_type(nid, "pick")
                draft.add_type(nid, "drop")
                draft.item(
                    "station interaction nodes with no pick or drop action taken as both "
                    "(add --map STATION_ID=TYPE)",
                    f"{nid!r} of {sid!r}",
                    line,
                )
        if "stationHeight" in st:
            draft.item("station heights not used", repr(sid), line)
