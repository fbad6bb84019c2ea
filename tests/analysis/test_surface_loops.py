"""Alg. 3.3 (Elber 1992, sec. 3.4): self-intersection curves by a polygon sweep in z, and the nu^ pre-test."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.analysis import surface_loops as sl
from symgeom.analysis.offset_surface import SurfaceOffset, as_bspline_surface
from symgeom.bezier import BezierSurface
from symgeom.errors import InputError


def nodal_surface() -> BezierSurface:
    """(u^2 - a + v^2, v, u (u^2 - a)), a = 1 + v/2: sheets u = +-sqrt(a) cross along (v^2, v, 0)."""
    x = {(2, 0): 1, (0, 0): -1, (0, 1): "-1/2", (0, 2): 1}
    z = {(3, 0): 1, (1, 0): -1, (1, 1): "-1/2"}
    return BezierSurface.from_monomial([x, {(0, 1): 1}, z], (3, 2)).patch("-8/5", "3/2", -1, 1)


def umbrella() -> BezierSurface:
    """The Whitney umbrella (u v, u, v^2): self-intersects along the z-axis, preimages (0, +-v), pinch at 0."""
    return BezierSurface.from_monomial([{(1, 1): 1}, {(1, 0): 1}, {(0, 2): 1}], (1, 2)).patch("-7/10", 1, -1, "4/5")


def trough(pieces_u: int = 8, pieces_v: int = 4):
    """(x, y, 2 x^2 + 3/10 y^2) on [-1, 1]^2 with knots inserted: principal radius 1/4 across the trough."""
    T = BezierSurface.from_monomial([{(1, 0): 1}, {(0, 1): 1}, {(2, 0): 2, (0, 2): "3/10"}], (2, 2))
    B = as_bspline_surface(T.patch(-1, 1, -1, 1))
    for k in range(1, pieces_u):
        B = B.insert_knot(0, fmpq(k, pieces_u))
    for k in range(1, pieces_v):
        B = B.insert_knot(1, fmpq(k, pieces_v))
    return B


def _dist_to_triangle_plane(T, p):
    n = np.cross(T[1] - T[0], T[2] - T[0])
    return abs((p - T[0]) @ n) / np.linalg.norm(n)


# ---- IntersectPolyPoly ---------------------------------------------------------------------------------------
def test_triangles_crossing_disjoint_coplanar():
    A = np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0]])
    B = np.array([[0.5, 0.5, -1], [0.5, 0.5, 1], [3, 0.5, 0]])
    p, q = sl.intersect_triangles(A, B, 1e-12)
    assert sorted([p.round(9).tolist(), q.round(9).tolist()]) == [[0.5, 0.5, 0.0], [1.5, 0.5, 0.0]]
    assert sl.intersect_triangles(A, B + np.array([0, 0, 2]), 1e-12) is None  # B wholly above A's plane
    assert sl.intersect_triangles(A, A * 0.5 + np.array([0.2, 0.2, 0]), 1e-12) is None  # coplanar: no segment
    touching = np.array([[0.5, 0.5, 0], [0.5, 0.5, 1], [1, 1.5, 1]])  # one vertex on A: a point, not a segment
    assert sl.intersect_triangles(A, touching, 1e-12) is None


def test_adjacent_triangles_intersect_trivially():
    # two triangles sharing an edge "intersect" along it: this is why the sweep must exclude neighbours
    A = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    B = np.array([[1.0, 0, 0], [0, 1, 0], [1, 1, 0.3]])
    p, q = sl.intersect_triangles(A, B, 1e-12)
    assert {tuple(p.round(9)), tuple(q.round(9))} == {(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)}


coords = st.floats(-1, 1, allow_nan=False, allow_infinity=False)
triangle = st.lists(st.lists(coords, min_size=3, max_size=3), min_size=3, max_size=3).map(np.array)


@settings(max_examples=200, deadline=None)
@given(triangle, triangle)
def test_triangle_segment_lies_on_both(A, B):
    seg = sl.intersect_triangles(A, B, 1e-12)
    back = sl.intersect_triangles(B, A, 1e-12)
    assert (seg is None) == (back is None)
    if seg is None:
        return
    for p in seg:
        for T in (A, B):
            assert _dist_to_triangle_plane(T, p) < 1e-7
            bary = sl._barycentric(T, p)
            assert bary.min() > -1e-6
    ends = sorted(tuple(p.round(6)) for p in seg)
    assert ends == sorted(tuple(p.round(6)) for p in back)


# ---- chaining ------------------------------------------------------------------------------------------------
def test_chain_closes_a_shuffled_loop():
    tri = sl._Triangles()
    for _ in range(2):
        tri.add(np.eye(3), np.array([[0.0, 0], [1, 0], [0, 1]]), (0, 1, 0, 1))
    square = [np.array(p, float) for p in ([0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0])]
    segs = [(0, 1, square[i], square[(i + 1) % 4]) for i in range(4)]
    segs = [segs[2], (0, 1, segs[0][3], segs[0][2]), segs[3], segs[1]]  # shuffled, one reversed
    (curve,) = sl._chain(segs, tri, 1e-9)
    assert curve.closed and len(curve.points) == 4 and curve.length == pytest.approx(4.0)
    (open_curve,) = sl._chain(segs[:3], tri, 1e-9)
    assert not open_curve.closed and len(open_curve.points) == 4 and open_curve.length == pytest.approx(3.0)


# ---- surfaces with known self-intersections -------------------------------------------------------------------
def test_nodal_surface_curve_and_preimages():
    S = nodal_surface()
    res = sl.surface_self_intersections(S, 1e-2)
    assert len(res.curves) == 1 and res.excluded_pairs > 0
    (c,) = res.curves
    P = c.points
    assert np.abs(P[:, 2]).max() < 1e-2 and np.abs(P[:, 0] - P[:, 1] ** 2).max() < 2e-2  # on (v^2, v, 0)
    assert P[:, 1].min() < -0.99 and P[:, 1].max() > 0.99  # the whole curve, boundary to boundary
    # preimages: u = +-sqrt(1 + v/2) on both sheets (patch parameters: u = -8/5 + 31/10 s, v = -1 + 2 t)
    u = lambda s: -1.6 + 3.1 * s  # noqa: E731
    v = 2 * c.params_a[:, 1] - 1
    ua, ub = u(c.params_a[:, 0]), u(c.params_b[:, 0])
    assert np.abs(np.abs(ua) - np.sqrt(1 + v / 2)).max() < 0.05
    assert (np.sign(ua) != np.sign(ub)).all()
    chk = sl.check_curves(S, res)
    assert chk.max_gap <= 2e-2 and chk.max_residual < 1e-9 and chk.min_separation > 0.4
    assert chk.max_moved < 2e-2


def test_umbrella_handle_on_the_axis():
    S = umbrella()
    res = sl.surface_self_intersections(S, 1e-2)
    P = np.vstack([c.points for c in res.curves])
    high = P[:, 2] > 0.1
    assert high.sum() > 10 and np.abs(P[high, :2]).max() < 1e-2
    assert P[:, 2].max() == pytest.approx(0.64, abs=1e-2)  # up to v = 4/5 (the shorter side of the handle)
    assert sl.check_curves(S, res).max_residual < 1e-9


def test_a_wider_neighbourhood_skips_more_pairs():
    S = nodal_surface()
    near = sl.surface_self_intersections(S, 2e-2)
    wide = sl.surface_self_intersections(S, 2e-2, neighbourhood=0.05)
    assert wide.excluded_pairs > near.excluded_pairs and wide.tested_pairs < near.tested_pairs
    assert len(wide.curves) == 1  # the preimages are >= 0.4 apart: the curve survives the wider exclusion
    huge = sl.surface_self_intersections(S, 2e-2, neighbourhood=1.0)
    assert huge.curves == [] and huge.tested_pairs == 0


def test_smooth_surface_has_no_curve():
    res = sl.surface_self_intersections(trough(2, 2), 1e-2)
    assert res.curves == [] and res.segments == 0 and res.excluded_pairs > 0 and res.triangles > 0
    chk = sl.check_curves(trough(2, 2), res)
    assert chk.points == 0


# ---- offsets: the nu^ pre-test and the sweep ------------------------------------------------------------------
def test_offset_past_the_focal_distance_self_intersects():
    O = SurfaceOffset.translate(trough(), "1/2")
    L = sl.offset_self_intersections(O, 1e-2)
    assert L.local_loops_possible and L.regions.labels().get("flipped")
    assert len(L.sweep.curves) == 1
    P = L.sweep.curves[0].points
    assert np.abs(P[:, 0]).max() < 1e-3  # the trough is symmetric in x: the curve lies in the plane x = 0
    chk = sl.check_curves(O.offset, L.sweep)
    assert chk.max_residual < 1e-9 and chk.min_separation > 0.3 and chk.max_gap < 1e-2


def test_offset_within_the_focal_distance_is_decided_exactly():
    O = SurfaceOffset.translate(trough(4, 2), "1/10")
    L = sl.offset_self_intersections(O, 1e-2)
    assert not L.local_loops_possible and L.sweep is None and "no local loop" in L.decided_by
    G = sl.offset_self_intersections(O, 1e-2, global_loops=True)
    assert G.sweep is not None and G.sweep.curves == []
    # the same pre-test with the surface and offset passed separately
    L2 = sl.offset_self_intersections(O.offset, 1e-2, surface=O.surface)
    assert not L2.local_loops_possible


# ---- hostile input ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("tol", [0, -1, float("nan"), float("inf")])
def test_bad_tolerance(tol):
    with pytest.raises(InputError, match="tolerance"):
        sl.surface_self_intersections(nodal_surface(), tol)


def test_bad_inputs():
    with pytest.raises(InputError, match="neighbourhood"):
        sl.surface_self_intersections(nodal_surface(), 1e-2, neighbourhood=-1)
    with pytest.raises(InputError, match="3-space"):
        sl.surface_self_intersections(BezierSurface([[[0, 0], [0, 1]], [[1, 0], [1, 1]]]), 1e-2)
    with pytest.raises(InputError, match="tolerance"):
        sl.surface_self_intersections(nodal_surface(), 1e-3, max_triangles=100)
    with pytest.raises(InputError, match="surface"):
        sl.offset_self_intersections(nodal_surface(), 1e-2)
