"""The command line: ``python -m agvsumo SUBCOMMAND`` (also the ``agvsumo`` script).

Every error a user can cause prints one line, ``agvsumo: error: ...``, and exits with
status 2 (bad options) or 1 (bad input files, failed conversion); never a traceback.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path

from agvsumo.errors import AgvsumoError


class _Parser(argparse.ArgumentParser):
    """argparse, but an error is one line (no usage block)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} must be at least 1")
    return value


def _load(args: argparse.Namespace):
    """The layout file of convert, show and import, in any format (agvsumo, openTCS, LIF);
    the import's notices go to stderr, one line each."""
    from agvsumo.importers import load_any

    result = load_any(args.layout, args.map, args.layout_id, args.vehicle_type)
    for notice in result.notices:
        print(f"agvsumo: warning: {notice}", file=sys.stderr)
    return result


def _write_import(result, path: Path) -> Path:
    from agvsumo.importers import write_import

    if path.resolve() == Path(result.layout.source).resolve():
        raise AgvsumoError(f"{path}: writing the imported layout would replace its source")
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_import(result, path)


def _cmd_convert(args: argparse.Namespace) -> int:
    from agvsumo.convert import convert_layout
    from agvsumo.layout import read_layout

    result = _load(args)
    layout = result.layout
    if result.imported:  # the scenario names an agvsumo layout: write it beside the network
        path = _write_import(result, (args.net_dir or args.out) / f"{layout.name}.xml")
        layout = read_layout(path)
        print(f"wrote {path} ({result.format})")
    agvs = args.agvs if args.agvs is not None else result.agvs
    net, cfg = convert_layout(layout, args.out, args.net_dir, agvs)
    print(
        f"wrote {net} and {cfg} ({len(layout.stations)} stations, "
        f"{sum(1 for _ in layout.directions())} edges)"
    )
    return 0


def _cmd_import(args: argparse.Namespace) -> int:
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


def _cmd_show(args: argparse.Namespace) -> int:
    from agvsumo.draw import draw_layout

    layout = _load(args).layout
    out = draw_layout(layout, args.out, labels=not args.no_labels)
    print(f"wrote {out}")
    return 0


