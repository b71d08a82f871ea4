"""Controllers: a read-only :class:`~agvsumo.view.View` in, decisions out.

A controller is a class with

* ``NAME``: its registry name (``--controller NAME``);
* ``PARAMS``: ``{name: Param}``, the settings ``--set name=value`` may change;
* ``__init__(self, layout, distances, channel, params, rng, trace=None)``: built once per
  run, with the layout, its :class:`~agvsumo.distances.Distances`, the message
  :class:`~agvsumo.comms.Channel`, the parameter values, the run's seeded generator and
  the id of an AGV whose decisions to print on stderr (``--trace``);
* ``decide(self, view, inbox) -> list[Decision]``: called once per step; ``inbox`` holds the
  messages delivered to each agent at the end of the previous step.

Controllers use only layout, distances, comms and the view: they never see SUMO, so they
are tested without it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from agvsumo.comms import Channel, Message
from agvsumo.view import Decision, View


@dataclass(frozen=True)
class Param:
    """A setting: its default, its type and what it means."""

    default: Any
    help: str
    minimum: float | None = None
    #: the range ``tune`` searches, on a log scale (None: not tuned, e.g. a protocol timeout)
    tune: tuple[float, float] | None = None
    #: tuned only when this run setting is on (``battery`` for the charging weights)
    only_with: str | None = None
    maximum: float | None = None  # (a probability: 1)

    def parse(self, name: str, text: str | Any) -> Any:
        """Convert ``text`` to the type of the default; ValueError names the problem."""
        kind = type(self.default)
        if not isinstance(text, str):
            value = text
        elif kind is bool:
            if text.lower() not in ("true", "false", "1", "0"):
                raise ValueError(f"{name}={text!r}: expected true or false")
            value = text.lower() in ("true", "1")
        else:
            try:
                value = kind(text) if kind is not int else int(text)
            except ValueError:
                raise ValueError(f"{name}={text!r}: expected {kind.__name__}") from None
        if kind is float:
            value = float(value)
            if value != value or value in (float("inf"), float("-inf")):
                raise ValueError(f"{name}={text!r}: expected a finite number")
        if self.minimum is not None and value < self.minimum:
            raise ValueError(f"{name}={text!r}: must be at least {self.minimum:g}")
        if self.maximum is not None and value > self.maximum:
            raise ValueError(f"{name}={text!r}: must be at most {self.maximum:g}")
        return value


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
