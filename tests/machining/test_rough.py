"""Rough cutting by slicing (Elber 1992, sec. 5.2.3): symgeom.machining.rough.

Every plan is checked against an independent sampling of the surface (random parameters, not the plan's own mesh
or samples): the flat end mill swept along every loop and link never comes closer to the part (the solid under
the surface) than the stock to leave, and every stock point that is clearly an allowed tool position is within
the tool radius of a loop (the level clears the stock it can reach).
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier.floateval import evaluate_points
from symgeom.errors import InputError
from symgeom.io import loads
from symgeom.machining import rough
from symgeom.machining.rough import CLEARANCE_TOLERANCE, RoughPlan, level_segments, parse_stock, rough_plan

pytest.importorskip("shapely")


def _bezier(heights: list[list[int]], sx: float, sy: float) -> object:
    m, n = len(heights) - 1, len(heights[0]) - 1
    pts = [[[f"{sx * i / m}", f"{sy * j / n}", str(heights[i][j])] for j in range(n + 1)] for i in range(m + 1)]
    return loads(json.dumps({"type": "bezier-surface", "degree": [m, n], "points": pts}))


BUMP = _bezier([[0, 1, 1, 0], [1, 6, 5, 1], [0, 4, 7, 2], [0, 0, 1, 0]], 12, 9)
BOWL = _bezier([[4, 4, 4, 4], [4, -3, -3, 4], [4, -3, -3, 4], [4, 4, 4, 4]], 10, 10)
# a rational arch (an ellipse arc in x-z extruded along y): weight points (w, w x, w y, w z), weights 1, 1/2, 1
ARCH = loads(
    json.dumps(
        {
            "type": "bezier-surface",
            "rational": True,
            "degree": [2, 1],
            "points": [
                [["1", "0", "0", "0"], ["1", "0", "6", "0"]],
                [["1/2", "5/2", "0", "4"], ["1/2", "5/2", "3", "4"]],
                [["1", "10", "0", "0"], ["1", "10", "6", "0"]],
            ],
        }
    )
)
# a B-spline of two bicubic patches in u (a ridge and a valley)
RIDGE = loads(
    json.dumps(
        {
            "type": "bspline-surface",
            "degree": [3, 1],
            "knots": [["0", "0", "0", "0", "1/2", "1", "1", "1", "1"], ["0", "0", "1", "1"]],
            "points": [[[str(2 * i), str(8 * j), str(h)] for j in range(2)] for i, h in enumerate([0, 5, 5, -1, 3])],
        }
    )
)


def surface_samples(surface: object, n: int, seed: int = 1) -> np.ndarray:
    """Independent samples: random parameters on every Bezier patch, plus its boundary curves."""
    rng = np.random.default_rng(seed)
    out = []
    patches = as_bspline_surface(surface).bezier_patches()
    for _dom, P in patches:
        net = P.float_control_net()
        k = max(64, n // len(patches))
        u, v = rng.random(k), rng.random(k)
        t = np.linspace(0, 1, 200)
        u = np.concatenate([u, t, t, np.zeros_like(t), np.ones_like(t)])
        v = np.concatenate([v, np.zeros_like(t), np.ones_like(t), t, t])
        out.append(evaluate_points(net, P.rational, [u, v]))
    return np.concatenate(out)


def horizontal_distance(points: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """Brute force: distance in xy from every point (N, >=2) to the nearest segment (M, 2, 2)."""
    out = np.full(len(points), np.inf)
    a, d = segs[:, 0], segs[:, 1] - segs[:, 0]
    L2 = np.maximum((d * d).sum(axis=1), 1e-300)
    for lo in range(0, len(points), 2000):
        p = points[lo : lo + 2000, None, :2]
        t = np.clip(((p - a) * d).sum(axis=2) / L2, 0.0, 1.0)
        q = a + t[..., None] * d
        out[lo : lo + 2000] = np.sqrt(((p - q) ** 2).sum(axis=2)).min(axis=1)
    return out


def measured_clearance(plan: RoughPlan, samples: np.ndarray) -> float:
    """Smallest distance of the flat end mill (cylinder over the tool tip) from the solid under the samples."""
    R, s = plan.tool_radius, plan.stock_to_leave
    best = math.inf
    for level in plan.levels:
        near = samples[samples[:, 2] > level.z - s - R / 4]  # lower points are farther than s + R/4
        if len(near) == 0:
            continue
        h = horizontal_distance(near, level_segments(level))
        d = np.hypot(np.maximum(0.0, h - R), np.maximum(0.0, level.z - near[:, 2]))
        best = min(best, float(d.min()))
    return best


def missed_reachable(plan: RoughPlan, samples: np.ndarray, level, points: np.ndarray, mu: float) -> np.ndarray:
    """Stock points p (xy) at the level that are clearly allowed tool positions (every sample q with
    q_z > z - s - mu is at least R + s + mu away in xy) but farther than R from every loop and link."""
    R, s = plan.tool_radius, plan.stock_to_leave
    shapely = pytest.importorskip("shapely")
    relevant = samples[samples[:, 2] > level.z - s - mu]
    if len(relevant):
        tree = shapely.STRtree(shapely.points(relevant[:, :2]))
        _i, d = tree.query_nearest(shapely.points(points), return_distance=True, all_matches=False)
        clear = d >= R + s + mu
    else:
        clear = np.ones(len(points), dtype=bool)
    cand = points[clear]
    if len(cand) == 0:
        return cand
    return cand[horizontal_distance(cand, level_segments(level)) > R * (1 + 1e-9) + 1e-9]


def stock_points(plan: RoughPlan, n: int, seed: int = 2) -> np.ndarray:
    x0, y0, _z0, x1, y1, _z1 = plan.stock
    rng = np.random.default_rng(seed)
    return np.column_stack([x0 + (x1 - x0) * rng.random(n), y0 + (y1 - y0) * rng.random(n)])


def not_too_conservative(plan: RoughPlan) -> None:
    """The closest approach is near the stock to leave: within the mesh error, the band refinement, the output
    rounding and the sampling."""
    s = plan.stock_to_leave
    assert plan.min_clearance <= s + 2 * plan.mesh_error + math.pi * s / (2 * rough.BANDS) + 0.01


def check_plan(plan: RoughPlan, surface: object, coverage_points: int = 400) -> None:
    size = 1.0 + max(abs(x) for x in plan.stock)
    samples = surface_samples(surface, 4000)
    # the tool never enters the part grown by the stock to leave (independent sampling)
    clearance = measured_clearance(plan, samples)
    assert clearance >= plan.stock_to_leave - CLEARANCE_TOLERANCE * size
    assert plan.min_clearance >= plan.stock_to_leave - CLEARANCE_TOLERANCE * size
    # the plan's own sampled minimum is a sampled minimum too: both see the same closest approach closely
    assert abs(min(clearance, plan.stock_to_leave + plan.tool_radius / 4) - plan.min_clearance) < 0.05 * (
        plan.tool_radius
    )
    # levels: from the stock top down by step_down (the last possibly clamped to the stock bottom)
    zs = [level.z for level in plan.levels]
    assert zs, "no level"
    top, bottom = plan.stock[5], plan.stock[2]
    assert zs[0] == pytest.approx(max(top - plan.step_down, bottom), abs=1e-4)
    for a, b in zip(zs, zs[1:], strict=False):
        assert a - b == pytest.approx(plan.step_down, abs=2e-4) or b == pytest.approx(bottom, abs=1e-4)
    assert zs[-1] >= bottom - 1e-12
    mu = 0.05 * plan.tool_radius + 3 * plan.mesh_error + 0.05
    pts = stock_points(plan, coverage_points)
    for level in plan.levels:
        # loops closed, at least a segment, links[0] False
        assert level.links[0] is False and len(level.links) == len(level.loops)
        assert all(type(link) is bool for link in level.links)
        for loop in level.loops:
            assert len(loop) >= 3 and loop[0] == loop[-1]
        for i, link in enumerate(level.links[1:], 1):
            if link:
                assert math.dist(level.loops[i - 1][-1], level.loops[i][0]) <= plan.tool_radius + 1e-9
        # every level clears all the stock it can reach
        assert level.left_area <= 0.01 * math.pi * plan.tool_radius**2
        missed = missed_reachable(plan, samples, level, pts, mu)
        assert len(missed) == 0, (level.z, missed[:5])


def test_bump_flat_end_mill() -> None:
    plan = rough_plan(BUMP, step_down=1, tool_radius=3, stock_to_leave="1/4")
    assert plan.tool == "flat" and plan.order == "inside-out" and plan.retract_between_loops
    assert plan.mesh_error_certified and plan.mesh_error <= 3 / 100 + 1e-9
    # default stock: the bounding box grown by the tool radius in x, y and at the top, bottom at the surface
    x0, y0, z0, x1, y1, _z1 = plan.stock
    assert (x0, y0, x1, y1) == pytest.approx((-3, -3, 15, 12), abs=2e-4)
    assert z0 == pytest.approx(0.0, abs=1e-3)
    check_plan(plan, BUMP)
    not_too_conservative(plan)
    # above the surface the whole stock layer is cut; the level near the top of the bump keeps out of it
    assert plan.levels[0].cut_area == pytest.approx((x1 - x0) * (y1 - y0), rel=1e-3)
    assert plan.cutting_length > 0 and plan.loop_count == sum(len(lv.loops) for lv in plan.levels)


def test_bowl_with_stock_text() -> None:
    plan = rough_plan(
        BOWL, step_down="3/2", tool_radius=1, stock_to_leave="1/2", stock="-1,-1,-3,11,11,5", mesh_tolerance="1/20"
    )
    assert plan.stock == (-1.0, -1.0, -3.0, 11.0, 11.0, 5.0)
    check_plan(plan, BOWL)
    not_too_conservative(plan)
    # the bowl's rim is at height 4 and its bottom near 4 - 7 * 3/4: the deep levels cut only inside the bowl
    # (and in the margin of the stock); the stock to leave keeps them above the bowl's floor
    inner = [lv for lv in plan.levels if lv.z < 3]
    assert inner and min(lv.z for lv in plan.levels) >= plan.stock[2]


def test_rational_arch_estimated_mesh() -> None:
    plan = rough_plan(ARCH, step_down=1, tool_radius=1, stock_to_leave="1/5", margin=2, mesh_tolerance="1/20")
    assert not plan.mesh_error_certified
    check_plan(plan, ARCH)
    not_too_conservative(plan)


def test_bspline_two_patches_zero_stock_to_leave() -> None:
    plan = rough_plan(RIDGE, step_down="1", tool_radius="1", stepover="1/2", mesh_tolerance="1/20")
    assert plan.stepover == 0.5
    check_plan(plan, RIDGE)
    not_too_conservative(plan)


def test_footprint_equal_to_stock_stops_above_the_bottom() -> None:
    # a dome over the whole stock: below its lowest point nothing is reachable, the levels stop there
    dome = _bezier([[2, 2, 2], [2, 6, 2], [2, 2, 2]], 8, 8)
    plan = rough_plan(dome, step_down=1, tool_radius=1, stock="0,0,0,8,8,7")
    zs = [lv.z for lv in plan.levels]
    assert zs[0] == 6 and min(zs) >= 2 - 1 - 1e-9 and min(zs) > plan.stock[2]
    check_plan(plan, dome)


def test_vertical_wall() -> None:
    """A surface that is not a height field: a vertical wall (its footprint is a segment)."""
    wall = loads(
        '{"type": "bezier-surface", "degree": [1, 1], "points": '
        '[[["0", "0", "0"], ["0", "0", "5"]], [["8", "3", "0"], ["8", "3", "5"]]]}'
    )
    plan = rough_plan(wall, step_down=2, tool_radius=1, stock_to_leave="1/2", stock="-2,-2,0,10,5,6")
    assert [lv.z for lv in plan.levels] == [4.0, 2.0, 0.0]
    check_plan(plan, wall)
    not_too_conservative(plan)


def test_exact_and_float_arguments() -> None:
    from flint import fmpq

    a = rough_plan(
        BOWL, step_down=fmpq(3), tool_radius=fmpq(1), stock_to_leave=fmpq(1, 4), stepover=fmpq(3, 4), mesh_tolerance=0.1
    )
    b = rough_plan(BOWL, step_down=3.0, tool_radius=1.0, stock_to_leave=0.25, stepover="0.75", mesh_tolerance="1/10")
    assert a == b


def test_flat_plane_clears_everything_above_it() -> None:
    plane = _bezier([[1, 1], [1, 1]], 6, 4)
    plan = rough_plan(plane, step_down="1/2", tool_radius=1, stock_to_leave="1/4", stock="-1,-1,-2,7,5,3")
    area = 8 * 6
    for lv in plan.levels:
        if lv.z >= 1 + 0.25 + plan.mesh_error + 1e-3:
            assert lv.cut_area == pytest.approx(area, rel=1e-3)
    check_plan(plan, plane)


def test_loops_orientation_and_inside_out() -> None:
    """Pocket walls (CCW loops) are cut from the inside out: an earlier CCW loop never encloses a later one;
    loops around islands (CW) likewise from far to near: an earlier CW loop is never enclosed by a later one."""
    shapely = pytest.importorskip("shapely")
    plan = rough_plan(BOWL, step_down=2, tool_radius=1, stock_to_leave="1/4", mesh_tolerance="1/20")
    kinds = set()
    for lv in plan.levels:
        rings = [shapely.LinearRing(loop) for loop in lv.loops]
        areas = [shapely.Polygon(r) for r in rings]
        for i, (ri, pi) in enumerate(zip(rings, areas, strict=True)):
            kinds.add(ri.is_ccw)
            for rj, pj in zip(rings[i + 1 :], areas[i + 1 :], strict=True):
                if ri.is_ccw and rj.is_ccw:
                    assert not pi.buffer(1e-6).contains(pj)
                if not ri.is_ccw and not rj.is_ccw:
                    assert not pj.buffer(1e-6).contains(pi)
    assert kinds == {True, False}


@pytest.fixture(scope="module")
def bump_plan() -> RoughPlan:
    return rough_plan(BUMP, step_down=2, tool_radius="3/2", stock_to_leave="1/4", mesh_tolerance="1/20")


def test_a_missing_loop_is_detected(bump_plan: RoughPlan) -> None:
    """The coverage check can fail: keep only the last (outermost) loop of a level and it reports missed points."""
    plan = bump_plan
    samples = surface_samples(BUMP, 4000)
    level = plan.levels[0]
    crippled = type(level)(z=level.z, loops=level.loops[-1:], links=[False])
    pts = stock_points(plan, 600)
    assert len(missed_reachable(plan, samples, level, pts, 0.1)) == 0
    assert len(missed_reachable(plan, samples, crippled, pts, 0.1)) > 0


def test_a_gouging_path_is_detected(bump_plan: RoughPlan) -> None:
    """The clearance check can fail: lowering every level by the stock to leave plus a bit gouges."""
    plan = bump_plan
    samples = surface_samples(BUMP, 4000)
    lowered = RoughPlan(
        levels=[type(lv)(z=lv.z - 0.5, loops=lv.loops, links=lv.links) for lv in plan.levels],
        tool_radius=plan.tool_radius,
        stock_to_leave=plan.stock_to_leave,
        stock=plan.stock,
        min_clearance=0.0,
    )
    assert measured_clearance(lowered, samples) < plan.stock_to_leave - 0.1


def test_report_is_json(bump_plan: RoughPlan) -> None:
    report = json.loads(json.dumps(bump_plan.to_dict()))
    assert report["tool"] == "flat" and report["loops"] == bump_plan.loop_count
    assert [lv["z"] for lv in report["levels"]] == [lv.z for lv in bump_plan.levels]
    assert report["levels"][0]["paths"][0][0] == list(bump_plan.levels[0].loops[0][0])
    assert "paths" not in bump_plan.to_dict(loops=False)["levels"][0]


def test_degenerate_default_stock_is_refused() -> None:
    point = loads(
        '{"type": "bezier-surface", "degree": [1, 1], "points": '
        '[[["1", "1", "1"], ["1", "1", "1"]], [["1", "1", "1"], ["1", "1", "1"]]]}'
    )
    with pytest.raises(InputError, match="--stock"):
        rough_plan(point, step_down=1, tool_radius=1, margin=0)
    plan = rough_plan(point, step_down=1, tool_radius=1)
    assert plan.stock == (0.0, 0.0, 1.0, 2.0, 2.0, 2.0) and plan.min_clearance >= 0


@pytest.mark.parametrize("w", [0.5, 1.5, 2.5])
def test_sections_against_exact_contours(w: float) -> None:
    """The sliced mesh against Elber's plane contouring (2.2.1, exact subdivision) of the height z(u, v) = w:
    BUMP is a height field with x = 12 u, y = 9 v, so a point of the contour lies in the mesh section at
    height w - e and outside the section at height w + e (e: the mesh error bound)."""
    shapely = pytest.importorskip("shapely")
    from symgeom.bezier import BezierSurface

    heights = BezierSurface([[[row[2]] for row in col] for col in BUMP.points])
    curves = heights.contour(level=str(w), tolerance="1/256", interior_points=2).polylines
    uv = np.concatenate(curves)
    xy = shapely.points(uv[:, 0] * 12, uv[:, 1] * 9)
    mesh = rough._mesh(BUMP, 0.05)
    sections = rough._Sections(mesh.triangles)
    below = sections.section(w - mesh.error).buffer(1e-9)
    above = sections.section(w + mesh.error).buffer(-1e-9)
    assert len(uv) > 10
    assert shapely.covers(below, xy).all()
    assert not shapely.intersects(above, xy).any()


def test_tool_clearance_matches_brute_force() -> None:
    rng = np.random.default_rng(5)
    pts = rng.random((300, 3)) * [10, 10, 3]
    segs = rng.random((40, 2, 2)) * 10
    z, R = 2.0, 0.7
    h = horizontal_distance(pts, segs)
    want = np.hypot(np.maximum(0, h - R), np.maximum(0, z - pts[:, 2])).min()
    assert rough.tool_clearance(pts, z, segs, R, 100.0) == pytest.approx(want, abs=1e-9)
    assert rough.tool_clearance(pts, z, segs, R, 1e-3) <= 1e-3


@settings(max_examples=3, deadline=None)
@given(
    heights=st.lists(st.lists(st.integers(-3, 4), min_size=3, max_size=3), min_size=3, max_size=3),
    leave=st.sampled_from(["0", "1/4", "3/4"]),
)
def test_random_biquadratic_height_fields(heights: list[list[int]], leave: str) -> None:
    surface = _bezier(heights, 6, 5)
    plan = rough_plan(surface, step_down="3/2", tool_radius=1, stock_to_leave=leave, mesh_tolerance="1/20")
    check_plan(plan, surface, coverage_points=150)


def test_parse_stock() -> None:
    assert parse_stock(" 0, 0 ,-1/2, 40,30, 1e1") == (0.0, 0.0, -0.5, 40.0, 30.0, 10.0)
    assert parse_stock([0, 0, 0, 1, 1, 1]) == (0.0, 0.0, 0.0, 1.0, 1.0, 1.0)


# --- hostile inputs: InputError naming the CLI option ---------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "option"),
    [
        ({"step_down": 0}, "--rough-step"),
        ({"step_down": -1}, "--rough-step"),
        ({"step_down": "abc"}, "--rough-step"),
        ({"step_down": float("nan")}, "--rough-step"),
        ({"step_down": float("inf")}, "--rough-step"),
        ({"step_down": "1e-5"}, "--rough-step"),
        ({"step_down": True}, "--rough-step"),
        ({"step_down": "1/1000"}, "--rough-step"),  # 10 000 levels over the stock height
        ({"tool_radius": 0}, "--rough-tool-radius"),
        ({"tool_radius": "-2"}, "--rough-tool-radius"),
        ({"tool_radius": "x"}, "--rough-tool-radius"),
        ({"stock_to_leave": "-1/10"}, "--stock-to-leave"),
        ({"stock_to_leave": "1/0"}, "--stock-to-leave"),
        ({"stepover": 0}, "--stepover"),
        ({"stepover": "2"}, "--stepover"),  # above the tool radius: stock would be left between the loops
        ({"stepover": "1/10000", "tool_radius": "1/100", "step_down": 5}, "--stepover"),  # too many loops
        ({"stock": "1,2,3"}, "--stock"),
        ({"stock": "0,0,0,1,1"}, "--stock"),
        ({"stock": "0,0,0,1,1,1,1"}, "--stock"),
        ({"stock": "a,b,c,d,e,f"}, "--stock"),
        ({"stock": "0,0,0,,1,1"}, "--stock"),
        ({"stock": "0,0,0,0,10,10"}, "--stock"),  # x0 = x1
        ({"stock": "5,0,0,0,10,10"}, "--stock"),
        ({"stock": "0,0,0,5,5,5"}, "--stock"),  # does not contain the surface
        ({"stock": "-1,-1,1,13,10,8"}, "--stock"),  # the surface goes below the stock bottom
        ({"stock": "__import__('os')"}, "--stock"),
        ({"stock": 7}, "--stock"),
        ({"stock": "0,0,0,1e999,1,1"}, "--stock"),
    ],
)
def test_hostile_inputs(kwargs: dict, option: str) -> None:
    args = {"step_down": 1, "tool_radius": 1} | kwargs
    with pytest.raises(InputError) as err:
        rough_plan(BUMP, **args)
    assert option in str(err.value)
    assert "\n" not in str(err.value)


def test_not_a_surface() -> None:
    curve = loads('{"type": "bezier-curve", "points": [["0", "0"], ["1", "1"]]}')
    with pytest.raises(InputError):
        rough_plan(curve, step_down=1, tool_radius=1)


def test_missing_shapely(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "shapely", None)
    with pytest.raises(InputError, match=r"symgeom\[cam\]"):
        rough_plan(BUMP, step_down=1, tool_radius=1)


@pytest.mark.parametrize(
    ("extra", "option"),
    [
        (["--rough-step", "0"], "--rough-step"),
        (["--rough-step", "abc"], "--rough-step"),
        (["--rough-step", "1e-9"], "--rough-step"),
        (["--rough-step", "2", "--rough-tool-radius", "-1"], "--rough-tool-radius"),
        (["--rough-step", "2", "--stock-to-leave", "-1/2"], "--stock-to-leave"),
        (["--rough-step", "2", "--stepover", "100"], "--stepover"),
        (["--rough-step", "2", "--stock", "1,2,3"], "--stock"),
        (["--rough-step", "2", "--stock", "0,0,0,1,1,1"], "--stock"),
        (["--rough-step", "2", "--stock", "nan,0,0,1,1,1"], "--stock"),
    ],
)
def test_cli_rough_options_exit_2(extra: list[str], option: str, tmp_path, capsys: pytest.CaptureFixture) -> None:
    """The rough options through ``symgeom toolpath`` (once the verb is registered): exit 2, one line naming
    the option."""
    from pathlib import Path

    from symgeom.cli.main import COMMANDS, main

    if "toolpath" not in COMMANDS:
        pytest.skip("the toolpath verb is not registered yet")
    example = Path(__file__).resolve().parents[2] / "examples" / "toolpath-surface.json"
    argv = ["toolpath", "--input", str(example), "--tool-radius", "3", "--scallop", "1/20", *extra]
    code = main([*argv, "-o", str(tmp_path / "out.nc")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("symgeom: error:") and option in err[0]
    assert not (tmp_path / "out.nc").exists()
