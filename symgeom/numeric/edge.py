"""Starting points on the edge (the intersection curve of the faces), Jaiswal et al. 2001, "Obtaining initial point
and plane of reference": one face (preferably a bounded one) is sampled on a grid, the signed distance to the
other face examined along every grid edge, and a sign change narrowed by bisection and polished by the corrector at
radius 0. A sign change through a jump of the foot point does not converge and is discarded; no sign change
anywhere is the diagnosable failure "no starting point".
"""

from __future__ import annotations

from typing import Any

from symgeom.errors import MarchingError
from symgeom.numeric.context import FLOAT, dist, to_floats
from symgeom.numeric.faces import Foot, FootError
from symgeom.numeric.spine import Assignment, Pair, correct


def _sampling_order(pair: Pair) -> tuple[int, int]:
    f1, f2 = pair.faces
    pref = {"parametric": 0, "sphere": 1}
    k1 = pref.get(f1.kind, 2 if f1.bounded() else 3)
    k2 = pref.get(f2.kind, 2 if f2.bounded() else 3)
    return (0, 1) if k1 <= k2 else (1, 0)


def edge_points(pair: Pair, n: int = 24, tol: Any = None, limit: int = 64, refine: int = 2) -> list[Assignment]:
    """Points of the edge (both distances 0 within ``tol``) found from an n x n grid, refined up to ``refine``
    times (2.5 n, 6 n) when the coarser grid finds none; at most ``limit``.

    >>> from symgeom.laguerre import OrientedPlane, SphereSurface
    >>> from symgeom.numeric import FLOAT, quadric_face
    >>> pair = Pair(quadric_face(OrientedPlane((0, 0, 1), 0)), quadric_face(SphereSurface((0, 0, 0, -1))), FLOAT)
    >>> all(abs(a.p[0] ** 2 + a.p[1] ** 2 - 1) + abs(a.p[2]) < 1e-12 for a in edge_points(pair))   # z = 0, r = 1
    True
    """
    last = None
    for k in range(refine + 1):
        m = int(n * (1, 2.5, 6, 15)[min(k, 3)])
        try:
            return _edge_points(pair, m, tol, limit)
        except MarchingError as err:
            if err.reason != "no-start" or "cannot search" in str(err):
                raise
            last = err
    raise last


def _edge_points(pair: Pair, n: int, tol: Any, limit: int) -> list[Assignment]:
    ctx = pair.ctx
    ia, ib = _sampling_order(pair)
    A, B = pair.faces[ia], pair.faces[ib]
    scale_len = max(A.scale(), B.scale())
    tol = tol if tol is not None else ctx.num(1e-12) * scale_len
    try:
        grid = A.samples(n, FLOAT)
    except FootError as err:
        raise MarchingError(
            "no-start",
            f"cannot search for a starting point: {err}; give 'bounds' (a box) or a 'start' point",
        ) from None
    vals: dict = {}
    starts = _nearest_sample_params(grid, B, n)

    def dB(idx):
        if idx not in vals:
            x = grid[idx[0]][idx[1]][1]
            try:
                ft = B.foot(x, FLOAT, starts.get(idx))
                vals[idx] = (float(ft.distance), ft)
            except (FootError, ZeroDivisionError):
                vals[idx] = (None, None)
        return vals[idx][0]

    found: list[Assignment] = []
    best_abs = (float("inf"), None)
    rows, cols = len(grid), len(grid[0])
    for i in range(rows):
        for j in range(cols):
            d0 = dB((i, j))
            if d0 is not None and abs(d0) < best_abs[0]:
                best_abs = (abs(d0), grid[i][j][1])
            for di, dj in ((1, 0), (0, 1)):
                i2, j2 = i + di, j + dj
                if i2 >= rows or j2 >= cols:
                    continue
                d1 = dB((i2, j2))
                if d0 is None or d1 is None or (d0 > 0) == (d1 > 0) or (d0 == 0 and d1 == 0):
                    continue
                pt = _bisect(A, B, grid[i][j][0], grid[i2][j2][0], d0, d1, vals[(i, j)][1])
                if pt is None:
                    continue
                a = _polish(pair, pt, tol)
                if a is None or not (a.f1.inside and a.f2.inside):
                    continue
                if all(float(dist(ctx, a.p, b.p)) > 1e-6 * scale_len for b in found):
                    found.append(a)
                if len(found) >= limit:
                    return found
    if not found:
        where = {"closest_sample": to_floats(best_abs[1])} if best_abs[1] is not None else {}
        raise MarchingError(
            "no-start",
            f"no starting point: the surfaces do not intersect within their domains (the smallest distance "
            f"found from {A.label} to {B.label} on a {n} x {n} grid is {best_abs[0]:.6g}"
            + (
                "; the signed distance comes close to 0 without changing sign: the surfaces may touch without "
                "crossing, which leaves no edge to blend)"
                if best_abs[0] < 1e-3 * scale_len
                else ")"
            ),
            where=where,
        )
    return found


def _nearest_sample_params(grid, B, n: int) -> dict:
    """For a parametric face B: per sample of A, a hint foot at the nearest of B's own samples (a start for
    Newton that is global up to the grid spacing); empty for closed-form faces."""
    if B.kind != "parametric":
        return {}
    import numpy as np

    bgrid = B.samples(n, FLOAT)
    bpts = np.array([[float(c) for c in p] for row in bgrid for _q, p in row])
    bpar = [q for row in bgrid for q, _p in row]
    out = {}
    for i, row in enumerate(grid):
        apts = np.array([[float(c) for c in p] for _q, p in row])
        d2 = ((apts[:, None, :] - bpts[None, :, :]) ** 2).sum(axis=-1)
        for j, k in enumerate(np.argmin(d2, axis=1)):
            q = tuple(apts[j])
            out[(i, j)] = Foot(q, q, (0.0, 0.0, 1.0), 0.0, bpar[int(k)])
    return out


def _bisect(A, B, pa, pb, da, db, hint=None, iters: int = 60):
    """A zero of the signed distance to B along the grid edge from params pa to pb of face A (floats)."""
    lo, hi = 0.0, 1.0
    for _ in range(iters):
        m = (lo + hi) / 2
        params = tuple(a + m * (b - a) for a, b in zip(pa, pb))
        try:
            x, _n = A.evaluate(params, FLOAT)  # an isolated singular point of A (no normal): no edge point here
            hint = B.foot(x, FLOAT, hint)
            d = float(hint.distance)
        except (FootError, ZeroDivisionError):
            return None
        if d == 0:
            return x
        if (d > 0) == (da > 0):
            lo, da = m, d
        else:
            hi = m
    params = tuple(a + (lo + hi) / 2 * (b - a) for a, b in zip(pa, pb))
    try:
        return A.evaluate(params, FLOAT)[0]
    except (FootError, ZeroDivisionError):
        return None


def _polish(pair: Pair, x, tol) -> Assignment | None:
    ctx = pair.ctx
    try:
        a = pair.global_assign(tuple(ctx.num(c) for c in x))
        return correct(pair, a, ctx.num(0), tol)
    except MarchingError:
        return None


__all__ = ["edge_points"]
