"""The gradient-field method's calculus (report 4.4): pure functions from the fields an AGV
has heard to its calculated field on the station it decides for, step by step, tested
without SUMO. Lower is better everywhere (the report's sign convention): an AGV drives
downhill. The agents that send and hear the fields are in :mod:`.field`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

from agvsumo.layout.distances import Distances
from agvsumo.world.transports import MAX_PRIORITY

HOLD = None  # the hold-position direction (report 4.3.3, 4.4.3)


class TransportField(NamedTuple):
    """A transport's cache entry: what its field said, and how fresh that is."""

    id: str
    pick: str
    priority: int
    fresh: float = 1.0


class AgvField(NamedTuple):
    """Another AGV's cache entry: its most important transport and its distance to it."""

    id: str
    transport: str | None
    distance: float
    fresh: float = 1.0


@dataclass(frozen=True)
class FieldParams:
    prior: float = 5.0  # paramPrior
    fresh: float = 1.0  # paramFresh
    agv: float = 1.0  # paramAGV
    turn_around: float = 5.0  # paramTurnAround
    cluster: float = 1.0  # paramCluster
    linear_priority: bool = False  # linearPriority


def priority_term(prior: float, priority: int, linear: bool) -> float:
    """paramPrior's part of step 2. The report's form is ``paramPrior / p`` (4.4), whose
    steps shrink as ``p`` grows: 1 to 2 halves it, 9 to 10 takes 1% off (report 6.3,
    figure 6.10, and chapter 7: "how the effect of priority can be made more linear"). The
    linear form, our choice, keeps both ends, ``paramPrior`` at priority 1 and a tenth of it
    at 10, and takes equal steps between: ``paramPrior * (11 - p) / 10``.

    >>> [round(priority_term(1.0, p, False), 3) for p in (1, 2, 9, 10)]
    [1.0, 0.5, 0.111, 0.1]
    >>> [round(priority_term(1.0, p, True), 3) for p in (1, 2, 9, 10)]
    [1.0, 0.9, 0.2, 0.1]
    """
    if linear:
        return prior * ((MAX_PRIORITY + 1 - priority) / MAX_PRIORITY)
    return prior / priority


def freshness(age: float, half_life: float) -> float:
    """Freshness of a cache entry of ``age`` seconds (report figure 4.5; our choice).

    >>> freshness(0, 5), freshness(5, 5), round(freshness(10, 5), 2)
    (1.0, 0.5, 0.25)
    """
    return 0.5 ** (max(0.0, age) / half_life)


def partial_fields(
    target: str, directions: Sequence[str], transports: list[TransportField], distances: Distances
) -> dict[str, dict]:
    """Step 1 (4.4.1): ``F[i][j]``, the route distance from ``target`` to transport i's pick
    location leaving by direction j; a transport on ``target`` itself gets only the
    hold-position direction, with the minimal distance 1 (4.4.3)."""
    out: dict[str, dict] = {}
    if not transports:
        return out
    # distances.via(target, j, pick) for all picks at once: length(target, j) + D[j, pick]
    cols = distances.columns([t.pick for t in transports])
    via = [(j, distances.length[target, j], distances.row(j, cols)) for j in directions]
    for k, t in enumerate(transports):
        if t.pick == target:
            out[t.id] = {HOLD: 1.0}
        else:
            row = out[t.id] = {}
            for j, first, rest in via:
                row[j] = first + rest[k]
    return out


def apply_priority_and_freshness(
    fields: dict[str, dict], transports: dict[str, TransportField], p: FieldParams
) -> None:
    """Step 2: ``F += F * (paramPrior / prior_i + (1 - fresh_i) * paramFresh)``, or with the
    linear priority term (:func:`priority_term`)."""
    for tid, row in fields.items():
        t = transports[tid]
        factor = priority_term(p.prior, t.priority, p.linear_priority) + (
            1.0 - t.fresh) * p.fresh  # fmt: skip
        for j in row:
            row[j] += row[j] * factor


