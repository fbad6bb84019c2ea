"""Rational PN blends of cones, cylinders and planes as duals of isotropic surfaces (Dahl 2014, sec. 5.6, derived).

The dual of an oriented cone (or cylinder) K of R^3 is an i-M circle c(K) (the points whose planes touch K:
the intersection of the i-M spheres of two spheres inscribed in K, :func:`dual_circle`); the dual of a plane is a
point (:func:`~symgeom.isotropic.duality.point_of_plane`). If a rational surface F of R^3_{++0} contains c(K) as
the isoparametric curve t = t0, the dual F~ (1.10) touches K along the curve F~(s, t0) with the same oriented
normals: every plane of c(K) is tangent to K and to F~, and F~(s, t0) lies on the characteristic line of the
planes, i.e. on the ruling where the plane touches K. A point P of F with a whole edge of a patch collapsed to it
makes F~ touch the plane of P along the dual of that edge.

Two constructions (both exact; the thesis's [35, Thm. 1] Clifford patch is not in our sources):

* :func:`ruled_blend` -- two cones K_1, K_2: the ruled surface F(s, t) = (1 - t) C_1(s) + t C_2(s) between
  arcs of c(K_1) and c(K_2) (bidegree (2, 1)); F~ is a PN surface touching K_1 along t = 0 and K_2 along t = 1;
* :func:`corner_blend` -- sec. 5.6's configuration: a cone or cylinder K_0, a plane Pi and two cones K_1, K_2
  each tangent to Pi and to K_0. P = dual(Pi) lies on c(K_1) and c(K_2), which meet c(K_0) at Q_1, Q_2: a
  curvilinear triangle. The (2, 2) patch has P as a double control point (the edge v = 0 collapsed), the arcs
  P Q_1, P Q_2 and Q_1 Q_2 as its other edges, and the interior control point of the discrete bilinear Coons
  patch. When K_1, K_2 are tangent cylinders of one rolling-ball blend this is exactly the isotropic cone whose
  dual is the torus patch (verified against the torus equation in ``dahl2014.sec5.6.torus``).

:meth:`PNBlend.verify` checks exactly: the PN certificate of F~, the oriented contact along every edge (planes
tangent to the surface's spheres, dual points on the surface), and that offsets are rational: F~ + d n is a
polynomial map and |(F~ + d n) - F~|^2 = d^2 identically.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.bezier import BezierSurface
from symgeom.errors import DegenerateConfigurationError, InputError, VerificationError
from symgeom.exact.field import FieldElement, Scalar, exact, shrink, sqrt_of
from symgeom.exact.vectors import sign
from symgeom.isotropic.circles import IMCircle, classify_curve, from_spheres
from symgeom.isotropic.cones import TangentCone, verify_tangency
from symgeom.isotropic.duality import DualSurface, dual_surface, offset_surface, plane_of_point, point_of_plane
from symgeom.isotropic.linalg import nullspace
from symgeom.isotropic.polymap import PolyVector
from symgeom.isotropic.spheres import IMSphere
from symgeom.laguerre.surfaces import Cone, OrientedPlane


def dual_circle(K: Cone) -> IMCircle:
    """The i-M circle of the oriented tangent planes of the cone or cylinder K."""
    if not isinstance(K, Cone):
        raise InputError("dual_circle takes a symgeom.laguerre.Cone (a cone or cylinder through two spheres)")
    S1, S2 = IMSphere.from_oriented_sphere(K.p0), IMSphere.from_oriented_sphere(K.p1)
    return from_spheres(S1, S2)


# ------------------------------------------------------------------------------------------------------------
# arcs
# ------------------------------------------------------------------------------------------------------------


def _upoly(p, vec: PolyVector) -> fmpq_poly:
    d, _ = vec.split(p)
    n = max((k[0] for k in d), default=0)
    cs = [d.get((k,), fmpq(0)) for k in range(n + 1)]
    if any(isinstance(c, FieldElement) for c in cs):
        raise InputError("arcs are computed for circles with rational coefficients")
    return fmpq_poly(cs)


def parameter_of(circle: IMCircle, point: Sequence[Any]) -> Any:
    """The parameter s (a rational, or 'inf') at which the circle's parametrization passes through ``point``."""
    C = circle.curve
    X = [fmpq(1), *(exact(v) for v in point)]
    if any(isinstance(v, FieldElement) for v in X):
        raise InputError("arcs are computed for rational points")
    polys = [_upoly(c, C) for c in C.coords]
    deg = max(p.degree() for p in polys)
    diffs = [polys[i] * X[0] - polys[0] * X[i] for i in range(1, 4)]
    g = fmpq_poly([0])
    for d in diffs:
        g = d if g.is_zero() else (g.gcd(d) if not d.is_zero() else g)
    if g.is_zero():
        raise DegenerateConfigurationError("the circle is a point")
    if g.degree() == 1:
        return shrink(-g[0] / g[1])
    # the point may sit at s = infinity: the leading coefficients are proportional to X
    lead = [p[deg] if p.degree() >= 0 else fmpq(0) for p in polys]
    if all(lead[i] * X[0] - lead[0] * X[i] == 0 for i in range(1, 4)) and any(c != 0 for c in lead):
        return "inf"
    raise DegenerateConfigurationError(f"the point {tuple(point)} is not on the i-M circle")


