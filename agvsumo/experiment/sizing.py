"""``size``: how many AGVs a scenario needs, measured on the batch engine.

One run per fleet size and seed goes through :func:`agvsumo.experiment.batch.run_batch` into
``DIR/runs.csv`` (so a killed sizing resumes, and ``--cluster`` runs it on Dask); each run
is the one ``run --agvs N --seed S`` with the same settings makes, so a row can be
re-run and watched alone. Then, per fleet size (:func:`size_table`): the runs, those
that ended ``ok``, those that did not (deadlock, livelock, failed), and the mean and 95%
interval (Student t over the seeds, :func:`agvsumo.experiment.summary.ci95`) of throughput per hour,
of the mean wait of picked transports (``wait_s``) and of all transports, the open ones
counting their wait so far (``wait_all_s``), over the runs that ended ok.

The rule (:func:`recommend`): only a fleet size all of whose runs ended ok can be
recommended. Among those, the smallest whose mean throughput is within 2% of the best
mean throughput among them; with a target wait, the smallest whose mean ``wait_all_s`` is
at most the target (``wait_all_s`` rather than ``wait_s``, so that a fleet too small to
reach remote transports cannot look good by leaving them unpicked).

Fleet sizes above the layout's capacity (:attr:`agvsumo.layout.topology.Topology.capacity`, the
largest fleet the traffic rules keep deadlock-free) are refused by ``run``; they are left
out, and said so. The capacity is a safety limit, not a recommendation: near it the fleet
still moves but congests and can live-lock.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from agvsumo.errors import AgvsumoError
from agvsumo.experiment.spec import Run, Spec
from agvsumo.experiment.summary import ci95
from agvsumo.files import make_dir

WITHIN = 0.02  # the throughput rule: within 2% of the best mean throughput
DEFAULT_STEP = 5
DEFAULT_TOP = 120  # the default sizes stop here or at the capacity, whichever is lower
MEASURES = ("throughput_per_hour", "wait_s", "wait_all_s")
BAD_STATUSES = ("deadlock", "livelock", "failed")
LABELS = {"throughput_per_hour": "throughput", "wait_s": "mean wait of picked transports",
          "wait_all_s": "mean wait of all transports (open ones so far)"}  # fmt: skip


def parse_agvs(text: str) -> list[int]:
    """Fleet sizes from ``LO:HI:STEP`` (HI included when the steps reach it), a comma list
    or one number; sorted, each once. A bad one is a ValueError that names it.

    >>> parse_agvs("5:20:5"), parse_agvs("12,4,4"), parse_agvs("3:10:4")
    ([5, 10, 15, 20], [4, 12], [3, 7])
    """
    parts = text.split(":")
    if len(parts) == 3:
        lo, hi, step = (_whole(p, text) for p in parts)
        if hi < lo:
            raise ValueError(f"{text!r}: HI {hi} is below LO {lo}")
        if step < 1:
            raise ValueError(f"{text!r}: STEP must be at least 1")
        sizes = list(range(lo, hi + 1, step))
    elif len(parts) == 1:
        sizes = [_whole(p, text) for p in text.split(",")]
    else:
        raise ValueError(f"{text!r}: give LO:HI:STEP or a comma list of fleet sizes")
    if min(sizes) < 1:
        raise ValueError(f"{text!r}: fleet sizes must be at least 1")
    return sorted(set(sizes))


def _whole(part: str, text: str) -> int:
    try:
        return int(part)
    except ValueError:
        raise ValueError(f"{text!r}: {part.strip()!r} is not a whole number") from None


def default_agvs(capacity: int) -> list[int]:
    """``5:min(capacity, 120):5``; ``1:capacity:1`` on a layout that takes fewer than 10."""
    top = min(capacity, DEFAULT_TOP)
    step = DEFAULT_STEP if top >= 2 * DEFAULT_STEP else 1
    return list(range(step, top + 1, step))


def within_capacity(sizes: list[int], capacity: int) -> tuple[list[int], list[int]]:
    """The sizes a run accepts, and those above the capacity; none accepted is an error."""
    kept = [n for n in sizes if n <= capacity]
    if not kept:
        raise AgvsumoError(f"--agvs: every fleet size is above the layout's capacity of "
                           f"{capacity} AGVs (the largest fleet the traffic rules keep "
                           "deadlock-free)")  # fmt: skip
    return kept, [n for n in sizes if n > capacity]


@dataclass(frozen=True)
class SizingPlan:
    """What a sizing runs: the runnable scenario as named, fleet sizes x seeds."""

    scenario: str  # as the user named it (the rows' scenario column, part of each key)
    runs_as: str  # the agvsumo scenario converted from a foreign .sumocfg, else ""
    controller: str
    sizes: tuple[int, ...]
    seeds: int
    duration: float
    settings: tuple[tuple[str, str], ...]
    profile: str
    out: Path

    @property
    def results(self) -> Path:
        return self.out / "runs.csv"

    def spec(self) -> Spec:
        """The batch of the sizing: one run per fleet size and seed, each what ``run
        --agvs N --seed S`` with the same settings does."""
        runs = [Run(self.scenario, self.controller, seed, self.duration, n, self.settings,
                    os.getcwd(), profile=self.profile, runs_as=self.runs_as)
                for n in self.sizes for seed in range(self.seeds)]  # fmt: skip
        names = sorted({name for name, _ in self.settings})
        return Spec(self.out / "size.toml", runs, self.results, names)


def size_table(frame: pd.DataFrame, sizes: list[int], capacity: int) -> pd.DataFrame:
    """One row per fleet size of ``frame`` (results rows, :mod:`agvsumo.experiment.results`) in
    ``sizes``: counts by status and mean and ``_ci95`` of :data:`MEASURES` over the runs
    that ended ok."""
    rows = []
    for n in sizes:
        group = frame[frame.agvs == n]
        ok = group[group.status == "ok"]
        row = {"agvs": n, "runs": len(group), "runs_ok": len(ok)}
        for status in BAD_STATUSES:
            row[status] = int((group.status == status).sum())
        row["other"] = len(group) - len(ok) - sum(row[s] for s in BAD_STATUSES)
        for m in MEASURES:
            row[m] = float(ok[m].mean()) if len(ok) else math.nan
            row[f"{m}_ci95"] = ci95(ok[m]) if len(ok) else math.nan
        row["capacity"] = capacity
        rows.append(row)
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class Recommendation:
    agvs: int | None  # None: no fleet size meets the rule
    line: str  # the last line ``size`` prints


def recommend(table: pd.DataFrame, target_wait: float | None = None) -> Recommendation:
    """The rule of the module docstring, on a :func:`size_table`.

    >>> t = pd.DataFrame({"agvs": [5, 10, 15], "runs": [2, 2, 2], "runs_ok": [2, 2, 1],
    ...                   "throughput_per_hour": [50.0, 99.0, 100.0],
    ...                   "wait_s": [300.0, 60.0, 40.0], "wait_all_s": [900.0, 80.0, 50.0]})
    >>> recommend(t).agvs, recommend(t, target_wait=100).agvs, recommend(t, 60).agvs
    (10, 10, None)
    """
    clean = table[(table.runs > 0) & (table.runs_ok == table.runs)].sort_values("agvs")
    unsafe = [int(n) for n in table[table.runs_ok < table.runs].agvs]
    note = f"; {_sizes(unsafe)} AGVs left out: a run did not end ok" if unsafe else ""
    if target_wait is not None:
        return _by_wait(clean, target_wait, note)
    clean = clean[clean.throughput_per_hour.notna()]
    if clean.empty:
        return Recommendation(None, "recommended: none (no fleet size had every run end ok)")
    best = clean.loc[clean.throughput_per_hour.idxmax()]
    pick = clean[clean.throughput_per_hour >= (1 - WITHIN) * best.throughput_per_hour].iloc[0]
    why = (
        f"smallest fleet within {WITHIN:.0%} of the best throughput: "
        f"{pick.throughput_per_hour:.1f}/h against {best.throughput_per_hour:.1f}/h at "
        f"{int(best.agvs)} AGVs; mean wait {_s(pick.wait_s)}, of all transports "
        f"{_s(pick.wait_all_s)}"
    )
    return Recommendation(int(pick.agvs), f"recommended: {int(pick.agvs)} AGVs ({why}{note})")


def _by_wait(clean: pd.DataFrame, target: float, note: str) -> Recommendation:
    waits = clean[clean.wait_all_s.notna()]
    if waits.empty:
        return Recommendation(None, f"recommended: none (no fleet size met --target-wait "
                                    f"{target:g} s: none had every run end ok)")  # fmt: skip
    best = waits.loc[waits.wait_all_s.idxmin()]
    best_text = f"best wait {_s(best.wait_all_s)} at {int(best.agvs)} AGVs"
    met = waits[waits.wait_all_s <= target]
    if met.empty:
        return Recommendation(None, f"recommended: none (no fleet size met --target-wait "
                                    f"{target:g} s; {best_text}{note})")  # fmt: skip
    pick = met.iloc[0]
    why = (
        f"smallest fleet with a mean wait of all transports of at most {target:g} s: "
        f"{_s(pick.wait_all_s)}, throughput {pick.throughput_per_hour:.1f}/h; {best_text}"
    )
    return Recommendation(int(pick.agvs), f"recommended: {int(pick.agvs)} AGVs ({why}{note})")


def _s(seconds: float) -> str:
    return "n/a" if math.isnan(seconds) else f"{seconds:.0f} s"


def _sizes(sizes: list[int]) -> str:
    return ", ".join(map(str, sizes))


def format_table(table: pd.DataFrame) -> str:
    """The printed table: a line per fleet size, means with their 95% half-widths."""
    ok = [f"{o}/{r}" for o, r in zip(table.runs_ok, table.runs, strict=True)]
    show = pd.DataFrame({"agvs": table.agvs, "ok": ok})
    for m, label in (("throughput_per_hour", "throughput/h"), ("wait_s", "wait s"),
                     ("wait_all_s", "wait all s")):  # fmt: skip
        show[label] = [_pm(v, h) for v, h in zip(table[m], table[f"{m}_ci95"], strict=True)]
    show["not ok"] = [", ".join(f"{row[s]} {s}" for s in (*BAD_STATUSES, "other") if row[s])
                      for _, row in table.iterrows()]  # fmt: skip
    return show.to_string(index=False)


def _pm(value: float, half: float) -> str:
    if math.isnan(value):
        return "-"
    return f"{value:.1f}" if math.isnan(half) else f"{value:.1f} ± {half:.1f}"


def plot_sizes(table: pd.DataFrame, path: Path, title: str, chosen: int | None) -> Path:
    """Throughput and mean waits against fleet size, means with 95% bands; fleet sizes
    with a run that did not end ok marked, the recommended one drawn as a line."""
    import matplotlib

    matplotlib.use("Agg")  # files only, never a window
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    for ax, measures in ((top, ("throughput_per_hour",)), (bottom, ("wait_s", "wait_all_s"))):
        for m in measures:
            mean, half = table[m].to_numpy(float), table[f"{m}_ci95"].fillna(0).to_numpy(float)
            ax.plot(table.agvs, mean, marker="o", label=LABELS[m])
            ax.fill_between(table.agvs, mean - half, mean + half, alpha=0.2)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        bad = table[table.runs_ok < table.runs]
        for n in bad.agvs:
            ax.axvline(n, color="tab:red", alpha=0.25, lw=6)
        if chosen is not None:
            ax.axvline(chosen, color="black", ls="--", lw=1)
        ax.grid(alpha=0.3)
    top.set_ylabel("transports dropped per hour")
    bottom.set_ylabel("mean wait (s)")
    bottom.set_xlabel("AGVs (red: a run did not end ok; dashed: recommended)")
    bottom.legend()
    top.set_title(title)
    make_dir(path.parent)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
