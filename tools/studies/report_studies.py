"""The report's studies, each summarised into a table, its findings beside the report's
(with a verdict: holds here or not) and its figures; :mod:`report_results` runs them.

Every function takes the complete rows of one spec's results and the name its figures
start with, and returns a :class:`Study`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from agvsumo.experiment.summary import DEFAULT_MEASURES, paired_difference, summarize
from agvsumo.viz.plots import (
    field_vs_cnet,
    json_table,
    measure_vs_parameter,
    percent_vs_default,
    wait_by_pick,
    wait_by_priority,
    waiting_over_time,
)

FIGS = Path(__file__).resolve().parents[2] / "docs" / "results"
SHOWN = DEFAULT_MEASURES


def md_table(summary: pd.DataFrame, keys: list[str], measures: list[str]) -> str:
    head = "| " + " | ".join(keys + measures) + " |"
    rule = "|" + "---|" * (len(keys) + len(measures))
    lines = [head, rule]
    for _, row in summary.iterrows():
        cells = [f"{row[k]:g}" if isinstance(row[k], float) else str(row[k]) for k in keys]
        cells += [
            "n/a" if pd.isna(row[m]) else f"{row[m]:.3g} ± {row[m + '_ci95']:.2g}" for m in measures
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


@dataclass(frozen=True)
class Finding:
    """One of the report's findings set beside ours (``holds`` None: numbers only)."""

    label: str  # what the report found, the same under every profile
    value: str  # ours, in short
    holds: bool | None
    note: str = ""  # the numbers behind the value

    def line(self) -> str:
        note = f" ({self.note})" if self.note else ""
        end = "." if self.holds is None else f": {verdict(self.holds)}."
        return f"* {self.label}: {self.value}{note}{end}"

    def cell(self) -> str:
        return self.value if self.holds is None else f"{self.value}: {verdict(self.holds)}"


@dataclass
class Study:
    table: str
    findings: list[Finding]
    figures: list[Path]
    intro: str = ""
    extra: list[str] = field(default_factory=list)  # lines after the findings

    def body(self) -> str:
        lines = [self.intro, ""] if self.intro else []
        lines += [self.table, ""] + [f.line() for f in self.findings] + self.extra
        lines += [""] + [f"![{p.stem}](results/{p.name})" for p in self.figures]
        return "\n".join(lines)


def verdict(ok: bool) -> str:
    return "**holds here**" if ok else "**does not hold here**"


def pct(a: float, b: float) -> float:
    return 100.0 * (a - b) / b


def study_6_2_3(frame: pd.DataFrame, name: str) -> Study:
    s = summarize(frame, SHOWN).set_index("controller")
    figs = [field_vs_cnet(frame, FIGS / f"{name}-field-vs-cnet.png"),
            wait_by_pick(frame, FIGS / f"{name}-wait-by-pick.png"),
            waiting_over_time(frame, FIGS / f"{name}-waiting-over-time.png")]  # fmt: skip
    f, c = s.loc["field"], s.loc["cnet"]
    found = []
    for m, label, report in [("wait_s", "wait", 138), ("waiting", "transports waiting", 79),
                             ("distance_per_transport_m", "distance per transport", 34),
                             ("throughput_per_hour", "throughput", -27)]:  # fmt: skip
        d = pct(c[m], f[m])
        found.append(
            Finding(
                f"CNET's {label} against the field method (report {report:+d}%)",
                f"{d:+.0f}%",
                np.sign(d) == np.sign(report) and abs(d) >= 10,
            )
        )
    found.append(Finding("CNET's wait over all transports, open ones counted so far, against "
                         "the field method", f"{pct(c.wait_all_s, f.wait_all_s):+.0f}%", None,
                         f"{c.wait_all_s:.0f} s and {f.wait_all_s:.0f} s"))  # fmt: skip
    found.append(Finding(
        "Field distance ratio (report 1.15), transports considered (1.9), messages received "
        "per 100 steps (1,036)",
        f"{f.distance_ratio:.2f}, {f.considered:.2f}, {f.receptions_per_100_steps:.0f}", None,
        f"the report counts a message once per agent that receives it, 4.3.1; transmitted: "
        f"{f.transmissions_per_100_steps:.0f}"))  # fmt: skip
    offered = frame.groupby("controller").transports_created.mean() * 3600 / frame.duration.iloc[0]
    found.append(Finding(
        "Transports created per hour; done per hour by field, CNET",
        f"{offered.mean():.1f}; {f.throughput_per_hour:.1f}, {c.throughput_per_hour:.1f}", None,
        "where both deliver what is created, the demand, not the method, sets the throughput: "
        "docs/field-vs-cnet.md"))  # fmt: skip
    found.append(_remote_wait(frame))
    return Study(md_table(s.reset_index(), ["controller"], SHOWN), found, figs)


