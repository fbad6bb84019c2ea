"""Elber 1992, chapter 2: the symbolic operators on Bezier and B-spline curves and surfaces, and the
subdivision algorithms for zero sets and contours.

Every identity is checked twice: by exact polynomial expansion in sympy (independent of symgeom's FLINT
representation) for all small degrees, and through symgeom's public API on random rational data. The misprints
are those of ../shared/research/elber.md, sec. 10, re-derived here.
"""

from __future__ import annotations

from math import comb

import sympy as sp
from flint import fmpq

from derivations import ELBER
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface, KnotVector, product_knots
from symgeom.errors import VerificationError
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note

t, u, v = sp.symbols("t u v")


def B(i: int, n: int, x=t):
    """Bernstein basis polynomial (sympy), 0 outside 0 <= i <= n."""
    if i < 0 or i > n:
        return sp.Integer(0)
    return sp.binomial(n, i) * x**i * (1 - x) ** (n - i)


def is_zero_poly(e) -> bool:
    return sp.expand(e) == 0


def unit_curve(i: int, n: int) -> BezierCurve:
    return BezierCurve([[1 if j == i else 0] for j in range(n + 1)])


# ------------------------------------------------------------------------------------------------------------
# 2.1.1 derivatives
# ------------------------------------------------------------------------------------------------------------


@result(
    "elber1992.eq2.1",
    method="identity",
    title="Derivative of a Bernstein basis function",
    source=f"{ELBER}, sec. 2.1.1, eq. (2.1)",
    printed=r"B_i^{n(1)}(t) = \binom{i}{n} i t^{i-1}(1-t)^{n-i} - \binom{i}{n}(n-i) t^i(1-t)^{n-i-1} = ... "
    r"= n(\binom{i-1}{n-1} t^{i-1}(1-t)^{n-i} - \binom{i}{n-1} t^i(1-t)^{n-i-1}) = n(B_{i-1}^{n-1}(t) - B_i^{n-1}(t))",
)
def eq2_1():
    bad = 0
    identities = 0
    for n in range(1, 13):
        for i in range(n + 1):
            d = sp.diff(B(i, n), t)
            printed_first = sp.binomial(i, n) * i * t ** (i - 1) * (1 - t) ** (n - i) - sp.binomial(i, n) * (
                n - i
            ) * t**i * (1 - t) ** (n - i - 1)
            corrected_first = sp.binomial(n, i) * i * t ** (i - 1) * (1 - t) ** (n - i) - sp.binomial(n, i) * (
                n - i
            ) * t**i * (1 - t) ** (n - i - 1)
            final = n * (B(i - 1, n - 1) - B(i, n - 1))
            check(is_zero_poly(corrected_first - d), f"corrected first line fails for n={n}, i={i}")
            check(is_zero_poly(final - d), f"final form n(B_(i-1)^(n-1) - B_i^(n-1)) fails for n={n}, i={i}")
            if not is_zero_poly(printed_first - d):
                bad += 1
            identities += 1
            # through the API: the derivative of the unit curve e_i has coefficients n(e_{i-1} - e_i)
            D = unit_curve(i, n).derivative()
            expect = [n * ((1 if j == i - 1 else 0) - (1 if j == i else 0)) for j in range(n)]
            check([p[0] for p in D.points] == expect, f"API derivative of B_{i}^{n} has wrong coefficients")
    check(bad > 0, "the printed (upside-down) binomials unexpectedly give the right derivative")
    return Erratum(
        wrong=r"every binomial of (2.1) is upside down: \binom{i}{n}, \binom{i-1}{n-1}, \binom{i}{n-1}",
        corrected=r"\binom{n}{i}, \binom{n-1}{i-1}, \binom{n-1}{i}; the final form n(B_{i-1}^{n-1} - B_i^{n-1}) "
        r"(with B_{-1}^{n-1} = B_n^{n-1} = 0) is right",
        evidence=f"exact sympy expansion for all 0 <= i <= n <= 12 ({identities} identities): corrected lines and "
        f"final form equal dB_i^n/dt; the printed first line is wrong in {bad} of them (every i < n); "
        "symgeom's derivative of each unit curve e_i has coefficients n(e_(i-1) - e_i)",
        kind="extraction",
    )


@result(
    "elber1992.eq2.2",
    method="identity",
    title="Derivative of a Bezier curve",
    source=f"{ELBER}, sec. 2.1.1, eq. (2.2)",
    printed=r"dC(t)/dt = n \sum_{i=0}^{n-1} (P_{i+1} - P_i) B_i^{n-1}",
)
def eq2_2():
    # the identity itself, with symbolic control points, by exact expansion (independent of symgeom)
    for n in range(1, 11):
        P = sp.symbols(f"p0:{n + 1}")
        C = sum(P[i] * B(i, n) for i in range(n + 1))
        D = n * sum((P[i + 1] - P[i]) * B(i, n - 1) for i in range(n))
        check(is_zero_poly(sp.diff(C, t) - D), f"(2.2) is not an identity at degree {n}")
    rs = RationalSource(21)
    count = 0
    for n in range(1, 11):
        P = rs.points(n + 1, 3)
        C = BezierCurve(P)
        D = C.derivative()
        formula = [[n * (P[i + 1][c] - P[i][c]) for c in range(3)] for i in range(n)]
        check(D.points == formula, f"derivative control points differ from (2.2) at degree {n}")
        # independent: differentiate the power form
        mono = C.to_monomial()
        dmono = [[k * col[k] for k in range(1, len(col))] for col in mono]
        check(BezierCurve.from_monomial(dmono, n - 1).equals(D) if n > 1 else True, "power-basis derivative differs")
        count += 1
    return Proved(
        "exact sympy expansion with symbolic control points P_0..P_n for every degree n = 1..10: dC/dt - "
        "n sum (P_(i+1) - P_i) B_i^(n-1) = 0; through the API, for random rational space curves of degrees 1..10 "
        f"({count} curves) symgeom's hodograph equals n(P_(i+1) - P_i) coefficient by coefficient and equals the "
        "derivative taken in the power basis"
    )


