"""Heatmaps of a run: the files ``run --out`` writes for them and the picture, as a user
gets them: ``python -m agvsumo heatmap RUN_DIR -o PNG``."""

import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest

from agvsumo.cli import main
from agvsumo.convert import convert_layout
from agvsumo.generate import loops_and_corridor
from agvsumo.layout import read_layout, write_layout
from agvsumo.sim import RunConfig, run, write_outputs


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """Two loops joined by a one-track corridor, 8 AGVs for 20 minutes: they queue."""
    tmp = tmp_path_factory.mktemp("heat")
    src = tmp / "loops.xml"
    write_layout(loops_and_corridor(), src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=8)
    result = run(RunConfig(cfg, controller="cnet", agvs=8, duration=1200, seed=1,
                           settings=(("creation_rate", "0.002"),)))  # fmt: skip
    write_outputs(result, tmp / "run")
    return tmp / "run", src, result


def test_the_run_writes_time_per_station_and_passes_per_segment(run_dir):
    folder, src, result = run_dir
    stations = pd.read_csv(folder / "stations.csv")
    segments = pd.read_csv(folder / "segments.csv")
    layout = read_layout(src)
    assert list(stations.station) == list(layout.stations)
    # AGV time is standing or driving: the stations hold what is not driving
    idle = result.measures["idle_pct"] / 100 * 8 * 1200
    assert idle <= stations.occupied_s.sum() <= 8 * 1200
    assert stations.waited_for_s.sum() > 0 and stations.waiting_at_s.sum() > 0
    length = {(u, v): seg.length for u, v, seg in layout.directions()}
    driven = sum(length[(r["from"], r["to"])] * r.passes for _, r in segments.iterrows())
    assert 0 < driven <= result.measures["distance_m"]


def test_heatmap_draws_the_three_panels(run_dir, tmp_path, capsys):
    folder, _, _ = run_dir
    png = tmp_path / "heat.png"
    assert main(["heatmap", str(folder), "-o", str(png)]) == 0
    out = capsys.readouterr().out
    stations = pd.read_csv(folder / "stations.csv")
    worst = stations.loc[stations.waited_for_s.idxmax(), "station"]
    assert f"waited for most: {worst} " in out
    pixels = mpimg.imread(png)[..., :3]
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    assert ((r > 0.6) & (g < 0.35) & (b < 0.35)).sum() > 20  # waits: red
    assert ((b > 0.5) & (r < 0.3)).sum() > 20  # traffic: blue
    assert ((g > 0.4) & (r < 0.3) & (b < 0.4)).sum() > 20  # standing: green


def test_heatmap_errors_are_one_line(run_dir, tmp_path, capsys):
    folder, _, _ = run_dir
    assert main(["heatmap", str(tmp_path), "-o", str(tmp_path / "x.png")]) == 1
    assert "no stations.csv" in capsys.readouterr().err
    other = tmp_path / "other.xml"
    other.write_text('<layout name="o"><station id="a" x="0" y="0" type="pick"/>'
                     '<station id="b" x="9" y="0" type="drop"/>'
                     '<segment from="a" to="b" bidirectional="true"/></layout>')  # fmt: skip
    assert main(["heatmap", str(folder), "-o", str(tmp_path / "x.png"), "--layout",
                 str(other)]) == 1  # fmt: skip
    err = capsys.readouterr().err
    assert "is not in layout o" in err and err.strip().count("\n") == 0
    assert not (tmp_path / "x.png").exists()
    assert np.isfinite(pd.read_csv(folder / "stations.csv").occupied_s).all()
