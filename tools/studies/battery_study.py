"""The battery study (issue 15): the field method, CNET, central and dyncnet without and
with batteries, as a section of ``docs/results.md``.

``python tools/studies/battery_study.py [--workers N]`` runs ``specs/batteries.toml`` (finished runs
are reused) and prints the section; ``tools/studies/report_results.py`` puts it into
``docs/results.md``. It also runs each controller on the warehouse for eight hours with
batteries from full and plots the fleet's state of charge over time
(``docs/results/battery-soc.png``). Every figure is computed from the rows.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from charger_study import section as chargers_section  # beside this file
from charger_study import with_end_soc

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.experiment.summary import summarize
from agvsumo.sim.loop import RunConfig, run

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
FIGS = ROOT / "docs" / "results"
SHOWN = ["wait_all_s", "throughput_per_hour", "charging_pct", "min_soc_pct", "end_soc_pct",
         "stranded_agvs"]  # fmt: skip
CONTROLLERS = ["field", "cnet", "central", "dyncnet"]


def _cell(row, m: str) -> str:
    return "n/a" if pd.isna(row[m]) else f"{row[m]:.4g} ± {row[m + '_ci95']:.2g}"


def _table(s: pd.DataFrame) -> str:
    lines = ["| controller | load | batteries | " + " | ".join(SHOWN) + " |",
             "|" + "---|" * (len(SHOWN) + 3)]  # fmt: skip
    for _, row in s.iterrows():
        on = "yes" if row["battery"] else "no"
        cells = " | ".join(_cell(row, m) for m in SHOWN)
        lines.append(f"| {row['controller']} | {row['creation_rate']:g} | {on} | {cells} |")
    return "\n".join(lines)


def _costs(s: pd.DataFrame) -> list[str]:
    """Per controller and load: what batteries cost in throughput and wait (percent)."""
    out = []
    for (name, rate), rows in s.groupby(["controller", "creation_rate"], sort=False):
        rows = rows.set_index("battery")
        off, on = rows.loc[False], rows.loc[True]
        if pd.isna(on.throughput_per_hour):
            out.append(f"{name} at {rate:g}: no run with batteries ended ok")
            continue
        dt = 100 * (on.throughput_per_hour / off.throughput_per_hour - 1)
        dw = 100 * (on.wait_all_s / off.wait_all_s - 1)
        out.append(f"{name} at {rate:g}: throughput {dt:+.1f}%, wait {dw:+.1f}%")
    return out


def _per_controller(frame: pd.DataFrame, measure: str) -> str:
    on = frame[frame.battery.astype(bool) & (frame.status == "ok")]
    means = on.groupby("controller")[measure].mean()
    return ", ".join(f"{c} {means[c]:.0f}%" for c in CONTROLLERS if c in means)


def _throughput_line(s: pd.DataFrame) -> str:
    """Per load, each method's throughput with batteries, best first."""
    on = s[s.battery.astype(bool)]
    parts = []
    for rate, g in on.groupby("creation_rate"):
        g = g.sort_values("throughput_per_hour", ascending=False)
        runs = ", ".join(f"{r.controller} {r.throughput_per_hour:.1f}/h" for r in g.itertuples())
        parts.append(f"at {rate:g}: {runs}")
    return "; ".join(parts)


def _failures(frame: pd.DataFrame) -> str:
    """The runs with batteries that did not end ok, and the AGVs stranded in them, by
    controller and load."""
    on = frame[frame.battery.astype(bool)]
    bad = on[on.status != "ok"]
    if bad.empty:
        return "Every run with batteries ended ok, with no AGV stranded."
    parts = [
        f"{name} at {rate:g}: {len(g)} of 5 runs ({int(g.stranded_agvs.sum())} AGVs stranded)"
        for (name, rate), g in bad.groupby(["controller", "creation_rate"])
    ]
    return "Runs with batteries that ended in a stall, their AGVs run flat: " + "; ".join(
        parts) + "."  # fmt: skip


def _soc_plot(path: Path) -> Path:
    """Each controller's fleet over eight hours on the warehouse, batteries from full: the
    mean and the lowest state of charge."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for name in CONTROLLERS:
        result = run(RunConfig(ROOT / "scenarios" / "warehouse.sumocfg", controller=name,
                               duration=8 * 3600, settings=(("battery", "1"),)))  # fmt: skip
        s = result.samples
        line = ax.plot(s.time / 3600, s.soc_mean_pct, label=f"{name} (mean)")[0]
        ax.plot(s.time / 3600, s.soc_min_pct, color=line.get_color(), ls=":", lw=0.8)
    ax.axhline(15, color="grey", ls="--", lw=0.8)
    ax.set_xlabel("time (h)")
    ax.set_ylabel("state of charge (%): mean, and lowest (dotted)")
    ax.set_ylim(0, 100)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def section(workers: int | None = None, cluster: str | None = None) -> str:
    spec = read_spec(SPECS / "batteries.toml")
    frame = with_end_soc(read_results(run_batch(spec, workers=workers, cluster=cluster)))
    keys = ["controller", "creation_rate", "battery"]
    s = summarize(frame, SHOWN).sort_values(keys, key=lambda c: c.map(
        {n: i for i, n in enumerate(CONTROLLERS)}) if c.name == "controller" else c)  # fmt: skip
    FIGS.mkdir(parents=True, exist_ok=True)
    _soc_plot(FIGS / "battery-soc.png")
    stranded = int(frame[frame.battery.astype(bool)].stranded_agvs.sum())
    lines = [
        "## Batteries (issue 15)",
        "",
        f"`specs/batteries.toml`: {len(frame)} runs, the warehouse, 14 AGVs and 5 chargers, "
        "three loads on replayed demand, 5 seeds x 4 h, without and with batteries (from half "
        "charged, so that every AGV charges; defaults of [batteries.md](batteries.md)). "
        f"AGVs stranded over all runs with batteries: {stranded}. {_failures(frame)}",
        "",
        "What batteries cost each method (means over the seeds): " + "; ".join(_costs(s)) + ".",
        "",
        _table(s),
        "",
        "![state of charge over eight hours](results/battery-soc.png)",
        "",
        "The fleet's state of charge over eight hours from full, one run per method (seed 0, "
        "default load): the peers drive down to the critical level (dashed) before they "
        "charge; the field method's AGVs charge earlier, at free chargers they pass, so its "
        "fleet stays fuller.",
        "",
        "Reading the table: `end_soc_pct` is the fleet's mean state of charge at the end, "
        "from the energy accounts (start + charged - drawn); a method that ends emptier has "
        "borrowed from its batteries what it must charge later, which four hours from half "
        "charged do not show. Means over the loads with batteries, end state of charge: "
        + _per_controller(frame, "end_soc_pct")
        + "; time charging: "
        + _per_controller(frame, "charging_pct")
        + ". Throughput with batteries: "
        + _throughput_line(s)
        + ".",
        "",
        chargers_section(workers, cluster),
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args(argv)
    print(section(args.workers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
