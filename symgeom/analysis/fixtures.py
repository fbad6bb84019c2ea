"""Exact fixtures of elber.md sec. 7.2 (and Fig. 3.5 of Elber 1992), shared by derivations, tests and notebooks."""

from __future__ import annotations

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve
from symgeom.exact.field import exact


def rounded_triangle(radius: object = 1, side: object = 2) -> BSplineCurve:
    """Fig. 3.5: a closed quadratic NURBS of three 120-degree arcs and three lines (counter-clockwise), exact in
    Q(sqrt 3). Arc centres at the vertices of an equilateral triangle of the given side; each arc is the
    rational quadratic with end weights 1 and middle weight cos 60 = 1/2, its middle control point at distance
    2 r from the centre; each line a quadratic with its middle control point at the midpoint. Knots: double at
    every joint (C^1 in the geometry, G^1 joints)."""
    r, L = exact(radius), exact(side)
    s3 = exact("sqrt(3)")
    half = fmpq(1, 2)
    centres = [(exact(0), exact(0)), (L, exact(0)), (L * half, L * s3 * half)]
    # outward normals of the sides c0c1, c1c2, c2c0
    side_normals = [(exact(0), exact(-1)), (s3 * half, half), (-s3 * half, half)]
    pts = []  # weight points (w, w x, w y)

    def add(x, y, w=1):
        w = exact(w)
        pts.append([w, w * x, w * y])

    for k in range(3):
        c0, c1 = centres[k], centres[(k + 1) % 3]
        n = side_normals[k]
        a = (c0[0] + r * n[0], c0[1] + r * n[1])
        b = (c1[0] + r * n[0], c1[1] + r * n[1])
        if k == 0:
            add(*a)
        add((a[0] + b[0]) * half, (a[1] + b[1]) * half)  # line middle
        add(*b)
        # arc around c1 from n to the next side's normal
        n2 = side_normals[(k + 1) % 3]
        m = (n[0] + n2[0], n[1] + n2[1])  # bisector, length 1 for a 120-degree turn
        add(c1[0] + 2 * r * m[0], c1[1] + 2 * r * m[1], half)
        add(c1[0] + r * n2[0], c1[1] + r * n2[1])
    knots = [0, 0, 0]
    for j in range(1, 6):
        knots += [j, j]
    knots += [6, 6, 6]
    return BSplineCurve(2, knots, pts, rational=True)


def circle_quadrant() -> BezierCurve:
    """elber.md 7.2 (2): control points (1, 0), (1, 1), (0, 1), weights (1, 1, 2): x = (1 - t^2) / (1 + t^2),
    y = 2 t / (1 + t^2), the unit circle with rational unit normal.

    >>> circle_quadrant()("1/2")
    (3/5, 4/5)
    """
    return BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)


def tschirnhausen_cubic() -> BezierCurve:
    """elber.md 7.2 (3): the Pythagorean-hodograph cubic C(t) = (t - t^3 / 3, t^2) for t in [0, 1], with
    ||C'|| = 1 + t^2 and N_o = (-2 t, 1 - t^2) / (1 + t^2)."""
    return BezierCurve.from_monomial([[0, 1, 0, fmpq(-1, 3)], [0, 0, 1, 0]], 3)


def tschirnhausen_cubic_on(a: object, b: object) -> BezierCurve:
    """The PH cubic (t - t^3/3, t^2) restricted to t in [a, b], reparametrized to [0, 1]."""
    return tschirnhausen_cubic().segment(a, b) if (a, b) != (0, 1) else tschirnhausen_cubic()


def stereographic_sphere(radius: object = 1) -> BezierSurface:
    """elber.md 7.2 (4): rho (2u, 2v, u^2 + v^2 - 1) / (1 + u^2 + v^2) on [0, 1]^2, biquadratic rational."""
    rho = exact(radius)
    w = {(0, 0): 1, (2, 0): 1, (0, 2): 1}
    x = {(1, 0): 2 * rho}
    y = {(0, 1): 2 * rho}
    z = {(2, 0): rho, (0, 2): rho, (0, 0): -rho}
    return BezierSurface.from_monomial([w, x, y, z], (2, 2), rational=True)


def rational_torus(R: object = 3, r: object = 1) -> BezierSurface:
    """A quarter of the torus ((R + r c(v)) c(u), (R + r c(v)) s(u), r s(v)) with the rational circle
    (c, s)(t) = ((1 - t^2), 2 t) / (1 + t^2): bidegree (2, 2), unit normal (c(v) c(u), c(v) s(u), s(v))."""
    RR, rr = exact(R), exact(r)

    # homogeneous: w = (1 + u^2)(1 + v^2)
    # x = (R (1 + v^2) + r (1 - v^2)) (1 - u^2); y = (R (1 + v^2) + r (1 - v^2)) 2u; z = r 2 v (1 + u^2)
    def mul(p, q):
        out = {}
        for (i, j), a in p.items():
            for (k, l), b in q.items():
                out[(i + k, j + l)] = out.get((i + k, j + l), 0) + a * b
        return out

    wu = {(0, 0): 1, (2, 0): 1}
    wv = {(0, 0): 1, (0, 2): 1}
    rad = {(0, 0): RR + rr, (0, 2): RR - rr}
    cu = {(0, 0): 1, (2, 0): -1}
    su = {(1, 0): 2}
    sv = {(0, 1): 2 * rr}
    return BezierSurface.from_monomial([mul(wu, wv), mul(rad, cu), mul(rad, su), mul(sv, wu)], (2, 2), rational=True)


def monomial_surface(z: dict, degree=(2, 2)) -> BezierSurface:
    """The graph (u, v, z(u, v)) for a monomial dict {(i, j): c}."""
    return BezierSurface.from_monomial([{(1, 0): 1}, {(0, 1): 1}, z], degree)


__all__ = [
    "circle_quadrant",
    "monomial_surface",
    "rational_torus",
    "rounded_triangle",
    "stereographic_sphere",
    "tschirnhausen_cubic",
]
