"""Doubles read from CAD files as exact rationals (issue 14, item 6, ``symgeom import``): :class:`Rationalizer`
applies one policy (:func:`symgeom.exact.coerce.simplest_rational` within a tolerance, or the exact binary value)
to every number of an import and keeps the largest perturbation it made.

>>> r = Rationalizer(1e-12); r(1 / 3), r.max_perturbation < 1e-16
(1/3, True)
"""

from __future__ import annotations

import math

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.coerce import from_float, simplest_rational


class Rationalizer:
    """Turns doubles into rationals with one tolerance (0: exactly), recording the largest perturbation."""

    def __init__(self, tolerance: float) -> None:
        if not (tolerance >= 0 and math.isfinite(tolerance)):
            raise InputError(f"--rational-tolerance: must be a non-negative number, got {tolerance}")
        self.tolerance = float(tolerance)
        self.max_perturbation = 0.0
        self.count = 0

    def __call__(self, x: float) -> fmpq:
        q = simplest_rational(float(x), self.tolerance)
        d = abs(q - from_float(float(x)))
        self.max_perturbation = max(self.max_perturbation, float(d))
        self.count += 1
        return q


__all__ = ["Rationalizer"]
