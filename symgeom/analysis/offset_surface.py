"""Offsets of surfaces with a certified global error bound (Elber 1992, sec. 3.1-3.3, eq. (3.3), Fig. 3.2).

The surface version of :mod:`symgeom.analysis.offset`: the approximation keeps the knots and weights of
S = sum w_ij P_ij B_i(u) B_j(v) / sum w_ij B_i B_j and moves every control point along the unit normal at its
node (xi_i, eta_j) (Greville values in u and v) by s_ij = d (or d(xi_i, eta_j) for a variable distance d(u, v),
sec. 3.3). Then delta = sum w_ij s_ij n_ij B_ij / W and, on every Bezier patch,

    epsilon = (||sum w_ij s_ij n_ij B_ij||^2 - d^2 W^2) / W^2                                (3.6), (3.8)

with its certified coefficient bound. Alg. 3.1 inserts a knot in u and one in v through each patch whose
bound exceeds the tolerance (at its worst coefficient), Alg. 3.2 moves s_ij by -epsilon(xi_i, eta_j) / (2 d).
Unit normals are exact where ||n^|| is in the field, else rational points of the unit sphere
(:mod:`symgeom.analysis.normals`); perturbed magnitudes are rounded to 2^-bits (``bits=None``: exact).

:func:`self_intersection_regions` classifies the parameter domain by the sign of
nu^ = <n^_S, n^_O> (3.9), negative where the offset's normal has flipped, which implies a self-intersection.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flint import fmpq

from symgeom.analysis.cells import split_point
from symgeom.analysis.normals import merge_units, unit_vector
from symgeom.analysis.offset import ErrorPiece, OffsetState, error_piece, moved, run_offset
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.regions import assemble_regions, sign_cells
from symgeom.bezier import BezierSurface
from symgeom.bezier.form import BernsteinForm
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import Scalar, exact
from symgeom.exact.vectors import dot, scale


def as_bspline_surface(surface: Any) -> BSplineSurface:
    if isinstance(surface, BSplineSurface):
        return surface
    if isinstance(surface, BezierSurface):
        m, n = surface.degree
        return BSplineSurface((m, n), (KnotVector.bezier(m), KnotVector.bezier(n)), surface.points, surface.rational)
    raise InputError(f"expected a Bezier or B-spline surface, got {type(surface).__name__}")


def surface_normal(S: BSplineSurface, u: fmpq, v: fmpq, bits: int = 64) -> tuple[list[Scalar], bool]:
    """The unit normal F_u x F_v / ||F_u x F_v|| at (u, v) (exact or rational; on knot lines the patches that
    hold the point are averaged if their normals differ)."""
    units = []
    for (u0, u1, v0, v1), P in S.bezier_patches():
        if u0 <= u <= u1 and v0 <= v <= v1:
            n = SurfaceAnalysis(P).normal((u - u0) / (u1 - u0), (v - v0) / (v1 - v0))
            if any(x != 0 for x in n):
                units.append(unit_vector(list(n), bits))
    if not units:
        raise DegenerateConfigurationError(
            f"the surface is singular at (u, v) = ({u}, {v}) (F_u x F_v = 0): the offset normal is undefined"
        )
    return merge_units(units, bits, f"the normals at (u, v) = ({u}, {v}) cancel: the offset normal is undefined")


@dataclass
class SurfaceOffset(OffsetState):
    """The offset approximation of a surface: nodes, unit normals, magnitudes s_ij, and its certified bound."""

    surface: BSplineSurface
    distance: Scalar | None
    distance_surface: BezierSurface | None
    nodes_u: list[fmpq]
    nodes_v: list[fmpq]
    normals: list[list[list[Scalar]]]
    exact_normals: list[list[bool]]
    magnitudes: list[list[Scalar]]
    bits: int | None = 64
    history: list[dict] = field(default_factory=list)
    _pieces: list[ErrorPiece] | None = None

    @classmethod
    def translate(cls, surface: Any, distance: Any, bits: int | None = 64) -> SurfaceOffset:
        S = as_bspline_surface(surface)
        if S.dimension != 3:
            raise InputError("surface offsets need a surface in 3-space")
        if S.rational and any(not p[0] > 0 for row in S.points for p in row):
            raise InputError("rational surfaces need positive weights")
        D = None
        d = None
        if isinstance(distance, BezierSurface):
            if not distance.is_scalar or distance.rational:
                raise InputError("a variable offset distance must be a scalar polynomial Bezier surface d(u, v)")
            if S.domain != ((0, 1), (0, 1)):
                raise InputError("a variable distance surface is given over [0, 1]^2: the surface's domain must be too")
            D = distance
        else:
            d = exact(distance)
            if d == 0:
                raise InputError("the offset distance must be nonzero")
        nu, nv = S.knots_u.greville(), S.knots_v.greville()
        nb = 64 if bits is None else bits
        normals = [[surface_normal(S, u, v, nb) for v in nv] for u in nu]
        flags = [[e for _, e in r] for r in normals]
        mags = [[d if D is None else D(u, v) for v in nv] for u in nu]
        return cls(S, d, D, nu, nv, [[n for n, _ in r] for r in normals], flags, mags, bits)

    def _d_at(self, u, v) -> Scalar:
        return self.distance if self.distance_surface is None else self.distance_surface(u, v)

    def _map_nodes(self, f) -> list:
        return [[f(s, u, v) for v, s in zip(self.nodes_v, row)] for u, row in zip(self.nodes_u, self.magnitudes)]

    def _size(self) -> list[int]:
        return [len(self.surface.points), len(self.surface.points[0])]

    @property
    def offset(self) -> BSplineSurface:
        S = self.surface
        grid = zip(S.points, self.normals, self.magnitudes)
        rows = [[moved(p, s, n, S.rational) for p, n, s in zip(*r)] for r in grid]
        return BSplineSurface(S.degree, (S.knots_u, S.knots_v), rows, S.rational)

    def _displacement(self) -> tuple[BSplineSurface, BSplineSurface | None]:
        S = self.surface
        w = [[p[0] if S.rational else fmpq(1) for p in row] for row in S.points]
        rows = [[scale(x * s, n) for x, s, n in zip(*r)] for r in zip(w, self.magnitudes, self.normals)]
        Dl = BSplineSurface(S.degree, (S.knots_u, S.knots_v), rows)
        W = BSplineSurface(S.degree, (S.knots_u, S.knots_v), [[[x] for x in r] for r in w]) if S.rational else None
        return Dl, W

    def error_pieces(self) -> list[ErrorPiece]:
        if self._pieces is None:
            Dl, W = self._displacement()
            dp = Dl.bezier_patches()
            wp = [q for _d, q in W.bezier_patches()] if W is not None else [None] * len(dp)
            if self.distance_surface is not None:
                sqs = [self.distance_surface.patch(*dom) ** 2 for dom, _ in dp]
            else:
                sqs = [BezierSurface([[[self.distance * self.distance]]])] * len(dp)
            self._pieces = [error_piece(dom, Dq, wq, sq) for (dom, Dq), wq, sq in zip(dp, wp, sqs)]
        return self._pieces

    def refined(self, tolerance: Scalar) -> SurfaceOffset:
        us, vs = set(), set()
        for p in self.error_pieces():
            if p.bound > tolerance:
                u, v = split_point(p.epsilon, p.domain)
                us.add(u)
                vs.add(v)
        S = self.surface
        for u in sorted(us):
            S = S.insert_knot(0, u)
        for v in sorted(vs):
            S = S.insert_knot(1, v)
        dist = self.distance if self.distance_surface is None else self.distance_surface
        out = SurfaceOffset.translate(S, dist, self.bits)
        out.history = list(self.history)
        return out


def offset_surface(
    surface: Any,
    distance: Any,
    tolerance: Any,
    method: str = "perturb+refine",
    bits: int | None = 64,
    max_steps: int = 30,
    min_improvement: Any = "1/50",
) -> SurfaceOffset:
    """An offset approximation of a Bezier or B-spline surface with certified bound max |epsilon| <= tolerance
    (see :func:`symgeom.analysis.offset.offset_curve` for ``method``, ``bits``, ``max_steps`` and
    ``min_improvement``).

    >>> res = offset_surface(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]), 1, "1/100")
    >>> res.bound, res.offset("1/2", "1/2")  # a plane: the translation is exact
    (0, (1/2, 1/2, 1))
    """
    return run_offset(SurfaceOffset.translate, surface, distance, tolerance, method, bits, max_steps, min_improvement)


def normal_flip(surface: BernsteinForm, offset: BernsteinForm) -> BernsteinForm:
    """nu^ = <n^_S, n^_O> (3.9) for Bezier patches S and O over one parameter square: a scalar surface whose
    sign is that of nu = <n, n_O> (positive weights)."""
    return dot(SurfaceAnalysis(surface).normal_numerator, SurfaceAnalysis(offset).normal_numerator)


@dataclass
class FlipRegions:
    """Regions where the offset normal agrees with (``regular``) or opposes (``flipped``, nu < 0: the offset
    self-intersects) the surface normal; ``degenerate`` where nu vanishes identically on a patch."""

    regions: list
    cells: list

    def labels(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for r in self.regions:
            out[r.label] = out.get(r.label, 0) + 1
        return out


def self_intersection_regions(surface: Any, offset: Any, tolerance: Any = "1/32") -> FlipRegions:
    """Certified regions of nu^ < 0 (sec. 3.4, eq. (3.9)) for a surface and its offset (both Bezier, or both
    B-spline with the same knots, as returned by :func:`offset_surface`)."""
    tol = to_rational(tolerance, "tolerance")
    if isinstance(surface, BezierSurface) and isinstance(offset, BezierSurface):
        pairs = [((fmpq(0), fmpq(1), fmpq(0), fmpq(1)), surface, offset)]
    else:
        S, O = as_bspline_surface(surface), as_bspline_surface(offset)
        ps, po = S.bezier_patches(), O.bezier_patches()
        if [d for d, _ in ps] != [d for d, _ in po]:
            raise InputError("the surface and its offset must have the same knot cells")
        pairs = [(d, a, b) for (d, a), (_e, b) in zip(ps, po)]
    cells = []
    for k, (dom, a, b) in enumerate(pairs):
        cells += sign_cells(k, dom, "nu", normal_flip(a, b), ("regular", "flipped", "degenerate"), tol)
    return FlipRegions(assemble_regions(cells), cells)


__all__ = [
    "FlipRegions",
    "SurfaceOffset",
    "as_bspline_surface",
    "normal_flip",
    "offset_surface",
    "self_intersection_regions",
    "surface_normal",
]
