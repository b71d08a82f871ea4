"""The command line: ``python -m agvsumo SUBCOMMAND`` (also the ``agvsumo`` script).

Every error a user can cause prints one line, ``agvsumo: error: ...``, and exits with
status 2 (bad options) or 1 (bad input files, failed conversion); never a traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from agvsumo.cli import commands
from agvsumo.cli import results as result_commands
from agvsumo.cli.argtypes import duration as _duration
from agvsumo.cli.argtypes import positive_float as _positive_float
from agvsumo.cli.argtypes import positive_int as _positive_int
from agvsumo.cli.argtypes import profile_option as _profile_option
from agvsumo.cli.argtypes import rate as _rate
from agvsumo.cli.argtypes import seed as _seed
from agvsumo.cli.argtypes import setting as _setting
from agvsumo.cli.argtypes import share as _share
from agvsumo.cli.argtypes import type_of as _type_of
from agvsumo.cli.argtypes import warmup as _warmup
from agvsumo.errors import AgvsumoError


class _Parser(argparse.ArgumentParser):
    """argparse, but an error is one line (no usage block)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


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


_LAYOUT_FILE = ("layout file: agvsumo XML, openTCS plant model, LIF, or a SUMO .net.xml or "
                ".sumocfg (told apart by content)")  # fmt: skip


def _layout_commands(sub) -> None:
    """Convert, import and show: layouts in, networks and pictures out."""
    p = sub.add_parser("convert", help="convert a layout into a SUMO network and scenario")
    p.add_argument("layout", type=Path, help=_LAYOUT_FILE)
    p.add_argument("-o", "--out", type=Path, required=True,
                   help="folder for NAME.sumocfg, its routes and agvsumo settings")  # fmt: skip
    p.add_argument("--net-dir", type=Path, default=None,
                   help="folder for NAME.net.xml (default: the --out folder)")  # fmt: skip
    p.add_argument("--agvs", type=_positive_int, default=None, help="default fleet size "
                   "written to the scenario (default: an openTCS model's vehicles, else "
                   "14, or one per two stations on a smaller layout, within its "
                   "capacity)")  # fmt: skip
    _import_options(p)
    p.set_defaults(func=commands.cmd_convert)
    p = sub.add_parser("import", help="import an openTCS plant model, a LIF file or a SUMO "
                       "network")  # fmt: skip
    p.add_argument("layout", type=Path, help="openTCS plant model (XML), LIF file (JSON), or "
                   "a SUMO .net.xml or .sumocfg (docs/import.md)")  # fmt: skip
    p.add_argument("-o", "--out", type=Path, required=True, help="layout XML file to write")
    _import_options(p)
    p.set_defaults(func=commands.cmd_import)
    p = sub.add_parser("show", help="draw a layout into a PNG")
    p.add_argument("layout", type=Path, help=_LAYOUT_FILE)
    p.add_argument("-o", "--out", type=Path, required=True, help="PNG file to write")
    p.add_argument("--no-labels", action="store_true", help="leave out station ids")
    _import_options(p)
    p.set_defaults(func=commands.cmd_show)


