"""Exact rational offsets of curves and surfaces whose unit normal is rational (Pythagorean-hodograph curves,
rational circles, Pythagorean-normal surfaces such as the stereographic sphere and the rational torus).

If ||C'||^2 (a planar curve) or ||n^||^2 (a surface) is the square of a polynomial, the unit normal is rational
and the offset C + d N_o (3.2) or S + d n (3.3) is an exact rational curve or surface, so the error function
(3.6) vanishes identically -- the acceptance fixtures of elber.md sec. 7.2 (2)-(4). The square root is taken
exactly on the homogeneous Bernstein form (FLINT ``fmpq_mpoly.sqrt``); when there is none the object has no
rational offset and :class:`~symgeom.errors.NotRationalError` says so.
"""

from __future__ import annotations

from typing import Any

from symgeom.analysis._forms import elevate_common, homogeneous_parts, require_bezier
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.bezier.form import BernsteinForm, denominator_lcm
from symgeom.errors import InputError, NotRationalError
from symgeom.exact.field import exact


def polynomial_sqrt(p: BernsteinForm) -> BernsteinForm:
    """The exact square root of a polynomial scalar Bezier object (half its degree), or NotRationalError."""
    if p.rational or not p.is_scalar:
        raise InputError("polynomial_sqrt takes a polynomial scalar object")
    if any(d % 2 for d in p.degrees):
        q = p.reduce_degree()
        if any(d % 2 for d in q.degrees):
            raise NotRationalError("the polynomial has odd degree: it is not a square")
        p = q
    c = p.coords[0]
    try:
        r = c.sqrt()
    except Exception:
        raise NotRationalError(
            "the squared norm is not the square of a polynomial: the unit normal is irrational"
        ) from None
    if p.den is not None:
        try:
            dr = p.den.sqrt()
        except Exception:
            raise NotRationalError("the squared norm is not a square") from None
    else:
        dr = None
    degs = tuple(d // 2 for d in p.degrees)
    out = p._like(degs, False, [r], dr)
    # choose the root that is positive at the centre (norms are non-negative)
    centre = [exact("1/2")] * p.k
    if out.evaluate_exact(centre)[0] < 0:
        out = -out
    return out


def exact_offset_curve(curve: Any, distance: Any) -> BernsteinForm:
    """C + d N_o with N_o = (-y', x') / ||C'|| exactly (planar Bezier curve with ||C'|| rational).

    For C = x / w: C' = (x' w - x w') / w^2 and ||C'|| = sigma / w^2 with sigma^2 = ||x' w - x w'||^2, so
    C_d = (sigma x - d w (y' w - y w'), sigma y + d w (x' w - x w')) / (sigma w) (w > 0).

    >>> from symgeom.analysis.fixtures import circle_quadrant
    >>> O = exact_offset_curve(circle_quadrant(), "1/2")  # the circle of radius 1/2
    >>> O(0), O("1/2")
    ((1/2, 0), (3/10, 2/5))
    """
    C = require_bezier(curve, 1, "an exact curve offset")
    if C.dimension != 2:
        raise InputError("curve offsets are for planar curves")
    d = exact(distance)
    w, x, y = homogeneous_parts(C)
    if C.rational:
        tx = x.derivative() * w - x * w.derivative()
        ty = y.derivative() * w - y * w.derivative()
    else:
        tx, ty = x.derivative(), y.derivative()
    sigma = polynomial_sqrt(tx * tx + ty * ty)
    if C.rational:
        W = sigma * w
        X = sigma * x - (w * ty).scale(d)
        Y = sigma * y + (w * tx).scale(d)
    else:
        W = sigma
        X = sigma * x - ty.scale(d)
        Y = sigma * y + tx.scale(d)
    return _rational(C, W, X, Y)


def _rational(C: BernsteinForm, W: BernsteinForm, *X: BernsteinForm) -> BernsteinForm:
    parts = elevate_common([W, *X])
    degs = parts[0].degrees
    dens = [p._den_or_one() for p in parts]
    lcm = denominator_lcm(dens[0], dens[1:])
    coords = [p.coords[0] * (lcm / dn) for p, dn in zip(parts, dens)]
    return parts[0]._like(degs, True, coords).reduce_degree()


def exact_offset_surface(surface: Any, distance: Any) -> BernsteinForm:
    """S + d n with n = N / ||N|| exactly (a Bezier surface with ||N|| polynomial, N the numerator of F_u x F_v).

    For S = f / w (w > 0): S_d = (sigma f + d w N) / (sigma w), sigma = ||N||."""
    A = SurfaceAnalysis(require_bezier(surface, 2, "an exact surface offset"))
    d = exact(distance)
    N = A.normal_numerator
    sigma = polynomial_sqrt(A.normal_norm_squared)
    w, fx, fy, fz = homogeneous_parts(A.surface)
    W = sigma * w
    comps = [sigma * f + (w * n).scale(d) for f, n in zip((fx, fy, fz), N)]
    return _rational(A.surface, W, *comps)


__all__ = ["exact_offset_curve", "exact_offset_surface", "polynomial_sqrt"]
