"""Surface trichotomy and regions of bounded curvature (Elber 1992, sec. 4.2.1 and 4.2.2).

**Trichotomy** (Definition 4.1). The sign of the Gaussian numerator |L^| = l^11 l^22 - l^12^2 (for rational
surfaces D11 D22 - D12^2, which has the same sign) separates saddle (< 0) from elliptic (> 0) points; in
elliptic regions l^11, l^22 and b^ are nonzero and share one sign (l^11 l^22 > l^12^2 >= 0), and the thesis's
convention (sec. 4.2.2) calls a region *convex* when both principal curvatures are negative with respect to
n = F_u x F_v / ||F_u x F_v||, i.e. l^11 < 0, and *concave* when l^11 > 0. A fourth class, *flat*, holds the
patches on which |L^| vanishes identically (developable pieces, K = 0; sec. 4.2.1 "two flat regions").

The mean curvature gives the same split only with the corrected sign of (4.9), H = +b^ / (2 |G|^(3/2)): with
the printed H = -b^ / (2 |G|) convex and concave would be swapped (``derivations/elber1992_ch4.py``).

Each region is a union of cells on which these signs are *certified* by the Bernstein coefficients
(:mod:`symgeom.analysis.cells`); the zero set of |L^| -- the trimming curves of the regions -- is traced by the
contouring of Alg. 2.1 (:func:`symgeom.bezier.contour.contour`) and enclosed by ``boundary`` cells of side at
most the tolerance. Curvature bounds are certified per region from the coefficients of xi = k1^2 + k2^2 (4.14):
max |k| <= sqrt(max xi) on the region; psi bounds convex and concave regions and phi saddle regions (4.11),
(4.12), with max|k| <= sqrt(psi) <= 2 max|k| and max|k| <= sqrt(phi) <= 2 max|k| there.

**Bounded curvature** (sec. 4.2.2, Figs. 4.14-4.15): :func:`curvature_regions` splits the domain by the levels
xi = c_1 < c_2 < ... (the zero sets of num(xi) - c den(xi), den = |G|^3 > 0 on regular points).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.analysis._forms import homogeneous_parts
from symgeom.analysis.cells import RatioGrid, classify_cells
from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.regions import DomainCell, Region, assemble_regions, attach_boundaries, to_domain
from symgeom.bezier import BezierSurface
from symgeom.bezier.contour import contour
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError
from symgeom.exact.coerce import to_rational

LABELS = ("convex", "concave", "saddle", "flat")


UNIT = (fmpq(0), fmpq(1), fmpq(0), fmpq(1))


def surface_patches(surface: Any) -> tuple[list[tuple[tuple[fmpq, fmpq, fmpq, fmpq], BezierSurface]], bool]:
    """The Bezier patches of a Bezier or B-spline surface with their rectangles in the global domain, and
    whether they are independent (a list of Bezier patches, each over its own unit square)."""
    if isinstance(surface, BezierSurface):
        return [(UNIT, surface)], False
    if isinstance(surface, BSplineSurface):
        return surface.bezier_patches(), False
    if isinstance(surface, (list, tuple)) and surface and all(isinstance(s, BezierSurface) for s in surface):
        return [(UNIT, s) for s in surface], True
    raise InputError(f"expected a Bezier or B-spline surface or a list of Bezier patches, got {type(surface).__name__}")


def _patch_name(k: int, dom: tuple, n: int) -> str:
    """'patch k over [u0, u1] x [v0, v1]' for messages ('' for a single patch)."""
    if n == 1:
        return ""
    return f"patch {k} over [{dom[0]}, {dom[1]}] x [{dom[2]}, {dom[3]}]"


def _domain_of(patches) -> tuple[fmpq, fmpq, fmpq, fmpq]:
    return (
        min(d[0] for d, _ in patches),
        max(d[1] for d, _ in patches),
        min(d[2] for d, _ in patches),
        max(d[3] for d, _ in patches),
    )


def _map_polyline(pl: np.ndarray, dom: tuple) -> np.ndarray:
    a0, a1, b0, b1 = (float(x) for x in dom)
    out = np.array(pl, dtype=float)
    out[:, 0] = a0 + (a1 - a0) * out[:, 0]
    out[:, 1] = b0 + (b1 - b0) * out[:, 1]
    return out


class _BlockBounds:
    """Certified upper bounds of a rational scalar patch (weights > 0 where regular) on the dyadic blocks of its
    unit square, from exact coefficient ratios (:class:`~symgeom.analysis.cells.RatioGrid`); blocks whose
    weights are not all positive (a singular point |G| = 0 inside) are refined down to ``max_level``."""

    def __init__(self, form, max_level: int):
        self.grids: dict[tuple[int, int, int], RatioGrid] = {(0, 0, 0): RatioGrid.from_form(form)}
        self.max_level = max_level
        self.values: dict[tuple[int, int, int], fmpq | None] = {}

    def _grid(self, key: tuple[int, int, int]) -> RatioGrid:
        if key not in self.grids:
            level, i, j = key
            parent = self._grid((level - 1, i // 2, j // 2))
            hu = parent.split_u()[i % 2]
            self.grids[key] = hu.split_v()[j % 2]
        return self.grids[key]

    def _value(self, key) -> fmpq | None:
        if key not in self.values:
            self.values[key] = self._grid(key).upper()
        return self.values[key]

    def upper(self, cells: list[DomainCell], start_level: int = 2) -> fmpq | None:
        """An upper bound over the union of the (local) cells, or None if it cannot be certified."""
        best = fmpq(0)
        level = start_level
        keys = set()
        for c in cells:
            keys |= _blocks_meeting(c.local, level)
        for key in keys:
            v = self._refine(key, cells)
            if v is None:
                return None
            best = max(best, v)
        return best

    def _refine(self, key, cells) -> fmpq | None:
        v = self._value(key)
        if v is not None:
            return v
        level, i, j = key
        if level >= self.max_level:
            return None
        best = fmpq(0)
        for di in (0, 1):
            for dj in (0, 1):
                child = (level + 1, 2 * i + di, 2 * j + dj)
                if not any(child in _blocks_meeting(c.local, level + 1) for c in cells):
                    continue
                w = self._refine(child, cells)
                if w is None:
                    return None
                best = max(best, w)
        return best


def _blocks_meeting(cell, level: int) -> set[tuple[int, int, int]]:
    n = 1 << level
    i0 = math.floor(cell.u0 * n)
    i1 = math.ceil(cell.u1 * n) - 1
    j0 = math.floor(cell.v0 * n)
    j1 = math.ceil(cell.v1 * n) - 1
    return {(level, i, j) for i in range(max(i0, 0), min(i1, n - 1) + 1) for j in range(max(j0, 0), min(j1, n - 1) + 1)}


def round_up(q: fmpq, digits: int = 12) -> fmpq:
    """A rational >= q with about ``digits`` significant decimal digits (q itself if it is shorter, or if it is
    irrational: an exact algebraic bound is kept as it is)."""
    if not isinstance(q, fmpq) or len(str(q)) <= 2 * digits:
        return q
    num, den = int(q.p), int(q.q)
    mag = len(str(abs(num) // den)) if abs(num) >= den else 0
    scale = 10 ** max(digits - mag, 0)
    return fmpq(-((-num * scale) // den), scale)


def _sqrt_up(q: fmpq) -> float:
    """A float >= sqrt(q) (q >= 0 rational), rounded upward."""
    if q <= 0:
        return 0.0
    num, den = int(q.p), int(q.q)
    s = math.isqrt(num * den * 10**24) + 1
    return math.nextafter(s / (den * 10**12), math.inf)


@dataclass
class Trichotomy:
    """Result of :func:`trichotomy`: the certified regions, all leaf cells, the trimming curves (polylines of
    |L^| = 0 in global parameters, Alg. 2.1), the singular contour points and per-region curvature bounds."""

    regions: list[Region]
    cells: list[DomainCell]
    polylines: list[np.ndarray]
    singular_points: list[tuple[float, float]]
    domain: tuple[fmpq, fmpq, fmpq, fmpq]
    tolerance: fmpq
    patches: int
    degrees: dict[str, Any] = field(default_factory=dict)
    polyline_patches: list[int] = field(default_factory=list)

    def labels(self) -> dict[str, int]:
        """Number of regions of each label."""
        out = {k: 0 for k in LABELS}
        for r in self.regions:
            out[r.label] = out.get(r.label, 0) + 1
        return out

    def area_by_label(self) -> dict[str, fmpq]:
        out = {k: fmpq(0) for k in (*LABELS, "boundary")}
        for c in self.cells:
            out[c.label] = out.get(c.label, fmpq(0)) + c.area
        return out

    def label_at(self, u: Any, v: Any, patch: int | None = None) -> str | None:
        """The certified label of the cell holding (u, v) (None on the boundary band); ``patch`` selects the
        patch of a list of independent patches."""
        uu, vv = to_rational(u, "u"), to_rational(v, "v")
        for c in self.cells:
            if patch is not None and c.patch != patch:
                continue
            if c.u0 <= uu <= c.u1 and c.v0 <= vv <= c.v1 and c.label != "boundary":
                return c.label
        return None

    def to_json(self, with_cells: bool = False) -> dict:
        areas = self.area_by_label()
        return {
            "domain": [str(x) for x in self.domain],
            "tolerance": str(self.tolerance),
            "patches": self.patches,
            "convention": "convex: both principal curvatures < 0 w.r.t. n = F_u x F_v (l^11 < 0); concave: > 0; "
            "saddle: |L^| < 0; flat: |L^| identically 0 on a patch (Elber 1992, sec. 4.2)",
            "counts": self.labels(),
            "areas": {k: str(v) for k, v in areas.items()},
            "regions": [r.to_json(with_cells) for r in self.regions],
            "trimming_curves": [[[float(p[0]), float(p[1])] for p in pl] for pl in self.polylines],
            "singular_points": [list(p) for p in self.singular_points],
            "degrees": self.degrees,
        }


def _orientations(patches, orientation) -> list[int]:
    if orientation is None:
        return [1] * len(patches)
    if isinstance(orientation, int):
        if orientation not in (1, -1):
            raise InputError("orientation must be +1, -1 or a list of them (one per patch)")
        return [orientation] * len(patches)
    o = list(orientation)
    if len(o) != len(patches) or any(x not in (1, -1) for x in o):
        raise InputError(f"orientation: give one +1/-1 per patch ({len(patches)} patches)")
    return o


def trichotomy(
    surface: Any,
    tolerance: Any = "1/64",
    bounds: bool = True,
    trimming_curves: bool = True,
    orientation: int | Sequence[int] | None = None,
    max_cells: int = 200_000,
) -> Trichotomy:
    """Split the domain of a Bezier or B-spline surface (polynomial or rational) into convex, concave, saddle
    and flat regions with certified signs (Elber 1992, sec. 4.2.1; see the module docstring).

    ``tolerance`` is the side length below which undecided cells become boundary cells; ``orientation`` (+1,
    -1, or one value per patch) multiplies the normal (-1 swaps convex and concave); ``bounds`` adds certified
    curvature bounds per region; ``trimming_curves`` traces |L^| = 0 by Alg. 2.1.

    >>> from symgeom.analysis.fixtures import monomial_surface
    >>> trichotomy(monomial_surface({(2, 0): 1, (0, 2): -1}), trimming_curves=False).labels()  # z = u^2 - v^2
    {'convex': 0, 'concave': 0, 'saddle': 1, 'flat': 0}
    """
    tol = to_rational(tolerance, "tolerance")
    if tol <= 0 or tol > 1:
        raise InputError("the tolerance must be in (0, 1]")
    patches, separate = surface_patches(surface)
    orient = _orientations(patches, orientation)
    poly_patch: list[int] = []
    all_cells: list[DomainCell] = []
    polylines: list[np.ndarray] = []
    singular: list[tuple[float, float]] = []
    analyses = []
    degrees: dict[str, Any] = {}
    for k, (dom, S) in enumerate(patches):
        A = SurfaceAnalysis(S)
        A.check_surface(_patch_name(k, dom, len(patches)))
        analyses.append(A)
        P = A.gaussian_numerator
        Pr = P.reduce_degree()
        l11 = A.second_form_numerators[0]
        if k == 0:
            degrees = {
                "surface": list(S.degrees),
                "gaussian_numerator_rule": list(P.degrees),
                "gaussian_numerator_true": list(Pr.degrees),
                "l11": list(l11.degrees),
                "xi": list(A.xi.degrees) if bounds else None,
            }
        o = orient[k]

        def decide(sign, o=o):
            sp = sign("P")
            if sp == 0:
                return "flat"
            if sp == -1:
                return "saddle"
            if sp == 1:
                sa = sign("A")
                if sa is None or sa == 0:
                    return None
                return "concave" if sa * o > 0 else "convex"
            return None

        cells = classify_cells({"P": Pr, "A": l11}, decide, tol, max_cells)
        all_cells += to_domain(k, dom, cells)
        if trimming_curves and not Pr.is_zero():
            C = contour(Pr, 0, max(tol, fmpq(1, 32)), interior_points=0)
            new = [_map_polyline(pl, dom) for pl in C.polylines if len(pl) >= 2]
            polylines += new
            poly_patch += [k] * len(new)
            singular += [tuple(_map_polyline(np.array([p]), dom)[0]) for p in C.singular_points]
    regions = assemble_regions(all_cells, separate_patches=separate)
    domain = _domain_of(patches)
    if trimming_curves:
        step = float(tol) * float(max(domain[1] - domain[0], domain[3] - domain[2])) / 4
        attach_boundaries(regions, all_cells, polylines, domain, step, poly_patch if separate else None)
    if bounds:
        _attach_bounds(regions, analyses, tol)
    return Trichotomy(regions, all_cells, polylines, singular, domain, tol, len(patches), degrees, poly_patch)


def _attach_bounds(regions: list[Region], analyses: list[SurfaceAnalysis], tol: fmpq) -> None:
    caches: dict[tuple[int, str], _BlockBounds] = {}
    max_level = max(3, math.ceil(math.log2(float(1 / tol))))
    for r in regions:
        if r.label == "flat":
            r.bounds = {"K": "0"}
        names = ["xi"] + (["psi"] if r.label in ("convex", "concave") else ["phi"] if r.label == "saddle" else [])
        by_patch: dict[int, list[DomainCell]] = {}
        for c in r.cells:
            by_patch.setdefault(c.patch, []).append(c)
        for name in names:
            best: fmpq | None = fmpq(0)
            for p, cs in by_patch.items():
                key = (p, name)
                if key not in caches:
                    caches[key] = _BlockBounds(getattr(analyses[p], name), max_level)
                val = caches[key].upper(cs)
                if val is None:
                    best = None
                    break
                best = max(best, val)
            if best is None:
                r.bounds[f"{name}_max"] = None
                r.bounds["note"] = "not certified: the region reaches a singular point (|G| = 0)"
            else:
                r.bounds[f"{name}_max"] = str(round_up(best))
                if name == "xi":
                    r.bounds["kappa_max_upper"] = _sqrt_up(best)


@dataclass
class CurvatureRegions:
    """Result of :func:`curvature_regions`: regions labelled by the band of xi = k1^2 + k2^2 they lie in."""

    levels: list[fmpq]
    regions: list[Region]
    cells: list[DomainCell]
    polylines: list[np.ndarray]
    domain: tuple[fmpq, fmpq, fmpq, fmpq]

    def to_json(self) -> dict:
        return {
            "levels": [str(c) for c in self.levels],
            "regions": [r.to_json() for r in self.regions],
            "boundaries": [[[float(p[0]), float(p[1])] for p in pl] for pl in self.polylines],
        }


def band_label(k: int, levels: Sequence[fmpq]) -> str:
    if k == 0:
        return f"xi<{levels[0]}"
    if k == len(levels):
        return f"xi>{levels[-1]}"
    return f"{levels[k - 1]}<xi<{levels[k]}"


def curvature_regions(
    surface: Any, levels: Sequence[Any], tolerance: Any = "1/64", max_cells: int = 200_000, trimming_curves=True
) -> CurvatureRegions:
    """Regions of bounded curvature (sec. 4.2.2): label each certified cell by the band c_{k-1} < xi < c_k of
    xi = k1^2 + k2^2 it lies in (levels increasing and positive); the band boundaries are the contours
    num(xi) = c den(xi). Points where |G| = 0 fall in the top band or the boundary cells."""
    lv = sorted(to_rational(c, "level") for c in levels)
    if not lv or lv[0] <= 0 or len(set(lv)) != len(lv):
        raise InputError("levels must be distinct positive exact numbers")
    tol = to_rational(tolerance, "tolerance")
    if tol <= 0 or tol > 1:
        raise InputError("the tolerance must be in (0, 1]")
    patches, separate = surface_patches(surface)
    all_cells: list[DomainCell] = []
    polylines: list[np.ndarray] = []
    for k, (dom, S) in enumerate(patches):
        A = SurfaceAnalysis(S)
        A.check_surface(_patch_name(k, dom, len(patches)))
        W, X = homogeneous_parts(A.xi)
        polys = {f"c{i}": X - W.scale(c) for i, c in enumerate(lv)}

        def decide(sign):
            n = len(lv)
            for i in range(n):
                s = sign(f"c{i}")
                if s is None:
                    return None
                if s == 0:
                    return f"xi={lv[i]}"
                if s < 0:
                    return band_label(i, lv)
            return band_label(n, lv)

        cells = classify_cells(polys, decide, tol, max_cells)
        all_cells += to_domain(k, dom, cells)
        if trimming_curves:
            for p in polys.values():
                if p.is_zero():
                    continue
                C = contour(p, 0, max(tol, fmpq(1, 32)), interior_points=0)
                polylines += [_map_polyline(pl, dom) for pl in C.polylines if len(pl) >= 2]
    regions = assemble_regions(all_cells, separate_patches=separate)
    return CurvatureRegions(lv, regions, all_cells, polylines, _domain_of(patches))


__all__ = [
    "LABELS",
    "CurvatureRegions",
    "Trichotomy",
    "band_label",
    "curvature_regions",
    "surface_patches",
    "trichotomy",
]
