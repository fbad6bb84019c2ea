"""The blend surface of Jaiswal et al. 2001, eq. (5) (after Farouki and Sverrisson 1996), built exactly from
the fitted trimlines a(lambda), b(lambda) and spine c(lambda):

    S(lambda, mu) = [a^ (1-mu)^2 + s^ 2(1-mu)mu + b^ mu^2] / [w_a (1-mu)^2 + w_s 2(1-mu)mu + w_b mu^2],
    w_a = w_s = (a - c).(b - c) + r^2,  w_b = 2 d^2,
    a^ = [(a - c).(b - c) + r^2] a,  s^ = r^2 (a + b) + [(a - c).(b - c) - r^2] c,  b^ = 2 d^2 b.

Each lambda-section is a rational quadratic from a to b, its middle point the intersection of the circle's
tangents at a and b, with shape invariant w_s^2 / (w_a w_b) = ((a-c).(b-c) + r^2) / (2 d^2): the ball's circular
arc exactly when d = r, which symgeom takes (the paper leaves r and d to Farouki and Sverrisson; re-derived in
``derivations/jaiswal2001.py``); for a variable radius r^2 = d^2 = (|a - c|^2 + |b - c|^2) / 2. Per knot span a
rational Bezier patch of bidegree (9, 2) (mu = 0 on surface 1), joined into a rational B-spline surface with
lambda-knots of multiplicity 7 (products of C^2 cubics), all in exact arithmetic.
"""

from __future__ import annotations

from math import comb
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.bspline.blossom import spline_pieces
from symgeom.bspline.knots import KnotVector
from symgeom.numeric.fit import FittedBranch, exact_decimal

DEGREE = 9


def fs_patch(a: BezierCurve, b: BezierCurve, c: BezierCurve, r2: Any | None = None) -> BezierSurface:
    """Eq. (5) with d = r over one span: a rational Bezier surface of bidegree (9, 2) for cubic a, b, c.
    ``r2`` is the exact r^2 (constant radius) or None (r^2 = (|a - c|^2 + |b - c|^2)/2).

    >>> S = fs_patch(*(BezierCurve([p] * 4) for p in ([1, 0, 0], [0, 1, 0], [0, 0, 0])), 1)   # the unit circle arc
    >>> S.degree, S(0, "1/2"), sum(x * x for x in S(0, "1/3"))
    ((9, 2), (3/5, 4/5, 0), 1)
    """
    A = a - c
    B = b - c
    AB = A.dot(B)
    if r2 is None:
        R2 = (A.dot(A) + B.dot(B)).scale(fmpq(1, 2))
        wa = AB + R2
        ah = a * wa
        sh = (a + b) * R2 + c * (AB - R2)
        bh = b * R2.scale(2)
        wb = R2.scale(2)
    else:
        wa = AB + r2
        ah = a * wa
        sh = (a + b).scale(r2) + c * (AB - r2)
        bh = b.scale(2 * r2)
        wb = None
    n = max(ah.degree, sh.degree, bh.degree)

    def up(x: BezierCurve) -> BezierCurve:
        return x.elevate(n - x.degree) if x.degree < n else x

    ah, sh, bh, wa9 = up(ah), up(sh), up(bh), up(wa)
    wbp = [[2 * r2]] * (n + 1) if wb is None else up(wb).points
    rows = [(wa9.points, ah.points), (wa9.points, sh.points), (wbp, bh.points)]
    pts = [[[rows[j][0][i][0], *rows[j][1][i]] for j in range(3)] for i in range(n + 1)]
    return BezierSurface(pts, rational=True)


def radius_squared(law: Any) -> Any | None:
    """The exact r^2 of a constant law (its constant, exact or the exact decimal of a float), else None."""
    if not law.constant:
        return None
    c = law.c
    if isinstance(c, float):
        c = exact_decimal(c)
    return c * c


def fs_net(a: list, b: list, c: list, r2: Any | None = None) -> list:
    """The control net of :func:`fs_patch` from the cubic Bezier control points of a, b, c (lists of exact 3-vectors),
    in the binomial-scaled form of symgeom's Bernstein algebra (README, "How the Bernstein algebra is stored"):
    sum P_i B_i^n is the ``fmpq_poly`` sum binom(n, i) P_i x^i, so products are products and elevation by k is a
    factor (1 + x)^k. Equal to ``fs_patch(...).points`` (tested) and much faster (blends have thousands of spans)."""

    def h(ctrl, k):
        return fmpq_poly([comb(3, i) * p[k] for i, p in enumerate(ctrl)])

    pa = [h(a, k) for k in range(3)]
    pb = [h(b, k) for k in range(3)]
    pc = [h(c, k) for k in range(3)]
    e3 = _ONE_PLUS_X[3]
    A = [x - y for x, y in zip(pa, pc)]
    B = [x - y for x, y in zip(pb, pc)]
    AB = sum((x * y for x, y in zip(A, B)), fmpq_poly(0))  # degree 6
    if r2 is not None:
        R2 = _ONE_PLUS_X[6] * fmpq_poly([r2])  # the constant r^2 as a degree-6 form
    else:
        R2 = sum((x * x + y * y for x, y in zip(A, B)), fmpq_poly(0)) / 2
    wa = AB + R2
    rows = [
        [wa * e3] + [x * wa for x in pa],
        [wa * e3] + [R2 * (x + y) + (AB - R2) * z for x, y, z in zip(pa, pb, pc)],
        [2 * R2 * e3] + [2 * R2 * x for x in pb],
    ]
    n = DEGREE
    inv = [fmpq(1, comb(n, i)) for i in range(n + 1)]

    def bern(q):
        cs = q.coeffs()
        return [fmpq(cs[i]) * inv[i] if i < len(cs) else fmpq(0) for i in range(n + 1)]

    coeffs = [[bern(q) for q in row] for row in rows]
    return [[[coeffs[j][k][i] for k in range(4)] for j in range(3)] for i in range(n + 1)]


_ONE_PLUS_X = [fmpq_poly([1, 1]) ** k for k in range(DEGREE + 1)]


def blend_surface(fb: FittedBranch, law: Any) -> BSplineSurface:
    """The exact rational B-spline surface of eq. (5) on the fitted curves of a branch (u = lambda, v = mu)."""
    a, b, c = fb.exact_curve("trim1"), fb.exact_curve("trim2"), fb.exact_curve("spine")
    r2 = radius_squared(law)
    pieces = [spline_pieces(x.knots, 3, x.points) for x in (a, b, c)]
    n = DEGREE
    rows: list = []
    breaks = []
    for k, ((_j, l0, l1, A), (_j2, _a, _b, B), (_j3, _c, _d, C)) in enumerate(zip(*pieces)):
        net = fs_net(A, B, C, r2)
        if k and net[0] != rows[-1]:
            raise ArithmeticError("consecutive blend patches do not share their boundary row exactly")
        rows.extend(net[1:] if k else net)
        breaks += [l0] if k == 0 else []
        breaks.append(l1)
    ku = KnotVector([breaks[0]] * (n + 1) + [x for x in breaks[1:-1] for _ in range(n)] + [breaks[-1]] * (n + 1), n)
    kv = KnotVector([0, 0, 0, 1, 1, 1], 2)
    return BSplineSurface.from_knot_vectors(ku, kv, rows, True)


__all__ = ["DEGREE", "blend_surface", "fs_net", "fs_patch", "radius_squared"]
