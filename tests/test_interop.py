"""symgeom.interop (issue 20, item 3): exact round trips through splipy, geomdl, numpy arrays and OCCT, evaluation
agreement of the peer objects with symgeom's exact evaluation (at random parameters and at the knots), the
tolerance mode, and hostile inputs.

Round trips are exact when the numbers the peer stores are doubles: the homogeneous coordinates (weight last,
premultiplied) for splipy and geomdl, the Cartesian coordinates and weights for arrays and OCCT. Evaluation
errors are measured against the exact value at the double parameter, relative to the largest Cartesian control
coordinate (weights are positive, so the curve lies in the convex hull), and must stay within a few ulps.
"""

from __future__ import annotations

import math
import sys
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.cad.require import MissingExtraError
from symgeom.errors import InputError
from symgeom.exact.coerce import from_float
from symgeom.interop import (
    SplineArrays,
    from_arrays,
    from_geomdl,
    from_occ,
    from_splipy,
    to_arrays,
    to_geomdl,
    to_occ,
    to_splipy,
)

EPS = 2.0**-52
ULPS = 8  # measured worst cases: about 1 ulp (splipy, geomdl) and 2 ulps (OCCT, which divides by w)


@pytest.fixture(scope="module")
def splipy():
    return pytest.importorskip("splipy")


@pytest.fixture(scope="module")
def geomdl():
    return pytest.importorskip("geomdl")


@pytest.fixture(scope="module")
def occ():
    return pytest.importorskip("OCP")


# -- generated exact objects whose numbers are doubles -----------------------------------------------------------

doubles = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
weights = st.floats(0.25, 4, allow_nan=False, allow_infinity=False)


@st.composite
def knot_vectors(draw, degree: int, full_multiplicity: bool = False) -> list:
    """A knot vector of the domain [a, a + span] with 0-3 interior breakpoints (dyadic, so doubles) of
    multiplicity 1..degree (1..degree + 1 with ``full_multiplicity``: a discontinuity), clamped (end knots of
    multiplicity degree + 1) or, one time in four, not (end knots spaced out)."""
    a = fmpq(draw(st.integers(-8, 8)), 4)
    span = fmpq(draw(st.integers(1, 8)), 2)
    inner = sorted(draw(st.sets(st.integers(1, 15), max_size=3)))
    top = degree + 1 if full_multiplicity else max(degree, 1)
    clamped = draw(st.integers(0, 3)) > 0
    h = span / 16
    ks = [a] * (degree + 1) if clamped else [a - h * (degree - i) for i in range(degree + 1)]
    for b in inner:
        ks += [a + span * fmpq(b, 16)] * draw(st.integers(1, top))
    return ks + ([a + span] * (degree + 1) if clamped else [a + span + h * i for i in range(degree + 1)])


@st.composite
def points(draw, dim: int, rational: bool, homogeneous: bool) -> list:
    """A control point: Cartesian doubles, or a weight point whose homogeneous coordinates are doubles
    (``homogeneous``), or the exact weight point of a double weight and double Cartesian coordinates."""
    xs = [from_float(draw(doubles)) for _ in range(dim)]
    if not rational:
        return xs
    w = from_float(draw(weights))
    return [w, *xs] if homogeneous else [w, *(w * x for x in xs)]


@st.composite
def curves(draw, dims=(1, 2, 3), homogeneous: bool = True, min_degree: int = 1, full_multiplicity: bool = False):
    k = draw(st.integers(min_degree, 4))
    ks = draw(knot_vectors(k, full_multiplicity))
    dim = draw(st.sampled_from(dims))
    rational = draw(st.booleans())
    pts = [draw(points(dim, rational, homogeneous)) for _ in range(len(ks) - k - 1)]
    return BSplineCurve(k, ks, pts, rational=rational)


