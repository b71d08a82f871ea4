"""Figures from batch results (matplotlib, PNG), after the report's chapter 6.

Each function takes the complete rows of a results file
(:func:`agvsumo.experiment.results.read_results`)
and writes one PNG; :func:`plot_all` writes every figure the results can support.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, never a window

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from agvsumo.experiment.summary import ci95, config_columns
from agvsumo.files import make_dir

LABELS = {
    "wait_s": "average transport wait (s)",
    "wait_all_s": "average wait, all transports (s)",
    "waiting": "average transports waiting",
    "distance_ratio": "average distance ratio",
    "considered": "average transports considered",
    "idle_pct": "AGV time idle (%)",
    "distance_per_transport_m": "distance per transport (m)",
    "throughput_per_hour": "throughput (per hour)",
    "transmissions_per_100_steps": "messages transmitted (per 100 steps)",
    "receptions_per_100_steps": "messages received (per 100 steps)",
    "charging_pct": "AGV time charging (%)",
    "min_soc_pct": "lowest state of charge (%)",
    "stranded_agvs": "AGVs stranded (battery empty)",
    "energy_kwh": "energy drawn, all AGVs (kWh)",
}
#: plotted against each varying parameter; the energy measures where runs had batteries
SHOWN = ("wait_s", "wait_all_s", "distance_per_transport_m", "throughput_per_hour")
ENERGY_SHOWN = ("charging_pct", "min_soc_pct", "stranded_agvs", "energy_kwh")


def _ok(frame: pd.DataFrame) -> pd.DataFrame:
    """Runs that ended cleanly (failed and deadlocked runs are left out of the figures)."""
    return frame[frame.status == "ok"]


def _save(fig, path: Path) -> Path:
    make_dir(path.parent)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def measure_vs_parameter(
    frame: pd.DataFrame,
    parameter: str,
    measure: str,
    path: Path,
    x: pd.Series | None = None,
    xlabel: str | None = None,
) -> Path:
    """A measure against a parameter, mean with a 95% band per controller. A parameter
    that is not a number (a boolean such as ``lanes``, a name) gets a categorical axis,
    its values side by side with error bars instead of a line between them; the other
    parameters that vary in the results are named in the title (the means are over them)."""
    data = _ok(frame).copy()
    data["_x"] = x.loc[data.index] if x is not None else data[parameter]
    numeric = _numeric(data["_x"])
    values = sorted(data["_x"].dropna().unique(), key=str)
    fig, ax = plt.subplots(figsize=(6, 4))
    # a controller without the parameter (cnet has no paramPrior) has nothing to draw here
    groups = [(c, g) for c, g in data.groupby("controller") if g["_x"].notna().any()]
    for k, (controller, group) in enumerate(groups):
        stats = group.groupby("_x")[measure].agg(["mean", ci95]).sort_index()
        # (every measure is 0 or more: an interval is not drawn below 0)
        low = np.minimum(stats["ci95"], stats["mean"].clip(lower=0))
        if numeric:
            xs = stats.index.to_numpy(dtype=float)
            ax.plot(xs, stats["mean"], marker="o", label=controller)
            ax.fill_between(xs, stats["mean"] - low, stats["mean"] + stats["ci95"],
                            alpha=0.2)  # fmt: skip
        else:
            dodge = 0.12 * (k - (len(groups) - 1) / 2)  # side by side, not on top
            xs = [values.index(v) + dodge for v in stats.index]
            ax.errorbar(xs, stats["mean"], yerr=[low, stats["ci95"]], marker="o", linestyle="none",
                        capsize=3, label=controller)  # fmt: skip
    if not numeric:
        ax.set_xticks(range(len(values)), [str(v) for v in values])
    ax.set_xlabel(xlabel or parameter)
    ax.set_ylabel(LABELS.get(measure, measure))
    others = _others(frame, parameter)
    if others:
        ax.set_title(f"mean over {', '.join(others)}", fontsize=9)
    ax.legend()
    ax.grid(alpha=0.3)
    return _save(fig, path)


def _others(frame: pd.DataFrame, parameter: str) -> list[str]:
    """The configuration columns other than ``parameter`` that vary: a mean is over them."""
    return [c for c in config_columns(frame) if c not in ("scenario", "controller", parameter)
            and frame[c].nunique() > 1]  # fmt: skip


def _numeric(values: pd.Series) -> bool:
    """Whether a parameter's values are numbers to draw on a continuous axis (booleans,
    and numbers written as text of a boolean, are not)."""
    if values.dtype == bool or set(map(str, values.dropna().unique())) <= {"True", "False"}:
        return False
    given = values.dropna()  # (a controller without the parameter has no value for it)
    return bool(len(given)) and bool(pd.to_numeric(given, errors="coerce").notna().all())


def field_vs_cnet(frame: pd.DataFrame, path: Path, measures: list[str] | None = None) -> Path:
    """CNET against the field method on every measure, in percent (figure 6.3), with the
    95% interval of the difference of the means (Welch), in percent of the field's."""
    measures = measures or [m for m in LABELS if m in frame]
    ok = _ok(frame)
    cnet, field = ok[ok.controller == "cnet"], ok[ok.controller == "field"]
    diff, half = [], []
    for m in measures:
        base = field[m].mean()
        diff.append(100 * (cnet[m].mean() - base) / base if base else np.nan)
        spread = np.hypot(ci95(cnet[m]), ci95(field[m]))  # (each half-width: t * s / sqrt n)
        half.append(100 * spread / abs(base) if base else np.nan)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.barh([LABELS[m] for m in measures], diff, xerr=half, capsize=3,
            color=["#c62828" if d > 0 else "#1565c0" for d in diff])  # fmt: skip
    ax.axvline(0, color="black", lw=0.8)
    ax.set_xlabel("CNET against the field method (%, 95% interval)")
    ax.invert_yaxis()
    ax.grid(axis="x", alpha=0.3)
    return _save(fig, path)


