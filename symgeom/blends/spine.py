"""The spine of a fixed-radius blend as a rational curve: the intersection of the R-offsets of two natural
quadrics (Dahl 2014, Rem. 2.1; the section x4 = R of the bisector surface, Sec. 2.5), exactly (in a quadratic
extension when a square root is unavoidable):

* plane/plane: the line of the offset planes; plane/sphere, sphere/sphere: the circle;
* one touching point (cone/cone case 3, cone/sphere, cylinders): the offsets are tangent at the node P. The member
  K = F0 - lambda F1 of their pencil with grad K(P) = 0 is a quadratic cone with vertex P through the curve; its
  generators P + s d, d on the conic d^T K d = 0, meet the first quadric again at s = -grad F0(P) . d / (d^T A0 d),
  and a rational point of the direction conic parametrizes d, hence the spine (degree 4);
* two touching points (cone/cone case 1): a pair of planes in the pencil cuts the first quadric in two conics
  through the touching points, parametrized by the lines through a point.
"""

from __future__ import annotations

from itertools import product
from math import lcm
from typing import Any

from flint import fmpq

from symgeom.blends.classify import classify, classify_at_radius, isolated_point_error
from symgeom.blends.quadrics import quadric_form
from symgeom.errors import DegenerateConfigurationError, NotRationalError
from symgeom.exact.field import FieldElement, exact, field_of, shrink, sqrt_of, to_sympy
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import cross, dot3, sign
from symgeom.laguerre.surfaces import NaturalQuadric, OrientedPlane, SphereSurface


def square_root(x):
    """A square root of the exact real x >= 0, in Q or a quadratic extension.

    >>> square_root(8)
    2*sqrt(2)
    """
    return sqrt_of(shrink(exact(x)))[0]


def _grad(A, g, P):
    return [shrink(2 * (sum(A[i][j] * P[j] for j in range(3)) + g[i])) for i in range(3)]


def _q(A, d):
    return shrink(sum(A[i][j] * d[i] * d[j] for i in range(3) for j in range(3)))


def _bil(A, d, e):
    return shrink(sum(A[i][j] * d[i] * e[j] for i in range(3) for j in range(3)))


def rational_conic_point(K) -> list | None:
    """A nonzero rational d with d^T K d = 0 for a rational symmetric 3 x 3 K, or None if there is none
    (Legendre's theorem; solved by sympy's ternary quadratic Diophantine solver)."""
    import sympy as sp
    from sympy.solvers.diophantine.diophantine import diop_ternary_quadratic

    if any(isinstance(K[i][j], FieldElement) for i in range(3) for j in range(3)):
        return None
    den = 1
    for i in range(3):
        for j in range(3):
            den = lcm(den, int(K[i][j].q))
    x = sp.symbols("x0:3")
    expr = sum(int(K[i][j] * den) * x[i] * x[j] for i in range(3) for j in range(3))
    if expr == 0:
        return [exact(1), exact(0), exact(0)]
    sol = diop_ternary_quadratic(sp.expand(expr))
    if sol is None or sol[0] is None:
        return None
    d = [exact(int(v)) for v in sol]
    if all(v == 0 for v in d) or _q(K, d) != 0:
        return None
    return d


def conic_point(K) -> list:
    """A nonzero d with d^T K d = 0: rational if one exists (small search, then Legendre/Diophantine), else a
    real point over a quadratic extension."""
    cands = sorted((v for v in product(range(-3, 4), repeat=3) if any(v)), key=lambda v: (sum(abs(x) for x in v), v))
    for v in cands:
        if _q(K, v) == 0:
            return [exact(x) for x in v]
    d = rational_conic_point(K)
    if d is not None:
        return d
    # intersect with the lines d = (1, s, 0), (1, 0, s), (0, 1, s): a quadratic in s
    for base, dirv in (((1, 0, 0), (0, 1, 0)), ((1, 0, 0), (0, 0, 1)), ((0, 1, 0), (0, 0, 1))):
        a = _q(K, dirv)
        b = _bil(K, base, dirv)
        c = _q(K, base)
        if a == 0:
            if b != 0:
                s = shrink(-c / (2 * b))
                return [shrink(x + s * y) for x, y in zip(base, dirv)]
            continue
        disc = shrink(b * b - a * c)
        if sign(disc) < 0:
            continue
        s = shrink((-b + square_root(disc)) / a)
        return [shrink(x + s * y) for x, y in zip(base, dirv)]
    raise NotRationalError("the direction cone has no real generator: the spine has no real branch through the node")


