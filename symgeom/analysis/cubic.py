"""Piecewise cubic Bezier approximation of higher-degree and rational curves with a global error bound
(Elber 1992, sec. 6.1, Alg. 6.1).

For each piece the cubic is the Hermite interpolant of the (sub)curve -- the end points and the end derivatives
(direction *and* speed, line (1) of Alg. 6.1): Q0 = C(0), Q1 = C(0) + C'(0) / 3, Q2 = C(1) - C'(1) / 3,
Q3 = C(1). The distance function is

    delta(t) = ||Q(t) - C(t)||^2                                                       (missing in the text)

(the formula after "subscript a denotes approximation" is lost in the extraction, elber.md sec. 10 #35; the
squared distance at equal parameters is the one that line (1)'s remark about speeds refers to). For rational
C = X / W it is ||W Q - X||^2 / W^2, a rational scalar curve with positive weights, and the largest ratio of
its control coefficients is a certified bound of delta on the whole piece. A piece whose bound exceeds tau^2 is
split at the node of its largest coefficient (line (3): "at delta(t) maximum", kept in the middle half) and
both halves are approximated again. Every returned piece satisfies: end points and end derivatives equal the
curve's (so the pieces join C^1), and max ||Q - C|| <= tau.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from flint import fmpq

from symgeom.analysis._forms import homogeneous_parts, quotient, require_bezier
from symgeom.analysis.cells import coefficient_range
from symgeom.bezier import BezierCurve
from symgeom.bezier.form import BernsteinForm
from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import shrink


def hermite_cubic(curve: BezierCurve) -> BezierCurve:
    """Alg. 6.1 line (1): the cubic with the curve's end points and end derivatives."""
    C = curve
    p0, p1 = list(_point(C, 0)), list(_point(C, 1))
    D = C.derivative()
    d0, d1 = list(_point(D, 0)), list(_point(D, 1))
    third = fmpq(1, 3)
    q1 = [shrink(a + b * third) for a, b in zip(p0, d0)]
    q2 = [shrink(a - b * third) for a, b in zip(p1, d1)]
    return BezierCurve([p0, q1, q2, p1])


def _point(C: BernsteinForm, t) -> tuple:
    v = C(t)
    return v if isinstance(v, tuple) else (v,)


def distance_function(curve: BezierCurve, cubic: BezierCurve) -> BernsteinForm:
    """delta = ||Q - C||^2 (polynomial), or ||W Q - X||^2 / W^2 for rational C = X / W."""
    if not curve.rational:
        diff = cubic - curve
        return diff.dot(diff)
    parts = homogeneous_parts(curve)
    W, X = parts[0], parts[1:]
    Qs = [cubic.component(i) for i in range(cubic.dimension)]
    num = None
    for q, x in zip(Qs, X):
        e = q * W - x
        num = e * e if num is None else num + e * e
    return quotient(num, W * W)


@dataclass
class CubicPiece:
    """A cubic approximating the curve over [t0, t1] with the certified bound max ||Q - C||^2 <= bound."""

    t0: fmpq
    t1: fmpq
    cubic: BezierCurve
    bound: fmpq


@dataclass
class CubicApproximation:
    pieces: list[CubicPiece]
    tolerance: fmpq

    @property
    def bound(self) -> fmpq:
        """The certified global bound of the squared distance at equal parameters."""
        return max(p.bound for p in self.pieces)


def cubic_approximation(curve: Any, tolerance: Any, max_pieces: int = 4096) -> CubicApproximation:
    """Alg. 6.1 for a Bezier curve (polynomial of any degree or rational with positive weights, over Q):
    pieces of cubic Bezier curves within the Euclidean distance ``tolerance`` at equal parameters.

    >>> A = cubic_approximation(BezierCurve.from_monomial([[0, 1], [0, 0, 0, 0, 1]]), "1/10")  # (t, t^4)
    >>> [(p.t0, p.t1, p.bound) for p in A.pieces]
    [(0, 1/2, 1/17920), (1/2, 1, 1/17920)]
    """
    C = require_bezier(curve, 1, "cubic approximation")
    if not C.field.is_rational:
        raise InputError("cubic approximation needs rational coefficients")
    if C.rational and any(not p[0] > 0 for p in C.points):
        raise InputError("a rational curve needs positive weights")
    tau = to_rational(tolerance, "tolerance")
    if tau <= 0:
        raise InputError("the tolerance must be positive")
    tau2 = tau * tau
    out: list[CubicPiece] = []
    stack = [(fmpq(0), fmpq(1))]
    while stack:
        a, b = stack.pop()
        sub = C if (a, b) == (0, 1) else C.segment(a, b)
        Q = hermite_cubic(sub)
        delta = distance_function(sub, Q)
        lo, hi = coefficient_range(delta)
        bound = max(hi, -lo)
        if bound <= tau2:
            out.append(CubicPiece(a, b, Q, bound))
            continue
        if len(out) + len(stack) >= max_pieces:
            raise ResourceLimitError(f"more than {max_pieces} cubic pieces needed for the tolerance {tau}")
        net = delta.control_net()
        vals = [(p[1] / p[0]) if delta.rational else p[0] for p in net]
        n = len(vals) - 1
        j = max(range(n + 1), key=lambda i: abs(vals[i]))
        s = min(max(fmpq(j, n), fmpq(1, 4)), fmpq(3, 4))
        m = a + (b - a) * s
        stack.append((m, b))
        stack.append((a, m))
    out.sort(key=lambda p: p.t0)
    return CubicApproximation(out, tau)


__all__ = ["CubicApproximation", "CubicPiece", "cubic_approximation", "distance_function", "hermite_cubic"]
