"""symgeom.testing: the comparison with oracle samples, Fractions, the hypothesis strategies and the pytest plugin."""

from __future__ import annotations

import math
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.exact import from_float, to_rational
from symgeom.testing import (
    ErrorTable,
    assert_matches_oracle,
    columns_of,
    compare,
    from_fraction,
    parameter_fractions,
    reference,
    relative_errors,
    to_fraction,
    value_fraction,
)
from symgeom.testing import strategies as sg

pytest_plugins = ["pytester"]

KINKED = BSplineCurve(2, [0, 0, 0, "1/2", "1/2", 1, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]])
"""A C^0 quadratic: the first derivative jumps from (4, -4) to (4, 4) at t = 1/2."""


def _sample(exact="1", decimal="1.0000000000000000e+00", scale="1.00e+00", column="x"):
    return {"parameters": {"exact": ["1/4"], "double": ["0.25"], "is_double": [True]}, "side": ["-"],
            "values": {column: {"exact": exact, "decimal": decimal, "scale": scale}}}  # fmt: skip


# -- assert_matches_oracle ----------------------------------------------------------------------------------------
def test_a_failure_names_column_parameter_side_exact_value_peer_value_and_error():
    left, right = reference(KINKED, [0.5], ["d1"], side="both")
    assert (left["side"], right["side"]) == (["left"], ["right"])
    assert_matches_oracle([4.0, -4.0], left, 1e-15, quantity="d1")
    with pytest.raises(AssertionError) as err:
        assert_matches_oracle([4.0, -4.0], right, 1e-15, quantity="d1")  # the left limit given as the right one
    msg = str(err.value)
    assert "1 of 2 columns differ at t = 0.5 (side right)" in msg
    assert "dt_y: peer -4.0 vs exact 4 = 4.0000000000000000e+00" in msg
    assert "relative error 0.388 (scale 2.06e+01, rtol 1e-15)" in msg
    assert "dt_x" not in msg


def test_the_bound_is_rtol_times_scale_exactly():
    sample = _sample(scale="2.00e+00")
    rtol = 2.0**-20
    edge = 1 + 2 * rtol  # |value - 1| = rtol * scale exactly
    assert_matches_oracle(edge, sample, rtol)
    with pytest.raises(AssertionError, match="relative error"):
        assert_matches_oracle(math.nextafter(edge, 2), sample, rtol)
    assert relative_errors(edge, sample) == {"x": rtol}
    assert_matches_oracle(edge + 1e-9, sample, rtol, atol=1e-9 + 1e-15)


def test_value_shapes_number_sequence_array_and_mapping():
    s = reference(BSplineSurface([1, 1], [[0, 0, 1, 1], [0, 0, 1, 1]], [[[0, 0, 0], [0, 1, 1]],
                                                                      [[1, 0, 2], [1, 1, 3]]]),
                  [(0.5, 0.25)], ["point", "d1", "K"])[0]  # fmt: skip
    assert s["columns"]["d1"] == ["du_x", "du_y", "du_z", "dv_x", "dv_y", "dv_z"]
    assert_matches_oracle(np.array([0.5, 0.25, 1.25]), s, quantity="point")
    assert_matches_oracle(np.array([[1.0, 0.0, 2.0], [0.0, 1.0, 1.0]]), s, quantity="d1")  # rows S_u, S_v
    assert_matches_oracle({"du_x": 1.0, "dv_z": 1.0}, s)
    assert_matches_oracle(0.0, s, quantity="K")
    with pytest.raises(AssertionError, match="the peer gave 2 value"):
        assert_matches_oracle([0.5, 0.25], s, quantity="point")
    with pytest.raises(TypeError, match="say which columns"):
        assert_matches_oracle(0.5, s)
    with pytest.raises(KeyError, match="no columns of 'torsion'"):
        assert_matches_oracle(0.5, s, quantity="torsion")
    with pytest.raises(ValueError, match="rtol must be"):
        assert_matches_oracle(0.5, s, -1e-3, columns=["x"])


def test_undefined_values_fail_with_the_reason_unless_skipped():
    cusp = BezierCurve([[0, 0], [1, 1], [0, 0]])  # C'(1/2) = 0: no curvature
    (s,) = reference(cusp, ["1/2"], ["kappa"])
    assert s["values"]["kappa"] is None and "C' = 0" in s["undefined"]
    assert_matches_oracle(float("nan"), s, quantity="kappa")
    assert_matches_oracle(None, s, quantity="kappa")
    with pytest.raises(AssertionError, match=r"kappa: peer 7.0, but the oracle value is undefined: .*C' = 0"):
        assert_matches_oracle(7.0, s, quantity="kappa")
    assert_matches_oracle(7.0, s, quantity="kappa", skip_undefined=True)
    assert relative_errors(float("nan"), s, quantity="kappa") == {}
    assert relative_errors(7.0, s, quantity="kappa") == {"kappa": math.inf}


