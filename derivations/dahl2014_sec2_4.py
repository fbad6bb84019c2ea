"""Dahl 2014, sec. 2.4 and 3.2.1: the generalized stereographic projection, the lifting, the lifting
coefficient (Lemmas 2.12 and 3.6), and Algs 2.13, 3.5 and 3.8 end to end."""

from __future__ import annotations

import random

from flint import fmpq

from derivations import DAHL
from symgeom.bezier.convert import curve_from_functions
from symgeom.canal.algorithm import ball_curve, blend_from_curve, canal_patch
from symgeom.canal.coefficient import (
    canal_coefficient,
    lemma_2_12,
    lemma_2_12_antipodal,
    lemma_3_6,
    lemma_3_6_antipodal,
    pipe_coefficient,
)
from symgeom.canal.stereographic import I, lift, stereographic_projection
from symgeom.exact import exact
from symgeom.exact.upoly import UPoly
from symgeom.laguerre import OrientedPlane
from symgeom.verify import Erratum, Proved, check, result, sampled_note


def _rand_gauss(rng: random.Random) -> object:
    return exact(fmpq(rng.randint(-9, 9), rng.randint(1, 5))) + exact(fmpq(rng.randint(-9, 9), rng.randint(1, 5))) * I


def _rand_upoly(rng: random.Random, deg: int) -> UPoly:
    return UPoly([_rand_gauss(rng) for _ in range(deg + 1)])


def _on_plane(B, U0, U1) -> bool:
    x = stereographic_projection(U0, U1)
    return (B[0] * x[0] + B[1] * x[1] + B[2] * x[2] + B[3] * x[3]).is_zero()


def _line(lam: UPoly, X, Y, u):
    return lam.scale(1 - u) * X[0] + Y[0].scale(u), lam.scale(1 - u) * X[1] + Y[1].scale(u)


@result(
    "dahl2014.eq2.23-2.24",
    method="sampled",
    title="Generalized stereographic projection and the lifting",
    source=f"{DAHL}, sec. 2.4, eq. (2.23)-(2.24); sec. 3.2.1, eq. (3.3)-(3.4), Rem. 3.2-3.3",
    printed=r"P_S(U_0, U_1) = (U_0\bar U_0 + U_1\bar U_1, 2Re(U_0\bar U_1), 2Im(U_0\bar U_1), "
    r"U_0\bar U_0 - U_1\bar U_1); "
    r"L(x(t)) = (U_0, U_0 (x_0 - x_3)/(x_1 + i x_2)), U_0 = gcd(x_0 + x_3, x_1 + i x_2)",
)
def eq2_23():
    rng = random.Random(2324)
    n = 0
    for _ in range(12):
        X = (_rand_upoly(rng, 2), _rand_upoly(rng, 2))
        x = stereographic_projection(*X)
        check((x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - x[3] * x[3]).is_zero(), "P_S(U) is not on the sphere")
        lam = _rand_upoly(rng, 1)
        xl = stereographic_projection(lam * X[0], lam * X[1])
        n2 = (lam * lam.conjugate()).real_part()
        check(all(a == b * n2 for a, b in zip(xl, x)), "P_S(lambda U) != |lambda|^2 P_S(U)")
        L = lift(x)
        xx = stereographic_projection(*L)
        # projectively equal, with a real factor: 2 |U0|^2 / (x0 + x3)
        check(
            all((xx[i] * x[j] - xx[j] * x[i]).is_zero() for i in range(4) for j in range(4)),
            "P_S(L(x)) is not proportional to x",
        )
        check(
            L[0].gcd(L[1]).degree() == 0 or x[0].gcd(x[1]).gcd(x[2]).gcd(x[3]).degree() > 0,
            "gcd(L) != 1 although gcd(x) = 1",
        )
        n += 1
    # the exceptional constant curves
    from symgeom.errors import DegenerateConfigurationError

    try:
        lift([UPoly([1]), UPoly([0]), UPoly([0]), UPoly([-1])])
        refused = False
    except DegenerateConfigurationError:
        refused = True
    check(refused, "the lifting of (1, 0, 0, -1) must be refused")
    return Proved(
        f"for {n} random quadratic lifts over Q(i): P_S lands on the unit sphere, P_S(lambda U) = |lambda|^2 P_S(U), "
        "and the lifting of P_S(U) is polynomial (exact divisions) with P_S(L(x)) proportional to x; the constant "
        "curve (1, 0, 0, -1) has no lifting (rotate first, as symgeom does); "
        + sampled_note(n, "random quadratic lifts over Q(i) (and random linear lambda)")
    )


