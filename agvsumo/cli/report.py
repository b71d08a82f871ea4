"""Printing a run's measures as a table people read."""

from __future__ import annotations

import sys

#: (key, label, unit, format) in the order of the report's figure 6.3
ROWS = [
    ("wait_s", "average transport wait, picked transports", "s", "{:.1f}"),
    ("wait_all_s", "average transport wait, all created (open: so far)", "s", "{:.1f}"),
    ("waiting", "average transports waiting", "", "{:.2f}"),
    ("distance_ratio", "average distance ratio", "", "{:.3f}"),
    ("considered", "average transports considered", "", "{:.2f}"),
    ("idle_pct", "AGV time idle", "%", "{:.1f}"),
    ("busy_pct", "AGV time busy (assigned or loaded)", "%", "{:.1f}"),
    ("distance_per_transport_m", "average distance per transport", "m", "{:.1f}"),
    ("throughput_per_100s", "throughput", "per 100 s", "{:.3f}"),
    ("throughput_per_hour", "throughput", "per hour", "{:.1f}"),
    ("transmissions_per_100s", "messages transmitted", "per 100 s", "{:.1f}"),
    ("receptions_per_100s", "messages received", "per 100 s", "{:.1f}"),
    ("wait_steps", "average transport wait, picked transports", "steps", "{:.1f}"),
    ("wait_all_steps", "average transport wait, all created (open: so far)", "steps", "{:.1f}"),
    ("throughput_per_100_steps", "throughput", "per 100 steps", "{:.3f}"),
    ("transmissions_per_100_steps", "messages transmitted", "per 100 steps", "{:.1f}"),
    (
        "receptions_per_100_steps",
        "messages received (the report's count)",
        "per 100 steps",
        "{:.1f}",
    ),
    ("lost_messages", "messages lost (msg_loss)", "", "{:.0f}"),
    ("dropped_messages", "messages dropped for want of airtime", "", "{:.0f}"),
    ("channel_load_pct", "channel load, busiest radio cell", "%", "{:.1f}"),
    ("airtime_wait_s", "average wait for airtime", "s", "{:.2f}"),
    ("transports_created", "transports created", "", "{:.0f}"),
    ("transports_done", "transports done", "", "{:.0f}"),
    ("transports_open_at_end", "transports waiting at the end", "", "{:.0f}"),
    ("distance_m", "distance driven, all AGVs", "m", "{:.0f}"),
    ("deadlocks", "deadlocks", "", "{:.0f}"),
    ("detours", "deadlock detours", "", "{:.0f}"),
    (
        "livelocks",
        "live-locks (a deadlock or a yield back 10 times, no work between)",
        "",
        "{:.0f}",
    ),
    (
        "longest_no_progress_s",
        "longest time without a pick-up or drop while work waited",
        "s",
        "{:.0f}",
    ),
    ("collisions", "collisions", "", "{:.0f}"),
    ("shared_station_steps", "steps with a shared station", "", "{:.0f}"),
    ("head_on_steps", "steps with AGVs head-on", "", "{:.0f}"),
    ("teleports", "teleports", "", "{:.0f}"),
]
#: printed when the run had batteries
ENERGY_ROWS = [
    ("energy_kwh", "energy drawn, all AGVs", "kWh", "{:.3f}"),
    ("charged_kwh", "energy charged, all AGVs", "kWh", "{:.3f}"),
    ("charging_pct", "AGV time charging", "%", "{:.1f}"),
    ("charges_per_agv_hour", "charges begun", "per AGV-hour", "{:.3f}"),
    ("min_soc_pct", "lowest state of charge", "%", "{:.1f}"),
    ("stranded_agvs", "AGVs stranded (battery empty)", "", "{:.0f}"),
]


def format_measures(measures: dict[str, float]) -> list[str]:
    energy = measures.get("energy_kwh", float("nan"))
    rows = ROWS + (ENERGY_ROWS if energy == energy else [])  # batteries on: not nan
    width = max(len(f"{label} ({unit})" if unit else label) for _, label, unit, _ in rows)
    lines = []
    for key, label, unit, fmt in rows:
        name = f"{label} ({unit})" if unit else label
        value = measures.get(key, float("nan"))
        text = "n/a" if value != value else fmt.format(value)
        lines.append(f"  {name:<{width}}  {text:>10}")
    return lines


def print_summary(result, file=None) -> None:
    file = sys.stdout if file is None else file  # the stream of the call, not of the import
    c = result.config
    print(
        f"{c.scenario} | controller {c.controller} | profile {c.profile} | "
        f"{int(result.measures['agvs'])} AGVs | "
        f"{result.measures['simulated_s']:.0f} s simulated | seed {c.seed} | "
        f"status {result.status} | {result.wall_s:.1f} s wall",
        file=file,
    )
    for line in format_measures(result.measures):
        print(line, file=file)
