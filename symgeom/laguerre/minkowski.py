"""Minkowski space R^{3,1}: oriented spheres as points, the Minkowski product and the tangential distance (Dahl
2014, sec. 2.2.1, eq. (2.1)-(2.2)): <v, v'> = v1 v1' + v2 v2' + v3 v3' - v4 v4', d(p0, p1) = ||p1 - p0||.

An oriented sphere is the point ``(x1, x2, x3; r)``, centre and *signed* radius: a positive radius means normals
pointing inside (the thesis's convention, dahl_blends.md sec. 1.2); a point is the sphere of radius 0. Spheres
are in *oriented contact* when their tangential distance is zero (they touch with equal unit normals). The
functions are generic in the scalars: exact ones, or ring elements with ``+ - *`` (polynomial Bezier objects).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.exact.grammar import number_to_string
from symgeom.exact.vectors import sign


def minkowski_product(v: Sequence[Any], w: Sequence[Any]):
    """<v, w> = v1 w1 + v2 w2 + v3 w3 - v4 w4 (Dahl 2014, eq. (2.1))."""
    if len(v) != 4 or len(w) != 4:
        raise InputError("Minkowski vectors have four coordinates (x1, x2, x3; x4)")
    return v[0] * w[0] + v[1] * w[1] + v[2] * w[2] - v[3] * w[3]


def minkowski_norm_squared(v: Sequence[Any]):
    """||v||^2 = <v, v> (may be negative: the norm itself is then imaginary)."""
    return minkowski_product(v, v)


def causal_type(norm_squared: Any) -> str:
    """'space-like', 'light-like' or 'time-like' for a Minkowski norm squared > 0, = 0, < 0 (Dahl 2014, sec. 1.1.2).

    >>> causal_type(-1), causal_character((1, 0, 0, 1))
    ('time-like', 'light-like')
    """
    s = sign(norm_squared)
    return "space-like" if s > 0 else "light-like" if s == 0 else "time-like"


def causal_character(v: Sequence[Any]) -> str:
    """The causal type of the vector v: the sign of ||v||^2."""
    return causal_type(minkowski_norm_squared(v))


@dataclass(frozen=True)
class OrientedSphere:
    """The oriented sphere ``(center; radius)``, a point of R^{3,1}. Exact coordinates (symbolic allowed).

    >>> p = OrientedSphere((0, 0, 1), 1); q = OrientedSphere((0, 0, -1), -1)
    >>> p.tangential_distance_squared(q)     # 4 - 4: they touch at the origin with equal normals
    0
    """

    center: tuple
    radius: Any

    def __init__(self, center: Sequence[Any], radius: Any):
        c = tuple(exact(x) for x in center)
        if len(c) != 3:
            raise InputError(f"a sphere centre has three coordinates, got {len(c)}")
        object.__setattr__(self, "center", c)
        object.__setattr__(self, "radius", exact(radius))

    @classmethod
    def from_vector(cls, v: Sequence[Any]) -> OrientedSphere:
        if len(v) != 4:
            raise InputError("an oriented sphere is (x1, x2, x3; r): four coordinates")
        return cls(v[:3], v[3])

    @classmethod
    def point(cls, p: Sequence[Any]) -> OrientedSphere:
        """A point of R^3 as the sphere of radius 0."""
        return cls(p, 0)

    @property
    def vector(self) -> tuple:
        return (*self.center, self.radius)

    def __iter__(self):
        return iter(self.vector)

    def __getitem__(self, i: int):
        return self.vector[i]

    def __len__(self) -> int:
        return 4

    def __sub__(self, other: Any) -> tuple:
        o = other.vector if isinstance(other, OrientedSphere) else tuple(other)
        return tuple(shrink(a - b) for a, b in zip(self.vector, o))

    def offset(self, d: Any) -> OrientedSphere:
        """The d-offset: translation by (0, 0, 0; -d) in R^{3,1}, i.e. the radius reduced by d."""
        return OrientedSphere(self.center, shrink(self.radius - exact(d)))

    def tangential_distance_squared(self, other: OrientedSphere | Sequence[Any]):
        """d(p, q)^2 = <q - p, q - p> (Dahl 2014, eq. (2.2))."""
        return shrink(minkowski_norm_squared(self - other))

    def in_oriented_contact(self, other: OrientedSphere | Sequence[Any]) -> bool:
        return self.tangential_distance_squared(other) == 0

    def touching_point(self, other: OrientedSphere) -> tuple:
        """The common point of two spheres in oriented contact: the radius-0 member of the parabolic pencil
        they span, (r_o p - r_p o) / (r_o - r_p) (Dahl 2014, eq. (2.6) with two spheres)."""
        if not self.in_oriented_contact(other):
            raise DegenerateConfigurationError("the spheres are not in oriented contact")
        r0, r1 = self.radius, other.radius
        if r0 == r1:
            raise DegenerateConfigurationError("equal spheres in contact have no single touching point")
        return tuple(shrink((r1 * a - r0 * b) / (r1 - r0)) for a, b in zip(self.center, other.center))

    def to_json(self) -> list[str]:
        return [number_to_string(x) for x in self.vector]

    def __repr__(self) -> str:
        return f"OrientedSphere(({', '.join(str(x) for x in self.center)}); {self.radius})"


def as_sphere(x: Any) -> OrientedSphere:
    return x if isinstance(x, OrientedSphere) else OrientedSphere.from_vector(list(x))


__all__ = [
    "OrientedSphere",
    "as_sphere",
    "causal_character",
    "causal_type",
    "minkowski_norm_squared",
    "minkowski_product",
]