def _remote_wait(frame: pd.DataFrame) -> Finding:
    """Report 6.2.3/figure 6.4: the field method makes p1..p6 wait longer than CNET."""
    table = json_table(frame, "wait_by_pick")
    table["remote"] = table.x.isin({f"p{i}" for i in range(1, 7)})
    means = table.groupby(["controller", "remote"]).y.mean()
    f_r, f_o = means["field", True], means["field", False]
    c_r, c_o = means["cnet", True], means["cnet", False]
    return Finding("The field method's wait less evenly spread: remote picks p1..p6 wait "
                   "longer, against its other picks, than with CNET (starvation, figure 6.4)",
                   f"field {f_r / f_o:.1f}x, CNET {c_r / c_o:.1f}x", f_r / f_o > c_r / c_o,
                   f"{f_r:.0f} s and {c_r:.0f} s")  # fmt: skip


def study_6_2_4(frame: pd.DataFrame, name: str) -> Study:
    frame = frame.copy()
    frame["ratio"] = frame.agvs / frame.creation_rate
    shown = ["wait_s", "wait_all_s", "distance_per_transport_m"]
    s = summarize(frame.drop(columns=["ratio"]), shown)
    figs = [measure_vs_parameter(frame, "agvs", m, FIGS / f"{name}-{m}-vs-ratio.png",
                                 x=frame.ratio, xlabel="AGVs / creation rate (s)")
            for m in ("wait_s", "distance_per_transport_m")]  # fmt: skip
    piv = s.pivot_table(index=["agvs", "creation_rate"], columns="controller",
                        values=["wait_s", "distance_per_transport_m"])  # fmt: skip
    piv = piv.reset_index()
    ratio = piv.agvs / piv.creation_rate
    wait_gap = pct(piv[("wait_s", "cnet")], piv[("wait_s", "field")])
    dist_gap = pct(piv[("distance_per_transport_m", "cnet")],
                   piv[("distance_per_transport_m", "field")])  # fmt: skip
    rho = stats.spearmanr(ratio, wait_gap).statistic
    order = np.argsort(ratio.to_numpy())
    lo, hi = order[0], order[-1]
    found = [
        Finding("CNET's extra wait shrinks as the AGV-transport ratio grows (figure 6.6)",
                f"Spearman rho {rho:+.2f}", rho < 0, f"from {wait_gap.iloc[lo]:+.0f}% at the "
                f"lowest ratio to {wait_gap.iloc[hi]:+.0f}% at the highest"),
        Finding("CNET's distance per transport higher than the field method's at the lowest "
                "ratio, lower at the highest (figure 6.7)",
                f"{dist_gap.iloc[lo]:+.0f}%, {dist_gap.iloc[hi]:+.0f}%",
                dist_gap.iloc[lo] > 0 > dist_gap.iloc[hi]),
    ]  # fmt: skip
    return Study(md_table(s, ["controller", "agvs", "creation_rate"], shown), found, figs)


