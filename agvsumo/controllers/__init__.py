"""Controllers: a read-only :class:`~agvsumo.world.view.View` in, decisions out.

A controller is a class with

* ``NAME``: its registry name (``--controller NAME``);
* ``PARAMS``: ``{name: Param}``, the settings ``--set name=value`` may change;
* ``__init__(self, layout, distances, channel, params, rng, trace=None)``: built once per
  run, with the layout, its :class:`~agvsumo.layout.distances.Distances`, the message
  :class:`~agvsumo.comms.Channel`, the parameter values, the run's seeded generator and
  the id of an AGV whose decisions to print on stderr (``--trace``);
* ``decide(self, view, inbox) -> list[Decision]``: called once per step; ``inbox`` holds the
  messages delivered to each agent at the end of the previous step.

Controllers use only layout, distances, comms and the view: they never see SUMO, so they
are tested without it.
"""

from __future__ import annotations

from typing import Protocol

from agvsumo.comms import Channel, Message
from agvsumo.param import Param
from agvsumo.world.view import Decision, View


class Controller(Protocol):
    NAME: str
    PARAMS: dict[str, Param]

    def decide(self, view: View, inbox: dict[str, list[Message]]) -> list[Decision]: ...


def registry() -> dict[str, type]:
    """Controller name -> class."""
    from agvsumo.controllers.central import CentralController
    from agvsumo.controllers.cnet import CnetController
    from agvsumo.controllers.dyncnet import DynCnetController
    from agvsumo.controllers.field import FieldController
    from agvsumo.controllers.greedy import GreedyController

    controllers = (
        CnetController,
        FieldController,
        GreedyController,
        CentralController,
        DynCnetController,
    )
    return {c.NAME: c for c in controllers}


__all__ = ["Channel", "Controller", "Param", "registry"]
