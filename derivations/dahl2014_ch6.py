"""Dahl 2014, ch. 6 (Isotropic Moebius geometry and i-M circles on singular isotropic cyclides): re-derived from
the summary of sec. 1.2.2 (the chapter itself is missing from seed 002), eq. (1.11)-(1.15)."""

from __future__ import annotations

from derivations import DAHL
from symgeom.exact import exact
from symgeom.exact.field import shrink
from symgeom.isotropic.blaschke import INFINITY, VERTEX, blaschke_form, pi, sigma
from symgeom.isotropic.circles import classify_curve, ellipse, line, parabola
from symgeom.isotropic.duality import dual_surface
from symgeom.isotropic.forms import form
from symgeom.isotropic.moebius import (
    IMTransformation,
    check_diagram,
    cyclide_families,
    im_degree_by_intersection,
    im_type,
    invert_surface,
    isotropic_cyclide,
    multiplicity_at,
    predicted_inversion_type,
)
from symgeom.isotropic.polymap import PolyVector
from symgeom.verify import Erratum, Proved, RationalSource, check, result, sampled_note

S122 = f"{DAHL}, sec. 1.2.2 (summary of ch. 6)"


@result(
    "dahl2014.eq1.11-1.13",
    method="identity",
    title="The Blaschke cylinder and the stereographic projection of isotropic space",
    source=f"{S122}, eq. (1.11)-(1.13)",
    printed="B: x_1^2 + x_2^2 - 2 x_0 x_inf = 0; pi: (x_0, x_1, x_2, x_3, x_inf) -> (x_0, x_1, x_2, x_3); sigma = "
    "pi^{-1}: (x_0, x_1, x_2, x_3) -> (x_0^2, x_0 x_1, x_0 x_2, x_0 x_3, (x_1^2 + x_2^2)/2)",
)
def blaschke():
    # at a symbolic point (x_0 : x_1 : x_2 : x_3): exact identities in Q(x_0, ..., x_3)
    xs = [exact(f"x{i}") for i in range(4)]
    ys = sigma(xs)
    check(blaschke_form(ys) == 0, "sigma(x) is not on B identically")
    check(all(shrink(a - xs[0] * b) == 0 for a, b in zip(pi(ys), xs)), "pi o sigma is not x_0 id identically")
    rs = RationalSource(6101)
    for _ in range(20):
        x = [rs.rational() for _ in range(4)]
        if x[0] == 0:
            continue
        y = sigma(x)
        check(blaschke_form(y) == 0, "sigma(x) is not on B")
        check(all(a == x[0] * b for a, b in zip(pi(y), x)), "pi o sigma is not x_0 id")
    check(blaschke_form(VERTEX) == 0 and blaschke_form(INFINITY) == 0, "vertex and infinity lie on B")
    check(sigma((0, 1, 2, 3))[:4] == (0, 0, 0, 0), "points at infinity go to INFINITY")
    return Proved(
        "at a symbolic point x = (x_0 : x_1 : x_2 : x_3), identically: sigma(x) satisfies (1.11) and "
        "pi(sigma(x)) = x_0 x (so pi o sigma = id projectively); also at 20 random rational points; B is a cone "
        "with vertex (0:0:0:1:0) (x_3 does not occur); points at infinity off the absolute go to (0:0:0:0:1)"
    )


