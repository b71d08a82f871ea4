"""AGV layouts: stations joined by straight, directed segments, and their XML format.

Format (version 1)::

    <layout name="warehouse">
      <station id="s1" x="0" y="0"/>
      <station id="p1" x="8" y="0" type="pick"/>          <!-- pick drop park charge -->
      <segment from="s1" to="p1"/>                        <!-- one way -->
      <segment from="p1" to="s1" length="9" speed="0.5" bidirectional="true"/>
      <block id="B1" type="single-vehicle">              <!-- or same-direction -->
        <member station="p1"/>                          <!-- a station -->
        <member from="s1" to="p1"/>                     <!-- a segment direction -->
      </block>
    </layout>

Coordinates and lengths are metres, speeds m/s. A segment's length defaults to the
straight-line distance and may only be longer (a curve). A bidirectional segment is one
track driven both ways: two directions in the graph, one physical resource.

A block (openTCS's blocks, a mutex group of the report's realistic maps, 2.2) is a set of
stations and segment directions the fleet treats as one resource: ``single-vehicle``, at
most one AGV inside; ``same-direction``, several AGVs only if none drives a member segment
against another. An AGV is inside while its body covers a member.

IO comes as :func:`read_layout` / :func:`parse_layout` / :func:`write_layout`; every
violation raises :class:`~agvsumo.errors.LayoutError` naming the file, the line and the
offending value.

Each direction of a segment becomes the SUMO edge :func:`edge_id` (``from__to``); station
ids are restricted (see :data:`STATION_ID`) so that rule can never produce one id twice.
"""

from agvsumo.layout.model import (
    BLOCK_TYPES,
    LENGTH_TOLERANCE,
    STATION_ID,
    STATION_TYPES,
    Block,
    Layout,
    Segment,
    Station,
    edge_id,
)
from agvsumo.layout.xmlformat import (
    layout_to_xml,
    number_attr,
    parse_layout,
    parse_xml,
    read_bytes,
    read_layout,
    required_attr,
    write_layout,
)

__all__ = [
    "BLOCK_TYPES",
    "LENGTH_TOLERANCE",
    "STATION_ID",
    "STATION_TYPES",
    "Block",
    "Layout",
    "Segment",
    "Station",
    "edge_id",
    "layout_to_xml",
    "number_attr",
    "parse_layout",
    "parse_xml",
    "read_bytes",
    "read_layout",
    "required_attr",
    "write_layout",
]
