"""The exact shape operator of a rational surface patch, and the Weingarten tensor of the join checks. For a
rational patch F(t, u), as exact rational functions of (t, u):

* E = F_t.F_t, F = F_t.F_u, G = F_u.F_u (Dahl 2014, (3.19)-(3.21)); m = F_t x F_u, |m|^2 = EG - F^2, and
  e_m = F_tt.m, f_m = F_tu.m, g_m = F_uu.m, i.e. |m| times the second form of n = m/|m| ((3.22)-(3.24));
* S = I^{-1} II ((3.26); its eigenvalues are the principal curvatures), tr S and det S = K for a PN patch;
* W_m = J I^{-1} II_m I^{-1} J^T (J = [F_t F_u], 3x3): |m|^{-1} W_m is the second form on R^3, independent of the
  parametrization; surfaces with a common point and normal line share principal curvatures *and* directions iff
  W_mA |m_B|^2 = (m_A . m_B) W_mB, an identity without square roots.

For a canal patch (:func:`canal_curvature_certificate`) the normal is Dahl's -N = (s - F)/r, for which
kappa_2 = +1/r and kappa_1 = tr S - 1/r.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

from flint import fmpq

from symgeom.canal_geometry.functions import (
    curve_functions,
    exact_sqrt,
    partial,
    radius_function,
    surface_functions,
    value,
)
from symgeom.errors import DegenerateConfigurationError, VerificationError
from symgeom.exact.field import shrink
from symgeom.exact.vectors import cross, sign
from symgeom.exact.vectors import dot3 as dot


def _is_zero(x) -> bool:
    return shrink(x) == 0


@dataclass
class Jet:
    """The 2-jet of a surface: F and its first and second partial derivatives (exact rational functions, or
    their values on a boundary curve)."""

    F: list
    Ft: list
    Fu: list
    Ftt: list
    Ftu: list
    Fuu: list

    def restrict(self, values: dict) -> Jet:
        return Jet(*[[value(x, values) for x in v] for v in (self.F, self.Ft, self.Fu, self.Ftt, self.Ftu, self.Fuu)])

    # -- fundamental forms -----------------------------------------------------------------------------
    @cached_property
    def first_form(self) -> tuple:
        """(E, F, G) (3.19)-(3.21)."""
        return dot(self.Ft, self.Ft), dot(self.Ft, self.Fu), dot(self.Fu, self.Fu)

    @cached_property
    def normal(self) -> list:
        """m = F_t x F_u (not normalized)."""
        return cross(self.Ft, self.Fu)

    @cached_property
    def normal_squared(self):
        """|m|^2 = EG - F^2."""
        return dot(self.normal, self.normal)

    @cached_property
    def second_form_m(self) -> tuple:
        """(e_m, f_m, g_m) = (F_tt.m, F_tu.m, F_uu.m): |m| times the second fundamental form of n = m/|m|."""
        m = self.normal
        return dot(self.Ftt, m), dot(self.Ftu, m), dot(self.Fuu, m)

    @cached_property
    def weingarten_m(self) -> list:
        """W_m = J I^{-1} II_m I^{-1} J^T (3x3), see the module docstring."""
        if _is_zero(self.normal_squared):
            raise DegenerateConfigurationError("the parametrization is singular (F_t x F_u = 0): no tangent plane")
        return weingarten(self, self.normal)

    # -- shape operator --------------------------------------------------------------------------------
    @cached_property
    def normal_length(self):
        """|m| exactly (the patch must be PN: |m|^2 a square)."""
        return exact_sqrt(self.normal_squared)

    def shape_operator(self, orientation: int = 1) -> list:
        """S = I^{-1} II for the unit normal orientation * m/|m| (needs a PN patch): the matrix (3.26)."""
        E, Fm, G = self.first_form
        return _shape_matrix(
            E, Fm, G, *self.second_form_m, shrink(orientation * self.normal_length * self.normal_squared)
        )

    def gaussian_curvature(self):
        """det S = K = (e_m g_m - f_m^2) / |m|^4 (no square root needed; independent of the orientation)."""
        e, f, g = self.second_form_m
        n2 = self.normal_squared
        return shrink((e * g - f * f) / (n2 * n2))


def _shape_matrix(E, Fm, G, e, f, g, s) -> list:
    """I^{-1} II as ((G e - F f, G f - F g), (E f - F e, E g - F f)) / s, s = det I times the normal's length."""
    return [
        [shrink((G * e - Fm * f) / s), shrink((G * f - Fm * g) / s)],
        [shrink((E * f - Fm * e) / s), shrink((E * g - Fm * f) / s)],
    ]


def weingarten(J: Jet, m: list) -> list:
    """W_m = J I^{-1} II_m I^{-1} J^T (3x3, module docstring), the second fundamental form II_m taken with the normal
    vector m (any multiple of F_t x F_u)."""
    E, Fm, G = J.first_form
    e, f, g = dot(J.Ftt, m), dot(J.Ftu, m), dot(J.Fuu, m)
    # adj(I) = [[G, -F], [-F, E]]; A = adj II adj
    a11 = G * e - Fm * f
    a12 = G * f - Fm * g
    a21 = -Fm * e + E * f
    a22 = -Fm * f + E * g
    b11 = shrink(a11 * G - a12 * Fm)
    b12 = shrink(-a11 * Fm + a12 * E)
    b21 = shrink(a21 * G - a22 * Fm)
    b22 = shrink(-a21 * Fm + a22 * E)
    d2 = shrink(J.normal_squared * J.normal_squared)
    Ft, Fu = J.Ft, J.Fu
    return [
        [shrink((Ft[i] * (b11 * Ft[j] + b12 * Fu[j]) + Fu[i] * (b21 * Ft[j] + b22 * Fu[j])) / d2) for j in range(3)]
        for i in range(3)
    ]


