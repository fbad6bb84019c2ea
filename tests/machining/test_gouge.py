"""The certified gouge check (eq. 5.2): lower bounds against brute-force sampled distances."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierSurface
from symgeom.bezier.floateval import evaluate_grid
from symgeom.machining.gouge import GougeChecker

BUMP = BezierSurface(
    [
        [[0, 0, 0], [0, 1, 1], [0, 2, 1], [0, 3, 0]],
        [[1, 0, 1], [1, 1, 3], [1, 2, 2], [1, 3, 1]],
        [[2, 0, 1], [2, 1, 2], [2, 2, 3], [2, 3, 1]],
        [[3, 0, 0], [3, 1, 1], [3, 2, 1], [3, 3, 0]],
    ]
)
QUARTER = BezierSurface(  # a rational quarter cylinder of radius 1 about the y axis, z >= 0
    [[[1, 1, 0, 0], [1, 1, 1, 0]], [[1, 1, 0, 1], [1, 1, 1, 1]], [[2, 0, 0, 2], [2, 0, 2, 2]]], rational=True
)


def _sampled_distance(S, A, B, n=161):
    s = np.linspace(0, 1, n)
    P = evaluate_grid(S.float_control_net(), S.rational, [s, s]).reshape(-1, 3)
    t = np.linspace(0, 1, 201)[:, None]
    X = A[None, :] * (1 - t) + B[None, :] * t
    return float(np.min(np.linalg.norm(P[:, None, :] - X[None, :, :], axis=2)))


@settings(max_examples=25, deadline=None)
@given(
    st.tuples(*[st.floats(-1, 4) for _ in range(3)]),
    st.tuples(*[st.floats(-1, 4) for _ in range(3)]),
    st.floats(0.05, 2.0),
)
def test_certified_bound_is_below_the_sampled_distance(a, b, r):
    A, B = np.array(a), np.array(b)
    res = GougeChecker(BUMP).check([A], [B], [r])
    d = _sampled_distance(BUMP, A, B)
    # a certified ok means the true distance is >= r (sampling overestimates the distance only)
    if res.ok[0]:
        assert d >= r - 1e-12
        assert res.clearance[0] <= d + 1e-12
    # a proven gouge: a surface point is closer than r
    if res.gouge[0]:
        assert d < r + 1e-3


def test_touching_ball_is_certified_and_a_deeper_one_is_a_gouge():
    g = GougeChecker(QUARTER)
    # the cylinder has radius 1: centres at distance 2 from the axis touch it with a ball of radius 1
    res = g.check([[0.0, 0.2, 2.0], [0.0, 0.2, 1.9]], [[0.0, 0.8, 2.0], [0.0, 0.8, 1.9]], [0.999, 0.95])
    assert res.ok[0] and not res.gouge[0]
    assert 0.999 <= res.clearance[0] <= 1.0
    assert not res.ok[1] and res.gouge[1]


def test_chord_sagging_into_the_part_is_refused():
    g = GougeChecker(QUARTER)
    # both ends at distance 1 from the cylinder; the chord dips to 2 cos(pi/8) - 1 = 0.848 from it
    A, B = [0.0, 0.5, 2.0], [2.0**0.5, 0.5, 2.0**0.5]
    res = g.check([A, A], [B, B], [0.9, 0.84])
    assert not res.ok[0] and res.gouge[0]
    assert res.ok[1] and 0.84 <= res.clearance[1] <= 2 * np.cos(np.pi / 8) - 1


def test_vertical_plunge_through_the_surface_is_a_gouge():
    g = GougeChecker(BUMP)
    res = g.check([[1.5, 1.5, 10.0]], [[1.5, 1.5, -1.0]], [0.5])
    assert res.gouge[0] and not res.ok[0]


@pytest.mark.parametrize("required", [0.1, 0.5])
def test_far_segments_are_certified_quickly(required):
    g = GougeChecker(BUMP)
    res = g.check([[10.0, 10.0, 10.0]] * 3, [[11.0, 10.0, 10.0]] * 3, [required])
    assert res.ok.all() and (res.clearance > 8).all()