@result(
    "dahl2014.lemma2.12",
    method="sampled",
    title="Lifting coefficient for great-circle arcs (pipe surfaces)",
    source=f"{DAHL}, sec. 2.4, Lemma 2.12, eq. (2.25)-(2.26)",
    printed=r"\lambda = ((\beta^0_1 + i\beta^0_2)(\beta^1_1 - i\beta^1_2) + (\beta^0_0 + \beta^0_3)(\beta^1_0 + "
    r"\beta^1_3)) / (X_0\bar Y_0) if [\beta^0] != -[\beta^1]; otherwise \lambda = i((\beta_1 + i\beta_2)(B_1 - "
    r"iB_2) + (\beta_0 + \beta_3)B_3) / (X_0\bar Y_0)",
)
def lemma2_12():
    rng = random.Random(212)
    checked = 0
    for _ in range(10):
        X = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        Y = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        b0, b1 = stereographic_projection(*X), stereographic_projection(*Y)
        lam = lemma_2_12(b0, b1, X[0], Y[0])  # exact division asserted inside
        closed = pipe_coefficient(X, Y)
        check(lam == closed, "(2.25) differs from 4 conj(<X, Y>) for beta = P_S(X), P_S(Y)")
        # the arc lies on the great circle through both points: B = (0, b0 x b1)
        Bv = [UPoly([0]), b0[2] * b1[3] - b0[3] * b1[2], b0[3] * b1[1] - b0[1] * b1[3], b0[1] * b1[2] - b0[2] * b1[1]]
        check(_on_plane(Bv, *_line(lam, X, Y, fmpq(1, 3))), "the arc is not on the great circle")
        checked += 1
    # antipodal case (2.26): Y = (-conj(X1), conj(X0)) gives the antipode
    for _ in range(6):
        X = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        Y = (-X[1].conjugate(), X[0].conjugate())
        b = stereographic_projection(*X)
        e = [_rand_gauss(rng).real for _ in range(3)]
        Bv = [
            UPoly([0]),
            b[2].scale(e[2]) - b[3].scale(e[1]),
            b[3].scale(e[0]) - b[1].scale(e[2]),
            b[1].scale(e[1]) - b[2].scale(e[0]),
        ]
        lam = lemma_2_12_antipodal(b, Bv, X[0], Y[0])
        check(_on_plane(Bv, *_line(lam, X, Y, fmpq(2, 5))), "(2.26): the arc is not in the plane B")
        checked += 1
    return Proved(
        f"{checked} random configurations over Q(i): (2.25) divides exactly and equals "
        "symgeom's closed form 4 conj(<X, Y>) exactly (what Alg. 2.13 uses); the arc lies on the great circle; "
        "the antipodal "
        "form (2.26) divides exactly and gives an arc in the plane B; "
        + sampled_note(checked, "random configurations over Q(i) (10 general, 6 antipodal)")
    )


@result(
    "dahl2014.eq2.34",
    method="sampled",
    title="The linear system in the proof of Lemma 2.12",
    source=f"{DAHL}, sec. 2.4, proof of Lemma 2.12, eq. (2.32)-(2.37)",
    printed=r"(\beta^1_2\alpha_0 - \beta^0_2\alpha_1)X + (\beta^1_1\alpha_0 + \beta^0_1\alpha_1)Y "
    r"= -\alpha_0 B_1 (2.34)",
)
def eq2_34():
    rng = random.Random(234)
    used = 0
    for _ in range(8):
        X = (UPoly([_rand_gauss(rng)]), UPoly([_rand_gauss(rng)]))
        Y = (UPoly([_rand_gauss(rng)]), UPoly([_rand_gauss(rng)]))
        b0 = [p[0] for p in stereographic_projection(*X)]
        b1 = [p[0] for p in stereographic_projection(*Y)]
        lam = lemma_2_12([UPoly([x]) for x in b0], [UPoly([x]) for x in b1], X[0], Y[0])[0]
        z = lam * X[0][0] * Y[0][0].conjugate()
        Xr, Yr = z.real, z.imag
        a0, a1 = b0[0] + b0[3], b1[0] + b1[3]
        # B from (2.35): 2Y = -B3, and (2.36)
        B3 = -2 * Yr
        den = b0[1] * b1[2] - b1[1] * b0[2]
        if den == 0:
            continue
        B1 = (b1[3] * b0[2] - b0[3] * b1[2]) / den * B3
        lhs = (b1[2] * a0 - b0[2] * a1) * Xr + (b1[1] * a0 + b0[1] * a1) * Yr
        check(lhs == -a0 * a1 * B1, "(2.34) with the extra alpha_1 does not hold")
        check(a1 == 1 or lhs != -a0 * B1, "(2.34) as printed holds unexpectedly")
        used += 1
    check(used > 0, "no usable configuration")
    return Erratum(
        wrong=r"the right-hand side of (2.34) is -\alpha_0 B_1",
        corrected=r"-\alpha_0\alpha_1 B_1 (as in (2.33), which has \alpha_0\alpha_1 B_2)",
        evidence=f"at {used} random pairs of points of the sphere (lifts over Q(i)), with B from (2.35)-(2.36), the "
        "identity holds exactly with the factor alpha_0 alpha_1 and fails without alpha_1; the lemma's statement "
        "(2.25) is unaffected; " + sampled_note(used, "random pairs of points of the sphere"),
        kind="thesis",
    )


