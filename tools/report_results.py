"""Run the report's studies (``specs/report-*.toml``) and write ``docs/results.md``.

``python tools/report_results.py [--workers N] [--cluster tcp://HOST:8786]``

Each spec is run as a batch (finished runs in ``results/`` are reused, so the script can
be stopped and started again), then summarised and plotted (``docs/results/``), and each
study's numbers are set beside the report's finding, saying whether it holds here.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from agvsumo.batch import read_results, read_spec, run_batch
from agvsumo.plots import (
    field_vs_cnet,
    json_table,
    measure_vs_parameter,
    percent_vs_default,
    wait_by_pick,
    wait_by_priority,
    waiting_over_time,
)
from agvsumo.summary import summarize

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "specs"
DOCS = ROOT / "docs"
FIGS = DOCS / "results"
SHOWN = ["wait_s", "waiting", "distance_ratio", "considered", "idle_pct",
         "distance_per_transport_m", "throughput_per_hour", "messages_per_100_steps"]  # fmt: skip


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


def verdict(ok: bool) -> str:
    return "**holds here**" if ok else "**does not hold here**"


def pct(a: float, b: float) -> float:
    return 100.0 * (a - b) / b


def study_6_2_3(frame: pd.DataFrame, name: str) -> str:
    s = summarize(frame, SHOWN).set_index("controller")
    figs = [field_vs_cnet(frame, FIGS / f"{name}-field-vs-cnet.png"),
            wait_by_pick(frame, FIGS / f"{name}-wait-by-pick.png"),
            waiting_over_time(frame, FIGS / f"{name}-waiting-over-time.png")]  # fmt: skip
    lines = [md_table(s.reset_index(), ["controller"], SHOWN), ""]
    for m, label, report in [("wait_s", "wait", 138), ("waiting", "transports waiting", 79),
                             ("distance_per_transport_m", "distance per transport", 34),
                             ("throughput_per_hour", "throughput", -27)]:  # fmt: skip
        d = pct(s.loc["cnet", m], s.loc["field", m])
        holds = np.sign(d) == np.sign(report) and abs(d) >= 10
        lines.append(f"* CNET's {label} {d:+.0f}% against the field method (report "
                     f"{report:+d}%): {verdict(holds)}.")  # fmt: skip
    dr = s.loc["field", "distance_ratio"]
    lines.append(f"* Field distance ratio {dr:.2f} (report 1.15), transports considered "
                 f"{s.loc['field', 'considered']:.2f} (report 1.9), messages per 100 steps "
                 f"{s.loc['field', 'messages_per_100_steps']:.0f} (report 1,036).")  # fmt: skip
    offered = frame.groupby("controller").transports_created.mean() * 3600 / frame.duration.iloc[0]
    lines.append(
        f"* Transports created per hour {offered.mean():.1f}, done per hour: field "
        f"{s.loc['field', 'throughput_per_hour']:.1f}, CNET "
        f"{s.loc['cnet', 'throughput_per_hour']:.1f}: where both deliver what is "
        "created, the demand, not the method, sets the throughput "
        "(docs/field-vs-cnet.md)."
    )
    remote = _remote_wait(frame)
    if remote:
        lines.append(remote)
    lines += [""] + [f"![{p.stem}](results/{p.name})" for p in figs]
    return "\n".join(lines)


def _remote_wait(frame: pd.DataFrame) -> str:
    """Report 6.2.3/figure 6.4: the field method makes p1..p6 wait longer than CNET."""
    table = json_table(frame, "wait_by_pick")
    table["remote"] = table.x.isin({f"p{i}" for i in range(1, 7)})
    means = table.groupby(["controller", "remote"]).y.mean()
    f_r, f_o = means["field", True], means["field", False]
    c_r, c_o = means["cnet", True], means["cnet", False]
    holds = f_r / f_o > c_r / c_o
    return (
        f"* Remote picks p1..p6 wait {f_r:.0f} s with the field method ({f_r / f_o:.1f}x its "
        f"other picks) and {c_r:.0f} s with CNET ({c_r / c_o:.1f}x); the report found the "
        f"field method's wait less evenly spread (starvation, figure 6.4): {verdict(holds)}."
    )


def study_6_2_4(frame: pd.DataFrame) -> str:
    frame = frame.copy()
    frame["ratio"] = frame.agvs / frame.creation_rate
    s = summarize(frame.drop(columns=["ratio"]), ["wait_s", "distance_per_transport_m"])
    figs = [measure_vs_parameter(frame, "agvs", m, FIGS / f"6.2.4-{m}-vs-ratio.png",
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
    lines = [md_table(s, ["controller", "agvs", "creation_rate"],
                      ["wait_s", "distance_per_transport_m"]), ""]  # fmt: skip
    lines.append(f"* CNET's extra wait shrinks as the AGV-transport ratio grows (Spearman "
                 f"rho {rho:+.2f} between ratio and CNET's extra wait, from "
                 f"{wait_gap.iloc[lo]:+.0f}% at the lowest ratio to {wait_gap.iloc[hi]:+.0f}% at "
                 f"the highest; report figure 6.6): {verdict(rho < 0)}.")  # fmt: skip
    lines.append(f"* Distance per transport: CNET {dist_gap.iloc[lo]:+.0f}% at the lowest ratio, "
                 f"{dist_gap.iloc[hi]:+.0f}% at the highest (report figure 6.7: field lower at "
                 f"low ratios, higher at high ones): "
                 f"{verdict(dist_gap.iloc[lo] > 0 > dist_gap.iloc[hi])}.")  # fmt: skip
    lines += [""] + [f"![{p.stem}](results/{p.name})" for p in figs]
    return "\n".join(lines)


def study_6_3(frame: pd.DataFrame, parameter: str, default: float) -> str:
    s = summarize(
        frame,
        [
            "wait_s",
            "distance_per_transport_m",
            "messages_per_100_steps",
            "deliveries_per_100_steps",
        ],
    )
    s = s.sort_values(parameter)
    figs = [percent_vs_default(frame, parameter, default,
                               ["wait_s", "distance_per_transport_m"],
                               FIGS / f"6.3-{parameter}.png")]  # fmt: skip
    w = s.set_index(parameter).wait_s
    d = s.set_index(parameter).distance_per_transport_m
    msg = s.set_index(parameter).messages_per_100_steps
    lines = [md_table(s, [parameter], ["wait_s", "distance_per_transport_m",
                                       "messages_per_100_steps"]), ""]  # fmt: skip
    lo, hi = w.index.min(), w.index.max()
    if parameter == "paramPrior":
        figs.append(wait_by_priority(frame, FIGS / "6.3-paramPrior-wait-by-priority.png"))
        slopes = _priority_slopes(frame)
        steeper = slopes[lo] - slopes[default] > 0.1 and slopes[hi] <= slopes[default] + 0.05
        lines.append(
            "* Mean wait of priority 10 over that of priority 1, by paramPrior: "
            + ", ".join(f"{v:g}: {slopes[v]:.2f}" for v in sorted(slopes))
            + " (report 6.10: flat at 0, steeper as paramPrior grows; here "
            "'steeper' means a lower ratio, within 0.05 above the default): "
            f"{verdict(steeper)}."
        )
        lines.append(f"* Distance per transport {pct(d[hi], d[default]):+.0f}% at paramPrior "
                     f"{hi:g} against {default:g} (report 6.11: grows with paramPrior): "
                     f"{verdict(d[hi] > d[default])}.")  # fmt: skip
    elif parameter in ("paramCluster", "paramAGV"):
        better = w[default] < w[lo]
        worse_high = w[hi] > w.min()
        lines.append(f"* Wait {pct(w[lo], w[default]):+.0f}% at {parameter} {lo:g} and "
                     f"{pct(w[hi], w[default]):+.0f}% at {hi:g}, against {default:g} (report: "
                     f"better than none, worse when too high): "
                     f"{verdict(better and worse_high)}.")  # fmt: skip
    elif parameter == "agvRange":
        lines.append(f"* Wait {pct(w[lo], w[default]):+.0f}% at range {lo:g} m and "
                     f"{pct(w[hi], w[default]):+.0f}% at {hi:g} m, against {default:g} m "
                     f"(report 6.15: lower than with none, higher when too large): "
                     f"{verdict(w[default] < w[lo] and w[hi] > w[default])}.")  # fmt: skip
        got = s.set_index(parameter).deliveries_per_100_steps
        lines.append(
            f"* Messages received {pct(got[hi], got[default]):+.0f}% at {hi:g} m and "
            f"transmitted {pct(msg[hi], msg[default]):+.0f}% (report 6.16: messages grow "
            f"dramatically with the range; a broadcast is one transmission here, so "
            f"the growth shows in the messages received): "
            f"{verdict(got[hi] > 1.2 * got[default])}."
        )
    elif parameter == "lookAhead":
        lines.append(f"* Wait {pct(w[hi], w[default]):+.0f}% at look-ahead {hi:g} m against "
                     f"{default:g} m (report 6.17: longer waits with a longer look-ahead): "
                     f"{verdict(w[hi] > w[default])}.")  # fmt: skip
    lines += [""] + [f"![{p.stem}](results/{p.name})" for p in figs]
    return "\n".join(lines)


def _priority_slopes(frame: pd.DataFrame) -> dict[float, float]:
    """Per paramPrior: the mean wait of priority 10 over that of priority 1."""
    out = {}
    for value, group in frame.groupby("paramPrior"):
        table = json_table(group, "wait_by_priority")
        means = table.groupby(table.x.astype(int)).y.mean()
        out[float(value)] = means.get(10, np.nan) / means.get(1, np.nan)
    return out


PEER_MEASURES = {  # measure -> True when higher is better
    "wait_s": False, "waiting": False, "distance_per_transport_m": False,
    "throughput_per_hour": True, "messages_per_100_steps": False,
}  # fmt: skip


def paired_gap(frame: pd.DataFrame, a: str, b: str, measure: str) -> tuple[float, float, float]:
    """Mean of (a - b) over the seeds both ran cleanly (the same demand: a paired
    comparison), and its 95% interval."""
    ok = frame[frame.status == "ok"]
    pa = ok[ok.controller == a].set_index("seed")[measure]
    pb = ok[ok.controller == b].set_index("seed")[measure]
    d = (pa - pb).dropna()
    if len(d) < 2:
        return float(d.mean()) if len(d) else float("nan"), float("nan"), float("nan")
    half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    return float(d.mean()), float(d.mean() - half), float(d.mean() + half)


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
        same = [c for c in order.index[1:] if paired_gap(here, best, c, m)[1:] == (0.0, 0.0)]
        rest = [c for c in order.index[1:] if c not in same]
        if not rest:
            continue
        second = rest[0]
        gap, lo, hi = paired_gap(here, best, second, m)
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
        if m in ("wait_s", "throughput_per_hour"):
            behind = []
            for c in order.index[1:]:
                g, lo_c, hi_c = paired_gap(here, c, best, m)
                if (lo_c > 0 or hi_c < 0) and abs(g) > 0.1 * abs(means[best]):
                    ref = means[best] / 100
                    behind.append(f"{c} {g / ref:+.0f}% [{lo_c / ref:+.0f}%, {hi_c / ref:+.0f}%]")
            if behind:
                lines.append(f"  Clearly behind {best} (by more than 10%, paired interval): "
                             + ", ".join(behind) + ".")  # fmt: skip
    return lines, clear_wins


def study_peers(frame: pd.DataFrame) -> str:
    measures = SHOWN
    s = summarize(frame, measures)
    lines = [
        "Every controller, SUMO's taxi dispatcher (`taxi`: greedy, `taxi-greedyClosest`) "
        "and the field method on the warehouse with 14 AGVs, facing identical replayed "
        "demand (`replay = true`: one open-loop demand per seed and load), at three loads: "
        "0.0002 (light), 0.00035 (the default) and 0.0006 (heavy) transports per second per "
        "pick location, i.e. about 40, 71 and 121 transports per hour. The taxi peer moves "
        "without reservations and passes through other taxis on bidirectional segments "
        "(`agvsumo/taxi.py`): a reference, not a like-for-like rival. Its message, "
        "considered and distance-ratio cells are empty (n/a).",
        "",
        md_table(s, ["creation_rate", "controller"], measures),
    ]
    clear = []
    for load, name in [(0.0002, "light"), (0.00035, "default"), (0.0006, "heavy")]:
        lines += ["", f"Who wins at the {name} load ({load:g}/s), by mean, against the "
                  "runner-up, the difference paired by seed (same demand):", ""]  # fmt: skip
        found, wins = winners(frame, load)
        lines += found
        clear += [f"{w} at the {name} load" for w in wins]
    lines += ["", "In short: the clear wins are " + "; ".join(clear) + ". Every other "
              "measure is a tie between the two best methods within the 95% interval."]  # fmt: skip
    figs = [
        measure_vs_parameter(frame, "creation_rate", m, FIGS / f"peers-{m}.png",
                             xlabel="creation rate (per s per pick location)")
        for m in ["wait_s", "throughput_per_hour", "distance_per_transport_m",
                  "messages_per_100_steps"]
    ]  # fmt: skip
    lines += [""] + [f"![{p.stem}](results/{p.name})" for p in figs]
    return "\n".join(lines)


LABEL_OF = {
    "wait_s": "Wait (s)", "waiting": "Transports waiting",
    "distance_per_transport_m": "Distance per transport (m)",
    "throughput_per_hour": "Throughput (per hour)",
    "messages_per_100_steps": "Messages (per 100 steps)",
}  # fmt: skip


STUDIES = [
    ("report-6.2.3", "6.2.3: field method against CNET, default parameters and demand",
     lambda f: study_6_2_3(f, "6.2.3")),
    ("report-6.2.3-high-demand", "6.2.3 at twice the default demand",
     lambda f: study_6_2_3(f, "6.2.3-high")),
    ("report-6.2.4", "6.2.4: varying numbers of AGVs and transports", study_6_2_4),
    ("report-6.3-paramPrior", "6.3: paramPrior", lambda f: study_6_3(f, "paramPrior", 5.0)),
    ("report-6.3-paramCluster", "6.3: paramCluster",
     lambda f: study_6_3(f, "paramCluster", 1.0)),
    ("report-6.3-paramAGV", "6.3: paramAGV", lambda f: study_6_3(f, "paramAGV", 1.0)),
    ("report-6.3-agvRange", "6.3: AGV field range", lambda f: study_6_3(f, "agvRange", 25.0)),
    ("report-6.3-lookAhead", "6.3: look-ahead", lambda f: study_6_3(f, "lookAhead", 10.0)),
    ("peers", "Peers: the field method, CNET, greedy, central, dyncnet and SUMO's taxis",
     study_peers),
]  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--cluster", default=None)
    args = parser.parse_args(argv)
    FIGS.mkdir(parents=True, exist_ok=True)
    parts, runs, sim = [], 0, 0.0
    t0 = time.perf_counter()
    for stem, title, write in STUDIES:
        spec = read_spec(SPECS / f"{stem}.toml")
        results = run_batch(spec, workers=args.workers, cluster=args.cluster)
        frame = read_results(results)
        frame = frame[frame.key.isin({r.key for r in spec.runs})]
        runs += len(frame)
        sim += frame.simulated_s.sum()
        seeds = len({r.seed for r in spec.runs})
        parts.append(f"## {title}\n\n`specs/{stem}.toml`: {len(frame)} runs "
                     f"({seeds} seeds x {spec.runs[0].duration:.0f} s), "
                     f"{int((frame.status == 'failed').sum())} failed, "
                     f"{int((frame.status == 'deadlock').sum())} ended in a deadlock.\n\n"
                     + write(frame))  # fmt: skip
    wall = time.perf_counter() - t0
    head = (
        "# Results: the report's chapter 6 reproduced, and the peers\n\n"
        "Written by `python tools/report_results.py` from the specs in `specs/` (results in "
        f"`results/`, figures in `docs/results/`). This run: {runs} runs, "
        f"{sim / 3600:.0f} simulated hours, {wall / 60:.1f} min of wall time for the runs "
        f"not yet in `results/` on {platform.machine()} with the default workers. Values are "
        "means ± the half-width of their 95% confidence interval over the seeds, over the "
        "runs that ended cleanly (a run that ended in a deadlock is counted, not averaged). The "
        "6.3 studies run at twice the default demand, where the report's comparison with "
        "CNET holds here (see 6.2.3 and `docs/field-vs-cnet.md`). With 3 seeds, differences "
        "of a few percent lie inside the intervals: read the verdicts on them as weak.\n"
    )
    (DOCS / "results.md").write_text(head + "\n" + "\n\n".join(parts) + "\n")
    print(f"wrote {DOCS / 'results.md'} ({runs} runs, {wall:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
