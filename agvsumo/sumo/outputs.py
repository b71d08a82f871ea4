"""SUMO's own outputs of a run, on request: ``run --sumo-output fcd,tripinfo --out DIR``.

Each name writes SUMO's output of that kind as ``DIR/NAME.xml``, so the tools a SUMO user
has (``sumolib``, ``traceExporter.py``, ``plotXMLAttributes.py``, netedit's data mode) work
on an agvsumo run. AGVs never arrive (each is kept in the simulation from start to end,
driven station by station), so trip and route outputs also write the unfinished ones.
``--sumo-arg "OPTION VALUE"`` (repeatable; split as a shell would, so
``--sumo-arg="--device.battery.probability 1"`` or ``--sumo-arg=--lateral-resolution=0.8``)
passes any other SUMO option as it is, except the ones the fleet depends on
(:data:`RESERVED`): those are a one-line error, as is an option SUMO does not know.
"""

from __future__ import annotations

import functools
import shlex
import subprocess
import tempfile
from importlib import metadata
from pathlib import Path

import sumo
from lxml import etree

from agvsumo.errors import AgvsumoError

SUMO_VERSION = metadata.version("eclipse-sumo")

#: name -> SUMO's options that write it (the file's path follows the first)
OUTPUTS: dict[str, tuple[str, ...]] = {
    "fcd": ("--fcd-output",),
    "tripinfo": ("--tripinfo-output", "--tripinfo-output.write-unfinished", "true"),
    "vehroute": ("--vehroute-output", "--vehroute-output.write-unfinished", "true"),
    "summary": ("--summary-output",),
    "stop": ("--stop-output",),
    "collision": ("--collision-output",),
    "emission": ("--emission-output",),
    "lanechange": ("--lanechange-output",),
    "queue": ("--queue-output",),
    "netstate": ("--netstate-dump",),
}

#: options agvsumo sets for the fleet's sake (routes, seed, end, no teleports, the GUI)
RESERVED = ("--route-files", "-r", "--seed", "--end", "--time-to-teleport", "-c",
            "--configuration-file", "--step-length", "--gui-settings-file", "--start",
            "--quit-on-end")  # fmt: skip


def sumo_args(outputs: str | None, extra: list[str], out: Path | None) -> tuple[str, ...]:
    """SUMO's command-line arguments for ``--sumo-output`` (comma-separated names, the
    files in ``out``) and ``--sumo-arg``, or a one-line error."""
    args: list[str] = []
    names = [n.strip() for n in (outputs or "").split(",") if n.strip()]
    if names and out is None:
        raise AgvsumoError("--sumo-output writes into the run's folder: give --out DIR too")
    for name in names:
        if name not in OUTPUTS:
            raise AgvsumoError(f"--sumo-output {name!r}: unknown (known: {', '.join(OUTPUTS)})")
        first, *rest = OUTPUTS[name]
        args += [first, str(Path(out) / f"{name}.xml"), *rest]
    for arg in extra:
        words = shlex.split(arg)
        for option in (w.split("=", 1)[0] for w in words if _is_option(w)):
            if option in RESERVED:
                raise AgvsumoError(f"--sumo-arg {arg!r}: agvsumo sets {option} itself (the "
                                   "fleet depends on it)")  # fmt: skip
            if option not in sumo_options():
                raise AgvsumoError(f"--sumo-arg {arg!r}: SUMO {SUMO_VERSION} has no option "
                                   f"{option} (sumo --help lists them)")  # fmt: skip
        args += words
    return tuple(args)


def _is_option(word: str) -> bool:
    return word.startswith("-") and not word[1:2].isdigit() and word[1:2] not in ("", ".")


@functools.cache
def sumo_options() -> frozenset[str]:
    """Every option of the ``sumo`` binary, as ``--name`` and its synonyms (``-c``), from
    the template SUMO writes (``sumo --save-template``)."""
    binary = Path(sumo.SUMO_HOME) / "bin" / "sumo"
    with tempfile.TemporaryDirectory() as tmp:
        template = Path(tmp) / "template.xml"
        subprocess.run([str(binary), "--save-template", str(template)], check=True,
                       capture_output=True)  # fmt: skip
        root = etree.parse(str(template)).getroot()
    names = set()
    for option in (e for group in root for e in group if isinstance(e.tag, str)):
        for name in [option.tag, *option.get("synonymes", "").split()]:
            names.add(f"-{name}" if len(name) == 1 else f"--{name}")
    return frozenset(names)