def _complement(d0) -> tuple[list, list]:
    """Two unit coordinate vectors completing d0 to a basis."""
    from symgeom.isotropic.linalg import rank

    out: list = []
    for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1]):
        if len(out) < 2 and rank([d0, *out, e]) == len(out) + 2:
            out.append(e)
    return out[0], out[1]


def node_spine(Q0, Q1, P) -> list:
    """Spine through the node P of the intersection of two quadrics tangent at P (rational functions of t)."""
    from symgeom.isotropic.linalg import rank

    A0, g0, _c0 = Q0
    A1, g1, _c1 = Q1
    G0, G1 = _grad(A0, g0, P), _grad(A1, g1, P)
    k = next((i for i in range(3) if G1[i] != 0), None)
    if k is None:
        raise DegenerateConfigurationError("the second offset surface is singular at the touching point")
    lam = shrink(G0[k] / G1[k])
    if any(shrink(G0[i] - lam * G1[i]) != 0 for i in range(3)):
        raise DegenerateConfigurationError("the offsets are not tangent at the computed touching point")
    K = [[shrink(A0[i][j] - lam * A1[i][j]) for j in range(3)] for i in range(3)]
    rk = rank(K)
    if rk < 2:
        raise DegenerateConfigurationError("the pencil of offset quadrics degenerates: no curve spine")
    t = exact("t")
    if rk == 3:
        d0 = conic_point(K)
        e1, e2 = _complement(d0)
        e = [e1[i] + t * e2[i] for i in range(3)]
        qe, be = _q(K, e), _bil(K, d0, e)
        d = [qe * d0[i] - 2 * be * e[i] for i in range(3)]
        return _second_point(A0, G0, P, d)
    # rank 2: a pair of planes through P; use the first (real) plane
    planes = _plane_pair(K)
    e1, e2 = planes[0]
    d = [e1[i] + t * e2[i] for i in range(3)]
    return _second_point(A0, G0, P, d)


def _second_point(A0, G0, P, d) -> list:
    """P - (G0 . d)/(d^T A0 d) d: the second intersection of the line P + s d with the first quadric."""
    num, den = dot3(G0, d), _q(A0, d)
    if den == 0:
        raise DegenerateConfigurationError("the generators lie on the first offset surface")
    return [shrink(P[i] - num / den * d[i]) for i in range(3)]


def _plane_pair(K) -> list[tuple[list, list]]:
    """Direction bases of the two planes of a rank-2 quadratic form (a real pair, possibly irrational)."""
    crosses = (cross(K[i], K[j]) for i, j in ((0, 1), (0, 2), (1, 2)))
    kvec = next((cr for cr in crosses if any(x != 0 for x in cr)), None)  # the kernel
    if kvec is None:
        raise DegenerateConfigurationError("rank-2 form without a kernel")
    f1, f2 = _complement(kvec)
    a, b, c = _q(K, f1), _bil(K, f1, f2), _q(K, f2)
    out = []
    if a == 0:
        out.append((kvec, f1))
        out.append((kvec, [shrink(-c * x + 2 * b * y) for x, y in zip(f1, f2)]))
        return out
    disc = shrink(b * b - a * c)
    if sign(disc) < 0:
        raise NotRationalError("the pencil's pair of planes is complex: the offsets meet in isolated points only")
    rt = square_root(disc)
    for s in (1, -1):
        r = shrink((-b + s * rt) / a)
        out.append((kvec, [shrink(r * x + y) for x, y in zip(f1, f2)]))
    return out


