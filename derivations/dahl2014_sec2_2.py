"""Dahl 2014, sec. 2.2: Laguerre geometry in R^{3,1} (eq. (2.1)-(2.7), Rem. 2.3, Lemma 2.4, Cor. 2.5)."""

from __future__ import annotations

from flint import fmpq

from derivations import DAHL
from symgeom.errors import InputError
from symgeom.laguerre import Cone, OrientedPlane, OrientedSphere, minkowski_norm_squared, minkowski_product
from symgeom.verify import Proved, RationalSource, check, result, sampled_note


def rational_unit_vector(rs: RationalSource) -> list:
    """A random rational point of the unit sphere (inverse stereographic projection)."""
    x, y = rs.rational(), rs.rational()
    d = 1 + x * x + y * y
    return [2 * x / d, 2 * y / d, (x * x + y * y - 1) / d]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


@result(
    "dahl2014.eq2.2",
    method="identity",
    title="Tangential distance of oriented spheres",
    source=f"{DAHL}, sec. 2.2.1, eq. (2.1)-(2.2)",
    printed=r"<v, v'> = v_1v'_1 + v_2v'_2 + v_3v'_3 - v_4v'_4; d(p_0,p_1) = ||p_1 - p_0||; as long as "
    r"<p_1-p_0, p_1-p_0> >= 0 it is the distance between the touching points of the spheres with a common "
    r"oriented tangent plane",
)
def eq2_2():
    from symgeom.exact import exact
    from symgeom.exact.field import shrink

    # symbolic data: n = P^-1(x, y) (every rational unit vector), centre c, radius r, dr and the tangential part
    # k x n with k = (k0, k1, k2) symbolic; then the random rational cases
    x, y = exact("x"), exact("y")
    den = 1 + x * x + y * y
    symbolic = (
        [2 * x / den, 2 * y / den, (x * x + y * y - 1) / den],
        [exact(f"c{i}") for i in range(3)],
        exact("r"),
        exact("dr"),
        [exact(f"k{i}") for i in range(3)],
    )
    rs = RationalSource(2201)
    cases = [symbolic] + [
        (rational_unit_vector(rs), rs.vector(3), rs.rational(), rs.rational(), rs.vector(3)) for _ in range(25)
    ]
    for n, c0, r0, dr, k in cases:
        w = _cross(k, n)
        dc = [dr * x + y for x, y in zip(n, w)]  # n . dc = dr: n is a common oriented tangent plane normal
        p0 = OrientedSphere(c0, r0)
        p1 = OrientedSphere([a + b for a, b in zip(c0, dc)], r0 + dr)
        h = sum(a * b for a, b in zip(n, c0)) - r0
        plane = OrientedPlane(n, h)
        check(plane.in_contact(p0) and plane.in_contact(p1), "construction: the plane should touch both spheres")
        T0, T1 = plane.touching_point(p0), plane.touching_point(p1)
        dist2 = sum((a - b) ** 2 for a, b in zip(T1, T0))
        check(shrink(dist2 - p0.tangential_distance_squared(p1)) == 0, "touching-point distance differs from (2.2)")
    return Proved(
        "identically in symbolic data -- the rational unit normal n = (2x, 2y, x^2 + y^2 - 1)/(1 + x^2 + y^2), "
        "centre c, radii r and r + dr, offset of the second centre dr n + k x n (k symbolic), so that the plane "
        "n . X = n . c - r touches both spheres -- the squared distance of the two touching points equals "
        "<p1 - p0, p1 - p0> (exact rational functions); also for 25 random rational pairs"
    )


@result(
    "dahl2014.rem2.3",
    method="sampled",
    title="A line of R^{3,1} describes a cone iff it is space-like",
    source=f"{DAHL}, sec. 2.2.1, Rem. 2.3",
    printed=r"the necessary and sufficient condition for a line through two points p_0 and p_1 to define a cone is "
    r"<p_1 - p_0, p_1 - p_0> > 0 ... When <p_1 - p_0, p_1 - p_0> = 0 the line describes all spheres that are in "
    r"oriented contact at one point, which is a parabolic pencil of spheres. The envelope ... is a plane",
)
def rem2_3():
    rs = RationalSource(2203)
    # light-like line: a parabolic pencil p0 + u (e; 1) with e a unit vector: all in contact pairwise
    e = rational_unit_vector(rs)
    p0 = OrientedSphere(rs.vector(3), rs.rational())
    pencil = [OrientedSphere([x + u * y for x, y in zip(p0.center, e)], p0.radius + u) for u in (1, 2, fmpq(-3, 7))]
    check(all(p.in_oriented_contact(q) for p in pencil for q in pencil), "a parabolic pencil is pairwise in contact")
    refused = 0
    for q in pencil[:1]:
        try:
            Cone(p0, q)
        except InputError:
            refused += 1
    # time-like line: nested spheres (negative squared tangential distance)
    inner = OrientedSphere(p0.center, p0.radius + 5)
    check(minkowski_norm_squared(inner - p0) < 0, "concentric spheres are time-like separated")
    try:
        Cone(p0, inner)
    except InputError:
        refused += 1
    check(refused == 2, "light-like and time-like lines must be refused as cones")
    # space-like: a genuine cone; its spheres touch the surface along circles (isotropic quadric holds)
    C = Cone([0, 0, 0, 1], [0, 0, 2, 2])
    check(C.in_contact(C.sphere_at(fmpq(3, 2))), "spheres of the line are on the isotropic quadric")
    return Proved(
        "a light-like line is a parabolic pencil (all spheres pairwise in oriented contact, envelope a plane) and a "
        "time-like line nests its spheres; symgeom refuses both as cones with a clear error, and accepts "
        "space-like lines; "
        + sampled_note(1, "random parabolic pencil (3 members; the time-like and space-like lines are fixed examples)")
    )


