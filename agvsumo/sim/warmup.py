"""A warm-up period left out of the measures: the run's first ``warmup`` seconds.

A run starts empty (no transport waiting, every AGV idle at its start station), so its
first minutes are not the steady state a study asks about. With ``warmup`` W > 0
(``--set warmup=W``, ``run --warmup W``, ``warmup = W`` in a spec's ``[set]``), the measures
are taken over the rest of the run, from the first step at or after W to the end
(:class:`Window`):

* the transports are those *created* in the window: their waits (``wait_s``,
  ``wait_all_s``, by pick location, by priority), ``transports_created``, ``_picked`` and
  ``_open_at_end``, the distance ratio and ``considered``;
* ``transports_done`` and the throughputs count the drops *in* the window (of any
  transport: a warm fleet delivers what the warm-up left it), per second of the window;
* ``waiting`` (the time average), messages, deadlocks, detours and live-locks count what
  happened in the window; ``idle_pct``, ``busy_pct`` and the distance driven are the AGVs'
  time and odometers over the window (read off the fleet at its first step);
* the run's safety and progress checks (collisions, shared stations, teleports, the
  longest time without progress), the energy and the channel's measures stay over the
  whole run: a collision during the warm-up is no less one.

The taxi peer takes the same window (:func:`agvsumo.sumo.taxi.taxi_measures`). The default, 0,
leaves every measure as it was. The report (6.2.3) measures whole runs; the warm-up is our
addition, as simulation studies use it (warm-up deletion).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

from agvsumo.errors import AgvsumoError


def check_warmup(warmup: float, duration: float) -> None:
    """A warm-up must leave some of the run to measure."""
    if warmup >= duration:
        raise AgvsumoError(
            f"warmup {warmup:g} s: must be shorter than the run's duration ({duration:g} s)"
        )


@dataclass
class Window:
    """Where the measures start, and what the fleet had done by then."""

    start: float = 0.0  # s; 0: the whole run
    state_seconds: dict[str, float] = field(default_factory=dict)  # at the window's start
    busy_seconds: float = 0.0
    odometers: dict[str, float] = field(default_factory=dict)

    def created(self, events: pd.DataFrame) -> pd.DataFrame:
        """The ``created`` events of the transports the window measures."""
        created = events[events.kind == "created"]
        return created[created.time >= self.start] if self.start > 0 else created

    def events(self, events: pd.DataFrame) -> pd.DataFrame:
        """The events in the window."""
        return events[events.time >= self.start] if self.start > 0 else events

    def samples(self, samples: pd.DataFrame) -> pd.DataFrame:
        return samples[samples.time >= self.start] if self.start > 0 and len(samples) else samples

    def before(self, samples: pd.DataFrame, column: str) -> float:
        """A running total's value at the window's start (the last sample before it)."""
        if self.start <= 0 or not len(samples):
            return 0.0
        early = samples[samples.time < self.start][column].dropna()
        return float(early.iloc[-1]) if len(early) else 0.0


class WarmUp:
    """A step observer that reads the fleet off at the first step at or after ``start``."""

    def __init__(self, start: float, fleet):
        self.window = Window(start)
        self.fleet = fleet
        self.read = start <= 0

    def __call__(self, now: float, view) -> bool:
        if not self.read and now >= self.window.start - 1e-9:
            self.read = True
            w, fleet = self.window, self.fleet
            w.state_seconds = dict(fleet.state_seconds)
            w.busy_seconds = fleet.busy_seconds
            w.odometers = fleet.odometers()
        return False  # (it never ends the run)
