"""Principal curvatures of a canal surface from its curve f(t) = (s(t); r(t)) in R^{3,1}, exactly (Dahl 2014,
sec. 3.4.1 and 3.4.5, eq. (3.12), (3.19)-(3.28), (3.43)-(3.44)), with the conventions made explicit:

* the characteristic circle is N_t(theta) = -(r'/nu) t + sqrt(1 - (r'/nu)^2) (cos(theta) n + sin(theta) b), the
  corrected (3.12) (the printed +(r'/nu) t violates N . s' = -r'), F = s + r N, theta from n towards b;
* the surface normal is -N, for which kappa_2 = +1/r ((3.22)-(3.24) are the second form *with +N*);
* Lambda_2 is the corrected (3.25) (:mod:`symgeom.laguerre.curves`).

The rational form of (3.28): with P = nu^2 s'' - (s' . s'') s', a = ||f'||^2 and L = r' (s' . s'') - r'' nu^2,
multiplying (3.28) by sqrt(1 - rho^2) nu |s' x s''| gives

    kappa_1 = (L - N . P) / (a nu^2 + r L - r N . P),          N . P = sqrt(a |s' x s''|^2) cos(theta),

rational in f', f'' and N: exact on a rational canal patch, where N = (F - s)/r (:mod:`.certify`).
"""

from __future__ import annotations

from dataclasses import dataclass
from operator import pos
from typing import Any

from symgeom.errors import DegenerateConfigurationError, ExactnessError, InputError
from symgeom.exact.field import FieldElement, Scalar, exact, shrink, sqrt_of, to_mp
from symgeom.exact.vectors import dot3
from symgeom.laguerre.curves import SphereCurve, value_at


def kappa1_numerator_terms(curve: SphereCurve) -> tuple:
    """(L, a nu^2, P): the rational pieces of the rational form of (3.28) (module docstring)."""
    d1, d2 = curve.d1, curve.d2
    v2 = curve.nu_squared
    sd = curve.spine_dot
    L = shrink(d1[3] * sd - d2[3] * v2)
    a = curve.speed_squared
    P = [shrink(v2 * x - sd * y) for x, y in zip(d2[:3], d1[:3])]
    return L, shrink(a * v2), P


def kappa1_from_normal(curve: SphereCurve, N: list, r: Any = None) -> Scalar:
    """kappa_1 = (L - N.P) / (a nu^2 + r L - r N.P): (3.28) (corrected Lambda_2) with the point of the
    characteristic circle given by its unit vector N = (F - s)/r (exact rational functions allowed)."""
    L, anu2, P = kappa1_numerator_terms(curve)
    r = curve.radius if r is None else r
    NP = dot3(N, P)
    den = shrink(anu2 + r * L - r * NP)
    if den == 0:
        raise DegenerateConfigurationError("the canal surface is singular there (EG - F^2 = 0, see (3.45))")
    return shrink((L - NP) / den)


def kappa1_formula(lambda1: Any, lambda2: Any, r: Any, cos_theta: Any):
    """(3.28) as printed (with X = r cos(theta)): (r Lambda_1 Lambda_2 - X) / (r (Lambda_1 (1 + Lambda_2 r) - X))
    = (Lambda_1 Lambda_2 - cos) / (Lambda_1 (1 + r Lambda_2) - r cos); any scalar type (exact or mpmath)."""
    return (lambda1 * lambda2 - cos_theta) / (lambda1 * (1 + r * lambda2) - r * cos_theta)


def gaussian_curvature_formula(lambda1: Any, lambda2: Any, r: Any, cos_theta: Any):
    """(3.43): K = (Lambda_1 Lambda_2 - cos) / (r (Lambda_1 (1 + Lambda_2 r) - r cos))."""
    return (lambda1 * lambda2 - cos_theta) / (r * (lambda1 * (1 + lambda2 * r) - r * cos_theta))


def mean_curvature_formula(lambda1: Any, lambda2: Any, r: Any, cos_theta: Any):
    """(3.44): H = (Lambda_1 (1/2 + r Lambda_2) - r cos) / (r (Lambda_1 (1 + Lambda_2 r) - r cos))."""
    # written with 1/2 + r Lambda_2 = (1 + 2 r Lambda_2)/2 so that it works for exact and mpmath scalars alike
    return (lambda1 * (1 + 2 * r * lambda2) - 2 * r * cos_theta) / (
        2 * r * (lambda1 * (1 + lambda2 * r) - r * cos_theta)
    )


