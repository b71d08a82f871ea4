"""The results CSV of a batch: its columns, reading it back, appending one row at a time.

One tidy row per run: the identity columns, the run's parameters, the measures
(:func:`agvsumo.sim.metrics.measures` and the fleet's counts), the per-run tables as JSON, and
the bookkeeping (status, error, wall time, a completion mark).

Files written before issue 13 name the message counts ``messages``, ``messages_per_100s``,
``messages_per_100_steps`` (transmissions) and ``deliveries``,
``deliveries_per_100_steps`` (receptions) and have no ``profile`` column.
:func:`read_results` reads them under the new names, with ``profile`` = ``default`` (the
only profile there was), so summaries and figures of old results still work; measures
added since (``wait_all_s``, ``receptions_per_100s``, ...) are simply absent. A batch
cannot append to such a file (its columns differ): run it into a new one.
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

import pandas as pd

from agvsumo.errors import ScenarioError
from agvsumo.files import make_dir

#: The columns every results row has, in order, before the parameters and the measures.
ID_COLUMNS = ["key", "scenario", "controller", "profile", "seed", "duration", "agvs"]
#: Per-run tables, as JSON in one cell each, for the figures that need more than a mean.
DETAIL_COLUMNS = ["wait_by_pick", "wait_by_priority", "waiting_over_time"]
TAIL_COLUMNS = [*DETAIL_COLUMNS, "status", "error", "wall_s", "complete"]
WAITING_BIN = 60.0  # s: transports waiting over time, averaged per minute
MEASURE_COLUMNS = [
    "wait_s", "wait_all_s", "waiting", "distance_ratio", "considered", "idle_pct", "busy_pct",
    "distance_per_transport_m", "throughput_per_100s", "throughput_per_hour",
    "wait_steps", "wait_all_steps", "throughput_per_100_steps",
    "transmissions", "transmissions_per_100s", "transmissions_per_100_steps",
    "receptions", "receptions_per_100s", "receptions_per_100_steps",
    "transports_created", "transports_picked", "transports_done", "transports_open_at_end",
    "distance_m", "deadlocks", "detours", "livelocks", "collisions", "shared_station_steps",
    "head_on_steps", "teleports", "longest_no_progress_s", "simulated_s",
    "lost_messages", "dropped_messages", "channel_load_pct", "airtime_wait_s",
    "energy_kwh", "charged_kwh", "charging_pct", "charges_per_agv_hour", "min_soc_pct",
    "stranded_agvs",
]  # fmt: skip
#: The message counts' names before issue 13, and their names now (same values).
OLD_NAMES = {
    "messages": "transmissions",
    "messages_per_100s": "transmissions_per_100s",
    "messages_per_100_steps": "transmissions_per_100_steps",
    "deliveries": "receptions",
    "deliveries_per_100_steps": "receptions_per_100_steps",
}


def detail_columns(result) -> dict[str, str]:
    """The per-run tables behind figures 6.4, 6.5 and 6.10, as JSON."""
    tables = result.tables()
    by_pick = tables["wait_by_pick"].set_index("pick").wait_s.round(3).to_dict()
    by_prio = tables["wait_by_priority"].set_index("priority").wait_s.round(3)
    samples = tables["samples"]
    bins = (samples.time // WAITING_BIN) * WAITING_BIN
    over_time = samples.groupby(bins).waiting.mean().round(3)
    return {
        "wait_by_pick": json.dumps(by_pick),
        "wait_by_priority": json.dumps({str(k): v for k, v in by_prio.items()}),
        "waiting_over_time": json.dumps({f"{k:g}": v for k, v in over_time.items()}),
    }


def read_results(results: str | Path) -> pd.DataFrame:
    """The complete rows of a results file (a row cut off by a kill is left out), an old
    file's columns under their new names (module doc)."""
    path = Path(results)
    if not path.is_file():
        raise ScenarioError("no such results file", str(path))
    frame = pd.read_csv(path, dtype={"key": str, "error": str}, keep_default_na=True,
                        on_bad_lines="skip", engine="python")  # fmt: skip
    if "complete" not in frame:
        raise ScenarioError("not a results file (no 'complete' column)", str(path))
    frame = migrate(frame, str(path))
    return frame[frame.complete == 1].drop_duplicates("key", keep="last").reset_index(drop=True)


def migrate(frame: pd.DataFrame, where: str) -> pd.DataFrame:
    """An old results frame with the new column names and a ``profile`` column."""
    old = [c for c in OLD_NAMES if c in frame]
    if old:
        clash = [OLD_NAMES[c] for c in old if OLD_NAMES[c] in frame]
        if clash:  # both names in one file: we cannot tell which is right
            raise ScenarioError(f"both {clash[0]!r} and its old name in one file", where)
        frame = frame.rename(columns={c: OLD_NAMES[c] for c in old})
    if "profile" not in frame:
        at = frame.columns.get_loc("controller") + 1 if "controller" in frame else 0
        frame.insert(at, "profile", "default")
    return frame


def finished_keys(results: Path) -> set[str]:
    """Keys of the complete rows already in the results file."""
    return set(read_results(results).key) if results.exists() else set()


class Appender:
    """Appends one row at a time and flushes it to disk, so a kill loses no finished run."""

    def __init__(self, path: Path, cols: list[str]):
        make_dir(path.parent)
        fresh = not path.exists() or path.stat().st_size == 0
        if not fresh:
            with path.open(newline="") as fh:
                head = next(csv.reader(fh), [])
            if head != cols and not _older_measures(head, cols):
                why = ("it was written before the message counts were renamed: read it, run "
                       "the spec into a new file with --out" if set(head) & set(OLD_NAMES)
                       else "its columns differ from this spec's: use another --out")  # fmt: skip
                raise ScenarioError(why, str(path))
            cols = head  # a file from before a measure was added keeps its columns
            _end_with_newline(path)
        self.fh = path.open("a", newline="")
        self.writer = csv.DictWriter(self.fh, fieldnames=cols, extrasaction="ignore")
        if fresh:
            self.writer.writeheader()
            self._flush()

    def write(self, row: dict) -> None:
        self.writer.writerow(row)
        self._flush()

    def _flush(self) -> None:
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        self.fh.close()


def _older_measures(head: list[str], cols: list[str]) -> bool:
    """Whether ``head`` is ``cols`` less measures added since (the energy measures of issue
    15, say): such a file takes new rows without them, so a committed study still resumes."""
    missing = [c for c in cols if c not in head]
    return bool(missing) and set(missing) <= set(MEASURE_COLUMNS) and head == [
        c for c in cols if c in head]  # fmt: skip


def _end_with_newline(path: Path) -> None:
    """A row cut off by a kill must not swallow the next one."""
    with path.open("rb+") as fh:
        fh.seek(0, os.SEEK_END)
        if fh.tell():
            fh.seek(-1, os.SEEK_END)
            if fh.read(1) != b"\n":
                fh.write(b"\n")
