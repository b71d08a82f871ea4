"""The field method's parameters: defaults of the report (6.2.2) and ours, what each
means, and the range ``tune`` searches."""

from __future__ import annotations

from agvsumo.param import Param

PARAMS: dict[str, Param] = {
    "paramPrior": Param(5.0, "influence of transport priority (report 4.4, 6.2.2)", 0.0,
                        tune=(0.5, 50)),
    "paramFresh": Param(1.0, "influence of cache freshness", 0.0, tune=(0.1, 10)),
    "paramAGV": Param(1.0, "repulsion by other AGVs", 0.0, tune=(0.1, 10)),
    "paramTurnAround": Param(5.0, "penalty for turning around", 0.0, tune=(0.5, 50)),
    "paramCluster": Param(1.0, "advantage of clusters of transports", 0.0, tune=(0.1, 10)),
    "agvRange": Param(25.0, "AGV field range, m", 0.0, tune=(5, 100)),
    "transportRange": Param(5.0, "initial transport field range, m", 0.0, tune=(1, 25)),
    "lookAhead": Param(10.0, "look-ahead, m along the route", 0.0, tune=(2, 40)),
    "rangeGrowth": Param(1.0, "transport range growth with no interested AGV, m/s", 0.0,
                         tune=(0.1, 5)),
    "rangeGrowthInterested": Param(
        0.1, "transport range growth with interested AGVs, m/s over their number", 0.0,
        tune=(0.01, 1)),
    "freshHalfLife": Param(5.0, "seconds for a cache entry's freshness to halve", 0.001,
                           tune=(1, 30)),
    "freshThreshold": Param(0.1, "freshness below which a cache entry is removed", 0.0,
                            tune=(0.01, 0.5)),
    "linearPriority": Param(False, "priority weighs (11 - p) / 10, not 1 / p "
                            "(field_steps.priority_term)"),
    "params": Param("default", "default, or derived from the layout and the fleet "
                    "(field_derive.py)"),
    "adaptPrior": Param(False, "adjust paramPrior online from the waits (field_adapt.py)"),
    "adaptTarget": Param(2.0, "adaptPrior: worst pick location's wait over the mean", 1.0),
    "adaptEvery": Param(600.0, "adaptPrior: seconds between adjustments", 1.0),
    "adaptWindow": Param(3600.0, "adaptPrior: seconds of waits it looks back on", 1.0),
    "adaptStep": Param(1.25, "adaptPrior: factor of one adjustment", 1.0),
    "paramCharge": Param(1.0, "charge station field weight, batteries (field_charging.py)",
                         0.0, tune=(0.2, 5), only_with="battery"),
    "paramChargeSpan": Param(20.0, "growth of that weight from critical to good level",
                             0.0, tune=(1, 100), only_with="battery"),
}  # fmt: skip
