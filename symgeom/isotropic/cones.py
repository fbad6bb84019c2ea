"""Tangent cones: the oriented circular cones of R^3 dual to i-M circles (Dahl 2014, sec. 1.2 and 5.4).

"An oriented circular cone is dual to an i-M circle in R^3_{++0}, thus a surface in R^3_{++0} containing a family
of i-M circles is dual to a surface in R^3 tangent to a corresponding family of tangent cones." The i-M spheres
through an i-M circle form a pencil; their oriented spheres (:meth:`~symgeom.isotropic.spheres.IMSphere.
oriented_sphere`) form a line of R^{3,1}, i.e. a cone of :mod:`symgeom.laguerre` (:class:`~symgeom.laguerre.Cone`
through two inscribed spheres), whose oriented tangent planes are the duals of the circle's points. Its implicit
equation is the isotropic quadric of Cor. 2.5 restricted to point spheres (radius 0).

:func:`verify_tangency` checks exactly, along a member of a family on a surface F, that (i) every plane dual to
a point of the member is in oriented contact with both spheres of the cone (so it is an oriented tangent plane
of the cone, normals included), and (ii) the dual surface's points along the member lie on the cone: the dual
touches the cone along that curve with matching oriented normals.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symgeom.errors import DegenerateConfigurationError, VerificationError
from symgeom.exact.field import Scalar, exact, to_sympy
from symgeom.exact.grammar import number_to_string as ns
from symgeom.isotropic.circles import IMCircle, classify_curve
from symgeom.isotropic.duality import DualSurface, plane_coefficients, weight
from symgeom.isotropic.polymap import (
    PolyVector,
    _move,
    clear_denominators,
    content_free,
    field_with,
    poly_of,
    polynomial_of,
)
from symgeom.laguerre.minkowski import OrientedSphere
from symgeom.laguerre.surfaces import Cone

XS = ("X1", "X2", "X3")


@dataclass
class TangentCone:
    """The cone (or cylinder) dual to an i-M circle: the Laguerre cone, its implicit equation (a polynomial in
    X1, X2, X3, possibly with the family parameter t), apex (None for a cylinder) and axis direction."""

    circle: IMCircle
    cone: Cone

    @property
    def is_cylinder(self) -> bool:
        return self.cone.is_cylinder

    def equation(self) -> Scalar:
        X = [exact(n) for n in XS]
        val = self.cone.isotropic_value(OrientedSphere.point(X))
        poly, F = polynomial_of(val, XS)
        vec = PolyVector(F, XS, [content_free(poly, XS, F)])
        return vec.element(vec.coords[0])

    def equation_text(self) -> str:
        """The equation with its denominators cleared, as text (``... = 0``)."""
        import sympy

        return sympy.sstr(sympy.fraction(sympy.together(to_sympy(self.equation())))[0]) + " = 0"

    def apex(self):
        return None if self.is_cylinder else self.cone.apex()

    def axis(self):
        return self.cone.axis_direction()

    def to_json(self) -> dict:
        ap = self.apex()
        return {
            "kind": "cylinder" if self.is_cylinder else "cone",
            "equation": self.equation_text(),
            "apex": [ns(x) for x in ap] if ap is not None else None,
            "axis": [ns(x) for x in self.axis()],
            "spheres": [self.cone.p0.to_json(), self.cone.p1.to_json()],
        }


def tangent_cone(circle: IMCircle | Any) -> TangentCone:
    """The tangent cone of an i-M circle (an :class:`IMCircle` or a curve that is one).

    >>> from symgeom.isotropic.circles import ellipse
    >>> T = tangent_cone(ellipse((0, 0), 1, (0, 0, 2)))  # a horizontal circle: its planes touch a cylinder
    >>> T.is_cylinder, T.equation_text()
    (True, 'X1**2 + X2**2 - 4 = 0')
    """
    c = circle if isinstance(circle, IMCircle) else classify_curve(circle).circle
    if c is None:
        raise VerificationError("the curve is not an i-M circle, so it has no tangent cone")
    s1, s2 = c.spheres()
    return TangentCone(c, Cone(s1.oriented_sphere(), s2.oriented_sphere()))


def _homogeneous_equation(T: TangentCone, G: PolyVector):
    """The cone's equation along the homogeneous curve or surface G = (W, X): W^2 E(X / W)."""
    E = T.equation()
    poly, F = polynomial_of(E, XS)
    K = F.join(G.field)
    Gv, p = G.embed(K), PolyVector(F, XS, [poly]).embed(K).coords[0]
    names = K.ctx.names()
    # homogenize: degree 2 in X
    W, X1, X2, X3 = Gv.coords
    total = K.ctx.constant(0)
    idx = [names.index(n) for n in XS]
    for mono, c in zip(p.monoms(), p.coeffs()):
        e = [int(mono[i]) for i in idx]
        rest = list(mono)
        for i in idx:
            rest[i] = 0
        term = K.ctx.from_dict({tuple(rest): c})
        deg = sum(e)
        for base, k in zip((X1, X2, X3), e):
            for _ in range(k):
                term = Gv.mul(term, base)
        for _ in range(2 - deg):
            term = Gv.mul(term, W)
        total = total + term
    return Gv.reduce(total)


