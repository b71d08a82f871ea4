"""What both importers fill: points and tracks under their source ids, and notes for the user.

An importer reads its format into a :class:`Draft` (one :meth:`Draft.add_point` per point
or node, one :meth:`Draft.add_track` per drivable direction), then :meth:`Draft.build` maps
the ids to agvsumo station ids and checks the result with :meth:`Layout.build
<agvsumo.layout.Layout.build>`, so an invalid import fails with the validator's one-line
error, naming the source file and the line of the offending element.

Rules shared by the formats:

* a track and a track the opposite way between the same two points become one
  bidirectional segment (the longer length and the lower speed of the two);
* a second track in a direction already driven is left out (the first one is kept);
* a length shorter than the straight line between its points is raised to the straight
  line (silently when only rounding, up to :data:`ROUNDING`);
* ids that are no valid station ids are mapped by :func:`safe_ids`.

Whatever an importer cannot carry over is a :class:`Notice`, one line each; notices of one
kind are grouped into one line (:meth:`Draft.item`).
"""

from __future__ import annotations

import math
import re
import unicodedata
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from agvsumo.errors import LayoutError, located
from agvsumo.layout import STATION_ID, STATION_TYPES, Block, Layout, Segment, Station

ROUNDING = 0.001  # m: a given length this much below the straight line is rounding (1 mm)
TOLERANCE = 0.01  # m, m/s: opposite tracks differing by more are reported when merged
MAX_ITEMS = 6  # items named in one grouped notice


@dataclass(frozen=True)
class Notice:
    """Something the import could not carry over, or changed: ``FILE:LINE: message``."""

    message: str
    source: str | None = None
    line: int | None = None

    def __str__(self) -> str:
        return located(self.message, self.source, self.line)


@dataclass(frozen=True)
class ImportResult:
    """A checked layout and what the import learned beside it.

    ``renamed`` maps source ids to the station ids they became (only changed ones);
    ``agvs`` is the fleet size the source suggests (openTCS: its vehicles), or ``None``;
    ``settings`` run settings it gives (openTCS: the vehicles' energy levels as the
    ``battery_*_pct`` levels), written into a converted scenario's ``[settings]``.
    """

    layout: Layout
    format: str
    notices: tuple[Notice, ...] = ()
    renamed: Mapping[str, str] = field(default_factory=dict)
    agvs: int | None = None
    settings: Mapping[str, float] = field(default_factory=dict)

    @property
    def imported(self) -> bool:
        """True unless the file already was an agvsumo layout."""
        return self.format != AGVSUMO_FORMAT


AGVSUMO_FORMAT = "agvsumo layout"


def _key(name: str) -> str:
    return " ".join(name.split()).casefold()


class TypeMap:
    """Operation (openTCS) or action (LIF) names to station types, case and spacing ignored.

    ``defaults`` maps names to a type or ``None`` (a known name that sets no type);
    ``overrides`` are the ``--map NAME=TYPE`` pairs, ``TYPE`` one of
    :data:`~agvsumo.layout.STATION_TYPES` or ``none``.

    >>> m = TypeMap({"Load cargo": "pick"}, [("Inspect", "drop")])
    >>> m.lookup("load  CARGO"), m.lookup("inspect"), m.lookup("Paint")
    ((True, 'pick'), (True, 'drop'), (False, None))
    """

    def __init__(
        self, defaults: Mapping[str, str | None], overrides: Iterable[tuple[str, str]] = ()
    ):
        self.table = {_key(k): v for k, v in defaults.items()}
        self.given: dict[str, str] = {}
        for name, kind in overrides:
            if kind not in (*STATION_TYPES, "none"):
                raise ValueError(
                    f"--map {name}={kind}: the type must be one of {' '.join(STATION_TYPES)} none"
                )
            self.table[_key(name)] = None if kind == "none" else kind
            self.given[_key(name)] = name
        self.used: set[str] = set()

    def lookup(self, name: str) -> tuple[bool, str | None]:
        """``(known, type)`` for an operation or action name."""
        key = _key(name)
        self.used.add(key)
        return key in self.table, self.table.get(key)

    def override(self, name: str) -> tuple[bool, str | None]:
        """``(given, type)``: whether ``--map`` names ``name`` (defaults left aside)."""
        key = _key(name)
        if key not in self.given:
            return False, None
        self.used.add(key)
        return True, self.table[key]

    def unused(self) -> list[str]:
        """The ``--map`` names that matched nothing so far."""
        return [name for key, name in self.given.items() if key not in self.used]


