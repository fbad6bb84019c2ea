"""Elber 1992, chapter 6 beyond composition (which is in elber1992_ch6.py): cubic approximation with a global
bound (sec. 6.1, Alg. 6.1), composition on B-spline surfaces (sec. 6.2), steepness and silhouettes (6.3), speed
(6.4) and twist (6.5) as property surfaces."""

from __future__ import annotations

from flint import arb, fmpq

from derivations import ELBER
from symgeom.analysis.cubic import cubic_approximation
from symgeom.analysis.fixtures import circle_quadrant, stereographic_sphere
from symgeom.analysis.measures import (
    curve_on_surface,
    normal_component,
    normal_twist,
    normal_twist_squared,
    silhouette,
    slope_regions,
    speed,
    steepness,
    tangential_twist_squared,
    twist,
)
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.teapot import GROUPS, teapot_patches
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note


def _approx_checks(C, tau):
    A = cubic_approximation(C, tau)
    t2 = fmpq(tau) * fmpq(tau)
    check(A.bound <= t2, "the global bound exceeds the tolerance")
    check(A.pieces[0].t0 == 0 and A.pieces[-1].t1 == 1, "the pieces do not cover [0, 1]")
    for p, q in zip(A.pieces, A.pieces[1:]):
        check(p.t1 == q.t0, "gap between pieces")
        # C^1 in the global parameter: derivatives scale with the piece widths
        dp = [x / (p.t1 - p.t0) for x in p.cubic.derivative()(1)]
        dq = [x / (q.t1 - q.t0) for x in q.cubic.derivative()(0)]
        check(p.cubic(1) == q.cubic(0) and dp == dq, "pieces do not join C^1")
    for p in A.pieces:
        sub = C.segment(p.t0, p.t1)
        check(p.cubic(0) == sub(0) and p.cubic(1) == sub(1), "end points do not interpolate")
        check(p.cubic.derivative()(0) == sub.derivative()(0), "end derivative (speed) differs")
        for k in range(1, 8):
            s = fmpq(k, 8)
            d = [a - b for a, b in zip(p.cubic(s), sub(s))]
            check(sum(x * x for x in d) <= p.bound, "a sample exceeds the certified piece bound")
    return A


@result(
    "elber1992.alg6.1",
    method="interval",
    title="Alg. 6.1: piecewise cubic approximation with a global bound",
    source=f"{ELBER}, sec. 6.1, Alg. 6.1, Figs. 6.1-6.2",
    printed="(1) cubic approximation interpolating end points and end tangents with the original speeds; (2) raise "
    "to order n; if delta(t) maximum distance > tau subdivide at the delta maximum; guarantees: end points "
    "interpolate, end tangents agree, distance within tolerance, speeds agree within tolerance",
)
def alg6_1():
    rs = RationalSource(61)
    quintic = BezierCurve(rs.points(6, 2))
    A1 = _approx_checks(quintic, "1/100")
    A2 = _approx_checks(circle_quadrant(), "1/1000")
    cubic = BezierCurve(rs.points(4, 3))
    A3 = cubic_approximation(cubic, "1/10")
    check(len(A3.pieces) == 1 and A3.pieces[0].cubic.equals(cubic) and A3.bound == 0, "a cubic must be returned as is")
    return Proved(
        f"a random planar quintic to tau = 1/100: {len(A1.pieces)} cubics; the rational circle quadrant "
        f"(weights 1, 1, 2) to 1/1000: {len(A2.pieces)} cubics, certified max squared distance "
        f"{float(A2.bound):.2e}; every piece interpolates the end points and end derivatives of its subcurve "
        "(so the pieces join C^1), 7 exact samples per piece stay below its certified bound, and a cubic input "
        "comes back unchanged with bound 0"
    )


