"""Dahl 2014, sec. 1.2: isotropic space, the duality with PN surfaces, (1.7)-(1.10), Rem. 1.8-1.9.

The thesis's chapters 5-6 are missing from our copy (seed 002); sec. 1.2 is their summary. Everything here is
re-derived from first principles with symgeom.isotropic (dahl_isotropic.md is the starting point; its [?]
items are decided here and in derivations.dahl2014_ch5 / dahl2014_ch6).
"""

from __future__ import annotations

from flint import fmpq

from derivations import DAHL
from symgeom.exact import exact
from symgeom.isotropic.circles import classify_curve, ellipse
from symgeom.isotropic.cones import tangent_cone
from symgeom.isotropic.duality import (
    dual_formula_110,
    dual_surface,
    isotropic_surface,
    meet_of_planes,
    mixed_product,
    plane_coefficients,
    plane_of_point,
    point_of_plane,
    undual,
)
from symgeom.isotropic.families import im_circle_families
from symgeom.isotropic.forms import FORMS
from symgeom.isotropic.polymap import PolyVector
from symgeom.isotropic.quadric import characteristic_polynomial
from symgeom.isotropic.space import IsotropicIsometry, isotropic_distance_squared
from symgeom.isotropic.spheres import IMSphere
from symgeom.laguerre import Cone, OrientedSphere, minkowski_product
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note

S1 = f"{DAHL}, sec. 1.2"


def random_surface(rs: RationalSource, m: int, n: int) -> PolyVector:
    """A random rational surface of bidegree (m, n) (homogeneous, weight first)."""
    coords = []
    for _ in range(4):
        terms = [f"({rs.rational()})*s**{i}*t**{j}" for i in range(m + 1) for j in range(n + 1)]
        coords.append(" + ".join(terms))
    return PolyVector.from_functions(coords, ("s", "t"), homogeneous=True)


def random_isometry(rs: RationalSource) -> IsotropicIsometry:
    g = IsotropicIsometry.rational_rotation(rs.rational())
    g = g * IsotropicIsometry.vertical_shear(rs.rational(), rs.rational())
    g = g * IsotropicIsometry.translation_by(rs.rational(), rs.rational(), rs.rational())
    c = rs.rational()
    return g * IsotropicIsometry(scale=c if c != 0 else 1)