@result(
    "dahl2014.lemma3.6",
    method="sampled",
    title="Lifting coefficient for circles on the sphere (canal surfaces)",
    source=f"{DAHL}, sec. 3.2.1, Lemma 3.6, eq. (3.5)-(3.7), Rem. 3.7",
    printed=r"\lambda = ((\alpha_0 + \alpha_3)(\beta_0 + \beta_3)(B_0 + B_3) - (\alpha_1 + i\alpha_2)(\beta_1 - "
    r"i\beta_2)(B_0 - B_3)) / (X_0\bar Y_0); antipodal: \lambda = (i(\alpha_0 + \alpha_3)(B_0 - B_3) - (\alpha_1 + "
    r"i\alpha_2)(iB_1 + B_2)) / (X_0\bar Y_0); B = \delta(\dot r, \dot s_1, \dot s_2, \dot s_3)",
)
def lemma3_6():
    rng = random.Random(36)
    checked = 0
    for _ in range(10):
        X = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        Y = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        a, b = stereographic_projection(*X), stereographic_projection(*Y)
        # a random plane through both points: B = (B0, n) with n . a_xyz + B0 a0 = 0 = n . b_xyz + B0 b0
        e = [UPoly([fmpq(rng.randint(-5, 5), rng.randint(1, 3))]) for _ in range(4)]
        # B = det-style: the plane spanned by a, b and e in R^4 (orthogonal complement via a 4x4 cofactor)
        Bv = _plane_through(a, b, e)
        lam = lemma_3_6(a, b, Bv, X[0], Y[0])
        closed = canal_coefficient(X, Y, Bv)
        check(lam == closed, "(3.5) differs from the closed form")
        check(_on_plane(Bv, *_line(lam, X, Y, fmpq(1, 3))), "(3.5): the arc is not in the plane B")
        checked += 1
    for _ in range(5):
        X = (_rand_upoly(rng, 1), _rand_upoly(rng, 1))
        Y = (-X[1].conjugate(), X[0].conjugate())
        a = stereographic_projection(*X)
        e = [fmpq(rng.randint(-5, 5), rng.randint(1, 3)) for _ in range(3)]
        Bv = [
            UPoly([0]),
            a[2].scale(e[2]) - a[3].scale(e[1]),
            a[3].scale(e[0]) - a[1].scale(e[2]),
            a[1].scale(e[1]) - a[2].scale(e[0]),
        ]
        lam = lemma_3_6_antipodal(a, Bv, X[0], Y[0])
        check(_on_plane(Bv, *_line(lam, X, Y, fmpq(3, 7))), "(3.6): the arc is not in the plane B")
        checked += 1
    return Proved(
        f"{checked} random configurations over Q(i): (3.5) and (3.6) divide exactly and give arcs in the plane "
        "B . x = 0 through both points; (3.5) equals symgeom's closed form "
        "4(conj(X0) Y0 (B0 + B3) - conj(X1) Y1 (B0 - B3)). Both are linear in B, whose sign is arbitrary: the "
        "formula fixes the circle, not the arc, so symgeom chooses the sign by an exact minor-arc test; "
        + sampled_note(checked, "random configurations over Q(i) (10 general, 5 antipodal)")
    )


def _plane_through(a, b, e):
    """Coefficients B of the hyperplane of R^4 through the vectors a, b, e (generalized cross product)."""
    import itertools

    rows = [a, b, e]
    out = []
    for k in range(4):
        cols = [j for j in range(4) if j != k]
        det = UPoly([0])
        for perm in itertools.permutations(range(3)):
            sign = 1
            p = list(perm)
            for i in range(3):
                for j in range(i + 1, 3):
                    if p[i] > p[j]:
                        sign = -sign
            term = rows[0][cols[p[0]]] * rows[1][cols[p[1]]] * rows[2][cols[p[2]]]
            det = det + term.scale(sign)
        out.append(det.scale((-1) ** k))
    return out


