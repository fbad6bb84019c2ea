"""G1 and G2 joins: of curves in R^{3,1} (Dahl 2014, sec. 3.3.1-3.3.2, Thms 3.11, 3.15), of Bezier curves
(Cor. 3.19), of a canal surface with its end sphere (Thm 3.17, Rem. 3.18), and of two rational patches along a
common boundary (a check that uses no canal theory).

Curves join G1 where their tangent lines coincide, G2 if moreover t_m, n_m and kappa_m do (Dahl's definition):
decided exactly with the curvature vector K_f = kappa_m n_m, rational and invariant under reparametrization, so
G2 <=> G1 and K_f = K_g. Patches A, B: the boundary parametrizations are matched by a Moebius map (from three exact
point correspondences, then checked as an identity), and along the whole boundary, identically: A = B o phi (G0),
m_A x m_B = 0 with m = F_t x F_u (G1), W_mA |m_B|^2 = (m_A . m_B) W_mB with the Weingarten tensors of
:mod:`symgeom.canal_geometry.shape` (G2: same principal curvatures and directions, without square roots).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq

from symgeom.canal_geometry.functions import value
from symgeom.canal_geometry.shape import Jet, surface_jet, weingarten
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import Field, FieldElement, exact, field_of, shrink
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import cross, sub
from symgeom.exact.vectors import dot3 as dot
from symgeom.isotropic.linalg import nullspace, rank
from symgeom.laguerre.curves import SphereCurve, value_at

# -- curves in R^{3,1} ---------------------------------------------------------------------------------------


@dataclass
class CurveJoin:
    """Result of a curve join test: ``g0`` (same sphere), ``g1`` (same tangent line), ``g2`` (same t_m, n_m,
    kappa_m), and the exact data compared."""

    g0: bool
    g1: bool
    g2: bool
    details: dict = field(default_factory=dict)


def curve_join(f: SphereCurve, tf: Any, g: SphereCurve, tg: Any) -> CurveJoin:
    """G0/G1/G2 of the curves f at ``tf`` and g at ``tg`` (sec. 3.3.2), exactly. The tangents must be space-like
    (Rem. 3.12) for t_m to exist.

    >>> j = curve_join(SphereCurve(["t", "0", "0"], "1"), 1, SphereCurve(["1 + t", "t**2", "0"], "1"), 0)
    >>> j.g0, j.g1, j.g2                 # a line and a parabola tangent to it: G1, not G2
    (True, True, False)
    """
    pf, pg = f.at(tf), g.at(tg)
    g0 = all(shrink(a - b) == 0 for a, b in zip(pf, pg))
    df, dg = f._at(f.d1, tf), g._at(g.d1, tg)
    if all(x == 0 for x in df) or all(x == 0 for x in dg):
        raise DegenerateConfigurationError(
            "f' = 0 at the join (a double control point): the tangent line is only a limit; use end_sphere_contact "
            "or the surface-level check"
        )
    g1 = g0 and rank([df, dg]) <= 1  # parallel tangents
    Kf = f._at(f.curvature_vector, tf) if g1 else None
    Kg = g._at(g.curvature_vector, tg) if g1 else None
    g2 = bool(g1 and all(shrink(a - b) == 0 for a, b in zip(Kf, Kg)))
    return CurveJoin(g0, g1, g2, {"f": pf, "g": pg, "f'": df, "g'": dg, "K_f": Kf, "K_g": Kg})


@dataclass
class LambdaJoin:
    """Lemma 3.14 at a join: equal Lambda_1 (as Lambda_1^2 > 0), Lambda_2, Frenet frame (t, n) and tangent cone
    (rho = r'/nu, signed); ``g2``: all of them (with the thesis's standing assumption of equal frames, Rem. 3.9)."""

    lambda1: bool
    lambda2: bool
    frame: bool
    tangent_cone: bool
    g2: bool


def lambda_join(f: SphereCurve, tf: Any, g: SphereCurve, tg: Any) -> LambdaJoin:
    """Lemma 3.14 / (3.29)-(3.30), exactly: compare Lambda_1^2, Lambda_2 (corrected (3.25)), the Frenet frames and
    rho = r'/nu of the spines of f at ``tf`` and g at ``tg`` (both spines need a Frenet frame there)."""
    l1 = f.value("lambda1_squared", tf) == g.value("lambda1_squared", tg)
    l2 = f.value("lambda2", tf) == g.value("lambda2", tg)
    ff, fg = f.frenet_frame(tf), g.frenet_frame(tg)
    frame = list(ff.tangent) == list(fg.tangent) and list(ff.normal) == list(fg.normal)
    rf = shrink(f._at(f.d1, tf)[3] / ff.nu)
    rg = shrink(g._at(g.d1, tg)[3] / fg.nu)
    cone = shrink(rf - rg) == 0
    return LambdaJoin(l1, l2, frame, cone, l1 and l2 and frame and cone)


