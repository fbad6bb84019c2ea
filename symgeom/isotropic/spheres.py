"""i-M spheres: vertical paraboloids of revolution and non-isotropic planes (Dahl 2014, sec. 1.2).

An i-M sphere is ``z = k (x^2 + y^2) + alpha x + beta y + gamma0``; k = 0 is a non-isotropic (non-vertical)
plane. In the Blaschke model it is the hyperplane ``(gamma0, alpha, beta, -1, 2k) . y = 0`` of P^4
(:mod:`symgeom.isotropic.blaschke`).

The isotropic model of Laguerre geometry (sec. 1.2, [47, 50]): the points of an i-M sphere are the oriented
tangent planes of one oriented sphere of R^3 (dahl_isotropic.md sec. 1.7), with the point/plane map of
:mod:`symgeom.isotropic.duality`:

    (k, alpha, beta, gamma0)  <->  centre C = (-alpha, -beta, gamma0 - k),  signed radius R = -(k + gamma0),
    inverse: k = -(C_3 + R)/2, alpha = -C_1, beta = -C_2, gamma0 = (C_3 - R)/2.

Signed radii follow the thesis (positive: normals point inside; :mod:`symgeom.laguerre.minkowski`). Planes
(k = 0) are the spheres touching omega = {X_3 = 0, normal -e_3}, the plane dual to the point at infinity;
``k = -gamma0`` gives point spheres (R = 0): all planes through one point of R^3.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from symgeom.errors import InputError
from symgeom.exact.field import Scalar, exact, shrink
from symgeom.laguerre.minkowski import OrientedSphere, as_sphere


@dataclass(frozen=True)
class IMSphere:
    """The i-M sphere ``z = k (x^2 + y^2) + alpha x + beta y + gamma0`` (exact coefficients).

    >>> S = IMSphere(1, 0, 0, 0)  # z = x^2 + y^2: the tangent planes of the sphere |X - (0, 0, -1)| = 1
    >>> S.contains((1, 2, 5)), S.oriented_sphere()
    (True, OrientedSphere((0, 0, -1); -1))
    """

    k: Any
    alpha: Any
    beta: Any
    gamma0: Any

    def __init__(self, k: Any, alpha: Any, beta: Any, gamma0: Any):
        for name, v in (("k", k), ("alpha", alpha), ("beta", beta), ("gamma0", gamma0)):
            object.__setattr__(self, name, exact(v))

    def height(self, x: Any, y: Any) -> Scalar:
        xx, yy = exact(x), exact(y)
        return shrink(self.k * (xx * xx + yy * yy) + self.alpha * xx + self.beta * yy + self.gamma0)

    def contains(self, p: Sequence[Any]) -> bool:
        x, y, z = (exact(v) for v in p)
        return self.height(x, y) == z

    def hyperplane(self) -> tuple[Scalar, ...]:
        """Its hyperplane (h_0, h_1, h_2, h_3, h_inf) of P^4: h . sigma(x) = x_0^2 (equation)."""
        return (self.gamma0, self.alpha, self.beta, exact(-1), shrink(2 * self.k))

    @classmethod
    def from_hyperplane(cls, h: Sequence[Any]) -> IMSphere:
        """The i-M sphere of a hyperplane of P^4 with h_3 != 0 (h_3 = 0: a vertical cylinder or plane)."""
        a = [exact(v) for v in h]
        if len(a) != 5:
            raise InputError("a hyperplane of P^4 has five coefficients")
        if a[3] == 0:
            raise InputError(
                "the hyperplane passes through the vertex of the Blaschke cylinder: it is a vertical circular "
                "cylinder or vertical plane, not an i-M sphere"
            )
        c = -a[3]
        return cls(shrink(a[4] / (2 * c)), shrink(a[1] / c), shrink(a[2] / c), shrink(a[0] / c))

    def oriented_sphere(self) -> OrientedSphere:
        """The oriented sphere of R^3 whose oriented tangent planes are the duals of this sphere's points."""
        return OrientedSphere(
            (shrink(-self.alpha), shrink(-self.beta), shrink(self.gamma0 - self.k)), shrink(-(self.k + self.gamma0))
        )

    @classmethod
    def from_oriented_sphere(cls, s: OrientedSphere | Sequence[Any]) -> IMSphere:
        sp = as_sphere(s)
        C, R = sp.center, sp.radius
        return cls(shrink(-(C[2] + R) / 2), shrink(-C[0]), shrink(-C[1]), shrink((C[2] - R) / 2))

    @classmethod
    def point_sphere(cls, X: Sequence[Any]) -> IMSphere:
        """The i-M sphere of all planes through the point X of R^3 (k = -gamma0)."""
        return cls.from_oriented_sphere(OrientedSphere.point(X))

    @classmethod
    def plane(cls, p: Any, q: Any, r: Any) -> IMSphere:
        """The non-isotropic plane z = p x + q y + r."""
        return cls(0, p, q, r)

    def __repr__(self) -> str:
        return f"IMSphere(z = {self.k}*(x^2 + y^2) + {self.alpha}*x + {self.beta}*y + {self.gamma0})"


__all__ = ["IMSphere"]