def _run_command(sub) -> None:
    p = sub.add_parser("run", help="simulate a scenario and print the report's measures")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
    p.add_argument("--controller", default="cnet", help="controller name (default cnet)")
    p.add_argument("--agvs", type=_positive_int, default=None, help="fleet size")
    p.add_argument(
        "--duration", type=_duration, default=3600.0, help="simulated seconds (default 3600)"
    )
    p.add_argument("--seed", type=_seed, default=0, help="random seed (default 0)")
    p.add_argument(
        "--set",
        type=_setting,
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="change a setting (repeatable); an unknown name lists the known ones",
    )
    p.add_argument("--settings", type=Path, default=None, metavar="FILE.toml",
                   help="the [settings] of a TOML file (tune's); --set overrides")  # fmt: skip
    p.add_argument("--warmup", type=_warmup, default=None, metavar="S", help="leave the first "
                   "S seconds out of the measures (a warm-up; docs/running.md)")  # fmt: skip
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
    p.add_argument(
        "--positions-every",
        type=float,
        default=None,
        metavar="S",
        help="with --out: seconds between samples of positions.csv, for animate (default "
        "1; 0: none)",
    )
    _gui_options(p)
    p.add_argument(
        "--trace",
        metavar="AGV_ID",
        default=None,
        help="print each decision of one AGV (the field method's calculated fields)",
    )
    p.add_argument("--sumo-output", metavar="fcd,tripinfo,...", help="SUMO's own outputs, "
                   "as NAME.xml in --out (docs/running.md)")  # fmt: skip
    p.add_argument("--sumo-arg", action="append", default=[], metavar='"OPTION VALUE"',
                   help="another SUMO option (repeatable; --sumo-arg=--name=value)")  # fmt: skip
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print the summary as JSON (what "
                   "--out's summary.json holds) instead of the table")  # fmt: skip
    _profile_option(p, "default")
    p.set_defaults(func=commands.cmd_run)


def _gui_options(p) -> None:
    p.add_argument("--gui", action="store_true", help="watch the run in sumo-gui")
    p.add_argument("--gui-delay", type=float, default=0.0, metavar="MS",
                   help="with --gui: milliseconds between steps")  # fmt: skip
    p.add_argument("--gui-paused", action="store_true",
                   help="with --gui: start paused (press play in sumo-gui)")  # fmt: skip
    p.add_argument("--gui-screenshot", action="append", default=[], metavar="S:FILE.png",
                   help="with --gui: save the view at second S (repeatable)")  # fmt: skip


def _batch_command(sub) -> None:
    p = sub.add_parser("batch", help="run a spec of scenarios x controllers x grid x seeds")
    p.add_argument("spec", type=Path, help="the batch spec (TOML)")
    _profile_option(p, "the spec's profile")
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
    p.add_argument("--dry-run", action="store_true", help="print the runs it would do, and "
                   "do none")  # fmt: skip
    p.add_argument("--retry-failed", action="store_true", help="run again the runs whose "
                   "row says failed (their new rows take the old ones' place)")  # fmt: skip
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=commands.cmd_batch)


