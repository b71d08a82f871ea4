"""What ``run --out`` writes of a run: its tables, the demand it met, ``summary.json``."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING

from agvsumo.files import make_dir, write_atomically
from agvsumo.world.transports import write_demand

if TYPE_CHECKING:
    from agvsumo.sim.loop import RunResult


def write_outputs(result: RunResult, out: Path) -> list[Path]:
    """Write the events, samples, tables, the demand (replay CSV) and ``summary.json``.

    Each file is written to a temporary name and renamed, so an interrupted write never
    leaves a half file behind.
    """
    make_dir(out)
    written = []
    for name, frame in result.tables().items():
        written.append(
            write_atomically(out / f"{name}.csv", lambda p, f=frame: f.to_csv(p, index=False))
        )
    write_demand(result.transports, out / "transports.csv")
    written.append(out / "transports.csv")
    text = summary_json(result)
    written.append(write_atomically(out / "summary.json", lambda p: p.write_text(text)))
    return written


def summary_json(result: RunResult) -> str:
    """The run's configuration, status, warnings, parameters, measures and wall time as
    JSON (``summary.json``; ``run --json`` prints it). A measure that is not a number (no
    transport picked: NaN) is ``null``, as JSON has no NaN."""
    summary = {
        "config": {
            # (absolute: heatmap and animate read the scenario from any folder)
            k: (str(v.resolve()) if isinstance(v, Path) else v)
            for k, v in asdict(result.config).items()
        },
        "status": result.status,
        "warnings": result.warnings,
        "params": result.params,
        "measures": {k: (None if v != v else v) for k, v in result.measures.items()},
        "wall_s": result.wall_s,
    }
    return json.dumps(summary, indent=2, default=str)
