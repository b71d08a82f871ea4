"""What each sub-command of the command line does (:mod:`agvsumo.cli.main` parses the options).

Each ``cmd_*`` takes the parsed options and returns the exit status; an error a user can
cause is an :class:`~agvsumo.errors.AgvsumoError`, which :func:`agvsumo.cli.main.main` prints
as one line.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from agvsumo.errors import AgvsumoError
from agvsumo.files import make_dir


def _load(args: argparse.Namespace):
    """The layout file of convert, show and import, in any format (agvsumo, openTCS, LIF);
    the import's notices go to stderr, one line each."""
    from agvsumo.layout.importers import load_any

    result = load_any(args.layout, args.map, args.layout_id, args.vehicle_type)
    for notice in result.notices:
        print(f"agvsumo: warning: {notice}", file=sys.stderr)
    return result


def _not_its_source(result, path: Path) -> None:
    if path.resolve() == Path(result.layout.source).resolve():
        raise AgvsumoError(f"{path}: writing the imported layout would replace its source")


def _write_import(result, path: Path) -> Path:
    from agvsumo.layout.importers import write_import

    _not_its_source(result, path)
    make_dir(path.parent)
    return write_import(result, path)


#: what show and convert say after the capacity: it is a limit, not advice
CAPACITY_NOTE = ("(capacity: the largest fleet the traffic rules keep deadlock-free, a safety "
                 "limit, not a recommended size: see 'agvsumo size')")  # fmt: skip


def cmd_convert(args: argparse.Namespace) -> int:
    from agvsumo.layout.topology import Topology
    from agvsumo.sumo.convert import convert_import

    result = _load(args)
    path = (args.net_dir or args.out) / f"{result.layout.name}.xml"  # beside the network
    if result.imported:
        _not_its_source(result, path)
    layout, net, cfg = convert_import(result, path, args.out, args.net_dir, args.agvs)
    if result.imported:
        print(f"wrote {path} ({result.format})")
    print(
        f"wrote {net} and {cfg} ({len(layout.stations)} stations, "
        f"{sum(1 for _ in layout.directions())} edges); capacity "
        f"{Topology(layout).capacity} AGVs {CAPACITY_NOTE}"
    )
    return 0


def cmd_generate(args: argparse.Namespace) -> int:
    import numpy as np

    from agvsumo.layout import generate, write_layout

    try:
        if args.kind == "grid":
            layout = generate.grid_layout(args.rows, args.cols, args.spacing, args.cross_every,
                                          args.park_every, args.pick_every, args.spurs)  # fmt: skip
        elif args.kind == "warehouse":
            layout = generate.warehouse_layout(args.aisles, args.sidings, args.spacing)
        elif args.kind == "mesh":
            choose = generate.rng_chooser(np.random.default_rng(args.seed))
            layout = generate.mesh_layout(choose, f"mesh{args.seed}", rows=args.rows,
                                          cols=args.cols, two_way=args.two_way,
                                          middle=args.middle, trees=args.trees)  # fmt: skip
        else:
            choose = generate.rng_chooser(np.random.default_rng(args.seed))
            layout = generate.random_layout(choose, f"random{args.seed}")
    except ValueError as exc:
        raise AgvsumoError(f"generate {args.kind}: {exc}") from None
    make_dir(args.out.parent)
    write_layout(layout, args.out)
    print(f"wrote {args.out} ({len(layout.stations)} stations, {len(layout.segments)} segments)")
    return 0


