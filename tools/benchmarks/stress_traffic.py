"""Stress the fleet's traffic rules on many random layouts: stalls, deadlocks, invariants.

``python tools/benchmarks/stress_traffic.py [--layouts N] [--first K] [--duration S] [--workers W]
[--controllers cnet field ...] [--agvs N | --fill F] [--shape random|loops|spurgrid]``

Each layout comes from :func:`agvsumo.layout.generate.random_layout` with the seed ``K, K+1, ...``
(or is one of the named test layouts), is converted once, and is run with every controller
for ``--duration`` simulated seconds at a fleet of ``--agvs`` AGVs, or of ``--fill`` times
the largest fleet the traffic rules admit (default 1: the capacity itself). Printed: one
line per run that stalled, live-locked (the ``livelocks`` measure) or broke an invariant,
then totals per controller: runs, stalls, runs with a live-lock, deadlocks recorded per
simulated hour, transports done of those created, and the worst invariant counts. The exit
status is 1 if any run stalled or broke an invariant (live-locks are reported, not failed:
some layouts at high fleet densities still have them, see docs/running.md).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from agvsumo.errors import AgvsumoError
from agvsumo.layout import generate, read_layout, write_layout
from agvsumo.layout.topology import Topology
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sumo.convert import convert_layout

BAD = ("collisions", "shared_station_steps", "head_on_steps", "teleports")


def layout_for(shape: str, seed: int):
    if shape == "loops":
        return generate.loops_and_corridor()
    if shape == "spurgrid":
        return generate.spur_grid()
    rng = np.random.default_rng(seed)
    return generate.random_layout(generate.rng_chooser(rng), f"random{seed}")


def fleet_size(layout, args) -> int:
    if args.agvs:
        return args.agvs
    return max(1, int(Topology(layout).capacity * args.fill))


def one_layout(job) -> list[dict]:
    shape, seed, args = job
    rows = []
    with tempfile.TemporaryDirectory(prefix="agvsumo-stress-") as tmp:
        layout = layout_for(shape, seed)
        src = Path(tmp) / f"{layout.name}.xml"
        write_layout(layout, src)
        n = fleet_size(layout, args)
        _, cfg = convert_layout(read_layout(src), Path(tmp) / "scenario", agvs=n)
        for controller in args.controllers:
            row = {"layout": layout.name, "stations": len(layout.stations), "controller":
                   controller, "agvs": n}  # fmt: skip
            try:
                result = run(RunConfig(cfg, controller=controller, agvs=n,
                                       duration=args.duration, seed=seed))  # fmt: skip
            except AgvsumoError as exc:
                rows.append({**row, "status": f"error: {exc}"})
                continue
            m = result.measures
            rows.append({**row, "status": result.status, "simulated_s": m["simulated_s"],
                         "deadlocks": m["deadlocks"], "livelocks": m["livelocks"],
                         "created": m["transports_created"], "done": m["transports_done"],
                         **{k: m.get(k, 0.0) for k in BAD}})  # fmt: skip
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=20)
    parser.add_argument("--first", type=int, default=0, help="seed of the first layout")
    parser.add_argument("--duration", type=float, default=3600.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--controllers", nargs="+",
                        default=["cnet", "field", "greedy", "central", "dyncnet"])  # fmt: skip
    parser.add_argument("--agvs", type=int, default=0, help="fleet size (default: --fill)")
    parser.add_argument("--fill", type=float, default=1.0, help="share of the capacity")
    parser.add_argument("--shape", choices=["random", "loops", "spurgrid"], default="random")
    args = parser.parse_args(argv)
    jobs = [(args.shape, args.first + k, args) for k in range(args.layouts)]
    rows: list[dict] = []
    with ProcessPoolExecutor(args.workers) as pool:
        for found in pool.map(one_layout, jobs):
            for r in found:
                bad = r["status"] != "ok" or any(r.get(k, 0) for k in BAD)
                if bad or r.get("livelocks"):
                    print(" ".join(f"{k}={v}" for k, v in r.items()), flush=True)
            rows.extend(found)
    failed = False
    for c in args.controllers:
        mine = [r for r in rows if r["controller"] == c]
        ran = [r for r in mine if "simulated_s" in r]
        hours = sum(r["simulated_s"] for r in ran) / 3600 or 1.0
        stalls = sum(r["status"] != "ok" for r in mine)
        worst = {k: max((r.get(k, 0) for r in ran), default=0) for k in BAD}
        failed |= stalls > 0 or any(worst.values())
        print(f"{c:8s} runs {len(mine):4d}  stalls {stalls:3d}  live-locked "
              f"{sum(r['livelocks'] > 0 for r in ran):3d}  deadlocks/h "
              f"{sum(r['deadlocks'] for r in ran) / hours:6.2f}  done "
              f"{sum(r['done'] for r in ran):7.0f} of {sum(r['created'] for r in ran):7.0f}"
              "  worst "
              + " ".join(f"{k}={v:g}" for k, v in worst.items()))  # fmt: skip
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