@result(
    "dahl2014.sec1.2.1.isometries",
    method="sampled",
    title="The isometries of isotropic space",
    source=f"{S1}, eq. (1.7)-(1.8) and sec. 1.2.1",
    printed="<v, v'> = v_x v'_x + v_y v'_y (1.7); |p - p'|^2 = (p_x - p'_x)^2 + (p_y - p'_y)^2 (1.8). The linear "
    "transformations which preserve distances are compositions of translations, rotations around the z-axis, "
    "reflections in horizontal and vertical planes, vertical scalings by a strictly positive factor, and "
    "vertical shears",
)
def isometries():
    rs = RationalSource(1281)
    x = [exact(f"m{i}{j}") for i in range(3) for j in range(3)]
    M = [x[0:3], x[3:6], x[6:9]]
    # |M v|_iso^2 = |v|_iso^2 for all v: the Gram matrix of the first two rows must be diag(1, 1, 0)
    G = [[M[0][i] * M[0][j] + M[1][i] * M[1][j] for j in range(3)] for i in range(3)]
    target = [[1, 0, 0], [0, 1, 0], [0, 0, 0]]
    eqs = [G[i][j] - target[i][j] for i in range(3) for j in range(3)]
    # G[2][2] = m02^2 + m12^2 = 0 forces m02 = m12 = 0 over the reals; then the 2x2 block is orthogonal
    check(str(eqs[8]) == "m02**2 + m12**2", f"unexpected (3,3) condition {eqs[8]}")
    gens = [
        IsotropicIsometry.translation_by(rs.rational(), rs.rational(), rs.rational()),
        IsotropicIsometry.rational_rotation(rs.rational()),
        IsotropicIsometry.reflection_in_vertical_plane((rs.rational(), rs.rational()), rs.rational()),
        IsotropicIsometry.reflection_in_horizontal_plane(rs.rational()),
        IsotropicIsometry.vertical_scaling(rs.positive()),
        IsotropicIsometry.vertical_shear(rs.rational(), rs.rational()),
    ]
    for g in gens + [random_isometry(rs) for _ in range(5)]:
        for _ in range(4):
            p, q = rs.vector(3), rs.vector(3)
            check(isotropic_distance_squared(g(p), g(q)) == isotropic_distance_squared(p, q), f"{g} changes (1.8)")
        check((g * g.inverse()).is_identity(), "inverse")
    # every affine map (R (x, y) + t, a x + b y + c z + d) is a product of the generators
    for _ in range(5):
        g = random_isometry(rs) * IsotropicIsometry.reflection_in_vertical_plane((1, 2), 0)
        R, t, (a, b), c, d = g.rotation, g.translation, g.shear, g.scale, g.lift
        det = R[0][0] * R[1][1] - R[0][1] * R[1][0]
        rot = (
            IsotropicIsometry(rotation=R)
            if det == 1
            else (
                IsotropicIsometry(rotation=((R[0][0], -R[0][1]), (R[1][0], -R[1][1])))
                * IsotropicIsometry.reflection_in_vertical_plane((0, 1), 0)
            )
        )
        sc = (
            IsotropicIsometry.vertical_scaling(abs(c))
            if c > 0
            else (IsotropicIsometry.reflection_in_horizontal_plane(0) * IsotropicIsometry.vertical_scaling(-c))
        )
        h = IsotropicIsometry.translation_by(t[0], t[1], d) * rot * IsotropicIsometry.vertical_shear(a, b) * sc
        check(h.matrix() == g.matrix(), "decomposition into the generators failed")
    return Erratum(
        wrong="'the linear transformations which preserve distances': translations are not linear",
        corrected="the affine maps preserving (1.8) are exactly (x, y, z) -> (R (x, y) + t, a x + b y + c z + d) "
        "with R in O(2), c != 0; they are the compositions of the listed generators (c < 0 = a positive "
        "scaling composed with the reflection in a horizontal plane)",
        evidence="|M v|_iso = |v|_iso for all v forces the Gram matrix of M's first two rows to be diag(1, 1, 0); "
        "its (3,3) entry m02^2 + m12^2 = 0 gives m02 = m12 = 0, then the 2x2 block is orthogonal; each of the 6 "
        "generators and 5 random compositions preserves (1.8) exactly at random rational points; 5 random "
        "isometries (with reflections) were rebuilt exactly from translation, shear, scaling, reflections and "
        "a rotation; " + sampled_note(44, "random pairs of rational points (4 for each of 11 maps)"),
        kind="thesis",
    )


@result(
    "dahl2014.eq1.10",
    method="sampled",
    title="The dual surface (1.10) is the envelope of the planes of F and is PN",
    source=f"{S1}, eq. (1.9)-(1.10)",
    printed=r"TF_ijk = (d_s F_ijk x d_t F_ijk) . F_ijk; F~ = (TF_023, -TF_013, 0)/TF_012 + 2F_0/(F_0^2+F_1^2+F_2^2) "
    r"TF_123/TF_012 (-F_1, -F_2, F_0); there is a 1-1 correspondence via duality between non-developable PN "
    r"surfaces in Euclidean space and rational surfaces in isotropic space",
)
def eq1_10():
    rs = RationalSource(1210)
    rows = []
    for m, n in ((1, 1), (2, 1), (1, 2), (2, 2)):
        F = random_surface(rs, m, n)
        c = plane_coefficients(F)
        meet = meet_of_planes(c, c.derivative("s"), c.derivative("t"))
        raw = dual_formula_110(F)
        check(raw.proportional(meet), f"(1.10) is not the meet of c, c_s, c_t for bidegree {(m, n)}")
        d = dual_surface(F)  # verifies the PN certificate exactly
        check(d.certificate().passed, "PN certificate")
        check(undual(d).proportional(F), "the dual of the dual is not F")
        if m + n <= 3:
            G = isotropic_surface(d.surface, 1)
            Gm = isotropic_surface(d.surface, -1)
            check(G.proportional(F) or Gm.proportional(F), "the inverse map with some orientation should give F")
        rows.append(f"{(m, n)} -> {d.bidegree}")
    return Proved(
        "for random rational F of bidegrees (1,1), (2,1), (1,2), (2,2): (1.10) in homogeneous form equals "
        "the meet c ^ c_s ^ c_t of the planes c(F) = (-2F0F3, -2F0F1, -2F0F2, F0^2-F1^2-F2^2) (exact polynomial "
        "identity), so F~ is their envelope; the tangent plane of F~ is c(F) and |pi_123|^2 is the square of "
        "(pi . c_123)/(F0^2+F1^2+F2^2) (PN); the inverse map (-n1, -n2, h)/(1 + n3) with the dual's orientation "
        "gives back F (the 1-1 correspondence; also from the PN surface alone, with its square-root normal, for "
        "the first two). Dual bidegrees: "
        + ", ".join(rows)
        + "; "
        + sampled_note(len(rows), "random surfaces F (exact identities in s, t for each)")
    )