def surface_jet(surface: Any) -> Jet:
    """The exact 2-jet of a Bezier surface (direction 0 = t, direction 1 = u)."""
    F = surface_functions(surface, ("t", "u"))
    Ft, Fu = [partial(x, "t") for x in F], [partial(x, "u") for x in F]
    return Jet(F, Ft, Fu, *([partial(x, v) for x in X] for X, v in ((Ft, "t"), (Ft, "u"), (Fu, "u"))))


@dataclass
class CurvatureCertificate:
    """kappa_1 = tr S - 1/r (normal -N = (s - F)/r), kappa_2 = 1/r, ``gaussian`` = det S, ``mean`` = tr S / 2 of a
    canal patch, exact in (t, u); ``orientation`` +1 if -N = m/|m| (m = F_t x F_u); ``checks``: what was proved."""

    kappa1: Any
    kappa2: Any
    gaussian: Any
    mean: Any
    orientation: int
    checks: list


def canal_curvature_certificate(surface: Any, spine: Any, radius: Any) -> CurvatureCertificate:
    """Exact kappa_1 = tr S - 1/r of a rational canal patch F(t, u) with spine s(t) and radius r(t) (Bezier curves
    in the same t, or a constant), certified by identities: (1) n = (s - F)/r has |n|^2 = 1 and n . F_t = n . F_u = 0,
    so the patch is PN with the rational unit normal -N; (2) det(S - I/r) = 0 (kappa_2 = 1/r, (3.28)); (3)
    K = det S = kappa_1/r.

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.canal.algorithm import ball_curve, blend_from_curve
    >>> from symgeom.laguerre import OrientedPlane
    >>> spine = BezierCurve([[0, 1, 1], [1, 1, 1]])       # a quarter of the unit cylinder about this line
    >>> patch = blend_from_curve(ball_curve(spine, 1), OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0))
    >>> cert = canal_curvature_certificate(patch.surface, spine, 1)
    >>> cert.kappa1, cert.kappa2, cert.gaussian
    (0, 1, 0)
    """
    J = surface_jet(surface)
    s = curve_functions(spine, "t")
    r = radius_function(radius)
    checks = []
    n = [shrink((a - b) / r) for a, b in zip(s, J.F)]  # -N, the candidate rational unit normal
    if not _is_zero(dot(n, n) - 1):
        raise VerificationError("|F - s| != |r|: the patch is not on the canal surface of (s; r)")
    if not (_is_zero(dot(n, J.Ft)) and _is_zero(dot(n, J.Fu))):
        raise VerificationError("(s - F)/r is not normal to the patch: it is not the envelope of the spheres (s; r)")
    checks.append(
        "|(s - F)/r|^2 = 1 and (s - F)/r . F_t = (s - F)/r . F_u = 0 identically: the patch is PN with the "
        "rational unit normal -N = (s - F)/r"
    )
    m = J.normal
    orient = 1 if _sign_at(dot(m, n)) > 0 else -1
    E, Fm, G = J.first_form
    e, f, g = dot(J.Ftt, n), dot(J.Ftu, n), dot(J.Fuu, n)
    det = J.normal_squared
    S = _shape_matrix(E, Fm, G, e, f, g, det)
    k2 = shrink(1 / r)
    detS = shrink((S[0][0] - k2) * (S[1][1] - k2) - S[0][1] * S[1][0])
    if not _is_zero(detS):
        raise VerificationError("1/r is not an eigenvalue of the shape operator of the patch")
    checks.append("det(S - I/r) = 0 identically: kappa_2 = 1/r")
    tr = shrink(S[0][0] + S[1][1])
    k1 = shrink(tr - k2)
    K = shrink((e * g - f * f) / det)
    if not _is_zero(K - k1 * k2):
        raise VerificationError("det S != kappa_1 kappa_2")
    checks.append("det S = (tr S - 1/r)/r identically")
    return CurvatureCertificate(k1, k2, K, shrink(tr / 2), orient, checks)


def patch_curvature_certificate(patch: Any) -> CurvatureCertificate:
    """:func:`canal_curvature_certificate` of a :class:`~symgeom.canal.patch.BlendPatch` (fixed or variable
    radius)."""
    radius = patch.radius_curve if patch.radius_curve is not None else patch.radius
    if radius is None:
        raise DegenerateConfigurationError("the blend patch has neither a radius nor a radius function")
    return canal_curvature_certificate(patch.surface, patch.spine, radius)


def _sign_at(x) -> int:
    """Sign of a rational function at a generic sample point (used only for reporting the orientation)."""
    for vals in ({"t": fmpq(1, 3), "u": fmpq(2, 5)}, {"t": fmpq(2, 7), "u": fmpq(3, 11)}):
        try:
            v = value(x, vals)
        except ZeroDivisionError:
            continue
        sg = sign(shrink(v))
        if sg:
            return sg
    return 0


__all__ = [
    "CurvatureCertificate",
    "Jet",
    "canal_curvature_certificate",
    "patch_curvature_certificate",
    "surface_jet",
    "weingarten",
]
