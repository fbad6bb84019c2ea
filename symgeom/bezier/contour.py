"""Contouring of scalar Bezier surfaces by subdivision (Elber 1992, sec. 2.2.1, Alg. 2.1).

The zero set of a scalar surface S(u, v) (a contour S = level, eq. (2.15)-(2.16)) is isolated by recursive
subdivision of the exact coefficient grid. Each piece is classified, in this order:

1. all coefficients of one strict sign: no zero (convex hull) -- dropped;
2. all coefficients >= 0 (or <= 0) with some zero: zeros only where the boundary coefficients vanish; the
   piece is kept only if its boundary has zeros (then treated as below);
3. *simple* (Definition 2.1), certified exactly: the u- or v-derivative has control coefficients of one strict
   sign (so every isoline meets the zero set at most once) and the boundary has exactly two zeros, found by
   exact root isolation on the four boundary curves; such a patch holds one arc joining two boundary points;
4. smaller than the tolerance: a *singular* piece (saddle, tangency, several branches), marked, not chained;
5. otherwise subdivided at the midpoint of its longer side.

Simple patches are chained through their shared boundary points into polylines (the thesis's secant step is
replaced by exact bisection on the boundary curves, which cannot fail to converge). Coefficients must be in Q.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from flint import fmpq, fmpq_poly

from symgeom.errors import FieldError, InputError
from symgeom.exact.bernstein import bernstein_to_power
from symgeom.exact.coerce import to_rational
from symgeom.exact.realroots import isolate_roots, split_half
from symgeom.exact.vectors import sign


@dataclass
class ContourPatch:
    """A leaf of the subdivision that meets the contour: its exact domain [u0, u1] x [v0, v1], its kind
    ('simple', 'singular' or 'zero' for an identically vanishing piece) and, for simple patches, the two
    boundary points of its arc (floats)."""

    domain: tuple[fmpq, fmpq, fmpq, fmpq]
    kind: str
    crossings: list[tuple[float, float]] = field(default_factory=list)
    interior: list[tuple[float, float]] = field(default_factory=list)


@dataclass
class Contour:
    """Result of :func:`contour`: the patches, the chained polylines (float arrays of (u, v) rows), and the
    centres of singular patches (saddles and other points where branches meet)."""

    patches: list[ContourPatch]
    polylines: list[np.ndarray]
    singular_points: list[tuple[float, float]]
    subdivisions: int = 0

    @property
    def simple_patches(self) -> list[ContourPatch]:
        return [p for p in self.patches if p.kind == "simple"]


def _grid_of(surface, level: fmpq) -> list[list[fmpq]]:
    if not surface.is_scalar or surface.k != 2:
        raise InputError("contouring needs a scalar surface")
    if not surface.field.is_rational:
        raise FieldError(f"contouring needs coefficients in Q, not {surface.field}")
    net = surface.control_net()
    if surface.rational:
        for row in net:
            for p in row:
                if p[0] <= 0:
                    raise InputError("contouring a rational surface needs positive weights")
        return [[p[1] - level * p[0] for p in row] for row in net]
    return [[p[0] - level for p in row] for row in net]


def split_grid(g: list[list[Any]], direction: int, split=split_half) -> tuple[list[list[Any]], list[list[Any]]]:
    """The two halves of the coefficient grid g[i][j] of a patch split at the middle of u (0) or v (1)."""
    if direction == 1:
        halves = [split(row) for row in g]
        return [h[0] for h in halves], [h[1] for h in halves]
    cols = [split(list(col)) for col in zip(*g)]
    return [list(r) for r in zip(*(c[0] for c in cols))], [list(r) for r in zip(*(c[1] for c in cols))]


def _strict_sign(vals) -> int:
    s = None
    for x in vals:
        t = sign(x)
        if t == 0 or t != (s or t):
            return 0
        s = t
    return s or 0


def _edge_roots(coeffs: list[fmpq]) -> list | None:
    p = fmpq_poly(bernstein_to_power(coeffs))
    if p.is_zero():
        return None  # identically zero edge
    return isolate_roots(p, fmpq(0), fmpq(1))


def _edges(g, dom):
    """The four boundary edges: (coefficients, parametrization s -> point, perpendicular direction)."""
    u0, u1, v0, v1 = dom
    m, n = len(g) - 1, len(g[0]) - 1
    return [
        ([g[0][j] for j in range(n + 1)], lambda s: (u0, v0 + (v1 - v0) * s), 0),  # u = u0
        ([g[m][j] for j in range(n + 1)], lambda s: (u1, v0 + (v1 - v0) * s), 0),  # u = u1
        ([g[i][0] for i in range(m + 1)], lambda s: (u0 + (u1 - u0) * s, v0), 1),  # v = v0
        ([g[i][n] for i in range(m + 1)], lambda s: (u0 + (u1 - u0) * s, v1), 1),  # v = v1
    ]


def _boundary_points(g, dom, monotone_dir: int) -> list[tuple[fmpq, fmpq]] | None:
    """The boundary points of the arc of a piece monotone in ``monotone_dir`` (0: u, 1: v).

    Roots of even multiplicity on the edges across the monotone direction are isolated touching points of
    the zero set (the arc stays on the other side), not ends of an arc, and are skipped. Returns None when
    an edge vanishes identically."""
    pts: list[tuple[fmpq, fmpq]] = []
    for coeffs, at, across in _edges(g, dom):
        roots = _edge_roots(coeffs)
        if roots is None:
            return None
        for r in roots:
            if across == monotone_dir and r.multiplicity % 2 == 0:
                continue
            if r.is_exact:
                s = r.value
            else:
                r.refine(fmpq(1, 2**56))
                s = (r.lo + r.hi) / 2
            pt = at(s)
            if pt not in pts:
                pts.append(pt)
    return pts


def _zero_edges(g, dom) -> list[tuple[int, fmpq, fmpq, fmpq]]:
    """Identically vanishing edges of a piece as (axis, coordinate, start, end): axis 0 is a line u = c."""
    u0, u1, v0, v1 = dom
    out = []
    for (coeffs, _at, across), (axis, c, a, b) in zip(
        _edges(g, dom), [(0, u0, v0, v1), (0, u1, v0, v1), (1, v0, u0, u1), (1, v1, u0, u1)]
    ):
        del across
        if all(x == 0 for x in coeffs):
            out.append((axis, c, a, b))
    return out


def _monotone_direction(g) -> int | None:
    m, n = len(g) - 1, len(g[0]) - 1
    if m >= 1 and _strict_sign(g[i + 1][j] - g[i][j] for i in range(m) for j in range(n + 1)):
        return 0
    if n >= 1 and _strict_sign(g[i][j + 1] - g[i][j] for i in range(m + 1) for j in range(n)):
        return 1
    return None


def contour(
    surface, level: Any = 0, tolerance: Any = "1/64", max_patches: int = 100_000, interior_points: int = 1
) -> Contour:
    """Contour ``surface = level`` over the unit square (Elber 1992, Alg. 2.1, with certified simplicity).

    ``tolerance`` is the smallest side length of a piece before it is declared singular; ``interior_points``
    extra points per simple patch are placed on the arc by bisection (floats) to refine the polylines.
    Parts of the zero set lying on subdivision lines (found as identically vanishing edges of one-signed
    pieces) are returned as straight polylines.

    >>> from symgeom.bezier import BezierSurface
    >>> C = contour(BezierSurface([[[-1], [-1]], [[1], [1]]]))  # S(u, v) = 2 u - 1
    >>> len(C.polylines), C.polylines[0].tolist(), C.singular_points
    (1, [[0.5, 0.0], [0.5, 0.5], [0.5, 1.0]], [])
    """
    lev = to_rational(level, "level")
    tol = to_rational(tolerance, "tolerance")
    if tol <= 0:
        raise InputError("tolerance must be positive")
    grid = _grid_of(surface, lev)
    patches: list[ContourPatch] = []
    zero_edges: dict[tuple[int, fmpq], list[tuple[fmpq, fmpq]]] = {}
    stack = [((fmpq(0), fmpq(1), fmpq(0), fmpq(1)), grid)]
    count = 0
    while stack:
        dom, g = stack.pop()
        count += 1
        if count > max_patches:
            raise InputError(f"contouring exceeded {max_patches} pieces; increase tolerance")
        flat = [x for row in g for x in row]
        if _strict_sign(flat):
            continue  # 1. convex hull: no zero
        nonneg = all(x >= 0 for x in flat)
        nonpos = all(x <= 0 for x in flat)
        if nonneg and nonpos:
            patches.append(ContourPatch(dom, "zero"))
            continue
        if nonneg or nonpos:
            # 2. one-signed: zeros only on the boundary; keep edges that vanish identically
            for axis, c, a, b in _zero_edges(g, dom):
                zero_edges.setdefault((axis, c), []).append((a, b))
            continue
        u0, u1, v0, v1 = dom
        md = _monotone_direction(g)
        if md is not None:
            pts = _boundary_points(g, dom, md)
            if pts is not None and len(pts) == 2:
                patches.append(ContourPatch(dom, "simple", [(float(p[0]), float(p[1])) for p in pts]))
                continue
            if pts is not None and len(pts) == 0:
                continue  # monotone with no boundary zero: no zero inside
        if max(u1 - u0, v1 - v0) <= tol:
            patches.append(ContourPatch(dom, "singular"))
            continue
        if u1 - u0 >= v1 - v0:
            um = (u0 + u1) / 2
            a, b = split_grid(g, 0)
            stack.append(((um, u1, v0, v1), b))
            stack.append(((u0, um, v0, v1), a))
        else:
            vm = (v0 + v1) / 2
            a, b = split_grid(g, 1)
            stack.append(((u0, u1, vm, v1), b))
            stack.append(((u0, u1, v0, vm), a))
    if interior_points:
        _add_interior(surface, lev, patches, interior_points)
    for (axis, c), segs in zero_edges.items():
        for a, b in _merge_intervals(segs):
            p0 = (c, a) if axis == 0 else (a, c)
            p1 = (c, b) if axis == 0 else (b, c)
            dom = (c, c, a, b) if axis == 0 else (a, b, c, c)
            patches.append(ContourPatch(dom, "simple", [(float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1]))]))
    polylines = _chain(patches)
    singular = [
        (float((p.domain[0] + p.domain[1]) / 2), float((p.domain[2] + p.domain[3]) / 2))
        for p in patches
        if p.kind == "singular"
    ]
    return Contour(patches, polylines, singular, count)


def _merge_intervals(segs: list[tuple[fmpq, fmpq]]) -> list[tuple[fmpq, fmpq]]:
    out: list[tuple[fmpq, fmpq]] = []
    for a, b in sorted(segs):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _add_interior(surface, lev: fmpq, patches: list[ContourPatch], k: int) -> None:
    """Place k points on each simple arc: on lines between the two crossings, bisect the sign change."""
    levf = int(lev.p) / int(lev.q)
    for p in patches:
        if p.kind != "simple":
            continue
        (ua, va), (ub, vb) = p.crossings
        u0, u1, v0, v1 = (float(x) for x in p.domain)
        pts = []
        for s in range(1, k + 1):
            lam = s / (k + 1)
            # a line through the chord point, across the patch, perpendicular to the chord
            cu, cv = ua + lam * (ub - ua), va + lam * (vb - va)
            du, dv = -(vb - va), (ub - ua)
            norm = (du * du + dv * dv) ** 0.5
            if norm == 0:
                continue
            du, dv = du / norm, dv / norm
            tmax = _clip(cu, cv, du, dv, u0, u1, v0, v1)
            tmin = -_clip(cu, cv, -du, -dv, u0, u1, v0, v1)
            pt = _bisect_line(surface, levf, cu, cv, du, dv, tmin, tmax)
            if pt is not None:
                pts.append(pt)
        p.interior = pts


def _clip(cu, cv, du, dv, u0, u1, v0, v1) -> float:
    ts = []
    if du > 0:
        ts.append((u1 - cu) / du)
    elif du < 0:
        ts.append((u0 - cu) / du)
    if dv > 0:
        ts.append((v1 - cv) / dv)
    elif dv < 0:
        ts.append((v0 - cv) / dv)
    return max(0.0, min(ts)) if ts else 0.0


def _bisect_line(surface, levf, cu, cv, du, dv, tmin, tmax):
    def f(t):
        val = surface.evaluate(np.array([cu + t * du]), np.array([cv + t * dv]))
        return float(np.ravel(val)[0]) - levf

    fa, fb = f(tmin), f(tmax)
    if fa == 0:
        return (cu + tmin * du, cv + tmin * dv)
    if fb == 0:
        return (cu + tmax * du, cv + tmax * dv)
    if (fa > 0) == (fb > 0):
        return None
    a, b = tmin, tmax
    for _ in range(60):
        m = 0.5 * (a + b)
        fm = f(m)
        if fm == 0:
            a = b = m
            break
        if (fm > 0) == (fa > 0):
            a, fa = m, fm
        else:
            b = m
    t = 0.5 * (a + b)
    return (cu + t * du, cv + t * dv)


def _chain(patches: list[ContourPatch]) -> list[np.ndarray]:
    """Join simple patches that share a boundary point into polylines."""
    simple = [p for p in patches if p.kind == "simple"]
    eps = 1e-9
    buckets: dict[tuple[int, int], list[tuple[int, int]]] = {}

    def key(pt):
        return (round(pt[0] / eps), round(pt[1] / eps))

    for i, p in enumerate(simple):
        for e, pt in enumerate(p.crossings):
            buckets.setdefault(key(pt), []).append((i, e))

    def neighbours(pt):
        k0 = key(pt)
        out = []
        for du in (-1, 0, 1):
            for dv in (-1, 0, 1):
                out += buckets.get((k0[0] + du, k0[1] + dv), [])
        return out

    used = [False] * len(simple)
    lines = []
    for start in range(len(simple)):
        if used[start]:
            continue
        used[start] = True
        p = simple[start]
        chain = [p.crossings[0], *p.interior, p.crossings[1]]
        # extend forward from the end, then backward from the start
        for direction in (1, 0):
            while True:
                end = chain[-1] if direction == 1 else chain[0]
                nxt = None
                for i, e in neighbours(end):
                    if not used[i]:
                        nxt = (i, e)
                        break
                if nxt is None:
                    break
                i, e = nxt
                used[i] = True
                q = simple[i]
                seg = [q.crossings[e], *(q.interior if e == 0 else q.interior[::-1]), q.crossings[1 - e]]
                if direction == 1:
                    chain.extend(seg[1:])
                else:
                    chain[:0] = seg[::-1][:-1]
        lines.append(np.array(chain, dtype=float))
    return lines


__all__ = ["Contour", "ContourPatch", "contour", "split_grid"]
