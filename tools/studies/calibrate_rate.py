"""How the default creation rate was chosen: CNET's busy share on the warehouse by rate.

``python tools/studies/calibrate_rate.py [--seeds 5] [--duration 7200] [--rates ...]`` runs CNET
with 14 AGVs on the shipped warehouse for each rate and seed (one process per run) and
prints the mean busy share (AGV time with a transport assigned or on board), its spread,
the throughput and the mean wait. The run issue asks for a fleet busy 60-80% of the time.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product
from pathlib import Path

import numpy as np

from agvsumo.sim.loop import RunConfig, run

ROOT = Path(__file__).resolve().parents[2]
WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"


def one(args: tuple[float, int, float]) -> tuple[float, int, dict]:
    rate, seed, duration = args
    result = run(RunConfig(WAREHOUSE, duration=duration, seed=seed,
                           settings=(("creation_rate", repr(rate)),)))  # fmt: skip
    return rate, seed, result.measures


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--duration", type=float, default=7200.0)
    parser.add_argument(
        "--rates", type=float, nargs="+", default=[0.00025, 0.0003, 0.00035, 0.0004, 0.00045]
    )
    args = parser.parse_args(argv)
    jobs = list(product(args.rates, range(args.seeds), [args.duration]))
    with ProcessPoolExecutor() as pool:
        results = list(pool.map(one, jobs))
    print(f"{'rate /s':>9s} {'busy %':>7s} {'sd':>5s} {'idle %':>7s} {'done/h':>7s} {'wait s':>7s}")
    for rate in args.rates:
        ms = [m for r, _, m in results if r == rate]
        busy = np.array([m["busy_pct"] for m in ms])
        print(f"{rate:9.5f} {busy.mean():7.1f} {busy.std(ddof=1):5.1f} "
              f"{np.mean([m['idle_pct'] for m in ms]):7.1f} "
              f"{np.mean([m['throughput_per_hour'] for m in ms]):7.1f} "
              f"{np.mean([m['wait_s'] for m in ms]):7.1f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
