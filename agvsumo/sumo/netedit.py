"""``run`` on a SUMO configuration that ``convert`` did not write (one drawn in netedit).

Such a ``NAME.sumocfg`` has no ``NAME.agvsumo.toml`` beside it: its network (and the
stops of its additional files) is imported as a layout (:mod:`agvsumo.layout.importers.sumonet`)
and converted once into the folder ``NAME.agvsumo/`` beside it, which later runs reuse
while it is newer than the configuration, its network and its additional files.
"""

from __future__ import annotations

from pathlib import Path

from agvsumo.errors import AgvsumoError
from agvsumo.layout.importers import load_any
from agvsumo.layout.importers.sumonet import config_inputs
from agvsumo.sumo.convert import convert_import
from agvsumo.sumo.scenario import SETTINGS_SUFFIX


def settings_beside(cfg: Path) -> Path:
    return cfg.with_name(cfg.name.removesuffix(".sumocfg") + SETTINGS_SUFFIX)


def runnable(cfg: Path, say=print) -> Path:
    """``cfg`` itself if it is an agvsumo scenario (or not a file: the run says why), else
    the scenario converted from it, converting it if that is out of date."""
    if not cfg.is_file() or settings_beside(cfg).is_file():
        return cfg
    folder = cfg.with_name(cfg.name.removesuffix(".sumocfg") + ".agvsumo")
    done = sorted(folder.glob("*.sumocfg")) if folder.is_dir() else []
    if done and settings_beside(done[0]).is_file():
        built = done[0].stat().st_mtime
        if all(p.stat().st_mtime <= built for p in _sources(cfg) if p.is_file()):
            return done[0]
    result = load_any(cfg)
    _, _, converted = convert_import(result, folder / f"{result.layout.name}.xml", folder)
    say(f"{cfg}: no {settings_beside(cfg).name}; converted its network into {converted}")
    return converted


def _sources(cfg: Path) -> list[Path]:
    """The configuration and the files it names as input (net, additionals)."""
    try:
        net, additionals = config_inputs(cfg)
    except AgvsumoError:  # (importing it says what is wrong)
        return [cfg]
    return [cfg, net, *additionals]