@result(
    "dahl2014.alg2.13",
    method="identity",
    title="Algorithm 2.13: fixed-radius rolling ball blends on pipe surfaces",
    source=f"{DAHL}, sec. 2.4, Alg. 2.13, eq. (2.43)-(2.46)",
    printed="1. beta^i(t) with [beta^i(t)] = (T^i(t) - s(t))/R, i = 1..2; 2. X = L(beta^0), Y = L(beta^1); 3. lambda "
    "from Lemma 2.12, eliminate real factors; 4. (1-u) lambda0 X + u lambda1 Y with lambda = lambda0 conj(lambda1), "
    "lambda0 X and lambda1 Y of equal degree or as close as possible; 5. B(t, u) = s(t) + R[P_S(...)]; minimal "
    "bi-degree (n, 2)",
)
def alg2_13():
    from symgeom.blends.plane_cone import plane_cone_blend

    rows = []
    for args in [
        ("elliptic", 5, 3, 1, "7/20"),
        ("hyperbolic", "2/5", "3/10", "1/5", "3/10"),
        ("parabolic", 1, None, "3/2", "7/10"),
        ("elliptic", 3, 2, "1/2", "2/3"),
    ]:
        P = plane_cone_blend(*args)
        B = blend_from_curve(ball_curve(P.spine, P.radius), *P.surfaces)
        cert = B.verify()
        cert.raise_if_failed()
        check(B.surface.degree == (4, 2), "Alg. 2.13 should give bidegree (4, 2) for plane/cone")
        rows.append(args[0])
    return Erratum(
        wrong="step 1 reads 'i = 1..2' for the two touching curves T^0, T^1",
        corrected="i = 0, 1; and two steps need care the algorithm leaves open: real factors are removed only where "
        "they keep one sign on the interval, and the arc (the sign of lambda) is fixed by an exact minor-arc test",
        evidence="run end to end (touching curves, Gaussian images, liftings over Q(i), lambda, split, P_S) on four "
        f"plane/cone configurations ({', '.join(rows)}; the plane's Gaussian image (1, 0, 0, -1) needs the rotation "
        "of Sec. 2.4), each patch of bidegree (4, 2) passes the exact patch verification including the arc test",
        kind="notation",
    )


@result(
    "dahl2014.alg3.8",
    method="identity",
    title="Algorithm 3.8: variable-radius blends on canal surfaces (with Alg. 3.5)",
    source=f"{DAHL}, sec. 3.2, Alg. 3.5 and Alg. 3.8, eq. (3.10)-(3.11)",
    printed="Alg. 3.5: 1. lift the end points alpha(t), beta(t) to X(t), Y(t), i = 1, 2; 2. determine lambda and "
    "factor lambda = lambda0 conj(lambda1) as evenly as possible; 3. (1-u) lambda0 X + u lambda1 Y; 4. apply P_S. "
    "Alg. 3.8: touching curves, Gaussian images (3.10), liftings, lambda (Lemma 3.6), line, N = [P_S(...)], "
    "F = s + rN (3.11); minimal bi-degree (n, 2)",
)
def alg3_8():
    # dahl_blends.md sec. 2.3.1: two planes through the origin, f = (rho m + y d; rho), rho = 1 + t^2, y = t
    n0 = [exact(3) / 13, exact(4) / 13, exact(12) / 13]
    n1 = [exact(2) / 3, exact(2) / 3, exact(1) / 3]
    d = [n0[1] * n1[2] - n0[2] * n1[1], n0[2] * n1[0] - n0[0] * n1[2], n0[0] * n1[1] - n0[1] * n1[0]]
    k = 1 + sum(x * y for x, y in zip(n0, n1))
    m = [(x + y) / k for x, y in zip(n0, n1)]
    t = exact("t")
    rho = 1 + t * t
    f = curve_from_functions([rho * m[i] + t * d[i] for i in range(3)] + [rho], "t").segment(-1, 1)
    P0, P1 = OrientedPlane(n0, 0), OrientedPlane(n1, 0)
    B = blend_from_curve(f, P0, P1)
    cert = B.verify()
    cert.raise_if_failed()
    check(B.surface.degree == (4, 2), f"expected bidegree (4, 2), got {B.surface.degree}")
    # the literal sign of (3.5) with B = delta (r', s') gives the complementary arc here
    surf_major, _info = canal_patch(f, P0, P1, arc="major")
    from symgeom.canal.verify import verify_blend_patch

    major = verify_blend_patch(surf_major, B.spine, None, P0, P1, radius_curve=B.radius_curve)
    check(not major.passed, "the complementary arc should fail the arc test")
    return Erratum(
        wrong="Alg. 3.5 step 1 reads 'i = 1, 2' (stray); and (3.5) with B = delta (r', s') fixes the circle but not "
        "the arc: its sign depends on the sign of B",
        corrected="lift alpha and beta; choose the sign of lambda by an exact minor-arc test (symgeom does)",
        evidence="variable-radius blend of the planes with normals (3,4,12)/13 and (2,2,1)/3 through the origin along "
        "f = (rho m + t d; rho), rho = 1 + t^2 (t in [-1, 1]): bidegree (4, 2), passes the exact verification of a "
        "canal patch (|F - s| = r, (F - s).s' + r r' = 0, boundaries on the planes, oriented contact, minor arc); "
        "the complementary arc is rejected by the arc test",
        kind="notation",
    )
