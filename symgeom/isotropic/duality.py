"""Duality between rational surfaces of R^3_{++0} and PN surfaces of R^3 (Dahl 2014, sec. 1.2, eq. (1.9)-(1.10)).

**Point -> oriented plane** (the convention that (1.10) forces, dahl_isotropic.md sec. 1.4, re-derived in
``dahl2014.eq1.10.convention``): the point (x, y, z) is the oriented plane ``n . X = h`` of R^3 with

    n = (-2x, -2y, 1 - x^2 - y^2) / (1 + x^2 + y^2),        h = 2z / (1 + x^2 + y^2),

homogeneously ``c . (W, X_1, X_2, X_3) = 0`` with c(F) = (-2 F_0 F_3, -2 F_0 F_1, -2 F_0 F_2, F_0^2 - F_1^2 -
F_2^2) for F = (F_0, F_1, F_2, F_3). The inverse is (x, y, z) = (-n_1, -n_2, h) / (1 + n_3); the plane with
normal -e_3 through the origin (omega) is the point at infinity.

**The dual surface** of F(s, t) is the envelope of the planes c(F(s, t)): the point common to c, c_s and c_t.
The thesis writes it with the mixed products (1.9) ``TF_ijk = (d_s F_ijk x d_t F_ijk) . F_ijk`` as (1.10)

    F~ = (TF_023, -TF_013, 0) / TF_012 + 2 F_0 TF_123 / (F_0^2 + F_1^2 + F_2^2) / TF_012 * (-F_1, -F_2, F_0).

Its tangent plane is c(F): the unit normal is rational, c_{123} / (F_0^2 + F_1^2 + F_2^2), because
|(-2F_0F_1, -2F_0F_2, F_0^2 - F_1^2 - F_2^2)| = F_0^2 + F_1^2 + F_2^2 -- the dual is a PN surface and its
offsets are rational. Degrees: TF_ijk has bidegree at most (3m - 2, 3n - 2) (the coefficient of s^{3m-1} is
det[a, m a, a'] = 0), so the dual has bidegree at most (5m - 2, 5n - 2), not the printed (5m - 1, 5n - 1)
(erratum ``dahl2014.sec1.2.bidegree``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from flint import fmpq_mpoly
from flint.utils.flint_exceptions import DomainError

from symgeom.bezier import BezierSurface
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, VerificationError
from symgeom.exact.field import Scalar, exact, shrink
from symgeom.isotropic.polymap import PolyVector, det3, field_with, poly_of
from symgeom.laguerre.surfaces import OrientedPlane

# ------------------------------------------------------------------------------------------------------------
# points and planes
# ------------------------------------------------------------------------------------------------------------


def plane_of_point(p: Sequence[Any]) -> OrientedPlane:
    """The oriented plane of R^3 dual to the point p of R^3_{++0} (sec. 1.2, the convention of (1.10))."""
    x, y, z = (exact(v) for v in p)
    d = 1 + x * x + y * y
    n = (shrink(-2 * x / d), shrink(-2 * y / d), shrink((1 - x * x - y * y) / d))
    return OrientedPlane(n, shrink(2 * z / d))


def point_of_plane(plane: OrientedPlane) -> tuple[Scalar, Scalar, Scalar]:
    """The point of R^3_{++0} dual to an oriented plane (the inverse of :func:`plane_of_point`)."""
    n, h = plane.normal, plane.h
    d = 1 + n[2]
    if d == 0:
        raise DegenerateConfigurationError(
            "the oriented plane with unit normal (0, 0, -1) through the origin (omega) is dual to the point at "
            "infinity of R^3_{++0}; a plane with normal (0, 0, -1) and offset h != 0 has no dual point"
        )
    return (shrink(-n[0] / d), shrink(-n[1] / d), shrink(h / d))


def weight(F: PolyVector) -> fmpq_mpoly:
    """D = F_0^2 + F_1^2 + F_2^2: the unit normal of the plane c(F) is c_123 / D."""
    return sum((F.mul(x, x) for x in F.coords[1:3]), F.mul(F.coords[0], F.coords[0]))


def plane_coefficients(F: PolyVector) -> PolyVector:
    """c(F) = (-2 F_0 F_3, -2 F_0 F_1, -2 F_0 F_2, F_0^2 - F_1^2 - F_2^2): the homogeneous plane of each point."""
    if len(F) != 4:
        raise InputError("an isotropic surface has four homogeneous coordinates (F_0, F_1, F_2, F_3)")
    F0, F1, F2, F3 = F.coords
    m = F.mul
    return F.like([-2 * m(F0, F3), -2 * m(F0, F1), -2 * m(F0, F2), m(F0, F0) - m(F1, F1) - m(F2, F2)])


# ------------------------------------------------------------------------------------------------------------
# (1.9)-(1.10)
# ------------------------------------------------------------------------------------------------------------


def mixed_product(F: PolyVector, ijk: tuple[int, int, int], variables: Sequence[str] | None = None) -> fmpq_mpoly:
    """TF_ijk = (d_s F_ijk x d_t F_ijk) . F_ijk = det[F_ijk, d_s F_ijk, d_t F_ijk] (eq. (1.9))."""
    s, t = variables or F.variables
    Fs, Ft = F.derivative(s), F.derivative(t)
    i, j, k = ijk
    return det3([[G[i], G[j], G[k]] for G in (F, Fs, Ft)], F)


def dual_formula_110(F: PolyVector) -> PolyVector:
    """The dual by (1.10) as printed, in homogeneous form, not yet reduced:
    (N TF_012, N TF_023 - 2 F_0 F_1 TF_123, -N TF_013 - 2 F_0 F_2 TF_123, 2 F_0^2 TF_123), N = F_0^2+F_1^2+F_2^2."""
    F0, F1, F2, _ = F.coords
    m = F.mul
    T012, T013, T023, T123 = (mixed_product(F, ijk) for ijk in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)))
    N = weight(F)
    coords = [m(N, T012), m(N, T023) - 2 * m(m(F0, F1), T123), -m(N, T013) - 2 * m(m(F0, F2), T123)]
    return F.like([*coords, 2 * m(m(F0, F0), T123)])


def meet_of_planes(c: PolyVector, cs: PolyVector, ct: PolyVector) -> PolyVector:
    """The point common to three planes of P^3 (homogeneous (W, X_1, X_2, X_3)): the signed 3x3 minors."""
    rows = [c.coords, cs.coords, ct.coords]

    def minor(skip: int) -> fmpq_mpoly:
        cols = [j for j in range(4) if j != skip]
        return det3([[r[j] for j in cols] for r in rows], c)

    return c.like([minor(0), -minor(1), minor(2), -minor(3)])


def tangent_plane(G: PolyVector) -> PolyVector:
    """The tangent plane (pi_0, pi_1, pi_2, pi_3) of a homogeneous surface G = (W, X_1, X_2, X_3): the plane
    through G, G_s, G_t. (pi_1, pi_2, pi_3) is a normal vector; d_s(G/W) x d_t(G/W) = -(pi_1, pi_2, pi_3)/W^3."""
    s, t = G.variables
    return meet_of_planes(G, G.derivative(s), G.derivative(t))


@dataclass
class DualSurface:
    """The dual F~ of an isotropic surface F, with its PN data.

    ``surface``: F~ as a primitive homogeneous vector (W, X_1, X_2, X_3); ``normal``: the unit normal as
    (D, n_1 D, n_2 D, n_3 D) with D = F_0^2 + F_1^2 + F_2^2 (n D = the plane coefficients c_123 of F)."""

    source: PolyVector
    surface: PolyVector
    normal: PolyVector
    raw_bidegree: tuple[int, int]

    @property
    def bidegree(self) -> tuple[int, int]:
        return self.surface.bidegree()  # type: ignore[return-value]

    @property
    def source_bidegree(self) -> tuple[int, int]:
        return self.source.bidegree()  # type: ignore[return-value]

    @property
    def bound(self) -> tuple[int, int]:
        """The sharp generic bound (5m - 2, 5n - 2) (the printed bound is (5m - 1, 5n - 1))."""
        m, n = self.source_bidegree
        return (max(5 * m - 2, 0), max(5 * n - 2, 0))

    def to_bezier(self):
        return self.surface.to_bezier()

    def point(self, s: Any, t: Any) -> tuple[Scalar, ...]:
        return self.surface.point(s, t)

    def unit_normal(self, s: Any, t: Any) -> tuple[Scalar, ...]:
        return self.normal.point(s, t)

    def offset(self, distance: Any = "d") -> PolyVector:
        """The offset surface F~ + d n (homogeneous; ``distance`` may be a symbol such as ``"d"``): rational,
        because n is. Equals the dual of F + (d/2)(F_0^2 + F_1^2 + F_2^2)/F_0^2 e_3, i.e. of F lifted by the
        i-M sphere z = (d/2)(1 + x^2 + y^2) (checked in ``dahl2014.sec1.2.offsets``)."""
        return offset_surface(self.surface, self.normal, distance)

    def certificate(self) -> PNCertificate:
        return pn_certificate(self.source, self.surface)


def _as_isotropic(F: Any, variables: Sequence[str] = ("s", "t")) -> PolyVector:
    if isinstance(F, PolyVector):
        return F
    if isinstance(F, BezierSurface):
        return PolyVector.from_bezier(F, variables)
    if isinstance(F, (list, tuple)) and len(F) == 3:
        return PolyVector.from_functions(F, variables)
    raise InputError("an isotropic surface is a PolyVector, a BezierSurface or three rational functions of (s, t)")


def dual_surface(F: Any, variables: Sequence[str] = ("s", "t"), check: bool = True) -> DualSurface:
    """The dual PN surface in R^3 of a rational surface F of R^3_{++0} (eq. (1.10)).

    Computed by (1.10) in homogeneous form (:func:`dual_formula_110`), made primitive; it equals the meet of
    the planes c, c_s, c_t (``dahl2014.eq1.10``).
    Raises :class:`DegenerateConfigurationError` when TF_012 = 0 identically (the top view of F is a curve: F is
    a vertical cylinder, or not a surface) or when the dual is not a surface (e.g. a cone with its vertex at
    the origin, whose dual is a circle). With ``check`` the PN certificate is verified exactly.

    >>> d = dual_surface(["s", "t", "s*t"])
    >>> d.bidegree, d.bound, d.certificate().passed
    ((3, 3), (3, 3), True)
    """
    Fv = _as_isotropic(F, variables)
    if len(Fv.variables) != 2 or len(Fv) != 4:
        raise InputError("the dual needs a surface: four homogeneous coordinates in two variables")
    if Fv.is_zero():
        raise InputError("the zero vector is not a surface")
    if Fv.coords[0].is_zero():
        raise InputError("the weight F_0 is identically zero: the surface lies at infinity")
    if mixed_product(Fv, (0, 1, 2)).is_zero():
        raise DegenerateConfigurationError(
            "TF_012 = 0 identically: the top view of the surface is a curve (a vertical cylinder or no surface), "
            "so its tangent planes are vertical and the dual (1.10) is undefined"
        )
    c = plane_coefficients(Fv)
    raw = dual_formula_110(Fv)
    if raw.coords[0].is_zero():
        raise DegenerateConfigurationError("the dual lies at infinity (every tangent plane is vertical)")
    G = raw.primitive()
    normal = Fv.like([weight(Fv), c.coords[1], c.coords[2], c.coords[3]])
    out = DualSurface(Fv, G, normal, raw.bidegree())  # type: ignore[arg-type]
    if tangent_plane(G).is_zero():
        raise DegenerateConfigurationError(
            "the dual is not a surface (its tangent planes all pass through a curve): e.g. a cone of R^3_{++0} "
            "with its vertex at the origin is dual to a circle in X_3 = 0"
        )
    if check:
        pn_certificate(Fv, G).require()
    return out


# ------------------------------------------------------------------------------------------------------------
# PN certificate and offsets
# ------------------------------------------------------------------------------------------------------------


@dataclass
class PNCertificate:
    """Exact evidence that a dual surface is PN: its tangent plane is c(F), and the squared norm of its normal
    (pi_1, pi_2, pi_3) is the square of the polynomial ``norm``."""

    envelope: bool
    tangent_plane_is_c: bool
    normal: tuple[fmpq_mpoly, fmpq_mpoly, fmpq_mpoly]
    norm_squared: fmpq_mpoly
    norm: fmpq_mpoly | None
    vector: PolyVector

    @property
    def passed(self) -> bool:
        return self.envelope and self.tangent_plane_is_c and self.norm is not None

    def require(self) -> None:
        if not self.envelope:
            raise VerificationError("the dual is not on the envelope: c . F~, c_s . F~ or c_t . F~ is not 0")
        if not self.tangent_plane_is_c:
            raise VerificationError("the tangent plane of the dual is not the plane of the isotropic point")
        if self.norm is None:
            raise VerificationError("the squared norm of the normal is not a square")

    def to_json(self) -> dict:
        return {
            "envelope": self.envelope,
            "tangent_plane_is_dual_of_point": self.tangent_plane_is_c,
            "normal": [str(self.vector.element(p)) for p in self.normal],
            "normal_norm_squared": str(self.vector.element(self.norm_squared)),
            "normal_norm": str(self.vector.element(self.norm)) if self.norm is not None else None,
            "identity": "normal_1^2 + normal_2^2 + normal_3^2 = normal_norm^2 (exact polynomial identity)",
            "passed": self.passed,
        }


def pn_certificate(F: PolyVector, G: PolyVector) -> PNCertificate:
    """Check exactly that G is the dual of F and is PN: c(F) . G = c_s . G = c_t . G = 0, the tangent plane of
    G is proportional to c(F), and |pi_123|^2 = (pi_123 . c_123 / D)^2 with D = F_0^2 + F_1^2 + F_2^2."""
    s, t = F.variables
    c = plane_coefficients(F)
    Gv = G.embed(F.field)
    dot = lambda a, b: Gv.reduce(sum((Gv.mul(x, y) for x, y in zip(a, b)), Gv.field.ctx.constant(0)))  # noqa: E731
    env = all(dot(v.coords, Gv.coords).is_zero() for v in (c, c.derivative(s), c.derivative(t)))
    pi = tangent_plane(Gv)
    tp = all(Gv.reduce(pi[i] * c[j] - pi[j] * c[i]).is_zero() for i in range(4) for j in range(i + 1, 4))
    n = (pi[1], pi[2], pi[3])
    nsq = dot(n, n)
    D = weight(F)
    proj = dot(n, c.coords[1:])
    norm = None
    if not D.is_zero():
        if not Gv.field.nrad:
            q, r = divmod(proj, D)
            if r.is_zero() and Gv.reduce(q * q - nsq).is_zero():
                norm = q
        else:  # exact division in the field (radicals reduce modulo rho^2 - d)
            num, den = poly_of(shrink(Gv.element(proj) / Gv.element(D)), Gv.field)
            if den.is_constant():
                q = num / den.leading_coefficient()
                if Gv.reduce(q * q - nsq).is_zero():
                    norm = q
    return PNCertificate(env, tp, n, nsq, norm, Gv)


def normal_norm(G: PolyVector) -> tuple[PolyVector, fmpq_mpoly]:
    """The tangent plane of a surface of R^3 and the polynomial square root of |pi_123|^2; raises
    :class:`NotRationalError` if the surface is not PN (the squared norm is not a perfect square)."""
    pi = tangent_plane(G)
    if pi.is_zero():
        raise DegenerateConfigurationError("the surface is degenerate (its tangent planes are undefined)")
    nsq = G.reduce(sum((G.mul(pi[i], pi[i]) for i in (1, 2, 3)), G.field.ctx.constant(0)))
    try:
        S = nsq.sqrt()
    except DomainError:
        if G.field.nrad:
            raise FieldError(
                "the squared norm of the normal is not a literal square over a field with radicals; the PN test "
                "is only implemented without radicals"
            ) from None
        raise NotRationalError(
            "not a PN surface: the squared norm of its normal is not the square of a polynomial, so the unit "
            "normal is not rational and the surface has no isotropic dual"
        ) from None
    if not G.reduce(S * S - nsq).is_zero():  # pragma: no cover - flint's sqrt is exact
        raise VerificationError("square root check failed")
    return pi, S


def isotropic_surface(G: Any, orientation: int = 1, variables: Sequence[str] = ("s", "t")) -> PolyVector:
    """The surface of R^3_{++0} dual to a PN surface G of R^3 (the inverse of :func:`dual_surface`).

    With the tangent plane pi of G and S = +-sqrt(pi_1^2 + pi_2^2 + pi_3^2) (``orientation`` = +1 takes FLINT's
    square root, -1 its negative) the unit normal is n = pi_123 / S and h = -pi_0 / S, so the point is
    (-n_1, -n_2, h) / (1 + n_3) = (S + pi_3, -pi_1, -pi_2, -pi_0) homogeneously. For G = dual_surface(F).surface
    use :func:`undual` to pick the orientation of F."""
    if orientation not in (1, -1):
        raise InputError("orientation is +1 or -1")
    Gv = _as_isotropic(G, variables)
    pi, S = normal_norm(Gv)
    if orientation < 0:
        S = -S
    out = Gv.like([S + pi[3], -pi[1], -pi[2], -pi[0]])
    if out.coords[0].is_zero():
        raise DegenerateConfigurationError("every tangent plane has normal -e_3: the dual point is at infinity")
    return out.primitive()


def undual(d: DualSurface) -> PolyVector:
    """The isotropic surface of a dual, with the orientation of its stored unit normal (the round trip of
    :func:`dual_surface`): proportional to the original F."""
    G = d.surface
    pi = tangent_plane(G)
    c = d.normal  # (D, c1, c2, c3)
    # S with pi_123 = (S / D) c_123: S = pi_k D / c_k for a nonzero c_k
    k = next(i for i in (3, 1, 2) if not c.coords[i].is_zero())
    q, r = divmod(G.mul(pi[k], c.coords[0]), c.coords[k])
    if not r.is_zero():
        raise VerificationError("the stored normal is not parallel to the tangent plane")
    return G.like([q + pi[3], -pi[1], -pi[2], -pi[0]]).primitive()


def offset_surface(G: PolyVector, normal: PolyVector, distance: Any = "d") -> PolyVector:
    """G + d n for a homogeneous surface G = (W, X) and a homogeneous unit normal (D, n D): (W D, X D + d W n D)."""
    d = exact(distance)
    F = field_with(G.variables, d).join(G.field).join(normal.field)
    Gv, Nv = G.embed(F), normal.embed(F)
    dn, dd = poly_of(d, F)
    W, D = Gv.coords[0], Nv.coords[0]
    out = [Gv.mul(Gv.mul(W, D), dd)]
    for i in (1, 2, 3):
        out.append(Gv.mul(Gv.mul(Gv.coords[i], D), dd) + Gv.mul(Gv.mul(dn, W), Nv.coords[i]))
    return PolyVector(F, G.variables, out).primitive()


def bidegree_bound(m: int, n: int) -> dict[str, tuple[int, int]]:
    """The printed bound (5m - 1, 5n - 1) and the sharp generic bound (5m - 2, 5n - 2) of the dual's bidegree."""
    return {"printed": (5 * m - 1, 5 * n - 1), "sharp": (5 * m - 2, 5 * n - 2)}


__all__ = [
    "DualSurface",
    "PNCertificate",
    "bidegree_bound",
    "dual_formula_110",
    "dual_surface",
    "isotropic_surface",
    "meet_of_planes",
    "mixed_product",
    "normal_norm",
    "offset_surface",
    "plane_coefficients",
    "plane_of_point",
    "pn_certificate",
    "point_of_plane",
    "tangent_plane",
    "undual",
    "weight",
]
