"""Fit the rule of ``--set params=derived`` (agvsumo/controllers/field_derive.py) on a family
of generated layouts and fleets.

    python tools/studies/derive_params.py [--trials 20] [--seeds 3] [--duration 3600] [--workers N]

Each family member is generated (``generate warehouse`` / ``grid``), converted with its
fleet size into ``build/family/``, and the field method tuned on it for the mean wait
(``tune``; finished studies are resumed, so the script can be stopped and started again).
Then, per parameter, the scale the tuned values vary least against (in log) is chosen and
the constant is their geometric mean over it. The script prints the tuned values, the
scales' log spreads and the ``RULE`` to put in field_derive.py.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from agvsumo.cli.main import main as agvsumo
from agvsumo.controllers import registry
from agvsumo.controllers.field_derive import SCALES, layout_scales
from agvsumo.experiment.tuning.check import chosen
from agvsumo.experiment.tuning.study import TuneConfig, tune
from agvsumo.layout.distances import Distances
from agvsumo.sumo.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
PER_AGV_HOUR = 3.7  # transports: the warehouse scenario at its default load (52 an hour, 14 AGVs)
BUILD = ROOT / "build" / "family"
# name -> (generate arguments, fleet size): sizes 0.3 to 1.3 km across, 6 to 20 AGVs
FAMILY = {
    "wh3x9": (["warehouse", "--aisles", "3", "--sidings", "9", "--spacing", "6"], 6),
    "wh4x12": (["warehouse", "--aisles", "4", "--sidings", "12", "--spacing", "10"], 10),
    "wh6x10": (["warehouse", "--aisles", "6", "--sidings", "10", "--spacing", "8"], 20),
    "grid8x10": (["grid", "--rows", "8", "--cols", "10", "--spacing", "8",
                  "--pick-every", "6"], 8),
    "grid10x16": (["grid", "--rows", "10", "--cols", "16", "--spacing", "6", "--spurs"], 12),
}  # fmt: skip


def scenario(name: str) -> Path:
    """The member's scenario (named by its layout), generated and converted once."""
    args, agvs = FAMILY[name]
    folder = BUILD / name
    if not list(folder.glob("*.sumocfg")):
        layout = BUILD / f"{name}.xml"
        BUILD.mkdir(parents=True, exist_ok=True)
        assert agvsumo(["generate", *args, "-o", str(layout)]) == 0
        assert agvsumo(["convert", str(layout), "-o", str(folder), "--agvs", str(agvs)]) == 0
    (cfg,) = folder.glob("*.sumocfg")
    return cfg


def creation_rate(name: str) -> float:
    """The load of the warehouse scenario's default, in transports per AGV-hour."""
    sc = load_scenario(scenario(name))
    picks = sum("pick" in s.types for s in sc.layout)
    return round(PER_AGV_HOUR * FAMILY[name][1] / (picks * 3600.0), 7)


def tuned(name: str, args) -> dict[str, float]:
    rate = (("creation_rate", repr(creation_rate(name))),)
    cfg = TuneConfig(scenario(name), "field", args.trials, args.seeds, "wait", args.duration,
                     args.workers, study=BUILD / f"{name}.tune.db",
                     out=BUILD / f"{name}.tuned.toml", settings=rate, progress=False)  # fmt: skip
    return chosen(tune(cfg)).params


def fit(values: dict[str, dict], scales: dict[str, dict]) -> dict[str, tuple[str, float, dict]]:
    """Per parameter: the scale of least log spread, the constant, and every spread."""
    names = list(values)
    out = {}
    for param in values[names[0]]:
        spread = {}
        for scale in SCALES:
            r = [math.log(values[n][param] / scales[n][scale]) for n in names]
            spread[scale] = (float(np.std(r)), math.exp(float(np.mean(r))))
        best = min(SCALES, key=lambda s: (round(spread[s][0], 6), SCALES.index(s)))
        out[param] = (best, spread[best][1], {s: v[0] for s, v in spread.items()})
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--duration", type=float, default=3600.0)
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args()
    values, scales = {}, {}
    for name, (_, agvs) in FAMILY.items():
        values[name] = tuned(name, args)
        sc = load_scenario(scenario(name))
        scales[name] = layout_scales(sc.layout, Distances(sc.layout), agvs)
        print(name, f"creation_rate {creation_rate(name)}",
              {k: round(v, 1) for k, v in scales[name].items()}, flush=True)  # fmt: skip
    rule = fit(values, scales)
    print("\n| parameter | " + " | ".join(FAMILY) + " | scale | constant | log spreads |")
    print("|---|" + "---|" * (len(FAMILY) + 3))
    for param, (scale, constant, spread) in rule.items():
        tuned_values = " | ".join(f"{values[n][param]:.3g}" for n in FAMILY)
        spreads = ", ".join(f"{s} {v:.2f}" for s, v in spread.items())
        print(f"| {param} | {tuned_values} | {scale} | {constant:.4g} | {spreads} |")
    print("\nRULE = {")
    for param, (scale, constant, _) in rule.items():
        print(f'    "{param}": ("{scale}", {constant!r}),')
    print("}")
    assert set(rule) <= set(registry()["field"].PARAMS)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
