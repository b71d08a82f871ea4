"""The command line: ``python tools/examples/opentcs_check.py [options]``; exit status 0 when every
check passed, 1 when one failed, 2 when it cannot run here, 130 when interrupted."""

from __future__ import annotations

import argparse
import shutil
import signal
import sys
import tempfile
from pathlib import Path

from . import CheckFailed, Unavailable
from . import __doc__ as package_doc
from .check import run_check
from .harness import AGVS, SPEED_FACTOR, TIMEOUT, Options, Result


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=package_doc.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    ap.add_argument("--agvs", type=int, default=AGVS, help=f"bridge AGVs and openTCS vehicles "
                    f"(at least 3; default {AGVS})")  # fmt: skip
    ap.add_argument("--speed-factor", type=float, default=SPEED_FACTOR,
                    help=f"the bridge's --speed-factor (default {SPEED_FACTOR:g})")  # fmt: skip
    ap.add_argument("--timeout", type=float, default=TIMEOUT,
                    help=f"wall seconds for the orders to end (default {TIMEOUT:g})")  # fmt: skip
    ap.add_argument("--opentcs", type=Path, default=None, help="the folder with openTCS's "
                    "build.sh (default: $AGVSUMO_OPENTCS, else ../shared/opentcs)")  # fmt: skip
    ap.add_argument("--kernel", type=Path, default=None,
                    help="a kernel folder already built (no build)")  # fmt: skip
    ap.add_argument("--work", type=Path, default=None, help="work folder (default: a new "
                    "temporary one, removed after a pass)")  # fmt: skip
    ap.add_argument("--keep", action="store_true", help="keep the work folder after a pass")
    ap.add_argument("--no-resend", action="store_true", help="do not send the withdrawal's "
                    "cancelOrder once more (openTCS's driver resends it only when a state "
                    "that does not show it yet crosses it)")  # fmt: skip
    return ap


def main(argv=None) -> int:
    ap = parser()
    args = ap.parse_args(argv)
    if args.agvs < 3 or args.agvs > 8:
        ap.error("--agvs: 3 to 8 (the plant model has 8 vehicles)")
    work = args.work or Path(tempfile.mkdtemp(prefix="opentcs-check-"))
    work.mkdir(parents=True, exist_ok=True)
    # SIGTERM as Ctrl-C: the processes are stopped on the way out
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    options = Options(args.agvs, args.speed_factor, args.timeout, args.opentcs,
                      not args.no_resend)  # fmt: skip
    try:
        result = run_check(options, work, args.kernel, lambda s: print(s, flush=True))
    except KeyboardInterrupt:
        print(f"opentcs_check: interrupted; everything stopped; work folder: {work}",
              file=sys.stderr)  # fmt: skip
        return 130
    except Unavailable as exc:
        print(f"opentcs_check: cannot run here: {exc}", file=sys.stderr)
        return 2
    except CheckFailed as exc:
        print(f"opentcs_check: FAIL: {exc}", file=sys.stderr)
        return 1
    return verdict(result, work, remove=not (args.keep or args.work))


def verdict(result: Result, work: Path, remove: bool) -> int:
    """Prints the verdict; the exit status. A pass removes the work folder if ``remove``;
    a failure keeps it and names it."""
    if result.ok:
        print(f"opentcs_check: PASS in {result.seconds:.0f} s")
        if remove:
            shutil.rmtree(work, ignore_errors=True)
        return 0
    print(f"opentcs_check: FAIL ({len(result.failures)} check(s)) in {result.seconds:.0f} s; "
          f"work folder kept: {work}")  # fmt: skip
    for f in result.failures:
        print(f"  - {f}")
    return 1
