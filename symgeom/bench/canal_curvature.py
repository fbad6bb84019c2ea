"""Benchmark of the exact principal curvature of a rational canal patch (issue 5): kappa_1 = tr S - 1/r as an exact
rational function of (t, u), computed by symgeom (FLINT rational functions, with the identities that certify it)
against the same formula in sympy's rational function field QQ(t, u) and, on the smaller patch, with sympy
expressions (diff, cancel), in the same run; all results are compared exactly at sample points.

>>> from symgeom.bench.harness import cases
>>> {'canal_curvature'} <= set(cases())
True
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.blends.variable import control_spheres, variable_radius_blend
from symgeom.canal_geometry.functions import value
from symgeom.canal_geometry.shape import patch_curvature_certificate
from symgeom.errors import VerificationError
from symgeom.exact.field import to_sympy
from symgeom.exact.grammar import as_sympy
from symgeom.laguerre import OrientedPlane


def _patches():
    n0 = OrientedPlane(["3/13", "4/13", "12/13"], 0)
    n1 = OrientedPlane(["2/3", "2/3", "1/3"], 0)
    cone = variable_radius_blend(n0, n1, control_spheres(n0, n1, [(0, 1), (2, "3/2")]))
    quad = variable_radius_blend(n0, n1, control_spheres(n0, n1, [(0, 1), (1, "3/2"), (2, 1)]))
    return [("linear f (a cone), bidegree (1, 2)", cone, True), ("quadratic f, bidegree (4, 2)", quad, False)]


def _field_kappa1(patch):
    """tr S - 1/r with sympy's sparse rational function field QQ(t, u) (its fastest exact representation)."""
    from sympy import QQ
    from sympy.polys.fields import field

    K, t, u = field("t,u", QQ)
    ts, us = sp.symbols("t u")
    F = [K.from_expr(as_sympy(x)) for x in patch.surface.to_sympy(ts, us)]
    s = [K.from_expr(as_sympy(x)) for x in patch.spine.to_sympy(ts)]
    r = patch.radius_curve.to_sympy(ts) if patch.radius_curve is not None else patch.radius
    r = K.from_expr(as_sympy(r[0] if isinstance(r, (list, tuple)) else r))
    n = [(a - b) / r for a, b in zip(s, F)]
    Ft = [x.diff(t) for x in F]
    Fu = [x.diff(u) for x in F]

    def d(a, b):
        return sum((x * y for x, y in zip(a, b)), K.zero)

    E, Fm, G = d(Ft, Ft), d(Ft, Fu), d(Fu, Fu)
    e = d([x.diff(t) for x in Ft], n)
    f = d([x.diff(u) for x in Ft], n)
    g = d([x.diff(u) for x in Fu], n)
    k1 = (e * G - 2 * f * Fm + g * E) / (E * G - Fm**2) - 1 / r
    return k1.as_expr(), (ts, us)


def _naive_kappa1(patch):
    """tr S - 1/r with sympy expressions: F(t, u), N = (s - F)/r, derivatives, cancel."""
    t, u = sp.symbols("t u")
    F = [as_sympy(x) for x in patch.surface.to_sympy(t, u)]
    s = [as_sympy(x) for x in patch.spine.to_sympy(t)]
    r = as_sympy(patch.radius_curve.to_sympy(t)) if patch.radius_curve is not None else as_sympy(patch.radius)
    if isinstance(r, (list, tuple)):
        r = r[0]
    n = [sp.cancel((a - b) / r) for a, b in zip(s, F)]
    Ft = [sp.diff(x, t) for x in F]
    Fu = [sp.diff(x, u) for x in F]

    def d(a, b):
        return sp.cancel(sum(x * y for x, y in zip(a, b)))

    E, Fm, G = d(Ft, Ft), d(Ft, Fu), d(Fu, Fu)
    e = d([sp.diff(x, t) for x in Ft], n)
    f = d([sp.diff(x, u) for x in Ft], n)
    g = d([sp.diff(x, u) for x in Fu], n)
    tr = sp.cancel((e * G - 2 * f * Fm + g * E) / (E * G - Fm**2))
    return sp.cancel(tr - 1 / r), (t, u)


@case("canal_curvature")
def bench_canal_curvature(repeat: int = 7) -> CaseResult:
    timings, ratios, goals = [], {}, {}
    for name, patch, with_expressions in _patches():
        calls = [
            (f"symgeom exact kappa_1 with certificate: {name}", lambda p=patch: patch_curvature_certificate(p)),
            (f"sympy field QQ(t, u): {name}", lambda p=patch: _field_kappa1(p)),
        ]
        if with_expressions:  # sympy expressions take seconds on the cone and minutes on the quadratic patch
            calls.append((f"sympy expressions (diff, cancel): {name}", lambda p=patch: _naive_kappa1(p)))
        timed = time_interleaved(calls, repeat, clear_sympy=True)
        (t_ours, cert), baselines = timed[0], timed[1:]
        timings.append(t_ours)
        for label, (tb, (k_b, (t, u))) in zip(("sympy field", "sympy expressions"), baselines):
            for tv, uv in ((fmpq(1, 3), fmpq(1, 2)), (fmpq(2, 7), fmpq(5, 6))):
                ours = to_sympy(value(cert.kappa1, {"t": tv, "u": uv}))
                theirs = k_b.subs({t: sp.Rational(int(tv.p), int(tv.q)), u: sp.Rational(int(uv.p), int(uv.q))})
                if sp.simplify(ours - theirs) != 0:
                    raise VerificationError(f"symgeom and the {label} baseline disagree on kappa_1")
            timings.append(tb)
            r = tb.median_ms / t_ours.median_ms
            ratios[f"{label} / symgeom ({name})"] = r
        key = f"sympy field / symgeom ({name})"
        goals[f"{name}: sympy field / symgeom >= 5"] = goal(ratios[key], ">=", 5, of=key)
    return CaseResult(
        "canal_curvature",
        "exact kappa_1(t, u) = tr S - 1/r of variable-radius canal patches",
        timings,
        ratios,
        goals,
        [
            "symgeom also proves |N| = 1, N . F_t = N . F_u = 0, det(S - I/r) = 0 and det S = kappa_1/r; the sympy "
            "baseline computes tr S - 1/r only"
        ],
    )


__all__ = ["bench_canal_curvature"]