def arc(
    circle: IMCircle,
    start: Sequence[Any],
    end: Sequence[Any],
    through: Sequence[Any] | None = None,
    variable: str = "u",
) -> PolyVector:
    """The arc of ``circle`` from ``start`` (u = 0) to ``end`` (u = 1) as a homogeneous quadratic in u: the
    parametrization composed with the Moebius map (1 - u) (1, s_a) + k u (1, s_b). ``through`` (a point of the
    circle) selects the arc and the speed (k with u = 1/2 there); default k = 1. The weight is made positive at
    u = 0.

    >>> from symgeom.isotropic.circles import ellipse
    >>> c = ellipse((1, 2), 4, (1, "1/2", 3))
    >>> A = arc(c, c.curve.point(0), c.curve.point(2))
    >>> A.point(1) == c.curve.point(2), A.bidegree(), parameter_of(c, c.curve.point(2))
    (True, (2,), 2)
    """
    # homogeneous parameters (1, s), (0, 1) for s = infinity
    va, vb = (_homogeneous(parameter_of(circle, p)) for p in (start, end))
    k = fmpq(1)
    if through is not None:
        vm = _homogeneous(parameter_of(circle, through))
        # (1 - u) va + k u vb at u = 1/2 proportional to vm: (va0 + k vb0) vm1 = (va1 + k vb1) vm0
        den = vb[0] * vm[1] - vb[1] * vm[0]
        k = shrink(-(va[0] * vm[1] - va[1] * vm[0]) / den) if den != 0 else 0
        if k == 0:
            raise DegenerateConfigurationError("the middle point coincides with an end point")
    u = exact(variable)
    A = _compose(circle.curve, (1 - u) * va[0] + k * u * vb[0], (1 - u) * va[1] + k * u * vb[1], variable)
    w0 = A.at(0)[0]
    if w0 == 0:
        raise DegenerateConfigurationError("the arc starts at infinity")
    return A.like([-c for c in A.coords]) if sign(w0) < 0 else A


def _homogeneous(s: Any) -> tuple[Scalar, Scalar]:
    return (fmpq(0), fmpq(1)) if s == "inf" else (fmpq(1), s)


def _compose(C: PolyVector, sig0: Any, sig1: Any, variable: str) -> PolyVector:
    """The curve C(s) at s = sig1 / sig0 (homogeneously, primitive) in the new ``variable``."""
    n = max(C.degree_in(C.variables[0]), 0)
    coords = []
    for c in C.coords:
        val = exact(0)
        for (e,), coef in C.split(c)[0].items():
            val = val + coef * sig1**e * sig0 ** (n - e)
        coords.append(shrink(val))
    return PolyVector.from_functions(coords, (variable,), homogeneous=True).primitive()


def _bernstein2(A: PolyVector) -> list[list[Scalar]]:
    """The three homogeneous control points of a quadratic arc (power basis -> Bernstein)."""
    out = [[], [], []]
    for c in A.coords:
        d, _ = A.split(c)
        a0, a1, a2 = (d.get((k,), fmpq(0)) for k in range(3))
        if any(k[0] > 2 for k in d):
            raise InputError("an arc of degree > 2")
        out[0].append(a0)
        out[1].append(shrink(a0 + a1 / 2))
        out[2].append(shrink(a0 + a1 + a2))
    return out


