"""The charger study (issue 15): how many charge stations the warehouse's fleet needs before
charging stops limiting its throughput (fleet sizing with energy), as a section of
``docs/results.md``.

The shipped warehouse has five charge stations (c1-c5, dead-end spurs off the west
spine). Its variant ``networks/warehouse-chargers.xml`` makes the twelve parking sidings
k1-k12 charge stations too, listed after c1-c5, so that ``battery_chargers = N`` (the
first N in file order) uses c1-c5 first; the network, the start stations and so the runs
without batteries are the warehouse's own. ``specs/battery-chargers.toml`` runs the
field method, CNET and central for a day at the default load from 40% for N = 2 to 17;
``specs/battery-chargers-reference.toml`` the same without batteries. A day, because in
a short run a fleet lives off its batteries: in four hours from half charged, more
chargers meant less throughput for every method (AGVs charged what the run never needed).

``python tools/studies/charger_study.py [--workers N]`` (re)writes the variant when it is missing,
runs both specs (finished runs are reused) and prints the section;
``tools/studies/report_results.py`` puts it into ``docs/results.md`` (through
``tools/studies/battery_study.py``). Every figure is computed from the rows.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.layout import Layout, read_layout, write_layout
from agvsumo.sumo.convert import convert_layout
from agvsumo.sumo.scenario import load_scenario
from agvsumo.world.battery import BatterySettings

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "battery-chargers.toml"
BASE = ROOT / "specs" / "battery-chargers-reference.toml"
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
    write_layout(layout, LAYOUT, comment="tools/studies/charger_study.py: the warehouse, k1-k12 "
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


def with_end_soc(frame: pd.DataFrame) -> pd.DataFrame:
    """``end_soc_pct``: the fleet's mean state of charge at the end, from the energy
    accounts (start + charged - drawn, which they keep exactly: tests/fleet/test_energy.py)."""
    capacity = BatterySettings().capacity_kwh  # the spec keeps the default
    start = frame.battery_start_pct.astype(float)
    net = (frame.charged_kwh - frame.energy_kwh) / (frame.agvs.astype(float) * capacity)
    return frame.assign(end_soc_pct=start + 100 * net)


def _frames(workers: int | None, cluster: str | None) -> tuple[pd.DataFrame, pd.DataFrame]:
    rows = read_results(run_batch(read_spec(SPEC), workers=workers, cluster=cluster))
    base = read_results(run_batch(read_spec(BASE), workers=workers, cluster=cluster))
    return rows, base


def _means(rows: pd.DataFrame, base: pd.DataFrame) -> pd.DataFrame:
    """Per controller and N: throughput (and its share of the runs without batteries),
    AGVs stranded, wait, time charging and the fleet's state of charge at the end (from
    the energy accounts: start + charged - drawn)."""
    ref = base.groupby("controller").throughput_per_hour.mean()
    rows = with_end_soc(rows)
    g = rows.groupby(["controller", "battery_chargers"])
    means = g.agg(throughput=("throughput_per_hour", "mean"), stranded=("stranded_agvs", "mean"),
                  wait=("wait_all_s", "mean"), charging=("charging_pct", "mean"),
                  end_soc=("end_soc_pct", "mean")).reset_index()  # fmt: skip
    means["share"] = means.throughput / means.controller.map(ref)
    return means


def _plot(means: pd.DataFrame) -> None:
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.5, 6), sharex=True)
    for c in CONTROLLERS:
        m = means[means.controller == c]
        top.plot(m.battery_chargers, 100 * m.share, marker="o", label=c)
        bottom.plot(m.battery_chargers, m.end_soc, marker="o", label=c)
    top.axhline(100 * WITHIN, ls="--", c="grey", lw=0.8)
    for ax in (top, bottom):
        ax.axvline(5, ls=":", c="grey", lw=0.8)
        ax.grid(alpha=0.3)
    top.set_ylabel("throughput, % of no batteries")
    bottom.set_ylabel("state of charge at the end (%)")
    bottom.set_xlabel("charge stations in use (dotted: the shipped five)")
    top.legend()
    fig.tight_layout()
    FIG.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIG, dpi=110)
    plt.close(fig)


def _findings(means: pd.DataFrame) -> list[str]:
    out = []
    for c in CONTROLLERS:
        m = means[means.controller == c]
        ok = m[(m.share >= WITHIN) & (m.stranded == 0)].battery_chargers
        n = f"{int(ok.min())}" if len(ok) else f"more than {int(m.battery_chargers.max())}"
        cells = ", ".join(f"{int(r.battery_chargers)}: {100 * r.share:.0f}%"
                          + (f" and {r.stranded:g} stranded" if r.stranded else "")
                          for r in m.itertuples())  # fmt: skip
        out.append(f"{c} {n} ({cells})")
    return out


def _supply(rows: pd.DataFrame) -> str:
    """The fleet's mean draw over the day against what N chargers can deliver."""
    b = BatterySettings()
    hours = rows.duration.astype(float).iloc[0] / 3600
    draw = rows.groupby("controller").energy_kwh.mean() / hours
    net = b.charge_kw - b.base_w / 1000  # a charging AGV still draws its base load
    per = ", ".join(f"{c} {draw[c]:.2f} kW" for c in CONTROLLERS if c in draw)
    return (
        f"The fleet's mean draw over the day: {per} (energy drawn over the run). A charge "
        f"station delivers at most {net:.2f} kW net of a charging AGV's base load, so "
        f"{int(-(-draw.max() // net))} chargers at the very least, kept busy without a gap, "
        "cover the largest draw; AGVs that wait for a charger draw their base load "
        "meanwhile."
    )


def section(workers: int | None = None, cluster: str | None = None) -> str:
    if not LAYOUT.exists():
        write_variant()
    rows, base = _frames(workers, cluster)
    means = _means(rows, base)
    _plot(means)
    lines = [
        "### How many chargers (fleet sizing with energy)",
        "",
        f"`specs/battery-chargers.toml`: {len(rows)} runs of a day (24 h) at the default "
        "load, from 40% charged, on the warehouse variant whose twelve parking sidings are "
        "charge stations too (`networks/warehouse-chargers.xml`; `battery_chargers = N` "
        "uses c1-c5 first), against the same runs without batteries "
        f"(`specs/battery-chargers-reference.toml`, {len(base)} runs). AGVs stranded over "
        f"all runs: {int(rows.stranded_agvs.sum())}.",
        "",
        "The fewest charge stations at which throughput is within "
        f"{100 - 100 * WITHIN:.0f}% of the runs without batteries and no AGV is stranded "
        "(in brackets, by N: throughput as a share of no batteries, and AGVs stranded per "
        "run): " + "; ".join(_findings(means)) + ".",
        "",
        _supply(rows),
        "",
        "![throughput and the state of charge at the end against the number of charge "
        "stations](results/battery-chargers.png)",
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