def _tune_command(sub) -> None:
    from agvsumo.experiment.tuning.study import OBJECTIVES

    p = sub.add_parser("tune", help="search a controller's parameters with Optuna")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
    p.add_argument("--controller", default="field", help="controller name (default field)")
    p.add_argument("--trials", type=_positive_int, default=50, help="trials in all, those "
                   "of a resumed study included (default 50)")  # fmt: skip
    p.add_argument("--seeds", type=_positive_int, default=3, help="tuning seeds per trial, "
                   "0 .. N-1 (default 3)")  # fmt: skip
    p.add_argument("--check-seeds", type=_positive_int, default=5, help="held-back seeds "
                   "1000 .. for the check (default 5)")  # fmt: skip
    p.add_argument("--objective", default="wait", choices=list(OBJECTIVES),
                   help="what is minimised (default wait)")  # fmt: skip
    p.add_argument("--duration", type=_duration, default=3600.0,
                   help="simulated seconds per run (default 3600)")  # fmt: skip
    p.add_argument("--agvs", type=_positive_int, default=None, help="fleet size")
    p.add_argument("--set", type=_setting, action="append", default=[], metavar="NAME=VALUE",
                   help="a fixed setting of every run (repeatable)")  # fmt: skip
    p.add_argument("--workers", type=_positive_int, default=None,
                   help="runs at once (default: the number of cores)")  # fmt: skip
    p.add_argument("--cluster", default=None, metavar="tcp://HOST:8786",
                   help="run on a Dask distributed scheduler")  # fmt: skip
    p.add_argument("--study", type=Path, default=None, help="the study's SQLite file (default "
                   "beside --out, X.toml: X.tune.db): a killed tuning resumes")  # fmt: skip
    p.add_argument("--out", type=Path, default=None, help="the settings TOML to write "
                   "(default NAME.CONTROLLER.tuned.toml)")  # fmt: skip
    p.add_argument("--seed", type=_seed, default=0, help="the sampler's seed (default 0)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    _profile_option(p, "default")
    p.set_defaults(func=commands.cmd_tune)


def _result_commands(sub) -> None:
    """Summarize and plot: batch results."""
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
    p.add_argument("--measures", action="append", default=None, metavar="M[,M...]",
                   help="measures to show (repeatable, or comma-separated)")  # fmt: skip
    p.add_argument("--out", type=Path, default=None, help="write the summary as CSV")
    p.set_defaults(func=result_commands.cmd_summarize)
    p = sub.add_parser("plot", help="figures from batch results or from one run (PNG)")
    p.add_argument("results", type=Path, help="a results CSV written by batch, or a run's "
                   "--out folder (transports waiting and state of charge over time)")  # fmt: skip
    p.add_argument("-o", "--out", type=Path, required=True, help="folder for the PNG files")
    p.set_defaults(func=result_commands.cmd_plot)
    p = sub.add_parser("heatmap", help="where one run's AGVs stood, waited and drove (PNG)")
    p.add_argument("run", type=Path, help="a run's --out folder")
    p.add_argument("-o", "--out", type=Path, required=True, help="the PNG file to write")
    p.add_argument("--layout", type=Path, default=None,
                   help="the layout file (default: the one of the run's scenario)")  # fmt: skip
    p.set_defaults(func=result_commands.cmd_heatmap)
    p = sub.add_parser("animate", help="an animation of one run (GIF, or MP4 with ffmpeg)")
    p.add_argument("run", type=Path, help="a run's --out folder (with positions.csv)")
    p.add_argument("-o", "--out", type=Path, required=True, help="run.gif or run.mp4")
    p.add_argument("--from", dest="start", type=float, default=None, help="first second")
    p.add_argument("--to", dest="end", type=float, default=None, help="last second")
    p.add_argument("--every", type=float, default=None,
                   help="simulated seconds between frames (default: 300 at most)")  # fmt: skip
    p.add_argument("--fps", type=int, default=10, help="frames per second of the animation")
    p.add_argument("--layout", type=Path, default=None,
                   help="the layout file (default: the one of the run's scenario)")  # fmt: skip
    p.set_defaults(func=result_commands.cmd_animate)


def _demand_commands(sub) -> None:
    """Demand and peer-taxi: replayed transports."""
    p = sub.add_parser("demand", help="write a replay demand CSV (the same for every controller)")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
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
    p.add_argument("--seed", type=_seed, default=0, help="random seed (default 0)")
    p.set_defaults(func=commands.cmd_demand)
    p = sub.add_parser("peer-taxi", help="SUMO's own taxi dispatcher on the same demand")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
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
    p.add_argument("--seed", type=_seed, default=0, help="random seed (default 0)")
    p.add_argument("--warmup", type=_warmup, default=0.0, metavar="S", help="leave the first "
                   "S seconds out of the measures (a warm-up; docs/running.md)")  # fmt: skip
    p.add_argument("--out", type=Path, default=None, help="folder for summary.json")
    p.set_defaults(func=commands.cmd_peer_taxi)


def _generate_command(sub) -> None:
    """generate grid|warehouse|random|mesh: a layout file from one of agvsumo's generators."""
    p = sub.add_parser("generate", help="write a generated layout: grid, warehouse, random or mesh")
    kinds = p.add_subparsers(dest="kind", required=True, parser_class=_Parser)
    g = kinds.add_parser("grid", help="a Manhattan grid of one-way aisles (the benchmark's)")
    g.add_argument("--rows", type=_positive_int, default=40, help="rows of stations, an even "
                   "number; they run east and west in turn (default 40)")  # fmt: skip
    g.add_argument("--cols", type=_positive_int, default=46, help="columns of stations; "
                   "cols - 1 an odd multiple of --cross-every (default 46)")  # fmt: skip
    g.add_argument("--cross-every", type=_positive_int, default=3, help="a one-way cross "
                   "aisle every N columns, south and north in turn (default 3)")  # fmt: skip
    g.add_argument("--park-every", type=_positive_int, default=4, help="a park siding every "
                   "N segments of the eastbound rows (default 4)")  # fmt: skip
    g.add_argument("--pick-every", type=_positive_int, default=10, help="a pick location "
                   "every N grid stations, a drop location N/2 after each "
                   "(default 10)")  # fmt: skip
    g.add_argument("--spurs", action="store_true", help="the pick and drop locations on "
                   "single-station dead-end spurs off the grid")  # fmt: skip
    w = kinds.add_parser("warehouse", help="the shipped warehouse (report 6.1), or its shape")
    w.add_argument("--aisles", type=_positive_int, default=5, help="main aisles (default 5)")
    w.add_argument("--sidings", type=_positive_int, default=10,
                   help="pick/drop sidings per aisle, at least 9 (default 10)")  # fmt: skip
    r = kinds.add_parser("random", help="a random valid layout (the traffic tests' kind)")
    m = kinds.add_parser("mesh", help="a random street mesh with dead-end trees at its border")
    m.add_argument("--rows", type=_positive_int, help="rows of junctions (default: 4-6 drawn)")
    m.add_argument("--cols", type=_positive_int, help="columns of junctions (default: 4-6 drawn)")
    m.add_argument("--two-way", type=_share, default=1 / 3, metavar="P",
                   help="share of two-way streets before mending (default 1/3)")  # fmt: skip
    m.add_argument("--middle", type=_share, default=0.5, metavar="P",
                   help="share of streets with a middle station (default 0.5)")  # fmt: skip
    m.add_argument("--trees", type=_positive_int, help="dead-end trees of 3-7 stations, "
                   "at least 2 (default: 3-6 drawn)")  # fmt: skip
    for k in (r, m):
        k.add_argument("--seed", type=_seed, default=0, help="its seed (default 0)")
    for k, spacing in ((g, 8.0), (w, 8.0)):
        k.add_argument("--spacing", type=_positive_float, default=spacing,
                       help=f"metres between stations (default {spacing:g})")  # fmt: skip
    for k in (g, w, r, m):
        k.add_argument("-o", "--out", type=Path, required=True, help="layout XML file to write")
        k.set_defaults(func=commands.cmd_generate)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="agvsumo", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=commands.version())
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in (_layout_commands, _generate_command, _run_command, _batch_command,
                _tune_command, _result_commands, _demand_commands):  # fmt: skip
        add(sub)
    from agvsumo.cli.size import add_command as add_size
    from agvsumo.cli.vda5050 import add_command

    add_size(sub)
    add_command(sub)
    return parser