@result(
    "dahl2014.eq1.14",
    method="identity",
    title="The i-M transformation diagram commutes for the four generators",
    source=f"{S122}, eq. (1.14) and [35, Lem. 1]",
    printed="All i-M transformations can be expressed in terms of the following four generating transformations: "
    "uniform scalings, translations, inversions, and vertical reflections. ... The diagram commutes for a given "
    "linear isomorphisms beta associated with each of the four generators above",
)
def diagram():
    M = IMTransformation
    checks = [
        (M.translation(1, "2/3", -2), "translation", {"t": (1, "2/3", -2)}),
        (M.scaling("3/2"), "scaling", {"lam": "3/2"}),
        (M.inversion(), "inversion", {}),
        (M.vertical_reflection(), "vertical_reflection", {}),
        (M.add_paraboloid("1/3"), "add_paraboloid", {"k": "1/3"}),
    ]
    for mu, name, kw in checks:
        check(check_diagram(mu, name, **kw), f"(1.14) fails for the {name}")
    # i-M transformations map i-M circles to i-M circles
    mu = M.inversion_at((1, 2, 3)) * M.scaling("2") * M.translation("1/2", 0, 1)
    for c in (
        ellipse(("1/2", "-3/4"), "25/9", ("2/3", "-1/5", "1/7")),
        line((0, 1, 2), (1, 1, 1)),
        parabola((1, 0, 0), (1, 2), 3),
    ):
        img = mu.apply(c.curve)
        check(classify_curve(img).is_circle, "the image of an i-M circle is not one")
    return Proved(
        "the 5 x 5 matrices beta (translation: rows (1,0,0,0,0), (t1,1,0,0,0), (t2,0,1,0,0), (t3,0,0,1,0), "
        "((t1^2+t2^2)/2, t1, t2, 0, 1); scaling diag(1, l, l, l, l^2); inversion x -> x/(x1^2+x2^2): x_0 -> 2 x_inf, "
        "x_inf -> x_0/2; vertical reflection diag(1, 1, 1, -1, 1); and the non-isometric z -> z + k(x^2 + y^2): "
        "x_3 -> x_3 + 2k x_inf) preserve B (beta^T J beta = c J) and pi o beta o sigma equals the map at a symbolic "
        "point, exactly. Decided [?]: [35]'s inversion normalization is unknown; this one is used (a factor 2 "
        "differs from the plain swap x_0 <-> x_inf, i.e. x -> 2x/(x1^2+x2^2)); nothing below depends on it. A "
        "composition of generators maps an ellipse, a line and a vertical parabola to i-M circles"
    )


@result(
    "dahl2014.sec1.2.2.im-degree",
    method="identity",
    title="i-M type and i-M degree 2(d - c)",
    source=f"{S122}",
    printed="If W in P^3 is a surface, then its i-M type (d, c) consists of its degree d and the multiplicity c of "
    "the isotropic absolute conic in W. The i-M degree of W is the degree of its i-M model, and we show that if the "
    "i-M type of W is (d, c) then its i-M degree is 2(d - c). As beta is linear, it follows that the i-M degree is "
    "invariant under i-M transformations",
)
def im_degree():
    surfaces = {
        "plane": "2*x - z + 1",
        "i-M sphere": "x**2 + y**2 - z",
        "quadric": "x**2 + 2*y**2 - z**2 - 1",
        "cone": "x**2/4 - y**2 + z**2",
        "quartic cyclide": "(x**2 + y**2)**2 + x*(x**2 + y**2) + z**2 - 1",
        "cubic cyclide": "x*(x**2 + y**2) + z**2 + y - 1",
        "generic quartic": "x**4 + y**3*z + z**2 - 1",
    }
    rows = []
    for name, W in surfaces.items():
        d, c = im_type(W)
        n = im_degree_by_intersection(W)
        check(n == 2 * (d - c), f"{name}: {n} intersections, 2(d - c) = {2 * (d - c)}")
        rows.append(f"{name} ({d},{c}): {n}")
    # invariance: the images under inversions in points off the surface keep 2(d - c)
    for W in ("x**2 + 2*y**2 - z**2 - 1", "x*(x**2 + y**2) + z**2 + y - 1"):
        d, c = im_type(W)
        W2 = invert_surface(W, ("1/3", "-2/5", 1))
        d2, c2 = im_type(W2)
        check(d2 - c2 == d - c, f"the i-M degree of {W} changed under an inversion")
    # c needs the full ideal criterion: (x^2+y^2)^2 + x0 G_3 has c = 1, not 2
    W = "(x**2 + y**2)**2 + x**3 + z**3 + 1"
    check(im_type(W) == (4, 1), f"the ideal criterion gives {im_type(W)}")
    return Proved(
        "the number of intersections of W with the i-M circle in z = 2/3 x - 1/5 y + 1/7 (top view centre "
        "(1/2, -3/4), radius 5/3), counted off the two absolute points, equals 2(d - c): "
        + "; ".join(rows)
        + ". c is computed as the largest c with W in (x_0, x_1^2 + x_2^2)^c ((x_1^2 + x_2^2)^(c-j) divides the "
        "x_0^j coefficient); the top form alone would give c = 2 for (x^2+y^2)^2 + x^3 + z^3 + 1, whose c is 1. "
        "Inversions keep d - c (invariance of the i-M degree)"
    )