@st.composite
def surfaces(draw, dims=(1, 2, 3), homogeneous: bool = True, full_multiplicity: bool = False):
    ku, kv = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    tu, tv = draw(knot_vectors(ku, full_multiplicity)), draw(knot_vectors(kv, full_multiplicity))
    dim = draw(st.sampled_from(dims))
    rational = draw(st.booleans())
    nu, nv = len(tu) - ku - 1, len(tv) - kv - 1
    net = [[draw(points(dim, rational, homogeneous)) for _ in range(nv)] for _ in range(nu)]
    return BSplineSurface((ku, kv), (tu, tv), net, rational=rational)


def same(a, b) -> bool:
    """The same exact object: type, degree, knots, control net (not only the same function)."""
    if type(a) is not type(b) or a.rational != b.rational or a.degree != b.degree or a.points != b.points:
        return False
    if isinstance(a, BSplineCurve):
        return a.knots == b.knots
    if isinstance(a, BSplineSurface):
        return a.knots_u == b.knots_u and a.knots_v == b.knots_v
    return True


def cartesian_scale(obj) -> float:
    pts = obj.points if isinstance(obj, (BSplineCurve, BezierCurve)) else [p for r in obj.points for p in r]
    if obj.rational:
        pts = [[x / p[0] for x in p[1:]] for p in pts]
    return max(abs(float(x)) for p in pts for x in p) or 1.0


def check_close(obj, params: tuple, value, what: str) -> None:
    exact = obj(*(from_float(float(t)) for t in params))
    exact = exact if isinstance(exact, tuple) else (exact,)
    value = np.atleast_1d(np.asarray(value, dtype=float))
    assert value.shape == (len(exact),), (what, value.shape)
    err = max(abs(float(from_float(float(v)) - e)) for v, e in zip(value, exact))
    bound = ULPS * EPS * cartesian_scale(obj)
    assert err <= bound, f"{what} at {params}: error {err:.3g} > {bound:.3g} ({err / bound * ULPS:.1f} ulps)"


def curve_params(C, n: int = 6) -> list[float]:
    """Random doubles in the domain and every knot inside it. At a knot of full multiplicity (a discontinuity)
    symgeom, splipy and geomdl all take the limit from the right (the left one at the end of the domain)."""
    a, b = (float(x) for x in C.domain)
    rng = np.random.default_rng(len(C.points))
    knots = sorted({float(k) for k in C.knots if a <= float(k) <= b})
    return knots + [float(a + (b - a) * x) for x in rng.random(n)]


def surface_params(S, n: int = 4) -> list[tuple[float, float]]:
    (a, b), (c, d) = ((float(x) for x in r) for r in S.domain)
    ku = sorted({float(k) for k in S.knots_u if a <= float(k) <= b})
    kv = sorted({float(k) for k in S.knots_v if c <= float(k) <= d})
    rng = np.random.default_rng(len(S.points))
    out = [(u, v) for u in ku[:3] for v in kv[:3]]
    out += [(float(a + (b - a) * x), float(c + (d - c) * y)) for x, y in rng.random((n, 2))]
    out += [(float(a + (b - a) * rng.random()), v) for v in kv] + [(u, float(c + (d - c) * rng.random())) for u in ku]
    return out


# -- splipy ---------------------------------------------------------------------------------------------------------


@given(curves(min_degree=0, full_multiplicity=True))
def test_splipy_curve_round_trip_is_exact(splipy, C):
    sp = to_splipy(C)
    assert isinstance(sp, splipy.Curve) and sp.rational == C.rational and sp.dimension == C.dimension
    assert sp.order(0) == C.degree + 1 and sp.bases[0].knots.tolist() == [float(k) for k in C.knots]
    assert same(from_splipy(sp), C)


@given(surfaces(full_multiplicity=True))
def test_splipy_surface_round_trip_is_exact(splipy, S):
    sp = to_splipy(S)
    assert isinstance(sp, splipy.Surface) and sp.controlpoints.shape[:2] == (len(S.points), len(S.points[0]))
    assert same(from_splipy(sp), S)


