"""The command line: one-line errors, non-zero exits, the layout picture."""

from pathlib import Path

import pytest
from helpers import cli as run

ROOT = Path(__file__).resolve().parent.parent


def one_line_error(proc, code=None):
    assert proc.returncode != 0
    if code is not None:
        assert proc.returncode == code
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().count("\n") == 0, proc.stderr
    return proc.stderr


def test_show_draws_the_warehouse(tmp_path):
    out = tmp_path / "w.png"
    proc = run("show", "networks/warehouse.xml", "-o", out)
    assert proc.returncode == 0, proc.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000


@pytest.mark.parametrize(
    "args, needle",
    [
        (["convert", "missing.xml", "-o", "x"], "missing.xml: no such file"),
        (["show", "missing.xml", "-o", "x.png"], "missing.xml: no such file"),
        (["convert", "networks/warehouse.xml", "-o", "x", "--agvs", "0"], "'0'"),
        (["convert", "networks/warehouse.xml"], "-o/--out"),
        (["frobnicate"], "frobnicate"),
    ],
)
def test_bad_input_is_one_line(args, needle, tmp_path):
    args = [a if a != "x" else str(tmp_path / "x") for a in args]
    assert needle in one_line_error(run(*args))


def test_malformed_layout_is_one_line(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<layout name="b">\n  <station id="a" x="1" y="oops"/>\n</layout>\n')
    err = one_line_error(run("convert", bad, "-o", tmp_path / "o"), 1)
    assert f"{bad}:2:" in err and "'oops'" in err
    assert not (tmp_path / "o").exists()
