"""Elber 1992, chapter 4: second-order surface analysis -- fundamental forms, K, H, the trichotomy and the
curvature bounds psi, phi, xi (sec. 4.1-4.3).

Identities are proved by exact equality of Bezier surfaces (symgeom's FLINT representation) and cross-checked
against the quotient-rule definitions at random rational points; sympy proves the symbolic ones ((4.7)).
"""

from __future__ import annotations

import sympy as sp
from flint import arb, ctx, fmpq

from derivations import ELBER
from symgeom.analysis.fixtures import monomial_surface, stereographic_sphere
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.teapot import group_of, oriented_teapot
from symgeom.analysis.trichotomy import trichotomy
from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note


def _direct(S, u, v):
    """g_ij, l^_ij at (u, v) by the definitions (quotient-rule derivatives, cross and dot products)."""
    Su, Sv = S.derivative(0), S.derivative(1)
    a, b = Su(u, v), Sv(u, v)
    n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    F = [Su.derivative(0)(u, v), Su.derivative(1)(u, v), Sv.derivative(1)(u, v)]
    dot = lambda x, y: sum(p * q for p, q in zip(x, y))  # noqa: E731
    return (dot(a, a), dot(a, b), dot(b, b)), tuple(dot(n, f) for f in F), n


def _random_surfaces(rs, rational: bool):
    out = []
    for m, n in ((2, 2), (3, 2), (3, 3)):
        if rational:
            net = [[[rs.positive(), *rs.vector(3)] for _ in range(n + 1)] for _ in range(m + 1)]
            out.append(BezierSurface(net, rational=True))
        else:
            out.append(BezierSurface(rs.net(m, n, 3)))
    return out


@result(
    "elber1992.eq4.1-4.5",
    method="sampled",
    title="Normal, fundamental forms and Lagrange's identity, polynomial and rational",
    source=f"{ELBER}, sec. 4.1, eq. (4.1)-(4.5); elber.md sec. 3.6 (rational formulas)",
    printed=r"\hat n = F_u x F_v; G = (<F_i, F_j>); L = (<n, F_ij>), l^_ij = <n^, F_ij>; ||n^||^2 = |G|",
)
def eq4_1_5():
    rs = RationalSource(41)
    points = 0
    for rational in (False, True):
        for S in _random_surfaces(rs, rational):
            A = SurfaceAnalysis(S)
            for _ in range(3):
                u, v = rs.unit(), rs.unit()
                g, l, n = _direct(S, u, v)
                check(tuple(A.normal(u, v)) == n, "normal differs")
                check(tuple(x(u, v) for x in A.first_form) == g, "first fundamental form differs")
                check(tuple(x(u, v) for x in A.second_form) == l, "l^_ij differs")
                check(A.det_G(u, v) == g[0] * g[2] - g[1] ** 2, "|G| differs")
                points += 1
            if not rational:
                g11, g12, g22 = A.first_form
                check((g11 * g22 - g12 * g12).equals(A.normal_norm_squared), "Lagrange identity fails")
    return Proved(
        f"at {points} random rational points of random polynomial and rational surfaces of bidegrees (2,2), (3,2), "
        "(3,3), symgeom's n^, g_ij, l^_ij, |G| equal the definitions (quotient-rule derivatives); ||n^||^2 = "
        "g11 g22 - g12^2 holds as an exact polynomial identity; for rational F = f/w: n^ = N/w^3 with N = "
        "w (f_u x f_v) + w_u (f_v x f) + w_v (f x f_u), l^_ij = det[H, H_u, H_v, H_ij] / w^4 with the weight "
        "first in H (the dossier's -det has the weight last), g_ij = <w f_i - w_i f, w f_j - w_j f> / w^4; "
        + sampled_note(points, "random rational points of 6 random surfaces")
    )


