"""Field method against CNET on the warehouse (report 6.2.3, figure 6.3), with 95% intervals.

``python tools/studies/compare_controllers.py [--seeds 5] [--duration 7200] [--profile report]
[--set NAME=VALUE] [--out FILE.md]``

Runs both controllers with the defaults over the seeds (one process per run, in parallel),
then writes a Markdown table: per measure the mean and 95% confidence interval (Student t
over the seeds) of each controller, and CNET's difference from the field method in percent,
the form of the report's findings ("CNET's wait is 138% higher").
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from itertools import product
from pathlib import Path

import numpy as np
import pandas as pd

from agvsumo.errors import AgvsumoError
from agvsumo.experiment.summary import ci95
from agvsumo.profiles import profile_settings
from agvsumo.sim.loop import RunConfig, run

ROOT = Path(__file__).resolve().parents[2]
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"

#: (measure, label, the report's figure for CNET vs field, as CNET's % difference)
MEASURES = [
    ("wait_s", "average transport wait (s)", "+138%"),
    ("wait_all_s", "average wait, all transports, open ones so far (s)", ""),
    ("waiting", "average transports waiting", "+79%"),
    ("distance_ratio", "average distance ratio", "field 1.15, CNET 1"),
    ("considered", "average transports considered", "field 1.9, CNET 1"),
    ("idle_pct", "AGV time idle (%)", "field 0.3%"),
    ("busy_pct", "AGV time busy (%)", ""),
    ("distance_per_transport_m", "average distance per transport (m)", "+34%"),
    ("throughput_per_hour", "throughput (per hour)", "-27%"),
    ("transmissions_per_100_steps", "messages transmitted (per 100 steps)", ""),
    # the report counts a field message once per agent in range (4.3.1, figure 6.16)
    ("receptions_per_100_steps", "messages received (per 100 steps)", "field 1,036"),
    ("deadlocks", "deadlocks", ""),
    ("collisions", "collisions", ""),
    ("shared_station_steps", "steps with a shared station", ""),
    ("head_on_steps", "steps with AGVs head-on", ""),
    ("teleports", "teleports", ""),
]


def one(job: tuple[str, int, float, tuple, str]) -> tuple[str, int, dict, str]:
    controller, seed, duration, settings, profile = job
    result = run(RunConfig(WAREHOUSE, controller=controller, duration=duration, seed=seed,
                           settings=settings, profile=profile))  # fmt: skip
    return controller, seed, result.measures, result.status


def interval(values: np.ndarray) -> tuple[float, float]:
    """Mean and the half-width of its 95% confidence interval."""
    return float(values.mean()), ci95(pd.Series(values))


def table(results: list, seeds: int, duration: float, wall: float, settings=(),
          profile: str = "default") -> str:  # fmt: skip
    by = {c: [m for cc, _, m, _ in results if cc == c] for c in ("field", "cnet")}
    statuses = sorted({s for *_, s in results})
    lines = [
        f"Warehouse, 14 AGVs, profile {profile}, {seeds} seeds x {duration:.0f} s simulated per "
        f"controller ({wall:.0f} s wall on 2 cores); status of the runs: {', '.join(statuses)}"
        + (f"; settings {', '.join(f'{k}={v}' for k, v in settings)}." if settings else "."),
        "",
        "| measure | field (mean ± 95% CI) | CNET (mean ± 95% CI) | CNET vs field | report |",
        "|---|---|---|---|---|",
    ]
    for key, label, report in MEASURES:
        f_mean, f_half = interval(np.array([m[key] for m in by["field"]], dtype=float))
        c_mean, c_half = interval(np.array([m[key] for m in by["cnet"]], dtype=float))
        diff = f"{100 * (c_mean - f_mean) / f_mean:+.0f}%" if f_mean else "n/a"
        lines.append(f"| {label} | {f_mean:.2f} ± {f_half:.2f} | {c_mean:.2f} ± {c_half:.2f} "
                     f"| {diff} | {report} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--duration", type=float, default=7200.0)
    parser.add_argument("--out", type=Path, default=None, help="write the table here too")
    parser.add_argument("--profile", default="default", help="settings profile (default, report)")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a setting for both controllers (repeatable)",
    )
    args = parser.parse_args(argv)
    settings = tuple(tuple(s.split("=", 1)) for s in args.set)
    try:
        profile_settings(args.profile)  # an unknown name: one line, before any run starts
    except AgvsumoError as exc:
        parser.error(str(exc))
    jobs = list(product(["field", "cnet"], range(args.seeds), [args.duration], [settings],
                        [args.profile]))  # fmt: skip
    t0 = time.perf_counter()
    with ProcessPoolExecutor() as pool:
        results = list(pool.map(one, jobs))
    text = table(results, args.seeds, args.duration, time.perf_counter() - t0, settings,
                 args.profile)  # fmt: skip
    print(text)
    if args.out is not None:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
