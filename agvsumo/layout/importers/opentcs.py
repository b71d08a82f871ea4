"""openTCS plant models (model versions 6 and 7) as agvsumo layouts.

The mapping (``docs/import.md`` explains each choice):

* a ``<point>`` is a station at ``positionX``, ``positionY`` (mm -> m); a
  ``PARK_POSITION`` point is a park station;
* a ``<path>`` is a segment with the path's ``length`` (mm -> m) and ``maxVelocity``
  (mm/s -> m/s): forward when ``maxVelocity`` > 0, backward when ``maxReverseVelocity``
  > 0, a bidirectional segment when both (at the lower of the two speeds); a pair of
  opposite paths is one bidirectional segment too. Locked paths and paths with no speed
  either way are left out;
* the operations of a ``<location>`` set the types of the points it is linked to: the
  operations its link allows, or, when the link lists none, those of its location type.
  ``Load cargo`` -> pick, ``Unload cargo`` -> drop, ``CHARGE`` -> charge (``NOP`` sets
  nothing), other names by ``--map OPERATION=TYPE``;
* the ``<vehicle>`` elements give the default fleet size, and the first one's energy
  levels (critical, good, fully recharged) the battery levels a converted scenario's
  ``[settings]`` holds (used when batteries are on, ``docs/batteries.md``);
* a ``<block>`` becomes a layout block (:class:`~agvsumo.layout.Block`): its points, its
  paths' directions and the points its locations are linked to; ``SINGLE_VEHICLE_ONLY``
  -> ``single-vehicle``, ``SAME_DIRECTION_ONLY`` -> ``same-direction``. The fleet enforces
  them (``docs/running.md``).

Envelopes, bounding boxes, orientations, peripheral operations, properties, locked
locations, the vehicles' own speeds, other vehicles' energy levels and the sufficiently
recharged level are not used: each is a notice.
The visual layout (drawing only) is ignored.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable

from lxml import etree

from agvsumo.errors import LayoutError
from agvsumo.layout import number_attr, required_attr
from agvsumo.layout.importers.draft import Draft, TypeMap

MM = 0.001  # m per mm
SUPPORTED_VERSIONS = ("6", "7")  # major model versions
DEFAULT_OPERATIONS: dict[str, str | None] = {
    "Load cargo": "pick",
    "Unload cargo": "drop",
    "CHARGE": "charge",
    "NOP": None,  # openTCS's "no operation"
}
POINT_TYPES = {"HALT_POSITION": None, "PARK_POSITION": "park"}
BLOCK_TYPES = {"SINGLE_VEHICLE_ONLY": "single-vehicle", "SAME_DIRECTION_ONLY": "same-direction"}
DEFAULT_BOUNDING_BOX = {"length": "1000", "width": "1000", "height": "1000"}
_VERSION = re.compile(r"(\d+)\.\d+\.\d+")


def _bool(el: etree._Element, attr: str, source: str) -> bool:
    raw = required_attr(el, attr, source)
    if raw not in ("true", "false", "1", "0"):
        raise _error(el, source, f"{attr}={raw!r} is not a boolean (true or false)")
    return raw in ("true", "1")


def _error(el: etree._Element, source: str, message: str) -> LayoutError:
    return LayoutError(message, source, el.sourceline)


def _speed(el: etree._Element, attr: str, source: str) -> float:
    value = number_attr(el, attr, source)
    if value < 0:
        raise _error(el, source, f"{attr}={value:g} is negative")
    return value * MM


def _children(el: etree._Element, tag: str) -> list[etree._Element]:
    return [c for c in el if c.tag == tag]


def _unused_children(draft: Draft, el: etree._Element, what: str) -> None:
    """Notices for the envelopes and properties of an element."""
    for child in el:
        if child.tag == "vehicleEnvelope":
            draft.item(
                "vehicle envelopes not used", f"{what} ({child.get('key')})", child.sourceline
            )
        elif child.tag == "property":
            draft.item(
                "properties not used",
                f"{what}: {child.get('name')}={child.get('value')!r}",
                child.sourceline,
            )


def parse_plant_model(
    root: etree._Element, source: str, mapping: Iterable[tuple[str, str]] = ()
) -> Draft:
    """Read an openTCS ``<model>`` element into a :class:`Draft` (not yet checked as a
    layout: :meth:`Draft.build` does that). ``mapping`` holds ``--map`` pairs."""
    version = required_attr(root, "version", source)
    match = _VERSION.fullmatch(version)
    if match is None or match.group(1) not in SUPPORTED_VERSIONS:
        raise _error(
            root,
            source,
            f"openTCS model version {version!r} is not supported "
            f"(versions {' and '.join(v + '.x' for v in SUPPORTED_VERSIONS)} are)",
        )
    types = TypeMap(DEFAULT_OPERATIONS, mapping)
    draft = Draft(root.get("name") or "plant", source, f"openTCS plant model {version}")
    by_tag: dict[str, list[etree._Element]] = {}
    for el in root:
        if isinstance(el.tag, str):
            by_tag.setdefault(el.tag, []).append(el)
    for tag, els in by_tag.items():
        if tag not in ("point", "path", "vehicle", "locationType", "location", "block"):
            if tag == "property":
                _unused_children(draft, root, "model")
            elif tag != "visualLayout":  # drawing only
                draft.item("unknown elements not used", f"<{tag}>", els[0].sourceline)

    outgoing = _points(draft, by_tag.get("point", []), source)
    directions = _paths(draft, by_tag.get("path", []), source)
    for point, el in outgoing:
        name = el.get("name")
        if name not in directions:
            raise _error(el, source, f"point {point!r} lists unknown outgoing path {name!r}")
    _vehicles(draft, by_tag.get("vehicle", []))
    links = _locations(draft, by_tag, types, source)
    _blocks(draft, by_tag.get("block", []), directions, links, source)
    for name in types.unused():
        draft.note(f"--map {name!r} matches no operation of the model")
    return draft


def _points(
    draft: Draft, points: list[etree._Element], source: str
) -> list[tuple[str, etree._Element]]:
    """Add the points; returns their ``<outgoingPath>`` references, checked later."""
    outgoing = []
    for el in points:
        name = required_attr(el, "name", source)
        x, y = number_attr(el, "positionX", source), number_attr(el, "positionY", source)
        draft.add_point(name, x * MM, y * MM, el.sourceline, "point")
        if number_attr(el, "positionZ", source) != 0:
            draft.item("heights (positionZ) not used", repr(name), el.sourceline)
        kind = required_attr(el, "type", source)
        if kind not in POINT_TYPES:
            raise _error(
                el,
                source,
                f"point {name!r}: type {kind!r} is not {' or '.join(POINT_TYPES)}",
            )
        if POINT_TYPES[kind]:
            draft.add_type(name, POINT_TYPES[kind])
        angle = el.get("vehicleOrientationAngle")
        if angle is not None and angle.strip().lower() != "nan":
            draft.item("vehicle orientations not used", f"{name!r} ({angle} deg)", el.sourceline)
        for box in _children(el, "maxVehicleBoundingBox"):
            if any(box.get(k) != v for k, v in DEFAULT_BOUNDING_BOX.items()) or any(
                box.get(k, "0") != "0" for k in ("referenceOffsetX", "referenceOffsetY")
            ):
                draft.item("maximum vehicle bounding boxes not used", repr(name), box.sourceline)
        _unused_children(draft, el, f"point {name!r}")
        outgoing += [(name, o) for o in _children(el, "outgoingPath")]
    return outgoing


def _paths(
    draft: Draft, paths: list[etree._Element], source: str
) -> dict[str, list[tuple[str, str]]]:
    """Add the paths' tracks; returns each path's kept directions (for the blocks)."""
    directions: dict[str, list[tuple[str, str]]] = {}
    for el in paths:
        name = required_attr(el, "name", source)
        if name in directions:
            raise _error(el, source, f"duplicate path {name!r}")
        what = f"path {name!r}"
        src, dst = (required_attr(el, a, source) for a in ("sourcePoint", "destinationPoint"))
        for end in (src, dst):
            if end not in draft.points:
                raise _error(el, source, f"{what} names unknown point {end!r}")
        length = number_attr(el, "length", source) * MM
        forward, backward = (
            _speed(el, "maxVelocity", source),
            _speed(el, "maxReverseVelocity", source),
        )
        locked = _bool(el, "locked", source)
        for op in _children(el, "peripheralOperation"):
            draft.item(
                "peripheral operations not used", f"{op.get('name')!r} on {what}", op.sourceline
            )
        _unused_children(draft, el, what)
        kept: list[tuple[str, str]] = []
        directions[name] = kept
        if locked:
            draft.item("locked paths left out", repr(name), el.sourceline)
            continue
        if forward == 0 and backward == 0:
            draft.item("paths with no speed either way left out", repr(name), el.sourceline)
            continue
        if src == dst:
            raise _error(el, source, f"{what} leads from {src!r} to itself")
        line, given = el.sourceline, length if length > 0 else None
        if given is None:
            draft.item("paths of length 0, the straight line used", repr(name), line)
        if forward > 0 and backward > 0:
            if not math.isclose(forward, backward):
                draft.item(
                    "paths slower one way, the lower speed used both ways",
                    f"{name!r} ({forward:g}/{backward:g} m/s)",
                    line,
                )
            if draft.add_track(src, dst, given, min(forward, backward), line, what, True):
                kept += [(src, dst), (dst, src)]
        elif forward > 0:
            if draft.add_track(src, dst, given, forward, line, what):
                kept.append((src, dst))
        else:
            draft.item(
                "paths drivable backward only, one-way against their drawing", repr(name), line
            )
            if draft.add_track(dst, src, given, backward, line, what):
                kept.append((dst, src))
    return directions


def _vehicles(draft: Draft, vehicles: list[etree._Element]) -> None:
    if not vehicles:
        return
    draft.agvs = len(vehicles)
    draft.note(
        f"{len(vehicles)} vehicles give the default fleet size; their speeds and sizes are "
        "not used (agvsumo's AGV type applies)",
        vehicles[0].sourceline,
    )
    _energy_levels(draft, vehicles)
    for el in vehicles:
        what = f"vehicle {el.get('name')!r}"
        if el.get("envelopeKey"):
            draft.item(
                "vehicle envelopes not used", f"{what} ({el.get('envelopeKey')})", el.sourceline
            )
        _unused_children(draft, el, what)


#: openTCS vehicle attribute -> the battery level setting it gives (agvsumo.world.battery)
ENERGY_LEVELS = {"energyLevelCritical": "battery_critical_pct",
                 "energyLevelGood": "battery_good_pct",
                 "energyLevelFullyRecharged": "battery_full_pct"}  # fmt: skip


def _energy_levels(draft: Draft, vehicles: list[etree._Element]) -> None:
    """The first vehicle's energy levels become the battery levels (used when batteries
    are on); vehicles with other levels, and the level agvsumo has no use for, are
    notices."""
    first = vehicles[0]
    for attr, setting in ENERGY_LEVELS.items():
        value = first.get(attr)
        if value is None:
            continue
        try:
            draft.settings[setting] = float(value)
        except ValueError:
            raise _error(first, draft.source, f"{attr}={value!r} is not a number") from None
    for el in vehicles[1:]:
        if any(el.get(a) != first.get(a) for a in ENERGY_LEVELS):
            draft.item("energy levels other than the first vehicle's not used",
                       repr(el.get("name")), el.sourceline)  # fmt: skip
    if first.get("energyLevelSufficientlyRecharged") is not None:
        draft.note("energyLevelSufficientlyRecharged not used (a charging AGV may leave for "
                   "work above energyLevelGood)", first.sourceline)  # fmt: skip


def _operations(el: etree._Element, source: str) -> list[str]:
    return [required_attr(op, "name", source) for op in _children(el, "allowedOperation")]


def _locations(
    draft: Draft, by_tag: dict[str, list[etree._Element]], types: TypeMap, source: str
) -> dict[str, list[str]]:
    """Set point types from the locations; returns each location's linked points."""
    location_types: dict[str, list[str]] = {}
    for el in by_tag.get("locationType", []):
        name = required_attr(el, "name", source)
        if name in location_types:
            raise _error(el, source, f"duplicate location type {name!r}")
        location_types[name] = _operations(el, source)
        for op in _children(el, "allowedPeripheralOperation"):
            draft.item(
                "peripheral operations not used",
                f"{op.get('name')!r} of location type {name!r}",
                op.sourceline,
            )
        _unused_children(draft, el, f"location type {name!r}")
    links: dict[str, list[str]] = {}
    for el in by_tag.get("location", []):
        name = required_attr(el, "name", source)
        if name in links:
            raise _error(el, source, f"duplicate location {name!r}")
        what = f"location {name!r}"
        kind = required_attr(el, "type", source)
        if kind not in location_types:
            raise _error(el, source, f"{what} has unknown location type {kind!r}")
        locked = _bool(el, "locked", source)
        _unused_children(draft, el, what)
        links[name] = []
        for link in _children(el, "link"):
            point = required_attr(link, "point", source)
            if point not in draft.points:
                raise _error(link, source, f"{what} is linked to unknown point {point!r}")
            links[name].append(point)
            if locked:
                continue
            for op in _operations(link, source) or location_types[kind]:
                known, station_type = types.lookup(op)
                if station_type is not None:
                    draft.add_type(point, station_type)
                elif not known:
                    draft.untyped(op, f"{op!r} at {name!r}", link.sourceline, "OPERATION")
        if locked:
            draft.item("locked locations not used", repr(name), el.sourceline)
        elif not links[name]:
            draft.item("locations linked to no point not used", repr(name), el.sourceline)
    return links


def _blocks(
    draft: Draft,
    blocks: list[etree._Element],
    directions: dict[str, list[tuple[str, str]]],
    links: dict[str, list[str]],
    source: str,
) -> None:
    for el in blocks:
        name, kind = required_attr(el, "name", source), required_attr(el, "type", source)
        points: list[str] = []
        tracks: list[tuple[str, str]] = []
        for member in _children(el, "member"):
            ref = required_attr(member, "name", source)
            if ref in draft.points:
                points.append(ref)
            elif ref in directions:
                tracks += directions[ref]
            elif ref in links:
                points += links[ref]
            else:
                raise _error(member, source, f"block {name!r} names unknown member {ref!r}")
        if kind not in BLOCK_TYPES:
            known = " ".join(BLOCK_TYPES)
            raise _error(el, source, f"block {name!r}: type {kind!r} is none of {known}")
        points = list(dict.fromkeys(points))
        draft.add_block(name, BLOCK_TYPES[kind], points, tracks, el.sourceline)
        _unused_children(draft, el, f"block {name!r}")