@result(
    "elber1992.eq2.3",
    method="identity",
    title="Partial derivative of a tensor-product Bezier surface",
    source=f"{ELBER}, sec. 2.1.1, eq. (2.3)",
    printed=r"\partial S/\partial u = m \sum_{i=0}^{m-1}\sum_{j=0}^n (P_{(i+1)j} - P_{ij}) B_i^{m-1}(u) B_j^n(v)",
)
def eq2_3():
    # (2.3) with a symbolic control net, by exact expansion (independent of symgeom)
    for m, n in [(1, 1), (2, 3), (3, 2), (4, 4), (5, 1)]:
        Ps = [[sp.Symbol(f"p{i}_{j}") for j in range(n + 1)] for i in range(m + 1)]
        Ssym = sum(Ps[i][j] * B(i, m, u) * B(j, n, v) for i in range(m + 1) for j in range(n + 1))
        Dus = m * sum((Ps[i + 1][j] - Ps[i][j]) * B(i, m - 1, u) * B(j, n, v) for i in range(m) for j in range(n + 1))
        check(is_zero_poly(sp.diff(Ssym, u) - Dus), f"(2.3) is not an identity at bidegree {(m, n)}")
    rs = RationalSource(23)
    for m, n in [(1, 1), (2, 3), (3, 2), (4, 4), (5, 1)]:
        net = rs.net(m, n, 3)
        S = BezierSurface(net)
        Du = S.derivative("u")
        formula = [[[m * (net[i + 1][j][c] - net[i][j][c]) for c in range(3)] for j in range(n + 1)] for i in range(m)]
        check(Du.points == formula, f"u-derivative differs from (2.3) at bidegree {(m, n)}")
        Dv = S.derivative("v")
        fv = [[[n * (net[i][j + 1][c] - net[i][j][c]) for c in range(3)] for j in range(n)] for i in range(m + 1)]
        check(Dv.points == fv, f"v-derivative differs at bidegree {(m, n)}")
        # independent check against sympy differentiation at random points
        expr = S.to_sympy()
        for _ in range(3):
            uu, vv = rs.unit(), rs.unit()
            sub = {u: sp.Rational(int(uu.p), int(uu.q)), v: sp.Rational(int(vv.p), int(vv.q))}
            exp_u = [sp.diff(e, u).subs(sub) for e in expr]
            got = Du(uu, vv)
            check(all(sp.Rational(int(g.p), int(g.q)) == e for g, e in zip(got, exp_u)), "value mismatch")
    return Proved(
        "exact sympy expansion with a symbolic control net for bidegrees (1,1), (2,3), (3,2), (4,4), (5,1): (2.3) "
        "is an identity; through the API, for random rational surfaces of the same bidegrees "
        "both partial derivatives equal (2.3) coefficient by coefficient and agree with sympy differentiation at "
        "random rational points"
    )


def _literal_bspline_derivative(C: BSplineCurve):
    """Elber's (2.4) as printed: k (P_{i+1} - P_i) / (t_{i+k} - t_i) with basis on the same knots."""
    k = C.degree
    tt = C.knots.knots
    out = []
    for i in range(len(C.points) - 1):
        den = tt[i + k] - tt[i]
        if den == 0:
            return None, i
        out.append([(y - x) * k / den for x, y in zip(C.points[i], C.points[i + 1])])
    return out, None


@result(
    "elber1992.eq2.4",
    method="sampled",
    title="Derivative of a B-spline (NURBS) curve",
    source=f"{ELBER}, sec. 2.1.1, eq. (2.4)",
    printed=r"dC/dt = k \sum_{i=0}^{n-2} \frac{P_{i+1} - P_i}{t_{i+k} - t_i} B_{i,\tau}^{k-1}(t)   (k is the degree)",
)
def eq2_4():
    # literal form on Bezier knots: division by zero
    bez = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[0], [1], [3], [2]])
    lit, where = _literal_bspline_derivative(bez)
    check(lit is None and where == 0, "the literal (2.4) should divide by t_3 - t_0 = 0 on Bezier knots")
    # on the dossier's cubic with knots [0^4, 1/3, 1/2, 1^4], literal vs corrected vs pieces
    C = BSplineCurve(3, [0, 0, 0, 0, "1/3", "1/2", 1, 1, 1, 1], [[1], [-2], ["1/2"], [3], [0], [2]])
    D = C.derivative()
    lit_pts = []
    tt = C.knots.knots
    for i in range(len(C.points) - 1):
        den = tt[i + 3] - tt[i]
        lit_pts.append(None if den == 0 else (C.points[i + 1][0] - C.points[i][0]) * 3 / den)
    corrected = [p[0] for p in D.points]
    differs = sum(1 for a, b in zip(lit_pts, corrected) if a is None or a != b)
    check(differs > 0, "literal and corrected coefficients agree unexpectedly")
    # the corrected derivative equals the derivative of every Bezier piece (chain rule for the span width)
    rs = RationalSource(24)
    tested = 0
    for knots in (
        [0, 0, 0, 0, "1/3", "1/2", 1, 1, 1, 1],
        [0, 0, 0, "1/4", "1/4", "2/3", 1, 1, 1],
        [0, 0, 0, 0, "1/2", "1/2", "1/2", 1, 1, 1, 1],
        [0, 0, 0, 0, "1/2", "1/2", "1/2", "1/2", 1, 1, 1, 1],
    ):
        kv = KnotVector(knots, 2 if len(knots) == 9 else 3)
        C = BSplineCurve(kv.degree, kv, rs.points(kv.num_points, 2))
        D = C.derivative()
        for (a, b, P), (a2, b2, Q) in zip(C.bezier_pieces(), D.pieces_on(C.knots.breakpoints())):
            check((a, b) == (a2, b2), "piece intervals differ")
            check(P.derivative().scale(1 / (b - a)).equals(Q), f"corrected (2.4) differs on [{a}, {b}]")
        tested += 1
    return Erratum(
        wrong=r"the denominator t_{i+k} - t_i (and the basis on the same knot vector) is off by one index: it "
        r"divides by t_k - t_0 = 0 for every Bezier knot vector",
        corrected=r"dC/dt = k \sum_{i=0}^{n-2} \frac{P_{i+1} - P_i}{t_{i+k+1} - t_{i+1}} B^{k-1}_{i,\tau'}(t), "
        r"\tau' = (t_1, ..., t_{last-1}); terms with t_{i+k+1} = t_{i+1} are absent",
        evidence=f"literal form divides by zero on [0^4, 1^4]; on [0^4, 1/3, 1/2, 1^4] it gives {differs} wrong "
        f"coefficients; the corrected form equals the derivative of every Bezier piece for {tested} random splines "
        "with simple, double, triple and full-multiplicity (C^-1) interior knots; "
        + sampled_note(tested, "random control polygons (one per knot vector)", "1 (linear in the control points)"),
    )


