"""What the check needs installed (a JDK, mvn, mosquitto, openTCS's ``build.sh``), and the
kernel's build with that script (idempotent, cached in ``~/.cache/agvsumo-opentcs``)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import time
from pathlib import Path

from . import ROOT, CheckFailed, Unavailable

#: lines of a failed build that say it could not reach Maven's registry
NO_NETWORK = re.compile(
    r"Could not transfer|Could not resolve|could not be resolved|No plugin found for prefix|"
    r"UnknownHost|Unknown host|"
    r"Network is unreachable|Temporary failure in name resolution|No route to host|"
    r"Connection (refused|timed out)|Failed to read artifact descriptor|Name or service not known",
    re.I,
)


def opentcs_dir() -> Path:
    """The folder with openTCS's ``build.sh``: ``$AGVSUMO_OPENTCS``, else ../shared/opentcs."""
    env = os.environ.get("AGVSUMO_OPENTCS")
    return Path(env) if env else ROOT.parent / "shared" / "opentcs"


def mosquitto_path() -> str | None:
    found = shutil.which("mosquitto")
    if found is None and os.access("/usr/sbin/mosquitto", os.X_OK):  # (Debian puts it there)
        found = "/usr/sbin/mosquitto"
    return found


def _javac_found() -> bool:
    homes = [os.environ.get("JAVA_HOME", ""), *map(str, Path("/usr/lib/jvm").glob("*"))]
    return shutil.which("javac") is not None or any(
        h and os.access(Path(h) / "bin" / "javac", os.X_OK) for h in homes
    )


def prerequisites(where: Path | None = None) -> Path:
    """The build script; :class:`Unavailable` where it, java, mvn or mosquitto is missing."""
    script = (where or opentcs_dir()) / "build.sh"
    found = {"java (a JDK)": _javac_found(), "mvn": shutil.which("mvn") is not None,
             "mosquitto": mosquitto_path() is not None}  # fmt: skip
    missing = [name for name, ok in found.items() if not ok]
    if missing:
        names = ", ".join(missing[:-1]) + " and " + missing[-1] if len(missing) > 1 else missing[0]
        raise Unavailable(f"{names} not installed")
    if not script.is_file():
        raise Unavailable(f"no openTCS build script at {script} (set AGVSUMO_OPENTCS)")
    return script


def build(script: Path, log=print) -> Path:
    """Runs openTCS's ``build.sh`` (idempotent, cached); returns the kernel folder.
    :class:`Unavailable` when it fails for lack of a JDK >= 21 or of network."""
    t = time.monotonic()
    env = {k: v for k, v in os.environ.items() if k != "JAVA"}
    try:
        r = subprocess.run(["bash", str(script)], capture_output=True, text=True, env=env,
                           timeout=1800)  # fmt: skip
    except subprocess.TimeoutExpired as exc:
        raise CheckFailed("the openTCS build took over 30 minutes") from exc
    out = re.sub(r"\x1b\[[0-9;]*m", "", r.stdout + r.stderr)  # (mvn's colours)
    if r.returncode != 0:
        raise _build_failure(r.returncode, out)
    done = re.search(r"done: (\S+) \(", r.stdout)
    if done is None or not (Path(done[1]) / "startKernel.sh").is_file():
        raise CheckFailed(f"the openTCS build wrote no kernel folder:\n{out[-2000:]}")
    log(f"kernel built in {time.monotonic() - t:.1f} s: {done[1]}")
    return Path(done[1])


def _build_failure(returncode: int, out: str) -> Exception:
    """Why the build failed: :class:`Unavailable` where this machine lacks a JDK >= 21 or
    network (nothing the project can fix), else :class:`CheckFailed` with the output's end."""
    if "no JDK >= 21" in out:
        return Unavailable("no JDK 21 or newer for the openTCS build (set JAVA_HOME)")
    net = [line.strip() for line in out.splitlines() if NO_NETWORK.search(line)]
    if net:
        return Unavailable(f"the openTCS build failed for lack of network: {net[0][:300]}")
    return CheckFailed(f"the openTCS build failed (exit {returncode}):\n{out[-3000:]}")