def apply_repulsion(
    fields: dict[str, dict], agvs: list[AgvField], my_distance: dict[str, float], p: FieldParams
) -> None:
    """Step 2 extra (4.4.2): for each AGV B whose most important transport i is in the
    field, if this AGV is farther from i than B:
    ``F[i][j] += F[i][j] * (dist_A / dist_B * fresh_B * paramAGV)``."""
    for b in agvs:
        row = fields.get(b.transport) if b.transport is not None else None
        if row is None:
            continue
        dist_a = max(1.0, my_distance[b.transport])
        dist_b = max(1.0, b.distance)
        if dist_a > dist_b:
            factor = dist_a / dist_b * b.fresh * p.agv
            for j in row:
                row[j] += row[j] * factor


def apply_turn_around(fields: dict[str, dict], came_from: str | None, p: FieldParams) -> None:
    """Step 3: ``+ paramTurnAround`` in the direction the AGV arrives from."""
    if came_from is None:
        return
    for row in fields.values():
        if came_from in row:
            row[came_from] += p.turn_around


def combine(fields: dict[str, dict], p: FieldParams) -> dict:
    """Step 4 (clusters): per direction j, with ``Fmin_j`` its smallest partial value,
    ``F_j = Fmin_j + Fmin_j * paramCluster / (1 + sum_{i != min} Fmin_j / F[i][j])``;
    the hold-position direction takes its minimum as it is (4.4.3: no step 3 or 4).

    Returns ``{direction: (value, transport)}``.
    """
    by_dir: dict = {}
    for tid, row in fields.items():
        for j, value in row.items():
            by_dir.setdefault(j, []).append((value, tid))
    out = {}
    for j, values in by_dir.items():
        fmin, best = min(values)
        if j is HOLD:
            out[j] = (fmin, best)
            continue
        rest = 0.0  # summed left to right (as sum() did before Python 3.12)
        for v, tid in values:
            if tid != best and v > 0:
                rest += fmin / v
        out[j] = (fmin + fmin * p.cluster / (1.0 + rest), best)
    return out


class CalculatedField(NamedTuple):
    station: str
    came_from: str | None
    values: dict  # direction (or HOLD) -> (value, transport)

    @property
    def choice(self) -> tuple[str | None, str | None] | None:
        """(direction, transport) of the smallest value; None for an empty field.
        Ties go to hold-position, then to the direction first in name order."""
        best = key = None
        for d, (value, tid) in self.values.items():
            k = (value, d is not HOLD, d or "")
            if key is None or k < key:  # the first of equal ones, as min() would
                best, key = (d, tid), k
        return best

    def describe(self) -> str:
        parts = [
            f"{'hold' if j is HOLD else '->' + j} {v:.2f} ({t})"
            for j, (v, t) in sorted(self.values.items(), key=lambda kv: kv[0] or "")
        ]
        choice = self.choice
        picked = "none" if choice is None else ("hold" if choice[0] is HOLD else choice[0])
        return (
            f"field on {self.station} (from {self.came_from}): "
            + " | ".join(parts)
            + f" => {picked}, most important {choice[1] if choice else None}"
        )


def calculated_field(
    target: str,
    came_from: str | None,
    transports: list[TransportField],
    agvs: list[AgvField],
    my_distance: dict[str, float],
    distances: Distances,
    p: FieldParams,
    extra: dict[str, dict] | None = None,
) -> CalculatedField:
    """Steps 1 to 4 of report 4.4 on ``target`` (see the functions above); ``extra``: the
    weighted partial fields of charge stations (:mod:`.field_charging`), joining at the
    repulsion step."""
    fields = partial_fields(target, distances.successors[target], transports, distances)
    by_id = {}
    for t in transports:
        by_id[t.id] = t
    apply_priority_and_freshness(fields, by_id, p)
    if extra:
        fields.update(extra)
    apply_repulsion(fields, agvs, my_distance, p)
    apply_turn_around(fields, came_from, p)
    return CalculatedField(target, came_from, combine(fields, p))
