"""Touching curves: Lemma 2.4 and its plane and sphere analogues applied to curves of spheres.

A curve of spheres f(t) = (s(t); r(t)) is a Bezier curve of dimension 4 (rational: weight points
``(w, w x1, w x2, w x3, w r)``). Its touching curve is computed in homogeneous coordinates, without division, and
has the degree the thesis states (Dahl 2014, sec. 3.2.2): ``2 deg f`` on a cone, ``deg f`` on a plane or a sphere.
With f = Q / w and the cone through p0, p1 (d = p1 - p0, D = ||d||^2), Lemma 2.4 reads s = <Q - w p0, d>,
P = w D p0 + s d, T = (P4 Q - Q4 P) / (w (P4 - D Q4)); the same formulas serve constant spheres and families.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.bezier import BezierCurve
from symgeom.bezier.form import BernsteinForm
from symgeom.errors import InputError
from symgeom.exact.vectors import dot
from symgeom.laguerre.minkowski import minkowski_norm_squared, minkowski_product
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface


def homogeneous_parts(f: BernsteinForm) -> tuple[Any, list[Any]]:
    """(w, [Q1, ..., Qn]) as polynomial Bezier objects, for a rational or polynomial Bezier object."""
    cls = type(f)
    if f.rational:
        net = f.points
        hom = cls(net)  # the weight points as a polynomial object
        comps = [hom.component(i) for i in range(hom.dimension)]
        return comps[0], comps[1:]
    w = cls(_ones_like(f))
    return w, [f.component(i) for i in range(f.dimension)]


def _ones_like(f: BernsteinForm):
    def build(depth: int):
        if depth == f.k:
            return [1]
        return [build(depth + 1) for _ in range(f.degrees[depth] + 1)]

    return build(0)


def from_homogeneous(w: Any, parts: Sequence[Any]) -> BernsteinForm:
    """A rational Bezier object with weight w and homogeneous coordinates ``parts`` (polynomial objects)."""
    stacked = BernsteinForm.stack([w, *parts])
    cls = type(w)
    return cls(stacked.control_net(), rational=True)


def touching_curve(f: BezierCurve, surface: NaturalQuadric) -> BezierCurve:
    """The touching curve of the curve of spheres ``f`` (dimension 4) with a natural quadric: a rational
    space curve, assuming every sphere f(t) is in oriented contact with the surface (checked separately by
    :func:`contact_residual`).

    >>> from symgeom.bezier import BezierCurve
    >>> f = BezierCurve([[0, 0, 1, 1], [2, 0, 1, 1]])          # unit balls rolling on the plane z = 0
    >>> P = OrientedPlane((0, 0, 1), 0)
    >>> contact_residual(f, P).is_zero(), touching_curve(f, P).points
    (True, [[1, 0, 0, 0], [1, 2, 0, 0]])
    """
    if f.dimension != 4:
        raise InputError("a curve of spheres has dimension 4: (x1, x2, x3; r)")
    w, Q = homogeneous_parts(f)
    if isinstance(surface, OrientedPlane):
        n = surface.normal
        parts = [Q[i] - Q[3] * n[i] for i in range(3)]
        return from_homogeneous(w, parts)
    if isinstance(surface, SphereSurface):
        c, rs = surface.sphere.center, surface.sphere.radius
        weight = w * rs - Q[3]
        parts = [Q[i] * rs - Q[3] * c[i] for i in range(3)]
        return from_homogeneous(weight, parts)
    if isinstance(surface, Cone):
        p0 = surface.p0.vector
        d = surface.direction
        D = surface.norm2
        s = minkowski_product(Q, d) - w * minkowski_product(p0, d)  # <Q - w p0, d>
        P = [w * (D * p0[i]) + s * d[i] for i in range(4)]
        weight = w * (P[3] - Q[3] * D)
        parts = [P[3] * Q[i] - Q[3] * P[i] for i in range(3)]
        return from_homogeneous(weight, parts)
    raise InputError(f"no touching curve for {type(surface).__name__}")


def contact_residual(f: BezierCurve, surface: NaturalQuadric) -> BezierCurve:
    """The isotropic equation of the surface along the curve of spheres f, as a scalar Bezier curve in the
    homogeneous coordinates (identically zero exactly when every f(t) is in oriented contact)."""
    w, Q = homogeneous_parts(f)
    if isinstance(surface, OrientedPlane):
        return dot(Q[:3], surface.normal) - Q[3] - w * surface.h
    if isinstance(surface, SphereSurface):
        S = surface.sphere.vector
        return minkowski_norm_squared([Q[i] - w * S[i] for i in range(4)])
    if isinstance(surface, Cone):
        p0 = surface.p0.vector
        X = [Q[i] - w * p0[i] for i in range(4)]
        k = minkowski_product(X, surface.direction)
        return k * k - minkowski_norm_squared(X) * surface.norm2
    raise InputError(f"no isotropic equation for {type(surface).__name__}")


def point_residual(curve: BernsteinForm, surface: NaturalQuadric) -> BernsteinForm:
    """The implicit equation of the surface along a curve (or surface) of points, homogeneous; identically zero
    exactly when the points lie on the surface."""
    w, X = homogeneous_parts(curve)
    if len(X) != 3:
        raise InputError("points of R^3 have three coordinates")
    zero = X[0] * 0
    if isinstance(surface, OrientedPlane):
        return dot(X, surface.normal) - w * surface.h
    if isinstance(surface, SphereSurface):
        c, r = surface.sphere.center, surface.sphere.radius
        Y = [X[i] - w * c[i] for i in range(3)]
        return dot(Y, Y) - (w * w) * (r * r)
    if isinstance(surface, Cone):
        p0 = surface.p0.vector
        Y = [X[i] - w * p0[i] for i in range(3)] + [zero - w * p0[3]]
        k = minkowski_product(Y, surface.direction)
        return k * k - minkowski_norm_squared(Y) * surface.norm2
    raise InputError(f"no implicit equation for {type(surface).__name__}")


__all__ = ["contact_residual", "from_homogeneous", "homogeneous_parts", "point_residual", "touching_curve"]
