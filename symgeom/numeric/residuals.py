"""Measured accuracy of a marched blend (issue 9, item 6): everything the output claims is measured here.

* marched spine points: |d_i - r| for both faces (r the law's radius there);
* fitted spine: the same at points between the samples, the feet dropped afresh; fitted trimlines: their
  distances from their faces;
* normals (Fig. 12): the angle between the normals of the blend and of the faces along the trimlines; along mu = 0
  the eq. (5) blend has the tangents a'(lambda) and s - a, s = c + r^2 (A + B) / (r^2 + A . B), A = a - c, B = b - c
  (likewise along mu = 1);
* the exact spine, where one exists: distances of the marched and fitted points (:mod:`.exact_spine`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgeom.errors import MarchingError
from symgeom.numeric.context import FLOAT, mp
from symgeom.numeric.exact_spine import distances_to_curves
from symgeom.numeric.fit import FittedBranch, blend_normal_angles
from symgeom.numeric.spine import Pair, target_radius


def _check_params(fb: FittedBranch, per_interval: int = 2) -> np.ndarray:
    lam = fb.lam
    parts = [lam[:-1] + (lam[1:] - lam[:-1]) * (k + 1) / (per_interval + 1) for k in range(per_interval)]
    return np.sort(np.concatenate(parts))


def point_residuals(
    samples: list, law: Any, pair: Pair | None = None, recheck_dps: int | None = None, recheck_count: int = 200
) -> dict:
    """Residuals at the marched points; with ``pair`` and ``recheck_dps`` also recomputed in mpmath at that many
    digits from the points' exact binary values, free of the float feet's rounding (``recheck_count`` points)."""
    d1 = np.array([float(s.a.r1) - float(s.radius) for s in samples])
    d2 = np.array([float(s.a.r2) - float(s.radius) for s in samples])
    recheck = None
    if pair is not None and recheck_dps is not None:
        ctx = mp(recheck_dps)
        hi = Pair(*pair.faces, ctx)
        e1, e2 = [], []
        step = max(1, len(samples) // recheck_count)
        for s in samples[::step]:
            q = tuple(ctx.num(x) for x in s.a.p)
            a = hi.assign(q, s.a)  # mpmath feet; Newton (parametric faces) starts from the float feet
            R = ctx.num(law.c) if law.constant else ctx.num(s.radius)
            e1.append(abs(a.r1 - R))
            e2.append(abs(a.r2 - R))
        recheck = {
            "digits": recheck_dps,
            "points": len(e1),
            "max_abs_distance1_minus_r": float(max(e1)),
            "max_abs_distance2_minus_r": float(max(e2)),
        }
    out = {
        "count": len(samples),
        "max_abs_distance1_minus_r": float(np.max(np.abs(d1))),
        "max_abs_distance2_minus_r": float(np.max(np.abs(d2))),
        "max_abs_distance1_minus_distance2": float(np.max(np.abs(d1 - d2))),
    }
    if not law.constant:
        g = [abs(float(law(s.a.theta(FLOAT), FLOAT)) - float(s.radius)) for s in samples]
        out["max_abs_radius_law"] = float(max(g))
    if recheck is not None:
        out["recomputed"] = recheck
    return out


def fitted_residuals(pair: Pair, law: Any, fb: FittedBranch, per_interval: int = 2) -> dict:
    """Residuals of the fitted spine, trimlines and blend normals at points between the samples."""
    xs = _check_params(fb, per_interval)
    C, A, B, dA, dB = fb.frames(xs)
    f1, f2 = pair.faces
    # nearest samples give the hints for the local projections
    idx = np.clip(np.searchsorted(fb.lam, xs) - 1, 0, len(fb.samples) - 1)
    e_spine = []
    e_t1 = []
    e_t2 = []
    ang1 = []
    ang2 = []
    for k in range(len(xs)):
        s = fb.samples[int(idx[k])]
        try:
            a = pair.assign(tuple(C[k]), s.a) if pair.ctx is FLOAT else pair.assign(tuple(map(pair.ctx.num, C[k])), s.a)
            r = float(target_radius(law, a, FLOAT)) if not law.constant else float(s.radius)
            e_spine.append(max(abs(float(a.r1) - r), abs(float(a.r2) - r)))
            ft1 = f1.foot(tuple(A[k]), FLOAT, s.a.f1)
            ft2 = f2.foot(tuple(B[k]), FLOAT, s.a.f2)
        except MarchingError:
            e_spine.append(float("inf"))
            continue
        e_t1.append(abs(float(ft1.distance)))
        e_t2.append(abs(float(ft2.distance)))
        if float(s.radius) == 0:
            continue  # the edge (r = 0): no blend surface, no normals to compare
        g1, g2 = blend_normal_angles(
            A[k], B[k], C[k], dA[k], dB[k], ft1.normal, ft2.normal, float(s.radius) if law.constant else None
        )
        ang1.append(g1)
        ang2.append(g2)
    return {
        "count": len(xs),
        "spine_max_abs_distance_minus_r": float(max(e_spine)),
        "trimline1_max_distance_to_surface1": float(max(e_t1)) if e_t1 else None,
        "trimline2_max_distance_to_surface2": float(max(e_t2)) if e_t2 else None,
        "normal_angle_trimline1_max": float(max(ang1)) if ang1 else None,
        "normal_angle_trimline2_max": float(max(ang2)) if ang2 else None,
        "fit_error_at_midpoints": fb.fit_error,
    }


def normal_angles(pair: Pair, law: Any, fb: FittedBranch, count: int = 400) -> dict:
    """Arrays for the continuity plots (Fig. 12): lambda and the angles between blend and base normals."""
    xs = np.linspace(*fb.domain, count)
    C, A, B, dA, dB = fb.frames(xs)
    idx = np.clip(np.searchsorted(fb.lam, xs) - 1, 0, len(fb.samples) - 1)
    out = {"lambda": xs, "angle1": np.zeros(count), "angle2": np.zeros(count), "radius": np.zeros(count)}
    f1, f2 = pair.faces
    for k in range(count):
        s = fb.samples[int(idx[k])]
        ft1 = f1.foot(tuple(A[k]), FLOAT, s.a.f1)
        ft2 = f2.foot(tuple(B[k]), FLOAT, s.a.f2)
        out["angle1"][k], out["angle2"][k] = blend_normal_angles(
            A[k], B[k], C[k], dA[k], dB[k], ft1.normal, ft2.normal, float(s.radius) if law.constant else None
        )
        Av, Bv = A[k] - C[k], B[k] - C[k]
        out["radius"][k] = float(s.radius) if law.constant else float(np.sqrt((Av @ Av + Bv @ Bv) / 2))
    return out


def exact_residuals(points: list, fitted_points: np.ndarray | None, curves: list, dps: int = 30) -> dict:
    """Distances of marched points (and fitted spine points) from the exact spine.

    >>> from symgeom.laguerre import OrientedPlane
    >>> from symgeom.numeric.exact_spine import exact_spines
    >>> spine = exact_spines(OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0), 1)   # the line y = z = 1
    >>> exact_residuals([(0.0, 1.0, 1.5), (2.0, 1.0, 1.0)], None, spine)
    {'marched_points_max_distance': 0.5, 'marched_points': 2}
    """
    d = distances_to_curves(points, curves, dps)
    out = {"marched_points_max_distance": max(d), "marched_points": len(d)}
    if fitted_points is not None and len(fitted_points):
        df = distances_to_curves([list(p) for p in fitted_points], curves, dps)
        out["fitted_spine_max_distance"] = max(df)
        out["fitted_points"] = len(df)
    return out


__all__ = ["exact_residuals", "fitted_residuals", "normal_angles", "point_residuals"]