@result(
    "elber1992.eq2.5",
    method="sampled",
    title="Partial derivative of a B-spline surface",
    source=f"{ELBER}, sec. 2.1.1, eq. (2.5)",
    printed=r"\partial S/\partial u = k \sum_{i=0}^{m-1}\sum_{j=0}^n \frac{P_{(i+1)j} - P_{ij}}{t^u_{i+k} - t^u_i} "
    r"B^{k-1}_{i,\tau}(u) B^l_{j,\xi}(v)",
)
def eq2_5():
    rs = RationalSource(25)
    S = BSplineSurface(
        (3, 2),
        ([0, 0, 0, 0, "1/3", "1/2", 1, 1, 1, 1], [0, 0, 0, "1/2", 1, 1, 1]),
        [[[rs.rational()] for _ in range(4)] for _ in range(6)],
    )
    for d in (0, 1):
        D = S.derivative(d)
        for dom, P in S.bezier_patches():
            w = (dom[1] - dom[0]) if d == 0 else (dom[3] - dom[2])
            Q = next(q for e, q in D.patches_on([dom[0], dom[1]], [dom[2], dom[3]]))
            check(P.derivative(d).scale(1 / w).equals(Q), f"corrected (2.5) differs on cell {dom}")
    return Erratum(
        wrong=r"denominator t^u_{i+k} - t^u_i (same index slip as (2.4))",
        corrected=r"t^u_{i+k+1} - t^u_{i+1}, basis B^{k-1} on the u-knots with the first and last dropped",
        evidence="both partial derivatives of a random bicubic-by-quadratic B-spline surface with non-uniform knots "
        "agree with the derivatives of all its Bezier patches (6 cells); "
        + sampled_note(1, "random control net", "1 (linear in the control points)"),
    )


# ------------------------------------------------------------------------------------------------------------
# 2.1.2 sums, degree raising, constants
# ------------------------------------------------------------------------------------------------------------


@result(
    "elber1992.eq2.6",
    method="sampled",
    title="Sum and difference of curves on a common degree and knot vector",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.6)",
    printed=r"C_1 \pm C_2 = \sum_{i=0}^m P_i B^m_{i,\tau}(t) \pm \sum_{i=0}^m Q_i B^m_{i,\tau}(t) "
    r"= \sum_{i=0}^m (P_i \pm Q_i) B^k_{i,\tau}(u)",
)
def eq2_6():
    rs = RationalSource(26)
    checked = 0
    for k1, k2 in [(2, 3), (3, 3), (1, 4)]:
        C1 = BSplineCurve(k1, KnotVector.clamped(k1, [0, "1/3", 1]), rs.points(k1 + 2, 2))
        C2 = BSplineCurve(k2, KnotVector.clamped(k2, [0, "1/2", 1], [2]), rs.points(k2 + 3, 2))
        for sign in (1, -1):
            S = C1 + C2 if sign > 0 else C1 - C2
            for _ in range(4):
                x = rs.unit()
                a, b = C1(x), C2(x)
                check(S(x) == tuple(p + sign * q for p, q in zip(a, b)), "sum differs pointwise")
            for x in ["1/3", "1/2"]:
                a, b = C1(x), C2(x)
                check(S(x) == tuple(p + sign * q for p, q in zip(a, b)), "sum differs at a knot")
            checked += 1
    # Bezier: common degree by elevation, then coefficient sums
    P = BezierCurve(rs.points(3, 2))
    Q = BezierCurve(rs.points(5, 2))
    S = P + Q
    check(
        S.degree == 4 and S.points == [[a + b for a, b in zip(p, q)] for p, q in zip(P.elevate(2).points, Q.points)],
        "Bezier sum is not the sum of control points after elevation",
    )
    return Erratum(
        wrong=r"the last line writes the basis as B^k_{i,\tau}(u) (a different degree symbol and variable)",
        corrected=r"\sum_{i=0}^m (P_i \pm Q_i) B^m_{i,\tau}(t)",
        evidence=f"{checked} sums/differences of random B-spline curves of different degrees and knots (domain map, "
        "degree raising, common refinement) agree with the pointwise sums at random points and at the knots; the "
        "Bezier sum is the coefficient sum after elevation; "
        + sampled_note(6 * checked, "exact evaluations of random curves (4 random parameters and 2 knots per sum)"),
        kind="notation",
    )


@result(
    "elber1992.eq2.7",
    method="sampled",
    title="Sum and difference of surfaces",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.7)",
    printed=r"S_1 \pm S_2 = \sum_{i=0}^k\sum_{j=0}^l (P_{ij} \pm Q_{kl}) B^m_{i,\tau^u}(u) B^n_{j,\tau^v}(v)",
)
def eq2_7():
    rs = RationalSource(27)
    S1 = BezierSurface(rs.net(2, 3, 3))
    S2 = BezierSurface(rs.net(2, 3, 3))
    S = S1 + S2
    check(
        S.points == [[[a + b for a, b in zip(p, q)] for p, q in zip(r1, r2)] for r1, r2 in zip(S1.points, S2.points)],
        "surface sum is not the sum of P_ij and Q_ij",
    )
    # the literal Q_kl (one fixed control point) is a different surface
    k, l = 2, 3
    lit = BezierSurface([[[a + b for a, b in zip(p, S2.points[k][l])] for p in r1] for r1 in S1.points])
    check(not lit.equals(S), "literal Q_kl coincides with the sum")
    B1 = BSplineSurface(
        (2, 1), ([0, 0, 0, "1/2", 1, 1, 1], [0, 0, 1, 1]), [[[rs.rational()] for _ in range(2)] for _ in range(4)]
    )
    B2 = BSplineSurface(
        (1, 2), ([0, 0, "1/3", 1, 1], [0, 0, 0, 1, 1, 1]), [[[rs.rational()] for _ in range(3)] for _ in range(3)]
    )
    Bs = B1 + B2
    for _ in range(5):
        x, y = rs.unit(), rs.unit()
        check(Bs(x, y) == B1(x, y) + B2(x, y), "B-spline surface sum differs pointwise")
    return Erratum(
        wrong=r"the second summand is written Q_{kl} (k, l are the index bounds)",
        corrected=r"(P_{ij} \pm Q_{ij})",
        evidence="the Bezier surface sum is the sum of P_ij and Q_ij; the literal Q_kl gives a different surface; a "
        "sum of B-spline surfaces of different degrees and knots agrees pointwise at random rational points; "
        + sampled_note(5, "random rational points of the B-spline sum (the Bezier sum: one random pair of nets)"),
        kind="thesis",
    )


