"""Time the conversion of a generated layout of about 2,000 stations and 2,500 segments.

``python tools/benchmarks/bench_convert.py``: prints the wall time of each stage (build and check of
the layout, netconvert, the converter's own checks) and the total, beside the time of
converting the warehouse in the same run, as a ratio. The goal (layouts issue): under 30 s
on a 2-core machine.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from agvsumo.layout.generate import grid_layout, warehouse_layout
from agvsumo.sumo.convert import build_net, check_network


def timed(fn, *args):
    t0 = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - t0


def bench(make) -> dict[str, float]:
    layout, t_layout = timed(make)
    with tempfile.TemporaryDirectory() as tmp:
        net = Path(tmp) / "net.xml"
        _, t_build = timed(build_net, layout, net)
        _, t_check = timed(check_network, layout, net)
    return {
        "stations": len(layout.stations),
        "segments": len(layout.segments),
        "layout_s": t_layout,
        "convert_s": t_build,  # netconvert plus the checks
        "check_s": t_check,  # the checks alone
    }


def main() -> int:
    rows = {"warehouse": bench(warehouse_layout), "grid": bench(grid_layout)}
    for name, r in rows.items():
        print(
            f"{name:10s} {r['stations']:5d} stations {r['segments']:5d} segments: "
            f"layout {r['layout_s']:.2f} s, convert {r['convert_s']:.2f} s "
            f"(of which checks {r['check_s']:.2f} s)"
        )
    g, w = rows["grid"], rows["warehouse"]
    total = g["layout_s"] + g["convert_s"]
    print(
        f"grid total {total:.2f} s (goal < 30 s); "
        f"{total / (w['layout_s'] + w['convert_s']):.1f}x the warehouse"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
