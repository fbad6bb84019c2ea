"""The Blaschke cylinder and the stereographic projection of isotropic space (Dahl 2014, eq. (1.11)-(1.13)).

    B : x_1^2 + x_2^2 - 2 x_0 x_inf = 0,                 x = (x_0, x_1, x_2, x_3, x_inf) in P^4,    (1.11)
    pi : (x_0, x_1, x_2, x_3, x_inf) -> (x_0, x_1, x_2, x_3),                                       (1.12)
    sigma = pi^{-1} : (x_0, x_1, x_2, x_3) -> (x_0^2, x_0 x_1, x_0 x_2, x_0 x_3, (x_1^2 + x_2^2)/2).  (1.13)

B is a quadric cone with vertex ``VERTEX = (0:0:0:1:0)`` (x_3 does not occur). Every point at infinity of P^3
off the isotropic absolute is sent to ``INFINITY = (0:0:0:0:1)``; the point f = (0:0:0:1) (the direction of
all vertical lines) is a base point of sigma. The line ``l = {x_0 = x_1 = x_2 = 0}`` through VERTEX and
INFINITY is the image of the vertical direction.

Hyperplanes ``h . y = 0`` of P^4 pull back under sigma to ``h_0 x_0^2 + h_1 x_0 x_1 + h_2 x_0 x_2 + h_3 x_0
x_3 + h_inf (x_1^2 + x_2^2)/2``: i-M spheres when h_3 != 0 (:mod:`symgeom.isotropic.spheres`), vertical
circular cylinders and vertical planes when h_3 = 0 (hyperplanes through VERTEX). i-M circles are the conics
``B cap (2-plane)`` whose plane does not pass through VERTEX (:mod:`symgeom.isotropic.circles`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.field import Scalar, exact, shrink
from symgeom.isotropic.polymap import PolyVector

VERTEX = (0, 0, 0, 1, 0)
INFINITY = (0, 0, 0, 0, 1)


def blaschke_form(y: Sequence[Any]) -> Scalar:
    """The equation (1.11) at a point of P^4: y_1^2 + y_2^2 - 2 y_0 y_inf."""
    if len(y) != 5:
        raise InputError("points of P^4 have five coordinates (x_0, x_1, x_2, x_3, x_inf)")
    a = [exact(v) for v in y]
    return shrink(a[1] * a[1] + a[2] * a[2] - 2 * a[0] * a[4])


def sigma(x: Sequence[Any]) -> tuple[Scalar, ...]:
    """(1.13) at a homogeneous point (x_0, x_1, x_2, x_3) of P^3 (weight first).

    >>> sigma((1, 2, -3, 5)), blaschke_form(sigma((1, 2, -3, 5)))
    ((1, 2, -3, 5, 13/2), 0)
    """
    if len(x) != 4:
        raise InputError("points of P^3 have four homogeneous coordinates (x_0, x_1, x_2, x_3)")
    a = [exact(v) for v in x]
    if a[0] == 0 and a[1] == 0 and a[2] == 0:
        raise InputError("sigma is undefined at the point f = (0:0:0:1) (its base point, the vertical direction)")
    return tuple(shrink(v) for v in (a[0] * a[0], a[0] * a[1], a[0] * a[2], a[0] * a[3], (a[1] ** 2 + a[2] ** 2) / 2))


def pi(y: Sequence[Any]) -> tuple[Scalar, ...]:
    """(1.12): forget x_inf."""
    if len(y) != 5:
        raise InputError("points of P^4 have five coordinates")
    return tuple(exact(v) for v in y[:4])


def sigma_map(F: PolyVector) -> PolyVector:
    """sigma o F for a homogeneous polynomial map F = (F_0, F_1, F_2, F_3) (curve or surface): five polynomials
    of twice the degree, primitive (common factors such as the F_0 of an i-M circle removed)."""
    if len(F) != 4:
        raise InputError("sigma acts on maps to P^3 (four homogeneous coordinates)")
    F0, F1, F2, F3 = F.coords
    m = F.mul
    return F.like([m(F0, F0), m(F0, F1), m(F0, F2), m(F0, F3), (m(F1, F1) + m(F2, F2)) * fmpq(1, 2)]).primitive()


__all__ = ["INFINITY", "VERTEX", "blaschke_form", "pi", "sigma", "sigma_map"]