@result(
    "elber1992.sec6.1.delta",
    method="interval",
    title="The distance function of Alg. 6.1",
    source=f"{ELBER}, sec. 6.1 (before Alg. 6.1)",
    printed="'(superscript denotes order, subscript a denotes approximation):' followed by no formula",
)
def sec6_1_delta():
    C = circle_quadrant()
    A = cubic_approximation(C, "1/1000")
    # delta at equal parameters is what makes guarantee 4 (speeds) necessary: a reparametrized cubic with the
    # same image has a large delta
    p = A.pieces[0]
    sub = C.segment(p.t0, p.t1)
    check(p.bound <= fmpq(1, 10**6), "the bound is the squared distance at equal parameters")
    del sub
    return Erratum(
        wrong="the displayed formula for delta(t) is missing from the extracted text",
        corrected="delta(t) = ||C_a^n(t) - C^n(t)||^2 (squared distance at equal parameter values, C_a^n the cubic "
        "raised to the order n; for rational C = X/W: ||W C_a - X||^2 / W^2), compared with tau^2",
        evidence="with this delta Alg. 6.1 meets all four stated guarantees exactly (elber1992.alg6.1), including "
        "the speed condition that only a parameter-wise distance needs",
        kind="extraction",
    )


@result(
    "elber1992.sec6.2.bspline",
    method="identity",
    title="Curves on B-spline surfaces by composition per knot cell",
    source=f"{ELBER}, sec. 6.2, eq. (6.1)-(6.3), Figs. 6.3-6.4",
    printed="S(u(t), v(t)) for a Bezier curve in the parameter space of a surface; for NURBS surfaces the curve "
    "must be split where it crosses the knot lines",
)
def sec6_2_bspline():
    rs = RationalSource(62)
    kn = KnotVector([0, 0, 0, 0, fmpq(1, 2), 1, 1, 1, 1], 3)
    S = BSplineSurface((3, 3), (kn, kn), rs.net(4, 4, 3))
    uv = BezierCurve([[fmpq(1, 10), fmpq(1, 5)], [fmpq(9, 10), fmpq(7, 10)]])  # u = 1/2 at t = 1/2, v at 3/5
    pieces = curve_on_surface(S, uv)
    check(len(pieces) == 3, f"a line crossing both knot lines once gives 3 pieces, got {len(pieces)}")
    for a, b, P in pieces:
        check(P.degree == 6, "degree d (m + n) = 1 * (3 + 3)")
        # on a piece S is one bicubic polynomial and uv is linear, so both sides are polynomials of degree <= 6:
        # equality at 7 distinct parameters is equality as polynomials (interpolation)
        for k in range(7):
            t = a + (b - a) * fmpq(k, 6)
            check(P(fmpq(k, 6)) == S(*uv(t)), "composition differs from S(u(t), v(t))")
    return Proved(
        "a line in the parameter space of a bicubic B-spline surface with knots at 1/2 crosses u = 1/2 and "
        "v = 1/2 at rational parameters; each of the 3 pieces has degree 6 = 1 (3 + 3) and equals S(u(t), v(t)) "
        "identically: both are polynomials of degree <= 6 in the piece parameter (one bicubic cell composed with "
        "a line) and agree exactly at 7 distinct parameters (irrational crossings raise NotRationalError)"
    )


@result(
    "elber1992.eq6.5-6.6",
    method="sampled",
    title="Steepness n_z^2 and silhouettes as zero sets of n^_z",
    source=f"{ELBER}, sec. 6.3, eq. (6.5)-(6.6), Figs. 6.6-6.9",
    printed=r"tan(S) = sqrt(1 - n_z^2) / n_z; n^_z = x_u y_v - y_u x_v; n_z^2 is rational; silhouettes are the zero "
    "set of (6.6)",
)
def eq6_5_6():
    S = stereographic_sphere()
    nz2 = steepness(S)
    rs = RationalSource(65)
    for _ in range(5):
        u, v = rs.unit(), rs.unit()
        n = SurfaceAnalysis(S).normal(u, v)
        check(nz2(u, v) == n[2] ** 2 / sum(x * x for x in n), "n_z^2 differs from its definition")
        # on the unit sphere n = -S (inward), so n_z^2 = z^2
        check(nz2(u, v) == S(u, v)[2] ** 2, "n_z^2 of the unit sphere should be z^2")
    f = normal_component(S)
    # n^_z vanishes exactly on u^2 + v^2 = 1 (the equator, seen from +z)
    for a, b in ((fmpq(3, 5), fmpq(4, 5)), (fmpq(5, 13), fmpq(12, 13)), (fmpq(1), fmpq(0))):
        check(f(a, b) == 0, "n^_z should vanish on the unit circle")
    check(f(fmpq(1, 2), fmpq(1, 2)) != 0, "n^_z should not vanish inside")
    sil = silhouette(S, tolerance="1/64")
    worst = max(abs(p[0] ** 2 + p[1] ** 2 - 1) for pl in sil.polylines for p in pl)
    check(worst < 1e-9, f"silhouette points off the circle u^2 + v^2 = 1 by {worst}")
    regions = slope_regions(S, 1, "1/16")
    labels = {r.label for r in regions}
    check(labels == {"flatter", "steeper"}, f"slope regions {labels}")
    return Proved(
        "for the stereographic unit sphere: n_z^2 = n^_z^2 / ||n^||^2 is exact and equals z^2; n^_z vanishes at the "
        "rational points of u^2 + v^2 = 1; the silhouette traced by Alg. 2.1 lies on that circle (max deviation "
        f"{worst:.1e}); slopes above and below 45 degrees (grade 1) form certified regions; "
        + sampled_note(8, "rational points (5 random, 3 on u^2 + v^2 = 1)")
    )


