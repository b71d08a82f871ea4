"""The processes the check starts (mosquitto, the bridge, the kernel), stopped however it
ends; and the local ports they listen on."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
from pathlib import Path

from . import CheckFailed


class Processes:
    """Every process started, stopped in reverse order however the check ends: the bridge
    with SIGTERM (it writes --out), the kernel's process group, mosquitto."""

    def __init__(self):
        self.procs: list[tuple[str, subprocess.Popen, bool]] = []  # (name, proc, own group)

    def start(self, name: str, cmd: list[str], log: Path, group: bool = False, **kw):
        f = open(log, "w")  # noqa: SIM115 (closed with the process)
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=group, **kw)  # fmt: skip
        f.close()
        self.procs.append((name, proc, group))
        return proc

    def check(self) -> None:
        """:class:`CheckFailed` when a process ended before it was stopped."""
        for name, proc, _ in self.procs:
            if proc.poll() is not None:
                raise CheckFailed(f"the {name} ended by itself (exit {proc.returncode})")

    def stop(self, name: str, timeout: float = 60) -> int | None:
        for i, (n, proc, group) in enumerate(self.procs):
            if n == name:
                del self.procs[i]
                return _stop(proc, group, timeout)
        return None

    def stop_all(self) -> None:
        while self.procs:
            name, proc, group = self.procs.pop()
            with contextlib.suppress(Exception):
                _stop(proc, group, 60 if name == "bridge" else 15)


def _signal(proc: subprocess.Popen, group: bool, sig: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        if group:
            os.killpg(proc.pid, sig)  # (its own session: pgid == pid)
        else:
            proc.send_signal(sig)


def _stop(proc: subprocess.Popen, group: bool, timeout: float) -> int:
    if proc.poll() is None:
        _signal(proc, group, signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            _signal(proc, group, signal.SIGKILL)
            proc.wait(10)
    if group:  # whatever else is left in the kernel's group
        _signal(proc, group, signal.SIGKILL)
    return proc.returncode


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def listening(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
        return True
    except OSError:
        return False
