"""Layouts from the formats other AGV tools write: openTCS plant models and VDMA LIF files.

:func:`load_any` reads an agvsumo layout, an openTCS plant model (model version 6 or 7) or
a LIF file (``.json``), recognised by the content, never by the file name, and returns an
:class:`ImportResult`: the checked layout, the notices (one line each) about whatever the
source holds that agvsumo cannot use, the renamed ids and the fleet size the source
suggests; openTCS blocks become blocks of the layout. :func:`write_import` writes the layout with a
comment that records where it came from.

>>> from agvsumo.layout.importers import load_any, write_import
>>> result = load_any("networks/plant.opentcs.xml")  # doctest: +SKIP
>>> write_import(result, "plant.xml")  # doctest: +SKIP
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from agvsumo.errors import LayoutError, located
from agvsumo.layout import parse_layout, parse_xml, read_bytes, write_layout
from agvsumo.layout.importers.draft import (
    AGVSUMO_FORMAT,
    ImportResult,
    Notice,
    TypeMap,
)
from agvsumo.layout.importers.lif import parse_lif
from agvsumo.layout.importers.opentcs import parse_plant_model
from agvsumo.layout.importers.sumonet import parse_sumo

__all__ = [
    "ImportResult",
    "Notice",
    "TypeMap",
    "import_comment",
    "load_any",
    "parse_any",
    "write_import",
]

KNOWN = (
    "an agvsumo layout, an openTCS plant model (XML), a SUMO network or configuration "
    "(XML) or a LIF file (JSON)"
)


def load_any(
    path: str | Path,
    mapping: Sequence[tuple[str, str]] = (),
    layout_id: str | None = None,
    vehicle_type: str | None = None,
) -> ImportResult:
    """Read a layout file of any supported format (see :func:`parse_any`)."""
    return parse_any(read_bytes(path), str(path), mapping, layout_id, vehicle_type)


def parse_any(
    data: bytes,
    source: str,
    mapping: Sequence[tuple[str, str]] = (),
    layout_id: str | None = None,
    vehicle_type: str | None = None,
) -> ImportResult:
    """Recognise the format of ``data`` and import it.

    ``mapping`` holds ``(NAME, TYPE)`` pairs (``--map``) naming the station type an
    openTCS operation, a LIF action or a LIF station gives; ``layout_id`` and
    ``vehicle_type`` choose within a LIF file. Options a format has no use for are
    reported as notices.
    """
    head = data.lstrip(b"\xef\xbb\xbf \t\r\n")
    unused: list[str] = []
    if head[:1] in (b"{", b"["):
        result = parse_lif(data, source, mapping, layout_id, vehicle_type).build()
    elif head[:1] == b"<":
        root = parse_xml(data, source)
        if root.tag == "model":
            result = parse_plant_model(root, source, mapping).build()
        elif root.tag in ("net", "configuration"):
            result = parse_sumo(root, data, source).build()
            unused += ["--map"] if mapping else []
        elif root.tag == "layout":
            result = ImportResult(parse_layout(data, source), AGVSUMO_FORMAT)
            unused += ["--map"] if mapping else []
        else:
            raise LayoutError(f"root element <{root.tag}> is none of {KNOWN}", source, 1)
        unused += [
            opt for opt, v in (("--layout", layout_id), ("--vehicle-type", vehicle_type)) if v
        ]
    elif not head:
        raise LayoutError(f"empty file, expected {KNOWN}", source, 1)
    else:
        raise LayoutError(f"not XML nor JSON: expected {KNOWN}", source, 1)
    if unused:
        note = Notice(f"{' and '.join(unused)} not used for {result.format}", source)
        result = replace(result, notices=(note, *result.notices))
    return result


def import_comment(result: ImportResult) -> str:
    """The comment :func:`write_import` puts at the top: origin, renamed ids and notices
    (file names without their folder, so it does not depend on where the import ran)."""
    name = Path(result.layout.source or "<layout>").name
    lines = [f"Imported by agvsumo from {name} ({result.format})."]
    lines += [f"Renamed: {old!r} -> {new!r}" for old, new in result.renamed.items()]
    lines += [f"Notice: {located(n.message, name, n.line)}" for n in result.notices]
    return "\n  " + "\n  ".join(lines) + "\n"


def write_import(result: ImportResult, path: str | Path) -> Path:
    """Write the imported layout to ``path``, with :func:`import_comment` at the top."""
    path = Path(path)
    comment = import_comment(result) if result.imported else None
    write_layout(result.layout, path, comment)
    return path
