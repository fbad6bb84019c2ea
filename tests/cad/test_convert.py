"""symgeom -> OCCT geometry (symgeom.cad.occ, symgeom.exact.doubles): every double is the nearest double of the exact
value, and OCCT evaluates the converted objects within 1e-12 of the exact ones (issue 14, item 1)."""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
from flint import fmpq
from hypothesis import given
from hypothesis import strategies as st

from symgeom import io
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.cad.occ import occ_curve, round_curve, round_surface, to_occ
from symgeom.errors import InputError
from symgeom.exact import exact
from symgeom.exact.doubles import RoundingLog, nearest_double
from symgeom.exact.field import to_mp

from .helpers import max_deviation

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@given(st.integers(-(10**6), 10**6), st.integers(1, 10**6), st.integers(-50, 50), st.sampled_from([2, 3, 5, 13]))
def test_nearest_double_of_quadratic_irrationals(a, b, c, d):
    x = exact(f"{a}/{b} + {c}*sqrt({d})")
    f = nearest_double(x)
    with mpmath.workdps(60):
        ref = mpmath.mpf(a) / b + c * mpmath.sqrt(d)
        # f is the nearest double: no neighbour is closer
        for g in (math.nextafter(f, -math.inf), math.nextafter(f, math.inf)):
            assert abs(mpmath.mpf(f) - ref) <= abs(mpmath.mpf(g) - ref)


@given(st.integers(-(10**30), 10**30), st.integers(1, 10**30))
def test_nearest_double_of_rationals(p, q):
    assert nearest_double(fmpq(p, q)) == float(Fraction(p, q))


def test_rounding_refuses_what_is_not_a_real_number():
    with pytest.raises(InputError, match="not a real number"):
        nearest_double(exact("1 + sqrt(-1)"))
    with pytest.raises(InputError, match="free parameters"):
        nearest_double(exact("a + 1"))
    with pytest.raises(InputError, match="range of doubles"):
        nearest_double(exact("10**400"))


def test_polynomial_bezier_surface_is_exact_in_occt():
    S = io.load(EXAMPLES / "surface.json")
    log = RoundingLog()
    g = to_occ(S, "patch 0", log)
    assert type(g).__name__ == "Geom_BezierSurface" and not g.IsURational()
    assert log.max_error == 0.0  # dyadic control points
    assert max_deviation(g, S) <= 1e-15


def test_rational_bezier_surface_over_a_radical_field():
    a = exact("sqrt(2)")
    net = [
        [[1, 0, 0, 0], [1, 1, 0, a / 3], [2, 2, 2, 0]],
        [[a, a, 0, 1], [3, 1, 2, 1], [1, 1, 1, 1]],
    ]
    S = BezierSurface(net, rational=True)
    log = RoundingLog()
    r = round_surface(S, "patch 0", log)
    assert r.weights is not None and r.max_weight_ratio == pytest.approx(3.0)
    assert 0 < log.max_error < 1e-15
    # the Cartesian pole (w x) / w is divided exactly, then rounded once
    assert r.poles[1, 0, 0] == nearest_double(a / a) and r.poles[0, 1, 2] == nearest_double(a / 3)
    assert max_deviation(to_occ(S), S) <= 1e-14


def test_bspline_surfaces_clamped_and_not():
    pts = [[[i, j, (i * j) % 3, 1 + (i + j) % 2] for j in range(4)] for i in range(5)]
    wpts = [[[p[3], p[3] * p[0], p[3] * p[1], p[3] * p[2]] for p in row] for row in pts]
    clamped = BSplineSurface((3, 2), ([0, 0, 0, 0, "1/2", 1, 1, 1, 1], [0, 0, 0, "1/3", 1, 1, 1]), wpts, True)
    g = to_occ(clamped)
    assert type(g).__name__ == "Geom_BSplineSurface" and g.NbUKnots() == 3 and g.UMultiplicity(1) == 4
    assert max_deviation(g, clamped, domain=((0, 1), (0, 1))) <= 1e-13
    free = BSplineSurface(
        (2, 1), ([0, 1, 2, 3, 4, 5, 6, 7], [0, 0, 1, 1]), [[p[:3] for p in r[:2]] for r in pts], False
    )
    g2 = to_occ(free)
    (a, b), (c, d) = free.domain
    assert (g2.Bounds()[0], g2.Bounds()[1]) == (float(a), float(b))
    assert max_deviation(g2, free, domain=((a, b), (c, d))) <= 1e-13


def test_curves_2d_rational_and_bspline():
    c2 = io.load(EXAMPLES / "curve.json")  # 2-D: embedded in z = 0
    g = occ_curve(round_curve(c2))
    for t in ("0", "1/3", "1"):
        p, e = g.Value(float(Fraction(t))), c2(t)
        assert abs(p.X() - float(e[0])) < 1e-15 and abs(p.Y() - float(e[1])) < 1e-15 and p.Z() == 0.0
    q = io.load(EXAMPLES / "quarter-circle.json")
    gq = to_occ(q)
    assert gq.IsRational()
    for t in ("1/7", "1/2"):
        p, e = gq.Value(float(Fraction(t))), q(t)
        assert max(abs(a - float(b)) for a, b in zip((p.X(), p.Y(), p.Z()), e)) < 1e-15
    b = BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], [[0, 0, 0], [1, 2, 0], [2, 0, 1], [3, 1, 1]])
    gb = to_occ(b)
    assert gb.NbKnots() == 3 and gb.Multiplicity(2) == 1
    p, e = gb.Value(0.3), b("3/10")
    assert max(abs(a - float(x)) for a, x in zip((p.X(), p.Y(), p.Z()), e)) < 1e-15


def test_occt_limits_are_refused_naming_the_patch():
    bad = BezierSurface([[[1, 0, 0, 0], [-1, 1, 0, 0]], [[1, 0, 1, 0], [1, 1, 1, 1]]], rational=True)
    with pytest.raises(InputError, match=r"patch 3: the weight at point \[0\]\[1\] is -1"):
        round_surface(bad, "patch 3")
    zero = BezierCurve([[1, 0, 0], [0, 1, 1], [1, 2, 0]], rational=True)
    with pytest.raises(InputError, match="curve 0: the weight at point \\[1\\] is 0"):
        round_curve(zero, "curve 0")
    high = BezierCurve([[k, k * k % 7, 0] for k in range(27)])
    with pytest.raises(InputError, match="degree 26 exceeds OCCT's limit 25"):
        round_curve(high, "curve 0")
    with pytest.raises(InputError, match="dimension 4"):
        round_curve(BezierCurve([[0, 0, 0, 0], [1, 1, 1, 1]]), "curve 0")
    with pytest.raises(InputError, match="cannot be converted"):
        to_occ(object())


def test_close_knots_that_round_together_are_refused():
    eps = fmpq(1, 2**80)
    c = BSplineCurve(1, [0, 0, "1/2", fmpq(1, 2) + eps, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1]])
    with pytest.raises(InputError, match="round to the same double"):
        round_curve(c, "curve 0")


def test_to_mp_reference_is_fine_enough():
    # the helpers compare against 30-digit values; check they see a 1e-20 difference
    x = exact("sqrt(2)")
    with mpmath.workdps(30):
        assert abs(to_mp(x, 30) - mpmath.sqrt(2)) < 1e-25
