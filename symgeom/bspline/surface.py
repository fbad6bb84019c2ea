"""Tensor-product B-spline and NURBS surfaces with exact data (Elber 1992, sec. 2.1, eq. (2.5), (2.7)).

Surface operations reduce to curve operations along one direction by treating a row of control points as one
long vector; Bezier extraction gives exact Bezier patches, and results are rebuilt from patches with the dual
functionals (:mod:`symgeom.bspline.blossom`), checked exactly.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.bezier import BezierSurface
from symgeom.bezier.floateval import evaluate_grid, evaluate_points, grid_axes
from symgeom.bezier.surface import grid_values, surface_direction
from symgeom.bspline.blossom import lincomb, points_from_pieces, spline_blossom, spline_pieces
from symgeom.bspline.curve import BSplineCurve, SplineAlgebra, _merge_knots, elevated_knots, exact_point
from symgeom.bspline.knots import KnotVector, product_knots
from symgeom.errors import InputError
from symgeom.exact.field import exact, shrink


def _flatten_rows(points):
    return [[x for p in row for x in p] for row in points]


def _unflatten(vec, nv, nc):
    return [list(vec[j * nc : (j + 1) * nc]) for j in range(nv)]


class BSplineSurface(SplineAlgebra):
    """``BSplineSurface((ku, kv), (knots_u, knots_v), points, rational=False)`` with ``points[i][j]``
    (i along u). Rational surfaces hold weight points, weight first.

    >>> S = BSplineSurface((1, 1), ([0, 0, 1, 2, 2], [0, 0, 1, 1]), [[[0], [0]], [[1], [1]], [[2], [4]]])
    >>> S("3/2", "1/2"), len(S.bezier_patches()), (S * S)("3/2", "1/2"), S.derivative("v")("3/2", 0)
    (2, 2, 4, 1)
    """

    __slots__ = ("_patches", "knots_u", "knots_v", "points", "rational")

    def __init__(
        self, degrees: Sequence[int], knots: Sequence[Any], points: Sequence[Sequence[Any]], rational: bool = False
    ):
        if len(degrees) != 2 or len(knots) != 2:
            raise InputError("a B-spline surface needs two degrees and two knot vectors")
        ku = knots[0] if isinstance(knots[0], KnotVector) else KnotVector(knots[0], degrees[0])
        kv = knots[1] if isinstance(knots[1], KnotVector) else KnotVector(knots[1], degrees[1])
        rows = [[exact_point(p) for p in row] for row in points]
        if len(rows) != ku.num_points or any(len(r) != kv.num_points for r in rows):
            raise InputError(
                f"control net must be {ku.num_points} x {kv.num_points} for these knot vectors and degrees"
            )
        dims = {len(p) for r in rows for p in r}
        if len(dims) != 1:
            raise InputError("all control points need the same number of coordinates")
        self.knots_u, self.knots_v = ku, kv
        self.points = rows
        self.rational = bool(rational)
        self._patches = None

    @classmethod
    def from_knot_vectors(cls, ku: KnotVector, kv: KnotVector, rows, rational: bool) -> BSplineSurface:
        """A surface from checked knot vectors and a control net that symgeom built itself: no validation, as
        cheap as possible (callers with user data use the constructor)."""
        obj = object.__new__(cls)
        obj.knots_u, obj.knots_v = ku, kv
        obj.points = [[[shrink(x) for x in p] for p in r] for r in rows]
        obj.rational = rational
        obj._patches = None
        return obj

    # -- properties -----------------------------------------------------------------------------------------
    @property
    def degree(self) -> tuple[int, int]:
        return self.knots_u.degree, self.knots_v.degree

    @property
    def ncoords(self) -> int:
        return len(self.points[0][0])

    @property
    def domain(self) -> tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]:
        return self.knots_u.domain, self.knots_v.domain

    def __repr__(self) -> str:
        kind = "rational " if self.rational else ""
        return (
            f"<{kind}BSplineSurface degree {self.degree}, {len(self.points)} x {len(self.points[0])} points, "
            f"dimension {self.dimension}>"
        )

    # -- evaluation --------------------------------------------------------------------------------------------
    def homogeneous(self, u: Any, v: Any) -> list:
        uu, vv = exact(u, what="u"), exact(v, what="v")
        ku, kv = self.degree
        nv, nc = len(self.points[0]), self.ncoords
        rows = _flatten_rows(self.points)
        ju = self.knots_u.span_index(uu)
        col = rows[ju] if ku == 0 else spline_blossom(self.knots_u, ku, rows, ju, [uu] * ku)
        pts = _unflatten(col, nv, nc)
        jv = self.knots_v.span_index(vv)
        h = pts[jv] if kv == 0 else spline_blossom(self.knots_v, kv, pts, jv, [vv] * kv)
        return [shrink(x) for x in h]

    def _cells(self) -> tuple[list[float], list[float], list[tuple[int, int, float, float, float, float, Any]]]:
        """The float breakpoints in u and v and, per Bezier patch, (cell indices, box as floats, patch)."""
        patches = self.bezier_patches()
        ue = sorted({float(d[0]) for d, _ in patches} | {float(d[1]) for d, _ in patches})
        ve = sorted({float(d[2]) for d, _ in patches} | {float(d[3]) for d, _ in patches})
        cells = []
        for (u0, u1, v0, v1), S in patches:
            box = float(u0), float(u1), float(v0), float(v1)
            cells.append((ue.index(box[0]), ve.index(box[2]), *box, S))
        return ue, ve, cells

    def evaluate(self, u: Any, v: Any) -> np.ndarray:
        """Float evaluation at arrays of parameters (each raveled, of length 1 or a common N): shape
        (N, dimension), or (N,) if scalar; a point on a breakpoint belongs to the cell on its right. Two
        equal-shape 2-D arrays forming a grid (``np.meshgrid``, either indexing) go through
        :meth:`evaluate_grid`, with the same result layout."""
        found = grid_axes([u, v])
        if found is not None:
            (au, av), xy = found
            G = self.evaluate_grid(au, av)
            G = G.transpose(1, 0, *range(2, G.ndim)) if xy else G
            return G.reshape(-1) if self.dimension == 1 else G.reshape(-1, self.dimension)
        uu = np.asarray(u, dtype=float).ravel()
        vv = np.asarray(v, dtype=float).ravel()
        try:
            uu, vv = np.broadcast_arrays(uu, vv)
        except ValueError:
            raise InputError(f"parameter arrays of lengths {uu.shape[0]} and {vv.shape[0]} do not broadcast") from None
        ue, ve, cells = self._cells()
        iu = np.clip(np.searchsorted(ue, uu, side="right") - 1, 0, len(ue) - 2)
        iv = np.clip(np.searchsorted(ve, vv, side="right") - 1, 0, len(ve) - 2)
        out = np.zeros((uu.shape[0], self.dimension))
        for a, b, u0, u1, v0, v1, S in cells:
            sel = (iu == a) & (iv == b)
            if not sel.any():
                continue
            s = (uu[sel] - u0) / (u1 - u0)
            t = (vv[sel] - v0) / (v1 - v0)
            out[sel] = evaluate_points(S.float_control_net(), S.rational, [s, t])
        return out[:, 0] if self.dimension == 1 else out

    def evaluate_grid(self, u: Any, v: Any) -> np.ndarray:
        """Float values on the tensor grid of ``u`` x ``v``: shape (Nu, Nv, dimension), ``[i, j]`` at
        ``(u[i], v[j])``; an int N in place of an array gives N equally spaced values over the domain. Each
        Bezier patch evaluates the block of grid values in its cell by two matrix products per coordinate
        (:func:`symgeom.bezier.floateval.evaluate_grid`); cells as in :meth:`evaluate`."""
        (ua, ub), (va, vb) = ((float(a), float(b)) for a, b in self.domain)
        uu = grid_values(u, ua, ub, "u")
        vv = grid_values(v, va, vb, "v")
        ue, ve, cells = self._cells()
        iu = np.clip(np.searchsorted(ue, uu, side="right") - 1, 0, len(ue) - 2)
        iv = np.clip(np.searchsorted(ve, vv, side="right") - 1, 0, len(ve) - 2)
        out = np.zeros((uu.shape[0], vv.shape[0], self.dimension))
        rows = {a: np.flatnonzero(iu == a) for a in range(len(ue) - 1)}
        cols = {b: np.flatnonzero(iv == b) for b in range(len(ve) - 1)}
        for a, b, u0, u1, v0, v1, S in cells:
            su, sv = rows[a], cols[b]
            if not su.size or not sv.size:
                continue
            s = (uu[su] - u0) / (u1 - u0)
            t = (vv[sv] - v0) / (v1 - v0)
            block = evaluate_grid(S.float_control_net(), S.rational, [s, t])
            if su[-1] - su[0] == su.size - 1 and sv[-1] - sv[0] == sv.size - 1:
                out[su[0] : su[-1] + 1, sv[0] : sv[-1] + 1] = block  # sorted axes: a contiguous block
            else:
                out[np.ix_(su, sv)] = block
        return out

    # -- Bezier extraction ---------------------------------------------------------------------------------------
    def bezier_patches(self) -> list[tuple[tuple[fmpq, fmpq, fmpq, fmpq], BezierSurface]]:
        """Exact Bezier patches of every knot cell: ((u0, u1, v0, v1), S) with S over [0, 1]^2."""
        if self._patches is not None:
            return self._patches
        ku, kv = self.degree
        nv, nc = len(self.points[0]), self.ncoords
        upieces = spline_pieces(self.knots_u, ku, _flatten_rows(self.points))
        out = []
        for _j, u0, u1, uctrl in upieces:
            vsplines = [spline_pieces(self.knots_v, kv, _unflatten(vec, nv, nc)) for vec in uctrl]
            for s in range(len(vsplines[0])):
                _jv, v0, v1, _c = vsplines[0][s]
                net = [vs[s][3] for vs in vsplines]
                out.append(((u0, u1, v0, v1), BezierSurface(net, rational=self.rational)))
        self._patches = out
        return out

    def patches_on(self, ubreaks: Sequence[fmpq], vbreaks: Sequence[fmpq]):
        """Bezier patches over the grid of the given break points (a refinement of the knot cells)."""
        patches = self.bezier_patches()
        out = []
        for u0, u1 in zip(ubreaks, ubreaks[1:]):
            for v0, v1 in zip(vbreaks, vbreaks[1:]):
                for (a0, a1, b0, b1), S in patches:
                    if a0 <= u0 and u1 <= a1 and b0 <= v0 and v1 <= b1:
                        P = S
                        if (a0, a1) != (u0, u1):
                            P = P.segment(0, (u0 - a0) / (a1 - a0), (u1 - a0) / (a1 - a0))
                        if (b0, b1) != (v0, v1):
                            P = P.segment(1, (v0 - b0) / (b1 - b0), (v1 - b0) / (b1 - b0))
                        out.append(((u0, u1, v0, v1), P))
                        break
                else:
                    raise InputError(f"cell [{u0},{u1}] x [{v0},{v1}] is not inside one knot cell")
        return out

    @classmethod
    def from_bezier_patches(
        cls, patches, knots_u: KnotVector, knots_v: KnotVector, check: bool = True
    ) -> BSplineSurface:
        """The B-spline surface on the given knot vectors equal to the Bezier patches (dual functionals)."""
        if not patches:
            raise InputError("no patches")
        ku, kv = knots_u.degree, knots_v.degree
        rational = patches[0][1].rational
        nets = {}
        for (u0, u1, v0, v1), S in patches:
            m, n = S.degree
            if m > ku or n > kv:
                raise InputError("patch degree above the spline degree")
            S2 = S.elevate((ku - m, kv - n)) if (m, n) != (ku, kv) else S
            nets[(u0, u1, v0, v1)] = S2.points
        nc = len(next(iter(nets.values()))[0][0])
        ucells = sorted({(d[0], d[1]) for d in nets})
        vcells = sorted({(d[2], d[3]) for d in nets})
        nvp = knots_v.num_points
        # stage 1: for each u-cell and Bezier row a, the v-spline coefficients
        urow_pieces = []
        for u0, u1 in ucells:
            rows = []
            for a in range(ku + 1):
                vp = [(v0, v1, nets[(u0, u1, v0, v1)][a]) for v0, v1 in vcells]
                coeffs = points_from_pieces(knots_v, kv, vp, check)
                rows.append([x for p in coeffs for x in p])
            urow_pieces.append((u0, u1, rows))
        # stage 2: u-direction
        vecs = points_from_pieces(knots_u, ku, urow_pieces, check)
        pts = [_unflatten(vec, nvp, nc) for vec in vecs]
        return cls.from_knot_vectors(knots_u, knots_v, pts, rational)

    # -- knots ----------------------------------------------------------------------------------------------------
    def insert_knot(self, direction: Any, x: Any, times: int = 1) -> BSplineSurface:
        d = surface_direction(direction)
        nv, nc = len(self.points[0]), self.ncoords
        if d == 0:
            C = BSplineCurve(self.knots_u.degree, self.knots_u, _flatten_rows(self.points))
            C2 = C.insert_knot(x, times)
            return self.from_knot_vectors(
                C2.knots, self.knots_v, [_unflatten(p, nv, nc) for p in C2.points], self.rational
            )
        T = self.transpose().insert_knot(0, x, times)
        return T.transpose()

    def transpose(self) -> BSplineSurface:
        """Swap the roles of u and v."""
        rows = [[self.points[i][j] for i in range(len(self.points))] for j in range(len(self.points[0]))]
        return self.from_knot_vectors(self.knots_v, self.knots_u, rows, self.rational)

    # -- derivative -------------------------------------------------------------------------------------------
    def derivative(self, direction: Any = 0) -> BSplineSurface:
        """Partial derivative, Elber (2.5) with the corrected denominator t_{i+k+1} - t_{i+1}."""
        d = surface_direction(direction)
        if self.rational:
            return self._rational_derivative(d)
        if d == 1:
            return self.transpose().derivative(0).transpose()
        nv, nc = len(self.points[0]), self.ncoords
        C = BSplineCurve(self.knots_u.degree, self.knots_u, _flatten_rows(self.points))
        D = C.derivative()
        return self.from_knot_vectors(D.knots, self.knots_v, [_unflatten(p, nv, nc) for p in D.points], False)

    # -- components and algebra ---------------------------------------------------------------------------------
    def _map_points(self, f, rational=None) -> BSplineSurface:
        rows = [[f(p) for p in r] for r in self.points]
        return self.from_knot_vectors(self.knots_u, self.knots_v, rows, self.rational if rational is None else rational)

    @classmethod
    def from_components(cls, comps: Sequence[BSplineSurface], rational: bool = False) -> BSplineSurface:
        ku = max(c.degree[0] for c in comps)
        kv = max(c.degree[1] for c in comps)
        comps = [c.elevate((ku - c.degree[0], kv - c.degree[1])) for c in comps]
        mu = _merge_knots([c.knots_u for c in comps], ku)
        mv = _merge_knots([c.knots_v for c in comps], kv)
        comps = [c._refine_to(mu, mv) for c in comps]
        rows = [[[c.points[i][j][0] for c in comps] for j in range(mv.num_points)] for i in range(mu.num_points)]
        return cls.from_knot_vectors(mu, mv, rows, rational)

    def _refine_to(self, mu: KnotVector, mv: KnotVector) -> BSplineSurface:
        cur = self
        for d, target in ((0, mu), (1, mv)):
            have = list((cur.knots_u if d == 0 else cur.knots_v).knots)
            for x in target.distinct():
                m = target.multiplicity(x) - have.count(x)
                if m > 0:
                    cur = cur.insert_knot(d, x, m)
        return cur

    def elevate(self, by: Sequence[int]) -> BSplineSurface:
        bu, bv = by
        if bu == 0 and bv == 0:
            return self
        ku, kv = self.degree
        kn_u = KnotVector(elevated_knots(self.knots_u, bu), ku + bu)
        kn_v = KnotVector(elevated_knots(self.knots_v, bv), kv + bv)
        if not (self.knots_u.is_clamped() and self.knots_v.is_clamped()):
            raise InputError("elevation of surfaces needs clamped knot vectors")
        patches = [(d, S.elevate((bu, bv))) for d, S in self.bezier_patches()]
        return BSplineSurface.from_bezier_patches(patches, kn_u, kn_v)

    def _common(self, other: BSplineSurface):
        if self.domain != other.domain:
            raise InputError("domains differ: reparametrize first")
        bu = sorted(set(self.knots_u.breakpoints()) | set(other.knots_u.breakpoints()))
        bv = sorted(set(self.knots_v.breakpoints()) | set(other.knots_v.breakpoints()))
        return self.patches_on(bu, bv), other.patches_on(bu, bv)

    def multiply(self, other: BSplineSurface) -> BSplineSurface:
        """Product with a scalar surface: knot rule in each direction, exact patch products (2.14)."""
        A, B = self, other
        if not (A.is_scalar or B.is_scalar):
            raise InputError("product of two vector surfaces is ambiguous")
        if A.rational or B.rational:
            return A._rational_multiply(B)
        if not A.is_scalar:
            A, B = B, A
        pa, pb = A._common(B)
        tu = product_knots(A.knots_u, B.knots_u)
        tv = product_knots(A.knots_v, B.knots_v)
        patches = [(d, P * Q) for (d, P), (_e, Q) in zip(pa, pb)]
        return BSplineSurface.from_bezier_patches(patches, tu, tv)

    def add(self, other: BSplineSurface, sign: int = 1) -> BSplineSurface:
        if self.rational or other.rational:
            return self._rational_add(other, sign)
        ku = max(self.degree[0], other.degree[0])
        kv = max(self.degree[1], other.degree[1])
        A = self.elevate((ku - self.degree[0], kv - self.degree[1]))
        B = other.elevate((ku - other.degree[0], kv - other.degree[1]))
        pa, pb = A._common(B)
        mu = _merge_knots([A.knots_u, B.knots_u], ku)
        mv = _merge_knots([A.knots_v, B.knots_v], kv)
        patches = [(d, P + Q if sign > 0 else P - Q) for (d, P), (_e, Q) in zip(pa, pb)]
        return BSplineSurface.from_bezier_patches(patches, mu, mv)

    def isocurve(self, direction: Any, value: Any) -> BSplineCurve:
        """The isoparametric B-spline curve with ``direction`` fixed at ``value``."""
        d = surface_direction(direction)
        S = self if d == 0 else self.transpose()
        val = exact(value, what="parameter")
        ku = S.knots_u.degree
        nv, nc = len(S.points[0]), S.ncoords
        rows = _flatten_rows(S.points)
        j = S.knots_u.span_index(val)
        vec = rows[j] if ku == 0 else spline_blossom(S.knots_u, ku, rows, j, [val] * ku)
        return BSplineCurve(S.knots_v.degree, S.knots_v, _unflatten(vec, nv, nc), rational=S.rational)


__all__ = ["BSplineSurface", "lincomb"]