@result(
    "dahl2014.lemma2.4",
    method="sampled",
    title="Tangent sphere and touching point of a sphere in contact with a cone",
    source=f"{DAHL}, sec. 2.2.1, Lemma 2.4, eq. (2.4)-(2.6)",
    printed=r"p(u_0) = p_0 + \frac{<q - p_0, p_1 - p_0>}{||p_1 - p_0||^2}(p_1 - p_0); T = "
    r"\frac{\pi_4(p(u_0)) q - \pi_4(q) p(u_0)}{\pi_4(p(u_0)) - \pi_4(q)}",
)
def lemma2_4():
    rs = RationalSource(2204)
    count = 0
    while count < 30:
        e = rational_unit_vector(rs)
        ell = [*e, fmpq(1)]  # light-like
        p0 = OrientedSphere(rs.vector(3), rs.rational())
        d0, k = rs.vector(4), rs.vector(4)
        kl = minkowski_product(k, ell)
        if kl == 0:
            continue
        mu = -minkowski_product(d0, ell) / kl
        d = [x + mu * y for x, y in zip(d0, k)]  # <d, ell> = 0
        if minkowski_norm_squared(d) <= 0:
            continue
        cone = Cone(p0, [a + b for a, b in zip(p0.vector, d)])
        u, s = rs.rational(), rs.rational()
        pu = cone.sphere_at(u)
        if pu.radius == 0 or s == 0:
            continue
        q = OrientedSphere.from_vector([a + s * b for a, b in zip(pu.vector, ell)])
        if q.radius == pu.radius:
            continue
        check(cone.in_contact(q), "q should be on the isotropic quadric (2.7)")
        # (2.4) has a double root
        a0 = minkowski_norm_squared(q - p0)
        a1 = minkowski_product(q - p0, d)
        a2 = minkowski_norm_squared(d)
        check(a1 * a1 - a0 * a2 == 0, "the discriminant of (2.4) is not zero")
        check(cone.tangent_sphere(q).vector == pu.vector, "(2.5) does not give the sphere of contact")
        T = cone.touching_point(q)
        expect = [c - pu.radius * x for c, x in zip(pu.center, e)]  # radius-0 member of the pencil
        check(list(T) == expect, "(2.6) does not give the apex of the parabolic pencil")
        check(cone.contains_point(T), "the touching point is not on the cone")
        check(OrientedSphere.point(T).in_oriented_contact(q), "q does not pass through T")
        count += 1
    return Proved(
        "30 random cones (space-like lines) and spheres q = p(u) + s (e; 1) with (e; 1) light-like and orthogonal "
        "to the line: (2.4) has a double root, (2.5) returns p(u), (2.6) returns the radius-0 member of the "
        "parabolic pencil, which lies on the cone and on q; all exact; "
        + sampled_note(count, "random configurations (cone, u, s)")
    )


@result(
    "dahl2014.cor2.5",
    method="identity",
    title="The isotropic quadric of a cone",
    source=f"{DAHL}, sec. 2.2.1, Cor. 2.5, eq. (2.7)",
    printed=r"A sphere x is in oriented contact with the cone C if and only if "
    r"<x - p_0, p_1 - p_0>^2 - ||x - p_0||^2 ||p_1 - p_0||^2 = 0",
)
def cor2_5():
    import sympy as sp

    # (2.7) is the discriminant of (2.4) divided by 4, as an identity in symbolic data
    xs = sp.symbols("x1:5")
    ps = sp.symbols("p1:5")
    ds = sp.symbols("d1:5")

    def mk(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] - a[3] * b[3]

    xp = [x - p for x, p in zip(xs, ps)]
    u = sp.Symbol("u")
    quad = sp.Poly(sp.expand(mk([a - u * b for a, b in zip(xp, ds)], [a - u * b for a, b in zip(xp, ds)])), u)
    c2, c1, c0 = quad.all_coeffs()
    disc = sp.expand(c1**2 - 4 * c2 * c0)
    iso = sp.expand(mk(xp, ds) ** 2 - mk(xp, xp) * mk(ds, ds))
    check(sp.expand(disc - 4 * iso) == 0, "(2.7) is not the discriminant of (2.4)")
    # through the API with symbolic coordinates, and at random spheres
    cone = Cone([1, 2, 0, "1/2"], [3, -1, 1, "5/2"])
    poly = cone.isotropic_polynomial()
    check(poly != 0, "isotropic polynomial vanishes identically")
    rs = RationalSource(2205)
    hits = 0
    for _ in range(20):
        x = OrientedSphere(rs.vector(3), rs.rational())
        if cone.in_contact(x):
            hits += 1
    check(hits == 0, "random spheres should not be in contact")
    for uu in (fmpq(0), fmpq(1, 3), fmpq(-2)):
        check(cone.in_contact(cone.sphere_at(uu)), "inscribed spheres are in contact")
    return Proved(
        "(2.7) equals one quarter of the discriminant of (2.4) as an exact polynomial identity in symbolic "
        "x, p0, d; the inscribed spheres satisfy it and random spheres do not"
    )
