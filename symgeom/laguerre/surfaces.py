"""Natural quadrics as Laguerre data: oriented planes, spheres, cones and cylinders (Dahl 2014, sec. 2.2). The
oriented spheres in contact with a surface form its *isotropic hypersurface* in R^{3,1}:

* plane ``n . x = h`` (unit normal n): the hyperplane ``n . c - r = h``; touching point ``c - r n``;
* sphere ``S = (c_S; r_S)``: the light cone ``||x - S||^2 = 0``; touching point ``(r_S c - r c_S) / (r_S - r)``;
* cone (or cylinder) through inscribed spheres p0, p1 (a space-like line, Rem. 2.3): Cor. 2.5, eq. (2.7),
  ``<x - p0, d>^2 - ||x - p0||^2 ||d||^2 = 0`` (d = p1 - p0); tangent sphere and touching point, Lemma 2.4.

Offsetting by R is the translation (0, 0, 0; -R) of R^{3,1} (Rem. 2.1), which keeps every tangential distance.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.exact.grammar import number_to_string
from symgeom.exact.jsondata import check_keys, child, number_from_json
from symgeom.exact.vectors import cross, dot3, sign
from symgeom.laguerre.minkowski import (
    OrientedSphere,
    as_sphere,
    minkowski_norm_squared,
    minkowski_product,
)


def _sign_or_none(x) -> int | None:
    try:
        return sign(x)
    except FieldError:
        return None


class NaturalQuadric:
    """Common interface of the oriented natural quadrics."""

    kind: str = "quadric"

    def isotropic_value(self, x: Any):
        """The isotropic equation at the sphere x: zero exactly when x is in oriented contact."""
        raise NotImplementedError

    def in_contact(self, x: Any) -> bool:
        return self.isotropic_value(x) == 0

    def touching_point(self, x: Any) -> tuple:
        raise NotImplementedError

    def contains_point(self, p: Sequence[Any]) -> bool:
        """Is the point p on the surface? (The point sphere (p; 0) is in oriented contact.)"""
        return self.isotropic_value(OrientedSphere.point(p)) == 0

    def offset(self, d: Any) -> NaturalQuadric:
        raise NotImplementedError

    def transform(self, matrix: Sequence[Sequence[Any]], translation: Sequence[Any]) -> NaturalQuadric:
        """The image under x -> M x + t for an exact rotation M (orthogonal, determinant 1)."""
        raise NotImplementedError

    def isotropic_polynomial(self, names: Sequence[str] = ("x1", "x2", "x3", "x4")):
        """The isotropic equation as an exact polynomial in symbolic sphere coordinates."""
        xs = [exact(n) for n in names]
        return self.isotropic_value(OrientedSphere(xs[:3], xs[3]))


def _check_rotation(M: Sequence[Sequence[Any]]) -> list[list[Any]]:
    m = [[exact(x) for x in row] for row in M]
    if len(m) != 3 or any(len(r) != 3 for r in m):
        raise InputError("a rotation is a 3 x 3 matrix")
    for i in range(3):
        for j in range(3):
            s = sum((m[k][i] * m[k][j] for k in range(3)), exact(0))
            if s != (1 if i == j else 0):
                raise InputError("the matrix is not orthogonal (M^T M != I), exactly")
    if dot3(m[0], cross(m[1], m[2])) != 1:
        raise InputError("the matrix has determinant -1: reflections reverse orientations; use a rotation")
    return m


def _apply(m, t, p):
    return tuple(shrink(dot3(m[i], p) + t[i]) for i in range(3))


class OrientedPlane(NaturalQuadric):
    """The oriented plane ``n . x = h`` with exact unit normal n (the normal is its orientation).

    >>> P = OrientedPlane((0, 0, 1), 0)
    >>> P.in_contact(OrientedSphere((1, 2, 3), 3)), P.touching_point(OrientedSphere((1, 2, 3), 3))
    (True, (1, 2, 0))
    """

    kind = "plane"

    def __init__(self, normal: Sequence[Any], offset: Any):
        n = tuple(exact(x) for x in normal)
        if len(n) != 3:
            raise InputError("a plane normal has three coordinates")
        nn = dot3(n, n)
        if nn != 1:
            raise InputError(
                f"the plane normal must be a unit vector exactly (n . n = {nn}); divide by its length, which "
                "may be irrational, e.g. '1/sqrt(3)'"
            )
        self.normal = n
        self.offset_value = exact(offset)

    @property
    def h(self):
        return self.offset_value

    def isotropic_value(self, x: Any):
        s = as_sphere(x)
        return shrink(dot3(self.normal, s.center) - s.radius - self.offset_value)

    def touching_point(self, x: Any) -> tuple:
        s = as_sphere(x)
        if not self.in_contact(s):
            raise DegenerateConfigurationError("the sphere is not in oriented contact with the plane")
        return tuple(shrink(c - s.radius * n) for c, n in zip(s.center, self.normal))

    def oriented_normal(self, p: Sequence[Any]) -> tuple:
        return self.normal

    def offset(self, d: Any) -> OrientedPlane:
        return OrientedPlane(self.normal, shrink(self.offset_value + exact(d)))

    def transform(self, matrix, translation) -> OrientedPlane:
        m = _check_rotation(matrix)
        t = [exact(x) for x in translation]
        n2 = _apply(m, [0, 0, 0], self.normal)
        return OrientedPlane(n2, shrink(self.offset_value + dot3(n2, t)))

    def opposite(self) -> OrientedPlane:
        return OrientedPlane([-x for x in self.normal], -self.offset_value)

    def to_json(self) -> dict:
        return {
            "type": "plane",
            "normal": [number_to_string(x) for x in self.normal],
            "offset": number_to_string(self.offset_value),
        }

    def __repr__(self) -> str:
        return f"OrientedPlane(normal={self.normal}, offset={self.offset_value})"


class SphereSurface(NaturalQuadric):
    """An oriented sphere used as a surface (positive radius: normals inward)."""

    kind = "sphere"

    def __init__(self, sphere: OrientedSphere | Sequence[Any]):
        self.sphere = as_sphere(sphere)
        if self.sphere.radius == 0:
            raise InputError("a sphere surface needs a non-zero radius")

    def isotropic_value(self, x: Any):
        return self.sphere.tangential_distance_squared(as_sphere(x))

    def touching_point(self, x: Any) -> tuple:
        return self.sphere.touching_point(as_sphere(x))

    def oriented_normal(self, p: Sequence[Any]) -> tuple:
        return tuple(shrink((c - q) / self.sphere.radius) for c, q in zip(self.sphere.center, p))

    def offset(self, d: Any) -> SphereSurface:
        s = self.sphere.offset(d)
        if s.radius == 0:
            raise DegenerateConfigurationError(
                f"the {d}-offset of the sphere of radius {self.sphere.radius} is its centre, a point: the radius {d} "
                "equals the sphere's, so the ball fills the sphere (choose a smaller radius)"
            )
        return SphereSurface(s)

    def transform(self, matrix, translation) -> SphereSurface:
        m = _check_rotation(matrix)
        t = [exact(x) for x in translation]
        return SphereSurface(OrientedSphere(_apply(m, t, self.sphere.center), self.sphere.radius))

    def to_json(self) -> dict:
        return {"type": "sphere", "sphere": self.sphere.to_json()}

    def __repr__(self) -> str:
        return f"SphereSurface({self.sphere})"


class Cone(NaturalQuadric):
    """A cone or cylinder given by two inscribed oriented spheres p0, p1: the line p(u) = p0 + u (p1 - p0)
    of R^{3,1} (Dahl 2014, eq. (2.3)). The line must be space-like, ||p1 - p0||^2 > 0 (Rem. 2.3)."""

    kind = "cone"

    def __init__(self, p0: OrientedSphere | Sequence[Any], p1: OrientedSphere | Sequence[Any]):
        self.p0 = as_sphere(p0)
        self.p1 = as_sphere(p1)
        d = self.p1 - self.p0
        if all(x == 0 for x in d):
            raise DegenerateConfigurationError(
                f"the two spheres of the cone coincide ({self.p0}): they span no line of R^{{3,1}}; a cone needs "
                "two distinct inscribed spheres (Dahl 2014, eq. (2.3))"
            )
        if self.p0.radius == 0 and self.p1.radius == 0:
            raise DegenerateConfigurationError(
                f"both spheres of the cone have radius 0 ({self.p0}, {self.p1}): a cone needs at least one sphere "
                "of nonzero radius; two points give a line (a radius-0 sphere alone is the cone's vertex)"
            )
        self.direction = d
        self.norm2 = shrink(minkowski_norm_squared(d))
        s = _sign_or_none(self.norm2)
        if s is not None and s <= 0:
            what = (
                "light-like: its spheres touch at one point and envelope a plane"
                if s == 0
                else ("time-like: its spheres are nested and have no real envelope")
            )
            raise InputError(
                f"the line through {self.p0} and {self.p1} is {what}; a cone needs a space-like line, "
                "||p1 - p0||^2 > 0 (Dahl 2014, Rem. 2.3)"
            )
        if s is None and self.norm2 == 0:
            raise InputError("the line through the two spheres is light-like (||p1 - p0||^2 = 0): not a cone")

    @property
    def kind_name(self) -> str:
        return "cylinder" if self.is_cylinder else "cone"

    @property
    def is_cylinder(self) -> bool:
        return self.direction[3] == 0

    def sphere_at(self, u: Any) -> OrientedSphere:
        uu = exact(u)
        return OrientedSphere.from_vector([shrink(a + uu * b) for a, b in zip(self.p0.vector, self.direction)])

    def apex(self) -> tuple:
        """The apex: the point of the line with radius 0 (a cylinder has none: its apex is at infinity)."""
        if self.is_cylinder:
            raise DegenerateConfigurationError("a cylinder has its apex at infinity")
        u = -self.p0.radius / self.direction[3]
        return self.sphere_at(u).center

    def axis_direction(self) -> tuple:
        return tuple(self.direction[:3])

    def isotropic_value(self, x: Any):
        """Cor. 2.5, eq. (2.7): <x - p0, d>^2 - ||x - p0||^2 ||d||^2."""
        s = as_sphere(x)
        xp = s - self.p0
        k = minkowski_product(xp, self.direction)
        return shrink(k * k - minkowski_norm_squared(xp) * self.norm2)

    def tangent_sphere(self, x: Any, check: bool = True) -> OrientedSphere:
        """Lemma 2.4, eq. (2.5): the sphere p(u0) of the cone in oriented contact with x (``check=False``
        skips the contact test, for symbolic data whose contact holds only modulo relations)."""
        s = as_sphere(x)
        if check and not self.in_contact(s):
            raise DegenerateConfigurationError(
                f"the sphere {s} is not in oriented contact with the cone (Cor. 2.5 gives "
                f"{self.isotropic_value(s)}, not 0)"
            )
        u0 = minkowski_product(s - self.p0, self.direction) / self.norm2
        return self.sphere_at(u0)

    def touching_point(self, x: Any, check: bool = True) -> tuple:
        """Lemma 2.4, eq. (2.6): the apex of the parabolic pencil of x and p(u0)."""
        s = as_sphere(x)
        p = self.tangent_sphere(s, check)
        if p.radius == s.radius:
            raise DegenerateConfigurationError("the sphere coincides with a sphere of the cone")
        return tuple(shrink((p.radius * q - s.radius * c) / (p.radius - s.radius)) for q, c in zip(s.center, p.center))

    def oriented_normal(self, p: Sequence[Any]) -> tuple:
        """The oriented unit normal at a point p of the cone (not the apex)."""
        q = OrientedSphere.point(p)
        if not self.in_contact(q):
            raise DegenerateConfigurationError(f"the point {tuple(p)} is not on the cone")
        s = self.tangent_sphere(q)
        if s.radius == 0:
            raise DegenerateConfigurationError("the normal is undefined at the apex")
        return tuple(shrink((c - x) / s.radius) for c, x in zip(s.center, q.center))

    def offset(self, d: Any) -> Cone:
        q0, q1 = self.p0.offset(d), self.p1.offset(d)
        if q0.radius == 0 and q1.radius == 0:
            raise DegenerateConfigurationError(
                f"the {d}-offset of the cylinder of radius {self.p0.radius} is its axis, a line: the radius {d} "
                "equals the cylinder's, so the ball fills the cylinder (choose a smaller radius)"
            )
        return Cone(q0, q1)

    def transform(self, matrix, translation) -> Cone:
        m = _check_rotation(matrix)
        t = [exact(x) for x in translation]
        return Cone(
            OrientedSphere(_apply(m, t, self.p0.center), self.p0.radius),
            OrientedSphere(_apply(m, t, self.p1.center), self.p1.radius),
        )

    def same_surface(self, other: Cone) -> bool:
        """Do both define the same oriented cone (the same line of R^{3,1})?"""
        return isinstance(other, Cone) and self.contains_sphere(other.p0) and self.contains_sphere(other.p1)

    def contains_sphere(self, x: Any) -> bool:
        """Is x on the line of the cone (an inscribed sphere)?"""
        r, d = as_sphere(x) - self.p0, self.direction
        return all(r[i] * d[j] - r[j] * d[i] == 0 for i in range(4) for j in range(i + 1, 4))

    def to_json(self) -> dict:
        return {"type": self.kind_name, "spheres": [self.p0.to_json(), self.p1.to_json()]}

    def __repr__(self) -> str:
        return f"Cone({self.p0}, {self.p1})"


QUADRIC_KEYS = {
    "plane": ("type", "normal", "offset"),
    "sphere": ("type", "sphere"),
    "cone": ("type", "spheres"),
    "cylinder": ("type", "spheres"),
}
"""The keys each Laguerre surface type is read from (besides ``"meta"``, the free object)."""

CAD_IMPORT_KEYS = {
    "plane": ("unit_exact",),
    "sphere": (),
    "cone": ("frame", "ref_radius", "semi_angle"),
    "cylinder": ("frame",),
}
"""The keys ``symgeom import`` writes next to an analytic face (:func:`symgeom.cad.reading.analytic_json`),
accepted and not read."""


def check_quadric_keys(d: Any, where: str = "", extra: tuple = ()) -> None:
    """Refuse an unknown key of a Laguerre surface ``d`` (an object whose ``"type"`` is plane, sphere, cone or
    cylinder; anything else is left to :func:`quadric_from_json`), naming its JSON Pointer.

    >>> check_quadric_keys({"type": "sphere", "sphere": ["0", "0", "0", "1"], "unit_exact": True}, "/surfaces/1")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: /surfaces/1/unit_exact: unknown key 'unit_exact' of a sphere (known: type, sphere, meta)
    """
    t = d.get("type") if isinstance(d, dict) else None
    if isinstance(t, str) and t in QUADRIC_KEYS:
        check_keys(d, (*QUADRIC_KEYS[t], *extra), where, f"a {t}", also=CAD_IMPORT_KEYS[t], schema=t)


def quadric_from_json(d: Any, where: str = "", extra: tuple = ()) -> NaturalQuadric:
    """Parse ``{"type": "plane", "normal": [...], "offset": h}``, ``{"type": "sphere", "sphere": [x, y, z, r]}``
    or ``{"type": "cone" | "cylinder", "spheres": [[x, y, z, r], [x, y, z, r]]}`` (exact numbers; ``where`` is
    the JSON Pointer of ``d``, for messages; ``extra``: further keys the caller reads, e.g. ``"bounds"`` in a
    march spec). Unknown keys are errors naming their pointer, except inside ``"meta"``.

    >>> quadric_from_json({"type": "sphere", "sphere": ["0", "0", "0", "1"], "meta": {"note": "unit"}})
    SphereSurface(OrientedSphere((0, 0, 0); 1))
    >>> quadric_from_json({"type": "plane", "normal": ["0", "0", "1"], "ofset": "0"}, "/surfaces/0")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: /surfaces/0/ofset: unknown key 'ofset' of a plane (did you mean 'offset'? known: \
type, normal, offset, meta; and 1 keys that symgeom's commands write: symgeom schema plane)
    """

    def numbers(v: Any, n: int, at: str) -> list:
        if not isinstance(v, list) or len(v) != n:
            raise InputError(f"{at}: expected a list of {n} numbers")
        return [number_from_json(x, child(at, i)) for i, x in enumerate(v)]

    def vector(key: str, n: int) -> list:
        return numbers(d[key], n, child(where, key))

    if not isinstance(d, dict) or "type" not in d:
        raise InputError(f"{where or '/'}: a surface is an object with a 'type'")
    t = d["type"]
    check_quadric_keys(d, where, extra)
    try:
        if t == "plane":
            return OrientedPlane(vector("normal", 3), number_from_json(d["offset"], child(where, "offset")))
        if t == "sphere":
            return SphereSurface(vector("sphere", 4))
        if t in ("cone", "cylinder"):
            sp = d["spheres"]
            at = child(where, "spheres")
            if not isinstance(sp, list) or len(sp) != 2:
                raise InputError(f"{at}: a {t} needs two inscribed oriented spheres [x, y, z, r]")
            c = Cone(*[numbers(s, 4, child(at, i)) for i, s in enumerate(sp)])
            if t == "cylinder" and not c.is_cylinder:
                raise InputError(f"{at}: the two spheres of a cylinder must have equal radii")
            return c
    except KeyError as err:
        raise InputError(f"{where or '/'}: a surface of type {t!r} needs the key {err}") from None
    raise InputError(f"{child(where, 'type')}: unknown surface type {t!r:.40} (plane, sphere, cone, cylinder)")


__all__ = [
    "CAD_IMPORT_KEYS",
    "QUADRIC_KEYS",
    "Cone",
    "NaturalQuadric",
    "OrientedPlane",
    "SphereSurface",
    "check_quadric_keys",
    "quadric_from_json",
]