class _Stdout:
    """stdout that outlives its reader: once the pipe is closed (``| head``), the rest of
    what a command prints is dropped and the command goes on, so its files are written
    and its exit status is its own (a deadlocked run's 3 was lost with the pipe)."""

    def __init__(self, stream):
        self.stream, self.closed_pipe = stream, False

    def write(self, text: str) -> int:
        if not self.closed_pipe:
            try:
                return self.stream.write(text)
            except BrokenPipeError:
                self._gone()
        return len(text)

    def flush(self) -> None:
        if not self.closed_pipe:
            try:
                self.stream.flush()
            except BrokenPipeError:
                self._gone()

    def _gone(self) -> None:
        self.closed_pipe = True
        with contextlib.suppress(OSError):  # (Python flushes fd 1 again at exit)
            os.dup2(os.open(os.devnull, os.O_WRONLY), self.stream.fileno())

    def __getattr__(self, name):
        return getattr(self.stream, name)


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    stdout = sys.stdout
    sys.stdout = _Stdout(stdout)
    try:
        return args.func(args)
    except AgvsumoError as exc:
        print(f"agvsumo: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("agvsumo: interrupted", file=sys.stderr)
        return 130
    except OSError as exc:  # a file a command writes or reads: one line that names it
        where = " -> ".join(str(f) for f in (exc.filename, exc.filename2) if f) or "a file"
        print(f"agvsumo: error: {where}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    finally:
        sys.stdout = stdout