def json_table(frame: pd.DataFrame, column: str) -> pd.DataFrame:
    """A per-run JSON table column in long form: controller, key, x, y (clean runs)."""
    rows = []
    for _, row in _ok(frame).iterrows():
        if not isinstance(row[column], str):
            continue  # a run without the table (the taxi peer's: it keeps no such record)
        for k, v in json.loads(row[column]).items():
            rows.append({"controller": row["controller"], "key": row["key"], "x": k, "y": v})
    return pd.DataFrame(rows, columns=["controller", "key", "x", "y"])


def wait_by_pick(frame: pd.DataFrame, path: Path) -> Path:
    """Mean wait per pick location, per controller (figure 6.4): the locations are
    categories, so bars side by side, not a line between them."""
    table = json_table(frame, "wait_by_pick")
    table["n"] = table.x.str.extract(r"(\d+)$", expand=False).astype(float)
    names = table.drop_duplicates("x").sort_values(["n", "x"]).x.tolist()
    fig, ax = plt.subplots(figsize=(10, 4))
    groups = list(table.groupby("controller"))
    width = 0.8 / max(len(groups), 1)
    for k, (controller, group) in enumerate(groups):
        stats = group.groupby("x").y.agg(["mean", ci95]).reindex(names)
        xs = np.arange(len(names)) + (k - (len(groups) - 1) / 2) * width
        ax.bar(xs, stats["mean"], width, yerr=stats["ci95"], capsize=2, label=controller)
    ax.set_xticks(range(len(names)), names, rotation=90 if len(names) > 20 else 0)
    ax.set_xlabel("pick location (p1..p6: the remote ones)")
    ax.set_ylabel("average wait (s)")
    ax.legend()
    ax.grid(axis="y", alpha=0.3)
    return _save(fig, path)


def waiting_over_time(frame: pd.DataFrame, path: Path) -> Path:
    """Transports waiting over time, averaged over the runs (figure 6.5)."""
    table = json_table(frame, "waiting_over_time")
    table["t"] = table.x.astype(float)
    fig, ax = plt.subplots(figsize=(7, 4))
    for controller, group in table.groupby("controller"):
        means = group.groupby("t").y.mean()
        ax.plot(means.index / 60, means.to_numpy(), label=controller)
    ax.set_xlabel("time (min)")
    ax.set_ylabel("transports waiting")
    ax.legend()
    ax.grid(alpha=0.3)
    return _save(fig, path)


def wait_by_priority(frame: pd.DataFrame, path: Path, parameter: str = "paramPrior") -> Path:
    """Normalised wait by initial priority for each value of ``parameter`` (figure 6.10)."""
    data = _ok(frame)
    fig, ax = plt.subplots(figsize=(6, 4))
    for value, group in data.groupby(parameter):
        table = json_table(group, "wait_by_priority")
        table["p"] = table.x.astype(int)
        means = table.groupby("p").y.mean()
        ax.plot(means.index, (means / means.max()).to_numpy(), marker="o",
                label=f"{parameter} = {value:g}")  # fmt: skip
    ax.set_xlabel("initial priority")
    ax.set_ylabel("normalised average wait")
    others = _others(data[data[parameter].notna()], parameter)
    who = ", ".join(sorted(data.loc[data[parameter].notna(), "controller"].unique()))
    ax.set_title(f"{who}{': mean over ' + ', '.join(others) if others else ''}", fontsize=9)
    ax.legend()
    ax.grid(alpha=0.3)
    return _save(fig, path)