def cmd_import(args: argparse.Namespace) -> int:
    from agvsumo.layout import STATION_TYPES

    result = _load(args)
    path = _write_import(result, args.out)
    lay = result.layout
    kinds = ", ".join(f"{len(lay.with_type(t))} {t}" for t in STATION_TYPES)
    bidi = sum(s.bidirectional for s in lay.segments)
    fleet = (
        f"; its {result.agvs} vehicles: convert with --agvs {result.agvs}" if result.agvs else ""
    )
    print(
        f"wrote {path} from {result.format}: {len(lay.stations)} stations ({kinds}), "
        f"{len(lay.segments)} segments ({bidi} bidirectional){fleet}"
    )
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    from agvsumo.layout.topology import Topology
    from agvsumo.viz.draw import draw_layout

    layout = _load(args).layout
    out = draw_layout(layout, args.out, labels=not args.no_labels)
    print(f"wrote {out}")
    print(f"{layout.name}: {Topology(layout).describe()} {CAPACITY_NOTE}")
    return 0


#: run's exit status by the run's status (1 and 2 are bad input)
EXIT_STATUS = {"ok": 0, "deadlock": 3, "livelock": 4}


def cmd_run(args: argparse.Namespace) -> int:
    from agvsumo.cli.report import print_summary
    from agvsumo.profiles import DEFAULT_PROFILE
    from agvsumo.sim.loop import RunConfig, run
    from agvsumo.sim.outputs import summary_json, write_outputs
    from agvsumo.sumo.netedit import runnable
    from agvsumo.sumo.outputs import sumo_args
    from agvsumo.sumo.scenario import read_settings_file

    every = args.positions_every
    if every is not None and every < 0:
        raise AgvsumoError(f"--positions-every {every:g}: must be 0 or more")
    config = RunConfig(
        scenario=runnable(args.scenario),
        controller=args.controller,
        agvs=args.agvs,
        duration=args.duration,
        seed=args.seed,
        settings=(read_settings_file(args.settings) if args.settings else ())
        + tuple(args.set)
        + ((("warmup", str(args.warmup)),) if args.warmup is not None else ()),
        profile=args.profile or DEFAULT_PROFILE,
        demand=args.demand,
        gui=args.gui,
        progress=not args.quiet,
        trace=args.trace,
        positions_every=(1.0 if every is None else every) if args.out is not None else 0.0,
        gui_delay=args.gui_delay,
        gui_paused=args.gui_paused,
        gui_screenshots=tuple(_screenshot(v) for v in args.gui_screenshot),
        sumo_args=sumo_args(args.sumo_output, args.sumo_arg, args.out),
    )
    if args.gui_delay < 0:
        raise AgvsumoError(f"--gui-delay {args.gui_delay:g}: must be 0 or more")
    _check_gui(args)
    _check_trace(args)
    if args.out is not None and args.out.is_dir():
        _remove_stale(args.out, config.positions_every > 0, args.sumo_output)
    if config.sumo_args and args.out is not None:
        make_dir(args.out)  # (SUMO writes its outputs there as it runs)
    result = run(config)
    written = write_outputs(result, args.out) if args.out is not None else None
    for warning in result.warnings:
        print(f"agvsumo: warning: {warning}", file=sys.stderr)
    if args.json:
        print(summary_json(result))
    else:
        print_summary(result)
    if written is not None:
        sumo = f" and SUMO's {args.sumo_output}" if args.sumo_output else ""
        print(f"wrote {len(written)} files{sumo} to {args.out}",
              file=sys.stderr if args.json else None)  # fmt: skip
    return EXIT_STATUS.get(result.status, 3)


def _remove_stale(out: Path, positions: bool, sumo_output: str | None) -> None:
    """Files of an earlier run into ``out`` that this run does not write again: left
    there, ``animate`` drew the earlier run's positions as this run's."""
    from agvsumo.sumo.outputs import OUTPUTS

    wanted = {n.strip() for n in (sumo_output or "").split(",")}
    stale = [out / f"{n}.xml" for n in OUTPUTS if n not in wanted]
    stale += [] if positions else [out / "positions.csv"]
    stale.append(out / "jam.csv")  # (written only by a run that ends stuck)
    for path in (p for p in stale if p.is_file()):
        path.unlink()
        print(f"agvsumo: removed {path}, an earlier run's (this run does not write it)",
              file=sys.stderr)  # fmt: skip


