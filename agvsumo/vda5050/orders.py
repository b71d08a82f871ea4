"""VDA 5050 orders against the layout (issue 18): parsed, checked, accepted as new orders or
as updates stitched onto the held one, or rejected with the specification's error.

Nodes are stations (``nodeId`` = station id), edges are directed segments between
consecutive nodes. The acceptance follows the specification's figure 8 (6.6.2) and its
rejections (6.6.4):

* not valid against the order schema, an id beyond uint32, no node: ``validationError``;
* a node that is no station, a node position off its station by more than its
  ``allowedDeviationXY`` (else :data:`POSITION_TOLERANCE`), an action it cannot run
  (anything but :data:`~agvsumo.vda5050.messages.ACTIONS` and the names given to them,
  6.6.4.2; with ``unknown="fail"`` such an order is taken and the action FAILED when
  due): ``orderError``, with the field as a reference;
* an edge whose nodes the layout does not join in that direction, or a new order that does
  not start where the AGV stands: ``noRouteError`` (our name: the specification's figure
  rejects, and names no error type for it);
* an update with a lower ``orderUpdateId`` than the held one, or one that does not continue
  the held order (its first node the held base's last node, or, the base done, the AGV's
  last node and sequence): ``orderUpdateError``; the same ``orderUpdateId`` again is ignored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import jsonschema

from agvsumo.layout import Layout
from agvsumo.vda5050.inbound import out_of_range, references
from agvsumo.vda5050.messages import ACTIONS, action_key, action_names, schema

POSITION_TOLERANCE = 0.5  # m, where a node gives no allowedDeviationXY


class Rejected(Exception):
    """An order not taken over; ``error`` is the state's errors entry."""

    def __init__(self, kind: str, description: str, references: tuple = ()):
        super().__init__(f"{kind}: {description}")
        self.error = (kind, "WARNING", description, references)


@dataclass(frozen=True)
class Action:
    id: str
    type: str  # as the master control named it (and the state reports it)
    params: dict = field(default_factory=dict, compare=False)
    kind: str = ""  # what it runs: one of ACTIONS ("": none, the order is rejected)


@dataclass(frozen=True)
class Step:
    """A node (``end`` is None) or an edge of an order."""

    id: str
    sequence: int
    released: bool
    actions: tuple[Action, ...] = ()
    start: str | None = None  # edges: startNodeId
    end: str | None = None  # edges: endNodeId


@dataclass(frozen=True)
class Order:
    id: str
    update_id: int
    nodes: tuple[Step, ...]
    edges: tuple[Step, ...]

    @cached_property  # (asked for each AGV every step)
    def base(self) -> tuple[Step, ...]:
        return tuple(n for n in self.nodes if n.released)

    @cached_property
    def base_sequences(self) -> tuple[int, ...]:
        return tuple(n.sequence for n in self.base)

    def stitched(self, update: Order) -> Order:
        """This order's base up to its last base node, then the update (whose first node
        is that node): the update's horizon replaces this one's."""
        last = self.base[-1].sequence
        nodes = tuple(n for n in self.nodes if n.sequence < last) + update.nodes
        edges = tuple(e for e in self.edges if e.sequence < last) + update.edges
        return Order(self.id, update.update_id, nodes, edges)


def _validators() -> dict[str, jsonschema.Validator]:
    """The 2.1.0 order schema, and for orders of version 2.0.x the same less the one
    thing 2.1 requires that 2.0 does not (an edge trajectory's ``degree``; agvsumo drives
    its straight segments and ignores trajectories anyway)."""
    v21 = jsonschema.Draft202012Validator(schema("order"))
    doc = schema("order")  # (a fresh copy: the validator keeps the other)
    trajectory = doc["properties"]["edges"]["items"]["properties"]["trajectory"]
    trajectory["required"] = [k for k in trajectory["required"] if k != "degree"]
    return {"2.1": v21, "2.0": jsonschema.Draft202012Validator(doc)}


_VALIDATORS = _validators()
_NAMES = action_names()