@result(
    "elber1992.eq4.7",
    method="identity",
    title="The quadratic of the principal curvatures",
    source=f"{ELBER}, sec. 4.1, eq. (4.7)",
    printed=r"|G| \kappa_n^2 + (g_{11} l_{22} + l_{11} g_{22} - 2 g_{12} l_{12}) \kappa_n + |L| = 0",
)
def eq4_7():
    g11, g12, g22, l11, l12, l22, k = sp.symbols("g11 g12 g22 l11 l12 l22 kappa")
    G = sp.Matrix([[g11, g12], [g12, g22]])
    L = sp.Matrix([[l11, l12], [l12, l22]])
    char = sp.expand((L - k * G).det())
    b = g11 * l22 + l11 * g22 - 2 * g12 * l12
    corrected = G.det() * k**2 - b * k + L.det()
    printed = G.det() * k**2 + b * k + L.det()
    check(sp.expand(char - corrected) == 0, "det(L - kG) is not the corrected quadratic")
    check(sp.expand(char - printed) != 0, "the printed sign is unexpectedly right")
    return Erratum(
        wrong="+ (g11 l22 + l11 g22 - 2 g12 l12) kappa_n",
        corrected="- (g11 l22 + l11 g22 - 2 g12 l12) kappa_n: det(L - kappa G) = |G| kappa^2 - b kappa + |L|",
        evidence="sympy expansion of det(L - kappa G) for symbolic g_ij, l_ij",
        kind="thesis",
    )


@result(
    "elber1992.eq4.9",
    method="identity",
    title="Mean curvature",
    source=f"{ELBER}, sec. 4.1, eq. (4.9)",
    printed=r"H = (\kappa^1 + \kappa^2) / 2 = -(g_{11} l_{22} + l_{11} g_{22} - 2 g_{12} l_{12}) / (2 |G|)",
)
def eq4_9():
    # the paraboloid z = u^2 + v^2 at the origin: n = (0, 0, 1), both principal curvatures +2
    S = monomial_surface({(2, 0): 1, (0, 2): 1})
    A = SurfaceAnalysis(S)
    o = fmpq(0)
    g = [x(o, o) for x in A.first_form]
    l = [x(o, o) for x in A.second_form]
    b = g[0] * l[2] + l[0] * g[2] - 2 * g[1] * l[1]
    Gd = g[0] * g[2] - g[1] ** 2
    check(l[0] == 2 and b == 4 and Gd == 1, "unexpected fundamental forms at the origin")
    printed = -b / (2 * Gd)
    corrected = b / (2 * Gd)
    check(corrected == 2 and printed == -2, "H at the origin should be +2")
    # in general: the principal curvatures are the roots of the corrected (4.7), |G| k^2 - b k + |L| = 0, whose
    # half sum is +b / (2 |G|) (Vieta), for symbolic g_ij, l_ij
    g11, g12, g22, l11, l12, l22, kk = sp.symbols("g11 g12 g22 l11 l12 l22 kappa")
    Gs, bs = g11 * g22 - g12**2, g11 * l22 + l11 * g22 - 2 * g12 * l12
    k1, k2 = sp.solve(Gs * kk**2 - bs * kk + (l11 * l22 - l12**2), kk)
    check(sp.cancel((k1 + k2) / 2 - bs / (2 * Gs)) == 0, "H is not +b / (2 |G|)")
    # with the corrected sign, sign(H) = sign(l^11) = sign(b^) on elliptic points (random checks)
    rs = RationalSource(49)
    for S in _random_surfaces(rs, False):
        A = SurfaceAnalysis(S)
        for _ in range(10):
            u, v = rs.unit(), rs.unit()
            if A.gaussian_numerator(u, v) > 0:
                sb = A.mean_numerator(u, v)
                check((sb > 0) == (A.second_form[0](u, v) > 0), "sign(b^) != sign(l^11) at an elliptic point")
    T = trichotomy(S := monomial_surface({(2, 0): 1, (0, 2): 1}), bounds=False, trimming_curves=False)
    check(T.labels()["concave"] == 1, "the paraboloid should be one concave region")
    del S
    return Erratum(
        wrong="H = -(g11 l22 + l11 g22 - 2 g12 l12) / (2 |G|)",
        corrected="H = +(g11 l22 + l11 g22 - 2 g12 l12) / (2 |G|) (= b^ / (2 |G|^(3/2)) with l^_ij); the sign "
        "follows the corrected (4.7)",
        evidence="z = u^2 + v^2 at the origin: both principal curvatures are +2 (l11 = l22 = 2, G = I), the "
        "printed formula gives H = -2; for symbolic g_ij, l_ij the half sum of the roots of the corrected (4.7) "
        "(sympy.solve, then cancel) is +b/(2|G|) exactly; with the corrected sign sign(H) = sign(b^) = sign(l^11) "
        "at random elliptic points, so classifying convex/concave by the printed H would swap them",
        kind="thesis",
    )


