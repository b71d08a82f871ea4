"""A setting's definition (:class:`Param`): its default, type, meaning, bounds and the range
``tune`` searches. The run's settings (:mod:`agvsumo.settings`), the battery's and each
controller's parameters are Params; this module depends on nothing else of agvsumo, so
every layer may use it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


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
