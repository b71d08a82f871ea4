"""A stand-in for SUMO that satisfies the fleet's driver protocol, for rule tests.

Each vehicle drives its route at 1 m/s, never past its hold stop, and stops ``GAP`` behind
the vehicle ahead on its edge (the car following that lanes rely on, as in SUMO); nothing
else keeps vehicles apart: whatever safety a test sees comes from the fleet's rules.
"""

from __future__ import annotations

import numpy as np

from agvsumo.fleet import Fleet, FleetSettings
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.sumo.driver import VehicleState
from agvsumo.world.recorder import Recorder
from agvsumo.world.transports import TransportBook

SPEED = 1.0  # m per step
GAP = 1.5  # m from a vehicle's front to the front of the one it follows (length + min gap)


class FakeDriver:
    def __init__(self, layout: Layout, starts: list[str]):
        self.length = {f"{u}__{v}": seg.length for u, v, seg in layout.directions()}
        self.veh: dict[str, dict] = {}
        for i, station in enumerate(starts):
            pred = next(iter(layout.graph.predecessors(station)))
            edge = f"{pred}__{station}"
            self.veh[f"agv{i}"] = {"route": [edge], "k": 0, "offset": self.length[edge],
                                   "hold": (edge, self.length[edge]), "odo": 0.0}  # fmt: skip

    def step(self) -> None:
        # car following: a vehicle stops GAP behind the front of the one ahead on its edge
        # (fronts as they were at the start of the step: the one ahead only gets further)
        fronts: dict[str, list[float]] = {}
        for v in self.veh.values():
            fronts.setdefault(v["route"][v["k"]], []).append(v["offset"])
        for v in self.veh.values():
            v["moved"] = 0.0
            if v.get("halted"):
                continue
            left = SPEED
            while left > 0:
                edge = v["route"][v["k"]]
                end = v["hold"][1] if edge == v["hold"][0] else self.length[edge]
                ahead = [f for f in fronts.get(edge, ()) if f > v["offset"] + 1e-9]
                if ahead:
                    end = min(end, min(ahead) - GAP)
                room = end - v["offset"]
                if room > left:
                    v["offset"] += left
                    v["odo"] += left
                    v["moved"] += left
                    break
                v["offset"] = max(v["offset"], end)
                v["odo"] += max(room, 0.0)
                v["moved"] += max(room, 0.0)
                left -= max(room, 0.0)
                at_end = v["offset"] >= self.length[edge] - 1e-9
                if edge == v["hold"][0] or v["k"] + 1 >= len(v["route"]) or not at_end:
                    break
                nxt = v["route"][v["k"] + 1]
                if any(f < GAP for f in fronts.get(nxt, ())):
                    break  # no room to enter the next edge
                v["k"] += 1
                v["offset"] = 0.0

    def _state(self, v: dict) -> VehicleState:
        edge = v["route"][v["k"]]
        stopped = edge == v["hold"][0] and v["offset"] >= v["hold"][1] - 1e-9
        still = stopped or v.get("halted", False) or v.get("moved", SPEED) < 1e-9
        return VehicleState(edge, v["offset"], stopped, 0.0 if still else SPEED)

    # ---------------------------------------------------------------- the protocol

    def vehicles(self, expected: int) -> dict[str, VehicleState]:
        return {vid: self._state(v) for vid, v in self.veh.items()}

    def rest(self, vid: str) -> None:
        pass

    def halt(self, vid: str) -> None:
        self.veh[vid]["halted"] = True

    def drive(self, vid, edges, hold_edge, hold_pos, hold) -> None:
        v = self.veh[vid]
        assert edges[0] == v["route"][v["k"]], "a route must start on the current edge"
        v["route"], v["k"], v["hold"] = list(edges), 0, (hold_edge, hold_pos)

    def count(self) -> int:
        return len(self.veh)

    def arrived(self) -> int:
        return 0

    def collisions(self) -> list:
        return []

    def teleports(self) -> int:
        return 0

    def odometer(self, vid: str) -> float:
        return self.veh[vid]["odo"]


class FakeRun:
    """A fleet on a layout driven by :class:`FakeDriver`, stepped by hand."""

    def __init__(self, layout: Layout, starts: list[str], **settings):
        self.layout = layout
        self.driver = FakeDriver(layout, starts)
        self.book = TransportBook(layout, 100.0, 1.0, np.random.default_rng(0))
        self.rec = Recorder()
        self.fleet = Fleet(layout, Distances(layout), self.driver, starts,
                           self.book, self.rec, FleetSettings(**settings))  # fmt: skip
        self.time = 0.0

    def step(self, decisions=()) -> None:
        self.driver.step()
        self.time += 1.0
        self.fleet.sync(self.time, 1.0)
        self.fleet.apply(list(decisions))
        self.fleet.advance()

    def events(self, kind: str) -> list[tuple]:
        return [e for e in self.rec.events if e[1] == kind]

    def at(self) -> list[str | None]:
        return [a.at for a in self.fleet.agvs]
