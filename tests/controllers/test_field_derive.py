"""``params=derived``: the layout's scales by hand, the rule's values inside their ranges,
explicit settings kept, and the controller taking them at its first step."""

import math

import pytest
from test_field import CROSS, D, agv, controller, view

from agvsumo.controllers import field_derive
from agvsumo.controllers.field_derive import derived, derived_params, layout_scales
from agvsumo.controllers.field_params import PARAMS
from agvsumo.errors import AgvsumoError
from agvsumo.layout.distances import Distances

DIAG = math.hypot(10, 20)


def test_the_scales_of_a_hand_made_layout():
    s = layout_scales(CROSS, D, agvs=4)
    # 10 directions: X N, N N2, X S, S S2, X E and W X both ways (10 m), N2 W and S2 W
    # (22.4 m), E S (14.1 m)
    lengths = [10.0] * 7 + [DIAG, DIAG, math.hypot(10, 10)]
    assert s["segment"] == pytest.approx(sum(lengths) / len(lengths))
    assert s["pick_drop"] == pytest.approx((D("N2", "E") + D("S2", "E")) / 2)
    assert s["diameter"] == pytest.approx(D.diameter)
    assert (s["one"], s["agvs_per_pick"]) == (1.0, 2.0)  # 4 AGVs, picks N2 and S2


def test_the_rule_scales_and_clamps(monkeypatch):
    monkeypatch.setattr(field_derive, "RULE", {"agvRange": ("diameter", 0.5),
                                               "paramPrior": ("one", 2.0),
                                               "lookAhead": ("segment", 100.0)})  # fmt: skip
    scales = {"one": 1.0, "segment": 10.0, "diameter": 60.0}
    ranges = {"agvRange": (5, 100), "paramPrior": (0.5, 50), "lookAhead": (2, 40)}
    assert derived(scales, ranges) == {"agvRange": 30.0, "paramPrior": 2.0, "lookAhead": 40}
    given = {k: p.default for k, p in PARAMS.items()} | {"agvRange": 7.0}  # set by hand
    out = derived_params(given, PARAMS, scales)
    assert out["agvRange"] == 7.0 and out["paramPrior"] == 2.0 and out["lookAhead"] == 40


def test_the_controller_derives_at_its_first_step(monkeypatch):
    monkeypatch.setattr(field_derive, "RULE", {"lookAhead": ("segment", 2.0),
                                               "paramPrior": ("agvs_per_pick", 3.0)})  # fmt: skip
    fc = controller(params="derived")
    assert fc.params["lookAhead"] == PARAMS["lookAhead"].default  # not before it sees the fleet
    fc.decide(view(0, [agv(0, "W"), agv(1, "X")], []), {})
    seg = layout_scales(CROSS, D, 2)["segment"]
    assert fc.params["lookAhead"] == pytest.approx(2.0 * seg)
    assert fc.p.prior == pytest.approx(3.0 * 1.0)  # 2 AGVs, 2 picks
    assert controller().params["params"] == "default"
    with pytest.raises(AgvsumoError, match="params='x': default or derived"):
        controller(params="x")


def test_a_run_with_derived_parameters_reports_the_values_it_ran_with():
    from pathlib import Path

    from agvsumo.sim.loop import RunConfig, run
    from agvsumo.sumo.scenario import load_scenario

    cfg = Path(__file__).resolve().parents[2] / "scenarios" / "warehouse.sumocfg"
    sc = load_scenario(cfg)
    ranges = {k: p.tune for k, p in PARAMS.items() if p.tune is not None}
    want = derived(layout_scales(sc.layout, Distances(sc.layout), sc.agvs), ranges)
    result = run(RunConfig(cfg, controller="field", duration=60,
                           settings=(("params", "derived"), ("lookAhead", "7.5"))))  # fmt: skip
    assert result.status == "ok"
    assert result.params["agvRange"] == pytest.approx(want["agvRange"])
    assert result.params["lookAhead"] == 7.5  # given: kept
    plain = run(RunConfig(cfg, controller="field", duration=60))
    assert plain.params["agvRange"] == PARAMS["agvRange"].default
