"""Benchmarks of the isotropic-space issue: the dual PN surface (1.10) and the Table 5.2 pipeline.

``isotropic-dual``: the dual of a random rational surface of bidegree (2, 2) -- (1.10) in homogeneous form with
FLINT polynomials and the removal of common factors (symgeom) -- against the same formula written with sympy
expressions (``diff``, ``Matrix.det``, ``cancel``), in the same run; both results are compared exactly at rational
parameters. ``isotropic-classify``: classification of quadrics in general position (no baseline: reported for
scale).

>>> from symgeom.bench.harness import cases
>>> {'isotropic-dual', 'isotropic-classify'} <= set(cases())
True
"""

from __future__ import annotations

import random

import sympy as sp
from flint import fmpq

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.errors import VerificationError
from symgeom.exact.field import to_sympy
from symgeom.exact.grammar import as_sympy


def _random_coords(seed: int, m: int, n: int) -> list[str]:
    rng = random.Random(seed)
    out = []
    for _ in range(4):
        terms = [
            f"({rng.randint(-9, 9)}/{rng.randint(1, 5)})*s**{i}*t**{j}" for i in range(m + 1) for j in range(n + 1)
        ]
        out.append(" + ".join(terms))
    return out


def _sympy_dual(coords: list[str]):
    s, t = sp.symbols("s t")
    F = [as_sympy(c) for c in coords]

    def T(i, j, k):
        v = [F[i], F[j], F[k]]
        M = sp.Matrix([v, [sp.diff(x, s) for x in v], [sp.diff(x, t) for x in v]])
        return sp.expand(M.det())

    T012, T013, T023, T123 = T(0, 1, 2), T(0, 1, 3), T(0, 2, 3), T(1, 2, 3)
    N = F[0] ** 2 + F[1] ** 2 + F[2] ** 2
    X = [
        sp.cancel(T023 / T012 - 2 * F[0] * F[1] * T123 / (N * T012)),
        sp.cancel(-T013 / T012 - 2 * F[0] * F[2] * T123 / (N * T012)),
        sp.cancel(2 * F[0] ** 2 * T123 / (N * T012)),
    ]
    return X, (s, t)


@case("isotropic-dual")
def bench_dual(repeat: int = 7) -> CaseResult:
    from symgeom.isotropic.duality import dual_surface
    from symgeom.isotropic.polymap import PolyVector

    coords = _random_coords(2026, 2, 2)
    F = PolyVector.from_functions(coords, ("s", "t"), homogeneous=True)
    (t_ours, d), (t_cert, d_cert), (t_naive, (X, (s, t))) = time_interleaved(
        [
            ("symgeom: dual (1.10), FLINT, primitive, no certificate", lambda: dual_surface(F, check=False)),
            ("symgeom: dual (1.10) with the exact PN certificate", lambda: dual_surface(F)),
            ("sympy expressions: diff, det, cancel", lambda: _sympy_dual(coords)),
        ],
        repeat,
        clear_sympy=True,
    )
    for sv, tv in ((fmpq(1, 3), fmpq(2, 7)), (fmpq(-2, 5), fmpq(3, 4))):
        ours = [to_sympy(x) for x in d.point(sv, tv)]
        certified = [to_sympy(x) for x in d_cert.point(sv, tv)]
        theirs = [e.subs({s: sp.Rational(int(sv.p), int(sv.q)), t: sp.Rational(int(tv.p), int(tv.q))}) for e in X]
        if any(sp.nsimplify(a - b) != 0 for a, b in zip(ours, theirs)) or ours != certified:
            raise VerificationError("symgeom and the sympy baseline disagree on the dual")
    r = t_naive.median_ms / t_ours.median_ms
    return CaseResult(
        "isotropic-dual",
        f"dual PN surface of a random rational surface of bidegree (2, 2) (dual bidegree {d.bidegree})",
        [t_ours, t_cert, t_naive],
        {"sympy / symgeom": r, "sympy / symgeom with certificate": t_naive.median_ms / t_cert.median_ms},
        {"sympy / symgeom >= 10": goal(r, ">=", 10, of="sympy / symgeom")},
        ["the three results agree exactly at two rational parameter points"],
    )


@case("isotropic-classify")
def bench_classify(repeat: int = 7) -> CaseResult:
    from symgeom.isotropic.classify import classify
    from symgeom.isotropic.forms import FORMS
    from symgeom.isotropic.space import IsotropicIsometry as G

    g = G.rational_rotation(fmpq(2, 3)) * G.vertical_shear(1, fmpq(-1, 2)) * G.translation_by(1, 2, 3)
    quads = [F.quadric().transform(g) for F in FORMS]
    [(t, res)] = time_interleaved(
        [
            (
                f"symgeom: classify {len(quads)} quadrics in general position (with exact check)",
                lambda: [classify(Q) for Q in quads],
            )
        ],
        repeat,
    )
    if [r.form.key for r in res] != [F.key for F in FORMS]:
        raise VerificationError("misclassified")
    return CaseResult(
        "isotropic-classify",
        "classification of the 24 canonical forms moved by an isometry",
        [t],
        {},
        {},
        [f"{t.median_ms / len(quads):.2f} ms per quadric"],
    )


__all__ = ["bench_classify", "bench_dual"]
