"""The uniform baseline of the chapter 5 benchmarks (symgeom.bench.machining): its exact certificate."""

from __future__ import annotations

from flint import fmpq, fmpq_poly

from symgeom.bench import machining as bm
from symgeom.bezier import BezierSurface
from symgeom.machining.isocurves import adaptive_isocurves


def test_nonpositive_is_exact():
    assert bm._nonpositive(fmpq_poly([-1, 0, 1]))  # t^2 - 1 <= 0 on [0, 1], zero at t = 1
    assert bm._nonpositive(-(fmpq_poly([fmpq(-1, 2), 1]) ** 2))  # -(t - 1/2)^2: a double root inside
    assert not bm._nonpositive(fmpq_poly([fmpq(1, 10), 0, -1]))  # 1/10 - t^2 > 0 at t = 0
    assert not bm._nonpositive(fmpq_poly([fmpq(-3, 16), 1, -1]))  # -(t - 1/4)(t - 3/4): <= 0 at both ends only
    assert bm._nonpositive(fmpq_poly([]))


def test_uniform_levels_on_a_rectangle():
    rect = BezierSurface([[[0, 0, 0], [0, 3, 0]], [[1, 0, 0], [1, 3, 0]]])  # (u, 3 v, 0): Delta = 3 / n
    assert bm.uniform_levels(rect, 1, 2) is None
    assert bm.uniform_levels(rect, 1, 3) == [fmpq(k, 3) for k in range(4)]  # Delta = 1 exactly: close
    from symgeom.analysis.offset_surface import as_bspline_surface

    assert bm.fewest_uniform(as_bspline_surface(rect), 1) == 3


def test_both_coverages_pass_the_sampled_check():
    S = bm.ruled_three_patches()
    n = bm.fewest_uniform(S, "1/2")
    levels = bm.uniform_levels(S, "1/2", n)
    cov = adaptive_isocurves(S, iso_distance="1/2")
    assert bm.sampled_max_gap(S, [(v, 0, 3) for v in levels]) <= 0.5
    assert bm.sampled_max_gap(S, [(c.level, c.start, c.end) for c in cov.isocurves]) <= 0.5
    assert bm.uniform_levels(S, "1/2", n - 1) is None
