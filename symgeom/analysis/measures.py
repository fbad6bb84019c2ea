"""Steepness, silhouettes, speed and twist as property surfaces; curves on surfaces (Elber 1992, sec. 6.2-6.5).

* **Steepness** (6.5)-(6.6): with n^_z = x_u y_v - y_u x_v, n_z^2 = n^_z^2 / ||n^||^2 is rational; the slope S
  satisfies tan S = sqrt(1 - n_z^2) / n_z. A region steeper than the grade g = tan S (g rational) is where
  n^_z^2 - ||n^||^2 / (1 + g^2) < 0 (:func:`slope_regions`); n_z^2 does not see whether the surface faces up or
  down (the sign of n^_z does).
* **Silhouettes** (sec. 6.3): for the parallel view along a direction e the silhouette is the zero set of
  <n^, e> (6.6 for e = z), traced by Alg. 2.1 (:func:`silhouette`).
* **Speed** (6.7)-(6.11): S^ = g11 + g22 = ||F_u||^2 + ||F_v||^2 bounds the squared speed of every curve
  S(u(t), v(t)) with u'^2 + v'^2 = 1 (6.8)-(6.9); the least such bound is lambda_max(G) = (tr G +
  sqrt(tr^2 G - 4 |G|)) / 2 <= tr G <= 2 lambda_max(G), with equality on the left only where |G| = 0 -- the
  "minimal" of (6.10) holds at singular points only (erratum, ``derivations/elber1992_ch6_analysis.py``).
* **Twist** (6.12)-(6.13): F_uv, its normal part l12 = <n, F_uv> (not rational: use l^12 = <n^, F_uv> for signs
  and l12^2 = l^12^2 / |G|), and the tangential part ||F_uv||^2 - l12^2.
* **Curves on surfaces** (6.1)-(6.4): :func:`curve_on_surface` composes, also on B-spline surfaces (the curve is
  split where u(t) or v(t) crosses a knot value; the split parameters must be rational).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.analysis._forms import homogeneous_parts, quotient, require_bezier
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.regions import assemble_regions, sign_cells
from symgeom.analysis.trichotomy import _map_polyline, surface_patches
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier.contour import contour
from symgeom.bezier.form import BernsteinForm
from symgeom.bezier.zeros import isolate_roots, scalar_polynomial
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError, NotRationalError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import exact


# ----------------------------------------------------------------------------------------------------------
# steepness and silhouettes
# ----------------------------------------------------------------------------------------------------------
def normal_component(surface: BezierSurface, direction: Sequence[Any] = (0, 0, 1)) -> BernsteinForm:
    """<N, e>: n^_z of (6.6) for e = z (polynomial surfaces), or the numerator <N, e> of <n^, e> = <N, e> / w^3
    for rational ones (the same sign where w > 0)."""
    e = [exact(x) for x in direction]
    if len(e) != 3 or all(x == 0 for x in e):
        raise InputError("the view direction must be a nonzero 3-vector")
    N = SurfaceAnalysis(surface).normal_numerator
    out = None
    for x, c in zip(N, e):
        if c == 0:
            continue
        term = x.scale(c)
        out = term if out is None else out + term
    return out


def steepness(surface: BezierSurface) -> BernsteinForm:
    """n_z^2 = n^_z^2 / ||n^||^2 (sec. 6.3) as an exact rational scalar surface (1: horizontal, 0: vertical).

    >>> steepness(BezierSurface.from_monomial([{(1, 0): 1}, {(0, 1): 1}, {(1, 0): 1}], (1, 1)))("1/3", 0)  # z = u
    1/2
    """
    A = SurfaceAnalysis(surface)
    nz = A.normal_numerator[2]
    return quotient(nz * nz, A.normal_norm_squared)


def slope_regions(surface: Any, grade: Any, tolerance: Any = "1/32") -> list:
    """Regions steeper / flatter than the grade g = tan S (rational) with certified signs of
    n^_z^2 - ||n^||^2 / (1 + g^2) (negative: steeper)."""
    g = to_rational(grade, "grade")
    if g < 0:
        raise InputError("the grade tan S must be >= 0")
    c = 1 / (1 + g * g)
    tol = to_rational(tolerance, "tolerance")
    patches, separate = surface_patches(surface)
    cells = []
    for k, (dom, S) in enumerate(patches):
        A = SurfaceAnalysis(S)
        nz = A.normal_numerator[2]
        P = nz * nz - A.normal_norm_squared.scale(c)
        cells += sign_cells(k, dom, "P", P, ("flatter", "steeper", "at-grade"), tol)
    return assemble_regions(cells, separate_patches=separate)


@dataclass
class Silhouette:
    polylines: list[np.ndarray]
    singular_points: list[tuple[float, float]]
    patches: list[int]


def silhouette(surface: Any, direction: Sequence[Any] = (0, 0, 1), tolerance: Any = "1/64") -> Silhouette:
    """The silhouette for the parallel view along ``direction``: the zero set of <n^, e> (sec. 6.3, Fig. 6.9),
    contoured by Alg. 2.1 (polylines in global parameters)."""
    tol = to_rational(tolerance, "tolerance")
    patches, _ = surface_patches(surface)
    lines, sing, owner = [], [], []
    for k, (dom, S) in enumerate(patches):
        f = normal_component(S, direction)
        if f.is_zero():
            continue
        C = contour(f, 0, tol, interior_points=6)
        new = [_map_polyline(pl, dom) for pl in C.polylines if len(pl) >= 2]
        lines += new
        owner += [k] * len(new)
        sing += [tuple(_map_polyline(np.array([p]), dom)[0]) for p in C.singular_points]
    return Silhouette(lines, sing, owner)


# ----------------------------------------------------------------------------------------------------------
# speed and twist
# ----------------------------------------------------------------------------------------------------------
def speed(surface: BezierSurface) -> BernsteinForm:
    """S^ = g11 + g22 (6.11): a polynomial surface, or (g~11 + g~22) / w^4 for rational surfaces."""
    A = SurfaceAnalysis(surface)
    g11, _g12, g22 = A.first_form_numerators
    s = g11 + g22
    if not A.rational:
        return s
    return quotient(s, homogeneous_parts(A.surface)[0].power(4))


def curve_normal(curve: BezierCurve) -> BernsteinForm:
    """The unnormalized offset normal (-y', x') of a planar curve (Definition 3.1; N_o = it / ||C'||)."""
    C = require_bezier(curve, 1, "curve normal")
    if C.dimension != 2:
        raise InputError("the offset normal is defined for planar curves")
    D = C.derivative()
    return D.transform([[0, -1], [1, 0]])


def curvature_numerator(curve: BezierCurve) -> BernsteinForm:
    """Psi = x' y'' - y' x'' (7.2) of a planar curve as a scalar curve; kappa_s = Psi / ||C'||^3."""
    C = require_bezier(curve, 1, "curvature")
    if C.dimension != 2:
        raise InputError("the signed curvature is defined for planar curves")
    D = C.derivative()
    return D.cross(D.derivative())


def curvature_squared(curve: BezierCurve) -> BernsteinForm:
    """kappa^2 = ||C' x C''||^2 / ||C'||^6 as an exact rational scalar curve (planar or spatial, polynomial C)."""
    C = require_bezier(curve, 1, "curvature")
    if C.rational:
        raise InputError("curvature_squared takes a polynomial curve (write rational curves through their hodograph)")
    D = C.derivative()
    X = D.cross(D.derivative())
    num = X * X if X.is_scalar else X.dot(X)
    return quotient(num, D.dot(D).power(3))


def bspline_property(surface: BSplineSurface, name: str) -> list[tuple[tuple[fmpq, fmpq, fmpq, fmpq], BernsteinForm]]:
    """A property surface (a :data:`~symgeom.analysis.properties.PROPERTY_NAMES` key) of a B-spline surface, one
    Bezier patch per knot cell (the property is only C^(r-2) across knot lines of a C^r surface, elber.md sec. 9)."""
    if not isinstance(surface, BSplineSurface):
        raise InputError("bspline_property takes a B-spline surface")
    return [(d, SurfaceAnalysis(P).property(name)) for d, P in surface.bezier_patches()]


def twist(surface: BezierSurface) -> BernsteinForm:
    """The twist vector F_uv (6.12) (rational surfaces by the quotient rule)."""
    S = require_bezier(surface, 2, "twist")
    return S.derivative(0).derivative(1)


def normal_twist(surface: BezierSurface) -> BernsteinForm:
    """l^12 = <n^, F_uv> (the sign and zero set of l12 of (6.13)); D12 / w^4 for rational surfaces."""
    return SurfaceAnalysis(surface).second_form[1]


def normal_twist_squared(surface: BezierSurface) -> BernsteinForm:
    """l12^2 = l^12^2 / |G| (6.13), exact and rational (for rational F: D12^2 / (w^2 ||N||^2))."""
    A = SurfaceAnalysis(surface)
    D12 = A.second_form_numerators[1]
    if not A.rational:
        return quotient(D12 * D12, A.normal_norm_squared)
    w = homogeneous_parts(A.surface)[0]
    return quotient(D12 * D12, w * w * A.normal_norm_squared)


def tangential_twist_squared(surface: BezierSurface) -> BernsteinForm:
    """||F_uv||^2 - l12^2: the part of the twist in the tangent plane (parameterization quality, sec. 6.5)."""
    T = twist(surface)
    return T.dot(T) - normal_twist_squared(surface)


# ----------------------------------------------------------------------------------------------------------
# curves on surfaces
# ----------------------------------------------------------------------------------------------------------
def curve_on_surface(surface: Any, uv: BezierCurve) -> list[tuple[fmpq, fmpq, BernsteinForm]]:
    """S(u(t), v(t)) (6.1)-(6.3) as Bezier pieces (t0, t1, curve over [0, 1]): one piece on a Bezier surface,
    one per knot cell crossed on a B-spline surface (split where u(t) or v(t) meets a knot value; irrational
    crossings raise NotRationalError)."""
    c = require_bezier(uv, 1, "curve on surface")
    if c.dimension != 2:
        raise InputError("the parameter-space curve must be 2-D: (u(t), v(t))")
    if isinstance(surface, BezierSurface):
        return [(fmpq(0), fmpq(1), surface.compose(c))]
    if not isinstance(surface, BSplineSurface):
        raise InputError("curve_on_surface needs a Bezier or B-spline surface")
    (ua, ub), (va, vb) = surface.domain
    cuts = {fmpq(0), fmpq(1)}
    for comp, knots in ((0, surface.knots_u.breakpoints()[1:-1]), (1, surface.knots_v.breakpoints()[1:-1])):
        f = c.component(comp)
        for k in knots:
            g = f - k
            if g.is_zero():
                raise InputError(f"the curve runs along the knot line {'uv'[comp]} = {k}")
            p = scalar_polynomial(g)
            for r in isolate_roots(p, fmpq(0), fmpq(1)):
                if not r.is_exact:
                    raise NotRationalError(
                        f"the curve crosses the knot line {'uv'[comp]} = {k} at an irrational parameter in "
                        f"({r.lo}, {r.hi}); split it there in an extension field or choose rational crossings"
                    )
                cuts.add(r.value)
    ts = sorted(cuts)
    out = []
    patches = surface.bezier_patches()
    for a, b in zip(ts, ts[1:]):
        piece = c.segment(a, b)
        m = piece(fmpq(1, 2))
        for (u0, u1, v0, v1), P in patches:
            if u0 <= m[0] <= u1 and v0 <= m[1] <= v1:
                loc = piece.transform([[1 / (u1 - u0), 0], [0, 1 / (v1 - v0)]], [-u0 / (u1 - u0), -v0 / (v1 - v0)])
                out.append((a, b, P.compose(loc)))
                break
        else:
            raise InputError(f"the curve leaves the surface's domain {surface.domain} near t = {(a + b) / 2}")
    del ua, ub, va, vb
    return out


__all__ = [
    "Silhouette",
    "bspline_property",
    "curvature_numerator",
    "curvature_squared",
    "curve_normal",
    "curve_on_surface",
    "normal_component",
    "normal_twist",
    "normal_twist_squared",
    "silhouette",
    "slope_regions",
    "speed",
    "steepness",
    "tangential_twist_squared",
    "twist",
]
