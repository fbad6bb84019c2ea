"""Doubles read from CAD files as exact rationals (issue 14, item 6, ``symgeom import``).

:func:`simplest_rational` gives the rational with the smallest denominator (then numerator) in the closed
interval [x - tol, x + tol] around the exact value of the double (Stern-Brocot descent by continued fractions);
``tol = 0`` gives the double's exact binary value. :class:`Rationalizer` applies one policy to every number of an
import and keeps the largest perturbation it made.

>>> simplest_rational(0.1, 1e-12), simplest_rational(0.1, 0)
(1/10, 3602879701896397/36028797018963968)
>>> simplest_rational(-2.5000000000001, 1e-12)
-5/2
>>> r = Rationalizer(1e-12); r(1 / 3), r.max_perturbation < 1e-16
(1/3, True)
"""

from __future__ import annotations

import math
from fractions import Fraction

from flint import fmpq

from symgeom.errors import InputError


def _simplest_between(a: Fraction, b: Fraction) -> Fraction:
    """The simplest rational in [a, b] for 0 < a <= b."""
    n = math.floor(a)
    if n == a:
        return Fraction(n)
    if n + 1 <= b:
        return Fraction(n + 1)
    return n + 1 / _simplest_between(1 / (b - n), 1 / (a - n))


def simplest_rational(x: float, tol: float) -> fmpq:
    """The simplest rational within ``tol`` of the double ``x`` (its exact value when ``tol`` is 0)."""
    if not math.isfinite(x):
        raise InputError(f"the file holds a non-finite number {x!r}")
    fx = Fraction(x)
    if tol <= 0:
        return fmpq(fx.numerator, fx.denominator)
    t = Fraction(tol)
    a, b = fx - t, fx + t
    if a <= 0 <= b:
        q = Fraction(0)
    elif b < 0:
        q = -_simplest_between(-b, -a)
    else:
        q = _simplest_between(a, b)
    return fmpq(q.numerator, q.denominator)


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
        fx = Fraction(float(x))
        d = abs(Fraction(int(q.p), int(q.q)) - fx)
        self.max_perturbation = max(self.max_perturbation, float(d))
        self.count += 1
        return q


__all__ = ["Rationalizer", "simplest_rational"]