@settings(max_examples=20)
@given(curves(min_degree=0, full_multiplicity=True))
def test_splipy_curve_evaluates_like_the_exact_curve(splipy, C):
    sp = to_splipy(C)
    for t in curve_params(C):
        check_close(C, (t,), sp(t), "splipy curve")


@settings(max_examples=15)
@given(surfaces(full_multiplicity=True))
def test_splipy_surface_evaluates_like_the_exact_surface(splipy, S):
    sp = to_splipy(S)
    for u, v in surface_params(S):
        check_close(S, (u, v), sp(u, v), "splipy surface")


def test_splipy_conventions_weight_last_net_u_first(splipy):
    """splipy holds (w x, w y, w) and controlpoints[i, j] with i along u: checked on a non-square net."""
    net = [[[1, 2 * i, 2 * j] for j in range(3)] for i in range(2)]
    net[1][2] = [2, 6, 8]  # the Cartesian point (3, 4), weight 2
    S = BezierSurface(net, rational=True)
    sp = to_splipy(S)
    assert sp.controlpoints.shape == (2, 3, 3)
    assert sp.controlpoints[1, 2].tolist() == [6.0, 8.0, 2.0]
    assert sp(1.0, 1.0).tolist() == [3.0, 4.0]
    assert sp(1.0, 0.0).tolist() == [2.0, 0.0]


def test_splipy_bezier_objects_and_back(splipy):
    C = BezierCurve([[0, 0], ["1/2", 1], [1, 0]])
    sp = to_splipy(C)
    assert sp.bases[0].knots.tolist() == [0, 0, 0, 1, 1, 1]
    back = from_splipy(sp)
    assert isinstance(back, BSplineCurve) and back.points == C.points
    assert same(from_splipy(sp, bezier=True), C)
    S = BezierSurface([[[1, 0, 0, 0], [2, 0, 2, 0]], [[1, 1, 0, 0], [0, 0, 0, 1]]], rational=True)  # a zero weight
    sp = to_splipy(S)
    assert sp.controlpoints[1, 1].tolist() == [0.0, 0.0, 1.0, 0.0]
    assert same(from_splipy(sp, bezier=True), S)
    exact = [float(x) for x in S(fmpq(1, 4), fmpq(3, 4))]
    assert np.allclose(sp(0.25, 0.75), exact, rtol=ULPS * EPS, atol=0)


def test_splipy_periodic_curve_is_read_unwrapped(splipy):
    basis = splipy.BSplineBasis(3, [-2, -1, 0, 1, 2, 3, 4], periodic=1)
    sp = splipy.Curve(basis, [[0.0, 1.0], [2.0, 5.0]])
    C = from_splipy(sp)
    assert C.knots.knots == tuple(fmpq(k) for k in range(-2, 5))
    assert C.points == [[0, 1], [2, 5], [0, 1], [2, 5]]
    for t in (0.0, 0.3, 1.0, 1.7, 2.0):
        check_close(C, (t,), sp(t), "periodic splipy curve")


def test_splipy_tolerance_reads_simplest_rationals(splipy):
    sp = splipy.Curve(splipy.BSplineBasis(2, [0, 0, 0.1, 0.1]), [[0.1, 1 / 3], [0.7, 2.0]])
    exact_doubles = from_splipy(sp)
    assert exact_doubles.points[0][0] == from_float(0.1) != fmpq(1, 10)
    C = from_splipy(sp, tolerance=1e-12)
    assert C.points == [[fmpq(1, 10), fmpq(1, 3)], [fmpq(7, 10), 2]]
    assert C.knots.knots == (0, 0, fmpq(1, 10), fmpq(1, 10))


