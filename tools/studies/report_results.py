"""Run the report's studies (``specs/report-*.toml``) and write ``docs/results.md``.

``python tools/studies/report_results.py [--workers N] [--cluster tcp://HOST:8786]``

Each spec is run as a batch (finished runs in ``results/`` are reused, so the script can
be stopped and started again), then summarised and plotted (``docs/results/``), and each
study's numbers are set beside the report's finding, saying whether it holds here
(``report_studies.py``). Each of the report's studies runs twice, with our defaults and
under the report profile (``specs/STEM-report-profile.toml``), and the two sets of findings
are set side by side.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from functools import partial
from pathlib import Path

import pandas as pd
from battery_study import section as battery_section  # beside this file
from channel_study import section as channel_section  # beside this file
from report_studies import (  # beside this file
    FIGS,
    Finding,
    Study,
    study_6_2_3,
    study_6_2_4,
    study_6_3,
    study_peers,
)
from tuning_study import section as tuning_section  # beside this file

from agvsumo.experiment.batch import read_spec, run_batch
from agvsumo.experiment.results import read_results

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
DOCS = ROOT / "docs"
#: what the last re-run of the studies under new fleet rules changed (tools/studies/rerun_changes.py
#: writes it), put in as it is after the head
CHANGES = DOCS / "results" / "changes.md"


#: (spec stem, title, the study, the figures' name); each study but the peers' also runs
#: under the report profile, from ``specs/STEM-report-profile.toml``
STUDIES = [
    ("report-6.2.3", "6.2.3: field method against CNET, default parameters and demand",
     study_6_2_3, "6.2.3"),
    ("report-6.2.3-high-demand", "6.2.3 at twice the default demand", study_6_2_3,
     "6.2.3-high"),
    ("report-6.2.4", "6.2.4: varying numbers of AGVs and transports", study_6_2_4, "6.2.4"),
    ("report-6.3-paramPrior", "6.3: paramPrior", partial(study_6_3, parameter="paramPrior",
                                                         default=5.0), "6.3"),
    ("report-6.3-paramCluster", "6.3: paramCluster",
     partial(study_6_3, parameter="paramCluster", default=1.0), "6.3"),
    ("report-6.3-paramAGV", "6.3: paramAGV", partial(study_6_3, parameter="paramAGV",
                                                     default=1.0), "6.3"),
    ("report-6.3-agvRange", "6.3: AGV field range", partial(study_6_3, parameter="agvRange",
                                                            default=25.0), "6.3"),
    ("report-6.3-lookAhead", "6.3: look-ahead", partial(study_6_3, parameter="lookAhead",
                                                        default=10.0), "6.3"),
    ("peers", "Peers: the field method, CNET, greedy, central, dyncnet and SUMO's taxis",
     study_peers, "peers"),
]  # fmt: skip
PROFILE_TAG = "-report-profile"


def run_study(stem: str, args) -> tuple[pd.DataFrame, str]:
    """Run (or reuse) a spec's batch: its rows, and the line that says what they are."""
    spec = read_spec(SPECS / f"{stem}.toml")
    results = run_batch(spec, workers=args.workers, cluster=args.cluster)
    frame = read_results(results)
    frame = frame[frame.key.isin({r.key for r in spec.runs})]
    seeds = len({r.seed for r in spec.runs})
    return frame, (f"`specs/{stem}.toml` (profile {spec.runs[0].profile}): {len(frame)} runs "
                   f"({seeds} seeds x {spec.runs[0].duration:.0f} s), "
                   f"{int((frame.status == 'failed').sum())} failed, "
                   f"{int((frame.status == 'deadlock').sum())} ended in a deadlock.")  # fmt: skip


def beside(default: Study, report: Study) -> str:
    """Each finding under our defaults and under the report profile, side by side."""
    theirs = {f.label: f for f in report.findings}
    lines = ["| the report's finding | defaults | report profile |", "|---|---|---|"]
    for f in default.findings:
        other = theirs.get(f.label)
        lines.append(f"| {f.label} | {f.cell()} | {other.cell() if other else 'n/a'} |")
    return "\n".join(lines)


