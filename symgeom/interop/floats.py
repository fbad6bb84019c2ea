"""Numbers across the boundary of :mod:`symgeom.interop`: floats in, exact rationals out, and back.

A float read from a peer library (splipy, geomdl, OCCT, numpy) becomes, by default, the exact rational value of
the double (:func:`symgeom.exact.coerce.from_float`: nothing is lost, ``0.1`` is
3602879701896397/36028797018963968); with ``tolerance=`` it becomes the simplest rational within that absolute
tolerance (:func:`symgeom.exact.coerce.simplest_rational`: ``0.1`` with ``tolerance=1e-12`` is 1/10). NaN and
infinities are refused, naming the value's place. Exact values going out become their nearest double
(:func:`symgeom.exact.doubles.nearest_double`, one correct rounding).

>>> read = Reader(None, "demo"); read(0.5, "x"), read(3, "x"), Reader(1e-12, "demo")(0.1, "x")
(1/2, 3, 1/10)
>>> read(float("nan"), "point [2] coordinate 0")
Traceback (most recent call last):
...
symgeom.errors.InputError: demo: point [2] coordinate 0 is nan, not a finite number
>>> to_double(Reader(1e-12, "demo")(0.1, "x")) == 0.1
True
"""

from __future__ import annotations

import math
import numbers
from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.coerce import from_float, is_float_like, simplest_rational, to_rational
from symgeom.exact.doubles import nearest_double


def check_tolerance(tolerance: Any, what: str) -> float:
    """``tolerance`` as a float: None is 0 (exact doubles); anything but a finite number >= 0 is refused.

    >>> check_tolerance(None, "demo"), check_tolerance(1e-9, "demo")
    (0.0, 1e-09)
    >>> check_tolerance(-1, "demo")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: demo: tolerance must be a finite number >= 0, got -1
    """
    if tolerance is None:
        return 0.0
    if isinstance(tolerance, bool) or not isinstance(tolerance, numbers.Real):
        raise InputError(f"{what}: tolerance must be a non-negative number or None, got {tolerance!r}")
    t = float(tolerance)
    if not (math.isfinite(t) and t >= 0):
        raise InputError(f"{what}: tolerance must be a finite number >= 0, got {tolerance!r}")
    return t


class Reader:
    """Reads the numbers of one conversion with one policy: floats as their exact double value (tolerance None
    or 0) or as the simplest rational within ``tolerance``; exact values (ints, ``Fraction``, ``fmpq``, strings
    such as ``"7/20"``) as themselves. ``what`` names the conversion in error messages.

    >>> from fractions import Fraction
    >>> read = Reader(1e-9, "demo"); read(0.3333333333333333, "x"), read(Fraction(2, 7), "x"), read("0.35", "x")
    (1/3, 2/7, 7/20)
    """

    def __init__(self, tolerance: Any, what: str) -> None:
        self.what = what
        self.tolerance = check_tolerance(tolerance, what)

    def __call__(self, x: Any, where: str) -> fmpq:
        if isinstance(x, bool) or type(x).__name__ == "bool_":
            raise InputError(f"{self.what}: {where} is a bool ({x!r}), not a number")
        if is_float_like(x):
            if isinstance(x, complex) or (isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real)):
                raise InputError(f"{self.what}: {where} is the complex number {x!r}, not a real number")
            try:
                f = float(x)
            except (TypeError, ValueError):
                raise InputError(f"{self.what}: {where} ({x!r}) is not a real number") from None
            if not math.isfinite(f):
                raise InputError(f"{self.what}: {where} is {f}, not a finite number")
            return simplest_rational(f, self.tolerance) if self.tolerance > 0 else from_float(f)
        try:
            return to_rational(x, where)
        except InputError as err:
            raise InputError(f"{self.what}: {err}") from None


def to_double(x: Any, what: str = "value") -> float:
    """The nearest double of the exact real ``x`` (:func:`symgeom.exact.doubles.nearest_double`).

    >>> to_double(fmpq(1, 3)), to_double(fmpq(10**400 + 1, 10**400))
    (0.3333333333333333, 1.0)
    """
    return nearest_double(x, what)


__all__ = ["Reader", "check_tolerance", "to_double"]