@result(
    "elber1992.eq2.8",
    method="identity",
    title="Degree raising of a Bernstein basis function",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.8)",
    printed=r"B_i^n(t) = (1-t)B_i^{n+1}(t) + tB_{i+1}^{n+1}(t) = \frac{n-i+1}{n+1}B_i^{n+1}(t) + "
    r"\frac{i+1}{n+1}B_{i+1}^{n+1}(t); a Bezier basis function of degree n may be represented as a convex "
    r"combination of two basis functions of degree n+1",
)
def eq2_8():
    first_false = 0
    total = 0
    for n in range(0, 13):
        for i in range(n + 1):
            lhs = B(i, n)
            first = (1 - t) * B(i, n + 1) + t * B(i + 1, n + 1)
            second = sp.Rational(n - i + 1, n + 1) * B(i, n + 1) + sp.Rational(i + 1, n + 1) * B(i + 1, n + 1)
            check(is_zero_poly(second - lhs), f"second line of (2.8) fails for n={n}, i={i}")
            check(is_zero_poly((1 - t) * B(i, n) + t * B(i, n) - lhs), "trivial split fails")
            if not is_zero_poly(first - lhs):
                first_false += 1
            total += 1
            check(
                sp.Rational(n - i + 1, n + 1) + sp.Rational(i + 1, n + 1) == sp.Rational(n + 2, n + 1),
                "coefficient sum",
            )
            # through the API: elevation of the unit curve e_i
            E = unit_curve(i, n).elevate(1)
            expect = [
                fmpq(n - i + 1, n + 1) if j == i else fmpq(i + 1, n + 1) if j == i + 1 else 0 for j in range(n + 2)
            ]
            check([p[0] for p in E.points] == expect, "API elevation of B_i^n differs from (2.8)")
    check(first_false == total, "the printed first line holds somewhere")
    return Erratum(
        wrong=r"the first line B_i^n = (1-t)B_i^{n+1} + tB_{i+1}^{n+1} is false, and the coefficients "
        r"(n-i+1)/(n+1), (i+1)/(n+1) are not a convex combination: they sum to (n+2)/(n+1); the binomials in the "
        r"derivation above (2.8) are upside down (\binom{i}{n+1}, \binom{i+1}{n+1})",
        corrected=r"B_i^n = (1-t)B_i^n + tB_i^n = \frac{n-i+1}{n+1}B_i^{n+1} + \frac{i+1}{n+1}B_{i+1}^{n+1} "
        r"(the control-point weights of (2.9) are the convex ones)",
        evidence=f"exact expansion for 0 <= i <= n <= 12: the second line holds in all {total} cases, the printed "
        f"first line fails in all {first_false}; symgeom's elevation of each unit curve gives exactly these "
        "coefficients",
        kind="thesis",
    )


@result(
    "elber1992.eq2.9",
    method="identity",
    title="Degree raising of a Bezier curve",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.9)",
    printed=r"C(t) = P_0B_0^{n+1}(t) + \sum_{i=1}^n(\frac{n+1-i}{n+1}P_i + \frac{i}{n+1}P_{i-1})B_i^{n+1}(t) + "
    r"P_nB_{n+1}^{n+1}(t)",
)
def eq2_9():
    # (2.9) with symbolic control points, by exact expansion (independent of symgeom)
    for n in range(0, 11):
        P = sp.symbols(f"p0:{n + 1}")
        inner = [sp.Rational(n + 1 - i, n + 1) * P[i] + sp.Rational(i, n + 1) * P[i - 1] for i in range(1, n + 1)]
        E = [P[0], *inner, P[n]]
        lhs = sum(P[i] * B(i, n) for i in range(n + 1))
        check(is_zero_poly(lhs - sum(E[i] * B(i, n + 1) for i in range(n + 2))), f"(2.9) fails at degree {n}")
    rs = RationalSource(29)
    for n in range(0, 11):
        P = rs.points(n + 1, 3)
        C = BezierCurve(P)
        E = C.elevate(1)
        formula = (
            [P[0]]
            + [
                [fmpq(n + 1 - i, n + 1) * P[i][c] + fmpq(i, n + 1) * P[i - 1][c] for c in range(3)]
                for i in range(1, n + 1)
            ]
            + [P[n]]
        )
        check(E.points == formula, f"elevation differs from (2.9) at degree {n}")
        check(E.equals(C), "elevation changed the curve")
        for _ in range(3):
            x = rs.unit()
            check(E(x) == C(x), "elevated curve differs pointwise")
    # rational curves: elevation of the weight points keeps the curve
    R = BezierCurve(rs.weight_points(4, 2), rational=True)
    check(R.elevate(2).equals(R), "rational elevation changed the curve")
    return Proved(
        "exact sympy expansion with symbolic control points for every degree n = 0..10: (2.9) is an identity; "
        "through the API, for random rational space curves of degrees 0..10 the elevated control points are (2.9) "
        "exactly, "
        "their weights (n+1-i)/(n+1) + i/(n+1) = 1 are convex, and the curve is unchanged (exactly, and at random "
        "points); also for a rational curve (weight points)"
    )