def _scale_to(v: Sequence[Scalar], target: Sequence[Scalar]) -> Scalar:
    k = next(i for i, x in enumerate(v) if x != 0)
    lam = shrink(target[k] / v[k])
    if any(shrink(lam * a - b) != 0 for a, b in zip(v, target)):
        raise DegenerateConfigurationError("the arcs do not share their corner point")
    return lam


# ------------------------------------------------------------------------------------------------------------
# the blend object and its verification
# ------------------------------------------------------------------------------------------------------------


@dataclass
class Contact:
    surface: Any
    edge: str
    passed: bool
    touching_curve_degree: int
    detail: str = ""


@dataclass
class PNBlend:
    """A PN blending surface: the isotropic patch F(u, v), its dual F~ and the contact data along the edges."""

    isotropic: PolyVector
    dual: DualSurface
    contacts: list[Contact] = field(default_factory=list)
    construction: str = ""
    certificate: dict = field(default_factory=dict)

    @property
    def bidegree(self) -> tuple[int, int]:
        return self.dual.bidegree

    def surface(self):
        """The blend as an exact rational Bezier surface on [0, 1]^2 (weight points, weight first)."""
        return self.dual.surface.to_bezier()

    def isotropic_patch(self):
        return self.isotropic.to_bezier()

    def isoparametric_circles(self) -> dict[str, str | None]:
        """Which isoparametric curves of the isotropic patch are i-M circles (generic members): 'u' for the curves
        v = const (running in u), 'v' for u = const."""
        F = self.isotropic
        tests = {v: classify_curve(PolyVector(F.field, (v,), F.coords), v) for v in ("u", "v")}
        return {v: t.circle.kind if t.circle is not None else None for v, t in tests.items()}

    def verify(self) -> PNBlend:
        cert = self.dual.certificate()
        cert.require()
        off = offset_surface(self.dual.surface, self.dual.normal, "d")
        if not _offset_distance_is_d(self.dual.surface, off):
            raise VerificationError("the offset surface is not at distance d")
        bad = [c for c in self.contacts if not c.passed]
        if bad:
            raise VerificationError(f"the blend does not touch {bad[0].surface} along {bad[0].edge}")
        self.certificate = {
            "pn": cert.passed,
            "isotropic_patch_bidegree": list(self.isotropic.bidegree()),
            "isoparametric_im_circles": self.isoparametric_circles(),
            "offsets_rational": True,
            "offset_bidegree": list(off.bidegree()),
            "contacts": [dict(vars(c), surface=_describe(c.surface)) for c in self.contacts],
        }
        return self

    def to_json(self) -> dict:
        from symgeom import io

        d = io.to_dict(self.surface())
        d["bidegree_minimal"] = list(self.bidegree)
        d["construction"] = self.construction
        d["isotropic_patch"] = io.to_dict(self.isotropic_patch())
        d["verification"] = self.certificate
        return d


def _describe(s: Any) -> Any:
    return s.to_json() if hasattr(s, "to_json") else str(s)


def _offset_distance_is_d(G: PolyVector, O: PolyVector) -> bool:
    """|O/O_0 - G/G_0|^2 = d^2 exactly (O has the parameter d)."""
    K = O.field
    Gv = G.embed(K)
    W, Wo = Gv.coords[0], O.coords[0]
    diff = [Gv.mul(O.coords[i], W) - Gv.mul(Gv.coords[i], Wo) for i in (1, 2, 3)]
    lhs = sum((Gv.mul(x, x) for x in diff), K.ctx.constant(0))
    d = O.gen("d")
    rhs = Gv.mul(Gv.mul(d * d, Gv.mul(W, W)), Gv.mul(Wo, Wo))
    return Gv.reduce(lhs - rhs).is_zero()