def safe_id(name: str) -> str:
    """A valid station id for ``name``: accents dropped, every run of other characters
    turned into one ``_``.

    >>> safe_id("Point 0001"), safe_id("Förderband/2"), safe_id("a__b"), safe_id("***")
    ('Point_0001', 'Forderband_2', 'a_b', 'x')
    """
    ascii_name = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode()
    return re.sub(r"[^A-Za-z0-9.\-]+", "_", ascii_name).strip("_") or "x"


def safe_ids(names: Sequence[str]) -> dict[str, str]:
    """Map each name to a distinct valid station id, deterministically.

    Valid names stay as they are; the others get :func:`safe_id`, with ``-2``, ``-3``, ...
    appended where that id is taken already.

    >>> safe_ids(["a b", "a_b", "a?b", "c"])
    {'a b': 'a_b-2', 'a_b': 'a_b', 'a?b': 'a_b-3', 'c': 'c'}
    """
    taken = {n for n in names if STATION_ID.fullmatch(n)}
    out: dict[str, str] = {}
    for name in names:
        if STATION_ID.fullmatch(name):
            out[name] = name
            continue
        base = candidate = safe_id(name)
        k = 2
        while candidate in taken:
            candidate = f"{base}-{k}"
            k += 1
        taken.add(candidate)
        out[name] = candidate
    return out


@dataclass
class _Point:
    x: float
    y: float
    line: int | None
    types: set[str] = field(default_factory=set)


@dataclass
class _Track:
    start: str
    end: str
    length: float
    speed: float | None
    bidirectional: bool
    line: int | None
    element: str


def _lower_speed(a: float | None, b: float | None) -> float | None:
    """The lower of two limits, ``None`` meaning none."""
    return b if a is None else a if b is None else min(a, b)


