"""Self-intersection curves of a surface by a polygon sweep in z (Elber 1992, sec. 3.4, Alg. 3.3), numeric.

Alg. 3.3 keeps a priority queue ``Q`` of subsurfaces and polygons ordered by their minimum z, and a list of
active polygons. A popped subsurface is subdivided until ``isFlat(Obj, tau)``, then turned into polygons; a
polygon whose minimum z is above the sweep height goes back into ``Q``, otherwise ``InterActiveList`` drops the
active polygons lying wholly below the sweep height, intersects the polygon with the others
(``IntersectPolyPoly``) and makes it active. The union of the segments is the piecewise-linear
self-intersection curve. This module implements it as printed, with its defects fixed (elber.md sec. 2.7):

* **adjacent polygons** share vertices and edges and "intersect" trivially, which the thesis does not discuss:
  a pair is skipped when its two parameter cells touch or lie within ``neighbourhood`` of each other in
  parameter space (the same patch neighbourhood), or when the triangles share a vertex in 3-space (seams and
  collapsed edges of closed or degenerate surfaces);
* ``IntersectPolyPoly`` is a **robust triangle-triangle intersection** (the plane-interval method with signed
  distances snapped to zero below a relative epsilon; coplanar and single-point contacts give no segment);
* the segments are **chained into polylines** (endpoints joined to their mutual nearest neighbour within
  ``chain_tolerance``), each vertex carrying its two parameter preimages, one on each sheet.

``isFlat`` is the control-net test: every control point of a Bezier subpatch within ``tolerance`` of the
bilinear interpolant of its corners plus a quarter of the twist (the distance of the bilinear patch from its two
triangles); for a polynomial patch that bounds the distance of the surface from its two triangles. The thesis
assumes a surface visible from +z (a 3-axis pocket); the sweep does not need it, z is only the sweep axis.

:func:`check_curves` is the independent check: it evaluates the surface at both preimages of every vertex
(|S(a) - S(b)| measures the tessellation error) and then moves each pair by Gauss-Newton onto a true
self-intersection point S(a*) = S(b*) with a* != b*, reporting the residual and how far the vertex moved.
:func:`offset_self_intersections` runs the cheaper exact pre-test first: the certified nu^ < 0 regions of
eq. (3.9) (:func:`symgeom.analysis.offset_surface.self_intersection_regions`) decide whether an offset has
local loops at all; only then (or when global loops are asked for) does the sweep run.

Where the two sheets come closer than ``tolerance`` without crossing (near a pinch point, or a cuspidal edge
of a folded offset), the flat triangles may cross although the surface does not: such segments lie within about
``tolerance`` of the surface, and :func:`check_curves` shows them (their refined preimages are close together).

Floats only (numpy): no result of this module is exact or certified; it is the ``numeric`` method.

>>> from symgeom.bezier import BezierSurface
>>> x, z = {(2, 0): 1, (0, 0): -1, (0, 1): "-1/2", (0, 2): 1}, {(3, 0): 1, (1, 0): -1, (1, 1): "-1/2"}
>>> S = BezierSurface.from_monomial([x, {(0, 1): 1}, z], (3, 2)).patch("-8/5", "3/2", -1, 1)
>>> res = surface_self_intersections(S, 1e-2)   # sheets u = +-sqrt(1 + v/2) of S cross along (v^2, v, 0)
>>> [(c.closed, bool(abs(c.points[:, 2]).max() < 1e-2)) for c in res.curves]
[(False, True)]
>>> chk = check_curves(S, res)
>>> bool(chk.max_residual < 1e-9 and chk.min_separation > 0.4)
True
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass, field
from functools import lru_cache
from math import sqrt
from typing import Any

import numpy as np

from symgeom.bezier.floateval import split_net
from symgeom.errors import InputError

EPS = 1e-12
"""Relative epsilon of the triangle-triangle test (times the size of the model)."""


@dataclass(frozen=True)
class IntersectionCurve:
    """One chained polyline of the self-intersection: 3-D points and, per point, the parameters (u, v) of its
    two preimages ``params_a`` and ``params_b`` (one on each sheet); ``closed`` if the polyline is a loop."""

    points: np.ndarray
    params_a: np.ndarray
    params_b: np.ndarray
    closed: bool

    @property
    def length(self) -> float:
        p = np.vstack([self.points, self.points[:1]]) if self.closed else self.points
        return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


@dataclass
class SelfIntersections:
    """The result of Alg. 3.3: the polylines and the counts of the sweep."""

    curves: list[IntersectionCurve]
    tolerance: float
    leaves: int
    triangles: int
    tested_pairs: int
    excluded_pairs: int
    segments: int
    stats: dict = field(default_factory=dict)

    def summary(self) -> dict:
        return {
            "curves": len(self.curves),
            "closed": sum(c.closed for c in self.curves),
            "points": sum(len(c.points) for c in self.curves),
            "length": round(sum(c.length for c in self.curves), 6),
            "leaves": self.leaves,
            "triangles": self.triangles,
            "tested_pairs": self.tested_pairs,
            "excluded_adjacent_pairs": self.excluded_pairs,
            "segments": self.segments,
        }


# ---------------------------------------------------------------------------------------------------------------
# surfaces as float Bezier patches
# ---------------------------------------------------------------------------------------------------------------
def _patches(surface: Any) -> list[tuple[tuple[float, float, float, float], np.ndarray]]:
    """(u0, u1, v0, v1) and the homogeneous float control net (weight first) of every Bezier patch."""
    from symgeom.analysis.offset_surface import SurfaceOffset, as_bspline_surface

    if isinstance(surface, SurfaceOffset):
        surface = surface.offset
    S = as_bspline_surface(surface)
    if S.dimension != 3:
        raise InputError("surface: self-intersections need a surface in 3-space")
    out = []
    for dom, P in S.bezier_patches():
        net = P.float_control_net()
        if not P.rational:
            net = np.concatenate([np.ones((*net.shape[:2], 1)), net], axis=2)
        if not (net[..., 0] > 0).all():
            raise InputError("surface: rational surfaces need positive weights")
        out.append((tuple(float(x) for x in dom), net))
    return out


@lru_cache(maxsize=64)
def _bilinear_weights(m: int, n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, m + 1)[:, None]
    t = np.linspace(0.0, 1.0, n + 1)[None, :]
    return np.stack([(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t], axis=-1)  # (m+1, n+1, 4)


def _flatness(Q: np.ndarray) -> tuple[float, float, float]:
    """(deviation bound of the two corner triangles, u-badness, v-badness) of a Cartesian control net Q."""
    m, n = Q.shape[0] - 1, Q.shape[1] - 1
    C = np.stack([Q[0, 0], Q[m, 0], Q[0, n], Q[m, n]])
    bil = _bilinear_weights(m, n) @ C
    tw = C[0] - C[1] - C[2] + C[3]
    twist = sqrt(float(tw @ tw))
    dev = sqrt(float(((Q - bil) ** 2).sum(axis=2).max())) + twist / 4
    du = float(((Q[2:] - 2 * Q[1:-1] + Q[:-2]) ** 2).sum(axis=2).max()) if m >= 2 else 0.0
    dv = float(((Q[:, 2:] - 2 * Q[:, 1:-1] + Q[:, :-2]) ** 2).sum(axis=2).max()) if n >= 2 else 0.0
    if du == dv:  # a twist-only or ruled net: split the longer side
        du = float(np.linalg.norm(C[1] - C[0]) + np.linalg.norm(C[3] - C[2]))
        dv = float(np.linalg.norm(C[2] - C[0]) + np.linalg.norm(C[3] - C[1]))
    return dev, du, dv


# ---------------------------------------------------------------------------------------------------------------
# IntersectPolyPoly: robust triangle-triangle intersection
# ---------------------------------------------------------------------------------------------------------------
def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a):
    n = sqrt(_dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n), n


def _plane_cut(T, dist) -> list:
    """The points where the triangle T meets the plane, given its vertices' snapped signed distances."""
    pts = [T[i] for i in range(3) if dist[i] == 0]
    for i, j in ((0, 1), (1, 2), (2, 0)):
        if dist[i] * dist[j] < 0:
            s = dist[i] / (dist[i] - dist[j])
            a, b = T[i], T[j]
            pts.append((a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])))
    return pts