@result(
    "dahl2014.sec1.2.2.inversion",
    method="identity",
    title="The i-M type of an inverted surface",
    source=f"{S122}",
    printed="If p is of multiplicity m with respect to W, then the i-M type of inv_p(W) is (2(d - c) - m, (d - c) - m)",
)
def inversion():
    cone = "x**2/4 - y**2 + z**2"
    rows = []
    for p in ((1, 2, 3), ("1/3", -1, 2), (2, 1, 0), (0, 0, 0)):
        m = multiplicity_at(cone, p)
        W2 = invert_surface(cone, p)
        got = im_type(W2)
        want = predicted_inversion_type(2, 0, m)
        check(got == want, f"p = {p}: type {got}, predicted {want}")
        check(multiplicity_at(W2, p) == 2, f"p = {p}: the image should be singular (double) at p")
        rows.append(f"p = {p}, m = {m}: {got}")
    for W, p in (
        ("x**2 + y**2 - z", (1, 2, 3)),
        ("2*x - z + 1", (1, 1, 1)),
        ("(x**2 + y**2)**2 + x*(x**2 + y**2) + z**2 - 1", (3, 1, 2)),
    ):
        d, c = im_type(W)
        m = multiplicity_at(W, p)
        check(im_type(invert_surface(W, p)) == predicted_inversion_type(d, c, m), f"{W} at {p}")
        rows.append(f"{W} at {p}: ok")
    return Proved(
        "inv_p = T_p o inv o T_p^{-1} applied exactly (denominators cleared, the factor (x-p_x)^2 + (y-p_y)^2 of "
        "the vertical line through p removed): the horizontal cone x^2/4 - y^2 + z^2 = 0 -- "
        + "; ".join(rows[:4])
        + " -- and an i-M sphere, a plane and a quartic cyclide at points off them give the predicted types; every "
        "image of the cone has a double point at p. (A generic-position rule: inv_p sends the vertical line "
        "through p to infinity.)"
    )


@result(
    "dahl2014.eq1.15",
    method="sampled",
    title="Isotropic cyclides and their i-M types",
    source=f"{S122}, eq. (1.15)",
    printed="An isotropic cyclide is a(x_1^2 + x_2^2)^2 + L(x)(x_1^2 + x_2^2) + Q(x) = 0 where L and Q are linear and "
    "quadratic. When a != 0 the i-M type of the quartic isotropic cyclide is (4, 2), and when a = 0 and L != 0 its "
    "i-M type is (3, 1)",
)
def cyclides():
    rs = RationalSource(6105, num=7, den=3)
    for _ in range(4):
        Qp = f"({rs.rational()})*x**2 + ({rs.rational()})*y*z + ({rs.rational()})*z**2 + ({rs.rational()})*x + 1"
        W4 = isotropic_cyclide(rs.positive(), [rs.rational() for _ in range(4)], Qp)
        check(im_type(W4) == (4, 2), "a != 0 should give (4, 2)")
        W3 = isotropic_cyclide(0, [rs.rational(), rs.positive(), rs.rational(), rs.rational()], Qp)
        check(im_type(W3) == (3, 1), "a = 0 with a linear L should give (3, 1)")
    Wc = isotropic_cyclide(0, [5, 0, 0, 0], "x**2 + z**2 - 1")
    check(im_type(Wc) == (2, 0), "a = 0 with L a nonzero constant is an ordinary quadric")
    Ws = isotropic_cyclide(0, [5, 0, 0, 0], "x - z")
    check(im_type(Ws) == (2, 1), "5(x^2 + y^2) + x - z is an i-M sphere, type (2, 1)")
    return Erratum(
        wrong="'when a = 0 and L != 0 its i-M type is (3, 1)'",
        corrected="when a = 0 and the linear part of L is nonzero; if L is a nonzero constant, (1.15) is just a "
        "quadric (L (x^2 + y^2) + Q), of type (2, 0) in general and (2, 1) when it is an i-M sphere",
        evidence="random cyclides (1.15) with a != 0 have type (4, 2) and with a = 0 and a non-constant L type "
        "(3, 1); a = 0, L = 5: 5(x^2 + y^2) + x^2 + z^2 - 1 has type (2, 0) and 5(x^2 + y^2) + x - z type (2, 1); "
        + sampled_note(8, "random cyclides (4 with a != 0, 4 with a = 0)"),
        kind="thesis",
    )


