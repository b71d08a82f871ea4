"""VDA 5050 messages a simulated AGV sends (issue 18, first part): the header, connection,
state, factsheet and visualization, as plain dicts ready for JSON. The specification and
its JSON schemas (2.1.0, MIT) are in ``shared/data/vda5050-2.1.0``; the tests validate
every message built here against them.

Both 2.0.0 and 2.1.0 are spoken: the ``version`` field carries the one chosen, the topics
the major version (``interface/v2/manufacturer/serialNumber/topic``). Each topic counts its
own ``headerId`` from 0, one up with every message sent on it (specification 6.2).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from datetime import UTC, datetime

from agvsumo.errors import AgvsumoError

VERSIONS = ("2.0.0", "2.1.0")
#: node and edge actions: pick and drop run as the dwell; the charging ones need batteries
#: on (``--set battery=1``) and a charge station; anything else is rejected with the order
ACTIONS = ("pick", "drop", "startCharging", "stopCharging")
#: other names of them: openTCS's default operations, so that a plant model imported from
#: openTCS runs unchanged (its driver sends the operation as the actionType)
ACTION_ALIASES = {"Load cargo": "pick", "Unload cargo": "drop", "CHARGE": "startCharging"}
#: instant actions (the charging ones run as node actions do, where the AGV stands)
INSTANT_ACTIONS = ("cancelOrder", "startPause", "stopPause", "factsheetRequest",
                   "stateRequest", "startCharging", "stopCharging")  # fmt: skip
CONNECTION_STATES = ("ONLINE", "OFFLINE", "CONNECTIONBROKEN")


@dataclass
class Vehicle:
    """One simulated AGV as VDA 5050 names it, and its header counters per topic."""

    serial: str
    manufacturer: str = "agvsumo"
    interface: str = "uagv"
    version: str = "2.1.0"
    counters: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        if self.version not in VERSIONS:
            raise AgvsumoError(f"--vda-version {self.version}: one of {', '.join(VERSIONS)}")

    def topic(self, name: str) -> str:
        major = self.version.split(".")[0]
        return f"{self.interface}/v{major}/{self.manufacturer}/{self.serial}/{name}"

    def header(self, topic: str, now: datetime) -> dict:
        """The header fields of the next message on ``topic`` (its headerId counted up)."""
        counter = self.counters.setdefault(topic, itertools.count())
        return {"headerId": next(counter), "timestamp": timestamp(now),
                "version": self.version, "manufacturer": self.manufacturer,
                "serialNumber": self.serial}  # fmt: skip


def action_names(extra: tuple[tuple[str, str], ...] = ()) -> dict[str, str]:
    """actionType (case and runs of spaces ignored) -> the action it runs: each of
    :data:`ACTIONS`, :data:`ACTION_ALIASES`, then ``extra`` (``--action NAME=ACTION``)."""
    table = {a: a for a in ACTIONS} | ACTION_ALIASES
    for name, kind in extra:
        if kind not in ACTIONS:
            raise AgvsumoError(f"--action {name}={kind}: ACTION must be one of "
                               f"{', '.join(ACTIONS)}")  # fmt: skip
        table[name] = kind
    return {action_key(k): v for k, v in table.items()}


def action_key(name: str) -> str:
    return " ".join(name.split()).casefold()


def timestamp(now: datetime) -> str:
    """ISO 8601 in UTC with milliseconds, as the specification's examples write it."""
    return now.astimezone(UTC).strftime("%Y-%m-%dT%H:%M:%S.") + f"{now.microsecond // 1000:03d}Z"


def connection(vehicle: Vehicle, state: str, now: datetime) -> dict:
    if state not in CONNECTION_STATES:
        raise ValueError(f"connectionState {state!r}")
    return vehicle.header("connection", now) | {"connectionState": state}


@dataclass(frozen=True)
class Snapshot:
    """What a state message reports of one AGV at one moment."""

    x: float
    y: float
    theta: float
    driving: bool
    last_node: str = ""
    last_node_sequence: int = 0
    order_id: str = ""
    order_update_id: int = 0
    node_states: tuple = ()  # (nodeId, sequenceId, released) still to traverse
    edge_states: tuple = ()  # (edgeId, sequenceId, released)
    action_states: tuple = ()  # (actionId, actionType, actionStatus, resultDescription)
    paused: bool = False
    velocity: float = 0.0  # m/s forward
    loaded: bool = False
    battery_pct: float = 100.0
    charging: bool = False
    errors: tuple = ()  # (errorType, errorLevel, description, references)
    map_id: str = "layout"


def state(vehicle: Vehicle, s: Snapshot, now: datetime) -> dict:
    """The state message of ``s`` (specification 6.10)."""
    return vehicle.header("state", now) | {
        "orderId": s.order_id,
        "orderUpdateId": s.order_update_id,
        "lastNodeId": s.last_node,
        "lastNodeSequenceId": s.last_node_sequence,
        "nodeStates": [{"nodeId": n, "sequenceId": q, "released": r}
                       for n, q, r in s.node_states],
        "edgeStates": [{"edgeId": e, "sequenceId": q, "released": r}
                       for e, q, r in s.edge_states],
        "driving": s.driving,
        "paused": s.paused,
        "actionStates": [_action_state(*a) for a in s.action_states],
        "batteryState": {"batteryCharge": round(s.battery_pct, 3), "charging": s.charging},
        "operatingMode": "AUTOMATIC",
        "errors": [_error(*e) for e in s.errors],
        "safetyState": {"eStop": "NONE", "fieldViolation": False},
        "agvPosition": _position(s),
        "velocity": {"vx": s.velocity, "vy": 0.0, "omega": 0.0},  # in the AGV's frame
        "loads": [{"loadId": f"{vehicle.serial}-load"}] if s.loaded else [],
    }  # fmt: skip