@result(
    "elber1992.eq2.10",
    method="identity",
    title="Constant curves and adding a constant",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.10)",
    printed=r"K = K\sum_{i=0}^m B_i^m(t) = \sum_{i=0}^m K B_i^m(t); constant addition adds K to all coefficients",
)
def eq2_10():
    for m in range(0, 21):
        check(is_zero_poly(sum(B(i, m) for i in range(m + 1)) - 1), f"partition of unity fails at degree {m}")
        C = BezierCurve([[1]] * (m + 1))
        check(C.to_monomial()[0][0] == 1 and all(c == 0 for c in C.to_monomial()[0][1:]), "constant curve")
    rs = RationalSource(210)
    C = BezierCurve(rs.points(5, 1))
    K = rs.rational()
    D = C + K
    check(D.points == [[p[0] + K] for p in C.points], "adding K is not adding K to every coefficient")
    S = BezierSurface(rs.net(2, 3, 1))
    check((S - K).points == [[[p[0] - K] for p in r] for r in S.points], "surface constant subtraction")
    Bs = BSplineCurve(2, KnotVector.clamped(2, [0, "1/2", 1]), rs.points(4, 1))
    check((Bs + K).points == [[p[0] + K] for p in Bs.points], "B-spline constant addition")
    return Proved(
        "sum_i B_i^m = 1 by exact expansion for m <= 20; adding a constant K to a Bezier curve, a Bezier surface and a "
        "B-spline curve adds K to every coefficient"
    )


@result(
    "elber1992.eq2.11",
    method="sampled",
    title="Sum of rational curves",
    source=f"{ELBER}, sec. 2.1.2, eq. (2.11)",
    printed=r"C_1 \pm C_2 = \frac{(c_1^x, c_1^y, c_1^z) w_2 \pm (c_2^x, c_2^y, c_2^z) w_1}{w_1 w_2}",
)
def eq2_11():
    rs = RationalSource(211)
    points = 0
    for n1, n2 in [(2, 2), (2, 3), (3, 1)]:
        R1 = BezierCurve(rs.weight_points(n1 + 1, 3), rational=True)
        R2 = BezierCurve(rs.weight_points(n2 + 1, 3), rational=True)
        S = R1 + R2
        check(S.rational and S.degree == n1 + n2, f"rational sum should have degree {n1 + n2}")
        for _ in range(4):
            x = rs.unit()
            check(S(x) == tuple(a + b for a, b in zip(R1(x), R2(x))), "rational sum differs pointwise")
            points += 1
    # same weights: the numerators add, the degree stays
    W = [rs.positive() for _ in range(3)]
    A = BezierCurve([[w, *rs.vector(2)] for w in W], rational=True)
    Bc = BezierCurve([[w, *rs.vector(2)] for w in W], rational=True)
    check((A + Bc).degree == 2, "equal weights should keep the degree")
    return Proved(
        "sums of random rational space curves of degrees (2,2), (2,3), (3,1) equal the pointwise sums exactly at "
        "random rational parameters, with weight w1*w2 (degree n1 + n2); with equal weights the numerators add and "
        "the degree is kept; " + sampled_note(points, "random rational parameters of random rational curves")
    )


# ------------------------------------------------------------------------------------------------------------
# 2.1.3 products
# ------------------------------------------------------------------------------------------------------------


@result(
    "elber1992.eq2.12",
    method="identity",
    title="Product of two Bernstein basis functions",
    source=f"{ELBER}, sec. 2.1.3, eq. (2.12)",
    printed=r"B_i^m(t)B_j^n(t) = \frac{\binom{m}{i}\binom{n}{j}}{\binom{m+n}{i+j}} B_{i+j}^{m+n}(t)",
)
def eq2_12():
    count = 0
    for m in range(0, 9):
        for n in range(0, 9):
            for i in range(m + 1):
                for j in range(n + 1):
                    c = sp.Rational(comb(m, i) * comb(n, j), comb(m + n, i + j))
                    if (m + n) <= 8:
                        check(is_zero_poly(B(i, m) * B(j, n) - c * B(i + j, m + n)), "identity fails")
                    P = unit_curve(i, m) * unit_curve(j, n)
                    exp = [
                        fmpq(comb(m, i) * comb(n, j), comb(m + n, i + j)) if k == i + j else 0 for k in range(m + n + 1)
                    ]
                    check([p[0] for p in P.points] == exp, f"API product of B_{i}^{m} B_{j}^{n}")
                    count += 1
    return Proved(f"exact expansion for m + n <= 8 and symgeom's product of unit curves for m, n <= 8 ({count} pairs)")


@result(
    "elber1992.eq2.13",
    method="identity",
    title="Product of two Bezier curves",
    source=f"{ELBER}, sec. 2.1.3, eq. (2.13)",
    printed=r"C_1C_2 = \sum_{k=0}^{m+n} R_k B_k^{m+n}(t), R_k = \sum_{i=\max(0,k-n)}^{\min(k,m)} P_iQ_{k-i}"
    r"\frac{\binom{m}{i}\binom{n}{k-i}}{\binom{m+n}{k}}",
)
def eq2_13():
    # (2.13) with symbolic control points, by exact expansion (independent of symgeom)
    for m, n in [(1, 1), (2, 5), (6, 3), (10, 10)]:
        P, Q = sp.symbols(f"p0:{m + 1}"), sp.symbols(f"q0:{n + 1}")
        C1 = sum(P[i] * B(i, m) for i in range(m + 1))
        C2 = sum(Q[j] * B(j, n) for j in range(n + 1))
        R = [
            sum(
                P[i] * Q[k - i] * sp.Rational(comb(m, i) * comb(n, k - i), comb(m + n, k))
                for i in range(max(0, k - n), min(k, m) + 1)
            )
            for k in range(m + n + 1)
        ]
        check(is_zero_poly(C1 * C2 - sum(R[k] * B(k, m + n) for k in range(m + n + 1))), f"(2.13) fails at {(m, n)}")
    rs = RationalSource(213)
    for m, n in [(1, 1), (2, 5), (6, 3), (10, 10)]:
        P = [rs.rational() for _ in range(m + 1)]
        Q = [rs.rational() for _ in range(n + 1)]
        R = BezierCurve([[x] for x in P]) * BezierCurve([[x] for x in Q])
        formula = []
        for k in range(m + n + 1):
            acc = fmpq(0)
            for i in range(max(0, k - n), min(k, m) + 1):
                acc += P[i] * Q[k - i] * fmpq(comb(m, i) * comb(n, k - i), comb(m + n, k))
            formula.append(acc)
        check([p[0] for p in R.points] == formula, f"product differs from (2.13) at ({m}, {n})")
        for _ in range(3):
            x = rs.unit()
            check(R(x) == BezierCurve([[y] for y in P])(x) * BezierCurve([[y] for y in Q])(x), "pointwise product")
    # vector products: dot and cross agree pointwise
    A = BezierCurve(rs.points(4, 3))
    Bq = BezierCurve(rs.points(3, 3))
    x = rs.unit()
    a, b = A(x), Bq(x)
    check(A.dot(Bq)(x) == sum(p * q for p, q in zip(a, b)), "dot product")
    check(A.cross(Bq)(x) == (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]), "cross")
    return Proved(
        "exact sympy expansion with symbolic control points P_i, Q_j for degrees (1,1), (2,5), (6,3), (10,10): "
        "C1 C2 - sum R_k B_k^(m+n) = 0; through the API, for the same degrees and random rational control points, "
        "symgeom's product coefficients equal R_k of (2.13) literally and the product equals the pointwise "
        "product; dot and cross products of space curves agree pointwise"
    )