def percent_vs_default(frame: pd.DataFrame, parameter: str, default: float,
                       measures: list[str], path: Path) -> Path:  # fmt: skip
    """Measures in percent difference from the parameter's default (figures 6.11-6.17)."""
    data = _ok(frame)
    fig, ax = plt.subplots(figsize=(6, 4))
    base = data[np.isclose(data[parameter].astype(float), default)]
    for m in measures:
        means = data.groupby(parameter)[m].mean()
        ax.plot(means.index.astype(float), 100 * (means / base[m].mean() - 1), marker="o",
                label=LABELS.get(m, m))  # fmt: skip
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xlabel(parameter)
    ax.set_ylabel(f"% against {parameter} = {default:g}")
    ax.legend()
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_all(frame: pd.DataFrame, out: Path) -> list[Path]:
    """Every figure these results support: per varying parameter, per controller pair;
    with several profiles, each profile's figures in a folder of its own."""
    if "profile" in frame and frame.profile.nunique() > 1:
        return [p for name, group in frame.groupby("profile") for p in plot_all(group, out / name)]
    written = []
    controllers = set(frame.controller)
    keys = [c for c in config_columns(frame) if c != "controller"]
    one_config = all(len(g.groupby(keys, dropna=False)) == 1
                     for _, g in frame.groupby("controller"))  # fmt: skip
    if {"field", "cnet"} <= controllers and one_config:
        written += [field_vs_cnet(frame, out / "field-vs-cnet.png"),
                    wait_by_pick(frame, out / "wait-by-pick.png"),
                    waiting_over_time(frame, out / "waiting-over-time.png")]  # fmt: skip
    varying = [c for c in config_columns(frame)
               if c not in ("scenario", "controller") and frame[c].nunique() > 1]  # fmt: skip
    for parameter in varying:
        energy = [m for m in ENERGY_SHOWN if m in frame and frame[m].notna().any()]
        for measure in [m for m in SHOWN if m in frame] + energy:  # older results lack some
            written.append(
                measure_vs_parameter(
                    frame, parameter, measure, out / f"{measure}-vs-{parameter}.png"
                )
            )
    if {"agvs", "creation_rate"} <= set(varying):  # figures 6.6, 6.7, 6.9
        ratio = frame.agvs.astype(float) / frame.creation_rate.astype(float)
        for measure in ("wait_s", "distance_per_transport_m"):
            written.append(
                measure_vs_parameter(
                    frame,
                    "agvs",
                    measure,
                    out / f"{measure}-vs-agv-transport-ratio.png",
                    x=ratio,
                    xlabel="AGVs / creation rate (AGV-transport ratio, s)",
                )
            )
    if "paramPrior" in varying:
        written.append(wait_by_priority(frame, out / "wait-by-priority.png"))
    return written


def run_over_time(samples: pd.DataFrame, path: Path, title: str = "") -> Path:
    """One run's ``samples.csv`` (a ``run --out`` folder): transports waiting over time,
    and with batteries the fleet's mean and lowest state of charge beneath; ``title``
    names the run."""
    energy = "soc_mean_pct" in samples and samples.soc_mean_pct.notna().any()
    fig, axes = plt.subplots(2 if energy else 1, 1, figsize=(7, 5.5 if energy else 3.2),
                             sharex=True, squeeze=False)  # fmt: skip
    # (minutes for a run under two hours: a 300 s run on an hours axis was 0-0.08 h)
    unit, per = ("h", 3600) if samples.time.max() >= 7200 else ("min", 60)
    hours = samples.time / per
    top = axes[0][0]
    top.plot(hours, samples.waiting, lw=0.8)
    top.set_ylabel("transports waiting")
    top.grid(alpha=0.3)
    if energy:
        ax = axes[1][0]
        ax.plot(hours, samples.soc_mean_pct, label="mean")
        ax.plot(hours, samples.soc_min_pct, ls=":", label="lowest")
        ax.set_ylabel("state of charge (%)")
        ax.set_ylim(0, 100)
        ax.legend()
        ax.grid(alpha=0.3)
    axes[-1][0].set_xlabel(f"time ({unit})")
    if title:
        fig.suptitle(title, fontsize=10)
    return _save(fig, path)
