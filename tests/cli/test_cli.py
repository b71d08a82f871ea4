"""The command line: one-line errors, non-zero exits, the layout picture."""

from pathlib import Path

import pytest
from helpers import cli as run

ROOT = Path(__file__).resolve().parents[2]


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


def test_show_marks_dead_end_regions_and_blocks(tmp_path):
    """random12 has two dead-end regions (mouths a1_0, a2_0), a single-vehicle block and a
    same-direction block: the picture has their colours there, and show says what the
    traffic rules make of the layout (its capacity)."""
    import matplotlib.image as mpimg

    out = tmp_path / "r.png"
    proc = run("show", "tests/data/traffic/random12.xml", "-o", out, "--no-labels")
    assert proc.returncode == 0, proc.stderr
    assert "2 dead-end regions" in proc.stdout and "capacity 15 AGVs" in proc.stdout
    rgb = mpimg.imread(out)[..., :3]
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    violet = (abs(r - 0.49) < 0.08) & (abs(g - 0.34) < 0.08) & (abs(b - 0.76) < 0.08)
    halo = (b > 0.85) & (r > 0.8) & (g > 0.78) & (g < 0.9) & (b - g > 0.04)  # pale violet
    pink = (r > 0.95) & (g > 0.75) & (g < 0.9) & (b > 0.75) & (b < 0.9) & (r - b > 0.08)
    assert violet.sum() > 30 and halo.sum() > 100 and pink.sum() > 100
    plain = tmp_path / "plain.png"
    run("show", "networks/warehouse.xml", "-o", plain, "--no-labels")
    rgb = mpimg.imread(plain)[..., :3]
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    assert ((abs(r - 0.49) < 0.08) & (abs(g - 0.34) < 0.08) & (abs(b - 0.76) < 0.08)).sum() > 0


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
