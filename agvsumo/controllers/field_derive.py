"""Field-method parameters derived from the layout and the fleet (``--set params=derived``).

The report's first way out of tuning (6.3, chapter 7): "the parameters could be calculated
in advance from properties of the AGV-system (eg. the size of the layout, the number of
pick and drop locations, the average length of a segment)". The rule here is

    value = constant * scale

per parameter, where the scale is one of the layout's properties below (or 1, for a
parameter that is best left a constant). Both were fitted by ``tools/studies/derive_params.py``
on a family of generated layouts and fleets, each tuned on its own: for each parameter the
scale is the property against which the tuned values vary least (in log), and the
constant their geometric mean over it. It is checked on the warehouse and the plant, which
it was not fitted on (docs/tuning.md). Every value is kept inside the range ``tune``
searches. A parameter given a value other than its default (``--set``, the scenario, a
settings file) keeps that value.
"""

from __future__ import annotations

import math

import numpy as np

from agvsumo.layout import Layout
from agvsumo.layout.distances import Distances

SCALES = ("one", "segment", "diameter", "pick_drop", "agvs_per_pick")

#: parameter -> (scale, constant), written by tools/studies/derive_params.py (docs/tuning.md)
RULE: dict[str, tuple[str, float]] = {
    "paramPrior": ("agvs_per_pick", 21.307238125562108),
    "paramFresh": ("agvs_per_pick", 2.2223308336902194),
    "paramAGV": ("agvs_per_pick", 2.6709439833198267),
    "paramTurnAround": ("agvs_per_pick", 9.367543905637827),
    "paramCluster": ("agvs_per_pick", 4.3824281991722165),
    "agvRange": ("pick_drop", 0.09260881608518501),
    "transportRange": ("agvs_per_pick", 45.38358639676279),
    "lookAhead": ("one", 4.856631783731246),
    "rangeGrowth": ("pick_drop", 0.007020616241562415),
    "rangeGrowthInterested": ("diameter", 0.0003399494850269115),
    "freshHalfLife": ("one", 11.326738850290356),
    "freshThreshold": ("diameter", 0.00010244860632389365),
}  # fmt: skip


def layout_scales(layout: Layout, distances: Distances, agvs: int) -> dict[str, float]:
    """The properties the rule may scale by: 1, the mean segment length (m), the
    diameter (the longest shortest route, m), the mean route from a pick to a drop location
    (m), and the AGVs per pick location."""
    picks = [s.id for s in layout if "pick" in s.types]
    drops = [s.id for s in layout if "drop" in s.types]
    lengths = [distances.length[a, b] for g in layout.segments for a, b in g.directions()]
    routes = [distances(p, d) for p in picks for d in drops if p != d]
    return {"one": 1.0, "segment": float(np.mean(lengths)), "diameter": distances.diameter,
            "pick_drop": float(np.mean(routes)),
            "agvs_per_pick": agvs / max(1, len(picks))}  # fmt: skip


def derived(scales: dict[str, float], ranges: dict[str, tuple[float, float]]) -> dict:
    """The rule's value of each parameter it covers, inside its searched range."""
    out = {}
    for name, (scale, constant) in RULE.items():
        lo, hi = ranges[name]
        value = constant * scales[scale]
        out[name] = min(hi, max(lo, value)) if math.isfinite(value) else constant
    return out


def derived_params(params: dict, spec: dict, scales: dict[str, float]) -> dict:
    """``params`` with the rule's values in place of every parameter left at its default
    (``spec``: the controller's ``PARAMS``)."""
    ranges = {k: p.tune for k, p in spec.items() if p.tune is not None}
    keep = {k: v for k, v in params.items() if v != spec[k].default}
    return params | derived(scales, ranges) | keep
