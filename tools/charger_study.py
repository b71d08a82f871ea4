"""The charger study (issue 15): how many charge stations the warehouse's fleet needs before
charging stops limiting its throughput (fleet sizing with energy), as a section of
``docs/results.md``.

The shipped warehouse has five charge stations (c1-c5, dead-end spurs off the west
spine). Its variant ``networks/warehouse-chargers.xml`` makes the twelve parking sidings
k1-k12 charge stations too, listed after c1-c5, so that ``battery_chargers = N`` (the
first N in file order) uses c1-c5 first; the network, the start stations and so the runs
without batteries are the warehouse's own. ``specs/battery-chargers.toml`` runs the
field method, CNET and central at the default and heavy loads from a half-charged start
for N = 1 to 17; the runs without batteries come from ``specs/batteries.toml``.

``python tools/charger_study.py [--workers N]`` (re)writes the variant when it is missing,
runs the spec (finished runs are reused) and prints the section;
``tools/report_results.py`` puts it into ``docs/results.md``. Every figure is computed
from the rows.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from agvsumo.batch import read_spec, run_batch
from agvsumo.convert import convert_layout
from agvsumo.layout import Layout, read_layout, write_layout
from agvsumo.results import read_results
from agvsumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "specs" / "battery-chargers.toml"
BASE = ROOT / "specs" / "batteries.toml"
LAYOUT = ROOT / "networks" / "warehouse-chargers.xml"
FIG = ROOT / "docs" / "results" / "battery-chargers.png"
CONTROLLERS = ["field", "cnet", "central"]
WITHIN = 0.95  # "no longer limited": mean throughput within 5% of the runs without batteries


def variant() -> Layout:
    """The warehouse with its parking sidings as charge stations, after c1-c5."""
    shipped = read_layout(ROOT / "networks" / "warehouse.xml")
    stations = list(shipped.stations.values())
    parks = [s for s in stations if s.types == frozenset({"park"})]
    rest = [s for s in stations if s not in parks]
    extra = [dataclasses.replace(s, types=frozenset({"park", "charge"})) for s in parks]
    return Layout.build("warehouse-chargers", rest + extra, shipped.segments,
                        source=str(LAYOUT))  # fmt: skip


def write_variant() -> Path:
    """Write the variant's layout and scenario (the warehouse's fleet and start stations)."""
    layout = variant()
    write_layout(layout, LAYOUT, comment="tools/charger_study.py: the warehouse, k1-k12 "
                 "also charge stations (after c1-c5)")  # fmt: skip
    shipped = load_scenario(ROOT / "scenarios" / "warehouse.sumocfg")
    _, cfg = convert_layout(read_layout(LAYOUT), ROOT / "scenarios", ROOT / "networks",
                            agvs=len(shipped.start))  # fmt: skip
    toml = cfg.with_suffix(".agvsumo.toml")
    quoted = ", ".join(f'"{s}"' for s in shipped.start)
    lines = [f"start = [{quoted}]" if ln.startswith("start = ") else ln
             for ln in toml.read_text().splitlines()]  # fmt: skip
    toml.write_text("\n".join(lines) + "\n")
    # the same vehicles in the same order as the warehouse's (the same network)
    shutil.copyfile(ROOT / "scenarios" / "warehouse.rou.xml", cfg.with_suffix(".rou.xml"))
    return cfg


def _frames(workers: int | None, cluster: str | None) -> tuple[pd.DataFrame, pd.DataFrame]:
    spec = read_spec(SPEC)
    rows = read_results(run_batch(spec, workers=workers, cluster=cluster))
    base = read_results(Path(read_spec(BASE).results))
    base = base[~base.battery.astype(bool) & base.controller.isin(CONTROLLERS)
                & base.creation_rate.isin(rows.creation_rate.unique())]  # fmt: skip
    return rows, base


def _needed(rows: pd.DataFrame, base: pd.DataFrame) -> pd.DataFrame:
    """Per controller and load: mean throughput and stranded AGVs by N, and the least N
    whose throughput is within :data:`WITHIN` of the runs without batteries."""
    ref = base.groupby(["controller", "creation_rate"]).throughput_per_hour.mean()
    g = rows.groupby(["controller", "creation_rate", "battery_chargers"])
    means = g.agg(throughput=("throughput_per_hour", "mean"), stranded=("stranded_agvs", "sum"),
                  wait=("wait_all_s", "mean")).reset_index()  # fmt: skip
    keys = zip(means.controller, means.creation_rate, strict=True)
    means["share"] = means.throughput / [ref[k] for k in keys]
    return means


def _plot(means: pd.DataFrame) -> None:
    loads = sorted(means.creation_rate.unique())
    fig, axes = plt.subplots(1, len(loads), figsize=(5 * len(loads), 3.6), sharey=True)
    for ax, load in zip(axes, loads, strict=True):
        for c in CONTROLLERS:
            m = means[(means.controller == c) & (means.creation_rate == load)]
            ax.plot(m.battery_chargers, 100 * m.share, marker="o", label=c)
        ax.axhline(100 * WITHIN, ls="--", c="grey", lw=0.8)
        ax.axvline(5, ls=":", c="grey", lw=0.8)
        ax.set_title(f"creation rate {load:g}")
        ax.set_xlabel("charge stations in use")
    axes[0].set_ylabel("throughput, % of no batteries")
    axes[0].legend()
    fig.tight_layout()
    FIG.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIG, dpi=110)
    plt.close(fig)


def _findings(means: pd.DataFrame) -> list[str]:
    out = []
    for (c, load), m in means.groupby(["controller", "creation_rate"]):
        ok = m[(m.share >= WITHIN) & (m.stranded == 0)].battery_chargers
        n = f"{int(ok.min())}" if len(ok) else f"more than {int(m.battery_chargers.max())}"
        at5 = m[m.battery_chargers == 5]
        five = f"{100 * at5.share.iloc[0]:.0f}%" if len(at5) else "n/a"
        out.append(f"{c} at {load:g}: {n} (with the shipped five: {five})")
    return out


def section(workers: int | None = None, cluster: str | None = None) -> str:
    if not LAYOUT.exists():
        write_variant()
    rows, base = _frames(workers, cluster)
    means = _needed(rows, base)
    _plot(means)
    stranded = int(rows.stranded_agvs.sum())
    lines = [
        "### How many chargers (fleet sizing with energy)",
        "",
        f"`specs/battery-chargers.toml`: {len(rows)} runs on the warehouse variant whose "
        "twelve parking sidings are charge stations too (`networks/warehouse-chargers.xml`, "
        "`battery_chargers = N` uses c1-c5 first), the default and heavy loads, from half "
        "charged, 4 h, replayed demand, against the same runs without batteries. AGVs "
        f"stranded over all runs: {stranded}.",
        "",
        "The fewest charge stations at which throughput is within "
        f"{100 - 100 * WITHIN:.0f}% of the runs without batteries and no AGV is stranded: "
        + "; ".join(_findings(means))
        + ".",
        "",
        "![throughput against the number of charge stations](results/battery-chargers.png)",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--variant", action="store_true", help="rewrite the variant and stop")
    args = ap.parse_args(argv)
    if args.variant:
        print(f"wrote {write_variant()}")
        return 0
    print(section(args.workers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
