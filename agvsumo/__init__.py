"""agvsumo: co-simulate AGV fleets and their transport assignment with Eclipse SUMO."""

from agvsumo.errors import AgvsumoError, ConversionError, LayoutError, ScenarioError
from agvsumo.layout import (
    Layout,
    Segment,
    Station,
    edge_id,
    parse_layout,
    read_layout,
    write_layout,
)

__all__ = [
    "AgvsumoError",
    "ConversionError",
    "Layout",
    "LayoutError",
    "ScenarioError",
    "Segment",
    "Station",
    "edge_id",
    "parse_layout",
    "read_layout",
    "write_layout",
]
