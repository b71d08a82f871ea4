"""The ``size`` subcommand: its options, its checks before any run, and what it prints and
writes (:mod:`agvsumo.experiment.sizing` has the rule and the table)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def add_command(sub) -> None:
    from agvsumo.cli.argtypes import duration as _duration
    from agvsumo.cli.argtypes import positive_int as _positive_int
    from agvsumo.cli.argtypes import profile_option as _profile_option
    from agvsumo.cli.argtypes import setting as _setting

    p = sub.add_parser("size", help="how many AGVs: runs per fleet size x seed, a recommendation")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
    p.add_argument("--controller", required=True, help="controller name (cnet, field, ...)")
    p.add_argument("--agvs", type=_fleet_sizes, default=None, metavar="LO:HI:STEP|N,N,...",
                   help="fleet sizes, HI included (default 5:CAPACITY:5, at most 120)")  # fmt: skip
    p.add_argument("--seeds", type=_positive_int, default=3, help="seeds 0 .. N-1 per fleet "
                   "size (default 3)")  # fmt: skip
    p.add_argument("--duration", type=_duration, default=3600.0,
                   help="simulated seconds per run (default 3600)")  # fmt: skip
    p.add_argument("--target-wait", type=_duration, default=None, metavar="S", help="recommend "
                   "the smallest fleet whose mean wait of all transports is at most S seconds "
                   "(default: the smallest within 2%% of the best throughput)")  # fmt: skip
    p.add_argument("--set", type=_setting, action="append", default=[], metavar="NAME=VALUE",
                   help="a setting of every run (repeatable)")  # fmt: skip
    _profile_option(p, "default")
    p.add_argument("--workers", type=_positive_int, default=None,
                   help="runs at once (default: the number of cores)")  # fmt: skip
    p.add_argument("--cluster", default=None, metavar="tcp://HOST:8786",
                   help="run on a Dask distributed scheduler")  # fmt: skip
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for runs.csv "
                   "(a killed sizing resumes from it), size.csv and size.png")  # fmt: skip
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_size)


def _fleet_sizes(text: str) -> list[int]:
    from agvsumo.experiment.sizing import parse_agvs

    try:
        return parse_agvs(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def plan(args: argparse.Namespace, say=print):
    """The sizing's plan and the layout's capacity, or a one-line error, before any run:
    the scenario, the controller, the profile and every ``--set`` are checked as ``run``
    checks them."""
    from agvsumo.errors import AgvsumoError
    from agvsumo.experiment.sizing import SizingPlan, default_agvs, within_capacity
    from agvsumo.layout.topology import Topology
    from agvsumo.profiles import DEFAULT_PROFILE, PROFILES
    from agvsumo.settings import resolve_params
    from agvsumo.sumo.netedit import runnable
    from agvsumo.sumo.scenario import load_scenario

    if not args.scenario.is_file():
        raise AgvsumoError(f"{args.scenario}: no such scenario")
    if args.out.exists() and not args.out.is_dir():
        raise AgvsumoError(f"--out {args.out}: not a folder")
    profile = args.profile or DEFAULT_PROFILE
    if profile not in PROFILES:
        raise AgvsumoError(f"unknown profile {profile!r} (known: {', '.join(PROFILES)})")
    scenario = runnable(args.scenario, say=lambda line: print(line, file=sys.stderr))
    loaded = load_scenario(scenario)
    settings = tuple(sorted(dict(args.set).items()))  # the last of a name counts, as in run
    resolve_params(args.controller, loaded.run_settings(), settings, profile)
    capacity = Topology(loaded.layout).capacity
    sizes, above = within_capacity(args.agvs or default_agvs(capacity), capacity)
    if above:
        say(f"left out {', '.join(map(str, above))} AGVs: above the layout's capacity of "
            f"{capacity} (the largest fleet the traffic rules keep deadlock-free)")  # fmt: skip
    runs_as = "" if scenario == args.scenario else str(scenario)
    return SizingPlan(str(args.scenario), runs_as, args.controller, tuple(sizes), args.seeds,
                      args.duration, settings, profile, args.out), capacity  # fmt: skip


def cmd_size(args: argparse.Namespace) -> int:
    from agvsumo.experiment.batch import run_batch
    from agvsumo.experiment.results import finished_keys, read_results
    from agvsumo.experiment.sizing import format_table, plot_sizes, recommend, size_table

    sizing, capacity = plan(args)
    spec = sizing.spec()
    keys = {r.key for r in spec.runs}
    done = len(keys & finished_keys(sizing.results))
    print(f"{len(spec.runs)} runs ({len(sizing.sizes)} fleet sizes x {sizing.seeds} seeds): "
          f"{done} already in {sizing.results}, {len(spec.runs) - done} to run")  # fmt: skip
    run_batch(spec, sizing.results, args.workers, progress=not args.quiet, cluster=args.cluster)
    frame = read_results(sizing.results)
    table = size_table(frame[frame.key.isin(keys)], list(sizing.sizes), capacity)
    table.to_csv(args.out / "size.csv", index=False)
    choice = recommend(table, args.target_wait)
    title = (f"{Path(sizing.scenario).name}, {sizing.controller}: {sizing.seeds} seeds x "
             f"{sizing.duration:g} s, capacity {capacity} AGVs")  # fmt: skip
    plot_sizes(table, args.out / "size.png", title, choice.agvs)
    print(format_table(table))
    print(f"wrote {args.out / 'size.csv'} and {args.out / 'size.png'}")
    print(choice.line)
    return 0 if choice.agvs is not None else 1
