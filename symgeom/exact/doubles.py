"""Exact values to doubles, each rounded once to the nearest double: what every float output of an exact object
(CAD files, meshes, reports) goes through.

Rationals are divided with Python's correctly rounded integer division; elements of Q(sqrt d) go through
``float(FieldElement)``, which is the nearest double too (checked exactly against the rounding midpoints); this
module adds what an export needs on top: refusals of parameters, non-real values and overflow, named.
:class:`RoundingLog` keeps the largest error made, for the export report.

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
from typing import Any

from flint import fmpq

from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.coerce import from_float
from symgeom.exact.field import FieldElement, exact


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
    f = float(v)  # FieldElement.__float__ is the nearest double, checked exactly
    if not math.isfinite(f):
        raise ResourceLimitError(f"{what}: {v} is beyond the range of doubles")
    return f


class RoundingLog:
    """Rounds exact values with :func:`nearest_double` and remembers the largest absolute error made."""

    def __init__(self) -> None:
        self.max_error = 0.0
        self.count = 0

    def round(self, x: Any, what: str = "value") -> float:
        f = nearest_double(x, what)
        v = exact(x, what=what)
        err = abs(float(v - from_float(f))) if not (isinstance(v, fmpq) and v == from_float(f)) else 0.0
        self.max_error = max(self.max_error, err)
        self.count += 1
        return f


__all__ = ["RoundingLog", "nearest_double"]