def tally_text(tally: list[tuple[str, Finding, Finding]]) -> str:
    """How many verdicts hold under each profile, and the findings whose verdict differs."""
    judged = [(t, a, b) for t, a, b in tally if a.holds is not None and b.holds is not None]
    differ = [f"{t}: {a.label} ({a.cell()} by default, {b.cell()} under the report profile)"
              for t, a, b in judged if a.holds != b.holds]  # fmt: skip
    text = (
        f"\nOf the {len(judged)} verdicts, {sum(a.holds for _, a, _ in judged)} hold with our "
        f"defaults and {sum(b.holds for _, _, b in judged)} under the report profile; "
    )
    if not differ:
        return text + "every verdict is the same under both.\n\n"
    return text + "these differ:\n\n" + "\n".join(f"* {d}" for d in differ) + "\n\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--cluster", default=None)
    args = parser.parse_args(argv)
    FIGS.mkdir(parents=True, exist_ok=True)
    parts, runs, sim, tally = [], 0, 0.0, []
    t0 = time.perf_counter()
    for stem, title, study, name in STUDIES:
        frame, what = run_study(stem, args)
        mine = study(frame, name)
        runs, sim = runs + len(frame), sim + frame.simulated_s.sum()
        if stem == "peers":
            parts.append(f"## {title}\n\n{what}\n\n{mine.body()}")
            continue
        frame_r, what_r = run_study(stem + PROFILE_TAG, args)
        theirs = study(frame_r, name + PROFILE_TAG)
        runs, sim = runs + len(frame_r), sim + frame_r.simulated_s.sum()
        tally += [(title, a, b) for a, b in zip(mine.findings, theirs.findings, strict=True)]
        parts.append(
            f"## {title}\n\n{beside(mine, theirs)}\n\n### Defaults\n\n{what}\n\n"
            f"{mine.body()}\n\n### Report profile\n\n{what_r}\n\n{theirs.body()}"
        )
    channel = channel_section(args.workers, args.cluster)  # counted in its own text
    parts.append(channel.replace("## The channel", "## The channel (issue 13)", 1))
    parts.append(battery_section(args.workers, args.cluster))  # counted in its own text
    parts.append(tuning_section(args.workers))  # counted in its own text
    wall = time.perf_counter() - t0
    head = HEAD.format(runs=runs, hours=sim / 3600, minutes=wall / 60, machine=platform.machine())
    changes = CHANGES.read_text() + "\n" if CHANGES.exists() else ""
    (DOCS / "results.md").write_text(head + changes + tally_text(tally) + "\n\n".join(parts)
                                     + "\n")  # fmt: skip
    print(f"wrote {DOCS / 'results.md'} ({runs} runs, {wall:.0f} s)")
    return 0


HEAD = """# Results: the report's chapter 6 reproduced, and the peers

Written by `python tools/studies/report_results.py` from the specs in `specs/` (results in
`results/`, figures in `docs/results/`). This run: {runs} runs, {hours:.0f} simulated hours,
{minutes:.1f} min of wall time for the runs not yet in `results/` on {machine} with the
default workers. Values are means ± the half-width of their 95% confidence interval over
the seeds, over the runs that ended cleanly (a run that ended in a deadlock is counted, not
averaged). With 3 seeds, differences of a few percent lie inside the intervals: read the
verdicts on them as weak.

Each of the report's studies runs twice: with our defaults, and under the report profile
(`profile = "report"`, `specs/*-report-profile.toml`: the report's conditions where they
differ from our defaults, i.e. idle AGVs stay where they finished instead of parking and
an AGV locks the station it drives to, so none queues behind another on a segment; see
[running.md](running.md#profiles)). Each study opens with its findings side by side. The
6.3 studies run at twice the default demand, where the report's comparison with CNET holds
here (see 6.2.3 and `docs/field-vs-cnet.md`).

`wait_s` is the report's wait, over the transports picked up; `wait_all_s` takes every
transport created, one still waiting at the end counting with its wait so far. Messages:
`transmissions` count a broadcast once, `receptions` once per agent that receives it, as
the report does (4.3.1, figure 6.16); its 1,036 per 100 steps compare with
`receptions_per_100_steps`.
"""


if __name__ == "__main__":
    sys.exit(main())
