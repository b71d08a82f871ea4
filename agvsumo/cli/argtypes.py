"""The command line's value types: each turns one option's text into its value, or
raises ``argparse.ArgumentTypeError`` with a line naming the value (argparse prints it as
``agvsumo CMD: error: argument --X: ...``)."""

from __future__ import annotations

import argparse
import math


def _number(text: str, kind: type, ok, must: str, noun: str = "a number"):
    """``text`` as ``kind`` if ``ok(value)``, else the error: "... is not NOUN" or
    "... must MUST"."""
    try:
        value = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not {noun}") from None
    if not ok(value):
        raise argparse.ArgumentTypeError(f"{text!r} must {must}")
    return value


def positive_int(text: str) -> int:
    return _number(text, int, lambda v: v >= 1, "be at least 1", "an integer")


def positive_float(text: str) -> float:
    return _number(text, float, lambda v: 0 < v < math.inf, "be a positive number")


def share(text: str) -> float:
    return _number(text, float, lambda v: 0.0 <= v <= 1.0, "be a share from 0 to 1")


def duration(text: str) -> float:
    return _number(text, float, lambda v: 0 < v < math.inf,
                   "be a positive number of seconds", "a number of seconds")  # fmt: skip


def warmup(text: str) -> float:
    return _number(text, float, lambda v: 0 <= v < math.inf,
                   "be 0 or more seconds", "a number of seconds")  # fmt: skip


def rate(text: str) -> float:
    return _number(text, float, lambda v: 0 <= v < math.inf, "be a number >= 0")


def seed(text: str) -> int:
    """A random seed: an integer from 0 to 2**32 - 1 (numpy's and SUMO's range)."""
    return _number(text, int, lambda v: 0 <= v < 2**32, f"be from 0 to {2**32 - 1}",
                   "an integer")  # fmt: skip


def setting(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise argparse.ArgumentTypeError(f"{text!r} is not name=value")
    return name.strip(), value.strip()


def type_of(text: str) -> tuple[str, str]:
    from agvsumo.layout import STATION_TYPES

    name, kind = setting(text)
    if kind not in (*STATION_TYPES, "none"):
        raise argparse.ArgumentTypeError(
            f"{text!r}: TYPE must be one of {' '.join(STATION_TYPES)} none"
        )
    return name, kind


def profile_option(p: argparse.ArgumentParser, default: str) -> None:
    from agvsumo.profiles import PROFILES

    p.add_argument(
        "--profile",
        default=None,
        metavar="NAME",
        help=f"a named set of settings ({', '.join(PROFILES)}: the report's conditions), under "
        f"the scenario's settings and --set or a spec's [set] (docs/running.md); default: "
        f"{default}",
    )