def parse(msg: dict, names: dict[str, str] = _NAMES) -> Order:
    """The order of a message, or :class:`Rejected` (``validationError``); ``names``:
    :func:`~agvsumo.vda5050.messages.action_names`."""
    version = str(msg.get("version", "")) if isinstance(msg, dict) else ""
    check = _VALIDATORS["2.0" if version.startswith("2.0") else "2.1"]
    problems = sorted(check.iter_errors(msg), key=lambda e: list(e.path))
    refs = references("order", msg, "orderId", "orderUpdateId") if isinstance(msg, dict) else ()
    if problems:
        where = "/".join(str(p) for p in problems[0].path) or "order"
        raise Rejected("validationError", f"{where}: {problems[0].message}", refs)
    if bad := out_of_range(msg):
        raise Rejected("validationError", bad, refs)
    if not msg["nodes"]:  # (the schema allows it; an order goes from its first node)
        raise Rejected("validationError", "nodes: an order has at least one node", refs)
    nodes = tuple(Step(n["nodeId"], n["sequenceId"], n["released"], _actions(n, names))
                  for n in sorted(msg["nodes"], key=lambda n: n["sequenceId"]))  # fmt: skip
    edges = tuple(Step(e["edgeId"], e["sequenceId"], e["released"], _actions(e, names),
                       e["startNodeId"], e["endNodeId"])
                  for e in sorted(msg["edges"], key=lambda e: e["sequenceId"]))  # fmt: skip
    return Order(msg["orderId"], msg["orderUpdateId"], nodes, edges)


def _actions(item: dict, names: dict[str, str]) -> tuple[Action, ...]:
    return tuple(Action(a["actionId"], a["actionType"],
                        {p["key"]: p["value"] for p in a.get("actionParameters", [])},
                        names.get(action_key(a["actionType"]), ""))
                 for a in item.get("actions", []))  # fmt: skip


def check_map(msg: dict, order: Order, layout: Layout, unknown: str = "reject") -> None:
    """Nodes are stations where the message puts them, edges segments, actions known
    (``unknown="fail"``: actions of other types are taken, to be FAILED when due)."""
    stations = layout.stations
    for raw in msg["nodes"]:
        sid = raw["nodeId"]
        if sid not in stations:
            raise Rejected("orderError", f"node {sid} is no station of the layout",
                           (("nodeId", sid),))  # fmt: skip
        pos = raw.get("nodePosition")
        if pos is not None:
            s, allowed = stations[sid], pos.get("allowedDeviationXY") or POSITION_TOLERANCE
            off = math.hypot(pos["x"] - s.x, pos["y"] - s.y)
            if off > allowed:
                at_xy = f"{pos['x']},{pos['y']}"
                raise Rejected("orderError", f"node {sid} is {off:.2f} m off its station",
                               (("nodeId", sid), ("nodePosition", at_xy)))  # fmt: skip
    by_seq = {n.sequence: n.id for n in order.nodes}
    for e in order.edges:
        joined = layout.graph.has_edge(e.start, e.end)  # (one graph edge per direction)
        between = by_seq.get(e.sequence - 1) == e.start and by_seq.get(e.sequence + 1) == e.end
        if not joined or not between:
            raise Rejected("noRouteError", f"edge {e.id}: no segment {e.start} -> {e.end} "
                           "between its nodes", (("edgeId", e.id),))  # fmt: skip
    for step in order.nodes + order.edges:
        for a in step.actions:
            if not a.kind and unknown == "reject":
                known = ", ".join(ACTIONS)
                raise Rejected("orderError", f"action {a.type!r} cannot be run ({known})",
                               (("actionId", a.id), ("actionType", a.type)))  # fmt: skip


def receive(msg: dict, layout: Layout, held: Order | None, busy: bool, at: str,
            last_sequence: int, names: dict[str, str] = _NAMES,
            unknown: str = "reject") -> Order | None:  # fmt: skip
    """The order to follow from now on, ``None`` for a duplicate to ignore, or
    :class:`Rejected`. ``busy``: the held order's base not yet done (nodes to traverse or
    actions not finished); ``at``, ``last_sequence``: the AGV's last node and its
    sequenceId."""
    order = parse(msg, names)
    check_map(msg, order, layout, unknown)
    refs = (("orderId", order.id), ("orderUpdateId", str(order.update_id)))
    if held is None or order.id != held.id:
        if busy:
            raise Rejected("orderUpdateError", f"order {held.id} is still running", refs)
        if order.nodes[0].id != at:
            raise Rejected("noRouteError", f"the order starts at {order.nodes[0].id}, the AGV "
                           f"stands at {at}", (*refs, ("nodeId", order.nodes[0].id)))  # fmt: skip
        return order
    if order.update_id < held.update_id:
        raise Rejected("orderUpdateError", f"orderUpdateId {order.update_id} is older than "
                       f"{held.update_id}", refs)  # fmt: skip
    if order.update_id == held.update_id:
        return None
    first = order.nodes[0]
    want = held.base[-1] if busy else Step(at, last_sequence, True)
    if (first.id, first.sequence) != (want.id, want.sequence):
        raise Rejected("orderUpdateError", f"the update starts at {first.id}/{first.sequence}, "
                       f"not at {want.id}/{want.sequence}", refs)  # fmt: skip
    return held.stitched(order) if busy else order
