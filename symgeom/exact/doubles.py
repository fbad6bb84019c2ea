"""Exact values to doubles, each rounded once to the nearest double: what every float output of an exact object
(CAD files, meshes, reports) goes through.

Rationals are divided with Python's correctly rounded integer division; elements of Q(sqrt d) (real, without
parameters) get a candidate from an 80-bit ball and are then checked exactly against the two rounding midpoints
around it, so the result is the nearest double, never a double rounding. :class:`RoundingLog` keeps the
largest error made, for the export report.

>>> from flint import fmpq
>>> from symgeom.exact import exact
>>> nearest_double(fmpq(1, 3)) == 1 / 3, nearest_double(exact("sqrt(2)")) == 2 ** 0.5
(True, True)
>>> log = RoundingLog(); log.round(fmpq(1, 10)); log.max_error < 1e-17
0.1
True
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

from flint import fmpq

from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.field import FieldElement, exact


def _q(f: float) -> fmpq:
    fr = Fraction(f)
    return fmpq(fr.numerator, fr.denominator)


def _rational_to_double(q: fmpq, what: str) -> float:
    try:
        return int(q.p) / int(q.q)
    except OverflowError:
        digits = len(str(abs(int(q.p)))) - len(str(int(q.q)))
        raise ResourceLimitError(f"{what}: a value of about 10^{digits} is beyond the range of doubles") from None


def nearest_double(x: Any, what: str = "value") -> float:
    """The double nearest to the exact real ``x`` (an int, ``fmpq`` or a real :class:`FieldElement` without
    parameters); anything else is an :class:`~symgeom.errors.InputError` naming ``what``."""
    v = exact(x, what=what)
    if isinstance(v, FieldElement):
        if v.free_params:
            raise InputError(f"{what}: {v} has free parameters {', '.join(v.free_params)}; give numbers to export")
        if v.field.has_imaginary_unit:
            if v.imag != 0:
                raise InputError(f"{what}: {v} is not a real number")
            v = exact(v.real)
        if isinstance(v, FieldElement) and v.is_rational():
            v = v.to_rational()
    if not isinstance(v, FieldElement):
        return _rational_to_double(fmpq(v), what)
    f = float(v)
    if not math.isfinite(f):
        raise ResourceLimitError(f"{what}: {v} is beyond the range of doubles")
    for _ in range(8):
        lo = (_q(f) + _q(math.nextafter(f, -math.inf))) / 2
        hi = (_q(f) + _q(math.nextafter(f, math.inf))) / 2
        if v < lo:
            f = math.nextafter(f, -math.inf)
        elif v > hi:
            f = math.nextafter(f, math.inf)
        else:
            return f
    raise InputError(f"{what}: cannot round {v} to a double")  # pragma: no cover - the ball is 80 bits wide


class RoundingLog:
    """Rounds exact values with :func:`nearest_double` and remembers the largest absolute error made."""

    def __init__(self) -> None:
        self.max_error = 0.0
        self.count = 0

    def round(self, x: Any, what: str = "value") -> float:
        f = nearest_double(x, what)
        v = exact(x, what=what)
        err = abs(float(v - _q(f))) if not (isinstance(v, fmpq) and v == _q(f)) else 0.0
        self.max_error = max(self.max_error, err)
        self.count += 1
        return f


__all__ = ["RoundingLog", "nearest_double"]
