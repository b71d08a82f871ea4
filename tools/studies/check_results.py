"""Check that committed study rows reproduce: re-run them and compare, bit for bit.

``python tools/studies/check_results.py [SPEC ...] [--sample N] [--seed S] [--workers W] [--list]``

Every run of the specs (default: every ``specs/*.toml``) that has a row in its results file
is re-run as ``batch`` runs it (:func:`agvsumo.experiment.batch.one_run`) and compared with the row
(:func:`agvsumo.experiment.reproduce.differences`: status, profile, every measure the file has, the
per-run tables). All 1,093 committed rows take hours; ``--sample N`` checks N rows drawn at
random, anew each time unless ``--seed`` is given (the seed used is printed, so a failing
sample can be drawn again). ``.ci/run`` checks a sample of 6 after the soak tier, so over
many CI runs every row is checked without any one run taking long.

Prints one line per row checked (spec, controller, seed, settings, ok or what differs) and
a verdict; exit status 0 when every row checked reproduced, 1 when one did not.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from agvsumo.experiment.batch import one_run
from agvsumo.experiment.reproduce import Committed, committed_rows, differences

ROOT = Path(__file__).resolve().parents[2]


def choose(rows: list[Committed], sample: int | None, seed: int) -> list[Committed]:
    """``sample`` of ``rows`` drawn with ``seed`` (all of them without ``sample``)."""
    if sample is None or sample >= len(rows):
        return rows
    return random.Random(seed).sample(rows, sample)


def _label(c: Committed) -> str:
    r = c.run
    settings = " ".join(f"{k}={v}" for k, v in r.settings)
    fleet = f" agvs={r.agvs}" if r.agvs is not None else ""
    return (f"{c.spec.name}: {r.controller} seed={r.seed} {r.duration:g} s{fleet} "
            f"{r.profile}{' ' + settings if settings else ''}")  # fmt: skip


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("specs", nargs="*", type=Path)
    p.add_argument("--sample", type=int, help="check this many rows, drawn at random")
    p.add_argument("--seed", type=int, help="the sample's seed (default: drawn anew)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--list", action="store_true", help="list the rows it would check")
    a = p.parse_args(argv)
    specs = a.specs or sorted((ROOT / "specs").glob("*.toml"))
    missing = [s for s in specs if not s.is_file()]
    if missing:
        print(f"check_results: no such spec: {missing[0]}", file=sys.stderr)
        return 2
    rows = committed_rows(specs)
    seed = a.seed if a.seed is not None else random.SystemRandom().randrange(2**32)
    todo = choose(rows, a.sample, seed)
    print(f"{len(todo)} of {len(rows)} committed rows (sample seed {seed})", flush=True)
    if a.list:
        for c in todo:
            print(_label(c))
        return 0
    return _check(todo, a.workers)


def _check(todo: list[Committed], workers: int) -> int:
    t0, bad = time.perf_counter(), 0
    with ProcessPoolExecutor(workers) as pool:
        for c, row in zip(todo, pool.map(one_run, [c.run for c in todo]), strict=True):
            diff = differences(row, c.row)
            bad += bool(diff)
            print(f"{_label(c)}: {'; '.join(diff) if diff else 'ok'}", flush=True)
    verdict = "every row reproduced" if not bad else f"{bad} of {len(todo)} rows differ"
    print(f"{verdict} ({time.perf_counter() - t0:.0f} s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
