"""The GUI overlay's drawing commands, without a display: a stand-in for traci records what
the overlay asks sumo-gui to draw, step by step, from a fleet on the fake driver."""

from pathlib import Path
from types import SimpleNamespace

from fake_driver import FakeRun
from layouts import ring

from agvsumo.sim.gui import ACTIVITY_RGBA, PRIORITY_RGBA, Overlay, shot_size
from agvsumo.sim.track import ACTIVITIES
from agvsumo.world.view import Reroute


class Recorder:
    """traci's vehicle, polygon, poi and gui domains, keeping what is drawn."""

    def __init__(self):
        self.colours, self.polygons, self.pois, self.calls = {}, {}, {}, []
        self.vehicle = SimpleNamespace(setColor=self._colour)
        self.polygon = SimpleNamespace(
            add=self._add, remove=self._remove, setShape=self._shape, setColor=self._poly_colour
        )
        self.poi = SimpleNamespace(add=self._poi)
        self.gui = SimpleNamespace(
            setBoundary=lambda *a: self.calls.append(("frame", a)),
            screenshot=lambda *a: self.calls.append(("shot", a)),
        )

    def _poi(self, pid, x, y, colour, **kw):
        self.pois[pid] = (x, y, colour)

    def _colour(self, vid, rgba):
        self.colours[vid] = rgba

    def _add(self, pid, shape, colour, fill=False, **kw):
        assert pid not in self.polygons, pid
        self.polygons[pid] = (list(shape), colour)

    def _remove(self, pid):
        del self.polygons[pid]

    def _shape(self, pid, shape):
        self.polygons[pid] = (list(shape), self.polygons[pid][1])

    def _poly_colour(self, pid, colour):
        self.polygons[pid] = (self.polygons[pid][0], colour)


def test_the_overlay_draws_what_the_fleet_and_the_transports_do():
    lay = ring("gui", 6, types={"r2": 'type="pick"', "r5": 'type="drop"'})
    run = FakeRun(lay, ["r0", "r3"], park_after=1e9)
    api = Recorder()
    overlay = Overlay(api, lay, screenshots=((3.0, "x.png"),))
    t = run.book.create(SimpleNamespace(pick="r2", drop="r5", priority=7), 0.0)
    run.fleet.agvs[0].assigned = t.id  # as a controller would: agv0 heads for it
    controller = SimpleNamespace(gui_fields=lambda: ({t.id: 6.5}, {}))
    events = [(2.0, "deadlock", "agv0 agv1", None, "r1 r4", float("nan"))]
    run.step([Reroute("agv1", ("r4", "r5"))])
    for k in range(4):
        overlay.update(run.time, run.fleet, run.fleet.view(k, 1.0), controller, events)
        run.step()
    assert api.calls[0][0] == "frame"
    size = shot_size(run.fleet.layout)  # (the whole view, at SHOT_WIDTH pixels across)
    assert ("shot", ("View #0", str(Path("x.png").resolve()), *size)) in api.calls  # at 3 s
    # AGVs in the colours of what they do: agv1 drives to r5
    moving = ACTIVITY_RGBA[ACTIVITIES.index("moving")]
    assert api.colours["agv1"] == moving
    # the transport: a ring of its field's range round its pick station, by priority
    shape, colour = api.polygons[f"transport:{t.id}"]
    assert colour == PRIORITY_RGBA[6]
    r2 = lay.stations["r2"]
    assert all(abs(((x - r2.x) ** 2 + (y - r2.y) ** 2) ** 0.5 - 6.5) < 1e-6 for x, y in shape)
    # agv0's line to its transport, the held stations, the deadlock's stations
    line, _ = api.polygons["target:agv0"]
    assert line[1] == (r2.x, r2.y)
    assert {p for p in api.polygons if p.startswith("held:")} >= {"held:r0"}
    assert {p.split(":")[-1] for p in api.pois} == {"r1", "r4"}
    # once picked up (gone from the transports waiting) its ring and line go
    run.book.start_pick(t.id, "agv0", "r2")
    run.fleet.agvs[0].assigned = None
    overlay.update(run.time, run.fleet, run.fleet.view(9, 1.0), controller, events)
    assert f"transport:{t.id}" not in api.polygons and "target:agv0" not in api.polygons
    assert len(api.pois) == 2  # each deadlock drawn once