# -- Bezier joins (Cor. 3.19) and end spheres (Thm 3.17, Rem. 3.18) ------------------------------------------


@dataclass
class BezierJoinConditions:
    """Cor. 3.19 for f = {.., p_-1, p_0} and g = {p_0, p_1, ..}: ``collinear`` (p_-1, p_0, p_1, the nearest control
    points distinct from p_0), ``coplanar`` (p_-2 .. p_2 in a 2-plane through p_0), ``double`` (p_0 doubled in both,
    the dossier's reading, sec. 2.3.4); the surface-level consequence is :func:`surface_join`."""

    collinear: bool
    coplanar: bool
    double: bool


def bezier_join_conditions(
    f_points: Sequence[Sequence[Any]], g_points: Sequence[Sequence[Any]]
) -> BezierJoinConditions:
    """Cor. 3.19's conditions on the control points (4-vectors (x, y, z; r)) of two polynomial Bezier curves with
    f's last point = g's first point."""
    F = [[exact(x) for x in p] for p in f_points]
    G = [[exact(x) for x in p] for p in g_points]
    if F[-1] != G[0]:
        raise InputError("the curves do not share the join control point p_0")
    p0 = F[-1]
    dF = [[shrink(a - b) for a, b in zip(p, p0)] for p in F[:-1]]
    dG = [[shrink(a - b) for a, b in zip(p, p0)] for p in G[1:]]
    double = len(F) >= 2 and len(G) >= 2 and F[-2] == p0 and G[1] == p0
    lf = [v for v in reversed(dF) if any(x != 0 for x in v)]
    lg = [v for v in dG if any(x != 0 for x in v)]
    collinear = bool(lf and lg) and rank([lf[0], lg[0]]) <= 1
    coplanar = rank(lf[:2] + lg[:2]) <= 2
    return BezierJoinConditions(collinear, coplanar, double)


@dataclass
class EndSphereContact:
    """Thm 3.17 at an end of a curve of spheres: ``light_like`` (f' != 0, ||f'|| = 0: the surface closes to a
    point), ``spine_stationary`` (|s'| = 0, e.g. a double control point, Rem. 3.18), ``predicted_g2`` (either), and
    the limiting tangent ``limit_direction`` when f' = 0 (the first nonzero derivative)."""

    light_like: bool
    spine_stationary: bool
    predicted_g2: bool
    limit_direction: list | None


def end_sphere_contact(f: SphereCurve, t_end: Any) -> EndSphereContact:
    """The hypotheses of Thm 3.17 at ``t_end`` (exact); with f'(t_end) = 0 the limiting tangent direction is the
    first nonzero derivative (Rem. 3.18: p_2 - p_0 for p_0 = p_1)."""
    a = f.speed_squared_at(t_end)
    d1 = f._at(f.d1, t_end)
    ss = value_at(f.nu_squared, f.var, exact(t_end))
    limit = None
    if all(x == 0 for x in d1):
        d2 = f._at(f.d2, t_end)
        limit = d2 if any(x != 0 for x in d2) else f._at(f.d3, t_end)
    light = a == 0 and limit is None  # f' != 0 but light-like (f' = 0 is the stationary case)
    return EndSphereContact(light, ss == 0, a == 0 or ss == 0, limit)


# -- surface-level join check --------------------------------------------------------------------------------


@dataclass
class SurfaceJoin:
    """Exact comparison of two patches along a common boundary, identities along all of it: ``g0`` (same points, B's
    parameter = (a x + b)/(c x + d) of A's, ``mobius`` = (a, b, c, d)), ``g1`` (tangent planes), ``g2`` (principal
    curvatures and directions); ``samples``: (A's parameter, kappas of A, of B) as floats, for display."""

    g0: bool
    g1: bool
    g2: bool
    mobius: tuple | None
    samples: list = field(default_factory=list)
    message: str = ""

    @property
    def level(self) -> str:
        return "G2" if self.g2 else "G1" if self.g1 else "G0" if self.g0 else "none"


def _boundary_name(side: tuple[str, Any]) -> tuple[str, str, Any]:
    name, val = side
    if name not in ("t", "u"):
        raise InputError("a boundary is ('t', value) or ('u', value): the fixed parameter and its value")
    return name, ("u" if name == "t" else "t"), exact(val)