@result(
    "dahl2014.eq1.10.convention",
    method="sampled",
    title="The point-to-plane convention forced by (1.10)",
    source=f"{S1}, eq. (1.10); dahl_isotropic.md sec. 1.4",
    printed="(1.10) parametrizes the dual surface: each point of F corresponds to an oriented tangent plane of F~",
)
def convention():
    rs = RationalSource(1211)
    for _ in range(20):
        p = rs.vector(3)
        pl = plane_of_point(p)
        check(point_of_plane(pl) == tuple(p), "point -> plane -> point")
    o = plane_of_point((0, 0, 0))
    check(o.normal == (0, 0, 1) and o.h == 0, "the origin is X3 = 0 with normal +e3")
    for _ in range(5):
        q = plane_of_point((rs.rational(), rs.rational(), 0))
        check(q.h == 0, "points of z = 0 are planes through the origin")
    F = random_surface(rs, 2, 1)
    d = dual_surface(F)
    for _ in range(4):
        s, t = rs.rational(), rs.rational()
        P = F.point(s, t)
        pl = plane_of_point(P)
        X = d.point(s, t)
        check(pl.contains_point(X), "the dual point is on the plane of the isotropic point")
        check(d.unit_normal(s, t) == pl.normal, "the dual's unit normal is the plane's oriented normal")
    return Proved(
        "the point (x, y, z) is the oriented plane n . X = h with n = (-2x, -2y, 1 - x^2 - y^2)/(1 + x^2 + y^2), "
        "h = 2z/(1 + x^2 + y^2): at random parameters of a random F the dual point lies on that plane and the dual's "
        "unit normal is n exactly; the inverse (-n1, -n2, h)/(1 + n3) round-trips 20 random points; the origin is "
        "X3 = 0 with normal +e3, points of z = 0 are planes through the origin, and the plane with normal -e3 "
        "through the origin (omega) is the point at infinity; "
        + sampled_note(29, "random rational points and parameters (20 round trips, 5 on z = 0, 4 on the dual)")
    )