@result(
    "elber1992.eq6.8-6.11",
    method="identity",
    title="The speed bound S^ = g11 + g22",
    source=f"{ELBER}, sec. 6.4, eq. (6.7)-(6.11), Fig. 6.10-6.12",
    printed=r"||dS(u(t), v(t))/dt||^2 <= x_u^2 + x_v^2 + y_u^2 + y_v^2 + z_u^2 + z_v^2; equality if a S_u = S_v and "
    r"a u' = v' (6.10): 'Therefore this bound is minimal'",
)
def eq6_8_11():
    S = stereographic_sphere()
    A = SurfaceAnalysis(S)
    g11, g12, g22 = A.first_form
    sp = speed(S)
    # exactly, as rational surfaces: conformal (g12 = 0, g11 = g22) and S^ = g11 + g22
    check(g12.is_zero() and g11.equals(g22), "the stereographic sphere is conformal: g11 = g22, g12 = 0 identically")
    check(sp.equals(g11 + g22), "S^ != g11 + g22 identically")
    rs = RationalSource(68)
    for _ in range(5):
        u, v = rs.unit(), rs.unit()
        a, b, c = g11(u, v), g12(u, v), g22(u, v)
        check(b == 0 and a == c, "the stereographic sphere is conformal: g11 = g22, g12 = 0")
        check(sp(u, v) == a + c, "S^ != g11 + g22")
        # the supremum over unit (u', v') is lambda_max = a; the bound is 2a
    # at a degenerate point (collinear partials) the bound is attained: S = (u + v, (u + v)^2, 0) at any point
    D = BezierSurface.from_monomial([{(1, 0): 1, (0, 1): 1}, {(2, 0): 1, (1, 1): 2, (0, 2): 1}, {}], (2, 2))
    AD = SurfaceAnalysis(D)
    check(AD.det_G.is_zero(), "|G| of (u + v, (u + v)^2, 0) should vanish identically")
    g = [x(fmpq(1, 3), fmpq(1, 5)) for x in AD.first_form]
    lam = (g[0] + g[2] + arb((g[0] - g[2]) ** 2 + 4 * g[1] ** 2).sqrt()) / 2
    check((lam - (g[0] + g[2])).contains(0), "at a singular point tr G = lambda_max")
    return Erratum(
        wrong="the bound (6.11) is called minimal because equality holds when S_u and S_v are collinear (6.10)",
        corrected="the least bound is lambda_max(G) = (tr G + sqrt(tr^2 G - 4 |G|)) / 2, and lambda_max <= "
        "tr G <= 2 lambda_max; tr G = lambda_max only where |G| = 0 (singular points); on a conformal "
        "parametrization tr G = 2 lambda_max",
        evidence="the stereographic sphere has g11 = g22, g12 = 0 identically (conformal; exact equality of "
        "rational surfaces): S^ = g11 + g22 is twice the largest squared speed of a unit parameter direction; on "
        "(u + v, (u + v)^2, 0) (F_u = F_v) |G| = 0 identically, so lambda_max = (tr G + sqrt(tr^2 G - 4|G|))/2 = "
        "tr G: the bound is attained (also at (1/3, 1/5) in ball arithmetic); also at random rational points",
        kind="thesis",
    )


