"""Bezier and B-spline surfaces as faces: robust closest-point projection (foot points).

**Subdivision start** (the right foot, not a local one): branch and bound over the Bezier patches. A patch with
positive weights lies in the box of its control points (a lower bound of the distance) and its corners lie on it
(an upper bound); patches are split at 1/2 in the longer direction, best first, pruned by the best distance found,
and small ones start Newton; the foot carries ``lower_bound_elsewhere``. **Newton with safeguards** for
(S - p) . S_u = (S - p) . S_v = 0: the Hessian when positive definite, else a Levenberg-Marquardt shift;
Armijo backtracking; steps clipped to the domain enlarged by a margin, so that a foot just outside the domain is
reported (``excess > 0``), not clamped: that is how a march notices the boundary.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from symgeom import io
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError
from symgeom.numeric.context import FLOAT, cross, dot, norm, scale, sub
from symgeom.numeric.evaluate import SurfaceEvaluator
from symgeom.numeric.faces import Face, Foot, FootError

MARGIN = 0.25
"""Newton may leave the domain by this fraction of its size (extension of the end pieces)."""


def check_marchable(surface: BezierSurface | BSplineSurface, label: str) -> None:
    """Refuse, exactly and before any float, a surface the marcher cannot project onto: a point or a curve
    (F_u x F_v = 0 identically) or a rational one whose weight vanishes in its domain; isolated singular points pass."""
    patches = [(None, surface)] if isinstance(surface, BezierSurface) else surface.bezier_patches()
    for dom, S in patches:
        if S.field.params or S.field.has_imaginary_unit:
            return  # not a real numeric surface: the evaluator refuses it
        where = (
            label
            if dom is None or len(patches) == 1
            else f"{label}, knot cell [{dom[0]}, {dom[1]}] x [{dom[2]}, {dom[3]}]"
        )
        SurfaceAnalysis(S).check_surface(where)


class ParametricFace(Face):
    """A Bezier or B-spline surface (polynomial or rational) with orientation +1 (normal along S_u x S_v)
    or -1; the domain is its parameter rectangle.

    >>> square = ParametricFace(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]))   # z = 0
    >>> ft = square.foot((0.25, 0.5, 2.0), FLOAT)
    >>> ft.point, ft.normal, ft.distance
    ((0.25, 0.5, 0.0), (0.0, 0.0, 1.0), 2.0)
    """

    kind = "parametric"

    def __init__(self, surface: BezierSurface | BSplineSurface, orientation: int = 1, label: str | None = None):
        if orientation not in (1, -1):
            raise InputError(f"orientation must be 1 (normal S_u x S_v) or -1, got {orientation!r}")
        self.surface = surface
        self.orientation = orientation
        self.label = label or ("bezier-surface" if isinstance(surface, BezierSurface) else "bspline-surface")
        check_marchable(surface, self.label)
        self.ev = SurfaceEvaluator(surface)
        u0, u1, v0, v1 = self.ev.domain
        self.domain = (u0, u1, v0, v1)
        self._nets = None
        self._scale = None

    # -- basic evaluation ------------------------------------------------------------------------------------
    def evaluate(self, params, ctx):
        S, Su, Sv, *_rest = self.ev.derivatives(params[0], params[1], ctx)
        return S, self._normal(Su, Sv, params, ctx)

    def _normal(self, Su, Sv, params, ctx) -> tuple:
        """The oriented unit normal from the partial derivatives."""
        N = cross(Su, Sv)
        nn = norm(ctx, N)
        if nn == 0:
            raise FootError(f"the surface normal is undefined at (u, v) = ({float(params[0])}, {float(params[1])})")
        return scale(self.orientation / nn, N)

    def excess_at(self, point, params) -> float:
        u0, u1, v0, v1 = self.domain
        u, v = float(params[0]), float(params[1])
        return max((u0 - u) / (u1 - u0), (u - u1) / (u1 - u0), (v0 - v) / (v1 - v0), (v - v1) / (v1 - v0))

    def samples(self, n, ctx):
        u0, u1, v0, v1 = self.domain
        us = [u0 + (u1 - u0) * i / (n - 1) for i in range(n)]
        vs = [v0 + (v1 - v0) * j / (n - 1) for j in range(n)]
        return [[((u, v), self.ev.point(u, v, ctx)) for v in vs] for u in us]

    def scale(self) -> float:
        if self._scale is None:
            pts = np.array([p for row in self.samples(5, FLOAT) for _q, p in row])
            self._scale = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))) or 1.0
        return self._scale

    def describe(self) -> dict:
        d = io.to_dict(self.surface)
        d["orientation"] = self.orientation
        return d

    # -- curvature -------------------------------------------------------------------------------------------------
    def curvatures(self, foot, ctx):
        u, v = foot.params
        _S, Su, Sv, Suu, Suv, Svv = self.ev.derivatives(u, v, ctx)
        n = foot.normal
        E, F, G = dot(Su, Su), dot(Su, Sv), dot(Sv, Sv)
        L, M, N = dot(Suu, n), dot(Suv, n), dot(Svv, n)
        det = E * G - F * F
        K = (L * N - M * M) / det
        H = (E * N - 2 * F * M + G * L) / (2 * det)
        disc = H * H - K
        disc = disc if disc > 0 else 0 * disc
        r = ctx.sqrt(disc)
        return (H - r, H + r)

    # -- foot points ---------------------------------------------------------------------------------------------
    def foot(self, p, ctx, hint=None) -> Foot:
        if hint is None or hint.params is None:
            return self.global_foot(p, ctx)
        return self.newton(p, hint.params, ctx)

    def newton(self, p, start, ctx, max_iter: int = 60) -> Foot:
        """Safeguarded Newton iteration from ``start`` = (u, v) for the closest point to p."""
        u0, u1, v0, v1 = self.domain
        lo_u, hi_u = u0 - MARGIN * (u1 - u0), u1 + MARGIN * (u1 - u0)
        lo_v, hi_v = v0 - MARGIN * (v1 - v0), v1 + MARGIN * (v1 - v0)
        u, v = ctx.num(start[0]), ctx.num(start[1])
        D = self.ev.derivatives(u, v, ctx)
        r = sub(D[0], p)
        f = dot(r, r) / 2
        tol = 16 * ctx.eps
        it = 0
        for it in range(1, max_iter + 1):
            _S, Su, Sv, Suu, Suv, Svv = D
            gu, gv = dot(r, Su), dot(r, Sv)
            huu = dot(Su, Su) + dot(r, Suu)
            huv = dot(Su, Sv) + dot(r, Suv)
            hvv = dot(Sv, Sv) + dot(r, Svv)
            # convergence: r is normal to the surface to working precision
            su2, sv2 = dot(Su, Su), dot(Sv, Sv)
            rr = dot(r, r)
            if gu * gu <= (tol**2) * su2 * (rr + tol) and gv * gv <= (tol**2) * sv2 * (rr + tol):
                break
            det = huu * hvv - huv * huv
            mu = 0 * huu
            if not (huu > 0 and det > 0):
                mu = abs(huu) + abs(hvv) + abs(huv) + (su2 + sv2) * ctx.const("1e-3")
            a, b, c = huu + mu, huv, hvv + mu
            det = a * c - b * b
            du = -(c * gu - b * gv) / det
            dv = -(a * gv - b * gu) / det
            slope = gu * du + gv * dv
            # rounding level of f: near the foot the predicted decrease drops below it, and a strict descent
            # test would then refuse good Newton steps (the gradient would stall at ~1e-8)
            noise = 8 * ctx.eps * (ctx.sqrt(rr) * ctx.sqrt(dot(_S, _S) + dot(p, p)) + rr)
            step = 1
            accepted = False
            for _ in range(40):
                un = min(max(u + step * du, lo_u), hi_u)
                vn = min(max(v + step * dv, lo_v), hi_v)
                Dn = self.ev.derivatives(un, vn, ctx)
                rn = sub(Dn[0], p)
                fn = dot(rn, rn) / 2
                if fn <= f + ctx.const("1e-4") * step * slope or fn <= f + noise:
                    accepted = True
                    break
                step /= 2
            if not accepted:
                break
            moved = abs(un - u) + abs(vn - v)
            u, v, D, r, f = un, vn, Dn, rn, fn
            if moved <= tol * (1 + abs(u) + abs(v)) and it > 1:
                break
        return self._make_foot(p, u, v, D, ctx, it)

    def _make_foot(self, p, u, v, D, ctx, iterations) -> Foot:
        S, n = D[0], self._normal(D[1], D[2], (u, v), ctx)
        return Foot(p, S, n, dot(sub(p, S), n), (u, v), self.excess_at(S, (u, v)), iterations)

    # -- global projection -------------------------------------------------------------------------------------
    def _float_nets(self):
        """Homogeneous float control nets (w, w x, w y, w z) of the Bezier patches, with their boxes."""
        if self._nets is None:
            nets = []
            for box, S in self.ev.cells:
                arr = S.float_control_net()
                if not S.rational:
                    arr = np.concatenate([np.ones((*arr.shape[:-1], 1)), arr], axis=-1)
                nets.append((tuple(float(x) for x in box), arr))
            self._nets = nets
        return self._nets

    def global_foot(self, p, ctx, leaf_fraction: float = 1 / 8, max_nodes: int = 4000) -> Foot:
        """Branch and bound over the Bezier patches, then Newton (in ``ctx``) from the best basins."""
        pf = np.array([float(x) for x in p])
        u0, u1, v0, v1 = self.domain
        heap: list = []
        counter = 0
        best_d = math.inf
        best: Foot | None = None
        for box, net in self._float_nets():
            lb, ub = _bounds(net, pf)
            heapq.heappush(heap, (lb, counter, box, net))
            counter += 1
            best_d = min(best_d, ub)
        nodes = 0
        starts = []
        scale_len = self.scale()
        while heap and nodes < max_nodes:
            lb, _c, box, net = heapq.heappop(heap)
            nodes += 1
            if lb > best_d + 1e-12 * scale_len:
                heapq.heappush(heap, (lb, _c, box, net))
                break
            a0, a1, b0, b1 = box
            small = (a1 - a0) <= leaf_fraction * (u1 - u0) and (b1 - b0) <= leaf_fraction * (v1 - v0)
            if small or _diameter(net) <= 0.05 * max(lb, 1e-6 * scale_len):
                uv = ((a0 + a1) / 2, (b0 + b1) / 2)
                if best is not None and _inside(best.params, box):
                    continue
                ft = self._clamped_newton(p, uv, ctx)
                starts.append(uv)
                if best is None or float(abs(ft.gap())) < float(best.gap()):
                    best = ft
                best_d = min(best_d, float(best.gap()))
                continue
            for child_box, child in _split(box, net):
                clb, cub = _bounds(child, pf)
                best_d = min(best_d, cub)
                if clb <= best_d + 1e-12 * scale_len:
                    heapq.heappush(heap, (clb, counter, child_box, child))
                    counter += 1
        if best is None:
            # all patches pruned by a corner: start Newton at the best corner
            best = self._best_corner_newton(p, ctx)
        best.extra["lower_bound_elsewhere"] = heap[0][0] if heap else math.inf
        best.extra["newton_starts"] = len(starts)
        best.extra["nodes"] = nodes
        return best

    def _best_corner_newton(self, p, ctx) -> Foot:
        pf = np.array([float(x) for x in p])
        bestd, bestuv = math.inf, None
        for (a0, a1, b0, b1), net in self._float_nets():
            for (i, j), uv in (((0, 0), (a0, b0)), ((-1, 0), (a1, b0)), ((0, -1), (a0, b1)), ((-1, -1), (a1, b1))):
                w = net[i, j, 0]
                d = float(np.linalg.norm(net[i, j, 1:] / w - pf))
                if d < bestd:
                    bestd, bestuv = d, uv
        return self._clamped_newton(p, bestuv, ctx)

    def _clamped_newton(self, p, uv, ctx) -> Foot:
        """Newton from uv; a result outside the domain is replaced by the closest boundary point
        (the global closest point of the bounded surface)."""
        ft = self.newton(p, uv, ctx)
        if ft.excess <= 1e-12:
            return ft
        # the unconstrained minimum is outside: minimize on the four edges (1-D Newton / golden section)
        return self._boundary_min(p, ft, ctx)

    def _boundary_min(self, p, ft, ctx) -> Foot:
        u0, u1, v0, v1 = self.domain
        best = None
        for fixed, value in ((0, u0), (0, u1), (1, v0), (1, v1)):
            lo, hi = (v0, v1) if fixed == 0 else (u0, u1)
            xs = np.linspace(lo, hi, 33)
            k = int(np.argmin([self._dist2(p, fixed, value, x) for x in xs]))
            a, b = xs[max(k - 1, 0)], xs[min(k + 1, len(xs) - 1)]
            for _ in range(60):  # golden section on the bracket
                m1, m2 = a + (b - a) * 0.381966, a + (b - a) * 0.618034
                f1 = self._dist2(p, fixed, value, m1)
                f2 = self._dist2(p, fixed, value, m2)
                if f1 < f2:
                    b = m2
                else:
                    a = m1
            x = (a + b) / 2
            uv = (value, x) if fixed == 0 else (x, value)
            D = self.ev.derivatives(ctx.num(uv[0]), ctx.num(uv[1]), ctx)
            cand = self._make_foot(p, ctx.num(uv[0]), ctx.num(uv[1]), D, ctx, 0)
            cand.excess = 0.0
            cand.extra["on_boundary"] = True
            if best is None or float(cand.gap()) < float(best.gap()):
                best = cand
        return best

    def _dist2(self, p, fixed, value, x):
        uv = (value, x) if fixed == 0 else (x, value)
        q = self.ev.point(uv[0], uv[1], FLOAT)
        return sum((float(a) - float(b)) ** 2 for a, b in zip(q, p))


def _bounds(net: np.ndarray, p: np.ndarray) -> tuple[float, float]:
    """(lower bound, upper bound) of the distance from p to a Bezier patch with homogeneous net."""
    w = net[..., 0]
    pts = net[..., 1:] / w[..., None]
    corners = pts[[0, 0, -1, -1], [0, -1, 0, -1]]
    ub = float(np.min(np.linalg.norm(corners - p, axis=1)))
    if np.any(w <= 0):
        return 0.0, ub
    lo, hi = pts.reshape(-1, 3).min(axis=0), pts.reshape(-1, 3).max(axis=0)
    gap = np.maximum(np.maximum(lo - p, p - hi), 0.0)
    return float(np.linalg.norm(gap)), ub


def _diameter(net: np.ndarray) -> float:
    w = net[..., 0]
    if np.any(w <= 0):
        return math.inf
    pts = (net[..., 1:] / w[..., None]).reshape(-1, 3)
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def _split(box, net):
    """De Casteljau at 1/2 in the direction of larger control-net extent."""
    a0, a1, b0, b1 = box
    w = net[..., 0:1]
    pts = net[..., 1:] / np.where(w == 0, 1, w)
    ext_u = float(np.max(np.linalg.norm(np.diff(pts, axis=0), axis=-1))) if net.shape[0] > 1 else 0.0
    ext_v = float(np.max(np.linalg.norm(np.diff(pts, axis=1), axis=-1))) if net.shape[1] > 1 else 0.0
    axis = 0 if ext_u >= ext_v else 1
    left, right = _decasteljau_half(net, axis)
    if axis == 0:
        m = (a0 + a1) / 2
        return [((a0, m, b0, b1), left), ((m, a1, b0, b1), right)]
    m = (b0 + b1) / 2
    return [((a0, a1, b0, m), left), ((a0, a1, m, b1), right)]


def _decasteljau_half(net: np.ndarray, axis: int):
    c = np.moveaxis(net, axis, 0).copy()
    n = c.shape[0] - 1
    left = [c[0].copy()]
    right = [c[n].copy()]
    for _ in range(n):
        c = (c[:-1] + c[1:]) / 2
        left.append(c[0].copy())
        right.append(c[-1].copy())
    L = np.moveaxis(np.array(left), 0, axis)
    R = np.moveaxis(np.array(right[::-1]), 0, axis)
    return L, R


def _inside(params, box) -> bool:
    a0, a1, b0, b1 = box
    u, v = float(params[0]), float(params[1])
    return a0 <= u <= a1 and b0 <= v <= b1


__all__ = ["MARGIN", "ParametricFace"]
