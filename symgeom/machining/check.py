"""Measured (sampled) scallop height and clearance of an emitted ball-end program against its surface.

The independent check of a toolpath, used by the tests and shown by ``symgeom toolpath`` beside the certified
numbers. Every G1 move of the program (plunges included) is a *capsule*: the segment between its two ball
centres (tool tip + R in z) swept by the ball of radius R.

* **Scallop** (the contract's definition): for a surface point p with unit normal n (oriented to +z), h(p) is the
  smallest t >= 0 with p + t n in the union of the capsules; it is computed exactly per capsule (the ray against
  the cylinder piece and the two end spheres) for a samples x samples grid of parameter points per Bezier patch,
  and capped (default at R: points no ball reaches within the cap report the cap).
* **Clearance**: for every move, the distance from its centre segment to the surface, minimized over the grid
  and then refined by two zoomed 9 x 9 grids around the nearest sample (a measured upper estimate of the true
  minimum, not a certificate: that is :mod:`symgeom.machining.gouge`).

Floating point throughout (a measurement).

>>> from symgeom.bezier import BezierSurface
>>> plane = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
>>> prog = "G0 Z2\\nG0 X0 Y0.5\\nG1 Z0 F100\\nG1 X1 Y0.5 Z0 F100\\nG0 Z2"
>>> r = scallop_check(plane, prog, 1, samples=21)
>>> round(r.max_scallop, 6), round(r.min_clearance, 6)   # 1 - sqrt(1 - 0.5^2) at the edges y = 0, 1
(0.133975, 1.0)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier.floateval import evaluate_grid, evaluate_points
from symgeom.errors import InputError


@dataclass
class CheckResult:
    """``scallop``: h per sample (shape (K,)), ``points``/``uv``/``normals_z`` of the samples; ``max_scallop`` and
    where; ``min_clearance`` over the moves and the index of that move; ``moves`` the number of G1 moves."""

    scallop: np.ndarray
    points: np.ndarray
    uv: np.ndarray
    normals_z: np.ndarray
    max_scallop: float
    max_scallop_at: tuple[float, ...]
    min_clearance: float
    min_clearance_move: int
    clearances: np.ndarray
    moves: int


class _Sampler:
    def __init__(self, surface: Any):
        S = as_bspline_surface(surface)
        self.patches = []
        for (u0, u1, v0, v1), P in S.bezier_patches():
            net = np.array(P.float_control_net(), dtype=float)
            self.patches.append((float(u0), float(u1), float(v0), float(v1), net, bool(P.rational)))

    def _derivs(self, net: np.ndarray, rational: bool, s: np.ndarray, t: np.ndarray, grid: bool):
        h = 1e-6

        def ev(a, b):
            if grid:
                return evaluate_grid(net, rational, [a, b])
            return evaluate_points(net, rational, [a, b])

        P = ev(s, t)
        su = (ev(np.clip(s + h, 0, 1), t) - ev(np.clip(s - h, 0, 1), t)) / (
            (np.clip(s + h, 0, 1) - np.clip(s - h, 0, 1))[:, None, None]
            if grid
            else (np.clip(s + h, 0, 1) - np.clip(s - h, 0, 1))[:, None]
        )
        sv = (ev(s, np.clip(t + h, 0, 1)) - ev(s, np.clip(t - h, 0, 1))) / (
            (np.clip(t + h, 0, 1) - np.clip(t - h, 0, 1))[None, :, None]
            if grid
            else (np.clip(t + h, 0, 1) - np.clip(t - h, 0, 1))[:, None]
        )
        return P, su, sv

    def grid(self, samples: int):
        pts, nrm, uv, pid = [], [], [], []
        s = np.linspace(0.0, 1.0, samples)
        for k, (u0, u1, v0, v1, net, rat) in enumerate(self.patches):
            P, su, sv = self._derivs(net, rat, s, s, True)
            n = np.cross(su, sv)
            pts.append(P.reshape(-1, 3))
            nrm.append(n.reshape(-1, 3))
            U, V = np.meshgrid(u0 + s * (u1 - u0), v0 + s * (v1 - v0), indexing="ij")
            uv.append(np.stack([U.ravel(), V.ravel()], axis=1))
            pid.append(np.full(U.size, k))
        n = np.concatenate(nrm)
        ln = np.linalg.norm(n, axis=1)
        ln[ln == 0] = 1.0
        n = n / ln[:, None]
        return np.concatenate(pts), n, np.concatenate(uv), np.concatenate(pid)

    def points(self, k: int, s: np.ndarray, t: np.ndarray) -> np.ndarray:
        net, rat = self.patches[k][4:]
        return evaluate_points(net, rat, [np.clip(s, 0, 1), np.clip(t, 0, 1)])


def program_segments(program: Any, tool_radius: float) -> np.ndarray:
    """The G1 moves of a G-code text (or an (M, 2, 3) array of centre segments) as ball-centre segments."""
    if isinstance(program, str):
        from symgeom.machining.gcode import parse

        segs = [(a, b) for kind, a, b in parse(program) if kind == "G1" and a != b]
        arr = np.array(segs, dtype=float).reshape(-1, 2, 3)
        arr[..., 2] += tool_radius
        return arr
    arr = np.asarray(program, dtype=float)
    if arr.ndim != 3 or arr.shape[1:] != (2, 3):
        raise InputError("a program is G-code text or an array of centre segments of shape (M, 2, 3)")
    return arr


def _ray_capsules(p: np.ndarray, n: np.ndarray, A: np.ndarray, B: np.ndarray, R: float) -> np.ndarray:
    """Smallest t >= 0 with p + t n in the capsule (A, B, R), per pair (arrays broadcast), inf when none."""
    best = np.full(np.broadcast_shapes(p.shape[:-1], A.shape[:-1]), np.inf)

    def consider(lo, hi):
        lo = np.maximum(lo, 0.0)
        ok = hi >= lo
        np.copyto(best, np.minimum(best, np.where(ok, lo, np.inf)))

    for C in (A, B):
        w = p - C
        b = np.sum(w * n, axis=-1)
        c = np.sum(w * w, axis=-1) - R * R
        disc = b * b - c
        with np.errstate(invalid="ignore"):
            sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        consider(np.where(disc >= 0, -b - sq, np.inf), np.where(disc >= 0, -b + sq, -np.inf))
    d = B - A
    dd = np.sum(d * d, axis=-1)
    dd_safe = np.where(dd > 0, dd, 1.0)
    w = p - A
    nd = np.sum(n * d, axis=-1)
    wd = np.sum(w * d, axis=-1)
    n_perp = n - (nd / dd_safe)[..., None] * d
    w_perp = w - (wd / dd_safe)[..., None] * d
    a = np.sum(n_perp * n_perp, axis=-1)
    b = np.sum(w_perp * n_perp, axis=-1)
    c = np.sum(w_perp * w_perp, axis=-1) - R * R
    disc = b * b - a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        a_safe = np.where(a > 1e-300, a, 1.0)
        c_lo = np.where(a > 1e-300, (-b - sq) / a_safe, np.where(c <= 0, -np.inf, np.inf))
        c_hi = np.where(a > 1e-300, (-b + sq) / a_safe, np.where(c <= 0, np.inf, -np.inf))
        # the axial parameter s(t) = (wd + t nd) / dd must be in [0, 1]
        s_lo = np.where(np.abs(nd) > 1e-300, (-wd) / np.where(nd != 0, nd, 1.0), -np.inf)
        s_hi = np.where(np.abs(nd) > 1e-300, (dd - wd) / np.where(nd != 0, nd, 1.0), np.inf)
    lo_ax = np.where(nd >= 0, s_lo, s_hi)
    hi_ax = np.where(nd >= 0, s_hi, s_lo)
    inside_ax = (wd >= 0) & (wd <= dd)
    lo_ax = np.where(np.abs(nd) > 1e-300, lo_ax, np.where(inside_ax, -np.inf, np.inf))
    hi_ax = np.where(np.abs(nd) > 1e-300, hi_ax, np.where(inside_ax, np.inf, -np.inf))
    valid = (dd > 0) & (disc >= 0)
    consider(np.where(valid, np.maximum(c_lo, lo_ax), np.inf), np.where(valid, np.minimum(c_hi, hi_ax), -np.inf))
    return best


def _point_segment_distance(p: np.ndarray, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    d = B - A
    w = p - A
    dd = np.sum(d * d, axis=-1)
    lam = np.clip(np.sum(w * d, axis=-1) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    diff = w - lam[..., None] * d
    return np.sqrt(np.sum(diff * diff, axis=-1))


def scallop_check(surface: Any, program: Any, tool_radius: Any, samples: int = 120, cap: Any = None) -> CheckResult:
    """Sample the surface (``samples`` x ``samples`` per Bezier patch) and measure the scallop height against all
    swept balls of the program's G1 moves, and each move's clearance from the surface (module docstring).
    ``program``: G-code text (tool-tip coordinates) or an (M, 2, 3) array of ball-centre segments; scallops
    above ``cap`` (default R) are reported as ``cap``."""
    if not isinstance(samples, int) or not 2 <= samples <= 2000:
        raise InputError("samples must be a whole number from 2 to 2000")
    R = float(tool_radius)
    cap = R if cap is None else min(R, float(cap))
    segs = program_segments(program, R)
    sam = _Sampler(surface)
    pts, nrm, uv, pid = sam.grid(samples)
    flip = np.sign(np.sum(np.sign(nrm[:, 2]))) or 1.0
    nrm = nrm * flip
    K, M = len(pts), len(segs)
    h = np.full(K, cap)
    clear = np.full(M, np.inf)
    near = np.zeros(M, dtype=np.int64)
    if M:
        A, B = segs[:, 0], segs[:, 1]
        lo = np.minimum(A, B) - R
        hi = np.maximum(A, B) + R
        size = max(R, 1e-9)
        # uniform xy cells of side R: capsules listed in every cell their box meets
        cell_of = np.floor(pts[:, :2] / size).astype(np.int64)
        keys: dict[tuple[int, int], list[int]] = {}
        clo = np.floor(lo[:, :2] / size).astype(np.int64)
        chi = np.floor(hi[:, :2] / size).astype(np.int64)
        for m in range(M):
            for i in range(clo[m, 0], chi[m, 0] + 1):
                for j in range(clo[m, 1], chi[m, 1] + 1):
                    keys.setdefault((i, j), []).append(m)
        order = np.lexsort((cell_of[:, 1], cell_of[:, 0]))
        cs = cell_of[order]
        bounds = np.flatnonzero(np.any(np.diff(cs, axis=0) != 0, axis=1)) + 1
        for grp in np.split(order, bounds):
            key = (int(cell_of[grp[0], 0]), int(cell_of[grp[0], 1]))
            ms = np.array(keys.get(key, []), dtype=np.int64)
            if not len(ms):
                continue
            P = pts[grp]
            Nn = nrm[grp]
            for c0 in range(0, len(ms), 512):
                mm = ms[c0 : c0 + 512]
                d = _point_segment_distance(P[:, None, :], A[mm][None], B[mm][None])
                j = np.argmin(d, axis=0)
                dj = d[j, np.arange(len(mm))]
                better = dj < clear[mm]
                clear[mm[better]] = dj[better]
                near[mm[better]] = grp[j[better]]
                ii, kk = np.nonzero(d <= R + cap)
                if len(ii):
                    t = _ray_capsules(P[ii], Nn[ii], A[mm[kk]], B[mm[kk]], R)
                    np.minimum.at(h, grp[ii], t)
        clear = _refine(sam, samples, segs, clear, near, uv, pid)
    h = np.minimum(h, cap)
    i = int(np.argmax(np.where(nrm[:, 2] > 0, h, -1))) if K else 0
    at = (*uv[i].tolist(), *pts[i].tolist()) if K else ()
    k = int(np.argmin(clear)) if M else -1
    return CheckResult(
        scallop=h,
        points=pts,
        uv=uv,
        normals_z=nrm[:, 2],
        max_scallop=float(h[i]) if K else 0.0,
        max_scallop_at=tuple(at),
        min_clearance=float(clear[k]) if M else float("inf"),
        min_clearance_move=k,
        clearances=clear,
        moves=M,
    )


def _refine(sam: _Sampler, samples: int, segs, clear, near, uv, pid) -> np.ndarray:
    """Zoom twice on a 9 x 9 parameter grid around each move's nearest sample."""
    out = clear.copy()
    ok = np.isfinite(clear)
    idx = np.flatnonzero(ok)
    if not len(idx):
        return out
    g = np.linspace(-1.0, 1.0, 9)
    for k in np.unique(pid[near[idx]]):
        sel = idx[pid[near[idx]] == k]
        u0, u1, v0, v1, _, _ = sam.patches[k]
        s = (uv[near[sel], 0] - u0) / (u1 - u0)
        t = (uv[near[sel], 1] - v0) / (v1 - v0)
        step = 1.0 / (samples - 1)
        A, B = segs[sel, 0], segs[sel, 1]
        for _ in range(3):
            S = (s[:, None, None] + step * g[None, :, None] + 0 * g[None, None, :]).reshape(len(sel), -1)
            T = (t[:, None, None] + 0 * g[None, :, None] + step * g[None, None, :]).reshape(len(sel), -1)
            S, T = np.clip(S, 0, 1), np.clip(T, 0, 1)
            P = sam.points(int(k), S.ravel(), T.ravel()).reshape(len(sel), -1, 3)
            d = _point_segment_distance(P, A[:, None, :], B[:, None, :])
            j = np.argmin(d, axis=1)
            r = np.arange(len(sel))
            out[sel] = np.minimum(out[sel], d[r, j])
            s, t = S[r, j], T[r, j]
            step /= 4
    return out


__all__ = ["CheckResult", "program_segments", "scallop_check"]
