"""Dahl 2014, sec. 2.3: rolling-ball blends of a plane and a cone (Thms 2.6, 2.8, 2.9; eq. (2.10)-(2.21)).

The touching curves are derived with Lemma 2.4 from the rolling ball and the family of cones, fully symbolically
(parameters a, b, R, v, t and the radical c = sqrt(a^2 -+ b^2)), then compared with the formulas as printed.
The patches for the parameters of Figs 2.6 and 2.8 are checked with the exact patch verifier.
"""

from __future__ import annotations

from flint import fmpq

from derivations import DAHL
from symgeom.bezier import BezierSurface
from symgeom.blends.plane_cone import blend_family, family_cone, plane_cone_blend, spine_functions
from symgeom.exact import exact
from symgeom.laguerre import OrientedPlane, OrientedSphere
from symgeom.verify import Proved, check, result

a, b, R, v, t = (exact(x) for x in ("a", "b", "R", "v", "t"))


def _derived_touching_curve(spine: str):
    ball = OrientedSphere(spine_functions(spine, a, b), R)
    cone = family_cone(spine, a, b, R, v)
    check(cone.in_contact(ball), f"the rolling ball is not in oriented contact with the {spine} family cone")
    return cone.touching_point(ball)


def _same_point(T, P) -> bool:
    return all(T[i] == P[i + 1] / P[0] for i in range(3))


def printed_2_12():
    c = exact("sqrt(a**2 - b**2)")
    return [
        (a * (v**2 + b**2) * (1 + t**2) + 2 * c * (v**2 - b**2) * t) * (1 + t**2),
        2 * ((a**2 * (v**2 + b**2) - 2 * v * b**2 * R) * (1 + t**2) + 2 * a * c * (v**2 - b**2) * t) * t,
        b * (a * (v**2 + b**2 - 2 * R * v) * (1 + t**2) + 2 * c * (v**2 - b**2) * t) * (1 - t**2),
        R * (a * (v**2 - b**2) * (1 + t**2) + 2 * c * (v**2 + b**2) * t) * (1 + t**2),
    ]


def printed_2_18():
    c = exact("sqrt(a**2 + b**2)")
    return [
        2 * (c * (v**2 + b**2) * (1 + t**2) + 2 * a * (v**2 - b**2) * t) * t,
        (a * c * (v**2 + b**2) * (1 + t**2) + 2 * (a**2 * (v**2 - b**2) + 2 * b**2 * v * R) * t) * (1 + t**2),
        b * (c * (v**2 + b**2) * (1 + t**2) + 2 * a * (v**2 - b**2 - 2 * v * R) * t) * (1 - t**2),
        2 * R * (c * (v**2 - b**2) * (1 + t**2) + 2 * a * (v**2 + b**2) * t) * t,
    ]


def printed_2_21():
    return [
        (v**2 + a**2 + t**2) * a,
        (v**2 + a**2 + t**2) * t**2 + 2 * v * R * a**2,
        2 * a * (v**2 + a**2 + t**2 - v * R) * t,
        R * a * (v**2 - a**2 - t**2),
    ]


def _check_family(spine: str, printed) -> str:
    T = _derived_touching_curve(spine)
    check(_same_point(T, printed), f"the derived touching curve differs from the printed formula ({spine})")
    fam = blend_family(spine, a, b, R)
    check(fam.degree == (4, 2), f"family bidegree {fam.degree}, expected (4, 2)")
    # v = 0 gives the touching curve on the plane z = -R: the spine translated by -R e3 (2.10)
    s = spine_functions(spine, a, b)
    T0 = [x.subs({"v": 0}) if hasattr(x, "subs") else x for x in T]
    check(T0[0] == s[0] and T0[1] == s[1] and T0[2] == -R, "v = 0 is not the touching curve on the plane")
    plane = OrientedPlane([0, 0, 1], -R)
    check(plane.in_contact(OrientedSphere(s, R)), "the rolling ball does not touch the plane")
    return "derived by Lemma 2.4 with symbolic a, b, R, v, t" + (
        " and c = sqrt(a^2 " + ("-" if spine == "elliptic" else "+") + " b^2)" if spine != "parabolic" else ""
    )


def _check_patch(spine: str, aa, bb, RR, vv) -> str:
    P = plane_cone_blend(spine, aa, bb, RR, vv)
    cert = P.verify()
    cert.raise_if_failed()
    return cert.summary()


