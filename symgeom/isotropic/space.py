"""Isotropic space R^3_{++0}: the degenerate metric and its isometry group (Dahl 2014, sec. 1.2 and 1.2.1).

Scalar product and metric, eq. (1.7)-(1.8)::

    <v, v'> = v_x v'_x + v_y v'_y,        |p - p'|^2 = (p_x - p'_x)^2 + (p_y - p'_y)^2.

Distances are measured in the top view (the projection to z = 0). The isometries listed in sec. 1.2.1 --
translations, rotations about the z axis, reflections in horizontal and vertical planes, vertical scalings by a
positive factor and vertical shears -- generate the group

    G = { (x, y, z) -> (R (x, y) + (t1, t2),  a x + b y + c z + d) : R in O(2), c != 0 },

all *affine* maps preserving (1.8) (the thesis says "linear transformations"; translations are not linear,
erratum ``dahl2014.sec1.2.1.isometries`` of :mod:`derivations.dahl2014_ch1_isotropic`, which also proves that
G is exactly the group of affine maps preserving (1.8)). An :class:`IsotropicIsometry` is one element of G with
exact entries: ``R`` must be orthogonal exactly and ``c`` nonzero (c < 0 contains the reflection in a
horizontal plane). Uniform scalings are *not* isometries; they are i-M transformations (ch. 6,
:mod:`symgeom.isotropic.moebius`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from symgeom.errors import InputError
from symgeom.exact.field import Scalar, exact, shrink
from symgeom.exact.grammar import number_to_string
from symgeom.exact.vectors import sign
from symgeom.isotropic.linalg import mat_mul
from symgeom.isotropic.polymap import apply_matrix


def isotropic_product(v: Sequence[Any], w: Sequence[Any]) -> Scalar:
    """<v, w> = v_x w_x + v_y w_y (eq. (1.7)); the z components do not count."""
    if len(v) != 3 or len(w) != 3:
        raise InputError("vectors of isotropic space have three coordinates")
    a, b = [exact(x) for x in v], [exact(x) for x in w]
    return shrink(a[0] * b[0] + a[1] * b[1])


def isotropic_distance_squared(p: Sequence[Any], q: Sequence[Any]) -> Scalar:
    """|p - q|^2 = (p_x - q_x)^2 + (p_y - q_y)^2 (eq. (1.8)): the distance of the top views.

    >>> isotropic_distance_squared((0, 0, 5), (3, 4, -1)), IsotropicIsometry.rational_rotation(2)((1, 0, 7))
    (25, (-3/5, 4/5, 7))
    """
    d = [exact(a) - exact(b) for a, b in zip(p, q)]
    return isotropic_product(d, d)


def is_isotropic_direction(v: Sequence[Any]) -> bool:
    """Isotropic = vertical: the direction has zero isotropic length (and is not zero)."""
    a = [exact(x) for x in v]
    if all(x == 0 for x in a):
        raise InputError("the zero vector has no direction")
    return a[0] == 0 and a[1] == 0


@dataclass(frozen=True)
class IsotropicIsometry:
    """The isometry ``(x, y, z) -> (R (x, y) + t, a x + b y + c z + d)`` of R^3_{++0} with exact entries.

    ``rotation`` is the 2x2 block R (orthogonal, exactly), ``translation`` = (t1, t2), ``shear`` = (a, b),
    ``scale`` = c (nonzero) and ``lift`` = d. Compose with ``g * h`` (apply h first), invert with
    :meth:`inverse`.
    """

    rotation: tuple
    translation: tuple
    shear: tuple
    scale: Any
    lift: Any

    def __init__(
        self,
        rotation: Sequence[Sequence[Any]] = ((1, 0), (0, 1)),
        translation: Sequence[Any] = (0, 0),
        shear: Sequence[Any] = (0, 0),
        scale: Any = 1,
        lift: Any = 0,
    ):
        R = tuple(tuple(exact(x) for x in row) for row in rotation)
        if len(R) != 2 or any(len(r) != 2 for r in R):
            raise InputError("the rotation block of an isotropic isometry is a 2 x 2 matrix")
        if [[R[0][i] * R[0][j] + R[1][i] * R[1][j] for j in range(2)] for i in range(2)] != [[1, 0], [0, 1]]:
            raise InputError(
                "the horizontal part must be orthogonal exactly (R^T R = I); use rational rotations such "
                "as ((3/5, -4/5), (4/5, 3/5)) or radicals like sqrt(2)/2"
            )
        t = tuple(exact(x) for x in translation)
        sh = tuple(exact(x) for x in shear)
        if len(t) != 2 or len(sh) != 2:
            raise InputError("translation (t1, t2) and shear (a, b) have two entries each")
        c = exact(scale)
        if c == 0:
            raise InputError("the vertical scale c of an isotropic isometry must be nonzero")
        for name, value in (("rotation", R), ("translation", t), ("shear", sh), ("scale", c), ("lift", exact(lift))):
            object.__setattr__(self, name, value)

    # -- the generators of sec. 1.2.1 ----------------------------------------------------------------------
    @classmethod
    def identity(cls) -> IsotropicIsometry:
        return cls()

    @classmethod
    def translation_by(cls, t1: Any, t2: Any, t3: Any) -> IsotropicIsometry:
        return cls(translation=(t1, t2), lift=t3)

    @classmethod
    def rotation_about_z(cls, cos: Any, sin: Any) -> IsotropicIsometry:
        """Rotation about the z axis by the angle with the given exact cosine and sine (cos^2 + sin^2 = 1)."""
        c, s = exact(cos), exact(sin)
        return cls(rotation=((c, -s), (s, c)))

    @classmethod
    def rational_rotation(cls, tau: Any) -> IsotropicIsometry:
        """Rotation with tan(theta / 2) = tau (rational): cos = (1 - tau^2)/(1 + tau^2), sin = 2 tau/(1 + tau^2)."""
        t = exact(tau)
        d = 1 + t * t
        return cls.rotation_about_z((1 - t * t) / d, 2 * t / d)

    @classmethod
    def reflection_in_vertical_plane(cls, normal: Sequence[Any], offset: Any = 0) -> IsotropicIsometry:
        """Reflection in the vertical plane n_x x + n_y y = offset (n = (n_x, n_y) nonzero, any length)."""
        nx, ny = (exact(x) for x in normal)
        nn = nx * nx + ny * ny
        if nn == 0:
            raise InputError("a vertical plane needs a nonzero horizontal normal")
        h = exact(offset)
        R = ((1 - 2 * nx * nx / nn, -2 * nx * ny / nn), (-2 * nx * ny / nn, 1 - 2 * ny * ny / nn))
        return cls(rotation=R, translation=(2 * h * nx / nn, 2 * h * ny / nn))

    @classmethod
    def reflection_in_horizontal_plane(cls, height: Any = 0) -> IsotropicIsometry:
        """Reflection in the plane z = height: z -> 2 height - z."""
        return cls(scale=-1, lift=2 * exact(height))

    @classmethod
    def vertical_scaling(cls, c: Any) -> IsotropicIsometry:
        """z -> c z with c > 0 (sec. 1.2.1: 'vertical scalings by a strictly positive factor')."""
        cc = exact(c)
        if sign(cc) <= 0:
            raise InputError(
                "a vertical scaling needs a positive factor; c < 0 is a scaling composed with the "
                "reflection in z = 0 (reflection_in_horizontal_plane)"
            )
        return cls(scale=cc)

    @classmethod
    def vertical_shear(cls, a: Any, b: Any) -> IsotropicIsometry:
        """z -> z + a x + b y."""
        return cls(shear=(a, b))

    # -- action ----------------------------------------------------------------------------------------------
    def matrix(self) -> list[list[Scalar]]:
        """The 4 x 4 matrix acting on homogeneous points (w, w x, w y, w z), weight first."""
        R, t, (a, b) = self.rotation, self.translation, self.shear
        return [
            [exact(1), exact(0), exact(0), exact(0)],
            [t[0], R[0][0], R[0][1], exact(0)],
            [t[1], R[1][0], R[1][1], exact(0)],
            [self.lift, a, b, self.scale],
        ]

    def __call__(self, p: Sequence[Any]) -> tuple[Scalar, Scalar, Scalar]:
        x, y, z = (exact(v) for v in p)
        R, t, (a, b) = self.rotation, self.translation, self.shear
        return (
            shrink(R[0][0] * x + R[0][1] * y + t[0]),
            shrink(R[1][0] * x + R[1][1] * y + t[1]),
            shrink(a * x + b * y + self.scale * z + self.lift),
        )

    def __mul__(self, other: IsotropicIsometry) -> IsotropicIsometry:
        """The composition self o other (other first)."""
        if not isinstance(other, IsotropicIsometry):
            return NotImplemented
        P = mat_mul(self.matrix(), other.matrix())
        return IsotropicIsometry(
            ((P[1][1], P[1][2]), (P[2][1], P[2][2])), (P[1][0], P[2][0]), (P[3][1], P[3][2]), P[3][3], P[3][0]
        )

    def inverse(self) -> IsotropicIsometry:
        R, t, (a, b), c, d = self.rotation, self.translation, self.shear, self.scale, self.lift
        Rt = ((R[0][0], R[1][0]), (R[0][1], R[1][1]))
        ti = (-(Rt[0][0] * t[0] + Rt[0][1] * t[1]), -(Rt[1][0] * t[0] + Rt[1][1] * t[1]))
        # z = (z' - a x - b y - d) / c with (x, y) = Rt (x', y') + ti
        ai = -(a * Rt[0][0] + b * Rt[1][0]) / c
        bi = -(a * Rt[0][1] + b * Rt[1][1]) / c
        di = -(a * ti[0] + b * ti[1] + d) / c
        return IsotropicIsometry(rotation=Rt, translation=ti, shear=(ai, bi), scale=1 / c, lift=di)

    def apply_homogeneous(self, F):
        """The image of a :class:`~symgeom.isotropic.polymap.PolyVector` (w, w x, w y, w z)."""
        return apply_matrix(self.matrix(), F)

    def is_identity(self) -> bool:
        return self.matrix() == IsotropicIsometry().matrix()

    def __repr__(self) -> str:
        R, t, sh = self.rotation, self.translation, self.shear
        return (
            f"IsotropicIsometry(x' = {R[0][0]}*x + {R[0][1]}*y + {t[0]}, y' = {R[1][0]}*x + {R[1][1]}*y + {t[1]}, "
            f"z' = {sh[0]}*x + {sh[1]}*y + {self.scale}*z + {self.lift})"
        )

    def to_json(self) -> dict:
        s = number_to_string
        return {
            "rotation": [[s(x) for x in row] for row in self.rotation],
            "translation": [s(x) for x in self.translation],
            "shear": [s(x) for x in self.shear],
            "scale": s(self.scale),
            "lift": s(self.lift),
            "map": "(x, y, z) -> (R (x, y) + translation, shear . (x, y) + scale z + lift)",
        }


__all__ = [
    "IsotropicIsometry",
    "is_isotropic_direction",
    "isotropic_distance_squared",
    "isotropic_product",
]
