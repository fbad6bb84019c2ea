"""Benchmark of the canal-surface pipeline (canal-patch issue): the Viviani blend (Thm 2.22) and the quartic
cone/cone blend (Thm 2.21) end to end (touching curves, Gaussian images, liftings, lambda, split, P_S, patch),
against the same pipeline written naively with sympy expressions (cancel, gcd over QQ<I>, expand) in the same
run. Both must produce the same boundary curves (checked exactly at sample parameters).

>>> from symgeom.bench.harness import cases
>>> {'canal'} <= set(cases())
True
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.blends.catalogue import build, quartic_cone_cone, viviani
from symgeom.errors import VerificationError
from symgeom.exact.field import to_sympy


def _naive_pipeline(conf, t0=-1, t1=1):
    """Alg. 2.13 with sympy expressions: returns the patch F(t, u) as three sympy rational functions."""
    t, u = sp.symbols("t u")
    s = [to_sympy(x).subs(sp.Symbol("t"), t0 + (t1 - t0) * t) for x in conf.spine]
    R = to_sympy(conf.radius)
    Ts = []
    for surf in conf.surfaces:
        Ts.append(_naive_touching(surf, s, R))
    imgs = [[sp.cancel((T[i] - s[i]) / R) for i in range(3)] for T in Ts]
    lifts = []
    for g in imgs:
        den = sp.lcm([sp.fraction(sp.cancel(x))[1] for x in g])
        x = [sp.expand(den)] + [sp.expand(sp.cancel(gi * den)) for gi in g]
        U0 = sp.gcd(x[0] + x[3], x[1] + sp.I * x[2], extension=sp.I)
        U1 = sp.cancel(U0 * (x[0] - x[3]) / (x[1] + sp.I * x[2]))
        lifts.append((sp.expand(U0), sp.expand(U1)))
    (X0, X1), (Y0, Y1) = lifts
    lam = sp.expand(4 * (sp.conjugate(X0) * Y0 + sp.conjugate(X1) * Y1))
    lam = lam.subs(sp.conjugate(t), t)
    A = sp.expand((1 - u) * lam * X0 + u * Y0)
    B = sp.expand((1 - u) * lam * X1 + u * Y1)
    Ac = sp.expand(sp.conjugate(A)).subs({sp.conjugate(t): t, sp.conjugate(u): u})
    Bc = sp.expand(sp.conjugate(B)).subs({sp.conjugate(t): t, sp.conjugate(u): u})
    x0 = sp.expand(A * Ac + B * Bc)
    m = sp.expand(A * Bc)
    x1, x2 = 2 * sp.re(m), 2 * sp.im(m)
    x3 = sp.expand(A * Ac - B * Bc)
    N = [sp.expand(x1), sp.expand(x2), x3]
    return [sp.cancel(s[i] + R * N[i] / x0) for i in range(3)], (t, u)


def _naive_touching(surf, s, R):
    from symgeom.laguerre.surfaces import Cone, SphereSurface

    if isinstance(surf, SphereSurface):
        c = [to_sympy(x) for x in surf.sphere.center]
        rs = to_sympy(surf.sphere.radius)
        return [sp.cancel((rs * s[i] - R * c[i]) / (rs - R)) for i in range(3)]
    assert isinstance(surf, Cone)
    p0 = [to_sympy(x) for x in surf.p0.vector]
    d = [to_sympy(x) for x in surf.direction]
    q = [*s, R]

    def mk(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] - a[3] * b[3]

    u0 = sp.cancel(mk([a - b for a, b in zip(q, p0)], d) / mk(d, d))
    p = [sp.cancel(a + u0 * b) for a, b in zip(p0, d)]
    return [sp.cancel((p[3] * q[i] - q[3] * p[i]) / (p[3] - q[3])) for i in range(3)]


def _check_same_boundaries(patch, naive, tu) -> None:
    t, u = tu
    for tv in (fmpq(1, 3), fmpq(2, 5)):
        for uv in (0, 1):
            ours = [to_sympy(x) for x in patch.surface(tv, uv)]
            theirs = [e.subs({t: sp.Rational(int(tv.p), int(tv.q)), u: uv}) for e in naive]
            if any(sp.simplify(sp.expand_complex(a - b)) != 0 for a, b in zip(ours, theirs)):
                raise VerificationError("naive and symgeom pipelines disagree on the boundary")


@case("canal")
def bench_canal(repeat: int = 7) -> CaseResult:
    timings = []
    ratios = {}
    goals = {}
    for name, conf in (
        ("viviani", viviani(fmpq(16, 25), fmpq(1, 2))),
        ("quartic cone/cone", quartic_cone_cone(3, 4, 13, fmpq(9, 25), fmpq(1, 4))),
    ):
        (t_ours, patch), (t_naive, (naive, tu)) = time_interleaved(
            [
                (
                    f"symgeom Alg. 2.13 end to end: {name} (Thm 2.2{2 if name == 'viviani' else 1})",
                    lambda conf=conf: build(conf),
                ),
                (f"naive sympy-expression pipeline: {name}", lambda conf=conf: _naive_pipeline(conf)),
            ],
            repeat,
            clear_sympy=True,
        )
        _check_same_boundaries(patch, naive, tu)
        timings += [t_ours, t_naive]
        r = t_naive.median_ms / t_ours.median_ms
        key = f"naive_sympy / symgeom ({name})"
        ratios[key] = r
        goals[f"{name}: naive sympy / symgeom >= 10"] = goal(r, ">=", 10, of=key)
    return CaseResult(
        "canal",
        "canal-surface blends end to end: Viviani (8, 2) and quartic cone/cone",
        timings,
        ratios,
        goals,
        [
            "the naive pipeline skips the degree balancing (unsplit lambda) and the "
            "verification, so it does less work than symgeom's"
        ],
    )


__all__ = ["bench_canal"]
