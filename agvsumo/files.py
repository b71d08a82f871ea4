"""Writing a file so that a failed or interrupted write never leaves half of it, and
making the folders outputs go to, with one-line errors naming the path."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from pathlib import Path

from agvsumo.errors import AgvsumoError


def write_atomically(path: str | Path, write: Callable[[Path], object]) -> Path:
    """Call ``write`` on a temporary file beside ``path``, then put it in ``path``'s place.

    The temporary name carries the process id, so processes writing the same file at
    once (batch workers generating one demand) never write into each other's file; a
    failed write removes it and leaves ``path`` as it was.
    """
    path = Path(path)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        tmp.replace(path)
    except BaseException as exc:
        with contextlib.suppress(OSError):  # (no folder to remove it from, say)
            tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and not isinstance(exc, BrokenPipeError):
            raise AgvsumoError(f"cannot write {path}: {_why(exc, path.parent)}") from None
        raise
    return path


def make_dir(path: str | Path) -> Path:
    """``path`` as a folder, made with its parents if missing, or a one-line error that
    names it (a parent that is a file: ``-o README.md/x.png``)."""
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgvsumoError(f"cannot make the folder {path}: {_why(exc, path)}") from None
    return path


def _why(exc: OSError, path: Path) -> str:
    """What stands in the way of writing under ``path``: a part of it that is a file, or
    the system's word."""
    for part in [*reversed(path.parents), path]:
        if part.exists() and not part.is_dir():
            return f"{part} is a file, not a folder"
    return exc.strerror or str(exc)


def png_path(path: Path) -> Path:
    """``path``, with ``.png`` added where it has no suffix (matplotlib would add it)."""
    path = Path(path)
    return path if path.suffix else path.with_name(f"{path.name}.png")
