"""Instructions per simulated step of CNET and the field method at 200 AGVs, by callgrind.

``python tools/benchmarks/bench_instructions.py [--from S] [--to S] [--controllers cnet field]``

Wall-clock timings on a shared machine swing by half from one minute to the next (see
``tools/benchmarks/bench.py``); the number of instructions a run executes does not. Each controller
runs the 2,060-station grid of ``tools/benchmarks/bench.py`` (200 AGVs, ``creation_rate`` 0.002)
under
valgrind's callgrind twice, for ``--from`` and for ``--to`` simulated seconds; the
difference is what the steps in between cost (start-up cancels out), printed per step and
as a ratio to the first controller, measured in the same run. Needs ``valgrind`` on the
PATH; the runs go in parallel, one per core, and take some minutes (callgrind is about 50
times slower than the run itself).

Instructions are not time: code that waits on memory (SUMO's step, with more AGVs on the
move) costs more time per instruction, so the wall-clock ratio comes out higher.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench import grid_scenario

ROOT = Path(__file__).resolve().parents[2]
RUN = """
import sys
from pathlib import Path
from agvsumo.sim.loop import RunConfig, run
cfg, controller, duration = sys.argv[1:4]
r = run(RunConfig(Path(cfg), controller=controller, agvs=200, duration=float(duration),
                  settings=(("creation_rate", "0.002"),)))
print(r.status)
"""


def instructions(cfg: Path, controller: str, duration: float) -> int:
    """Instructions callgrind counts for one whole run (start-up included)."""
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
         sys.executable, "-c", RUN, str(cfg), controller, str(duration)],
        capture_output=True, text=True, cwd=ROOT, check=True,
    )  # fmt: skip
    found = re.search(r"Collected : (\d+)", out.stderr)
    if not found:
        raise RuntimeError(f"callgrind printed no count for {controller}: {out.stderr[-300:]}")
    return int(found.group(1))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="start", type=float, default=300.0)
    parser.add_argument("--to", dest="end", type=float, default=900.0)
    parser.add_argument("--controllers", nargs="+", default=["cnet", "field"])
    args = parser.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("bench_instructions: valgrind is not on the PATH", file=sys.stderr)
        return 2
    if not 0 < args.start < args.end:
        print("bench_instructions: need 0 < --from < --to", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        cfg = grid_scenario(Path(tmp))
        jobs = [(c, d) for c in args.controllers for d in (args.start, args.end)]
        with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
            counts = dict(zip(jobs, pool.map(lambda j: instructions(cfg, *j), jobs), strict=True))
    steps = args.end - args.start
    per_step = {c: (counts[c, args.end] - counts[c, args.start]) / steps for c in args.controllers}
    first = args.controllers[0]
    print(f"grid, 200 AGVs, steps {args.start:g}-{args.end:g} s (1 s steps)")
    print(f"{'controller':10s} {'instructions/step':>18s} {'vs ' + first:>10s}")
    for c in args.controllers:
        print(f"{c:10s} {per_step[c]:18,.0f} {per_step[c] / per_step[first]:10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