def _surface_product_coefficient(P, Q, m, n, p, q, r, s_, one):
    """R_rs of (2.14) as printed, for nets P (bidegree (m, n)) and Q (bidegree (p, q)); ``one`` a unit scalar."""
    acc = 0 * one
    for i in range(max(0, r - p), min(r, m) + 1):
        for j in range(max(0, s_ - q), min(s_, n) + 1):
            c = comb(m, i) * comb(p, r - i) * comb(n, j) * comb(q, s_ - j)
            acc += P[i][j] * Q[r - i][s_ - j] * one * c / (comb(m + p, r) * comb(n + q, s_))
    return acc


@result(
    "elber1992.eq2.14",
    method="identity",
    title="Product of two tensor-product Bezier surfaces",
    source=f"{ELBER}, sec. 2.1.3, eq. (2.14)",
    printed=r"S_1S_2 = \sum_{r=0}^{m+p}\sum_{s=0}^{n+q} R_{rs} B_{i+k}^{m+p}(u) B_{j+l}^{n+q}(v), "
    r"R_{rs} = \sum_i\sum_j P_{ij}Q_{r-i,s-j}\frac{\binom{m}{i}\binom{p}{r-i}\binom{n}{j}\binom{q}{s-j}}"
    r"{\binom{m+p}{r}\binom{n+q}{s}}",
)
def eq2_14():
    m, n, p, q = 2, 3, 3, 1
    # the corrected form with symbolic nets P, Q, by exact expansion (independent of symgeom)
    Ps = [[sp.Symbol(f"p{i}_{j}") for j in range(n + 1)] for i in range(m + 1)]
    Qs = [[sp.Symbol(f"q{i}_{j}") for j in range(q + 1)] for i in range(p + 1)]
    S1s = sum(Ps[i][j] * B(i, m, u) * B(j, n, v) for i in range(m + 1) for j in range(n + 1))
    S2s = sum(Qs[i][j] * B(i, p, u) * B(j, q, v) for i in range(p + 1) for j in range(q + 1))
    prod = sum(
        _surface_product_coefficient(Ps, Qs, m, n, p, q, r, s_, sp.Integer(1)) * B(r, m + p, u) * B(s_, n + q, v)
        for r in range(m + p + 1)
        for s_ in range(n + q + 1)
    )
    check(is_zero_poly(S1s * S2s - prod), "sum R_rs B_r^(m+p)(u) B_s^(n+q)(v) is not S1 S2")
    rs = RationalSource(214)
    P = [[rs.rational() for _ in range(n + 1)] for _ in range(m + 1)]
    Q = [[rs.rational() for _ in range(q + 1)] for _ in range(p + 1)]
    S = BezierSurface([[[x] for x in r] for r in P]) * BezierSurface([[[x] for x in r] for r in Q])
    for r in range(m + p + 1):
        for s_ in range(n + q + 1):
            acc = fmpq(0)
            for i in range(max(0, r - p), min(r, m) + 1):
                for j in range(max(0, s_ - q), min(s_, n) + 1):
                    acc += (
                        P[i][j]
                        * Q[r - i][s_ - j]
                        * fmpq(
                            comb(m, i) * comb(p, r - i) * comb(n, j) * comb(q, s_ - j), comb(m + p, r) * comb(n + q, s_)
                        )
                    )
            check(S.points[r][s_][0] == acc, f"R_{r}{s_} differs from (2.14)")
    for _ in range(4):
        x, y = rs.unit(), rs.unit()
        S1 = BezierSurface([[[z] for z in r] for r in P])
        S2 = BezierSurface([[[z] for z in r] for r in Q])
        check(S(x, y) == S1(x, y) * S2(x, y), "pointwise product")
    return Erratum(
        wrong=r"the last line writes the basis as B^{m+p}_{i+k}(u) B^{n+q}_{j+l}(v), with summation indices that "
        r"are no longer bound",
        corrected=r"\sum_r\sum_s R_{rs} B^{m+p}_r(u) B^{n+q}_s(v), R_{rs} as printed",
        evidence="exact sympy expansion with symbolic nets of bidegrees (2,3) and (3,1): S1 S2 = sum_r sum_s R_rs "
        "B_r^(m+p)(u) B_s^(n+q)(v) with R_rs as printed; through the API, for random rational nets every R_rs of "
        "symgeom's product equals the printed formula and the product equals the pointwise product at random "
        "rational points",
        kind="thesis",
    )


