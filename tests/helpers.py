"""Small layouts and scenarios shared by the tests."""

import subprocess
import sys
from pathlib import Path

from agvsumo.layout import parse_layout, read_layout, write_layout
from agvsumo.sumo.convert import convert_layout

ROOT = Path(__file__).resolve().parent.parent


def cli(*args, timeout: float = 600) -> subprocess.CompletedProcess:
    """``python -m agvsumo ARGS`` from the project folder, output captured."""
    return subprocess.run([sys.executable, "-m", "agvsumo", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)  # fmt: skip


# a one-way square a -> b -> c -> d -> a, a bidirectional dead-end spur b - x - y and a
# bidirectional corridor a - m - c across it (m in the middle, a pick location)
SPUR_AND_CORRIDOR = """<layout name="spur">
  <station id="a" x="0" y="0" type="park"/><station id="b" x="24" y="0"/>
  <station id="c" x="24" y="24" type="park"/><station id="d" x="0" y="24" type="drop"/>
  <station id="e" x="12" y="24"/><station id="f" x="12" y="0"/>
  <station id="x" x="40" y="0" type="drop"/><station id="y" x="56" y="0" type="pick"/>
  <station id="m" x="12" y="12" type="pick"/><station id="k" x="-16" y="0" type="park"/>
  <segment from="a" to="f"/><segment from="f" to="b"/><segment from="b" to="c"/>
  <segment from="c" to="e"/><segment from="e" to="d"/><segment from="d" to="a"/>
  <segment from="b" to="x" bidirectional="true"/><segment from="x" to="y" bidirectional="true"/>
  <segment from="a" to="m" bidirectional="true"/><segment from="m" to="c" bidirectional="true"/>
  <segment from="a" to="k" bidirectional="true"/>
</layout>"""


def make_scenario(tmp: Path, text: str, agvs: int) -> Path:
    """Write a layout and convert it; returns the .sumocfg."""
    lay = parse_layout(text)
    src = tmp / f"{lay.name}.xml"
    write_layout(lay, src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=agvs)
    return cfg
