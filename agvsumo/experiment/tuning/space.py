"""What ``tune`` searches: a controller's parameters that carry a ``tune`` range.

The ranges sit beside the parameters (``Param.tune`` in each controller's ``PARAMS``); they
are searched on a log scale, since each parameter is a weight, a range or a time whose
effect goes by ratios (report 6.3: halving and doubling paramPrior, not adding to it).
Parameters without a range (protocol timeouts, server resends) stay at their values; those
marked ``only_with="battery"`` are searched only in runs with batteries.
"""

from __future__ import annotations

from agvsumo.errors import AgvsumoError
from agvsumo.param import Param


def search_space(name: str, params: dict[str, Param], on: dict[str, object]) -> dict:
    """``{parameter: (low, high)}`` of controller ``name``; ``on``: the run settings in force
    (for ``only_with``). An error if there is nothing to tune."""
    space = {
        k: p.tune
        for k, p in params.items()
        if p.tune is not None and (p.only_with is None or bool(on.get(p.only_with)))
    }
    if not space:
        raise AgvsumoError(f"the {name} controller has no parameter to tune")
    return space


def suggest(trial, space: dict) -> dict[str, float]:
    """One point of ``space`` from an Optuna trial."""
    return {k: trial.suggest_float(k, lo, hi, log=True) for k, (lo, hi) in space.items()}


def defaults(params: dict[str, Param], space: dict) -> dict[str, float]:
    """The controller's own values of the searched parameters (the first trial)."""
    return {k: float(params[k].default) for k in space}