def _signed(T, origin, n, eps: float) -> tuple | None:
    """Snapped signed distances of T's vertices from the plane (origin, n); None if all on one side (or all 0)."""
    d = [_dot(_sub(p, origin), n) for p in T]
    d = [0.0 if abs(x) < eps else x for x in d]
    if all(x > 0 for x in d) or all(x < 0 for x in d) or not any(d):
        return None
    return d


def intersect_triangles(A: Any, B: Any, eps: float) -> tuple[np.ndarray, np.ndarray] | None:
    """``IntersectPolyPoly`` for two triangles (3 x 3 arrays): the segment (p, q) where they cross, or None
    (disjoint, coplanar, or touching in a single point). Signed distances below ``eps`` count as zero.

    >>> A = np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0]])
    >>> B = np.array([[0.5, 0.5, -1], [0.5, 0.5, 1], [3, 0.5, 0]])
    >>> sorted(p.round(6).tolist() for p in intersect_triangles(A, B, 1e-12))
    [[0.5, 0.5, 0.0], [1.5, 0.5, 0.0]]
    """
    A = [tuple(map(float, p)) for p in A]
    B = [tuple(map(float, p)) for p in B]
    nA = _cross(_sub(A[1], A[0]), _sub(A[2], A[0]))
    nB = _cross(_sub(B[1], B[0]), _sub(B[2], B[0]))
    if _dot(nA, nA) <= eps**4 or _dot(nB, nB) <= eps**4:
        return None
    nA, _ = _unit(nA)
    nB, _ = _unit(nB)
    dA = _signed(A, B[0], nB, eps)
    if dA is None:
        return None
    dB = _signed(B, A[0], nA, eps)
    if dB is None:
        return None
    L = _cross(nA, nB)
    if _dot(L, L) <= eps * eps:
        return None
    pa, pb = _plane_cut(A, dA), _plane_cut(B, dB)
    if len(pa) < 2 or len(pb) < 2:
        return None
    sa = sorted(pa, key=lambda p: _dot(p, L))
    sb = sorted(pb, key=lambda p: _dot(p, L))
    lo = sa[0] if _dot(sa[0], L) >= _dot(sb[0], L) else sb[0]
    hi = sa[-1] if _dot(sa[-1], L) <= _dot(sb[-1], L) else sb[-1]
    if _dot(hi, L) - _dot(lo, L) <= eps * sqrt(_dot(L, L)):
        return None
    return np.array(lo), np.array(hi)


