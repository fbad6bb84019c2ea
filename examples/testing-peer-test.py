"""A splipy test file that uses symgeom as its exact oracle (what a spline library adds to its own test suite).

Random exact NURBS and B-spline curves and surfaces whose every number is a double (so splipy gets exactly the
object symgeom knows), with repeated knots; parameters at random doubles, at the knots and at the doubles next
to them; splipy's points and derivatives compared with the oracle's exact values, on the side of the knot the
oracle evaluated (``above=False`` is splipy's left-hand limit). splipy moves a parameter within
``splipy.state.knot_tolerance`` (1e-10) of a knot onto the knot; the tests set it to 0 so that splipy evaluates
at the very double the oracle does. Run it with

    .venv/bin/python -m pytest -q -p no:cacheprovider examples/testing-peer-test.py

The maximum relative errors (against the oracle's scale) are printed after the tests.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from splipy.state import state

from symgeom.interop import to_splipy
from symgeom.testing import strategies as sg

pytest_plugins = ["symgeom.testing.plugin"]  # in a real suite this line goes in the top-level conftest.py

RTOL = 1e-12  # |splipy - exact| <= RTOL * scale
EXAMPLES = {"deadline": None, "database": None, "derandomize": True}  # reproducible for the README run


@pytest.fixture(autouse=True, scope="module")
def exact_parameters():
    with state(knot_tolerance=0.0):
        yield


@settings(max_examples=25, **EXAMPLES)
@given(pair=sg.with_parameters(sg.curves(rational=False), max_size=4), side=st.sampled_from(["left", "right"]))
def test_splipy_curve_points_and_derivatives(pair, side, symgeom_oracle, assert_oracle):
    curve, at = pair
    peer = to_splipy(curve)
    for sample in symgeom_oracle(curve, at, ["point", "d1", "d2", "d3"], side=side):
        (t,) = (float(x) for x in sample["parameters"]["double"])
        above = sample["side"][0] != "left"  # "-": not on a knot, either side
        assert_oracle(peer(t), sample, RTOL, quantity="point", operation="splipy curve point")
        for d in (1, 2, 3):
            value = peer.derivative(t, d=d, above=above)
            assert_oracle(value, sample, RTOL, quantity=f"d{d}", operation=f"splipy curve d{d}")


@settings(max_examples=25, **EXAMPLES)
@given(pair=sg.with_parameters(sg.nurbs_curves(), max_size=4))
def test_splipy_nurbs_points_and_first_derivatives(pair, symgeom_oracle, assert_oracle):
    curve, at = pair
    peer = to_splipy(curve)
    for sample in symgeom_oracle(curve, at, ["point", "d1"], side="right"):
        (t,) = (float(x) for x in sample["parameters"]["double"])
        assert_oracle(peer(t), sample, RTOL, quantity="point", operation="splipy NURBS point")
        assert_oracle(peer.derivative(t, d=1), sample, RTOL, quantity="d1", operation="splipy NURBS d1")


@settings(max_examples=15, **EXAMPLES)
@given(pair=sg.with_parameters(sg.surfaces(), max_size=3))
def test_splipy_surface_points_and_first_derivatives(pair, symgeom_oracle, assert_oracle):
    surface, at = pair
    peer = to_splipy(surface)
    for sample in symgeom_oracle(surface, at, ["point", "d1"], side="right"):
        u, v = (float(x) for x in sample["parameters"]["double"])
        assert_oracle(peer(u, v), sample, RTOL, quantity="point", operation="splipy surface point")
        du, dv = peer.derivative(u, v, d=(1, 0)), peer.derivative(u, v, d=(0, 1))
        assert_oracle([du, dv], sample, RTOL, quantity="d1", operation="splipy surface d1")
