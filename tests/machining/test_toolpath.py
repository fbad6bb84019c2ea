"""Toolpath assembly: gouge-free moves, contact, scallop (sampled against the swept balls), lifts, chords."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier import BezierSurface
from symgeom.bezier.floateval import evaluate_points
from symgeom.machining.centres import centre_path
from symgeom.machining.check import scallop_check
from symgeom.machining.gcode import ROUNDING, write
from symgeom.machining.toolpath import plan_toolpath
from tests.machining._stub import uniform_coverage

DOME = BezierSurface(  # 10 x 10 mm, a gentle dome (no concave radius below 2)
    [
        [[0, 0, 0], [0, 5, 1], [0, 10, 0]],
        [[5, 0, fmpq(1, 2)], [5, 5, fmpq(3, 2)], [5, 10, fmpq(1, 2)]],
        [[10, 0, 0], [10, 5, 1], [10, 10, 0]],
    ]
)
DIMPLE = BezierSurface(  # 8 x 8 mm with a dip of concave radius about 1 in the middle
    [
        [[0, 0, 0], [0, 4, 0], [0, 8, 0]],
        [[4, 0, 0], [4, 4, -24], [4, 8, 0]],
        [[8, 0, 0], [8, 4, 0], [8, 8, 0]],
    ]
)


def _vertex_distances(surface, program_text, R, n=241):
    """Sampled distance from each emitted cutting vertex (ball centre) to the surface."""
    from symgeom.machining.gcode import parse

    S = as_bspline_surface(surface)
    pts = []
    s = np.linspace(0, 1, n)
    U, V = np.meshgrid(s, s, indexing="ij")
    for _, P in S.bezier_patches():
        pts.append(evaluate_points(P.float_control_net(), P.rational, [U.ravel(), V.ravel()]))
    X = np.concatenate(pts)
    C = np.array([b for kind, a, b in parse(program_text) if kind == "G1"], dtype=float)
    C[:, 2] += R
    return np.array([np.min(np.linalg.norm(X - c, axis=1)) for c in C])


@pytest.fixture(scope="module")
def dome_plan():
    return plan_toolpath(DOME, tool_radius=2, scallop="1/5", coverage=uniform_coverage(DOME, 16))


def test_every_move_is_clear_and_every_cutting_point_touches(dome_plan):
    R, tol = 2.0, 0.02
    text = write(dome_plan.program)
    res = scallop_check(DOME, text, R, samples=60)
    assert res.min_clearance >= R - tol - ROUNDING
    assert dome_plan.report["gouge"]["rejected_moves"] == 0
    assert dome_plan.report["gouge"]["min_certified_clearance"] >= R - tol - ROUNDING
    d = _vertex_distances(DOME, text, R)
    # plunge ends and cutting vertices touch (up to the rounding and the sampling of the surface)
    touching = d[d < R + 0.5]
    assert len(touching) >= dome_plan.report["points"] - 2 * dome_plan.report["runs"]
    assert touching.max() <= R + ROUNDING + 2e-3


def test_chords_stay_within_half_the_tolerance_of_the_ideal_centres():
    S = as_bspline_surface(DOME)
    R = fmpq(2)
    p = centre_path(S, level=fmpq(1, 3), start=fmpq(0), end=fmpq(1), tool_radius=R, target=fmpq(1, 100))
    assert max(p.chord_bounds) <= 0.01
    # ideal centres between the vertices against the emitted chords
    from symgeom.analysis.offset_surface import surface_normal

    worst = 0.0
    for i in range(0, len(p.params) - 1, 3):
        a, b = p.params[i], p.params[i + 1]
        A = np.array([float(x) for x in p.centres[i]])
        B = np.array([float(x) for x in p.centres[i + 1]])
        for k in (1, 2, 3):
            t = a + (b - a) * fmpq(k, 4)
            q = S.evaluate_exact_point(t, fmpq(1, 3)) if hasattr(S, "evaluate_exact_point") else None
            P = DOME.evaluate_exact([t, fmpq(1, 3)])
            n, _ = surface_normal(S, t, fmpq(1, 3))
            c = np.array([float(P[j] + R * n[j]) for j in range(3)])
            lam = np.clip(np.dot(c - A, B - A) / np.dot(B - A, B - A), 0, 1)
            worst = max(worst, float(np.linalg.norm(A + lam * (B - A) - c)))
            del q
    assert worst <= 0.01


def test_adaptive_passes_leave_no_scallop_above_h():
    R, H = 2, fmpq(1, 5)
    tp = plan_toolpath(DOME, tool_radius=R, scallop=H)
    cert = tp.report["certified_max_scallop"]
    assert cert is not None and cert <= float(H)
    res = scallop_check(DOME, write(tp.program), R, samples=80)
    assert res.max_scallop <= float(H)
    assert res.min_clearance >= R - float(H) / 10 - ROUNDING


def test_direction_v_cuts_along_v(dome_plan):
    tp = plan_toolpath(DOME, tool_radius=2, scallop="1/5", direction="v", coverage=uniform_coverage(DOME, 16, "v"))
    moves = [(b[0] - a[0], b[1] - a[1]) for a, b in zip(tp.program.runs[0], tp.program.runs[0][1:])]
    assert all(abs(dy) > abs(dx) for dx, dy in moves)
    res = scallop_check(DOME, write(tp.program), 2, samples=40)
    assert res.min_clearance >= 2 - 0.02 - ROUNDING
    assert tp.report["cutting_length"] == pytest.approx(dome_plan.report["cutting_length"], rel=0.05)


def test_zig_zag_alternates_the_cutting_direction(dome_plan):
    firsts = [run[1][0] - run[0][0] for run in dome_plan.program.runs[:4]]
    assert [x > 0 for x in firsts] == [True, False, True, False]


def test_a_concave_spot_tighter_than_the_ball_is_lifted_and_reported():
    R = 2
    tp = plan_toolpath(DIMPLE, tool_radius=R, scallop="1/5", coverage=uniform_coverage(DIMPLE, 16))
    rep = tp.report
    assert rep["gouge"]["rejected_moves"] > 0
    assert rep["lifted"] and all(x["reason"] == "gouge check" for x in rep["lifted"])
    assert any(r["kind"] == "concave radius < R" for r in rep["unreachable_regions"])
    res = scallop_check(DIMPLE, write(tp.program), R, samples=60)
    assert res.min_clearance >= R - 0.02 - ROUNDING  # what is cut is still gouge-free


def test_walls_are_never_cut():
    # z = -(u - 1/2)^2 tilted past vertical near u = 0: a fold whose normal turns downward
    S = BezierSurface([[[0, 0, 0], [0, 4, 0]], [[6, 0, 6], [6, 4, 6]], [[-2, 0, 8], [-2, 4, 8]]])
    tp = plan_toolpath(S, tool_radius=1, scallop="1/5", coverage=uniform_coverage(S, 4, "v"), direction="v")
    assert any(r["kind"].startswith("wall") for r in tp.report["unreachable_regions"])
    for p in tp.passes:
        for a, b in p.cut:
            assert all(p.path.normals[k][2] > 0 for k in range(a, b + 1))
    res = scallop_check(S, write(tp.program), 1, samples=60)
    assert res.min_clearance >= 1 - 0.02 - ROUNDING


def test_with_adaptive_passes_the_scallop_holds_wherever_the_plan_cuts():
    from symgeom.machining.toolpath import left_alone

    R, H = 2, fmpq(1, 5)
    tp = plan_toolpath(DIMPLE, tool_radius=R, scallop=H)
    assert tp.report["lifted"]
    res = scallop_check(DIMPLE, write(tp.program), R, samples=60)
    keep = (res.normals_z > 0) & ~left_alone(tp, res.uv)
    assert keep.mean() > 0.5
    assert res.scallop[keep].max() <= float(H)
    assert res.min_clearance >= R - float(H) / 10 - ROUNDING


def test_rational_surfaces():
    S = BezierSurface(
        [
            [[1, 0, 0, 0], [2, 0, 10, 2], [1, 0, 10, 0]],
            [[1, 5, 0, 1], [3, 15, 15, 6], [1, 5, 10, 1]],
            [[1, 10, 0, 0], [2, 20, 10, 2], [1, 10, 10, 0]],
        ],
        rational=True,
    )
    tp = plan_toolpath(S, tool_radius=2, scallop="1/5")
    assert tp.report["gouge"]["rejected_moves"] == 0 and not tp.report["lifted"]
    res = scallop_check(S, write(tp.program), 2, samples=60)
    assert res.max_scallop <= 0.2
    assert res.min_clearance >= 2 - 0.02 - ROUNDING


def test_certified_reachable_share_from_the_curvature_bound():
    from symgeom.machining.reach import certified_free_share, unreachable_regions

    assert certified_free_share(DOME, 2) == 1.0
    share = certified_free_share(DIMPLE, 2)
    assert 0 <= share < 1
    # the sampled unreachable cells lie outside the certified part
    regs = unreachable_regions(DIMPLE, 2)
    assert regs and sum(r.share for r in regs) <= 1 - share + 1e-12
