"""Elber 1992, sec. 5.2.2: gouge-free ball-end tool-centre paths, eq. (5.2), checked on emitted moves.

The toolpath of :mod:`symgeom.machining.toolpath` is re-derived on a fixture and checked two ways: the
certified branch-and-bound lower bound of :mod:`symgeom.machining.gouge` (method ``interval``: outward-margined
float bounds over convex hulls of subdivided patches) and an independent dense sampling of the moves against
the surface.
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from derivations import ELBER
from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier import BezierSurface
from symgeom.bezier.floateval import evaluate_grid
from symgeom.machining.gcode import ROUNDING, parse, write
from symgeom.machining.gouge import GougeChecker
from symgeom.machining.isocurves import Coverage, Isocurve
from symgeom.machining.toolpath import plan_toolpath
from symgeom.verify import Proved, check, result

DOME = BezierSurface(
    [
        [[0, 0, 0], [0, 5, 1], [0, 10, 0]],
        [[5, 0, fmpq(1, 2)], [5, 5, fmpq(3, 2)], [5, 10, fmpq(1, 2)]],
        [[10, 0, 0], [10, 5, 1], [10, 10, 0]],
    ]
)
DIMPLE = BezierSurface(
    [[[0, 0, 0], [0, 4, 0], [0, 8, 0]], [[4, 0, 0], [4, 4, -24], [4, 8, 0]], [[8, 0, 0], [8, 4, 0], [8, 8, 0]]]
)


def _uniform(S, n: int) -> Coverage:
    return Coverage(S, "u", [Isocurve(fmpq(k, n), fmpq(0), fmpq(1)) for k in range(n + 1)], [], None, None, None, 0)


def _sampled_min_distance(S, segments: np.ndarray, n: int = 201) -> np.ndarray:
    """The least distance from 9 points of each segment to an n x n grid of the patch (floats, BLAS: the squared
    distances |x|^2 + |p|^2 - 2 x.p in blocks of segments)."""
    s = np.linspace(0.0, 1.0, n)
    X = evaluate_grid(S.float_control_net(), S.rational, [s, s]).reshape(-1, 3)
    XX = np.einsum("ij,ij->i", X, X)[:, None]
    t = np.linspace(0.0, 1.0, 9)[None, :, None]
    segments = np.asarray(segments, dtype=float).reshape(-1, 2, 3)
    P = segments[:, 0, None, :] * (1 - t) + segments[:, 1, None, :] * t  # (segments, 9, 3)
    out = np.empty(len(segments))
    block = 64
    for k in range(0, len(segments), block):
        Q = P[k : k + block].reshape(-1, 3)
        d2 = XX + np.einsum("ij,ij->i", Q, Q)[None, :] - 2.0 * (X @ Q.T)
        out[k : k + block] = np.sqrt(np.maximum(d2.min(axis=0), 0.0)).reshape(-1, 9).min(axis=1)
    return out


@result(
    "elber1992.eq5.2",
    method="interval",
    title="Gouge-free ball-end tool centres against the whole untrimmed surface",
    source=f"{ELBER}, sec. 5.2.2, eq. (5.2)",
    printed="||T_c - S_i(u^i, v^i)||_2 >= T_r for all i, (u^i, v^i) over the untrimmed domain of S_i",
)
def eq5_2():
    R, H = 2, fmpq(1, 5)
    tol = float(H) / 10
    tp = plan_toolpath(DOME, tool_radius=R, scallop=H, coverage=_uniform(DOME, 8))
    required = R - tol - ROUNDING
    # pointwise: every exact centre is at distance exactly R from its contact point (rational unit normals)
    exact = all(
        sum((c[i] - q[i]) ** 2 for i in range(3)) == R * R
        for p in tp.passes
        for q, c in zip(p.path.contacts, p.path.centres)
        if c is not None
    )
    check(exact, "a centre is not at distance exactly R from its contact point")
    moves = [(a, b) for kind, a, b in parse(write(tp.program)) if kind == "G1"]
    segs = np.array(moves, dtype=float) + np.array([0.0, 0.0, R])
    cert = GougeChecker(DOME).check(segs[:, 0], segs[:, 1], required)
    check(bool(cert.ok.all()), "an emitted move is not certified gouge-free")
    sampled = _sampled_min_distance(as_bspline_surface(DOME).bezier_patches()[0][1], segs[::7])
    check(bool((sampled >= cert.clearance[::7] - 1e-9).all()), "a certified bound exceeds a sampled distance")
    check(float(sampled.min()) >= required, "a sampled move distance is below R - tolerance - rounding")
    # the printed condition on centres alone is not enough: a chord between two exact centres sags toward the
    # surface on a convex stretch, so the whole move must be checked (here a coarse chord on the dome)
    p = tp.passes[4]
    c0 = np.array([float(x) for x in p.path.centres[0]])
    c1 = np.array([float(x) for x in p.path.centres[len(p.path.centres) // 2]])
    sag = GougeChecker(DOME).check([c0], [c1], [R - 1e-6])
    check(not bool(sag.ok[0]), "a long chord of exact centres should come closer than R")
    # a concave spot tighter than the ball: the check rejects moves there, and sampling confirms real gouges
    tq = plan_toolpath(DIMPLE, tool_radius=R, scallop=H, coverage=_uniform(DIMPLE, 8))
    rejected = tq.report["gouge"]["rejected_moves"]
    check(rejected > 0, "the dimple of concave radius about 4/3 < R should reject moves")
    bad = [
        (p.tips[i], p.tips[i + 1])
        for p in tq.passes
        for i, c in enumerate(p.clearance)
        if np.isfinite(c) and c < required and p.tips[i] is not None and p.tips[i + 1] is not None
    ]
    bsegs = np.array([[[float(x) for x in a], [float(x) for x in b]] for a, b in bad]) + np.array([0.0, 0.0, R])
    dist = _sampled_min_distance(as_bspline_surface(DIMPLE).bezier_patches()[0][1], bsegs)
    check(float(dist.min()) < required, "no rejected move of the dimple is a sampled gouge")
    moves_q = [(a, b) for kind, a, b in parse(write(tq.program)) if kind == "G1"]
    qsegs = np.array(moves_q, dtype=float) + np.array([0.0, 0.0, R])
    qd = _sampled_min_distance(as_bspline_surface(DIMPLE).bezier_patches()[0][1], qsegs)
    check(float(qd.min()) >= required, "an emitted move over the dimple gouges (sampled)")
    return Proved(
        f"dome fixture (biquadratic, 10 x 10), R = {R}, 9 passes: every exact centre q + R n has ||c - q||^2 = R^2 "
        f"exactly; all {len(segs)} emitted G1 moves (4-decimal tool tips + R) certified at distance >= R - T - "
        f"rounding = {required:.6f} from the whole patch (min certified {cert.clearance.min():.6f}), every sampled "
        f"distance >= its certified bound (sampled min {sampled.min():.6f}); centres alone do not suffice: a long "
        f"chord between exact centres is refused; dimple fixture (concave radius ~4/3 < R): {rejected} moves "
        f"refused, sampled distance of the refused moves down to {dist.min():.4f} (real gouges), the emitted "
        f"program keeps >= {qd.min():.6f}"
    )
