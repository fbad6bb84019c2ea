"""Zeros of scalar Bezier curves: Elber's subdivision (Alg. 2.2) and exact root isolation.

**Alg. 2.2 as printed** (Elber 1992, sec. 2.2.1) tests the length of the control polygon *before* the sign of
the coefficients, so a short piece whose coefficients are all positive is returned as a "zero". symgeom runs the
sign test first (the dossier's correction, elber.md sec. 10 #9) and treats exact zero coefficients correctly:
if all coefficients are >= 0 and one is > 0 there is no interior zero (B_i > 0 on (0, 1)), and the end points
are zeros exactly when the end coefficients vanish.

**Exact isolation** (:func:`real_roots`) of a polynomial scalar curve over Q: rational roots exactly (FLINT's
``fmpq_poly.roots``), the rest isolated in intervals with rational end points by the Bernstein form of
Descartes' rule of signs (0 sign variations: no root; 1: exactly one root) on the square-free factors, with
bisection; each :class:`Root` refines itself to any width by exact bisection.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.errors import FieldError, InputError
from symgeom.exact.bernstein import bernstein_to_power
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import Scalar
from symgeom.exact.realroots import Root, isolate_roots, sign_variations, split_half
from symgeom.exact.vectors import sign

# ----------------------------------------------------------------------------------------------------------
# exact roots
# ----------------------------------------------------------------------------------------------------------


def scalar_polynomial(curve) -> fmpq_poly:
    """The power-basis polynomial (in the curve parameter) of a scalar polynomial curve over Q, or of the
    numerator of a scalar rational curve."""
    if not curve.is_scalar or curve.k != 1:
        raise InputError("zeros are defined for scalar curves")
    if not curve.field.is_rational:
        raise FieldError(f"exact root isolation needs coefficients in Q, not {curve.field}")
    net = curve.control_net()
    col = 1 if curve.rational else 0
    return fmpq_poly(bernstein_to_power([p[col] for p in net]))


def real_roots(curve) -> list[Root]:
    """All roots in [0, 1] of a scalar polynomial curve over Q (of the numerator for rational curves, with
    common factors of numerator and weight removed), exact or isolated; sorted, with multiplicities.

    >>> from symgeom.bezier import BezierCurve
    >>> C = BezierCurve([[1], [-1], [0]])  # (1 - t)(1 - 3 t)
    >>> [(r.value, r.multiplicity) for r in real_roots(C)], zero_set(C, "1/8").points()
    ([(1/3, 1), (1, 1)], [5/16, 1])
    """
    p = scalar_polynomial(curve)
    if p.is_zero():
        raise InputError("the curve is identically zero: every parameter is a root")
    if curve.rational:
        net = curve.control_net()
        w = fmpq_poly(bernstein_to_power([q[0] for q in net]))
        g = p.gcd(w)
        if g.degree() > 0:
            p = p / g
    return isolate_roots(p, fmpq(0), fmpq(1))


# ----------------------------------------------------------------------------------------------------------
# Alg. 2.2
# ----------------------------------------------------------------------------------------------------------


@dataclass
class ZeroSet:
    """Result of Alg. 2.2: parameter intervals of width <= tolerance that contain all zeros (each interval
    has a sign change or a zero among its coefficients), exact zeros found at end points and split points,
    and whether the curve vanishes identically."""

    intervals: list[tuple[Scalar, Scalar]]
    exact: list[Scalar]
    identically_zero: bool = False
    subdivisions: int = 0

    def points(self) -> list[Scalar]:
        """One parameter per zero, as Elber returns them: the exact zeros and the interval mid points."""
        pts = list(self.exact) + [(a + b) / 2 for a, b in self.intervals]
        return sorted(pts)


def zero_set(curve, tolerance: Any = "1/1000", max_subdivisions: int = 200_000) -> ZeroSet:
    """Elber 1992, Alg. 2.2, corrected: the sign test comes before the length test.

    Works for scalar curves over any real field without parameters (Q, Q(sqrt 2), ...); coefficient signs are
    decided exactly. Intervals are in the curve's parameter, with exact rational end points."""
    tol = to_rational(tolerance, "tolerance")
    if tol <= 0:
        raise InputError("tolerance must be positive")
    if not curve.is_scalar or curve.k != 1:
        raise InputError("zero sets are computed for scalar curves")
    net = curve.control_net()
    coeffs = [p[1] if curve.rational else p[0] for p in net]
    if curve.rational and any(sign(p[0]) <= 0 for p in net):
        raise InputError("Alg. 2.2 on a rational curve needs positive weights")
    if all(sign(c) == 0 for c in coeffs):
        return ZeroSet([], [], identically_zero=True)
    exact_zeros: list[Scalar] = []
    intervals: list[tuple[Scalar, Scalar]] = []
    count = 0
    stack = [(fmpq(0), fmpq(1), coeffs)]
    while stack:
        a, b, c = stack.pop()
        count += 1
        if count > max_subdivisions:
            raise InputError(f"Alg. 2.2 exceeded {max_subdivisions} subdivisions (tolerance too small?)")
        signs = [sign(x) for x in c]
        if all(s == signs[0] != 0 for s in signs):  # sign test first (the correction)
            continue
        one_signed = all(s >= 0 for s in signs) or all(s <= 0 for s in signs)
        if one_signed and all(s == 0 for s in signs):  # identically zero piece  # pragma: no cover
            intervals.append((a, b))
            continue
        if one_signed or b - a <= tol:
            # one-signed: no interior zero; either way, zeros exactly at vanishing end coefficients are exact
            if signs[0] == 0:
                exact_zeros.append(a)
            if signs[-1] == 0:
                exact_zeros.append(b)
            if not one_signed:
                intervals.append((a, b))
            continue
        m = (a + b) / 2
        left, right = split_half(c)
        stack.append((m, b, right))
        stack.append((a, m, left))
    exact_zeros = sorted(set(exact_zeros))
    intervals.sort()
    return ZeroSet(intervals, exact_zeros, False, count)


__all__ = ["Root", "ZeroSet", "isolate_roots", "real_roots", "scalar_polynomial", "sign_variations", "zero_set"]