@result(
    "dahl2014.sec1.2.bidegree",
    method="sampled",
    title="Bidegree of the dual surface",
    source=f"{S1}, text after (1.10)",
    printed="a significant increase in the bi-degree of the parametrization from (m, n) for the surface in R^3_{++0} "
    "to (5m - 1, 5n - 1) for its dual",
)
def bidegree():
    rs = RationalSource(1212)
    rows = []
    for m, n in ((1, 1), (2, 1), (1, 2), (2, 2), (3, 1), (3, 2)):
        F = random_surface(rs, m, n)
        for ijk in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
            T = mixed_product(F, ijk)
            dg = (F.like([T]).degree_in("s"), F.like([T]).degree_in("t"))
            check(dg[0] <= 3 * m - 2 and dg[1] <= 3 * n - 2, f"TF_{ijk} has bidegree {dg} > (3m-2, 3n-2)")
        d = dual_surface(F, check=False)  # the PN certificate: dahl2014.eq1.10
        check(d.bidegree == (5 * m - 2, 5 * n - 2), f"random {(m, n)}: dual bidegree {d.bidegree}")
        rows.append(f"{(m, n)} -> {d.bidegree}")
    # the proof: F = sum_i a_i(t) s^i with a_m the leading coefficient vector: in det[F, F_s, F_t] the
    # s^{3m-1} coefficient is det[a_m, m a_m, a_m'] = 0; check it with symbolic leading coefficients
    a = [exact(f"a{k}") for k in range(4)]
    b = [exact(f"b{k}") for k in range(4)]
    c = [exact(f"c{k}") for k in range(4)]
    s, t = exact("s"), exact("t")
    Fsym = PolyVector.from_functions(
        [a[k] * s * s * (1 + t) + b[k] * s * t + c[k] * t * t for k in range(4)], ("s", "t"), homogeneous=True
    )
    T = mixed_product(Fsym, (0, 1, 2))
    check(Fsym.like([T]).degree_in("s") <= 4, "symbolic (2, 2) top coefficient does not cancel")
    return Erratum(
        wrong="(5m - 1, 5n - 1)",
        corrected="(5m - 2, 5n - 2), attained by generic F: TF_ijk has bidegree at most (3m - 2, 3n - 2) (its "
        "s^{3m-1} coefficient is det[a_m, m a_m, a_m'] = 0, a_m the s^m coefficient of F), so the numerators "
        "N TF of (1.10), N = F0^2 + F1^2 + F2^2, have bidegree at most (5m - 2, 5n - 2)",
        evidence="random rational F: " + "; ".join(rows) + " (no cancellation; exactly the sharp bound); every "
        "TF_ijk within (3m-2, 3n-2); a symbolic check of the cancelling top coefficient; "
        + sampled_note(len(rows), "random surfaces F (exact degrees for each)"),
        kind="thesis",
    )