def visualization(vehicle: Vehicle, s: Snapshot, now: datetime) -> dict:
    return vehicle.header("visualization", now) | {"agvPosition": _position(s),
                                                   "velocity": {"vx": s.velocity}}  # fmt: skip


def _position(s: Snapshot) -> dict:
    return {"x": s.x, "y": s.y, "theta": _angle(s.theta), "mapId": s.map_id,
            "positionInitialized": True}  # fmt: skip


def _angle(theta: float) -> float:
    """Into -pi .. pi, as the schema bounds it."""
    return math.atan2(math.sin(theta), math.cos(theta))


def _action_state(action_id: str, action_type: str, status: str, result: str = "") -> dict:
    out = {"actionId": action_id, "actionType": action_type, "actionStatus": status}
    return out | ({"resultDescription": result} if result else {})


def _error(kind: str, level: str, description: str = "", references: tuple = ()) -> dict:
    out = {"errorType": kind, "errorLevel": level,
           "errorReferences": [{"referenceKey": k, "referenceValue": v}
                               for k, v in references]}  # fmt: skip
    return out | ({"errorDescription": description} if description else {})


def factsheet(vehicle: Vehicle, vtype: dict, state_interval: float = 30.0,
              layout=None) -> dict:  # fmt: skip
    """The factsheet (specification 6.15) of an AGV of SUMO vehicle type ``vtype`` (its
    ``length``, ``width``, ``maxSpeed``, ``accel`` and ``decel``), as agvsumo simulates it:
    a carrier on line-guided tracks, one load, pick and drop as node or edge actions; on
    ``layout``, named in its series description (its node ids are the layout's stations),
    whose fastest segment bounds its top speed."""
    header = vehicle.header("factsheet", datetime.now(UTC))
    # 2.0's schema spells it so (2.1 mended it); openTCS checks messages against 2.0's
    navigation = "PHYSICAL_LINDE_GUIDED" if vehicle.version == "2.0.0" else "PHYSICAL_LINE_GUIDED"
    num = lambda k: float(vtype[k])  # noqa: E731
    actions = [{"actionType": a, "actionScopes": ["NODE", "EDGE"],
                "actionDescription": f"{a} a packet (the run's dwell time; on an edge: at "
                                     "its start node)"}
               for a in ("pick", "drop")]  # fmt: skip
    actions += [{"actionType": a, "actionScopes": ["INSTANT", "NODE"],
                 "actionDescription": "on a charge station, batteries on"}
                for a in ("startCharging", "stopCharging")]  # fmt: skip
    actions += [{"actionType": a, "actionScopes": ["INSTANT"]}
                for a in INSTANT_ACTIONS if a not in ACTIONS]  # fmt: skip
    return header | {
        "typeSpecification": {"seriesName": "agvsumo simulated AGV",
                              "seriesDescription": _on(layout), "agvKinematic": "DIFF",
                              "agvClass": "CARRIER", "maxLoadMass": 100.0,
                              "localizationTypes": ["NATURAL"],
                              "navigationTypes": [navigation]},
        "physicalParameters": {"speedMin": 0.0, "speedMax": _top_speed(num("maxSpeed"), layout),
                               "accelerationMax": num("accel"),
                               "decelerationMax": num("decel"), "heightMin": 0.5,
                               "heightMax": 0.5,
                               "width": num("width"), "length": num("length")},
        "protocolLimits": {"maxStringLens": {}, "maxArrayLens": {},
                           "timing": {"minOrderInterval": 0.0,
                                      "minStateInterval": 0.0,
                                      "defaultStateInterval": state_interval}},
        "protocolFeatures": {"optionalParameters": [], "agvActions": actions},
        "agvGeometry": {},
        "loadSpecification": {"loadPositions": ["top"]},
    }  # fmt: skip


def _on(layout) -> str:
    if layout is None:
        return "a SUMO-driven AGV of agvsumo"
    return (
        f"a SUMO-driven AGV of agvsumo on layout {layout.name!r} ({len(layout.stations)} "
        f"stations, {len(layout.segments)} segments; node ids are its station ids)"
    )


def _top_speed(vmax: float, layout) -> float:
    """The vehicle type's top speed, or the fastest segment's limit if every segment has a
    lower one."""
    limits = [g.speed for g in layout.segments] if layout is not None else []
    if limits and all(v is not None for v in limits):
        return min(vmax, max(limits))
    return vmax


def schema(topic: str) -> dict:
    """The 2.1.0 JSON schema of ``topic`` (connection, state, order, ...), shipped with
    agvsumo (``schemas/``, MIT)."""
    import json
    from importlib import resources

    return json.loads((resources.files(__package__) / "schemas" / f"{topic}.schema.json")
                      .read_text())  # fmt: skip
