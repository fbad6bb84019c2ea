"""Corner blends of three planes (Dahl 2014, sec. 3.5): the sequential corner blend (sec. 3.5.1: cylinders and a
patch of the sphere (or torus) where their lines in R^{3,1} meet, internally G1), the spherical corner blend
(sec. 3.5.2, Thm 3.27: cylinders, transitional variable-radius blends ending with a double control point at the
vertex sphere, and a three-sided patch on it, internally G2), and the endpoint curvature (3.48).

Placement (the thesis's): the vertex at the origin, the faces x_i = 0 with unit normals e_i, so that a sphere
(c; r) touches the face x_i = 0 iff c_i = r; the edge along e_i has the bisector 2-plane {c_j = c_k = r}, its
cylindrical blend of radius R is the line R (e_j + e_k; 1) + x (e_i; 0), and the vertex spheres are (l, l, l; l).
A three-sided patch on a sphere is three "fans" P_S((1 - v) lambda X(u) + v Y) of great-circle arcs from a boundary
arc to a common apex (Alg. 3.5, (2.25)); every join is checked exactly (:mod:`symgeom.canal_geometry.continuity`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier.convert import curve_from_functions
from symgeom.blends.variable import variable_radius_blend
from symgeom.canal.algorithm import (
    arc_net,
    ball_curve,
    blend_from_curve,
    content_free,
    homogeneous_upolys,
    lifted_pair,
    orient_coefficient,
    surface_from_coords,
)
from symgeom.canal.balance import split_coefficient
from symgeom.canal.coefficient import pipe_coefficient, remove_real_factors
from symgeom.canal.patch import BlendPatch
from symgeom.canal_geometry.continuity import SurfaceJoin, sphere_contact_along, surface_join
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import Field, exact, shrink
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import cross, dot3, sub
from symgeom.laguerre.minkowski import OrientedSphere
from symgeom.laguerre.surfaces import Cone, OrientedPlane

# -- (3.48) and the conditions of Thm 3.27 -------------------------------------------------------------------


def endpoint_curvature_squared(curve: BezierCurve, end: int = 0):
    """kappa^2 at t = 0 (``end`` = 0) or t = 1 of a rational (or polynomial) Bezier space curve by (3.48):
    kappa = (w0 w2 / w1^2) ((n - 1)/n) h / a^2, a = |p1 - p0|, h = dist(p2, line p0 p1); squared, so exact.

    >>> endpoint_curvature_squared(BezierCurve([[0, 0, 0], [1, 0, 0], [1, 1, 0]]))   # kappa(0) = 1/2
    1/4
    """
    if curve.dimension != 3:
        raise InputError("(3.48) is the curvature of a space curve: a Bezier curve of dimension 3")
    n = curve.degree
    if n < 2:
        return fmpq(0)
    c = curve.reverse() if end else curve
    rc = c.to_rational_form()
    w = [p[0] for p in rc.points]
    P = [[shrink(x / p[0]) for x in p[1:]] for p in rc.points]
    d1, d2 = sub(P[1], P[0]), sub(P[2], P[0])
    a2 = dot3(d1, d1)
    if a2 == 0:
        raise DegenerateConfigurationError("p1 = p0: (3.48) needs a = |p1 - p0| > 0")
    cr = cross(d1, d2)
    h2 = shrink(dot3(cr, cr) / a2)
    k = shrink(w[0] * w[2] / (w[1] * w[1]) * fmpq(n - 1, n))
    return shrink(k * k * h2 / (a2 * a2))


@dataclass
class Thm327Conditions:
    """The three conditions of Thm 3.27 for a transitional control polygon (and the overlap condition as read in
    the dossier, sec. 2.3.7: the last control point distinct from p_n outside the triangle (p_n, 0, 2 R e_i))."""

    tangent: bool
    double_end: bool
    curvature: bool
    overlap_ok: bool | None
    edge_kappa_squared: Any
    bezier_kappa_squared: Any


def thm_3_27_conditions(
    edge_end: Sequence[Any],
    edge_direction: Sequence[Any],
    edge_kappa_squared: Any,
    points: Sequence[Sequence[Any]],
    weights: Sequence[Any] | None = None,
    edge_axis: int | None = None,
) -> Thm327Conditions:
    """Thm 3.27 for the transitional polygon p_0..p_n (spheres (x, y, z; r)) from the end ``edge_end`` of an edge
    spine with tangent ``edge_direction`` and squared curvature ``edge_kappa_squared`` to the vertex sphere p_n."""
    pts = [[exact(x) for x in p] for p in points]
    n = len(pts) - 1
    ws = [exact(1)] * (n + 1) if weights is None else [exact(w) for w in weights]
    p0 = pts[0]
    tangent = [exact(x) for x in p0[:3]] == [exact(x) for x in edge_end[:3]]
    d = sub(pts[1][:3], p0[:3])
    par = all(x == 0 for x in cross(d, [exact(x) for x in edge_direction]))
    tangent = tangent and par and any(x != 0 for x in d)
    double = pts[n - 1] == pts[n]
    spine = BezierCurve([[w, *[w * x for x in p[:3]]] for w, p in zip(ws, pts)], rational=True)
    kb = endpoint_curvature_squared(spine, 0)
    ke = exact(edge_kappa_squared)
    overlap = None
    if edge_axis is not None:
        pn = pts[n]
        R = pn[3]
        last = next((p for p in reversed(pts[:n]) if p != pn), None)
        if last is not None:
            overlap = not _in_triangle(
                last[:3], [pn[:3], [0, 0, 0], [2 * R if k == edge_axis else 0 for k in range(3)]]
            )
    return Thm327Conditions(tangent, double, shrink(kb - ke) == 0, overlap, ke, kb)


def _in_triangle(p, tri) -> bool:
    """Closed-triangle membership for a point in the plane of the triangle (exact barycentric signs)."""
    a, b, c = ([exact(x) for x in v] for v in tri)
    pp = [exact(x) for x in p]
    nrm = cross(sub(b, a), sub(c, a))
    s1, s2, s3 = (dot3(cross(sub(y, x), sub(pp, x)), nrm) for x, y in ((a, b), (b, c), (c, a)))
    return (s1 >= 0 and s2 >= 0 and s3 >= 0) or (s1 <= 0 and s2 <= 0 and s3 <= 0)


# -- fans on a sphere ----------------------------------------------------------------------------------------


def sphere_fan(arc: BezierCurve, centre: Sequence[Any], radius: Any, apex: Sequence[Any]) -> BezierSurface:
    """The patch of great-circle arcs on the sphere (centre, radius) from the points of the circle arc ``arc``
    (a rational Bezier curve on the sphere, parameter u) to the point ``apex`` of the sphere: direction 0 is u,
    direction 1 is v (v = 0 on the arc, v = 1 at the apex). Alg. 3.5 with lambda of (2.25), the minor arc."""
    c = [exact(x) for x in centre]
    rho = exact(radius)
    A = [exact(x) for x in apex]
    if shrink(sum((a - b) ** 2 for a, b in zip(A, c)) - rho * rho) != 0:
        raise InputError("the apex is not on the sphere")
    w, X = homogeneous_upolys(arc)
    alpha = content_free([w.scale(rho), *[X[i] - w.scale(c[i]) for i in range(3)]])
    x0 = alpha[0] * alpha[0] - sum((alpha[i] * alpha[i] for i in (1, 2, 3)), UPoly([0]))
    if not x0.is_zero():
        raise InputError("the arc is not on the sphere")
    beta = [UPoly([rho]), *[UPoly([shrink(A[i] - c[i])]) for i in range(3)]]
    rot, _a, Xl, Yl = lifted_pair(alpha, beta)
    lam = pipe_coefficient(Xl, Yl)
    if lam.is_zero():
        raise DegenerateConfigurationError(
            "the apex is antipodal to a point of the arc: the great circle is not unique"
        )
    lam = orient_coefficient(remove_real_factors(lam)[0], Xl, Yl, lambda t: [fmpq(0)] * 3)
    xs = arc_net(split_coefficient(lam, Xl, Yl), Xl, Yl, rot)
    coords = [list(xs[0])]
    for i in range(3):
        coords.append([xs[0][k].scale(c[i]) + xs[i + 1][k].scale(rho) for k in range(3)])
    return surface_from_coords(coords)


# -- the corner blends ---------------------------------------------------------------------------------------


def corner_faces() -> list[OrientedPlane]:
    """The faces x_i = 0 with oriented unit normals e_i."""
    return [OrientedPlane([1 if k == i else 0 for k in range(3)], 0) for i in range(3)]


def _edge_point(i: int, x: Any, R: Any) -> list:
    """The sphere R (e_j + e_k; 1) + x (e_i; 0) of the edge along e_i."""
    return [exact(x) if k == i else exact(R) for k in range(3)] + [exact(R)]


@dataclass
class CornerJoin:
    name: str
    expected: str
    result: SurfaceJoin

    @property
    def passed(self) -> bool:
        return self.result.level in (("G2",) if self.expected == "G2" else ("G1", "G2"))


@dataclass
class CornerBlend:
    """A composite corner blend: named patches, the checked joins, and the construction data."""

    kind: str
    patches: dict
    joins: list = field(default_factory=list)
    data: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(j.passed for j in self.joins)


def _fan_joins(fans: Sequence[BezierSurface], arcs: Sequence[BezierCurve], names: Sequence[str]) -> list[CornerJoin]:
    """Joins of adjacent fans along their common great-circle arcs (matched by their end points on the arcs)."""
    out = []
    ends = [(a(0), a(1)) for a in arcs]
    for i in range(len(fans)):
        for j in range(i + 1, len(fans)):
            for si, pi in enumerate(ends[i]):
                for sj, pj in enumerate(ends[j]):
                    if list(pi) == list(pj):
                        res = surface_join(fans[i], ("t", si), fans[j], ("t", sj))
                        out.append(CornerJoin(f"{names[i]} / {names[j]}", "G2", res))
    return out


def _edge_patch(i: int, x_from: Any, x_to: Any, R: Any) -> BlendPatch:
    faces = corner_faces()
    j, k = [m for m in range(3) if m != i]
    sph = [OrientedSphere.from_vector(_edge_point(i, x_from, R)), OrientedSphere.from_vector(_edge_point(i, x_to, R))]
    return variable_radius_blend(faces[j], faces[k], sph)


DEFAULT_APEX = ("-6/11", "-6/11", "-7/11")
"""A rational unit vector close to -(1, 1, 1)/sqrt(3) (36 + 36 + 49 = 121): the apex direction of the fans."""


def sequential_corner_blend(radii: Any = 1, length: Any = 3, apex: Sequence[Any] = DEFAULT_APEX) -> CornerBlend:
    """Sec. 3.5.1: ``radii`` is one radius R or three (R_1, R_2, R_3), of the cylindrical edge blends along e_i
    (from x_i = ``length`` towards the corner).

    * equal radii: the lines in R^{3,1} meet in the sphere (R, R, R; R); the corner is a patch of it, three fans from
      the apex (R, R, R) + R ``apex``; cylinder/sphere joins G1, fan/fan G2;
    * R on the edges i, j and a larger R_k on the edge k: a patch of the torus swept by the ball of radius R rolling
      on the face x_k = 0 inside the cylinder of edge k (Alg. 2.13; spine: the quarter circle of radius R_k - R about
      the edge-k line at height R); the cylinders end at x = R_k (edges i, j), x_k = R (edge k); joins G1;
    * three different radii (with the Thm 2.19 quartic in the thesis): not implemented."""
    Rs = [exact(radii)] * 3 if not isinstance(radii, (list, tuple)) else [exact(r) for r in radii]
    if len(Rs) != 3 or any(not r > 0 for r in Rs):
        raise InputError("give one positive radius or three positive edge radii")
    L = exact(length)
    if not all(L > r for r in Rs):
        raise InputError("the edge blends must start beyond the corner: length > every radius")
    faces = corner_faces()
    if Rs[0] == Rs[1] == Rs[2]:
        return _sequential_sphere(Rs[0], L, apex, faces)
    ks = [k for k in range(3) if Rs.count(Rs[k]) == 1]
    if len(ks) != 1:
        raise InputError(
            "three different edge radii need the sequential construction with a Thm 2.19 quartic spine "
            "(sec. 3.5.1), which symgeom does not build; give one radius or two equal ones"
        )
    k = ks[0]
    i, j = [m for m in range(3) if m != k]
    R, Rk = Rs[i], Rs[k]
    if not Rk > R:
        raise InputError(
            f"the torus corner needs the odd radius larger than the two equal ones (got {Rk} <= {R}): the ball of "
            "radius R must roll inside the cylinder of the odd edge"
        )
    return _sequential_torus(i, j, k, R, Rk, L, faces)


def _sequential_sphere(R, L, apex, faces) -> CornerBlend:
    cyl = [_edge_patch(i, L, R, R) for i in range(3)]
    centre = [R, R, R]
    ap = [shrink(R + R * exact(a)) for a in apex]
    arcs = [p.surface.isocurve(0, 1) for p in cyl]
    fans = [sphere_fan(a, centre, R, ap) for a in arcs]
    blend = CornerBlend("sequential (equal radii)", {}, data={"R": R, "sphere": (*centre, R), "faces": faces})
    for i in range(3):
        blend.patches[f"cylinder {i + 1}"] = cyl[i]
        blend.patches[f"sphere {i + 1}"] = fans[i]
    for i in range(3):
        res = surface_join(cyl[i].surface, ("t", 1), fans[i], ("u", 0))
        blend.joins.append(CornerJoin(f"cylinder {i + 1} / sphere {i + 1}", "G1", res))
    blend.joins += _fan_joins(fans, arcs, [f"sphere {i + 1}" for i in range(3)])
    return blend


def _sequential_torus(i: int, j: int, k: int, R, Rk, L, faces) -> CornerBlend:
    rho = shrink(Rk - R)
    T = Field.get(("t",)).param("t")
    c = [Rk, Rk, Rk]
    c[k] = R
    arc = [None, None, None]
    arc[i] = shrink(c[i] - rho * 2 * T / (1 + T * T))
    arc[j] = shrink(c[j] - rho * (1 - T * T) / (1 + T * T))
    arc[k] = R
    spine = curve_from_functions(arc, "t", rational=True)
    p0 = [Rk, Rk, Rk, Rk]
    p0[k] = exact(0)
    p1 = list(p0)
    p1[k] = exact(1)
    cylinder_k = Cone(p0, p1)
    torus = blend_from_curve(ball_curve(spine, R), faces[k], cylinder_k, configuration="torus corner patch")
    edge_i = _edge_patch(i, L, Rk, R)
    edge_j = _edge_patch(j, L, Rk, R)
    edge_k = _edge_patch(k, L, R, Rk)
    blend = CornerBlend("sequential (two equal radii)", {}, data={"radii": (R, Rk), "odd edge": k + 1, "faces": faces})
    blend.patches.update(
        {f"cylinder {i + 1}": edge_i, f"cylinder {j + 1}": edge_j, f"cylinder {k + 1}": edge_k, "torus": torus}
    )
    for m, edge, side in ((i, edge_i, ("t", 0)), (j, edge_j, ("t", 1)), (k, edge_k, ("u", 1))):
        res = surface_join(edge.surface, ("t", 1), torus.surface, side)
        blend.joins.append(CornerJoin(f"cylinder {m + 1} / torus", "G1", res))
    return blend


def spherical_corner_blend(
    radii: Sequence[Any] = (1, "3/4", "1/2"),
    vertex: Any = "3/2",
    start: Any = 5,
    step: Any = 1,
    length: Any = 7,
    apex: Sequence[Any] = DEFAULT_APEX,
) -> CornerBlend:
    """Sec. 3.5.2 / Thm 3.27: edge i gets a cylinder of radius radii[i] from x_i = ``length`` to ``start``, then the
    transitional quartic Bezier curve of spheres p0 = the cylinder's end, p1, p2 = p0 - step e_i, p0 - 2 step e_i
    (collinear: K = 0 and the spine curvature 0 of (3.48) matched, Thms 3.15, 3.27 (3)), p3 = p4 = the vertex sphere
    (l, l, l; l), l = ``vertex`` (a double control point, Rem. 3.18, Thm 3.17); three fans close the corner; every
    internal join is checked G2."""
    Rs = [exact(r) for r in radii]
    lv = exact(vertex)
    if len(Rs) != 3 or any(not r > 0 for r in Rs) or not lv > 0:
        raise InputError("three positive edge radii and a positive vertex-sphere radius are needed")
    faces = corner_faces()
    blend = CornerBlend("spherical", {}, data={"radii": Rs, "vertex sphere": (lv, lv, lv, lv), "faces": faces})
    V = [lv, lv, lv, lv]
    trans = []
    for i in range(3):
        j, k = [m for m in range(3) if m != i]
        cyl = _edge_patch(i, length, start, Rs[i])
        x0 = exact(start)
        pts = [
            _edge_point(i, x0, Rs[i]),
            _edge_point(i, x0 - exact(step), Rs[i]),
            _edge_point(i, x0 - 2 * exact(step), Rs[i]),
            V,
            V,
        ]
        conds = thm_3_27_conditions(pts[0], [1 if m == i else 0 for m in range(3)], 0, pts, edge_axis=i)
        if not (conds.tangent and conds.double_end and conds.curvature):
            raise DegenerateConfigurationError(f"the transitional polygon of edge {i + 1} violates Thm 3.27: {conds}")
        tr = variable_radius_blend(
            faces[j], faces[k], [OrientedSphere.from_vector(p) for p in pts], endpoint_factors=True
        )
        blend.patches[f"cylinder {i + 1}"] = cyl
        blend.patches[f"transition {i + 1}"] = tr
        blend.data[f"conditions {i + 1}"] = conds
        blend.data[f"polygon {i + 1}"] = pts
        trans.append(tr)
        res = surface_join(cyl.surface, ("t", 1), tr.surface, ("t", 0))
        blend.joins.append(CornerJoin(f"cylinder {i + 1} / transition {i + 1}", "G2", res))
    centre = [lv, lv, lv]
    ap = [shrink(lv + lv * exact(a)) for a in apex]
    arcs = [p.surface.isocurve(0, 1) for p in trans]
    fans = [sphere_fan(a, centre, lv, ap) for a in arcs]
    for i in range(3):
        blend.patches[f"vertex {i + 1}"] = fans[i]
        res = surface_join(trans[i].surface, ("t", 1), fans[i], ("u", 0))
        blend.joins.append(CornerJoin(f"transition {i + 1} / vertex {i + 1}", "G2", res))
        blend.joins.append(
            CornerJoin(
                f"transition {i + 1} / vertex sphere",
                "G2",
                sphere_contact_along(trans[i].surface, ("t", 1), centre, lv),
            )
        )
    blend.joins += _fan_joins(fans, arcs, [f"vertex {i + 1}" for i in range(3)])
    return blend


__all__ = [
    "CornerBlend",
    "CornerJoin",
    "Thm327Conditions",
    "corner_faces",
    "endpoint_curvature_squared",
    "sequential_corner_blend",
    "sphere_fan",
    "spherical_corner_blend",
    "thm_3_27_conditions",
]