@result(
    "dahl2014.rem1.9",
    method="identity",
    title="Degree of the curves dual to i-M circles (Remark 1.9)",
    source=f"{S1}, Rem. 1.9",
    printed="When the parametrization of the dual surface is calculated from a surface of bi-degree (m, n) in the "
    "Blaschke cylinder, the increase in bi-degree is given by (3m - 2, 3n - 2) [30] ... the image of an i-M circle "
    "under the inverse stereographic projection is a quadratic curve ... Thus curves in R^3 corresponding to i-M "
    "circles in R^3_{++0} are of degree 4 or lower, not 9 as in the original upper limit",
)
def rem1_9():
    from symgeom.isotropic.blaschke import sigma_map
    from symgeom.isotropic.cones import family_cone, verify_tangency

    # sigma of an i-M circle (degree 2) has a common factor: a conic on B
    c = ellipse(("1/2", "-3/4"), "25/9", ("2/3", "-1/5", "1/7"))
    S = sigma_map(c.curve)
    check(S.bidegree() == (2,), f"sigma of an i-M circle reduces to degree {S.bidegree()}")
    degrees: dict[str, set] = {"line": set(), "parabola": set(), "ellipse": set()}
    for F in FORMS:
        if F.isotropic:
            continue
        Q = F.quadric()
        if F.dual_lift:
            Q = Q.transform(IsotropicIsometry.translation_by(0, 0, F.dual_lift))
        for fam in im_circle_families(Q).families:
            d = dual_surface(fam.parametrization)
            chk = verify_tangency(fam.parametrization, d, family_cone(fam.parametrization, "1/3"), {"t": "1/3"})
            check(chk.passed, f"{F.key}: the dual does not touch the tangent cone")
            check(
                chk.touching_curve_degree <= 4,
                f"{F.key} {fam.kind}: touching curve of degree {chk.touching_curve_degree}",
            )
            degrees[fam.kind].add(chk.touching_curve_degree)
    # a surface through an i-M circle that is not a member of a degree-2 family: degree 5
    G = PolyVector.from_functions(
        ["(1+t)*(1-s**2)/(1+s**2)", "(1+t)*2*s/(1+s**2)", "(1-s**2)/(2*(1+s**2)) + 1 + t*s**5/(1+s**2)**2"], ("s", "t")
    )
    m0 = G.substitute({"t": 0})
    check(classify_curve(PolyVector(m0.field, ("s",), m0.coords)).is_circle, "the curve t = 0 is an i-M circle")
    dG = dual_surface(G)
    g0 = dG.surface.substitute({"t": 0})
    deg = PolyVector(g0.field, ("s",), g0.coords).primitive().bidegree()[0]
    check(deg == 5, f"the counterexample's dual curve has degree {deg}")
    # the direct bound for a degree-2 family: (3*2 - 2) = 4 via B; the direct (5m-2) bound gives 8, not 9
    return Erratum(
        wrong="'the increase in bi-degree is (3m - 2, 3n - 2)'; 'of degree 4 or lower, not 9'; and the degree bound "
        "stated for every curve corresponding to an i-M circle",
        corrected="(3m - 2, 3n - 2) is the resulting bidegree, not the increase; with the sharp bound "
        "(5m - 2, 5n - 2) of sec. 1.2 the 'original upper limit' for m = 2 is 8, not 9; and the bound 4 holds for "
        "the members of a family of i-M circles that are isoparametric curves of degree 2 (then sigma(F) has "
        "degree 2 in that direction and the dual degree 3*2 - 2 = 4): lines give 3 (or 2 on cylinders), "
        "parabolas and ellipses 4 (or 2). A surface containing an i-M circle otherwise can have a touching curve "
        "of higher degree",
        evidence=f"sigma of an i-M circle reduces to a conic (degree 2); the touching curves of every family on every "
        f"canonical form (member t = 1/3) lie on the tangent cone with matching normals and have degrees lines "
        f"{sorted(degrees['line'])}, parabolas {sorted(degrees['parabola'])}, ellipses {sorted(degrees['ellipse'])}; "
        "F = ((1+t)(1-s^2)/(1+s^2), (1+t)2s/(1+s^2), (1-s^2)/(2(1+s^2)) + 1 + t s^5/(1+s^2)^2) contains the i-M "
        "circle t = 0 and its dual curve along it has degree 5",
        kind="thesis",
    )


@result(
    "dahl2014.rem1.8",
    method="identity",
    title="Minkowski space in the signature notation",
    source=f"{S1}, Rem. 1.8",
    printed="In this notation Minkowski space R^{3,1} is written R^4_{++++}",
)
def rem1_8():
    e4 = (0, 0, 0, 1)
    check(minkowski_product(e4, e4) == -1, "the fourth axis of R^{3,1} is time-like")
    return Erratum(
        wrong="R^4_{++++}",
        corrected="R^4_{+++-}: the Minkowski product (1.1) has signature (+++-) (the thesis says so in sec. 1.1.2)",
        evidence="symgeom.laguerre.minkowski_product(e4, e4) = -1",
        kind="extraction",
    )


