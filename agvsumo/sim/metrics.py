"""Recording what a run did, and the report's measures computed from it afterwards.

Recording only appends rows (events, samples); the pandas frames and the measures are built
when asked. Every measure comes from these records, which come from the simulation.

Events (one row each: ``time, kind, agv, transport, station, value``):

========== ===========================================================================
created    a transport appears (``value`` = initial priority)
assigned   a binding assignment (CNET's award; for the field method, the pick-up)
considered the AGV's current transport changed (CNET: its assignment; field: its most
           important transport)
trip       an AGV starts looking for work: at the start of the run and after each drop
           (``value`` = its odometer, m)
pickup     an AGV starts picking a transport up (``value`` = odometer): the end of the wait
picked     the packet is on board (after the dwell time)
drop       the AGV starts dropping;  ``dropped``: the transport is done
removed    a dropped packet left its drop location
park       an idle AGV sets off for a park station (``station`` = it)
make_way   an idle AGV moves on for one waiting for it
yield      an AGV drives on rather than wait where a zone's holder must get out
           (``station`` = where it stops)
deadlock   AGVs waited on each other in a cycle (``station`` = the stations they waited
           for, ``agv`` = the AGVs), or a stall ended the run (``station`` ``teleport``:
           SUMO teleported an AGV)
detour     the fleet moved an AGV on to break a deadlock (``station`` = where it stops)
livelock   work waited and no pick-up or drop began for ``progress_timeout`` s: the run
           ends (``value`` = the seconds without progress; :mod:`agvsumo.fleet.progress`)
odometer   an AGV's odometer at the end of the run
========== ===========================================================================

Measures (report 6.2.3; seconds and metres, with the report's per-step forms):

* ``wait_s``: mean time from creation to the start of the pick-up, over picked transports
  (the report's "average transport wait time", 6.2.3);
* ``wait_all_s``: the same over every transport created, a transport still waiting at the
  end counting with its wait so far (end of the run minus creation): a censored mean that,
  unlike ``wait_s``, does not leave out the longest waits of a run that cannot keep up;
  ``transports_open_at_end``: the transports not picked up when the run ended;
* ``waiting``: time-average number of transports not yet picked up;
* ``distance_ratio``: per pick-up, metres driven since the trip started (start of run or last
  drop) over the shortest route from the trip's start station to the pick location; trips
  that start on the pick location itself (route 0 m) are left out;
* ``considered``: mean number of distinct transports an AGV considered between two of its
  successive assignments;
* ``idle_pct``: share of AGV time standing with nothing to do (no plan, no load duty, no
  dwell): the report's "time steps idle"; ``busy_pct``: share of AGV time with a transport
  assigned or on board;
* ``distance_per_transport_m``: all metres driven by all AGVs over the transports dropped;
* ``throughput_per_100s`` and ``_per_hour``;
* messages, counted two ways: ``transmissions`` (a broadcast counts once, however many
  agents hear it) and ``receptions`` (a message counts once per agent that receives it);
  each in total, ``_per_100s`` and ``_per_100_steps``. The report counts a field message
  per agent in range (4.3.1: it "is sent to all agents that lie in a circle around the
  sender"; figure 6.16: messages grow "as more AGVs are in range"), so its 1,036 messages
  per 100 steps (6.2.3) compare with ``receptions_per_100_steps``;
* ``wait_steps``, ``wait_all_steps``, ``throughput_per_100_steps``: the same in steps of the
  run's step length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from agvsumo.layout.distances import Distances
from agvsumo.sim.warmup import Window
from agvsumo.world.view import IDLE

#: a deadlock met this many times in a row with no work done by its AGVs is a live-lock
LIVELOCK_REPEATS = 10


@dataclass(frozen=True)
class RunInfo:
    """What the measures need to know about the run besides its records."""

    duration: float  # simulated seconds
    step_length: float
    agvs: int
    state_seconds: dict[str, float]  # idle / moving / waiting / dwelling, over all AGVs
    busy_seconds: float  # AGV seconds with a transport assigned or on board


def measures(
    events: pd.DataFrame,
    samples: pd.DataFrame,
    info: RunInfo,
    distances: Distances,
    window: Window | None = None,
) -> dict[str, float]:
    """The report's measures (6.2.3) of one run, over ``window`` (default: the whole run;
    :mod:`agvsumo.sim.warmup`); see the module docstring."""
    w = window or Window()
    ev = w.events(events)
    created = w.created(events)
    pickups = _pickups(events, w.start)
    dropped = ev[ev.kind == "dropped"]
    waits = pickups.wait_s.to_numpy()
    span = max(0.0, info.duration - w.start)  # (a run that ended in its warm-up: 0)
    agv_time = span * info.agvs
    odo = ev[ev.kind == "odometer"].value.sum() - sum(w.odometers.values())
    n_done = len(dropped)
    idle = info.state_seconds.get(IDLE, 0.0) - w.state_seconds.get(IDLE, 0.0)
    out = {
        "transports_created": float(len(created)),
        "transports_picked": float(len(pickups)),
        "transports_done": float(n_done),
        "transports_open_at_end": float(len(created) - len(pickups)),
        "wait_s": _mean(waits),
        "wait_all_s": _mean(_waits_all(created, pickups, info.duration)),
        "waiting": _step_average(w.samples(samples), "waiting"),
        "distance_ratio": _mean(_distance_ratios(ev, distances)),
        "considered": _mean(_considered(ev)),
        "idle_pct": _pct(idle, agv_time),
        "busy_pct": _pct(info.busy_seconds - w.busy_seconds, agv_time),
        "distance_m": float(odo),
        "distance_per_transport_m": float(odo) / n_done if n_done else math.nan,
        "throughput_per_100s": _pct(n_done, span),
        "throughput_per_hour": 3600.0 * n_done / span if span else math.nan,
        "deadlocks": float((ev.kind == "deadlock").sum()),
        "detours": float((ev.kind == "detour").sum()),
        "livelocks": float(livelocks(ev)),
    }
    steps = span / info.step_length if info.step_length else math.nan
    out["wait_steps"] = out["wait_s"] / info.step_length
    out["wait_all_steps"] = out["wait_all_s"] / info.step_length
    out["throughput_per_100_steps"] = _pct(n_done, steps)
    for name in ("transmissions", "receptions"):
        total = float(samples[name].iloc[-1]) if len(samples) else 0.0
        total -= w.before(samples, name)
        out[name] = total
        out[f"{name}_per_100s"] = _pct(total, span)
        out[f"{name}_per_100_steps"] = _pct(total, steps)
    return out


def livelocks(ev: pd.DataFrame, repeats: int = LIVELOCK_REPEATS) -> int:
    """Deadlocks that keep coming back, and yield loops: the same AGVs in a cycle at the
    same stations met ``repeats`` times in a row with no pick-up or drop by any of them in
    between (each break moved them, but nothing got done), or one AGV yielding at the same
    station ``repeats`` times in a row with no pick-up or drop of its own in between;
    counted once per such cycle and once per such AGV and station."""
    cycles = ev[(ev.kind == "deadlock") & ev.agv.notna()]
    yields = ev[ev.kind == "yield"]
    if len(cycles) < repeats and len(yields) < repeats:
        return 0
    work = ev[ev.kind.isin(("picked", "dropped"))]
    done = {agv: times.to_numpy() for agv, times in work.groupby("agv").time}
    found = 0
    for frame in (cycles, yields):
        for (agvs, _), times in frame.groupby(["agv", "station"], sort=False).time:
            if len(times) >= repeats:
                members = [done.get(a, np.empty(0)) for a in agvs.split()]
                found += _streak(times.to_numpy(), members, repeats)
    return found


def _streak(times: np.ndarray, members: list[np.ndarray], repeats: int) -> int:
    """1 if ``repeats`` of ``times`` follow each other with no time of ``members``' work
    after one and up to the next, else 0."""
    streak, last = 1, None
    for t in times:
        if last is not None:
            worked = any(((d > last) & (d <= t)).any() for d in members)
            streak = 1 if worked else streak + 1
        last = t
        if streak >= repeats:
            return 1
    return 0


def _waits_all(created: pd.DataFrame, pickups: pd.DataFrame, end: float) -> np.ndarray:
    """Every created transport's wait: to its pick-up, or to ``end`` if it was never
    picked up (censored at the end of the run)."""
    picked_at = pickups.set_index("transport").time
    start = created.time.to_numpy(dtype=float)
    until = created.transport.map(picked_at).to_numpy(dtype=float)
    return np.where(np.isnan(until), end, until) - start


def _pct(part: float, whole: float) -> float:
    """Per 100 of ``whole`` (a share in percent, or a count per 100 s or 100 steps)."""
    return 100.0 * part / whole if whole else math.nan


def _mean(values) -> float:
    arr = np.asarray(list(values), dtype=float)
    return float(arr.mean()) if arr.size else math.nan


def _step_average(samples: pd.DataFrame, column: str) -> float:
    """Mean of a quantity sampled once per step (equal steps: the time average)."""
    return float(samples[column].mean()) if len(samples) else math.nan


def _distance_ratios(ev: pd.DataFrame, distances: Distances) -> list[float]:
    out = []
    trips = ev[ev.kind.isin(["trip", "pickup"])]
    for _, rows in trips.groupby("agv", sort=False):
        start = None
        for kind, station, value in zip(rows.kind, rows.station, rows.value, strict=True):
            if kind == "trip":
                start = (station, value)
            elif start is not None:
                best = distances(start[0], station)
                if best > 0:
                    out.append((value - start[1]) / best)
                start = None
    return out


def _considered(ev: pd.DataFrame) -> list[int]:
    """Distinct transports considered by an AGV up to and including each assignment."""
    out = []
    rows = ev[ev.kind.isin(["considered", "assigned"])]
    for _, group in rows.groupby("agv", sort=False):
        seen: set[str] = set()
        for kind, transport in zip(group.kind, group.transport, strict=True):
            if kind == "considered":
                if isinstance(transport, str):
                    seen.add(transport)
            else:
                seen.add(transport)
                out.append(len(seen))
                seen = set()
    return out


def _pickups(events: pd.DataFrame, since: float = 0.0) -> pd.DataFrame:
    """The pick-up events with each transport's wait, pick location and initial priority,
    of the transports created at ``since`` or later (a warm-up's are left out)."""
    created = events[events.kind == "created"].set_index("transport")
    pick = events[events.kind == "pickup"].copy()
    origin = created.loc[pick.transport]
    pick["wait_s"] = pick.time.to_numpy() - origin.time.to_numpy()
    pick["pick"] = origin.station.to_numpy()
    pick["priority"] = origin.value.to_numpy()
    if since > 0:
        pick = pick[origin.time.to_numpy() >= since]
    return pick


def wait_by_pick(events: pd.DataFrame, since: float = 0.0) -> pd.DataFrame:
    """Mean wait (s) and count of picked transports per pick location (figure 6.4), of
    the transports created at ``since`` or later."""
    return (
        _pickups(events, since)
        .groupby("pick")
        .wait_s.agg(["mean", "count"])
        .rename(columns={"mean": "wait_s", "count": "transports"})
        .reset_index()
    )


def wait_by_priority(events: pd.DataFrame, since: float = 0.0) -> pd.DataFrame:
    """Mean wait per initial priority, and normalised by the largest mean (figure 6.10),
    of the transports created at ``since`` or later."""
    pick = _pickups(events, since)
    pick["priority"] = pick.priority.astype(int)
    table = pick.groupby("priority").wait_s.mean().rename("wait_s").reset_index()
    top = table.wait_s.max()
    table["normalised_wait"] = table.wait_s / top if top > 0 else math.nan
    return table