@result(
    "elber1992.sec4.1.intrinsic",
    method="identity",
    title="'The normal curvature is an intrinsic property'",
    source=f"{ELBER}, sec. 4.1 (after (4.6))",
    printed="the normal curvature is an intrinsic property [48, 63]",
)
def sec4_1_intrinsic():
    # the plane (u + u^3/3, v, 0) and the cylinder over the PH cubic (u - u^3/3, u^2, v) are isometric:
    # both have G = diag((1 + u^2)^2, 1); the normal curvature along u differs
    P = BezierSurface.from_monomial([{(1, 0): 1, (3, 0): fmpq(1, 3)}, {(0, 1): 1}, {}], (3, 1))
    Z = BezierSurface.from_monomial([{(1, 0): 1, (3, 0): fmpq(-1, 3)}, {(2, 0): 1}, {(0, 1): 1}], (3, 1))
    AP, AZ = SurfaceAnalysis(P), SurfaceAnalysis(Z)
    for a, b in zip(AP.first_form, AZ.first_form):
        check(a.equals(b), "the first fundamental forms differ")
    check(AP.second_form[0].is_zero() and not AZ.second_form[0].is_zero(), "l11 should be 0 only for the plane")
    check(AP.gaussian_numerator.is_zero() and AZ.gaussian_numerator.is_zero(), "both have K = 0")
    return Erratum(
        wrong="the normal curvature is intrinsic",
        corrected="the normal curvature is extrinsic (it depends on L); only K is intrinsic (Theorema Egregium)",
        evidence="the plane (u + u^3/3, v, 0) and the cylinder (u - u^3/3, u^2, v) over the PH cubic have the same "
        "first fundamental form diag((1 + u^2)^2, 1) exactly, K = 0 for both, but l^11 = 0 only for the plane",
        kind="thesis",
    )


@result(
    "elber1992.eq4.8-4.10",
    method="sampled",
    title="Gaussian curvature as an exact rational surface; the trichotomy sign polynomial",
    source=f"{ELBER}, sec. 4.1-4.2.1, eq. (4.8), (4.10)",
    printed=r"K = \kappa^1 \kappa^2 = |L| / |G|; |L| = (l^11 l^22 - l^21 l^12) / ||n^||^2",
)
def eq4_8_10():
    rs = RationalSource(48)
    points = 0
    for rational in (False, True):
        for S in _random_surfaces(rs, rational):
            A = SurfaceAnalysis(S)
            for _ in range(3):
                u, v = rs.unit(), rs.unit()
                g, l, _n = _direct(S, u, v)
                Gd, Ld = g[0] * g[2] - g[1] ** 2, l[0] * l[2] - l[1] ** 2
                check(A.gaussian_curvature(u, v) == Ld / Gd**2, "K differs from |L^| / |G|^2")
                points += 1
    for rho in (1, 3, fmpq(1, 2)):
        A = SurfaceAnalysis(stereographic_sphere(rho))
        K = A.gaussian_curvature
        for _ in range(3):
            u, v = rs.unit(), rs.unit()
            check(K(u, v) == 1 / fmpq(rho) ** 2, f"K of the sphere of radius {rho} is not 1/rho^2")
            check(A.psi(u, v) == 4 / fmpq(rho) ** 2 and A.phi(u, v) == 0, "psi, phi of the sphere")
            check(A.xi(u, v) == 2 / fmpq(rho) ** 2, "xi of the sphere")
            points += 1
    degs = SurfaceAnalysis(stereographic_sphere()).gaussian_numerator.degrees
    return Proved(
        "K = |L^| / |G|^2 (|L| of (4.10) divided by |G|) equals the definition at random points of polynomial and "
        "rational surfaces; for rational F, K = w^4 (D11 D22 - D12^2) / ||N||^4. The stereographic sphere of "
        f"radius rho = 1, 3, 1/2 has K = 1/rho^2, psi = 4/rho^2, phi = 0, xi = 2/rho^2 (its sign polynomial "
        f"D11 D22 - D12^2 has bidegree {degs}, i.e. 8p - 8 for p = 2); "
        + sampled_note(points, "random rational points (of 6 random surfaces and 3 spheres)")
    )


