"""Where a 3-axis ball-end tool of radius R cannot reach a surface (Elber 1992, sec. 5.2.2 and 4.2.2).

Two kinds of places are not cut and are reported instead:

* **concave radius below R**: a principal curvature toward the tool side (the surface bending toward its
  +z-oriented normal) larger than 1/R: no ball of radius R touches there without gouging nearby;
* **walls and undercuts**: n_z <= 0 with the normal oriented to +z: a ball on a vertical tool axis cannot
  touch such a point with its lower half.

The map is sampled: each Bezier patch gets a grid x grid array of cells, the principal curvatures at the
cell centres come from the exact first and second derivative patches evaluated in floating point
(k^2 |G| - k (E N + G L - 2 F M) + (L N - M^2) = 0, eq. (4.6)); 4-connected cells of one kind form a region,
reported by its parameter box, its xyz box and the smallest sampled concave radius.
:func:`certified_free_share` certifies the complement where it can: the share of the domain on which the
curvature bound xi (sec. 4.2.2) is at most 1/R^2 and n_z > 0, from the control coefficients. The map explains
the lifts; what it misses is no danger: the safety of every emitted move is certified
by the gouge check (:mod:`symgeom.machining.gouge`), which lifts the tool wherever the map has missed
something.

>>> from symgeom.bezier import BezierSurface
>>> bowl = BezierSurface([[[0, 0, 1], [0, 1, 0], [0, 2, 1]], [[1, 0, 0], [1, 1, -1], [1, 2, 0]],
...                       [[2, 0, 1], [2, 1, 0], [2, 2, 1]]])
>>> [(r.kind, round(r.min_concave_radius, 2)) for r in unreachable_regions(bowl, 2, grid=8)]  # radius ~1 < R = 2
[('concave radius < R', 1.02)]
>>> unreachable_regions(bowl, "1/2", grid=8)
[]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier.floateval import evaluate_grid, split_net

CONCAVE = "concave radius < R"
WALL = "wall or undercut (n_z <= 0)"


@dataclass(frozen=True)
class Region:
    """A connected unreachable region: its kind, parameter box (u0, u1, v0, v1), xyz box
    (x0, y0, z0, x1, y1, z1), the smallest sampled concave radius (inf for walls) and its share of the cells."""

    kind: str
    uv_box: tuple[float, float, float, float]
    xyz_box: tuple[float, float, float, float, float, float]
    min_concave_radius: float
    cells: int
    share: float

    def contains(self, u: float, v: float) -> bool:
        """Is (u, v) inside the parameter box?"""
        return self.uv_box[0] <= u <= self.uv_box[1] and self.uv_box[2] <= v <= self.uv_box[3]

    def to_json(self) -> dict:
        return {
            "kind": self.kind,
            "uv_box": list(self.uv_box),
            "xyz_box": list(self.xyz_box),
            "min_concave_radius": None if not np.isfinite(self.min_concave_radius) else self.min_concave_radius,
            "cells": self.cells,
            "share": self.share,
        }


def orientation(surface: Any, grid: int = 9) -> int:
    """+1 if F_u x F_v points to +z at most sampled points, else -1."""
    S = as_bspline_surface(surface)
    total = 0.0
    s = np.linspace(0.0, 1.0, grid)
    for _, P in S.bezier_patches():
        du, dv = P.derivative(0), P.derivative(1)
        a = evaluate_grid(du.float_control_net(), du.rational, [s, s])
        b = evaluate_grid(dv.float_control_net(), dv.rational, [s, s])
        total += float(np.sum(np.sign(np.cross(a, b)[..., 2])))
    return 1 if total >= 0 else -1


def curvature_map(surface: Any, grid: int = 24) -> list[dict]:
    """Per Bezier patch: cell-centre parameters, points, oriented unit normals and the largest principal
    curvature toward the normal (positive: concave as the tool sees it)."""
    S = as_bspline_surface(surface)
    sign = orientation(S)
    s = (np.arange(grid) + 0.5) / grid
    out = []
    for (u0, u1, v0, v1), P in S.bezier_patches():

        def ev(F):
            return evaluate_grid(F.float_control_net(), F.rational, [s, s])

        du, dv = P.derivative(0), P.derivative(1)
        X, Su, Sv = ev(P), ev(du), ev(dv)
        Suu, Suv, Svv = ev(du.derivative(0)), ev(du.derivative(1)), ev(dv.derivative(1))
        n = np.cross(Su, Sv) * sign
        ln = np.linalg.norm(n, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            n = n / ln[..., None]
            E, F, G = (np.sum(a * b, axis=-1) for a, b in ((Su, Su), (Su, Sv), (Sv, Sv)))
            L, M, N = (np.sum(n * a, axis=-1) for a in (Suu, Suv, Svv))
            a2 = E * G - F * F
            b2 = E * N + G * L - 2 * F * M
            c2 = L * N - M * M
            disc = np.sqrt(np.maximum(b2 * b2 - 4 * a2 * c2, 0.0))
            kmax = (b2 + disc) / (2 * a2)
        U, V = np.meshgrid(float(u0) + s * float(u1 - u0), float(v0) + s * float(v1 - v0), indexing="ij")
        out.append({"u": U, "v": V, "x": X, "nz": n[..., 2], "kmax": kmax, "box": (u0, u1, v0, v1)})
    return out


def unreachable_regions(surface: Any, tool_radius: Any, grid: int = 24) -> list[Region]:
    """The sampled unreachable regions of a surface for a ball of radius ``tool_radius`` (module docstring)."""
    from symgeom.exact.coerce import to_rational

    R = float(to_rational(tool_radius, "tool_radius"))
    maps = curvature_map(surface, grid)
    us = sorted({float(m["box"][0]) for m in maps})
    vs = sorted({float(m["box"][2]) for m in maps})
    nu, nv = len(us) * grid, len(vs) * grid
    kind = np.zeros((nu, nv), dtype=np.int8)
    kmax = np.zeros((nu, nv))
    U, V = np.zeros((nu, nv)), np.zeros((nu, nv))
    X = np.zeros((nu, nv, 3))
    for m in maps:
        i0 = us.index(float(m["box"][0])) * grid
        j0 = vs.index(float(m["box"][2])) * grid
        sl = (slice(i0, i0 + grid), slice(j0, j0 + grid))
        wall = ~(m["nz"] > 0)
        conc = (m["kmax"] * R > 1) & ~wall
        kind[sl] = np.where(wall, 2, np.where(conc, 1, 0))
        kmax[sl], U[sl], V[sl], X[sl] = m["kmax"], m["u"], m["v"], m["x"]
    seen = np.zeros_like(kind, dtype=bool)
    regions = []
    for i in range(nu):
        for j in range(nv):
            if kind[i, j] == 0 or seen[i, j]:
                continue
            k = kind[i, j]
            stack, cells = [(i, j)], []
            seen[i, j] = True
            while stack:
                a, b = stack.pop()
                cells.append((a, b))
                for c, d in ((a + 1, b), (a - 1, b), (a, b + 1), (a, b - 1)):
                    if 0 <= c < nu and 0 <= d < nv and not seen[c, d] and kind[c, d] == k:
                        seen[c, d] = True
                        stack.append((c, d))
            idx = tuple(np.array(cells).T)
            half_u = (us[1] - us[0]) / grid / 2 if len(us) > 1 else _width(maps, 0) / grid / 2
            half_v = (vs[1] - vs[0]) / grid / 2 if len(vs) > 1 else _width(maps, 2) / grid / 2
            pts = X[idx]
            kk = kmax[idx]
            regions.append(
                Region(
                    CONCAVE if k == 1 else WALL,
                    (
                        float(U[idx].min() - half_u),
                        float(U[idx].max() + half_u),
                        float(V[idx].min() - half_v),
                        float(V[idx].max() + half_v),
                    ),
                    (*pts.min(axis=0).tolist(), *pts.max(axis=0).tolist()),
                    float(1.0 / kk.max()) if k == 1 else float("inf"),
                    len(cells),
                    len(cells) / float(nu * nv),
                )
            )
    return regions


def _width(maps: list[dict], k: int) -> float:
    b = maps[0]["box"]
    return float(b[k + 1] - b[k])


def certified_free_share(surface: Any, tool_radius: Any, depth: int = 3) -> float:
    """The share of the parameter domain *certified* free of both kinds of unreachable places, from the
    curvature bound xi = k1^2 + k2^2 (sec. 4.2.2, max |k| <= sqrt(xi)) and the normal numerator: a cell of a
    patch (halved up to ``depth`` times in u and v) counts when every control coefficient of the denominator of
    xi is positive, every ratio numerator / denominator of the coefficients is at most 1/R^2 (so xi <= 1/R^2 on
    the cell: no curvature radius below R at all), and every coefficient of the oriented n_z numerator is
    positive. Coefficients are exact, converted to floats and compared with a relative margin of 2^-30.

    >>> from symgeom.bezier import BezierSurface
    >>> certified_free_share(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]), 5)
    1.0
    """
    from symgeom.analysis.properties import SurfaceAnalysis
    from symgeom.exact.coerce import to_rational

    R = float(to_rational(tool_radius, "tool_radius"))
    S = as_bspline_surface(surface)
    sign = orientation(S)
    limit = 1.0 / (R * R) * (1 - 2.0**-30)
    total = 0.0
    patches = S.bezier_patches()
    for _, P in patches:
        A = SurfaceAnalysis(P)
        xi = np.array(A.xi.float_control_net(), dtype=float)
        nz = np.array(A.normal_numerator[2].float_control_net(), dtype=float)[..., 0] * sign

        def ok(x: np.ndarray, z: np.ndarray) -> bool:
            den, num = x[..., 0], x[..., 1]
            if not (np.all(den > 0) and np.all(z > 0)):
                return False
            return bool(np.max(num / den) <= limit)

        def share(x: np.ndarray, z: np.ndarray, d: int) -> float:
            if ok(x, z):
                return 1.0
            if d == 0:
                return 0.0
            out = 0.0
            for xa, za in zip(split_net(x, 0.5, 0), split_net(z, 0.5, 0)):
                for xb, zb in zip(split_net(xa, 0.5, 1), split_net(za, 0.5, 1)):
                    out += share(xb, zb, d - 1) / 4
            return out

        total += share(xi, nz, depth)
    return total / len(patches)


__all__ = ["CONCAVE", "WALL", "Region", "certified_free_share", "curvature_map", "orientation", "unreachable_regions"]