def test_a_peer_nan_fails_where_the_oracle_has_a_value():
    with pytest.raises(AssertionError, match="peer nan"):
        assert_matches_oracle(float("nan"), _sample())
    assert relative_errors(float("inf"), _sample()) == {"x": math.inf}


def test_irrational_values_compare_with_the_decimal_and_its_last_digit():
    (s,) = reference(BezierCurve([[0, 0], [1, 0], [1, 1]]), ["1/3"], ["kappa"], digits=20)
    v = s["values"]["kappa"]
    assert "algebraic" in v and "exact" not in v
    assert_matches_oracle(float(v["decimal"]), s, 1e-15, quantity="kappa")
    with pytest.raises(ValueError, match="irrational"):
        value_fraction(s, "kappa")


@given(sg.with_parameters(sg.curves(dimensions=(2, 3)), max_size=3), st.sampled_from(["left", "right"]))
@settings(max_examples=20, deadline=None)
def test_the_oracle_of_a_float_evaluation_passes(pair, side):
    """The exact values rounded to doubles meet rtol 1e-15 (half an ulp of |value| <= scale)."""
    obj, at = pair
    for s in reference(obj, at, ["point"], side=side):
        t = parameter_fractions(s)[0]
        assert_matches_oracle([float(x) for x in obj(t)], s, 1e-15, quantity="point")


def test_error_table_keeps_the_maximum_and_where():
    table = ErrorTable()
    a, b = _sample(), {**_sample(), "parameters": {"exact": ["1/2"]}}
    table.add("op", relative_errors(1.5, a), a)
    table.add("op", relative_errors(1.25, b), b)
    table.add("op", relative_errors(1.75, a), a)
    assert table.rows() == [("op", "x", 0.75, "t = 0.25")]
    assert table.maximum("op") == 0.75 and table.maximum("other") == 0.0
    assert "| op | x | 0.75 | t = 0.25 |" in table.markdown()


def test_column_rules_match_the_oracle_columns():
    """columns_of without the map reference() adds (a sample read from a JSON file) gives the oracle's columns."""
    cases = [
        (KINKED, ["point", "d1", "d2", "d3", "tangent", "principal_normal", "kappa"]),
        (BSplineCurve(3, [0] * 4 + [1] * 4, [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 0, 2]]),
         ["point", "d1", "d3", "tangent", "principal_normal", "binormal", "kappa", "torsion", "curvature"]),
        (BezierSurface([[[0, 0, 0], [0, 1, 1]], [[1, 0, 1], [1, 1, 3]]]),
         ["point", "d1", "d2", "normal", "unit_normal", "first_fundamental_form", "second_fundamental_form", "K",
          "H", "k1", "k2", "principal_directions"]),
    ]  # fmt: skip
    for obj, quantities in cases:
        at = [0.25] if obj.__class__.__name__.endswith("Curve") else [(0.25, 0.5)]
        for q in quantities:
            (s,) = reference(obj, at, ["point", q])  # one quantity besides point: no column shared with another
            bare = {k: v for k, v in s.items() if k != "columns"}
            assert columns_of(bare, q) == s["columns"][q], q


# -- Fractions ----------------------------------------------------------------------------------------------------
def test_fractions_in_and_out():
    assert fmpq(1, 4) != Fraction(1, 4)  # the trap the accessors avoid
    assert to_fraction(fmpq(1, 4)) == Fraction(1, 4)
    assert to_fraction(fmpq(1, 4)) + Fraction(1, 4) == Fraction(1, 2)
    assert to_fraction((fmpq(1, 3), [2, "3/4"])) == (Fraction(1, 3), [2, Fraction(3, 4)])
    assert from_fraction([Fraction(1, 3), 2]) == [fmpq(1, 3), fmpq(2)]
    with pytest.raises(Exception, match="floating point"):
        to_fraction(0.5)
    with pytest.raises(ValueError, match="not a rational"):
        from symgeom.exact import exact

        to_fraction(exact("sqrt(2)"))