def edge_line(P0: OrientedPlane, P1: OrientedPlane) -> tuple[list, list]:
    """(p, d): the point alpha n0 + beta n1 of both planes closest to the origin, and d = n0 x n1."""
    n0, n1 = P0.normal, P1.normal
    c = dot3(n0, n1)
    den = shrink(1 - c * c)
    al = shrink((P0.h - c * P1.h) / den)
    be = shrink((P1.h - c * P0.h) / den)
    return [shrink(al * x + be * y) for x, y in zip(n0, n1)], cross(n0, n1)


def line_spine(P0: OrientedPlane, P1: OrientedPlane) -> list:
    """The common line p + t d of two planes (:func:`edge_line`).

    >>> line_spine(OrientedPlane((0, 0, 1), 1), OrientedPlane((0, 1, 0), 1))
    [-t, 1, 1]
    """
    p, d = edge_line(P0, P1)
    t = exact("t")
    return [p[i] + t * d[i] for i in range(3)]


def circle_spine(centre, normal, radius2) -> list:
    """A circle of squared radius radius2 about centre in the plane with the given (unit or not) normal."""
    n = [exact(x) for x in normal]
    e1 = next(cr for cr in (cross(n, e) for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1])) if any(x != 0 for x in cr))
    e2 = cross(n, e1)
    l1, l2 = square_root(dot3(e1, e1)), square_root(dot3(e2, e2))
    rad = square_root(radius2)
    t = exact("t")
    cs, sn = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    return [centre[i] + rad * (cs * e1[i] / l1 + sn * e2[i] / l2) for i in range(3)]


def normalize_parameter(spine: list) -> list:
    """Rescale t by a power of 2 so that the spine's common denominator has balanced coefficients (its roots near
    the unit circle), making t in [-1, 1] a useful default interval. Exact (t -> 2^k t)."""
    t = exact("t")
    F = field_of(*spine)  # the components may live in different fields (Q(t) and Q(sqrt d)(t)): join them
    den = None
    for x in spine:
        if isinstance(x, FieldElement) and "t" in x.field.params:
            xd = x._embed(F).den if x.field is not F else x.den
            den = xd if den is None else den * (xd / den.gcd(xd))
    if den is None or not isinstance(spine[0], FieldElement):
        return spine  # (a constant first coordinate: kept unscaled, as always)
    try:
        D = UPoly.from_element(F.from_polynomials(den, den.context().constant(1)))
    except Exception:
        return spine
    if D.degree() < 1 or D[0] == 0:
        return spine
    try:
        ratio = abs(float(D[0]) / float(D.leading_coefficient()))
    except Exception:
        return spine
    import math

    k = round(math.log2(ratio) / (2 * D.degree()) * 2) if ratio > 0 else 0
    if k == 0:
        return spine
    scale = fmpq(2) ** k if k > 0 else fmpq(1, 2 ** (-k))
    return [x.subs({"t": scale * t}) if isinstance(x, FieldElement) and "t" in x.field.params else x for x in spine]


