"""After the trials: the chosen parameters, checked on held-back seeds, written as TOML, and
(multi-objective) the Pareto front plotted.

The claim of a tuning is made on seeds it never saw: the defaults and the chosen
parameters both run seeds 1000 .. 1000+K-1 (replayed demand, paired by seed) and the table
gives each one's mean with its 95% interval and the paired difference. What the trials
scored on the tuning seeds is reported apart, and only as that.

With several objectives the chosen point of the front is the one with the lowest mean
wait among those whose worst pick location waits at most twice the mean (issue 17's
starvation bound), else the one with the lowest mean wait: a choice of ours, said here.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from agvsumo.experiment.summary import ci95
from agvsumo.experiment.tuning.study import CHECK_SEED0, OBJECTIVES, Tuning, aggregate, evaluate
from agvsumo.files import write_atomically

STARVATION_BOUND = 2.0  # worst pick wait / mean wait
SHOWN = {"wait_all_s": "mean wait, all transports (s)", "worst_pick": "worst pick location's "
         "wait (s)", "transports_done": "transports done",
         "transmissions_per_100s": "messages per 100 s"}  # fmt: skip


def chosen(t: Tuning):
    """The trial whose parameters are written (module doc)."""
    if len(OBJECTIVES[t.config.objective]) == 1:
        return t.study.best_trial
    front = sorted(t.study.best_trials, key=lambda tr: (tr.values[0], tr.number))
    fair = [tr for tr in front if tr.values[1] <= STARVATION_BOUND * tr.values[0]]
    return (fair or front)[0]


def held_back(t: Tuning, values: dict[str, float]) -> pd.DataFrame:
    """One row per (setting, seed): the defaults' and the chosen parameters' runs."""
    seeds = range(CHECK_SEED0, CHECK_SEED0 + t.config.check_seeds)
    rows = []
    for label, vals in (("default", t.defaults), ("tuned", values)):
        for row in evaluate(t.config, t.scenario, vals, seeds):
            row["worst_pick"] = aggregate([row])["worst_pick"]
            rows.append(row | {"setting": label})
    return pd.DataFrame(rows)


def comparison(frame: pd.DataFrame) -> pd.DataFrame:
    """Per measure: the default's and the tuned mean +- 95% interval, and the paired
    difference tuned - default with its interval (seeds where both ran ``ok``)."""
    ok = frame[frame.status == "ok"]
    out = []
    for measure, label in SHOWN.items():
        a = ok[ok.setting == "default"].set_index("seed")[measure]
        b = ok[ok.setting == "tuned"].set_index("seed")[measure]
        d = (b - a).dropna()
        out.append({"measure": label, "default": a.mean(), "default_ci": ci95(a),
                    "tuned": b.mean(), "tuned_ci": ci95(b), "difference": d.mean(),
                    "difference_ci": ci95(d), "pairs": len(d)})  # fmt: skip
    failed = frame[frame.status != "ok"]
    if len(failed):
        out.append({"measure": "runs not ok (default / tuned)", "pairs": 0,
                    "default": float((failed.setting == "default").sum()),
                    "tuned": float((failed.setting == "tuned").sum())})  # fmt: skip
    return pd.DataFrame(out)


def write_settings(t: Tuning, trial, table: pd.DataFrame, path: Path) -> Path:
    """The chosen parameters as a TOML ``[settings]`` table (for a scenario's
    ``.agvsumo.toml``, a batch spec's ``[set]`` or ``run --settings``), with what was
    measured as comments."""
    c = t.config
    names = OBJECTIVES[c.objective]
    scored = ", ".join(f"{n} {v:.4g}" for n, v in zip(names, trial.values, strict=True))
    lines = [f"# tuned by agvsumo tune: {c.scenario} --controller {c.controller} "
             f"--objective {c.objective} --duration {c.duration:g} --seeds {c.seeds}",
             f"# trial {trial.number} of {len(t.study.trials)}; on the tuning seeds "
             f"(not a claim): {scored}",
             f"# held-back seeds {CHECK_SEED0}..{CHECK_SEED0 + c.check_seeds - 1}, "
             "tuned against default (paired, 95% interval):"]  # fmt: skip
    for _, r in table.iterrows():
        if r.pairs:
            lines.append(f"#   {r.measure}: {r.default:.4g} -> {r.tuned:.4g}, difference "
                         f"{r.difference:+.4g} +- {_num(r.difference_ci)}")  # fmt: skip
    lines += ["", "[settings]"]
    lines += [f"{k} = {float(v)!r}" for k, v in sorted(trial.params.items())]
    text = "\n".join(lines) + "\n"
    return write_atomically(path, lambda tmp: tmp.write_text(text))


def _num(x: float) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3g}"


def plot_front(t: Tuning, path: Path) -> Path | None:
    """Mean wait against the worst pick's wait of every finished trial, the front marked,
    coloured by messages when that is an objective; None for a single objective."""
    names = OBJECTIVES[t.config.objective]
    if len(names) == 1:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    done = [tr for tr in t.study.trials if tr.values is not None]
    front = {tr.number for tr in t.study.best_trials}
    xy = np.array([tr.values[:2] for tr in done])
    fig, ax = plt.subplots(figsize=(7, 5))
    colour = np.array([tr.values[2] for tr in done]) if len(names) == 3 else None
    dots = ax.scatter(xy[:, 0], xy[:, 1], c=colour, s=24, alpha=0.7, label="trial",
                      cmap="viridis" if colour is not None else None)  # fmt: skip
    if colour is not None:
        fig.colorbar(dots, ax=ax, label="messages per 100 s")
    on = np.array([tr.values[:2] for tr in done if tr.number in front])
    on = on[np.argsort(on[:, 0])]
    ax.plot(on[:, 0], on[:, 1], "r-o", mfc="none", label="Pareto front")
    first = done[0].values if done and done[0].number == 0 else None
    if first is not None:
        ax.plot(first[0], first[1], "ks", label="defaults (trial 0)")
    lim, ylim = np.array(ax.get_xlim()), ax.get_ylim()
    ax.plot(lim, STARVATION_BOUND * lim, "k:", label="worst pick = 2 x mean")
    ax.set_xlim(lim)
    ax.set_ylim(ylim)  # the bound is drawn where it falls among the trials, not zoomed to
    ax.set(xlabel="mean wait, all transports (s)", ylabel="worst pick location's wait (s)",
           title=f"{t.config.name}: {len(done)} trials, tuning seeds")  # fmt: skip
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
