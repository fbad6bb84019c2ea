"""Elber 1992, sec. 6.2: composition of Bezier curves and surfaces (eq. (6.1)-(6.4), Table 6.1, Fig. 6.5)."""

from __future__ import annotations

import math

import sympy as sp
from flint import fmpq

from derivations import ELBER
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.verify import Proved, RationalSource, check, result, sampled_note

TABLE_6_1 = [  # (surface orders, curve order, composed curve order) as printed
    ((3, 3), 2, 5),
    ((3, 3), 3, 9),
    ((3, 3), 4, 13),
    ((4, 4), 2, 7),
    ((4, 4), 3, 13),
    ((4, 4), 4, 19),
    ((3, 4), 2, 6),
    ((3, 4), 3, 11),
    ((3, 4), 4, 16),
]


@result(
    "elber1992.table6.1",
    method="sampled",
    title="Orders of curve-on-surface compositions",
    source=f"{ELBER}, sec. 6.2, Table 6.1",
    printed="surface orders 3x3 / 4x4 / 3x4, curve orders 2, 3, 4 -> composed orders 5, 9, 13 / 7, 13, 19 / "
    "6, 11, 16 (degree d(m + n) for a degree-d curve on a bidegree-(m, n) surface)",
)
def table6_1():
    rs = RationalSource(61)
    rows = []
    for (ou, ov), oc, expected in TABLE_6_1:
        m, n, d = ou - 1, ov - 1, oc - 1
        S = BezierSurface(rs.net(m, n, 3))
        uv = BezierCurve([[rs.unit(), rs.unit()] for _ in range(d + 1)])
        P = S.compose(uv)
        check(P.degree + 1 == expected, f"order {P.degree + 1} != {expected} for {(ou, ov)}, {oc}")
        x = rs.unit()
        check(P(x) == S(*uv(x)), "composition differs pointwise")
        # rational surface and rational curve (common weight): the order does not change
        Sr = BezierSurface(
            [[[rs.positive(), *rs.vector(3)] for _ in range(n + 1)] for _ in range(m + 1)], rational=True
        )
        uvr = BezierCurve(
            [[w, w * rs.unit(), w * rs.unit()] for w in (rs.positive() for _ in range(d + 1))], rational=True
        )
        for Ss, cc in ((Sr, uv), (S, uvr), (Sr, uvr)):
            Pr = Ss.compose(cc)
            check(Pr.degree + 1 == expected, "order changed for a rational composition")
            check(Pr(x) == Ss(*cc(x)), "rational composition differs pointwise")
        rows.append(f"{ou}x{ov}/{oc}->{expected}")
    return Proved(
        "all nine rows reproduced by composing random rational surfaces with random curves ("
        + ", ".join(rows)
        + "); the same orders for rational surfaces, rational curves and both, each composition "
        "equal to the pointwise composition at a random rational parameter; "
        + sampled_note(4 * len(rows), "compositions of random surfaces and curves, each at one random parameter")
    )


@result(
    "elber1992.eq6.1-6.3",
    method="sampled",
    title="Curve on surface composition, polynomial and rational",
    source=f"{ELBER}, sec. 6.2, eq. (6.1)-(6.3)",
    printed=r"S(u(t),v(t)) = \sum_i (\sum_j P_{ij} B_j^m(v(t))) B_i^n(u(t)); B_i^n(c(t)) = \binom{n}{i}(1.0-c(t))^{n-i}"
    r"c(t)^i; for a rational curve B_i^n(c/w) = \binom{n}{i}(w-c)^{n-i}c^i / w^n, and the w^n cancels when S is "
    r"rational; a polynomial surface with a rational curve gives a rational curve",
)
def eq6_1_3():
    rs = RationalSource(63)
    S = BezierSurface(rs.net(2, 3, 3))
    c = BezierCurve([[w, w * rs.unit(), w * rs.unit()] for w in (rs.positive() for _ in range(3))], rational=True)
    P = S.compose(c)
    check(P.rational, "polynomial surface with a rational curve should give a rational curve")
    for _ in range(4):
        x = rs.unit()
        check(P(x) == S(*c(x)), "composition differs pointwise")
    # (6.2) through the API: B_i^n(c(t)) as a composition of the unit curve with a scalar curve
    cc = BezierCurve([[rs.unit()] for _ in range(4)])
    for n in range(1, 6):
        for i in range(n + 1):
            Bi = BezierCurve([[1 if j == i else 0] for j in range(n + 1)])
            comp = Bi.compose(cc)
            one = BezierCurve([[1]])
            lit = (one - cc).power(n - i) * cc.power(i) * fmpq(math.comb(n, i))
            check(comp.equals(lit), f"B_{i}^{n}(c(t)) differs from (6.2)")
    return Proved(
        "a quadratic-by-cubic surface composed with a rational quadratic curve is rational and equal to the "
        "pointwise composition; B_i^n(c(t)) = binom(n,i)(1 - c)^(n-i) c^i (6.2, with the exact 1) for n <= 5 "
        "through symgeom's composition, products and powers (exact equality for one random cubic c); "
        + sampled_note(5, "random instances (4 parameters of one random composition, one random inner curve c)")
    )


@result(
    "elber1992.eq6.4",
    method="identity",
    title="Reparametrization by composition (Fig. 6.5)",
    source=f"{ELBER}, sec. 6.2, eq. (6.4), Fig. 6.5",
    printed=r"C(c(t)) = \sum_i P_i B_i^n(c(t)); a rational arc reparametrized with c(t) = t^2 and c(t) = t^4",
)
def eq6_4():
    arc = BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)  # quarter circle, exact weights (1,1,2)
    t2 = BezierCurve([[0], [0], [1]])
    t4 = BezierCurve([[0], [0], [0], [0], [1]])
    A2, A4 = arc.compose(t2), arc.compose(t4)
    check(A2.degree == 4 and A4.degree == 8, "degrees should become 4 and 8")
    # identities of rational functions (sympy, independent of symgeom's representation)
    x = sp.Symbol("t")
    C = arc.to_sympy(x)
    for A, k in ((A2, 2), (A4, 4)):
        got = A.to_sympy(x)
        check(all(sp.cancel(g - c.subs(x, x**k)) == 0 for g, c in zip(got, C)), f"C(t^{k}) differs identically")
        check(sp.cancel(got[0] ** 2 + got[1] ** 2 - 1) == 0, f"C(t^{k}) is not on the unit circle identically")
    rs = RationalSource(64)
    for _ in range(4):
        x = rs.unit()
        check(A2(x) == arc(x * x) and A4(x) == arc(x**4), "reparametrized arc differs")
        X, Y = A4(x)
        check(X * X + Y * Y == 1, "reparametrized arc left the circle")
    return Proved(
        "the rational quarter circle (weights 1, 1, 2) composed with t^2 and t^4 has degree 4 and 8; as rational "
        "functions (sympy.cancel) the compositions equal C(t^2), C(t^4) and satisfy x^2 + y^2 = 1 identically; "
        "also exactly at random rational t"
    )
