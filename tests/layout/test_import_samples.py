"""The third-party samples (tests/data, copies of shared/data): openTCS's own plant model
sample and the nine examples of the LIF specification."""

import json
import math
from pathlib import Path

import pytest
from helpers import cli

from agvsumo.layout import parse_xml, read_layout
from agvsumo.layout.importers import load_any
from agvsumo.layout.importers.opentcs import parse_plant_model
from agvsumo.sim.loop import RunConfig, run

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
SAMPLE = DATA / "opentcs" / "PlantModelV7.sample.xml"
EXAMPLES = sorted((DATA / "lif").glob("example-*.lif.json"))


def one_line_error(proc) -> str:
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().count("\n") == 0, proc.stderr
    return proc.stderr


def test_opentcs_sample_parses_into_its_points_paths_and_locations():
    root = parse_xml(SAMPLE.read_bytes(), str(SAMPLE))
    draft = parse_plant_model(root, str(SAMPLE), [("v-operation", "pick")])
    points, paths = root.findall("point"), root.findall("path")
    assert list(draft.points) == [p.get("name") for p in points]
    for p in points:
        q = draft.points[p.get("name")]
        assert (q.x, q.y) == (float(p.get("positionX")) / 1000, float(p.get("positionY")) / 1000)
        assert ("park" in q.types) == (p.get("type") == "PARK_POSITION")
    usable = [
        p
        for p in paths
        if p.get("locked") == "false"
        and (int(p.get("maxVelocity")) > 0 or int(p.get("maxReverseVelocity")) > 0)
    ]
    assert 0 < len(usable) < len(paths)  # the sample has a locked path
    assert [t.element for t in draft.tracks] == [f"path {p.get('name')!r}" for p in usable]
    for t, p in zip(draft.tracks, usable, strict=True):
        assert t.length == pytest.approx(
            max(int(p.get("length")) / 1000, draft.straight(t.start, t.end))
        )
        assert t.speed == int(p.get("maxVelocity")) / 1000
    # the unlocked locations give their linked points the mapped type
    linked = {
        link.get("point")
        for loc in root.findall("location")
        if loc.get("locked") == "false"
        for link in loc.findall("link")
    }
    assert linked and {n for n, q in draft.points.items() if "pick" in q.types} == linked
    assert draft.agvs == len(root.findall("vehicle"))
    assert [b[0] for b in draft.blocks] == [b.get("name") for b in root.findall("block")]
    text = "\n".join(n.message for n in draft.notices())
    for needle in (
        "locked paths left out",
        "vehicle envelopes not used",
        "peripheral operations not used",
        "properties not used",
        "vehicle orientations not used",
        "maximum vehicle bounding boxes not used",
        "locked locations not used",
    ):
        assert needle in text


def test_opentcs_sample_is_no_runnable_layout_and_import_says_why(tmp_path):
    err = one_line_error(cli("import", SAMPLE, "-o", tmp_path / "s.xml"))
    assert f"{SAMPLE}: layout 'PlantModelV7' has no pick station" in err
    assert "'v-operation' (add --map NAME=TYPE)" in err
    err = one_line_error(
        cli("import", SAMPLE, "-o", tmp_path / "s.xml", "--map", "v-operation=pick")
    )
    assert "has no drop station" in err
    assert not (tmp_path / "s.xml").exists()


# why each LIF example is no runnable layout (None: it is one)
LIF_OUTCOMES = {
    "example-01": "has no pick station",  # one one-way edge, no actions
    "example-02": "has no pick station",  # two opposite edges, no actions
    "example-03": "has no pick station",  # rotations at the nodes
    "example-04": "has no pick station",  # rotation on the edges
    "example-05": "choose one with --layout",  # two layouts (levels)
    "example-06": "has no drop station",  # a pick station on a two-way edge
    "example-07": None,  # two loops through pick-and-drop nodes of a station
    "example-08": "has no pick station",  # vehicle type 1 only drops
    "example-09": "needs a positive length",  # a rotation between two nodes at one spot
}


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name.split(".")[0])
def test_each_lif_example_imports_or_is_refused_with_its_reason(path, tmp_path):
    assert len(EXAMPLES) == 9
    expected = LIF_OUTCOMES[path.name.split(".")[0]]
    out = tmp_path / "l.xml"
    proc = cli("import", path, "-o", out)
    if expected is not None:
        assert expected in one_line_error(proc) and not out.exists()
        return
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(path.read_text())
    (lay,) = doc["layouts"]
    layout = read_layout(out)
    assert [s.id for s in layout] == [n["nodeId"] for n in lay["nodes"]]
    for st, n in zip(layout, lay["nodes"], strict=True):
        assert (st.x, st.y) == (n["nodePosition"]["x"], n["nodePosition"]["y"])
        actions = {a["actionType"] for a in n["vehicleTypeNodeProperties"][0].get("actions", [])}
        assert st.types == actions & {"pick", "drop"}
    assert {(s.start, s.end) for s in layout.segments} == {
        (e["startNodeId"], e["endNodeId"]) for e in lay["edges"]
    }
    turned = [
        e["edgeId"]
        for e in lay["edges"]
        if e["vehicleTypeEdgeProperties"][0].get("vehicleOrientation", 0) != 0
    ]
    warnings = proc.stderr.strip().splitlines()
    assert all(w.startswith(f"agvsumo: warning: {path}") for w in warnings)
    assert any(all(f"edge {e!r}" in w for e in turned) for w in warnings)


def test_lif_example_05_has_two_levels_each_no_runnable_layout(tmp_path):
    path = DATA / "lif" / "example-05.lif.json"
    for layout_id in ("Layout_Ground_Level", "Layout_Upper_Level"):
        err = one_line_error(cli("import", path, "-o", tmp_path / "l.xml", "--layout", layout_id))
        assert f"layout {layout_id!r} has no pick station" in err


def test_lif_example_08_other_vehicle_type(tmp_path):
    path = DATA / "lif" / "example-08.lif.json"
    result = cli("import", path, "-o", tmp_path / "l.xml", "--vehicle-type", "Vehicle_Type_2")
    assert "has no drop station" in one_line_error(result)


def test_lif_example_07_converts_and_runs(tmp_path):
    path = DATA / "lif" / "example-07.lif.json"
    proc = cli("convert", path, "-o", tmp_path)
    assert proc.returncode == 0, proc.stderr
    cfg = tmp_path / "Layout_Ground_Level.sumocfg"
    result = run(RunConfig(cfg, duration=300, settings=(("creation_rate", "0.01"),)))
    assert result.status == "ok" and result.measures["transports_done"] >= 1
    assert result.measures["collisions"] == 0 and result.measures["deadlocks"] == 0
    assert load_any(path).layout == read_layout(tmp_path / "Layout_Ground_Level.xml")
    assert math.isfinite(result.measures["wait_s"])
