"""The gradient-field controller (report chapter 4).

Transports emit attractive fields with a growing range; AGVs emit repulsive fields through
their most important transport; each AGV builds a *calculated field* on the next station
it must decide for and drives downhill (lower is better, everywhere in this module).
Assignment happens only at pick-up.

The calculus of report 4.4, step by step, is in :mod:`.field_steps` (pure functions);
:class:`FieldController` holds the transport agents (4.3.1, 4.3.2), the AGV agents (4.3.1,
4.3.3-4.3.5) and, with batteries, the charge station agents (:mod:`.field_charging`), and
talks through the :class:`~agvsumo.comms.Channel`.

Choices where the report leaves a detail open (all settable with ``--set``):

* Freshness of a cache entry (report 4.3.1, figure 4.5): ``0.5 ** (age / freshHalfLife)``
  with the age in seconds since the source's last message was read; an entry is removed
  when its freshness falls below ``freshThreshold``. Defaults: half-life 5 s, threshold
  0.1 (an entry lasts about 16 s after its source falls silent).
* Transport field range (4.3.2): starts at ``transportRange`` (5 m); grows by
  ``rangeGrowth`` m/s while no interested AGV acknowledged, else by
  ``rangeGrowthInterested`` / n m/s with n interested AGVs; never beyond the layout's
  extent (the diagonal of its bounding box), where every AGV is in range.
* The distance of an AGV to a transport (4.4.2) is measured along its look-ahead buffer to
  the station it decides for, then along the shortest route to the pick location; a
  distance below 1 m counts as 1 m (as the report does for a transport on the target
  station), so the ratio of step 2 extra stays finite.
* An AGV knows a transport is gone when it stands on the transport's pick location and the
  packet is not there (local perception); the cache entry is then dropped at once.
* Who listens (report 4.3.5: after pick-up, no communication): an AGV hears nothing while
  it picks up or carries a packet, and listens again from the moment it starts putting the
  packet down, so that it has heard the fields around it when it is free. Only listeners
  count as receivers (``Channel.listen_only``), so deliveries count messages an agent
  takes in, not those that reach a carrying AGV (and with ``msg_loss`` only they draw a
  loss).
* The order within a step is the report's (4.3, the behaviour procedure): communicate, fill
  the look-ahead buffer, act. An AGV standing on a pick location with an empty buffer picks
  up only if the fill left the buffer empty (the calculated field chose hold-position);
  if it chose a direction, the AGV drives on (4.3.4: a pick-up needs an empty buffer).
* A routing decision is a request to the fleet: the buffer's stations are committed, so an
  AGV whose next station is taken waits for it. Only when the fleet moves it aside to
  resolve a deadlock is its buffer dropped; it then decides again where it stands.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import ClassVar

import numpy as np

from agvsumo.comms import Channel, Message
from agvsumo.controllers.field_adapt import PriorAdapter
from agvsumo.controllers.field_agents import AgvAgent, TransportAgent, transport_agents
from agvsumo.controllers.field_charging import (
    PREFIX,
    ChargerAgents,
    charger_fields,
    charger_weight,
    is_charger,
)
from agvsumo.controllers.field_derive import derived_params, layout_scales
from agvsumo.controllers.field_params import PARAMS
from agvsumo.controllers.field_steps import (
    HOLD,
    AgvField,
    FieldParams,
    TransportField,
    calculated_field,
    freshness,
)
from agvsumo.errors import AgvsumoError
from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances
from agvsumo.param import Param
from agvsumo.world.view import (
    CHARGE,
    DROP,
    Append,
    Assign,
    Charge,
    Consider,
    Decision,
    Drop,
    PickUp,
    Reroute,
    Stay,
    View,
)

NO_TRANSPORT = (None, math.inf)  # the AGV field of an AGV with no most important transport


@dataclasses.dataclass
class _Step:
    """What one step of :meth:`FieldController.decide` gathers: its decisions, and the
    AGV fields and acknowledgements it sends at once."""

    view: View
    inbox: dict
    good: float = math.inf  # below it an AGV thinks of charging; none without batteries
    critical: float = 0.0  # below it an AGV counts charge stations only, no transports
    at: dict = dataclasses.field(default_factory=dict)  # pick location -> open transports
    out: list = dataclasses.field(default_factory=list)
    senders: list = dataclasses.field(default_factory=list)  # the AGV fields
    payloads: list = dataclasses.field(default_factory=list)
    rows: list = dataclasses.field(default_factory=list)
    ackers: list = dataclasses.field(default_factory=list)  # the acknowledgements
    acked: list = dataclasses.field(default_factory=list)
    dropping: list = dataclasses.field(default_factory=list)  # they listen too


class FieldController:
    """Transport agents and AGV agents of the gradient-field method (report chapter 4)."""

    NAME = "field"
    TRACES = True  # --trace prints its calculated fields and choices
    PARAMS: ClassVar[dict[str, Param]] = PARAMS

    def __init__(self, layout: Layout, distances: Distances, channel: Channel, params: dict,
                 rng: np.random.Generator, trace: str | None = None):  # fmt: skip
        self.layout = layout
        self.distances = distances
        self.channel = channel
        xs = [s.x for s in layout]
        ys = [s.y for s in layout]
        self.max_range = math.hypot(max(xs) - min(xs), max(ys) - min(ys)) + 1.0
        self.transports: dict[str, TransportAgent] = {}
        self.agents: dict[str, AgvAgent] = {}
        self.trace = trace
        self.chargers = ChargerAgents(layout, distances, channel, math.inf, self.max_range)
        self._configure({name: p.default for name, p in self.PARAMS.items()} | dict(params))
        if self.params["params"] not in ("default", "derived"):
            raise AgvsumoError(f"params={self.params['params']!r}: default or derived")
        self._derive = self.params["params"] == "derived"  # at the first step: the fleet
        self.charging = self.chargers.rules

    def _configure(self, q: dict) -> None:
        self.params = q
        self.p = FieldParams(q["paramPrior"], q["paramFresh"], q["paramAGV"],
                             q["paramTurnAround"], q["paramCluster"],
                             bool(q["linearPriority"]))  # fmt: skip
        self.adapter = PriorAdapter(q) if q["adaptPrior"] else None
        # age at which freshness = 0.5 ** (age / half-life) drops below the threshold
        floor = q["freshThreshold"]
        self.lifetime = (q["freshHalfLife"] * math.log2(1.0 / floor)) if floor > 0 else math.inf
        self.chargers.lifetime = self.lifetime

    def _adjust(self, view: View) -> None:
        """Parameters that change as the run goes: derived at the first step (the fleet is
        known then), paramPrior adapted online."""
        if self._derive:
            self._derive = False
            scales = layout_scales(self.layout, self.distances, len(view.agvs))
            self._configure(derived_params(self.params, self.PARAMS, scales))
        if self.adapter is not None and self.adapter.due(view.time):
            waiting = [t for t in view.transports.values() if t.state == "waiting"]
            prior = self.adapter.adapt(view.time, self.p.prior, waiting)
            self.p = dataclasses.replace(self.p, prior=prior)

    def gui_fields(self) -> tuple[dict[str, float], dict[str, str]]:
        """``run --gui``: transport field ranges; AGVs' most important transports."""
        ranges = {tid: a.range for tid, a in self.transports.items()}
        return ranges, {aid: a.mit for aid, a in self.agents.items() if a.mit}

    # -------------------------------------------------------------- one step

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]:
        self._adjust(view)
        transport_agents(
            self.transports,
            view,
            inbox,
            self.params,
            self.max_range,
            self.layout.stations,
            self.channel,
        )
        step = _Step(view, inbox)
        if self.charging.on(view):
            self.chargers.broadcast(view)
            step.good, step.critical = view.battery.good_pct, view.battery.critical_pct
        for t in view.transports.values():
            step.at.setdefault(t.pick, []).append(t)
        for agv in view.agvs:
            if agv.load is not None:  # carrying: no communication (report 4.3.5)
                if agv.station is not None:  # standing: route to the drop, or drop
                    if agv.task is None:
                        step.out.extend(self._carry(view, agv))
                    elif agv.task == DROP:  # putting its packet down: it listens again
                        step.dropping.append(agv.id)
                continue
            payload = self._decide_for(step, agv)
            if payload is not None:
                step.senders.append(agv.id)
                step.payloads.append(payload)
                step.rows.append(agv.index)
        self.channel.unicast_each("ack", step.ackers, step.acked, step.acked)
        # who listens: not loaded, not busy (all of them send their field), or dropping
        self.channel.listen_only("agv", step.dropping + step.senders)
        xy = view.positions()[step.rows]
        self.channel.broadcast_each("agv-field", step.senders, step.payloads, "agv",
                                    xy[:, 0], xy[:, 1], self.params["agvRange"])  # fmt: skip
        return step.out

    def _decide_for(self, step: _Step, agv) -> tuple | None:
        """One unloaded AGV's decisions (into ``step.out``); returns its AGV field's
        payload, or None if it sends none this step."""
        view, out, now = step.view, step.out, step.view.time
        low = step.good < math.inf and agv.soc < step.good  # (one test without batteries)
        agents = self.agents
        task = agv.task
        if task is not None and (task != CHARGE or (low and agents[agv.id].urgent)):
            if task == CHARGE:  # keeps others off its charger
                return (agents[agv.id].mit, 0.0)
            return None  # picking up, or an urgent charge below good: nothing to decide
        agent = agents.get(agv.id)
        if agent is None:
            agent = agents[agv.id] = AgvAgent(agv.id)
        station = agv.station
        messages = step.inbox.get(agv.id)
        if messages or now >= agent.next_sweep:
            agent.listen(messages, now, self.lifetime, step.acked, step.ackers)
        if low and station in self.charging.charger_set:  # its own charger, silent for it
            agent.chargers[station] = (now,)
        if low and agv.plan and self.chargers.bound_for_taken(agv, agent):
            out.append(Stay(agv.id))  # it stops at its next station and decides anew
            self._set_mit(agent, None, out)
            return None
        wants = low and bool(self.chargers.counted(view, agv, agent))
        work = not low or agv.soc >= step.critical  # below critical: no work
        here = step.at.get(station) if station is not None else None
        if not (work and agent.transports) and agent.mit is None and not wants:
            # no transport known or wanted (most idle AGVs): no buffer to fill (what
            # _fill_buffer would find), a pick-up only if a packet is right here
            if here and not agv.plan:
                picked = self._pick_up(view, agent, agv, here)
                if picked:
                    out.extend(picked)
                    return None
            return NO_TRANSPORT
        target, came_from, dist = agent.buffer_end(agv, self.distances.length)
        filled = self._decide_buffer(step, agv, agent, (target, came_from, dist), work, wants)
        # report 4.3: fill the buffer, then act; a pick-up only with the buffer empty
        if station is not None and not agv.plan and not filled:
            picked = self._pick_up(view, agent, agv, here) if here else []
            if picked:
                out.extend(picked)
                return None
            if agv.task is None and agent.mit == PREFIX + station:  # held on its charger
                out.append(Charge(agv.id))
                agent.urgent = agv.soc < step.critical
        return self._field_payload(agent, target, dist)

    def _decide_buffer(self, step: _Step, agv, agent: AgvAgent, buffer, work: bool,
                       wants: bool) -> bool:  # fmt: skip
        """Fill the buffer when its end is within the look-ahead (past a charger another
        AGV charges on, at once); True if a station was put into it."""
        target, _, dist = buffer
        reach = self.params["lookAhead"]
        if target in self.chargers.taken and agent.mit != PREFIX + target:
            reach = max(dist, reach)  # decide past a charger another AGV charges on
        if dist > reach:
            return False
        if not ((work and agent.transports) or wants):
            self._set_mit(agent, None, step.out)  # an empty cache: idle (as _fill_buffer)
            return False
        decided = self._fill_buffer(step.view, agv, agent, agv.station, buffer, work, reach)
        step.out.extend(decided)
        return bool(decided) and isinstance(decided[-1], Append)

    def _field_payload(self, agent: AgvAgent, target: str, dist: float) -> tuple:
        """Report 4.3.1: the AGV field: id, most important transport, distance to it."""
        pick = agent.mit_pick
        if not pick:
            return NO_TRANSPORT
        if agent.route_key != (target, pick):  # most AGVs keep both for many steps
            agent.route_key, agent.route_m = (target, pick), self.distances(target, pick)
        return (agent.mit, dist + agent.route_m)

    def _fields_for(self, view: View, agent: AgvAgent, station: str | None,
                    chargers: frozenset[str] = frozenset(), work: bool = True):  # fmt: skip
        """The transport and AGV fields in the cache, fresh enough; ``chargers``: the
        charge stations' field ids this AGV counts too (AGVs heading there repel); without
        ``work`` (below the critical level) no transports."""
        if not (work and agent.transports) and not chargers:
            return [], []
        now, half = view.time, self.params["freshHalfLife"]
        here = view.transports
        cache = agent.transports
        if station is not None:  # standing on a pick location, and the packet is not there
            for tid in [tid for tid, v in cache.items() if v[0] == station and tid not in here]:
                del cache[tid]
        oldest = now - self.lifetime  # older entries are below the freshness threshold
        new = tuple.__new__  # TransportField(...) without the Python-level __new__
        transports, ids = [], set()
        for tid, (pick, prio, t) in cache.items() if work else ():
            if t >= oldest:
                transports.append(new(TransportField, (tid, pick, prio, freshness(now - t, half))))
                ids.add(tid)
        # only AGVs whose most important transport is among these can repel (report 4.4.2)
        agvs = []
        for a, ((mit, d), t) in agent.agvs.items():
            if (mit in ids or mit in chargers) and t >= oldest:
                agvs.append(new(AgvField, (a, mit, d, freshness(now - t, half))))
        return transports, agvs

    def _fill_buffer(self, view: View, agv, agent: AgvAgent, station: str | None,
                     buffer: tuple[str, str | None, float], work: bool,
                     reach: float) -> list[Decision]:  # fmt: skip
        """Report 4.3.3: while the buffer's end lies within the look-ahead (``reach``: past
        a charge station another AGV charges on, the buffer's end), decide for it."""
        out: list[Decision] = []
        target, came_from, dist = buffer
        if dist > reach:
            return out
        appended: list[str] = []
        chargers = self.chargers.counted(view, agv, agent)
        ids = frozenset(PREFIX + c for c in chargers)
        transports, agvs = self._fields_for(view, agent, station, ids, work)  # same every pass
        d = self.distances
        cols = d.columns([t.pick for t in transports])
        picks = {t.id: t.pick for t in transports} | {PREFIX + c: c for c in chargers}
        q = self.params
        weight = (charger_weight(agv.soc, view.battery, q["paramCharge"], q["paramChargeSpan"])
                  if chargers else 0.0)  # fmt: skip
        for _ in range(64):  # each pass adds one station; the look-ahead bounds them
            if dist > reach:
                break
            if not transports and not chargers:
                self._set_mit(agent, None, out)
                break
            # {t.id: dist + self.distances(target, t.pick)}, one row of the table at once
            mine = {}  # {t.id: dist + self.distances(target, t.pick)}
            for t, r in zip(transports, d.row(target, cols)):  # noqa: B905 (equal lengths)
                mine[t.id] = dist + r
            extra = None
            if chargers:
                for c in chargers:
                    mine[PREFIX + c] = dist + d(target, c)
                extra = charger_fields(target, d.successors[target], chargers, weight, d)
            cf = calculated_field(target, came_from, transports, agvs, mine, self.distances,
                                  self.p, extra)  # fmt: skip
            direction, tid = cf.choice
            if self.trace == agv.id:
                soc = f" soc {agv.soc:.1f}%" if view.battery is not None else ""
                print(f"t={view.time:g} {agv.id}{soc} {cf.describe()}", file=sys.stderr)
            self._set_mit(agent, tid, out, pick=picks[tid])
            if direction is HOLD:
                break
            appended.append(direction)
            dist += self.distances.length[target, direction]
            came_from, target = target, direction
        if appended:
            out.append(Append(agv.id, tuple(appended)))
        return out

    def _set_mit(self, agent: AgvAgent, tid: str | None, out: list, pick: str | None = None):
        """The AGV's most important transport (or charge station: recorded as none)."""
        if tid != agent.mit:
            before = None if is_charger(agent.mit) else agent.mit
            agent.mit, agent.mit_pick = tid, pick
            shown = None if is_charger(tid) else tid
            if shown != before:
                out.append(Consider(agent.id, shown))

    def _pick_up(self, view: View, agent: AgvAgent, agv, here: list) -> list[Decision]:
        """Report 4.3.4: with an empty buffer on a station holding a transport, pick up
        (its most important transport if that is the one here, else the most urgent);
        with batteries only one whose trip it can afford (the others it forgets)."""
        if self.charging.on(view):
            ok = [t for t in here if self.charging.affordable(view, agv, t.pick, t.drop)]
            for t in here:
                if t not in ok:
                    agent.transports.pop(t.id, None)
            if not ok:
                return []
            here = ok
        chosen = next((t for t in here if t.id == agent.mit), None) or max(
            here, key=lambda t: (t.priority, -t.created)
        )
        agent.transports.pop(chosen.id, None)
        self._set_mit(agent, None, [])
        if self.adapter is not None:
            self.adapter.saw_pick_up(view.time, chosen.pick, view.time - chosen.created)
        return [Assign(agv.id, chosen.id), PickUp(agv.id, chosen.id)]

    def _carry(self, view: View, agv) -> list[Decision]:
        """Report 4.3.5: loaded, no communication; the router leads to the drop location."""
        if agv.load is None or agv.task is not None or agv.station is None or agv.plan:
            return []
        if agv.station == agv.load_drop:
            return [Drop(agv.id)]
        return [Reroute(agv.id, tuple(view.route(agv.committed, agv.load_drop)[1:]))]