def test_splipy_refusals(splipy):
    good = splipy.BSplineBasis(2, [0, 0, 1, 1])
    with pytest.raises(InputError, match=r"from_splipy: control point \[1\] coordinate 0 is nan"):
        from_splipy(splipy.Curve(good, [[0.0, 0.0], [float("nan"), 1.0]]))
    with pytest.raises(InputError, match=r"from_splipy: control point \[0\] coordinate 1 is inf"):
        from_splipy(splipy.Curve(good, [[0.0, float("inf")], [1.0, 1.0]]))
    with pytest.raises(InputError, match=r"from_splipy: .*not a splipy Curve or Surface"):
        from_splipy([[0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(InputError, match=r"from_splipy: .*not a splipy Curve or Surface"):
        from_splipy(splipy.Volume())
    with pytest.raises(InputError, match="to_splipy: str is not a symgeom"):
        to_splipy("bezier")
    with pytest.raises(InputError, match="from_splipy: tolerance must be a finite number >= 0"):
        from_splipy(splipy.Curve(good, [[0.0, 0.0], [1.0, 1.0]]), tolerance=-1)
    close = BSplineCurve(1, [0, 0, fmpq(1, 3), fmpq(1, 3) + fmpq(1, 10**30), 1, 1], [[0], [1], [2], [3]])
    with pytest.raises(InputError, match=r"to_splipy: the knots 1/3 and .* round to the same double"):
        to_splipy(close)


# -- geomdl ---------------------------------------------------------------------------------------------------------


@given(curves(dims=(2, 3), full_multiplicity=True))
def test_geomdl_curve_round_trip_is_exact(geomdl, C):
    g = to_geomdl(C)
    assert type(g).__module__ == ("geomdl.NURBS" if C.rational else "geomdl.BSpline")
    assert g.knotvector == [float(k) for k in C.knots]  # not rescaled to [0, 1]
    assert same(from_geomdl(g), C)


@given(surfaces(dims=(2, 3), full_multiplicity=True))
def test_geomdl_surface_round_trip_is_exact(geomdl, S):
    assert same(from_geomdl(to_geomdl(S)), S)


@settings(max_examples=20)
@given(curves(dims=(2, 3), full_multiplicity=True))
def test_geomdl_curve_evaluates_like_the_exact_curve(geomdl, C):
    g = to_geomdl(C)
    for t in curve_params(C):
        check_close(C, (t,), g.evaluate_single(t), "geomdl curve")


@settings(max_examples=15)
@given(surfaces(dims=(2, 3), full_multiplicity=True))
def test_geomdl_surface_evaluates_like_the_exact_surface(geomdl, S):
    g = to_geomdl(S)
    for u, v in surface_params(S):
        check_close(S, (u, v), g.evaluate_single((u, v)), "geomdl surface")


def test_geomdl_conventions_flat_net_v_fastest_weight_last(geomdl):
    net = [[[1, 2 * i, 2 * j] for j in range(3)] for i in range(2)]
    net[1][2] = [2, 6, 8]
    g = to_geomdl(BezierSurface(net, rational=True))
    assert (g.ctrlpts_size_u, g.ctrlpts_size_v) == (2, 3)
    assert g.ctrlptsw[1 * 3 + 2] == [6.0, 8.0, 2.0] and g.ctrlptsw[0 * 3 + 1] == [0.0, 2.0, 1.0]
    assert g.evaluate_single((1.0, 1.0)) == [3.0, 4.0]
    assert g.knotvector_u == [0.0, 0.0, 1.0, 1.0] and g.knotvector_v == [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]


def test_geomdl_objects_built_by_hand(geomdl):
    from geomdl import NURBS

    c = NURBS.Curve()  # geomdl's default rescales the knots to [0, 1]
    c.degree = 2
    c.ctrlpts = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    c.weights = [1.0, 0.5 * math.sqrt(2), 1.0]
    c.knotvector = [0, 0, 0, 4, 4, 4]
    C = from_geomdl(c)
    assert C.rational and C.knots.knots == (0, 0, 0, 1, 1, 1)
    assert C.points[1] == [from_float(c.ctrlptsw[1][2]), from_float(c.ctrlptsw[1][0]), from_float(c.ctrlptsw[1][1])]
    check_close(C, (0.3,), c.evaluate_single(0.3), "geomdl quarter circle")
    assert same(from_geomdl(c, bezier=True), BezierCurve(C.points, rational=True))


def test_geomdl_tolerance_and_refusals(geomdl):
    from geomdl import BSpline

    c = BSpline.Curve(normalize_kv=False)
    c.degree = 1
    c.ctrlpts = [[0.1, 0.2], [0.3, 0.4]]
    c.knotvector = [0.0, 0.0, 0.5, 0.5]
    assert from_geomdl(c, tolerance=1e-12).points == [[fmpq(1, 10), fmpq(1, 5)], [fmpq(3, 10), fmpq(2, 5)]]
    c.ctrlpts = [[0.1, float("nan")], [0.3, 0.4]]
    with pytest.raises(InputError, match=r"from_geomdl: control point \[0\] coordinate 1 is nan"):
        from_geomdl(c)
    with pytest.raises(InputError, match=r"from_geomdl: .*not a geomdl curve or surface"):
        from_geomdl("curve")
    with pytest.raises(InputError, match="to_geomdl: geomdl needs at least 2 coordinates"):
        to_geomdl(BezierCurve([[0], [1]]))
    with pytest.raises(InputError, match=r"to_geomdl: geomdl needs degree >= 1 .*got \(0,\)"):
        to_geomdl(BSplineCurve(0, [0, 1, 2], [[0, 0], [1, 1]]))
    with pytest.raises(InputError, match="from_geomdl: the geomdl curve has no control points"):
        from_geomdl(BSpline.Curve())


# -- numpy arrays ---------------------------------------------------------------------------------------------------


@given(curves(homogeneous=False, min_degree=0))
def test_arrays_curve_round_trip_is_exact(C):
    a = to_arrays(C)
    assert a.points.dtype == float and a.points.shape == (len(C.points), C.dimension)
    assert (a.weights is None) == (not C.rational) and a.degree == C.degree and not a.bezier
    assert a.knots.tolist() == [float(k) for k in C.knots]
    assert same(from_arrays(a.points, a.weights, a.knots, a.degree), C)
    assert same(from_arrays(a), C)
    assert same(from_arrays(a.points, a.weights, a.knots), C)  # the degree is inferred


@given(surfaces(homogeneous=False))
def test_arrays_surface_round_trip_is_exact(S):
    a = to_arrays(S)
    assert a.points.shape == (len(S.points), len(S.points[0]), S.dimension) and a.degree == S.degree
    assert same(from_arrays(a), S)
    assert same(from_arrays(a.points, a.weights, list(a.knots)), S)


def test_arrays_bezier_and_the_cartesian_convention():
    pts = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    C = from_arrays(pts, weights=[1.0, 0.5, 1.0])
    assert isinstance(C, BezierCurve) and C.points == [[1, 0, 0], [fmpq(1, 2), fmpq(1, 2), fmpq(1, 2)], [1, 2, 0]]
    a = to_arrays(C)
    assert a.bezier and a.knots.tolist() == [0, 0, 0, 1, 1, 1] and a.points.tolist() == pts.tolist()
    assert same(from_arrays(a), C)
    S = from_arrays(np.zeros((2, 3, 3)), knots=([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]))
    assert isinstance(S, BSplineSurface) and S.degree == (1, 2)
    assert to_arrays(BezierSurface([[[1], [2]]])).knots[1].tolist() == [0, 0, 1, 1]


def test_arrays_exact_inputs_and_tolerance():
    C = from_arrays([[Fraction(1, 3), "7/20"], [2, "0.1"]], weights=["1/2", 3])
    assert C.points == [[fmpq(1, 2), fmpq(1, 6), fmpq(7, 40)], [3, 6, fmpq(3, 10)]]
    D = from_arrays([[0.1, 0.2], [0.3, 1.0]], knots=[0.0, 0.0, 0.1, 0.1], tolerance=1e-12)
    assert D.points == [[fmpq(1, 10), fmpq(1, 5)], [fmpq(3, 10), 1]] and D.knots.knots[2] == fmpq(1, 10)
    assert from_arrays([[0.1]]).points == [[from_float(0.1)]]


def test_arrays_algebraic_values_become_nearest_doubles():
    C = BezierCurve([["sqrt(2)", 0], [1, "1/3"]])
    a = to_arrays(C)
    assert a.points.tolist() == [[math.sqrt(2), 0.0], [1.0, 1 / 3]]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"points": [[0.0, float("nan")], [1.0, 1.0]]}, r"point \[0\] coordinate 1 is nan"),
        ({"points": [[0.0, 0.0], [1.0, -math.inf]]}, r"point \[1\] coordinate 1 is -inf"),
        ({"points": [[0.0, 0.0], [1.0, 1.0]], "weights": [1.0, float("inf")]}, r"weight \[1\] is inf"),
        ({"points": [[0.0, 0.0], [1.0, 1.0]], "weights": [1.0, 0.0]}, r"weight \[1\] is 0"),
        ({"points": [[0.0, 0.0], [1.0, 1.0]], "weights": [1.0, 1.0, 1.0]}, r"weights of shape \(3,\) .* shape \(2,\)"),
        ({"points": np.zeros((2, 3, 2)), "weights": np.ones((3, 2))}, r"weights of shape \(3, 2\).*shape \(2, 3\)"),
        ({"points": [[0.0, 0.0], [1.0]]}, "ragged"),
        ({"points": [0.0, 1.0]}, r"points of shape \(2,\); need \(n, d\)"),
        ({"points": np.zeros((2, 2, 2, 2))}, r"points of shape \(2, 2, 2, 2\)"),
        ({"points": np.zeros((0, 2))}, "no control points"),
        ({"points": [[True, False]]}, "bool"),
        ({"points": [[0.0, 1j]]}, "complex"),
        ({"points": [[0.0, "1+"]]}, "not an exact rational number"),
        ({"points": [[0.0], [1.0]], "degree": 2}, "2 control points make a Bezier object of degree 1, not 2"),
        ({"points": [[0.0], [1.0]], "knots": [0, 0, 1, 1], "degree": 2}, r"4 knots for 2 control points of degree 2"),
        ({"points": [[0.0], [1.0]], "knots": [0, 1]}, r"2 knots for 2 control points \(need at least 3\)"),
        ({"points": [[0.0], [1.0]], "knots": [0, 0, 2, 1]}, "non-decreasing"),
        ({"points": [[0.0], [1.0]], "knots": [0, 0, float("nan"), 1]}, r"knots\[2\] is nan"),
        ({"points": [[0.0], [1.0]], "knots": [[0, 0], [1, 1]]}, "knots must be a 1-D sequence"),
        ({"points": np.zeros((2, 2, 1)), "knots": [0, 0, 1, 1]}, "a surface needs a pair of knot vectors"),
        ({"points": np.zeros((2, 2, 1)), "degree": (1, 1, 1)}, r"degree \(1, 1, 1\) for a surface"),
        ({"points": [[0.0], [1.0]], "degree": -1}, "degree must be a non-negative int"),
        ({"points": [[0.0], [1.0]], "degree": 1.0}, "degree must be a non-negative int"),
        ({"points": [[0.0], [1.0]], "tolerance": float("nan")}, "tolerance must be a finite number >= 0"),
        ({"points": [[0.0], [1.0]], "tolerance": "1e-3"}, "tolerance must be a non-negative number or None"),
    ],
)
def test_arrays_hostile_inputs(kwargs, message):
    with pytest.raises(InputError, match=f"^from_arrays: .*{message}"):
        from_arrays(**kwargs)


