"""Atomic writes: the file is whole or as it was, and no temporary file is left."""

import pytest

from agvsumo.errors import AgvsumoError
from agvsumo.files import write_atomically


def test_a_write_replaces_the_file(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")
    assert write_atomically(path, lambda p: p.write_text("new")) == path
    assert path.read_text() == "new" and sorted(tmp_path.iterdir()) == [path]


def test_a_failed_write_keeps_the_old_file_and_leaves_nothing(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")

    def half(p):
        p.write_text("ne")
        raise OSError("disk full")

    with pytest.raises(AgvsumoError, match=f"cannot write {path}: disk full"):
        write_atomically(path, half)
    assert path.read_text() == "old" and sorted(tmp_path.iterdir()) == [path]
