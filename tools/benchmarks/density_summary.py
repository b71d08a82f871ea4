"""The density benchmark's summary (``tools/benchmarks/density.py``): tables and the issue's
criteria.

Pure functions of the results frame (one row per run, the columns of ``density.py``'s CSV),
so that the summary can be rebuilt from the CSV and tested without SUMO.

The throughput of a run here is its transports done per hour of the *requested* duration,
``3600 * transports_done / duration``: a run that ends early in a stall or a live-lock
delivers nothing after it, while its ``throughput_per_hour`` measure (per simulated hour)
would extrapolate its rate before the stall. For a run that ended ok the two are the same.
Throughputs are means over the seeds; a run that raised counts as 0 transports (and as not
ok in (a)).
A *level* is a fill (``0.5``: 50 % of each layout's capacity), or ``"N AGVs"`` for a fleet
size no fill gives (the warehouse's 28).
"""

from __future__ import annotations

import pandas as pd

BAD = ("collisions", "shared_station_steps", "head_on_steps", "teleports")
CHECKED_FILLS = (0.25, 0.5, 0.75)  # (a): no stall, no yield loop, progress within 300 s
NO_PROGRESS_S = 300.0
SHARE_NEEDED = {0.5: 0.8, 0.75: 0.5}  # (b): fill -> share of the best total
WAREHOUSE_FLEET = 112  # (c): its throughput as a share of the warehouse's best
WAREHOUSE_NEEDED = 0.8
WORST_SHOWN = 8
GROUP = ["family", "controller"]


def delivered_per_hour(frame: pd.DataFrame) -> pd.Series:
    """Transports done per hour of the requested duration (0 for a run that raised)."""
    done = pd.to_numeric(frame.transports_done, errors="coerce").fillna(0.0)
    return 3600 * done / pd.to_numeric(frame.duration)