@given(
    st.tuples(st.integers(1, 4), st.integers(1, 4), st.integers(1, 3)),
    st.data(),
    st.sampled_from([math.nan, math.inf, -math.inf]),
    st.booleans(),
)
def test_arrays_a_non_finite_number_anywhere_is_named(shape, data, bad, in_weights):
    P = np.ones(shape)
    W = np.ones(shape[:2])
    i, j = data.draw(st.integers(0, shape[0] - 1)), data.draw(st.integers(0, shape[1] - 1))
    c = data.draw(st.integers(0, shape[2] - 1))
    if in_weights:
        W[i, j] = bad
        where = rf"weight \[{i}\]\[{j}\]"
    else:
        P[i, j, c] = bad
        where = rf"point \[{i}\]\[{j}\] coordinate {c}"
    with pytest.raises(InputError, match=rf"^from_arrays: {where} is {bad}, not a finite number"):
        from_arrays(P, W)


def test_arrays_refusals_going_out():
    with pytest.raises(InputError, match=r"to_arrays: the weight of control point \[1\] is 0"):
        to_arrays(BezierCurve([[1, 0], [0, 1], [1, 1]], rational=True))
    with pytest.raises(InputError, match="to_arrays: list is not a symgeom"):
        to_arrays([[0.0, 1.0]])
    with pytest.raises(InputError, match=r"to_arrays: .*free parameters"):
        to_arrays(BezierCurve([["a"], [1]]))
    a = to_arrays(BezierCurve([[0], [1]]))
    with pytest.raises(InputError, match="from_arrays: give either a SplineArrays or the separate arrays"):
        from_arrays(a, knots=[0, 0, 1, 1])
    assert isinstance(a, SplineArrays)


