"""Bezier objects from formulas: exact rational functions of the curve or surface parameters.

``curve_from_functions(["2*t/(1+t**2)", "(1-t**2)/(1+t**2)"], "t")`` is the unit circle as a rational
quadratic curve. symgeom's Bezier objects are polynomials in the Bernstein basis of [0, 1], but the polynomial
they represent is defined for every parameter value, so a formula is converted exactly (common
denominator -> weight, power basis -> Bernstein basis). Restrict to an interval afterwards with ``segment``,
or use a Moebius reparametrization for unbounded intervals.

Inputs are exact scalars or :class:`~symgeom.exact.field.FieldElement` rational functions whose parameters
include the given variable names (strings are parsed with :func:`~symgeom.exact.exact`); the other parameters
stay symbolic in the coefficients.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq_mpoly

from symgeom.bezier.form import denominator_lcm
from symgeom.errors import InputError
from symgeom.exact.field import Field, FieldElement, exact


def _as_elements(exprs: Sequence[Any]) -> list:
    out = []
    for e in exprs:
        out.append(exact(e) if not isinstance(e, FieldElement) else e)
    return out


def _split_polynomial(p: fmpq_mpoly, F: Field, var_idx: list[int], rest: Field) -> dict[tuple[int, ...], Any]:
    """Group the terms of p (in F.ctx) by the exponents of the variables ``var_idx``; coefficients become
    elements of ``rest`` (F without those variables)."""
    names = F.ctx.names()
    keep = [i for i in range(len(names)) if i not in var_idx]
    rest_names = rest.ctx.names()
    pos = {n: j for j, n in enumerate(rest_names)}
    groups: dict[tuple[int, ...], dict] = {}
    for mono, c in zip(p.monoms(), p.coeffs()):
        key = tuple(int(mono[i]) for i in var_idx)
        e = [0] * len(rest_names)
        for i in keep:
            if mono[i]:
                e[pos[names[i]]] = int(mono[i])
        g = groups.setdefault(key, {})
        t = tuple(e)
        g[t] = g.get(t, 0) + c
    out = {}
    for key, terms in groups.items():
        poly = rest.ctx.from_dict({k: v for k, v in terms.items() if v != 0})
        if rest.is_rational:
            out[key] = poly.leading_coefficient() if not poly.is_zero() else 0
        else:
            out[key] = rest.from_polynomials(poly, rest.ctx.constant(1)).shrink()
    return out


def homogeneous_polynomials(exprs: Sequence[Any], variables: Sequence[str]):
    """(weight, numerators) as power-basis coefficient dicts {exponents: coefficient} over the remaining field,
    for rational functions with a common denominator; also the degrees in each variable."""
    els = _as_elements(exprs)
    F = Field.get(tuple(variables))
    for e in els:
        if isinstance(e, FieldElement):
            F = F.join(e.field)
    els = [F(e) for e in els]
    for v in variables:
        if v not in F.params:
            raise InputError(f"{v!r} is not a parameter name")
    names = F.ctx.names()
    var_idx = [names.index(v) for v in variables]
    for e in els:
        if not e.den.is_zero() and any(e.den.degrees()[i] > 0 for i in range(F.nrad)):
            raise InputError("internal: denominator with radicals")  # pragma: no cover
    # common denominator
    D = denominator_lcm(F.ctx.constant(1), [e.den for e in els])
    nums = [e.num * (D / e.den) for e in els]
    rest = Field.get([p for p in F.params if p not in variables], F.radicals)
    wd = _split_polynomial(D, F, var_idx, rest)
    nd = [_split_polynomial(n, F, var_idx, rest) for n in nums]
    degs = [0] * len(variables)
    for d in [wd, *nd]:
        for key in d:
            for j, k in enumerate(key):
                degs[j] = max(degs[j], k)
    return wd, nd, tuple(degs), D.is_constant()


def curve_from_functions(
    exprs: Sequence[Any], variable: str = "t", degree: int | None = None, rational: bool | None = None
):
    """An exact Bezier curve (over [0, 1] in the Bernstein basis) equal to the given rational functions of
    ``variable`` for every parameter value. Polynomial functions give a polynomial curve unless
    ``rational=True``.

    >>> (t,) = Field.get(("t",)).gens()
    >>> C = curve_from_functions([2 * t / (1 + t**2), (1 - t**2) / (1 + t**2)], "t")  # the unit circle
    >>> C.points, C("1/2")
    ([[1, 0, 1], [1, 1, 1], [2, 2, 0]], (4/5, 3/5))
    """
    from symgeom.bezier import BezierCurve

    wd, nd, degs, poly = homogeneous_polynomials(exprs, [variable])
    n = degs[0] if degree is None else degree
    if n < degs[0]:
        raise InputError(f"degree {n} is below the degree {degs[0]} of the functions")
    make_rational = (not poly) if rational is None else rational
    cols = []
    if make_rational:
        cols.append([wd.get((k,), 0) for k in range(n + 1)])
        for d in nd:
            cols.append([d.get((k,), 0) for k in range(n + 1)])
        return BezierCurve.from_monomial(cols, n, rational=True)
    w = wd.get((0,), 1)
    for d in nd:
        cols.append([d.get((k,), 0) / w for k in range(n + 1)])
    return BezierCurve.from_monomial(cols, n)


def surface_from_functions(
    exprs: Sequence[Any],
    variables: Sequence[str] = ("u", "v"),
    degree: tuple[int, int] | None = None,
    rational: bool | None = None,
):
    """An exact tensor-product Bezier surface equal to the given rational functions of two variables."""
    from symgeom.bezier import BezierSurface

    if len(variables) != 2:
        raise InputError("a surface needs two parameter names")
    wd, nd, degs, poly = homogeneous_polynomials(exprs, variables)
    m, n = degs if degree is None else degree
    if m < degs[0] or n < degs[1]:
        raise InputError(f"degree {(m, n)} is below the degree {degs} of the functions")
    make_rational = (not poly) if rational is None else rational
    if make_rational:
        dicts = [wd, *nd]
    else:
        w = wd.get((0, 0), 1)
        dicts = [{k: c / w for k, c in d.items()} for d in nd]
    return BezierSurface.from_monomial(dicts, (m, n), rational=make_rational)


__all__ = ["curve_from_functions", "homogeneous_polynomials", "surface_from_functions"]