def _common_factor_free(J: Jet) -> list:
    """m divided by the gcd of its numerators (any rational multiple of m gives the same test)."""
    m = J.normal
    nums = [shrink(x) for x in m]
    if not any(isinstance(x, FieldElement) for x in nums):
        return m
    Fd = field_of(*nums)
    polys = [Fd(x) for x in nums]
    g = None
    for p in polys:
        if p == 0:
            continue
        n = p.num if isinstance(p, FieldElement) else None
        if n is None:
            return m
        g = n if g is None else g.gcd(n)
    if g is None or g.is_constant():
        return m
    ge = Fd.from_polynomials(g, Fd.ctx.constant(1))
    return [shrink(x / ge) for x in polys]


class _BoundaryGeometry:
    """m and W_m of a patch along one boundary, as rational functions of the free parameter."""

    def __init__(self, surface: Any, side: tuple[str, Any]):
        fixed, free, val = _boundary_name(side)
        self.free = free
        J = surface_jet(surface)
        R = J.restrict({fixed: val})
        if shrink(R.normal_squared) != 0:
            self.F = R.F
            self.m = R.normal
            self.W = R.weingarten_m
            return
        # singular parametrization on the boundary (e.g. f' = 0 there): scale m and take the limit
        mt = _common_factor_free(J)
        self.F = R.F
        try:
            self.m = [value(x, {fixed: val}) for x in mt]
            W = weingarten(J, mt)
            self.W = [[value(x, {fixed: val}) for x in row] for row in W]
        except ZeroDivisionError:
            raise DegenerateConfigurationError(
                f"the patch has no tangent plane along {fixed} = {val} (singular boundary)"
            ) from None
        if all(shrink(x) == 0 for x in self.m):
            raise DegenerateConfigurationError(f"the patch has no tangent plane along {fixed} = {val}")


def _num_den(x: Any, name: str):
    """Numerator and denominator of a rational function of ``name`` as UPolys (coefficients may have radicals)."""
    x = shrink(x)
    if not isinstance(x, FieldElement):
        return UPoly([x], name), UPoly([1], name)
    F = x.field
    if set(F.params) - {name}:
        raise InputError("boundary matching needs rational functions of the boundary parameter alone")
    one = F.ctx.constant(1)
    return (
        UPoly.from_element(F.from_polynomials(x.num, one), name),
        UPoly.from_element(F.from_polynomials(x.den, one), name),
    )


def _preimage(funcs: Sequence[Any], name: str, point: Sequence[Any]):
    """The parameter y of the boundary funcs(y) = point (exact), or None if the point is not on it. The gcd of the
    numerators of funcs - point must be linear (a proper parametrization), or have a unique root in [0, 1]."""
    g = None
    for x, p in zip(funcs, point):
        num, den = _num_den(x, name)
        q = num - den.scale(p)
        if q.is_zero():
            continue
        g = q if g is None else g.gcd(q)
    if g is None or g.degree() < 1:
        return None
    if g.degree() == 1:
        return shrink(-g[0] / g[1])
    try:
        roots = [r for r, _ in g.to_fmpq_poly().roots()]
    except Exception:
        return None
    inside = [r for r in roots if 0 <= r <= 1]
    cands = inside or roots
    return cands[0] if len(cands) == 1 else None


def _nullvector(rows: list[list[Any]]) -> list:
    """The nonzero solution (free entry 1) of the homogeneous 3 x 4 system ``rows``, exactly."""
    basis = nullspace(rows, 4)
    if len(basis) != 1:
        raise DegenerateConfigurationError("the boundary correspondence is not a Moebius map")
    return basis[0]


def _mobius_from(xs: Sequence[Any], ys: Sequence[Any]) -> tuple:
    # y (c x + d) = a x + b, unknowns (a, b, c, d)
    v = _nullvector([[x, 1, shrink(-y * x), shrink(-y)] for x, y in zip(xs, ys)])
    if shrink(v[0] * v[3] - v[1] * v[2]) == 0:
        raise DegenerateConfigurationError("the boundary correspondence is degenerate (not a Moebius map)")
    return tuple(v)