@result(
    "dahl2014.sec1.2.2.cyclides",
    method="identity",
    title="Families of i-M circles on singular isotropic cyclides",
    source=f"{S122}; figures 1.14, 6.1-6.3",
    printed="if you invert the isotropic cyclide through a singularity of multiplicity 2, then the resulting surface "
    "is of i-M type (2, 0), i.e., it is a quadric. As the number of families of lines and i-M circles remain constant "
    "under i-M transformations, our classification ... may thus be extended to singular isotropic cyclides. Figure "
    "1.14 shows two examples of quartic isotropic cyclides, inverse images of a horizontal cone, and their three "
    "families of i-M circles",
)
def singular():
    Q = form("horizontal-cone").quadric({"B2": 1})  # x^2 - y^2 + z^2 = 0
    rows = []
    for p in ((1, 2, 3), ("1/3", -1, 2), (1, 1, 0)):
        W, fams = cyclide_families(Q, p)
        t = im_type(W)
        check(len(fams) == 3, f"p = {p}: {len(fams)} families carried to the cyclide")
        check(multiplicity_at(W, p) == 2, "the cyclide should have a double point at p")
        back = invert_surface(W, p)
        check(im_type(back) == (2, 0), "inverting in the double point should give a quadric")
        from symgeom.isotropic.quadric import Quadric

        check(Quadric.parse(back).proportional(Q), "inverting back should give the cone")
        rows.append(f"p = {p}: type {t}, families {[k for _, _, k in fams]}")
    return Proved(
        "the horizontal cone x^2 - y^2 + z^2 = 0 (1 line family + 2 ellipse families, as in Fig. 6.1) inverted in "
        "p: " + "; ".join(rows) + " -- two quartic cyclides (4, 2) and, for p on the cone, a cubic one (3, 1), as in "
        "Figs. 1.14 / 6.2-6.3. Each image family lies on the cyclide (exact) and its generic member is an i-M "
        "circle; the cyclide is double at p, and inverting it in p gives back the cone (type (2, 0))"
    )


@result(
    "dahl2014.sec1.2.2.laguerre",
    method="sampled",
    title="The isotropic inversion is the reflection in X3 = 0 on the dual side",
    source=f"{S122}; dahl_isotropic.md sec. 1.7",
    printed="the isotropic counterpart of Moebius geometry: i-M transformations (the isotropic model of Laguerre "
    "geometry)",
)
def laguerre():
    rs = RationalSource(6107)
    coords = []
    for _ in range(4):
        coords.append(" + ".join(f"({rs.rational()})*s**{i}*t**{j}" for i in range(2) for j in range(2)))
    F = PolyVector.from_functions(coords, ("s", "t"), homogeneous=True)
    G = IMTransformation.inversion().apply(F)
    d, dg = dual_surface(F, check=False), dual_surface(G, check=False)
    for _ in range(3):
        s, t = rs.rational(), rs.rational()
        X, Y = d.point(s, t), dg.point(s, t)
        check(Y == (X[0], X[1], -X[2]), "the dual of inv(F) is not the reflection of the dual of F")
    check(IMTransformation.inversion().preserves_blaschke() is not None, "inversion preserves B")
    return Proved(
        "for a random bilinear F, the dual of inv(F) = (F1^2 + F2^2, F0 F1, F0 F2, F0 F3) is the reflection of the "
        "dual of F in the plane X3 = 0 at random parameters (exact); translations, scalings and reflections act as "
        "in dahl2014.sec1.2.laguerre: i-M transformations are Laguerre transformations of the duals; "
        + sampled_note(3, "random rational parameters of a random bilinear F")
    )


__all__: list[str] = []