# -- values at a point (t, theta) ----------------------------------------------------------------------------


@dataclass
class Angle:
    """cos(theta), sin(theta) as exact numbers when they are algebraic with square roots (theta = 0, pi/2, pi/3,
    pi/4, ... or an exact point of the circle), else as mpmath numbers; ``text`` is the user's input."""

    text: str
    cos: Any
    sin: Any
    exact: bool


def parse_angle(theta: Any, dps: int = 30) -> Angle:
    """An angle given as an exact expression (``"0"``, ``"pi/3"``, ``"7/10"`` radians, ``"atan(3/4)"``);
    floats are refused."""
    import mpmath
    import sympy

    from symgeom.exact.coerce import is_float_like

    if is_float_like(theta):
        raise ExactnessError(f"the angle {theta!r} is a float; give an exact expression such as '7/10' or 'pi/3'")
    from symgeom.exact.grammar import as_sympy
    from symgeom.exact.grammar import parse_angle as read_angle

    e = read_angle(theta, "--theta") if isinstance(theta, str) else as_sympy(theta, "the angle")
    text = str(theta)
    if e.free_symbols:
        raise InputError(f"the angle {text!r} must be a number (radians), not an expression in {e.free_symbols}")
    if e.has(sympy.Float):
        raise ExactnessError(f"the angle {text!r} contains a float")
    c, s = sympy.cos(e), sympy.sin(e)
    try:
        ce, se = exact(c), exact(s)
        return Angle(text, shrink(ce), shrink(se), True)
    except Exception:
        pass
    with mpmath.workdps(dps + 20):
        val = sympy.N(e, dps + 20)
        th = mpmath.mpf(str(val))
        return Angle(text, mpmath.cos(th), mpmath.sin(th), False)


@dataclass
class PointCurvatures:
    """Principal curvatures of the canal surface of ``curve`` at the point (t, theta) of its characteristic
    circle, w.r.t. the normal -N. Each value is an exact scalar when ``exact`` is True (rational, or in
    Q(square roots)), otherwise an mpmath number correct to ``dps`` digits."""

    t: Scalar
    theta: str
    kappa1: Any
    kappa2: Any
    gaussian: Any
    mean: Any
    exact: bool
    dps: int
    lambda1_squared: Scalar | None = None
    lambda2: Scalar | None = None

    def as_mpmath(self, name: str):
        v = getattr(self, name)
        return to_mp(v, self.dps)


def _try_sqrt(q: Scalar):
    """An exact square root of a rational (possibly adding a radical), or None if it is too large to factor."""
    try:
        return sqrt_of(q)[0]
    except Exception:
        return None


def principal_curvatures_at(curve: SphereCurve, t: Any, theta: Any, dps: int = 30) -> PointCurvatures:
    """kappa_1 (3.28, corrected Lambda_2), kappa_2 = 1/r, K (3.43) and H (3.44) at (t, theta), theta measured from
    the principal normal n towards the binormal b (the corrected (3.12)). Exact when cos(theta) is algebraic
    with square roots and the square root of a |s' x s''|^2 can be taken exactly; else to ``dps`` digits.

    >>> pc = principal_curvatures_at(SphereCurve(["t", "t**2/2", "0"], "1/2"), 0, 0)   # pipe of radius 1/2
    >>> pc.kappa1, pc.kappa2, pc.exact
    (-2, 2, True)
    """
    import mpmath

    tt = exact(t)
    a = curve.speed_squared_at(tt)
    if a <= 0 if not isinstance(a, FieldElement) else a.sign() <= 0:
        raise DegenerateConfigurationError(
            f"||f'||^2 = {a} <= 0 at t = {tt}: the canal surface is not real there (Rem. 1.2, Rem. 3.12)"
        )
    c2 = value_at(curve.spine_cross_squared, curve.var, tt)
    if c2 == 0:
        raise DegenerateConfigurationError(
            f"s' x s'' = 0 at t = {tt}: the spine has no Frenet frame there, so theta (measured from n) is undefined "
            "(Rem. 3.9)"
        )
    r = value_at(curve.radius, curve.var, tt)
    if r == 0:
        raise DegenerateConfigurationError("r(t) = 0: the sphere is a point, kappa_2 = 1/r is undefined")
    ang = parse_angle(theta, dps)
    L, anu2, _P = kappa1_numerator_terms(curve)
    L, anu2 = value_at(L, curve.var, tt), value_at(anu2, curve.var, tt)
    W2 = shrink(a * c2)
    W = _try_sqrt(W2) if ang.exact else None
    l1sq = curve.value("lambda1_squared", tt)
    l2 = curve.value("lambda2", tt)
    exactly = ang.exact and W is not None
    with mpmath.workdps(dps + 20):
        if exactly:
            Wv, cv, rv, Lv, av = W, ang.cos, r, L, anu2
        else:
            Wv = mpmath.sqrt(to_mp(W2, dps + 20))
            cv, rv, Lv, av = (to_mp(x, dps + 20) for x in (ang.cos, r, L, anu2))
        NP = Wv * cv
        den = av + rv * Lv - rv * NP
        if den == 0:
            raise DegenerateConfigurationError("EG - F^2 = 0 there: a singular point of the canal surface (3.45)")
        k1, k2 = (Lv - NP) / den, 1 / rv
        values = [(shrink if exactly else pos)(x) for x in (k1, k2, k1 * k2, (k1 + k2) / 2)]
        return PointCurvatures(tt, ang.text, *values, exactly, dps, l1sq, l2)


