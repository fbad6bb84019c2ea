"""Benchmarks of the Bernstein algebra (foundation issue): product, derivative, composition.

Data: random rationals p/q with |p| <= 1000, 1 <= q <= 1000 (seed 12345), as in the environment probe (case 3a).
Baselines on the same data in the same run: sympy ``Poly`` over QQ on the monomial form, and raw FLINT on the
monomial form (``fmpq_mpoly`` / ``fmpq_poly``).

>>> from symgeom.bench.harness import cases
>>> {'derivative', 'product'} <= set(cases())
True
"""

from __future__ import annotations

import random

import sympy as sp
from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from symgeom.bench.harness import CaseResult, case, goal, time_call
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.errors import VerificationError


def _rng_rationals(seed: int):
    rng = random.Random(seed)

    def rnd():
        return fmpq(rng.randint(-1000, 1000), rng.randint(1, 1000))

    return rnd


def _surface(rnd, m: int, n: int) -> list:
    return [[[rnd()] for _ in range(n + 1)] for _ in range(m + 1)]


def _monomial_mpoly(S: BezierSurface, ctx):
    return ctx.from_dict(dict(S.to_monomial()[0].items()))


def _to_sympy_poly(P, gens):
    return sp.Poly.from_dict({k: sp.Rational(int(c.p), int(c.q)) for k, c in P.to_dict().items()}, *gens, domain=sp.QQ)


@case("product")
def bench_product(repeat: int = 7) -> CaseResult:
    rnd = _rng_rationals(12345)
    netP, netQ = _surface(rnd, 10, 10), _surface(rnd, 10, 10)
    P, Q = BezierSurface(netP), BezierSurface(netQ)
    ctx = fmpq_mpoly_ctx.get(("u", "v"), "lex")
    PM, QM = _monomial_mpoly(P, ctx), _monomial_mpoly(Q, ctx)
    u, v = sp.symbols("u v")
    PS, QS = _to_sympy_poly(PM, (u, v)), _to_sympy_poly(QM, (u, v))

    t_ours, R = time_call("symgeom BezierSurface * BezierSurface", lambda: P * Q, repeat)
    t_e2e, R2 = time_call(
        "symgeom end to end: control points in, product, control points out",
        lambda: (BezierSurface(netP) * BezierSurface(netQ)).points,
        repeat,
    )
    t_raw, RM = time_call("raw flint fmpq_mpoly product (monomial form)", lambda: PM * QM, repeat)
    t_raw_out, _ = time_call("raw flint product + coefficient extraction", lambda: (PM * QM).to_dict(), repeat)
    t_sym, RS = time_call("sympy Poly(QQ) product (monomial form)", lambda: PS * QS, max(3, repeat // 2), True)
    # all methods agree exactly
    if _monomial_mpoly(R, ctx) != RM or _to_sympy_poly(RM, (u, v)) != RS:
        raise VerificationError("benchmark methods disagree on the product")
    if R2 != R.points:
        raise VerificationError("end-to-end product disagrees")
    ratios = {
        "sympy_poly / symgeom": t_sym.median_ms / t_ours.median_ms,
        "symgeom / raw_flint": t_ours.median_ms / t_raw.median_ms,
        "symgeom_end_to_end / raw_flint_with_extraction": t_e2e.median_ms / t_raw_out.median_ms,
        "sympy_poly / symgeom_end_to_end": t_sym.median_ms / t_e2e.median_ms,
    }
    return CaseResult(
        "product",
        "product of two random rational Bernstein surfaces of bidegree (10, 10) -> (20, 20), 441 coefficients",
        [t_ours, t_e2e, t_raw, t_raw_out, t_sym],
        ratios,
        {
            "sympy_poly / symgeom >= 20": goal(ratios["sympy_poly / symgeom"], ">=", 20),
            "symgeom / raw_flint <= 3": goal(ratios["symgeom / raw_flint"], "<=", 3),
            "end to end / raw flint with extraction <= 3": goal(
                ratios["symgeom_end_to_end / raw_flint_with_extraction"], "<=", 3
            ),
        },
        [
            "symgeom stores the binomial-scaled homogeneous Bernstein form, so the product is one FLINT product; "
            "'end to end' adds building both surfaces from control points and extracting all 441 control points"
        ],
    )


@case("derivative")
def bench_derivative(repeat: int = 7) -> CaseResult:
    rnd = _rng_rationals(12346)
    P = BezierSurface(_surface(rnd, 10, 10))
    ctx = fmpq_mpoly_ctx.get(("u", "v"), "lex")
    PM = _monomial_mpoly(P, ctx)
    u, v = sp.symbols("u v")
    PS = _to_sympy_poly(PM, (u, v))
    t_ours, D = time_call("symgeom BezierSurface.derivative('u')", lambda: P.derivative("u"), repeat)
    t_raw, DM = time_call("raw flint fmpq_mpoly.derivative (monomial form)", lambda: PM.derivative("u"), repeat)
    t_sym, DS = time_call("sympy Poly.diff(u) (monomial form)", lambda: PS.diff(u), repeat, True)
    if _monomial_mpoly(D, ctx) != DM or _to_sympy_poly(DM, (u, v)) != DS:
        raise VerificationError("benchmark methods disagree on the derivative")
    ratios = {
        "sympy_poly / symgeom": t_sym.median_ms / t_ours.median_ms,
        "symgeom / raw_flint": t_ours.median_ms / t_raw.median_ms,
    }
    return CaseResult(
        "derivative", "u-derivative of a random rational surface of bidegree (10, 10)", [t_ours, t_raw, t_sym], ratios
    )


@case("composition")
def bench_composition(repeat: int = 5) -> CaseResult:
    rnd = _rng_rationals(12347)
    C = BezierCurve([[rnd()] for _ in range(11)])
    c = BezierCurve([[rnd()] for _ in range(11)])
    pc = fmpq_poly(C.to_monomial()[0])
    pi = fmpq_poly(c.to_monomial()[0])
    t = sp.Symbol("t")
    sc = sp.Poly([sp.Rational(int(x.p), int(x.q)) for x in reversed(C.to_monomial()[0])], t, domain=sp.QQ)
    si = sp.Poly([sp.Rational(int(x.p), int(x.q)) for x in reversed(c.to_monomial()[0])], t, domain=sp.QQ)
    t_ours, R = time_call("symgeom BezierCurve.compose (degree 10 of degree 10)", lambda: C.compose(c), repeat)
    t_raw, RP = time_call("raw flint fmpq_poly composition (monomial form)", lambda: pc(pi), repeat)
    t_sym, RS = time_call("sympy Poly.compose (monomial form)", lambda: sc.compose(si), max(3, repeat // 2), True)
    if fmpq_poly(R.to_monomial()[0]) != RP:
        raise VerificationError("benchmark methods disagree on the composition")
    if [sp.Rational(int(x.p), int(x.q)) for x in reversed(R.to_monomial()[0])] != RS.all_coeffs():
        raise VerificationError("sympy composition disagrees")
    ratios = {
        "sympy_poly / symgeom": t_sym.median_ms / t_ours.median_ms,
        "symgeom / raw_flint": t_ours.median_ms / t_raw.median_ms,
    }
    return CaseResult(
        "composition",
        "composition C(c(t)) of two random rational Bezier curves of degree 10 (result degree 100)",
        [t_ours, t_raw, t_sym],
        ratios,
        notes=[
            "sympy's univariate Poly over QQ delegates composition to FLINT when its ground types "
            "are flint (sympy 1.14 default), so its ratio is close to 1"
        ],
    )


__all__ = ["bench_composition", "bench_derivative", "bench_product"]
