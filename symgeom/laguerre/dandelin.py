"""Focal (Dandelin) spheres of a plane section of a cone, and the type of the section.

G. P. Dandelin (Dahl 2014, sec. 2.3.1): if a plane meets a cone in a non-degenerate conic, the spheres inscribed
in the cone and tangent to the plane touch it at the foci. In Laguerre terms these are the points of the cone's
line in oriented contact with the plane, for either orientation of the plane: each orientation gives one linear
equation on the line, so at most one focal sphere each. Two focal spheres: an ellipse (centres on opposite
sides of the plane) or a hyperbola (same side); one: a parabola (the plane is parallel to a generator).
"""

from __future__ import annotations

from dataclasses import dataclass

from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import Scalar, shrink
from symgeom.exact.vectors import dot3
from symgeom.exact.vectors import sign as sign_of
from symgeom.laguerre.minkowski import OrientedSphere
from symgeom.laguerre.surfaces import Cone, OrientedPlane


@dataclass
class FocalSpheres:
    """``minus``: the focal sphere in oriented contact with the plane oriented by -n (the thesis's sphere at
    the *positive* focal point, radius -v0); ``plus``: the one in contact with the plane oriented by +n. Either
    may be None. ``conic`` is 'ellipse', 'hyperbola' or 'parabola'."""

    minus: OrientedSphere | None
    plus: OrientedSphere | None
    conic: str

    def focus(self, which: str) -> tuple:
        s = self.minus if which == "minus" else self.plus
        if s is None:
            raise DegenerateConfigurationError(f"there is no {which} focal sphere")
        return s.center


def _on_line(cone: Cone, plane: OrientedPlane, sign: int) -> OrientedSphere | None:
    """The sphere p(u) of the cone with sign * (n . c(u) - h) = r(u) (contact with the plane oriented by
    sign * n), or None if the line is parallel to that isotropic hyperplane."""
    n, h = plane.normal, plane.h
    c0, r0 = cone.p0.center, cone.p0.radius
    d = cone.direction
    a = sign * (dot3(n, c0) - h) - r0
    b = sign * dot3(n, d[:3]) - d[3]
    if b == 0:
        if a == 0:
            raise DegenerateConfigurationError("every sphere of the cone touches the plane: the plane is tangent")
        return None
    return cone.sphere_at(shrink(-a / b))


def focal_spheres(plane: OrientedPlane, cone: Cone) -> FocalSpheres:
    """The focal spheres of the section of ``cone`` by ``plane`` and the type of the conic.

    >>> fs = focal_spheres(OrientedPlane((0, 0, 1), 3), Cone((0, 0, 0, 1), (0, 0, 2, 2)))
    >>> fs.conic, fs.minus, fs.plus
    ('ellipse', OrientedSphere((0, 0, 4/3); 5/3), OrientedSphere((0, 0, 8); 5))
    """
    minus = _on_line(cone, plane, -1)
    plus = _on_line(cone, plane, 1)
    if minus is None and plus is None:
        raise DegenerateConfigurationError("the plane meets the cone in no proper conic (no focal sphere)")
    if minus is None or plus is None:
        return FocalSpheres(minus, plus, "parabola")
    if minus.radius == 0 or plus.radius == 0:
        raise DegenerateConfigurationError("the plane passes through the apex: the section is degenerate")
    hm = dot3(plane.normal, minus.center) - plane.h
    hp = dot3(plane.normal, plus.center) - plane.h
    s = sign_of(shrink(hm * hp))
    if s == 0:
        raise DegenerateConfigurationError("a focal sphere has its centre on the plane: degenerate section")
    return FocalSpheres(minus, plus, "ellipse" if s < 0 else "hyperbola")


def foci(plane: OrientedPlane, spheres: FocalSpheres) -> dict[str, tuple]:
    """The touching points of the focal spheres with the plane (the foci of the conic)."""
    out = {}
    for name, s in (("minus", spheres.minus), ("plus", spheres.plus)):
        if s is not None:
            out[name] = plane.touching_point(s) if plane.in_contact(s) else plane.opposite().touching_point(s)
    return out


__all__ = ["FocalSpheres", "Scalar", "focal_spheres", "foci"]
