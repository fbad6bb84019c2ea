"""Adaptive isocurves (Elber 1992, Alg. 5.1 corrected): exact coverage C5.2, counts C5.3, the strip fixture,
rational surfaces, the scallop criterion and the size bounds."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError
from symgeom.machining.isocurves import Coverage, Isocurve, adaptive_isocurves, iso_distance_polynomials
from symgeom.machining.scallop import PatchGrid
from tests.machining.test_scallop import sampled_two_ball

STRIP = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 2, 0]]])  # (u, v (1 + u), 0), elber.md 7.2 no. 8


def rect(L) -> BezierSurface:
    return BezierSurface([[[0, 0, 0], [0, L, 0]], [[1, 0, 0], [1, L, 0]]])


def quarter_cylinder(rho=2, length=3) -> BezierSurface:
    """x = rho (1 - t^2)/(1 + t^2), z = rho 2t/(1 + t^2) (exact quarter circle, weights 1, 1, 2), y = length v."""
    net = []
    for (x, z), w in zip([(rho, 0), (rho, rho), (0, rho)], [1, 1, 2]):
        net.append([[w, w * x, 0, w * z], [w, w * x, w * length, w * z]])
    return BezierSurface(net, rational=True)


def sympy_iso_sq(surface, direction, v1, v2):
    """Delta^2 as a sympy function of the pass parameter, through the symgeom Bezier algebra (not PatchGrid)."""
    u = sp.Symbol("u")
    fixed = "v" if direction == "u" else "u"
    C1 = surface.isocurve(fixed, v1).to_sympy(u)
    C2 = surface.isocurve(fixed, v2).to_sympy(u)
    return u, sp.together(sum((a - b) ** 2 for a, b in zip(C1, C2)))


def assert_adjacent(cov: Coverage) -> None:
    """Def. 5.3: no pass strictly between the levels of a pair overlaps the interior of its common domain."""
    for p in cov.pairs:
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        assert lo.level < hi.level
        assert lo.start <= p.start < p.end <= lo.end and hi.start <= p.start and p.end <= hi.end
        for c in cov.isocurves:
            if lo.level < c.level < hi.level:
                assert not (c.start < p.end and p.start < c.end), (c, p)


def nonpositive_on(P: sp.Poly, a: sp.Rational, b: sp.Rational) -> bool:
    """P <= 0 on [a, b], exactly: sympy's root isolation, then the sign at the ends of every isolating interval
    and between them (constant sign off the roots)."""
    if P.is_zero:
        return True
    pts = {a, b}
    ivs = [iv for iv, _m in P.intervals(inf=a, sup=b)]
    for lo, hi in ivs:
        pts |= {max(a, min(b, sp.Rational(lo))), max(a, min(b, sp.Rational(hi)))}
    pts = sorted(pts)
    pts += [(x + y) / 2 for x, y in zip(pts, pts[1:])]
    return all(P.eval(x) <= 0 for x in pts)


def assert_exact_coverage(cov: Coverage, surface, delta) -> None:
    """C5.2 exactly: Delta^2 - delta^2 <= 0 on every pair's common domain (numerator of the difference, sympy)."""
    d2 = sp.Rational(str(delta)) ** 2
    for p in cov.pairs:
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        u, f = sympy_iso_sq(surface, cov.direction, lo.level, hi.level)
        num, den = sp.fraction(sp.together(f))
        a, b = sp.Rational(str(p.start)), sp.Rational(str(p.end))
        assert nonpositive_on(sp.Poly(num - d2 * den, u), a, b), p
        bound = sp.Rational(str(p.iso_distance_sq))
        assert nonpositive_on(sp.Poly(num - bound * den, u), a, b), p  # the reported bound is a bound


def test_strip_fixture_split_points():
    # Delta between v1 and v2 is |v2 - v1| (1 + u): the roots of Delta^2 - delta^2 are u = delta / |v2 - v1| - 1
    delta = fmpq(3, 2)
    cov = adaptive_isocurves(STRIP, iso_distance=delta)
    assert_adjacent(cov)
    assert_exact_coverage(cov, STRIP, delta)
    expected = {fmpq(0), fmpq(1)}
    for c in cov.isocurves:
        if c.start > 0:
            # a subisocurve starts where its parent pair stops being close: delta / gap - 1 with gap = 2 (level gap)
            gap = 2 * min(abs(c.level - d.level) for d in cov.isocurves if d.level != c.level)
            expected.add(c.start)
            assert c.start == delta / gap - 1
    assert [(c.level, c.start) for c in cov.isocurves] == [(0, 0), (fmpq(1, 2), fmpq(1, 2)), (1, 0)]
    assert {p.start for p in cov.pairs} | {p.end for p in cov.pairs} <= expected | {fmpq(1, 2)}


@pytest.mark.parametrize("delta", [fmpq(1, 3), fmpq(2, 5), fmpq(7, 10)])
def test_strip_fixture_coverage(delta):
    cov = adaptive_isocurves(STRIP, iso_distance=delta)
    assert_adjacent(cov)
    assert_exact_coverage(cov, STRIP, delta)
    for p in cov.pairs:  # every split point is one of the known rationals delta / gap - 1 (or an end point)
        gap = cov.isocurves[p.upper].level - cov.isocurves[p.lower].level
        for x in (p.start, p.end):
            assert x in (0, 1) or any(x == delta / (gap * fmpq(2) ** k) - 1 for k in range(-3, 4))


