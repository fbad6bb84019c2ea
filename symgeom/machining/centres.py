"""Ball-end tool centres along a pass, with certified chord refinement (Elber 1992, sec. 5.2.2).

A 3-axis ball-end tool of radius R touching the surface at q = S(t, level) with the unit normal n(q) (oriented
to the +z side) has its centre on the offset at distance R:  c(q) = q + R n(q).  Pointwise, the centres are
exact: q is the exact rational surface point and n a rational unit vector lying *exactly* on the unit sphere
(:func:`symgeom.analysis.normals.unit_vector`, within 2^-62 of the true normal), so ||c - q|| = R exactly. This
is the one-sided offset of the issue with a zero pointwise error; chapter 3's offset approximation (a
B-spline with a certified bound of its deviation) is not needed, because the centres are only ever used at
the vertices of the emitted polyline, and between the vertices the chords are bounded directly below.

Chord bound. On a parameter interval mapped to sigma in [0, 1] the chord from c(0) to c(1) deviates from the
ideal centre curve by at most  sup |c''(sigma)| / 8  (the linear interpolation error; c - chord vanishes at both
ends). With N the polynomial normal numerator along the pass, m = inf |N| > 0 and n = N / |N|:

    |n''| <= (2 |N''| + 3 |N'|^2 / m) / m,        |c''| <= |C''| + R |n''|,

(from N = m n: m' = <n, N'>, |n'| <= |N'| / m, m'' = (|N'|^2 + <N, N''> - m'^2) / m). Sup norms of Bernstein
curves are bounded by the largest control-point norm (convex hull), m from below by min_i <e, N_i> for a unit e;
for rational C = X / W with positive weights: |C'| <= (|X'| + |W'| |C|) / W_min and
|C''| <= (|X''| + 2 |W'| |C'| + |W''| |C|) / W_min (C translated to its first control point). The bounds are
evaluated in floating point on control points converted from the exact ones, multiplied by (1 + 2^-30) and
increased by 2^-40 (1 + scale): de Casteljau in doubles errs by far less. Intervals are halved (dyadic
parameters) until the bound is below the target; every vertex is then computed exactly.

>>> from symgeom.bezier import BezierSurface
>>> S = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])   # the unit square, z = 0
>>> p = centre_path(S, level=fmpq(1, 2), start=fmpq(0), end=fmpq(1), tool_radius=fmpq(1, 2), target=fmpq(1, 100))
>>> [str(x) for x in p.centres[0]], len(p.params)
(['0', '1/2', '1/2'], 2)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.analysis.normals import unit_vector
from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.bezier import BezierSurface
from symgeom.bezier.floateval import bernstein_basis, split_net
from symgeom.errors import DegenerateConfigurationError, InputError

REL_MARGIN = 1.0 + 2.0**-30
"""Relative enlargement of every float bound (the float error of the bound is far below 2^-40)."""
NORMAL_BITS = 64
"""Precision of the rational unit normals (their angle to the true normal is below 2^-62)."""
MAX_HALVINGS = 40
"""Deepest dyadic halving of a span interval before a chord is accepted with the bound it has."""


def _restrict(net: np.ndarray, a: float, b: float) -> np.ndarray:
    """Control points of a Bernstein curve (rows of ``net``) restricted to [a, b], by de Casteljau (floats)."""
    P = split_net(net, a)[1] if a > 0 else net
    t = (b - a) / (1 - a) if a < 1 else 1.0
    return split_net(P, t)[0] if t < 1 else P


def _diff(P: np.ndarray) -> np.ndarray:
    n = P.shape[0] - 1
    if n == 0:
        return np.zeros_like(P[:1])
    return n * (P[1:] - P[:-1])


def _supnorm(P: np.ndarray) -> float:
    return float(np.max(np.sqrt(np.sum(P * P, axis=-1)))) if P.size else 0.0


def chord_bound_on(X: np.ndarray, N: np.ndarray, rational: bool, radius: float, scale: float) -> float:
    """A bound of the deviation of the chord from the ideal centre curve c = C + R N / |N| over one interval:
    ``X`` the (homogeneous if rational, weight first) control points of C and ``N`` those of the normal
    numerator, both restricted to the interval (see the module docstring); inf when |N| may vanish there."""
    if rational:
        W = X[:, 0]
        if np.min(W) <= 0:
            return math.inf
        p0 = X[0, 1:] / W[0]
        Y = X[:, 1:] - W[:, None] * p0[None, :]
        M0 = _supnorm(Y / W[:, None])
        W1, W2 = _diff(W[:, None]), _diff(_diff(W[:, None]))
        Y1, Y2 = _diff(Y), _diff(_diff(Y))
        wmin = float(np.min(W))
        c1 = (_supnorm(Y1) + _supnorm(W1) * M0) / wmin
        c2 = (_supnorm(Y2) + 2 * _supnorm(W1) * c1 + _supnorm(W2) * M0) / wmin
    else:
        c2 = _supnorm(_diff(_diff(X)))
    mid = N.shape[0] // 2
    e = N[mid] if N.shape[0] % 2 else 0.5 * (N[mid - 1] + N[mid])
    ne = float(np.sqrt(e @ e))
    if ne == 0:
        return math.inf
    m = float(np.min(N @ (e / ne)))
    if m <= 0:
        return math.inf
    n1, n2 = _supnorm(_diff(N)), _supnorm(_diff(_diff(N)))
    bound = (c2 + radius * (2 * n2 + 3 * n1 * n1 / m) / m) / 8
    return bound * REL_MARGIN + 2.0**-40 * (1 + scale)


@dataclass
class _Span:
    """One Bezier patch of the surface crossed by a pass, with float nets along the pass."""

    patch: BezierSurface
    u0: fmpq
    u1: fmpq
    sv: fmpq  # local level in [0, 1]
    normal_forms: list = field(default_factory=list)
    X: np.ndarray = None  # type: ignore[assignment]
    N: np.ndarray = None  # type: ignore[assignment]


@dataclass
class CentrePath:
    """The vertices of one pass: pass parameters, exact contact points, unit normals (oriented), exact ball
    centres, and per chord (between vertex i and i + 1) the float upper bound of its deviation from the ideal
    centre curve."""

    params: list[fmpq]
    contacts: list[tuple[fmpq, fmpq, fmpq]]
    normals: list[tuple[fmpq, fmpq, fmpq] | None]
    centres: list[tuple[fmpq, fmpq, fmpq] | None]
    chord_bounds: list[float]


_ANALYSIS_CACHE: dict[int, tuple[Any, list]] = {}


def _normal_forms(patch: BezierSurface) -> list:
    key = id(patch)
    hit = _ANALYSIS_CACHE.get(key)
    if hit is not None and hit[0] is patch:
        return hit[1]
    forms = list(SurfaceAnalysis(patch).normal_numerator)
    top = [max(f.degree[k] for f in forms) for k in (0, 1)]
    forms = [f if list(f.degree) == top else f.elevate((top[0] - f.degree[0], top[1] - f.degree[1])) for f in forms]
    if len(_ANALYSIS_CACHE) > 4096:
        _ANALYSIS_CACHE.clear()
    _ANALYSIS_CACHE[key] = (patch, forms)
    return forms


def _spans(S: Any, level: fmpq, start: fmpq, end: fmpq) -> list[_Span]:
    out = []
    patches = S.bezier_patches()
    vs = sorted({p[0][2] for p in patches} | {p[0][3] for p in patches})
    v_last = vs[-1]
    for (u0, u1, v0, v1), P in patches:
        if not (v0 <= level < v1 or (level == v1 == v_last)):
            continue
        if u1 <= start or u0 >= end:
            continue
        sv = (level - v0) / (v1 - v0)
        forms = _normal_forms(P)
        H = P.float_control_net()
        bv = bernstein_basis(H.shape[1] - 1, np.array([float(sv)]))[0]
        X = np.einsum("ijd,j->id", H, bv)
        Nn = np.stack([f.float_control_net()[..., 0] for f in forms], axis=-1)
        N = np.einsum("ijd,j->id", Nn, bernstein_basis(Nn.shape[1] - 1, np.array([float(sv)]))[0])
        out.append(_Span(P, u0, u1, sv, forms, X, N))
    out.sort(key=lambda s: s.u0)
    return out


def _vertex(span: _Span, s: fmpq, radius: fmpq, orientation: int):
    h = span.patch.evaluate_exact([s, span.sv])
    q = tuple(x / h[0] for x in h[1:]) if span.patch.rational else tuple(h)
    nvec = [f.evaluate_exact([s, span.sv])[0] * orientation for f in span.normal_forms]
    try:
        n, _ = unit_vector(nvec, NORMAL_BITS)
    except DegenerateConfigurationError:
        return q, None, None
    n = tuple(fmpq(x) for x in n)
    return q, n, tuple(a + radius * b for a, b in zip(q, n))


def centre_path(
    surface: Any,
    *,
    level: fmpq,
    start: fmpq,
    end: fmpq,
    tool_radius: fmpq,
    target: fmpq,
    orientation: int = 1,
    max_vertices: int = 1_000_000,
) -> CentrePath:
    """The refined vertices of the pass t -> S(t, level), t in [start, end] (the first parameter varies): chords
    within ``target`` of the ideal centre curve c = S + R n (module docstring); ``orientation`` = -1 flips
    F_u x F_v to the +z side. Span (knot) boundaries are always vertices."""
    S = as_bspline_surface(surface)
    if not start < end:
        raise InputError(f"a pass needs start < end, got [{start}, {end}]")
    R = float(tool_radius)
    tgt = float(target)
    scale = max(1.0, max(float(np.max(np.abs(P.float_control_net()))) for _, P in S.bezier_patches()))
    params: list[fmpq] = []
    contacts: list = []
    normals: list = []
    centres: list = []
    bounds: list[float] = []
    for span in _spans(S, level, start, end):
        width = span.u1 - span.u0
        a = max(fmpq(0), (start - span.u0) / width)
        b = min(fmpq(1), (end - span.u1) / width + 1)
        stack = [(a, b, 0)]
        accepted: list[tuple[fmpq, fmpq, float]] = []
        while stack:
            lo, hi, depth = stack.pop()
            Xr = _restrict(span.X, float(lo), float(hi))
            Nr = _restrict(span.N, float(lo), float(hi))
            bd = chord_bound_on(Xr, Nr, span.patch.rational, R, scale)
            if bd <= tgt or depth >= MAX_HALVINGS:
                accepted.append((lo, hi, bd))
                continue
            mid = (lo + hi) / 2
            stack.append((mid, hi, depth + 1))
            stack.append((lo, mid, depth + 1))
            if len(accepted) + len(params) > max_vertices:
                raise InputError(
                    f"a pass needs more than {max_vertices} vertices: raise --tolerance (or the tool radius)"
                )
        for lo, hi, bd in accepted:
            for s in ([lo] if not params else []) + [hi]:
                q, n, c = _vertex(span, s, tool_radius, orientation)
                params.append(span.u0 + s * width)
                contacts.append(q)
                normals.append(n)
                centres.append(c)
            bounds.append(bd + R * 2.0**-60)
    return CentrePath(params, contacts, normals, centres, bounds)


__all__ = ["CentrePath", "centre_path", "chord_bound_on"]