def study_6_3(frame: pd.DataFrame, name: str, parameter: str, default: float) -> Study:
    shown = ["wait_s", "wait_all_s", "distance_per_transport_m", "transmissions_per_100_steps",
             "receptions_per_100_steps"]  # fmt: skip
    s = summarize(frame, shown).sort_values(parameter)
    figs = [percent_vs_default(frame, parameter, default,
                               ["wait_s", "wait_all_s", "distance_per_transport_m"],
                               FIGS / f"{name}-{parameter}.png")]  # fmt: skip
    by = s.set_index(parameter)
    w, d = by.wait_s, by.distance_per_transport_m
    lo, hi = w.index.min(), w.index.max()
    at = lambda v, x: f"{pct(v[x], v[default]):+.0f}% at {x:g}"  # noqa: E731
    vs = f"against {parameter} = {default:g}"
    if parameter == "paramPrior":
        figs.append(wait_by_priority(frame, FIGS / f"{name}-paramPrior-wait-by-priority.png"))
        r = _priority_slopes(frame)
        found = [
            Finding("Mean wait of priority 10 over that of priority 1 flat at paramPrior 0, "
                    "lower as paramPrior grows (figure 6.10; within 0.05 above the default)",
                    ", ".join(f"{v:g}: {r[v]:.2f}" for v in sorted(r)),
                    r[lo] - r[default] > 0.1 and r[hi] <= r[default] + 0.05),
            Finding("Distance per transport grows with paramPrior (figure 6.11)",
                    f"{at(d, hi)} {vs}", d[hi] > d[default]),
        ]  # fmt: skip
    elif parameter in ("paramCluster", "paramAGV"):
        fig = "6.13" if parameter == "paramCluster" else "6.14"
        found = [Finding(f"Wait lower with {parameter} than without, higher when it is too "
                         f"high (figure {fig})", f"{at(w, lo)}, {at(w, hi)} {vs}",
                         w[default] < w[lo] and w[hi] > w.min())]  # fmt: skip
    elif parameter == "agvRange":
        got, sent = by.receptions_per_100_steps, by.transmissions_per_100_steps
        found = [
            Finding("Wait lower with an AGV field than with none, higher when its range is "
                    "too large (figure 6.15)", f"{at(w, lo)} m, {at(w, hi)} m {vs} m",
                    w[default] < w[lo] and w[hi] > w[default]),
            Finding("Messages grow dramatically with the AGV range, \"as more AGVs are in "
                    "range\" (figure 6.16: receptions)", f"received {at(got, hi)} m",
                    got[hi] > 1.2 * got[default], f"transmitted {at(sent, hi)} m"),
        ]  # fmt: skip
    else:  # lookAhead
        found = [Finding("Longer waits with a longer look-ahead (figure 6.17)",
                         f"{at(w, hi)} m {vs} m", w[hi] > w[default])]  # fmt: skip
    return Study(md_table(s, [parameter], shown), found, figs)


def _priority_slopes(frame: pd.DataFrame) -> dict[float, float]:
    """Per paramPrior: the mean wait of priority 10 over that of priority 1."""
    out = {}
    for value, group in frame.groupby("paramPrior"):
        table = json_table(group, "wait_by_priority")
        means = table.groupby(table.x.astype(int)).y.mean()
        out[float(value)] = means.get(10, np.nan) / means.get(1, np.nan)
    return out


PEER_MEASURES = {  # measure -> True when higher is better
    "wait_s": False, "wait_all_s": False, "waiting": False, "distance_per_transport_m": False,
    "throughput_per_hour": True, "transmissions_per_100_steps": False,
}  # fmt: skip


