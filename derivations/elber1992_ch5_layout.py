"""Elber 1992, sec. 5.3: layout of piecewise ruled approximations -- Lemma 5.1, (5.5), Alg. 5.2, (5.7)/(5.8),
the Greville closed form (claim C5.6), and the errata of the section.

The identities of Lemma 5.1 and (5.8) are proved by sympy on generic functions and vectors, independently of
symgeom's representation; the bound (5.5), Alg. 5.2 and the Greville form through ``symgeom.machining.ruled``
(exact B-spline algebra over Q, plus exact evaluation at rational points).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from flint import fmpq

from derivations import ELBER
from symgeom.bspline import BSplineCurve, BSplineSurface, KnotVector
from symgeom.machining.ruled import (
    best_ruled,
    greville_speeds,
    make_piece,
    ruled_approximation,
    ruled_surface,
    sigma_pieces,
    working_surface,
)
from symgeom.verify import Erratum, Proved, RationalSource, check, result

SOURCE = f"{ELBER}, sec. 5.3"


def _panel() -> BSplineSurface:
    """The bicubic sheet-metal panel of examples/layout-surface.json (200 x 135 x 70 mm)."""
    xi = [Fraction(0), Fraction(1, 6), Fraction(1, 2), Fraction(5, 6), Fraction(1)]
    net = []
    for a in xi:
        row = []
        for b in xi:
            z = 40 * (1 - (2 * a - 1) ** 2) + 30 * b * b + 10 * a * b
            row.append([fmpq(x.numerator, x.denominator) for x in (200 * a, 120 * b + 15 * a * b, z)])
        net.append(row)
    K = KnotVector.clamped(3, [0, fmpq(1, 2), 1])
    return BSplineSurface((3, 3), (K, K), net)


def _cone() -> BSplineSurface:
    """The rational cone frustum piece of examples/layout-cone.json (exact circles, weights 4/5)."""
    arc = [((1, 0), 1), ((1, fmpq(3, 4)), fmpq(4, 5)), ((fmpq(7, 25), fmpq(24, 25)), 1)]
    arc += [((fmpq(-11, 25), fmpq(117, 100)), fmpq(4, 5)), ((fmpq(-527, 625), fmpq(336, 625)), 1)]
    net = [[[w, w * r * x, w * r * y, w * z] for r, z in ((60, 0), (30, 50))] for (x, y), w in arc]
    ku = KnotVector([0, 0, 0, fmpq(1, 2), fmpq(1, 2), 1, 1, 1], 2)
    return BSplineSurface((2, 1), (ku, KnotVector.bezier(1)), net, rational=True)


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _generic_rails():
    u, v = sp.symbols("u v")
    C1 = sp.Matrix([sp.Function(f"f{i}")(u) for i in range(3)])
    C2 = sp.Matrix([sp.Function(f"g{i}")(u) for i in range(3)])
    return u, v, C1, C2


@result(
    "elber1992.lemma5.1",
    method="identity",
    title="Lemma 5.1: a ruled surface is developable iff <n_r, R_uv> == 0; the univariate identity",
    source=f"{SOURCE}, Lemma 5.1, (5.3), (5.4)",
    printed="R(u, v) = C1(u) v + C2(u)(1 - v) regular ruled; R developable iff <n_r, d^2R/dudv> == 0; "
    "|L_R| = -<n_r, R_uv>^2 since R_vv == 0",
)
def lemma5_1():
    u, v, C1, C2 = _generic_rails()
    R = C1 * (1 - v) + C2 * v
    Ru, Rv = R.diff(u), R.diff(v)
    Ruv, Ruu, Rvv = Ru.diff(v), Ru.diff(u), Rv.diff(v)
    n = Ru.cross(Rv)
    sigma = sp.expand(n.dot(Ruv))
    d1 = C1.diff(u)
    det = sp.Matrix.hstack(d1, C2 - C1, C2.diff(u) - d1).det()
    check(sp.expand(sigma - det) == 0, "sigma^ != det(C1', C2 - C1, C2' - C1')")
    check(sp.diff(sigma, v) == 0, "sigma^ depends on v")
    check(Rvv == sp.zeros(3, 1), "R_vv is not zero")
    L = sp.expand(n.dot(Ruu) * n.dot(Rvv) - n.dot(Ruv) ** 2)
    check(sp.expand(L + sigma**2) == 0, "|L^| != -sigma^2")
    # through symgeom: the exact cone piece is developable, the sheet panel's ruled pieces are not, and the
    # polynomial sigma^ of generic cubic rails has true degree 3p - 3 (claim C5.4)
    cone = make_piece(working_surface(_cone()))
    check(cone.developable and cone.sigma_degree == -1, "the rational cone piece is not developable")
    panel = make_piece(working_surface(_panel()))
    check(not panel.developable, "the doubly curved panel's ruled surface is developable")
    rs = RationalSource(51)
    K = KnotVector.bezier(3)
    A = BSplineCurve(3, K, [[rs.rational() for _ in range(3)] for _ in range(4)])
    B = BSplineCurve(3, K, [[rs.rational() for _ in range(3)] for _ in range(4)])
    (s,) = sigma_pieces(A, B)
    check(s.degree() == 6, f"sigma^ of generic cubic rails has degree {s.degree()}, expected 3p - 3 = 6")
    return Proved(
        "sympy, rails C1, C2 arbitrary functions of u: with R = C1 (1 - v) + C2 v and n^ = R_u x R_v, "
        "<n^, R_uv> - det(C1', C2 - C1, C2' - C1') expands to 0 (so it does not depend on v), R_vv = 0 and "
        "l^11 l^22 - l^12^2 + sigma^2 expands to 0, which is (5.4); K = |L|/|G| with |G| != 0 gives the lemma. "
        "symgeom.machining.ruled: the rational cone frustum piece (exact circles) has det(H1, H2, H1', H2') == 0, "
        "the panel's ruled surface does not; generic cubic rails give sigma^ of degree 6 = 3p - 3 (rule 3p - 2)"
    )


@result(
    "elber1992.lemma5.1.sigma",
    method="identity",
    title="Lemma 5.1: sigma as a scalar Bezier/NURBS surface needs the polynomial normal",
    source=f"{SOURCE}, text after Lemma 5.1",
    printed="symbolically compute sigma(u, v) = <n_r, R_uv> (represent the scalar surface sigma(u, v) as a Bezier "
    "or NURBs scalar surface) and make sure all its coefficients are zero within a prescribed tolerance",
)
def lemma5_1_sigma():
    u, v = sp.symbols("u v")
    R = sp.Matrix([u, v, u * v])  # a hyperbolic paraboloid, ruled both ways
    n = R.diff(u).cross(R.diff(v))
    G = sp.expand(n.dot(n))
    _c, factors = sp.Poly(G, u, v).sqf_list()
    check(any(m % 2 == 1 for _f, m in factors), "|G| is a square")
    sigma_hat = sp.expand(n.dot(R.diff(u).diff(v)))
    check(sigma_hat == 1, f"sigma^ = {sigma_hat}")
    return Erratum(
        wrong="sigma = <n_r, R_uv> with the unit normal n_r is a scalar Bezier or NURBS surface",
        corrected="sigma = sigma^ / ||n^|| is not rational; use sigma^ = <R_u x R_v, R_uv> (same zero set), which "
        "for R = C1 (1 - v) + C2 v is the univariate det(C1', C2 - C1, C2' - C1') (elber1992.lemma5.1); it is "
        "tested for being identically zero exactly, no tolerance needed over Q",
        evidence=f"R = (u, v, uv): ||n^||^2 = {G} is square-free, so sigma = 1/sqrt({G}) is not rational, while "
        "sigma^ = 1",
        kind="thesis",
    )


@result(
    "elber1992.lemma5.1.orientation",
    method="identity",
    title="Lemma 5.1: the parameter orientation of R conflicts with sec. 5.3.1",
    source=f"{SOURCE}, Lemma 5.1 and sec. 5.3.1",
    printed="Lemma 5.1: R(u, v) = C1(u) v + C2(u)(1 - v); sec. 5.3.1: C1(u) = S(u, Vmin), C2(u) = S(u, Vmax)",
)
def lemma5_1_orientation():
    u, v, C1, C2 = _generic_rails()
    R = C1 * v + C2 * (1 - v)
    check(R.subs(v, 0) == C2 and R.subs(v, 1) == C1, "the printed R does not put C1 at v = 1")
    Rc = C1 * (1 - v) + C2 * v
    s_printed = sp.expand(R.diff(u).cross(R.diff(v)).dot(R.diff(u).diff(v)))
    s_fixed = sp.expand(Rc.diff(u).cross(Rc.diff(v)).dot(Rc.diff(u).diff(v)))
    check(sp.expand(s_printed - s_fixed) == 0, "the two orientations should give the same sigma^")
    return Erratum(
        wrong="R = C1 v + C2 (1 - v) puts C1 = S(u, Vmin) at v = 1",
        corrected="R = C1 (1 - v^) + C2 v^ with v^ = (v - Vmin) / (Vmax - Vmin), so that R agrees with S on both "
        "boundaries with the same parameter; the developability test is unchanged (reversing v negates R_v and "
        "R_uv, so sigma^ = <R_u x R_v, R_uv> is the same)",
        evidence="sympy: the printed R gives C2 at v = 0 and C1 at v = 1; sigma^ of the two orientations expand to "
        "the same polynomial",
        kind="notation",
    )


@result(
    "elber1992.eq5.5",
    method="identity",
    title="(5.5): ||S - R^|| <= max ||P_ij - Q_ij||, zero when S is ruled",
    source=f"{SOURCE}, (5.5)",
    printed="||S(u, v) - R^(u, v)|| = ||sum_i sum_j (P_ij - Q_ij) B_i(u) B_j(v)|| <= max(||P_ij - Q_ij||, "
    "for all i, j), because the B-spline basis functions are nonnegative and sum to one",
)
def eq5_5():
    S = working_surface(_panel())
    R, b2, _label = best_ruled(S, "greville")
    D = S - R
    check(
        all(
            d == [p - q for p, q in zip(ps, qs)]
            for dr, pr, qr in zip(D.points, S.points, R.points)
            for d, ps, qs in zip(dr, pr, qr)
        ),
        "S - R^ (B-spline algebra) does not have the control net P - Q",
    )
    check(b2 == max(_dot(d, d) for row in D.points for d in row), "the bound is not max ||P_ij - Q_ij||^2")
    rs = RationalSource(55)
    worst = fmpq(0)
    for _ in range(60):
        u, v = rs.unit(), rs.unit()
        d = [a - b for a, b in zip(S(u, v), R(u, v))]
        worst = max(worst, _dot(d, d))
    check(worst <= b2, "a sampled point violates (5.5)")
    check(best_ruled(working_surface(_cone()), "greville")[1] == 0, "the bound of a ruled surface is not 0")
    return Proved(
        f"on the bicubic panel (Greville speeds): S - R^ computed by symgeom's B-spline algebra has exactly the "
        f"control net P - Q, whose largest squared norm is the bound {float(b2):.4f} (= ({float(b2) ** 0.5:.4f} "
        f"mm)^2, exact fmpq); convex hull: the largest ||S - R^||^2 at 60 random rational points is "
        f"{float(worst):.4f}; a ruled S (the rational cone piece, common denominator) has bound exactly 0 (C5.5)"
    )


@result(
    "elber1992.eq5.5.indices",
    method="identity",
    title="(5.5): the shared boundary rows are indexed by the ruled (v) index",
    source=f"{SOURCE}, text after (5.5)",
    printed="the first row of S control mesh is the same as the first row of R^ control mesh, that is P_0j = Q_0j "
    "for all j; ... P_mj = Q_mj for all j",
)
def eq5_5_indices():
    S = working_surface(_panel())
    R, _b2, _l = best_ruled(S, "greville")
    P, Q = S.points, R.points
    check(all(P[i][0] == Q[i][0] and P[i][-1] == Q[i][-1] for i in range(len(P))), "P_i0 != Q_i0")
    check(any(P[0][j] != Q[0][j] for j in range(len(P[0]))), "P_0j == Q_0j for every j")
    return Erratum(
        wrong="P_0j = Q_0j and P_mj = Q_mj (first index shared), while in the sum of (5.5) the first index i pairs "
        "with B_i(u)",
        corrected="P_i0 = Q_i0 and P_in = Q_in for all i (the boundary rows along the rails, j the ruled v index); "
        "the column P_.j of Fig. 5.9 is then P_k. (fixed u index k, running in v)",
        evidence="on the panel's ruled surface R^: P_i0 = Q_i0 and P_in = Q_in for every i, exactly; P_0j != Q_0j "
        "for interior j",
        kind="notation",
    )


@result(
    "elber1992.greville",
    method="identity",
    title="Claim C5.6: Q_ij = (1 - xi^_j) A_i + xi^_j B_i reproduces the ruled surface R exactly",
    source=f"{SOURCE}.1 (R^ is R degree raised and refined in v)",
    printed="R^(u, v) can be obtained from R(u, v) via appropriate degree raising and refinement in the linear "
    "(ruled) direction, v",
)
def greville():
    rs = RationalSource(56)
    kv = KnotVector([0, 0, 0, 0, fmpq(1, 3), fmpq(1, 2), fmpq(1, 2), 1, 1, 1, 1], 3)
    ku = KnotVector.clamped(2, [0, fmpq(2, 5), 1])
    rows = [[[rs.rational() for _ in range(3)] for _ in range(kv.num_points)] for _ in range(ku.num_points)]
    S = BSplineSurface((2, 3), (ku, kv), rows)
    R_hat = ruled_surface(S, greville_speeds(S))
    R = BSplineSurface((2, 1), (ku, KnotVector.bezier(1)), [[r[0], r[-1]] for r in rows])
    check(R_hat.equals(R), "the Greville form differs from R")
    check(R.elevate((0, 2))._refine_to(ku, kv).points == R_hat.points, "degree raising + refinement differs")
    n = kv.num_points - 1
    uniform = ruled_surface(S, [fmpq(j, n) for j in range(n + 1)])
    check(not uniform.equals(R), "uniform j/n spacing reproduces R on nonuniform knots")
    return Proved(
        "exact B-spline equality (piece by piece) for a random rational biquadratic-by-cubic net on the v knots "
        "(0^4, 1/3, 1/2^2, 1^4): the Greville form equals R = C1 (1 - v) + C2 v and equals R degree raised to 3 "
        "and refined onto S's v knots, control point by control point (linear precision of B-splines); the "
        "uniform spacing j/n does not (nonuniform knots)"
    )


@result(
    "elber1992.alg5.2",
    method="identity",
    title="Alg. 5.2: piecewise ruled approximation within tau",
    source=f"{SOURCE}, Alg. 5.2 (RuledSrfApproximation)",
    printed="C1, C2 <= Vmin and Vmax boundary of S; R <= ruled surface between them; R^ <= R refined and degree "
    "raised in v; if maxDistance(S, R^) < tau return {R} else subdivide S along v and recurse",
)
def alg5_2():
    tol = fmpq(1, 2)
    notes = []
    rs = RationalSource(52)
    samples = 0
    for direction in ("u", "v"):
        for split in ("midpoint", "curvature"):
            A = ruled_approximation(_panel(), tol, direction=direction, split=split)
            check(A.tolerance_met, f"{direction}/{split}: tolerance not met")
            check(all(p.bound_sq <= tol * tol for p in A.pieces), "a piece exceeds tau")
            check(A.pieces[0].start == 0 and A.pieces[-1].end == 1, "the pieces do not cover [0, 1]")
            for p, q in zip(A.pieces, A.pieces[1:]):
                check(p.end == q.start and p.rail2.points == q.rail1.points, "adjacent pieces do not share a rail")
            for p in A.pieces:
                for _ in range(2):
                    u, t = rs.unit(), rs.unit()
                    v = p.start + (p.end - p.start) * t
                    uv = (u, v) if direction == "u" else (v, u)
                    d = [a - b for a, b in zip(_panel()(*uv), p.ruled(u, v))]
                    check(_dot(d, d) <= tol * tol, "a sampled point is farther than tau")
                    samples += 1
            notes.append(f"{direction}/{split}: {len(A.pieces)}")
    return Proved(
        f"the panel at tau = 1/2 mm: pieces by rail direction / split rule {', '.join(notes)}; every piece's "
        "exact bound (5.5) <= tau, pieces contiguous in v with exactly shared rails, and "
        + f"{samples} random exact rational points of the pieces within tau of S (beside the certified bound)"
        + ". Corrected reading of the pseudo-code: the bound test is <= tau, the piece returned is R^ (the same "
        "ruled surface as R, parametrised like S), and the split is the midpoint or, greedily, the largest interior "
        "maximum of (kappa_n^v)^2 (sec. 5.3.2), after splitting at the C^1 breaks in v"
    )


@result(
    "elber1992.eq5.8",
    method="identity",
    title="(5.7), (5.8): the normal curvature in v is <n, C''> / ||C'||^2 of the v isocurve",
    source=f"{SOURCE}, (5.6)-(5.8)",
    printed="kappa <N, n> = <(C' x C'') x C', n> / (ds/dt)^4 = <C' x C'', C' x n> / (ds/dt)^4 = "
    "<(C' x n) x C', C''> / (ds/dt)^4 = <n, C''> / (ds/dt)^2 = kappa_n^v",
)
def eq5_8():
    a = sp.Matrix(sp.symbols("a0:3"))
    b = sp.Matrix(sp.symbols("b0:3"))
    w = sp.Matrix(sp.symbols("w0:3"))
    n = a.cross(w)  # every vector orthogonal to C' = a (up to scale); <n, C'> = 0
    s2 = a.dot(a)
    steps = [
        (a.cross(b)).cross(a).dot(n),
        (a.cross(b)).dot(a.cross(n)),
        (a.cross(n)).cross(a).dot(b),
        n.dot(b) * s2,
    ]
    for k in range(3):
        check(sp.expand(steps[k] - steps[k + 1]) == 0, f"step {k + 1} of (5.8) fails")
    # (5.7) on a surface: <n, F_vv> / <F_v, F_v> is the v isocurve's curvature vector projected on n
    u, v = sp.symbols("u v")
    F = sp.Matrix([u, v, u * v + v**2 + u**2 * v])
    Fu, Fv = F.diff(u), F.diff(v)
    nh = Fu.cross(Fv)
    C1, C2 = Fv, Fv.diff(v)
    k57 = nh.dot(C2) / Fv.dot(Fv)
    k58 = (C1.cross(C2)).cross(C1).dot(nh) / Fv.dot(Fv) ** 2
    check(sp.simplify(k57 - k58) == 0, "(5.7) and (5.8) differ on the test surface")
    return Proved(
        "sympy, C' = a, C'' = b arbitrary, n = a x w (the vectors orthogonal to C'): each equality of the chain "
        "(5.8) expands to 0, the last one by (a x n) x a = n ||a||^2 - a <a, n>; on F = (u, v, uv + v^2 + u^2 v) "
        "(5.7) <n^, F_vv> / <F_v, F_v> equals <(C' x C'') x C', n^> / ||C'||^4 for the v isocurve C = F(u, .) "
        "(both scaled by ||n^||)"
    )


@result(
    "elber1992.sec5.3.2.kappa",
    method="identity",
    title="Sec. 5.3.2: kappa_n^v is not a scalar NURBS surface",
    source=f"{SOURCE}.2, text after (5.8)",
    printed="kappa_n^v can be symbolically represented as a scalar NURBs surface",
)
def sec5_3_2_kappa():
    u, v = sp.symbols("u v")
    F = sp.Matrix([u, v, u * v + v**2])
    Fu, Fv = F.diff(u), F.diff(v)
    nh = Fu.cross(Fv)
    G = sp.expand(nh.dot(nh))
    l22, g22 = sp.expand(nh.dot(Fv.diff(v))), sp.expand(Fv.dot(Fv))
    _c, factors = sp.Poly(G, u, v).sqf_list()
    check(any(m % 2 == 1 for _f, m in factors), "|G| is a square")
    k2 = sp.cancel(l22**2 / (G * g22**2))
    check(k2.is_rational_function(u, v), "(kappa_n^v)^2 is not rational")
    return Erratum(
        wrong="kappa_n^v = <n, F_vv> / <F_v, F_v> is a scalar NURBS surface",
        corrected="kappa_n^v = l^22 / (||n^|| g22) contains ||n^|| = sqrt(|G|) and is not rational; "
        "(kappa_n^v)^2 = l^22^2 / (|G| g22^2) is, and l^22 / g22 has its sign; symgeom locates the greedy splits at "
        "maxima of (kappa_n^v)^2 over u (its largest interior maximum in v)",
        evidence=f"F = (u, v, uv + v^2): l^22 = {l22}, g22 = {g22}, |G| = {G} is square-free, so kappa_n^v = "
        f"{l22}/(sqrt({G}) ({g22})) is not a rational function",
        kind="thesis",
    )