@pytest.mark.parametrize(
    ("L", "delta", "count"),
    [(4, 1, 5), (4, fmpq(3, 2), 5), (3, 1, 5), (8, 1, 9), (8, fmpq(9, 10), 17), (1, 2, 2), (5, fmpq(5, 16), 17)],
)
def test_uniform_rectangle_count(L, delta, count):
    # C5.3: 2^k + 1 curves, k the least with L / 2^k <= delta (L / 2^k == delta: Delta^2 == delta^2, close)
    k = 0
    while fmpq(L) / 2**k > delta:
        k += 1
    assert count == 2**k + 1
    cov = adaptive_isocurves(rect(L), iso_distance=delta)
    assert len(cov.isocurves) == count
    assert all(c.start == 0 and c.end == 1 for c in cov.isocurves)
    assert_adjacent(cov)


def test_tangential_roots():
    # y = v g(u), g = 1/2 + 2u - 2u^2: Delta(0, 1) = g <= 1, touching delta = 1 at u = 1/2 (a double root of
    # Delta^2 - delta^2 without a sign change): close everywhere, no split
    below = BezierSurface(
        [
            [[0, 0, 0], [0, fmpq(1, 2), 0]],
            [[fmpq(1, 2), 0, 0], [fmpq(1, 2), fmpq(3, 2), 0]],
            [[1, 0, 0], [1, fmpq(1, 2), 0]],
        ]
    )
    cov = adaptive_isocurves(below, iso_distance=1)
    assert len(cov.isocurves) == 2 and [(p.start, p.end) for p in cov.pairs] == [(0, 1)]
    # g = 3/2 - 2u + 2u^2 >= 1, touching from above at u = 1/2: far on both sides, one full middle pass
    above = BezierSurface(
        [
            [[0, 0, 0], [0, fmpq(3, 2), 0]],
            [[fmpq(1, 2), 0, 0], [fmpq(1, 2), fmpq(1, 2), 0]],
            [[1, 0, 0], [1, fmpq(3, 2), 0]],
        ]
    )
    cov = adaptive_isocurves(above, iso_distance=1)
    assert [(c.level, c.start, c.end) for c in cov.isocurves][1] == (fmpq(1, 2), 0, 1)
    assert_exact_coverage(cov, above, 1)


def test_identically_equal_is_close():
    G = PatchGrid(rect(4), "u")
    num, den = iso_distance_polynomials(G, fmpq(0), fmpq(1, 4), 0)
    assert num - den == 0  # Delta^2 == 1 == delta^2 identically
    cov = adaptive_isocurves(rect(4), iso_distance=1)
    assert [p.iso_distance_sq for p in cov.pairs] == [1] * 4


def test_degree_c5_1():
    S = BezierSurface([[[i, j, (i * j) % 3] for j in range(4)] for i in range(4)])
    num, den = iso_distance_polynomials(PatchGrid(S, "u"), fmpq(0), fmpq(1, 3), 0)
    assert num.degree() <= 6 and den == 1
    R = quarter_cylinder()
    num, den = iso_distance_polynomials(PatchGrid(R, "v"), fmpq(0), fmpq(1, 2), 0)
    assert num.degree() <= 4 and den.degree() <= 4


def test_rational_cylinder_both_directions():
    cyl = quarter_cylinder()
    # passes along the arc, stepping along the axis: Delta = 3 |v2 - v1|, as for a rectangle of length 3
    cov = adaptive_isocurves(cyl, iso_distance=1, direction="u")
    assert len(cov.isocurves) == 5
    # passes along the axis, stepping along the arc: Delta is the chord between arc points
    delta = fmpq(1, 2)
    cov = adaptive_isocurves(cyl, iso_distance=delta, direction="v")
    assert_adjacent(cov)
    assert_exact_coverage(cov, cyl, delta)
    assert all(c.direction == "v" for c in cov.isocurves)
    assert cov.isocurves[1].uv(fmpq(1, 3))[1] == fmpq(1, 3)


def test_bspline_per_span():
    kn = [0, 0, 0, 1, 2, 2, 2]
    net = [[[i, j, (i + 2 * j) % 3] for j in range(4)] for i in range(4)]
    S = BSplineSurface((2, 2), (kn, kn), net)
    delta = fmpq(3, 4)
    cov = adaptive_isocurves(S, iso_distance=delta)
    assert_adjacent(cov)
    # check pairs span by span through exact rational sampling plus the reported bound
    G = PatchGrid(S, "u")
    for p in cov.pairs:
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        for i, s0, s1 in G.span_pieces(p.start, p.end):
            num, den = iso_distance_polynomials(G, lo.level, hi.level, i)
            for k in range(11):
                s = s0 + (s1 - s0) * k / 10
                assert num(s) <= delta**2 * den(s)


