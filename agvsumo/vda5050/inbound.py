"""What a master control sends, made safe before an AGV reads it (issue 33).

Every payload on an AGV's ``order`` and ``instantActions`` topics passes, in the
simulation's thread (the MQTT network threads only queue the bytes), through:

1. **limits before parsing**: at most :data:`MAX_BYTES` bytes and :data:`MAX_DEPTH`
   levels of nesting (counted on the raw bytes, strings left out), so no payload can
   exhaust memory or Python's recursion (a JSON array nested 10,000 deep ended an AGV's
   network thread before: RecursionError in ``json.loads``);
2. **JSON**, an object;
3. **liberal reading of what real clients send** (:func:`normalise`): ``null`` for an
   optional field, as VDA 5050 2.0's schemas allow and Java clients (openTCS's driver,
   Jackson) write, is taken as the field left out; the instant actions' array under
   ``instantActions``, its 1.1 name, which libraries written for 1.1 and early 2.0 still
   send with ``version`` 2.0.0, is taken as ``actions`` (a warning once per bridge);
4. then the schema and the semantic checks (:mod:`.orders`, :class:`.agent.VdaAgv`).

What is refused goes into the AGV's state as the specification says (6.10.6: an error of
level WARNING with references, 7.1: the topic, the ``headerId``, ``orderId`` and
``orderUpdateId``, the ``actionId``); the AGV goes on.

Strict in what it sends: the bridge's own messages stay valid against the schemas of the
version it speaks (the tests check each one).
"""

from __future__ import annotations

import json
import logging
import re

import numpy as np

MAX_BYTES = 1 << 20  # a 1,000-node order is about 300 kB
MAX_DEPTH = 32  # an order nests 6 deep (order, nodes, node, actions, action, parameters)
UINT32 = (1 << 32) - 1

_STRINGS = re.compile(rb'"[^"\\]*(?:\\.[^"\\]*)*"', re.DOTALL)
_OPEN = np.zeros(256, np.int8)
_OPEN[[ord("["), ord("{")]] = 1
_OPEN[[ord("]"), ord("}")]] = -1
log = logging.getLogger("agvsumo.vda5050")
_told: set[str] = set()  # the warnings given once per process


def decode(payload: bytes | dict) -> dict | str:
    """The message of ``payload``, or why it is refused (a line for the state's error). A
    dict is taken as parsed already (the tests' scripted master controls)."""
    if isinstance(payload, dict):
        return payload
    if len(payload) > MAX_BYTES:
        return f"{len(payload):,} bytes, over the limit of {MAX_BYTES:,}"
    depth = nesting(payload)
    if depth > MAX_DEPTH:
        return f"nested {depth} deep, over the limit of {MAX_DEPTH}"
    try:
        msg = json.loads(payload)
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        return f"not JSON ({exc})"
    if not isinstance(msg, dict):
        return f"not a JSON object (a JSON {type(msg).__name__})"
    return msg


def nesting(payload: bytes) -> int:
    """How deep brackets nest in ``payload``, strings left out (brackets after an unclosed
    quote count: such a payload is no JSON anyway). A Python loop over the bytes of a
    600 kB order took 0.24 s; this takes 0.06 s."""
    bare = _STRINGS.sub(b'""', payload)
    if not bare:
        return 0
    steps = _OPEN[np.frombuffer(bare, np.uint8)].astype(np.int32)
    return int(np.cumsum(steps).max(initial=0))


def normalise(topic: str, msg: dict) -> dict:
    """``msg`` as the 2.1.0 schema reads it (see the module doc, 3)."""
    msg = _without_nulls(msg)
    if topic == "instantActions" and "actions" not in msg and "instantActions" in msg:
        msg["actions"] = msg.pop("instantActions")
        once("instantActions", "instantActions: the array is read under 'instantActions' "
             "(VDA 5050 1.1's name; 2.x calls it 'actions')")  # fmt: skip
    return msg


def _without_nulls(value):
    if isinstance(value, dict):
        return {k: _without_nulls(v) for k, v in value.items() if v is not None}
    if isinstance(value, list):
        return [_without_nulls(v) for v in value]
    return value


def once(key: str, text: str) -> None:
    if key not in _told:
        _told.add(key)
        log.warning("vda5050: %s", text)


def references(topic: str, msg: dict, *keys: str) -> tuple[tuple[str, str], ...]:
    """The references of VDA 5050 7.1 that ``msg`` carries: its topic, ``headerId`` and
    each of ``keys`` it has as a plain value (as text; a value of the wrong type is what
    was sent)."""
    out = [("topic", topic)]
    for key in ("headerId", *keys):
        value = msg.get(key)
        if isinstance(value, (str, int, float, bool)):
            out.append((key, str(value)))
    return tuple(out)


def out_of_range(msg: dict) -> str:
    """The first id that VDA 5050 gives as uint32 and ``msg`` sends beyond it ("" if
    none): ``headerId``, ``orderUpdateId``, a node's or an edge's ``sequenceId``."""
    fields = [("headerId", msg.get("headerId")), ("orderUpdateId", msg.get("orderUpdateId"))]
    for part in ("nodes", "edges"):
        items = msg.get(part)
        if isinstance(items, list):
            fields += [(f"{part}/{i}/sequenceId", item.get("sequenceId"))
                       for i, item in enumerate(items) if isinstance(item, dict)]  # fmt: skip
    for name, value in fields:
        if isinstance(value, int) and not isinstance(value, bool) and not 0 <= value <= UINT32:
            return f"{name}: {value} is not a uint32"
    return ""
