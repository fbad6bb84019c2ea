"""Rational patches on canal surfaces: Alg. 3.5 (arc on the sphere), Alg. 2.13 (fixed radius) and Alg. 3.8
(variable radius) of Dahl 2014, end to end.

Input: a rational curve f(t) = (s(t); r(t)) in R^{3,1} (a Bezier curve of dimension 4 over [0, 1], or a spine and
a constant radius) and two natural quadrics in oriented contact with its spheres. Steps:

1. touching curves T0, T1 (Lemma 2.4 and its plane/sphere forms, :func:`symgeom.laguerre.touching_curve`);
2. Gaussian images alpha = (T0 - s)/r, beta = (T1 - s)/r (3.10) as homogeneous polynomial curves on the unit
   sphere; if one is the constant (1, 0, 0, +-1) (a plane with normal -+e3) the coordinates are rotated first;
3. liftings X = L(alpha), Y = L(beta) in K(i)[t] (2.24);
4. the lifting coefficient lambda (closed forms of Lemmas 2.12 / 3.6, :mod:`symgeom.canal.coefficient`), real
   factors without zeros on the interval removed, the sign fixed by the exact minor-arc test;
5. the split lambda = lambda0 conj(lambda1) as evenly as possible (:mod:`symgeom.canal.balance`);
6. N(t, u) = [P_S((1 - u) lambda0 X + u lambda1 Y)] (Alg. 3.5), a rational unit normal;
7. F(t, u) = s(t) + r(t) N(t, u) (3.11), common polynomial factors of the homogeneous coordinates cancelled.

The result is verified by the caller with :func:`symgeom.canal.verify.verify_blend_patch`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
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
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import cross, dot3, sign
from symgeom.laguerre.contact import contact_residual, touching_curve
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


def _content_free(v: Sequence[UPoly]) -> list[UPoly]:
    g = None
    for p in v:
        if p.is_zero():
            continue
        g = p.monic() if g is None else g.gcd(p)
    if g is None or g.degree() <= 0:
        return list(v)
    return [p.exact_div(g) for p in v]


def gaussian_image(T: BezierCurve, s: BezierCurve, r: tuple[UPoly, UPoly]) -> list[UPoly]:
    """Homogeneous (x0; x1, x2, x3) of (T - s)/r, polynomials in t (eq. (2.43), (3.10))."""
    wT, XT = homogeneous_upolys(T)
    ws, S = homogeneous_upolys(s)
    wr, rho = r
    x0 = wT * ws * rho
    xs = [(XT[i] * ws - S[i] * wT) * wr for i in range(3)]
    return _content_free([x0, *xs])


def _rotate(v: Sequence[UPoly], M) -> list[UPoly]:
    if M is None:
        return list(v)
    x = v[1:]
    out = [v[0]]
    for row in M:
        acc = UPoly([0])
        for c, p in zip(row, x):
            if c:
                acc = acc + p.scale(c)
        out.append(acc)
    return out


def _rotate_back(v: Sequence[list[UPoly]], M) -> list[list[UPoly]]:
    """Apply M^T to the spatial part of a homogeneous 4-vector whose entries are lists [c0, c1, c2] of
    coefficients of u^k."""
    if M is None:
        return list(v)
    out = [v[0]]
    for j in range(3):
        coeffs = []
        for k in range(len(v[0])):
            acc = UPoly([0])
            for i in range(3):
                if M[i][j]:
                    acc = acc + v[1 + i][k].scale(M[i][j])
            coeffs.append(acc)
        out.append(coeffs)
    return out


def _unit_point(h: Sequence) -> list:
    return [shrink(x / h[0]) for x in h[1:]]


def _minor_arc(lam: UPoly, X, Y, centre, t: fmpq) -> bool | None:
    """Is P_S((1-u) lam X + u Y), u in [0,1], the minor arc at t? None if undecidable there."""
    Xt = [X[0](t), X[1](t)]
    Yt = [Y[0](t), Y[1](t)]
    lt = lam(t)
    if lt == 0:
        return None
    p0 = stereographic_projection(lt * Xt[0], lt * Xt[1])
    p1 = stereographic_projection(Yt[0], Yt[1])
    h = fmpq(1, 2)
    pm = stereographic_projection(h * lt * Xt[0] + h * Yt[0], h * lt * Xt[1] + h * Yt[1])
    if p0[0] == 0 or p1[0] == 0 or pm[0] == 0:
        return None
    n0 = [shrink(a - b) for a, b in zip(_unit_point(p0), centre)]
    n1 = [shrink(a - b) for a, b in zip(_unit_point(p1), centre)]
    m = [shrink(a - b) for a, b in zip(_unit_point(pm), centre)]
    w = cross(n0, n1)
    if all(shrink(x) == 0 for x in w):
        return None
    return sign(dot3(cross(n0, m), w)) > 0 and sign(dot3(cross(m, n1), w)) > 0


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
    rcurve = f.component(3)
    _check_finite(f)
    _check_space_like(f)
    T0 = touching_curve(f, surface0)
    T1 = touching_curve(f, surface1)
    wr, rr = homogeneous_upolys(rcurve)
    rho, wrr = rr[0], wr
    alpha = gaussian_image(T0, s, (wrr, rho))
    beta = gaussian_image(T1, s, (wrr, rho))
    rot = None
    for M in ROTATIONS:
        if liftable(_rotate(alpha, M)) and liftable(_rotate(beta, M)):
            rot = M
            break
    else:  # pragma: no cover - two points can always be moved off the poles
        raise DegenerateConfigurationError("no rotation makes both Gaussian images liftable")
    a_r, b_r = _rotate(alpha, rot), _rotate(beta, rot)
    X = lift(a_r)
    Y = lift(b_r)
    # characteristic plane B = delta (r', s') (3.7), in the rotated frame
    ws, S = homogeneous_upolys(s)
    dr = rho.derivative() * wrr - rho * wrr.derivative()
    ds = [Si.derivative() * ws - Si * ws.derivative() for Si in S]
    B = [dr * ws * ws] + [d * wrr * wrr for d in ds]
    B = _rotate(B, rot)
    pipe = dr.is_zero()
    lam = pipe_coefficient(X, Y) if pipe else canal_coefficient(X, Y, B)
    if lam.is_zero():  # antipodal end points
        lam = lemma_2_12_antipodal(a_r, B, X[0], Y[0]) if pipe else lemma_3_6_antipodal(a_r, B, X[0], Y[0])
    lam, removed, _kept = remove_real_factors(lam, endpoints=endpoint_factors)
    # centre of the circle on the unit sphere (rotated frame): c = -r' s' / |s'|^2
    samples = [fmpq(1, 2), fmpq(1, 3), fmpq(2, 3), fmpq(1, 7), fmpq(6, 7)]
    decided = None
    for t in samples:
        Bt = [b(t) for b in B]
        n2 = dot3(Bt[1:], Bt[1:])
        if n2 == 0:
            continue
        centre = [shrink(-Bt[0] * x / n2) for x in Bt[1:]]
        ok = _minor_arc(lam, X, Y, centre, t)
        if ok is None:
            continue
        decided = ok
        break
    if decided is None:
        raise DegenerateConfigurationError("the arc cannot be decided at the sample parameters (degenerate circles)")
    if (arc == "minor") != decided:
        lam = -lam
    split = split_coefficient(lam, X, Y, root_hints)
    P = [split.lambda0 * X[0], split.lambda0 * X[1]]
    Q = [split.lambda1 * Y[0], split.lambda1 * Y[1]]
    D = [Q[0] - P[0], Q[1] - P[1]]
    # P_S of U = P + u D: each coordinate is c0(t) + c1(t) u + c2(t) u^2 with real c_k
    xs = _stereo_line(P, D)
    xs = _rotate_back(xs, rot)
    # F = s + r N, homogeneous: (ws wr x0 ; S wr x0 + ws rho x)
    ws_, S_ = homogeneous_upolys(s)
    coords = []
    coords.append([c * ws_ * wrr for c in xs[0]])
    for i in range(3):
        coords.append([S_[i] * wrr * xs[0][k] + ws_ * rho * xs[i + 1][k] for k in range(3)])
    coords, cancelled = _cancel_t_factor(coords)
    ds = max(S_[i].degree() for i in range(3))
    info_claim = (
        2 * split.line_degree
        + max(ws_.degree() + wrr.degree(), ds + wrr.degree(), ws_.degree() + rho.degree())
        - cancelled
    )
    dt = max(p.degree() for coord in coords for p in coord)
    dicts = [
        {(j, k): p[j] for k, p in enumerate(coord) for j in range(p.degree() + 1) if p[j] != 0} for coord in coords
    ]
    surf = BezierSurface.from_monomial(dicts, (dt, 2), rational=True)
    return surf, CanalConstruction(alpha, beta, X, Y, lam, removed, split, rot, B, (info_claim, 2), cancelled)


def _check_finite(f: BezierCurve) -> None:
    """The curve of spheres must be a curve, of balls, finite inside (0, 1): a constant f (a single sphere, e.g.
    from a zero-width parameter interval) and radius 0 (points) sweep no surface, and a zero of the weight inside
    (0, 1) is a pole (the spheres run off to infinity inside the patch). Decided exactly."""
    from symgeom.bezier.zeros import isolate_roots
    from symgeom.laguerre.regularity import describe_root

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
    if not f.rational:
        return
    try:
        wp = w.to_fmpq_poly()
    except Exception:
        return  # weights with radicals: the exact patch verification still applies
    # a zero at an end (a point at infinity at the boundary, e.g. a hyperbolic spine on [0, 1]) is left to the
    # callers that bound the patch; an interior zero splits the patch at infinity
    roots = [r for r in isolate_roots(wp, fmpq(0), fmpq(1)) if not (r.is_exact and r.lo in (0, 1))]
    if roots:
        raise DegenerateConfigurationError(
            f"the curve of spheres has a pole at {describe_root(roots[0])} inside [0, 1] (its weight vanishes "
            "there): the blend would pass through infinity; use a curve with nonzero weights on the interval"
        )


def _check_space_like(f: BezierCurve) -> None:
    """Rem. 1.2: the canal surface is real only where ||f'||^2 > 0; decided exactly on [0, 1]."""
    from symgeom.exact.realroots import positive_on

    w, Q = homogeneous_upolys(f)
    d = [q.derivative() * w - q * w.derivative() for q in Q]  # f' = d / w^2
    n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - d[3] * d[3]
    if n2.is_zero():
        raise DegenerateConfigurationError("the curve of spheres is light-like: its envelope degenerates (Rem. 1.2)")
    try:
        poly = n2.to_fmpq_poly()
    except Exception:
        return  # coefficients with radicals: the exact patch verification still applies
    if not positive_on(poly, 0, 1, open_ends=True):
        raise DegenerateConfigurationError(
            "the curve of spheres is not space-like on the whole interval (||f'||^2 <= 0 somewhere): the canal "
            "surface is not real there (Dahl 2014, Rem. 1.2)"
        )