def winners(frame: pd.DataFrame, load: float) -> tuple[list[str], list[str]]:
    """Which method wins each measure at one load, against the runner-up, paired by seed:
    the lines to print, and the clear wins ("METHOD on MEASURE")."""
    here = frame[frame.creation_rate == load]
    lines, clear_wins = [], []
    for m, higher in PEER_MEASURES.items():
        means = here[here.status == "ok"].groupby("controller")[m].mean().dropna()
        if len(means) < 2:
            continue
        order = means.sort_values(ascending=not higher)
        best = order.index[0]
        # the runner-up is the best method that did something else (SUMO's two greedy
        # dispatchers, and greedy and CNET at a light load, can give the same runs)
        same = [c for c in order.index[1:] if paired_difference(here, best, c, m)[1:] == (0.0, 0.0)]
        rest = [c for c in order.index[1:] if c not in same]
        if not rest:
            continue
        second = rest[0]
        gap, lo, hi = paired_difference(here, best, second, m)
        clear = lo > 0 or hi < 0
        label = LABEL_OF.get(m, m)
        if clear:
            clear_wins.append(f"{best} on {label.lower()}")
        rel = 100 * gap / means[second]
        twins = f" (= {', '.join(same)})" if same else ""
        lines.append(
            f"* {label}: **{best}**{twins} {means[best]:.3g}, then {second} {means[second]:.3g} "
            f"(paired difference {gap:+.3g}, 95% interval [{lo:.3g}, {hi:.3g}], {rel:+.0f}%): "
            + ("a clear win" if clear else "a tie within the interval")
            + "."
        )
        if m in ("wait_s", "wait_all_s", "throughput_per_hour"):
            behind = []
            for c in order.index[1:]:
                g, lo_c, hi_c = paired_difference(here, c, best, m)
                if (lo_c > 0 or hi_c < 0) and abs(g) > 0.1 * abs(means[best]):
                    ref = means[best] / 100
                    behind.append(f"{c} {g / ref:+.0f}% [{lo_c / ref:+.0f}%, {hi_c / ref:+.0f}%]")
            if behind:
                lines.append(f"  Clearly behind {best} (by more than 10%, paired interval): "
                             + ", ".join(behind) + ".")  # fmt: skip
    return lines, clear_wins


def study_peers(frame: pd.DataFrame, name: str) -> Study:
    intro = (
        "Every controller, SUMO's taxi dispatcher (`taxi`: greedy, `taxi-greedyClosest`) "
        "and the field method on the warehouse with 14 AGVs, facing identical replayed "
        "demand (`replay = true`: one open-loop demand per seed and load), at three loads: "
        "0.0002 (light), 0.00035 (the default) and 0.0006 (heavy) transports per second per "
        "pick location, i.e. about 40, 71 and 121 transports per hour. The taxi peer moves "
        "without reservations and passes through other taxis on bidirectional segments "
        "(`agvsumo/sumo/taxi.py`): a reference, not a like-for-like rival. Its message, "
        "considered and distance-ratio cells are empty (n/a). Messages are compared as "
        "transmitted (a server's unicast is one transmission and one reception alike)."
    )
    lines, clear = [], []
    for load, label in [(0.0002, "light"), (0.00035, "default"), (0.0006, "heavy")]:
        lines += ["", f"Who wins at the {label} load ({load:g}/s), by mean, against the "
                  "runner-up, the difference paired by seed (same demand):", ""]  # fmt: skip
        found, wins = winners(frame, load)
        lines += found
        clear += [f"{w} at the {label} load" for w in wins]
    lines += ["", "In short: the clear wins are " + "; ".join(clear) + ". Every other "
              "measure is a tie between the two best methods within the 95% interval."]  # fmt: skip
    figs = [
        measure_vs_parameter(frame, "creation_rate", m, FIGS / f"{name}-{m}.png",
                             xlabel="creation rate (per s per pick location)")
        for m in ["wait_s", "throughput_per_hour", "distance_per_transport_m",
                  "transmissions_per_100_steps"]
    ]  # fmt: skip
    table = md_table(summarize(frame, SHOWN), ["creation_rate", "controller"], SHOWN)
    return Study(table, [], figs, intro, lines)


LABEL_OF = {
    "wait_s": "Wait (s)", "wait_all_s": "Wait of all transports, open ones so far (s)",
    "waiting": "Transports waiting",
    "distance_per_transport_m": "Distance per transport (m)",
    "throughput_per_hour": "Throughput (per hour)",
    "transmissions_per_100_steps": "Messages transmitted (per 100 steps)",
}  # fmt: skip
