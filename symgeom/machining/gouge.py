"""Certified gouge check of tool moves against the whole untrimmed surface (Elber 1992, eq. (5.2)).

A move of a ball of radius R whose centre runs along the segment AB is gouge-free when
||T_c - S_i(u, v)|| >= R for every centre T_c on AB and every (u, v) of the *untrimmed* domain of every patch S_i
(5.2). :class:`GougeChecker` certifies a lower bound of  min over AB and S  of the distance, by branch and bound
on pairs (piece of the segment, tile of the surface):

* the tiles form a quadtree of Bezier subpatches (de Casteljau halving at 1/2 in u and v), built lazily and kept
  for every later query; each tile lies in the convex hull of its control points (rational patches: Cartesian
  control points, all weights positive), hence in its axis-aligned box and in the cylinder-slab
  {x : a <= <e, x> <= b, |(x - m) - <e, x - m> e| <= rho}, e the tile's approximate unit normal;
* the lower bound of a pair is the larger of the box distance (segment box to tile box) and
  sqrt(g_a^2 + g_r^2) with g_a the gap between the segment's and the slab's projections on e and g_r the gap of
  the segment's projection on the plane orthogonal to e to the disc of radius rho;
* a pair whose bound is below the required clearance is split: the tile when it is larger than the segment
  piece, else the piece; a pair with a tile corner (a true surface point) closer than required proves a gouge.

The bounds are computed in doubles from exactly converted control points; every bound is lowered by
MARGIN = 2^-36 (1 + scale) (scale: the largest coordinate), far above the rounding error of the de Casteljau
steps and the vector operations at the depths used, so the result is a certified lower bound.

>>> from symgeom.bezier import BezierSurface
>>> plane = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
>>> g = GougeChecker(plane)
>>> r = g.check([[0.2, 0.5, 1.0]], [[0.8, 0.5, 1.0]], [0.999])
>>> bool(r.ok[0]), round(float(r.clearance[0]), 6)
(True, 1.0)
>>> bool(g.check([[0.2, 0.5, 0.5]], [[0.8, 0.5, 0.5]], [0.999]).gouge[0])
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier.floateval import split_net
from symgeom.errors import InputError

MAX_DEPTH = 22
"""Deepest quadtree level below a Bezier patch."""
MIN_PIECE = 1e-7
"""Shortest segment piece (relative to the scale) that is still halved."""
BATCH = 1500
"""Segments checked together (bounds the memory of the pair arrays)."""
MAX_PAIRS = 4_000_000
"""A batch whose pair list grows beyond this stops refining; its undecided segments count as not certified."""


@dataclass
class GougeResult:
    """Per segment: ``clearance`` a certified lower bound of the distance from the segment to the surface (or of
    a piece of it, when not ok), ``ok`` (clearance >= required), ``gouge`` (a surface point was found closer than
    required: a real gouge, not only an uncertified bound)."""

    clearance: np.ndarray
    ok: np.ndarray
    gouge: np.ndarray


def _cartesian(nets: np.ndarray, rational: bool) -> np.ndarray:
    if not rational:
        return nets
    return nets[..., 1:] / nets[..., :1]


class GougeChecker:
    """Branch and bound distances from segments to every patch of a surface (module docstring)."""

    def __init__(self, surface: Any):
        S = as_bspline_surface(surface)
        self.rational = bool(S.rational)
        groups: dict[tuple[int, int], list[np.ndarray]] = {}
        for _, P in S.bezier_patches():
            net = np.array(P.float_control_net(), dtype=float)
            if net.shape[-1] != (4 if self.rational else 3):
                raise InputError("the gouge check needs a surface in 3-space")
            if self.rational and not np.all(net[..., 0] > 0):
                raise InputError("the gouge check needs positive weights (convex hull property)")
            groups.setdefault(net.shape[:2], []).append(net)
        if len(groups) != 1:  # pragma: no cover - bezier_patches of one B-spline share the bidegree
            raise InputError("patches of different bidegrees")
        nets = np.stack(next(iter(groups.values())))
        cart = _cartesian(nets, self.rational)
        self.scale = max(1.0, float(np.max(np.abs(cart))))
        self.margin = 2.0**-36 * (1 + self.scale)
        self.nets = nets
        self.depth = np.zeros(len(nets), dtype=np.int64)
        self.child = -np.ones(len(nets), dtype=np.int64)
        self._bounds(0, len(nets))
        self.roots = np.arange(len(nets))

    # -- tiles ------------------------------------------------------------------------------------------------
    def _bounds(self, i0: int, i1: int) -> None:
        C = _cartesian(self.nets[i0:i1], self.rational)
        K = C.shape[0]
        pts = C.reshape(K, -1, 3)
        lo, hi = pts.min(axis=1), pts.max(axis=1)
        d1 = C[:, -1, -1] - C[:, 0, 0]
        d2 = C[:, 0, -1] - C[:, -1, 0]
        e = np.cross(d1, d2)
        ne = np.linalg.norm(e, axis=1)
        bad = ne == 0
        e[bad] = (0.0, 0.0, 1.0)
        ne[bad] = 1.0
        e = e / ne[:, None]
        proj = np.einsum("kpd,kd->kp", pts, e)
        a, b = proj.min(axis=1), proj.max(axis=1)
        m = pts.mean(axis=1)
        rel = pts - m[:, None, :]
        perp = rel - np.einsum("kpd,kd->kp", rel, e)[..., None] * e[:, None, :]
        rho = np.sqrt(np.max(np.sum(perp * perp, axis=-1), axis=1))
        corners = np.stack([C[:, 0, 0], C[:, -1, 0], C[:, 0, -1], C[:, -1, -1]], axis=1)
        arrays = {"lo": lo, "hi": hi, "e": e, "a": a, "b": b, "m": m, "rho": rho, "corners": corners}
        if i0 == 0:
            self.t = arrays
        else:
            for k, v in arrays.items():
                self.t[k] = np.concatenate([self.t[k][:i0], v])

    def _children(self, nodes: np.ndarray) -> np.ndarray:
        """First child id (4 consecutive) of each node, creating missing children in one batch."""
        need = np.unique(nodes[self.child[nodes] < 0])
        if len(need):
            L, Rr = split_net(self.nets[need], 0.5, 1)
            halves = np.concatenate([L, Rr])  # (2K, ...)
            sw = np.swapaxes(halves, 1, 2)
            A, B = split_net(sw, 0.5, 1)
            kids = np.swapaxes(np.stack([A, B], axis=1), 2, 3)  # (2K, 2, m+1, n+1, d)
            K = len(need)
            kids = kids.reshape(2, K, 2, *kids.shape[2:]).transpose(1, 0, 2, 3, 4, 5).reshape(4 * K, *kids.shape[2:])
            i0 = len(self.nets)
            self.nets = np.concatenate([self.nets, kids])
            self.depth = np.concatenate([self.depth, np.repeat(self.depth[need] + 1, 4)])
            self.child = np.concatenate([self.child, -np.ones(4 * K, dtype=np.int64)])
            self.child[need] = i0 + 4 * np.arange(K)
            self._bounds(i0, len(self.nets))
        return self.child[nodes]

    # -- bounds -----------------------------------------------------------------------------------------------
    def _lower(self, P0: np.ndarray, P1: np.ndarray, nodes: np.ndarray) -> np.ndarray:
        t = self.t
        lo, hi = t["lo"][nodes], t["hi"][nodes]
        slo, shi = np.minimum(P0, P1), np.maximum(P0, P1)
        gap = np.maximum(0.0, np.maximum(lo - shi, slo - hi))
        lb1 = np.sqrt(np.sum(gap * gap, axis=1))
        e = t["e"][nodes]
        p0, p1 = np.sum(P0 * e, axis=1), np.sum(P1 * e, axis=1)
        ga = np.maximum(0.0, np.maximum(t["a"][nodes] - np.maximum(p0, p1), np.minimum(p0, p1) - t["b"][nodes]))
        m = t["m"][nodes]
        r0 = P0 - m
        r0 = r0 - np.sum(r0 * e, axis=1)[:, None] * e
        r1 = P1 - m
        r1 = r1 - np.sum(r1 * e, axis=1)[:, None] * e
        dr = r1 - r0
        dd = np.sum(dr * dr, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            lam = np.where(dd > 0, -np.sum(r0 * dr, axis=1) / np.where(dd > 0, dd, 1.0), 0.0)
        lam = np.clip(lam, 0.0, 1.0)
        closest = r0 + lam[:, None] * dr
        gr = np.maximum(0.0, np.sqrt(np.sum(closest * closest, axis=1)) - t["rho"][nodes])
        lb2 = np.sqrt(ga * ga + gr * gr)
        return np.maximum(lb1, lb2) - self.margin

    def _corner_distance(self, P0: np.ndarray, P1: np.ndarray, nodes: np.ndarray) -> np.ndarray:
        """Distance from each segment piece to the nearest corner of its tile (a true surface point)."""
        c = self.t["corners"][nodes]  # (K, 4, 3)
        d = (P1 - P0)[:, None, :]
        w = c - P0[:, None, :]
        dd = np.sum(d * d, axis=2)
        with np.errstate(invalid="ignore", divide="ignore"):
            lam = np.where(dd > 0, np.sum(w * d, axis=2) / np.where(dd > 0, dd, 1.0), 0.0)
        lam = np.clip(lam, 0.0, 1.0)
        diff = w - lam[..., None] * d
        return np.sqrt(np.min(np.sum(diff * diff, axis=2), axis=1))

    # -- queries ----------------------------------------------------------------------------------------------
    def check(self, starts: Any, ends: Any, required: Any) -> GougeResult:
        """Certify, for each segment starts[i] -> ends[i] (ball centres), distance >= required[i]."""
        A = np.asarray(starts, dtype=float).reshape(-1, 3)
        B = np.asarray(ends, dtype=float).reshape(-1, 3)
        req = np.broadcast_to(np.asarray(required, dtype=float), (len(A),)).copy()
        clear = np.full(len(A), np.inf)
        ok = np.ones(len(A), dtype=bool)
        gouge = np.zeros(len(A), dtype=bool)
        for s0 in range(0, len(A), BATCH):
            sl = slice(s0, min(len(A), s0 + BATCH))
            c, o, g = self._check_batch(A[sl], B[sl], req[sl])
            clear[sl], ok[sl], gouge[sl] = c, o, g
        return GougeResult(clear, ok, gouge)

    def _check_batch(self, A: np.ndarray, B: np.ndarray, req: np.ndarray):
        n = len(A)
        clear = np.full(n, np.inf)
        failed = np.zeros(n, dtype=bool)
        gouge = np.zeros(n, dtype=bool)
        nr = len(self.roots)
        seg = np.repeat(np.arange(n), nr)
        node = np.tile(self.roots, n)
        t0 = np.zeros(len(seg))
        t1 = np.ones(len(seg))
        D = B - A
        length = np.sqrt(np.sum(D * D, axis=1))
        while len(seg):
            keep = ~failed[seg]
            seg, node, t0, t1 = seg[keep], node[keep], t0[keep], t1[keep]
            if not len(seg):
                break
            P0 = A[seg] + t0[:, None] * D[seg]
            P1 = A[seg] + t1[:, None] * D[seg]
            lb = self._lower(P0, P1, node)
            done = lb >= req[seg]
            np.minimum.at(clear, seg[done], lb[done])
            open_ = ~done
            if not np.any(open_):
                break
            seg, node, t0, t1, P0, P1, lb = (x[open_] for x in (seg, node, t0, t1, P0, P1, lb))
            real = self._corner_distance(P0, P1, node) < req[seg]
            if np.any(real):
                gouge[seg[real]] = True
                failed[seg[real]] = True
                np.minimum.at(clear, seg[real], lb[real])
            piece = (t1 - t0) * length[seg]
            tile = np.sqrt(np.sum((self.t["hi"][node] - self.t["lo"][node]) ** 2, axis=1))
            at_bottom = self.depth[node] >= MAX_DEPTH
            split_piece = ((piece > tile) | at_bottom) & (piece > MIN_PIECE * self.scale)
            stuck = at_bottom & ~split_piece
            if np.any(stuck) or len(seg) > MAX_PAIRS:
                which = stuck if len(seg) <= MAX_PAIRS else np.ones(len(seg), dtype=bool)
                failed[seg[which]] = True
                np.minimum.at(clear, seg[which], lb[which])
            sp = split_piece & ~failed[seg]
            st = ~split_piece & ~failed[seg]
            tm = 0.5 * (t0[sp] + t1[sp])
            first = self._children(node[st]) if np.any(st) else np.zeros(0, dtype=np.int64)
            kids = (first[:, None] + np.arange(4)[None, :]).ravel()
            seg = np.concatenate([seg[sp], seg[sp], np.repeat(seg[st], 4)])
            node = np.concatenate([node[sp], node[sp], kids])
            t0 = np.concatenate([t0[sp], tm, np.repeat(t0[st], 4)])
            t1 = np.concatenate([tm, t1[sp], np.repeat(t1[st], 4)])
        ok = ~failed & (clear >= req)
        return clear, ok, gouge

    @property
    def tiles(self) -> int:
        """Number of tiles built so far."""
        return len(self.nets)


__all__ = ["GougeChecker", "GougeResult"]
