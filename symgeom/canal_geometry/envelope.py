"""The envelope F(t, theta) = s + r N_t(theta) differentiated numerically at high precision: the route to the
fundamental forms and principal curvatures of a canal surface that does not trust (3.19)-(3.28). N_t is the
corrected (3.12) from the Frenet frame of the exact derivatives of s and r; ``mpmath.diff`` works at 2 * dps + 30
digits (results good to about dps); the envelope conditions |F - s| = r, (F - s) . s' = -r r' come as residuals.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symgeom.canal_geometry.curvature import parse_angle, to_mp
from symgeom.errors import DegenerateConfigurationError, FieldError
from symgeom.exact.field import FieldElement, exact
from symgeom.laguerre.curves import SphereCurve


def mp_function(x: Any, var: str):
    """An exact rational function of ``var`` over Q as an mpmath-callable."""
    import mpmath

    if not isinstance(x, FieldElement) or var not in x.field.params:
        q = x.to_rational() if isinstance(x, FieldElement) else x
        return lambda t: mpmath.mpf(int(q.p)) / int(q.q)
    F = x.field
    if F.radicals or len(F.params) != 1:
        raise FieldError("numeric evaluation of the envelope needs rational functions of the curve parameter over Q")

    def coeffs(p):
        d = p.to_dict()
        n = max(k[0] for k in d) if d else 0
        cs = [0] * (n + 1)
        for k, c in d.items():
            cs[k[0]] = c
        return cs

    num, den = coeffs(x.num), coeffs(x.den)

    def ev(cs, t):
        acc = mpmath.mpf(0)
        for c in reversed(cs):
            acc = acc * t + (mpmath.mpf(int(c.p)) / int(c.q) if c != 0 else 0)
        return acc

    return lambda t: ev(num, t) / ev(den, t)


@dataclass
class EnvelopeGeometry:
    """Fundamental forms in (t, theta) and principal curvatures of F(t, theta), numerically (mpmath)."""

    point: list
    first: tuple
    second_plus_N: tuple
    kappa: tuple
    """(kappa_1, kappa_2) w.r.t. the normal -N; kappa_2 the one closer to 1/r."""
    residuals: dict


def frame_functions(curve: SphereCurve):
    """mpmath callables t -> (s, s', s'', s''', r, r')."""
    return [[mp_function(x, curve.var) for x in xs] for xs in (curve.f, curve.d1, curve.d2, curve.d3)]


def characteristic_point(curve: SphereCurve, fs, t, theta, tangent_sign: int = -1):
    """F(t, theta) and N by the corrected (3.12) (``tangent_sign`` = +1 gives the printed one), in mpmath."""
    import mpmath

    f, d1, d2, _d3 = fs
    s = mpmath.matrix([g(t) for g in f[:3]])
    r = f[3](t)
    s1 = mpmath.matrix([g(t) for g in d1[:3]])
    s2 = mpmath.matrix([g(t) for g in d2[:3]])
    r1 = d1[3](t)
    nu = mpmath.norm(s1)
    T = s1 / nu
    c = mp_cross(s1, s2)
    cn = mpmath.norm(c)
    if cn == 0:
        raise DegenerateConfigurationError("s' x s'' = 0: no Frenet frame (Rem. 3.9)")
    b = c / cn
    n = mp_cross(b, T)
    rho = r1 / nu
    q = mpmath.sqrt(1 - rho * rho)
    N = tangent_sign * rho * T + q * (mpmath.cos(theta) * n + mpmath.sin(theta) * b)
    return s + r * N, N, s, r, s1, r1


def mp_cross(a, b):
    """The cross product of two mpmath 3-vectors, as an ``mpmath.matrix`` (the float variant of
    :func:`symgeom.exact.vectors.cross` for the numerical envelope).

    >>> print(mp_cross([1, 0, 0], [0, 1, 0]).T)
    [0.0  0.0  1.0]
    """
    import mpmath

    return mpmath.matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def envelope_geometry(
    curve: SphereCurve, t: Any, theta: Any, dps: int = 30, tangent_sign: int = -1
) -> EnvelopeGeometry:
    """E, F, G, e, f, g (normal +N) and (kappa_1, kappa_2) (normal -N) of the surface s + r N(t, theta) at
    (t, theta), by numerical differentiation; ``t`` exact, ``theta`` exact or an mpmath number. ``tangent_sign``
    +1 uses the printed (3.12) (not the envelope: for the erratum)."""
    import mpmath

    curve.check_finite_at(t)  # a pole of s or r at t: refused, not a division by zero in mpmath
    fs = frame_functions(curve)
    work = 2 * dps + 30
    with mpmath.workdps(work):
        t0 = to_mp(exact(t), work)
        if isinstance(theta, (mpmath.mpf, mpmath.mpc)):
            th0 = mpmath.mpf(theta)
        else:
            ang = parse_angle(theta, work)
            th0 = mpmath.atan2(to_mp(ang.sin, work), to_mp(ang.cos, work))

        def comp(i):
            return lambda tt, th: characteristic_point(curve, fs, tt, th, tangent_sign)[0][i]

        def d(i, k):
            return mpmath.diff(comp(i), (t0, th0), k)

        Ft = mpmath.matrix([d(i, (1, 0)) for i in range(3)])
        Fth = mpmath.matrix([d(i, (0, 1)) for i in range(3)])
        Ftt = mpmath.matrix([d(i, (2, 0)) for i in range(3)])
        Ftth = mpmath.matrix([d(i, (1, 1)) for i in range(3)])
        Fthth = mpmath.matrix([d(i, (0, 2)) for i in range(3)])
        P, N, s, r, s1, r1 = characteristic_point(curve, fs, t0, th0, tangent_sign)
        E = mpmath.fdot(Ft, Ft)
        Fm = mpmath.fdot(Ft, Fth)
        G = mpmath.fdot(Fth, Fth)
        m = mp_cross(Ft, Fth)
        mn = mpmath.norm(m)
        n = m / mn
        if mpmath.fdot(n, N) < 0:
            n = -n  # n = +N
        e, f, g = mpmath.fdot(Ftt, n), mpmath.fdot(Ftth, n), mpmath.fdot(Fthth, n)
        # principal curvatures w.r.t. -N: eigenvalues of -I^{-1} II
        det = E * G - Fm * Fm
        tr = -(e * G - 2 * f * Fm + g * E) / det
        K = (e * g - f * f) / det
        disc = mpmath.sqrt(tr * tr - 4 * K)
        ka, kb = (tr + disc) / 2, (tr - disc) / 2
        inv_r = 1 / r
        k2, k1 = (ka, kb) if abs(ka - inv_r) < abs(kb - inv_r) else (kb, ka)
        res = {
            "|F - s| - |r|": abs(mpmath.norm(P - s) - abs(r)),
            "(F - s).s' + r r'": abs(mpmath.fdot(P - s, s1) + r * r1),
        }
        return EnvelopeGeometry(list(P), (E, Fm, G), (e, f, g), (k1, k2), res)


__all__ = ["EnvelopeGeometry", "envelope_geometry", "mp_function"]