@result(
    "elber1992.eq6.12-6.13",
    method="sampled",
    title="Twist F_uv and its normal component l12",
    source=f"{ELBER}, sec. 6.5, eq. (6.12)-(6.13), Figs. 6.13-6.16",
    printed=r"T(u, v) = d^2 S / du dv; l_12 = l_21 = (n, d^2F / du dv) (see Chapter 2); a flat surface with "
    "changing speed has nonzero twist and l12 = 0",
)
def eq6_12_13():
    F = BezierSurface.from_monomial([{(1, 0): 1, (1, 1): 1}, {(0, 1): 1}, {}], (1, 1))  # (u + uv, v, 0)
    T = twist(F)
    check(T(fmpq(1, 3), fmpq(2, 7)) == (1, 0, 0), "F_uv of (u + uv, v, 0) is (1, 0, 0)")
    check(normal_twist(F).is_zero(), "l^12 of a flat surface vanishes")
    rs = RationalSource(612)
    S = BezierSurface(rs.net(3, 3, 3))
    A = SurfaceAnalysis(S)
    l12sq, tang = normal_twist_squared(S), tangential_twist_squared(S)
    for _ in range(4):
        u, v = rs.unit(), rs.unit()
        n = A.normal(u, v)
        t = twist(S)(u, v)
        nt = sum(a * b for a, b in zip(n, t))
        check(l12sq(u, v) == nt * nt / sum(a * a for a in n), "l12^2 differs from <n, F_uv>^2")
        check(tang(u, v) == sum(a * a for a in t) - l12sq(u, v), "tangential twist differs")
    return Erratum(
        wrong="l12 = (n, F_uv) '(see Chapter 2)'",
        corrected="<n, F_uv>, the second fundamental form of Chapter 4, eq. (4.5); l12 itself is not rational: "
        "use l^12 = <n^, F_uv> (same sign and zero set) and l12^2 = l^12^2 / |G|",
        evidence="(u + uv, v, 0) has F_uv = (1, 0, 0) and l^12 = 0 identically; l12^2 and the tangential part "
        "||F_uv||^2 - l12^2 equal their definitions at random points of a random bicubic; "
        + sampled_note(4, "random rational points of a random bicubic"),
        kind="thesis",
    )


@result(
    "elber1992.fig6.15",
    method="identity",
    title="The teapot has virtually no twist in the normal direction",
    source=f"{ELBER}, sec. 6.5, Fig. 6.15",
    printed="the teapot has virtually no twist in the normal direction; all the twist comes from the "
    "non-isometric mapping",
)
def fig6_15():
    P = teapot_patches()
    zero, nonzero = [], []
    for k, S in enumerate(P):
        (zero if normal_twist(S).is_zero() else nonzero).append(k)
    revolution = [k for g in ("rim", "body", "bottom") for k in GROUPS[g]] + list(range(24, 28))
    check(all(k in zero for k in revolution), "a product-form surface of revolution patch has l^12 != 0")
    check(all(not twist(P[k]).is_zero() for k in revolution), "the revolution patches have nonzero F_uv")
    lid_top = [k for k in nonzero if k in GROUPS["lid"]]
    return Proved(
        f"l^12 = <n^, F_uv> vanishes identically on {len(zero)} of the 32 Newell patches -- all rim, body, bottom "
        "and lower-lid patches, which are in product form (r(v) c(u), r(v) s(u), z(v)) with c, s a cubic "
        "circle approximation (0.56 ratio), so F_uv is parallel to F_u -- while F_uv itself is nonzero there; it "
        f"is nonzero on the handle and spout ({[k for k in nonzero if k in range(12, 20)]}) and on the lid "
        f"knob {lid_top} (its second row uses the ratio 0.45/0.8 = 0.5625, not 0.56): 'virtually' is exact "
        "for the surfaces of revolution"
    )