@result(
    "elber1992.sec4.2.1.trichotomy",
    method="interval",
    title="Trichotomy: sign of |L^| (saddle or not), sign of l^11 (convex or concave)",
    source=f"{ELBER}, sec. 4.2.1, Definition 4.1, Figs. 4.3-4.7",
    printed="|L| > 0: convex or concave; |L| < 0: saddle; the sign of l11 separates convex from concave; the "
    "saddle region is intrinsic, the convex/concave classification parameterization dependent",
)
def trichotomy_record():
    # z = (u - 1/3)^3 + (v - 1/2)^3: l^11 = 6 (u - 1/3), l^22 = 6 (v - 1/2), l^12 = 0: four regions meeting at
    # (1/3, 1/2) (like Fig. 4.7): concave (u > 1/3, v > 1/2), convex (u < 1/3, v < 1/2), saddle otherwise
    f = {(3, 0): 1, (2, 0): -1, (1, 0): fmpq(1, 3), (0, 3): 1, (0, 2): fmpq(-3, 2), (0, 1): fmpq(3, 4)}
    S = monomial_surface(f, (3, 3))
    T = trichotomy(S, "1/64")
    counts = T.labels()
    check(counts == {"convex": 1, "concave": 1, "saddle": 2, "flat": 0}, f"regions {counts}")
    third, half = fmpq(1, 3), fmpq(1, 2)
    for c in T.cells:
        if c.label == "boundary":
            continue
        uu = "r" if c.u0 >= third else "l" if c.u1 <= third else None
        vv = "t" if c.v0 >= half else "b" if c.v1 <= half else None
        check(uu is not None and vv is not None, f"a certified cell straddles a region boundary: {c}")
        want = {("r", "t"): "concave", ("l", "b"): "convex"}.get((uu, vv), "saddle")
        check(c.label == want, f"cell {c.u0, c.u1, c.v0, c.v1} is {c.label}, expected {want}")
    # reversing u swaps convex and concave and keeps the saddles (C4.10)
    R = trichotomy(S.segment(0, 1, 0), "1/16", bounds=False, trimming_curves=False)
    check(R.labels() == counts, "reversal changed the region counts")
    check(R.label_at("7/8", "1/8") == "concave", "after reversing u the convex corner must be concave")
    check(R.label_at("1/8", "7/8") == "convex", "after reversing u the concave corner must be convex")
    # the fixtures of elber.md sec. 7.2 (5)
    fixtures = {
        "(u, v, u^2 + v^2)": (monomial_surface({(2, 0): 1, (0, 2): 1}), "concave"),
        "(u, v, uv)": (monomial_surface({(1, 1): 1}), "saddle"),
        "(u, v, (u + v)^2)": (monomial_surface({(2, 0): 1, (1, 1): 2, (0, 2): 1}), "flat"),
        "sphere (n^ inward)": (stereographic_sphere(), "concave"),
    }
    for name, (X, want) in fixtures.items():
        labs = {r.label for r in trichotomy(X, "1/8", bounds=False, trimming_curves=False).regions}
        check(labs == {want}, f"{name}: {labs}")
    return Proved(
        "z = (u - 1/3)^3 + (v - 1/2)^3 splits into exactly one concave, one convex and two saddle regions meeting "
        f"at (1/3, 1/2); all {sum(1 for c in T.cells if c.label != 'boundary')} certified cells lie on the predicted "
        "side of u = 1/3 and v = 1/2 with the predicted label (the boundary band has width 1/64); reversing u "
        "swaps convex and concave; (u, v, u^2 + v^2) is concave (l^11 = 2 > 0 with n^ = (-2u, -2v, 1)), (u, v, uv) "
        "a saddle, (u, v, (u + v)^2) flat, and the stereographic sphere, whose n^ points inward, concave (both "
        "curvatures positive with respect to n^: the convex/concave labels follow the normal's side)"
    )