def _setting(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise argparse.ArgumentTypeError(f"{text!r} is not name=value")
    return name.strip(), value.strip()


def _type_of(text: str) -> tuple[str, str]:
    from agvsumo.layout import STATION_TYPES

    name, kind = _setting(text)
    if kind not in (*STATION_TYPES, "none"):
        raise argparse.ArgumentTypeError(
            f"{text!r}: TYPE must be one of {' '.join(STATION_TYPES)} none"
        )
    return name, kind


def _import_options(p: argparse.ArgumentParser) -> None:
    """Options for reading openTCS plant models and LIF files (convert, show, import)."""
    p.add_argument(
        "--map",
        type=_type_of,
        action="append",
        default=[],
        metavar="NAME=TYPE",
        help="station type (pick drop park charge none) of an openTCS operation, a LIF "
        "action or a LIF station (repeatable)",
    )
    p.add_argument("--layout", dest="layout_id", metavar="ID", help="layout of a LIF file")
    p.add_argument(
        "--vehicle-type", metavar="ID", help="vehicle type of a LIF file (default: the first)"
    )


def _duration(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"{text!r} must be a positive number of seconds")
    return value


def _rate(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be a number >= 0")
    return value


def _cmd_run(args: argparse.Namespace) -> int:
    from agvsumo.report import print_summary
    from agvsumo.sim import RunConfig, run, write_outputs

    config = RunConfig(
        scenario=args.scenario,
        controller=args.controller,
        agvs=args.agvs,
        duration=args.duration,
        seed=args.seed,
        settings=tuple(args.set),
        demand=args.demand,
        gui=args.gui,
        progress=not args.quiet,
        trace=args.trace,
    )
    result = run(config)
    print_summary(result)
    if args.out is not None:
        written = write_outputs(result, args.out)
        print(f"wrote {len(written)} files to {args.out}")
    return 0 if result.status == "ok" else 3


def _cmd_batch(args: argparse.Namespace) -> int:
    from agvsumo.batch import read_results, read_spec, run_batch

    spec = read_spec(args.spec)
    out = run_batch(spec, args.out, args.workers, progress=not args.quiet, cluster=args.cluster)
    frame = read_results(out)
    mine = frame[frame.key.isin({r.key for r in spec.runs})]
    failed = int((mine.status == "failed").sum())
    print(f"{len(mine)} of {len(spec.runs)} runs in {out} ({failed} failed)")
    return 0


def _cmd_summarize(args: argparse.Namespace) -> int:
    from agvsumo.batch import read_results
    from agvsumo.summary import DEFAULT_MEASURES, against_baseline, summarize

    frame = read_results(args.results)
    measures = args.measures or [m for m in DEFAULT_MEASURES if m in frame]
    table = summarize(frame, measures)
    if args.baseline:
        table = against_baseline(table, dict(args.baseline), measures)
    with pd_options():
        print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if args.out is not None:
        table.to_csv(args.out, index=False)
        print(f"wrote {args.out}")
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    from agvsumo.batch import read_results
    from agvsumo.plots import plot_all

    written = plot_all(read_results(args.results), args.out)
    for path in written:
        print(f"wrote {path}")
    if not written:
        print("nothing to plot: the results vary no parameter and hold one controller")
    return 0


def _cmd_demand(args: argparse.Namespace) -> int:
    import numpy as np

    from agvsumo.scenario import load_scenario
    from agvsumo.transports import generate_demand, write_demand_rows

    scenario = load_scenario(args.scenario)
    rows = generate_demand(
        scenario.layout, args.rate, args.duration, np.random.default_rng(args.seed)
    )
    write_demand_rows(rows, args.out)
    print(f"wrote {args.out} ({len(rows)} transports over {args.duration:g} s)")
    return 0


def _cmd_peer_taxi(args: argparse.Namespace) -> int:
    import json

    from agvsumo.files import write_atomically
    from agvsumo.report import format_measures
    from agvsumo.taxi import TaxiConfig, run_taxi

    config = TaxiConfig(
        scenario=args.scenario,
        demand=args.demand,
        agvs=args.agvs,
        duration=args.duration,
        algorithm=args.algorithm,
        seed=args.seed,
    )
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
        args.out.mkdir(parents=True, exist_ok=True)
        summary = {"status": result.status, "algorithm": config.algorithm, "measures": m}
        path = write_atomically(
            args.out / "summary.json", lambda p: p.write_text(json.dumps(summary, indent=2))
        )
        print(f"wrote {path}")
    return 0 if result.status == "ok" else 3


def pd_options():
    import pandas as pd

    return pd.option_context("display.width", 200, "display.max_columns", 200)


_LAYOUT_FILE = "layout file: agvsumo XML, openTCS plant model or LIF (told apart by content)"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="agvsumo", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("convert", help="convert a layout into a SUMO network and scenario")
    p.add_argument("layout", type=Path, help=_LAYOUT_FILE)
    p.add_argument(
        "-o",
        "--out",
        type=Path,
        required=True,
        help="folder for NAME.sumocfg, its routes and agvsumo settings",
    )
    p.add_argument(
        "--net-dir",
        type=Path,
        default=None,
        help="folder for NAME.net.xml (default: the --out folder)",
    )
    p.add_argument(
        "--agvs",
        type=_positive_int,
        default=None,
        help="default fleet size written to the scenario (default: an openTCS model's "
        "vehicles, else 14)",
    )
    _import_options(p)
    p.set_defaults(func=_cmd_convert)

    p = sub.add_parser("import", help="import an openTCS plant model or a LIF file")
    p.add_argument("layout", type=Path, help="openTCS plant model (XML) or LIF file (JSON)")
    p.add_argument("-o", "--out", type=Path, required=True, help="layout XML file to write")
    _import_options(p)
    p.set_defaults(func=_cmd_import)

    p = sub.add_parser("run", help="simulate a scenario and print the report's measures")
    p.add_argument("scenario", type=Path, help="a .sumocfg with its .agvsumo.toml beside it")
    p.add_argument("--controller", default="cnet", help="controller name (default cnet)")
    p.add_argument("--agvs", type=_positive_int, default=None, help="fleet size")
    p.add_argument(
        "--duration", type=_duration, default=3600.0, help="simulated seconds (default 3600)"
    )
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument(
        "--set",
        type=_setting,
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="change a setting (repeatable); an unknown name lists the known ones",
    )
    p.add_argument(
        "--demand",
        type=Path,
        default=None,
        help="replay transports from a CSV (time,pick,drop,priority)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder for events, samples, tables, transports.csv and summary.json",
    )
    p.add_argument("--gui", action="store_true", help="watch the run in sumo-gui")
    p.add_argument(
        "--trace",
        metavar="AGV_ID",
        default=None,
        help="print each decision of one AGV (the field method's calculated fields)",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("batch", help="run a spec of scenarios x controllers x grid x seeds")
    p.add_argument("spec", type=Path, help="the batch spec (TOML)")
    p.add_argument("--out", type=Path, default=None, help="results CSV (default: the spec's)")
    p.add_argument(
        "--workers",
        type=_positive_int,
        default=None,
        help="runs at once (default: the number of cores)",
    )
    p.add_argument(
        "--cluster",
        default=None,
        metavar="tcp://HOST:8786",
        help="run on a Dask distributed scheduler instead of local processes",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_batch)

    p = sub.add_parser("summarize", help="mean and 95%% interval per configuration")
    p.add_argument("results", type=Path, help="a results CSV written by batch")
    p.add_argument(
        "--baseline",
        type=_setting,
        action="append",
        default=[],
        metavar="COLUMN=VALUE",
        help="compare against this configuration, in %%",
    )
    p.add_argument("--measures", nargs="+", default=None, help="measures to show")
    p.add_argument("--out", type=Path, default=None, help="write the summary as CSV")
    p.set_defaults(func=_cmd_summarize)

    p = sub.add_parser("plot", help="figures from batch results (PNG)")
    p.add_argument("results", type=Path, help="a results CSV written by batch")
    p.add_argument("-o", "--out", type=Path, required=True, help="folder for the PNG files")
    p.set_defaults(func=_cmd_plot)

    p = sub.add_parser("demand", help="write a replay demand CSV (the same for every controller)")
    p.add_argument("scenario", type=Path, help="a .sumocfg with its .agvsumo.toml beside it")
    p.add_argument("-o", "--out", type=Path, required=True, help="the CSV to write")
    p.add_argument(
        "--rate",
        type=_rate,
        default=0.00035,
        help="transports per second per pick location (default 0.00035)",
    )
    p.add_argument(
        "--duration", type=_duration, default=3600.0, help="simulated seconds (default 3600)"
    )
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.set_defaults(func=_cmd_demand)

    p = sub.add_parser("peer-taxi", help="SUMO's own taxi dispatcher on the same demand")
    p.add_argument("scenario", type=Path, help="a .sumocfg with its .agvsumo.toml beside it")
    p.add_argument(
        "--demand", type=Path, required=True, help="demand CSV (time,pick,drop,priority)"
    )
    p.add_argument(
        "--algorithm",
        choices=["greedy", "greedyClosest", "routeExtension"],
        default="greedy",
        help="SUMO's dispatch algorithm (default greedy)",
    )
    p.add_argument("--agvs", type=_positive_int, default=None, help="fleet size (taxis)")
    p.add_argument(
        "--duration", type=_duration, default=3600.0, help="simulated seconds (default 3600)"
    )
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--out", type=Path, default=None, help="folder for summary.json")
    p.set_defaults(func=_cmd_peer_taxi)

    p = sub.add_parser("show", help="draw a layout into a PNG")
    p.add_argument("layout", type=Path, help=_LAYOUT_FILE)
    p.add_argument("-o", "--out", type=Path, required=True, help="PNG file to write")
    p.add_argument("--no-labels", action="store_true", help="leave out station ids")
    _import_options(p)
    p.set_defaults(func=_cmd_show)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except AgvsumoError as exc:
        print(f"agvsumo: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("agvsumo: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (``| head``): nothing left to say
        sys.stderr.close()
        return 0