@result(
    "elber1992.sec2.1.3.knot-rule",
    method="identity",
    title="Knot vector of a B-spline product (Elber's knot rule)",
    source=f"{ELBER}, sec. 2.1.3 (text after (2.14))",
    printed=r"O = O^1 + O^2 - 1; \mathcal{C}^i_j = O^i - \mu^i(\lambda_j) - 1; \mathcal{C}_m = "
    r"\min(\mathcal{C}^1_j, \mathcal{C}^2_k) if \nu^1_j = \nu^2_k; \mu(\lambda_m) = O - \mathcal{C}_m - 1; the "
    r"resulting knot vector is minimal",
)
def knot_rule():
    C1 = BSplineCurve(2, [0, 0, 0, 1, 2, 2, 2], [[1], ["1/2"], [3], [-1]])
    C2 = BSplineCurve(3, [0, 0, 0, 0, 1, 1, "3/2", 2, 2, 2, 2], [[0], [1], [2], [-1], [4], [2], [1]])
    tau = product_knots(C1.knots, C2.knots)
    expect = [0] * 6 + [1] * 4 + [fmpq(3, 2)] * 3 + [2] * 6
    check(list(tau.knots) == expect, f"knot rule gives {tau}")
    P = C1 * C2  # rebuilt from exact piecewise products; the blossom check certifies P lies in S(tau)
    check(len(P.points) == 13, "the product should have 13 control points")
    check(P.continuity_at(1) == 1 and P.continuity_at("3/2") == 2, "continuity of the product")
    # minimality: asking for one more order of continuity at 1 (one copy of 1 less) fails the exact check
    fewer = KnotVector([0] * 6 + [1] * 3 + [fmpq(3, 2)] * 3 + [2] * 6, 5)
    try:
        BSplineCurve.from_bezier_pieces(P.bezier_pieces(), fewer)
        minimal = False
    except VerificationError:
        minimal = True
    check(minimal, "the product unexpectedly fits a smaller knot vector")
    rs = RationalSource(215)
    for x in [rs.unit() * 2 for _ in range(5)]:
        check(P(x) == C1(x) * C2(x), "product differs pointwise")
    # the omitted case: a knot (3/2) present in one factor only takes that factor's continuity
    return Erratum(
        wrong=r"the rule defines \mathcal{C}_m only 'if \nu^1_j = \nu^2_k': a knot value present in only one factor "
        r"gets no continuity",
        corrected=r"for a value that is a knot of one factor only, \mathcal{C}_m is that factor's continuity (the "
        r"other factor is C^\infty there); then \mu = O - \mathcal{C}_m - 1",
        evidence="quadratic [0^3,1,2^3] times cubic [0^4,1,1,3/2,2^4]: order 6, knots [0^6,1^4,(3/2)^3,2^6], 13 "
        "control points; the product rebuilt from exact Bezier piece products by dual functionals is certified to "
        "lie in S(tau) (every control point agrees on every span of its support), is exactly C^1 at 1 and C^2 at "
        "3/2, and does not fit a knot vector with one copy of 1 fewer (minimality)",
        kind="thesis",
    )


@result(
    "elber1992.sec2.1.3.interpolation",
    method="identity",
    title="B-spline product coefficients by interpolation at the node values",
    source=f"{ELBER}, sec. 2.1.3 (text after (2.14))",
    printed=r"One can find the unique B-spline curve defined over \tau that interpolates C^1(\xi_i)C^2(\xi_i) for all "
    r"\xi_i, the node values of \tau ... The matrix formed is banded.",
)
def interpolation():
    from flint import fmpq_mat

    C1 = BSplineCurve(2, [0, 0, 0, 1, 2, 2, 2], [[1], ["1/2"], [3], [-1]])
    C2 = BSplineCurve(3, [0, 0, 0, 0, 1, 1, "3/2", 2, 2, 2, 2], [[0], [1], [2], [-1], [4], [2], [1]])
    tau = product_knots(C1.knots, C2.knots)
    xi = tau.greville()
    n = tau.num_points
    rows = []
    for x in xi:
        row = []
        for i in range(n):
            e = BSplineCurve(tau.degree, tau, [[1 if j == i else 0] for j in range(n)])
            row.append(e(x))
        rows.append(row)
    A = fmpq_mat(n, n, [x for r in rows for x in r])
    rhs = fmpq_mat(n, 1, [C1(x) * C2(x) for x in xi])
    sol = A.solve(rhs)
    P = C1 * C2
    check([sol[i, 0] for i in range(n)] == [p[0] for p in P.points], "collocation solution differs from the product")
    band = max(abs(i - j) for i in range(n) for j in range(n) if rows[i][j] != 0)
    check(band < n - 1, "matrix is not banded")
    return Proved(
        f"on the knot rule's vector (13 Greville nodes) the exact collocation system (solved over Q) reproduces the "
        f"coefficients of the product; the matrix has half-bandwidth {band} (degree 5)"
    )


# ------------------------------------------------------------------------------------------------------------
# 2.2 numeric computation
# ------------------------------------------------------------------------------------------------------------


@result(
    "elber1992.eq2.15",
    method="identity",
    title="Contouring plane as a scalar surface numerator",
    source=f"{ELBER}, sec. 2.2.1, eq. (2.15) and Alg. 2.1",
    printed=r"S(u,v) = A x/w + B y/w + C z/w + D = \frac{Ax + By + Cz + Dw}{w}; the zero set is that of the "
    r"numerator",
)
def eq2_15():
    # rational unit sphere by inverse stereographic projection, bidegree (2,2): (1+u^2+v^2; 2u, 2v, u^2+v^2-1)
    sphere = BezierSurface.from_monomial(
        [{(0, 0): 1, (2, 0): 1, (0, 2): 1}, {(1, 0): 2}, {(0, 1): 2}, {(2, 0): 1, (0, 2): 1, (0, 0): -1}],
        (2, 2),
        rational=True,
    )
    rs = RationalSource(215)
    for _ in range(3):
        x, y = rs.unit(), rs.unit()
        X, Y, Z = sphere(x, y)
        check(X * X + Y * Y + Z * Z == 1, "not on the unit sphere")
    c = fmpq(-1, 3)  # plane z = -1/3: u^2 + v^2 = (1 + c)/(1 - c) = 1/2
    # numerator z - c w as a polynomial scalar surface: A=B=0, C=1, D=-c
    mono = sphere.to_monomial()
    num = {}
    for key in set(mono[0]) | set(mono[3]):
        num[key] = mono[3].get(key, 0) - c * mono[0].get(key, 0)
    S = BezierSurface.from_monomial([num], (2, 2))
    expect = BezierSurface.from_monomial([{(2, 0): 1 - c, (0, 2): 1 - c, (0, 0): -(1 + c)}], (2, 2))
    check(S.equals(expect), "numerator is not (1-c)(u^2+v^2) - (1+c)")
    cont = S.contour(0, "1/64")
    import numpy as np

    r2 = float((1 + c) / (1 - c))
    err = max(float(np.max(np.abs(pl[:, 0] ** 2 + pl[:, 1] ** 2 - r2))) for pl in cont.polylines)
    check(len(cont.polylines) == 1 and err < 1e-12, f"contour off the circle by {err}")
    check(not cont.singular_points, "no singular points expected")
    return Proved(
        "for the rational stereographic unit sphere and the plane z = -1/3, the numerator z - c w is exactly "
        f"(1-c)(u^2+v^2) - (1+c); Alg. 2.1 (with certified simple patches) returns one arc on u^2+v^2 = 1/2 with "
        f"max error {err:.1e} over {len(cont.simple_patches)} simple patches"
    )