def _barycentric(T: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Least-squares barycentric coordinates (1 - s - t, s, t) of p in the triangle T."""
    e1, e2, r = T[1] - T[0], T[2] - T[0], p - T[0]
    a, b, c = e1 @ e1, e1 @ e2, e2 @ e2
    f, g = e1 @ r, e2 @ r
    det = a * c - b * b
    s, t = (c * f - b * g) / det, (a * g - b * f) / det
    return np.array([1 - s - t, s, t])


# ---------------------------------------------------------------------------------------------------------------
# Alg. 3.3
# ---------------------------------------------------------------------------------------------------------------
class _Triangles:
    """Growable arrays of the polygons: vertices, parameters, z range, bounding boxes, parameter cells."""

    def __init__(self) -> None:
        self.n = 0
        self.V = np.zeros((256, 3, 3))
        self.UV = np.zeros((256, 3, 2))
        self.cell = np.zeros((256, 4))

    def add(self, V: np.ndarray, UV: np.ndarray, cell: tuple) -> int:
        if self.n == len(self.V):
            for name in ("V", "UV", "cell"):
                a = getattr(self, name)
                setattr(self, name, np.concatenate([a, np.zeros_like(a)]))
        self.V[self.n], self.UV[self.n], self.cell[self.n] = V, UV, cell
        self.n += 1
        return self.n - 1


class _Active:
    """The active polygon list: indices and bounding boxes (lo, hi), removal done lazily in batches (a stale
    polygon lies wholly below the sweep height, so its box cannot meet a new polygon's)."""

    def __init__(self) -> None:
        self.n = 0
        self.idx = np.zeros(256, dtype=np.int64)
        self.box = np.zeros((256, 6))
        self.calls = 0

    def add(self, k: int, lo: np.ndarray, hi: np.ndarray) -> None:
        if self.n == len(self.idx):
            self.idx = np.concatenate([self.idx, np.zeros_like(self.idx)])
            self.box = np.concatenate([self.box, np.zeros_like(self.box)])
        self.idx[self.n] = k
        self.box[self.n, :3], self.box[self.n, 3:] = lo, hi
        self.n += 1

    def drop_below(self, z: float) -> None:
        self.calls += 1
        if self.calls % 64:
            return
        keep = np.nonzero(self.box[: self.n, 5] >= z)[0]
        m = len(keep)
        self.idx[:m], self.box[:m] = self.idx[keep], self.box[keep]
        self.n = m


def surface_self_intersections(
    surface: Any,
    tolerance: float,
    *,
    neighbourhood: float = 0.0,
    chain_tolerance: float | None = None,
    max_triangles: int = 400_000,
) -> SelfIntersections:
    """Alg. 3.3: the self-intersection curves of a Bezier or B-spline surface (or a
    :class:`~symgeom.analysis.offset_surface.SurfaceOffset`'s offset), as polylines.

    ``tolerance``: ``isFlat`` bound (model units); ``neighbourhood``: pairs of polygons whose parameter cells are
    closer than this (in the surface's parameters) are adjacent and skipped (0: only touching cells);
    ``chain_tolerance``: largest gap closed when chaining segments (default 4 x tolerance: T-junctions of the
    adaptive tessellation leave cracks up to about the flatness bound); ``max_triangles``: budget
    (:class:`~symgeom.errors.InputError` naming ``tolerance`` when exceeded)."""
    tau = float(tolerance)
    if not np.isfinite(tau) or tau <= 0:
        raise InputError(f"tolerance: must be a positive number, got {tolerance!r}")
    if not neighbourhood >= 0:
        raise InputError(f"neighbourhood: must be >= 0, got {neighbourhood!r}")
    chain = 4 * tau if chain_tolerance is None else float(chain_tolerance)
    patches = _patches(surface)
    allpts = np.concatenate([(H[..., 1:] / H[..., :1]).reshape(-1, 3) for _d, H in patches])
    scale = float(np.abs(allpts).max()) or 1.0
    eps = EPS * scale
    tri = _Triangles()
    counter = itertools.count()
    Q: list = []  # (minimum z, tie, kind, payload): kind 0 = subsurface, 1 = polygon
    for dom, H in patches:
        Qc = H[..., 1:] / H[..., :1]
        heapq.heappush(Q, (float(Qc[..., 2].min()), next(counter), 0, (H, dom)))
    act = _Active()
    segments: list[tuple] = []
    stats = {"tested": 0, "excluded": 0, "leaves": 0}

    def inter_active_list(k: int, z: float) -> None:
        T = tri.V[k]
        tlo, thi = T.min(axis=0), T.max(axis=0)
        if tlo[2] > z:
            heapq.heappush(Q, (float(tlo[2]), next(counter), 1, k))
            return
        act.drop_below(z)  # remove(P_i, P_active) when maximumZ(P_i) < z
        box = act.box[: act.n]
        hit = np.nonzero(((box[:, :3] <= thi + eps) & (box[:, 3:] >= tlo - eps)).all(axis=1))[0]
        if len(hit):
            others = act.idx[hit]
            c0, cs = tri.cell[k], tri.cell[others]
            gap = np.maximum(
                np.maximum(cs[:, 0] - c0[1], c0[0] - cs[:, 1]), np.maximum(cs[:, 2] - c0[3], c0[2] - cs[:, 3])
            )
            others = others[gap > neighbourhood + 1e-15]  # adjacent in parameter space: same patch neighbourhood
            if len(others):
                Vo = tri.V[others]
                shared = (np.abs(Vo[:, :, None, :] - T[None, None, :, :]).max(axis=3) <= eps).any(axis=(1, 2))
                others = others[~shared]  # sharing a vertex in 3-space: seams and collapsed edges
            stats["excluded"] += len(hit) - len(others)
            for j in others.tolist():
                stats["tested"] += 1
                seg = intersect_triangles(T, tri.V[j], eps)
                if seg is not None:
                    segments.append((k, j, seg[0], seg[1]))
        act.add(k, tlo, thi)

    while Q:
        zmin, _tie, kind, obj = heapq.heappop(Q)
        if kind == 1:
            inter_active_list(obj, zmin)
            continue
        H, (u0, u1, v0, v1) = obj
        Qc = H[..., 1:] / H[..., :1]
        dev, du, dv = _flatness(Qc)
        if dev <= tau:
            stats["leaves"] += 1
            m, n = Qc.shape[0] - 1, Qc.shape[1] - 1
            a, b, c, d = Qc[0, 0], Qc[m, 0], Qc[0, n], Qc[m, n]
            ua, ub, uc, ud = (u0, v0), (u1, v0), (u0, v1), (u1, v1)
            for V, UV in (((a, b, d), (ua, ub, ud)), ((a, d, c), (ua, ud, uc))):
                if tri.n >= max_triangles:
                    raise InputError(f"tolerance: {tau:g} needs more than {max_triangles} triangles; use a larger one")
                k = tri.add(np.array(V), np.array(UV), (u0, u1, v0, v1))
                inter_active_list(k, zmin)
        else:
            axis = 0 if du >= dv else 1
            A, B = split_net(H, 0.5, axis)
            if axis == 0:
                um = 0.5 * (u0 + u1)
                halves = ((A, (u0, um, v0, v1)), (B, (um, u1, v0, v1)))
            else:
                vm = 0.5 * (v0 + v1)
                halves = ((A, (u0, u1, v0, vm)), (B, (u0, u1, vm, v1)))
            for Hs, dom in halves:
                z = float((Hs[..., 3] / Hs[..., 0]).min())
                heapq.heappush(Q, (z, next(counter), 0, (Hs, dom)))
    curves = _chain(segments, tri, chain)
    return SelfIntersections(
        curves, tau, stats["leaves"], tri.n, stats["tested"], stats["excluded"], len(segments), stats
    )


# ---------------------------------------------------------------------------------------------------------------
# chaining
# ---------------------------------------------------------------------------------------------------------------
def _nearest_other(ends: np.ndarray, tol: float) -> np.ndarray:
    """For every endpoint (2 i, 2 i + 1: the ends of segment i) the nearest endpoint of another segment within
    ``tol`` (-1 if none), by a hash grid of cell size ``tol``."""
    cells: dict[tuple[int, int, int], list[int]] = {}
    keys = np.floor(ends / tol).astype(np.int64)
    for e, key in enumerate(map(tuple, keys.tolist())):
        cells.setdefault(key, []).append(e)
    best = np.full(len(ends), -1)
    steps = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
    for e, (x, y, z) in enumerate(keys.tolist()):
        near = [o for a, b, c in steps for o in cells.get((x + a, y + b, z + c), ()) if o // 2 != e // 2]
        if near:
            d = np.linalg.norm(ends[near] - ends[e], axis=1)
            i = int(np.argmin(d))
            if d[i] <= tol:
                best[e] = near[i]
    return best


def _chain(segments: list[tuple], tri: _Triangles, tol: float) -> list[IntersectionCurve]:
    """Join segments at mutually nearest endpoints (within ``tol``) into polylines, with both preimages."""
    if not segments:
        return []
    ends = np.array([[s[2], s[3]] for s in segments]).reshape(-1, 3)  # endpoint 2 i and 2 i + 1
    pre = []  # per endpoint: (params on triangle k's sheet, params on triangle j's sheet)
    for k, j, p, q in segments:
        for x in (p, q):
            ba, bb = _barycentric(tri.V[k], x), _barycentric(tri.V[j], x)
            pre.append((ba @ tri.UV[k], bb @ tri.UV[j]))
    best = _nearest_other(ends, tol)
    n = len(ends)
    partner = np.full(n, -1)
    for e in range(n):
        o = best[e]
        if o >= 0 and best[o] == e:
            partner[e] = o
    used = np.zeros(len(segments), dtype=bool)
    curves = []
    for s0 in range(len(segments)):
        if used[s0]:
            continue
        # walk back from s0 to a free end (or around a loop)
        e = 2 * s0
        start = e
        while partner[e] >= 0:
            o = partner[e]
            e = o ^ 1  # the other end of the segment holding o
            if e == start:
                break
        closed = partner[e] >= 0 and e == start
        order = []  # endpoints in walking order
        first = e
        while True:
            s = e // 2
            used[s] = True
            order += [e, e ^ 1]
            o = partner[e ^ 1]
            if o < 0 or o == first:
                break
            e = o
        pts, pa, pb = [], [], []
        prev_b = None
        for i, e in enumerate(order):
            if i % 2 == 0 and i > 0:
                continue  # the joined endpoint repeats the previous one
            a, b = pre[e]
            if prev_b is not None and np.linalg.norm(a - prev_b[0]) > np.linalg.norm(b - prev_b[0]):
                a, b = b, a  # keep each sheet's preimages on one side along the polyline
            pts.append(ends[e])
            pa.append(a)
            pb.append(b)
            prev_b = (a, b)
        P, A, B = np.array(pts), np.array(pa), np.array(pb)
        if closed and len(P) > 2:
            P, A, B = P[:-1], A[:-1], B[:-1]
        curves.append(IntersectionCurve(P, A, B, bool(closed)))
    curves.sort(key=lambda c: -c.length)
    return curves


# ---------------------------------------------------------------------------------------------------------------
# the independent check
# ---------------------------------------------------------------------------------------------------------------
class _Evaluator:
    """Float evaluation S(u, v) of a B-spline surface at arrays of parameters, through its Bezier patches."""

    def __init__(self, surface: Any) -> None:
        self.patches = _patches(surface)
        self.ub = np.unique([d[0] for d, _ in self.patches] + [d[1] for d, _ in self.patches])
        self.vb = np.unique([d[2] for d, _ in self.patches] + [d[3] for d, _ in self.patches])
        self.index = {(d[0], d[2]): (d, H) for d, H in self.patches}

    def __call__(self, uv: np.ndarray) -> np.ndarray:
        from symgeom.bezier.floateval import evaluate_points

        uv = np.atleast_2d(uv)
        u = np.clip(uv[:, 0], self.ub[0], self.ub[-1])
        v = np.clip(uv[:, 1], self.vb[0], self.vb[-1])
        iu = np.clip(np.searchsorted(self.ub, u, side="right") - 1, 0, len(self.ub) - 2)
        iv = np.clip(np.searchsorted(self.vb, v, side="right") - 1, 0, len(self.vb) - 2)
        out = np.zeros((len(u), 3))
        for key in set(zip(iu.tolist(), iv.tolist())):
            (u0, u1, v0, v1), H = self.index[(self.ub[key[0]], self.vb[key[1]])]
            sel = (iu == key[0]) & (iv == key[1])
            out[sel] = evaluate_points(H, True, [(u[sel] - u0) / (u1 - u0), (v[sel] - v0) / (v1 - v0)])
        return out


@dataclass(frozen=True)
class CurveCheck:
    """Measured errors of the found curves: ``max_gap`` = max |S(a) - S(b)| over the polyline vertices (the
    tessellation error); after Gauss-Newton on S(a) = S(b): ``max_residual``, ``max_moved`` (largest distance of a
    vertex from its refined 3-D point) and ``min_separation`` (smallest |a* - b*| in parameter space, > 0 for a
    genuine self-intersection); ``points`` vertices checked."""

    points: int
    max_gap: float
    max_residual: float
    max_moved: float
    min_separation: float


def check_curves(surface: Any, result: SelfIntersections, steps: int = 12) -> CurveCheck:
    """The independent check of :func:`surface_self_intersections` (see the module docstring)."""
    if not result.curves:
        return CurveCheck(0, 0.0, 0.0, 0.0, float("inf"))
    S = _Evaluator(surface)
    a = np.vstack([c.params_a for c in result.curves])
    b = np.vstack([c.params_b for c in result.curves])
    P = np.vstack([c.points for c in result.curves])
    gap = np.linalg.norm(S(a) - S(b), axis=1)
    x = np.hstack([a, b])
    h = 1e-7
    for _ in range(steps):
        F = S(x[:, :2]) - S(x[:, 2:])
        J = np.zeros((len(x), 3, 4))
        for i in range(4):
            dx = np.zeros(4)
            dx[i] = h
            xp, xm = x + dx, x - dx
            J[:, :, i] = ((S(xp[:, :2]) - S(xp[:, 2:])) - (S(xm[:, :2]) - S(xm[:, 2:]))) / (2 * h)
        x = x - np.einsum("nij,nj->ni", np.linalg.pinv(J), F)  # minimum-norm Gauss-Newton step
    res = np.linalg.norm(S(x[:, :2]) - S(x[:, 2:]), axis=1)
    moved = np.linalg.norm(S(x[:, :2]) - P, axis=1)
    sep = np.linalg.norm(x[:, :2] - x[:, 2:], axis=1)
    return CurveCheck(len(P), float(gap.max()), float(res.max()), float(moved.max()), float(sep.min()))


# ---------------------------------------------------------------------------------------------------------------
# offsets: the exact pre-test first
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class OffsetLoops:
    """:func:`offset_self_intersections`: the certified nu^ regions (3.9), whether they admit local loops, and
    the sweep's result (None when the pre-test excluded loops and global loops were not asked for)."""

    regions: Any
    local_loops_possible: bool
    sweep: SelfIntersections | None
    decided_by: str


def offset_self_intersections(
    offset: Any,
    tolerance: float,
    *,
    surface: Any = None,
    region_tolerance: Any = "1/32",
    global_loops: bool = False,
    **sweep_options: Any,
) -> OffsetLoops:
    """Self-intersection curves of an offset surface: the exact pre-test nu^ < 0 (eq. 3.9) first, Alg. 3.3 only
    if a flipped (or degenerate) region exists, or if ``global_loops`` (distant sheets can meet without any
    normal flip, so the pre-test says nothing about them). ``offset`` is a
    :class:`~symgeom.analysis.offset_surface.SurfaceOffset` (its surface is used) or an offset surface with
    ``surface`` given (same knot cells)."""
    from symgeom.analysis.offset_surface import SurfaceOffset, self_intersection_regions

    if isinstance(offset, SurfaceOffset):
        base, off = offset.surface, offset.offset
    else:
        if surface is None:
            raise InputError("surface: the original surface is needed for the nu pre-test")
        base, off = surface, offset
    R = self_intersection_regions(base, off, region_tolerance)
    labels = R.labels()
    possible = bool(labels.get("flipped") or labels.get("degenerate"))
    if not possible and not global_loops:
        return OffsetLoops(R, False, None, "nu^ >= 0 everywhere (certified): no local loop; sweep skipped")
    why = "nu^ < 0 somewhere: Alg. 3.3 sweep" if possible else "no flipped region; sweep for global loops"
    return OffsetLoops(R, possible, surface_self_intersections(off, tolerance, **sweep_options), why)


__all__ = [
    "CurveCheck",
    "IntersectionCurve",
    "OffsetLoops",
    "SelfIntersections",
    "check_curves",
    "intersect_triangles",
    "offset_self_intersections",
    "surface_self_intersections",
]
