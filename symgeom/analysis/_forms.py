"""Small helpers on Bezier forms shared by the analysis modules (internal).

* :func:`homogeneous_parts` -- the homogeneous coordinates (w, w x, w y, ...) of a Bezier object as polynomial
  scalar objects of the same degree (w = 1 for polynomial objects);
* :func:`quotient` -- the rational scalar object ``num / den`` of two polynomial scalar objects;
* :func:`triple` -- the determinant of three 3-vectors of scalar objects, a building block of property surfaces.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.bezier.form import BernsteinForm
from symgeom.errors import FieldError, InputError


def require_bezier(obj: Any, k: int, what: str) -> BernsteinForm:
    """Refuse anything but a Bezier object with ``k`` parameter directions."""
    if not isinstance(obj, BernsteinForm) or obj.k != k:
        kind = "curve" if k == 1 else "surface"
        raise InputError(f"{what} needs a Bezier {kind} (got {type(obj).__name__})")
    return obj


def require_real_exact(obj: BernsteinForm, what: str) -> None:
    """Property surfaces are decided by signs: the coefficient field must be real and free of parameters."""
    F = obj.field
    if F.params:
        raise FieldError(f"{what}: substitute the parameters {F.params} first (signs of symbolic values are unknown)")
    if F.has_imaginary_unit:
        raise FieldError(f"{what}: complex coefficients have no signs")


def homogeneous_parts(obj: BernsteinForm) -> list[BernsteinForm]:
    """The homogeneous coordinates of ``obj`` as polynomial scalar objects of the same degree, weight first.

    For a polynomial object the weight is the constant 1 (elevated to the object's degree)."""
    if obj.rational:
        return [obj._like(obj.degrees, False, [c]) for c in obj.coords]
    one = obj._like(obj.degrees, False, [obj.bctx.one_power(obj.degrees)])
    return [one] + [obj.component(i) for i in range(obj.dimension)]


def elevate_common(objs: Sequence[BernsteinForm]) -> list[BernsteinForm]:
    degs = tuple(max(o.degrees[d] for o in objs) for d in range(objs[0].k))
    return [o.elevate_to(degs) for o in objs]


def quotient(num: BernsteinForm, den: BernsteinForm) -> BernsteinForm:
    """The rational scalar object num / den (weight first) of two polynomial scalar objects."""
    if num.rational or den.rational or not num.is_scalar or not den.is_scalar:
        raise InputError("quotient needs two polynomial scalar objects")
    a, b = num._join(den)
    a, b = elevate_common([a, b])
    W = b.coords[0] * a._den_or_one()
    X = a.coords[0] * b._den_or_one()
    return a._like(a.degrees, True, [W, X])


def triple(a: Sequence[BernsteinForm], b: Sequence[BernsteinForm], c: Sequence[BernsteinForm]) -> BernsteinForm:
    """det(a, b, c) of three 3-vectors of scalar objects (columns), by the rule of Sarrus."""
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])


__all__ = ["elevate_common", "homogeneous_parts", "quotient", "require_bezier", "require_real_exact", "triple"]