@dataclass
class TangencyCheck:
    planes_tangent: bool
    dual_on_cone: bool
    touching_curve_degree: int

    @property
    def passed(self) -> bool:
        return self.planes_tangent and self.dual_on_cone


def verify_tangency(
    F: PolyVector, dual: DualSurface, cone: TangentCone, at: dict[str, Any] | None = None, member_variable: str = "s"
) -> TangencyCheck:
    """Along the member of F at ``at`` (e.g. {"t": 1/2}; None: the generic member), check exactly that the planes
    dual to its points touch the cone (oriented contact with two of its spheres) and that the dual surface's
    points lie on it. Returns the degree of the touching curve (the dual along the member, made primitive)."""
    Fm = F.substitute(at) if at else F
    Gm = dual.surface.substitute(at) if at else dual.surface
    c = plane_coefficients(Fm)  # c0 W + c123 . X = 0, unit normal c123 / D, h = -c0 / D
    D = weight(Fm)
    ok = True
    for sph in (cone.cone.p0, cone.cone.p1):  # in contact: c0 + c123 . centre - D radius = 0 (times a denominator)
        vals = [*sph.center, sph.radius]
        K = field_with(Fm.variables, *vals).join(Fm.field)
        cc = c.embed(K)
        den, (n1, n2, n3, nR) = clear_denominators([poly_of(v, K) for v in vals], K)
        acc = cc.mul(cc.coords[0], den) + cc.mul(cc[1], n1) + cc.mul(cc[2], n2) + cc.mul(cc[3], n3)
        ok = ok and cc.reduce(acc - cc.mul(_move(D, K), nR)).is_zero()
    on = _homogeneous_equation(cone, Gm).is_zero()
    curve = PolyVector(Gm.field, (member_variable,), Gm.coords).primitive()
    return TangencyCheck(ok, on, max(curve.bidegree()[0], 0))


def family_cone(F: PolyVector, t_value: Any = None) -> TangentCone:
    """The tangent cone of the member t = t_value of a family parametrization F(s, t) (generic if None)."""
    if t_value is None:
        member = PolyVector(F.field, ("s",), F.coords)
    else:
        m = F.substitute({"t": exact(t_value)})
        member = PolyVector(m.field, ("s",), m.coords).primitive()
    test = classify_curve(member)
    if test.circle is None:
        raise DegenerateConfigurationError(f"the member at t = {t_value} is degenerate: {test.reason}")
    return tangent_cone(test.circle)


__all__ = ["TangencyCheck", "TangentCone", "family_cone", "tangent_cone", "verify_tangency"]