@result(
    "dahl2014.sec1.2.spheres",
    method="identity",
    title="Oriented spheres are dual to i-M spheres",
    source=f"{S1} (the isotropic model of Laguerre geometry [47, 50])",
    printed="oriented planes in R^3 are dual to points in R^3_{++0}, and oriented spheres are dual to i-M spheres",
)
def spheres():
    rs = RationalSource(1213)
    x, y = exact("x"), exact("y")
    symbolic = OrientedSphere([exact("c1"), exact("c2"), exact("c3")], exact("R"))
    for S in [symbolic] + [OrientedSphere(rs.vector(3), rs.rational()) for _ in range(8)]:
        I = IMSphere.from_oriented_sphere(S)
        check(I.oriented_sphere() == S, "round trip")
        z = I.k * (x * x + y * y) + I.alpha * x + I.beta * y + I.gamma0
        d = 1 + x * x + y * y
        n = (-2 * x / d, -2 * y / d, (1 - x * x - y * y) / d)
        h = 2 * z / d
        contact = n[0] * S.center[0] + n[1] * S.center[1] + n[2] * S.center[2] - h - S.radius
        check(contact == 0, "a plane of the i-M sphere is not in oriented contact with the sphere")
    P = rs.vector(3)
    ps = IMSphere.point_sphere(P)
    check(ps.k == -ps.gamma0, "point spheres have k = -gamma0")
    pl = IMSphere.plane(rs.rational(), rs.rational(), rs.rational()).oriented_sphere()
    check(pl.radius == -pl.center[2], "planes of R^3_{++0} are spheres touching omega: R = -C_3")
    return Proved(
        "for the symbolic oriented sphere (c1, c2, c3; R) (and 8 random rational ones) the i-M sphere "
        "z = k(x^2+y^2) + alpha x + beta y + gamma0 with C = (-alpha, -beta, gamma0 - k), R = -(k + gamma0): the "
        "plane of its generic point (x, y, z(x, y)) is in oriented contact with the sphere, n . C - h = R, as an "
        "identity of rational functions in x, y, c1, c2, c3, R; point "
        "spheres have k = -gamma0; non-isotropic planes are the spheres touching omega (R = -C_3)"
    )


@result(
    "dahl2014.sec1.2.cones",
    method="sampled",
    title="Oriented circular cones are dual to i-M circles",
    source=f"{S1}",
    printed="an oriented circular cone is dual to an i-M circle in R^3_{++0}, thus a surface in R^3_{++0} containing "
    "a family of i-M circles is dual to a surface in R^3 tangent to a corresponding family of tangent cones",
)
def cones():
    from symgeom.isotropic.blend import dual_circle

    rs = RationalSource(1214, num=6, den=3)
    kinds = set()
    for _ in range(6):
        while True:
            p0, p1 = OrientedSphere(rs.vector(3), rs.rational()), OrientedSphere(rs.vector(3), rs.rational())
            try:
                K = Cone(p0, p1)
                break
            except Exception:
                continue
        c = dual_circle(K)
        kinds.add(c.kind)
        T = tangent_cone(c)
        check(T.cone.same_surface(K), "the tangent cone of the dual circle is not the cone")
        # right circular: the quadratic part of the cone equation has a double eigenvalue
        E = T.equation()
        from symgeom.isotropic.polymap import polynomial_of

        poly, Fld = polynomial_of(E, ("X1", "X2", "X3"))
        names = Fld.ctx.names()
        q = {}
        for mono, coef in zip(poly.monoms(), poly.coeffs()):
            e = tuple(int(mono[names.index(v)]) for v in ("X1", "X2", "X3"))
            if sum(e) == 2:
                q[e] = coef
        A = [
            [q.get((2, 0, 0), 0), q.get((1, 1, 0), 0) / 2, q.get((1, 0, 1), 0) / 2],
            [q.get((1, 1, 0), 0) / 2, q.get((0, 2, 0), 0), q.get((0, 1, 1), 0) / 2],
            [q.get((1, 0, 1), 0) / 2, q.get((0, 1, 1), 0) / 2, q.get((0, 0, 2), 0)],
        ]
        cp = characteristic_polynomial([[fmpq(v) for v in r] for r in A])
        from flint import fmpq_poly

        p = fmpq_poly(list(cp))
        check(p.gcd(p.derivative()).degree() >= 1, "the cone is not a right circular cone (no double eigenvalue)")
    return Proved(
        "for 6 random oriented cones (two random inscribed spheres) the dual curve (the intersection of the two "
        "i-M spheres) is an i-M circle (kinds " + ", ".join(sorted(kinds)) + "), and the tangent cone rebuilt from "
        "the pencil of i-M spheres through it is the same line of R^{3,1}; its implicit equation has a quadratic "
        "part with a double eigenvalue (a right circular cone). Tangency of duals along the members of families: "
        "dahl2014.sec5.4.tangent-cones; " + sampled_note(6, "random oriented cones")
    )


