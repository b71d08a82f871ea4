"""What the fleet promises, checked from SUMO's own positions each step (not from the
fleet's books): every AGV present, no teleport, no station covered by two AGVs' bodies, no
two AGVs driving the two directions of one two-way segment at once."""

import contextlib

from agvsumo.sumo import driver as sumo_module

BODY = 1.5  # m: AGV length + min gap


@contextlib.contextmanager
def recording():
    """Yields a list that collects ``(time, {vehicle: (edge, offset)}, teleports)`` after
    every SUMO step taken inside the block, read from SUMO directly."""
    steps = []
    original = sumo_module.Sumo.step

    def step(self):
        original(self)
        veh = self.api.vehicle
        states = {v: (veh.getRoadID(v), veh.getLanePosition(v)) for v in veh.getIDList()}
        steps.append((self.time, states, self.teleports()))

    sumo_module.Sumo.step = step
    try:
        yield steps
    finally:
        sumo_module.Sumo.step = original


def check_invariants(steps, layout, n_agvs):
    length = {(u, v): seg.length for u, v, seg in layout.directions()}
    bidi = {(u, v) for u, v, seg in layout.directions() if seg.bidirectional}
    assert steps, "no step was recorded"
    for time, states, teleports in steps:
        assert len(states) == n_agvs, f"t={time}: {len(states)} AGVs"
        assert teleports == 0
        owner = {}
        edges = {}  # directions driven by fronts that are not at the end (at a station)
        for vid, (edge, offset) in states.items():
            u, v = edge.split("__")
            at_end = offset >= length[u, v] - 0.5
            covered = [v] if at_end else []
            covered += [u] if offset < BODY else []
            for s in covered:
                assert owner.setdefault(s, vid) == vid, f"t={time}: {s} shared"
            if not at_end:
                edges.setdefault((u, v), []).append(vid)
        for u, v in edges:
            if (u, v) in bidi:
                assert (v, u) not in edges, f"t={time}: head-on on {u}-{v}"