def _alg22_literal(coeffs, tol, a=None, b=None, out=None):
    """Alg. 2.2 exactly as printed: length (parametric width) test first, then the sign test."""
    from symgeom.exact.realroots import split_half

    a = fmpq(0) if a is None else a
    b = fmpq(1) if b is None else b
    if out is None:
        out = []
    if b - a < tol:
        out.append((a + b) / 2)
        return out
    if all(x > 0 for x in coeffs) or all(x < 0 for x in coeffs):
        return out
    left, right = split_half(coeffs)
    m = (a + b) / 2
    _alg22_literal(left, tol, a, m, out)
    _alg22_literal(right, tol, m, b, out)
    return out


@result(
    "elber1992.alg2.2",
    method="interval",
    title="Zero set of a scalar curve by subdivision",
    source=f"{ELBER}, sec. 2.2.1, Alg. 2.2",
    printed="zeroSet(C): if length of P < tau return {middle point of P}; else if P control points are all positive "
    "or all negative return {}; else subdivide and recurse",
)
def alg2_2():
    # (t - 1/3)^2 + 1/100 > 0 has no zero, but its Bernstein coefficients change sign
    C = BezierCurve.from_monomial([[fmpq(1, 9) + fmpq(1, 100), fmpq(-2, 3), 1]])
    coeffs = [p[0] for p in C.points]
    check(any(x < 0 for x in coeffs), "the test curve should have mixed coefficients")
    tol = fmpq(1, 3)
    spurious = _alg22_literal(coeffs, tol)
    check(fmpq(1, 8) in spurious, "the literal order should return the mid point of the all-positive piece [0, 1/4]")
    fixed = C.zero_set(tol)
    check(all(not (lo <= fmpq(1, 8) <= hi) for lo, hi in fixed.intervals), "corrected order kept [0, 1/4]")
    fine = C.zero_set(fmpq(1, 64))
    check(not fine.intervals and not fine.exact, "the corrected algorithm reports a zero at tolerance 1/64")
    # the corrected version finds every simple and double root of a product of known roots
    from flint import fmpq_poly

    p = fmpq_poly([fmpq(-1, 5), 1]) * fmpq_poly([fmpq(-2, 3), 1]) ** 2 * fmpq_poly([-1, 0, 2])
    D = BezierCurve.from_monomial([[p[k] for k in range(p.degree() + 1)]])
    zs = D.zero_set(fmpq(1, 1000))
    roots = [fmpq(1, 5), fmpq(2, 3)]
    for r in roots:
        check(any(lo <= r <= hi for lo, hi in zs.intervals) or r in zs.exact, f"root {r} missed")
    check(any(lo * lo < fmpq(1, 2) < hi * hi for lo, hi in zs.intervals), "root 1/sqrt(2) missed")
    exact = D.zeros()
    check([r.multiplicity for r in exact] == [1, 2, 1] and exact[0].value == fmpq(1, 5), "exact isolation")
    return Erratum(
        wrong="the length test comes before the sign test, so a short piece whose coefficients are all positive is "
        "returned as a zero",
        corrected="test the signs first (all > 0 or all < 0: no zero; all >= 0 with zeros only at the ends: exact end "
        "zeros), then the length; symgeom also isolates the roots exactly (Bernstein Descartes rule)",
        evidence=f"(t - 1/3)^2 + 1/100 has no real zero: with tolerance 1/3 the literal order returns "
        f"{len(spurious)} zero(s), among them 1/8 from [0, 1/4] where all coefficients are positive; the corrected "
        "order never returns such a piece and returns nothing at tolerance 1/64; the corrected version brackets "
        "every root of "
        "(t-1/5)(t-2/3)^2(2t^2-1) to 1/1000 and exact isolation finds 1/5, 2/3 (double) and 1/sqrt(2)",
        kind="thesis",
    )


@result(
    "elber1992.eq2.16",
    method="identity",
    title="Solving C(u) = K by a coefficient shift",
    source=f"{ELBER}, sec. 2.2.2, eq. (2.16)",
    printed=r"\hat C(u) = C(u) - K = \sum_{i=0}^m (P_i - K) B_i^k(u)",
)
def eq2_16():
    # the corrected form with symbolic P_i and K, by exact expansion (partition of unity, (2.10))
    K_ = sp.Symbol("K")
    for m in range(0, 11):
        P = sp.symbols(f"p0:{m + 1}")
        C = sum(P[i] * B(i, m) for i in range(m + 1))
        check(is_zero_poly(sum((P[i] - K_) * B(i, m) for i in range(m + 1)) - (C - K_)), f"shift fails at m={m}")
    rs = RationalSource(216)
    C = BezierCurve(rs.points(6, 1))
    K = C("3/7")
    Ch = C - K
    check(Ch.points == [[p[0] - K] for p in C.points], "the shift is not coefficient-wise")
    roots = Ch.zeros()
    check(any(r.is_exact and r.value == fmpq(3, 7) for r in roots), "3/7 not found as a root of C - C(3/7)")
    return Erratum(
        wrong=r"the sums run to m with basis B_i^k (k and m both used for the degree)",
        corrected=r"\sum_{i=0}^m (P_i - K) B_i^m(u)",
        evidence="exact sympy expansion with symbolic P_i and K for m = 0..10: sum (P_i - K) B_i^m = C - K; "
        "through the API, subtracting K = C(3/7) from a random quintic subtracts it from every coefficient, and "
        "exact root isolation of C - K finds 3/7 exactly",
        kind="notation",
    )