# -- OCCT -----------------------------------------------------------------------------------------------------------


def occt_form(obj):
    """What OCCT holds: a rational object whose weights are all equal is polynomial there (``Geom_BSplineCurve``
    drops equal weights), the same function."""
    if not obj.rational:
        return obj
    pts = obj.points if isinstance(obj, BSplineCurve) else [p for r in obj.points for p in r]
    if len({p[0] for p in pts}) > 1:
        return obj
    cart = obj.cartesian_points if isinstance(obj, (BezierCurve, BezierSurface)) else None
    if isinstance(obj, BSplineCurve):
        return BSplineCurve(obj.degree, obj.knots, [[x / p[0] for x in p[1:]] for p in obj.points])
    if isinstance(obj, BSplineSurface):
        net = [[[x / p[0] for x in p[1:]] for p in r] for r in obj.points]
        return BSplineSurface(obj.degree, (obj.knots_u, obj.knots_v), net)
    return type(obj)(cart)


@settings(max_examples=25)
@given(curves(dims=(2, 3), homogeneous=False))
def test_occ_curve_round_trip_is_exact(occ, C):
    g = to_occ(C)
    assert type(g).__name__ == "Geom_BSplineCurve"
    assert same(from_occ(g, dimension=C.dimension), occt_form(C))
    for t in curve_params(C, 3):
        p = g.Value(t)
        check_close(C, (t,), [p.X(), p.Y(), p.Z()][: C.dimension], "OCCT curve")