@result(
    "dahl2014.eq2.12",
    method="identity",
    title="Touching curve on the cone, elliptic spine",
    source=f"{DAHL}, sec. 2.3.1, eq. (2.8)-(2.12)",
    printed=r"T_v^+(t) = ((a(v^2+b^2)(1+t^2) + 2c(v^2-b^2)t)(1+t^2), 2((a^2(v^2+b^2) - 2vb^2R)(1+t^2) + "
    r"2ac(v^2-b^2)t)t, b(a(v^2+b^2-2Rv)(1+t^2) + 2c(v^2-b^2)t)(1-t^2), R(a(v^2-b^2)(1+t^2) + 2c(v^2+b^2)t)(1+t^2))",
)
def eq2_12():
    how = _check_family("elliptic", printed_2_12())
    return Proved(f"{how}: [T] equals the printed (2.12) exactly; bidegree (4, 2); v = 0 gives (2.10)")


@result(
    "dahl2014.thm2.6",
    method="identity",
    title="Elliptic plane/cone rolling ball blend",
    source=f"{DAHL}, sec. 2.3.1, Thm 2.6, eq. (2.13)",
    printed=r"B_E(t, v) = [T_v^+(t)], t \in R, v \in [0, v_0], where -v_0 is the radius of the focal sphere of the "
    r"offset cone at the positive focal point. This parametrization is rational of bi-degree (4, 2).",
)
def thm2_6():
    _check_family("elliptic", printed_2_12())
    s1 = _check_patch("elliptic", 5, 3, 1, "7/20")  # Fig. 2.6
    s2 = _check_patch("elliptic", 3, 2, "1/2", "2/3")  # c = sqrt(5): weight points in Q(sqrt 5)
    return Proved(
        "the family is derived by Lemma 2.4 and equals (2.12); the patch for Fig. 2.6 (a, b, c, R, v0) = "
        f"(5, 3, 4, 1, 7/20) passes the exact patch verification ({s1}, including the minor-arc test), and so does "
        f"(a, b, R, v0) = (3, 2, 1/2, 2/3) with irrational c = sqrt(5) ({s2})"
    )


@result(
    "dahl2014.eq2.15",
    method="identity",
    title="Weight points of the inner quarter of the elliptic pipe",
    source=f"{DAHL}, sec. 2.3.1, eq. (2.14)-(2.15)",
    printed=r"Q = ((a+c)(e_0 - ae_1 - Re_3), bRe_1, (a-c)(e_0 - ae_1 + Re_3); 1/2 b(a+c)e_2, -1/2 aRe_2, "
    r"1/2 b(a-c)e_2; 1/3 a(e_0 + ce_1 - Re_3), 0, 1/3 a(e_0 - ce_1 + Re_3); 1/2 b(a-c)e_2, -1/2 aRe_2, "
    r"1/2 b(a+c)e_2; (a-c)(e_0 + ae_1 - Re_3), -bRe_1, (a+c)(e_0 + ae_1 + Re_3)), t~ = (t+1)/2, v~ = v/(b+v)",
)
def eq2_15():
    c = exact("sqrt(a**2 - b**2)")
    fam = blend_family("elliptic", a, b, R)
    Q = fam.segment(0, -1, 1).moebius(1, [[1, -b], [0, b]])

    def e(w, x, y, z):
        return [w, x, y, z]

    h = fmpq(1, 2)
    third = fmpq(1, 3)
    printed = [
        [e(a + c, -(a + c) * a, 0, -(a + c) * R), e(0, b * R, 0, 0), e(a - c, -(a - c) * a, 0, (a - c) * R)],
        [e(0, 0, h * b * (a + c), 0), e(0, 0, -h * a * R, 0), e(0, 0, h * b * (a - c), 0)],
        [e(third * a, third * a * c, 0, -third * a * R), e(0, 0, 0, 0), e(third * a, -third * a * c, 0, third * a * R)],
        [e(0, 0, h * b * (a - c), 0), e(0, 0, -h * a * R, 0), e(0, 0, h * b * (a + c), 0)],
        [e(a - c, (a - c) * a, 0, -(a - c) * R), e(0, -b * R, 0, 0), e(a + c, (a + c) * a, 0, (a + c) * R)],
    ]
    ours = Q.points
    ratio = ours[0][0][0] / printed[0][0][0]
    for i in range(5):
        for j in range(3):
            for k in range(4):
                check(ours[i][j][k] == ratio * printed[i][j][k], f"weight point Q[{i}][{j}] differs from (2.15)")
    check(ours[2][1] == [0, 0, 0, 0], "Q[2][1] should be the zero weight point")
    # for the Fig. 2.6 data the literal basis change gives 4 b^2 Q
    Q6 = blend_family("elliptic", 5, 3, 1).segment(0, -1, 1).moebius(1, [[1, -3], [0, 3]])
    vals = {"a": 5, "b": 3, "R": 1}

    def at6(x):
        if not hasattr(x, "subs"):
            return x
        return x.subs({k: val for k, val in vals.items() if k in x.field.params})

    pr6 = [[[at6(x) for x in p] for p in row] for row in printed]
    r6 = Q6.points[0][0][0] / pr6[0][0][0]
    check(
        all(Q6.points[i][j][k] == r6 * pr6[i][j][k] for i in range(5) for j in range(3) for k in range(4)),
        "Fig. 2.6 weight points differ",
    )
    Bsub = BezierSurface(Q6.points, rational=True).segment(1, 0, fmpq(7, 20) / (fmpq(7, 20) + 3))
    check(Bsub.equals(plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface), "subdivision at v~0 differs")
    return Proved(
        "the reparametrization t = 2t~ - 1, v = b v~/(1 - v~) (a Moebius map) and the change to the Bernstein basis "
        f"of the derived family give exactly {ratio} times the printed Q, symbolically in a, b, R with "
        "c = sqrt(a^2 - b^2) (a common factor, projectively irrelevant; the dossier's 4b^2 in its normalization), "
        "including the zero weight point Q[2][1]; for Fig. 2.6 the subdivision at v~0 = v0/(v0 + b) is the blend"
    )