def _stereo_line(P, D) -> list[list[UPoly]]:
    """P_S(P + u D) as four lists [c0, c1, c2] of real UPolys (coefficients of u^0, u^1, u^2)."""

    def herm(A, Bp):  # A conj(B)
        return A * Bp.conjugate()

    a00, a01, a11 = herm(P[0], P[0]), herm(P[0], D[0]) + herm(D[0], P[0]), herm(D[0], D[0])
    b00, b01, b11 = herm(P[1], P[1]), herm(P[1], D[1]) + herm(D[1], P[1]), herm(D[1], D[1])
    m0, m1, m2 = herm(P[0], P[1]), herm(P[0], D[1]) + herm(D[0], P[1]), herm(D[0], D[1])
    n0 = [a00.real_part(), a01.real_part(), a11.real_part()]
    n1 = [b00.real_part(), b01.real_part(), b11.real_part()]
    x0 = [n0[k] + n1[k] for k in range(3)]
    x1 = [m.real_part().scale(2) for m in (m0, m1, m2)]
    x2 = [m.imag_part().scale(2) for m in (m0, m1, m2)]
    x3 = [n0[k] - n1[k] for k in range(3)]
    return [x0, x1, x2, x3]


def _cancel_t_factor(coords: list[list[UPoly]]) -> tuple[list[list[UPoly]], int]:
    """Divide the homogeneous coordinates by their common factor in t; returns (coords, its degree)."""
    g = None
    for coord in coords:
        for p in coord:
            if p.is_zero():
                continue
            g = p.monic() if g is None else g.gcd(p)
            if g.degree() == 0:
                return coords, 0
    if g is None or g.degree() <= 0:
        return coords, 0
    return [[p.exact_div(g) if not p.is_zero() else p for p in coord] for coord in coords], g.degree()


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
    """Alg. 2.13 (constant r) / Alg. 3.8 (variable r) as a :class:`BlendPatch` (spine, radius, surfaces)."""
    surf, info = canal_patch(f, surface0, surface1, arc, root_hints, endpoint_factors)
    spine = f.components([0, 1, 2])
    rc = f.component(3)
    const = None
    try:
        rpoly = rc.to_polynomial_form()
        rr = rpoly.reduce_degree()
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
    if const is not None:
        return BlendPatch(
            surf,
            spine,
            const,
            (surface0, surface1),
            configuration,
            bidegree_minimal,
            params,
            bidegree_claimed=info.bidegree_claimed,
        )
    return BlendPatch(
        surf,
        spine,
        None,
        (surface0, surface1),
        configuration,
        bidegree_minimal,
        params,
        radius_curve=rc,
        bidegree_claimed=info.bidegree_claimed,
    )


def ball_curve(spine: BezierCurve, radius: Any) -> BezierCurve:
    """f(t) = (s(t); R) for a spine and a constant radius, as a rational Bezier curve of dimension 4."""
    R = exact(radius)
    sp = spine.to_rational_form()
    return BezierCurve([[*p, p[0] * R] for p in sp.points], rational=True)


__all__ = ["CanalConstruction", "ball_curve", "blend_from_curve", "canal_patch", "gaussian_image", "homogeneous_upolys"]
