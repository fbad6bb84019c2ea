"""Variable-radius blends between two planes (Dahl 2014, sec. 3.2.2-3.2.3).

The spheres in oriented contact with two oriented planes n_k . x = h_k form the bisector 2-plane
{(c; r) : n_0 . c - r = h_0, n_1 . c - r = h_1} of R^{3,1}. Any Bezier curve whose control points ("control
spheres") lie in it stays in it, so it defines a variable-radius rolling-ball blend, parametrized by Alg. 3.8.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.bezier import BezierCurve
from symgeom.blends.spine import edge_line
from symgeom.canal.algorithm import blend_from_curve
from symgeom.canal.patch import BlendPatch
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import cross, dot3
from symgeom.laguerre.minkowski import OrientedSphere, as_sphere
from symgeom.laguerre.surfaces import OrientedPlane


def bisector_plane(P0: OrientedPlane, P1: OrientedPlane) -> tuple[list, list, list]:
    """A point q and two directions e1, e2 spanning the bisector 2-plane of two oriented planes in R^{3,1}: q the
    sphere of radius 0 on the edge line, e1 = (n0 x n1; 0) along the edge, e2 = (m; 1) with n_k . m = 1.

    >>> bisector_plane(OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0))
    ([0, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 1, 1])
    """
    n0, n1 = P0.normal, P1.normal
    if all(x == 0 for x in cross(n0, n1)):
        raise DegenerateConfigurationError("parallel planes have no bisector 2-plane of blending spheres")
    k = shrink(1 + dot3(n0, n1))  # > 0: unit normals that are not parallel
    m = [shrink((a + b) / k) for a, b in zip(n0, n1)]
    q, d = edge_line(P0, P1)
    return [*q, exact(0)], [*d, exact(0)], [*m, exact(1)]


def control_spheres(P0: OrientedPlane, P1: OrientedPlane, coords: Sequence[Sequence[Any]]) -> list[OrientedSphere]:
    """Spheres q + x e1 + y e2 of the bisector 2-plane for the given coordinates (x, y)."""
    q, e1, e2 = bisector_plane(P0, P1)
    out = []
    for x, y in coords:
        xv, yv = exact(x), exact(y)
        out.append(OrientedSphere.from_vector([shrink(a + xv * b + yv * c) for a, b, c in zip(q, e1, e2)]))
    return out


def variable_radius_blend(
    P0: OrientedPlane,
    P1: OrientedPlane,
    spheres: Sequence[Any],
    weights: Sequence[Any] | None = None,
    endpoint_factors: bool = False,
) -> BlendPatch:
    """The variable-radius blend along the Bezier curve of the given control spheres (rational with weights).
    ``endpoint_factors``: see :func:`symgeom.canal.algorithm.canal_patch` (double control points at an end)."""
    sph = [as_sphere(s) for s in spheres]
    for s in sph:
        if not (P0.in_contact(s) and P1.in_contact(s)):
            raise InputError(f"the control sphere {s} is not in the bisector 2-plane of the two planes")
    if weights is None:
        f = BezierCurve([list(s.vector) for s in sph])
    else:
        ws = [exact(w) for w in weights]
        f = BezierCurve([[w, *[w * x for x in s.vector]] for w, s in zip(ws, sph)], rational=True)
    return blend_from_curve(
        f, P0, P1, configuration="plane/plane, variable radius (Alg. 3.8)", endpoint_factors=endpoint_factors
    )


__all__ = ["bisector_plane", "control_spheres", "variable_radius_blend"]
