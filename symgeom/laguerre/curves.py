"""Curves of oriented spheres f(t) = (s(t); r(t)) in R^{3,1} and their differential invariants, exactly
(Dahl 2014, sec. 3.3 and 3.4.1, eq. (3.12)-(3.18), (3.25), (3.31)-(3.33)).

The rational invariants (||f'||^2, the curvature vector K_f = kappa_m n_m of (3.17)-(3.18) without the
normalizations, kappa_m^2, nu^2, kappa^2, tau, rho^2, Lambda_1^2, Lambda_2) are exact rational functions of the
parameter (:class:`~symgeom.exact.field.FieldElement`) or constants. Lambda_2 is the *corrected* (3.25): the printed
numerator r' r' - r'' nu should be r' nu' - r'' nu, nu' = (s' . s'')/nu. The quantities with square roots (t_m, n_m,
kappa_m, the Euclidean Frenet frame) are given at a rational parameter by :meth:`SphereCurve.minkowski_frenet` and
:meth:`SphereCurve.frenet_frame`, exactly in Q(square roots).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

from flint import fmpq

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError
from symgeom.exact.field import Field, FieldElement, Scalar, exact, shrink, sqrt_of, to_mp
from symgeom.exact.vectors import cross, dot3, sign
from symgeom.laguerre.minkowski import causal_type, minkowski_product
from symgeom.laguerre.regularity import denominator, derivative


def value_at(x: Any, var: str, t: Any) -> Scalar:
    """The exact value of a rational function of ``var`` at ``t`` (other scalars are constants)."""
    if isinstance(x, FieldElement) and var in x.field.params:
        return shrink(x.subs({var: t}))
    return x


def _mpsqrt(x: Scalar, dps: int):
    import mpmath

    with mpmath.workdps(dps + 10):
        return mpmath.sqrt(to_mp(x, dps + 10))


@dataclass
class MinkowskiFrenet:
    """The Minkowski Frenet quantities of f at one parameter value (3.14)-(3.18), exactly: t_m, n_m and kappa_m in
    Q(square roots) (None when undefined). ``kappa_m_kind``: 'real' (n_m space-like), 'imaginary' (n_m time-like,
    kappa_m = i |kappa_m|), 'zero' (K_f = 0: inflected) or 'light-like normal' (||K_f|| = 0, K_f != 0)."""

    t: Scalar
    tangent: list
    tangent_type: str
    curvature_vector: list
    kappa_m_squared: Scalar
    kappa_m_kind: str
    t_m: list | None
    n_m: list | None
    kappa_m: Any
    exact_frame: bool = True
    """False when a radicand was too large to factor: t_m, n_m, kappa_m are then mpmath numbers (dps digits)."""


@dataclass
class FrenetFrame:
    """Euclidean Frenet frame of the spine at one parameter value, and nu, kappa, tau (exact kappa^2, tau)."""

    t: Scalar
    nu_squared: Scalar
    kappa_squared: Scalar
    torsion: Scalar
    tangent: list
    normal: list
    binormal: list
    nu: Any
    kappa: Any


class SphereCurve:
    """A curve f(t) = (s(t); r(t)) of oriented spheres in R^{3,1}, given by exact rational functions of ``var``.

    >>> f = SphereCurve(["t", "t**2/2", "0"], "1/2 + t/10")
    >>> f.speed_squared_at(0)        # ||f'(0)||^2 = 1 - 1/100
    99/100
    >>> f.lambda2_at(0)              # corrected (3.25): (r' (s'.s'') - r'' nu^2) / (nu^2 (nu^2 - r'^2))
    0
    """

    def __init__(self, spine: Sequence[Any], radius: Any, var: str = "t"):
        s = [exact(x) for x in spine]
        if len(s) != 3:
            raise InputError(f"a spine is a space curve: three coordinate functions, got {len(s)}")
        self.var = var
        self.f = [*s, exact(radius)]
        for x in self.f:
            if isinstance(x, FieldElement):
                extra = set(x.free_params) - {var}
                if extra:
                    raise InputError(
                        f"the curve may depend only on the parameter {var!r}; found {sorted(extra)} (give numbers)"
                    )
        if all(not (isinstance(x, FieldElement) and var in x.free_params) for x in self.f):
            raise DegenerateConfigurationError("a constant curve of spheres has no envelope")

    @classmethod
    def from_vector(cls, f: Sequence[Any], var: str = "t") -> SphereCurve:
        if len(f) != 4:
            raise InputError("f(t) = (s(t); r(t)) has four coordinate functions")
        return cls(f[:3], f[3], var)

    @classmethod
    def from_bezier(cls, curve: Any, var: str = "t") -> SphereCurve:
        """The curve of a Bezier curve of dimension 4 (polynomial or rational with weights first), in its own
        Bernstein parameter on [0, 1]."""
        if getattr(curve, "dimension", None) != 4:
            raise InputError("a curve of spheres is a Bezier curve of dimension 4: (x, y, z; r)")
        mono = curve.to_monomial()
        F = Field.get((var,))
        tv = F.param(var)

        def poly(cs):
            acc: Any = fmpq(0)
            for k, c in enumerate(cs):
                if c != 0:
                    acc = acc + c * tv**k
            return acc

        if curve.rational:
            w = poly(mono[0])
            return cls.from_vector([shrink(poly(m) / w) for m in mono[1:]], var)
        return cls.from_vector([shrink(poly(m)) for m in mono], var)

    # -- derivatives -----------------------------------------------------------------------------------
    @cached_property
    def d1(self) -> list:
        return [derivative(x, self.var) for x in self.f]

    @cached_property
    def d2(self) -> list:
        return [derivative(x, self.var) for x in self.d1]

    @cached_property
    def d3(self) -> list:
        return [derivative(x, self.var) for x in self.d2]

    @property
    def spine(self) -> list:
        return self.f[:3]

    @property
    def radius(self):
        return self.f[3]

    @cached_property
    def _denominators(self) -> list:
        """The denominators of s(t) and r(t) as polynomials in t (their roots are the poles)."""
        return [denominator(x, self.var) for x in self.f]

    def check_finite_at(self, t: Any) -> None:
        """Refuse a parameter value where the spine s(t) or the radius r(t) has a pole (a root of a
        denominator): the sphere f(t), and every invariant of sec. 3.3-3.4 there, is undefined."""
        tt = exact(t)
        if isinstance(tt, FieldElement):
            return  # symbolic or irrational parameter: evaluation decides
        names = ("x(t)", "y(t)", "z(t)", "r(t)")
        for k, (x, den) in enumerate(zip(self.f, self._denominators)):
            if den.degree() > 0 and den(tt) == 0:
                what = "the radius function" if k == 3 else "the spine"
                raise DegenerateConfigurationError(
                    f"{what} has a pole at {self.var} = {tt} ({names[k].replace('t', self.var)} = {x} is undefined "
                    f"there): choose a parameter value where s({self.var}) and r({self.var}) are finite"
                )

    def at(self, t: Any) -> list:
        """f(t), exactly."""
        return self._at(self.f, t)

    def _at(self, xs, t):
        tt = exact(t)
        self.check_finite_at(tt)
        return [value_at(x, self.var, tt) for x in xs]

    # -- Minkowski quantities --------------------------------------------------------------------------
    @cached_property
    def speed_squared(self):
        """||f'||^2 = <f', f'> (Rem. 3.12: the canal surface is real where it is > 0)."""
        return shrink(minkowski_product(self.d1, self.d1))

    def speed_squared_at(self, t: Any):
        return self.value("speed_squared", t)

    def tangent_type(self, t: Any) -> str:
        """Causal character of f'(t) (sec. 1.1.2; the curve must be space-like for a real envelope)."""
        return causal_type(self.speed_squared_at(t))

    @cached_property
    def curvature_vector(self) -> list:
        """K_f = kappa_m n_m = (||f'||^2 f'' - <f', f''> f') / ||f'||^4, the numerator of (3.17) over ||f'||^4."""
        a = self.speed_squared
        if a == 0:
            raise DegenerateConfigurationError("the curve is light-like: ||f'||^2 = 0 identically (Rem. 3.12)")
        b = shrink(minkowski_product(self.d1, self.d2))
        return [shrink((a * x - b * y) / (a * a)) for x, y in zip(self.d2, self.d1)]

    @cached_property
    def minkowski_curvature_squared(self):
        """kappa_m^2 = <K_f, K_f> = (||f'||^2 ||f''||^2 - <f', f''>^2) / ||f'||^6, the square of (3.18)."""
        a = self.speed_squared
        if a == 0:
            raise DegenerateConfigurationError("the curve is light-like: ||f'||^2 = 0 identically (Rem. 3.12)")
        b = minkowski_product(self.d1, self.d2)
        c = minkowski_product(self.d2, self.d2)
        return shrink((a * c - b * b) / (a * a * a))

    def minkowski_frenet(self, t: Any, dps: int = 50) -> MinkowskiFrenet:
        """t_m (3.14), n_m (3.17), kappa_m (3.18) at ``t``; see :class:`MinkowskiFrenet`."""
        tt = exact(t)
        a = self.speed_squared_at(tt)
        tangent = self._at(self.d1, tt)
        ttype = causal_type(a)
        # exact t_m, n_m, kappa_m in Q(sqrt) when the radicands can be factored; mpmath (dps digits) otherwise
        if ttype != "space-like":
            raise DegenerateConfigurationError(
                f"f'({tt}) is {ttype} (||f'||^2 = {a}): t_m = f'/||f'|| is not defined (Rem. 3.12); the canal "
                "surface is not real or degenerates to a point there"
            )
        K = self._at(self.curvature_vector, tt)
        k2 = value_at(self.minkowski_curvature_squared, self.var, tt)
        exact_frame = True
        try:
            ra = sqrt_of(a)[0]
        except FieldError:  # radicand too large to factor: keep the frame numeric
            exact_frame, ra = False, _mpsqrt(a, dps)
        t_m = [self._div(x, ra, exact_frame, dps) for x in tangent]
        if all(x == 0 for x in K):
            kind, n_m, km = "zero", None, fmpq(0)
        elif k2 == 0:
            kind, n_m, km = "light-like normal", None, None
        else:
            kind = "real" if sign(k2) > 0 else "imaginary"
            try:
                rk_abs = sqrt_of(abs(k2))[0]
                km = sqrt_of(k2)[0]
            except FieldError:
                exact_frame = False
                rk_abs = _mpsqrt(abs(k2), dps)
                km = rk_abs if kind == "real" else rk_abs * 1j
            n_m = [self._div(x, rk_abs, exact_frame, dps) for x in K]
        return MinkowskiFrenet(tt, tangent, ttype, K, k2, kind, t_m, n_m, km, exact_frame)

    @staticmethod
    def _div(x, d, exact_frame: bool, dps: int):
        if exact_frame:
            return shrink(x / d)
        return to_mp(x, dps) / d

    # -- spine (Euclidean) quantities ------------------------------------------------------------------
    @cached_property
    def nu_squared(self):
        """nu^2 = |s'|^2."""
        return dot3(self.d1, self.d1)

    @cached_property
    def spine_cross(self) -> list:
        """s' x s''."""
        return cross(self.d1[:3], self.d2[:3])

    @cached_property
    def spine_cross_squared(self):
        """|s' x s''|^2 (zero exactly where the spine has no Frenet frame)."""
        return dot3(self.spine_cross, self.spine_cross)

    @cached_property
    def kappa_squared(self):
        """kappa^2 = |s' x s''|^2 / |s'|^6 ((3.16); same function as
        :func:`symgeom.laguerre.regularity.curvature_squared`)."""
        v2 = self.nu_squared
        return shrink(self.spine_cross_squared / (v2 * v2 * v2))

    @cached_property
    def torsion(self):
        """tau = det(s', s'', s''') / |s' x s''|^2 (rational)."""
        c2 = self.spine_cross_squared
        if c2 == 0:
            raise DegenerateConfigurationError("the spine is a straight line: it has no Frenet frame (Rem. 3.9)")
        return shrink(dot3(self.spine_cross, self.d3[:3]) / c2)

    @cached_property
    def spine_dot(self):
        """s' . s'' (= nu nu')."""
        return dot3(self.d1[:3], self.d2[:3])

    @cached_property
    def rho_squared(self):
        """rho^2 = (r'/nu)^2 = sin^2 phi, phi the half angle of the tangent cone (sec. 3.3)."""
        return shrink(self.d1[3] * self.d1[3] / self.nu_squared)

    @cached_property
    def lambda1_squared(self):
        """Lambda_1^2 = (1 - rho^2) / kappa^2 = (nu^2 - r'^2) nu^4 / |s' x s''|^2 ((3.25); Lambda_1 > 0)."""
        c2 = self.spine_cross_squared
        if c2 == 0:
            raise DegenerateConfigurationError(
                "Lambda_1 = sqrt(1 - rho^2)/kappa is infinite for a straight spine (kappa = 0)"
            )
        v2 = self.nu_squared
        return shrink((v2 - self.d1[3] * self.d1[3]) * v2 * v2 / c2)

    @cached_property
    def L(self):
        """L = r' (s' . s'') - r'' |s'|^2 (= ||f'||^2 nu^2 Lambda_2): the numerator of Lambda_2, of (3.28) in rational
        form and of the regularity tests (3.45), Thm 3.25."""
        return shrink(self.d1[3] * self.spine_dot - self.d2[3] * self.nu_squared)

    @cached_property
    def lambda2(self):
        """Lambda_2 of (3.25), corrected: (r' nu' - r'' nu) / ((1 - rho^2) nu^3) = L / (|s'|^2 (|s'|^2 - r'^2))."""
        v2 = self.nu_squared
        a = shrink(v2 - self.d1[3] * self.d1[3])
        if a == 0:
            raise DegenerateConfigurationError("Lambda_2 is undefined where ||f'||^2 = 0")
        return shrink(self.L / (v2 * a))

    def lambda2_printed_at(self, t: Any, dps: int = 30):
        """Lambda_2 as printed in (3.25), (r' r' - r'' nu) / ((1 - rho^2) nu^3), at ``t`` (mpmath, for the erratum)."""
        import mpmath

        tt = exact(t)
        with mpmath.workdps(dps + 10):
            r1 = to_mp(value_at(self.d1[3], self.var, tt), dps + 10)
            r2 = to_mp(value_at(self.d2[3], self.var, tt), dps + 10)
            nu = mpmath.sqrt(to_mp(value_at(self.nu_squared, self.var, tt), dps + 10))
            return (r1 * r1 - r2 * nu) / ((1 - (r1 / nu) ** 2) * nu**3)

    def value(self, name: str, t: Any):
        """The exact value of the rational invariant ``name`` (an attribute of this class) at ``t``."""
        tt = exact(t)
        self.check_finite_at(tt)
        return value_at(getattr(self, name), self.var, tt)

    def lambda2_at(self, t: Any):
        return self.value("lambda2", t)

    def frenet_frame(self, t: Any) -> FrenetFrame:
        """The Euclidean Frenet frame (t, n, b) of the spine at ``t`` ((3.13), (3.15)), exactly (in Q(square
        roots)), with nu, kappa, and nu^2, kappa^2, tau."""
        tt = exact(t)
        self.check_finite_at(tt)
        d1 = self._at(self.d1[:3], tt)
        d2 = self._at(self.d2[:3], tt)
        v2 = dot3(d1, d1)
        if v2 == 0:
            raise DegenerateConfigurationError(f"s'({tt}) = 0: the spine is singular there")
        c = cross(d1, d2)
        c2 = dot3(c, c)
        if c2 == 0:
            raise DegenerateConfigurationError(f"s' x s'' = 0 at t = {tt}: the Frenet frame is not defined (Rem. 3.9)")
        d3 = self._at(self.d3[:3], tt)
        tau = shrink(dot3(c, d3) / c2)
        k2 = shrink(c2 / (v2 * v2 * v2))
        P = [shrink(v2 * x - dot3(d1, d2) * y) for x, y in zip(d2, d1)]  # |P| = nu |s' x s''|
        nu, _ = sqrt_of(v2)
        cn, _ = sqrt_of(c2)
        kap, _ = sqrt_of(k2)
        T = [shrink(x / nu) for x in d1]
        n = [shrink(x / (nu * cn)) for x in P]
        b = [shrink(x / cn) for x in c]
        return FrenetFrame(tt, v2, k2, tau, T, n, b, nu, kap)


__all__ = ["FrenetFrame", "MinkowskiFrenet", "SphereCurve", "causal_type"]