@result(
    "elber1992.sec4.2.1.developable",
    method="identity",
    title="Developability test: all coefficients of |L^| vanish",
    source=f"{ELBER}, sec. 4.2.1, Fig. 4.9",
    printed="a sufficient condition for a surface to be developable is that its Gaussian curvature is always zero; "
    "compute |L| symbolically and compare all its coefficients with zero",
)
def developable():
    rs = RationalSource(42)
    dev = {
        "bent along u + v: (u, v, (u + v)^2)": monomial_surface({(2, 0): 1, (1, 1): 2, (0, 2): 1}),
        "generalized cylinder C(u) + v a": BezierSurface(
            [[[p[0] + j * 2, p[1] + j * 3, p[2] + j * 5] for j in range(2)] for p in rs.points(4, 3)]
        ),
        "cone over a cubic": BezierSurface([[[fmpq(0), fmpq(0), fmpq(0)], p] for p in rs.points(4, 3)]),
    }
    for name, S in dev.items():
        check(SurfaceAnalysis(S).gaussian_numerator.is_zero(), f"{name}: |L^| is not identically zero")
    non = BezierSurface(rs.net(2, 2, 3))
    check(not SurfaceAnalysis(non).gaussian_numerator.is_zero(), "a random biquadratic is not developable")
    T = trichotomy(dev["cone over a cubic"], "1/4", bounds=False, trimming_curves=False)
    check({r.label for r in T.regions} == {"flat"}, "the cone should be one flat region")
    return Erratum(
        wrong="K = 0 is called a sufficient condition for developability",
        corrected="K = 0 is necessary and sufficient for C^2 regular surfaces; with exact arithmetic 'all "
        "coefficients of |L^| are 0' is an exact test (the Bernstein basis is linearly independent)",
        evidence="|L^| has all coefficients exactly 0 for (u, v, (u + v)^2) (bent along a non-isoparametric "
        "direction), a generalized cylinder and a cone over random cubics, and not for a random biquadratic",
        kind="thesis",
    )


def _principal_curvatures(A, u, v, prec=200):
    """The principal curvatures at (u, v) as 200-bit balls: k = (b^ +- sqrt(b^^2 - 4 |G| |L^|)) / (2 |G|^(3/2)),
    the roots of the corrected (4.7) written with l^_ij = ||n^|| l_ij and ||n^||^2 = |G|."""
    g = [x(u, v) for x in A.first_form]
    l = [x(u, v) for x in A.second_form]
    Gd = g[0] * g[2] - g[1] ** 2
    b = g[0] * l[2] + l[0] * g[2] - 2 * g[1] * l[1]
    Ld = l[0] * l[2] - l[1] ** 2
    old = ctx.prec
    ctx.prec = prec
    try:
        s = arb(b * b - 4 * Gd * Ld).sqrt()
        den = 2 * arb(Gd) * arb(Gd).sqrt()
        return (arb(b) + s) / den, (arb(b) - s) / den
    finally:
        ctx.prec = old


