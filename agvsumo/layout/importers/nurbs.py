"""NURBS curves of VDMA LIF trajectories: a curve from LIF's fields, its points and its
arc length (the segment length an imported curved edge gets, :mod:`.lif`)."""

from __future__ import annotations

import itertools
import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # scipy is imported when a trajectory needs it: it costs 0.5 s at start
    from scipy.interpolate import BSpline


def nurbs(
    degree: int, knots: list[float], points: list[tuple[float, float]], weights: list[float]
) -> BSpline:
    """The NURBS curve of LIF's trajectory fields as a B-spline in homogeneous
    coordinates ``(w x, w y, w)``: divide by the last column for the point.

    Raises ``ValueError`` when the fields do not make a curve.
    """
    from scipy.interpolate import BSpline

    n = len(points)
    if degree < 1 or degree != int(degree):
        raise ValueError(f"degree {degree!r} must be a whole number >= 1")
    degree = int(degree)
    if n < degree + 1:
        raise ValueError(f"{n} control points are too few for degree {degree}")
    if len(knots) != n + degree + 1:
        raise ValueError(
            f"knotVector has {len(knots)} values, expected {n + degree + 1} "
            f"({n} control points + degree {degree} + 1)"
        )
    t = np.asarray(knots, dtype=float)
    if np.any(np.diff(t) < 0):
        raise ValueError("knotVector is not non-decreasing")
    if not t[degree] < t[n]:
        raise ValueError("knotVector leaves the curve no parameter range")
    w = np.asarray(weights, dtype=float)
    if not np.all(np.isfinite(w) & (w > 0)):
        raise ValueError("every weight must be a positive number")
    xy = np.asarray(points, dtype=float)
    return BSpline(t, np.column_stack([xy * w[:, None], w]), degree, extrapolate=False)


def nurbs_point(curve: BSpline, u: float) -> tuple[float, float]:
    """The point of a :func:`nurbs` curve at the parameter ``u``."""
    h = curve(u)
    return float(h[0] / h[2]), float(h[1] / h[2])


def nurbs_domain(curve: BSpline) -> tuple[float, float]:
    n = len(curve.c)
    return float(curve.t[curve.k]), float(curve.t[n])


def nurbs_length(curve: BSpline) -> float:
    """The arc length of a :func:`nurbs` curve, integrated span by span (adaptive quadrature
    of the speed ``|C'(u)|``, with ``C' = (P' w - P w') / w^2`` in homogeneous terms).

    >>> r = 2**0.5  # a quarter circle of radius 1 (weights scaled by sqrt 2)
    >>> c = nurbs(2, [0, 0, 0, 1, 1, 1], [(1, 0), (1, 1), (0, 1)], [r, 1, r])
    >>> round(nurbs_length(c), 9) == round(math.pi / 2, 9)
    True
    """
    from scipy.integrate import quad

    d = curve.derivative()

    def speed(u: float) -> float:
        h, dh = curve(u), d(u)
        w2 = h[2] * h[2]
        return math.hypot((dh[0] * h[2] - h[0] * dh[2]) / w2, (dh[1] * h[2] - h[1] * dh[2]) / w2)

    lo, hi = nurbs_domain(curve)
    knots = [k for k in np.unique(curve.t) if lo <= k <= hi]
    total = 0.0
    for a, b in itertools.pairwise(knots):
        # smooth within a span; quad never evaluates the ends, where d is one-sided
        value, _ = quad(speed, a, b, epsabs=1e-10, epsrel=1e-10, limit=200)
        total += value
    return total
