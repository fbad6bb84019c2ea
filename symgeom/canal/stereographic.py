"""The generalized stereographic projection and the lifting (Dahl 2014, eq. (2.23)-(2.24), (3.3)-(3.4)).

    P_S(U0, U1) = (U0 conj(U0) + U1 conj(U1), 2 Re(U0 conj(U1)), 2 Im(U0 conj(U1)), U0 conj(U0) - U1 conj(U1))

maps C^2 (homogeneously: P_S(lambda U) = |lambda|^2 P_S(U)) onto the unit sphere x0^2 = x1^2 + x2^2 + x3^2; every
circle of the sphere is the image of a real line of CP^1 ([29], Lemma 2). Its inverse on a polynomial curve on the
sphere is the lifting L(x) = (U0, U0 (x0 - x3) / (x1 + i x2)), U0 = gcd(x0 + x3, x1 + i x2) in K(i)[t], undefined
for the constant curves (1, 0, 0, +-1) (:func:`liftable`; rotate first). Quaternion form (dahl_blends.md
sec. 1.4): with q = U0 + j U1, q i conj(q) = x3 i + x2 j - x1 k, |q|^2 = x0.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import exact, shrink
from symgeom.exact.upoly import UPoly

I = exact("I")


def stereographic_projection(U0: Any, U1: Any) -> tuple:
    """P_S(U0, U1) for exact complex numbers or :class:`UPoly` (then four real UPolys).

    >>> stereographic_projection(1, 0), stereographic_projection(1, "I")     # the north pole; (1, 0, -1, 0)
    ((1, 0, 0, 1), (2, 0, -2, 0))
    """
    if isinstance(U0, UPoly) or isinstance(U1, UPoly):
        U0 = U0 if isinstance(U0, UPoly) else UPoly([U0])
        U1 = U1 if isinstance(U1, UPoly) else UPoly([U1])
        n0 = (U0 * U0.conjugate()).real_part()
        n1 = (U1 * U1.conjugate()).real_part()
        m = U0 * U1.conjugate()
        return (n0 + n1, m.real_part().scale(2), m.imag_part().scale(2), n0 - n1)
    u0, u1 = exact(U0), exact(U1)
    c0 = u0.conjugate() if hasattr(u0, "conjugate") else u0
    c1 = u1.conjugate() if hasattr(u1, "conjugate") else u1
    n0 = shrink(u0 * c0)
    n1 = shrink(u1 * c1)
    m = shrink(u0 * c1)
    re = shrink(m.real) if hasattr(m, "real") else m
    im = shrink(m.imag) if hasattr(m, "imag") else 0
    return (shrink(n0 + n1), shrink(2 * re), shrink(2 * im), shrink(n0 - n1))


def liftable(x: Sequence[UPoly]) -> bool:
    """False exactly for curves with x1 + i x2 = 0 identically (the constant curves (1, 0, 0, +-1))."""
    return not (x[1] + x[2].scale(I)).is_zero()


def lift(x: Sequence[UPoly]) -> tuple[UPoly, UPoly]:
    """L(x) of a homogeneous polynomial curve on the unit sphere (eq. (2.24)); exact divisions checked."""
    x0, x1, x2, x3 = x
    if not (x0 * x0 - x1 * x1 - x2 * x2 - x3 * x3).is_zero():
        raise DegenerateConfigurationError("the curve is not on the unit sphere: x0^2 != x1^2 + x2^2 + x3^2")
    w = x1 + x2.scale(I)
    if w.is_zero():
        raise DegenerateConfigurationError(
            "the lifting is undefined for the constant curve (1, 0, 0, +-1): rotate the coordinates first"
        )
    p = x0 + x3
    U0 = p.gcd(w) if not p.is_zero() else w.monic()
    U1 = (U0 * (x0 - x3)).exact_div(w)
    return U0, U1


__all__ = ["I", "lift", "liftable", "stereographic_projection"]