def _edge_contact(F: PolyVector, dual: DualSurface, surface: Any, edge: str, at: dict) -> Contact:
    if isinstance(surface, Cone):
        circle = dual_circle(surface)
        T = TangentCone(circle, surface)
        chk = verify_tangency(F, dual, T, at, member_variable=_other(edge))
        detail = "planes in oriented contact with the cone's spheres; dual points on the cone"
        return Contact(surface, edge, chk.passed, chk.touching_curve_degree, detail)
    if isinstance(surface, OrientedPlane):
        Fm = F.substitute(at)
        Gm = dual.surface.substitute(at)
        P = point_of_plane(surface)
        Pv = [fmpq(1), *P]
        # the edge is the point P (so the dual's tangent plane along it is the plane of P, with its normal) ...
        same = all(shrink(Fm.element(Fm.coords[i]) * Pv[0] - Fm.element(Fm.coords[0]) * Pv[i]) == 0 for i in (1, 2, 3))
        dual_plane = plane_of_point(P)
        oriented = dual_plane.normal == surface.normal and dual_plane.h == surface.h
        # ... and the dual points of the edge lie on the plane
        n, h = surface.normal, surface.h
        val = shrink(
            sum((n[i] * Gm.element(Gm.coords[i + 1]) for i in range(3)), exact(0)) - h * Gm.element(Gm.coords[0])
        )
        curve = PolyVector(Gm.field, (_other(edge),), Gm.coords).primitive()
        detail = "the edge is the point dual to the plane; the dual edge lies in the plane with its normal"
        return Contact(surface, edge, same and oriented and val == 0, max(curve.bidegree()[0], 0), detail)
    raise InputError(f"cannot check contact with {type(surface).__name__}")


def _other(edge: str) -> str:
    return "u" if edge.startswith("v") else "v"


# ------------------------------------------------------------------------------------------------------------
# the constructions
# ------------------------------------------------------------------------------------------------------------


def ruled_blend(K1: Cone, K2: Cone, arc1: tuple | None = None, arc2: tuple | None = None) -> PNBlend:
    """A PN blend of two cones (or cylinders): the dual of the ruled surface between arcs of their i-M circles.

    ``arc1``/``arc2``: (start, end[, through]) points of the circles (default: the circles' own parameters 0..1).
    The blend touches K1 along v = 0 and K2 along v = 1 (u runs along the arcs)."""
    if K1.same_surface(K2):
        raise DegenerateConfigurationError(
            "the two cones are the same oriented cone (one line of R^{3,1}): there is nothing to blend"
        )
    c1, c2 = dual_circle(K1), dual_circle(K2)
    A1 = arc(c1, *arc1) if arc1 else _default_arc(c1)
    A2 = arc(c2, *arc2) if arc2 else _default_arc(c2)
    v = exact("v")
    coords = []
    for a, b in zip(A1.coords, A2.coords):
        coords.append(shrink((1 - v) * A1.element(a) + v * A2.element(b)))
    F = PolyVector.from_functions(coords, ("u", "v"), homogeneous=True).primitive()
    d = dual_surface(F)
    blend = PNBlend(F, d, construction="ruled surface between the i-M circles of the two cones")
    blend.contacts = [_edge_contact(F, d, K1, "v=0", {"v": 0}), _edge_contact(F, d, K2, "v=1", {"v": 1})]
    return blend.verify()


def _default_arc(c: IMCircle) -> PolyVector:
    return _compose(c.curve, exact(1), exact("u"), "u")


def _common_point(c1: IMCircle, c2: IMCircle) -> tuple[Scalar, ...]:
    """The common point of two i-M circles that meet in exactly one rational point (as a tangency or a single
    intersection), found from the pencils: points on both circles satisfy four hyperplane equations."""
    rows = [list(c1.pencil[0]), list(c1.pencil[1]), list(c2.pencil[0]), list(c2.pencil[1])]
    ns = nullspace(rows, 5)
    pts = []
    for y in ns:
        if y[0] != 0:
            pts.append(tuple(shrink(y[i] / y[0]) for i in (1, 2, 3)))
    if len(ns) == 1 and pts:
        return pts[0]
    raise DegenerateConfigurationError(
        "the two i-M circles do not meet in a single point that the linear conditions determine; give the "
        "corner point explicitly"
    )


def _edge_arc(c: IMCircle, Phat: list, q: Sequence[Any], corner: list) -> list[list[Scalar]]:
    """The control points of the side arc from the plane's point P to the corner q (= ``corner`` exactly), with
    the weight at P equal to the corner's weight when possible: a line is linear from w P to the corner; a conic
    arc is reweighted by v -> k v / (1 - v + k v) when the needed k is rational, else only scaled."""
    w = corner[0]
    if c.kind == "line":
        A = [shrink(w * x) for x in Phat]
        return [A, [shrink((a + b) / 2) for a, b in zip(A, corner)], list(corner)]
    b = _bernstein2(arc(c, Phat[1:], q, variable="v"))
    lam = _scale_to(b[2], corner)
    b = [[shrink(lam * x) for x in pnt] for pnt in b]
    # reweighting (b0, k b1, k^2 b2) / k^2 keeps the corner and multiplies the weight at P by 1/k^2
    ratio = shrink(b[0][0] / w)  # want 1: k^2 = ratio
    if ratio != 1 and not isinstance(ratio, FieldElement) and ratio > 0:
        k, _ = sqrt_of(ratio)
        if not isinstance(k, FieldElement):
            b = [[shrink(x / (k * k)) for x in b[0]], [shrink(x / k) for x in b[1]], b[2]]
    return b


