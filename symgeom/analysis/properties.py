"""Property surfaces of a Bezier surface (Elber 1992, ch. 4, sec. 6.3-6.5; elber.md sec. 3, 9).

A *property surface* is a differential quantity of a surface F(u, v), built in the same Bernstein basis by the
operators of ch. 2 (derivative, product, sum), so that bounds on its coefficients hold on the whole domain.
:class:`SurfaceAnalysis` computes them, exactly, for one polynomial or rational Bezier patch:

================================  ==============================================================  =============
quantity                          formula (polynomial F)                                          thesis
================================  ==============================================================  =============
unnormalized normal n^            F_u x F_v                                                       (4.1)
first fundamental form g_ij       <F_i, F_j>, |G| = g11 g22 - g12^2 = ||n^||^2 (Lagrange)          (4.3)
l^_ij (second form times ||n^||)   <n^, F_ij> = det(F_u, F_v, F_ij)                                (4.5)
Gaussian numerator |L^|           l^11 l^22 - l^12^2  (the trichotomy sign polynomial)            (4.10)
Gaussian curvature K              |L^| / |G|^2 (rational)                                          (4.8)
mean numerator b^                 g11 l^22 + l^11 g22 - 2 g12 l^12;  H = +b^ / (2 |G|^(3/2))       (4.9), corr.
H^2                               b^^2 / (4 |G|^3) (H itself is not rational)                      --
psi = (k1 + k2)^2                 b^^2 / |G|^3                                                     (4.11)
phi = (k1 - k2)^2                 (b^^2 - 4 |G| |L^|) / |G|^3                                      (4.12)
xi = k1^2 + k2^2                  (b^^2 - 2 |G| |L^|) / |G|^3                                      (4.14), corr.
================================  ==============================================================  =============

For a polynomial bicubic the product rules give |L^| of degree (14, 14) (true degree 13) and psi, phi, xi of
degree 30 over |G|^3 (numerators 24), Elber sec. 4.3. For a **rational** F = f / w (weight point H = (w, f)) the
homogeneous formulas of elber.md sec. 3.6 keep the degrees low: n^ = N / w^3 with
N = w (f_u x f_v) + w_u (f_v x f) + w_v (f x f_u); l^_ij = D_ij / w^4 with D_ij = det[H, H_u, H_v, H_ij]
(weight first; -det with the weight last as in elber.md);
g_ij = g~_ij / w^4 with g~_ij = <w f_i - w_i f, w f_j - w_j f>; |G| = ||N||^2 / w^6; so
K = w^4 (D11 D22 - D12^2) / ||N||^4, psi = w^2 B~^2 / ||N||^6 with B~ = g~11 D22 + D11 g~22 - 2 g~12 D12, and
phi, xi likewise. The trichotomy is decided by the polynomial D11 D22 - D12^2 (w^8 > 0) and the sign of D11.

Every formula here is re-derived in ``derivations/elber1992_ch4.py`` (exact expansion and random rational
points against the quotient-rule definitions).
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

from flint import fmpq

from symgeom.analysis._forms import homogeneous_parts, quotient, require_bezier, require_real_exact, triple
from symgeom.bezier import BezierSurface
from symgeom.bezier.form import BernsteinForm
from symgeom.errors import InputError
from symgeom.exact.vectors import cross, dot, norm2


class SurfaceAnalysis:
    """Exact property surfaces of one Bezier patch (polynomial or rational, 3-D), computed on demand.

    Attributes are Bezier surfaces over the patch's unit square: polynomial ones for polynomial input where the
    quantity is polynomial, rational scalar surfaces (weight first) for quotients. See the module docstring.

    >>> A = SurfaceAnalysis(BezierSurface.from_monomial([{(1, 0): 1}, {(0, 1): 1}, {(2, 0): 1, (0, 2): 1}], (2, 2)))
    >>> A.gaussian_curvature(0, 0), A.gaussian_curvature(1, 0), A.mean_curvature_squared(0, 0)  # z = u^2 + v^2
    (4, 4/25, 4)
    """

    def __init__(self, surface: BernsteinForm):
        S = require_bezier(surface, 2, "surface analysis")
        if S.dimension != 3:
            raise InputError(f"surface analysis needs a surface in 3-space, got dimension {S.dimension}")
        require_real_exact(S, "surface analysis")
        self.surface = S
        self.rational = S.rational

    def check_surface(self, where: str = "") -> None:
        """Refuse a patch on which the property surfaces mean nothing (Elber 1992, sec. 4.1 assumes a regular
        surface): a single point (F_u = F_v = 0 identically), a curve (n^ = F_u x F_v = 0 identically), or a
        rational patch whose weight vanishes on the closed domain (it passes through infinity there). Raises
        :class:`~symgeom.errors.DegenerateConfigurationError` (``where`` names the patch in the message)."""
        from symgeom.errors import DegenerateConfigurationError

        at = f" ({where})" if where else ""
        if self.rational and self._h[0].is_zero():
            raise DegenerateConfigurationError(
                f"every weight of the rational surface{at} is 0: all its points are at infinity; give nonzero weights"
            )
        eu, ev = self._tangent_numerators
        if all(x.is_zero() for x in (*eu, *ev)):
            raise DegenerateConfigurationError(
                f"the surface{at} is a single point (F_u = F_v = 0 identically, e.g. all control points equal): it "
                "has no normal and no curvature; give a surface"
            )
        if all(x.is_zero() for x in self.normal_numerator):
            raise DegenerateConfigurationError(
                f"the surface{at} degenerates to a curve (its normal F_u x F_v is 0 identically): it has no "
                "curvature; give a surface whose control net spans two directions"
            )
        if self.rational and self.surface.field.is_rational:
            from symgeom.analysis.cells import find_zero

            hit = find_zero(self._h[0])
            if hit is not None:
                kind, (u, v) = hit
                what = {
                    "zero": f"vanishes at (u, v) = ({u}, {v})",
                    "sign change": f"changes sign (near (u, v) = ({u}, {v}))",
                    "undecided": f"cannot be certified nonzero near (u, v) = ({u}, {v})",
                }[kind]
                raise DegenerateConfigurationError(
                    f"the weight of the rational surface{at} {what}: the surface has a pole there (a point at "
                    "infinity); give weights without zeros on the domain, e.g. all positive"
                )

    # -- derivatives ----------------------------------------------------------------------------------------
    @cached_property
    def _h(self) -> list[BernsteinForm]:
        """Homogeneous parts (w, f_x, f_y, f_z) (w = 1 for polynomial surfaces)."""
        return homogeneous_parts(self.surface)

    def _d(self, parts: list[BernsteinForm], direction: int) -> list[BernsteinForm]:
        return [p.derivative(direction) for p in parts]

    @cached_property
    def _partials(self) -> dict[str, list[BernsteinForm]]:
        """Partial derivatives of the homogeneous parts (polynomial case: of the Cartesian parts)."""
        base = self._h if self.rational else self._h[1:]
        du, dv = self._d(base, 0), self._d(base, 1)
        return {"": base, "u": du, "v": dv, "uu": self._d(du, 0), "uv": self._d(du, 1), "vv": self._d(dv, 1)}

    # -- normal -------------------------------------------------------------------------------------------
    @cached_property
    def normal_numerator(self) -> list[BernsteinForm]:
        """N = F_u x F_v (polynomial) or w (f_u x f_v) + w_u (f_v x f) + w_v (f x f_u) (rational; n^ = N / w^3)."""
        P = self._partials
        if not self.rational:
            return cross(P["u"], P["v"])
        w, wu, wv = P[""][0], P["u"][0], P["v"][0]
        f, fu, fv = P[""][1:], P["u"][1:], P["v"][1:]
        c1, c2, c3 = cross(fu, fv), cross(fv, f), cross(f, fu)
        return [(w * x + wu * y + wv * z).reduce_degree() for x, y, z in zip(c1, c2, c3)]

    @cached_property
    def normal(self) -> BernsteinForm:
        """The unnormalized normal n^ = F_u x F_v (4.1): a polynomial vector surface, or N / w^3 (rational)."""
        N = self.normal_numerator
        return type(self.surface).stack(self._over(N, 3) if self.rational else N)

    def _over(self, xs: list[BernsteinForm], k: int) -> list[BernsteinForm]:
        """x / w^k for each x (rational surfaces)."""
        wk = self._h[0].power(k)
        return [quotient(x, wk) for x in xs]

    @cached_property
    def normal_norm_squared(self) -> BernsteinForm:
        """||N||^2 (polynomial; equal to |G| for polynomial surfaces, w^6 |G| for rational ones)."""
        return norm2(self.normal_numerator)

    # -- first fundamental form ------------------------------------------------------------------------------
    @cached_property
    def _tangent_numerators(self) -> tuple[list[BernsteinForm], list[BernsteinForm]]:
        """F_u, F_v (polynomial) or e_u = w f_u - w_u f, e_v = w f_v - w_v f (rational; F_i = e_i / w^2)."""
        P = self._partials
        if not self.rational:
            return P["u"], P["v"]
        w, wu, wv = P[""][0], P["u"][0], P["v"][0]
        f, fu, fv = P[""][1:], P["u"][1:], P["v"][1:]
        eu = [(w * a - wu * b).reduce_degree() for a, b in zip(fu, f)]
        ev = [(w * a - wv * b).reduce_degree() for a, b in zip(fv, f)]
        return eu, ev

    @cached_property
    def first_form_numerators(self) -> tuple[BernsteinForm, BernsteinForm, BernsteinForm]:
        """(g11, g12, g22) (polynomial) or their numerators g~_ij over w^4 (rational)."""
        a, b = self._tangent_numerators
        return dot(a, a), dot(a, b), dot(b, b)

    @cached_property
    def first_form(self) -> tuple[BernsteinForm, BernsteinForm, BernsteinForm]:
        """(g11, g12, g22) of (4.3) as scalar surfaces (rational for rational F)."""
        g = self.first_form_numerators
        return tuple(self._over(g, 4)) if self.rational else g  # type: ignore[return-value]

    @cached_property
    def det_G(self) -> BernsteinForm:
        """|G| = g11 g22 - g12^2 = ||n^||^2 (polynomial) or ||N||^2 / w^6 (rational)."""
        return self._over([self.normal_norm_squared], 6)[0] if self.rational else self.normal_norm_squared

    # -- second fundamental form -------------------------------------------------------------------------------
    @cached_property
    def second_form_numerators(self) -> tuple[BernsteinForm, BernsteinForm, BernsteinForm]:
        """(l^11, l^12, l^22) = det(F_u, F_v, F_ij) (polynomial) or D_ij = det[H, H_u, H_v, H_ij] (rational,
        l^_ij = D_ij / w^4; columns are weight points, weight first -- with the weight last, as in elber.md
        sec. 3.6, the row permutation flips the sign to -det)."""
        P = self._partials
        if not self.rational:
            a, b = P["u"], P["v"]
            return tuple(triple(a, b, P[k]) for k in ("uu", "uv", "vv"))  # type: ignore[return-value]
        rows = [[P[""][k], P["u"][k], P["v"][k]] for k in range(4)]
        cof = []
        for k in range(4):
            others = [rows[r] for r in range(4) if r != k]
            m = triple(*others)
            cof.append(m if (k + 3) % 2 == 0 else -m)
        return tuple(dot(P[key], cof).reduce_degree() for key in ("uu", "uv", "vv"))  # type: ignore[return-value]

    @cached_property
    def second_form(self) -> tuple[BernsteinForm, BernsteinForm, BernsteinForm]:
        """(l^11, l^12, l^22) = <n^, F_ij> as scalar surfaces (rational D_ij / w^4 for rational F)."""
        D = self.second_form_numerators
        return tuple(self._over(D, 4)) if self.rational else D  # type: ignore[return-value]

    @cached_property
    def gaussian_numerator(self) -> BernsteinForm:
        """The trichotomy sign polynomial: |L^| = l^11 l^22 - l^12^2 (polynomial F, (4.10)), or
        D11 D22 - D12^2 (rational F; |L^| = that / w^8)."""
        a, b, c = self.second_form_numerators
        return a * c - b * b

    @cached_property
    def det_L(self) -> BernsteinForm:
        """|L^| = l^11 l^22 - l^12^2 as a scalar surface (rational for rational F)."""
        return self._over([self.gaussian_numerator], 8)[0] if self.rational else self.gaussian_numerator

    @cached_property
    def gaussian_curvature(self) -> BernsteinForm:
        """K = |L^| / |G|^2 (4.8), an exact rational scalar surface (w^4 (D11 D22 - D12^2) / ||N||^4 if rational)."""
        G2 = self.normal_norm_squared.power(2)
        if not self.rational:
            return quotient(self.gaussian_numerator, G2)
        return quotient(self._h[0].power(4) * self.gaussian_numerator, G2)

    # -- mean curvature and the bounds of sec. 4.2.2 ---------------------------------------------------------
    @cached_property
    def mean_numerator(self) -> BernsteinForm:
        """b^ = g11 l^22 + l^11 g22 - 2 g12 l^12 (polynomial; H = b^ / (2 |G|^(3/2))), or
        B~ = g~11 D22 + D11 g~22 - 2 g~12 D12 (rational; b^ = B~ / w^8)."""
        g11, g12, g22 = self.first_form_numerators
        l11, l12, l22 = self.second_form_numerators
        return g11 * l22 + l11 * g22 - (g12 * l12).scale(2)

    def _bound(self, c: int) -> BernsteinForm:
        """(b^^2 - c |G| |L^|) / |G|^3 for c = 0 (psi), 4 (phi), 2 (xi)."""
        B2 = self.mean_numerator.power(2)
        G = self.normal_norm_squared
        G3 = G.power(3)
        if not self.rational:
            num = B2 if c == 0 else B2 - (G * self.gaussian_numerator).scale(c)
            return quotient(num, G3)
        w2 = self._h[0].power(2)
        num = B2 if c == 0 else B2 - (w2 * G * self.gaussian_numerator).scale(c)
        return quotient(w2 * num, G3)

    @cached_property
    def psi(self) -> BernsteinForm:
        """psi = (k1 + k2)^2 = (2H)^2 = b^^2 / |G|^3 (4.11): the curvature bound of convex and concave regions."""
        return self._bound(0)

    @cached_property
    def phi(self) -> BernsteinForm:
        """phi = (k1 - k2)^2 = (b^^2 - 4 |G| |L^|) / |G|^3 (4.12): the curvature bound of saddle regions."""
        return self._bound(4)

    @cached_property
    def xi(self) -> BernsteinForm:
        """xi = k1^2 + k2^2 = (b^^2 - 2 |G| |L^|) / |G|^3 (4.14, corrected): max|k| <= sqrt(xi) <= sqrt(2) max|k|."""
        return self._bound(2)

    @cached_property
    def mean_curvature_squared(self) -> BernsteinForm:
        """H^2 = psi / 4 (H itself is not rational: H = b^ / (2 |G|^(3/2)))."""
        return self.psi.scale(fmpq(1, 4))

    # -- views ------------------------------------------------------------------------------------------------
    def property(self, name: str) -> BernsteinForm:
        """A property surface by name (see :data:`PROPERTY_NAMES`)."""
        if name not in PROPERTY_NAMES:
            raise InputError(f"unknown property {name!r}; known: {', '.join(PROPERTY_NAMES)}")
        return getattr(self, PROPERTY_NAMES[name])


PROPERTY_NAMES = {
    "normal": "normal",
    "det_G": "det_G",
    "det_L": "det_L",
    "gaussian_numerator": "gaussian_numerator",
    "K": "gaussian_curvature",
    "mean_numerator": "mean_numerator",
    "H2": "mean_curvature_squared",
    "psi": "psi",
    "phi": "phi",
    "xi": "xi",
}


def analyze(surface: Any) -> SurfaceAnalysis:
    """A :class:`SurfaceAnalysis` of a Bezier surface (B-spline surfaces: :func:`.measures.bspline_property`)."""
    return SurfaceAnalysis(surface)


def gaussian_curvature_numerator(surface: BezierSurface) -> BernsteinForm:
    """The polynomial whose sign decides the trichotomy: |L^| (4.10), or D11 D22 - D12^2 for rational surfaces."""
    return SurfaceAnalysis(surface).gaussian_numerator


def gaussian_curvature(surface: BezierSurface) -> BernsteinForm:
    """K = |L^| / |G|^2 (4.8) as an exact rational scalar surface."""
    return SurfaceAnalysis(surface).gaussian_curvature


def curvature_bounds(surface: BezierSurface) -> dict[str, BernsteinForm]:
    """The bound surfaces psi, phi, xi of sec. 4.2.2 (each a rational scalar surface)."""
    A = SurfaceAnalysis(surface)
    return {"psi": A.psi, "phi": A.phi, "xi": A.xi}


__all__ = [
    "PROPERTY_NAMES",
    "SurfaceAnalysis",
    "analyze",
    "curvature_bounds",
    "gaussian_curvature",
    "gaussian_curvature_numerator",
]