@settings(max_examples=20)
@given(surfaces(dims=(3,), homogeneous=False))
def test_occ_surface_round_trip_and_evaluation(occ, S):
    g = to_occ(S)
    assert same(from_occ(g), occt_form(S))
    for u, v in surface_params(S, 2):
        p = g.Value(u, v)
        check_close(S, (u, v), [p.X(), p.Y(), p.Z()], "OCCT surface")


def test_occ_bezier_objects(occ):
    C = BezierCurve([[1, 0, 0, 0], [1, 1, 1, 0], [2, 0, 2, 2]], rational=True)
    g = to_occ(C)
    assert type(g).__name__ == "Geom_BezierCurve" and same(from_occ(g), C)
    S = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
    assert same(from_occ(to_occ(S)), S)
    B = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])
    assert same(from_occ(to_occ(B), dimension=2), B)
    assert same(from_occ(to_occ(B), dimension=2, bezier=True), BezierCurve(B.points))


def test_occ_periodic_curves_and_surfaces_are_read_non_periodic(occ):
    C = BSplineCurve(2, [0, 0, 0, 1, 2, 2, 2], [[0, 0, 0], [1, 1, 0], [2, 0, 1], [0, 0, 0]])
    g = to_occ(C)
    g.SetPeriodic()
    D = from_occ(g)
    assert g.IsPeriodic() and isinstance(D, BSplineCurve) and D.domain == (0, 2)
    for t in (0.0, 0.5, 1.0, 1.25, 2.0):
        p = g.Value(t)
        check_close(D, (t,), [p.X(), p.Y(), p.Z()], "periodic OCCT curve")
    net = [[[i, j, (i * j) % 3] for j in range(3)] for i in range(4)]
    net[-1] = net[0]
    S = BSplineSurface((2, 1), ([0, 0, 0, 1, 2, 2, 2], [0, 0, 1, 2, 2]), net)
    h = to_occ(S)
    h.SetUPeriodic()
    T = from_occ(h)
    assert h.IsUPeriodic() and isinstance(T, BSplineSurface)
    for u, v in ((0.0, 0.0), (0.5, 1.0), (1.5, 0.25), (2.0, 2.0)):
        p = h.Value(u, v)
        check_close(T, (u, v), [p.X(), p.Y(), p.Z()], "periodic OCCT surface")


