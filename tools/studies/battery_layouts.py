"""Batteries on layouts that are not the shipped ones (issue 15): the traffic regression
layouts (``tests/data/traffic``) with the first half of their park stations made charge
stations (so chargers lie on through aisles, in blocks and on spurs), every controller
but the taxi, from 30% charged for three hours.

``python tools/studies/battery_layouts.py [--out DIR] [--workers N] [--seeds K ...] [--set
KEY=VALUE ...] [--tag TAG]`` writes the layouts and their scenarios under DIR (default
``/tmp/agvsumo-battery-layouts``), runs them as a batch for the seeds K (default 0 and 1)
with the battery settings given (into ``with-TAG.csv``: settings compared in one folder
share the runs without), the same again without batteries (for the traffic alone), and
prints, per controller, the runs that ended ok, the AGVs stranded, the lowest state of
charge and the transports done, apart for the layouts whose
chargers give less than their fleet draws standing (``short``: their fleets run down
whatever is done, :func:`agvsumo.world.battery.supply_warning`), and each run that stranded an
AGV with its deadlock count with and without batteries.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.layout import read_layout
from agvsumo.sumo.convert import convert_layout
from agvsumo.sumo.scenario import load_scenario
from agvsumo.world.battery import BatterySettings, supply_warning

ROOT = Path(__file__).resolve().parents[2]
TRAFFIC = ROOT / "tests" / "data" / "traffic"
CONTROLLERS = ["field", "cnet", "greedy", "central", "dyncnet"]


def with_chargers(text: str) -> str:
    """The layout's first half of its park stations (at least one) as charge stations."""
    parks = re.findall(r'<station id="([^"]+)"[^>]*type="park"', text)
    for p in parks[: max(1, len(parks) // 2)]:
        text = re.sub(rf'(<station id="{re.escape(p)}"[^>]*)type="park"', r'\1type="charge"', text)
    return text


def write_scenarios(out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    configs = []
    for src in sorted(TRAFFIC.glob("*.xml")):
        layout_file = out / src.name
        layout_file.write_text(with_chargers(src.read_text()))
        configs.append(convert_layout(read_layout(layout_file), out / "scenarios")[1])
    return configs


def fleet_and_chargers(cfg: Path) -> tuple[int, int]:
    """The scenario's fleet size and its charge stations."""
    scenario = load_scenario(cfg)
    return scenario.agvs, len(scenario.layout.charges)


def _spec(out: Path, configs: list[Path], battery: bool, seeds: list[int],
          extra: list[str] = (), tag: str = "") -> Path:  # fmt: skip
    name = ("with" + (tag and f"-{tag}")) if battery else "without"
    spec = out / f"{name}.toml"
    lines = [f"scenarios = {[str(c) for c in configs]!r}", f"controllers = {CONTROLLERS!r}",
             f"seeds = {seeds!r}", "duration = 10800", f'results = "{out / name}.csv"']  # fmt: skip
    if battery:
        lines += ["", "[set]", "battery = true", "battery_start_pct = 30.0", *extra]
    spec.write_text("\n".join(lines) + "\n")
    return spec


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("/tmp/agvsumo-battery-layouts"))
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1], help="default: 0 1")
    ap.add_argument("--set", dest="extra", action="append", default=[], metavar="KEY=VALUE",
                    help="a battery setting of the runs with batteries")  # fmt: skip
    ap.add_argument("--tag", default="", help="the runs with batteries go to with-TAG.csv "
                    "(those without are shared)")  # fmt: skip
    args = ap.parse_args(argv)
    configs = write_scenarios(args.out)
    frames = [read_results(run_batch(read_spec(_spec(args.out, configs, b, args.seeds,
                                                     args.extra if b else (), args.tag)),
                                     workers=args.workers)) for b in (True, False)]  # fmt: skip
    on, off = (f.assign(layout=f.scenario.map(lambda s: Path(s).stem)) for f in frames)
    short = {Path(c).stem: supply_warning(*fleet_and_chargers(c), BatterySettings())
             for c in configs}  # fmt: skip
    for name, warning in short.items():
        print(f"{name}: {warning or 'the chargers give more than the fleet draws standing'}")
    on = on.assign(supply=on.layout.map(lambda n: "short" if short[n] else "enough"))
    table = on.groupby(["supply", "controller"]).agg(
        runs=("status", "size"), ok=("status", lambda s: int((s == "ok").sum())),
        stranded=("stranded_agvs", "sum"), min_soc=("min_soc_pct", "min"),
        done=("transports_done", "sum"))  # fmt: skip
    print(table.to_string())
    both = on.merge(off, on=["layout", "controller", "seed"], suffixes=("", "_without"))
    hit = both[both.stranded_agvs > 0]
    print(hit[["layout", "controller", "seed", "status", "stranded_agvs", "deadlocks",
               "deadlocks_without"]].to_string(index=False))  # fmt: skip
    return 0


if __name__ == "__main__":
    pd.set_option("display.width", 200)
    sys.exit(main())
