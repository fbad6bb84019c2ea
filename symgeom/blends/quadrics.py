"""The implicit equation of a natural quadric (Dahl 2014, Cor. 2.5): the point spheres (X; 0) in oriented contact
with an oriented plane, sphere or cone, used by the classification (Thm 2.15) and by the spine constructions.

>>> quadric_form(OrientedPlane((0, 0, 1), 2))[1:]
([0, 0, 1/2], -2)
"""

from __future__ import annotations

from typing import Any

from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import dot3
from symgeom.laguerre.surfaces import NaturalQuadric, OrientedPlane, SphereSurface


def quadric_form(surface: NaturalQuadric) -> tuple[list[list[Any]], list[Any], Any]:
    """(A, g, c) with the implicit equation F(X) = X^T A X + 2 g . X + c of the surface (the point spheres (X; 0)
    in oriented contact): A = 0 for planes, I for spheres, dc dc^T - ||d||^2 I for the cone of Cor. 2.5.

    >>> quadric_form(SphereSurface((1, 2, 3, 1)))
    ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [-1, -2, -3], 13)
    """
    if isinstance(surface, OrientedPlane):
        zero = exact(0)
        return [[zero] * 3 for _ in range(3)], [shrink(x / 2) for x in surface.normal], shrink(-surface.h)
    if isinstance(surface, SphereSurface):
        c, r = surface.sphere.center, surface.sphere.radius
        A = [[exact(int(i == j)) for j in range(3)] for i in range(3)]
        return A, [shrink(-x) for x in c], shrink(dot3(c, c) - r * r)
    # the cone: <X - p0, d>^2 - ||X - p0||^2 ||d||^2 with X = (x; 0), <X - p0, d> = x . dc - k0
    c0, r0, dc, dr, D = surface.p0.center, surface.p0.radius, surface.direction[:3], surface.direction[3], surface.norm2
    k0 = shrink(dot3(c0, dc) - r0 * dr)
    A = [[shrink(dc[i] * dc[j] - (D if i == j else 0)) for j in range(3)] for i in range(3)]
    g = [shrink(D * c0[i] - k0 * dc[i]) for i in range(3)]
    return A, g, shrink(k0 * k0 - D * (dot3(c0, c0) - r0 * r0))