def _check_gui(args: argparse.Namespace) -> None:
    """sumo-gui needs a display (:mod:`agvsumo.sumo.display`): without one it is said at once,
    with what to do. Options that only act with --gui or --out are named when given
    without them."""
    for given, name in ((args.gui_delay, "--gui-delay"), (args.gui_paused, "--gui-paused"),
                        (args.gui_screenshot, "--gui-screenshot")):  # fmt: skip
        if given and not args.gui:
            print(f"agvsumo: warning: {name} does nothing without --gui", file=sys.stderr)
    if args.positions_every is not None and args.out is None:
        print("agvsumo: warning: --positions-every does nothing without --out", file=sys.stderr)
    from agvsumo.sumo.display import WHAT_TO_DO, display_problem

    problem = display_problem() if args.gui else None
    if problem:
        raise AgvsumoError(f"--gui: {problem}; {WHAT_TO_DO}")


def _check_trace(args: argparse.Namespace) -> None:
    from agvsumo.controllers import registry

    classes = registry()
    if args.trace is None or args.controller not in classes:
        return  # (an unknown controller: the run says so)
    if not getattr(classes[args.controller], "TRACES", False):
        tracing = ", ".join(n for n, c in classes.items() if getattr(c, "TRACES", False))
        print(f"agvsumo: warning: --trace: the {args.controller} controller prints no trace "
              f"(these do: {tracing})", file=sys.stderr)  # fmt: skip


def _screenshot(value: str) -> tuple[float, str]:
    when, sep, file = value.partition(":")
    try:
        t = float(when)
    except ValueError:
        t = -1.0
    if not sep or not file.lower().endswith(".png") or t < 0 or t != round(t):
        raise AgvsumoError(f"--gui-screenshot {value!r}: give SECOND:FILE.png (whole seconds)")
    return t, file


def cmd_batch(args: argparse.Namespace) -> int:
    from agvsumo.experiment.batch import read_spec, run_batch
    from agvsumo.experiment.results import read_results

    spec = read_spec(args.spec, args.profile)
    if args.dry_run:
        return _dry_run(spec, args)
    out = run_batch(spec, args.out, args.workers, progress=not args.quiet, cluster=args.cluster,
                    retry_failed=args.retry_failed)  # fmt: skip
    frame = read_results(out)
    mine = frame[frame.key.isin({r.key for r in spec.runs})]
    failed = int((mine.status == "failed").sum())
    print(f"{len(mine)} of {len(spec.runs)} runs in {out} ({failed} failed)")
    if failed:  # (a run that ended in a deadlock or a livelock is a result, not a failure)
        print(
            f"agvsumo: error: {failed} of {len(spec.runs)} runs failed: their rows in {out} "
            "say why (status failed, error); batch --retry-failed runs them again",
            file=sys.stderr,
        )
        return 1
    return 0


def _dry_run(spec, args: argparse.Namespace) -> int:
    """The runs ``batch`` would do, one line each, and how many of the spec's."""
    from agvsumo.experiment.batch import to_do

    results = args.out or spec.results
    todo = to_do(spec, results, args.retry_failed)
    for r in todo:
        settings = " ".join(f"{k}={v}" for k, v in r.settings)
        fleet = f" agvs={r.agvs}" if r.agvs is not None else ""
        print(f"{r.key}  {r.scenario} {r.controller} seed={r.seed} {r.duration:g} s{fleet}"
              f"{' ' + settings if settings else ''}")  # fmt: skip
    print(f"{len(todo)} of {len(spec.runs)} runs to do into {results} (a dry run: none done)")
    return 0


def version() -> str:
    """agvsumo's version, and SUMO's and Python's it runs with."""
    from importlib import metadata

    sumo = metadata.version("eclipse-sumo")
    return (f"agvsumo {metadata.version('agvsumo')} (SUMO {sumo}, Python "
            f"{sys.version.split()[0]})")  # fmt: skip


