"""Benchmarks of the Bernstein algebra (foundation issue): product, derivative, composition, conversions.

Cases, each measured the way a user calls symgeom (``S * T``, ``S.derivative("u")``, ``C.compose(c)``,
``BezierSurface(net)``, ``.points``) against baselines on the monomial form of the same data, in the same
interleaved rounds (:func:`symgeom.bench.harness.time_interleaved`):

* ``product``: two random surfaces of bidegree (10, 10); sympy ``Poly`` over QQ and FLINT ``fmpq_mpoly``;
* ``product-32``: two random surfaces of bidegree (32, 32) (goal: symgeom / ``fmpq_mpoly`` <= 2), with the costs
  of the control nets in and out;
* ``curve-product``: two random curves of degree 512 (goal: symgeom / ``fmpq_poly`` <= 2) and 1024
  (informative), against ``fmpq_poly`` and sympy ``Poly``;
* ``derivative``: the u-derivative of surfaces of bidegree (10, 10) and (32, 32) (goal: sympy / symgeom >= 1);
* ``composition``: a curve of degree 10 of one of degree 10, and of degree 32 of one of degree 16 (goal:
  sympy / symgeom >= 1).

Data: random rationals p/q with |p| <= 1000, 1 <= q <= 1000 (fixed seeds), as in the environment probe (case 3a).
Every method's result is compared exactly: symgeom's control points are taken to the monomial basis (one
FLINT change of basis per direction, :func:`power_from_bernstein`, the same map as ``to_monomial()``) and
compared with FLINT's and sympy's monomial results.

>>> from symgeom.bench.harness import cases
>>> {'composition', 'curve-product', 'derivative', 'product', 'product-32'} <= set(cases())
True
>>> power_from_bernstein([fmpq(0), fmpq(1, 2), fmpq(1)]).coeffs()  # B(t) = t
[0, 1]
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any

import sympy as sp
from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from symgeom.bench.harness import CaseResult, Timing, case, goal, time_interleaved
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.errors import VerificationError
from symgeom.exact.bernstein import bernstein_to_power

SURFACE_CTX = fmpq_mpoly_ctx.get(("u", "v"), "lex")
U, V, T = sp.symbols("u v t")


def _rng_rationals(seed: int) -> Callable[[], fmpq]:
    rng = random.Random(seed)

    def rnd() -> fmpq:
        return fmpq(rng.randint(-1000, 1000), rng.randint(1, 1000))

    return rnd


def _surface_net(rnd: Callable[[], fmpq], m: int, n: int) -> list:
    return [[[rnd()] for _ in range(n + 1)] for _ in range(m + 1)]


def _curve_points(rnd: Callable[[], fmpq], n: int) -> list:
    return [[rnd()] for _ in range(n + 1)]


# ----------------------------------------------------------------------------------------------------------------
# the change of basis (Bernstein -> power), in FLINT, for the cross-checks and the baselines' data


def power_from_bernstein(b: Sequence[Any]) -> fmpq_poly:
    """The power-basis polynomial of Bernstein coefficients ``b`` (:func:`symgeom.exact.bernstein.bernstein_to_power`,
    one FLINT Taylor shift over Q).

    >>> power_from_bernstein([1, 1, 1, 1]).coeffs(), power_from_bernstein([0, 0, 1]).coeffs()
    ([1], [0, 0, 1])
    """
    return fmpq_poly(bernstein_to_power(b))


def power_from_bernstein_net(net: Sequence[Sequence[Sequence[Any]]]) -> fmpq_mpoly:
    """The power-basis polynomial in (u, v) of a scalar control net ``net[i][j] = [b_ij]`` (rows in u): the
    univariate change of basis along v, then along u."""
    m, n = len(net) - 1, len(net[0]) - 1
    rows = [power_from_bernstein([net[i][j][0] for j in range(n + 1)]) for i in range(m + 1)]
    terms = {}
    for j in range(n + 1):
        col = power_from_bernstein([rows[i][j] for i in range(m + 1)])
        for i in range(m + 1):
            if col[i] != 0:
                terms[(i, j)] = col[i]
    return SURFACE_CTX.from_dict(terms)


def _curve_poly(points: Sequence[Sequence[Any]]) -> fmpq_poly:
    return power_from_bernstein([p[0] for p in points])


def _sympy_rational(c: fmpq) -> sp.Rational:
    return sp.Rational(int(c.p), int(c.q))


def _sympy_poly2(P: fmpq_mpoly) -> sp.Poly:
    return sp.Poly.from_dict({k: _sympy_rational(c) for k, c in P.to_dict().items()}, U, V, domain=sp.QQ)


def _sympy_poly1(p: fmpq_poly) -> sp.Poly:
    return sp.Poly([_sympy_rational(c) for c in reversed(p.coeffs())] or [0], T, domain=sp.QQ)


def _check(what: str, ok: bool) -> None:
    if not ok:
        raise VerificationError(f"benchmark methods disagree on {what}")


def _by_name(timed: list[tuple[Timing, Any]]) -> tuple[dict[str, Timing], list[Any]]:
    return {t.name: t for t, _ in timed}, [r for _, r in timed]


# ----------------------------------------------------------------------------------------------------------------
# products of surfaces


def surface_product(repeat: int, degree: tuple[int, int], seed: int = 12345, extraction_row: bool = False) -> tuple:
    """Timings of the product of two random surfaces of bidegree ``degree`` and its baselines, in one interleaved
    call; returns (timings, ratios, the number of coefficients of the product)."""
    m, n = degree
    rnd = _rng_rationals(seed)
    netS, netT = _surface_net(rnd, m, n), _surface_net(rnd, m, n)
    S, Tt = BezierSurface(netS), BezierSurface(netT)
    SM, TM = power_from_bernstein_net(netS), power_from_bernstein_net(netT)
    SS, TS = _sympy_poly2(SM), _sympy_poly2(TM)
    d = f"({m}, {n})"
    ours, flint_name, sympy_name = (
        f"symgeom S * T, bidegree {d}",
        f"FLINT fmpq_mpoly product (monomial form), bidegree {d}",
        f"sympy Poly(QQ) product (monomial form), bidegree {d}",
    )
    net_in, out, e2e = (
        f"control nets in: BezierSurface(net) for S and T, bidegree {d}",
        f"product and control net out: (S * T).points, bidegree {d}",
        f"end to end: nets in, S * T, net out, bidegree {d}",
    )
    calls: list[tuple[str, Callable[[], Any]]] = [
        (ours, lambda: S * Tt),
        (flint_name, lambda: SM * TM),
        (sympy_name, lambda: SS * TS),
        (net_in, lambda: (BezierSurface(netS), BezierSurface(netT))),
        (out, lambda: (S * Tt).points),
        (e2e, lambda: (BezierSurface(netS) * BezierSurface(netT)).points),
    ]
    extraction = f"FLINT product + coefficient extraction (to_dict), bidegree {d}"
    if extraction_row:
        calls.append((extraction, lambda: (SM * TM).to_dict()))
    t, res = _by_name(time_interleaved(calls, repeat, clear_sympy=True))
    R, RM, RS, (S2, T2), pts, pts2 = res[:6]
    _check("the surface product", power_from_bernstein_net(R.points) == RM and _sympy_poly2(RM) == RS)
    _check("the control nets", S2.points == S.points and T2.points == Tt.points)
    _check("the product's control net", pts == R.points and pts2 == R.points)
    ratios = {
        "sympy_poly / symgeom": t[sympy_name].median_ms / t[ours].median_ms,
        "symgeom / fmpq_mpoly": t[ours].median_ms / t[flint_name].median_ms,
        "nets in / product": t[net_in].median_ms / t[ours].median_ms,
        "(product + net out) / product": t[out].median_ms / t[ours].median_ms,
        "end to end / product": t[e2e].median_ms / t[ours].median_ms,
    }
    if extraction_row:
        ratios["symgeom end to end / FLINT with extraction"] = t[e2e].median_ms / t[extraction].median_ms
    return [t[name] for name, _fn in calls], ratios, (2 * m + 1) * (2 * n + 1)


@case("product")
def bench_product(repeat: int = 7) -> CaseResult:
    timings, ratios, ncoef = surface_product(repeat, (10, 10), extraction_row=True)
    return CaseResult(
        "product",
        f"product of two random rational Bernstein surfaces of bidegree (10, 10) -> (20, 20), {ncoef} coefficients",
        timings,
        ratios,
        {
            "sympy_poly / symgeom >= 20": goal(ratios["sympy_poly / symgeom"], ">=", 20, of="sympy_poly / symgeom"),
            "symgeom / fmpq_mpoly <= 3": goal(ratios["symgeom / fmpq_mpoly"], "<=", 3, of="symgeom / fmpq_mpoly"),
            "end to end / FLINT with extraction <= 3": goal(
                ratios["symgeom end to end / FLINT with extraction"],
                "<=",
                3,
                of="symgeom end to end / FLINT with extraction",
            ),
        },
        [
            "the baselines multiply the monomial form of the same data; 'end to end' adds building both surfaces "
            f"from control points and extracting all {ncoef} control points of the product"
        ],
    )


@case("product-32")
def bench_product_32(repeat: int = 7, degree: tuple[int, int] = (32, 32)) -> CaseResult:
    timings, ratios, ncoef = surface_product(repeat, degree, seed=32032)
    m, n = degree
    return CaseResult(
        "product-32",
        f"product of two random rational Bernstein surfaces of bidegree ({m}, {n}) -> ({2 * m}, {2 * n}), "
        f"{ncoef} coefficients, with the control nets in and out",
        timings,
        ratios,
        {"symgeom / fmpq_mpoly <= 2": goal(ratios["symgeom / fmpq_mpoly"], "<=", 2, of="symgeom / fmpq_mpoly")},
        [
            "the monomial form of random Bernstein data has large coefficients (binomial sums over common "
            "denominators); both baselines get exactly that form, computed once before the timing",
            "the product's control net is timed on a fresh product ('(S * T).points'), since an object keeps the "
            "control points it has extracted",
        ],
    )


# ----------------------------------------------------------------------------------------------------------------
# products of curves


def curve_product(repeat: int, degree: int, seed: int) -> tuple[list[Timing], dict[str, float]]:
    rnd = _rng_rationals(seed)
    ptsC, ptsD = _curve_points(rnd, degree), _curve_points(rnd, degree)
    C, D = BezierCurve(ptsC), BezierCurve(ptsD)
    pc, pd = _curve_poly(ptsC), _curve_poly(ptsD)
    sc, sd = _sympy_poly1(pc), _sympy_poly1(pd)
    ours, flint_name, sympy_name = (
        f"symgeom C * D, degree {degree}",
        f"FLINT fmpq_poly product (monomial form), degree {degree}",
        f"sympy Poly(QQ) product (monomial form), degree {degree}",
    )
    net_in, out = (
        f"control points in: BezierCurve(points) for C and D, degree {degree}",
        f"product and control points out: (C * D).points, degree {degree}",
    )
    calls: list[tuple[str, Callable[[], Any]]] = [
        (ours, lambda: C * D),
        (flint_name, lambda: pc * pd),
        (sympy_name, lambda: sc * sd),
        (net_in, lambda: (BezierCurve(ptsC), BezierCurve(ptsD))),
        (out, lambda: (C * D).points),
    ]
    t, (R, RP, RS, (C2, D2), pts) = _by_name(time_interleaved(calls, repeat, clear_sympy=True))
    _check(f"the curve product (degree {degree})", _curve_poly(R.points) == RP and _sympy_poly1(RP) == RS)
    _check("the control points", C2.points == C.points and D2.points == D.points and pts == R.points)
    ratios = {
        f"symgeom / fmpq_poly (degree {degree})": t[ours].median_ms / t[flint_name].median_ms,
        f"sympy_poly / symgeom (degree {degree})": t[sympy_name].median_ms / t[ours].median_ms,
        f"points in / product (degree {degree})": t[net_in].median_ms / t[ours].median_ms,
        f"(product + points out) / product (degree {degree})": t[out].median_ms / t[ours].median_ms,
    }
    return [t[name] for name, _fn in calls], ratios


@case("curve-product")
def bench_curve_product(repeat: int = 7, degrees: tuple[int, int] = (512, 1024)) -> CaseResult:
    """The product of two random curves of degree ``degrees[0]`` (with its goal) and ``degrees[1]``
    (informative)."""
    timings: list[Timing] = []
    ratios: dict[str, float] = {}
    for k, deg in enumerate(degrees):
        ts, rs = curve_product(repeat, deg, seed=51200 + k)
        timings += ts
        ratios.update(rs)
    key = f"symgeom / fmpq_poly (degree {degrees[0]})"
    return CaseResult(
        "curve-product",
        f"product of two random rational Bezier curves of degree {degrees[0]} and of degree {degrees[1]}",
        timings,
        ratios,
        {f"{key} <= 2": goal(ratios[key], "<=", 2, of=key)},
        [
            f"degree {degrees[1]} is informative (no goal)",
            "sympy's univariate Poly over QQ delegates to FLINT when its ground types are flint (sympy >= 1.13 with "
            "python-flint installed), so it is close to fmpq_poly",
        ],
    )


# ----------------------------------------------------------------------------------------------------------------
# derivative and composition


@case("derivative")
def bench_derivative(repeat: int = 7, degrees: Sequence[tuple[int, int]] = ((10, 10), (32, 32))) -> CaseResult:
    timings: list[Timing] = []
    ratios: dict[str, float] = {}
    goals: dict[str, dict] = {}
    for k, (m, n) in enumerate(degrees):
        net = _surface_net(_rng_rationals(12346 + k), m, n)
        S = BezierSurface(net)
        SM = power_from_bernstein_net(net)
        SS = _sympy_poly2(SM)
        d = f"({m}, {n})"
        ours, flint_name, sympy_name = (
            f"symgeom BezierSurface.derivative('u'), bidegree {d}",
            f"FLINT fmpq_mpoly.derivative (monomial form), bidegree {d}",
            f"sympy Poly.diff(u) (monomial form), bidegree {d}",
        )
        calls: list[tuple[str, Callable[[], Any]]] = [
            (ours, lambda S=S: S.derivative("u")),
            (flint_name, lambda SM=SM: SM.derivative("u")),
            (sympy_name, lambda SS=SS: SS.diff(U)),
        ]
        t, (Dd, DM, DS) = _by_name(time_interleaved(calls, repeat, clear_sympy=True))
        _check(f"the derivative {d}", power_from_bernstein_net(Dd.points) == DM and _sympy_poly2(DM) == DS)
        timings += [t[name] for name, _fn in calls]
        key = f"sympy_poly / symgeom {d}"
        ratios[key] = t[sympy_name].median_ms / t[ours].median_ms
        ratios[f"symgeom / fmpq_mpoly {d}"] = t[ours].median_ms / t[flint_name].median_ms
        goals[f"{key} >= 1"] = goal(ratios[key], ">=", 1, of=key)
    return CaseResult(
        "derivative",
        "u-derivative of random rational surfaces of bidegree " + " and ".join(f"({m}, {n})" for m, n in degrees),
        timings,
        ratios,
        goals,
    )


@case("composition")
def bench_composition(repeat: int = 7, degrees: Sequence[tuple[int, int]] = ((10, 10), (32, 16))) -> CaseResult:
    timings: list[Timing] = []
    ratios: dict[str, float] = {}
    goals: dict[str, dict] = {}
    for k, (outer, inner) in enumerate(degrees):
        rnd = _rng_rationals(12347 + k)
        ptsC, ptsc = _curve_points(rnd, outer), _curve_points(rnd, inner)
        C, c = BezierCurve(ptsC), BezierCurve(ptsc)
        pc, pi = _curve_poly(ptsC), _curve_poly(ptsc)
        sc, si = _sympy_poly1(pc), _sympy_poly1(pi)
        d = f"degree {outer} of degree {inner}"
        ours, flint_name, sympy_name = (
            f"symgeom C.compose(c), {d}",
            f"FLINT fmpq_poly composition (monomial form), {d}",
            f"sympy Poly.compose (monomial form), {d}",
        )
        calls: list[tuple[str, Callable[[], Any]]] = [
            (ours, lambda C=C, c=c: C.compose(c)),
            (flint_name, lambda pc=pc, pi=pi: pc(pi)),
            (sympy_name, lambda sc=sc, si=si: sc.compose(si)),
        ]
        t, (R, RP, RS) = _by_name(time_interleaved(calls, repeat, clear_sympy=True))
        _check(f"the composition ({d})", _curve_poly(R.points) == RP and _sympy_poly1(RP) == RS)
        timings += [t[name] for name, _fn in calls]
        key = f"sympy_poly / symgeom ({d})"
        ratios[key] = t[sympy_name].median_ms / t[ours].median_ms
        ratios[f"symgeom / fmpq_poly ({d})"] = t[ours].median_ms / t[flint_name].median_ms
        goals[f"{key} >= 1"] = goal(ratios[key], ">=", 1, of=key)
    return CaseResult(
        "composition",
        "composition C(c(t)) of random rational Bezier curves: "
        + ", ".join(f"degree {a} of degree {b} (result degree {a * b})" for a, b in degrees),
        timings,
        ratios,
        goals,
        [
            "sympy's univariate Poly over QQ delegates composition to FLINT when its ground types "
            "are flint (sympy >= 1.13 with python-flint installed), so its ratio is close to FLINT's"
        ],
    )


__all__ = [
    "bench_composition",
    "bench_curve_product",
    "bench_derivative",
    "bench_product",
    "bench_product_32",
    "curve_product",
    "power_from_bernstein",
    "power_from_bernstein_net",
    "surface_product",
]
