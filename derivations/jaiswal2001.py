"""Jaiswal, Ghosal and Gurumoorthy 2001, "An efficient algorithm for circular blending of edges": the geometric
claims behind the marching algorithm, re-derived.

The identities (eqs. (3), (4), (5), the refinement, the Newton form of the corrector, the offset normal, the
Lukacs radius condition, the radius laws of eq. (8)) are checked in exact rational arithmetic: unit normals
with rational coordinates come from Pythagorean parametrizations ((1 - s^2)/(1 + s^2), 2s/(1 + s^2)) turned by
random rational rotations (Cayley / quaternion), so that even sin(theta) and tan(theta/2) are rational. The
statements about the algorithm and its results (fourth order of the Runge-Kutta step, convergence of the
variable-radius iteration, the SSI accuracy of Fig. 13, the normal continuity of Fig. 12) are checked
numerically with symgeom.numeric, against symgeom's exact spines where they exist.
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq

from derivations import JAISWAL
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note

SRC = RationalSource(seed=2001)


# -- exact helpers -------------------------------------------------------------------------------------------------
def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def _sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _scale(s, a):
    return tuple(s * x for x in a)


def rotation(q) -> list[list[fmpq]]:
    """The rational rotation of the quaternion q = (a, b, c, d) (not zero)."""
    a, b, c, d = (fmpq(x) for x in q)
    n = a * a + b * b + c * c + d * d
    return [
        [(a * a + b * b - c * c - d * d) / n, 2 * (b * c - a * d) / n, 2 * (b * d + a * c) / n],
        [2 * (b * c + a * d) / n, (a * a - b * b + c * c - d * d) / n, 2 * (c * d - a * b) / n],
        [2 * (b * d - a * c) / n, 2 * (c * d + a * b) / n, (a * a - b * b - c * c + d * d) / n],
    ]


def apply(M, v):
    return tuple(sum(M[i][j] * v[j] for j in range(3)) for i in range(3))


def pyth(s) -> tuple:
    """A rational unit vector in the xy-plane: ((1 - s^2)/(1 + s^2), 2s/(1 + s^2), 0)."""
    s = fmpq(s)
    return ((1 - s * s) / (1 + s * s), 2 * s / (1 + s * s), fmpq(0))


def random_normal_pairs(count: int = 12):
    """Pairs of rational unit normals n1, n2 (not parallel) with rational sin(theta), in random position."""
    out = []
    while len(out) < count:
        s, t = SRC.rational(), SRC.rational()
        n1, n2 = pyth(s), pyth(t)
        c = _dot(n1, n2)
        if c * c == 1:
            continue
        q = [SRC.rng.randint(-9, 9) for _ in range(4)]
        if not any(q):
            continue
        M = rotation(q)
        sin = abs(_cross(n1, n2)[2])  # |sin theta| in the xy-plane, rational
        out.append((apply(M, n1), apply(M, n2), sin))
    return out


# -- eq. (3), (4) --------------------------------------------------------------------------------------------------
@result(
    "jaiswal2001.eq3",
    method="sampled",
    title="Direction of the march on the Voronoi surface",
    source=f"{JAISWAL}, sec. 'Theoretical background', eq. (3)",
    printed=r"\hat T = (\hat T_1 + \hat T_2)/|\hat T_1 + \hat T_2| = (\hat n_1 + \hat n_2)/|\hat n_1 + \hat n_2|",
)
def eq3():
    checked = 0
    for n1, n2, sin in random_normal_pairs():
        c = _dot(n1, n2)
        # the tangents of the two surfaces in the plane of the normals, pointing into the ball's wedge
        T1 = _scale(1 / sin, _sub(n2, _scale(c, n1)))
        T2 = _scale(1 / sin, _sub(n1, _scale(c, n2)))
        check(_dot(T1, T1) == 1 and _dot(T2, T2) == 1 and _dot(T1, n1) == 0 and _dot(T2, n2) == 0, "tangents")
        S = _add(T1, T2)
        N = _add(n1, n2)
        check(_cross(S, N) == (0, 0, 0), "T1 + T2 is not parallel to n1 + n2")
        check(_dot(S, N) > 0, "T1 + T2 and n1 + n2 point to different sides")
        checked += 1
    return Proved(
        f"exact rational arithmetic at {checked} random pairs of rational unit normals in random position: with "
        "T1 = (n2 - c n1)/sin(theta), T2 = (n1 - c n2)/sin(theta) (unit, in the plane of the normals, into the "
        "wedge of the ball) T1 + T2 = (1 - c)/sin(theta) (n1 + n2), a positive multiple; "
        + sampled_note(checked, "random configurations (rational unit normals, random rotation)")
    )


@result(
    "jaiswal2001.eq4",
    method="sampled",
    title="The step vector of Algorithm Spine",
    source=f"{JAISWAL}, sec. 'Obtaining initial point and plane of reference', eq. (4)",
    printed=r"dT = (\hat T_1 + \hat T_2)/\sqrt{1 - (\hat T_1 \cdot \hat T_2)^2}\, dr = (\hat n_1 + \hat n_2)/"
    r"(1 + \hat n_1 \cdot \hat n_2)\, dr, |dT| = dr/\sin(\theta/2), \theta the angle between the tangents",
)
def eq4():
    from symgeom.laguerre import OrientedPlane

    checked = 0
    for n1, n2, sin in random_normal_pairs():
        c = _dot(n1, n2)
        dr = SRC.positive()
        T1 = _scale(1 / sin, _sub(n2, _scale(c, n1)))
        T2 = _scale(1 / sin, _sub(n1, _scale(c, n2)))
        tt = _dot(T1, T2)
        check(tt == -c, "T1 . T2 should be -cos(theta_n): the tangent angle is pi - theta_n")
        root = sin  # sqrt(1 - (T1.T2)^2) = sin(theta_n), rational here
        check(root * root == 1 - tt * tt, "sqrt(1 - (T1.T2)^2)")
        first = _scale(dr / root, _add(T1, T2))
        second = _scale(dr / (1 + c), _add(n1, n2))
        check(first == second, "the two forms of eq. (4) differ")
        # |dT|^2 = dr^2 / sin^2(psi/2) = 2 dr^2 / (1 - cos psi), psi the angle between the tangents
        check(_dot(second, second) == 2 * dr * dr / (1 - tt), "|dT| != dr / sin(psi/2)")
        check(_dot(n1, second) == dr and _dot(n2, second) == dr, "n_i . dT != dr")
        check(_dot(_sub(n1, n2), second) == 0, "dT is not in the tangent plane of the Voronoi surface")
        # two planes through the origin: one step from the edge lands at distance dr from both, exactly
        P1, P2 = OrientedPlane(list(n1), 0), OrientedPlane(list(n2), 0)
        d1 = _dot(P1.normal, second) - P1.h
        d2 = _dot(P2.normal, second) - P2.h
        check(d1 == dr and d2 == dr, "the step does not reach distance dr from two planes")
        checked += 1
    return Proved(
        f"exact at {checked} random rational configurations: T1 . T2 = -n1 . n2 (the angle psi between the "
        "tangents is pi minus the angle between the normals), both forms of eq. (4) are equal, |dT|^2 = 2 dr^2/"
        "(1 - cos psi) = dr^2/sin^2(psi/2), n1 . dT = n2 . dT = dr (both distances grow by dr to first order, "
        "exactly for planes) and dT . (n1 - n2) = 0 (dT lies in the Voronoi tangent plane); "
        + sampled_note(checked, "random configurations (rational unit normals, random rotation, random dr)")
    )


# -- refinement and corrector --------------------------------------------------------------------------------------
@result(
    "jaiswal2001.refinement",
    method="sampled",
    title="Point refinement",
    source=f"{JAISWAL}, sec. 'Point refinement and blend termination', Fig. 5",
    printed=r"r_1 + d\cos\theta = r_2 + d, d = (r_1 - r_2)/(1 - \hat n_1\cdot\hat n_2), p' = p - d\hat n_1",
)
def refinement():
    from symgeom.laguerre import OrientedPlane

    checked = 0
    for n1, n2, _sin in random_normal_pairs():
        P1, P2 = OrientedPlane(list(n1), SRC.rational()), OrientedPlane(list(n2), SRC.rational())
        p = tuple(SRC.rational() for _ in range(3))
        r1, r2 = _dot(n1, p) - P1.h, _dot(n2, p) - P2.h
        c = _dot(n1, n2)
        d = (r1 - r2) / (1 - c)
        q = _sub(p, _scale(d, n1))
        s1, s2 = _dot(n1, q) - P1.h, _dot(n2, q) - P2.h
        check(s1 == s2, "the refined point is not equidistant from two planes")
        check(s1 == r1 - d and s2 == r2 - d * c, "distances after p - d n1")
        check(r1 + d * c == r2 + d, "the printed balance does not hold")
        q2 = _add(p, _scale(d, n2))
        check(_dot(n1, q2) - P1.h == r1 + d * c and _dot(n2, q2) - P2.h == r2 + d, "the move p + d n2")
        checked += 1
    return Proved(
        f"exact at {checked} random pairs of rational planes and points: after p' = p - d n1 the distances are "
        "r1 - d and r2 - d cos(theta), equal for d = (r1 - r2)/(1 - n1 . n2) (exactly, since planes are linear; to "
        "first order in general). The printed balance r1 + d cos(theta) = r2 + d is the one of the other move "
        "p + d n2 (which gives the common distance r2 + d instead of r1 - d); as an equation for d it is "
        "equivalent; " + sampled_note(checked, "random configurations (two rational planes and a rational point)")
    )


@result(
    "jaiswal2001.corrector",
    method="identity",
    title="Refinement plus the step of eq. (4) is Newton's method",
    source=f"{JAISWAL}, Algorithm Spine steps 2-5 with the point refinement",
    printed="iterating the refinement and the eq. (4) step with dr = R - r brings the point onto the spine",
)
def corrector():
    from symgeom.laguerre import OrientedPlane, SphereSurface
    from symgeom.numeric import FLOAT, Pair, face_from
    from symgeom.numeric.spine import newton_delta, residual

    r1, r2, R, c = sp.symbols("r1 r2 R c")
    d = (r1 - r2) / (1 - c)
    k = (R - r1 + d) / (1 + c)
    # Delta = -d n1 + k (n1 + n2); n1 . n1 = n2 . n2 = 1, n1 . n2 = c
    n1_delta = -d + k * (1 + c)
    n2_delta = -d * c + k * (c + 1)
    check(sp.cancel(n1_delta - (R - r1)) == 0 and sp.cancel(n2_delta - (R - r2)) == 0, "not the Newton step")
    # quadratic convergence on a plane / sphere pair
    pair = Pair(face_from(OrientedPlane([0, 0, 1], 0)), face_from(SphereSurface([0, 0, 0, -1])), FLOAT)
    a = pair.assign((0.9, 0.2, 0.45))
    R0 = 0.5
    res = [residual(a, R0)]
    for _ in range(4):
        delta = newton_delta(a, R0, FLOAT)
        a = pair.assign(tuple(x + y for x, y in zip(a.p, delta)), a)
        res.append(residual(a, R0))
    check(res[3] < 1e-9 and res[4] < 1e-14, f"no quadratic convergence: {res}")
    return Proved(
        "symbolic: with d = (r1 - r2)/(1 - c) and k = (R - r1 + d)/(1 + c), Delta = -d n1 + k (n1 + n2) satisfies "
        "n1 . Delta = R - r1 and n2 . Delta = R - r2 identically (sympy.cancel), i.e. it is the minimum-norm "
        "Newton step for (r1, r2) = (R, R) in the plane of the normals; on a plane and a unit sphere the residuals "
        f"fall {', '.join(f'{x:.1e}' for x in res)} (quadratic)"
    )


# -- the Voronoi surface -------------------------------------------------------------------------------------------
@result(
    "jaiswal2001.theorem",
    method="identity",
    title="The normal of the Voronoi surface",
    source=f"{JAISWAL}, sec. 'Theoretical background', Theorem (after Hermann 1995, Lukacs 1998), Fig. 3",
    printed="the Voronoi surface is a plane normal to vector (p2 - p1) in the neighborhood of p, and the Voronoi "
    "surface at a point p is given by vector (p2 - p1)",
)
def theorem():
    # plane z = 0 (normal up) and the sphere of centre (0, 0, 3), radius 1, normals outward: the Voronoi surface
    # z = |p - c| - 1 is the paraboloid z = (x^2 + y^2)/8 + 1
    # identically in x, y (sympy): on z = (x^2 + y^2)/8 + 1 the distance to the sphere's centre is z + 1, the
    # Voronoi surface is curved, and its gradient is parallel to p2 - p1
    xs, ys = sp.symbols("x y")
    zs = (xs**2 + ys**2) / 8 + 1
    ps, cs = sp.Matrix([xs, ys, zs]), sp.Matrix([0, 0, 3])
    check(sp.expand((ps - cs).dot(ps - cs) - (zs + 1) ** 2) == 0, "not equidistant (symbolic)")
    p2s = cs + (ps - cs) / (zs + 1)
    p1s = sp.Matrix([xs, ys, 0])
    grads = sp.Matrix([-xs / 4, -ys / 4, 1])
    check(all(sp.cancel(e) == 0 for e in grads.cross(p2s - p1s)), "the Voronoi normal is not along p2 - p1 (symbolic)")
    check(sp.diff(zs, xs, 2) != 0, "the Voronoi surface should be curved")
    c = (fmpq(0), fmpq(0), fmpq(3))
    checked = 0
    for _ in range(10):
        x, y = SRC.rational(), SRC.rational()
        z = (x * x + y * y) / 8 + 1
        p = (x, y, z)
        dist = z + 1  # |p - c|, rational on this surface
        check(_dot(_sub(p, c), _sub(p, c)) == dist * dist, "not equidistant")
        p1 = (x, y, fmpq(0))
        p2 = _add(c, _scale(1 / dist, _sub(p, c)))
        grad = (-x / 4, -y / 4, fmpq(1))  # of z - (x^2 + y^2)/8 - 1
        check(_cross(grad, _sub(p2, p1)) == (0, 0, 0), "the Voronoi normal is not along p2 - p1")
        checked += 1
    return Erratum(
        wrong="the Voronoi surface 'is a plane normal to (p2 - p1) in the neighbourhood of p'",
        corrected="the tangent plane of the Voronoi surface at p is normal to p2 - p1 = r (n1 - n2) (the gradient "
        "of d1 - d2); the surface itself is curved unless both base surfaces are planes",
        evidence="the Voronoi surface of the plane z = 0 and the sphere |p - (0, 0, 3)| = 1 (normals outward) is "
        "the paraboloid z = (x^2 + y^2)/8 + 1 (|p - c|^2 = (z + 1)^2 identically), not a plane, and its gradient "
        "(-x/4, -y/4, 1) is parallel to p2 - p1 identically in x, y (sympy); also exactly at "
        f"{checked} random rational points",
        kind="thesis",
    )


@result(
    "jaiswal2001.eq6",
    method="identity",
    title="Tangent of a constant-radius spine: n1 x n2",
    source=f"{JAISWAL}, secs. 'Tracing of the spine curve', 'Constant radius blending', eq. (6)",
    printed=r"p_{k+1}^0 = p_k + \delta\lambda (n_1 \times n_2)/|n_1 \times n_2| (the normal of an offset surface is "
    "parallel to that of the original surface)",
)
def eq6():
    s, r, rho = sp.symbols("s r rho", positive=True)
    v = sp.Symbol("v")
    # a cylinder with rational unit normals (PN parametrization): S = rho (cos, sin, 0) + (0, 0, v), n = -(cos, sin, 0)
    cs, sn = (1 - s**2) / (1 + s**2), 2 * s / (1 + s**2)
    S = sp.Matrix([rho * cs, rho * sn, v])
    n = sp.Matrix([-cs, -sn, 0])
    O = S + r * n
    ok = all(sp.cancel(O.diff(x).dot(n)) == 0 for x in (s, v))
    check(ok, "the offset's tangents are not normal to n")
    # plane z = 0 (normal up) and the sphere of centre (0, 0, 7/5), radius 1, normals outward, R = 1/2: the spine
    # is the circle z = 1/2, |p - c| = 3/2, of radius 6/5
    R = fmpq(1, 2)
    c = (fmpq(0), fmpq(0), fmpq(7, 5))
    rad = fmpq(6, 5)
    check(rad * rad == (1 + R) ** 2 - (c[2] - R) ** 2, "rational spine radius")
    # identically in the circle parameter w (sympy): the spine point is on the offset sphere, and its tangent is
    # parallel to n1 x n2
    w = sp.Symbol("w")
    uw = sp.Matrix([(1 - w**2) / (1 + w**2), 2 * w / (1 + w**2), 0])
    Rs, rads, cw = sp.Rational(1, 2), sp.Rational(6, 5), sp.Matrix([0, 0, sp.Rational(7, 5)])
    pw = sp.Matrix([rads * uw[0], rads * uw[1], Rs])
    check(sp.cancel((pw - cw).dot(pw - cw) - (1 + Rs) ** 2) == 0, "not on the offset sphere (symbolic)")
    n2w = (pw - cw) / (1 + Rs)
    tw = pw.diff(w)
    check(all(sp.cancel(e) == 0 for e in tw.cross(sp.Matrix([0, 0, 1]).cross(n2w))), "tangent not along n1 x n2")
    checked = 0
    for _ in range(6):
        t = SRC.rational()
        u = pyth(t)
        p = (rad * u[0], rad * u[1], R)
        check(_dot(_sub(p, c), _sub(p, c)) == (1 + R) ** 2, "not on the offset sphere")
        tangent = (-u[1], u[0], fmpq(0))
        n1 = (fmpq(0), fmpq(0), fmpq(1))
        n2 = _scale(1 / (1 + R), _sub(p, c))  # outward normal of the sphere at the foot
        check(_cross(tangent, _cross(n1, n2)) == (0, 0, 0), "spine tangent not along n1 x n2")
        checked += 1
    return Proved(
        "symbolic: on the PN cylinder S = rho((1-s^2)/(1+s^2), 2s/(1+s^2), 0) + (0, 0, v) with n = -(cos, sin, 0) "
        "the offset S + r n has tangents normal to n (n . n_s = 0 from |n| = 1), so offsets keep the base normals; "
        "for the spine circle of the plane z = 0 and the sphere of centre (0, 0, 7/5), radius 1, normals outward, "
        "R = 1/2 (rationally parametrized): its tangent is parallel to n1 x n2 identically (sympy.cancel), and "
        f"exactly at {checked} random rational points"
    )


@result(
    "jaiswal2001.concave-radius",
    method="identity",
    title="The blend radius must stay below the smallest concave principal radius",
    source=f"{JAISWAL}, sec. 'Theoretical background' (after Lukacs 1998)",
    printed="the offset surface can be reparameterized identically if r is less than the smallest concave "
    "principal radius of curvature; otherwise the parameterization will be degenerate",
)
def concave_radius():
    s, v, r, rho = sp.symbols("s v r rho")
    cs, sn = (1 - s**2) / (1 + s**2), 2 * s / (1 + s**2)
    cases = []
    # cylinder, normals inward (towards the axis): k = (1/rho, 0)
    S = sp.Matrix([rho * cs, rho * sn, v])
    n = sp.Matrix([-cs, -sn, 0])
    cases.append(("cylinder", S, n, s, v, (1 - r / rho)))
    # sphere by stereographic projection, normals inward: k = (1/rho, 1/rho)
    w = 1 + s**2 + v**2
    S2 = rho * sp.Matrix([2 * s / w, 2 * v / w, (1 - s**2 - v**2) / w])
    n2 = -S2 / rho
    cases.append(("sphere", S2, n2, s, v, (1 - r / rho) ** 2))
    for name, S, n, a, b, factor in cases:
        O = S + r * n
        lhs = O.diff(a).cross(O.diff(b))
        rhs = factor * S.diff(a).cross(S.diff(b))
        check(all(sp.cancel(x) == 0 for x in lhs - rhs), f"{name}: the offset Jacobian factor is not {factor}")
    return Proved(
        "symbolic (sympy.cancel): (S + r n)_s x (S + r n)_v = (1 - 2 H r + K r^2) S_s x S_v, which is "
        "(1 - r/rho) S_s x S_v for the cylinder and (1 - r/rho)^2 S_s x S_v for the sphere of radius rho with "
        "normals towards the centre: the offset degenerates exactly at r = 1/k for a concave principal curvature k"
    )


# -- eq. (5) -------------------------------------------------------------------------------------------------------
@result(
    "jaiswal2001.eq5",
    method="sampled",
    title="The rational blend surface of Farouki and Sverrisson",
    source=f"{JAISWAL}, sec. 'Construction of blend surface', eq. (5)",
    printed=r"S(\lambda,\mu) = (\hat a(1-\mu)^2 + \hat s 2(1-\mu)\mu + \hat b\mu^2)/(w_a(1-\mu)^2 + w_s 2(1-\mu)\mu + "
    r"w_b\mu^2), w_a = w_s = (a-c).(b-c) + r^2, w_b = 2d^2, \hat a = w_a a, \hat s = r^2(a+b) + ((a-c).(b-c) - r^2)c,"
    r" \hat b = 2d^2 b; r and d 'as defined in (Farouki and Sverrisson, 1996)'",
)
def eq5():
    from symgeom.bezier import BezierCurve
    from symgeom.numeric.blend import fs_patch

    checked = 0
    for n1, n2, _sin in random_normal_pairs(8):
        r = SRC.positive()
        c = tuple(SRC.rational() for _ in range(3))
        a = _sub(c, _scale(r, n1))
        b = _sub(c, _scale(r, n2))
        A, B = _sub(a, c), _sub(b, c)
        AB = _dot(A, B)
        s = _scale(1 / (AB + r * r), _add(_scale(r * r, _add(a, b)), _scale(AB - r * r, c)))
        # the middle control point is the intersection of the tangents at a and b
        check(_dot(_sub(s, a), A) == 0 and _dot(_sub(s, b), B) == 0, "s is not on both tangents")
        const = [BezierCurve([list(x), list(x)]) for x in (a, b, c)]
        patch = fs_patch(*const, r * r)
        for mu in (fmpq(1, 3), fmpq(1, 2), fmpq(5, 7)):
            x = patch(fmpq(1, 2), mu)
            check(_dot(_sub(x, c), _sub(x, c)) == r * r, "a point of the section is off the circle")
        # with d != r the section is an ellipse arc, not the ball's circle
        d2 = 4 * r * r
        w = (AB + r * r, AB + r * r, 2 * d2)
        mu = fmpq(1, 2)
        num = _add(
            _add(
                _scale(w[0] * (1 - mu) ** 2, a),
                _scale(2 * (1 - mu) * mu, _add(_scale(r * r, _add(a, b)), _scale(AB - r * r, c))),
            ),
            _scale(2 * d2 * mu * mu, b),
        )
        den = w[0] * (1 - mu) ** 2 + w[1] * 2 * (1 - mu) * mu + w[2] * mu * mu
        x = _scale(1 / den, num)
        check(_dot(_sub(x, c), _sub(x, c)) != r * r, "with d = 2r the section should leave the circle")
        checked += 1
    return Proved(
        f"exact at {checked} random rational configurations (|a - c| = |b - c| = r): the middle control point "
        "s^/w_s = c + r^2 (A + B)/(r^2 + A.B) is the intersection of the tangents at a and b, so the section "
        "meets both base surfaces tangentially; with d = r (the ball radius) every point of the section at mu = "
        "1/3, 1/2, 5/7 lies exactly on the ball's circle (shape invariant w_s^2/(w_a w_b) = cos^2(theta/2)), and "
        "with d = 2r it does not: the formula is the rolling-ball arc for d = r, which the paper leaves to the "
        "reference to define; " + sampled_note(checked, "random configurations (normals, centre, radius)")
    )


# -- eq. (8) -------------------------------------------------------------------------------------------------------
@result(
    "jaiswal2001.eq8",
    method="sampled",
    title="Radius laws r = c/theta (constant arc length) and r = c/tan(theta/2) (constant range distance)",
    source=f"{JAISWAL}, sec. 'Variable radius blending', eq. (8) (after Chuang and Hwang 1997)",
    printed=r"r(\theta) = c/f(\theta), \theta the angle between the two normals; constant arc length r = 1/\theta; "
    r"constant range distance r = 0.5/\tan(\theta/2)",
)
def eq8():
    checked = 0
    for n1, n2, _sin in random_normal_pairs(8):
        c_ = _dot(n1, n2)
        # two planes through the origin with normals n1, n2; the ball of radius r on the bisector
        r = SRC.positive()
        centre = _scale(r / (1 + c_), _add(n1, n2))  # n_i . centre = r
        check(_dot(n1, centre) == r and _dot(n2, centre) == r, "ball centre")
        a, b = _sub(centre, _scale(r, n1)), _sub(centre, _scale(r, n2))
        # the arc from a to b subtends the angle between -n1 and -n2, i.e. the angle between the normals
        check(_dot(_sub(a, centre), _sub(b, centre)) == r * r * c_, "subtended angle")
        # range distance: the contact points lie at distance r tan(theta/2) from the edge line (the origin's line
        # along n1 x n2); tan^2(theta/2) = (1 - c)/(1 + c)
        e = _cross(n1, n2)
        ee = _dot(e, e)
        for p in (a, b):
            perp = _sub(p, _scale(_dot(p, e) / ee, e))
            check(_dot(perp, perp) == r * r * (1 - c_) / (1 + c_), "range distance != r tan(theta/2)")
        checked += 1
    return Proved(
        f"exact at {checked} random pairs of rational planes with a ball of rational radius r: the contact points "
        "are centre - r n_i, so the cross-section arc subtends the angle theta between the normals and has length "
        "r theta (r = c/theta keeps it equal to c), and the contact points lie at distance r tan(theta/2) from the "
        "edge (tan^2(theta/2) = (1 - cos theta)/(1 + cos theta), exactly), so r = c/tan(theta/2) keeps that "
        "'range distance' equal to c; " + sampled_note(checked, "random configurations (normals, radius)")
    )


# -- the algorithm, numerically ------------------------------------------------------------------------------------
def _plane_cone():
    from symgeom.blends.plane_cone import plane_cone_blend

    p = plane_cone_blend("elliptic", 5, 3, 1, "7/20")
    return p.surfaces


@result(
    "jaiswal2001.alg-spine",
    method="numeric",
    title="Algorithm Spine: fourth-order Runge-Kutta from the edge to the spine",
    source=f"{JAISWAL}, sec. 'Obtaining initial point and plane of reference', Algorithm Spine",
    printed="fourth order predictor-corrector method (Runge-Kutta) with dT = (A + 2B + 2C + D)/6; dr initially "
    "(blend radius)/5; rollback and reduced dr on overshoot; return p when R - r < TOL",
)
def alg_spine():
    from symgeom.numeric import FLOAT, Pair, edge_points, face_from, parse_bounds
    from symgeom.numeric.exact_spine import distances_to_curves, exact_spines
    from symgeom.numeric.radius import ConstantRadius
    from symgeom.numeric.spine import rk4_step, spine_from_edge

    s0, s1 = _plane_cone()
    bounds = parse_bounds([[-12, -12, -12], [12, 12, 12]])
    pair = Pair(face_from(s0, bounds=bounds), face_from(s1, bounds=bounds), FLOAT)
    e = edge_points(pair)[0]
    errs = []
    for steps in (5, 10, 20):
        a = e
        for _ in range(steps):
            a = rk4_step(pair, a, 1 / steps)
        errs.append(abs(float(a.r1) - float(a.r2)))
    ratios = [errs[0] / errs[1], errs[1] / errs[2]]
    check(all(8 < q < 40 for q in ratios), f"the RK4 path error does not fall like dr^4: {errs}")
    first, _R = spine_from_edge(pair, e, ConstantRadius(1), 1e-12, point_tol=1e-15)
    d = distances_to_curves([[float(x) for x in first.p]], exact_spines(s0, s1, 1))[0]
    check(d < 1e-12, f"the spine point is {d} from the exact spine")
    return Proved(
        "on Dahl's elliptic plane/cone configuration (a, b, R, v0) = (5, 3, 1, 7/20): the Runge-Kutta path of "
        f"dp/dr = (n1 + n2)/(1 + n1 . n2) from an edge point to r = 1 leaves the Voronoi surface by |r1 - r2| = "
        f"{errs[0]:.2e}, {errs[1]:.2e}, {errs[2]:.2e} for dr = 1/5, 1/10, 1/20 (ratios {ratios[0]:.1f}, "
        f"{ratios[1]:.1f}: fourth order); Algorithm Spine with the refinement ends {d:.1e} from the exact spine"
    )


@result(
    "jaiswal2001.variable-iteration",
    method="numeric",
    title="The variable-radius iteration converges to the radius constraint",
    source=f"{JAISWAL}, sec. 'Variable radius blending'",
    printed="again calculate the step size dr as dr equal to the difference of radius of blend evaluated at this "
    "point and the distance of this point from both the base surfaces. This iteration is continued till we "
    "converge to radius satisfying the constraint",
)
def variable_iteration():
    from symgeom.exact import exact
    from symgeom.laguerre import Cone
    from symgeom.numeric import FLOAT, Pair, face_from, march, parse_bounds
    from symgeom.numeric.radius import parse_radius_law
    from symgeom.numeric.spine import correct, target_radius

    h = exact("sqrt(3)/2")
    A = Cone([0, 0, 0, -2], [1, 0, 0, -2])
    Bc = Cone([0, 0, 0, -1], [exact("1/2"), 0, h, -1])
    bounds = parse_bounds([[-6, -6, -6], [6, 6, 6]])
    f1, f2 = face_from(A, bounds=bounds), face_from(Bc, bounds=bounds)
    law = parse_radius_law("arc-length:1")
    m = march(f1, f2, law, tolerance=1e-5)
    pair = Pair(f1, f2, FLOAT)
    worst = 0.0
    for smp in m.samples[::6]:
        r = float(target_radius(law, smp.a, FLOAT)) * 1.05
        b = correct(pair, smp.a, r, 1e-14)
        gs = []
        for _ in range(40):
            g = float(target_radius(law, b, FLOAT)) - r
            gs.append(abs(g))
            if abs(g) < 1e-13:
                break
            r += g
            b = correct(pair, b, r, 1e-14)
        check(gs[-1] < 1e-12, "the paper's iteration did not converge")
        worst = max([worst] + [gs[i + 1] / gs[i] for i in range(len(gs) - 1) if gs[i] > 1e-11])
    return Proved(
        "the iteration r <- rho(theta(p(r))) is a fixed-point iteration; it converges iff |rho'(theta) dtheta/dr| "
        "< 1 along the spine. On the paper's example (cylinders of radii 2 and 1 at 60 degrees, r = 1/theta) it "
        f"converged from 5 % off at every tested spine point with contraction factor at most {worst:.2f}; "
        "symgeom solves the same equation by the secant method, which needs no contraction"
    )


def _cylinders_ssi():
    from symgeom.laguerre import Cone
    from symgeom.numeric import face_from, parse_bounds

    bounds = parse_bounds([[-6, -6, -6], [6, 6, 6]])
    A = Cone([0, 0, 0, -2], [1, 0, 0, -2])
    B = Cone([0, 0, 0, "-3/2"], [0, 1, 0, "-3/2"])
    return face_from(A, bounds=bounds), face_from(B, bounds=bounds)


@result(
    "jaiswal2001.fig13",
    method="numeric",
    title="The intersection curve as the blend of radius 0",
    source=f"{JAISWAL}, sec. 'Results', Fig. 13",
    printed="two intersecting cylinders of radius 2.0 and 1.5 ... the maximum variation of r from zero is about "
    "2 x 10^-4",
)
def fig13():
    from symgeom.numeric import FLOAT, Pair, march
    from symgeom.numeric.residuals import point_residuals

    f1, f2 = _cylinders_ssi()
    m = march(f1, f2, 0, tolerance=1e-6, components="all")
    res = point_residuals(m.samples, m.law, Pair(f1, f2, FLOAT), recheck_dps=40, recheck_count=60)
    worst = max(res["recomputed"]["max_abs_distance1_minus_r"], res["recomputed"]["max_abs_distance2_minus_r"])
    check(len(m.branches) == 2 and all(b.closed for b in m.branches), "expected two closed loops")
    check(worst < 2e-4, "the paper's bound does not hold")
    return Proved(
        f"symgeom marches both loops ({sum(len(b.samples) for b in m.branches)} points) of the intersection of "
        f"the cylinders of radii 2 and 3/2 with perpendicular axes; the distances of the points from both "
        f"cylinders, recomputed at 40 digits, are at most {worst:.1e} (the paper: about 2e-4)"
    )


@result(
    "jaiswal2001.fig12",
    method="numeric",
    title="Normal continuity along the trimlines",
    source=f"{JAISWAL}, sec. 'Results', Figs. 11, 12",
    printed="variable radius blending between two cylinders intersecting perpendicularly, r(theta) = "
    "0.5/tan(theta/2) ... an accuracy up to 10^-16 has been achieved",
)
def fig12():
    import math

    from symgeom.laguerre import Cone
    from symgeom.numeric import FLOAT, Pair, face_from, parse_bounds
    from symgeom.numeric.fit import fit_branch
    from symgeom.numeric.march import march
    from symgeom.numeric.radius import parse_radius_law
    from symgeom.numeric.residuals import fitted_residuals

    bounds = parse_bounds([[-6, -6, -6], [6, 6, 6]])
    f1 = face_from(Cone([0, 0, 0, -2], [1, 0, 0, -2]), bounds=bounds)
    f2 = face_from(Cone([0, 0, 0, -1], [0, 1, 0, -1]), bounds=bounds)
    law = parse_radius_law("range:1/2")
    m = march(f1, f2, law, tolerance=1e-6)
    worst = 0.0
    for s in m.samples:
        a = s.a
        for f, n in ((a.f1, a.n1), (a.f2, a.n2)):
            ball = [(float(x) - float(y)) / float(s.radius) for x, y in zip(a.p, f.point)]
            nb = [float(x) for x in n]
            cr = _cross(ball, nb)
            worst = max(worst, math.atan2(math.sqrt(_dot(cr, cr)), _dot(ball, nb)))
    fb = fit_branch(Pair(f1, f2, FLOAT), law, m.branches[0], 1e-6)
    fr = fitted_residuals(Pair(f1, f2, FLOAT), law, fb)
    fitted = max(fr["normal_angle_trimline1_max"], fr["normal_angle_trimline2_max"])
    check(worst < 1e-14, f"ball and base normals differ by {worst} at the marched points")
    check(fitted < 1e-3, f"the fitted blend's normals differ by {fitted}")
    return Proved(
        f"at the {len(m.samples)} marched points the ball's normal at each contact point and the base normal differ "
        f"by at most {worst:.1e} rad (rounding level, as the paper's 1e-16); between the points the fitted eq. (5) "
        f"surface (tolerance 1e-6) deviates by at most {fitted:.1e} rad, limited by the fit, not by the march"
    )


__all__: list[str] = []