def find_spine(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> list:
    """The spine of the radius-R blend as exact rational functions of t (one real component)."""
    R = exact(R)
    o0, o1 = s0.offset(R), s1.offset(R)
    cl = classify(s0, s1)
    if not cl.stable:
        raise NotRationalError(f"no rational blend: {cl.configuration} ({cl.reason})")
    if cl.configuration == "plane/plane":
        return line_spine(o0, o1)
    if cl.configuration in ("plane/sphere", "sphere/sphere"):
        if isinstance(o0, OrientedPlane) or isinstance(o1, OrientedPlane):
            pl = o0 if isinstance(o0, OrientedPlane) else o1
            sp = (o1 if isinstance(o1, SphereSurface) else o0).sphere
            dist = shrink(dot3(pl.normal, sp.center) - pl.h)
            centre = [shrink(c - dist * n) for c, n in zip(sp.center, pl.normal)]
            r2 = shrink(sp.radius**2 - dist * dist)
            normal = pl.normal
        else:
            S0, S1 = o0.sphere, o1.sphere
            d = [shrink(b - a) for a, b in zip(S0.center, S1.center)]
            dd = dot3(d, d)
            if dd == 0:
                r0, r1 = s0.sphere.radius, s1.sphere.radius
                if r0 == r1 or r0 == -r1:
                    how = "the same oriented sphere" if r0 == r1 else "one sphere with opposite orientations"
                    raise DegenerateConfigurationError(f"the two surfaces are {how}: there is nothing to blend")
                raise DegenerateConfigurationError(
                    "concentric spheres: their offsets are concentric and meet in no circle, so there is no "
                    "rolling-ball blend"
                )
            # radical plane: |x - c0|^2 - r0^2 = |x - c1|^2 - r1^2
            k = shrink((dd + S0.radius**2 - S1.radius**2) / (2 * dd))
            centre = [shrink(a + k * x) for a, x in zip(S0.center, d)]
            r2 = shrink(S0.radius**2 - k * k * dd)
            normal = d
        if sign(r2) <= 0:
            raise DegenerateConfigurationError("the offsets do not meet in a circle for this radius")
        return circle_spine(centre, normal, r2)
    Q0, Q1 = quadric_form(o0), quadric_form(o1)
    if cl.configuration in NODE_CASES:
        return offsets_node_spine(s0, s1, R)
    if cl.configuration == "two touching points":
        return _two_conics(Q0, Q1, o0, o1)[0]
    raise NotRationalError(f"no rational spine for the configuration '{cl.configuration}'")


NODE_CASES = ("one touching point", "isolated point", "cone and sphere")
"""The configurations of :func:`~symgeom.blends.classify.classify` whose offsets touch at one point; which of
Thm 2.15's cases 2 and 3 the offsets are in depends on R (:func:`~symgeom.blends.classify.classify_at_radius`)."""


def offsets_node_spine(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> list:
    """The quartic spine through the node of the R-offsets (:func:`node_spine`), decided on the offsets' own
    classification (Thm 2.15, cases 2 and 3 depend on R): a pair whose surfaces meet in an isolated point may have
    offsets in case 3, and the reverse; offsets whose isolated point is their only common point are refused with
    :func:`~symgeom.blends.classify.isolated_point_error`, and an isolated point with a real branch away from it
    is blended along that branch."""
    R = exact(R)
    cl = classify_at_radius(s0, s1, R)
    if cl.configuration == "isolated point" and cl.data["only_point"]:
        raise isolated_point_error(s0, s1, R, cl)
    o0, o1 = s0.offset(R), s1.offset(R)
    p, q = cl.touching_spheres
    if p.radius == q.radius:  # pragma: no cover - case 1 does not change under offsets
        raise DegenerateConfigurationError("the offset touching spheres coincide: no node, no quartic spine")
    try:
        return node_spine(quadric_form(o0), quadric_form(o1), list(p.touching_point(q)))
    except NotRationalError:
        if cl.configuration == "isolated point":
            raise isolated_point_error(s0, s1, R, cl) from None
        raise


def spine_components(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> list[list]:
    """All real components of the spine: two conics for cones with two touching points, else one curve."""
    cl = classify(s0, s1)
    if cl.configuration == "two touching points":
        R = exact(R)
        o0, o1 = s0.offset(R), s1.offset(R)
        return _two_conics(quadric_form(o0), quadric_form(o1), o0, o1)
    return [find_spine(s0, s1, R)]


def _two_conics(Q0, Q1, o0, o1) -> list:
    """Case 1 of Thm 2.15: a member of the pencil is a pair of planes; parametrize the conic in the first one
    through a touching point (where the planes' common line meets the first quadric)."""
    import sympy as sp

    A0, g0, c0 = Q0
    A1, g1, c1 = Q1
    lam = sp.Symbol("lam")

    def M(A, g, c):
        return sp.Matrix(
            [[to_sympy(A[i][j]) for j in range(3)] + [to_sympy(g[i])] for i in range(3)]
            + [[to_sympy(g[j]) for j in range(3)] + [to_sympy(c)]]
        )

    Mp = M(A0, g0, c0) - lam * M(A1, g1, c1)
    det = sp.Poly(sp.expand(Mp.det()), lam)
    for root, _mult in sp.roots(det, multiple=False).items():
        if not root.is_real:
            continue
        Mr = Mp.subs(lam, root)
        if Mr.rank(simplify=True) != 2:
            continue
        lv = exact(root)
        A = [[shrink(A0[i][j] - lv * A1[i][j]) for j in range(3)] for i in range(3)]
        g = [shrink(g0[i] - lv * g1[i]) for i in range(3)]
        # the planes' common line: the singular points of K (A x + g = 0)
        Ms = sp.Matrix([[to_sympy(A[i][j]) for j in range(3)] for i in range(3)])
        sol = sp.linsolve((Ms, sp.Matrix([-to_sympy(x) for x in g])))
        if not sol:
            continue  # the two planes are parallel (their common line is at infinity)
        (pt,) = sol
        free = sorted(set().union(*[e.free_symbols for e in pt]), key=str)
        base = [exact(e.subs({s: 0 for s in free})) for e in pt]
        dirv = [exact(sp.diff(e, free[0])) if free else exact(0) for e in pt]
        # the line meets the first quadric at the touching points
        a = _q(A0, dirv)
        b = shrink(_bil(A0, base, dirv) + dot3(g0, dirv))
        c = shrink(_q(A0, base) + 2 * dot3(g0, base) + c0)
        disc = shrink(b * b - a * c)
        s = shrink((-b + square_root(disc)) / a)
        P = [shrink(base[i] + s * dirv[i]) for i in range(3)]
        planes = _plane_pair(A)
        t = exact("t")
        conics = []
        for e1, e2 in planes:
            P1 = _rational_point_in_plane(Q0, P, e1, e2) or P
            d = [e1[i] + t * e2[i] for i in range(3)]
            conics.append(_second_point(A0, _grad(A0, g0, P1), P1, d))
        return conics
    raise NotRationalError("no real pair of planes in the pencil of the offsets")


def _rational_point_in_plane(Q0, P, e1, e2) -> list | None:
    """A point of the conic {F0 = 0} in the plane P + span(e1, e2) with rational coordinates, if a small search
    finds one (the lines through it then give a rational parametrization)."""
    A0, g0, c0 = Q0
    n = cross(e1, e2)
    h, nn = dot3(n, P), dot3(n, n)
    base0 = [shrink(h * x / nn) for x in n]
    if any(isinstance(x, FieldElement) for x in [*base0, *e1, *e2]):
        return None
    # homogenize F0(base0 + (al e1 + be e2)/ga) in (al, be, ga) and look for a rational zero with ga != 0
    cols = [e1, e2, base0]
    Kh = [
        [shrink(sum(cols[i][p] * A0[p][q] * cols[j][q] for p in range(3) for q in range(3))) for j in range(3)]
        for i in range(3)
    ]
    lin = [dot3(g0, cols[i]) for i in range(3)]
    for i in range(3):
        Kh[i][2] = shrink(Kh[i][2] + lin[i])
        Kh[2][i] = shrink(Kh[2][i] + lin[i])
    Kh[2][2] = shrink(Kh[2][2] + c0)  # the (ga, ga) entry: base0^T A0 base0 + 2 g0 . base0 + c0
    d = rational_conic_point(Kh)
    if d is not None and d[2] != 0:
        return [shrink(base0[i] + (d[0] * e1[i] + d[1] * e2[i]) / d[2]) for i in range(3)]
    for num in range(-8, 9):
        for den in (1, 2, 3, 4):
            al = fmpq(num, den)
            base = [base0[i] + al * e1[i] for i in range(3)]
            a = _q(A0, e2)
            b = shrink(_bil(A0, base, e2) + dot3(g0, e2))
            c = shrink(_q(A0, base) + 2 * dot3(g0, base) + c0)
            if a == 0:
                continue
            disc = shrink(b * b - a * c)
            if isinstance(disc, FieldElement) or disc < 0:
                continue
            r = sqrt_of(disc)[0]
            if isinstance(r, FieldElement):
                continue
            be = shrink((-b + r) / a)
            return [shrink(base[i] + be * e2[i]) for i in range(3)]
    return None


__all__ = ["circle_spine", "conic_point", "find_spine", "line_spine", "node_spine", "quadric_form", "spine_components"]