@settings(max_examples=8, deadline=None)
@given(
    st.lists(st.integers(-2, 2), min_size=9, max_size=9),
    st.sampled_from([fmpq(1, 2), fmpq(2, 3), fmpq(1)]),
)
def test_coverage_random_biquadratics(zs, delta):
    net = [[[i, j, zs[3 * i + j]] for j in range(3)] for i in range(3)]
    S = BezierSurface(net)
    cov = adaptive_isocurves(S, iso_distance=delta, max_isocurves=512)
    assert_adjacent(cov)
    assert_exact_coverage(cov, S, delta)


def plane(w=4, h=3) -> BezierSurface:
    return BezierSurface([[[0, 0, 0], [0, h, 0]], [[w, 0, 0], [w, h, 0]]])


def test_scallop_criterion_plane():
    R, H = fmpq(3), fmpq(1, 20)
    cov = adaptive_isocurves(plane(), scallop=H, tool_radius=R)
    assert_adjacent(cov)
    assert cov.max_scallop is not None and cov.max_scallop <= H
    # the closed form on a plane: stepover s leaves R - sqrt(R^2 - s^2/4); 3 / 2^k must give <= H
    gaps = {3 * (cov.isocurves[p.upper].level - cov.isocurves[p.lower].level) for p in cov.pairs}
    for s in gaps:
        assert float(R) - np.sqrt(float(R * R - s * s / 4)) <= float(H)
        assert float(R) - np.sqrt(float(R * R - s * s)) > float(H)  # twice the gap would fail: the halving is needed


def test_both_criteria_hold():
    S = BezierSurface([[[4 * i, 3 * j, (i * j + i) % 3] for j in range(4)] for i in range(4)])
    R, H, delta = fmpq(3), fmpq(1, 10), fmpq(1)
    cov = adaptive_isocurves(S, scallop=H, tool_radius=R, iso_distance=delta)
    assert_adjacent(cov)
    assert not cov.uncertified
    G = PatchGrid(S, "u")
    for p in cov.pairs:
        assert p.scallop is not None and p.scallop <= H and p.iso_distance_sq <= delta**2
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        got = sampled_two_ball(S, lo.level, hi.level, p.start, p.end, R, 0, n=(9, 7))
        assert got <= float(p.scallop) + 1e-12
        for i, s0, s1 in G.span_pieces(p.start, p.end):
            num, den = iso_distance_polynomials(G, lo.level, hi.level, i)
            assert all(num(s0 + (s1 - s0) * k / 8) <= delta**2 * den(s0 + (s1 - s0) * k / 8) for k in range(9))


def test_size_bound_and_bad_input():
    with pytest.raises(InputError, match="max_isocurves"):
        adaptive_isocurves(rect(100), iso_distance="1/10", max_isocurves=16)
    with pytest.raises(InputError, match="tool_radius"):
        adaptive_isocurves(STRIP, scallop="1/10")
    with pytest.raises(InputError, match="slack"):
        adaptive_isocurves(STRIP, scallop="1/10", tool_radius=1, slack="1/10")
    with pytest.raises(InputError):
        adaptive_isocurves(STRIP)
    with pytest.raises(InputError):
        adaptive_isocurves(STRIP, iso_distance=0)
    with pytest.raises(InputError, match="direction"):
        adaptive_isocurves(STRIP, iso_distance=1, direction="w")
    with pytest.raises(InputError):
        adaptive_isocurves(STRIP, iso_distance=0.5)  # floats are refused by exact APIs
    with pytest.raises(InputError, match="3-space"):
        adaptive_isocurves(BezierSurface([[[0, 0], [0, 1]], [[1, 0], [1, 1]]]), iso_distance=1)


def test_isocurve_dataclass():
    c = Isocurve(fmpq(1, 2), 0, 1, "u")
    assert c.uv(fmpq(1, 4)) == (fmpq(1, 4), fmpq(1, 2))
    with pytest.raises(InputError):
        Isocurve(0, 1, 0, "u")
    with pytest.raises(InputError):
        Isocurve(0, 0, 1, "x")


def test_wall_is_uncertified_not_endless():
    wall = BezierSurface([[[0, 0, 0], [0, 0, 2]], [[2, 0, 0], [2, 0, 2]]])  # the plane y = 0: n_z = 0
    cov = adaptive_isocurves(wall, scallop="1/10", tool_radius=1, min_gap="1/8")
    assert cov.uncertified and all(cov.pairs[k].scallop is None for k in cov.uncertified)
    assert cov.max_scallop is None


def test_partial_wall_is_uncertified_only_there():
    # the quarter cylinder is vertical at the arc start (n_z = 0): passes along the arc leave only a short
    # uncertified stretch there; the rest is certified and the count stays small
    H = fmpq(1, 20)
    cov = adaptive_isocurves(quarter_cylinder(), scallop=H, tool_radius=1, direction="u")
    assert cov.uncertified and len(cov.isocurves) < 40
    for k, p in enumerate(cov.pairs):
        if k in cov.uncertified:
            assert p.scallop is None and p.start == 0 and p.end <= fmpq(1, 64)
        else:
            assert p.scallop is not None and p.scallop <= H