@result(
    "elber1992.eq4.11-4.14",
    method="sampled",
    title="Curvature bound surfaces psi, phi, xi",
    source=f"{ELBER}, sec. 4.2.2, eq. (4.11)-(4.14)",
    printed=r"\psi = (\kappa^1 + \kappa^2)^2 = b^2 / a^2 ...; \phi = (\kappa^1 - \kappa^2)^2 = (b^2 - 4ac)/a^2; "
    r"\xi = (\kappa^1)^2 + (\kappa^2)^2 = (\hat b^2 - 2 |G| ||\hat L||) / (|G|^2 ||\hat n||^2); "
    r"+\sqrt\xi is at most \sqrt 2 greater than the larger magnitude of the principal curvatures",
)
def eq4_11_14():
    rs = RationalSource(411)
    pts = 0
    for rational in (False, True):
        for S in _random_surfaces(rs, rational)[:2]:
            A = SurfaceAnalysis(S)
            K = A.gaussian_curvature
            for _ in range(4):
                u, v = rs.unit(), rs.unit()
                psi, phi, xi = A.psi(u, v), A.phi(u, v), A.xi(u, v)
                check(psi - phi == 4 * K(u, v), "psi - phi != 4K")
                check(xi == (psi + phi) / 2, "xi != (psi + phi)/2")
                k1, k2 = _principal_curvatures(A, u, v)
                kmax2 = max(k1 * k1, k2 * k2)
                check(arb(xi) >= kmax2 * (1 - arb(2) ** -100), "xi < max k^2")
                check(arb(xi) <= 2 * kmax2 * (1 + arb(2) ** -100), "xi > 2 max k^2")
                check(((k1 + k2) ** 2 - arb(psi)).contains(0), "psi != (k1 + k2)^2")
                check(((k1 - k2) ** 2 - arb(phi)).contains(0), "phi != (k1 - k2)^2")
                if K(u, v) > 0:
                    check(arb(psi) <= 4 * kmax2 * (1 + arb(2) ** -100), "psi > 4 max k^2 on an elliptic point")
                elif K(u, v) < 0:
                    check(arb(phi) <= 4 * kmax2 * (1 + arb(2) ** -100), "phi > 4 max k^2 on a saddle point")
                pts += 1
    return Erratum(
        wrong="(4.14) writes |G| ||L^|| (a norm) and says +sqrt(xi) is 'at most sqrt 2 greater' than max |kappa|",
        corrected="xi = (b^^2 - 2 |G| |L^|) / |G|^3 with the determinant |L^| = l^11 l^22 - l^12^2, and "
        "max |kappa| <= sqrt(xi) <= sqrt 2 max |kappa| (a factor, not a difference); likewise max |kappa| <= "
        "sqrt(psi) <= 2 max |kappa| on elliptic and sqrt(phi) in the same range on saddle points",
        evidence=f"at {pts} random rational points of polynomial and rational surfaces: psi - phi = 4K and xi = "
        "(psi + phi)/2 exactly; psi = (k1 + k2)^2, phi = (k1 - k2)^2 and the bounds against the principal "
        "curvatures from the corrected (4.7), certified in 200-bit ball arithmetic; "
        + sampled_note(pts, "random rational points of 4 random surfaces", "not applicable to the inequalities"),
        kind="thesis",
    )


@result(
    "elber1992.sec4.3.degrees",
    method="identity",
    title="Degrees of the property surfaces of a bicubic",
    source=f"{ELBER}, sec. 4.3",
    printed="a second fundamental form determinant property surface for a bicubic B-spline surface has degree 14; "
    "the degree of psi, phi and xi is even higher, degree 30",
)
def degrees():
    rs = RationalSource(43)
    S = BezierSurface(rs.net(3, 3, 3))
    A = SurfaceAnalysis(S)
    L = A.gaussian_numerator
    check(L.degrees == (14, 14), f"rule degree {L.degrees}")
    check(L.reduce_degree().degrees == (13, 13), "the true degree should be 13")
    for name in ("psi", "phi", "xi"):
        X = getattr(A, name)
        check(X.degrees == (30, 30), f"{name} has degree {X.degrees}")
    check(A.mean_numerator.power(2).degrees == (24, 24), "the numerator b^^2 has degree 24")
    # a bicubic B-spline surface with simple knots: |L^| is C^0 at the knots -> 43 x 43 coefficients for 3x3 patches
    ku = KnotVector([0, 0, 0, 0, fmpq(1, 3), fmpq(2, 3), 1, 1, 1, 1], 3)
    B = BSplineSurface((3, 3), (ku, ku), rs.net(5, 5, 3))
    patches = B.bezier_patches()
    Ls = [SurfaceAnalysis(P).gaussian_numerator for _, P in patches]
    # C^0 across the knot lines: the boundary rows agree
    for (d1, _P1), L1 in zip(patches, Ls):
        for (d2, _P2), L2 in zip(patches, Ls):
            if d1[1] == d2[0] and d1[2:] == d2[2:]:
                check(L1.isocurve(0, 1).equals(L2.isocurve(0, 0)), "|L^| jumps across a u knot line")
    ratio = Ls[0].isocurve(0, 1).derivative()
    del ratio
    return Proved(
        "for a random bicubic the product rules give |L^| of degree (14, 14) (true degree 13 after exact degree "
        "reduction), psi, phi, xi of degree (30, 30) over |G|^3 with numerators of degree 24; on a 3 x 3-patch "
        "bicubic B-spline surface |L^| is continuous across the knot lines (C^0: (14*3 + 1)^2 = 1849 coefficients)"
    )