def test_the_exact_api_takes_fractions():
    f = Fraction
    assert to_rational(f(-7, 20)) == fmpq(-7, 20)
    c = BezierCurve([[f(1, 2), f(1, 3)], [f(2), f(-1, 7)]])
    assert to_fraction(c(f(1, 4))) == (f(7, 8), f(3, 14))
    b = BSplineCurve(2, [f(0)] * 3 + [f(1, 2)] * 2 + [f(1)] * 3, [[f(i, 3), f(1)] for i in range(5)])
    assert to_fraction(b(f(1, 3))) == (f(4, 9), f(1))
    r = BezierCurve([[f(1), f(1), f(0)], [f(2), f(0), f(2)]], rational=True)
    assert to_fraction(r(f(1, 2))) == (f(1, 3), f(2, 3))
    s = BSplineSurface(
        [1, 1], [[0, 0, f(1, 2), 1, 1], [0, 0, 1, 1]], [[[f(i), f(j)] for j in range(2)] for i in range(3)]
    )
    assert to_fraction(s(f(1, 3), f(1, 2))) == (f(2, 3), f(1, 2))
    (sample,) = reference(b, [f(1, 3)], ["point"])
    assert parameter_fractions(sample) == (f(1, 3),)
    assert value_fraction(sample, "x") == f(4, 9) and value_fraction(sample, "x") * 9 == 4


# -- strategies ---------------------------------------------------------------------------------------------------
def _numbers(obj):
    rows = obj.points if not isinstance(obj, (BezierSurface, BSplineSurface)) else [p for r in obj.points for p in r]
    nums = [x for p in rows for x in p]
    if isinstance(obj, BSplineCurve):
        nums += list(obj.knots)
    if isinstance(obj, BSplineSurface):
        nums += list(obj.knots_u) + list(obj.knots_v)
    return rows, nums


@given(st.one_of(sg.curves(), sg.surfaces(dimensions=(2, 3)), sg.nurbs_curves(), sg.nurbs_surfaces()))
@settings(max_examples=60, deadline=None)
def test_objects_are_exact_doubles_with_positive_weights(obj):
    rows, nums = _numbers(obj)
    assert all(from_float(float(x)) == x for x in nums)
    dims = {len(p) - obj.rational for p in rows}
    assert len(dims) == 1 and dims <= {2, 3}
    if obj.rational:
        assert all(p[0] > 0 and from_float(float(p[1] / p[0])) == p[1] / p[0] for p in rows)


@given(st.integers(1, 4).flatmap(lambda k: st.tuples(st.just(k), sg.knot_vectors(k, min_pieces=2))))
@settings(max_examples=40, deadline=None)
def test_knot_vectors_are_clamped_with_multiplicities_up_to_the_degree(pair):
    k, kv = pair
    assert kv.is_clamped() and kv.domain == (0, 1) and len(kv.breakpoints()) >= 3
    assert all(1 <= kv.multiplicity(x) <= k for x in kv.breakpoints()[1:-1])


def test_knot_multiplicities_reach_the_degree_and_beyond_on_request():
    from hypothesis import find

    assert find(sg.knot_vectors(3, min_pieces=2), lambda kv: kv.multiplicity(kv.breakpoints()[1]) == 3)
    kv = find(
        sg.knot_vectors(2, min_pieces=2, max_multiplicity=3), lambda kv: kv.multiplicity(kv.breakpoints()[1]) == 3
    )
    assert kv.degree == 2
    with pytest.raises(ValueError, match="max_multiplicity 4"):
        find(sg.knot_vectors(2, max_multiplicity=4), lambda kv: True)
    kv = find(sg.knot_vectors(1, domain=None), lambda kv: kv.domain != (0, 1))
    assert from_float(float(kv.domain[1])) == kv.domain[1]


@given(sg.with_parameters(sg.bspline_surfaces(min_pieces=2), max_size=8))
@settings(max_examples=30, deadline=None)
def test_parameters_are_doubles_in_the_domain(pair):
    obj, at = pair
    for u, v in at:
        (a, b), (c, d) = obj.domain
        assert a <= from_float(u) <= b and c <= from_float(v) <= d
        assert math.copysign(1, u) == 1 and math.copysign(1, v) == 1  # no -0.0


def test_parameters_reach_the_knots_and_their_neighbours():
    from hypothesis import find

    c = BSplineCurve(1, [0, 0, "1/2", 1, 1], [[0], [1], [0]])
    assert find(sg.parameters(c), lambda p: p[0] == 0.5) == (0.5,)
    assert find(sg.parameters(c), lambda p: p[0] > 0.5 and p[0] - 0.5 < 1e-15) == (math.nextafter(0.5, 1),)
    assert find(sg.parameters(c), lambda p: p[0] == 1.0) == (1.0,)


