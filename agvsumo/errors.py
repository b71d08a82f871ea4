"""The exception hierarchy: every error a user can cause is an :class:`AgvsumoError`.

The CLI prints ``str(error)`` as one line and exits non-zero; anything else is a bug and
keeps its traceback.
"""

from __future__ import annotations


def located(message: str, source: str | None, line: int | None = None) -> str:
    """``FILE:LINE: message`` (``<layout>`` for no file, no line part for no line).

    >>> located("bad", "a.xml", 3), located("bad", None)
    ('a.xml:3: bad', '<layout>: bad')
    """
    where = source or "<layout>"
    if line is not None:
        where = f"{where}:{line}"
    return f"{where}: {message}"


class AgvsumoError(Exception):
    """Base of all errors caused by input (files, options, layouts)."""


class LocatedError(AgvsumoError):
    """An error at a place in a file: formats as ``FILE:LINE: message``."""

    def __init__(self, message: str, source: str | None = None, line: int | None = None):
        super().__init__(message)
        self.message = message
        self.source = source
        self.line = line

    def __str__(self) -> str:
        return located(self.message, self.source, self.line)


class LayoutError(LocatedError):
    """A layout file or a layout object breaks the format or its rules."""


class ConversionError(AgvsumoError):
    """netconvert failed, or its network breaks a guarantee of the converter."""


class ScenarioError(LocatedError):
    """A scenario (.sumocfg and its agvsumo settings) cannot be used."""
