"""The online adaptation of paramPrior (field_adapt.py) on hand-made waits, and in a run."""

from types import SimpleNamespace

import pytest

from agvsumo.controllers.field import FieldController
from agvsumo.controllers.field_adapt import MIN_OBSERVED, PRIOR_RANGE, PriorAdapter

PARAMS = {"adaptTarget": 2.0, "adaptEvery": 600.0, "adaptWindow": 3600.0, "adaptStep": 1.25}


def waiting(pick, created):
    return SimpleNamespace(pick=pick, created=created)


def test_a_starving_pick_raises_prior_and_even_waits_lower_it():
    a = PriorAdapter(PARAMS)
    for k in range(MIN_OBSERVED):
        a.saw_pick_up(100.0 + k, f"p{k % 5}", 60.0)  # five picks, 60 s each
    assert not a.due(599.0) and a.due(600.0)
    # one transport waiting 1,000 s at p9: p9's mean is 1000 against a mean of 127
    assert a.adapt(600.0, 5.0, [waiting("p9", -400.0)]) == pytest.approx(5.0 * 1.25)
    assert a.history[-1][2] == pytest.approx(1000.0 / ((10 * 60 + 1000) / 11))
    assert a.next == 1200.0
    # the same waits everywhere: r = 1 < 2 / 1.25**2, paramPrior comes down
    assert a.adapt(1200.0, 5.0, []) == pytest.approx(5.0 / 1.25)
    # r between the two thresholds: it stays
    b = PriorAdapter(PARAMS)
    for k in range(MIN_OBSERVED):
        b.saw_pick_up(0.0, "slow" if k < 2 else f"q{k}", 150.0 if k < 2 else 90.0)
    assert b.adapt(600.0, 5.0, []) == 5.0  # r = 150 / 102 = 1.47


def test_too_few_observations_change_nothing_and_old_ones_leave_the_window():
    a = PriorAdapter(PARAMS)
    for _ in range(MIN_OBSERVED - 1):
        a.saw_pick_up(0.0, "p", 10.0)
    assert a.adapt(600.0, 5.0, [waiting("far", 0.0)]) == pytest.approx(6.25)  # 10 seen
    assert a.adapt(5000.0, 5.0, []) == 5.0  # the window (3600 s) holds none of them now
    assert not a.picked


def test_prior_stays_in_the_searched_range():
    a = PriorAdapter(PARAMS)
    for _ in range(MIN_OBSERVED):
        a.saw_pick_up(0.0, "p", 10.0)
    assert a.adapt(600.0, PRIOR_RANGE[1], [waiting("far", -100000.0)]) == PRIOR_RANGE[1]
    assert a.adapt(1200.0, 0.0, []) == PRIOR_RANGE[0]


def test_the_controller_adapts_only_when_asked():
    from test_field import CROSS, D

    from agvsumo.comms import Channel

    assert FieldController(CROSS, D, Channel(), {}, None).adapter is None
    on = FieldController(CROSS, D, Channel(), {"adaptPrior": True, "adaptEvery": 60.0}, None)
    assert on.adapter is not None and on.adapter.every == 60.0
