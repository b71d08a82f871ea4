"""Is there an X display sumo-gui can open? Asked before SUMO starts: without one, sumo-gui
retried for a minute and printed 180 lines of FOX and TraCI warnings, then "SUMO did not
start", whether DISPLAY was unset or named a display that is gone (a stale ssh one)."""

from __future__ import annotations

import os
import re
import socket
import struct
import sys

WHAT_TO_DO = ("run it under Xvfb (xvfb-run -a python -m agvsumo run ... --gui), or make "
              "pictures without one: animate (a GIF of the run), heatmap, run --out then "
              "plot")  # fmt: skip


def display_problem() -> str | None:
    """Why sumo-gui could not open a window here, or None (it can, or this is not an X11
    system: Wayland alone, macOS, Windows)."""
    if not sys.platform.startswith("linux"):
        return None
    display = os.environ.get("DISPLAY")
    if not display:
        return None if os.environ.get("WAYLAND_DISPLAY") else "no display (DISPLAY is not set)"
    m = re.fullmatch(r"(?:([^:/]*)/)?([^:]*):(\d+)(?:\.\d+)?", display)
    if m is None:
        return f"DISPLAY={display!r} is not a display name"
    host, number = m.group(2), int(m.group(3))
    if _reachable(host, number):
        return None
    return f"no X server answers at DISPLAY={display} (gone, or not reachable from here)"


def _reachable(host: str, number: int) -> bool:
    """An X server answers at ``host``:``number`` (its socket, or TCP port 6000 + number)."""
    if host in ("", "unix"):
        path = f"/tmp/.X11-unix/X{number}"
        for address in (path, "\0" + path):  # the file, and Linux's abstract socket
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
                s.settimeout(2.0)
                if _answers(s, address):
                    return True
        if host == "unix":
            return False
        host = "localhost"
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.settimeout(2.0)
        return _answers(s, (host, 6000 + number))


def _answers(s: socket.socket, address) -> bool:
    """The X11 connection set-up (little-endian, protocol 11.0, no authorisation) gets
    an X server's reply: failed (0), success (1) or authenticate (2). A port that accepts
    and says nothing, or something else, is no X server."""
    try:
        s.connect(address)
        s.sendall(b"l\x00" + struct.pack("<HHHH", 11, 0, 0, 0) + b"\x00\x00")
        return s.recv(1) in (b"\x00", b"\x01", b"\x02")
    except OSError:
        return False