def corner_blend(
    plane: OrientedPlane,
    K0: Cone,
    K1: Cone,
    K2: Cone,
    Q1: Sequence[Any] | None = None,
    Q2: Sequence[Any] | None = None,
    through0: Sequence[Any] | None = None,
) -> PNBlend:
    """Sec. 5.6: a PN blend of a cone or cylinder K0 and a plane, bounded by two tangent cones K1, K2 (each
    tangent to the plane and to K0). The isotropic patch is a (2, 2) rational patch with the plane's dual point
    as a double control point (edge v = 0), the arcs of c(K1) (u = 0) and c(K2) (u = 1) from it, and the arc of
    c(K0) between them (v = 1). Q1, Q2: the corners c(K1) cap c(K0), c(K2) cap c(K0) (found when unique)."""
    P = point_of_plane(plane)
    c0, c1, c2 = dual_circle(K0), dual_circle(K1), dual_circle(K2)
    for name, c in (("K1", c1), ("K2", c2)):
        if not c.contains(P):
            raise DegenerateConfigurationError(
                f"{name} is not tangent to the plane (its circle misses the plane's point)"
            )
    q1 = tuple(exact(x) for x in Q1) if Q1 is not None else _common_point(c1, c0)
    q2 = tuple(exact(x) for x in Q2) if Q2 is not None else _common_point(c2, c0)
    for q, c in ((q1, c0), (q1, c1), (q2, c0), (q2, c2)):
        if not c.contains(q):
            raise DegenerateConfigurationError(f"the corner {q} is not on both circles")
    a0 = _bernstein2(arc(c0, q1, q2, through0, variable="u"))
    Phat = [fmpq(1), *P]
    a1 = _edge_arc(c1, Phat, q1, a0[0])
    a2 = _edge_arc(c2, Phat, q2, a0[2])
    for a in (a1, a2):
        if sign(a[0][0]) < 0:
            raise DegenerateConfigurationError(
                "the arcs meet the plane's point with opposite weights; choose other arcs"
            )
    # the collapsed edge: weights of the arc of c(K0) scaled to the two corners (equal to them when both side arcs
    # are lines or could be reweighted exactly: then the patch is the cone over c(K0) with vertex P near v = 0)
    w0, w2 = shrink(a1[0][0] / a0[0][0]), shrink(a2[0][0] / a0[2][0])
    w1 = shrink(a0[1][0] * (w0 + w2) / 2)
    N = [[a1[0], a1[1], a0[0]], [[shrink(w1 * x) for x in Phat], None, a0[1]], [a2[0], a2[1], a0[2]]]
    N[1][1] = [
        shrink(
            (N[0][1][k] + N[2][1][k] + N[1][0][k] + N[1][2][k]) / 2
            - (N[0][0][k] + N[0][2][k] + N[2][0][k] + N[2][2][k]) / 4
        )
        for k in range(4)
    ]
    S = BezierSurface(N, rational=True)
    F = PolyVector.from_bezier(S, ("u", "v")).primitive()
    d = dual_surface(F)
    blend = PNBlend(
        F,
        d,
        construction="(2, 2) isotropic patch with the plane's point as a double control point "
        "(discrete bilinear Coons interior)",
    )
    blend.contacts = [
        _edge_contact(F, d, plane, "v=0", {"v": 0}),
        _edge_contact(F, d, K0, "v=1", {"v": 1}),
        _edge_contact(F, d, K1, "u=0", {"u": 0}),
        _edge_contact(F, d, K2, "u=1", {"u": 1}),
    ]
    return blend.verify()


__all__ = ["Contact", "PNBlend", "arc", "corner_blend", "dual_circle", "parameter_of", "ruled_blend"]
