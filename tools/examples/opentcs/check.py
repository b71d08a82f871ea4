"""The whole check: the build (unless a kernel folder is given), the scenario, and every
process stopped however it ends; on a failure, what the kernel's and the bridge's logs said
last."""

from __future__ import annotations

import time
from pathlib import Path

from . import CheckFailed, Unavailable
from .build import build, mosquitto_path, prerequisites
from .harness import Options, Result
from .scenario import Check

#: the logs whose last such lines a failure's report names: (what, path in work, markers)
LOGS = (
    ("kernel", Path("kernel") / "kernel.out", ("SEVERE", "Exception")),
    ("bridge", Path("bridge.log"), ("Error", "Traceback", "error:")),
)


def run_check(options: Options, work: Path, kernel: Path | None = None, log=print) -> Result:
    """Builds (unless ``kernel`` is given), starts everything in ``work``, drives the
    scenario and stops everything; :class:`Unavailable` where it cannot run."""
    t = time.monotonic()
    if kernel is None:
        kernel = build(prerequisites(options.opentcs), log)
    elif mosquitto_path() is None:
        raise Unavailable("mosquitto not installed")
    check = Check(options, work, log)
    try:
        check.run(kernel)
    except CheckFailed as exc:
        check.fail(str(exc))
    finally:
        check.close()
    if check.failures:
        say_log_tails(check, work)
    return Result(not check.failures, check.lines, check.failures, time.monotonic() - t)


def say_log_tails(check: Check, work: Path) -> None:
    """The last few lines of each log in :data:`LOGS` that look like an error."""
    for what, rel, pick in LOGS:
        path = work / rel
        if path.is_file():
            lines = path.read_text(errors="replace").splitlines()
            for ln in [x for x in lines if any(p in x for p in pick)][-4:]:
                check.say(f"{what} log: {ln[:300]}")