@pytest.mark.parametrize("peer", ["splipy", "geomdl"])
def test_exported_pairs_evaluate_alike(peer):
    pytest.importorskip(peer)

    @given(sg.exported(sg.curves(dimensions=(2, 3)), peer))
    @settings(max_examples=15, deadline=None)
    def check(pair):
        obj, p = pair
        (s,) = reference(obj, [0.375], ["point"])
        value = p(0.375) if peer == "splipy" else p.evaluate_single(0.375)
        assert_matches_oracle(value, s, 1e-14, quantity="point")

    check()


def test_import_needs_neither_hypothesis_nor_pytest():
    code = (
        "import sys, symgeom.testing as t; t.assert_matches_oracle, t.to_fraction, t.reference; "
        "print(sorted(m for m in ('hypothesis', 'pytest') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_exported_refuses_an_unknown_peer():
    with pytest.raises(ValueError, match="unknown peer 'rhino'"):
        sg.exported(sg.curves(), "rhino")


# -- the pytest plugin --------------------------------------------------------------------------------------------
PEER_TEST = """
from hypothesis import given, settings
from splipy.state import state
from symgeom.interop import to_splipy
from symgeom.testing import strategies as sg


@settings(max_examples=5, deadline=None, database=None)
@given(pair=sg.with_parameters(sg.bspline_curves(), max_size=2))
def test_points(pair, symgeom_oracle, assert_oracle):
    curve, at = pair
    with state(knot_tolerance=0.0):
        peer = to_splipy(curve)
        for s in symgeom_oracle(curve, at, "point,d1"):
            (t,) = map(float, s["parameters"]["double"])
            assert_oracle(peer(t), s, 1e-12, quantity="point")
            assert_oracle(peer.derivative(t, d=1), s, 1e-12, quantity="d1", atol=1e-13, operation="splipy d1")


def test_wrong_on_purpose(symgeom_oracle, assert_oracle):
    from symgeom.bezier import BezierCurve

    (s,) = symgeom_oracle(BezierCurve([[0, 0], [1, 3]]), [0.5], "point,d1")
    assert_oracle([0.5, 1.5000001], s, 1e-12, quantity="point")
"""


def test_the_plugin_gives_fixtures_a_failure_message_and_the_error_table(pytester):
    pytest.importorskip("splipy")
    pytester.makeconftest('pytest_plugins = ["symgeom.testing.plugin"]\n')
    pytester.makepyfile(test_peer=PEER_TEST)
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=1, failed=1)
    result.stdout.fnmatch_lines(
        [
            "*AssertionError: symgeom oracle: 1 of 2 columns differ at t = 0.5:",
            "*y: peer 1.5000001 vs exact 3/2 = 1.5000000000000000e+00, relative error 6.*e-08*",
            "*symgeom oracle: maximum relative errors*",
            "| splipy d1 | dt_x | * |*",
            "| test_points | x | * |*",
            "| test_wrong_on_purpose | y | 6.*e-08 | t = 0.5 |",
        ]
    )


def test_the_plugin_is_not_enabled_by_installing_symgeom(pytester):
    pytester.makepyfile("def test_a(symgeom_oracle):\n    pass\n")
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(errors=1)
    result.stdout.fnmatch_lines(["*fixture 'symgeom_oracle' not found*"])


def test_compare_reports_each_column():
    s = _sample()
    (c,) = compare(1.0, s)
    assert c.column == "x" and c.allowed and c.error == 0.0


@given(sg.with_parameters(sg.bspline_curves(max_multiplicity=4, min_pieces=2, clamped=None), max_size=3))
@settings(max_examples=25, deadline=None)
def test_splipy_meets_the_oracle_on_both_sides_of_jumps_and_on_unclamped_knots(pair):
    """Interior knots up to multiplicity degree + 1 (the curve jumps there), both sides; clamped or not. (splipy's
    ``curve(t)`` is always the right-hand limit, and its rational curves take W from the right: polynomial
    curves, through ``derivative(t, d=0, above=...)``.)"""
    splipy = pytest.importorskip("splipy")
    from splipy.state import state

    from symgeom.interop import to_splipy

    obj, at = pair
    peer = to_splipy(obj)
    with state(knot_tolerance=0.0):
        for s in reference(obj, at, ["point"], side="both"):
            assert isinstance(peer, splipy.Curve)
            (t,) = map(float, s["parameters"]["double"])
            value = peer.derivative(t, d=0, above=s["side"][0] != "left")
            assert_matches_oracle(value, s, 1e-12, quantity="point", atol=1e-13)