def surface_join(A: Any, side_a: tuple[str, Any], B: Any, side_b: tuple[str, Any]) -> SurfaceJoin:
    """Compare the rational patches A and B along their boundaries ``side_a`` = ('t' | 'u', value) and
    ``side_b``, exactly (see the module docstring)."""
    ga = _BoundaryGeometry(A, side_a)
    gb = _BoundaryGeometry(B, side_b)
    xs = [fmpq(1, 3), fmpq(1, 2), fmpq(3, 5)]
    ys = []
    for x in xs:
        pa = [value(c, {ga.free: x}) for c in ga.F]
        y = _preimage(gb.F, gb.free, pa)
        if y is None:
            return SurfaceJoin(False, False, False, None, message=f"A's boundary point at {x} is not on B's boundary")
        ys.append(y)
    mob = _mobius_from(xs, ys)
    Fx = Field.get((ga.free,))
    xvar = Fx.param(ga.free)
    a, b, c, d = mob
    phi = shrink((a * xvar + b) / (c * xvar + d))

    def pull(v):
        return value(v, {gb.free: phi}) if gb.free != ga.free else _subs_same(v, gb.free, phi)

    FB = [pull(v) for v in gb.F]
    g0 = all(shrink(p - q) == 0 for p, q in zip(ga.F, FB))
    if not g0:
        return SurfaceJoin(False, False, False, mob, message="the boundaries differ")
    mB = [pull(v) for v in gb.m]
    g1 = all(shrink(v) == 0 for v in cross(ga.m, mB))
    if not g1:
        return SurfaceJoin(True, False, False, mob, message="the tangent planes differ along the boundary")
    WB = [[pull(v) for v in row] for row in gb.W]
    nb2 = dot(mB, mB)
    ab = dot(ga.m, mB)
    g2 = all(shrink(ga.W[i][j] * nb2 - ab * WB[i][j]) == 0 for i in range(3) for j in range(3))
    samples = _samples(ga, ga.m, ga.W, mB, WB)
    return SurfaceJoin(True, True, g2, mob, samples, "" if g2 else "the curvatures differ along the boundary")


def _subs_same(v: Any, name: str, phi: Any):
    if not isinstance(v, FieldElement) or name not in v.field.params:
        return v
    return shrink(v.subs({name: phi}))


def _principal_float(m, W, x, name) -> tuple[float, float]:
    import numpy as np

    mv = np.array([float(value(c, {name: x})) for c in m])
    Wv = np.array([[float(value(c, {name: x})) for c in row] for row in W])
    ev = sorted(np.linalg.eigvalsh(Wv / np.linalg.norm(mv)), key=abs)  # one eigenvalue ~ 0 (the normal direction)
    k = sorted(ev[1:])
    return float(k[0]), float(k[1])


def _samples(ga, mA, WA, mB, WB) -> list:
    out = []
    for x in (fmpq(1, 4), fmpq(1, 2), fmpq(3, 4)):
        try:
            ka = _principal_float(mA, WA, x, ga.free)
            kb = _principal_float(mB, WB, x, ga.free)
            # orient B like A
            s = float(value(dot(mA, mB), {ga.free: x}))
            if s < 0:
                kb = tuple(sorted((-kb[0], -kb[1])))
            out.append((x, ka, kb))
        except (ZeroDivisionError, ValueError):
            continue
    return out


def sphere_contact_along(A: Any, side_a: tuple[str, Any], centre: Sequence[Any], radius: Any) -> SurfaceJoin:
    """G0/G1/G2 of the patch A with the sphere (centre, |radius|) along A's boundary ``side_a``: the boundary lies
    on the sphere, the tangent planes agree, and the Weingarten tensor is that of the sphere (Thm 3.17)."""
    ga = _BoundaryGeometry(A, side_a)
    rho2 = shrink(exact(radius) ** 2)
    ms = sub(ga.F, [exact(x) for x in centre])
    g0 = shrink(dot(ms, ms) - rho2) == 0
    if not g0:
        return SurfaceJoin(False, False, False, None, message="the boundary is not on the sphere")
    g1 = all(shrink(v) == 0 for v in cross(ga.m, ms))
    if not g1:
        return SurfaceJoin(True, False, False, None, message="not tangent to the sphere")
    Ws = [[shrink(-((1 if i == j else 0) - ms[i] * ms[j] / rho2)) for j in range(3)] for i in range(3)]
    ab = dot(ga.m, ms)
    g2 = all(shrink(ga.W[i][j] * rho2 - ab * Ws[i][j]) == 0 for i in range(3) for j in range(3))
    return SurfaceJoin(True, True, g2, None, _samples(ga, ga.m, ga.W, ms, Ws), "" if g2 else "curvatures differ")


__all__ = [
    "BezierJoinConditions",
    "CurveJoin",
    "EndSphereContact",
    "LambdaJoin",
    "SurfaceJoin",
    "bezier_join_conditions",
    "curve_join",
    "end_sphere_contact",
    "lambda_join",
    "sphere_contact_along",
    "surface_join",
]
