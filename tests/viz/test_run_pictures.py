"""Pictures of a finished run, as a user gets them: the files ``run --out`` writes for them,
``python -m agvsumo heatmap RUN_DIR -o PNG`` and ``animate RUN_DIR -o GIF``."""

import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest

from agvsumo.cli.main import main
from agvsumo.layout import read_layout, write_layout
from agvsumo.layout.generate import loops_and_corridor
from agvsumo.palette import COLOURS
from agvsumo.sim.gui import rgba
from agvsumo.sim.loop import RunConfig, run
from agvsumo.sim.outputs import write_outputs
from agvsumo.sim.track import ACTIVITIES
from agvsumo.sumo.convert import convert_layout


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """Two loops joined by a one-track corridor, 8 AGVs for 20 minutes: they queue."""
    tmp = tmp_path_factory.mktemp("heat")
    src = tmp / "loops.xml"
    write_layout(loops_and_corridor(), src)
    _, cfg = convert_layout(read_layout(src), tmp / "scenario", agvs=8)
    rate = (("creation_rate", "0.002"),)
    result = run(RunConfig(cfg, controller="cnet", agvs=8, duration=1200, seed=1,
                           settings=rate, positions_every=1.0))  # fmt: skip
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


def test_positions_follow_what_the_events_say(run_dir):
    folder, src, _ = run_dir
    pos = pd.read_csv(folder / "positions.csv")
    events = pd.read_csv(folder / "events.csv")
    assert len(pos) == 8 * 1200 and set(pos.activity) <= set(ACTIVITIES)
    assert {"idle", "to pick", "loaded", "dwelling", "waiting"} <= set(pos.activity)
    layout = read_layout(src)
    at = pos.set_index(["time", "agv"])
    for e in events[events.kind == "pickup"].head(10).itertuples():
        row = at.loc[(e.time + 2.0, e.agv)]  # picking up: 10 s at the pick station
        assert row.activity == "dwelling"
        st = layout.stations[e.station]
        assert abs(row.x - st.x) + abs(row.y - st.y) < 0.01  # (its hold stop: 1 mm short)
    for e in events[events.kind == "picked"].head(10).itertuples():
        later = pos[(pos.agv == e.agv) & (pos.time > e.time) & (pos.time <= e.time + 30)]
        assert "loaded" in set(later.activity) or "waiting" in set(later.activity)


def test_animate_writes_the_frames_asked_for(run_dir, tmp_path, capsys):
    from PIL import Image

    folder, _, _ = run_dir
    gif = tmp_path / "run.gif"
    assert main(["animate", str(folder), "-o", str(gif), "--from", "601", "--every", "60"]) == 0
    assert "(10 frames)" in capsys.readouterr().out
    im = Image.open(gif)
    assert im.n_frames == 10
    colours = set()
    for k in range(im.n_frames):
        im.seek(k)
        colours |= {c for _, c in im.convert("RGB").getcolors(1 << 20)}
    wanted = [COLOURS[a] for a in ("to pick", "loaded", "idle")]
    near = [min(sum(abs(a - b) for a, b in zip(c, rgba(w)[:3], strict=True)) for c in colours)
            for w in wanted]  # fmt: skip
    assert max(near) < 30, near


@pytest.mark.parametrize(("args", "needle"), [
    (["--fps", "0"], "--fps 0"),
    (["--from", "5000"], "no positions between 5000"),
])  # fmt: skip
def test_animate_errors_are_one_line(run_dir, tmp_path, capsys, args, needle):
    folder, _, _ = run_dir
    assert main(["animate", str(folder), "-o", str(tmp_path / "a.gif"), *args]) == 1
    err = capsys.readouterr().err
    assert needle in err and err.strip().count("\n") == 0
    assert not (tmp_path / "a.gif").exists()


def test_animate_needs_positions_and_a_known_format(run_dir, tmp_path, capsys):
    folder, _, _ = run_dir
    assert main(["animate", str(tmp_path), "-o", str(tmp_path / "a.gif")]) == 1
    assert "no positions.csv" in capsys.readouterr().err
    assert main(["animate", str(folder), "-o", str(tmp_path / "a.avi")]) == 1
    assert "write a .gif or an .mp4" in capsys.readouterr().err


def test_animate_writes_an_mp4_through_ffmpeg(run_dir, tmp_path, capsys):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg", reason="the video extra is missing")
    folder, _, _ = run_dir
    mp4 = tmp_path / "run.mp4"
    assert main(["animate", str(folder), "-o", str(mp4), "--every", "100", "--fps", "5"]) == 0
    frames, _ = imageio_ffmpeg.count_frames_and_secs(str(mp4))
    assert frames == 12 and "(12 frames)" in capsys.readouterr().out


def test_pictures_name_what_they_show(run_dir, tmp_path, monkeypatch):
    """Issue 30: heatmap panels have titles, plot RUN names the run, the animation's rings
    have a scale and no ring colour is near the charging AGV's colour."""
    import matplotlib.colors as mcolors
    from matplotlib.figure import Figure

    from agvsumo.palette import ring_colours
    from agvsumo.viz.animate import RING_SCALE

    texts = {}
    real = Figure.savefig

    def savefig(fig, path, *a, **k):
        titles = [ax.get_title() for ax in fig.axes] + [fig._suptitle.get_text()
                                                        if fig._suptitle else ""]  # fmt: skip
        labels = [t.get_text() for ax in fig.axes if ax.get_legend()
                  for t in ax.get_legend().get_texts()]  # fmt: skip
        texts[str(path).rsplit("/", 1)[-1]] = (titles, labels)
        return real(fig, path, *a, **k)

    monkeypatch.setattr(Figure, "savefig", savefig)
    folder, _, _ = run_dir
    assert main(["heatmap", str(folder), "-o", str(tmp_path / "heat.png")]) == 0
    titles, _ = texts["heat.png"]
    assert "where AGVs waited for a station" in titles and "which segments AGVs drove" in titles
    assert main(["plot", str(folder), "-o", str(tmp_path / "p")]) == 0
    (suptitle,) = [t for t in texts["over-time.png"][0] if t]
    assert suptitle == "run: loops, cnet, 8 AGVs, seed 1, 1200 s"
    charging = np.array(mcolors.to_rgb(COLOURS["charging"]))
    rings = ring_colours(np.arange(1, 11))[:, :3]
    assert np.linalg.norm(rings - charging, axis=1).min() > 0.5
    assert len(RING_SCALE) >= 3
