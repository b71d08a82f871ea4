"""The channel study (issue 13): every controller against message loss and against the
channel's capacity, as a section of ``docs/results.md``.

``python tools/studies/channel_study.py [--workers N]`` runs ``specs/channel-loss.toml`` and
``specs/channel-bandwidth.toml`` (finished runs are reused) and prints the section;
``tools/studies/report_results.py`` puts it into ``docs/results.md``. Each finding is computed from
the rows: the loss at which each method's mean wait has grown by half, and the smallest
capacity at which it still works (mean wait within 1.5x and throughput within 10% of the
unlimited channel's).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results
from agvsumo.experiment.summary import summarize

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
FIGS = ROOT / "docs" / "results"
#: A WLAN cell's broadcasts go at its basic rate, 6 Mbit/s in 802.11g/n at 2.4 GHz.
WLAN_BPS = 750_000
#: The radio modems of older AGV systems: 19.2 kbit/s.
MODEM_BPS = 2_400
SHOWN = ["wait_s", "wait_all_s", "throughput_per_hour", "transmissions_per_100s",
         "receptions_per_100s", "lost_messages", "dropped_messages",
         "channel_load_pct"]  # fmt: skip
WORKS = (1.5, 0.9)  # wait at most 1.5x, throughput at least 0.9x the perfect channel's


def _table(s: pd.DataFrame, key: str, measures: list[str]) -> str:
    lines = ["| controller | " + key + " | " + " | ".join(measures) + " |",
             "|" + "---|" * (len(measures) + 2)]  # fmt: skip
    for _, row in s.iterrows():
        cells = [
            "n/a" if pd.isna(row[m]) else f"{row[m]:.4g} ± {row[m + '_ci95']:.2g}" for m in measures
        ]
        value = "unlimited" if key == "msg_bandwidth" and row[key] == 0 else f"{row[key]:g}"
        lines.append(f"| {row['controller']} | {value} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _breaks(s: pd.DataFrame, key: str, ordered: list[float]) -> dict[str, float | None]:
    """Per controller: the first value of ``key`` along ``ordered`` (from the perfect
    channel outwards) at which it no longer works (see WORKS), None if it always does."""
    out = {}
    for name, rows in s.groupby("controller", sort=False):
        rows = rows.set_index(key)
        base = rows.loc[ordered[0]]
        out[name] = None
        for value in ordered[1:]:
            r = rows.loc[value]
            slow = r.wait_all_s > WORKS[0] * base.wait_all_s
            fewer = r.throughput_per_hour < WORKS[1] * base.throughput_per_hour
            if slow or fewer or r.status_ok < 1.0:
                out[name] = value
                break
    return out


def _summary(frame: pd.DataFrame, key: str) -> pd.DataFrame:
    s = summarize(frame, SHOWN)
    ok = frame.assign(ok=(frame.status == "ok").astype(float))
    s["status_ok"] = s.apply(
        lambda r: ok[(ok.controller == r.controller) & (ok[key] == r[key])].ok.mean(), axis=1
    )
    return s.sort_values(["controller", key]).reset_index(drop=True)


def _plot(s: pd.DataFrame, key: str, path: Path, xlabel: str, log: bool) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for name, rows in s.groupby("controller", sort=False):
        if log:  # unlimited (0) drawn to the right of every capacity
            rows = rows.assign(_x=rows[key].replace(0, WLAN_BPS * 2)).sort_values("_x")
        x = rows["_x"] if log else rows[key]
        for ax, m in zip(axes, ["wait_all_s", "throughput_per_hour"], strict=True):
            ax.errorbar(x, rows[m], yerr=rows[m + "_ci95"], marker="o", capsize=3, label=name)
    for ax, m in zip(axes, ["mean wait, all transports (s)", "throughput (per hour)"],
                     strict=True):  # fmt: skip
        ax.set_xlabel(xlabel)
        ax.set_ylabel(m)
        if log:
            ax.set_xscale("log")
            ax.axvline(MODEM_BPS, color="grey", ls=":", lw=1)
            ax.axvline(WLAN_BPS, color="grey", ls="--", lw=1)
            ax.text(MODEM_BPS, ax.get_ylim()[1], " 19.2 kbit/s modem", va="top", fontsize=7)
            ax.text(WLAN_BPS, ax.get_ylim()[1], " WLAN 6 Mbit/s", va="top", fontsize=7)
            ax.text(WLAN_BPS * 2, ax.get_ylim()[0], "unlimited", ha="center", va="bottom",
                    fontsize=7)  # fmt: skip
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _part(title: str, text: str, s: pd.DataFrame, key: str, measures: list[str],
          breaks: dict[str, float | None], unit: str, extra: tuple = ()) -> list[str]:  # fmt: skip
    """A subsection: its table, its figure and where each method stops working."""
    stem = "channel-loss" if key == "msg_loss" else "channel-bandwidth"
    last = s[key].replace(0, math.inf).min() if key == "msg_bandwidth" else s[key].max()
    out = [f"### {title}", "", *([text, ""] if text else []), _table(s, key, measures), "",
           f"![{stem}](results/{stem}.png)", ""]  # fmt: skip
    out += list(extra)
    for name, value in breaks.items():
        if value is None:
            out.append(f"* {name}: works at every setting, to {last:g} {unit}.")
        else:
            out.append(f"* {name}: stops working at {value:g} {unit}.")
    return [*out, ""]


def _needs(s: pd.DataFrame) -> tuple[float, dict[str, float]]:
    """Each method's airtime need in bytes/s, measured at the largest finite capacity (the
    share of it in use times the capacity)."""
    top = s[s.msg_bandwidth > 0].msg_bandwidth.max()
    rows = s[s.msg_bandwidth == top]
    return top, {r.controller: r.channel_load_pct / 100 * top for _, r in rows.iterrows()}


def _need(s: pd.DataFrame) -> str:
    top, need = _needs(s)
    parts = [f"{name} {value:,.0f}" for name, value in need.items()]
    return ", ".join(parts) + f" bytes/s (measured at {top:,.0f} B/s)"


def _fits(s: pd.DataFrame) -> tuple[str, ...]:
    """The largest need against a WLAN cell and a radio modem."""
    _, need = _needs(s)
    name = max(need, key=need.get)
    return (
        f"* The largest need, {name}'s {need[name]:,.0f} B/s, is "
        f"{100 * need[name] / WLAN_BPS:.2g}% of a WLAN cell's broadcast capacity and "
        f"{100 * need[name] / MODEM_BPS:.0f}% of a 19.2 kbit/s modem's.",
    )


def section(workers: int | None = None, cluster: str | None = None) -> str:
    """Run both studies (reusing finished runs) and return the markdown section."""
    frames = {}
    for stem in ("channel-loss", "channel-bandwidth"):
        spec = read_spec(SPECS / f"{stem}.toml")
        frames[stem] = read_results(run_batch(spec, workers=workers, cluster=cluster))
    loss = _summary(frames["channel-loss"], "msg_loss")
    bw = _summary(frames["channel-bandwidth"], "msg_bandwidth")
    _plot(loss, "msg_loss", FIGS / "channel-loss.png", "message loss probability", False)
    _plot(bw, "msg_bandwidth", FIGS / "channel-bandwidth.png", "capacity (bytes/s)", True)
    loss_breaks = _breaks(loss, "msg_loss", sorted(loss.msg_loss.unique()))
    capacities = sorted(bw.msg_bandwidth.unique(), key=lambda b: math.inf if b == 0 else -b)
    bw_breaks = _breaks(bw, "msg_bandwidth", capacities)
    runs = len(frames["channel-loss"]) + len(frames["channel-bandwidth"])
    lines = [
        "## The channel: loss and bandwidth for every controller",
        "",
        f"`specs/channel-loss.toml`, `specs/channel-bandwidth.toml`: {runs} runs, the "
        "warehouse, 14 AGVs, the default load on replayed demand, 5 seeds x 2 h. Every "
        "controller's messages go through the same channel ([channel.md](channel.md)). "
        "`wait_all_s` counts every transport created, those still waiting at the end with "
        "their wait so far. A method *works* at a setting while its mean wait stays within "
        f"{WORKS[0]}x and its throughput within {100 - 100 * WORKS[1]:.0f}% of the perfect "
        "channel's, and no run deadlocks.",
        "",
    ]
    lines += _part("Loss", "", loss, "msg_loss", ["wait_all_s", "throughput_per_hour",
                   "transmissions_per_100s", "lost_messages"], loss_breaks, "loss")  # fmt: skip
    need = (
        "Capacity for the whole floor, in bytes per second; on a perfect channel the methods "
        f"need {_need(bw)}. A typical industrial WLAN cell carries broadcasts at its 6 Mbit/s "
        f"basic rate ({WLAN_BPS:,} B/s, the dashed line); the 19.2 kbit/s radio modems of older "
        f"AGV systems carry {MODEM_BPS:,} B/s (dotted)."
    )
    lines += _part("Bandwidth", need, bw, "msg_bandwidth", ["wait_all_s", "throughput_per_hour",
                   "channel_load_pct", "dropped_messages"], bw_breaks, "B/s",
                   _fits(bw))  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args(argv)
    print(section(args.workers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