def levels(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per family x controller x level x layout: ``agvs``, ``share`` (the level's
    fill, or agvs / capacity), ``throughput`` (mean over seeds), ``runs`` and
    ``layout_pct``, the throughput as a percentage of the layout's best over its fleet
    sizes (NaN when it delivered nothing at any size)."""
    pairs = zip(frame.fills, frame.agvs, strict=True)
    f = frame.assign(
        throughput=delivered_per_hour(frame),
        level=[str(s).split() or [f"{n} AGVs"] for s, n in pairs],
    ).explode("level")
    fill = pd.to_numeric(f.level, errors="coerce")
    f["share"] = fill.fillna(f.agvs / f.capacity)
    lv = f.groupby([*GROUP, "level", "layout"], as_index=False).agg(
        agvs=("agvs", "first"),
        share=("share", "first"),
        throughput=("throughput", "mean"),
        runs=("throughput", "size"),
    )
    best = lv.groupby([*GROUP, "layout"]).throughput.transform("max")
    lv["layout_pct"] = (100 * lv.throughput / best).where(best > 0)
    return lv.sort_values([*GROUP, "share", "layout"], ignore_index=True)


def family_table(lv: pd.DataFrame) -> pd.DataFrame:
    """Per family x controller x level: layouts, fleet sizes, the total throughput, its
    percentage of the best total over the levels, and the layout with the lowest share of
    its own best."""
    keys = [*GROUP, "level"]
    t = lv.groupby(keys, as_index=False, sort=False).agg(
        share=("share", "first"),
        layouts=("layout", "nunique"),
        agvs=("agvs", _span),
        total=("throughput", "sum"),
    )
    t["best"] = t.groupby(GROUP).total.transform("max")
    t["pct"] = (100 * t.total / t.best).where(t.best > 0)
    worst = lv.sort_values("layout_pct", na_position="last").groupby(keys).head(1)
    worst = worst.set_index(keys)[["layout", "layout_pct"]]
    t = t.join(worst.rename(columns={"layout": "worst", "layout_pct": "worst_pct"}), on=keys)
    return t.sort_values([*GROUP, "share"], ignore_index=True)


def _span(agvs: pd.Series) -> str:
    lo, hi = int(agvs.min()), int(agvs.max())
    return str(lo) if lo == hi else f"{lo}-{hi}"


def _mark(passed: bool | None) -> str:
    return "n/a " if passed is None else ("PASS" if passed else "FAIL")


def _checked(frame: pd.DataFrame) -> pd.DataFrame:
    fills = frame.fills.map(lambda s: {float(x) for x in str(s).split()})
    return frame[fills.map(lambda got: bool(got & set(CHECKED_FILLS)))]


def stalls(frame: pd.DataFrame) -> tuple[list[str], bool | None]:
    """(a): runs at the checked fills that did not end ok, counted a yield loop or went
    more than 300 s without progress."""
    runs = _checked(frame)
    if runs.empty:
        return ["(a) n/a  no runs at fills 0.25/0.5/0.75"], None
    nums = runs.assign(
        not_ok=runs.status != "ok",
        looped=pd.to_numeric(runs.livelocks, errors="coerce").fillna(0) > 0,
        nop=pd.to_numeric(runs.longest_no_progress_s, errors="coerce").fillna(0),
    )
    nums["stuck"] = nums.nop > NO_PROGRESS_S
    bad = nums[nums.not_ok | nums.looped | nums.stuck]
    passed = bad.empty
    lines = [
        f"(a) {_mark(passed)} at fills 0.25/0.5/0.75: {len(runs)} runs, "
        f"{int(nums.not_ok.sum())} not ok, {int(nums.looped.sum())} with yield loops, "
        f"{int(nums.stuck.sum())} over {NO_PROGRESS_S:g} s without progress"
    ]
    if not passed:
        per = bad.groupby("controller", as_index=False)[["not_ok", "looped", "stuck"]].sum()
        lines += ["    " + s for s in per.to_string(index=False).splitlines()]
        worst = bad.sort_values(["not_ok", "looped", "nop"], ascending=False)
        for r in worst.head(WORST_SHOWN).itertuples():
            lines.append(f"    {r.family}/{r.layout}/{r.controller}/{r.agvs}: {r.status}, "
                         f"livelocks {r.livelocks:g}, no progress {r.nop:.0f} s")  # fmt: skip
    return lines, passed


def shares(table: pd.DataFrame, lv: pd.DataFrame) -> tuple[list[str], bool | None]:
    """(b): at 50 % (75 %) of the capacity the family's total throughput is at least 80 %
    (50 %) of its best total over the levels, per family x controller."""
    lines, verdicts = [], []
    for fill, need in SHARE_NEEDED.items():
        rows = table[table.level == f"{fill:g}"]
        if rows.empty:
            lines.append(f"(b) n/a  no runs at fill {fill:g}")
            continue
        short = rows[rows.total < need * rows.best]
        verdicts.append(short.empty)
        low = rows.loc[rows.pct.fillna(100).idxmin()]
        lines.append(f"(b) {_mark(short.empty)} at fill {fill:g}: total >= {need:.0%} of the "
                     f"best in {len(rows) - len(short)}/{len(rows)} family x controller; "
                     f"lowest {low.family}/{low.controller} {low.pct:.1f}%")  # fmt: skip
        for r in short.itertuples():
            at = table[(table.family == r.family) & (table.controller == r.controller)]
            top = at.loc[at.total.idxmax()]
            lines.append(f"    {r.family}/{r.controller}: {r.total:.0f} of best {r.best:.0f}"
                         f" at {top.level} ({r.pct:.1f}%)")  # fmt: skip
        mine = lv[lv.level == f"{fill:g}"]
        under = mine[mine.layout_pct < 100 * need].sort_values("layout_pct")
        if not under.empty:
            names = ", ".join(f"{r.family}/{r.layout}/{r.controller} {r.layout_pct:.0f}%"
                              for r in under.head(WORST_SHOWN).itertuples())  # fmt: skip
            lines.append(
                f"    layouts under {need:.0%} of their own best: {len(under)} of "
                f"{len(mine)} ({names}{', ...' if len(under) > WORST_SHOWN else ''})"
            )
    return lines, (all(verdicts) if verdicts else None)


def warehouse(lv: pd.DataFrame) -> tuple[list[str], bool | None]:
    """(c): per controller the warehouse's best throughput over its fleet sizes, the size
    where it occurs, and 112 AGVs' throughput as a share of it (at least 80 %)."""
    wh = lv[lv.family == "warehouse"].drop_duplicates(["controller", "agvs"])
    if wh.empty:
        return ["(c) n/a  no warehouse runs"], None
    rows, verdicts = [], []
    for controller, runs in wh.groupby("controller", sort=False):
        top = runs.loc[runs.throughput.idxmax()]
        at = runs[runs.agvs == WAREHOUSE_FLEET].throughput
        pct = 100 * at.iloc[0] / top.throughput if len(at) and top.throughput > 0 else None
        ok = None if pct is None else pct >= 100 * WAREHOUSE_NEEDED
        if ok is not None:
            verdicts.append(ok)
        rows.append({"controller": controller, "best": top.throughput, "at_agvs": top.agvs,
                     f"at_{WAREHOUSE_FLEET}": at.iloc[0] if len(at) else None,
                     "pct": pct, "": _mark(ok)})  # fmt: skip
    passed = all(verdicts) if verdicts else None
    lines = [f"(c) {_mark(passed)} warehouse: {WAREHOUSE_FLEET} AGVs deliver >= "
             f"{WAREHOUSE_NEEDED:.0%} of the best throughput over fleet sizes"]  # fmt: skip
    text = pd.DataFrame(rows).to_string(index=False, float_format=lambda v: f"{v:.1f}")
    return lines + ["    " + s for s in text.splitlines()], passed


def invariants(frame: pd.DataFrame) -> tuple[list[str], bool]:
    """(d): no run broke an invariant."""
    counts = {k: pd.to_numeric(frame[k], errors="coerce").fillna(0) for k in BAD}
    broke = frame[sum(c > 0 for c in counts.values()) > 0]
    totals = ", ".join(f"{k} {counts[k].sum():g}" for k in BAD)
    lines = [f"(d) {_mark(broke.empty)} invariants over {len(frame)} runs: {totals}"]
    for r in broke.head(WORST_SHOWN).itertuples():
        what = " ".join(f"{k}={getattr(r, k)}" for k in BAD if counts[k][r.Index] > 0)
        lines.append(f"    {r.family}/{r.layout}/{r.controller}/{r.agvs}: {what}")
    return lines, broke.empty


def summarize(frame: pd.DataFrame) -> tuple[str, bool]:
    """The summary's text, and whether every criterion that could be checked passed."""
    lv = levels(frame)
    table = family_table(lv)
    shown = table.drop(columns=["share", "best"])
    text = shown.to_string(index=False, float_format=lambda v: f"{v:.1f}")
    parts = [
        stalls(frame),
        shares(table, lv),
        warehouse(lv),
        invariants(frame),
    ]
    lines = [f"{len(frame)} runs, {frame.layout.nunique()} layouts", "", text, ""]
    for got, _ in parts:
        lines += got
    failed = [c for c, (_, ok) in zip("abcd", parts, strict=True) if ok is False]
    unchecked = [c for c, (_, ok) in zip("abcd", parts, strict=True) if ok is None]
    verdict = "FAIL (" + ", ".join(failed) + ")" if failed else "PASS"
    note = f"; not measured: {', '.join(unchecked)}" if unchecked else ""
    lines += ["", f"density benchmark: {verdict}{note}"]
    return "\n".join(lines), not failed
