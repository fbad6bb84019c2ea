"""Benchmarks of the surface analysis (issue 8): property surfaces and the teapot trichotomy.

* ``gaussian-numerator``: |L^| = l^11 l^22 - l^12^2 of every patch of a bicubic B-spline surface with 4 x 4 = 16
  patches (7 x 7 random rational control points, seed 8080), by :class:`symgeom.analysis.SurfaceAnalysis`,
  against the same property surface built from sympy expressions (expand, diff, 3 x 3 determinants, expand) in
  the same run; both results are compared coefficient by coefficient.
* ``teapot-trichotomy``: the certified trichotomy of the 32 Newell patches (tolerance 1/32, outward
  orientation) end to end, and its property surfaces (|L^| and l^11 of all patches) against the same
  property surfaces built with sympy expressions.

>>> from symgeom.bench.harness import cases
>>> {'gaussian-numerator', 'teapot-trichotomy'} <= set(cases())
True
"""

from __future__ import annotations

import random

import sympy as sp
from flint import fmpq

from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.teapot import oriented_teapot
from symgeom.analysis.trichotomy import trichotomy
from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.errors import VerificationError

U, V = sp.symbols("u v")


def _sympy_properties(patch) -> tuple:
    """|L^| and l^11 of a Bezier patch with sympy expressions (the naive pipeline)."""
    X = [sp.expand(e) for e in patch.to_sympy(U, V)]

    def d(f, *a):
        return [sp.diff(s, *a) for s in f]

    Su, Sv = d(X, U), d(X, V)

    def det3(a, b, c):
        return sp.Matrix([a, b, c]).det(method="berkowitz")

    l11 = det3(Su, Sv, d(X, U, U))
    l12 = det3(Su, Sv, d(X, U, V))
    l22 = det3(Su, Sv, d(X, V, V))
    return sp.expand(l11 * l22 - l12**2), sp.expand(l11)


def _same(form, expr) -> bool:
    P = sp.Poly(expr, U, V)
    mono = form.to_monomial()[0]
    if len(mono) != len(P.terms()):
        return False
    return all(sp.Rational(int(c.p), int(c.q)) == P.coeff_monomial(U**i * V**j) for (i, j), c in mono.items())


def _bspline16():
    rng = random.Random(8080)
    kv = KnotVector([0, 0, 0, 0, fmpq(1, 4), fmpq(1, 2), fmpq(3, 4), 1, 1, 1, 1], 3)
    net = [
        [[fmpq(i, 6), fmpq(j, 6), fmpq(rng.randint(-100, 100), rng.randint(1, 100))] for j in range(7)]
        for i in range(7)
    ]
    return BSplineSurface((3, 3), (kv, kv), net)


@case("gaussian-numerator")
def bench_gaussian_numerator(repeat: int = 7) -> CaseResult:
    B = _bspline16()
    patches = [P for _d, P in B.bezier_patches()]
    (t_ours, ours), (t_sym, theirs) = time_interleaved(
        [
            (
                "symgeom SurfaceAnalysis(patch).gaussian_numerator, 16 patches",
                lambda: [SurfaceAnalysis(P).gaussian_numerator for P in patches],
            ),
            (
                "sympy expressions: expand, diff, det, expand, 16 patches",
                lambda: [_sympy_properties(P)[0] for P in patches],
            ),
        ],
        repeat,
        clear_sympy=True,
    )
    if not all(_same(a, b) for a, b in zip(ours, theirs)):
        raise VerificationError("symgeom and sympy disagree on |L^|")
    ratio = t_sym.median_ms / t_ours.median_ms
    coeffs = sum((d0 + 1) * (d1 + 1) for d0, d1 in (L.degrees for L in ours))
    return CaseResult(
        "gaussian-numerator",
        "Gaussian-curvature numerator |L^| of a bicubic B-spline surface with 16 patches (rule degree (14, 14))",
        [t_ours, t_sym],
        {"sympy_expr / symgeom": ratio},
        {"sympy_expr / symgeom >= 20": goal(ratio, ">=", 20, of="sympy_expr / symgeom")},
        [f"{coeffs} Bernstein coefficients in total; both pipelines give the same polynomials exactly"],
    )


@case("teapot-trichotomy")
def bench_teapot(repeat: int = 7) -> CaseResult:
    P, orient = oriented_teapot()
    (t_tri, T), (t_ours, ours), (t_sym, theirs) = time_interleaved(
        [
            (
                "symgeom trichotomy of the 32 teapot patches (tolerance 1/32, certified cells)",
                lambda: trichotomy(P, "1/32", bounds=False, trimming_curves=False, orientation=orient),
            ),
            (
                "symgeom property surfaces |L^| and l^11 of the 32 patches",
                lambda: [(A.gaussian_numerator, A.second_form_numerators[0]) for A in map(SurfaceAnalysis, P)],
            ),
            ("sympy expressions: the same property surfaces", lambda: [_sympy_properties(S) for S in P]),
        ],
        repeat,
        clear_sympy=True,
    )
    if T.labels()["concave"] != 0:
        raise VerificationError("the teapot should have no concave regions")
    for (a, b), (c, d) in zip(ours, theirs):
        if not (_same(a, c) and _same(b, d)):
            raise VerificationError("symgeom and sympy disagree on the teapot's property surfaces")
    ratio = t_sym.median_ms / t_ours.median_ms
    ratio_e2e = t_sym.median_ms / t_tri.median_ms
    key = "sympy_expr / symgeom (property surfaces)"
    return CaseResult(
        "teapot-trichotomy",
        "trichotomy of the Utah teapot (32 bicubic patches): no concave region; property surfaces vs sympy",
        [t_tri, t_ours, t_sym],
        {key: ratio, "sympy_properties / symgeom_whole_trichotomy": ratio_e2e},
        {"sympy_expr / symgeom >= 20": goal(ratio, ">=", 20, of=key)},
        [
            f"regions: {T.labels()}; {len(T.cells)} certified or boundary cells",
            "the whole certified trichotomy (property surfaces, subdivision, regions) is compared with the sympy "
            "time of the property surfaces alone",
        ],
    )


__all__ = ["bench_gaussian_numerator", "bench_teapot"]
