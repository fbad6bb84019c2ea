"""The certified scallop bound against closed forms (plane, cylinder) and a dense float sampling of the true
two-ball scallop; the curvature estimate."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier import BezierSurface
from symgeom.errors import InputError
from symgeom.exact.coerce import from_float
from symgeom.machining.isocurves import Isocurve
from symgeom.machining.scallop import PatchGrid, scallop_bound, scallop_estimate, stepover_estimate, strip_pieces


def _frame(S, t, v):
    """Points and +z unit normals of a B-spline surface at float parameter arrays (passes along u)."""
    P = S.evaluate(t, v)
    Su = S.derivative("u").evaluate(t, v)
    Sv = S.derivative("v").evaluate(t, v)
    if S.rational:  # derivative() of a rational surface is the Cartesian derivative only if implemented so
        raise NotImplementedError
    N = np.cross(Su, Sv)
    N = N / np.linalg.norm(N, axis=1)[:, None]
    N = N * np.sign(N[:, 2])[:, None]
    return P, N


def _fd_frame(S, t, v, eps=1e-6):
    """Points and +z unit normals by central differences (any surface, rational included)."""
    P = S.evaluate(t, v)
    Su = (S.evaluate(np.clip(t + eps, 0, None), v) - S.evaluate(t - eps, v)) / (2 * eps)
    Sv = (S.evaluate(t, v + eps) - S.evaluate(t, v - eps)) / (2 * eps)
    N = np.cross(Su, Sv)
    N = N / np.linalg.norm(N, axis=1)[:, None]
    N = N * np.sign(N[:, 2])[:, None]
    return P, N


def _entry(p, n, c, r):
    d = c - p
    b = np.einsum("ij,ij->i", n, d)
    q = np.einsum("ij,ij->i", d, d) - r * r
    disc = b * b - q
    h = np.where(q <= 0, 0.0, np.where((disc >= 0) & (b > 0), b - np.sqrt(np.maximum(disc, 0)), np.inf))
    return h


def sampled_two_ball(surface, v1, v2, t0, t1, R, slack, n=(41, 21)) -> float:
    """The largest two-ball scallop (the contract's definition, balls of the two passes at the same pass
    parameter) over an n[0] x n[1] float grid of the strip, interior points included."""
    S = as_bspline_surface(surface)
    (a, b), _ = S.domain
    t = np.linspace(float(t0), float(t1), n[0])
    t = np.clip(t, float(a) + 1e-7, float(b) - 1e-7)
    w = np.linspace(float(v1), float(v2), n[1])
    T, W = (x.ravel() for x in np.meshgrid(t, w, indexing="ij"))
    frame = _fd_frame
    p, nn = frame(S, T, np.clip(W, 1e-7, None))
    hs = []
    for vk in (float(v1), float(v2)):
        q, nq = frame(S, T, np.full_like(T, min(max(vk, 1e-7), 1 - 1e-7)))
        hs.append(_entry(p, nn, q + float(R) * nq, float(R - slack)))
    return float(np.max(np.minimum(hs[0], hs[1])))


def plane(w=4, h=2) -> BezierSurface:
    return BezierSurface([[[0, 0, 0], [0, h, 0]], [[w, 0, 0], [w, h, 0]]])


@pytest.mark.parametrize("gap", [fmpq(1, 2), fmpq(1, 4), fmpq(3, 8)])
@pytest.mark.parametrize("slack", [fmpq(0), fmpq(1, 100)])
def test_plane_closed_form(gap, slack):
    R = fmpq(3)
    s = 2 * gap  # the plane is 2 high: the stepover in space
    r = float(R - slack)
    # the crest: the vertical ray at s/2 from both centres (at height R) enters the balls of radius r
    exact = float(R) - math.sqrt(r * r - float(s * s) / 4)
    b = scallop_bound(plane(), Isocurve(0, 0, 1), Isocurve(gap, 0, 1), 0, 1, R, slack)
    assert b is not None
    sampled = sampled_two_ball(plane(), 0, gap, 0, 1, R, slack)
    assert sampled <= float(b) + 1e-12
    assert abs(sampled - exact) < 1e-6
    assert float(b) <= 1.2 * exact  # not absurdly loose


def top_arc_cylinder(rho=2, length=3) -> BezierSurface:
    """The exact circular arc from angle -alpha to alpha about the top (cos alpha = 3/5) times [0, length] in
    y: rational quadratic with weights 1, 3/5, 1; n_z >= 3/5 everywhere."""
    net = []
    for (x, z), w in zip(
        [(fmpq(4, 5) * rho, fmpq(3, 5) * rho), (0, fmpq(5, 3) * rho), (-fmpq(4, 5) * rho, fmpq(3, 5) * rho)],
        [1, fmpq(3, 5), 1],
    ):
        net.append([[w, w * x, 0, w * z], [w, w * x, w * length, w * z]])
    return BezierSurface(net, rational=True)


def test_cylinder_closed_form():
    # passes along the axis (direction v) at arc parameters 0 and g; the crest is on the bisecting radius
    rho, R = 2, fmpq(3)
    cyl = top_arc_cylinder(rho)
    for g in (fmpq(1, 8), fmpq(1, 16)):
        P = cyl.evaluate_float([np.array([0.0, float(g)]), np.array([0.5, 0.5])])
        theta = abs(math.atan2(P[0][0], P[0][2]) - math.atan2(P[1][0], P[1][2]))
        x = (rho + 3) * math.cos(theta / 2) - math.sqrt(9 - (rho + 3) ** 2 * math.sin(theta / 2) ** 2)
        exact = x - rho
        b = scallop_bound(cyl, Isocurve(0, 0, 1, "v"), Isocurve(g, 0, 1, "v"), 0, 1, R)
        assert b is not None
        assert exact <= float(b) <= 1.25 * exact
        flat = float(R) - math.sqrt(9 - (rho * theta) ** 2 / 4)  # convex: larger than on a plane, as the
        assert flat < exact <= 1.05 * float(scallop_estimate(from_float(rho * theta), R, fmpq(1, rho)))  # estimate says


def bicubic() -> BezierSurface:
    Z = [[0, 2, 1, 0], [1, 4, 3, 1], [0, 3, 5, 2], [1, 1, 2, 0]]
    return BezierSurface([[[fmpq(40 * i, 3), fmpq(30 * j, 3), Z[i][j]] for j in range(4)] for i in range(4)])


@pytest.mark.parametrize(("v1", "v2"), [(fmpq(0), fmpq(1, 32)), (fmpq(15, 32), fmpq(1, 2)), (fmpq(3, 4), fmpq(25, 32))])
def test_bicubic_against_sampling(v1, v2):
    S = bicubic()
    b = scallop_bound(S, Isocurve(v1, 0, 1), Isocurve(v2, 0, 1), 0, 1, 3)
    assert b is not None
    sampled = sampled_two_ball(S, v1, v2, 0, 1, 3, 0, n=(161, 31))
    assert sampled <= float(b)
    assert float(b) <= 1.25 * sampled + 1e-3


def test_target_pieces():
    S = bicubic()
    G = PatchGrid(S, "u")
    pieces = strip_pieces(G, fmpq(0), fmpq(1, 16), fmpq(0), fmpq(1), 3, 0, target="1/20")
    assert pieces and all(p.bound is None or p.bound > fmpq(1, 20) for p in pieces if p.bound is None)
    assert pieces[0].start == 0 and pieces[-1].end == 1
    assert all(a.end == b.start for a, b in zip(pieces, pieces[1:]))


def test_wall_has_no_bound():
    wall = BezierSurface([[[0, 0, 0], [0, 0, 2]], [[2, 0, 0], [2, 0, 2]]])
    assert scallop_bound(wall, Isocurve(0, 0, 1), Isocurve(fmpq(1, 4), 0, 1), 0, 1, 1, max_boxes=200) is None


def test_bad_input():
    with pytest.raises(InputError, match="slack"):
        scallop_bound(plane(), Isocurve(0, 0, 1), Isocurve(fmpq(1, 4), 0, 1), 0, 1, 1, slack=1)
    with pytest.raises(InputError, match="radius"):
        scallop_bound(plane(), Isocurve(0, 0, 1), Isocurve(fmpq(1, 4), 0, 1), 0, 1, 0)
    with pytest.raises(InputError, match="direction"):
        scallop_bound(plane(), Isocurve(0, 0, 1), Isocurve(fmpq(1, 4), 0, 1, "v"), 0, 1, 1)
    with pytest.raises(InputError):
        scallop_estimate(1, 0)


@settings(max_examples=40, deadline=None)
@given(st.fractions(min_value=Fraction(1, 100), max_value=Fraction(1, 2)), st.integers(1, 10))
def test_estimate_matches_closed_form_for_small_stepover(s, R):
    s = fmpq(s.numerator, s.denominator)
    est = float(scallop_estimate(s, R))
    exact = R - math.sqrt(R * R - float(s) ** 2 / 4)
    rel = float(s) ** 2 / (8 * R * R)  # R - sqrt(R^2 - s^2/4) = s^2/(8R) (1 + s^2/(16 R^2) + ...)
    assert est <= exact <= est * (1 + rel)
    assert stepover_estimate(scallop_estimate(s, R), R) == pytest.approx(float(s))


@pytest.mark.parametrize("direction", ["u", "v"])
def test_rational_cylinder_coverage_against_sampling(direction):
    from symgeom.machining.isocurves import adaptive_isocurves

    cyl = top_arc_cylinder()
    H = fmpq(1, 25)
    cov = adaptive_isocurves(cyl, scallop=H, tool_radius=3, slack="1/1000", direction=direction)
    assert not cov.uncertified and cov.max_scallop <= H
    T = as_bspline_surface(cyl)
    T = T if direction == "u" else T.transpose()
    for p in cov.pairs:
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        got = sampled_two_ball(T, lo.level, hi.level, p.start, p.end, 3, fmpq(1, 1000), n=(31, 15))
        assert got <= float(p.scallop) + 1e-12


@settings(max_examples=6, deadline=None)
@given(st.lists(st.integers(-3, 3), min_size=16, max_size=16), st.sampled_from([fmpq(1, 16), fmpq(1, 32)]))
def test_bound_dominates_sampling_on_random_bicubics(zs, gap):
    S = BezierSurface([[[fmpq(20 * i, 3), fmpq(20 * j, 3), zs[4 * i + j]] for j in range(4)] for i in range(4)])
    v1 = fmpq(1, 2)
    b = scallop_bound(S, Isocurve(v1, 0, 1), Isocurve(v1 + gap, 0, 1), 0, 1, 2, max_boxes=3000)
    assert b is not None  # slopes below 45 degrees: every normal ray meets a ball
    sampled = sampled_two_ball(S, v1, v1 + gap, 0, 1, 2, 0, n=(81, 17))
    assert sampled <= float(b) <= 1.25 * sampled + 1e-3