class Draft:
    """Points and tracks under their source ids, the notices, and what else the source said.

    ``source`` names the file in errors and notices; ``fmt`` describes it (e.g.
    ``"openTCS plant model 7.0.0"``).
    """

    def __init__(self, name: str, source: str, fmt: str, join_opposite: bool = True):
        self.name = name
        # opposite one-way tracks are one bidirectional segment (sources that say so
        # themselves, SUMO's bidi edges, keep two one-way tracks where they are two)
        self.join_opposite = join_opposite
        self.source = source
        self.format = fmt
        self.points: dict[str, _Point] = {}
        self.tracks: list[_Track] = []
        self.directions: dict[tuple[str, str], _Track] = {}
        self.agvs: int | None = None
        self.settings: dict[str, float] = {}
        self.blocks: list[tuple[str, str, list[str], list[tuple[str, str]], int | None]] = []
        self.untyped_names: dict[str, None] = {}  # operations or actions with no type
        self._notices: list[Notice] = []
        self._grouped: dict[str, tuple[int | None, list[str]]] = {}

    # ------------------------------------------------------------ notices

    def note(self, message: str, line: int | None = None) -> None:
        """One notice line of its own."""
        self._notices.append(Notice(message, self.source, line))

    def item(self, kind: str, item: str, line: int | None = None) -> None:
        """One item of a grouped notice ``kind (N): item, item, ...`` (at the first line)."""
        self._grouped.setdefault(kind, (line, []))[1].append(item)

    def untyped(self, name: str, item: str, line: int | None, what: str) -> None:
        """A notice for an operation or action ``name`` no type is known for."""
        self.untyped_names.setdefault(name, None)
        self.item(f"{what.lower()}s that set no station type (add --map {what}=TYPE)", item, line)

    def notices(self) -> tuple[Notice, ...]:
        grouped = []
        for kind, (line, items) in self._grouped.items():
            shown = ", ".join(items[:MAX_ITEMS])
            more = f" and {len(items) - MAX_ITEMS} more" if len(items) > MAX_ITEMS else ""
            grouped.append(Notice(f"{kind} ({len(items)}): {shown}{more}", self.source, line))
        return (*self._notices, *grouped)

    def error(self, message: str, line: int | None = None) -> LayoutError:
        return LayoutError(message, self.source, line)

    # ------------------------------------------------------------ content

    def add_point(self, pid: str, x: float, y: float, line: int | None, what: str) -> None:
        """A point (metres); ``what`` names its kind in errors (``point``, ``node``)."""
        if pid in self.points:
            raise self.error(f"duplicate {what} {pid!r}", line)
        self.points[pid] = _Point(x, y, line)

    def add_type(self, pid: str, kind: str) -> None:
        self.points[pid].types.add(kind)

    def straight(self, a: str, b: str) -> float:
        pa, pb = self.points[a], self.points[b]
        return math.hypot(pb.x - pa.x, pb.y - pa.y)

    def add_track(
        self,
        start: str,
        end: str,
        length: float | None,
        speed: float | None,
        line: int | None,
        element: str,
        both_ways: bool = False,
    ) -> bool:
        """A drivable direction ``start -> end`` (both ways with ``both_ways``) between known
        points; ``length`` in m (``None``: the straight line), ``speed`` in m/s or ``None``.
        ``element`` names the source element in notices. Returns whether it was kept."""
        length = self._length(start, end, length, line, element)
        first = self.directions.get((start, end))
        if first is not None:
            self.item(
                "tracks left out, their direction is driven on an earlier one",
                f"{element} (as {first.element})",
                line,
            )
            return False
        rev = self.directions.get((end, start)) if self.join_opposite else None
        if rev is not None:  # the opposite of a one-way track: one bidirectional segment
            if abs(rev.length - length) > TOLERANCE or (
                rev.speed is not None and speed is not None and abs(rev.speed - speed) > TOLERANCE
            ):
                self.item(
                    "opposite tracks of different length or speed joined into one "
                    "bidirectional segment (the longer length, the lower speed)",
                    f"{rev.element} + {element}",
                    line,
                )
            rev.bidirectional = True
            rev.length = max(rev.length, length)
            rev.speed = _lower_speed(rev.speed, speed)
            self.directions[(start, end)] = rev
            return True
        track = _Track(start, end, length, speed, both_ways, line, element)
        self.tracks.append(track)
        self.directions[(start, end)] = track
        if both_ways:
            self.directions[(end, start)] = track
        return True

    def _length(
        self, start: str, end: str, given: float | None, line: int | None, element: str
    ) -> float:
        straight = self.straight(start, end)
        if given is not None and given < straight - ROUNDING:
            self.item(
                "lengths shorter than the straight line, raised to it",
                f"{element} ({given:g} m < {straight:.4g} m)",
                line,
            )
        length = straight if given is None else max(given, straight)
        if length <= 0:
            p = self.points[start]
            raise self.error(
                f"{element}: both ends are at ({p.x:g}, {p.y:g}) m; an agvsumo segment "
                "needs a positive length",
                line,
            )
        return length

    def add_block(self, name: str, kind: str, points: list[str],
                  tracks: list[tuple[str, str]], line: int | None) -> None:  # fmt: skip
        """A block (``single-vehicle`` or ``same-direction``) over points and track
        directions (source ids)."""
        self.blocks.append((name, kind, points, tracks, line))

    # ------------------------------------------------------------ result

    def build(self) -> ImportResult:
        """Map ids, check everything with :meth:`Layout.build` and return the result."""
        ids = safe_ids(list(self.points))
        renamed = {k: v for k, v in ids.items() if k != v}
        for old, new in renamed.items():
            self.item("ids renamed to valid station ids", f"{old!r} -> {new!r}")
        name = safe_id(self.name)
        if name != self.name:
            self.note(f"layout name {self.name!r} written as {name!r}")
        stations = [Station(ids[p], q.x, q.y, frozenset(q.types)) for p, q in self.points.items()]
        segments = [
            Segment(ids[t.start], ids[t.end], t.length, t.speed, t.bidirectional)
            for t in self.tracks
        ]
        blocks, block_lines = self._layout_blocks(ids)
        try:
            layout = Layout.build(
                name,
                stations,
                segments,
                self.source,
                [q.line for q in self.points.values()],
                [t.line for t in self.tracks],
                blocks,
                block_lines,
            )
        except LayoutError as exc:
            kinds = set().union(*(q.types for q in self.points.values()))
            if self.untyped_names and not {"pick", "drop"} <= kinds:
                names = ", ".join(map(repr, self.untyped_names))
                raise LayoutError(
                    f"{exc.message}; these set no station type: {names} (add --map NAME=TYPE)",
                    exc.source,
                    exc.line,
                ) from None
            raise
        return ImportResult(layout, self.format, self.notices(), renamed, self.agvs,
                            dict(self.settings))  # fmt: skip

    def _layout_blocks(self, ids: dict[str, str]) -> tuple[list[Block], list[int | None]]:
        """The blocks with station ids (block names made valid ids too); a block left
        with no member (its paths were not used) is dropped, with a notice."""
        names = safe_ids([b[0] for b in self.blocks])
        blocks, lines = [], []
        for bname, kind, points, tracks, line in self.blocks:
            if not points and not tracks:
                self.item("blocks with no member left, not used", repr(bname), line)
                continue
            if names[bname] != bname:
                self.item(
                    "block names written as valid ids", f"{bname!r} -> {names[bname]!r}", line
                )
            blocks.append(Block(names[bname], kind, tuple(ids[p] for p in points),
                                tuple((ids[a], ids[b]) for a, b in tracks)))  # fmt: skip
            lines.append(line)
        return blocks, lines