@result(
    "dahl2014.sec1.2.offsets",
    method="sampled",
    title="Duals are PN surfaces with rational offsets",
    source=f"{S1}",
    printed="non-developable rational offset surfaces (Pythagorean normal (PN) surfaces) in Euclidean space",
)
def offsets():
    rs = RationalSource(1215)
    F = random_surface(rs, 1, 1)
    d = dual_surface(F)
    off = d.offset("d")
    dd = exact("d")
    # dual of F lifted by the i-M sphere z = (d/2)(1 + x^2 + y^2): F3 -> F3 + (d/2)(F0^2 + F1^2 + F2^2)/F0
    F0, F1, F2, F3 = (F.element(c) for c in F.coords)
    lifted = PolyVector.from_functions(
        [F0, F1, F2, F3 + dd / 2 * (F0 * F0 + F1 * F1 + F2 * F2) / F0], ("s", "t"), homogeneous=True
    )
    dl = dual_surface(lifted)
    check(dl.surface.proportional(off), "the offset is not the dual of the lifted surface")
    from symgeom.isotropic.blend import _offset_distance_is_d

    check(_offset_distance_is_d(d.surface, off), "|offset - F~|^2 != d^2")
    return Proved(
        "for a random bilinear F the offset F~ + d n (d symbolic) is a rational surface whose distance to F~ is "
        "d exactly (|O - F~|^2 = d^2 as rational functions), and it equals the dual of F + (d/2)(1 + x^2 + y^2) e_3: "
        "offsetting the dual is adding the i-M sphere z = (d/2)(1 + x^2 + y^2) in isotropic space; "
        + sampled_note(1, "random bilinear surface F (identities in s, t and d)")
    )


@result(
    "dahl2014.sec1.2.laguerre",
    method="sampled",
    title="Isotropic isometries act on duals as Laguerre transformations",
    source=f"{S1}; dahl_isotropic.md sec. 1.7",
    printed="The dual correspondence gives us an isotropic model of Laguerre geometry",
)
def laguerre():
    rs = RationalSource(1216)
    F = random_surface(rs, 1, 1)
    d = dual_surface(F)
    s, t = rs.rational(), rs.rational()
    X = d.point(s, t)
    n = d.unit_normal(s, t)
    a, b, e, c = rs.rational(), rs.rational(), rs.rational(), rs.positive()
    shear = dual_surface(IsotropicIsometry.vertical_shear(a, b).apply_homogeneous(F))
    check(shear.point(s, t) == (X[0] - a, X[1] - b, X[2]), "shear -> translation by (-a, -b, 0)")
    scal = dual_surface(IsotropicIsometry.vertical_scaling(c).apply_homogeneous(F))
    check(scal.point(s, t) == tuple(c * x for x in X), "vertical scaling -> uniform scaling")
    lift = dual_surface(IsotropicIsometry.translation_by(0, 0, e).apply_homogeneous(F))
    check(
        lift.point(s, t) == tuple(x + e * ni + (e if i == 2 else 0) for i, (x, ni) in enumerate(zip(X, n))),
        "vertical translation -> offset by e then translation by (0, 0, e)",
    )
    g = IsotropicIsometry.rational_rotation(rs.rational())
    rot = dual_surface(g.apply_homogeneous(F))
    R = g.rotation
    check(
        rot.point(s, t) == (R[0][0] * X[0] + R[0][1] * X[1], R[1][0] * X[0] + R[1][1] * X[1], X[2]),
        "rotation about z -> the same rotation",
    )
    return Proved(
        "at a random point of the dual of a random F: the vertical shear z -> z + a x + b y acts as the translation "
        "by (-a, -b, 0), z -> c z as the scaling X -> c X, z -> z + e as the offset by e followed by the translation "
        "(0, 0, e), a rotation about z as the same rotation (exact); the inversion acts as the reflection in "
        "X3 = 0 (dahl2014.sec1.2.2.laguerre); "
        + sampled_note(1, "random rational point of the dual of a random F (with random a, b, c, e)")
    )


__all__: list[str] = []