def test_occ_tolerance_and_refusals(occ):
    pts = [[from_float(x) for x in p] for p in ([0.1, 0.2, 0.0], [1, 0.3, 0.7])]
    C = from_occ(to_occ(BezierCurve(pts)), tolerance=1e-12)
    assert C.points[1] == [1, fmpq(3, 10), fmpq(7, 10)]
    with pytest.raises(InputError, match="from_occ: dimension=2 but a control point has z = 7/10"):
        from_occ(to_occ(C), dimension=2, tolerance=1e-12)
    with pytest.raises(InputError, match="from_occ: dimension must be 2 or 3"):
        from_occ(to_occ(C), dimension=1)
    with pytest.raises(InputError, match="from_occ: str is not a Geom_BezierCurve"):
        from_occ("curve")
    with pytest.raises(InputError, match="from_occ: tolerance must be a finite number >= 0"):
        from_occ(to_occ(C), tolerance=math.inf)
    with pytest.raises(InputError, match="to_occ: the knot 1/2 has multiplicity 3; OCCT allows at most the degree"):
        to_occ(
            BSplineCurve(2, [0, 0, 0, "1/2", "1/2", "1/2", 1, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0], [5, 5]])
        )
    with pytest.raises(InputError, match="to_occ: control points of dimension 1"):
        to_occ(BezierCurve([[0], [1]]))
    with pytest.raises(InputError, match="OCCT needs weights > 0"):
        to_occ(BezierCurve([[1, 0, 0], [-1, 1, 1]], rational=True))


# -- missing extras -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("library, call", [("splipy", to_splipy), ("geomdl", to_geomdl)])
def test_missing_interop_extra_names_the_install_command(monkeypatch, library, call):
    monkeypatch.setitem(sys.modules, library, None)  # `import library` now raises ImportError
    with pytest.raises(MissingExtraError, match=rf'{call.__name__} needs {library}.*pip install "symgeom\[interop\]"'):
        call(BezierCurve([[0, 0], [1, 1]]))


def test_missing_cad_extra_names_the_install_command(monkeypatch):
    monkeypatch.setitem(sys.modules, "OCP", None)
    with pytest.raises(MissingExtraError, match=r'to_occ needs the optional CAD extra: pip install "symgeom\[cad\]"'):
        to_occ(BezierCurve([[0, 0], [1, 1]]))
    assert issubclass(MissingExtraError, InputError)


def test_importing_interop_imports_no_peer_library():
    import subprocess

    code = (
        "import sys, symgeom.interop as i; i.from_arrays; "
        "print(sorted(m for m in ('splipy', 'geomdl', 'OCP') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