def fundamental_forms_at(
    curve: SphereCurve, t: Any, theta: Any, dps: int = 30, normal: str = "-N", lambda2: str = "corrected"
):
    """(E, F, G, e, f, g) of the canal surface at (t, theta) by (3.19)-(3.24), in the parametrization (t, theta) of
    the corrected (3.12), as mpmath numbers (dps digits). (3.22)-(3.24) *as printed* are the second form for the
    normal +N, so ``normal="-N"`` (the default, Dahl's kappa_2 = +1/r of (3.27)-(3.28)) returns minus them;
    ``lambda2="printed"`` uses the misprinted Lambda_2 of (3.25) (for comparison only)."""
    import mpmath

    if normal not in ("+N", "-N"):
        raise InputError("normal must be '+N' or '-N'")
    if lambda2 not in ("corrected", "printed"):
        raise InputError("lambda2 must be 'corrected' or 'printed'")
    tt = exact(t)
    ang = parse_angle(theta, dps + 20)
    w = dps + 20
    with mpmath.workdps(w):
        nu = mpmath.sqrt(to_mp(curve.value("nu_squared", tt), w))
        k = mpmath.sqrt(to_mp(curve.value("kappa_squared", tt), w))
        tau = to_mp(curve.value("torsion", tt), w)
        L1 = mpmath.sqrt(to_mp(curve.value("lambda1_squared", tt), w))
        L2 = to_mp(curve.value("lambda2", tt), w) if lambda2 == "corrected" else curve.lambda2_printed_at(tt, w)
        r = to_mp(curve.at(tt)[3], w)
        rd = to_mp(curve._at(curve.d1, tt)[3], w)
        X = r * to_mp(ang.cos, w)
        Y = to_mp(ang.sin, w)
        E = nu**2 * k**2 * ((L1 * (1 + r * L2) - X) ** 2 + r**2 * (L1 * tau + rd / nu * Y) ** 2)
        F = r**2 * nu * k**2 * (tau * L1 + rd / nu * Y) * L1
        G = r**2 * k**2 * L1**2
        e = (
            (
                r * (tau / k * rd / nu - k * L1 * Y) ** 2
                + L1 * (1 + 2 * r * L2) / r * (X - r * L1 * L2)
                - r * (1 - L1**2 * L2**2 + tau**2 / k**2)
            )
            * nu**2
            * k**2
        )
        f = -r * k**2 * nu * L1 * (tau * L1 + rd / nu * Y)
        g = -r * k**2 * L1**2
        sgn = 1 if normal == "+N" else -1
        return tuple(+x for x in (E, F, G, sgn * e, sgn * f, sgn * g))


__all__ = [
    "Angle",
    "PointCurvatures",
    "fundamental_forms_at",
    "gaussian_curvature_formula",
    "kappa1_formula",
    "kappa1_from_normal",
    "kappa1_numerator_terms",
    "mean_curvature_formula",
    "parse_angle",
    "principal_curvatures_at",
    "to_mp",
]