def cmd_demand(args: argparse.Namespace) -> int:
    import numpy as np

    from agvsumo.sumo.netedit import runnable
    from agvsumo.sumo.scenario import load_scenario
    from agvsumo.world.transports import generate_demand, write_demand_rows

    scenario = load_scenario(runnable(args.scenario))  # (one drawn in netedit: converted)
    rows = generate_demand(
        scenario.layout, args.rate, args.duration, np.random.default_rng(args.seed)
    )
    write_demand_rows(rows, args.out)
    print(f"wrote {args.out} ({len(rows)} transport{'' if len(rows) == 1 else 's'} over "
          f"{args.duration:g} s)")  # fmt: skip
    return 0


def cmd_peer_taxi(args: argparse.Namespace) -> int:
    import json

    from agvsumo.cli.report import format_measures
    from agvsumo.files import write_atomically
    from agvsumo.sim.warmup import check_warmup
    from agvsumo.sumo.netedit import runnable
    from agvsumo.sumo.taxi import TaxiConfig, run_taxi

    config = TaxiConfig(
        scenario=runnable(args.scenario),
        demand=args.demand,
        agvs=args.agvs,
        duration=args.duration,
        algorithm=args.algorithm,
        seed=args.seed,
        warmup=args.warmup,
    )
    check_warmup(args.warmup, args.duration)
    result = run_taxi(config)
    m = result.measures
    print(
        f"{config.scenario} | SUMO taxi ({config.algorithm}) | {int(m['agvs'])} taxis | "
        f"{m['simulated_s']:.0f} s simulated | seed {config.seed} | status {result.status} | "
        f"{result.wall_s:.1f} s wall"
    )
    for line in format_measures(m):
        print(line)
    if args.out is not None:
        make_dir(args.out)
        summary = {"status": result.status, "algorithm": config.algorithm, "measures": m}
        path = write_atomically(
            args.out / "summary.json", lambda p: p.write_text(json.dumps(summary, indent=2))
        )
        print(f"wrote {path}")
    return EXIT_STATUS.get(result.status, 3)


def cmd_tune(args: argparse.Namespace) -> int:
    from agvsumo.experiment.tuning.check import (
        chosen,
        comparison,
        held_back,
        plot_front,
        write_settings,
    )
    from agvsumo.experiment.tuning.study import TuneConfig, tune
    from agvsumo.profiles import DEFAULT_PROFILE

    cfg = TuneConfig(args.scenario, args.controller, args.trials, args.seeds, args.objective,
                     args.duration, args.workers, args.cluster, args.study, args.out,
                     args.check_seeds, args.agvs, tuple(args.set),
                     args.profile or DEFAULT_PROFILE, args.seed, not args.quiet)  # fmt: skip
    t = tune(cfg)
    try:
        best = chosen(t)
    except ValueError:  # no trial ended ok
        raise AgvsumoError(f"{cfg.study_path}: no trial ran every seed ok") from None
    values = ", ".join(f"{n} {v:.4g}" for n, v in zip(t.study.metric_names, best.values,
                                                      strict=True))  # fmt: skip
    print(f"chosen: trial {best.number} of {len(t.study.trials)}; tuning seeds: {values}")
    frame = held_back(t, best.params)
    table = comparison(frame)
    print(f"held-back seeds ({cfg.check_seeds}), tuned against default, 95% intervals:")
    print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    out = cfg.out_path
    stem = out.name.removesuffix(".toml")
    frame.to_csv(out.with_name(f"{stem}.check.csv"), index=False)
    print(f"wrote {write_settings(t, best, table, out)}")
    front = plot_front(t, out.with_name(f"{stem}.pareto.png"))
    if front is not None:
        print(f"wrote {front}")
    return 0
