"""Exact regularity checks of pipe and canal surfaces (Dahl 2014, sec. 3.4.5, (3.45)-(3.47), Thms 3.25-3.26),
decided by Sturm sequences, never by sampling.

Pipes: the radius R is regular iff R^2 kappa(t)^2 < 1 for all t, kappa^2 = |s' x s''|^2 / |s'|^6 (Thm 3.26).
Canal surfaces: EG - F^2 = nu^2 kappa^4 r^2 Lambda_1^2 (Lambda_1 (1 + r Lambda_2) - r cos(theta))^2, so the
envelope of f = (s; r) is regular for every theta iff, with a = ||f'||^2, L = r' (s' . s'') - r'' |s'|^2 and
c = |s' x s''|^2,

    (nu^2 a + r L)^2 - r^2 a c > 0          (and a > 0: the envelope is real)

(:func:`canal_radius_is_regular`). The printed (3.45), |r| (1 + |Lambda_1 Lambda_2|) < Lambda_1, is sufficient but
not necessary (it also excludes radii of the opposite sign, which cannot be singular). Thm 3.25: the envelope is
developable iff kappa = 0 and L = 0 (:func:`canal_is_developable`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.bezier.zeros import isolate_roots
from symgeom.errors import FieldError, InputError
from symgeom.exact.field import FieldElement, exact, shrink, sqrt_of
from symgeom.exact.realroots import positive_on, real_root_count
from symgeom.exact.vectors import cross, dot3


def _univariate(x: Any, var: str) -> fmpq_poly:
    """A polynomial FieldElement in the single parameter ``var`` as an fmpq_poly."""
    if not isinstance(x, FieldElement):
        return fmpq_poly([exact(x)])
    F = x.field
    if set(F.params) - {var} or F.radicals:
        raise FieldError(f"{x} is not a rational polynomial in {var} alone")
    if not x.den.is_constant():
        raise InputError("expected a polynomial")
    idx = F.params.index(var)
    coeffs: dict[int, fmpq] = {}
    for mono, c in zip(x.num.monoms(), x.num.coeffs()):
        coeffs[int(mono[idx])] = c
    n = max(coeffs) if coeffs else 0
    return fmpq_poly([coeffs.get(k, fmpq(0)) for k in range(n + 1)]) / x.den.leading_coefficient()


def _num_den(x: FieldElement, var: str) -> tuple[fmpq_poly, fmpq_poly]:
    """Numerator and denominator of a rational function of ``var`` alone, as fmpq_polys."""
    F = x.field
    one = F.ctx.constant(1)
    return _univariate(F.from_polynomials(x.num, one), var), _univariate(F.from_polynomials(x.den, one), var)


def derivative(x: Any, var: str):
    """d/d(var) of an exact rational function (a FieldElement, or a constant, whose derivative is 0)."""
    if not isinstance(x, FieldElement) or var not in x.field.params:
        return fmpq(0)
    F = x.field
    i = F.nrad + F.params.index(var)
    num = x.num.derivative(i) * x.den - x.num * x.den.derivative(i)
    return F.from_polynomials(num, x.den * x.den).shrink()


def denominator(x: Any, var: str = "t") -> fmpq_poly:
    """The denominator of an exact rational function of ``var`` (in lowest terms) as an fmpq_poly in ``var``: its
    real roots are exactly the poles of x. Constants (and elements free of ``var``) have denominator 1; a
    denominator that depends on other parameters raises FieldError."""
    if not isinstance(x, FieldElement) or x.den.is_constant():
        return fmpq_poly([1])
    F = x.field
    idx = F.nrad + F.params.index(var) if var in F.params else None
    coeffs: dict[int, fmpq] = {}
    for mono, c in zip(x.den.monoms(), x.den.coeffs()):
        if any(int(e) for k, e in enumerate(mono) if k != idx):
            raise FieldError(f"the denominator of {x} depends on parameters other than {var}")
        k = int(mono[idx]) if idx is not None else 0
        coeffs[k] = coeffs.get(k, fmpq(0)) + c
    n = max(coeffs)
    return fmpq_poly([coeffs.get(k, fmpq(0)) for k in range(n + 1)])


def describe_root(root: Any, var: str = "t") -> str:
    """'t = 1/2' for an exact root, 't ~ 0.41421 (in (2/5, 1/2))' for an isolated irrational one (a
    :class:`symgeom.bezier.zeros.Root`)."""
    if root.is_exact:
        return f"{var} = {root.lo}"
    return f"{var} ~ {float((root.lo + root.hi) / 2):.6g} (in ({root.lo}, {root.hi}))"


def poles_in(xs: Sequence[Any], var: str, lo: Any, hi: Any) -> list:
    """The poles in the closed interval [lo, hi] (rational end points) of the exact rational functions ``xs`` of
    ``var``: the real roots there of their denominators, as sorted :class:`symgeom.bezier.zeros.Root` objects
    (exact rationals or isolating intervals), exactly."""
    a, b = exact(lo), exact(hi)
    if isinstance(a, FieldElement) or isinstance(b, FieldElement):
        raise InputError(f"a parameter interval needs rational end points, got [{a}, {b}]")
    den = fmpq_poly([1])
    for x in xs:
        d = denominator(x, var)
        if d.degree() > 0:
            den = den * d
    if den.degree() <= 0:
        return []
    return isolate_roots(den, min(a, b), max(a, b))


def curvature_squared(spine: Sequence[Any], var: str = "t"):
    """kappa^2 = |s' x s''|^2 / |s'|^6 of a rational space curve given by exact rational functions of ``var``."""
    s = [exact(x) for x in spine]
    if len(s) != 3:
        raise InputError("a spine is a space curve: three coordinate functions")
    d1 = [derivative(x, var) for x in s]
    d2 = [derivative(x, var) for x in d1]
    cx = cross(d1, d2)
    v2 = dot3(d1, d1)
    return dot3(cx, cx) / (v2 * v2 * v2)


def pipe_radius_is_regular(spine: Sequence[Any], radius: Any, var: str = "t", lo: Any = None, hi: Any = None) -> bool:
    """Exact test of Thm 3.26 / (3.47): R^2 kappa(t)^2 < 1 for all t in (lo, hi) (None: unbounded).

    >>> [pipe_radius_is_regular(["t", "t**2/2", "0"], R) for R in ("1/2", "1")]   # the parabola has kappa(0) = 1
    [True, False]
    """
    k2 = curvature_squared(spine, var)
    R = exact(radius)
    if isinstance(k2, FieldElement):
        num, den = _num_den(k2, var)
    else:
        num, den = fmpq_poly([k2]), fmpq_poly([1])
    Rq = R if not isinstance(R, FieldElement) else R.to_rational()
    # sign(1 - R^2 num/den) = sign((den - R^2 num) * den) where den != 0
    G = (den - num * (Rq * Rq)) * den
    return positive_on(G, lo, hi)


def rational_positive_on(x: Any, var: str = "t", lo: Any = None, hi: Any = None) -> bool:
    """Exactly: is the rational function x of ``var`` defined and > 0 on the open interval (lo, hi)?"""
    if not isinstance(x, FieldElement):
        return exact(x) > 0
    num, den = _num_den(x, var)
    if den.degree() > 0:
        lo_q = None if lo is None else exact(lo)
        hi_q = None if hi is None else exact(hi)
        n = real_root_count(den, lo_q, hi_q)
        if hi_q is not None and den(hi_q) == 0:
            n -= 1
        if n > 0:
            return False
    return positive_on(num * den, lo, hi)


def canal_regularity_function(curve: Any):
    """(nu^2 a + r L)^2 - r^2 a |s' x s''|^2 (module docstring): > 0 exactly where every point of the
    characteristic circle is a regular point of the envelope (given a = ||f'||^2 > 0)."""
    a, v2, r = curve.speed_squared, curve.nu_squared, curve.radius
    return shrink((v2 * a + r * curve.L) ** 2 - r * r * a * curve.spine_cross_squared)


def canal_radius_is_regular(curve: Any, lo: Any = None, hi: Any = None) -> bool:
    """Exact: the canal surface of the curve of spheres (a :class:`~symgeom.laguerre.curves.SphereCurve`) is real
    (||f'||^2 > 0) and free of local self-intersections (EG - F^2 != 0 for every theta) on (lo, hi): the sharp form
    of (3.45)."""
    return rational_positive_on(curve.speed_squared, curve.var, lo, hi) and rational_positive_on(
        canal_regularity_function(curve), curve.var, lo, hi
    )


def printed_condition_3_45_at(curve: Any, t: Any) -> bool:
    """The printed (3.45) at one parameter value: |r| (1 + |Lambda_1 Lambda_2|) < Lambda_1 (max over theta),
    decided exactly (Lambda_1 = sqrt(Lambda_1^2) in Q(sqrt))."""
    l1 = sqrt_of(curve.value("lambda1_squared", t))[0]
    l2 = curve.value("lambda2", t)
    r = curve.at(t)[3]
    lhs = shrink(abs(r) * (1 + abs(shrink(l1 * l2))))
    return shrink(l1 - lhs) > 0


def canal_is_developable(curve: Any) -> bool:
    """Thm 3.25, exactly: K = 0 identically iff the spine is straight (|s' x s''| = 0) and L = r' (s' . s'') - r''
    |s'|^2 = 0, i.e. r is an affine function of the arc length along the line: a cone or a cylinder."""
    return curve.spine_cross_squared == 0 and curve.L == 0


__all__ = [
    "canal_is_developable",
    "canal_radius_is_regular",
    "canal_regularity_function",
    "curvature_squared",
    "denominator",
    "derivative",
    "describe_root",
    "pipe_radius_is_regular",
    "poles_in",
    "printed_condition_3_45_at",
    "rational_positive_on",
]
