"""Rational patches on canal surfaces, end to end: Alg. 3.5 (arc on the sphere), Alg. 2.13 (fixed radius) and
Alg. 3.8 (variable radius) of Dahl 2014, for a curve f(t) = (s(t); r(t)) of spheres (a Bezier curve of dimension 4
on [0, 1]) in oriented contact with two natural quadrics:

1. touching curves T0, T1 (Lemma 2.4, :func:`symgeom.laguerre.touching_curve`); Gaussian images alpha = (T0 - s)/r,
   beta = (T1 - s)/r (3.10) on the unit sphere, rotated first if one is the constant (1, 0, 0, +-1);
2. liftings X = L(alpha), Y = L(beta) in K(i)[t] (2.24); the lifting coefficient lambda (Lemmas 2.12 / 3.6,
   :mod:`symgeom.canal.coefficient`), without real factors free of zeros, its sign by the exact minor-arc test;
3. the split lambda = lambda0 conj(lambda1) as evenly as possible (:mod:`symgeom.canal.balance`);
4. N(t, u) = [P_S((1 - u) lambda0 X + u lambda1 Y)] (Alg. 3.5) and F = s + r N (3.11), common factors cancelled.

The caller verifies the result with :func:`symgeom.canal.verify.verify_blend_patch`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier.zeros import isolate_roots
from symgeom.canal.balance import Split, split_coefficient
from symgeom.canal.coefficient import (
    canal_coefficient,
    lemma_2_12_antipodal,
    lemma_3_6_antipodal,
    pipe_coefficient,
    remove_real_factors,
)
from symgeom.canal.patch import BlendPatch
from symgeom.canal.stereographic import lift, liftable, stereographic_projection
from symgeom.canal.verify import ball_curve, on_minor_arc
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import shrink
from symgeom.exact.realroots import positive_on
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import dot3, sub
from symgeom.laguerre.contact import contact_residual, touching_curve
from symgeom.laguerre.minkowski import minkowski_norm_squared
from symgeom.laguerre.regularity import describe_root
from symgeom.laguerre.surfaces import NaturalQuadric

ROTATIONS = (
    None,
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)),  # about x by 90 degrees: e3 -> -e2
    ((0, 0, 1), (0, 1, 0), (-1, 0, 0)),  # about y by 90 degrees
)


def homogeneous_upolys(curve: BezierCurve) -> tuple[UPoly, list[UPoly]]:
    """(w, [X1, ..., Xd]) of a Bezier curve as polynomials in its parameter (power basis)."""
    if curve.field.params:
        raise InputError("the canal-surface algorithms need numeric (exact) data, not symbolic parameters")
    mono = curve.to_monomial()
    if curve.rational:
        return UPoly(mono[0]), [UPoly(m) for m in mono[1:]]
    return UPoly([1]), [UPoly(m) for m in mono]


def _common_factor(polys: Sequence[UPoly]) -> UPoly | None:
    """The monic gcd of the nonzero polynomials, or None if it is a constant."""
    g = None
    for p in polys:
        if p.is_zero():
            continue
        g = p.monic() if g is None else g.gcd(p)
        if g.degree() <= 0:
            return None
    return g


def content_free(v: Sequence[UPoly]) -> list[UPoly]:
    """v divided by the common polynomial factor of its entries."""
    g = _common_factor(v)
    return list(v) if g is None else [p if p.is_zero() else p.exact_div(g) for p in v]


def gaussian_image(T: BezierCurve, s: BezierCurve, r: tuple[UPoly, UPoly]) -> list[UPoly]:
    """Homogeneous (x0; x1, x2, x3) of (T - s)/r, polynomials in t (eq. (2.43), (3.10))."""
    wT, XT = homogeneous_upolys(T)
    ws, S = homogeneous_upolys(s)
    wr, rho = r
    x0 = wT * ws * rho
    xs = [(XT[i] * ws - S[i] * wT) * wr for i in range(3)]
    return content_free([x0, *xs])


def _rotate(v: Sequence[UPoly], M) -> list[UPoly]:
    if M is None:
        return list(v)
    return [v[0], *(sum((p.scale(c) for c, p in zip(row, v[1:]) if c), UPoly([0])) for row in M)]


def _rotate_back(v: Sequence[list[UPoly]], M) -> list[list[UPoly]]:
    """Apply M^T to the spatial part of a homogeneous 4-vector of lists [c0, c1, c2] (the coefficients of u^k)."""
    if M is None:
        return list(v)
    Mt = [[M[i][j] for i in range(3)] for j in range(3)]
    cols = [_rotate([c[k] for c in v], Mt) for k in range(len(v[0]))]
    return [[col[i] for col in cols] for i in range(4)]


def _unit_point(h: Sequence) -> list:
    return [shrink(x / h[0]) for x in h[1:]]


def minor_arc(lam: UPoly, X, Y, centre, t: fmpq) -> bool | None:
    """Is P_S((1-u) lam X + u Y), u in [0,1], the minor arc at t? None if undecidable there."""
    lt = lam(t)
    if lt == 0:
        return None
    x0, x1, y0, y1 = lt * X[0](t), lt * X[1](t), Y[0](t), Y[1](t)
    h = fmpq(1, 2)
    ps = [stereographic_projection(x0, x1), stereographic_projection(h * x0 + h * y0, h * x1 + h * y1)]
    ps.append(stereographic_projection(y0, y1))
    if any(p[0] == 0 for p in ps):
        return None
    return on_minor_arc(*[sub(_unit_point(p), centre) for p in ps])


def lifted_pair(alpha: Sequence[UPoly], beta: Sequence[UPoly]) -> tuple:
    """(M, M alpha, X, Y): the first rotation M of ``ROTATIONS`` that makes both Gaussian images liftable, and the
    liftings X = L(M alpha), Y = L(M beta) (2.24)."""
    for M in ROTATIONS:
        a, b = _rotate(alpha, M), _rotate(beta, M)
        if liftable(a) and liftable(b):
            return M, a, lift(a), lift(b)
    raise DegenerateConfigurationError("no rotation makes both Gaussian images liftable")  # pragma: no cover


SAMPLES = (fmpq(1, 2), fmpq(1, 3), fmpq(2, 3), fmpq(1, 7), fmpq(6, 7))


def orient_coefficient(lam: UPoly, X, Y, centre_at, minor: bool = True) -> UPoly:
    """lambda or -lambda, so that P_S((1 - u) lambda X + u Y) is the minor (or the major) arc, decided exactly at
    the first sample parameter t where ``centre_at(t)`` (the centre of the circle, or None) and the test exist."""
    for t in SAMPLES:
        centre = centre_at(t)
        ok = None if centre is None else minor_arc(lam, X, Y, centre, t)
        if ok is not None:
            return lam if ok == minor else -lam
    raise DegenerateConfigurationError("the arc cannot be decided at the sample parameters (degenerate circles)")


def arc_net(split: Split, X, Y, M) -> list[list[UPoly]]:
    """P_S((1 - u) lambda0 X + u lambda1 Y) rotated back by M^T (Alg. 3.5): four lists [c0, c1, c2] of real
    polynomials in t, the coefficients of u^0, u^1, u^2."""
    P = [split.lambda0 * X[0], split.lambda0 * X[1]]
    Q = [split.lambda1 * Y[0], split.lambda1 * Y[1]]
    return _rotate_back(_stereo_line(P, [Q[0] - P[0], Q[1] - P[1]]), M)


def surface_from_coords(coords: Sequence[Sequence[UPoly]]) -> BezierSurface:
    """The rational Bezier surface of bidegree (deg_t, 2) whose homogeneous coordinates are given as lists
    [c0, c1, c2] of polynomials in t (the coefficients of u^k)."""
    dt = max(p.degree() for coord in coords for p in coord)
    dicts = [
        {(j, k): p[j] for k, p in enumerate(coord) for j in range(p.degree() + 1) if p[j] != 0} for coord in coords
    ]
    return BezierSurface.from_monomial(dicts, (dt, 2), rational=True)


@dataclass
class CanalConstruction:
    """The intermediate objects of Alg. 2.13 / 3.8 (for inspection, notebooks and derivations)."""

    alpha: list
    beta: list
    X: tuple
    Y: tuple
    lam: UPoly
    removed_factor: UPoly
    split: Split
    rotation: Any
    B: list | None
    bidegree_claimed: tuple[int, int] = (0, 2)
    cancelled_degree: int = 0


def canal_patch(
    f: BezierCurve,
    surface0: NaturalQuadric,
    surface1: NaturalQuadric,
    arc: str = "minor",
    root_hints=None,
    endpoint_factors: bool = False,
) -> tuple[BezierSurface, CanalConstruction]:
    """Alg. 2.13 / 3.8: the rational patch between the touching curves of the spheres f(t) with the surfaces.
    ``endpoint_factors``: also remove real factors t, 1 - t of lambda (see
    :func:`symgeom.canal.coefficient.remove_real_factors`; for curves with f' = 0 at an end)."""
    if f.dimension != 4:
        raise InputError("f(t) = (s(t); r(t)) is a curve of dimension 4")
    if arc not in ("minor", "major"):
        raise InputError("arc must be 'minor' or 'major'")
    for surf in (surface0, surface1):
        if not contact_residual(f, surf).is_zero():
            raise DegenerateConfigurationError(
                f"the spheres f(t) are not in oriented contact with the {surf.kind} {surf}: f is not in the "
                "bisector surface of the two surfaces"
            )
    s = f.components([0, 1, 2])
    _check_curve(f)
    wrr, (rho,) = homogeneous_upolys(f.component(3))
    alpha = gaussian_image(touching_curve(f, surface0), s, (wrr, rho))
    beta = gaussian_image(touching_curve(f, surface1), s, (wrr, rho))
    rot, a_r, X, Y = lifted_pair(alpha, beta)
    # characteristic plane B = delta (r', s') (3.7), in the rotated frame
    ws, S = homogeneous_upolys(s)
    dr = rho.derivative() * wrr - rho * wrr.derivative()
    ds = [Si.derivative() * ws - Si * ws.derivative() for Si in S]
    B = _rotate([dr * ws * ws] + [d * wrr * wrr for d in ds], rot)
    pipe = dr.is_zero()
    lam = pipe_coefficient(X, Y) if pipe else canal_coefficient(X, Y, B)
    if lam.is_zero():  # antipodal end points
        lam = lemma_2_12_antipodal(a_r, B, X[0], Y[0]) if pipe else lemma_3_6_antipodal(a_r, B, X[0], Y[0])
    lam, removed, _kept = remove_real_factors(lam, endpoints=endpoint_factors)

    def centre(t):  # of the circle on the unit sphere (rotated frame): c = -r' s' / |s'|^2
        Bt = [b(t) for b in B]
        n2 = dot3(Bt[1:], Bt[1:])
        return None if n2 == 0 else [shrink(-Bt[0] * x / n2) for x in Bt[1:]]

    lam = orient_coefficient(lam, X, Y, centre, arc == "minor")
    split = split_coefficient(lam, X, Y, root_hints)
    xs = arc_net(split, X, Y, rot)
    # F = s + r N, homogeneous: (ws wr x0 ; S wr x0 + ws rho x)
    coords = [[c * ws * wrr for c in xs[0]]]
    for i in range(3):
        coords.append([S[i] * wrr * xs[0][k] + ws * rho * xs[i + 1][k] for k in range(3)])
    coords, cancelled = _cancel_t_factor(coords)
    dS = max(S[i].degree() for i in range(3))
    claim = 2 * split.line_degree + max(ws.degree() + wrr.degree(), dS + wrr.degree(), ws.degree() + rho.degree())
    construction = CanalConstruction(alpha, beta, X, Y, lam, removed, split, rot, B, (claim - cancelled, 2), cancelled)
    return surface_from_coords(coords), construction


def _check_curve(f: BezierCurve) -> None:
    """The curve of spheres must sweep a real surface on (0, 1), decided exactly: a constant f (a single sphere,
    e.g. from a zero-width parameter interval) and radius 0 (points) sweep none, a zero of the weight inside (0, 1)
    is a pole (the spheres run off to infinity inside the patch), and ||f'||^2 > 0 is needed (Rem. 1.2)."""
    w, Q = homogeneous_upolys(f)
    d = [q.derivative() * w - q * w.derivative() for q in Q]  # f' = d / w^2
    if all(x.is_zero() for x in d):
        raise DegenerateConfigurationError(
            "the curve of spheres is a single sphere (f' = 0 identically, e.g. a zero-width parameter interval): "
            "it sweeps no canal surface"
        )
    if Q[3].is_zero():
        raise DegenerateConfigurationError(
            "the radius of the curve of spheres is 0 identically: its spheres are points and sweep only the spine "
            "curve, not a surface; a blend needs balls of nonzero radius"
        )
    wp = _rational_or_none(w) if f.rational else None  # weights with radicals: the patch verification applies
    # a zero at an end (a point at infinity at the boundary, e.g. a hyperbolic spine on [0, 1]) is left to the
    # callers that bound the patch; an interior zero splits the patch at infinity
    roots = [] if wp is None else isolate_roots(wp, fmpq(0), fmpq(1))
    roots = [r for r in roots if not (r.is_exact and r.lo in (0, 1))]
    if roots:
        raise DegenerateConfigurationError(
            f"the curve of spheres has a pole at {describe_root(roots[0])} inside [0, 1] (its weight vanishes "
            "there): the blend would pass through infinity; use a curve with nonzero weights on the interval"
        )
    n2 = minkowski_norm_squared(d)
    if n2.is_zero():
        raise DegenerateConfigurationError("the curve of spheres is light-like: its envelope degenerates (Rem. 1.2)")
    poly = _rational_or_none(n2)  # coefficients with radicals: the exact patch verification applies
    if poly is not None and not positive_on(poly, 0, 1, open_ends=True):
        raise DegenerateConfigurationError(
            "the curve of spheres is not space-like on the whole interval (||f'||^2 <= 0 somewhere): the canal "
            "surface is not real there (Dahl 2014, Rem. 1.2)"
        )


def _rational_or_none(p: UPoly):
    try:
        return p.to_fmpq_poly()
    except Exception:
        return None


def _stereo_line(P, D) -> list[list[UPoly]]:
    """P_S(P + u D) = P_S(P) + u (P_S(P + D) - P_S(P) - P_S(D)) + u^2 P_S(D) (P_S is quadratic), as four lists
    [c0, c1, c2] of real UPolys (coefficients of u^0, u^1, u^2)."""
    c0, c2 = stereographic_projection(*P), stereographic_projection(*D)
    s = stereographic_projection(P[0] + D[0], P[1] + D[1])
    return [[c0[i], s[i] - c0[i] - c2[i], c2[i]] for i in range(4)]


def _cancel_t_factor(coords: list[list[UPoly]]) -> tuple[list[list[UPoly]], int]:
    """Divide the homogeneous coordinates by their common factor in t; returns (coords, its degree)."""
    g = _common_factor([p for coord in coords for p in coord])
    if g is None:
        return coords, 0
    return [[p if p.is_zero() else p.exact_div(g) for p in coord] for coord in coords], g.degree()


def blend_from_curve(
    f: BezierCurve,
    surface0: NaturalQuadric,
    surface1: NaturalQuadric,
    configuration: str = "canal-surface blend",
    bidegree_minimal: tuple[int, int] | None = None,
    arc: str = "minor",
    root_hints=None,
    endpoint_factors: bool = False,
) -> BlendPatch:
    """Alg. 2.13 (constant r) / Alg. 3.8 (variable r) as a :class:`BlendPatch` (spine, radius, surfaces).

    >>> from symgeom.laguerre import OrientedPlane
    >>> f = ball_curve(BezierCurve([[0, 1, 1], [1, 1, 1]]), 1)        # unit balls rolling in the corner y, z >= 0
    >>> patch = blend_from_curve(f, OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0))
    >>> patch.bidegree, patch.surface(0, 0), patch.surface(0, 1), patch.verify().passed
    ((1, 2), (0, 1, 0), (0, 0, 1), True)
    """
    surf, info = canal_patch(f, surface0, surface1, arc, root_hints, endpoint_factors)
    spine = f.components([0, 1, 2])
    rc = f.component(3)
    const = None
    try:
        rr = rc.to_polynomial_form().reduce_degree()
        if rr.degree == 0:
            const = rr.points[0][0]
    except Exception:
        const = None
    params: dict = {
        "lambda": str(info.lam),
        "lambda_degree": info.lam.degree(),
        "split": info.split.method,
        "line_degree": info.split.line_degree,
        "line_degree_minimal": info.split.line_degree_minimal,
    }
    if info.removed_factor.degree() > 0:
        params["real_factor_removed"] = str(info.removed_factor)
    if bidegree_minimal is None:
        gap = 2 * (info.split.line_degree - info.split.line_degree_minimal)
        bidegree_minimal = (surf.degree[0] - gap, 2)
    params["cancelled_factor_degree"] = info.cancelled_degree
    radius_curve = rc if const is None else None
    surfaces = (surface0, surface1)
    return BlendPatch(
        surf, spine, const, surfaces, configuration, bidegree_minimal, params, radius_curve, info.bidegree_claimed
    )


__all__ = ["CanalConstruction", "ball_curve", "blend_from_curve", "canal_patch", "gaussian_image", "homogeneous_upolys"]
