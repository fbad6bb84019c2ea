"""The osculating PE circle of a curve in R^{3,1}, the osculating spheres of a canal surface along a
characteristic circle, and the osculating Dupin cyclide as a rational bidegree (2, 2) patch (Dahl 2014, sec. 3.4.4,
Thms 3.20-3.23, eq. (3.36)-(3.42), Rem. 1.6):

* :func:`osculating_pe_circle`: with a = ||f'||^2, K = K_f and k = ||K||^2 at t0,
  c(v) = f0 + (v f' + (a/2) v^2 K) / (1 + (a k / 4) v^2), tangent to f at v = 0 with curvature vector K, at constant
  Minkowski distance^2 1/k from f0 + K/k (the coefficients are forced by that condition; a parabola if k = 0);
* :func:`osculating_spheres`: c_hat(u) = (F - N/kappa_1; 1/kappa_1) (3.37) along F(t0, u), N = (F - s)/r;
* :func:`osculating_cyclide`: D(v, u), the touching point (rho_hat x - rho x_hat)/(rho_hat - rho) of c(v) and
  c_hat(u), at zero distance (Rem. 1.6); D(0, u) = F(t0, u) in the same u, so the G2 check of Thm 3.21 needs no
  reparametrization.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.canal_geometry.curvature import kappa1_from_normal
from symgeom.canal_geometry.functions import curve_functions, radius_function, surface_functions, value
from symgeom.errors import DegenerateConfigurationError, FieldError
from symgeom.exact.field import Field, FieldElement, exact, shrink
from symgeom.laguerre.curves import SphereCurve
from symgeom.laguerre.minkowski import minkowski_product


def _homogenize(xs: Sequence[Any], names: Sequence[str]) -> tuple[Field, list]:
    """Polynomials (in the ctx of Q(names)) proportional to the rational functions xs, without common factor."""
    F = Field.get(tuple(names))
    vals = [F(shrink(x)) if not isinstance(x, FieldElement) else F(x) for x in xs]
    for v in vals:
        if isinstance(v, FieldElement) and v.field.radicals:
            raise FieldError("the cyclide construction is implemented over Q")
    D = F.ctx.constant(1)
    for v in vals:
        den = v.den if isinstance(v, FieldElement) else F.ctx.constant(1)
        g = D.gcd(den)
        D = D * (den / g)
    polys = [v.num * (D / v.den) if isinstance(v, FieldElement) else F.ctx.constant(v) * D for v in vals]
    g = None
    for p in polys:
        if p.is_zero():
            continue
        g = p if g is None else g.gcd(p)
    if g is not None and not g.is_constant():
        polys = [p / g for p in polys]
    return F, polys


def _dicts(F: Field, polys: Sequence[Any], order: Sequence[str]) -> list[dict]:
    names = F.ctx.names()
    idx = [names.index(n) for n in order]
    return [{tuple(int(mono[i]) for i in idx): c for mono, c in zip(p.monoms(), p.coeffs())} for p in polys]


def _rational_curve(hom: Sequence[Any], name: str) -> BezierCurve:
    """The rational Bezier curve of lowest degree with homogeneous coordinates ``hom`` (rational functions of
    ``name``, weight first)."""
    dicts = _dicts(*_homogenize(hom, (name,)), (name,))
    deg = max(max((e[0] for e in d), default=0) for d in dicts)
    return BezierCurve.from_monomial([[d.get((i,), 0) for i in range(deg + 1)] for d in dicts], deg, rational=True)


@dataclass
class PECircle:
    """A PE circle through f(t0): its rational quadratic parametrization ``curve`` (weight first, parameter v),
    the point, tangent and curvature vector at v = 0, and the centre/``radius_squared`` (None for a parabola)."""

    curve: BezierCurve
    functions: list
    point: list
    tangent: list
    curvature_vector: list
    centre: list | None
    radius_squared: Any


def osculating_pe_circle(f: SphereCurve, t0: Any) -> PECircle:
    """The osculating PE circle of f at t0 (Thm 3.20, Cor. 3.23), exactly (module docstring).

    >>> c = osculating_pe_circle(SphereCurve(["t", "t**2/2", "0"], "1/2 + t/10"), 0)
    >>> c.centre, c.radius_squared, c.curve.degree
    ([0, 99/100, 0, 1/2], 9801/10000, 2)
    """
    tt = exact(t0)
    a = f.speed_squared_at(tt)
    if not (a > 0):
        raise DegenerateConfigurationError(f"||f'({tt})||^2 = {a}: t_m is not defined there (Thm 3.20 needs it)")
    f0 = f.at(tt)
    d1 = f._at(f.d1, tt)
    K = f._at(f.curvature_vector, tt)
    k = shrink(minkowski_product(K, K))
    if k == 0 and any(x != 0 for x in K):
        raise DegenerateConfigurationError("n_m is light-like at t0: kappa_m = 0 with K_f != 0, n_m is undefined")
    Fv = Field.get(("v",))
    v = Fv.param("v")
    w = shrink(1 + a * k / 4 * v * v)
    X = [shrink(w * p + v * q + a / 2 * v * v * c) for p, q, c in zip(f0, d1, K)]
    funcs = [shrink(x / w) for x in X]
    curve = _rational_curve([w, *X], "v")
    centre = None if k == 0 else [shrink(p + c / k) for p, c in zip(f0, K)]
    return PECircle(curve, funcs, f0, d1, K, centre, None if k == 0 else shrink(1 / k))


@dataclass
class OsculatingSpheres:
    """The osculating spheres c_hat(u) (3.37) along the characteristic circle t = t0 of a canal patch, as exact
    rational functions of u (``functions``: (x, y, z; radius)) and as a rational Bezier curve of lowest degree."""

    functions: list
    curve: BezierCurve
    degree: int


def osculating_spheres(surface: Any, spine: Any, radius: Any, curve: SphereCurve, t0: Any) -> OsculatingSpheres:
    """c_hat(u) = (F - N/kappa_1; 1/kappa_1) along F(t0, u) (3.37), with N = (F - s)/r and kappa_1 by the
    rational form of (3.28); the homogeneous form (kappa_1; kappa_1 F - N; 1) is reduced to lowest degree."""
    tt = exact(t0)
    Fs = [value(x, {"t": tt}) for x in surface_functions(surface, ("t", "u"))]
    s = [value(x, {"t": tt}) for x in curve_functions(spine, "t")]
    r = value(radius_function(radius), {"t": tt})
    N = [shrink((p - q) / r) for p, q in zip(Fs, s)]
    # kappa_1 with the curve's derivatives at t0
    k1 = kappa1_from_normal(_AtPoint(curve, tt), N, r)
    hom = [k1, *[shrink(k1 * p - n) for p, n in zip(Fs, N)], exact(1)]
    bez = _rational_curve(hom, "u")
    w = shrink(hom[0])
    return OsculatingSpheres([shrink(x / w) for x in hom[1:]], bez, bez.degree)


class _AtPoint:
    """The derivative data of a SphereCurve frozen at one parameter value (duck-types the attributes used by
    :func:`kappa1_numerator_terms`)."""

    def __init__(self, f: SphereCurve, t: Any):
        self.d1 = f._at(f.d1, t)
        self.d2 = f._at(f.d2, t)
        self.nu_squared = f.value("nu_squared", t)
        self.spine_dot = f.value("spine_dot", t)
        self.speed_squared = f.value("speed_squared", t)
        self.radius = f.at(t)[3]


@dataclass
class Cyclide:
    """The osculating Dupin cyclide patch D(v, u) (direction 0: v along the osculating PE circle, direction 1: u
    along the characteristic circle) and its two generating PE circles."""

    surface: BezierSurface
    circle: PECircle
    spheres: OsculatingSpheres
    zero_distance: bool


def osculating_cyclide(
    surface: Any, spine: Any, radius: Any, curve: SphereCurve, t0: Any, v_max: Any = "1/4"
) -> Cyclide:
    """The osculating cyclide of the canal patch along t = t0 as a rational patch over v in [0, v_max], u in [0, 1]
    (Thm 3.21-3.23): the touching points of the spheres c(v) of the osculating PE circle and c_hat(u)."""
    circ = osculating_pe_circle(curve, t0)
    sph = osculating_spheres(surface, spine, radius, curve, t0)
    S = dupin_cyclide_patch(circ.functions, sph.functions, v_max)  # raises unless the distance is zero
    return Cyclide(S, circ, sph, zero_distance=True)


def dupin_cyclide_patch(c: Sequence[Any], c_hat: Sequence[Any], v_max: Any = 1) -> BezierSurface:
    """The Dupin cyclide spanned by two PE circles (x, y, z; r) at zero distance (Rem. 1.6), ``c`` of v, ``c_hat`` of
    u (||c(v) - c_hat(u)||^2 = 0 is checked): their touching points (rho_hat x - rho x_hat)/(rho_hat - rho) over
    [0, v_max] x [0, 1], of bidegree (2, 2) for quadratic parametrizations."""
    Fuv = Field.get(("u", "v"))
    cv = [Fuv(x) if isinstance(x, FieldElement) else x for x in c]
    ch = [Fuv(x) if isinstance(x, FieldElement) else x for x in c_hat]
    if len(cv) != 4 or len(ch) != 4:
        raise DegenerateConfigurationError("PE circles of spheres have four coordinates (x, y, z; r)")
    diff = [shrink(p - q) for p, q in zip(cv, ch)]
    if shrink(minkowski_product(diff, diff)) != 0:
        raise DegenerateConfigurationError(
            "the two curves of spheres are not at zero distance (||c(v) - c_hat(u)||^2 != 0): no common envelope"
        )
    rho, rho_h = cv[3], ch[3]
    den = shrink(rho_h - rho)
    if den == 0:
        raise DegenerateConfigurationError(
            "the two curves of spheres have the same radius identically: spheres at zero distance with equal radii "
            "coincide or touch along no single point, so (rho_hat x - rho x_hat)/(rho_hat - rho) is undefined"
        )
    D = [shrink((rho_h * cv[i] - rho * ch[i]) / den) for i in range(3)]
    Fh, polys = _homogenize([exact(1), *D], ("u", "v"))
    dicts = _dicts(Fh, polys, ("v", "u"))
    dv = max(max((e[0] for e in d), default=0) for d in dicts)
    du = max(max((e[1] for e in d), default=0) for d in dicts)
    S = BezierSurface.from_monomial(dicts, (dv, du), rational=True)
    return S.segment(0, 0, v_max) if exact(v_max) != 1 else S


def patch_curve(spine: Any, radius: Any) -> SphereCurve:
    """The curve of spheres (s(t); r(t)) of a canal patch from its spine (a Bezier curve) and radius (a Bezier
    curve of dimension 1 or a constant), in the patch's parameter t."""
    return SphereCurve(curve_functions(spine, "t"), radius_function(radius), "t")


__all__ = [
    "Cyclide",
    "OsculatingSpheres",
    "PECircle",
    "dupin_cyclide_patch",
    "osculating_cyclide",
    "osculating_pe_circle",
    "osculating_spheres",
    "patch_curve",
]
