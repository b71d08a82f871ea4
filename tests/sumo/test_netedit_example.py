"""docs/netedit.md as a reader follows it: the shop's files (as tools/examples/netedit_pictures.py
writes them) import to the stations the page describes and run with every controller; the
netgenerate grid's commands, taken from the page, give what the page says they print."""

import re
import shlex
import shutil
import subprocess
from pathlib import Path

import sumo

from agvsumo.cli.main import main
from agvsumo.controllers import registry
from agvsumo.layout.importers import load_any
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.netedit import runnable

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "netedit.md"
SHOP = ROOT / "docs" / "netedit"
SHOP_FILES = ("shop.net.xml", "shop.stops.add.xml", "shop.sumocfg")


def test_the_shipped_shop_is_what_the_tool_writes(tmp_path):
    import netedit_pictures  # tools/examples (tests/conftest.py)

    netedit_pictures.write_example(tmp_path)
    for name in SHOP_FILES:
        assert (tmp_path / name).read_text() == (SHOP / name).read_text(), name


def test_the_shop_is_the_layout_the_page_describes():
    lay = load_any(SHOP / "shop.sumocfg").layout
    types = {s.id: set(s.types) for s in lay if s.types}
    assert types == {"E": {"pick"}, "D": {"drop"}, "C": {"pick", "drop"}, "A": {"park"},
                     "F": {"charge"}}  # fmt: skip
    one_track = {(g.start, g.end) for g in lay.segments if g.bidirectional}
    assert one_track in ({("B", "E")}, {("E", "B")})
    two_tracks = {(g.start, g.end) for g in lay.segments if {g.start, g.end} == {"D", "F"}}
    assert two_tracks == {("D", "F"), ("F", "D")}


def test_the_shop_runs_with_every_controller(tmp_path):
    for name in SHOP_FILES:
        shutil.copy(SHOP / name, tmp_path / name)
    cfg = runnable(tmp_path / "shop.sumocfg", say=lambda _: None)
    for k, controller in enumerate(sorted(registry())):
        result = run(RunConfig(cfg, controller=controller, duration=3600, seed=k,
                               settings=(("creation_rate", "0.005"),)))  # fmt: skip
        assert result.status == "ok", controller
        assert result.measures["transports_done"] >= 10, controller
        assert result.measures["collisions"] == result.measures["teleports"] == 0


def _blocks(kind: str) -> list[str]:
    return re.findall(rf"```{kind}\n(.*?)```", PAGE.read_text(), re.S)


def test_the_netgenerate_grid_as_the_page_says(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    commands = [line for block in _blocks("bash") for line in block.splitlines()]
    netgenerate = shlex.split(next(c for c in commands if c.startswith("netgenerate")))
    netgenerate[0] = str(Path(sumo.SUMO_HOME) / "bin" / "netgenerate")
    subprocess.run(netgenerate, check=True, capture_output=True)
    for block in _blocks("xml"):
        named = re.match(r"<!-- (\S+) -->\n", block)
        if named:
            (tmp_path / named.group(1)).write_text(block)
    agvsumo = [shlex.split(c)[3:] for c in commands
               if c.startswith("python -m agvsumo") and "grid" in c]  # fmt: skip
    assert [a[0] for a in agvsumo] == ["import", "run"]
    assert main(agvsumo[0]) == 0
    said = re.search(r"The import prints\s+`([^`]+)`", PAGE.read_text()).group(1)
    assert said in capsys.readouterr().out
    assert main([*agvsumo[1], "-q"]) == 0
    out = capsys.readouterr().out
    done = int(re.search(r"transports done\s+(\d+)", out).group(1))
    assert "status ok" in out and done > 0


def test_the_pictures_on_the_page_exist():
    pictures = re.findall(r"\]\((netedit/[^)]+\.png)\)", PAGE.read_text())
    assert len(pictures) == 6
    for picture in pictures:
        assert (ROOT / "docs" / picture).is_file(), picture