@result(
    "elber1992.fig4.3",
    method="identity",
    title="Lower-order surfaces have discontinuous curvature across knot lines",
    source=f"{ELBER}, sec. 4.2.1, Figs. 4.3, 4.5",
    printed="the biquadratic (Fig. 4.3) is not C^2 across the interior knots, so the trichotomy boundaries are "
    "isoparametric along the knot lines",
)
def fig4_3():
    rs = RationalSource(44)
    ku = KnotVector([0, 0, 0, fmpq(1, 2), 1, 1, 1], 2)
    B = BSplineSurface((2, 2), (ku, ku), rs.net(3, 3, 3))
    patches = dict((d, P) for d, P in B.bezier_patches())
    half = fmpq(1, 2)
    left = SurfaceAnalysis(patches[(0, half, 0, half)]).gaussian_numerator.isocurve(0, 1)
    right = SurfaceAnalysis(patches[(half, 1, 0, half)]).gaussian_numerator.isocurve(0, 0)
    check(not left.equals(right), "|L^| of a C^1 biquadratic should jump across the knot line u = 1/2")
    Sl = patches[(0, half, 0, half)].isocurve(0, 1)
    Sr = patches[(half, 1, 0, half)].isocurve(0, 0)
    check(Sl.equals(Sr), "the surface itself is continuous")
    return Proved(
        "a random C^1 biquadratic B-spline surface (knot 1/2 in each direction): the surface is continuous across "
        "u = 1/2 but the left and right limits of |L^| differ (so the trichotomy regions may change along the "
        "knot line), while for the bicubic (elber1992.sec4.3.degrees) |L^| is continuous"
    )


@result(
    "elber1992.fig4.8",
    method="interval",
    title="The Utah teapot has no concave regions (dichotomy)",
    source=f"{ELBER}, sec. 4.2.1, Fig. 4.8",
    printed="the trichotomy of the Utah teapot degenerates into a dichotomy: the teapot has no concave regions",
)
def fig4_8():
    P, orient = oriented_teapot()
    T = trichotomy(P, "1/32", bounds=False, trimming_curves=False, orientation=orient)
    counts = T.labels()
    check(counts["concave"] == 0, f"concave regions found: {counts}")
    check(counts["convex"] > 0 and counts["saddle"] > 0, f"expected convex and saddle regions: {counts}")
    by_group: dict[str, set] = {}
    for c in T.cells:
        if c.label != "boundary":
            by_group.setdefault(group_of(c.patch), set()).add(c.label)
    areas = T.area_by_label()
    total = sum(areas.values(), fmpq(0))
    return Proved(
        f"all 32 Newell patches (exact rationals, each oriented outward: the data set's F_u x F_v points inward on "
        f"all {sum(1 for o in orient if o < 0)} patches) classified with certified signs at tolerance 1/32: "
        f"{counts['convex']} convex and {counts['saddle']} saddle regions, no concave cell; per part: "
        + ", ".join(f"{g}: {'/'.join(sorted(v))}" for g, v in sorted(by_group.items()))
        + f"; the uncertified boundary band covers {float(areas['boundary'] / total):.1%} of the parameter area"
    )
