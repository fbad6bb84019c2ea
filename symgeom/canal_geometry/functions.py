"""Rational Bezier objects as exact rational functions of their parameters (from the Bernstein storage of
:mod:`symgeom.bezier` to differential geometry): a surface with weight points (w, w x, w y, w z) becomes x, y, z in
Q(t, u) (or Q(t, u)(radicals)), a curve functions of one variable; direction 0 of a surface is ``t`` (the spine
parameter of a blend patch), direction 1 ``u`` (along the characteristic circles).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq

from symgeom.errors import FieldError, InputError, NotRationalError
from symgeom.exact.field import Field, FieldElement, Scalar, exact, field_of, shrink, sqrt_of
from symgeom.laguerre.regularity import derivative


def _poly(coeffs: dict, gens: Sequence[Any]) -> Scalar:
    acc: Scalar = fmpq(0)
    for exps, c in coeffs.items():
        if c == 0:
            continue
        term: Any = c
        for g, e in zip(gens, exps):
            if e:
                term = term * g**e
        acc = acc + term
    return acc


def _gens(names: Sequence[str], coeffs: Sequence[Any]) -> tuple:
    base = field_of(*coeffs)
    F = Field.get(tuple(set(base.params) | set(names)), base.radicals)
    return tuple(F.param(n) for n in names)


def surface_functions(surface: Any, names: Sequence[str] = ("t", "u")) -> list:
    """The Cartesian coordinates of a Bezier surface as exact rational functions of ``names`` (direction 0,
    direction 1)."""
    if len(names) != 2:
        raise InputError("a surface has two parameters")
    mono = surface.to_monomial()
    allc = [c for d in mono for c in d.values()]
    gens = _gens(names, allc)
    polys = [_poly(d, gens) for d in mono]
    if surface.rational:
        w = polys[0]
        if w == 0:
            raise InputError("the weight function of the surface vanishes identically")
        return [shrink(p / w) for p in polys[1:]]
    return [shrink(p) for p in polys]


def curve_functions(curve: Any, name: str = "t") -> list:
    """The Cartesian coordinates of a Bezier curve as exact rational functions of ``name``."""
    mono = curve.to_monomial()
    allc = [c for col in mono for c in col]
    (g,) = _gens((name,), allc)
    polys = [_poly({(k,): c for k, c in enumerate(col)}, (g,)) for col in mono]
    if curve.rational:
        w = polys[0]
        return [shrink(p / w) for p in polys[1:]]
    return [shrink(p) for p in polys]


def radius_function(radius: Any, name: str = "t") -> Scalar:
    """The radius of a canal patch as an exact function of ``name``: a Bezier curve of dimension 1, or a constant.

    >>> from symgeom.bezier import BezierCurve
    >>> radius_function(BezierCurve([[1], [3]])), radius_function("1/2")
    (2*t + 1, 1/2)
    """
    return curve_functions(radius, name)[0] if hasattr(radius, "to_monomial") else exact(radius)


def partial(x: Any, name: str):
    """d/d(name) of an exact rational function."""
    return derivative(x, name)


def value(x: Any, values: dict) -> Scalar:
    """Substitute exact values for some of the variables of a rational function (constants pass through)."""
    if not isinstance(x, FieldElement):
        return x
    vals = {k: v for k, v in values.items() if k in x.field.params}
    if not vals:
        return x
    return shrink(x.subs(vals))


def exact_sqrt(x: Any) -> Scalar:
    """The square root of an exact rational function that is a perfect square over Q up to a rational constant
    (e.g. |F_t x F_u|^2 of a PN surface); the constant's square root may add a radical. Raises
    :class:`~symgeom.errors.NotRationalError` if the function is not a square."""
    x = shrink(x)
    if not isinstance(x, FieldElement):
        return sqrt_of(x)[0]
    F = x.field
    if F.radicals:
        raise FieldError(
            "exact square roots of rational functions are implemented over Q only; this surface has coefficients "
            f"in {F}"
        )
    num, den = x.num, x.den
    c = num.leading_coefficient()
    try:
        sn = (num / c).sqrt()
        sd = den.sqrt()
    except Exception:
        raise NotRationalError(f"{x} is not the square of a rational function: the surface is not PN") from None
    rc, _ = sqrt_of(c)
    return shrink(rc * F.from_polynomials(sn, F.ctx.constant(1)) / F.from_polynomials(sd, F.ctx.constant(1)))


__all__ = ["curve_functions", "exact_sqrt", "partial", "radius_function", "surface_functions", "value"]
