"""Elber 1992, chapter 3, the rest: Alg. 3.3 (surface self-intersection curves) and Tables 3.2 and 3.3.

Alg. 3.3 is numeric (symgeom.analysis.surface_loops, floats); Tables 3.2 and 3.3 go through the exact offsets of
symgeom.analysis.offset and symgeom.analysis.offset_surface, as far as the printed data allows.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from flint import fmpq

from derivations import ELBER
from symgeom.analysis import surface_loops as sl
from symgeom.analysis.normals import round_rational
from symgeom.analysis.offset import offset_curve
from symgeom.analysis.offset_surface import SurfaceOffset, as_bspline_surface, surface_normal
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.exact.field import exact
from symgeom.verify import Erratum, Proved, check, result

TABLE_3_2 = {1: "0.22", 2: "0.197", 3: "0.187", 4: "0.182", 5: "0.179", 16: "0.178", 21: "0.083", 22: "0.040"}
TABLE_3_3 = ["2.574", "1.43", "0.964", "0.804", "0.733", "0.691"]  # steps 1-6; then 20: 0.616, 21-25, 26: < 0.01


def nodal_surface() -> BezierSurface:
    """(u^2 - a + v^2, v, u (u^2 - a)), a = 1 + v/2, u in [-8/5, 3/2], v in [-1, 1]: the sheets u = +-sqrt(a)
    cross along the parabola (v^2, v, 0)."""
    x = {(2, 0): 1, (0, 0): -1, (0, 1): "-1/2", (0, 2): 1}
    z = {(3, 0): 1, (1, 0): -1, (1, 1): "-1/2"}
    return BezierSurface.from_monomial([x, {(0, 1): 1}, z], (3, 2)).patch("-8/5", "3/2", -1, 1)


def trough() -> BSplineSurface:
    """(x, y, 2 x^2 + 3/10 y^2) on [-1, 1]^2, 8 x 4 Bezier pieces: principal radius 1/4 across the trough."""
    T = BezierSurface.from_monomial([{(1, 0): 1}, {(0, 1): 1}, {(2, 0): 2, (0, 2): "3/10"}], (2, 2))
    B = as_bspline_surface(T.patch(-1, 1, -1, 1))
    for k in range(1, 8):
        B = B.insert_knot(0, fmpq(k, 8))
    for k in range(1, 4):
        B = B.insert_knot(1, fmpq(k, 4))
    return B


@result(
    "elber1992.alg3.3",
    method="numeric",
    title="Alg. 3.3: self-intersection curves of an offset surface by a polygon sweep in z",
    source=f"{ELBER}, sec. 3.4, Alg. 3.3, Fig. 3.15",
    printed="Q <- S(u,v), a priority queue sorted by minimum z; P <- empty, the active polygons; ... if isFlat(Obj, "
    "tau) convert to polygons, and for each polygon L <- L U InterActiveList(P_i, z, P, Q) else subdivide ...; "
    "InterActiveList: for each P_i in P_active: if maximumZ(P_i) < z remove it, else M <- M U "
    "IntersectPolyPoly(P, P_i); insert P to P_active",
)
def alg3_3():
    # 1. a surface whose self-intersection is known exactly: the parabola (v^2, v, 0), preimages u = +-sqrt(a)
    N = nodal_surface()
    res = sl.surface_self_intersections(N, 1e-2)
    check(len(res.curves) == 1, f"one self-intersection curve expected, got {len(res.curves)}")
    P = res.curves[0].points
    off = float(np.abs(P[:, 2]).max() + np.abs(P[:, 0] - P[:, 1] ** 2).max())
    check(off < 2e-2, f"the curve is {off:.3g} away from (v^2, v, 0)")
    check(P[:, 1].min() < -0.99 and P[:, 1].max() > 0.99, "the curve should run from boundary to boundary")
    chk = sl.check_curves(N, res)
    check(chk.max_residual < 1e-9 and chk.min_separation > 0.4, f"the independent check failed: {chk}")
    # 2. the defect: adjacent polygons share edges and 'intersect' trivially along them
    A = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    B = np.array([[1.0, 0, 0], [0, 1, 0], [1, 1, 0.3]])
    check(sl.intersect_triangles(A, B, 1e-12) is not None, "two triangles sharing an edge should meet along it")
    smooth = sl.surface_self_intersections(trough(), 2e-2)
    check(smooth.curves == [] and smooth.excluded_pairs > 0, "the smooth trough must give no curve")
    # 3. an offset past the focal distance: the exact nu^ pre-test says loops exist, the sweep finds the curve
    O = SurfaceOffset.translate(trough(), "1/2")
    L = sl.offset_self_intersections(O, 1e-2)
    check(L.local_loops_possible and L.sweep is not None and len(L.sweep.curves) == 1, "one offset loop curve")
    Q = L.sweep.curves[0].points
    check(float(np.abs(Q[:, 0]).max()) < 1e-3, "the symmetric trough's offset loop should lie in x = 0")
    chk_o = sl.check_curves(O.offset, L.sweep)
    check(chk_o.max_residual < 1e-9 and chk_o.min_separation > 0.3, f"the offset check failed: {chk_o}")
    near = sl.offset_self_intersections(SurfaceOffset.translate(trough(), "1/10"), 1e-2)
    check(not near.local_loops_possible and near.sweep is None, "d = 1/10 < 1/4: no local loop, sweep skipped")
    return Erratum(
        wrong="InterActiveList intersects P with every active polygon P_i, including the polygons adjacent to it in "
        "the tessellation, which share edges and vertices with P and 'intersect' trivially (not discussed); "
        "IntersectPolyPoly's robustness and the assembly of the segments into curves are left open",
        corrected="skip pairs whose parameter cells touch (or lie within a given neighbourhood) or that share a "
        "vertex in 3-space; intersect triangles by the plane-interval method with snapped signed distances "
        "(coplanar and single-point contacts give no segment); chain the segments at mutually nearest "
        "endpoints into polylines carrying both parameter preimages; run the exact nu^ < 0 pre-test (3.9) "
        "first for offsets",
        evidence=f"floats: on (u^2 - a + v^2, v, u (u^2 - a)), a = 1 + v/2, with tau = 0.01 the sweep gives one "
        f"polyline of {len(P)} points ({res.leaves} flat leaves, {res.triangles} triangles, {res.tested_pairs} "
        f"pairs tested, {res.excluded_pairs} adjacent pairs skipped), within {off:.2g} of the exact curve "
        f"(v^2, v, 0); the preimages of every vertex give |S(a) - S(b)| <= {chk.max_gap:.2g} and Gauss-Newton "
        f"moves them onto S(a*) = S(b*) (residual {chk.max_residual:.1g}, moved <= {chk.max_moved:.2g}, "
        f"|a* - b*| >= {chk.min_separation:.2f}); two triangles sharing an edge meet along it, and the smooth "
        f"trough (x, y, 2x^2 + 3/10 y^2) gives no curve only because {smooth.excluded_pairs} adjacent pairs "
        f"are skipped; offset by d = 1/2 (> radius 1/4) its nu^ regions are {L.regions.labels()} and the sweep "
        f"finds one curve of {len(Q)} points in x = 0 (|x| <= {float(np.abs(Q[:, 0]).max()):.1g}, residual "
        f"after refinement {chk_o.max_residual:.1g}); offset by 1/10 the certified nu^ > 0 skips the sweep",
        kind="thesis",
    )


@result(
    "elber1992.table3.2",
    method="identity",
    title="Table 3.2: perturbation, then refinement, on a curve without an exact offset (Fig. 3.6)",
    source=f"{ELBER}, sec. 3.2, Table 3.2, Fig. 3.6",
    printed="steps 1-5: 0.22, 0.197, 0.187, 0.182, 0.179; ...; 16: 0.178 (no improvement - refinement stage); "
    "21: 0.083; 22: 0.040; 23: < 0.04 (tolerance met); tolerance 0.04; the curve, d and the control points of "
    "Fig. 3.6 are not given",
)
def table3_2():
    C = BezierCurve([[0, 0], [1, 2], [3, 3], [4, 0]])
    res = offset_curve(C, "1/2", "1/25", method="perturb+refine", bits=48)
    kinds = [h["kind"] for h in res.history]
    vals = [h["exact"] for h in res.history]
    check(res.bound <= fmpq(1, 25), "the tolerance 0.04 is not met")
    first_refine = kinds.index("refine")
    perturbs = vals[:first_refine]
    check(first_refine >= 3, "perturbation should run several steps before it stalls")
    check(all(b < a for a, b in zip(perturbs, perturbs[1:])), "perturbation should improve until it stalls")
    check(perturbs[-1] > fmpq(1, 25), "perturbation alone should stall above the tolerance (no exact offset)")
    check(perturbs[-1] / perturbs[0] > fmpq(1, 5), "the perturbation should level off, not converge")
    printed = [float(TABLE_3_2[k]) for k in (1, 2, 3, 4, 5, 16)]
    check(all(b < a for a, b in zip(printed, printed[1:])), "the printed perturbation stage decreases")
    check(not float(TABLE_3_2[22]) < 0.04, "step 22 prints 0.040: not yet below the tolerance")
    return Proved(
        "not reproducible numerically: the thesis gives neither the curve of Fig. 3.6 nor d nor its control "
        "points. Its schedule is reproduced exactly on another curve with no exact NURBS offset (the cubic (0,0), "
        "(1,2), (3,3), (4,0) offset by 1/2, tolerance 0.04, Alg. 3.2 until it stalls, then Alg. 3.1): "
        + ", ".join(f"{k} {float(v):.3f}" for k, v in zip(kinds, vals))
        + f"; perturbation levels off at {float(perturbs[-1]):.3f} (the table's plateau is 0.178, a ratio "
        f"0.178/0.22 = 0.81; here {float(perturbs[-1] / perturbs[0]):.2f}), refinement then meets the "
        "tolerance. The printed step 22 (0.040) is not below 0.04, so it was rounded from slightly above",
    )


def _sphere_9x5() -> BSplineSurface:
    """The standard rational biquadratic unit sphere: 9 x 5 control points (four 90-degree arcs around, two in
    the profile), weights 1 and sqrt(2)/2, collapsed rows at the poles; homogeneous points (w, w x, w y, w z)."""
    h = exact("sqrt(2)") / 2
    around = [(1, 0, 1), (h, h, h), (0, 1, 1), (-h, h, h), (-1, 0, 1), (-h, -h, h), (0, -1, 1), (h, -h, h), (1, 0, 1)]
    profile = [(0, -1, 1), (h, -h, h), (1, 0, 1), (h, h, h), (0, 1, 1)]
    rows = [[[cw * pw, cx * pr, cy * pr, cw * pz] for pr, pz, pw in profile] for cx, cy, cw in around]
    ku = KnotVector([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], 2)
    kv = KnotVector([0, 0, 0, 1, 1, 2, 2, 2], 2)
    return BSplineSurface((2, 2), (ku, kv), rows, True)


def _sphere_offset(d) -> SurfaceOffset:
    """The control-point translation of the 9 x 5 sphere; at the poles (F_u x F_v = 0) the limit normals -+z."""
    S = _sphere_9x5()
    nu, nv = S.knots_u.greville(), S.knots_v.greville()
    normals, flags = [], []
    for u in nu:
        row = [surface_normal(S, u, v) for v in nv[1:-1]]
        normals.append([[0, 0, -1], *[n for n, _ in row], [0, 0, 1]])
        flags.append([True, *[e for _, e in row], True])
    mags = [[d for _ in nv] for _ in nu]
    return SurfaceOffset(S, d, None, nu, nv, normals, flags, mags, 64)


def _round64(x, r2):
    """a + b sqrt 2 with a and b rounded to 2^-64 (the magnitudes stay short in Q(sqrt 2))."""
    if not getattr(x, "used_radicals", ()):
        return round_rational(x if not hasattr(x, "to_rational") else x.to_rational(), 64)
    c = x.radical_conjugate(x.used_radicals[0])
    a, b = (x + c) / 2, (x - c) / (2 * r2)
    a = a.to_rational() if hasattr(a, "to_rational") else a
    b = b.to_rational() if hasattr(b, "to_rational") else b
    return round_rational(a, 64) + round_rational(b, 64) * r2


@result(
    "elber1992.table3.3",
    method="identity",
    title="Table 3.3: perturbation of the offset of the unit sphere (Fig. 3.7)",
    source=f"{ELBER}, sec. 3.2, Table 3.3, Fig. 3.7",
    printed="steps 1-6: 2.574, 1.43, 0.964, 0.804, 0.733, 0.691; ...; 20: 0.616 (no improvement - refinement "
    "stage); 21-25: 0.296, 0.238, 0.186, 0.146, 0.115; 26: < 0.01 (tolerance met); 'it does not converge to the "
    "exact offset'; d and the sphere's representation are not given",
)
def table3_3():
    r2 = exact("sqrt(2)")
    d = fmpq(3991, 2000)  # fitted: the initial bound is (1 - sqrt(2)/4) d^2 exactly
    cur = _sphere_offset(d)
    check(cur.bound == (1 - r2 / 4) * d * d, "the initial coefficient bound should be (1 - sqrt 2 / 4) d^2")
    vals = [cur.bound]
    for _ in range(4):
        mags = [
            [_round64(s - cur.error_at(u, v) / (2 * d), r2) for v, s in zip(cur.nodes_v, row)]
            for u, row in zip(cur.nodes_u, cur.magnitudes)
        ]
        cur = replace(cur, magnitudes=mags, _pieces=None, history=[])
        vals.append(cur.bound)
    got = [float(v) for v in vals]
    check(round(got[0], 3) == 2.574, f"step 1 should match the printed 2.574 at d = 1.9955, got {got[0]:.4f}")
    check(all(b < a for a, b in zip(got, got[1:])), "perturbation should decrease the bound")
    check(got[-1] > 0.5, "the sphere's perturbation should still be far from the exact offset")
    mismatch = [k + 1 for k in range(1, 5) if abs(got[k] - float(TABLE_3_3[k])) > 0.05]
    check(mismatch == [2, 3, 4, 5], "steps 2-5 unexpectedly match the table")
    return Proved(
        "partly reproduced, through symgeom.analysis.offset_surface on the standard 9 x 5 rational biquadratic "
        "unit sphere (weights sqrt(2)/2, exact in Q(sqrt 2); pole normals -+z, the limit), Alg. 3.2's step "
        "-epsilon/(2d) with magnitudes rounded to 2^-64 in both Q-coordinates: the initial bound is exactly "
        "(1 - sqrt(2)/4) d^2, so the printed 2.574 fixes d = 1.9955 (about 2; d is not stated); steps 1-5 are "
        + ", ".join(f"{g:.3f}" for g in got)
        + " against the printed 2.574, 1.43, 0.964, 0.804, 0.733: step 1 only (and the decrease). The plateau "
        "(the thesis's 'does not converge to the exact offset') lies beyond the 5 steps run here; the research "
        "digest's longer run of this setup levelled off at 0.611 by step 20 (printed 0.616). Not reproducible: steps "
        "2-25, because the sphere's representation (other constructions with 3, 4, 6 arcs around and 2-4 in the "
        "profile fail too), its node normals and d are not given; the last row (< 0.01 after 0.115 with a steady "
        "factor of 0.79) suggests elided steps or a tolerance of 0.1. Steps beyond 5 are not run here: the "
        "Q(sqrt 2) coefficients of epsilon grow past a 5 s budget",
    )
