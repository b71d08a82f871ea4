"""Writing a file so that a failed or interrupted write never leaves half of it."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path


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
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path