@result(
    "dahl2014.thm2.8",
    method="identity",
    title="Hyperbolic plane/cone rolling ball blend",
    source=f"{DAHL}, sec. 2.3.2, Thm 2.8, eq. (2.16)-(2.18)",
    printed=r"B_H(t, v) = [(2(c(v^2+b^2)(1+t^2) + 2a(v^2-b^2)t)t, (ac(v^2+b^2)(1+t^2) + 2(a^2(v^2-b^2) + "
    r"2b^2vR)t)(1+t^2), b(c(v^2+b^2)(1+t^2) + 2a(v^2-b^2-2vR)t)(1-t^2), 2R(c(v^2-b^2)(1+t^2) + "
    r"2a(v^2+b^2)t)t)], v \in [0, v_0]",
)
def thm2_8():
    how = _check_family("hyperbolic", printed_2_18())
    s1 = _check_patch("hyperbolic", "2/5", "3/10", "1/5", "3/10")  # Fig. 2.8 left
    s2 = _check_patch("hyperbolic", 1, 1, "1/4", "1/2")  # c = sqrt(2)
    return Proved(
        f"{how}: [T] equals the printed (2.18) exactly; the bidegree, not stated in the thesis, is (4, 2); the "
        f"patch for Fig. 2.8 (a, b, c, R, v0) = (2/5, 3/10, 1/2, 1/5, 3/10) passes the verification ({s1}), and "
        f"(1, 1, sqrt(2), 1/4, 1/2) too ({s2})"
    )


@result(
    "dahl2014.thm2.9",
    method="identity",
    title="Parabolic plane/cone rolling ball blend",
    source=f"{DAHL}, sec. 2.3.2, Thm 2.9, eq. (2.19)-(2.21)",
    printed=r"B_P(t, v) = [((v^2+a^2+t^2)a, (v^2+a^2+t^2)t^2 + 2vRa^2, 2a(v^2+a^2+t^2-vR)t, Ra(v^2-a^2-t^2))], "
    r"v \in [0, v_0]",
)
def thm2_9():
    how = _check_family("parabolic", printed_2_21())
    s1 = _check_patch("parabolic", 1, None, "3/2", "7/10")  # Fig. 2.8 right
    s2 = _check_patch("parabolic", "2/3", None, "1/3", 2)
    return Proved(
        f"{how}: [T] equals the printed (2.21) exactly; the bidegree, not stated, is (4, 2); the patch for Fig. 2.8 "
        f"(a, R, v0) = (1, 3/2, 7/10) passes the verification ({s1}), and (2/3, 1/3, 2) too ({s2})"
    )
